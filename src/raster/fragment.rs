//! Per-fragment operations (section 4.1): scissor (as a rectangle the rasterizers stay in),
//! alpha test, stencil test, depth test, blending or the logic op, colour mask, and the
//! write — into one band of rows.
//!
//! Three forms of the same operations: `fragment_at`, one fragment (lines, points, pixel
//! rectangles, pixel mode); `span_tests` + `span_write`, a chunk of a triangle's row, stage by
//! stage with the state's choices made once per chunk (the general triangle loop); and
//! `SpanTarget::fill_span`, the fast path of the common states (depth test, blending in
//! RGBA/BGRA, no other operation) compiled per depth function and blend. A new operation
//! joins the first two and turns the third off (`set_state`'s `plain`).

use glam::{Vec4, Vec4Swizzles};

use super::four_lanes::{map4, runs_of_four, Depths, Lanes, Mask, DEPTH_LANE_MAX};
use super::gathered::Gathered;
use super::logic_op::logic_op_pixel;
use super::over_fixed;
use super::over_four::over_four;
use crate::framebuffer::{quantize_depth, Band, ColorBand, DepthBand, StencilBand};
use crate::gl::GL_NONE;
use crate::state::enums::{BlendEquation, BlendFactor, CompareFunc, LogicOp};
use crate::state::fog::Fog;
use crate::state::stencil::StencilTest;
use crate::state::{Antialias, FragmentState, PolygonStipple};

/// A pixel's addresses in the colour buffer and in the depth and stencil buffers of a band
/// (which share one index).
#[derive(Clone, Copy, Debug)]
pub struct Cursor {
    color: usize,
    pixel: usize,
    step: usize,
}

impl Cursor {
    /// The pixel's byte offset in its band's colour buffer (what a `FragmentProbe` compares).
    #[inline(always)]
    pub fn color_offset(self) -> usize {
        self.color
    }

    /// The pixel `k` to the right.
    #[inline(always)]
    pub fn plus(self, k: usize) -> Cursor {
        Cursor {
            color: self.color + k * self.step,
            pixel: self.pixel + k,
            step: self.step,
        }
    }

    /// The pixel to the right.
    #[inline(always)]
    pub fn next(self) -> Cursor {
        Cursor {
            color: self.color + self.step,
            pixel: self.pixel + 1,
            step: self.step,
        }
    }
}

/// The pixel rectangle fragments may land in: the band ∩ the window ∩ the scissor box.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelRect {
    pub x0: i32,
    pub y0: i32,
    /// Exclusive.
    pub x1: i32,
    pub y1: i32,
}

impl PixelRect {
    pub fn is_empty(&self) -> bool {
        self.x0 >= self.x1 || self.y0 >= self.y1
    }
    pub fn contains(&self, x: i32, y: i32) -> bool {
        x >= self.x0 && x < self.x1 && y >= self.y0 && y < self.y1
    }
}

/// Watches the fragments that reach the colour buffer, for `softgl run --explain` (see
/// `crate::explain`). Rendering uses `NoProbe`, whose methods are empty and whose `ACTIVE` is
/// false: that instantiation of the rasterizers compiles to the same work as without a probe.
pub trait FragmentProbe {
    /// Whether the probe looks at anything (reads of the old pixel are skipped otherwise).
    const ACTIVE: bool;
    /// The queue item whose fragments follow.
    fn begin(&mut self, _item: u32) {}
    /// A fragment passed every test and was written at `at`: its depth, its colour before
    /// blending, the pixel before and after, and the colour mask.
    fn written(
        &mut self,
        _at: Cursor,
        _z: f64,
        _color: Vec4,
        _before: [u8; 4],
        _after: [u8; 4],
        _mask: [bool; 4],
    ) {
    }
    /// glClear wrote `color` (channels in `mask`) into the window pixels of `rect`.
    fn cleared(&mut self, _rect: PixelRect, _color: [u8; 4], _mask: [bool; 4]) {}
}

/// The probe of normal rendering: sees nothing, costs nothing.
#[derive(Clone, Copy, Debug, Default)]
pub struct NoProbe;

impl FragmentProbe for NoProbe {
    const ACTIVE: bool = false;
}

/// The fragment stage for one band, prepared once per draw from the state, so the
/// per-fragment code only does what the enabled state asks for.
pub struct FragmentOps<'a, P = NoProbe> {
    color: Option<ColorBand<'a>>,
    depth: Option<DepthBand<'a>>,
    stencil_buffer: Option<StencilBand<'a>>,
    /// The band's own rows × the window's columns; `rect` is this ∩ the scissor box.
    band_rect: PixelRect,
    pub rect: PixelRect,
    depth_test: Option<(CompareFunc, bool)>,
    alpha: Option<(CompareFunc, f32)>,
    /// GL_STENCIL_TEST with a stencil buffer: the test of front-facing primitives (a
    /// back-facing one is queued with a state whose front is the back's).
    stencil: Option<StencilTest>,
    /// GL_COLOR_LOGIC_OP: replaces blending.
    logic_op: Option<LogicOp>,
    /// Source and destination factors, equation, constant colour.
    blend: Option<BlendSetup>,
    mask: [bool; 4],
    /// Depth-buffer resolution as a window-depth step (for polygon offset units).
    pub depth_resolution: f64,
    /// GL_FOG's parameters when fog is on: the rasterizers apply it to fragment colours.
    pub fog: Option<Fog>,
    /// What watches the written fragments (`NoProbe` when rendering).
    pub probe: P,
    /// The state's fast span path, when it has one (see `FastSpans`).
    fast: Option<FastSpans>,
    /// GL_POLYGON_STIPPLE: the rasterizers of filled polygons drop the fragments it masks.
    polygon_stipple: Option<PolygonStipple>,
    /// GL_*_SMOOTH: which primitives the rasterizers draw through `raster::antialias`.
    pub antialias: Antialias,
    /// An occlusion query is active: `samples` counts the fragments past the depth test.
    counting: bool,
    pub samples: u64,
}

/// The common per-fragment state — no alpha test, stencil test, logic op, fog, occlusion
/// count or probe; every channel of a 4-byte colour buffer written; blending only where alpha
/// is the pixel's last byte — for which rasterizers fill whole spans with
/// `SpanTarget::fill_span`, its depth test, blending and pixel layout decided once per
/// primitive instead of per fragment.
#[derive(Clone, Copy, Debug)]
pub struct FastSpans {
    /// The depth test (None: off, or no depth buffer) and whether it writes.
    pub depth: Option<(CompareFunc, bool)>,
    /// GL_BLEND: its factors and equation, the constant colour in memory order.
    pub blend: Option<SpanBlend>,
    /// The channel of each byte of a stored pixel (`memory_lanes`), with the common layouts
    /// as their own cases: decided once per state, so a triangle permutes its colour planes
    /// with a swizzle (or not at all) instead of indexing by a runtime layout.
    pub order: MemoryOrder,
    /// `fast` quality: GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA blends in integers
    /// (`BlendOverFixed`), smooth linear colours stepped in fixed point (`FixedColors`).
    pub fixed_point: bool,
}

/// The channel of each byte of a stored pixel (`lanes[byte] = channel`, see `memory_lanes`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MemoryOrder {
    /// Lanes 0, 1, 2, 3 (GL_RGBA, OSMesa's default): colours are in memory order already.
    Rgba,
    /// Lanes 2, 1, 0, 3 (GL_BGRA).
    Bgra,
    /// Any other byte permutation (each lane below 4).
    Lanes([u8; 4]),
}

impl MemoryOrder {
    /// The order of a 4-byte layout's lanes (`memory_lanes`).
    pub fn new(lanes: [usize; 4]) -> MemoryOrder {
        match lanes {
            [0, 1, 2, 3] => MemoryOrder::Rgba,
            [2, 1, 0, 3] => MemoryOrder::Bgra,
            l => MemoryOrder::Lanes(l.map(|i| i as u8)),
        }
    }

    /// `in_memory_order(c, lanes)` for the lanes this order was made from.
    #[inline(always)]
    pub fn apply(self, c: Vec4) -> Vec4 {
        match self {
            MemoryOrder::Rgba => c,
            MemoryOrder::Bgra => c.zyxw(),
            MemoryOrder::Lanes(l) => {
                let a = c.to_array();
                let at = |i: u8| a[(i & 3) as usize];
                Vec4::new(at(l[0]), at(l[1]), at(l[2]), at(l[3]))
            }
        }
    }
}

