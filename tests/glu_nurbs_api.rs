//! GLU NURBS through the C ABI: hostile input (bad knot vectors, an order above the
//! number of control points, NULL handles and arrays, unknown types and properties) goes
//! to the GLU_NURBS_ERROR callback with GLU's codes and never crashes or raises a GL error;
//! the properties read back; the tessellator callbacks receive the evaluated vertices
//! with the user data.

use std::sync::Mutex;

use softgl::ffi::types::{GLenum, GLfloat};
use softgl::ffi::*;
use softgl::gl::*;

#[path = "common/offscreen.rs"]
mod offscreen;
use offscreen::*;

static ERRORS: Mutex<Vec<u32>> = Mutex::new(Vec::new());
static VERTICES: Mutex<Vec<([f32; 3], usize)>> = Mutex::new(Vec::new());

extern "C" fn on_error(code: GLenum) {
    ERRORS.lock().unwrap().push(code);
}

extern "C" fn on_vertex(p: *mut GLfloat, data: *mut libc::c_void) {
    // SAFETY: three floats, as GLU_NURBS_VERTEX_DATA promises.
    let v = unsafe { [*p, *p.add(1), *p.add(2)] };
    VERTICES.lock().unwrap().push((v, data as usize));
}

fn callback<T>(f: T) -> Option<extern "C" fn()> {
    assert_eq!(
        std::mem::size_of::<T>(),
        std::mem::size_of::<extern "C" fn()>()
    );
    // SAFETY: a function pointer of another signature, as gluNurbsCallback takes it.
    Some(unsafe { std::mem::transmute_copy::<T, extern "C" fn()>(&f) })
}

fn take_errors() -> Vec<u32> {
    std::mem::take(&mut *ERRORS.lock().unwrap())
}

fn n(k: u32) -> u32 {
    GLU_NURBS_ERROR1 + k - 1
}

#[test]
fn hostile_input_reaches_the_error_callback() {
    let _ctx = Offscreen::new(32, 32);
    unsafe {
        // A NULL handle is ignored everywhere.
        let null = std::ptr::null_mut();
        gluBeginCurve(null);
        gluNurbsProperty(null, GLU_CULLING, 1.0);
        gluEndSurface(null);
        gluDeleteNurbsRenderer(null);

        let nurb = gluNewNurbsRenderer();
        gluNurbsCallback(
            nurb,
            GLU_NURBS_ERROR,
            callback(on_error as extern "C" fn(GLenum)),
        );
        let mut knots = [0.0f32, 0.0, 1.0, 1.0];
        let mut bad = [0.0f32, 1.0, 0.5, 2.0, 3.0, 3.0];
        let mut points = [0.0f32; 24];
        let p = points.as_mut_ptr();
        gluBeginCurve(nurb);
        // Order 4 with 4 knots: no control points (order > count).
        gluNurbsCurve(nurb, 4, knots.as_mut_ptr(), 3, p, 4, GL_MAP1_VERTEX_3);
        gluNurbsCurve(nurb, 6, bad.as_mut_ptr(), 3, p, 2, GL_MAP1_VERTEX_3);
        gluNurbsCurve(nurb, 4, std::ptr::null_mut(), 3, p, 2, GL_MAP1_VERTEX_3);
        gluNurbsCurve(
            nurb,
            4,
            knots.as_mut_ptr(),
            3,
            std::ptr::null_mut(),
            2,
            GL_MAP1_VERTEX_3,
        );
        gluNurbsCurve(nurb, 4, knots.as_mut_ptr(), -3, p, 2, GL_MAP1_VERTEX_3);
        gluNurbsCurve(nurb, 4, knots.as_mut_ptr(), 3, p, 2, 12345);
        gluNurbsCurve(nurb, 4, knots.as_mut_ptr(), 3, p, 0, GL_MAP1_VERTEX_3);
        gluNurbsCurve(nurb, -4, knots.as_mut_ptr(), 3, p, 2, GL_MAP1_VERTEX_3);
        gluEndCurve(nurb);
        assert_eq!(
            take_errors(),
            vec![n(2), n(4), n(36), n(36), n(34), n(35), n(1), n(33), n(8)]
        );
        // Surfaces: NULL arrays, a trim outside a surface, an unclosed trimming loop.
        gluBeginSurface(nurb);
        gluNurbsSurface(
            nurb,
            4,
            knots.as_mut_ptr(),
            4,
            std::ptr::null_mut(),
            6,
            3,
            p,
            2,
            2,
            GL_MAP2_VERTEX_3,
        );
        gluEndSurface(nurb);
        gluBeginTrim(nurb);
        gluPwlCurve(nurb, 2, p, 2, GLU_MAP1_TRIM_2);
        gluPwlCurve(nurb, -2, p, 2, GLU_MAP1_TRIM_2);
        gluBeginSurface(nurb);
        gluNurbsSurface(
            nurb,
            4,
            knots.as_mut_ptr(),
            4,
            knots.as_mut_ptr(),
            6,
            3,
            p,
            2,
            2,
            GL_MAP2_VERTEX_3,
        );
        gluBeginTrim(nurb);
        let mut open = [0.0f32, 0.0, 1.0, 0.0, 1.0, 1.0];
        gluPwlCurve(nurb, 3, open.as_mut_ptr(), 2, GLU_MAP1_TRIM_2);
        gluPwlCurve(nurb, 3, open.as_mut_ptr(), 2, GL_MAP1_VERTEX_3);
        gluEndTrim(nurb);
        gluEndSurface(nurb);
        assert_eq!(
            take_errors(),
            vec![n(36), n(8), n(15), n(19), n(33), n(14), n(31)]
        );
        // Unknown callbacks and properties: GLU_INVALID_ENUM; a bad value is ignored.
        gluNurbsCallback(nurb, 4242, None);
        gluNurbsProperty(nurb, 4242, 1.0);
        gluNurbsProperty(nurb, GLU_DISPLAY_MODE, 3.5);
        let mut v = 0.0f32;
        gluGetNurbsProperty(nurb, GLU_DISPLAY_MODE, &mut v);
        assert_eq!(v, GLU_FILL as f32);
        gluGetNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, std::ptr::null_mut());
        gluLoadSamplingMatrices(nurb, std::ptr::null(), std::ptr::null(), std::ptr::null());
        assert_eq!(
            take_errors(),
            vec![GLU_INVALID_ENUM, GLU_INVALID_ENUM, n(36)]
        );
        assert_eq!(error(), GL_NO_ERROR);
        gluDeleteNurbsRenderer(nurb);
    }
    // Every NURBS error has a description.
    for k in 1..=37 {
        assert!(!gluErrorString(n(k)).is_null(), "error {k}");
    }
}

