//! The accumulation buffer (section 4.2.4) through the C ABI: created by
//! OSMesaCreateContextExt's accum argument, glAccum's five operations with their clamps,
//! glClearAccum through glClear, the scissor box and colour mask, the queue flushed before,
//! display lists, and the errors.

use softgl::ffi::*;
use softgl::gl::*;

#[path = "common/offscreen.rs"]
mod offscreen;
use offscreen::*;

/// A context with (accum > 0) or without an accumulation buffer, in window coordinates.
fn context(w: i32, h: i32, accum: i32) -> (*mut OsMesaContext, Vec<u8>) {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, accum, std::ptr::null_mut());
    assert!(!ctx.is_null());
    let mut buf = vec![0u8; (w * h * 4) as usize];
    assert_eq!(
        unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, w, h) },
        1
    );
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, w as f64, 0.0, h as f64, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    (ctx, buf)
}

fn pixel(buf: &[u8], w: i32, x: i32, y: i32) -> [u8; 4] {
    glFinish();
    let i = ((y * w + x) * 4) as usize;
    buf[i..i + 4].try_into().unwrap()
}

fn fill(r: f32, g: f32, b: f32, a: f32) {
    glColor4f(r, g, b, a);
    glRecti(0, 0, 64, 64);
}

#[test]
fn bits_are_reported_and_missing_buffers_are_errors() {
    let (ctx, _buf) = context(4, 4, 0);
    for pname in [
        GL_ACCUM_RED_BITS,
        GL_ACCUM_GREEN_BITS,
        GL_ACCUM_BLUE_BITS,
        GL_ACCUM_ALPHA_BITS,
    ] {
        assert_eq!(integer(pname), 0);
    }
    glAccum(GL_ACCUM, 1.0);
    assert_eq!(error(), GL_INVALID_OPERATION);
    unsafe { OSMesaDestroyContext(ctx) };
    let (ctx, _buf) = context(4, 4, 16);
    for pname in [
        GL_ACCUM_RED_BITS,
        GL_ACCUM_GREEN_BITS,
        GL_ACCUM_BLUE_BITS,
        GL_ACCUM_ALPHA_BITS,
    ] {
        assert_eq!(integer(pname), 16);
    }
    glAccum(GL_RETURN + 10, 1.0);
    assert_eq!(error(), GL_INVALID_ENUM);
    glBegin(GL_POINTS);
    glAccum(GL_ACCUM, 1.0);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    glClear(GL_ACCUM_BUFFER_BIT);
    assert_eq!(error(), GL_NO_ERROR);
    unsafe { OSMesaDestroyContext(ctx) };
}

#[test]
fn accumulate_load_mult_add_return() {
    let (ctx, buf) = context(4, 4, 16);
    glClearAccum(0.0, 0.0, 0.0, 0.0);
    glClear(GL_ACCUM_BUFFER_BIT);
    // Two frames averaged: the draws are queued, glAccum sees them.
    fill(1.0, 0.0, 0.5, 1.0);
    glAccum(GL_ACCUM, 0.5);
    fill(0.0, 1.0, 0.5, 1.0);
    glAccum(GL_ACCUM, 0.5);
    glAccum(GL_RETURN, 1.0);
    assert_eq!(pixel(&buf, 4, 1, 1), [128, 128, 128, 255]);
    // LOAD replaces, MULT and ADD work on the buffer alone.
    fill(0.8, 0.4, 0.2, 1.0);
    glAccum(GL_LOAD, 1.0);
    glAccum(GL_MULT, 0.5);
    glAccum(GL_ADD, 0.15);
    fill(0.0, 0.0, 0.0, 0.0);
    glAccum(GL_RETURN, 1.0);
    assert_eq!(pixel(&buf, 4, 2, 2), [140, 89, 64, 166]);
    assert_eq!(error(), GL_NO_ERROR);
    unsafe { OSMesaDestroyContext(ctx) };
}

