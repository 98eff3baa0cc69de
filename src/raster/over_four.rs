//! `BlendOver` (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_FUNC_ADD) of four fragments at once,
//! for the fast span path's fill-bound blended spans. The four colours are transposed channel-wise
//! (one Vec4 holding a channel of the four pixels), so each vector operation does one channel
//! of four pixels instead of four channels of one pixel: no splat of alpha, and the unpacking
//! and packing of the stored bytes done on whole rows of four.
//!
//! Every lane sees the operations `BlendOver::blend`, `unpack_pixel` and `pack_in_order` do to
//! it, in the same order, with no fused steps: the bytes written are those of the one-pixel
//! path (tested below over every stored byte value).

use glam::{Mat4, UVec4, Vec4};

use super::four_lanes::map4;

/// Adding 2^23 to a value in [0, 255] leaves its rounding (ties to even) in the low mantissa
/// bits, as `pack_in_order` and `to_unorm8` round.
const MAGIC: f32 = 8388608.0;

/// The stored pixels `dst` after blending over them the clamped colours `src` (in memory
/// order, alpha last), as `BlendOver.blend_pixel(src[i], dst[i])` writes each.
#[inline(always)]
pub fn over_four(src: [Vec4; 4], dst: [[u8; 4]; 4]) -> [[u8; 4]; 4] {
    // Columns in, rows out: row k holds channel k of the four fragments.
    let s = Mat4::from_cols(src[0], src[1], src[2], src[3]).transpose();
    let stored = UVec4::from_array(map4(dst, u32::from_le_bytes));
    let alpha = s.w_axis;
    let channel = |s, shift: u32| channel_over(s, alpha, stored >> shift);
    let (r, g, b, a) = (
        channel(s.x_axis, 0),
        channel(s.y_axis, 8),
        channel(s.z_axis, 16),
        channel(alpha, 24),
    );
    // Each lane of a channel is the f32 2^23 + byte: shifting it 8 or more to the left leaves
    // the byte alone (the exponent bits go out at the top); the red channel is masked.
    let packed: UVec4 = (r & UVec4::splat(0xff)) | g << 8u32 | b << 16u32 | a << 24u32;
    map4(packed.to_array(), u32::to_le_bytes)
}

/// One channel `s` of four fragments over that channel's stored bytes (the low byte of each
/// lane of `dst`): the blended bytes, likewise, above the bits of 2^23 (the f32 2^23 + byte).
#[inline(always)]
fn channel_over(s: Vec4, alpha: Vec4, dst: UVec4) -> UVec4 {
    let d = (dst & UVec4::splat(0xff)).as_ivec4().as_vec4() / 255.0;
    // `pack_in_order` clamps the blend to [0, 1], which here changes nothing: with s, alpha
    // and d in [0, 1] the rounded sum is at least +0 and at most a + fl(1 − a) rounded, which
    // is 1 (1 − a is exact for a ≥ ½, and within 2^-25 of it below, which rounds away).
    // Then its rounding: the byte is the low 8 bits of the sum.
    let v = (s * alpha + d * (1.0 - alpha)) * 255.0 + Vec4::splat(MAGIC);
    UVec4::from_array(map4(v.to_array(), f32::to_bits))
}

/// Four colours and four stored pixels a round, for the blends' tests: the colours from a
/// pseudo-random sequence (`seed`) and, every `period` values, the six of `ends`; the stored
/// bytes every value in every lane over the rounds.
#[cfg(test)]
pub(crate) fn blend_cases(
    seed: u32,
    rounds: u32,
    ends: [f32; 6],
    period: u32,
) -> impl Iterator<Item = ([Vec4; 4], [[u8; 4]; 4])> {
    let mut rnd = crate::test_rng::xorshift32(seed);
    (0..rounds).map(move |round| {
        let mut value = |j: u32| match (round + j) % period {
            k @ 0..=5 => ends[k as usize],
            _ => rnd() as f32 / u32::MAX as f32,
        };
        let src =
            [0, 1, 2, 3].map(|i| Vec4::new(value(i), value(i + 1), value(i + 2), value(i + 3)));
        let base = (round % 64) as u8 * 4;
        let dst = [0u8, 1, 2, 3].map(|i| {
            let b = base.wrapping_add(i);
            [b, b.wrapping_add(85), b.wrapping_add(170), rnd() as u8]
        });
        (src, dst)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::fragment::{BlendOp, BlendOver};

    fn one_at_a_time(src: [Vec4; 4], dst: [[u8; 4]; 4]) -> [[u8; 4]; 4] {
        [0, 1, 2, 3].map(|i| BlendOver.blend_pixel(src[i], dst[i]))
    }

    /// Every stored byte value in every lane, under colours from a fixed pseudo-random
    /// sequence plus the ends of [0, 1] and values one ulp inside them.
    #[test]
    fn over_four_writes_what_one_at_a_time_writes() {
        let ends = [
            0.0,
            1.0,
            0.5,
            f32::EPSILON,
            1.0 - f32::EPSILON / 2.0,
            1.0 / 255.0,
        ];
        for (src, dst) in blend_cases(0x2545_f491, 4000, ends, 11) {
            assert_eq!(
                over_four(src, dst),
                one_at_a_time(src, dst),
                "{src:?} over {dst:?}"
            );
        }
    }

    /// The largest blends, white over white, for alphas across [0, 1] (every 97th float
    /// of the interval): the clamp `over_four` leaves out would change none of them.
    #[test]
    fn over_four_needs_no_clamp() {
        for bits in (0..=1.0f32.to_bits()).step_by(97).chain([1.0f32.to_bits()]) {
            let a = f32::from_bits(bits);
            let src = [
                Vec4::new(1.0, 1.0, 1.0, a),
                Vec4::new(1.0, 0.0, 1.0, a),
                Vec4::ONE,
                Vec4::W * a,
            ];
            let dst = [[255; 4], [255, 0, 255, 0], [255; 4], [0, 0, 0, 255]];
            assert_eq!(over_four(src, dst), one_at_a_time(src, dst), "alpha {a}");
        }
    }
}
