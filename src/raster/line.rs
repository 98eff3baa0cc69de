//! Aliased line segments (section 3.4): the diamond-exit rule, sampled at pixel centres
//! along the major axis; half-open, so connected strips draw shared endpoints once.
//! Wider lines repeat each fragment across the minor axis (section 3.4.2).

use glam::Vec4;

use super::fragment::{
    BlendOp, DepthCompare, FastLoop, FragmentOps, FragmentProbe, MemoryOrder, PixelRect,
};
use super::triangle::{sum_colors, to_fixed, SUBPIXEL};
use super::WinVertex;
use crate::state::fog::Fog;
use crate::state::{LineStipple, MAX_LINE_WIDTH};

/// How the segment is coloured: flat (provoking colour, summed) or interpolated. (A
/// textured segment is always `Smooth`: texturing applies before the colour sum.)
#[derive(Clone, Copy, Debug)]
pub enum LineShading {
    Flat(Vec4),
    Smooth { secondary: bool },
}

/// Where a segment's fragments lie along its major axis: pixel indices `first..=last`
/// (before clipping to any rectangle), the direction, and the line's parameters.
#[derive(Clone, Copy)]
struct Steps {
    x_major: bool,
    forward: bool,
    first: i64,
    last: i64,
    m0: f64,
    m1: f64,
    n0: f64,
    slope: f64,
}

impl Steps {
    fn of(a: &WinVertex, b: &WinVertex) -> Option<Steps> {
        if !(a.x - b.x).is_finite() || !(a.y - b.y).is_finite() {
            return None;
        }
        // The ends snapped to the sub-pixel grid triangles use (as llvmpipe snaps them):
        // a line whose ticks land exactly on pixel centres or boundaries in window
        // coordinates (slopes ±½ and ±2, integer ends) then meets its ties exactly, not
        // a rounding error of the transform away on either side of them.
        let snap = |v: f32| to_fixed(v) as f64 / SUBPIXEL as f64;
        let (ax, ay, bx, by) = (snap(a.x), snap(a.y), snap(b.x), snap(b.y));
        let (dx, dy) = (bx - ax, by - ay);
        if dx == 0.0 && dy == 0.0 {
            return None;
        }
        let x_major = dx.abs() >= dy.abs();
        // Major-axis coordinates of the ends, and the minor coordinate as a function of major.
        let (m0, m1, n0, slope) = if x_major {
            (ax, bx, ay, dy / dx)
        } else {
            (ay, by, ax, dx / dy)
        };
        // Pixel centres c = i + ½ with c in [m0, m1) (or (m1, m0] going backwards) — then
        // the diamond-exit rule at the ends: a start inside a pixel's diamond (|Δmajor| +
        // |Δminor| < ½ from its centre) leaves that diamond, so its pixel is drawn; an end
        // inside one never leaves it, so its pixel is not.
        let (n1, forward) = (n0 + (m1 - m0) * slope, m1 > m0);
        let in_diamond = |m: f64, n: f64| {
            let (i, j) = (m.floor(), n.floor());
            ((m - i - 0.5).abs() + (n - j - 0.5).abs() < 0.5).then_some(i as i64)
        };
        let (mut first, mut last) = if forward {
            ((m0 - 0.5).ceil() as i64, (m1 - 0.5).ceil() as i64 - 1)
        } else {
            ((m1 - 0.5).floor() as i64 + 1, (m0 - 0.5).floor() as i64)
        };
        if let Some(i) = in_diamond(m0, n0) {
            if forward {
                first = first.min(i)
            } else {
                last = last.max(i)
            }
        }
        if let Some(i) = in_diamond(m1, n1) {
            if forward {
                last = last.min(i - 1)
            } else {
                first = first.max(i + 1)
            }
        }
        Some(Steps {
            x_major,
            forward,
            first,
            last,
            m0,
            m1,
            n0,
            slope,
        })
    }
}

/// What segment a→b advances the line stipple counter by: ⌈its length along the major
/// axis⌉, as Mesa counts. (Section 3.4.2 counts the fragments the segment produces; the two
/// differ by at most one per segment, and Mesa's count keeps stippled strips, loops and
/// polygon outlines pixel for pixel what Mesa — and every test written against it — draws.)
/// (In f32, as Mesa computes it: 34.2 − 2.2 is 32 there, 32.0000007 in f64.)
pub fn line_fragments(a: &WinVertex, b: &WinVertex) -> u32 {
    let length = (b.x - a.x).abs().max((b.y - a.y).abs());
    if length.is_finite() {
        length.ceil() as u32
    } else {
        0
    }
}

