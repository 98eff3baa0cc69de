//! The drawing pipeline: a batch of vertices → transformed and shaded vertices → primitives →
//! clipped → window coordinates → fragments. Data moves forward only; each stage is its own
//! module (`transform`, `crate::lighting`, `crate::vertex::assemble`, `crate::raster`).

pub mod deferred;
pub mod draw;
pub mod draw_pool;
pub mod path;
pub mod texcoords;
pub mod transform;

use std::sync::Arc;

use glam::{Vec3, Vec4};

use crate::framebuffer::DepthBuffer;
use crate::lighting::per_fragment::PixelLighting;
use crate::lighting::LitState;
use crate::raster::clip::{
    clip_line, clip_polygon, clip_triangle, outcode, Outcode, UserPlanes, MAX_CLIPPED,
};
use crate::raster::line::{line_fragments, LineShading};
use crate::raster::phong::{PhongClipVertex, PhongPrim, PhongVertex};
use crate::raster::queue::{RasterPrim, RasterQueue};
use crate::raster::triangle::{
    depth_offset, signed_area, sum_colors, DepthOffset, TriangleShading,
};
use crate::raster::{ClipVertex, ViewportTransform, WinVertex};
use crate::state::enums::{Face, FrontFace, PolygonMode, PrimitiveMode, ShadeModel};
use crate::state::{FragmentState, RasterState, Viewport};
use crate::texture::{TextureSnapshot, MAX_TEXTURE_UNITS};
use crate::vertex::assemble::{assemble, assemble_indexed, Primitive, QuadSplit};
use crate::vertex::batch::TexCoords;
use crate::vertex::batch::{ShadedVertices, VertexBatch};

/// Everything rasterization reads, borrowed from the context for one draw.
pub struct RasterInputs<'a> {
    pub raster: &'a RasterState,
    pub fragment: &'a FragmentState,
    pub viewport: &'a Viewport,
    /// The enabled user clip planes, in clip coordinates.
    pub clip_planes: UserPlanes,
    /// `fast`: colours of triangles where perspective makes no visible difference are
    /// interpolated linearly (see `AFFINE_MAX_ERROR`).
    pub affine: bool,
}

/// `fast` interpolates a triangle's colours linearly (no division per fragment) where that
/// moves no colour by more than this: linear and perspective-correct interpolation differ by
/// at most about (relative spread of 1/w) × (largest colour difference between its vertices).
pub const AFFINE_MAX_ERROR: f32 = 0.5 / 255.0;

/// Per-vertex results of the viewport stage, computed once per draw and shared by every
/// primitive (and every thread) that uses the vertex.
#[derive(Default)]
pub struct Projected {
    pub outcode: Vec<Outcode>,
    /// The draw's user clip planes (`RasterInputs::clip_planes`), for the clippers.
    pub user_planes: UserPlanes,
    /// Window position and front colours of each vertex inside the view volume (outcode 0);
    /// unused otherwise.
    pub window: Vec<WinVertex>,
}

/// Where a queued primitive came from: what explain mode (`crate::explain`) notes for the
/// primitives that may touch the pixel it explains.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PrimOrigin {
    /// The `RasterQueue` item it was queued as.
    pub item: usize,
    /// Which assembled primitive of the draw it belongs to (1 = the first).
    pub number: usize,
    /// The batch vertices of the assembled point (1), line (2) or triangle (3).
    pub source: [u32; 3],
    pub n_source: usize,
    /// The provoking vertex (whose colour flat shading uses).
    pub provoking: u32,
    /// Front-facing (lines and points: always).
    pub front: bool,
    /// Whether clipping cut it: then the queued vertices are new points, not source vertices.
    pub clipped: bool,
    /// Unclipped: which of `source` each vertex of the queued primitive is.
    pub drawn_from: [usize; 3],
}

/// Explain mode's notebook for one draw: the pixel, and the origins found so far.
pub struct ExplainSink<'a> {
    pub pixel: (i32, i32),
    pub found: &'a mut Vec<PrimOrigin>,
    /// The number of the assembled primitive being rasterized.
    pub number: usize,
}

/// The assembled primitive a queued one is (part of): vertices, provoking vertex, clipping.
#[derive(Clone, Copy)]
struct Source {
    v: [u32; 3],
    n: usize,
    provoking: u32,
    clipped: bool,
}

/// Pixel mode (`Quality::Pixel` with GL_LIGHTING on): what per-fragment lighting needs of a
/// draw beyond its shaded vertices (which must hold `eye` and `eye_normal`).
#[derive(Clone, Copy)]
pub struct PixelInputs<'a> {
    pub lighting: &'a LitState,
    /// The vertex colours (`VertexBatch::color`), for GL_COLOR_MATERIAL.
    pub colors: &'a [Vec4],
}

