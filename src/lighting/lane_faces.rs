//! Colour material in the kernel's lanes: each lane's material follows its own vertex
//! colour, so a draw whose colour changes from vertex to vertex (a colour array, glColor
//! per vertex) fills whole lane groups instead of lighting one-vertex runs of one colour.
//!
//! A lane's products are those `Face64::rebuild` and `Face32::rebuild` make for its colour:
//! the same products and f64 sums, rounded to f32 the same way, so a vertex is lit the same
//! in a group of mixed colours as in a run of its own colour. What `Face32::rebuild` would
//! refuse (a colour too large for f32 sums) is flagged per lane for the general path.

use glam::{Vec3, Vec4};

use super::setup::{product, LightingSetup, MaterialColors, Plan, COLOR_LIMIT};

/// Vertices per lane group of the kernel: two SSE registers per value, a good fit for
/// baseline x86-64.
pub const LANES: usize = 8;
pub(super) type Lanes = [f32; LANES];

/// One light's colour products with each lane's material.
#[derive(Clone, Debug, Default)]
pub(super) struct LaneProducts {
    pub ambient: [Lanes; 3],
    pub diffuse: [Lanes; 3],
    pub specular: [Lanes; 3],
    /// Largest |component| of (ambient, diffuse, specular), per lane.
    pub size: [Lanes; 3],
}

/// One material side, lane by lane.
#[derive(Clone, Debug, Default)]
pub(super) struct LaneFace {
    pub base: [Lanes; 3],
    pub alpha: Lanes,
    /// Whether any lane needs (n·ĥ)^s.
    pub specular: bool,
    pub shininess: f32,
    pub negligible_below: f32,
    /// The plan's lights, in its order.
    pub products: Vec<LaneProducts>,
}

/// Both sides of a lane group, and the lanes whose colours the f32 sums cannot take.
#[derive(Clone, Debug, Default)]
pub(super) struct LaneFaces {
    pub sides: [LaneFace; 2],
    /// 1.0 for a lane the general path must light.
    pub misfit: Lanes,
}

impl LaneFaces {
    /// Makes these the faces of the (up to LANES) vertex colours `colors` under `setup`'s
    /// colour material, for `plan`'s lights; lanes past the colours repeat the last one.
    pub(super) fn fill(&mut self, setup: &LightingSetup, plan: &Plan, colors: &[Vec4]) {
        let sides = if plan.two_side { 2 } else { 1 };
        self.misfit = [0.0; LANES];
        for side in 0..sides {
            let face = &mut self.sides[side];
            let own = &setup.materials[side];
            face.products
                .resize(plan.lights.len(), LaneProducts::default());
            // (Shininess is no colour: the same for every lane; the plan's face has it.)
            let f32_face = &plan.faces[side];
            face.shininess = f32_face.shininess;
            face.negligible_below = f32_face.negligible_below;
            face.specular = false;
            for lane in 0..LANES {
                let c = colors[lane.min(colors.len() - 1)];
                let m = match &setup.tracked[side] {
                    Some(mask) => own.with_tracked(mask, c),
                    None => *own,
                };
                let fits = lane_material(face, lane, &m, setup, plan);
                if !fits {
                    self.misfit[lane] = 1.0;
                }
            }
        }
    }
}

/// Lane `lane` of `face` for material `m`: `Face64::rebuild`'s products rounded as
/// `Face32::rebuild` rounds them; false where those refuse f32 (colours beyond COLOR_LIMIT
/// or not finite).
fn lane_material(
    face: &mut LaneFace,
    lane: usize,
    m: &MaterialColors,
    setup: &LightingSetup,
    plan: &Plan,
) -> bool {
    let small = |v: Vec3| v.is_finite() && v.abs().max_element() <= COLOR_LIMIT;
    let [emission, ambient, diffuse, specular] =
        [m.emission, m.ambient, m.diffuse, m.specular].map(|c| c.truncate());
    // The base as `Face64` sums it, in f64, then rounded.
    let base = (emission.as_dvec3() + product(setup.global_ambient, ambient.as_dvec3())).as_vec3();
    put(&mut face.base, lane, base);
    face.alpha[lane] = m.diffuse.w;
    let mut fits = small(base);
    for (p, &(i, _)) in face.products.iter_mut().zip(&plan.lights) {
        let l = &setup.lights[i];
        // A product of two f32 values is exact in f64, so `Face64`'s product rounded to f32
        // is the f32 product — wherever it fits (beyond COLOR_LIMIT the lane is refused,
        // and its values are not used). A dark light's products are zero.
        let (a, d, s) = if l.is_dark() {
            (Vec3::ZERO, Vec3::ZERO, Vec3::ZERO)
        } else {
            (
                l.ambient * ambient,
                l.diffuse * diffuse,
                l.specular * specular,
            )
        };
        let size = |v: Vec3| v.abs().max_element();
        put(&mut p.ambient, lane, a);
        put(&mut p.diffuse, lane, d);
        put(&mut p.specular, lane, s);
        put(&mut p.size, lane, Vec3::new(size(a), size(d), size(s)));
        // (An f32 product can underflow to 0 where the f64 one does not: that only decides
        // whether the power is computed, and a zero product adds zero either way.)
        face.specular |= s != Vec3::ZERO;
        fits &= small(a) && small(d) && small(s);
    }
    fits
}

#[inline(always)]
fn put(lanes: &mut [Lanes; 3], lane: usize, v: Vec3) {
    for k in 0..3 {
        lanes[k][lane] = v[k];
    }
}
