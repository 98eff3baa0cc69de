//! C types of the GL API, as include/GL/gl.h declares them.
#![allow(non_camel_case_types)]

pub type GLenum = u32;
pub type GLboolean = u8;
pub type GLbitfield = u32;
pub type GLbyte = i8;
pub type GLshort = i16;
pub type GLint = i32;
pub type GLsizei = i32;
pub type GLubyte = u8;
pub type GLushort = u16;
pub type GLuint = u32;
pub type GLfloat = f32;
pub type GLclampf = f32;
pub type GLdouble = f64;
pub type GLclampd = f64;
pub type GLvoid = libc::c_void;
/// Byte offsets and sizes of buffer objects (ptrdiff_t).
pub type GLintptr = isize;
pub type GLsizeiptr = isize;

pub const GL_TRUE: GLboolean = 1;
pub const GL_FALSE: GLboolean = 0;

// The conversions of table 2.9 belong to the core (vertex fetch uses them too).
pub use crate::state::normalized::ColorComponent;

pub fn gl_bool(b: bool) -> GLboolean {
    if b {
        GL_TRUE
    } else {
        GL_FALSE
    }
}
