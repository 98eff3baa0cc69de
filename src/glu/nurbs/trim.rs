//! Trimming loops: the curves of one gluBeginTrim/gluEndTrim (NURBS and piecewise-linear,
//! end to end) as one closed polyline in the (u, v) domain, and the region they keep: the
//! points of positive winding number (the region to the left of every loop). So clockwise
//! loops with no counter-clockwise loop around them keep nothing, as Mesa's GLU draws it.

use super::bspline::Spline;
use super::knots::NurbsError;

pub type Uv = [f64; 2];

/// Two curves of a loop join when their ends are this close (relative to the domain).
const JOIN_TOLERANCE: f64 = 1e-5;

/// One curve of a trimming loop.
#[derive(Clone, Debug, PartialEq)]
pub enum TrimCurve {
    /// GLU_MAP1_TRIM_2 or _3 NURBS (homogeneous when dim is 3).
    Nurbs(Spline),
    /// gluPwlCurve's points, already divided through.
    Pwl(Vec<Uv>),
}

fn project(p: &[f64]) -> Uv {
    if p.len() == 3 && p[2] != 0.0 {
        [p[0] / p[2], p[1] / p[2]]
    } else {
        [p[0], p[1]]
    }
}

impl TrimCurve {
    /// Its points in order, NURBS sampled with about `h` between samples.
    fn sample(&self, h: f64) -> Vec<Uv> {
        let spline = match self {
            TrimCurve::Pwl(p) => return p.clone(),
            TrimCurve::Nurbs(s) => s,
        };
        let mut out = Vec::new();
        for &l in &spline.knots[0].spans() {
            let piece = spline.piece(l, 0);
            let k = piece.orders[0];
            let ctrl: Vec<Uv> = (0..k)
                .map(|i| project(&piece.point(i, 0)[..piece.dim]))
                .collect();
            let edge = ctrl
                .windows(2)
                .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
                .fold(0.0, f64::max);
            let n = if k < 2 {
                1
            } else {
                (((k - 1) as f64 * edge / h).ceil() as usize)
                    .clamp(k.min(8) - 1, 256)
                    .max(1)
            };
            let [a, b] = piece.rect[0];
            let first = if out.is_empty() { 0 } else { 1 };
            for s in first..=n {
                let u = a + (b - a) * s as f64 / n as f64;
                let (p, _, _) = piece.eval(if s == n { b } else { u }, 0.0);
                out.push(project(&p[..piece.dim]));
            }
        }
        out
    }
}

fn close(a: Uv, b: Uv, scale: f64) -> bool {
    (a[0] - b[0]).abs() <= JOIN_TOLERANCE * scale && (a[1] - b[1]).abs() <= JOIN_TOLERANCE * scale
}

/// The closed polyline of a loop (first point not repeated at the end); Err(unconnected
/// trimming curves) when a curve does not start where the previous one ended or the loop
/// does not close. `scale` is the domain's size, `h` the sampling distance.
pub fn polyline(curves: &[TrimCurve], scale: f64, h: f64) -> Result<Vec<Uv>, NurbsError> {
    let mut out: Vec<Uv> = Vec::new();
    for c in curves {
        let pts = c.sample(h);
        let Some(&first) = pts.first() else {
            continue;
        };
        match out.last() {
            Some(&last) if !close(last, first, scale) => return Err(NurbsError(31)),
            Some(_) => out.extend_from_slice(&pts[1..]),
            None => out.extend_from_slice(&pts),
        }
    }
    match (out.first(), out.last()) {
        (Some(&a), Some(&b)) if out.len() > 1 => {
            if !close(a, b, scale) {
                return Err(NurbsError(31));
            }
            out.pop();
        }
        _ => return Err(NurbsError(31)),
    }
    Ok(out)
}

/// Twice the signed area of a closed polyline (positive: counter-clockwise).
pub fn twice_area(p: &[Uv]) -> f64 {
    (0..p.len())
        .map(|i| {
            let (a, b) = (p[i], p[(i + 1) % p.len()]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum()
}

/// The winding number of the loops about `q`.
pub fn winding(loops: &[Vec<Uv>], q: Uv) -> i64 {
    let mut w = 0;
    for l in loops {
        for i in 0..l.len() {
            let (a, b) = (l[i], l[(i + 1) % l.len()]);
            let side = (b[0] - a[0]) * (q[1] - a[1]) - (q[0] - a[0]) * (b[1] - a[1]);
            if a[1] <= q[1] && b[1] > q[1] && side > 0.0 {
                w += 1;
            } else if a[1] > q[1] && b[1] <= q[1] && side < 0.0 {
                w -= 1;
            }
        }
    }
    w
}

/// The domain's edge as a counter-clockwise loop (the outline of an untrimmed surface).
pub fn domain_loop(domain: [[f64; 2]; 2]) -> Vec<Uv> {
    let ([u0, u1], [v0, v1]) = (domain[0], domain[1]);
    vec![[u0, v0], [u1, v0], [u1, v1], [u0, v1]]
}

/// The part of a closed polygon inside [u0, u1] × [v0, v1] (Sutherland–Hodgman: one
/// half-plane at a time; inside the rectangle its winding numbers are the polygon's).
pub fn clip_to_rect(poly: &[Uv], rect: [[f64; 2]; 2]) -> Vec<Uv> {
    let mut out = poly.to_vec();
    for (axis, bound, keep_above) in [
        (0, rect[0][0], true),
        (0, rect[0][1], false),
        (1, rect[1][0], true),
        (1, rect[1][1], false),
    ] {
        let inside = |p: Uv| {
            if keep_above {
                p[axis] >= bound
            } else {
                p[axis] <= bound
            }
        };
        let input = std::mem::take(&mut out);
        for i in 0..input.len() {
            let (a, b) = (input[i], input[(i + 1) % input.len()]);
            match (inside(a), inside(b)) {
                (true, true) => out.push(b),
                (true, false) => out.push(cut(a, b, axis, bound)),
                (false, true) => {
                    out.push(cut(a, b, axis, bound));
                    out.push(b);
                }
                (false, false) => {}
            }
        }
    }
    out.dedup();
    if out.len() > 1 && out.first() == out.last() {
        out.pop();
    }
    out
}

fn cut(a: Uv, b: Uv, axis: usize, bound: f64) -> Uv {
    let t = (bound - a[axis]) / (b[axis] - a[axis]);
    let mut p = [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];
    p[axis] = bound;
    p
}
