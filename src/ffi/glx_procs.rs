//! glXGetProcAddress and glXGetProcAddressARB: softgl's GLX functions by name (the list
//! below), then every GL, OSMesa and softgl entry point (proc_table).
#![allow(non_snake_case)]

use libc::{c_uchar, c_void};

use super::boundary::{c_str, guard};
use super::glx_config::*;
use super::glx_context::*;

/// The GLX entry point called `name`.
fn glx_lookup(name: &[u8]) -> Option<*const ()> {
    Some(match name {
        b"glXChooseFBConfig" => glXChooseFBConfig as *const (),
        b"glXChooseVisual" => glXChooseVisual as *const (),
        b"glXCopyContext" => glXCopyContext as *const (),
        b"glXCreateContext" => glXCreateContext as *const (),
        b"glXCreateContextAttribsARB" => glXCreateContextAttribsARB as *const (),
        b"glXCreateGLXPixmap" => glXCreateGLXPixmap as *const (),
        b"glXCreateNewContext" => glXCreateNewContext as *const (),
        b"glXCreatePixmap" => glXCreatePixmap as *const (),
        b"glXCreateWindow" => glXCreateWindow as *const (),
        b"glXDestroyContext" => glXDestroyContext as *const (),
        b"glXDestroyGLXPixmap" => glXDestroyGLXPixmap as *const (),
        b"glXDestroyPixmap" => glXDestroyPixmap as *const (),
        b"glXDestroyWindow" => glXDestroyWindow as *const (),
        b"glXGetClientString" => glXGetClientString as *const (),
        b"glXGetConfig" => glXGetConfig as *const (),
        b"glXGetCurrentContext" => glXGetCurrentContext as *const (),
        b"glXGetCurrentDisplay" => glXGetCurrentDisplay as *const (),
        b"glXGetCurrentDrawable" => glXGetCurrentDrawable as *const (),
        b"glXGetCurrentReadDrawable" => glXGetCurrentReadDrawable as *const (),
        b"glXGetFBConfigAttrib" => glXGetFBConfigAttrib as *const (),
        b"glXGetFBConfigs" => glXGetFBConfigs as *const (),
        b"glXGetSwapIntervalMESA" => glXGetSwapIntervalMESA as *const (),
        b"glXGetVisualFromFBConfig" => glXGetVisualFromFBConfig as *const (),
        b"glXIsDirect" => glXIsDirect as *const (),
        b"glXMakeContextCurrent" => glXMakeContextCurrent as *const (),
        b"glXMakeCurrent" => glXMakeCurrent as *const (),
        b"glXQueryContext" => glXQueryContext as *const (),
        b"glXQueryDrawable" => glXQueryDrawable as *const (),
        b"glXQueryExtension" => glXQueryExtension as *const (),
        b"glXQueryExtensionsString" => glXQueryExtensionsString as *const (),
        b"glXQueryServerString" => glXQueryServerString as *const (),
        b"glXQueryVersion" => glXQueryVersion as *const (),
        b"glXSwapBuffers" => glXSwapBuffers as *const (),
        b"glXSwapIntervalEXT" => glXSwapIntervalEXT as *const (),
        b"glXSwapIntervalMESA" => glXSwapIntervalMESA as *const (),
        b"glXSwapIntervalSGI" => glXSwapIntervalSGI as *const (),
        b"glXWaitGL" => glXWaitGL as *const (),
        b"glXWaitX" => glXWaitX as *const (),
        b"glXGetProcAddress" => glXGetProcAddress as *const (),
        b"glXGetProcAddressARB" => glXGetProcAddressARB as *const (),
        _ => return None,
    })
}

fn lookup(name: *const c_uchar) -> *const c_void {
    guard("glXGetProcAddress", || {
        // SAFETY: a NUL-terminated C string, or NULL.
        let name = unsafe { c_str(name as *const libc::c_char) }?.to_bytes();
        glx_lookup(name)
            .or_else(|| super::proc_table::lookup(name))
            .map(|p| p as *const c_void)
    })
    .unwrap_or(std::ptr::null())
}

/// NULL for a name softgl does not implement (GLX allows any value; NULL lets a program see
/// what is missing).
#[no_mangle]
pub unsafe extern "C" fn glXGetProcAddress(name: *const c_uchar) -> *const c_void {
    lookup(name)
}

#[no_mangle]
pub unsafe extern "C" fn glXGetProcAddressARB(name: *const c_uchar) -> *const c_void {
    lookup(name)
}
