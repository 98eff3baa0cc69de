//! B-splines to Bézier pieces: the blossom of one span by de Boor's algorithm, and from it
//! each span's Bézier control points (knot insertion up to full multiplicity at both ends
//! of the span, done directly: Bézier point i of [a, b] is the blossom at a^(k−1−i) b^i).
//! The pieces are then evaluated as GL evaluates a glMap (crate::eval::bernstein).

use super::knots::Knots;

/// The blossom of the span [t_l, t_l+1] at the k − 1 arguments `args` (k the order):
/// de Boor's triangle over the k control points `point(l − k + 1 ..= l)`, level r taking
/// argument r. With every argument u it is the curve's value at u.
pub fn blossom(
    knots: &Knots,
    l: usize,
    point: &impl Fn(usize) -> Vec<f64>,
    args: &[f64],
) -> Vec<f64> {
    let k = knots.order;
    let t = &knots.t;
    let mut d: Vec<Vec<f64>> = (0..k).map(|j| point(l + 1 + j - k)).collect();
    for r in 1..k {
        let x = args[r - 1];
        // Downwards, so d[j − 1] is still of level r − 1.
        for j in (r..k).rev() {
            let i = l + 1 + j - k;
            let denom = t[i + k - r] - t[i];
            let alpha = if denom > 0.0 { (x - t[i]) / denom } else { 0.0 };
            let (lo, hi) = d.split_at_mut(j);
            for (h, &p) in hi[0].iter_mut().zip(&lo[j - 1]) {
                *h = (1.0 - alpha) * p + alpha * *h;
            }
        }
    }
    d.pop().unwrap_or_default()
}

/// The value at u of the B-spline with control points `point(i)` (de Boor).
pub fn de_boor(knots: &Knots, point: &impl Fn(usize) -> Vec<f64>, u: f64) -> Vec<f64> {
    let l = knots.span_at(u);
    blossom(knots, l, point, &vec![u; knots.order - 1])
}

/// The Bézier control points of span l: k points of the same dimension.
pub fn bezier_of_span(
    knots: &Knots,
    l: usize,
    point: &impl Fn(usize) -> Vec<f64>,
) -> Vec<Vec<f64>> {
    let k = knots.order;
    let (a, b) = (knots.t[l], knots.t[l + 1]);
    (0..k)
        .map(|i| {
            let args: Vec<f64> = (0..k - 1)
                .map(|r| if r < k - 1 - i { a } else { b })
                .collect();
            blossom(knots, l, point, &args)
        })
        .collect()
}

/// A NURBS curve or surface as given: knots per direction (one for a curve) and control
/// points (i along u, then j along v), `dim` floats each.
#[derive(Clone, Debug, PartialEq)]
pub struct Spline {
    pub knots: Vec<Knots>,
    pub dim: usize,
    pub points: Vec<f64>,
}

/// One Bézier piece: its parameter rectangle (v unused for curves), orders and control
/// points in glMap's layout, (i · orders[1] + j) · dim.
#[derive(Clone, Debug, PartialEq)]
pub struct Piece {
    pub rect: [[f64; 2]; 2],
    pub orders: [usize; 2],
    pub dim: usize,
    pub points: Vec<f64>,
}

impl Spline {
    fn count(&self, d: usize) -> usize {
        self.knots.get(d).map_or(1, Knots::count)
    }

    fn point(&self, i: usize, j: usize) -> Vec<f64> {
        let start = (i * self.count(1) + j) * self.dim;
        self.points[start..start + self.dim].to_vec()
    }

    /// The Bézier piece of span `lu` (and `lv` for a surface).
    pub fn piece(&self, lu: usize, lv: usize) -> Piece {
        let ku = &self.knots[0];
        let rect_u = [ku.t[lu], ku.t[lu + 1]];
        let Some(kv) = self.knots.get(1) else {
            let pts = bezier_of_span(ku, lu, &|i| self.point(i, 0));
            return Piece {
                rect: [rect_u, [0.0, 1.0]],
                orders: [ku.order, 1],
                dim: self.dim,
                points: pts.concat(),
            };
        };
        // Along v for the k_u control rows span lu uses, then along u for each column.
        let first = lu + 1 - ku.order;
        let rows: Vec<Vec<Vec<f64>>> = (first..=lu)
            .map(|i| bezier_of_span(kv, lv, &|j| self.point(i, j)))
            .collect();
        let mut points = vec![0.0; ku.order * kv.order * self.dim];
        (0..kv.order).for_each(|j| {
            let column = bezier_of_span(ku, lu, &|i| rows[i - first][j].clone());
            for (i, p) in column.iter().enumerate() {
                let at = (i * kv.order + j) * self.dim;
                points[at..at + self.dim].copy_from_slice(p);
            }
        });
        Piece {
            rect: [rect_u, [kv.t[lv], kv.t[lv + 1]]],
            orders: [ku.order, kv.order],
            dim: self.dim,
            points,
        }
    }

    /// The piece holding parameter (u, v).
    pub fn piece_at(&self, u: f64, v: f64) -> Piece {
        let lu = self.knots[0].span_at(u);
        let lv = self.knots.get(1).map_or(0, |k| k.span_at(v));
        self.piece(lu, lv)
    }

    /// The span ends along direction d within the valid range.
    pub fn breakpoints(&self, d: usize) -> Vec<f64> {
        let k = &self.knots[d];
        let mut b: Vec<f64> = k.spans().iter().map(|&l| k.t[l]).collect();
        b.push(k.range().1);
        b
    }
}

impl Piece {
    /// Control point (i, j), padded to four components.
    pub fn point(&self, i: usize, j: usize) -> [f64; 4] {
        let at = (i * self.orders[1] + j) * self.dim;
        let mut p = [0.0; 4];
        p[..self.dim].copy_from_slice(&self.points[at..at + self.dim]);
        p
    }

    /// The value at (u, v) with ∂/∂u and ∂/∂v (with respect to the piece's normalized
    /// parameters, as GL's evaluators), by de Casteljau.
    pub fn eval(&self, u: f64, v: f64) -> ([f64; 4], [f64; 4], [f64; 4]) {
        let s = (u - self.rect[0][0]) / (self.rect[0][1] - self.rect[0][0]);
        if self.orders[1] == 1 {
            let (p, d) = crate::eval::bernstein::curve(self.orders[0], |i| self.point(i, 0), s);
            return (p, d, [0.0; 4]);
        }
        let t = (v - self.rect[1][0]) / (self.rect[1][1] - self.rect[1][0]);
        crate::eval::bernstein::surface(self.orders, |i, j| self.point(i, j), s, t)
    }
}
