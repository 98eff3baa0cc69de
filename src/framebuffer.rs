//! The framebuffer: an RGBA8-family colour buffer (the caller's memory for OSMesa, or our own),
//! a depth buffer and a stencil buffer. Coordinates are GL window coordinates: (0, 0) is the lower-left pixel.

/// Colour buffer layouts OSMesa offers (bytes in memory order).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PixelFormat {
    Rgba,
    Bgra,
    Argb,
    Rgb,
    Bgr,
}

impl PixelFormat {
    pub fn bytes_per_pixel(self) -> usize {
        match self {
            PixelFormat::Rgba | PixelFormat::Bgra | PixelFormat::Argb => 4,
            PixelFormat::Rgb | PixelFormat::Bgr => 3,
        }
    }

    /// Byte offset of R, G, B and A inside one pixel (A: None for 3-byte formats).
    fn channel_offsets(self) -> ([usize; 3], Option<usize>) {
        match self {
            PixelFormat::Rgba => ([0, 1, 2], Some(3)),
            PixelFormat::Bgra => ([2, 1, 0], Some(3)),
            PixelFormat::Argb => ([1, 2, 3], Some(0)),
            PixelFormat::Rgb => ([0, 1, 2], None),
            PixelFormat::Bgr => ([2, 1, 0], None),
        }
    }
}

/// Where the colour bytes live. `External` is the application's buffer handed to
/// OSMesaMakeCurrent; the C boundary turned it into a slice, and the application promises
/// (as with Mesa) that it outlives its binding.
pub enum ColorStorage {
    Owned(Vec<u8>),
    External(&'static mut [u8]),
}

impl ColorStorage {
    fn bytes(&self) -> &[u8] {
        match self {
            ColorStorage::Owned(v) => v,
            ColorStorage::External(s) => s,
        }
    }
    fn bytes_mut(&mut self) -> &mut [u8] {
        match self {
            ColorStorage::Owned(v) => v,
            ColorStorage::External(s) => s,
        }
    }
}

pub struct ColorBuffer {
    storage: ColorStorage,
    pub width: usize,
    pub height: usize,
    pub format: PixelFormat,
    /// Pixels per row in memory (OSMESA_ROW_LENGTH; ≥ width).
    pub row_length: usize,
    /// OSMESA_Y_UP: row 0 in memory is the bottom row (GL's convention) when true.
    pub y_up: bool,
    rgb: [usize; 3],
    alpha: Option<usize>,
}

impl ColorBuffer {
    /// `storage` must hold at least `row_length * height * bytes_per_pixel` bytes
    /// (checked: returns None otherwise).
    pub fn new(
        storage: ColorStorage,
        width: usize,
        height: usize,
        format: PixelFormat,
        row_length: usize,
        y_up: bool,
    ) -> Option<Self> {
        let row_length = row_length.max(width);
        let need = row_length
            .checked_mul(height)?
            .checked_mul(format.bytes_per_pixel())?;
        if storage.bytes().len() < need {
            return None;
        }
        let (rgb, alpha) = format.channel_offsets();
        Some(ColorBuffer {
            storage,
            width,
            height,
            format,
            row_length,
            y_up,
            rgb,
            alpha,
        })
    }

    pub fn owned(width: usize, height: usize) -> Self {
        let storage = ColorStorage::Owned(vec![0; width * height * 4]);
        Self::new(storage, width, height, PixelFormat::Rgba, width, true).expect("sized to fit")
    }

    #[inline]
    fn offset(&self, x: usize, y: usize) -> usize {
        let row = if self.y_up { y } else { self.height - 1 - y };
        (row * self.row_length + x) * self.format.bytes_per_pixel()
    }

    /// The pixel at window (x, y) as RGBA; 3-byte formats read alpha as 255.
    #[inline]
    pub fn get(&self, x: usize, y: usize) -> [u8; 4] {
        let o = self.offset(x, y);
        let b = self.storage.bytes();
        let a = self.alpha.map_or(255, |i| b[o + i]);
        [
            b[o + self.rgb[0]],
            b[o + self.rgb[1]],
            b[o + self.rgb[2]],
            a,
        ]
    }

