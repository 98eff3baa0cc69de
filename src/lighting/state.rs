//! Lighting state as the spec's tables 6.11–6.13 list it: eight lights, a front and a back
//! material, the light model and colour-material tracking — with the spec's initial values.
//! Every change goes through a method that bumps `generation`, so the precomputed
//! `LightingSetup` is rebuilt only after the state really changed.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use glam::{DMat3, DMat4, Vec3, Vec4};

use super::params::{
    ColorControl, ColorMaterialMode, LightModelParam, LightParam, LightPname, MaterialParam,
    MaterialPname,
};
use crate::error::{GlError, GlResult};
use crate::gl::*;
use crate::state::enums::{Face, MAX_LIGHTS};
use crate::state::get::GetValue;

/// One light source (table 6.12). Position and spot direction are in eye coordinates: they
/// were transformed by the modelview current when glLight set them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    pub enabled: bool,
    pub ambient: Vec4,
    pub diffuse: Vec4,
    pub specular: Vec4,
    /// Homogeneous: w = 0 is a directional light, otherwise the point xyz / w.
    pub position: Vec4,
    pub spot_direction: Vec3,
    pub spot_exponent: f32,
    /// Degrees: [0, 90], or 180 for "no cone".
    pub spot_cutoff: f32,
    /// k_c, k_l, k_q of 1 / (k_c + k_l·d + k_q·d²).
    pub attenuation: [f32; 3],
}

impl Light {
    /// GL_LIGHT0 is white; the others are black (diffuse and specular), all at (0, 0, 1, 0).
    pub fn initial(index: usize) -> Self {
        let white_if_first = if index == 0 {
            Vec4::ONE
        } else {
            Vec4::new(0.0, 0.0, 0.0, 1.0)
        };
        Light {
            enabled: false,
            ambient: Vec4::new(0.0, 0.0, 0.0, 1.0),
            diffuse: white_if_first,
            specular: white_if_first,
            position: Vec4::new(0.0, 0.0, 1.0, 0.0),
            spot_direction: Vec3::new(0.0, 0.0, -1.0),
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            attenuation: [1.0, 0.0, 0.0],
        }
    }
}

/// A material (table 6.11).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    pub ambient: Vec4,
    pub diffuse: Vec4,
    pub specular: Vec4,
    pub emission: Vec4,
    pub shininess: f32,
    pub color_indexes: Vec3,
}

impl Default for Material {
    fn default() -> Self {
        Material {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            diffuse: Vec4::new(0.8, 0.8, 0.8, 1.0),
            specular: Vec4::new(0.0, 0.0, 0.0, 1.0),
            emission: Vec4::new(0.0, 0.0, 0.0, 1.0),
            shininess: 0.0,
            color_indexes: Vec3::new(0.0, 1.0, 1.0),
        }
    }
}

/// The light model (glLightModel).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightModel {
    pub ambient: Vec4,
    pub local_viewer: bool,
    pub two_side: bool,
    pub color_control: ColorControl,
}

impl Default for LightModel {
    fn default() -> Self {
        LightModel {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            local_viewer: false,
            two_side: false,
            color_control: ColorControl::SingleColor,
        }
    }
}

/// glColorMaterial and GL_COLOR_MATERIAL.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColorMaterial {
    pub enabled: bool,
    pub face: Face,
    pub mode: ColorMaterialMode,
}

impl Default for ColorMaterial {
    fn default() -> Self {
        ColorMaterial {
            enabled: false,
            face: Face::FrontAndBack,
            mode: ColorMaterialMode::AmbientAndDiffuse,
        }
    }
}

/// One of the two materials (a `Face` may name both).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    Front,
    Back,
}

impl Side {
    fn index(self) -> usize {
        self as usize
    }

    /// The sides a glMaterial / glColorMaterial face names.
    pub fn of(face: Face) -> impl Iterator<Item = Side> {
        [
            (face.includes_front(), Side::Front),
            (face.includes_back(), Side::Back),
        ]
        .into_iter()
        .filter_map(|(on, s)| on.then_some(s))
    }

    /// glGetMaterial takes GL_FRONT or GL_BACK only.
    pub fn from_gl(value: u32) -> GlResult<Side> {
        match value {
            GL_FRONT => Ok(Side::Front),
            GL_BACK => Ok(Side::Back),
            _ => Err(GlError::bad_enum(
                "glGetMaterial face (GL_FRONT or GL_BACK)",
                value,
            )),
        }
    }
}

