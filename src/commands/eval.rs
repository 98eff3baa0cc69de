//! The evaluator commands of section 5.1 on `Context`: glMap1/glMap2, glMapGrid,
//! glEvalCoord, glEvalPoint, glEvalMesh and glGetMap.
//!
//! glEvalCoord issues its colour, index, normal and texture coordinates and then its vertex
//! through the glBegin/glEnd recording, "as if the corresponding GL command had been issued
//! with the computed value", except that the current values are left as they were: the
//! evaluated values belong to that one vertex only.

use glam::{Vec3, Vec4};

use crate::context::Context;
use crate::error::{try_vec, GlError, GlResult};
use crate::eval::bernstein::Point;
use crate::eval::state::{Grid, Map, MAX_EVAL_ORDER};
use crate::gl::*;
use crate::gl_enum::gl_enum;
use crate::state::enums::MapKind;
use crate::state::enums::{PolygonMode, PrimitiveMode};
use crate::state::get::GetValue;

gl_enum!(
    /// glEvalMesh's mode (glEvalMesh1 takes the first two only).
    MeshMode, "glEvalMesh mode" {
        Point = GL_POINT,
        Line = GL_LINE,
        Fill = GL_FILL,
    }
);

/// glMap1's or glMap2's arguments, checked: where the control points lie in the
/// application's array.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MapLayout {
    pub kind: MapKind,
    pub dimension: usize,
    pub orders: [usize; 2],
    /// Values from one control point to the next along u and along v.
    pub strides: [usize; 2],
    pub domains: [[f64; 2]; 2],
}

impl MapLayout {
    /// The checks of glMap1 (`dimension` 1: the second order, stride and domain are
    /// ignored) and glMap2, in Mesa's order: the target, the domain, the orders, the strides.
    pub fn check(
        target: u32,
        dimension: usize,
        domains: [[f64; 2]; 2],
        strides: [i32; 2],
        orders: [i32; 2],
    ) -> GlResult<Self> {
        let (kind, d) = MapKind::from_gl(target)?;
        let command = if dimension == 1 { "glMap1" } else { "glMap2" };
        if d != dimension {
            return Err(GlError::bad_enum(
                if dimension == 1 {
                    "glMap1 target (a GL_MAP1_* map)"
                } else {
                    "glMap2 target (a GL_MAP2_* map)"
                },
                target,
            ));
        }
        let k = kind.components();
        let mut layout = MapLayout {
            kind,
            dimension,
            orders: [1, 1],
            strides: [k, 0],
            domains: [[0.0, 1.0]; 2],
        };
        for (p, &[a, b]) in domains.iter().enumerate().take(dimension) {
            if a == b {
                return Err(GlError::invalid_value(format!(
                    "{command}: the domain's ends are equal ({a})"
                )));
            }
            layout.domains[p] = [a, b];
        }
        for (p, &order) in orders.iter().enumerate().take(dimension) {
            if order < 1 || order as usize > MAX_EVAL_ORDER {
                return Err(GlError::invalid_value(format!(
                    "{command}: order {order} is not in 1 … {MAX_EVAL_ORDER}"
                )));
            }
            layout.orders[p] = order as usize;
        }
        for (p, &stride) in strides.iter().enumerate().take(dimension) {
            if stride < k as i32 {
                return Err(GlError::invalid_value(format!(
                    "{command}: stride {stride} is less than the map's {k} values per point"
                )));
            }
            layout.strides[p] = stride as usize;
        }
        Ok(layout)
    }

    /// How many values the application's array must hold: up to the last point's last one.
    pub fn extent(&self) -> usize {
        let last = |p: usize| (self.orders[p] - 1) * self.strides[p];
        last(0) + last(1) + self.kind.components()
    }

    /// The map, its points copied from `data` (at least `extent()` values) in the packed
    /// order `Map` keeps.
    pub fn gather<T: Copy + Into<f64>>(&self, data: &[T]) -> GlResult<Map> {
        let k = self.kind.components();
        let [nu, nv] = self.orders;
        let mut points = try_vec(nu * nv * k, 0, "glMap")?;
        for i in 0..nu {
            for j in 0..nv {
                let start = i * self.strides[0] + j * self.strides[1];
                points.extend(data[start..start + k].iter().map(|&x| x.into()));
            }
        }
        Ok(Map {
            kind: self.kind,
            orders: self.orders,
            domains: self.domains,
            points,
        })
    }
}

/// What one glEvalCoord generates: a vertex, and the attributes enabled maps gave it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Evaluated {
    color: Option<Vec4>,
    index: Option<f32>,
    normal: Option<Vec3>,
    tex_coord: Option<Vec4>,
}

