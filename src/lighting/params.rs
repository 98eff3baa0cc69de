//! The arguments of glLight, glMaterial, glLightModel and glColorMaterial, decoded from GLenums
//! once, at the C boundary, into typed values the lighting state can apply.

use glam::{Vec3, Vec4};

use crate::error::{GlError, GlResult};
use crate::gl::*;
use crate::gl_enum::gl_enum;

gl_enum!(
    /// glLight / glGetLight parameter names.
    LightPname, "glLight parameter" {
        Ambient = GL_AMBIENT,
        Diffuse = GL_DIFFUSE,
        Specular = GL_SPECULAR,
        Position = GL_POSITION,
        SpotDirection = GL_SPOT_DIRECTION,
        SpotExponent = GL_SPOT_EXPONENT,
        SpotCutoff = GL_SPOT_CUTOFF,
        ConstantAttenuation = GL_CONSTANT_ATTENUATION,
        LinearAttenuation = GL_LINEAR_ATTENUATION,
        QuadraticAttenuation = GL_QUADRATIC_ATTENUATION,
    }
);

gl_enum!(
    /// glMaterial / glGetMaterial parameter names (glGetMaterial rejects AmbientAndDiffuse).
    MaterialPname, "glMaterial parameter" {
        Ambient = GL_AMBIENT,
        Diffuse = GL_DIFFUSE,
        Specular = GL_SPECULAR,
        Emission = GL_EMISSION,
        Shininess = GL_SHININESS,
        AmbientAndDiffuse = GL_AMBIENT_AND_DIFFUSE,
        ColorIndexes = GL_COLOR_INDEXES,
    }
);

gl_enum!(
    /// glLightModel parameter names.
    LightModelPname, "glLightModel parameter" {
        Ambient = GL_LIGHT_MODEL_AMBIENT,
        LocalViewer = GL_LIGHT_MODEL_LOCAL_VIEWER,
        TwoSide = GL_LIGHT_MODEL_TWO_SIDE,
        ColorControl = GL_LIGHT_MODEL_COLOR_CONTROL,
    }
);

gl_enum!(
    /// Which material colour(s) glColorMaterial makes track the current colour.
    ColorMaterialMode, "glColorMaterial mode" {
        Emission = GL_EMISSION,
        Ambient = GL_AMBIENT,
        Diffuse = GL_DIFFUSE,
        Specular = GL_SPECULAR,
        AmbientAndDiffuse = GL_AMBIENT_AND_DIFFUSE,
    }
);

gl_enum!(
    /// GL_LIGHT_MODEL_COLOR_CONTROL: specular folded into the primary colour, or kept apart.
    ColorControl, "GL_LIGHT_MODEL_COLOR_CONTROL value" {
        SingleColor = GL_SINGLE_COLOR,
        SeparateSpecular = GL_SEPARATE_SPECULAR_COLOR,
    }
);

impl LightPname {
    /// How many values glXxxv reads (and glGetXxx writes) for this parameter.
    pub fn count(self) -> usize {
        match self {
            LightPname::Ambient
            | LightPname::Diffuse
            | LightPname::Specular
            | LightPname::Position => 4,
            LightPname::SpotDirection => 3,
            LightPname::SpotExponent
            | LightPname::SpotCutoff
            | LightPname::ConstantAttenuation
            | LightPname::LinearAttenuation
            | LightPname::QuadraticAttenuation => 1,
        }
    }

    /// Colours take the integer → [−1, 1] mapping in glLightiv / glGetLightiv.
    pub fn is_color(self) -> bool {
        matches!(
            self,
            LightPname::Ambient | LightPname::Diffuse | LightPname::Specular
        )
    }

    /// For glLightf / glLighti, which accept only single-valued parameters.
    pub fn scalar_from_gl(value: u32) -> GlResult<Self> {
        let p = Self::from_gl(value)?;
        if p.count() != 1 {
            return Err(GlError::bad_enum("single-valued glLight parameter", value));
        }
        Ok(p)
    }
}

