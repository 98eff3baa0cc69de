//! Buffer objects (OpenGL 1.5, section 2.9; ARB_vertex_buffer_object): named data stores in
//! softgl's memory that vertex arrays and glDrawElements' indices can be sourced from. Which
//! buffer is bound where is client state (`state::arrays::ClientArrays`); the commands that
//! tie the two together are `commands::buffers`, the C entry points `ffi::gl_buffers`.

pub mod names;
pub mod object;

use crate::error::{GlError, GlResult};
use crate::gl::*;
use crate::gl_enum::gl_enum;

pub use names::NameTable;
pub use object::{BufferAccess, BufferObject, BufferUsage};

gl_enum!(
    /// The binding points of 1.5.
    BufferTarget, "buffer target" {
        Array = GL_ARRAY_BUFFER,
        ElementArray = GL_ELEMENT_ARRAY_BUFFER,
    }
);

/// Every buffer object of a context.
pub type Buffers = NameTable<BufferObject>;

impl NameTable<BufferObject> {
    /// The buffer bound as `name` for `command`: GL_INVALID_OPERATION for 0 (no buffer is
    /// bound), as every command on a target's buffer requires.
    pub fn bound(&mut self, command: &str, name: u32) -> GlResult<&mut BufferObject> {
        self.get_mut(name).ok_or_else(|| {
            GlError::invalid_operation(format!("{command}: no buffer object is bound"))
        })
    }

    /// Bytes `offset .. offset + len` of buffer `name` for a draw (see `BufferObject::source`);
    /// a binding to a buffer that no longer exists is GL_INVALID_OPERATION too.
    pub fn source(&self, name: u32, offset: usize, len: usize) -> GlResult<&[u8]> {
        self.get(name)
            .ok_or_else(|| {
                GlError::invalid_operation(format!("a draw sources buffer {name}, which is gone"))
            })?
            .source(offset, len)
    }
}
