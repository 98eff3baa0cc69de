//! Drawing a NURBS curve: one GL_LINE_STRIP per interval between breakpoints (one Bézier
//! piece of each map), with the steps its sampling asks for.

use super::bspline::Spline;
use super::domain::axis;
use super::maps::MapType;
use super::output::NurbsSink;
use super::properties::{Properties, SamplingMatrices};
use super::surface::{culled, patch_maps};
use crate::gl::GL_LINE_STRIP;

pub fn draw_curve(
    maps: &[(MapType, Spline)],
    props: &Properties,
    m: &SamplingMatrices,
    sink: &mut dyn NurbsSink,
) {
    let Some((pos_type, position)) = maps.first() else {
        return;
    };
    let others: Vec<&Spline> = maps[1..].iter().map(|(_, s)| s).collect();
    let g = axis(0, position, &others, props, m);
    let mut cell = 0;
    for p in 0..g.breaks.len() - 1 {
        let first = cell;
        while cell < g.interval.len() && g.interval[cell] == p {
            cell += 1;
        }
        let patch = patch_maps(maps, 0.5 * (g.breaks[p] + g.breaks[p + 1]), 0.0);
        if props.culling && culled(&patch[0].piece, pos_type.rational(), m) {
            continue;
        }
        sink.patch(&patch);
        sink.begin(GL_LINE_STRIP);
        for &u in &g.lines[first..=cell] {
            sink.vertex([u, 0.0]);
        }
        sink.end();
    }
}
