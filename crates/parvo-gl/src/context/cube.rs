//! Cube-map texture objects (ARB_texture_cube_map, GL 1.5 §3.8.6,
//! §3.8.12): the GL_TEXTURE_CUBE_MAP binding of each unit, the face
//! targets of the image commands, and the object lookups the texture
//! commands share with GL_TEXTURE_2D.
//!
//! A texture name names a 2D texture or a cube map, fixed by the first
//! glBindTexture that creates it; binding it to the other target is
//! GL_INVALID_OPERATION. Name 0 names two default objects, one per target.

use super::{Context, GlError, GlResult, TextureTarget};
use parvo::texture::{pixel, CubeFace, PixelFormat, PixelType, Texture};
use std::sync::Arc;

impl Context {
    /// Whether `name` names a texture object of either target.
    pub(super) fn names_a_texture(&self, name: u32) -> bool {
        self.created_for(name).is_some()
    }

    /// The target the object named `name` (not 0) was created for by its
    /// first bind, if any.
    pub(super) fn created_for(&self, name: u32) -> Option<TextureTarget> {
        if name == 0 {
            return None;
        }
        [
            (&self.textures, TextureTarget::Texture2D),
            (&self.cube_textures, TextureTarget::CubeMap),
            (&self.textures_1d, TextureTarget::Texture1D),
            (&self.textures_3d, TextureTarget::Texture3D),
        ]
        .into_iter()
        .find(|(map, _)| map.contains_key(&name))
        .map(|(_, target)| target)
    }

    /// glBindTexture(GL_TEXTURE_CUBE_MAP, `name`).
    pub(super) fn bind_cube_map(&mut self, name: u32) -> GlResult {
        if self
            .created_for(name)
            .is_some_and(|t| t != TextureTarget::CubeMap)
        {
            return Err(GlError::InvalidOperation);
        }
        self.cube_textures
            .entry(name)
            .or_insert_with(|| Arc::new(Texture::new_cube()));
        let unit = self.state.active_unit;
        self.state.units[unit].cube_binding = name;
        Ok(())
    }

    /// Deletes cube map `name` (not 0), if there is one: the units it was
    /// bound to revert to the default cube map.
    pub(super) fn delete_cube_map(&mut self, name: u32) {
        if self.cube_textures.remove(&name).is_some() {
            for unit in &mut self.state.units {
                if unit.cube_binding == name {
                    unit.cube_binding = 0;
                }
            }
        }
    }

    /// The cube map bound to the active unit, mutable.
    pub(super) fn bound_cube_map_mut(&mut self) -> &mut Texture {
        let name = self.state.units[self.state.active_unit].cube_binding;
        let tex = self
            .cube_textures
            .entry(name)
            .or_insert_with(|| Arc::new(Texture::new_cube()));
        Arc::make_mut(tex)
    }

    /// The cube map bound to GL_TEXTURE_CUBE_MAP on the active unit.
    pub fn bound_cube_map(&self) -> Option<&Texture> {
        let name = self.state.units[self.state.active_unit].cube_binding;
        self.cube_textures.get(&name).map(|t| t.as_ref())
    }

    /// The texture object bound to object target `target` on the active
    /// unit (`None` for a face target).
    pub fn bound_object(&self, target: TextureTarget) -> Option<&Texture> {
        match target {
            TextureTarget::Texture2D => self.bound_texture(),
            TextureTarget::CubeMap => self.bound_cube_map(),
            TextureTarget::Texture1D | TextureTarget::Texture3D => self.bound_dims(target),
            TextureTarget::CubeMapFace(_) => None,
        }
    }

    /// The levels image target `target` names on the active unit: the
    /// bound 2D texture's, or one face's of the bound cube map (`None` for
    /// GL_TEXTURE_CUBE_MAP).
    pub fn bound_image_levels(&self, target: TextureTarget) -> Option<&Texture> {
        match target {
            TextureTarget::Texture2D => self.bound_texture(),
            TextureTarget::Texture1D | TextureTarget::Texture3D => self.bound_dims(target),
            TextureTarget::CubeMapFace(face) => self.bound_cube_map()?.face(face),
            TextureTarget::CubeMap => None,
        }
    }

    /// The object of object target `target`, mutable: GL_INVALID_ENUM for
    /// a face target.
    pub(super) fn object_texture_mut(&mut self, target: TextureTarget) -> GlResult<&mut Texture> {
        match target {
            TextureTarget::Texture2D => Ok(self.bound_texture_mut()),
            TextureTarget::CubeMap => Ok(self.bound_cube_map_mut()),
            TextureTarget::Texture1D | TextureTarget::Texture3D => self.bound_dims_mut(target),
            TextureTarget::CubeMapFace(_) => Err(GlError::InvalidEnum),
        }
    }

    /// glTexSubImage2D of face `face` of the bound cube map; `rect` is
    /// (xoffset, yoffset, width, height), already checked non-negative.
    pub(super) fn cube_sub_image(
        &mut self,
        face: CubeFace,
        level: i32,
        rect: [i32; 4],
        format: PixelFormat,
        ty: PixelType,
        data: &[u8],
    ) -> GlResult {
        let store = self.state.unpack;
        let tex = self.bound_cube_map_mut();
        if tex
            .face(face)
            .and_then(|f| f.level(level as usize))
            .is_none()
        {
            return Err(GlError::InvalidOperation);
        }
        let [x, y, w, h] = rect.map(|v| v as u32);
        let rgba = pixel::unpack(w, h, format, ty, &store, data)?;
        tex.face_sub_image(face, level as usize, x, y, w, h, &rgba)?;
        regenerate_face_if_auto(tex, face, level)
    }
}

/// GL 1.4 §3.8.8 for a cube map: with GL_GENERATE_MIPMAP on, a change to a
/// face's base level regenerates that face's levels after it.
pub(super) fn regenerate_face_if_auto(tex: &mut Texture, face: CubeFace, level: i32) -> GlResult {
    if tex.generation.auto && level as u32 == tex.sampler.base_level {
        let linear_light = tex.generation.linear_light;
        tex.generate_face_mipmaps(face, linear_light)?;
    }
    Ok(())
}
