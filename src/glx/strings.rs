//! The strings GLX returns: vendor, version and the extensions softgl really implements.

use super::consts::{GLX_EXTENSIONS, GLX_VENDOR, GLX_VERSION};

pub const VERSION: (i32, i32) = (1, 4);

/// Each name has its entry points exported and reachable through glXGetProcAddress(ARB).
/// The swap-interval extensions record the interval (glXQueryDrawable, glXGetSwapIntervalMESA
/// return it); softgl presents each swap at once, with no wait for a vertical blank.
pub const EXTENSIONS: &[u8] = b"GLX_ARB_create_context GLX_ARB_create_context_profile \
GLX_ARB_get_proc_address GLX_EXT_swap_control GLX_MESA_swap_control GLX_SGI_swap_control\0";

/// glXGetClientString / glXQueryServerString: NUL-terminated, None for an unknown name.
pub fn string(name: i32) -> Option<&'static [u8]> {
    Some(match name {
        GLX_VENDOR => b"softgl\0",
        GLX_VERSION => b"1.4\0",
        GLX_EXTENSIONS => EXTENSIONS,
        _ => return None,
    })
}
