//! The stencil test's commands (glStencilFunc, glStencilOp, glStencilMask and OpenGL 2.0's
//! *Separate forms) and glLogicOp.
#![allow(non_snake_case)]

use super::entry::{gl_record, Inside};
use super::types::*;
use crate::error::GlResult;
use crate::state::enums::{CompareFunc, Face, LogicOp, StencilOp};

/// The three operations of glStencilOp, decoded (the first bad one is the error).
fn stencil_ops(fail: GLenum, zfail: GLenum, zpass: GLenum) -> GlResult<[StencilOp; 3]> {
    Ok([
        StencilOp::from_gl(fail)?,
        StencilOp::from_gl(zfail)?,
        StencilOp::from_gl(zpass)?,
    ])
}

#[no_mangle]
pub extern "C" fn glStencilFunc(func: GLenum, reference: GLint, mask: GLuint) {
    let f = CompareFunc::from_gl(func);
    gl_record("glStencilFunc", Inside::Forbidden, move |ctx| {
        ok!(ctx.stencil_func(Face::FrontAndBack, f.clone()?, reference, mask))
    });
}

#[no_mangle]
pub extern "C" fn glStencilFuncSeparate(
    face: GLenum,
    func: GLenum,
    reference: GLint,
    mask: GLuint,
) {
    let (face, f) = (Face::from_gl(face), CompareFunc::from_gl(func));
    gl_record("glStencilFuncSeparate", Inside::Forbidden, move |ctx| {
        ok!(ctx.stencil_func(face.clone()?, f.clone()?, reference, mask))
    });
}

#[no_mangle]
pub extern "C" fn glStencilOp(fail: GLenum, zfail: GLenum, zpass: GLenum) {
    let ops = stencil_ops(fail, zfail, zpass);
    gl_record("glStencilOp", Inside::Forbidden, move |ctx| {
        ok!(ctx.stencil_op(Face::FrontAndBack, ops.clone()?))
    });
}

#[no_mangle]
pub extern "C" fn glStencilOpSeparate(face: GLenum, sfail: GLenum, dpfail: GLenum, dppass: GLenum) {
    let (face, ops) = (Face::from_gl(face), stencil_ops(sfail, dpfail, dppass));
    gl_record("glStencilOpSeparate", Inside::Forbidden, move |ctx| {
        ok!(ctx.stencil_op(face.clone()?, ops.clone()?))
    });
}

#[no_mangle]
pub extern "C" fn glStencilMask(mask: GLuint) {
    gl_record("glStencilMask", Inside::Forbidden, move |ctx| {
        ok!(ctx.stencil_mask(Face::FrontAndBack, mask))
    });
}

#[no_mangle]
pub extern "C" fn glStencilMaskSeparate(face: GLenum, mask: GLuint) {
    let face = Face::from_gl(face);
    gl_record("glStencilMaskSeparate", Inside::Forbidden, move |ctx| {
        ok!(ctx.stencil_mask(face.clone()?, mask))
    });
}

#[no_mangle]
pub extern "C" fn glLogicOp(opcode: GLenum) {
    let op = LogicOp::from_gl(opcode);
    gl_record("glLogicOp", Inside::Forbidden, move |ctx| {
        ok!(ctx.logic_op(op.clone()?))
    });
}
