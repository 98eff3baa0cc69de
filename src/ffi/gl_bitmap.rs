//! glBitmap (section 3.7): the client's bits are unpacked at the call (GL_UNPACK_* state,
//! GL_UNPACK_LSB_FIRST included), so a display list keeps them as they were then.
#![allow(non_snake_case)]

use std::rc::Rc;

use super::boundary::c_slice;
use super::entry::{gl_record_with, Inside};
use super::types::*;
use crate::commands::bitmap::BitmapCall;
use crate::commands::misc::{sized_bitmap_layout, unpack_bits};

/// Records (or runs) a glBitmap whose rows are unpacked already (see `Context::bitmap`).
pub fn record_bitmap(name: &'static str, call: BitmapCall, rows: Option<Rc<[u8]>>) {
    gl_record_with(name, Inside::Forbidden, |_| {
        move |ctx| ctx.bitmap(call, rows.as_deref())
    });
}

#[no_mangle]
pub unsafe extern "C" fn glBitmap(
    width: GLsizei,
    height: GLsizei,
    xorig: GLfloat,
    yorig: GLfloat,
    xmove: GLfloat,
    ymove: GLfloat,
    bitmap: *const GLubyte,
) {
    let call = BitmapCall {
        width,
        height,
        orig: (xorig, yorig),
        advance: (xmove, ymove),
    };
    gl_record_with("glBitmap", Inside::Forbidden, |ctx| {
        let rows: Option<Rc<[u8]>> = (width > 0 && height > 0)
            .then(|| {
                let ps = &ctx.pixel_store;
                let (w, h) = (width as usize, height as usize);
                let layout = sized_bitmap_layout(
                    ps.unpack_alignment,
                    ps.unpack_row_length,
                    ps.unpack_skip_rows,
                    ps.unpack_skip_pixels,
                    w,
                    h,
                );
                // SAFETY: the application's bitmap is laid out as its unpack state says (NULL:
                // no bits, the raster position only moves).
                let src = unsafe { c_slice(bitmap, layout.total) }.ok()?;
                Some(unpack_bits(src, &layout, w, h, ps.unpack_lsb_first).into())
            })
            .flatten();
        move |ctx| ctx.bitmap(call, rows.as_deref())
    });
}