    /// Writes the channels enabled in `mask` (glColorMask order R, G, B, A).
    #[inline]
    pub fn put(&mut self, x: usize, y: usize, rgba: [u8; 4], mask: [bool; 4]) {
        let o = self.offset(x, y);
        let (rgb, alpha) = (self.rgb, self.alpha);
        let b = self.storage.bytes_mut();
        for c in 0..3 {
            if mask[c] {
                b[o + rgb[c]] = rgba[c];
            }
        }
        if let (Some(i), true) = (alpha, mask[3]) {
            b[o + i] = rgba[3];
        }
    }

    /// Raw bytes, as laid out in memory (for OSMesaGetColorBuffer).
    pub fn bytes(&self) -> &[u8] {
        self.storage.bytes()
    }
}

/// Depth values as unsigned integers of `bits` bits (16, 24 or 32), one u32 per pixel.
pub struct DepthBuffer {
    pub bits: u32,
    pub width: usize,
    pub height: usize,
    pub data: Vec<u32>,
}

impl DepthBuffer {
    pub fn new(bits: u32, width: usize, height: usize) -> Self {
        DepthBuffer {
            bits,
            width,
            height,
            data: vec![Self::max_for(bits); width * height],
        }
    }

    pub fn max_for(bits: u32) -> u32 {
        if bits >= 32 {
            u32::MAX
        } else {
            (1u32 << bits) - 1
        }
    }

    pub fn max(&self) -> u32 {
        Self::max_for(self.bits)
    }

    /// A window depth in [0, 1] as a stored value (round to nearest, as unorm conversion).
    #[inline]
    pub fn quantize(&self, z: f64) -> u32 {
        quantize_depth(z, self.max())
    }

    #[inline]
    pub fn index(&self, x: usize, y: usize) -> usize {
        y * self.width + x
    }
}

/// A window depth as a stored value of a buffer whose largest value is `max`: clamped to
/// [0, 1] and rounded to nearest (unsigned normalized conversion; NaN → 0).
///
/// That is `(z.clamp(0.0, 1.0) * max + 0.5) as u32`, with the clamp done on the integer
/// instead (cheaper per fragment: the cast saturates anyway): for z in [0, 1] the same
/// operations; below 0 (or NaN) the scaled value is under ½ and truncates to 0; above 1 it
/// is at least max + ½ (rounding is monotonic) and truncates, or saturates, to max or more.
#[inline(always)]
pub fn quantize_depth(z: f64, max: u32) -> u32 {
    ((z * max as f64 + 0.5) as u32).min(max)
}

/// Stencil values of `bits` bits (1–8), one byte per pixel, rows bottom first.
pub struct StencilBuffer {
    pub bits: u32,
    pub width: usize,
    pub height: usize,
    pub data: Vec<u8>,
}

impl StencilBuffer {
    /// A buffer of `bits` bits, cleared to 0.
    pub fn new(bits: u32, width: usize, height: usize) -> Self {
        StencilBuffer {
            bits: bits.clamp(1, 8),
            width,
            height,
            data: vec![0; width * height],
        }
    }

    #[inline]
    pub fn index(&self, x: usize, y: usize) -> usize {
        y * self.width + x
    }
}

/// The drawable: what OSMesaMakeCurrent binds. Empty until a buffer is bound.
#[derive(Default)]
pub struct Framebuffer {
    pub color: Option<ColorBuffer>,
    pub depth: Option<DepthBuffer>,
    pub stencil: Option<StencilBuffer>,
    /// The accumulation buffer, made by each bind of a new size when the context was
    /// created with one (`accum_wanted`: OSMesaCreateContextExt's accum bits, GLUT_ACCUM).
    pub accum: Option<AccumBuffer>,
    pub accum_wanted: bool,
}

impl Framebuffer {
    pub fn width(&self) -> usize {
        self.color.as_ref().map_or(0, |c| c.width)
    }
    pub fn height(&self) -> usize {
        self.color.as_ref().map_or(0, |c| c.height)
    }

