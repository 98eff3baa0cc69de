//! Display lists (section 5.4): glNewList, glEndList, glCallList, glCallLists, glListBase,
//! glGenLists, glDeleteLists, glIsList. Compilation itself happens in `entry::gl_record`.
#![allow(non_snake_case)]

use super::boundary::c_slice;
use super::entry::{gl_command, gl_query, gl_record, gl_record_with, Inside};
use super::types::*;
use crate::error::GlError;
use crate::lists::{ListMode, NameType};

// glNewList, glEndList, glGenLists, glDeleteLists and glIsList are never compiled into a
// list: they run at once (gl_command / gl_query), even while a list is being compiled.

#[no_mangle]
pub extern "C" fn glNewList(list: GLuint, mode: GLenum) {
    let mode = ListMode::from_gl(mode);
    gl_command("glNewList", Inside::Forbidden, move |ctx| {
        ctx.new_list(list, mode?)
    });
}

#[no_mangle]
pub extern "C" fn glEndList() {
    gl_command("glEndList", Inside::Forbidden, |ctx| ctx.end_list());
}

#[no_mangle]
pub extern "C" fn glCallList(list: GLuint) {
    gl_record("glCallList", Inside::Allowed, move |ctx| {
        ok!(ctx.call_list(list))
    });
}

/// glCallLists: the names are read now (also when compiling); the list base is added when
/// the command runs.
#[no_mangle]
pub unsafe extern "C" fn glCallLists(n: GLsizei, ty: GLenum, lists: *const GLvoid) {
    let ty = NameType::from_gl(ty);
    gl_record_with("glCallLists", Inside::Allowed, move |_| {
        let offsets = ty.and_then(|ty| {
            let n = usize::try_from(n)
                .map_err(|_| GlError::invalid_value(format!("glCallLists: negative n {n}")))?;
            let len = n.checked_mul(ty.size()).ok_or_else(|| {
                GlError::invalid_value(format!("glCallLists: n {n} is too large"))
            })?;
            // SAFETY: the application passes `n` names of type `ty`.
            let bytes = unsafe { c_slice(lists as *const u8, len) }
                .map_err(|e| e.gl("glCallLists' list of names"))?;
            ty.decode(bytes)
        });
        move |ctx| ok!(ctx.call_lists(offsets.as_ref().map_err(Clone::clone)?))
    });
}

#[no_mangle]
pub extern "C" fn glListBase(base: GLuint) {
    gl_record("glListBase", Inside::Forbidden, move |ctx| {
        ok!(ctx.lists.base = base)
    });
}

#[no_mangle]
pub extern "C" fn glGenLists(range: GLsizei) -> GLuint {
    gl_query("glGenLists", Inside::Forbidden, |ctx| ctx.lists.gen(range))
}

#[no_mangle]
pub extern "C" fn glDeleteLists(list: GLuint, range: GLsizei) {
    gl_command("glDeleteLists", Inside::Forbidden, |ctx| {
        ctx.lists.delete(list, range)
    });
}

#[no_mangle]
pub extern "C" fn glIsList(list: GLuint) -> GLboolean {
    gl_query("glIsList", Inside::Forbidden, |ctx| {
        Ok(gl_bool(ctx.lists.is_list(list)))
    })
}
