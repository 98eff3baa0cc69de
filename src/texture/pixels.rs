//! Client pixel data → RGBA groups (section 3.6.4 "Unpacking", Table 2.9's component
//! conversion, the packed 1.2 types of Tables 3.8–3.11), the input of glTexImage and
//! glTexSubImage. The boundary hands in a `&[u8]` of `UnpackLayout::total` bytes.

use crate::error::{GlError, GlResult};
use crate::gl::*;

/// The `format` argument of the pixel commands (colour formats; COLOR_INDEX and the depth /
/// stencil formats are not texture sources in softgl).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PixelFormat {
    Red,
    Green,
    Blue,
    Alpha,
    Rgb,
    Rgba,
    Bgr,
    Bgra,
    Luminance,
    LuminanceAlpha,
}

/// The `type` argument: Table 3.5 plus the packed types of 1.2.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PixelType {
    UnsignedByte,
    Byte,
    UnsignedShort,
    Short,
    UnsignedInt,
    Int,
    Float,
    Packed(Packed),
}

/// A packed type: its size and the bit fields of its components, first component first.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Packed {
    /// Bytes per pixel: 1, 2 or 4.
    pub size: usize,
    /// (shift, bits) of components 1..=n in the format's order.
    pub fields: &'static [(u32, u32)],
    /// Whether the type only goes with RGB (3_3_2 and 5_6_5) rather than RGBA/BGRA.
    pub three: bool,
}

impl PixelFormat {
    pub fn from_gl(v: u32) -> GlResult<Self> {
        use PixelFormat::*;
        Ok(match v {
            GL_RED => Red,
            GL_GREEN => Green,
            GL_BLUE => Blue,
            GL_ALPHA => Alpha,
            GL_RGB => Rgb,
            GL_RGBA => Rgba,
            GL_BGR => Bgr,
            GL_BGRA => Bgra,
            GL_LUMINANCE => Luminance,
            GL_LUMINANCE_ALPHA => LuminanceAlpha,
            GL_COLOR_INDEX | GL_STENCIL_INDEX | GL_DEPTH_COMPONENT => {
                return Err(GlError::invalid_enum(format!(
                    "pixel format {v:#06x} is not a colour format softgl textures from"
                )))
            }
            _ => return Err(GlError::bad_enum("pixel format", v)),
        })
    }

    pub fn components(self) -> usize {
        use PixelFormat::*;
        match self {
            Red | Green | Blue | Alpha | Luminance => 1,
            LuminanceAlpha => 2,
            Rgb | Bgr => 3,
            Rgba | Bgra => 4,
        }
    }

    /// Sections 3.6.4's "conversion to RGB" and "final expansion to RGBA": the group's
    /// elements (in [0, 1], format order) as R, G, B, A. Missing colour is 0, missing alpha 1.
    pub fn to_rgba(self, e: &[f32]) -> [f32; 4] {
        use PixelFormat::*;
        match self {
            Red => [e[0], 0.0, 0.0, 1.0],
            Green => [0.0, e[0], 0.0, 1.0],
            Blue => [0.0, 0.0, e[0], 1.0],
            Alpha => [0.0, 0.0, 0.0, e[0]],
            Rgb => [e[0], e[1], e[2], 1.0],
            Rgba => [e[0], e[1], e[2], e[3]],
            Bgr => [e[2], e[1], e[0], 1.0],
            Bgra => [e[2], e[1], e[0], e[3]],
            Luminance => [e[0], e[0], e[0], 1.0],
            LuminanceAlpha => [e[0], e[0], e[0], e[1]],
        }
    }

    /// The inverse for glGetTexImage (section 6.1.4): the components `format` names, from an
    /// RGBA texel whose L/I are in R (Table 6.1).
    pub fn from_rgba(self, c: [f32; 4], out: &mut [f32; 4]) -> usize {
        use PixelFormat::*;
        let v: &[f32] = match self {
            Red | Luminance => &[c[0]],
            Green => &[c[1]],
            Blue => &[c[2]],
            Alpha => &[c[3]],
            Rgb => &[c[0], c[1], c[2]],
            Rgba => &c,
            Bgr => &[c[2], c[1], c[0]],
            Bgra => &[c[2], c[1], c[0], c[3]],
            LuminanceAlpha => &[c[0], c[3]],
        };
        out[..v.len()].copy_from_slice(v);
        v.len()
    }
}

