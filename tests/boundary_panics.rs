//! A panic in softgl's own code inside a GL, a GLU, a GLUT and an OSMesa entry point: the
//! host program survives with the entry point's documented fallback (src/ffi/boundary.rs),
//! and glutMainLoop ends the process with a one-line message and status 70, not an abort.
//!
//! `SOFTGL_TEST_PANIC=<entry point>` makes that entry point panic inside its boundary; it is
//! read once per process, so each case runs this test binary again as a child process
//! (`CHILD_VAR` names the case), with the trigger set.

#[path = "common/offscreen.rs"]
mod offscreen;

use std::process::{Command, Output};

use offscreen::{error, integer, Offscreen};
use softgl::ffi::*;
use softgl::gl::*;

const CHILD_VAR: &str = "SOFTGL_BOUNDARY_CHILD";

/// Runs test `name` of this binary again with `SOFTGL_TEST_PANIC=target`.
fn run_child(name: &str, target: &str) -> Output {
    Command::new(std::env::current_exe().unwrap())
        .args(["--exact", name, "--nocapture", "--test-threads=1"])
        .env(CHILD_VAR, name)
        .env(softgl::ffi::boundary::TEST_PANIC_VAR, target)
        .env_remove("SOFTGL_DEBUG")
        .output()
        .unwrap()
}

fn in_child(name: &str) -> bool {
    std::env::var(CHILD_VAR).is_ok_and(|v| v == name)
}

/// The child passed, and its stderr holds exactly one report of the caught panic, with
/// Rust's own multi-line panic report suppressed.
fn assert_survived(out: &Output, target: &str) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "the child failed ({}):\n{stderr}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout)
    );
    let reports: Vec<&str> = stderr
        .lines()
        .filter(|l| l.contains(&format!("internal error in {target}:")))
        .collect();
    assert_eq!(reports.len(), 1, "one report expected, stderr:\n{stderr}");
    assert!(reports[0].contains("SOFTGL_TEST_PANIC"), "{}", reports[0]);
    assert!(!stderr.contains("panicked at"), "stderr:\n{stderr}");
}

#[test]
fn gl_entry_points_fall_back_and_the_context_stays_usable() {
    const NAME: &str = "gl_entry_points_fall_back_and_the_context_stays_usable";
    if !in_child(NAME) {
        return assert_survived(&run_child(NAME, "glClear"), "glClear");
    }
    let o = Offscreen::new(4, 4);
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT); // panics inside: ignored, no error recorded
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(o.pixel(1, 1), [0, 0, 0, 0], "the clear did not happen");
    // The context is intact: other commands work, state reads back.
    glEnable(GL_DEPTH_TEST);
    assert_eq!(glIsEnabled(GL_DEPTH_TEST), 1);
    assert_eq!(integer(GL_MATRIX_MODE), GL_MODELVIEW as i32);
}

#[test]
fn a_gl_query_that_panics_returns_its_fallback() {
    const NAME: &str = "a_gl_query_that_panics_returns_its_fallback";
    if !in_child(NAME) {
        return assert_survived(&run_child(NAME, "glGenLists"), "glGenLists");
    }
    let _o = Offscreen::new(4, 4);
    assert_eq!(glGenLists(3), 0, "GLuint fallback: 0");
    assert_eq!(glIsList(1), 0);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn glu_entry_point_falls_back() {
    const NAME: &str = "glu_entry_point_falls_back";
    if !in_child(NAME) {
        return assert_survived(&run_child(NAME, "gluNewQuadric"), "gluNewQuadric");
    }
    let _o = Offscreen::new(4, 4);
    assert!(gluNewQuadric().is_null(), "pointer fallback: NULL");
    // Other GLU calls still work.
    let m = [
        1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    ];
    let view = [0, 0, 4, 4];
    let (mut x, mut y, mut z) = (0.0, 0.0, 0.0);
    let ok = unsafe {
        gluProject(
            0.0,
            0.0,
            0.0,
            m.as_ptr(),
            m.as_ptr(),
            view.as_ptr(),
            &mut x,
            &mut y,
            &mut z,
        )
    };
    assert_eq!((ok, x, y, z), (1, 2.0, 2.0, 0.5));
}

#[test]
fn osmesa_entry_point_falls_back() {
    const NAME: &str = "osmesa_entry_point_falls_back";
    if !in_child(NAME) {
        let target = "OSMesaGetColorBuffer";
        return assert_survived(&run_child(NAME, target), target);
    }
    let o = Offscreen::new(4, 4);
    let (mut w, mut h, mut f) = (-1, -1, -1);
    let mut p = std::ptr::null_mut();
    let ok = unsafe { OSMesaGetColorBuffer(o.ctx, &mut w, &mut h, &mut f, &mut p) };
    assert_eq!(ok, 0, "GLboolean fallback: GL_FALSE");
    assert_eq!((w, h, f), (-1, -1, -1), "nothing written");
    // The context keeps working.
    glClearColor(0.0, 1.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    assert_eq!(o.pixel(0, 0), [0, 255, 0, 255]);
}

extern "C" fn display() {
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
}

#[test]
fn a_panic_in_glut_main_loop_ends_the_program_with_a_message() {
    const NAME: &str = "a_panic_in_glut_main_loop_ends_the_program_with_a_message";
    if !in_child(NAME) {
        let out = run_child(NAME, "glutMainLoop");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(
            out.status.code(),
            Some(softgl::ffi::boundary::PANIC_EXIT_STATUS),
            "an exit status, not a signal ({}); stderr:\n{stderr}",
            out.status
        );
        let reports: Vec<&str> = stderr
            .lines()
            .filter(|l| l.contains("internal error in glutMainLoop:"))
            .collect();
        assert_eq!(reports.len(), 1, "stderr:\n{stderr}");
        assert!(
            reports[0].contains("the program is ended"),
            "{}",
            reports[0]
        );
        assert!(!stderr.contains("panicked at"), "stderr:\n{stderr}");
        assert!(!stderr.contains("reached the end"), "stderr:\n{stderr}");
        return;
    }
    let mut argc = 1;
    let mut arg0 = *b"test\0";
    let mut argv = [
        arg0.as_mut_ptr().cast::<libc::c_char>(),
        std::ptr::null_mut(),
    ];
    unsafe { glutInit(&mut argc, argv.as_mut_ptr()) };
    glutInitWindowSize(8, 8);
    unsafe { glutCreateWindow(c"boundary".as_ptr()) };
    glutDisplayFunc(Some(display));
    glutMainLoop();
    eprintln!("reached the end: glutMainLoop returned");
}
