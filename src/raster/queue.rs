//! Deferred rasterization: draws turn their primitives into window-space `RasterPrim`s here,
//! and the queue rasterizes them all at once when the picture is needed (glFinish, glFlush,
//! glReadPixels, a rebind, a PNG) or when it is full — as Mesa's llvmpipe does. A flush
//! splits the framebuffer into bands of rows; the threads bin the queue for them, then take
//! bands one at a time until none is left (so they share the work however it lies on the
//! window), each band drawn whole by one thread walking its primitives in queue order: each
//! pixel sees its primitives in the order GL requires and the picture never depends on the
//! thread count.

use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Barrier, Mutex, MutexGuard};

use glam::Vec4;

use super::bitmap::{rasterize_bitmap, BitmapPlacement};
use super::fragment::{Cursor, FragmentOps, FragmentProbe, NoProbe, PixelRect};
use super::line::{rasterize_line, LineShading};
use super::phong::{rasterize_phong, LineTexture, PhongPrim};
use super::pixels::{rasterize_pixels, PixelsKind, PixelsPlacement, NO_TEXTURE};
use super::point::rasterize_point;
use super::triangle::{rasterize_triangle, DepthOffset, TriangleShading};
use super::WinVertex;
use crate::framebuffer::{Band, Framebuffer};
use crate::lighting::per_fragment::{FragmentLighter, PixelLighting};
use crate::state::{FragmentState, LineStipple};
use crate::texture::TextureSnapshot;
use crate::workers::configured_threads;

/// Rows per band: small enough to balance two threads on any scene, large enough that a
/// triangle rarely straddles bands (each band a primitive touches repeats its setup).
const BAND_ROWS: usize = 64;
/// Queued primitives below which a flush stays on the calling thread — unless they cover
/// many rows (`MIN_PARALLEL_ROWS`): a few large primitives are fill-bound work too.
const MIN_PARALLEL: usize = 2048;
/// Window rows the queued primitives touch, summed (a full-window quad: the window's height
/// twice), from which a flush uses every thread: 4096 rows of a 1024-pixel-wide window are
/// ~4 M fragments at most, ~10 ms of work, where spawning a thread costs ~0.1 ms.
const MIN_PARALLEL_ROWS: usize = 4096;
/// A queue this long is flushed by the next draw (bounds the memory it holds).
pub const FLUSH_AT: usize = 1 << 16;

/// A primitive ready for the rasterizers.
#[derive(Clone, Copy, Debug)]
pub enum RasterPrim {
    Triangle {
        v: [WinVertex; 3],
        shading: TriangleShading,
        offset: Option<DepthOffset>,
    },
    Line {
        a: WinVertex,
        b: WinVertex,
        width: f32,
        shading: LineShading,
        z_offset: f64,
        /// The line stipple and the stipple counter at the segment's first fragment.
        stipple: Option<(LineStipple, u32)>,
    },
    Point {
        x: f32,
        y: f32,
        z: f64,
        size: f32,
        color: Vec4,
    },
    /// glBitmap: its rows are in the queue's side table (`RasterQueue::push_bitmap`).
    Bitmap(BitmapPlacement),
    /// glDrawPixels / glCopyPixels: its groups are in the queue's side tables
    /// (`RasterQueue::push_pixels`).
    Pixels(PixelsPlacement),
    /// glClear of `rect` (window ∩ scissor): colour and/or depth, colour mask applied.
    Clear {
        rect: PixelRect,
        color: Option<[u8; 4]>,
        depth: Option<f64>,
        mask: [bool; 4],
    },
    /// glClear of the stencil buffer in `rect` (window ∩ scissor): the bits of `mask` take
    /// those of `value`.
    ClearStencil {
        rect: PixelRect,
        value: u8,
        mask: u8,
    },
}

/// What wrote window pixel (x, y) last in a `flush_probed` (for `softgl run --explain`).
/// At most one is made per flush, so its size does not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Copy, Debug)]
pub enum PixelWrite {
    /// A fragment of the queue's item `item` (0 = the first primitive queued since the last
    /// flush), drawn with `state`.
    Fragment {
        item: usize,
        prim: RasterPrim,
        state: FragmentState,
        /// The fragment's window depth and its colour before blending.
        z: f64,
        color: Vec4,
        /// The pixel before and after the write (RGBA8; alpha 255 without alpha bits).
        before: [u8; 4],
        after: [u8; 4],
        mask: [bool; 4],
    },
    /// A glClear (its colour, and the colour mask it was masked with).
    Clear { color: [u8; 4], mask: [bool; 4] },
}

/// The probe of the band holding the explained pixel: remembers the last write there.
struct PixelProbe {
    x: i32,
    y: i32,
    /// The pixel's offset in the band's colour bytes (None: no colour buffer).
    target: Option<usize>,
    item: u32,
    last: Option<Seen>,
}

#[derive(Clone, Copy)]
enum Seen {
    Fragment {
        item: u32,
        z: f64,
        color: Vec4,
        before: [u8; 4],
        after: [u8; 4],
        mask: [bool; 4],
    },
    Clear {
        color: [u8; 4],
        mask: [bool; 4],
    },
}

