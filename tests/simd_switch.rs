//! Issue 12's "images identical with SIMD on or off": the fast span path's runs of four
//! fragments (`raster::four_lanes`, `raster::over_four`) against the same spans one fragment at
//! a time (SOFTGL_SIMD=0), byte for byte, in every quality mode, on scenes made of spans of
//! every length: depth-tested smooth quads and triangles over each other (GL_LESS, GL_LEQUAL
//! with ties, GL_GREATER, depth writes off), blended in three ways, with 16- and 24-bit depth;
//! every other quad textured (mipmapped, modulated: the per-fragment triangle path's spans),
//! and a perspective mesh of small textured triangles (span tails gathered across rows,
//! `raster::gathered`).

#[path = "common/offscreen.rs"]
mod offscreen;

use offscreen::{window_projection, Offscreen};
use softgl::ffi::*;
use softgl::gl::*;

const W: i32 = 67;
const H: i32 = 53;

/// Overlapping smooth-shaded quads and thin triangles at depths that tie, depth-tested with
/// `func`, blended with `blend` (None: no blending), depth writes as `write`.
fn layers(func: u32, blend: Option<(u32, u32)>, write: bool) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(func);
    glDepthMask(if write { GL_TRUE as u8 } else { GL_FALSE as u8 });
    match blend {
        Some((s, d)) => {
            glEnable(GL_BLEND);
            glBlendFunc(s, d);
        }
        None => glDisable(GL_BLEND),
    }
    glShadeModel(GL_SMOOTH);
    window_projection(W, H, 1.0);
    checker_texture();
    for k in 0..12 {
        let f = k as f32;
        // Depths repeat every fourth layer: ties for GL_LEQUAL and GL_EQUAL.
        let z = 0.6 - 0.1 * (k % 4) as f32;
        if k % 2 == 1 {
            glEnable(GL_TEXTURE_2D);
        }
        glBegin(GL_QUADS);
        glColor4f(0.9 - f * 0.07, 0.2 + f * 0.05, 0.5, 0.35 + f * 0.05);
        glTexCoord2f(0.0, 0.0);
        glVertex3f(f * 3.1 - 4.0, f * 1.7 - 2.0, z);
        glColor4f(0.1, 0.8, 0.3 + f * 0.03, 0.6);
        glTexCoord2f(3.0 + f, 0.0);
        glVertex3f(f * 2.3 + 40.0, f * 1.3 + 1.0, -z);
        glColor4f(0.4, 0.1 + f * 0.06, 0.9, 0.9);
        glTexCoord2f(3.0 + f, 2.0);
        glVertex3f(f * 1.9 + 45.0, f * 2.9 + 35.0, z * 0.5);
        glColor4f(0.7, 0.7, 0.1, 0.2);
        glTexCoord2f(0.0, 2.0);
        glVertex3f(f * 2.7 - 3.0, f * 1.1 + 40.0, 0.0);
        glEnd();
        glDisable(GL_TEXTURE_2D);
        // A sliver: spans of 1–5 fragments.
        glBegin(GL_TRIANGLES);
        glColor4f(1.0, 0.0, 0.0, 0.5);
        glVertex3f(f * 5.0 + 1.0, 2.0, -0.9);
        glColor4f(0.0, 0.0, 1.0, 1.0);
        glVertex3f(f * 5.0 + 5.5, 3.0, 0.9);
        glVertex3f(f * 5.0 + 2.5, 50.0, 0.1);
        glEnd();
    }
    perspective_mesh();
}

/// A wave of small textured triangles in perspective (strips of a 20 × 20 grid, a colour per
/// vertex): spans of a few fragments with their own λ at each, whose tails the fast path
/// gathers across rows and shades four at a time.
fn perspective_mesh() {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.8, 0.8, 1.5, 12.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.2, -0.3, -4.0);
    glRotatef(-58.0, 1.0, 0.0, 0.0);
    glRotatef(23.0, 0.0, 0.0, 1.0);
    glEnable(GL_TEXTURE_2D);
    let n = 20;
    for j in 0..n {
        glBegin(GL_TRIANGLE_STRIP);
        for i in 0..=n {
            for jj in [j, j + 1] {
                let (u, v) = (i as f32 / n as f32, jj as f32 / n as f32);
                let z = 0.25 * (u * 9.0).sin() * (v * 7.0).cos();
                glColor4f(0.5 + 0.5 * u, 0.9 - 0.6 * v, 0.4 + z, 0.8);
                glTexCoord2f(u * 3.0, v * 2.5);
                glVertex3f(u * 4.0 - 2.0, v * 4.0 - 2.0, z);
            }
        }
        glEnd();
    }
    glDisable(GL_TEXTURE_2D);
}

