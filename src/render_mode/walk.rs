//! The draw path of GL_SELECT and GL_FEEDBACK: a draw's shaded vertices (the draw path's own
//! transform and lighting, `Draw::shade`) are assembled (`vertex::assemble`), clipped
//! (`raster::clip`), mapped to the window and culled as `pipeline::rasterize` does, and each
//! primitive that survives — in its polygon mode — goes to a `ModeSink` instead of the
//! raster queue.

use glam::{Mat4, Vec4};

use super::feedback::{Feedback, FeedbackVertex};
use super::select::Selection;
use crate::gl::*;
use crate::pipeline::{facing, polygon_area};
use crate::raster::clip::{clip_line, clip_polygon, outcode, Clippable, UserPlanes, MAX_CLIPPED};
use crate::raster::{ClipVertex, ViewportTransform};
use crate::state::enums::{PolygonMode, PrimitiveMode, ShadeModel};
use crate::state::{RasterState, Viewport};
use crate::vertex::assemble::{assemble, Primitive, QuadSplit};
use crate::vertex::batch::{ShadedVertices, VertexBatch};

/// Where the primitives of a draw in GL_SELECT or GL_FEEDBACK go.
pub trait ModeSink {
    fn point(&mut self, v: &FeedbackVertex);
    /// A segment; `reset`: the line stipple counter is reset before it.
    fn line(&mut self, a: &FeedbackVertex, b: &FeedbackVertex, reset: bool);
    /// A polygon after clipping (at most `MAX_CLIPPED` vertices).
    fn polygon(&mut self, v: &[FeedbackVertex]);
}

/// Selection: every primitive that reaches here intersects the view volume — a hit.
impl ModeSink for Selection {
    fn point(&mut self, v: &FeedbackVertex) {
        self.hit(v.window[2]);
    }
    fn line(&mut self, a: &FeedbackVertex, b: &FeedbackVertex, _reset: bool) {
        self.hit(a.window[2]);
        self.hit(b.window[2]);
    }
    fn polygon(&mut self, v: &[FeedbackVertex]) {
        for p in v {
            self.hit(p.window[2]);
        }
    }
}

/// Feedback: the tokens of table 5.3.
impl ModeSink for Feedback {
    fn point(&mut self, v: &FeedbackVertex) {
        self.token(GL_POINT_TOKEN);
        self.vertex(v);
    }
    fn line(&mut self, a: &FeedbackVertex, b: &FeedbackVertex, reset: bool) {
        self.token(if reset {
            GL_LINE_RESET_TOKEN
        } else {
            GL_LINE_TOKEN
        });
        self.vertex(a);
        self.vertex(b);
    }
    fn polygon(&mut self, v: &[FeedbackVertex]) {
        self.token(GL_POLYGON_TOKEN);
        self.token(v.len() as u32);
        for p in v {
            self.vertex(p);
        }
    }
}

/// What the walk reads of a draw's state.
pub struct WalkInputs<'a> {
    pub raster: &'a RasterState,
    pub viewport: &'a Viewport,
    pub clip_planes: UserPlanes,
    /// Unit 0's texture matrix, for coordinates the draw did not transform itself (it does
    /// when texturing is on).
    pub tex_matrix: Mat4,
}

/// A vertex through clipping: position with front colour (`base`), back colour, texture
/// coordinates — all cut alike.
#[derive(Clone, Copy)]
struct ModeClip {
    base: ClipVertex,
    back: Vec4,
    tex: Vec4,
}

impl Clippable for ModeClip {
    fn pos(&self) -> Vec4 {
        self.base.pos
    }
    fn edge(&self) -> bool {
        self.base.edge
    }
    fn set_edge(&mut self, edge: bool) {
        self.base.edge = edge;
    }
    fn lerp(&self, other: &Self, t: f32) -> Self {
        ModeClip {
            base: self.base.lerp(&other.base, t),
            back: self.back + (other.back - self.back) * t,
            tex: self.tex + (other.tex - self.tex) * t,
        }
    }
}

struct Walker<'a, S: ModeSink> {
    batch: &'a VertexBatch,
    sh: &'a ShadedVertices,
    inputs: &'a WalkInputs<'a>,
    vt: ViewportTransform,
    outcodes: Vec<u16>,
    sink: &'a mut S,
    /// GL_LINES resets the stipple before every segment.
    reset_each_line: bool,
    /// The next segment starts with a reset stipple counter.
    reset: bool,
    /// The provoking vertex of the polygon whose edges are drawn (as `StippleCounter`).
    polygon: Option<u32>,
}

