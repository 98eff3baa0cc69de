//! The `pixel` quality mode (per-fragment lighting) through the C ABI: each lit pixel against
//! the f64 oracle evaluated on the f64 perspective-correct interpolation of the vertices'
//! eye positions, normals and colours at the pixel centre; the highlight Gouraud shading
//! misses; the same coverage and depth as `exact`; the hint route; and (with the C programs
//! of c_tests/) pictures that do not depend on SOFTGL_THREADS.

#[path = "common/c_harness.rs"]
mod c_harness;
#[path = "common/offscreen.rs"]
mod offscreen;

use glam::{DMat4, DVec2, DVec3, DVec4, Vec4};
use offscreen::*;
use softgl::ffi::*;
use softgl::gl::*;
use softgl::lighting::reference::light_vertex;

const W: i32 = 160;
const H: i32 = 120;
/// glFrustum of every scene: left, right, bottom, top, near, far.
const FRUSTUM: [f64; 6] = [-0.8, 0.8, -0.6, 0.6, 1.0, 30.0];

/// A vertex in eye space (the modelview is the identity).
#[derive(Clone, Copy)]
struct Vert {
    p: DVec3,
    n: DVec3,
    c: [f32; 4],
}

type Tri = [Vert; 3];

/// A lat-long sphere, counter-clockwise seen from outside, radial unit normals.
fn sphere(
    centre: DVec3,
    r: f64,
    slices: usize,
    stacks: usize,
    color: impl Fn(DVec3) -> [f32; 4],
) -> Vec<Tri> {
    let at = |i: usize, j: usize| {
        let th = std::f64::consts::PI * j as f64 / stacks as f64;
        let ph = 2.0 * std::f64::consts::PI * i as f64 / slices as f64;
        let n = DVec3::new(th.sin() * ph.cos(), th.cos(), th.sin() * ph.sin());
        Vert {
            p: centre + n * r,
            n,
            c: color(n),
        }
    };
    let mut tris = Vec::new();
    for j in 0..stacks {
        for i in 0..slices {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            for t in [[a, b, c], [a, c, d]] {
                let g = (t[1].p - t[0].p).cross(t[2].p - t[0].p);
                if g.length() < 1e-12 {
                    continue; // the poles' degenerate halves
                }
                let mid = (t[0].p + t[1].p + t[2].p) / 3.0;
                tris.push(if g.dot(mid - centre) > 0.0 {
                    t
                } else {
                    [t[0], t[2], t[1]]
                });
            }
        }
    }
    tris
}

fn projection() -> DMat4 {
    let [l, r, b, t, n, f] = FRUSTUM;
    DMat4::from_cols(
        DVec4::new(2.0 * n / (r - l), 0.0, 0.0, 0.0),
        DVec4::new(0.0, 2.0 * n / (t - b), 0.0, 0.0),
        DVec4::new(
            (r + l) / (r - l),
            (t + b) / (t - b),
            -(f + n) / (f - n),
            -1.0,
        ),
        DVec4::new(0.0, 0.0, -2.0 * f * n / (f - n), 0.0),
    )
}

fn set_quality(pixel: bool) {
    glHint(
        GL_LIGHTING_QUALITY_HINT_SOFTGL,
        if pixel {
            GL_SOFTGL_QUALITY_PIXEL
        } else {
            GL_DONT_CARE
        },
    );
}

fn light4(light: u32, pname: u32, v: [f32; 4]) {
    unsafe { glLightfv(light, pname, v.as_ptr()) };
}

fn material4(face: u32, pname: u32, v: [f32; 4]) {
    unsafe { glMaterialfv(face, pname, v.as_ptr()) };
}

