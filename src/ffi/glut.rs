//! The GLUT entry points (include/GL/glut.h, freeglut_ext.h): C strings, argv and callback
//! pointers in, calls into the headless GLUT of `crate::glut` out.
#![allow(non_snake_case)]

use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

use libc::{c_char, c_int, c_uint, c_void};

use super::entry::with_context;
use super::glu::GlEmitter;
use super::types::*;
use crate::glut::callbacks::{IntFn, KeyFn, MouseFn, SizeFn, Slot, SpecialFn, VoidFn};
use crate::glut::geometry::{polyhedra, round, teapot, Mesh};
use crate::glut::settings::{Settings, PNG_VAR};
use crate::glut::state::{with, Menu};
use crate::glut::window::Window;
use crate::glut::{frames, main_loop, query};

/// Runs `f` with panics caught (they must not unwind into C).
fn guarded<R>(name: &str, fallback: R, f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|_| {
        eprintln!("softgl: internal error in {name} (a bug in softgl; the call was ignored)");
        fallback
    })
}

/// freeglut ends a program that calls GLUT before glutInit; so does this, with its message.
fn require_init(name: &str) {
    if !with(|g| g.initialized) {
        eprintln!("softgl: GLUT: function <{name}> called without first calling 'glutInit'.");
        std::process::exit(1);
    }
}

/// A C string argument as Rust text (lossy), "" for NULL.
unsafe fn text(s: *const c_char) -> String {
    if s.is_null() {
        return String::new();
    }
    // SAFETY: a NUL-terminated string from the program.
    unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned()
}

// ---- Initialisation -----------------------------------------------------------------

/// An optional (width, height) and an optional (x, y).
type Geometry = (Option<(i32, i32)>, Option<(i32, i32)>);

/// `-geometry WxH+X+Y` (any part optional): size and position.
fn parse_geometry(g: &str) -> Geometry {
    let (size_part, pos_part) = match g.find(['+', '-']) {
        Some(i) => g.split_at(i),
        None => (g, ""),
    };
    let size = crate::glut::settings::parse_size(size_part);
    let mut numbers = Vec::new();
    let mut rest = pos_part;
    while let Some(sign) = rest.chars().next() {
        let body = &rest[1..];
        let end = body.find(['+', '-']).unwrap_or(body.len());
        let Ok(n) = body[..end].parse::<i32>() else {
            break;
        };
        numbers.push(if sign == '-' { -n } else { n });
        rest = &body[end..];
    }
    let position = (numbers.len() == 2).then(|| (numbers[0], numbers[1]));
    (size, position)
}

/// Removes freeglut's own options from argv (as freeglut does), applying -geometry.
unsafe fn take_glut_options(argcp: *mut c_int, argv: *mut *mut c_char) {
    if argcp.is_null() || argv.is_null() {
        return;
    }
    // SAFETY: argc entries of argv, as main() received them.
    let argc = unsafe { *argcp }.max(0) as usize;
    let args: Vec<*mut c_char> = (0..argc).map(|i| unsafe { *argv.add(i) }).collect();
    let mut kept = Vec::with_capacity(argc);
    let mut i = 0;
    while i < args.len() {
        let arg = unsafe { text(args[i]) };
        match arg.as_str() {
            "-display" | "-geometry" if i > 0 && i + 1 < args.len() => {
                if arg == "-geometry" {
                    let (size, position) = parse_geometry(&unsafe { text(args[i + 1]) });
                    with(|g| {
                        if let Some(s) = size {
                            g.init_size = s;
                        }
                        if let Some(p) = position {
                            g.init_position = p;
                        }
                    });
                }
                i += 2;
            }
            "-direct" | "-indirect" | "-iconic" | "-gldebug" | "-sync" if i > 0 => i += 1,
            _ => {
                kept.push(args[i]);
                i += 1;
            }
        }
    }
    for (k, &a) in kept.iter().enumerate() {
        // SAFETY: compacting within argv's own entries.
        unsafe { *argv.add(k) = a };
    }
    if kept.len() < argc {
        unsafe { *argv.add(kept.len()) = std::ptr::null_mut() };
    }
    unsafe { *argcp = kept.len() as c_int };
}

