//! Triangle rasterization (section 3.5.1) with 8 bits of sub-pixel precision and a
//! "bottom-left" fill rule in GL window coordinates (y up) — the top-left rule of a y-down
//! raster, which is what Mesa's llvmpipe applies to GL window coordinates (the spec leaves the
//! choice open; this one matches Mesa pixel for pixel) — so triangles that share an edge
//! produce each pixel exactly once. Colours are interpolated perspective-correctly (as the spec
//! recommends and Mesa does); depth is interpolated linearly in window space.

use glam::{Vec4, Vec4Swizzles};

use super::fixed_colors::FixedColors;
use super::four_lanes::pack_four;
use super::fragment::{
    pack_in_order, BlendOp, DepthCompare, FastLoop, FastSpans, FragmentOps, FragmentProbe,
    PixelRect, SpanColors, SpanFragments, SPAN,
};
use super::WinVertex;

/// Sub-pixel steps per pixel (8 bits, as Mesa's llvmpipe uses).
pub(super) const SUBPIXEL: i64 = 256;
pub(super) const HALF: i64 = SUBPIXEL / 2;

/// How a triangle's colours vary over it.
#[derive(Clone, Copy, Debug)]
pub enum TriangleShading {
    /// GL_FLAT: the provoking vertex's colour (already summed with its secondary colour).
    Flat(Vec4),
    /// GL_SMOOTH: interpolate primary (and, when `secondary`, secondary) colours —
    /// perspective-correctly unless `linear` (as if every 1/w were the first vertex's: the
    /// `fast` mode's choice where that moves no colour by half a level).
    Smooth { secondary: bool, linear: bool },
}

/// glPolygonOffset for this triangle: factor and units (section 3.5.5).
#[derive(Clone, Copy, Debug)]
pub struct DepthOffset {
    pub factor: f32,
    pub units: f32,
}

/// Window coordinates beyond ±2^29 sub-pixels (2^21 pixels, 128 times the largest viewport)
/// do not occur after clipping; `to_fixed` clamps anyway, to a limit at which the set-up's
/// products stay inside i64: coordinate differences are below 2^30, so twice the area is
/// below 2^61 and an edge function at a pixel of the framebuffer (below 2^22 sub-pixels)
/// below 2^61 too. (At the former 10^12 those products reached 4·10^24 and wrapped.)
const FIXED_LIMIT: i64 = 1 << 29;

/// `v` in sub-pixels, rounded half away from zero, clamped to ±`FIXED_LIMIT`; NaN → 0.
#[inline]
pub(super) fn to_fixed(v: f32) -> i64 {
    // Without a libm call (this runs per vertex), and clamped on the integer: the same as
    // clamping the float first, since the limit is an integer and rounding is monotonic
    // (and cheaper, the cast saturating anyway). Adding ±½ by the sign bit is `f ± 0.5` as
    // `f >= 0.0` chooses it, but for −0, which gives 0 either way.
    let f = v as f64 * SUBPIXEL as f64;
    ((f + 0.5f64.copysign(f)) as i64).clamp(-FIXED_LIMIT, FIXED_LIMIT)
}

/// `to_fixed` of the x and of the y coordinates of three vertices. When all six are below
/// 2^14 pixels in magnitude (any real viewport), in f32 lanes, without float-to-integer
/// conversions: g = |v|·256 is exact and below 2^22; n = (g + 2^23) − 2^23 rounds it to the
/// nearest integer, ties to even, and d = g − n is exact, so n + (d = ½) is g + ½ rounded
/// down, as the f64 formula has it (a tie d = −½ was rounded up already). With v's sign, an
/// integer r of at most 2^22 in magnitude: r + 1.5·2^23 is exact, and its bits minus those
/// of 1.5·2^23 are r. No clamp is needed.
#[inline(always)]
pub(super) fn snap_vertices([a, b, c]: [&WinVertex; 3]) -> SnappedVertices {
    const SMALL: f32 = 16384.0;
    const MAGIC: f32 = 8388608.0;
    const BIAS: f32 = 1.5 * MAGIC;
    // x, y, x, y: pairs of adjacent fields.
    let ab = Vec4::new(a.x, a.y, b.x, b.y);
    let cc = Vec4::new(c.x, c.y, c.x, c.y);
    let small = Vec4::splat(SMALL);
    // (NaN compares false: the general path.)
    if (ab.abs().cmplt(small) & cc.abs().cmplt(small)).all() {
        let fixed = |v: Vec4| {
            let g = v.abs() * SUBPIXEL as f32;
            let n = (g + Vec4::splat(MAGIC)) - Vec4::splat(MAGIC);
            let up = Vec4::select((g - n).cmpeq(Vec4::splat(0.5)), Vec4::ONE, Vec4::ZERO);
            (n + up).copysign(v)
        };
        let bits = |r: Vec4| {
            (r + Vec4::splat(BIAS))
                .to_array()
                .map(|r| (r.to_bits() as i32 - BIAS.to_bits() as i32) as i64)
        };
        let (rab, rcc) = (fixed(ab), fixed(cc));
        // The bounding box of the integers, as floats (exact; a zero's sign is lost to
        // the bias): lanes 0 and 1 of the lane-wise minimum and maximum over all six.
        let (lo, hi) = (rab.min(rcc), rab.max(rcc));
        let (lo, hi) = (lo.min(lo.zwxy()), hi.max(hi.zwxy()));
        let [ax, ay, bx, by] = bits(rab);
        let [cx, cy, _, _] = bits(rcc);
        let [min_x, min_y, max_x, max_y] = bits(Vec4::new(lo.x, lo.y, hi.x, hi.y));
        SnappedVertices {
            fx: [ax, bx, cx],
            fy: [ay, by, cy],
            min: [min_x, min_y],
            max: [max_x, max_y],
        }
    } else {
        let fx = [to_fixed(a.x), to_fixed(b.x), to_fixed(c.x)];
        let fy = [to_fixed(a.y), to_fixed(b.y), to_fixed(c.y)];
        SnappedVertices {
            fx,
            fy,
            min: [fx[0].min(fx[1]).min(fx[2]), fy[0].min(fy[1]).min(fy[2])],
            max: [fx[0].max(fx[1]).max(fx[2]), fy[0].max(fy[1]).max(fy[2])],
        }
    }
}

/// Vertex coordinates in sub-pixels (`snap_vertices`) and their bounding box.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct SnappedVertices {
    pub(super) fx: [i64; 3],
    pub(super) fy: [i64; 3],
    /// The least and the greatest x and y.
    pub(super) min: [i64; 2],
    pub(super) max: [i64; 2],
}

/// Twice the signed area of the triangle in window coordinates (> 0: counter-clockwise).
pub fn signed_area(a: &WinVertex, b: &WinVertex, c: &WinVertex) -> f64 {
    let (ax, ay) = (a.x as f64, a.y as f64);
    (b.x as f64 - ax) * (c.y as f64 - ay) - (c.x as f64 - ax) * (b.y as f64 - ay)
}

