//! The current raster position and pixel rectangles (GL 1.5 §2.13,
//! §3.6–3.7, §4.3.1, §4.3.3): glRasterPos, glWindowPos, glBitmap,
//! glPixelZoom, glPixelTransfer, glPixelMap, glDrawPixels, glCopyPixels,
//! and the pixel-store modes that only pixel rectangles read.

use super::{Context, GlError, GlResult};
use parvo::pipeline::pixels::{draw_fragments, raster_position, PixelFragment, RasterPos};
use parvo::pipeline::VertexInput;
use parvo::texture::convert::read_group;
use parvo::texture::{PixelFormat, PixelStore, PixelType};

/// The pixel-store modes beyond table 3.1's first four, per direction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct StoreModes {
    /// GL_*_SWAP_BYTES.
    pub swap_bytes: bool,
    /// GL_*_LSB_FIRST.
    pub lsb_first: bool,
    /// GL_*_IMAGE_HEIGHT.
    pub image_height: u32,
    /// GL_*_SKIP_IMAGES.
    pub skip_images: u32,
}

/// A colour component's place in glPixelTransfer (R, G, B, A).
pub type Rgba<T> = [T; 4];

/// One pixel map (glPixelMap): up to [`MAX_PIXEL_MAP`] entries.
pub type PixelMapTable = Vec<f32>;

/// GL_MAX_PIXEL_MAP_TABLE.
pub const MAX_PIXEL_MAP: usize = 256;

/// The pixel maps of glPixelMap (GL 1.5 table 3.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PixelMap {
    /// GL_PIXEL_MAP_I_TO_I.
    IToI,
    /// GL_PIXEL_MAP_S_TO_S.
    SToS,
    /// GL_PIXEL_MAP_I_TO_R, _G, _B, _A (0..4).
    IToRgba(usize),
    /// GL_PIXEL_MAP_R_TO_R, G_TO_G, B_TO_B, A_TO_A (0..4).
    RgbaToRgba(usize),
}

impl PixelMap {
    fn index(self) -> usize {
        match self {
            PixelMap::IToI => 0,
            PixelMap::SToS => 1,
            PixelMap::IToRgba(k) => 2 + k.min(3),
            PixelMap::RgbaToRgba(k) => 6 + k.min(3),
        }
    }

    /// Whether the map's values are colour components (clamped to [0, 1]).
    fn is_color(self) -> bool {
        matches!(self, PixelMap::IToRgba(_) | PixelMap::RgbaToRgba(_))
    }
}

/// A parameter of glPixelTransfer (GL 1.5 table 3.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PixelTransferParam {
    /// GL_MAP_COLOR.
    MapColor,
    /// GL_MAP_STENCIL.
    MapStencil,
    /// GL_INDEX_SHIFT.
    IndexShift,
    /// GL_INDEX_OFFSET.
    IndexOffset,
    /// GL_RED_SCALE, GL_GREEN_SCALE, GL_BLUE_SCALE, GL_ALPHA_SCALE (0..4).
    Scale(usize),
    /// GL_RED_BIAS … GL_ALPHA_BIAS (0..4).
    Bias(usize),
    /// GL_DEPTH_SCALE.
    DepthScale,
    /// GL_DEPTH_BIAS.
    DepthBias,
}

/// The pixel-transfer state (glPixelTransfer, glPixelMap).
#[derive(Debug, Clone, PartialEq)]
pub struct PixelTransfer {
    /// GL_MAP_COLOR.
    pub map_color: bool,
    /// GL_MAP_STENCIL.
    pub map_stencil: bool,
    /// GL_INDEX_SHIFT.
    pub index_shift: i32,
    /// GL_INDEX_OFFSET.
    pub index_offset: i32,
    /// GL_*_SCALE of R, G, B, A.
    pub scale: Rgba<f32>,
    /// GL_*_BIAS of R, G, B, A.
    pub bias: Rgba<f32>,
    /// GL_DEPTH_SCALE.
    pub depth_scale: f32,
    /// GL_DEPTH_BIAS.
    pub depth_bias: f32,
    /// The ten maps in [`PixelMap`] order (each initially one entry, 0).
    pub maps: [PixelMapTable; 10],
}

impl Default for PixelTransfer {
    fn default() -> Self {
        PixelTransfer {
            map_color: false,
            map_stencil: false,
            index_shift: 0,
            index_offset: 0,
            scale: [1.0; 4],
            bias: [0.0; 4],
            depth_scale: 1.0,
            depth_bias: 0.0,
            maps: std::array::from_fn(|_| vec![0.0]),
        }
    }
}

