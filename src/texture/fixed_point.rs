//! `fast` quality's LINEAR filter: the texel coordinates in 8.8 fixed point and the four
//! texels weighted in 16-bit integers, instead of `sampler`'s exact floats (what llvmpipe's
//! filtering does too). It is the one texturing approximation `fast` makes, and its bound is
//! tested below: every channel within `FIXED_MAX_ERROR` of the exact bilinear filter.
//!
//! It serves the textures `sample_four` takes in lanes (2D, borderless) whose axes all
//! REPEAT over a power-of-two size or CLAMP_TO_EDGE, at most 2^13 texels across
//! (`CompleteTexture::fixed_serves`, decided once per snapshot). A fragment whose
//! coordinates are beyond the fixed range (|256·size·s| ≥ 2^22, NaN) is filtered exactly.
//! One fragment (`fixed_one`) and four (`FixedLevel::four`) do the same integer operations on the
//! same float-derived inputs, so a picture does not depend on which took a fragment; a run of
//! four with one fragment out of range goes one by one, as `sample_four` does.
//!
//! Per axis, with N the level's size: u = 256·N·s − 128 (the fixed-point u − ½) rounded to
//! an integer (2^22 is added first, so truncation floors, and, being a multiple of 256·N,
//! it leaves the wrap alone), i0 = u >> 8 and the weight a = u & 255, wrapped as
//! `linear_axis` wraps. The
//! weights of the four texels are the integers w11 = (a·b + 128) >> 8, w10 = a − w11,
//! w01 = b − w11, w00 = 256 − a − b + w11: each at least 0 and at most 256, their sum 256,
//! so every channel's Σ w·texel fits 16 bits (255·256 = 65 280) and is read as that sum over
//! 65 280, not rounded to a byte. Four fragments' sums go two fragments to a vector of
//! eight 16-bit lanes (the `wide` crate's: SSE2 on x86_64, plain arrays elsewhere).

use glam::Vec4;
use wide::{f32x4, f32x8, i32x4, i32x8, u16x8, u32x4, u8x16};

use super::image::{TexImage, Texel};
use super::params::{MagFilter, MinFilter, Wrap};
use super::sampler::{CompleteTexture, Pick};
use super::target::Target;

/// What the fixed filter adds to u before truncating: 2^22 (see the module comment).
const BIAS: f32 = 4_194_304.0;

/// The largest level size the filter takes: 2^13, so that 256·N divides `BIAS` with room
/// for the coordinates of a few repetitions either side.
const MAX_SIZE: usize = 1 << 13;

/// The largest difference, in 8-bit levels, of a fixed-point channel from the exact
/// filter's: the fractions rounded to 1/256 (at most ½ level an axis where neighbouring
/// texels differ by 255) and w11's rounding (at most ½ of a weight step times the four
/// texels' second difference, up to 510/256 levels), which do not reach their worst
/// together. `fixed_filter_stays_within_its_bound` measures 1.65 over 100 000 fragments of
/// texels at the extremes.
#[cfg(test)]
const FIXED_MAX_ERROR: f32 = 2.0;

/// The sum's scale: a channel of 65 280 is 1.
const UNIT: f32 = 1.0 / 65_280.0;

impl CompleteTexture {
    /// Whether `fast` filters this texture in fixed point: a 2D texture `sample_four` takes
    /// in lanes, a LINEAR filter among its two, every level borderless and at most
    /// `MAX_SIZE` across, power-of-two sizes on REPEAT axes.
    pub(super) fn fixed_serves(&self) -> bool {
        let p = &self.params;
        let linear = p.mag_filter == MagFilter::Linear
            || matches!(
                p.min_filter,
                MinFilter::Linear | MinFilter::LinearMipmapNearest | MinFilter::LinearMipmapLinear
            );
        let axis_ok = |n: usize, w: Wrap| {
            n <= MAX_SIZE && (w == Wrap::ClampToEdge || (w == Wrap::Repeat && n.is_power_of_two()))
        };
        self.lanes
            && self.target == Target::Tex2D
            && linear
            && (0..self.level_count()).all(|d| {
                let img = self.level(0, d);
                img.border == 0 && axis_ok(img.width, p.wrap[0]) && axis_ok(img.height, p.wrap[1])
            })
    }