/// The first pixel whose centre is at or right of (above) sub-pixel coordinate `v`:
/// ⌈(v − ½) / step⌉, as an arithmetic shift (a floor division by 2^8).
#[inline(always)]
fn ceil_px(v: i64) -> i64 {
    const _: () = assert!(SUBPIXEL == 1 << 8);
    (v - HALF + SUBPIXEL - 1) >> 8
}

/// The last pixel whose centre is at or left of (below) `v`: ⌊(v − ½) / step⌋.
#[inline(always)]
fn floor_px(v: i64) -> i64 {
    (v - HALF) >> 8
}

/// One edge a→b of a counter-clockwise triangle: E(p) = (b−a) × (p−a) is ≥ 0 inside.
#[derive(Clone, Copy)]
pub(super) struct Edge {
    /// E at the centre of pixel (px0, row), for the current row.
    pub(super) row_start: i64,
    /// Change of E per pixel step in x and in y.
    step_x: i64,
    pub(super) step_y: i64,
    /// 0 for bottom and left edges (pixels exactly on them are drawn), −1 for the others.
    bias: i64,
}

impl Edge {
    pub(super) fn new(ax: i64, ay: i64, bx: i64, by: i64, px: i64, py: i64) -> Edge {
        let (dx, dy) = (bx - ax, by - ay);
        // Counter-clockwise with y up: the interior is on the left of a→b. A bottom edge is
        // horizontal with the interior above (it runs towards +x); a left edge has the
        // interior to its right in x (it runs downwards, dy < 0). Pixel centres exactly on
        // those are drawn; on top and right edges they are not.
        let bottom_left = (dy == 0 && dx > 0) || dy < 0;
        Edge {
            row_start: dx * (py - ay) - dy * (px - ax),
            step_x: -dy * SUBPIXEL,
            step_y: dx * SUBPIXEL,
            bias: if bottom_left { 0 } else { -1 },
        }
    }

    /// Narrows the span [lo, hi] of pixel offsets k (from px0) where E + k·step_x + bias ≥ 0.
    #[inline(always)]
    pub(super) fn clip_span(&self, lo: &mut i64, hi: &mut i64) {
        let e = self.row_start + self.bias;
        if self.step_x > 0 {
            // k ≥ ⌈−e / step⌉
            *lo = (*lo)
                .max((-e).div_euclid(self.step_x) + ((-e).rem_euclid(self.step_x) != 0) as i64);
        } else if self.step_x < 0 {
            // k ≤ ⌊e / −step⌋
            *hi = (*hi).min(e.div_euclid(-self.step_x));
        } else if e < 0 {
            *hi = *lo - 1;
        }
    }
}

/// A quantity varying linearly over the triangle in window space: value at the anchor pixel
/// (the bounding box's first) and its derivatives per pixel in x and y.
#[derive(Clone, Copy, Debug)]
pub(super) struct Plane<T> {
    pub(super) at0: T,
    pub(super) dx: T,
    pub(super) dy: T,
}

impl Plane<Vec4> {
    /// The value at (fx, fy) pixels from the anchor.
    #[inline(always)]
    pub(super) fn at(&self, fx: f32, fy: f32) -> Vec4 {
        self.at0 + self.dy * fy + self.dx * fx
    }
}

/// A triangle snapped to the sub-pixel grid and made counter-clockwise, with its pixel range
/// inside a rectangle and its edge functions at the range's first pixel: what the colour and
/// the pixel-mode rasterizers share, so that they cover exactly the same pixels.
#[derive(Clone, Copy)]
pub(super) struct Snapped {
    /// Whether the coordinates are small enough for the fast path (`fits_fast`).
    pub(super) fits_fast: bool,
    /// Whether vertices 1 and 2 traded places (the triangle was clockwise).
    pub(super) swapped: bool,
    /// The first pixel of the unclipped bounding box: planes are anchored there, so a pixel's
    /// value does not depend on which band or scissor box cut the triangle.
    pub(super) bx0: i64,
    pub(super) by0: i64,
    /// The pixel range to walk, inclusive, cut to the rectangle.
    pub(super) px0: i64,
    pub(super) px1: i64,
    pub(super) py0: i64,
    pub(super) py1: i64,
    pub(super) edges: [Edge; 3],
    pub(super) planes: Planes,
}

/// The snapped geometry interpolation planes are made from: vertex 1 and 2 relative to vertex
/// 0 and the bounding box's first pixel centre relative to vertex 0 (in pixels), 1/(2·area).
#[derive(Clone, Copy)]
pub(super) struct Planes {
    pub(super) x1: f64,
    pub(super) y1: f64,
    pub(super) x2: f64,
    pub(super) y2: f64,
    pub(super) inv_area: f64,
    pub(super) ox: f64,
    pub(super) oy: f64,
}

impl Planes {
    /// The plane of a Vec4 attribute with values `v` at the vertices, each weighted by its
    /// vertex's `q` (see `perspective_q`; None: all 1, where skipping the product changes no
    /// value). A method, not a closure, so it is inlined: the linker had folded two closures
    /// of this shape and every triangle called one.
    #[inline(always)]
    pub(super) fn vec4(&self, v: [Vec4; 3], q: Option<[f64; 3]>) -> Plane<Vec4> {
        let [v0, v1, v2] = v.map(|v| v.as_dvec4());
        let (v0, v1, v2) = match q {
            Some([q0, q1, q2]) => (v0 * q0, v1 * q1, v2 * q2),
            None => (v0, v1, v2),
        };
        let (d1, d2) = (v1 - v0, v2 - v0);
        let dx = (d1 * self.y2 - d2 * self.y1) * self.inv_area;
        let dy = (d2 * self.x1 - d1 * self.x2) * self.inv_area;
        Plane {
            at0: (v0 + dx * self.ox + dy * self.oy).as_vec4(),
            dx: dx.as_vec4(),
            dy: dy.as_vec4(),
        }
    }

    /// d/dx and d/dy of a value with v0, v1, v2 at the vertices (`v1`, `v2` relative to v0).
    #[inline(always)]
    pub(super) fn gradient(&self, v1: f64, v2: f64) -> (f64, f64) {
        (
            (v1 * self.y2 - v2 * self.y1) * self.inv_area,
            (v2 * self.x1 - v1 * self.x2) * self.inv_area,
        )
    }
}

impl Snapped {
    /// What the fast path walks: the rows of this triangle, with depths on `z`.
    pub(super) fn rows(&self, z: Plane<f64>) -> Rows {
        Rows {
            edges: self.edges,
            py0: self.py0,
            py1: self.py1,
            px0: self.px0,
            px1: self.px1,
            bx0: self.bx0,
            by0: self.by0,
            z,
        }
    }

