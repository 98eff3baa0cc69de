//! Smaller OpenGL 1.1–1.4 entry points: glRect, glIndex, glSecondaryColor, glDrawBuffer /
//! glReadBuffer, glClearIndex / Stencil / Accum, glLineStipple, glPolygonStipple,
//! glBlendColor / glBlendEquation, glRasterPos, glWindowPos, glClipPlane.
#![allow(non_snake_case)]

use glam::{DVec3, DVec4, Vec3, Vec4};

use super::boundary::{c_slice, c_slice_mut, write_out};
use super::entry::{gl_command, gl_record, gl_record_with, null_pointer, Inside};
use super::gl_vertex::{components, xyzw_fns};
use super::types::*;
use crate::commands::misc::{pack_layout, pack_stipple, unpack_layout, unpack_stipple};
use crate::state::enums::{clip_plane_index, BlendEquation};

// ----- glRect (section 2.10) -----

fn rect(x1: f32, y1: f32, x2: f32, y2: f32) {
    gl_record("glRect", Inside::Forbidden, move |ctx| {
        ctx.rect(x1, y1, x2, y2)
    });
}

/// glRect{d,f,i,s}[v]: two opposite corners, as glVertex2 would take them.
macro_rules! rect_fns {
    ($t:ty: $n:ident $v:ident) => {
        #[no_mangle]
        pub extern "C" fn $n(x1: $t, y1: $t, x2: $t, y2: $t) {
            rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32);
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v(v1: *const $t, v2: *const $t) {
            let a: Option<[$t; 2]> = unsafe { components(v1) };
            let b: Option<[$t; 2]> = unsafe { components(v2) };
            if let (Some([x1, y1]), Some([x2, y2])) = (a, b) {
                $n(x1, y1, x2, y2);
            }
        }
    };
}

rect_fns!(GLdouble: glRectd glRectdv);
rect_fns!(GLfloat: glRectf glRectfv);
rect_fns!(GLint: glRecti glRectiv);
rect_fns!(GLshort: glRects glRectsv);

// ----- glIndex -----

fn index(c: f32) {
    gl_record("glIndex", Inside::Allowed, move |ctx| ok!(ctx.set_index(c)));
}

