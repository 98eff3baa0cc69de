//! The GLU entry points (include/GL/glu.h). The work is in `crate::glu`; here are the C
//! pointers, the quadric handles, and [`GlEmitter`], which sends what GLU generates to the
//! GL entry points exactly as Mesa's libGLU calls them.
#![allow(non_snake_case)]

use super::boundary::{guard, guarded, read_array, write_out};
use super::types::*;
use crate::glu::{self, Emit, Quadric, QuadricError};

/// Immediate-mode output into the current GL context: glBegin, glNormal3f, glTexCoord2f,
/// glVertex3f, glEnd (so display lists record GLU shapes as they would Mesa's).
pub struct GlEmitter;

impl Emit for GlEmitter {
    fn begin(&mut self, mode: u32) {
        super::glBegin(mode);
    }
    fn end(&mut self) {
        super::glEnd();
    }
    fn normal(&mut self, n: [f32; 3]) {
        super::glNormal3f(n[0], n[1], n[2]);
    }
    fn tex_coord(&mut self, st: [f32; 2]) {
        super::glTexCoord2f(st[0], st[1]);
    }
    fn vertex(&mut self, v: [f32; 3]) {
        super::glVertex3f(v[0], v[1], v[2]);
    }
}

// ---- Matrices -----------------------------------------------------------------------

#[no_mangle]
pub extern "C" fn gluOrtho2D(left: GLdouble, right: GLdouble, bottom: GLdouble, top: GLdouble) {
    guard("gluOrtho2D", || {
        super::glOrtho(left, right, bottom, top, -1.0, 1.0)
    });
}

#[no_mangle]
pub extern "C" fn gluPerspective(
    fovy: GLdouble,
    aspect: GLdouble,
    z_near: GLdouble,
    z_far: GLdouble,
) {
    guard("gluPerspective", || {
        if let Some(m) = glu::matrix::perspective(fovy, aspect, z_near, z_far) {
            // SAFETY: 16 doubles.
            unsafe { super::glMultMatrixd(m.as_ptr()) };
        }
    })
}

#[no_mangle]
#[allow(clippy::too_many_arguments)] // gluLookAt's own signature
pub extern "C" fn gluLookAt(
    eye_x: GLdouble,
    eye_y: GLdouble,
    eye_z: GLdouble,
    center_x: GLdouble,
    center_y: GLdouble,
    center_z: GLdouble,
    up_x: GLdouble,
    up_y: GLdouble,
    up_z: GLdouble,
) {
    guard("gluLookAt", || {
        let view = glu::matrix::look_at(
            [eye_x, eye_y, eye_z],
            [center_x, center_y, center_z],
            [up_x, up_y, up_z],
        );
        // SAFETY: 16 floats.
        unsafe { super::glMultMatrixf(view.rotation.as_ptr()) };
        let [x, y, z] = view.translation;
        super::glTranslated(x, y, z);
    })
}

#[no_mangle]
pub unsafe extern "C" fn gluPickMatrix(
    x: GLdouble,
    y: GLdouble,
    del_x: GLdouble,
    del_y: GLdouble,
    viewport: *mut GLint,
) {
    guard("gluPickMatrix", || {
        // SAFETY: four GLints, or NULL.
        let Some(viewport) = (unsafe { read_array::<GLint, 4>(viewport) }) else {
            return;
        };
        if let Some(([tx, ty, tz], [sx, sy, sz])) = glu::matrix::pick(x, y, del_x, del_y, viewport)
        {
            super::glTranslatef(tx, ty, tz);
            super::glScalef(sx, sy, sz);
        }
    })
}

// ---- Projection ---------------------------------------------------------------------

/// The matrices and viewport of gluProject/gluUnProject, or None if a pointer is NULL.
unsafe fn read_transform(
    model: *const GLdouble,
    proj: *const GLdouble,
    view: *const GLint,
) -> Option<([f64; 16], [f64; 16], [i32; 4])> {
    // SAFETY: 16, 16 and 4 values (or NULL), as glu.h documents.
    unsafe {
        Some((
            read_array::<GLdouble, 16>(model)?,
            read_array::<GLdouble, 16>(proj)?,
            read_array::<GLint, 4>(view)?,
        ))
    }
}

