//! Evaluators (section 5.1): glMap1/2, glGetMap, glMapGrid1/2, glEvalCoord1/2,
//! glEvalPoint1/2, glEvalMesh1/2. The work is in `crate::eval`.
#![allow(non_snake_case)]

use super::boundary::{c_slice, write_out};
use super::entry::{gl_command, gl_record, gl_record_with, Inside};
use super::types::*;
use crate::commands::eval::{MapLayout, MeshMode};
use crate::eval::state::Grid;
use crate::state::get::GetValue;

/// glMap1/glMap2: checked and copied when called (a display list keeps the copy); the
/// errors are raised when the command runs.
///
/// # Safety
/// `points` must hold the values the layout names (the C API's contract).
unsafe fn map<T: Copy + Into<f64>>(
    name: &'static str,
    target: GLenum,
    dimension: usize,
    domains: [[f64; 2]; 2],
    strides: [GLint; 2],
    orders: [GLint; 2],
    points: *const T,
) {
    gl_record_with(name, Inside::Forbidden, |_| {
        let prepared =
            MapLayout::check(target, dimension, domains, strides, orders).and_then(|layout| {
                // SAFETY: the application's array of `extent` values (or NULL: an error).
                let data =
                    unsafe { c_slice(points, layout.extent()) }.map_err(|e| e.gl("points"))?;
                layout.gather(data)
            });
        move |ctx| match &prepared {
            Ok(map) => ctx.load_map(map, dimension),
            Err(e) => Err(e.clone()),
        }
    });
}

#[no_mangle]
pub unsafe extern "C" fn glMap1f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    stride: GLint,
    order: GLint,
    points: *const GLfloat,
) {
    let domains = [[u1 as f64, u2 as f64], [0.0, 1.0]];
    // SAFETY: the caller's contract.
    let (strides, orders) = ([stride, 0], [order, 1]);
    unsafe { map("glMap1f", target, 1, domains, strides, orders, points) }
}

#[no_mangle]
pub unsafe extern "C" fn glMap1d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    stride: GLint,
    order: GLint,
    points: *const GLdouble,
) {
    let domains = [[u1, u2], [0.0, 1.0]];
    // SAFETY: the caller's contract.
    let (strides, orders) = ([stride, 0], [order, 1]);
    unsafe { map("glMap1d", target, 1, domains, strides, orders, points) }
}

#[no_mangle]
#[allow(clippy::too_many_arguments)] // glMap2's own signature
pub unsafe extern "C" fn glMap2f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    ustride: GLint,
    uorder: GLint,
    v1: GLfloat,
    v2: GLfloat,
    vstride: GLint,
    vorder: GLint,
    points: *const GLfloat,
) {
    let domains = [[u1 as f64, u2 as f64], [v1 as f64, v2 as f64]];
    let (strides, orders) = ([ustride, vstride], [uorder, vorder]);
    // SAFETY: the caller's contract.
    unsafe { map("glMap2f", target, 2, domains, strides, orders, points) }
}

#[no_mangle]
#[allow(clippy::too_many_arguments)] // glMap2's own signature
pub unsafe extern "C" fn glMap2d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    ustride: GLint,
    uorder: GLint,
    v1: GLdouble,
    v2: GLdouble,
    vstride: GLint,
    vorder: GLint,
    points: *const GLdouble,
) {
    let domains = [[u1, u2], [v1, v2]];
    let (strides, orders) = ([ustride, vstride], [uorder, vorder]);
    // SAFETY: the caller's contract.
    unsafe { map("glMap2d", target, 2, domains, strides, orders, points) }
}

/// glGetMap{f,d,i}v: `convert` turns the value into the entry point's type.
fn get_map<T: Copy>(
    name: &'static str,
    target: GLenum,
    query: GLenum,
    out: *mut T,
    convert: fn(&GetValue) -> Vec<T>,
) {
    gl_command(name, Inside::Forbidden, |ctx| {
        let values = convert(&ctx.get_map(target, query)?);
        // SAFETY: room for the query's values (the C API's contract), or NULL.
        unsafe { write_out(out, &values) };
        Ok(())
    });
}

#[no_mangle]
pub unsafe extern "C" fn glGetMapfv(target: GLenum, query: GLenum, v: *mut GLfloat) {
    get_map("glGetMapfv", target, query, v, GetValue::as_floats);
}

#[no_mangle]
pub unsafe extern "C" fn glGetMapdv(target: GLenum, query: GLenum, v: *mut GLdouble) {
    get_map("glGetMapdv", target, query, v, GetValue::as_doubles);
}

#[no_mangle]
pub unsafe extern "C" fn glGetMapiv(target: GLenum, query: GLenum, v: *mut GLint) {
    get_map("glGetMapiv", target, query, v, GetValue::as_ints);
}

