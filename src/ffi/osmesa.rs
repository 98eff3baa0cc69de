//! The OSMesa API, ABI-compatible with Mesa's libOSMesa.so.8: contexts that render into a
//! buffer the application owns.
#![allow(non_snake_case)]

use super::boundary::{c_slice_mut, c_str, guard, read_array, write_out};
/// The `OSMesaContext` handle type (shared with GLX).
pub use super::context_handle::OsMesaContext;
use super::context_handle::{
    self, current_handle, current_handle_ref, debug, live_context, release_current,
};
use super::types::*;
use super::types::{GL_FALSE, GL_TRUE};
use crate::framebuffer::{ColorBuffer, ColorStorage, PixelFormat};
use crate::gl::*;
use crate::state::MAX_VIEWPORT;

fn pixel_format(format: GLenum) -> Option<PixelFormat> {
    Some(match format {
        OSMESA_RGBA => PixelFormat::Rgba,
        OSMESA_BGRA => PixelFormat::Bgra,
        OSMESA_ARGB => PixelFormat::Argb,
        OSMESA_RGB => PixelFormat::Rgb,
        OSMESA_BGR => PixelFormat::Bgr,
        _ => return None,
    })
}

/// Depth bits as Mesa rounds them up to a buffer format: 0, 16, 24 or 32.
fn depth_format_bits(bits: GLint) -> u32 {
    match bits {
        i32::MIN..=0 => 0,
        1..=16 => 16,
        17..=24 => 24,
        _ => 32,
    }
}

/// A context of `format` with the depth bits Mesa would give, and an accumulation buffer
/// (16 bits per channel) when `accum_bits` > 0.
fn create(format: GLenum, depth_bits: GLint, accum_bits: GLint) -> *mut OsMesaContext {
    let Some(pf) = pixel_format(format) else {
        debug(&format!("OSMesaCreateContext: format {format:#x} is not supported (RGBA, BGRA, ARGB, RGB, BGR are)"));
        return std::ptr::null_mut();
    };
    context_handle::create(pf, format, depth_format_bits(depth_bits), accum_bits > 0)
}

#[no_mangle]
pub extern "C" fn OSMesaCreateContext(
    format: GLenum,
    _sharelist: *mut OsMesaContext,
) -> *mut OsMesaContext {
    guard("OSMesaCreateContext", || create(format, 24, 0))
}

#[no_mangle]
pub extern "C" fn OSMesaCreateContextExt(
    format: GLenum,
    depth_bits: GLint,
    stencil_bits: GLint,
    accum_bits: GLint,
    _sharelist: *mut OsMesaContext,
) -> *mut OsMesaContext {
    guard("OSMesaCreateContextExt", || {
        with_stencil(create(format, depth_bits, accum_bits), stencil_bits)
    })
}

/// Stencil bits as softgl gives them: the number asked for, at most 8 (Mesa rounds any
/// positive request up to 8).
fn stencil_format_bits(bits: GLint) -> u32 {
    bits.clamp(0, 8) as u32
}

/// Sets a new context's stencil bits (a null handle passes through).
fn with_stencil(handle: *mut OsMesaContext, bits: GLint) -> *mut OsMesaContext {
    if let Some(om) = live_context("OSMesaCreateContextExt", handle) {
        om.stencil_bits = stencil_format_bits(bits);
    }
    handle
}

/// Attribute list of (name, value) pairs ending with 0.
#[no_mangle]
pub unsafe extern "C" fn OSMesaCreateContextAttribs(
    attribs: *const GLint,
    _sharelist: *mut OsMesaContext,
) -> *mut OsMesaContext {
    guard("OSMesaCreateContextAttribs", || {
        let (mut format, mut depth, mut major, mut minor) = (OSMESA_RGBA, 24, 1, 0);
        let mut stencil = 0;
        let mut accum = 0;
        let mut profile = OSMESA_COMPAT_PROFILE;
        if !attribs.is_null() {
            for i in (0..).step_by(2).take(256) {
                // SAFETY: the list is terminated by 0 and holds pairs before that.
                let Some([name]) = (unsafe { read_array::<GLint, 1>(attribs.wrapping_add(i)) })
                else {
                    break;
                };
                if name == 0 {
                    break;
                }
                let value = unsafe { read_array::<GLint, 1>(attribs.wrapping_add(i + 1)) }
                    .map_or(0, |[v]| v);
                match name as u32 {
                    OSMESA_FORMAT => format = value as u32,
                    OSMESA_DEPTH_BITS => depth = value,
                    OSMESA_STENCIL_BITS => stencil = value,
                    OSMESA_ACCUM_BITS => accum = value,
                    OSMESA_PROFILE => profile = value as u32,
                    OSMESA_CONTEXT_MAJOR_VERSION => major = value,
                    OSMESA_CONTEXT_MINOR_VERSION => minor = value,
                    other => {
                        debug(&format!(
                            "OSMesaCreateContextAttribs: unknown attribute {other:#x}"
                        ));
                        return std::ptr::null_mut();
                    }
                }
            }
        }
        if profile != OSMESA_COMPAT_PROFILE
            || (major, minor) > crate::glx::context_attribs::MAX_VERSION
        {
            debug("OSMesaCreateContextAttribs: softgl offers a compatibility profile up to OpenGL 1.5");
            return std::ptr::null_mut();
        }
        with_stencil(create(format, depth, accum), stencil)
    })
}

