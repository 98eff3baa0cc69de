//! The specialized per-vertex lighting: for the states ordinary scenes use (every light
//! exactly representable in f32, bounded colours, shininess ≥ 1 — see `Plan::build`), a loop
//! over lanes of `LANES` vertices in f32 that the compiler turns into SIMD, with each light's
//! code chosen once per light (directional or positional, attenuated or not, spot or not,
//! specular or not, one or two faces, local viewer or not). Under colour material, runs of
//! one colour (LANES vertices or more) light with their colour's faces; vertices whose colour
//! changes more often light in lane groups with each lane's own products (`lane_faces`).
//!
//! `Accuracy::Exact` keeps `exact`'s promise (within one 8-bit level of the f64 oracle): every
//! lane that lands in an f32 error band of a discontinuity — the sign of n·VP, the spot cone
//! edge, a half vector too short to normalise — or whose inputs leave the ranges f32 handles
//! exactly, is flagged and redone by the general path (`general::light_vertex`). `Accuracy::Fast`
//! takes a cheaper power (bound tested below), drops a lane's term where it is negligible (and
//! the power where every lane's is), and accepts shorter half vectors; it keeps the two
//! decision bands: without them a vertex on a spot cone's edge or at n·VP ≈ 0 can be 255
//! levels off, and they cost a comparison per lane.
//! Every decision is a lane's own, in both: a vertex is lit the same beside any neighbours, so
//! a draw may share, cut and group its vertices as it likes.
//!
//! Vectorization is fragile: a short-circuit `&&`, or a square root behind a condition, turns a
//! lane loop into scalar branches. The loops compute on every lane and select; the hot ones are
//! kept out of line (`to_light`, `half_dot`, `pow_lanes`), where the compiler vectorizes them.

// The lane loops index several arrays by lane on purpose: that is the shape the compiler
// vectorizes.
#![allow(clippy::needless_range_loop)]

use std::cell::RefCell;

use glam::{Vec3, Vec4};

use super::general::{
    clamp01, light_vertex, push_lit, shade_general_faces, SideColor, TrackedFaces, F32_TERMS_LIMIT,
};
use super::geometry::{Inputs, SPOT_BAND};
use super::lane_faces::{LaneFaces, LaneProducts};
use super::lit_colors::LitColors;
use super::setup::{Face32, Face64, Light32, LightingSetup, Plan, Products32, Spot32, COORD_LIMIT};
use super::spec64::SATURATION;

use super::lane_faces::Lanes;
pub use super::lane_faces::LANES;

/// How closely the kernel follows the oracle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Accuracy {
    /// Within one level of the oracle on every vertex (the `exact` quality).
    Exact,
    /// Approximations that pay for themselves (the `fast` quality).
    Fast,
}

/// Above this total of term sizes a vertex is redone (the general path's rounding guard).
const TERMS_LIMIT: f32 = F32_TERMS_LIMIT as f32;
/// An attenuation above this is left to the general path (its f64 att·spot).
const ATTENUATION_LIMIT: f32 = 1e6;

/// The running sums of one face over a lane group.
#[derive(Clone, Copy)]
struct FaceSums {
    primary: [Lanes; 3],
    specular: [Lanes; 3],
}

impl FaceSums {
    fn new(base: [Lanes; 3]) -> Self {
        FaceSums {
            primary: base,
            specular: [[0.0; LANES]; 3],
        }
    }
}

/// A lane group of vertices.
struct Group {
    v: [Lanes; 3],
    n: [Lanes; 3],
    /// unit(−V), local viewer only.
    to_eye: [Lanes; 3],
    /// The n·VP band of a directional light: `Inputs::normal_band` · max|n|.
    band: Lanes,
    /// The same for a positional light, whose direction may be `Inputs::direction_error`
    /// from the oracle's: `band` + |n| times that.
    band_positional: Lanes,
    /// Lanes the general path must redo (1.0) or not (0.0).
    redo: Lanes,
    /// Σ of the sizes of the terms made (for the cancellation guard).
    terms: Lanes,
}

