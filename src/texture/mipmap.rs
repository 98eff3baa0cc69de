//! Mipmap generation: the 2×2(×2) box filter GENERATE_MIPMAP (1.4) and the GLU mipmap
//! builders use. Odd sizes take the floor, as the level sizes of section 3.8.10 do; each
//! destination texel averages the source texels it covers (2, 4 or 8, fewer at a side of 1).

use super::image::TexImage;
use super::object::{TextureObject, MAX_LEVELS};

/// Halves an RGBA image of w×h×d (each side ⌊s/2⌋, at least 1). `dims` sides are halved.
pub fn box_halve(src: &[[f32; 4]], size: [usize; 3]) -> (Vec<[f32; 4]>, [usize; 3]) {
    let out_size = size.map(|s| (s / 2).max(1));
    let mut out = Vec::with_capacity(out_size.iter().product());
    for z in 0..out_size[2] {
        for y in 0..out_size[1] {
            for x in 0..out_size[0] {
                let mut sum = [0f32; 4];
                let mut n = 0.0;
                for dz in 0..if size[2] > 1 { 2 } else { 1 } {
                    for dy in 0..if size[1] > 1 { 2 } else { 1 } {
                        for dx in 0..if size[0] > 1 { 2 } else { 1 } {
                            let (sx, sy, sz) = (2 * x + dx, 2 * y + dy, 2 * z + dz);
                            if sx < size[0] && sy < size[1] && sz < size[2] {
                                let c = src[(sz * size[1] + sy) * size[0] + sx];
                                (0..4).for_each(|k| sum[k] += c[k]);
                                n += 1.0;
                            }
                        }
                    }
                }
                out.push(sum.map(|c| c / n));
            }
        }
    }
    (out, out_size)
}

/// Recomputes the levels above `base` of `face` from it, down to 1×1 (the border is not
/// filtered: generated levels have none).
pub fn generate(obj: &mut TextureObject, face: usize, base: usize) {
    let Some(img) = obj.image(face, base) else {
        return;
    };
    let dims = obj.target.dims();
    let b = img.border;
    let mut size = [img.width, img.height, img.depth];
    if size[..dims].contains(&0) {
        return;
    }
    let (format, kind) = (img.internal_format, img.base);
    // The inner texels as RGBA.
    let full = img.full_size();
    let mut rgba = Vec::with_capacity(size.iter().product());
    for z in 0..size[2] {
        for y in 0..size[1] {
            for x in 0..size[0] {
                let off = |k: usize, v: usize| if full[k] > size[k] { v + b } else { v };
                let t = img.texels()[(off(2, z) * full[1] + off(1, y)) * full[0] + off(0, x)];
                rgba.push(t.map(|c| c as f32 / 255.0));
            }
        }
    }
    let mut level = base;
    while size[..dims].iter().any(|&s| s > 1) && level + 1 < MAX_LEVELS {
        let (next, next_size) = box_halve(&rgba, size);
        level += 1;
        obj.set_image(
            face,
            level,
            Some(TexImage::from_rgba(next_size, dims, 0, format, kind, &next)),
        );
        rgba = next;
        size = next_size;
    }
}