    /// `sample_picked`'s colour of the fragment at the quotients (s, t) in fixed point, for
    /// the LINEAR picks of a texture `fixed_serves`: None for a NEAREST pick (exact and
    /// cheap as it is) and for coordinates beyond the fixed range.
    #[inline(always)]
    pub(super) fn fixed_one(&self, s: f32, t: f32, pick: Pick) -> Option<[f32; 4]> {
        let one = |d: usize| -> Option<Vec4> {
            let img = self.level(0, d);
            let (a, i0, i1) = axis(s, img.width, self.params.wrap[0])?;
            let (b, j0, j1) = axis(t, img.height, self.params.wrap[1])?;
            let w = img.width as i32;
            let offsets = [j0 * w + i0, j0 * w + i1, j1 * w + i0, j1 * w + i1];
            let texels = taps(img.texels(), offsets)?;
            Some(filtered(texels, weights(a, b)))
        };
        match pick {
            Pick::One {
                level,
                linear: true,
            } => one(level).map(|c| c.to_array()),
            Pick::Two {
                level,
                f,
                linear: true,
            } => {
                let (c0, c1) = (one(level)?.to_array(), one(level + 1)?.to_array());
                Some(std::array::from_fn(|k| (1.0 - f) * c0[k] + f * c1[k]))
            }
            _ => None,
        }
    }
}

/// One level as the fixed filter reads it: its texels and size (at most `MAX_SIZE` across,
/// as `fixed_serves` requires of every level), as `CompleteTexture::resolve` finds it: per four
/// fragments (`picked`), or once per triangle (`prepare`).
#[derive(Clone, Copy)]
pub(super) struct FixedLevel<'a> {
    texels: &'a [Texel],
    width: usize,
    height: usize,
}

impl<'a> FixedLevel<'a> {
    #[inline(always)]
    pub(super) fn of(img: &'a TexImage) -> Self {
        FixedLevel {
            texels: img.texels(),
            width: img.width,
            height: img.height,
        }
    }

    /// `fixed_one`'s colours of four fragments at the quotients (s, t) on this level: None
    /// where one is beyond the fixed range.
    #[inline(always)]
    pub(super) fn four(self, s: Vec4, t: Vec4, [ws, wt]: [Wrap; 2]) -> Option<[Vec4; 4]> {
        let (w, h) = (self.width as i32, self.height as i32);
        let (a, i0, i1) = wrapped_four(biased_four(s, self.width)?, w, ws);
        let (b, j0, j1) = wrapped_four(biased_four(t, self.height)?, h, wt);
        let w = i32x4::splat(w);
        let (row0, row1) = (j0 * w, j1 * w);
        // `weights` in lanes: the same integer operations.
        let w11 = (a * b + i32x4::splat(128)) >> 8;
        let weights = [i32x4::splat(256) - a - b + w11, a - w11, b - w11, w11];
        let texels = self.texels;
        // Where every fragment's four texels are a 2×2 block (no wrap or clamp between them),
        // two pairs of neighbours from its corner: two reads a fragment instead of four.
        let one = i32x4::ONE;
        if ((i1 - i0).simd_eq(one) & (j1 - j0).simd_eq(one)).all() {
            let corner = (row0 + i0).to_array();
            let pair = |o: usize| -> Option<u64> {
                let p = texels.get(o..o + 2)?;
                Some(bytemuck::cast([p[0], p[1]]))
            };
            let mut blocks = [[0u64; 2]; 4];
            for (block, o) in blocks.iter_mut().zip(corner) {
                // (Wrapped indices: never negative. As u32, an offset needs no sign checks.)
                let o = o as u32 as usize;
                *block = [pair(o)?, pair(o + self.width)?];
            }
            return Some(filtered_blocks(blocks, weights));
        }
        let offsets = [row0 + i0, row0 + i1, row1 + i0, row1 + i1];
        let mut corners = [u32x4::ZERO; 4];
        for (c, o) in corners.iter_mut().zip(offsets) {
            let o = o.to_array();
            let at = |k: usize| {
                texels
                    .get(o[k] as u32 as usize)
                    .map(|&t| u32::from_le_bytes(t))
            };
            *c = u32x4::from([at(0)?, at(1)?, at(2)?, at(3)?]);
        }
        Some(filtered_four(corners, weights))
    }
}