/// Lights `eye`/`normal`/`color` (same length) with `plan`, appending to `out` as
/// `eval::shade` does. Under colour material the vertices go in runs of one colour, each
/// with its material's faces (one run per object for the usual glColor per object), and
/// stretches of shorter runs (a colour a vertex) in lane groups of per-lane faces.
#[allow(clippy::too_many_arguments)]
pub fn shade_plan(
    plan: &Plan,
    setup: &LightingSetup,
    accuracy: Accuracy,
    inputs: &Inputs,
    eye: &[Vec4],
    normal: &[Vec3],
    color: &[Vec4],
    out: &mut LitColors<'_>,
) {
    let run = match accuracy {
        Accuracy::Exact => shade_lanes::<false>,
        Accuracy::Fast => shade_lanes::<true>,
    };
    if setup.tracked == [None, None] {
        let general = [&setup.faces[0], &setup.faces[1]];
        return run(plan, &plan.faces, general, setup, inputs, eye, normal, out);
    }
    let mut tracked = TrackedFaces::new();
    // (Each used side is rebuilt whole for the run's colour before it is read.)
    let mut faces = TRACKED_FACES.take();
    let mut lanes = LANE_FACES.take();
    let run_end = |from: usize| {
        let c = color[from];
        from + color[from..].iter().take_while(|&&x| x == c).count().max(1)
    };
    let mut start = 0;
    while start < eye.len() {
        let end = run_end(start);
        if end - start >= LANES {
            // A run of one colour: its faces built once.
            let general = tracked.faces(setup, color[start]);
            let sides = if plan.two_side { 2 } else { 1 };
            let fits = (0..sides).all(|side| faces[side].rebuild(general[side], &plan.lights));
            let (e, n) = (&eye[start..end], &normal[start..end]);
            let inputs = inputs.from(start);
            if fits {
                run(plan, &faces, general, setup, &inputs, e, n, out);
            } else {
                shade_general_faces(setup, general, &inputs, e, n, out);
            }
            start = end;
            continue;
        }
        // Short runs, up to the next long one: lane groups with each lane's own material.
        let mut stop = end;
        while stop < eye.len() {
            let next = run_end(stop);
            if next - stop >= LANES {
                break;
            }
            stop = next;
        }
        let inputs = inputs.from(start);
        let span = start..stop;
        let (e, n, c) = (&eye[span.clone()], &normal[span.clone()], &color[span]);
        for (chunk, ((e, n), c)) in e
            .chunks(LANES)
            .zip(n.chunks(LANES))
            .zip(c.chunks(LANES))
            .enumerate()
        {
            lanes.fill(setup, plan, c);
            let redo = |lane: usize| {
                let general = tracked.faces(setup, c[lane]);
                light_vertex(
                    setup,
                    general,
                    e[lane],
                    n[lane],
                    &inputs,
                    chunk * LANES + lane,
                )
            };
            match accuracy {
                Accuracy::Exact => {
                    shade_group::<false, _>(plan, &lanes, setup, &inputs, e, n, redo, out)
                }
                Accuracy::Fast => {
                    shade_group::<true, _>(plan, &lanes, setup, &inputs, e, n, redo, out)
                }
            }
        }
        start = stop;
    }
    TRACKED_FACES.set(faces);
    LANE_FACES.set(lanes);
}

thread_local! {
    /// The f32 faces colour material rebuilds per colour, kept from draw to draw on each
    /// thread (a copy of the plan's per draw allocated two vectors).
    static TRACKED_FACES: RefCell<[Face32; 2]> = RefCell::default();
    /// Likewise the lane-by-lane faces of colours that change from vertex to vertex.
    static LANE_FACES: RefCell<LaneFaces> = RefCell::default();
}

#[allow(clippy::too_many_arguments)]
fn shade_lanes<const FAST: bool>(
    plan: &Plan,
    faces: &[Face32; 2],
    general: [&Face64; 2],
    setup: &LightingSetup,
    inputs: &Inputs,
    eye: &[Vec4],
    normal: &[Vec3],
    out: &mut LitColors<'_>,
) {
    for (chunk, (eye, normal)) in eye.chunks(LANES).zip(normal.chunks(LANES)).enumerate() {
        let redo = |lane: usize| {
            let index = chunk * LANES + lane;
            light_vertex(setup, general, eye[lane], normal[lane], inputs, index)
        };
        shade_group::<FAST, _>(plan, faces, setup, inputs, eye, normal, redo, out);
    }
}

/// Lights one lane group (up to LANES vertices) with `faces`, appending to `out`; `redo`
/// lights a lane's vertex by the general path.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn shade_group<const FAST: bool, F: Faces>(
    plan: &Plan,
    faces: &F,
    setup: &LightingSetup,
    inputs: &Inputs,
    eye: &[Vec4],
    normal: &[Vec3],
    mut redo: impl FnMut(usize) -> [SideColor; 2],
    out: &mut LitColors<'_>,
) {
    let near_light2 = inputs.near_light2();
    let spot_band = SPOT_BAND + inputs.direction_error();
    let mut g = Group::load(eye, normal, plan.local_viewer, inputs);
    faces.flag(&mut g.redo);
    let mut sums = [FaceSums::new(faces.base(0)), FaceSums::new(faces.base(1))];
    // (`i`: the light's products in the plan's faces.)
    for (i, &(_, light)) in plan.lights.iter().enumerate() {
        match light {
            Light32::Directional {
                l,
                weight,
                half_infinite,
            } => {
                // (No ĥ for L ≈ −z: the plan exists only if it is never used.)
                let half = half_infinite.unwrap_or(Vec3::ZERO);
                directional::<FAST, F>(plan, faces, i, l, weight, half, &mut g, &mut sums)
            }
            Light32::Positional {
                p,
                attenuation,
                spot,
            } => {
                let light = (p, attenuation, spot, near_light2, spot_band);
                positional::<FAST, F>(plan, faces, i, light, &mut g, &mut sums)
            }
        }
    }
    for lane in 0..eye.len() {
        let unsure = g.terms[lane] > TERMS_LIMIT && !faces.settled(plan, &sums, lane);
        let lit = if g.redo[lane] != 0.0 || unsure {
            redo(lane)
        } else {
            let front = finish(&sums[0], lane, faces.alpha(0, lane), plan.separate);
            // (push_lit reads the back colour only when two-sided.)
            let back = if plan.two_side {
                finish(&sums[1], lane, faces.alpha(1, lane), plan.separate)
            } else {
                front
            };
            [front, back]
        };
        push_lit(setup, lit, out);
    }
}