impl PixelTransfer {
    /// Whether the colour path is the identity (GL 1.5 §3.6.5).
    pub fn color_identity(&self) -> bool {
        !self.map_color && self.scale == [1.0; 4] && self.bias == [0.0; 4]
    }

    /// Applies scale and bias, then (with GL_MAP_COLOR) the R→R … A→A
    /// maps to one RGBA colour (GL 1.5 §3.6.5), clamped to [0, 1].
    pub fn color(&self, c: [f32; 4]) -> [f32; 4] {
        let mut out = [0.0; 4];
        for k in 0..4 {
            let mut v = c[k] * self.scale[k] + self.bias[k];
            if self.map_color {
                let map = &self.maps[PixelMap::RgbaToRgba(k).index()];
                let n = map.len();
                let i = (clamp01(v) * (n - 1) as f32).round() as usize;
                v = map[i.min(n - 1)];
            }
            out[k] = clamp01(v);
        }
        out
    }

    /// Applies the depth scale and bias, clamped to [0, 1].
    pub fn depth(&self, d: f32) -> f32 {
        clamp01(d * self.depth_scale + self.depth_bias)
    }
}

/// Pixel-rectangle state that the other modules do not keep.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PixelGlState {
    /// The current raster position.
    pub raster_pos: RasterPos,
    /// glPixelZoom (x, y).
    pub zoom: [f32; 2],
    /// The pack modes beyond alignment, row length and skips.
    pub pack_modes: StoreModes,
    /// The unpack modes beyond alignment, row length and skips.
    pub unpack_modes: StoreModes,
    /// glPixelTransfer and glPixelMap.
    pub transfer: PixelTransfer,
}

impl PixelGlState {
    /// GL's initial state.
    pub fn new() -> PixelGlState {
        PixelGlState {
            zoom: [1.0, 1.0],
            ..Default::default()
        }
    }
}

fn clamp01(v: f32) -> f32 {
    if v > 0.0 {
        v.min(1.0)
    } else {
        0.0
    }
}

/// The columns (or rows) whose centres lie in [a, b) or (b, a] as the
/// zoomed rectangle rule puts it (GL 1.5 §3.6.4: centres inside the
/// rectangle or on its bottom or left edge): `lo..hi`.
pub fn zoom_span(a: f64, b: f64) -> (i64, i64) {
    let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
    let clamp = |v: f64| v.clamp(-4.0e9, 4.0e9);
    (
        clamp((lo - 0.5).ceil()) as i64,
        clamp((hi - 0.5).ceil()) as i64,
    )
}

impl Context {
    /// The current raster position (GL_CURRENT_RASTER_*).
    pub fn raster_pos_state(&self) -> &RasterPos {
        &self.state.pixels.raster_pos
    }

    /// glRasterPos4f (GL 1.5 §2.13): the vertex (x, y, z, w) with the
    /// current colour, normal and texture coordinates, transformed, lit
    /// and clipped as a vertex; GL_INVALID_OPERATION inside glBegin.
    pub fn raster_pos(&mut self, x: f32, y: f32, z: f32, w: f32) -> GlResult {
        self.command(|c| {
            let s = &c.state;
            let v = VertexInput {
                position: [x, y, z, w],
                color: s.color,
                normal: s.normal,
                texcoords: std::array::from_fn(|u| s.units[u].texcoord),
                fog_coord: s.fragops.fog.coord,
                secondary_color: s.fragops.secondary_color,
                tangent: s.tangent,
            };
            let d = c.draw_state();
            c.state.pixels.raster_pos = raster_position(&d, &v, &s.pixels.raster_pos);
            c.raster_pos_hit();
            Ok(())
        })
    }

    /// glWindowPos3f (GL 1.4 §2.13): the raster position at window
    /// (x, y) and depth n + z(f − n) of the depth range, valid, with the
    /// current colour (unlit) and texture coordinates (untransformed), and
    /// distance 0 (the current fog coordinate when GL_FOG_COORDINATE_SOURCE
    /// is GL_FOG_COORDINATE).
    pub fn window_pos(&mut self, x: f32, y: f32, z: f32) -> GlResult {
        self.command(|c| {
            let s = &c.state;
            let [n, f] = s.depth_range;
            let depth = n + clamp01(z) * (f - n);
            c.state.pixels.raster_pos = RasterPos {
                window: [x, y, depth, 1.0],
                valid: true,
                color: s.color.map(clamp01),
                texcoords: std::array::from_fn(|u| s.units[u].texcoord),
                distance: match s.fragops.fog.params.source {
                    parvo::pipeline::FogSource::FogCoordinate => s.fragops.fog.coord,
                    parvo::pipeline::FogSource::FragmentDepth => 0.0,
                },
            };
            c.raster_pos_hit();
            Ok(())
        })
    }

