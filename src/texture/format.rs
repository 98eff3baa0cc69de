//! Texture internal formats (section 3.8.1, Table 3.15/3.16): the base format that decides
//! which components a texel has, and how an RGBA group from client memory maps onto them.
//!
//! softgl keeps every internal format at 8 bits per component (the sized formats are accepted
//! and reported as given; GL_TEXTURE_*_SIZE reports 8 for the components the base has).

use crate::error::{GlError, GlResult};
use crate::gl::*;

/// The base internal formats of Table 3.15.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BaseFormat {
    Alpha,
    Luminance,
    LuminanceAlpha,
    Intensity,
    Rgb,
    Rgba,
}

impl BaseFormat {
    /// The base of an internal format as glTexImage accepts it: 1–4 (GL 1.0's component
    /// counts), a base name, or a sized name (Table 3.16).
    pub fn from_internal(v: i32) -> GlResult<BaseFormat> {
        use BaseFormat::*;
        let u = v as u32;
        Ok(match u {
            1 => Luminance,
            2 => LuminanceAlpha,
            3 => Rgb,
            4 => Rgba,
            GL_ALPHA | GL_ALPHA4 | GL_ALPHA8 | GL_ALPHA12 | GL_ALPHA16 => Alpha,
            GL_LUMINANCE | GL_LUMINANCE4 | GL_LUMINANCE8 | GL_LUMINANCE12 | GL_LUMINANCE16 => {
                Luminance
            }
            GL_LUMINANCE_ALPHA
            | GL_LUMINANCE4_ALPHA4
            | GL_LUMINANCE6_ALPHA2
            | GL_LUMINANCE8_ALPHA8
            | GL_LUMINANCE12_ALPHA4
            | GL_LUMINANCE12_ALPHA12
            | GL_LUMINANCE16_ALPHA16 => LuminanceAlpha,
            GL_INTENSITY | GL_INTENSITY4 | GL_INTENSITY8 | GL_INTENSITY12 | GL_INTENSITY16 => {
                Intensity
            }
            GL_RGB | GL_R3_G3_B2 | GL_RGB4 | GL_RGB5 | GL_RGB8 | GL_RGB10 | GL_RGB12 | GL_RGB16 => {
                Rgb
            }
            GL_RGBA | GL_RGBA2 | GL_RGBA4 | GL_RGB5_A1 | GL_RGBA8 | GL_RGB10_A2 | GL_RGBA12
            | GL_RGBA16 => Rgba,
            _ => {
                return Err(GlError::invalid_value(format!(
                    "{v:#06x} is not a texture internal format softgl accepts"
                )))
            }
        })
    }

    /// The GLenum of the base format (GL_TEXTURE_INTERNAL_FORMAT of a proxy, GetTexImage).
    pub fn to_gl(self) -> u32 {
        match self {
            BaseFormat::Alpha => GL_ALPHA,
            BaseFormat::Luminance => GL_LUMINANCE,
            BaseFormat::LuminanceAlpha => GL_LUMINANCE_ALPHA,
            BaseFormat::Intensity => GL_INTENSITY,
            BaseFormat::Rgb => GL_RGB,
            BaseFormat::Rgba => GL_RGBA,
        }
    }

    /// Whether the texture supplies colour (Ct) to the environment (all but ALPHA).
    pub fn has_color(self) -> bool {
        self != BaseFormat::Alpha
    }

    /// Whether the texture supplies alpha (At) to the environment.
    pub fn has_alpha(self) -> bool {
        matches!(
            self,
            BaseFormat::Alpha
                | BaseFormat::LuminanceAlpha
                | BaseFormat::Intensity
                | BaseFormat::Rgba
        )
    }

    /// Table 3.15: an RGBA group (each in [0, 1]) as the texel softgl stores, expanded to
    /// the (R, G, B, A) the environment sees: L and I are replicated to R, G, B (I to A as
    /// well); components the base lacks read as 0 for colour and 1 for alpha.
    /// `zero` and `one` are the type's 0 and full value (1.0, or 255 for stored bytes).
    pub fn texel_from_rgba<T: Copy>(self, c: [T; 4], zero: T, one: T) -> [T; 4] {
        let [r, g, b, a] = c;
        match self {
            BaseFormat::Alpha => [zero, zero, zero, a],
            BaseFormat::Luminance => [r, r, r, one],
            BaseFormat::LuminanceAlpha => [r, r, r, a],
            BaseFormat::Intensity => [r, r, r, r],
            BaseFormat::Rgb => [r, g, b, one],
            BaseFormat::Rgba => [r, g, b, a],
        }
    }

    /// GL_TEXTURE_{RED,GREEN,BLUE,ALPHA,LUMINANCE,INTENSITY}_SIZE: 8 for each component the
    /// base stores, 0 otherwise.
    pub fn component_size(self, pname: u32) -> Option<i32> {
        use BaseFormat::*;
        let has = match pname {
            GL_TEXTURE_RED_SIZE | GL_TEXTURE_GREEN_SIZE | GL_TEXTURE_BLUE_SIZE => {
                matches!(self, Rgb | Rgba)
            }
            GL_TEXTURE_ALPHA_SIZE => matches!(self, Alpha | LuminanceAlpha | Rgba),
            GL_TEXTURE_LUMINANCE_SIZE => matches!(self, Luminance | LuminanceAlpha),
            GL_TEXTURE_INTENSITY_SIZE => self == Intensity,
            _ => return None,
        };
        Some(if has { 8 } else { 0 })
    }
}