impl Group {
    /// Loads up to LANES vertices; unused lanes repeat a harmless vertex and are not stored.
    fn load(eye: &[Vec4], normal: &[Vec3], local_viewer: bool, inputs: &Inputs) -> Group {
        // (1.8 > √3: |n| ≤ √3·max|n|.)
        let positional_band = inputs.normal_band + 1.8 * inputs.direction_error();
        // The vertices padded to a whole group, then turned into lanes with fixed trip
        // counts: no per-lane length test, so the loops below unroll and vectorize.
        let used = eye.len().min(normal.len()).min(LANES);
        let mut e = [Vec4::new(0.0, 0.0, -1.0, 1.0); LANES];
        let mut n = [Vec3::Z; LANES];
        e[..used].copy_from_slice(&eye[..used]);
        n[..used].copy_from_slice(&normal[..used]);
        let mut v = [[0.0; LANES]; 3];
        let mut nv = [[0.0; LANES]; 3];
        let mut w = [0.0; LANES];
        for lane in 0..LANES {
            for k in 0..3 {
                v[k][lane] = e[lane][k];
                nv[k][lane] = n[lane][k];
            }
            w[lane] = e[lane].w;
        }
        let mut g = Group {
            v,
            n: nv,
            to_eye: [[0.0; LANES]; 3],
            band: [0.0; LANES],
            band_positional: [0.0; LANES],
            redo: [0.0; LANES],
            terms: [0.0; LANES],
        };
        // Decided four lanes at a time with glam's SIMD masks and selects: as scalar code
        // per lane the compiler kept a branch a lane (~60 instructions each).
        let limit = Vec4::splat(COORD_LIMIT);
        let (huge, tiny) = (Vec4::splat(1e18), Vec4::splat(1e-18));
        for h in (0..LANES).step_by(4) {
            let four = |a: &Lanes| four_at(a, h);
            let put = |a: &mut Lanes, x: Vec4| put_four_at(a, h, x);
            let [vx, vy, vz] = g.v.each_ref().map(four);
            let [nx, ny, nz] = g.n.each_ref().map(four);
            let [ax, ay, az] = [vx.abs(), vy.abs(), vz.abs()];
            let [mx, my, mz] = [nx.abs(), ny.abs(), nz.abs()];
            // What f32 cannot do exactly here: w ≠ 1, huge or non-finite coordinates, a
            // zero, tiny, huge or non-finite normal (every comparison with a NaN fails).
            let ok = four(&w).cmpeq(Vec4::ONE)
                & ax.cmple(limit)
                & ay.cmple(limit)
                & az.cmple(limit)
                & mx.cmple(huge)
                & my.cmple(huge)
                & mz.cmple(huge)
                & (mx.cmpge(tiny) | my.cmpge(tiny) | mz.cmpge(tiny));
            let keep = |x: Vec4, instead: f32| Vec4::select(ok, x, Vec4::splat(instead));
            put(&mut g.redo, keep(Vec4::ZERO, 1.0));
            put(&mut g.v[0], keep(vx, 0.0));
            put(&mut g.v[1], keep(vy, 0.0));
            put(&mut g.v[2], keep(vz, -1.0));
            put(&mut g.n[0], keep(nx, 0.0));
            put(&mut g.n[1], keep(ny, 0.0));
            put(&mut g.n[2], keep(nz, 1.0));
            // (`max` as the scalar `max`: a > b ? a : b, on finite values where it counts.)
            let n_max = keep(mx.max(my).max(mz), 1.0);
            put(&mut g.band, inputs.normal_band * n_max);
            put(&mut g.band_positional, positional_band * n_max);
        }
        if local_viewer {
            let near2 = Vec4::splat(inputs.near_light2());
            for h in (0..LANES).step_by(4) {
                let put = |a: &mut Lanes, x: Vec4| put_four_at(a, h, x);
                let [x, y, z] = g.v.each_ref().map(|a| -four_at(a, h));
                let len2 = x * x + y * y + z * z;
                // The eye at the vertex has no direction, and near it the direction is as
                // uncertain as the position: left to the general path.
                let ok = len2.cmpgt(near2);
                let root = Vec4::select(ok, len2, Vec4::ONE).to_array().map(f32::sqrt);
                let inv = Vec4::ONE / Vec4::from_array(root);
                let inv = Vec4::select(ok, inv, Vec4::ZERO);
                put(&mut g.to_eye[0], x * inv);
                put(&mut g.to_eye[1], y * inv);
                put(&mut g.to_eye[2], z * inv);
                let redo = Vec4::select(ok, four_at(&g.redo, h), Vec4::ONE);
                put(&mut g.redo, redo);
            }
        }
        g
    }
}

/// A directional light: VP, att·spot and (infinite viewer) ĥ are constants.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn directional<const FAST: bool, F: Faces>(
    plan: &Plan,
    faces: &F,
    i: usize,
    l: Vec3,
    weight: f32,
    half: Vec3,
    g: &mut Group,
    sums: &mut [FaceSums; 2],
) {
    if weight == 0.0 {
        return;
    }
    let mut n_dot_l = [0.0; LANES];
    for lane in 0..LANES {
        n_dot_l[lane] = g.n[0][lane] * l.x + g.n[1][lane] * l.y + g.n[2][lane] * l.z;
    }
    flag_band(&n_dot_l, &g.band, &mut g.redo);
    let n_dot_h = if plan.local_viewer {
        local_half::<FAST>(l, g)
    } else {
        let mut x = [0.0; LANES];
        for lane in 0..LANES {
            x[lane] = g.n[0][lane] * half.x + g.n[1][lane] * half.y + g.n[2][lane] * half.z;
        }
        x
    };
    accumulate::<FAST, F>(
        plan,
        faces,
        i,
        &[weight; LANES],
        &n_dot_l,
        &n_dot_h,
        g,
        sums,
    );
}

/// A positional light: at `p` (w = 1), its attenuation and spot; and of the call's inputs,
/// the squared distance below which its direction is too uncertain for f32
/// (`Inputs::near_light2`) and the spot band (SPOT_BAND + `Inputs::direction_error`).
type Positional = (Vec3, Option<[f32; 3]>, Option<Spot32>, f32, f32);

