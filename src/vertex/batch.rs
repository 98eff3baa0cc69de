//! A batch of vertices on their way through the pipeline, as a struct of arrays: what the
//! application gave (object position, normal, colour, edge flag) and what each stage adds.

use glam::{Vec3, Vec4};

use crate::lighting::shared_runs::LitRuns;
use crate::lighting::LitColors;
use crate::texture::MAX_TEXTURE_UNITS;

/// The per-vertex inputs: filled by glBegin/glEnd recording or by vertex-array fetch.
#[derive(Clone, Debug, Default)]
pub struct VertexBatch {
    /// Object-space positions (x, y, z, w).
    pub position: Vec<Vec4>,
    /// Object-space normals, as given (not normalised).
    pub normal: Vec<Vec3>,
    /// The current colour at each vertex (clamped to [0, 1] as the spec clamps glColor).
    pub color: Vec<Vec4>,
    /// Edge flags, for GL_LINE / GL_POINT polygon modes.
    pub edge: Vec<bool>,
    /// The draw's vertex sequence as indices into the columns (an indexed draw lists each
    /// distinct vertex once); empty: the columns are the sequence.
    pub elements: Vec<u32>,
    /// The texture coordinates of every unit, as given: empty unless a unit textures
    /// (recorded only then, so untextured draws pay nothing).
    pub tex: Vec<TexCoords>,
    /// Fog coordinates (1.4): empty unless fog is on and GL_FOG_COORDINATE is its source.
    pub fog_coord: Vec<f32>,
    /// Secondary colours (1.4): empty unless GL_COLOR_SUM adds them with lighting off.
    pub secondary: Vec<Vec4>,
}

/// Which optional per-vertex columns a draw records.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OptionalColumns {
    pub fog_coord: bool,
    pub secondary: bool,
}

impl OptionalColumns {
    /// Whether a draw records either column.
    #[inline(always)]
    pub fn any(self) -> bool {
        self.fog_coord | self.secondary
    }
}

/// (s, t, r, q) of each texture unit.
pub type TexCoords = [Vec4; MAX_TEXTURE_UNITS];

impl VertexBatch {
    pub fn len(&self) -> usize {
        self.position.len()
    }

    /// The vertices the draw specifies, repeats counted (its work beyond transform and
    /// lighting: assembly, and the primitives it makes).
    pub fn sequence_len(&self) -> usize {
        if self.elements.is_empty() {
            self.len()
        } else {
            self.elements.len()
        }
    }

    pub fn is_empty(&self) -> bool {
        self.position.is_empty()
    }

    /// Empties the batch but keeps its allocations for the next primitive.
    pub fn clear(&mut self) {
        self.position.clear();
        self.normal.clear();
        self.color.clear();
        self.edge.clear();
        self.elements.clear();
        self.tex.clear();
        self.fog_coord.clear();
        self.secondary.clear();
    }

    /// Room for `n` more vertices (no reallocation while they are pushed).
    pub fn reserve(&mut self, n: usize) {
        self.position.reserve(n);
        self.normal.reserve(n);
        self.color.reserve(n);
        self.edge.reserve(n);
    }

    /// The last `n` vertices (every column they have; not `elements`, which immediate mode,
    /// the only user, does not record).
    pub fn tail(&self, n: usize) -> VertexBatch {
        self.range(self.len().saturating_sub(n)..self.len())
    }

    /// Vertices `r` (every column they have; not `elements`, as `tail`).
    pub fn range(&self, r: std::ops::Range<usize>) -> VertexBatch {
        // (Columns not recorded are empty: they stay empty.)
        let part = |len: usize| r.start.min(len)..r.end.min(len);
        fn take<T: Clone>(v: &[T], r: std::ops::Range<usize>) -> Vec<T> {
            v[r].to_vec()
        }
        VertexBatch {
            position: take(&self.position, part(self.position.len())),
            normal: take(&self.normal, part(self.normal.len())),
            color: take(&self.color, part(self.color.len())),
            edge: take(&self.edge, part(self.edge.len())),
            elements: Vec::new(),
            tex: take(&self.tex, part(self.tex.len())),
            fog_coord: take(&self.fog_coord, part(self.fog_coord.len())),
            secondary: take(&self.secondary, part(self.secondary.len())),
        }
    }

    /// Appends `other`'s vertices (column by column, as `tail` took them).
    pub fn append(&mut self, other: &VertexBatch) {
        self.position.extend_from_slice(&other.position);
        self.normal.extend_from_slice(&other.normal);
        self.color.extend_from_slice(&other.color);
        self.edge.extend_from_slice(&other.edge);
        self.tex.extend_from_slice(&other.tex);
        self.fog_coord.extend_from_slice(&other.fog_coord);
        self.secondary.extend_from_slice(&other.secondary);
    }

    #[inline]
    pub fn push(&mut self, position: Vec4, normal: Vec3, color: Vec4, edge: bool) {
        self.position.push(position);
        self.normal.push(normal);
        self.color.push(color);
        self.edge.push(edge);
    }
}

/// What the transform and lighting stages produce for a batch; reused between draws.
#[derive(Clone, Debug, Default)]
pub struct ShadedVertices {
    /// Eye-space positions (modelview · position).
    pub eye: Vec<Vec4>,
    /// Eye-space normals (normal matrix · normal, then GL_NORMALIZE / GL_RESCALE_NORMAL).
    pub eye_normal: Vec<Vec3>,
    /// Clip-space positions (projection · eye).
    pub clip: Vec<Vec4>,
    /// Front-face primary colour (lit, or the current colour when lighting is off).
    pub front: Vec<Vec4>,
    /// Front-face secondary colour: empty unless GL_SEPARATE_SPECULAR_COLOR is in use.
    pub front_secondary: Vec<Vec4>,
    /// Back-face colours: empty unless two-sided lighting is on.
    pub back: Vec<Vec4>,
    pub back_secondary: Vec<Vec4>,
    /// The fog coordinate (eye-space distance |z_e|): empty unless GL_FOG is on.
    pub fog: Vec<f32>,
    /// Texture coordinates after generation and the texture matrices: empty unless a unit
    /// textures.
    pub tex: Vec<TexCoords>,
    /// The derived point size (point parameters, 1.4): empty unless they attenuate or clamp.
    pub point_size: Vec<f32>,
    /// Working space of lighting shared along runs of one normal (`shared_runs`).
    pub runs: LitRuns,
}

impl ShadedVertices {
    /// The colour arrays, for lighting to append to.
    pub fn lit_colors(&mut self) -> LitColors<'_> {
        LitColors {
            front: &mut self.front,
            front_secondary: &mut self.front_secondary,
            back: &mut self.back,
            back_secondary: &mut self.back_secondary,
        }
    }

    pub fn clear(&mut self) {
        self.eye.clear();
        self.eye_normal.clear();
        self.clip.clear();
        self.front.clear();
        self.front_secondary.clear();
        self.back.clear();
        self.back_secondary.clear();
        self.fog.clear();
        self.tex.clear();
        self.point_size.clear();
    }
}
