//! Knot vectors: GLU's checks (each failure is one GLU_NURBS_ERRORn) and the spans of the
//! valid parameter range.

/// GLU's largest order (degree + 1) of a NURBS.
pub const MAX_ORDER: usize = 24;

/// A NURBS error number n, reported as GLU_NURBS_ERROR1 + n − 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NurbsError(pub u32);

impl NurbsError {
    pub const ORDER: NurbsError = NurbsError(1);
    pub const TOO_FEW_KNOTS: NurbsError = NurbsError(2);
    pub const EMPTY_RANGE: NurbsError = NurbsError(3);
    pub const DECREASING: NurbsError = NurbsError(4);
    pub const MULTIPLICITY: NurbsError = NurbsError(5);
    pub const KNOT: NurbsError = NurbsError(32);
    pub const NEGATIVE_COUNT: NurbsError = NurbsError(33);
    pub const NEGATIVE_STRIDE: NurbsError = NurbsError(34);
    pub const TYPE: NurbsError = NurbsError(35);
    pub const NULL_POINTER: NurbsError = NurbsError(36);

    /// The GLU error code (GLU_NURBS_ERROR1 = 100251 …).
    pub fn code(self) -> u32 {
        crate::gl::GLU_NURBS_ERROR1 + self.0 - 1
    }
}

/// The shape of a NURBS in one parameter direction, checked before its data is read:
/// the number of control points it has.
pub fn control_count(knot_count: i32, order: i32, stride: i32) -> Result<usize, NurbsError> {
    if knot_count < 0 {
        return Err(NurbsError::NEGATIVE_COUNT);
    }
    if order < 1 || order as usize > MAX_ORDER {
        return Err(NurbsError::ORDER);
    }
    if stride < 0 {
        return Err(NurbsError::NEGATIVE_STRIDE);
    }
    if knot_count < 2 * order {
        return Err(NurbsError::TOO_FEW_KNOTS);
    }
    Ok((knot_count - order) as usize)
}

/// A checked knot vector of a B-spline of `order` (non-decreasing, no knot repeated more
/// than `order` times, a non-empty valid range [t[order−1], t[count]]).
#[derive(Clone, Debug, PartialEq)]
pub struct Knots {
    pub t: Vec<f64>,
    pub order: usize,
}

impl Knots {
    pub fn new(t: Vec<f64>, order: usize) -> Result<Knots, NurbsError> {
        if !(1..=MAX_ORDER).contains(&order) {
            return Err(NurbsError::ORDER);
        }
        if t.len() < 2 * order {
            return Err(NurbsError::TOO_FEW_KNOTS);
        }
        if t.iter().any(|k| !k.is_finite()) {
            return Err(NurbsError::KNOT);
        }
        let k = Knots { t, order };
        let (a, b) = k.range();
        if !(a < b) {
            return Err(NurbsError::EMPTY_RANGE);
        }
        if k.t.windows(2).any(|w| w[1] < w[0]) {
            return Err(NurbsError::DECREASING);
        }
        let mut run = 1;
        for w in k.t.windows(2) {
            run = if w[1] == w[0] { run + 1 } else { 1 };
            if run > order {
                return Err(NurbsError::MULTIPLICITY);
            }
        }
        Ok(k)
    }

    /// The number of control points.
    pub fn count(&self) -> usize {
        self.t.len() - self.order
    }

    /// The valid parameter range.
    pub fn range(&self) -> (f64, f64) {
        (self.t[self.order - 1], self.t[self.t.len() - self.order])
    }

    /// The non-empty spans [t_l, t_l+1] of the valid range, by index l.
    pub fn spans(&self) -> Vec<usize> {
        (self.order - 1..self.count())
            .filter(|&l| self.t[l] < self.t[l + 1])
            .collect()
    }

    /// The span holding `u` (clamped to the valid range; at a knot, the span after it).
    pub fn span_at(&self, u: f64) -> usize {
        let spans = self.spans();
        let i = spans.partition_point(|&l| self.t[l + 1] <= u);
        spans[i.min(spans.len() - 1)]
    }
}
