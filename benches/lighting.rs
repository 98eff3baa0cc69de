//! Lit vertices per second of the lighting evaluators, over batches of 4096 vertices:
//! `shade` (the default `exact` quality: the specialized lane kernel where the state has a
//! plan), `shade_general` (the general path `exact` falls back to — the specialized vs general
//! comparison), `shade_fast` (the `fast` quality) and `shade_reference` (the f64 oracle that
//! `SOFTGL_QUALITY=reference` renders with).
//!
//! Light configurations:
//! - `1_directional`: GL_LIGHT0 as a directional light, infinite viewer, a specular material;
//! - `1_directional_no_specular`: the same with the default material (black specular), which
//!   lets the evaluators skip the half-vector and the power;
//! - `8_positional`: eight local lights with constant, linear and quadratic attenuation;
//! - `8_spot_local_two_side`: eight spot lights, local viewer, two-sided lighting (a back
//!   colour per vertex too).
//!
//! The state is built through `LightingState`'s setters as the glLight / glMaterial /
//! glLightModel entry points build it (src/ffi/gl_lighting.rs). Run: `cargo bench --bench
//! lighting`.

use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use glam::{DMat4, Vec3, Vec4};
use softgl::lighting::eval::{shade_general, shade_with};
use softgl::lighting::kernel::Accuracy;
use softgl::lighting::params::{LightModelParam, LightParam, MaterialParam};
use softgl::lighting::reference::shade_reference;
use softgl::lighting::{shade, LightingState, LitColors, LitState};
use softgl::state::enums::Face;
use softgl::vertex::batch::ShadedVertices;
use std::hint::black_box;

const BATCH: usize = 4096;

/// A small deterministic generator (xorshift64*), so every run lights the same vertices.
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    /// Uniform in [lo, hi).
    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        let unit = (self.next_u64() >> 40) as f32 / (1u64 << 24) as f32;
        lo + (hi - lo) * unit
    }

    /// A uniformly distributed unit vector (rejection sampling in the unit ball).
    fn unit(&mut self) -> Vec3 {
        loop {
            let v = Vec3::new(
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
            );
            let len2 = v.length_squared();
            if len2 > 1e-4 && len2 <= 1.0 {
                return v / len2.sqrt();
            }
        }
    }
}

/// Eye-space positions in a frustum-like box in front of the viewer, unit normals, white.
fn vertices() -> (Vec<Vec4>, Vec<Vec3>, Vec<Vec4>) {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut eye = Vec::with_capacity(BATCH);
    let mut normal = Vec::with_capacity(BATCH);
    for _ in 0..BATCH {
        let z = rng.range(-6.0, -1.5);
        eye.push(Vec4::new(
            rng.range(-0.6, 0.6) * -z,
            rng.range(-0.6, 0.6) * -z,
            z,
            1.0,
        ));
        normal.push(rng.unit());
    }
    (eye, normal, vec![Vec4::ONE; BATCH])
}

fn light(s: &mut LightingState, i: usize, p: LightParam) {
    // The modelview current at glLight: identity, so positions are given in eye space.
    s.set_light(i, p, &DMat4::IDENTITY)
        .expect("valid glLight value");
}

fn shiny_material(s: &mut LightingState) {
    let m = [
        MaterialParam::AmbientAndDiffuse(Vec4::new(0.7, 0.5, 0.3, 1.0)),
        MaterialParam::Specular(Vec4::new(0.9, 0.9, 0.9, 1.0)),
        MaterialParam::Shininess(32.0),
    ];
    for p in m {
        s.set_material(Face::FrontAndBack, p)
            .expect("valid glMaterial value");
    }
}

/// Light colours of the eight-light configurations (as benches/frames/sphere_8_lights.c).
fn colour(i: usize) -> Vec4 {
    const C: [[f32; 3]; 8] = [
        [1.0, 0.2, 0.2],
        [0.2, 1.0, 0.2],
        [0.2, 0.2, 1.0],
        [1.0, 1.0, 0.2],
        [1.0, 0.2, 1.0],
        [0.2, 1.0, 1.0],
        [0.6, 0.6, 0.6],
        [1.0, 0.6, 0.2],
    ];
    let [r, g, b] = C[i];
    Vec4::new(r, g, b, 1.0)
}

