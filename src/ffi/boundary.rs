//! The one panic boundary of every exported C function, the current-context pointer, and the
//! one way raw C pointers become Rust values.
//!
//! How an entry point joins (GL, GLU, GLUT, OSMesa, softgl's own calls alike):
//!
//! * GL commands call `entry::gl_command` / `gl_query` / `gl_record` / `with_context`, which
//!   run their closure inside [`guard`] on the current context;
//! * everything else wraps its body in [`guard`] (the type's [`Fallback`] is returned after a
//!   panic) or [`guard_or`] (an explicit fallback, e.g. -1 for an unknown glutGet);
//! * a call that runs the program's whole life — glutMainLoop, glutMainLoopEvent — uses
//!   [`guard_or_exit`]: a panic there leaves no state worth returning to, so it ends the
//!   process with a one-line message and exit status 70 (EX_SOFTWARE) instead of an abort;
//! * pointers are read only through [`c_slice`], [`c_slice_mut`], [`read_array`],
//!   [`write_out`] and [`c_text`]: NULL, a zero count, an overflowing size and a misaligned
//!   pointer each have one answer, whatever the entry point.
//!
//! A panic caught here is reported on stderr in one line (what panicked, where, in which
//! entry point); the default panic report is suppressed while softgl's code runs inside a
//! boundary and left alone everywhere else. The program's own C callbacks run inside
//! glutMainLoop's boundary too, but a C function cannot unwind: only softgl's code can panic.
//!
//! Tests: `SOFTGL_TEST_PANIC=<entry point>` makes that entry point panic inside its boundary
//! (read once per process; tests/boundary_panics.rs shows each fallback).

use std::cell::{Cell, RefCell};
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicU8, Ordering};
use std::sync::{Once, OnceLock};

use libc::c_char;

use crate::context::Context;
use crate::error::GlError;

/// The process exit status after a panic in glutMainLoop (sysexits.h EX_SOFTWARE).
pub const PANIC_EXIT_STATUS: i32 = 70;

/// The environment variable that makes an entry point panic, for tests.
pub const TEST_PANIC_VAR: &str = "SOFTGL_TEST_PANIC";

/// The boundary's per-thread state, in one thread-local so that an entry point looks it up
/// once (a cdylib's thread-locals cost a `__tls_get_addr` call per lookup, and glVertex is
/// called millions of times a frame).
struct ThreadState {
    /// The context current on this thread (OSMesaMakeCurrent, GLUT's windows); null when
    /// none is.
    current: Cell<*mut Context>,
    /// Boundaries entered on this thread and not yet left (nested: glutMainLoop → glVertex).
    depth: Cell<u32>,
}