/// Blending as the span path does it (section 4.1.7), on colours in memory order. Made only
/// for layouts whose alpha is byte 3 (RGBA, BGRA), where the memory order moves no channel
/// into or out of the alpha lane: each factor then is the memory order of the factor, and
/// the blend of colours in memory order is the memory order of `fragment_at`'s blend.
#[derive(Clone, Copy, Debug)]
pub struct SpanBlend {
    /// Source and destination factors for RGB, then for alpha (glBlendFuncSeparate).
    pub factors: [BlendFactor; 4],
    pub equation: BlendEquation,
    /// GL_BLEND_COLOR in memory order.
    pub constant: Vec4,
}

/// How a span blends a fragment's clamped colour `src` with the stored pixel `dst` (both in
/// memory order, [0, 1]): compiled per common blend so the factors are no match per fragment.
pub trait BlendOp: Copy {
    /// Whether there is blending at all (`NoBlend`: the fragment replaces the pixel).
    const BLENDS: bool;
    fn blend(self, src: Vec4, dst: Vec4) -> Vec4;

    /// The stored pixel `dst` after blending the clamped colour `src` over it.
    #[inline(always)]
    fn blend_pixel(self, src: Vec4, dst: [u8; 4]) -> [u8; 4] {
        pack_in_order(self.blend(src, unpack_pixel(dst))).to_le_bytes()
    }

    /// Whether `fill_span` goes in runs of four for this blend: only where `blend_four` has a
    /// faster way than four `blend_pixel` (otherwise the runs only cost).
    const IN_FOURS: bool = false;

    /// `blend_pixel` of four fragments (`fill_span`'s runs of four that all pass): one at a
    /// time unless a blend has a faster way.
    #[inline(always)]
    fn blend_four(self, src: [Vec4; 4], dst: [[u8; 4]; 4]) -> [[u8; 4]; 4] {
        [0, 1, 2, 3].map(|i| self.blend_pixel(src[i], dst[i]))
    }

    /// `blend_four` of four colours that are bytes (`SpanColors::BYTES`; in memory order),
    /// each the colour `byte_color` makes of it.
    #[inline(always)]
    fn blend_bytes_four(self, src: [[u8; 4]; 4], dst: [[u8; 4]; 4]) -> [[u8; 4]; 4] {
        self.blend_four(map4(src, byte_color), dst)
    }
}

/// The colour of a pixel's bytes, k · (1/255) each: what a blend reads of colours that are
/// bytes (`SpanColors::BYTES`). Each converts back to its byte (`over_fixed`'s rounding).
/// (`unpack_pixel`'s k / 255 is another float for half the bytes: it changed a `fast`
/// picture, misc_rect_clip_blend, for no gain.)
#[inline(always)]
pub fn byte_color(p: [u8; 4]) -> Vec4 {
    Vec4::new(p[0] as f32, p[1] as f32, p[2] as f32, p[3] as f32) * (1.0 / 255.0)
}

/// GL_BLEND off.
#[derive(Clone, Copy, Debug)]
pub struct NoBlend;

impl BlendOp for NoBlend {
    const BLENDS: bool = false;
    #[inline(always)]
    fn blend(self, src: Vec4, _dst: Vec4) -> Vec4 {
        src
    }
}

/// glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA), GL_FUNC_ADD: `blend`'s arithmetic for
/// those factors, operation for operation.
#[derive(Clone, Copy, Debug)]
pub struct BlendOver;

impl BlendOp for BlendOver {
    const BLENDS: bool = true;
    #[inline(always)]
    fn blend(self, src: Vec4, dst: Vec4) -> Vec4 {
        src * Vec4::splat(src.w) + dst * Vec4::splat(1.0 - src.w)
    }
    const IN_FOURS: bool = true;
    #[inline(always)]
    fn blend_four(self, src: [Vec4; 4], dst: [[u8; 4]; 4]) -> [[u8; 4]; 4] {
        over_four(src, dst)
    }
}

/// `BlendOver` in integers, `fast` quality's (`over_fixed`): the colour and alpha rounded to
/// bytes, the blend of bytes rounded to a byte.
#[derive(Clone, Copy, Debug)]
pub struct BlendOverFixed;

impl BlendOp for BlendOverFixed {
    const BLENDS: bool = true;
    #[inline(always)]
    fn blend(self, src: Vec4, dst: Vec4) -> Vec4 {
        // (The span path asks `blend_pixel`; this is its value, for completeness.)
        let dst = (dst * 255.0).round().to_array().map(|c| c as u8);
        unpack_pixel(over_fixed::over_pixel(src, dst))
    }
    #[inline(always)]
    fn blend_pixel(self, src: Vec4, dst: [u8; 4]) -> [u8; 4] {
        over_fixed::over_pixel(src, dst)
    }
    const IN_FOURS: bool = true;
    #[inline(always)]
    fn blend_four(self, src: [Vec4; 4], dst: [[u8; 4]; 4]) -> [[u8; 4]; 4] {
        over_fixed::over_four(src, dst)
    }
    #[inline(always)]
    fn blend_bytes_four(self, src: [[u8; 4]; 4], dst: [[u8; 4]; 4]) -> [[u8; 4]; 4] {
        // (`over_four` of `byte_color`s: their bytes are `src`.)
        over_fixed::over_bytes_four(src, dst)
    }
}

impl BlendOp for SpanBlend {
    const BLENDS: bool = true;
    #[inline(always)]
    fn blend(self, src: Vec4, dst: Vec4) -> Vec4 {
        blend((self.factors, self.equation, self.constant), src, dst)
    }
}

impl SpanBlend {
    /// Whether this is `BlendOver`'s blend.
    pub fn is_over(&self) -> bool {
        use BlendFactor::{OneMinusSrcAlpha, SrcAlpha};
        self.factors == [SrcAlpha, OneMinusSrcAlpha, SrcAlpha, OneMinusSrcAlpha]
            && self.equation == BlendEquation::Add
    }
}

/// A stored pixel's bytes as [0, 1] floats (lane i from byte i), as `fragment_at` converts
/// the destination colour.
#[inline(always)]
pub fn unpack_pixel(p: [u8; 4]) -> Vec4 {
    Vec4::new(p[0] as f32, p[1] as f32, p[2] as f32, p[3] as f32) / 255.0
}

/// The colours of a span's fragments, left to right, for `SpanTarget::fill_span`.
pub trait SpanColors {
    /// Whether the colours are bytes (`FixedColors`): `color` is `byte_color` of `pixel`, and
    /// blended runs of four go through `BlendOp::blend_bytes_four` with `pixels_four`.
    const BYTES: bool = false;

    /// The current fragment's packed pixel (asked only for fragments that pass the depth
    /// test, as `fragment_at` evaluates its colour).
    fn pixel(&self) -> u32;
    /// The current fragment's colour in memory order, unclamped (what blending reads; asked
    /// only for fragments that pass the depth test).
    fn color(&self) -> Vec4;
    /// On to the next fragment (after every fragment, written or not).
    fn step(&mut self);

    /// The colours (in memory order, unclamped) of the current fragment and the three after
    /// it, stepping past them (`fill_span`'s blended runs of four that all pass): one at a
    /// time unless the colours have a faster way.
    #[inline(always)]
    fn colors_four(&mut self) -> [Vec4; 4] {
        let mut out = [Vec4::ZERO; 4];
        for c in &mut out {
            *c = self.color();
            self.step();
        }
        out
    }

    /// The packed pixels of the current fragment and the three after it, stepping past
    /// them (`fill_span`'s runs of four that all pass): one at a time unless the colours
    /// have a faster way.
    #[inline(always)]
    fn pixels_four(&mut self) -> [u32; 4] {
        let mut out = [0; 4];
        for p in &mut out {
            *p = self.pixel();
            self.step();
        }
        out
    }

    /// Whether `fill_span` may hold this span's tail fragments back and shade them four at
    /// a time, with fragments of other rows (`gathered`): colours that cost much one at a
    /// time. Where it is false, `spot` and `colors_at` are never asked.
    #[inline(always)]
    fn gathers(&self) -> bool {
        false
    }

