//! The texture-coordinate stage of a draw (sections 2.11.4 and 2.11.2): each textured
//! unit's coordinates — the current or array ones, replaced where coordinate generation is
//! enabled — multiplied by the unit's texture matrix. Runs only for draws that texture.

use std::ops::Range;
use std::sync::Arc;

use glam::{DMat4, Mat4, Vec4};

use crate::texture::texgen::{generate, CoordGen};
use crate::texture::{TextureSnapshot, TextureState, MAX_TEXTURE_UNITS};
use crate::vertex::batch::{ShadedVertices, TexCoords, VertexBatch};

use super::transform::DrawTransform;

/// What a textured draw needs of the texture state, built with its snapshot.
pub struct DrawTexture {
    /// The units that texture, their complete textures and environments.
    pub units: Arc<TextureSnapshot>,
    /// The texture matrix of each unit (None: the identity, skipped).
    matrix: [Option<Mat4>; MAX_TEXTURE_UNITS],
    /// Coordinate generation of each unit (S, T, R, Q).
    gens: [[CoordGen; 4]; MAX_TEXTURE_UNITS],
    /// Whether any textured unit generates a coordinate (then eye positions and normals are
    /// needed).
    generates: bool,
}

impl DrawTexture {
    /// None when no unit textures (the draw takes the untextured path). `fixed_point`:
    /// `fast` quality's LINEAR filter (`texture::fixed_point`).
    pub fn new(
        state: &TextureState,
        matrices: [DMat4; MAX_TEXTURE_UNITS],
        fixed_point: bool,
    ) -> Option<DrawTexture> {
        let units = TextureSnapshot::build_with(state, fixed_point)?;
        let used = |u: usize| units.units.iter().any(|s| s.unit == u);
        let gens: [[CoordGen; 4]; MAX_TEXTURE_UNITS] = std::array::from_fn(|u| state.units[u].gen);
        let generates =
            (0..MAX_TEXTURE_UNITS).any(|u| used(u) && gens[u].iter().any(|g| g.enabled));
        let matrix = std::array::from_fn(|u| {
            (used(u) && matrices[u] != DMat4::IDENTITY).then(|| matrices[u].as_mat4())
        });
        Some(DrawTexture {
            units,
            matrix,
            gens,
            generates,
        })
    }

    /// Appends the final coordinates of `batch[range]` to `out.tex`.
    pub fn coords(
        &self,
        t: &DrawTransform,
        batch: &VertexBatch,
        range: Range<usize>,
        out: &mut ShadedVertices,
    ) {
        let zero = [Vec4::ZERO; MAX_TEXTURE_UNITS];
        for i in range {
            let mut tc: TexCoords = batch.tex.get(i).copied().unwrap_or(zero);
            if self.generates {
                let object = batch.position[i];
                let eye = t.modelview * object;
                let normal = t.eye_normal(batch.normal[i]);
                for u in &self.units.units {
                    let gens = &self.gens[u.unit];
                    if gens.iter().any(|g| g.enabled) {
                        tc[u.unit] = generate(gens, tc[u.unit], object, eye, normal);
                    }
                }
            }
            for u in &self.units.units {
                if let Some(m) = &self.matrix[u.unit] {
                    tc[u.unit] = *m * tc[u.unit];
                }
            }
            out.tex.push(tc);
        }
    }
}