thread_local! {
    static STATE: ThreadState = const {
        ThreadState {
            current: Cell::new(std::ptr::null_mut()),
            depth: Cell::new(0),
        }
    };
    /// The last caught panic's message and place, for the one-line report.
    static LAST_PANIC: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// The raw current pointer. Only `entry::with_context` dereferences it.
pub fn current_ptr() -> *mut Context {
    STATE.with(|s| s.current.get())
}

/// Makes `ctx` the context GL calls go to. It must stay where it is (boxed) until
/// [`clear_current`] or another `set_current`.
pub fn set_current(ctx: &mut Context) {
    STATE.with(|s| s.current.set(ctx));
}

pub fn clear_current() {
    STATE.with(|s| s.current.set(std::ptr::null_mut()));
}

/// What an entry point returns after a caught panic (or with no current context).
pub trait Fallback {
    fn fallback() -> Self;
}

macro_rules! zero_fallback {
    ($($t:ty),*) => {$(
        impl Fallback for $t {
            fn fallback() -> Self {
                0 as $t
            }
        }
    )*};
}

impl Fallback for () {
    fn fallback() {}
}
impl Fallback for bool {
    fn fallback() -> Self {
        false
    }
}
// GLboolean/GLubyte (GL_FALSE), GLint/c_int, GLuint/GLenum, GLfloat, GLdouble: zero.
zero_fallback!(u8, i8, u16, i16, i32, u32, i64, u64, f32, f64);
impl<T> Fallback for *const T {
    fn fallback() -> Self {
        std::ptr::null()
    }
}
impl<T> Fallback for *mut T {
    fn fallback() -> Self {
        std::ptr::null_mut()
    }
}
impl<T> Fallback for Option<T> {
    fn fallback() -> Self {
        None
    }
}

/// Runs `f`; after a panic, reports it and returns `R::fallback()`.
pub fn guard<R: Fallback>(name: &str, f: impl FnOnce() -> R) -> R {
    guard_or(name, R::fallback, f)
}

/// Runs `f` on the object behind a C handle inside the panic boundary; a NULL handle does
/// nothing (GLU's objects: tessellators, NURBS renderers).
///
/// # Safety
/// `handle` is NULL or a live handle this library gave out (the C API's contract).
pub unsafe fn with_handle<T>(name: &str, handle: *mut T, f: impl FnOnce(&mut T)) {
    guard(name, || {
        if handle.is_null() {
            return;
        }
        // SAFETY: as the caller promises.
        f(unsafe { &mut *handle })
    })
}

/// Runs `f`; after a panic, reports it and returns `fallback()`.
pub fn guard_or<R>(name: &str, fallback: impl FnOnce() -> R, f: impl FnOnce() -> R) -> R {
    match run_caught(name, f) {
        Ok(r) => r,
        Err(what) => {
            eprintln!(
                "softgl: internal error in {name}: {what} (a bug in softgl; the call was ignored)"
            );
            fallback()
        }
    }
}

/// [`guard_or`] with a fallback value (the form GLU, GLUT and OSMesa code used to define
/// per file as `guarded`).
pub fn guarded<R>(name: &str, fallback: R, f: impl FnOnce() -> R) -> R {
    guard_or(name, || fallback, f)
}

/// Runs `f`; after a panic, reports it and ends the process with [`PANIC_EXIT_STATUS`].
pub fn guard_or_exit(name: &str, f: impl FnOnce()) {
    if let Err(what) = run_caught(name, f) {
        eprintln!(
            "softgl: internal error in {name}: {what} (a bug in softgl; the program is ended)"
        );
        std::process::exit(PANIC_EXIT_STATUS);
    }
}

/// `f` with its panic caught: Err(one line saying what panicked where).
fn run_caught<R>(name: &str, f: impl FnOnce() -> R) -> Result<R, String> {
    with_caught(name, |_| f())
}

/// [`guard_or`] whose closure is given the current context pointer (one thread-local
/// lookup for both: the GL commands' path, `entry::with_context`).
#[inline(always)]
pub fn guard_current<R>(
    name: &str,
    fallback: impl FnOnce() -> R,
    f: impl FnOnce(*mut Context) -> R,
) -> R {
    match with_caught(name, f) {
        Ok(r) => r,
        Err(what) => {
            eprintln!(
                "softgl: internal error in {name}: {what} (a bug in softgl; the call was ignored)"
            );
            fallback()
        }
    }
}

/// `f(current pointer)` with its panic caught: Err(one line saying what panicked where).
#[inline(always)]
fn with_caught<R>(name: &str, f: impl FnOnce(*mut Context) -> R) -> Result<R, String> {
    // One small lookup, inlined; the state lives as long as the thread, which outlives
    // this call.
    let s: *const ThreadState = STATE.with(|s| s as *const ThreadState);
    // SAFETY: a pointer to this thread's live thread-local, used on this thread only.
    let s = unsafe { &*s };
    let depth = s.depth.get();
    s.depth.set(depth + 1);
    let result = catch_unwind(AssertUnwindSafe(|| {
        // One load answers both once-per-process questions (hook installed? test panic
        // asked for?); the answers are in `first_or_armed`, off the common path.
        if SETUP.load(Ordering::Acquire) != READY {
            first_or_armed(name);
        }
        f(s.current.get())
    }));
    s.depth.set(depth);
    result.map_err(|_| {
        LAST_PANIC
            .with(|p| p.borrow_mut().take())
            .unwrap_or_else(|| "a panic".into())
    })
}

/// `SETUP`'s states: nothing done yet; the hook installed and no test panic asked; the hook
/// installed and SOFTGL_TEST_PANIC set.
const UNSET: u8 = 0;
const READY: u8 = 1;
const ARMED: u8 = 2;
static SETUP: AtomicU8 = AtomicU8::new(UNSET);

/// The first boundary's work (the quiet hook installed, SOFTGL_TEST_PANIC read), and
/// after it, while a test panic is asked for, the panic if `name` is the entry point named.
#[cold]
#[inline(never)]
fn first_or_armed(name: &str) {
    if SETUP.load(Ordering::Acquire) == UNSET {
        install_quiet_hook();
        let armed = test_panic_target().is_some();
        SETUP.store(if armed { ARMED } else { READY }, Ordering::Release);
    }
    if test_panic_target().as_deref() == Some(name) {
        panic!("{TEST_PANIC_VAR}={name}");
    }
}

/// The entry point SOFTGL_TEST_PANIC names, read once per process.
fn test_panic_target() -> &'static Option<String> {
    static TARGET: OnceLock<Option<String>> = OnceLock::new();
    TARGET.get_or_init(|| std::env::var(TEST_PANIC_VAR).ok())
}