    /// The current fragment's column and row, as `colors_at` takes them.
    #[inline(always)]
    fn spot(&self) -> (f32, f32) {
        (0.0, 0.0)
    }

    /// The colours (in memory order, unclamped) of the first `n` fragments at columns `xs`
    /// of rows `ys` (the others repeat the first): for each, what `color` gives there.
    #[inline(always)]
    fn colors_at(&self, _xs: [f32; 4], _ys: [f32; 4], _n: usize) -> [Vec4; 4] {
        [Vec4::ZERO; 4]
    }
}

/// The colour and depth buffers of a band as the fast span path writes them, positioned on
/// one row (`FragmentOps::span_target`, `next_row`).
pub struct SpanTarget<'b> {
    pixels: &'b mut [[u8; 4]],
    /// Empty without a depth buffer (then no span tests depth).
    depth: &'b mut [u32],
    max: u32,
    /// What of a span's length goes in runs of four (a mask): all but the last n mod 4
    /// fragments, or none with SOFTGL_SIMD=0 (`runs_of_four`). `depth_runs` likewise for a
    /// depth-tested span: none also for a depth buffer whose values do not fit the lanes
    /// (`DEPTH_LANE_MAX`: 32 bits), whose spans go one by one. Decided once per primitive.
    runs: usize,
    depth_runs: usize,
    /// Indices of the row's pixel x = 0 and their change to the next row (wrapping adds).
    color_row: usize,
    color_step: usize,
    depth_row: usize,
    depth_step: usize,
    /// Tail fragments waiting for their colours (`finish` writes them).
    gathered: Gathered,
}

impl Drop for SpanTarget<'_> {
    fn drop(&mut self) {
        debug_assert!(
            self.gathered.is_empty(),
            "held-back fragments left unwritten"
        );
    }
}

impl SpanTarget<'_> {
    /// `n` fragments from column `x` of the current row rightwards (`func` the depth
    /// function when `TEST`, `WRITE` its depth writes): window depths `z`, `z + dz`, …
    /// accumulated as the rasterizers step them, colours from `colors`. Writes exactly what
    /// `FragmentOps::fragment_at` would for each fragment in turn.
    /// The span goes in runs of four fragments: their depths quantized, tested and written
    /// four at a time (`four_lanes`), then their colours — packed four at a time
    /// (`SpanColors::pixels_four`) or, with a blend op (`B::BLENDS`), blended with the
    /// stored pixels, four at a time (`BlendOp::blend_four`) where all four pass and
    /// `B::IN_FOURS`; the rest of the span one by one. A blended pixel is the blend of the
    /// fragment's clamped colour and the stored pixel, as `fragment_at` blends.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub fn fill_span<D: DepthCompare, const TEST: bool, const WRITE: bool, B: BlendOp>(
        &mut self,
        x: usize,
        n: usize,
        mut z: f64,
        dz: f64,
        func: D,
        blend: B,
        colors: &mut impl SpanColors,
    ) {
        let c = self.color_row.wrapping_add(x);
        let pixels = &mut self.pixels[c..c + n];
        let depth: &mut [u32] = if TEST {
            let d = self.depth_row + x;
            &mut self.depth[d..d + n]
        } else {
            &mut []
        };
        let max = self.max;
        let done = n & if TEST { self.depth_runs } else { self.runs };
        let (fours, _) = pixels[..done].as_chunks_mut::<4>();
        if TEST && done > 0 {
            let (depths, _) = depth[..done].as_chunks_mut::<4>();
            // The depths accumulated one by one, as below.
            let mut steps = Depths::new(z, dz);
            for (four, stored) in fours.iter_mut().zip(depths) {
                let incoming = steps.quantize_four(max); // (it clamps)
                let old = Lanes::from_array(*stored);
                let passed = func.test_four(incoming, old);
                let bits = passed.bits();
                if WRITE {
                    let new = if bits == ALL_FOUR {
                        incoming
                    } else {
                        passed.select(incoming, old)
                    };
                    *stored = new.to_array();
                }
                write_run(blend, colors, four, bits);
            }
            z = steps.next();
        } else if !TEST {
            for four in fours {
                write_run(blend, colors, four, ALL_FOUR);
            }
        }
        // The depth test of the fragment at depth `z` over `stored` (and its write).
        let pass = |stored: &mut u32, z: f64| {
            let incoming = quantize_depth(z, max); // (it clamps)
            let pass = func.test(incoming, *stored);
            if WRITE && pass {
                *stored = incoming;
            }
            pass
        };
        if done < n && self.runs != 0 && colors.gathers() {
            // The tail held back, to be shaded four at a time with other rows' tails.
            let d = self.depth_row.wrapping_add(x);
            for k in done..n {
                if !TEST || pass(&mut self.depth[d + k], z) {
                    self.gathered.add(self.pixels, c + k, colors, blend);
                }
                if TEST {
                    z += dz;
                }
                colors.step();
            }
            return;
        }
        if TEST {
            for (px, stored) in pixels[done..].iter_mut().zip(&mut depth[done..]) {
                if pass(stored, z) {
                    write_one(blend, colors, px);
                }
                z += dz;
                colors.step();
            }
        } else {
            for px in &mut pixels[done..] {
                write_one(blend, colors, px);
                colors.step();
            }
        }
    }

    /// The tail fragments still held back (`fill_span` with colours that gather) written:
    /// before the primitive's rasterizer returns.
    #[inline(always)]
    pub fn finish<C: SpanColors, B: BlendOp>(&mut self, colors: impl FnOnce() -> C, blend: B) {
        if !self.gathered.is_empty() {
            self.gathered.write(self.pixels, &colors(), blend);
        }
    }

    /// On to the row above.
    #[inline(always)]
    pub fn next_row(&mut self) {
        self.color_row = self.color_row.wrapping_add(self.color_step);
        self.depth_row = self.depth_row.wrapping_add(self.depth_step);
    }

    /// One fragment at column `x` of the row `up` rows above the current one (which stays
    /// current), colour `color` in memory order: what `fill_span` writes for a span of one.
    /// For rasterizers whose fragments are no spans (lines).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub fn fill_one<D: DepthCompare, const TEST: bool, const WRITE: bool, B: BlendOp>(
        &mut self,
        x: usize,
        up: usize,
        z: f64,
        func: D,
        blend: B,
        color: Vec4,
    ) {
        let (color_row, depth_row) = (self.color_row, self.depth_row);
        self.color_row = color_row.wrapping_add(up.wrapping_mul(self.color_step));
        self.depth_row = depth_row.wrapping_add(up.wrapping_mul(self.depth_step));
        self.fill_span::<D, TEST, WRITE, B>(x, 1, z, 0.0, func, blend, &mut OneColor(color));
        (self.color_row, self.depth_row) = (color_row, depth_row);
    }
}

/// `Mask::bits` of a run of four that all pass.
const ALL_FOUR: u32 = 0b1111;

/// The fragment `colors` is at written over `px` (it passed the tests): blended, or replacing
/// the pixel.
#[inline(always)]
fn write_one<B: BlendOp>(blend: B, colors: &impl SpanColors, px: &mut [u8; 4]) {
    *px = if B::BLENDS {
        blend.blend_pixel(colors.color().clamp(Vec4::ZERO, Vec4::ONE), *px)
    } else {
        colors.pixel().to_le_bytes()
    };
}

/// A run of four fragments of `fill_span` whose depth tests passed where `passed` has bit k
/// set (`Mask::bits`): their colours written (stepping over each), four at once when all
/// four pass.
#[inline(always)]
fn write_run<B: BlendOp, C: SpanColors>(
    blend: B,
    colors: &mut C,
    four: &mut [[u8; 4]; 4],
    passed: u32,
) {
    if passed == ALL_FOUR && !B::BLENDS {
        *four = map4(colors.pixels_four(), u32::to_le_bytes);
    } else if passed == ALL_FOUR && B::IN_FOURS && C::BYTES {
        let src = map4(colors.pixels_four(), u32::to_le_bytes);
        *four = blend.blend_bytes_four(src, *four);
    } else if passed == ALL_FOUR && B::IN_FOURS {
        let src = map4(colors.colors_four(), |c| c.clamp(Vec4::ZERO, Vec4::ONE));
        *four = blend.blend_four(src, *four);
    } else {
        for (k, px) in four.iter_mut().enumerate() {
            if passed >> k & 1 != 0 {
                write_one(blend, colors, px);
            }
            colors.step();
        }
    }
}