#[no_mangle]
pub unsafe extern "C" fn glutInit(argcp: *mut c_int, argv: *mut *mut c_char) {
    if with(|g| g.initialized) {
        eprintln!("softgl: GLUT: illegal glutInit() reinitialization attempt (ignored)");
        return;
    }
    let settings = match Settings::from_env() {
        Ok(s) => s,
        Err(e) => {
            eprintln!("softgl: GLUT: {e}");
            std::process::exit(1);
        }
    };
    unsafe { take_glut_options(argcp, argv) };
    guarded("glutInit", (), || {
        with(|g| {
            g.initialized = true;
            g.script = settings.events.iter().copied().collect();
            if let Some(size) = settings.size {
                g.init_size = size;
            }
            g.settings = settings;
        });
        // GLUT writes the frames now; SOFTGL_PNG's pictures at glFinish would repeat them.
        std::env::remove_var(PNG_VAR);
    })
}

#[no_mangle]
pub extern "C" fn glutInitWindowPosition(x: c_int, y: c_int) {
    with(|g| g.init_position = (x, y));
}

#[no_mangle]
pub extern "C" fn glutInitWindowSize(width: c_int, height: c_int) {
    with(|g| {
        if g.settings.size.is_none() && width > 0 && height > 0 {
            g.init_size = (width, height);
        }
    });
}

#[no_mangle]
pub extern "C" fn glutInitDisplayMode(mode: c_uint) {
    with(|g| g.init_mode = mode);
}

/// Display strings are accepted; the mode bits stay as they were.
#[no_mangle]
pub extern "C" fn glutInitDisplayString(_mode: *const c_char) {}

#[no_mangle]
pub extern "C" fn glutInitContextVersion(_major: c_int, _minor: c_int) {}

#[no_mangle]
pub extern "C" fn glutInitContextFlags(_flags: c_int) {}

#[no_mangle]
pub extern "C" fn glutInitContextProfile(_profile: c_int) {}

#[no_mangle]
pub extern "C" fn glutMainLoop() {
    require_init("glutMainLoop");
    main_loop::run();
}

#[no_mangle]
pub extern "C" fn glutMainLoopEvent() {
    require_init("glutMainLoopEvent");
    main_loop::run_once();
}

#[no_mangle]
pub extern "C" fn glutLeaveMainLoop() {
    with(|g| g.leave = true);
}

#[no_mangle]
pub extern "C" fn glutExit() {
    std::process::exit(0);
}

#[no_mangle]
pub extern "C" fn glutSetOption(what: GLenum, value: c_int) {
    if what == crate::gl::GLUT_ACTION_ON_WINDOW_CLOSE {
        with(|g| g.action_on_close = value);
    }
}

// ---- Windows ------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn glutCreateWindow(title: *const c_char) -> c_int {
    require_init("glutCreateWindow");
    let title = unsafe { text(title) };
    guarded("glutCreateWindow", 0, || {
        with(|g| {
            let id = g.windows.len() as i32 + 1;
            let size = g.settings.size.unwrap_or(g.init_size);
            let window = Window::new(id, title, g.init_position, size, g.init_mode);
            if g.window_ids().is_empty() {
                g.pointer = (size.0 / 2, size.1 / 2);
            }
            g.windows.push(Some(window));
            g.make_current(id);
            id
        })
    })
}

/// Sub-windows are separate offscreen windows here (never composited into their parent).
#[no_mangle]
pub extern "C" fn glutCreateSubWindow(
    _parent: c_int,
    x: c_int,
    y: c_int,
    width: c_int,
    height: c_int,
) -> c_int {
    require_init("glutCreateSubWindow");
    guarded("glutCreateSubWindow", 0, || {
        with(|g| {
            let id = g.windows.len() as i32 + 1;
            let window = Window::new(
                id,
                String::new(),
                (x, y),
                (width.max(1), height.max(1)),
                g.init_mode,
            );
            g.windows.push(Some(window));
            g.make_current(id);
            id
        })
    })
}

