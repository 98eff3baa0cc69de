//! Triangles filled per second by `raster::triangle::rasterize_triangle` into the
//! `FragmentOps` of one band (the whole 1024 × 256 window, as a single-threaded flush uses it)
//! of an owned RGBA8 + 24-bit depth framebuffer.
//!
//! Cases: small (≈5 px), medium (≈100 px) and large (≈5000 px) triangles of random position
//! and orientation; smooth (perspective-correct colours: the three 1/w differ) or flat; with
//! or without the depth test. With the depth test (GL_LEQUAL, depth writes on) every vertex's
//! depth lies on one plane over the window, so overlapping triangles agree on each pixel's
//! depth and nearly every fragment passes and is written: the test's full cost is measured,
//! not the savings of rejected fragments.
//!
//! Before measuring, each size prints how many fragments its triangles really cover on average
//! and how many of those pass the depth test once the buffer holds their depths (counted by
//! additive blending), to turn triangles per second into pixels per second. Run:
//! `cargo bench --bench raster`.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use glam::Vec4;
use softgl::framebuffer::{ColorBuffer, DepthBuffer, Framebuffer};
use softgl::raster::fragment::FragmentOps;
use softgl::raster::triangle::{rasterize_triangle, TriangleShading};
use softgl::raster::WinVertex;
use softgl::state::enums::{BlendFactor, CompareFunc};
use softgl::state::FragmentState;

const WIDTH: usize = 1024;
const HEIGHT: usize = 256;
/// Sub-pixel steps per pixel of the rasterizer's snapping (8 bits).
const SUBPIXEL: f32 = 256.0;

/// A small deterministic generator (xorshift64*), so every run fills the same triangles.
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
}

/// The window depth of pixel (x, y): one plane for every triangle (see the module comment).
fn depth_at(x: f32, y: f32) -> f64 {
    0.2 + 0.4 * (x as f64 / WIDTH as f64) + 0.2 * (y as f64 / HEIGHT as f64)
}

/// `count` right triangles of area `area` (legs √(2·area)), rotated at random about their
/// centroid, placed at random where they fit in the window. Vertices are put on the
/// rasterizer's sub-pixel grid, so the depth plane it fits through the snapped positions is
/// the window's one plane exactly (otherwise overlapping triangles would disagree by a few
/// depth units and about half their fragments would fail GL_LEQUAL).
fn triangles(count: usize, area: f32, seed: u64) -> Vec<[WinVertex; 3]> {
    let mut rng = Rng(seed);
    let leg = (2.0 * area).sqrt();
    // The farthest corner is √5/3 · leg ≈ 0.75 · leg from the centroid.
    let margin = 0.75 * leg + 1.0;
    let corners = [(0.0, 0.0), (leg, 0.0), (0.0, leg)];
    let centroid = (leg / 3.0, leg / 3.0);
    (0..count)
        .map(|_| {
            let (cx, cy) = (
                rng.range(margin, WIDTH as f32 - margin),
                rng.range(margin, HEIGHT as f32 - margin),
            );
            let (sin, cos) = rng.range(0.0, std::f32::consts::TAU).sin_cos();
            let mut vertex = |&(px, py): &(f32, f32)| {
                let (dx, dy) = (px - centroid.0, py - centroid.1);
                let snap = |v: f32| (v * SUBPIXEL).round() / SUBPIXEL;
                let (x, y) = (
                    snap(cx + cos * dx - sin * dy),
                    snap(cy + sin * dx + cos * dy),
                );
                WinVertex {
                    x,
                    y,
                    z: depth_at(x, y),
                    inv_w: rng.range(0.5, 1.0),
                    color: Vec4::new(rng.range(0.0, 1.0), rng.range(0.0, 1.0), 0.5, 1.0),
                    secondary: Vec4::ZERO,
                    // Fog is off in these benchmarks.
                    fog: 0.0,
                }
            };
            [
                vertex(&corners[0]),
                vertex(&corners[1]),
                vertex(&corners[2]),
            ]
        })
        .collect()
}

