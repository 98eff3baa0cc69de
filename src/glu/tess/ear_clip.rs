//! Triangulating one face of the graph by ear clipping: a corner whose triangle with its
//! neighbours turns counter-clockwise and holds no other corner is cut off, until three
//! corners are left. Faces may touch themselves (a bridge is walked both ways), so
//! corners at the same place as the candidate's own do not block it.

use super::arrangement::{orient, P2};

/// A corner of a face: the graph node, where it lies, and the half-edge from it to the next
/// corner (None once that side is a diagonal the clipping made).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Corner {
    pub node: usize,
    pub p: P2,
    pub edge: Option<usize>,
}

/// Whether `x` lies in the closed counter-clockwise triangle (a, b, c).
fn in_triangle(a: P2, b: P2, c: P2, x: P2) -> bool {
    orient(a, b, x) >= 0.0 && orient(b, c, x) >= 0.0 && orient(c, a, x) >= 0.0
}

/// The triangles of the counter-clockwise face `corners`, each counter-clockwise, each
/// corner carrying the side that starts at it.
pub fn triangulate(mut v: Vec<Corner>) -> Vec<[Corner; 3]> {
    let mut out = Vec::with_capacity(v.len().saturating_sub(2));
    let mut i = 0;
    let mut misses = 0;
    while v.len() > 3 {
        let n = v.len();
        i %= n;
        let (ia, ic) = ((i + n - 1) % n, (i + 1) % n);
        let (a, b, c) = (v[ia], v[i], v[ic]);
        if is_ear(&v, ia, i, ic) {
            out.push([a, b, Corner { edge: None, ..c }]);
            v[ia].edge = None;
            v.remove(i);
            misses = 0;
            continue;
        }
        misses += 1;
        i += 1;
        if misses < n {
            continue;
        }
        // No proper ear: the rest is degenerate. Drop a flat corner (no area is lost), or
        // else cut the most convex corner anyway.
        misses = 0;
        let flat = (0..n).find(|&k| orient(v[(k + n - 1) % n].p, v[k].p, v[(k + 1) % n].p) == 0.0);
        if let Some(k) = flat {
            let prev = (k + n - 1) % n;
            v[prev].edge = v[prev].edge.or(v[k].edge);
            v.remove(k);
            continue;
        }
        let best = (0..n).max_by(|&x, &y| {
            let turn = |k: usize| orient(v[(k + n - 1) % n].p, v[k].p, v[(k + 1) % n].p);
            turn(x).total_cmp(&turn(y))
        });
        let Some(k) = best else { break };
        let prev = (k + n - 1) % n;
        let (a, b, c) = (v[prev], v[k], v[(k + 1) % n]);
        if orient(a.p, b.p, c.p) <= 0.0 {
            break;
        }
        out.push([a, b, Corner { edge: None, ..c }]);
        v[prev].edge = None;
        v.remove(k);
    }
    if v.len() == 3 && orient(v[0].p, v[1].p, v[2].p) > 0.0 {
        out.push([v[0], v[1], v[2]]);
    }
    out
}

fn is_ear(v: &[Corner], ia: usize, ib: usize, ic: usize) -> bool {
    let (a, b, c) = (v[ia].p, v[ib].p, v[ic].p);
    if orient(a, b, c) <= 0.0 {
        return false;
    }
    v.iter().enumerate().all(|(k, x)| {
        k == ia
            || k == ib
            || k == ic
            || x.p == a
            || x.p == b
            || x.p == c
            || !in_triangle(a, b, c, x.p)
    })
}
