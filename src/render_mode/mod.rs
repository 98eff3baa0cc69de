//! Selection and feedback (sections 5.2, 5.3): glRenderMode's two non-rasterizing modes.
//! While the render mode is GL_SELECT or GL_FEEDBACK every draw runs at once through the
//! draw path's transform, lighting, assembly and clipping (`walk`), and the window-space
//! primitives go to the selection's hit flag or the feedback buffer instead of the raster
//! queue; nothing is rasterized. GL_RENDER's path is untouched. The commands (glRenderMode,
//! the name stack, glFeedbackBuffer …) are `commands::render_mode`.

pub mod feedback;
pub mod select;
pub mod walk;

use std::ops::{Deref, DerefMut};

use feedback::Feedback;
use select::Selection;

use crate::vertex::batch::ShadedVertices;

/// glRenderMode's mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum RenderMode {
    #[default]
    Render,
    Select,
    Feedback,
}

/// The application's selection or feedback array. The C boundary turned it into a slice at
/// glSelectBuffer / glFeedbackBuffer; the application promises (the spec's contract) that
/// it stays valid while it is the buffer. Tests use `Owned`.
pub enum ClientBuffer<T: 'static> {
    Owned(Vec<T>),
    External(&'static mut [T]),
}

impl<T> Default for ClientBuffer<T> {
    fn default() -> Self {
        ClientBuffer::Owned(Vec::new())
    }
}

impl<T> Deref for ClientBuffer<T> {
    type Target = [T];
    fn deref(&self) -> &[T] {
        match self {
            ClientBuffer::Owned(v) => v,
            ClientBuffer::External(s) => s,
        }
    }
}

impl<T> DerefMut for ClientBuffer<T> {
    fn deref_mut(&mut self) -> &mut [T] {
        match self {
            ClientBuffer::Owned(v) => v,
            ClientBuffer::External(s) => s,
        }
    }
}

/// The render mode and the state of selection and feedback.
#[derive(Default)]
pub struct RenderModeState {
    pub mode: RenderMode,
    pub select: Selection,
    /// Whether glSelectBuffer has been called (GL_SELECT needs it).
    pub select_buffer_set: bool,
    pub feedback: Feedback,
    pub feedback_buffer_set: bool,
    /// Working space of the draws run in GL_SELECT / GL_FEEDBACK.
    pub shaded: ShadedVertices,
}