    /// None for a triangle of zero area or one with no pixel centre inside `rect`.
    #[inline(always)]
    pub(super) fn new(verts: [&WinVertex; 3], rect: PixelRect) -> Option<Snapped> {
        let SnappedVertices {
            mut fx,
            mut fy,
            min: [min_x, min_y],
            max: [max_x, max_y],
        } = snap_vertices(verts);
        let mut area = (fx[1] - fx[0]) * (fy[2] - fy[0]) - (fx[2] - fx[0]) * (fy[1] - fy[0]);
        if area == 0 {
            return None;
        }
        let swapped = area < 0;
        if swapped {
            fx.swap(1, 2);
            fy.swap(1, 2);
            area = -area;
        }
        // Pixel range whose centres (p + ½) lie within the bounding box, cut to `rect`.
        let (bx0, by0) = (ceil_px(min_x), ceil_px(min_y));
        let px0 = bx0.max(rect.x0 as i64);
        let px1 = floor_px(max_x).min(rect.x1 as i64 - 1);
        let py0 = by0.max(rect.y0 as i64);
        let py1 = floor_px(max_y).min(rect.y1 as i64 - 1);
        if px0 > px1 || py0 > py1 {
            return None;
        }
        let (sx, sy) = (px0 * SUBPIXEL + HALF, py0 * SUBPIXEL + HALF);
        let edges = [
            Edge::new(fx[1], fy[1], fx[2], fy[2], sx, sy),
            Edge::new(fx[2], fy[2], fx[0], fy[0], sx, sy),
            Edge::new(fx[0], fy[0], fx[1], fy[1], sx, sy),
        ];
        // Interpolation planes over the snapped vertex positions, in pixels, relative to the
        // centre of pixel (bx0, by0).
        let s = 1.0 / SUBPIXEL as f64;
        let planes = Planes {
            x1: (fx[1] - fx[0]) as f64 * s,
            y1: (fy[1] - fy[0]) as f64 * s,
            x2: (fx[2] - fx[0]) as f64 * s,
            y2: (fy[2] - fy[0]) as f64 * s,
            inv_area: 1.0 / (area as f64 * s * s),
            ox: (bx0 * SUBPIXEL + HALF - fx[0]) as f64 * s,
            oy: (by0 * SUBPIXEL + HALF - fy[0]) as f64 * s,
        };
        Some(Snapped {
            fits_fast: fits_fast(min_x, max_x) && fits_fast(min_y, max_y),
            swapped,
            bx0,
            by0,
            px0,
            px1,
            py0,
            py1,
            edges,
            planes,
        })
    }

    /// Three per-vertex things in the snapped (counter-clockwise) order.
    #[inline(always)]
    pub(super) fn order<T: Copy>(&self, [a, b, c]: [T; 3]) -> [T; 3] {
        if self.swapped {
            [a, c, b]
        } else {
            [a, b, c]
        }
    }
}

/// Perspective-correct interpolation weights: attributes are interpolated as attribute·q
/// and q, with q = 1/w relative to the first vertex's (to stay in range); None when every
/// 1/w is equal (orthographic), where plain linear interpolation (q = 1) is exact.
#[inline(always)]
pub(super) fn perspective_q([a, b, c]: [&WinVertex; 3]) -> Option<[f64; 3]> {
    let perspective = !(a.inv_w == b.inv_w && b.inv_w == c.inv_w);
    let rel = |w: f32| (w / a.inv_w) as f64;
    perspective.then(|| [1.0, rel(b.inv_w), rel(c.inv_w)])
}

/// Rasterizes one triangle into `ops`.
pub fn rasterize_triangle(
    verts: [&WinVertex; 3],
    shading: TriangleShading,
    offset: Option<DepthOffset>,
    ops: &mut FragmentOps<'_, impl FragmentProbe>,
) {
    if ops.antialias.polygons {
        super::antialias::smooth_triangle(verts, shading, offset, ops);
        return;
    }
    let Some(t) = Snapped::new(verts, ops.rect) else {
        return;
    };
    let [a, b, c] = t.order(verts);
    let Snapped {
        bx0,
        by0,
        px0,
        px1,
        py0,
        py1,
        edges,
        ..
    } = t;

    // The fast path's conditions (see below).
    // (`FastSpans` implies no fog.)
    debug_assert!(ops.fast_spans().is_none() || ops.fog.is_none());
    let fast = ops.fast_spans().filter(|_| {
        !matches!(
            shading,
            TriangleShading::Smooth {
                secondary: true,
                ..
            }
        ) && t.fits_fast
    });

    let Planes { ox, oy, .. } = t.planes;
    let gradient = |v1: f64, v2: f64| t.planes.gradient(v1, v2);

    let z_offset = offset.map_or(0.0, |o| depth_offset(a, b, c, o, ops.depth_resolution));
    let (dzdx, dzdy) = gradient(b.z - a.z, c.z - a.z);
    let z_plane = Plane {
        at0: a.z + z_offset + dzdx * ox + dzdy * oy,
        dx: dzdx,
        dy: dzdy,
    };

    // Colours: perspective-correct unless every 1/w is equal (orthographic).
    let linear = matches!(shading, TriangleShading::Smooth { linear: true, .. });
    let weights = if linear {
        None
    } else {
        perspective_q([a, b, c])
    };
    let perspective = weights.is_some();
    let vec_plane = |v0: Vec4, v1: Vec4, v2: Vec4| t.planes.vec4([v0, v1, v2], weights);
    // The plane of q, used only under perspective (constant 1 otherwise).
    let q_plane = || {
        let [q0, q1, q2] = weights.unwrap_or([1.0; 3]);
        let (dqdx, dqdy) = gradient(q1 - q0, q2 - q0);
        Plane {
            at0: (q0 + dqdx * ox + dqdy * oy) as f32,
            dx: dqdx as f32,
            dy: dqdy as f32,
        }
    };
    let (color_plane, secondary_plane) = match shading {
        TriangleShading::Flat(col) => (
            Plane {
                at0: col,
                dx: Vec4::ZERO,
                dy: Vec4::ZERO,
            },
            None,
        ),
        TriangleShading::Smooth { secondary, .. } => (
            vec_plane(a.color, b.color, c.color),
            secondary.then(|| vec_plane(a.secondary, b.secondary, c.secondary)),
        ),
    };
    let divide = perspective && matches!(shading, TriangleShading::Smooth { .. });
    // Fog: the fog coordinate is interpolated like a colour (even under flat shading) and
    // the factor computed per fragment, as Mesa does.
    let fog = ops.fog;
    let fog_plane = fog.map(|_| {
        let [q0, q1, q2] = weights.unwrap_or([1.0; 3]);
        let (f0, f1, f2) = (a.fog as f64 * q0, b.fog as f64 * q1, c.fog as f64 * q2);
        let (dx, dy) = gradient(f1 - f0, f2 - f0);
        Plane {
            at0: (f0 + dx * ox + dy * oy) as f32,
            dx: dx as f32,
            dy: dy as f32,
        }
    });

    // The common case — plain per-fragment state (`FastSpans`), no secondary colour or fog,
    // coordinates small enough for `fast_span_of` — fills whole spans at once: the same
    // fragments with the same values, accumulated in the same order.
    if let Some(fast) = fast {
        debug_assert!(secondary_plane.is_none() && fog_plane.is_none());
        let rows = t.rows(z_plane);
        // Smooth colours with their channels in memory order: each fragment packs as is.
        let order = fast.order;
        let in_order = || Plane {
            at0: order.apply(color_plane.at0),
            dx: order.apply(color_plane.dx),
            dy: order.apply(color_plane.dy),
        };
        match shading {
            TriangleShading::Flat(_) => {
                // The colour planes have zero derivatives: every fragment's colour is
                // `at0` (up to the sign of a zero, which converts alike), converted once —
                // `pack_in_order` in memory order being `pack_pixel ∘ to_unorm8`.
                let col = order.apply(color_plane.at0);
                let px = pack_in_order(col);
                fast_rows(&rows, ops, fast, |_, _| FlatColors(px, col));
            }
            TriangleShading::Smooth { .. } if divide => {
                let cp = in_order();
                let qp = q_plane();
                fast_rows(&rows, ops, fast, |fyf, fxf| PerspectiveColors {
                    col: cp.at0 + cp.dy * fyf + cp.dx * fxf,
                    dx: cp.dx,
                    q: qp.at0 + qp.dy * fyf + qp.dx * fxf,
                    dq: qp.dx,
                })
            }
            // (Fixed point pays for its set-up per row on spans of a few fragments or more.)
            TriangleShading::Smooth { .. } if fast.fixed_point && px1 - px0 >= FIXED_WIDTH => {
                let cp = in_order();
                fast_rows(&rows, ops, fast, |fyf, fxf| {
                    FixedColors::new(cp.at0 + cp.dy * fyf + cp.dx * fxf, cp.dx)
                })
            }
            TriangleShading::Smooth { .. } => {
                let cp = in_order();
                fast_rows(&rows, ops, fast, |fyf, fxf| LinearColors {
                    col: cp.at0 + cp.dy * fyf + cp.dx * fxf,
                    dx: cp.dx,
                })
            }
        }
        return;
    }

    let general = General {
        edges,
        py0,
        py1,
        px0,
        px1,
        bx0,
        by0,
        z_plane,
        color_plane,
        secondary_plane,
        q_plane: q_plane(),
        fog_plane,
        fog,
        divide,
        perspective,
    };
    general_rows(&general, ops);
}

