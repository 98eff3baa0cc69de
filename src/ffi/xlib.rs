//! The few Xlib calls GLX needs, loaded at run time with dlopen("libX11.so.6"): softgl does
//! not link libX11, so it loads (and works headless) where no X is installed. A program that
//! uses GLX has libX11 loaded already; dlopen then returns that same library, and the calls
//! go through the program's own Display connection.

use std::sync::OnceLock;

use libc::{c_char, c_int, c_long, c_uint, c_ulong, c_void};

pub type Display = c_void;
pub type Xid = c_ulong;

/// Xlib's `Visual` (X11/Xlib.h).
#[repr(C)]
pub struct Visual {
    ext_data: *mut c_void,
    pub visualid: c_ulong,
    pub class: c_int,
    pub red_mask: c_ulong,
    pub green_mask: c_ulong,
    pub blue_mask: c_ulong,
    pub bits_per_rgb: c_int,
    pub map_entries: c_int,
}

/// Xlib's `XVisualInfo` (X11/Xutil.h).
#[repr(C)]
#[derive(Clone, Copy)]
pub struct XVisualInfo {
    pub visual: *mut Visual,
    pub visualid: c_ulong,
    pub screen: c_int,
    pub depth: c_int,
    pub class: c_int,
    pub red_mask: c_ulong,
    pub green_mask: c_ulong,
    pub blue_mask: c_ulong,
    pub colormap_size: c_int,
    pub bits_per_rgb: c_int,
}

/// Xlib's `XWindowAttributes` (X11/Xlib.h).
#[repr(C)]
pub struct XWindowAttributes {
    pub x: c_int,
    pub y: c_int,
    pub width: c_int,
    pub height: c_int,
    pub border_width: c_int,
    pub depth: c_int,
    pub visual: *mut Visual,
    pub root: Xid,
    pub class: c_int,
    pub bit_gravity: c_int,
    pub win_gravity: c_int,
    pub backing_store: c_int,
    pub backing_planes: c_ulong,
    pub backing_pixel: c_ulong,
    pub save_under: c_int,
    pub colormap: Xid,
    pub map_installed: c_int,
    pub map_state: c_int,
    pub all_event_masks: c_long,
    pub your_event_mask: c_long,
    pub do_not_propagate_mask: c_long,
    pub override_redirect: c_int,
    pub screen: *mut c_void,
}

/// Xlib's `XImage` (X11/Xlib.h); XInitImage fills in `funcs`.
#[repr(C)]
pub struct XImage {
    pub width: c_int,
    pub height: c_int,
    pub xoffset: c_int,
    pub format: c_int,
    pub data: *mut c_char,
    pub byte_order: c_int,
    pub bitmap_unit: c_int,
    pub bitmap_bit_order: c_int,
    pub bitmap_pad: c_int,
    pub depth: c_int,
    pub bytes_per_line: c_int,
    pub bits_per_pixel: c_int,
    pub red_mask: c_ulong,
    pub green_mask: c_ulong,
    pub blue_mask: c_ulong,
    pub obdata: *mut c_char,
    pub funcs: [*mut c_void; 6],
}

/// Xlib's `XErrorEvent` (X11/Xlib.h).
#[repr(C)]
pub struct XErrorEvent {
    pub kind: c_int,
    pub display: *mut Display,
    pub resourceid: Xid,
    pub serial: c_ulong,
    pub error_code: u8,
    pub request_code: u8,
    pub minor_code: u8,
}

/// Xlib's `XExtCodes` (X11/Xlib.h): what XAddExtension hands back.
#[repr(C)]
pub struct XExtCodes {
    pub extension: c_int,
    pub major_opcode: c_int,
    pub first_event: c_int,
    pub first_error: c_int,
}

pub type ErrorHandler = unsafe extern "C" fn(*mut Display, *mut XErrorEvent) -> c_int;
pub type CloseDisplayHook = unsafe extern "C" fn(*mut Display, *mut XExtCodes) -> c_int;

pub const TRUE_COLOR: c_int = 4;
pub const VISUAL_ID_MASK: c_long = 0x1;
pub const VISUAL_SCREEN_MASK: c_long = 0x2;
pub const VISUAL_CLASS_MASK: c_long = 0x8;
pub const Z_PIXMAP: c_int = 2;
const LSB_FIRST: c_int = 0;
const MSB_FIRST: c_int = 1;
/// How this machine orders a pixel word's bytes, in XImage's terms.
pub const NATIVE_BYTE_ORDER: c_int = if cfg!(target_endian = "little") {
    LSB_FIRST
} else {
    MSB_FIRST
};

