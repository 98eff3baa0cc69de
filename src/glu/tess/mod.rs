//! The GLU polygon tessellator (GLU 1.3 section 5): contours in, triangles (or region
//! outlines) out through callbacks, the inside chosen by a winding rule.
//!
//! softgl's own algorithm, not SGI's sweep: the contours are projected onto a plane,
//! cut at every crossing (new vertices come from the combine callback) and at every
//! vertex lying on another edge, and joined into one planar graph (`arrangement`); each
//! face of the graph is ear-clipped (`ear_clip`) and kept when its winding number —
//! counted at a point inside it over the directed contour edges — passes the rule. So every
//! output vertex is an input vertex or a combine result, and the triangles cover exactly
//! the region the rule selects.
//!
//! ```text
//! mod          the tessellator object: properties, the begin/contour/vertex/end state
//!              machine with GLU's error codes, and `TessSink` (what the callbacks receive)
//! arrangement  projection, cutting, the planar graph, faces, winding numbers
//! ear_clip     triangulation of one face
//! render       from the faces to the callbacks (triangles with edge flags, outlines)
//! ```

pub mod arrangement;
pub mod ear_clip;
pub mod render;

#[cfg(test)]
mod tests;

use crate::gl::*;

/// GLU_TESS_MAX_COORD: larger coordinates are clamped (GLU_TESS_COORD_TOO_LARGE).
pub const MAX_COORD: f64 = 1.0e150;

/// GLU_TESS_WINDING_RULE: which winding numbers are inside.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WindingRule {
    Odd,
    NonZero,
    Positive,
    Negative,
    AbsGeqTwo,
}

impl WindingRule {
    pub fn from_glu(value: u32) -> Option<Self> {
        Some(match value {
            GLU_TESS_WINDING_ODD => WindingRule::Odd,
            GLU_TESS_WINDING_NONZERO => WindingRule::NonZero,
            GLU_TESS_WINDING_POSITIVE => WindingRule::Positive,
            GLU_TESS_WINDING_NEGATIVE => WindingRule::Negative,
            GLU_TESS_WINDING_ABS_GEQ_TWO => WindingRule::AbsGeqTwo,
            _ => return None,
        })
    }

    pub fn to_glu(self) -> u32 {
        match self {
            WindingRule::Odd => GLU_TESS_WINDING_ODD,
            WindingRule::NonZero => GLU_TESS_WINDING_NONZERO,
            WindingRule::Positive => GLU_TESS_WINDING_POSITIVE,
            WindingRule::Negative => GLU_TESS_WINDING_NEGATIVE,
            WindingRule::AbsGeqTwo => GLU_TESS_WINDING_ABS_GEQ_TWO,
        }
    }

    pub fn inside(self, winding: i64) -> bool {
        match self {
            WindingRule::Odd => winding % 2 != 0,
            WindingRule::NonZero => winding != 0,
            WindingRule::Positive => winding > 0,
            WindingRule::Negative => winding < 0,
            WindingRule::AbsGeqTwo => winding.abs() >= 2,
        }
    }
}

/// An application vertex: its location and its opaque data (the C pointer, as a number:
/// only the C boundary turns it back into a pointer).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TessVertex {
    pub coords: [f64; 3],
    pub data: usize,
}

/// Where the tessellator's results go: the application's callbacks (`ffi::glu_tess`) or
/// a recorder in tests.
pub trait TessSink {
    fn begin(&mut self, mode: u32);
    fn vertex(&mut self, data: usize);
    fn end(&mut self);
    fn edge_flag(&mut self, boundary: bool);
    fn error(&mut self, code: u32);
    /// Whether an edge-flag callback is set: then only GL_TRIANGLES with edge flags.
    fn wants_edge_flags(&self) -> bool;
    /// The combine callback for a new vertex at `coords`, mixed from up to four vertices'
    /// data with `weights` (unused slots 0); None when there is no combine callback.
    fn combine(&mut self, coords: [f64; 3], data: [usize; 4], weights: [f32; 4]) -> Option<usize>;
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Phase {
    Dormant,
    InPolygon,
    InContour,
}

/// The properties a polygon is tessellated with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TessProperties {
    pub winding: WindingRule,
    pub boundary_only: bool,
    pub tolerance: f64,
    /// gluTessNormal; zero: computed from the contours.
    pub normal: [f64; 3],
}

impl Default for TessProperties {
    fn default() -> Self {
        TessProperties {
            winding: WindingRule::Odd,
            boundary_only: false,
            tolerance: 0.0,
            normal: [0.0; 3],
        }
    }
}

/// A finished polygon, ready to tessellate (taken out of the tessellator so that the
/// callbacks run with nothing of it borrowed).
#[derive(Clone, Debug, Default)]
pub struct PolygonJob {
    pub properties: TessProperties,
    pub contours: Vec<Vec<TessVertex>>,
}

impl PolygonJob {
    pub fn run(&self, sink: &mut dyn TessSink) {
        render::tessellate(self, sink);
    }
}

