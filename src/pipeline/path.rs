//! The drawing machinery of one context — no GL state lives here: the vertices being
//! recorded, the draws recorded and not yet run (`deferred`), the primitives queued and not
//! yet rasterized (`queue`), and the last state snapshot (reused while the state stays).

use std::sync::Arc;

use crate::lighting::{LightingState, LitState};
use crate::raster::queue::{RasterQueue, FLUSH_AT};
use crate::state::enums::PrimitiveMode;
use crate::vertex::batch::VertexBatch;
use crate::vertex::fetch::FetchedVertices;
use crate::vertex::remap::{ChunkRemap, ValueRemap};

use super::deferred::Deferred;
use super::draw::{Draw, DrawObserver, DrawSnapshot, LitSegment, SnapshotInputs, StippleLink};

#[derive(Default)]
pub struct DrawPath {
    /// Vertices of the draw being specified (glBegin/glEnd) or fetched (vertex arrays).
    pub batch: VertexBatch,
    /// Parts of `batch` lit before a glMaterial inside glBegin/glEnd.
    pub segments: Vec<LitSegment>,
    /// Draws recorded but not yet transformed and lit.
    pub deferred: Deferred,
    /// Primitives drawn but not yet rasterized.
    pub queue: RasterQueue,
    snapshot: Option<Arc<DrawSnapshot>>,
    /// The index remap of indexed draws' chunks (kept for the next draw).
    pub remap: ChunkRemap,
    /// The value remap of lit glDrawArrays parts (kept for the next draw).
    pub values: ValueRemap,
    /// The columns streamed array draws fetch their parts into (kept for the next draw).
    pub fetched: FetchedVertices,
    /// The element indices of a streamed draw's part (kept for the next draw).
    pub fetch_indices: Vec<usize>,
    /// Whether the draw being recorded is textured (fixed at glBegin: glEnable is not
    /// allowed inside glBegin/glEnd), so its vertices carry texture coordinates.
    pub textured: bool,
    /// Whether the draw being recorded carries fog coordinates and secondary colours (the
    /// batch's optional columns, fixed at glBegin as `textured` is).
    pub columns: crate::vertex::batch::OptionalColumns,
    /// Whether the draw being recorded comes from glBegin/glEnd (set by glBegin after
    /// `begin`): such a draw may join the one recorded just before it (`Draw::joins`).
    pub joinable: bool,
    /// The stipple chain the draw being recorded is a part of (set by the cut that draws
    /// it; taken by `submit`).
    pub stipple: Option<StippleLink>,
}

impl DrawPath {
    /// The snapshot of state `s`: the last one while it still serves, a new one otherwise.
    pub fn snapshot(&mut self, s: &SnapshotInputs<'_>) -> Arc<DrawSnapshot> {
        match &self.snapshot {
            Some(last) if last.serves(s) => Arc::clone(last),
            last => {
                let pool = &mut self.deferred.snapshots;
                let fresh = || Arc::new(DrawSnapshot::build(s, last.as_deref()));
                let new = match pool.take() {
                    // (The pool keeps only snapshots no one else holds.)
                    Some(mut spare) => match Arc::get_mut(&mut spare) {
                        Some(own) => {
                            own.rebuild(s, last.as_deref(), pool);
                            spare
                        }
                        None => fresh(),
                    },
                    None => fresh(),
                };
                self.snapshot = Some(Arc::clone(&new));
                new
            }
        }
    }

    /// Starts recording a new draw (`textured`: with texture coordinates).
    pub fn begin(&mut self, textured: bool) {
        self.batch.clear();
        self.segments.clear();
        self.textured = textured;
        self.joinable = false;
    }

    /// The vertices recorded so far are lit with `lighting` (a glMaterial inside glBegin/glEnd
    /// is about to change it).
    pub fn end_segment(&mut self, lighting: &LightingState) {
        let end = self.batch.len();
        if self.segments.last().map_or(0, |s| s.end) < end {
            self.segments.push(LitSegment {
                end,
                lighting: lit_now(lighting),
            });
        }
    }

    /// Draws the recorded batch as `mode` with `snapshot`: recorded for later, or — with an
    /// observer (explain mode) — run at once, after everything recorded before it.
    /// Returns whether the queue is long enough that the caller should rasterize it now.
    pub fn submit(
        &mut self,
        mode: PrimitiveMode,
        snapshot: Arc<DrawSnapshot>,
        observer: Option<&mut dyn DrawObserver>,
    ) -> bool {
        let joinable = std::mem::take(&mut self.joinable);
        let fresh = self.deferred.fresh_batch();
        let draw = Draw {
            mode,
            batch: std::mem::replace(&mut self.batch, fresh),
            snapshot,
            segments: std::mem::take(&mut self.segments),
            joinable,
            stipple: self.stipple.take(),
        };
        match observer {
            Some(o) => self.deferred.run_now(draw, &mut self.queue, o),
            None => {
                self.deferred.record_or_join(draw);
                if !self.deferred.due() {
                    return false;
                }
                self.deferred.run(&mut self.queue);
            }
        }
        self.queue.len() >= FLUSH_AT
    }

    /// Transforms, lights and queues the recorded draws (before anything that must come after
    /// them in the raster queue, such as a glClear).
    pub fn run_deferred(&mut self) {
        self.deferred.run(&mut self.queue);
    }
}

/// `lighting` with its set-up built, for vertices lit with it whatever comes after.
pub fn lit_now(lighting: &LightingState) -> Arc<LitState> {
    let lit = LitState::new(lighting.clone());
    let _ = lit.setup();
    Arc::new(lit)
}
