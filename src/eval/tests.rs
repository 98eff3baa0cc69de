//! Evaluators against the spec's formulas: de Casteljau against the Bernstein sum at random
//! parameters; glEvalCoord's output vertex, attributes and current values; the errors,
//! queries and GL_EVAL_BIT.

use glam::{Vec3, Vec4};

use super::bernstein::{curve, surface, Point};
use super::state::Grid;
use crate::commands::eval::{MapLayout, MeshMode};
use crate::context::Context;
use crate::error::ErrorKind;
use crate::gl::*;
use crate::state::enums::MapKind;
use crate::state::enums::{Capability, PrimitiveMode};

/// A small deterministic generator (xorshift64*), so failures reproduce.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn point(&mut self) -> Point {
        std::array::from_fn(|_| self.next() * 20.0 - 10.0)
    }
}

fn binomial(n: usize, i: usize) -> f64 {
    (0..i).fold(1.0, |acc, k| acc * (n - k) as f64 / (k + 1) as f64)
}

/// B_i^n(t), straight from the definition.
fn bernstein(n: usize, i: usize, t: f64) -> f64 {
    binomial(n, i) * t.powi(i as i32) * (1.0 - t).powi((n - i) as i32)
}

/// Σ B_i^n(t) P_i and its derivative n Σ B_i^{n−1}(t) (P_{i+1} − P_i).
fn direct_curve(p: &[Point], t: f64) -> (Point, Point) {
    let n = p.len() - 1;
    let mut value = [0.0; 4];
    let mut d = [0.0; 4];
    for (i, pi) in p.iter().enumerate() {
        for c in 0..4 {
            value[c] += bernstein(n, i, t) * pi[c];
            if i < n {
                d[c] += n as f64 * bernstein(n - 1, i, t) * (p[i + 1][c] - pi[c]);
            }
        }
    }
    (value, d)
}

fn close(a: Point, b: Point, what: &str) {
    for c in 0..4 {
        let scale = 1.0 + a[c].abs().max(b[c].abs());
        assert!(
            (a[c] - b[c]).abs() <= 1e-9 * scale,
            "{what}: {a:?} vs {b:?}"
        );
    }
}

#[test]
fn de_casteljau_is_the_bernstein_sum() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for order in 1..=12 {
        let p: Vec<Point> = (0..order).map(|_| rng.point()).collect();
        for _ in 0..20 {
            let t = rng.next();
            let (v, d) = curve(order, |i| p[i], t);
            let (ev, ed) = direct_curve(&p, t);
            close(v, ev, "value");
            if order > 1 {
                close(d, ed, "derivative");
            }
        }
    }
}

#[test]
fn surfaces_are_the_tensor_product_sum_with_its_partials() {
    let mut rng = Rng(12345);
    for (nu, nv) in [(1, 1), (2, 3), (4, 4), (5, 2), (7, 6)] {
        let p: Vec<Vec<Point>> = (0..nu)
            .map(|_| (0..nv).map(|_| rng.point()).collect())
            .collect();
        for _ in 0..10 {
            let (u, v) = (rng.next(), rng.next());
            let (value, du, dv) = surface([nu, nv], |i, j| p[i][j], u, v);
            // Direct: Σ_i B_i(u) (Σ_j B_j(v) R_ij), partials by differentiating one factor.
            let rows: Vec<(Point, Point)> = p.iter().map(|row| direct_curve(row, v)).collect();
            let values: Vec<Point> = rows.iter().map(|r| r.0).collect();
            let dvs: Vec<Point> = rows.iter().map(|r| r.1).collect();
            let (ev, edu) = direct_curve(&values, u);
            let (edv, _) = direct_curve(&dvs, u);
            close(value, ev, "surface value");
            if nu > 1 {
                close(du, edu, "∂/∂u");
            }
            if nv > 1 {
                close(dv, edv, "∂/∂v");
            }
        }
    }
}

fn load(
    ctx: &mut Context,
    target: u32,
    dim: usize,
    domains: [[f64; 2]; 2],
    strides: [i32; 2],
    orders: [i32; 2],
    data: &[f64],
) {
    let layout = MapLayout::check(target, dim, domains, strides, orders).unwrap();
    assert!(data.len() >= layout.extent());
    let map = layout.gather(data).unwrap();
    ctx.load_map(&map, dim).unwrap();
}

