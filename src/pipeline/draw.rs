//! One draw and the one path it takes. Every draw — glEnd, glDrawArrays, glDrawElements,
//! glRect, GLU and GLUT shapes — becomes a `Draw`: its vertices (`VertexBatch`) and the
//! `DrawSnapshot` of the state it is drawn with. `Draw::run` takes it through transform →
//! lighting → primitive assembly → clipping → the raster queue, on whichever thread runs
//! it (`pipeline::deferred` decides). Explain mode watches a draw through `DrawObserver`;
//! pixel mode is a variant chosen from the snapshot's quality. Nothing else draws.

use std::sync::{Arc, Mutex};

use glam::DMat4;

use crate::lighting::{LightingState, LitState};
use crate::quality::Quality;
use crate::raster::clip::UserPlanes;
use crate::raster::queue::RasterQueue;
use crate::state::enums::{PrimitiveMode, ShadeModel};
use crate::state::{FragmentState, RasterState, TransformState, Viewport};
use crate::texture::{TextureSnapshot, TextureState};
use crate::vertex::batch::{ShadedVertices, VertexBatch};

use super::draw_pool::SnapshotPool;
use super::texcoords::DrawTexture;
use super::transform::{transform_and_shade, DrawTransform};
use super::{
    rasterize, ExplainSink, FragmentInputs, PixelInputs, Projected, RasterInputs, StippleCarry,
};

/// Everything a draw reads of the GL state, immutable. One is built per state change and
/// shared by `Arc` between all the draws recorded until the state changes again (the
/// context keeps the last one and asks `serves` before building another).
pub struct DrawSnapshot {
    pub transform: DrawTransform,
    /// The lighting state with its set-up built once (`LitState::setup`), shared by every
    /// draw of this snapshot and every thread that runs them.
    pub lighting: Arc<LitState>,
    pub raster: RasterState,
    pub fragment: FragmentState,
    pub viewport: Viewport,
    /// The enabled user clip planes, in clip coordinates.
    pub clip_planes: UserPlanes,
    pub depth_bits: u32,
    /// The texture units a textured draw samples (None: untextured).
    pub texture: Option<DrawTexture>,
    /// What the transform was derived from (to tell whether it still serves).
    modelview: DMat4,
    projection: DMat4,
    normalize: bool,
    rescale_normal: bool,
}

/// The state a snapshot is made from, borrowed from the context at the draw.
pub struct SnapshotInputs<'a> {
    pub transform: &'a TransformState,
    pub quality: Quality,
    pub lighting: &'a LightingState,
    pub raster: RasterState,
    pub fragment: FragmentState,
    pub clip_planes: UserPlanes,
    pub depth_bits: u32,
    pub texture: &'a TextureState,
}

impl DrawSnapshot {
    /// A snapshot of `s`, reusing what `previous` holds where it is still valid (the
    /// lighting state and its set-up, the derived matrices).
    pub fn build(s: &SnapshotInputs<'_>, previous: Option<&DrawSnapshot>) -> DrawSnapshot {
        let lighting = match previous {
            Some(p) if same_lighting(&p.lighting, s.lighting) => Arc::clone(&p.lighting),
            _ => {
                // Built here, once, so every draw and thread shares it.
                let previous = previous.map(|p| &*p.lighting);
                Arc::new(LitState::built_after(s.lighting.clone(), previous))
            }
        };
        Self::with_lighting(s, previous, lighting)
    }

