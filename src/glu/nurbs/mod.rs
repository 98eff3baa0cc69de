//! GLU NURBS (GLU 1.3 chapter 7): B-spline curves and surfaces, rational or not, with
//! trimming loops, drawn through GL's evaluators or handed to the GLU 1.3 tessellator
//! callbacks.
//!
//! softgl's own method, not SGI's: each map is cut into Bézier pieces (`bspline`: the
//! blossom of each span, by de Boor's algorithm); the position pieces decide the
//! sampling grid (`sampling`, `domain`); a trimmed domain keeps the grid cells inside
//! the trimming loops and cuts the cells they cross with the GLU tessellator
//! (`trim`, `surface`). The results are pieces and parameter values (`output`): GL
//! evaluates them (glMap2f/glEvalCoord2f, so GL_AUTO_NORMAL works as with any GLU), or
//! `evaluate` does for the callbacks.
//!
//! ```text
//! maps        the curve/surface types: their GL map, components, role
//! knots       knot-vector checks (GLU_NURBS_ERRORn) and spans
//! bspline     de Boor's blossom, Bézier pieces of curves and surfaces
//! properties  gluNurbsProperty values and the sampling matrices
//! sampling    steps per piece for each sampling method
//! domain      the sampling grid of a domain (breakpoints and steps)
//! trim        trimming loops as polylines, winding numbers, clipping to a cell
//! surface     a surface's cells, trimmed and drawn in the display mode
//! curve       a curve's line strips
//! evaluate    one vertex of tessellator mode (position, normal, colour, texture)
//! output      the NurbsSink the results go to, and a recorder for tests
//! renderer    the renderer object and its begin/end state machine
//! ```

pub mod bspline;
pub mod curve;
pub mod domain;
pub mod evaluate;
pub mod knots;
pub mod maps;
pub mod output;
pub mod properties;
pub mod renderer;
pub mod sampling;
pub mod surface;
pub mod trim;

pub use knots::{control_count, Knots, NurbsError};
pub use maps::{MapType, Role};
pub use output::{NurbsSink, PatchMap};
pub use properties::{Properties, SamplingMatrices};
pub use renderer::NurbsRenderer;

#[cfg(test)]
mod tests;
