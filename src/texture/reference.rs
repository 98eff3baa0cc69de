//! The f64 transcription of sections 3.8.8–3.8.13 the tests compare the f32 sampler and
//! environment with. Written from the spec's formulas (texel indices from u = s · size,
//! λ level selection with b and q as the spec names them, the per-format rows of Tables
//! 3.22/3.23), sharing only texel storage and the documented NaN/∞ conventions.

use super::env::{CombineFn, EnvMode, Operand, Source, TexEnv};
use super::format::BaseFormat;
use super::image::TexImage;
use super::object::Target;
use super::params::{MagFilter, MinFilter, Wrap, MAX_LOD_BIAS};
use super::sampler::CompleteTexture;

fn clean(s: f64) -> f64 {
    if s.is_nan() {
        0.0
    } else {
        s.clamp(-1e30, 1e30)
    }
}

fn frac(x: f64) -> f64 {
    x - x.floor()
}

/// Texel index (as f64, possibly −1 or size for the border) of the spec's NEAREST rule.
fn nearest_index(s: f64, size: f64, wrap: Wrap) -> f64 {
    match wrap {
        Wrap::Repeat => (s * size).floor().rem_euclid(size),
        Wrap::Clamp => {
            let s = s.clamp(0.0, 1.0);
            (s * size).floor().min(size - 1.0)
        }
        Wrap::ClampToEdge => (s * size).floor().clamp(0.0, size - 1.0),
        Wrap::ClampToBorder => (s * size).floor().clamp(-1.0, size),
        Wrap::MirroredRepeat => {
            let m = if s.floor().rem_euclid(2.0) == 0.0 {
                frac(s)
            } else {
                1.0 - frac(s)
            };
            (m * size).floor().clamp(0.0, size - 1.0)
        }
    }
}

/// (i0, i1, α) of the spec's LINEAR rule.
fn linear_indices(s: f64, size: f64, wrap: Wrap) -> (f64, f64, f64) {
    let (u, lo, hi, repeat) = match wrap {
        Wrap::Repeat => (s * size, 0.0, 0.0, true),
        Wrap::Clamp => (s.clamp(0.0, 1.0) * size, -1.0, size, false),
        Wrap::ClampToEdge => (s * size, 0.0, size - 1.0, false),
        Wrap::ClampToBorder => (s * size, -1.0, size, false),
        Wrap::MirroredRepeat => {
            let m = if s.floor().rem_euclid(2.0) == 0.0 {
                frac(s)
            } else {
                1.0 - frac(s)
            };
            (m * size, 0.0, size - 1.0, false)
        }
    };
    let i0 = (u - 0.5).floor();
    let a = frac(u - 0.5);
    if repeat {
        (i0.rem_euclid(size), (i0 + 1.0).rem_euclid(size), a)
    } else {
        (i0.clamp(lo, hi), (i0 + 1.0).clamp(lo, hi), a)
    }
}

fn texel(tex: &CompleteTexture, img: &TexImage, idx: [f64; 3]) -> [f64; 4] {
    let dims = tex.target.dims();
    let size = [img.width as f64, img.height as f64, img.depth as f64];
    let border = (0..dims).any(|k| idx[k] < 0.0 || idx[k] >= size[k]);
    if border && img.border == 0 {
        return tex.border().map(|c| c as f64);
    }
    img.texel(idx[0] as i64, idx[1] as i64, idx[2] as i64)
        .map(|c| c as f64 / 255.0)
}

fn filter(tex: &CompleteTexture, img: &TexImage, linear: bool, st: [f64; 3]) -> [f64; 4] {
    let dims = tex.target.dims();
    let size = [img.width as f64, img.height as f64, img.depth as f64];
    let wrap = tex.params.wrap;
    if !linear {
        let mut idx = [0.0; 3];
        for k in 0..dims {
            idx[k] = nearest_index(clean(st[k]), size[k], wrap[k]);
        }
        return texel(tex, img, idx);
    }
    let l: Vec<(f64, f64, f64)> = (0..dims)
        .map(|k| linear_indices(clean(st[k]), size[k], wrap[k]))
        .collect();
    let mut out = [0.0; 4];
    // Σ over the 2^dims corners of Π (1 − α) or α, as equations 3.23–3.25 write it.
    for corner in 0..1usize << dims {
        let mut idx = [0.0; 3];
        let mut w = 1.0;
        for (k, &(i0, i1, a)) in l.iter().enumerate() {
            let hi = corner >> k & 1 == 1;
            idx[k] = if hi { i1 } else { i0 };
            w *= if hi { a } else { 1.0 - a };
        }
        let t = texel(tex, img, idx);
        for c in 0..4 {
            out[c] += w * t[c];
        }
    }
    out
}

