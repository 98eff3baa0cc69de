//! Primitive assembly (section 2.6.1): a glBegin mode and a vertex count → points, lines and
//! triangles, each with its provoking vertex (table 2.2) and, for triangles, which edges are
//! polygon boundary edges (drawn by GL_LINE / GL_POINT polygon modes).

use crate::state::enums::PrimitiveMode;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Primitive {
    Point(u32),
    /// Segment a→b; flat shading takes the colour of b (table 2.2: vertex i+1 / 2i).
    Line {
        a: u32,
        b: u32,
    },
    /// Triangle in the order that gives its winding; `edges[k]` says whether edge
    /// v[k]→v[(k+1)%3] is a boundary edge before edge flags are applied.
    Triangle {
        v: [u32; 3],
        provoking: u32,
        edges: [bool; 3],
    },
}

/// How GL_QUADS become triangles; the spec leaves it open, and it shows in smooth colours.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QuadSplit {
    /// (0,1,2)(0,2,3): what Mesa's llvmpipe does when both faces are filled.
    FanFromFirst,
    /// (0,1,3)(1,2,3): what Mesa does (llvmpipe and softpipe) once a polygon mode other than
    /// GL_FILL sends primitives through its draw module; softgl follows so images match.
    PairOnLast,
}

/// Calls `emit` for each primitive that `count` vertices of `mode` describe; an incomplete
/// trailing primitive is dropped (section 2.6.1). `edge_flags[i]` is vertex i's edge flag,
/// honoured for independent triangles, quads and polygons only, as the spec says.
pub fn assemble(
    mode: PrimitiveMode,
    count: usize,
    edge_flags: &[bool],
    split: QuadSplit,
    emit: impl FnMut(Primitive),
) {
    let flag = |i: u32| edge_flags.get(i as usize).copied().unwrap_or(true);
    assemble_by(mode, count, flag, split, emit);
}

/// `assemble` of an indexed vertex sequence: vertex k of the sequence is `elements[k]`
/// (and has that vertex's edge flag); the primitives name the elements.
pub fn assemble_indexed(
    mode: PrimitiveMode,
    elements: &[u32],
    edge_flags: &[bool],
    split: QuadSplit,
    mut emit: impl FnMut(Primitive),
) {
    let at = |k: u32| elements[k as usize];
    let flag = |k: u32| edge_flags.get(at(k) as usize).copied().unwrap_or(true);
    assemble_by(mode, elements.len(), flag, split, |p| emit(p.map(at)));
}

impl Primitive {
    /// The same primitive with every vertex index passed through `f`.
    #[inline(always)]
    pub fn map(self, f: impl Fn(u32) -> u32) -> Primitive {
        match self {
            Primitive::Point(i) => Primitive::Point(f(i)),
            Primitive::Line { a, b } => Primitive::Line { a: f(a), b: f(b) },
            Primitive::Triangle {
                v,
                provoking,
                edges,
            } => Primitive::Triangle {
                v: [f(v[0]), f(v[1]), f(v[2])],
                provoking: f(provoking),
                edges,
            },
        }
    }
}

/// `assemble` with vertex k's edge flag given by `flag(k)`.
#[inline(always)]
fn assemble_by(
    mode: PrimitiveMode,
    count: usize,
    flag: impl Fn(u32) -> bool,
    split: QuadSplit,
    mut emit: impl FnMut(Primitive),
) {
    let n = count as u32;
    match mode {
        PrimitiveMode::Points => (0..n).for_each(|i| emit(Primitive::Point(i))),
        PrimitiveMode::Lines => {
            for i in (0..n.saturating_sub(1)).step_by(2) {
                emit(Primitive::Line { a: i, b: i + 1 });
            }
        }
        PrimitiveMode::LineStrip | PrimitiveMode::LineLoop => {
            if n < 2 {
                return;
            }
            for i in 0..n - 1 {
                emit(Primitive::Line { a: i, b: i + 1 });
            }
            if mode == PrimitiveMode::LineLoop {
                emit(Primitive::Line { a: n - 1, b: 0 });
            }
        }
        PrimitiveMode::Triangles => {
            for i in (0..n.saturating_sub(2)).step_by(3) {
                let v = [i, i + 1, i + 2];
                emit(Primitive::Triangle {
                    v,
                    provoking: i + 2,
                    edges: v.map(&flag),
                });
            }
        }
        PrimitiveMode::TriangleStrip => {
            for i in 0..n.saturating_sub(2) {
                // Odd triangles swap their first two vertices so every triangle of the strip
                // has the winding of the first.
                let v = if i % 2 == 0 {
                    [i, i + 1, i + 2]
                } else {
                    [i + 1, i, i + 2]
                };
                emit(Primitive::Triangle {
                    v,
                    provoking: i + 2,
                    edges: [true; 3],
                });
            }
        }
        PrimitiveMode::TriangleFan => {
            for i in 0..n.saturating_sub(2) {
                let v = [0, i + 1, i + 2];
                emit(Primitive::Triangle {
                    v,
                    provoking: i + 2,
                    edges: [true; 3],
                });
            }
        }
        PrimitiveMode::Quads => {
            for q in (0..n / 4 * 4).step_by(4) {
                quad([q, q + 1, q + 2, q + 3], q + 3, split, &flag, &mut emit);
            }
        }
        PrimitiveMode::QuadStrip => {
            let quads = if n >= 4 { (n - 2) / 2 } else { 0 };
            for i in (0..quads).map(|k| 2 * k) {
                // Quad i of a strip is vertices 2i, 2i+1, 2i+3, 2i+2 in polygon order;
                // its provoking vertex is 2i+3 (table 2.2: 2i+4, counting from one).
                // Strips ignore edge flags: every edge is a boundary edge.
                quad(
                    [i, i + 1, i + 3, i + 2],
                    i + 3,
                    QuadSplit::FanFromFirst,
                    &|_| true,
                    &mut emit,
                );
            }
        }
        PrimitiveMode::Polygon => {
            if n < 3 {
                return;
            }
            // A fan from vertex 0; only the polygon's own edges are boundary edges.
            for i in 1..n - 1 {
                let v = [0, i, i + 1];
                let edges = [i == 1 && flag(0), flag(i), i + 1 == n - 1 && flag(i + 1)];
                emit(Primitive::Triangle {
                    v,
                    provoking: 0,
                    edges,
                });
            }
        }
    }
}

