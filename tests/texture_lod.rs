//! The level of detail against the spec's own formula (section 3.8.8), through the C ABI: a
//! floor receding under glFrustum, textured with a mipmap chain whose levels have distinct
//! colours (GL_NEAREST_MIPMAP_NEAREST, GL_REPLACE), so every pixel shows the level chosen.
//! The expected level of each pixel comes from an f64 transcription: the floor's texture
//! coordinates as an exact function of the window position (a ray through the pixel centre
//! meets the plane y = −1), their derivatives in closed form, ρ = max(‖∂(u,v)/∂x‖,
//! ‖∂(u,v)/∂y‖), λ = log2 ρ, d = ⌈λ + ½⌉ − 1. Mesa's llvmpipe approximates λ per 2×2 quad
//! (c_tests/tex_mipmap_plane.c differs from it along band edges); softgl follows the spec,
//! and this test holds it to that on every pixel not within rounding of a band edge.

#[path = "common/offscreen.rs"]
mod offscreen;

use offscreen::{error, Offscreen};
use softgl::ffi::*;
use softgl::gl::*;

const SIZE: i32 = 128;
const LEVELS: usize = 7;
const COLOURS: [[u8; 3]; LEVELS] = [
    [255, 0, 0],
    [0, 255, 0],
    [0, 0, 255],
    [255, 255, 0],
    [255, 0, 255],
    [0, 255, 255],
    [255, 255, 255],
];
/// Texture coordinates per unit of eye space on the floor.
const SCALE: f64 = 0.25;

fn upload_chain() {
    let mut size = 64usize;
    for (level, c) in COLOURS.iter().enumerate() {
        let texels: Vec<u8> = (0..size * size).flat_map(|_| *c).collect();
        unsafe {
            glTexImage2D(
                GL_TEXTURE_2D,
                level as i32,
                GL_RGB as i32,
                size as i32,
                size as i32,
                0,
                GL_RGB,
                GL_UNSIGNED_BYTE,
                texels.as_ptr().cast(),
            );
        }
        size /= 2;
    }
}

/// The level the spec chooses at window pixel (px, py), or None where the pixel is off the
/// floor, near its edges, or within `margin` of a decision (a rounding tie).
fn spec_level(px: i32, py: i32, margin: f64) -> Option<usize> {
    // glFrustum(-1, 1, -1, 1, 1, 100), viewport 128²: the centre's point on the near plane.
    let xn = (px as f64 + 0.5) / 64.0 - 1.0;
    let yn = (py as f64 + 0.5) / 64.0 - 1.0;
    if yn >= -0.02 {
        return None;
    }
    // The ray k·(xn, yn, −1) meets y = −1 at k = −1/yn: eye x = −xn/yn, z = 1/yn.
    let (x, z) = (-xn / yn, 1.0 / yn);
    if !(-50.0..=-2.0).contains(&z) || x.abs() > 15.0 {
        return None;
    }
    // s = SCALE·x, t = SCALE·z; d/dwindow = (1/64)·d/d(xn, yn); texels = 64 × coordinates.
    let k = 64.0 * SCALE / 64.0;
    let ds_dx = k * (-1.0 / yn);
    let (ds_dy, dt_dy) = (k * (xn / (yn * yn)), k * (-1.0 / (yn * yn)));
    let rho = ds_dx.abs().max((ds_dy * ds_dy + dt_dy * dt_dy).sqrt());
    let lambda = rho.log2();
    // Magnification (c = 0 for GL_NEAREST magnification) and the level boundaries λ = k − ½.
    let near_edge = |e: f64| (lambda - e).abs() < margin;
    if near_edge(0.0) || (1..LEVELS).any(|k| near_edge(k as f64 - 0.5)) {
        return None;
    }
    Some(if lambda <= 0.0 {
        0
    } else {
        (((lambda + 0.5).ceil() - 1.0) as usize).min(LEVELS - 1)
    })
}

#[test]
fn every_pixel_takes_the_level_of_the_specs_lambda() {
    let c = Offscreen::new(SIZE, SIZE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    upload_chain();
    glTexParameteri(
        GL_TEXTURE_2D,
        GL_TEXTURE_MIN_FILTER,
        GL_NEAREST_MIPMAP_NEAREST as i32,
    );
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    for (x, z) in [
        (-20.0f32, -1.5f32),
        (20.0, -1.5),
        (20.0, -60.0),
        (-20.0, -60.0),
    ] {
        glTexCoord2f(x * SCALE as f32, z * SCALE as f32);
        glVertex3f(x, -1.0, z);
    }
    glEnd();
    assert_eq!(error(), GL_NO_ERROR);
    let (mut checked, mut wrong, mut seen) = (0, Vec::new(), [0usize; LEVELS]);
    for py in 0..SIZE {
        for px in 0..SIZE {
            let Some(level) = spec_level(px, py, 0.01) else {
                continue;
            };
            checked += 1;
            seen[level] += 1;
            let p = c.pixel(px, py);
            if p[..3] != COLOURS[level] {
                wrong.push((px, py, level, p));
            }
        }
    }
    assert!(checked > 2000, "the floor covers {checked} checked pixels");
    assert!(
        seen.iter().filter(|&&n| n > 20).count() >= 5,
        "the scene shows at least five levels: {seen:?}"
    );
    assert!(
        wrong.is_empty(),
        "{} of {checked} pixels show another level than the spec's, e.g. {:?}",
        wrong.len(),
        &wrong[..wrong.len().min(8)]
    );
}