/// A 16×16 checker with mipmaps built by GLU, sampled GL_LINEAR_MIPMAP_LINEAR, modulating.
fn checker_texture() {
    let mut texels = [0u8; 16 * 16 * 4];
    for (i, t) in texels.chunks_mut(4).enumerate() {
        let on = (i % 16 / 4 + i / 64) % 2 == 1;
        t.copy_from_slice(if on {
            &[250, 220, 40, 200]
        } else {
            &[30, 90, 160, 120]
        });
    }
    let mut name = 0;
    unsafe { glGenTextures(1, &mut name) };
    glBindTexture(GL_TEXTURE_2D, name);
    let made = unsafe {
        gluBuild2DMipmaps(
            GL_TEXTURE_2D,
            GL_RGBA as i32,
            16,
            16,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            texels.as_ptr().cast(),
        )
    };
    assert_eq!(made, 0);
    glTexParameteri(
        GL_TEXTURE_2D,
        GL_TEXTURE_MIN_FILTER,
        GL_LINEAR_MIPMAP_LINEAR as i32,
    );
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR as i32);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE as i32);
}

/// A depth function, a blend (source and destination factors) and whether depth is written.
type Scene = (u32, Option<(u32, u32)>, bool);

/// Every scene, in order, into one byte string.
fn pictures(depth_bits: i32) -> Vec<u8> {
    let mut out = Vec::new();
    let scenes: [Scene; 6] = [
        (GL_LESS, None, true),
        (GL_LEQUAL, None, true),
        (GL_GREATER, None, true),
        (
            GL_LEQUAL,
            Some((GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)),
            true,
        ),
        (GL_LESS, Some((GL_ONE, GL_ONE)), false),
        (GL_ALWAYS, Some((GL_DST_COLOR, GL_ZERO)), true),
    ];
    for (func, blend, write) in scenes {
        let o = Offscreen::with_depth(W, H, depth_bits);
        glClearColor(0.1, 0.2, 0.3, 0.4);
        glClearDepth(if func == GL_GREATER { 0.0 } else { 1.0 });
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        layers(func, blend, write);
        out.extend_from_slice(&o.image());
    }
    out
}

/// The pictures of a child process run with SOFTGL_SIMD and SOFTGL_QUALITY set (both are
/// read once per process).
fn child(simd: &str, quality: &str) -> Vec<u8> {
    let dir = std::env::temp_dir().join(format!("softgl-simd-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join(format!("{simd}-{quality}.raw"));
    let status = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "runs_of_four_change_no_pixel",
            "--test-threads=1",
        ])
        .env("SOFTGL_SIMD", simd)
        .env("SOFTGL_QUALITY", quality)
        .env("SOFTGL_TEST_SIMD_OUT", &out)
        .status()
        .unwrap();
    assert!(status.success(), "the child with SOFTGL_SIMD={simd} failed");
    let bytes = std::fs::read(&out).unwrap();
    let _ = std::fs::remove_file(&out);
    bytes
}

#[test]
fn runs_of_four_change_no_pixel() {
    if let Ok(out) = std::env::var("SOFTGL_TEST_SIMD_OUT") {
        let mut all = pictures(24);
        all.extend(pictures(16));
        std::fs::write(out, all).unwrap();
        return;
    }
    for quality in ["exact", "fast", "reference", "pixel"] {
        let on = child("1", quality);
        let off = child("0", quality);
        assert_eq!(on.len(), (W * H * 4 * 12) as usize);
        // (The scenes draw: far more than the clear colour in every picture.)
        let cleared = on.chunks(4).filter(|p| *p == [26, 51, 77, 102]).count();
        assert!(
            cleared < on.len() / 8,
            "{quality}: {cleared} pixels left clear"
        );
        let differ = on
            .chunks(4)
            .zip(off.chunks(4))
            .filter(|(a, b)| a != b)
            .count();
        assert_eq!(
            differ, 0,
            "{quality}: {differ} pixels differ with SOFTGL_SIMD=0"
        );
    }
}