/// One LINEAR axis in fixed point for coordinate `s` of a level `n` texels across: the weight
/// a ∈ [0, 255] of i1 and the wrapped indices (i0, i1); None beyond the fixed range.
#[inline(always)]
fn axis(s: f32, n: usize, wrap: Wrap) -> Option<(i32, i32, i32)> {
    // (u − ½ less ½ of a 1/256 step: truncating rounds it to the nearest step.)
    let u = s * (256 * n) as f32 - 127.5;
    if !(u.abs() < BIAS) {
        return None;
    }
    Some(wrapped((u + BIAS) as i32, n as i32, wrap))
}

/// The biased coordinates `axis` wraps, of four coordinates in lanes: the same float
/// operations per lane, and the same truncation (the range checked first).
#[inline(always)]
fn biased_four(s: Vec4, n: usize) -> Option<i32x4> {
    let u = s * Vec4::splat((256 * n) as f32) - Vec4::splat(127.5);
    if !u.abs().cmplt(Vec4::splat(BIAS)).all() {
        return None;
    }
    Some(f32x4::from((u + Vec4::splat(BIAS)).to_array()).fast_trunc_int())
}

/// `wrapped` of four biased coordinates in lanes.
#[inline(always)]
fn wrapped_four(biased: i32x4, n: i32, wrap: Wrap) -> (i32x4, i32x4, i32x4) {
    let low = i32x4::splat(255);
    if wrap == Wrap::Repeat {
        let u = biased & i32x4::splat(256 * n - 1);
        let i0 = u >> 8;
        (u & low, i0, (i0 + i32x4::ONE) & i32x4::splat(n - 1))
    } else {
        let u = biased - i32x4::splat(BIAS as i32);
        let i = u >> 8;
        let clamp = |i: i32x4| i.max(i32x4::ZERO).min(i32x4::splat(n - 1));
        (u & low, clamp(i), clamp(i + i32x4::ONE))
    }
}

/// The weight and wrapped indices of the biased fixed-point coordinate `biased`
/// (u + 2^22, floored) on an axis of `n` texels.
#[inline(always)]
fn wrapped(biased: i32, n: i32, wrap: Wrap) -> (i32, i32, i32) {
    if wrap == Wrap::Repeat {
        // (2^22 is a multiple of 256·n: the wrap of u is that of u + 2^22.)
        let u = biased & (256 * n - 1);
        let i0 = u >> 8;
        (u & 255, i0, (i0 + 1) & (n - 1))
    } else {
        let u = biased - BIAS as i32;
        let i = u >> 8;
        (u & 255, i.clamp(0, n - 1), (i + 1).clamp(0, n - 1))
    }
}

/// The four texels at `offsets` (i0j0, i1j0, i0j1, i1j1) of a level's `texels`.
#[inline(always)]
fn taps(texels: &[Texel], offsets: [i32; 4]) -> Option<[Texel; 4]> {
    let at = |o: i32| texels.get(o as usize).copied();
    Some([
        at(offsets[0])?,
        at(offsets[1])?,
        at(offsets[2])?,
        at(offsets[3])?,
    ])
}

/// The integer weights (w00, w10, w01, w11) of the fixed-point fractions (a, b), summing to
/// 256.
#[inline(always)]
fn weights(a: i32, b: i32) -> [u16; 4] {
    let w11 = (a * b + 128) >> 8;
    [256 - a - b + w11, a - w11, b - w11, w11].map(|w| w as u16)
}

/// Σ w·texel per channel over 65 280: the filtered colour.
#[inline(always)]
fn filtered(texels: [Texel; 4], w: [u16; 4]) -> Vec4 {
    // Two channels a u32, 16 bits each (R and B, G and A): no carry from the low one, as
    // the weights sum to 256 and a channel is at most 255 (Σ ≤ 65 280).
    let (mut rb, mut ga) = (0u32, 0u32);
    for (t, w) in texels.into_iter().zip(w) {
        let (t, w) = (u32::from_le_bytes(t), u32::from(w));
        rb += (t & 0x00ff_00ff) * w;
        ga += (t >> 8 & 0x00ff_00ff) * w;
    }
    let channels = [rb & 0xffff, ga & 0xffff, rb >> 16, ga >> 16];
    Vec4::from_array(channels.map(|c| c as f32)) * UNIT
}

