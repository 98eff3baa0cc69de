//! The commonest textured triangle's runs of four on the span path: coloured per vertex
//! (unlit, or lit per vertex), no fog, one texture unit alone — a course program's textured
//! quad or mesh. `FragmentShader::shade_four`'s operations for four fragments of one row in
//! the same order, with what a span keeps fixed (each plane's value on the row) computed once
//! per span and the four 1/q in one vector division: the same colours bit for bit
//! (tests/simd_switch.rs compares these runs with the one-at-a-time `shade`).

use glam::Vec4;

use super::{columns, AloneUnit, FragmentShader, OnRow, ShadedColors};
use crate::raster::four_lanes::map4;
use crate::raster::fragment::{pack_in_order, MemoryOrder, SpanColors};
use crate::raster::triangle::{sum_colors, Plane};

/// A triangle's planes for `VertexTexturedRow`, where its shader is of that kind.
#[derive(Clone, Copy)]
pub(super) struct VertexTextured<'a> {
    /// q (x) of the q-and-fog plane.
    q: Plane<Vec4>,
    perspective: bool,
    primary: Plane<Vec4>,
    secondary: Plane<Vec4>,
    /// Whether that plane is 0 everywhere (unlit, or lit without separate specular): where
    /// 1/q is finite, the secondary colour is ±0 and the colour sum the clamp alone ((p ± 0)
    /// clamped is p clamped, bit for bit: −0 and +0 both clamp to +0, NaN stays itself).
    no_secondary: bool,
    alone: AloneUnit<'a>,
}

impl<'a> VertexTextured<'a> {
    /// The planes of `shader` when it colours per vertex, samples one unit alone and fogs
    /// nothing; None otherwise.
    pub(super) fn new(shader: &FragmentShader<'a, '_>) -> Option<Self> {
        if shader.lit.is_some() || shader.fog.is_some() {
            return None;
        }
        let (primary, secondary) = shader.vertex_colors?;
        let zero = [secondary.at0, secondary.dx, secondary.dy];
        Some(VertexTextured {
            no_secondary: zero.iter().all(|v| *v == Vec4::ZERO),
            q: shader.qf_plane,
            perspective: shader.perspective,
            primary,
            secondary,
            alone: shader.alone?,
        })
    }

    /// The colours of a span starting at column `fx` of row `fy`, `general` giving those
    /// of single fragments and of short gathered tails.
    #[inline(always)]
    pub(super) fn on_row<'s, 'l>(
        &'s self,
        general: ShadedColors<'s, 'a, 'l>,
    ) -> VertexTexturedRow<'s, 'a, 'l> {
        let fy = general.fy;
        VertexTexturedRow {
            triangle: self,
            row: OneRow {
                q: OnRow::new(&self.q, fy).base.x,
                primary: OnRow::new(&self.primary, fy).base,
                secondary: OnRow::new(&self.secondary, fy).base,
                tex: OnRow::new(&self.alone.plane, fy).base.to_array(),
            },
            general,
        }
    }

    /// The planes' values on rows `ys` (lane by lane), at column 0: `OnRow`'s bases.
    #[inline(always)]
    fn bases(&self, ys: [f32; 4]) -> LaneBases {
        let on = |p: &Plane<Vec4>| ys.map(|fy| OnRow::new(p, fy).base);
        let (q, tex) = (on(&self.q), on(&self.alone.plane));
        LaneBases {
            q: Vec4::from_array(q.map(|v| v.x)),
            primary: on(&self.primary),
            secondary: on(&self.secondary),
            tex: std::array::from_fn(|c| Vec4::from_array(tex.map(|v| v[c]))),
        }
    }

    /// The colours (in memory order) of four fragments of the rows the planes have the
    /// values `b` on, `FragmentShader::shade_four`'s: at columns `each`, or at the four from
    /// `fx` (a span's run). (Out of line: one copy for every depth test and blend the span
    /// writer is compiled for. A run's first column comes alone, in a register: four stored
    /// one by one by the caller and loaded as one vector here stalled that load, 1.27× the
    /// time of fill_textured.)
    #[inline(never)]
    fn shade(
        &self,
        b: &impl RowValues,
        fx: f32,
        each: Option<&[f32; 4]>,
        order: MemoryOrder,
    ) -> [Vec4; 4] {
        let xs = match each {
            Some(&xs) => xs,
            None => columns(fx),
        };
        let cols = Vec4::from_array(xs);
        // `untextured_on`'s q, 1/q and colours, lane by lane.
        let q = b.q() + Vec4::splat(self.q.dx.x) * cols;
        let inv_q = if self.perspective {
            (Vec4::ONE / q).to_array()
        } else {
            [1.0; 4]
        };
        let at = |base: Vec4, p: &Plane<Vec4>, k: usize| (base + p.dx * xs[k]) * inv_q[k];
        let mut primary = [Vec4::ZERO; 4];
        for (k, p) in primary.iter_mut().enumerate() {
            *p = at(b.primary(k), &self.primary, k);
        }
        // `AloneUnit::textured_four`'s coordinates.
        let dx = self.alone.plane.dx.to_array();
        let coords: [Vec4; 4] = std::array::from_fn(|c| b.tex(c) + Vec4::splat(dx[c]) * cols);
        let textured = self.alone.textured_at(coords, primary);
        if self.no_secondary && Vec4::from_array(inv_q).is_finite() {
            // (A loop: `map` stayed an out-of-line call, 6 % of fast's fill_textured.)
            let mut out = textured;
            for c in &mut out {
                *c = order.apply(c.clamp(Vec4::ZERO, Vec4::ONE));
            }
            return out;
        }
        std::array::from_fn(|k| {
            let s = at(b.secondary(k), &self.secondary, k);
            order.apply(sum_colors(textured[k], s))
        })
    }
}