    /// The colour buffer as tightly packed RGB8 rows, top row first (for PNG/PPM output).
    pub fn to_rgb_top_down(&self) -> Vec<u8> {
        let Some(c) = &self.color else {
            return Vec::new();
        };
        let mut out = Vec::with_capacity(c.width * c.height * 3);
        for y in (0..c.height).rev() {
            for x in 0..c.width {
                out.extend_from_slice(&c.get(x, y)[..3]);
            }
        }
        out
    }
}

/// The accumulation buffer's storage (section 4.2.4): f32 RGBA per pixel, row by row from
/// the bottom. Its operations (glAccum) are `crate::accum`'s.
#[derive(Clone, Debug)]
pub struct AccumBuffer {
    pub width: usize,
    pub height: usize,
    pub(crate) data: Vec<glam::Vec4>,
}

/// A horizontal band of window rows `[y0, y1)` of the framebuffer, mutably borrowed: what
/// one rasterizer thread writes. Bands of one framebuffer never overlap, so threads drawing
/// the same primitives into different bands give the picture one thread would.
pub struct Band<'a> {
    pub y0: usize,
    pub y1: usize,
    pub width: usize,
    pub color: Option<ColorBand<'a>>,
    pub depth: Option<DepthBand<'a>>,
    pub stencil: Option<StencilBand<'a>>,
}

pub struct ColorBand<'a> {
    bytes: &'a mut [u8],
    /// Bytes from one memory row to the next.
    row_stride: usize,
    bpp: usize,
    rgb: [usize; 3],
    alpha: Option<usize>,
    /// Memory row of window row y is `y - y0` (y up) or `y_top - y` (y down), relative to
    /// the band's first memory row.
    y_up: bool,
    y_origin: usize,
}

impl ColorBand<'_> {
    /// Byte offset of window pixel (x, y), which must lie in the band.
    #[inline(always)]
    pub fn offset(&self, x: usize, y: usize) -> usize {
        let row = if self.y_up {
            y - self.y_origin
        } else {
            self.y_origin - y
        };
        row * self.row_stride + x * self.bpp
    }

    pub fn bytes_per_pixel(&self) -> usize {
        self.bpp
    }

    #[inline(always)]
    pub fn get_at(&self, o: usize) -> [u8; 4] {
        let b = &self.bytes;
        let a = self.alpha.map_or(255, |i| b[o + i]);
        [
            b[o + self.rgb[0]],
            b[o + self.rgb[1]],
            b[o + self.rgb[2]],
            a,
        ]
    }

    #[inline(always)]
    pub fn put_at(&mut self, o: usize, rgba: [u8; 4], mask: [bool; 4]) {
        if mask == [true; 4] && self.bpp == 4 {
            // The common case: one 4-byte store in memory order.
            let px = self.memory_order(rgba);
            self.bytes[o..o + 4].copy_from_slice(&px);
            return;
        }
        let b = &mut self.bytes;
        for c in 0..3 {
            if mask[c] {
                b[o + self.rgb[c]] = rgba[c];
            }
        }
        if let (Some(i), true) = (self.alpha, mask[3]) {
            b[o + i] = rgba[3];
        }
    }

    /// For a 4-byte format, the bit shift of R, G, B and A in the little-endian u32 of a
    /// pixel: span loops pack a pixel in a register and store it at once (building the bytes
    /// one by one in memory and reloading them stalls on store forwarding).
    pub fn packing(&self) -> Option<[u32; 4]> {
        (self.bpp == 4).then(|| {
            let [r, g, b] = self.rgb.map(|i| 8 * i as u32);
            [r, g, b, 8 * self.alpha.unwrap_or(3) as u32]
        })
    }

    /// For a 4-byte format (None otherwise): the band's pixels, the index among them of
    /// window pixel (0, y) — y in the band — and how that index changes from row y to row
    /// y + 1 (as a wrapping add: minus the row length when rows go down in memory). Span
    /// loops borrow this once per primitive and step it per row.
    #[inline(always)]
    pub fn pixel_rows(&mut self, y: usize) -> Option<(&mut [[u8; 4]], usize, usize)> {
        if self.bpp != 4 {
            return None;
        }
        // (The row stride is the row length times 4: a whole number of pixels.)
        let row_length = self.row_stride / 4;
        let (row, step) = if self.y_up {
            (y - self.y_origin, row_length)
        } else {
            (self.y_origin - y, row_length.wrapping_neg())
        };
        let (pixels, _) = self.bytes.as_chunks_mut::<4>();
        Some((pixels, row * row_length, step))
    }

    /// RGBA as the 4 bytes of a 4-byte format, in memory order: packed in a register by
    /// shifts (`packing`'s), not stored byte by byte into memory and reloaded, which stalls
    /// the store that follows on store forwarding.
    #[inline(always)]
    fn memory_order(&self, rgba: [u8; 4]) -> [u8; 4] {
        let [r, g, b] = self.rgb.map(|i| 8 * i as u32);
        let a = 8 * self.alpha.unwrap_or(3) as u32;
        let px = (rgba[0] as u32) << r
            | (rgba[1] as u32) << g
            | (rgba[2] as u32) << b
            | (rgba[3] as u32) << a;
        px.to_le_bytes()
    }

    /// Writes `rgba` (channels in `mask`) to pixels [x0, x1) of window row y.
    pub fn fill_row(&mut self, y: usize, x0: usize, x1: usize, rgba: [u8; 4], mask: [bool; 4]) {
        if mask == [true; 4] {
            let o = self.offset(x0, y);
            let px4 = self.memory_order(rgba);
            let (bpp, rgb) = (self.bpp, self.rgb);
            let row = &mut self.bytes[o..o + (x1 - x0) * bpp];
            if bpp == 4 {
                row.chunks_exact_mut(4)
                    .for_each(|p| p.copy_from_slice(&px4));
            } else {
                // (3-byte formats only: ARGB's channel offsets reach byte 3.)
                let mut px3 = [0u8; 3];
                for c in 0..3 {
                    px3[rgb[c]] = rgba[c];
                }
                row.chunks_exact_mut(3)
                    .for_each(|p| p.copy_from_slice(&px3));
            }
            return;
        }
        for x in x0..x1 {
            let o = self.offset(x, y);
            self.put_at(o, rgba, mask);
        }
    }
}