/// Resets the state every scene starts from.
fn reset() {
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    let [l, r, b, t, n, f] = FRUSTUM;
    glFrustum(l, r, b, t, n, f);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for i in 0..8 {
        let l = GL_LIGHT0 + i;
        glDisable(l);
        // Each scene starts from the initial light parameters.
        light4(l, GL_SPOT_DIRECTION, [0.0, 0.0, -1.0, 0.0]);
        glLightf(l, GL_SPOT_CUTOFF, 180.0);
        glLightf(l, GL_SPOT_EXPONENT, 0.0);
        glLightf(l, GL_CONSTANT_ATTENUATION, 1.0);
        glLightf(l, GL_LINEAR_ATTENUATION, 0.0);
        glLightf(l, GL_QUADRATIC_ATTENUATION, 0.0);
        light4(l, GL_AMBIENT, [0.0, 0.0, 0.0, 1.0]);
    }
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 0);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR as i32);
    for face in [GL_FRONT, GL_BACK] {
        material4(face, GL_AMBIENT, [0.2, 0.2, 0.2, 1.0]);
        material4(face, GL_DIFFUSE, [0.8, 0.8, 0.8, 1.0]);
        material4(face, GL_SPECULAR, [0.0, 0.0, 0.0, 1.0]);
        material4(face, GL_EMISSION, [0.0, 0.0, 0.0, 1.0]);
        glMaterialf(face, GL_SHININESS, 0.0);
    }
}

/// Clears to transparent black (drawn pixels have alpha 255) and draws `tris`.
fn draw(tris: &[Tri]) {
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for t in tris {
        for v in t {
            glColor4f(v.c[0], v.c[1], v.c[2], v.c[3]);
            glNormal3f(v.n.x as f32, v.n.y as f32, v.n.z as f32);
            glVertex3f(v.p.x as f32, v.p.y as f32, v.p.z as f32);
        }
    }
    glEnd();
    glFinish();
}

struct Scene {
    name: &'static str,
    tris: Vec<Tri>,
    state: fn(),
}

fn positional_white(light: u32, pos: [f32; 4]) {
    glEnable(light);
    light4(light, GL_POSITION, pos);
    light4(light, GL_DIFFUSE, [0.9, 0.9, 0.9, 1.0]);
    light4(light, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0]);
}

