//! Texture objects (section 3.8.12): names, targets, the images of each level (and face), the
//! per-object parameters, and mipmap completeness (section 3.8.10).

use std::collections::HashMap;
use std::sync::Arc;

use super::image::TexImage;
use super::params::TexParams;
use super::sampler::CompleteTexture;
use crate::error::{GlError, GlResult};
use crate::gl::*;

pub use super::target::{Target, MAX_3D_TEXTURE_SIZE, MAX_LEVELS, MAX_TEXTURE_SIZE};

/// The target argument of glTexImage / glTexSubImage / glGetTexLevelParameter: a texture
/// target (a cube map face) or a proxy.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ImageTarget {
    pub target: Target,
    /// 0 … 5 for the cube map faces (+X, −X, +Y, −Y, +Z, −Z), 0 otherwise.
    pub face: usize,
    pub proxy: bool,
}

impl ImageTarget {
    /// Decodes `v` for a command taking images of `dims` dimensions (1, 2 or 3).
    pub fn from_gl(v: u32, dims: usize) -> GlResult<ImageTarget> {
        let t = |target, face, proxy| ImageTarget {
            target,
            face,
            proxy,
        };
        let it = match v {
            GL_TEXTURE_1D => t(Target::Tex1D, 0, false),
            GL_PROXY_TEXTURE_1D => t(Target::Tex1D, 0, true),
            GL_TEXTURE_2D => t(Target::Tex2D, 0, false),
            GL_PROXY_TEXTURE_2D => t(Target::Tex2D, 0, true),
            GL_TEXTURE_3D => t(Target::Tex3D, 0, false),
            GL_PROXY_TEXTURE_3D => t(Target::Tex3D, 0, true),
            GL_PROXY_TEXTURE_CUBE_MAP => t(Target::CubeMap, 0, true),
            f if (GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z).contains(&f) => {
                t(
                    Target::CubeMap,
                    (f - GL_TEXTURE_CUBE_MAP_POSITIVE_X) as usize,
                    false,
                )
            }
            _ => return Err(GlError::bad_enum("texture image target", v)),
        };
        if it.target.dims() != dims {
            return Err(GlError::bad_enum(
                "texture image target for this many dimensions",
                v,
            ));
        }
        Ok(it)
    }

    /// For glGetTexLevelParameter, which takes every dimension's targets.
    pub fn from_gl_any(v: u32) -> GlResult<ImageTarget> {
        (1..=3)
            .find_map(|d| ImageTarget::from_gl(v, d).ok())
            .ok_or_else(|| GlError::bad_enum("texture image target", v))
    }
}

/// One texture object.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureObject {
    pub target: Target,
    pub params: TexParams,
    /// `faces` × MAX_LEVELS images; Arc so that a snapshot taken for drawing keeps the
    /// texels it samples while the program replaces them (copy on write).
    images: Vec<Option<Arc<TexImage>>>,
}

impl TextureObject {
    pub fn new(target: Target) -> Self {
        TextureObject {
            target,
            params: TexParams::default(),
            images: vec![None; target.faces() * MAX_LEVELS],
        }
    }

    pub fn image(&self, face: usize, level: usize) -> Option<&TexImage> {
        self.images
            .get(face * MAX_LEVELS + level)
            .and_then(|i| i.as_deref())
    }

    pub fn image_arc(&self, face: usize, level: usize) -> Option<&Arc<TexImage>> {
        self.images
            .get(face * MAX_LEVELS + level)
            .and_then(|i| i.as_ref())
    }

    pub fn image_mut(&mut self, face: usize, level: usize) -> Option<&mut TexImage> {
        self.images
            .get_mut(face * MAX_LEVELS + level)
            .and_then(|i| i.as_mut())
            .map(Arc::make_mut)
    }

    pub fn set_image(&mut self, face: usize, level: usize, image: Option<TexImage>) {
        if let Some(slot) = self.images.get_mut(face * MAX_LEVELS + level) {
            *slot = image.map(Arc::new);
        }
    }

