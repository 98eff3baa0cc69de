//! Point parameters (1.4, section 3.3): the derived point size of a point at eye distance d,
//! clamp(size · √(1 / (a + b·d + c·d²)), min, max).

use crate::error::{GlError, GlResult};
use crate::gl::*;
use crate::state::get::GetValue;
use crate::state::MAX_POINT_SIZE;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointParams {
    pub size_min: f32,
    pub size_max: f32,
    /// GL_POINT_FADE_THRESHOLD_SIZE: applies with multisampling only (section 3.3), which
    /// softgl does not have: kept and reported.
    pub fade_threshold: f32,
    /// GL_POINT_DISTANCE_ATTENUATION: a, b, c.
    pub attenuation: [f32; 3],
}

impl Default for PointParams {
    fn default() -> Self {
        PointParams {
            size_min: 0.0,
            size_max: MAX_POINT_SIZE,
            fade_threshold: 1.0,
            attenuation: [1.0, 0.0, 0.0],
        }
    }
}

impl PointParams {
    /// Whether the derived size of every point is the point size (then draws skip it).
    pub fn is_identity(&self) -> bool {
        self.attenuation == [1.0, 0.0, 0.0]
            && self.size_min <= 1.0
            && self.size_max >= MAX_POINT_SIZE
    }

    /// The derived size of a point of size `size` at eye distance `d`.
    pub fn derived_size(&self, size: f32, d: f32) -> f32 {
        let [a, b, c] = self.attenuation;
        let s = size * (1.0 / (a + b * d + c * d * d)).sqrt();
        // NaN (a zero or negative denominator) keeps the point size, clamped.
        let s = if s.is_nan() { size } else { s };
        s.max(self.size_min).min(self.size_max)
    }

    /// glPointParameter{f,i}[v]; `scalar`: the non-vector form (no attenuation through it).
    pub fn set(&mut self, pname: u32, v: &[f32], scalar: bool) -> GlResult {
        let first = v.first().copied().unwrap_or(0.0);
        let non_negative = |name: &str| {
            if first < 0.0 || first.is_nan() {
                Err(GlError::invalid_value(format!(
                    "glPointParameter({name}, {first}): must not be negative"
                )))
            } else {
                Ok(first)
            }
        };
        match pname {
            GL_POINT_SIZE_MIN => self.size_min = non_negative("GL_POINT_SIZE_MIN")?,
            GL_POINT_SIZE_MAX => self.size_max = non_negative("GL_POINT_SIZE_MAX")?,
            GL_POINT_FADE_THRESHOLD_SIZE => {
                self.fade_threshold = non_negative("GL_POINT_FADE_THRESHOLD_SIZE")?
            }
            GL_POINT_DISTANCE_ATTENUATION if !scalar && v.len() >= 3 => {
                self.attenuation = [v[0], v[1], v[2]]
            }
            _ => return Err(GlError::bad_enum("point parameter", pname)),
        }
        Ok(())
    }

    /// glGet of the point parameters; None for other pnames.
    pub fn get(&self, pname: u32) -> Option<GetValue> {
        Some(match pname {
            GL_POINT_SIZE_MIN => GetValue::float(self.size_min as f64),
            GL_POINT_SIZE_MAX => GetValue::float(self.size_max as f64),
            GL_POINT_FADE_THRESHOLD_SIZE => GetValue::float(self.fade_threshold as f64),
            GL_POINT_DISTANCE_ATTENUATION => GetValue::floats(&self.attenuation),
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derived_size_attenuates_and_clamps() {
        let p = PointParams {
            attenuation: [0.0, 0.0, 1.0],
            size_min: 2.0,
            size_max: 20.0,
            ..Default::default()
        };
        assert_eq!(p.derived_size(40.0, 4.0), 10.0, "40 · √(1/16)");
        assert_eq!(p.derived_size(40.0, 1.0), 20.0, "clamped to the maximum");
        assert_eq!(p.derived_size(40.0, 100.0), 2.0, "clamped to the minimum");
        assert!(PointParams::default().is_identity());
        assert!(!p.is_identity());
    }
}
