//! Fragments gathered across a primitive's rows into fours: `SpanTarget::fill_span`'s span
//! tails (the n mod 4 fragments after a span's runs of four), whose colours cost most one
//! at a time (a textured fragment's sample), held back until four are waiting — from this
//! row or the next — and shaded together (`SpanColors::colors_at`).
//!
//! Why this is the same image: a primitive covers each pixel at most once, so the colour
//! written to a held-back pixel, and the stored pixel a blend reads there, are what they
//! would have been when the fragment was reached (its depth test and depth write are done
//! then, as always). Everything is written before the primitive's rasterizer returns
//! (`SpanTarget::finish`), and the four lanes give each fragment the colour `color` gives
//! it, bit for bit (the colours' own tests check that).

use glam::Vec4;

use super::fragment::{pack_in_order, BlendOp, SpanColors};

/// Up to four fragments waiting for their colours: where they are written (pixel indices
/// into the band's colour rows) and where they are shaded (columns and rows from the
/// primitive's anchor).
#[derive(Clone, Copy, Default)]
pub struct Gathered {
    at: [usize; 4],
    xs: [f32; 4],
    ys: [f32; 4],
    n: usize,
}

impl Gathered {
    /// Whether no fragment is waiting.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// The fragment `colors` is at, to be written at `pixels[at]`: held back, and the four
    /// written once it completes them.
    #[inline(always)]
    pub fn add<B: BlendOp>(
        &mut self,
        pixels: &mut [[u8; 4]],
        at: usize,
        colors: &impl SpanColors,
        blend: B,
    ) {
        let n = self.n;
        let (x, y) = colors.spot();
        (self.at[n], self.xs[n], self.ys[n]) = (at, x, y);
        self.n = n + 1;
        if self.n == 4 {
            self.write(pixels, colors, blend);
        }
    }

    /// The waiting fragments shaded (in four lanes, the unused ones repeating the first)
    /// and written as `fill_span` writes a fragment that passed its tests.
    #[inline(never)]
    pub fn write<B: BlendOp>(
        &mut self,
        pixels: &mut [[u8; 4]],
        colors: &impl SpanColors,
        blend: B,
    ) {
        let n = self.n;
        if n == 0 {
            return;
        }
        for k in n..4 {
            (self.xs[k], self.ys[k]) = (self.xs[0], self.ys[0]);
        }
        let shaded = colors.colors_at(self.xs, self.ys, n);
        for (&at, c) in self.at[..n].iter().zip(shaded) {
            let px = &mut pixels[at];
            *px = if B::BLENDS {
                blend.blend_pixel(c.clamp(Vec4::ZERO, Vec4::ONE), *px)
            } else {
                pack_in_order(c).to_le_bytes()
            };
        }
        self.n = 0;
    }
}