    /// glPixelZoom.
    pub fn pixel_zoom(&mut self, x: f32, y: f32) -> GlResult {
        self.command(|c| {
            c.state.pixels.zoom = [x, y];
            Ok(())
        })
    }

    /// glPixelTransferf: GL_INVALID_VALUE is never raised (every value is
    /// allowed); the boolean modes take any non-zero value as GL_TRUE and
    /// the index modes round to an integer.
    pub fn pixel_transfer(&mut self, param: PixelTransferParam, value: f32) -> GlResult {
        self.command(|c| {
            let t = &mut c.state.pixels.transfer;
            let int = || value.round().clamp(i32::MIN as f32, i32::MAX as f32) as i32;
            match param {
                PixelTransferParam::MapColor => t.map_color = value != 0.0,
                PixelTransferParam::MapStencil => t.map_stencil = value != 0.0,
                PixelTransferParam::IndexShift => t.index_shift = int(),
                PixelTransferParam::IndexOffset => t.index_offset = int(),
                PixelTransferParam::Scale(k) => t.scale[k.min(3)] = value,
                PixelTransferParam::Bias(k) => t.bias[k.min(3)] = value,
                PixelTransferParam::DepthScale => t.depth_scale = value,
                PixelTransferParam::DepthBias => t.depth_bias = value,
            }
            Ok(())
        })
    }

    /// glPixelMapfv: GL_INVALID_VALUE for a size below 1 or above
    /// GL_MAX_PIXEL_MAP_TABLE, or not a power of two for the index maps
    /// (I_TO_*, S_TO_S). Colour values are clamped to [0, 1].
    pub fn pixel_map(&mut self, map: PixelMap, values: &[f32]) -> GlResult {
        self.command(|c| {
            let n = values.len();
            if n == 0 || n > MAX_PIXEL_MAP {
                return Err(GlError::InvalidValue);
            }
            if matches!(map, PixelMap::IToI | PixelMap::SToS | PixelMap::IToRgba(_))
                && !n.is_power_of_two()
            {
                return Err(GlError::InvalidValue);
            }
            let v = values
                .iter()
                .map(|&x| if map.is_color() { clamp01(x) } else { x })
                .collect();
            c.state.pixels.transfer.maps[map.index()] = v;
            Ok(())
        })
    }

    /// glGetPixelMapfv: the map's entries.
    pub fn get_pixel_map(&mut self, map: PixelMap) -> GlResult<Vec<f32>> {
        self.command(|c| Ok(c.state.pixels.transfer.maps[map.index()].clone()))
    }

    /// glBitmap (GL 1.5 §3.7): a `width` x `height` bitmap (`data`, 1 bit
    /// per pixel, unpacked with the unpack modes incl. GL_UNPACK_LSB_FIRST)
    /// drawn with its origin (`xorig`, `yorig`) at the raster position:
    /// each set bit a fragment with the raster position's colour, texture
    /// coordinates and depth; then the raster position moves by (`xmove`,
    /// `ymove`). An invalid raster position draws nothing and does not
    /// move. `data` may be `None` (or short) only for an empty bitmap:
    /// a missing or short bitmap of non-zero size draws nothing (Mesa's
    /// behaviour for NULL) but still moves. GL_INVALID_VALUE for a
    /// negative size.
    #[allow(clippy::too_many_arguments)]
    pub fn bitmap(
        &mut self,
        width: i32,
        height: i32,
        xorig: f32,
        yorig: f32,
        xmove: f32,
        ymove: f32,
        data: Option<&[u8]>,
    ) -> GlResult {
        self.command(|c| {
            if width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            let rp = c.state.pixels.raster_pos;
            if !rp.valid {
                return Ok(());
            }
            if !c.rendering() {
                c.pixels_feedback(super::FeedbackToken::Bitmap);
            } else if let (Some(data), true) = (data, width > 0 && height > 0) {
                c.draw_bitmap(width as u32, height as u32, xorig, yorig, data);
            }
            let p = &mut c.state.pixels.raster_pos;
            p.window[0] += xmove;
            p.window[1] += ymove;
            Ok(())
        })
    }

