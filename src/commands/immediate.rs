//! glBegin/glEnd (section 2.6): vertices are recorded with the current attributes into the
//! draw path's batch and drawn at glEnd — the one draw path glDrawArrays and the rest take
//! too (`draw_batch`). A glMaterial between them ends a lit segment: the vertices before
//! it are lit with the material of their time.

use std::sync::Arc;

use glam::{Vec3, Vec4};

use crate::commands::arrays::{cut_floor, polygon_part_edges, Cut};
use crate::context::{Context, Immediate};
use crate::error::{GlError, GlResult};
use crate::pipeline::draw::{DrawSnapshot, LitSegment, SnapshotInputs, StippleLink};
use crate::pipeline::path::lit_now;
use crate::state::enums::PrimitiveMode;
use crate::vertex::batch::TexCoords;

/// A colour as glColor stores it: clamped to [0, 1]; NaN components (undefined in GL)
/// become 0 rather than poisoning the pipeline.
pub fn clamp_color(color: Vec4) -> Vec4 {
    Vec4::select(color.is_nan_mask(), Vec4::ZERO, color).clamp(Vec4::ZERO, Vec4::ONE)
}

impl Context {
    pub fn begin(&mut self, mode: PrimitiveMode) -> GlResult {
        if self.in_begin_end() {
            return Err(GlError::invalid_operation("glBegin inside glBegin/glEnd"));
        }
        self.draw.begin(self.records_tex_coords());
        self.draw.joinable = true;
        self.draw.columns = self.optional_columns();
        self.immediate = Some(Immediate {
            mode,
            first: None,
            stipple: None,
            cut_floor: cut_floor(),
        });
        Ok(())
    }

    pub fn end(&mut self) -> GlResult {
        let Some(imm) = self.immediate.take() else {
            return Err(GlError::invalid_operation(
                "glEnd without a matching glBegin",
            ));
        };
        let mut mode = imm.mode;
        if let Some((first, lighting)) = imm.first {
            // A cut loop's last part: a line strip closed by vertex 0, lit as it was.
            mode = PrimitiveMode::LineStrip;
            if let Some(l) = lighting {
                self.draw.end_segment(&self.lighting);
                self.draw.batch.append(&first);
                let end = self.draw.batch.len();
                self.draw.segments.push(LitSegment { end, lighting: l });
            } else {
                self.draw.batch.append(&first);
            }
        }
        self.draw.stipple = imm.stipple.map(|l| StippleLink { more: false, ..l });
        self.draw_batch(mode);
        Ok(())
    }

    /// glVertex: outside glBegin/glEnd it does nothing (the spec leaves it undefined).
    #[inline]
    pub fn vertex(&mut self, position: Vec4) {
        let Some(imm) = &self.immediate else {
            return;
        };
        let mode = imm.mode;
        // Cut before the vertex is recorded: so a part drawn at a cut is never the draw's
        // last (the part that closes a polygon is drawn at glEnd).
        if self.draw.batch.len() >= imm.cut_floor {
            if let Some(cut) = self.immediate_cut(mode) {
                self.cut_immediate(mode, cut);
            }
        }
        let c = &self.current;
        self.draw
            .batch
            .push(position, c.normal, c.color, c.edge_flag);
        // (One test for the columns most draws do without.)
        if self.draw.textured | self.draw.columns.any() {
            self.push_vertex_extras();
        }
    }

    /// A vertex's texture coordinates and optional columns, from the current values.
    #[inline(never)]
    fn push_vertex_extras(&mut self) {
        if self.draw.textured {
            let tex = self.current_tex_coords();
            self.draw.batch.tex.push(tex);
        }
        self.push_current_columns();
    }

