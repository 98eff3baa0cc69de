//! Four fragments of a span at once, for the fast span path's runs of four
//! (`SpanTarget::fill_span`): their window depths stepped and quantized (`Depths`), compared
//! with the stored ones (`DepthCompare::test_four`), the passing ones selected for the depth
//! write, and four colours packed into pixels (`pack_four`).
//!
//! On x86_64 the lanes are SSE2 registers (`sse2` below). SSE2 is part of that target's
//! baseline — every x86_64 processor has it, and the module is compiled only where the target
//! enables it — which is what makes its `unsafe` blocks sound: the intrinsics are marked
//! unsafe only for the processors that might lack the feature, and none of them here reads
//! or writes memory through a pointer (loads and stores go through arrays). This is the one
//! module outside `ffi` allowed `unsafe`. Elsewhere the same functions go one lane at a time
//! through the scalar ones (`scalar`). Each lane does the scalar path's operations
//! (`quantize_depth`, `CompareFunc::passes`, `pack_in_order`) in the same order, with no fused
//! step, and the tests below check the results equal bit for bit.

use std::sync::OnceLock;

/// Whether spans go in runs of four (this module's lanes and `over_four`): yes unless the
/// environment sets SOFTGL_SIMD=0, which makes every span go one fragment at a time, as the
/// scalar path does — for checking that pictures do not depend on it (tests/simd_switch.rs).
pub fn runs_of_four() -> bool {
    static ON: OnceLock<bool> = OnceLock::new();
    *ON.get_or_init(|| std::env::var("SOFTGL_SIMD").map_or(true, |v| v.trim() != "0"))
}

/// `array::map` of four, spelled out: in the span loops rustc left `map` an out-of-line call
/// taking and returning its arrays through memory (6 % of a textured fill's time).
#[inline(always)]
pub fn map4<T: Copy, U>(a: [T; 4], mut f: impl FnMut(T) -> U) -> [U; 4] {
    [f(a[0]), f(a[1]), f(a[2]), f(a[3])]
}

#[cfg(all(test, target_arch = "x86_64", target_feature = "sse2"))]
use sse2::quantize_four;
#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
pub use sse2::{pack_four, Depths, Lanes, Mask, DEPTH_LANE_MAX};

#[cfg(all(test, not(all(target_arch = "x86_64", target_feature = "sse2"))))]
use scalar::quantize_four;
#[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
pub use scalar::{pack_four, Depths, Lanes, Mask, DEPTH_LANE_MAX};

#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
#[allow(unsafe_code)]
mod sse2 {
    use std::arch::x86_64::*;

    use glam::Vec4;

    #[cfg(test)]
    use crate::framebuffer::quantize_depth;

    /// Four u32 lanes (depth values).
    #[derive(Clone, Copy, Debug)]
    pub struct Lanes(__m128i);

    /// Which of four lanes passed a test: every bit of a passing lane set, none of a failing
    /// one.
    #[derive(Clone, Copy, Debug)]
    pub struct Mask(__m128i);

    /// The largest depth-buffer maximum `Depths` quantizes: values that fit an i32 (16- and
    /// 24-bit buffers) go through the signed conversion; a 32-bit buffer's do not.
    pub const DEPTH_LANE_MAX: u32 = i32::MAX as u32;

    // SAFETY (every `unsafe` block below): SSE2 register operations only, on a target that
    // has SSE2 (the module's cfg); no pointer is read or written.

    impl Lanes {
        #[inline(always)]
        pub fn from_array(a: [u32; 4]) -> Lanes {
            let i = a.map(|v| v as i32);
            Lanes(unsafe { _mm_set_epi32(i[3], i[2], i[1], i[0]) })
        }

        #[inline(always)]
        pub fn to_array(self) -> [u32; 4] {
            // Through glam's f32 lanes: bit casts only, no arithmetic touches the values.
            Vec4::from(unsafe { _mm_castsi128_ps(self.0) })
                .to_array()
                .map(f32::to_bits)
        }