/// A positional light (w = 1).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn positional<const FAST: bool, F: Faces>(
    plan: &Plan,
    faces: &F,
    i: usize,
    (p, attenuation, spot, near2, spot_band): Positional,
    g: &mut Group,
    sums: &mut [FaceSums; 2],
) {
    let needs_half = faces.specular(0) || (plan.two_side && faces.specular(1));
    let ToLight {
        l,
        dist,
        d2: d2s,
        ok,
    } = to_light(p, &g.v, near2);
    for lane in 0..LANES {
        g.redo[lane] = max(g.redo[lane], 1.0 - ok[lane]);
    }
    let mut weight = [1.0; LANES];
    if let Some(k) = attenuation {
        attenuate(k, &dist, &d2s, &mut weight, &mut g.redo);
    }
    if let Some(s) = spot {
        let mut sd = [0.0; LANES];
        for lane in 0..LANES {
            sd[lane] = -(l[0][lane] * s.dir.x + l[1][lane] * s.dir.y + l[2][lane] * s.dir.z);
        }
        let mut x = [0.0; LANES];
        for lane in 0..LANES {
            x[lane] = max(sd[lane], 0.0);
        }
        let power = pow_lanes::<FAST>(&x, s.exponent);
        for lane in 0..LANES {
            let inside = sd[lane] >= s.cos_cutoff;
            weight[lane] *= if inside { power[lane] } else { 0.0 };
            let near_edge = (sd[lane] - s.cos_cutoff).abs() <= spot_band;
            g.redo[lane] = if near_edge { 1.0 } else { g.redo[lane] };
        }
    }
    let n_dot_l = dot_lanes(&g.n, &l);
    flag_band(&n_dot_l, &g.band_positional, &mut g.redo);
    let n_dot_h = if !needs_half {
        [0.0; LANES]
    } else {
        let e = if plan.local_viewer {
            g.to_eye
        } else {
            [[0.0; LANES], [0.0; LANES], [1.0; LANES]]
        };
        half_dot::<FAST>(&l, &e, g)
    };
    accumulate::<FAST, F>(plan, faces, i, &weight, &n_dot_l, &n_dot_h, g, sums);
}

/// Unit vectors, distances and squared distances from each lane's vertex to the point `p`;
/// `ok` is 0 where the light is (almost) at the vertex — nearer than √`near2`, where its
/// direction is too uncertain — or too far for f32 (the general path's rules apply there).
struct ToLight {
    l: [Lanes; 3],
    dist: Lanes,
    d2: Lanes,
    ok: Lanes,
}

// Out of line: inlined into the per-light code the compiler left it scalar (measured).
#[inline(never)]
fn to_light(p: Vec3, v: &[Lanes; 3], near2: f32) -> ToLight {
    let mut t = ToLight {
        l: [[0.0; LANES]; 3],
        dist: [0.0; LANES],
        d2: [0.0; LANES],
        ok: [0.0; LANES],
    };
    for lane in 0..LANES {
        let d = [p.x - v[0][lane], p.y - v[1][lane], p.z - v[2][lane]];
        let d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        let ok = (d2 > near2) & (d2 < 1e30); // `&`, not `&&`: no branch
                                             // The square root and division run on every lane (on a harmless value where `ok`
                                             // fails) and the result is selected: a condition around them would become a branch.
        let inv = one_over_sqrt(if ok { d2 } else { 1.0 });
        let inv = if ok { inv } else { 0.0 };
        t.dist[lane] = d2 * inv;
        t.d2[lane] = d2;
        for k in 0..3 {
            t.l[k][lane] = d[k] * inv;
        }
        t.ok[lane] = if ok { 1.0 } else { 0.0 };
    }
    t
}

/// att = 1/(k_c + k_l·d + k_q·d²) into `weight`; lanes with att above ATTENUATION_LIMIT are
/// flagged (and get 0). Out of line, and the division on a safe value, so it vectorizes.
#[inline(never)]
fn attenuate(
    [kc, kl, kq]: [f32; 3],
    dist: &Lanes,
    d2: &Lanes,
    weight: &mut Lanes,
    redo: &mut Lanes,
) {
    for lane in 0..LANES {
        let den = kc + kl * dist[lane] + kq * d2[lane];
        let ok = if den >= 1.0 / ATTENUATION_LIMIT {
            1.0
        } else {
            0.0
        };
        weight[lane] = ok / (den + (1.0 - ok));
        redo[lane] = max(redo[lane], 1.0 - ok);
    }
}

/// a·b per lane.
#[inline(never)]
fn dot_lanes(a: &[Lanes; 3], b: &[Lanes; 3]) -> Lanes {
    let mut out = [0.0; LANES];
    for lane in 0..LANES {
        out[lane] = a[0][lane] * b[0][lane] + a[1][lane] * b[1][lane] + a[2][lane] * b[2][lane];
    }
    out
}

/// n·ĥ for a constant direction `l` and the local viewer's per-vertex eye direction.
#[inline(always)]
fn local_half<const FAST: bool>(l: Vec3, g: &mut Group) -> Lanes {
    let ls = [[l.x; LANES], [l.y; LANES], [l.z; LANES]];
    let e = g.to_eye;
    half_dot::<FAST>(&ls, &e, g)
}

