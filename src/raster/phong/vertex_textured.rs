//! The commonest textured triangle's runs of four on the span path: coloured per vertex
//! (unlit, or lit per vertex), no fog, one texture unit alone — a course program's textured
//! quad or mesh. `FragmentShader::shade_four`'s operations for four fragments of one row in
//! the same order, with what a span keeps fixed (each plane's value on the row) computed once
//! per span and the four 1/q in one vector division: the same colours bit for bit
//! (tests/simd_switch.rs compares these runs with the one-at-a-time `shade`).

use glam::Vec4;

use super::{columns, AloneUnit, FragmentShader, OnRow, ShadedColors};
use crate::raster::fragment::{pack_in_order, SpanColors};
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
    /// of single fragments and of gathered tails.
    #[inline(always)]
    pub(super) fn on_row<'s, 'l>(
        &'s self,
        general: ShadedColors<'s, 'a, 'l>,
    ) -> VertexTexturedRow<'s, 'a, 'l> {
        let fy = general.fy;
        let q = OnRow::new(&self.q, fy);
        VertexTexturedRow {
            triangle: self,
            q: (q.base.x, q.dx.x),
            primary: OnRow::new(&self.primary, fy),
            secondary: OnRow::new(&self.secondary, fy),
            tex: OnRow::new(&self.alone.plane, fy).base.to_array(),
            general,
        }
    }
}

/// `VertexTextured` on one span's row: the planes' values there.
pub(super) struct VertexTexturedRow<'s, 'a, 'l> {
    triangle: &'s VertexTextured<'a>,
    /// q's value on the row and its change per column.
    q: (f32, f32),
    primary: OnRow,
    secondary: OnRow,
    /// (s, t, r, q) on the row (the texture plane's `OnRow` base).
    tex: [f32; 4],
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
        let c = self.shaded_four();
        // (As `ShadedColors` steps.)
        self.general.fx = columns(self.general.fx)[3] + 1.0;
        c
    }
    #[inline(always)]
    fn pixels_four(&mut self) -> [u32; 4] {
        self.colors_four().map(pack_in_order)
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
        self.general.colors_at(xs, ys, n)
    }
}

impl VertexTexturedRow<'_, '_, '_> {
    /// The colours of the four fragments from the current one (in memory order). (Out of
    /// line: one copy for every depth test and blend the span writer is compiled for.)
    #[inline(never)]
    fn shaded_four(&self) -> [Vec4; 4] {
        let t = self.triangle;
        let xs = columns(self.general.fx);
        let cols = Vec4::from_array(xs);
        // `untextured_on`'s q, 1/q and colours, lane by lane.
        let q = Vec4::splat(self.q.0) + Vec4::splat(self.q.1) * cols;
        let inv_q = if t.perspective {
            (Vec4::ONE / q).to_array()
        } else {
            [1.0; 4]
        };
        let mut primary = [Vec4::ZERO; 4];
        for k in 0..4 {
            primary[k] = self.primary.at(xs[k]) * inv_q[k];
        }
        // `AloneUnit::textured_four`'s coordinates on one row.
        let dx = t.alone.plane.dx.to_array();
        let coords: [Vec4; 4] =
            std::array::from_fn(|c| Vec4::splat(self.tex[c]) + Vec4::splat(dx[c]) * cols);
        let textured = t.alone.textured_at(coords, primary);
        let order = self.general.order;
        if t.no_secondary && Vec4::from_array(inv_q).is_finite() {
            return textured.map(|c| order.apply(c.clamp(Vec4::ZERO, Vec4::ONE)));
        }
        std::array::from_fn(|k| {
            let s = self.secondary.at(xs[k]) * inv_q[k];
            order.apply(sum_colors(textured[k], s))
        })
    }
}