    /// Makes this (a snapshot no draw holds any more, from `pool`) the snapshot `build`
    /// would make, reusing its allocations: its lighting state is rebuilt in place when no
    /// one else holds it (else one from the pool is), so a state change between small draws
    /// allocates nothing once the pool is warm.
    pub fn rebuild(
        &mut self,
        s: &SnapshotInputs<'_>,
        previous: Option<&DrawSnapshot>,
        pool: &mut SnapshotPool,
    ) {
        let lighting = match previous {
            Some(p) if same_lighting(&p.lighting, s.lighting) => Arc::clone(&p.lighting),
            _ => {
                let previous = previous.map(|p| &p.lighting);
                if Arc::get_mut(&mut self.lighting).is_none() {
                    if let Some(own) = pool.take_lighting() {
                        pool.keep_lighting(std::mem::replace(&mut self.lighting, own));
                    }
                }
                // (Copied first only if still shared: no spare in the pool.)
                Arc::make_mut(&mut self.lighting).rebuild_after(s.lighting, previous);
                Arc::clone(&self.lighting)
            }
        };
        if !Arc::ptr_eq(&lighting, &self.lighting) {
            pool.keep_lighting(Arc::clone(&self.lighting));
        }
        self.set_with_lighting(s, previous, lighting);
    }

    /// The snapshot of `s` lit with `lighting` (the rest derived or copied here).
    fn with_lighting(
        s: &SnapshotInputs<'_>,
        previous: Option<&DrawSnapshot>,
        lighting: Arc<LitState>,
    ) -> DrawSnapshot {
        let t = s.transform;
        DrawSnapshot {
            transform: Self::transform_of(s, previous),
            lighting,
            raster: s.raster,
            fragment: s.fragment,
            viewport: t.viewport,
            clip_planes: s.clip_planes,
            depth_bits: s.depth_bits,
            texture: Self::texture_of(s),
            modelview: *t.modelview(),
            projection: *t.projection.top(),
            normalize: t.normalize,
            rescale_normal: t.rescale_normal,
        }
    }

    /// `with_lighting` into this snapshot, field by field (a snapshot is large: building it
    /// whole and moving it in had cost three copies of it per state change).
    fn set_with_lighting(
        &mut self,
        s: &SnapshotInputs<'_>,
        previous: Option<&DrawSnapshot>,
        lighting: Arc<LitState>,
    ) {
        let t = s.transform;
        self.transform = Self::transform_of(s, previous);
        self.lighting = lighting;
        self.raster = s.raster;
        self.fragment = s.fragment;
        self.viewport = t.viewport;
        self.clip_planes = s.clip_planes;
        self.depth_bits = s.depth_bits;
        self.texture = Self::texture_of(s);
        self.modelview = *t.modelview();
        self.projection = *t.projection.top();
        self.normalize = t.normalize;
        self.rescale_normal = t.rescale_normal;
    }

    /// The draw transform of `s` (the last one's matrices reused where they still serve).
    fn transform_of(s: &SnapshotInputs<'_>, previous: Option<&DrawSnapshot>) -> DrawTransform {
        let t = s.transform;
        let mut transform = match previous {
            Some(p) if p.same_matrices(t) => p.transform.clone(),
            _ => DrawTransform::new_after(t, previous.map(|p| &p.transform)),
        };
        let (fog, size, params) = (
            s.fragment.fog.enabled,
            s.raster.point_size,
            s.raster.point_params,
        );
        transform.set_draw_options(s.quality, fog, size, params);
        transform
    }

    /// The texture units `s` samples (None: untextured).
    fn texture_of(s: &SnapshotInputs<'_>) -> Option<DrawTexture> {
        let t = s.transform;
        s.texture
            .any_enabled()
            .then(|| {
                let matrices = std::array::from_fn(|u| *t.textures[u].top());
                DrawTexture::new(s.texture, matrices, s.quality == Quality::Fast)
            })
            .flatten()
    }

    /// Whether a draw with state `s` may use this snapshot as it is.
    pub fn serves(&self, s: &SnapshotInputs<'_>) -> bool {
        // Texture state has no generation yet: a textured draw takes a snapshot of its own
        // (sharing the lighting and the matrices of the last one).
        self.texture.is_none()
            && !s.texture.any_enabled()
            && self.same_matrices(s.transform)
            && self.transform.quality == s.quality
            && self.viewport == s.transform.viewport
            && same_lighting(&self.lighting, s.lighting)
            && self.raster == s.raster
            && self.fragment == s.fragment
            && self.clip_planes == s.clip_planes
            && self.depth_bits == s.depth_bits
    }