const P332: &[(u32, u32)] = &[(5, 3), (2, 3), (0, 2)];
const P233R: &[(u32, u32)] = &[(0, 3), (3, 3), (6, 2)];
const P565: &[(u32, u32)] = &[(11, 5), (5, 6), (0, 5)];
const P565R: &[(u32, u32)] = &[(0, 5), (5, 6), (11, 5)];
const P4444: &[(u32, u32)] = &[(12, 4), (8, 4), (4, 4), (0, 4)];
const P4444R: &[(u32, u32)] = &[(0, 4), (4, 4), (8, 4), (12, 4)];
const P5551: &[(u32, u32)] = &[(11, 5), (6, 5), (1, 5), (0, 1)];
const P1555R: &[(u32, u32)] = &[(0, 5), (5, 5), (10, 5), (15, 1)];
const P8888: &[(u32, u32)] = &[(24, 8), (16, 8), (8, 8), (0, 8)];
const P8888R: &[(u32, u32)] = &[(0, 8), (8, 8), (16, 8), (24, 8)];
const P1010102: &[(u32, u32)] = &[(22, 10), (12, 10), (2, 10), (0, 2)];
const P2101010R: &[(u32, u32)] = &[(0, 10), (10, 10), (20, 10), (30, 2)];

impl PixelType {
    pub fn from_gl(v: u32) -> GlResult<Self> {
        use PixelType::*;
        let packed = |size, fields, three| {
            Packed(self::Packed {
                size,
                fields,
                three,
            })
        };
        Ok(match v {
            GL_UNSIGNED_BYTE => UnsignedByte,
            GL_BYTE => Byte,
            GL_UNSIGNED_SHORT => UnsignedShort,
            GL_SHORT => Short,
            GL_UNSIGNED_INT => UnsignedInt,
            GL_INT => Int,
            GL_FLOAT => Float,
            GL_UNSIGNED_BYTE_3_3_2 => packed(1, P332, true),
            GL_UNSIGNED_BYTE_2_3_3_REV => packed(1, P233R, true),
            GL_UNSIGNED_SHORT_5_6_5 => packed(2, P565, true),
            GL_UNSIGNED_SHORT_5_6_5_REV => packed(2, P565R, true),
            GL_UNSIGNED_SHORT_4_4_4_4 => packed(2, P4444, false),
            GL_UNSIGNED_SHORT_4_4_4_4_REV => packed(2, P4444R, false),
            GL_UNSIGNED_SHORT_5_5_5_1 => packed(2, P5551, false),
            GL_UNSIGNED_SHORT_1_5_5_5_REV => packed(2, P1555R, false),
            GL_UNSIGNED_INT_8_8_8_8 => packed(4, P8888, false),
            GL_UNSIGNED_INT_8_8_8_8_REV => packed(4, P8888R, false),
            GL_UNSIGNED_INT_10_10_10_2 => packed(4, P1010102, false),
            GL_UNSIGNED_INT_2_10_10_10_REV => packed(4, P2101010R, false),
            GL_BITMAP => {
                return Err(GlError::invalid_enum(
                    "GL_BITMAP goes only with GL_COLOR_INDEX or GL_STENCIL_INDEX",
                ))
            }
            _ => return Err(GlError::bad_enum("pixel type", v)),
        })
    }

    /// Bytes of one element (of one whole pixel for a packed type).
    pub fn size(self) -> usize {
        match self {
            PixelType::UnsignedByte | PixelType::Byte => 1,
            PixelType::UnsignedShort | PixelType::Short => 2,
            PixelType::UnsignedInt | PixelType::Int | PixelType::Float => 4,
            PixelType::Packed(p) => p.size,
        }
    }
}

/// A format and type that go together (section 3.6.4: a packed type needs a format with as
/// many components as it has fields, else GL_INVALID_OPERATION).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelSource {
    pub format: PixelFormat,
    pub ty: PixelType,
}