impl MaterialPname {
    /// How many values glXxxv reads (and glGetXxx writes) for this parameter.
    pub fn count(self) -> usize {
        match self {
            MaterialPname::Ambient
            | MaterialPname::Diffuse
            | MaterialPname::Specular
            | MaterialPname::Emission
            | MaterialPname::AmbientAndDiffuse => 4,
            MaterialPname::ColorIndexes => 3,
            MaterialPname::Shininess => 1,
        }
    }

    pub fn is_color(self) -> bool {
        matches!(
            self,
            MaterialPname::Ambient
                | MaterialPname::Diffuse
                | MaterialPname::Specular
                | MaterialPname::Emission
                | MaterialPname::AmbientAndDiffuse
        )
    }

    /// glMaterialf / glMateriali accept only GL_SHININESS.
    pub fn scalar_from_gl(value: u32) -> GlResult<Self> {
        match Self::from_gl(value)? {
            MaterialPname::Shininess => Ok(MaterialPname::Shininess),
            _ => Err(GlError::bad_enum(
                "single-valued glMaterial parameter (GL_SHININESS)",
                value,
            )),
        }
    }

    /// glGetMaterial accepts every parameter but GL_AMBIENT_AND_DIFFUSE.
    pub fn query_from_gl(value: u32) -> GlResult<Self> {
        match Self::from_gl(value)? {
            MaterialPname::AmbientAndDiffuse => {
                Err(GlError::bad_enum("glGetMaterial parameter", value))
            }
            p => Ok(p),
        }
    }
}

impl LightModelPname {
    /// How many values glXxxv reads (and glGetXxx writes) for this parameter.
    pub fn count(self) -> usize {
        match self {
            LightModelPname::Ambient => 4,
            LightModelPname::LocalViewer
            | LightModelPname::TwoSide
            | LightModelPname::ColorControl => 1,
        }
    }

    pub fn is_color(self) -> bool {
        self == LightModelPname::Ambient
    }

    /// glLightModelf / glLightModeli accept the single-valued parameters only.
    pub fn scalar_from_gl(value: u32) -> GlResult<Self> {
        let p = Self::from_gl(value)?;
        if p.count() != 1 {
            return Err(GlError::bad_enum(
                "single-valued glLightModel parameter",
                value,
            ));
        }
        Ok(p)
    }
}

/// One glLight parameter with its value; positions and directions still in object space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightParam {
    Ambient(Vec4),
    Diffuse(Vec4),
    Specular(Vec4),
    /// Object coordinates: transformed by the modelview when applied.
    Position(Vec4),
    /// Object coordinates: transformed by the modelview's upper 3×3 when applied.
    SpotDirection(Vec3),
    SpotExponent(f32),
    SpotCutoff(f32),
    ConstantAttenuation(f32),
    LinearAttenuation(f32),
    QuadraticAttenuation(f32),
}

impl LightParam {
    /// From glLightfv's values (already converted to float); `v` holds `pname.count()` values.
    pub fn from_floats(pname: LightPname, v: &[f32]) -> Self {
        let v4 = || Vec4::new(v[0], v[1], v[2], v[3]);
        match pname {
            LightPname::Ambient => LightParam::Ambient(v4()),
            LightPname::Diffuse => LightParam::Diffuse(v4()),
            LightPname::Specular => LightParam::Specular(v4()),
            LightPname::Position => LightParam::Position(v4()),
            LightPname::SpotDirection => LightParam::SpotDirection(Vec3::new(v[0], v[1], v[2])),
            LightPname::SpotExponent => LightParam::SpotExponent(v[0]),
            LightPname::SpotCutoff => LightParam::SpotCutoff(v[0]),
            LightPname::ConstantAttenuation => LightParam::ConstantAttenuation(v[0]),
            LightPname::LinearAttenuation => LightParam::LinearAttenuation(v[0]),
            LightPname::QuadraticAttenuation => LightParam::QuadraticAttenuation(v[0]),
        }
    }

