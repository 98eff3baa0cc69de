//! `shade`, the per-vertex lighting used for rendering: the specialized lane kernel
//! (`kernel`) where the state has a plan, the general path (`general`) otherwise, at the
//! accuracy of the quality mode.

use glam::{Vec3, Vec4};

use super::general::{clamp01, shade_general_setup};
use super::geometry::Inputs;
use super::kernel::{self, Accuracy};
use super::lit_colors::LitColors;
use super::setup::LitState;

/// Shades one vertex per entry of `color` (with `eye` and `eye_normal` of the same length when
/// lighting is on) and APPENDS to `out.front`, and to `out.front_secondary` when
/// `separate_specular()`, `out.back` when `two_sided()`, `out.back_secondary` when both.
/// Lighting off: `out.front` gets the colour clamped to [0, 1] and nothing else is appended.
///
/// The precomputed setup is `state`'s own (built on its first use, shared by its clones). This is the
/// `exact` quality: the specialized kernel where the state has a plan, the general path
/// otherwise.
pub fn shade(
    state: &LitState,
    eye: &[Vec4],
    eye_normal: &[Vec3],
    color: &[Vec4],
    out: &mut LitColors<'_>,
) {
    shade_with(state, Accuracy::Exact, eye, eye_normal, color, out);
}

/// `shade` at the given accuracy (`Fast` for the `fast` quality), on inputs that are the
/// oracle's own.
pub fn shade_with(
    state: &LitState,
    accuracy: Accuracy,
    eye: &[Vec4],
    eye_normal: &[Vec3],
    color: &[Vec4],
    out: &mut LitColors<'_>,
) {
    shade_by(
        state,
        Some(accuracy),
        &Inputs::EXACT,
        eye,
        eye_normal,
        color,
        out,
    );
}

/// `shade_with` on eye positions and normals transformed in f32: `inputs` says how far they
/// may be from the oracle's and gives the oracle's for the decisions redone in f64.
pub fn shade_rounded(
    state: &LitState,
    accuracy: Accuracy,
    inputs: &Inputs,
    eye: &[Vec4],
    eye_normal: &[Vec3],
    color: &[Vec4],
    out: &mut LitColors<'_>,
) {
    shade_by(state, Some(accuracy), inputs, eye, eye_normal, color, out);
}

/// `shade` by the general path alone, whatever the state (for benchmarks and tests of the
/// specialization).
pub fn shade_general(
    state: &LitState,
    eye: &[Vec4],
    eye_normal: &[Vec3],
    color: &[Vec4],
    out: &mut LitColors<'_>,
) {
    shade_by(state, None, &Inputs::EXACT, eye, eye_normal, color, out);
}