impl PixelSource {
    pub fn new(format: PixelFormat, ty: PixelType) -> GlResult<Self> {
        if let PixelType::Packed(p) = ty {
            let ok = if p.three {
                format == PixelFormat::Rgb
            } else {
                matches!(format, PixelFormat::Rgba | PixelFormat::Bgra)
            };
            if !ok {
                return Err(GlError::invalid_operation(format!(
                    "a packed pixel type with {} components does not go with format {format:?}",
                    p.fields.len()
                )));
            }
        }
        Ok(PixelSource { format, ty })
    }

    /// Bytes of one pixel (group).
    pub fn pixel_size(self) -> usize {
        match self.ty {
            PixelType::Packed(p) => p.size,
            t => t.size() * self.format.components(),
        }
    }
}

/// The GL_UNPACK_* (or GL_PACK_*) storage modes of table 6.20 that apply to images.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelStorage {
    pub alignment: i32,
    pub row_length: i32,
    pub skip_rows: i32,
    pub skip_pixels: i32,
    pub image_height: i32,
    pub skip_images: i32,
    pub swap_bytes: bool,
    pub lsb_first: bool,
}

impl Default for PixelStorage {
    fn default() -> Self {
        PixelStorage {
            alignment: 4,
            row_length: 0,
            skip_rows: 0,
            skip_pixels: 0,
            image_height: 0,
            skip_images: 0,
            swap_bytes: false,
            lsb_first: false,
        }
    }
}

/// Where each pixel of a w×h×d image is in client memory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ImageLayout {
    pub pixel_size: usize,
    pub row_stride: usize,
    pub image_stride: usize,
    /// Offset of the first pixel (the skips).
    pub skip: usize,
    /// Bytes the client memory must hold (0 for an empty image).
    pub total: usize,
}

impl ImageLayout {
    /// Section 3.6.4: rows of l = ROW_LENGTH (or w) groups, padded to the alignment when the
    /// element size is smaller than it; images of IMAGE_HEIGHT (or h) rows (section 3.8.1).
    pub fn new(w: usize, h: usize, d: usize, src: PixelSource, st: &PixelStorage) -> Self {
        let s = src.ty.size();
        let pixel_size = src.pixel_size();
        let l = if st.row_length > 0 {
            st.row_length as usize
        } else {
            w
        };
        let a = st.alignment.clamp(1, 8) as usize;
        let row_stride = if s >= a {
            pixel_size * l
        } else {
            (pixel_size * l).div_ceil(a) * a
        };
        // IMAGE_HEIGHT and SKIP_IMAGES belong to three-dimensional images (section 3.8.1):
        // a 1D or 2D image (depth 1) ignores them — applied there, a SKIP_IMAGES left set
        // for a 3D upload sent glDrawPixels and gluBuild2DMipmaps reading far past the image
        // (found by the fuzzer). softgl's deviation: a 3D image of depth 1 ignores them too.
        let three_d = d > 1;
        let rows = if st.image_height > 0 && three_d {
            st.image_height as usize
        } else {
            h
        };
        let image_stride = row_stride * rows;
        let skip_images = if three_d {
            st.skip_images.max(0) as usize
        } else {
            0
        };
        let skip = skip_images * image_stride
            + st.skip_rows.max(0) as usize * row_stride
            + st.skip_pixels.max(0) as usize * pixel_size;
        let total = if w == 0 || h == 0 || d == 0 {
            0
        } else {
            skip + (d - 1) * image_stride + (h - 1) * row_stride + w * pixel_size
        };
        ImageLayout {
            pixel_size,
            row_stride,
            image_stride,
            skip,
            total,
        }
    }

    pub fn offset(&self, x: usize, y: usize, z: usize) -> usize {
        self.skip + z * self.image_stride + y * self.row_stride + x * self.pixel_size
    }
}

/// One element of `ty` at `b` (its bytes, swapped first when SWAP_BYTES is set), converted
/// by Table 2.9: unsigned c / (2^b − 1), signed (2c + 1) / (2^b − 1), float as is.
fn element(ty: PixelType, b: &[u8], swap: bool) -> f32 {
    element_f64(ty, b, swap) as f32
}

