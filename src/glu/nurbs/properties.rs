//! gluNurbsProperty / gluGetNurbsProperty and gluLoadSamplingMatrices: the settings a
//! curve or surface is sampled, culled and drawn with.

use crate::gl::*;

/// GLU_SAMPLING_METHOD.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SamplingMethod {
    /// Control-polygon edges of at most GLU_SAMPLING_TOLERANCE pixels.
    PathLength,
    /// At most GLU_PARAMETRIC_TOLERANCE pixels between the surface and its polygons.
    ParametricError,
    /// GLU_U_STEP / GLU_V_STEP samples per unit of parameter.
    DomainDistance,
    /// As PathLength / ParametricError, measured in object coordinates.
    ObjectPathLength,
    ObjectParametricError,
}

impl SamplingMethod {
    fn from_glu(v: u32) -> Option<Self> {
        Some(match v {
            GLU_PATH_LENGTH => SamplingMethod::PathLength,
            GLU_PARAMETRIC_ERROR => SamplingMethod::ParametricError,
            GLU_DOMAIN_DISTANCE => SamplingMethod::DomainDistance,
            GLU_OBJECT_PATH_LENGTH => SamplingMethod::ObjectPathLength,
            GLU_OBJECT_PARAMETRIC_ERROR => SamplingMethod::ObjectParametricError,
            _ => return None,
        })
    }
    fn to_glu(self) -> u32 {
        match self {
            SamplingMethod::PathLength => GLU_PATH_LENGTH,
            SamplingMethod::ParametricError => GLU_PARAMETRIC_ERROR,
            SamplingMethod::DomainDistance => GLU_DOMAIN_DISTANCE,
            SamplingMethod::ObjectPathLength => GLU_OBJECT_PATH_LENGTH,
            SamplingMethod::ObjectParametricError => GLU_OBJECT_PARAMETRIC_ERROR,
        }
    }
}

/// GLU_DISPLAY_MODE.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DisplayMode {
    Fill,
    /// The outlines of the polygons the surface is cut into.
    OutlinePolygon,
    /// The outlines of the trimmed region (its trimming loops, or the domain's edge).
    OutlinePatch,
}

/// The model-view and projection matrices (column-major) and viewport sampling in pixels
/// and culling use.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SamplingMatrices {
    pub model: [f64; 16],
    pub projection: [f64; 16],
    pub viewport: [f64; 4],
}

const IDENTITY: [f64; 16] = [
    1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
];

impl Default for SamplingMatrices {
    fn default() -> Self {
        SamplingMatrices {
            model: IDENTITY,
            projection: IDENTITY,
            viewport: [0.0, 0.0, 1.0, 1.0],
        }
    }
}

fn mul(m: &[f64; 16], p: [f64; 4]) -> [f64; 4] {
    std::array::from_fn(|r| (0..4).map(|c| m[c * 4 + r] * p[c]).sum())
}

impl SamplingMatrices {
    /// Homogeneous object coordinates to clip coordinates.
    pub fn clip(&self, p: [f64; 4]) -> [f64; 4] {
        mul(&self.projection, mul(&self.model, p))
    }

    /// Homogeneous object coordinates to window x, y; None behind the eye.
    pub fn window(&self, p: [f64; 4]) -> Option<[f64; 2]> {
        let c = self.clip(p);
        if !(c[3] > 0.0) {
            return None;
        }
        let [x, y, w, h] = self.viewport;
        Some([
            x + (c[0] / c[3] + 1.0) * 0.5 * w,
            y + (c[1] / c[3] + 1.0) * 0.5 * h,
        ])
    }
}

/// Every property of a NURBS renderer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Properties {
    pub sampling_tolerance: f64,
    pub parametric_tolerance: f64,
    pub method: SamplingMethod,
    pub u_step: f64,
    pub v_step: f64,
    pub display: DisplayMode,
    pub culling: bool,
    pub auto_load_matrix: bool,
    /// GLU_NURBS_TESSELLATOR: results go to the callbacks instead of GL.
    pub tessellator_mode: bool,
}