/// The colour of a span of one fragment (`SpanTarget::fill_one`), in memory order.
struct OneColor(Vec4);

impl SpanColors for OneColor {
    #[inline(always)]
    fn pixel(&self) -> u32 {
        pack_in_order(self.0)
    }
    #[inline(always)]
    fn color(&self) -> Vec4 {
        self.0
    }
    #[inline(always)]
    fn step(&mut self) {}
}

/// A rasterizer's loop on the fast span path, compiled once per depth test (function and
/// writes) and blend by `FastSpans::run`, so its per-fragment code holds no decisions: the
/// one place the fast path's state becomes types (triangle rows, line fragments).
pub trait FastLoop {
    fn run<D: DepthCompare, const TEST: bool, const WRITE: bool, B: BlendOp>(
        self,
        func: D,
        blend: B,
    );
}

impl FastSpans {
    /// Runs `l` compiled for this state's blend and depth test.
    #[inline(always)]
    pub fn run(self, l: impl FastLoop) {
        match self.blend {
            None => self.run_blending(l, NoBlend),
            Some(b) if b.is_over() && self.fixed_point => self.run_blending(l, BlendOverFixed),
            Some(b) if b.is_over() => self.run_blending(l, BlendOver),
            Some(b) => self.run_blending(l, b),
        }
    }

    #[inline(always)]
    fn run_blending<B: BlendOp>(self, l: impl FastLoop, blend: B) {
        match self.depth {
            None => l.run::<_, false, false, B>(CompareFunc::Always, blend),
            Some((CompareFunc::Less, true)) => l.run::<_, true, true, B>(DepthLess, blend),
            Some((CompareFunc::Less, false)) => l.run::<_, true, false, B>(DepthLess, blend),
            Some((CompareFunc::LessEqual, true)) => {
                l.run::<_, true, true, B>(DepthLessEqual, blend)
            }
            Some((CompareFunc::LessEqual, false)) => {
                l.run::<_, true, false, B>(DepthLessEqual, blend)
            }
            Some((func, true)) => l.run::<_, true, true, B>(func, blend),
            Some((func, false)) => l.run::<_, true, false, B>(func, blend),
        }
    }
}

/// A depth comparison `fill_span` is compiled for: the common ones as their own types, so the
/// comparison is one instruction rather than a jump table per fragment.
pub trait DepthCompare: Copy {
    fn test(self, incoming: u32, stored: u32) -> bool;

    /// `test` of four lanes (`fill_span`'s runs of four).
    #[inline(always)]
    fn test_four(self, incoming: Lanes, stored: Lanes) -> Mask {
        let (i, s) = (incoming.to_array(), stored.to_array());
        Mask::from_bools([0, 1, 2, 3].map(|k| self.test(i[k], s[k])))
    }
}

/// GL_LESS.
#[derive(Clone, Copy, Debug)]
pub struct DepthLess;
/// GL_LEQUAL.
#[derive(Clone, Copy, Debug)]
pub struct DepthLessEqual;

impl DepthCompare for DepthLess {
    #[inline(always)]
    fn test(self, incoming: u32, stored: u32) -> bool {
        incoming < stored
    }
    #[inline(always)]
    fn test_four(self, incoming: Lanes, stored: Lanes) -> Mask {
        incoming.less(stored)
    }
}

impl DepthCompare for DepthLessEqual {
    #[inline(always)]
    fn test(self, incoming: u32, stored: u32) -> bool {
        incoming <= stored
    }
    #[inline(always)]
    fn test_four(self, incoming: Lanes, stored: Lanes) -> Mask {
        !stored.less(incoming)
    }
}

impl DepthCompare for CompareFunc {
    #[inline(always)]
    fn test(self, incoming: u32, stored: u32) -> bool {
        self.passes(incoming, stored)
    }
    #[inline(always)]
    fn test_four(self, incoming: Lanes, stored: Lanes) -> Mask {
        match self {
            CompareFunc::Never => Mask::splat(false),
            CompareFunc::Less => incoming.less(stored),
            CompareFunc::Equal => incoming.equal(stored),
            CompareFunc::LessEqual => !stored.less(incoming),
            CompareFunc::Greater => stored.less(incoming),
            CompareFunc::NotEqual => !incoming.equal(stored),
            CompareFunc::GreaterEqual => !incoming.less(stored),
            CompareFunc::Always => Mask::splat(true),
        }
    }
}

/// An RGBA8 pixel as the u32 whose little-endian bytes are its memory order.
#[inline(always)]
pub fn pack_pixel(rgba: [u8; 4], packing: [u32; 4]) -> u32 {
    (rgba[0] as u32) << packing[0]
        | (rgba[1] as u32) << packing[1]
        | (rgba[2] as u32) << packing[2]
        | (rgba[3] as u32) << packing[3]
}

impl<'a> FragmentOps<'a> {
    pub fn new(band: Band<'a>, s: &FragmentState) -> Self {
        FragmentOps::with_probe(band, s, NoProbe)
    }
}

impl<'a, P: FragmentProbe> FragmentOps<'a, P> {
    /// The fragment stage with a probe watching what it writes.
    pub fn with_probe(band: Band<'a>, s: &FragmentState, probe: P) -> Self {
        let band_rect = PixelRect {
            x0: 0,
            y0: band.y0 as i32,
            x1: band.width as i32,
            y1: band.y1 as i32,
        };
        let depth_resolution = band
            .depth
            .as_ref()
            .map_or(1.0 / 16777215.0, |d| 1.0 / d.max as f64);
        let mut ops = FragmentOps {
            color: band.color,
            depth: band.depth,
            stencil_buffer: band.stencil,
            band_rect,
            rect: band_rect,
            depth_test: None,
            alpha: None,
            stencil: None,
            logic_op: None,
            blend: None,
            mask: [true; 4],
            depth_resolution,
            fog: None,
            probe,
            fast: None,
            polygon_stipple: None,
            antialias: Antialias::default(),
            counting: false,
            samples: 0,
        };
        ops.set_state(s);
        ops
    }

    /// Re-prepares the operations for another fragment state (same band).
    pub fn set_state(&mut self, s: &FragmentState) {
        let mut rect = self.band_rect;
        if s.scissor_test {
            let [x, y, w, h] = s.scissor;
            rect.x0 = rect.x0.max(x);
            rect.y0 = rect.y0.max(y);
            rect.x1 = rect.x1.min(x.saturating_add(w));
            rect.y1 = rect.y1.min(y.saturating_add(h));
        }
        self.rect = rect;
        self.fog = s.fog.enabled.then_some(s.fog);
        // Without a depth buffer the depth test always passes (section 4.1.5).
        self.depth_test =
            (s.depth_test && self.depth.is_some()).then_some((s.depth_func, s.depth_mask));
        self.alpha = s
            .alpha_test
            .then_some((s.alpha_func, s.alpha_ref.clamp(0.0, 1.0)));
        // Without a stencil buffer the stencil test always passes (section 4.1.5).
        self.stencil = match &self.stencil_buffer {
            Some(b) if s.stencil.test => Some(StencilTest::new(&s.stencil.front, b.bits)),
            _ => None,
        };
        self.logic_op = s.color_logic_op.then_some(s.logic_op);
        self.blend = s.blend.then_some((
            [
                s.blend_src,
                s.blend_dst,
                s.blend_src_alpha,
                s.blend_dst_alpha,
            ],
            s.blend_equation,
            s.blend_color,
        ));
        // glDrawBuffer(GL_NONE): no colour buffer is written.
        self.mask = if s.draw_buffer == GL_NONE {
            [false; 4]
        } else {
            s.color_mask
        };
        self.polygon_stipple = s.polygon_stipple;
        self.antialias = s.antialias;
        self.counting = s.count_samples;
        let plain = !P::ACTIVE
            && !self.counting
            && self.stencil.is_none()
            && self.logic_op.is_none()
            && self.polygon_stipple.is_none()
            && self.alpha.is_none()
            && self.fog.is_none()
            && self.mask == [true; 4];
        self.fast = match (&self.color, plain) {
            (Some(c), true) => c.packing().and_then(|packing| {
                let order = MemoryOrder::new(memory_lanes(packing)?);
                let blend = match self.blend {
                    None => None,
                    // Blending in memory order needs alpha in the last lane (`SpanBlend`).
                    Some(_) if !matches!(order, MemoryOrder::Rgba | MemoryOrder::Bgra) => {
                        return None
                    }
                    Some((factors, equation, k)) => Some(SpanBlend {
                        factors,
                        equation,
                        constant: order.apply(k),
                    }),
                };
                Some(FastSpans {
                    depth: self.depth_test,
                    blend,
                    order,
                    // (`fixed_blend` is set for `fast` quality.)
                    fixed_point: s.fixed_blend,
                })
            }),
            _ => None,
        };
    }