/// `element` in double precision (depth components: a 32-bit unsigned depth keeps its
/// resolution).
fn element_f64(ty: PixelType, b: &[u8], swap: bool) -> f64 {
    let c = raw_element(ty, b, swap);
    let signed = |bits: i32| (2.0 * c + 1.0) / (2f64.powi(bits) - 1.0);
    match ty {
        PixelType::UnsignedByte => c / 255.0,
        PixelType::Byte => signed(8),
        PixelType::UnsignedShort => c / 65535.0,
        PixelType::Short => signed(16),
        PixelType::UnsignedInt => c / u32::MAX as f64,
        PixelType::Int => signed(32),
        _ => c,
    }
}

/// One element of `ty` at `b` as the number it stores (swapped first when SWAP_BYTES is
/// set): the integer of an integer type, the float of GL_FLOAT.
fn raw_element(ty: PixelType, b: &[u8], swap: bool) -> f64 {
    let mut bytes = [0u8; 4];
    let n = ty.size();
    bytes[..n].copy_from_slice(&b[..n]);
    if swap {
        bytes[..n].reverse();
    }
    match ty {
        PixelType::UnsignedByte => bytes[0] as f64,
        PixelType::Byte => bytes[0] as i8 as f64,
        PixelType::UnsignedShort => u16::from_ne_bytes([bytes[0], bytes[1]]) as f64,
        PixelType::Short => i16::from_ne_bytes([bytes[0], bytes[1]]) as f64,
        PixelType::UnsignedInt => u32::from_ne_bytes(bytes) as f64,
        PixelType::Int => i32::from_ne_bytes(bytes) as f64,
        PixelType::Float => f32::from_ne_bytes(bytes) as f64,
        PixelType::Packed(_) => unreachable!("packed pixels are read whole"),
    }
}

/// One colour or stencil index of a non-packed type at byte `at` (section 3.6.4: integers
/// as they are, a float as its value, which the index arithmetic treats as fixed point).
pub fn read_index(data: &[u8], at: usize, ty: PixelType, swap: bool) -> f64 {
    raw_element(ty, &data[at..], swap)
}

/// One depth component (GL_DEPTH_COMPONENT) of a non-packed type at byte `at`, converted by
/// table 2.9 and not clamped (the pixel transfer's scale and bias come first).
pub fn read_depth(data: &[u8], at: usize, ty: PixelType, swap: bool) -> f64 {
    element_f64(ty, &data[at..], swap)
}

/// A packed pixel's value (host byte order, after SWAP_BYTES).
fn packed_value(p: Packed, b: &[u8], swap: bool) -> u32 {
    let mut bytes = [0u8; 4];
    bytes[..p.size].copy_from_slice(&b[..p.size]);
    if swap {
        bytes[..p.size].reverse();
    }
    match p.size {
        1 => bytes[0] as u32,
        2 => u16::from_ne_bytes([bytes[0], bytes[1]]) as u32,
        _ => u32::from_ne_bytes(bytes),
    }
}

/// The RGBA group (clamped to [0, 1], section 3.8.1's final conversion) of the pixel at
/// byte `at` of `data`. NaN floats become 0.
pub fn read_rgba(data: &[u8], at: usize, src: PixelSource, swap: bool) -> [f32; 4] {
    read_group(data, at, src, swap).map(|c| if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) })
}

/// The pixel at byte `at` of `data` as an RGBA group before any clamping (section 3.6.4's
/// conversion to float and expansion to RGBA): what the pixel transfer operations take.
pub fn read_group(data: &[u8], at: usize, src: PixelSource, swap: bool) -> [f32; 4] {
    let mut e = [0f32; 4];
    let n = src.format.components();
    match src.ty {
        PixelType::Packed(p) => {
            let v = packed_value(p, &data[at..], swap);
            for (k, &(shift, bits)) in p.fields.iter().enumerate() {
                let max = (1u32 << bits) - 1;
                e[k] = ((v >> shift) & max) as f32 / max as f32;
            }
        }
        ty => {
            let s = ty.size();
            for (k, e) in e.iter_mut().enumerate().take(n) {
                *e = element(ty, &data[at + k * s..], swap);
            }
        }
    }
    src.format.to_rgba(&e)
}