    /// Draws the vertices recorded so far as a draw of their own and starts the next part
    /// as `cut` says (a strip goes on from its last vertices, a fan or polygon from vertex 0
    /// and its last one), so that a long glBegin/glEnd holds a part of it at a time.
    fn cut_immediate(&mut self, mode: PrimitiveMode, cut: Cut) {
        let tail = self.draw.batch.tail(cut.overlap());
        let runs_on = self.stipple_runs_on(mode);
        let imm = self.immediate.as_mut().expect("inside glBegin/glEnd");
        if runs_on && imm.stipple.is_none() {
            imm.stipple = Some(StippleLink {
                carry: Default::default(),
                more: true,
            });
        }
        self.draw.stipple = imm.stipple.clone();
        // Vertex 0 (the batch's: every part of a fan or polygon starts with it) is given
        // again, lit with the state of its time: its segment's, if a glMaterial came since
        // (else the state it was given with lasts until the next glMaterial, whose segment
        // will hold it). A polygon's edge from it is its first part's alone.
        let mut v0 = self.draw.batch.range(0..1);
        v0.edge.iter_mut().for_each(|e| *e = false);
        let v0_lighting = self.draw.segments.first().map(|s| Arc::clone(&s.lighting));
        let mut part = mode;
        let mut lead = None;
        match cut {
            Cut::Overlap(_) => {}
            Cut::Pivot => {
                if mode == PrimitiveMode::Polygon {
                    polygon_part_edges(&mut self.draw.batch, true, false);
                }
                lead = Some((v0, v0_lighting));
            }
            Cut::Loop => {
                part = PrimitiveMode::LineStrip;
                if imm.first.is_none() {
                    // Kept for glEnd: the state now is its state if no glMaterial came.
                    let lit = v0_lighting
                        .or_else(|| self.lighting.enabled.then(|| lit_now(&self.lighting)));
                    imm.first = Some((v0, lit));
                }
            }
        }
        self.draw_batch(part);
        if let Some((v0, lighting)) = lead {
            self.draw.batch.append(&v0);
            if let Some(lighting) = lighting {
                self.draw.segments.push(LitSegment { end: 1, lighting });
            }
        }
        self.draw.batch.append(&tail);
    }

    /// glColor: the current colour, clamped to [0, 1] (section 2.13 clamps it when it is
    /// used; storing it clamped is indistinguishable and what GL_CURRENT_COLOR reports).
    pub fn set_color(&mut self, color: Vec4) {
        let c = clamp_color(color);
        self.current.color = c;
        self.lighting.on_current_color(c);
    }

    pub fn set_normal(&mut self, normal: Vec3) {
        self.current.normal = normal;
    }

    pub fn set_edge_flag(&mut self, flag: bool) {
        self.current.edge_flag = flag;
    }

    /// Inside glBegin/glEnd, the vertices recorded so far keep the lighting state as it is
    /// now: glMaterial calls this before it changes a material.
    pub fn flush_shading(&mut self) {
        if self.immediate.is_some() {
            self.draw.end_segment(&self.lighting);
        }
    }

    /// Draws the recorded batch as `mode`: the path glEnd, glDrawArrays and every other draw
    /// take, so all give the same pixels.
    pub fn draw_batch(&mut self, mode: PrimitiveMode) {
        if self.render.mode != crate::render_mode::RenderMode::Render {
            self.render_mode_draw(mode);
            return;
        }
        let snapshot = self.draw_snapshot();
        let height = self.framebuffer.height();
        let flush = match self.explain.as_deref_mut() {
            Some(e) => self
                .draw
                .submit(mode, snapshot, Some(&mut e.observer(height))),
            None => self.draw.submit(mode, snapshot, None),
        };
        if flush {
            self.flush_raster();
        }
    }

    /// The current texture coordinates of every unit.
    pub fn current_tex_coords(&self) -> TexCoords {
        std::array::from_fn(|u| self.current_tex_coord(u))
    }

    /// The state snapshot a draw now takes (the last one again while nothing changed).
    pub fn draw_snapshot(&mut self) -> Arc<DrawSnapshot> {
        let inputs = SnapshotInputs {
            transform: &self.transform,
            quality: self.quality,
            lighting: &self.lighting,
            raster: crate::state::RasterState {
                line_stipple: self.misc.active_line_stipple(),
                ..self.raster
            },
            fragment: crate::state::FragmentState {
                polygon_stipple: self.misc.active_polygon_stipple(),
                antialias: crate::state::Antialias {
                    points: self.raster.point_smooth,
                    lines: self.raster.line_smooth,
                    polygons: self.raster.polygon_smooth,
                },
                fixed_blend: self.quality == crate::quality::Quality::Fast,
                ..self.fragment
            },
            clip_planes: self.user_clip_planes(),
            depth_bits: self.framebuffer.depth.as_ref().map_or(24, |d| d.bits),
            texture: &self.texture,
        };
        self.draw.snapshot(&inputs)
    }
}