    /// Whether a filled polygon's fragment at window pixel (x, y) is dropped by the polygon
    /// stipple (section 3.5.2; lines and points are not stippled by it).
    #[inline(always)]
    pub fn polygon_stippled_out(&self, x: i64, y: i64) -> bool {
        self.polygon_stipple.is_some_and(|p| !p.keeps(x, y))
    }

    /// The fast span path of the current state, if it has one.
    #[inline(always)]
    pub fn fast_spans(&self) -> Option<FastSpans> {
        self.fast
    }

    /// The buffers the fast span path writes, from row `y` (in `rect`) up (`fast_spans` must
    /// be Some): borrowed once per primitive, so a span costs no option checks or address
    /// arithmetic beyond its row's. None when there is no 4-byte colour buffer, or no depth
    /// buffer under a depth test (`fast_spans` is None then anyway).
    #[inline(always)]
    pub fn span_target(&mut self, y: i32) -> Option<SpanTarget<'_>> {
        debug_assert!(self.fast.is_some() && y >= self.rect.y0 && y < self.rect.y1);
        let y = y as usize;
        let (pixels, color_row, color_step) = self.color.as_mut()?.pixel_rows(y)?;
        let (depth, depth_row, depth_step, max) = match self.depth.as_mut() {
            Some(d) => {
                let max = d.max;
                let (data, row, step) = d.rows(y);
                (data, row, step, max)
            }
            None if self.depth_test.is_some() => return None,
            None => (&mut [][..], 0, 0, 0),
        };
        let runs = if runs_of_four() { !3 } else { 0 };
        Some(SpanTarget {
            pixels,
            depth,
            max,
            runs,
            depth_runs: if max > DEPTH_LANE_MAX { 0 } else { runs },
            color_row,
            color_step,
            depth_row,
            depth_step,
            gathered: Gathered::default(),
        })
    }

    /// glClear of this band's part of `rect` (already cut to the scissor box by the caller).
    pub fn clear(
        &mut self,
        rect: PixelRect,
        color: Option<[u8; 4]>,
        depth: Option<f64>,
        mask: [bool; 4],
    ) {
        let (y0, y1) = (
            rect.y0.max(self.band_rect.y0),
            rect.y1.min(self.band_rect.y1),
        );
        let (x0, x1) = (rect.x0.max(0), rect.x1.min(self.band_rect.x1));
        if x0 >= x1 || y0 >= y1 {
            return;
        }
        if let (Some(rgba), Some(cb)) = (color, self.color.as_mut()) {
            for y in y0..y1 {
                cb.fill_row(y as usize, x0 as usize, x1 as usize, rgba, mask);
            }
            if P::ACTIVE {
                let cleared = PixelRect { x0, y0, x1, y1 };
                self.probe.cleared(cleared, rgba, mask);
            }
        }
        if let (Some(z), Some(db)) = (depth, self.depth.as_mut()) {
            let value = db.quantize(z);
            for y in y0..y1 {
                let i = db.index(x0 as usize, y as usize);
                db.fill(i, (x1 - x0) as usize, value);
            }
        }
    }

    /// glClear of the stencil buffer in this band's part of `rect` (cut to the scissor box):
    /// the bits of `mask` (glStencilMask) take those of `value`.
    pub fn clear_stencil(&mut self, rect: PixelRect, value: u8, mask: u8) {
        let Some(sb) = self.stencil_buffer.as_mut() else {
            return;
        };
        let (y0, y1) = (
            rect.y0.max(self.band_rect.y0),
            rect.y1.min(self.band_rect.y1),
        );
        let (x0, x1) = (rect.x0.max(0), rect.x1.min(self.band_rect.x1));
        for y in y0..y1 {
            for x in x0..x1 {
                let i = sb.index(x as usize, y as usize);
                sb.set(i, (sb.get(i) & !mask) | (value & mask));
            }
        }
    }

    /// Writes stencil index `value` at window pixel (x, y) (in `rect`) under the write
    /// `mask`, bypassing every fragment operation (glDrawPixels(GL_STENCIL_INDEX)).
    pub fn write_stencil(&mut self, x: i32, y: i32, value: u8, mask: u8) {
        if let Some(sb) = self.stencil_buffer.as_mut() {
            let i = sb.index(x as usize, y as usize);
            sb.set(i, (sb.get(i) & !mask) | (value & mask));
        }
    }

    /// Whether any fragment can change the framebuffer (colour mask, depth or stencil
    /// writes, scissor).
    pub fn writes_anything(&self) -> bool {
        !self.rect.is_empty()
            && (self.mask.iter().any(|&m| m)
                || self.depth_test.is_some_and(|d| d.1)
                || self.stencil.is_some_and(|s| s.writes()))
    }

    /// One fragment at pixel (x, y), inside `rect`, window depth z in [0, 1], colour in
    /// [0, 1].
    #[inline(always)]
    pub fn fragment(&mut self, x: i32, y: i32, z: f64, color: Vec4) {
        let at = self.cursor(x, y);
        self.fragment_at(at, z, || color);
    }

    /// Where pixel (x, y) lives in the colour and depth buffers; `Cursor::next` moves it one
    /// pixel right, so span loops don't recompute addresses.
    #[inline(always)]
    pub fn cursor(&self, x: i32, y: i32) -> Cursor {
        debug_assert!(self.rect.contains(x, y));
        let (xu, yu) = (x as usize, y as usize);
        // (Row-major in the band, as `DepthBand::index` and `StencilBand::index` address.)
        let pixel = (yu - self.band_rect.y0 as usize) * self.band_rect.x1 as usize + xu;
        Cursor {
            color: self.color.as_ref().map_or(0, |c| c.offset(xu, yu)),
            pixel,
            step: self.color.as_ref().map_or(0, |c| c.bytes_per_pixel()),
        }
    }

    /// One fragment at `at`. `color` is evaluated only if the fragment can still be written
    /// (after the depth test, unless the alpha test needs it first — the spec's order of
    /// alpha test then depth test is kept either way).
    #[inline(always)]
    pub fn fragment_at(&mut self, at: Cursor, z: f64, color: impl FnOnce() -> Vec4) {
        let mut pending = Some(color);
        let mut value = Vec4::ZERO;
        if let Some((func, ref_a)) = self.alpha {
            value = (pending.take().expect("not taken yet"))();
            if !func.passes(value.w, ref_a) {
                return;
            }
        }
        if let Some(st) = self.stencil {
            if !self.stencil_and_depth(st, at.pixel, z) {
                return;
            }
        } else if let Some((func, write)) = self.depth_test {
            let depth = self
                .depth
                .as_mut()
                .expect("depth test prepared with a depth buffer");
            let incoming = depth.quantize(z);
            if !func.passes(incoming, depth.get(at.pixel)) {
                return;
            }
            if write {
                depth.set(at.pixel, incoming);
            }
        }
        if self.counting {
            self.samples += 1;
        }
        if self.color.is_none() {
            return;
        }
        let color = match pending {
            Some(f) => f(),
            None => value,
        };
        self.write_color(at, z, color);
    }

    /// The colour stages of a fragment that passed the tests: blending or the logic op, the
    /// colour mask, the write (and the probe's record of it).
    #[inline(always)]
    fn write_color(&mut self, at: Cursor, z: f64, color: Vec4) {
        let Some(cb) = self.color.as_mut() else {
            return;
        };
        let before = if P::ACTIVE {
            cb.get_at(at.color)
        } else {
            [0; 4]
        };
        let out = if let Some(op) = self.logic_op {
            // The logic op takes precedence over blending (section 4.1.7).
            logic_op_pixel(op, to_unorm8(color), cb.get_at(at.color))
        } else {
            match self.blend {
                None => to_unorm8(color),
                Some(b) => {
                    let d = cb.get_at(at.color);
                    let dst_color =
                        Vec4::new(d[0] as f32, d[1] as f32, d[2] as f32, d[3] as f32) / 255.0;
                    let color = color.clamp(Vec4::ZERO, Vec4::ONE);
                    let blended = blend(b, color, dst_color);
                    to_unorm8(blended)
                }
            }
        };
        cb.put_at(at.color, out, self.mask);
        if P::ACTIVE {
            let after = cb.get_at(at.color);
            self.probe.written(at, z, color, before, after, self.mask);
        }
    }

    /// Whether `span_tests` needs the span's colours (the alpha test reads them): else the
    /// rasterizer shades only the fragments that pass, between `span_tests` and
    /// `span_write`.
    #[inline(always)]
    pub fn colors_first(&self) -> bool {
        self.alpha.is_some()
    }

    /// The tests of a span's fragments (`f`, from `at` rightwards), each stage over the whole
    /// span with the state's choices made once: the alpha test (colours filled), the
    /// stencil test with the depth test, or the depth test; the occlusion count. Clears
    /// `live` where a fragment fails and updates depth and stencil as `fragment_at` does —
    /// the fragments are distinct pixels, so stage by stage over the span is fragment by
    /// fragment.
    pub fn span_tests(&mut self, at: Cursor, f: &mut SpanFragments) {
        let n = f.n;
        let (live, z) = (&mut f.live[..n], &f.z[..n]);
        if let Some((func, ref_a)) = self.alpha {
            for (l, c) in live.iter_mut().zip(&f.color[..n]) {
                *l = *l && func.passes(c.w, ref_a);
            }
        }
        if let Some(st) = self.stencil {
            for (k, l) in live.iter_mut().enumerate() {
                if *l {
                    *l = self.stencil_and_depth(st, at.pixel + k, z[k]);
                }
            }
        } else if let Some((func, write)) = self.depth_test {
            let depth = self
                .depth
                .as_mut()
                .expect("depth test prepared with a depth buffer");
            let max = depth.max;
            let stored = depth.span_mut(at.pixel, n);
            match (func, write) {
                (CompareFunc::Less, true) => {
                    depth_stage::<_, true>(DepthLess, max, z, stored, live)
                }
                (CompareFunc::LessEqual, true) => {
                    depth_stage::<_, true>(DepthLessEqual, max, z, stored, live)
                }
                (func, true) => depth_stage::<_, true>(func, max, z, stored, live),
                (func, false) => depth_stage::<_, false>(func, max, z, stored, live),
            }
        }
        if self.counting {
            self.samples += live.iter().filter(|&&l| l).count() as u64;
        }
    }

    /// The colour stages of a span's live fragments (`span_tests` run, colours filled).
    pub fn span_write(&mut self, at: Cursor, f: &SpanFragments) {
        if self.color.is_none() {
            return;
        }
        for k in 0..f.n {
            if f.live[k] {
                self.write_color(at.plus(k), f.z[k], f.color[k]);
            }
        }
    }
}