/// The loaded functions.
pub struct Xlib {
    pub default_screen: unsafe extern "C" fn(*mut Display) -> c_int,
    pub screen_count: unsafe extern "C" fn(*mut Display) -> c_int,
    pub default_visual: unsafe extern "C" fn(*mut Display, c_int) -> *mut Visual,
    pub get_visual_info: unsafe extern "C" fn(
        *mut Display,
        c_long,
        *mut XVisualInfo,
        *mut c_int,
    ) -> *mut XVisualInfo,
    pub free: unsafe extern "C" fn(*mut c_void) -> c_int,
    pub get_window_attributes:
        unsafe extern "C" fn(*mut Display, Xid, *mut XWindowAttributes) -> c_int,
    pub create_gc: unsafe extern "C" fn(*mut Display, Xid, c_ulong, *mut c_void) -> *mut c_void,
    pub free_gc: unsafe extern "C" fn(*mut Display, *mut c_void) -> c_int,
    pub init_image: unsafe extern "C" fn(*mut XImage) -> c_int,
    #[allow(clippy::type_complexity)]
    pub put_image: unsafe extern "C" fn(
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
    ) -> c_int,
    pub flush: unsafe extern "C" fn(*mut Display) -> c_int,
    pub sync: unsafe extern "C" fn(*mut Display, c_int) -> c_int,
    pub query_extension: unsafe extern "C" fn(
        *mut Display,
        *const c_char,
        *mut c_int,
        *mut c_int,
        *mut c_int,
    ) -> c_int,
    pub set_error_handler: unsafe extern "C" fn(Option<ErrorHandler>) -> Option<ErrorHandler>,
    pub add_extension: unsafe extern "C" fn(*mut Display) -> *mut XExtCodes,
    pub set_close_display: unsafe extern "C" fn(
        *mut Display,
        c_int,
        Option<CloseDisplayHook>,
    ) -> Option<CloseDisplayHook>,
}

/// libX11's functions, or None (said once with SOFTGL_DEBUG) when it cannot be loaded.
pub fn xlib() -> Option<&'static Xlib> {
    static XLIB: OnceLock<Option<Xlib>> = OnceLock::new();
    XLIB.get_or_init(|| {
        let loaded = load();
        if loaded.is_none() {
            super::boundary::debug("GLX: libX11.so.6 cannot be loaded: no X display can be used");
        }
        loaded
    })
    .as_ref()
}

/// Opens a library with dlopen and fills a table of its functions by their C names (None if
/// the library or any name is missing): `load_table!(c"libX.so.6", flags, Table { field:
/// "CName", … })`. Each field's type says what its symbol is cast to.
macro_rules! load_table {
    ($lib:expr, $flags:expr, $table:ident { $($field:ident: $name:literal),* $(,)? }) => {{
        // SAFETY: dlopen/dlsym with NUL-terminated names; each symbol is cast to the type its
        // header declares (the table's field type).
        #[allow(clippy::missing_transmute_annotations)]
        unsafe {
            let lib = libc::dlopen($lib.as_ptr(), $flags);
            if lib.is_null() {
                None
            } else {
                (|| {
                    Some($table {
                        $($field: {
                            let p = libc::dlsym(
                                lib,
                                concat!($name, "\0").as_ptr() as *const libc::c_char,
                            );
                            if p.is_null() {
                                return None;
                            }
                            std::mem::transmute::<*mut libc::c_void, _>(p)
                        },)*
                    })
                })()
            }
        }
    }};
}
pub(super) use load_table;

fn load() -> Option<Xlib> {
    load_table!(
        c"libX11.so.6",
        libc::RTLD_NOW | libc::RTLD_GLOBAL,
        Xlib {
            default_screen: "XDefaultScreen",
            screen_count: "XScreenCount",
            default_visual: "XDefaultVisual",
            get_visual_info: "XGetVisualInfo",
            free: "XFree",
            get_window_attributes: "XGetWindowAttributes",
            create_gc: "XCreateGC",
            free_gc: "XFreeGC",
            init_image: "XInitImage",
            put_image: "XPutImage",
            flush: "XFlush",
            sync: "XSync",
            query_extension: "XQueryExtension",
            set_error_handler: "XSetErrorHandler",
            add_extension: "XAddExtension",
            set_close_display: "XESetCloseDisplay",
        }
    )
}

/// A TrueColor visual softgl can present through: 24 or 32 bits deep, 8 bits per channel.
fn usable(v: &XVisualInfo) -> bool {
    v.class == TRUE_COLOR
        && (v.depth == 24 || v.depth == 32)
        && crate::glx::present::shifts([v.red_mask, v.green_mask, v.blue_mask]).is_some()
}

impl Xlib {
    /// The visual GLX's configurations are shown with on `screen`: the screen's default
    /// visual if usable, else its first usable depth-24 (then 32) TrueColor visual.
    ///
    /// # Safety
    /// `dpy` is an open Display.
    pub unsafe fn find_visual(&self, dpy: *mut Display, screen: c_int) -> Option<XVisualInfo> {
        // SAFETY: the caller's Display; the list is XFree'd after copying one entry.
        unsafe {
            if screen < 0 || screen >= (self.screen_count)(dpy) {
                return None;
            }
            let default_id = (*(self.default_visual)(dpy, screen)).visualid;
            let mut template: XVisualInfo = std::mem::zeroed();
            template.screen = screen;
            template.class = TRUE_COLOR;
            let mut n = 0;
            let list = (self.get_visual_info)(
                dpy,
                VISUAL_SCREEN_MASK | VISUAL_CLASS_MASK,
                &mut template,
                &mut n,
            );
            if list.is_null() {
                return None;
            }
            let all = super::boundary::c_slice(list, n.max(0) as usize).unwrap_or(&[]);
            let found = all
                .iter()
                .filter(|v| usable(v))
                .min_by_key(|v| (v.visualid != default_id, v.depth != 24, v.visualid))
                .copied();
            (self.free)(list as *mut c_void);
            found
        }
    }