#[no_mangle]
pub extern "C" fn glutDestroyWindow(id: c_int) {
    guarded("glutDestroyWindow", (), || {
        with(|g| {
            let Some(slot) = usize::try_from(id)
                .ok()
                .and_then(|i| g.windows.get_mut(i.checked_sub(1)?))
            else {
                return;
            };
            if slot.take().is_some() && g.current == id {
                g.current = 0;
                crate::context::set_current_ptr(std::ptr::null_mut());
            }
        })
    })
}

#[no_mangle]
pub extern "C" fn glutSetWindow(id: c_int) {
    with(|g| {
        g.make_current(id);
    });
}

#[no_mangle]
pub extern "C" fn glutGetWindow() -> c_int {
    with(|g| {
        if g.window(g.current).is_some() {
            g.current
        } else {
            0
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glutSetWindowTitle(title: *const c_char) {
    let title = unsafe { text(title) };
    with(|g| {
        if let Some(w) = g.current_window() {
            w.title = title;
        }
    });
}

#[no_mangle]
pub extern "C" fn glutSetIconTitle(_title: *const c_char) {}

#[no_mangle]
pub extern "C" fn glutReshapeWindow(width: c_int, height: c_int) {
    guarded("glutReshapeWindow", (), || {
        with(|g| {
            if let Some(w) = g.current_window() {
                w.resize(width, height);
            }
        })
    })
}

#[no_mangle]
pub extern "C" fn glutPositionWindow(x: c_int, y: c_int) {
    with(|g| {
        if let Some(w) = g.current_window() {
            w.position = (x, y);
        }
    });
}

/// Full screen keeps the window's size: there is no screen to fill.
#[no_mangle]
pub extern "C" fn glutFullScreen() {}

#[no_mangle]
pub extern "C" fn glutLeaveFullScreen() {}

#[no_mangle]
pub extern "C" fn glutFullScreenToggle() {}

#[no_mangle]
pub extern "C" fn glutShowWindow() {}

#[no_mangle]
pub extern "C" fn glutHideWindow() {}

#[no_mangle]
pub extern "C" fn glutIconifyWindow() {}

#[no_mangle]
pub extern "C" fn glutPushWindow() {}

#[no_mangle]
pub extern "C" fn glutPopWindow() {}

#[no_mangle]
pub extern "C" fn glutPostRedisplay() {
    with(|g| {
        if let Some(w) = g.current_window() {
            w.redisplay = true;
        }
    });
}

#[no_mangle]
pub extern "C" fn glutPostWindowRedisplay(id: c_int) {
    with(|g| {
        if let Some(w) = g.window_mut(id) {
            w.redisplay = true;
        }
    });
}

/// Double-buffered windows: the picture becomes the next frame. Single-buffered: nothing
/// (their frames are taken when the display callback returns).
#[no_mangle]
pub extern "C" fn glutSwapBuffers() {
    guarded("glutSwapBuffers", (), || {
        with(|g| {
            let id = g.current;
            let Some(w) = g.window_mut(id) else { return };
            if !w.double_buffered() {
                return;
            }
            w.swap_missing = false;
            if !g.frames_done() {
                frames::write_frame(g, id);
            }
        })
    })
}

#[no_mangle]
pub extern "C" fn glutWarpPointer(x: c_int, y: c_int) {
    with(|g| g.pointer = (x, y));
}

#[no_mangle]
pub extern "C" fn glutSetCursor(_cursor: c_int) {}

// ---- Callbacks ----------------------------------------------------------------------

fn set_callback(name: &str, slot: Slot) {
    require_init(name);
    with(|g| match g.current_window() {
        Some(w) => w.callbacks.set(slot),
        None => eprintln!("softgl: GLUT: {name} called with no current window (ignored)"),
    });
}

#[no_mangle]
pub extern "C" fn glutDisplayFunc(f: Option<VoidFn>) {
    set_callback("glutDisplayFunc", Slot::Display(f));
}

#[no_mangle]
pub extern "C" fn glutReshapeFunc(f: Option<SizeFn>) {
    set_callback("glutReshapeFunc", Slot::Reshape(f));
}

#[no_mangle]
pub extern "C" fn glutKeyboardFunc(f: Option<KeyFn>) {
    set_callback("glutKeyboardFunc", Slot::Keyboard(f));
}

#[no_mangle]
pub extern "C" fn glutKeyboardUpFunc(f: Option<KeyFn>) {
    set_callback("glutKeyboardUpFunc", Slot::KeyboardUp(f));
}

#[no_mangle]
pub extern "C" fn glutSpecialFunc(f: Option<SpecialFn>) {
    set_callback("glutSpecialFunc", Slot::Special(f));
}

#[no_mangle]
pub extern "C" fn glutSpecialUpFunc(f: Option<SpecialFn>) {
    set_callback("glutSpecialUpFunc", Slot::SpecialUp(f));
}

#[no_mangle]
pub extern "C" fn glutMouseFunc(f: Option<MouseFn>) {
    set_callback("glutMouseFunc", Slot::Mouse(f));
}

#[no_mangle]
pub extern "C" fn glutMotionFunc(f: Option<SizeFn>) {
    set_callback("glutMotionFunc", Slot::Motion(f));
}

#[no_mangle]
pub extern "C" fn glutPassiveMotionFunc(f: Option<SizeFn>) {
    set_callback("glutPassiveMotionFunc", Slot::PassiveMotion(f));
}

#[no_mangle]
pub extern "C" fn glutVisibilityFunc(f: Option<IntFn>) {
    set_callback("glutVisibilityFunc", Slot::Visibility(f));
}

#[no_mangle]
pub extern "C" fn glutEntryFunc(f: Option<IntFn>) {
    set_callback("glutEntryFunc", Slot::Entry(f));
}

#[no_mangle]
pub extern "C" fn glutCloseFunc(f: Option<VoidFn>) {
    set_callback("glutCloseFunc", Slot::Close(f));
}

#[no_mangle]
pub extern "C" fn glutWMCloseFunc(f: Option<VoidFn>) {
    set_callback("glutWMCloseFunc", Slot::Close(f));
}

/// Accepted; no scripted event turns the wheel.
#[no_mangle]
pub extern "C" fn glutMouseWheelFunc(_f: Option<MouseFn>) {}

#[no_mangle]
pub extern "C" fn glutIdleFunc(f: Option<VoidFn>) {
    require_init("glutIdleFunc");
    with(|g| g.idle = f);
}

#[no_mangle]
pub extern "C" fn glutTimerFunc(ms: c_uint, f: Option<IntFn>, value: c_int) {
    require_init("glutTimerFunc");
    if let Some(f) = f {
        with(|g| g.add_timer(ms, f, value));
    }
}

// ---- Menus (kept for <MENU:n> events; never drawn) ------------------------------------

#[no_mangle]
pub extern "C" fn glutCreateMenu(f: Option<IntFn>) -> c_int {
    require_init("glutCreateMenu");
    with(|g| {
        let id = g.menus.len() as i32 + 1;
        g.menus.push(Menu { id, callback: f });
        g.current_menu = id;
        id
    })
}

#[no_mangle]
pub extern "C" fn glutDestroyMenu(menu: c_int) {
    with(|g| {
        if let Some(m) = g.menus.iter_mut().find(|m| m.id == menu) {
            m.callback = None;
        }
        for a in g.attached_menus.iter_mut().filter(|a| **a == menu) {
            *a = 0;
        }
    });
}

#[no_mangle]
pub extern "C" fn glutGetMenu() -> c_int {
    with(|g| g.current_menu)
}

#[no_mangle]
pub extern "C" fn glutSetMenu(menu: c_int) {
    with(|g| g.current_menu = menu);
}

#[no_mangle]
pub extern "C" fn glutAddMenuEntry(_label: *const c_char, _value: c_int) {}

#[no_mangle]
pub extern "C" fn glutAddSubMenu(_label: *const c_char, _menu: c_int) {}

#[no_mangle]
pub extern "C" fn glutChangeToMenuEntry(_item: c_int, _label: *const c_char, _value: c_int) {}

#[no_mangle]
pub extern "C" fn glutChangeToSubMenu(_item: c_int, _label: *const c_char, _menu: c_int) {}

#[no_mangle]
pub extern "C" fn glutRemoveMenuItem(_item: c_int) {}

#[no_mangle]
pub extern "C" fn glutAttachMenu(button: c_int) {
    with(|g| {
        let menu = g.current_menu;
        if let Some(slot) = usize::try_from(button)
            .ok()
            .and_then(|b| g.attached_menus.get_mut(b))
        {
            *slot = menu;
        }
    });
}

#[no_mangle]
pub extern "C" fn glutDetachMenu(button: c_int) {
    with(|g| {
        if let Some(slot) = usize::try_from(button)
            .ok()
            .and_then(|b| g.attached_menus.get_mut(b))
        {
            *slot = 0;
        }
    });
}

// ---- State --------------------------------------------------------------------------

#[no_mangle]
pub extern "C" fn glutGet(what: GLenum) -> c_int {
    with(|g| query::get(g, what)).unwrap_or_else(|| {
        eprintln!("softgl: GLUT: glutGet({what:#x}): unknown query");
        -1
    })
}

#[no_mangle]
pub extern "C" fn glutDeviceGet(what: GLenum) -> c_int {
    query::device_get(what)
}

#[no_mangle]
pub extern "C" fn glutLayerGet(what: GLenum) -> c_int {
    query::layer_get(what)
}

/// Scripted events carry no Shift/Ctrl/Alt.
#[no_mangle]
pub extern "C" fn glutGetModifiers() -> c_int {
    0
}

#[no_mangle]
pub extern "C" fn glutIgnoreKeyRepeat(_ignore: c_int) {}

#[no_mangle]
pub extern "C" fn glutSetKeyRepeat(_mode: c_int) {}

#[no_mangle]
pub extern "C" fn glutReportErrors() {}

#[no_mangle]
pub unsafe extern "C" fn glutExtensionSupported(name: *const c_char) -> c_int {
    let name = unsafe { text(name) };
    let list = super::glGetString(crate::gl::GL_EXTENSIONS);
    // SAFETY: glGetString returns NULL or a static NUL-terminated string.
    let extensions = unsafe { text(list as *const c_char) };
    c_int::from(!name.is_empty() && extensions.split_whitespace().any(|e| e == name))
}

/// Any softgl entry point by name (as OSMesaGetProcAddress).
#[no_mangle]
pub unsafe extern "C" fn glutGetProcAddress(name: *const c_char) -> *const c_void {
    unsafe { super::OSMesaGetProcAddress(name) }
}

// ---- Geometry -----------------------------------------------------------------------

/// Draws a freeglut mesh into the current context. freeglut draws from vertex arrays,
/// which leave the current normal and texture coordinates as they were; the immediate-mode
/// replay changes them, so they are put back afterwards.
fn draw(name: &str, mesh: impl FnOnce() -> Mesh) {
    require_init(name);
    guarded(name, (), || {
        let mesh = mesh();
        let saved = with_context("glut geometry", |ctx| {
            Some((ctx.current.normal, ctx.current.tex_coord))
        });
        let mut out = GlEmitter;
        mesh.emit(&mut out);
        if let Some((normal, tex_coord)) = saved {
            with_context("glut geometry", |ctx| {
                ctx.current.normal = normal;
                ctx.current.tex_coord = tex_coord;
            });
        }
    })
}

#[no_mangle]
pub extern "C" fn glutSolidSphere(radius: GLdouble, slices: GLint, stacks: GLint) {
    draw("glutSolidSphere", || {
        round::sphere(radius as f32, slices, stacks, false)
    });
}

#[no_mangle]
pub extern "C" fn glutWireSphere(radius: GLdouble, slices: GLint, stacks: GLint) {
    draw("glutWireSphere", || {
        round::sphere(radius as f32, slices, stacks, true)
    });
}

#[no_mangle]
pub extern "C" fn glutSolidCone(base: GLdouble, height: GLdouble, slices: GLint, stacks: GLint) {
    draw("glutSolidCone", || {
        round::cone(base as f32, height as f32, slices, stacks, false)
    });
}

#[no_mangle]
pub extern "C" fn glutWireCone(base: GLdouble, height: GLdouble, slices: GLint, stacks: GLint) {
    draw("glutWireCone", || {
        round::cone(base as f32, height as f32, slices, stacks, true)
    });
}

#[no_mangle]
pub extern "C" fn glutSolidCylinder(
    radius: GLdouble,
    height: GLdouble,
    slices: GLint,
    stacks: GLint,
) {
    draw("glutSolidCylinder", || {
        round::cylinder(radius as f32, height as f32, slices, stacks, false)
    });
}

#[no_mangle]
pub extern "C" fn glutWireCylinder(
    radius: GLdouble,
    height: GLdouble,
    slices: GLint,
    stacks: GLint,
) {
    draw("glutWireCylinder", || {
        round::cylinder(radius as f32, height as f32, slices, stacks, true)
    });
}

#[no_mangle]
pub extern "C" fn glutSolidTorus(inner: GLdouble, outer: GLdouble, sides: GLint, rings: GLint) {
    draw("glutSolidTorus", || {
        round::torus(inner as f32, outer as f32, sides, rings, false)
    });
}

#[no_mangle]
pub extern "C" fn glutWireTorus(inner: GLdouble, outer: GLdouble, sides: GLint, rings: GLint) {
    draw("glutWireTorus", || {
        round::torus(inner as f32, outer as f32, sides, rings, true)
    });
}

#[no_mangle]
pub extern "C" fn glutSolidCube(size: GLdouble) {
    draw("glutSolidCube", || polyhedra::CUBE.mesh(size as f32, false));
}

#[no_mangle]
pub extern "C" fn glutWireCube(size: GLdouble) {
    draw("glutWireCube", || polyhedra::CUBE.mesh(size as f32, true));
}

/// glutSolid*/glutWire* for the fixed-size polyhedra (one invocation per line: build.rs
/// finds the entry points of `*_fns!(` lines for OSMesaGetProcAddress).
macro_rules! polyhedron_fns {
    ($solid:ident $wire:ident $shape:ident) => {
        #[no_mangle]
        pub extern "C" fn $solid() {
            draw(stringify!($solid), || polyhedra::$shape.mesh(1.0, false));
        }
        #[no_mangle]
        pub extern "C" fn $wire() {
            draw(stringify!($wire), || polyhedra::$shape.mesh(1.0, true));
        }
    };
}

polyhedron_fns!(glutSolidTetrahedron glutWireTetrahedron TETRAHEDRON);
polyhedron_fns!(glutSolidOctahedron glutWireOctahedron OCTAHEDRON);
polyhedron_fns!(glutSolidDodecahedron glutWireDodecahedron DODECAHEDRON);
polyhedron_fns!(glutSolidIcosahedron glutWireIcosahedron ICOSAHEDRON);

#[no_mangle]
pub extern "C" fn glutSolidTeapot(size: GLdouble) {
    draw("glutSolidTeapot", || teapot::teapot(size as f32, false));
}

#[no_mangle]
pub extern "C" fn glutWireTeapot(size: GLdouble) {
    draw("glutWireTeapot", || teapot::teapot(size as f32, true));
}
