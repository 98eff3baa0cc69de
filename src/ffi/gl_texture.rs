//! Texturing entry points (section 3.8, 2.11.4, 6.1.3–6.1.4; ARB_multitexture names too):
//! arguments decoded, client images read into RGBA through the unpack state here (the only
//! place their pointers become slices), then `commands::texture`. Display lists compile
//! every texture command but the ones section 5.4 executes at once: glGenTextures,
//! glDeleteTextures, glIsTexture, glAreTexturesResident, glClientActiveTexture, queries, and
//! glTexImage with a proxy target.
#![allow(non_snake_case)]

use std::sync::Arc;

use glam::Vec4;

use super::boundary::write_out;
use super::entry::{
    gl_command, gl_query, gl_record, gl_record_with, null_pointer, read_array, Inside,
};
use super::types::*;
use crate::commands::texture::{check_image_spec, check_region, ImageSpec, Pixels, Region};
use crate::context::Context;
use crate::error::{GlError, GlResult};
use crate::gl::*;
use crate::state::get::GetValue;
use crate::texture::env::EnvParam;
use crate::texture::object::ImageTarget;
use crate::texture::params::TexParam;
use crate::texture::pixels::{unpack_image, PixelFormat, PixelSource, PixelType};
use crate::texture::state::MAX_TEXTURE_UNITS;

fn pixel_source(format: GLenum, ty: GLenum) -> GlResult<PixelSource> {
    let f = PixelFormat::from_gl(format)?;
    PixelSource::new(f, PixelType::from_gl(ty)?)
}

/// Reads and unpacks a client image of `size` (NULL: None).
///
/// # Safety
/// `pixels` is NULL or holds the image the unpack state describes.
unsafe fn read_image(
    ctx: &Context,
    size: [usize; 3],
    src: PixelSource,
    pixels: *const GLvoid,
) -> GlResult<Pixels> {
    if pixels.is_null() {
        return Ok(None);
    }
    let layout = ctx.unpack_layout(size, src);
    // SAFETY: the application's buffer holds the image its unpack state describes.
    let data = unsafe { std::slice::from_raw_parts(pixels as *const u8, layout.total) };
    let rgba = unpack_image(
        data,
        size[0],
        size[1],
        size[2],
        src,
        &ctx.pixel_store.texture_unpack(),
    )?;
    Ok(Some(Arc::new(rgba)))
}

/// A client image as the C API passes it: its format, type and pixels.
type ClientImage = (GLenum, GLenum, *const GLvoid);

#[allow(clippy::too_many_arguments)]
unsafe fn tex_image(
    name: &'static str,
    dims: usize,
    (target, level, internal_format, border): (GLenum, GLint, GLint, GLint),
    sizes: [GLsizei; 3],
    (format, ty, pixels): ClientImage,
) {
    let spec = check_image_spec(dims, target, level, internal_format, sizes, border);
    let src = pixel_source(format, ty);
    // A proxy is executed at once, even while a list is compiled (section 5.4).
    if matches!(
        spec,
        Ok(ImageSpec {
            target: ImageTarget { proxy: true, .. },
            ..
        })
    ) {
        gl_command(name, Inside::Forbidden, |ctx| {
            src?;
            ctx.tex_image(&spec?, &None)
        });
        return;
    }
    gl_record_with(name, Inside::Forbidden, |ctx| {
        let args = spec.and_then(|spec| {
            let src = src?;
            // SAFETY: as the C API states, `pixels` holds the image (or is NULL).
            let px = unsafe { read_image(ctx, spec.info.full, src, pixels) }?;
            Ok((spec, px))
        });
        move |ctx: &mut Context| {
            let (spec, px) = args.clone()?;
            ctx.tex_image(&spec, &px)
        }
    });
}

#[no_mangle]
pub unsafe extern "C" fn glTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    let (s, img) = ([width, 1, 1], (format, ty, pixels));
    let spec = (target, level, internalformat, border);
    unsafe { tex_image("glTexImage1D", 1, spec, s, img) }
}