/// n·unit(l + e) per lane; lanes where |l + e| is below 0.1 (f32 loses too many digits
/// normalising it) are flagged. Out of line for the same reason as `to_light`.
#[inline(never)]
fn half_dot<const FAST: bool>(l: &[Lanes; 3], e: &[Lanes; 3], g: &mut Group) -> Lanes {
    let mut out = [0.0; LANES];
    for lane in 0..LANES {
        let h = [
            l[0][lane] + e[0][lane],
            l[1][lane] + e[1][lane],
            l[2][lane] + e[2][lane],
        ];
        let h2 = h[0] * h[0] + h[1] * h[1] + h[2] * h[2];
        // Exact: below |l + e| = 0.1 the f32 ĥ loses too many digits for the oracle's last
        // level. Fast accepts that loss down to |l + e| = 10⁻⁶ (where even the direction of
        // l + e is gone); shorter sums go to the general path in both modes.
        // As arithmetic on a 0/1 mask, not `if`: the compiler turned the selects around the
        // square root into branches here, and the loop into scalar code.
        let ok = if h2 >= if FAST { 1e-12 } else { 0.01 } {
            1.0
        } else {
            0.0
        };
        let inv = one_over_sqrt(h2 + (1.0 - ok)) * ok;
        out[lane] = (g.n[0][lane] * h[0] + g.n[1][lane] * h[1] + g.n[2][lane] * h[2]) * inv;
        g.redo[lane] = max(g.redo[lane], 1.0 - ok);
    }
    out
}

/// Flags lanes whose n·VP is within `band` of 0, too close for f32 to decide the specular
/// switch.
#[inline(never)]
fn flag_band(n_dot_l: &Lanes, band: &Lanes, redo: &mut Lanes) {
    for lane in 0..LANES {
        let near = if n_dot_l[lane].abs() <= band[lane] {
            1.0
        } else {
            0.0
        };
        redo[lane] = max(redo[lane], near);
    }
}

/// Adds light `i`'s terms to both faces' sums: att·spot·(a_l·a_m + (n⊙VP)·d_l·d_m +
/// f·(n⊙ĥ)^s·s_l·s_m), the back face with −n.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn accumulate<const FAST: bool, F: Faces>(
    plan: &Plan,
    faces: &F,
    i: usize,
    weight: &Lanes,
    n_dot_l: &Lanes,
    n_dot_h: &Lanes,
    g: &mut Group,
    sums: &mut [FaceSums; 2],
) {
    let sides = if plan.two_side { 2 } else { 1 };
    for (side, sum) in sums.iter_mut().enumerate().take(sides) {
        let p = faces.products(side, i);
        let sign = if side == 0 { 1.0 } else { -1.0 };
        let mut diffuse = [0.0; LANES];
        let mut specular = [0.0; LANES];
        for lane in 0..LANES {
            let ndl = sign * n_dot_l[lane];
            diffuse[lane] = weight[lane] * max(ndl, 0.0);
        }
        if faces.specular(side) {
            let mut x = [0.0; LANES];
            for lane in 0..LANES {
                x[lane] = max(sign * n_dot_h[lane], 0.0);
            }
            // Fast: a lane whose term is below 2^-12 (x^s < 2^-12 with the weight times the
            // specular product at most 1) takes none — at most 2^-12 per light, half a level
            // with eight lights — and a group where every lane does skips the power (most
            // groups lie outside the highlights). Decided per lane, so a vertex's colour
            // does not depend on the vertices lit beside it.
            let below = faces.negligible_below(side);
            let mut negligible = [false; LANES];
            let mut all = true;
            for lane in 0..LANES {
                negligible[lane] =
                    FAST & (x[lane] < below) & (weight[lane] * p.size(2, lane) <= 1.0);
                all &= negligible[lane];
            }
            if !all {
                let power = pow_lanes::<FAST>(&x, faces.shininess(side));
                for lane in 0..LANES {
                    let ndl = sign * n_dot_l[lane];
                    specular[lane] = if ndl > 0.0 && !negligible[lane] {
                        weight[lane] * power[lane]
                    } else {
                        0.0
                    };
                }
            }
        }
        // Specular terms sum apart, added to the primary colour at the end unless separate.
        for k in 0..3 {
            for lane in 0..LANES {
                sum.primary[k][lane] +=
                    p.ambient(k, lane) * weight[lane] + p.diffuse(k, lane) * diffuse[lane];
                sum.specular[k][lane] += p.specular(k, lane) * specular[lane];
            }
        }
        for lane in 0..LANES {
            g.terms[lane] += p.size(0, lane) * weight[lane]
                + p.size(1, lane) * diffuse[lane]
                + p.size(2, lane) * specular[lane];
        }
    }
}

/// What the lane loops read of a group's two material sides: one material for every lane
/// (`Face32`, the plan's or a colour run's) or each lane's own (`LaneFaces`, colour
/// material with colours that change from vertex to vertex).
trait Faces {
    type Terms<'a>: Terms
    where
        Self: 'a;
    /// e_m + a_global·a_m of side `side`, per lane.
    fn base(&self, side: usize) -> [Lanes; 3];
    fn alpha(&self, side: usize, lane: usize) -> f32;
    /// Whether side `side` needs (n·ĥ)^s (on any lane).
    fn specular(&self, side: usize) -> bool;
    fn shininess(&self, side: usize) -> f32;
    fn negligible_below(&self, side: usize) -> f32;
    /// Light `i`'s products with side `side`.
    fn products(&self, side: usize, i: usize) -> Self::Terms<'_>;
    /// Flags the lanes the general path must light whatever the geometry.
    fn flag(&self, redo: &mut Lanes);
    /// `settled` for lane `lane`.
    fn settled(&self, plan: &Plan, sums: &[FaceSums; 2], lane: usize) -> bool;
}

/// One light's products with one side, by channel `k` (or term `c` for the sizes:
/// ambient, diffuse, specular) and lane.
trait Terms {
    fn ambient(&self, k: usize, lane: usize) -> f32;
    fn diffuse(&self, k: usize, lane: usize) -> f32;
    fn specular(&self, k: usize, lane: usize) -> f32;
    fn size(&self, c: usize, lane: usize) -> f32;
}

