//! glutSolid/WireTeacup and glutSolid/WireTeaspoon: the rest of Newell's tea set, evaluated
//! as the teapot is (see [`super::teapot`]): the same Bernstein grid (8 solid, 10 wire),
//! normals from the partial derivatives, cached at the first call's size as freeglut caches
//! them, two triangles per grid square with the grid's texture coordinates, or line strips.
//!
//! What differs, as freeglut 3.4 draws them: the control points are scaled by size/2.5 (then
//! halved, turned y-up and centred like the teapot's, with their own z offsets); the
//! teacup's first six patches are repeated in all four quadrants and its handle mirrored,
//! the teaspoon's sixteen patches are drawn as they are; neither needs the teapot's normal
//! fixes.

use std::sync::Mutex;

use super::teapot::{
    add_copies, bernstein, evaluate, Patch, SOLID_SUBDIVISIONS, WIRE_SUBDIVISIONS,
};
use super::teaset_data::*;
use super::Mesh;
use crate::gl::*;

/// One piece of the tea set.
pub struct Piece {
    patches: &'static [[usize; 16]],
    points: &'static [[f32; 3]],
    /// Moves the piece's centre to the origin (before the scaling).
    z_offset: f32,
    /// First six patches in four quadrants, the rest mirrored; else each drawn once.
    rotate_and_mirror: bool,
    /// freeglut's caches of the first solid and wire normals.
    normals: [&'static Mutex<Option<Vec<[f32; 3]>>>; 2],
}

static TEACUP_NORMALS: [Mutex<Option<Vec<[f32; 3]>>>; 2] = [Mutex::new(None), Mutex::new(None)];
static TEASPOON_NORMALS: [Mutex<Option<Vec<[f32; 3]>>>; 2] = [Mutex::new(None), Mutex::new(None)];

pub static TEACUP: Piece = Piece {
    patches: &TEACUP_PATCHES,
    points: &TEACUP_CONTROL_POINTS,
    z_offset: 1.5121,
    rotate_and_mirror: true,
    normals: [&TEACUP_NORMALS[0], &TEACUP_NORMALS[1]],
};

pub static TEASPOON: Piece = Piece {
    patches: &TEASPOON_PATCHES,
    points: &TEASPOON_CONTROL_POINTS,
    z_offset: -0.0315,
    rotate_and_mirror: false,
    normals: [&TEASPOON_NORMALS[0], &TEASPOON_NORMALS[1]],
};

/// freeglut draws the cup and spoon at size/2.5 of the size asked for.
const SIZE_DIVISOR: f32 = 2.5;

impl Piece {
    fn control_points(&self, p: usize, scale: f32) -> Patch {
        let mut cp = [[[0.0f32; 3]; 4]; 4];
        for (k, &index) in self.patches[p].iter().enumerate() {
            let [x, y, z] = self.points[index];
            cp[k / 4][k % 4] = [
                x * scale / 2.0,
                (z - self.z_offset) * scale / 2.0,
                -y * scale / 2.0,
            ];
        }
        cp
    }

    fn surfaces(&self, scale: f32, n: usize) -> (Vec<[f32; 3]>, Vec<[f32; 3]>) {
        let (b, db) = bernstein(n);
        let (mut positions, mut normals) = (Vec::new(), Vec::new());
        for p in 0..self.patches.len() {
            let copies = match (self.rotate_and_mirror, p < 6) {
                (true, true) => 4,
                (true, false) => 2,
                (false, _) => 1,
            };
            let (pos, nor) = evaluate(&self.control_points(p, scale), &b, &db);
            add_copies(&mut positions, &pos, n, copies);
            add_copies(&mut normals, &nor, n, copies);
        }
        (positions, normals)
    }

    /// The mesh for glutSolid*(size) / glutWire*(size).
    pub fn mesh(&self, size: f32, wire: bool) -> Mesh {
        let n = if wire {
            WIRE_SUBDIVISIONS
        } else {
            SOLID_SUBDIVISIONS
        };
        let (positions, normals) = self.surfaces(size / SIZE_DIVISOR, n);
        let normals = super::teapot::first_normals(self.normals[usize::from(wire)], normals);
        patch_mesh(positions, normals, n, wire)
    }
}

/// Grids of n × n evaluated points, one per patch, as freeglut draws them: solid, two
/// triangles per grid square in one GL_TRIANGLES run, each patch with texture coordinates
/// (u, v) of its grid; wire, strips along u (constant v) for every patch, then along v.
pub fn patch_mesh(positions: Vec<[f32; 3]>, normals: Vec<[f32; 3]>, n: usize, wire: bool) -> Mesh {
    let grid = n * n;
    let patches = positions.len() / grid;
    let mut m = Mesh {
        positions,
        normals,
        tex_coords: None,
        draws: Vec::new(),
    };
    if wire {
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
        return m;
    }
    let last = n as f32 - 1.0;
    let one_patch = (0..n).flat_map(|r| (0..n).map(move |c| [r as f32 / last, c as f32 / last]));
    let tex: Vec<[f32; 2]> = one_patch.collect();
    m.tex_coords = Some((0..patches).flat_map(|_| tex.iter().copied()).collect());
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
    m
}
