//! `LightingSetup`: what the per-vertex evaluation needs, derived from `LightingState` once
//! per state change — the enabled lights only, each classified (directional, positional,
//! spot, attenuated or not) and with its colour products premultiplied per material side.
//! One form per precision: a light's `Light64` (the f64 geometry) and `Light32` (the f32
//! geometry and the kernel), a side's `Face64` (the general path's f64 sums) and `Face32`
//! (the kernel's f32 sums, inside its `Plan`).

use std::sync::{Arc, Mutex, OnceLock};

use glam::{DVec3, Vec3, Vec4};

use super::params::ColorControl;
use super::spec64::{
    cos_degrees, spot_cosine, spot_factor, spot_unit, unit, Homogeneous, SATURATION,
};
use super::state::{Light, LightingState, Material, Side};

/// A light's f64 form, for the general path's f64 geometry (`geometry::geometry64`).
#[derive(Clone, Copy, Debug)]
pub struct Light64 {
    pub position: Position64,
    pub spot: Option<Spot64>,
}

/// Where an f64 light is.
#[derive(Clone, Copy, Debug)]
pub enum Position64 {
    /// w = 0. `raw` is the eye-space xyz (the spec's rule for vertices at infinity uses it),
    /// `unit` its direction (zero for a zero vector). A NaN or infinite eye-space position is
    /// taken as (0, 0, 0, 0), the zero direction: only the light's ambient term reaches the
    /// surface (documented choice; it is what Mesa shows).
    Directional { raw: DVec3, unit: DVec3 },
    /// w ≠ 0: the point xyz / w, and (k_c, k_l, k_q) unless they are (1, 0, 0) (the factor is
    /// then identically 1).
    Positional {
        point: DVec3,
        attenuation: Option<[f32; 3]>,
    },
}

/// A spot light's cone in f64 (absent when the cutoff is 180).
#[derive(Clone, Copy, Debug)]
pub struct Spot64 {
    /// The unit spot direction (zero for a zero or non-finite direction).
    pub dir: DVec3,
    pub cos_cutoff: f64,
    pub exponent: f32,
}

/// A light's f32 form, for the f32 geometry of the general path (`geometry::geometry32`) and
/// the specialized kernel (`Plan`). Lights that f32 cannot represent exactly (w ∉ {0, 1},
/// huge coordinates) have none: every vertex takes the f64 geometry for them.
#[derive(Clone, Copy, Debug)]
pub enum Light32 {
    /// VP is the same for every vertex, and so is att · spot (`weight`). `half_infinite` is
    /// ĥ for the infinite viewer, None where L + (0,0,1) is too short to normalise in f32.
    Directional {
        l: Vec3,
        weight: f32,
        half_infinite: Option<Vec3>,
    },
    /// w = 1 exactly: the point as given, its attenuation (as in `Position64`), its cone.
    Positional {
        p: Vec3,
        attenuation: Option<[f32; 3]>,
        spot: Option<Spot32>,
    },
}

/// A spot light's cone in f32.
#[derive(Clone, Copy, Debug)]
pub struct Spot32 {
    pub dir: Vec3,
    pub cos_cutoff: f32,
    pub exponent: f32,
}

/// One enabled light, compiled: its f64 and f32 forms and its colours.
#[derive(Clone, Copy, Debug)]
pub struct LightSetup {
    pub l64: Light64,
    pub l32: Option<Light32>,
    /// Light colours, sanitised (see `sanitize`).
    pub ambient: Vec3,
    pub diffuse: Vec3,
    pub specular: Vec3,
}

/// The colour products of one light with one material side. In f64: a product of two f32
/// values is exact there, and the sums they enter may cancel terms of 2^60 (see `general`).
#[derive(Clone, Copy, Debug, Default)]
pub struct Products64 {
    pub ambient: DVec3,
    pub diffuse: DVec3,
    pub specular: DVec3,
    /// The largest |component| of each product (ambient, diffuse, specular): bounds the terms
    /// the products make, for the rounding guard in `general`.
    pub size: DVec3,
}

