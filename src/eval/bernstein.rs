//! Evaluating a map (section 5.1): p(u) = Σ B_i^n(u) R_i with the Bernstein polynomials
//! B_i^n(u) = C(n, i) u^i (1 − u)^(n−i), by de Casteljau's repeated interpolation (the
//! same polynomial, numerically stable), in f64. Surfaces evaluate each row along v, then
//! the column of row values along u; the partial derivatives are those of the same
//! polynomials, for GL_AUTO_NORMAL.

use super::state::{Map, MAX_EVAL_ORDER};

/// A control point or value, padded to four components.
pub type Point = [f64; 4];

const ZERO: Point = [0.0; 4];

fn lerp(a: Point, b: Point, t: f64) -> Point {
    std::array::from_fn(|c| a[c] + (b[c] - a[c]) * t)
}

/// The value at t ∈ [0, 1] of the Bézier curve of the `order` control points `point(i)`,
/// and its derivative with respect to t. Orders above MAX_EVAL_ORDER are cut there
/// (glMap refuses them).
pub fn curve(order: usize, point: impl Fn(usize) -> Point, t: f64) -> (Point, Point) {
    let n = order.min(MAX_EVAL_ORDER);
    if n == 0 {
        return (ZERO, ZERO);
    }
    let mut work = [ZERO; MAX_EVAL_ORDER];
    for (i, w) in work.iter_mut().enumerate().take(n) {
        *w = point(i);
    }
    if n == 1 {
        return (work[0], ZERO);
    }
    // Reduce to the two points of level n − 2: the value lies between them, and the
    // derivative is (n − 1) times their difference.
    for level in 1..n - 1 {
        for i in 0..n - level {
            work[i] = lerp(work[i], work[i + 1], t);
        }
    }
    let (a, b) = (work[0], work[1]);
    let degree = (n - 1) as f64;
    (
        lerp(a, b, t),
        std::array::from_fn(|c| degree * (b[c] - a[c])),
    )
}

/// The value of a two-dimensional patch at (u, v) ∈ [0, 1]², with ∂/∂u and ∂/∂v.
/// `point(i, j)` is control point R_ij, i along u.
pub fn surface(
    orders: [usize; 2],
    point: impl Fn(usize, usize) -> Point,
    u: f64,
    v: f64,
) -> (Point, Point, Point) {
    let rows = orders[0].min(MAX_EVAL_ORDER);
    let mut along_v = [ZERO; MAX_EVAL_ORDER];
    let mut along_v_dv = [ZERO; MAX_EVAL_ORDER];
    for i in 0..rows {
        let (q, dq) = curve(orders[1], |j| point(i, j), v);
        along_v[i] = q;
        along_v_dv[i] = dq;
    }
    let (value, du) = curve(rows, |i| along_v[i], u);
    let (dv, _) = curve(rows, |i| along_v_dv[i], u);
    (value, du, dv)
}

impl Map {
    /// Control point (i, j), padded with zeros.
    fn point(&self, i: usize, j: usize) -> Point {
        let k = self.kind.components();
        let start = (i * self.orders[1] + j) * k;
        let mut p = ZERO;
        p[..k].copy_from_slice(&self.points[start..start + k]);
        p
    }

    /// The domain parameter `x` of dimension `d` taken to [0, 1]: (x − x1)/(x2 − x1).
    fn normalized(&self, d: usize, x: f64) -> f64 {
        let [a, b] = self.domains[d];
        (x - a) / (b - a)
    }

    /// A one-dimensional map's value at u.
    pub fn eval1(&self, u: f64) -> Point {
        curve(self.orders[0], |i| self.point(i, 0), self.normalized(0, u)).0
    }

    /// A two-dimensional map's value at (u, v) and its partials with respect to the
    /// normalized parameters (as Mesa; the direction of their cross product is the same
    /// as for the domain's own parameters whenever both domains increase).
    pub fn eval2(&self, u: f64, v: f64) -> (Point, Point, Point) {
        let (u, v) = (self.normalized(0, u), self.normalized(1, v));
        surface(self.orders, |i, j| self.point(i, j), u, v)
    }
}
