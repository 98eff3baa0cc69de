//! From a finished polygon to the callbacks: the faces the winding rule keeps, as one
//! GL_TRIANGLES primitive (with edge flags when asked: true on the region's boundary), or
//! with GLU_TESS_BOUNDARY_ONLY the region's outlines as GL_LINE_LOOPs.

use super::arrangement::{normal, Graph, HalfEdges};
use super::ear_clip::{triangulate, Corner};
use super::{PolygonJob, TessSink};
use crate::gl::*;

pub fn tessellate(job: &PolygonJob, sink: &mut dyn TessSink) {
    let contours: Vec<_> = job
        .contours
        .iter()
        .filter(|c| !c.is_empty())
        .cloned()
        .collect();
    let Some(n) = normal(job.properties.normal, &contours) else {
        return;
    };
    let Ok(graph) = Graph::build(n, &contours, sink) else {
        return;
    };
    if graph.edges.is_empty() {
        return;
    }
    let he = HalfEdges::new(&graph);
    let faces = he.faces();
    let mut face_of = vec![0; he.origin.len()];
    for (f, cycle) in faces.iter().enumerate() {
        for &h in cycle {
            face_of[h] = f;
        }
    }
    let rule = job.properties.winding;
    let mut triangles = Vec::with_capacity(faces.len());
    let mut inside = Vec::with_capacity(faces.len());
    for cycle in &faces {
        let corners: Vec<Corner> = cycle
            .iter()
            .map(|&h| Corner {
                node: he.origin[h],
                p: graph.nodes[he.origin[h]].p,
                edge: Some(h),
            })
            .collect();
        let area: f64 = corners
            .iter()
            .enumerate()
            .map(|(i, a)| {
                let b = corners[(i + 1) % corners.len()].p;
                a.p[0] * b[1] - b[0] * a.p[1]
            })
            .sum();
        if !(area > 0.0) {
            triangles.push(Vec::new());
            inside.push(false);
            continue;
        }
        let tris = triangulate(corners);
        // The face's winding number, at the centre of its largest triangle.
        let largest = tris
            .iter()
            .max_by(|x, y| twice_area(x).total_cmp(&twice_area(y)));
        let keep = largest.is_some_and(|t| {
            let centre = std::array::from_fn(|k| (t[0].p[k] + t[1].p[k] + t[2].p[k]) / 3.0);
            rule.inside(graph.winding(centre))
        });
        inside.push(keep);
        triangles.push(if keep { tris } else { Vec::new() });
    }
    let boundary = |h: usize| inside[face_of[h]] && !inside[face_of[h ^ 1]];
    let data = |node: usize| graph.nodes[node].data;

    if job.properties.boundary_only {
        let mut done = vec![false; he.origin.len()];
        for start in 0..he.origin.len() {
            if done[start] || !boundary(start) {
                continue;
            }
            sink.begin(GL_LINE_LOOP);
            let mut h = start;
            // Each step moves to a boundary half-edge not yet walked; the bound keeps a
            // malformed graph from looping.
            for _ in 0..he.origin.len() {
                done[h] = true;
                sink.vertex(data(he.origin[h]));
                let mut next = he.next[h];
                for _ in 0..he.origin.len() {
                    if boundary(next) {
                        break;
                    }
                    next = he.next[next ^ 1];
                }
                if next == start || done[next] || !boundary(next) {
                    break;
                }
                h = next;
            }
            sink.end();
        }
        return;
    }

    if triangles.iter().all(|t| t.is_empty()) {
        return;
    }
    let flags = sink.wants_edge_flags();
    let mut last_flag = None;
    sink.begin(GL_TRIANGLES);
    for tri in triangles.iter().flatten() {
        for corner in tri {
            if flags {
                let flag = corner.edge.is_some_and(boundary);
                if last_flag != Some(flag) {
                    sink.edge_flag(flag);
                    last_flag = Some(flag);
                }
            }
            sink.vertex(data(corner.node));
        }
    }
    sink.end();
}

fn twice_area(t: &[Corner; 3]) -> f64 {
    super::arrangement::orient(t[0].p, t[1].p, t[2].p)
}