/// Replaces the panic report with a note for [`run_caught`] while a boundary is active;
/// panics elsewhere (the host's own Rust code, tests) are reported as before.
fn install_quiet_hook() {
    static INSTALL: Once = Once::new();
    INSTALL.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if STATE.with(|s| s.depth.get()) == 0 {
                return previous(info);
            }
            let payload = info.payload();
            let message = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "a panic".into());
            let place = info
                .location()
                .map_or(String::new(), |l| format!(" at {}:{}", l.file(), l.line()));
            LAST_PANIC.with(|p| *p.borrow_mut() = Some(format!("{message}{place}")));
        }));
    });
}

// ---- Pointers -------------------------------------------------------------------------

/// Why a C pointer plus a count is not a slice.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PointerError {
    /// NULL with a non-zero count.
    Null,
    /// `count` values do not fit in the address space (or in isize::MAX bytes).
    TooLarge,
    /// Not aligned for its element type (undefined behaviour in C as well).
    Misaligned,
}

impl PointerError {
    /// The GL error for argument `what`: GL_INVALID_VALUE in each case.
    pub fn gl(self, what: &str) -> GlError {
        GlError::invalid_value(match self {
            PointerError::Null => format!("{what} is a NULL pointer"),
            PointerError::TooLarge => format!("{what} is larger than the address space"),
            PointerError::Misaligned => format!("{what} is not aligned for its type"),
        })
    }
}

fn check<T>(addr: usize, count: usize) -> Result<(), PointerError> {
    if count == 0 {
        return Ok(());
    }
    if addr == 0 {
        return Err(PointerError::Null);
    }
    count
        .checked_mul(std::mem::size_of::<T>())
        .filter(|&b| b <= isize::MAX as usize && addr.checked_add(b).is_some())
        .ok_or(PointerError::TooLarge)?;
    if !addr.is_multiple_of(std::mem::align_of::<T>()) {
        return Err(PointerError::Misaligned);
    }
    Ok(())
}

/// `count` values at `ptr`. A zero count is an empty slice whatever the pointer.
///
/// # Safety
/// Unless an error is returned, `ptr` must point to `count` readable values that stay
/// unchanged for `'a` (the C API's contract for the argument).
pub unsafe fn c_slice<'a, T>(ptr: *const T, count: usize) -> Result<&'a [T], PointerError> {
    check::<T>(ptr as usize, count)?;
    if count == 0 {
        return Ok(&[]);
    }
    // SAFETY: non-NULL, aligned, size checked; readability is the caller's contract.
    Ok(unsafe { std::slice::from_raw_parts(ptr, count) })
}

/// `count` writable values at `ptr`; as [`c_slice`].
///
/// # Safety
/// As for `c_slice`, writable and not aliased for `'a`.
pub unsafe fn c_slice_mut<'a, T>(ptr: *mut T, count: usize) -> Result<&'a mut [T], PointerError> {
    check::<T>(ptr as usize, count)?;
    if count == 0 {
        return Ok(&mut []);
    }
    // SAFETY: as in `c_slice`.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, count) })
}

/// `N` values at `ptr` (any alignment), None for NULL.
///
/// # Safety
/// `ptr` must be null or point to `N` readable values.
pub unsafe fn read_array<T: Copy, const N: usize>(ptr: *const T) -> Option<[T; N]> {
    if ptr.is_null() {
        return None;
    }
    // SAFETY: the caller's contract; unaligned reads, as C arrays of bytes may be cast.
    Some(unsafe { std::ptr::read_unaligned(ptr as *const [T; N]) })
}

