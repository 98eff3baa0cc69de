//! Selection and feedback (sections 5.2, 5.3): glRenderMode, the buffers, the name stack,
//! glPassThrough.
#![allow(non_snake_case)]

use super::boundary::c_slice_mut;
use super::entry::{gl_command, gl_query, gl_record, Inside};
use super::types::*;
use crate::error::GlError;
use crate::render_mode::feedback::FeedbackType;
use crate::render_mode::{ClientBuffer, RenderMode};

#[no_mangle]
pub extern "C" fn glRenderMode(mode: GLenum) -> GLint {
    gl_query("glRenderMode", Inside::Forbidden, |ctx| {
        let mode =
            RenderMode::from_gl(mode).ok_or_else(|| GlError::bad_enum("render mode", mode))?;
        ctx.render_mode(mode)
    })
}

/// The application's array of `size` values, kept until the next call sets another.
fn client_array<T>(what: &str, size: GLsizei, ptr: *mut T) -> Result<ClientBuffer<T>, GlError> {
    if size < 0 {
        return Err(GlError::invalid_value(format!(
            "{what}: negative size {size}"
        )));
    }
    // SAFETY: the spec's contract: `ptr` holds `size` values and stays valid while it is the
    // buffer (as for Mesa, which writes into it during GL_SELECT / GL_FEEDBACK).
    let slice = unsafe { c_slice_mut(ptr, size as usize) }.map_err(|e| e.gl(what))?;
    Ok(ClientBuffer::External(slice))
}

#[no_mangle]
pub unsafe extern "C" fn glSelectBuffer(size: GLsizei, buffer: *mut GLuint) {
    gl_command("glSelectBuffer", Inside::Forbidden, |ctx| {
        let b = client_array("glSelectBuffer", size, buffer)?;
        ctx.select_buffer(b)
    })
}

#[no_mangle]
pub unsafe extern "C" fn glFeedbackBuffer(size: GLsizei, kind: GLenum, buffer: *mut GLfloat) {
    gl_command("glFeedbackBuffer", Inside::Forbidden, |ctx| {
        let kind =
            FeedbackType::from_gl(kind).ok_or_else(|| GlError::bad_enum("feedback type", kind))?;
        let b = client_array("glFeedbackBuffer", size, buffer)?;
        ctx.feedback_buffer(kind, b)
    })
}

#[no_mangle]
pub extern "C" fn glInitNames() {
    gl_record("glInitNames", Inside::Forbidden, |ctx| ctx.init_names());
}

#[no_mangle]
pub extern "C" fn glLoadName(name: GLuint) {
    gl_record("glLoadName", Inside::Forbidden, move |ctx| {
        ctx.load_name(name)
    });
}

#[no_mangle]
pub extern "C" fn glPushName(name: GLuint) {
    gl_record("glPushName", Inside::Forbidden, move |ctx| {
        ctx.push_name(name)
    });
}

#[no_mangle]
pub extern "C" fn glPopName() {
    gl_record("glPopName", Inside::Forbidden, |ctx| ctx.pop_name());
}

#[no_mangle]
pub extern "C" fn glPassThrough(token: GLfloat) {
    gl_record("glPassThrough", Inside::Forbidden, move |ctx| {
        ctx.pass_through(token)
    });
}