#[no_mangle]
pub unsafe extern "C" fn OSMesaDestroyContext(handle: *mut OsMesaContext) {
    guard("OSMesaDestroyContext", || {
        context_handle::destroy("OSMesaDestroyContext", handle);
    })
}

/// (Re)wraps the bound buffer as the context's colour buffer after a bind or a pixel-store
/// change.
fn rebind(om: &mut OsMesaContext) -> bool {
    let Some((ptr, w, h)) = om.buffer else {
        return false;
    };
    let row_length = if om.row_length > 0 { om.row_length } else { w };
    let Some(len) = row_length
        .checked_mul(h)
        .and_then(|n| n.checked_mul(om.format.bytes_per_pixel()))
    else {
        return false;
    };
    // SAFETY: as with Mesa, the application promises the buffer holds row_length × height
    // pixels of the context's format and outlives the binding.
    let Ok(bytes) = (unsafe { c_slice_mut::<'static, u8>(ptr, len) }) else {
        return false;
    };
    match ColorBuffer::new(
        ColorStorage::External(bytes),
        w,
        h,
        om.format,
        row_length,
        om.y_up,
    ) {
        Some(cb) => {
            let (depth, stencil) = (om.depth_bits, om.stencil_bits);
            om.ctx().bind_drawable(cb, depth);
            om.ctx().bind_stencil(stencil);
            om.owned_size = None;
            true
        }
        None => false,
    }
}

#[no_mangle]
pub unsafe extern "C" fn OSMesaMakeCurrent(
    handle: *mut OsMesaContext,
    buffer: *mut GLvoid,
    ty: GLenum,
    width: GLsizei,
    height: GLsizei,
) -> GLboolean {
    guard("OSMesaMakeCurrent", || {
        if handle.is_null() && buffer.is_null() {
            // Mesa's way to release the current context.
            release_current();
            return GL_TRUE;
        }
        if handle.is_null() || buffer.is_null() || ty != GL_UNSIGNED_BYTE {
            debug("OSMesaMakeCurrent: needs a context, a buffer and GL_UNSIGNED_BYTE");
            return GL_FALSE;
        }
        if width < 1 || height < 1 || width > MAX_VIEWPORT || height > MAX_VIEWPORT {
            debug(&format!(
                "OSMesaMakeCurrent: size {width}×{height} outside 1…{MAX_VIEWPORT}"
            ));
            return GL_FALSE;
        }
        let Some(om) = live_context("OSMesaMakeCurrent", handle) else {
            return GL_FALSE;
        };
        // What the previous context drew reaches its buffer before the switch (as in Mesa).
        release_current();
        om.buffer = Some((buffer as *mut u8, width as usize, height as usize));
        if !rebind(om) {
            return GL_FALSE;
        }
        context_handle::make_current(om);
        GL_TRUE
    })
}

/// The current context's handle: an OSMesa or GLX one, or a GLUT window's (adopted).
#[no_mangle]
pub extern "C" fn OSMesaGetCurrentContext() -> *mut OsMesaContext {
    guard("OSMesaGetCurrentContext", current_handle)
}

fn with_current_handle<R>(f: impl FnOnce(&mut OsMesaContext) -> R) -> Option<R> {
    current_handle_ref().map(f)
}

#[no_mangle]
pub extern "C" fn OSMesaPixelStore(pname: GLint, value: GLint) {
    guard("OSMesaPixelStore", || {
        with_current_handle(|om| match pname as u32 {
            OSMESA_ROW_LENGTH if value >= 0 => {
                om.row_length = value as usize;
                rebind(om);
            }
            OSMESA_Y_UP => {
                om.y_up = value != 0;
                rebind(om);
            }
            _ => debug(&format!(
                "OSMesaPixelStore: bad parameter {pname:#x} = {value}"
            )),
        });
    })
}

#[no_mangle]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: GLint, value: *mut GLint) {
    guard("OSMesaGetIntegerv", || {
        with_current_handle(|om| {
            let (w, h) = om
                .buffer
                .map_or((0, 0), |(_, w, h)| (w as GLint, h as GLint));
            let v = match pname as u32 {
                OSMESA_WIDTH => w,
                OSMESA_HEIGHT => h,
                OSMESA_FORMAT => om.format_enum as GLint,
                OSMESA_TYPE => GL_UNSIGNED_BYTE as GLint,
                OSMESA_ROW_LENGTH => om.row_length as GLint,
                OSMESA_Y_UP => om.y_up as GLint,
                OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT => MAX_VIEWPORT,
                _ => return,
            };
            // SAFETY: room for one GLint, or NULL (nothing written).
            unsafe { write_out(value, &[v]) };
        });
    })
}