/// Writes `values` to the application's array (nothing for NULL).
///
/// # Safety
/// `dst` must be null or have room for `values.len()` values.
pub unsafe fn write_out<T: Copy>(dst: *mut T, values: &[T]) {
    if !dst.is_null() {
        // SAFETY: the caller's contract.
        unsafe { std::ptr::copy_nonoverlapping(values.as_ptr(), dst, values.len()) };
    }
}

/// A C string argument, None for NULL.
///
/// # Safety
/// `s` must be null or a NUL-terminated string.
pub unsafe fn c_str<'a>(s: *const c_char) -> Option<&'a CStr> {
    // SAFETY: the caller's contract.
    (!s.is_null()).then(|| unsafe { CStr::from_ptr(s) })
}

/// A C string argument as Rust text (invalid UTF-8 replaced), None for NULL.
///
/// # Safety
/// As for `c_str`.
pub unsafe fn c_text(s: *const c_char) -> Option<String> {
    // SAFETY: the caller's contract.
    unsafe { c_str(s) }.map(|s| s.to_string_lossy().into_owned())
}

/// The handles of one kind this library gave out and has not yet taken back, so that a
/// second delete (undefined in the C API, a double free if trusted) or a stale pointer is
/// refused with a debug note instead of being used.
pub struct LiveHandles(std::sync::Mutex<Option<std::collections::HashSet<usize>>>);

impl Default for LiveHandles {
    fn default() -> Self {
        Self::new()
    }
}

impl LiveHandles {
    pub const fn new() -> Self {
        LiveHandles(std::sync::Mutex::new(None))
    }

    fn with<R>(&self, f: impl FnOnce(&mut std::collections::HashSet<usize>) -> R) -> R {
        let mut set = self.0.lock().unwrap_or_else(|e| e.into_inner());
        f(set.get_or_insert_with(Default::default))
    }

    pub fn insert<T>(&self, handle: *mut T) -> *mut T {
        self.with(|s| s.insert(handle as usize));
        handle
    }

    /// Whether `handle` is live; if not (and not NULL), a debug note under `name`.
    pub fn contains<T>(&self, name: &str, handle: *mut T) -> bool {
        let live = self.with(|s| s.contains(&(handle as usize)));
        if !live && !handle.is_null() {
            debug(&format!(
                "{name}: {handle:?} is not a live handle (deleted, or never created): ignored"
            ));
        }
        live
    }

    /// Takes `handle` back: true if it was live (then the caller frees it, once).
    pub fn remove<T>(&self, name: &str, handle: *mut T) -> bool {
        self.contains(name, handle) && self.with(|s| s.remove(&(handle as usize)))
    }
}

/// A one-line note on stderr when SOFTGL_DEBUG is on.
pub fn debug(msg: &str) {
    if crate::error::debug_enabled() {
        eprintln!("softgl: {msg}");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slices_refuse_null_overflow_and_misalignment() {
        let v = [1u32, 2, 3];
        unsafe {
            assert_eq!(c_slice(v.as_ptr(), 3), Ok(&v[..]));
            assert_eq!(c_slice::<u32>(std::ptr::null(), 0), Ok(&[][..]));
            assert_eq!(c_slice::<u32>(std::ptr::null(), 1), Err(PointerError::Null));
            assert_eq!(
                c_slice(v.as_ptr(), usize::MAX / 2),
                Err(PointerError::TooLarge)
            );
            let odd = (v.as_ptr() as *const u8).add(1) as *const u32;
            assert_eq!(c_slice(odd, 1), Err(PointerError::Misaligned));
        }
    }

    #[test]
    fn a_caught_panic_returns_the_fallback() {
        assert_eq!(guard::<i32>("test", || panic!("boom")), 0);
        assert_eq!(
            guard::<*const u8>("test", || panic!("boom")),
            std::ptr::null()
        );
        assert_eq!(guard_or("test", || -1, || panic!("boom")), -1);
        assert_eq!(guard("test", || 5u8), 5);
    }
}