/// The depth test over a span (`live` fragments only), writing when `WRITE`.
#[inline(always)]
fn depth_stage<D: DepthCompare, const WRITE: bool>(
    func: D,
    max: u32,
    z: &[f64],
    stored: &mut [u32],
    live: &mut [bool],
) {
    for ((l, s), &z) in live.iter_mut().zip(stored).zip(z) {
        if *l {
            let incoming = quantize_depth(z, max);
            if func.test(incoming, *s) {
                if WRITE {
                    *s = incoming;
                }
            } else {
                *l = false;
            }
        }
    }
}

/// Fragments per chunk of a span in the general loop (`SpanFragments`).
pub const SPAN: usize = 64;

/// Up to `SPAN` consecutive fragments of one row for the span stages
/// (`FragmentOps::span_tests`, `span_write`): window depths (clamped to [0, 1]), colours,
/// and which fragments are still alive.
pub struct SpanFragments {
    pub n: usize,
    pub z: [f64; SPAN],
    pub color: [Vec4; SPAN],
    pub live: [bool; SPAN],
}

impl Default for SpanFragments {
    fn default() -> Self {
        SpanFragments {
            n: 0,
            z: [0.0; SPAN],
            color: [Vec4::ZERO; SPAN],
            live: [false; SPAN],
        }
    }
}

impl<P: FragmentProbe> FragmentOps<'_, P> {
    /// The stencil test at pixel index `i`, then the depth test (which passes when off or
    /// without a depth buffer), and the stencil operation their outcome picks (sfail, dpfail
    /// or dppass); the depth write of a fragment passing both. Whether the fragment lives on.
    #[inline(always)]
    fn stencil_and_depth(&mut self, st: StencilTest, i: usize, z: f64) -> bool {
        let sb = self
            .stencil_buffer
            .as_mut()
            .expect("stencil test prepared with a stencil buffer");
        let stored = sb.get(i);
        if !st.passes(stored) {
            sb.set(i, st.apply(st.fail, stored));
            return false;
        }
        let depth_passes = match (self.depth_test, self.depth.as_mut()) {
            (Some((func, write)), Some(depth)) => {
                let incoming = depth.quantize(z);
                let pass = func.passes(incoming, depth.get(i));
                if pass && write {
                    depth.set(i, incoming);
                }
                pass
            }
            _ => true,
        };
        let op = if depth_passes {
            st.depth_pass
        } else {
            st.depth_fail
        };
        sb.set(i, st.apply(op, stored));
        depth_passes
    }
}

/// Which colour channel goes to each byte of a stored pixel (`lanes[byte] = channel`), for
/// a 4-byte layout whose shifts are a permutation of 0, 8, 16, 24 (None otherwise).
pub fn memory_lanes(packing: [u32; 4]) -> Option<[usize; 4]> {
    let mut lanes = [usize::MAX; 4];
    for (channel, &shift) in packing.iter().enumerate() {
        let byte = (shift / 8) as usize;
        if shift % 8 != 0 || byte > 3 || lanes[byte] != usize::MAX {
            return None;
        }
        lanes[byte] = channel;
    }
    Some(lanes)
}

/// `c` with its channels in the memory order `lanes` gives (see `memory_lanes`): a
/// rasterizer permutes its colour planes once per primitive so that every fragment packs
/// with `pack_in_order`.
#[inline(always)]
pub fn in_memory_order(c: Vec4, lanes: [usize; 4]) -> Vec4 {
    let a = c.to_array();
    Vec4::new(a[lanes[0]], a[lanes[1]], a[lanes[2]], a[lanes[3]])
}

/// `pack_pixel(to_unorm8(c), packing)` for a colour already in memory order (lane i is byte
/// i), cheaper: two bytes per f32 lane instead of four casts and shifts. Odd lanes are scaled
/// by 256 more (exact: a power of two), so adding 256·2^23 to them and 2^23 to even lanes
/// rounds each to 256·k or 2^23 + k, k = round-to-nearest-even(c·255) as `to_unorm8`; then
/// even + (odd − 256·2^23) is 2^23 + k_even + 256·k_odd, exact below 2^24, whose low 16
/// mantissa bits are two bytes of the pixel. The clamp maps NaN to 0 (glam's `max`).
#[inline(always)]
pub fn pack_in_order(c: Vec4) -> u32 {
    const MAGIC: f32 = 8388608.0;
    const HI: f32 = 256.0 * MAGIC;
    let v = c.clamp(Vec4::ZERO, Vec4::ONE) * Vec4::new(255.0, 65280.0, 255.0, 65280.0)
        + Vec4::new(MAGIC, HI, MAGIC, HI);
    let odd = v - Vec4::new(0.0, HI, 0.0, HI);
    let [lo, _, hi, _] = (odd + odd.yyww()).to_array();
    (lo.to_bits() & 0xffff) | hi.to_bits() << 16
}

