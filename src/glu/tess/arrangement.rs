//! From contours to a planar graph: the projection onto the polygon's plane, the cutting of
//! edges at crossings and at vertices lying on them, the joining of separate pieces by
//! bridge edges, the faces of the graph, and winding numbers.

use std::collections::HashMap;

use super::{TessSink, TessVertex};
use crate::gl::GLU_TESS_NEED_COMBINE_CALLBACK;

pub type P2 = [f64; 2];

/// Twice the signed area of (a, b, c): positive when counter-clockwise.
pub fn orient(a: P2, b: P2, c: P2) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// A vertex of the graph: where it lies in the plane, in space, and its data.
#[derive(Clone, Copy, Debug)]
pub struct Node {
    pub p: P2,
    pub coords: [f64; 3],
    pub data: usize,
}

/// The polygon's normal: gluTessNormal's, or Newell's sum of the contours' area vectors
/// (so the polygon as a whole winds counter-clockwise about it). None when degenerate.
pub fn normal(given: [f64; 3], contours: &[Vec<TessVertex>]) -> Option<[f64; 3]> {
    if given != [0.0; 3] && given.iter().all(|c| c.is_finite()) {
        return Some(given);
    }
    let mut n = [0.0; 3];
    for c in contours {
        for (i, a) in c.iter().enumerate() {
            let b = c[(i + 1) % c.len()];
            let (a, b) = (a.coords, b.coords);
            n[0] += (a[1] - b[1]) * (a[2] + b[2]);
            n[1] += (a[2] - b[2]) * (a[0] + b[0]);
            n[2] += (a[0] - b[0]) * (a[1] + b[1]);
        }
    }
    (n.iter().any(|&c| c != 0.0) && n.iter().all(|c| c.is_finite())).then_some(n)
}

/// Projects onto the coordinate plane most nearly perpendicular to `n` (exact for the
/// common flat input), keeping counter-clockwise about `n` counter-clockwise.
pub fn project(n: [f64; 3], c: [f64; 3]) -> P2 {
    let axis = (0..3)
        .max_by(|&a, &b| n[a].abs().total_cmp(&n[b].abs()))
        .unwrap_or(2);
    let (s, t) = ((axis + 1) % 3, (axis + 2) % 3);
    let sign = if n[axis] < 0.0 { -1.0 } else { 1.0 };
    [c[s], sign * c[t]]
}

/// The planar graph of a polygon.
#[derive(Debug, Default)]
pub struct Graph {
    pub nodes: Vec<Node>,
    /// The contour edges after cutting, directed as given: they carry the winding.
    pub directed: Vec<(usize, usize)>,
    /// Every edge once (contour pieces and bridges), as node pairs.
    pub edges: Vec<(usize, usize)>,
}

/// Why a polygon could not be cut into a graph.
#[derive(Debug, PartialEq, Eq)]
pub struct NeedCombine;

