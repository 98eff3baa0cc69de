//! The texture environment of one unit (section 3.8.13, Tables 3.22/3.23 and the 1.3
//! COMBINE functions with the ARB_texture_env_crossbar sources of 1.4).

use glam::{BVec4A, Vec4};

use super::format::BaseFormat;
use crate::error::{GlError, GlResult};
use crate::gl::*;
use crate::gl_enum::gl_enum;

gl_enum!(EnvMode, "texture environment mode" {
    Modulate = GL_MODULATE,
    Decal = GL_DECAL,
    Blend = GL_BLEND,
    Replace = GL_REPLACE,
    Add = GL_ADD,
    Combine = GL_COMBINE,
});

gl_enum!(
    /// COMBINE_RGB functions (COMBINE_ALPHA takes all but the DOT3 ones).
    CombineFn, "texture combine function" {
        Replace = GL_REPLACE,
        Modulate = GL_MODULATE,
        Add = GL_ADD,
        AddSigned = GL_ADD_SIGNED,
        Interpolate = GL_INTERPOLATE,
        Subtract = GL_SUBTRACT,
        Dot3Rgb = GL_DOT3_RGB,
        Dot3Rgba = GL_DOT3_RGBA,
    }
);

gl_enum!(Operand, "texture combine operand" {
    SrcColor = GL_SRC_COLOR,
    OneMinusSrcColor = GL_ONE_MINUS_SRC_COLOR,
    SrcAlpha = GL_SRC_ALPHA,
    OneMinusSrcAlpha = GL_ONE_MINUS_SRC_ALPHA,
});

/// A combiner source.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// This unit's texture.
    Texture,
    /// Unit n's texture (crossbar).
    TextureUnit(usize),
    Constant,
    PrimaryColor,
    Previous,
}

impl Source {
    pub fn from_gl(v: u32, units: usize) -> GlResult<Source> {
        Ok(match v {
            GL_TEXTURE => Source::Texture,
            GL_CONSTANT => Source::Constant,
            GL_PRIMARY_COLOR => Source::PrimaryColor,
            GL_PREVIOUS => Source::Previous,
            n if (GL_TEXTURE0..GL_TEXTURE0 + units as u32).contains(&n) => {
                Source::TextureUnit((n - GL_TEXTURE0) as usize)
            }
            _ => return Err(GlError::bad_enum("texture combine source", v)),
        })
    }

    pub fn to_gl(self) -> u32 {
        match self {
            Source::Texture => GL_TEXTURE,
            Source::TextureUnit(n) => GL_TEXTURE0 + n as u32,
            Source::Constant => GL_CONSTANT,
            Source::PrimaryColor => GL_PRIMARY_COLOR,
            Source::Previous => GL_PREVIOUS,
        }
    }
}

/// One unit's environment (table 6.19).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexEnv {
    pub mode: EnvMode,
    pub color: [f32; 4],
    pub combine_rgb: CombineFn,
    pub combine_alpha: CombineFn,
    pub source_rgb: [Source; 3],
    pub source_alpha: [Source; 3],
    pub operand_rgb: [Operand; 3],
    pub operand_alpha: [Operand; 3],
    pub rgb_scale: f32,
    pub alpha_scale: f32,
    /// The unit's TEXTURE_LOD_BIAS (GL_TEXTURE_FILTER_CONTROL, 1.4).
    pub lod_bias: f32,
}

impl Default for TexEnv {
    fn default() -> Self {
        TexEnv {
            mode: EnvMode::Modulate,
            color: [0.0; 4],
            combine_rgb: CombineFn::Modulate,
            combine_alpha: CombineFn::Modulate,
            source_rgb: [Source::Texture, Source::Previous, Source::Constant],
            source_alpha: [Source::Texture, Source::Previous, Source::Constant],
            operand_rgb: [Operand::SrcColor, Operand::SrcColor, Operand::SrcAlpha],
            operand_alpha: [Operand::SrcAlpha; 3],
            rgb_scale: 1.0,
            alpha_scale: 1.0,
            lod_bias: 0.0,
        }
    }
}