/// Runs the primitives of a shaded draw into `sink`.
pub fn walk<S: ModeSink>(
    mode: PrimitiveMode,
    batch: &VertexBatch,
    sh: &ShadedVertices,
    inputs: &WalkInputs<'_>,
    sink: &mut S,
) {
    let n = sh.clip.len();
    if n == 0 {
        return;
    }
    let mut w = Walker {
        batch,
        sh,
        inputs,
        vt: ViewportTransform::new(inputs.viewport),
        outcodes: sh
            .clip
            .iter()
            .map(|&p| outcode(p, &inputs.clip_planes))
            .collect(),
        sink,
        reset_each_line: mode == PrimitiveMode::Lines,
        reset: true,
        polygon: None,
    };
    // Quads are cut as Mesa's feedback and selection cut them, whatever the polygon mode.
    assemble(mode, n, &batch.edge, QuadSplit::PairOnLast, |p| {
        w.primitive(p)
    });
}

impl<S: ModeSink> Walker<'_, S> {
    fn vertex(&self, i: u32, edge: bool) -> ModeClip {
        let i = i as usize;
        let sh = self.sh;
        let tex = match (sh.tex.get(i), self.batch.tex.get(i)) {
            (Some(t), _) => t[0],
            (None, Some(t)) => self.inputs.tex_matrix * t[0],
            (None, None) => Vec4::new(0.0, 0.0, 0.0, 1.0),
        };
        ModeClip {
            base: ClipVertex {
                pos: sh.clip[i],
                color: sh.front[i],
                secondary: Vec4::ZERO,
                fog: 0.0,
                edge,
            },
            back: sh.back.get(i).copied().unwrap_or(sh.front[i]),
            tex,
        }
    }

    /// The feedback vertex of `v` with colour `color`.
    fn window(&self, v: &ModeClip, color: Vec4) -> FeedbackVertex {
        let w = self.vt.to_window(&v.base);
        FeedbackVertex {
            window: [w.x as f64, w.y as f64, w.z, v.base.pos.w as f64],
            color,
            tex: v.tex,
        }
    }

    fn flat(&self) -> bool {
        self.inputs.raster.shade_model == ShadeModel::Flat
    }

    fn primitive(&mut self, p: Primitive) {
        match p {
            Primitive::Point(i) => {
                if self.outcodes[i as usize] == 0 {
                    let v = self.vertex(i, true);
                    let f = self.window(&v, v.base.color);
                    self.sink.point(&f);
                }
            }
            Primitive::Line { a, b } => {
                let (va, vb) = (self.vertex(a, true), self.vertex(b, true));
                if self.reset_each_line {
                    self.reset = true;
                }
                let Some((ca, cb)) = clip_line(va, vb, &self.inputs.clip_planes) else {
                    return;
                };
                let flat = self.flat().then_some(vb.base.color);
                let fa = self.window(&ca, flat.unwrap_or(ca.base.color));
                let fb = self.window(&cb, flat.unwrap_or(cb.base.color));
                self.sink.line(&fa, &fb, std::mem::take(&mut self.reset));
            }
            Primitive::Triangle {
                v,
                provoking,
                edges,
            } => self.triangle(v, provoking, edges),
        }
    }

    fn triangle(&mut self, v: [u32; 3], provoking: u32, edges: [bool; 3]) {
        let codes = v.map(|i| self.outcodes[i as usize]);
        if codes[0] & codes[1] & codes[2] != 0 {
            return;
        }
        let mask = codes[0] | codes[1] | codes[2];
        let tri = [0, 1, 2].map(|k| self.vertex(v[k], edges[k]));
        let Some(poly) = clip_polygon(tri, mask, &self.inputs.clip_planes) else {
            return;
        };
        let clipped = poly.vertices();
        let n = clipped.len();
        let mut win = [self.vt.to_window(&clipped[0].base); MAX_CLIPPED];
        for (k, c) in clipped.iter().enumerate() {
            win[k] = self.vt.to_window(&c.base);
        }
        let r = self.inputs.raster;
        let (front, culled) = facing(r, polygon_area(&win[..n]));
        if culled {
            return;
        }
        let two_sided = !self.sh.back.is_empty();
        let color_of = |c: &ModeClip| {
            if front || !two_sided {
                c.base.color
            } else {
                c.back
            }
        };
        let flat = self.flat().then(|| color_of(&self.vertex(provoking, true)));
        let mut out = [self.window(&clipped[0], Vec4::ZERO); MAX_CLIPPED];
        for (k, c) in clipped.iter().enumerate() {
            out[k] = self.window(c, flat.unwrap_or_else(|| color_of(c)));
        }
        let out = &out[..n];
        let mode = if front {
            r.polygon_mode_front
        } else {
            r.polygon_mode_back
        };
        match mode {
            PolygonMode::Fill => self.sink.polygon(out),
            PolygonMode::Line => {
                if self.polygon != Some(provoking) {
                    self.polygon = Some(provoking);
                    self.reset = true;
                }
                // From the closing edge on, as the raster path orders them.
                for k in (0..n).map(|j| (j + n - 1) % n) {
                    if clipped[k].base.edge {
                        let reset = std::mem::take(&mut self.reset);
                        self.sink.line(&out[k], &out[(k + 1) % n], reset);
                    }
                }
            }
            PolygonMode::Point => {
                for k in 0..n {
                    if clipped[k].base.edge {
                        self.sink.point(&out[k]);
                    }
                }
            }
        }
    }
}
