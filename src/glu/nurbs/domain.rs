//! The sampling grid of a region's parameter domain: the breakpoints of every map's knot
//! vector (so each cell lies in one Bézier piece of each) and, inside each interval
//! between breakpoints, the steps the position map's sampling asks for there.

use super::bspline::Spline;
use super::properties::{Properties, SamplingMatrices};
use super::sampling::steps;

/// The most grid lines along one direction.
pub const MAX_LINES: usize = 1024;

/// One direction of the grid.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// The breakpoints (interval p is [breaks[p], breaks[p + 1]]).
    pub breaks: Vec<f64>,
    /// The grid lines, first and last on the domain's ends.
    pub lines: Vec<f64>,
    /// For each cell (between lines c and c + 1), its interval.
    pub interval: Vec<usize>,
}

/// The grid along direction `d` of `position` with the other maps' breakpoints added.
pub fn axis(
    d: usize,
    position: &Spline,
    others: &[&Spline],
    props: &Properties,
    m: &SamplingMatrices,
) -> Axis {
    let (lo, hi) = position.knots[d].range();
    let mut breaks: Vec<f64> = position.breakpoints(d);
    for s in others {
        breaks.extend(s.breakpoints(d).into_iter().filter(|&b| b > lo && b < hi));
    }
    breaks.sort_by(f64::total_cmp);
    breaks.dedup();
    let other_spans: Vec<usize> = position.knots.get(1 - d).map_or(vec![0], |k| k.spans());
    let mut counts = Vec::with_capacity(breaks.len());
    for p in 0..breaks.len() - 1 {
        let (a, b) = (breaks[p], breaks[p + 1]);
        let l = position.knots[d].span_at(0.5 * (a + b));
        let (sa, sb) = (position.knots[d].t[l], position.knots[d].t[l + 1]);
        // The most steps any piece of this span needs, shared out by length.
        let n_span = other_spans
            .iter()
            .map(|&o| {
                let piece = if d == 0 {
                    position.piece(l, o)
                } else {
                    position.piece(o, l)
                };
                steps(&piece, d, props, m)
            })
            .max()
            .unwrap_or(1);
        counts.push(((n_span as f64 * (b - a) / (sb - sa)).ceil() as usize).max(1));
    }
    // Many pieces each sampled finely would make a grid too large to draw: scaled down.
    let total: usize = counts.iter().sum();
    if total > MAX_LINES {
        for n in &mut counts {
            *n = (*n * MAX_LINES / total).max(1);
        }
    }
    let mut lines = vec![lo];
    let mut interval = Vec::new();
    for (p, &n) in counts.iter().enumerate() {
        let (a, b) = (breaks[p], breaks[p + 1]);
        for s in 1..=n {
            lines.push(if s == n {
                b
            } else {
                a + (b - a) * s as f64 / n as f64
            });
            interval.push(p);
        }
    }
    Axis {
        breaks,
        lines,
        interval,
    }
}

impl Axis {
    /// The cells (by index) whose closed extent meets [lo, hi].
    pub fn cells_meeting(&self, lo: f64, hi: f64) -> std::ops::Range<usize> {
        let first = self.lines.partition_point(|&x| x < lo).saturating_sub(1);
        let last = self
            .lines
            .partition_point(|&x| x <= hi)
            .min(self.lines.len() - 1);
        first..last.max(first)
    }

    /// The smallest cell size.
    pub fn min_step(&self) -> f64 {
        self.lines
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min)
    }
}
