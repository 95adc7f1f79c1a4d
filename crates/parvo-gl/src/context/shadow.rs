//! Shadow mapping's commands: depth textures (ARB_depth_texture),
//! glCopyTexImage2D and glCopyTexSubImage2D (GL 1.5 §3.8.2), glPolygonOffset
//! (GL 1.5 §3.5.5) and glReadPixels of depth (§4.3.2). The texture
//! comparison's parameters (ARB_shadow) are [`TexParam`](super::TexParam)s.
//!
//! Copies read the framebuffer as glReadPixels does: the colour buffer for
//! a colour internal format, the depth buffer for a depth one. GL leaves
//! the texels copied from outside the framebuffer undefined; parvo makes
//! them zero — transparent black for colour, depth 0 — as its glReadPixels
//! reads such pixels (`Framebuffer::read_rgba8`, `read_depth`).

use super::{Context, GlError, GlResult, TextureTarget};
use parvo::color::from_unorm8;
use parvo::raster::PolygonOffset;
use parvo::texture::{pixel, BaseFormat, DepthPrecision, PixelFormat, PixelType};
use parvo::MAX_TEXTURE_SIZE;

/// glPolygonOffset's state (GL 1.5 §3.5.5, table 6.13).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PolygonOffsetState {
    /// GL_POLYGON_OFFSET_FACTOR.
    pub factor: f32,
    /// GL_POLYGON_OFFSET_UNITS.
    pub units: f32,
    /// GL_POLYGON_OFFSET_FILL: offsets the depth of filled polygons.
    pub fill: bool,
    /// GL_POLYGON_OFFSET_LINE (recorded: parvo draws no lines yet).
    pub line: bool,
    /// GL_POLYGON_OFFSET_POINT (recorded: parvo draws no points yet).
    pub point: bool,
}

impl PolygonOffsetState {
    /// The offset a draw of filled polygons applies, if any.
    pub fn for_fill(&self) -> Option<PolygonOffset> {
        self.fill.then_some(PolygonOffset {
            factor: self.factor,
            units: self.units,
        })
    }
}

/// The internal format of glCopyTexImage2D: a colour base format, or a
/// depth format with its precision.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CopyFormat {
    /// A colour base format: the colour buffer is read.
    /// ([`BaseFormat::DepthComponent`] here means the unsized
    /// GL_DEPTH_COMPONENT.)
    Color(BaseFormat),
    /// GL_DEPTH_COMPONENT, _16, _24 or _32: the depth buffer is read.
    Depth(DepthPrecision),
}

impl From<BaseFormat> for CopyFormat {
    fn from(f: BaseFormat) -> CopyFormat {
        match f {
            BaseFormat::DepthComponent => CopyFormat::Depth(DepthPrecision::UNSIZED),
            f => CopyFormat::Color(f),
        }
    }
}

impl From<DepthPrecision> for CopyFormat {
    fn from(p: DepthPrecision) -> CopyFormat {
        CopyFormat::Depth(p)
    }
}

/// The largest mip level index.
const MAX_LEVEL: i32 = super::textures::MAX_LEVEL;

/// Checks the level, border and size of a glTexImage2D-shaped command:
/// GL_INVALID_VALUE for a level outside 0..=log2(max), a border other
/// than 0 or 1, or a side below 2·border or over max/2^level + 2·border.
fn check_image_args(level: i32, width: i32, height: i32, border: i32) -> GlResult {
    if !(0..=MAX_LEVEL).contains(&level) || !(0..=1).contains(&border) {
        return Err(GlError::InvalidValue);
    }
    let max = (MAX_TEXTURE_SIZE >> level) as i32 + 2 * border;
    if width < 2 * border || height < 2 * border || width > max || height > max {
        return Err(GlError::InvalidValue);
    }
    Ok(())
}