/// Rasterizes segment a→b. `stipple`: the line stipple and the counter at the segment's
/// first fragment (fragments are counted from a towards b). `texture`: what texturing makes
/// of a smooth segment's primary colour at window fraction t ∈ [0, 1] from a to b (before
/// the colour sum and fog; `|_, c| c` for an untextured segment).
#[allow(clippy::too_many_arguments)]
pub fn rasterize_line(
    a: &WinVertex,
    b: &WinVertex,
    width: f32,
    shading: LineShading,
    z_offset: f64,
    stipple: Option<(LineStipple, u32)>,
    texture: impl Fn(f64, Vec4) -> Vec4,
    ops: &mut FragmentOps<'_, impl FragmentProbe>,
) {
    if ops.antialias.lines {
        super::antialias::smooth_line(a, b, width, shading, z_offset, stipple, texture, ops);
        return;
    }
    let Some(steps) = Steps::of(a, b) else {
        return;
    };
    let walk = Walk {
        a,
        b,
        steps,
        // Clamped to the reported range first: a width of 1e30 or +Inf must not loop for
        // ever.
        w: (width.clamp(1.0, MAX_LINE_WIDTH).round() as i64).max(1),
        shading,
        z_offset,
        stipple,
        texture,
        rect: ops.rect,
    };
    match ops.fast_spans() {
        // (The fast path has no fog.)
        Some(fast) => fast.run(FastLine {
            walk,
            ops,
            order: fast.order,
        }),
        None => {
            let fog = ops.fog;
            walk.fragments(fog.as_ref(), |x, y, z, color| ops.fragment(x, y, z, color));
        }
    }
}

/// A segment's fragments as `rasterize_line` walks them, whatever writes them.
struct Walk<'v, T> {
    a: &'v WinVertex,
    b: &'v WinVertex,
    steps: Steps,
    /// The width in pixels.
    w: i64,
    shading: LineShading,
    z_offset: f64,
    stipple: Option<(LineStipple, u32)>,
    texture: T,
    /// Where fragments may land (`FragmentOps::rect`).
    rect: PixelRect,
}

impl<T: Fn(f64, Vec4) -> Vec4> Walk<'_, T> {
    /// Hands each fragment in `rect` to `emit(x, y, z, colour)`, in order from a to b.
    #[inline(always)]
    fn fragments(&self, fog: Option<&Fog>, mut emit: impl FnMut(i32, i32, f64, Vec4)) {
        let Walk {
            a,
            b,
            w,
            shading,
            z_offset,
            stipple,
            rect,
            ..
        } = *self;
        let Steps {
            x_major,
            forward,
            first,
            last,
            m0,
            m1,
            n0,
            slope,
        } = self.steps;
        // A column of w fragments centred on the line (section 3.4.2): the pixels whose
        // centres lie within w/2 of it along the minor axis.
        let half = w as f64 / 2.0;
        let (lo, hi) = if x_major {
            (rect.x0 as i64, rect.x1 as i64 - 1)
        } else {
            (rect.y0 as i64, rect.y1 as i64 - 1)
        };
        let perspective = a.inv_w != b.inv_w;
        let length = m1 - m0;
        let up_ties = x_major && slope > 0.0;
        for i in first.max(lo)..=last.min(hi) {
            if let Some((st, s0)) = stipple {
                // The counter of this fragment: steps from the segment's start at a.
                let k = if forward { i - first } else { last - i };
                if !st.produces(s0.wrapping_add(k as u32)) {
                    continue;
                }
            }
            let centre = i as f64 + 0.5;
            let t = ((centre - m0) / length).clamp(0.0, 1.0);
            // The pixel whose interval holds the minor coordinate. A coordinate exactly on
            // a pixel boundary (a line at an integer y, as integer glOrtho coordinates give)
            // is a tie the spec's open diamonds leave undecided; it goes where Mesa's
            // llvmpipe puts it (it draws a line as a one-pixel-wide parallelogram under the
            // polygon fill rule): below, except for a rising x-major line (above), and left
            // for y-major lines.
            let n = n0 + (centre - m0) * slope;
            let lowest = if up_ties {
                floor_i64(n - half + 0.5)
            } else {
                ceil_i64(n - half - 0.5)
            };
            let texture = &self.texture;
            let (z, _, color) =
                fragment_values(a, b, t, perspective, shading, z_offset, fog, texture);
            for k in 0..w {
                let n = lowest + k;
                let (x, y) = if x_major { (i, n) } else { (n, i) };
                if rect.contains(x as i32, y as i32) {
                    emit(x as i32, y as i32, z, color);
                }
            }
        }
    }
}