/// Assembles `mode` over the shaded vertices and queues every primitive into `queue`. With
/// `explain`, notes where each primitive that may touch its pixel came from; with
/// `per_fragment`, filled triangles are lit per fragment (smooth shading only: lines, points
/// and flat shading stay per-vertex; docs/pixel-mode.md) and/or textured.
#[allow(clippy::too_many_arguments)]
pub fn rasterize(
    mode: PrimitiveMode,
    batch: &VertexBatch,
    sh: &ShadedVertices,
    inputs: &RasterInputs,
    projected: &mut Projected,
    queue: &mut RasterQueue,
    depth_bits: u32,
    explain: Option<ExplainSink<'_>>,
    per_fragment: FragmentInputs<'_>,
    stipple: StippleCarry,
) -> StippleCarry {
    let n = sh.clip.len();
    if n == 0 {
        return stipple;
    }
    // Explain mode describes per-vertex shading: it keeps it.
    // Explain mode describes per-vertex shading (and untextured colours): it keeps them.
    let pixel = per_fragment.lighting.filter(|_| explain.is_none());
    let texture = per_fragment
        .texture
        .filter(|_| explain.is_none() && sh.tex.len() == n);
    let vt = ViewportTransform::new(inputs.viewport);
    projected.outcode.clear();
    projected.user_planes = inputs.clip_planes;
    projected
        .outcode
        .extend(sh.clip.iter().map(|&p| outcode(p, &inputs.clip_planes)));
    projected.window.clear();
    let blank = WinVertex {
        x: 0.0,
        y: 0.0,
        z: 0.0,
        inv_w: 1.0,
        color: Vec4::ZERO,
        secondary: Vec4::ZERO,
        fog: 0.0,
    };
    // The front colours go with the position: most triangles use them as they are (all of
    // them without two-sided lighting), and a vertex serves up to six triangles.
    let secondary = !sh.front_secondary.is_empty();
    projected
        .window
        .extend(
            sh.clip
                .iter()
                .zip(&projected.outcode)
                .enumerate()
                .map(|(i, (&pos, &code))| {
                    if code == 0 {
                        let v = ClipVertex {
                            pos,
                            color: sh.front[i],
                            secondary: if secondary {
                                sh.front_secondary[i]
                            } else {
                                Vec4::ZERO
                            },
                            fog: sh.fog.get(i).copied().unwrap_or(0.0),
                            edge: true,
                        };
                        vt.to_window(&v)
                    } else {
                        blank
                    }
                }),
        );
    let r = inputs.raster;
    let split = quad_split(r, mode, batch, &projected.outcode);
    // Filled smooth triangles refer to the draw's window vertices, kept once in the queue
    // (only where the draw can have such triangles: the copy is wasted otherwise).
    let polygonal = !matches!(
        mode,
        PrimitiveMode::Points
            | PrimitiveMode::Lines
            | PrimitiveMode::LineLoop
            | PrimitiveMode::LineStrip
    );
    let fills =
        r.polygon_mode_front == PolygonMode::Fill || r.polygon_mode_back == PolygonMode::Fill;
    let indexed = (polygonal
        && fills
        && r.shade_model == ShadeModel::Smooth
        && explain.is_none()
        && pixel.is_none()
        && texture.is_none())
    .then(|| queue.push_vertices(&projected.window));
    let mut prims = PrimitiveRasterizer {
        sh,
        projected,
        indexed,
        stipple: StippleCounter {
            count: stipple.count,
            reset_each_line: mode == PrimitiveMode::Lines,
            polygon: stipple.polygon,
        },
        raster: inputs.raster,
        vt,
        queue,
        depth_resolution: 1.0 / DepthBuffer::max_for(depth_bits) as f64,
        flat: inputs.raster.shade_model == ShadeModel::Flat,
        secondary: !sh.front_secondary.is_empty(),
        two_sided: !sh.back.is_empty(),
        affine: inputs.affine,
        fog: inputs.fragment.fog.enabled.then_some(inputs.fragment.fog),
        explain,
        pixel: {
            let lit = pixel.filter(|p| {
                inputs.raster.shade_model == ShadeModel::Smooth
                    && sh.eye.len() == n
                    && sh.eye_normal.len() == n
                    && p.colors.len() >= n
            });
            (lit.is_some() || texture.is_some()).then_some(PixelDraw {
                inputs: lit,
                lighting: None,
                texture,
                texture_index: None,
            })
        },
        stencil_facings: None,
        stencil_front: true,
    };
    prims.queue.set_state(inputs.fragment);
    let st = &inputs.fragment.stencil;
    if st.test && st.front != st.back {
        let mut back = *inputs.fragment;
        back.stencil.front = st.back;
        prims.stencil_facings = Some(Box::new([*inputs.fragment, back]));
    }
    if batch.elements.is_empty() {
        assemble(mode, n, &batch.edge, split, |p| prims.primitive(p));
    } else {
        assemble_indexed(mode, &batch.elements, &batch.edge, split, |p| {
            prims.primitive(p)
        });
    }
    StippleCarry {
        count: prims.stipple.count,
        polygon: prims.stipple.polygon,
    }
}

/// The line stipple counter between the parts of a draw cut into parts
/// (`commands::arrays`): where a line strip or loop, or a polygon's edges, left it at the
/// end of one part, and so where the next part goes on (the default: a draw's start).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StippleCarry {
    pub count: u32,
    /// The provoking vertex of the polygon being outlined (`StippleCounter::polygon`): a
    /// polygon's parts all start with its vertex 0, so its outline goes on unreset.
    pub polygon: Option<u32>,
}