impl Faces for [Face32; 2] {
    type Terms<'a> = Products32;
    #[inline(always)]
    fn base(&self, side: usize) -> [Lanes; 3] {
        let b = self[side].base;
        [[b.x; LANES], [b.y; LANES], [b.z; LANES]]
    }
    #[inline(always)]
    fn alpha(&self, side: usize, _lane: usize) -> f32 {
        self[side].alpha
    }
    #[inline(always)]
    fn specular(&self, side: usize) -> bool {
        self[side].specular
    }
    #[inline(always)]
    fn shininess(&self, side: usize) -> f32 {
        self[side].shininess
    }
    #[inline(always)]
    fn negligible_below(&self, side: usize) -> f32 {
        self[side].negligible_below
    }
    #[inline(always)]
    fn products(&self, side: usize, i: usize) -> Products32 {
        self[side].products[i]
    }
    #[inline(always)]
    fn flag(&self, _redo: &mut Lanes) {}
    #[inline(always)]
    fn settled(&self, plan: &Plan, sums: &[FaceSums; 2], lane: usize) -> bool {
        settled(plan, self, sums, lane)
    }
}

impl Terms for Products32 {
    #[inline(always)]
    fn ambient(&self, k: usize, _lane: usize) -> f32 {
        self.ambient[k]
    }
    #[inline(always)]
    fn diffuse(&self, k: usize, _lane: usize) -> f32 {
        self.diffuse[k]
    }
    #[inline(always)]
    fn specular(&self, k: usize, _lane: usize) -> f32 {
        self.specular[k]
    }
    #[inline(always)]
    fn size(&self, c: usize, _lane: usize) -> f32 {
        self.size[c]
    }
}

impl Faces for LaneFaces {
    type Terms<'a> = &'a LaneProducts;
    #[inline(always)]
    fn base(&self, side: usize) -> [Lanes; 3] {
        self.sides[side].base
    }
    #[inline(always)]
    fn alpha(&self, side: usize, lane: usize) -> f32 {
        self.sides[side].alpha[lane]
    }
    #[inline(always)]
    fn specular(&self, side: usize) -> bool {
        self.sides[side].specular
    }
    #[inline(always)]
    fn shininess(&self, side: usize) -> f32 {
        self.sides[side].shininess
    }
    #[inline(always)]
    fn negligible_below(&self, side: usize) -> f32 {
        self.sides[side].negligible_below
    }
    #[inline(always)]
    fn products(&self, side: usize, i: usize) -> &LaneProducts {
        &self.sides[side].products[i]
    }
    #[inline(always)]
    fn flag(&self, redo: &mut Lanes) {
        for lane in 0..LANES {
            redo[lane] = max(redo[lane], self.misfit[lane]);
        }
    }
    /// (Not worked out per lane: such a rare lane goes to the general path, which gives
    /// the colours `settled` would have accepted.)
    #[inline(always)]
    fn settled(&self, _plan: &Plan, _sums: &[FaceSums; 2], _lane: usize) -> bool {
        false
    }
}

impl Terms for &LaneProducts {
    #[inline(always)]
    fn ambient(&self, k: usize, lane: usize) -> f32 {
        self.ambient[k][lane]
    }
    #[inline(always)]
    fn diffuse(&self, k: usize, lane: usize) -> f32 {
        self.diffuse[k][lane]
    }
    #[inline(always)]
    fn specular(&self, k: usize, lane: usize) -> f32 {
        self.specular[k][lane]
    }
    #[inline(always)]
    fn size(&self, c: usize, lane: usize) -> f32 {
        self.size[c][lane]
    }
}

/// Whether lane `lane`'s colours are what the f64 sums would give although its terms are
/// large (the guard against cancellation): each used face has no terms that can cancel, and
/// each of its channels either has none at all (it is the base exactly) or sums to well
/// above 1 — f32's relative error of ~1.5·10⁻⁵ cannot bring it to 1, so it clamps to 1 as
/// the f64 sum does. Unnormalised normals of a scaled-down model (no GL_NORMALIZE) make
/// such saturated sums on most of its vertices.
#[cold]
fn settled(plan: &Plan, faces: &[Face32; 2], sums: &[FaceSums; 2], lane: usize) -> bool {
    const SATURATED: f32 = 1.01;
    let sides = if plan.two_side { 2 } else { 1 };
    (0..sides).all(|side| {
        let (face, sum) = (&faces[side], &sums[side]);
        face.no_cancelling
            && (0..3).all(|c| {
                let (primary, specular) = (sum.primary[c][lane], sum.specular[c][lane]);
                let zero = (face.zero_primary[c], face.zero_specular[c]);
                if plan.separate {
                    (zero.0 || primary >= SATURATED) && (zero.1 || specular >= SATURATED)
                } else {
                    zero == (true, true) || primary + specular >= SATURATED
                }
            })
    })
}

#[inline(always)]
fn finish(sums: &FaceSums, lane: usize, alpha: f32, separate: bool) -> SideColor {
    let at = |c: &[Lanes; 3]| Vec3::new(c[0][lane], c[1][lane], c[2][lane]);
    let (primary, specular) = (at(&sums.primary), at(&sums.specular));
    if separate {
        SideColor {
            primary: clamp01(primary.extend(alpha)),
            secondary: clamp01(specular.extend(0.0)),
        }
    } else {
        SideColor {
            primary: clamp01((primary + specular).extend(alpha)),
            secondary: Vec4::ZERO,
        }
    }
}

