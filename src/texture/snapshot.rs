//! What the rasterizer samples: an immutable picture of every enabled, complete unit (its
//! texture levels, parameters and environment), built once when a draw is recorded and
//! shared (`Arc`) by the worker threads. A draw with no unit enabled gets None and pays
//! nothing per fragment.

use std::sync::Arc;

use super::env::{EnvMode, TexEnv};
use super::sampler::CompleteTexture;
use super::state::{TextureState, MAX_TEXTURE_UNITS};

/// One enabled unit: its complete texture and environment.
#[derive(Clone, Debug)]
pub struct UnitSampler {
    pub unit: usize,
    pub texture: CompleteTexture,
    pub env: TexEnv,
}

impl UnitSampler {
    /// The unit's texture colour at its coordinates (s, t, r, q) for λ_base `lambda`.
    #[inline]
    pub fn sample(&self, coord: [f32; 4], lambda: f32) -> [f32; 4] {
        self.texture.sample(coord, lambda, self.env.lod_bias)
    }

    /// The environment applied to the unit's texture colour `tex` when the unit is alone
    /// (`TextureSnapshot::alone`): over the primary colour, reading no other unit.
    #[inline]
    pub fn apply_alone(&self, tex: [f32; 4], primary: [f32; 4]) -> [f32; 4] {
        self.env
            .apply(self.texture.base, tex, primary, primary, &[])
            .unwrap_or(primary)
    }
}

#[derive(Clone, Debug)]
pub struct TextureSnapshot {
    /// The units that texture, in unit order (units that are disabled or whose texture is
    /// incomplete are left out: they pass the colour on unchanged).
    pub units: Vec<UnitSampler>,
}

impl TextureSnapshot {
    /// None when no unit textures (every unit disabled, or enabled with an incomplete
    /// texture, which section 3.8.16 of 2.1 treats as disabled).
    pub fn build(state: &TextureState) -> Option<Arc<TextureSnapshot>> {
        Self::build_with(state, false)
    }

    /// `build`, the textures filtering LINEAR in fixed point where `fixed_point` (`fast`
    /// quality; see `texture::fixed_point`).
    pub fn build_with(state: &TextureState, fixed_point: bool) -> Option<Arc<TextureSnapshot>> {
        if !state.any_enabled() {
            return None;
        }
        let units: Vec<UnitSampler> = (0..MAX_TEXTURE_UNITS)
            .filter_map(|u| {
                let texture = state.unit_object(u)?.complete()?;
                let texture = if fixed_point {
                    texture.fixed_point()
                } else {
                    texture
                };
                Some(UnitSampler {
                    unit: u,
                    texture,
                    env: state.units[u].env,
                })
            })
            .collect();
        (!units.is_empty()).then(|| Arc::new(TextureSnapshot { units }))
    }

    /// The base level's (width, height, depth) of each textured unit, by unit index, for
    /// `sampler::lambda` (0 for a unit that does not texture).
    pub fn sizes(&self) -> [[f32; 3]; MAX_TEXTURE_UNITS] {
        let mut out = [[0.0; 3]; MAX_TEXTURE_UNITS];
        for u in &self.units {
            out[u.unit] = u.texture.size();
        }
        out
    }

    /// `sizes`, for the units whose λ can change their colour (see
    /// `CompleteTexture::lambda_matters`); None for the others, which sample alike at any λ.
    pub fn lod_sizes(&self) -> [Option<[f32; 3]>; MAX_TEXTURE_UNITS] {
        let mut out = [None; MAX_TEXTURE_UNITS];
        for u in self.units.iter().filter(|u| u.texture.lambda_matters()) {
            out[u.unit] = Some(u.texture.size());
        }
        out
    }

    /// The one textured unit when it reads no other unit's texture (its environment is not
    /// COMBINE): then no table of unit textures is needed.
    #[inline]
    pub fn alone(&self) -> Option<&UnitSampler> {
        match self.units.as_slice() {
            [u] if u.env.mode != EnvMode::Combine => Some(u),
            _ => None,
        }
    }

    /// Section 3.8.13 for one fragment: every unit's texture sampled at `coords[unit]` with
    /// `lambdas[unit]`, then the environments applied in unit order to the primary colour.
    /// Returns the textured colour (before colour sum and fog).
    #[inline]
    pub fn shade(
        &self,
        coords: &[[f32; 4]; MAX_TEXTURE_UNITS],
        lambdas: &[f32; MAX_TEXTURE_UNITS],
        primary: [f32; 4],
    ) -> [f32; 4] {
        if let Some(u) = self.alone() {
            return u.apply_alone(u.sample(coords[u.unit], lambdas[u.unit]), primary);
        }
        let mut textures = [None; MAX_TEXTURE_UNITS];
        for u in &self.units {
            textures[u.unit] = Some(u.sample(coords[u.unit], lambdas[u.unit]));
        }
        let mut colour = primary;
        for u in &self.units {
            let tex = textures[u.unit].unwrap_or([0.0; 4]);
            if let Some(c) = u.env.apply(u.texture.base, tex, colour, primary, &textures) {
                colour = c;
            }
        }
        colour
    }
}
