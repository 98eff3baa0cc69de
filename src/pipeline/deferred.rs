//! Deferred transform and lighting: a draw (glEnd, glDrawArrays, …) records its vertices and
//! a copy of the state it needs here instead of being shaded at once. Every few thousand
//! vertices the recorded draws go, as one job, to persistent worker threads, which transform,
//! light and turn them into raster primitives while the application records the next ones;
//! when the picture is needed (or enough has piled up) the calling thread does the rest,
//! helps with jobs not yet started, and appends every job's primitives in submission order —
//! so they reach the raster queue in the order they were drawn, whatever the thread count.
//! Immediate-mode programs issue many small draws, too small each to pay for a thread of
//! their own; this lets their lighting run beside the program and on every core.

use std::cell::RefCell;
use std::collections::VecDeque;
use std::mem;

use crate::raster::queue::RasterQueue;
use crate::vertex::batch::VertexBatch;

use super::draw::{Draw, Scratch};
use super::draw_pool::SnapshotPool;
use crate::workers::{configured_threads, Pending, Workers};

/// Recorded vertices at which they are handed to a worker thread (below, a program's draws
/// are processed on its own thread: a small scene gains nothing from a worker).
const HAND_OFF_VERTICES: usize = 2048;
/// Recorded vertices (repeats counted) at which the next draw runs them (bounds the memory
/// held).
pub const RUN_AT: usize = 1 << 16;
/// Recorded draws at which the next draw runs them: as many as the snapshot pool keeps, so
/// that a run of small draws, each with a state of its own, finds its snapshots there.
pub const RUN_DRAWS: usize = super::draw_pool::KEEP;

thread_local! {
    /// A worker thread's working space, kept from job to job (no vertex-sized allocation
    /// per hand-off once warm).
    static WORKER_SCRATCH: RefCell<Scratch> = RefCell::new(Scratch::default());
}

/// The draws recorded since the last run.
#[derive(Default)]
pub struct Deferred {
    draws: Vec<Draw>,
    /// Vertices recorded since the last run, handed off or not (bounds the memory held).
    vertices: usize,
    /// Draws recorded since the last run, handed off or not.
    recorded: usize,
    /// Vertices in `draws`, not yet handed to a worker.
    local_vertices: usize,
    /// Emptied batches kept for the next draws (no allocation per draw once warm).
    spare: Vec<VertexBatch>,
    /// The snapshots of run draws, kept for the next state changes.
    pub snapshots: SnapshotPool,
    /// Started on the first hand-off (never with SOFTGL_THREADS=1).
    workers: Option<Workers>,
    /// Handed-off runs of draws, oldest first: their draws back, and their primitives.
    in_flight: VecDeque<Pending<(Vec<Draw>, RasterQueue)>>,
    /// The calling thread's working space.
    scratch: Scratch,
    /// Vertices of the last recorded draw (what a fresh batch makes room for).
    last_len: usize,
    /// Vertices recorded since the last hand-off point: every HAND_OFF_VERTICES, whatever
    /// the thread count. A draw joins the last one only after the same point, so which
    /// blocks are joined (and how their quads are split) never depends on SOFTGL_THREADS.
    since_hand_off: usize,
}

impl Deferred {
    pub fn is_empty(&self) -> bool {
        self.draws.is_empty() && self.in_flight.is_empty()
    }

    /// Whether enough is recorded that the next draw should run it all.
    pub fn due(&self) -> bool {
        self.vertices >= RUN_AT || self.recorded >= RUN_DRAWS
    }

    /// An emptied batch for the next draw to record into (no allocation once warm; before,
    /// one allocation per column sized like the last draw, instead of growing it vertex
    /// by vertex).
    pub fn fresh_batch(&mut self) -> VertexBatch {
        self.spare.pop().unwrap_or_else(|| {
            let mut b = VertexBatch::default();
            b.reserve(self.last_len);
            b
        })
    }

    /// Records `draw` for transform and lighting later, on a worker thread or the caller's.
    pub fn record(&mut self, draw: Draw) {
        self.last_len = draw.batch.len();
        let n = draw.batch.sequence_len();
        self.vertices += n;
        self.local_vertices += n;
        self.recorded += 1;
        self.draws.push(draw);
        self.count_towards_hand_off(n);
    }

    /// Counts `n` recorded vertices; at each hand-off point the recorded draws go to a worker
    /// (when there are workers) and no later draw joins them.
    fn count_towards_hand_off(&mut self, n: usize) {
        self.since_hand_off += n;
        if self.since_hand_off >= HAND_OFF_VERTICES {
            self.since_hand_off = 0;
            self.hand_off();
        }
    }

    /// Records `draw`, or appends its vertices to the last recorded draw when that one is
    /// still here and `Draw::joins` allows it (glBegin/glEnd blocks of GL_QUADS drawn one
    /// after another with nothing changed between them: Mesa draws them as one).
    pub fn record_or_join(&mut self, draw: Draw) {
        let after_hand_off = self.since_hand_off > 0;
        match self.draws.last_mut() {
            Some(last) if after_hand_off && last.joins(&draw) => {
                let n = draw.batch.len();
                last.batch.append(&draw.batch);
                self.last_len = last.batch.len();
                self.vertices += n;
                self.local_vertices += n;
                self.recycle(vec![draw]);
                self.count_towards_hand_off(n);
            }
            _ => self.record(draw),
        }
    }

    /// Runs `draw` now, after every recorded one, watched by `observer` (explain mode).
    pub fn run_now(
        &mut self,
        draw: Draw,
        queue: &mut RasterQueue,
        observer: &mut dyn super::draw::DrawObserver,
    ) {
        self.run(queue);
        draw.run(&mut self.scratch, queue, Some(observer));
        self.recycle(vec![draw]);
    }

    /// Gives the recorded draws to a worker thread, which transforms, lights and assembles
    /// them while the application goes on recording.
    fn hand_off(&mut self) {
        let threads = configured_threads();
        // A stipple chain's parts run in order on one thread: while parts of it are still
        // to come, its recorded ones wait here with it (`StippleLink`).
        if threads == 1 || self.draws.last().is_some_and(Draw::chain_goes_on) {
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
            let mut queue = RasterQueue::default();
            queue.reserve(expected);
            WORKER_SCRATCH.with(|s| {
                let scratch = &mut s.borrow_mut();
                for d in &draws {
                    d.run(scratch, &mut queue, None);
                }
            });
            (draws, queue)
        }));
    }

    /// Transforms, lights and assembles every recorded draw into `queue`, in order: the
    /// handed-off runs first (the calling thread helps with those not yet started), then the
    /// draws recorded since the last hand-off.
    pub fn run(&mut self, queue: &mut RasterQueue) {
        if self.is_empty() {
            return;
        }
        let draws = mem::take(&mut self.draws);
        let scratch = &mut self.scratch;
        if self.in_flight.is_empty() {
            for d in &draws {
                d.run(scratch, queue, None);
            }
        } else {
            // The last draws come after the handed-off ones: they go to a queue of their own.
            let mut tail = RasterQueue::default();
            for d in &draws {
                d.run(scratch, &mut tail, None);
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
        self.recorded = 0;
        self.local_vertices = 0;
        self.since_hand_off = 0;
    }

    /// Keeps the draws' batches, emptied, and their snapshots for the next draws.
    fn recycle(&mut self, draws: Vec<Draw>) {
        let pool = &mut self.snapshots;
        self.spare.extend(draws.into_iter().map(|d| {
            pool.keep(d.snapshot);
            let mut b = d.batch;
            b.clear();
            b
        }));
    }
}
