//! Large array draws go through the pipeline in chunks, and an indexed draw's chunk lights
//! each distinct element once (src/commands/arrays.rs): both must leave every pixel as the
//! uncut, vertex-by-vertex path (glBegin/glEnd of the same sequence) draws it, in every
//! quality mode — a dropped or doubled primitive at a chunk boundary, a strip chunk that
//! loses its parity or an element given another's slot changes pixels.

#[path = "common/offscreen.rs"]
mod offscreen;

use offscreen::Offscreen;
use softgl::ffi::*;
use softgl::gl::*;

const GRID: usize = 60;

/// x, y, z (= nx, ny, nz) of the (GRID + 1)² corners of a unit sphere's grid.
fn corners() -> Vec<f32> {
    let mut v = Vec::new();
    for j in 0..=GRID {
        for i in 0..=GRID {
            let (t, p) = (
                std::f32::consts::PI * j as f32 / GRID as f32,
                2.0 * std::f32::consts::PI * i as f32 / GRID as f32,
            );
            let c = [t.sin() * p.cos(), t.cos(), t.sin() * p.sin()];
            v.extend_from_slice(&c);
            v.extend_from_slice(&c);
        }
    }
    v
}

/// The triangle list of the grid's quads (6 GRID² indices: far more than one chunk).
fn triangle_indices() -> Vec<u32> {
    let at = |i: usize, j: usize| (j * (GRID + 1) + i) as u32;
    let mut out = Vec::new();
    for j in 0..GRID {
        for i in 0..GRID {
            for (di, dj) in [(0, 0), (0, 1), (1, 1), (0, 0), (1, 1), (1, 0)] {
                out.push(at(i + di, j + dj));
            }
        }
    }
    out
}

/// One long strip zig-zagging down the grid's columns (an even count per column pair).
fn strip_indices() -> Vec<u32> {
    let at = |i: usize, j: usize| (j * (GRID + 1) + i) as u32;
    let mut out = Vec::new();
    for i in 0..GRID {
        for j in 0..=GRID {
            out.push(at(i, j));
            out.push(at(i + 1, j));
        }
    }
    out
}

fn scene(quality: u32) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glHint(GL_LIGHTING_QUALITY_HINT_SOFTGL, quality);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    for (l, pos) in [
        (GL_LIGHT0, [2.0f32, 1.0, 2.0, 1.0]),
        (GL_LIGHT1, [-1.0, 2.0, 1.0, 0.0]),
    ] {
        unsafe { glLightfv(l, GL_POSITION, pos.as_ptr()) };
        glEnable(l);
    }
    let white = [1.0f32; 4];
    unsafe { glMaterialfv(GL_FRONT, GL_SPECULAR, white.as_ptr()) };
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.2, 1.2, -1.2, 1.2, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/// The picture of `indices` drawn as `mode` by `draw`, in quality `quality`.
fn picture(quality: u32, mode: u32, indices: &[u32], draw: fn(u32, &[u32], &[f32])) -> Vec<u8> {
    let c = Offscreen::new(96, 96);
    let v = corners();
    scene(quality);
    draw(mode, indices, &v);
    glFinish();
    c.image()
}

fn elements(mode: u32, indices: &[u32], v: &[f32]) {
    unsafe {
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        glVertexPointer(3, GL_FLOAT, 24, v.as_ptr().cast());
        glNormalPointer(GL_FLOAT, 24, v[3..].as_ptr().cast());
        glDrawElements(
            mode,
            indices.len() as i32,
            GL_UNSIGNED_INT,
            indices.as_ptr().cast(),
        );
    }
}

fn arrays(mode: u32, indices: &[u32], v: &[f32]) {
    let expanded: Vec<f32> = indices
        .iter()
        .flat_map(|&i| v[6 * i as usize..6 * i as usize + 6].to_vec())
        .collect();
    unsafe {
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        glVertexPointer(3, GL_FLOAT, 24, expanded.as_ptr().cast());
        glNormalPointer(GL_FLOAT, 24, expanded[3..].as_ptr().cast());
        glDrawArrays(mode, 0, indices.len() as i32);
    }
}

fn immediate(mode: u32, indices: &[u32], v: &[f32]) {
    glBegin(mode);
    for &i in indices {
        let p = &v[6 * i as usize..];
        glNormal3f(p[3], p[4], p[5]);
        glVertex3f(p[0], p[1], p[2]);
    }
    glEnd();
}

#[test]
fn chunked_and_shared_draws_match_the_uncut_sequence_in_every_quality() {
    let qualities = [GL_DONT_CARE, GL_NICEST, GL_FASTEST, GL_SOFTGL_QUALITY_PIXEL];
    for quality in qualities {
        for (mode, indices) in [
            (GL_TRIANGLES, triangle_indices()),
            (GL_TRIANGLE_STRIP, strip_indices()),
        ] {
            assert!(indices.len() > 4080, "more than one chunk");
            let want = picture(quality, mode, &indices, immediate);
            assert!(
                want.iter().any(|&b| b != 0 && b != 255),
                "something lit is drawn"
            );
            for (name, draw) in [
                ("glDrawElements", elements as fn(_, &_, &_)),
                ("glDrawArrays", arrays),
            ] {
                let got = picture(quality, mode, &indices, draw);
                let off = got.iter().zip(&want).filter(|(a, b)| a != b).count();
                assert_eq!(
                    off, 0,
                    "{name}, mode {mode:#x}, quality {quality:#x}: {off} bytes differ"
                );
            }
        }
    }
}
