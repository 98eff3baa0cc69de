//! Enables, rasterization and per-fragment state, hints, glClear/glFinish/glFlush.
#![allow(non_snake_case)]

use glam::Vec4;

use super::entry::{gl_command, gl_query, gl_record, Inside};
use super::types::*;
use crate::gl::GL_SOFTGL_QUALITY_PIXEL;
use crate::state::enums::*;

#[no_mangle]
pub extern "C" fn glEnable(cap: GLenum) {
    let cap = Capability::from_gl(cap);
    gl_record("glEnable", Inside::Forbidden, move |ctx| {
        ok!(ctx.set_capability(cap.clone()?, true))
    });
}

#[no_mangle]
pub extern "C" fn glDisable(cap: GLenum) {
    let cap = Capability::from_gl(cap);
    gl_record("glDisable", Inside::Forbidden, move |ctx| {
        ok!(ctx.set_capability(cap.clone()?, false))
    });
}

#[no_mangle]
pub extern "C" fn glIsEnabled(cap: GLenum) -> GLboolean {
    gl_query("glIsEnabled", Inside::Forbidden, |ctx| {
        if let Ok(a) = crate::state::arrays::ClientArray::from_gl(cap) {
            return Ok(gl_bool(ctx.arrays.enabled(a)));
        }
        Ok(gl_bool(ctx.is_enabled(Capability::from_gl(cap)?)))
    })
}

#[no_mangle]
pub extern "C" fn glCullFace(mode: GLenum) {
    let face = Face::from_gl(mode);
    gl_record("glCullFace", Inside::Forbidden, move |ctx| {
        ok!(ctx.raster.cull_face = face.clone()?)
    });
}

#[no_mangle]
pub extern "C" fn glFrontFace(mode: GLenum) {
    let f = FrontFace::from_gl(mode);
    gl_record("glFrontFace", Inside::Forbidden, move |ctx| {
        ok!(ctx.raster.front_face = f.clone()?)
    });
}

#[no_mangle]
pub extern "C" fn glShadeModel(mode: GLenum) {
    let m = ShadeModel::from_gl(mode);
    gl_record("glShadeModel", Inside::Forbidden, move |ctx| {
        ok!(ctx.raster.shade_model = m.clone()?)
    });
}

#[no_mangle]
pub extern "C" fn glPolygonMode(face: GLenum, mode: GLenum) {
    let (f, m) = (Face::from_gl(face), PolygonMode::from_gl(mode));
    gl_record("glPolygonMode", Inside::Forbidden, move |ctx| {
        ok!(ctx.polygon_mode(f.clone()?, m.clone()?))
    });
}

#[no_mangle]
pub extern "C" fn glPolygonOffset(factor: GLfloat, units: GLfloat) {
    gl_record(
        "glPolygonOffset",
        Inside::Forbidden,
        move |ctx| ok!(ctx.raster.offset_factor = factor; ctx.raster.offset_units = units),
    );
}

#[no_mangle]
pub extern "C" fn glLineWidth(width: GLfloat) {
    gl_record("glLineWidth", Inside::Forbidden, move |ctx| {
        ctx.line_width(width)
    });
}

#[no_mangle]
pub extern "C" fn glPointSize(size: GLfloat) {
    gl_record("glPointSize", Inside::Forbidden, move |ctx| {
        ctx.point_size(size)
    });
}

#[no_mangle]
pub extern "C" fn glDepthFunc(func: GLenum) {
    let f = CompareFunc::from_gl(func);
    gl_record("glDepthFunc", Inside::Forbidden, move |ctx| {
        ok!(ctx.fragment.depth_func = f.clone()?)
    });
}

#[no_mangle]
pub extern "C" fn glDepthMask(flag: GLboolean) {
    gl_record("glDepthMask", Inside::Forbidden, move |ctx| {
        ok!(ctx.fragment.depth_mask = flag != 0)
    });
}

#[no_mangle]
pub extern "C" fn glClearDepth(depth: GLclampd) {
    gl_record("glClearDepth", Inside::Forbidden, move |ctx| {
        ok!(ctx.clear_depth(depth))
    });
}

#[no_mangle]
pub extern "C" fn glClearColor(r: GLclampf, g: GLclampf, b: GLclampf, a: GLclampf) {
    gl_record("glClearColor", Inside::Forbidden, move |ctx| {
        ok!(ctx.clear_color(Vec4::new(r, g, b, a)))
    });
}