pub struct DepthBand<'a> {
    data: &'a mut [u32],
    width: usize,
    y0: usize,
    pub max: u32,
}

impl DepthBand<'_> {
    #[inline(always)]
    pub fn index(&self, x: usize, y: usize) -> usize {
        (y - self.y0) * self.width + x
    }
    #[inline(always)]
    pub fn get(&self, i: usize) -> u32 {
        self.data[i]
    }
    #[inline(always)]
    pub fn set(&mut self, i: usize, v: u32) {
        self.data[i] = v;
    }
    /// The band's depth values, the index of window pixel (0, y) — y in the band — and how
    /// that index changes from one row to the next (see `ColorBand::pixel_rows`).
    #[inline(always)]
    pub fn rows(&mut self, y: usize) -> (&mut [u32], usize, usize) {
        (&mut *self.data, (y - self.y0) * self.width, self.width)
    }
    pub fn fill(&mut self, i: usize, n: usize, v: u32) {
        self.data[i..i + n].fill(v);
    }
    /// The `n` values from index `i` (a span of one row).
    #[inline(always)]
    pub fn span_mut(&mut self, i: usize, n: usize) -> &mut [u32] {
        &mut self.data[i..i + n]
    }
    #[inline(always)]
    pub fn quantize(&self, z: f64) -> u32 {
        quantize_depth(z, self.max)
    }
}

/// A band's rows of the stencil buffer, addressed as `DepthBand` addresses depth (the same
/// index for the same pixel).
pub struct StencilBand<'a> {
    data: &'a mut [u8],
    width: usize,
    y0: usize,
    pub bits: u32,
}

impl StencilBand<'_> {
    #[inline(always)]
    pub fn index(&self, x: usize, y: usize) -> usize {
        (y - self.y0) * self.width + x
    }
    #[inline(always)]
    pub fn get(&self, i: usize) -> u8 {
        self.data[i]
    }
    #[inline(always)]
    pub fn set(&mut self, i: usize, v: u8) {
        self.data[i] = v;
    }
}

