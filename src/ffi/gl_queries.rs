//! Occlusion queries (1.5) and their ARB_occlusion_query names. glBeginQuery and glEndQuery
//! are recorded in display lists; the others run at once (section 5.4).
#![allow(non_snake_case)]

use super::boundary::write_out;
use super::entry::{gl_command, gl_query, gl_record, null_pointer, Inside};
use super::gl_texture::name_list;
use super::types::*;

#[no_mangle]
pub unsafe extern "C" fn glGenQueries(n: GLsizei, ids: *mut GLuint) {
    let names = gl_query("glGenQueries", Inside::Forbidden, |ctx| {
        if n > 0 && ids.is_null() {
            return Err(null_pointer("glGenQueries' ids"));
        }
        ctx.gen_queries(n)
    });
    unsafe { write_out(ids, &names) };
}

#[no_mangle]
pub unsafe extern "C" fn glDeleteQueries(n: GLsizei, ids: *const GLuint) {
    gl_command("glDeleteQueries", Inside::Forbidden, |ctx| {
        // SAFETY: n names.
        let names = unsafe { name_list(n, ids) }?;
        ctx.delete_queries(&names)
    });
}

#[no_mangle]
pub extern "C" fn glIsQuery(id: GLuint) -> GLboolean {
    gl_query("glIsQuery", Inside::Forbidden, |ctx| {
        Ok(gl_bool(ctx.is_query(id)))
    })
}

#[no_mangle]
pub extern "C" fn glBeginQuery(target: GLenum, id: GLuint) {
    gl_record("glBeginQuery", Inside::Forbidden, move |ctx| {
        ctx.begin_query(target, id)
    });
}

#[no_mangle]
pub extern "C" fn glEndQuery(target: GLenum) {
    gl_record("glEndQuery", Inside::Forbidden, move |ctx| {
        ctx.end_query(target)
    });
}

#[no_mangle]
pub unsafe extern "C" fn glGetQueryiv(target: GLenum, pname: GLenum, params: *mut GLint) {
    gl_command("glGetQueryiv", Inside::Forbidden, |ctx| {
        let v = ctx.get_query(target, pname)?;
        unsafe { write_out(params, &[v]) };
        Ok(())
    });
}

#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectuiv(id: GLuint, pname: GLenum, params: *mut GLuint) {
    gl_command("glGetQueryObjectuiv", Inside::Forbidden, |ctx| {
        let v = ctx.get_query_object(id, pname)?;
        unsafe { write_out(params, &[v]) };
        Ok(())
    });
}

#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectiv(id: GLuint, pname: GLenum, params: *mut GLint) {
    gl_command("glGetQueryObjectiv", Inside::Forbidden, |ctx| {
        let v = ctx.get_query_object(id, pname)?;
        unsafe { write_out(params, &[v.min(i32::MAX as u32) as i32]) };
        Ok(())
    });
}

#[no_mangle]
pub unsafe extern "C" fn glGenQueriesARB(n: GLsizei, ids: *mut GLuint) {
    unsafe { glGenQueries(n, ids) }
}

#[no_mangle]
pub unsafe extern "C" fn glDeleteQueriesARB(n: GLsizei, ids: *const GLuint) {
    unsafe { glDeleteQueries(n, ids) }
}

#[no_mangle]
pub extern "C" fn glIsQueryARB(id: GLuint) -> GLboolean {
    glIsQuery(id)
}

#[no_mangle]
pub extern "C" fn glBeginQueryARB(target: GLenum, id: GLuint) {
    glBeginQuery(target, id)
}

#[no_mangle]
pub extern "C" fn glEndQueryARB(target: GLenum) {
    glEndQuery(target)
}

#[no_mangle]
pub unsafe extern "C" fn glGetQueryivARB(target: GLenum, pname: GLenum, params: *mut GLint) {
    unsafe { glGetQueryiv(target, pname, params) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectuivARB(id: GLuint, pname: GLenum, params: *mut GLuint) {
    unsafe { glGetQueryObjectuiv(id, pname, params) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectivARB(id: GLuint, pname: GLenum, params: *mut GLint) {
    unsafe { glGetQueryObjectiv(id, pname, params) }
}
