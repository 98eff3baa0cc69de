//! GLX contexts: creation (glXCreateContext, glXCreateNewContext,
//! glXCreateContextAttribsARB), make-current, swap and presentation, and the "current"
//! queries. A GLX context is a context handle (context_handle.rs) with a softgl-owned colour
//! buffer sized to its window; presenting packs that buffer into the window's pixel format
//! and puts it on the program's Display, through MIT-SHM or with XPutImage (xshm.rs).
#![allow(non_snake_case)]

use libc::{c_int, c_uint};

use super::boundary::{guard, read_array, write_out};
use super::context_handle::{
    self, bind_owned_buffer, current_handle, debug, explicit_current, live_context,
    release_current, OsMesaContext,
};
use super::glx_binding::GlxBinding;
use super::glx_config::{config_for_visual, config_of, x_for, FbConfig};
use super::xlib::{xlib, Display, XVisualInfo, Xid};
use super::xshm;
use crate::framebuffer::PixelFormat;
use crate::gl::OSMESA_RGBA;
use crate::glx::configs::Config;
use crate::glx::consts::*;
use crate::glx::{context_attribs, present};

pub type GlxContext = *mut OsMesaContext;

fn create(name: &str, dpy: *mut Display, config: &'static Config, share: GlxContext) -> GlxContext {
    if x_for(name, dpy).is_none() {
        return std::ptr::null_mut();
    }
    if !share.is_null() {
        debug(&format!(
            "{name}: display lists and textures are not shared between contexts"
        ));
    }
    let handle = context_handle::create(
        PixelFormat::Rgba,
        OSMESA_RGBA,
        config.depth_bits,
        config.accum_bits > 0,
    );
    if let Some(om) = live_context(name, handle) {
        om.stencil_bits = config.stencil_bits;
        om.glx = Some(GlxBinding {
            config,
            display: std::ptr::null_mut(),
            draw: 0,
            read: 0,
            window: None,
            swap_interval: 1,
            scratch: Vec::new(),
        });
    }
    handle
}