/// The texture-coordinate maps, highest dimension first (the one that wins).
const TEX_MAPS: [MapKind; 4] = [
    MapKind::TexCoord4,
    MapKind::TexCoord3,
    MapKind::TexCoord2,
    MapKind::TexCoord1,
];
const VERTEX_MAPS: [MapKind; 2] = [MapKind::Vertex4, MapKind::Vertex3];

/// A map's value as the four components its command takes (missing z 0, missing w 1).
fn as_vec4(kind: MapKind, p: Point) -> Vec4 {
    let k = kind.components();
    let v = |c: usize, default: f64| if c < k { p[c] } else { default };
    // Colours, texture coordinates and vertices: (x, y, z, w) with glTexCoord's and
    // glVertex's defaults for the components a map does not have.
    Vec4::new(
        v(0, 0.0) as f32,
        v(1, 0.0) as f32,
        v(2, 0.0) as f32,
        v(3, 1.0) as f32,
    )
}

fn as_vec3(p: Point) -> Vec3 {
    Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32)
}

/// GL_AUTO_NORMAL's normal: ∂p/∂u × ∂p/∂v normalized (zero stays zero). For a
/// four-component map the partials are those of (x, y, z)/w, each scaled by w², which
/// leaves their cross product's direction unchanged.
fn auto_normal(kind: MapKind, p: Point, du: Point, dv: Point) -> Vec3 {
    let partial = |d: Point| {
        if kind == MapKind::Vertex4 {
            glam::DVec3::new(
                d[0] * p[3] - d[3] * p[0],
                d[1] * p[3] - d[3] * p[1],
                d[2] * p[3] - d[3] * p[2],
            )
        } else {
            glam::DVec3::new(d[0], d[1], d[2])
        }
    };
    let n = partial(du).cross(partial(dv));
    let len = n.length();
    if len > 0.0 && len.is_finite() {
        (n / len).as_vec3()
    } else {
        Vec3::ZERO
    }
}

impl Context {
    /// glMap1 / glMap2 with its points gathered: the map replaces the old one.
    pub fn load_map(&mut self, map: &Map, dimension: usize) -> GlResult {
        if self.texture.active != 0 {
            return Err(GlError::invalid_operation(
                "glMap: GL_ACTIVE_TEXTURE is not GL_TEXTURE0",
            ));
        }
        *self.eval.map_mut(map.kind, dimension) = map.clone();
        Ok(())
    }

    /// glGetMap{f,d,i}v(target, query).
    pub fn get_map(&self, target: u32, query: u32) -> GlResult<GetValue> {
        let (kind, dimension) = MapKind::from_gl(target)?;
        self.eval.map(kind, dimension).query(dimension, query)
    }

    /// glMapGrid1(n, u1, u2).
    pub fn map_grid1(&mut self, grid: Grid) -> GlResult {
        check_segments(grid.segments, "glMapGrid1")?;
        self.eval.settings.grid1 = grid;
        Ok(())
    }

    /// glMapGrid2(nu, u1, u2, nv, v1, v2).
    pub fn map_grid2(&mut self, u: Grid, v: Grid) -> GlResult {
        check_segments(u.segments, "glMapGrid2")?;
        check_segments(v.segments, "glMapGrid2")?;
        self.eval.settings.grid2 = [u, v];
        Ok(())
    }

    /// glEvalCoord1(u).
    pub fn eval_coord1(&mut self, u: f64) {
        let e = &self.eval;
        let Some(vertex) = e.winner(&VERTEX_MAPS, 1) else {
            return;
        };
        let position = as_vec4(vertex.kind, vertex.eval1(u));
        let out = Evaluated {
            color: e
                .winner(&[MapKind::Color4], 1)
                .map(|m| as_vec4(m.kind, m.eval1(u))),
            index: e.winner(&[MapKind::Index], 1).map(|m| m.eval1(u)[0] as f32),
            normal: e.winner(&[MapKind::Normal], 1).map(|m| as_vec3(m.eval1(u))),
            tex_coord: e.winner(&TEX_MAPS, 1).map(|m| as_vec4(m.kind, m.eval1(u))),
        };
        self.emit_evaluated(out, position);
    }

    /// glEvalCoord2(u, v).
    pub fn eval_coord2(&mut self, u: f64, v: f64) {
        let e = &self.eval;
        let Some(vertex) = e.winner(&VERTEX_MAPS, 2) else {
            return;
        };
        let (p, du, dv) = vertex.eval2(u, v);
        let position = as_vec4(vertex.kind, p);
        let value = |m: &Map| m.eval2(u, v).0;
        let normal = if e.settings.auto_normal {
            Some(auto_normal(vertex.kind, p, du, dv))
        } else {
            e.winner(&[MapKind::Normal], 2).map(|m| as_vec3(value(m)))
        };
        let out = Evaluated {
            color: e
                .winner(&[MapKind::Color4], 2)
                .map(|m| as_vec4(m.kind, value(m))),
            index: e.winner(&[MapKind::Index], 2).map(|m| value(m)[0] as f32),
            normal,
            tex_coord: e.winner(&TEX_MAPS, 2).map(|m| as_vec4(m.kind, value(m))),
        };
        self.emit_evaluated(out, position);
    }

