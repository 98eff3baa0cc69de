//! glBegin/glEnd (section 2.6): vertices are recorded with the current attributes into the
//! context's batch, shaded in segments (so a glMaterial between them affects only what
//! follows), and drawn at glEnd.

use glam::{Vec3, Vec4};

use crate::context::{Context, Immediate};
use crate::error::{GlError, GlResult};
use crate::pipeline::deferred::{DrawState, RUN_AT};
use crate::pipeline::transform::{transform_and_shade, DrawTransform};
use crate::pipeline::{rasterize, RasterInputs};
use crate::raster::queue::FLUSH_AT;
use crate::state::enums::PrimitiveMode;

impl Context {
    pub fn begin(&mut self, mode: PrimitiveMode) -> GlResult {
        if self.in_begin_end() {
            return Err(GlError::invalid_operation("glBegin inside glBegin/glEnd"));
        }
        self.batch.clear();
        self.shaded.clear();
        self.immediate = Some(Immediate { mode, shaded: 0 });
        Ok(())
    }

    pub fn end(&mut self) -> GlResult {
        let Some(imm) = self.immediate.take() else {
            return Err(GlError::invalid_operation(
                "glEnd without a matching glBegin",
            ));
        };
        if imm.shaded == 0 && self.explain.is_none() {
            // Nothing was shaded mid-primitive (no glMaterial inside): defer the whole draw.
            self.record_draw(imm.mode);
        } else {
            self.shade_pending(imm.shaded);
            self.draw_shaded(imm.mode);
        }
        Ok(())
    }

    /// glVertex: outside glBegin/glEnd it does nothing (the spec leaves it undefined).
    pub fn vertex(&mut self, position: Vec4) {
        if self.immediate.is_some() {
            let c = &self.current;
            self.batch.push(position, c.normal, c.color, c.edge_flag);
        }
    }

    /// glColor: the current colour, clamped to [0, 1] (section 2.13 clamps it when it is
    /// used; storing it clamped is indistinguishable and what GL_CURRENT_COLOR reports).
    pub fn set_color(&mut self, color: Vec4) {
        // NaN components (undefined in GL) become 0 rather than poisoning the pipeline.
        let c = Vec4::select(color.is_nan_mask(), Vec4::ZERO, color).clamp(Vec4::ZERO, Vec4::ONE);
        self.current.color = c;
        self.lighting.on_current_color(c);
    }

    pub fn set_normal(&mut self, normal: Vec3) {
        self.current.normal = normal;
    }

    pub fn set_edge_flag(&mut self, flag: bool) {
        self.current.edge_flag = flag;
    }

    /// Shades the vertices recorded since the last flush with the lighting state as it is
    /// now. glMaterial calls this before it changes a material inside glBegin/glEnd.
    pub fn flush_shading(&mut self) {
        if let Some(imm) = &self.immediate {
            let from = imm.shaded;
            self.shade_pending(from);
        }
    }

    fn shade_pending(&mut self, from: usize) {
        let to = self.batch.len();
        if from < to {
            self.explain_shading(from);
            let t = self.draw_transform();
            transform_and_shade(&t, &self.lighting, &self.batch, from..to, &mut self.shaded);
        }
        if let Some(imm) = &mut self.immediate {
            imm.shaded = to;
        }
    }

    /// Transforms, shades and draws the whole of `self.batch` as `mode`: the path that
    /// glDrawArrays and friends share with glEnd, so both give the same pixels.
    pub fn draw_batch(&mut self, mode: PrimitiveMode) {
        if self.explain.is_none() {
            self.record_draw(mode);
            return;
        }
        self.shaded.clear();
        self.explain_shading(0);
        let t = self.draw_transform();
        let n = self.batch.len();
        transform_and_shade(&t, &self.lighting, &self.batch, 0..n, &mut self.shaded);
        self.draw_shaded(mode);
    }

    /// The transform of a draw now: the matrices, the quality mode, whether fog needs eye
    /// distances.
    pub fn draw_transform(&self) -> DrawTransform {
        DrawTransform::new(&self.transform)
            .with_quality(self.quality)
            .with_fog(self.fragment.fog.enabled)
    }

    /// Records `self.batch` as a draw of `mode` for deferred T&L (see `pipeline::deferred`),
    /// with a copy of the state it will be shaded and rasterized with.
    fn record_draw(&mut self, mode: PrimitiveMode) {
        let raster = self.draw_raster();
        let fragment = self.draw_fragment();
        let state = DrawState {
            transform: self.draw_transform(),
            lighting: &self.lighting,
            raster: &raster,
            fragment: &fragment,
            viewport: &self.transform.viewport,
            clip_planes: self.user_clip_planes(),
            depth_bits: self.framebuffer.depth.as_ref().map_or(24, |d| d.bits),
        };
        self.deferred.record(mode, &mut self.batch, state);
        if self.deferred.vertices() >= RUN_AT {
            self.run_deferred();
            if self.raster_queue.len() >= FLUSH_AT {
                self.flush_raster();
            }
        }
    }

    /// The rasterization state a draw takes, the line stipple included.
    fn draw_raster(&self) -> crate::state::RasterState {
        crate::state::RasterState {
            line_stipple: self.misc.active_line_stipple(),
            ..self.raster
        }
    }

    /// The per-fragment state a draw takes, the polygon stipple included.
    fn draw_fragment(&self) -> crate::state::FragmentState {
        crate::state::FragmentState {
            polygon_stipple: self.misc.active_polygon_stipple(),
            ..self.fragment
        }
    }

    /// Rasterizes the fully shaded batch as `mode` (into the raster queue).
    pub fn draw_shaded(&mut self, mode: PrimitiveMode) {
        let raster = self.draw_raster();
        let fragment = self.draw_fragment();
        let inputs = RasterInputs {
            raster: &raster,
            fragment: &fragment,
            viewport: &self.transform.viewport,
            clip_planes: self.user_clip_planes(),
            affine: self.quality == crate::context::Quality::Fast,
        };
        let depth_bits = self.framebuffer.depth.as_ref().map_or(24, |d| d.bits);
        let height = self.framebuffer.height();
        let explain = self.explain.as_deref_mut().map(|e| e.sink(height));
        rasterize(
            mode,
            &self.batch,
            &self.shaded,
            &inputs,
            &mut self.projected,
            &mut self.raster_queue,
            depth_bits,
            explain,
        );
        self.explain_draw(mode);
        if self.raster_queue.len() >= FLUSH_AT {
            self.flush_raster();
        }
    }
}
