//! Textured primitives other than filled triangles, through the C ABI: a point takes the
//! texel under its (constant) coordinates, magnified (section 3.8.8: its derivatives are
//! zero); the environment applies before the colour sum.

#[path = "common/offscreen.rs"]
mod offscreen;

use offscreen::{error, Offscreen};
use softgl::ffi::*;
use softgl::gl::*;

const TEXELS: [[u8; 3]; 4] = [[255, 0, 0], [0, 255, 0], [0, 0, 255], [255, 255, 0]];

#[test]
fn points_take_the_texel_under_their_coordinates() {
    let c = Offscreen::new(16, 16);
    let texels: Vec<u8> = TEXELS.iter().flatten().copied().collect();
    unsafe {
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGB as i32,
            2,
            2,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            texels.as_ptr().cast(),
        );
    }
    // The minification filter is never used for a point; the default needs mipmaps, so
    // an incomplete texture would draw untextured: set a complete one.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE as i32);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 16.0, 0.0, 16.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glColor3f(1.0, 1.0, 0.5);
    glBegin(GL_POINTS);
    for (k, (s, t)) in [(0.25f32, 0.25f32), (0.75, 0.25), (0.25, 0.75), (0.75, 0.75)]
        .into_iter()
        .enumerate()
    {
        glTexCoord2f(s, t);
        glVertex2f(2.5 + 3.0 * k as f32, 8.5);
    }
    glEnd();
    assert_eq!(error(), GL_NO_ERROR);
    for (k, texel) in TEXELS.iter().enumerate() {
        let p = c.pixel(2 + 3 * k as i32, 8);
        // MODULATE: texel × (1, 1, 0.5).
        let want = [texel[0], texel[1], (texel[2] as f32 * 0.5).round() as u8];
        for ch in 0..3 {
            assert!(
                (p[ch] as i32 - want[ch] as i32).abs() <= 1,
                "point {k}: {p:?}, want {want:?}"
            );
        }
    }
    // Texturing off: the plain colour.
    glDisable(GL_TEXTURE_2D);
    glBegin(GL_POINTS);
    glVertex2f(2.5, 12.5);
    glEnd();
    assert_eq!(&c.pixel(2, 12)[..3], &[255, 255, 128]);
}
