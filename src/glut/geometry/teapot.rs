//! glutSolidTeapot / glutWireTeapot: the Newell teapot evaluated from its bicubic Bézier
//! patches the way freeglut 3 does it.
//!
//! Each patch is sampled on an n × n grid (n = 8 solid, 10 wire) with the cubic Bernstein
//! polynomials; the normal is the normalised cross product of the two partial derivatives.
//! The first six patches are repeated rotated by 90°, 180° and 270° about y, the last four
//! mirrored in z. The control points are turned to y-up, scaled by size/2 and centred
//! (z − 1.575) before evaluation. Solid: two triangles per grid square, one GL_TRIANGLES run,
//! with texture coordinates (u, v) of the grid; wire: line strips along both grid directions.
//!
//! Like freeglut, the normals are computed once — at the size of the first call whose normals
//! are finite — and kept for later sizes; only the positions are evaluated again.

use std::sync::Mutex;

use super::teapot_data::{CONTROL_POINTS, PATCHES};
use super::Mesh;
use crate::gl::*;

pub(super) const SOLID_SUBDIVISIONS: usize = 8;
pub(super) const WIRE_SUBDIVISIONS: usize = 10;
/// Moves the teapot's centre to the origin.
const Z_OFFSET: f32 = 1.575;

/// Normals of the first solid and wire teapot drawn (freeglut's cache).
static SOLID_NORMALS: Mutex<Option<Vec<[f32; 3]>>> = Mutex::new(None);
static WIRE_NORMALS: Mutex<Option<Vec<[f32; 3]>>> = Mutex::new(None);

/// freeglut's cache of a piece's normals: the first call's normals are kept for every later
/// size. Only finite ones are kept: a first call at size 0, ±∞ or NaN (or so large the
/// positions overflow) gives NaN normals, which would otherwise black out every later
/// teapot of the process — and make the picture depend on what was drawn before.
pub(super) fn first_normals(
    cache: &Mutex<Option<Vec<[f32; 3]>>>,
    normals: Vec<[f32; 3]>,
) -> Vec<[f32; 3]> {
    let mut cached = cache.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(kept) = cached.as_ref() {
        return kept.clone();
    }
    if normals.iter().flatten().all(|c| c.is_finite()) {
        *cached = Some(normals.clone());
    }
    normals
}

/// The cubic Bernstein polynomials B_i(x) and their derivatives, for the n grid positions
/// x = s/(n−1): `(b[s][i], db[s][i])`, in freeglut's float evaluation order.
pub(super) fn bernstein(n: usize) -> (Vec<[f32; 4]>, Vec<[f32; 4]>) {
    let mut b = vec![[0.0f32; 4]; n];
    let mut db = vec![[0.0f32; 4]; n];
    for s in 0..n {
        let x = s as f32 / (n as f32 - 1.0);
        let inv = 1.0 - x;
        let (inv2, x2) = (inv * inv, x * x);
        b[s] = [inv * inv2, 3.0 * x * inv2, 3.0 * x2 * inv, x * x2];
        db[s] = [
            -3.0 * inv2,
            3.0 * inv2 - 6.0 * x * inv,
            6.0 * x * inv - 3.0 * x2,
            3.0 * x2,
        ];
    }
    (b, db)
}

pub(super) type Patch = [[[f32; 3]; 4]; 4];

/// The control points of input patch p, turned y-up, scaled and centred.
fn control_points(p: usize, scale: f32) -> Patch {
    let mut cp = [[[0.0f32; 3]; 4]; 4];
    for (k, &index) in PATCHES[p].iter().enumerate() {
        let [x, y, z] = CONTROL_POINTS[index];
        cp[k / 4][k % 4] = [
            x * scale / 2.0,
            (z - Z_OFFSET) * scale / 2.0,
            -y * scale / 2.0,
        ];
    }
    cp
}

/// Positions and normals of one patch on the n × n grid (row u, column v).
pub(super) fn evaluate(
    cp: &Patch,
    b: &[[f32; 4]],
    db: &[[f32; 4]],
) -> (Vec<[f32; 3]>, Vec<[f32; 3]>) {
    let n = b.len();
    let mut positions = Vec::with_capacity(n * n);
    let mut normals = Vec::with_capacity(n * n);
    for u in 0..n {
        for v in 0..n {
            let mut position = [0.0f32; 3];
            let (mut du, mut dv) = ([0.0f32; 3], [0.0f32; 3]);
            for (i, row) in cp.iter().enumerate() {
                let (mut along, mut along_d) = ([0.0f32; 3], [0.0f32; 3]);
                for (j, point) in row.iter().enumerate() {
                    for k in 0..3 {
                        along[k] += b[v][j] * point[k];
                        along_d[k] += db[v][j] * point[k];
                    }
                }
                for k in 0..3 {
                    position[k] += b[u][i] * along[k];
                    dv[k] += b[u][i] * along_d[k];
                    du[k] += db[u][i] * along[k];
                }
            }
            let cross = [
                dv[1] * du[2] - dv[2] * du[1],
                dv[2] * du[0] - dv[0] * du[2],
                dv[0] * du[1] - dv[1] * du[0],
            ];
            let squared = cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2];
            let length = (squared as f64).sqrt() as f32;
            positions.push(position);
            normals.push(cross.map(|c| c / length));
        }
    }
    (positions, normals)
}

