//! The NURBS renderer object: its properties and the gluBeginCurve … gluEndSurface state
//! machine. Each call's data is checked as GLU checks it; a failure goes to the error
//! callback as GLU_NURBS_ERRORn and the call (or, for a bad trimming loop or missing
//! position map, the whole curve or surface) is dropped.

use super::bspline::Spline;
use super::curve::draw_curve;
use super::knots::{Knots, NurbsError};
use super::maps::{MapType, Role};
use super::output::NurbsSink;
use super::properties::{Properties, PropertyError, SamplingMatrices};
use super::surface::{draw_surface, SurfaceJob};
use super::trim::TrimCurve;
use crate::gl::GLU_INVALID_ENUM;

#[derive(Clone, Debug, Default, PartialEq)]
enum Phase {
    #[default]
    Idle,
    Curve(Vec<(MapType, Spline)>),
    Surface {
        job: SurfaceJob,
        /// The loop being defined, between gluBeginTrim and gluEndTrim.
        trim: Option<Vec<TrimCurve>>,
    },
}

/// A GLU NURBS renderer.
#[derive(Clone, Debug, Default)]
pub struct NurbsRenderer {
    pub properties: Properties,
    /// gluLoadSamplingMatrices' matrices (used when GLU_AUTO_LOAD_MATRIX is false).
    pub loaded: SamplingMatrices,
    phase: Phase,
}

/// Errors named by meaning (their numbers are GLU's).
const END_CURVE_EXPECTED: NurbsError = NurbsError(6);
const BEGIN_CURVE_EXPECTED: NurbsError = NurbsError(7);
const MISSING_GEOMETRY: NurbsError = NurbsError(8);
const END_TRIM_EXPECTED: NurbsError = NurbsError(12);
const BEGIN_SURFACE_EXPECTED: NurbsError = NurbsError(13);
const NOT_A_TRIM_TYPE: NurbsError = NurbsError(14);
const SURFACE_FOR_TRIM_EXPECTED: NurbsError = NurbsError(15);
const END_TRIM_MISSING: NurbsError = NurbsError(16);
const BEGIN_TRIM_EXPECTED: NurbsError = NurbsError(17);
const TRIM_FOR_PWL_EXPECTED: NurbsError = NurbsError(19);
const TRIM_TYPE_MISUSED: NurbsError = NurbsError(22);
const END_SURFACE_EXPECTED: NurbsError = NurbsError(27);
const DUPLICATE_POINT: NurbsError = NurbsError(37);

impl NurbsRenderer {
    pub fn is_idle(&self) -> bool {
        self.phase == Phase::Idle
    }

    pub fn set_property(&mut self, which: u32, value: f32, sink: &mut dyn NurbsSink) {
        if self.properties.set(which, value) == Err(PropertyError::UnknownProperty) {
            sink.error(GLU_INVALID_ENUM);
        }
    }

    pub fn property(&self, which: u32, sink: &mut dyn NurbsSink) -> Option<f32> {
        let v = self.properties.get(which);
        if v.is_none() {
            sink.error(GLU_INVALID_ENUM);
        }
        v
    }

    pub fn begin_curve(&mut self, sink: &mut dyn NurbsSink) {
        match self.phase {
            Phase::Idle => self.phase = Phase::Curve(Vec::new()),
            Phase::Curve(_) => sink.error(END_CURVE_EXPECTED.code()),
            Phase::Surface { .. } => sink.error(END_SURFACE_EXPECTED.code()),
        }
    }

    /// gluEndCurve: the curve drawn with `matrices` (the GL ones when auto-loading).
    pub fn end_curve(&mut self, matrices: SamplingMatrices, sink: &mut dyn NurbsSink) {
        let Phase::Curve(maps) = &mut self.phase else {
            return sink.error(BEGIN_CURVE_EXPECTED.code());
        };
        let maps = position_first(std::mem::take(maps));
        self.phase = Phase::Idle;
        match maps {
            Some(maps) => draw_curve(&maps, &self.properties, &self.matrices(matrices), sink),
            None => sink.error(MISSING_GEOMETRY.code()),
        }
    }

    fn matrices(&self, gl: SamplingMatrices) -> SamplingMatrices {
        if self.properties.auto_load_matrix {
            gl
        } else {
            self.loaded
        }
    }

    /// gluNurbsCurve with checked knots and its control points (`dim` floats each).
    pub fn nurbs_curve(
        &mut self,
        map: MapType,
        knots: Knots,
        points: Vec<f64>,
        sink: &mut dyn NurbsSink,
    ) {
        let spline = Spline {
            knots: vec![knots],
            dim: map.dim,
            points,
        };
        match &mut self.phase {
            Phase::Surface {
                trim: Some(curves), ..
            } => {
                if map.role != Role::Trim {
                    return sink.error(NOT_A_TRIM_TYPE.code());
                }
                curves.push(TrimCurve::Nurbs(spline));
            }
            Phase::Curve(maps) => {
                if map.role == Role::Trim {
                    return sink.error(TRIM_TYPE_MISUSED.code());
                }
                // A second map of the same type replaces the first.
                maps.retain(|(m, _)| m.target != map.target);
                maps.push((map, spline));
            }
            Phase::Surface { trim: None, .. } => sink.error(BEGIN_TRIM_EXPECTED.code()),
            Phase::Idle => sink.error(BEGIN_CURVE_EXPECTED.code()),
        }
    }