/// glIndex{d,f,i,s,ub}[v]: the current colour index, converted to float.
macro_rules! index_fns {
    ($t:ty: $n:ident $v:ident) => {
        #[no_mangle]
        pub extern "C" fn $n(c: $t) {
            index(c as f32);
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v(c: *const $t) {
            if let Some([c]) = unsafe { components(c) } {
                $n(c);
            }
        }
    };
}

index_fns!(GLdouble: glIndexd glIndexdv);
index_fns!(GLfloat: glIndexf glIndexfv);
index_fns!(GLint: glIndexi glIndexiv);
index_fns!(GLshort: glIndexs glIndexsv);
index_fns!(GLubyte: glIndexub glIndexubv);

// ----- glSecondaryColor (1.4) -----

fn secondary_color(c: Vec3) {
    gl_record("glSecondaryColor", Inside::Allowed, move |ctx| {
        ok!(ctx.set_secondary_color(c))
    });
}

/// glSecondaryColor3{b,s,i,f,d,ub,us,ui}[v]: integers mapped by table 2.9, as glColor.
macro_rules! secondary_color_fns {
    ($t:ty: $n:ident $v:ident) => {
        #[no_mangle]
        pub extern "C" fn $n(r: $t, g: $t, b: $t) {
            secondary_color(Vec3::new(r.to_unit(), g.to_unit(), b.to_unit()));
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v(v: *const $t) {
            if let Some([r, g, b]) = unsafe { components(v) } {
                $n(r, g, b);
            }
        }
    };
}

secondary_color_fns!(GLbyte: glSecondaryColor3b glSecondaryColor3bv);
secondary_color_fns!(GLshort: glSecondaryColor3s glSecondaryColor3sv);
secondary_color_fns!(GLint: glSecondaryColor3i glSecondaryColor3iv);
secondary_color_fns!(GLfloat: glSecondaryColor3f glSecondaryColor3fv);
secondary_color_fns!(GLdouble: glSecondaryColor3d glSecondaryColor3dv);
secondary_color_fns!(GLubyte: glSecondaryColor3ub glSecondaryColor3ubv);
secondary_color_fns!(GLushort: glSecondaryColor3us glSecondaryColor3usv);
secondary_color_fns!(GLuint: glSecondaryColor3ui glSecondaryColor3uiv);
// EXT_secondary_color's names.
secondary_color_fns!(GLbyte: glSecondaryColor3bEXT glSecondaryColor3bvEXT);
secondary_color_fns!(GLshort: glSecondaryColor3sEXT glSecondaryColor3svEXT);
secondary_color_fns!(GLint: glSecondaryColor3iEXT glSecondaryColor3ivEXT);
secondary_color_fns!(GLfloat: glSecondaryColor3fEXT glSecondaryColor3fvEXT);
secondary_color_fns!(GLdouble: glSecondaryColor3dEXT glSecondaryColor3dvEXT);
secondary_color_fns!(GLubyte: glSecondaryColor3ubEXT glSecondaryColor3ubvEXT);
secondary_color_fns!(GLushort: glSecondaryColor3usEXT glSecondaryColor3usvEXT);
secondary_color_fns!(GLuint: glSecondaryColor3uiEXT glSecondaryColor3uivEXT);

// ----- Colour buffers and clear values of the buffers softgl lacks -----

#[no_mangle]
pub extern "C" fn glDrawBuffer(mode: GLenum) {
    gl_record("glDrawBuffer", Inside::Forbidden, move |ctx| {
        ctx.draw_buffer(mode)
    });
}

#[no_mangle]
pub extern "C" fn glReadBuffer(mode: GLenum) {
    gl_record("glReadBuffer", Inside::Forbidden, move |ctx| {
        ctx.read_buffer(mode)
    });
}

#[no_mangle]
pub extern "C" fn glClearIndex(c: GLfloat) {
    gl_record("glClearIndex", Inside::Forbidden, move |ctx| {
        ok!(ctx.clear_index(c))
    });
}

#[no_mangle]
pub extern "C" fn glClearStencil(s: GLint) {
    gl_record("glClearStencil", Inside::Forbidden, move |ctx| {
        ok!(ctx.clear_stencil(s))
    });
}

#[no_mangle]
pub extern "C" fn glClearAccum(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) {
    gl_record("glClearAccum", Inside::Forbidden, move |ctx| {
        ok!(ctx.clear_accum(Vec4::new(red, green, blue, alpha)))
    });
}

// ----- Stipples -----

#[no_mangle]
pub extern "C" fn glLineStipple(factor: GLint, pattern: GLushort) {
    gl_record("glLineStipple", Inside::Forbidden, move |ctx| {
        ok!(ctx.line_stipple(factor, pattern))
    });
}

/// glPolygonStipple: the 32 × 32 pattern is unpacked now (GL_UNPACK_* state of the call).
#[no_mangle]
pub unsafe extern "C" fn glPolygonStipple(mask: *const GLubyte) {
    gl_record_with("glPolygonStipple", Inside::Forbidden, |ctx| {
        let layout = unpack_layout(&ctx.pixel_store);
        // SAFETY: the application's pattern is laid out as its unpack state says.
        let pattern = unsafe { c_slice(mask, layout.total.max(1)) }
            .map(|src| unpack_stipple(src, &layout))
            .map_err(|e| e.gl("glPolygonStipple's mask"));
        move |ctx| ok!(ctx.polygon_stipple(pattern.clone()?))
    });
}

/// glGetPolygonStipple: packed by the GL_PACK_* state (nothing is written for NULL).
#[no_mangle]
pub unsafe extern "C" fn glGetPolygonStipple(mask: *mut GLubyte) {
    gl_command("glGetPolygonStipple", Inside::Forbidden, |ctx| {
        if mask.is_null() {
            return Ok(());
        }
        let layout = pack_layout(&ctx.pixel_store);
        // SAFETY: the application's buffer holds the pattern as its pack state lays it out.
        let dst = unsafe { c_slice_mut(mask, layout.total) }
            .map_err(|e| e.gl("glGetPolygonStipple's mask"))?;
        ok!(pack_stipple(&ctx.misc.polygon_stipple_mask, &layout, dst))
    });
}

// ----- Blending (1.2 imaging subset, core in 1.4) -----

#[no_mangle]
pub extern "C" fn glBlendColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    gl_record("glBlendColor", Inside::Forbidden, move |ctx| {
        ok!(ctx.blend_color(Vec4::new(red, green, blue, alpha)))
    });
}

#[no_mangle]
pub extern "C" fn glBlendEquation(mode: GLenum) {
    let eq = BlendEquation::from_gl(mode);
    gl_record("glBlendEquation", Inside::Forbidden, move |ctx| {
        ok!(ctx.blend_equation(eq.clone()?))
    });
}

// ----- The raster position (section 2.13) -----

fn raster_pos(p: DVec4) {
    gl_record("glRasterPos", Inside::Forbidden, move |ctx| {
        ok!(ctx.raster_pos(p))
    });
}

// glRasterPos{2,3,4}{s,i,f,d}[v]: missing z is 0, missing w is 1.
xyzw_fns!(raster_pos, GLshort: glRasterPos2s glRasterPos3s glRasterPos4s glRasterPos2sv glRasterPos3sv glRasterPos4sv);
xyzw_fns!(raster_pos, GLint: glRasterPos2i glRasterPos3i glRasterPos4i glRasterPos2iv glRasterPos3iv glRasterPos4iv);
xyzw_fns!(raster_pos, GLfloat: glRasterPos2f glRasterPos3f glRasterPos4f glRasterPos2fv glRasterPos3fv glRasterPos4fv);
xyzw_fns!(raster_pos, GLdouble: glRasterPos2d glRasterPos3d glRasterPos4d glRasterPos2dv glRasterPos3dv glRasterPos4dv);

fn window_pos(p: DVec3) {
    gl_record("glWindowPos", Inside::Forbidden, move |ctx| {
        ok!(ctx.window_pos(p))
    });
}

/// glWindowPos{2,3}{s,i,f,d}[v] (1.4): window coordinates; missing z is 0.
macro_rules! window_pos_fns {
    ($t:ty: $n2:ident $n3:ident $v2:ident $v3:ident) => {
        #[no_mangle]
        pub extern "C" fn $n2(x: $t, y: $t) {
            window_pos(DVec3::new(x as f64, y as f64, 0.0));
        }
        #[no_mangle]
        pub extern "C" fn $n3(x: $t, y: $t, z: $t) {
            window_pos(DVec3::new(x as f64, y as f64, z as f64));
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v2(v: *const $t) {
            if let Some([x, y]) = unsafe { components(v) } {
                $n2(x, y);
            }
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v3(v: *const $t) {
            if let Some([x, y, z]) = unsafe { components(v) } {
                $n3(x, y, z);
            }
        }
    };
}

window_pos_fns!(GLshort: glWindowPos2s glWindowPos3s glWindowPos2sv glWindowPos3sv);
window_pos_fns!(GLint: glWindowPos2i glWindowPos3i glWindowPos2iv glWindowPos3iv);
window_pos_fns!(GLfloat: glWindowPos2f glWindowPos3f glWindowPos2fv glWindowPos3fv);
window_pos_fns!(GLdouble: glWindowPos2d glWindowPos3d glWindowPos2dv glWindowPos3dv);

// ----- User clip planes (section 2.12) -----

/// glClipPlane: transformed to eye coordinates by the modelview current when it runs.
#[no_mangle]
pub unsafe extern "C" fn glClipPlane(plane: GLenum, equation: *const GLdouble) {
    let i = clip_plane_index(plane);
    let eq: Option<[GLdouble; 4]> = unsafe { components(equation) };
    gl_record("glClipPlane", Inside::Forbidden, move |ctx| {
        let i = i.clone()?;
        let eq = eq.ok_or_else(|| null_pointer("glClipPlane's equation"))?;
        ok!(ctx.clip_plane(i, DVec4::from_array(eq)))
    });
}

/// glGetClipPlane: the plane in eye coordinates (nothing is written for NULL).
#[no_mangle]
pub unsafe extern "C" fn glGetClipPlane(plane: GLenum, equation: *mut GLdouble) {
    gl_command("glGetClipPlane", Inside::Forbidden, |ctx| {
        let eq = ctx.clip_plane_equation(clip_plane_index(plane)?).to_array();
        // SAFETY: the application provides room for the plane's four values, or NULL.
        ok!(unsafe { write_out(equation, &eq) })
    });
}