/// A quad (in polygon order) as two triangles, split as `split` says.
fn quad(
    q: [u32; 4],
    provoking: u32,
    split: QuadSplit,
    flag: &dyn Fn(u32) -> bool,
    emit: &mut impl FnMut(Primitive),
) {
    let [a, b, c, d] = q;
    match split {
        QuadSplit::FanFromFirst => {
            emit(Primitive::Triangle {
                v: [a, b, c],
                provoking,
                edges: [flag(a), flag(b), false],
            });
            emit(Primitive::Triangle {
                v: [a, c, d],
                provoking,
                edges: [false, flag(c), flag(d)],
            });
        }
        QuadSplit::PairOnLast => {
            emit(Primitive::Triangle {
                v: [a, b, d],
                provoking,
                edges: [flag(a), false, flag(d)],
            });
            emit(Primitive::Triangle {
                v: [b, c, d],
                provoking,
                edges: [flag(b), flag(c), false],
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn collect(mode: PrimitiveMode, n: usize) -> Vec<Primitive> {
        let mut out = Vec::new();
        assemble(mode, n, &[], QuadSplit::FanFromFirst, |p| out.push(p));
        out
    }

    #[test]
    fn incomplete_primitives_are_dropped() {
        assert_eq!(collect(PrimitiveMode::Triangles, 4).len(), 1);
        assert_eq!(collect(PrimitiveMode::Quads, 6).len(), 2);
        assert_eq!(collect(PrimitiveMode::Lines, 3).len(), 1);
        assert_eq!(collect(PrimitiveMode::QuadStrip, 5).len(), 2);
        assert_eq!(collect(PrimitiveMode::QuadStrip, 3).len(), 0);
        assert_eq!(collect(PrimitiveMode::Polygon, 2).len(), 0);
        assert_eq!(collect(PrimitiveMode::LineLoop, 1).len(), 0);
        assert_eq!(collect(PrimitiveMode::TriangleStrip, 2).len(), 0);
    }

    #[test]
    fn provoking_vertices_follow_table_2_2() {
        let strip = collect(PrimitiveMode::TriangleStrip, 4);
        assert_eq!(
            strip[1],
            Primitive::Triangle {
                v: [2, 1, 3],
                provoking: 3,
                edges: [true; 3]
            }
        );
        let poly = collect(PrimitiveMode::Polygon, 5);
        assert!(poly
            .iter()
            .all(|p| matches!(p, Primitive::Triangle { provoking: 0, .. })));
        let qs = collect(PrimitiveMode::QuadStrip, 4);
        assert!(matches!(
            qs[0],
            Primitive::Triangle {
                v: [0, 1, 3],
                provoking: 3,
                ..
            }
        ));
        let lp = collect(PrimitiveMode::LineLoop, 3);
        assert_eq!(lp[2], Primitive::Line { a: 2, b: 0 });
    }

    #[test]
    fn an_indexed_sequence_assembles_as_its_expansion() {
        let elements = [3, 0, 1, 1, 0, 2, 2, 3, 0];
        let flags = [true, false, true, false];
        let expanded: Vec<bool> = elements.iter().map(|&e| flags[e as usize]).collect();
        for mode in [
            PrimitiveMode::Triangles,
            PrimitiveMode::Polygon,
            PrimitiveMode::Quads,
        ] {
            let (mut a, mut b) = (Vec::new(), Vec::new());
            assemble_indexed(mode, &elements, &flags, QuadSplit::PairOnLast, |p| {
                a.push(p)
            });
            assemble(mode, 9, &expanded, QuadSplit::PairOnLast, |p| {
                b.push(p.map(|k| elements[k as usize]))
            });
            assert_eq!(a, b);
            assert!(!a.is_empty());
        }
    }

    #[test]
    fn polygon_interior_edges_are_not_boundary() {
        let poly = collect(PrimitiveMode::Polygon, 4);
        let Primitive::Triangle { edges: e0, .. } = poly[0] else {
            panic!()
        };
        let Primitive::Triangle { edges: e1, .. } = poly[1] else {
            panic!()
        };
        assert_eq!(e0, [true, true, false]);
        assert_eq!(e1, [false, true, true]);
    }
}
