//! glutSolid/Wire Sphere, Cone, Cylinder and Torus as freeglut 3 generates them.
//!
//! Slices run around the z axis, starting on +x and turning clockwise seen from +z
//! (freeglut's circle tables for slices are built with a negative count). Solids are one
//! triangle strip per stack (per side, for the torus); wire shapes draw the lines along one
//! direction, then GL_LINE_LOOPs around the other.

use super::circle::circle_table;
use super::Mesh;
use crate::gl::*;

/// A triangle strip through `pairs` and back to the first pair: a closed band.
fn closed_strip(pairs: Vec<[u32; 2]>) -> Vec<u32> {
    let first = pairs[0];
    pairs.into_iter().chain([first]).flatten().collect()
}

/// The base cap and the side of a cone or cylinder whose vertices are laid out as: the cap's
/// centre (0), the cap's ring (1 ..= ns), then `nt + 1` side rings of `ns` vertices. Wire: the
/// spokes from the first side ring to the last, then loops around the first `loops` side rings;
/// solid: the cap as a closed strip from the centre and a closed strip per stack.
fn cap_and_side(m: &mut Mesh, ns: u32, nt: u32, wire: bool, loops: u32) {
    if wire {
        let spokes = (0..ns).flat_map(|i| [1 + i + ns, 1 + i + (nt + 1) * ns]);
        m.draw(GL_LINES, spokes);
        for i in 0..loops {
            let offset = 1 + (i + 1) * ns;
            m.draw(GL_LINE_LOOP, (0..ns).map(|j| offset + j));
        }
        return;
    }
    m.draw(
        GL_TRIANGLE_STRIP,
        closed_strip((0..ns).map(|j| [0, j + 1]).collect()),
    );
    for i in 0..nt {
        let offset = 1 + (i + 1) * ns;
        m.draw(
            GL_TRIANGLE_STRIP,
            closed_strip((0..ns).map(|j| [offset + j, offset + j + ns]).collect()),
        );
    }
}

/// glutSolidSphere / glutWireSphere: vertices from the north pole (0, 0, r), stack by stack,
/// to the south pole; the unit normal is the position over r.
pub fn sphere(radius: f32, slices: i32, stacks: i32, wire: bool) -> Mesh {
    let mut m = Mesh::default();
    if slices <= 0 || stacks < 2 {
        return m;
    }
    let (sin1, cos1) = circle_table(-slices, false);
    let (sin2, cos2) = circle_table(stacks, true);
    m.push([0.0, 0.0, radius], [0.0, 0.0, 1.0]);
    for i in 1..stacks as usize {
        for j in 0..slices as usize {
            let (x, y, z) = (cos1[j] * sin2[i], sin1[j] * sin2[i], cos2[i]);
            m.push([x * radius, y * radius, z * radius], [x, y, z]);
        }
    }
    let last = m.push([0.0, 0.0, -radius], [0.0, 0.0, -1.0]);
    let (ns, nt) = (slices as u32, stacks as u32);
    if wire {
        // One strip per slice from pole to pole, then one loop per inner stack.
        for i in 0..ns {
            let middle = (0..nt - 1).map(|j| 1 + i + j * ns);
            m.draw(
                GL_LINE_STRIP,
                std::iter::once(0).chain(middle).chain([last]),
            );
        }
        for i in 0..nt - 1 {
            m.draw(GL_LINE_LOOP, (0..ns).map(|j| 1 + i * ns + j));
        }
    } else {
        m.draw(
            GL_TRIANGLE_STRIP,
            closed_strip((0..ns).map(|j| [j + 1, 0]).collect()),
        );
        for i in 0..nt - 2 {
            let offset = 1 + i * ns;
            m.draw(
                GL_TRIANGLE_STRIP,
                closed_strip((0..ns).map(|j| [offset + j + ns, offset + j]).collect()),
            );
        }
        let offset = 1 + (nt - 2) * ns;
        m.draw(
            GL_TRIANGLE_STRIP,
            closed_strip((0..ns).map(|j| [last, offset + j]).collect()),
        );
    }
    m
}

