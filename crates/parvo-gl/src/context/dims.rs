//! 1D and 3D texture objects (GL 1.5 §3.8.1–3.8.2, §3.8.12): the
//! GL_TEXTURE_1D and GL_TEXTURE_3D bindings of each unit and their image
//! commands — glTexImage1D/3D, glTexSubImage1D/3D, glCopyTexImage1D,
//! glCopyTexSubImage1D/3D.
//!
//! As for cube maps, a name's target is fixed by its first bind, and name
//! 0 names a default object per target. A border of 1 is accepted and
//! stripped, as glTexImage2D does (the border colour stands in for it);
//! sides need not be powers of two (as for 2D). 3D client images are
//! unpacked slice by slice with GL_UNPACK_IMAGE_HEIGHT (rows per slice in
//! memory, 0: the height) and GL_UNPACK_SKIP_IMAGES (slices skipped
//! first), §3.8.1.

use super::{Context, GlError, GlResult, TextureTarget};
use parvo::color::from_unorm8;
use parvo::texture::{
    BaseFormat, PixelFormat, PixelType, Texture, MAX_3D_LEVELS, MAX_3D_TEXTURE_SIZE,
};
use parvo::MAX_TEXTURE_SIZE;
use std::sync::Arc;

/// The largest level of a 1D texture: log2(GL_MAX_TEXTURE_SIZE).
const MAX_LEVEL_1D: i32 = super::textures::MAX_LEVEL;

/// The largest level of a 3D texture: log2(GL_MAX_3D_TEXTURE_SIZE).
const MAX_LEVEL_3D: i32 = MAX_3D_LEVELS as i32 - 1;

/// Checks a level, a border and sides against the largest side `max` of
/// level 0: GL_INVALID_VALUE for a level outside 0 ..= log2(max), a border
/// other than 0 or 1, or a side below 2·border or over max/2^level +
/// 2·border (GL 1.5 §3.8.1).
fn check_sides(level: i32, max_level: i32, max: u32, sides: &[i32], border: i32) -> GlResult {
    if !(0..=max_level).contains(&level) || !(0..=1).contains(&border) {
        return Err(GlError::InvalidValue);
    }
    let most = (max >> level) as i32 + 2 * border;
    if sides.iter().any(|&n| n < 2 * border || n > most) {
        return Err(GlError::InvalidValue);
    }
    Ok(())
}

/// The inner (w − 2b) x (h − 2b) x (d − 2b) pixels of a volume with a
/// border of `b` (i fastest); `h` and `d` of 1 carry no border (1D images).
fn strip_volume(px: Vec<[f32; 4]>, size: [u32; 3], b: [u32; 3]) -> Vec<[f32; 4]> {
    if b == [0; 3] {
        return px;
    }
    let [w, h, d] = size.map(|v| v as usize);
    let [bi, bj, bk] = b.map(|v| v as usize);
    let mut out = Vec::with_capacity((w - 2 * bi) * (h - 2 * bj) * (d - 2 * bk));
    for k in bk..d - bk {
        for j in bj..h - bj {
            let row = (k * h + j) * w;
            out.extend_from_slice(&px[row + bi..row + w - bi]);
        }
    }
    out
}

impl Context {
    /// The map of 1D or 3D textures.
    fn dims_map(
        &mut self,
        target: TextureTarget,
    ) -> GlResult<&mut std::collections::HashMap<u32, Arc<Texture>>> {
        match target {
            TextureTarget::Texture1D => Ok(&mut self.textures_1d),
            TextureTarget::Texture3D => Ok(&mut self.textures_3d),
            _ => Err(GlError::InvalidEnum),
        }
    }

    /// The name bound to `target` (GL_TEXTURE_1D or GL_TEXTURE_3D) on the
    /// active unit.
    fn dims_binding(&self, target: TextureTarget) -> u32 {
        let unit = &self.state.units[self.state.active_unit];
        match target {
            TextureTarget::Texture3D => unit.binding_3d,
            _ => unit.binding_1d,
        }
    }

    /// glBindTexture(GL_TEXTURE_1D or GL_TEXTURE_3D, `name`).
    pub(super) fn bind_dims(&mut self, target: TextureTarget, name: u32) -> GlResult {
        if self.created_for(name).is_some_and(|t| t != target) {
            return Err(GlError::InvalidOperation);
        }
        let fresh = match target {
            TextureTarget::Texture3D => Texture::new_3d,
            _ => Texture::new_1d,
        };
        self.dims_map(target)?
            .entry(name)
            .or_insert_with(|| Arc::new(fresh()));
        let unit = &mut self.state.units[self.state.active_unit];
        match target {
            TextureTarget::Texture3D => unit.binding_3d = name,
            _ => unit.binding_1d = name,
        }
        Ok(())
    }

