//! Buffer objects (1.5) and the other 1.4 entry points through the C ABI, with hostile
//! sequences: deleting a bound buffer, mapping twice, drawing from a mapped buffer, offsets
//! beyond the buffer, NULL and huge data. Each must give the spec's error (softgl's
//! documented GL_INVALID_OPERATION for sourcing beyond a buffer), draw nothing where it
//! fails, and never crash.

use std::ptr;

use softgl::ffi::*;
use softgl::gl::*;

#[path = "common/offscreen.rs"]
mod offscreen;
use offscreen::*;

fn param(target: u32, pname: u32) -> i32 {
    let mut v = -7;
    unsafe { glGetBufferParameteriv(target, pname, &mut v) };
    v
}

fn pixel_projection(w: i32, h: i32) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, w as f64, 0.0, h as f64, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glClear(GL_COLOR_BUFFER_BIT);
}

/// A buffer bound to GL_ARRAY_BUFFER holding `floats`.
fn array_buffer(floats: &[f32]) -> u32 {
    let mut b = 0;
    unsafe {
        glGenBuffers(1, &mut b);
        glBindBuffer(GL_ARRAY_BUFFER, b);
        glBufferData(
            GL_ARRAY_BUFFER,
            std::mem::size_of_val(floats) as isize,
            floats.as_ptr().cast(),
            GL_STATIC_DRAW,
        );
    }
    b
}

/// A triangle covering pixel (4, 4) of a 16 × 16 window.
const TRIANGLE: [f32; 6] = [1.0, 1.0, 12.0, 1.0, 1.0, 12.0];

#[test]
fn names_bindings_and_queries() {
    let _o = Offscreen::new(8, 8);
    let mut names = [0u32; 3];
    unsafe { glGenBuffers(3, names.as_mut_ptr()) };
    assert!(names.iter().all(|&n| n != 0) && names[0] != names[1]);
    assert_eq!(glIsBuffer(names[0]), 0, "no object before the first bind");
    glBindBuffer(GL_ARRAY_BUFFER, names[0]);
    assert_eq!(glIsBuffer(names[0]), 1);
    assert_eq!(integer(GL_ARRAY_BUFFER_BINDING), names[0] as i32);
    // 1.5: any unused name may be bound (it becomes a buffer).
    glBindBufferARB(GL_ELEMENT_ARRAY_BUFFER_ARB, 1234);
    assert_eq!((error(), glIsBuffer(1234)), (GL_NO_ERROR, 1));
    assert_eq!(integer(GL_ELEMENT_ARRAY_BUFFER_BINDING), 1234);
    assert_eq!(param(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 0);
    assert_eq!(
        param(GL_ARRAY_BUFFER, GL_BUFFER_USAGE),
        GL_STATIC_DRAW as i32
    );
    assert_eq!(
        param(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS),
        GL_READ_WRITE as i32
    );
    assert_eq!(param(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), 0);
    // The array captures the binding at its gl*Pointer call.
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, 16 as *const _);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    assert_eq!(integer(GL_COLOR_ARRAY_BUFFER_BINDING), names[0] as i32);
    assert_eq!(integer(GL_VERTEX_ARRAY_BUFFER_BINDING), 0);
    let mut p = ptr::null_mut();
    unsafe { glGetPointerv(GL_COLOR_ARRAY_POINTER, &mut p) };
    assert_eq!(p as usize, 16, "the pointer is the offset");
    // glPushClientAttrib saves the bindings.
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glBindBuffer(GL_ARRAY_BUFFER, names[1]);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, ptr::null());
    glPopClientAttrib();
    assert_eq!(integer(GL_ARRAY_BUFFER_BINDING), 0);
    assert_eq!(integer(GL_COLOR_ARRAY_BUFFER_BINDING), names[0] as i32);
    // Errors: bad target, bad usage, bad pname; no buffer bound.
    glBindBuffer(GL_TEXTURE_2D, 1);
    assert_eq!(error(), GL_INVALID_ENUM);
    glBindBuffer(GL_ARRAY_BUFFER, names[0]);
    unsafe { glBufferData(GL_ARRAY_BUFFER, 4, ptr::null(), GL_RGBA) };
    assert_eq!(error(), GL_INVALID_ENUM);
    assert_eq!(param(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER), -7);
    assert_eq!(error(), GL_INVALID_ENUM);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    unsafe { glBufferData(GL_ARRAY_BUFFER, 4, ptr::null(), GL_STATIC_DRAW) };
    assert_eq!(error(), GL_INVALID_OPERATION, "buffer 0 has no store");
    assert!(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY).is_null());
    assert_eq!(error(), GL_INVALID_OPERATION);
    unsafe { glGenBuffers(-1, names.as_mut_ptr()) };
    assert_eq!(error(), GL_INVALID_VALUE);
    // Between glBegin and glEnd.
    glBegin(GL_POINTS);
    glBindBuffer(GL_ARRAY_BUFFER, names[0]);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert_eq!(integer(GL_ARRAY_BUFFER_BINDING), 0);
}

