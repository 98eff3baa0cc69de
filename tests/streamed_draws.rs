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

thread_local! {
    /// The material changes `sequence` makes inside glBegin/glEnd: before these vertices
    /// (about the first cut, at 4080), the diffuse colour becomes the next of `DIFFUSE`.
    static MATERIAL_AT: std::cell::Cell<[usize; 3]> = const { std::cell::Cell::new([0; 3]) };
}
const DIFFUSE: [[f32; 4]; 3] = [
    [0.9, 0.3, 0.2, 1.0],
    [0.2, 0.8, 0.3, 1.0],
    [0.3, 0.4, 0.9, 1.0],
];

/// Vertices `range` of `indices` with their normals, and the material changes before them.
fn sequence(indices: &[u32], v: &[f32], range: std::ops::Range<usize>) {
    let material_at = MATERIAL_AT.get();
    for k in range {
        if let Some(m) = material_at.iter().position(|&at| at == k) {
            unsafe { glMaterialfv(GL_FRONT, GL_DIFFUSE, DIFFUSE[m].as_ptr()) };
        }
        let p = &v[6 * indices[k] as usize..];
        glNormal3f(p[3], p[4], p[5]);
        glVertex3f(p[0], p[1], p[2]);
    }
}

/// The strip's first cut (at 4080) lies on the far side of the sphere: turned to the front.
fn turn(mode: u32) {
    if mode == GL_TRIANGLE_STRIP {
        glRotatef(180.0, 0.0, 1.0, 0.0);
    }
}

/// One glBegin/glEnd of the whole sequence (softgl cuts it into chunks as it comes).
fn whole(mode: u32, indices: &[u32], v: &[f32]) {
    turn(mode);
    glBegin(mode);
    sequence(indices, v, 0..indices.len());
    glEnd();
}

/// The same sequence as glBegin/glEnd pieces of about 1000 vertices, cut elsewhere than
/// softgl cuts: each piece starts on a multiple of 24 (whole triangles, the strip's parity),
/// strips going on from the last two vertices.
fn pieces(mode: u32, indices: &[u32], v: &[f32]) {
    let (step, overlap) = if mode == GL_TRIANGLE_STRIP {
        (986, 2)
    } else {
        (984, 0)
    };
    let mut start = 0;
    while start + overlap < indices.len() {
        let end = (start + step).min(indices.len());
        glBegin(mode);
        sequence(indices, v, start..end);
        glEnd();
        start = end - overlap;
    }
}

/// (Not in `pixel`: there a lit draw without a glMaterial inside is lit per fragment, so
/// pieces are no reference; softgl does not cut lit draws there.)
#[test]
fn a_long_begin_end_draws_what_its_pieces_draw_with_materials_changing_inside() {
    let qualities = [GL_DONT_CARE, GL_NICEST, GL_FASTEST];
    for quality in qualities {
        for (mode, indices) in [
            (GL_TRIANGLES, triangle_indices()),
            (GL_TRIANGLE_STRIP, strip_indices()),
        ] {
            // Strips without glMaterial: one inside a strip already draws differently cut
            // into glBegin/glEnd pieces, also below one chunk (no reference there; left to
            // look into). Every quality lights a vertex alike beside any neighbours, so
            // the changes need not lie on a group of lanes, in `fast` too.
            MATERIAL_AT.set(if mode == GL_TRIANGLE_STRIP {
                [usize::MAX; 3]
            } else {
                [1500, 4079, 4081]
            });
            let want = picture(quality, mode, &indices, pieces);
            let colours: std::collections::HashSet<_> = want.chunks(4).collect();
            assert!(colours.len() > 50, "a lit, many-coloured sphere is drawn");
            let got = picture(quality, mode, &indices, whole);
            let off = got.iter().zip(&want).filter(|(a, b)| a != b).count();
            assert_eq!(
                off, 0,
                "mode {mode:#x}, quality {quality:#x}: {off} bytes differ"
            );
        }
    }
}