#[no_mangle]
pub unsafe extern "C" fn glTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    let (s, img) = ([width, height, 1], (format, ty, pixels));
    let spec = (target, level, internalformat, border);
    unsafe { tex_image("glTexImage2D", 2, spec, s, img) }
}

#[no_mangle]
pub unsafe extern "C" fn glTexImage3D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    let (s, img) = ([width, height, depth], (format, ty, pixels));
    let spec = (target, level, internalformat, border);
    unsafe { tex_image("glTexImage3D", 3, spec, s, img) }
}

#[allow(clippy::too_many_arguments)]
unsafe fn tex_sub_image(
    name: &'static str,
    dims: usize,
    target: GLenum,
    level: GLint,
    offset: [GLint; 3],
    size: [GLsizei; 3],
    (format, ty, pixels): ClientImage,
) {
    let region = check_region(dims, target, level, offset, size);
    let src = pixel_source(format, ty);
    gl_record_with(name, Inside::Forbidden, |ctx| {
        let args = region.and_then(|r| {
            let src = src?;
            if pixels.is_null() && r.size.iter().product::<usize>() > 0 {
                return Err(null_pointer("the sub-image's pixels"));
            }
            // SAFETY: as the C API states, `pixels` holds the sub-image.
            let px = unsafe { read_image(ctx, r.size, src, pixels) }?;
            Ok((r, px))
        });
        move |ctx: &mut Context| {
            let (r, px): (Region, Pixels) = args.clone()?;
            ctx.tex_sub_image(&r, &px)
        }
    });
}

#[no_mangle]
pub unsafe extern "C" fn glTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    width: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    let (o, s) = ([xoffset, 0, 0], [width, 1, 1]);
    unsafe {
        tex_sub_image(
            "glTexSubImage1D",
            1,
            target,
            level,
            o,
            s,
            (format, ty, pixels),
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn glTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    let (o, s) = ([xoffset, yoffset, 0], [width, height, 1]);
    unsafe {
        tex_sub_image(
            "glTexSubImage2D",
            2,
            target,
            level,
            o,
            s,
            (format, ty, pixels),
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn glTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    let (o, s) = ([xoffset, yoffset, zoffset], [width, height, depth]);
    unsafe {
        tex_sub_image(
            "glTexSubImage3D",
            3,
            target,
            level,
            o,
            s,
            (format, ty, pixels),
        )
    }
}

/// glCopyTexImage takes only the symbolic internal formats (not 1 … 4).
fn copy_spec(
    dims: usize,
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    sizes: [GLsizei; 3],
    border: GLint,
) -> GlResult<ImageSpec> {
    if (1..=4).contains(&internalformat) {
        return Err(GlError::invalid_value(
            "glCopyTexImage: the internal format must be a symbolic one",
        ));
    }
    let spec = check_image_spec(dims, target, level, internalformat as i32, sizes, border)?;
    if spec.target.proxy {
        return Err(GlError::bad_enum("glCopyTexImage target", target));
    }
    Ok(spec)
}

#[no_mangle]
pub extern "C" fn glCopyTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    border: GLint,
) {
    let spec = copy_spec(1, target, level, internalformat, [width, 1, 1], border);
    gl_record("glCopyTexImage1D", Inside::Forbidden, move |ctx| {
        ctx.copy_tex_image(&spec.clone()?, x, y)
    });
}

#[no_mangle]
pub extern "C" fn glCopyTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
) {
    let spec = copy_spec(2, target, level, internalformat, [width, height, 1], border);
    gl_record("glCopyTexImage2D", Inside::Forbidden, move |ctx| {
        ctx.copy_tex_image(&spec.clone()?, x, y)
    });
}

fn copy_sub(
    name: &'static str,
    dims: usize,
    target: GLenum,
    level: GLint,
    o: [GLint; 3],
    xy: [GLint; 2],
    s: [GLsizei; 2],
) {
    let region = check_region(dims, target, level, o, [s[0], s[1], 1]);
    gl_record(name, Inside::Forbidden, move |ctx| {
        let mut r = region.clone()?;
        // The copied rectangle is one image (one row for 1D) at z offset o[2].
        r.size[1] = s[1].max(0) as usize;
        r.size[2] = 1;
        r.offset[2] = if dims == 3 { o[2] } else { 0 };
        ctx.copy_tex_sub_image(&r, xy[0], xy[1])
    });
}

#[no_mangle]
pub extern "C" fn glCopyTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
) {
    let (o, s) = ([xoffset, 0, 0], [width, 1]);
    copy_sub("glCopyTexSubImage1D", 1, target, level, o, [x, y], s);
}

