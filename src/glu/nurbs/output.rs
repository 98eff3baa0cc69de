//! Where a NURBS renderer's results go: the Bézier pieces a region is drawn from, and
//! primitives whose vertices are parameter values. In GLU_NURBS_RENDERER mode the C
//! boundary turns a piece into glMap1f/glMap2f and a vertex into glEvalCoord (GL's own
//! evaluators, as GLU has always drawn: GL_AUTO_NORMAL decides the normals); in
//! GLU_NURBS_TESSELLATOR mode `evaluate` computes each vertex for the callbacks.

use super::bspline::Piece;
use super::maps::MapType;

/// One map's Bézier piece over (part of) the region being drawn.
#[derive(Clone, Debug, PartialEq)]
pub struct PatchMap {
    pub map: MapType,
    pub piece: Piece,
}

pub trait NurbsSink {
    /// A GLU error code for the GLU_NURBS_ERROR callback.
    fn error(&mut self, code: u32);
    /// The maps the following primitives evaluate (position first). Never between begin
    /// and end (glMap is not allowed there).
    fn patch(&mut self, maps: &[PatchMap]);
    fn begin(&mut self, mode: u32);
    /// A vertex at parameter (u, v) of the current patch (v is 0 for curves).
    fn vertex(&mut self, uv: [f64; 2]);
    fn end(&mut self);
}

/// A recording of everything a renderer sent, for tests.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Recording {
    pub errors: Vec<u32>,
    pub events: Vec<Event>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Event {
    Patch(Vec<PatchMap>),
    Begin(u32),
    Vertex([f64; 2]),
    End,
}

impl NurbsSink for Recording {
    fn error(&mut self, code: u32) {
        self.errors.push(code);
    }
    fn patch(&mut self, maps: &[PatchMap]) {
        self.events.push(Event::Patch(maps.to_vec()));
    }
    fn begin(&mut self, mode: u32) {
        self.events.push(Event::Begin(mode));
    }
    fn vertex(&mut self, uv: [f64; 2]) {
        self.events.push(Event::Vertex(uv));
    }
    fn end(&mut self) {
        self.events.push(Event::End);
    }
}