/// What the general loop needs of a set-up triangle: its rows and interpolation planes.
#[derive(Clone, Copy)]
struct General {
    edges: [Edge; 3],
    py0: i64,
    py1: i64,
    px0: i64,
    px1: i64,
    bx0: i64,
    by0: i64,
    z_plane: Plane<f64>,
    color_plane: Plane<Vec4>,
    secondary_plane: Option<Plane<Vec4>>,
    q_plane: Plane<f32>,
    fog_plane: Option<Plane<f32>>,
    fog: Option<crate::state::fog::Fog>,
    divide: bool,
    perspective: bool,
}

/// The general loop: each row's span in chunks of up to `SPAN` fragments through the span
/// stages of `FragmentOps` (tests, then colours of the fragments that passed, then the
/// colour stages), so the state's choices are made per chunk, not per fragment. Every
/// value is accumulated fragment by fragment as before, skipped fragments included.
#[inline(always)]
fn general_rows(t: &General, ops: &mut FragmentOps<'_, impl FragmentProbe>) {
    let (mut edges, z_plane, color_plane, q_plane) = (t.edges, t.z_plane, t.color_plane, t.q_plane);
    let (secondary_plane, fog_plane, fog) = (t.secondary_plane, t.fog_plane, t.fog);
    let (px0, bx0, by0) = (t.px0, t.bx0, t.by0);
    let (divide, perspective) = (t.divide, t.perspective);
    let colors_first = ops.colors_first();
    let mut f = SpanFragments::default();
    for py in t.py0..=t.py1 {
        let row = py - by0;
        let (mut lo, mut hi) = (0, t.px1 - px0);
        for e in &edges {
            e.clip_span(&mut lo, &mut hi);
        }
        if lo <= hi {
            let (fy_, fx_) = (row as f64, (px0 - bx0 + lo) as f64);
            let mut z = z_plane.at0 + z_plane.dy * fy_ + z_plane.dx * fx_;
            let (fyf, fxf) = (row as f32, (px0 - bx0 + lo) as f32);
            let mut col = color_plane.at0 + color_plane.dy * fyf + color_plane.dx * fxf;
            let mut sec = secondary_plane.map(|p| p.at0 + p.dy * fyf + p.dx * fxf);
            let mut q = q_plane.at0 + q_plane.dy * fyf + q_plane.dx * fxf;
            let mut fq = fog_plane.map_or(0.0, |p| p.at0 + p.dy * fyf + p.dx * fxf);
            // Colours of the chunk's fragments (all, or the live ones), stepping the
            // colour accumulators over every fragment.
            let mut shade = |f: &mut SpanFragments, all: bool| {
                for k in 0..f.n {
                    if all || f.live[k] {
                        let inv_q = if divide { 1.0 / q } else { 1.0 };
                        let color = match sec {
                            Some(sv) => sum_colors(col * inv_q, sv * inv_q),
                            None => col * inv_q,
                        };
                        f.color[k] = match fog {
                            Some(fg) => fg.apply(color, if perspective { fq / q } else { fq }),
                            None => color,
                        };
                    }
                    col += color_plane.dx;
                    q += q_plane.dx;
                    if let Some(p) = &fog_plane {
                        fq += p.dx;
                    }
                    if let (Some(sp), Some(sv)) = (secondary_plane.as_ref(), sec.as_mut()) {
                        *sv += sp.dx;
                    }
                }
            };
            let mut at = ops.cursor((px0 + lo) as i32, py as i32);
            let mut k0 = lo;
            while k0 <= hi {
                let n = ((hi - k0 + 1) as usize).min(SPAN);
                f.n = n;
                for (j, (fz, live)) in f.z[..n].iter_mut().zip(&mut f.live[..n]).enumerate() {
                    *fz = z.clamp(0.0, 1.0);
                    *live = !ops.polygon_stippled_out(px0 + k0 + j as i64, py);
                    z += z_plane.dx;
                }
                if colors_first {
                    shade(&mut f, true);
                }
                ops.span_tests(at, &mut f);
                if !colors_first {
                    shade(&mut f, false);
                }
                ops.span_write(at, &f);
                at = at.plus(n);
                k0 += n as i64;
            }
        }
        for edge in &mut edges {
            edge.row_start += edge.step_y;
        }
    }
}

/// Whether fixed-point vertex coordinates from `min` to `max` are small enough (below 2^26
/// sub-pixels in magnitude, 2^18 pixels: any real viewport) for the fast path: then no edge
/// product overflows, and `fast_span_of` computes exactly the spans `Edge::clip_span` does.
#[inline(always)]
fn fits_fast(min: i64, max: i64) -> bool {
    const LIMIT: i64 = 1 << 26;
    min > -LIMIT && max < LIMIT
}