/// `filtered` of four fragments, their corners' texels `corners[c]` (lane k: fragment k's)
/// and weights `w[c]`: two fragments' channels to a vector of eight 16-bit lanes (the same
/// sums, in integers, so the same colours).
#[inline(always)]
fn filtered_four(corners: [u32x4; 4], w: [i32x4; 4]) -> [Vec4; 4] {
    let (mut low, mut high) = (u16x8::ZERO, u16x8::ZERO);
    for (texels, w) in corners.into_iter().zip(w) {
        let bytes: u8x16 = bytemuck::cast(texels);
        let w = w.to_array().map(|w| w as u16);
        let spread = |a: u16, b: u16| u16x8::from([a, a, a, a, b, b, b, b]);
        low += u16x8::from_u8x16_low(bytes) * spread(w[0], w[1]);
        high += u16x8::from_u8x16_high(bytes) * spread(w[2], w[3]);
    }
    unit_colors(low, high)
}

/// Four fragments' colours from their sums over 65 280, two fragments a vector (`low`: the
/// first two).
#[inline(always)]
fn unit_colors(low: u16x8, high: u16x8) -> [Vec4; 4] {
    let unit = f32x8::splat(UNIT);
    let low = (i32x8::from_u16x8(low).round_float() * unit).to_array();
    let high = (i32x8::from_u16x8(high).round_float() * unit).to_array();
    let at = |v: [f32; 8], k: usize| Vec4::new(v[k], v[k + 1], v[k + 2], v[k + 3]);
    [at(low, 0), at(low, 4), at(high, 0), at(high, 4)]
}