/// A material colour that colour material can track.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Component {
    Emission,
    Ambient,
    Diffuse,
    Specular,
}

impl ColorMaterial {
    /// Whether `component` of `side` follows the current colour right now.
    pub fn tracks(&self, side: Side, component: Component) -> bool {
        let face_ok = match side {
            Side::Front => self.face.includes_front(),
            Side::Back => self.face.includes_back(),
        };
        let mode_ok = match self.mode {
            ColorMaterialMode::Emission => component == Component::Emission,
            ColorMaterialMode::Ambient => component == Component::Ambient,
            ColorMaterialMode::Diffuse => component == Component::Diffuse,
            ColorMaterialMode::Specular => component == Component::Specular,
            ColorMaterialMode::AmbientAndDiffuse => {
                matches!(component, Component::Ambient | Component::Diffuse)
            }
        };
        self.enabled && face_ok && mode_ok
    }

    /// Which of (emission, ambient, diffuse, specular) of `side` follow the current colour.
    pub fn tracked(&self, side: Side) -> [bool; 4] {
        COMPONENTS.map(|c| self.tracks(side, c))
    }
}

impl Material {
    pub fn component_mut(&mut self, c: Component) -> &mut Vec4 {
        match c {
            Component::Emission => &mut self.emission,
            Component::Ambient => &mut self.ambient,
            Component::Diffuse => &mut self.diffuse,
            Component::Specular => &mut self.specular,
        }
    }
}

const COMPONENTS: [Component; 4] = [
    Component::Emission,
    Component::Ambient,
    Component::Diffuse,
    Component::Specular,
];

/// Generations are drawn from one counter for the whole process, so two states that differ
/// never carry the same generation (a glPopAttrib restores a state with the generation it
/// had; a later change cannot give a different state that number again).
static NEXT_GENERATION: AtomicU64 = AtomicU64::new(1);

/// All lighting state. `enabled` (GL_LIGHTING) is public because the pipeline reads it per
/// draw and it does not affect the precomputed setup; everything else changes through methods.
#[derive(Clone, Debug)]
pub struct LightingState {
    pub enabled: bool,
    lights: [Light; MAX_LIGHTS],
    materials: [Material; 2],
    model: LightModel,
    color_material: ColorMaterial,
    /// The last current colour the core reported (what colour material tracks).
    current_color: Vec4,
    /// Renewed by every change the setup depends on (unique in the process).
    generation: u64,
    /// How many times a setup was built from this state and its clones (diagnostics and
    /// tests of the caching: `setup::LitState` counts here).
    builds: Arc<AtomicU64>,
}

impl Default for LightingState {
    fn default() -> Self {
        LightingState {
            enabled: false,
            lights: std::array::from_fn(Light::initial),
            materials: [Material::default(); 2],
            model: LightModel::default(),
            color_material: ColorMaterial::default(),
            current_color: Vec4::ONE,
            generation: 0,
            builds: Arc::new(AtomicU64::new(0)),
        }
    }
}

impl LightingState {
    // ----- the interface the core calls -----

    /// glEnable / glDisable(GL_LIGHTi). Out-of-range indices are ignored (the C boundary
    /// has rejected them already).
    pub fn set_light_enabled(&mut self, light: usize, on: bool) {
        if let Some(l) = self.lights.get_mut(light) {
            l.enabled = on;
            self.touch();
        }
    }

    pub fn light_enabled(&self, light: usize) -> bool {
        self.lights.get(light).is_some_and(|l| l.enabled)
    }

    /// glEnable / glDisable(GL_COLOR_MATERIAL). Enabling makes the current colour take
    /// effect on the tracked material(s) at once (section 2.14.3).
    pub fn set_color_material_enabled(&mut self, on: bool, current_color: Vec4) {
        self.color_material.enabled = on;
        self.current_color = current_color;
        self.apply_current_color();
        self.touch();
    }

    pub fn color_material_enabled(&self) -> bool {
        self.color_material.enabled
    }

    /// Every glColor: the tracked material components follow it. This does not invalidate
    /// the setup: while colour material is on, the setup never reads tracked components
    /// (the evaluation takes them from each vertex's colour), so a glColor per vertex costs
    /// no rebuild.
    pub fn on_current_color(&mut self, color: Vec4) {
        self.current_color = color;
        self.apply_current_color();
    }

    /// GL_LIGHT_MODEL_TWO_SIDE, when lighting is on (back colours are produced).
    pub fn two_sided(&self) -> bool {
        self.enabled && self.model.two_side
    }