fn scenes() -> Vec<Scene> {
    let plain = |_: DVec3| [1.0, 1.0, 1.0, 1.0];
    // A floor under the spot light: two big triangles (Gouraud sees four corners only).
    let floor = {
        let v = |x: f64, z: f64| Vert {
            p: DVec3::new(x, -1.2, z),
            n: DVec3::Y,
            c: [1.0; 4],
        };
        let (a, b, c, d) = (v(-4.0, -2.0), v(4.0, -2.0), v(4.0, -12.0), v(-4.0, -12.0));
        vec![[a, b, c], [a, c, d]]
    };
    // A folded sheet: the left half faces the viewer, the right half faces away.
    let fold = {
        let v = |x: f64, y: f64, z: f64, n: DVec3| Vert {
            p: DVec3::new(x, y, z),
            n: n.normalize(),
            c: [1.0; 4],
        };
        let nl = DVec3::new(0.3, 0.0, 1.0);
        let (a, b, c, d) = (
            v(-2.4, -1.6, -5.0, nl),
            v(0.0, -1.6, -3.5, DVec3::Z),
            v(0.0, 1.6, -3.5, DVec3::Z),
            v(-2.4, 1.6, -5.0, nl),
        );
        let (e, f) = (
            v(2.4, -1.6, -5.0, DVec3::new(-0.3, 0.0, 1.0)),
            v(2.4, 1.6, -5.0, DVec3::new(-0.3, 0.0, 1.0)),
        );
        // Left: counter-clockwise (front); right: clockwise (back).
        vec![[a, b, c], [a, c, d], [b, f, e], [b, c, f]]
    };
    let rainbow = |n: DVec3| {
        [
            (0.5 + 0.5 * n.x) as f32,
            (0.5 + 0.5 * n.y) as f32,
            (0.5 - 0.5 * n.x) as f32,
            1.0,
        ]
    };
    vec![
        Scene {
            name: "sphere, positional light, shininess 128, local viewer",
            tris: sphere(DVec3::new(0.0, 0.0, -4.0), 1.5, 16, 10, plain),
            state: || {
                glEnable(GL_CULL_FACE);
                glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
                positional_white(GL_LIGHT0, [-2.0, 2.0, 0.0, 1.0]);
                glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.1);
                material4(GL_FRONT, GL_DIFFUSE, [0.7, 0.2, 0.2, 1.0]);
                material4(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0]);
                glMaterialf(GL_FRONT, GL_SHININESS, 128.0);
            },
        },
        Scene {
            name: "floor of two triangles under a spot light",
            tris: floor,
            state: || {
                positional_white(GL_LIGHT0, [0.0, 1.5, -5.0, 1.0]);
                light4(GL_LIGHT0, GL_SPOT_DIRECTION, [0.2, -1.0, -0.3, 0.0]);
                glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 35.0);
                glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 6.0);
                glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.05);
                light4(GL_LIGHT0, GL_DIFFUSE, [2.0, 1.8, 1.4, 1.0]);
                material4(GL_FRONT, GL_SPECULAR, [0.6, 0.6, 0.6, 1.0]);
                glMaterialf(GL_FRONT, GL_SHININESS, 30.0);
            },
        },
        Scene {
            name: "two-sided folded sheet, back material on the back half",
            tris: fold,
            state: || {
                glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
                positional_white(GL_LIGHT0, [0.0, 0.5, -1.0, 1.0]);
                positional_white(GL_LIGHT1, [1.5, -0.5, -6.0, 1.0]);
                material4(GL_FRONT, GL_DIFFUSE, [0.2, 0.7, 0.2, 1.0]);
                material4(GL_FRONT, GL_SPECULAR, [0.5, 0.5, 0.5, 1.0]);
                glMaterialf(GL_FRONT, GL_SHININESS, 60.0);
                material4(GL_BACK, GL_DIFFUSE, [0.2, 0.3, 0.9, 1.0]);
                material4(GL_BACK, GL_SPECULAR, [0.9, 0.6, 0.3, 1.0]);
                glMaterialf(GL_BACK, GL_SHININESS, 20.0);
            },
        },
        Scene {
            name: "colour material (ambient and diffuse) on a sphere",
            tris: sphere(DVec3::new(0.3, -0.2, -4.5), 1.6, 14, 9, rainbow),
            state: || {
                glEnable(GL_CULL_FACE);
                glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
                glEnable(GL_COLOR_MATERIAL);
                positional_white(GL_LIGHT0, [2.0, 1.0, -1.0, 1.0]);
                light4(GL_LIGHT1, GL_POSITION, [-1.0, -0.5, 1.0, 0.0]);
                light4(GL_LIGHT1, GL_DIFFUSE, [0.3, 0.3, 0.5, 1.0]);
                glEnable(GL_LIGHT1);
                material4(GL_FRONT, GL_SPECULAR, [0.8, 0.8, 0.8, 1.0]);
                glMaterialf(GL_FRONT, GL_SHININESS, 40.0);
            },
        },
        Scene {
            name: "separate specular colour, two lights",
            tris: sphere(DVec3::new(-0.2, 0.1, -4.0), 1.4, 12, 8, plain),
            state: || {
                glEnable(GL_CULL_FACE);
                glLightModeli(
                    GL_LIGHT_MODEL_COLOR_CONTROL,
                    GL_SEPARATE_SPECULAR_COLOR as i32,
                );
                positional_white(GL_LIGHT0, [1.5, 1.5, -1.5, 1.0]);
                light4(GL_LIGHT0, GL_SPECULAR, [1.0, 0.8, 0.3, 1.0]);
                positional_white(GL_LIGHT1, [-2.0, -1.0, -2.0, 1.0]);
                light4(GL_LIGHT1, GL_SPECULAR, [0.3, 0.6, 1.0, 1.0]);
                material4(GL_FRONT, GL_DIFFUSE, [0.5, 0.5, 0.6, 1.0]);
                material4(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0]);
                glMaterialf(GL_FRONT, GL_SHININESS, 90.0);
            },
        },
    ]
}