/// Four fragments' rows' values of a triangle's planes (each lane its own row's): q's, the
/// texture coordinates' by component, the colours' by fragment.
struct LaneBases {
    q: Vec4,
    primary: [Vec4; 4],
    secondary: [Vec4; 4],
    tex: [Vec4; 4],
}

/// The planes' values at column 0 of four fragments' rows, which `shade` adds each
/// fragment's column to: one row's for a span's runs of four (`OneRow`), each lane its own
/// for gathered tails (`LaneBases`). (One `shade` for each: the runs' copy keeps one row's
/// values in registers.)
trait RowValues {
    /// q's, by fragment.
    fn q(&self) -> Vec4;
    fn primary(&self, k: usize) -> Vec4;
    fn secondary(&self, k: usize) -> Vec4;
    /// Texture coordinate `c`'s, by fragment.
    fn tex(&self, c: usize) -> Vec4;
}

/// One row's plane values (`OnRow` bases): q, the colours, (s, t, r, q).
struct OneRow {
    q: f32,
    primary: Vec4,
    secondary: Vec4,
    tex: [f32; 4],
}

impl RowValues for OneRow {
    #[inline(always)]
    fn q(&self) -> Vec4 {
        Vec4::splat(self.q)
    }
    #[inline(always)]
    fn primary(&self, _: usize) -> Vec4 {
        self.primary
    }
    #[inline(always)]
    fn secondary(&self, _: usize) -> Vec4 {
        self.secondary
    }
    #[inline(always)]
    fn tex(&self, c: usize) -> Vec4 {
        Vec4::splat(self.tex[c])
    }
}

impl RowValues for LaneBases {
    #[inline(always)]
    fn q(&self) -> Vec4 {
        self.q
    }
    #[inline(always)]
    fn primary(&self, k: usize) -> Vec4 {
        self.primary[k]
    }
    #[inline(always)]
    fn secondary(&self, k: usize) -> Vec4 {
        self.secondary[k]
    }
    #[inline(always)]
    fn tex(&self, c: usize) -> Vec4 {
        self.tex[c]
    }
}

/// `VertexTextured` on one span's row.
pub(super) struct VertexTexturedRow<'s, 'a, 'l> {
    triangle: &'s VertexTextured<'a>,
    /// The planes' values on the row.
    row: OneRow,
    general: ShadedColors<'s, 'a, 'l>,
}

impl SpanColors for VertexTexturedRow<'_, '_, '_> {
    #[inline(always)]
    fn pixel(&self) -> u32 {
        self.general.pixel()
    }
    #[inline(always)]
    fn color(&self) -> Vec4 {
        self.general.color()
    }
    #[inline(always)]
    fn step(&mut self) {
        self.general.step();
    }
    #[inline(always)]
    fn colors_four(&mut self) -> [Vec4; 4] {
        let fx = self.general.fx;
        // (As `ShadedColors` steps.)
        self.general.fx = columns(fx)[3] + 1.0;
        self.triangle.shade(&self.row, fx, None, self.general.order)
    }
    #[inline(always)]
    fn pixels_four(&mut self) -> [u32; 4] {
        map4(self.colors_four(), pack_in_order)
    }
    #[inline(always)]
    fn gathers(&self) -> bool {
        self.general.gathers()
    }
    #[inline(always)]
    fn spot(&self) -> (f32, f32) {
        self.general.spot()
    }
    #[inline(always)]
    fn colors_at(&self, xs: [f32; 4], ys: [f32; 4], n: usize) -> [Vec4; 4] {
        // (One or two fragments: one by one, as `ShadedColors` has them (cheaper: 61.4 M
        // instructions a textured_mesh frame against 61.8 M with two in lanes).)
        if n <= 2 {
            return self.general.colors_at(xs, ys, n);
        }
        let t = self.triangle;
        t.shade(&t.bases(ys), 0.0, Some(&xs), self.general.order)
    }
}
