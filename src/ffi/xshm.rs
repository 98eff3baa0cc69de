//! Presenting a frame into an X window: through a MIT-SHM shared segment (libXext loaded at
//! run time, System V shared memory from libc) or with XPutImage. `crate::glx::shm` decides
//! which and when a segment is remade; this file makes the calls.
//!
//! Each window (per Display) has one segment of the frame's size, made at its first frame and
//! remade when the frame's size changes. It is marked IPC_RMID as soon as the server has
//! attached it, so the kernel frees it when both sides let go, even after a crash; softgl
//! detaches it when the window (glXDestroyWindow) or a context drawing to it goes, and when
//! the Display closes (an XESetCloseDisplay hook, which also forgets the display's verdict:
//! a new Display may get the same address). A window destroyed with XDestroyWindow goes
//! unseen, so a Display keeps at most `shm::MAX_SEGMENTS_PER_DISPLAY` segments, the least
//! recently used freed first. At exit the kernel detaches what is left.
//!
//! A frame is never torn: XShmPutImage is sent without a completion event, and XSync waits
//! for the server to have read it before the next frame is written into the segment.

use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, AtomicI32, AtomicUsize, Ordering};
use std::sync::{Mutex, OnceLock};

use libc::{c_char, c_int, c_uint, c_ulong, c_void};

use super::boundary::{c_slice_mut, debug};
use super::xlib::{
    Display, ErrorHandler, Visual, WindowGeometry, XErrorEvent, XExtCodes, XImage, Xid, Xlib,
    NATIVE_BYTE_ORDER, Z_PIXMAP,
};
use crate::glx::present;
use crate::glx::shm::{self, Refusal, SegmentPlan};

/// libXext's `XShmSegmentInfo` (X11/extensions/XShm.h).
#[repr(C)]
struct XShmSegmentInfo {
    shmseg: c_ulong,
    shmid: c_int,
    shmaddr: *mut c_char,
    read_only: c_int,
}

/// The XShm functions of libXext.
struct Xext {
    query_extension: unsafe extern "C" fn(*mut Display) -> c_int,
    #[allow(clippy::type_complexity)]
    create_image: unsafe extern "C" fn(
        *mut Display,
        *mut Visual,
        c_uint,
        c_int,
        *mut c_char,
        *mut XShmSegmentInfo,
        c_uint,
        c_uint,
    ) -> *mut XImage,
    attach: unsafe extern "C" fn(*mut Display, *mut XShmSegmentInfo) -> c_int,
    detach: unsafe extern "C" fn(*mut Display, *mut XShmSegmentInfo) -> c_int,
    #[allow(clippy::type_complexity)]
    put_image: unsafe extern "C" fn(
        *mut Display,
        Xid,
        *mut c_void,
        *mut XImage,
        c_int,
        c_int,
        c_int,
        c_int,
        c_uint,
        c_uint,
        c_int,
    ) -> c_int,
}

/// libXext's XShm functions, or None (said once with SOFTGL_DEBUG) when it cannot be loaded.
fn xext() -> Option<&'static Xext> {
    static XEXT: OnceLock<Option<Xext>> = OnceLock::new();
    XEXT.get_or_init(|| {
        let loaded = load();
        if loaded.is_none() {
            debug("GLX: libXext.so.6 (XShm) cannot be loaded: frames go with XPutImage");
        }
        loaded
    })
    .as_ref()
}

fn load() -> Option<Xext> {
    super::xlib::load_table!(
        c"libXext.so.6",
        libc::RTLD_NOW | libc::RTLD_LOCAL,
        Xext {
            query_extension: "XShmQueryExtension",
            create_image: "XShmCreateImage",
            attach: "XShmAttach",
            detach: "XShmDetach",
            put_image: "XShmPutImage",
        }
    )
}

/// A window's shared segment, attached by both sides (and already marked IPC_RMID).
struct Segment {
    /// Boxed: the image keeps a pointer to it (XShmCreateImage's `obdata`).
    info: Box<XShmSegmentInfo>,
    image: *mut XImage,
    size: (usize, usize),
    /// An XShmPutImage the server may not have read yet.
    in_flight: bool,
    /// The Display's frame count at this window's last frame.
    last_frame: u64,
}

/// How a Display presents, and its windows' segments.
struct DisplayState {
    verdict: Result<(), Refusal>,
    segments: HashMap<Xid, Segment>,
    /// "presenting with MIT-SHM" was said (once, at the first attached segment).
    announced: bool,
    /// Frames presented through segments (to find the least recently used one).
    frames: u64,
}

