//! The OSMesa context the C-ABI tests draw into: created and made current on the test's
//! thread over a buffer of its own, destroyed when dropped. Shared by the integration tests
//! (`#[path = "common/offscreen.rs"] mod offscreen;`).
#![allow(dead_code)]

use softgl::ffi::*;
use softgl::gl::*;

pub struct Offscreen {
    pub ctx: *mut OsMesaContext,
    pub buf: Vec<u8>,
    pub w: i32,
    pub h: i32,
}

impl Offscreen {
    /// An RGBA context with a 24-bit depth buffer, current on this thread.
    pub fn new(w: i32, h: i32) -> Self {
        Offscreen::with_depth(w, h, 24)
    }

    /// An RGBA context with a `depth_bits` depth buffer, current on this thread.
    pub fn with_depth(w: i32, h: i32, depth_bits: i32) -> Self {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth_bits, 0, 0, std::ptr::null_mut());
        assert!(!ctx.is_null());
        let mut buf = vec![0u8; (w * h * 4) as usize];
        let ok = unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, w, h) };
        assert_eq!(ok, 1);
        Offscreen { ctx, buf, w, h }
    }

    /// RGBA at window (x, y), row 0 at the bottom (OSMESA_Y_UP is the default). Like Mesa,
    /// softgl rasterizes lazily: this calls glFinish first, as a C program must.
    pub fn pixel(&self, x: i32, y: i32) -> [u8; 4] {
        assert!(
            x >= 0 && y >= 0 && x < self.w && y < self.h,
            "({x}, {y}) is outside the buffer"
        );
        glFinish();
        let i = ((y * self.w + x) * 4) as usize;
        self.buf[i..i + 4].try_into().unwrap()
    }

    /// The whole RGBA buffer, bottom row first (after glFinish).
    pub fn image(&self) -> Vec<u8> {
        glFinish();
        self.buf.clone()
    }
}

impl Drop for Offscreen {
    fn drop(&mut self) {
        unsafe { OSMesaDestroyContext(self.ctx) };
    }
}

/// Window coordinates as object coordinates: an orthographic projection of (0, 0)–(w, h)
/// with depths in [−depth, depth], and the identity modelview.
pub fn window_projection(w: i32, h: i32, depth: f64) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, w as f64, 0.0, h as f64, -depth, depth);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/// glGetError.
pub fn error() -> u32 {
    glGetError()
}

/// The first value of glGetIntegerv(pname).
pub fn integer(pname: u32) -> i32 {
    let mut v = [0i32; 16];
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    v[0]
}

/// Up to 16 values of glGetFloatv(pname).
pub fn floats(pname: u32) -> [f32; 16] {
    let mut v = [0f32; 16];
    unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
    v
}