impl FragmentProbe for PixelProbe {
    const ACTIVE: bool = true;

    fn begin(&mut self, item: u32) {
        self.item = item;
    }

    fn written(
        &mut self,
        at: Cursor,
        z: f64,
        color: Vec4,
        before: [u8; 4],
        after: [u8; 4],
        mask: [bool; 4],
    ) {
        if Some(at.color_offset()) == self.target && mask.contains(&true) {
            self.last = Some(Seen::Fragment {
                item: self.item,
                z,
                color,
                before,
                after,
                mask,
            });
        }
    }

    fn cleared(&mut self, rect: PixelRect, color: [u8; 4], mask: [bool; 4]) {
        if rect.contains(self.x, self.y) && mask.contains(&true) {
            self.last = Some(Seen::Clear { color, mask });
        }
    }
}

#[derive(Clone, Copy, Debug)]
struct Queued {
    item: Item,
    /// Index into `RasterQueue::states`.
    state: u32,
    /// A pixel-mode triangle: index into `RasterQueue::phong`; `NOT_PHONG` otherwise.
    phong: u32,
}

/// What a queue entry holds: the common smooth-shaded triangle by the indices of its
/// vertices in its run's `verts` (a draw's projected vertices go there once, shared by the
/// triangles of its strips and fans), anything else whole in the run's `others`. An entry is
/// 32 bytes instead of a 240-byte `RasterPrim`: less to write and read per triangle.
#[derive(Clone, Copy, Debug)]
enum Item {
    /// GL_SMOOTH, filled: `TriangleShading::Smooth { secondary, linear }` (`linear`: fast
    /// mode, see `pipeline::nearly_affine`).
    Triangle {
        v: [u32; 3],
        secondary: bool,
        linear: bool,
        offset: Option<DepthOffset>,
    },
    /// `others[i]` of the run.
    Other(u32),
}

/// Queued items, in order, with the vertices and primitives they refer to. Runs are moved in
/// whole by `RasterQueue::append`: a T&L thread's primitives join the queue without being
/// copied (serial time, between the parallel phases).
#[derive(Default)]
struct Run {
    items: Vec<Queued>,
    /// Window rows each item can touch, inclusive (conservative): apart from the items, so
    /// binning reads 8 bytes per primitive.
    rows: Vec<(i32, i32)>,
    verts: Vec<WinVertex>,
    others: Vec<RasterPrim>,
    /// Where the items' `state` indices start in `RasterQueue::states`.
    state_base: u32,
}

impl Run {
    fn clear(&mut self) {
        self.items.clear();
        self.rows.clear();
        self.verts.clear();
        self.others.clear();
        self.state_base = 0;
    }

    fn reserve(&mut self, n: usize) {
        self.items.reserve(n);
        self.rows.reserve(n);
        self.verts.reserve(n);
    }

    /// The primitive `q` (an item of this run) stands for.
    fn prim(&self, q: &Queued) -> RasterPrim {
        match q.item {
            Item::Triangle {
                v,
                secondary,
                linear,
                offset,
            } => RasterPrim::Triangle {
                v: v.map(|k| self.verts[k as usize]),
                shading: TriangleShading::Smooth { secondary, linear },
                offset,
            },
            Item::Other(i) => self.others[i as usize],
        }
    }
}

const NOT_PHONG: u32 = u32::MAX;

/// Emptied runs shared by every queue of the process, up to `RunPool::BYTES` (and always at
/// least one, however large: the next seal's): a T&L job's queue or a seal takes one instead
/// of fresh memory. Fresh megabytes cost page faults on every frame (the allocator hands
/// them back to the system when freed) — ~8 % of a heavy frame. (Keeping eight runs per
/// queue instead had made peak memory 2.5 times as high.)
struct RunPool;

impl RunPool {
    const BYTES: usize = 16 << 20;

    fn pool() -> std::sync::MutexGuard<'static, Vec<Run>> {
        static POOL: std::sync::Mutex<Vec<Run>> = std::sync::Mutex::new(Vec::new());
        POOL.lock().unwrap_or_else(|p| p.into_inner())
    }

    fn bytes(r: &Run) -> usize {
        r.items.capacity() * std::mem::size_of::<Queued>()
            + r.rows.capacity() * std::mem::size_of::<(i32, i32)>()
            + r.verts.capacity() * std::mem::size_of::<WinVertex>()
            + r.others.capacity() * std::mem::size_of::<RasterPrim>()
    }

    fn give(r: Run) {
        let mut pool = Self::pool();
        let held: usize = pool.iter().map(Self::bytes).sum();
        if pool.is_empty() || held + Self::bytes(&r) <= Self::BYTES {
            pool.push(r);
        }
    }

    /// A run with room for `n` items, if the pool has one; else any run it has.
    fn take(n: usize) -> Option<Run> {
        let mut pool = Self::pool();
        let i = pool
            .iter()
            .position(|r| r.items.capacity() >= n)
            .or((!pool.is_empty()).then_some(0))?;
        Some(pool.swap_remove(i))
    }
}

