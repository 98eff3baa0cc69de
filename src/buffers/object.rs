//! One buffer object (section 2.9, table 2.7): its data store and the state that describes
//! it. The store is softgl's own memory; while the buffer is mapped the application holds a
//! pointer into it, so nothing else reads or writes the store until glUnmapBuffer.

use crate::error::{try_vec, GlError, GlResult};
use crate::gl::*;
use crate::gl_enum::gl_enum;

gl_enum!(
    /// GL_BUFFER_USAGE: the application's hint of how the store is used (softgl stores it).
    BufferUsage, "buffer usage" {
        StreamDraw = GL_STREAM_DRAW,
        StreamRead = GL_STREAM_READ,
        StreamCopy = GL_STREAM_COPY,
        StaticDraw = GL_STATIC_DRAW,
        StaticRead = GL_STATIC_READ,
        StaticCopy = GL_STATIC_COPY,
        DynamicDraw = GL_DYNAMIC_DRAW,
        DynamicRead = GL_DYNAMIC_READ,
        DynamicCopy = GL_DYNAMIC_COPY,
    }
);

gl_enum!(
    /// GL_BUFFER_ACCESS: what glMapBuffer allows the application to do through the pointer.
    BufferAccess, "buffer access" {
        ReadOnly = GL_READ_ONLY,
        WriteOnly = GL_WRITE_ONLY,
        ReadWrite = GL_READ_WRITE,
    }
);

/// A buffer object with table 2.7's initial state: no store, GL_STATIC_DRAW, GL_READ_WRITE,
/// not mapped.
#[derive(Clone, Debug)]
pub struct BufferObject {
    data: Vec<u8>,
    pub usage: BufferUsage,
    pub access: BufferAccess,
    pub mapped: bool,
}

impl Default for BufferObject {
    fn default() -> Self {
        BufferObject {
            data: Vec::new(),
            usage: BufferUsage::StaticDraw,
            access: BufferAccess::ReadWrite,
            mapped: false,
        }
    }
}

impl BufferObject {
    /// GL_BUFFER_SIZE.
    pub fn size(&self) -> usize {
        self.data.len()
    }

    /// glBufferData: a new store of `size` bytes, filled from `data` (zeros when it is None:
    /// the spec leaves the contents undefined). The old store is freed and the buffer is no
    /// longer mapped (table 2.7 after BufferData). GL_OUT_OF_MEMORY leaves the buffer as it
    /// was.
    pub fn set_data(&mut self, size: usize, data: Option<&[u8]>, usage: BufferUsage) -> GlResult {
        let mut store = try_vec(size, 0, "glBufferData")?;
        match data {
            Some(d) => store.extend_from_slice(&d[..size.min(d.len())]),
            None => store.resize(size, 0),
        }
        store.resize(size, 0);
        self.data = store;
        self.usage = usage;
        self.access = BufferAccess::ReadWrite;
        self.mapped = false;
        Ok(())
    }

    /// The store's bytes `offset .. offset + len`, for glBufferSubData / glGetBufferSubData
    /// (GL_INVALID_VALUE outside the store, GL_INVALID_OPERATION while mapped).
    pub fn range_mut(&mut self, command: &str, offset: isize, len: isize) -> GlResult<&mut [u8]> {
        if self.mapped {
            return Err(GlError::invalid_operation(format!(
                "{command}: the buffer is mapped"
            )));
        }
        let (Ok(offset), Ok(len)) = (usize::try_from(offset), usize::try_from(len)) else {
            return Err(GlError::invalid_value(format!(
                "{command}: negative offset {offset} or size {len}"
            )));
        };
        let size = self.size();
        let r = offset.checked_add(len).filter(|&end| end <= size);
        match r {
            Some(end) => Ok(&mut self.data[offset..end]),
            None => Err(GlError::invalid_value(format!(
                "{command}: offset {offset} + size {len} lies beyond the buffer's {size} bytes"
            ))),
        }
    }