    fn draw_bitmap(&mut self, width: u32, height: u32, xorig: f32, yorig: f32, data: &[u8]) {
        let store = self.state.unpack;
        let lsb = self.state.pixels.unpack_modes.lsb_first;
        let (row, needed) = super::bitmap_layout(&store, width, height);
        if data.len() < needed {
            return;
        }
        let rp = self.state.pixels.raster_pos;
        let x0 = (rp.window[0] as f64 - xorig as f64).floor();
        let y0 = (rp.window[1] as f64 - yorig as f64).floor();
        let (fw, fh) = (
            self.framebuffer.width() as f64,
            self.framebuffer.height() as f64,
        );
        if !(x0.is_finite() && y0.is_finite()) || x0 >= fw || y0 >= fh {
            return;
        }
        // Only the rows and columns that can land in the framebuffer.
        let i0 = (-x0).max(0.0).min(width as f64) as u32;
        let j0 = (-y0).max(0.0).min(height as f64) as u32;
        let i1 = ((fw - x0).max(0.0).min(width as f64)) as u32;
        let j1 = ((fh - y0).max(0.0).min(height as f64)) as u32;
        let (x0, y0) = (x0 as i64, y0 as i64);
        let skip = store.skip_pixels as usize;
        let frags = (j0..j1).flat_map(move |j| {
            let base = (store.skip_rows as usize + j as usize) * row;
            (i0..i1).filter_map(move |i| {
                let b = skip + i as usize;
                let byte = data[base + b / 8];
                let bit = if lsb { b % 8 } else { 7 - b % 8 };
                ((byte >> bit) & 1 == 1).then_some(PixelFragment {
                    x: (x0 + i as i64) as i32,
                    y: (y0 + j as i64) as i32,
                    z: rp.window[2],
                    color: rp.color,
                })
            })
        });
        let d = self.draw_state();
        draw_fragments(&mut self.framebuffer, &d, &rp, frags);
    }

    /// Sends a `width` x `height` rectangle of colours or depths (row-major,
    /// first row first) as zoomed fragments from the raster position
    /// (GL 1.5 §3.6.4 "Final conversion" and the zoom rule). `colors`
    /// gives each pixel's colour (else the raster colour), `depths` each
    /// pixel's depth (else the raster depth).
    pub(crate) fn draw_rect(
        &mut self,
        width: u32,
        height: u32,
        colors: Option<&[[f32; 4]]>,
        depths: Option<&[f32]>,
        skipped: [u32; 2],
    ) {
        let rp = self.state.pixels.raster_pos;
        if !rp.valid || width == 0 || height == 0 {
            return;
        }
        let [zx, zy] = self.state.pixels.zoom.map(|z| z as f64);
        // Groups skipped before the first one given (glCopyPixels' source
        // cut to the framebuffer) move the origin by their zoomed size.
        let xr = rp.window[0] as f64 + zx * skipped[0] as f64;
        let yr = rp.window[1] as f64 + zy * skipped[1] as f64;
        let (fw, fh) = (
            self.framebuffer.width() as i64,
            self.framebuffer.height() as i64,
        );
        if !(zx.is_finite() && zy.is_finite() && xr.is_finite() && yr.is_finite()) {
            return;
        }
        let w = width as usize;
        let frags = (0..height as usize).flat_map(move |m| {
            let (ya, yb) = zoom_span(yr + zy * m as f64, yr + zy * (m + 1) as f64);
            let (ya, yb) = (ya.max(0), yb.min(fh));
            (0..w).flat_map(move |n| {
                let (xa, xb) = zoom_span(xr + zx * n as f64, xr + zx * (n + 1) as f64);
                let (xa, xb) = (xa.max(0), xb.min(fw));
                let k = m * w + n;
                let color = colors.map_or(rp.color, |c| c[k]);
                let z = depths.map_or(rp.window[2], |d| d[k]);
                (ya..yb).flat_map(move |y| {
                    (xa..xb).map(move |x| PixelFragment {
                        x: x as i32,
                        y: y as i32,
                        z,
                        color,
                    })
                })
            })
        });
        let d = self.draw_state();
        draw_fragments(&mut self.framebuffer, &d, &rp, frags);
    }
}

/// The component type of glDrawPixels, glReadPixels and glGetTexImage
/// data: the engine's [`PixelType`], every type of GL 1.5 table 3.5 but
/// GL_BITMAP (glBitmap's).
pub use parvo::texture::PixelType as PixelDataType;

