//! Property tests of the lighting: the f32 `shade` used for rendering against the f64 oracle
//! (`lighting::reference`, the spec's equation transcribed) on random lighting states and
//! vertices, extremes included. On every case, every channel of every colour produced must be
//! finite, in [0, 1], and within one 8-bit level (round(c·255)) of the oracle's.
//!
//! Three generators: everyday scenes, scenes built around the extremes (shininess 0 and 128,
//! n·ĥ just below 1, spot cutoffs 0 / 0.5 / 90 / 180 with exponent 128, a light at the vertex,
//! all attenuations 0, distances 1e-20 and 1e20, zero and huge normals, vertices on the spot
//! axis and at infinity), and degenerate inputs (NaN / ∞ in normals, positions and colours).

use glam::{DMat4, DVec3, DVec4, Vec3, Vec4};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

use softgl::lighting::eval::{shade_general, shade_with};
use softgl::lighting::kernel::Accuracy;
use softgl::lighting::params::{
    ColorControl, ColorMaterialMode, LightModelParam, LightParam, MaterialParam,
};
use softgl::lighting::{reference, shade, LightingState, LitState};
use softgl::state::enums::Face;
use softgl::vertex::batch::ShadedVertices;

// ----- what a case is -----

#[derive(Clone, Debug)]
struct LightDesc {
    ambient: Vec4,
    diffuse: Vec4,
    specular: Vec4,
    position: Vec4,
    spot_direction: Vec3,
    cutoff: f32,
    exponent: f32,
    attenuation: [f32; 3],
}

#[derive(Clone, Debug)]
struct MaterialDesc {
    ambient: Vec4,
    diffuse: Vec4,
    specular: Vec4,
    emission: Vec4,
    shininess: f32,
}

/// Where a vertex is, in eye space; some placements refer to a light (by index, modulo the
/// number of lights) so that they can land exactly on it, near it, or on its spot axis.
#[derive(Clone, Debug)]
enum PlaceDesc {
    Point(Vec3),
    Scaled(Vec3, f32),
    NearLight {
        light: usize,
        dir: Vec3,
        distance: f32,
    },
    OnSpotAxis {
        light: usize,
        t: f32,
    },
    Raw(Vec4),
}

#[derive(Clone, Debug)]
enum NormalDesc {
    Direction(Vec3, f32),
    Zero,
    /// ĥ of a light at this vertex, nudged by `nudge` (n·ĥ just below 1).
    Half {
        light: usize,
        nudge: Vec3,
    },
    /// Towards (or away from) a light.
    ToLight {
        light: usize,
        sign: f32,
    },
    Raw(Vec3),
}

#[derive(Clone, Debug)]
struct VertexDesc {
    place: PlaceDesc,
    normal: NormalDesc,
    color: Vec4,
}

#[derive(Clone, Debug)]
struct Scene {
    modelview: DMat4,
    lights: Vec<LightDesc>,
    front: MaterialDesc,
    back: MaterialDesc,
    global_ambient: Vec4,
    local_viewer: bool,
    two_side: bool,
    separate: bool,
    color_material: Option<(Face, ColorMaterialMode)>,
    vertices: Vec<VertexDesc>,
}

// ----- generators -----

/// How a generator weights the ordinary against the extreme and the degenerate.
#[derive(Clone, Copy)]
struct Mix {
    extreme: u32,
    degenerate: u32,
}

const EVERYDAY: Mix = Mix {
    extreme: 0,
    degenerate: 0,
};
const EXTREME: Mix = Mix {
    extreme: 6,
    degenerate: 0,
};
const DEGENERATE: Mix = Mix {
    extreme: 3,
    degenerate: 4,
};

fn component() -> impl Strategy<Value = f32> {
    prop_oneof![6 => 0.0f32..=1.0, 1 => Just(0.0f32), 1 => Just(1.0f32), 1 => Just(0.5f32), 1 => -0.5f32..1.5]
}

