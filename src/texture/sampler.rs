//! Sampling a complete texture (sections 3.8.8–3.8.9): level of detail, the min/mag switch,
//! mipmap level selection, the wrap modes with border texels and the border colour, NEAREST
//! and LINEAR filtering in 1, 2 and 3 dimensions, and cube map face selection (Table 3.21).
//!
//! Robustness: NaN coordinates sample as 0 and ±∞ as ±10^30 (so CLAMP modes give the edge);
//! a NaN λ is taken as 0. Every texel index is wrapped or clamped into the image before it is
//! read, and `TexImage::texel` clamps again, so no coordinate or LOD indexes out of range.

use std::sync::Arc;

use glam::Vec4;

use super::format::BaseFormat;
use super::image::TexImage;
use super::params::{MagFilter, MinFilter, TexParams, Wrap, MAX_LOD_BIAS};
use super::target::Target;

/// The level or levels λ selects and the filter they are read with (`CompleteTexture::pick`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Pick {
    /// Level `base + level`, filtered.
    One { level: usize, linear: bool },
    /// Levels `base + level` and the one above, filtered and mixed with weight `f` on the
    /// upper (the *_MIPMAP_LINEAR filters).
    Two { level: usize, f: f32, linear: bool },
}

/// A complete texture as a unit samples it: levels base … q of each face, its parameters.
#[derive(Clone, Debug)]
pub struct CompleteTexture {
    pub target: Target,
    pub base: BaseFormat,
    /// faces × `level_count` images, base level first.
    levels: Vec<Arc<TexImage>>,
    level_count: usize,
    pub params: TexParams,
    /// The border colour as the texture's format reads it (Table 3.15).
    border: [f32; 4],
    /// The min/mag switch point c (section 3.8.9).
    c: f32,
    /// Whether `sample_four` takes four fragments in lanes (see `sampler_four`).
    pub(super) lanes: bool,
    /// Whether LINEAR filters in fixed point (`fixed_point`: `fast` quality, where it serves).
    pub(super) fixed: bool,
}

/// Section 3.8.9: c = 0.5 when the magnification filter is LINEAR and the minification one
/// NEAREST_MIPMAP_NEAREST or LINEAR_MIPMAP_NEAREST, else 0.
pub fn switch_point(min: MinFilter, mag: MagFilter) -> f32 {
    let nearest_mip = matches!(
        min,
        MinFilter::NearestMipmapNearest | MinFilter::LinearMipmapNearest
    );
    if mag == MagFilter::Linear && nearest_mip {
        0.5
    } else {
        0.0
    }
}

/// λ_base of section 3.8.8: log2 ρ with ρ = max(‖∂(u,v,w)/∂x‖, ‖∂(u,v,w)/∂y‖), where
/// (u, v, w) = (s, t, r) × the base level's (width, height, depth) and the derivatives are
/// those of the (q-divided) coordinates in window space. `size` holds 0 for the dimensions
/// the target lacks. This is the spec's exact ρ, not one of the approximations it allows.
pub fn lambda(d_dx: [f32; 3], d_dy: [f32; 3], size: [f32; 3]) -> f32 {
    let len = |d: [f32; 3]| {
        let (u, v, w) = (d[0] * size[0], d[1] * size[1], d[2] * size[2]);
        (u * u + v * v + w * w).sqrt()
    };
    len(d_dx).max(len(d_dy)).log2()
}

/// A coordinate made finite (see the module comment).
#[inline(always)]
fn finite(s: f32) -> f32 {
    if s.is_nan() {
        0.0
    } else {
        s.clamp(-1e30, 1e30)
    }
}