#[test]
fn values_clamp_to_minus_one_one_and_return_clamps_to_zero_one() {
    let (ctx, buf) = context(4, 4, 16);
    glClearAccum(2.0, -3.0, 0.5, 0.0); // clamped to [-1, 1] when set
    let mut v = [0f32; 4];
    unsafe { glGetFloatv(GL_ACCUM_CLEAR_VALUE, v.as_mut_ptr()) };
    assert_eq!(v, [1.0, -1.0, 0.5, 0.0]);
    glClear(GL_ACCUM_BUFFER_BIT);
    // 1 + 0.75 stays 1, 0.5 + 0.75 too; −1 + 0.75 is −0.25 (not −3 + 0.75), returned as 0.
    glAccum(GL_ADD, 0.75);
    glAccum(GL_RETURN, 0.5);
    assert_eq!(pixel(&buf, 4, 0, 0), [128, 0, 128, 96]);
    // Far past 1 and back: the buffer held 1, so MULT 0.5 gives 0.5 (not 1.5).
    glAccum(GL_ADD, 4.0);
    glAccum(GL_MULT, 0.5);
    glAccum(GL_RETURN, 1.0);
    assert_eq!(pixel(&buf, 4, 0, 0), [128, 128, 128, 128]);
    // RETURN with a large value saturates at 1 and a negative one at 0.
    glAccum(GL_RETURN, 8.0);
    assert_eq!(pixel(&buf, 4, 0, 0), [255, 255, 255, 255]);
    glAccum(GL_RETURN, -1.0);
    assert_eq!(pixel(&buf, 4, 0, 0), [0, 0, 0, 0]);
    unsafe { OSMesaDestroyContext(ctx) };
}

#[test]
fn scissor_and_colour_mask_limit_the_operations() {
    let (ctx, buf) = context(4, 4, 16);
    glClearAccum(0.5, 0.5, 0.5, 0.5);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 2, 4);
    glClear(GL_ACCUM_BUFFER_BIT);
    glScissor(0, 0, 4, 4);
    glDisable(GL_SCISSOR_TEST);
    glColorMask(1, 0, 1, 1);
    glAccum(GL_RETURN, 1.0);
    glColorMask(1, 1, 1, 1);
    // Columns 0–1 were cleared to 0.5, 2–3 kept the initial zeros; green is masked.
    assert_eq!(pixel(&buf, 4, 1, 0), [128, 0, 128, 128]);
    assert_eq!(pixel(&buf, 4, 3, 0), [0, 0, 0, 0]);
    glEnable(GL_SCISSOR_TEST);
    glScissor(3, 3, 1, 1);
    glAccum(GL_ADD, 0.25);
    glDisable(GL_SCISSOR_TEST);
    glAccum(GL_RETURN, 1.0);
    assert_eq!(pixel(&buf, 4, 3, 3), [64, 64, 64, 64]);
    assert_eq!(pixel(&buf, 4, 3, 2), [0, 0, 0, 0]);
    unsafe { OSMesaDestroyContext(ctx) };
}

#[test]
fn lists_record_accum_and_push_attrib_saves_the_clear_value() {
    let (ctx, buf) = context(2, 2, 16);
    let list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glAccum(GL_ADD, 0.5);
    glEndList();
    glClearAccum(0.0, 0.0, 0.0, 0.0);
    glClear(GL_ACCUM_BUFFER_BIT);
    glCallList(list);
    glCallList(list);
    glAccum(GL_RETURN, 0.5);
    assert_eq!(pixel(&buf, 2, 0, 0), [128, 128, 128, 128]);
    glPushAttrib(GL_ACCUM_BUFFER_BIT);
    glClearAccum(1.0, 1.0, 1.0, 1.0);
    glPopAttrib();
    let mut v = [1f32; 4];
    unsafe { glGetFloatv(GL_ACCUM_CLEAR_VALUE, v.as_mut_ptr()) };
    assert_eq!(v, [0.0; 4]);
    assert_eq!(error(), GL_NO_ERROR);
    unsafe { OSMesaDestroyContext(ctx) };
}