    /// Deletes 1D or 3D texture `name` (not 0), if there is one: the units
    /// it was bound to revert to that target's default texture.
    pub(super) fn delete_dims(&mut self, name: u32) {
        if self.textures_1d.remove(&name).is_some() {
            for unit in &mut self.state.units {
                if unit.binding_1d == name {
                    unit.binding_1d = 0;
                }
            }
        }
        if self.textures_3d.remove(&name).is_some() {
            for unit in &mut self.state.units {
                if unit.binding_3d == name {
                    unit.binding_3d = 0;
                }
            }
        }
    }

    /// The texture bound to GL_TEXTURE_1D or GL_TEXTURE_3D on the active
    /// unit.
    pub(super) fn bound_dims(&self, target: TextureTarget) -> Option<&Texture> {
        let name = self.dims_binding(target);
        let map = match target {
            TextureTarget::Texture1D => &self.textures_1d,
            TextureTarget::Texture3D => &self.textures_3d,
            _ => return None,
        };
        map.get(&name).map(|t| t.as_ref())
    }

    /// The texture bound to GL_TEXTURE_1D or GL_TEXTURE_3D, mutable.
    pub(super) fn bound_dims_mut(&mut self, target: TextureTarget) -> GlResult<&mut Texture> {
        let name = self.dims_binding(target);
        let fresh = match target {
            TextureTarget::Texture3D => Texture::new_3d,
            _ => Texture::new_1d,
        };
        let tex = self
            .dims_map(target)?
            .entry(name)
            .or_insert_with(|| Arc::new(fresh()));
        Ok(Arc::make_mut(tex))
    }

    /// Client pixels of a `w` x `h` x `d` image unpacked as glTexImage3D
    /// takes them: slice k starts (GL_UNPACK_SKIP_IMAGES + k) slices into
    /// `data`, a slice being GL_UNPACK_IMAGE_HEIGHT rows (the height when
    /// 0) of the unpack modes' row stride; each slice as glTexImage2D
    /// unpacks an image (i fastest, then j, then k).
    pub(crate) fn unpack_volume(
        &self,
        size: [u32; 3],
        format: PixelFormat,
        ty: PixelType,
        data: &[u8],
    ) -> GlResult<Vec<[f32; 4]>> {
        let [w, h, d] = size;
        let layout = self.state.unpack.layout(w, h, format, ty)?;
        let modes = &self.state.pixels.unpack_modes;
        let rows = if modes.image_height > 0 {
            modes.image_height
        } else {
            h
        };
        let slice = layout.row_stride as u128 * rows as u128;
        let mut out = Vec::new();
        for k in 0..d {
            let start = slice * (modes.skip_images as u128 + k as u128);
            let start = usize::try_from(start).map_err(|_| GlError::InvalidOperation)?;
            let bytes = data.get(start..).ok_or(GlError::InvalidOperation)?;
            let bytes = &bytes[..layout.needed.min(bytes.len())];
            out.extend(self.unpack_texels(w, h, format, ty, bytes)?);
        }
        Ok(out)
    }

