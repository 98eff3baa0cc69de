//! Deferred T&L on worker threads, through the C ABI: draws handed to the workers while the
//! program goes on reach the picture in draw order, survive switching contexts, and a context
//! destroyed with work in flight neither hangs nor crashes.

use softgl::ffi::*;
use softgl::gl::*;

#[path = "common/offscreen.rs"]
mod offscreen;
use offscreen::*;

const W: i32 = 96;
const H: i32 = 96;

fn lit_state() {
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    let pos = [1.0f32, 2.0, 3.0, 0.0];
    unsafe { glLightfv(GL_LIGHT0, GL_POSITION, pos.as_ptr()) };
    let spec = [1.0f32, 1.0, 1.0, 1.0];
    unsafe { glMaterialfv(GL_FRONT, GL_SPECULAR, spec.as_ptr()) };
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.5, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, 0.0, -3.0);
}

/// Strips `first..last` of a sphere of 64 × 64 quads (130 vertices a strip: enough strips
/// make several worker jobs), each strip in a colour of its own so that order matters where
/// strips overlap on screen.
fn sphere_strips(first: i32, last: i32) {
    let (slices, stacks) = (64, 64);
    for j in first..last {
        glColor3f(
            j as f32 / stacks as f32,
            0.5,
            1.0 - j as f32 / stacks as f32,
        );
        glBegin(GL_TRIANGLE_STRIP);
        for i in 0..=slices {
            for jj in [j, j + 1] {
                let t = std::f32::consts::PI * jj as f32 / stacks as f32;
                let p = 2.0 * std::f32::consts::PI * i as f32 / slices as f32;
                let (x, y, z) = (t.sin() * p.cos(), t.cos(), t.sin() * p.sin());
                glNormal3f(x, y, z);
                glVertex3f(x, y, z);
            }
        }
        glEnd();
    }
}

