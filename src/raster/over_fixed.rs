//! `fast` quality's GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA blend in integers, as llvmpipe
//! blends 8-bit buffers: the fragment's clamped colour and alpha rounded to bytes S and A,
//! each channel round((S·A + D·(255 − A)) / 255) of the stored byte D. No division by 255
//! in floats (four `divps` per four pixels in `over_four`), and two pixels' channels to a
//! vector of eight 16-bit lanes (the `wide` crate's).
//!
//! Its bound, tested below: every byte within `MAX_OFF` of `BlendOver`'s exact float blend
//! (the colour's rounding moves the sum by at most A/255 · ½, the alpha's by
//! |S − D|/255 · ½, so by less than one level before the result's own rounding). Four pixels
//! at once write what one at a time writes (`over_pixel`), bit for bit.

use glam::Vec4;
use wide::{f32x4, i16x8, i32x4, i32x8, u16x8, u8x16};

use super::four_lanes::map4;

/// A clamped [0, 1] channel's byte: c·255 rounded (½ up, by truncating c·255 + ½).
#[inline(always)]
fn byte(c: f32) -> u16 {
    (c * 255.0 + 0.5) as u16
}

/// round(t / 255) for t ≤ 255², with t + 128 already added: exact for these t.
#[inline(always)]
fn div255(t: u16) -> u16 {
    (t + (t >> 8)) >> 8
}

/// The stored pixel `dst` after blending the clamped colour `src` (memory order, alpha
/// last) over it.
#[inline(always)]
pub fn over_pixel(src: Vec4, dst: [u8; 4]) -> [u8; 4] {
    let a = byte(src.w);
    let s = map4(src.to_array(), byte);
    std::array::from_fn(|k| {
        // (At most 255·255 + 128: no overflow.)
        div255(s[k] * a + u16::from(dst[k]) * (255 - a) + 128) as u8
    })
}

/// `over_pixel` of four fragments.
#[inline(always)]
pub fn over_four(src: [Vec4; 4], dst: [[u8; 4]; 4]) -> [[u8; 4]; 4] {
    // The bytes by `byte`'s operations: multiply, add, truncate (in range: no saturation).
    let bytes = |v: Vec4| {
        (f32x4::from(v.to_array()) * f32x4::splat(255.0) + f32x4::splat(0.5)).fast_trunc_int()
    };
    let words = |a: i32x4, b: i32x4| {
        let pair: i32x8 = bytemuck::cast([a, b]);
        bytemuck::cast::<i16x8, u16x8>(i16x8::from_i32x8_saturate(pair))
    };
    let s = [
        words(bytes(src[0]), bytes(src[1])),
        words(bytes(src[2]), bytes(src[3])),
    ];
    over_words(s, dst)
}

/// `over_four` of colours whose bytes are `src` (each colour k/255 rounds back to k).
#[inline(always)]
pub fn over_bytes_four(src: [[u8; 4]; 4], dst: [[u8; 4]; 4]) -> [[u8; 4]; 4] {
    let bytes: u8x16 = bytemuck::cast(src);
    let s = [u16x8::from_u8x16_low(bytes), u16x8::from_u8x16_high(bytes)];
    over_words(s, dst)
}

/// The blend of four fragments' bytes, two fragments' channels a vector of words (`s`), over
/// the stored pixels `dst`.
#[inline(always)]
fn over_words(s: [u16x8; 2], dst: [[u8; 4]; 4]) -> [[u8; 4]; 4] {
    // Each fragment's alpha byte (its fourth word) in its four words: a shuffle of the words
    // (`byte` of the alpha, as each channel's is), not four more conversions.
    let alpha = |w: u16x8| {
        let w = w.to_array();
        u16x8::from([w[3], w[3], w[3], w[3], w[7], w[7], w[7], w[7]])
    };
    let a = [alpha(s[0]), alpha(s[1])];
    let stored: u8x16 = bytemuck::cast(dst);
    let d = [
        u16x8::from_u8x16_low(stored),
        u16x8::from_u8x16_high(stored),
    ];
    let max = u16x8::splat(255);
    let blended = |h: usize| {
        let t = s[h] * a[h] + d[h] * (max - a[h]) + u16x8::splat(128);
        (t + (t >> 8)) >> 8
    };
    let (low, high) = (blended(0), blended(1));
    let signed = |w: u16x8| bytemuck::cast::<u16x8, i16x8>(w);
    bytemuck::cast(u8x16::narrow_i16x8(signed(low), signed(high)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::fragment::{BlendOp, BlendOver};

    /// The largest difference of a blended byte from the exact float blend's.
    const MAX_OFF: u8 = 1;

    /// Colours from a fixed pseudo-random sequence and the ends of [0, 1], over every stored
    /// byte value: four at once equal one at a time, and each byte within `MAX_OFF` of
    /// `BlendOver`'s.
    #[test]
    fn fixed_blend_is_within_its_bound_and_four_are_each_one() {
        let ends = [0.0, 1.0, 0.5, 1.0 / 255.0, 254.5 / 255.0, 0.5 / 255.0];
        let mut worst = 0u8;
        for (src, dst) in crate::raster::over_four::blend_cases(0x0bad_cafe, 20_000, ends, 9) {
            let four = over_four(src, dst);
            for k in 0..4 {
                assert_eq!(
                    four[k],
                    over_pixel(src[k], dst[k]),
                    "{:?} over {:?}",
                    src[k],
                    dst[k]
                );
                let exact = BlendOver.blend_pixel(src[k], dst[k]);
                for c in 0..4 {
                    let off = four[k][c].abs_diff(exact[c]);
                    worst = worst.max(off);
                    assert!(
                        off <= MAX_OFF,
                        "{:?} over {:?}: {:?} against {exact:?}",
                        src[k],
                        dst[k],
                        four[k]
                    );
                }
            }
        }
        // Not the float blend under another name.
        assert_eq!(worst, MAX_OFF);
    }

    /// Colours that are bytes (`FixedColors`'): blended from their bytes, four at once, what
    /// `over_four` and `over_pixel` make of their colours (`byte_color`), every byte and
    /// every stored byte alike.
    #[test]
    fn bytes_blend_as_their_colours() {
        use crate::raster::fragment::byte_color;
        let mut next = crate::test_rng::xorshift32(0x00b1_e4d5);
        for round in 0..20_000u32 {
            let mut px = || {
                let r = next().to_le_bytes();
                // (Every byte value as a source alpha and as a stored channel.)
                [r[0], r[1], r[2], (round % 256) as u8]
            };
            let src = [px(), px(), px(), px()];
            let dst = [px(), px(), px(), px()];
            let four = over_bytes_four(src, dst);
            assert_eq!(
                four,
                over_four(src.map(byte_color), dst),
                "{src:?} over {dst:?}"
            );
            for k in 0..4 {
                assert_eq!(four[k], over_pixel(byte_color(src[k]), dst[k]));
            }
        }
    }

    /// Opaque and clear fragments: the colour's bytes, and the stored pixel, exactly.
    #[test]
    fn opaque_and_clear_are_exact() {
        let dst = [[12, 200, 0, 255]; 4];
        let opaque = [Vec4::new(0.2, 0.4, 1.0, 1.0); 4];
        let clear = [Vec4::new(0.2, 0.4, 1.0, 0.0); 4];
        assert_eq!(over_four(opaque, dst)[0], [51, 102, 255, 255]);
        assert_eq!(over_four(clear, dst), dst);
    }
}