#[test]
fn data_sub_data_and_mapping() {
    let _o = Offscreen::new(8, 8);
    let b = array_buffer(&[1.0, 2.0, 3.0, 4.0]);
    assert_eq!(param(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 16);
    let two = [9.0f32, 8.0];
    unsafe { glBufferSubData(GL_ARRAY_BUFFER, 4, 8, two.as_ptr().cast()) };
    let mut back = [0f32; 4];
    unsafe { glGetBufferSubData(GL_ARRAY_BUFFER, 0, 16, back.as_mut_ptr().cast()) };
    assert_eq!((error(), back), (GL_NO_ERROR, [1.0, 9.0, 8.0, 4.0]));
    // Out of range, negative: GL_INVALID_VALUE, nothing written.
    unsafe { glBufferSubData(GL_ARRAY_BUFFER, 12, 8, two.as_ptr().cast()) };
    assert_eq!(error(), GL_INVALID_VALUE);
    unsafe { glBufferSubData(GL_ARRAY_BUFFER, -4, 4, two.as_ptr().cast()) };
    assert_eq!(error(), GL_INVALID_VALUE);
    unsafe {
        glGetBufferSubData(
            GL_ARRAY_BUFFER,
            isize::MAX,
            isize::MAX,
            back.as_mut_ptr().cast(),
        )
    };
    assert_eq!(error(), GL_INVALID_VALUE);
    // Mapping: the pointer reads and writes the store; mapping twice fails.
    let p = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE) as *mut f32;
    assert!(!p.is_null());
    unsafe {
        assert_eq!(*p.add(1), 9.0);
        *p.add(3) = 5.0;
    }
    let mut q = ptr::null_mut();
    unsafe { glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &mut q) };
    assert_eq!(q as *mut f32, p);
    assert_eq!(param(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), 1);
    assert!(glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY).is_null());
    assert_eq!(error(), GL_INVALID_OPERATION, "mapping twice");
    assert_eq!(
        param(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS),
        GL_READ_WRITE as i32
    );
    unsafe { glBufferSubData(GL_ARRAY_BUFFER, 0, 4, two.as_ptr().cast()) };
    assert_eq!(error(), GL_INVALID_OPERATION, "sub-data of a mapped buffer");
    assert_eq!(glUnmapBuffer(GL_ARRAY_BUFFER), 1);
    assert_eq!(glUnmapBuffer(GL_ARRAY_BUFFER), 0);
    assert_eq!(
        error(),
        GL_INVALID_OPERATION,
        "unmapping an unmapped buffer"
    );
    unsafe { glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &mut q) };
    assert!(q.is_null());
    unsafe { glGetBufferSubData(GL_ARRAY_BUFFER, 12, 4, back.as_mut_ptr().cast()) };
    assert_eq!(back[0], 5.0);
    // NULL data: a store of the size, no error; a huge one: GL_OUT_OF_MEMORY, old store kept.
    unsafe { glBufferData(GL_ARRAY_BUFFER, 64, ptr::null(), GL_STREAM_DRAW) };
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(param(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 64);
    unsafe { glBufferData(GL_ARRAY_BUFFER, isize::MAX, ptr::null(), GL_STREAM_DRAW) };
    assert_eq!(error(), GL_OUT_OF_MEMORY);
    assert_eq!(param(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 64);
    unsafe { glBufferData(GL_ARRAY_BUFFER, -1, ptr::null(), GL_STREAM_DRAW) };
    assert_eq!(error(), GL_INVALID_VALUE);
    // glBufferData on a mapped buffer replaces the store and unmaps it.
    assert!(!glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY).is_null());
    unsafe { glBufferData(GL_ARRAY_BUFFER, 8, ptr::null(), GL_STREAM_DRAW) };
    assert_eq!(param(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), 0);
    // Deleting a mapped, bound buffer: unbound, no error, nothing left.
    assert!(!glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY).is_null());
    unsafe { glDeleteBuffers(1, &b) };
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(integer(GL_ARRAY_BUFFER_BINDING), 0);
    assert_eq!(glIsBuffer(b), 0);
}

