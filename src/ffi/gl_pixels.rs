//! Pixel rectangles and the accumulation buffer: glDrawPixels (its image unpacked here, at
//! the call, by the texture unit's unpacker and the GL_UNPACK_* state, so a display list
//! keeps it as it was then), glCopyPixels, glPixelZoom, glPixelTransfer, glPixelMap and
//! glGetPixelMap, glAccum.
#![allow(non_snake_case)]

use super::boundary::{c_slice, write_out};
use super::entry::{gl_command, gl_record, gl_record_with, Inside};
use super::types::*;
use crate::accum::AccumOp;
use crate::commands::misc::{sized_bitmap_layout, unpack_bits};
use crate::commands::pixels::{CopyKind, DrawFormat, DrawImage, Groups};
use crate::error::{try_vec, GlError, GlResult};
use crate::state::pixel_transfer::{PixelMap, TransferParam, MAX_PIXEL_MAP_TABLE};
use crate::texture::pixels::{read_depth, read_group, read_index, ImageLayout};

/// Unpacks glDrawPixels' image: None for NULL (nothing is drawn).
///
/// # Safety
/// `pixels` is NULL or holds the image the unpack state describes.
unsafe fn unpack_draw_image(
    ctx: &crate::context::Context,
    w: usize,
    h: usize,
    format: DrawFormat,
    pixels: *const GLvoid,
) -> GlResult<Option<Groups>> {
    let Some(src) = format.layout_source() else {
        // SAFETY: as for the other types.
        return Ok(unsafe { unpack_index_bits(ctx, w, h, pixels) });
    };
    let storage = ctx.pixel_store.texture_unpack();
    let layout = ImageLayout::new(w, h, 1, src, &storage);
    // SAFETY: the application's buffer holds the image its unpack state describes.
    let Ok(data) = (unsafe { c_slice(pixels as *const u8, layout.total) }) else {
        return Ok(None);
    };
    if pixels.is_null() || w == 0 || h == 0 {
        return Ok(None);
    }
    let at = |x: usize, y: usize| layout.offset(x, y, 0);
    let swap = storage.swap_bytes;
    Ok(Some(match format {
        DrawFormat::Depth(ty) => {
            let mut v = try_vec(w * h, 0, "glDrawPixels")?;
            for y in 0..h {
                v.extend((0..w).map(|x| read_depth(data, at(x, y), ty, swap)));
            }
            Groups::Depths(v)
        }
        DrawFormat::Stencil(_) | DrawFormat::ColorIndex(_) => {
            let mut v = try_vec(w * h, 0, "glDrawPixels")?;
            for y in 0..h {
                v.extend((0..w).map(|x| read_index(data, at(x, y), src.ty, swap)));
            }
            Groups::Indices(v)
        }
        DrawFormat::Color(_) => {
            let mut v = try_vec(w * h, 0, "glDrawPixels")?;
            for y in 0..h {
                v.extend((0..w).map(|x| read_group(data, at(x, y), src, swap)));
            }
            Groups::Colors(v)
        }
    }))
}

/// An index image of type GL_BITMAP: bits laid out as glBitmap's (GL_UNPACK_LSB_FIRST
/// included), each 0 or 1 an index; None for NULL.
///
/// # Safety
/// `pixels` is NULL or holds the bits the unpack state describes.
unsafe fn unpack_index_bits(
    ctx: &crate::context::Context,
    w: usize,
    h: usize,
    pixels: *const GLvoid,
) -> Option<Groups> {
    let ps = &ctx.pixel_store;
    let layout = sized_bitmap_layout(
        ps.unpack_alignment,
        ps.unpack_row_length,
        ps.unpack_skip_rows,
        ps.unpack_skip_pixels,
        w,
        h,
    );
    // SAFETY: the application's bits are laid out as its unpack state says.
    let src = unsafe { c_slice(pixels as *const u8, layout.total) }.ok()?;
    if pixels.is_null() {
        return None;
    }
    let rows = unpack_bits(src, &layout, w, h, ps.unpack_lsb_first);
    let stride = w.div_ceil(8);
    let bit = |x: usize, y: usize| rows[y * stride + x / 8] >> (7 - x % 8) & 1;
    Some(Groups::Indices(
        (0..h)
            .flat_map(|y| (0..w).map(move |x| (x, y)))
            .map(|(x, y)| bit(x, y) as f64)
            .collect(),
    ))
}

#[no_mangle]
pub unsafe extern "C" fn glDrawPixels(
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    let decoded = DrawFormat::from_gl(format, ty);
    gl_record_with("glDrawPixels", Inside::Forbidden, |ctx| {
        let image = decoded.and_then(|format| {
            let groups = if width > 0 && height > 0 {
                // SAFETY: as the C API states, `pixels` holds the image (or is NULL).
                unsafe { unpack_draw_image(ctx, width as usize, height as usize, format, pixels) }?
            } else {
                None
            };
            Ok(DrawImage {
                width,
                height,
                format,
                groups,
            })
        });
        move |ctx| ctx.draw_pixels(&image.clone()?)
    });
}

#[no_mangle]
pub extern "C" fn glCopyPixels(x: GLint, y: GLint, width: GLsizei, height: GLsizei, ty: GLenum) {
    let kind = CopyKind::from_gl(ty);
    gl_record("glCopyPixels", Inside::Forbidden, move |ctx| {
        ctx.copy_pixels(x, y, width, height, kind.clone()?)
    });
}