/// How this draw's GL_QUADS become triangles (the spec leaves it open; what llvmpipe does).
/// Mesa sends a draw through its draw module's primitive pipeline, which splits quads
/// (0,1,3)(1,2,3), when a polygon mode other than GL_FILL is in use or when any vertex of
/// the draw lies outside the view volume or a user clip plane; otherwise its quads reach the
/// rasterizer split (0,1,2)(0,2,3). So one clipped quad changes every quad of its draw.
fn quad_split(
    r: &RasterState,
    mode: PrimitiveMode,
    batch: &VertexBatch,
    codes: &[Outcode],
) -> QuadSplit {
    let filled =
        r.polygon_mode_front == PolygonMode::Fill && r.polygon_mode_back == PolygonMode::Fill;
    if !filled {
        return QuadSplit::PairOnLast;
    }
    if mode != PrimitiveMode::Quads {
        return QuadSplit::FanFromFirst;
    }
    // The vertices of the draw's complete quads (a trailing incomplete one is dropped).
    let outside = if batch.elements.is_empty() {
        codes[..codes.len() / 4 * 4].iter().any(|&c| c != 0)
    } else {
        let used = batch.elements.len() / 4 * 4;
        batch.elements[..used]
            .iter()
            .any(|&e| codes.get(e as usize).is_some_and(|&c| c != 0))
    };
    if outside {
        QuadSplit::PairOnLast
    } else {
        QuadSplit::FanFromFirst
    }
}

struct PrimitiveRasterizer<'a, 'e> {
    sh: &'a ShadedVertices,
    projected: &'a Projected,
    /// Where the queue keeps this draw's window vertices, when it does (`push_triangle`).
    indexed: Option<u32>,
    stipple: StippleCounter,
    raster: &'a RasterState,
    vt: ViewportTransform,
    queue: &'a mut RasterQueue,
    /// One step of the depth buffer in window depth (polygon offset units).
    depth_resolution: f64,
    flat: bool,
    secondary: bool,
    two_sided: bool,
    /// See `RasterInputs::affine`.
    affine: bool,
    /// GL_FOG: a point's colour is fogged here (it has one fog coordinate); triangles and
    /// lines fog each fragment in the rasterizer.
    fog: Option<crate::state::fog::Fog>,
    explain: Option<ExplainSink<'e>>,
    /// Pixel mode or texturing: filled triangles take per-fragment inputs.
    pixel: Option<PixelDraw<'a>>,
    /// Two-sided stencil (GL_STENCIL_TEST with facings that differ, OpenGL 2.0): the state
    /// front-facing primitives are queued with, and the back-facing one (whose front
    /// stencil state is the back's); None otherwise, costing the draw nothing.
    stencil_facings: Option<Box<[FragmentState; 2]>>,
    /// Whether the state last queued is the front-facing one.
    stencil_front: bool,
}

/// The line stipple counter of a draw (section 3.4.2): 0 at glBegin, carried from segment to
/// segment of a strip or loop and from edge to edge of a polygon drawn as lines, reset before
/// every segment of GL_LINES and at the first edge of every polygon.
struct StippleCounter {
    count: u32,
    reset_each_line: bool,
    /// The provoking vertex of the polygon whose edges are being drawn (the triangles a quad
    /// or polygon is cut into share it).
    polygon: Option<u32>,
}

impl StippleCounter {
    /// The counter at the start of segment a→b, advanced past it.
    fn segment(&mut self, a: &WinVertex, b: &WinVertex) -> u32 {
        let s = self.count;
        self.count = s.wrapping_add(line_fragments(a, b));
        s
    }
}

/// A draw whose filled triangles take per-fragment inputs: pixel mode's lighting inputs
/// and/or its texture units, with their indices in the queue once a triangle needed them.
struct PixelDraw<'a> {
    inputs: Option<PixelInputs<'a>>,
    lighting: Option<u32>,
    texture: Option<&'a Arc<TextureSnapshot>>,
    texture_index: Option<u32>,
}

/// What a draw's triangles take per fragment beyond their colours: `lighting` in pixel
/// mode, `texture` when a unit textures.
#[derive(Clone, Copy, Default)]
pub struct FragmentInputs<'a> {
    pub lighting: Option<PixelInputs<'a>>,
    pub texture: Option<&'a Arc<TextureSnapshot>>,
}

impl PrimitiveRasterizer<'_, '_> {
    /// Two-sided stencil: the next primitives are of facing `front` (points, lines and
    /// bitmaps are front-facing; polygons drawn as lines or points keep their facing).
    #[inline(always)]
    fn stencil_facing(&mut self, front: bool) {
        if let Some(states) = &self.stencil_facings {
            if front != self.stencil_front {
                self.stencil_front = front;
                self.queue.set_state(&states[usize::from(!front)]);
            }
        }
    }