fn grid(segments: GLint, start: f64, end: f64) -> Grid {
    Grid {
        segments,
        start,
        end,
    }
}

#[no_mangle]
pub extern "C" fn glMapGrid1f(un: GLint, u1: GLfloat, u2: GLfloat) {
    glMapGrid1d(un, u1 as f64, u2 as f64);
}

#[no_mangle]
pub extern "C" fn glMapGrid1d(un: GLint, u1: GLdouble, u2: GLdouble) {
    let g = grid(un, u1, u2);
    gl_record("glMapGrid1", Inside::Forbidden, move |ctx| ctx.map_grid1(g));
}

#[no_mangle]
pub extern "C" fn glMapGrid2f(
    un: GLint,
    u1: GLfloat,
    u2: GLfloat,
    vn: GLint,
    v1: GLfloat,
    v2: GLfloat,
) {
    glMapGrid2d(un, u1 as f64, u2 as f64, vn, v1 as f64, v2 as f64);
}

#[no_mangle]
pub extern "C" fn glMapGrid2d(
    un: GLint,
    u1: GLdouble,
    u2: GLdouble,
    vn: GLint,
    v1: GLdouble,
    v2: GLdouble,
) {
    let (gu, gv) = (grid(un, u1, u2), grid(vn, v1, v2));
    gl_record("glMapGrid2", Inside::Forbidden, move |ctx| {
        ctx.map_grid2(gu, gv)
    });
}

fn eval_coord1(u: f64) {
    gl_record("glEvalCoord1", Inside::Allowed, move |ctx| {
        ctx.eval_coord1(u);
        Ok(())
    });
}

fn eval_coord2(u: f64, v: f64) {
    gl_record("glEvalCoord2", Inside::Allowed, move |ctx| {
        ctx.eval_coord2(u, v);
        Ok(())
    });
}

#[no_mangle]
pub extern "C" fn glEvalCoord1f(u: GLfloat) {
    eval_coord1(u as f64);
}

#[no_mangle]
pub extern "C" fn glEvalCoord1d(u: GLdouble) {
    eval_coord1(u);
}

#[no_mangle]
pub unsafe extern "C" fn glEvalCoord1fv(u: *const GLfloat) {
    // SAFETY: one value, or NULL (nothing happens).
    if let Some([u]) = unsafe { super::gl_vertex::components(u) } {
        eval_coord1(u as f64);
    }
}

#[no_mangle]
pub unsafe extern "C" fn glEvalCoord1dv(u: *const GLdouble) {
    // SAFETY: one value, or NULL (nothing happens).
    if let Some([u]) = unsafe { super::gl_vertex::components(u) } {
        eval_coord1(u);
    }
}

#[no_mangle]
pub extern "C" fn glEvalCoord2f(u: GLfloat, v: GLfloat) {
    eval_coord2(u as f64, v as f64);
}

#[no_mangle]
pub extern "C" fn glEvalCoord2d(u: GLdouble, v: GLdouble) {
    eval_coord2(u, v);
}

#[no_mangle]
pub unsafe extern "C" fn glEvalCoord2fv(u: *const GLfloat) {
    // SAFETY: two values, or NULL (nothing happens).
    if let Some([u, v]) = unsafe { super::gl_vertex::components(u) } {
        eval_coord2(u as f64, v as f64);
    }
}

#[no_mangle]
pub unsafe extern "C" fn glEvalCoord2dv(u: *const GLdouble) {
    // SAFETY: two values, or NULL (nothing happens).
    if let Some([u, v]) = unsafe { super::gl_vertex::components(u) } {
        eval_coord2(u, v);
    }
}

#[no_mangle]
pub extern "C" fn glEvalPoint1(i: GLint) {
    gl_record("glEvalPoint1", Inside::Allowed, move |ctx| {
        ctx.eval_point1(i);
        Ok(())
    });
}

#[no_mangle]
pub extern "C" fn glEvalPoint2(i: GLint, j: GLint) {
    gl_record("glEvalPoint2", Inside::Allowed, move |ctx| {
        ctx.eval_point2(i, j);
        Ok(())
    });
}

#[no_mangle]
pub extern "C" fn glEvalMesh1(mode: GLenum, i1: GLint, i2: GLint) {
    let mode = MeshMode::from_gl(mode);
    gl_record("glEvalMesh1", Inside::Forbidden, move |ctx| {
        ctx.eval_mesh1(mode.clone()?, i1, i2)
    });
}

#[no_mangle]
pub extern "C" fn glEvalMesh2(mode: GLenum, i1: GLint, i2: GLint, j1: GLint, j2: GLint) {
    let mode = MeshMode::from_gl(mode);
    gl_record("glEvalMesh2", Inside::Forbidden, move |ctx| {
        ctx.eval_mesh2(mode.clone()?, i1, i2, j1, j2)
    });
}