/// By Display address. Raw pointers inside: used only under the lock, on the Display they
/// came from.
struct Displays(HashMap<usize, DisplayState>);

// SAFETY: the segments' pointers are only touched with the lock held.
unsafe impl Send for Displays {}

static DISPLAYS: Mutex<Option<Displays>> = Mutex::new(None);

fn displays<R>(f: impl FnOnce(&mut HashMap<usize, DisplayState>) -> R) -> R {
    let mut d = DISPLAYS.lock().unwrap_or_else(|e| e.into_inner());
    f(&mut d.get_or_insert_with(|| Displays(HashMap::new())).0)
}

/// Puts a `width`×`height` RGBA frame (top row first) into `window` at (0, 0), packed for the
/// window's visual; `scratch` holds the packed frame when XPutImage is used.
///
/// # Safety
/// `dpy` is an open Display, `window` one of its windows, `geometry` from that window, and
/// `rgba` holds `width`×`height` pixels.
#[allow(clippy::too_many_arguments)]
pub unsafe fn put_frame(
    x: &Xlib,
    dpy: *mut Display,
    window: Xid,
    geometry: &WindowGeometry,
    shifts: [u32; 3],
    rgba: &[u8],
    (width, height): (usize, usize),
    scratch: &mut Vec<u32>,
) {
    let shared = displays(|all| {
        let state = all.entry(dpy as usize).or_insert_with(|| {
            // SAFETY: the caller's open Display.
            unsafe { first_state(x, dpy) }
        });
        if state.verdict.is_err() {
            return false;
        }
        // SAFETY: as above; the segment belongs to this Display.
        match unsafe { shared_frame(x, dpy, window, geometry, state, (width, height)) } {
            Ok(seg) => {
                // SAFETY: the segment holds width×height words at `shmaddr` (checked when
                // made), written only here, after the server read the last frame.
                let words = unsafe {
                    c_slice_mut(seg.info.shmaddr as *mut u32, width * height).unwrap_or(&mut [])
                };
                present::pack(rgba, shifts, words);
                let (xe, image) = (xext(), seg.image);
                // SAFETY: an attached segment's image on its own Display.
                seg.in_flight = unsafe {
                    x.with_gc(dpy, window, |gc| {
                        if let Some(xe) = xe {
                            (xe.put_image)(
                                dpy,
                                window,
                                gc,
                                image,
                                0,
                                0,
                                0,
                                0,
                                width as c_uint,
                                height as c_uint,
                                0,
                            );
                        }
                    })
                };
                true
            }
            Err(refusal) => {
                debug(&shm::verdict_line(Err(refusal)));
                state.verdict = Err(refusal);
                // SAFETY: the Display's own segments.
                unsafe { free_all(x, dpy, state) };
                false
            }
        }
    });
    if !shared {
        scratch.resize(width * height, 0);
        present::pack(rgba, shifts, scratch);
        // SAFETY: the caller's Display and window; width×height packed words.
        unsafe { x.put_pixels(dpy, window, geometry, scratch, width, height) };
    }
}

/// A Display's first verdict (said with SOFTGL_DEBUG when it is a refusal; MIT-SHM is said
/// once a segment is attached), with the close hook that forgets it.
///
/// # Safety
/// `dpy` is an open Display.
unsafe fn first_state(x: &Xlib, dpy: *mut Display) -> DisplayState {
    let disabled = shm::disabled_by(std::env::var("SOFTGL_NO_SHM").ok().as_deref());
    let xe = if disabled { None } else { xext() };
    // SAFETY: the caller's Display.
    let verdict = shm::first_verdict(disabled, xe.is_some(), || unsafe {
        xe.is_some_and(|xe| (xe.query_extension)(dpy) != 0)
    });
    if verdict.is_err() {
        debug(&shm::verdict_line(verdict));
    }
    // SAFETY: as above; the hook runs inside XCloseDisplay, with the Display still open.
    unsafe {
        let codes = (x.add_extension)(dpy);
        if !codes.is_null() {
            (x.set_close_display)(dpy, (*codes).extension, Some(display_closing));
        }
    }
    DisplayState {
        verdict,
        segments: HashMap::new(),
        announced: false,
        frames: 0,
    }
}

