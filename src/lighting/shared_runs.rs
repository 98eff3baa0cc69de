//! Lighting that does not depend on where a vertex is: with only directional lights (VP and
//! att·spot the same everywhere) and the infinite viewer (ĥ the same everywhere), the lit
//! colours are a function of the normal and the colour alone. A cube's faces, flat-shaded
//! meshes and glNormal-once-per-face immediate mode repeat a normal over consecutive
//! vertices; such a run is lit once, at its first vertex, and its colours repeated — the
//! same colours lighting every vertex gives (tested), for a quarter of the work on a cube.
//!
//! The kernel's own per-vertex decisions are kept exact: vertices are one run only when
//! their object normals and colours hold the same bits (so the oracle's f64 normal is the
//! same too) and every eye position is one the kernel takes as it is (w = 1, coordinates
//! within `COORD_LIMIT`), so a vertex the kernel would redo from its position is never
//! folded into another.

use glam::{Vec3, Vec4};

use super::lit_colors::LitColors;
use super::setup::{Light32, COORD_LIMIT};
use super::LitState;

/// Whether `state` lights by its kernel plan with directional lights and the infinite viewer
/// only: colours independent of the eye position.
pub fn position_free(state: &LitState) -> bool {
    if !state.enabled {
        return false;
    }
    let setup = state.setup();
    setup.plan.as_ref().is_some_and(|plan| {
        !plan.local_viewer
            && plan
                .lights
                .iter()
                .all(|(_, l)| matches!(l, Light32::Directional { .. }))
    })
}

/// The runs of one call and their first vertices' inputs (kept from call to call: no
/// allocation per draw once warm).
#[derive(Clone, Debug, Default)]
pub struct LitRuns {
    /// The index of each run's first vertex, in order.
    pub first: Vec<usize>,
    pub eye: Vec<Vec4>,
    pub normal: Vec<Vec3>,
    pub color: Vec<Vec4>,
}

/// A run shares at most this many of its vertices' lighting when there are more runs than
/// this share of the vertices: not worth the gathering and repeating.
const MOST_RUNS: f32 = 0.5;

/// Vertices looked at before giving up on a call whose runs are already too many.
const PROBE: usize = 8;

impl LitRuns {
    /// Finds the runs of the vertices (object normals `object`, colours `color`, eye
    /// positions `eye`, eye normals `eye_normal`) and gathers each run's first inputs; false
    /// (nothing to share) when the runs are too many to be worth it.
    pub fn find(
        &mut self,
        object: &[Vec3],
        color: &[Vec4],
        eye: &[Vec4],
        eye_normal: &[Vec3],
    ) -> bool {
        let n = eye.len();
        self.first.clear();
        if object.len() < n || color.len() < n || eye_normal.len() < n || n < 2 {
            return false;
        }
        let limit = (n as f32 * MOST_RUNS) as usize;
        let (object, color, eye) = (&object[..n], &color[..n], &eye[..n]);
        let mut last = (object[0], color[0], plain(eye[0]));
        self.first.push(0);
        for i in 1..n {
            // (The first PROBE vertices already say whether a mesh repeats its normals: one
            // with a normal a vertex costs no more than looking at them.)
            if i == PROBE && self.first.len() > PROBE / 2 {
                self.first.clear();
                return false;
            }
            let here = (object[i], color[i], plain(eye[i]));
            let joins = here.2 && last.2 && same3(here.0, last.0) && same4(here.1, last.1);
            if !joins {
                if self.first.len() == limit {
                    self.first.clear();
                    return false;
                }
                self.first.push(i);
            }
            last = here;
        }
        gather(&mut self.eye, eye, &self.first);
        gather(&mut self.normal, eye_normal, &self.first);
        gather(&mut self.color, color, &self.first);
        true
    }

    /// Repeats each run's colours, appended to `out` after the lengths `before` (front,
    /// front secondary, back, back secondary), over the run: `n` colours in all for each
    /// array lighting appended to.
    pub fn expand(&self, out: &mut LitColors<'_>, before: [usize; 4], n: usize) {
        let arrays = [
            &mut *out.front,
            &mut *out.front_secondary,
            &mut *out.back,
            &mut *out.back_secondary,
        ];
        for (colors, start) in arrays.into_iter().zip(before) {
            if colors.len() == start + self.first.len() {
                repeat_runs(colors, start, &self.first, n);
            }
        }
    }
}

