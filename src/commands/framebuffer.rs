//! Whole-framebuffer operations: glClear (section 4.2.3), glReadPixels (4.3.2) and binding
//! a drawable (OSMesaMakeCurrent).

use crate::accum::AccumBuffer;
use crate::context::Context;
use crate::error::{GlError, GlResult};
use crate::framebuffer::{ColorBuffer, DepthBuffer};
use crate::gl::*;
use crate::raster::fragment::to_unorm8;
use crate::raster::queue::RasterPrim;
use crate::texture::pixels::{Packed, PixelType};

/// glReadPixels formats softgl returns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReadFormat {
    Rgba,
    Rgb,
    Bgra,
    Bgr,
    Red,
    Green,
    Blue,
    Alpha,
    Luminance,
    LuminanceAlpha,
    Depth,
    /// Stencil indices, read as integers (no pixel transfer: softgl has no index shift,
    /// offset or maps).
    Stencil,
}

/// glReadPixels types (section 4.3.2): every one of table 3.5 but GL_BITMAP.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReadType {
    UnsignedByte,
    Byte,
    UnsignedShort,
    Short,
    UnsignedInt,
    Int,
    Float,
    /// A packed 1.2 type: one whole pixel in one 1-, 2- or 4-byte value.
    Packed(Packed),
}

impl ReadFormat {
    pub fn from_gl(v: u32) -> GlResult<Self> {
        Ok(match v {
            GL_RGBA => ReadFormat::Rgba,
            GL_RGB => ReadFormat::Rgb,
            GL_BGRA => ReadFormat::Bgra,
            GL_BGR => ReadFormat::Bgr,
            GL_RED => ReadFormat::Red,
            GL_GREEN => ReadFormat::Green,
            GL_BLUE => ReadFormat::Blue,
            GL_ALPHA => ReadFormat::Alpha,
            GL_LUMINANCE => ReadFormat::Luminance,
            GL_LUMINANCE_ALPHA => ReadFormat::LuminanceAlpha,
            GL_DEPTH_COMPONENT => ReadFormat::Depth,
            GL_STENCIL_INDEX => ReadFormat::Stencil,
            _ => return Err(GlError::bad_enum("glReadPixels format", v)),
        })
    }

    pub fn components(self) -> usize {
        match self {
            ReadFormat::Rgba | ReadFormat::Bgra => 4,
            ReadFormat::Rgb | ReadFormat::Bgr => 3,
            ReadFormat::LuminanceAlpha => 2,
            _ => 1,
        }
    }
}

impl ReadType {
    pub fn from_gl(v: u32) -> GlResult<Self> {
        if v == GL_BITMAP {
            return Err(GlError::bad_enum(
                "glReadPixels type (softgl does not read GL_BITMAP stencil images)",
                v,
            ));
        }
        // The pixel unpacker's table of types is the same list (table 3.5).
        Ok(
            match PixelType::from_gl(v).map_err(|_| GlError::bad_enum("glReadPixels type", v))? {
                PixelType::UnsignedByte => ReadType::UnsignedByte,
                PixelType::Byte => ReadType::Byte,
                PixelType::UnsignedShort => ReadType::UnsignedShort,
                PixelType::Short => ReadType::Short,
                PixelType::UnsignedInt => ReadType::UnsignedInt,
                PixelType::Int => ReadType::Int,
                PixelType::Float => ReadType::Float,
                PixelType::Packed(p) => ReadType::Packed(p),
            },
        )
    }

    /// Bytes of one component (of one whole pixel for a packed type).
    pub fn size(self) -> usize {
        match self {
            ReadType::UnsignedByte | ReadType::Byte => 1,
            ReadType::UnsignedShort | ReadType::Short => 2,
            ReadType::UnsignedInt | ReadType::Int | ReadType::Float => 4,
            ReadType::Packed(p) => p.size,
        }
    }

    /// A packed type needs a format with as many components as it has fields (RGB for the
    /// three-field ones, RGBA or BGRA for the four-field ones): else GL_INVALID_OPERATION.
    fn check(self, format: ReadFormat) -> GlResult {
        let ReadType::Packed(p) = self else {
            return Ok(());
        };
        let fits = if p.three {
            format == ReadFormat::Rgb
        } else {
            matches!(format, ReadFormat::Rgba | ReadFormat::Bgra)
        };
        if fits {
            Ok(())
        } else {
            Err(GlError::invalid_operation(format!(
                "glReadPixels: a packed type of {} components does not go with {format:?}",
                p.fields.len()
            )))
        }
    }

