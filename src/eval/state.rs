//! The evaluator state of table 6.24: nine maps of each dimension, their enables, the grids
//! and GL_AUTO_NORMAL.

use crate::error::{GlError, GlResult};
use crate::gl::*;
use crate::state::enums::MapKind;
use crate::state::get::GetValue;

/// GL_MAX_EVAL_ORDER: the spec's minimum is 8; 30 as in Mesa.
pub const MAX_EVAL_ORDER: usize = 30;

/// The single control point of the initial order-1 map (table 6.24: the current
/// values' initial values).
fn initial_point(kind: MapKind) -> &'static [f64] {
    match kind {
        MapKind::Color4 => &[1.0, 1.0, 1.0, 1.0],
        MapKind::Index => &[1.0],
        MapKind::Normal => &[0.0, 0.0, 1.0],
        MapKind::TexCoord1 => &[0.0],
        MapKind::TexCoord2 => &[0.0, 0.0],
        MapKind::TexCoord3 | MapKind::Vertex3 => &[0.0, 0.0, 0.0],
        MapKind::TexCoord4 | MapKind::Vertex4 => &[0.0, 0.0, 0.0, 1.0],
    }
}

/// One map: its order and domain per dimension and its control points, packed: point
/// (i, j) (i along u) starts at `((i * orders[1]) + j) * k` (the order glGetMap returns).
/// A one-dimensional map has `orders[1] == 1` and an unused second domain.
#[derive(Clone, Debug, PartialEq)]
pub struct Map {
    pub kind: MapKind,
    pub orders: [usize; 2],
    pub domains: [[f64; 2]; 2],
    pub points: Vec<f64>,
}

impl Map {
    fn initial(kind: MapKind) -> Self {
        Map {
            kind,
            orders: [1, 1],
            domains: [[0.0, 1.0]; 2],
            points: initial_point(kind).to_vec(),
        }
    }

    /// glGetMap(GL_COEFF / GL_ORDER / GL_DOMAIN) of this map as a `dimension`-map.
    pub fn query(&self, dimension: usize, query: u32) -> GlResult<GetValue> {
        let d = dimension;
        Ok(match query {
            GL_COEFF => GetValue::Floats(self.points.clone()),
            GL_ORDER => GetValue::Ints(self.orders[..d].iter().map(|&o| o as i64).collect()),
            GL_DOMAIN => GetValue::Floats(self.domains[..d].iter().flatten().copied().collect()),
            _ => return Err(GlError::bad_enum("glGetMap query", query)),
        })
    }
}

/// glMapGrid1's or glMapGrid2's grid along one parameter: n segments from start to end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    pub segments: i32,
    pub start: f64,
    pub end: f64,
}

impl Default for Grid {
    fn default() -> Self {
        Grid {
            segments: 1,
            start: 0.0,
            end: 1.0,
        }
    }
}

impl Grid {
    /// The parameter of grid point i: i·Δ + start, and exactly `end` for i = n (5.1).
    pub fn at(&self, i: i32) -> f64 {
        if i == self.segments {
            return self.end;
        }
        let delta = (self.end - self.start) / self.segments as f64;
        i as f64 * delta + self.start
    }
}

/// What glPushAttrib(GL_EVAL_BIT) saves: the enables, GL_AUTO_NORMAL and the grids (the
/// maps themselves belong to no attribute group).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EvalSettings {
    /// Indexed by `MapKind::index`.
    pub enabled1: [bool; 9],
    pub enabled2: [bool; 9],
    pub auto_normal: bool,
    pub grid1: Grid,
    /// The u and v grids of glMapGrid2.
    pub grid2: [Grid; 2],
}

impl EvalSettings {
    pub fn enabled(&self, kind: MapKind, dimension: usize) -> bool {
        if dimension == 1 {
            self.enabled1[kind.index()]
        } else {
            self.enabled2[kind.index()]
        }
    }

    pub fn set_enabled(&mut self, kind: MapKind, dimension: usize, on: bool) {
        if dimension == 1 {
            self.enabled1[kind.index()] = on;
        } else {
            self.enabled2[kind.index()] = on;
        }
    }
}

/// All evaluator state of a context.
#[derive(Clone, Debug)]
pub struct Evaluators {
    pub maps1: [Map; 9],
    pub maps2: [Map; 9],
    pub settings: EvalSettings,
}

impl Default for Evaluators {
    fn default() -> Self {
        Evaluators {
            maps1: MapKind::ALL.map(Map::initial),
            maps2: MapKind::ALL.map(Map::initial),
            settings: EvalSettings::default(),
        }
    }
}

impl Evaluators {
    pub fn map(&self, kind: MapKind, dimension: usize) -> &Map {
        if dimension == 1 {
            &self.maps1[kind.index()]
        } else {
            &self.maps2[kind.index()]
        }
    }

    pub fn map_mut(&mut self, kind: MapKind, dimension: usize) -> &mut Map {
        if dimension == 1 {
            &mut self.maps1[kind.index()]
        } else {
            &mut self.maps2[kind.index()]
        }
    }

    /// The enabled map of `dimension` that wins among `kinds` (listed highest first): the
    /// four-component vertex map over the three-component one, the texture-coordinate
    /// map with the most components (section 5.1).
    pub fn winner(&self, kinds: &[MapKind], dimension: usize) -> Option<&Map> {
        kinds
            .iter()
            .find(|&&k| self.settings.enabled(k, dimension))
            .map(|&k| self.map(k, dimension))
    }

    /// glGet of the grid state and GL_MAX_EVAL_ORDER; None for other pnames (the enables
    /// are capabilities, answered with the others).
    pub fn get(&self, pname: u32) -> Option<GetValue> {
        let s = &self.settings;
        Some(match pname {
            GL_MAX_EVAL_ORDER => GetValue::int(MAX_EVAL_ORDER as i64),
            GL_MAP1_GRID_DOMAIN => GetValue::Floats(vec![s.grid1.start, s.grid1.end]),
            GL_MAP1_GRID_SEGMENTS => GetValue::int(s.grid1.segments as i64),
            GL_MAP2_GRID_DOMAIN => {
                let [u, v] = s.grid2;
                GetValue::Floats(vec![u.start, u.end, v.start, v.end])
            }
            GL_MAP2_GRID_SEGMENTS => {
                GetValue::Ints(s.grid2.iter().map(|g| g.segments as i64).collect())
            }
            _ => return None,
        })
    }
}
