//! The C boundary: the only place with `extern "C"`, raw pointers and `unsafe` (the crate
//! denies `unsafe_code` everywhere else). Each entry point decodes its arguments into typed
//! values and calls safe code inside the one panic boundary, `boundary`: GL commands through
//! `entry` (current context, glBegin/glEnd rule, error flag), GLU, GLUT, OSMesa and softgl's
//! own calls through `boundary::guard` directly. `boundary`'s module docs say how a new entry
//! point joins, and how C pointers become slices and strings.

// The safety contract of every `unsafe extern "C"` entry point is the C API's own (valid
// pointers of the documented sizes, as include/GL/*.h states), not repeated per function.
#![allow(clippy::missing_safety_doc)]

pub mod boundary;
#[macro_use]
pub mod entry;
pub mod types;

pub mod gl_aliases;
pub mod gl_arrays;
pub mod gl_attrib;
pub mod gl_bitmap;
pub mod gl_buffers;
pub mod gl_eval;
pub mod gl_fog;
pub mod gl_get;
pub mod gl_lighting;
pub mod gl_lists;
pub mod gl_matrix;
pub mod gl_misc;
pub mod gl_pixels;
pub mod gl_points;
pub mod gl_queries;
pub mod gl_select;
pub mod gl_state;
pub mod gl_stencil;
pub mod gl_texture;
pub mod gl_vertex;
pub mod gl_vertex_array_ext;
pub mod glu;
pub mod glu_nurbs;
pub mod glu_tess;
pub mod glut;
pub mod glut_callbacks;
pub mod glut_hardware;
pub mod glut_menus;
pub mod glut_messages;
pub mod glut_text;
mod glx_binding;
pub mod glx_config;
pub mod glx_context;
pub mod glx_procs;
pub mod osmesa;
pub mod process;
pub mod xlib;
pub mod xshm;

// Not exported: its functions take handles the registry has checked (no raw dereference).
pub(crate) mod context_handle;
pub mod softgl_ext;

pub mod proc_table;

pub use gl_aliases::*;
pub use gl_arrays::*;
pub use gl_attrib::*;
pub use gl_bitmap::*;
pub use gl_buffers::*;
pub use gl_eval::*;
pub use gl_fog::*;
pub use gl_get::*;
pub use gl_lighting::*;
pub use gl_lists::*;
pub use gl_matrix::*;
pub use gl_misc::*;
pub use gl_pixels::*;
pub use gl_points::*;
pub use gl_queries::*;
pub use gl_select::*;
pub use gl_state::*;
pub use gl_stencil::*;
pub use gl_texture::*;
pub use gl_vertex::*;
pub use gl_vertex_array_ext::*;
pub use glu::*;
pub use glu_nurbs::*;
pub use glu_tess::*;
pub use glut::*;
pub use glut_callbacks::*;
pub use glut_hardware::*;
pub use glut_menus::*;
pub use glut_messages::*;
pub use glut_text::*;
pub use glx_config::*;
pub use glx_context::*;
pub use glx_procs::*;
pub use osmesa::*;
pub use softgl_ext::*;