    /// Writes component value `v` (in [0, 1]) at the start of `out` as table 4.7 converts
    /// it: unsigned types (2^b − 1)·v, signed ones ((2^b − 1)·v − 1) / 2, both rounded.
    fn write_component(self, v: f64, out: &mut [u8]) {
        let signed = |bits: i32| (((2f64.powi(bits) - 1.0) * v - 1.0) / 2.0 + 0.5).floor();
        match self {
            ReadType::UnsignedByte => out[0] = (v * 255.0).round() as u8,
            ReadType::Byte => out[0] = signed(8) as i8 as u8,
            ReadType::UnsignedShort => {
                out[..2].copy_from_slice(&((v * 65535.0).round() as u16).to_ne_bytes())
            }
            ReadType::Short => out[..2].copy_from_slice(&(signed(16) as i16).to_ne_bytes()),
            ReadType::UnsignedInt => {
                out[..4].copy_from_slice(&((v * u32::MAX as f64).round() as u32).to_ne_bytes())
            }
            ReadType::Int => out[..4].copy_from_slice(&(signed(32) as i32).to_ne_bytes()),
            ReadType::Float => out[..4].copy_from_slice(&(v as f32).to_ne_bytes()),
            ReadType::Packed(_) => unreachable!("packed pixels are written whole"),
        }
    }

    /// Writes the `n` components of one pixel (format order) packed into one value.
    fn write_packed(p: Packed, values: &[f64], out: &mut [u8]) {
        let mut v = 0u32;
        for (&c, &(shift, bits)) in values.iter().zip(p.fields) {
            let max = (1u32 << bits) - 1;
            v |= ((c * max as f64).round() as u32 & max) << shift;
        }
        match p.size {
            1 => out[0] = v as u8,
            2 => out[..2].copy_from_slice(&(v as u16).to_ne_bytes()),
            _ => out[..4].copy_from_slice(&v.to_ne_bytes()),
        }
    }
}

/// Where each row of a glReadPixels result goes in client memory (pack state applied).
#[derive(Clone, Copy, Debug)]
pub struct PackLayout {
    pub row_stride: usize,
    pub pixel_size: usize,
    pub skip: usize,
    /// Bytes the client buffer must hold.
    pub total: usize,
    /// GL_PACK_SWAP_BYTES: the size of the elements whose bytes are reversed as they are
    /// written (a packed type's whole value is one element); None when off or 1-byte.
    pub swap: Option<usize>,
}

impl PackLayout {
    /// Reverses the bytes of each element of the pixel written at `at` (section 4.3.2 packs
    /// by Table 3.5's rules in reverse: SWAP_BYTES applies to what is written).
    fn swap_pixel(&self, out: &mut [u8], at: usize) {
        if let Some(e) = self.swap {
            out[at..at + self.pixel_size]
                .chunks_exact_mut(e)
                .for_each(<[u8]>::reverse);
        }
    }
}

impl Context {
    /// glClear, queued behind the primitives drawn before it. Honours the scissor box, colour
    /// mask and depth mask as the spec says.
    pub fn clear(&mut self, mask: u32) -> GlResult {
        let known =
            GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
        if mask & !known != 0 {
            return Err(GlError::invalid_value(format!(
                "glClear: {mask:#x} has bits that name no buffer"
            )));
        }
        // Outside GL_RENDER nothing reaches the framebuffer (Mesa clears nothing either).
        if self.render.mode != crate::render_mode::RenderMode::Render {
            return Ok(());
        }
        let f = self.fragment;
        let rect = self.scissored_window();
        // glDrawBuffer(GL_NONE): no colour buffer to clear.
        let color = (mask & GL_COLOR_BUFFER_BIT != 0 && f.draw_buffer != GL_NONE)
            .then(|| to_unorm8(f.clear_color));
        let depth = (mask & GL_DEPTH_BUFFER_BIT != 0 && f.depth_mask).then_some(f.clear_depth);
        // The clear value and the front write mask cut to the buffer's bits (section 4.2.3).
        let stencil = self
            .framebuffer
            .stencil
            .as_ref()
            .filter(|_| mask & GL_STENCIL_BUFFER_BIT != 0)
            .map(|s| {
                let max = crate::state::stencil::stencil_max(s.bits);
                let value = (self.misc.clear_stencil as u32 & max as u32) as u8;
                (value, (f.stencil.front.write_mask & max as u32) as u8)
            })
            .filter(|&(_, write_mask)| write_mask != 0);
        if mask & GL_ACCUM_BUFFER_BIT != 0 {
            self.clear_accum_buffer();
        }
        if rect.is_empty() || (color.is_none() && depth.is_none() && stencil.is_none()) {
            return Ok(());
        }
        // The clear comes after every draw recorded before it.
        self.run_deferred();
        if color.is_some() || depth.is_some() {
            self.draw.queue.push(RasterPrim::Clear {
                rect,
                color,
                depth,
                mask: f.color_mask,
            });
        }
        if let Some((value, mask)) = stencil {
            self.draw
                .queue
                .push(RasterPrim::ClearStencil { rect, value, mask });
        }
        Ok(())
    }