#[test]
fn map_arguments_are_checked_in_order() {
    let check = |t, d, dom, s, o| {
        MapLayout::check(t, d, dom, s, o)
            .map(|_| ())
            .unwrap_err()
            .kind
    };
    let unit = [[0.0, 1.0]; 2];
    assert_eq!(
        check(GL_MAP2_VERTEX_3, 1, unit, [3, 0], [2, 1]),
        ErrorKind::InvalidEnum
    );
    assert_eq!(
        check(GL_TEXTURE_2D, 1, unit, [3, 0], [2, 1]),
        ErrorKind::InvalidEnum
    );
    assert_eq!(
        check(
            GL_MAP1_VERTEX_3,
            1,
            [[1.0, 1.0], [0.0, 1.0]],
            [3, 0],
            [2, 1]
        ),
        ErrorKind::InvalidValue
    );
    assert_eq!(
        check(GL_MAP1_VERTEX_3, 1, unit, [3, 0], [0, 1]),
        ErrorKind::InvalidValue
    );
    assert_eq!(
        check(GL_MAP1_VERTEX_3, 1, unit, [3, 0], [31, 1]),
        ErrorKind::InvalidValue
    );
    assert_eq!(
        check(GL_MAP1_COLOR_4, 1, unit, [3, 0], [2, 1]),
        ErrorKind::InvalidValue
    );
    assert_eq!(
        check(
            GL_MAP2_VERTEX_3,
            2,
            [[0.0, 1.0], [2.0, 2.0]],
            [3, 6],
            [2, 2]
        ),
        ErrorKind::InvalidValue
    );
    assert_eq!(
        check(GL_MAP2_VERTEX_3, 2, unit, [3, 2], [2, 2]),
        ErrorKind::InvalidValue
    );
    // The second order, stride and domain of a one-dimensional map are not looked at.
    assert!(MapLayout::check(
        GL_MAP1_VERTEX_3,
        1,
        [[0.0, 1.0], [5.0, 5.0]],
        [3, -1],
        [30, 0]
    )
    .is_ok());
    // Strided points: 2×2 points of a 3-vertex map with padding, ustride 10, vstride 4.
    let l = MapLayout::check(GL_MAP2_VERTEX_3, 2, unit, [10, 4], [2, 2]).unwrap();
    assert_eq!(l.extent(), 10 + 4 + 3);
    let data: Vec<f64> = (0..17).map(|x| x as f64).collect();
    let m = l.gather(&data).unwrap();
    assert_eq!(
        m.points,
        [0., 1., 2., 4., 5., 6., 10., 11., 12., 14., 15., 16.]
    );
}

#[test]
fn eval_coord_uses_but_does_not_change_the_current_values() {
    let mut ctx = Context::new();
    let unit = [[0.0, 1.0]; 2];
    // A line from (0,0,0) to (2,4,6) over u ∈ [1, 3], coloured red to blue.
    load(
        &mut ctx,
        GL_MAP1_VERTEX_3,
        1,
        [[1.0, 3.0], [0.0, 1.0]],
        [3, 0],
        [2, 1],
        &[0., 0., 0., 2., 4., 6.],
    );
    load(
        &mut ctx,
        GL_MAP1_COLOR_4,
        1,
        unit,
        [4, 0],
        [2, 1],
        &[1., 0., 0., 1., 0., 0., 1., 1.],
    );
    ctx.set_capability(Capability::Map1(MapKind::Vertex3), true);
    ctx.set_capability(Capability::Map1(MapKind::Color4), true);
    ctx.set_color(Vec4::new(0.25, 0.5, 0.75, 1.0));
    ctx.set_normal(Vec3::new(0.0, 1.0, 0.0));
    ctx.begin(PrimitiveMode::Points).unwrap();
    ctx.eval_coord1(2.0);
    let b = &ctx.draw.batch;
    assert_eq!(b.position[0], Vec4::new(1.0, 2.0, 3.0, 1.0));
    // The colour map's own domain is [0, 1]: u = 2 is beyond it (extrapolated, clamped).
    assert_eq!(b.color[0], Vec4::new(0.0, 0.0, 1.0, 1.0));
    assert_eq!(
        b.normal[0],
        Vec3::new(0.0, 1.0, 0.0),
        "no normal map: the current normal"
    );
    assert_eq!(ctx.current.color, Vec4::new(0.25, 0.5, 0.75, 1.0));
    ctx.end().unwrap();
    // With no vertex map enabled nothing is generated.
    ctx.set_capability(Capability::Map1(MapKind::Vertex3), false);
    ctx.begin(PrimitiveMode::Points).unwrap();
    ctx.eval_coord1(2.0);
    assert!(ctx.draw.batch.position.is_empty());
    ctx.end().unwrap();
}