/// The coordinate reduced before it is scaled to texels. Reductions that keep the texel
/// indices and weights the spec's formulas give, but keep u small where f32 is exact:
/// REPEAT keeps the fraction (the integer part is ignored), MIRRORED_REPEAT is 1.4's
/// mirror(s) (frac s for even ⌊s⌋, 1 − frac s for odd), then clamped to the edge; the
/// clamps clamp (CLAMP to [0, 1] as the spec says; the others to [−1, 2], which changes no
/// clamped index).
#[inline(always)]
fn reduce(s: f32, wrap: Wrap) -> f32 {
    let s = finite(s);
    match wrap {
        Wrap::Repeat => s - floor(s),
        Wrap::MirroredRepeat => {
            let m = s - 2.0 * floor(s * 0.5);
            if m > 1.0 {
                2.0 - m
            } else {
                m
            }
        }
        Wrap::Clamp => s.clamp(0.0, 1.0),
        Wrap::ClampToEdge | Wrap::ClampToBorder => s.clamp(-1.0, 2.0),
    }
}

/// The wrapped texel index (section 3.8.8; −1 and `size` are border texels).
#[inline(always)]
fn wrap_index(i: i64, size: i64, wrap: Wrap, linear: bool) -> i64 {
    match wrap {
        // (`reduce` leaves i within one texel of the image: no division for those.)
        Wrap::Repeat if (0..size).contains(&i) => i,
        Wrap::Repeat if i == -1 => size - 1,
        Wrap::Repeat if i == size => 0,
        Wrap::Repeat => i.rem_euclid(size),
        Wrap::MirroredRepeat | Wrap::ClampToEdge => i.clamp(0, size - 1),
        Wrap::ClampToBorder => i.clamp(-1, size),
        // CLAMP: the coordinate is in [0, 1]; LINEAR reaches the border at the edges.
        Wrap::Clamp if linear => i.clamp(-1, size),
        Wrap::Clamp => i.clamp(0, size - 1),
    }
}

/// k / 255 for each byte k, computed once (the same division, so the same values).
const UNORM: [f32; 256] = {
    let mut t = [0.0; 256];
    let mut k = 0;
    while k < 256 {
        t[k] = k as f32 / 255.0;
        k += 1;
    }
    t
};

#[inline]
fn unorm(t: [u8; 4]) -> [f32; 4] {
    t.map(|c| UNORM[c as usize])
}

/// `unorm` in one vector: the same correctly rounded divisions by 255, four at once.
#[inline(always)]
pub(super) fn unorm_vec(t: [u8; 4]) -> Vec4 {
    Vec4::from_array(t.map(f32::from)) / 255.0
}

/// `x.floor()` for finite x, sign of zero included, without the libm call baseline x86-64
/// makes of it. Below 2^22: x + 1.5·2^23 rounds x to an integer n, one less when n > x, and
/// the sign is x's (⌊x⌋ is 0 only for x in [0, 1) and −0, else it has x's sign). Up to 2^23:
/// truncation, one lower below zero. Beyond, x is an integer.
#[inline(always)]
fn floor(x: f32) -> f32 {
    let a = x.abs();
    if a < 4_194_304.0 {
        let n = (x + ROUND) - ROUND;
        let f = if n > x { n - 1.0 } else { n };
        f.copysign(x)
    } else if a < 8_388_608.0 {
        let t = x as i32 as f32;
        if t > x {
            t - 1.0
        } else {
            t
        }
    } else {
        x
    }
}

/// 1.5·2^23: a float of magnitude below 2^22 plus this has an ulp of 1, so the sum is the
/// float rounded to an integer (ties to even), held in the low mantissa bits.
pub(super) const ROUND: f32 = 12_582_912.0;

impl CompleteTexture {
    pub fn new(
        target: Target,
        levels: Vec<Arc<TexImage>>,
        level_count: usize,
        params: TexParams,
    ) -> Self {
        let base = levels[0].base;
        CompleteTexture {
            target,
            base,
            border: base.texel_from_rgba(params.border_color, 0.0, 1.0),
            c: switch_point(params.min_filter, params.mag_filter),
            lanes: Self::in_lanes(target, params.wrap),
            fixed: false,
            levels,
            level_count,
            params,
        }
    }

    /// This texture as `fast` quality samples it: LINEAR in fixed point where that serves
    /// (`fixed_point`).
    pub fn fixed_point(mut self) -> Self {
        self.fixed = self.fixed_serves();
        self
    }

