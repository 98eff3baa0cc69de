//! gluErrorString and gluGetString: NUL-terminated static strings, as C expects them.

use crate::gl::*;

/// The description of a GL or GLU error code, NUL-terminated; None for other codes.
/// (The wording is Mesa's, so programs print the same messages.)
pub fn error_string(code: u32) -> Option<&'static [u8]> {
    Some(match code {
        GL_NO_ERROR => b"no error\0",
        GL_INVALID_ENUM | GLU_INVALID_ENUM => b"invalid enumerant\0",
        GL_INVALID_VALUE | GLU_INVALID_VALUE => b"invalid value\0",
        GL_INVALID_OPERATION | GLU_INVALID_OPERATION => b"invalid operation\0",
        GL_STACK_OVERFLOW => b"stack overflow\0",
        GL_STACK_UNDERFLOW => b"stack underflow\0",
        GL_OUT_OF_MEMORY | GLU_OUT_OF_MEMORY => b"out of memory\0",
        0x0506 => b"invalid framebuffer operation\0",
        0x8031 => b"table too large\0",
        GLU_INCOMPATIBLE_GL_VERSION => b"incompatible gl version\0",
        GLU_TESS_MISSING_BEGIN_POLYGON => {
            b"gluTessBeginPolygon() must precede gluTessEndPolygon()\0"
        }
        GLU_TESS_MISSING_BEGIN_CONTOUR => {
            b"gluTessBeginContour() must precede gluTessEndContour()\0"
        }
        GLU_TESS_MISSING_END_POLYGON => b"gluTessEndPolygon() must follow gluTessBeginPolygon()\0",
        GLU_TESS_MISSING_END_CONTOUR => b"gluTessEndContour() must follow gluTessBeginContour()\0",
        GLU_TESS_COORD_TOO_LARGE => b"a tessellator coordinate is too large\0",
        GLU_TESS_NEED_COMBINE_CALLBACK => b"the tessellator needs a combine callback\0",
        _ => return None,
    })
}

/// gluGetString: GLU_VERSION is "1.3"; GLU_EXTENSIONS is empty (softgl has neither the
/// NURBS nor the tessellator extensions); None for other names.
pub fn get_string(name: u32) -> Option<&'static [u8]> {
    match name {
        GLU_VERSION => Some(b"1.3\0"),
        GLU_EXTENSIONS => Some(b"\0"),
        _ => None,
    }
}
