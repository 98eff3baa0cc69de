//! Long line strips, line loops, triangle fans and polygons are drawn in parts
//! (src/commands/arrays.rs: `Cut::Overlap(1)`, `Cut::Loop`, `Cut::Pivot`): every part must
//! draw what the uncut draw draws there. Each picture here is drawn once uncut (part size
//! `usize::MAX`, `set_part_size_for_tests`) and again cut at `CHUNK` and at other sizes, by
//! glBegin/glEnd, glDrawArrays and glDrawElements, in every quality mode, and must match
//! byte for byte: a line stipple counter restarted at a cut, a fan part without the fan's
//! centre, a polygon's diagonal drawn as an edge in GL_LINE mode, vertex 0 lit with the
//! material of a later glMaterial or a loop closed in the wrong place changes pixels.

#[path = "common/offscreen.rs"]
mod offscreen;

use offscreen::Offscreen;
use softgl::commands::arrays::{set_part_size_for_tests, CHUNK};
use softgl::ffi::*;
use softgl::gl::*;

/// Vertices of every draw: more than two chunks.
const N: usize = 2 * CHUNK + 97;
const SIZE: i32 = 64;

/// One vertex: position (x, y), colour, normal, edge flag.
#[derive(Clone, Copy)]
struct Vertex {
    p: [f32; 2],
    c: [f32; 4],
    n: [f32; 3],
    edge: bool,
}

/// A deterministic random walk over the window (steps of a few pixels, so that segments
/// have fragments for the stipple to count), with colours, normals and edge flags varying.
fn vertices() -> Vec<Vertex> {
    let mut seed = 0x2545_f491_u32;
    let mut rnd = move || {
        seed ^= seed << 13;
        seed ^= seed >> 17;
        seed ^= seed << 5;
        seed as f32 / u32::MAX as f32
    };
    let (mut x, mut y) = (0.0f32, 0.0f32);
    (0..N)
        .map(|_| {
            x = (x + (rnd() - 0.5) * 0.4).clamp(-0.95, 0.95);
            y = (y + (rnd() - 0.5) * 0.4).clamp(-0.95, 0.95);
            let (a, b) = (rnd(), rnd());
            Vertex {
                p: [x, y],
                c: [a, b, 1.0 - a, 1.0],
                n: [a - 0.5, b - 0.5, 0.8],
                edge: rnd() > 0.3,
            }
        })
        .collect()
}

/// The state a picture is drawn with.
#[derive(Clone, Copy, Debug)]
enum Setup {
    /// Smooth colours, a stippled line (the counter runs over strip, loop and outline).
    Stippled,
    /// Flat shading, wide smooth lines blended.
    FlatWide,
    /// Two-sided lighting, glMaterial changes inside glBegin/glEnd (before the first cut,
    /// and between later ones), depth-tested.
    Lit,
    /// Front faces as stippled lines, back faces as points, with polygon offset.
    Outlined,
    /// Polygon stipple, GL_POLYGON_SMOOTH blended, flat shading, back faces culled.
    SmoothStippled,
}

const SETUPS: [Setup; 5] = [
    Setup::Stippled,
    Setup::FlatWide,
    Setup::Lit,
    Setup::Outlined,
    Setup::SmoothStippled,
];

/// Where `Setup::Lit` changes the diffuse material inside glBegin/glEnd.
const MATERIAL_AT: [usize; 4] = [1, 1500, CHUNK + 3, CHUNK + 700];

