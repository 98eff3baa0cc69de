//! Buffer-object commands on the context (1.5, section 2.9): names, bindings, data stores
//! and mapping. The objects are `crate::buffers`'; the bindings are client state
//! (`ClientArrays`), so glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT) saves them. None of
//! these commands is compiled into display lists (section 5.4).

use crate::buffers::{BufferAccess, BufferObject, BufferTarget, BufferUsage};
use crate::context::Context;
use crate::error::{GlError, GlResult};
use crate::gl::*;

impl Context {
    /// glGenBuffers: `n` unused names (no object until glBindBuffer makes one).
    pub fn gen_buffers(&mut self, n: i32) -> GlResult<Vec<u32>> {
        let n = usize::try_from(n)
            .map_err(|_| GlError::invalid_value(format!("glGenBuffers: n = {n} is negative")))?;
        self.buffers.gen(n, "glGenBuffers")
    }

    /// glDeleteBuffers: 0 and unused names are ignored; every binding to a deleted buffer
    /// reverts to 0 (a mapped buffer is unmapped with it).
    pub fn delete_buffers(&mut self, names: &[u32]) {
        for &name in names.iter().filter(|&&n| n != 0) {
            self.buffers.delete(name);
            self.arrays.unbind_buffer(name);
        }
    }

    /// glIsBuffer: whether `name` names a buffer object (one glBindBuffer has created).
    pub fn is_buffer(&self, name: u32) -> bool {
        name != 0 && self.buffers.get(name).is_some()
    }

    /// glBindBuffer: binds `name` to `target`, creating the object on first use (any unused
    /// name may be bound in 1.5); 0 unbinds.
    pub fn bind_buffer(&mut self, target: BufferTarget, name: u32) {
        if name != 0 {
            self.buffers.create(name);
        }
        *self.binding_mut(target) = name;
    }

    fn binding_mut(&mut self, target: BufferTarget) -> &mut u32 {
        match target {
            BufferTarget::Array => &mut self.arrays.array_buffer,
            BufferTarget::ElementArray => &mut self.arrays.element_buffer,
        }
    }

    /// The buffer bound to `target`: GL_INVALID_OPERATION when none is.
    fn bound_buffer(&mut self, command: &str, target: BufferTarget) -> GlResult<&mut BufferObject> {
        let name = *self.binding_mut(target);
        self.buffers.bound(command, name)
    }

    /// glBufferData: a new store of `size` bytes for the bound buffer, from `data` (None:
    /// NULL, contents undefined). GL_INVALID_VALUE for a negative size, GL_OUT_OF_MEMORY when
    /// the store cannot be allocated (the buffer then keeps its old one).
    pub fn buffer_data(
        &mut self,
        target: BufferTarget,
        size: isize,
        data: Option<&[u8]>,
        usage: BufferUsage,
    ) -> GlResult {
        let size = usize::try_from(size)
            .map_err(|_| GlError::invalid_value(format!("glBufferData: negative size {size}")))?;
        self.bound_buffer("glBufferData", target)?
            .set_data(size, data, usage)
    }

    /// The bytes glBufferSubData writes / glGetBufferSubData reads: `offset .. offset + size`
    /// of the bound buffer (GL_INVALID_VALUE beyond it, GL_INVALID_OPERATION while mapped).
    pub fn buffer_range(
        &mut self,
        command: &str,
        target: BufferTarget,
        offset: isize,
        size: isize,
    ) -> GlResult<&mut [u8]> {
        self.bound_buffer(command, target)?
            .range_mut(command, offset, size)
    }

    /// glMapBuffer: the bound buffer's whole store, the application's until glUnmapBuffer.
    pub fn map_buffer(
        &mut self,
        target: BufferTarget,
        access: BufferAccess,
    ) -> GlResult<&mut [u8]> {
        self.bound_buffer("glMapBuffer", target)?.map(access)
    }

    /// glUnmapBuffer: GL_INVALID_OPERATION if the bound buffer is not mapped.
    pub fn unmap_buffer(&mut self, target: BufferTarget) -> GlResult {
        self.bound_buffer("glUnmapBuffer", target)?.unmap()
    }

    /// glGetBufferParameteriv (table 6.9): GL_BUFFER_SIZE, _USAGE, _ACCESS, _MAPPED.
    pub fn buffer_parameter(&mut self, target: BufferTarget, pname: u32) -> GlResult<i32> {
        let command = "glGetBufferParameteriv";
        if ![
            GL_BUFFER_SIZE,
            GL_BUFFER_USAGE,
            GL_BUFFER_ACCESS,
            GL_BUFFER_MAPPED,
        ]
        .contains(&pname)
        {
            return Err(GlError::bad_enum("buffer parameter", pname));
        }
        let b = self.bound_buffer(command, target)?;
        Ok(match pname {
            GL_BUFFER_SIZE => i32::try_from(b.size()).unwrap_or(i32::MAX),
            GL_BUFFER_USAGE => b.usage.to_gl() as i32,
            GL_BUFFER_ACCESS => b.access.to_gl() as i32,
            _ => b.mapped as i32,
        })
    }

