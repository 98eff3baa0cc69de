//! Drawing a NURBS surface: its domain cut into the sampling grid's cells, each cell kept
//! whole, dropped, or — where a trimming loop crosses it — cut to the trimmed region by
//! the GLU tessellator (the loops clipped to the cell, inside = positive winding); the
//! pieces sent patch by patch (one Bézier piece of each map) in the display mode.

use super::bspline::{Piece, Spline};
use super::domain::{axis, Axis};
use super::maps::MapType;
use super::output::{NurbsSink, PatchMap};
use super::properties::{DisplayMode, Properties, SamplingMatrices};
use super::trim::{clip_to_rect, domain_loop, polyline, winding, TrimCurve, Uv};
use crate::gl::*;
use crate::glu::tess::{PolygonJob, TessProperties, TessSink, TessVertex, WindingRule};

/// A surface ready to draw: its maps (position first) and trimming loops.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SurfaceJob {
    pub maps: Vec<(MapType, Spline)>,
    pub trims: Vec<Vec<TrimCurve>>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Cell {
    Empty,
    Full,
    Cut,
}

/// The maps' pieces over the patch holding (u, v).
pub fn patch_maps(maps: &[(MapType, Spline)], u: f64, v: f64) -> Vec<PatchMap> {
    maps.iter()
        .map(|(map, s)| PatchMap {
            map: *map,
            piece: s.piece_at(u, v),
        })
        .collect()
}

/// Whether every control point of a position piece lies outside one clip plane.
pub fn culled(piece: &Piece, rational: bool, m: &SamplingMatrices) -> bool {
    let n = piece.orders[0] * piece.orders[1];
    let clip: Vec<[f64; 4]> = (0..n)
        .map(|k| {
            let mut p = piece.point(k / piece.orders[1], k % piece.orders[1]);
            if !rational {
                p[3] = 1.0;
            }
            m.clip(p)
        })
        .collect();
    (0..3).any(|c| clip.iter().all(|p| p[c] > p[3]) || clip.iter().all(|p| p[c] < -p[3]))
}

/// Triangles of one cut cell, in parameter space.
struct CellSink {
    points: Vec<Uv>,
    out: Vec<usize>,
}

impl TessSink for CellSink {
    fn begin(&mut self, _mode: u32) {}
    fn vertex(&mut self, data: usize) {
        self.out.push(data);
    }
    fn end(&mut self) {}
    fn edge_flag(&mut self, _boundary: bool) {}
    fn error(&mut self, _code: u32) {}
    fn wants_edge_flags(&self) -> bool {
        // Plain GL_TRIANGLES, never fans or strips.
        true
    }
    fn combine(&mut self, c: [f64; 3], _d: [usize; 4], _w: [f32; 4]) -> Option<usize> {
        self.points.push([c[0], c[1]]);
        Some(self.points.len() - 1)
    }
}

fn cut_cell(loops: &[Vec<Uv>], rect: [[f64; 2]; 2]) -> Vec<[Uv; 3]> {
    let mut sink = CellSink {
        points: Vec::new(),
        out: Vec::new(),
    };
    let mut contours = Vec::new();
    for l in loops {
        let clipped = clip_to_rect(l, rect);
        if clipped.len() < 3 {
            continue;
        }
        let contour = clipped
            .iter()
            .map(|p| {
                sink.points.push(*p);
                TessVertex {
                    coords: [p[0], p[1], 0.0],
                    data: sink.points.len() - 1,
                }
            })
            .collect();
        contours.push(contour);
    }
    let job = PolygonJob {
        properties: TessProperties {
            winding: WindingRule::Positive,
            normal: [0.0, 0.0, 1.0],
            ..TessProperties::default()
        },
        contours,
    };
    job.run(&mut sink);
    sink.out
        .chunks_exact(3)
        .map(|t| [sink.points[t[0]], sink.points[t[1]], sink.points[t[2]]])
        .collect()
}