    /// The base level's (width, height, depth) for `lambda`, 0 for missing dimensions.
    pub fn size(&self) -> [f32; 3] {
        let b = &self.levels[0];
        let dims = self.target.dims();
        let s = [b.width, b.height, b.depth];
        std::array::from_fn(|k| if k < dims { s[k] as f32 } else { 0.0 })
    }

    pub fn level_count(&self) -> usize {
        self.level_count
    }

    /// Level `base + d` of `face`.
    pub fn level(&self, face: usize, d: usize) -> &TexImage {
        &self.levels[face * self.level_count + d.min(self.level_count - 1)]
    }

    /// The border colour in the texture's format (Table 3.15).
    pub fn border(&self) -> [f32; 4] {
        self.border
    }

    /// Whether λ can change what `sample` returns: not when no mipmap level is used and the
    /// magnification and minification filters are the same filter of the base level.
    pub fn lambda_matters(&self) -> bool {
        !matches!(
            (self.params.min_filter, self.params.mag_filter),
            (MinFilter::Nearest, MagFilter::Nearest) | (MinFilter::Linear, MagFilter::Linear)
        )
    }

    /// The texture colour (Rt, Gt, Bt, At) at (s, t, r, q) for λ_base = `lambda`, with the
    /// unit's TEXTURE_LOD_BIAS `unit_bias` (section 3.8.8's λ').
    pub fn sample(&self, coord: [f32; 4], lambda: f32, unit_bias: f32) -> [f32; 4] {
        self.sample_picked(coord, self.pick(self.lod(lambda, unit_bias)))
    }

    /// `sample` with the levels and filter `pick` (what λ selects) already chosen.
    #[inline(always)]
    pub(super) fn sample_picked(&self, coord: [f32; 4], pick: Pick) -> [f32; 4] {
        let [s, t, r, q] = coord;
        let (s, t, r) = (s / q, t / q, r / q);
        let (face, st) = if self.target == Target::CubeMap {
            let (f, s, t) = cube_face(s, t, r);
            (f, [s, t, 0.0])
        } else {
            (0, [s, t, r])
        };
        if self.fixed {
            if let Some(c) = self.fixed_one(st[0], st[1], pick) {
                return c;
            }
        }
        match self.one_in_lanes(st[0], st[1], pick) {
            Some(c) => c,
            None => self.filtered(face, st, pick),
        }
    }

    /// `sample_picked` at the reduced coordinates `st` of `face`, level by level and axis by
    /// axis (what `one_in_lanes` does in lanes where it can).
    #[inline(always)]
    pub(super) fn filtered(&self, face: usize, st: [f32; 3], pick: Pick) -> [f32; 4] {
        let level = |d: usize| self.level(face, d);
        match pick {
            Pick::One { level: d, linear } => self.filter(level(d), linear, st),
            Pick::Two {
                level: d,
                f,
                linear,
            } => {
                let a = self.filter(level(d), linear, st);
                let b = self.filter(level(d + 1), linear, st);
                std::array::from_fn(|k| (1.0 - f) * a[k] + f * b[k])
            }
        }
    }

    /// λ of section 3.8.8 from λ_base: biased by the object's and the unit's bias (clamped
    /// to ±MAX_LOD_BIAS), then clamped to [MIN_LOD, MAX_LOD]; NaN read as 0.
    #[inline(always)]
    pub(super) fn lod(&self, lambda: f32, unit_bias: f32) -> f32 {
        let p = &self.params;
        let bias = (p.lod_bias + unit_bias).clamp(-MAX_LOD_BIAS, MAX_LOD_BIAS);
        let lambda = if lambda.is_nan() { 0.0 } else { lambda };
        let l = (lambda + bias).max(p.min_lod).min(p.max_lod);
        if l.is_nan() {
            0.0
        } else {
            l
        }
    }