/// Writes through an optional out-pointer.
unsafe fn set<T: Copy>(p: *mut T, v: T) {
    // SAFETY: the caller passes a valid out-pointer or NULL.
    unsafe { write_out(p, &[v]) }
}

#[no_mangle]
pub unsafe extern "C" fn OSMesaGetDepthBuffer(
    handle: *mut OsMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    bytes_per_value: *mut GLint,
    buffer: *mut *mut GLvoid,
) -> GLboolean {
    guard("OSMesaGetDepthBuffer", || {
        let om = live_context("OSMesaGetDepthBuffer", handle);
        let depth = om.and_then(|om| {
            om.ctx().flush_raster();
            om.ctx().framebuffer.depth.as_mut()
        });
        // SAFETY: out-pointers from the application, or NULL.
        unsafe {
            match depth {
                Some(d) => {
                    set(width, d.width as GLint);
                    set(height, d.height as GLint);
                    // One u32 per pixel whatever the depth bits (values up to 2^bits − 1).
                    set(bytes_per_value, 4);
                    set(buffer, d.data.as_mut_ptr() as *mut GLvoid);
                    GL_TRUE
                }
                None => {
                    set(width, 0);
                    set(height, 0);
                    set(bytes_per_value, 0);
                    set(buffer, std::ptr::null_mut());
                    GL_FALSE
                }
            }
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn OSMesaGetColorBuffer(
    handle: *mut OsMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    format: *mut GLint,
    buffer: *mut *mut GLvoid,
) -> GLboolean {
    guard("OSMesaGetColorBuffer", || {
        let Some(om) = live_context("OSMesaGetColorBuffer", handle) else {
            return GL_FALSE;
        };
        om.ctx().flush_raster();
        // A GLX or GLUT window's context: the colour buffer softgl owns for it (RGBA).
        let owned = om.ctx().framebuffer.color.as_ref().map(|cb| {
            let ptr = cb.bytes().as_ptr() as *mut u8;
            (ptr, cb.width, cb.height)
        });
        let (ptr, w, h) = om.buffer.or(owned).unwrap_or((std::ptr::null_mut(), 0, 0));
        // SAFETY: out-pointers from the application, or NULL.
        unsafe {
            set(width, w as GLint);
            set(height, h as GLint);
            set(format, om.format_enum as GLint);
            set(buffer, ptr as *mut GLvoid);
        }
        gl_bool(!ptr.is_null())
    })
}

/// Every softgl entry point by name (generated from the headers by build.rs); NULL otherwise.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetProcAddress(name: *const libc::c_char) -> *const libc::c_void {
    guard("OSMesaGetProcAddress", || {
        // SAFETY: a NUL-terminated C string, or NULL.
        let name = unsafe { c_str(name) }?;
        super::proc_table::lookup(name.to_bytes()).map(|p| p as *const libc::c_void)
    })
    .unwrap_or(std::ptr::null())
}

/// Colours are always clamped in OpenGL 1.x; accepted for Mesa compatibility.
#[no_mangle]
pub extern "C" fn OSMesaColorClamp(_enable: GLboolean) {}

/// Mesa's post-processing filters are not offered; accepted and ignored.
#[no_mangle]
pub extern "C" fn OSMesaPostprocess(
    _handle: *mut OsMesaContext,
    _filter: *const libc::c_char,
    _enable: libc::c_uint,
) {
}