        /// Unsigned lane-wise `self < other`.
        #[inline(always)]
        pub fn less(self, other: Lanes) -> Mask {
            // Flipping the top bit turns the unsigned order into the signed one SSE2 compares.
            Mask(unsafe {
                let flip = _mm_set1_epi32(i32::MIN);
                _mm_cmplt_epi32(_mm_xor_si128(self.0, flip), _mm_xor_si128(other.0, flip))
            })
        }

        /// Lane-wise `self == other`.
        #[inline(always)]
        pub fn equal(self, other: Lanes) -> Mask {
            Mask(unsafe { _mm_cmpeq_epi32(self.0, other.0) })
        }
    }

    impl Mask {
        /// Every lane passed (or none).
        #[inline(always)]
        pub fn splat(pass: bool) -> Mask {
            Mask(unsafe { _mm_set1_epi32(-(pass as i32)) })
        }

        #[inline(always)]
        pub fn from_bools(b: [bool; 4]) -> Mask {
            let m = b.map(|b| -(b as i32));
            Mask(unsafe { _mm_set_epi32(m[3], m[2], m[1], m[0]) })
        }

        /// Bit k set where lane k passed.
        #[inline(always)]
        pub fn bits(self) -> u32 {
            (unsafe { _mm_movemask_ps(_mm_castsi128_ps(self.0)) }) as u32
        }

        /// `pass` in the lanes that passed, `fail` in the others.
        #[inline(always)]
        pub fn select(self, pass: Lanes, fail: Lanes) -> Lanes {
            Lanes(unsafe {
                _mm_or_si128(
                    _mm_and_si128(self.0, pass.0),
                    _mm_andnot_si128(self.0, fail.0),
                )
            })
        }
    }

    /// The lanes that failed.
    impl std::ops::Not for Mask {
        type Output = Mask;
        #[inline(always)]
        fn not(self) -> Mask {
            Mask(unsafe { _mm_xor_si128(self.0, _mm_set1_epi32(-1)) })
        }
    }

    /// `quantize_depth(z[k], max)` in each lane k (what `Depths` does, for its tests).
    #[cfg(test)]
    pub fn quantize_four(z: [f64; 4], max: u32) -> Lanes {
        if max > DEPTH_LANE_MAX {
            return Lanes::from_array(z.map(|z| quantize_depth(z, max)));
        }
        let pairs = unsafe { [_mm_set_pd(z[1], z[0]), _mm_set_pd(z[3], z[2])] };
        quantize_pairs(pairs, max)
    }

    /// `quantize_four` of the depths in two pairs of f64 lanes (the low lane first), for a
    /// `max` of at most `DEPTH_LANE_MAX`.
    #[inline(always)]
    fn quantize_pairs(pairs: [__m128d; 2], max: u32) -> Lanes {
        debug_assert!(max <= DEPTH_LANE_MAX);
        let quantize = |z: __m128d| unsafe {
            let scale = _mm_set1_pd(max as f64);
            // z · max + ½, in two roundings like the scalar one.
            let v = _mm_add_pd(_mm_mul_pd(z, scale), _mm_set1_pd(0.5));
            // `as u32` then `min(max)`: NaN and negatives to 0 (maxpd gives its second
            // operand when either is NaN), above max to max, then truncation — exact, all
            // below 2^31.
            _mm_cvttpd_epi32(_mm_min_pd(_mm_max_pd(v, _mm_setzero_pd()), scale))
        };
        Lanes(unsafe { _mm_unpacklo_epi64(quantize(pairs[0]), quantize(pairs[1])) })
    }

    /// The window depths of a span's fragments as the scalar loop accumulates them (z, then
    /// z + dz, and so on, one addition per fragment), four at a time: two f64 lanes a
    /// fragment apart, each stepped by dz twice per pair — every lane still adds dz to the
    /// depth of the fragment before, the scalar loop's sum.
    #[derive(Clone, Copy, Debug)]
    pub struct Depths {
        /// The depths of the next fragment (low lane) and the one after.
        pair: __m128d,
        step: __m128d,
    }