#[test]
fn draws_source_buffers_and_refuse_bad_ones() {
    let o = Offscreen::new(16, 16);
    pixel_projection(16, 16);
    let b = array_buffer(&TRIANGLE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, ptr::null());
    glColor3f(1.0, 0.0, 0.0);
    unsafe { glDrawArrays(GL_TRIANGLES, 0, 3) };
    assert_eq!((error(), o.pixel(4, 4)[0]), (GL_NO_ERROR, 255));

    // Elements from an element buffer.
    let indices: [u8; 3] = [2, 1, 0];
    let mut e = 0;
    unsafe {
        glGenBuffers(1, &mut e);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, e);
        glBufferData(
            GL_ELEMENT_ARRAY_BUFFER,
            3,
            indices.as_ptr().cast(),
            GL_STATIC_DRAW,
        );
    }
    glColor3f(0.0, 1.0, 0.0);
    unsafe { glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, ptr::null()) };
    assert_eq!((error(), o.pixel(4, 4)[1]), (GL_NO_ERROR, 255));

    // Indices beyond the element buffer; an index beyond the array buffer.
    glColor3f(0.0, 0.0, 1.0);
    unsafe {
        glDrawElements(
            GL_TRIANGLES,
            3,
            GL_UNSIGNED_BYTE,
            ptr::null::<u8>().wrapping_add(1).cast(),
        )
    };
    assert_eq!(error(), GL_INVALID_OPERATION);
    unsafe { glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, ptr::null()) };
    assert_eq!(error(), GL_INVALID_OPERATION, "6 bytes of a 3-byte buffer");
    let far: [u8; 3] = [0, 1, 3];
    unsafe { glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, 3, far.as_ptr().cast()) };
    unsafe { glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, ptr::null()) };
    assert_eq!(
        error(),
        GL_INVALID_OPERATION,
        "vertex 3 lies beyond the buffer"
    );
    // An offset beyond the buffer; a count beyond it.
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glVertexPointer(2, GL_FLOAT, 0, 4096 as *const _);
    unsafe { glDrawArrays(GL_TRIANGLES, 0, 3) };
    assert_eq!(error(), GL_INVALID_OPERATION);
    glVertexPointer(2, GL_FLOAT, 0, usize::MAX as *const _);
    unsafe { glDrawArrays(GL_TRIANGLES, 0, 3) };
    assert_eq!(error(), GL_INVALID_OPERATION, "an offset that overflows");
    glVertexPointer(2, GL_FLOAT, 0, ptr::null());
    unsafe { glDrawArrays(GL_TRIANGLES, 1, 3) };
    assert_eq!(error(), GL_INVALID_OPERATION);
    // Drawing from a mapped buffer.
    assert!(!glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY).is_null());
    unsafe { glDrawArrays(GL_TRIANGLES, 0, 3) };
    assert_eq!(error(), GL_INVALID_OPERATION);
    unsafe { glArrayElement(0) };
    assert_eq!(error(), GL_INVALID_OPERATION);
    glUnmapBuffer(GL_ARRAY_BUFFER);
    glFinish();
    assert_eq!(
        o.pixel(4, 4),
        [0, 255, 0, 255],
        "the failed draws drew nothing"
    );

    // Deleting the bound buffer: the array falls back to client memory, where its
    // "pointer" 0 is NULL: GL_INVALID_OPERATION, no crash.
    unsafe { glDeleteBuffers(1, &b) };
    assert_eq!(integer(GL_VERTEX_ARRAY_BUFFER_BINDING), 0);
    unsafe { glDrawArrays(GL_TRIANGLES, 0, 3) };
    assert_eq!(error(), GL_INVALID_OPERATION);
    glDisableClientState(GL_VERTEX_ARRAY);
}

