//! The B-spline arithmetic against the f64 definition, the trimming rule, the sampling
//! methods and GLU's error handling.

use super::bspline::{de_boor, Spline};
use super::knots::{control_count, Knots, NurbsError};
use super::maps::MapType;
use super::output::{Event, Recording};
use super::properties::{Properties, SamplingMatrices};
use super::renderer::NurbsRenderer;
use super::surface::{draw_surface, SurfaceJob};
use super::trim::TrimCurve;
use crate::gl::*;

/// N_{i,k}(u) by the Cox–de Boor recursion (order k; 0/0 = 0), right-continuous except at
/// the end of the valid range (the left limit there).
fn cox_de_boor(t: &[f64], i: usize, k: usize, u: f64, end: f64) -> f64 {
    if k == 1 {
        let inside = if u == end {
            t[i] < u && u <= t[i + 1]
        } else {
            t[i] <= u && u < t[i + 1]
        };
        return if inside { 1.0 } else { 0.0 };
    }
    let mut n = 0.0;
    if t[i + k - 1] > t[i] {
        n += (u - t[i]) / (t[i + k - 1] - t[i]) * cox_de_boor(t, i, k - 1, u, end);
    }
    if t[i + k] > t[i + 1] {
        n += (t[i + k] - u) / (t[i + k] - t[i + 1]) * cox_de_boor(t, i + 1, k - 1, u, end);
    }
    n
}

fn definition(knots: &Knots, points: &[f64], u: f64) -> f64 {
    let end = knots.range().1;
    (0..knots.count())
        .map(|i| cox_de_boor(&knots.t, i, knots.order, u, end) * points[i])
        .sum()
}

fn test_knot_vectors() -> Vec<Knots> {
    vec![
        Knots::new(vec![0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0], 4).unwrap(),
        Knots::new((0..11).map(f64::from).collect(), 4).unwrap(),
        Knots::new(vec![0.0, 0.0, 0.0, 0.0, 0.4, 0.4, 1.0, 1.0, 1.0, 1.0], 4).unwrap(),
        Knots::new(
            vec![
                0.0, 0.0, 0.0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1.0, 1.0, 1.0,
            ],
            3,
        )
        .unwrap(),
        Knots::new(vec![-2.0, -1.0, 0.5, 0.5, 0.5, 3.0, 4.0, 7.0, 8.5], 3).unwrap(),
        Knots::new(vec![0.0, 1.0, 2.0, 3.0], 2).unwrap(),
        Knots::new(vec![0.0, 1.0, 2.0, 3.0, 4.0], 1).unwrap(),
    ]
}

#[test]
fn de_boor_matches_the_cox_de_boor_definition() {
    for knots in test_knot_vectors() {
        let points: Vec<f64> = (0..knots.count())
            .map(|i| ((i * 7 + 3) % 5) as f64 - 1.7)
            .collect();
        let (a, b) = knots.range();
        for s in 0..=40 {
            let u = a + (b - a) * s as f64 / 40.0;
            let got = de_boor(&knots, &|i| vec![points[i]], u)[0];
            let want = definition(&knots, &points, u);
            assert!(
                (got - want).abs() < 1e-12,
                "{knots:?} at {u}: {got} vs {want}"
            );
        }
    }
}

#[test]
fn bezier_pieces_evaluate_to_the_spline() {
    for knots in test_knot_vectors() {
        let points: Vec<f64> = (0..knots.count()).map(|i| (i as f64 * 1.3).sin()).collect();
        let spline = Spline {
            knots: vec![knots.clone()],
            dim: 1,
            points: points.clone(),
        };
        let (a, b) = knots.range();
        for s in 0..=40 {
            let u = a + (b - a) * s as f64 / 40.0;
            let (p, _, _) = spline.piece_at(u, 0.0).eval(u, 0.0);
            let want = definition(&knots, &points, u);
            assert!(
                (p[0] - want).abs() < 1e-9,
                "{knots:?} at {u}: {} vs {want}",
                p[0]
            );
        }
    }
}

#[test]
fn knot_checks_give_glus_error_numbers() {
    assert_eq!(
        Knots::new(vec![0.0, 1.0, 0.0], 1),
        Err(NurbsError::EMPTY_RANGE)
    );
    assert_eq!(
        Knots::new(vec![0.0, 0.0, 0.0, 0.0], 2),
        Err(NurbsError::EMPTY_RANGE)
    );
    assert_eq!(
        Knots::new(vec![0.0, 0.0, 2.0, 1.0, 3.0, 3.0], 2),
        Err(NurbsError::DECREASING)
    );
    assert_eq!(
        Knots::new(vec![0.0, 0.0, 0.0, 0.0, 1.0, 1.0], 2),
        Err(NurbsError::MULTIPLICITY)
    );
    assert_eq!(
        Knots::new(vec![0.0, f64::NAN, 1.0, 1.0], 2),
        Err(NurbsError::KNOT)
    );
    assert_eq!(control_count(4, 4, 3), Err(NurbsError::TOO_FEW_KNOTS));
    assert_eq!(control_count(8, 0, 3), Err(NurbsError::ORDER));
    assert_eq!(control_count(80, 25, 3), Err(NurbsError::ORDER));
    assert_eq!(control_count(8, 4, -3), Err(NurbsError::NEGATIVE_STRIDE));
    assert_eq!(control_count(-1, 4, 3), Err(NurbsError::NEGATIVE_COUNT));
    assert_eq!(control_count(8, 4, 3), Ok(4));
    assert_eq!(NurbsError::ORDER.code(), GLU_NURBS_ERROR1);
    assert_eq!(NurbsError(37).code(), GLU_NURBS_ERROR37);
}