    impl Depths {
        /// From depth `z` at the first fragment, `dz` from one to the next.
        #[inline(always)]
        pub fn new(z: f64, dz: f64) -> Depths {
            unsafe {
                Depths {
                    pair: _mm_set_pd(z + dz, z),
                    step: _mm_set1_pd(dz),
                }
            }
        }

        /// The next fragment's depth.
        #[inline(always)]
        pub fn next(&self) -> f64 {
            unsafe { _mm_cvtsd_f64(self.pair) }
        }

        /// `quantize_depth` of the next four fragments' depths, for a `max` of at most
        /// `DEPTH_LANE_MAX`; on past them.
        #[inline(always)]
        pub fn quantize_four(&mut self, max: u32) -> Lanes {
            let first = self.pair;
            let second = unsafe { _mm_add_pd(_mm_add_pd(first, self.step), self.step) };
            self.pair = unsafe { _mm_add_pd(_mm_add_pd(second, self.step), self.step) };
            quantize_pairs([first, second], max)
        }
    }

    /// `pack_in_order(c[k])` of four colours in memory order, as the four pixels' u32s. Each
    /// channel is min(1, c) · 255 rounded by `cvtps2dq`, whose rounding is the default one,
    /// to nearest with ties to even (Rust assumes the default floating-point environment) —
    /// the rounding `pack_in_order` gets from adding 2^23; then the saturating packs to
    /// bytes do the rest of the clamp: a negative level (−0 included) to 0, and a NaN, which
    /// `minps` passes on (it returns its second operand when either is NaN) and `cvtps2dq`
    /// turns into i32::MIN, to 0 as well. Above 1, min(1, c) is 1.
    #[inline(always)]
    pub fn pack_four(c: [Vec4; 4]) -> [u32; 4] {
        let level = |c: Vec4| unsafe {
            _mm_cvtps_epi32(_mm_mul_ps(
                _mm_min_ps(_mm_set1_ps(1.0), c.into()),
                _mm_set1_ps(255.0),
            ))
        };
        let (l0, l1, l2, l3) = (level(c[0]), level(c[1]), level(c[2]), level(c[3]));
        let bytes = unsafe { _mm_packus_epi16(_mm_packs_epi32(l0, l1), _mm_packs_epi32(l2, l3)) };
        Lanes(bytes).to_array()
    }
}

/// The same functions lane by lane, where there is no `sse2` (and in tests, against it).
#[cfg(any(test, not(all(target_arch = "x86_64", target_feature = "sse2"))))]
mod scalar {
    use glam::Vec4;

    use crate::framebuffer::quantize_depth;

    #[derive(Clone, Copy, Debug)]
    pub struct Lanes([u32; 4]);

    /// Lane by lane, any maximum.
    #[cfg_attr(test, allow(dead_code))]
    pub const DEPTH_LANE_MAX: u32 = u32::MAX;

    #[derive(Clone, Copy, Debug)]
    pub struct Mask([bool; 4]);

    impl Lanes {
        #[inline(always)]
        pub fn from_array(a: [u32; 4]) -> Lanes {
            Lanes(a)
        }
        #[inline(always)]
        pub fn to_array(self) -> [u32; 4] {
            self.0
        }
        #[inline(always)]
        pub fn less(self, other: Lanes) -> Mask {
            Mask([0, 1, 2, 3].map(|k| self.0[k] < other.0[k]))
        }
        #[inline(always)]
        pub fn equal(self, other: Lanes) -> Mask {
            Mask([0, 1, 2, 3].map(|k| self.0[k] == other.0[k]))
        }
    }