#[no_mangle]
pub extern "C" fn glClear(mask: GLbitfield) {
    gl_record("glClear", Inside::Forbidden, move |ctx| ctx.clear(mask));
}

#[no_mangle]
pub extern "C" fn glColorMask(r: GLboolean, g: GLboolean, b: GLboolean, a: GLboolean) {
    gl_record("glColorMask", Inside::Forbidden, move |ctx| {
        ok!(ctx.fragment.color_mask = [r != 0, g != 0, b != 0, a != 0])
    });
}

#[no_mangle]
pub extern "C" fn glBlendFunc(src: GLenum, dst: GLenum) {
    let (s, d) = (BlendFactor::from_gl(src), BlendFactor::from_gl(dst));
    gl_record("glBlendFunc", Inside::Forbidden, move |ctx| {
        ctx.blend_func(s.clone()?, d.clone()?)
    });
}

#[no_mangle]
pub extern "C" fn glBlendFuncSeparate(
    src_rgb: GLenum,
    dst_rgb: GLenum,
    src_alpha: GLenum,
    dst_alpha: GLenum,
) {
    let f = [src_rgb, dst_rgb, src_alpha, dst_alpha].map(BlendFactor::from_gl);
    gl_record("glBlendFuncSeparate", Inside::Forbidden, move |ctx| {
        let [a, b, c, d] = f.clone();
        ctx.blend_func_separate([a?, b?, c?, d?])
    });
}

/// glSampleCoverage (1.3): kept and reported; no multisample buffers use it.
#[no_mangle]
pub extern "C" fn glSampleCoverage(value: GLclampf, invert: GLboolean) {
    gl_record("glSampleCoverage", Inside::Forbidden, move |ctx| {
        ok!(ctx.misc.multisample.set_coverage(value, invert != 0))
    });
}

#[no_mangle]
pub extern "C" fn glSampleCoverageARB(value: GLclampf, invert: GLboolean) {
    glSampleCoverage(value, invert)
}

#[no_mangle]
pub extern "C" fn glBlendFuncSeparateEXT(
    src_rgb: GLenum,
    dst_rgb: GLenum,
    src_alpha: GLenum,
    dst_alpha: GLenum,
) {
    glBlendFuncSeparate(src_rgb, dst_rgb, src_alpha, dst_alpha)
}

#[no_mangle]
pub extern "C" fn glAlphaFunc(func: GLenum, reference: GLclampf) {
    let f = CompareFunc::from_gl(func);
    gl_record("glAlphaFunc", Inside::Forbidden, move |ctx| {
        ok!(ctx.alpha_func(f.clone()?, reference))
    });
}

#[no_mangle]
pub extern "C" fn glScissor(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    gl_record("glScissor", Inside::Forbidden, move |ctx| {
        ctx.scissor(x, y, width, height)
    });
}

#[no_mangle]
pub extern "C" fn glHint(target: GLenum, mode: GLenum) {
    let t = HintTarget::from_gl(target);
    let pixel = mode == GL_SOFTGL_QUALITY_PIXEL;
    let m = HintMode::from_gl(mode);
    gl_record("glHint", Inside::Forbidden, move |ctx| {
        let t = t.clone()?;
        if pixel && t == HintTarget::LightingQuality {
            ctx.quality = crate::quality::Quality::Pixel;
            return Ok(());
        }
        ok!(ctx.hint(t, m.clone()?))
    });
}

/// glFinish: everything drawn is in the buffer when it returns; with `SOFTGL_PNG` set it
/// also writes the frame as a PNG.
#[no_mangle]
pub extern "C" fn glFinish() {
    gl_command("glFinish", Inside::Forbidden, |ctx| {
        ctx.flush_raster();
        super::softgl_ext::write_frame_if_requested(ctx);
        Ok(())
    });
    super::glx_context::after_flush("glFinish");
}

/// glFlush: softgl has no asynchronous device, so flushing is finishing.
#[no_mangle]
pub extern "C" fn glFlush() {
    gl_command("glFlush", Inside::Forbidden, |ctx| ok!(ctx.flush_raster()));
    super::glx_context::after_flush("glFlush");
}
