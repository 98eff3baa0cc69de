//! Per-object texture parameters (glTexParameter, table 6.16) and their decoding.

use crate::error::{GlError, GlResult};
use crate::gl::*;
use crate::gl_enum::gl_enum;

gl_enum!(
    /// GL_TEXTURE_MIN_FILTER values.
    MinFilter, "texture minification filter" {
        Nearest = GL_NEAREST,
        Linear = GL_LINEAR,
        NearestMipmapNearest = GL_NEAREST_MIPMAP_NEAREST,
        LinearMipmapNearest = GL_LINEAR_MIPMAP_NEAREST,
        NearestMipmapLinear = GL_NEAREST_MIPMAP_LINEAR,
        LinearMipmapLinear = GL_LINEAR_MIPMAP_LINEAR,
    }
);

gl_enum!(
    /// GL_TEXTURE_MAG_FILTER values.
    MagFilter, "texture magnification filter" {
        Nearest = GL_NEAREST,
        Linear = GL_LINEAR,
    }
);

gl_enum!(
    /// GL_TEXTURE_WRAP_S/T/R values.
    Wrap, "texture wrap mode" {
        Repeat = GL_REPEAT,
        Clamp = GL_CLAMP,
        ClampToEdge = GL_CLAMP_TO_EDGE,
        ClampToBorder = GL_CLAMP_TO_BORDER,
        MirroredRepeat = GL_MIRRORED_REPEAT,
    }
);

impl MinFilter {
    /// Whether the filter reads more than the base level (section 3.8.10's completeness).
    pub fn uses_mipmaps(self) -> bool {
        !matches!(self, MinFilter::Nearest | MinFilter::Linear)
    }
}

/// Largest |TEXTURE_LOD_BIAS| sum softgl applies (GL_MAX_TEXTURE_LOD_BIAS).
pub const MAX_LOD_BIAS: f32 = 16.0;

/// The per-object state (table 6.16).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexParams {
    pub min_filter: MinFilter,
    pub mag_filter: MagFilter,
    /// S, T, R.
    pub wrap: [Wrap; 3],
    /// As given (clamped to [0, 1] as the spec clamps it at specification).
    pub border_color: [f32; 4],
    pub min_lod: f32,
    pub max_lod: f32,
    pub base_level: i32,
    pub max_level: i32,
    /// Per-object TEXTURE_LOD_BIAS (1.4), added to the unit's.
    pub lod_bias: f32,
    pub generate_mipmap: bool,
    pub priority: f32,
}

impl Default for TexParams {
    fn default() -> Self {
        TexParams {
            min_filter: MinFilter::NearestMipmapLinear,
            mag_filter: MagFilter::Linear,
            wrap: [Wrap::Repeat; 3],
            border_color: [0.0; 4],
            min_lod: -1000.0,
            max_lod: 1000.0,
            base_level: 0,
            max_level: 1000,
            lod_bias: 0.0,
            generate_mipmap: false,
            priority: 1.0,
        }
    }
}

/// One glTexParameter setting, decoded.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TexParam {
    MinFilter(MinFilter),
    MagFilter(MagFilter),
    Wrap(usize, Wrap),
    BorderColor([f32; 4]),
    MinLod(f32),
    MaxLod(f32),
    BaseLevel(i32),
    MaxLevel(i32),
    LodBias(f32),
    GenerateMipmap(bool),
    Priority(f32),
}

