//! `fast` quality's smooth colours on a triangle whose colour is linear in window space (equal
//! 1/w at its vertices, or nearly so where `fast` allows it): each channel stepped along the
//! span in 32-bit fixed point — the byte it rounds to in the high bits — instead of as floats
//! clamped, scaled and rounded per fragment (what llvmpipe's spans do too). Four fragments'
//! channels are four adds of integers (exact, so the four in lanes are the four one at a
//! time) and three packs to bytes, with no float operation.
//!
//! A channel c is held as c·255·2^16 + 2^15 rounded to an integer (`FixedColors::new`, in f32
//! lanes: within 2 units): its byte is the value shifted right by 16, clamped to [0, 255] —
//! round(c·255), as `pack_in_order` rounds but for ties (½ up here). The step is dc·255·2^16
//! rounded (within ½ unit). So after n fragments a channel is within (n + 4)·2^-17 levels of
//! the exact value: its byte is the float path's, or one level off where that value lies
//! that close to a half (tested below: never more than `MAX_OFF` on spans of 4 096
//! fragments).

use glam::Vec4;
use wide::{f32x4, i16x8, i32x4, i32x8, u8x16};

use super::fragment::{byte_color, SpanColors};

/// 2^16 · 255: a channel of 1 as fixed point.
const ONE: f32 = 65_536.0 * 255.0;

/// The largest difference, in levels, of a fixed-point byte from the float path's.
#[cfg(test)]
const MAX_OFF: i32 = 1;

/// A span's colours in fixed point: the current fragment's channels (memory order) and the
/// step to the next fragment's.
pub struct FixedColors {
    col: i32x4,
    dx: i32x4,
}

impl FixedColors {
    /// The colours of a span whose first fragment's colour is `col` (memory order, as the
    /// float path has it: the plane's value there) and whose colour changes by `dx` from one
    /// fragment to the next. Channels beyond [−2, 3] are clamped there first, so that no
    /// value overflows (any of them is a byte of 0 or 255 anyway); NaN becomes 0, as the
    /// float path's conversion makes it.
    #[inline(always)]
    pub fn new(col: Vec4, dx: Vec4) -> FixedColors {
        // (In f32 lanes, per row of a triangle: the start's rounding is within 2 units (its
        // ulp below 2^25), the step's within ½, both far below a level's 2^16 units.)
        let fixed = |v: Vec4| {
            let v = Vec4::select(v.is_nan_mask(), Vec4::ZERO, v)
                .clamp(Vec4::splat(-2.0), Vec4::splat(3.0));
            f32x4::from((v * ONE).to_array()).round_int()
        };
        FixedColors {
            col: fixed(col) + i32x4::splat(1 << 15),
            dx: fixed(dx),
        }
    }
}

/// The pixels of four fragments' fixed-point channels, fragment by fragment: each value
/// shifted to its byte and saturated to [0, 255] (two packs: to 16 bits, then to bytes).
#[inline(always)]
fn pixels(c: [i32x4; 4]) -> [u32; 4] {
    let words = |a: i32x4, b: i32x4| {
        let pair: i32x8 = bytemuck::cast([a >> 16, b >> 16]);
        i16x8::from_i32x8_saturate(pair)
    };
    let bytes = u8x16::narrow_i16x8(words(c[0], c[1]), words(c[2], c[3]));
    bytemuck::cast(bytes)
}

impl SpanColors for FixedColors {
    const BYTES: bool = true;
    #[inline(always)]
    fn pixel(&self) -> u32 {
        // (`pixels`' packs, of this fragment alone.)
        let c = self.col;
        pixels([c, c, c, c])[0]
    }
    /// The pixel's bytes as colours (what blending reads).
    #[inline(always)]
    fn color(&self) -> Vec4 {
        byte_color(self.pixel().to_le_bytes())
    }
    #[inline(always)]
    fn step(&mut self) {
        self.col += self.dx;
    }
    #[inline(always)]
    fn pixels_four(&mut self) -> [u32; 4] {
        // (Integer adds: in any order the same sums as `step`'s, wrapping alike.)
        let (c0, d) = (self.col, self.dx);
        let (c1, d2) = (c0 + d, d + d);
        let (c2, c3) = (c0 + d2, c1 + d2);
        self.col = c2 + d2;
        pixels([c0, c1, c2, c3])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::fragment::pack_in_order;

    /// Spans of random colours and steps (ramps across the whole range, gentle ones, flat
    /// ones, out of range at the ends), 4 096 fragments long: four at a time is one at a
    /// time bit for bit, and every byte is within `MAX_OFF` of the float path's (the exact
    /// value accumulated in f64, packed as `pack_in_order` packs), some of them off.
    #[test]
    fn fixed_colors_stay_within_their_bound() {
        let mut next = crate::test_rng::xorshift32(0x5ca1_ab1e);
        let mut unit = move || next() as f32 / u32::MAX as f32;
        let (mut off, mut worst) = (0usize, 0i32);
        for case in 0..400 {
            let n = 4_096;
            let (start, end): (Vec4, Vec4) = match case % 4 {
                0 => (Vec4::ZERO, Vec4::ONE),
                1 => (Vec4::splat(unit()), Vec4::splat(unit())),
                2 => (Vec4::splat(unit()), Vec4::splat(0.5)),
                _ => (Vec4::splat(-0.5 + unit()), Vec4::splat(1.5 - unit())),
            };
            let shuffle = Vec4::new(unit(), unit(), unit(), unit());
            let (start, end) = (start * shuffle, end * (Vec4::ONE - shuffle * 0.5));
            let dx = (end - start) / n as f32;
            let (mut one, mut four) = (FixedColors::new(start, dx), FixedColors::new(start, dx));
            let mut k = 0;
            while k < n {
                let fours = four.pixels_four();
                for (j, &p) in fours.iter().enumerate() {
                    assert_eq!(p, one.pixel(), "case {case} fragment {}", k + j);
                    let exact = start.as_dvec4() + dx.as_dvec4() * (k + j) as f64;
                    let want = pack_in_order(exact.as_vec4()).to_le_bytes();
                    for (a, b) in p.to_le_bytes().into_iter().zip(want) {
                        let d = (a as i32 - b as i32).abs();
                        worst = worst.max(d);
                        off += (d > 0) as usize;
                        assert!(
                            d <= MAX_OFF,
                            "case {case} fragment {}: {a} against {b}",
                            k + j
                        );
                    }
                    one.step();
                }
                k += 4;
            }
        }
        assert!(off > 0, "never off: not fixed point?");
        assert_eq!(worst, MAX_OFF);
    }

    /// The colour blending reads is the pixel's bytes, each converting back to its byte;
    /// NaN and values far out of range give the float path's bytes (0 and 255).
    #[test]
    fn colors_and_extremes() {
        let c = FixedColors::new(Vec4::new(0.2, 0.5, 0.7, 1.0), Vec4::ZERO);
        let bytes = c.pixel().to_le_bytes();
        let back = (c.color() * 255.0 + Vec4::splat(0.5))
            .to_array()
            .map(|v| v as u8);
        assert_eq!(back, bytes);
        let odd = Vec4::new(f32::NAN, 1e30, -1e30, f32::INFINITY);
        let c = FixedColors::new(odd, Vec4::ZERO);
        assert_eq!(c.pixel().to_le_bytes(), pack_in_order(odd).to_le_bytes());
        assert_eq!(c.pixel().to_le_bytes(), [0, 255, 0, 255]);
    }
}