/// A triangle as the oracle sees it: window x, y, NDC z and clip w per vertex.
struct WinTri {
    xy: [DVec2; 3],
    z: [f64; 3],
    w: [f64; 3],
    area: f64,
}

fn to_window(tri: &Tri, p: &DMat4) -> WinTri {
    let mut xy = [DVec2::ZERO; 3];
    let (mut z, mut w) = ([0.0; 3], [0.0; 3]);
    for k in 0..3 {
        let c = *p * tri[k].p.extend(1.0);
        xy[k] = DVec2::new(
            (c.x / c.w + 1.0) * W as f64 / 2.0,
            (c.y / c.w + 1.0) * H as f64 / 2.0,
        );
        z[k] = c.z / c.w;
        w[k] = c.w;
    }
    let area = (xy[1] - xy[0]).perp_dot(xy[2] - xy[0]);
    WinTri { xy, z, w, area }
}

/// Screen-space barycentrics of `q` (None outside, with a hair of slack on the edges).
fn barycentric(t: &WinTri, q: DVec2) -> Option<[f64; 3]> {
    if t.area.abs() < 1e-12 {
        return None;
    }
    let l = [
        (t.xy[2] - t.xy[1]).perp_dot(q - t.xy[1]) / t.area,
        (t.xy[0] - t.xy[2]).perp_dot(q - t.xy[2]) / t.area,
        (t.xy[1] - t.xy[0]).perp_dot(q - t.xy[0]) / t.area,
    ];
    l.iter().all(|&v| v >= -1e-9).then_some(l)
}

/// The oracle's colour at the centre of pixel (x, y), or None if no triangle covers it.
fn oracle(
    scene: &Scene,
    win: &[WinTri],
    state: &softgl::lighting::LightingState,
    x: i32,
    y: i32,
) -> Option<[f64; 3]> {
    let q = DVec2::new(x as f64 + 0.5, y as f64 + 0.5);
    // The nearest covering triangle (GL_LESS).
    let mut best: Option<(f64, usize, [f64; 3])> = None;
    for (i, t) in win.iter().enumerate() {
        if let Some(l) = barycentric(t, q) {
            let z = l[0] * t.z[0] + l[1] * t.z[1] + l[2] * t.z[2];
            if best.is_none_or(|b| z < b.0) {
                best = Some((z, i, l));
            }
        }
    }
    let (_, i, l) = best?;
    let (t, tri) = (&win[i], &scene.tris[i]);
    // Perspective-correct weights: λ_k / w_k, normalized.
    let m: Vec<f64> = (0..3).map(|k| l[k] / t.w[k]).collect();
    let s: f64 = m.iter().sum();
    let m: Vec<f64> = m.iter().map(|v| v / s).collect();
    let eye: DVec3 = (0..3).map(|k| tri[k].p * m[k]).sum();
    let n: DVec3 = (0..3).map(|k| tri[k].n * m[k]).sum();
    let len: f64 = (0..3).map(|k| tri[k].n.length() * m[k]).sum();
    let n = n.normalize_or_zero() * len;
    let c: DVec4 = (0..3)
        .map(|k| Vec4::from_array(tri[k].c).as_dvec4() * m[k])
        .sum();
    let lit = light_vertex(state, eye.extend(1.0).as_vec4(), n.as_vec3(), c.as_vec4());
    let front = t.area > 0.0;
    let (p, sec) = if front || !state.two_sided() {
        (lit.front, lit.front_secondary)
    } else {
        (lit.back, lit.back_secondary)
    };
    let sum = (p + sec).clamp(DVec4::ZERO, DVec4::ONE);
    Some([sum.x, sum.y, sum.z])
}

