//! glFog (section 3.10) and the fog coordinate (1.4: glFogCoord{f,d}[v] and their EXT names;
//! glFogCoordPointer is with the other arrays).
#![allow(non_snake_case)]

use glam::Vec4;

use super::entry::{gl_record, read_array, Inside};
use super::types::*;
use crate::error::GlError;
use crate::gl::*;
use crate::state::fog::FogParam;

/// A scalar glFog parameter (GL_FOG_COLOR needs the vector forms).
fn scalar(pname: GLenum, v: f64) -> Result<FogParam, GlError> {
    Ok(match pname {
        GL_FOG_MODE => FogParam::Mode(v as u32),
        GL_FOG_DENSITY => FogParam::Density(v as f32),
        GL_FOG_START => FogParam::Start(v as f32),
        GL_FOG_END => FogParam::End(v as f32),
        GL_FOG_INDEX => FogParam::Index(v as f32),
        GL_FOG_COORDINATE_SOURCE => FogParam::Source(v as u32),
        _ => return Err(GlError::bad_enum("scalar glFog parameter", pname)),
    })
}

fn fog(name: &'static str, p: Result<FogParam, GlError>) {
    gl_record(name, Inside::Forbidden, move |ctx| {
        ctx.fragment.fog.set(p.clone()?)
    });
}

#[no_mangle]
pub extern "C" fn glFogf(pname: GLenum, param: GLfloat) {
    fog("glFogf", scalar(pname, param as f64));
}

#[no_mangle]
pub extern "C" fn glFogi(pname: GLenum, param: GLint) {
    fog("glFogi", scalar(pname, param as f64));
}

#[no_mangle]
pub unsafe extern "C" fn glFogfv(pname: GLenum, params: *const GLfloat) {
    let p = if pname == GL_FOG_COLOR {
        // SAFETY: GL_FOG_COLOR takes four values.
        unsafe { read_array::<GLfloat, 4>(params) }
            .map(|c| FogParam::Color(Vec4::from_array(c)))
            .ok_or_else(|| super::entry::null_pointer("glFogfv's params"))
    } else {
        unsafe { read_array::<GLfloat, 1>(params) }
            .ok_or_else(|| super::entry::null_pointer("glFogfv's params"))
            .and_then(|[v]| scalar(pname, v as f64))
    };
    fog("glFogfv", p);
}

#[no_mangle]
pub unsafe extern "C" fn glFogiv(pname: GLenum, params: *const GLint) {
    let p = if pname == GL_FOG_COLOR {
        // SAFETY: GL_FOG_COLOR takes four values, mapped as integer colours are.
        unsafe { read_array::<GLint, 4>(params) }
            .map(|c| FogParam::Color(Vec4::from_array(c.map(ColorComponent::to_unit))))
            .ok_or_else(|| super::entry::null_pointer("glFogiv's params"))
    } else {
        unsafe { read_array::<GLint, 1>(params) }
            .ok_or_else(|| super::entry::null_pointer("glFogiv's params"))
            .and_then(|[v]| scalar(pname, v as f64))
    };
    fog("glFogiv", p);
}

// ----- glFogCoord (1.4): the current fog coordinate, recorded in display lists -----

fn fog_coord(c: f32) {
    gl_record("glFogCoord", Inside::Allowed, move |ctx| {
        ok!(ctx.current.fog_coord = c)
    });
}

/// glFogCoord{f,d}[v] under the names given.
macro_rules! fog_coord_fns {
    ($t:ty: $n:ident $v:ident) => {
        #[no_mangle]
        pub extern "C" fn $n(coord: $t) {
            fog_coord(coord as f32);
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v(coord: *const $t) {
            // SAFETY: one value, or NULL (ignored, as the other vector forms do).
            if let Some([c]) = unsafe { read_array::<$t, 1>(coord) } {
                $n(c);
            }
        }
    };
}

fog_coord_fns!(GLfloat: glFogCoordf glFogCoordfv);
fog_coord_fns!(GLdouble: glFogCoordd glFogCoorddv);
fog_coord_fns!(GLfloat: glFogCoordfEXT glFogCoordfvEXT);
fog_coord_fns!(GLdouble: glFogCoorddEXT glFogCoorddvEXT);