    /// Section 3.8.10: the levels base … q the texture samples, when it is complete for its
    /// minification filter (cube maps: cube complete as well). None makes the unit behave as
    /// if texturing were disabled (2.1, section 3.8.16).
    pub fn complete(&self) -> Option<CompleteTexture> {
        let p = &self.params;
        let b = usize::try_from(p.base_level).ok()?;
        if b >= MAX_LEVELS || p.base_level > p.max_level {
            return None;
        }
        let base = self.image(0, b)?;
        let dims = self.target.dims();
        let size0 = [base.width, base.height, base.depth];
        if size0[..dims].contains(&0) {
            return None;
        }
        let largest = size0[..dims].iter().copied().max().unwrap_or(1);
        // p = ⌊log2(largest)⌋ + b, q = min(p, MAX_LEVEL).
        let p_level = largest.ilog2() as usize + b;
        let q = if p.min_filter.uses_mipmaps() {
            p_level.min(p.max_level as usize).min(MAX_LEVELS - 1)
        } else {
            b
        };
        let mut levels = Vec::with_capacity(self.target.faces() * (q - b + 1));
        for face in 0..self.target.faces() {
            let mut size = size0;
            for level in b..=q {
                let img = self.image_arc(face, level)?;
                let same = img.base == base.base
                    && img.internal_format == base.internal_format
                    && img.border == base.border
                    && [img.width, img.height, img.depth][..dims] == size[..dims];
                if !same {
                    return None;
                }
                levels.push(img.clone());
                size = size.map(|s| (s / 2).max(1));
            }
        }
        if self.target == Target::CubeMap && base.width != base.height {
            return None;
        }
        Some(CompleteTexture::new(
            self.target,
            levels,
            q - b + 1,
            self.params,
        ))
    }
}

/// The named texture objects of a context, and the default (name 0) object of each target.
#[derive(Clone, Debug)]
pub struct TextureTable {
    /// Names given out by glGenTextures or used by glBindTexture; None until first bound.
    objects: HashMap<u32, Option<TextureObject>>,
    defaults: [TextureObject; 4],
    next_name: u32,
}

impl Default for TextureTable {
    fn default() -> Self {
        TextureTable {
            objects: HashMap::new(),
            defaults: Target::ALL.map(TextureObject::new),
            next_name: 1,
        }
    }
}

impl TextureTable {
    /// glGenTextures: `n` names not in use (they name no object until bound).
    pub fn gen(&mut self, n: usize) -> Vec<u32> {
        let mut names = Vec::with_capacity(n);
        while names.len() < n {
            let name = self.next_name;
            self.next_name = self.next_name.wrapping_add(1).max(1);
            if let std::collections::hash_map::Entry::Vacant(e) = self.objects.entry(name) {
                e.insert(None);
                names.push(name);
            }
        }
        names
    }

    /// glIsTexture: a name of a texture object that has been bound (section 3.8.12).
    pub fn is_texture(&self, name: u32) -> bool {
        matches!(self.objects.get(&name), Some(Some(_)))
    }

    /// glBindTexture's check and creation: the object `name` for `target`, created on first
    /// bind; GL_INVALID_OPERATION when it was created with another target.
    pub fn bind(&mut self, target: Target, name: u32) -> GlResult {
        if name == 0 {
            return Ok(());
        }
        let slot = self.objects.entry(name).or_insert(None);
        match slot {
            Some(o) if o.target != target => Err(GlError::invalid_operation(format!(
                "texture {name} was created as {:?}, not {target:?}",
                o.target
            ))),
            Some(_) => Ok(()),
            None => {
                *slot = Some(TextureObject::new(target));
                Ok(())
            }
        }
    }

    /// glDeleteTextures of one name (0 and unused names are ignored). The caller rebinds 0
    /// wherever it was bound.
    pub fn delete(&mut self, name: u32) -> bool {
        name != 0 && self.objects.remove(&name).is_some()
    }

    /// The object bound as `name` to `target` (0: the target's default).
    pub fn get(&self, target: Target, name: u32) -> &TextureObject {
        match self.objects.get(&name) {
            Some(Some(o)) if name != 0 && o.target == target => o,
            _ => &self.defaults[target.index()],
        }
    }

    pub fn get_mut(&mut self, target: Target, name: u32) -> &mut TextureObject {
        let named =
            name != 0 && matches!(self.objects.get(&name), Some(Some(o)) if o.target == target);
        if named {
            if let Some(Some(o)) = self.objects.get_mut(&name) {
                return o;
            }
        }
        &mut self.defaults[target.index()]
    }
}