    impl Mask {
        #[inline(always)]
        pub fn splat(pass: bool) -> Mask {
            Mask([pass; 4])
        }
        #[inline(always)]
        pub fn from_bools(b: [bool; 4]) -> Mask {
            Mask(b)
        }
        #[inline(always)]
        pub fn bits(self) -> u32 {
            (0..4).map(|k| (self.0[k] as u32) << k).sum()
        }
        #[inline(always)]
        pub fn select(self, pass: Lanes, fail: Lanes) -> Lanes {
            Lanes([0, 1, 2, 3].map(|k| if self.0[k] { pass.0[k] } else { fail.0[k] }))
        }
    }

    impl std::ops::Not for Mask {
        type Output = Mask;
        #[inline(always)]
        fn not(self) -> Mask {
            Mask(self.0.map(|b| !b))
        }
    }

    #[inline(always)]
    pub fn quantize_four(z: [f64; 4], max: u32) -> Lanes {
        Lanes(z.map(|z| quantize_depth(z, max)))
    }

    #[derive(Clone, Copy, Debug)]
    pub struct Depths {
        z: f64,
        dz: f64,
    }

    impl Depths {
        #[inline(always)]
        pub fn new(z: f64, dz: f64) -> Depths {
            Depths { z, dz }
        }
        #[inline(always)]
        pub fn next(&self) -> f64 {
            self.z
        }
        #[inline(always)]
        pub fn quantize_four(&mut self, max: u32) -> Lanes {
            let mut z = [0.0; 4];
            for z in &mut z {
                *z = self.z;
                self.z += self.dz;
            }
            quantize_four(z, max)
        }
    }