/// The inner `w − 2b` x `h − 2b` values of a `w` x `h` image with a
/// border of `b` (rows, row 0 first).
fn strip<T: Copy>(values: Vec<T>, w: u32, h: u32, b: u32) -> Vec<T> {
    if b == 0 {
        return values;
    }
    let (iw, ih) = ((w - 2 * b) as usize, (h - 2 * b) as usize);
    let (w, b) = (w as usize, b as usize);
    (0..ih)
        .flat_map(|row| values[(row + b) * w + b..][..iw].iter().copied())
        .collect()
}

impl Context {
    /// glTexImage2D with a depth internal format (ARB_depth_texture):
    /// GL_DEPTH_COMPONENT pixels of type `ty` (GL_UNSIGNED_BYTE, _SHORT,
    /// _INT: c / (2^b − 1); GL_FLOAT clamped to [0, 1]; GL 1.5 §3.6.4) into
    /// level `level` of the bound texture, stored with `precision` (see
    /// [`parvo::texture::depth`]), or storage only when `data` is `None`.
    /// Errors as glTexImage2D's.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image_2d_depth(
        &mut self,
        target: TextureTarget,
        level: i32,
        precision: DepthPrecision,
        width: i32,
        height: i32,
        border: i32,
        ty: PixelType,
        data: Option<&[u8]>,
    ) -> GlResult {
        self.command(|c| {
            // GL 1.5 §3.6.4: no packed type takes GL_DEPTH_COMPONENT.
            ty.check_format(PixelFormat::DepthComponent)?;
            // ARB_depth_texture has 2D depth textures only (cube maps of
            // depth came with GL 3.0).
            if target != TextureTarget::Texture2D {
                return Err(GlError::InvalidOperation);
            }
            check_image_args(level, width, height, border)?;
            let (w, h, b) = (width as u32, height as u32, border as u32);
            let depths = match data {
                None => None,
                Some(bytes) => {
                    let px = pixel::unpack(
                        w,
                        h,
                        PixelFormat::DepthComponent,
                        ty,
                        &c.state.unpack,
                        bytes,
                    )?;
                    Some(strip(px.iter().map(|p| p[0]).collect(), w, h, b))
                }
            };
            let tex = c.bound_texture_mut();
            tex.upload_depth(
                level as usize,
                precision,
                w - 2 * b,
                h - 2 * b,
                depths.as_deref(),
            )?;
            super::textures::regenerate_if_auto(tex, level)
        })
    }

    /// glTexSubImage2D of GL_DEPTH_COMPONENT pixels into a depth level
    /// (ARB_depth_texture). GL_INVALID_OPERATION if the level is not
    /// defined or not a depth level; GL_INVALID_VALUE for a negative size or
    /// offset or a rectangle outside the level.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_sub_image_2d_depth(
        &mut self,
        target: TextureTarget,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        width: i32,
        height: i32,
        ty: PixelType,
        data: &[u8],
    ) -> GlResult {
        self.command(|c| {
            if target != TextureTarget::Texture2D {
                return Err(GlError::InvalidOperation);
            }
            if !(0..=MAX_LEVEL).contains(&level) || width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            if xoffset < 0 || yoffset < 0 {
                return Err(GlError::InvalidValue);
            }
            let store = c.state.unpack;
            let tex = c.bound_texture_mut();
            if tex.level_format(level as usize) != Some(BaseFormat::DepthComponent) {
                return Err(GlError::InvalidOperation);
            }
            let (w, h) = (width as u32, height as u32);
            let px = pixel::unpack(w, h, PixelFormat::DepthComponent, ty, &store, data)?;
            let depths: Vec<f32> = px.iter().map(|p| p[0]).collect();
            tex.sub_image_depth(
                level as usize,
                xoffset as u32,
                yoffset as u32,
                w,
                h,
                &depths,
            )?;
            super::textures::regenerate_if_auto(tex, level)
        })
    }

    /// glCopyTexImage2D (GL 1.5 §3.8.2): specifies level `level` of the
    /// bound texture from the `width` x `height` rectangle of the
    /// framebuffer at window (x, y) — the colour buffer for a colour
    /// `internal` format (converted to it as glTexImage2D converts RGBA
    /// pixels), the depth buffer for a depth format (ARB_depth_texture).
    /// A border of 1 takes the rectangle's outer ring as the border, which
    /// parvo strips as glTexImage2D does. Texels from outside the
    /// framebuffer are zero (GL: undefined).
    ///
    /// Errors: GL_INVALID_VALUE for a level outside 0..=log2(max), a border
    /// other than 0 or 1, a side below 2·border (negative) or over
    /// max/2^level + 2·border; GL_INVALID_OPERATION inside glBegin/glEnd.
    /// (A depth format needs a depth buffer, GL_INVALID_OPERATION without
    /// one; parvo's framebuffer always has one.)
    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_image_2d(
        &mut self,
        target: TextureTarget,
        level: i32,
        internal: impl Into<CopyFormat>,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        border: i32,
    ) -> GlResult {
        let internal = match internal.into() {
            CopyFormat::Color(BaseFormat::DepthComponent) => {
                CopyFormat::Depth(DepthPrecision::UNSIZED)
            }
            other => other,
        };
        self.command(|c| {
            check_image_args(level, width, height, border)?;
            let (w, h, b) = (width as u32, height as u32, border as u32);
            let (iw, ih) = (w - 2 * b, h - 2 * b);
            let face = match target {
                TextureTarget::Texture2D => None,
                TextureTarget::CubeMapFace(face) => Some(face),
                TextureTarget::CubeMap | TextureTarget::Texture1D | TextureTarget::Texture3D => {
                    return Err(GlError::InvalidEnum)
                }
            };
            match (internal, face) {
                (CopyFormat::Color(format), Some(face)) => {
                    // A face of a cube map: GL 1.5 §3.8.2 with the face
                    // targets of §3.8.6 (square faces only).
                    let px = c.framebuffer.read_rgba8(x, y, w, h);
                    let rgba: Vec<[f32; 4]> = px.iter().map(|p| p.map(from_unorm8)).collect();
                    let rgba = strip(rgba, w, h, b);
                    let tex = c.bound_cube_map_mut();
                    tex.upload_face(face, level as usize, format, iw, ih, Some(&rgba))?;
                    return super::cube::regenerate_face_if_auto(tex, face, level);
                }
                // ARB_depth_texture has no cube maps of depth.
                (CopyFormat::Depth(_), Some(_)) => return Err(GlError::InvalidOperation),
                (CopyFormat::Color(format), None) => {
                    let px = c.framebuffer.read_rgba8(x, y, w, h);
                    let rgba: Vec<[f32; 4]> = px.iter().map(|p| p.map(from_unorm8)).collect();
                    let rgba = strip(rgba, w, h, b);
                    c.bound_texture_mut()
                        .upload(level as usize, format, iw, ih, Some(&rgba))?;
                }
                (CopyFormat::Depth(precision), None) => {
                    let depths = strip(c.framebuffer.read_depth(x, y, w, h), w, h, b);
                    c.bound_texture_mut().upload_depth(
                        level as usize,
                        precision,
                        iw,
                        ih,
                        Some(&depths),
                    )?;
                }
            }
            super::textures::regenerate_if_auto(c.bound_texture_mut(), level)
        })
    }

    /// glCopyTexSubImage2D (GL 1.5 §3.8.2): replaces the `width` x `height`
    /// rectangle at (`xoffset`, `yoffset`) of level `level` with the
    /// framebuffer's rectangle at window (x, y): depths for a depth level,
    /// colours converted by the level's base format otherwise. Texels from
    /// outside the framebuffer are zero.
    ///
    /// Errors: GL_INVALID_VALUE for a level outside 0..=log2(max), a
    /// negative size, or a rectangle reaching outside the level (offsets
    /// below 0 or past its side); GL_INVALID_OPERATION for a level not
    /// defined, and inside glBegin/glEnd.
    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_sub_image_2d(
        &mut self,
        target: TextureTarget,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
    ) -> GlResult {
        self.command(|c| {
            if !(0..=MAX_LEVEL).contains(&level) || width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            match target {
                TextureTarget::Texture2D => {}
                TextureTarget::CubeMap | TextureTarget::Texture1D | TextureTarget::Texture3D => {
                    return Err(GlError::InvalidEnum)
                }
                TextureTarget::CubeMapFace(face) => {
                    // A face of the bound cube map (colour only).
                    if xoffset < 0 || yoffset < 0 {
                        return Err(GlError::InvalidValue);
                    }
                    let Some(img) = c
                        .bound_cube_map()
                        .and_then(|t| t.face(face))
                        .and_then(|f| f.level(level as usize))
                    else {
                        return Err(GlError::InvalidOperation);
                    };
                    let (w, h) = (width as u32, height as u32);
                    let (ox, oy) = (xoffset as u32, yoffset as u32);
                    if ox as u64 + w as u64 > img.width() as u64
                        || oy as u64 + h as u64 > img.height() as u64
                    {
                        return Err(GlError::InvalidValue);
                    }
                    let px = c.framebuffer.read_rgba8(x, y, w, h);
                    let rgba: Vec<[f32; 4]> = px.iter().map(|p| p.map(from_unorm8)).collect();
                    let tex = c.bound_cube_map_mut();
                    tex.face_sub_image(face, level as usize, ox, oy, w, h, &rgba)?;
                    return super::cube::regenerate_face_if_auto(tex, face, level);
                }
            }
            let Some(format) = c
                .bound_texture()
                .and_then(|t| t.level_format(level as usize))
            else {
                return Err(GlError::InvalidOperation);
            };
            if xoffset < 0 || yoffset < 0 {
                return Err(GlError::InvalidValue);
            }
            let (w, h) = (width as u32, height as u32);
            let (ox, oy) = (xoffset as u32, yoffset as u32);
            // The rectangle is checked against the level before the
            // framebuffer is read.
            if let Some(img) = c.bound_texture().and_then(|t| t.level(level as usize)) {
                if ox as u64 + w as u64 > img.width() as u64
                    || oy as u64 + h as u64 > img.height() as u64
                {
                    return Err(GlError::InvalidValue);
                }
            }
            if format == BaseFormat::DepthComponent {
                let depths = c.framebuffer.read_depth(x, y, w, h);
                c.bound_texture_mut()
                    .sub_image_depth(level as usize, ox, oy, w, h, &depths)?;
            } else {
                let px = c.framebuffer.read_rgba8(x, y, w, h);
                let rgba: Vec<[f32; 4]> = px.iter().map(|p| p.map(from_unorm8)).collect();
                c.bound_texture_mut()
                    .sub_image(level as usize, ox, oy, w, h, &rgba)?;
            }
            super::textures::regenerate_if_auto(c.bound_texture_mut(), level)
        })
    }

    /// glPolygonOffset (GL 1.5 §3.5.5): with GL_POLYGON_OFFSET_FILL on,
    /// each polygon's fragment depths move by
    /// `factor · m + units · r` (m its maximum depth slope, r = 2^-24:
    /// [`parvo::raster::MIN_RESOLVABLE_DEPTH`]) before the depth test.
    pub fn polygon_offset(&mut self, factor: f32, units: f32) -> GlResult {
        self.command(|c| {
            c.state.polygon_offset.factor = factor;
            c.state.polygon_offset.units = units;
            Ok(())
        })
    }

    /// glReadPixels(GL_DEPTH_COMPONENT) into `out` with the pack modes
    /// (GL 1.5 §4.3.2): the depth buffer's values through the depth scale
    /// and bias as `ty` (unsigned types as round(d · (2^b − 1)), GL_FLOAT
    /// as is), as [`Context::read_pixels_as`] gives them. Pixels outside
    /// the framebuffer read as 0. GL_INVALID_VALUE for a negative size,
    /// GL_INVALID_OPERATION if `out` is too short.
    #[allow(clippy::too_many_arguments)]
    pub fn read_depth_pixels(
        &mut self,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        ty: PixelType,
        out: &mut [u8],
    ) -> GlResult {
        let f = PixelFormat::DepthComponent;
        self.read_pixels_as(x, y, width, height, f, ty, out)
    }
}
