//! softgl's speed/accuracy modes and its threads, measured on every course program of
//! c_tests/: the default `exact` mode must be within one level of the f64 `reference` mode on
//! every pixel, `fast` within its measured bound, and the picture must not depend on the
//! number of rasterizer threads. (`pixel` has its own oracle: tests/pixel_mode.rs.)

#[path = "common/c_harness.rs"]
mod c_harness;

use c_harness::{Against, Rgb};
use std::path::PathBuf;

/// The image programs of c_tests/ (GLUT ones run through `softgl run` elsewhere).
fn programs() -> Vec<String> {
    let dir = c_harness::harness().c_tests();
    let mut v: Vec<String> = std::fs::read_dir(&dir)
        .expect("c_tests/")
        .flatten()
        .map(|e| e.file_name().to_string_lossy().to_string())
        .filter(|f| {
            (f.ends_with(".c") || f.ends_with(".cpp"))
                && !f.starts_with("glut_")
                // The programs that print instead of drawing.
                && !["which_renderer.c", "select_pick.c", "occlusion_query.c"].contains(&f.as_str())
        })
        .collect();
    v.sort();
    v
}

/// Builds `file` against softgl once, then renders it once per environment.
fn render_variants(tag: &str, file: &str, variants: &[&[(&str, &str)]]) -> Vec<Rgb> {
    let h = c_harness::harness();
    let name = file.rsplit_once('.').map_or(file, |(s, _)| s);
    let dir: PathBuf = h.scratch.join(format!("{tag}-{name}"));
    std::fs::create_dir_all(&dir).unwrap();
    let exe = dir.join(name);
    c_harness::compile(h, &h.c_tests().join(file), &exe, Against::Softgl)
        .unwrap_or_else(|e| panic!("{file}: {e}"));
    variants
        .iter()
        .enumerate()
        .map(|(i, env)| {
            let ppm = dir.join(format!("{name}-{i}.ppm"));
            c_harness::run_with_env(&exe, &[&ppm], None, env)
                .unwrap_or_else(|e| panic!("{file}: {e}"));
            c_harness::read_ppm(&ppm).unwrap()
        })
        .collect()
}

fn max_and_share_over_1(a: &Rgb, b: &Rgb) -> (u8, f64) {
    assert_eq!((a.width, a.height), (b.width, b.height));
    let mut max = 0u8;
    let mut over = 0usize;
    for (pa, pb) in a.data.chunks(3).zip(b.data.chunks(3)) {
        let d = pa
            .iter()
            .zip(pb)
            .map(|(x, y)| x.abs_diff(*y))
            .max()
            .unwrap();
        max = max.max(d);
        over += (d > 1) as usize;
    }
    (max, over as f64 / (a.data.len() / 3) as f64)
}

/// `fast`'s measured bound on whole pictures: every pixel of every c_tests scene within this
/// many levels of `reference` (docs/performance.md lists the approximations behind it).
const FAST_MAX_LEVELS: u8 = 2;

#[test]
fn exact_and_fast_stay_within_their_bounds_of_reference_on_every_pixel() {
    if c_harness::harness().against_mesa {
        return; // the modes are softgl's; the Mesa self-check has nothing to compare here
    }
    let mut report = String::from(
        "program                     exact: max >1 level   fast: max >1 level  (vs reference)\n",
    );
    let mut failures = Vec::new();
    let (mut exact_worst, mut fast_worst) = (0u8, 0u8);
    for file in programs() {
        let imgs = render_variants(
            "quality",
            &file,
            &[
                &[("SOFTGL_QUALITY", "reference")],
                &[("SOFTGL_QUALITY", "exact")],
                &[("SOFTGL_QUALITY", "fast")],
            ],
        );
        let (max, share) = max_and_share_over_1(&imgs[0], &imgs[1]);
        let (fmax, fshare) = max_and_share_over_1(&imgs[0], &imgs[2]);
        exact_worst = exact_worst.max(max);
        fast_worst = fast_worst.max(fmax);
        report += &format!(
            "{file:<27} {max:>10} {:>8.3}% {fmax:>10} {:>8.3}%\n",
            share * 100.0,
            fshare * 100.0
        );
        if max > 1 {
            failures.push(format!(
                "{file}: exact max {max}, {:.3}% of pixels off by more than 1",
                share * 100.0
            ));
        }
        if fmax > FAST_MAX_LEVELS {
            failures.push(format!(
                "{file}: fast max {fmax} (bound {FAST_MAX_LEVELS}), {:.3}% off by more than 1",
                fshare * 100.0
            ));
        }
    }
    report += &format!("worst: exact {exact_worst}, fast {fast_worst}\n");
    println!("{report}");
    let _ = std::fs::write(
        c_harness::harness()
            .target_dir
            .join("quality_modes_report.txt"),
        &report,
    );
    assert!(
        failures.is_empty(),
        "a mode strays from reference:\n{}",
        failures.join("\n")
    );
}

#[test]
fn pictures_do_not_depend_on_the_thread_count() {
    if c_harness::harness().against_mesa {
        return;
    }
    for file in programs() {
        let imgs = render_variants(
            "threads",
            &file,
            &[
                &[("SOFTGL_THREADS", "1")],
                &[("SOFTGL_THREADS", "2")],
                &[("SOFTGL_THREADS", "5")],
            ],
        );
        assert!(
            imgs[0].data == imgs[1].data && imgs[1].data == imgs[2].data,
            "{file}: the image changes with SOFTGL_THREADS"
        );
    }
}