#[test]
fn vertex_4_wins_over_vertex_3_and_auto_normal_is_the_projected_surfaces_normal() {
    let mut ctx = Context::new();
    let unit = [[0.0, 1.0]; 2];
    // The plane z = 0 spanned by u along x and v along y: normal +z.
    load(
        &mut ctx,
        GL_MAP2_VERTEX_3,
        2,
        unit,
        [6, 3],
        [2, 2],
        &[0., 0., 0., 0., 1., 0., 1., 0., 0., 1., 1., 0.],
    );
    // The same plane with w = 2 at every point, scaled by 2: (x, y, z)/w is the plane again,
    // plus a w that varies along u (w = 1 … 3): still the plane z = 0 once divided.
    let w4 = [
        0., 0., 0., 1., 0., 1., 0., 1., 3., 0., 0., 3., 3., 3., 0., 3.,
    ];
    load(&mut ctx, GL_MAP2_VERTEX_4, 2, unit, [8, 4], [2, 2], &w4);
    ctx.set_capability(Capability::Map2(MapKind::Vertex3), true);
    ctx.set_capability(Capability::AutoNormal, true);
    ctx.begin(PrimitiveMode::Points).unwrap();
    ctx.eval_coord2(0.5, 0.25);
    ctx.set_capability(Capability::Map2(MapKind::Vertex4), true);
    ctx.eval_coord2(0.5, 0.25);
    let b = &ctx.draw.batch;
    assert_eq!(b.position[0], Vec4::new(0.5, 0.25, 0.0, 1.0));
    assert_eq!(b.normal[0], Vec3::Z);
    assert_eq!(
        b.position[1],
        Vec4::new(1.5, 0.5, 0.0, 2.0),
        "the 4-component map"
    );
    assert!((b.normal[1] - Vec3::Z).length() < 1e-6, "{:?}", b.normal[1]);
    assert_eq!(ctx.current.normal, Vec3::Z);
    ctx.end().unwrap();
}

#[test]
fn meshes_follow_the_reference_pages_loops_and_grids_end_exactly() {
    let g = Grid {
        segments: 3,
        start: 0.1,
        end: 0.7,
    };
    assert_eq!(g.at(3), 0.7);
    assert!((g.at(1) - 0.3).abs() < 1e-15);
    let mut ctx = Context::new();
    let unit = [[0.0, 1.0]; 2];
    load(
        &mut ctx,
        GL_MAP2_VERTEX_3,
        2,
        unit,
        [6, 3],
        [2, 2],
        &[0., 0., 0., 0., 1., 0., 1., 0., 0., 1., 1., 0.],
    );
    ctx.set_capability(Capability::Map2(MapKind::Vertex3), true);
    ctx.map_grid2(
        Grid {
            segments: 2,
            start: 0.0,
            end: 1.0,
        },
        Grid {
            segments: 4,
            start: 0.0,
            end: 1.0,
        },
    )
    .unwrap();
    // One point mesh: j outer, i inner.
    let mut seen = Vec::new();
    ctx.begin(PrimitiveMode::Points).unwrap();
    for j in 0..=1 {
        for i in 0..=2 {
            ctx.eval_point2(i, j);
            seen.push(Vec4::new(i as f32 / 2.0, j as f32 / 4.0, 0.0, 1.0));
        }
    }
    assert_eq!(ctx.draw.batch.position, seen);
    ctx.end().unwrap();
    assert_eq!(
        ctx.eval_mesh1(MeshMode::Fill, 0, 1).unwrap_err().kind,
        ErrorKind::InvalidEnum
    );
    assert_eq!(
        ctx.map_grid1(Grid {
            segments: 0,
            start: 0.0,
            end: 1.0
        })
        .unwrap_err()
        .kind,
        ErrorKind::InvalidValue
    );
}