    /// An XVisualInfo for visual `id` allocated by Xlib (the caller XFree's it), or null.
    ///
    /// # Safety
    /// `dpy` is an open Display.
    pub unsafe fn visual_info(
        &self,
        dpy: *mut Display,
        screen: c_int,
        id: c_ulong,
    ) -> *mut XVisualInfo {
        // SAFETY: the caller's Display and a local template.
        unsafe {
            let mut template: XVisualInfo = std::mem::zeroed();
            template.visualid = id;
            template.screen = screen;
            let mut n = 0;
            (self.get_visual_info)(
                dpy,
                VISUAL_ID_MASK | VISUAL_SCREEN_MASK,
                &mut template,
                &mut n,
            )
        }
    }

    /// A window's size, depth and channel masks; None for a drawable that is not a window.
    ///
    /// # Safety
    /// `dpy` is an open Display (a bad XID is an X protocol error, as with any GLX).
    pub unsafe fn window_geometry(&self, dpy: *mut Display, window: Xid) -> Option<WindowGeometry> {
        // SAFETY: the caller's Display; the attributes are written by Xlib.
        unsafe {
            let mut attrs: XWindowAttributes = std::mem::zeroed();
            if (self.get_window_attributes)(dpy, window, &mut attrs) == 0 || attrs.visual.is_null()
            {
                return None;
            }
            let v = &*attrs.visual;
            Some(WindowGeometry {
                width: attrs.width.max(1) as usize,
                height: attrs.height.max(1) as usize,
                depth: attrs.depth,
                masks: [v.red_mask, v.green_mask, v.blue_mask],
                visual: attrs.visual,
            })
        }
    }

    /// Puts `pixels` (one 32-bit word per pixel, rows top first) into `window` at (0, 0).
    ///
    /// # Safety
    /// `dpy` is an open Display, `pixels` holds `width`×`height` words.
    pub unsafe fn put_pixels(
        &self,
        dpy: *mut Display,
        window: Xid,
        geometry: &WindowGeometry,
        pixels: &mut [u32],
        width: usize,
        height: usize,
    ) -> bool {
        let masks = geometry.masks;
        let mut image = XImage {
            width: width as c_int,
            height: height as c_int,
            xoffset: 0,
            format: Z_PIXMAP,
            data: pixels.as_mut_ptr() as *mut c_char,
            byte_order: NATIVE_BYTE_ORDER,
            bitmap_unit: 32,
            bitmap_bit_order: LSB_FIRST,
            bitmap_pad: 32,
            depth: geometry.depth,
            bytes_per_line: (width * 4) as c_int,
            bits_per_pixel: 32,
            red_mask: masks[0] as c_ulong,
            green_mask: masks[1] as c_ulong,
            blue_mask: masks[2] as c_ulong,
            obdata: std::ptr::null_mut(),
            funcs: [std::ptr::null_mut(); 6],
        };
        // SAFETY: an image over the caller's pixels, used only during this call; the GC is
        // freed before returning.
        unsafe {
            if (self.init_image)(&mut image) == 0 {
                return false;
            }
            self.with_gc(dpy, window, |gc| {
                (self.put_image)(
                    dpy,
                    window,
                    gc,
                    &mut image,
                    0,
                    0,
                    0,
                    0,
                    width as c_uint,
                    height as c_uint,
                );
            })
        }
    }

    /// Runs `put` with a fresh GC of `window`, frees the GC and flushes: false if no GC.
    ///
    /// # Safety
    /// `dpy` is an open Display.
    pub unsafe fn with_gc(
        &self,
        dpy: *mut Display,
        window: Xid,
        put: impl FnOnce(*mut c_void),
    ) -> bool {
        // SAFETY: the caller's Display; the GC lives only through `put`.
        unsafe {
            let gc = (self.create_gc)(dpy, window, 0, std::ptr::null_mut());
            if gc.is_null() {
                return false;
            }
            put(gc);
            (self.free_gc)(dpy, gc);
            (self.flush)(dpy);
        }
        true
    }
}

/// What presenting into a window needs to know about it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WindowGeometry {
    pub width: usize,
    pub height: usize,
    pub depth: c_int,
    pub masks: [u64; 3],
    /// The window's visual (Xlib's, live while the Display is): MIT-SHM images need it.
    pub visual: *mut Visual,
}