/// The span [lo, hi] of pixel offsets in [0, width] inside all three edges on the current
/// row (empty: lo > hi), as `Edge::clip_span` narrows it, with fewer data-dependent branches
/// (they mispredict on small triangles): a left edge's ⌈−v / step⌉ as a truncating division
/// (≤ 0, so no change to lo ≥ 0, when v ≥ 0), a right edge's ⌊v / step⌋ as truncation minus
/// one when v < 0 (any negative hi is the same empty span, lo being ≥ 0).
#[inline(always)]
fn fast_span_of(edges: &[Edge; 3], width: i64) -> (i64, i64) {
    let (mut lo, mut hi) = (0i64, width);
    for e in edges {
        let v = e.row_start + e.bias;
        if e.step_x > 0 {
            if v < 0 {
                lo = lo.max((e.step_x - 1 - v) / e.step_x);
            }
        } else if e.step_x < 0 {
            let step = -e.step_x;
            if v < 0 {
                hi = -1;
            } else if v < step * hi {
                hi = v / step;
            }
        } else if v < 0 {
            hi = -1;
        }
    }
    (lo, hi)
}

/// What the fast path needs of a set-up triangle to walk its rows.
pub(super) struct Rows {
    pub(super) edges: [Edge; 3],
    pub(super) py0: i64,
    pub(super) py1: i64,
    pub(super) px0: i64,
    pub(super) px1: i64,
    pub(super) bx0: i64,
    pub(super) by0: i64,
    pub(super) z: Plane<f64>,
}

/// The least width of a triangle's bounding box (less one) whose `fast` smooth colours go in
/// fixed point (`FixedColors`): narrower ones' spans are too short for it to pay (three
/// spheres of small triangles: 9 % more instructions a frame, all in fixed point).
const FIXED_WIDTH: i64 = 8;

/// Flat shading: one packed pixel for the whole triangle, and its colour.
struct FlatColors(u32, Vec4);

impl SpanColors for FlatColors {
    #[inline(always)]
    fn pixel(&self) -> u32 {
        self.0
    }
    #[inline(always)]
    fn color(&self) -> Vec4 {
        self.1
    }
    #[inline(always)]
    fn step(&mut self) {}
    #[inline(always)]
    fn pixels_four(&mut self) -> [u32; 4] {
        [self.0; 4]
    }
}

/// Smooth shading with equal 1/w at the vertices: the colour itself is linear.
struct LinearColors {
    col: Vec4,
    dx: Vec4,
}

impl SpanColors for LinearColors {
    #[inline(always)]
    fn pixel(&self) -> u32 {
        // (The general loop multiplies by 1.0 here: the same value, NaN aside, and a NaN
        // converts to 0 either way.)
        pack_in_order(self.col)
    }
    #[inline(always)]
    fn color(&self) -> Vec4 {
        self.col
    }
    #[inline(always)]
    fn step(&mut self) {
        self.col += self.dx;
    }
    #[inline(always)]
    fn pixels_four(&mut self) -> [u32; 4] {
        // The colours accumulated one by one, as `step` does.
        let c0 = self.col;
        let c1 = c0 + self.dx;
        let c2 = c1 + self.dx;
        let c3 = c2 + self.dx;
        self.col = c3 + self.dx;
        pack_four([c0, c1, c2, c3])
    }
}

/// Perspective-correct smooth shading: colour/w and 1/w are linear; divide per fragment.
struct PerspectiveColors {
    col: Vec4,
    dx: Vec4,
    q: f32,
    dq: f32,
}

impl SpanColors for PerspectiveColors {
    #[inline(always)]
    fn pixel(&self) -> u32 {
        pack_in_order(self.color())
    }
    #[inline(always)]
    fn color(&self) -> Vec4 {
        self.col * (1.0 / self.q)
    }
    #[inline(always)]
    fn step(&mut self) {
        self.col += self.dx;
        self.q += self.dq;
    }
    #[inline(always)]
    fn pixels_four(&mut self) -> [u32; 4] {
        // Accumulated one by one, as `step` does; the four reciprocals in one division
        // (lane-wise, the same quotients as one at a time).
        let (c0, q0) = (self.col, self.q);
        let (c1, q1) = (c0 + self.dx, q0 + self.dq);
        let (c2, q2) = (c1 + self.dx, q1 + self.dq);
        let (c3, q3) = (c2 + self.dx, q2 + self.dq);
        (self.col, self.q) = (c3 + self.dx, q3 + self.dq);
        let inv = (Vec4::ONE / Vec4::new(q0, q1, q2, q3)).to_array();
        pack_four([c0 * inv[0], c1 * inv[1], c2 * inv[2], c3 * inv[3]])
    }
}

/// The fast path's row walk (compiled per depth test and blend by `FastSpans::run`);
/// `start(row, column)` makes a span's colours at its first fragment (offsets from the
/// bounding box's first pixel, as f32).
#[inline(always)]
pub(super) fn fast_rows<C: SpanColors>(
    rows: &Rows,
    ops: &mut FragmentOps<'_, impl FragmentProbe>,
    fast: FastSpans,
    start: impl Fn(f32, f32) -> C,
) {
    fast.run(FastRows { rows, ops, start });
}

/// `rows_with`'s arguments but the compiled ones.
struct FastRows<'r, 'o, O, S> {
    rows: &'r Rows,
    ops: &'o mut O,
    start: S,
}

impl<'a, P: FragmentProbe, C: SpanColors, S: Fn(f32, f32) -> C> FastLoop
    for FastRows<'_, '_, FragmentOps<'a, P>, S>
{
    #[inline(always)]
    fn run<D: DepthCompare, const TEST: bool, const WRITE: bool, B: BlendOp>(
        self,
        func: D,
        blend: B,
    ) {
        rows_with::<D, TEST, WRITE, C, B>(self.rows, self.ops, func, blend, self.start)
    }
}

#[inline(always)]
fn rows_with<D: DepthCompare, const TEST: bool, const WRITE: bool, C: SpanColors, B: BlendOp>(
    rows: &Rows,
    ops: &mut FragmentOps<'_, impl FragmentProbe>,
    func: D,
    blend: B,
    start: impl Fn(f32, f32) -> C,
) {
    let Some(mut target) = ops.span_target(rows.py0 as i32) else {
        return;
    };
    let mut edges = rows.edges;
    let width = rows.px1 - rows.px0;
    let z = &rows.z;
    for py in rows.py0..rows.py1 + 1 {
        let (lo, hi) = fast_span_of(&edges, width);
        if lo <= hi {
            // The same start values as the general loop, in the same order of operations.
            let (row, col) = (py - rows.by0, rows.px0 - rows.bx0 + lo);
            let z0 = z.at0 + z.dy * row as f64 + z.dx * col as f64;
            let mut colors = start(row as f32, col as f32);
            let (x, n) = ((rows.px0 + lo) as usize, (hi - lo + 1) as usize);
            target.fill_span::<D, TEST, WRITE, B>(x, n, z0, z.dx, func, blend, &mut colors);
        }
        target.next_row();
        for e in &mut edges {
            e.row_start += e.step_y;
        }
    }
    target.finish(|| start(0.0, 0.0), blend);
}

