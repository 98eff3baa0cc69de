//! Memory bounded by the work (issue 17, item 6), measured on a C program of its own
//! (tests/programs/memory_probe.c, linked with softgl as an application links it) so that
//! the figures are one process's, not the test runner's with its other tests:
//!
//! * a glDrawArrays of 10^7 points holds a chunk of vertices at a time, not a copy of the
//!   draw: the peak is the application's own array plus a bound (Mesa: array + 180 MB);
//! * 10^7 glVertex in one glBegin/glEnd are drawn in chunks as they come (Mesa: 85 MB);
//! * so are a 10^7-vertex glBegin(GL_LINE_STRIP) (a function plot; peak before: 4.0 GB,
//!   Mesa: 145 MB, softgl: 29 MB) and glBegin(GL_POLYGON) (before: 2.4 GB, Mesa: 1.1 GB,
//!   softgl: 16 MB), and glDrawArrays of 10^7 as GL_LINE_LOOP (the array + 4.2 GB before,
//!   Mesa: + 144 MB, softgl: + 31 MB) and GL_TRIANGLE_FAN (+ 2.6 GB before, Mesa: + 1.1 GB,
//!   softgl: + 16 MB), in parts that keep a loop's, fan's or polygon's vertex 0;
//! * after either, the destroyed context's memory is given back to the system;
//! * a display list stores glTranslatef in ~20 bytes (before: ~96; Mesa: ~16);
//! * 1,000 contexts created, drawn with and destroyed leave the process where it was;
//! * (in-process) 64 × glGenLists(2^20) is quick: the names in use are runs, not entries.
//!
//! Memory tests, not timed ones: every bound is in bytes.

#[path = "common/c_harness.rs"]
mod c_harness;
#[path = "common/offscreen.rs"]
mod offscreen;

use std::collections::HashMap;

use c_harness::{compile, harness, run_with_env};
use softgl::ffi::*;
use softgl::gl::*;

const MB: i64 = 1024;

/// Runs the probe (built once per test process) in `mode` on `n`: its `key value` lines.
fn probe(mode: &str, n: u64) -> HashMap<String, i64> {
    probe_drawing(mode, n, None)
}

/// `probe` drawing primitive `prim` (memory_probe.c's name for it) instead of the default.
fn probe_drawing(mode: &str, n: u64, prim: Option<&str>) -> HashMap<String, i64> {
    probe_in(mode, n, prim, &[])
}

/// `probe_drawing` with extra environment variables (a quality mode).
fn probe_in(mode: &str, n: u64, prim: Option<&str>, envs: &[(&str, &str)]) -> HashMap<String, i64> {
    static EXE: std::sync::OnceLock<std::path::PathBuf> = std::sync::OnceLock::new();
    let h = harness();
    let exe = EXE.get_or_init(|| {
        let src = h.repo.join("tests/programs/memory_probe.c");
        let exe = h.scratch.join("memory_probe");
        compile(h, &src, &exe, h.under_test()).unwrap_or_else(|e| panic!("{e}"));
        exe
    });
    let n = n.to_string();
    let mut args: Vec<&std::path::Path> = vec![mode.as_ref(), n.as_ref()];
    args.extend(prim.map(std::path::Path::new));
    let out = run_with_env(exe, &args, None, envs).unwrap_or_else(|e| panic!("{e}"));
    let figures: HashMap<String, i64> = out
        .stdout
        .lines()
        .filter_map(|l| {
            let (k, v) = l.split_once(' ')?;
            let v = match v.strip_prefix("0x") {
                Some(hex) => i64::from_str_radix(hex, 16).ok()?,
                None => v.parse().ok()?,
            };
            Some((k.to_string(), v))
        })
        .collect();
    eprintln!("memory_probe {mode} {n} {prim:?} {envs:?}: {figures:?}");
    figures
}

#[test]
fn draw_arrays_of_ten_million_points_holds_a_chunk_not_the_draw() {
    // The array itself is 117 MB; a whole-draw copy was 240 MB more (indices and positions).
    streamed("arrays", "points", 64);
}

#[test]
fn ten_million_vertices_in_one_begin_end_are_drawn_as_they_come() {
    // (A triangle strip.) Accumulated whole, they took 2.5 GB.
    streamed("immediate", "triangle_strip", 64);
}