    /// Queues `prim`; in explain mode, notes its origin if it may touch the pixel.
    #[inline]
    fn push(&mut self, prim: RasterPrim, src: Source, front: bool, drawn_from: [usize; 3]) {
        self.stencil_facing(front);
        if let Some(e) = self.explain.as_mut() {
            if prim.may_touch(e.pixel.0, e.pixel.1) {
                e.found.push(PrimOrigin {
                    item: self.queue.len(),
                    number: e.number,
                    source: src.v,
                    n_source: src.n,
                    provoking: src.provoking,
                    front,
                    clipped: src.clipped,
                    drawn_from,
                });
            }
        }
        self.queue.push(prim);
    }

    /// Vertex `i` with the colours of the given facing.
    #[inline]
    fn clip_vertex(&self, i: u32, back: bool, edge: bool) -> ClipVertex {
        let i = i as usize;
        let sh = self.sh;
        let (color, secondary) = if back && self.two_sided {
            (
                sh.back[i],
                if self.secondary {
                    sh.back_secondary[i]
                } else {
                    Vec4::ZERO
                },
            )
        } else {
            (
                sh.front[i],
                if self.secondary {
                    sh.front_secondary[i]
                } else {
                    Vec4::ZERO
                },
            )
        };
        ClipVertex {
            pos: sh.clip[i],
            color,
            secondary,
            fog: sh.fog.get(i).copied().unwrap_or(0.0),
            edge,
        }
    }

    /// The colour a flat-shaded primitive takes from its provoking vertex (colour sum done).
    fn flat_color(&self, provoking: u32, back: bool) -> Vec4 {
        let v = self.clip_vertex(provoking, back, true);
        if self.secondary {
            sum_colors(v.color, v.secondary)
        } else {
            v.color
        }
    }

    fn primitive(&mut self, p: Primitive) {
        if let Some(e) = self.explain.as_mut() {
            e.number += 1;
        }
        match p {
            Primitive::Point(i) => self.point(i),
            Primitive::Line { a, b } => self.line(a, b),
            Primitive::Triangle {
                v,
                provoking,
                edges,
            } => self.triangle(v, provoking, edges),
        }
    }

    /// The pre-projected window vertex `i` with the colours of the given facing.
    #[inline]
    fn window_vertex(&self, i: u32, back: bool) -> WinVertex {
        if !(back && self.two_sided) {
            // Projected with the front colours already.
            return self.projected.window[i as usize];
        }
        let c = self.clip_vertex(i, back, true);
        WinVertex {
            color: c.color,
            secondary: c.secondary,
            fog: c.fog,
            ..self.projected.window[i as usize]
        }
    }

    fn point(&mut self, i: u32) {
        if self.projected.outcode[i as usize] != 0 {
            return;
        }
        let w = self.window_vertex(i, false);
        let color = self.point_color(w.color, w.secondary, self.sh.tex.get(i as usize));
        let color = self.fog.map_or(color, |f| f.apply(color, w.fog));
        let src = Source {
            v: [i; 3],
            n: 1,
            provoking: i,
            clipped: false,
        };
        let prim = RasterPrim::Point {
            x: w.x,
            y: w.y,
            z: w.z,
            size: self
                .sh
                .point_size
                .get(i as usize)
                .copied()
                .unwrap_or(self.raster.point_size),
            color,
        };
        self.push(prim, src, true, [0; 3]);
    }

    /// A point's colour before fog: `primary` textured at coordinates `tex` when the draw
    /// textures — constant over the point, so sampled once, magnified (the derivatives are
    /// zero, λ = −∞) —, then the colour sum with `secondary`.
    fn point_color(&self, primary: Vec4, secondary: Vec4, tex: Option<&TexCoords>) -> Vec4 {
        let primary = match (self.pixel.as_ref().and_then(|p| p.texture), tex) {
            (Some(t), Some(tc)) => Vec4::from_array(t.shade(
                &tc.map(|c| c.to_array()),
                &[f32::NEG_INFINITY; MAX_TEXTURE_UNITS],
                primary.to_array(),
            )),
            _ => primary,
        };
        if self.secondary {
            sum_colors(primary, secondary)
        } else {
            primary
        }
    }

    fn line(&mut self, a: u32, b: u32) {
        let inside = self.projected.outcode[a as usize] | self.projected.outcode[b as usize] == 0;
        // A textured draw's segment carries its ends' texture coordinates (clipped with it).
        let textured = self.pixel.as_ref().is_some_and(|p| p.texture.is_some());
        let (mut wa, mut wb, ends) = if inside {
            let ends = textured.then(|| [self.phong_vertex(a), self.phong_vertex(b)]);
            (
                self.window_vertex(a, false),
                self.window_vertex(b, false),
                ends,
            )
        } else if textured {
            let end = |i| PhongClipVertex {
                base: self.clip_vertex(i, false, true),
                attr: self.phong_vertex(i),
            };
            let Some((ca, cb)) = clip_line(end(a), end(b), &self.projected.user_planes) else {
                return;
            };
            let (wa, wb) = (self.vt.to_window(&ca.base), self.vt.to_window(&cb.base));
            (wa, wb, Some([ca.attr, cb.attr]))
        } else {
            let (va, vb) = (
                self.clip_vertex(a, false, true),
                self.clip_vertex(b, false, true),
            );
            let Some((ca, cb)) = clip_line(va, vb, &self.projected.user_planes) else {
                return;
            };
            (self.vt.to_window(&ca), self.vt.to_window(&cb), None)
        };
        let flat = self.flat.then_some(b);
        let shading = self.line_shading(flat, false, ends.is_some(), [&mut wa, &mut wb]);
        let src = Source {
            v: [a, b, b],
            n: 2,
            provoking: b,
            clipped: !inside,
        };
        let stipple = self.raster.line_stipple.map(|st| {
            if self.stipple.reset_each_line {
                self.stipple.count = 0;
            }
            (st, self.stipple.segment(&wa, &wb))
        });
        let prim = RasterPrim::Line {
            a: wa,
            b: wb,
            width: self.raster.line_width,
            shading,
            z_offset: 0.0,
            stipple,
        };
        self.push_line(prim, ends, src, true, [0, 1, 1]);
    }