#[test]
fn tessellator_mode_calls_back_with_the_surface() {
    let _ctx = Offscreen::new(32, 32);
    unsafe {
        let nurb = gluNewNurbsRenderer();
        gluNurbsProperty(nurb, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR as f32);
        gluNurbsProperty(nurb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE as f32);
        gluNurbsProperty(nurb, GLU_U_STEP, 2.0);
        gluNurbsProperty(nurb, GLU_V_STEP, 2.0);
        let mut v = 0.0f32;
        gluGetNurbsProperty(nurb, GLU_NURBS_MODE, &mut v);
        assert_eq!(v, GLU_NURBS_TESSELLATOR as f32);
        gluNurbsCallback(
            nurb,
            GLU_NURBS_VERTEX_DATA,
            callback(on_vertex as extern "C" fn(*mut GLfloat, *mut libc::c_void)),
        );
        gluNurbsCallbackData(nurb, 77 as *mut libc::c_void);
        let mut knots = [0.0f32, 0.0, 1.0, 1.0];
        // A bilinear patch: z = x·y over [-1, 1]².
        let mut ctl = [
            -1.0f32, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0, -1.0, -1.0, 1.0, 1.0, 1.0,
        ];
        gluBeginSurface(nurb);
        gluNurbsSurface(
            nurb,
            4,
            knots.as_mut_ptr(),
            4,
            knots.as_mut_ptr(),
            6,
            3,
            ctl.as_mut_ptr(),
            2,
            2,
            GL_MAP2_VERTEX_3,
        );
        gluEndSurface(nurb);
        gluDeleteNurbsRenderer(nurb);
    }
    let got = std::mem::take(&mut *VERTICES.lock().unwrap());
    assert_eq!(got.len(), 12, "{got:?}");
    for (p, data) in got {
        assert_eq!(data, 77);
        assert!((p[2] - p[0] * p[1]).abs() < 1e-6, "{p:?}");
        assert!(p[0].fract() == 0.0 && p[1].fract() == 0.0, "{p:?}");
    }
    // Nothing reached GL.
    assert_eq!(error(), GL_NO_ERROR);
}
