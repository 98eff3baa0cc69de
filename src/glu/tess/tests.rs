//! The tessellator against the winding-number definition: on random self-intersecting
//! polygons, stars and holed squares under every rule, each sample point of a grid that
//! the rule puts inside lies in exactly one output triangle and every other point in none,
//! the triangles' area is the region's, and every output vertex is an input vertex or a
//! combine result. Also the callbacks' protocol and the state machine's errors.

use super::*;

/// Records what the callbacks would receive; combine results get data ids from 1 000 000.
#[derive(Default)]
struct Recorder {
    events: Vec<Event>,
    combined: Vec<[f64; 3]>,
    edge_flags: bool,
    no_combine: bool,
}

#[derive(Clone, Debug, PartialEq)]
enum Event {
    Begin(u32),
    Vertex(usize),
    End,
    Flag(bool),
    Error(u32),
}

const COMBINED: usize = 1_000_000;

impl TessSink for Recorder {
    fn begin(&mut self, mode: u32) {
        self.events.push(Event::Begin(mode));
    }
    fn vertex(&mut self, data: usize) {
        self.events.push(Event::Vertex(data));
    }
    fn end(&mut self) {
        self.events.push(Event::End);
    }
    fn edge_flag(&mut self, b: bool) {
        self.events.push(Event::Flag(b));
    }
    fn error(&mut self, code: u32) {
        self.events.push(Event::Error(code));
    }
    fn wants_edge_flags(&self) -> bool {
        self.edge_flags
    }
    fn combine(&mut self, coords: [f64; 3], _: [usize; 4], _: [f32; 4]) -> Option<usize> {
        if self.no_combine {
            return None;
        }
        self.combined.push(coords);
        Some(COMBINED + self.combined.len() - 1)
    }
}

const RULES: [WindingRule; 5] = [
    WindingRule::Odd,
    WindingRule::NonZero,
    WindingRule::Positive,
    WindingRule::Negative,
    WindingRule::AbsGeqTwo,
];

/// Tessellates `contours` (data = the vertex's index over all contours).
fn run(contours: &[Vec<[f64; 2]>], rule: WindingRule, rec: &mut Recorder) {
    let mut t = Tessellator::default();
    t.properties.winding = rule;
    t.properties.normal = [0.0, 0.0, 1.0];
    t.begin_polygon(0, rec);
    let mut id = 0;
    for c in contours {
        t.begin_contour(rec);
        for p in c {
            t.vertex([p[0], p[1], 0.0], id, rec);
            id += 1;
        }
        t.end_contour(rec);
    }
    t.end_polygon(rec).run(rec);
}

/// The winding number of the contours about `p`, straight from the definition (signed
/// crossings of a ray to +x).
fn winding(contours: &[Vec<[f64; 2]>], p: [f64; 2]) -> i64 {
    let mut w = 0;
    for c in contours {
        for (i, a) in c.iter().enumerate() {
            let b = c[(i + 1) % c.len()];
            let side = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
            if a[1] <= p[1] && b[1] > p[1] && side > 0.0 {
                w += 1;
            } else if b[1] <= p[1] && a[1] > p[1] && side < 0.0 {
                w -= 1;
            }
        }
    }
    w
}

/// The output triangles as point triples (checks that only GL_TRIANGLES came out).
fn triangles(contours: &[Vec<[f64; 2]>], rec: &Recorder) -> Vec<[[f64; 2]; 3]> {
    let inputs: Vec<[f64; 2]> = contours.iter().flatten().copied().collect();
    let mut points = Vec::new();
    for e in &rec.events {
        match e {
            Event::Begin(m) => assert_eq!(*m, GL_TRIANGLES),
            Event::Vertex(d) if *d >= COMBINED => {
                let c = rec.combined[d - COMBINED];
                points.push([c[0], c[1]]);
            }
            Event::Vertex(d) => points.push(*inputs.get(*d).expect("an input vertex")),
            Event::Error(code) => panic!("error {code}"),
            _ => {}
        }
    }
    assert_eq!(points.len() % 3, 0);
    points.chunks(3).map(|t| [t[0], t[1], t[2]]).collect()
}