fn square() -> (MapType, Spline) {
    let knots = Knots::new(vec![0.0, 0.0, 1.0, 1.0], 2).unwrap();
    (
        MapType::surface(GL_MAP2_VERTEX_3).unwrap(),
        Spline {
            knots: vec![knots.clone(), knots],
            dim: 3,
            points: vec![
                -1.0, -1.0, 0.0, -1.0, 1.0, 0.0, 1.0, -1.0, 0.0, 1.0, 1.0, 0.0,
            ],
        },
    )
}

fn domain_props(step: f64) -> Properties {
    let mut p = Properties::default();
    p.set(GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE as f32)
        .unwrap();
    p.set(GLU_U_STEP, step as f32).unwrap();
    p.set(GLU_V_STEP, step as f32).unwrap();
    p
}

/// The triangles drawn, in parameter space, and their total area.
fn triangles(rec: &Recording) -> (Vec<[[f64; 2]; 3]>, f64) {
    let mut out = Vec::new();
    let (mut mode, mut verts) = (0, Vec::new());
    for e in &rec.events {
        match e {
            Event::Begin(m) => {
                mode = *m;
                verts.clear();
            }
            Event::Vertex(uv) => verts.push(*uv),
            Event::End => {
                if mode == GL_TRIANGLES {
                    out.extend(verts.chunks_exact(3).map(|t| [t[0], t[1], t[2]]));
                } else if mode == GL_TRIANGLE_STRIP {
                    for i in 2..verts.len() {
                        let t = if i % 2 == 0 {
                            [verts[i - 2], verts[i - 1], verts[i]]
                        } else {
                            [verts[i - 1], verts[i - 2], verts[i]]
                        };
                        out.push(t);
                    }
                }
            }
            Event::Patch(_) => {}
        }
    }
    let area = out.iter().map(|t| twice(t) / 2.0).sum();
    (out, area)
}

fn twice(t: &[[f64; 2]; 3]) -> f64 {
    (t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[1][1] - t[0][1]) * (t[2][0] - t[0][0])
}

fn pwl(points: &[[f64; 2]]) -> Vec<TrimCurve> {
    vec![TrimCurve::Pwl(points.to_vec())]
}

const OUTER: [[f64; 2]; 5] = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]];
const HOLE: [[f64; 2]; 5] = [[0.3, 0.3], [0.3, 0.6], [0.7, 0.6], [0.7, 0.3], [0.3, 0.3]];

fn draw(trims: Vec<Vec<TrimCurve>>, step: f64) -> Recording {
    let mut rec = Recording::default();
    let job = SurfaceJob {
        maps: vec![square()],
        trims,
    };
    draw_surface(
        &job,
        &domain_props(step),
        &SamplingMatrices::default(),
        &mut rec,
    );
    rec
}

#[test]
fn trimmed_regions_have_the_area_the_loops_keep() {
    // Untrimmed: the whole unit domain, every triangle counter-clockwise.
    let (tris, area) = triangles(&draw(vec![], 7.0));
    assert!((area - 1.0).abs() < 1e-12, "{area}");
    assert!(tris.iter().all(|t| twice(t) > 0.0));
    // A clockwise hole inside a counter-clockwise boundary (0.4 × 0.3 cut out).
    let (tris, area) = triangles(&draw(vec![pwl(&OUTER), pwl(&HOLE)], 7.0));
    assert!((area - 0.88).abs() < 1e-9, "{area}");
    assert!(tris.iter().all(|t| twice(t) >= 0.0));
    // A counter-clockwise island in the hole is kept again.
    let island = [[0.4, 0.4], [0.5, 0.4], [0.5, 0.5], [0.4, 0.5], [0.4, 0.4]];
    let (_, area) = triangles(&draw(vec![pwl(&OUTER), pwl(&HOLE), pwl(&island)], 5.0));
    assert!((area - 0.89).abs() < 1e-9, "{area}");
    // A clockwise loop alone keeps nothing (as Mesa's GLU).
    let rec = draw(vec![pwl(&HOLE)], 7.0);
    assert_eq!(triangles(&rec).1, 0.0);
    assert!(rec.errors.is_empty());
    // A counter-clockwise triangle alone keeps just the triangle.
    let tri = [[0.1, 0.1], [0.9, 0.1], [0.1, 0.9], [0.1, 0.1]];
    let (_, area) = triangles(&draw(vec![pwl(&tri)], 6.0));
    assert!((area - 0.32).abs() < 1e-9, "{area}");
}

