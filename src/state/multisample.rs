//! Multisampling state (1.3, section 3.2.1), accepted and kept: softgl's framebuffers have no
//! multisample buffers (GL_SAMPLE_BUFFERS and GL_SAMPLES are 0), so by the spec none of it
//! changes how anything is drawn — GL_MULTISAMPLE on, as it is initially, has no effect.

use crate::gl::*;
use crate::state::get::GetValue;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Multisample {
    /// GL_MULTISAMPLE (initially on), GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE,
    /// GL_SAMPLE_COVERAGE.
    pub enabled: bool,
    pub alpha_to_coverage: bool,
    pub alpha_to_one: bool,
    pub coverage: bool,
    /// glSampleCoverage: the value (clamped to [0, 1]) and the invert flag.
    pub coverage_value: f32,
    pub coverage_invert: bool,
}

impl Default for Multisample {
    fn default() -> Self {
        Multisample {
            enabled: true,
            alpha_to_coverage: false,
            alpha_to_one: false,
            coverage: false,
            coverage_value: 1.0,
            coverage_invert: false,
        }
    }
}

impl Multisample {
    /// glSampleCoverage.
    pub fn set_coverage(&mut self, value: f32, invert: bool) {
        self.coverage_value = if value.is_nan() {
            0.0
        } else {
            value.clamp(0.0, 1.0)
        };
        self.coverage_invert = invert;
    }

    /// glGet* of multisample state; None for other pnames.
    pub fn get(&self, pname: u32) -> Option<GetValue> {
        Some(match pname {
            GL_SAMPLE_BUFFERS | GL_SAMPLES => GetValue::int(0),
            GL_SAMPLE_COVERAGE_VALUE => GetValue::float(self.coverage_value as f64),
            GL_SAMPLE_COVERAGE_INVERT => GetValue::bool(self.coverage_invert),
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coverage_is_clamped_and_there_are_no_samples() {
        let mut m = Multisample::default();
        assert!(m.enabled, "GL_MULTISAMPLE is initially on");
        m.set_coverage(1.5, true);
        assert_eq!(m.get(GL_SAMPLE_COVERAGE_VALUE), Some(GetValue::float(1.0)));
        assert_eq!(m.get(GL_SAMPLE_COVERAGE_INVERT), Some(GetValue::bool(true)));
        m.set_coverage(-2.0, false);
        assert_eq!(m.coverage_value, 0.0);
        assert_eq!(m.get(GL_SAMPLES), Some(GetValue::int(0)));
        assert_eq!(m.get(GL_SAMPLE_BUFFERS), Some(GetValue::int(0)));
        assert_eq!(m.get(GL_FOG), None);
    }
}
