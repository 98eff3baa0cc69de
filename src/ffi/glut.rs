//! The GLUT entry points (include/GL/glut.h, freeglut_ext.h): C strings, argv and callback
//! pointers in, calls into the headless GLUT of `crate::glut` out.
#![allow(non_snake_case)]

use libc::{c_char, c_int, c_uint, c_void};

use super::boundary::{
    c_slice_mut, c_text, clear_current, guard, guard_or_exit, read_array, set_current, write_out,
    Fallback,
};
use super::entry::with_context;
use super::glu::GlEmitter;
use super::types::*;
use crate::glut::callbacks::{IntFn, KeyFn, MouseFn, SizeFn, Slot, SpecialFn, VoidFn};
use crate::glut::geometry::{polyhedra, round, teapot, Mesh};
use crate::glut::settings::{Settings, PNG_VAR};
use crate::glut::state::{with, Glut, Menu};
use crate::glut::window::{set_context_binder, Window};
use crate::glut::{frames, main_loop, query};

/// `f` on GLUT's state, inside the boundary (`R::fallback()` after a panic).
fn glut<R: Fallback>(name: &str, f: impl FnOnce(&mut Glut) -> R) -> R {
    guard(name, || with(f))
}

/// freeglut ends a program that calls GLUT before glutInit; so does this, with its message.
fn require_init(name: &str) {
    with(|g| require_init_with(g, name));
}

fn require_init_with(g: &Glut, name: &str) {
    if !g.initialized {
        eprintln!("softgl: GLUT: function <{name}> called without first calling 'glutInit'.");
        std::process::exit(1);
    }
}

/// A C string argument as Rust text (lossy), "" for NULL.
unsafe fn text(s: *const c_char) -> String {
    // SAFETY: a NUL-terminated string from the program, or NULL.
    unsafe { c_text(s) }.unwrap_or_default()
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
    // SAFETY: argc and its argc entries of argv, as main() received them (or NULL).
    let Some([argc]) = (unsafe { read_array::<c_int, 1>(argcp) }) else {
        return;
    };
    let argc = argc.max(0) as usize;
    let Ok(argv) = (unsafe { c_slice_mut(argv, argc) }) else {
        return;
    };
    let args = argv.to_vec();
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
    argv[..kept.len()].copy_from_slice(&kept);
    if kept.len() < argc {
        argv[kept.len()] = std::ptr::null_mut();
    }
    // SAFETY: argcp was read above: not NULL.
    unsafe { write_out(argcp, &[kept.len() as c_int]) };
}