/// Whether two vectors hold the same bits: the words' differences or-ed (comparing the
/// arrays calls memcmp).
#[inline(always)]
fn same3(a: Vec3, b: Vec3) -> bool {
    let (a, b) = (
        a.to_array().map(f32::to_bits),
        b.to_array().map(f32::to_bits),
    );
    (a[0] ^ b[0]) | (a[1] ^ b[1]) | (a[2] ^ b[2]) == 0
}

#[inline(always)]
fn same4(a: Vec4, b: Vec4) -> bool {
    let (a, b) = (
        a.to_array().map(f32::to_bits),
        b.to_array().map(f32::to_bits),
    );
    (a[0] ^ b[0]) | (a[1] ^ b[1]) | (a[2] ^ b[2]) | (a[3] ^ b[3]) == 0
}

/// `from[i]` for each i of `first`, into `out`.
fn gather<T: Copy>(out: &mut Vec<T>, from: &[T], first: &[usize]) {
    out.clear();
    out.extend(first.iter().map(|&i| from[i]));
}

/// Whether the kernel takes eye position `e` as it is (see the module comment).
#[inline(always)]
fn plain(e: Vec4) -> bool {
    // (Component by component, as the kernel checks: a NaN coordinate is not plain.)
    e.w == 1.0 && e.abs().cmple(Vec4::splat(COORD_LIMIT)).all()
}

/// `colors[start..]` holds one colour per run (runs starting at `first`, `n` vertices in
/// all); makes it one per vertex. From the last run back, so no run's colour is overwritten
/// before it is read (run r's colour sits at r, at or before its first vertex).
fn repeat_runs(colors: &mut Vec<Vec4>, start: usize, first: &[usize], n: usize) {
    colors.resize(start + n, Vec4::ZERO);
    let mut end = n;
    for (r, &lo) in first.iter().enumerate().rev() {
        let c = colors[start + r];
        colors[start + lo..start + end].fill(c);
        end = lo;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_repeat_in_place() {
        let first = [0, 3, 4, 8];
        let mut colors = vec![Vec4::splat(9.0)];
        colors.extend((0..4).map(|r| Vec4::splat(r as f32)));
        repeat_runs(&mut colors, 1, &first, 10);
        let got: Vec<f32> = colors.iter().map(|c| c.x).collect();
        assert_eq!(got, [9.0, 0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0, 2.0, 3.0, 3.0]);
    }

    #[test]
    fn runs_need_equal_bits_and_plain_positions() {
        let n = Vec3::Y;
        let object = [n, n, n, n, -n, -n, n, n];
        let color = [Vec4::ONE; 8];
        let mut eye = [Vec4::new(0.0, 0.0, -1.0, 1.0); 8];
        // A homogeneous position (w ≠ 1) is a run of its own, and so is the one after it.
        eye[6].w = 2.0;
        let mut runs = LitRuns::default();
        assert!(runs.find(&object, &color, &eye, &object));
        assert_eq!(runs.first, [0, 4, 6, 7]);
        // A NaN coordinate is not plain either (the kernel redoes its vertex).
        let mut odd = [Vec4::new(0.0, 0.0, -1.0, 1.0); 8];
        odd[1].x = f32::NAN;
        assert!(runs.find(&[n; 8], &color, &odd, &[n; 8]));
        assert_eq!(runs.first, [0, 1, 2]);
        // -0.0 and 0.0 differ in bits.
        let (a, b) = (Vec3::new(0.0, 1.0, 0.0), Vec3::new(-0.0, 1.0, 0.0));
        let zeros = [a, a, b, b];
        assert!(runs.find(&zeros, &color[..4], &eye[..4], &zeros));
        assert_eq!(runs.first, [0, 2]);
        // A cube's faces: six runs of four.
        let faces: Vec<Vec3> = (0..24)
            .map(|i| Vec3::new((i / 4) as f32, 1.0, 0.0))
            .collect();
        let (white, at) = ([Vec4::ONE; 24], [Vec4::new(0.0, 0.0, -1.0, 1.0); 24]);
        assert!(runs.find(&faces, &white, &at, &faces));
        assert_eq!(runs.first, [0, 4, 8, 12, 16, 20]);
        assert_eq!(runs.normal, [0, 4, 8, 12, 16, 20].map(|i| faces[i]));
        // Too many runs: nothing shared.
        let distinct: Vec<Vec3> = (0..8).map(|k| Vec3::new(k as f32, 1.0, 0.0)).collect();
        assert!(!runs.find(&distinct, &color, &eye, &distinct));
        assert!(runs.first.is_empty());
    }
}