fn color(mix: Mix) -> BoxedStrategy<Vec4> {
    let plain = (component(), component(), component(), component())
        .prop_map(|(r, g, b, a)| Vec4::new(r, g, b, a));
    let odd = prop_oneof![
        Just(Vec4::new(f32::NAN, 0.5, 1.0, 1.0)),
        Just(Vec4::new(f32::INFINITY, 0.0, -f32::INFINITY, 1.0)),
        Just(Vec4::new(1e30, -1e30, 0.0, 1.0)),
        Just(Vec4::new(1e-30, 3.0, 0.25, f32::NAN)),
    ];
    prop_oneof![20 => plain, mix.degenerate => odd].boxed()
}

fn vec3(range: f32) -> impl Strategy<Value = Vec3> {
    (-range..=range, -range..=range, -range..=range).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

fn axis() -> impl Strategy<Value = Vec3> {
    prop_oneof![
        Just(Vec3::X),
        Just(Vec3::Y),
        Just(Vec3::Z),
        Just(Vec3::NEG_X),
        Just(Vec3::NEG_Y),
        Just(Vec3::NEG_Z)
    ]
}

fn direction() -> impl Strategy<Value = Vec3> {
    prop_oneof![4 => vec3(1.0), 1 => axis()]
}

fn light_position(mix: Mix) -> BoxedStrategy<Vec4> {
    prop_oneof![
        6 => direction().prop_map(|d| d.extend(0.0)),
        8 => vec3(10.0).prop_map(|p| p.extend(1.0)),
        mix.extreme => (vec3(1.0), prop_oneof![Just(1e-20f32), Just(1e20f32), Just(0.0f32)])
            .prop_map(|(p, s)| (p * s).extend(1.0)),
        mix.extreme => (vec3(10.0), prop_oneof![0.1f32..3.0, -3.0f32..-0.1]).prop_map(|(p, w)| p.extend(w)),
        mix.extreme => Just(Vec4::ZERO),
        mix.degenerate => prop_oneof![
            Just(Vec4::new(f32::NAN, 0.0, 1.0, 1.0)),
            Just(Vec4::new(1.0, 0.0, f32::INFINITY, 0.0)),
            Just(Vec4::new(1e38, 1e38, 0.0, 1e-30)),
        ],
    ]
    .boxed()
}

fn light(mix: Mix) -> impl Strategy<Value = LightDesc> {
    let cutoff = prop_oneof![
        6 => Just(180.0f32),
        2 + mix.extreme => prop_oneof![Just(0.0f32), Just(0.5f32), Just(90.0f32)],
        3 => 0.0f32..=90.0,
    ];
    let exponent = prop_oneof![
        3 => Just(0.0f32),
        1 + mix.extreme => Just(128.0f32),
        3 => 0.0f32..=128.0,
        1 => 0.0f32..1.0,
    ];
    let spot_direction = prop_oneof![
        4 => direction(),
        1 => Just(Vec3::ZERO),
        mix.degenerate => Just(Vec3::new(f32::NAN, 0.0, -1.0)),
    ];
    let attenuation = prop_oneof![
        6 => Just([1.0f32, 0.0, 0.0]),
        1 + mix.extreme => Just([0.0f32, 0.0, 0.0]),
        1 + mix.extreme => Just([0.0f32, 0.0, 1.0]),
        1 => Just([0.0f32, 1.0, 0.0]),
        4 => (0.0f32..2.0, 0.0f32..2.0, 0.0f32..2.0).prop_map(|(c, l, q)| [c, l, q]),
        mix.degenerate => Just([f32::INFINITY, 0.0, 0.0]),
    ];
    (
        color(mix),
        color(mix),
        color(mix),
        light_position(mix),
        spot_direction,
        cutoff,
        exponent,
        attenuation,
    )
        .prop_map(
            |(
                ambient,
                diffuse,
                specular,
                position,
                spot_direction,
                cutoff,
                exponent,
                attenuation,
            )| LightDesc {
                ambient,
                diffuse,
                specular,
                position,
                spot_direction,
                cutoff,
                exponent,
                attenuation,
            },
        )
}

fn material(mix: Mix) -> impl Strategy<Value = MaterialDesc> {
    let shininess = prop_oneof![
        2 + mix.extreme => Just(0.0f32),
        2 + mix.extreme => Just(128.0f32),
        4 => 0.0f32..=128.0,
        1 => 0.0f32..1.0,
        1 => Just(1.0f32),
    ];
    // Specular black (the default) half the time: the evaluation skips ĥ then.
    let specular = prop_oneof![1 => Just(Vec4::new(0.0, 0.0, 0.0, 1.0)), 1 => color(mix)];
    (color(mix), color(mix), specular, color(mix), shininess).prop_map(
        |(ambient, diffuse, specular, emission, shininess)| MaterialDesc {
            ambient,
            diffuse,
            specular,
            emission,
            shininess,
        },
    )
}

fn place(mix: Mix) -> BoxedStrategy<PlaceDesc> {
    let distance = prop_oneof![
        Just(0.0f32),
        Just(1e-20f32),
        Just(1e-6f32),
        Just(0.5f32),
        Just(3.0f32),
        Just(1e20f32)
    ];
    prop_oneof![
        10 => vec3(10.0).prop_map(PlaceDesc::Point),
        mix.extreme => (vec3(1.0), prop_oneof![Just(1e-20f32), Just(1e20f32)]).prop_map(|(p, s)| PlaceDesc::Scaled(p, s)),
        1 + mix.extreme => (0usize..8, direction(), distance)
            .prop_map(|(light, dir, distance)| PlaceDesc::NearLight { light, dir, distance }),
        mix.extreme => (0usize..8, prop_oneof![Just(0.0f32), Just(1e-20f32), 0.01f32..10.0])
            .prop_map(|(light, t)| PlaceDesc::OnSpotAxis { light, t }),
        mix.extreme => prop_oneof![
            (vec3(5.0), prop_oneof![-3.0f32..-0.1, 0.1f32..3.0]).prop_map(|(p, w)| PlaceDesc::Raw(p.extend(w))),
            vec3(1.0).prop_map(|d| PlaceDesc::Raw(d.extend(0.0))),
            Just(PlaceDesc::Raw(Vec4::new(1.0, 2.0, 3.0, 1e-30))),
        ],
        mix.degenerate => prop_oneof![
            Just(PlaceDesc::Raw(Vec4::new(f32::NAN, 0.0, 0.0, 1.0))),
            Just(PlaceDesc::Raw(Vec4::new(0.0, f32::INFINITY, 0.0, 1.0))),
            Just(PlaceDesc::Raw(Vec4::ZERO)),
            Just(PlaceDesc::Raw(Vec4::new(1.0, 1.0, 1.0, f32::INFINITY))),
        ],
    ]
    .boxed()
}

fn normal(mix: Mix) -> BoxedStrategy<NormalDesc> {
    let scale = prop_oneof![
        8 => Just(1.0f32),
        2 => 0.2f32..3.0,
        mix.extreme => prop_oneof![Just(1e-30f32), Just(1e-3f32), Just(1e3f32), Just(1e30f32)],
    ];
    prop_oneof![
        10 => (direction(), scale).prop_map(|(d, s)| NormalDesc::Direction(d, s)),
        1 + mix.extreme => Just(NormalDesc::Zero),
        2 + mix.extreme => (0usize..8, prop_oneof![Just(Vec3::ZERO), vec3(1e-3), vec3(3e-2)])
            .prop_map(|(light, nudge)| NormalDesc::Half { light, nudge }),
        2 => (0usize..8, prop_oneof![Just(1.0f32), Just(-1.0f32)]).prop_map(|(light, sign)| NormalDesc::ToLight { light, sign }),
        mix.degenerate => prop_oneof![
            Just(NormalDesc::Raw(Vec3::new(f32::NAN, 0.0, 1.0))),
            Just(NormalDesc::Raw(Vec3::new(0.0, f32::INFINITY, 0.0))),
            Just(NormalDesc::Raw(Vec3::new(f32::MAX, f32::MAX, 0.0))),
            Just(NormalDesc::Raw(Vec3::new(1e-45, 0.0, 0.0))),
        ],
    ]
    .boxed()
}

fn vertex(mix: Mix) -> impl Strategy<Value = VertexDesc> {
    let vertex_color = prop_oneof![
        10 => (0.0f32..=1.0, 0.0f32..=1.0, 0.0f32..=1.0, 0.0f32..=1.0).prop_map(|(r, g, b, a)| Vec4::new(r, g, b, a)),
        mix.degenerate => Just(Vec4::new(f32::NAN, 1.0, 0.0, 1.0)),
    ];
    (place(mix), normal(mix), vertex_color).prop_map(|(place, normal, color)| VertexDesc {
        place,
        normal,
        color,
    })
}

fn modelview() -> impl Strategy<Value = DMat4> {
    prop_oneof![
        3 => Just(DMat4::IDENTITY),
        1 => (vec3(5.0), vec3(1.0), -180.0f64..180.0).prop_map(|(t, axis, angle)| {
            let axis = axis.as_dvec3().try_normalize().unwrap_or(DVec3::Z);
            DMat4::from_translation(t.as_dvec3()) * DMat4::from_axis_angle(axis, angle.to_radians())
        }),
        1 => Just(DMat4::from_scale(DVec3::splat(2.0))),
    ]
}

fn scene(mix: Mix) -> impl Strategy<Value = Scene> {
    let color_material = prop_oneof![
        3 => Just(None),
        1 => (
            prop_oneof![Just(Face::Front), Just(Face::Back), Just(Face::FrontAndBack)],
            prop_oneof![
                Just(ColorMaterialMode::Emission),
                Just(ColorMaterialMode::Ambient),
                Just(ColorMaterialMode::Diffuse),
                Just(ColorMaterialMode::Specular),
                Just(ColorMaterialMode::AmbientAndDiffuse),
            ],
        )
            .prop_map(Some),
    ];
    (
        modelview(),
        prop::collection::vec(light(mix), 1..=8),
        material(mix),
        material(mix),
        color(mix),
        (any::<bool>(), any::<bool>(), any::<bool>()),
        color_material,
        // Up to 12: more than one lane group of the specialized kernel.
        prop::collection::vec(vertex(mix), 1..=12),
    )
        .prop_map(
            |(
                modelview,
                lights,
                front,
                back,
                global_ambient,
                (local_viewer, two_side, separate),
                color_material,
                vertices,
            )| {
                Scene {
                    modelview,
                    lights,
                    front,
                    back,
                    global_ambient,
                    local_viewer,
                    two_side,
                    separate,
                    color_material,
                    vertices,
                }
            },
        )
}

// ----- building a case -----

impl Scene {
    fn state(&self) -> LightingState {
        let mut s = LightingState::default();
        s.enabled = true;
        for (i, l) in self.lights.iter().enumerate() {
            s.set_light_enabled(i, true);
            for p in [
                LightParam::Ambient(l.ambient),
                LightParam::Diffuse(l.diffuse),
                LightParam::Specular(l.specular),
                LightParam::Position(l.position),
                LightParam::SpotDirection(l.spot_direction),
                LightParam::SpotCutoff(l.cutoff),
                LightParam::SpotExponent(l.exponent),
                LightParam::ConstantAttenuation(l.attenuation[0]),
                LightParam::LinearAttenuation(l.attenuation[1]),
                LightParam::QuadraticAttenuation(l.attenuation[2]),
            ] {
                s.set_light(i, p, &self.modelview)
                    .expect("generated parameters are valid");
            }
        }
        for (face, m) in [(Face::Front, &self.front), (Face::Back, &self.back)] {
            for p in [
                MaterialParam::Ambient(m.ambient),
                MaterialParam::Diffuse(m.diffuse),
                MaterialParam::Specular(m.specular),
                MaterialParam::Emission(m.emission),
                MaterialParam::Shininess(m.shininess),
            ] {
                s.set_material(face, p).unwrap();
            }
        }
        s.set_light_model(LightModelParam::Ambient(self.global_ambient));
        s.set_light_model(LightModelParam::LocalViewer(self.local_viewer));
        s.set_light_model(LightModelParam::TwoSide(self.two_side));
        let control = if self.separate {
            ColorControl::SeparateSpecular
        } else {
            ColorControl::SingleColor
        };
        s.set_light_model(LightModelParam::ColorControl(control));
        if let Some((face, mode)) = self.color_material {
            s.set_color_material(face, mode);
            s.set_color_material_enabled(true, Vec4::new(0.3, 0.6, 0.9, 1.0));
        }
        s
    }

    /// The vertices in eye space, placed against the lights as stored (eye space).
    fn vertices(&self, s: &LightingState) -> (Vec<Vec4>, Vec<Vec3>, Vec<Vec4>) {
        let n = self.lights.len();
        let light_point = |k: usize| {
            let p = s.light(k % n).position;
            if p.w == 1.0 {
                p.truncate()
            } else {
                Vec3::ZERO
            }
        };
        let mut eye = Vec::new();
        let mut normals = Vec::new();
        let mut colors = Vec::new();
        for v in &self.vertices {
            let e = match v.place {
                PlaceDesc::Point(p) => p.extend(1.0),
                PlaceDesc::Scaled(p, s) => (p * s).extend(1.0),
                PlaceDesc::NearLight {
                    light,
                    dir,
                    distance,
                } => {
                    let d = dir.try_normalize().unwrap_or(Vec3::X);
                    (light_point(light) + d * distance).extend(1.0)
                }
                PlaceDesc::OnSpotAxis { light, t } => {
                    let axis = s
                        .light(light % n)
                        .spot_direction
                        .try_normalize()
                        .unwrap_or(Vec3::NEG_Z);
                    (light_point(light) + axis * t).extend(1.0)
                }
                PlaceDesc::Raw(p) => p,
            };
            let towards = |k: usize| -> DVec3 {
                let p = s.light(k % n).position.as_dvec4();
                let v = e.as_dvec4();
                let l = if p.w == 0.0 {
                    p.truncate()
                } else {
                    p.truncate() / p.w - v.truncate() / v.w
                };
                l.try_normalize().unwrap_or(DVec3::Z)
            };
            let nrm = match v.normal {
                NormalDesc::Direction(d, scale) => d.try_normalize().unwrap_or(Vec3::Z) * scale,
                NormalDesc::Zero => Vec3::ZERO,
                NormalDesc::ToLight { light, sign } => (towards(light) * sign as f64).as_vec3(),
                NormalDesc::Half { light, nudge } => {
                    let to_eye = if self.local_viewer {
                        (-e.truncate().as_dvec3())
                            .try_normalize()
                            .unwrap_or(DVec3::Z)
                    } else {
                        DVec3::Z
                    };
                    let h = (towards(light) + to_eye)
                        .try_normalize()
                        .unwrap_or(DVec3::Z);
                    (h + nudge.as_dvec3())
                        .try_normalize()
                        .unwrap_or(DVec3::Z)
                        .as_vec3()
                }
                NormalDesc::Raw(n) => n,
            };
            eye.push(e);
            normals.push(nrm);
            colors.push(v.color);
        }
        (eye, normals, colors)
    }
}

// ----- the check -----

fn level(c: f64) -> f64 {
    (c * 255.0).round()
}

fn compare(what: &str, i: usize, got: Vec4, want: DVec4) -> Result<(), TestCaseError> {
    for ch in 0..4 {
        let g = got[ch];
        prop_assert!(
            g.is_finite() && (0.0..=1.0).contains(&g),
            "{what}[{i}] channel {ch} = {g}"
        );
        let diff = (level(g as f64) - level(want[ch])).abs();
        prop_assert!(
            diff <= 1.0,
            "{what}[{i}] channel {ch}: shade {g} vs oracle {} ({diff} levels)",
            want[ch]
        );
    }
    Ok(())
}

/// Both evaluators against the oracle: `shade` (the specialized kernel when the state has a
/// plan) and the general path alone.
fn check(scene: &Scene) -> Result<(), TestCaseError> {
    let state = scene.state();
    let (eye, normal, color) = scene.vertices(&state);
    let mut out = ShadedVertices::default();
    let lit = LitState::new(state.clone());
    shade(&lit, &eye, &normal, &color, &mut out.lit_colors());
    check_against_oracle(&state, &eye, &normal, &color, &out)?;
    out.clear();
    shade_general(&lit, &eye, &normal, &color, &mut out.lit_colors());
    check_against_oracle(&state, &eye, &normal, &color, &out)
}

fn check_against_oracle(
    state: &LightingState,
    eye: &[Vec4],
    normal: &[Vec3],
    color: &[Vec4],
    out: &ShadedVertices,
) -> Result<(), TestCaseError> {
    let sep = state.separate_specular();
    let two = state.two_sided();
    prop_assert_eq!(out.front.len(), eye.len());
    prop_assert_eq!(out.front_secondary.len(), if sep { eye.len() } else { 0 });
    prop_assert_eq!(out.back.len(), if two { eye.len() } else { 0 });
    prop_assert_eq!(
        out.back_secondary.len(),
        if two && sep { eye.len() } else { 0 }
    );
    for i in 0..eye.len() {
        let r = reference::light_vertex(state, eye[i], normal[i], color[i]);
        compare("front", i, out.front[i], r.front)?;
        if sep {
            compare(
                "front_secondary",
                i,
                out.front_secondary[i],
                r.front_secondary,
            )?;
        }
        if two {
            compare("back", i, out.back[i], r.back)?;
            if sep {
                compare("back_secondary", i, out.back_secondary[i], r.back_secondary)?;
            }
        }
    }
    Ok(())
}

/// The specialized kernel must really be exercised: most everyday states (and a good share
/// of the extreme ones) have a plan.
#[test]
fn most_generated_states_take_the_specialized_kernel() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    for (mix, name, at_least) in [(EVERYDAY, "everyday", 0.6), (EXTREME, "extreme", 0.15)] {
        let mut runner = TestRunner::deterministic();
        let strategy = scene(mix);
        let n = 2000;
        let planned = (0..n)
            .filter(|_| {
                let s = strategy.new_tree(&mut runner).unwrap().current().state();
                let planned = LitState::new(s).setup().plan.is_some();
                planned
            })
            .count();
        let share = planned as f64 / n as f64;
        println!("{name}: {planned} of {n} states take the kernel");
        assert!(
            share >= at_least,
            "{name}: only {share:.2} of the states have a plan"
        );
    }
}