/// A GLU tessellator object.
#[derive(Debug)]
pub struct Tessellator {
    pub properties: TessProperties,
    phase: Phase,
    contours: Vec<Vec<TessVertex>>,
    /// gluTessBeginPolygon's data, for the _DATA callbacks.
    pub polygon_data: usize,
}

impl Default for Tessellator {
    fn default() -> Self {
        Tessellator {
            properties: TessProperties::default(),
            phase: Phase::Dormant,
            contours: Vec::new(),
            polygon_data: 0,
        }
    }
}

impl Tessellator {
    /// Moves to `target` the way GLU's state machine does: each missing call is reported
    /// (GLU_TESS_MISSING_*) and then made.
    fn goto(&mut self, target: Phase, sink: &mut dyn TessSink) {
        while self.phase != target {
            match (self.phase, target) {
                (Phase::Dormant, _) => {
                    sink.error(GLU_TESS_MISSING_BEGIN_POLYGON);
                    self.start_polygon(0);
                }
                (Phase::InPolygon, Phase::InContour) => {
                    sink.error(GLU_TESS_MISSING_BEGIN_CONTOUR);
                    self.contours.push(Vec::new());
                    self.phase = Phase::InContour;
                }
                (Phase::InContour, _) => {
                    sink.error(GLU_TESS_MISSING_END_CONTOUR);
                    self.phase = Phase::InPolygon;
                }
                (Phase::InPolygon, Phase::Dormant) => {
                    // The unfinished polygon is dropped.
                    sink.error(GLU_TESS_MISSING_END_POLYGON);
                    self.contours.clear();
                    self.phase = Phase::Dormant;
                }
                (Phase::InPolygon, Phase::InPolygon) => unreachable!(),
            }
        }
    }

    fn start_polygon(&mut self, data: usize) {
        self.contours.clear();
        self.polygon_data = data;
        self.phase = Phase::InPolygon;
    }

    pub fn begin_polygon(&mut self, data: usize, sink: &mut dyn TessSink) {
        self.goto(Phase::Dormant, sink);
        self.start_polygon(data);
    }

    pub fn begin_contour(&mut self, sink: &mut dyn TessSink) {
        self.goto(Phase::InPolygon, sink);
        self.contours.push(Vec::new());
        self.phase = Phase::InContour;
    }

    pub fn vertex(&mut self, coords: [f64; 3], data: usize, sink: &mut dyn TessSink) {
        self.goto(Phase::InContour, sink);
        let mut clamped = coords;
        let mut too_large = false;
        for c in &mut clamped {
            // NaN becomes 0: a coordinate the tessellator cannot order.
            let v = if c.is_nan() { 0.0 } else { *c };
            if v.abs() > MAX_COORD {
                too_large = true;
            }
            *c = v.clamp(-MAX_COORD, MAX_COORD);
        }
        if too_large {
            sink.error(GLU_TESS_COORD_TOO_LARGE);
        }
        if let Some(contour) = self.contours.last_mut() {
            contour.push(TessVertex {
                coords: clamped,
                data,
            });
        }
    }

    pub fn end_contour(&mut self, sink: &mut dyn TessSink) {
        self.goto(Phase::InContour, sink);
        self.phase = Phase::InPolygon;
    }

    /// gluTessEndPolygon: the polygon to tessellate (the object is dormant again).
    pub fn end_polygon(&mut self, sink: &mut dyn TessSink) -> PolygonJob {
        self.goto(Phase::InPolygon, sink);
        self.phase = Phase::Dormant;
        PolygonJob {
            properties: self.properties,
            contours: std::mem::take(&mut self.contours),
        }
    }

    /// gluDeleteTess's check: a polygon in progress is reported and dropped.
    pub fn make_dormant(&mut self, sink: &mut dyn TessSink) {
        self.goto(Phase::Dormant, sink);
    }

    /// gluTessProperty; Err(GLU error) for an unknown property or value.
    pub fn set_property(&mut self, which: u32, value: f64) -> Result<(), u32> {
        let p = &mut self.properties;
        match which {
            GLU_TESS_TOLERANCE => {
                if !(0.0..=1.0).contains(&value) {
                    return Err(GLU_INVALID_VALUE);
                }
                p.tolerance = value;
            }
            GLU_TESS_WINDING_RULE => {
                // Only exact integer values name a rule.
                let rule = (value.fract() == 0.0 && value >= 0.0 && value <= u32::MAX as f64)
                    .then(|| WindingRule::from_glu(value as u32))
                    .flatten();
                p.winding = rule.ok_or(GLU_INVALID_VALUE)?;
            }
            GLU_TESS_BOUNDARY_ONLY => p.boundary_only = value != 0.0,
            _ => return Err(GLU_INVALID_ENUM),
        }
        Ok(())
    }

    /// gluGetTessProperty.
    pub fn property(&self, which: u32) -> Result<f64, u32> {
        let p = &self.properties;
        Ok(match which {
            GLU_TESS_TOLERANCE => p.tolerance,
            GLU_TESS_WINDING_RULE => p.winding.to_glu() as f64,
            GLU_TESS_BOUNDARY_ONLY => p.boundary_only as u8 as f64,
            _ => return Err(GLU_INVALID_ENUM),
        })
    }
}