impl Framebuffer {
    /// Splits the framebuffer into bands of `rows` rows each (the last one shorter): band i
    /// holds window rows [i·rows, (i+1)·rows).
    pub fn bands(&mut self, rows: usize) -> Vec<Band<'_>> {
        let (w, h) = (self.width(), self.height());
        let rows = rows.max(1);
        let n = h.div_ceil(rows).max(1);
        let bounds: Vec<(usize, usize)> = (0..n)
            .map(|i| ((i * rows).min(h), ((i + 1) * rows).min(h)))
            .collect();
        let mut colors: Vec<Option<ColorBand<'_>>> = match self.color.as_mut() {
            None => (0..n).map(|_| None).collect(),
            Some(c) => {
                let row_stride = c.row_length * c.format.bytes_per_pixel();
                let (bpp, rgb, alpha, y_up, height) =
                    (c.format.bytes_per_pixel(), c.rgb, c.alpha, c.y_up, c.height);
                let mut rest: &mut [u8] = &mut c.storage.bytes_mut()[..row_stride * height];
                let mut out: Vec<Option<ColorBand<'_>>> = (0..n).map(|_| None).collect();
                // Memory order is window order for y up and reversed for y down.
                let order: Vec<usize> = if y_up {
                    (0..n).collect()
                } else {
                    (0..n).rev().collect()
                };
                for i in order {
                    let (y0, y1) = bounds[i];
                    let (chunk, tail) =
                        std::mem::take(&mut rest).split_at_mut((y1 - y0) * row_stride);
                    rest = tail;
                    let y_origin = if y_up { y0 } else { y1 - 1 };
                    out[i] = Some(ColorBand {
                        bytes: chunk,
                        row_stride,
                        bpp,
                        rgb,
                        alpha,
                        y_up,
                        y_origin,
                    });
                }
                out
            }
        };
        let mut depths: Vec<Option<DepthBand<'_>>> = match self.depth.as_mut() {
            None => (0..n).map(|_| None).collect(),
            Some(d) => {
                let max = d.max();
                let mut rest: &mut [u32] = &mut d.data[..];
                bounds
                    .iter()
                    .map(|&(y0, y1)| {
                        let (chunk, tail) = std::mem::take(&mut rest).split_at_mut((y1 - y0) * w);
                        rest = tail;
                        Some(DepthBand {
                            data: chunk,
                            width: w,
                            y0,
                            max,
                        })
                    })
                    .collect()
            }
        };
        let mut stencils: Vec<Option<StencilBand<'_>>> = match self.stencil.as_mut() {
            None => (0..n).map(|_| None).collect(),
            Some(s) => {
                let bits = s.bits;
                let mut rest: &mut [u8] = &mut s.data[..];
                bounds
                    .iter()
                    .map(|&(y0, y1)| {
                        let (chunk, tail) = std::mem::take(&mut rest).split_at_mut((y1 - y0) * w);
                        rest = tail;
                        Some(StencilBand {
                            data: chunk,
                            width: w,
                            y0,
                            bits,
                        })
                    })
                    .collect()
            }
        };
        bounds
            .iter()
            .enumerate()
            .map(|(i, &(y0, y1))| Band {
                y0,
                y1,
                width: w,
                color: colors[i].take(),
                depth: depths[i].take(),
                stencil: stencils[i].take(),
            })
            .collect()
    }
}

