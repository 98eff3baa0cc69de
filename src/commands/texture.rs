//! Texturing commands (section 3.8 and the texture parts of 2.7, 2.11.4, 6.1.3–6.1.4): images,
//! copies from the framebuffer, parameters, objects, environment, coordinate generation,
//! multitexture selectors, and their queries. The texture unit itself is `crate::texture`;
//! these methods check the reference pages' errors and change its state. Texture images are
//! not yet applied to fragments (the draw path will call `texture::TextureSnapshot`).

use std::sync::Arc;

use glam::Vec4;

use crate::context::Context;
use crate::error::{try_vec, GlError, GlResult};
use crate::gl::*;
use crate::state::get::GetValue;
use crate::texture::env::EnvParam;
use crate::texture::format::BaseFormat;
use crate::texture::image::{LevelInfo, TexImage};
use crate::texture::object::{ImageTarget, Target};
use crate::texture::params::{TexParam, MAX_LOD_BIAS};
use crate::texture::pixels::{write_rgba, ImageLayout, PixelSource};
use crate::texture::state::{unit_index, MAX_TEXTURE_UNITS};
use crate::texture::texgen::{self, TexGenMode};

/// A glTexImage / glCopyTexImage level, its arguments checked.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImageSpec {
    pub target: ImageTarget,
    pub level: usize,
    pub info: LevelInfo,
    /// Whether the level fits softgl's limits (a proxy that does not records zeros).
    pub fits: bool,
}

/// The RGBA groups of an image, unpacked at the call (shared by a display list's replays).
pub type Pixels = Option<Arc<Vec<[f32; 4]>>>;

fn check_level(target: Target, level: i32) -> GlResult<usize> {
    if level < 0 || level as usize >= target.max_levels() {
        return Err(GlError::invalid_value(format!(
            "texture level {level} is outside 0 … {}",
            target.max_levels() - 1
        )));
    }
    Ok(level as usize)
}

/// The errors of glTexImage1D/2D/3D and glCopyTexImage1D/2D for `dims` dimensions; sizes
/// include the border (`sizes[k]` = 1 for the dimensions the target lacks).
pub fn check_image_spec(
    dims: usize,
    target: u32,
    level: i32,
    internal_format: i32,
    sizes: [i32; 3],
    border: i32,
) -> GlResult<ImageSpec> {
    let target = ImageTarget::from_gl(target, dims)?;
    let level = check_level(target.target, level)?;
    let base = BaseFormat::from_internal(internal_format)?;
    if border != 0 && border != 1 {
        return Err(GlError::invalid_value(format!(
            "texture border {border} is not 0 or 1"
        )));
    }
    let b = border as usize;
    let max = target.target.max_size() >> level;
    let mut fits = true;
    for &s in sizes.iter().take(dims) {
        if s < 2 * border {
            return Err(GlError::invalid_value(format!(
                "texture size {s} is smaller than twice the border"
            )));
        }
        // A level holds at most GL_MAX_TEXTURE_SIZE >> level texels a side (section
        // 3.8.1 lets the maximum fall with the level; Mesa's rule too): larger cannot be
        // stored at that level, an error on the real target, zeros through the proxy.
        let inner = s as usize - 2 * b;
        if inner > max.max(1) {
            if !target.proxy {
                return Err(GlError::invalid_value(format!(
                    "texture size {inner} (without border) exceeds the maximum {} of level {level}",
                    max.max(1)
                )));
            }
            fits = false;
        }
    }
    if target.target == Target::CubeMap && sizes[0] != sizes[1] {
        return Err(GlError::invalid_value(
            "cube map faces must be square (width = height)",
        ));
    }
    let full = std::array::from_fn(|k| if k < dims { sizes[k] as usize } else { 1 });
    Ok(ImageSpec {
        target,
        level,
        info: LevelInfo {
            full,
            border: b,
            internal_format,
            base,
        },
        fits,
    })
}

/// A sub-region (glTexSubImage, glCopyTexSubImage) in stored coordinates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Region {
    pub target: ImageTarget,
    pub level: usize,
    /// Offsets as given (−border … ).
    pub offset: [i32; 3],
    pub size: [usize; 3],
}

