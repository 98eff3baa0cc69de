//! Errors, strings and state queries (chapter 6); pixel storage and glReadPixels.
#![allow(non_snake_case)]

use super::boundary::{c_slice_mut, write_out};
use super::entry::{gl_command, gl_query, with_context, Inside};
use super::types::*;
use crate::commands::framebuffer::{ReadFormat, ReadType};
use crate::error::GlError;
use crate::gl::*;

#[no_mangle]
pub extern "C" fn glGetError() -> GLenum {
    // Allowed everywhere but inside glBegin/glEnd, where it is itself an error.
    with_context("glGetError", |ctx| {
        if ctx.in_begin_end() {
            ctx.record_error(
                "glGetError",
                &GlError::invalid_operation("not allowed between glBegin and glEnd"),
            );
            return GL_NO_ERROR;
        }
        ctx.take_error().map_or(GL_NO_ERROR, |e| e.code())
    })
}

pub const VENDOR: &[u8] = b"softgl\0";
pub const RENDERER: &[u8] = b"softgl (software fixed-function T&L and rasterizer)\0";
pub const VERSION: &[u8] = concat!("1.1 softgl ", env!("CARGO_PKG_VERSION"), "\0").as_bytes();
pub const EXTENSIONS: &[u8] = b"GL_EXT_rescale_normal GL_EXT_separate_specular_color GL_EXT_bgra GL_ARB_point_parameters GL_EXT_point_parameters GL_ARB_occlusion_query\0";

#[no_mangle]
pub extern "C" fn glGetString(name: GLenum) -> *const GLubyte {
    gl_query("glGetString", Inside::Forbidden, |_| {
        let s: &'static [u8] = match name {
            GL_VENDOR => VENDOR,
            GL_RENDERER => RENDERER,
            GL_VERSION => VERSION,
            GL_EXTENSIONS => EXTENSIONS,
            _ => return Err(GlError::bad_enum("glGetString name", name)),
        };
        Ok(Some(s.as_ptr()))
    })
    .unwrap_or(std::ptr::null())
}

#[no_mangle]
pub unsafe extern "C" fn glGetBooleanv(pname: GLenum, params: *mut GLboolean) {
    gl_command("glGetBooleanv", Inside::Forbidden, |ctx| {
        let b: Vec<GLboolean> = ctx
            .get(pname)?
            .as_bools()
            .into_iter()
            .map(gl_bool)
            .collect();
        // SAFETY: room for as many values as the pname has, or NULL (nothing written).
        ok!(unsafe { write_out(params, &b) })
    });
}

#[no_mangle]
pub unsafe extern "C" fn glGetIntegerv(pname: GLenum, params: *mut GLint) {
    gl_command("glGetIntegerv", Inside::Forbidden, |ctx| {
        let v = ctx.get(pname)?.as_ints();
        // SAFETY: as in glGetBooleanv.
        ok!(unsafe { write_out(params, &v) })
    });
}

#[no_mangle]
pub unsafe extern "C" fn glGetFloatv(pname: GLenum, params: *mut GLfloat) {
    gl_command("glGetFloatv", Inside::Forbidden, |ctx| {
        let v = ctx.get(pname)?.as_floats();
        // SAFETY: as in glGetBooleanv.
        ok!(unsafe { write_out(params, &v) })
    });
}

#[no_mangle]
pub unsafe extern "C" fn glGetDoublev(pname: GLenum, params: *mut GLdouble) {
    gl_command("glGetDoublev", Inside::Forbidden, |ctx| {
        let v = ctx.get(pname)?.as_doubles();
        // SAFETY: as in glGetBooleanv.
        ok!(unsafe { write_out(params, &v) })
    });
}

#[no_mangle]
pub extern "C" fn glPixelStorei(pname: GLenum, param: GLint) {
    gl_command("glPixelStorei", Inside::Forbidden, |ctx| {
        ctx.pixel_store(pname, param)
    });
}

#[no_mangle]
pub extern "C" fn glPixelStoref(pname: GLenum, param: GLfloat) {
    gl_command("glPixelStoref", Inside::Forbidden, |ctx| {
        ctx.pixel_store(pname, param.round() as i32)
    });
}

#[no_mangle]
pub unsafe extern "C" fn glReadPixels(
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *mut GLvoid,
) {
    gl_command("glReadPixels", Inside::Forbidden, |ctx| {
        let (format, ty) = (ReadFormat::from_gl(format)?, ReadType::from_gl(ty)?);
        let layout = ctx.pack_layout(width, height, format, ty)?;
        if layout.total == 0 {
            return Ok(());
        }
        // SAFETY: the application's buffer holds the image its pack state describes.
        let out = unsafe { c_slice_mut(pixels as *mut u8, layout.total) }
            .map_err(|e| e.gl("glReadPixels' destination"))?;
        ctx.read_pixels(x, y, width, height, format, ty, &layout, out)
    });
}