/// glutSolidCone / glutWireCone: base disc in z = 0 (its own vertices, normal −z), then
/// stacks + 1 rings up the side to the apex at z = height.
pub fn cone(base: f32, height: f32, slices: i32, stacks: i32, wire: bool) -> Mesh {
    let mut m = Mesh::default();
    if slices <= 0 || stacks < 1 {
        return m;
    }
    let z_step = height / stacks as f32;
    let r_step = base / stacks as f32;
    let slant = ((height * height + base * base) as f64).sqrt();
    let cos_n = (height as f64 / slant) as f32;
    let sin_n = (base as f64 / slant) as f32;
    let (sin, cos) = circle_table(-slices, false);
    let (ns, nt) = (slices as usize, stacks as usize);
    let (mut z, mut r) = (0.0f32, base);
    m.push([0.0, 0.0, z], [0.0, 0.0, -1.0]);
    for j in 0..ns {
        m.push([cos[j] * r, sin[j] * r, z], [0.0, 0.0, -1.0]);
    }
    for _ in 0..=nt {
        for j in 0..ns {
            m.push(
                [cos[j] * r, sin[j] * r, z],
                [cos[j] * cos_n, sin[j] * cos_n, sin_n],
            );
        }
        z += z_step;
        r -= r_step;
    }
    let (ns, nt) = (ns as u32, nt as u32);
    cap_and_side(&mut m, ns, nt, wire, nt);
    m
}

/// glutSolidCylinder / glutWireCylinder (freeglut): bottom cap, stacks + 1 side rings from
/// z = 0 to z = height, top cap.
pub fn cylinder(radius: f32, height: f32, slices: i32, stacks: i32, wire: bool) -> Mesh {
    let mut m = Mesh::default();
    if slices <= 0 || stacks < 1 {
        return m;
    }
    let z_step = height / stacks as f32;
    let (sin, cos) = circle_table(-slices, false);
    let (ns, nt) = (slices as usize, stacks as usize);
    let mut z = 0.0f32;
    m.push([0.0, 0.0, 0.0], [0.0, 0.0, -1.0]);
    for j in 0..ns {
        m.push([cos[j] * radius, sin[j] * radius, z], [0.0, 0.0, -1.0]);
    }
    for _ in 0..=nt {
        for j in 0..ns {
            m.push([cos[j] * radius, sin[j] * radius, z], [cos[j], sin[j], 0.0]);
        }
        z += z_step;
    }
    z -= z_step;
    for j in 0..ns {
        m.push([cos[j] * radius, sin[j] * radius, z], [0.0, 0.0, 1.0]);
    }
    let last = m.push([0.0, 0.0, height], [0.0, 0.0, 1.0]);
    let (ns, nt) = (ns as u32, nt as u32);
    cap_and_side(&mut m, ns, nt, wire, nt + 1);
    if !wire {
        let offset = 1 + (nt + 2) * ns;
        m.draw(
            GL_TRIANGLE_STRIP,
            closed_strip((0..ns).map(|j| [offset + j, last]).collect()),
        );
    }
    m
}

/// glutSolidTorus / glutWireTorus: rings around the z axis (angle ψ), sides around the tube
/// (angle φ); vertex (cos ψ (R + r cos φ), sin ψ (R + r cos φ), r sin φ).
pub fn torus(inner: f32, outer: f32, sides: i32, rings: i32, wire: bool) -> Mesh {
    let mut m = Mesh::default();
    if sides < 2 || rings < 2 {
        return m;
    }
    let (sin_psi, cos_psi) = circle_table(rings, false);
    let (sin_phi, cos_phi) = circle_table(-sides, false);
    for j in 0..rings as usize {
        for i in 0..sides as usize {
            let reach = outer + cos_phi[i] * inner;
            m.push(
                [cos_psi[j] * reach, sin_psi[j] * reach, sin_phi[i] * inner],
                [cos_psi[j] * cos_phi[i], sin_psi[j] * cos_phi[i], sin_phi[i]],
            );
        }
    }
    let (ns, nr) = (sides as u32, rings as u32);
    if wire {
        for j in 0..nr {
            m.draw(GL_LINE_LOOP, (0..ns).map(|i| j * ns + i));
        }
        for i in 0..ns {
            m.draw(GL_LINE_LOOP, (0..nr).map(|j| j * ns + i));
        }
    } else {
        for i in 0..ns {
            // The strip pairs side i with the next side (the last side with side 0).
            let next = if i == ns - 1 { 0 } else { i + 1 };
            let pairs = (0..nr).flat_map(|j| [j * ns + i, j * ns + next]);
            m.draw(GL_TRIANGLE_STRIP, pairs.chain([i, next]));
        }
    }
    m
}