pub fn check_region(
    dims: usize,
    target: u32,
    level: i32,
    offset: [i32; 3],
    size: [i32; 3],
) -> GlResult<Region> {
    let value = target;
    let target = ImageTarget::from_gl(value, dims)?;
    if target.proxy {
        return Err(GlError::bad_enum(
            "texture sub-image target (no proxies)",
            value,
        ));
    }
    let level = check_level(target.target, level)?;
    if size.iter().any(|&s| s < 0) {
        return Err(GlError::invalid_value("negative sub-image size"));
    }
    let mut offset = offset;
    let mut size = size.map(|s| s as usize);
    for k in dims..3 {
        offset[k] = 0;
        size[k] = 1;
    }
    Ok(Region {
        target,
        level,
        offset,
        size,
    })
}

/// A query answer of (values, whether they are enums) as a GetValue. Colours (the border
/// and environment colours) are normalized: glGet*iv maps [0, 1] onto the integer range.
fn values(v: (Vec<f64>, bool)) -> GetValue {
    if v.0.len() == 4 {
        GetValue::Normalized(v.0)
    } else if v.1 {
        GetValue::Enums(v.0.iter().map(|&x| x as u32).collect())
    } else {
        GetValue::Floats(v.0)
    }
}

impl Context {
    /// The client memory an image of `w×h×d` in `src` needs by the unpack state.
    pub fn unpack_layout(&self, size: [usize; 3], src: PixelSource) -> ImageLayout {
        ImageLayout::new(
            size[0],
            size[1],
            size[2],
            src,
            &self.pixel_store.texture_unpack(),
        )
    }

    /// glTexImage1D/2D/3D with the image already unpacked (`pixels` None: a NULL pointer, an
    /// image of undefined — here zero — texels).
    pub fn tex_image(&mut self, spec: &ImageSpec, pixels: &Pixels) -> GlResult {
        let t = spec.target;
        if t.proxy {
            self.texture.proxies[t.target.index()][spec.level] = spec.fits.then_some(spec.info);
            return Ok(());
        }
        let i = &spec.info;
        let empty = Vec::new();
        let rgba = pixels.as_deref().unwrap_or(&empty);
        let image = TexImage::from_rgba(
            i.full,
            t.target.dims(),
            i.border,
            i.internal_format,
            i.base,
            rgba,
        );
        let obj = self.texture.bound_object_mut(t.target);
        obj.set_image(t.face, spec.level, Some(image));
        self.after_image_change(t, spec.level);
        Ok(())
    }

    /// GENERATE_MIPMAP (1.4): a change to the base level recomputes the levels above it.
    fn after_image_change(&mut self, t: ImageTarget, level: usize) {
        let obj = self.texture.bound_object_mut(t.target);
        if !obj.params.generate_mipmap || level as i32 != obj.params.base_level {
            return;
        }
        crate::texture::mipmap::generate(obj, t.face, level);
    }

    /// glTexSubImage1D/2D/3D.
    pub fn tex_sub_image(&mut self, r: &Region, pixels: &Pixels) -> GlResult {
        let dims = r.target.target.dims();
        let obj = self.texture.bound_object_mut(r.target.target);
        let img = obj.image_mut(r.target.face, r.level).ok_or_else(|| {
            GlError::invalid_operation("the texture level has not been defined by glTexImage")
        })?;
        let origin = sub_origin(img, r, dims)?;
        let empty = Vec::new();
        img.write_region(origin, r.size, pixels.as_deref().unwrap_or(&empty));
        self.after_image_change(r.target, r.level);
        Ok(())
    }

    /// The framebuffer's w×h pixels from (x, y) as RGBA (outside the window: 0).
    fn read_framebuffer(&mut self, x: i32, y: i32, w: usize, h: usize) -> Vec<[f32; 4]> {
        self.flush_raster();
        let (fw, fh) = (
            self.framebuffer.width() as i64,
            self.framebuffer.height() as i64,
        );
        let mut out = Vec::with_capacity(w * h);
        for row in 0..h as i64 {
            for col in 0..w as i64 {
                let (px, py) = (x as i64 + col, y as i64 + row);
                let c = match &self.framebuffer.color {
                    Some(c) if px >= 0 && py >= 0 && px < fw && py < fh => {
                        c.get(px as usize, py as usize)
                    }
                    _ => [0, 0, 0, 0],
                };
                out.push(c.map(|v| v as f32 / 255.0));
            }
        }
        out
    }