/// The `fast` quality's measured bound: on everyday states, every channel within
/// `FAST_MAX_LEVELS` of the oracle. The figures are printed (`--nocapture`) for the docs.
const FAST_MAX_LEVELS: f64 = 1.0;

#[test]
fn fast_lighting_stays_within_its_measured_bound() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::deterministic();
    let strategy = scene(EVERYDAY);
    let (mut worst, mut sum, mut channels, mut over_one) = (0f64, 0f64, 0usize, 0usize);
    let mut worst_case = None;
    for _ in 0..cases(20_000) {
        let scene = strategy.new_tree(&mut runner).unwrap().current();
        let state = scene.state();
        let (eye, normal, color) = scene.vertices(&state);
        let mut out = ShadedVertices::default();
        shade_with(
            &LitState::new(state.clone()),
            Accuracy::Fast,
            &eye,
            &normal,
            &color,
            &mut out.lit_colors(),
        );
        for i in 0..eye.len() {
            let r = reference::light_vertex(&state, eye[i], normal[i], color[i]);
            let mut pairs = vec![(out.front[i], r.front)];
            if state.separate_specular() {
                pairs.push((out.front_secondary[i], r.front_secondary));
            }
            if state.two_sided() {
                pairs.push((out.back[i], r.back));
            }
            for (got, want) in pairs {
                for ch in 0..4 {
                    assert!(got[ch].is_finite() && (0.0..=1.0).contains(&got[ch]));
                    let d = (level(got[ch] as f64) - level(want[ch])).abs();
                    sum += d;
                    channels += 1;
                    over_one += (d > 1.0) as usize;
                    if d > worst {
                        worst = d;
                        worst_case = Some((scene.vertices[i].clone(), got, want, scene.clone()));
                    }
                }
            }
        }
    }
    println!(
        "fast vs oracle: {channels} channels, max {worst} levels, mean {:.5}, {:.4} % over one level",
        sum / channels as f64,
        100.0 * over_one as f64 / channels as f64
    );
    assert!(
        worst <= FAST_MAX_LEVELS,
        "fast is {worst} levels off the oracle on {worst_case:#?}"
    );
}