/// What glCopyPixels copies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CopyPixelsType {
    /// GL_COLOR.
    Color,
    /// GL_DEPTH.
    Depth,
}

/// Reads a `width` x `height` rectangle of `ncomp`-component groups of
/// `ty` under the unpack modes: the components as floats, row-major.
fn unpack_components(
    store: &PixelStore,
    modes: &StoreModes,
    width: u32,
    height: u32,
    format: PixelFormat,
    ty: PixelDataType,
    data: &[u8],
) -> GlResult<Vec<f32>> {
    let layout = store.layout(width, height, format, ty)?;
    if data.len() < layout.needed {
        return Err(GlError::InvalidOperation);
    }
    let n = format.components();
    let count = (width as usize)
        .checked_mul(height as usize)
        .and_then(|c| c.checked_mul(n))
        .ok_or(GlError::OutOfMemory)?;
    let mut out = Vec::new();
    out.try_reserve_exact(count)
        .map_err(|_| GlError::OutOfMemory)?;
    let swap = modes.swap_bytes;
    for j in 0..height as usize {
        for i in 0..width as usize {
            let at = layout.start + j * layout.row_stride + i * layout.pixel_size;
            let group = &data[at..][..layout.pixel_size];
            out.extend_from_slice(&read_group(ty, n, group, swap)[..n]);
        }
    }
    Ok(out)
}

/// One group of `format` as RGBA (GL 1.5 §3.6.4: conversion to RGB,
/// final expansion to RGBA).
fn group_rgba(format: PixelFormat, g: &[f32]) -> [f32; 4] {
    match format {
        PixelFormat::Red => [g[0], 0.0, 0.0, 1.0],
        PixelFormat::Green => [0.0, g[0], 0.0, 1.0],
        PixelFormat::Blue => [0.0, 0.0, g[0], 1.0],
        PixelFormat::Alpha => [0.0, 0.0, 0.0, g[0]],
        PixelFormat::Rgb => [g[0], g[1], g[2], 1.0],
        PixelFormat::Rgba => [g[0], g[1], g[2], g[3]],
        PixelFormat::Bgr => [g[2], g[1], g[0], 1.0],
        PixelFormat::Bgra => [g[2], g[1], g[0], g[3]],
        PixelFormat::Luminance => [g[0], g[0], g[0], 1.0],
        PixelFormat::LuminanceAlpha => [g[0], g[0], g[0], g[1]],
        PixelFormat::DepthComponent => [g[0], 0.0, 0.0, 1.0],
    }
}

impl Context {
    /// Client pixels of a texture image unpacked as glTexImage2D takes
    /// them (GL 1.5 §3.8.1: unpacked, GL_UNPACK_SWAP_BYTES honoured, then
    /// through the pixel transfer of §3.6.5).
    pub(crate) fn unpack_texels(
        &self,
        w: u32,
        h: u32,
        format: PixelFormat,
        ty: PixelType,
        data: &[u8],
    ) -> GlResult<Vec<[f32; 4]>> {
        let store = &self.state.unpack;
        let size = ty.size();
        let mut rgba = if self.state.pixels.unpack_modes.swap_bytes && size > 1 {
            let mut swapped = data.to_vec();
            for c in swapped.chunks_exact_mut(size) {
                c.reverse();
            }
            parvo::texture::pixel::unpack(w, h, format, ty, store, &swapped)?
        } else {
            parvo::texture::pixel::unpack(w, h, format, ty, store, data)?
        };
        let t = &self.state.pixels.transfer;
        if !t.color_identity() {
            for p in &mut rgba {
                *p = t.color(*p);
            }
        }
        Ok(rgba)
    }