pub fn draw_surface(
    job: &SurfaceJob,
    props: &Properties,
    m: &SamplingMatrices,
    sink: &mut dyn NurbsSink,
) {
    let Some((pos_type, position)) = job.maps.first() else {
        return;
    };
    let others: Vec<&Spline> = job.maps[1..].iter().map(|(_, s)| s).collect();
    let gu = axis(0, position, &others, props, m);
    let gv = axis(1, position, &others, props, m);
    let domain = [
        [gu.lines[0], *gu.lines.last().unwrap_or(&0.0)],
        [gv.lines[0], *gv.lines.last().unwrap_or(&0.0)],
    ];
    let scale = (domain[0][1] - domain[0][0]).max(domain[1][1] - domain[1][0]);
    let h = 0.5 * gu.min_step().min(gv.min_step());
    let mut loops = Vec::new();
    for curves in &job.trims {
        match polyline(curves, scale, h) {
            Ok(p) => loops.push(p),
            Err(e) => {
                sink.error(e.code());
                return;
            }
        }
    }
    let trimmed = !loops.is_empty();
    let (nu, nv) = (gu.lines.len() - 1, gv.lines.len() - 1);
    let mut cells = vec![Cell::Full; nu * nv];
    if trimmed {
        let mut cut = vec![false; nu * nv];
        for l in &loops {
            for i in 0..l.len() {
                let (a, b) = (l[i], l[(i + 1) % l.len()]);
                for cu in gu.cells_meeting(a[0].min(b[0]), a[0].max(b[0])) {
                    for cv in gv.cells_meeting(a[1].min(b[1]), a[1].max(b[1])) {
                        cut[cv * nu + cu] = true;
                    }
                }
            }
        }
        for cv in 0..nv {
            for cu in 0..nu {
                let k = cv * nu + cu;
                let centre = [
                    0.5 * (gu.lines[cu] + gu.lines[cu + 1]),
                    0.5 * (gv.lines[cv] + gv.lines[cv + 1]),
                ];
                cells[k] = if cut[k] {
                    Cell::Cut
                } else if winding(&loops, centre) > 0 {
                    Cell::Full
                } else {
                    Cell::Empty
                };
            }
        }
    }
    let outline_loops = if trimmed {
        loops.clone()
    } else {
        vec![domain_loop(domain)]
    };
    for pv in 0..gv.breaks.len() - 1 {
        for pu in 0..gu.breaks.len() - 1 {
            let centre = [
                0.5 * (gu.breaks[pu] + gu.breaks[pu + 1]),
                0.5 * (gv.breaks[pv] + gv.breaks[pv + 1]),
            ];
            let maps = patch_maps(&job.maps, centre[0], centre[1]);
            if props.culling && culled(&maps[0].piece, pos_type.rational(), m) {
                continue;
            }
            let patch = Patch {
                gu: &gu,
                gv: &gv,
                pu,
                pv,
                cells: &cells,
                loops: &loops,
            };
            if props.display == DisplayMode::OutlinePatch {
                patch.outline(&outline_loops, &maps, sink);
            } else {
                patch.draw(props.display, &maps, sink);
            }
        }
    }
}

/// The cells of one patch (interval pu along u, pv along v).
struct Patch<'a> {
    gu: &'a Axis,
    gv: &'a Axis,
    pu: usize,
    pv: usize,
    cells: &'a [Cell],
    loops: &'a [Vec<Uv>],
}

