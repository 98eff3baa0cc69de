//! Vertex arrays sourced from buffer objects (1.5, section 2.9.1): an array whose gl*Pointer
//! call found a buffer bound to GL_ARRAY_BUFFER reads its elements from that buffer's store,
//! its pointer an offset into it. The bytes come out as the same slice the C boundary makes
//! of client memory (`fetch::element_span`), so `fetch::ArrayView` decodes both alike.

use crate::buffers::Buffers;
use crate::error::{GlError, GlResult};
use crate::state::arrays::ArrayState;

/// Elements `first..=last` of `a` (which has a buffer) as bytes of its buffer.
/// GL_INVALID_OPERATION if any of them lies outside the buffer, or the buffer is mapped or
/// gone: softgl draws nothing then, and never reads outside the store.
pub fn buffer_elements<'a>(
    a: &ArrayState,
    buffers: &'a Buffers,
    first: usize,
    last: usize,
) -> GlResult<&'a [u8]> {
    let beyond = || {
        GlError::invalid_operation(format!(
            "array elements {first}..={last} lie beyond buffer {}",
            a.buffer
        ))
    };
    let (start, len) = a.element_range(first, last).ok_or_else(beyond)?;
    let offset = a.pointer.checked_add(start).ok_or_else(beyond)?;
    buffers.source(a.buffer, offset, len)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::buffers::BufferUsage;
    use crate::error::ErrorKind;
    use crate::state::arrays::{ClientArray, ClientArrays, DataType};

    #[test]
    fn elements_come_from_the_buffer_and_never_beyond_it() {
        let mut buffers = Buffers::default();
        let data: Vec<u8> = (0..40).collect();
        buffers
            .create(3)
            .set_data(40, Some(&data), BufferUsage::StaticDraw)
            .unwrap();
        let mut arrays = ClientArrays {
            array_buffer: 3,
            ..Default::default()
        };
        // Two floats per element, 12 bytes apart, from offset 4.
        arrays
            .set_pointer(ClientArray::Vertex, 2, DataType::Float, 12, 4)
            .unwrap();
        let a = arrays.vertex;
        assert_eq!(a.buffer, 3, "gl*Pointer captures the bound GL_ARRAY_BUFFER");
        assert_eq!(buffer_elements(&a, &buffers, 1, 2).unwrap(), &data[16..36]);
        // Element 3 would end at byte 48.
        let err = buffer_elements(&a, &buffers, 0, 3).unwrap_err();
        assert_eq!(err.kind, ErrorKind::InvalidOperation);
        let far = ArrayState {
            pointer: usize::MAX - 2,
            ..a
        };
        assert!(buffer_elements(&far, &buffers, 0, 0).is_err());
        let gone = ArrayState { buffer: 9, ..a };
        assert!(buffer_elements(&gone, &buffers, 0, 0).is_err());
    }
}