impl Graph {
    /// Builds the graph of `contours` projected with normal `n`: coincident vertices merged
    /// (the first one's data is kept), crossings cut through new vertices from `combine`.
    pub fn build(
        n: [f64; 3],
        contours: &[Vec<TessVertex>],
        sink: &mut dyn TessSink,
    ) -> Result<Graph, NeedCombine> {
        let mut g = Graph::default();
        let mut at: HashMap<(u64, u64), usize> = HashMap::new();
        let mut segments = Vec::new();
        for contour in contours {
            let ids: Vec<usize> = contour
                .iter()
                .map(|v| g.node_at(&mut at, project(n, v.coords), v.coords, v.data))
                .collect();
            for (i, &a) in ids.iter().enumerate() {
                let b = ids[(i + 1) % ids.len()];
                if a != b {
                    segments.push((a, b));
                }
            }
        }
        // Cut points of each segment, by parameter along it.
        let mut cuts: Vec<Vec<(f64, usize)>> = vec![Vec::new(); segments.len()];
        for i in 0..segments.len() {
            for j in i + 1..segments.len() {
                let Some((s, t, p)) = g.crossing(segments[i], segments[j]) else {
                    continue;
                };
                let (a, b) = segments[i];
                let (c, d) = segments[j];
                let id = match at.get(&key(p)) {
                    Some(&id) => id,
                    None => {
                        let mix = |u: [f64; 3], v: [f64; 3], t: f64| -> [f64; 3] {
                            std::array::from_fn(|k| u[k] + (v[k] - u[k]) * t)
                        };
                        let (na, nb, nc, nd) = (g.nodes[a], g.nodes[b], g.nodes[c], g.nodes[d]);
                        let on_ab = mix(na.coords, nb.coords, s);
                        let on_cd = mix(nc.coords, nd.coords, t);
                        let coords = std::array::from_fn(|k| 0.5 * (on_ab[k] + on_cd[k]));
                        let weights = [
                            (0.5 * (1.0 - s)) as f32,
                            (0.5 * s) as f32,
                            (0.5 * (1.0 - t)) as f32,
                            (0.5 * t) as f32,
                        ];
                        let data = [na.data, nb.data, nc.data, nd.data];
                        let Some(out) = sink.combine(coords, data, weights) else {
                            sink.error(GLU_TESS_NEED_COMBINE_CALLBACK);
                            return Err(NeedCombine);
                        };
                        g.node_at(&mut at, p, coords, out)
                    }
                };
                cuts[i].push((s, id));
                cuts[j].push((t, id));
            }
        }
        // Vertices lying inside another segment (touching contours, overlapping edges).
        for (k, &(a, b)) in segments.iter().enumerate() {
            let (pa, pb) = (g.nodes[a].p, g.nodes[b].p);
            let d = [pb[0] - pa[0], pb[1] - pa[1]];
            let len2 = d[0] * d[0] + d[1] * d[1];
            for (id, node) in g.nodes.iter().enumerate() {
                if id == a || id == b || orient(pa, pb, node.p) != 0.0 {
                    continue;
                }
                let t = ((node.p[0] - pa[0]) * d[0] + (node.p[1] - pa[1]) * d[1]) / len2;
                if t > 0.0 && t < 1.0 {
                    cuts[k].push((t, id));
                }
            }
        }
        let mut seen = std::collections::HashSet::new();
        for (k, &(a, b)) in segments.iter().enumerate() {
            let mut points = std::mem::take(&mut cuts[k]);
            points.sort_by(|x, y| x.0.total_cmp(&y.0));
            let mut chain = vec![a];
            chain.extend(points.into_iter().map(|(_, id)| id));
            chain.push(b);
            chain.dedup();
            for w in chain.windows(2) {
                if w[0] == w[1] {
                    continue;
                }
                g.directed.push((w[0], w[1]));
                if seen.insert((w[0].min(w[1]), w[0].max(w[1]))) {
                    g.edges.push((w[0], w[1]));
                }
            }
        }
        g.connect();
        Ok(g)
    }

    fn node_at(
        &mut self,
        at: &mut HashMap<(u64, u64), usize>,
        p: P2,
        coords: [f64; 3],
        data: usize,
    ) -> usize {
        *at.entry(key(p)).or_insert_with(|| {
            self.nodes.push(Node { p, coords, data });
            self.nodes.len() - 1
        })
    }

    /// Where two segments cross inside both (not at an end of either): the parameters
    /// along each and the point.
    fn crossing(&self, (a, b): (usize, usize), (c, d): (usize, usize)) -> Option<(f64, f64, P2)> {
        if a == c || a == d || b == c || b == d {
            return None;
        }
        let (pa, pb, pc, pd) = (
            self.nodes[a].p,
            self.nodes[b].p,
            self.nodes[c].p,
            self.nodes[d].p,
        );
        let (o1, o2) = (orient(pa, pb, pc), orient(pa, pb, pd));
        let (o3, o4) = (orient(pc, pd, pa), orient(pc, pd, pb));
        if !(o1 * o2 < 0.0 && o3 * o4 < 0.0) {
            return None;
        }
        let s = o3 / (o3 - o4);
        let t = o1 / (o1 - o2);
        let p = [pa[0] + (pb[0] - pa[0]) * s, pa[1] + (pb[1] - pa[1]) * s];
        Some((s, t, p))
    }

    /// Whether the open segment p–q meets an edge or a node other than p and q.
    fn blocked(&self, p: usize, q: usize) -> bool {
        let (pp, pq) = (self.nodes[p].p, self.nodes[q].p);
        for (id, n) in self.nodes.iter().enumerate() {
            if id != p && id != q && on_segment(pp, pq, n.p) {
                return true;
            }
        }
        self.edges.iter().any(|&(a, b)| {
            if a == p || a == q || b == p || b == q {
                return false;
            }
            let (pa, pb) = (self.nodes[a].p, self.nodes[b].p);
            orient(pp, pq, pa) * orient(pp, pq, pb) < 0.0
                && orient(pa, pb, pp) * orient(pa, pb, pq) < 0.0
        })
    }

