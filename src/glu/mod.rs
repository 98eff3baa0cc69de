//! The GLU 1.3 subset (include/GL/glu.h), in safe Rust: viewing matrices, projection to and
//! from window coordinates, and the quadrics.
//!
//! The quadrics reproduce Mesa's GLU 9 (libglu1-mesa 9.0.2) call for call: the same
//! glBegin modes, the same vertices in the same order, the same normals and texture
//! coordinates, computed with the same mix of `float` and `double` arithmetic — so a scene
//! drawn with gluSphere rasterizes exactly as it does on Mesa. They emit through [`Emit`],
//! which `ffi::glu` connects to the GL entry points and tests connect to a recorder.
//!
//! ```text
//! emit       the Emit trait (glBegin/glNormal/glTexCoord/glVertex/glEnd) and a recorder
//! matrix     gluPerspective, gluLookAt, gluPickMatrix as matrices to multiply by
//! project    gluProject, gluUnProject, gluUnProject4
//! quadric    quadric state (style, normals, orientation, texture) and the sin/cos tables
//! sphere     gluSphere
//! cylinder   gluCylinder
//! disk       gluDisk, gluPartialDisk
//! strings    gluErrorString, gluGetString
//! mipmap     gluScaleImage, gluBuild1DMipmaps, gluBuild2DMipmaps (box filters)
//! tess       the polygon tessellator (gluNewTess … gluTessEndPolygon)
//! nurbs      NURBS curves and surfaces, trimming (gluNewNurbsRenderer … gluEndSurface)
//! ```

pub mod cylinder;
pub mod disk;
pub mod emit;
pub mod matrix;
pub mod mipmap;
pub mod nurbs;
pub mod project;
pub mod quadric;
pub mod sphere;
pub mod strings;
pub mod tess;

pub use emit::{Command, Emit};
pub use quadric::{DrawStyle, Normals, Orientation, Quadric, QuadricError};

#[cfg(test)]
mod tests;