    /// Which levels (relative to the base) and filter λ selects (section 3.8.9–3.8.10).
    #[inline(always)]
    pub(super) fn pick(&self, l: f32) -> Pick {
        let p = &self.params;
        let n = self.level_count;
        if l <= self.c {
            let linear = p.mag_filter == MagFilter::Linear;
            return Pick::One { level: 0, linear };
        }
        let top = (n - 1) as f32;
        match p.min_filter {
            MinFilter::Nearest => Pick::One {
                level: 0,
                linear: false,
            },
            MinFilter::Linear => Pick::One {
                level: 0,
                linear: true,
            },
            MinFilter::NearestMipmapNearest | MinFilter::LinearMipmapNearest => {
                let linear = p.min_filter == MinFilter::LinearMipmapNearest;
                // d = b for λ ≤ ½, b + ⌈λ + ½⌉ − 1 up to q.
                let d = if l <= 0.5 {
                    0
                } else {
                    ((l + 0.5).ceil() - 1.0).min(top) as usize
                };
                Pick::One { level: d, linear }
            }
            MinFilter::NearestMipmapLinear | MinFilter::LinearMipmapLinear => {
                let linear = p.min_filter == MinFilter::LinearMipmapLinear;
                if l >= top {
                    return Pick::One {
                        level: n - 1,
                        linear,
                    };
                }
                let d1 = floor(l);
                Pick::Two {
                    level: d1 as usize,
                    f: l - d1,
                    linear,
                }
            }
        }
    }

    /// The texel (i, j, k) of `img` after wrapping: the image's texel, its border texel, or
    /// the border colour for an index outside a borderless image.
    #[inline]
    fn fetch(&self, img: &TexImage, idx: [i64; 3], size: [i64; 3]) -> [f32; 4] {
        let dims = self.target.dims();
        let outside = (0..dims).any(|k| idx[k] < 0 || idx[k] >= size[k]);
        if outside && img.border == 0 {
            self.border
        } else {
            unorm(img.texel(idx[0], idx[1], idx[2]))
        }
    }

    /// NEAREST or LINEAR filtering of one image at the reduced coordinates.
    #[inline(always)]
    fn filter(&self, img: &TexImage, linear: bool, st: [f32; 3]) -> [f32; 4] {
        if linear && self.target.dims() == 2 && img.border == 0 {
            if let Some(c) = self.linear_2d(img, st[0], st[1]) {
                return c;
            }
        }
        self.filter_any(img, linear, st)
    }

    /// `filter` for every target, border and filter: the loop over dimensions and corners.
    #[inline(never)]
    fn filter_any(&self, img: &TexImage, linear: bool, st: [f32; 3]) -> [f32; 4] {
        let dims = self.target.dims();
        let p = &self.params;
        let size = [img.width as i64, img.height as i64, img.depth as i64];
        let mut i0 = [0i64; 3];
        let mut i1 = [0i64; 3];
        let mut w = [0f32; 3];
        for k in 0..dims {
            if linear {
                let (wk, lo, hi) = linear_axis(st[k], size[k], p.wrap[k]);
                (w[k], i0[k], i1[k]) = (wk, lo, hi);
            } else {
                let u = reduce(st[k], p.wrap[k]) * size[k] as f32;
                i0[k] = wrap_index(floor(u) as i64, size[k], p.wrap[k], false);
            }
        }
        if !linear {
            return self.fetch(img, i0, size);
        }
        let mut out = [0f32; 4];
        // 2, 4 or 8 texels weighted by the products of (1 − α or α) per dimension.
        for corner in 0..1usize << dims {
            let mut idx = [0i64; 3];
            let mut weight = 1.0;
            for k in 0..dims {
                let hi = corner >> k & 1 == 1;
                idx[k] = if hi { i1[k] } else { i0[k] };
                weight *= if hi { w[k] } else { 1.0 - w[k] };
            }
            let t = self.fetch(img, idx, size);
            for c in 0..4 {
                out[c] += weight * t[c];
            }
        }
        out
    }

