//! Packing pixels into client memory in every format and type of GL 1.5
//! (§4.3.2, tables 4.6–4.7): glReadPixels of colour and depth with the
//! pixel transfer and every pack mode (GL_PACK_SWAP_BYTES included), and
//! glGetTexImage (§6.1.4).

use super::pixels::{PixelDataType, PixelTransfer, StoreModes};
use super::{Context, GlError, GlResult, TextureTarget};
use parvo::texture::convert::{write_group, Component};
use parvo::texture::{BaseFormat, PixelFormat, PixelStore};

/// One pixel's components before packing.
#[derive(Clone, Copy)]
enum Source {
    /// RGBA8, exact (no pixel transfer changed it).
    Exact([u8; 4]),
    /// RGBA floats after pixel transfer, in [0, 1].
    Float([f32; 4]),
}

/// The components of `format` from one pixel, in memory order (GL 1.5
/// §4.3.2: L = R + G + B clamped; with `l_is_r`, L = R as glGetTexImage
/// has it).
fn components(format: PixelFormat, s: Source, l_is_r: bool) -> ([Component; 4], usize) {
    let at = |k: usize| match s {
        Source::Exact(p) => Component::Exact(p[k]),
        Source::Float(p) => Component::Float(p[k]),
    };
    let l = if l_is_r {
        at(0)
    } else {
        match s {
            Source::Exact(p) => {
                Component::Exact((p[0] as u16 + p[1] as u16 + p[2] as u16).min(255) as u8)
            }
            Source::Float(p) => Component::Float((p[0] + p[1] + p[2]).min(1.0)),
        }
    };
    let z = Component::Exact(0);
    match format {
        PixelFormat::Red => ([at(0), z, z, z], 1),
        PixelFormat::Green => ([at(1), z, z, z], 1),
        PixelFormat::Blue => ([at(2), z, z, z], 1),
        PixelFormat::Alpha => ([at(3), z, z, z], 1),
        PixelFormat::Rgb => ([at(0), at(1), at(2), z], 3),
        PixelFormat::Rgba => ([at(0), at(1), at(2), at(3)], 4),
        PixelFormat::Bgr => ([at(2), at(1), at(0), z], 3),
        PixelFormat::Bgra => ([at(2), at(1), at(0), at(3)], 4),
        PixelFormat::Luminance => ([l, z, z, z], 1),
        PixelFormat::LuminanceAlpha => ([l, at(3), z, z], 2),
        PixelFormat::DepthComponent => ([at(0), z, z, z], 1),
    }
}

/// Where the groups of a `w` x `h` rectangle go under the pack modes.
fn layout(
    store: &PixelStore,
    w: u32,
    h: u32,
    format: PixelFormat,
    ty: PixelDataType,
    out_len: usize,
) -> GlResult<parvo::texture::PixelLayout> {
    let layout = store.layout(w, h, format, ty)?;
    if out_len < layout.needed {
        return Err(GlError::InvalidOperation);
    }
    Ok(layout)
}

/// Packs `w` x `h` colour pixels (row-major, first row first) into `out`.
#[allow(clippy::too_many_arguments)]
fn pack_colors(
    pixels: &[[u8; 4]],
    w: u32,
    h: u32,
    format: PixelFormat,
    ty: PixelDataType,
    store: &PixelStore,
    modes: &StoreModes,
    transfer: Option<&PixelTransfer>,
    l_is_r: bool,
    out: &mut [u8],
) -> GlResult {
    let layout = layout(store, w, h, format, ty, out.len())?;
    let swap = modes.swap_bytes;
    for j in 0..h as usize {
        for i in 0..w as usize {
            let p = pixels[j * w as usize + i];
            let s = match transfer {
                Some(t) => Source::Float(t.color(p.map(parvo::color::from_unorm8))),
                None => Source::Exact(p),
            };
            let (comps, n) = components(format, s, l_is_r);
            let at = layout.start + j * layout.row_stride + i * layout.pixel_size;
            write_group(ty, &comps[..n], swap, &mut out[at..at + layout.pixel_size]);
        }
    }
    Ok(())
}

impl Context {
    /// The size of level `level` of the texture bound to the active unit,
    /// if it has an image.
    pub fn tex_level_size(&self, level: i32) -> Option<(u32, u32)> {
        let unit = &self.state.units[self.state.active_unit];
        let img = self
            .textures
            .get(&unit.binding)?
            .level(usize::try_from(level).ok()?)?;
        Some((img.width(), img.height()))
    }

