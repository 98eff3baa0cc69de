//! The commands of selection and feedback on `Context`: glRenderMode, glSelectBuffer,
//! glFeedbackBuffer, the name stack, glPassThrough, and the draws, raster positions and
//! bitmaps of GL_SELECT / GL_FEEDBACK.

use crate::context::Context;
use crate::error::{ErrorKind, GlError, GlResult};
use crate::gl::*;
use crate::pipeline::draw::Draw;
use crate::render_mode::feedback::{FeedbackType, FeedbackVertex};
use crate::render_mode::select::MAX_NAME_STACK_DEPTH;
use crate::render_mode::walk::{walk, WalkInputs};
use crate::render_mode::{ClientBuffer, RenderMode};
use crate::state::enums::PrimitiveMode;
use crate::state::get::GetValue;

impl RenderMode {
    pub fn from_gl(e: u32) -> Option<Self> {
        Some(match e {
            GL_RENDER => RenderMode::Render,
            GL_SELECT => RenderMode::Select,
            GL_FEEDBACK => RenderMode::Feedback,
            _ => return None,
        })
    }

    pub fn to_gl(self) -> u32 {
        match self {
            RenderMode::Render => GL_RENDER,
            RenderMode::Select => GL_SELECT,
            RenderMode::Feedback => GL_FEEDBACK,
        }
    }
}

impl Context {
    /// glRenderMode: leaves the current mode — returning its hit records (GL_SELECT) or
    /// values (GL_FEEDBACK), −1 if they overflowed the buffer, 0 for GL_RENDER — and enters
    /// `mode` with an empty buffer.
    pub fn render_mode(&mut self, mode: RenderMode) -> GlResult<i32> {
        let r = &self.render;
        match mode {
            RenderMode::Select if !r.select_buffer_set => {
                return Err(GlError::invalid_operation(
                    "glRenderMode(GL_SELECT) before any glSelectBuffer",
                ))
            }
            RenderMode::Feedback if !r.feedback_buffer_set => {
                return Err(GlError::invalid_operation(
                    "glRenderMode(GL_FEEDBACK) before any glFeedbackBuffer",
                ))
            }
            _ => {}
        }
        // The draws recorded in GL_RENDER are rasterized as they were meant to be.
        self.run_deferred();
        let r = &mut self.render;
        let result = match r.mode {
            RenderMode::Render => 0,
            RenderMode::Select => {
                r.select.write_record();
                if r.select.overflow {
                    -1
                } else {
                    r.select.hits as i32
                }
            }
            RenderMode::Feedback => {
                if r.feedback.overflow {
                    -1
                } else {
                    r.feedback.written.min(i32::MAX as usize) as i32
                }
            }
        };
        r.select.start();
        r.feedback.start();
        r.mode = mode;
        Ok(result)
    }

    /// glSelectBuffer: the array hit records are written into.
    pub fn select_buffer(&mut self, buffer: ClientBuffer<u32>) -> GlResult {
        if self.render.mode == RenderMode::Select {
            return Err(GlError::invalid_operation(
                "glSelectBuffer while the render mode is GL_SELECT",
            ));
        }
        self.render.select.buffer = buffer;
        self.render.select_buffer_set = true;
        Ok(())
    }

    /// glFeedbackBuffer: the array and the vertex type of feedback.
    pub fn feedback_buffer(&mut self, kind: FeedbackType, buffer: ClientBuffer<f32>) -> GlResult {
        if self.render.mode == RenderMode::Feedback {
            return Err(GlError::invalid_operation(
                "glFeedbackBuffer while the render mode is GL_FEEDBACK",
            ));
        }
        self.render.feedback.buffer = buffer;
        self.render.feedback.kind = kind;
        self.render.feedback_buffer_set = true;
        Ok(())
    }

    /// glInitNames: empties the name stack (ignored outside GL_SELECT).
    pub fn init_names(&mut self) -> GlResult {
        if let Some(s) = self.selecting() {
            s.write_record();
            s.names.clear();
        }
        Ok(())
    }

    /// glPushName (ignored outside GL_SELECT).
    pub fn push_name(&mut self, name: u32) -> GlResult {
        if let Some(s) = self.selecting() {
            if s.names.len() >= MAX_NAME_STACK_DEPTH {
                return Err(GlError::new(
                    ErrorKind::StackOverflow,
                    format!(
                        "glPushName: the name stack holds {MAX_NAME_STACK_DEPTH} names already"
                    ),
                ));
            }
            s.write_record();
            s.names.push(name);
        }
        Ok(())
    }

    /// glPopName (ignored outside GL_SELECT).
    pub fn pop_name(&mut self) -> GlResult {
        if let Some(s) = self.selecting() {
            if s.names.is_empty() {
                return Err(GlError::new(
                    ErrorKind::StackUnderflow,
                    "glPopName: the name stack is empty",
                ));
            }
            s.write_record();
            s.names.pop();
        }
        Ok(())
    }

