//! Texture coordinate generation (section 2.11.4) as pure functions, and the per-coordinate
//! state glTexGen sets.

use glam::{DMat4, DVec4, Vec3, Vec4};

use crate::error::{GlError, GlResult};
use crate::gl::*;
use crate::gl_enum::gl_enum;

gl_enum!(TexGenMode, "texture generation mode" {
    ObjectLinear = GL_OBJECT_LINEAR,
    EyeLinear = GL_EYE_LINEAR,
    SphereMap = GL_SPHERE_MAP,
    ReflectionMap = GL_REFLECTION_MAP,
    NormalMap = GL_NORMAL_MAP,
});

/// One of S, T, R, Q: its mode, planes and enable (table 6.17).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoordGen {
    pub enabled: bool,
    pub mode: TexGenMode,
    pub object_plane: Vec4,
    /// Stored as specified times the inverse of the modelview matrix at that time.
    pub eye_plane: Vec4,
}

/// The initial planes: S gets (1, 0, 0, 0), T (0, 1, 0, 0), R and Q zero (both planes).
pub fn default_coord_gens() -> [CoordGen; 4] {
    let plane = |i: usize| match i {
        0 => Vec4::X,
        1 => Vec4::Y,
        _ => Vec4::ZERO,
    };
    std::array::from_fn(|i| CoordGen {
        enabled: false,
        mode: TexGenMode::EyeLinear,
        object_plane: plane(i),
        eye_plane: plane(i),
    })
}

/// The coordinate index of GL_S … GL_Q.
pub fn coord_index(v: u32) -> GlResult<usize> {
    match v {
        GL_S => Ok(0),
        GL_T => Ok(1),
        GL_R => Ok(2),
        GL_Q => Ok(3),
        _ => Err(GlError::bad_enum("texture coordinate (GL_S … GL_Q)", v)),
    }
}

/// Whether `mode` may be used for coordinate `coord` (SPHERE_MAP only for S and T,
/// REFLECTION_MAP and NORMAL_MAP not for Q: GL_INVALID_ENUM otherwise).
pub fn mode_allowed(coord: usize, mode: TexGenMode) -> bool {
    match mode {
        TexGenMode::SphereMap => coord < 2,
        TexGenMode::ReflectionMap | TexGenMode::NormalMap => coord < 3,
        _ => true,
    }
}

/// EYE_PLANE at specification: (p1 p2 p3 p4) M⁻¹ with M the modelview matrix then. A
/// singular M gives a NaN-free zero plane.
pub fn eye_plane_at_specification(p: Vec4, modelview: &DMat4) -> Vec4 {
    let inv = modelview.inverse();
    // Row vector times M⁻¹ = (M⁻¹)ᵀ p.
    let v: DVec4 = inv.transpose() * p.as_dvec4();
    if v.is_finite() {
        v.as_vec4()
    } else {
        Vec4::ZERO
    }
}

/// OBJECT_LINEAR: p · x_o.
pub fn object_linear(plane: Vec4, object: Vec4) -> f32 {
    plane.dot(object)
}

/// EYE_LINEAR: p' · x_e with p' the stored (transformed) plane.
pub fn eye_linear(eye_plane: Vec4, eye: Vec4) -> f32 {
    eye_plane.dot(eye)
}

/// The reflection vector r = u − 2 n (n · u), u the unit vector from the eye to the vertex
/// (`eye` position, w divided out), n the eye-space normal.
pub fn reflection(eye: Vec4, normal: Vec3) -> Vec3 {
    let p = if eye.w != 0.0 {
        eye.truncate() / eye.w
    } else {
        eye.truncate()
    };
    let u = p.normalize_or_zero();
    u - 2.0 * normal * normal.dot(u)
}

/// SPHERE_MAP: (s, t) = (rx / m + ½, ry / m + ½), m = 2 √(rx² + ry² + (rz + 1)²). For
/// r = (0, 0, −1), where m is 0, softgl gives (½, ½).
pub fn sphere_map(eye: Vec4, normal: Vec3) -> (f32, f32) {
    let r = reflection(eye, normal);
    let m = 2.0 * (r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0)).sqrt();
    if !(m > 0.0) {
        return (0.5, 0.5);
    }
    (r.x / m + 0.5, r.y / m + 0.5)
}

/// REFLECTION_MAP: (s, t, r) = r.
pub fn reflection_map(eye: Vec4, normal: Vec3) -> Vec3 {
    reflection(eye, normal)
}

/// NORMAL_MAP: (s, t, r) = the eye-space normal.
pub fn normal_map(normal: Vec3) -> Vec3 {
    normal
}

/// The generated coordinates of a vertex (object and eye positions, eye normal) over the
/// current ones `tc`, for every enabled coordinate.
pub fn generate(gens: &[CoordGen; 4], tc: Vec4, object: Vec4, eye: Vec4, normal: Vec3) -> Vec4 {
    let mut out = tc.to_array();
    let sphere = gens
        .iter()
        .any(|g| g.enabled && g.mode == TexGenMode::SphereMap)
        .then(|| sphere_map(eye, normal));
    let refl = gens
        .iter()
        .any(|g| g.enabled && g.mode == TexGenMode::ReflectionMap)
        .then(|| reflection(eye, normal));
    for (i, g) in gens.iter().enumerate() {
        if !g.enabled {
            continue;
        }
        out[i] = match g.mode {
            TexGenMode::ObjectLinear => object_linear(g.object_plane, object),
            TexGenMode::EyeLinear => eye_linear(g.eye_plane, eye),
            TexGenMode::SphereMap => {
                let (s, t) = sphere.unwrap_or((0.5, 0.5));
                if i == 0 {
                    s
                } else {
                    t
                }
            }
            TexGenMode::ReflectionMap => refl.unwrap_or(Vec3::ZERO)[i.min(2)],
            TexGenMode::NormalMap => normal[i.min(2)],
        };
    }
    Vec4::from_array(out)
}