/// A material's colours, sanitised, as the evaluation uses them.
#[derive(Clone, Copy, Debug, Default)]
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
/// and one `Products64` per enabled light.
#[derive(Clone, Debug, Default)]
pub struct Face64 {
    pub base: DVec3,
    pub alpha: f32,
    pub shininess: f32,
    pub products: Vec<Products64>,
    /// Whether any light's specular product is non-zero (otherwise ĥ is never computed).
    pub any_specular: bool,
}

impl Face64 {
    /// (Re)computes into `self`, reusing its allocation (colour material does this per colour).
    pub fn rebuild(&mut self, m: &MaterialColors, lights: &[LightSetup], global_ambient: Vec3) {
        let [emission, ambient, diffuse, specular] =
            [m.emission, m.ambient, m.diffuse, m.specular].map(|c| c.truncate().as_dvec3());
        self.base = emission + product(global_ambient, ambient);
        self.alpha = m.diffuse.w;
        self.shininess = m.shininess;
        self.products.clear();
        self.products.extend(lights.iter().map(|l| {
            if l.is_dark() {
                // (The products below would be zeros.)
                return Products64::default();
            }
            let ambient = product(l.ambient, ambient);
            let diffuse = product(l.diffuse, diffuse);
            let specular = product(l.specular, specular);
            let size = |v: DVec3| v.abs().max_element();
            Products64 {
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
#[derive(Clone, Debug, Default)]
pub struct LightingSetup {
    /// The enabled lights, in GL_LIGHT0 … GL_LIGHT7 order.
    pub lights: Vec<LightSetup>,
    pub global_ambient: Vec3,
    pub local_viewer: bool,
    pub two_side: bool,
    pub separate_specular: bool,
    /// Front, back.
    pub faces: [Face64; 2],
    pub materials: [MaterialColors; 2],
    /// Per side, which of (emission, ambient, diffuse, specular) follow the vertex colour;
    /// None when colour material does not touch that side.
    pub tracked: [Option<[bool; 4]>; 2],
    /// The band around n·ĥ = 0 where f32 cannot be trusted: wide when a shininess below 1
    /// makes (n·ĥ)^s steep there.
    pub half_tolerance: f32,
    /// The specialized kernel's form of this setup, when the state allows one.
    pub plan: Option<Plan>,
    /// A plan's allocations, kept while the state has none (for the next rebuild).
    spare_plan: Option<Plan>,
}

/// A lighting state with its set-up, built once on first use and shared by every clone (so
/// the draws of one state snapshot, on any thread, share one build). The GL state itself
/// (`LightingState`) holds no cache: this pairing is made by the draw path per state change.
#[derive(Clone, Debug)]
pub struct LitState {
    state: LightingState,
    /// Shared by clones made before the first build too.
    setup: Arc<LazySetup>,
}

/// A set-up built on first use: from scratch, or (after `LitState::rebuild_after`) in the
/// allocations of an earlier one, by whichever thread first lights with it — the draw path
/// rebuilds a pooled snapshot's lighting between small draws on the application's thread,
/// and the work of the build then goes to the thread that runs the draw.
#[derive(Debug, Default)]
struct LazySetup {
    /// (Boxed: a set-up is large, and moves between here and `Pending` as a pointer.)
    built: OnceLock<Box<LightingSetup>>,
    /// Before the build: what it starts from.
    pending: Mutex<Option<Pending>>,
}

#[derive(Debug)]
struct Pending {
    /// An earlier set-up's allocations, rebuilt in place.
    spare: Box<LightingSetup>,
    /// A built lit state whose compiled lights the build copies when the lights are the
    /// same (always one already built, so no chain of unbuilt states is kept alive).
    previous: Option<Arc<LitState>>,
}

impl LitState {
    pub fn new(state: LightingState) -> Self {
        LitState {
            state,
            setup: Arc::default(),
        }
    }

    /// The set-up of this state, built on the first call (counted in the state's
    /// `setup_builds`).
    pub fn setup(&self) -> &LightingSetup {
        self.setup.built.get_or_init(|| {
            self.state.count_setup_build();
            let pending = self
                .setup
                .pending
                .lock()
                .unwrap_or_else(|e| e.into_inner())
                .take();
            match pending {
                Some(Pending {
                    mut spare,
                    previous,
                }) => {
                    spare.rebuild(&self.state, previous.as_deref().and_then(LitState::built));
                    spare
                }
                None => Box::new(LightingSetup::build(&self.state)),
            }
        })
    }

    /// This state and its set-up, if that is built (what a rebuild takes from).
    fn built(&self) -> Option<(&LightingState, &LightingSetup)> {
        self.setup.built.get().map(|s| (&self.state, &**s))
    }

    /// The most recent built lit state at or before this one: itself when built, else the
    /// one its pending build copies from.
    fn built_base(self: &Arc<Self>) -> Option<Arc<LitState>> {
        if self.built().is_some() {
            return Some(Arc::clone(self));
        }
        let pending = self.setup.pending.lock().unwrap_or_else(|e| e.into_inner());
        pending.as_ref().and_then(|p| p.previous.clone())
    }
}

impl LitState {
    /// `state` with its set-up built now, taking from `previous` what the change left as it
    /// was (see `LightingSetup::rebuild`). Counted as one build.
    pub fn built_after(state: LightingState, previous: Option<&LitState>) -> Self {
        state.count_setup_build();
        let setup = LightingSetup::build_after(&state, previous.and_then(LitState::built));
        LitState {
            state,
            setup: Arc::new(LazySetup {
                built: OnceLock::from(Box::new(setup)),
                pending: Mutex::new(None),
            }),
        }
    }

    /// Makes this the lit state of `state`, its set-up to be built on first use (counted
    /// then) in the allocations this one holds when no clone shares them (a pooled draw
    /// snapshot's), so that a state change between draws allocates nothing; the build
    /// takes from `previous` what the change left as it was.
    pub fn rebuild_after(&mut self, state: &LightingState, previous: Option<&Arc<LitState>>) {
        self.state.clone_from(state);
        let previous = previous.and_then(LitState::built_base);
        match Arc::get_mut(&mut self.setup) {
            Some(lazy) => {
                let pending = lazy.pending.get_mut().unwrap_or_else(|e| e.into_inner());
                let spare = match (lazy.built.take(), pending.take()) {
                    (Some(s), _) | (None, Some(Pending { spare: s, .. })) => s,
                    (None, None) => Box::default(),
                };
                *pending = Some(Pending { spare, previous });
            }
            None => {
                self.setup = Arc::new(LazySetup {
                    built: OnceLock::new(),
                    pending: Mutex::new(Some(Pending {
                        spare: Box::default(),
                        previous,
                    })),
                })
            }
        }
    }
}

/// Whether `a` and `b` enable the same lights with the same parameters (what the compiled
/// lights depend on; a disabled light's parameters do not matter).
fn same_enabled_lights(a: &LightingState, b: &LightingState) -> bool {
    let mut pairs = a.lights().iter().zip(b.lights());
    pairs.all(|(x, y)| x.enabled == y.enabled && (!x.enabled || x == y))
}

impl std::ops::Deref for LitState {
    type Target = LightingState;
    fn deref(&self) -> &LightingState {
        &self.state
    }
}

impl LightingSetup {
    pub fn build(state: &LightingState) -> Self {
        Self::build_after(state, None)
    }

    /// `build`, taking what is unchanged from `previous` (a state and its set-up).
    fn build_after(
        state: &LightingState,
        previous: Option<(&LightingState, &LightingSetup)>,
    ) -> Self {
        let mut setup = LightingSetup::default();
        setup.rebuild(state, previous);
        setup
    }

    /// Makes this the set-up of `state`, reusing its allocations. The compiled lights are
    /// copied from `previous` when its state has the same lights: a glMaterial between draws
    /// recomputes the material's products only.
    pub fn rebuild(
        &mut self,
        state: &LightingState,
        previous: Option<(&LightingState, &LightingSetup)>,
    ) {
        match previous.filter(|(ps, _)| same_enabled_lights(ps, state)) {
            Some((_, p)) => self.lights.clone_from(&p.lights),
            None => {
                self.lights.clear();
                let enabled = state.lights().iter().filter(|l| l.enabled);
                self.lights.extend(enabled.map(light_setup));
            }
        }
        self.global_ambient = sanitize(state.model().ambient).truncate();
        self.materials =
            [Side::Front, Side::Back].map(|s| MaterialColors::from_material(state.material(s)));
        for (face, m) in self.faces.iter_mut().zip(&self.materials) {
            face.rebuild(m, &self.lights, self.global_ambient);
        }
        self.tracked = [Side::Front, Side::Back].map(|side| {
            let mask = state.color_material().tracked(side);
            mask.contains(&true).then_some(mask)
        });
        // Only a side that can have a specular term needs the band (its products, or colour
        // material tracking its specular colour).
        let min_shininess = (0..2)
            .filter(|&side| {
                self.faces[side].any_specular || self.tracked[side].is_some_and(|m| m[3])
            })
            .map(|side| self.materials[side].shininess)
            .fold(f32::INFINITY, f32::min);
        self.local_viewer = state.model().local_viewer;
        self.two_side = state.model().two_side;
        self.separate_specular = state.model().color_control == ColorControl::SeparateSpecular;
        self.half_tolerance = if min_shininess < 1.0 { 1e-3 } else { 0.0 };
        let mut plan = self
            .plan
            .take()
            .or_else(|| self.spare_plan.take())
            .unwrap_or_default();
        if plan.rebuild(self) {
            self.plan = Some(plan);
        } else {
            self.spare_plan = Some(plan);
        }
    }
}

fn light_setup(l: &Light) -> LightSetup {
    let position = match Homogeneous::of_light(l.position) {
        Homogeneous::Point(point) => Position64::Positional {
            point,
            attenuation: (l.attenuation != [1.0, 0.0, 0.0]).then_some(l.attenuation),
        },
        Homogeneous::Direction(raw) => Position64::Directional {
            raw,
            unit: unit(raw),
        },
        // (Never: a light's position is a point or a direction.)
        Homogeneous::Undefined => Position64::Directional {
            raw: DVec3::ZERO,
            unit: DVec3::ZERO,
        },
    };
    let spot = (l.spot_cutoff != 180.0).then(|| Spot64 {
        dir: spot_unit(l.spot_direction),
        cos_cutoff: cos_degrees(l.spot_cutoff as f64),
        exponent: l.spot_exponent,
    });
    let p = l.position;
    let l32 = match position {
        Position64::Directional { unit: l, .. } => {
            let weight = spot.as_ref().map_or(1.0, |s| s.factor(l)) as f32;
            let h = l + DVec3::Z;
            // Below |L + z| = 0.1 the f32 half vector loses too many digits.
            let half_infinite = (h.length_squared() >= 0.01).then(|| unit(h).as_vec3());
            Some(Light32::Directional {
                l: l.as_vec3(),
                weight,
                half_infinite,
            })
        }
        Position64::Positional { attenuation, .. }
            if p.w == 1.0 && p.truncate().abs().max_element() <= F32_LIMIT =>
        {
            Some(Light32::Positional {
                p: p.truncate(),
                attenuation,
                spot: spot.map(|s| Spot32 {
                    dir: s.dir.as_vec3(),
                    cos_cutoff: s.cos_cutoff as f32,
                    exponent: s.exponent,
                }),
            })
        }
        Position64::Positional { .. } => None,
    };
    LightSetup {
        l64: Light64 { position, spot },
        l32,
        ambient: sanitize(l.ambient).truncate(),
        diffuse: sanitize(l.diffuse).truncate(),
        specular: sanitize(l.specular).truncate(),
    }
}

impl LightSetup {
    /// Whether every colour of the light is zero: it lights nothing, whatever the material.
    pub fn is_dark(&self) -> bool {
        [self.ambient, self.diffuse, self.specular]
            .iter()
            .all(|&c| c == Vec3::ZERO)
    }
}

impl Spot64 {
    /// spot_i for the unit vector VP (the light shines along −VP).
    pub fn factor(&self, vp: DVec3) -> f64 {
        spot_factor(spot_cosine(vp, self.dir), self.cos_cutoff, self.exponent)
    }
}

/// Coordinates up to this size take the f32 geometry (differences and squares stay finite).
pub const F32_LIMIT: f32 = 1e30;

/// A colour as lighting uses it: NaN components count as 0, and magnitudes are capped at
/// 2^60 so that no product of the evaluation can overflow f32 (documented in
/// docs/lighting-extremes.md; any colour that large saturates the result anyway).
pub fn sanitize(c: Vec4) -> Vec4 {
    let s = SATURATION as f32;
    Vec4::select(c.is_nan_mask(), Vec4::ZERO, c).clamp(Vec4::splat(-s), Vec4::splat(s))
}

/// A light colour times a material colour, capped at ±2^60 (see `sanitize`).
pub(super) fn product(light: Vec3, material: DVec3) -> DVec3 {
    (light.as_dvec3() * material).clamp(DVec3::splat(-SATURATION), DVec3::splat(SATURATION))
}

/// A light's colour products with one material side, in f32 (the kernel's sums).
#[derive(Clone, Copy, Debug, Default)]
pub struct Products32 {
    pub ambient: Vec3,
    pub diffuse: Vec3,
    pub specular: Vec3,
    /// Largest |component| of (ambient, diffuse, specular), for the cancellation guard.
    pub size: Vec3,
}

/// A material side in f32, for the kernel.
#[derive(Clone, Debug, Default)]
pub struct Face32 {
    pub base: Vec3,
    pub alpha: f32,
    pub shininess: f32,
    /// Whether this side needs (n·ĥ)^s at all.
    pub specular: bool,
    /// x below which x^s < 2^-12 (the `fast` quality's negligible specular term).
    pub negligible_below: f32,
    /// The products with the plan's lights, in its order.
    pub products: Vec<Products32>,
    /// Whether the base and every product are ≥ 0 in every channel: then no terms cancel,
    /// and a channel whose sum reaches 1 stays clamped to 1 however large its terms.
    pub no_cancelling: bool,
    /// Per channel (r, g, b): whether every light's ambient and diffuse products are 0 there,
    /// and whether every specular product is — such a channel sums to the base exactly.
    pub zero_primary: [bool; 3],
    pub zero_specular: [bool; 3],
}

impl Face32 {
    /// Takes over `f` for the plan's `lights` (reusing this face's allocation); false if a
    /// colour is too large for f32 sums (then the general path lights the vertices).
    pub fn rebuild(&mut self, f: &Face64, lights: &[(usize, Light32)]) -> bool {
        let small = |v: Vec3| v.is_finite() && v.abs().max_element() <= COLOR_LIMIT;
        self.base = f.base.as_vec3();
        self.alpha = f.alpha;
        self.specular = f.any_specular;
        // (Kept from the last rebuild for the same shininess: a power of two costs more than
        // the rest of a one-light face.)
        if self.shininess.to_bits() != f.shininess.to_bits() {
            self.shininess = f.shininess;
            self.negligible_below = if f.shininess > 0.0 {
                (-12.0 / f.shininess).exp2()
            } else {
                0.0
            };
        }
        self.products.clear();
        self.products.extend(lights.iter().map(|&(i, _)| {
            let p = &f.products[i];
            Products32 {
                ambient: p.ambient.as_vec3(),
                diffuse: p.diffuse.as_vec3(),
                specular: p.specular.as_vec3(),
                size: p.size.as_vec3(),
            }
        }));
        let nonneg = |v: Vec3| v.cmpge(Vec3::ZERO).all();
        self.no_cancelling = nonneg(self.base)
            && self
                .products
                .iter()
                .all(|k| nonneg(k.ambient) && nonneg(k.diffuse) && nonneg(k.specular));
        self.zero_primary = std::array::from_fn(|c| {
            let zero = |k: &Products32| k.ambient[c] == 0.0 && k.diffuse[c] == 0.0;
            self.products.iter().all(zero)
        });
        self.zero_specular =
            std::array::from_fn(|c| self.products.iter().all(|k| k.specular[c] == 0.0));
        small(self.base)
            && self
                .products
                .iter()
                .all(|k| small(k.ambient) && small(k.diffuse) && small(k.specular))
    }
}

/// The specialized kernel's form of a `LightingSetup` (all f32), when there is one.
#[derive(Clone, Debug, Default)]
pub struct Plan {
    /// The lights that can light anything, each with its index in the set-up's lights (and
    /// the faces' products). A light whose colours are all zero adds exactly nothing (its
    /// products are zero for every material): the kernel leaves it out.
    pub lights: Vec<(usize, Light32)>,
    pub faces: [Face32; 2],
    pub two_side: bool,
    pub separate: bool,
    pub local_viewer: bool,
}

/// Colours and products up to this size keep f32 sums far inside one level.
pub(super) const COLOR_LIMIT: f32 = 1e6;
/// Coordinates up to this size keep squared distances finite in f32 (the kernel's lanes).
pub const COORD_LIMIT: f32 = 1e15;

impl Plan {
    /// Makes this the plan for `setup` (reusing its allocations); false where only the
    /// general path follows the spec's rules closely enough: a shininess below 1 with
    /// specular light, lights with w ∉ {0, 1} or huge coordinates, colours beyond
    /// `COLOR_LIMIT`.
    fn rebuild(&mut self, setup: &LightingSetup) -> bool {
        if setup.half_tolerance > 0.0 {
            return false;
        }
        let faces_used = if setup.two_side { 2 } else { 1 };
        let any_specular = setup.faces[..faces_used].iter().any(|f| f.any_specular);
        self.lights.clear();
        for (i, light) in setup.lights.iter().enumerate() {
            let Some(l32) = light.l32 else {
                return false;
            };
            match l32 {
                // L ≈ −z: ĥ for the infinite viewer is too short to normalise.
                Light32::Directional {
                    half_infinite: None,
                    ..
                } if any_specular && !setup.local_viewer => return false,
                Light32::Directional { .. } => {}
                Light32::Positional { p, attenuation, .. } => {
                    if p.abs().max_element() > COORD_LIMIT {
                        return false;
                    }
                    if attenuation.is_some_and(|k| !k.iter().all(|c| c.is_finite())) {
                        return false;
                    }
                }
            }
            if !light.is_dark() {
                self.lights.push((i, l32));
            }
        }
        for (side, face) in self.faces.iter_mut().enumerate() {
            if side >= faces_used {
                // An unused side is left empty, as a fresh plan has it.
                let mut products = std::mem::take(&mut face.products);
                products.clear();
                *face = Face32 {
                    products,
                    ..Face32::default()
                };
            } else if !face.rebuild(&setup.faces[side], &self.lights) {
                return false;
            }
        }
        self.two_side = setup.two_side;
        self.separate = setup.separate_specular;
        self.local_viewer = setup.local_viewer;
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lighting::params::{ColorMaterialMode, LightModelParam, LightParam, MaterialParam};
    use crate::state::enums::Face;
    use glam::DMat4;

    /// Everything of a set-up the evaluation reads, printed (the spare plan left out).
    fn contents(s: &LightingSetup) -> String {
        format!(
            "{:?}",
            (
                &s.lights,
                s.global_ambient,
                (s.local_viewer, s.two_side, s.separate_specular),
                &s.faces,
                &s.materials,
                s.tracked,
                s.half_tolerance,
                &s.plan,
            )
        )
    }

    /// States unlike each other in what the set-up holds: lights, sides, plan or none.
    fn unlike_states() -> Vec<LightingState> {
        let mv = DMat4::IDENTITY;
        let mut base = LightingState::default();
        base.set_light_enabled(0, true);
        let mut shiny = base.clone();
        let white = Vec4::ONE;
        shiny
            .set_material(Face::Front, MaterialParam::Specular(white))
            .unwrap();
        shiny
            .set_material(Face::Front, MaterialParam::Shininess(40.0))
            .unwrap();
        let mut other_material = shiny.clone();
        let red = Vec4::new(1.0, 0.2, 0.1, 1.0);
        other_material
            .set_material(Face::Front, MaterialParam::Diffuse(red))
            .unwrap();
        let mut two_sided = shiny.clone();
        two_sided.set_light_model(LightModelParam::TwoSide(true));
        two_sided
            .set_material(Face::Back, MaterialParam::Shininess(7.0))
            .unwrap();
        two_sided
            .set_material(Face::Back, MaterialParam::Specular(red))
            .unwrap();
        let mut three_lights = two_sided.clone();
        for (l, p) in [
            (1, Vec4::new(1.0, 2.0, 3.0, 1.0)),
            (5, Vec4::new(0.0, 1.0, 1.0, 0.0)),
        ] {
            three_lights.set_light_enabled(l, true);
            three_lights
                .set_light(l, LightParam::Position(p), &mv)
                .unwrap();
            three_lights
                .set_light(l, LightParam::Diffuse(red), &mv)
                .unwrap();
            three_lights
                .set_light(l, LightParam::Specular(white), &mv)
                .unwrap();
        }
        three_lights
            .set_light(1, LightParam::SpotCutoff(30.0), &mv)
            .unwrap();
        // A shininess below 1 with specular light: no plan.
        let mut unplanned = shiny.clone();
        unplanned
            .set_material(Face::Front, MaterialParam::Shininess(0.5))
            .unwrap();
        let mut tracking = three_lights.clone();
        tracking.set_color_material(Face::FrontAndBack, ColorMaterialMode::Specular);
        tracking.set_color_material_enabled(true, red);
        // A disabled light's parameters changed: the same compiled lights.
        let mut disabled_changed = shiny.clone();
        disabled_changed
            .set_light(3, LightParam::Diffuse(red), &mv)
            .unwrap();
        vec![
            LightingState::default(),
            base,
            shiny,
            other_material,
            two_sided,
            three_lights,
            unplanned,
            tracking,
            disabled_changed,
        ]
    }

    #[test]
    fn a_setup_rebuilt_in_place_is_the_one_built_afresh() {
        let states = unlike_states();
        for (i, from) in states.iter().enumerate() {
            for (j, to) in states.iter().enumerate() {
                let fresh = contents(&LightingSetup::build(to));
                // Over `from`'s allocations, with and without `from` as the previous state,
                // twice (the second time over a setup that may hold a spare plan).
                for previous in [None, Some(from)] {
                    let mut setup = LightingSetup::build(from);
                    let before = LightingSetup::build(from);
                    let prev = previous.map(|p| (p, &before));
                    setup.rebuild(to, prev);
                    assert_eq!(
                        contents(&setup),
                        fresh,
                        "{i} -> {j}, previous: {}",
                        prev.is_some()
                    );
                    setup.rebuild(from, None);
                    setup.rebuild(to, prev);
                    assert_eq!(contents(&setup), fresh, "{i} -> {j} -> {i} -> {j}");
                }
                // And as a lit state rebuilt in place, counted as one build.
                let mut lit = LitState::built_after(from.clone(), None);
                let builds = to.setup_builds();
                lit.rebuild_after(to, None);
                assert_eq!(contents(lit.setup()), fresh, "lit state {i} -> {j}");
                assert_eq!(to.setup_builds(), builds + 1);
            }
        }
    }

    #[test]
    fn a_lit_state_builds_its_setup_once_for_all_its_clones() {
        let mut s = LightingState::default();
        s.set_light_enabled(0, true);
        let lit = LitState::new(s.clone());
        let copy = lit.clone();
        let _ = lit.setup();
        let _ = copy.setup();
        assert_eq!(lit.setup().lights.len(), 1);
        assert_eq!(
            s.setup_builds(),
            1,
            "one build, counted in the GL state it came from"
        );
    }
}