    /// glLoadName: replaces the top of the name stack (ignored outside GL_SELECT).
    pub fn load_name(&mut self, name: u32) -> GlResult {
        if let Some(s) = self.selecting() {
            if s.names.is_empty() {
                return Err(GlError::invalid_operation(
                    "glLoadName: the name stack is empty",
                ));
            }
            s.write_record();
            if let Some(top) = s.names.last_mut() {
                *top = name;
            }
        }
        Ok(())
    }

    /// glPassThrough: a marker in the feedback buffer (ignored outside GL_FEEDBACK).
    pub fn pass_through(&mut self, token: f32) -> GlResult {
        if self.render.mode == RenderMode::Feedback {
            let f = &mut self.render.feedback;
            f.token(GL_PASS_THROUGH_TOKEN);
            f.value(token);
        }
        Ok(())
    }

    fn selecting(&mut self) -> Option<&mut crate::render_mode::select::Selection> {
        (self.render.mode == RenderMode::Select).then_some(&mut self.render.select)
    }

    /// Whether a draw records texture coordinates: when a unit textures, or feedback
    /// reports them.
    pub fn records_tex_coords(&self) -> bool {
        self.texture.any_enabled()
            || (self.render.mode == RenderMode::Feedback && self.render.feedback.kind.textured())
    }

    /// A draw in GL_SELECT or GL_FEEDBACK (`Context::draw_batch` sends it here): shaded as
    /// every draw is, its primitives to the selection or feedback, now.
    pub fn render_mode_draw(&mut self, mode: PrimitiveMode) {
        let snapshot = self.draw_snapshot();
        let fresh = self.draw.deferred.fresh_batch();
        let draw = Draw {
            mode,
            batch: std::mem::replace(&mut self.draw.batch, fresh),
            snapshot,
            segments: std::mem::take(&mut self.draw.segments),
            joinable: false,
            stipple: None,
        };
        let r = &mut self.render;
        draw.shade(&mut r.shaded, None);
        let s = &*draw.snapshot;
        let inputs = WalkInputs {
            raster: &s.raster,
            viewport: &s.viewport,
            clip_planes: s.clip_planes,
            tex_matrix: self.transform.textures[0].top().as_mat4(),
        };
        match r.mode {
            RenderMode::Select => walk(mode, &draw.batch, &r.shaded, &inputs, &mut r.select),
            RenderMode::Feedback => walk(mode, &draw.batch, &r.shaded, &inputs, &mut r.feedback),
            RenderMode::Render => {}
        }
        let mut batch = draw.batch;
        batch.clear();
        self.draw.batch = batch;
    }

    /// glRasterPos / glWindowPos in GL_SELECT: a valid raster position is a hit.
    pub fn render_mode_raster_pos(&mut self) {
        let p = self.misc.raster_pos;
        if p.valid {
            if let Some(s) = self.selecting() {
                s.hit(p.position.z);
            }
        }
    }

    /// glBitmap outside GL_RENDER: feedback's GL_BITMAP_TOKEN at a valid raster position;
    /// nothing in GL_SELECT (the hit was glRasterPos's). Returns whether the bitmap was
    /// handled so (the raster position moves all the same).
    pub fn render_mode_bitmap(&mut self) -> bool {
        self.render_mode_pixels(GL_BITMAP_TOKEN)
    }

    /// A pixel rectangle (glBitmap, glDrawPixels, glCopyPixels: `token` is its feedback
    /// token) outside GL_RENDER: in feedback, the token and the raster position if it is
    /// valid. False in GL_RENDER (then the caller draws it).
    pub fn render_mode_pixels(&mut self, token: u32) -> bool {
        match self.render.mode {
            RenderMode::Render => false,
            RenderMode::Select => true,
            RenderMode::Feedback => {
                let p = self.misc.raster_pos;
                if p.valid {
                    let v = FeedbackVertex {
                        window: p.position.to_array(),
                        color: p.color,
                        tex: p.tex_coords[0],
                    };
                    let f = &mut self.render.feedback;
                    f.token(token);
                    f.vertex(&v);
                }
                true
            }
        }
    }

    /// glGet of selection and feedback state; None for other pnames.
    pub fn get_render_mode(&self, pname: u32) -> Option<GetValue> {
        let r = &self.render;
        Some(match pname {
            GL_RENDER_MODE => GetValue::enumerant(r.mode.to_gl()),
            GL_SELECTION_BUFFER_SIZE => GetValue::int(r.select.buffer.len() as i64),
            GL_NAME_STACK_DEPTH => GetValue::int(r.select.names.len() as i64),
            GL_MAX_NAME_STACK_DEPTH => GetValue::int(MAX_NAME_STACK_DEPTH as i64),
            GL_FEEDBACK_BUFFER_SIZE => GetValue::int(r.feedback.buffer.len() as i64),
            GL_FEEDBACK_BUFFER_TYPE => GetValue::enumerant(r.feedback.kind.to_gl()),
            _ => return None,
        })
    }
}
