//! The general per-vertex lighting, on a `LightingSetup`, for any state: the geometry of each
//! light in f32 (or, where f32 could decide wrongly, in f64 — see `geometry`), the colour
//! sums in f64. Sums are the one place where f32 cannot be made careful cheaply: capped terms
//! of ±2^60 (an infinite colour, a zero attenuation) may cancel and leave a small colour, which
//! f32's 24 bits would lose. Products of f32 values are exact in f64, so this costs a few
//! conversions per light. Results stay within one 8-bit level of the f64 oracle. The
//! specialized kernel falls back to `light_vertex` for the vertices it cannot light.

use std::cell::RefCell;

use glam::{DVec3, Vec3, Vec4};

use super::geometry::{geometry32, geometry64, Factors, Inputs, Specular, Vertex32};
use super::lit_colors::LitColors;
use super::setup::{Face64, LightingSetup, Products64};

pub(super) fn shade_general_setup(
    setup: &LightingSetup,
    inputs: &Inputs,
    eye: &[Vec4],
    eye_normal: &[Vec3],
    color: &[Vec4],
    out: &mut LitColors<'_>,
) {
    let mut tracked = TrackedFaces::new();
    for (i, ((&e, &n), &c)) in eye.iter().zip(eye_normal).zip(color).enumerate() {
        let faces = tracked.faces(setup, c);
        push_lit(setup, light_vertex(setup, faces, e, n, inputs, i), out);
    }
}

/// The general path over vertices that share `faces` (one colour under colour material).
pub(super) fn shade_general_faces(
    setup: &LightingSetup,
    faces: [&Face64; 2],
    inputs: &Inputs,
    eye: &[Vec4],
    eye_normal: &[Vec3],
    out: &mut LitColors<'_>,
) {
    for (i, (&e, &n)) in eye.iter().zip(eye_normal).enumerate() {
        push_lit(setup, light_vertex(setup, faces, e, n, inputs, i), out);
    }
}

/// Appends one vertex's colours to the arrays the state fills.
pub(super) fn push_lit(setup: &LightingSetup, lit: [SideColor; 2], out: &mut LitColors<'_>) {
    out.front.push(lit[0].primary);
    if setup.separate_specular {
        out.front_secondary.push(lit[0].secondary);
    }
    if setup.two_side {
        out.back.push(lit[1].primary);
        if setup.separate_specular {
            out.back_secondary.push(lit[1].secondary);
        }
    }
}

/// The lit colours of one side, clamped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SideColor {
    pub primary: Vec4,
    /// The specular part under GL_SEPARATE_SPECULAR_COLOR (alpha 0); zero otherwise.
    pub secondary: Vec4,
}

/// Lights one vertex, vertex `index` of `inputs`: front (and back, when two-sided) colours.
/// The f32 geometry decides where it can; every light it declines is lit in f64 on the
/// oracle's inputs of the vertex.
pub fn light_vertex(
    setup: &LightingSetup,
    faces: [&Face64; 2],
    eye: Vec4,
    normal: Vec3,
    inputs: &Inputs,
    index: usize,
) -> [SideColor; 2] {
    let n = usable(normal);
    let two = setup.two_side;
    let spec = Specular {
        needed: [faces[0].any_specular, two && faces[1].any_specular],
        shininess: [faces[0].shininess, faces[1].shininess],
    };
    let fv = Vertex32::new(eye, n, setup, inputs);
    // The oracle's inputs, computed at the first light f32 declines.
    let mut exact = None;
    let mut oracle = || {
        *exact.get_or_insert_with(|| {
            let (e, n) = inputs.oracle_of(index, eye, n);
            (e, usable(n))
        })
    };
    let (mut front, mut back) = sum_lights(setup, faces, &mut oracle, &spec, fv.as_ref());
    // The f32 factors are good to ~1.5·10⁻⁵ of the terms they make. If those terms were
    // large they may have cancelled to a small colour the rounding would swamp: then only
    // the f64 factors (the oracle's arithmetic) give the right answer.
    if front.f32_terms > F32_TERMS_LIMIT || (two && back.f32_terms > F32_TERMS_LIMIT) {
        (front, back) = sum_lights(setup, faces, &mut oracle, &spec, None);
    }
    [
        front.finish(faces[0].alpha),
        if two {
            back.finish(faces[1].alpha)
        } else {
            SideColor::ZERO
        },
    ]
}

/// A normal with a NaN or infinite component has no usable direction: it lights as zero.
fn usable(normal: Vec3) -> Vec3 {
    if normal.is_finite() {
        normal
    } else {
        Vec3::ZERO
    }
}

/// Above this total size of f32-made terms the rounding guard redoes a vertex in f64: with a
/// relative error of 1.5·10⁻⁵, 128 keeps the worst case at half an 8-bit level. Ordinary
/// scenes (colours and factors at most 1, up to 8 lights) stay below 24.
pub(super) const F32_TERMS_LIMIT: f64 = 128.0;