/// One glTexEnv setting, decoded (GL_TEXTURE_ENV_COLOR needs the vector forms).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum EnvParam {
    Mode(EnvMode),
    Color([f32; 4]),
    CombineRgb(CombineFn),
    CombineAlpha(CombineFn),
    SourceRgb(usize, Source),
    SourceAlpha(usize, Source),
    OperandRgb(usize, Operand),
    OperandAlpha(usize, Operand),
    RgbScale(f32),
    AlphaScale(f32),
    LodBias(f32),
}

impl EnvParam {
    /// Decodes glTexEnv(target, pname, v) for a context with `units` texture units.
    pub fn scalar(target: u32, pname: u32, v: f64, units: usize) -> GlResult<EnvParam> {
        let e = v as i64 as u32;
        if target == GL_TEXTURE_FILTER_CONTROL {
            return match pname {
                GL_TEXTURE_LOD_BIAS => Ok(EnvParam::LodBias(v as f32)),
                _ => Err(GlError::bad_enum(
                    "GL_TEXTURE_FILTER_CONTROL parameter",
                    pname,
                )),
            };
        }
        if target != GL_TEXTURE_ENV {
            return Err(GlError::bad_enum("glTexEnv target", target));
        }
        let scale = || {
            if v == 1.0 || v == 2.0 || v == 4.0 {
                Ok(v as f32)
            } else {
                Err(GlError::invalid_value(format!(
                    "GL_RGB_SCALE / GL_ALPHA_SCALE must be 1, 2 or 4, not {v}"
                )))
            }
        };
        let alpha_operand = || {
            let o = Operand::from_gl(e)?;
            if matches!(o, Operand::SrcAlpha | Operand::OneMinusSrcAlpha) {
                Ok(o)
            } else {
                Err(GlError::bad_enum("alpha combine operand", e))
            }
        };
        Ok(match pname {
            GL_TEXTURE_ENV_MODE => EnvParam::Mode(EnvMode::from_gl(e)?),
            GL_COMBINE_RGB => EnvParam::CombineRgb(CombineFn::from_gl(e)?),
            GL_COMBINE_ALPHA => {
                let f = CombineFn::from_gl(e)?;
                if matches!(f, CombineFn::Dot3Rgb | CombineFn::Dot3Rgba) {
                    return Err(GlError::bad_enum("GL_COMBINE_ALPHA function", e));
                }
                EnvParam::CombineAlpha(f)
            }
            GL_SOURCE0_RGB..=GL_SOURCE2_RGB => EnvParam::SourceRgb(
                (pname - GL_SOURCE0_RGB) as usize,
                Source::from_gl(e, units)?,
            ),
            GL_SOURCE0_ALPHA..=GL_SOURCE2_ALPHA => EnvParam::SourceAlpha(
                (pname - GL_SOURCE0_ALPHA) as usize,
                Source::from_gl(e, units)?,
            ),
            GL_OPERAND0_RGB..=GL_OPERAND2_RGB => {
                EnvParam::OperandRgb((pname - GL_OPERAND0_RGB) as usize, Operand::from_gl(e)?)
            }
            GL_OPERAND0_ALPHA..=GL_OPERAND2_ALPHA => {
                EnvParam::OperandAlpha((pname - GL_OPERAND0_ALPHA) as usize, alpha_operand()?)
            }
            GL_RGB_SCALE => EnvParam::RgbScale(scale()?),
            GL_ALPHA_SCALE => EnvParam::AlphaScale(scale()?),
            GL_TEXTURE_ENV_COLOR => {
                return Err(GlError::invalid_enum(
                    "GL_TEXTURE_ENV_COLOR takes four values (glTexEnv*v)",
                ))
            }
            _ => return Err(GlError::bad_enum("texture environment parameter", pname)),
        })
    }
}