    /// Joins separate pieces (a hole inside an outline, say) with bridge edges that cross
    /// nothing, so every face is bounded by one closed walk.
    fn connect(&mut self) {
        loop {
            let comp = self.components();
            let used: Vec<usize> = (0..self.nodes.len())
                .filter(|&i| self.degree_positive(i))
                .collect();
            let first = match used.first() {
                Some(&i) => comp[i],
                None => return,
            };
            let Some(&lone) = used.iter().find(|&&i| comp[i] != first) else {
                return;
            };
            let target = comp[lone];
            let mut own: Vec<usize> = used
                .iter()
                .copied()
                .filter(|&i| comp[i] == target)
                .collect();
            own.sort_by(|&a, &b| self.nodes[a].p[0].total_cmp(&self.nodes[b].p[0]));
            let mut bridge = None;
            'search: for &p in &own {
                let mut others: Vec<usize> = used
                    .iter()
                    .copied()
                    .filter(|&i| comp[i] != target)
                    .collect();
                let pp = self.nodes[p].p;
                others.sort_by(|&a, &b| {
                    dist2(pp, self.nodes[a].p).total_cmp(&dist2(pp, self.nodes[b].p))
                });
                for q in others {
                    if !self.blocked(p, q) {
                        bridge = Some((p, q));
                        break 'search;
                    }
                }
            }
            match bridge {
                Some(e) => self.edges.push(e),
                None => return,
            }
        }
    }

    fn degree_positive(&self, i: usize) -> bool {
        self.edges.iter().any(|&(a, b)| a == i || b == i)
    }

    /// The connected component of each node (by union–find over the edges).
    fn components(&self) -> Vec<usize> {
        let mut parent: Vec<usize> = (0..self.nodes.len()).collect();
        fn root(parent: &mut [usize], mut i: usize) -> usize {
            while parent[i] != i {
                parent[i] = parent[parent[i]];
                i = parent[i];
            }
            i
        }
        for &(a, b) in &self.edges {
            let (ra, rb) = (root(&mut parent, a), root(&mut parent, b));
            parent[ra] = rb;
        }
        (0..self.nodes.len())
            .map(|i| root(&mut parent, i))
            .collect()
    }

    /// The winding number of the contours about point `p` (not on an edge).
    pub fn winding(&self, p: P2) -> i64 {
        let mut w = 0;
        for &(a, b) in &self.directed {
            let (pa, pb) = (self.nodes[a].p, self.nodes[b].p);
            if pa[1] <= p[1] {
                if pb[1] > p[1] && orient(pa, pb, p) > 0.0 {
                    w += 1;
                }
            } else if pb[1] <= p[1] && orient(pa, pb, p) < 0.0 {
                w -= 1;
            }
        }
        w
    }
}

fn key(p: P2) -> (u64, u64) {
    // +0.0 and −0.0 are one place.
    ((p[0] + 0.0).to_bits(), (p[1] + 0.0).to_bits())
}

fn dist2(a: P2, b: P2) -> f64 {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)
}

/// Whether `x` lies on the closed segment a–b.
fn on_segment(a: P2, b: P2, x: P2) -> bool {
    orient(a, b, x) == 0.0
        && x[0] >= a[0].min(b[0])
        && x[0] <= a[0].max(b[0])
        && x[1] >= a[1].min(b[1])
        && x[1] <= a[1].max(b[1])
}

/// The half-edge structure of a connected graph: edge e is half-edges 2e (a→b) and
/// 2e+1 (b→a); `next` walks each face with the face on its left.
#[derive(Debug)]
pub struct HalfEdges {
    pub origin: Vec<usize>,
    pub next: Vec<usize>,
}

impl HalfEdges {
    pub fn new(g: &Graph) -> Self {
        let mut origin = Vec::with_capacity(2 * g.edges.len());
        for &(a, b) in &g.edges {
            origin.push(a);
            origin.push(b);
        }
        let dest = |h: usize| origin[h ^ 1];
        let mut around: Vec<Vec<usize>> = vec![Vec::new(); g.nodes.len()];
        for (h, &o) in origin.iter().enumerate() {
            around[o].push(h);
        }
        let angle = |h: usize| {
            let (p, q) = (g.nodes[origin[h]].p, g.nodes[dest(h)].p);
            (q[1] - p[1]).atan2(q[0] - p[0])
        };
        let mut position = vec![0; origin.len()];
        for list in &mut around {
            list.sort_by(|&a, &b| angle(a).total_cmp(&angle(b)));
            for (k, &h) in list.iter().enumerate() {
                position[h] = k;
            }
        }
        // After arriving at v along h, leave by the edge just clockwise of the way back.
        let next = (0..origin.len())
            .map(|h| {
                let back = h ^ 1;
                let list = &around[origin[back]];
                list[(position[back] + list.len() - 1) % list.len()]
            })
            .collect();
        HalfEdges { origin, next }
    }

    /// Every face as its cycle of half-edges.
    pub fn faces(&self) -> Vec<Vec<usize>> {
        let mut seen = vec![false; self.origin.len()];
        let mut faces = Vec::new();
        for start in 0..self.origin.len() {
            if seen[start] {
                continue;
            }
            let mut cycle = Vec::new();
            let mut h = start;
            while !seen[h] {
                seen[h] = true;
                cycle.push(h);
                h = self.next[h];
            }
            faces.push(cycle);
        }
        faces
    }
}
