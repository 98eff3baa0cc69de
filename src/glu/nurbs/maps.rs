//! What a gluNurbsCurve / gluNurbsSurface / gluPwlCurve type names: the evaluator map it
//! stands for (GLU draws through GL's own maps) and how many floats a control point has.

use crate::gl::*;

/// A curve or surface type, decoded once at the C boundary.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MapType {
    /// The GL map target (GL_MAP1_* / GL_MAP2_*) or GLU_MAP1_TRIM_2/3.
    pub target: u32,
    /// Floats per control point.
    pub dim: usize,
    pub role: Role,
}

/// What a map contributes to each vertex.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// The position: three coordinates, or four homogeneous ones.
    Position,
    Normal,
    Color,
    /// Colour index: accepted, and evaluated by GL in renderer mode (softgl is RGBA).
    Index,
    TexCoord,
    /// A trimming curve in the (u, v) domain: two coordinates or three homogeneous ones.
    Trim,
}

fn role_dim(target: u32, curve: bool) -> Option<(Role, usize)> {
    let base = if curve {
        GL_MAP1_COLOR_4
    } else {
        GL_MAP2_COLOR_4
    };
    // GL_MAP{1,2}_COLOR_4 … _VERTEX_4 are consecutive in both families (0x0D90…/0x0DB0…).
    Some(match target.checked_sub(base)? {
        0 => (Role::Color, 4),
        1 => (Role::Index, 1),
        2 => (Role::Normal, 3),
        3 => (Role::TexCoord, 1),
        4 => (Role::TexCoord, 2),
        5 => (Role::TexCoord, 3),
        6 => (Role::TexCoord, 4),
        7 => (Role::Position, 3),
        8 => (Role::Position, 4),
        _ => return None,
    })
}

impl MapType {
    /// A gluNurbsCurve / gluPwlCurve type: GL_MAP1_* or a trim type.
    pub fn curve(target: u32) -> Option<MapType> {
        let (role, dim) = match target {
            GLU_MAP1_TRIM_2 => (Role::Trim, 2),
            GLU_MAP1_TRIM_3 => (Role::Trim, 3),
            _ => role_dim(target, true)?,
        };
        Some(MapType { target, dim, role })
    }

    /// A gluNurbsSurface type: GL_MAP2_*.
    pub fn surface(target: u32) -> Option<MapType> {
        let (role, dim) = role_dim(target, false)?;
        Some(MapType { target, dim, role })
    }

    /// Whether the coordinates are homogeneous (the last one divides the others).
    pub fn rational(self) -> bool {
        matches!(
            self.target,
            GL_MAP1_VERTEX_4 | GL_MAP2_VERTEX_4 | GLU_MAP1_TRIM_3
        )
    }
}