/// A segment's walk on the fast span path (`FastSpans::run`).
struct FastLine<'v, 'o, T, O> {
    walk: Walk<'v, T>,
    ops: &'o mut O,
    order: MemoryOrder,
}

impl<'a, P: FragmentProbe, T: Fn(f64, Vec4) -> Vec4> FastLoop
    for FastLine<'_, '_, T, FragmentOps<'a, P>>
{
    #[inline(always)]
    fn run<D: DepthCompare, const TEST: bool, const WRITE: bool, B: BlendOp>(
        self,
        func: D,
        blend: B,
    ) {
        let y0 = self.walk.rect.y0;
        if self.walk.rect.is_empty() {
            return;
        }
        let Some(mut target) = self.ops.span_target(y0) else {
            return;
        };
        let order = self.order;
        self.walk.fragments(None, |x, y, z, color| {
            let (x, up) = (x as usize, (y - y0) as usize);
            target.fill_one::<D, TEST, WRITE, B>(x, up, z, func, blend, order.apply(color));
        });
    }
}

/// `x.floor() as i64` without the libm call `f64::floor` is on baseline x86-64 (made per
/// fragment): truncation is exact wherever x is not already an integer, and saturates as
/// the cast does (NaN → 0 both ways).
#[inline(always)]
fn floor_i64(x: f64) -> i64 {
    let t = x as i64;
    if (t as f64) > x {
        t.saturating_sub(1)
    } else {
        t
    }
}

/// `x.ceil() as i64`; see `floor_i64`.
#[inline(always)]
fn ceil_i64(x: f64) -> i64 {
    let t = x as i64;
    if (t as f64) < x {
        t.saturating_add(1)
    } else {
        t
    }
}

