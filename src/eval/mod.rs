//! Evaluators (OpenGL 1.5 section 5.1): the one- and two-dimensional polynomial maps set by
//! glMap1/glMap2, their enables, GL_AUTO_NORMAL and the grids of glMapGrid.
//!
//! `state` holds the maps and the settings glPushAttrib(GL_EVAL_BIT) saves and `bernstein`
//! evaluates a map (de Casteljau, f64); the GL commands on `Context` are `commands::eval`
//! (glEvalCoord produces its colour, normal, texture coordinates and vertex through the
//! ordinary glBegin/glEnd recording, so evaluated geometry takes the one draw path).

pub mod bernstein;
pub mod state;

pub use crate::state::enums::MapKind;
pub use state::{EvalSettings, Evaluators, Map, MAX_EVAL_ORDER};

#[cfg(test)]
mod tests;
