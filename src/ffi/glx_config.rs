//! GLX's visuals and FBConfigs (glXChooseVisual, glXGetConfig, glXChooseFBConfig, …), the
//! version, extension and string queries, and GLX drawables (a GLXWindow is its X window;
//! pixmaps and pbuffers are refused). The configurations themselves are `crate::glx`'s.
#![allow(non_snake_case)]

use std::collections::HashMap;
use std::sync::Mutex;

use libc::{c_char, c_int, c_ulong};

use super::boundary::debug;
use super::boundary::{guard, read_array, write_out};
use super::xlib::{xlib, Display, XVisualInfo, Xid, Xlib};
use crate::glx::choose::{self, ListKind};
use crate::glx::configs::{self, Config, XVisual, CONFIGS};
use crate::glx::consts::*;
use crate::glx::strings;

/// An opaque GLXFBConfig: a pointer into [`CONFIGS`].
pub type FbConfig = *const Config;

/// The configuration behind a GLXFBConfig, None (with a debug note) for any other pointer.
pub fn config_of(name: &str, p: FbConfig) -> Option<&'static Config> {
    let found = CONFIGS.iter().find(|c| std::ptr::eq(*c, p));
    if found.is_none() {
        debug(&format!(
            "{name}: {p:?} is not a GLXFBConfig softgl returned (GLXBadFBConfig)"
        ));
    }
    found
}

/// Which configuration each XVisualInfo softgl handed out stands for (by address, then by
/// visual id: every configuration is shown with the same X visual).
#[derive(Default)]
struct Handed {
    by_address: HashMap<usize, i32>,
    by_visual: HashMap<c_ulong, i32>,
}

static HANDED: Mutex<Option<Handed>> = Mutex::new(None);

fn handed<R>(f: impl FnOnce(&mut Handed) -> R) -> R {
    f(HANDED
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .get_or_insert_with(Handed::default))
}

/// The configuration a visual from glXChooseVisual / glXGetVisualFromFBConfig stands for;
/// the default one for another usable visual.
///
/// # Safety
/// `vis` is NULL or an XVisualInfo.
pub unsafe fn config_for_visual(vis: *const XVisualInfo) -> &'static Config {
    // SAFETY: the caller's contract.
    let id = unsafe { read_array::<XVisualInfo, 1>(vis) }.map(|[v]| v.visualid);
    let chosen = handed(|h| {
        h.by_address
            .get(&(vis as usize))
            .or_else(|| h.by_visual.get(&id?))
            .copied()
    });
    chosen
        .and_then(configs::by_id)
        .unwrap_or_else(configs::default_config)
}

/// libX11 and a non-NULL display, or None with the reason on stderr (SOFTGL_DEBUG=1).
pub fn x_for(name: &str, dpy: *mut Display) -> Option<&'static Xlib> {
    if dpy.is_null() {
        debug(&format!("{name}: the Display is NULL (no X connection)"));
        return None;
    }
    xlib()
}

/// The X visual softgl presents through on `screen`.
fn screen_visual(name: &str, x: &Xlib, dpy: *mut Display, screen: c_int) -> Option<XVisual> {
    // SAFETY: a non-NULL Display from the program.
    let found = unsafe { x.find_visual(dpy, screen) };
    if found.is_none() {
        debug(&format!(
            "{name}: screen {screen} has no 24- or 32-bit TrueColor visual with 8-bit channels"
        ));
    }
    found.map(|v| XVisual {
        id: v.visualid,
        screen,
        depth: v.depth,
    })
}

fn default_screen(x: &Xlib, dpy: *mut Display) -> c_int {
    // SAFETY: a non-NULL Display from the program.
    unsafe { (x.default_screen)(dpy) }
}

/// An Xlib-allocated XVisualInfo for `config` (the program XFree's it), remembered.
fn hand_out(x: &Xlib, dpy: *mut Display, visual: XVisual, config: &Config) -> *mut XVisualInfo {
    // SAFETY: a non-NULL Display from the program.
    let info = unsafe { x.visual_info(dpy, visual.screen, visual.id as c_ulong) };
    if !info.is_null() {
        handed(|h| {
            h.by_address.insert(info as usize, config.id);
            h.by_visual.insert(visual.id as c_ulong, config.id);
        });
    }
    info
}

/// Reads the i-th int of a 0-terminated list (None for NULL).
fn list_reader(list: *const c_int) -> impl FnMut(usize) -> Option<i32> {
    move |i| {
        // SAFETY: the program's list, read up to (and including) its terminator.
        unsafe { read_array::<c_int, 1>(list.wrapping_add(i)) }.map(|[v]| v)
    }
}