/// A point on a ring of radius 3 around the scene, in front of and beside the viewer.
fn ring(i: usize) -> Vec3 {
    let a = i as f32 * std::f32::consts::FRAC_PI_4;
    Vec3::new(3.0 * a.cos(), 3.0 * a.sin(), -1.0)
}

fn one_directional(specular: bool) -> LightingState {
    let mut s = LightingState::default();
    s.enabled = true;
    s.set_light_enabled(0, true);
    light(
        &mut s,
        0,
        LightParam::Position(Vec4::new(0.3, 0.5, 1.0, 0.0)),
    );
    if specular {
        shiny_material(&mut s);
    }
    s
}

fn eight_positional() -> LightingState {
    let mut s = LightingState::default();
    s.enabled = true;
    for i in 0..8 {
        s.set_light_enabled(i, true);
        light(&mut s, i, LightParam::Position(ring(i).extend(1.0)));
        light(&mut s, i, LightParam::Diffuse(colour(i)));
        light(&mut s, i, LightParam::Specular(colour(i)));
        light(&mut s, i, LightParam::ConstantAttenuation(1.0));
        light(&mut s, i, LightParam::LinearAttenuation(0.1));
        light(&mut s, i, LightParam::QuadraticAttenuation(0.02));
    }
    shiny_material(&mut s);
    s
}

fn eight_spots() -> LightingState {
    let mut s = eight_positional();
    for i in 0..8 {
        // Each spot aims at the middle of the vertex box: wide enough that most vertices
        // are inside some cones, so the spot factor's power is evaluated.
        let dir = (Vec3::new(0.0, 0.0, -3.5) - ring(i)).normalize();
        light(&mut s, i, LightParam::SpotDirection(dir));
        light(&mut s, i, LightParam::SpotCutoff(40.0));
        light(&mut s, i, LightParam::SpotExponent(8.0));
    }
    s.set_light_model(LightModelParam::LocalViewer(true));
    s.set_light_model(LightModelParam::TwoSide(true));
    s
}

type Shade = fn(&LitState, &[Vec4], &[Vec3], &[Vec4], &mut LitColors<'_>);

/// The `fast` quality's evaluator.
fn shade_fast(s: &LitState, e: &[Vec4], n: &[Vec3], c: &[Vec4], out: &mut LitColors<'_>) {
    shade_with(s, Accuracy::Fast, e, n, c, out);
}

/// The f64 oracle (it needs no set-up).
fn shade_oracle(s: &LitState, e: &[Vec4], n: &[Vec3], c: &[Vec4], out: &mut LitColors<'_>) {
    shade_reference(s, e, n, c, out);
}

fn bench_lighting(c: &mut Criterion) {
    let (eye, normal, color) = vertices();
    let configs = [
        ("1_directional", one_directional(true)),
        ("1_directional_no_specular", one_directional(false)),
        ("8_positional", eight_positional()),
        ("8_spot_local_two_side", eight_spots()),
    ]
    .map(|(name, s)| (name, LitState::new(s)));
    let evaluators: [(&str, Shade); 4] = [
        ("shade", shade),
        ("shade_general", shade_general),
        ("shade_fast", shade_fast),
        ("shade_reference", shade_oracle),
    ];
    let mut group = c.benchmark_group("lighting");
    group
        .throughput(Throughput::Elements(BATCH as u64))
        .measurement_time(Duration::from_secs(2))
        .warm_up_time(Duration::from_millis(500))
        .sample_size(20);
    for (config, state) in &configs {
        for &(name, f) in &evaluators {
            let mut out = ShadedVertices::default();
            group.bench_function(BenchmarkId::new(name, config), |b| {
                b.iter(|| {
                    out.clear();
                    f(
                        black_box(state),
                        black_box(&eye),
                        black_box(&normal),
                        black_box(&color),
                        &mut out.lit_colors(),
                    );
                    black_box(out.front.last().copied())
                })
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench_lighting);
criterion_main!(benches);