    /// The range checks of the glLight reference page. NaN is in no range, so a NaN
    /// exponent, cutoff or attenuation is GL_INVALID_VALUE too.
    pub fn validate(&self) -> GlResult {
        match *self {
            LightParam::SpotExponent(e) if !(0.0..=128.0).contains(&e) => Err(
                GlError::invalid_value(format!("GL_SPOT_EXPONENT {e} is outside [0, 128]")),
            ),
            LightParam::SpotCutoff(c) if !((0.0..=90.0).contains(&c) || c == 180.0) => {
                Err(GlError::invalid_value(format!(
                    "GL_SPOT_CUTOFF {c} is outside [0, 90] and not 180"
                )))
            }
            LightParam::ConstantAttenuation(k)
            | LightParam::LinearAttenuation(k)
            | LightParam::QuadraticAttenuation(k)
                if !(k >= 0.0) =>
            {
                Err(GlError::invalid_value(format!(
                    "attenuation {k} is negative (or NaN)"
                )))
            }
            _ => Ok(()),
        }
    }
}

/// One glMaterial parameter with its value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MaterialParam {
    Ambient(Vec4),
    Diffuse(Vec4),
    Specular(Vec4),
    Emission(Vec4),
    Shininess(f32),
    AmbientAndDiffuse(Vec4),
    /// Colour-index lighting (stored and queryable; softgl renders RGBA only).
    ColorIndexes(Vec3),
}

impl MaterialParam {
    pub fn from_floats(pname: MaterialPname, v: &[f32]) -> Self {
        let v4 = || Vec4::new(v[0], v[1], v[2], v[3]);
        match pname {
            MaterialPname::Ambient => MaterialParam::Ambient(v4()),
            MaterialPname::Diffuse => MaterialParam::Diffuse(v4()),
            MaterialPname::Specular => MaterialParam::Specular(v4()),
            MaterialPname::Emission => MaterialParam::Emission(v4()),
            MaterialPname::Shininess => MaterialParam::Shininess(v[0]),
            MaterialPname::AmbientAndDiffuse => MaterialParam::AmbientAndDiffuse(v4()),
            MaterialPname::ColorIndexes => MaterialParam::ColorIndexes(Vec3::new(v[0], v[1], v[2])),
        }
    }

    /// GL_INVALID_VALUE for a shininess outside [0, 128] (NaN included).
    pub fn validate(&self) -> GlResult {
        match *self {
            MaterialParam::Shininess(s) if !(0.0..=128.0).contains(&s) => Err(
                GlError::invalid_value(format!("GL_SHININESS {s} is outside [0, 128]")),
            ),
            _ => Ok(()),
        }
    }
}

/// One glLightModel parameter with its value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightModelParam {
    Ambient(Vec4),
    LocalViewer(bool),
    TwoSide(bool),
    ColorControl(ColorControl),
}

impl LightModelParam {
    /// From glLightModelfv's values. Booleans are "non-zero"; the colour control value must
    /// be exactly one of the two enums (GL_INVALID_ENUM otherwise).
    pub fn from_floats(pname: LightModelPname, v: &[f32]) -> GlResult<Self> {
        Ok(match pname {
            LightModelPname::Ambient => LightModelParam::Ambient(Vec4::new(v[0], v[1], v[2], v[3])),
            LightModelPname::LocalViewer => LightModelParam::LocalViewer(v[0] != 0.0),
            LightModelPname::TwoSide => LightModelParam::TwoSide(v[0] != 0.0),
            LightModelPname::ColorControl => {
                let f = v[0];
                // A float naming an enum must be that integer exactly.
                let e = if f >= 0.0 && f <= u32::MAX as f32 && f.fract() == 0.0 {
                    f as u32
                } else {
                    u32::MAX
                };
                LightModelParam::ColorControl(ColorControl::from_gl(e)?)
            }
        })
    }