fn orient(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// Checks coverage on a grid of `n`² points offset off any grid of the inputs.
fn check_coverage(contours: &[Vec<[f64; 2]>], rule: WindingRule, n: usize) {
    let mut rec = Recorder::default();
    run(contours, rule, &mut rec);
    let tris = triangles(contours, &rec);
    for t in &tris {
        assert!(
            orient(t[0], t[1], t[2]) > 0.0,
            "counter-clockwise, not degenerate: {t:?}"
        );
    }
    let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
    for p in contours.iter().flatten() {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let mut wrong = 0;
    for i in 0..n {
        for j in 0..n {
            let p = [
                lo[0] + (hi[0] - lo[0]) * (i as f64 + 0.4137) / n as f64,
                lo[1] + (hi[1] - lo[1]) * (j as f64 + 0.5713) / n as f64,
            ];
            let want = rule.inside(winding(contours, p));
            let hits = tris
                .iter()
                .filter(|t| (0..3).all(|k| orient(t[k], t[(k + 1) % 3], p) > 0.0))
                .count();
            if hits != want as usize {
                wrong += 1;
            }
        }
    }
    // A sample within rounding of an edge may go either way; none should otherwise.
    assert!(
        wrong <= n / 50,
        "{rule:?}: {wrong} of {} samples wrong",
        n * n
    );
}

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn star(points: usize, step: usize, r: f64) -> Vec<[f64; 2]> {
    (0..points)
        .map(|i| {
            let a = std::f64::consts::FRAC_PI_2
                + (i * step) as f64 * std::f64::consts::TAU / points as f64;
            [r * a.cos(), r * a.sin()]
        })
        .collect()
}

#[test]
fn random_self_intersecting_polygons_under_every_rule() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    for _ in 0..12 {
        let n = 3 + (rng.next() * 9.0) as usize;
        let c: Vec<[f64; 2]> = (0..n)
            .map(|_| [rng.next() * 10.0, rng.next() * 10.0])
            .collect();
        for rule in RULES {
            check_coverage(std::slice::from_ref(&c), rule, 120);
        }
    }
}

#[test]
fn stars_and_holes_under_every_rule() {
    let square = vec![[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]];
    let hole_cw = vec![[-0.5, -0.5], [-0.5, 0.5], [0.5, 0.5], [0.5, -0.5]];
    let hole_ccw: Vec<[f64; 2]> = hole_cw.iter().rev().copied().collect();
    let touching = vec![[1.0, 0.0], [0.6, 0.3], [0.6, -0.3]]; // a vertex on the outline
    for rule in RULES {
        check_coverage(&[star(5, 2, 1.0)], rule, 150);
        check_coverage(&[star(7, 3, 1.0)], rule, 150);
        check_coverage(&[square.clone(), hole_cw.clone()], rule, 150);
        check_coverage(&[square.clone(), hole_ccw.clone()], rule, 150);
        check_coverage(
            &[square.clone(), hole_cw.clone(), touching.clone()],
            rule,
            150,
        );
        check_coverage(&[square.clone(), star(5, 2, 0.9)], rule, 150);
    }
}

#[test]
fn the_triangles_area_is_the_regions() {
    // A concave comb (simple): area by the shoelace formula.
    let comb = vec![
        [0.0, 0.0],
        [9.0, 0.0],
        [9.0, 8.0],
        [7.0, 8.0],
        [7.0, 3.0],
        [5.0, 3.0],
        [5.0, 8.0],
        [3.0, 8.0],
        [3.0, 3.0],
        [1.0, 7.0],
        [1.0, 7.0],
        [0.5, 5.0],
        [0.25, 2.5],
    ];
    let shoelace: f64 = comb
        .iter()
        .enumerate()
        .map(|(i, a)| {
            let b = comb[(i + 1) % comb.len()];
            a[0] * b[1] - b[0] * a[1]
        })
        .sum::<f64>()
        / 2.0;
    let mut rec = Recorder::default();
    run(std::slice::from_ref(&comb), WindingRule::Odd, &mut rec);
    let area: f64 = triangles(std::slice::from_ref(&comb), &rec)
        .iter()
        .map(|t| orient(t[0], t[1], t[2]) / 2.0)
        .sum();
    assert!((area - shoelace).abs() < 1e-9, "{area} vs {shoelace}");
    // The pentagram: ODD is the five points, NONZERO adds the pentagon, ABS_GEQ_TWO is
    // the pentagon alone; the first plus the last is the second.
    let s = vec![star(5, 2, 1.0)];
    let area_of = |rule| {
        let mut rec = Recorder::default();
        run(&s, rule, &mut rec);
        let a: f64 = triangles(&s, &rec)
            .iter()
            .map(|t| orient(t[0], t[1], t[2]) / 2.0)
            .sum();
        (a, rec.combined.len())
    };
    let (odd, crossings) = area_of(WindingRule::Odd);
    let (nonzero, _) = area_of(WindingRule::NonZero);
    let (two, _) = area_of(WindingRule::AbsGeqTwo);
    assert_eq!(crossings, 5, "one combine per crossing");
    assert!((odd + two - nonzero).abs() < 1e-12);
    // The inner pentagon of a {5/2} star of radius 1 has radius cos(2π/5) / cos(π/5).
    let pi = std::f64::consts::PI;
    let r = (2.0 * pi / 5.0).cos() / (pi / 5.0).cos();
    let pentagon = 2.5 * r * r * (2.0 * std::f64::consts::PI / 5.0).sin();
    assert!((two - pentagon).abs() < 1e-9, "{two} vs {pentagon}");
}

#[test]
fn edge_flags_mark_the_boundary_and_outlines_are_loops() {
    let contours = vec![
        vec![[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]],
        vec![[-0.5, -0.5], [-0.5, 0.5], [0.5, 0.5], [0.5, -0.5]],
    ];
    let mut rec = Recorder {
        edge_flags: true,
        ..Default::default()
    };
    run(&contours, WindingRule::Odd, &mut rec);
    assert_eq!(rec.events[0], Event::Begin(GL_TRIANGLES));
    assert!(
        matches!(rec.events[1], Event::Flag(_)),
        "a flag before the first vertex"
    );
    // Every side of the 8 boundary segments is flagged once: count flagged sides.
    let mut flag = false;
    let mut flagged = 0;
    for e in &rec.events {
        match e {
            Event::Flag(f) => flag = *f,
            Event::Vertex(_) if flag => flagged += 1,
            _ => {}
        }
    }
    assert_eq!(flagged, 8);
    let mut rec = Recorder::default();
    let mut t = Tessellator::default();
    t.set_property(GLU_TESS_BOUNDARY_ONLY, 1.0).unwrap();
    t.begin_polygon(0, &mut rec);
    let mut id = 0;
    for c in &contours {
        t.begin_contour(&mut rec);
        for p in c {
            t.vertex([p[0], p[1], 0.0], id, &mut rec);
            id += 1;
        }
        t.end_contour(&mut rec);
    }
    t.end_polygon(&mut rec).run(&mut rec);
    let loops = rec
        .events
        .iter()
        .filter(|e| **e == Event::Begin(GL_LINE_LOOP))
        .count();
    let vertices = rec
        .events
        .iter()
        .filter(|e| matches!(e, Event::Vertex(_)))
        .count();
    assert_eq!((loops, vertices), (2, 8));
}

#[test]
fn errors_and_degenerate_input() {
    let mut rec = Recorder::default();
    let mut t = Tessellator::default();
    t.vertex([0.0; 3], 0, &mut rec);
    assert_eq!(
        rec.events,
        [
            Event::Error(GLU_TESS_MISSING_BEGIN_POLYGON),
            Event::Error(GLU_TESS_MISSING_BEGIN_CONTOUR)
        ]
    );
    rec.events.clear();
    t.begin_polygon(0, &mut rec);
    assert_eq!(
        rec.events,
        [
            Event::Error(GLU_TESS_MISSING_END_CONTOUR),
            Event::Error(GLU_TESS_MISSING_END_POLYGON)
        ]
    );
    rec.events.clear();
    t.vertex([2e150, 0.0, 0.0], 0, &mut rec);
    assert!(rec.events.contains(&Event::Error(GLU_TESS_COORD_TOO_LARGE)));
    assert_eq!(
        t.set_property(GLU_TESS_WINDING_RULE, 5.0),
        Err(GLU_INVALID_VALUE)
    );
    assert_eq!(
        t.set_property(GLU_TESS_TOLERANCE, 2.0),
        Err(GLU_INVALID_VALUE)
    );
    assert_eq!(t.set_property(GL_LINE, 0.0), Err(GLU_INVALID_ENUM));
    t.set_property(GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ABS_GEQ_TWO as f64)
        .unwrap();
    assert_eq!(
        t.property(GLU_TESS_WINDING_RULE),
        Ok(GLU_TESS_WINDING_ABS_GEQ_TWO as f64)
    );
    // A crossing with no combine callback: the error, and nothing drawn.
    let mut rec = Recorder {
        no_combine: true,
        ..Default::default()
    };
    run(&[star(5, 2, 1.0)], WindingRule::Odd, &mut rec);
    assert_eq!(rec.events, [Event::Error(GLU_TESS_NEED_COMBINE_CALLBACK)]);
    // Degenerate contours: a point, a line, collinear and repeated vertices.
    for c in [
        vec![[0.0, 0.0]],
        vec![[0.0, 0.0], [1.0, 1.0]],
        vec![[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [1.0, 0.0]],
        vec![[0.0, 0.0], [0.0, 0.0], [0.0, 0.0]],
    ] {
        let mut rec = Recorder::default();
        run(&[c], WindingRule::NonZero, &mut rec);
        assert!(rec.events.is_empty(), "{:?}", rec.events);
    }
    // Duplicates and collinear points inside an ordinary square still cover it.
    let sq = vec![
        [0.0, 0.0],
        [1.0, 0.0],
        [2.0, 0.0],
        [2.0, 0.0],
        [2.0, 2.0],
        [0.0, 2.0],
        [0.0, 1.0],
    ];
    check_coverage(&[sq], WindingRule::Odd, 60);
}