#[test]
fn queries_and_the_eval_bit() {
    let mut ctx = Context::new();
    assert_eq!(
        ctx.get_map(GL_MAP1_COLOR_4, GL_COEFF).unwrap().as_doubles(),
        [1.0; 4]
    );
    assert_eq!(
        ctx.get_map(GL_MAP2_VERTEX_4, GL_ORDER).unwrap().as_ints(),
        [1, 1]
    );
    assert_eq!(
        ctx.get_map(GL_MAP2_NORMAL, GL_DOMAIN).unwrap().as_doubles(),
        [0., 1., 0., 1.]
    );
    assert_eq!(
        ctx.get_map(GL_MAP1_NORMAL, GL_COEFF).unwrap().as_doubles(),
        [0., 0., 1.]
    );
    assert_eq!(
        ctx.get_map(GL_MAP1_NORMAL, GL_MAP1_NORMAL)
            .unwrap_err()
            .kind,
        ErrorKind::InvalidEnum
    );
    load(
        &mut ctx,
        GL_MAP1_TEXTURE_COORD_2,
        1,
        [[-1.0, 2.0], [0.0, 1.0]],
        [5, 0],
        [3, 1],
        &[0.4, 1.6, 9., 9., 9., 2., 3., 9., 9., 9., 4., 5.],
    );
    assert_eq!(
        ctx.get_map(GL_MAP1_TEXTURE_COORD_2, GL_COEFF)
            .unwrap()
            .as_ints(),
        [0, 2, 2, 3, 4, 5]
    );
    assert_eq!(
        ctx.get_map(GL_MAP1_TEXTURE_COORD_2, GL_DOMAIN)
            .unwrap()
            .as_doubles(),
        [-1.0, 2.0]
    );
    assert_eq!(ctx.get(GL_MAX_EVAL_ORDER).unwrap().as_ints(), [30]);
    ctx.map_grid2(
        Grid {
            segments: 5,
            start: 0.0,
            end: 2.0,
        },
        Grid {
            segments: 7,
            start: -1.0,
            end: 1.0,
        },
    )
    .unwrap();
    assert_eq!(ctx.get(GL_MAP2_GRID_SEGMENTS).unwrap().as_ints(), [5, 7]);
    assert_eq!(
        ctx.get(GL_MAP2_GRID_DOMAIN).unwrap().as_doubles(),
        [0., 2., -1., 1.]
    );
    ctx.push_attrib(GL_EVAL_BIT).unwrap();
    ctx.set_capability(Capability::Map2(MapKind::TexCoord3), true);
    ctx.set_capability(Capability::AutoNormal, true);
    ctx.map_grid1(Grid {
        segments: 9,
        start: 0.0,
        end: 3.0,
    })
    .unwrap();
    assert_eq!(ctx.get(GL_MAP2_TEXTURE_COORD_3).unwrap().as_ints(), [1]);
    ctx.pop_attrib().unwrap();
    assert!(!ctx.is_enabled(Capability::AutoNormal));
    assert!(!ctx.is_enabled(Capability::Map2(MapKind::TexCoord3)));
    assert_eq!(ctx.get(GL_MAP1_GRID_SEGMENTS).unwrap().as_ints(), [1]);
    // GL_ENABLE_BIT holds the map enables too.
    ctx.push_attrib(GL_ENABLE_BIT).unwrap();
    ctx.set_capability(Capability::Map1(MapKind::Index), true);
    ctx.pop_attrib().unwrap();
    assert!(!ctx.is_enabled(Capability::Map1(MapKind::Index)));
    // glMap with another active texture unit is GL_INVALID_OPERATION.
    ctx.texture.active = 1;
    let layout = MapLayout::check(GL_MAP1_VERTEX_3, 1, [[0.0, 1.0]; 2], [3, 0], [1, 1]).unwrap();
    let map = layout.gather(&[1.0, 2.0, 3.0]).unwrap();
    assert_eq!(
        ctx.load_map(&map, 1).unwrap_err().kind,
        ErrorKind::InvalidOperation
    );
}
