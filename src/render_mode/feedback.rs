//! Feedback (section 5.3): the primitives that would have been rasterized, as tokens and
//! vertices (table 5.2) written into the application's buffer.

use glam::Vec4;

use super::ClientBuffer;
use crate::gl::*;

/// What each vertex of the feedback buffer holds (glFeedbackBuffer's type).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum FeedbackType {
    /// x, y.
    #[default]
    D2,
    /// x, y, z.
    D3,
    /// x, y, z, r, g, b, a.
    D3Color,
    /// x, y, z, r, g, b, a, s, t, r, q.
    D3ColorTexture,
    /// x, y, z, w, r, g, b, a, s, t, r, q.
    D4ColorTexture,
}

impl FeedbackType {
    pub fn from_gl(e: u32) -> Option<Self> {
        Some(match e {
            GL_2D => FeedbackType::D2,
            GL_3D => FeedbackType::D3,
            GL_3D_COLOR => FeedbackType::D3Color,
            GL_3D_COLOR_TEXTURE => FeedbackType::D3ColorTexture,
            GL_4D_COLOR_TEXTURE => FeedbackType::D4ColorTexture,
            _ => return None,
        })
    }

    pub fn to_gl(self) -> u32 {
        match self {
            FeedbackType::D2 => GL_2D,
            FeedbackType::D3 => GL_3D,
            FeedbackType::D3Color => GL_3D_COLOR,
            FeedbackType::D3ColorTexture => GL_3D_COLOR_TEXTURE,
            FeedbackType::D4ColorTexture => GL_4D_COLOR_TEXTURE,
        }
    }

    /// Whether vertices carry texture coordinates (then draws record them).
    pub fn textured(self) -> bool {
        matches!(
            self,
            FeedbackType::D3ColorTexture | FeedbackType::D4ColorTexture
        )
    }
}

/// A vertex as feedback reports it: window x, y, z, the clip w, its colour and the texture
/// coordinates of unit 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FeedbackVertex {
    pub window: [f64; 4],
    pub color: Vec4,
    pub tex: Vec4,
}

#[derive(Default)]
pub struct Feedback {
    pub buffer: ClientBuffer<f32>,
    pub kind: FeedbackType,
    /// Values written since GL_FEEDBACK was entered (may exceed the buffer: overflow).
    pub written: usize,
    pub overflow: bool,
}

impl Feedback {
    pub fn start(&mut self) {
        self.written = 0;
        self.overflow = false;
    }

    /// A token (GL_POINT_TOKEN …) or a count: stored as a float, as the spec says.
    pub fn token(&mut self, t: u32) {
        self.put(t as f32);
    }

    pub fn value(&mut self, v: f32) {
        self.put(v);
    }

    pub fn vertex(&mut self, v: &FeedbackVertex) {
        let [x, y, z, w] = v.window;
        self.put(x as f32);
        self.put(y as f32);
        if self.kind == FeedbackType::D2 {
            return;
        }
        self.put(z as f32);
        if self.kind == FeedbackType::D4ColorTexture {
            self.put(w as f32);
        }
        if self.kind == FeedbackType::D3 {
            return;
        }
        for c in v.color.to_array() {
            self.put(c);
        }
        if self.kind.textured() {
            for c in v.tex.to_array() {
                self.put(c);
            }
        }
    }

    fn put(&mut self, v: f32) {
        match self.buffer.get_mut(self.written) {
            Some(slot) => *slot = v,
            None => self.overflow = true,
        }
        self.written += 1;
    }
}