    /// glDrawPixels (GL 1.5 §3.6.4, §4.3.1): a `width` x `height`
    /// rectangle of client pixels unpacked with the unpack modes (incl.
    /// GL_UNPACK_SWAP_BYTES), through pixel transfer (scale, bias,
    /// GL_MAP_COLOR; depth scale and bias), zoomed from the raster position
    /// and sent through the fragment stage. Colour formats give each
    /// fragment its colour and the raster position's depth;
    /// GL_DEPTH_COMPONENT gives its depth and the raster colour. Texture
    /// coordinates are the raster position's. An invalid raster position
    /// draws nothing. Errors: GL_INVALID_VALUE for a negative size,
    /// GL_INVALID_OPERATION for `data` shorter than the rectangle; `None`
    /// (a NULL pointer) draws nothing, as in Mesa.
    pub fn draw_pixels(
        &mut self,
        width: i32,
        height: i32,
        format: PixelFormat,
        ty: PixelDataType,
        data: Option<&[u8]>,
    ) -> GlResult {
        self.command(|c| {
            if width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            ty.check_format(format)?;
            if !c.rendering() {
                c.pixels_feedback(super::FeedbackToken::DrawPixel);
                return Ok(());
            }
            let Some(data) = data else { return Ok(()) };
            if !c.state.pixels.raster_pos.valid || width == 0 || height == 0 {
                return Ok(());
            }
            // Rows and columns past what can reach the framebuffer are
            // never unpacked when the zoom is 1 or more in size.
            let (w, h) = (width as u32, height as u32);
            let comps = unpack_components(
                &c.state.unpack,
                &c.state.pixels.unpack_modes,
                w,
                h,
                format,
                ty,
                data,
            )?;
            let n = format.components();
            let t = &c.state.pixels.transfer;
            if format == PixelFormat::DepthComponent {
                let depths: Vec<f32> = comps.iter().map(|&d| t.depth(d)).collect();
                c.draw_rect(w, h, None, Some(&depths), [0, 0]);
            } else {
                let colors: Vec<[f32; 4]> = comps
                    .chunks_exact(n)
                    .map(|g| t.color(group_rgba(format, g)))
                    .collect();
                c.draw_rect(w, h, Some(&colors), None, [0, 0]);
            }
            Ok(())
        })
    }

    /// glCopyPixels (GL 1.5 §4.3.3): the framebuffer rectangle at
    /// (`x`, `y`) read (colour through pixel transfer, or depth through the
    /// depth scale and bias), then drawn as glDrawPixels would draw it,
    /// zoomed from the raster position. Source pixels outside the
    /// framebuffer (undefined in GL) are not drawn. GL_INVALID_VALUE for a
    /// negative size.
    pub fn copy_pixels(
        &mut self,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        ty: CopyPixelsType,
    ) -> GlResult {
        self.command(|c| {
            if width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            if !c.rendering() {
                c.pixels_feedback(super::FeedbackToken::CopyPixel);
                return Ok(());
            }
            if !c.state.pixels.raster_pos.valid || width == 0 || height == 0 {
                return Ok(());
            }
            // GL 1.5 §4.3.2: pixels outside the framebuffer are undefined;
            // parvo copies only the part of the source inside it (so an
            // absurd rectangle costs nothing), placed where it would be.
            let (fw, fh) = (c.framebuffer.width() as i64, c.framebuffer.height() as i64);
            let (x0, y0) = ((x as i64).max(0), (y as i64).max(0));
            let x1 = (x as i64 + width as i64).min(fw);
            let y1 = (y as i64 + height as i64).min(fh);
            if x1 <= x0 || y1 <= y0 {
                return Ok(());
            }
            let skipped = [(x0 - x as i64) as u32, (y0 - y as i64) as u32];
            let (x, y) = (x0 as i32, y0 as i32);
            let (w, h) = ((x1 - x0) as u32, (y1 - y0) as u32);
            let t = c.state.pixels.transfer.clone();
            match ty {
                CopyPixelsType::Color => {
                    let src = c.framebuffer.read_rgba8(x, y, w, h);
                    let colors: Vec<[f32; 4]> = src
                        .iter()
                        .map(|p| t.color(p.map(|v| v as f32 / 255.0)))
                        .collect();
                    c.draw_rect(w, h, Some(&colors), None, skipped);
                }
                CopyPixelsType::Depth => {
                    let src = c.framebuffer.read_depth(x, y, w, h);
                    let depths: Vec<f32> = src.iter().map(|&d| t.depth(d)).collect();
                    c.draw_rect(w, h, None, Some(&depths), skipped);
                }
            }
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // GL 1.5 §3.6.4: centres inside the zoomed rectangle or on its bottom
    // or left edge.
    #[test]
    fn zoom_span_takes_centres_on_the_low_edge() {
        assert_eq!(zoom_span(10.0, 11.0), (10, 11));
        assert_eq!(zoom_span(10.5, 11.5), (10, 11));
        assert_eq!(zoom_span(10.6, 11.6), (11, 12));
        assert_eq!(zoom_span(10.0, 13.0), (10, 13));
        assert_eq!(zoom_span(10.0, 7.0), (7, 10));
        assert_eq!(zoom_span(10.0, 10.2), (10, 10));
    }
}