    /// Width, height and depth of level `level` of image target `target`
    /// on the active unit (depth 1 but for 3D textures), if it has an
    /// image.
    pub fn tex_level_extent(&self, target: TextureTarget, level: i32) -> Option<[u32; 3]> {
        self.bound_image_levels(target)?
            .level_size(usize::try_from(level).ok()?)
    }

    /// glReadPixels in any format and component type of GL 1.5 (§4.3.2):
    /// colour through the pixel transfer (scale, bias, GL_MAP_COLOR), then
    /// GL_LUMINANCE = R + G + B clamped; GL_DEPTH_COMPONENT through the
    /// depth scale and bias; packed with every pack mode incl.
    /// GL_PACK_SWAP_BYTES (bytes between rows and skipped groups are left
    /// as they are). Pixels outside the framebuffer read as zero.
    /// GL_INVALID_VALUE for a negative size, GL_INVALID_OPERATION for an
    /// `out` shorter than the rectangle.
    #[allow(clippy::too_many_arguments)]
    pub fn read_pixels_as(
        &mut self,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        format: PixelFormat,
        ty: PixelDataType,
        out: &mut [u8],
    ) -> GlResult {
        self.command(|c| {
            if width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            let (w, h) = (width as u32, height as u32);
            let store = c.state.pack;
            let modes = c.state.pixels.pack_modes;
            let t = &c.state.pixels.transfer;
            if format == PixelFormat::DepthComponent {
                let layout = layout(&store, w, h, format, ty, out.len())?;
                let depths = c.framebuffer.read_depth(x, y, w, h);
                let swap = modes.swap_bytes;
                for j in 0..h as usize {
                    for i in 0..w as usize {
                        let d = Component::Float(t.depth(depths[j * w as usize + i]));
                        let at = layout.start + j * layout.row_stride + i * layout.pixel_size;
                        write_group(ty, &[d], swap, &mut out[at..]);
                    }
                }
                return Ok(());
            }
            // Checked before reading: a short `out` reads nothing.
            layout(&store, w, h, format, ty, out.len())?;
            let pixels = c.framebuffer.read_rgba8(x, y, w, h);
            let transfer = (!t.color_identity()).then_some(t);
            pack_colors(
                &pixels, w, h, format, ty, &store, &modes, transfer, false, out,
            )
        })
    }

    /// glReadPixels(GL_STENCIL_INDEX) (GL 1.5 §4.3.2): the stencil values
    /// of the rectangle as integers of type `ty` (floats for GL_FLOAT), one
    /// per pixel, with the pack modes (GL_PACK_SWAP_BYTES too); zero
    /// outside the framebuffer. GL_INVALID_OPERATION without a stencil
    /// buffer or for an `out` shorter than the rectangle, GL_INVALID_VALUE
    /// for a negative size. (GL_INDEX_SHIFT, GL_INDEX_OFFSET and
    /// GL_MAP_STENCIL are not applied.)
    pub fn read_stencil_pixels(
        &mut self,
        [x, y, width, height]: [i32; 4],
        ty: PixelDataType,
        out: &mut [u8],
    ) -> GlResult {
        self.command(|c| {
            if width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            // A packed type takes colour formats only (GL 1.5 table 3.8).
            if c.stencil_bits() == 0 || matches!(ty, PixelDataType::Packed(_)) {
                return Err(GlError::InvalidOperation);
            }
            let (w, h) = (width as u32, height as u32);
            // One component per pixel, laid out as any one-component format.
            let layout = layout(&c.state.pack, w, h, PixelFormat::Luminance, ty, out.len())?;
            let swap = c.state.pixels.pack_modes.swap_bytes && ty.size() > 1;
            let values = c.framebuffer.read_stencil(x, y, w, h);
            for j in 0..h as usize {
                for i in 0..w as usize {
                    let s = values[j * w as usize + i];
                    let at = layout.start + j * layout.row_stride + i * layout.pixel_size;
                    let mut b = [0u8; 4];
                    let n = ty.size();
                    match ty {
                        PixelDataType::Float => b = (s as f32).to_ne_bytes(),
                        _ if n == 1 => b[0] = s,
                        _ if n == 2 => b[..2].copy_from_slice(&(s as u16).to_ne_bytes()),
                        _ => b = (s as u32).to_ne_bytes(),
                    }
                    if swap {
                        b[..n].reverse();
                    }
                    out[at..at + n].copy_from_slice(&b[..n]);
                }
            }
            Ok(())
        })
    }