    /// What a draw reads: bytes `offset .. offset + len` of an unmapped store. Mapped, or
    /// beyond the store: GL_INVALID_OPERATION (softgl's choice for sourcing out of range: no
    /// draw, nothing read outside the buffer).
    pub fn source(&self, offset: usize, len: usize) -> GlResult<&[u8]> {
        if self.mapped {
            return Err(GlError::invalid_operation(
                "a draw sources a buffer object that is mapped",
            ));
        }
        offset
            .checked_add(len)
            .and_then(|end| self.data.get(offset..end))
            .ok_or_else(|| {
                GlError::invalid_operation(format!(
                    "a draw reads bytes {offset} .. {offset} + {len} of a buffer of {} bytes",
                    self.size()
                ))
            })
    }

    /// glMapBuffer: the whole store, for the application to use until glUnmapBuffer.
    /// GL_INVALID_OPERATION if it is mapped already.
    pub fn map(&mut self, access: BufferAccess) -> GlResult<&mut [u8]> {
        if self.mapped {
            return Err(GlError::invalid_operation(
                "glMapBuffer: the buffer is mapped already",
            ));
        }
        self.mapped = true;
        self.access = access;
        Ok(&mut self.data)
    }

    /// The mapped store (GL_BUFFER_MAP_POINTER), None when not mapped.
    pub fn mapping(&mut self) -> Option<&mut [u8]> {
        self.mapped.then_some(&mut self.data[..])
    }

    /// glUnmapBuffer: GL_INVALID_OPERATION if it is not mapped. The store cannot have been
    /// lost meanwhile, so glUnmapBuffer returns GL_TRUE.
    pub fn unmap(&mut self) -> GlResult {
        if !self.mapped {
            return Err(GlError::invalid_operation(
                "glUnmapBuffer: the buffer is not mapped",
            ));
        }
        self.mapped = false;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::ErrorKind;

    #[test]
    fn data_ranges_and_mapping_follow_the_spec() {
        let mut b = BufferObject::default();
        assert_eq!(
            (b.size(), b.usage, b.access, b.mapped),
            (0, BufferUsage::StaticDraw, BufferAccess::ReadWrite, false)
        );
        b.set_data(4, Some(&[1, 2, 3, 4]), BufferUsage::DynamicDraw)
            .unwrap();
        b.range_mut("t", 1, 2).unwrap().copy_from_slice(&[9, 9]);
        assert_eq!(b.source(0, 4).unwrap(), &[1, 9, 9, 4]);
        let kind = |r: GlResult<&mut [u8]>| r.map(|_| ()).unwrap_err().kind;
        assert_eq!(kind(b.range_mut("t", 3, 2)), ErrorKind::InvalidValue);
        assert_eq!(kind(b.range_mut("t", -1, 2)), ErrorKind::InvalidValue);
        assert_eq!(
            kind(b.range_mut("t", isize::MAX, isize::MAX)),
            ErrorKind::InvalidValue
        );
        assert_eq!(
            b.source(2, 3).unwrap_err().kind,
            ErrorKind::InvalidOperation
        );
        assert_eq!(
            b.source(usize::MAX, 2).unwrap_err().kind,
            ErrorKind::InvalidOperation
        );
        b.map(BufferAccess::WriteOnly).unwrap()[0] = 5;
        assert_eq!(
            kind(b.map(BufferAccess::ReadOnly)),
            ErrorKind::InvalidOperation
        );
        assert_eq!(
            b.access,
            BufferAccess::WriteOnly,
            "a failed map changes nothing"
        );
        assert_eq!(kind(b.range_mut("t", 0, 1)), ErrorKind::InvalidOperation);
        assert_eq!(
            b.source(0, 1).unwrap_err().kind,
            ErrorKind::InvalidOperation
        );
        b.unmap().unwrap();
        assert_eq!(b.unmap().unwrap_err().kind, ErrorKind::InvalidOperation);
        assert_eq!(b.source(0, 1).unwrap(), &[5]);
        b.map(BufferAccess::ReadWrite).unwrap();
        b.set_data(2, None, BufferUsage::StreamRead).unwrap();
        assert!(!b.mapped, "glBufferData unmaps");
        assert_eq!(b.source(0, 2).unwrap(), &[0, 0]);
        assert_eq!(
            b.set_data(usize::MAX, None, BufferUsage::StreamRead)
                .unwrap_err()
                .kind,
            ErrorKind::OutOfMemory
        );
        assert_eq!(b.size(), 2, "GL_OUT_OF_MEMORY keeps the old store");
    }
}