    /// glGetBufferPointerv(GL_BUFFER_MAP_POINTER): the mapped store, None when not mapped.
    pub fn buffer_map_pointer(
        &mut self,
        target: BufferTarget,
        pname: u32,
    ) -> GlResult<Option<&mut [u8]>> {
        if pname != GL_BUFFER_MAP_POINTER {
            return Err(GlError::bad_enum("buffer pointer name", pname));
        }
        Ok(self.bound_buffer("glGetBufferPointerv", target)?.mapping())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::ErrorKind;
    use crate::state::arrays::{ClientArray, DataType};

    #[test]
    fn deleting_a_bound_buffer_unbinds_it_everywhere() {
        let mut ctx = Context::new();
        let names = ctx.gen_buffers(2).unwrap();
        assert!(
            !ctx.is_buffer(names[0]),
            "a generated name is no buffer yet"
        );
        ctx.bind_buffer(BufferTarget::Array, names[0]);
        ctx.bind_buffer(BufferTarget::ElementArray, names[0]);
        assert!(ctx.is_buffer(names[0]));
        ctx.arrays
            .set_pointer(ClientArray::Normal, 3, DataType::Float, 0, 16)
            .unwrap();
        assert_eq!(
            ctx.arrays.get(GL_NORMAL_ARRAY_BUFFER_BINDING),
            Some(crate::state::get::GetValue::int(names[0] as i64))
        );
        ctx.delete_buffers(&[0, names[0], 77]);
        assert!(!ctx.is_buffer(names[0]));
        assert_eq!(
            (
                ctx.arrays.array_buffer,
                ctx.arrays.element_buffer,
                ctx.arrays.normal.buffer
            ),
            (0, 0, 0)
        );
        let kind = |r: GlResult| r.unwrap_err().kind;
        assert_eq!(
            kind(ctx.buffer_data(BufferTarget::Array, 4, None, BufferUsage::StaticDraw)),
            ErrorKind::InvalidOperation,
            "no buffer bound"
        );
        assert_eq!(
            kind(ctx.gen_buffers(-1).map(|_| ())),
            ErrorKind::InvalidValue
        );
    }

    #[test]
    fn parameters_follow_the_store() {
        let mut ctx = Context::new();
        ctx.bind_buffer(BufferTarget::ElementArray, 5);
        let p = |ctx: &mut Context, pname| {
            ctx.buffer_parameter(BufferTarget::ElementArray, pname)
                .unwrap()
        };
        assert_eq!(p(&mut ctx, GL_BUFFER_SIZE), 0);
        assert_eq!(p(&mut ctx, GL_BUFFER_USAGE), GL_STATIC_DRAW as i32);
        assert_eq!(p(&mut ctx, GL_BUFFER_ACCESS), GL_READ_WRITE as i32);
        ctx.buffer_data(
            BufferTarget::ElementArray,
            12,
            None,
            BufferUsage::StreamCopy,
        )
        .unwrap();
        assert_eq!(p(&mut ctx, GL_BUFFER_SIZE), 12);
        assert_eq!(p(&mut ctx, GL_BUFFER_USAGE), GL_STREAM_COPY as i32);
        assert_eq!(
            ctx.buffer_data(
                BufferTarget::ElementArray,
                -1,
                None,
                BufferUsage::StreamCopy
            )
            .unwrap_err()
            .kind,
            ErrorKind::InvalidValue
        );
        assert_eq!(
            ctx.buffer_data(
                BufferTarget::ElementArray,
                isize::MAX,
                None,
                BufferUsage::StreamCopy
            )
            .unwrap_err()
            .kind,
            ErrorKind::OutOfMemory
        );
        assert_eq!(p(&mut ctx, GL_BUFFER_SIZE), 12, "the old store stays");
        ctx.map_buffer(BufferTarget::ElementArray, BufferAccess::ReadOnly)
            .unwrap();
        assert_eq!(p(&mut ctx, GL_BUFFER_MAPPED), 1);
        assert_eq!(p(&mut ctx, GL_BUFFER_ACCESS), GL_READ_ONLY as i32);
        assert!(ctx
            .buffer_map_pointer(BufferTarget::ElementArray, GL_BUFFER_MAP_POINTER)
            .unwrap()
            .is_some());
        ctx.unmap_buffer(BufferTarget::ElementArray).unwrap();
        assert!(ctx
            .buffer_map_pointer(BufferTarget::ElementArray, GL_BUFFER_MAP_POINTER)
            .unwrap()
            .is_none());
        assert_eq!(
            ctx.buffer_parameter(BufferTarget::ElementArray, GL_BUFFER_MAP_POINTER)
                .unwrap_err()
                .kind,
            ErrorKind::InvalidEnum
        );
    }
}
