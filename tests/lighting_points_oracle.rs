//! Per-vertex lit colours through the C ABI, pixel by pixel: lighting state set with
//! glLight / glMaterial / glLightModel as a C program would, one GL_POINTS vertex per pixel
//! with its own normal and position, and every pixel compared with the f64 oracle
//! (`lighting::reference::light_vertex`) rounded to 8 bits — within one level.

#[path = "common/offscreen.rs"]
mod offscreen;

use glam::{Vec3, Vec4};
use offscreen::*;
use softgl::ffi::*;
use softgl::gl::*;
use softgl::lighting::reference::light_vertex;

const W: i32 = 16;
const H: i32 = 16;

/// A small deterministic generator (no dependency, same cases on every run).
struct Lcg(u64);

impl Lcg {
    fn unit(&mut self) -> f32 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 40) as f32 / (1u64 << 24) as f32
    }
    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.unit()
    }
    fn color(&mut self) -> [f32; 4] {
        [self.unit(), self.unit(), self.unit(), self.range(0.5, 1.0)]
    }
}

/// Sets a random but valid lighting state through the C API.
fn random_lighting(rng: &mut Lcg, case: usize) {
    glEnable(GL_LIGHTING);
    let lights = 1 + case % 8;
    for i in 0..lights as u32 {
        let l = GL_LIGHT0 + i;
        glEnable(l);
        let w = if rng.unit() < 0.4 { 0.0 } else { 1.0 };
        let pos = [
            rng.range(-8.0, 8.0),
            rng.range(-8.0, 8.0),
            rng.range(-2.0, 12.0),
            w,
        ];
        unsafe {
            glLightfv(l, GL_POSITION, pos.as_ptr());
            glLightfv(l, GL_AMBIENT, rng.color().as_ptr());
            glLightfv(l, GL_DIFFUSE, rng.color().as_ptr());
            glLightfv(l, GL_SPECULAR, rng.color().as_ptr());
        }
        if w == 1.0 {
            glLightf(l, GL_CONSTANT_ATTENUATION, rng.range(0.5, 2.0));
            glLightf(l, GL_LINEAR_ATTENUATION, rng.range(0.0, 0.3));
            glLightf(l, GL_QUADRATIC_ATTENUATION, rng.range(0.0, 0.05));
            if rng.unit() < 0.5 {
                let dir = [
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                    rng.range(-1.5, -0.2),
                ];
                unsafe { glLightfv(l, GL_SPOT_DIRECTION, dir.as_ptr()) };
                glLightf(l, GL_SPOT_CUTOFF, rng.range(10.0, 90.0));
                glLightf(l, GL_SPOT_EXPONENT, rng.range(0.0, 128.0));
            }
        }
    }
    for face in [GL_FRONT, GL_BACK] {
        unsafe {
            glMaterialfv(face, GL_AMBIENT, rng.color().as_ptr());
            glMaterialfv(face, GL_DIFFUSE, rng.color().as_ptr());
            glMaterialfv(face, GL_SPECULAR, rng.color().as_ptr());
            glMaterialfv(
                face,
                GL_EMISSION,
                [0.1 * rng.unit(), 0.1 * rng.unit(), 0.1 * rng.unit(), 1.0].as_ptr(),
            );
        }
        glMaterialf(face, GL_SHININESS, [0.0, 1.0, 8.0, 64.0, 128.0][case % 5]);
    }
    let ambient = [0.2 * rng.unit(), 0.2 * rng.unit(), 0.2 * rng.unit(), 1.0];
    unsafe { glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient.as_ptr()) };
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, case.is_multiple_of(3) as i32);
    let separate = case % 4 == 1;
    glLightModeli(
        GL_LIGHT_MODEL_COLOR_CONTROL,
        (if separate {
            GL_SEPARATE_SPECULAR_COLOR
        } else {
            GL_SINGLE_COLOR
        }) as i32,
    );
}

#[test]
fn every_point_is_the_oracles_colour_within_one_level() {
    let gl = Offscreen::new(W, H);
    let mut rng = Lcg(2024);
    let mut worst = 0u8;
    let mut distinct = std::collections::HashSet::new();
    let (mut dark, mut total) = (0usize, 0usize);
    for case in 0..24 {
        window_projection(W, H, 10.0);
        for i in 0..8 {
            glDisable(GL_LIGHT0 + i);
        }
        random_lighting(&mut rng, case);
        glClearColor(0.0, 0.0, 0.0, 0.0);
        glClear(GL_COLOR_BUFFER_BIT);
        // One vertex per pixel centre, eye z varying, a random unit normal each (some zero).
        let mut vertices = Vec::new();
        glBegin(GL_POINTS);
        for y in 0..H {
            for x in 0..W {
                let z = rng.range(-4.0, 4.0);
                let n = if (x + y * W) % 37 == 0 {
                    Vec3::ZERO
                } else {
                    Vec3::new(
                        rng.range(-1.0, 1.0),
                        rng.range(-1.0, 1.0),
                        rng.range(-0.2, 1.0),
                    )
                    .normalize_or_zero()
                };
                let p = Vec4::new(x as f32 + 0.5, y as f32 + 0.5, z, 1.0);
                glNormal3f(n.x, n.y, n.z);
                glVertex3f(p.x, p.y, p.z);
                vertices.push((x, y, p, n));
            }
        }
        glEnd();
        glFinish();
        // The oracle, from the context's own lighting state (the modelview is the identity,
        // so eye coordinates are the object coordinates).
        let ctx = unsafe { &*softgl::ffi::boundary::current_ptr() };
        let current = ctx.current.color;
        for (x, y, p, n) in vertices {
            let lit = light_vertex(&ctx.lighting, p, n, current);
            // The colour sum: primary + secondary, clamped (alpha: the primary's).
            let sum = (lit.front + lit.front_secondary).clamp(glam::DVec4::ZERO, glam::DVec4::ONE);
            let want = [sum.x, sum.y, sum.z, lit.front.w].map(|c| (c * 255.0).round() as i32);
            let got = gl.pixel(x, y);
            distinct.insert(got);
            total += 1;
            dark += (got[0].max(got[1]).max(got[2]) < 8) as usize;
            for k in 0..4 {
                let d = (got[k] as i32 - want[k]).unsigned_abs() as u8;
                worst = worst.max(d);
                assert!(
                    d <= 1,
                    "case {case}, pixel ({x},{y}), channel {k}: softgl {} vs oracle {} (normal {n}, eye {p})",
                    got[k],
                    want[k]
                );
            }
        }
    }
    println!(
        "worst channel difference from the oracle: {worst} level(s); {} distinct colours",
        distinct.len()
    );
    // The cases must exercise the equation, not just produce black or one flat colour.
    println!("{dark} of {total} points nearly black");
    assert!(
        distinct.len() > 1000,
        "only {} distinct colours: the scenes light almost nothing",
        distinct.len()
    );
    assert!(
        dark * 5 < total,
        "{dark} of {total} points are nearly black"
    );
}