/// `filtered_four` of four fragments whose texels are 2×2 blocks, `blocks[k]` fragment k's
/// (its pair i0j0, i1j0 and its pair i0j1, i1j1, each two texels in a u64): the same integer
/// sums (added in another order, exact in 16 bits), so the same colours.
#[inline(always)]
fn filtered_blocks(blocks: [[u64; 2]; 4], w: [i32x4; 4]) -> [Vec4; 4] {
    let [w00, w10, w01, w11] = w.map(|w| w.to_array());
    let spread = |a: i32, b: i32| {
        let (a, b) = (a as u16, b as u16);
        u16x8::from([a, a, a, a, b, b, b, b])
    };
    // Fragment k's weighted texels: (i0 + i1 of row j0 + j1 lanes by lane) halves.
    let mut halves = [[0u64; 2]; 4];
    for (k, half) in halves.iter_mut().enumerate() {
        let bytes: u8x16 = bytemuck::cast(blocks[k]);
        let top = u16x8::from_u8x16_low(bytes) * spread(w00[k], w10[k]);
        let bottom = u16x8::from_u8x16_high(bytes) * spread(w01[k], w11[k]);
        *half = bytemuck::cast(top + bottom);
    }
    // Two fragments a vector: each one's left texels' half plus its right texels' half.
    let sums = |k: usize| -> u16x8 {
        let left: u16x8 = bytemuck::cast([halves[k][0], halves[k + 1][0]]);
        let right: u16x8 = bytemuck::cast([halves[k][1], halves[k + 1][1]]);
        left + right
    };
    unit_colors(sums(0), sums(2))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::params::TexParams;

    /// A mipmapped `w`×`h` texture of random texels, 0 and 255 often (they make the largest
    /// differences), LINEAR_MIPMAP_LINEAR.
    fn texture(w: usize, h: usize, wrap: Wrap, seed: u32) -> CompleteTexture {
        let params = TexParams {
            min_filter: MinFilter::LinearMipmapLinear,
            mag_filter: MagFilter::Linear,
            wrap: [wrap, wrap, wrap],
            ..TexParams::default()
        };
        let mut rnd = crate::test_rng::xorshift32(seed);
        crate::texture::sampler_four::mipmapped(w, h, params, || {
            rnd().to_le_bytes().map(|b| match b % 5 {
                0 => 0.0,
                1 => 1.0,
                _ => b as f32 / 255.0,
            })
        })
    }

    const BASE: Pick = Pick::One {
        level: 0,
        linear: true,
    };

    fn unit(rnd: &mut impl FnMut() -> u32) -> f32 {
        rnd() as f32 / u32::MAX as f32
    }

    /// Every channel of the fixed filter within `FIXED_MAX_ERROR` levels of the exact one,
    /// over random coordinates on textures of random texels, both wraps, the worst error
    /// near the bound; and fragments beyond its range refused.
    #[test]
    fn fixed_filter_stays_within_its_bound() {
        let mut rnd = crate::test_rng::xorshift32(0x9e37_79b9);
        let mut worst = 0.0f32;
        for (k, (w, h, wrap)) in [
            (64, 64, Wrap::Repeat),
            (1, 8, Wrap::Repeat),
            (256, 2, Wrap::Repeat),
            (5, 7, Wrap::ClampToEdge),
            (64, 32, Wrap::ClampToEdge),
        ]
        .into_iter()
        .enumerate()
        {
            let tex = texture(w, h, wrap, 7 + k as u32);
            assert!(tex.fixed_serves());
            for _ in 0..20_000 {
                let (s, t) = (unit(&mut rnd) * 6.0 - 3.0, unit(&mut rnd) * 6.0 - 3.0);
                let fixed = tex.fixed_one(s, t, BASE).expect("in range");
                let exact = tex.filtered(0, [s, t, 0.0], BASE);
                for c in 0..4 {
                    let e = (fixed[c] - exact[c]).abs() * 255.0;
                    worst = worst.max(e);
                    assert!(
                        e <= FIXED_MAX_ERROR,
                        "{w}×{h} {wrap:?} at ({s}, {t}): {fixed:?} against {exact:?}"
                    );
                }
            }
        }
        assert!(worst > 0.5, "worst error {worst}: no fixed-point filter?");
        let tex = texture(64, 64, Wrap::Repeat, 1);
        for s in [f32::NAN, f32::INFINITY, 1e6, -300.0] {
            assert_eq!(tex.fixed_one(s, 0.5, BASE), None, "{s}");
        }
        // What the filter does not take: NPOT REPEAT, a border, NEAREST.
        assert!(!texture(6, 4, Wrap::Repeat, 2).fixed_serves());
        let nearest = Pick::One {
            level: 0,
            linear: false,
        };
        assert_eq!(tex.fixed_one(0.5, 0.5, nearest), None);
    }

    /// Four fragments in lanes are the four one by one, bit for bit, on one level and on
    /// the mix of two; a run with one fragment out of range is refused whole.
    #[test]
    fn four_in_lanes_are_each_one() {
        let mut rnd = crate::test_rng::xorshift32(0x1234_5679);
        for wrap in [Wrap::Repeat, Wrap::ClampToEdge] {
            let tex = texture(32, 16, wrap, 3).fixed_point();
            for round in 0..5_000 {
                let mut coords = || {
                    let mut c = || unit(&mut rnd) * 40.0 - 20.0;
                    Vec4::new(c(), c(), c(), c())
                };
                let (s, t) = (coords(), coords());
                let f = [0.0, 0.25, 0.5, 0.875];
                let level = round % 3;
                let two = round % 2 == 1;
                let pick = |f: f32| match two {
                    true => Pick::Two {
                        level,
                        f,
                        linear: true,
                    },
                    false => Pick::One {
                        level,
                        linear: true,
                    },
                };
                let four = tex.picked(pick(0.0), f, s, t).expect("in range");
                for k in 0..4 {
                    let one = tex.fixed_one(s[k], t[k], pick(f[k]));
                    assert_eq!(Some(four[k].to_array()), one, "{s} {t} lane {k}");
                }
            }
            let s = Vec4::new(0.5, 0.5, f32::NAN, 0.5);
            assert!(tex.picked(BASE, [0.0; 4], s, Vec4::ZERO).is_none());
        }
    }
}
