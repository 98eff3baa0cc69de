//! The oracle: section 2.14.1 ("Lighting") of the OpenGL 1.5 specification transcribed line
//! by line in f64, straight from `LightingState` — no precomputation, no f32. For tests
//! and accuracy reports (and `Quality::Reference` rendering); never tuned for speed.
//!
//! The spec's names are kept: P_pli (light position), V (vertex), VP_pli (unit vector vertex
//! → light), n, ĥ_i, att_i, spot_i, f_i, e_cm, a_cm, d_cm, s_cm, s_rm, a_cs, a_cli, d_cli,
//! s_cli, k_0i, k_1i, k_2i, s_dli, s_rli, c_rli, v_bs.
//!
//! One function computes each light's summand (`Face::light_terms`): the oracle sums the
//! terms (`light_vertex`), explain reports them (`explain_vertex`) — the same arithmetic.
//!
//! Where the spec gives no answer (division by zero, NaN and infinite inputs, overflow) the
//! documented rules of docs/lighting-extremes.md apply; each is marked "RULE" below or in
//! `spec64`, the f64 pieces the oracle shares with the rendering paths' f64 fallbacks.

use glam::{DVec3, DVec4, Vec3, Vec4};

use super::lit_colors::LitColors;
use super::params::ColorControl;
use super::spec64::{
    attenuation, cap, cap3, color, cos_degrees, distance, spot_cosine, spot_factor, spot_unit,
    unit, unit_from_to, Homogeneous,
};
use super::state::{Light, LightingState, Side};

/// The colours the spec's equation gives one vertex, each clamped to [0, 1].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lit {
    pub front: DVec4,
    /// c_sec for the front face: the specular sum under SEPARATE_SPECULAR_COLOR, alpha 0.
    pub front_secondary: DVec4,
    /// The back face (two-sided lighting): the normal negated, the back material.
    pub back: DVec4,
    pub back_secondary: DVec4,
}

/// The spec's equation for one vertex, both faces.
pub fn light_vertex(state: &LightingState, eye: Vec4, normal: Vec3, vertex_color: Vec4) -> Lit {
    if !state.enabled {
        let c = color(vertex_color).clamp(DVec4::ZERO, DVec4::ONE);
        return Lit {
            front: c,
            front_secondary: DVec4::ZERO,
            back: DVec4::ZERO,
            back_secondary: DVec4::ZERO,
        };
    }
    let (front, front_secondary) = light_side(state, Side::Front, eye, normal, vertex_color);
    let (back, back_secondary) = light_side(state, Side::Back, eye, normal, vertex_color);
    Lit {
        front,
        front_secondary,
        back,
        back_secondary,
    }
}

/// The equation for one face: the sum of `Face::light_terms` over the enabled lights.
fn light_side(
    state: &LightingState,
    side: Side,
    eye: Vec4,
    normal: Vec3,
    vertex_color: Vec4,
) -> (DVec4, DVec4) {
    let face = Face::new(state, side, eye, normal, vertex_color);
    let mut sums = Sums::new(&face);
    for (index, light) in enabled_lights(state) {
        sums.add(&face.light_terms(index, light));
    }
    sums.colors(&face)
}

fn enabled_lights(state: &LightingState) -> impl Iterator<Item = (usize, &Light)> {
    state.lights().iter().enumerate().filter(|(_, l)| l.enabled)
}

/// The material colours in effect at this vertex: with GL_COLOR_MATERIAL, the tracked
/// components are the vertex's colour.
#[derive(Clone, Copy, Debug)]
struct MaterialAt {
    e_cm: DVec4,
    a_cm: DVec4,
    d_cm: DVec4,
    s_cm: DVec4,
    s_rm: f64,
    /// Whether each of e_cm, a_cm, d_cm, s_cm is the vertex colour.
    tracked: [bool; 4],
}