/// 10^7 vertices of `prim` drawn by `mode` (immediate or arrays): the peak beyond the
/// application's own array (none for immediate) stays under `bound` MB, the figure Mesa's
/// is above (see the top), and the destroyed context's memory is given back.
fn streamed(mode: &str, prim: &str, bound: i64) {
    streamed_in(mode, prim, bound, &[]);
}

fn streamed_in(mode: &str, prim: &str, bound: i64, envs: &[(&str, &str)]) {
    let f = probe_in(mode, 10_000_000, Some(prim), envs);
    assert_eq!(f["error"], 0);
    let beyond = f["peak_kb"] - f.get("array_kb").copied().unwrap_or(0);
    assert!(
        beyond <= bound * MB,
        "{mode} {prim} {envs:?}: peak {} kB, {beyond} kB beyond the application's array",
        f["peak_kb"]
    );
    assert!(
        f["rss_kb"] <= 48 * MB,
        "{} kB kept after the context was destroyed",
        f["rss_kb"]
    );
}

#[test]
fn a_ten_million_vertex_line_strip_in_one_begin_end_is_drawn_as_it_comes() {
    streamed("immediate", "line_strip", 64);
}

#[test]
fn a_ten_million_vertex_polygon_in_one_begin_end_is_drawn_as_it_comes() {
    streamed("immediate", "polygon", 64);
}

/// `fast` lights a vertex alike beside any neighbours, so it cuts these as `exact` does
/// (it used to hold them whole).
#[test]
fn fast_draws_long_strips_and_fans_as_they_come_too() {
    let fast = [("SOFTGL_QUALITY", "fast")];
    streamed_in("immediate", "line_strip", 64, &fast);
    streamed_in("arrays", "triangle_fan", 64, &fast);
}

#[test]
fn draw_arrays_of_a_ten_million_vertex_line_loop_holds_a_part_not_the_draw() {
    streamed("arrays", "line_loop", 64);
}

#[test]
fn draw_arrays_of_a_ten_million_vertex_triangle_fan_holds_a_part_not_the_draw() {
    streamed("arrays", "triangle_fan", 64);
}

#[test]
fn display_lists_store_translates_compactly() {
    let n = 1_000_000;
    let f = probe("lists", n);
    assert_eq!(f["error"], 0);
    let per_command = f["list_kb"] as f64 * 1024.0 / n as f64;
    assert!(
        per_command <= 32.0,
        "{per_command:.1} bytes per glTranslatef"
    );
}

#[test]
fn a_thousand_contexts_leave_memory_where_it_was() {
    let f = probe("contexts", 1000);
    let growth = f["rss_kb"] - f["warm_kb"];
    assert!(
        growth <= 4 * MB,
        "{growth} kB more after 1,000 contexts than after the first 10"
    );
}

#[test]
fn sixty_four_gen_lists_of_a_million_names_are_consecutive_runs() {
    let _o = offscreen::Offscreen::new(4, 4);
    let range = 1 << 20;
    let mut firsts = Vec::new();
    for _ in 0..64 {
        firsts.push(glGenLists(range));
    }
    for (k, &f) in firsts.iter().enumerate() {
        assert_eq!(f, 1 + k as u32 * range as u32, "call {k}");
    }
    let last = 64 * range as u32;
    assert_eq!(glIsList(1), GL_TRUE as u8);
    assert_eq!(glIsList(last), GL_TRUE as u8);
    assert_eq!(glIsList(last + 1), GL_FALSE as u8);
    // A hole in the middle is found again by a request that fits it, and only by one.
    glDeleteLists(1000, 10);
    assert_eq!(glIsList(1005), GL_FALSE as u8);
    assert_eq!(glIsList(1010), GL_TRUE as u8);
    assert_eq!(glGenLists(11), last + 1, "the hole holds 10 names");
    assert_eq!(glGenLists(10), 1000);
    // A compiled list inside the runs is a list like the others; deleting all frees all.
    glNewList(5, GL_COMPILE);
    glTranslatef(1.0, 2.0, 3.0);
    glEndList();
    glDeleteLists(1, i32::MAX);
    assert_eq!(glIsList(5), GL_FALSE as u8);
    assert_eq!(glGenLists(3), 1);
    assert_eq!(offscreen::error(), GL_NO_ERROR);
}