/// Table 3.21, in f64.
fn cube(rx: f64, ry: f64, rz: f64) -> (usize, f64, f64) {
    let z = |c: f64| if c.is_nan() { 0.0 } else { c };
    let (rx, ry, rz) = (z(rx), z(ry), z(rz));
    let (ax, ay, az) = (rx.abs(), ry.abs(), rz.abs());
    let (f, sc, tc, ma) = if ax >= ay && ax >= az {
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
    (f, (sc / ma + 1.0) / 2.0, (tc / ma + 1.0) / 2.0)
}

/// Sections 3.8.8–3.8.9 for one fragment.
pub fn sample(
    tex: &CompleteTexture,
    coord: [f64; 4],
    lambda_base: f64,
    unit_bias: f64,
) -> [f64; 4] {
    let p = &tex.params;
    let [s, t, r, q] = coord;
    let (s, t, r) = (s / q, t / q, r / q);
    let lambda_base = if lambda_base.is_nan() {
        0.0
    } else {
        lambda_base
    };
    let bias = (p.lod_bias as f64 + unit_bias).clamp(-MAX_LOD_BIAS as f64, MAX_LOD_BIAS as f64);
    let mut lambda = (lambda_base + bias)
        .max(p.min_lod as f64)
        .min(p.max_lod as f64);
    if lambda.is_nan() {
        lambda = 0.0;
    }
    let (face, st) = if tex.target == Target::CubeMap {
        let (f, s, t) = cube(s, t, r);
        (f, [s, t, 0.0])
    } else {
        (0, [s, t, r])
    };
    let b = p.base_level as f64;
    let q = b + tex.level_count() as f64 - 1.0;
    let img = |d: f64| tex.level(face, (d - b) as usize);
    let nearest_mip = matches!(
        p.min_filter,
        MinFilter::NearestMipmapNearest | MinFilter::LinearMipmapNearest
    );
    let c = if p.mag_filter == MagFilter::Linear && nearest_mip {
        0.5
    } else {
        0.0
    };
    if lambda <= c {
        return filter(tex, img(b), p.mag_filter == MagFilter::Linear, st);
    }
    match p.min_filter {
        MinFilter::Nearest => filter(tex, img(b), false, st),
        MinFilter::Linear => filter(tex, img(b), true, st),
        MinFilter::NearestMipmapNearest | MinFilter::LinearMipmapNearest => {
            let d = if lambda <= 0.5 {
                b
            } else if b + lambda <= q + 0.5 {
                b + (lambda + 0.5).ceil() - 1.0
            } else {
                q
            };
            filter(
                tex,
                img(d),
                p.min_filter == MinFilter::LinearMipmapNearest,
                st,
            )
        }
        MinFilter::NearestMipmapLinear | MinFilter::LinearMipmapLinear => {
            let linear = p.min_filter == MinFilter::LinearMipmapLinear;
            if lambda >= q - b {
                return filter(tex, img(q), linear, st);
            }
            let d1 = lambda.floor() + b;
            let t1 = filter(tex, img(d1), linear, st);
            let t2 = filter(tex, img(d1 + 1.0), linear, st);
            let f = frac(lambda);
            std::array::from_fn(|k| (1.0 - f) * t1[k] + f * t2[k])
        }
    }
}

/// Table 3.22/3.23, row by row. `tex` is the expanded texel (Lt and It in R, G, B).
pub fn environment(
    env: &TexEnv,
    base: BaseFormat,
    tex: [f64; 4],
    cf: [f64; 4],
    primary: [f64; 4],
    textures: &[Option<[f64; 4]>],
) -> Option<[f64; 4]> {
    use BaseFormat::*;
    let (ct, at, lt, it) = ([tex[0], tex[1], tex[2]], tex[3], tex[0], tex[0]);
    let c3 = [cf[0], cf[1], cf[2]];
    let af = cf[3];
    let cc = [
        env.color[0] as f64,
        env.color[1] as f64,
        env.color[2] as f64,
    ];
    let ac = env.color[3] as f64;
    let each = |f: &dyn Fn(usize) -> f64| [f(0), f(1), f(2)];
    let (c, a): ([f64; 3], f64) = match (env.mode, base) {
        (EnvMode::Replace, Alpha) => (c3, at),
        (EnvMode::Replace, Luminance) => ([lt; 3], af),
        (EnvMode::Replace, LuminanceAlpha) => ([lt; 3], at),
        (EnvMode::Replace, Intensity) => ([it; 3], it),
        (EnvMode::Replace, Rgb) => (ct, af),
        (EnvMode::Replace, Rgba) => (ct, at),
        (EnvMode::Modulate, Alpha) => (c3, af * at),
        (EnvMode::Modulate, Luminance) => (each(&|k| c3[k] * lt), af),
        (EnvMode::Modulate, LuminanceAlpha) => (each(&|k| c3[k] * lt), af * at),
        (EnvMode::Modulate, Intensity) => (each(&|k| c3[k] * it), af * it),
        (EnvMode::Modulate, Rgb) => (each(&|k| c3[k] * ct[k]), af),
        (EnvMode::Modulate, Rgba) => (each(&|k| c3[k] * ct[k]), af * at),
        (EnvMode::Decal, Rgb) => (ct, af),
        (EnvMode::Decal, Rgba) => (each(&|k| c3[k] * (1.0 - at) + ct[k] * at), af),
        (EnvMode::Decal, _) => (c3, af),
        (EnvMode::Blend, Alpha) => (c3, af * at),
        (EnvMode::Blend, Luminance) => (each(&|k| c3[k] * (1.0 - lt) + cc[k] * lt), af),
        (EnvMode::Blend, LuminanceAlpha) => (each(&|k| c3[k] * (1.0 - lt) + cc[k] * lt), af * at),
        (EnvMode::Blend, Intensity) => (
            each(&|k| c3[k] * (1.0 - it) + cc[k] * it),
            af * (1.0 - it) + ac * it,
        ),
        (EnvMode::Blend, Rgb) => (each(&|k| c3[k] * (1.0 - ct[k]) + cc[k] * ct[k]), af),
        (EnvMode::Blend, Rgba) => (each(&|k| c3[k] * (1.0 - ct[k]) + cc[k] * ct[k]), af * at),
        (EnvMode::Add, Alpha) => (c3, af * at),
        (EnvMode::Add, Luminance) => (each(&|k| c3[k] + lt), af),
        (EnvMode::Add, LuminanceAlpha) => (each(&|k| c3[k] + lt), af * at),
        (EnvMode::Add, Intensity) => (each(&|k| c3[k] + it), af + it),
        (EnvMode::Add, Rgb) => (each(&|k| c3[k] + ct[k]), af),
        (EnvMode::Add, Rgba) => (each(&|k| c3[k] + ct[k]), af * at),
        (EnvMode::Combine, _) => return combine(env, tex, cf, primary, textures),
    };
    Some([c[0], c[1], c[2], a].map(|x| x.clamp(0.0, 1.0)))
}

fn combine(
    env: &TexEnv,
    tex: [f64; 4],
    prev: [f64; 4],
    primary: [f64; 4],
    textures: &[Option<[f64; 4]>],
) -> Option<[f64; 4]> {
    let src = |s: Source| -> Option<[f64; 4]> {
        match s {
            Source::Texture => Some(tex),
            Source::TextureUnit(n) => textures.get(n).copied().flatten(),
            Source::Constant => Some(env.color.map(|c| c as f64)),
            Source::PrimaryColor => Some(primary),
            Source::Previous => Some(prev),
        }
    };
    let mut rgb = [[0.0; 3]; 3];
    let mut alpha = [0.0; 3];
    for i in 0..3 {
        let c = src(env.source_rgb[i])?;
        for (k, v) in rgb[i].iter_mut().enumerate() {
            *v = match env.operand_rgb[i] {
                Operand::SrcColor => c[k],
                Operand::OneMinusSrcColor => 1.0 - c[k],
                Operand::SrcAlpha => c[3],
                Operand::OneMinusSrcAlpha => 1.0 - c[3],
            };
        }
        let a = src(env.source_alpha[i])?[3];
        alpha[i] = if env.operand_alpha[i] == Operand::SrcAlpha {
            a
        } else {
            1.0 - a
        };
    }
    let func = |f: CombineFn, a: [f64; 3]| match f {
        CombineFn::Replace => a[0],
        CombineFn::Modulate => a[0] * a[1],
        CombineFn::Add => a[0] + a[1],
        CombineFn::AddSigned => a[0] + a[1] - 0.5,
        CombineFn::Interpolate => a[0] * a[2] + a[1] * (1.0 - a[2]),
        CombineFn::Subtract => a[0] - a[1],
        CombineFn::Dot3Rgb | CombineFn::Dot3Rgba => f64::NAN,
    };
    let dot = 4.0
        * ((rgb[0][0] - 0.5) * (rgb[1][0] - 0.5)
            + (rgb[0][1] - 0.5) * (rgb[1][1] - 0.5)
            + (rgb[0][2] - 0.5) * (rgb[1][2] - 0.5));
    let scale = env.rgb_scale as f64;
    let out_rgb: [f64; 3] = match env.combine_rgb {
        CombineFn::Dot3Rgb | CombineFn::Dot3Rgba => [dot; 3],
        f => std::array::from_fn(|k| func(f, [rgb[0][k], rgb[1][k], rgb[2][k]])),
    }
    .map(|x| (x * scale).clamp(0.0, 1.0));
    let a = if env.combine_rgb == CombineFn::Dot3Rgba {
        (dot * scale).clamp(0.0, 1.0)
    } else {
        (func(env.combine_alpha, alpha) * env.alpha_scale as f64).clamp(0.0, 1.0)
    };
    Some([out_rgb[0], out_rgb[1], out_rgb[2], a])
}