    /// How a segment a→b is coloured: flat from the provoking vertex `flat` (its colours of
    /// facing `back`), or smooth. A textured segment is textured before the colour sum, so
    /// a flat one takes the provoking colours at both ends and is drawn smooth.
    fn line_shading(
        &self,
        flat: Option<u32>,
        back: bool,
        textured: bool,
        ends: [&mut WinVertex; 2],
    ) -> LineShading {
        let smooth = LineShading::Smooth {
            secondary: self.secondary,
        };
        match flat {
            None => smooth,
            Some(p) if textured => {
                let c = self.clip_vertex(p, back, true);
                for w in ends {
                    w.color = c.color;
                    w.secondary = c.secondary;
                }
                smooth
            }
            Some(p) => LineShading::Flat(self.flat_color(p, back)),
        }
    }

    /// Queues a segment (`push`), or a textured one with its ends' texture coordinates.
    fn push_line(
        &mut self,
        prim: RasterPrim,
        ends: Option<[PhongVertex; 2]>,
        src: Source,
        front: bool,
        drawn_from: [usize; 3],
    ) {
        let Some([ea, eb]) = ends else {
            return self.push(prim, src, front, drawn_from);
        };
        let texture = self.texture_index();
        self.stencil_facing(front);
        let attrs = PhongPrim {
            v: [ea, eb, eb],
            lighting: PhongPrim::NONE,
            texture,
            front,
        };
        self.queue.push_phong(prim, attrs);
    }

    /// The queue index of the draw's texture units (queued at the first primitive that
    /// needs them); `PhongPrim::NONE` for an untextured draw.
    fn texture_index(&mut self) -> u32 {
        let Some(p) = self.pixel.as_mut() else {
            return PhongPrim::NONE;
        };
        match (p.texture, p.texture_index) {
            (None, _) => PhongPrim::NONE,
            (Some(_), Some(i)) => i,
            (Some(t), None) => {
                let i = self.queue.push_texture(Arc::clone(t));
                p.texture_index = Some(i);
                i
            }
        }
    }

    /// Clips a triangle that crosses the view volume and projects the resulting polygon.
    fn clip_and_project(
        &self,
        v: [u32; 3],
        edges: [bool; 3],
        back: bool,
        mask: Outcode,
    ) -> Option<ClippedPolygon> {
        let tri = [0, 1, 2].map(|k| self.clip_vertex(v[k], back, edges[k]));
        let poly = clip_triangle(tri, mask, &self.projected.user_planes)?;
        let mut out = ClippedPolygon {
            n: poly.len,
            win: [self.projected.window[0]; MAX_CLIPPED],
            flags: [false; MAX_CLIPPED],
        };
        for (k, cv) in poly.vertices().iter().enumerate() {
            out.win[k] = self.vt.to_window(cv);
            out.flags[k] = cv.edge;
        }
        Some(out)
    }

    /// Whether a polygon of the given window-space winding is front-facing, and culled.
    #[inline]
    fn facing(&self, area: f64) -> (bool, bool) {
        facing(self.raster, area)
    }

    fn triangle(&mut self, v: [u32; 3], provoking: u32, edges: [bool; 3]) {
        if self.pixel.is_some() && self.phong_triangle(v, provoking, edges) {
            return;
        }
        let codes = per_vertex(v, |i| self.projected.outcode[i as usize]);
        if codes[0] & codes[1] & codes[2] != 0 {
            return;
        }
        let mask = codes[0] | codes[1] | codes[2];
        if mask == 0 {
            // Inside the view volume: the vertices projected once per draw serve as they are.
            let w = per_vertex(v, |i| &self.projected.window[i as usize]);
            let (front, culled) = self.facing(signed_area(w[0], w[1], w[2]));
            if culled {
                return;
            }
            let back = !front;
            // (`indexed` is set only for smooth shading without explain mode.)
            if let Some(base) = self
                .indexed
                .filter(|_| self.mode_of(front) == PolygonMode::Fill && !(back && self.two_sided))
            {
                // The common case: the queue refers to the projected vertices.
                let affine =
                    self.affine && self.fog.is_none() && nearly_affine_weights([w[0], w[1], w[2]]);
                let offset = self.fill_offset();
                self.stencil_facing(front);
                self.queue
                    .push_triangle(v.map(|i| base + i), self.secondary, affine, offset);
                return;
            }
            let win = per_vertex(v, |i| self.window_vertex(i, back));
            let src = Source {
                v,
                n: 3,
                provoking,
                clipped: false,
            };
            self.polygon(&win, &edges, front, src, None);
            return;
        }
        // Facing from the window-space area of the clipped polygon (section 3.5.1).
        let Some(mut p) = self.clip_and_project(v, edges, false, mask) else {
            return;
        };
        let (front, culled) = self.facing(polygon_area(&p.win[..p.n]));
        if culled {
            return;
        }
        if !front && self.two_sided {
            // Back faces of two-sided lighting take the back colours: clip again with them.
            let Some(again) = self.clip_and_project(v, edges, true, mask) else {
                return;
            };
            p = again;
        }
        let src = Source {
            v,
            n: 3,
            provoking,
            clipped: true,
        };
        self.polygon(&p.win[..p.n], &p.flags[..p.n], front, src, None);
    }