    /// Each channel clamped, times 255, rounded to nearest with ties to even by adding and
    /// removing 2^23 (`to_unorm8`'s formula, which `pack_in_order` equals); NaN → 0.
    #[inline(always)]
    pub fn pack_four(c: [Vec4; 4]) -> [u32; 4] {
        const MAGIC: f32 = 8388608.0;
        c.map(|c| {
            let v =
                (c.clamp(Vec4::ZERO, Vec4::ONE) * 255.0 + Vec4::splat(MAGIC)) - Vec4::splat(MAGIC);
            u32::from_le_bytes(v.to_array().map(|v| v as u8))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::{depth_test_values, quantize_depth};
    use glam::Vec4;

    /// `quantize_four` is `quantize_depth` per lane, on the values `quantize_depth`'s own
    /// test uses (NaN, infinities, ±0, 0 and 1 and their neighbours, the rounding points
    /// (k + ½)/max and theirs, random depths), for buffers of no bits (max 0), 1, 8, 16, 24
    /// and 32 bits and either side of the lanes' limit.
    #[test]
    fn quantize_four_equals_quantize_depth() {
        let maxes = [
            0u32,
            1,
            0xff,
            0xffff,
            0xff_ffff,
            DEPTH_LANE_MAX,
            i32::MAX as u32,
            1 << 31,
            u32::MAX,
        ];
        let zs = depth_test_values(&maxes);
        for &max in &maxes {
            for w in zs.windows(4) {
                let z = [w[0], w[1], w[2], w[3]];
                assert_eq!(
                    quantize_four(z, max).to_array(),
                    z.map(|z| quantize_depth(z, max)),
                    "{z:?} max {max}"
                );
            }
        }
    }

    /// The lane-by-lane module (the one other targets build) gives what this one does:
    /// depths stepped and quantized, comparisons, selections and packed colours.
    #[test]
    fn the_scalar_module_agrees() {
        let zs = depth_test_values(&[0xffff, 0xff_ffff]);
        for (i, w) in zs.windows(4).enumerate().step_by(7) {
            let max = [0xffff, 0xff_ffff, 1][i % 3];
            let z = [w[0], w[1], w[2], w[3]];
            let (v, s) = (quantize_four(z, max), scalar::quantize_four(z, max));
            assert_eq!(v.to_array(), s.to_array(), "{z:?}");
            let (mut dv, mut ds) = (Depths::new(w[0], w[1]), scalar::Depths::new(w[0], w[1]));
            assert_eq!(
                dv.quantize_four(max).to_array(),
                ds.quantize_four(max).to_array()
            );
            // (A NaN's sign and payload are the compiler's choice: any NaN quantizes to 0.)
            let (a, b) = (dv.next(), ds.next());
            assert!(
                a.to_bits() == b.to_bits() || a.is_nan() && b.is_nan(),
                "{a} {b}"
            );
            let other = z.map(|z| (z.to_bits() >> 40) as u32);
            let (ov, os) = (Lanes::from_array(other), scalar::Lanes::from_array(other));
            for (mv, ms) in [
                (v.less(ov), s.less(os)),
                (v.equal(ov), s.equal(os)),
                (!ov.less(v), !os.less(s)),
                (Mask::splat(i % 2 == 0), scalar::Mask::splat(i % 2 == 0)),
            ] {
                assert_eq!(mv.bits(), ms.bits());
                assert_eq!(mv.select(v, ov).to_array(), ms.select(s, os).to_array());
            }
            let b = [i % 2 == 0, i % 3 == 0, i % 5 == 0, true];
            assert_eq!(
                Mask::from_bools(b).bits(),
                scalar::Mask::from_bools(b).bits()
            );
        }
        // Colours: the ends of [0, 1], beyond, NaN, ties between levels, random floats.
        let mut next = crate::test_rng::xorshift64(0x0bad_cafe_f00d_d00d);
        let mut cs = vec![
            0.0f32,
            -0.0,
            1.0,
            1.5,
            -1.0,
            f32::NAN,
            f32::INFINITY,
            0.5 / 255.0,
        ];
        cs.extend((0..20_000).map(|k| match k % 3 {
            0 => (k % 510) as f32 / 510.0,
            1 => f32::from_bits(next() as u32),
            _ => (next() >> 40) as f32 / (1u64 << 24) as f32 * 1.2 - 0.1,
        }));
        for w in cs.windows(16).step_by(5) {
            let c = [0, 4, 8, 12].map(|k| Vec4::new(w[k], w[k + 1], w[k + 2], w[k + 3]));
            assert_eq!(pack_four(c), scalar::pack_four(c), "{c:?}");
        }
    }

    /// `Depths` quantizes what the scalar loop's accumulation (z += dz per fragment) and
    /// `quantize_depth` give, fragment for fragment, over runs of 1 to 64 fragments from
    /// random starts and steps (tiny, large, zero, negative, NaN and infinite now and then),
    /// and its next depth after each run is the scalar one.
    #[test]
    fn depths_accumulate_as_the_scalar_loop() {
        let mut next = crate::test_rng::xorshift64(0x1234_5678_9abc_def1);
        let mut unit = move || (next() >> 11) as f64 / (1u64 << 53) as f64;
        for case in 0..20_000 {
            let max = [0xffff, 0xff_ffff, DEPTH_LANE_MAX, 1][case % 4];
            let z = match case % 13 {
                0 => f64::NAN,
                1 => 1.0,
                2 => -0.0,
                _ => unit() * 1.4 - 0.2,
            };
            let dz = match case % 11 {
                0 => 0.0,
                1 => f64::INFINITY,
                2 => unit() * 1e-12,
                3 => -unit() * 0.1,
                _ => (unit() - 0.5) * 1e-3,
            };
            let runs = 1 + case % 16;
            let (mut depths, mut scalar) = (Depths::new(z, dz), z);
            for _ in 0..runs {
                let mut want = [0; 4];
                for w in &mut want {
                    *w = quantize_depth(scalar, max);
                    scalar += dz;
                }
                assert_eq!(depths.quantize_four(max).to_array(), want, "{z} {dz} {max}");
                let (got, want) = (depths.next(), scalar);
                assert!(got.to_bits() == want.to_bits() || got.is_nan() && want.is_nan());
            }
        }
    }
}