#[derive(Default)]
pub struct RasterQueue {
    /// The queue is `runs` (in order), then `current`: where pushes go.
    current: Run,
    runs: Vec<Run>,
    /// Items in `runs`.
    run_len: usize,
    states: Vec<FragmentState>,
    /// Per band, the indices of the items that touch it (rebuilt by each flush).
    bins: Vec<Vec<u32>>,
    /// Pixel mode: the per-vertex lighting inputs of each Phong triangle, and the lighting
    /// of the draws they come from (side tables, so `Queued` stays as small as it was).
    phong: Vec<PhongPrim>,
    lightings: Vec<PixelLighting>,
    /// The texture units of the draws whose triangles are textured.
    textures: Vec<Arc<TextureSnapshot>>,
    /// The rows of the queued bitmaps (`BitmapPlacement::bits` indexes it).
    bitmap_rows: Vec<u8>,
    /// The groups of the queued pixel rectangles (`PixelsPlacement::data` indexes the one
    /// its kind names).
    pixel_colors: Vec<[f32; 4]>,
    pixel_depths: Vec<f64>,
    /// Fragments of occlusion-counted draws that passed the depth test, summed over the
    /// bands by the flushes since `take_samples_passed`.
    samples_passed: std::sync::atomic::AtomicU64,
}