    /// glGetTexImage (GL 1.5 §6.1.4): level `level` of the texture bound
    /// to the active unit, its texels as table 6.1 gives them (LUMINANCE
    /// (L, 0, 0, 1), LUMINANCE_ALPHA (L, 0, 0, A), INTENSITY (I, 0, 0, 1),
    /// ALPHA (0, 0, 0, A), RGB (R, G, B, 1)), then packed as glReadPixels
    /// packs them with the pixel transfer, except that GL_LUMINANCE is R.
    /// A depth texture gives its depths for GL_DEPTH_COMPONENT. Errors:
    /// GL_INVALID_VALUE for a level outside [0, log2 max], GL_INVALID_OPERATION
    /// for a short `out` or GL_DEPTH_COMPONENT of a colour texture (and a
    /// colour format of a depth texture). A level without an image writes
    /// nothing.
    pub fn get_tex_image(
        &mut self,
        target: TextureTarget,
        level: i32,
        format: PixelFormat,
        ty: PixelDataType,
        out: &mut [u8],
    ) -> GlResult {
        self.command(|c| {
            let max_level = match target {
                TextureTarget::Texture3D => parvo::texture::MAX_3D_LEVELS as i32 - 1,
                TextureTarget::CubeMap => return Err(GlError::InvalidEnum),
                _ => parvo::MAX_TEXTURE_SIZE.trailing_zeros() as i32,
            };
            if !(0..=max_level).contains(&level) {
                return Err(GlError::InvalidValue);
            }
            let Some(tex) = c.bound_image_levels(target) else {
                return Ok(());
            };
            let (Some(img), Some([w, h, d])) =
                (tex.level(level as usize), tex.level_size(level as usize))
            else {
                return Ok(());
            };
            let base = tex.level_format(level as usize);
            let store = c.state.pack;
            let modes = c.state.pixels.pack_modes;
            let is_depth = base == Some(BaseFormat::DepthComponent);
            if (format == PixelFormat::DepthComponent) != is_depth {
                return Err(GlError::InvalidOperation);
            }
            if is_depth {
                let layout = layout(&store, w, h, format, ty, out.len())?;
                let swap = modes.swap_bytes;
                let t = &c.state.pixels.transfer;
                let depths = img.depth().unwrap_or(&[]);
                for j in 0..h as usize {
                    for i in 0..w as usize {
                        let d = depths.get(j * w as usize + i).copied().unwrap_or(0.0);
                        let at = layout.start + j * layout.row_stride + i * layout.pixel_size;
                        let d = Component::Float(t.depth(d));
                        write_group(ty, &[d], swap, &mut out[at..]);
                    }
                }
                return Ok(());
            }
            // A 3D level packs slice by slice: slice k at (SKIP_IMAGES + k)
            // images of IMAGE_HEIGHT rows (the height when 0), §6.1.4 with
            // §3.8.1's layout.
            let row = layout(&store, w, h, format, ty, usize::MAX)?.row_stride;
            let rows = if modes.image_height > 0 {
                modes.image_height
            } else {
                h
            };
            let slice = row * rows as usize;
            let skip = slice * modes.skip_images as usize;
            let last = skip + slice * (d as usize).saturating_sub(1);
            let room = out
                .len()
                .checked_sub(last)
                .ok_or(GlError::InvalidOperation)?;
            layout(&store, w, h, format, ty, room)?;
            let texels: Vec<[u8; 4]> = img
                .texels()
                .iter()
                .map(|&[r, g, b, a]| match base {
                    Some(BaseFormat::Luminance) | Some(BaseFormat::Intensity) => [r, 0, 0, 255],
                    Some(BaseFormat::LuminanceAlpha) => [r, 0, 0, a],
                    Some(BaseFormat::Alpha) => [0, 0, 0, a],
                    Some(BaseFormat::Rgb) => [r, g, b, 255],
                    _ => [r, g, b, a],
                })
                .collect();
            let t = &c.state.pixels.transfer;
            let transfer = (!t.color_identity()).then_some(t);
            let per_slice = (w * h) as usize;
            for k in 0..d as usize {
                let texels = &texels[k * per_slice..][..per_slice];
                let out = &mut out[skip + k * slice..];
                pack_colors(
                    texels, w, h, format, ty, &store, &modes, transfer, true, out,
                )?;
            }
            Ok(())
        })
    }
}