impl Patch<'_> {
    fn columns(&self) -> Vec<usize> {
        (0..self.gu.interval.len())
            .filter(|&c| self.gu.interval[c] == self.pu)
            .collect()
    }
    fn rows(&self) -> Vec<usize> {
        (0..self.gv.interval.len())
            .filter(|&c| self.gv.interval[c] == self.pv)
            .collect()
    }

    fn draw(&self, mode: DisplayMode, maps: &[PatchMap], sink: &mut dyn NurbsSink) {
        let (cols, rows) = (self.columns(), self.rows());
        let nu = self.gu.interval.len();
        let (u, v) = (&self.gu.lines, &self.gv.lines);
        let mut announced = false;
        let mut announce = |sink: &mut dyn NurbsSink| {
            if !announced {
                sink.patch(maps);
                announced = true;
            }
        };
        let mut triangles = Vec::new();
        for &r in &rows {
            let mut c = 0;
            while c < cols.len() {
                let cell = self.cells[r * nu + cols[c]];
                if cell == Cell::Cut {
                    let rect = [[u[cols[c]], u[cols[c] + 1]], [v[r], v[r + 1]]];
                    triangles.extend(cut_cell(self.loops, rect));
                }
                if cell != Cell::Full {
                    c += 1;
                    continue;
                }
                // A run of whole cells along u.
                let start = c;
                while c < cols.len() && self.cells[r * nu + cols[c]] == Cell::Full {
                    c += 1;
                }
                announce(sink);
                if mode == DisplayMode::Fill {
                    sink.begin(GL_TRIANGLE_STRIP);
                    for &col in &cols[start..c] {
                        sink.vertex([u[col], v[r + 1]]);
                        sink.vertex([u[col], v[r]]);
                    }
                    let end = cols[c - 1] + 1;
                    sink.vertex([u[end], v[r + 1]]);
                    sink.vertex([u[end], v[r]]);
                    sink.end();
                } else {
                    for &col in &cols[start..c] {
                        sink.begin(GL_LINE_LOOP);
                        for p in [[col, r], [col + 1, r], [col + 1, r + 1], [col, r + 1]] {
                            sink.vertex([u[p[0]], v[p[1]]]);
                        }
                        sink.end();
                    }
                }
            }
        }
        if triangles.is_empty() {
            return;
        }
        announce(sink);
        if mode == DisplayMode::Fill {
            sink.begin(GL_TRIANGLES);
            for t in &triangles {
                t.iter().for_each(|&p| sink.vertex(p));
            }
            sink.end();
        } else {
            for t in &triangles {
                sink.begin(GL_LINE_LOOP);
                t.iter().for_each(|&p| sink.vertex(p));
                sink.end();
            }
        }
    }

    /// GLU_OUTLINE_PATCH: the parts of the region's loops inside this patch.
    fn outline(&self, loops: &[Vec<Uv>], maps: &[PatchMap], sink: &mut dyn NurbsSink) {
        let rect = [
            [self.gu.breaks[self.pu], self.gu.breaks[self.pu + 1]],
            [self.gv.breaks[self.pv], self.gv.breaks[self.pv + 1]],
        ];
        let inside = |p: Uv| {
            p[0] >= rect[0][0] && p[0] <= rect[0][1] && p[1] >= rect[1][0] && p[1] <= rect[1][1]
        };
        let mut strips: Vec<Vec<Uv>> = Vec::new();
        for l in loops {
            let mut current: Vec<Uv> = Vec::new();
            for i in 0..l.len() {
                let (a, b) = (l[i], l[(i + 1) % l.len()]);
                // The segment's part inside the patch rectangle (Liang–Barsky).
                match clip_segment(a, b, rect) {
                    Some((p, q)) => {
                        if current.last() != Some(&p) {
                            if current.len() > 1 {
                                strips.push(std::mem::take(&mut current));
                            }
                            current = vec![p];
                        }
                        current.push(q);
                        if !inside(b) {
                            strips.push(std::mem::take(&mut current));
                        }
                    }
                    None => {
                        if current.len() > 1 {
                            strips.push(std::mem::take(&mut current));
                        }
                        current.clear();
                    }
                }
            }
            if current.len() > 1 {
                strips.push(current);
            }
        }
        strips.retain(|s| s.len() > 1);
        if strips.is_empty() {
            return;
        }
        sink.patch(maps);
        for s in strips {
            sink.begin(GL_LINE_STRIP);
            s.into_iter().for_each(|p| sink.vertex(p));
            sink.end();
        }
    }
}

fn clip_segment(a: Uv, b: Uv, rect: [[f64; 2]; 2]) -> Option<(Uv, Uv)> {
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for axis in 0..2 {
        let d = b[axis] - a[axis];
        for (bound, sign) in [(rect[axis][0], -1.0), (rect[axis][1], 1.0)] {
            // sign · (a + t d − bound) ≤ 0
            let p = sign * d;
            let q = sign * (bound - a[axis]);
            if p == 0.0 {
                if q < 0.0 {
                    return None;
                }
            } else {
                let t = q / p;
                if p < 0.0 {
                    t0 = t0.max(t);
                } else {
                    t1 = t1.min(t);
                }
            }
        }
    }
    if t0 > t1 || (t0 == t1 && a != b) {
        return None;
    }
    let at = |t: f64| [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];
    Some((at(t0), at(t1)))
}