/// [0, 1] float → 8-bit unsigned normalized, rounding to nearest with ties to even (as Mesa
/// converts, e.g. a clear colour of 0.3 → 76.5 → 76); NaN → 0.
#[inline(always)]
pub fn to_unorm8(c: Vec4) -> [u8; 4] {
    // Adding and removing 2^23 rounds a value in [0, 2^22) to an integer by the FPU's own
    // rounding, ties to even — without a libm call. `as u8` maps NaN to 0.
    const MAGIC: f32 = 8388608.0;
    let v = (c.clamp(Vec4::ZERO, Vec4::ONE) * 255.0 + Vec4::splat(MAGIC)) - Vec4::splat(MAGIC);
    [v.x as u8, v.y as u8, v.z as u8, v.w as u8]
}

/// The blend equation (section 4.1.7) of source colour `src` and destination `dst`:
/// GL_MIN and GL_MAX ignore the factors.
#[inline(always)]
fn blend(b: BlendSetup, src: Vec4, dst: Vec4) -> Vec4 {
    let ([sf, df, sfa, dfa], eq, k) = b;
    match eq {
        BlendEquation::Min => src.min(dst),
        BlendEquation::Max => src.max(dst),
        _ => {
            let s = src * factors(sf, sfa, src, dst, k);
            let d = dst * factors(df, dfa, src, dst, k);
            match eq {
                BlendEquation::Subtract => s - d,
                BlendEquation::ReverseSubtract => d - s,
                _ => s + d,
            }
        }
    }
}

/// The factors (RGB, alpha: glBlendFuncSeparate, constant colour) of one blend.
type BlendSetup = ([BlendFactor; 4], BlendEquation, Vec4);

/// The RGB factor `rgb` with the alpha of factor `alpha` (the same one unless separate).
#[inline(always)]
fn factors(rgb: BlendFactor, alpha: BlendFactor, src: Vec4, dst: Vec4, k: Vec4) -> Vec4 {
    let f = factor(rgb, src, dst, k);
    if rgb == alpha {
        f
    } else {
        f.truncate().extend(factor(alpha, src, dst, k).w)
    }
}

/// A blend factor for source `src`, destination `dst` and constant colour `k`.
fn factor(f: BlendFactor, src: Vec4, dst: Vec4, k: Vec4) -> Vec4 {
    match f {
        BlendFactor::Zero => Vec4::ZERO,
        BlendFactor::One => Vec4::ONE,
        BlendFactor::SrcColor => src,
        BlendFactor::OneMinusSrcColor => Vec4::ONE - src,
        BlendFactor::DstColor => dst,
        BlendFactor::OneMinusDstColor => Vec4::ONE - dst,
        BlendFactor::SrcAlpha => Vec4::splat(src.w),
        BlendFactor::OneMinusSrcAlpha => Vec4::splat(1.0 - src.w),
        BlendFactor::DstAlpha => Vec4::splat(dst.w),
        BlendFactor::OneMinusDstAlpha => Vec4::splat(1.0 - dst.w),
        BlendFactor::SrcAlphaSaturate => {
            let f = src.w.min(1.0 - dst.w);
            Vec4::new(f, f, f, 1.0)
        }
        BlendFactor::ConstantColor => k,
        BlendFactor::OneMinusConstantColor => Vec4::ONE - k,
        BlendFactor::ConstantAlpha => Vec4::splat(k.w),
        BlendFactor::OneMinusConstantAlpha => Vec4::splat(1.0 - k.w),
    }
}

/// Every depth (and stencil, alpha) function, for tests.
#[cfg(test)]
pub(crate) const DEPTH_FUNCS: [CompareFunc; 8] = [
    CompareFunc::Never,
    CompareFunc::Less,
    CompareFunc::Equal,
    CompareFunc::LessEqual,
    CompareFunc::Greater,
    CompareFunc::NotEqual,
    CompareFunc::GreaterEqual,
    CompareFunc::Always,
];

/// Floats for the tests of colour packing: 0, ±1, 2, infinities, NaN, the extremes; every
/// 8-bit level and the ties between levels with their neighbouring floats; and a sweep of
/// pseudo-random floats, mostly in [0, 1].
#[cfg(test)]
pub(crate) fn pack_test_values() -> Vec<f32> {
    let mut values = vec![
        0.0f32,
        -0.0,
        1.0,
        -1.0,
        2.0,
        f32::INFINITY,
        f32::NEG_INFINITY,
    ];
    values.extend([f32::NAN, -f32::NAN, f32::MIN_POSITIVE, f32::MAX, f32::MIN]);
    for n in 0..=510u32 {
        let x = n as f32 / 510.0;
        let mut lo = x;
        let mut hi = x;
        for _ in 0..4 {
            lo = f32::from_bits(lo.to_bits().saturating_sub(1));
            hi = f32::from_bits(hi.to_bits() + 1);
            values.extend([lo, hi]);
        }
        values.push(x);
        values.push((n as f32 + 0.5) / 255.0);
    }
    let mut next = crate::test_rng::xorshift32(0x2545_f491);
    for _ in 0..200_000 {
        let seed = next();
        // Mostly [0, 1] (exponents near 0), now and then any bit pattern.
        let bits = if seed.is_multiple_of(8) {
            seed
        } else {
            (seed & 0x807f_ffff) | ((seed >> 23) % 12 + 115) << 23
        };
        values.push(f32::from_bits(bits));
    }
    values
}

#[cfg(test)]
mod tests {
    use super::super::four_lanes::pack_four;
    use super::*;

    /// `pack_in_order ∘ in_memory_order` is `pack_pixel ∘ to_unorm8`, bit for bit: on every 8-bit level, the
    /// ties between levels and their neighbouring floats, out-of-range values, infinities,
    /// NaN, and a sweep of pseudo-random floats.
    #[test]
    fn pack_in_order_equals_to_unorm8() {
        let values = pack_test_values();
        let layouts = [
            [0, 8, 16, 24],
            [16, 8, 0, 24],
            [8, 16, 24, 0],
            [24, 16, 8, 0],
        ];
        for (i, w) in values.windows(4).enumerate() {
            let c = Vec4::new(w[0], w[1], w[2], w[3]);
            let p = layouts[i % layouts.len()];
            let lanes = memory_lanes(p).expect("a byte permutation");
            let packed = pack_in_order(in_memory_order(c, lanes));
            assert_eq!(packed, pack_pixel(to_unorm8(c), p), "{c:?} {p:?}");
            // The per-state order's swizzles permute alike (bit for bit, NaN included).
            let ordered = MemoryOrder::new(lanes)
                .apply(c)
                .to_array()
                .map(f32::to_bits);
            assert_eq!(
                ordered,
                in_memory_order(c, lanes).to_array().map(f32::to_bits)
            );
        }
        assert_eq!(MemoryOrder::new([0, 1, 2, 3]), MemoryOrder::Rgba);
        assert_eq!(MemoryOrder::new([2, 1, 0, 3]), MemoryOrder::Bgra);
        assert_eq!(
            MemoryOrder::new([1, 2, 3, 0]),
            MemoryOrder::Lanes([1, 2, 3, 0])
        );
        assert_eq!(memory_lanes([0, 8, 16, 16]), None);
        assert_eq!(memory_lanes([0, 8, 16, 32]), None);
    }