    /// glTexImage1D: specifies `level` of the bound 1D texture, a
    /// `width`-texel image (border stripped), from client pixels or, with
    /// `data` `None`, storage only. A depth internal format takes
    /// GL_DEPTH_COMPONENT pixels (ARB_depth_texture) and only those.
    /// Errors: GL_INVALID_ENUM for another target; GL_INVALID_VALUE for
    /// the level, border or width; GL_INVALID_OPERATION for a depth
    /// format mismatch, short data, or inside glBegin/glEnd.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image_1d(
        &mut self,
        level: i32,
        internal: BaseFormat,
        width: i32,
        border: i32,
        format: PixelFormat,
        ty: PixelType,
        data: Option<&[u8]>,
    ) -> GlResult {
        self.command(|c| {
            let depth_internal = internal == BaseFormat::DepthComponent;
            if depth_internal != (format == PixelFormat::DepthComponent) {
                return Err(GlError::InvalidOperation);
            }
            check_sides(level, MAX_LEVEL_1D, MAX_TEXTURE_SIZE, &[width], border)?;
            let (w, b) = (width as u32, border as u32);
            let pixels = match data {
                None => None,
                Some(bytes) => {
                    let px = c.unpack_texels(w, 1, format, ty, bytes)?;
                    Some(strip_volume(px, [w, 1, 1], [b, 0, 0]))
                }
            };
            let tex = c.bound_dims_mut(TextureTarget::Texture1D)?;
            tex.upload(level as usize, internal, w - 2 * b, 1, pixels.as_deref())?;
            super::textures::regenerate_if_auto(tex, level)
        })
    }

    /// glTexImage3D: specifies `level` of the bound 3D texture, a
    /// `width` x `height` x `depth` image (border stripped on every side),
    /// from client pixels unpacked with [`Context::unpack_volume`] or, with
    /// `data` `None`, storage only. Errors: GL_INVALID_VALUE for the level
    /// (past log2(GL_MAX_3D_TEXTURE_SIZE)), border or sides;
    /// GL_INVALID_OPERATION for a depth format (no 3D depth textures in
    /// ARB_depth_texture), short data, or inside glBegin/glEnd.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image_3d(
        &mut self,
        level: i32,
        internal: BaseFormat,
        size: [i32; 3],
        border: i32,
        format: PixelFormat,
        ty: PixelType,
        data: Option<&[u8]>,
    ) -> GlResult {
        self.command(|c| {
            if internal == BaseFormat::DepthComponent || format == PixelFormat::DepthComponent {
                return Err(GlError::InvalidOperation);
            }
            check_sides(level, MAX_LEVEL_3D, MAX_3D_TEXTURE_SIZE, &size, border)?;
            let b = border as u32;
            let full = size.map(|v| v as u32);
            let inner = full.map(|v| v - 2 * b);
            let pixels = match data {
                None => None,
                Some(bytes) => {
                    let px = c.unpack_volume(full, format, ty, bytes)?;
                    Some(strip_volume(px, full, [b; 3]))
                }
            };
            let tex = c.bound_dims_mut(TextureTarget::Texture3D)?;
            tex.upload_3d(level as usize, internal, inner, pixels.as_deref())?;
            super::textures::regenerate_if_auto(tex, level)
        })
    }

    /// glTexSubImage1D: replaces texels `xoffset .. xoffset + width` of
    /// `level` of the bound 1D texture. Errors: GL_INVALID_VALUE for the
    /// level, a negative offset or width, or a span leaving the level;
    /// GL_INVALID_OPERATION for a level not defined (or a depth level
    /// given colour pixels, and the reverse).
    #[allow(clippy::too_many_arguments)]
    pub fn tex_sub_image_1d(
        &mut self,
        level: i32,
        xoffset: i32,
        width: i32,
        format: PixelFormat,
        ty: PixelType,
        data: &[u8],
    ) -> GlResult {
        self.command(|c| {
            if !(0..=MAX_LEVEL_1D).contains(&level) || width < 0 || xoffset < 0 {
                return Err(GlError::InvalidValue);
            }
            let tex = c.bound_dims_mut(TextureTarget::Texture1D)?;
            let Some(f) = tex.level_format(level as usize) else {
                return Err(GlError::InvalidOperation);
            };
            if (f == BaseFormat::DepthComponent) != (format == PixelFormat::DepthComponent) {
                return Err(GlError::InvalidOperation);
            }
            let w = width as u32;
            let rgba = c.unpack_texels(w, 1, format, ty, data)?;
            let tex = c.bound_dims_mut(TextureTarget::Texture1D)?;
            tex.sub_image(level as usize, xoffset as u32, 0, w, 1, &rgba)?;
            super::textures::regenerate_if_auto(tex, level)
        })
    }

    /// glTexSubImage3D: replaces the `size` box at `offset` of `level` of
    /// the bound 3D texture with client pixels unpacked as glTexImage3D
    /// unpacks them. Errors: GL_INVALID_VALUE for the level, negative
    /// offsets or sides, or a box leaving the level; GL_INVALID_OPERATION
    /// for a level not defined.
    pub fn tex_sub_image_3d(
        &mut self,
        level: i32,
        offset: [i32; 3],
        size: [i32; 3],
        format: PixelFormat,
        ty: PixelType,
        data: &[u8],
    ) -> GlResult {
        self.command(|c| {
            if !(0..=MAX_LEVEL_3D).contains(&level) {
                return Err(GlError::InvalidValue);
            }
            if offset.iter().chain(&size).any(|&v| v < 0) {
                return Err(GlError::InvalidValue);
            }
            if format == PixelFormat::DepthComponent {
                return Err(GlError::InvalidOperation);
            }
            let tex = c.bound_dims_mut(TextureTarget::Texture3D)?;
            if tex.level(level as usize).is_none() {
                return Err(GlError::InvalidOperation);
            }
            let size = size.map(|v| v as u32);
            let rgba = c.unpack_volume(size, format, ty, data)?;
            let tex = c.bound_dims_mut(TextureTarget::Texture3D)?;
            tex.sub_image_3d(level as usize, offset.map(|v| v as u32), size, &rgba)?;
            super::textures::regenerate_if_auto(tex, level)
        })
    }

    /// glCopyTexImage1D (GL 1.5 §3.8.2): specifies `level` of the bound 1D
    /// texture from the `width` pixels of the colour buffer's row at
    /// window (x, y) (a border of 1: its two ends, stripped). Pixels from
    /// outside the framebuffer are zero (GL: undefined). A depth format
    /// copies the depth buffer. Errors as glTexImage1D's.
    pub fn copy_tex_image_1d(
        &mut self,
        level: i32,
        internal: BaseFormat,
        x: i32,
        y: i32,
        width: i32,
        border: i32,
    ) -> GlResult {
        self.command(|c| {
            check_sides(level, MAX_LEVEL_1D, MAX_TEXTURE_SIZE, &[width], border)?;
            let (w, b) = (width as u32, border as u32);
            let rgba: Vec<[f32; 4]> = if internal == BaseFormat::DepthComponent {
                let d = c.framebuffer.read_depth(x, y, w, 1);
                d.iter().map(|&v| [v, 0.0, 0.0, 1.0]).collect()
            } else {
                let px = c.framebuffer.read_rgba8(x, y, w, 1);
                px.iter().map(|p| p.map(from_unorm8)).collect()
            };
            let rgba = strip_volume(rgba, [w, 1, 1], [b, 0, 0]);
            let tex = c.bound_dims_mut(TextureTarget::Texture1D)?;
            tex.upload(level as usize, internal, w - 2 * b, 1, Some(&rgba))?;
            super::textures::regenerate_if_auto(tex, level)
        })
    }

    /// glCopyTexSubImage1D: replaces texels `xoffset .. xoffset + width`
    /// of `level` of the bound 1D texture with the colour buffer's row at
    /// window (x, y) (depths for a depth level). Errors as
    /// glTexSubImage1D's.
    pub fn copy_tex_sub_image_1d(
        &mut self,
        level: i32,
        xoffset: i32,
        x: i32,
        y: i32,
        width: i32,
    ) -> GlResult {
        self.command(|c| {
            if !(0..=MAX_LEVEL_1D).contains(&level) || width < 0 || xoffset < 0 {
                return Err(GlError::InvalidValue);
            }
            let w = width as u32;
            let tex = c.bound_dims_mut(TextureTarget::Texture1D)?;
            let Some(format) = tex.level_format(level as usize) else {
                return Err(GlError::InvalidOperation);
            };
            let rgba: Vec<[f32; 4]> = if format == BaseFormat::DepthComponent {
                let d = c.framebuffer.read_depth(x, y, w, 1);
                d.iter().map(|&v| [v, 0.0, 0.0, 1.0]).collect()
            } else {
                let px = c.framebuffer.read_rgba8(x, y, w, 1);
                px.iter().map(|p| p.map(from_unorm8)).collect()
            };
            let tex = c.bound_dims_mut(TextureTarget::Texture1D)?;
            tex.sub_image(level as usize, xoffset as u32, 0, w, 1, &rgba)?;
            super::textures::regenerate_if_auto(tex, level)
        })
    }

    /// glCopyTexSubImage3D: replaces the `width` x `height` rectangle at
    /// (`xoffset`, `yoffset`) of slice `zoffset` of `level` of the bound 3D
    /// texture with the colour buffer's rectangle at window (x, y).
    /// Errors: GL_INVALID_VALUE for the level, negative sizes or offsets,
    /// or a rectangle leaving the level; GL_INVALID_OPERATION for a level
    /// not defined.
    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_sub_image_3d(
        &mut self,
        level: i32,
        offset: [i32; 3],
        x: i32,
        y: i32,
        width: i32,
        height: i32,
    ) -> GlResult {
        self.command(|c| {
            if !(0..=MAX_LEVEL_3D).contains(&level) {
                return Err(GlError::InvalidValue);
            }
            if offset.iter().chain(&[width, height]).any(|&v| v < 0) {
                return Err(GlError::InvalidValue);
            }
            let tex = c.bound_dims_mut(TextureTarget::Texture3D)?;
            if tex.level(level as usize).is_none() {
                return Err(GlError::InvalidOperation);
            }
            let (w, h) = (width as u32, height as u32);
            let px = c.framebuffer.read_rgba8(x, y, w, h);
            let rgba: Vec<[f32; 4]> = px.iter().map(|p| p.map(from_unorm8)).collect();
            let tex = c.bound_dims_mut(TextureTarget::Texture3D)?;
            let offset = offset.map(|v| v as u32);
            tex.sub_image_3d(level as usize, offset, [w, h, 1], &rgba)?;
            super::textures::regenerate_if_auto(tex, level)
        })
    }
}