#[no_mangle]
pub extern "C" fn glPixelZoom(xfactor: GLfloat, yfactor: GLfloat) {
    gl_record("glPixelZoom", Inside::Forbidden, move |ctx| {
        ok!(ctx.pixel_zoom(xfactor, yfactor))
    });
}

fn pixel_transfer(pname: GLenum, v: f32) {
    let p = TransferParam::new(pname, v);
    gl_record("glPixelTransfer", Inside::Forbidden, move |ctx| {
        ok!(ctx.set_pixel_transfer(p.clone()?))
    });
}

#[no_mangle]
pub extern "C" fn glPixelTransferf(pname: GLenum, param: GLfloat) {
    pixel_transfer(pname, param);
}

#[no_mangle]
pub extern "C" fn glPixelTransferi(pname: GLenum, param: GLint) {
    pixel_transfer(pname, param as f32);
}

/// glPixelMap{fv,uiv,usv}: `convert` turns one entry into the float the map keeps (colour
/// entries of integer types by table 2.9; index entries as integers).
///
/// # Safety
/// `values` is NULL or holds `mapsize` entries.
unsafe fn pixel_map<T: Copy>(
    map: GLenum,
    mapsize: GLsizei,
    values: *const T,
    convert: fn(T, bool) -> f32,
) {
    let m = PixelMap::from_gl(map);
    gl_record_with("glPixelMap", Inside::Forbidden, |_| {
        let args = m.and_then(|m| {
            let n = mapsize.max(0) as usize;
            // Refused before the array is read: a size over the table's limit must not make
            // softgl read that many entries (found by the fuzzer: 116 M entries).
            if n > MAX_PIXEL_MAP_TABLE {
                return Err(GlError::invalid_value(format!(
                    "glPixelMap: size {n} is over GL_MAX_PIXEL_MAP_TABLE ({MAX_PIXEL_MAP_TABLE})"
                )));
            }
            // SAFETY: the application's array holds `mapsize` entries.
            let v = unsafe { c_slice(values, n) }.map_err(|e| e.gl("glPixelMap's values"))?;
            let index = m.holds_indices();
            Ok((
                m,
                v.iter().map(|&x| convert(x, index)).collect::<Vec<f32>>(),
            ))
        });
        let size_ok = (mapsize >= 0)
            .then_some(())
            .ok_or_else(|| GlError::invalid_value(format!("glPixelMap: negative size {mapsize}")));
        move |ctx| {
            size_ok.clone()?;
            let (m, v) = args.clone()?;
            ctx.pixel_map(m, v)
        }
    });
}

#[no_mangle]
pub unsafe extern "C" fn glPixelMapfv(map: GLenum, mapsize: GLsizei, values: *const GLfloat) {
    unsafe { pixel_map(map, mapsize, values, |v, _| v) }
}

/// An unsigned integer entry of a type with `max` as its largest value: an index as it is,
/// a colour component by table 2.9 (c / max).
fn integer_entry(v: f64, max: f64, index: bool) -> f32 {
    if index {
        v as f32
    } else {
        (v / max) as f32
    }
}

#[no_mangle]
pub unsafe extern "C" fn glPixelMapuiv(map: GLenum, mapsize: GLsizei, values: *const GLuint) {
    unsafe {
        pixel_map(map, mapsize, values, |v, index| {
            integer_entry(v as f64, u32::MAX as f64, index)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn glPixelMapusv(map: GLenum, mapsize: GLsizei, values: *const GLushort) {
    unsafe {
        pixel_map(map, mapsize, values, |v, index| {
            integer_entry(v as f64, 65535.0, index)
        })
    }
}

/// glGetPixelMap{fv,uiv,usv}: the map's entries, each through `convert` (colour entries to
/// an integer type by table 2.9's inverse, index entries as integers). NULL writes nothing.
///
/// # Safety
/// `values` is NULL or has room for the map's entries.
unsafe fn get_pixel_map<T: Copy>(map: GLenum, values: *mut T, convert: fn(f32, bool) -> T) {
    gl_command("glGetPixelMap", Inside::Forbidden, |ctx| {
        let m = PixelMap::from_gl(map)?;
        let index = m.holds_indices();
        let out: Vec<T> = ctx
            .pixel_maps
            .table(m)
            .iter()
            .map(|&v| convert(v, index))
            .collect();
        // SAFETY: the application has room for the map (GL_PIXEL_MAP_*_SIZE entries).
        ok!(unsafe { write_out(values, &out) })
    });
}

/// A colour entry as an unsigned integer of `max` + 1 levels (clamped first).
fn unorm(v: f32, max: f64) -> f64 {
    let v = if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
    (v as f64 * max).round()
}

#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapfv(map: GLenum, values: *mut GLfloat) {
    unsafe { get_pixel_map(map, values, |v, _| v) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapuiv(map: GLenum, values: *mut GLuint) {
    unsafe {
        get_pixel_map(map, values, |v, index| {
            if index {
                v.max(0.0) as u32
            } else {
                unorm(v, u32::MAX as f64) as u32
            }
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapusv(map: GLenum, values: *mut GLushort) {
    unsafe {
        get_pixel_map(map, values, |v, index| {
            if index {
                v.clamp(0.0, 65535.0) as u16
            } else {
                unorm(v, 65535.0) as u16
            }
        })
    }
}

#[no_mangle]
pub extern "C" fn glAccum(op: GLenum, value: GLfloat) {
    let op = AccumOp::from_gl(op);
    gl_record("glAccum", Inside::Forbidden, move |ctx| {
        ctx.accum(op.clone()?, value)
    });
}