fn setup(s: Setup, quality: u32) {
    glHint(GL_LIGHTING_QUALITY_HINT_SOFTGL, quality);
    glClearColor(0.1, 0.1, 0.1, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    match s {
        Setup::Stippled => {
            glEnable(GL_LINE_STIPPLE);
            glLineStipple(2, 0x33f1);
        }
        Setup::FlatWide => {
            glShadeModel(GL_FLAT);
            glLineWidth(3.0);
            glEnable(GL_LINE_SMOOTH);
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        }
        Setup::Lit => {
            glEnable(GL_LIGHTING);
            glEnable(GL_LIGHT0);
            glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
            let pos = [0.3f32, 0.5, 1.0, 0.0];
            unsafe { glLightfv(GL_LIGHT0, GL_POSITION, pos.as_ptr()) };
            let back = [0.2f32, 0.9, 0.4, 1.0];
            unsafe { glMaterialfv(GL_BACK, GL_DIFFUSE, back.as_ptr()) };
            glEnable(GL_DEPTH_TEST);
        }
        Setup::Outlined => {
            glPolygonMode(GL_FRONT, GL_LINE);
            glPolygonMode(GL_BACK, GL_POINT);
            glPointSize(2.0);
            glEnable(GL_LINE_STIPPLE);
            glLineStipple(3, 0x0f3b);
            glEnable(GL_POLYGON_OFFSET_LINE);
            glPolygonOffset(1.0, 2.0);
            glEnable(GL_DEPTH_TEST);
        }
        Setup::SmoothStippled => {
            glShadeModel(GL_FLAT);
            glEnable(GL_POLYGON_STIPPLE);
            let mask: Vec<u8> = (0..128).map(|i| (i * 37 % 251) as u8 | 0x11).collect();
            unsafe { glPolygonStipple(mask.as_ptr()) };
            glEnable(GL_POLYGON_SMOOTH);
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE);
            glEnable(GL_CULL_FACE);
            glCullFace(GL_BACK);
        }
    }
}

const DIFFUSE: [[f32; 4]; 4] = [
    [0.9, 0.3, 0.2, 1.0],
    [0.2, 0.8, 0.3, 1.0],
    [0.3, 0.4, 0.9, 1.0],
    [0.9, 0.9, 0.2, 1.0],
];

fn immediate(mode: u32, v: &[Vertex], materials: bool) {
    glBegin(mode);
    for (k, x) in v.iter().enumerate() {
        if materials {
            if let Some(m) = MATERIAL_AT.iter().position(|&at| at == k) {
                unsafe { glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, DIFFUSE[m].as_ptr()) };
            }
        }
        glEdgeFlag(u8::from(x.edge));
        glColor4f(x.c[0], x.c[1], x.c[2], x.c[3]);
        glNormal3f(x.n[0], x.n[1], x.n[2]);
        glVertex2f(x.p[0], x.p[1]);
    }
    glEnd();
}

/// The arrays of `v`, enabled, for `draw`.
fn with_arrays(v: &[Vertex], draw: impl FnOnce()) {
    let pos: Vec<f32> = v.iter().flat_map(|x| x.p).collect();
    let col: Vec<f32> = v.iter().flat_map(|x| x.c).collect();
    let nor: Vec<f32> = v.iter().flat_map(|x| x.n).collect();
    let edge: Vec<u8> = v.iter().map(|x| u8::from(x.edge)).collect();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos.as_ptr().cast());
    glColorPointer(4, GL_FLOAT, 0, col.as_ptr().cast());
    glNormalPointer(GL_FLOAT, 0, nor.as_ptr().cast());
    glEdgeFlagPointer(0, edge.as_ptr().cast());
    draw();
}

fn arrays(mode: u32, v: &[Vertex]) {
    with_arrays(v, || unsafe { glDrawArrays(mode, 0, v.len() as i32) });
}

/// Position k of the indexed draw's sequence: a few earlier elements are named again.
fn element(k: usize) -> usize {
    if k % 5 == 3 && k % 7 < k {
        k % 7
    } else {
        k
    }
}

/// An indexed draw of table `v` whose sequence names some elements twice or more (the
/// shared path): it draws `element_sequence(v)`.
fn elements(mode: u32, v: &[Vertex]) {
    let indices: Vec<u32> = (0..v.len()).map(|k| element(k) as u32).collect();
    with_arrays(v, || unsafe {
        glDrawElements(
            mode,
            indices.len() as i32,
            GL_UNSIGNED_INT,
            indices.as_ptr().cast(),
        )
    });
}