    pub fn begin_surface(&mut self, sink: &mut dyn NurbsSink) {
        match self.phase {
            Phase::Idle => {
                self.phase = Phase::Surface {
                    job: SurfaceJob::default(),
                    trim: None,
                }
            }
            Phase::Curve(_) => sink.error(END_CURVE_EXPECTED.code()),
            Phase::Surface { .. } => sink.error(END_SURFACE_EXPECTED.code()),
        }
    }

    /// gluNurbsSurface with checked knots (u then v) and control points, i along u.
    pub fn nurbs_surface(
        &mut self,
        map: MapType,
        knots: [Knots; 2],
        points: Vec<f64>,
        sink: &mut dyn NurbsSink,
    ) {
        match &mut self.phase {
            Phase::Surface { job, trim: None } => {
                job.maps.retain(|(m, _)| m.target != map.target);
                job.maps.push((
                    map,
                    Spline {
                        knots: knots.to_vec(),
                        dim: map.dim,
                        points,
                    },
                ));
            }
            Phase::Surface { trim: Some(_), .. } => sink.error(END_TRIM_EXPECTED.code()),
            _ => sink.error(BEGIN_SURFACE_EXPECTED.code()),
        }
    }

    pub fn begin_trim(&mut self, sink: &mut dyn NurbsSink) {
        match &mut self.phase {
            Phase::Surface { trim: t @ None, .. } => *t = Some(Vec::new()),
            Phase::Surface { trim: Some(_), .. } => sink.error(END_TRIM_MISSING.code()),
            _ => sink.error(SURFACE_FOR_TRIM_EXPECTED.code()),
        }
    }

    pub fn end_trim(&mut self, sink: &mut dyn NurbsSink) {
        match &mut self.phase {
            Phase::Surface { job, trim } if trim.is_some() => {
                let curves = trim.take().unwrap_or_default();
                if !curves.is_empty() {
                    job.trims.push(curves);
                }
            }
            _ => sink.error(BEGIN_TRIM_EXPECTED.code()),
        }
    }

    /// gluPwlCurve: `points` of `map.dim` floats each (u, v or homogeneous u, v, w).
    pub fn pwl_curve(&mut self, map: MapType, points: Vec<f64>, sink: &mut dyn NurbsSink) {
        let Phase::Surface {
            trim: Some(curves), ..
        } = &mut self.phase
        else {
            return sink.error(TRIM_FOR_PWL_EXPECTED.code());
        };
        if map.role != Role::Trim {
            return sink.error(NOT_A_TRIM_TYPE.code());
        }
        let mut uv: Vec<[f64; 2]> = Vec::new();
        let mut duplicate = false;
        for p in points.chunks_exact(map.dim) {
            let q = if map.dim == 3 && p[2] != 0.0 {
                [p[0] / p[2], p[1] / p[2]]
            } else {
                [p[0], p[1]]
            };
            if !(q[0].is_finite() && q[1].is_finite()) {
                continue;
            }
            if uv.last() == Some(&q) {
                duplicate = true;
                continue;
            }
            uv.push(q);
        }
        if duplicate {
            sink.error(DUPLICATE_POINT.code());
        }
        curves.push(TrimCurve::Pwl(uv));
    }

    /// gluEndSurface: the surface drawn (an unfinished trim is reported and closed).
    pub fn end_surface(&mut self, matrices: SamplingMatrices, sink: &mut dyn NurbsSink) {
        if let Phase::Surface { trim: Some(_), .. } = self.phase {
            sink.error(END_TRIM_EXPECTED.code());
            self.end_trim(sink);
        }
        if !matches!(self.phase, Phase::Surface { .. }) {
            return sink.error(BEGIN_SURFACE_EXPECTED.code());
        }
        let Phase::Surface { job, .. } = std::mem::take(&mut self.phase) else {
            return;
        };
        let Some(maps) = position_first(job.maps) else {
            return sink.error(MISSING_GEOMETRY.code());
        };
        let job = SurfaceJob {
            maps,
            trims: job.trims,
        };
        draw_surface(&job, &self.properties, &self.matrices(matrices), sink);
    }
}

/// The maps with the position map first; None without one.
fn position_first(mut maps: Vec<(MapType, Spline)>) -> Option<Vec<(MapType, Spline)>> {
    let at = maps.iter().position(|(m, _)| m.role == Role::Position)?;
    let pos = maps.remove(at);
    maps.insert(0, pos);
    Some(maps)
}