    /// The vertex of one glEvalCoord, with the current values replaced for it alone.
    fn emit_evaluated(&mut self, out: Evaluated, position: Vec4) {
        let saved = self.current;
        if let Some(c) = out.color {
            self.current.color = crate::commands::immediate::clamp_color(c);
        }
        if let Some(i) = out.index {
            self.current.index = i;
        }
        if let Some(n) = out.normal {
            self.current.normal = n;
        }
        if let Some(t) = out.tex_coord {
            self.current.tex_coord = t;
        }
        self.vertex(position);
        self.current = saved;
    }

    /// glEvalPoint1(i).
    pub fn eval_point1(&mut self, i: i32) {
        let u = self.eval.settings.grid1.at(i);
        self.eval_coord1(u);
    }

    /// glEvalPoint2(i, j).
    pub fn eval_point2(&mut self, i: i32, j: i32) {
        let [gu, gv] = self.eval.settings.grid2;
        self.eval_coord2(gu.at(i), gv.at(j));
    }

    /// glEvalMesh1(mode, i1, i2): GL_POINTS or one GL_LINE_STRIP over i1 … i2.
    pub fn eval_mesh1(&mut self, mode: MeshMode, i1: i32, i2: i32) -> GlResult {
        let primitive = match mode {
            MeshMode::Point => PrimitiveMode::Points,
            MeshMode::Line => PrimitiveMode::LineStrip,
            MeshMode::Fill => {
                return Err(GlError::bad_enum(
                    "glEvalMesh1 mode (GL_POINT or GL_LINE)",
                    GL_FILL,
                ))
            }
        };
        self.begin(primitive)?;
        for i in i1..=i2 {
            self.eval_point1(i);
        }
        self.end()
    }

    /// glEvalMesh2(mode, i1, i2, j1, j2), in the order the reference page spells out:
    /// GL_FILL is one GL_QUAD_STRIP per row j (pairs (i, j), (i, j + 1)); GL_LINE the
    /// strips along i for each j, then along j for each i; GL_POINT j by j, i by i.
    ///
    /// How a quad of the strip becomes triangles is the implementation's choice; Mesa
    /// draws the same vertex sequence as a triangle strip, splitting each quad along
    /// (i, j + 1)–(i + 1, j), while softgl's GL_QUAD_STRIP splits along the other diagonal
    /// (as llvmpipe's own quad strips do). So while both faces are filled the mesh is sent
    /// as that triangle strip — the same triangles Mesa draws, the same facing — and
    /// otherwise as the spec's quad strip, whose outlines have no diagonals.
    pub fn eval_mesh2(&mut self, mode: MeshMode, i1: i32, i2: i32, j1: i32, j2: i32) -> GlResult {
        // An empty range in either direction draws nothing (every strip would be empty):
        // return before looping over the other one, which may be 2^32 long.
        if i1 > i2 || j1 > j2 {
            return Ok(());
        }
        match mode {
            MeshMode::Fill => {
                let r = &self.raster;
                let filled = r.polygon_mode_front == PolygonMode::Fill
                    && r.polygon_mode_back == PolygonMode::Fill;
                let strip = if filled {
                    PrimitiveMode::TriangleStrip
                } else {
                    PrimitiveMode::QuadStrip
                };
                for j in j1..j2 {
                    self.begin(strip)?;
                    for i in i1..=i2 {
                        self.eval_point2(i, j);
                        self.eval_point2(i, j + 1);
                    }
                    self.end()?;
                }
            }
            MeshMode::Line => {
                for j in j1..=j2 {
                    self.begin(PrimitiveMode::LineStrip)?;
                    for i in i1..=i2 {
                        self.eval_point2(i, j);
                    }
                    self.end()?;
                }
                for i in i1..=i2 {
                    self.begin(PrimitiveMode::LineStrip)?;
                    for j in j1..=j2 {
                        self.eval_point2(i, j);
                    }
                    self.end()?;
                }
            }
            MeshMode::Point => {
                self.begin(PrimitiveMode::Points)?;
                for j in j1..=j2 {
                    for i in i1..=i2 {
                        self.eval_point2(i, j);
                    }
                }
                self.end()?;
            }
        }
        Ok(())
    }
}

fn check_segments(n: i32, command: &str) -> GlResult {
    if n <= 0 {
        return Err(GlError::invalid_value(format!(
            "{command}: {n} grid segments (must be positive)"
        )));
    }
    Ok(())
}