#[test]
fn display_lists_keep_the_dereferenced_data() {
    let o = Offscreen::new(16, 16);
    pixel_projection(16, 16);
    let _b = array_buffer(&TRIANGLE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, ptr::null());
    let list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    unsafe { glDrawArrays(GL_TRIANGLES, 0, 3) };
    glEndList();
    // Move the triangle away in the buffer: the list still draws the old one.
    let moved = [20.0f32, 20.0, 30.0, 20.0, 20.0, 30.0];
    unsafe { glBufferSubData(GL_ARRAY_BUFFER, 0, 24, moved.as_ptr().cast()) };
    glColor3f(1.0, 1.0, 0.0);
    glCallList(list);
    glFinish();
    assert_eq!((error(), o.pixel(4, 4)), (GL_NO_ERROR, [255, 255, 0, 255]));
    glDisableClientState(GL_VERTEX_ARRAY);
}

#[test]
fn fog_coordinates_secondary_colours_and_blend_factors() {
    let o = Offscreen::new(16, 16);
    pixel_projection(16, 16);
    assert_eq!(integer(GL_FOG_COORDINATE_SOURCE), GL_FRAGMENT_DEPTH as i32);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE as i32);
    assert_eq!(integer(GL_FOG_COORDINATE_SOURCE), GL_FOG_COORDINATE as i32);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_LINEAR as i32);
    assert_eq!(error(), GL_INVALID_ENUM);
    glFogCoordf(2.5);
    assert_eq!(floats(GL_CURRENT_FOG_COORDINATE)[0], 2.5);
    // Linear fog from 0 to 4 at fog coordinate 2.5 (the depth would give none): f = 0.375.
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR as i32);
    glFogf(GL_FOG_START, 0.0);
    glFogf(GL_FOG_END, 4.0);
    let fog_colour = [0.0f32, 0.0, 1.0, 1.0];
    unsafe { glFogfv(GL_FOG_COLOR, fog_colour.as_ptr()) };
    glColor3f(1.0, 0.0, 0.0);
    glRectf(0.0, 0.0, 8.0, 8.0);
    glDisable(GL_FOG);
    glFinish();
    let p = o.pixel(4, 4);
    assert!(
        (p[0] as i32 - 96).abs() <= 1 && (p[2] as i32 - 159).abs() <= 1,
        "{p:?}"
    );

    // Arrays: type and size checks, queries.
    glFogCoordPointer(GL_INT, 0, ptr::null());
    assert_eq!(error(), GL_INVALID_ENUM);
    glSecondaryColorPointer(4, GL_FLOAT, 0, ptr::null());
    assert_eq!(error(), GL_INVALID_VALUE, "size 3 only");
    glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 8, 4096 as *const _);
    assert_eq!(
        integer(GL_SECONDARY_COLOR_ARRAY_TYPE),
        GL_UNSIGNED_BYTE as i32
    );
    assert_eq!(integer(GL_SECONDARY_COLOR_ARRAY_STRIDE), 8);
    glEnableClientState(GL_FOG_COORDINATE_ARRAY);
    assert_eq!(glIsEnabled(GL_FOG_COORDINATE_ARRAY), 1);
    glDisableClientState(GL_FOG_COORDINATE_ARRAY);

    // The colour sum with lighting off.
    glEnable(GL_COLOR_SUM);
    glColor3f(0.5, 0.0, 0.0);
    glSecondaryColor3f(0.25, 0.5, 0.0);
    glRectf(8.0, 8.0, 16.0, 16.0);
    glDisable(GL_COLOR_SUM);
    glFinish();
    let p = o.pixel(12, 12);
    assert!(
        (p[0] as i32 - 191).abs() <= 1 && (p[1] as i32 - 128).abs() <= 1,
        "{p:?}"
    );

    // glBlendFuncSeparate: the four factors, queries, and alpha blended on its own.
    glBlendFuncSeparate(GL_ONE, GL_ZERO, GL_ZERO, GL_ONE);
    assert_eq!(integer(GL_BLEND_SRC_RGB), GL_ONE as i32);
    assert_eq!(integer(GL_BLEND_DST_ALPHA), GL_ONE as i32);
    assert_eq!(integer(GL_BLEND_SRC), GL_ONE as i32);
    glBlendFuncSeparate(GL_ONE, GL_SRC_ALPHA_SATURATE, GL_ONE, GL_ONE);
    assert_eq!(error(), GL_INVALID_ENUM);
    assert_eq!(
        integer(GL_BLEND_DST_RGB),
        GL_ZERO as i32,
        "an error changes nothing"
    );
    glEnable(GL_BLEND);
    glColor4f(0.0, 1.0, 0.0, 0.2);
    glRectf(0.0, 8.0, 8.0, 16.0);
    glDisable(GL_BLEND);
    glFinish();
    // The clear alpha (0) is kept, the colour replaced.
    assert_eq!(o.pixel(4, 12), [0, 255, 0, 0]);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE);
    assert_eq!(integer(GL_BLEND_SRC_ALPHA), GL_SRC_ALPHA as i32);
    assert_eq!(integer(GL_BLEND_DST_ALPHA), GL_ONE as i32);
}