/// The kernel at `kernel`'s accuracy where the state has a plan, the general path where it
/// has none or `kernel` is None.
fn shade_by(
    state: &LitState,
    kernel: Option<Accuracy>,
    inputs: &Inputs,
    eye: &[Vec4],
    eye_normal: &[Vec3],
    color: &[Vec4],
    out: &mut LitColors<'_>,
) {
    if !state.enabled {
        out.front.extend(color.iter().map(|&c| clamp01(c)));
        return;
    }
    let setup = state.setup();
    match (kernel, &setup.plan) {
        (Some(accuracy), Some(plan)) => {
            kernel::shade_plan(plan, setup, accuracy, inputs, eye, eye_normal, color, out)
        }
        _ => shade_general_setup(setup, inputs, eye, eye_normal, color, out),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lighting::params::{LightParam, MaterialParam};
    use crate::lighting::reference;
    use crate::lighting::LightingState;
    use crate::state::enums::Face;
    use glam::DMat4;

    /// Owned colour arrays for `LitColors`: front, front secondary, back, back secondary.
    #[derive(Default)]
    struct Arrays([Vec<Vec4>; 4]);

    impl Arrays {
        fn colors(&mut self) -> LitColors<'_> {
            let [front, front_secondary, back, back_secondary] = &mut self.0;
            LitColors {
                front,
                front_secondary,
                back,
                back_secondary,
            }
        }
    }

    fn shade_one(s: &LightingState, eye: Vec4, n: Vec3) -> Vec4 {
        let mut out = Arrays::default();
        shade(
            &LitState::new(s.clone()),
            &[eye],
            &[n],
            &[Vec4::ONE],
            &mut out.colors(),
        );
        out.0[0][0]
    }

    /// A light with zero attenuation (weight 2^60) whose ambient and diffuse terms cancel up
    /// to n·VP − 1 ≈ 10⁻⁸: f32 factors would round that away; the rounding guard redoes the
    /// vertex in f64 and agrees with the oracle.
    #[test]
    fn cancelling_huge_terms_are_redone_in_f64() {
        let mut s = LightingState::default();
        s.enabled = true;
        s.set_light_enabled(0, true);
        let mv = DMat4::IDENTITY;
        for p in [
            LightParam::Position(Vec4::new(1000.0, 1000.0, 1000.0, 1.0)),
            LightParam::Ambient(Vec4::new(-0.75, -0.75, -0.75, 1.0)),
            LightParam::Diffuse(Vec4::new(0.75, 0.75, 0.75, 1.0)),
            LightParam::ConstantAttenuation(0.0),
        ] {
            s.set_light(0, p, &mv).unwrap();
        }
        for p in [
            MaterialParam::Ambient(Vec4::ONE),
            MaterialParam::Diffuse(Vec4::ONE),
            MaterialParam::Emission(Vec4::new(0.5, 0.5, 0.5, 1.0)),
        ] {
            s.set_material(Face::Front, p).unwrap();
        }
        let eye = Vec4::new(0.0, 0.0, 0.0, 1.0);
        // Normals within a few ulps of VP, so that n·VP − 1 takes both signs.
        for k in -40..40 {
            let n = (Vec3::ONE + Vec3::new(0.0, 0.0, k as f32 * 6e-8)).normalize();
            let want = reference::light_vertex(&s, eye, n, Vec4::ONE)
                .front
                .as_vec4();
            assert_eq!(shade_one(&s, eye, n), want, "nudge {k}");
        }
    }

    /// Issue 12's small draws: eight positional lights of which only light 0 has colours
    /// (the others are at their black defaults), specular, a material with a zero red
    /// component, and normals 100 long (a model scaled by 0.01 without GL_NORMALIZE), so
    /// that most vertices' terms are far above the rounding guard's limit.
    fn saturating_state(ambient: Vec4) -> LightingState {
        let mut s = LightingState::default();
        s.enabled = true;
        let mv = DMat4::IDENTITY;
        for l in 0..8 {
            s.set_light_enabled(l, true);
            let p = Vec4::new((l as f32).cos(), (l as f32).sin(), 2.0, 1.0);
            s.set_light(l, LightParam::Position(p), &mv).unwrap();
        }
        s.set_light(0, LightParam::Ambient(ambient), &mv).unwrap();
        for p in [
            MaterialParam::Ambient(Vec4::new(0.0, 0.4, 0.5, 1.0)),
            MaterialParam::Diffuse(Vec4::new(0.0, 0.4, 0.5, 1.0)),
            MaterialParam::Specular(Vec4::ONE),
            MaterialParam::Shininess(32.0),
        ] {
            s.set_material(Face::Front, p).unwrap();
        }
        s
    }

    /// Vertices of small cubes around the view, with normals 100 long.
    fn saturating_vertices() -> (Vec<Vec4>, Vec<Vec3>) {
        let mut eye = Vec::new();
        let mut normal = Vec::new();
        for i in 0..400 {
            let t = i as f32 * 0.37;
            eye.push(Vec4::new(
                t.sin(),
                (1.3 * t).cos(),
                0.01 * (t.cos() - 0.5),
                1.0,
            ));
            let n = Vec3::new(t.cos(), (0.7 * t).sin(), (2.1 * t).cos());
            normal.push(n.normalize() * 100.0);
        }
        (eye, normal)
    }

    fn shade_all(s: &LightingState, general: bool) -> Vec<Vec4> {
        let (eye, normal) = saturating_vertices();
        let color = vec![Vec4::ONE; eye.len()];
        let lit = LitState::new(s.clone());
        let mut out = Arrays::default();
        if general {
            shade_general(&lit, &eye, &normal, &color, &mut out.colors());
        } else {
            shade(&lit, &eye, &normal, &color, &mut out.colors());
        }
        std::mem::take(&mut out.0[0])
    }

    /// The kernel lights the vertices whose terms pass the rounding guard's limit but whose
    /// colours are settled (every channel zero or saturated) itself, and gets the general
    /// path's f64 colours exactly; a light without colours is left out of its plan.
    #[test]
    fn settled_large_terms_light_as_the_general_path_does() {
        let s = saturating_state(Vec4::new(0.0, 0.0, 0.0, 1.0));
        let lit = LitState::new(s.clone());
        let plan = lit.setup().plan.as_ref().expect("a plan");
        assert_eq!(plan.lights.len(), 1, "the seven dark lights are left out");
        assert_eq!(plan.lights[0].0, 0);
        let (kernel, general) = (shade_all(&s, false), shade_all(&s, true));
        assert_eq!(kernel, general);
        // The scene is what the rule is for: most colours saturate, red stays 0 unlit.
        let saturated = kernel.iter().filter(|c| c.z == 1.0).count();
        assert!(saturated > 100, "{saturated} saturated");
        assert!(kernel.iter().any(|c| c.x == 0.0 && c.z == 1.0));
    }

    /// With a negative colour the terms can cancel: the guard keeps redoing such vertices in
    /// f64, and the kernel's colours stay the general path's (and the oracle's).
    #[test]
    fn cancelling_colours_keep_the_rounding_guard() {
        let s = saturating_state(Vec4::new(-0.5, -0.5, -0.5, 1.0));
        let lit = LitState::new(s.clone());
        let face = &lit.setup().plan.as_ref().expect("a plan").faces[0];
        assert!(!face.no_cancelling);
        let kernel = shade_all(&s, false);
        assert_eq!(kernel, shade_all(&s, true));
        let (eye, normal) = saturating_vertices();
        for (i, c) in kernel.iter().enumerate() {
            let want = reference::light_vertex(&s, eye[i], normal[i], Vec4::ONE).front;
            let diff = (*c - want.as_vec4()).abs().max_element();
            assert!(diff <= 1.0 / 255.0, "vertex {i}: {c} against {want:?}");
        }
    }

    #[test]
    fn unlit_is_the_clamped_colour() {
        let s = LightingState::default();
        let mut out = Arrays::default();
        shade(
            &LitState::new(s),
            &[],
            &[],
            &[Vec4::new(2.0, -1.0, f32::NAN, 0.5)],
            &mut out.colors(),
        );
        assert_eq!(out.0[0], vec![Vec4::new(1.0, 0.0, 0.0, 0.5)]);
        assert!(out.0[1].is_empty() && out.0[2].is_empty() && out.0[3].is_empty());
    }
}