/// Unpacks a w×h×d image into RGBA groups, row by row from the first (section 3.6.4).
/// `data` must hold `layout.total` bytes (the boundary checks this).
pub fn unpack_image(
    data: &[u8],
    w: usize,
    h: usize,
    d: usize,
    src: PixelSource,
    st: &PixelStorage,
) -> GlResult<Vec<[f32; 4]>> {
    let layout = ImageLayout::new(w, h, d, src, st);
    if data.len() < layout.total {
        return Err(GlError::invalid_operation(format!(
            "the image needs {} bytes of client memory, {} were given",
            layout.total,
            data.len()
        )));
    }
    let mut out = Vec::with_capacity(w * h * d);
    for z in 0..d {
        for y in 0..h {
            for x in 0..w {
                out.push(read_rgba(data, layout.offset(x, y, z), src, st.swap_bytes));
            }
        }
    }
    Ok(out)
}

/// Writes one element of type `ty` (a [0, 1] component) at `out` — the packing of
/// glGetTexImage (section 4.3.2's conversion: round(c · (2^b − 1)) for unsigned types,
/// round((c · (2^b − 1) − 1) / 2) for signed ones).
fn write_element(ty: PixelType, c: f32, out: &mut [u8], swap: bool) {
    let c = c.clamp(0.0, 1.0) as f64;
    let signed = |bits: i32| ((c * (2f64.powi(bits) - 1.0) - 1.0) / 2.0).round();
    let mut bytes = [0u8; 4];
    let n = ty.size();
    match ty {
        PixelType::UnsignedByte => bytes[0] = (c * 255.0).round() as u8,
        PixelType::Byte => bytes[0] = signed(8) as i8 as u8,
        PixelType::UnsignedShort => {
            bytes[..2].copy_from_slice(&((c * 65535.0).round() as u16).to_ne_bytes())
        }
        PixelType::Short => bytes[..2].copy_from_slice(&(signed(16) as i16).to_ne_bytes()),
        PixelType::UnsignedInt => {
            bytes.copy_from_slice(&((c * u32::MAX as f64).round() as u32).to_ne_bytes())
        }
        PixelType::Int => bytes.copy_from_slice(&(signed(32) as i32).to_ne_bytes()),
        PixelType::Float => bytes.copy_from_slice(&(c as f32).to_ne_bytes()),
        PixelType::Packed(_) => unreachable!("packed pixels are written whole"),
    }
    if swap {
        bytes[..n].reverse();
    }
    out[..n].copy_from_slice(&bytes[..n]);
}

/// Packs one RGBA texel as `src` describes into `out` (at least `src.pixel_size()` bytes).
pub fn write_rgba(c: [f32; 4], out: &mut [u8], src: PixelSource, swap: bool) {
    let mut e = [0f32; 4];
    let n = src.format.from_rgba(c, &mut e);
    match src.ty {
        PixelType::Packed(p) => {
            let mut v = 0u32;
            for (k, &(shift, bits)) in p.fields.iter().enumerate() {
                let max = (1u32 << bits) - 1;
                v |= ((e[k].clamp(0.0, 1.0) * max as f32).round() as u32 & max) << shift;
            }
            let mut bytes = [0u8; 4];
            match p.size {
                1 => bytes[0] = v as u8,
                2 => bytes[..2].copy_from_slice(&(v as u16).to_ne_bytes()),
                _ => bytes = v.to_ne_bytes(),
            }
            if swap {
                bytes[..p.size].reverse();
            }
            out[..p.size].copy_from_slice(&bytes[..p.size]);
        }
        ty => {
            let s = ty.size();
            for (k, &v) in e[..n].iter().enumerate() {
                write_element(ty, v, &mut out[k * s..], swap);
            }
        }
    }
}

#[cfg(test)]
mod conversion_tests {
    use super::*;

    /// Reading 8- and 16-bit unsigned components through the f64 conversion gives the very
    /// f32 a single-precision division gives (no double rounding on any value).
    #[test]
    fn unsigned_components_round_once() {
        for v in 0..=255u8 {
            assert_eq!(
                element(PixelType::UnsignedByte, &[v], false),
                v as f32 / 255.0
            );
        }
        for v in 0..=u16::MAX {
            let b = v.to_ne_bytes();
            assert_eq!(
                element(PixelType::UnsignedShort, &b, false),
                v as f32 / 65535.0
            );
        }
    }
}