/// The colour sum (section 3.9): primary + secondary RGB, primary alpha, clamped.
#[inline]
pub fn sum_colors(primary: Vec4, secondary: Vec4) -> Vec4 {
    let mut c = primary + secondary;
    c.w = primary.w;
    c.clamp(Vec4::ZERO, Vec4::ONE)
}

/// o = factor · max(|∂z/∂x|, |∂z/∂y|) + units · r (section 3.5.5).
pub fn depth_offset(a: &WinVertex, b: &WinVertex, c: &WinVertex, o: DepthOffset, r: f64) -> f64 {
    let (x1, y1, z1) = (b.x as f64 - a.x as f64, b.y as f64 - a.y as f64, b.z - a.z);
    let (x2, y2, z2) = (c.x as f64 - a.x as f64, c.y as f64 - a.y as f64, c.z - a.z);
    let det = x1 * y2 - x2 * y1;
    if det == 0.0 {
        return o.units as f64 * r;
    }
    let dzdx = (z1 * y2 - z2 * y1) / det;
    let dzdy = (x1 * z2 - x2 * z1) / det;
    o.factor as f64 * dzdx.abs().max(dzdy.abs()) + o.units as f64 * r
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::{ColorBuffer, DepthBuffer, Framebuffer};
    use crate::raster::test_framebuffer as framebuffer;
    use crate::state::enums::CompareFunc;
    use crate::state::FragmentState;

    use crate::raster::test_vertex as v;

    /// Counts how often each pixel is written, by additive blending of 1/255 per fragment.
    fn coverage(tris: &[[WinVertex; 3]], w: usize, h: usize) -> Vec<u8> {
        let mut fb = framebuffer(w, h);
        let state = FragmentState {
            blend: true,
            blend_src: crate::state::enums::BlendFactor::One,
            blend_dst: crate::state::enums::BlendFactor::One,
            ..FragmentState::default()
        };
        // Bands of 7 rows: coverage must not depend on how rows are split between threads.
        for band in fb.bands(7) {
            let mut ops = FragmentOps::new(band, &state);
            for t in tris {
                let c = Vec4::splat(1.0 / 255.0);
                rasterize_triangle(
                    [&t[0], &t[1], &t[2]],
                    TriangleShading::Flat(c),
                    None,
                    &mut ops,
                );
            }
        }
        let cb = fb.color.as_ref().unwrap();
        (0..h)
            .flat_map(|y| (0..w).map(move |x| (x, y)))
            .map(|(x, y)| cb.get(x, y)[0])
            .collect()
    }

    /// A pseudo-random jittered grid mesh: every interior pixel must be hit exactly once.
    #[test]
    fn shared_edges_draw_each_pixel_exactly_once() {
        let n = 12;
        let cell = 5.0f32;
        let mut seed = 12345u32;
        let mut jitter = || {
            seed = seed.wrapping_mul(1664525).wrapping_add(1013904223);
            (seed >> 8) as f32 / (1u32 << 24) as f32 * 2.6 - 1.3
        };
        let mut pts = vec![vec![(0.0f32, 0.0f32); n + 1]; n + 1];
        for (j, row) in pts.iter_mut().enumerate() {
            for (i, p) in row.iter_mut().enumerate() {
                let interior = i > 0 && i < n && j > 0 && j < n;
                let (dx, dy) = if interior {
                    (jitter(), jitter())
                } else {
                    (0.0, 0.0)
                };
                *p = (2.0 + i as f32 * cell + dx, 2.0 + j as f32 * cell + dy);
            }
        }
        let mut tris = Vec::new();
        for j in 0..n {
            for i in 0..n {
                let (p00, p10, p01, p11) =
                    (pts[j][i], pts[j][i + 1], pts[j + 1][i], pts[j + 1][i + 1]);
                // Alternate windings too: the rule must not depend on vertex order.
                tris.push([v(p00.0, p00.1), v(p10.0, p10.1), v(p11.0, p11.1)]);
                tris.push([v(p00.0, p00.1), v(p01.0, p01.1), v(p11.0, p11.1)]);
            }
        }
        let size = 2 + n * 5 + 3;
        let cov = coverage(&tris, size, size);
        for y in 0..size {
            for x in 0..size {
                let c = cov[y * size + x];
                let (cx, cy) = (x as f32 + 0.5, y as f32 + 0.5);
                let inside = cx > 2.0
                    && cx < 2.0 + n as f32 * cell
                    && cy > 2.0
                    && cy < 2.0 + n as f32 * cell;
                if inside {
                    assert_eq!(c, 1, "pixel ({x},{y}) covered {c} times");
                } else {
                    assert_eq!(c, 0, "pixel ({x},{y}) outside the mesh was drawn");
                }
            }
        }
    }

    #[test]
    fn pixel_centres_on_edges_follow_the_top_left_rule() {
        // A square split in two, corners at integer coordinates (edges between centres):
        // exactly the 4×4 pixels inside.
        let sq = [
            [v(1.0, 1.0), v(5.0, 1.0), v(5.0, 5.0)],
            [v(1.0, 1.0), v(5.0, 5.0), v(1.0, 5.0)],
        ];
        let cov = coverage(&sq, 7, 7);
        assert_eq!(cov.iter().map(|&c| c as u32).sum::<u32>(), 16);
        // Centres exactly on the edges: a square from 0.5 to 4.5 covers columns 0..4 (left
        // edge included, right excluded) and rows 0..4 (bottom included, top excluded).
        let sq = [
            [v(0.5, 0.5), v(4.5, 0.5), v(4.5, 4.5)],
            [v(0.5, 0.5), v(4.5, 4.5), v(0.5, 4.5)],
        ];
        let cov = coverage(&sq, 7, 7);
        assert_eq!(cov.iter().map(|&c| c as u32).sum::<u32>(), 16);
        let at = |x: usize, y: usize| cov[y * 7 + x];
        assert_eq!((at(0, 4), at(4, 0), at(0, 0), at(3, 3)), (0, 0, 1, 1));
    }

    #[test]
    fn far_vertices_cover_what_the_triangle_covers() {
        // A(8, 8), B(far, 8), C(8, far): every pixel (i, j) with i, j ≥ 8 of the 64 × 64
        // buffer, whatever `far` (the hypotenuse is far away); twice the area, far², is the
        // product that used to wrap.
        for far in [1e7f32, 1e9, 1e12, 1e20, 1e30, f32::MAX] {
            for tri in [
                [v(8.0, 8.0), v(far, 8.0), v(8.0, far)],
                [v(8.0, far), v(far, 8.0), v(8.0, 8.0)],
            ] {
                let cov = coverage(&[tri], 64, 64);
                let wrong = (0..64 * 64)
                    .filter(|&i| (cov[i] == 1) != (i % 64 >= 8 && i / 64 >= 8))
                    .count();
                assert_eq!(wrong, 0, "far {far:e}: 3136 pixels expected");
            }
        }
    }

    #[test]
    fn degenerate_and_offscreen_triangles_draw_nothing() {
        let cov = coverage(&[[v(1.0, 1.0), v(3.0, 3.0), v(5.0, 5.0)]], 8, 8);
        assert!(cov.iter().all(|&c| c == 0));
        let cov = coverage(&[[v(-10.0, -10.0), v(-5.0, -10.0), v(-5.0, -5.0)]], 8, 8);
        assert!(cov.iter().all(|&c| c == 0));
    }

    /// `to_fixed` equals the formula it replaced (float clamp, then ±½ by `f >= 0.0`) on edge
    /// cases — NaN, infinities, ±0, the clamp limit, halves, the largest floats — and a sweep
    /// of pseudo-random floats, mostly window-sized.
    #[test]
    fn to_fixed_equals_clamping_the_float() {
        let old = |v: f32| {
            let limit = FIXED_LIMIT as f64;
            let f = (v as f64 * SUBPIXEL as f64).clamp(-limit, limit);
            (if f >= 0.0 { f + 0.5 } else { f - 0.5 }) as i64
        };
        let limit = FIXED_LIMIT as f32 / SUBPIXEL as f32;
        let mut vs = vec![
            f32::NAN,
            -f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            0.0,
            -0.0,
            f32::MAX,
            f32::MIN,
            f32::MIN_POSITIVE,
            -f32::MIN_POSITIVE,
            f32::from_bits(1),
            -f32::from_bits(1),
        ];
        for x in [limit, 0.5 / 256.0, 1.5 / 256.0, 0.5, 100.5 / 256.0, 16384.0] {
            let (mut lo, mut hi) = (x, x);
            for _ in 0..4 {
                lo = lo.next_down();
                hi = hi.next_up();
                vs.extend([lo, hi, -lo, -hi]);
            }
            vs.extend([x, -x]);
        }
        let mut next = crate::test_rng::xorshift32(0x2545_f491);
        for _ in 0..200_000 {
            let seed = next();
            vs.push(if seed.is_multiple_of(8) {
                f32::from_bits(seed)
            } else {
                seed as f32 / u32::MAX as f32 * 40000.0 - 20000.0
            });
        }
        for v in vs {
            assert_eq!(to_fixed(v), old(v), "{v:e}");
        }
    }

    /// `snap_vertices` equals `to_fixed` per coordinate, and its bounding box the integer
    /// minima and maxima: on ±0, NaN, infinities, halves and
    /// ties of sub-pixels at every scale up to and beyond the 2^14-pixel switch (and their
    /// neighbouring floats), mixed with far coordinates, and a sweep of pseudo-random floats.
    #[test]
    fn snap_vertices_equals_to_fixed() {
        let mut vs = vec![
            0.0f32,
            -0.0,
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::MAX,
            f32::MIN_POSITIVE,
            f32::from_bits(1),
            32768.0,
            1e12,
        ];
        for e in -10..=17 {
            for k in [0.5f32, 1.0, 1.5, 2.5, 3.5, 0.75, 127.5, 255.5] {
                let x = k * 2f32.powi(e) / SUBPIXEL as f32;
                let x = x * SUBPIXEL as f32 / SUBPIXEL as f32;
                let (mut lo, mut hi) = (x, x);
                for _ in 0..3 {
                    lo = lo.next_down();
                    hi = hi.next_up();
                    vs.extend([lo, hi]);
                }
                vs.push(x);
            }
        }
        for x in [32768.0f32, 16384.0, 8192.0, 0.5 / 256.0] {
            let (mut lo, mut hi) = (x, x);
            for _ in 0..6 {
                lo = lo.next_down();
                hi = hi.next_up();
                vs.extend([lo, hi]);
            }
        }
        let n = vs.len();
        for i in 0..n {
            vs.push(-vs[i]);
        }
        let mut next = crate::test_rng::xorshift32(0x2545_f491);
        for _ in 0..300_000 {
            let r = next();
            vs.push(match r % 8 {
                0 => f32::from_bits(next()),
                1 => (next() as f32 / u32::MAX as f32 - 0.5) * 70000.0,
                // Sub-pixel halves: exact ties.
                2 => ((next() % 16_000_000) as f32 - 8e6 + 0.5) / SUBPIXEL as f32,
                _ => (next() as f32 / u32::MAX as f32 - 0.5) * 5000.0,
            });
        }
        let vert = |x: f32, y: f32| WinVertex {
            x,
            y,
            ..v(0.0, 0.0)
        };
        for w in vs.windows(6) {
            let t = [vert(w[0], w[1]), vert(w[2], w[3]), vert(w[4], w[5])];
            let got = snap_vertices([&t[0], &t[1], &t[2]]);
            let x = [w[0], w[2], w[4]].map(to_fixed);
            let y = [w[1], w[3], w[5]].map(to_fixed);
            let want = SnappedVertices {
                fx: x,
                fy: y,
                min: [x[0].min(x[1]).min(x[2]), y[0].min(y[1]).min(y[2])],
                max: [x[0].max(x[1]).max(x[2]), y[0].max(y[1]).max(y[2])],
            };
            assert_eq!(got, want, "{w:?}");
        }
    }

    /// `ceil_px` and `floor_px` equal the Euclidean divisions they replaced over the whole
    /// range `to_fixed` returns.
    #[test]
    fn pixel_rounding_equals_euclidean_division() {
        let mut vs: Vec<i64> = (-2000..2000).collect();
        vs.extend([-FIXED_LIMIT, FIXED_LIMIT, -FIXED_LIMIT + 1, FIXED_LIMIT - 1]);
        let mut next = crate::test_rng::xorshift64(0x9e37_79b9_7f4a_7c15);
        for _ in 0..100_000 {
            let seed = next();
            vs.push((seed % (2 * FIXED_LIMIT as u64 + 1)) as i64 - FIXED_LIMIT);
        }
        for v in vs {
            let ceil =
                (v - HALF).div_euclid(SUBPIXEL) + ((v - HALF).rem_euclid(SUBPIXEL) != 0) as i64;
            assert_eq!(ceil_px(v), ceil, "{v}");
            assert_eq!(floor_px(v), (v - HALF).div_euclid(SUBPIXEL), "{v}");
        }
    }

    /// A probe that watches nothing but is active: it turns the fast span path off, so the
    /// general per-fragment loop draws.
    struct General;
    impl FragmentProbe for General {
        const ACTIVE: bool = true;
    }

    /// The fast span path writes exactly the bytes the general per-fragment loop writes:
    /// random small, medium and sliver triangles (perspective and orthographic, flat and
    /// smooth, NaN and out-of-range colours and depths now and then) over every depth
    /// function, with and without depth writes and the depth test, in 4-byte layouts with
    /// either row order and a row length beyond the width, cut into bands.
    #[test]
    /// (Lines too: they take the fast path through `SpanTarget::fill_one`.)
    fn fast_spans_write_what_the_general_loop_writes() {
        use crate::framebuffer::{ColorStorage, PixelFormat};
        use crate::raster::line::{rasterize_line, LineShading};
        let (w, h) = (61, 47);
        let mut next = crate::test_rng::xorshift32(0x9e37_79b9);
        let mut rnd = move || next() as f32 / u32::MAX as f32;
        let mut tris = Vec::new();
        for i in 0..600 {
            let size = [3.0, 12.0, 40.0][i % 3];
            let (cx, cy) = (rnd() * 70.0 - 5.0, rnd() * 55.0 - 4.0);
            let ortho = i % 4 == 0;
            let mut vert = |k: usize| {
                let odd = |x: f32| match (i + k) % 97 {
                    0 => f32::NAN,
                    1 => 1.5 + x,
                    2 => -x,
                    _ => x,
                };
                WinVertex {
                    x: cx + (rnd() - 0.5) * size,
                    y: cy + (rnd() - 0.5) * size * if i % 7 == 0 { 0.05 } else { 1.0 },
                    z: if (i + k).is_multiple_of(89) {
                        1.7
                    } else {
                        rnd() as f64
                    },
                    inv_w: if ortho { 0.5 } else { 0.2 + rnd() },
                    color: Vec4::new(odd(rnd()), rnd(), rnd(), rnd()),
                    secondary: Vec4::new(rnd(), rnd(), rnd(), rnd()),
                    fog: 0.0,
                }
            };
            let t = [vert(0), vert(1), vert(2)];
            let shading = if i % 5 == 0 {
                TriangleShading::Flat(t[0].color)
            } else {
                TriangleShading::Smooth {
                    secondary: false,
                    linear: false,
                }
            };
            tris.push((t, shading));
        }
        let funcs = crate::raster::fragment::DEPTH_FUNCS;
        let formats = [PixelFormat::Rgba, PixelFormat::Bgra, PixelFormat::Argb];
        use crate::state::enums::{BlendEquation as E, BlendFactor as F};
        // No blending, the common blend, and others over every factor and equation.
        let blends = [
            None,
            Some((F::SrcAlpha, F::OneMinusSrcAlpha, E::Add)),
            Some((F::One, F::One, E::Add)),
            Some((F::ConstantColor, F::OneMinusDstAlpha, E::Subtract)),
            Some((F::SrcAlphaSaturate, F::DstColor, E::ReverseSubtract)),
            Some((F::OneMinusSrcColor, F::SrcColor, E::Min)),
            Some((F::DstAlpha, F::OneMinusConstantAlpha, E::Max)),
            Some((F::ConstantAlpha, F::OneMinusConstantColor, E::Add)),
            Some((F::OneMinusDstColor, F::Zero, E::Add)),
        ];
        let cases = blends
            .iter()
            .flat_map(|&b| funcs.iter().map(move |&f| (f, b)));
        for (case, (func, blend)) in cases.enumerate() {
            for (depth_test, depth_mask) in [(true, true), (true, false), (false, true)] {
                let format = formats[case % 3];
                let y_up = case % 2 == 0;
                let mut state = FragmentState {
                    depth_test,
                    depth_func: func,
                    depth_mask,
                    ..FragmentState::default()
                };
                if let Some((src, dst, equation)) = blend {
                    state.blend = true;
                    state.blend_src = src;
                    state.blend_dst = dst;
                    state.blend_equation = equation;
                    state.blend_color = Vec4::new(0.2, 0.7, 0.45, 0.6);
                }
                // Blending in spans needs alpha last: ARGB takes the general loop.
                let fast_expected = blend.is_none() || format != PixelFormat::Argb;
                // Each triangle, then a line along its first edge: 1 to 3 pixels wide,
                // flat, smooth, or smooth with a secondary colour, some stippled.
                fn draw_all<P: FragmentProbe>(
                    tris: &[([WinVertex; 3], TriangleShading)],
                    ops: &mut FragmentOps<'_, P>,
                ) {
                    for (t, sh) in tris {
                        rasterize_triangle([&t[0], &t[1], &t[2]], *sh, None, ops);
                    }
                    for (i, (t, _)) in tris.iter().enumerate() {
                        let shading = match i % 3 {
                            0 => LineShading::Flat(t[2].color),
                            1 => LineShading::Smooth { secondary: false },
                            _ => LineShading::Smooth { secondary: true },
                        };
                        let stipple = (i % 4 == 0).then_some((
                            crate::state::LineStipple {
                                factor: 1 + (i % 3) as u32,
                                pattern: 0x3c5a,
                            },
                            i as u32,
                        ));
                        let width = 1.0 + (i % 5) as f32 * 0.5;
                        rasterize_line(&t[0], &t[1], width, shading, 0.0, stipple, |_, c| c, ops);
                    }
                }
                let draw = |general: bool| {
                    // Stored pixels of every value, for blending to read.
                    let bytes = (0..(w + 3) * h * 4)
                        .map(|i| ((i * 2_654_435_761usize) >> 7) as u8)
                        .collect();
                    let storage = ColorStorage::Owned(bytes);
                    let mut fb = Framebuffer {
                        color: ColorBuffer::new(storage, w, h, format, w + 3, y_up),
                        depth: Some(DepthBuffer::new([16, 24, 32][case % 3], w, h)),
                        ..Default::default()
                    };
                    if let Some(d) = fb.depth.as_mut() {
                        let max = d.max() as u64 + 1;
                        for (i, z) in d.data.iter_mut().enumerate() {
                            *z = ((i as u64 * 2_654_435_761) % max) as u32;
                        }
                    }
                    let before = fb.color.as_ref().unwrap().bytes().to_vec();
                    for band in fb.bands(9) {
                        if general {
                            let mut ops = FragmentOps::with_probe(band, &state, General);
                            assert!(ops.fast_spans().is_none());
                            draw_all(&tris, &mut ops);
                        } else {
                            let mut ops = FragmentOps::new(band, &state);
                            assert_eq!(ops.fast_spans().is_some(), fast_expected);
                            draw_all(&tris, &mut ops);
                        }
                    }
                    let depth = fb.depth.as_ref().map(|d| d.data.clone());
                    let after = fb.color.as_ref().unwrap().bytes().to_vec();
                    let drew = after != before;
                    (after, depth, drew)
                };
                let (fast, general) = (draw(false), draw(true));
                let rare = matches!(func, CompareFunc::Never | CompareFunc::Equal);
                assert!(fast.2 || depth_test && rare, "{func:?}: nothing drawn");
                assert!(
                    fast == general,
                    "{func:?} test {depth_test} mask {depth_mask} blend {blend:?} {format:?}"
                );
            }
        }
    }
}