#[test]
fn sample_coverage_is_kept_without_sample_buffers() {
    let _o = Offscreen::new(8, 8);
    assert_eq!((integer(GL_SAMPLE_BUFFERS), integer(GL_SAMPLES)), (0, 0));
    assert_eq!(glIsEnabled(GL_MULTISAMPLE), 1, "initially on");
    glDisable(GL_MULTISAMPLE);
    glEnable(GL_SAMPLE_COVERAGE);
    assert_eq!(
        (glIsEnabled(GL_MULTISAMPLE), glIsEnabled(GL_SAMPLE_COVERAGE)),
        (0, 1)
    );
    glSampleCoverage(0.25, 1);
    assert_eq!(floats(GL_SAMPLE_COVERAGE_VALUE)[0], 0.25);
    assert_eq!(integer(GL_SAMPLE_COVERAGE_INVERT), 1);
    glSampleCoverageARB(7.0, 0);
    assert_eq!(floats(GL_SAMPLE_COVERAGE_VALUE)[0], 1.0, "clamped");
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_MULTISAMPLE);
    glPopAttrib();
    assert_eq!((error(), glIsEnabled(GL_MULTISAMPLE)), (GL_NO_ERROR, 0));
    glBegin(GL_POINTS);
    glSampleCoverage(0.5, 0);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
}