/// Stores `values` through the out-pointers (NULL ones are skipped).
unsafe fn write_outs<const N: usize>(outs: [*mut GLdouble; N], values: [f64; N]) {
    for (p, v) in outs.into_iter().zip(values) {
        // SAFETY: a valid out-pointer from the caller, or NULL.
        unsafe { write_out(p, &[v]) };
    }
}

#[no_mangle]
pub unsafe extern "C" fn gluProject(
    obj_x: GLdouble,
    obj_y: GLdouble,
    obj_z: GLdouble,
    model: *const GLdouble,
    proj: *const GLdouble,
    view: *const GLint,
    win_x: *mut GLdouble,
    win_y: *mut GLdouble,
    win_z: *mut GLdouble,
) -> GLint {
    guard("gluProject", || {
        let Some((m, p, v)) = (unsafe { read_transform(model, proj, view) }) else {
            return GL_FALSE as GLint;
        };
        match glu::project::project([obj_x, obj_y, obj_z], &m, &p, v) {
            Some(win) => {
                unsafe { write_outs([win_x, win_y, win_z], win) };
                GL_TRUE as GLint
            }
            None => GL_FALSE as GLint,
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn gluUnProject(
    win_x: GLdouble,
    win_y: GLdouble,
    win_z: GLdouble,
    model: *const GLdouble,
    proj: *const GLdouble,
    view: *const GLint,
    obj_x: *mut GLdouble,
    obj_y: *mut GLdouble,
    obj_z: *mut GLdouble,
) -> GLint {
    guard("gluUnProject", || {
        let Some((m, p, v)) = (unsafe { read_transform(model, proj, view) }) else {
            return GL_FALSE as GLint;
        };
        match glu::project::unproject([win_x, win_y, win_z], &m, &p, v) {
            Some(obj) => {
                unsafe { write_outs([obj_x, obj_y, obj_z], obj) };
                GL_TRUE as GLint
            }
            None => GL_FALSE as GLint,
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn gluUnProject4(
    win_x: GLdouble,
    win_y: GLdouble,
    win_z: GLdouble,
    clip_w: GLdouble,
    model: *const GLdouble,
    proj: *const GLdouble,
    view: *const GLint,
    near_val: GLdouble,
    far_val: GLdouble,
    obj_x: *mut GLdouble,
    obj_y: *mut GLdouble,
    obj_z: *mut GLdouble,
    obj_w: *mut GLdouble,
) -> GLint {
    guard("gluUnProject4", || {
        let Some((m, p, v)) = (unsafe { read_transform(model, proj, view) }) else {
            return GL_FALSE as GLint;
        };
        let win = [win_x, win_y, win_z];
        match glu::project::unproject4(win, clip_w, &m, &p, v, near_val, far_val) {
            Some(obj) => {
                unsafe { write_outs([obj_x, obj_y, obj_z, obj_w], obj) };
                GL_TRUE as GLint
            }
            None => GL_FALSE as GLint,
        }
    })
}

// ---- Strings ------------------------------------------------------------------------

fn c_string(s: Option<&'static [u8]>) -> *const GLubyte {
    s.map_or(std::ptr::null(), |s| s.as_ptr())
}

#[no_mangle]
pub extern "C" fn gluErrorString(error: GLenum) -> *const GLubyte {
    guard("gluErrorString", || {
        c_string(glu::strings::error_string(error))
    })
}

#[no_mangle]
pub extern "C" fn gluGetString(name: GLenum) -> *const GLubyte {
    guard("gluGetString", || c_string(glu::strings::get_string(name)))
}

// ---- Quadrics -----------------------------------------------------------------------

/// What a `GLUquadric *` points to.
pub type GLUquadric = Quadric;

#[no_mangle]
pub extern "C" fn gluNewQuadric() -> *mut GLUquadric {
    guard("gluNewQuadric", || {
        Box::into_raw(Box::new(Quadric::default()))
    })
}

#[no_mangle]
pub unsafe extern "C" fn gluDeleteQuadric(quad: *mut GLUquadric) {
    guard("gluDeleteQuadric", || {
        if !quad.is_null() {
            // SAFETY: quadrics come from gluNewQuadric (Box::into_raw) and are deleted once.
            drop(unsafe { Box::from_raw(quad) });
        }
    })
}

/// Runs `f` on the quadric behind `quad` (nothing for NULL) and reports its error, if any,
/// to the quadric's GLU_ERROR callback.
unsafe fn with_quadric(
    name: &str,
    quad: *mut GLUquadric,
    f: impl FnOnce(&mut Quadric) -> Result<(), QuadricError>,
) {
    if quad.is_null() {
        return;
    }
    // SAFETY: a live quadric from gluNewQuadric.
    let q = unsafe { &mut *quad };
    // The error callback is the program's: it runs outside the boundary (C cannot unwind).
    if let Err(e) = guarded(name, Ok(()), || f(q)) {
        if let Some(callback) = q.error_callback {
            callback(e.code());
        }
    }
}

#[no_mangle]
pub unsafe extern "C" fn gluQuadricCallback(
    quad: *mut GLUquadric,
    which: GLenum,
    callback: Option<extern "C" fn(GLenum)>,
) {
    unsafe {
        with_quadric("gluQuadricCallback", quad, |q| {
            if which != crate::gl::GLU_ERROR {
                return Err(QuadricError::InvalidEnum);
            }
            q.error_callback = callback;
            Ok(())
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn gluQuadricDrawStyle(quad: *mut GLUquadric, draw: GLenum) {
    unsafe { with_quadric("gluQuadricDrawStyle", quad, |q| q.set_draw_style(draw)) }
}

#[no_mangle]
pub unsafe extern "C" fn gluQuadricNormals(quad: *mut GLUquadric, normal: GLenum) {
    unsafe { with_quadric("gluQuadricNormals", quad, |q| q.set_normals(normal)) }
}

#[no_mangle]
pub unsafe extern "C" fn gluQuadricOrientation(quad: *mut GLUquadric, orientation: GLenum) {
    unsafe {
        with_quadric("gluQuadricOrientation", quad, |q| {
            q.set_orientation(orientation)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn gluQuadricTexture(quad: *mut GLUquadric, texture: GLboolean) {
    unsafe {
        with_quadric("gluQuadricTexture", quad, |q| {
            q.texture = texture != 0;
            Ok(())
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn gluSphere(
    quad: *mut GLUquadric,
    radius: GLdouble,
    slices: GLint,
    stacks: GLint,
) {
    unsafe {
        with_quadric("gluSphere", quad, |q| {
            glu::sphere::sphere(q, radius, slices, stacks, &mut GlEmitter)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn gluCylinder(
    quad: *mut GLUquadric,
    base: GLdouble,
    top: GLdouble,
    height: GLdouble,
    slices: GLint,
    stacks: GLint,
) {
    unsafe {
        with_quadric("gluCylinder", quad, |q| {
            glu::cylinder::cylinder(q, base, top, height, slices, stacks, &mut GlEmitter)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn gluDisk(
    quad: *mut GLUquadric,
    inner: GLdouble,
    outer: GLdouble,
    slices: GLint,
    loops: GLint,
) {
    unsafe {
        with_quadric("gluDisk", quad, |q| {
            glu::disk::disk(q, inner, outer, slices, loops, &mut GlEmitter)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn gluPartialDisk(
    quad: *mut GLUquadric,
    inner: GLdouble,
    outer: GLdouble,
    slices: GLint,
    loops: GLint,
    start: GLdouble,
    sweep: GLdouble,
) {
    unsafe {
        with_quadric("gluPartialDisk", quad, |q| {
            glu::disk::partial_disk(q, inner, outer, slices, loops, start, sweep, &mut GlEmitter)
        })
    }
}
