//! `LightingSetup`: what the per-vertex evaluation needs, derived from `LightingState` once
//! per state change — the enabled lights only, each classified (directional, positional,
//! spot, attenuated or not) and with its colour products premultiplied per material side.

use glam::{DVec3, Vec3, Vec4};

use super::geometry::{cos_degrees, spot_factor64, unit64};
use super::kernel::Plan;
use super::params::ColorControl;
use super::state::{Component, LightingState, Material, Side};
use super::SATURATION;

/// A light as the f64 (careful) path sees it.
#[derive(Clone, Copy, Debug)]
pub enum Source {
    /// w = 0. `raw` is the eye-space xyz (the spec's rule for vertices at infinity uses it),
    /// `unit` its direction (zero for a zero vector). A NaN or infinite eye-space position is
    /// taken as (0, 0, 0, 0), the zero direction: only the light's ambient term reaches the
    /// surface (documented choice; it is what Mesa shows).
    Directional { raw: DVec3, unit: DVec3 },
    /// w ≠ 0: the point xyz / w.
    Positional { point: DVec3 },
}

/// The same light prepared for the f32 (fast) path.
#[derive(Clone, Copy, Debug)]
pub enum Fast {
    /// Not exactly representable for the f32 path (w ∉ {0, 1}, huge coordinates):
    /// every vertex takes the careful path for this light.
    None,
    /// VP is the same for every vertex, and so is att · spot (`weight`). `half_infinite` is
    /// ĥ for the infinite viewer, None where L + (0,0,1) is too short to normalise in f32.
    Directional {
        l: Vec3,
        weight: f32,
        half_infinite: Option<Vec3>,
    },
    /// w = 1 exactly: the point, as given.
    Positional { p: Vec3 },
}

/// A spot light's cone; absent when the cutoff is 180.
#[derive(Clone, Copy, Debug)]
pub struct Spot {
    /// The unit spot direction (zero for a zero or non-finite direction).
    pub dir64: DVec3,
    pub dir: Vec3,
    pub cos_cutoff64: f64,
    pub cos_cutoff: f32,
    pub exponent: f32,
}

/// One enabled light.
#[derive(Clone, Copy, Debug)]
pub struct LightSetup {
    pub source: Source,
    pub fast: Fast,
    /// (k_c, k_l, k_q), or None where the attenuation factor is identically 1 (directional
    /// lights, and positional ones with the default (1, 0, 0)).
    pub attenuation: Option<[f32; 3]>,
    pub spot: Option<Spot>,
    /// Light colours, sanitised (see `sanitize`).
    pub ambient: Vec3,
    pub diffuse: Vec3,
    pub specular: Vec3,
}

/// The colour products of one light with one material side. In f64: a product of two f32
/// values is exact there, and the sums they enter may cancel terms of 2^60 (see `eval`).
#[derive(Clone, Copy, Debug, Default)]
pub struct Products {
    pub ambient: DVec3,
    pub diffuse: DVec3,
    pub specular: DVec3,
    /// The largest |component| of each product (ambient, diffuse, specular): bounds the terms
    /// the products make, for the rounding guard in `eval`.
    pub size: DVec3,
}

/// A material's colours, sanitised, as the evaluation uses them.
#[derive(Clone, Copy, Debug)]
pub struct MaterialColors {
    pub emission: Vec4,
    pub ambient: Vec4,
    pub diffuse: Vec4,
    pub specular: Vec4,
    pub shininess: f32,
}

impl MaterialColors {
    fn from_material(m: &Material) -> Self {
        MaterialColors {
            emission: sanitize(m.emission),
            ambient: sanitize(m.ambient),
            diffuse: sanitize(m.diffuse),
            specular: sanitize(m.specular),
            shininess: m.shininess,
        }
    }

    /// These colours with the tracked components replaced by a vertex's colour.
    pub fn with_tracked(&self, tracked: &[bool; 4], color: Vec4) -> Self {
        let c = sanitize(color);
        let pick = |i: usize, own: Vec4| if tracked[i] { c } else { own };
        MaterialColors {
            emission: pick(0, self.emission),
            ambient: pick(1, self.ambient),
            diffuse: pick(2, self.diffuse),
            specular: pick(3, self.specular),
            shininess: self.shininess,
        }
    }
}

/// Everything that depends on one material side: e_m + a_global·a_m, the alpha, the shininess
/// and one `Products` per enabled light.
#[derive(Clone, Debug, Default)]
pub struct FaceSetup {
    pub base: DVec3,
    pub alpha: f32,
    pub shininess: f32,
    pub products: Vec<Products>,
    /// Whether any light's specular product is non-zero (otherwise ĥ is never computed).
    pub any_specular: bool,
}

impl FaceSetup {
    /// (Re)computes into `self`, reusing its allocation (colour material does this per colour).
    pub fn rebuild(&mut self, m: &MaterialColors, lights: &[LightSetup], global_ambient: Vec3) {
        let [emission, ambient, diffuse, specular] =
            [m.emission, m.ambient, m.diffuse, m.specular].map(|c| c.truncate().as_dvec3());
        self.base = emission + product(global_ambient, ambient);
        self.alpha = m.diffuse.w;
        self.shininess = m.shininess;
        self.products.clear();
        self.products.extend(lights.iter().map(|l| {
            let ambient = product(l.ambient, ambient);
            let diffuse = product(l.diffuse, diffuse);
            let specular = product(l.specular, specular);
            let size = |v: DVec3| v.abs().max_element();
            Products {
                ambient,
                diffuse,
                specular,
                size: DVec3::new(size(ambient), size(diffuse), size(specular)),
            }
        }));
        self.any_specular = self.products.iter().any(|p| p.specular != DVec3::ZERO);
    }
}

