//! Explain mode's hook on the context: a frame was written, explain its pixel.

use crate::context::Context;

impl Context {
    /// Explain mode: frame `frame` was written (to `picture`, if it was saved): explain the
    /// pixel as it is in it.
    pub fn explain_frame(&mut self, frame: usize, picture: Option<&str>) {
        if self.explain.is_none() {
            return;
        }
        self.flush_raster();
        if let Some(e) = self.explain.as_deref_mut() {
            e.frame_written(&self.framebuffer, frame, picture);
        }
    }
}