/// `explain_vertex`'s terms, summed here as the spec writes the equation (e_cm + a_cm·a_cs +
/// Σ ambient + diffuse (+ specular unless separate), clamped), are exactly the oracle's
/// colours for both faces: the report shows what the oracle computes, term for term.
fn check_explained_terms(scene: &Scene) -> Result<(), TestCaseError> {
    use softgl::lighting::state::Side;
    let state = scene.state();
    let (eye, normal, color) = scene.vertices(&state);
    let clamp = |c: DVec4| c.clamp(DVec4::ZERO, DVec4::ONE);
    for i in 0..eye.len() {
        let lit = reference::light_vertex(&state, eye[i], normal[i], color[i]);
        for (side, want) in [
            (Side::Front, (lit.front, lit.front_secondary)),
            (Side::Back, (lit.back, lit.back_secondary)),
        ] {
            let t = reference::explain_vertex(&state, side, eye[i], normal[i], color[i])
                .expect("lighting is on");
            prop_assert_eq!(t.lights.len(), scene.lights.len());
            let mut primary = t.e_cm.truncate() + t.global_ambient;
            let mut secondary = DVec3::ZERO;
            for l in t.lights.iter().filter(|l| l.vp.is_some()) {
                primary += l.ambient + l.diffuse;
                if t.separate {
                    secondary += l.specular;
                } else {
                    primary += l.specular;
                }
            }
            prop_assert_eq!((primary, secondary), (t.primary_sum, t.secondary_sum));
            let got = (
                clamp(primary.extend(t.d_cm.w)),
                clamp(secondary.extend(0.0)),
            );
            prop_assert_eq!(got, want, "vertex {} {:?}", i, side);
            prop_assert_eq!((t.primary, t.secondary), want);
        }
    }
    Ok(())
}

