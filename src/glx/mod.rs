//! The safe half of GLX (the entry points are src/ffi/glx_*.rs): what softgl's visuals and
//! FBConfigs are, how attribute lists choose among them, which context attributes are
//! accepted, the strings GLX reports, and how a frame becomes X pixels.
//!
//! A GLX context is an OSMesa-style context (src/ffi/context_handle.rs) whose colour buffer
//! softgl owns, sized to the X drawable; glXSwapBuffers (or glFlush/glFinish when
//! single-buffered) copies that buffer into the window through the program's own Display,
//! with libX11 (and libXext) loaded at run time: through a MIT-SHM shared segment when the
//! server is local and offers it, else with XPutImage.
//!
//! ```text
//! consts          GLX token values
//! configs         the framebuffer configurations and their attributes
//! choose          glXChooseVisual / glXChooseFBConfig lists, matching and sort order
//! context_attribs glXCreateContextAttribsARB's list
//! strings         vendor, version, extensions
//! present         RGBA bytes to a TrueColor visual's pixel words
//! shm             MIT-SHM or XPutImage, and when a window's segment is remade
//! ```

pub mod choose;
pub mod configs;
pub mod consts;
pub mod context_attribs;
pub mod present;
pub mod shm;
pub mod strings;