    /// glCopyTexImage1D/2D: the image from the framebuffer's rectangle at (x, y).
    pub fn copy_tex_image(&mut self, spec: &ImageSpec, x: i32, y: i32) -> GlResult {
        if spec.target.proxy {
            return Err(GlError::invalid_enum(
                "glCopyTexImage takes no proxy target",
            ));
        }
        let [w, h, _] = spec.info.full;
        let rgba = self.read_framebuffer(x, y, w, h);
        self.tex_image(spec, &Some(Arc::new(rgba)))
    }

    /// glCopyTexSubImage1D/2D.
    pub fn copy_tex_sub_image(&mut self, r: &Region, x: i32, y: i32) -> GlResult {
        let dims = r.target.target.dims();
        {
            let obj = self.texture.bound_object(r.target.target);
            let img = obj.image(r.target.face, r.level).ok_or_else(|| {
                GlError::invalid_operation("the texture level has not been defined by glTexImage")
            })?;
            sub_origin(img, r, dims)?;
        }
        let rgba = self.read_framebuffer(x, y, r.size[0], r.size[1]);
        self.tex_sub_image(r, &Some(Arc::new(rgba)))
    }

    /// glGetTexImage: writes the level (border included) packed as `src` by the pack state
    /// into `out` (at least `layout.total` bytes). Nothing for an undefined level.
    pub fn get_tex_image(
        &mut self,
        target: ImageTarget,
        level: usize,
        src: PixelSource,
        out: &mut [u8],
    ) -> GlResult {
        let pack = self.pixel_store.texture_pack();
        let Some(img) = self
            .texture
            .bound_object(target.target)
            .image(target.face, level)
        else {
            return Ok(());
        };
        let [w, h, d] = img.full_size();
        let layout = ImageLayout::new(w, h, d, src, &pack);
        if out.len() < layout.total {
            return Err(GlError::invalid_operation(
                "glGetTexImage: the destination is smaller than the image",
            ));
        }
        let texels = img.texels();
        for z in 0..d {
            for y in 0..h {
                for x in 0..w {
                    let t = texels[(z * h + y) * w + x].map(|c| c as f32 / 255.0);
                    let at = layout.offset(x, y, z);
                    write_rgba(t, &mut out[at..], src, pack.swap_bytes);
                }
            }
        }
        Ok(())
    }

    /// The full sizes of a defined level (for the boundary's glGetTexImage buffer).
    pub fn tex_image_size(&self, target: ImageTarget, level: usize) -> Option<[usize; 3]> {
        self.texture
            .bound_object(target.target)
            .image(target.face, level)
            .map(|i| i.full_size())
    }

    /// glTexParameter on the active unit's binding of `target`.
    pub fn tex_parameter(&mut self, target: u32, p: TexParam) -> GlResult {
        let target = Target::from_gl(target)?;
        // Setting GENERATE_MIPMAP generates nothing: levels follow the next change of the
        // base level (section 3.8.8 of 1.4).
        self.texture.bound_object_mut(target).params.set(p);
        Ok(())
    }

    pub fn get_tex_parameter(&self, target: u32, pname: u32) -> GlResult<GetValue> {
        let target = Target::from_gl(target)?;
        self.texture
            .bound_object(target)
            .params
            .get(pname)
            .map(values)
            .ok_or_else(|| GlError::bad_enum("texture parameter", pname))
    }

    /// glGetTexLevelParameter (proxies included). An undefined level reports zeros and
    /// internal format 1 (table 6.17's initial values).
    pub fn get_tex_level_parameter(
        &self,
        target: u32,
        level: i32,
        pname: u32,
    ) -> GlResult<GetValue> {
        let t = ImageTarget::from_gl_any(target)?;
        if t.target == Target::CubeMap && !t.proxy && target == GL_TEXTURE_CUBE_MAP {
            return Err(GlError::bad_enum("texture level target", target));
        }
        let level = check_level(t.target, level)?;
        let info = if t.proxy {
            self.texture.proxies[t.target.index()][level]
        } else {
            self.texture
                .bound_object(t.target)
                .image(t.face, level)
                .map(|i| i.info())
        };
        let int = |v: usize| Ok(GetValue::int(v as i64));
        let full = info.map_or([0; 3], |i| i.full);
        match pname {
            GL_TEXTURE_WIDTH => int(full[0]),
            GL_TEXTURE_HEIGHT => int(full[1]),
            GL_TEXTURE_DEPTH => int(full[2]),
            GL_TEXTURE_BORDER => int(info.map_or(0, |i| i.border)),
            GL_TEXTURE_INTERNAL_FORMAT => {
                Ok(GetValue::int(info.map_or(1, |i| i.internal_format) as i64))
            }
            GL_TEXTURE_COMPRESSED => Ok(GetValue::bool(false)),
            _ => match info {
                Some(i) => i
                    .base
                    .component_size(pname)
                    .map(|s| GetValue::int(s as i64)),
                None => BaseFormat::Rgba
                    .component_size(pname)
                    .map(|_| GetValue::int(0)),
            }
            .ok_or_else(|| GlError::bad_enum("texture level parameter", pname)),
        }
    }