/// The precomputed lighting for one state.
#[derive(Clone, Debug)]
pub struct LightingSetup {
    /// The enabled lights, in GL_LIGHT0 … GL_LIGHT7 order.
    pub lights: Vec<LightSetup>,
    pub global_ambient: Vec3,
    pub local_viewer: bool,
    pub two_side: bool,
    pub separate_specular: bool,
    /// Front, back.
    pub faces: [FaceSetup; 2],
    pub materials: [MaterialColors; 2],
    /// Per side, which of (emission, ambient, diffuse, specular) follow the vertex colour;
    /// None when colour material does not touch that side.
    pub tracked: [Option<[bool; 4]>; 2],
    /// The band around n·ĥ = 0 where f32 cannot be trusted: wide when a shininess below 1
    /// makes (n·ĥ)^s steep there.
    pub half_tolerance: f32,
    /// The specialized kernel's form of this setup, when the state allows one.
    pub plan: Option<Plan>,
}

impl LightingSetup {
    pub fn build(state: &LightingState) -> Self {
        let lights: Vec<LightSetup> = state
            .lights()
            .iter()
            .filter(|l| l.enabled)
            .map(light_setup)
            .collect();
        let global_ambient = sanitize(state.model().ambient).truncate();
        let materials =
            [Side::Front, Side::Back].map(|s| MaterialColors::from_material(state.material(s)));
        let faces = materials.map(|m| {
            let mut f = FaceSetup::default();
            f.rebuild(&m, &lights, global_ambient);
            f
        });
        let cm = state.color_material();
        let tracked = [Side::Front, Side::Back].map(|side| {
            let mask = [
                Component::Emission,
                Component::Ambient,
                Component::Diffuse,
                Component::Specular,
            ]
            .map(|c| cm.tracks(side, c));
            mask.contains(&true).then_some(mask)
        });
        // Only a side that can have a specular term needs the band (its products, or colour
        // material tracking its specular colour).
        let min_shininess = (0..2)
            .filter(|&side| faces[side].any_specular || tracked[side].is_some_and(|m| m[3]))
            .map(|side| materials[side].shininess)
            .fold(f32::INFINITY, f32::min);
        let mut setup = LightingSetup {
            lights,
            global_ambient,
            local_viewer: state.model().local_viewer,
            two_side: state.model().two_side,
            separate_specular: state.model().color_control == ColorControl::SeparateSpecular,
            faces,
            materials,
            tracked,
            half_tolerance: if min_shininess < 1.0 { 1e-3 } else { 0.0 },
            plan: None,
        };
        setup.plan = Plan::build(&setup);
        setup
    }
}

fn light_setup(l: &super::state::Light) -> LightSetup {
    let p = l.position;
    let source = if !p.is_finite() {
        Source::Directional {
            raw: DVec3::ZERO,
            unit: DVec3::ZERO,
        }
    } else if p.w == 0.0 {
        let raw = p.truncate().as_dvec3();
        Source::Directional {
            raw,
            unit: unit64(raw),
        }
    } else {
        Source::Positional {
            point: p.truncate().as_dvec3() / p.w as f64,
        }
    };
    let spot = (l.spot_cutoff != 180.0).then(|| {
        let d = l.spot_direction.as_dvec3();
        let dir64 = if d.is_finite() {
            unit64(d)
        } else {
            DVec3::ZERO
        };
        let cos_cutoff64 = cos_degrees(l.spot_cutoff as f64);
        Spot {
            dir64,
            dir: dir64.as_vec3(),
            cos_cutoff64,
            cos_cutoff: cos_cutoff64 as f32,
            exponent: l.spot_exponent,
        }
    });
    let attenuation = match source {
        Source::Positional { .. } if l.attenuation != [1.0, 0.0, 0.0] => Some(l.attenuation),
        _ => None,
    };
    let fast = match source {
        Source::Directional { unit, .. } => {
            let weight = spot.as_ref().map_or(1.0, |s| spot_factor64(s, unit)) as f32;
            let h = unit + DVec3::Z;
            // Below |L + z| = 0.1 the f32 half vector loses too many digits.
            let half_infinite = (h.length_squared() >= 0.01).then(|| unit64(h).as_vec3());
            Fast::Directional {
                l: unit.as_vec3(),
                weight,
                half_infinite,
            }
        }
        Source::Positional { .. }
            if p.w == 1.0 && p.truncate().abs().max_element() <= FAST_LIMIT =>
        {
            Fast::Positional { p: p.truncate() }
        }
        Source::Positional { .. } => Fast::None,
    };
    LightSetup {
        source,
        fast,
        attenuation,
        spot,
        ambient: sanitize(l.ambient).truncate(),
        diffuse: sanitize(l.diffuse).truncate(),
        specular: sanitize(l.specular).truncate(),
    }
}

/// Coordinates up to this size take the f32 path (differences and squares stay finite).
pub const FAST_LIMIT: f32 = 1e30;

/// A colour as lighting uses it: NaN components count as 0, and magnitudes are capped at
/// 2^60 so that no product of the evaluation can overflow f32 (documented in
/// docs/lighting-extremes.md; any colour that large saturates the result anyway).
pub fn sanitize(c: Vec4) -> Vec4 {
    let s = SATURATION as f32;
    Vec4::select(c.is_nan_mask(), Vec4::ZERO, c).clamp(Vec4::splat(-s), Vec4::splat(s))
}

/// A light colour times a material colour, capped at ±2^60 (see `sanitize`).
fn product(light: Vec3, material: DVec3) -> DVec3 {
    (light.as_dvec3() * material).clamp(DVec3::splat(-SATURATION), DVec3::splat(SATURATION))
}