fn draw_all() {
    glClearColor(0.1, 0.1, 0.1, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    sphere_strips(0, 64);
}

#[test]
fn handed_off_draws_keep_their_order_across_context_switches() {
    // The picture drawn in one go.
    let want = {
        let o = Offscreen::new(W, H);
        lit_state();
        glEnable(GL_COLOR_MATERIAL);
        draw_all();
        o.image()
    };
    // The same, interrupted twice by another context drawing something else.
    let a = Offscreen::new(W, H);
    lit_state();
    glEnable(GL_COLOR_MATERIAL);
    glClearColor(0.1, 0.1, 0.1, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    sphere_strips(0, 40); // 5 200 vertices: one job handed off, the rest pending
    let b = Offscreen::new(W, H); // current now: A's work must still land in A's buffer
    lit_state();
    sphere_strips(10, 50);
    let ok = unsafe { OSMesaMakeCurrent(a.ctx, a.buf.as_ptr() as *mut _, GL_UNSIGNED_BYTE, W, H) };
    assert_eq!(ok, 1);
    sphere_strips(40, 64);
    let got = a.image();
    assert!(
        got == want,
        "the interrupted picture differs from the one drawn in one go"
    );
    // B's own picture is a (partial) sphere, not empty.
    let ok = unsafe { OSMesaMakeCurrent(b.ctx, b.buf.as_ptr() as *mut _, GL_UNSIGNED_BYTE, W, H) };
    assert_eq!(ok, 1);
    let lit = b.image().chunks(4).filter(|p| p[..3] != [0, 0, 0]).count();
    assert!(lit > 500, "context B drew {lit} pixels");
}

#[test]
fn a_context_destroyed_with_work_in_flight_goes_quietly() {
    for _ in 0..3 {
        let o = Offscreen::new(W, H);
        lit_state();
        draw_all(); // far more than one job's worth of vertices, never finished
        drop(o);
    }
    // And the next context works as usual.
    let o = Offscreen::new(W, H);
    lit_state();
    draw_all();
    let lit = o
        .image()
        .chunks(4)
        .filter(|p| p[..3] != [25, 25, 25])
        .count();
    assert!(lit > 2000, "{lit} sphere pixels");
    assert_eq!(error(), GL_NO_ERROR);
}

/// Many glBegin/glEnd blocks of one smooth quad each (Mesa joins such blocks into one draw,
/// and so does softgl), then one block whose quad crosses the window's edge: the clipped
/// block makes its draw split quads along 1–3. Which blocks share that draw must not depend
/// on the thread count (a hand-off to a worker ends a join on one count only, unless the
/// join stops at the same points on every count).
fn quad_blocks() -> Vec<u8> {
    let o = Offscreen::new(W, H);
    glShadeModel(GL_SMOOTH);
    window_projection(W, H, 1.0);
    // 900 blocks = 3600 vertices: past the first hand-off point (2048).
    for k in 0..900 {
        let (x, y) = ((k % 30) as f32 * 3.0, (k / 30) as f32 * 3.0);
        glBegin(GL_QUADS);
        glColor3f(1.0, 0.0, 0.0);
        glVertex2f(x, y);
        glColor3f(0.0, 0.0, 0.0);
        glVertex2f(x + 3.0, y);
        glColor3f(0.0, 0.0, 1.0);
        glVertex2f(x + 3.0, y + 3.0);
        glColor3f(0.0, 0.0, 0.0);
        glVertex2f(x, y + 3.0);
        glEnd();
    }
    glBegin(GL_QUADS);
    glColor3f(0.0, 1.0, 0.0);
    glVertex2f(90.0, 90.0);
    glVertex2f(120.0, 90.0);
    glVertex2f(120.0, 120.0);
    glVertex2f(90.0, 120.0);
    glEnd();
    o.image()
}

/// The pictures `draw` makes with SOFTGL_THREADS 1, 2 and 3. The thread count is read once
/// per process: this runs `test` (the caller) again in child processes with SOFTGL_THREADS
/// set, each writing its picture to the file `child` names; in such a child it writes the
/// picture and returns None.
fn by_thread_count(test: &str, child: &str, draw: fn() -> Vec<u8>) -> Option<Vec<Vec<u8>>> {
    if let Ok(out) = std::env::var(child) {
        std::fs::write(out, draw()).unwrap();
        return None;
    }
    let dir = std::env::temp_dir().join(format!("softgl-{test}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let pictures = ["1", "2", "3"]
        .iter()
        .map(|threads| {
            let out = dir.join(format!("threads-{threads}.raw"));
            let status = std::process::Command::new(std::env::current_exe().unwrap())
                .args(["--exact", test, "--test-threads=1"])
                .env("SOFTGL_THREADS", threads)
                .env(child, &out)
                .status()
                .unwrap();
            assert!(status.success(), "the child with {threads} threads failed");
            std::fs::read(&out).unwrap()
        })
        .collect();
    let _ = std::fs::remove_dir_all(&dir);
    Some(pictures)
}

/// Asserts that every picture is the first.
fn all_alike(pictures: &[Vec<u8>]) {
    for (i, p) in pictures.iter().enumerate().skip(1) {
        let differ = p
            .chunks(4)
            .zip(pictures[0].chunks(4))
            .filter(|(a, b)| a != b)
            .count();
        assert_eq!(
            differ,
            0,
            "{differ} pixels differ between 1 and {} threads",
            i + 1
        );
    }
}

#[test]
fn joined_quad_blocks_do_not_depend_on_the_thread_count() {
    let Some(pictures) = by_thread_count(
        "joined_quad_blocks_do_not_depend_on_the_thread_count",
        "SOFTGL_TEST_QUAD_BLOCKS_OUT",
        quad_blocks,
    ) else {
        return;
    };
    assert_eq!(pictures[0].len(), (W * H * 4) as usize);
    let lit = pictures[0]
        .chunks(4)
        .filter(|p| p[..3] != [0, 0, 0])
        .count();
    assert!(lit > 5000, "only {lit} pixels drawn");
    all_alike(&pictures);
}

/// A stippled line strip and an outlined stippled polygon of 3 × 2048 vertices each, drawn
/// in parts of 37 (so their parts would straddle many worker jobs), between draws of
/// their own, then again uncut: both pictures, one after the other.
fn stippled_parts() -> Vec<u8> {
    let picture = |part: usize| {
        softgl::commands::arrays::set_part_size_for_tests(part);
        let o = Offscreen::new(W, H);
        glClearColor(0.0, 0.0, 0.0, 1.0);
        glClear(GL_COLOR_BUFFER_BIT);
        glEnable(GL_LINE_STIPPLE);
        glLineStipple(2, 0x1f3d);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        sphere_strips(0, 20);
        for mode in [GL_LINE_STRIP, GL_POLYGON] {
            glColor3f(1.0, 0.8, 0.2);
            glBegin(mode);
            for k in 0..3 * 2048 {
                let a = k as f32 * 0.37;
                let r = 0.2 + 0.7 * ((k * 7919) % 1000) as f32 / 1000.0;
                glVertex2f(r * a.cos(), r * a.sin());
            }
            glEnd();
            sphere_strips(20, 40);
        }
        let image = o.image();
        softgl::commands::arrays::set_part_size_for_tests(softgl::commands::arrays::CHUNK);
        image
    };
    let mut both = picture(37);
    both.extend(picture(usize::MAX));
    both
}

#[test]
fn stippled_strip_and_polygon_parts_do_not_depend_on_the_thread_count() {
    let Some(pictures) = by_thread_count(
        "stippled_strip_and_polygon_parts_do_not_depend_on_the_thread_count",
        "SOFTGL_TEST_STIPPLED_PARTS_OUT",
        stippled_parts,
    ) else {
        return;
    };
    let half = (W * H * 4) as usize;
    assert_eq!(pictures[0].len(), 2 * half);
    let (cut, uncut) = pictures[0].split_at(half);
    assert!(
        cut.chunks(4).filter(|p| p[..3] != [0, 0, 0]).count() > 2000,
        "the lines are drawn"
    );
    assert!(cut == uncut, "the parts draw what the uncut draws");
    all_alike(&pictures);
}
