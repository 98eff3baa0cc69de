//! One texture image (a mipmap level, or a cube face's level): its texels at 8 bits per
//! component in the (R, G, B, A) layout the environment reads (`BaseFormat::texel_from_rgba`),
//! border included.

use std::sync::OnceLock;

use glam::Vec4;

use super::format::BaseFormat;

/// A texel as stored: R, G, B, A bytes after Table 3.15's mapping.
pub type Texel = [u8; 4];

#[derive(Clone, Debug, PartialEq)]
pub struct TexImage {
    /// Sizes without the border (ws, hs, ds of section 3.8.8); 0 for an empty image (which
    /// makes its texture incomplete).
    pub width: usize,
    pub height: usize,
    pub depth: usize,
    /// 0 or 1.
    pub border: usize,
    /// The internalformat argument as given (GL_TEXTURE_INTERNAL_FORMAT).
    pub internal_format: i32,
    pub base: BaseFormat,
    /// (width + 2b) × (height + 2b) × (depth + 2b) texels (only the dimensions the target
    /// has carry a border), row by row from the bottom, the border's first.
    texels: Vec<Texel>,
    /// Stored sizes with the border.
    full: [usize; 3],
    /// The texels as the samplers read them, made on first use.
    unorm: UnormTexels,
}

/// Images of at most this many texels (256², 1 MiB of floats) keep their texels as floats
/// too: a filter then loads each texel whole instead of widening and dividing its bytes.
/// Larger ones would cost four times their memory, and are read from their bytes.
const UNORM_LIMIT: usize = 1 << 16;

/// Every texel of an image as four floats, each byte b as b / 255 correctly rounded (the
/// value `sampler::unorm` gives): the same numbers, read in one load. Made once per image on
/// first use (by whichever thread samples first) and dropped when the texels change; a
/// clone starts without it and images compare equal whatever either holds.
#[derive(Default)]
struct UnormTexels(OnceLock<Box<[Vec4]>>);

impl Clone for UnormTexels {
    fn clone(&self) -> Self {
        UnormTexels::default()
    }
}

impl PartialEq for UnormTexels {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl std::fmt::Debug for UnormTexels {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(if self.0.get().is_some() {
            "made"
        } else {
            "not made"
        })
    }
}

/// Rounds a [0, 1] component to its byte.
#[inline]
pub fn to_byte(c: f32) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0 + 0.5) as u8
}

/// What glGetTexLevelParameter reports of a level (also kept for proxy targets, which have
/// no texels).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LevelInfo {
    /// Sizes with the border (GL_TEXTURE_WIDTH/HEIGHT/DEPTH).
    pub full: [usize; 3],
    pub border: usize,
    pub internal_format: i32,
    pub base: BaseFormat,
}

impl TexImage {
    pub fn info(&self) -> LevelInfo {
        LevelInfo {
            full: self.full,
            border: self.border,
            internal_format: self.internal_format,
            base: self.base,
        }
    }

    /// An image from RGBA groups in [0, 1], `full` = sizes including the border of the
    /// dimensions that have one (`dims` of them: 1, 2 or 3).
    pub fn from_rgba(
        full: [usize; 3],
        dims: usize,
        border: usize,
        internal_format: i32,
        base: BaseFormat,
        rgba: &[[f32; 4]],
    ) -> TexImage {
        let n = full[0] * full[1] * full[2];
        let texels = (0..n)
            .map(|i| {
                let c = rgba.get(i).copied().unwrap_or([0.0, 0.0, 0.0, 1.0]);
                base.texel_from_rgba(c.map(to_byte), 0, 255)
            })
            .collect();
        let inner = |k: usize| {
            if k < dims {
                full[k].saturating_sub(2 * border)
            } else {
                1
            }
        };
        TexImage {
            width: inner(0),
            height: inner(1),
            depth: inner(2),
            border,
            internal_format,
            base,
            texels,
            full,
            unorm: UnormTexels::default(),
        }
    }

    pub fn full_size(&self) -> [usize; 3] {
        self.full
    }

