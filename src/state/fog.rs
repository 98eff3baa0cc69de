//! Fog (section 3.10): after texturing and the colour sum, each fragment's colour is blended
//! towards the fog colour by a factor of its distance from the eye.

use glam::Vec4;

use crate::error::{GlError, GlResult};
use crate::gl::*;

crate::gl_enum::gl_enum!(
    /// GL_FOG_MODE: how the fog factor falls off with distance.
    FogMode, "fog mode" {
        Linear = GL_LINEAR,
        Exp = GL_EXP,
        Exp2 = GL_EXP2,
    }
);

crate::gl_enum::gl_enum!(
    /// GL_FOG_COORDINATE_SOURCE (1.4): where a fragment's fog coordinate comes from.
    FogSource, "fog coordinate source" {
        FogCoordinate = GL_FOG_COORDINATE,
        FragmentDepth = GL_FRAGMENT_DEPTH,
    }
);

/// Fog state (table 6.10); `enabled` is GL_FOG.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fog {
    pub enabled: bool,
    pub mode: FogMode,
    pub density: f32,
    pub start: f32,
    pub end: f32,
    pub color: Vec4,
    pub index: f32,
    /// GL_FRAGMENT_DEPTH: the eye distance; GL_FOG_COORDINATE: the vertices' fog coordinates.
    pub source: FogSource,
}

impl Default for Fog {
    fn default() -> Self {
        Fog {
            enabled: false,
            mode: FogMode::Exp,
            density: 1.0,
            start: 0.0,
            end: 1.0,
            color: Vec4::ZERO,
            index: 0.0,
            source: FogSource::FragmentDepth,
        }
    }
}

/// A glFog parameter with its value(s), decoded at the C boundary.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FogParam {
    Mode(u32),
    Density(f32),
    Start(f32),
    End(f32),
    Index(f32),
    Color(Vec4),
    Source(u32),
}

impl Fog {
    /// glFog: GL_INVALID_ENUM for a bad mode, GL_INVALID_VALUE for a negative density.
    pub fn set(&mut self, p: FogParam) -> GlResult {
        match p {
            FogParam::Mode(m) => self.mode = FogMode::from_gl(m)?,
            FogParam::Density(d) => {
                if !(d >= 0.0) {
                    return Err(GlError::invalid_value(format!(
                        "glFog: GL_FOG_DENSITY {d} is negative"
                    )));
                }
                self.density = d;
            }
            FogParam::Start(s) => self.start = s,
            FogParam::End(e) => self.end = e,
            FogParam::Index(i) => self.index = i,
            FogParam::Source(s) => self.source = FogSource::from_gl(s)?,
            FogParam::Color(c) => {
                self.color =
                    Vec4::select(c.is_nan_mask(), Vec4::ZERO, c).clamp(Vec4::ZERO, Vec4::ONE)
            }
        }
        Ok(())
    }

    /// Whether a draw's vertices carry fog coordinates (fog is on and sourced from them).
    pub fn uses_fog_coords(&self) -> bool {
        self.enabled && self.source == FogSource::FogCoordinate
    }

    /// The fog factor f for eye distance `c` (equations 3.24–3.26), clamped to [0, 1].
    #[inline]
    pub fn factor(&self, c: f32) -> f32 {
        let f = match self.mode {
            FogMode::Linear => {
                let range = self.end - self.start;
                // start = end: the spec's division by zero; no fog on the near side, full fog
                // beyond (Mesa's choice as well).
                if range == 0.0 {
                    if c < self.end {
                        1.0
                    } else {
                        0.0
                    }
                } else {
                    (self.end - c) / range
                }
            }
            FogMode::Exp => (-(self.density * c)).exp(),
            FogMode::Exp2 => (-(self.density * c) * (self.density * c)).exp(),
        };
        if f.is_nan() {
            1.0
        } else {
            f.clamp(0.0, 1.0)
        }
    }

    /// C' = f·C + (1 − f)·C_fog for RGB; alpha unchanged.
    #[inline]
    pub fn apply(&self, color: Vec4, c: f32) -> Vec4 {
        let f = self.factor(c);
        let rgb = color.truncate() * f + self.color.truncate() * (1.0 - f);
        rgb.extend(color.w)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_three_equations() {
        let mut fog = Fog {
            enabled: true,
            ..Fog::default()
        };
        assert!((fog.factor(2.0) - (-2.0f32).exp()).abs() < 1e-6);
        fog.set(FogParam::Mode(GL_EXP2)).unwrap();
        fog.set(FogParam::Density(0.5)).unwrap();
        assert!((fog.factor(2.0) - (-1.0f32).exp()).abs() < 1e-6);
        fog.set(FogParam::Mode(GL_LINEAR)).unwrap();
        fog.set(FogParam::Start(1.0)).unwrap();
        fog.set(FogParam::End(5.0)).unwrap();
        assert_eq!(
            (fog.factor(0.0), fog.factor(3.0), fog.factor(9.0)),
            (1.0, 0.5, 0.0)
        );
        fog.set(FogParam::Color(Vec4::new(1.0, 0.0, 0.0, 0.0)))
            .unwrap();
        assert_eq!(
            fog.apply(Vec4::new(0.0, 1.0, 0.0, 0.7), 3.0),
            Vec4::new(0.5, 0.5, 0.0, 0.7)
        );
    }

    #[test]
    fn errors_leave_state_alone() {
        let mut fog = Fog::default();
        assert!(fog.set(FogParam::Mode(GL_LINE)).is_err());
        assert!(fog.set(FogParam::Density(-1.0)).is_err());
        assert!(fog.set(FogParam::Density(f32::NAN)).is_err());
        assert_eq!(fog, Fog::default());
    }
}