    /// The polygon mode of a facing.
    fn mode_of(&self, front: bool) -> PolygonMode {
        if front {
            self.raster.polygon_mode_front
        } else {
            self.raster.polygon_mode_back
        }
    }

    /// Pixel mode's inputs of vertex `i`.
    #[inline]
    fn phong_vertex(&self, i: u32) -> PhongVertex {
        let i = i as usize;
        let p = self.pixel.as_ref().expect("pixel mode");
        let sh = self.sh;
        let tex = sh
            .tex
            .get(i)
            .copied()
            .unwrap_or([Vec4::ZERO; MAX_TEXTURE_UNITS]);
        match &p.inputs {
            Some(inputs) => PhongVertex::new(sh.eye[i], sh.eye_normal[i], inputs.colors[i], tex),
            None => PhongVertex::new(Vec4::ZERO, Vec3::ZERO, Vec4::ONE, tex),
        }
    }

    /// Pixel mode or texturing: queues triangle `v` (clipped as `triangle` clips) to be lit
    /// and/or textured per fragment — filled, or (textured) as its outline or corners.
    /// False when the ordinary path draws it (an untextured polygon not drawn GL_FILL).
    /// (Not inlined: it would make the ordinary path's `triangle` bigger.)
    #[inline(never)]
    fn phong_triangle(&mut self, v: [u32; 3], provoking: u32, edges: [bool; 3]) -> bool {
        let codes = v.map(|i| self.projected.outcode[i as usize]);
        if codes[0] & codes[1] & codes[2] != 0 {
            return true;
        }
        let mask = codes[0] | codes[1] | codes[2];
        // (Spelled out: `map`'s closure stayed a call per vertex.)
        let attr = [
            self.phong_vertex(v[0]),
            self.phong_vertex(v[1]),
            self.phong_vertex(v[2]),
        ];
        let textured = self.pixel.as_ref().is_some_and(|p| p.texture.is_some());
        let src = Source {
            v,
            n: 3,
            provoking,
            clipped: mask != 0,
        };
        if mask == 0 {
            let w = v.map(|i| &self.projected.window[i as usize]);
            let (front, culled) = self.facing(signed_area(w[0], w[1], w[2]));
            if culled {
                return true;
            }
            let fill = self.mode_of(front) == PolygonMode::Fill;
            if !(fill || textured) {
                return false;
            }
            let win = v.map(|i| self.window_vertex(i, !front));
            if fill {
                self.phong_fan(&win, &attr, front, provoking);
            } else {
                self.polygon(&win, &edges, front, src, Some(&attr));
            }
            return true;
        }
        let Some(mut p) = self.clip_phong(v, edges, attr, false, mask) else {
            return true;
        };
        let n = p.n;
        let (front, culled) = self.facing(polygon_area(&p.win[..n]));
        if culled {
            return true;
        }
        let fill = self.mode_of(front) == PolygonMode::Fill;
        if !(fill || textured) {
            return false;
        }
        if !front && self.two_sided {
            // Back faces of two-sided lighting take the back colours: clip again with them.
            let Some(again) = self.clip_phong(v, edges, attr, true, mask) else {
                return true;
            };
            p = again;
        }
        if fill {
            self.phong_fan(&p.win[..n], &p.attrs[..n], front, provoking);
        } else {
            self.polygon(&p.win[..n], &p.flags[..n], front, src, Some(&p.attrs[..n]));
        }
        true
    }

    /// `clip_and_project` of a triangle with its per-fragment inputs.
    fn clip_phong(
        &self,
        v: [u32; 3],
        edges: [bool; 3],
        attr: [PhongVertex; 3],
        back: bool,
        mask: Outcode,
    ) -> Option<ClippedPhong> {
        let tri = [0, 1, 2].map(|k| PhongClipVertex {
            base: self.clip_vertex(v[k], back, edges[k]),
            attr: attr[k],
        });
        let poly = clip_polygon(tri, mask, &self.projected.user_planes)?;
        let mut out = ClippedPhong {
            n: poly.len,
            win: [self.projected.window[0]; MAX_CLIPPED],
            attrs: [attr[0]; MAX_CLIPPED],
            flags: [false; MAX_CLIPPED],
        };
        for (k, cv) in poly.vertices().iter().enumerate() {
            out.win[k] = self.vt.to_window(&cv.base);
            out.attrs[k] = cv.attr;
            out.flags[k] = cv.base.edge;
        }
        Some(out)
    }

