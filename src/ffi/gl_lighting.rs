//! Lighting entry points (section 2.14): glLight*, glMaterial*, glLightModel*,
//! glColorMaterial, glGetLight*, glGetMaterial*.
//!
//! Each decodes its enums and reads its array here (how many values depends on the pname),
//! then hands typed values to `LightingState`. Decoding errors are kept in the recorded
//! command and reported when it runs, as GL does for commands in display lists.
#![allow(non_snake_case)]

use glam::Vec4;

use super::boundary::{read_array, write_out};
use super::entry::{gl_command, gl_record, null_pointer, Inside};
use super::types::*;
use crate::context::Context;
use crate::error::GlResult;
use crate::lighting::params::{
    ColorMaterialMode, LightModelParam, LightModelPname, LightParam, LightPname, MaterialParam,
    MaterialPname,
};
use crate::lighting::state::Side;
use crate::state::enums::{light_index, Face};
use crate::state::get::GetValue;

/// Reads the first `count` (1, 3 or 4) values of a parameter array; None for NULL.
unsafe fn read_params<T: Copy + Default>(ptr: *const T, count: usize) -> Option<[T; 4]> {
    let mut out = [T::default(); 4];
    // SAFETY: the caller passes an array of at least `count` values (the C API's contract).
    unsafe {
        match count {
            1 => out[..1].copy_from_slice(&read_array::<T, 1>(ptr)?),
            3 => out[..3].copy_from_slice(&read_array::<T, 3>(ptr)?),
            _ => out = read_array::<T, 4>(ptr)?,
        }
    }
    Some(out)
}

/// Integer parameters: colours map the integer range onto [−1, 1] (spec 2.14: (2c + 1) /
/// (2³² − 1)); positions, directions, exponents, cutoffs and attenuations convert directly.
fn int_params(v: [GLint; 4], is_color: bool) -> [f32; 4] {
    v.map(|x| if is_color { x.to_unit() } else { x as f32 })
}

// ----- glLight -----

fn light(ctx: &mut Context, decoded: &GlResult<(usize, LightParam)>) -> GlResult {
    let (i, p) = decoded.clone()?;
    // Positions and spot directions are transformed by the modelview current now.
    let modelview = *ctx.transform.modelview();
    ctx.lighting.set_light(i, p, &modelview)
}

fn record_light(name: &'static str, decoded: GlResult<(usize, LightParam)>) {
    gl_record(name, Inside::Forbidden, move |ctx| light(ctx, &decoded));
}

#[no_mangle]
pub extern "C" fn glLightf(light: GLenum, pname: GLenum, param: GLfloat) {
    let decoded = light_index(light).and_then(|i| {
        Ok((
            i,
            LightParam::from_floats(LightPname::scalar_from_gl(pname)?, &[param]),
        ))
    });
    record_light("glLightf", decoded);
}

#[no_mangle]
pub extern "C" fn glLighti(light: GLenum, pname: GLenum, param: GLint) {
    let decoded = light_index(light).and_then(|i| {
        Ok((
            i,
            LightParam::from_floats(LightPname::scalar_from_gl(pname)?, &[param as f32]),
        ))
    });
    record_light("glLighti", decoded);
}

#[no_mangle]
pub unsafe extern "C" fn glLightfv(light: GLenum, pname: GLenum, params: *const GLfloat) {
    let decoded = light_index(light).and_then(|i| {
        let p = LightPname::from_gl(pname)?;
        let v = unsafe { read_params(params, p.count()) }
            .ok_or_else(|| null_pointer("glLightfv params"))?;
        Ok((i, LightParam::from_floats(p, &v)))
    });
    record_light("glLightfv", decoded);
}

#[no_mangle]
pub unsafe extern "C" fn glLightiv(light: GLenum, pname: GLenum, params: *const GLint) {
    let decoded = light_index(light).and_then(|i| {
        let p = LightPname::from_gl(pname)?;
        let v = unsafe { read_params(params, p.count()) }
            .ok_or_else(|| null_pointer("glLightiv params"))?;
        Ok((i, LightParam::from_floats(p, &int_params(v, p.is_color()))))
    });
    record_light("glLightiv", decoded);
}

fn get_light(ctx: &mut Context, light: GLenum, pname: GLenum) -> GlResult<GetValue> {
    let i = light_index(light)?;
    ctx.lighting.get_light(i, LightPname::from_gl(pname)?)
}

#[no_mangle]
pub unsafe extern "C" fn glGetLightfv(light: GLenum, pname: GLenum, params: *mut GLfloat) {
    gl_command("glGetLightfv", Inside::Forbidden, |ctx| {
        let v = get_light(ctx, light, pname)?.as_floats();
        unsafe { write_out(params, &v) };
        Ok(())
    });
}

#[no_mangle]
pub unsafe extern "C" fn glGetLightiv(light: GLenum, pname: GLenum, params: *mut GLint) {
    gl_command("glGetLightiv", Inside::Forbidden, |ctx| {
        // Colours: the inverse of the integer mapping; the rest rounded to the nearest integer.
        let v = get_light(ctx, light, pname)?.as_ints();
        unsafe { write_out(params, &v) };
        Ok(())
    });
}

// ----- glMaterial -----

fn material(ctx: &mut Context, decoded: &GlResult<(Face, MaterialParam)>) -> GlResult {
    let (face, p) = decoded.clone()?;
    p.validate()?;
    // Inside glBegin/glEnd the vertices so far are shaded with the material they had.
    ctx.flush_shading();
    ctx.lighting.set_material(face, p)
}