/// The window's segment, ready for a `size` frame: made or remade if the size changed, or
/// waited on (XSync) if the server may still be reading the last frame.
///
/// # Safety
/// `dpy` is an open Display whose state is `state`.
unsafe fn shared_frame<'a>(
    x: &Xlib,
    dpy: *mut Display,
    window: Xid,
    geometry: &WindowGeometry,
    state: &'a mut DisplayState,
    size: (usize, usize),
) -> Result<&'a mut Segment, Refusal> {
    let xe = xext().ok_or(Refusal::NoLibXext)?;
    let current = state.segments.get(&window).map(|s| s.size);
    if shm::plan(current, size) == SegmentPlan::Make {
        let held = state.segments.iter().map(|(w, s)| (*w, s.last_frame));
        let unused = shm::to_evict(held).filter(|w| *w != window);
        for gone in [Some(window), unused].into_iter().flatten() {
            if let Some(old) = state.segments.remove(&gone) {
                // SAFETY: the Display's own segment.
                unsafe { free(x, dpy, old) };
            }
        }
        // SAFETY: the caller's Display.
        let seg = unsafe { make(x, xe, dpy, geometry, size)? };
        if !std::mem::replace(&mut state.announced, true) {
            debug(&shm::verdict_line(Ok(())));
        }
        state.segments.insert(window, seg);
    }
    state.frames += 1;
    let seg = state.segments.get_mut(&window).ok_or(Refusal::NoSegment)?;
    seg.last_frame = state.frames;
    if seg.in_flight {
        // SAFETY: the caller's Display.
        unsafe { (x.sync)(dpy, 0) };
        seg.in_flight = false;
    }
    Ok(seg)
}

/// A segment for a `width`×`height` frame of the window's visual, attached by both sides and
/// marked IPC_RMID.
///
/// # Safety
/// `dpy` is an open Display and `geometry.visual` one of its visuals.
unsafe fn make(
    x: &Xlib,
    xe: &Xext,
    dpy: *mut Display,
    geometry: &WindowGeometry,
    (width, height): (usize, usize),
) -> Result<Segment, Refusal> {
    let mut info = Box::new(XShmSegmentInfo {
        shmseg: 0,
        shmid: -1,
        shmaddr: std::ptr::null_mut(),
        read_only: 1,
    });
    // SAFETY: the caller's Display and visual; `info` outlives the image (both go in `free`).
    unsafe {
        let image = (xe.create_image)(
            dpy,
            geometry.visual,
            geometry.depth as c_uint,
            Z_PIXMAP,
            std::ptr::null_mut(),
            &mut *info,
            width as c_uint,
            height as c_uint,
        );
        if image.is_null() {
            return Err(Refusal::NoSegment);
        }
        let img = &*image;
        let bytes = shm::segment_bytes(
            width,
            height,
            img.bytes_per_line.max(0) as usize,
            img.bits_per_pixel.max(0) as usize,
        )
        .filter(|_| img.byte_order == NATIVE_BYTE_ORDER);
        let Some(bytes) = bytes else {
            (x.free)(image as *mut c_void);
            return Err(Refusal::ImageFormat);
        };
        let id = libc::shmget(libc::IPC_PRIVATE, bytes, libc::IPC_CREAT | 0o600);
        if id < 0 {
            (x.free)(image as *mut c_void);
            return Err(Refusal::NoSegment);
        }
        let addr = libc::shmat(id, std::ptr::null(), 0);
        if addr as isize == -1 {
            libc::shmctl(id, libc::IPC_RMID, std::ptr::null_mut());
            (x.free)(image as *mut c_void);
            return Err(Refusal::NoSegment);
        }
        info.shmid = id;
        info.shmaddr = addr as *mut c_char;
        (*image).data = addr as *mut c_char;
        let attached = trapped_attach(x, xe, dpy, &mut info);
        // Both sides are attached (or the server never will be): the kernel frees the
        // segment when both let go, whatever happens to this process.
        libc::shmctl(id, libc::IPC_RMID, std::ptr::null_mut());
        if !attached {
            libc::shmdt(addr);
            (x.free)(image as *mut c_void);
            return Err(Refusal::AttachFailed);
        }
        Ok(Segment {
            info,
            image,
            size: (width, height),
            in_flight: false,
            last_frame: 0,
        })
    }
}

/// Set by [`trap`] when the server refused the XShmAttach being waited on.
static ATTACH_FAILED: AtomicBool = AtomicBool::new(false);
/// The MIT-SHM major opcode of the Display being attached to.
static SHM_OPCODE: AtomicI32 = AtomicI32::new(-1);
/// The program's error handler while [`trap`] is installed (as an address).
static PROGRAM_HANDLER: AtomicUsize = AtomicUsize::new(0);
const X_SHM_ATTACH: u8 = 1;