#[no_mangle]
pub extern "C" fn glCopyTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    let (o, s) = ([xoffset, yoffset, 0], [width, height]);
    copy_sub("glCopyTexSubImage2D", 2, target, level, o, [x, y], s);
}

#[no_mangle]
pub extern "C" fn glCopyTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    let (o, s) = ([xoffset, yoffset, zoffset], [width, height]);
    copy_sub("glCopyTexSubImage3D", 3, target, level, o, [x, y], s);
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexImage(
    target: GLenum,
    level: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *mut GLvoid,
) {
    gl_command("glGetTexImage", Inside::Forbidden, |ctx| {
        let t = ImageTarget::from_gl_any(target)?;
        if t.proxy || target == GL_TEXTURE_CUBE_MAP {
            return Err(GlError::bad_enum("glGetTexImage target", target));
        }
        if level < 0 || level as usize >= t.target.max_levels() {
            return Err(GlError::invalid_value(format!(
                "glGetTexImage: level {level}"
            )));
        }
        let src = pixel_source(format, ty)?;
        let Some(size) = ctx.tex_image_size(t, level as usize) else {
            return Ok(());
        };
        let layout = crate::texture::pixels::ImageLayout::new(
            size[0],
            size[1],
            size[2],
            src,
            &ctx.pixel_store.texture_pack(),
        );
        if layout.total == 0 {
            return Ok(());
        }
        if pixels.is_null() {
            return Err(null_pointer("glGetTexImage's destination"));
        }
        // SAFETY: the application's buffer holds the image its pack state describes.
        let out = unsafe { std::slice::from_raw_parts_mut(pixels as *mut u8, layout.total) };
        ctx.get_tex_image(t, level as usize, src, out)
    });
}

fn tex_parameter(name: &'static str, target: GLenum, p: GlResult<TexParam>) {
    gl_record(name, Inside::Forbidden, move |ctx| {
        ctx.tex_parameter(target, p.clone()?)
    });
}

#[no_mangle]
pub extern "C" fn glTexParameterf(target: GLenum, pname: GLenum, param: GLfloat) {
    tex_parameter(
        "glTexParameterf",
        target,
        TexParam::scalar(pname, param as f64),
    );
}

#[no_mangle]
pub extern "C" fn glTexParameteri(target: GLenum, pname: GLenum, param: GLint) {
    tex_parameter(
        "glTexParameteri",
        target,
        TexParam::scalar(pname, param as f64),
    );
}

#[no_mangle]
pub unsafe extern "C" fn glTexParameterfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    let p = if pname == GL_TEXTURE_BORDER_COLOR {
        // SAFETY: GL_TEXTURE_BORDER_COLOR takes four values.
        unsafe { read_array::<GLfloat, 4>(params) }
            .map(TexParam::BorderColor)
            .ok_or_else(|| null_pointer("params"))
    } else {
        unsafe { read_array::<GLfloat, 1>(params) }
            .ok_or_else(|| null_pointer("params"))
            .and_then(|[v]| TexParam::scalar(pname, v as f64))
    };
    tex_parameter("glTexParameterfv", target, p);
}

#[no_mangle]
pub unsafe extern "C" fn glTexParameteriv(target: GLenum, pname: GLenum, params: *const GLint) {
    let p = if pname == GL_TEXTURE_BORDER_COLOR {
        // SAFETY: four values, mapped as integer colours are (Table 2.9).
        unsafe { read_array::<GLint, 4>(params) }
            .map(|c| TexParam::BorderColor(c.map(ColorComponent::to_unit)))
            .ok_or_else(|| null_pointer("params"))
    } else {
        unsafe { read_array::<GLint, 1>(params) }
            .ok_or_else(|| null_pointer("params"))
            .and_then(|[v]| TexParam::scalar(pname, v as f64))
    };
    tex_parameter("glTexParameteriv", target, p);
}