/// The lighting sums of both faces, each light's geometry in f32 where `fv` is given and the
/// f32 geometry accepts, in f64 on the `oracle`'s eye position and normal otherwise.
fn sum_lights(
    setup: &LightingSetup,
    faces: [&Face64; 2],
    oracle: &mut dyn FnMut() -> (Vec4, Vec3),
    spec: &Specular,
    fv: Option<&Vertex32>,
) -> (Sum, Sum) {
    let mut front = Sum::new(faces[0], setup.separate_specular);
    let mut back = Sum::new(faces[1], setup.separate_specular);
    for (i, light) in setup.lights.iter().enumerate() {
        // (Its products are zero: it would add exactly nothing.)
        if light.is_dark() {
            continue;
        }
        let (g, f32_made) = match fv.and_then(|fv| geometry32(light, fv, setup, spec)) {
            Some(g) => (g, true),
            None => {
                let (eye, n) = oracle();
                (geometry64(light, eye, n, setup.local_viewer, spec), false)
            }
        };
        if !g.contributes() {
            continue;
        }
        front.add(g.weight, &g.faces[0], &faces[0].products[i], f32_made);
        if setup.two_side {
            back.add(g.weight, &g.faces[1], &faces[1].products[i], f32_made);
        }
    }
    (front, back)
}

impl SideColor {
    const ZERO: SideColor = SideColor {
        primary: Vec4::ZERO,
        secondary: Vec4::ZERO,
    };
}

/// The running sum of the lighting equation for one side.
struct Sum {
    primary: DVec3,
    specular: DVec3,
    separate: bool,
    /// Σ of the sizes of the terms made from f32 factors (for the rounding guard).
    f32_terms: f64,
}

impl Sum {
    /// Starts at e_m + a_global·a_m.
    fn new(face: &Face64, separate: bool) -> Self {
        Sum {
            primary: face.base,
            specular: DVec3::ZERO,
            separate,
            f32_terms: 0.0,
        }
    }

    /// att·spot·(a_l·a_m + (n⊙VP)·d_l·d_m + f·(n⊙ĥ)^s·s_l·s_m) for one light, from the
    /// factors `geometry` computed.
    #[inline]
    fn add(&mut self, weight: f64, k: &Factors, p: &Products64, f32_made: bool) {
        if f32_made {
            self.f32_terms += p.size.dot(DVec3::new(weight, k.diffuse, k.specular));
        }
        self.primary += p.ambient * weight + p.diffuse * k.diffuse;
        if k.specular != 0.0 {
            let term = p.specular * k.specular;
            if self.separate {
                self.specular += term;
            } else {
                self.primary += term;
            }
        }
    }

    fn finish(self, alpha: f32) -> SideColor {
        SideColor {
            primary: clamp01(self.primary.as_vec3().extend(alpha)),
            secondary: clamp01(self.specular.as_vec3().extend(0.0)),
        }
    }
}

/// Colour material: the tracked material components are each vertex's colour, so the
/// faces they belong to are rebuilt per colour (only when the colour changes between
/// consecutive vertices — one glColor per object costs one rebuild per batch).
pub(super) struct TrackedFaces {
    /// Only a tracked side's is used (rebuilt whole for its first colour).
    faces: [Face64; 2],
    last: Option<Vec4>,
}

thread_local! {
    /// The faces of the thread's last `TrackedFaces`, kept for the next one: a draw of a
    /// program of many small draws under colour material allocated them anew each time.
    static SPARE_FACES: RefCell<[Face64; 2]> = RefCell::default();
}

impl TrackedFaces {
    pub(super) fn new() -> Self {
        TrackedFaces {
            faces: SPARE_FACES.take(),
            last: None,
        }
    }

    pub(super) fn faces<'a>(
        &'a mut self,
        setup: &'a LightingSetup,
        color: Vec4,
    ) -> [&'a Face64; 2] {
        if setup.tracked == [None, None] {
            return [&setup.faces[0], &setup.faces[1]];
        }
        if self.last != Some(color) {
            for side in 0..2 {
                if let Some(mask) = &setup.tracked[side] {
                    let m = setup.materials[side].with_tracked(mask, color);
                    self.faces[side].rebuild(&m, &setup.lights, setup.global_ambient);
                }
            }
            self.last = Some(color);
        }
        let pick = |side: usize| {
            if setup.tracked[side].is_some() {
                &self.faces[side]
            } else {
                &setup.faces[side]
            }
        };
        [pick(0), pick(1)]
    }
}

impl Drop for TrackedFaces {
    fn drop(&mut self) {
        SPARE_FACES.set(std::mem::take(&mut self.faces));
    }
}

/// Clamps to [0, 1]; NaN becomes 0 (the unlit path may see NaN colours).
pub fn clamp01(c: Vec4) -> Vec4 {
    let c = Vec4::select(c.is_nan_mask(), Vec4::ZERO, c);
    c.clamp(Vec4::ZERO, Vec4::ONE)
}
