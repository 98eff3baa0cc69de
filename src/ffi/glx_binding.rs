//! GLX's part of a context handle (kept apart from `glx_context`, which works on handles, so
//! that the handle type can hold it without importing the GLX commands).

use std::ffi::c_int;

use super::xlib::{Display, WindowGeometry, Xid};
use crate::glx::configs::Config;

/// GLX's part of a context: its configuration and, while bound, where it draws.
pub struct GlxBinding {
    pub config: &'static Config,
    pub display: *mut Display,
    pub draw: Xid,
    pub read: Xid,
    pub window: Option<WindowGeometry>,
    pub swap_interval: c_int,
    /// The packed frame, kept between swaps to reuse its allocation.
    pub(super) scratch: Vec<u32>,
}
