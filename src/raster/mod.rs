//! Rasterization (chapter 3): clipping in homogeneous space, the viewport transform, and
//! triangles, lines, points and bitmaps turned into fragments for the per-fragment operations.

pub mod antialias;
pub mod bitmap;
pub mod clip;
pub mod coverage;
pub mod fixed_colors;
pub mod four_lanes;
pub mod fragment;
pub mod gathered;
pub mod line;
pub mod logic_op;
pub mod over_fixed;
pub mod over_four;
pub mod phong;
pub mod pixels;
pub mod point;
pub mod queue;
pub mod triangle;

use glam::{Vec4, Vec4Swizzles};

use crate::state::Viewport;

/// A vertex in clip space with the colours that travel with it through clipping:
/// primary and secondary colour (the ones chosen for the primitive's facing).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClipVertex {
    pub pos: Vec4,
    pub color: Vec4,
    pub secondary: Vec4,
    /// The fog coordinate (eye distance); 0 when fog is off.
    pub fog: f32,
    /// Whether the edge from this vertex to the next one of its polygon is a boundary edge.
    pub edge: bool,
}

impl ClipVertex {
    /// The point a fraction `t` of the way from `self` to `other` (linear in clip space,
    /// which is what makes the later perspective-correct interpolation right).
    #[inline]
    pub fn lerp(&self, other: &ClipVertex, t: f32) -> ClipVertex {
        ClipVertex {
            pos: self.pos + (other.pos - self.pos) * t,
            color: self.color + (other.color - self.color) * t,
            secondary: self.secondary + (other.secondary - self.secondary) * t,
            fog: self.fog + (other.fog - self.fog) * t,
            edge: self.edge,
        }
    }
}

/// A vertex in window coordinates, ready for a rasterizer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WinVertex {
    pub x: f32,
    pub y: f32,
    /// Window depth in [0, 1] (f64: 24- and 32-bit depth buffers need more than f32 holds).
    pub z: f64,
    /// 1 / w_clip, for perspective-correct interpolation.
    pub inv_w: f32,
    pub color: Vec4,
    pub secondary: Vec4,
    /// The fog coordinate (eye distance), interpolated like a colour.
    pub fog: f32,
}

/// A white vertex at window (x, y), depth ½, w = 1: what the rasterizers' unit tests draw.
#[cfg(test)]
pub(crate) fn test_vertex(x: f32, y: f32) -> WinVertex {
    WinVertex {
        x,
        y,
        z: 0.5,
        inv_w: 1.0,
        color: Vec4::ONE,
        secondary: Vec4::ZERO,
        fog: 0.0,
    }
}

/// A `w` × `h` owned colour buffer with a 24-bit depth buffer: what the rasterizers' and
/// explain mode's unit tests draw into.
#[cfg(test)]
pub(crate) fn test_framebuffer(w: usize, h: usize) -> crate::framebuffer::Framebuffer {
    use crate::framebuffer::{ColorBuffer, DepthBuffer, Framebuffer};
    Framebuffer {
        color: Some(ColorBuffer::owned(w, h)),
        depth: Some(DepthBuffer::new(24, w, h)),
        ..Default::default()
    }
}

/// The viewport transformation (section 2.11.1), with f32 → window coordinates.
#[derive(Clone, Copy, Debug)]
pub struct ViewportTransform {
    half_w: f64,
    half_h: f64,
    center_x: f64,
    center_y: f64,
    half_depth: f64,
    center_depth: f64,
}

impl ViewportTransform {
    pub fn new(v: &Viewport) -> Self {
        ViewportTransform {
            half_w: v.width as f64 / 2.0,
            half_h: v.height as f64 / 2.0,
            center_x: v.x as f64 + v.width as f64 / 2.0,
            center_y: v.y as f64 + v.height as f64 / 2.0,
            half_depth: (v.far - v.near) / 2.0,
            center_depth: (v.far + v.near) / 2.0,
        }
    }

    /// Perspective division and viewport mapping. The caller guarantees w > 0 (clipped).
    #[inline]
    pub fn to_window(&self, v: &ClipVertex) -> WinVertex {
        let inv_w = 1.0 / v.pos.w as f64;
        let ndc = v.pos.xyz().as_dvec3() * inv_w;
        WinVertex {
            x: (ndc.x * self.half_w + self.center_x) as f32,
            y: (ndc.y * self.half_h + self.center_y) as f32,
            z: (ndc.z * self.half_depth + self.center_depth).clamp(0.0, 1.0),
            inv_w: inv_w as f32,
            color: v.color,
            secondary: v.secondary,
            fog: v.fog,
        }
    }
}