#[no_mangle]
pub unsafe extern "C" fn glXCreateContext(
    dpy: *mut Display,
    vis: *mut XVisualInfo,
    share: GlxContext,
    _direct: c_int,
) -> GlxContext {
    guard("glXCreateContext", || {
        if vis.is_null() {
            debug("glXCreateContext: the visual is NULL");
            return std::ptr::null_mut();
        }
        create(
            "glXCreateContext",
            dpy,
            unsafe { config_for_visual(vis) },
            share,
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXCreateNewContext(
    dpy: *mut Display,
    config: FbConfig,
    render_type: c_int,
    share: GlxContext,
    _direct: c_int,
) -> GlxContext {
    guard("glXCreateNewContext", || {
        let Some(config) = config_of("glXCreateNewContext", config) else {
            return std::ptr::null_mut();
        };
        if render_type != GLX_RGBA_TYPE {
            debug("glXCreateNewContext: only GLX_RGBA_TYPE contexts are offered (BadMatch)");
            return std::ptr::null_mut();
        }
        create("glXCreateNewContext", dpy, config, share)
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXCreateContextAttribsARB(
    dpy: *mut Display,
    config: FbConfig,
    share: GlxContext,
    _direct: c_int,
    attribs: *const c_int,
) -> GlxContext {
    guard("glXCreateContextAttribsARB", || {
        let Some(config) = config_of("glXCreateContextAttribsARB", config) else {
            return std::ptr::null_mut();
        };
        let read = |i: usize| {
            if attribs.is_null() {
                return Some(0);
            }
            // SAFETY: the program's 0-terminated list, read up to its terminator.
            unsafe { read_array::<c_int, 1>(attribs.wrapping_add(i)) }.map(|[v]| v)
        };
        if let Err(why) = context_attribs::check(read) {
            debug(&format!("glXCreateContextAttribsARB: {why} (BadMatch)"));
            return std::ptr::null_mut();
        }
        create("glXCreateContextAttribsARB", dpy, config, share)
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXDestroyContext(_dpy: *mut Display, ctx: GlxContext) {
    guard("glXDestroyContext", || {
        let bound = live_context("glXDestroyContext", ctx)
            .and_then(|om| om.glx.as_ref())
            .map(|g| (g.display, g.draw));
        if let (Some(x), Some((dpy, draw))) = (xlib(), bound) {
            if !dpy.is_null() && draw != 0 {
                // SAFETY: the Display the context was made current with (its segments are
                // already gone if it was closed).
                unsafe { xshm::forget_window(x, dpy, draw) };
            }
        }
        context_handle::destroy("glXDestroyContext", ctx);
    })
}

/// Presents a single-buffered GLX context's frame (what glFlush, glFinish and a context
/// switch do for such windows).
fn present_if_single_buffered(om: &mut OsMesaContext) {
    if om.glx.as_ref().is_some_and(|g| !g.config.double_buffer) {
        present(om);
    }
}

/// Copies the context's frame into its window, then follows the window's size.
fn present(om: &mut OsMesaContext) {
    let Some(x) = xlib() else { return };
    let Some(glx) = om.glx.as_mut() else { return };
    let (dpy, draw) = (glx.display, glx.draw);
    if dpy.is_null() || draw == 0 {
        return;
    }
    let mut pixels = std::mem::take(&mut glx.scratch);
    let window = glx.window;
    om.ctx().flush_raster();
    let Some(cb) = om.ctx().framebuffer.color.as_ref() else {
        return;
    };
    let (w, h) = (cb.width, cb.height);
    if let Some((geometry, shifts)) = window.and_then(|g| Some((g, present::shifts(g.masks)?))) {
        // SAFETY: the program's open Display and its window; w×h RGBA pixels.
        unsafe {
            xshm::put_frame(
                x,
                dpy,
                draw,
                &geometry,
                shifts,
                &cb.bytes()[..w * h * 4],
                (w, h),
                &mut pixels,
            )
        };
    }
    // SAFETY: as above.
    let now = unsafe { x.window_geometry(dpy, draw) };
    if let Some(g) = now {
        if (g.width, g.height) != (w, h) {
            bind_owned_buffer(om, g.width, g.height);
        }
    }
    if let Some(glx) = om.glx.as_mut() {
        glx.scratch = pixels;
        glx.window = now.or(glx.window);
    }
}

/// glFlush / glFinish (after they ran): a single-buffered window shows what was drawn.
pub fn after_flush(name: &str) {
    guard(name, || {
        if let Some(om) = explicit_current() {
            present_if_single_buffered(om);
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXMakeContextCurrent(
    dpy: *mut Display,
    draw: Xid,
    read: Xid,
    ctx: GlxContext,
) -> c_int {
    guard("glXMakeContextCurrent", || {
        make_current("glXMakeContextCurrent", dpy, draw, read, ctx) as c_int
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXMakeCurrent(
    dpy: *mut Display,
    drawable: Xid,
    ctx: GlxContext,
) -> c_int {
    guard("glXMakeCurrent", || {
        make_current("glXMakeCurrent", dpy, drawable, drawable, ctx) as c_int
    })
}

fn make_current(name: &str, dpy: *mut Display, draw: Xid, read: Xid, ctx: GlxContext) -> bool {
    if let Some(old) = explicit_current() {
        present_if_single_buffered(old);
    }
    if ctx.is_null() {
        if draw != 0 || read != 0 {
            debug(&format!("{name}: a drawable with no context (BadMatch)"));
            return false;
        }
        release_current();
        return true;
    }
    let Some(x) = x_for(name, dpy) else {
        return false;
    };
    let Some(om) = live_context(name, ctx) else {
        return false;
    };
    if om.glx.is_none() {
        debug(&format!(
            "{name}: {ctx:?} is an OSMesa or GLUT context, not a GLX one"
        ));
        return false;
    }
    if draw == 0 {
        debug(&format!("{name}: a context with no drawable (BadMatch)"));
        return false;
    }
    if read != draw {
        debug(&format!(
            "{name}: a separate read drawable is not offered: reads come from the draw drawable"
        ));
    }
    // SAFETY: the program's open Display.
    let Some(window) = (unsafe { x.window_geometry(dpy, draw) }) else {
        debug(&format!(
            "{name}: drawable {draw:#x} is not a window (GLXBadDrawable)"
        ));
        return false;
    };
    if present::shifts(window.masks).is_none() || window.depth < 24 {
        debug(&format!(
            "{name}: window {draw:#x} is not 24/32-bit TrueColor with 8-bit channels (BadMatch)"
        ));
        return false;
    }
    if !bind_owned_buffer(om, window.width, window.height) {
        return false;
    }
    if let Some(glx) = om.glx.as_mut() {
        (glx.display, glx.draw, glx.read, glx.window) = (dpy, draw, read, Some(window));
    }
    context_handle::make_current(om);
    true
}

#[no_mangle]
pub unsafe extern "C" fn glXSwapBuffers(dpy: *mut Display, drawable: Xid) {
    guard("glXSwapBuffers", || {
        match explicit_current() {
            Some(om) if om.glx.as_ref().is_some_and(|g| g.display == dpy && g.draw == drawable) => {
                present(om)
            }
            _ => debug(&format!("glXSwapBuffers: drawable {drawable:#x} is not current on this thread (nothing to swap)")),
        }
    })
}

/// The current GLX binding, if a GLX context is current.
fn current_glx<'a>() -> Option<&'a mut GlxBinding> {
    explicit_current()?.glx.as_mut()
}

/// The current context: a GLX, OSMesa or GLUT window's (adopted) handle.
#[no_mangle]
pub extern "C" fn glXGetCurrentContext() -> GlxContext {
    guard("glXGetCurrentContext", current_handle)
}

#[no_mangle]
pub extern "C" fn glXGetCurrentDrawable() -> Xid {
    guard("glXGetCurrentDrawable", || {
        current_glx().map_or(0, |g| g.draw)
    })
}

#[no_mangle]
pub extern "C" fn glXGetCurrentReadDrawable() -> Xid {
    guard("glXGetCurrentReadDrawable", || {
        current_glx().map_or(0, |g| g.read)
    })
}

#[no_mangle]
pub extern "C" fn glXGetCurrentDisplay() -> *mut Display {
    guard("glXGetCurrentDisplay", || {
        current_glx().map_or(std::ptr::null_mut(), |g| g.display)
    })
}

/// softgl renders in the program's process: every context is direct.
#[no_mangle]
pub unsafe extern "C" fn glXIsDirect(_dpy: *mut Display, ctx: GlxContext) -> c_int {
    guard("glXIsDirect", || {
        live_context("glXIsDirect", ctx).is_some() as c_int
    })
}

#[no_mangle]
pub extern "C" fn glXWaitGL() {
    guard("glXWaitGL", || {
        if let Some(om) = explicit_current() {
            om.ctx().flush_raster();
            present_if_single_buffered(om);
        }
    })
}

#[no_mangle]
pub extern "C" fn glXWaitX() {
    guard("glXWaitX", || {
        if let (Some(x), Some(g)) = (xlib(), current_glx()) {
            // SAFETY: the display the current context was made current with.
            unsafe { (x.sync)(g.display, 0) };
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXQueryContext(
    _dpy: *mut Display,
    ctx: GlxContext,
    attrib: c_int,
    value: *mut c_int,
) -> c_int {
    guard("glXQueryContext", || {
        let Some(glx) = live_context("glXQueryContext", ctx).and_then(|om| om.glx.as_ref()) else {
            return GLX_BAD_CONTEXT;
        };
        let v = match attrib {
            GLX_FBCONFIG_ID => glx.config.id,
            GLX_RENDER_TYPE => GLX_RGBA_TYPE,
            GLX_SCREEN => 0,
            _ => return GLX_BAD_ATTRIBUTE,
        };
        unsafe { write_out(value, &[v]) };
        0
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXQueryDrawable(
    dpy: *mut Display,
    drawable: Xid,
    attrib: c_int,
    value: *mut c_uint,
) -> c_int {
    guard("glXQueryDrawable", || {
        let Some(x) = x_for("glXQueryDrawable", dpy) else {
            return 0;
        };
        let bound = current_glx().filter(|g| g.draw == drawable);
        let v = match attrib {
            GLX_WIDTH | GLX_HEIGHT => {
                // SAFETY: the program's open Display.
                let Some(g) = (unsafe { x.window_geometry(dpy, drawable) }) else {
                    return 0;
                };
                (if attrib == GLX_WIDTH {
                    g.width
                } else {
                    g.height
                }) as c_uint
            }
            GLX_PRESERVED_CONTENTS | GLX_LARGEST_PBUFFER => 0,
            GLX_FBCONFIG_ID => bound.map_or(0, |g| g.config.id) as c_uint,
            GLX_SWAP_INTERVAL_EXT => bound.map_or(0, |g| g.swap_interval) as c_uint,
            GLX_MAX_SWAP_INTERVAL_EXT => MAX_SWAP_INTERVAL as c_uint,
            _ => {
                debug(&format!("glXQueryDrawable: unknown attribute {attrib:#x}"));
                return 0;
            }
        };
        unsafe { write_out(value, &[v]) };
        0
    })
}

/// Copying state between contexts is not offered: refused with a note, nothing copied.
#[no_mangle]
pub unsafe extern "C" fn glXCopyContext(
    _dpy: *mut Display,
    _src: GlxContext,
    _dst: GlxContext,
    _mask: libc::c_ulong,
) {
    debug("glXCopyContext: copying state between contexts is not implemented (BadMatch; nothing copied)");
}

/// The largest swap interval recorded (softgl never waits for a vertical blank).
const MAX_SWAP_INTERVAL: c_int = 8;

/// Records the current context's swap interval: 0, or GLX_BAD_VALUE for an interval out
/// of range, GLX_BAD_CONTEXT with no GLX context current.
fn set_swap_interval(name: &str, interval: c_int, allow_zero: bool) -> c_int {
    if interval < 0 || (interval == 0 && !allow_zero) || interval > MAX_SWAP_INTERVAL {
        debug(&format!(
            "{name}: interval {interval} out of range (GLX_BAD_VALUE)"
        ));
        return GLX_BAD_VALUE;
    }
    match current_glx() {
        Some(g) => {
            g.swap_interval = interval;
            0
        }
        None => {
            debug(&format!(
                "{name}: no GLX context is current (GLX_BAD_CONTEXT)"
            ));
            GLX_BAD_CONTEXT
        }
    }
}

#[no_mangle]
pub unsafe extern "C" fn glXSwapIntervalEXT(_dpy: *mut Display, _drawable: Xid, interval: c_int) {
    guard("glXSwapIntervalEXT", || {
        set_swap_interval("glXSwapIntervalEXT", interval, true);
    })
}

#[no_mangle]
pub extern "C" fn glXSwapIntervalMESA(interval: c_uint) -> c_int {
    guard("glXSwapIntervalMESA", || {
        let interval = interval.min(c_int::MAX as c_uint) as c_int;
        set_swap_interval("glXSwapIntervalMESA", interval, true)
    })
}

#[no_mangle]
pub extern "C" fn glXGetSwapIntervalMESA() -> c_int {
    guard("glXGetSwapIntervalMESA", || {
        current_glx().map_or(0, |g| g.swap_interval)
    })
}

#[no_mangle]
pub extern "C" fn glXSwapIntervalSGI(interval: c_int) -> c_int {
    guard("glXSwapIntervalSGI", || {
        set_swap_interval("glXSwapIntervalSGI", interval, false)
    })
}