    /// The client memory a glReadPixels of `w`×`h` pixels needs, by GL_PACK_* state.
    pub fn pack_layout(
        &self,
        w: i32,
        h: i32,
        format: ReadFormat,
        ty: ReadType,
    ) -> GlResult<PackLayout> {
        if w < 0 || h < 0 {
            return Err(GlError::invalid_value(format!(
                "glReadPixels: negative size {w}×{h}"
            )));
        }
        ty.check(format)?;
        let ps = &self.pixel_store;
        let pixel_size = match ty {
            ReadType::Packed(p) => p.size,
            _ => format.components() * ty.size(),
        };
        let row_pixels = if ps.pack_row_length > 0 {
            ps.pack_row_length as usize
        } else {
            w as usize
        };
        let align = ps.pack_alignment.max(1) as usize;
        let row_stride = (row_pixels * pixel_size).div_ceil(align) * align;
        let skip = ps.pack_skip_rows.max(0) as usize * row_stride
            + ps.pack_skip_pixels.max(0) as usize * pixel_size;
        let total = if w == 0 || h == 0 {
            0
        } else {
            skip + (h as usize - 1) * row_stride + w as usize * pixel_size
        };
        Ok(PackLayout {
            row_stride,
            pixel_size,
            skip,
            total,
            swap: (ps.pack_swap_bytes && ty.size() > 1).then_some(ty.size()),
        })
    }

    /// glReadPixels into `out` (at least `layout.total` bytes). Pixels outside the window are
    /// left as they were (their values are undefined in GL).
    #[allow(clippy::too_many_arguments)]
    pub fn read_pixels(
        &mut self,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        format: ReadFormat,
        ty: ReadType,
        layout: &PackLayout,
        out: &mut [u8],
    ) -> GlResult {
        self.flush_raster();
        if format == ReadFormat::Depth && self.framebuffer.depth.is_none() {
            return Err(GlError::invalid_operation(
                "glReadPixels: GL_DEPTH_COMPONENT with no depth buffer",
            ));
        }
        if format == ReadFormat::Stencil {
            return self.read_stencil(x, y, w, h, ty, layout, out);
        }
        let (fw, fh) = (
            self.framebuffer.width() as i64,
            self.framebuffer.height() as i64,
        );
        let mut values = [0f64; 4];
        for row in 0..h as i64 {
            let wy = y as i64 + row;
            for col in 0..w as i64 {
                let wx = x as i64 + col;
                if wx < 0 || wy < 0 || wx >= fw || wy >= fh {
                    continue;
                }
                let n = self.pixel_values(wx as usize, wy as usize, format, &mut values);
                let at = layout.skip
                    + row as usize * layout.row_stride
                    + col as usize * layout.pixel_size;
                for v in &mut values[..n] {
                    *v = v.clamp(0.0, 1.0);
                }
                if let ReadType::Packed(p) = ty {
                    ReadType::write_packed(p, &values[..n], &mut out[at..]);
                } else {
                    for (k, &v) in values[..n].iter().enumerate() {
                        ty.write_component(v, &mut out[at + k * ty.size()..]);
                    }
                }
                layout.swap_pixel(out, at);
            }
        }
        Ok(())
    }