    /// `test_four` is `test` per lane for every depth function (and the two compiled ones),
    /// on equal values, neighbours, 0, the buffer maxima and stored values of any u32 (the
    /// top bit set too).
    #[test]
    fn test_four_equals_test() {
        let mut next = crate::test_rng::xorshift64(0x2545_f491_4f6c_dd1d);
        let special = [
            0u32,
            1,
            2,
            0xfffe,
            0xffff,
            0xff_fffe,
            0xff_ffff,
            1 << 31,
            u32::MAX,
        ];
        let mut values: Vec<u32> = special.to_vec();
        for _ in 0..4000 {
            let r = next();
            values.push(match r % 4 {
                0 => r as u32,
                1 => special[(r >> 8) as usize % special.len()],
                _ => (r >> 16) as u32 % 8,
            });
        }
        fn check<D: DepthCompare + std::fmt::Debug>(f: D, i: [u32; 4], s: [u32; 4]) {
            let got = f.test_four(Lanes::from_array(i), Lanes::from_array(s));
            let want = [0, 1, 2, 3].map(|k| f.test(i[k], s[k]));
            let bits: u32 = (0..4).map(|k| (want[k] as u32) << k).sum();
            assert_eq!(got.bits(), bits, "{f:?} {i:?} {s:?}");
            // The selection for the depth write takes the incoming value where passed.
            let sel = got.select(Lanes::from_array(i), Lanes::from_array(s));
            let want_sel = [0, 1, 2, 3].map(|k| if want[k] { i[k] } else { s[k] });
            assert_eq!(sel.to_array(), want_sel);
        }
        for w in values.windows(8) {
            let i = [w[0], w[1], w[2], w[3]];
            // Stored: the next values, or the incoming ones (ties), or neighbours of them.
            let s = match w[4] % 3 {
                0 => [w[4], w[5], w[6], w[7]],
                1 => i,
                _ => i.map(|v| v.wrapping_add(w[5] % 3).wrapping_sub(1)),
            };
            for f in DEPTH_FUNCS {
                check(f, i, s);
            }
            check(DepthLess, i, s);
            check(DepthLessEqual, i, s);
        }
        assert_eq!(Mask::from_bools([true, false, false, true]).bits(), 0b1001);
        assert_eq!((!Mask::splat(true)).bits(), 0);
    }

    /// `pack_four` is `pack_in_order` per colour, bit for bit, on the values
    /// `pack_in_order`'s own test uses: every level, the ties and their neighbours,
    /// out-of-range values, infinities, NaN, random floats.
    #[test]
    fn pack_four_equals_pack_in_order() {
        let values = pack_test_values();
        let colours: Vec<Vec4> = values
            .windows(4)
            .map(|w| Vec4::new(w[0], w[1], w[2], w[3]))
            .collect();
        for c in colours.windows(4).step_by(3) {
            let c = [c[0], c[1], c[2], c[3]];
            assert_eq!(pack_four(c), c.map(pack_in_order), "{c:?}");
        }
    }

    /// Smooth colours for `fill_span`, stepped as the triangles' linear colours are.
    struct Steps(Vec4, Vec4);

    impl SpanColors for Steps {
        fn pixel(&self) -> u32 {
            pack_in_order(self.0)
        }
        fn color(&self) -> Vec4 {
            self.0
        }
        fn step(&mut self) {
            self.0 += self.1;
        }
    }

    /// One span through `FastSpans::run` (as the rasterizers compile it).
    struct OneSpan<'t, 'b> {
        target: &'t mut SpanTarget<'b>,
        x: usize,
        n: usize,
        z: f64,
        dz: f64,
        colors: Steps,
    }

    impl FastLoop for OneSpan<'_, '_> {
        fn run<D: DepthCompare, const TEST: bool, const WRITE: bool, B: BlendOp>(
            mut self,
            func: D,
            blend: B,
        ) {
            let (x, n, z, dz) = (self.x, self.n, self.z, self.dz);
            self.target
                .fill_span::<D, TEST, WRITE, B>(x, n, z, dz, func, blend, &mut self.colors);
        }
    }

    /// `fill_span` (its runs of four and the rest) writes what `fragment_at` writes fragment
    /// by fragment: spans of 0 to 13 fragments from columns 0 to 4 (every partial run at
    /// either end), depths 0, 1, beyond them, NaN and ramps, stored depths equal to the
    /// incoming ones (exact ties), one above and one below, 0 and the maximum; every depth
    /// function, depth writes on and off, no depth test; no blending, the common blend and
    /// another; 16-, 24- and 32-bit depth buffers (the last one by one).
    #[test]
    fn fill_span_writes_what_fragment_at_writes() {
        use crate::framebuffer::{quantize_depth, PixelFormat};
        use crate::framebuffer::{ColorBuffer, ColorStorage, DepthBuffer, Framebuffer};
        use crate::state::enums::BlendFactor as F;
        let w = 20;
        let ramps = [
            (0.0, 0.0),
            (1.0, 0.0),
            (-0.5, 0.0),
            (1.5, 0.0),
            (f64::NAN, 0.0),
            (0.25, 1.0 / 65535.0),
            (0.8, -1.0 / 16777215.0),
            (0.1, 0.07),
            (0.5, 3.0 / 7.0),
        ];
        let blends = [
            None,
            Some((F::SrcAlpha, F::OneMinusSrcAlpha)),
            Some((F::One, F::One)),
        ];
        let mut checked = 0;
        for (case, &(z0, dz)) in ramps.iter().enumerate() {
            for bits in [16, 24, 32] {
                for func in DEPTH_FUNCS {
                    for (test, mask) in [(true, true), (true, false), (false, true)] {
                        for blend in blends {
                            let mut state = FragmentState {
                                depth_test: test,
                                depth_func: func,
                                depth_mask: mask,
                                ..FragmentState::default()
                            };
                            if let Some((src, dst)) = blend {
                                state.blend = true;
                                state.blend_src = src;
                                state.blend_dst = dst;
                                state.blend_src_alpha = src;
                                state.blend_dst_alpha = dst;
                            }
                            for x in 0..5 {
                                for n in 0..=13 {
                                    let draw = |fast: bool| {
                                        let bytes = (0..w * 4).map(|i| (i * 37 % 256) as u8);
                                        let storage = ColorStorage::Owned(bytes.collect());
                                        let mut fb = Framebuffer {
                                            color: ColorBuffer::new(
                                                storage,
                                                w,
                                                1,
                                                PixelFormat::Rgba,
                                                w,
                                                true,
                                            ),
                                            depth: Some(DepthBuffer::new(bits, w, 1)),
                                            ..Default::default()
                                        };
                                        let d = fb.depth.as_mut().expect("a depth buffer");
                                        let max = d.max();
                                        // Ties, one above, one below, 0, max.
                                        let mut zk = z0;
                                        for k in 0..w.saturating_sub(x) {
                                            let q = quantize_depth(zk, max);
                                            d.data[x + k] = match (k + case) % 5 {
                                                0 => q,
                                                1 => q.saturating_add(1).min(max),
                                                2 => q.saturating_sub(1),
                                                3 => 0,
                                                _ => max,
                                            };
                                            zk += dz;
                                        }
                                        let band = fb.bands(1).pop().expect("one band");
                                        let mut ops = FragmentOps::new(band, &state);
                                        let start = Vec4::new(0.1, 0.9, 0.45, 0.6);
                                        let step = Vec4::new(0.07, -0.05, 0.013, -0.031);
                                        if fast {
                                            let spans = ops.fast_spans().expect("a fast path");
                                            let mut target =
                                                ops.span_target(0).expect("a span target");
                                            spans.run(OneSpan {
                                                target: &mut target,
                                                x,
                                                n,
                                                z: z0,
                                                dz,
                                                colors: Steps(start, step),
                                            });
                                        } else {
                                            let (mut z, mut c) = (z0, start);
                                            for k in 0..n {
                                                let at = ops.cursor((x + k) as i32, 0);
                                                ops.fragment_at(at, z, || c);
                                                z += dz;
                                                c += step;
                                            }
                                        }
                                        let depth = fb.depth.as_ref().map(|d| d.data.clone());
                                        (fb.color.expect("a colour buffer").bytes().to_vec(), depth)
                                    };
                                    assert!(
                                        draw(true) == draw(false),
                                        "z {z0} dz {dz} {bits} bits {func:?} test {test} \
                                         mask {mask} blend {blend:?} x {x} n {n}"
                                    );
                                    checked += 1;
                                }
                            }
                        }
                    }
                }
            }
        }
        assert_eq!(checked, 9 * 3 * 8 * 3 * 3 * 5 * 14);
    }

    #[test]
    fn unorm8_rounds_to_nearest_and_clamps() {
        assert_eq!(to_unorm8(Vec4::new(0.0, 1.0, 0.5, 2.0)), [0, 255, 128, 255]);
        assert_eq!(
            to_unorm8(Vec4::new(1.0 / 255.0, 0.499 / 255.0, -1.0, f32::NAN)),
            [1, 0, 0, 0]
        );
        // Ties go to even: 0.3 · 255 is 76.5 in f32 → 76; 0.5 · 255 = 127.5 → 128.
        assert_eq!(
            to_unorm8(Vec4::new(0.3, 0.5, 1.5 / 255.0, 2.5 / 255.0)),
            [76, 128, 2, 2]
        );
    }
}