/// Error figures of one image against the oracle.
#[derive(Default)]
struct Errors {
    compared: usize,
    max: u32,
    sum: u64,
    over_1: usize,
    /// Pixels where the rendering and the f64 triangles disagree about coverage (edges).
    unmatched: usize,
}

#[test]
fn every_lit_pixel_is_the_oracles_phong_colour() {
    let gl = Offscreen::new(W, H);
    let p = projection();
    let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("pixel_mode");
    std::fs::create_dir_all(&out).unwrap();
    let mut report = String::new();
    let mut failures = Vec::new();
    for (k, scene) in scenes().iter().enumerate() {
        reset();
        (scene.state)();
        set_quality(true);
        draw(&scene.tris);
        assert_eq!(error(), GL_NO_ERROR, "{}", scene.name);
        let png =
            std::ffi::CString::new(out.join(format!("scene{k}.png")).to_str().unwrap()).unwrap();
        unsafe { softglWritePNG(png.as_ptr()) };
        let img = gl.image();
        let ctx = unsafe { &*softgl::ffi::boundary::current_ptr() };
        let win: Vec<WinTri> = scene.tris.iter().map(|t| to_window(t, &p)).collect();
        let mut e = Errors::default();
        let mut bright = 0usize;
        for y in 0..H {
            for x in 0..W {
                let i = ((y * W + x) * 4) as usize;
                let drawn = img[i + 3] == 255;
                let want = oracle(scene, &win, &ctx.lighting, x, y);
                let Some(want) = want.filter(|_| drawn) else {
                    e.unmatched += (drawn != want.is_some()) as usize;
                    continue;
                };
                let want = want.map(|c| (c * 255.0).round() as i32);
                let d = (0..3)
                    .map(|c| (img[i + c] as i32 - want[c]).unsigned_abs())
                    .max()
                    .unwrap();
                bright += (img[i].max(img[i + 1]).max(img[i + 2]) > 240) as usize;
                e.compared += 1;
                e.max = e.max.max(d);
                e.sum += d as u64;
                e.over_1 += (d > 1) as usize;
            }
        }
        let line = format!(
            "{:<56} pixels {:>5}  max {}  mean {:.4}  >1 level {:.3}%  edge mismatches {}  a channel > 240: {}",
            scene.name,
            e.compared,
            e.max,
            e.sum as f64 / e.compared as f64,
            100.0 * e.over_1 as f64 / e.compared as f64,
            e.unmatched,
            bright
        );
        println!("{line}");
        report += &line;
        report.push('\n');
        assert!(
            e.compared > 2000,
            "{}: only {} pixels lit",
            scene.name,
            e.compared
        );
        // Measured: max 1 on every scene (see docs/pixel-mode.md).
        if e.max > 1 || e.unmatched * 200 > e.compared {
            failures.push(line);
        }
    }
    std::fs::write(out.join("oracle_report.txt"), &report).unwrap();
    assert!(
        failures.is_empty(),
        "pixel mode strays from the oracle:\n{}",
        failures.join("\n")
    );
}

