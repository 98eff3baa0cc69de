//! GLUT's fonts: the bitmap fonts (X11 misc-fixed and Adobe 75 dpi glyphs) and the stroke
//! fonts (Hershey's Roman simplex), with freeglut's metrics. The glyph tables are generated
//! by `scripts/make_glut_fonts.py` (provenance in their headers); `crate::glut::text` lays
//! strings out with them.

// Generated tables, kept as the script writes them.
#[rustfmt::skip]
mod bitmap_data;
#[rustfmt::skip]
mod stroke_data;

/// One glyph of a bitmap font: what glBitmap draws it with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BitmapGlyph {
    pub width: u8,
    pub height: u8,
    /// glBitmap's xorig (minus the left bearing) and yorig (the rows below the baseline).
    pub xorig: i8,
    pub yorig: i8,
    /// The raster position's advance (glBitmap's xmove).
    pub advance: u8,
    /// Where the glyph's rows start in the font's `bits`: `height` rows of ⌈width / 8⌉
    /// bytes, bottom row first, most significant bit leftmost.
    pub bits: u32,
}

/// A bitmap font: glyphs for codes 0..=255 and glutBitmapHeight.
#[derive(Debug)]
pub struct BitmapFont {
    pub height: i32,
    pub glyphs: &'static [BitmapGlyph],
    pub bits: &'static [u8],
}

impl BitmapFont {
    /// The glyph of a character code (codes outside 0..=255 have none, as in freeglut).
    pub fn glyph(&self, code: i32) -> Option<&BitmapGlyph> {
        usize::try_from(code).ok().and_then(|c| self.glyphs.get(c))
    }

    /// The glyph's rows (see `BitmapGlyph::bits`).
    pub fn rows(&self, g: &BitmapGlyph) -> &'static [u8] {
        let start = g.bits as usize;
        let len = (g.width as usize).div_ceil(8) * g.height as usize;
        &self.bits[start..start + len]
    }
}

/// One glyph of a stroke font: its line strips and advance, in font units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StrokeGlyph {
    pub advance: f32,
    /// The glyph's strips are `strokes[strokes..strokes + count]` of the font.
    pub strokes: u16,
    pub count: u16,
}

/// A stroke font: glyphs for codes 0..=127; each stroke is (first point, point count).
#[derive(Debug)]
pub struct StrokeFont {
    pub glyphs: &'static [StrokeGlyph],
    pub strokes: &'static [(u16, u16)],
    pub points: &'static [(f32, f32)],
}

/// glutStrokeHeight of both stroke fonts, as freeglut 3.4 reports it (measured): the
/// capitals' 100 units plus ascender room to 119.05 and descenders to −33.33.
pub const STROKE_HEIGHT: f32 = 152.381;

impl StrokeFont {
    pub fn glyph(&self, code: i32) -> Option<&StrokeGlyph> {
        usize::try_from(code).ok().and_then(|c| self.glyphs.get(c))
    }

    /// The glyph's line strips, each a slice of (x, y) points.
    pub fn strips(&self, g: &StrokeGlyph) -> impl Iterator<Item = &'static [(f32, f32)]> {
        let points = self.points;
        let first = g.strokes as usize;
        self.strokes[first..first + g.count as usize]
            .iter()
            .map(move |&(p, n)| &points[p as usize..p as usize + n as usize])
    }
}

/// GLUT's fonts, by what their handles name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Font {
    Bitmap(&'static BitmapFont),
    Stroke(&'static StrokeFont),
}

pub use bitmap_data::{
    FIXED_8_BY_13, FIXED_9_BY_15, HELVETICA_10, HELVETICA_12, HELVETICA_18, TIMES_ROMAN_10,
    TIMES_ROMAN_24,
};
pub use stroke_data::{MONO_ROMAN, ROMAN};

impl PartialEq for BitmapFont {
    fn eq(&self, other: &Self) -> bool {
        std::ptr::eq(self, other)
    }
}
impl Eq for BitmapFont {}

impl PartialEq for StrokeFont {
    fn eq(&self, other: &Self) -> bool {
        std::ptr::eq(self, other)
    }
}
impl Eq for StrokeFont {}

#[cfg(test)]
mod tests;