/// The error handler during an attach: the attach's own error is noted, any other goes to
/// the program's handler.
unsafe extern "C" fn trap(dpy: *mut Display, event: *mut XErrorEvent) -> c_int {
    // SAFETY: Xlib hands a valid event.
    let e = unsafe { &*event };
    if c_int::from(e.request_code) == SHM_OPCODE.load(Ordering::SeqCst)
        && e.minor_code == X_SHM_ATTACH
    {
        ATTACH_FAILED.store(true, Ordering::SeqCst);
        return 0;
    }
    let program = PROGRAM_HANDLER.load(Ordering::SeqCst);
    if program == 0 {
        return 0;
    }
    // SAFETY: the address XSetErrorHandler returned, an ErrorHandler.
    unsafe { std::mem::transmute::<usize, ErrorHandler>(program)(dpy, event) }
}

/// XShmAttach, waited for with XSync under [`trap`] so a refusal (a remote server) is seen
/// and not reported to the program; the program's handler is put back after.
///
/// # Safety
/// `dpy` is an open Display; called with the displays lock held (one attach at a time).
unsafe fn trapped_attach(
    x: &Xlib,
    xe: &Xext,
    dpy: *mut Display,
    info: &mut XShmSegmentInfo,
) -> bool {
    // SAFETY: the caller's Display.
    unsafe {
        // The program's earlier errors go to its own handler.
        (x.sync)(dpy, 0);
        let (mut opcode, mut event, mut error) = (0, 0, 0);
        if (x.query_extension)(
            dpy,
            c"MIT-SHM".as_ptr(),
            &mut opcode,
            &mut event,
            &mut error,
        ) == 0
        {
            return false;
        }
        SHM_OPCODE.store(opcode, Ordering::SeqCst);
        ATTACH_FAILED.store(false, Ordering::SeqCst);
        let program = (x.set_error_handler)(Some(trap));
        PROGRAM_HANDLER.store(program.map_or(0, |h| h as usize), Ordering::SeqCst);
        let sent = (xe.attach)(dpy, info) != 0;
        (x.sync)(dpy, 0);
        (x.set_error_handler)(program);
        PROGRAM_HANDLER.store(0, Ordering::SeqCst);
        sent && !ATTACH_FAILED.load(Ordering::SeqCst)
    }
}

/// Detaches both sides and frees the image.
///
/// # Safety
/// `dpy` is the open Display the segment was attached to.
unsafe fn free(x: &Xlib, dpy: *mut Display, mut seg: Segment) {
    // SAFETY: an attached segment of this Display; the image's memory is Xlib's.
    unsafe {
        if let Some(xe) = xext() {
            (xe.detach)(dpy, &mut *seg.info);
        }
        libc::shmdt(seg.info.shmaddr as *const c_void);
        (x.free)(seg.image as *mut c_void);
    }
}

/// # Safety
/// `dpy` is the open Display whose state is `state`.
unsafe fn free_all(x: &Xlib, dpy: *mut Display, state: &mut DisplayState) {
    for (_, seg) in state.segments.drain() {
        // SAFETY: the caller's contract.
        unsafe { free(x, dpy, seg) };
    }
}

/// Frees `window`'s segment on `dpy`, if it has one (the window or a context drawing to it
/// is going).
///
/// # Safety
/// `dpy` is an open Display (or one softgl never presented on).
pub unsafe fn forget_window(x: &Xlib, dpy: *mut Display, window: Xid) {
    let seg = displays(|all| all.get_mut(&(dpy as usize))?.segments.remove(&window));
    if let Some(seg) = seg {
        // SAFETY: the caller's open Display, the segment's own.
        unsafe {
            free(x, dpy, seg);
            (x.flush)(dpy);
        }
    }
}

/// XCloseDisplay's hook: frees the Display's segments and forgets its verdict.
unsafe extern "C" fn display_closing(dpy: *mut Display, _codes: *mut XExtCodes) -> c_int {
    super::boundary::guard("XCloseDisplay (softgl's MIT-SHM hook)", || {
        let Some(x) = super::xlib::xlib() else { return };
        if let Some(mut state) = displays(|all| all.remove(&(dpy as usize))) {
            // SAFETY: XCloseDisplay runs its hooks while the Display is still open.
            unsafe { free_all(x, dpy, &mut state) };
        }
    });
    0
}