    /// glTexEnv on the active unit.
    pub fn tex_env(&mut self, p: EnvParam) -> GlResult {
        self.texture.active_unit_mut().env.set(p);
        Ok(())
    }

    pub fn get_tex_env(&self, target: u32, pname: u32) -> GlResult<GetValue> {
        self.texture
            .active_unit()
            .env
            .get(target, pname)
            .map(values)
    }

    /// glTexGen with a mode; GL_INVALID_ENUM for a mode the coordinate does not take.
    pub fn tex_gen_mode(&mut self, coord: u32, mode: u32) -> GlResult {
        let i = texgen::coord_index(coord)?;
        let mode = TexGenMode::from_gl(mode)?;
        if !texgen::mode_allowed(i, mode) {
            return Err(GlError::invalid_enum(format!(
                "{mode:?} is not a texture generation mode for this coordinate"
            )));
        }
        self.texture.active_unit_mut().gen[i].mode = mode;
        Ok(())
    }

    /// glTexGen's planes: GL_OBJECT_PLANE as given, GL_EYE_PLANE times the inverse of the
    /// current modelview matrix.
    pub fn tex_gen_plane(&mut self, coord: u32, pname: u32, p: Vec4) -> GlResult {
        let i = texgen::coord_index(coord)?;
        let mv = *self.transform.modelview();
        let g = &mut self.texture.active_unit_mut().gen[i];
        match pname {
            GL_OBJECT_PLANE => g.object_plane = p,
            GL_EYE_PLANE => g.eye_plane = texgen::eye_plane_at_specification(p, &mv),
            _ => return Err(GlError::bad_enum("glTexGen parameter", pname)),
        }
        Ok(())
    }

    pub fn get_tex_gen(&self, coord: u32, pname: u32) -> GlResult<GetValue> {
        let i = texgen::coord_index(coord)?;
        let g = &self.texture.active_unit().gen[i];
        Ok(match pname {
            GL_TEXTURE_GEN_MODE => GetValue::enumerant(g.mode.to_gl()),
            GL_OBJECT_PLANE => GetValue::floats(&g.object_plane.to_array()),
            GL_EYE_PLANE => GetValue::floats(&g.eye_plane.to_array()),
            _ => return Err(GlError::bad_enum("glGetTexGen parameter", pname)),
        })
    }

    pub fn gen_textures(&mut self, n: i32) -> GlResult<Vec<u32>> {
        if n < 0 {
            return Err(GlError::invalid_value("glGenTextures: n is negative"));
        }
        // Probe the memory the names take (the list returned and the table's entries, a
        // hash table's slot or two each) before taking it: GL_OUT_OF_MEMORY, not an abort.
        let entry = std::mem::size_of::<(u32, Option<crate::texture::object::TextureObject>)>();
        try_vec::<u32>(n as usize, 2 * (entry + 1), "glGenTextures")?;
        Ok(self.texture.objects.gen(n as usize))
    }

    pub fn delete_textures(&mut self, names: &[u32]) {
        self.texture.delete(names);
    }

    pub fn bind_texture(&mut self, target: u32, name: u32) -> GlResult {
        let target = Target::from_gl(target)?;
        self.texture.bind(target, name)
    }

    /// glPrioritizeTextures: names that are no texture, and 0, are ignored.
    pub fn prioritize_textures(&mut self, names: &[u32], priorities: &[f32]) {
        for (&name, &p) in names.iter().zip(priorities) {
            if name == 0 || !self.texture.objects.is_texture(name) {
                continue;
            }
            for t in Target::ALL {
                let o = self.texture.objects.get_mut(t, name);
                if o.target == t {
                    o.params.set(TexParam::Priority(p));
                    break;
                }
            }
        }
    }