    /// GL_SEPARATE_SPECULAR_COLOR, when lighting is on (secondary colours are produced).
    pub fn separate_specular(&self) -> bool {
        self.enabled && self.model.color_control == ColorControl::SeparateSpecular
    }

    /// glGet* of lighting state; None for pnames that are not lighting state.
    pub fn get(&self, pname: u32) -> Option<GetValue> {
        let light = pname.wrapping_sub(GL_LIGHT0) as usize;
        Some(match pname {
            GL_LIGHTING => GetValue::bool(self.enabled),
            _ if (GL_LIGHT0..GL_LIGHT0 + MAX_LIGHTS as u32).contains(&pname) => {
                GetValue::bool(self.lights[light].enabled)
            }
            GL_LIGHT_MODEL_AMBIENT => GetValue::normalized(&self.model.ambient.to_array()),
            GL_LIGHT_MODEL_LOCAL_VIEWER => GetValue::bool(self.model.local_viewer),
            GL_LIGHT_MODEL_TWO_SIDE => GetValue::bool(self.model.two_side),
            GL_LIGHT_MODEL_COLOR_CONTROL => GetValue::enumerant(self.model.color_control.to_gl()),
            GL_COLOR_MATERIAL => GetValue::bool(self.color_material.enabled),
            GL_COLOR_MATERIAL_FACE => GetValue::enumerant(self.color_material.face.to_gl()),
            GL_COLOR_MATERIAL_PARAMETER => GetValue::enumerant(self.color_material.mode.to_gl()),
            GL_MAX_LIGHTS => GetValue::int(MAX_LIGHTS as i64),
            _ => return None,
        })
    }

    // ----- the glLight / glMaterial / glLightModel / glColorMaterial commands -----

    /// glLight: validates, then applies; a position or spot direction is transformed to eye
    /// coordinates by `modelview` (the one current at the call).
    pub fn set_light(&mut self, light: usize, param: LightParam, modelview: &DMat4) -> GlResult {
        param.validate()?;
        let Some(l) = self.lights.get_mut(light) else {
            return Err(GlError::invalid_enum(format!(
                "light index {light} is not below GL_MAX_LIGHTS"
            )));
        };
        match param {
            LightParam::Ambient(c) => l.ambient = c,
            LightParam::Diffuse(c) => l.diffuse = c,
            LightParam::Specular(c) => l.specular = c,
            LightParam::Position(p) => l.position = (*modelview * p.as_dvec4()).as_vec4(),
            LightParam::SpotDirection(d) => {
                l.spot_direction = (DMat3::from_mat4(*modelview) * d.as_dvec3()).as_vec3()
            }
            LightParam::SpotExponent(e) => l.spot_exponent = e,
            LightParam::SpotCutoff(c) => l.spot_cutoff = c,
            LightParam::ConstantAttenuation(k) => l.attenuation[0] = k,
            LightParam::LinearAttenuation(k) => l.attenuation[1] = k,
            LightParam::QuadraticAttenuation(k) => l.attenuation[2] = k,
        }
        self.touch();
        Ok(())
    }

    /// glMaterial. While colour material is on, the components it tracks follow the current
    /// colour "at all times", so a glMaterial of those components has no effect (as in Mesa).
    pub fn set_material(&mut self, face: Face, param: MaterialParam) -> GlResult {
        param.validate()?;
        for side in Side::of(face) {
            let cm = self.color_material;
            let m = &mut self.materials[side.index()];
            let mut set = |c: Component, v: Vec4| {
                if !cm.tracks(side, c) {
                    *m.component_mut(c) = v;
                }
            };
            match param {
                MaterialParam::Ambient(c) => set(Component::Ambient, c),
                MaterialParam::Diffuse(c) => set(Component::Diffuse, c),
                MaterialParam::Specular(c) => set(Component::Specular, c),
                MaterialParam::Emission(c) => set(Component::Emission, c),
                MaterialParam::AmbientAndDiffuse(c) => {
                    set(Component::Ambient, c);
                    set(Component::Diffuse, c);
                }
                MaterialParam::Shininess(s) => m.shininess = s,
                MaterialParam::ColorIndexes(i) => m.color_indexes = i,
            }
        }
        self.touch();
        Ok(())
    }