/// A big quad whose four corners see no highlight: Gouraud shading (exact) leaves its middle
/// dark, pixel mode shows the highlight there.
#[test]
fn pixel_mode_shows_the_highlight_gouraud_misses() {
    let gl = Offscreen::new(W, H);
    let v = |x: f64, y: f64| Vert {
        p: DVec3::new(x, y, -4.0),
        n: DVec3::Z,
        c: [1.0; 4],
    };
    let (a, b, c, d) = (v(-3.0, -2.2), v(3.0, -2.2), v(3.0, 2.2), v(-3.0, 2.2));
    let quad = [[a, b, c], [a, c, d]];
    let mut centre = Vec::new();
    let mut corner = Vec::new();
    for pixel in [false, true] {
        reset();
        positional_white(GL_LIGHT0, [0.0, 0.0, -2.0, 1.0]);
        material4(GL_FRONT, GL_DIFFUSE, [0.3, 0.1, 0.1, 1.0]);
        material4(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0]);
        glMaterialf(GL_FRONT, GL_SHININESS, 100.0);
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
        set_quality(pixel);
        draw(&quad);
        centre.push(gl.pixel(W / 2, H / 2));
        // A pixel near the corner of the quad (x = −3 maps to 10 px in, y = −2.2 to 7).
        corner.push(gl.pixel(14, 11));
    }
    println!(
        "centre exact {:?} pixel {:?}; corner exact {:?} pixel {:?}",
        centre[0], centre[1], corner[0], corner[1]
    );
    assert!(
        centre[0][1] < 60,
        "Gouraud should miss the highlight: {:?}",
        centre[0]
    );
    assert!(
        centre[1][0] >= 250 && centre[1][1] >= 230,
        "pixel mode shows the highlight: {:?}",
        centre[1]
    );
    // Near a vertex both evaluate nearly the same equation.
    for c in 0..3 {
        assert!(corner[0][c].abs_diff(corner[1][c]) <= 3, "{corner:?}");
    }
}

/// Reads the depth buffer.
fn depth_image() -> Vec<u32> {
    let mut d = vec![0u32; (W * H) as usize];
    unsafe {
        glReadPixels(
            0,
            0,
            W,
            H,
            GL_DEPTH_COMPONENT,
            GL_UNSIGNED_INT,
            d.as_mut_ptr().cast(),
        )
    };
    d
}

/// Pixel mode covers the very pixels exact mode covers, with the same depths: through near-
/// plane clipping, a user clip plane, polygon offset and culling. And where pixel mode keeps
/// per-vertex shading (flat shading, GL_LINE polygons) or lighting is off, it is exact.
#[test]
fn pixel_mode_has_exact_modes_coverage_and_depth() {
    let gl = Offscreen::new(W, H);
    // A sphere crossing the near plane and a tilted plane through it.
    let mut tris = sphere(DVec3::new(0.3, 0.0, -2.2), 1.6, 20, 12, |_| [1.0; 4]);
    let v = |x: f64, y: f64, z: f64| Vert {
        p: DVec3::new(x, y, z),
        n: DVec3::new(0.2, 1.0, 0.3).normalize(),
        c: [0.5, 0.2, 0.9, 1.0],
    };
    let (a, b, c, d) = (
        v(-5.0, -1.0, 0.5),
        v(5.0, -1.0, 0.5),
        v(5.0, 0.5, -9.0),
        v(-5.0, 0.5, -9.0),
    );
    tris.push([a, b, c]);
    tris.push([a, c, d]);
    let setups: [(&str, fn()); 4] = [
        ("plain", || {}),
        ("clip plane, polygon offset, culling", || {
            glEnable(GL_CLIP_PLANE0);
            let eq = [1.0f64, 0.3, 0.0, 0.4];
            unsafe { glClipPlane(GL_CLIP_PLANE0, eq.as_ptr()) };
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(1.5, 4.0);
            glEnable(GL_CULL_FACE);
        }),
        ("flat shading", || glShadeModel(GL_FLAT)),
        ("polygon mode line", || {
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
        }),
    ];
    for (name, extra) in setups {
        let mut images = Vec::new();
        for pixel in [false, true] {
            reset();
            glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
            positional_white(GL_LIGHT0, [1.0, 2.0, 0.0, 1.0]);
            material4(GL_FRONT_AND_BACK, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0]);
            glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 50.0);
            extra();
            set_quality(pixel);
            draw(&tris);
            images.push((gl.image(), depth_image()));
            glDisable(GL_CLIP_PLANE0);
            glDisable(GL_POLYGON_OFFSET_FILL);
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        }
        let (exact, pixel) = (&images[0], &images[1]);
        let mask = |img: &[u8]| img.chunks(4).map(|p| p[3]).collect::<Vec<_>>();
        let covered = mask(&exact.0).iter().filter(|&&a| a == 255).count();
        assert!(covered > 1000, "{name}: {covered} pixels");
        assert_eq!(mask(&exact.0), mask(&pixel.0), "{name}: coverage differs");
        assert!(exact.1 == pixel.1, "{name}: depth differs");
        let differ = exact
            .0
            .chunks(4)
            .zip(pixel.0.chunks(4))
            .filter(|(a, b)| a != b)
            .count();
        println!("{name}: {covered} pixels covered, {differ} coloured differently");
        if name == "flat shading" || name == "polygon mode line" {
            assert_eq!(
                differ, 0,
                "{name}: pixel mode keeps per-vertex shading here"
            );
        } else {
            assert!(
                differ > covered / 4,
                "{name}: pixel mode should change the shading"
            );
        }
    }
    // Lighting off: pixel mode is exact.
    let mut unlit = Vec::new();
    for pixel in [false, true] {
        reset();
        glDisable(GL_LIGHTING);
        set_quality(pixel);
        draw(&tris);
        unlit.push(gl.image());
    }
    assert!(unlit[0] == unlit[1], "unlit: pixel mode must be exact mode");
}