impl TexParam {
    /// A scalar parameter from its pname and value (the vector forms pass their first
    /// value; GL_TEXTURE_BORDER_COLOR needs `border_color`).
    pub fn scalar(pname: u32, v: f64) -> GlResult<TexParam> {
        let as_enum = || v as i64 as u32;
        Ok(match pname {
            GL_TEXTURE_MIN_FILTER => TexParam::MinFilter(MinFilter::from_gl(as_enum())?),
            GL_TEXTURE_MAG_FILTER => TexParam::MagFilter(MagFilter::from_gl(as_enum())?),
            GL_TEXTURE_WRAP_S => TexParam::Wrap(0, Wrap::from_gl(as_enum())?),
            GL_TEXTURE_WRAP_T => TexParam::Wrap(1, Wrap::from_gl(as_enum())?),
            GL_TEXTURE_WRAP_R => TexParam::Wrap(2, Wrap::from_gl(as_enum())?),
            GL_TEXTURE_MIN_LOD => TexParam::MinLod(v as f32),
            GL_TEXTURE_MAX_LOD => TexParam::MaxLod(v as f32),
            GL_TEXTURE_BASE_LEVEL | GL_TEXTURE_MAX_LEVEL => {
                if v < 0.0 || v.is_nan() {
                    return Err(GlError::invalid_value(format!(
                        "GL_TEXTURE_BASE_LEVEL/MAX_LEVEL must not be negative ({v})"
                    )));
                }
                let level = v.round().min(i32::MAX as f64) as i32;
                if pname == GL_TEXTURE_BASE_LEVEL {
                    TexParam::BaseLevel(level)
                } else {
                    TexParam::MaxLevel(level)
                }
            }
            GL_TEXTURE_LOD_BIAS => TexParam::LodBias(v as f32),
            GL_GENERATE_MIPMAP => TexParam::GenerateMipmap(v != 0.0),
            GL_TEXTURE_PRIORITY => TexParam::Priority(v as f32),
            GL_TEXTURE_BORDER_COLOR => {
                return Err(GlError::invalid_enum(
                    "GL_TEXTURE_BORDER_COLOR takes four values (glTexParameter*v)",
                ))
            }
            _ => return Err(GlError::bad_enum("texture parameter", pname)),
        })
    }

    pub fn border_color(c: [f32; 4]) -> TexParam {
        TexParam::BorderColor(c)
    }
}

impl TexParams {
    pub fn set(&mut self, p: TexParam) {
        match p {
            TexParam::MinFilter(f) => self.min_filter = f,
            TexParam::MagFilter(f) => self.mag_filter = f,
            TexParam::Wrap(i, w) => self.wrap[i] = w,
            TexParam::BorderColor(c) => {
                self.border_color = c.map(|x| if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) })
            }
            TexParam::MinLod(v) => self.min_lod = v,
            TexParam::MaxLod(v) => self.max_lod = v,
            TexParam::BaseLevel(v) => self.base_level = v,
            TexParam::MaxLevel(v) => self.max_level = v,
            TexParam::LodBias(v) => self.lod_bias = v,
            TexParam::GenerateMipmap(b) => self.generate_mipmap = b,
            // Section 3.8.11: priorities are clamped to [0, 1].
            TexParam::Priority(p) => self.priority = p.clamp(0.0, 1.0),
        }
    }

    /// glGetTexParameter: (values, whether they are enums) for `pname`; None if unknown.
    pub fn get(&self, pname: u32) -> Option<(Vec<f64>, bool)> {
        let e = |v: u32| Some((vec![v as f64], true));
        let f = |v: f32| Some((vec![v as f64], false));
        match pname {
            GL_TEXTURE_MIN_FILTER => e(self.min_filter.to_gl()),
            GL_TEXTURE_MAG_FILTER => e(self.mag_filter.to_gl()),
            GL_TEXTURE_WRAP_S => e(self.wrap[0].to_gl()),
            GL_TEXTURE_WRAP_T => e(self.wrap[1].to_gl()),
            GL_TEXTURE_WRAP_R => e(self.wrap[2].to_gl()),
            GL_TEXTURE_BORDER_COLOR => Some((self.border_color.map(|c| c as f64).to_vec(), false)),
            GL_TEXTURE_MIN_LOD => f(self.min_lod),
            GL_TEXTURE_MAX_LOD => f(self.max_lod),
            GL_TEXTURE_BASE_LEVEL => Some((vec![self.base_level as f64], false)),
            GL_TEXTURE_MAX_LEVEL => Some((vec![self.max_level as f64], false)),
            GL_TEXTURE_LOD_BIAS => f(self.lod_bias),
            GL_GENERATE_MIPMAP => Some((vec![self.generate_mipmap as i32 as f64], false)),
            GL_TEXTURE_PRIORITY => f(self.priority),
            // Everything softgl holds is resident.
            GL_TEXTURE_RESIDENT => Some((vec![1.0], false)),
            _ => None,
        }
    }
}
