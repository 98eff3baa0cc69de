//! Deferred transform and lighting: a draw (glEnd, glDrawArrays, …) records its vertices and
//! a copy of the state it needs here instead of being shaded at once; when the picture is
//! needed (or enough has piled up) the recorded draws are transformed, lit and turned into
//! raster primitives on all threads, each thread taking a contiguous run of draws so the
//! primitives still reach the raster queue in the order they were drawn. Immediate-mode
//! programs issue many small draws — too small each to pay for starting a thread — and this
//! lets their lighting use every core.

use std::mem;

use crate::lighting::LightingState;
use crate::raster::clip::UserPlanes;
use crate::raster::queue::RasterQueue;
use crate::state::enums::PrimitiveMode;
use crate::state::{FragmentState, RasterState, Viewport};
use crate::vertex::batch::{ShadedVertices, VertexBatch};

use super::threads::configured_threads;
use super::transform::{transform_and_shade, DrawTransform};
use super::{rasterize_with, PixelInputs, Projected, RasterInputs};

/// Vertices below which the recorded draws are processed on the calling thread.
const MIN_PARALLEL_VERTICES: usize = 4096;
/// Recorded vertices at which the next draw runs them (bounds the memory held).
pub const RUN_AT: usize = 1 << 16;

/// One recorded draw: its vertices and everything its T&L and primitive setup read.
struct PendingDraw {
    mode: PrimitiveMode,
    batch: VertexBatch,
    transform: DrawTransform,
    lighting: LightingState,
    raster: RasterState,
    fragment: FragmentState,
    viewport: Viewport,
    clip_planes: UserPlanes,
    depth_bits: u32,
}

impl PendingDraw {
    /// Shades the draw and queues its primitives, with scratch space of the caller's.
    fn run(&self, shaded: &mut ShadedVertices, projected: &mut Projected, queue: &mut RasterQueue) {
        shaded.clear();
        let n = self.batch.len();
        transform_and_shade(&self.transform, &self.lighting, &self.batch, 0..n, shaded);
        let inputs = RasterInputs {
            raster: &self.raster,
            fragment: &self.fragment,
            viewport: &self.viewport,
            clip_planes: self.clip_planes,
        };
        let pixel = (self.transform.pixel && self.lighting.enabled).then_some(PixelInputs {
            lighting: &self.lighting,
            colors: &self.batch.color,
        });
        rasterize_with(
            self.mode,
            &self.batch,
            shaded,
            &inputs,
            projected,
            queue,
            self.depth_bits,
            None,
            pixel,
        );
    }
}

/// The draws recorded since the last run.
#[derive(Default)]
pub struct Deferred {
    draws: Vec<PendingDraw>,
    vertices: usize,
    /// Emptied batches kept for the next draws (no allocation per draw once warm).
    spare: Vec<VertexBatch>,
}

/// What `record` needs from the context, borrowed.
pub struct DrawState<'a> {
    pub transform: DrawTransform,
    pub lighting: &'a LightingState,
    pub raster: &'a RasterState,
    pub fragment: &'a FragmentState,
    pub viewport: &'a Viewport,
    pub clip_planes: UserPlanes,
    pub depth_bits: u32,
}

impl Deferred {
    pub fn is_empty(&self) -> bool {
        self.draws.is_empty()
    }

    pub fn vertices(&self) -> usize {
        self.vertices
    }

    /// Records a draw of `batch`, which is taken (and replaced by an empty one).
    pub fn record(&mut self, mode: PrimitiveMode, batch: &mut VertexBatch, s: DrawState<'_>) {
        let fresh = self.spare.pop().unwrap_or_default();
        let batch = mem::replace(batch, fresh);
        self.vertices += batch.len();
        self.draws.push(PendingDraw {
            mode,
            batch,
            transform: s.transform,
            lighting: s.lighting.clone(),
            raster: *s.raster,
            fragment: *s.fragment,
            viewport: *s.viewport,
            clip_planes: s.clip_planes,
            depth_bits: s.depth_bits,
        });
    }

    /// Transforms, lights and assembles every recorded draw into `queue`, in order.
    pub fn run(
        &mut self,
        queue: &mut RasterQueue,
        shaded: &mut ShadedVertices,
        projected: &mut Projected,
    ) {
        if self.draws.is_empty() {
            return;
        }
        let threads = if self.vertices < MIN_PARALLEL_VERTICES {
            1
        } else {
            configured_threads()
        };
        let mut draws = mem::take(&mut self.draws);
        if threads == 1 || draws.len() == 1 {
            for d in &draws {
                d.run(shaded, projected, queue);
            }
        } else {
            // Contiguous runs of draws of about equal vertex counts, one per thread; each
            // thread owns its run (the lighting state's setup cache is not shareable).
            let per_thread = self.vertices.div_ceil(threads);
            let mut runs: Vec<Vec<PendingDraw>> = Vec::with_capacity(threads);
            let mut current = Vec::new();
            let mut count = 0;
            for d in draws.drain(..) {
                count += d.batch.len();
                current.push(d);
                if count >= per_thread && runs.len() + 1 < threads {
                    runs.push(mem::take(&mut current));
                    count = 0;
                }
            }
            runs.push(current);
            let mine = runs.remove(0);
            let results: Vec<(Vec<PendingDraw>, RasterQueue)> = std::thread::scope(|scope| {
                let handles: Vec<_> = runs
                    .into_iter()
                    .map(|run| {
                        scope.spawn(move || {
                            let (mut sh, mut pr, mut q) = Default::default();
                            run.iter().for_each(|d| d.run(&mut sh, &mut pr, &mut q));
                            (run, q)
                        })
                    })
                    .collect();
                // The calling thread takes the first run, straight into the main queue.
                for d in &mine {
                    d.run(shaded, projected, queue);
                }
                draws.extend(mine);
                handles
                    .into_iter()
                    .map(|h| h.join().expect("a T&L thread panicked"))
                    .collect()
            });
            for (run, mut q) in results {
                queue.append(&mut q);
                draws.extend(run);
            }
        }
        for d in draws.drain(..) {
            let mut b = d.batch;
            b.clear();
            self.spare.push(b);
        }
        self.draws = draws;
        self.vertices = 0;
    }
}