/// `n` cases, times `SOFTGL_LIGHTING_CASES_SCALE` (default 1) for longer stress runs.
fn cases(n: u32) -> u32 {
    let scale = std::env::var("SOFTGL_LIGHTING_CASES_SCALE")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    n.saturating_mul(scale)
}

// 45 000 + 45 000 + 12 000 + 4 000 + 10 000 = 116 000 cases by default.
proptest! {
    #![proptest_config(ProptestConfig { cases: cases(45_000), max_shrink_iters: 2_000, ..ProptestConfig::default() })]

    #[test]
    fn everyday_scenes_match_the_oracle(scene in scene(EVERYDAY)) {
        check(&scene)?;
    }

    #[test]
    fn extreme_scenes_match_the_oracle(scene in scene(EXTREME)) {
        check(&scene)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(12_000), max_shrink_iters: 2_000, ..ProptestConfig::default() })]

    #[test]
    fn degenerate_inputs_give_finite_colours_matching_the_oracle(scene in scene(DEGENERATE)) {
        check(&scene)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(4_000), max_shrink_iters: 2_000, ..ProptestConfig::default() })]

    #[test]
    fn explained_terms_sum_to_the_oracles_colours(
        scene in prop_oneof![scene(EVERYDAY), scene(EXTREME), scene(DEGENERATE)]
    ) {
        check_explained_terms(&scene)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(10_000), ..ProptestConfig::default() })]

    /// Lighting off: the current colour, clamped, and nothing else.
    #[test]
    fn unlit_vertices_get_the_clamped_colour(c in color(DEGENERATE)) {
        let state = LightingState::default();
        let mut out = ShadedVertices::default();
        shade(&LitState::new(state.clone()), &[], &[], &[c], &mut out.lit_colors());
        prop_assert!(out.front_secondary.is_empty() && out.back.is_empty());
        compare("unlit", 0, out.front[0], reference::light_vertex(&state, Vec4::ZERO, Vec3::ZERO, c).front)?;
    }
}
