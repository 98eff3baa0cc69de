//! softgl's own calls (include/GL/softgl.h): writing the colour buffer to a file, and the
//! `SOFTGL_PNG` switch that writes one at every glFinish.
#![allow(non_snake_case)]

use std::sync::atomic::{AtomicUsize, Ordering};

use super::entry::with_context;
use super::types::*;
use crate::context::Context;
use crate::output::{frame_path, write_png, write_ppm};

unsafe fn path_arg(path: *const libc::c_char) -> Option<String> {
    // SAFETY: a NUL-terminated C string from the application, or NULL.
    unsafe { super::boundary::c_text(path) }
}

fn write_with(
    name: &'static str,
    path: Option<String>,
    f: fn(&mut Context, &str) -> std::io::Result<()>,
) -> GLboolean {
    with_context(name, |ctx| {
        let Some(path) = path else {
            eprintln!("softgl: {name}: the path is NULL");
            return GL_FALSE;
        };
        match f(ctx, &path) {
            Ok(()) => GL_TRUE,
            Err(e) => {
                eprintln!("softgl: {name}: cannot write {path}: {e}");
                GL_FALSE
            }
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn softglWritePNG(path: *const libc::c_char) -> GLboolean {
    write_with("softglWritePNG", unsafe { path_arg(path) }, write_png)
}

#[no_mangle]
pub unsafe extern "C" fn softglWritePPM(path: *const libc::c_char) -> GLboolean {
    write_with("softglWritePPM", unsafe { path_arg(path) }, write_ppm)
}

static FRAMES: AtomicUsize = AtomicUsize::new(0);

/// With `SOFTGL_PNG=pattern` set, writes the frame as a PNG (see `output::frame_path`). In
/// explain mode (`SOFTGL_EXPLAIN`) every glFinish is a frame to explain, written or not.
pub fn write_frame_if_requested(ctx: &mut Context) {
    let pattern = std::env::var("SOFTGL_PNG").ok().filter(|p| !p.is_empty());
    let Some(pattern) = pattern else {
        let frame = ctx.explain.as_ref().map_or(0, |e| e.frames);
        ctx.explain_frame(frame, None);
        return;
    };
    let frame = FRAMES.fetch_add(1, Ordering::Relaxed);
    let path = frame_path(&pattern, frame);
    if let Err(e) = write_png(ctx, &path) {
        eprintln!("softgl: SOFTGL_PNG: cannot write {path}: {e}");
    }
    ctx.explain_frame(frame, Some(&path));
}