/// Window depths for the tests of depth quantization: NaN, infinities, ±0, the extremes; for
/// each of `maxes` the rounding points (k + ½)/max at the ends and the middle with their
/// neighbouring floats, shifted by 1 and negated; the floats next to 0 and 1; and a sweep of
/// pseudo-random doubles, mostly near [0, 1].
#[cfg(test)]
pub(crate) fn depth_test_values(maxes: &[u32]) -> Vec<f64> {
    let mut zs = vec![
        f64::NAN,
        -f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        0.0,
        -0.0,
        1.0,
        f64::MAX,
        f64::MIN,
        f64::MIN_POSITIVE,
        -f64::MIN_POSITIVE,
        1e300,
        -1e300,
    ];
    for &max in maxes {
        for k in [
            0u64,
            1,
            2,
            max as u64 / 2,
            (max as u64).saturating_sub(1),
            max as u64,
        ] {
            let z = (k as f64 + 0.5) / max.max(1) as f64;
            let mut lo = z;
            let mut hi = z;
            for _ in 0..4 {
                lo = f64::from_bits(lo.to_bits() - 1);
                hi = f64::from_bits(hi.to_bits() + 1);
                zs.extend([lo, hi, -lo, 1.0 + lo, 1.0 - lo]);
            }
            zs.push(z);
        }
    }
    for e in [0.0f64, 1.0] {
        let mut lo = e;
        let mut hi = e;
        for _ in 0..8 {
            lo = lo.next_down();
            hi = hi.next_up();
            zs.extend([lo, hi]);
        }
    }
    let mut next = crate::test_rng::xorshift64(0x9e37_79b9_7f4a_7c15);
    for _ in 0..200_000 {
        let seed = next();
        // Mostly near [0, 1], now and then any bit pattern.
        zs.push(if seed.is_multiple_of(8) {
            f64::from_bits(seed)
        } else {
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 1.2 - 0.1
        });
    }
    zs
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `quantize_depth` equals the formula it replaced, clamping the float first, for every
    /// depth buffer size on edge cases (NaN, infinities, ±0, values around 0, 1 and the
    /// rounding points) and a sweep of pseudo-random doubles.
    #[test]
    fn quantize_depth_equals_clamping_first() {
        let old = |z: f64, max: u32| (z.clamp(0.0, 1.0) * max as f64 + 0.5) as u32;
        let maxes = [0xffff, 0xff_ffff, u32::MAX, 1, 255];
        let zs = depth_test_values(&maxes);
        for &max in &maxes {
            for &z in &zs {
                assert_eq!(quantize_depth(z, max), old(z, max), "z {z:e} max {max}");
            }
        }
    }

    #[test]
    fn formats_place_channels() {
        let mut c = ColorBuffer::new(
            ColorStorage::Owned(vec![0; 2 * 2 * 4]),
            2,
            2,
            PixelFormat::Argb,
            2,
            true,
        )
        .unwrap();
        c.put(1, 0, [10, 20, 30, 40], [true; 4]);
        assert_eq!(&c.bytes()[4..8], &[40, 10, 20, 30]);
        assert_eq!(c.get(1, 0), [10, 20, 30, 40]);
        let mut d = ColorBuffer::new(
            ColorStorage::Owned(vec![0; 3 * 2 * 3]),
            2,
            2,
            PixelFormat::Bgr,
            3,
            false,
        )
        .unwrap();
        d.put(0, 0, [1, 2, 3, 4], [true, false, true, true]);
        // y_up false: window row 0 is the last row in memory; row length 3 pixels.
        assert_eq!(&d.bytes()[9..12], &[3, 0, 1]);
        assert_eq!(d.get(0, 0), [1, 0, 3, 255]);
    }

    #[test]
    fn bands_address_the_same_pixels_as_the_buffer() {
        for y_up in [true, false] {
            let storage = ColorStorage::Owned(vec![0; 5 * 7 * 4]);
            let mut fb = Framebuffer {
                color: ColorBuffer::new(storage, 3, 7, PixelFormat::Rgba, 5, y_up),
                depth: Some(DepthBuffer::new(24, 3, 7)),
                stencil: Some(StencilBuffer::new(8, 3, 7)),
                ..Default::default()
            };
            for mut band in fb.bands(3) {
                // bands of 3 rows: 3, 3 and 1
                for y in band.y0..band.y1 {
                    let c = band.color.as_mut().unwrap();
                    let o = c.offset(2, y);
                    c.put_at(o, [y as u8, 1, 2, 3], [true; 4]);
                    let d = band.depth.as_mut().unwrap();
                    let i = d.index(1, y);
                    d.set(i, y as u32);
                    let s = band.stencil.as_mut().unwrap();
                    assert_eq!(s.index(1, y), i, "stencil and depth share addresses");
                    s.set(i, 10 + y as u8);
                }
            }
            let c = fb.color.as_ref().unwrap();
            for y in 0..7 {
                assert_eq!(c.get(2, y), [y as u8, 1, 2, 3]);
                let d = fb.depth.as_ref().unwrap();
                assert_eq!(d.data[d.index(1, y)], y as u32);
                let s = fb.stencil.as_ref().unwrap();
                assert_eq!(s.data[s.index(1, y)], 10 + y as u8);
            }
        }
    }

    #[test]
    fn too_small_storage_is_refused() {
        let s = ColorStorage::Owned(vec![0; 15]);
        assert!(ColorBuffer::new(s, 2, 2, PixelFormat::Rgba, 2, true).is_none());
    }
}