fn material_at(state: &LightingState, side: Side, vertex_color: Vec4) -> MaterialAt {
    let m = state.material(side);
    let tracked = state.color_material().tracked(side);
    let pick = |i: usize, own: Vec4| color(if tracked[i] { vertex_color } else { own });
    MaterialAt {
        e_cm: pick(0, m.emission),
        a_cm: pick(1, m.ambient),
        d_cm: pick(2, m.diffuse),
        s_cm: pick(3, m.specular),
        s_rm: m.shininess as f64,
        tracked,
    }
}

/// Everything of the equation for one face at one vertex that is not a light's.
struct Face {
    side: Side,
    /// The normal the face is lit with (negated for the back face).
    n: DVec3,
    m: MaterialAt,
    a_cs: DVec4,
    /// V, the vertex.
    v: Homogeneous,
    v_bs: bool,
    separate: bool,
}

impl Face {
    fn new(state: &LightingState, side: Side, eye: Vec4, normal: Vec3, vertex_color: Vec4) -> Face {
        // RULE: a normal with a NaN or infinite component lights as the zero normal.
        let n = if normal.is_finite() {
            normal.as_dvec3()
        } else {
            DVec3::ZERO
        };
        let model = state.model();
        Face {
            side,
            n: if side == Side::Back { -n } else { n },
            m: material_at(state, side, vertex_color),
            a_cs: color(model.ambient),
            v: Homogeneous::of(eye),
            v_bs: model.local_viewer,
            separate: model.color_control == ColorControl::SeparateSpecular,
        }
    }

    /// a_cm · a_cs.
    fn global_ambient(&self) -> DVec3 {
        cap3(self.m.a_cm.truncate() * self.a_cs.truncate())
    }

    /// Light `index`'s summand of the equation:
    /// att_i · spot_i · (a_cm a_cli + (n ⊙ VP_pli) d_cm d_cli + f_i (n ⊙ ĥ_i)^s_rm s_cm s_cli).
    fn light_terms(&self, index: usize, light: &Light) -> LightTerms {
        let MaterialAt {
            a_cm,
            d_cm,
            s_cm,
            s_rm,
            ..
        } = self.m;
        let (n, v) = (self.n, self.v);
        let p_pli = Homogeneous::of_light(light.position);
        let directional = !matches!(p_pli, Homogeneous::Point(_));
        let mut terms = LightTerms {
            index,
            directional,
            distance: distance(v, p_pli),
            vp: None,
            att: 0.0,
            spot: 0.0,
            spot_cos: None,
            n_dot_vp: 0.0,
            h: DVec3::ZERO,
            n_dot_h: 0.0,
            f: false,
            power: 0.0,
            a_cli: color(light.ambient).truncate(),
            d_cli: color(light.diffuse).truncate(),
            s_cli: color(light.specular).truncate(),
            ambient: DVec3::ZERO,
            diffuse: DVec3::ZERO,
            specular: DVec3::ZERO,
        };
        // VP_pli; RULE: a vertex with an undefined position is lit by no light.
        let Some(vp_pli) = unit_from_to(v, p_pli) else {
            return terms;
        };
        terms.vp = Some(vp_pli);

        // att_i = 1 / (k_0i + k_1i ‖VP_pli‖ + k_2i ‖VP_pli‖²) if P_pli's w ≠ 0, else 1.
        terms.att = if directional {
            1.0
        } else {
            attenuation(light.attenuation, terms.distance)
        };

        // spot_i = (P_pli V ⊙ ŝ_dli)^s_rli if c_rli ≠ 180 and P_pli V · ŝ_dli ≥ cos(c_rli),
        //          0 if c_rli ≠ 180 and P_pli V · ŝ_dli < cos(c_rli), 1 if c_rli = 180.
        let c_rli = light.spot_cutoff as f64;
        terms.spot = if c_rli == 180.0 {
            1.0
        } else {
            let x = spot_cosine(vp_pli, spot_unit(light.spot_direction));
            terms.spot_cos = Some(x);
            spot_factor(x, cos_degrees(c_rli), light.spot_exponent)
        };

        // ĥ_i = unit(VP_pli + VP_e) with a local viewer (v_bs), unit(VP_pli + (0 0 1)ᵀ) else.
        let vp_e = if self.v_bs {
            unit_from_to(v, Homogeneous::Point(DVec3::ZERO)).unwrap_or(DVec3::ZERO)
        } else {
            DVec3::Z
        };
        terms.h = unit(vp_pli + vp_e);
        terms.n_dot_vp = n.dot(vp_pli);
        terms.n_dot_h = n.dot(terms.h);
        // f_i = 1 if n · VP_pli > 0, else 0.
        terms.f = terms.n_dot_vp > 0.0;

        // RULE: each scalar factor capped at 2^60, each colour product at ±2^60.
        let weight = cap(terms.att * terms.spot);
        terms.ambient = cap3(a_cm.truncate() * terms.a_cli) * weight;
        terms.diffuse = cap3(d_cm.truncate() * terms.d_cli) * cap(weight * terms.n_dot_vp.max(0.0));
        if terms.f {
            // 0^0 = 1: a shininess of 0 gives the full specular colour wherever f_i = 1.
            terms.power = cap(terms.n_dot_h.max(0.0).powf(s_rm));
            terms.specular = cap3(s_cm.truncate() * terms.s_cli) * cap(weight * terms.power);
        }
        terms
    }
}