fn framebuffer() -> Framebuffer {
    Framebuffer {
        color: Some(ColorBuffer::owned(WIDTH, HEIGHT)),
        depth: Some(DepthBuffer::new(24, WIDTH, HEIGHT)),
        ..Default::default()
    }
}

fn draw(tris: &[[WinVertex; 3]], shading: TriangleShading, ops: &mut FragmentOps<'_>) {
    for t in tris {
        rasterize_triangle([&t[0], &t[1], &t[2]], shading, None, ops);
    }
}

/// Mean fragments per triangle written by a second pass over `tris` (after a first pass that
/// filled the depth buffer, as in the measured loop), with or without the depth test. Each
/// fragment adds 1/255 to red (no set here overlaps itself 127 deep), so the difference of the
/// red channel's sums over the second pass is its fragment count.
fn mean_fragments(tris: &[[WinVertex; 3]], depth_test: bool) -> f64 {
    let mut fb = framebuffer();
    let state = FragmentState {
        blend: true,
        blend_src: BlendFactor::One,
        blend_dst: BlendFactor::One,
        depth_test,
        depth_func: CompareFunc::LessEqual,
        ..FragmentState::default()
    };
    let shading = TriangleShading::Flat(Vec4::new(1.0 / 255.0, 0.0, 0.0, 1.0));
    let mut sums = [0u64; 2];
    for sum in &mut sums {
        {
            let band = fb.bands(HEIGHT).pop().expect("one band");
            let mut ops = FragmentOps::new(band, &state);
            draw(tris, shading, &mut ops);
        }
        let cb = fb.color.as_ref().expect("colour buffer");
        *sum = (0..HEIGHT)
            .flat_map(|y| (0..WIDTH).map(move |x| (x, y)))
            .map(|(x, y)| cb.get(x, y)[0] as u64)
            .sum();
    }
    (sums[1] - sums[0]) as f64 / tris.len() as f64
}

fn bench_raster(c: &mut Criterion) {
    // (name, area in pixels, triangles per iteration: about 100 µs to 3 ms of work).
    let sizes = [
        ("small_5px", 5.0, 1024),
        ("medium_100px", 100.0, 256),
        ("large_5000px", 5000.0, 64),
    ];
    let mut group = c.benchmark_group("raster");
    group
        .measurement_time(Duration::from_secs(2))
        .warm_up_time(Duration::from_millis(500))
        .sample_size(20);
    for (i, &(size, area, count)) in sizes.iter().enumerate() {
        let tris = triangles(count, area, 0x5eed_0000 + i as u64);
        group.throughput(Throughput::Elements(count as u64));
        println!(
            "raster/{size}: {:.1} fragments per triangle on average, {:.1} of them pass the \
             depth test",
            mean_fragments(&tris, false),
            mean_fragments(&tris, true)
        );
        for depth in [false, true] {
            for smooth in [true, false] {
                let shading = if smooth {
                    TriangleShading::Smooth {
                        secondary: false,
                        linear: false,
                    }
                } else {
                    TriangleShading::Flat(Vec4::new(0.8, 0.4, 0.2, 1.0))
                };
                let state = FragmentState {
                    depth_test: depth,
                    depth_func: CompareFunc::LessEqual,
                    ..FragmentState::default()
                };
                let name = format!(
                    "{}_{}",
                    if smooth { "smooth" } else { "flat" },
                    if depth { "depth" } else { "nodepth" }
                );
                let mut fb = framebuffer();
                let band = fb.bands(HEIGHT).pop().expect("one band");
                let mut ops = FragmentOps::new(band, &state);
                group.bench_function(BenchmarkId::new(name, size), |b| {
                    b.iter(|| draw(black_box(&tris), shading, &mut ops))
                });
            }
        }
    }
    group.finish();
}

criterion_group!(benches, bench_raster);
criterion_main!(benches);