    /// From glLightModeliv's values: the colour is already mapped to float by the caller;
    /// the rest are taken as integers directly.
    pub fn from_ints(pname: LightModelPname, v: &[i32], color: Vec4) -> GlResult<Self> {
        Ok(match pname {
            LightModelPname::Ambient => LightModelParam::Ambient(color),
            LightModelPname::LocalViewer => LightModelParam::LocalViewer(v[0] != 0),
            LightModelPname::TwoSide => LightModelParam::TwoSide(v[0] != 0),
            LightModelPname::ColorControl => {
                LightModelParam::ColorControl(ColorControl::from_gl(v[0] as u32)?)
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::ErrorKind;

    #[test]
    fn pnames_decode_with_counts() {
        assert_eq!(LightPname::from_gl(GL_SPOT_DIRECTION).unwrap().count(), 3);
        assert_eq!(LightPname::from_gl(GL_POSITION).unwrap().count(), 4);
        assert_eq!(MaterialPname::from_gl(GL_COLOR_INDEXES).unwrap().count(), 3);
        assert!(LightPname::from_gl(GL_EMISSION).is_err());
        assert!(LightPname::scalar_from_gl(GL_AMBIENT).is_err());
        assert!(LightPname::scalar_from_gl(GL_SPOT_CUTOFF).is_ok());
        assert!(MaterialPname::scalar_from_gl(GL_AMBIENT).is_err());
        assert!(MaterialPname::query_from_gl(GL_AMBIENT_AND_DIFFUSE).is_err());
        assert!(LightModelPname::scalar_from_gl(GL_LIGHT_MODEL_AMBIENT).is_err());
        assert_eq!(
            ColorMaterialMode::from_gl(GL_SPECULAR).unwrap().to_gl(),
            GL_SPECULAR
        );
        assert!(ColorMaterialMode::from_gl(GL_SHININESS).is_err());
    }

    #[test]
    fn ranges_are_checked_and_nan_is_out_of_range() {
        let bad = |p: LightParam| p.validate().unwrap_err().kind == ErrorKind::InvalidValue;
        assert!(bad(LightParam::SpotCutoff(90.5)));
        assert!(bad(LightParam::SpotCutoff(-1.0)));
        assert!(bad(LightParam::SpotCutoff(f32::NAN)));
        assert!(LightParam::SpotCutoff(180.0).validate().is_ok());
        assert!(LightParam::SpotCutoff(0.0).validate().is_ok());
        assert!(bad(LightParam::SpotExponent(128.01)));
        assert!(bad(LightParam::SpotExponent(f32::NAN)));
        assert!(bad(LightParam::LinearAttenuation(-0.0001)));
        assert!(bad(LightParam::QuadraticAttenuation(f32::NAN)));
        assert!(LightParam::ConstantAttenuation(0.0).validate().is_ok());
        assert!(LightParam::ConstantAttenuation(f32::INFINITY)
            .validate()
            .is_ok());
        assert!(MaterialParam::Shininess(f32::NAN).validate().is_err());
        assert!(MaterialParam::Shininess(128.0).validate().is_ok());
    }

    #[test]
    fn color_control_must_name_an_enum_exactly() {
        let p = LightModelPname::ColorControl;
        let sep = GL_SEPARATE_SPECULAR_COLOR as f32;
        assert_eq!(
            LightModelParam::from_floats(p, &[sep]).unwrap(),
            LightModelParam::ColorControl(ColorControl::SeparateSpecular)
        );
        assert!(LightModelParam::from_floats(p, &[sep + 0.5]).is_err());
        assert!(LightModelParam::from_floats(p, &[f32::NAN]).is_err());
        assert!(LightModelParam::from_ints(p, &[GL_LIGHTING as i32], Vec4::ZERO).is_err());
    }
}