    /// glReadPixels(GL_STENCIL_INDEX): each index as an integer of the type (GL_FLOAT: its
    /// value as a float), pixels outside the window left as they were.
    #[allow(clippy::too_many_arguments)]
    fn read_stencil(
        &self,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        ty: ReadType,
        layout: &PackLayout,
        out: &mut [u8],
    ) -> GlResult {
        let Some(s) = self.framebuffer.stencil.as_ref() else {
            return Err(GlError::invalid_operation(
                "glReadPixels: GL_STENCIL_INDEX with no stencil buffer",
            ));
        };
        for row in 0..h as i64 {
            let wy = y as i64 + row;
            for col in 0..w as i64 {
                let wx = x as i64 + col;
                if wx < 0 || wy < 0 || wx >= s.width as i64 || wy >= s.height as i64 {
                    continue;
                }
                let v = s.data[s.index(wx as usize, wy as usize)];
                let o = layout.skip + row as usize * layout.row_stride + col as usize * ty.size();
                // Indices are integers of the type, as they are (signed types keep their
                // low bits).
                match ty {
                    ReadType::UnsignedByte | ReadType::Byte => out[o] = v,
                    ReadType::UnsignedShort | ReadType::Short => {
                        out[o..o + 2].copy_from_slice(&(v as u16).to_ne_bytes())
                    }
                    ReadType::UnsignedInt | ReadType::Int => {
                        out[o..o + 4].copy_from_slice(&(v as u32).to_ne_bytes())
                    }
                    ReadType::Float => out[o..o + 4].copy_from_slice(&(v as f32).to_ne_bytes()),
                    ReadType::Packed(_) => unreachable!("ReadType::check refuses packed stencil"),
                }
                layout.swap_pixel(out, o);
            }
        }
        Ok(())
    }

    /// The components of `format` at one pixel, as [0, 1] values; returns their count.
    fn pixel_values(&self, x: usize, y: usize, format: ReadFormat, out: &mut [f64; 4]) -> usize {
        if format == ReadFormat::Depth {
            let d = self
                .framebuffer
                .depth
                .as_ref()
                .expect("checked by the caller");
            out[0] = self
                .pixel_transfer
                .depth(d.data[d.index(x, y)] as f64 / d.max() as f64);
            return 1;
        }
        let p = self
            .framebuffer
            .color
            .as_ref()
            .map_or([0, 0, 0, 255], |c| c.get(x, y));
        let mut c = p.map(|v| v as f64 / 255.0);
        // Section 4.3.2: the pixel transfer operations (scale, bias, maps) come before the
        // conversion to the requested format.
        let t = &self.pixel_transfer;
        if !t.color_is_identity() {
            let v = t.color(&self.pixel_maps, p.map(|v| v as f32 / 255.0));
            c = v.map(|v| v as f64);
        }
        let values: &[f64] = match format {
            ReadFormat::Rgba => &[c[0], c[1], c[2], c[3]],
            ReadFormat::Rgb => &[c[0], c[1], c[2]],
            ReadFormat::Bgra => &[c[2], c[1], c[0], c[3]],
            ReadFormat::Bgr => &[c[2], c[1], c[0]],
            ReadFormat::Red => &[c[0]],
            ReadFormat::Green => &[c[1]],
            ReadFormat::Blue => &[c[2]],
            ReadFormat::Alpha => &[c[3]],
            ReadFormat::Luminance => &[(c[0] + c[1] + c[2]).min(1.0)],
            ReadFormat::LuminanceAlpha => &[(c[0] + c[1] + c[2]).min(1.0), c[3]],
            ReadFormat::Depth | ReadFormat::Stencil => unreachable!(),
        };
        out[..values.len()].copy_from_slice(values);
        values.len()
    }

    /// Binds a colour buffer (OSMesaMakeCurrent). A new size gets a new depth buffer; the
    /// viewport and scissor box are set to the whole buffer on the first bind, as GL requires.
    pub fn bind_drawable(&mut self, color: ColorBuffer, depth_bits: u32) {
        // What was drawn goes to the buffer it was drawn for.
        self.flush_raster();
        let (w, h) = (color.width, color.height);
        let same_size = self
            .framebuffer
            .depth
            .as_ref()
            .is_some_and(|d| d.width == w && d.height == h);
        if depth_bits > 0 && !same_size {
            self.framebuffer.depth = Some(DepthBuffer::new(depth_bits, w, h));
        }
        let fb = &mut self.framebuffer;
        if fb.accum_wanted
            && fb
                .accum
                .as_ref()
                .is_none_or(|a| (a.width, a.height) != (w, h))
        {
            fb.accum = Some(AccumBuffer::new(w, h));
        }
        self.framebuffer.color = Some(color);
        if let Some(e) = self.explain.as_deref_mut() {
            e.buffer_rebound();
        }
        if !self.viewport_initialized {
            self.viewport_initialized = true;
            let v = &mut self.transform.viewport;
            (v.x, v.y, v.width, v.height) = (0, 0, w as i32, h as i32);
            self.fragment.scissor = [0, 0, w as i32, h as i32];
        }
    }
}