/// Runs a texture query and writes its values as glGet*iv / *fv / *dv do.
/// Runs a texture query and writes its value out as the C type `T` (`out` converts it).
///
/// # Safety
/// `params` is NULL or has room for as many values as the query has.
unsafe fn query_out<T: Copy>(
    name: &'static str,
    params: *mut T,
    out: fn(&GetValue) -> Vec<T>,
    get: impl FnOnce(&mut Context) -> GlResult<GetValue>,
) {
    if let Some(v) = gl_query(name, Inside::Forbidden, |ctx| get(ctx).map(Some)) {
        // SAFETY: as the caller promises.
        unsafe { write_out(params, &out(&v)) };
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    let get = |ctx: &mut Context| ctx.get_tex_parameter(target, pname);
    unsafe { query_out("glGetTexParameterfv", params, GetValue::as_floats, get) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    let get = |ctx: &mut Context| ctx.get_tex_parameter(target, pname);
    unsafe { query_out("glGetTexParameteriv", params, GetValue::as_ints, get) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexLevelParameterfv(
    target: GLenum,
    level: GLint,
    pname: GLenum,
    params: *mut GLfloat,
) {
    let get = |ctx: &mut Context| ctx.get_tex_level_parameter(target, level, pname);
    unsafe { query_out("glGetTexLevelParameterfv", params, GetValue::as_floats, get) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexLevelParameteriv(
    target: GLenum,
    level: GLint,
    pname: GLenum,
    params: *mut GLint,
) {
    let get = |ctx: &mut Context| ctx.get_tex_level_parameter(target, level, pname);
    unsafe { query_out("glGetTexLevelParameteriv", params, GetValue::as_ints, get) }
}

fn tex_env(name: &'static str, p: GlResult<EnvParam>) {
    gl_record(name, Inside::Forbidden, move |ctx| ctx.tex_env(p.clone()?));
}

#[no_mangle]
pub extern "C" fn glTexEnvf(target: GLenum, pname: GLenum, param: GLfloat) {
    tex_env(
        "glTexEnvf",
        EnvParam::scalar(target, pname, param as f64, MAX_TEXTURE_UNITS),
    );
}

#[no_mangle]
pub extern "C" fn glTexEnvi(target: GLenum, pname: GLenum, param: GLint) {
    tex_env(
        "glTexEnvi",
        EnvParam::scalar(target, pname, param as f64, MAX_TEXTURE_UNITS),
    );
}

/// glTexEnv*v: GL_TEXTURE_ENV_COLOR takes four values (`color` maps them to floats), every
/// other parameter one.
///
/// # Safety
/// `params` is NULL or holds the values `pname` takes.
unsafe fn tex_env_vector<T: Copy + Into<f64>>(
    name: &'static str,
    (target, pname): (GLenum, GLenum),
    params: *const T,
    color: fn([T; 4]) -> [f32; 4],
) {
    let p = if target == GL_TEXTURE_ENV && pname == GL_TEXTURE_ENV_COLOR {
        // SAFETY: GL_TEXTURE_ENV_COLOR takes four values.
        unsafe { read_array::<T, 4>(params) }
            .map(|c| EnvParam::Color(color(c)))
            .ok_or_else(|| null_pointer("params"))
    } else {
        // SAFETY: the other parameters take one.
        unsafe { read_array::<T, 1>(params) }
            .ok_or_else(|| null_pointer("params"))
            .and_then(|[v]| EnvParam::scalar(target, pname, v.into(), MAX_TEXTURE_UNITS))
    };
    tex_env(name, p);
}

#[no_mangle]
pub unsafe extern "C" fn glTexEnvfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    unsafe { tex_env_vector("glTexEnvfv", (target, pname), params, |c| c) }
}

#[no_mangle]
pub unsafe extern "C" fn glTexEnviv(target: GLenum, pname: GLenum, params: *const GLint) {
    // Integer colours map as glColor's do (table 2.9).
    let color = |c: [GLint; 4]| c.map(ColorComponent::to_unit);
    unsafe { tex_env_vector("glTexEnviv", (target, pname), params, color) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexEnvfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    let get = |ctx: &mut Context| ctx.get_tex_env(target, pname);
    unsafe { query_out("glGetTexEnvfv", params, GetValue::as_floats, get) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexEnviv(target: GLenum, pname: GLenum, params: *mut GLint) {
    let get = |ctx: &mut Context| ctx.get_tex_env(target, pname);
    unsafe { query_out("glGetTexEnviv", params, GetValue::as_ints, get) }
}

fn tex_gen_mode(name: &'static str, coord: GLenum, pname: GLenum, v: f64) {
    gl_record(name, Inside::Forbidden, move |ctx| {
        if pname != GL_TEXTURE_GEN_MODE {
            return Err(GlError::bad_enum(
                "scalar glTexGen parameter (GL_TEXTURE_GEN_MODE)",
                pname,
            ));
        }
        ctx.tex_gen_mode(coord, v as i64 as u32)
    });
}

/// glTexGen*v: the mode, or a plane of four values.
///
/// # Safety
/// `params` is NULL or holds one value (GL_TEXTURE_GEN_MODE) or four (a plane).
unsafe fn tex_gen_vector<T: Copy + Into<f64>>(
    name: &'static str,
    coord: GLenum,
    pname: GLenum,
    params: *const T,
) {
    if pname == GL_TEXTURE_GEN_MODE {
        // SAFETY: one value.
        match unsafe { read_array::<T, 1>(params) } {
            Some([m]) => tex_gen_mode(name, coord, pname, m.into()),
            None => gl_command(name, Inside::Forbidden, |_| Err(null_pointer("params"))),
        }
        return;
    }
    // SAFETY: a plane is four values.
    let plane =
        unsafe { read_array::<T, 4>(params) }.map(|p| Vec4::from_array(p.map(|x| x.into() as f32)));
    gl_record(name, Inside::Forbidden, move |ctx| {
        let p = plane.ok_or_else(|| null_pointer("params"))?;
        ctx.tex_gen_plane(coord, pname, p)
    });
}

#[no_mangle]
pub extern "C" fn glTexGeni(coord: GLenum, pname: GLenum, param: GLint) {
    tex_gen_mode("glTexGeni", coord, pname, param as f64);
}

#[no_mangle]
pub extern "C" fn glTexGenf(coord: GLenum, pname: GLenum, param: GLfloat) {
    tex_gen_mode("glTexGenf", coord, pname, param as f64);
}

#[no_mangle]
pub extern "C" fn glTexGend(coord: GLenum, pname: GLenum, param: GLdouble) {
    tex_gen_mode("glTexGend", coord, pname, param);
}

#[no_mangle]
pub unsafe extern "C" fn glTexGeniv(coord: GLenum, pname: GLenum, params: *const GLint) {
    unsafe { tex_gen_vector("glTexGeniv", coord, pname, params) }
}

#[no_mangle]
pub unsafe extern "C" fn glTexGenfv(coord: GLenum, pname: GLenum, params: *const GLfloat) {
    unsafe { tex_gen_vector("glTexGenfv", coord, pname, params) }
}

#[no_mangle]
pub unsafe extern "C" fn glTexGendv(coord: GLenum, pname: GLenum, params: *const GLdouble) {
    unsafe { tex_gen_vector("glTexGendv", coord, pname, params) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexGeniv(coord: GLenum, pname: GLenum, params: *mut GLint) {
    let get = |ctx: &mut Context| ctx.get_tex_gen(coord, pname);
    unsafe { query_out("glGetTexGeniv", params, GetValue::as_ints, get) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexGenfv(coord: GLenum, pname: GLenum, params: *mut GLfloat) {
    let get = |ctx: &mut Context| ctx.get_tex_gen(coord, pname);
    unsafe { query_out("glGetTexGenfv", params, GetValue::as_floats, get) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexGendv(coord: GLenum, pname: GLenum, params: *mut GLdouble) {
    let get = |ctx: &mut Context| ctx.get_tex_gen(coord, pname);
    unsafe { query_out("glGetTexGendv", params, GetValue::as_doubles, get) }
}

/// `n` names from a C array (None for n < 0 or NULL with n > 0).
///
/// # Safety
/// `names` is NULL or holds `n` values.
pub(super) unsafe fn name_list<T: Copy>(n: GLsizei, names: *const T) -> GlResult<Vec<T>> {
    if n < 0 {
        return Err(GlError::invalid_value("n is negative"));
    }
    if n == 0 {
        return Ok(Vec::new());
    }
    if names.is_null() {
        return Err(null_pointer("the array"));
    }
    // SAFETY: the application passes n values.
    Ok(unsafe { std::slice::from_raw_parts(names, n as usize) }.to_vec())
}

#[no_mangle]
pub unsafe extern "C" fn glGenTextures(n: GLsizei, textures: *mut GLuint) {
    let names = gl_query("glGenTextures", Inside::Forbidden, |ctx| {
        if n > 0 && textures.is_null() {
            return Err(null_pointer("glGenTextures' textures"));
        }
        ctx.gen_textures(n)
    });
    unsafe { write_out(textures, &names) };
}

#[no_mangle]
pub unsafe extern "C" fn glDeleteTextures(n: GLsizei, textures: *const GLuint) {
    gl_command("glDeleteTextures", Inside::Forbidden, |ctx| {
        // SAFETY: n names.
        let names = unsafe { name_list(n, textures) }?;
        ctx.delete_textures(&names);
        Ok(())
    });
}

#[no_mangle]
pub extern "C" fn glIsTexture(texture: GLuint) -> GLboolean {
    gl_query("glIsTexture", Inside::Forbidden, |ctx| {
        Ok(gl_bool(ctx.texture.objects.is_texture(texture)))
    })
}

#[no_mangle]
pub extern "C" fn glBindTexture(target: GLenum, texture: GLuint) {
    gl_record("glBindTexture", Inside::Forbidden, move |ctx| {
        ctx.bind_texture(target, texture)
    });
}

#[no_mangle]
pub unsafe extern "C" fn glPrioritizeTextures(
    n: GLsizei,
    textures: *const GLuint,
    priorities: *const GLclampf,
) {
    // SAFETY: n names and n priorities.
    let args = unsafe { name_list(n, textures) }
        .and_then(|t| Ok((t, unsafe { name_list(n, priorities) }?)));
    gl_record("glPrioritizeTextures", Inside::Forbidden, move |ctx| {
        let (t, p) = args.clone()?;
        ctx.prioritize_textures(&t, &p);
        Ok(())
    });
}

#[no_mangle]
pub unsafe extern "C" fn glAreTexturesResident(
    n: GLsizei,
    textures: *const GLuint,
    residences: *mut GLboolean,
) -> GLboolean {
    // Every texture is resident, so `residences` is left as it is (section 3.8.12).
    let _ = residences;
    gl_query("glAreTexturesResident", Inside::Forbidden, |ctx| {
        // SAFETY: n names.
        let names = unsafe { name_list(n, textures) }?;
        ctx.are_textures_resident(&names).map(gl_bool)
    })
}

#[no_mangle]
pub extern "C" fn glActiveTexture(texture: GLenum) {
    gl_record("glActiveTexture", Inside::Forbidden, move |ctx| {
        ctx.active_texture(texture)
    });
}

#[no_mangle]
pub extern "C" fn glActiveTextureARB(texture: GLenum) {
    glActiveTexture(texture);
}

#[no_mangle]
pub extern "C" fn glClientActiveTexture(texture: GLenum) {
    gl_command("glClientActiveTexture", Inside::Forbidden, |ctx| {
        ctx.client_active_texture(texture)
    });
}

#[no_mangle]
pub extern "C" fn glClientActiveTextureARB(texture: GLenum) {
    glClientActiveTexture(texture);
}

fn multi_tex_coord(unit: GLenum, v: Vec4) {
    gl_record("glMultiTexCoord", Inside::Allowed, move |ctx| {
        ctx.multi_tex_coord(unit, v)
    });
}

/// glMultiTexCoord{1,2,3,4}{s,i,f,d}[v] (and the same under their ARB names).
macro_rules! multi_tex_coord_fns {
    ($t:ty: $n1:ident $n2:ident $n3:ident $n4:ident $v1:ident $v2:ident $v3:ident $v4:ident) => {
        #[no_mangle]
        pub extern "C" fn $n1(target: GLenum, s: $t) {
            multi_tex_coord(target, Vec4::new(s as f32, 0.0, 0.0, 1.0));
        }
        #[no_mangle]
        pub extern "C" fn $n2(target: GLenum, s: $t, t: $t) {
            multi_tex_coord(target, Vec4::new(s as f32, t as f32, 0.0, 1.0));
        }
        #[no_mangle]
        pub extern "C" fn $n3(target: GLenum, s: $t, t: $t, r: $t) {
            multi_tex_coord(target, Vec4::new(s as f32, t as f32, r as f32, 1.0));
        }
        #[no_mangle]
        pub extern "C" fn $n4(target: GLenum, s: $t, t: $t, r: $t, q: $t) {
            multi_tex_coord(target, Vec4::new(s as f32, t as f32, r as f32, q as f32));
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v1(target: GLenum, v: *const $t) {
            // SAFETY: the application passes one component.
            if let Some([s]) = unsafe { read_array(v) } {
                $n1(target, s);
            }
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v2(target: GLenum, v: *const $t) {
            if let Some([s, t]) = unsafe { read_array(v) } {
                $n2(target, s, t);
            }
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v3(target: GLenum, v: *const $t) {
            if let Some([s, t, r]) = unsafe { read_array(v) } {
                $n3(target, s, t, r);
            }
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v4(target: GLenum, v: *const $t) {
            if let Some([s, t, r, q]) = unsafe { read_array(v) } {
                $n4(target, s, t, r, q);
            }
        }
    };
}

multi_tex_coord_fns!(GLshort: glMultiTexCoord1s glMultiTexCoord2s glMultiTexCoord3s glMultiTexCoord4s glMultiTexCoord1sv glMultiTexCoord2sv glMultiTexCoord3sv glMultiTexCoord4sv);
multi_tex_coord_fns!(GLint: glMultiTexCoord1i glMultiTexCoord2i glMultiTexCoord3i glMultiTexCoord4i glMultiTexCoord1iv glMultiTexCoord2iv glMultiTexCoord3iv glMultiTexCoord4iv);
multi_tex_coord_fns!(GLfloat: glMultiTexCoord1f glMultiTexCoord2f glMultiTexCoord3f glMultiTexCoord4f glMultiTexCoord1fv glMultiTexCoord2fv glMultiTexCoord3fv glMultiTexCoord4fv);
multi_tex_coord_fns!(GLdouble: glMultiTexCoord1d glMultiTexCoord2d glMultiTexCoord3d glMultiTexCoord4d glMultiTexCoord1dv glMultiTexCoord2dv glMultiTexCoord3dv glMultiTexCoord4dv);
multi_tex_coord_fns!(GLshort: glMultiTexCoord1sARB glMultiTexCoord2sARB glMultiTexCoord3sARB glMultiTexCoord4sARB glMultiTexCoord1svARB glMultiTexCoord2svARB glMultiTexCoord3svARB glMultiTexCoord4svARB);
multi_tex_coord_fns!(GLint: glMultiTexCoord1iARB glMultiTexCoord2iARB glMultiTexCoord3iARB glMultiTexCoord4iARB glMultiTexCoord1ivARB glMultiTexCoord2ivARB glMultiTexCoord3ivARB glMultiTexCoord4ivARB);
multi_tex_coord_fns!(GLfloat: glMultiTexCoord1fARB glMultiTexCoord2fARB glMultiTexCoord3fARB glMultiTexCoord4fARB glMultiTexCoord1fvARB glMultiTexCoord2fvARB glMultiTexCoord3fvARB glMultiTexCoord4fvARB);
multi_tex_coord_fns!(GLdouble: glMultiTexCoord1dARB glMultiTexCoord2dARB glMultiTexCoord3dARB glMultiTexCoord4dARB glMultiTexCoord1dvARB glMultiTexCoord2dvARB glMultiTexCoord3dvARB glMultiTexCoord4dvARB);
