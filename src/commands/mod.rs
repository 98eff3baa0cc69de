//! GL commands as safe methods on `Context`, grouped as the spec groups them. The C boundary
//! (`crate::ffi`) decodes arguments and calls these.

pub mod accum;
pub mod arrays;
pub mod attrib;
pub mod bitmap;
pub mod buffers;
pub mod enable;
pub mod eval;
pub mod explain;
pub mod framebuffer;
pub mod immediate;
pub mod lists;
pub mod matrix;
pub mod misc;
pub mod occlusion;
pub mod pixels;
pub mod query;
pub mod rasterization;
pub mod render_mode;
pub mod stencil;
pub mod texture;
pub mod vertex_columns;