/// c_pri = e_cm + a_cm · a_cs + Σ_i …, and c_sec = Σ_i … (the specular terms) when separate.
struct Sums {
    primary: DVec3,
    secondary: DVec3,
    separate: bool,
}

impl Sums {
    fn new(face: &Face) -> Sums {
        Sums {
            primary: face.m.e_cm.truncate() + face.global_ambient(),
            secondary: DVec3::ZERO,
            separate: face.separate,
        }
    }

    fn add(&mut self, t: &LightTerms) {
        if t.vp.is_none() {
            return; // lit by no light (the terms are zero)
        }
        self.primary += t.ambient + t.diffuse;
        if self.separate {
            self.secondary += t.specular;
        } else {
            self.primary += t.specular;
        }
    }

    /// The alpha of the lit colour is d_cm's alpha; c_sec's alpha is 0. Both clamped to
    /// [0, 1].
    fn colors(&self, face: &Face) -> (DVec4, DVec4) {
        let clamp = |c: DVec4| c.clamp(DVec4::ZERO, DVec4::ONE);
        (
            clamp(self.primary.extend(face.m.d_cm.w)),
            clamp(self.secondary.extend(0.0)),
        )
    }
}

/// One light's share of one vertex's colour, term by term (`explain_vertex`).
#[derive(Clone, Debug, PartialEq)]
pub struct LightTerms {
    /// GL_LIGHTi.
    pub index: usize,
    /// w = 0: a directional light (att_i = 1).
    pub directional: bool,
    /// ‖VP_pli‖ for a positional light (infinite for a vertex at infinity).
    pub distance: f64,
    /// VP_pli, the unit vector vertex → light; None when the vertex position is undefined
    /// (NaN, infinite, or (0, 0, 0, 0)): then the light contributes nothing.
    pub vp: Option<DVec3>,
    pub att: f64,
    /// spot_i; `spot_cos` is P_pli V · ŝ_dli (None for c_rli = 180, no cone).
    pub spot: f64,
    pub spot_cos: Option<f64>,
    pub n_dot_vp: f64,
    /// ĥ_i and n · ĥ_i.
    pub h: DVec3,
    pub n_dot_h: f64,
    /// f_i: n · VP_pli > 0 (otherwise there is no specular term).
    pub f: bool,
    /// (n · ĥ_i)^s_rm (capped), 0 when f_i = 0.
    pub power: f64,
    pub a_cli: DVec3,
    pub d_cli: DVec3,
    pub s_cli: DVec3,
    /// The three terms, with att_i · spot_i applied, as the sum takes them.
    pub ambient: DVec3,
    pub diffuse: DVec3,
    pub specular: DVec3,
}