impl TexEnv {
    pub fn set(&mut self, p: EnvParam) {
        match p {
            EnvParam::Mode(m) => self.mode = m,
            // Section 3.8.13: the environment colour is clamped to [0, 1] at specification.
            EnvParam::Color(c) => {
                self.color = c.map(|x| if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) })
            }
            EnvParam::CombineRgb(f) => self.combine_rgb = f,
            EnvParam::CombineAlpha(f) => self.combine_alpha = f,
            EnvParam::SourceRgb(i, s) => self.source_rgb[i] = s,
            EnvParam::SourceAlpha(i, s) => self.source_alpha[i] = s,
            EnvParam::OperandRgb(i, o) => self.operand_rgb[i] = o,
            EnvParam::OperandAlpha(i, o) => self.operand_alpha[i] = o,
            EnvParam::RgbScale(s) => self.rgb_scale = s,
            EnvParam::AlphaScale(s) => self.alpha_scale = s,
            EnvParam::LodBias(b) => self.lod_bias = b,
        }
    }

    /// glGetTexEnv: (values, whether they are enums).
    pub fn get(&self, target: u32, pname: u32) -> GlResult<(Vec<f64>, bool)> {
        let e = |v: u32| Ok((vec![v as f64], true));
        let f = |v: f32| Ok((vec![v as f64], false));
        if target == GL_TEXTURE_FILTER_CONTROL {
            return match pname {
                GL_TEXTURE_LOD_BIAS => f(self.lod_bias),
                _ => Err(GlError::bad_enum(
                    "GL_TEXTURE_FILTER_CONTROL parameter",
                    pname,
                )),
            };
        }
        if target != GL_TEXTURE_ENV {
            return Err(GlError::bad_enum("glGetTexEnv target", target));
        }
        match pname {
            GL_TEXTURE_ENV_MODE => e(self.mode.to_gl()),
            GL_TEXTURE_ENV_COLOR => Ok((self.color.map(|c| c as f64).to_vec(), false)),
            GL_COMBINE_RGB => e(self.combine_rgb.to_gl()),
            GL_COMBINE_ALPHA => e(self.combine_alpha.to_gl()),
            GL_SOURCE0_RGB..=GL_SOURCE2_RGB => {
                e(self.source_rgb[(pname - GL_SOURCE0_RGB) as usize].to_gl())
            }
            GL_SOURCE0_ALPHA..=GL_SOURCE2_ALPHA => {
                e(self.source_alpha[(pname - GL_SOURCE0_ALPHA) as usize].to_gl())
            }
            GL_OPERAND0_RGB..=GL_OPERAND2_RGB => {
                e(self.operand_rgb[(pname - GL_OPERAND0_RGB) as usize].to_gl())
            }
            GL_OPERAND0_ALPHA..=GL_OPERAND2_ALPHA => {
                e(self.operand_alpha[(pname - GL_OPERAND0_ALPHA) as usize].to_gl())
            }
            GL_RGB_SCALE => f(self.rgb_scale),
            GL_ALPHA_SCALE => f(self.alpha_scale),
            _ => Err(GlError::bad_enum("texture environment parameter", pname)),
        }
    }

    /// The unit's output colour: Cf = `prev` (the previous unit's output, the primary colour
    /// for unit 0), Cs = `tex` in the expanded layout of `base`; `textures[n]` is unit n's
    /// texture colour if it is enabled (the crossbar). None when a crossbar source names a
    /// unit without texture: the unit then passes `prev` on, as if it were disabled.
    #[inline]
    pub fn apply(
        &self,
        base: BaseFormat,
        tex: [f32; 4],
        prev: [f32; 4],
        primary: [f32; 4],
        textures: &[Option<[f32; 4]>],
    ) -> Option<[f32; 4]> {
        let [rf, gf, bf, af] = prev;
        let cf = [rf, gf, bf];
        let ct = [tex[0], tex[1], tex[2]];
        let at = tex[3];
        let (col, alp) = (base.has_color(), base.has_alpha());
        let cc = [self.color[0], self.color[1], self.color[2]];
        let ac = self.color[3];
        let (c, a) = match self.mode {
            EnvMode::Replace => (if col { ct } else { cf }, if alp { at } else { af }),
            EnvMode::Modulate => (
                if col {
                    [0, 1, 2].map(|k| cf[k] * ct[k])
                } else {
                    cf
                },
                if alp { af * at } else { af },
            ),
            // DECAL is undefined for the formats without RGB; softgl passes the fragment on.
            EnvMode::Decal => match base {
                BaseFormat::Rgb => (ct, af),
                BaseFormat::Rgba => ([0, 1, 2].map(|k| cf[k] * (1.0 - at) + ct[k] * at), af),
                _ => (cf, af),
            },
            EnvMode::Blend => (
                if col {
                    [0, 1, 2].map(|k| cf[k] * (1.0 - ct[k]) + cc[k] * ct[k])
                } else {
                    cf
                },
                if base == BaseFormat::Intensity {
                    af * (1.0 - at) + ac * at
                } else if alp {
                    af * at
                } else {
                    af
                },
            ),
            EnvMode::Add => (
                if col {
                    [0, 1, 2].map(|k| cf[k] + ct[k])
                } else {
                    cf
                },
                if base == BaseFormat::Intensity {
                    af + at
                } else if alp {
                    af * at
                } else {
                    af
                },
            ),
            EnvMode::Combine => return self.combine(tex, prev, primary, textures),
        };
        Some([c[0], c[1], c[2], a].map(|x| x.clamp(0.0, 1.0)))
    }

    /// `apply` of one unit alone (no crossbar; the primary colour is `prev`) for four
    /// fragments in vectors: MODULATE and REPLACE lane by lane — the same products and
    /// clamps, NaN kept as the scalar clamp keeps it — the other modes through `apply`.
    /// `prev` where `apply` gives None.
    #[inline(always)]
    pub fn apply_four(&self, base: BaseFormat, tex: [Vec4; 4], prev: [Vec4; 4]) -> [Vec4; 4] {
        let (col, alp) = (base.has_color(), base.has_alpha());
        let mask = BVec4A::new(col, col, col, alp);
        // (The mode decided once for the four, each arm a loop of its own.)
        match self.mode {
            // (x · 1 is x, so the channels a format lacks pass through.)
            EnvMode::Modulate => std::array::from_fn(|k| {
                clamp_keeping_nan(prev[k] * Vec4::select(mask, tex[k], Vec4::ONE))
            }),
            EnvMode::Replace => {
                std::array::from_fn(|k| clamp_keeping_nan(Vec4::select(mask, tex[k], prev[k])))
            }
            _ => std::array::from_fn(|k| {
                let (t, p) = (tex[k].to_array(), prev[k].to_array());
                let c = self.apply(base, t, p, p, &[]);
                c.map_or(prev[k], Vec4::from_array)
            }),
        }
    }

    /// COMBINE (section 3.8.13, Table 3.24 and 3.25).
    fn combine(
        &self,
        tex: [f32; 4],
        prev: [f32; 4],
        primary: [f32; 4],
        textures: &[Option<[f32; 4]>],
    ) -> Option<[f32; 4]> {
        let source = |s: Source| -> Option<[f32; 4]> {
            Some(match s {
                Source::Texture => tex,
                Source::TextureUnit(n) => textures.get(n).copied().flatten()?,
                Source::Constant => self.color,
                Source::PrimaryColor => primary,
                Source::Previous => prev,
            })
        };
        let mut arg_rgb = [[0f32; 3]; 3];
        let mut arg_a = [0f32; 3];
        for i in 0..3 {
            let c = source(self.source_rgb[i])?;
            arg_rgb[i] = match self.operand_rgb[i] {
                Operand::SrcColor => [c[0], c[1], c[2]],
                Operand::OneMinusSrcColor => [1.0 - c[0], 1.0 - c[1], 1.0 - c[2]],
                Operand::SrcAlpha => [c[3]; 3],
                Operand::OneMinusSrcAlpha => [1.0 - c[3]; 3],
            };
            let a = source(self.source_alpha[i])?[3];
            arg_a[i] = match self.operand_alpha[i] {
                Operand::OneMinusSrcAlpha | Operand::OneMinusSrcColor => 1.0 - a,
                _ => a,
            };
        }
        let f = |func: CombineFn, a0: f32, a1: f32, a2: f32| match func {
            CombineFn::Replace => a0,
            CombineFn::Modulate => a0 * a1,
            CombineFn::Add => a0 + a1,
            CombineFn::AddSigned => a0 + a1 - 0.5,
            CombineFn::Interpolate => a0 * a2 + a1 * (1.0 - a2),
            CombineFn::Subtract => a0 - a1,
            CombineFn::Dot3Rgb | CombineFn::Dot3Rgba => unreachable!("handled below"),
        };
        let [r0, r1, r2] = arg_rgb;
        let rgb: [f32; 3] = match self.combine_rgb {
            CombineFn::Dot3Rgb | CombineFn::Dot3Rgba => {
                let d = 4.0 * (0..3).map(|k| (r0[k] - 0.5) * (r1[k] - 0.5)).sum::<f32>();
                [d; 3]
            }
            func => std::array::from_fn(|k| f(func, r0[k], r1[k], r2[k])),
        };
        let rgb = rgb.map(|x| (x * self.rgb_scale).clamp(0.0, 1.0));
        // DOT3_RGBA puts the dot product in alpha too, ignoring COMBINE_ALPHA.
        let a = if self.combine_rgb == CombineFn::Dot3Rgba {
            rgb[0]
        } else {
            (f(self.combine_alpha, arg_a[0], arg_a[1], arg_a[2]) * self.alpha_scale).clamp(0.0, 1.0)
        };
        Some([rgb[0], rgb[1], rgb[2], a])
    }
}