fn record_material(name: &'static str, decoded: GlResult<(Face, MaterialParam)>) {
    gl_record(name, Inside::Allowed, move |ctx| material(ctx, &decoded));
}

#[no_mangle]
pub extern "C" fn glMaterialf(face: GLenum, pname: GLenum, param: GLfloat) {
    let decoded = Face::from_gl(face).and_then(|f| {
        Ok((
            f,
            MaterialParam::from_floats(MaterialPname::scalar_from_gl(pname)?, &[param]),
        ))
    });
    record_material("glMaterialf", decoded);
}

#[no_mangle]
pub extern "C" fn glMateriali(face: GLenum, pname: GLenum, param: GLint) {
    let decoded = Face::from_gl(face).and_then(|f| {
        Ok((
            f,
            MaterialParam::from_floats(MaterialPname::scalar_from_gl(pname)?, &[param as f32]),
        ))
    });
    record_material("glMateriali", decoded);
}

#[no_mangle]
pub unsafe extern "C" fn glMaterialfv(face: GLenum, pname: GLenum, params: *const GLfloat) {
    let decoded = Face::from_gl(face).and_then(|f| {
        let p = MaterialPname::from_gl(pname)?;
        let v = unsafe { read_params(params, p.count()) }
            .ok_or_else(|| null_pointer("glMaterialfv params"))?;
        Ok((f, MaterialParam::from_floats(p, &v)))
    });
    record_material("glMaterialfv", decoded);
}

#[no_mangle]
pub unsafe extern "C" fn glMaterialiv(face: GLenum, pname: GLenum, params: *const GLint) {
    let decoded = Face::from_gl(face).and_then(|f| {
        let p = MaterialPname::from_gl(pname)?;
        let v = unsafe { read_params(params, p.count()) }
            .ok_or_else(|| null_pointer("glMaterialiv params"))?;
        Ok((
            f,
            MaterialParam::from_floats(p, &int_params(v, p.is_color())),
        ))
    });
    record_material("glMaterialiv", decoded);
}

fn get_material(ctx: &mut Context, face: GLenum, pname: GLenum) -> GlResult<GetValue> {
    let side = Side::from_gl(face)?;
    ctx.lighting
        .get_material(side, MaterialPname::query_from_gl(pname)?)
}

#[no_mangle]
pub unsafe extern "C" fn glGetMaterialfv(face: GLenum, pname: GLenum, params: *mut GLfloat) {
    gl_command("glGetMaterialfv", Inside::Forbidden, |ctx| {
        let v = get_material(ctx, face, pname)?.as_floats();
        unsafe { write_out(params, &v) };
        Ok(())
    });
}

#[no_mangle]
pub unsafe extern "C" fn glGetMaterialiv(face: GLenum, pname: GLenum, params: *mut GLint) {
    gl_command("glGetMaterialiv", Inside::Forbidden, |ctx| {
        let v = get_material(ctx, face, pname)?.as_ints();
        unsafe { write_out(params, &v) };
        Ok(())
    });
}

// ----- glLightModel, glColorMaterial -----

fn record_light_model(name: &'static str, decoded: GlResult<LightModelParam>) {
    gl_record(name, Inside::Forbidden, move |ctx| {
        ctx.lighting.set_light_model(decoded.clone()?);
        Ok(())
    });
}

#[no_mangle]
pub extern "C" fn glLightModelf(pname: GLenum, param: GLfloat) {
    let decoded = LightModelPname::scalar_from_gl(pname)
        .and_then(|p| LightModelParam::from_floats(p, &[param]));
    record_light_model("glLightModelf", decoded);
}

#[no_mangle]
pub extern "C" fn glLightModeli(pname: GLenum, param: GLint) {
    let decoded = LightModelPname::scalar_from_gl(pname)
        .and_then(|p| LightModelParam::from_ints(p, &[param], Vec4::ZERO));
    record_light_model("glLightModeli", decoded);
}

#[no_mangle]
pub unsafe extern "C" fn glLightModelfv(pname: GLenum, params: *const GLfloat) {
    let decoded = LightModelPname::from_gl(pname).and_then(|p| {
        let v = unsafe { read_params(params, p.count()) }
            .ok_or_else(|| null_pointer("glLightModelfv params"))?;
        LightModelParam::from_floats(p, &v)
    });
    record_light_model("glLightModelfv", decoded);
}

#[no_mangle]
pub unsafe extern "C" fn glLightModeliv(pname: GLenum, params: *const GLint) {
    let decoded = LightModelPname::from_gl(pname).and_then(|p| {
        let v = unsafe { read_params(params, p.count()) }
            .ok_or_else(|| null_pointer("glLightModeliv params"))?;
        LightModelParam::from_ints(p, &v, Vec4::from_array(int_params(v, true)))
    });
    record_light_model("glLightModeliv", decoded);
}

#[no_mangle]
pub extern "C" fn glColorMaterial(face: GLenum, mode: GLenum) {
    let decoded = Face::from_gl(face).and_then(|f| Ok((f, ColorMaterialMode::from_gl(mode)?)));
    gl_record("glColorMaterial", Inside::Forbidden, move |ctx| {
        let (face, mode) = decoded.clone()?;
        ctx.lighting.set_color_material(face, mode);
        Ok(())
    });
}