    /// Queues a convex window-space polygon as a fan of pixel-mode triangles (the split the
    /// ordinary path makes). Explain mode draws through `rasterize`, never here.
    fn phong_fan(&mut self, win: &[WinVertex], attr: &[PhongVertex], front: bool, provoking: u32) {
        let offset = self.fill_offset();
        // Flat shading (lit per vertex): every vertex takes the provoking vertex's colours.
        let flat = self.flat.then(|| self.clip_vertex(provoking, !front, true));
        let texture = self.texture_index();
        let Some(p) = self.pixel.as_mut() else {
            return;
        };
        let lighting = match (p.inputs, p.lighting) {
            (None, _) => PhongPrim::NONE,
            (Some(_), Some(i)) => i,
            (Some(inputs), None) => {
                let i = self
                    .queue
                    .push_lighting(PixelLighting::new(inputs.lighting));
                p.lighting = Some(i);
                i
            }
        };
        // (Made only under flat shading: a copy of MAX_CLIPPED vertices per triangle else.)
        let win_flat: [WinVertex; MAX_CLIPPED];
        let win = match flat {
            Some(f) => {
                win_flat = std::array::from_fn(|k| WinVertex {
                    color: f.color,
                    secondary: f.secondary,
                    ..win[k.min(win.len() - 1)]
                });
                &win_flat[..win.len()]
            }
            None => win,
        };
        // `fast`: the colours linearly where that keeps them within half a level (the
        // texture coordinates stay perspective-correct; `rasterize_phong` decides the rest).
        let affine = self.affine && lighting == PhongPrim::NONE && self.fog.is_none();
        for k in 1..win.len() - 1 {
            let v = [win[0], win[k], win[k + 1]];
            let shading = TriangleShading::Smooth {
                secondary: self.secondary,
                linear: affine && nearly_affine_weights([&v[0], &v[1], &v[2]]),
            };
            let prim = RasterPrim::Triangle { v, shading, offset };
            let attrs = PhongPrim {
                v: [attr[0], attr[k], attr[k + 1]],
                lighting,
                texture,
                front,
            };
            self.stencil_facing(front);
            self.queue.push_phong(prim, attrs);
        }
    }

    /// How a filled triangle's colours vary: `flat` is its flat colour under GL_FLAT.
    #[inline]
    fn fill_shading(&self, flat: Option<Vec4>) -> TriangleShading {
        match flat {
            Some(c) => TriangleShading::Flat(c),
            None => TriangleShading::Smooth {
                secondary: self.secondary,
                linear: false,
            },
        }
    }

    /// A filled triangle's polygon offset (GL_POLYGON_OFFSET_FILL).
    #[inline]
    fn fill_offset(&self) -> Option<DepthOffset> {
        let r = self.raster;
        r.offset_fill.then_some(DepthOffset {
            factor: r.offset_factor,
            units: r.offset_units,
        })
    }

