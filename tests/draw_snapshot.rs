//! The one draw path and its state snapshot, through the C ABI: the lighting set-up is built
//! once per state change whatever the number of draws; every draw — glMaterial inside
//! glBegin/glEnd included — reaches the framebuffer in the order it was issued; a raster
//! flush inside glBegin/glEnd changes nothing.

#[path = "common/offscreen.rs"]
mod offscreen;

use offscreen::Offscreen;
use softgl::ffi::*;
use softgl::gl::*;

fn setup_builds() -> u64 {
    // SAFETY: the test's own context is current on this thread (Offscreen::new).
    let ctx = unsafe { &*softgl::ffi::boundary::current_ptr() };
    ctx.lighting.setup_builds()
}

/// A lit quad over the whole viewport at depth `z`.
fn quad(z: f32) {
    glBegin(GL_QUADS);
    glNormal3f(0.0, 0.0, 1.0);
    glVertex3f(-1.0, -1.0, z);
    glVertex3f(1.0, -1.0, z);
    glVertex3f(1.0, 1.0, z);
    glVertex3f(-1.0, 1.0, z);
    glEnd();
}

fn lit_scene() {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
}

#[test]
fn the_lighting_setup_is_built_once_per_state_change() {
    let _c = Offscreen::new(32, 32);
    lit_scene();
    quad(0.0);
    glFinish();
    let start = setup_builds();
    for _ in 0..100 {
        quad(0.0);
    }
    glFinish();
    assert_eq!(setup_builds(), start, "100 draws, no change: no new build");

    let red = [1.0f32, 0.0, 0.0, 1.0];
    unsafe { glMaterialfv(GL_FRONT, GL_DIFFUSE, red.as_ptr()) };
    for _ in 0..100 {
        quad(0.0);
    }
    glFinish();
    assert_eq!(setup_builds(), start + 1, "one change: one build");

    // Matrix changes between draws do not touch the lighting set-up either.
    for i in 0..100 {
        glPushMatrix();
        glTranslatef(i as f32 * 0.001, 0.0, 0.0);
        quad(0.0);
        glPopMatrix();
    }
    glFinish();
    assert_eq!(setup_builds(), start + 1);

    // Ten changes, each followed by ten draws: ten builds.
    for i in 0..10 {
        let d = [0.1 * i as f32, 0.5, 0.5, 1.0];
        unsafe { glLightfv(GL_LIGHT0, GL_DIFFUSE, d.as_ptr()) };
        for _ in 0..10 {
            quad(0.0);
        }
    }
    glFinish();
    assert_eq!(setup_builds(), start + 11);
}

#[test]
fn a_material_change_inside_glbegin_keeps_the_draw_order() {
    let c = Offscreen::new(16, 16);
    lit_scene();
    // No depth test: the last quad drawn is the one seen.
    let white = [1.0f32, 1.0, 1.0, 1.0];
    unsafe {
        glLightfv(GL_LIGHT0, GL_DIFFUSE, white.as_ptr());
        glMaterialfv(GL_FRONT, GL_DIFFUSE, [1.0f32, 0.0, 0.0, 1.0].as_ptr());
    }
    quad(0.0);
    // A green quad whose material is set between its glBegin and its first vertex, then
    // changed to blue after the first two vertices (those two stay green).
    glBegin(GL_QUADS);
    glNormal3f(0.0, 0.0, 1.0);
    unsafe { glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.0f32, 1.0, 0.0, 1.0].as_ptr()) };
    glVertex3f(-1.0, -1.0, 0.0);
    glVertex3f(1.0, -1.0, 0.0);
    unsafe { glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.0f32, 0.0, 1.0, 1.0].as_ptr()) };
    glVertex3f(1.0, 1.0, 0.0);
    glVertex3f(-1.0, 1.0, 0.0);
    glEnd();
    // Bottom row: green from the two first vertices (plus the ambient 0.2·0.2), no red.
    let p = c.pixel(8, 0);
    assert!(
        p[0] < 60,
        "the red quad drawn first must be under the second: {p:?}"
    );
    assert!(p[1] > 150 && p[2] < 60, "bottom row lit green: {p:?}");
    let p = c.pixel(8, 15);
    assert!(
        p[0] < 60 && p[1] < 60 && p[2] > 150,
        "top row lit blue: {p:?}"
    );
}

#[test]
fn a_raster_flush_inside_glbegin_changes_nothing() {
    fn scene(flush_inside: bool) -> Vec<u8> {
        let c = Offscreen::new(16, 16);
        lit_scene();
        quad(0.5);
        glBegin(GL_TRIANGLES);
        glNormal3f(0.0, 0.0, 1.0);
        unsafe { glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.0f32, 1.0, 0.0, 1.0].as_ptr()) };
        glVertex3f(-1.0, -1.0, 0.0);
        if flush_inside {
            // OSMesaGetDepthBuffer rasterizes everything queued so far.
            let (mut w, mut h, mut bpv) = (0, 0, 0);
            let mut buf = std::ptr::null_mut();
            unsafe { OSMesaGetDepthBuffer(c.ctx, &mut w, &mut h, &mut bpv, &mut buf) };
        }
        unsafe { glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.0f32, 0.0, 1.0, 1.0].as_ptr()) };
        glVertex3f(1.0, -1.0, 0.0);
        glVertex3f(0.0, 1.0, 0.0);
        glEnd();
        c.image()
    }
    let plain = scene(false);
    assert!(plain.chunks(4).any(|p| p[1] > 20), "the triangle was drawn");
    assert_eq!(scene(true), plain);
}