#[no_mangle]
pub unsafe extern "C" fn glutInit(argcp: *mut c_int, argv: *mut *mut c_char) {
    guard("glutInit", || {
        // GLUT windows' contexts become current through the boundary's pointer.
        set_context_binder(set_current);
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
    glut("glutInitWindowPosition", |g| g.init_position = (x, y));
}

#[no_mangle]
pub extern "C" fn glutInitWindowSize(width: c_int, height: c_int) {
    glut("glutInitWindowSize", |g| {
        if g.settings.size.is_none() && width > 0 && height > 0 {
            g.init_size = (width, height);
        }
    });
}

#[no_mangle]
pub extern "C" fn glutInitDisplayMode(mode: c_uint) {
    glut("glutInitDisplayMode", |g| g.init_mode = mode);
}

/// Display strings are accepted; the mode bits stay as they were. (The empty stubs here and
/// below run no code that could panic: they need no boundary.)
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
    guard_or_exit("glutMainLoop", || {
        require_init("glutMainLoop");
        main_loop::run();
    });
}

#[no_mangle]
pub extern "C" fn glutMainLoopEvent() {
    guard_or_exit("glutMainLoopEvent", || {
        require_init("glutMainLoopEvent");
        main_loop::run_once();
    });
}

#[no_mangle]
pub extern "C" fn glutLeaveMainLoop() {
    glut("glutLeaveMainLoop", |g| g.leave = true);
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
    glut("glutCreateWindow", |g| {
        require_init_with(g, "glutCreateWindow");
        let title = unsafe { text(title) };
        {
            let id = g.windows.len() as i32 + 1;
            let size = g.settings.size.unwrap_or(g.init_size);
            let window = Window::new(id, title, g.init_position, size, g.init_mode);
            if g.window_ids().is_empty() {
                g.pointer = (size.0 / 2, size.1 / 2);
            }
            g.windows.push(Some(window));
            g.make_current(id);
            id
        }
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
    glut("glutCreateSubWindow", |g| {
        require_init_with(g, "glutCreateSubWindow");
        {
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
        }
    })
}

#[no_mangle]
pub extern "C" fn glutDestroyWindow(id: c_int) {
    glut("glutDestroyWindow", |g| {
        let Some(slot) = usize::try_from(id)
            .ok()
            .and_then(|i| g.windows.get_mut(i.checked_sub(1)?))
        else {
            return;
        };
        let Some(mut window) = slot.take() else {
            return;
        };
        // Its adopted handle (OSMesaGetCurrentContext's answer) goes with its context.
        super::context_handle::forget_adopted(&mut *window.ctx);
        if g.current == id {
            g.current = 0;
            clear_current();
        }
    })
}

#[no_mangle]
pub extern "C" fn glutSetWindow(id: c_int) {
    glut("glutSetWindow", |g| {
        g.make_current(id);
    });
}

#[no_mangle]
pub extern "C" fn glutGetWindow() -> c_int {
    glut("glutGetWindow", |g| {
        if g.window(g.current).is_some() {
            g.current
        } else {
            0
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glutSetWindowTitle(title: *const c_char) {
    glut("glutSetWindowTitle", |g| {
        let title = unsafe { text(title) };
        if let Some(w) = g.current_window() {
            w.title = title;
        }
    });
}

#[no_mangle]
pub extern "C" fn glutSetIconTitle(_title: *const c_char) {}

#[no_mangle]
pub extern "C" fn glutReshapeWindow(width: c_int, height: c_int) {
    glut("glutReshapeWindow", |g| {
        if let Some(w) = g.current_window() {
            w.resize(width, height);
        }
    })
}

#[no_mangle]
pub extern "C" fn glutPositionWindow(x: c_int, y: c_int) {
    glut("glutPositionWindow", |g| {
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
    glut("glutPostRedisplay", |g| {
        if let Some(w) = g.current_window() {
            w.redisplay = true;
        }
    });
}

#[no_mangle]
pub extern "C" fn glutPostWindowRedisplay(id: c_int) {
    glut("glutPostWindowRedisplay", |g| {
        if let Some(w) = g.window_mut(id) {
            w.redisplay = true;
        }
    });
}

/// Double-buffered windows: the picture becomes the next frame. Single-buffered: nothing
/// (their frames are taken when the display callback returns).
#[no_mangle]
pub extern "C" fn glutSwapBuffers() {
    glut("glutSwapBuffers", |g| {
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
}

#[no_mangle]
pub extern "C" fn glutWarpPointer(x: c_int, y: c_int) {
    glut("glutWarpPointer", |g| g.pointer = (x, y));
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
    glut("glutIdleFunc", |g| {
        require_init_with(g, "glutIdleFunc");
        g.idle = f;
    });
}

#[no_mangle]
pub extern "C" fn glutTimerFunc(ms: c_uint, f: Option<IntFn>, value: c_int) {
    glut("glutTimerFunc", |g| {
        require_init_with(g, "glutTimerFunc");
        if let Some(f) = f {
            g.add_timer(ms, f, value);
        }
    });
}

// ---- Menus (kept for <MENU:n> events; never drawn) ------------------------------------

#[no_mangle]
pub extern "C" fn glutCreateMenu(f: Option<IntFn>) -> c_int {
    glut("glutCreateMenu", |g| {
        require_init_with(g, "glutCreateMenu");
        let id = g.menus.len() as i32 + 1;
        g.menus.push(Menu { id, callback: f });
        g.current_menu = id;
        id
    })
}

#[no_mangle]
pub extern "C" fn glutDestroyMenu(menu: c_int) {
    glut("glutDestroyMenu", |g| {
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
    glut("glutGetMenu", |g| g.current_menu)
}

#[no_mangle]
pub extern "C" fn glutSetMenu(menu: c_int) {
    glut("glutSetMenu", |g| g.current_menu = menu);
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
    glut("glutAttachMenu", |g| {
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
    glut("glutDetachMenu", |g| {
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
    glut("glutGet", |g| query::get(g, what)).unwrap_or_else(|| {
        eprintln!("softgl: GLUT: glutGet({what:#x}): unknown query");
        -1
    })
}

#[no_mangle]
pub extern "C" fn glutDeviceGet(what: GLenum) -> c_int {
    guard("glutDeviceGet", || query::device_get(what))
}

#[no_mangle]
pub extern "C" fn glutLayerGet(what: GLenum) -> c_int {
    guard("glutLayerGet", || query::layer_get(what))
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
    guard("glutExtensionSupported", || {
        let name = unsafe { text(name) };
        let list = super::glGetString(crate::gl::GL_EXTENSIONS);
        // SAFETY: glGetString returns NULL or a static NUL-terminated string.
        let extensions = unsafe { text(list as *const c_char) };
        c_int::from(!name.is_empty() && extensions.split_whitespace().any(|e| e == name))
    })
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
    guard(name, || {
        require_init(name);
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