/// The lighting equation for one vertex and one face, term by term: the terms `light_vertex`
/// sums (the same `Face::light_terms` and the same sum), kept apart so that
/// `softgl run --explain` can show them. `primary` and `secondary` are `light_vertex`'s
/// colours for that face.
#[derive(Clone, Debug, PartialEq)]
pub struct VertexTerms {
    pub side: Side,
    /// The normal the face is lit with (negated for the back face).
    pub n: DVec3,
    pub e_cm: DVec4,
    pub a_cm: DVec4,
    pub d_cm: DVec4,
    pub s_cm: DVec4,
    pub s_rm: f64,
    /// Whether each of e_cm, a_cm, d_cm, s_cm is the vertex colour (GL_COLOR_MATERIAL).
    pub tracked: [bool; 4],
    pub a_cs: DVec4,
    /// a_cm · a_cs.
    pub global_ambient: DVec3,
    pub local_viewer: bool,
    /// GL_SEPARATE_SPECULAR_COLOR: the specular terms go to the secondary colour.
    pub separate: bool,
    /// The enabled lights, in order.
    pub lights: Vec<LightTerms>,
    /// The sums before clamping (RGB) and the colours after (alpha: d_cm's, and 0).
    pub primary_sum: DVec3,
    pub secondary_sum: DVec3,
    pub primary: DVec4,
    pub secondary: DVec4,
}

/// `light_vertex` for one face, with every term kept (None when lighting is off: the colour
/// is then the vertex colour).
pub fn explain_vertex(
    state: &LightingState,
    side: Side,
    eye: Vec4,
    normal: Vec3,
    vertex_color: Vec4,
) -> Option<VertexTerms> {
    if !state.enabled {
        return None;
    }
    let face = Face::new(state, side, eye, normal, vertex_color);
    let mut sums = Sums::new(&face);
    let lights: Vec<LightTerms> = enabled_lights(state)
        .map(|(index, light)| face.light_terms(index, light))
        .collect();
    for terms in &lights {
        sums.add(terms);
    }
    let (primary, secondary) = sums.colors(&face);
    let m = face.m;
    Some(VertexTerms {
        side: face.side,
        n: face.n,
        e_cm: m.e_cm,
        a_cm: m.a_cm,
        d_cm: m.d_cm,
        s_cm: m.s_cm,
        s_rm: m.s_rm,
        tracked: m.tracked,
        a_cs: face.a_cs,
        global_ambient: face.global_ambient(),
        local_viewer: face.v_bs,
        separate: face.separate,
        lights,
        primary_sum: sums.primary,
        secondary_sum: sums.secondary,
        primary,
        secondary,
    })
}

