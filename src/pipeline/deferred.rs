//! Deferred transform and lighting: a draw (glEnd, glDrawArrays, …) records its vertices and
//! a copy of the state it needs here instead of being shaded at once. Every few thousand
//! vertices the recorded draws go, as one job, to persistent worker threads, which transform,
//! light and turn them into raster primitives while the application records the next ones;
//! when the picture is needed (or enough has piled up) the calling thread does the rest,
//! helps with jobs not yet started, and appends every job's primitives in submission order —
//! so they reach the raster queue in the order they were drawn, whatever the thread count.
//! Immediate-mode programs issue many small draws, too small each to pay for a thread of
//! their own; this lets their lighting run beside the program and on every core.

use std::collections::VecDeque;
use std::mem;

use crate::context::Quality;
use crate::lighting::LightingState;
use crate::raster::clip::UserPlanes;
use crate::raster::queue::RasterQueue;
use crate::state::enums::PrimitiveMode;
use crate::state::{FragmentState, RasterState, Viewport};
use crate::vertex::batch::{ShadedVertices, VertexBatch};

use super::threads::{configured_threads, Pending, Workers};
use super::transform::{transform_and_shade, DrawTransform};
use super::{rasterize_with, PixelInputs, Projected, RasterInputs};

/// Recorded vertices at which they are handed to a worker thread (below, a program's draws
/// are processed on its own thread: a small scene gains nothing from a worker).
const HAND_OFF_VERTICES: usize = 2048;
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
            affine: self.transform.quality == Quality::Fast,
        };
        let pixel = (self.transform.quality == Quality::Pixel && self.lighting.enabled).then_some(
            PixelInputs {
                lighting: &self.lighting,
                colors: &self.batch.color,
            },
        );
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
    /// Vertices recorded since the last run, handed off or not (bounds the memory held).
    vertices: usize,
    /// Vertices in `draws`, not yet handed to a worker.
    local_vertices: usize,
    /// Emptied batches kept for the next draws (no allocation per draw once warm).
    spare: Vec<VertexBatch>,
    /// Started on the first hand-off (never with SOFTGL_THREADS=1).
    workers: Option<Workers>,
    /// Handed-off runs of draws, oldest first: their draws back, and their primitives.
    in_flight: VecDeque<Pending<(Vec<PendingDraw>, RasterQueue)>>,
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
        self.draws.is_empty() && self.in_flight.is_empty()
    }

    pub fn vertices(&self) -> usize {
        self.vertices
    }

    /// Records a draw of `batch`, which is taken (and replaced by an empty one).
    pub fn record(&mut self, mode: PrimitiveMode, batch: &mut VertexBatch, s: DrawState<'_>) {
        let fresh = self.spare.pop().unwrap_or_default();
        let batch = mem::replace(batch, fresh);
        self.vertices += batch.len();
        self.local_vertices += batch.len();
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
        if self.local_vertices >= HAND_OFF_VERTICES {
            self.hand_off();
        }
    }

    /// Gives the recorded draws to a worker thread, which transforms, lights and assembles
    /// them while the application goes on recording.
    fn hand_off(&mut self) {
        let threads = configured_threads();
        if threads == 1 {
            return;
        }
        let workers = self
            .workers
            .get_or_insert_with(|| Workers::new(threads - 1));
        if !workers.is_running() {
            return;
        }
        let draws = mem::take(&mut self.draws);
        // About one primitive per vertex (strips, fans, lines); clipping may add a few.
        let expected = self.local_vertices + self.local_vertices / 8;
        self.local_vertices = 0;
        self.in_flight.push_back(workers.submit(move || {
            let (mut shaded, mut projected) = Default::default();
            let mut queue = RasterQueue::default();
            queue.reserve(expected);
            for d in &draws {
                d.run(&mut shaded, &mut projected, &mut queue);
            }
            (draws, queue)
        }));
    }

    /// Transforms, lights and assembles every recorded draw into `queue`, in order: the
    /// handed-off runs first (the calling thread helps with those not yet started), then the
    /// draws recorded since the last hand-off.
    pub fn run(
        &mut self,
        queue: &mut RasterQueue,
        shaded: &mut ShadedVertices,
        projected: &mut Projected,
    ) {
        let draws = mem::take(&mut self.draws);
        if self.in_flight.is_empty() {
            for d in &draws {
                d.run(shaded, projected, queue);
            }
        } else {
            // The last draws come after the handed-off ones: they go to a queue of their own.
            let mut tail = RasterQueue::default();
            for d in &draws {
                d.run(shaded, projected, &mut tail);
            }
            if let Some(w) = &self.workers {
                w.help();
            }
            while let Some(pending) = self.in_flight.pop_front() {
                let (run, mut q) = pending.wait();
                queue.append(&mut q);
                self.recycle(run);
            }
            queue.append(&mut tail);
        }
        self.recycle(draws);
        self.vertices = 0;
        self.local_vertices = 0;
    }

    /// Keeps the draws' batches, emptied, for the next draws.
    fn recycle(&mut self, draws: Vec<PendingDraw>) {
        self.spare.extend(draws.into_iter().map(|d| {
            let mut b = d.batch;
            b.clear();
            b
        }));
    }
}
