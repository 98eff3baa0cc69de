//! The GLUT text entry points: font handles in, `crate::glut::text`'s GL calls out through
//! the GL entry points (so display lists record them).
//!
//! A font handle is, as in freeglut on X11, the address of a data symbol
//! (`#define GLUT_BITMAP_9_BY_15 (&glutBitmap9By15)`): the statics below have freeglut's
//! names and its 8-byte size, so a program built against freeglut's headers runs here too.
//! A program may see its own copy of a symbol (a copy relocation in the executable), so a
//! handle is also compared with the address the dynamic linker gives the name; and the
//! small integers 0..=8 of freeglut's Windows headers (and of softgl's earlier ones) are
//! understood as well.
#![allow(non_snake_case, non_upper_case_globals)]

use std::ffi::CStr;
use std::rc::Rc;
use std::sync::OnceLock;

use libc::{c_char, c_int, c_uchar, c_void};

use super::boundary::{c_str, guarded};
use super::gl_bitmap::record_bitmap;
use super::types::*;
use crate::commands::bitmap::BitmapCall;
use crate::glut::fonts::{self, Font, STROKE_HEIGHT};
use crate::glut::text::{self, TextCall};

/// A font handle's target: 8 bytes, as freeglut's `void *glutBitmap9By15` and the others.
#[repr(transparent)]
pub struct FontSymbol(usize);

#[no_mangle]
pub static glutStrokeRoman: FontSymbol = FontSymbol(0);
#[no_mangle]
pub static glutStrokeMonoRoman: FontSymbol = FontSymbol(1);
#[no_mangle]
pub static glutBitmap9By15: FontSymbol = FontSymbol(2);
#[no_mangle]
pub static glutBitmap8By13: FontSymbol = FontSymbol(3);
#[no_mangle]
pub static glutBitmapTimesRoman10: FontSymbol = FontSymbol(4);
#[no_mangle]
pub static glutBitmapTimesRoman24: FontSymbol = FontSymbol(5);
#[no_mangle]
pub static glutBitmapHelvetica10: FontSymbol = FontSymbol(6);
#[no_mangle]
pub static glutBitmapHelvetica12: FontSymbol = FontSymbol(7);
#[no_mangle]
pub static glutBitmapHelvetica18: FontSymbol = FontSymbol(8);

/// The fonts in the order of their Windows-style numbers, with their symbols.
const FONTS: [(&CStr, &FontSymbol, Font); 9] = [
    (
        c"glutStrokeRoman",
        &glutStrokeRoman,
        Font::Stroke(&fonts::ROMAN),
    ),
    (
        c"glutStrokeMonoRoman",
        &glutStrokeMonoRoman,
        Font::Stroke(&fonts::MONO_ROMAN),
    ),
    (
        c"glutBitmap9By15",
        &glutBitmap9By15,
        Font::Bitmap(&fonts::FIXED_9_BY_15),
    ),
    (
        c"glutBitmap8By13",
        &glutBitmap8By13,
        Font::Bitmap(&fonts::FIXED_8_BY_13),
    ),
    (
        c"glutBitmapTimesRoman10",
        &glutBitmapTimesRoman10,
        Font::Bitmap(&fonts::TIMES_ROMAN_10),
    ),
    (
        c"glutBitmapTimesRoman24",
        &glutBitmapTimesRoman24,
        Font::Bitmap(&fonts::TIMES_ROMAN_24),
    ),
    (
        c"glutBitmapHelvetica10",
        &glutBitmapHelvetica10,
        Font::Bitmap(&fonts::HELVETICA_10),
    ),
    (
        c"glutBitmapHelvetica12",
        &glutBitmapHelvetica12,
        Font::Bitmap(&fonts::HELVETICA_12),
    ),
    (
        c"glutBitmapHelvetica18",
        &glutBitmapHelvetica18,
        Font::Bitmap(&fonts::HELVETICA_18),
    ),
];

/// The addresses the dynamic linker resolves the font symbols to (the program's copies,
/// if it has them).
fn linked_addresses() -> &'static [usize; 9] {
    static ADDRESSES: OnceLock<[usize; 9]> = OnceLock::new();
    ADDRESSES.get_or_init(|| {
        // SAFETY: dlsym with RTLD_DEFAULT and a NUL-terminated name only looks the name up.
        FONTS.map(|(name, _, _)| unsafe { libc::dlsym(libc::RTLD_DEFAULT, name.as_ptr()) } as usize)
    })
}

/// The font a handle names, if any.
fn font_of(handle: *mut c_void) -> Option<Font> {
    let h = handle as usize;
    let linked = linked_addresses();
    FONTS
        .iter()
        .enumerate()
        .find(|&(i, (_, symbol, _))| {
            h == i || h == *symbol as *const FontSymbol as usize || (h != 0 && h == linked[i])
        })
        .map(|(_, &(_, _, font))| font)
}

fn bitmap_font(handle: *mut c_void) -> Option<&'static fonts::BitmapFont> {
    match font_of(handle)? {
        Font::Bitmap(f) => Some(f),
        Font::Stroke(_) => None,
    }
}

fn stroke_font(handle: *mut c_void) -> Option<&'static fonts::StrokeFont> {
    match font_of(handle)? {
        Font::Stroke(f) => Some(f),
        Font::Bitmap(_) => None,
    }
}

