//! The texture targets (1D, 2D, 3D, cube map) and their size limits: the ground floor the
//! rest of the texture unit (and the enable decoding of `state::enums`) stands on.

use crate::error::{GlError, GlResult};
use crate::gl::*;

/// The four texture targets (a texture unit has one binding and one enable for each).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Target {
    Tex1D,
    Tex2D,
    Tex3D,
    CubeMap,
}

/// GL_MAX_TEXTURE_SIZE (1D, 2D, cube faces): 4096, as llvmpipe reports 8192 and the 1.x
/// minimum is 64; at 4 bytes a texel a 4096² level is 64 MiB.
pub const MAX_TEXTURE_SIZE: usize = 4096;
/// GL_MAX_3D_TEXTURE_SIZE: 256 (a 256³ level is 64 MiB too).
pub const MAX_3D_TEXTURE_SIZE: usize = 256;
/// Levels a 4096 texture has (0 … 12).
pub const MAX_LEVELS: usize = 13;

impl Target {
    pub const ALL: [Target; 4] = [Target::Tex1D, Target::Tex2D, Target::Tex3D, Target::CubeMap];

    pub fn from_gl(v: u32) -> GlResult<Target> {
        Ok(match v {
            GL_TEXTURE_1D => Target::Tex1D,
            GL_TEXTURE_2D => Target::Tex2D,
            GL_TEXTURE_3D => Target::Tex3D,
            GL_TEXTURE_CUBE_MAP => Target::CubeMap,
            _ => return Err(GlError::bad_enum("texture target", v)),
        })
    }

    pub fn to_gl(self) -> u32 {
        match self {
            Target::Tex1D => GL_TEXTURE_1D,
            Target::Tex2D => GL_TEXTURE_2D,
            Target::Tex3D => GL_TEXTURE_3D,
            Target::CubeMap => GL_TEXTURE_CUBE_MAP,
        }
    }

    pub fn index(self) -> usize {
        self as usize
    }

    /// How many coordinates address an image of the target (cube faces are 2D).
    pub fn dims(self) -> usize {
        match self {
            Target::Tex1D => 1,
            Target::Tex2D | Target::CubeMap => 2,
            Target::Tex3D => 3,
        }
    }

    pub fn faces(self) -> usize {
        if self == Target::CubeMap {
            6
        } else {
            1
        }
    }

    pub fn max_size(self) -> usize {
        if self == Target::Tex3D {
            MAX_3D_TEXTURE_SIZE
        } else {
            MAX_TEXTURE_SIZE
        }
    }

    /// Number of levels a maximal texture of the target has.
    pub fn max_levels(self) -> usize {
        self.max_size().trailing_zeros() as usize + 1
    }
}