/// `f32::clamp(x, 0.0, 1.0)` in each lane, NaN kept (and −0 kept): on SSE2 two instructions,
/// as MAXPS and MINPS return their second operand where either is NaN or both are zeros.
#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
#[inline(always)]
fn clamp_keeping_nan(c: Vec4) -> Vec4 {
    Vec4::ONE.min(Vec4::ZERO.max(c))
}

/// `f32::clamp(x, 0.0, 1.0)` in each lane, NaN kept (where glam's min and max are not SSE's).
#[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
#[inline(always)]
fn clamp_keeping_nan(c: Vec4) -> Vec4 {
    let low = Vec4::select(c.cmplt(Vec4::ZERO), Vec4::ZERO, c);
    Vec4::select(low.cmpgt(Vec4::ONE), Vec4::ONE, low)
}

#[cfg(test)]
mod tests {
    use glam::Vec4;

    use super::super::format::BaseFormat;
    use super::{EnvMode, TexEnv};

    /// `apply_four` is `apply` bit for bit (NaN for NaN): every mode but COMBINE (which `apply_vec` is not
    /// asked for) on every base format, colours in and beyond [0, 1], −0, NaN and ±∞.
    #[test]
    fn the_vector_environment_is_the_scalar_one() {
        use BaseFormat::*;
        let values = [
            0.0,
            -0.0,
            0.25,
            1.0,
            1.5,
            -0.5,
            f32::NAN,
            f32::INFINITY,
            -f32::INFINITY,
        ];
        let modes = [
            EnvMode::Modulate,
            EnvMode::Replace,
            EnvMode::Decal,
            EnvMode::Blend,
            EnvMode::Add,
        ];
        let mut checked = 0;
        for mode in modes {
            let env = TexEnv {
                mode,
                color: [0.2, 0.4, 0.6, 0.8],
                ..TexEnv::default()
            };
            for base in [Alpha, Luminance, LuminanceAlpha, Intensity, Rgb, Rgba] {
                for (i, &a) in values.iter().enumerate() {
                    for (j, &b) in values.iter().enumerate() {
                        let tex = [a, b, values[(i + j) % 9], values[(i * 2 + j) % 9]];
                        let prev = [b, values[(i + 3) % 9], a, values[(j + 5) % 9]];
                        let scalar = env.apply(base, tex, prev, prev, &[]).unwrap_or(prev);
                        let vector =
                            env.apply_four(base, [Vec4::from(tex); 4], [Vec4::from(prev); 4]);
                        // (Bit for bit but for which NaN: pixels read every NaN as 0.)
                        let bits =
                            |c: [f32; 4]| c.map(|x| if x.is_nan() { 1 } else { x.to_bits() });
                        assert_eq!(
                            bits(vector[3].to_array()),
                            bits(scalar),
                            "{mode:?} {base:?} tex {tex:?} prev {prev:?}"
                        );
                        checked += 1;
                    }
                }
            }
        }
        assert_eq!(checked, 5 * 6 * 81);
    }
}