    /// Rasterizes a convex window-space polygon (a triangle, or what clipping left of one)
    /// in the polygon mode of its facing; `attrs`: its vertices' per-fragment inputs, which
    /// texture its outline or corners (a textured draw; GL_FILL goes by `phong_fan`).
    fn polygon(
        &mut self,
        win: &[WinVertex],
        flags: &[bool],
        front: bool,
        src: Source,
        attrs: Option<&[PhongVertex]>,
    ) {
        let n = win.len();
        let r = self.raster;
        let mode = if front {
            r.polygon_mode_front
        } else {
            r.polygon_mode_back
        };
        let offset_on = match mode {
            PolygonMode::Fill => r.offset_fill,
            PolygonMode::Line => r.offset_line,
            PolygonMode::Point => r.offset_point,
        };
        let offset = offset_on.then_some(DepthOffset {
            factor: r.offset_factor,
            units: r.offset_units,
        });
        let flat = self.flat.then(|| self.flat_color(src.provoking, !front));
        let z_off = || {
            offset.map_or(0.0, |o| {
                depth_offset(&win[0], &win[1], &win[2], o, self.depth_resolution)
            })
        };
        match mode {
            PolygonMode::Fill => {
                let shading = self.fill_shading(flat);
                for k in 1..n - 1 {
                    let mut v = [win[0], win[k], win[k + 1]];
                    if self.affine && flat.is_none() && self.fog.is_none() {
                        nearly_affine(&mut v);
                    }
                    let prim = RasterPrim::Triangle { v, shading, offset };
                    self.push(prim, src, front, [0, k, k + 1]);
                }
            }
            PolygonMode::Line => {
                let z_off = z_off();
                let flat = self.flat.then_some(src.provoking);
                if self.stipple.polygon != Some(src.provoking) {
                    self.stipple.polygon = Some(src.provoking);
                    self.stipple.count = 0;
                }
                // Edges from the closing one (n−1 → 0) on, as Mesa orders them: it decides
                // where the stipple pattern starts and which edge writes a shared corner last.
                for k in (0..n).map(|j| (j + n - 1) % n) {
                    if flags[k] {
                        let (mut a, mut b) = (win[k], win[(k + 1) % n]);
                        let stipple = r.line_stipple.map(|st| (st, self.stipple.segment(&a, &b)));
                        let ends = attrs.map(|t| [t[k], t[(k + 1) % n]]);
                        let textured = ends.is_some();
                        let shading = self.line_shading(flat, !front, textured, [&mut a, &mut b]);
                        let prim = RasterPrim::Line {
                            a,
                            b,
                            width: r.line_width,
                            shading,
                            z_offset: z_off,
                            stipple,
                        };
                        self.push_line(prim, ends, src, front, [k, (k + 1) % n, 0]);
                    }
                }
            }
            PolygonMode::Point => {
                let z_off = z_off();
                for k in 0..n {
                    if flags[k] {
                        let w = &win[k];
                        let color = match attrs {
                            // Textured: the provoking colours (flat) or its own, textured
                            // at its coordinates, summed.
                            Some(t) => {
                                let (p, s) = if self.flat {
                                    let c = self.clip_vertex(src.provoking, !front, true);
                                    (c.color, c.secondary)
                                } else {
                                    (w.color, w.secondary)
                                };
                                self.point_color(p, s, Some(&t[k].tex))
                            }
                            None => flat.unwrap_or(if self.secondary {
                                sum_colors(w.color, w.secondary)
                            } else {
                                w.color
                            }),
                        };
                        let z = (w.z + z_off).clamp(0.0, 1.0);
                        let color = self.fog.map_or(color, |f| f.apply(color, w.fog));
                        let prim = RasterPrim::Point {
                            x: w.x,
                            y: w.y,
                            z,
                            size: r.point_size,
                            color,
                        };
                        self.push(prim, src, front, [k, 0, 0]);
                    }
                }
            }
        }
    }
}

/// `f` of a triangle's three vertex indices. (`[T; 3]::map` of large values went through
/// generic array machinery that cost ~60 instructions a vertex in the per-triangle path.)
#[inline(always)]
fn per_vertex<T>(v: [u32; 3], f: impl Fn(u32) -> T) -> [T; 3] {
    [f(v[0]), f(v[1]), f(v[2])]
}

/// What clipping left of a triangle with per-fragment inputs (`clip_phong`).
struct ClippedPhong {
    n: usize,
    win: [WinVertex; MAX_CLIPPED],
    attrs: [PhongVertex; MAX_CLIPPED],
    flags: [bool; MAX_CLIPPED],
}

/// What clipping left of a triangle, in window coordinates, with boundary-edge flags.
struct ClippedPolygon {
    n: usize,
    win: [WinVertex; MAX_CLIPPED],
    flags: [bool; MAX_CLIPPED],
}

/// `fast`: gives a triangle one 1/w — which makes the rasterizer interpolate its colours
/// linearly — where that keeps every colour within `AFFINE_MAX_ERROR` (half a level).
fn nearly_affine(v: &mut [WinVertex; 3]) {
    if nearly_affine_weights([&v[0], &v[1], &v[2]]) {
        v[1].inv_w = v[0].inv_w;
        v[2].inv_w = v[0].inv_w;
    }
}

/// Whether `nearly_affine` gives the triangle `v` one 1/w.
#[inline]
fn nearly_affine_weights(v: [&WinVertex; 3]) -> bool {
    let w = [v[0].inv_w, v[1].inv_w, v[2].inv_w];
    let (lo, hi) = (w[0].min(w[1]).min(w[2]), w[0].max(w[1]).max(w[2]));
    if !(lo > 0.0) {
        return false;
    }
    let spread = (hi - lo) / lo;
    let change = |f: fn(&WinVertex) -> Vec4| {
        let (a, b, c) = (f(v[0]), f(v[1]), f(v[2]));
        (a - b)
            .abs()
            .max((a - c).abs())
            .max((b - c).abs())
            .max_element()
    };
    let dc = change(|x| x.color).max(change(|x| x.secondary));
    spread * dc <= AFFINE_MAX_ERROR
}

/// Whether a polygon of window-space winding `area` is front-facing (section 2.14.1), and
/// whether it is culled (section 3.5.1).
#[inline]
pub fn facing(r: &RasterState, area: f64) -> (bool, bool) {
    let front = (area >= 0.0) == (r.front_face == FrontFace::Ccw);
    let culled = r.cull_enabled
        && match r.cull_face {
            Face::Front => front,
            Face::Back => !front,
            Face::FrontAndBack => true,
        };
    (front, culled)
}

/// Twice the signed area of a window-space polygon (> 0: counter-clockwise).
pub fn polygon_area(v: &[WinVertex]) -> f64 {
    let n = v.len();
    (0..n)
        .map(|i| {
            let (a, b) = (&v[i], &v[(i + 1) % n]);
            a.x as f64 * b.y as f64 - b.x as f64 * a.y as f64
        })
        .sum()
}