/// The depth, the perspective-correct weight of b and the (fogged) colour of a segment's
/// fragment at the fraction `t` of the way from a to b (section 3.4.1's interpolation).
/// `perspective`: the ends' 1/w differ. `texture` textures the interpolated primary colour
/// (before the colour sum); untextured segments pass `|_, c| c`.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn fragment_values(
    a: &WinVertex,
    b: &WinVertex,
    t: f64,
    perspective: bool,
    shading: LineShading,
    z_offset: f64,
    fog: Option<&Fog>,
    texture: &impl Fn(f64, Vec4) -> Vec4,
) -> (f64, f32, Vec4) {
    let z = (a.z + (b.z - a.z) * t + z_offset).clamp(0.0, 1.0);
    let mut tf = t as f32;
    if perspective {
        // Perspective-correct weight: t·w_b / ((1−t)·w_a + t·w_b) in 1/w terms.
        let (qa, qb) = ((1.0 - tf) * a.inv_w, tf * b.inv_w);
        tf = qb / (qa + qb);
    }
    let color = match shading {
        LineShading::Flat(c) => c,
        LineShading::Smooth { secondary } => {
            let mut c = texture(t, a.color + (b.color - a.color) * tf);
            if secondary {
                c = sum_colors(c, a.secondary + (b.secondary - a.secondary) * tf);
            }
            c
        }
    };
    let color = match fog {
        Some(f) => f.apply(color, a.fog + (b.fog - a.fog) * tf),
        None => color,
    };
    (z, tf, color)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::{ColorBuffer, Framebuffer};
    use crate::state::FragmentState;

    use crate::raster::test_vertex as v;

    /// The columns of row `y` a white line a→b lights with `stipple`, on a 40 × 8 window.
    fn lit(a: WinVertex, b: WinVertex, stipple: Option<(LineStipple, u32)>, y: usize) -> String {
        let mut fb = Framebuffer {
            color: Some(ColorBuffer::owned(40, 8)),
            depth: None,
            ..Default::default()
        };
        for band in fb.bands(3) {
            let mut ops = FragmentOps::new(band, &FragmentState::default());
            rasterize_line(
                &a,
                &b,
                1.0,
                LineShading::Flat(Vec4::ONE),
                0.0,
                stipple,
                |_, c| c,
                &mut ops,
            );
        }
        let cb = fb.color.as_ref().expect("colour");
        (0..40)
            .map(|x| if cb.get(x, y)[0] == 255 { '#' } else { '.' })
            .collect()
    }

    /// Every lit pixel of a white line a→b on the 40 × 8 window, bottom row first.
    fn lit_pixels(a: WinVertex, b: WinVertex) -> Vec<(usize, usize)> {
        (0..8)
            .flat_map(|y| {
                lit(a, b, None, y)
                    .char_indices()
                    .filter(|c| c.1 == '#')
                    .map(move |(x, _)| (x, y))
                    .collect::<Vec<_>>()
            })
            .collect()
    }

    /// Slope ½ from (2.5, 1) to (10.5, 5) meets a tie at every second pixel centre; the
    /// rising line takes the upper row there, as llvmpipe does — also when the transform
    /// left its y a rounding error below the tie (it is snapped to the sub-pixel grid).
    #[test]
    fn half_slope_ties_go_up_for_a_rising_line_even_a_rounding_error_below() {
        let want = [
            (2, 1),
            (3, 1),
            (4, 2),
            (5, 2),
            (6, 3),
            (7, 3),
            (8, 4),
            (9, 4),
        ];
        let mut got = lit_pixels(v(2.5, 1.0), v(10.5, 5.0));
        got.sort_by_key(|p| p.0);
        assert_eq!(got, want);
        let mut got = lit_pixels(v(2.5, 1.0 - 1e-6), v(10.5, 5.0 - 1e-6));
        got.sort_by_key(|p| p.0);
        assert_eq!(got, want);
        // Falling: the lower row (from (2.5, 5) down to (10.5, 1)).
        let mut got = lit_pixels(v(2.5, 5.0 + 1e-6), v(10.5, 1.0 + 1e-6));
        got.sort_by_key(|p| p.0);
        let falling = [
            (2, 4),
            (3, 4),
            (4, 3),
            (5, 3),
            (6, 2),
            (7, 2),
            (8, 1),
            (9, 1),
        ];
        assert_eq!(got, falling);
    }

    #[test]
    fn the_pattern_is_read_from_bit_zero_each_bit_repeated_factor_times() {
        let st = LineStipple {
            factor: 3,
            pattern: 0b0110,
        };
        let on: Vec<bool> = (0..14).map(|s| st.produces(s)).collect();
        let expect = [0, 0, 0, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0].map(|b| b == 1);
        assert_eq!(on, expect);
        // The bit index wraps every 16 · factor.
        assert_eq!(st.produces(3), st.produces(3 + 48));
    }

    #[test]
    fn stippled_lines_count_from_their_first_vertex() {
        let dashes = LineStipple {
            factor: 1,
            pattern: 0x00FF,
        };
        // Pixel centres 2.5 … 33.5: 32 fragments, 8 on, 8 off from the left.
        let (a, b) = (v(2.2, 4.5), v(34.2, 4.5));
        assert_eq!(lit(a, b, None, 4), format!("..{}......", "#".repeat(32)));
        let forward = lit(a, b, Some((dashes, 0)), 4);
        assert_eq!(
            forward,
            format!("..{0}{1}{0}{1}......", "#".repeat(8), ".".repeat(8))
        );
        // Drawn from the right, the pattern starts at the right end.
        let backward = lit(b, a, Some((dashes, 0)), 4);
        assert_eq!(
            backward,
            format!("...{1}{0}{1}{0}.....", "#".repeat(8), ".".repeat(8))
        );
        // A segment starting at counter 4 (the middle of a strip) is shifted by four.
        let shifted = lit(a, b, Some((dashes, 4)), 4);
        assert_eq!(
            shifted,
            format!("..####{1}{0}{1}####......", "#".repeat(8), ".".repeat(8))
        );
        assert_eq!(line_fragments(&a, &b), 32);
        assert_eq!(line_fragments(&v(1.0, 1.0), &v(3.5, 9.25)), 9);
        assert_eq!(line_fragments(&a, &a), 0);
    }
}
