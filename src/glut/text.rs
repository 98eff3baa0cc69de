//! GLUT text as GL calls, with freeglut's metrics: glutBitmapCharacter/String draw glyphs
//! with glBitmap at the raster position (which advances), glutStrokeCharacter/String draw
//! line strips and glTranslatef past each glyph. The calls go out through the GL entry
//! points (`crate::ffi::glut_text`), so display lists record them as they would freeglut's.

use super::fonts::{BitmapFont, StrokeFont, STROKE_HEIGHT};

/// One GL call of a piece of text.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TextCall {
    /// glBitmap(width, height, xorig, yorig, xmove, ymove, rows) with the rows packed
    /// (⌈width / 8⌉ bytes each, bottom first, most significant bit leftmost); no rows: the
    /// raster position only moves.
    Bitmap {
        width: i32,
        height: i32,
        orig: (f32, f32),
        advance: (f32, f32),
        rows: Option<&'static [u8]>,
    },
    /// glBegin(GL_LINE_STRIP), glVertex2f of each point, glEnd.
    LineStrip(&'static [(f32, f32)]),
    /// glTranslatef(x, y, 0).
    Translate(f32, f32),
}

/// glutBitmapCharacter: the glyph's glBitmap (nothing for a code the font lacks).
pub fn bitmap_character(font: &BitmapFont, code: i32) -> Option<TextCall> {
    let g = font.glyph(code)?;
    Some(TextCall::Bitmap {
        width: g.width as i32,
        height: g.height as i32,
        orig: (g.xorig as f32, g.yorig as f32),
        advance: (g.advance as f32, 0.0),
        rows: Some(font.rows(g)),
    })
}

/// glutBitmapString: the characters in turn; a newline moves the raster position back to
/// where the line started and down by the font's height.
pub fn bitmap_string(font: &BitmapFont, text: &[u8]) -> Vec<TextCall> {
    let mut calls = Vec::with_capacity(text.len());
    let mut line = 0i32;
    for &c in text {
        if c == b'\n' {
            calls.push(TextCall::Bitmap {
                width: 0,
                height: 0,
                orig: (0.0, 0.0),
                advance: (-line as f32, -font.height as f32),
                rows: None,
            });
            line = 0;
        } else if let Some(call) = bitmap_character(font, c as i32) {
            line += font.glyph(c as i32).map_or(0, |g| g.advance as i32);
            calls.push(call);
        }
    }
    calls
}

/// glutBitmapWidth: the glyph's advance in pixels (0 for codes outside 0..=255).
pub fn bitmap_width(font: &BitmapFont, code: i32) -> i32 {
    font.glyph(code).map_or(0, |g| g.advance as i32)
}

/// glutBitmapLength: the width of the longest line, in pixels.
pub fn bitmap_length(font: &BitmapFont, text: &[u8]) -> i32 {
    longest_line(text, |c| bitmap_width(font, c as i32) as f32) as i32
}

/// glutStrokeCharacter: the glyph's strips, then the move past it.
pub fn stroke_character(font: &StrokeFont, code: i32) -> Vec<TextCall> {
    let Some(g) = font.glyph(code) else {
        return Vec::new();
    };
    let mut calls: Vec<TextCall> = font.strips(g).map(TextCall::LineStrip).collect();
    calls.push(TextCall::Translate(g.advance, 0.0));
    calls
}

/// glutStrokeString: the characters in turn; a newline translates back to where the line
/// started and down by glutStrokeHeight.
pub fn stroke_string(font: &StrokeFont, text: &[u8]) -> Vec<TextCall> {
    let mut calls = Vec::new();
    let mut line = 0.0f32;
    for &c in text {
        if c == b'\n' {
            calls.push(TextCall::Translate(-line, -STROKE_HEIGHT));
            line = 0.0;
        } else {
            line += stroke_width(font, c as i32);
            calls.extend(stroke_character(font, c as i32));
        }
    }
    calls
}

/// glutStrokeWidthf: the glyph's advance in font units (0 for codes the font lacks).
pub fn stroke_width(font: &StrokeFont, code: i32) -> f32 {
    font.glyph(code).map_or(0.0, |g| g.advance)
}

/// glutStrokeWidth: the advance rounded to the nearest unit (freeglut 3.4 reports 105 for
/// 104.762).
pub fn stroke_width_rounded(font: &StrokeFont, code: i32) -> i32 {
    (stroke_width(font, code) + 0.5) as i32
}

/// glutStrokeLengthf: the width of the longest line, in font units.
pub fn stroke_length(font: &StrokeFont, text: &[u8]) -> f32 {
    longest_line(text, |c| stroke_width(font, c as i32))
}

/// glutStrokeLength: glutStrokeLengthf rounded to the nearest unit.
pub fn stroke_length_rounded(font: &StrokeFont, text: &[u8]) -> i32 {
    (stroke_length(font, text) + 0.5) as i32
}

/// The largest sum of `width` over the characters of one line of `text`.
fn longest_line(text: &[u8], width: impl Fn(u8) -> f32) -> f32 {
    text.split(|&c| c == b'\n')
        .map(|line| line.iter().map(|&c| width(c)).sum::<f32>())
        .fold(0.0, f32::max)
}
