//! `LitColors`: where lighting appends its colours — the four colour arrays of a batch's
//! shaded vertices, borrowed from whoever holds them (the pipeline's `ShadedVertices`), so
//! that lighting needs nothing from the pipeline.

use glam::Vec4;

/// The colour arrays lighting appends to (see `eval::shade` for which it fills when).
pub struct LitColors<'a> {
    /// Front-face primary colours (lit, or the clamped colour when lighting is off).
    pub front: &'a mut Vec<Vec4>,
    /// Front-face secondary colours: GL_SEPARATE_SPECULAR_COLOR only.
    pub front_secondary: &'a mut Vec<Vec4>,
    /// Back-face colours: two-sided lighting only.
    pub back: &'a mut Vec<Vec4>,
    pub back_secondary: &'a mut Vec<Vec4>,
}

impl LitColors<'_> {
    /// The arrays' lengths: front, front secondary, back, back secondary.
    pub fn lengths(&self) -> [usize; 4] {
        [
            self.front.len(),
            self.front_secondary.len(),
            self.back.len(),
            self.back_secondary.len(),
        ]
    }
}