/// The vertex sequence `elements` draws from table `v`.
fn element_sequence(v: &[Vertex]) -> Vec<Vertex> {
    (0..v.len()).map(|k| v[element(k)]).collect()
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum How {
    Immediate,
    Arrays,
    Elements,
}

fn picture(mode: u32, s: Setup, quality: u32, how: How, part: usize, v: &[Vertex]) -> Vec<u8> {
    set_part_size_for_tests(part);
    let c = Offscreen::new(SIZE, SIZE);
    setup(s, quality);
    match how {
        How::Immediate => immediate(mode, v, matches!(s, Setup::Lit)),
        How::Arrays => arrays(mode, v),
        How::Elements => elements(mode, v),
    }
    let image = c.image();
    assert_eq!(offscreen::error(), GL_NO_ERROR);
    set_part_size_for_tests(CHUNK);
    image
}

const QUALITIES: [u32; 4] = [GL_DONT_CARE, GL_NICEST, GL_FASTEST, GL_SOFTGL_QUALITY_PIXEL];

/// Part sizes beside `CHUNK`: the smallest, odd ones, one past a lighting group.
const PARTS: [usize; 4] = [CHUNK, 3, 10, 997];

fn check_mode(mode: u32, setups: &[Setup]) {
    let all = vertices();
    for &s in setups {
        for quality in QUALITIES {
            for how in [How::Immediate, How::Arrays, How::Elements] {
                let want = picture(mode, s, quality, how, usize::MAX, &all);
                let background = [26u8, 26, 26, 255];
                let drawn = want.chunks(4).filter(|p| *p != background).count();
                assert!(
                    drawn > 200,
                    "{mode:#x} {s:?} {how:?}: only {drawn} pixels drawn"
                );
                if how == How::Elements {
                    // The indexed draw draws its sequence as glDrawArrays of it would.
                    let seq = element_sequence(&all);
                    let direct = picture(mode, s, quality, How::Arrays, usize::MAX, &seq);
                    assert!(direct == want, "{mode:#x} {s:?} {quality:#x}: indexed");
                }
                for part in PARTS {
                    let got = picture(mode, s, quality, how, part, &all);
                    let off = got.iter().zip(&want).filter(|(a, b)| a != b).count();
                    assert_eq!(
                        off, 0,
                        "{mode:#x} {s:?} quality {quality:#x} {how:?} parts of {part}: \
                         {off} bytes differ from the uncut draw"
                    );
                }
            }
        }
    }
}

#[test]
fn a_cut_line_strip_draws_what_the_uncut_one_draws() {
    check_mode(
        GL_LINE_STRIP,
        &[Setup::Stippled, Setup::FlatWide, Setup::Lit],
    );
}

#[test]
fn a_cut_line_loop_draws_what_the_uncut_one_draws() {
    check_mode(
        GL_LINE_LOOP,
        &[Setup::Stippled, Setup::FlatWide, Setup::Lit],
    );
}

#[test]
fn a_cut_triangle_fan_draws_what_the_uncut_one_draws() {
    check_mode(GL_TRIANGLE_FAN, &SETUPS);
}

#[test]
fn a_cut_polygon_draws_what_the_uncut_one_draws() {
    check_mode(GL_POLYGON, &SETUPS);
}

/// The checks above can fail: the stipple shows in a strip's picture, and a strip cut into
/// parts whose stipple counter restarted (separate glBegin/glEnd blocks) draws another.
#[test]
fn a_restarted_stipple_counter_would_show() {
    let v = vertices();
    let uncut = picture(
        GL_LINE_STRIP,
        Setup::Stippled,
        GL_DONT_CARE,
        How::Immediate,
        usize::MAX,
        &v,
    );
    let c = Offscreen::new(SIZE, SIZE);
    setup(Setup::Stippled, GL_DONT_CARE);
    immediate(GL_LINE_STRIP, &v[..CHUNK], false);
    immediate(GL_LINE_STRIP, &v[CHUNK - 1..], false);
    let restarted = c.image();
    let off = restarted.iter().zip(&uncut).filter(|(a, b)| a != b).count();
    assert!(off > 0, "restarting the counter changed nothing");
}
