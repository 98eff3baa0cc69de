//! Point parameters (1.4) and occlusion queries (1.5) through the C ABI: defaults, errors,
//! glGet, glPushAttrib(GL_POINT_BIT), display lists, and sample counts of known areas.

use softgl::ffi::*;
use softgl::gl::*;

#[path = "common/offscreen.rs"]
mod offscreen;
use offscreen::*;

fn ortho(o: Offscreen) -> Offscreen {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    o
}

#[test]
fn point_parameters_defaults_errors_and_attrib() {
    let _o = Offscreen::new(16, 16);
    assert_eq!(floats(GL_POINT_SIZE_MIN)[0], 0.0);
    assert_eq!(floats(GL_POINT_FADE_THRESHOLD_SIZE)[0], 1.0);
    assert_eq!(
        &floats(GL_POINT_DISTANCE_ATTENUATION)[..3],
        &[1.0, 0.0, 0.0]
    );
    assert!(floats(GL_POINT_SIZE_MAX)[0] >= 1.0);
    glPointParameterf(GL_POINT_SIZE_MIN, -1.0);
    assert_eq!(error(), GL_INVALID_VALUE);
    glPointParameterf(GL_POINT_SIZE_MIN, 2.0);
    glPointParameteri(GL_POINT_SIZE_MAX, 9);
    glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 1.0);
    assert_eq!(
        error(),
        GL_INVALID_ENUM,
        "the attenuation takes three values"
    );
    glPointParameterf(GL_LINE_WIDTH, 1.0);
    assert_eq!(error(), GL_INVALID_ENUM);
    let abc = [0.5f32, 0.25, 0.125];
    glPushAttrib(GL_POINT_BIT);
    unsafe { glPointParameterfvARB(GL_POINT_DISTANCE_ATTENUATION_ARB, abc.as_ptr()) };
    assert_eq!(&floats(GL_POINT_DISTANCE_ATTENUATION)[..3], &abc);
    glPointParameterfEXT(GL_POINT_SIZE_MIN_EXT, 3.0);
    glPopAttrib();
    assert_eq!(
        &floats(GL_POINT_DISTANCE_ATTENUATION)[..3],
        &[1.0, 0.0, 0.0]
    );
    assert_eq!(floats(GL_POINT_SIZE_MIN)[0], 2.0);
    assert_eq!(integer(GL_POINT_SIZE_MAX), 9);
    let list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPointParameterf(GL_POINT_SIZE_MIN, 5.0);
    glEndList();
    assert_eq!(floats(GL_POINT_SIZE_MIN)[0], 2.0, "compiled, not run");
    glCallList(list);
    assert_eq!(floats(GL_POINT_SIZE_MIN)[0], 5.0);
    assert_eq!(error(), GL_NO_ERROR);
}

/// Under glOrtho the eye distance of a point at (x, y, 0) is √(x² + y²): with a = 0, c = 1
/// a point of size 32 at distance 4 is drawn 8 pixels wide; the minimum clamps it.
#[test]
fn attenuated_points_have_the_derived_size() {
    let o = ortho(Offscreen::new(64, 64));
    let coverage = |o: &Offscreen| (0..64).filter(|&x| o.pixel(x, 20)[0] > 0).count();
    let abc = [0.0f32, 0.0, 1.0];
    unsafe { glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, abc.as_ptr()) };
    glPointSize(32.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    glVertex2f(0.0, 0.0); // d = 0: 1 / 0 → infinite, clamped to GL_POINT_SIZE_MAX
    glEnd();
    glFinish();
    glClear(GL_COLOR_BUFFER_BIT);
    glTranslatef(0.0, 16.0, 0.0);
    glBegin(GL_POINTS);
    glVertex2f(32.5, 4.5); // d = √(32.5² + 20.5²) ≈ 38.4: size 32 / 38.4 < 1 → 1 pixel
    glEnd();
    glFinish();
    assert_eq!(coverage(&o), 1);
    glPointParameterf(GL_POINT_SIZE_MIN, 6.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    glVertex2f(32.5, 4.5);
    glEnd();
    glFinish();
    assert_eq!(coverage(&o), 6, "clamped to GL_POINT_SIZE_MIN");
    glLoadIdentity();
    glPointParameterf(GL_POINT_SIZE_MIN, 0.0);
    let abc = [0.0f32, 0.25, 0.0];
    unsafe { glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, abc.as_ptr()) };
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    glVertex2f(12.0, 16.0); // d = 20: 32 · √(1 / 5) ≈ 14.3 → 14 pixels
    glEnd();
    glFinish();
    let row = (0..64).filter(|&x| o.pixel(x, 16)[0] > 0).count();
    assert_eq!(row, 14);
}

