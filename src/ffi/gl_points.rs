//! Point parameters (1.4): glPointParameter{f,i}[v], and the ARB_point_parameters /
//! EXT_point_parameters names.
#![allow(non_snake_case)]

use super::entry::{gl_record, read_array, Inside};
use super::types::*;
use crate::gl::GL_POINT_DISTANCE_ATTENUATION;

/// Records glPointParameter with its values read (three for the attenuation, else one).
fn point_parameter(name: &'static str, pname: GLenum, v: Option<Vec<f32>>, scalar: bool) {
    gl_record(name, Inside::Forbidden, move |ctx| match &v {
        Some(v) => ctx.point_parameter(pname, v, scalar),
        None => Err(super::entry::null_pointer("glPointParameter's params")),
    });
}

/// The values a vector form reads at `params`.
unsafe fn values<T: Copy + Into<f64>>(pname: GLenum, params: *const T) -> Option<Vec<f32>> {
    let v: Option<Vec<f64>> = if pname == GL_POINT_DISTANCE_ATTENUATION {
        // SAFETY: the attenuation is three values.
        unsafe { read_array::<T, 3>(params) }.map(|a| a.iter().map(|&x| x.into()).collect())
    } else {
        // SAFETY: every other point parameter is one value.
        unsafe { read_array::<T, 1>(params) }.map(|a| vec![a[0].into()])
    };
    v.map(|v| v.into_iter().map(|x| x as f32).collect())
}

#[no_mangle]
pub extern "C" fn glPointParameterf(pname: GLenum, param: GLfloat) {
    point_parameter("glPointParameterf", pname, Some(vec![param]), true);
}

#[no_mangle]
pub extern "C" fn glPointParameteri(pname: GLenum, param: GLint) {
    point_parameter("glPointParameteri", pname, Some(vec![param as f32]), true);
}

#[no_mangle]
pub unsafe extern "C" fn glPointParameterfv(pname: GLenum, params: *const GLfloat) {
    let v = unsafe { values(pname, params) };
    point_parameter("glPointParameterfv", pname, v, false);
}

#[no_mangle]
pub unsafe extern "C" fn glPointParameteriv(pname: GLenum, params: *const GLint) {
    let v = unsafe { values(pname, params) };
    point_parameter("glPointParameteriv", pname, v, false);
}

#[no_mangle]
pub extern "C" fn glPointParameterfARB(pname: GLenum, param: GLfloat) {
    glPointParameterf(pname, param);
}

#[no_mangle]
pub unsafe extern "C" fn glPointParameterfvARB(pname: GLenum, params: *const GLfloat) {
    unsafe { glPointParameterfv(pname, params) };
}

#[no_mangle]
pub extern "C" fn glPointParameterfEXT(pname: GLenum, param: GLfloat) {
    glPointParameterf(pname, param);
}

#[no_mangle]
pub unsafe extern "C" fn glPointParameterfvEXT(pname: GLenum, params: *const GLfloat) {
    unsafe { glPointParameterfv(pname, params) };
}