/// `shade` with the oracle's colours (rounded to f32): same contract as `lighting::shade`.
pub fn shade_reference(
    state: &LightingState,
    eye: &[Vec4],
    eye_normal: &[Vec3],
    color: &[Vec4],
    out: &mut LitColors<'_>,
) {
    if !state.enabled {
        out.front.extend(color.iter().map(|&c| {
            light_vertex(state, Vec4::ZERO, Vec3::ZERO, c)
                .front
                .as_vec4()
        }));
        return;
    }
    for ((&e, &n), &c) in eye.iter().zip(eye_normal).zip(color) {
        let lit = light_vertex(state, e, n, c);
        out.front.push(lit.front.as_vec4());
        if state.separate_specular() {
            out.front_secondary.push(lit.front_secondary.as_vec4());
        }
        if state.two_sided() {
            out.back.push(lit.back.as_vec4());
            if state.separate_specular() {
                out.back_secondary.push(lit.back_secondary.as_vec4());
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lighting::params::{LightModelParam, LightParam, MaterialParam};
    use crate::state::enums::Face;
    use glam::DMat4;

    fn close(a: DVec4, b: DVec4) -> bool {
        // The state holds f32 values (0.2f32 ≠ 0.2): compare to f32 precision.
        (a - b).abs().max_element() < 1e-6
    }

    /// Default state, GL_LIGHT0 on: white directional light along +z.
    fn lit_default() -> LightingState {
        let mut s = LightingState::default();
        s.enabled = true;
        s.set_light_enabled(0, true);
        s
    }

    #[test]
    fn default_light_facing_the_viewer() {
        let s = lit_default();
        let lit = light_vertex(&s, Vec4::new(0.0, 0.0, -5.0, 1.0), Vec3::Z, Vec4::ONE);
        // 0.2·0.2 (global ambient) + 0.8 (diffuse) = 0.84; specular material is black.
        assert!(
            close(lit.front, DVec4::new(0.84, 0.84, 0.84, 1.0)),
            "{:?}",
            lit.front
        );
        // The back face sees n = −z: only the global ambient.
        assert!(close(lit.back, DVec4::new(0.04, 0.04, 0.04, 1.0)));
    }

    #[test]
    fn zero_normal_gets_no_diffuse_or_specular() {
        let mut s = lit_default();
        s.set_material(Face::Front, MaterialParam::Specular(Vec4::ONE))
            .unwrap();
        let lit = light_vertex(&s, Vec4::new(1.0, 2.0, -5.0, 1.0), Vec3::ZERO, Vec4::ONE);
        assert!(close(lit.front, DVec4::new(0.04, 0.04, 0.04, 1.0)));
    }

    #[test]
    fn shininess_zero_gives_full_specular_where_lit() {
        let mut s = lit_default();
        s.set_material(
            Face::Front,
            MaterialParam::Specular(Vec4::new(0.5, 0.5, 0.5, 1.0)),
        )
        .unwrap();
        s.set_light_model(LightModelParam::ColorControl(
            ColorControl::SeparateSpecular,
        ));
        // n·L = 0.6 > 0; n·ĥ may be anything: 0^0 = x^0 = 1.
        let n = Vec3::new(0.8, 0.0, 0.6);
        let lit = light_vertex(&s, Vec4::new(0.0, 0.0, -1.0, 1.0), n, Vec4::ONE);
        assert!(close(lit.front_secondary, DVec4::new(0.5, 0.5, 0.5, 0.0)));
        assert!(close(
            lit.front,
            DVec4::new(0.04 + 0.48, 0.04 + 0.48, 0.04 + 0.48, 1.0)
        ));
    }

    /// The lecture's spot light: (−2, 2, 1, 1), direction (−1, −1, 0), attenuation 1.5 / 0.5 /
    /// 0.2, cutoff 45, exponent 2 — worked by hand for a vertex on its axis.
    #[test]
    fn lecture_spot_light_on_axis() {
        let mut s = LightingState::default();
        s.enabled = true;
        s.set_light_enabled(1, true);
        let mv = DMat4::IDENTITY;
        for p in [
            LightParam::Diffuse(Vec4::ONE),
            LightParam::Position(Vec4::new(-2.0, 2.0, 1.0, 1.0)),
            LightParam::SpotDirection(Vec3::new(-1.0, -1.0, 0.0)),
            LightParam::ConstantAttenuation(1.5),
            LightParam::LinearAttenuation(0.5),
            LightParam::QuadraticAttenuation(0.2),
            LightParam::SpotCutoff(45.0),
            LightParam::SpotExponent(2.0),
        ] {
            s.set_light(1, p, &mv).unwrap();
        }
        s.set_light_model(LightModelParam::Ambient(Vec4::new(0.0, 0.0, 0.0, 1.0)));
        // Vertex 2 units down the axis: (−2−√2, 2−√2, 1); normal towards the light.
        let r = std::f64::consts::SQRT_2;
        let v = Vec4::new((-2.0 - r) as f32, (2.0 - r) as f32, 1.0, 1.0);
        let n = Vec3::new(1.0, 1.0, 0.0).normalize();
        let lit = light_vertex(&s, v, n, Vec4::ONE);
        let att = 1.0 / (1.5 + 0.5 * 2.0 + 0.2 * 4.0);
        let expect = att * 0.8; // spot = 1^2 on the axis, n·L = 1, diffuse 0.8
        assert!(
            (lit.front.x - expect).abs() < 1e-6,
            "{} vs {expect}",
            lit.front.x
        );
    }

    /// `explain_vertex`'s colours are `light_vertex`'s, bit for bit, over lights of every
    /// kind, both faces, colour material and both colour controls.
    #[test]
    fn explained_terms_sum_to_the_oracles_colour() {
        let mut s = LightingState::default();
        s.enabled = true;
        let mv = DMat4::IDENTITY;
        for (i, p) in [
            LightParam::Position(Vec4::new(1.0, 2.0, 3.0, 0.0)),
            LightParam::Position(Vec4::new(-2.0, 2.0, 1.0, 1.0)),
            LightParam::SpotDirection(Vec3::new(-1.0, -1.0, -1.0)),
            LightParam::SpotCutoff(60.0),
            LightParam::SpotExponent(3.0),
            LightParam::LinearAttenuation(0.3),
            LightParam::Specular(Vec4::new(0.9, 0.8, 0.7, 1.0)),
        ]
        .into_iter()
        .enumerate()
        {
            let light = (i % 3) + 1;
            s.set_light_enabled(light, true);
            s.set_light(light, p, &mv).unwrap();
            s.set_light(
                light,
                LightParam::Diffuse(Vec4::new(0.5, 0.6, 0.7, 1.0)),
                &mv,
            )
            .unwrap();
        }
        s.set_light_enabled(0, true);
        s.set_material(
            Face::FrontAndBack,
            MaterialParam::Specular(Vec4::new(0.6, 0.6, 0.6, 1.0)),
        )
        .unwrap();
        s.set_material(Face::Front, MaterialParam::Shininess(20.0))
            .unwrap();
        s.set_material(
            Face::Back,
            MaterialParam::Emission(Vec4::new(0.1, 0.0, 0.2, 1.0)),
        )
        .unwrap();
        let vertices = [
            (Vec4::new(0.3, -0.2, -4.0, 1.0), Vec3::new(0.2, 0.5, 0.8)),
            (Vec4::new(-1.0, 1.0, -2.0, 1.0), Vec3::new(-0.6, 0.0, 0.8)),
            (Vec4::new(1.0, 0.0, 0.0, 0.0), Vec3::Z),
            (Vec4::new(f32::NAN, 0.0, -1.0, 1.0), Vec3::Y),
        ];
        for separate in [false, true] {
            for local in [false, true] {
                for cm in [false, true] {
                    let control = if separate {
                        ColorControl::SeparateSpecular
                    } else {
                        ColorControl::SingleColor
                    };
                    s.set_light_model(LightModelParam::ColorControl(control));
                    s.set_light_model(LightModelParam::LocalViewer(local));
                    s.set_color_material_enabled(cm, Vec4::new(0.9, 0.3, 0.1, 0.5));
                    for &(eye, n) in &vertices {
                        let c = Vec4::new(0.2, 0.7, 0.4, 0.8);
                        let lit = light_vertex(&s, eye, n, c);
                        let f = explain_vertex(&s, Side::Front, eye, n, c).unwrap();
                        let b = explain_vertex(&s, Side::Back, eye, n, c).unwrap();
                        assert_eq!((f.primary, f.secondary), (lit.front, lit.front_secondary));
                        assert_eq!((b.primary, b.secondary), (lit.back, lit.back_secondary));
                        assert_eq!(f.lights.len(), 4);
                    }
                }
            }
        }
        s.enabled = false;
        assert!(explain_vertex(&s, Side::Front, Vec4::W, Vec3::Z, Vec4::ONE).is_none());
    }

    #[test]
    fn vertex_at_infinity_uses_the_homogeneous_rules() {
        let mut s = lit_default();
        // Positional light at the origin, vertex at infinity along +x: VP = −x.
        s.set_light(
            0,
            LightParam::Position(Vec4::new(0.0, 0.0, 0.0, 1.0)),
            &DMat4::IDENTITY,
        )
        .unwrap();
        let lit = light_vertex(&s, Vec4::new(1.0, 0.0, 0.0, 0.0), Vec3::NEG_X, Vec4::ONE);
        assert!(close(lit.front, DVec4::new(0.84, 0.84, 0.84, 1.0)));
    }
}