#[test]
fn unconnected_trimming_curves_are_reported_and_not_drawn() {
    let open = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]];
    let rec = draw(vec![pwl(&open)], 4.0);
    assert_eq!(rec.errors, vec![GLU_NURBS_ERROR31]);
    assert!(rec.events.is_empty());
}

#[test]
fn domain_distance_steps_are_per_unit_of_parameter() {
    // U_STEP 2 and V_STEP 3 over the unit domain: 2 × 3 cells, in 3 strips of 6 vertices
    // (as Mesa's GLU samples it).
    let mut rec = Recording::default();
    let mut p = domain_props(2.0);
    p.set(GLU_V_STEP, 3.0).unwrap();
    let job = SurfaceJob {
        maps: vec![square()],
        trims: vec![],
    };
    draw_surface(&job, &p, &SamplingMatrices::default(), &mut rec);
    let strips = rec
        .events
        .iter()
        .filter(|e| **e == Event::Begin(GL_TRIANGLE_STRIP))
        .count();
    let vertices = rec
        .events
        .iter()
        .filter(|e| matches!(e, Event::Vertex(_)))
        .count();
    assert_eq!((strips, vertices), (3, 18));
}

#[test]
fn path_length_sampling_follows_the_tolerance() {
    // A cubic curve spanning 64 pixels: halving the tolerance about doubles the steps.
    let knots = Knots::new(vec![0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0], 4).unwrap();
    let spline = Spline {
        knots: vec![knots],
        dim: 3,
        points: vec![
            -1.0, 0.0, 0.0, -0.5, 1.0, 0.0, 0.5, -1.0, 0.0, 1.0, 0.0, 0.0,
        ],
    };
    let m = SamplingMatrices {
        viewport: [0.0, 0.0, 64.0, 64.0],
        ..SamplingMatrices::default()
    };
    let count = |tol: f32| {
        let mut p = Properties::default();
        p.set(GLU_SAMPLING_TOLERANCE, tol).unwrap();
        let mut rec = Recording::default();
        let map = MapType::curve(GL_MAP1_VERTEX_3).unwrap();
        super::curve::draw_curve(&[(map, spline.clone())], &p, &m, &mut rec);
        rec.events
            .iter()
            .filter(|e| matches!(e, Event::Vertex(_)))
            .count()
    };
    // Speed bound 3 × the longest edge (2.24 units = 71.6 px): 215 px.
    assert_eq!(count(50.0), 6);
    assert_eq!(count(25.0), 10);
    assert_eq!(count(1e-6), super::sampling::MAX_STEPS + 1);
}

#[test]
fn the_state_machine_reports_glus_errors_and_recovers() {
    let mut r = NurbsRenderer::default();
    let mut rec = Recording::default();
    let m = SamplingMatrices::default();
    r.end_curve(m, &mut rec);
    r.end_surface(m, &mut rec);
    r.begin_trim(&mut rec);
    r.pwl_curve(
        MapType::curve(GLU_MAP1_TRIM_2).unwrap(),
        vec![0.0; 4],
        &mut rec,
    );
    r.begin_curve(&mut rec);
    r.begin_surface(&mut rec);
    // A curve with no position map.
    r.end_curve(m, &mut rec);
    r.set_property(12345, 1.0, &mut rec);
    assert_eq!(r.property(GLU_SAMPLING_TOLERANCE, &mut rec), Some(50.0));
    r.set_property(GLU_SAMPLING_TOLERANCE, -1.0, &mut rec);
    assert_eq!(r.property(GLU_SAMPLING_TOLERANCE, &mut rec), Some(50.0));
    let n = |k: u32| GLU_NURBS_ERROR1 + k - 1;
    assert_eq!(
        rec.errors,
        vec![n(7), n(13), n(15), n(19), n(6), n(8), GLU_INVALID_ENUM]
    );
    assert!(r.is_idle());
    assert!(rec.events.is_empty());
    // Afterwards a surface draws normally.
    let mut rec = Recording::default();
    r.begin_surface(&mut rec);
    let (map, s) = square();
    let [ku, kv] = [s.knots[0].clone(), s.knots[1].clone()];
    r.nurbs_surface(map, [ku, kv], s.points, &mut rec);
    r.end_surface(m, &mut rec);
    assert!(rec.errors.is_empty());
    assert!(rec.events.iter().any(|e| matches!(e, Event::Vertex(_))));
}
