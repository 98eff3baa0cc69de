//! The cost of one small draw cycle, through the C ABI as a program makes it: a 12-triangle
//! lit cube (6 GL_QUADS, 24 vertices with normals) with its own glPushMatrix / glTranslatef /
//! glMaterialfv / draw / glPopMatrix, drawn by glDrawArrays from an interleaved array and by
//! glBegin/glEnd. 1000 cycles and a glFinish per iteration, into a 128 × 128 RGBA + depth
//! buffer with two lights: the per-draw overhead (state snapshot, recording, T&L set-up,
//! queueing) dominates, not the fragments. Run: `cargo bench --bench small_draws`.
//!
//! Only C entry points are used, so the same file measures any softgl version.
//! `SMALL_DRAWS_ONCE=1` runs one pass of each case untimed (see `main`).

use std::time::Duration;

use criterion::{criterion_group, Criterion, Throughput};
use softgl::ffi::*;
use softgl::gl::*;

const SIZE: i32 = 128;
const CYCLES: usize = 1000;

/// x, y, z, nx, ny, nz of the 24 corners of a unit cube's six faces.
fn cube() -> Vec<f32> {
    let faces: [([f32; 3], [f32; 3], [f32; 3]); 6] = [
        ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
        ([0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]),
        ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
        ([-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]),
        ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]),
        ([0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
    ];
    let mut v = Vec::new();
    for (n, u, w) in faces {
        for (a, b) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            for k in 0..3 {
                v.push(0.5 * (n[k] + a * u[k] + b * w[k]));
            }
            v.extend_from_slice(&n);
        }
    }
    v
}

struct Scene {
    ctx: *mut OsMesaContext,
    _buf: Vec<u8>,
    cube: Vec<f32>,
}

impl Scene {
    fn new() -> Scene {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, std::ptr::null_mut());
        let mut buf = vec![0u8; (SIZE * SIZE * 4) as usize];
        unsafe {
            OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, SIZE, SIZE);
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            glOrtho(-20.0, 20.0, -20.0, 20.0, -20.0, 20.0);
            glMatrixMode(GL_MODELVIEW);
            glEnable(GL_DEPTH_TEST);
            glEnable(GL_LIGHTING);
            glEnable(GL_LIGHT0);
            glEnable(GL_LIGHT1);
            glLightfv(GL_LIGHT1, GL_POSITION, [5.0f32, 5.0, 5.0, 1.0].as_ptr());
        }
        Scene {
            ctx,
            _buf: buf,
            cube: cube(),
        }
    }

    fn material(i: usize) {
        let c = [(i % 7) as f32 / 7.0, (i % 5) as f32 / 5.0, 0.5, 1.0];
        unsafe { glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, c.as_ptr()) };
    }

    fn place(i: usize) {
        glTranslatef((i % 40) as f32 - 19.5, (i / 40 % 40) as f32 - 19.5, 0.0);
    }

    fn arrays(&self) {
        unsafe {
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            glEnableClientState(GL_VERTEX_ARRAY);
            glEnableClientState(GL_NORMAL_ARRAY);
            glVertexPointer(3, GL_FLOAT, 24, self.cube.as_ptr().cast());
            glNormalPointer(GL_FLOAT, 24, self.cube.as_ptr().add(3).cast());
            for i in 0..CYCLES {
                glPushMatrix();
                Self::place(i);
                Self::material(i);
                glDrawArrays(GL_QUADS, 0, 24);
                glPopMatrix();
            }
            glDisableClientState(GL_VERTEX_ARRAY);
            glDisableClientState(GL_NORMAL_ARRAY);
            glFinish();
        }
    }

    fn immediate(&self) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        for i in 0..CYCLES {
            glPushMatrix();
            Self::place(i);
            Self::material(i);
            glBegin(GL_QUADS);
            for v in self.cube.chunks(6) {
                glNormal3f(v[3], v[4], v[5]);
                glVertex3f(v[0], v[1], v[2]);
            }
            glEnd();
            glPopMatrix();
        }
        glFinish();
    }
}

impl Drop for Scene {
    fn drop(&mut self) {
        unsafe { OSMesaDestroyContext(self.ctx) };
    }
}

fn small_draws(c: &mut Criterion) {
    let scene = Scene::new();
    let mut g = c.benchmark_group("small_lit_cube_cycle");
    g.throughput(Throughput::Elements(CYCLES as u64));
    g.measurement_time(Duration::from_secs(5));
    g.bench_function("glDrawArrays", |b| b.iter(|| scene.arrays()));
    g.bench_function("glBegin_glEnd", |b| b.iter(|| scene.immediate()));
    g.finish();
}

criterion_group!(benches, small_draws);

/// `SMALL_DRAWS_ONCE=1`: one pass of each case and no timing, for instruction counts
/// (`valgrind --tool=callgrind target/release/deps/small_draws-*`), which do not move with
/// the machine's load as times do.
fn main() {
    if std::env::var_os("SMALL_DRAWS_ONCE").is_some() {
        let scene = Scene::new();
        scene.arrays();
        scene.immediate();
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}