impl RasterQueue {
    pub fn len(&self) -> usize {
        self.run_len + self.current.items.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Makes room for `n` more primitives at once (a T&L job knows about how many it will
    /// queue: growing a fresh queue by doubling copied and page-faulted ~10 % of a frame).
    pub fn reserve(&mut self, n: usize) {
        if self.current.items.capacity() < n && self.current.items.is_empty() {
            if let Some(run) = RunPool::take(n) {
                self.current = run;
            }
        }
        self.current.reserve(n);
    }

    /// Ends the run `items` belongs to (with states from 0), starting an empty one.
    fn seal(&mut self) {
        if self.current.items.is_empty() {
            return;
        }
        let n = self.current.items.len();
        let mut spare = RunPool::take(n).unwrap_or_default();
        // The next run is likely as long as this one: room for it up front, so pushes do
        // not regrow (and copy) the vectors.
        spare.reserve(n);
        let run = std::mem::replace(&mut self.current, spare);
        self.run_len += run.items.len();
        self.runs.push(run);
    }

    /// Item `i` (since the last flush) and its run.
    fn item(&self, mut i: usize) -> Option<(&Queued, &Run)> {
        for r in self.runs.iter().chain(std::iter::once(&self.current)) {
            if i < r.items.len() {
                return Some((&r.items[i], r));
            }
            i -= r.items.len();
        }
        None
    }

    /// Moves `other`'s primitives after this queue's, in order (their states come along).
    pub fn append(&mut self, other: &mut RasterQueue) {
        let base = self.states.len() as u32;
        let (phong_base, lighting_base) = (self.phong.len() as u32, self.lightings.len() as u32);
        let texture_base = self.textures.len() as u32;
        self.states.append(&mut other.states);
        self.lightings.append(&mut other.lightings);
        self.textures.append(&mut other.textures);
        let bitmap_base = self.bitmap_rows.len() as u32;
        let other_bitmaps = !other.bitmap_rows.is_empty();
        self.bitmap_rows.append(&mut other.bitmap_rows);
        let (colors_base, depths_base) = (
            self.pixel_colors.len() as u32,
            self.pixel_depths.len() as u32,
        );
        let other_pixels = !other.pixel_colors.is_empty() || !other.pixel_depths.is_empty();
        self.pixel_colors.append(&mut other.pixel_colors);
        self.pixel_depths.append(&mut other.pixel_depths);
        let other_phong = !other.phong.is_empty();
        self.phong.extend(other.phong.drain(..).map(|mut p| {
            if p.lighting != PhongPrim::NONE {
                p.lighting += lighting_base;
            }
            if p.texture != PhongPrim::NONE {
                p.texture += texture_base;
            }
            p
        }));
        if other.is_empty() {
            return;
        }
        // Items move as whole runs; states are offset by the run's base, the (rare)
        // pixel-mode indices in place.
        other.seal();
        if other_bitmaps && bitmap_base != 0 {
            for p in other.runs.iter_mut().flat_map(|r| r.others.iter_mut()) {
                if let RasterPrim::Bitmap(b) = p {
                    b.bits += bitmap_base;
                }
            }
        }
        if other_pixels {
            for p in other.runs.iter_mut().flat_map(|r| r.others.iter_mut()) {
                if let RasterPrim::Pixels(p) = p {
                    p.data += match p.kind {
                        PixelsKind::Colors { .. } => colors_base,
                        PixelsKind::Depths { .. } | PixelsKind::Stencil { .. } => depths_base,
                    };
                    if p.texture != NO_TEXTURE {
                        p.texture += texture_base;
                    }
                }
            }
        }
        if other_phong && phong_base != 0 {
            for q in other.runs.iter_mut().flat_map(|r| r.items.iter_mut()) {
                if q.phong != NOT_PHONG {
                    q.phong += phong_base;
                }
            }
        }
        self.seal();
        for mut r in other.runs.drain(..) {
            r.state_base += base;
            self.run_len += r.items.len();
            self.runs.push(r);
        }
        other.run_len = 0;
    }

    /// The window rows (of `height`) the queued items may touch, summed: a flush's work
    /// estimate when there are few items (counting stops at `MIN_PARALLEL_ROWS`).
    fn rows_touched(&self, height: usize) -> usize {
        let h = height as i64;
        let mut sum = 0;
        for r in self.runs.iter().chain(std::iter::once(&self.current)) {
            for &(r0, r1) in &r.rows {
                sum += ((r1 as i64).min(h - 1) - (r0 as i64).max(0) + 1).max(0) as usize;
                if sum >= MIN_PARALLEL_ROWS {
                    return sum;
                }
            }
        }
        sum
    }

    /// Keeps a draw's lighting for its pixel-mode triangles; returns its index.
    pub fn push_lighting(&mut self, l: PixelLighting) -> u32 {
        self.lightings.push(l);
        (self.lightings.len() - 1) as u32
    }

    /// Keeps a draw's texture units for its textured triangles; returns their index.
    pub fn push_texture(&mut self, t: Arc<TextureSnapshot>) -> u32 {
        self.textures.push(t);
        (self.textures.len() - 1) as u32
    }

    /// Queues a pixel-mode triangle: `prim` (a `RasterPrim::Triangle`, whose shading is then
    /// unused) lit per fragment from `attrs`; or a textured line (a `RasterPrim::Line`, its
    /// ends' texture coordinates in `attrs.v[0]` and `attrs.v[1]`).
    pub fn push_phong(&mut self, prim: RasterPrim, attrs: PhongPrim) {
        debug_assert!(matches!(
            prim,
            RasterPrim::Triangle { .. } | RasterPrim::Line { .. }
        ));
        self.push(prim);
        self.phong.push(attrs);
        if let Some(q) = self.current.items.last_mut() {
            q.phong = (self.phong.len() - 1) as u32;
        }
    }

    /// The per-fragment state the next primitives are drawn with.
    pub fn set_state(&mut self, s: &FragmentState) {
        if self.states.last() != Some(s) {
            self.states.push(*s);
        }
    }

    /// Queues a bitmap whose rows (`b.len()` bytes, bottom first) are `rows`.
    pub fn push_bitmap(&mut self, mut b: BitmapPlacement, rows: &[u8]) {
        b.bits = self.bitmap_rows.len() as u32;
        self.bitmap_rows.extend_from_slice(&rows[..b.len()]);
        self.push(RasterPrim::Bitmap(b));
    }

    /// Queues a pixel rectangle of colour groups (`p.kind` is `Colors`) or depth groups
    /// (`Depths`), row by row from the bottom; `texture`: the units that texture it.
    pub fn push_pixels(
        &mut self,
        mut p: PixelsPlacement,
        colors: &[[f32; 4]],
        depths: &[f64],
        texture: Option<Arc<TextureSnapshot>>,
    ) {
        p.data = match p.kind {
            PixelsKind::Colors { .. } => {
                let at = self.pixel_colors.len();
                self.pixel_colors.extend_from_slice(&colors[..p.len()]);
                at
            }
            PixelsKind::Depths { .. } | PixelsKind::Stencil { .. } => {
                let at = self.pixel_depths.len();
                self.pixel_depths.extend_from_slice(&depths[..p.len()]);
                at
            }
        } as u32;
        p.texture = texture.map_or(NO_TEXTURE, |t| self.push_texture(t));
        self.push(RasterPrim::Pixels(p));
    }

    /// The samples counted for occlusion queries since the last call (`FragmentState::count_samples`).
    pub fn take_samples_passed(&mut self) -> u64 {
        std::mem::take(self.samples_passed.get_mut())
    }

    /// The rows of a queued bitmap.
    pub fn bitmap_rows(&self, b: &BitmapPlacement) -> &[u8] {
        &self.bitmap_rows[b.bits as usize..b.bits as usize + b.len()]
    }

    #[inline(always)]
    pub fn push(&mut self, prim: RasterPrim) {
        let rows = rows_of(&prim);
        let i = self.current.others.len() as u32;
        self.current.others.push(prim);
        self.push_item(Item::Other(i), rows);
    }

    #[inline(always)]
    fn push_item(&mut self, item: Item, rows: (i32, i32)) {
        if self.states.is_empty() {
            // A clear before any draw: the state doesn't matter to it, but an index must exist.
            self.states.push(FragmentState::default());
        }
        self.current.rows.push(rows);
        let state = self.states.len().saturating_sub(1) as u32;
        self.current.items.push(Queued {
            item,
            state,
            phong: NOT_PHONG,
        });
    }

    /// Keeps a draw's window vertices for `push_triangle`; returns the index of the first.
    pub fn push_vertices(&mut self, v: &[WinVertex]) -> u32 {
        let base = self.current.verts.len() as u32;
        self.current.verts.extend_from_slice(v);
        base
    }

    /// Queues the filled, smooth-shaded triangle of vertices `v` (indices `push_vertices`
    /// gave since the last draw began) with `TriangleShading::Smooth { secondary, linear }`.
    #[inline(always)]
    pub fn push_triangle(
        &mut self,
        v: [u32; 3],
        secondary: bool,
        linear: bool,
        offset: Option<DepthOffset>,
    ) {
        let verts = &self.current.verts;
        let y = |k: usize| verts[v[k] as usize].y;
        let rows = triangle_span([y(0), y(1), y(2)]);
        let item = Item::Triangle {
            v,
            secondary,
            linear,
            offset,
        };
        self.push_item(item, rows);
    }

    /// The primitive queued as item `i` (since the last flush).
    pub fn prim(&self, i: usize) -> Option<RasterPrim> {
        self.item(i).map(|(q, run)| run.prim(q))
    }

    /// Rasterizes everything queued into `fb`, then empties the queue (keeping its memory).
    pub fn flush(&mut self, fb: &mut Framebuffer) {
        self.flush_with(fb, None);
    }

    /// `flush`, finding out on the way what wrote window pixel (x, y) last: the band holding
    /// it is drawn with a probe watching that pixel, every band as `flush` draws it, so the
    /// picture is the same. None if nothing queued wrote the pixel.
    pub fn flush_probed(&mut self, fb: &mut Framebuffer, pixel: (i32, i32)) -> Option<PixelWrite> {
        self.flush_with(fb, Some(pixel))
    }

    fn flush_with(
        &mut self,
        fb: &mut Framebuffer,
        pixel: Option<(i32, i32)>,
    ) -> Option<PixelWrite> {
        if self.is_empty() {
            return None;
        }
        let height = fb.height();
        let threads = if self.len() < MIN_PARALLEL && self.rows_touched(height) < MIN_PARALLEL_ROWS
        {
            1
        } else {
            configured_threads()
        };
        let band_rows = if threads == 1 {
            height.max(1)
        } else {
            BAND_ROWS
        };
        let n_bands = height.div_ceil(band_rows).max(1);
        self.bins.resize_with(n_bands, Vec::new);
        let mut first = 0;
        let segs: Vec<Seg<'_>> = self
            .runs
            .iter()
            .chain(std::iter::once(&self.current))
            .map(|run| {
                first += run.items.len();
                Seg {
                    run,
                    first: first - run.items.len(),
                }
            })
            .collect();
        let segs = &segs[..];
        let states = &self.states[..];
        let tables = SideTables {
            prims: &self.phong[..],
            lightings: &self.lightings[..],
            textures: &self.textures[..],
            bitmap_rows: &self.bitmap_rows[..],
            pixel_colors: &self.pixel_colors[..],
            pixel_depths: &self.pixel_depths[..],
            samples_passed: &self.samples_passed,
        };
        // Two phases. Binning: thread t fills the bins of bands t, t + threads, … (each scans
        // the queue once). Drawing: each thread takes the next band not yet taken until none
        // is left — bands go by work, a thread that drew a light band taking the next one
        // sooner. A band is drawn whole by one thread, its primitives in queue order, so the
        // picture never depends on which thread drew it.
        let bins: Vec<Mutex<Vec<u32>>> = std::mem::take(&mut self.bins)
            .into_iter()
            .take(n_bands)
            .map(Mutex::new)
            .collect();
        let bands: Vec<Mutex<Option<Band<'_>>>> = fb
            .bands(band_rows)
            .into_iter()
            .map(|b| Mutex::new(Some(b)))
            .collect();
        let next_band = AtomicUsize::new(0);
        let binned = Barrier::new(threads);
        let (bins_ref, bands_ref) = (&bins[..], &bands[..]);
        let (next_band, binned) = (&next_band, &binned);
        let run = move |t: usize| {
            let binning = catch_unwind(AssertUnwindSafe(|| {
                let mut mine: Vec<_> = (t..n_bands)
                    .step_by(threads)
                    .map(|b| lock(&bins_ref[b]))
                    .collect();
                bin_bands(&mut mine, segs, t, threads, band_rows, n_bands);
            }));
            // (Past the barrier even if binning failed: the panic resumes at the join.)
            binned.wait();
            if let Err(panic) = binning {
                resume_unwind(panic);
            }
            let mut seen = None;
            loop {
                let i = next_band.fetch_add(1, Ordering::Relaxed);
                if i >= n_bands {
                    return seen;
                }
                let Some(band) = lock(&bands_ref[i]).take() else {
                    continue;
                };
                let bin = lock(&bins_ref[i]);
                let bin = &bin[..];
                match pixel {
                    Some((x, y)) if y >= 0 && (band.y0..band.y1).contains(&(y as usize)) => {
                        let target = band
                            .color
                            .as_ref()
                            .filter(|_| x >= 0 && (x as usize) < band.width)
                            .map(|c| c.offset(x as usize, y as usize));
                        let probe = PixelProbe {
                            x,
                            y,
                            target,
                            item: 0,
                            last: None,
                        };
                        seen = draw_band(band, bin, segs, states, tables, probe).last;
                    }
                    _ => {
                        draw_band(band, bin, segs, states, tables, NoProbe);
                    }
                }
            }
        };
        let seen = if threads == 1 {
            run(0)
        } else {
            std::thread::scope(|scope| {
                let others: Vec<_> = (1..threads).map(|t| scope.spawn(move || run(t))).collect();
                let mut seen = run(0);
                for handle in others {
                    match handle.join() {
                        Ok(s) => seen = seen.or(s),
                        Err(panic) => resume_unwind(panic),
                    }
                }
                seen
            })
        };
        drop(bands);
        self.bins = bins
            .into_iter()
            .map(|b| b.into_inner().unwrap_or_else(|p| p.into_inner()))
            .collect();
        let write = seen.map(|s| match s {
            Seen::Fragment {
                item,
                z,
                color,
                before,
                after,
                mask,
            } => {
                let (q, run) = self.item(item as usize).expect("a queued item");
                PixelWrite::Fragment {
                    item: item as usize,
                    prim: run.prim(q),
                    state: self.states[(run.state_base + q.state) as usize],
                    z,
                    color,
                    before,
                    after,
                    mask,
                }
            }
            Seen::Clear { color, mask } => PixelWrite::Clear { color, mask },
        });
        self.current.clear();
        for mut r in self.runs.drain(..) {
            r.clear();
            RunPool::give(r);
        }
        self.run_len = 0;
        self.phong.clear();
        self.lightings.clear();
        self.textures.clear();
        self.bitmap_rows.clear();
        self.pixel_colors.clear();
        self.pixel_depths.clear();
        let last = self.states.last().copied();
        self.states.clear();
        self.states.extend(last);
        write
    }
}

/// A flush's lock (a panic in another band's thread does not make its data unusable).
fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

/// The queue's side tables (pixel-mode triangles, bitmap rows), shared by the band threads.
#[derive(Clone, Copy)]
struct SideTables<'a> {
    prims: &'a [PhongPrim],
    lightings: &'a [PixelLighting],
    textures: &'a [Arc<TextureSnapshot>],
    bitmap_rows: &'a [u8],
    pixel_colors: &'a [[f32; 4]],
    pixel_depths: &'a [f64],
    samples_passed: &'a std::sync::atomic::AtomicU64,
}

/// A run of the queue as a flush reads it: items `first..` in queue order.
struct Seg<'a> {
    run: &'a Run,
    first: usize,
}