    /// The texel at (i, j, k) of section 3.8.8's indexing, where −b … ws + b − 1 are valid
    /// (the border is at −1 and ws). Out-of-range indices are clamped: callers index only
    /// inside, this keeps a bug from reading outside the allocation.
    #[inline]
    pub fn texel(&self, i: i64, j: i64, k: i64) -> Texel {
        let [fw, fh, fd] = self.full;
        if self.texels.is_empty() {
            return [0, 0, 0, 255];
        }
        let b = self.border as i64;
        let ix = (i + if fw > self.width { b } else { 0 }).clamp(0, fw as i64 - 1) as usize;
        let jy = (j + if fh > self.height { b } else { 0 }).clamp(0, fh as i64 - 1) as usize;
        let kz = (k + if fd > self.depth { b } else { 0 }).clamp(0, fd as i64 - 1) as usize;
        self.texels[(kz * fh + jy) * fw + ix]
    }

    /// Replaces the texels of a sub-region given in stored coordinates (border at 0).
    pub fn write_region(&mut self, origin: [usize; 3], size: [usize; 3], rgba: &[[f32; 4]]) {
        let [fw, fh, _] = self.full;
        self.unorm = UnormTexels::default();
        let mut n = 0;
        for z in 0..size[2] {
            for y in 0..size[1] {
                for x in 0..size[0] {
                    let at = ((origin[2] + z) * fh + origin[1] + y) * fw + origin[0] + x;
                    if let (Some(t), Some(c)) = (self.texels.get_mut(at), rgba.get(n)) {
                        *t = self.base.texel_from_rgba(c.map(to_byte), 0, 255);
                    }
                    n += 1;
                }
            }
        }
    }

    /// Every stored texel as RGBA in [0, 1], border included (glGetTexImage reads them).
    pub fn texels(&self) -> &[Texel] {
        &self.texels
    }

    /// `texels` as the floats b / 255 of their bytes (see `UnormTexels`), for images small
    /// enough to keep them; None for larger ones.
    #[inline]
    pub fn unorm_texels(&self) -> Option<&[Vec4]> {
        if self.texels.len() > UNORM_LIMIT {
            return None;
        }
        let made = self.unorm.0.get_or_init(|| {
            let unorm = |b: u8| f32::from(b) / 255.0;
            self.texels
                .iter()
                .map(|t| Vec4::from_array(t.map(unorm)))
                .collect()
        });
        Some(made)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The float texels are each byte divided by 255 (what `sampler::unorm` reads), made
    /// anew after `write_region` changes the bytes; images past the limit keep none.
    #[test]
    fn float_texels_follow_the_bytes() {
        let rgba: Vec<[f32; 4]> = (0..256)
            .map(|k| [k, 255 - k, k / 2, 7].map(|c| c as f32 / 255.0))
            .collect();
        let mut img = TexImage::from_rgba([16, 16, 1], 2, 0, 0x1908, BaseFormat::Rgba, &rgba);
        let floats = |img: &TexImage| img.unorm_texels().unwrap().to_vec();
        let bytes = |img: &TexImage| img.texels().to_vec();
        let divided = |t: &[Texel]| -> Vec<Vec4> {
            t.iter()
                .map(|t| Vec4::from_array(t.map(|b| b as f32 / 255.0)))
                .collect()
        };
        assert_eq!(floats(&img), divided(&bytes(&img)));
        assert_eq!(floats(&img)[200].x.to_bits(), (200.0f32 / 255.0).to_bits());
        img.write_region([3, 4, 0], [2, 1, 1], &[[1.0, 0.0, 0.5, 1.0]; 2]);
        assert_eq!(img.texels()[4 * 16 + 3], [255, 0, 128, 255]);
        assert_eq!(floats(&img), divided(&bytes(&img)));
        let copy = img.clone();
        assert_eq!(copy, img);
        assert_eq!(floats(&copy), floats(&img));
        let big = TexImage::from_rgba([257, 256, 1], 2, 0, 0x1908, BaseFormat::Rgba, &[]);
        assert!(big.unorm_texels().is_none());
    }
}