    /// `filter`'s LINEAR for a 2D borderless image whose four texels all lie inside it,
    /// unrolled: the same indices, weights ((1 − α)(1 − β), α(1 − β), (1 − α)β, αβ) and sums
    /// in the same order, so the same colour. None when a texel is outside (the border
    /// colour's case, which the general loop handles).
    #[inline(always)]
    fn linear_2d(&self, img: &TexImage, s: f32, t: f32) -> Option<[f32; 4]> {
        let (w, h) = (img.width as i64, img.height as i64);
        let (a, i0, i1) = linear_axis(s, w, self.params.wrap[0]);
        let (b, j0, j1) = linear_axis(t, h, self.params.wrap[1]);
        // (One unsigned comparison an index: a negative one wraps to a huge value.)
        let inside = |i: i64, n: i64| (i as u64) < n as u64;
        if !(inside(i0, w) && inside(i1, w) && inside(j0, h) && inside(j1, h)) {
            return None;
        }
        let offsets = [j0 * w + i0, j0 * w + i1, j1 * w + i0, j1 * w + i1].map(|o| o as usize);
        let weights = (a, b);
        match img.unorm_texels() {
            Some(u) => bilinear(offsets, weights, |o| u.get(o).copied()),
            None => {
                let texels = img.texels();
                bilinear(offsets, weights, |o| texels.get(o).map(|&t| unorm_vec(t)))
            }
        }
    }
}

/// The weighted sum of the texels at `offsets` (i0j0, i1j0, i0j1, i1j1) as `at` reads
/// them, with weights (α, β): ((1 − α)(1 − β), α(1 − β), (1 − α)β, αβ).
#[inline(always)]
pub(super) fn bilinear(
    offsets: [usize; 4],
    (a, b): (f32, f32),
    at: impl Fn(usize) -> Option<Vec4>,
) -> Option<[f32; 4]> {
    let [t00, t10, t01, t11] = [
        at(offsets[0])?,
        at(offsets[1])?,
        at(offsets[2])?,
        at(offsets[3])?,
    ];
    let (na, nb) = (1.0 - a, 1.0 - b);
    // (Every product is ≥ 0, so starting the sum at the first one is starting it at 0.)
    let sum = t00 * (na * nb) + t10 * (a * nb) + t01 * (na * b) + t11 * (a * b);
    Some(sum.to_array())
}

/// One dimension of a LINEAR filter (section 3.8.8): the weight α = frac(u − ½) and the
/// wrapped indices i0 = ⌊u − ½⌋, i1 = i0 + 1, for the coordinate `s` of an image `size`
/// texels wide.
#[inline(always)]
fn linear_axis(s: f32, size: i64, wrap: Wrap) -> (f32, i64, i64) {
    if wrap == Wrap::Repeat {
        // The common case apart: `reduce` leaves u in [0, size], so i0 in [−1, size − 1]
        // and i1 in [0, size], which wrap to size − 1 and 0 at the ends (`wrap_index`).
        let x = reduce(s, Wrap::Repeat) * size as f32 - 0.5;
        let (f, i) = floor_index(x);
        let i0 = if i < 0 { size - 1 } else { i };
        let i1 = if i + 1 >= size { 0 } else { i + 1 };
        return (x - f, i0, i1);
    }
    let x = reduce(s, wrap) * size as f32 - 0.5;
    let (f, i) = floor_index(x);
    (
        x - f,
        wrap_index(i, size, wrap, true),
        wrap_index(i + 1, size, wrap, true),
    )
}

/// (⌊x⌋, ⌊x⌋ as an integer) for a finite or infinite x, as (`floor(x)`, `floor(x) as i64`)
/// give them, but for |x| < 2^22 without the float-to-integer conversions' saturation checks:
/// x + 1.5·2^23 rounds x to the nearest integer n (ties to even) and holds n in its low
/// mantissa bits, one less when n > x. (⌊x⌋ = 0 comes out +0 where `floor` keeps −0's sign:
/// equal as numbers, and x − ⌊x⌋ is the weight either way but for −0, which `linear_axis`'s
/// x = u − ½ never is.)
#[inline(always)]
fn floor_index(x: f32) -> (f32, i64) {
    if x.abs() < 4_194_304.0 {
        let m = x + ROUND;
        let n = m - ROUND;
        let i = m.to_bits() as i64 - ROUND.to_bits() as i64;
        if n > x {
            (n - 1.0, i - 1)
        } else {
            (n, i)
        }
    } else {
        let f = floor(x);
        (f, f as i64)
    }
}