/// freeglut warns about a handle that is no font, and does nothing.
fn unknown_font(name: &str, handle: *mut c_void) {
    eprintln!("softgl: GLUT: {name}: font {handle:p} is not a font of this kind (ignored)");
}

/// A NUL-terminated string's bytes ("" for NULL).
unsafe fn bytes<'a>(s: *const c_uchar) -> &'a [u8] {
    // SAFETY: a NUL-terminated string from the program, or NULL.
    unsafe { c_str(s as *const c_char) }.map_or(&[], |c| c.to_bytes())
}

/// Sends text's GL calls to the current context, as freeglut makes them.
fn emit(calls: &[TextCall]) {
    for call in calls {
        match *call {
            TextCall::Bitmap {
                width,
                height,
                orig,
                advance,
                rows,
            } => {
                let call = BitmapCall {
                    width,
                    height,
                    orig,
                    advance,
                };
                record_bitmap("glBitmap", call, rows.map(Rc::from));
            }
            TextCall::LineStrip(points) => {
                super::glBegin(crate::gl::GL_LINE_STRIP);
                for &(x, y) in points {
                    super::glVertex2f(x, y);
                }
                super::glEnd();
            }
            TextCall::Translate(x, y) => super::glTranslatef(x, y, 0.0),
        }
    }
}

#[no_mangle]
pub extern "C" fn glutBitmapCharacter(font: *mut c_void, character: c_int) {
    guarded("glutBitmapCharacter", (), || match bitmap_font(font) {
        Some(f) => emit(
            &text::bitmap_character(f, character)
                .into_iter()
                .collect::<Vec<_>>(),
        ),
        None => unknown_font("glutBitmapCharacter", font),
    })
}

#[no_mangle]
pub unsafe extern "C" fn glutBitmapString(font: *mut c_void, string: *const c_uchar) {
    let s = unsafe { bytes(string) };
    guarded("glutBitmapString", (), || match bitmap_font(font) {
        Some(f) => emit(&text::bitmap_string(f, s)),
        None => unknown_font("glutBitmapString", font),
    })
}

#[no_mangle]
pub extern "C" fn glutBitmapWidth(font: *mut c_void, character: c_int) -> c_int {
    guarded("glutBitmapWidth", 0, || {
        bitmap_font(font).map_or(0, |f| text::bitmap_width(f, character))
    })
}

#[no_mangle]
pub unsafe extern "C" fn glutBitmapLength(font: *mut c_void, string: *const c_uchar) -> c_int {
    let s = unsafe { bytes(string) };
    guarded("glutBitmapLength", 0, || {
        bitmap_font(font).map_or(0, |f| text::bitmap_length(f, s))
    })
}

#[no_mangle]
pub extern "C" fn glutBitmapHeight(font: *mut c_void) -> c_int {
    guarded("glutBitmapHeight", 0, || {
        bitmap_font(font).map_or(0, |f| f.height)
    })
}

#[no_mangle]
pub extern "C" fn glutStrokeCharacter(font: *mut c_void, character: c_int) {
    guarded("glutStrokeCharacter", (), || match stroke_font(font) {
        Some(f) => emit(&text::stroke_character(f, character)),
        None => unknown_font("glutStrokeCharacter", font),
    })
}

#[no_mangle]
pub unsafe extern "C" fn glutStrokeString(font: *mut c_void, string: *const c_uchar) {
    let s = unsafe { bytes(string) };
    guarded("glutStrokeString", (), || match stroke_font(font) {
        Some(f) => emit(&text::stroke_string(f, s)),
        None => unknown_font("glutStrokeString", font),
    })
}

#[no_mangle]
pub extern "C" fn glutStrokeWidth(font: *mut c_void, character: c_int) -> c_int {
    guarded("glutStrokeWidth", 0, || {
        stroke_font(font).map_or(0, |f| text::stroke_width_rounded(f, character))
    })
}

#[no_mangle]
pub extern "C" fn glutStrokeWidthf(font: *mut c_void, character: c_int) -> GLfloat {
    guarded("glutStrokeWidthf", 0.0, || {
        stroke_font(font).map_or(0.0, |f| text::stroke_width(f, character))
    })
}

#[no_mangle]
pub unsafe extern "C" fn glutStrokeLength(font: *mut c_void, string: *const c_uchar) -> c_int {
    let s = unsafe { bytes(string) };
    guarded("glutStrokeLength", 0, || {
        stroke_font(font).map_or(0, |f| text::stroke_length_rounded(f, s))
    })
}

#[no_mangle]
pub unsafe extern "C" fn glutStrokeLengthf(font: *mut c_void, string: *const c_uchar) -> GLfloat {
    let s = unsafe { bytes(string) };
    guarded("glutStrokeLengthf", 0.0, || {
        stroke_font(font).map_or(0.0, |f| text::stroke_length(f, s))
    })
}

#[no_mangle]
pub extern "C" fn glutStrokeHeight(font: *mut c_void) -> GLfloat {
    guarded("glutStrokeHeight", 0.0, || {
        stroke_font(font).map_or(0.0, |_| STROKE_HEIGHT)
    })
}