impl Default for Properties {
    fn default() -> Self {
        Properties {
            sampling_tolerance: 50.0,
            parametric_tolerance: 0.5,
            method: SamplingMethod::PathLength,
            u_step: 100.0,
            v_step: 100.0,
            display: DisplayMode::Fill,
            culling: false,
            auto_load_matrix: true,
            tessellator_mode: false,
        }
    }
}

/// Why a gluNurbsProperty call changed nothing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PropertyError {
    /// Not a property: GLU_INVALID_ENUM to the error callback (as Mesa's GLU).
    UnknownProperty,
    /// A value the property cannot take: ignored (as Mesa's GLU does, silently).
    BadValue,
}

impl Properties {
    pub fn set(&mut self, which: u32, value: f32) -> Result<(), PropertyError> {
        let v = value as f64;
        let positive = || {
            if v > 0.0 && v.is_finite() {
                Ok(v)
            } else {
                Err(PropertyError::BadValue)
            }
        };
        let token = || {
            if value >= 0.0 && value.fract() == 0.0 {
                Ok(value as u32)
            } else {
                Err(PropertyError::BadValue)
            }
        };
        match which {
            GLU_SAMPLING_TOLERANCE => self.sampling_tolerance = positive()?,
            GLU_PARAMETRIC_TOLERANCE => self.parametric_tolerance = positive()?,
            GLU_U_STEP => self.u_step = positive()?,
            GLU_V_STEP => self.v_step = positive()?,
            GLU_SAMPLING_METHOD => {
                self.method = SamplingMethod::from_glu(token()?).ok_or(PropertyError::BadValue)?
            }
            GLU_DISPLAY_MODE => {
                self.display = match token()? {
                    GLU_FILL => DisplayMode::Fill,
                    GLU_OUTLINE_POLYGON => DisplayMode::OutlinePolygon,
                    GLU_OUTLINE_PATCH => DisplayMode::OutlinePatch,
                    _ => return Err(PropertyError::BadValue),
                }
            }
            GLU_CULLING => self.culling = value != 0.0,
            GLU_AUTO_LOAD_MATRIX => self.auto_load_matrix = value != 0.0,
            GLU_NURBS_MODE => {
                self.tessellator_mode = match token()? {
                    GLU_NURBS_TESSELLATOR => true,
                    GLU_NURBS_RENDERER => false,
                    _ => return Err(PropertyError::BadValue),
                }
            }
            _ => return Err(PropertyError::UnknownProperty),
        }
        Ok(())
    }

    pub fn get(&self, which: u32) -> Option<f32> {
        let flag = |b: bool| if b { 1.0 } else { 0.0 };
        Some(match which {
            GLU_SAMPLING_TOLERANCE => self.sampling_tolerance as f32,
            GLU_PARAMETRIC_TOLERANCE => self.parametric_tolerance as f32,
            GLU_U_STEP => self.u_step as f32,
            GLU_V_STEP => self.v_step as f32,
            GLU_SAMPLING_METHOD => self.method.to_glu() as f32,
            GLU_DISPLAY_MODE => {
                (match self.display {
                    DisplayMode::Fill => GLU_FILL,
                    DisplayMode::OutlinePolygon => GLU_OUTLINE_POLYGON,
                    DisplayMode::OutlinePatch => GLU_OUTLINE_PATCH,
                }) as f32
            }
            GLU_CULLING => flag(self.culling),
            GLU_AUTO_LOAD_MATRIX => flag(self.auto_load_matrix),
            GLU_NURBS_MODE => {
                (if self.tessellator_mode {
                    GLU_NURBS_TESSELLATOR
                } else {
                    GLU_NURBS_RENDERER
                }) as f32
            }
            _ => return None,
        })
    }
}