#[no_mangle]
pub unsafe extern "C" fn glXChooseVisual(
    dpy: *mut Display,
    screen: c_int,
    attribs: *mut c_int,
) -> *mut XVisualInfo {
    guard("glXChooseVisual", || {
        let x = x_for("glXChooseVisual", dpy)?;
        let req = match choose::parse(ListKind::Visual, list_reader(attribs)) {
            Ok(r) => r,
            Err(why) => {
                debug(&format!("glXChooseVisual: {why}"));
                return None;
            }
        };
        let visual = screen_visual("glXChooseVisual", x, dpy, screen)?;
        let Some(config) = choose::choose(&req, visual).first().copied() else {
            debug("glXChooseVisual: no visual has every attribute asked for");
            return None;
        };
        Some(hand_out(x, dpy, visual, config))
    })
    .unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn glXGetConfig(
    dpy: *mut Display,
    vis: *mut XVisualInfo,
    attrib: c_int,
    value: *mut c_int,
) -> c_int {
    guard("glXGetConfig", || {
        let Some(x) = x_for("glXGetConfig", dpy) else {
            return GLX_BAD_SCREEN;
        };
        // SAFETY: the program's XVisualInfo, or NULL.
        let Some([info]) = (unsafe { read_array::<XVisualInfo, 1>(vis) }) else {
            return GLX_BAD_VISUAL;
        };
        let Some(visual) = screen_visual("glXGetConfig", x, dpy, info.screen) else {
            return GLX_BAD_SCREEN;
        };
        if visual.id != info.visualid {
            // Not a visual softgl renders for: GLX_USE_GL is False, the rest is undefined.
            if attrib == GLX_USE_GL {
                unsafe { write_out(value, &[0]) };
                return 0;
            }
            return GLX_BAD_VISUAL;
        }
        match unsafe { config_for_visual(vis) }.attrib(attrib, visual) {
            Some(v) => {
                // SAFETY: room for one int, or NULL.
                unsafe { write_out(value, &[v]) };
                0
            }
            None => GLX_BAD_ATTRIBUTE,
        }
    })
}

/// A malloc'd array of configurations (XFree frees it), its length in `n`.
unsafe fn config_array(found: &[&'static Config], n: *mut c_int) -> *mut FbConfig {
    // SAFETY: room for one int, or NULL.
    unsafe { write_out(n, &[found.len() as c_int]) };
    if found.is_empty() {
        return std::ptr::null_mut();
    }
    // SAFETY: a fresh allocation of `found.len()` pointers, filled before it is returned.
    unsafe {
        let array = libc::malloc(std::mem::size_of_val(found)) as *mut FbConfig;
        if array.is_null() {
            write_out(n, &[0]);
            return array;
        }
        let pointers: Vec<FbConfig> = found.iter().map(|c| *c as FbConfig).collect();
        std::ptr::copy_nonoverlapping(pointers.as_ptr(), array, pointers.len());
        array
    }
}

#[no_mangle]
pub unsafe extern "C" fn glXChooseFBConfig(
    dpy: *mut Display,
    screen: c_int,
    attribs: *const c_int,
    n: *mut c_int,
) -> *mut FbConfig {
    guard("glXChooseFBConfig", || {
        unsafe { write_out(n, &[0]) };
        let x = x_for("glXChooseFBConfig", dpy)?;
        let visual = screen_visual("glXChooseFBConfig", x, dpy, screen)?;
        let req = match choose::parse(ListKind::FbConfig, list_reader(attribs)) {
            Ok(r) => r,
            Err(why) => {
                debug(&format!("glXChooseFBConfig: {why}"));
                return None;
            }
        };
        Some(unsafe { config_array(&choose::choose(&req, visual), n) })
    })
    .unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn glXGetFBConfigs(
    dpy: *mut Display,
    screen: c_int,
    n: *mut c_int,
) -> *mut FbConfig {
    guard("glXGetFBConfigs", || {
        unsafe { write_out(n, &[0]) };
        let x = x_for("glXGetFBConfigs", dpy)?;
        screen_visual("glXGetFBConfigs", x, dpy, screen)?;
        let all: Vec<&'static Config> = CONFIGS.iter().collect();
        Some(unsafe { config_array(&all, n) })
    })
    .unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn glXGetFBConfigAttrib(
    dpy: *mut Display,
    config: FbConfig,
    attrib: c_int,
    value: *mut c_int,
) -> c_int {
    guard("glXGetFBConfigAttrib", || {
        let Some(x) = x_for("glXGetFBConfigAttrib", dpy) else {
            return GLX_BAD_SCREEN;
        };
        let Some(config) = config_of("glXGetFBConfigAttrib", config) else {
            return GLX_BAD_VISUAL;
        };
        let screen = default_screen(x, dpy);
        let Some(visual) = screen_visual("glXGetFBConfigAttrib", x, dpy, screen) else {
            return GLX_BAD_SCREEN;
        };
        match config.attrib(attrib, visual) {
            Some(v) => {
                unsafe { write_out(value, &[v]) };
                0
            }
            None => {
                debug(&format!(
                    "glXGetFBConfigAttrib: unknown attribute {attrib:#x}"
                ));
                GLX_BAD_ATTRIBUTE
            }
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXGetVisualFromFBConfig(
    dpy: *mut Display,
    config: FbConfig,
) -> *mut XVisualInfo {
    guard("glXGetVisualFromFBConfig", || {
        let x = x_for("glXGetVisualFromFBConfig", dpy)?;
        let config = config_of("glXGetVisualFromFBConfig", config)?;
        let visual = screen_visual("glXGetVisualFromFBConfig", x, dpy, default_screen(x, dpy))?;
        Some(hand_out(x, dpy, visual, config))
    })
    .unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn glXQueryVersion(
    dpy: *mut Display,
    major: *mut c_int,
    minor: *mut c_int,
) -> c_int {
    guard("glXQueryVersion", || {
        x_for("glXQueryVersion", dpy)?;
        unsafe {
            write_out(major, &[strings::VERSION.0]);
            write_out(minor, &[strings::VERSION.1]);
        }
        Some(())
    })
    .is_some() as c_int
}

/// True on any display: softgl's GLX needs nothing from the server. The bases are the
/// server's own GLX extension's, where it has one (0 otherwise).
#[no_mangle]
pub unsafe extern "C" fn glXQueryExtension(
    dpy: *mut Display,
    error_base: *mut c_int,
    event_base: *mut c_int,
) -> c_int {
    guard("glXQueryExtension", || {
        let x = x_for("glXQueryExtension", dpy)?;
        let (mut opcode, mut event, mut error) = (0, 0, 0);
        // SAFETY: a non-NULL Display, locals for the out-values.
        if unsafe { (x.query_extension)(dpy, c"GLX".as_ptr(), &mut opcode, &mut event, &mut error) }
            == 0
        {
            (event, error) = (0, 0);
        }
        unsafe {
            write_out(error_base, &[error]);
            write_out(event_base, &[event]);
        }
        Some(())
    })
    .is_some() as c_int
}

fn string_for(name: &str, dpy: *mut Display, which: c_int) -> *const c_char {
    guard(name, || {
        x_for(name, dpy)?;
        strings::string(which).map(|s| s.as_ptr() as *const c_char)
    })
    .unwrap_or(std::ptr::null())
}

#[no_mangle]
pub unsafe extern "C" fn glXQueryExtensionsString(
    dpy: *mut Display,
    _screen: c_int,
) -> *const c_char {
    string_for("glXQueryExtensionsString", dpy, GLX_EXTENSIONS)
}

#[no_mangle]
pub unsafe extern "C" fn glXGetClientString(dpy: *mut Display, name: c_int) -> *const c_char {
    string_for("glXGetClientString", dpy, name)
}

#[no_mangle]
pub unsafe extern "C" fn glXQueryServerString(
    dpy: *mut Display,
    _screen: c_int,
    name: c_int,
) -> *const c_char {
    string_for("glXQueryServerString", dpy, name)
}

/// A GLXWindow is the X window itself (every configuration renders to windows).
#[no_mangle]
pub unsafe extern "C" fn glXCreateWindow(
    dpy: *mut Display,
    config: FbConfig,
    window: Xid,
    _attribs: *const c_int,
) -> Xid {
    guard("glXCreateWindow", || {
        x_for("glXCreateWindow", dpy)?;
        config_of("glXCreateWindow", config)?;
        Some(window)
    })
    .unwrap_or(0)
}

/// The window's MIT-SHM segment (if softgl made one) goes with it.
#[no_mangle]
pub unsafe extern "C" fn glXDestroyWindow(dpy: *mut Display, window: Xid) {
    guard("glXDestroyWindow", || {
        if let Some(x) = x_for("glXDestroyWindow", dpy) {
            // SAFETY: the program's open Display.
            unsafe { super::xshm::forget_window(x, dpy, window) };
        }
    })
}

fn refuse_pixmap(name: &str) -> Xid {
    debug(&format!("{name}: softgl renders to windows only (no GLX pixmaps); use OSMesa for offscreen pictures"));
    0
}

#[no_mangle]
pub unsafe extern "C" fn glXCreatePixmap(
    _dpy: *mut Display,
    _config: FbConfig,
    _pixmap: Xid,
    _attribs: *const c_int,
) -> Xid {
    guard("glXCreatePixmap", || refuse_pixmap("glXCreatePixmap"))
}

#[no_mangle]
pub unsafe extern "C" fn glXCreateGLXPixmap(
    _dpy: *mut Display,
    _vis: *mut XVisualInfo,
    _pixmap: Xid,
) -> Xid {
    guard("glXCreateGLXPixmap", || refuse_pixmap("glXCreateGLXPixmap"))
}

#[no_mangle]
pub extern "C" fn glXDestroyPixmap(_dpy: *mut Display, _pixmap: Xid) {}

#[no_mangle]
pub extern "C" fn glXDestroyGLXPixmap(_dpy: *mut Display, _pixmap: Xid) {}
