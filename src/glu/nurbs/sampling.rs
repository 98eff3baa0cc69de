//! How many steps a Bézier piece is cut into along one direction, by the sampling method:
//! a bound of the piece's speed (path length) or of its deviation from its chords
//! (parametric error) from the control points, in pixels or object units, or a fixed
//! number of steps per unit of parameter.

use super::bspline::Piece;
use super::properties::{Properties, SamplingMatrices, SamplingMethod};

/// The most steps per piece and direction (a tiny tolerance must not make millions).
pub const MAX_STEPS: usize = 256;
/// Steps when the control points cannot be measured (some behind the eye).
const UNMEASURABLE_STEPS: usize = 16;

fn dist(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// Steps along direction `d` (0: u, 1: v) of a position piece.
pub fn steps(piece: &Piece, d: usize, props: &Properties, m: &SamplingMatrices) -> usize {
    let k = piece.orders[d];
    let length = piece.rect[d][1] - piece.rect[d][0];
    if props.method == SamplingMethod::DomainDistance {
        let rate = if d == 0 { props.u_step } else { props.v_step };
        return clamp((rate * length).ceil());
    }
    if k < 2 {
        return 1;
    }
    let in_window = matches!(
        props.method,
        SamplingMethod::PathLength | SamplingMethod::ParametricError
    );
    let measure = |i: usize, j: usize| -> Option<Vec<f64>> {
        let mut p = piece.point(i, j);
        if piece.dim == 3 {
            p[3] = 1.0;
        }
        if in_window {
            return m.window(p).map(|w| w.to_vec());
        }
        (p[3] > 0.0).then(|| vec![p[0] / p[3], p[1] / p[3], p[2] / p[3]])
    };
    let lines = piece.orders[1 - d];
    let mut worst: f64 = 0.0;
    for line in 0..lines {
        let at = |s: usize| if d == 0 { (s, line) } else { (line, s) };
        let pts: Option<Vec<Vec<f64>>> = (0..k)
            .map(|s| {
                let (i, j) = at(s);
                measure(i, j)
            })
            .collect();
        let Some(pts) = pts else {
            return UNMEASURABLE_STEPS;
        };
        let degree = (k - 1) as f64;
        let need = match props.method {
            SamplingMethod::PathLength | SamplingMethod::ObjectPathLength => {
                // The speed is at most degree × the longest control-polygon edge.
                let edge = pts
                    .windows(2)
                    .map(|w| dist(&w[0], &w[1]))
                    .fold(0.0, f64::max);
                degree * edge / props.sampling_tolerance
            }
            _ => {
                // Chord error ≤ degree (degree − 1) / 8 · max second difference / n².
                let second = pts
                    .windows(3)
                    .map(|w| {
                        let s: Vec<f64> = (0..w[0].len())
                            .map(|c| w[0][c] - 2.0 * w[1][c] + w[2][c])
                            .collect();
                        s.iter().map(|x| x * x).sum::<f64>().sqrt()
                    })
                    .fold(0.0, f64::max);
                (degree * (degree - 1.0) / 8.0 * second / props.parametric_tolerance).sqrt()
            }
        };
        worst = worst.max(need);
    }
    clamp(worst.ceil())
}

fn clamp(n: f64) -> usize {
    if !(n >= 1.0) {
        return 1;
    }
    (n.min(MAX_STEPS as f64)) as usize
}
