//! State of OpenGL 1.1–1.4 commands that softgl stores (and partly applies) without a
//! module of their own: the raster position, user clip planes, stipple patterns, the clear
//! values of buffers softgl does not have, and the read buffer.

use glam::{DVec4, Vec4};

use super::enums::MAX_CLIP_PLANES;
use super::get::GetValue;
use super::raster_pos::RasterPos;
use crate::gl::*;

/// Bytes of a 32 × 32 polygon stipple pattern: 32 rows (bottom first) of 4 bytes, the most
/// significant bit of each byte leftmost.
pub const STIPPLE_BYTES: usize = 128;

#[derive(Clone, Debug, PartialEq)]
pub struct MiscState {
    pub raster_pos: RasterPos,
    /// User clip planes in eye coordinates (glClipPlane transforms them when it is called).
    pub clip_planes: [DVec4; MAX_CLIP_PLANES],
    pub clip_enabled: [bool; MAX_CLIP_PLANES],
    pub line_stipple: bool,
    /// The repeat factor, already clamped to [1, 256].
    pub line_stipple_factor: i32,
    pub line_stipple_pattern: u16,
    pub polygon_stipple: bool,
    pub polygon_stipple_mask: [u8; STIPPLE_BYTES],
    /// Clear values of the colour-index, stencil and accumulation buffers (none exist).
    pub clear_index: f32,
    pub clear_stencil: i32,
    pub clear_accum: Vec4,
    /// glReadBuffer's buffer (a GLenum; every accepted one names the one colour buffer).
    pub read_buffer: u32,
    /// GL_MULTISAMPLE and glSampleCoverage's state (kept; there are no sample buffers).
    pub multisample: super::multisample::Multisample,
}

impl Default for MiscState {
    fn default() -> Self {
        MiscState {
            raster_pos: RasterPos::default(),
            clip_planes: [DVec4::ZERO; MAX_CLIP_PLANES],
            clip_enabled: [false; MAX_CLIP_PLANES],
            line_stipple: false,
            line_stipple_factor: 1,
            line_stipple_pattern: 0xffff,
            polygon_stipple: false,
            polygon_stipple_mask: [0xff; STIPPLE_BYTES],
            clear_index: 0.0,
            clear_stencil: 0,
            clear_accum: Vec4::ZERO,
            read_buffer: GL_FRONT,
            multisample: Default::default(),
        }
    }
}

impl MiscState {
    /// The line stipple lines are drawn with: None when disabled or all ones.
    pub fn active_line_stipple(&self) -> Option<super::LineStipple> {
        (self.line_stipple && self.line_stipple_pattern != 0xffff).then_some(super::LineStipple {
            factor: self.line_stipple_factor.clamp(1, 256) as u32,
            pattern: self.line_stipple_pattern,
        })
    }

    /// The polygon stipple filled polygons are drawn with: None when disabled or all ones.
    pub fn active_polygon_stipple(&self) -> Option<super::PolygonStipple> {
        let mask = &self.polygon_stipple_mask;
        (self.polygon_stipple && mask.iter().any(|&b| b != 0xff)).then(|| super::PolygonStipple {
            rows: std::array::from_fn(|r| {
                u32::from_be_bytes([
                    mask[4 * r],
                    mask[4 * r + 1],
                    mask[4 * r + 2],
                    mask[4 * r + 3],
                ])
            }),
        })
    }

    /// glGet* of this state; None for other pnames.
    pub fn get(&self, pname: u32) -> Option<GetValue> {
        if let Some(v) = self.raster_pos.get(pname) {
            return Some(v);
        }
        Some(match pname {
            GL_MAX_CLIP_PLANES => GetValue::int(MAX_CLIP_PLANES as i64),
            GL_LINE_STIPPLE_PATTERN => GetValue::int(self.line_stipple_pattern as i64),
            GL_LINE_STIPPLE_REPEAT => GetValue::int(self.line_stipple_factor as i64),
            GL_INDEX_CLEAR_VALUE => GetValue::float(self.clear_index as f64),
            GL_STENCIL_CLEAR_VALUE => GetValue::int(self.clear_stencil as i64),
            GL_ACCUM_CLEAR_VALUE => GetValue::normalized(&self.clear_accum.to_array()),
            GL_READ_BUFFER => GetValue::enumerant(self.read_buffer),
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_spec_initial_values() {
        let m = MiscState::default();
        assert_eq!(m.get(GL_LINE_STIPPLE_PATTERN), Some(GetValue::int(0xffff)));
        assert_eq!(m.get(GL_LINE_STIPPLE_REPEAT), Some(GetValue::int(1)));
        assert_eq!(m.get(GL_READ_BUFFER), Some(GetValue::enumerant(GL_FRONT)));
        assert_eq!(m.get(GL_MAX_CLIP_PLANES), Some(GetValue::int(6)));
        assert!(m.polygon_stipple_mask.iter().all(|&b| b == 0xff));
        assert_eq!(m.get(GL_DRAW_BUFFER), None);
    }

    /// The pattern's first byte is the bottom row's leftmost 8 pixels, most significant bit
    /// first; the window position repeats every 32 pixels; all ones or disabled is no stipple.
    #[test]
    fn polygon_stipple_reads_rows_bottom_first_msb_leftmost() {
        let mut m = MiscState::default();
        assert_eq!(m.active_polygon_stipple(), None);
        m.polygon_stipple = true;
        assert_eq!(m.active_polygon_stipple(), None);
        m.polygon_stipple_mask[0] = 0b1000_0001; // row 0: x = 0 and x = 7 of the first byte
        m.polygon_stipple_mask[4 * 31 + 3] = 0x7f; // row 31: x = 24 cleared, 25..31 set
        let p = m.active_polygon_stipple().expect("a pattern");
        for (x, y, kept) in [
            (0, 0, true),
            (1, 0, false),
            (7, 0, true),
            (8, 0, true),
            (32, 32, true),
            (33, -32, false),
            (24, 31, false),
            (25, 31, true),
            (-8, -1, false),
            (-7, -1, true),
        ] {
            assert_eq!(p.keeps(x, y), kept, "({x}, {y})");
        }
        m.polygon_stipple = false;
        assert_eq!(m.active_polygon_stipple(), None);
    }
}