/// Plain comparisons (no NaN rules, unlike f32::min / max): these map to single SIMD
/// instructions, which keeps the lane loops vectorized.
#[inline(always)]
fn min(a: f32, b: f32) -> f32 {
    if a < b {
        a
    } else {
        b
    }
}

#[inline(always)]
fn max(a: f32, b: f32) -> f32 {
    if a > b {
        a
    } else {
        b
    }
}

/// Lanes `h..h + 4` as one SSE vector (`Group::load`'s four-at-a-time decisions).
#[inline(always)]
fn four_at(a: &Lanes, h: usize) -> Vec4 {
    Vec4::from_slice(&a[h..h + 4])
}

/// Stores `x` in lanes `h..h + 4`.
#[inline(always)]
fn put_four_at(a: &mut Lanes, h: usize, x: Vec4) {
    x.write_to_slice(&mut a[h..h + 4]);
}

/// 1/√x, kept out of conditions so lane loops vectorize (see `positional`).
#[inline(always)]
fn one_over_sqrt(x: f32) -> f32 {
    1.0 / x.sqrt()
}

/// `pow_exact` over a lane group; kept out of line: inlined into the big per-light code the
/// compiler stopped vectorizing it.
#[inline(never)]
fn pow_lanes<const FAST: bool>(x: &Lanes, s: f32) -> Lanes {
    let mut out = [0.0; LANES];
    for lane in 0..LANES {
        out[lane] = if FAST {
            pow_fast(x[lane], s)
        } else {
            pow_exact(x[lane], s)
        };
    }
    out
}

/// x^s for x ≥ 0 and 0 ≤ s ≤ 128, as exp2(s·log2 x) with polynomials good to a few units
/// of f32's last place: relative error below 2·10⁻⁵ for every s ≤ 128 — far inside one level.
/// Branch-free so the lane loops vectorize. 0^s is 0, and 1 for s = 0 (as powf gives).
#[inline(always)]
pub fn pow_exact(x: f32, s: f32) -> f32 {
    pow_by(x, s, exp2(s * log2(x)))
}

/// x^s with shorter polynomials (relative error below 3·10⁻⁴ for s ≤ 128; measured in the
/// tests): the `fast` quality's power.
#[inline(always)]
pub fn pow_fast(x: f32, s: f32) -> f32 {
    pow_by(x, s, exp2_short(s * log2_short(x)))
}

/// x^s from `p` = exp2(s·log2 x) (however computed): capped, and the x = 0 cases.
#[inline(always)]
fn pow_by(x: f32, s: f32, p: f32) -> f32 {
    let p = min(p, SATURATION as f32);
    let zero = if s == 0.0 { 1.0 } else { 0.0 };
    if x > 0.0 {
        p
    } else {
        zero
    }
}

/// `log2` with the series cut after t⁵ (error below 2·10⁻⁶).
#[inline(always)]
fn log2_short(x: f32) -> f32 {
    let (exponent, t) = log2_split(x);
    let t2 = t * t;
    let ln = 2.0 * t * (1.0 + t2 * (1.0 / 3.0 + t2 * 0.2));
    exponent + ln * std::f32::consts::LOG2_E
}

/// `exp2` with Taylor cut after degree 5 (relative error below 3·10⁻⁶).
#[inline(always)]
fn exp2_short(y: f32) -> f32 {
    let (scale, z) = exp2_split(y);
    let p = 1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z * (1.0 / 24.0 + z / 120.0))));
    p * scale
}

/// log2 of x > 0 (x = 0 gives −127; only ever multiplied by s ≥ 0 and fed to `exp2`).
#[inline(always)]
fn log2(x: f32) -> f32 {
    let (exponent, t) = log2_split(x);
    let t2 = t * t;
    // ln m = 2·atanh(t) = 2(t + t³/3 + t⁵/5 + …); |t| ≤ 0.172, so five terms reach f32's ulp.
    let ln = 2.0 * t * (1.0 + t2 * (1.0 / 3.0 + t2 * (0.2 + t2 * (1.0 / 7.0 + t2 * (1.0 / 9.0)))));
    exponent + ln * std::f32::consts::LOG2_E
}

/// x = 2^e · m with m in [√½, √2): returns (e, t = (m − 1)/(m + 1)).
#[inline(always)]
fn log2_split(x: f32) -> (f32, f32) {
    let bits = x.to_bits();
    let exponent = ((bits >> 23) & 0xff) as i32 - 127;
    let m = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000);
    let big = m > std::f32::consts::SQRT_2;
    let m = if big { m * 0.5 } else { m };
    ((exponent + big as i32) as f32, (m - 1.0) / (m + 1.0))
}

/// 2^y, for y clamped to [−126, 126].
#[inline(always)]
fn exp2(y: f32) -> f32 {
    let (scale, z) = exp2_split(y);
    // e^z for |z| ≤ 0.347: Taylor to degree 7 (remainder below 6·10⁻⁹).
    let p = 1.0
        + z * (1.0
            + z * (0.5
                + z * (1.0 / 6.0
                    + z * (1.0 / 24.0 + z * (1.0 / 120.0 + z * (1.0 / 720.0 + z / 5040.0))))));
    p * scale
}