/// Appends the patch and its copies: rotated by 90°, 180°, 270° about y (`copies` 4), or
/// mirrored in z with the row order reversed to keep the winding (`copies` 2).
pub(super) fn add_copies(out: &mut Vec<[f32; 3]>, values: &[[f32; 3]], n: usize, copies: usize) {
    out.extend_from_slice(values);
    match copies {
        4 => {
            out.extend(values.iter().map(|&[x, y, z]| [z, y, -x]));
            out.extend(values.iter().map(|&[x, y, z]| [-x, y, -z]));
            out.extend(values.iter().map(|&[x, y, z]| [-z, y, x]));
        }
        2 => {
            for row in values.chunks(n).rev() {
                out.extend(row.iter().map(|&[x, y, z]| [x, y, -z]));
            }
        }
        _ => {}
    }
}

/// All 32 patches' positions and normals at `scale`.
fn surfaces(scale: f32, n: usize) -> (Vec<[f32; 3]>, Vec<[f32; 3]>) {
    let (b, db) = bernstein(n);
    let (mut positions, mut normals) = (Vec::new(), Vec::new());
    for p in 0..PATCHES.len() {
        let copies = if p < 6 { 4 } else { 2 };
        let (pos, mut nor) = evaluate(&control_points(p, scale), &b, &db);
        // The lid's top (patch 3) and the bottom's centre (patch 5) meet in a point where
        // the derivatives vanish: their first grid row gets the axis as normal.
        let fix = match p {
            3 => Some([0.0, 1.0, 0.0]),
            5 => Some([0.0, -1.0, 0.0]),
            _ => None,
        };
        if let Some(axis) = fix {
            nor[..n].fill(axis);
        }
        add_copies(&mut positions, &pos, n, copies);
        add_copies(&mut normals, &nor, n, copies);
    }
    (positions, normals)
}

/// The teapot mesh for glutSolidTeapot(size) / glutWireTeapot(size).
pub fn teapot(size: f32, wire: bool) -> Mesh {
    let n = if wire {
        WIRE_SUBDIVISIONS
    } else {
        SOLID_SUBDIVISIONS
    };
    let (positions, normals) = surfaces(size, n);
    let normals = first_normals(if wire { &WIRE_NORMALS } else { &SOLID_NORMALS }, normals);
    let patches = positions.len() / (n * n);
    let mut m = Mesh {
        positions,
        normals,
        tex_coords: None,
        draws: Vec::new(),
    };
    let grid = n * n;
    if wire {
        // Strips along u (constant v) for every patch, then along v (constant u).
        for p in 0..patches {
            for c in 0..n {
                m.draw(GL_LINE_STRIP, (0..n).map(|r| (p * grid + r * n + c) as u32));
            }
        }
        for p in 0..patches {
            for r in 0..n {
                m.draw(GL_LINE_STRIP, (0..n).map(|c| (p * grid + r * n + c) as u32));
            }
        }
    } else {
        let last = n as f32 - 1.0;
        // Plain loops: the optimized flat_map collect read the inner iterator's unset state
        // in its size hint (harmless, but valgrind's "conditional jump on uninitialised
        // value" in every program drawing a solid teapot).
        let mut tex: Vec<[f32; 2]> = Vec::with_capacity(grid);
        for r in 0..n {
            for c in 0..n {
                tex.push([r as f32 / last, c as f32 / last]);
            }
        }
        m.tex_coords = Some(tex.iter().copied().cycle().take(patches * grid).collect());
        let mut indices = Vec::with_capacity(patches * (n - 1) * (n - 1) * 6);
        for p in 0..patches {
            for r in 0..n - 1 {
                for c in 0..n - 1 {
                    let top = (p * grid + r * n + c) as u32;
                    let below = top + n as u32;
                    indices.extend([top, below, below + 1, top, below + 1, top + 1]);
                }
            }
        }
        m.draw(GL_TRIANGLES, indices);
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A first call whose normals are not finite (size 0, ±∞, NaN) is not kept: the next
    /// finite one is, and it is what every later call gets.
    #[test]
    fn only_finite_first_normals_are_kept() {
        let cache = Mutex::new(None);
        let bad = vec![[f32::NAN, 0.0, 1.0]];
        assert!(first_normals(&cache, bad)[0][0].is_nan());
        assert!(cache.lock().unwrap().is_none());
        let good = vec![[0.0, 0.6, 0.8]];
        assert_eq!(first_normals(&cache, good.clone()), good);
        assert_eq!(first_normals(&cache, vec![[1.0, 0.0, 0.0]]), good);
        assert_eq!(first_normals(&cache, vec![[f32::INFINITY; 3]]), good);
    }

    /// The whole teapot: at size −∞ or 0 every normal is NaN; at size 1 they are unit.
    #[test]
    fn degenerate_sizes_give_non_finite_normals() {
        for size in [f32::NEG_INFINITY, 0.0] {
            let (_, normals) = surfaces(size, SOLID_SUBDIVISIONS);
            assert!(normals.iter().flatten().any(|c| !c.is_finite()), "{size}");
        }
        let (_, normals) = surfaces(1.0, SOLID_SUBDIVISIONS);
        assert!(normals.iter().flatten().all(|c| c.is_finite()));
    }
}