fn rect(x0: f32, y0: f32, x1: f32, y1: f32, z: f32) {
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

fn result(q: u32) -> (u32, u32) {
    let (mut n, mut available) = (0u32, 0u32);
    unsafe {
        glGetQueryObjectuiv(q, GL_QUERY_RESULT, &mut n);
        glGetQueryObjectuiv(q, GL_QUERY_RESULT_AVAILABLE, &mut available);
    }
    (n, available)
}

#[test]
fn occlusion_queries_count_fragments_past_the_depth_test() {
    let _o = ortho(Offscreen::new(64, 64));
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    let mut q = [0u32; 3];
    unsafe { glGenQueries(3, q.as_mut_ptr()) };
    assert_eq!(glIsQuery(q[0]), 0, "no object before glBeginQuery");
    rect(0.0, 0.0, 32.0, 64.0, 0.0); // the wall: the left half
    glColorMask(0, 0, 0, 0);
    glDepthMask(0);
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    rect(16.0, 10.0, 48.0, 20.0, -0.5); // behind: only x 32..48 passes
    let mut current = 0;
    unsafe { glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &mut current) };
    assert_eq!(current as u32, q[0]);
    let mut n = 7u32;
    unsafe { glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &mut n) };
    assert_eq!(
        error(),
        GL_INVALID_OPERATION,
        "the active query has no result"
    );
    assert_eq!(n, 7);
    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    assert_eq!(error(), GL_INVALID_OPERATION, "one active query at a time");
    glEndQuery(GL_SAMPLES_PASSED);
    assert_eq!(result(q[0]), (16 * 10, 1));
    // A display list with a query inside, and a glFinish in the middle.
    let list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    rect(40.0, 40.0, 50.0, 45.0, 0.5);
    glEndList();
    glCallList(list);
    glFinish();
    rect(40.0, 50.0, 50.0, 55.0, 0.5);
    glEndQueryARB(GL_SAMPLES_PASSED_ARB);
    assert_eq!(result(q[1]), (100, 1));
    // Nothing counts outside a query; the alpha test's rejects don't count.
    rect(40.0, 40.0, 50.0, 45.0, 0.5);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5);
    glBeginQueryARB(GL_SAMPLES_PASSED, q[2]);
    glColor4f(1.0, 1.0, 1.0, 0.25);
    rect(40.0, 40.0, 50.0, 45.0, 0.5);
    glEndQuery(GL_SAMPLES_PASSED);
    assert_eq!(result(q[2]), (0, 1));
    assert_eq!(result(q[1]), (100, 1), "unchanged");
    assert_eq!(glIsQueryARB(q[2]), 1);
    assert_eq!(error(), GL_NO_ERROR);
    glEndQuery(GL_SAMPLES_PASSED);
    assert_eq!(error(), GL_INVALID_OPERATION);
    glBeginQuery(GL_TEXTURE_2D, q[0]);
    assert_eq!(error(), GL_INVALID_ENUM);
    glBeginQuery(GL_SAMPLES_PASSED, 0);
    assert_eq!(error(), GL_INVALID_OPERATION);
    unsafe { glDeleteQueries(3, q.as_ptr()) };
    assert_eq!(glIsQuery(q[0]), 0);
    unsafe { glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &mut n) };
    assert_eq!(error(), GL_INVALID_OPERATION, "deleted");
}
