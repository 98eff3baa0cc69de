//! Matrix stacks (section 2.11.2): kept in f64 so that products of many small transforms, and
//! the huge/tiny scales users throw at them, lose nothing before the pipeline picks its precision.

use glam::{DMat4, DVec3};

use crate::error::{ErrorKind, GlError, GlResult};

/// Stack depths: Mesa's (GL requires at least 32 modelview, 2 projection, 2 texture entries;
/// course code that pushes the projection more than once needs more than 2).
pub const MODELVIEW_STACK_DEPTH: usize = 32;
pub const PROJECTION_STACK_DEPTH: usize = 32;
pub const TEXTURE_STACK_DEPTH: usize = 10;

#[derive(Clone, Debug)]
pub struct MatrixStack {
    entries: Vec<DMat4>,
    max_depth: usize,
}

impl MatrixStack {
    pub fn new(max_depth: usize) -> Self {
        MatrixStack {
            entries: vec![DMat4::IDENTITY],
            max_depth,
        }
    }

    pub fn top(&self) -> &DMat4 {
        self.entries.last().expect("a matrix stack is never empty")
    }

    pub fn top_mut(&mut self) -> &mut DMat4 {
        self.entries
            .last_mut()
            .expect("a matrix stack is never empty")
    }

    pub fn depth(&self) -> usize {
        self.entries.len()
    }

    pub fn max_depth(&self) -> usize {
        self.max_depth
    }

    pub fn push(&mut self) -> GlResult {
        if self.entries.len() >= self.max_depth {
            return Err(GlError::new(
                ErrorKind::StackOverflow,
                format!(
                    "glPushMatrix: the stack already holds its maximum of {}",
                    self.max_depth
                ),
            ));
        }
        let top = *self.top();
        self.entries.push(top);
        Ok(())
    }

    pub fn pop(&mut self) -> GlResult {
        if self.entries.len() <= 1 {
            return Err(GlError::new(
                ErrorKind::StackUnderflow,
                "glPopMatrix: the stack holds only one matrix",
            ));
        }
        self.entries.pop();
        Ok(())
    }

    pub fn load(&mut self, m: DMat4) {
        *self.top_mut() = m;
    }

    /// C = C · M, as every GL matrix command does.
    pub fn multiply(&mut self, m: DMat4) {
        let top = self.top_mut();
        *top *= m;
    }
}

/// glRotate's matrix: angle in degrees about (x, y, z), which is normalised; a zero axis
/// gives the identity (GL leaves this case undefined; Mesa does the same).
pub fn rotation(angle_degrees: f64, axis: DVec3) -> DMat4 {
    let len = axis.length();
    if !(len > 0.0) || !len.is_finite() {
        return DMat4::IDENTITY;
    }
    DMat4::from_axis_angle(axis / len, angle_degrees.to_radians())
}

/// glFrustum's matrix; GL_INVALID_VALUE for near/far ≤ 0 or equal left/right etc.
#[rustfmt::skip]
pub fn frustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult<DMat4> {
    if n <= 0.0 || f <= 0.0 || l == r || b == t || n == f {
        return Err(GlError::invalid_value(format!(
            "glFrustum({l}, {r}, {b}, {t}, {n}, {f}): near and far must be > 0 and no pair equal"
        )));
    }
    Ok(DMat4::from_cols_array(&[
        2.0 * n / (r - l), 0.0, 0.0, 0.0,
        0.0, 2.0 * n / (t - b), 0.0, 0.0,
        (r + l) / (r - l), (t + b) / (t - b), -(f + n) / (f - n), -1.0,
        0.0, 0.0, -2.0 * f * n / (f - n), 0.0,
    ]))
}

/// glOrtho's matrix; GL_INVALID_VALUE when a pair of planes coincide.
#[rustfmt::skip]
pub fn ortho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult<DMat4> {
    if l == r || b == t || n == f {
        return Err(GlError::invalid_value(format!(
            "glOrtho({l}, {r}, {b}, {t}, {n}, {f}): left/right, bottom/top and near/far must differ"
        )));
    }
    Ok(DMat4::from_cols_array(&[
        2.0 / (r - l), 0.0, 0.0, 0.0,
        0.0, 2.0 / (t - b), 0.0, 0.0,
        0.0, 0.0, -2.0 / (f - n), 0.0,
        -(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n), 1.0,
    ]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec4;

    #[test]
    fn push_pop_limits() {
        let mut s = MatrixStack::new(2);
        assert!(s.pop().is_err());
        s.push().unwrap();
        assert_eq!(s.push().unwrap_err().kind, ErrorKind::StackOverflow);
        s.multiply(DMat4::from_scale(DVec3::splat(2.0)));
        s.pop().unwrap();
        assert_eq!(*s.top(), DMat4::IDENTITY);
    }

    #[test]
    fn frustum_maps_near_and_far() {
        let m = frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
        let near = m * DVec4::new(1.0, 1.0, -1.0, 1.0);
        let far = m * DVec4::new(10.0, 10.0, -10.0, 1.0);
        assert!((near.z / near.w + 1.0).abs() < 1e-12 && (near.x / near.w - 1.0).abs() < 1e-12);
        assert!((far.z / far.w - 1.0).abs() < 1e-12);
        assert!(frustum(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0).is_err());
    }

    #[test]
    fn ortho_and_rotation() {
        let m = ortho(0.0, 4.0, 0.0, 2.0, -1.0, 1.0).unwrap();
        let p = m * DVec4::new(4.0, 2.0, -1.0, 1.0);
        // Near = −1 is the plane z_eye = +1, which maps to NDC z = −1; z_eye = −1 is far (+1).
        assert!((p - DVec4::new(1.0, 1.0, 1.0, 1.0)).length() < 1e-12);
        let r = rotation(90.0, DVec3::new(0.0, 0.0, 2.0));
        let x = r * DVec4::new(1.0, 0.0, 0.0, 1.0);
        assert!((x - DVec4::new(0.0, 1.0, 0.0, 1.0)).length() < 1e-12);
        assert_eq!(rotation(30.0, DVec3::ZERO), DMat4::IDENTITY);
    }
}