    fn same_matrices(&self, t: &TransformState) -> bool {
        self.modelview == *t.modelview()
            && self.projection == *t.projection.top()
            && self.normalize == t.normalize
            && self.rescale_normal == t.rescale_normal
    }
}

/// Whether `snapshot` lights every vertex as `now` does: the same generation (every change
/// the set-up depends on renews it), GL_LIGHTING, and the colour that colour material
/// tracks (which glColor changes without a new generation).
fn same_lighting(snapshot: &LightingState, now: &LightingState) -> bool {
    snapshot.generation() == now.generation()
        && snapshot.enabled == now.enabled
        && snapshot.tracked_color() == now.tracked_color()
}

/// Vertices `..end` of a draw were specified before a glMaterial inside glBegin/glEnd (or
/// the one before): they are lit with `lighting`, the state of their time (section 2.6.3).
pub struct LitSegment {
    pub end: usize,
    pub lighting: Arc<LitState>,
}

/// A draw: vertices, how they are assembled, and the state they are drawn with.
pub struct Draw {
    pub mode: PrimitiveMode,
    pub batch: VertexBatch,
    pub snapshot: Arc<DrawSnapshot>,
    /// Leading parts lit with an earlier lighting state, in order; the vertices after the
    /// last one are lit with the snapshot's.
    pub segments: Vec<LitSegment>,
    /// From glBegin/glEnd (not vertex arrays or selection/feedback): `joins` may merge it.
    pub joinable: bool,
    /// A part of a draw cut into parts whose line stipple counter runs on across the cuts.
    pub stipple: Option<StippleLink>,
}

/// The parts of one cut line strip, line loop or outlined polygon share the stipple
/// counter: each part starts it where the part before left it. Parts of one chain run one
/// after the other (`Deferred` keeps an unfinished chain's parts together), so the lock is
/// never contended; it only carries the counter across threads.
#[derive(Clone)]
pub struct StippleLink {
    pub carry: Arc<Mutex<StippleCarry>>,
    /// Whether parts of the chain follow this one.
    pub more: bool,
}

impl StippleLink {
    fn get(&self) -> StippleCarry {
        *self.carry.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn set(&self, c: StippleCarry) {
        *self.carry.lock().unwrap_or_else(|e| e.into_inner()) = c;
    }
}

impl Draw {
    /// Whether this is a part of a stipple chain whose later parts are still to come.
    pub fn chain_goes_on(&self) -> bool {
        self.stipple.as_ref().is_some_and(|l| l.more)
    }

    /// Whether `next`, recorded right after this draw, may be drawn as part of it: both
    /// joinable GL_QUADS (from glBegin/glEnd) with the same state snapshot (nothing changed between
    /// them), neither indexed nor lit in segments, with the same optional columns. Mesa
    /// merges such blocks into one draw, and a draw's quads are split along 1–3 once any of
    /// its vertices is clipped (`quad_split`): joining them makes softgl split them alike.
    /// Other modes gain nothing visible from joining and are left apart.
    pub fn joins(&self, next: &Draw) -> bool {
        let (a, b) = (&self.batch, &next.batch);
        self.joinable
            && next.joinable
            && self.mode == PrimitiveMode::Quads
            && next.mode == PrimitiveMode::Quads
            && Arc::ptr_eq(&self.snapshot, &next.snapshot)
            && self.segments.is_empty()
            && next.segments.is_empty()
            && a.elements.is_empty()
            && b.elements.is_empty()
            && a.len() % 4 == 0
            && a.tex.is_empty() == b.tex.is_empty()
            && a.fog_coord.is_empty() == b.fog_coord.is_empty()
            && a.secondary.is_empty() == b.secondary.is_empty()
    }
}

/// Per-thread working space of `Draw::run`, reused from draw to draw.
#[derive(Default)]
pub struct Scratch {
    pub shaded: ShadedVertices,
    pub projected: Projected,
}

/// What a draw reports to its observer once it is queued (explain mode).
pub struct DrawInfo<'a> {
    pub mode: PrimitiveMode,
    pub batch: &'a VertexBatch,
    pub shaded: &'a ShadedVertices,
    pub lighting: &'a LightingState,
    pub flat: bool,
    pub quality: Quality,
    pub viewport: &'a Viewport,
    /// The units a textured draw samples (None: untextured).
    pub texture: Option<&'a Arc<TextureSnapshot>>,
}