    /// glAreTexturesResident: everything softgl holds is resident. GL_INVALID_VALUE if a
    /// name is 0 or no texture.
    pub fn are_textures_resident(&self, names: &[u32]) -> GlResult<bool> {
        if let Some(&bad) = names
            .iter()
            .find(|&&n| n == 0 || !self.texture.objects.is_texture(n))
        {
            return Err(GlError::invalid_value(format!(
                "glAreTexturesResident: {bad} is not a texture"
            )));
        }
        Ok(true)
    }

    pub fn active_texture(&mut self, unit: u32) -> GlResult {
        let u = unit_index(unit)?;
        self.texture.active = u;
        self.transform.texture_unit = u;
        Ok(())
    }

    pub fn client_active_texture(&mut self, unit: u32) -> GlResult {
        self.arrays.client_active = unit_index(unit)?;
        Ok(())
    }

    /// glMultiTexCoord: unit 0's coordinates are the ones glTexCoord sets.
    pub fn multi_tex_coord(&mut self, unit: u32, v: Vec4) -> GlResult {
        self.set_current_tex_coord(unit_index(unit)?, v);
        Ok(())
    }

    /// Sets the current texture coordinates of unit index `unit` (below MAX_TEXTURE_UNITS).
    pub fn set_current_tex_coord(&mut self, unit: usize, v: Vec4) {
        match unit {
            0 => self.current.tex_coord = v,
            u => self.texture.current_coords_above_0[u - 1] = v,
        }
    }

    /// The current texture coordinates of `unit`.
    pub fn current_tex_coord(&self, unit: usize) -> Vec4 {
        match unit {
            0 => self.current.tex_coord,
            u => self.texture.current_coords_above_0[u - 1],
        }
    }

    /// glGet of the texture state; None for other pnames.
    pub fn get_texture(&self, pname: u32) -> Option<GetValue> {
        let t = &self.texture;
        let binding = |target| GetValue::int(t.binding(target) as i64);
        Some(match pname {
            GL_TEXTURE_BINDING_1D => binding(Target::Tex1D),
            GL_TEXTURE_BINDING_2D => binding(Target::Tex2D),
            GL_TEXTURE_BINDING_3D => binding(Target::Tex3D),
            GL_TEXTURE_BINDING_CUBE_MAP => binding(Target::CubeMap),
            GL_ACTIVE_TEXTURE => GetValue::enumerant(GL_TEXTURE0 + t.active as u32),
            GL_CURRENT_RASTER_TEXTURE_COORDS => {
                GetValue::floats(&self.misc.raster_pos.tex_coords[t.active].to_array())
            }
            GL_MAX_TEXTURE_UNITS => GetValue::int(MAX_TEXTURE_UNITS as i64),
            GL_MAX_TEXTURE_SIZE => GetValue::int(Target::Tex2D.max_size() as i64),
            GL_MAX_3D_TEXTURE_SIZE => GetValue::int(Target::Tex3D.max_size() as i64),
            GL_MAX_CUBE_MAP_TEXTURE_SIZE => GetValue::int(Target::CubeMap.max_size() as i64),
            GL_MAX_TEXTURE_LOD_BIAS => GetValue::float(MAX_LOD_BIAS as f64),
            GL_CURRENT_TEXTURE_COORDS => {
                GetValue::floats(&self.current_tex_coord(t.active).to_array())
            }
            _ => return None,
        })
    }
}

/// The stored origin of a sub-region, GL_INVALID_VALUE when it leaves the image: offsets
/// from −border, offset + size up to the size + border (the reference pages' rule).
fn sub_origin(img: &TexImage, r: &Region, dims: usize) -> GlResult<[usize; 3]> {
    let b = img.border as i64;
    let inner = [img.width, img.height, img.depth];
    let mut origin = [0usize; 3];
    for k in 0..dims {
        let (o, s) = (r.offset[k] as i64, r.size[k] as i64);
        if o < -b || o + s > inner[k] as i64 + b {
            return Err(GlError::invalid_value(format!(
                "sub-image {o} + {s} is outside the level (−{b} … {})",
                inner[k] as i64 + b
            )));
        }
        origin[k] = (o + b) as usize;
    }
    Ok(origin)
}