    /// glLightModel.
    pub fn set_light_model(&mut self, param: LightModelParam) {
        match param {
            LightModelParam::Ambient(c) => self.model.ambient = c,
            LightModelParam::LocalViewer(b) => self.model.local_viewer = b,
            LightModelParam::TwoSide(b) => self.model.two_side = b,
            LightModelParam::ColorControl(c) => self.model.color_control = c,
        }
        self.touch();
    }

    /// glColorMaterial. If tracking is on, the newly tracked components take the current
    /// colour at once (they track it "at all times").
    pub fn set_color_material(&mut self, face: Face, mode: ColorMaterialMode) {
        self.color_material.face = face;
        self.color_material.mode = mode;
        self.apply_current_color();
        self.touch();
    }

    // ----- queries -----

    pub fn light(&self, light: usize) -> &Light {
        &self.lights[light]
    }

    pub fn lights(&self) -> &[Light; MAX_LIGHTS] {
        &self.lights
    }

    pub fn material(&self, side: Side) -> &Material {
        &self.materials[side.index()]
    }

    pub fn model(&self) -> &LightModel {
        &self.model
    }

    pub fn color_material(&self) -> &ColorMaterial {
        &self.color_material
    }

    /// glGetLight: eye-space position and direction; colours marked for the integer mapping.
    pub fn get_light(&self, light: usize, pname: LightPname) -> GlResult<GetValue> {
        let Some(l) = self.lights.get(light) else {
            return Err(GlError::invalid_enum(format!(
                "light index {light} is not below GL_MAX_LIGHTS"
            )));
        };
        Ok(match pname {
            LightPname::Ambient => GetValue::normalized(&l.ambient.to_array()),
            LightPname::Diffuse => GetValue::normalized(&l.diffuse.to_array()),
            LightPname::Specular => GetValue::normalized(&l.specular.to_array()),
            LightPname::Position => GetValue::floats(&l.position.to_array()),
            LightPname::SpotDirection => GetValue::floats(&l.spot_direction.to_array()),
            LightPname::SpotExponent => GetValue::floats(&[l.spot_exponent]),
            LightPname::SpotCutoff => GetValue::floats(&[l.spot_cutoff]),
            LightPname::ConstantAttenuation => GetValue::floats(&[l.attenuation[0]]),
            LightPname::LinearAttenuation => GetValue::floats(&[l.attenuation[1]]),
            LightPname::QuadraticAttenuation => GetValue::floats(&[l.attenuation[2]]),
        })
    }

    /// glGetMaterial (GL_AMBIENT_AND_DIFFUSE is not a query: GL_INVALID_ENUM).
    pub fn get_material(&self, side: Side, pname: MaterialPname) -> GlResult<GetValue> {
        let m = self.material(side);
        Ok(match pname {
            MaterialPname::Ambient => GetValue::normalized(&m.ambient.to_array()),
            MaterialPname::Diffuse => GetValue::normalized(&m.diffuse.to_array()),
            MaterialPname::Specular => GetValue::normalized(&m.specular.to_array()),
            MaterialPname::Emission => GetValue::normalized(&m.emission.to_array()),
            MaterialPname::Shininess => GetValue::floats(&[m.shininess]),
            MaterialPname::ColorIndexes => GetValue::floats(&m.color_indexes.to_array()),
            MaterialPname::AmbientAndDiffuse => {
                return Err(GlError::bad_enum("glGetMaterial parameter", pname.to_gl()))
            }
        })
    }

    // ----- what the precomputed setup (`setup::LitState`) is keyed and counted by -----

    /// The colour GL_COLOR_MATERIAL copies into the material (None while it is off): the
    /// one part of the state a change of which leaves the generation as it is.
    pub fn tracked_color(&self) -> Option<Vec4> {
        self.color_material_enabled().then_some(self.current_color)
    }

    /// How many state changes the setup has seen (for tests of the caching).
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// How many times a setup has been built from this state (or a clone of it).
    pub fn setup_builds(&self) -> u64 {
        self.builds.load(Ordering::Relaxed)
    }

    /// A setup was built from this state.
    pub fn count_setup_build(&self) {
        self.builds.fetch_add(1, Ordering::Relaxed);
    }

    fn touch(&mut self) {
        self.generation = NEXT_GENERATION.fetch_add(1, Ordering::Relaxed);
    }