/// Table 3.21: the face (0 … 5 = +X, −X, +Y, −Y, +Z, −Z) a direction selects and its (s, t).
/// Ties go to X, then Y. A zero or NaN direction picks a face and samples its (0, 0) corner
/// region (its s, t are NaN, read as 0).
pub fn cube_face(rx: f32, ry: f32, rz: f32) -> (usize, f32, f32) {
    // A NaN component (undefined in GL) counts as 0, as NaN coordinates do elsewhere.
    let z = |c: f32| if c.is_nan() { 0.0 } else { c };
    let (rx, ry, rz) = (z(rx), z(ry), z(rz));
    let (ax, ay, az) = (rx.abs(), ry.abs(), rz.abs());
    let (face, sc, tc, ma) = if ax >= ay && ax >= az {
        if rx >= 0.0 {
            (0, -rz, -ry, ax)
        } else {
            (1, rz, -ry, ax)
        }
    } else if ay >= az {
        if ry >= 0.0 {
            (2, rx, rz, ay)
        } else {
            (3, rx, -rz, ay)
        }
    } else if rz >= 0.0 {
        (4, rx, -ry, az)
    } else {
        (5, -rx, -ry, az)
    };
    (face, 0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floor_is_libm_floor_for_finite_values() {
        let mut xs = vec![
            0.0f32,
            -0.0,
            0.5,
            -0.5,
            1.0,
            -1.0,
            2.5,
            -2.5,
            8_388_607.5,
            -8_388_607.5,
        ];
        xs.extend([
            8_388_608.0,
            -8_388_609.0,
            1e30,
            -1e30,
            f32::MIN_POSITIVE,
            -f32::MIN_POSITIVE,
        ]);
        // A sweep through [-300, 300] in steps that hit integers, halves and odd fractions.
        xs.extend((-24_000..24_000).map(|k| k as f32 * 0.0125));
        for x in xs {
            assert_eq!(floor(x).to_bits(), x.floor().to_bits(), "floor({x:e})");
        }
    }

    #[test]
    fn the_repeat_axis_is_the_general_one() {
        let general = |s: f32, size: i64| {
            let x = reduce(s, Wrap::Repeat) * size as f32 - 0.5;
            let (f, i) = floor_index(x);
            let wrap = |i| wrap_index(i, size, Wrap::Repeat, true);
            (x - f, wrap(i), wrap(i + 1))
        };
        for size in [1, 2, 3, 7, 64, 128, 1000, 4096] {
            let mut s = -9.0f32;
            while s < 9.0 {
                for s in [s, s.next_up(), s.next_down(), -1e-9, 1e-9, -0.0, 1e7, -1e7] {
                    assert_eq!(
                        linear_axis(s, size, Wrap::Repeat),
                        general(s, size),
                        "s {s} size {size}"
                    );
                }
                s += 0.0371;
            }
        }
    }

    #[test]
    fn floor_index_is_floor_and_its_integer() {
        let mut values = vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.5,
            -1.5,
            2.5,
            4_194_303.5,
            -4_194_303.5,
        ];
        values.extend([4_194_304.0, -4_194_304.0, 1e30, -1e30, f32::INFINITY]);
        values.extend([
            f32::NEG_INFINITY,
            f32::MAX,
            -f32::MIN_POSITIVE,
            1e-40,
            -1e-40,
        ]);
        let mut x = -70_000.0f32;
        while x < 70_000.0 {
            values.extend([x, x.next_up(), x.next_down()]);
            x += 1.37;
        }
        for k in -20_000i32..20_000 {
            let h = k as f32 * 0.5;
            values.extend([h, h.next_up(), h.next_down()]);
        }
        for x in values {
            let (f, i) = floor_index(x);
            assert_eq!(f, x.floor(), "floor of {x}");
            assert_eq!(i, x.floor() as i64, "index of {x}");
        }
    }

    #[test]
    fn the_unorm_table_is_the_division() {
        for k in 0..=255u8 {
            assert_eq!(UNORM[k as usize].to_bits(), (k as f32 / 255.0).to_bits());
        }
    }
}