/// y clamped to [−126, 126] = k + f with k an integer and |f| ≤ ½: returns (2^k, f·ln 2).
#[inline(always)]
fn exp2_split(y: f32) -> (f32, f32) {
    let y = min(max(y, -126.0), 126.0);
    // Round to nearest by the 1.5·2^23 trick (exact for |y| < 2^22): the sum's low mantissa
    // bits are then k itself, read without a float → int conversion so the loop vectorizes.
    const ROUND: f32 = 12_582_912.0;
    let shifted = y + ROUND;
    let k = shifted - ROUND;
    let k_bits = shifted.to_bits().wrapping_sub(ROUND.to_bits());
    let scale = f32::from_bits(k_bits.wrapping_add(127) << 23);
    (scale, (y - k) * std::f32::consts::LN_2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lighting::params::{LightParam, MaterialParam};
    use crate::lighting::{LightingState, LitState};
    use crate::state::enums::Face;
    use glam::DMat4;

    /// One white light; the material's red ambient and diffuse are 0, its specular is
    /// `specular` (shininess 32), and light 0's ambient `ambient`.
    fn lit(specular: Vec4, ambient: Vec4) -> LitState {
        let mut s = LightingState::default();
        s.enabled = true;
        s.set_light_enabled(0, true);
        let mv = DMat4::IDENTITY;
        let p = Vec4::new(0.0, 1.0, 2.0, 1.0);
        s.set_light(0, LightParam::Position(p), &mv).unwrap();
        s.set_light(0, LightParam::Ambient(ambient), &mv).unwrap();
        for p in [
            MaterialParam::Ambient(Vec4::new(0.0, 0.4, 0.5, 1.0)),
            MaterialParam::Diffuse(Vec4::new(0.0, 0.4, 0.5, 1.0)),
            MaterialParam::Specular(specular),
            MaterialParam::Shininess(32.0),
        ] {
            s.set_material(Face::Front, p).unwrap();
        }
        LitState::new(s)
    }

    /// Lane 0 summed to `primary` and `specular` per channel.
    fn sums(face: &Face32, primary: [f32; 3], specular: [f32; 3]) -> [FaceSums; 2] {
        let b = face.base;
        let mut s = FaceSums::new([[b.x; LANES], [b.y; LANES], [b.z; LANES]]);
        for c in 0..3 {
            s.primary[c][0] = primary[c];
            s.specular[c][0] = specular[c];
        }
        [s, s]
    }

    #[test]
    fn settled_takes_every_channel_zero_or_saturated_and_nothing_cancelling() {
        let black = Vec4::new(0.0, 0.0, 0.0, 1.0);
        let shiny = lit(Vec4::ONE, black);
        let plan = shiny.setup().plan.as_ref().unwrap();
        let f = &plan.faces;
        assert!(f[0].no_cancelling);
        assert_eq!(
            (f[0].zero_primary, f[0].zero_specular),
            ([true, false, false], [false; 3])
        );
        let saturated = sums(&f[0], [0.0, 5.0, 5.0], [2.0; 3]);
        assert!(settled(plan, f, &saturated, 0));
        // Red is 0.5: f32 may round it differently from f64.
        let half = sums(&f[0], [0.0, 5.0, 5.0], [0.5; 3]);
        assert!(!settled(plan, f, &half, 0));
        // Without specular, red is the base exactly, whatever green and blue are.
        let matte = lit(black, black);
        let plan = matte.setup().plan.as_ref().unwrap();
        let unlit_red = sums(&plan.faces[0], [0.0, 5.0, 5.0], [0.0; 3]);
        assert!(settled(plan, &plan.faces, &unlit_red, 0));
        let dim = sums(&plan.faces[0], [0.0, 0.5, 5.0], [0.0; 3]);
        assert!(!settled(plan, &plan.faces, &dim, 0));
        // A negative light colour can cancel: never settled.
        let negative = lit(Vec4::ONE, Vec4::new(-0.5, -0.5, -0.5, 1.0));
        let plan = negative.setup().plan.as_ref().unwrap();
        assert!(!plan.faces[0].no_cancelling);
        assert!(!settled(
            plan,
            &plan.faces,
            &sums(&plan.faces[0], [5.0; 3], [5.0; 3]),
            0
        ));
    }

    #[test]
    fn pow_matches_f64_within_its_bound() {
        let mut worst: f64 = 0.0;
        for s in [
            0.0f32, 0.5, 1.0, 2.0, 5.0, 10.0, 40.0, 64.0, 100.0, 127.5, 128.0,
        ] {
            for i in 0..=20_000 {
                let x = i as f32 / 20_000.0;
                let want = (x as f64).powf(s as f64);
                let got = pow_exact(x, s) as f64;
                if want > 1e-30 {
                    worst = worst.max((got - want).abs() / want);
                } else {
                    assert!(got < 1e-30, "{x}^{s} = {got}");
                }
            }
        }
        assert!(worst < 2e-5, "relative error {worst}");
    }

    #[test]
    fn fast_approximations_stay_within_their_bounds() {
        let mut pow_err = 0f64;
        for s in [0.5f32, 1.0, 5.0, 10.0, 40.0, 100.0, 128.0] {
            for i in 1..=20_000 {
                let x = i as f32 / 20_000.0;
                let want = (x as f64).powf(s as f64);
                if want > 1e-30 {
                    pow_err = pow_err.max((pow_fast(x, s) as f64 - want).abs() / want);
                }
            }
        }
        assert!(pow_err < 3e-4, "pow {pow_err}");
        assert_eq!(pow_fast(0.0, 0.0), 1.0);
        assert_eq!(pow_fast(0.0, 3.0), 0.0);
    }

    #[test]
    fn pow_edges() {
        assert_eq!(pow_exact(0.0, 0.0), 1.0);
        assert!(pow_exact(0.0, 1.0) < 1e-37);
        assert!((pow_exact(1.0, 128.0) - 1.0).abs() < 1e-6);
        // Unnormalised normals make n·ĥ > 1: the power grows and is capped.
        assert!((pow_exact(2.0, 10.0) - 1024.0).abs() < 0.02);
        assert!(pow_exact(1e30, 128.0).is_finite());
    }
}