#[test]
fn the_hint_selects_pixel_mode_and_reads_back() {
    let _gl = Offscreen::new(8, 8);
    set_quality(true);
    assert_eq!(
        integer(GL_LIGHTING_QUALITY_HINT_SOFTGL) as u32,
        GL_SOFTGL_QUALITY_PIXEL
    );
    let ctx = unsafe { &*softgl::ffi::boundary::current_ptr() };
    assert_eq!(ctx.quality, softgl::quality::Quality::Pixel);
    set_quality(false);
    assert_eq!(
        integer(GL_LIGHTING_QUALITY_HINT_SOFTGL) as u32,
        GL_DONT_CARE
    );
    assert_eq!(error(), GL_NO_ERROR);
}

/// The lit course programs of c_tests/ in pixel mode (SOFTGL_QUALITY=pixel): the picture does
/// not depend on the number of threads (bands, and deferred T&L split across threads), and
/// differs from exact mode's.
#[test]
fn pixel_mode_pictures_do_not_depend_on_the_thread_count() {
    let h = c_harness::harness();
    if h.against_mesa {
        return;
    }
    let dir = h.scratch.join("pixel-threads");
    std::fs::create_dir_all(&dir).unwrap();
    for file in [
        "light_spot.c",
        "light_spheres.c",
        "light_two_side.c",
        "light_color_material.c",
        "light_separate_specular.c",
    ] {
        let name = file.trim_end_matches(".c");
        let exe = dir.join(name);
        c_harness::compile(h, &h.c_tests().join(file), &exe, c_harness::Against::Softgl)
            .unwrap_or_else(|e| panic!("{file}: {e}"));
        let variants: [&[(&str, &str)]; 4] = [
            &[("SOFTGL_QUALITY", "pixel"), ("SOFTGL_THREADS", "1")],
            &[("SOFTGL_QUALITY", "pixel"), ("SOFTGL_THREADS", "2")],
            &[("SOFTGL_QUALITY", "pixel"), ("SOFTGL_THREADS", "5")],
            &[("SOFTGL_QUALITY", "exact"), ("SOFTGL_THREADS", "2")],
        ];
        let imgs: Vec<_> = variants
            .iter()
            .enumerate()
            .map(|(i, env)| {
                let ppm = dir.join(format!("{name}-{i}.ppm"));
                c_harness::run_with_env(&exe, &[&ppm], None, env)
                    .unwrap_or_else(|e| panic!("{file}: {e}"));
                c_harness::read_ppm(&ppm).unwrap()
            })
            .collect();
        assert!(
            imgs[0].data == imgs[1].data && imgs[1].data == imgs[2].data,
            "{file}: the pixel-mode image changes with SOFTGL_THREADS"
        );
        assert!(
            imgs[0].data != imgs[3].data,
            "{file}: pixel mode looks like exact mode"
        );
    }
}
