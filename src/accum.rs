//! The accumulation buffer (section 4.2.4): one RGBA value per pixel, kept as an f32 per
//! channel (24 bits of precision; softgl reports 16 accumulation bits per channel, as Mesa's
//! buffers have) and clamped to [−1, 1] after every operation, the range the spec gives
//! its values. The operations work on a rectangle of window pixels (the window, or the
//! scissor box) and on the colour buffer's 8-bit values.

use glam::Vec4;

use crate::framebuffer::ColorBuffer;
use crate::gl::*;
use crate::raster::fragment::{to_unorm8, PixelRect};

/// GL_ACCUM_{RED,GREEN,BLUE,ALPHA}_BITS of an accumulation buffer.
pub const ACCUM_BITS: i64 = 16;

/// glAccum's `op`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AccumOp {
    Accum,
    Load,
    Return,
    Mult,
    Add,
}

impl AccumOp {
    pub fn from_gl(v: u32) -> crate::error::GlResult<Self> {
        Ok(match v {
            GL_ACCUM => AccumOp::Accum,
            GL_LOAD => AccumOp::Load,
            GL_RETURN => AccumOp::Return,
            GL_MULT => AccumOp::Mult,
            GL_ADD => AccumOp::Add,
            _ => return Err(crate::error::GlError::bad_enum("glAccum op", v)),
        })
    }
}

pub use crate::framebuffer::AccumBuffer;

impl AccumBuffer {
    /// A buffer of zeros (the spec leaves its first contents undefined).
    pub fn new(width: usize, height: usize) -> Self {
        AccumBuffer {
            width,
            height,
            data: vec![Vec4::ZERO; width * height],
        }
    }

    /// The value at window pixel (x, y).
    pub fn get(&self, x: usize, y: usize) -> Vec4 {
        self.data[y * self.width + x]
    }

    /// The pixels of `rect` that are in the buffer, as (x, y, index).
    fn pixels(&self, rect: PixelRect) -> impl Iterator<Item = (usize, usize, usize)> {
        let (w, h) = (self.width as i32, self.height as i32);
        let (x0, x1) = (rect.x0.clamp(0, w) as usize, rect.x1.clamp(0, w) as usize);
        let (y0, y1) = (rect.y0.clamp(0, h) as usize, rect.y1.clamp(0, h) as usize);
        let width = self.width;
        (y0..y1).flat_map(move |y| (x0..x1).map(move |x| (x, y, y * width + x)))
    }

    /// glClear(GL_ACCUM_BUFFER_BIT) of `rect` with the clear value (already in [−1, 1]).
    pub fn clear(&mut self, rect: PixelRect, value: Vec4) {
        for (_, _, i) in self.pixels(rect).collect::<Vec<_>>() {
            self.data[i] = value;
        }
    }

    /// GL_ACCUM, GL_LOAD, GL_MULT and GL_ADD over `rect` (`color`: the buffer GL_ACCUM and
    /// GL_LOAD read; None reads nothing — no colour buffer, values unchanged).
    pub fn operate(
        &mut self,
        op: AccumOp,
        value: f32,
        rect: PixelRect,
        color: Option<&ColorBuffer>,
    ) {
        let pixels: Vec<_> = self.pixels(rect).collect();
        let read = |x: usize, y: usize| {
            color.map(|c| Vec4::from_array(c.get(x, y).map(|b| b as f32 / 255.0)))
        };
        for (x, y, i) in pixels {
            let a = self.data[i];
            let next = match op {
                AccumOp::Accum => read(x, y).map(|c| a + c * value),
                AccumOp::Load => read(x, y).map(|c| c * value),
                AccumOp::Mult => Some(a * value),
                AccumOp::Add => Some(a + Vec4::splat(value)),
                AccumOp::Return => None,
            };
            if let Some(v) = next {
                self.data[i] = clamp_signed(v);
            }
        }
    }

    /// GL_RETURN: value × the buffer, clamped to [0, 1], into the colour buffer's pixels of
    /// `rect`, the channels of `mask` only.
    pub fn return_to(&self, value: f32, rect: PixelRect, color: &mut ColorBuffer, mask: [bool; 4]) {
        for (x, y, i) in self.pixels(rect) {
            if x < color.width && y < color.height {
                color.put(x, y, to_unorm8(self.data[i] * value), mask);
            }
        }
    }
}

/// Clamped to [−1, 1]; NaN becomes 0.
fn clamp_signed(v: Vec4) -> Vec4 {
    Vec4::select(v.is_nan_mask(), Vec4::ZERO, v).clamp(Vec4::splat(-1.0), Vec4::ONE)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn whole(w: i32, h: i32) -> PixelRect {
        PixelRect {
            x0: 0,
            y0: 0,
            x1: w,
            y1: h,
        }
    }

    #[test]
    fn operations_follow_section_4_2_4_and_clamp() {
        let mut color = ColorBuffer::owned(2, 1);
        color.put(0, 0, [255, 51, 0, 255], [true; 4]);
        color.put(1, 0, [0, 0, 0, 0], [true; 4]);
        let mut a = AccumBuffer::new(2, 1);
        let r = whole(2, 1);
        a.operate(AccumOp::Load, 0.5, r, Some(&color));
        assert_eq!(a.get(0, 0), Vec4::new(0.5, 0.1, 0.0, 0.5));
        a.operate(AccumOp::Accum, 0.5, r, Some(&color));
        assert_eq!(a.get(0, 0), Vec4::new(1.0, 0.2, 0.0, 1.0));
        // GL_ACCUM beyond 1 stays at 1; GL_ADD below −1 stays at −1.
        a.operate(AccumOp::Accum, 2.0, r, Some(&color));
        assert_eq!(a.get(0, 0).x, 1.0);
        a.operate(AccumOp::Add, -3.0, r, None);
        assert_eq!(a.get(1, 0), Vec4::splat(-1.0));
        a.operate(AccumOp::Mult, -0.5, r, None);
        assert_eq!(a.get(1, 0), Vec4::splat(0.5));
        // GL_RETURN scales, clamps to [0, 1] and honours the mask.
        a.return_to(1.5, r, &mut color, [true, true, false, true]);
        assert_eq!(color.get(1, 0), [191, 191, 0, 191]);
        a.clear(
            PixelRect {
                x0: 1,
                y0: 0,
                x1: 5,
                y1: 1,
            },
            Vec4::splat(0.25),
        );
        assert_eq!(a.get(1, 0), Vec4::splat(0.25));
        assert_ne!(a.get(0, 0), Vec4::splat(0.25));
    }
}