/// Fills the bins of thread `t`'s bands (`work[k]` is band `t + k·threads`) with the indices,
/// in queue order, of the items whose rows touch them.
fn bin_bands(
    work: &mut [impl std::ops::DerefMut<Target = Vec<u32>>],
    segs: &[Seg<'_>],
    t: usize,
    threads: usize,
    band_rows: usize,
    n_bands: usize,
) {
    work.iter_mut().for_each(|bin| bin.clear());
    let items = segs.iter().flat_map(|seg| {
        let first = seg.first;
        seg.run
            .rows
            .iter()
            .enumerate()
            .map(move |(j, &rows)| ((first + j) as u32, rows))
    });
    if n_bands == 1 {
        // One band of all `band_rows` rows (a single-threaded flush).
        if let Some(bin) = work.first_mut() {
            let h = band_rows as i32;
            bin.extend(
                items
                    .filter(|&(_, (r0, r1))| r0 < h && r1 >= 0)
                    .map(|(i, _)| i),
            );
        }
        return;
    }
    debug_assert_eq!(band_rows, BAND_ROWS);
    // This thread's slot of each band (NONE: another thread's).
    const NONE: u32 = u32::MAX;
    let slot: Vec<u32> = (0..n_bands)
        .map(|b| {
            if b % threads == t {
                (b / threads) as u32
            } else {
                NONE
            }
        })
        .collect();
    for (i, (r0, r1)) in items {
        // Bands [lo, hi) hold rows r0..=r1 (clamped to the window); BAND_ROWS is a
        // constant, so no division.
        let lo = r0.max(0) as usize / BAND_ROWS;
        let hi = ((r1 as i64 + 1).max(0) as usize)
            .div_ceil(BAND_ROWS)
            .min(n_bands);
        for &k in slot.get(lo..hi).unwrap_or(&[]) {
            if k != NONE {
                work[k as usize].push(i);
            }
        }
    }
}

/// Draws, in order, the queued primitives binned to `band`; returns the probe.
fn draw_band<P: FragmentProbe>(
    band: Band<'_>,
    bin: &[u32],
    segs: &[Seg<'_>],
    states: &[FragmentState],
    tables: SideTables<'_>,
    probe: P,
) -> P {
    let Some(&first) = bin.first() else {
        return probe;
    };
    // The bin is in queue order: walk the runs alongside it.
    let mut s = 0;
    let mut seg_of = |i: usize| {
        while i >= segs[s].first + segs[s].run.items.len() {
            s += 1;
        }
        let seg = &segs[s];
        (&seg.run.items[i - seg.first], seg.run)
    };
    let (q, run) = seg_of(first as usize);
    let mut current = run.state_base + q.state;
    let mut ops = FragmentOps::with_probe(band, &states[current as usize], probe);
    // Colour-material scratch of pixel mode, made at the first Phong triangle.
    let mut lighter: Option<FragmentLighter> = None;
    for &i in bin {
        let (q, run) = seg_of(i as usize);
        if run.state_base + q.state != current {
            current = run.state_base + q.state;
            ops.set_state(&states[current as usize]);
        }
        ops.probe.begin(i);
        let prim = match q.item {
            Item::Triangle {
                v,
                secondary,
                linear,
                offset,
            } => {
                let shading = TriangleShading::Smooth { secondary, linear };
                let vert = |k: usize| &run.verts[v[k] as usize];
                let t = [vert(0), vert(1), vert(2)];
                rasterize_triangle(t, shading, offset, &mut ops);
                continue;
            }
            Item::Other(k) => &run.others[k as usize],
        };
        if q.phong != NOT_PHONG {
            // Pixel mode and texturing (checked apart, so the ordinary match below stays as
            // it was): lit or textured triangles, textured lines.
            let p = &tables.prims[q.phong as usize];
            let t = tables.textures.get(p.texture as usize).map(|t| &**t);
            match (prim, t) {
                (RasterPrim::Triangle { v, offset, shading }, _) => {
                    let l = tables.lightings.get(p.lighting as usize);
                    let lighter = lighter.get_or_insert_with(Default::default);
                    let linear = matches!(shading, TriangleShading::Smooth { linear: true, .. });
                    let v = [&v[0], &v[1], &v[2]];
                    rasterize_phong(v, p, linear, l, t, *offset, lighter, &mut ops);
                    continue;
                }
                (
                    &RasterPrim::Line {
                        ref a,
                        ref b,
                        width,
                        shading,
                        z_offset,
                        stipple,
                    },
                    Some(t),
                ) => {
                    let lt = LineTexture::new(t, a, b, p);
                    let texture = |at, c| lt.shade(at, c);
                    rasterize_line(a, b, width, shading, z_offset, stipple, texture, &mut ops);
                    continue;
                }
                _ => {}
            }
        }
        // (By reference: a triangle is 240 bytes, copied out of the queue otherwise.)
        match prim {
            RasterPrim::Triangle { v, shading, offset } => {
                rasterize_triangle([&v[0], &v[1], &v[2]], *shading, *offset, &mut ops)
            }
            &RasterPrim::Line {
                ref a,
                ref b,
                width,
                shading,
                z_offset,
                stipple,
            } => rasterize_line(a, b, width, shading, z_offset, stipple, |_, c| c, &mut ops),
            &RasterPrim::Point {
                x,
                y,
                z,
                size,
                color,
            } => rasterize_point(x, y, z, size, color, &mut ops),
            RasterPrim::Bitmap(b) => {
                let rows = &tables.bitmap_rows[b.bits as usize..b.bits as usize + b.len()];
                rasterize_bitmap(b, rows, &mut ops)
            }
            RasterPrim::Pixels(p) => {
                let (at, n) = (p.data as usize, p.len());
                let (colors, depths) = match p.kind {
                    PixelsKind::Colors { .. } => (&tables.pixel_colors[at..at + n], &[][..]),
                    PixelsKind::Depths { .. } | PixelsKind::Stencil { .. } => {
                        (&[][..], &tables.pixel_depths[at..at + n])
                    }
                };
                let t = tables.textures.get(p.texture as usize).map(|t| &**t);
                rasterize_pixels(p, colors, depths, t, &mut ops)
            }
            &RasterPrim::Clear {
                rect,
                color,
                depth,
                mask,
            } => ops.clear(rect, color, depth, mask),
            &RasterPrim::ClearStencil { rect, value, mask } => ops.clear_stencil(rect, value, mask),
        }
    }
    if ops.samples > 0 {
        let counted = &tables.samples_passed;
        counted.fetch_add(ops.samples, std::sync::atomic::Ordering::Relaxed);
    }
    ops.probe
}

impl RasterPrim {
    /// Whether the primitive can write window pixel (x, y): a conservative bounding box (as
    /// the bins use), for explain mode to keep records of only the primitives that may.
    pub fn may_touch(&self, x: i32, y: i32) -> bool {
        let (rows, cols) = (rows_of(self), cols_of(self));
        rows.0 <= y && y <= rows.1 && cols.0 <= x && x <= cols.1
    }
}

/// `lo − pad ..= hi + pad` in whole pixels (empty for NaN).
#[inline(always)]
fn span(lo: f32, hi: f32, pad: f32) -> (i32, i32) {
    let (lo, hi) = (lo - pad, hi + pad);
    if lo.is_nan() || hi.is_nan() {
        return (i32::MAX, i32::MIN);
    }
    (floor_i32(lo), ceil_i32(hi))
}

/// A coordinate as the rasterizers place it: NaN at 0 (`triangle::to_fixed`). `f32::min`
/// and `max` skip a NaN operand, so without this a NaN vertex would leave the box spanned by
/// the others while the rasterizer draws to the origin: the banded (threaded) flush clipped
/// what the one-band flush drew (found by the fuzzer).
#[inline(always)]
fn placed(c: f32) -> f32 {
    if c.is_nan() {
        0.0
    } else {
        c
    }
}

/// The pixels a triangle with these vertex coordinates (along one axis) may touch.
/// (Per triangle: `inline(always)` and no array `map`, which the compiler's inlining left
/// as calls in some builds.)
#[inline(always)]
fn triangle_span(c: [f32; 3]) -> (i32, i32) {
    let c = [placed(c[0]), placed(c[1]), placed(c[2])];
    span(c[0].min(c[1]).min(c[2]), c[0].max(c[1]).max(c[2]), 1.0)
}

/// The pixels a line from `a` to `b` (along one axis) of width `width` may touch.
#[inline]
fn line_span(a: f32, b: f32, width: f32) -> (i32, i32) {
    let (a, b) = (placed(a), placed(b));
    span(a.min(b), a.max(b), width / 2.0 + 1.0)
}

/// `x.floor()` as an i32, saturating (x not NaN) — `f32::floor` is a libm call on baseline
/// x86-64, made per queued primitive. Truncation is exact wherever x is not already an
/// integer (|x| < 2^23), and saturates as the float-to-int cast does.
#[inline(always)]
fn floor_i32(x: f32) -> i32 {
    let t = x as i32;
    if (t as f32) > x {
        t.saturating_sub(1)
    } else {
        t
    }
}

/// `x.ceil()` as an i32, saturating (x not NaN); see `floor_i32`.
#[inline(always)]
fn ceil_i32(x: f32) -> i32 {
    let t = x as i32;
    if (t as f32) < x {
        t.saturating_add(1)
    } else {
        t
    }
}

/// The columns a primitive may write, as `rows_of` the rows.
fn cols_of(p: &RasterPrim) -> (i32, i32) {
    match p {
        RasterPrim::Triangle { v, .. } => triangle_span([v[0].x, v[1].x, v[2].x]),
        RasterPrim::Line { a, b, width, .. } => line_span(a.x, b.x, *width),
        RasterPrim::Point { x, size, .. } => span(placed(*x), placed(*x), size / 2.0 + 1.0),
        RasterPrim::Bitmap(b) => (b.x, b.x.saturating_add(b.width as i32 - 1)),
        RasterPrim::Pixels(p) => (p.cover.x0, p.cover.x1.saturating_sub(1)),
        RasterPrim::Clear { rect, .. } | RasterPrim::ClearStencil { rect, .. } => {
            (rect.x0, rect.x1 - 1)
        }
    }
}

/// The rows a primitive may write, with a margin for rounding and wide lines/points.
fn rows_of(p: &RasterPrim) -> (i32, i32) {
    match p {
        RasterPrim::Triangle { v, .. } => triangle_span([v[0].y, v[1].y, v[2].y]),
        RasterPrim::Line { a, b, width, .. } => line_span(a.y, b.y, *width),
        RasterPrim::Point { y, size, .. } => span(placed(*y), placed(*y), size / 2.0 + 1.0),
        RasterPrim::Bitmap(b) => (b.y, b.y.saturating_add(b.height as i32 - 1)),
        RasterPrim::Pixels(p) => (p.cover.y0, p.cover.y1.saturating_sub(1)),
        RasterPrim::Clear { rect, .. } | RasterPrim::ClearStencil { rect, .. } => {
            (rect.y0, rect.y1 - 1)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A NaN coordinate is placed at 0, as the rasterizers place it, so the bins of a
    /// threaded flush cover what a one-band flush draws (a fuzzer find).
    #[test]
    fn nan_coordinates_are_binned_where_they_are_drawn() {
        assert_eq!(triangle_span([f32::NAN, 30.0, 40.0]), (-1, 41));
        assert_eq!(triangle_span([20.0, 30.0, 40.0]), (19, 41));
        assert_eq!(line_span(f32::NAN, 12.0, 1.0), (-2, 14));
        assert_eq!(span(placed(f32::NAN), placed(f32::NAN), 1.5), (-2, 2));
    }

    /// `floor_i32`/`ceil_i32` are `floor`/`ceil` with the saturating cast, on integers,
    /// halves, neighbours of both, huge values and infinities.
    #[test]
    fn integer_floor_and_ceil_match_libm() {
        let mut xs = vec![
            0.0f32,
            -0.0,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::MAX,
            f32::MIN,
        ];
        xs.extend([
            2147483648.0,
            -2147483648.0,
            2147483520.0,
            -2147483904.0,
            8388608.5,
        ]);
        for i in -2000..2000 {
            let x = i as f32 * 0.25;
            xs.extend([
                x,
                f32::from_bits(x.to_bits() + 1),
                f32::from_bits(x.to_bits().max(1) - 1),
            ]);
        }
        for e in 0..40 {
            let x = (1u64 << e) as f32;
            xs.extend([x, -x, x + 0.5, -x - 0.5, x * 1.5, -x * 1.5]);
        }
        for x in xs {
            assert_eq!(
                floor_i32(x),
                x.floor().max(i32::MIN as f32) as i32,
                "floor {x}"
            );
            assert_eq!(
                ceil_i32(x),
                x.ceil().min(i32::MAX as f32) as i32,
                "ceil {x}"
            );
        }
    }

    /// The hot queue entry stays small: an indexed triangle, its state and pixel-mode index.
    #[test]
    fn queue_entries_are_small() {
        println!(
            "RasterPrim {} bytes, Queued {} bytes",
            std::mem::size_of::<RasterPrim>(),
            std::mem::size_of::<Queued>()
        );
        assert!(std::mem::size_of::<Queued>() <= 40);
    }
}