/// Watches draws as they run (explain mode, `crate::explain`): which lighting state each
/// range of vertices is lit with, the primitives that may touch a pixel, the shaded draw.
pub trait DrawObserver {
    /// Vertices from `from` on are lit with `lighting`.
    fn shading(&mut self, from: usize, lighting: &LightingState);
    /// Where the draw notes the primitives that may touch the watched pixel.
    fn sink(&mut self) -> ExplainSink<'_>;
    /// The draw has been queued.
    fn drawn(&mut self, draw: DrawInfo<'_>);
}

impl Draw {
    /// Transforms and lights the draw's vertices (each lit segment with its own lighting
    /// state) and computes their texture coordinates, into `shaded`.
    pub fn shade(
        &self,
        shaded: &mut ShadedVertices,
        mut observer: Option<&mut (dyn DrawObserver + '_)>,
    ) {
        let s = &*self.snapshot;
        shaded.clear();
        let n = self.batch.len();
        let mut from = 0;
        let last = LitSegment {
            end: n,
            lighting: Arc::clone(&s.lighting),
        };
        for seg in self.segments.iter().chain(std::iter::once(&last)) {
            let to = seg.end.min(n);
            if from < to {
                if let Some(o) = observer.as_deref_mut() {
                    o.shading(from, &seg.lighting);
                }
                transform_and_shade(&s.transform, &seg.lighting, &self.batch, from..to, shaded);
                if let Some(tex) = &s.texture {
                    tex.coords(&s.transform, &self.batch, from..to, shaded);
                }
                from = to;
            }
        }
    }

    /// Transforms, lights and assembles the draw, appending its primitives to `queue`.
    pub fn run(
        &self,
        scratch: &mut Scratch,
        queue: &mut RasterQueue,
        mut observer: Option<&mut dyn DrawObserver>,
    ) {
        let s = &*self.snapshot;
        let shaded = &mut scratch.shaded;
        self.shade(shaded, observer.as_deref_mut());
        let inputs = RasterInputs {
            raster: &s.raster,
            fragment: &s.fragment,
            viewport: &s.viewport,
            clip_planes: s.clip_planes,
            affine: s.transform.quality == Quality::Fast,
        };
        // Pixel mode lights filled triangles per fragment with one lighting state: not a
        // draw whose material changed between glBegin and glEnd (lit per vertex then).
        let lighting = (s.transform.quality == Quality::Pixel
            && s.lighting.enabled
            && self.segments.is_empty()
            && observer.is_none())
        .then_some(PixelInputs {
            lighting: &s.lighting,
            colors: &self.batch.color,
        });
        let per_fragment = FragmentInputs {
            lighting,
            texture: s.texture.as_ref().map(|t| &t.units),
        };
        let sink = observer.as_deref_mut().map(|o| o.sink());
        let stipple = self.stipple.as_ref().map(StippleLink::get);
        let carried = rasterize(
            self.mode,
            &self.batch,
            shaded,
            &inputs,
            &mut scratch.projected,
            queue,
            s.depth_bits,
            sink,
            per_fragment,
            stipple.unwrap_or_default(),
        );
        if let Some(link) = &self.stipple {
            link.set(carried);
        }
        if let Some(o) = observer {
            o.drawn(DrawInfo {
                mode: self.mode,
                batch: &self.batch,
                shaded,
                lighting: &s.lighting,
                flat: s.raster.shade_model == ShadeModel::Flat,
                quality: s.transform.quality,
                viewport: &s.viewport,
                texture: s.texture.as_ref().map(|t| &t.units),
            });
        }
    }
}
