//! glAccum (section 4.2.4) and the accumulation part of glClear: immediate operations on the
//! accumulation buffer, after every draw queued before them has reached the colour buffer.

use glam::Vec4;

use crate::accum::AccumOp;
use crate::context::Context;
use crate::error::{GlError, GlResult};
use crate::gl::GL_NONE;
use crate::raster::fragment::PixelRect;

impl Context {
    /// The window, cut to the scissor box when the scissor test is on: what glAccum and
    /// glClear update.
    pub fn scissored_window(&self) -> PixelRect {
        let f = &self.fragment;
        let (w, h) = (
            self.framebuffer.width() as i32,
            self.framebuffer.height() as i32,
        );
        let mut rect = PixelRect {
            x0: 0,
            y0: 0,
            x1: w,
            y1: h,
        };
        if f.scissor_test {
            let [sx, sy, sw, sh] = f.scissor;
            rect = PixelRect {
                x0: rect.x0.max(sx),
                y0: rect.y0.max(sy),
                x1: rect.x1.min(sx.saturating_add(sw)),
                y1: rect.y1.min(sy.saturating_add(sh)),
            };
        }
        rect
    }

    /// glAccum: GL_INVALID_OPERATION without an accumulation buffer.
    pub fn accum(&mut self, op: AccumOp, value: f32) -> GlResult {
        if self.framebuffer.accum.is_none() {
            return Err(GlError::invalid_operation(
                "glAccum: the context has no accumulation buffer (ask for one with \
                 OSMesaCreateContextExt's accum argument or GLUT_ACCUM)",
            ));
        }
        let rect = self.scissored_window();
        self.flush_raster();
        let draw_none = self.fragment.draw_buffer == GL_NONE;
        let mask = self.fragment.color_mask;
        let fb = &mut self.framebuffer;
        let Some(acc) = fb.accum.as_mut() else {
            return Ok(());
        };
        match op {
            AccumOp::Return => {
                if let (Some(color), false) = (fb.color.as_mut(), draw_none) {
                    acc.return_to(value, rect, color, mask);
                }
            }
            _ => acc.operate(op, value, rect, fb.color.as_ref()),
        }
        Ok(())
    }

    /// glClear's GL_ACCUM_BUFFER_BIT: the clear value into the (scissored) window. Nothing
    /// draws into the accumulation buffer, so this need not wait for the raster queue.
    pub fn clear_accum_buffer(&mut self) {
        let rect = self.scissored_window();
        let value: Vec4 = self.misc.clear_accum;
        if let Some(acc) = self.framebuffer.accum.as_mut() {
            acc.clear(rect, value);
        }
    }
}