    fn apply_current_color(&mut self) {
        let cm = self.color_material;
        for side in [Side::Front, Side::Back] {
            for c in COMPONENTS {
                if cm.tracks(side, c) {
                    *self.materials[side.index()].component_mut(c) = self.current_color;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn initial_values_are_the_specs() {
        let s = LightingState::default();
        assert!(!s.enabled && !s.light_enabled(0));
        assert_eq!(s.light(0).diffuse, Vec4::ONE);
        assert_eq!(s.light(1).specular, Vec4::new(0.0, 0.0, 0.0, 1.0));
        assert_eq!(s.light(3).position, Vec4::new(0.0, 0.0, 1.0, 0.0));
        assert_eq!(
            s.material(Side::Back).diffuse,
            Vec4::new(0.8, 0.8, 0.8, 1.0)
        );
        assert_eq!(s.model().ambient, Vec4::new(0.2, 0.2, 0.2, 1.0));
        assert_eq!(
            s.get(GL_COLOR_MATERIAL_PARAMETER),
            Some(GetValue::enumerant(GL_AMBIENT_AND_DIFFUSE))
        );
        assert_eq!(s.get(GL_MAX_LIGHTS), Some(GetValue::int(8)));
        assert_eq!(s.get(GL_DEPTH_TEST), None);
    }

    #[test]
    fn positions_go_to_eye_space_at_the_call() {
        let mut s = LightingState::default();
        let mv = DMat4::from_translation(glam::DVec3::new(1.0, 2.0, 3.0));
        s.set_light(2, LightParam::Position(Vec4::new(0.0, 0.0, 0.0, 1.0)), &mv)
            .unwrap();
        s.set_light(2, LightParam::SpotDirection(Vec3::new(0.0, 0.0, -1.0)), &mv)
            .unwrap();
        assert_eq!(s.light(2).position, Vec4::new(1.0, 2.0, 3.0, 1.0));
        assert_eq!(s.light(2).spot_direction, Vec3::new(0.0, 0.0, -1.0));
    }

    #[test]
    fn errors_leave_state_unchanged() {
        let mut s = LightingState::default();
        let g = s.generation();
        assert!(s
            .set_light(0, LightParam::SpotCutoff(95.0), &DMat4::IDENTITY)
            .is_err());
        assert!(s
            .set_material(Face::Front, MaterialParam::Shininess(200.0))
            .is_err());
        assert_eq!(s.light(0).spot_cutoff, 180.0);
        assert_eq!(s.material(Side::Front).shininess, 0.0);
        assert_eq!(s.generation(), g);
    }

    #[test]
    fn color_material_tracks_and_blocks_material_writes() {
        let mut s = LightingState::default();
        let red = Vec4::new(1.0, 0.0, 0.0, 1.0);
        s.set_color_material(Face::Front, ColorMaterialMode::Diffuse);
        s.set_color_material_enabled(true, red);
        assert_eq!(s.material(Side::Front).diffuse, red);
        assert_eq!(
            s.material(Side::Back).diffuse,
            Vec4::new(0.8, 0.8, 0.8, 1.0)
        );
        s.set_material(
            Face::FrontAndBack,
            MaterialParam::AmbientAndDiffuse(Vec4::ONE),
        )
        .unwrap();
        assert_eq!(
            s.material(Side::Front).diffuse,
            red,
            "tracked: glMaterial has no effect"
        );
        assert_eq!(
            s.material(Side::Front).ambient,
            Vec4::ONE,
            "untracked: applied"
        );
        assert_eq!(s.material(Side::Back).diffuse, Vec4::ONE);
        let green = Vec4::new(0.0, 1.0, 0.0, 1.0);
        s.on_current_color(green);
        assert_eq!(s.material(Side::Front).diffuse, green);
        s.set_color_material(Face::Front, ColorMaterialMode::Emission);
        assert_eq!(
            s.material(Side::Front).emission,
            green,
            "newly tracked takes the colour at once"
        );
        s.set_color_material_enabled(false, red);
        s.on_current_color(Vec4::ZERO);
        assert_eq!(
            s.material(Side::Front).emission,
            green,
            "disabled: keeps the last colour, tracks no more"
        );
    }

    #[test]
    fn generations_are_renewed_by_changes_only_and_never_reused() {
        let mut s = LightingState::default();
        let g0 = s.generation();
        s.on_current_color(Vec4::ZERO);
        assert_eq!(s.generation(), g0, "glColor does not renew the generation");
        let saved = s.clone();
        s.set_light_enabled(0, true);
        let g1 = s.generation();
        assert_ne!(g1, g0);
        // Back to the saved state (glPopAttrib), then another change: a new number again.
        s = saved;
        s.set_light_enabled(1, true);
        assert_ne!(s.generation(), g1);
        assert_ne!(s.generation(), g0);
    }
}
