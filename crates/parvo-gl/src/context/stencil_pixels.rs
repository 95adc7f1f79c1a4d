//! Stencil indices drawn and copied (GL 1.5 §3.6.4, §4.3.1, §4.3.3):
//! glDrawPixels(GL_STENCIL_INDEX) and glCopyPixels(GL_STENCIL). The
//! groups are placed from the raster position on the pixels whose centres
//! their zoomed rectangles cover, as colour and depth groups are
//! ([`super::zoom_span`]), and each writes its index into the stencil
//! buffer through the stencil write mask, inside the scissor box: the
//! fragments of stencil indices go to the stencil buffer, not through the
//! fragment stage. GL_INDEX_SHIFT, GL_INDEX_OFFSET and GL_MAP_STENCIL
//! (recorded by glPixelTransfer / glPixelMap) are not applied.

use super::pixels::{zoom_span, PixelDataType};
use super::{Context, GlError, GlResult};
use parvo::texture::PixelFormat;

/// The stencil index in `b` as `ty` holds it (integers as they are, floats
/// rounded to the nearest integer, GL 1.5 §3.6.4), its low 8 bits (the
/// buffer's).
fn read_index(ty: PixelDataType, b: &[u8], swap: bool) -> u8 {
    let mut x = [0u8; 4];
    let n = ty.size();
    x[..n].copy_from_slice(&b[..n]);
    if swap {
        x[..n].reverse();
    }
    let v: i64 = match ty {
        PixelDataType::UnsignedByte => x[0] as i64,
        PixelDataType::Byte => x[0] as i8 as i64,
        PixelDataType::UnsignedShort => u16::from_ne_bytes([x[0], x[1]]) as i64,
        PixelDataType::Short => i16::from_ne_bytes([x[0], x[1]]) as i64,
        PixelDataType::UnsignedInt => u32::from_ne_bytes(x) as i64,
        PixelDataType::Int => i32::from_ne_bytes(x) as i64,
        PixelDataType::Float => {
            let f = f32::from_ne_bytes(x);
            if f.is_finite() {
                f.round().clamp(i32::MIN as f32, i32::MAX as f32) as i64
            } else {
                0
            }
        }
        // Refused before any index is read (a packed type takes colour
        // formats only, GL 1.5 table 3.8).
        PixelDataType::Packed(_) => 0,
    };
    v as u8
}

impl Context {
    /// glDrawPixels(GL_STENCIL_INDEX): GL_INVALID_OPERATION without a
    /// stencil buffer or for `data` shorter than the rectangle,
    /// GL_INVALID_VALUE for a negative size; `None` draws nothing.
    pub fn draw_stencil_pixels(
        &mut self,
        width: i32,
        height: i32,
        ty: PixelDataType,
        data: Option<&[u8]>,
    ) -> GlResult {
        self.command(|c| {
            if width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            if c.stencil_bits() == 0 || matches!(ty, PixelDataType::Packed(_)) {
                return Err(GlError::InvalidOperation);
            }
            let Some(data) = data else { return Ok(()) };
            if !c.state.pixels.raster_pos.valid || width == 0 || height == 0 {
                return Ok(());
            }
            let (w, h) = (width as u32, height as u32);
            // One index per group, laid out as any one-component format.
            let layout = c.state.unpack.layout(w, h, PixelFormat::Luminance, ty)?;
            if data.len() < layout.needed {
                return Err(GlError::InvalidOperation);
            }
            let swap = c.state.pixels.unpack_modes.swap_bytes && ty.size() > 1;
            let mut values = Vec::new();
            values
                .try_reserve_exact(w as usize * h as usize)
                .map_err(|_| GlError::OutOfMemory)?;
            for j in 0..h as usize {
                for i in 0..w as usize {
                    let at = layout.start + j * layout.row_stride + i * layout.pixel_size;
                    values.push(read_index(ty, &data[at..], swap));
                }
            }
            c.write_stencil_rect(w, h, &values, [0, 0]);
            Ok(())
        })
    }

    /// glCopyPixels(GL_STENCIL): the stencil of the rectangle at (`x`,
    /// `y`) drawn as glDrawPixels(GL_STENCIL_INDEX) draws it (the part of
    /// the source inside the framebuffer, placed where it would be).
    /// GL_INVALID_OPERATION without a stencil buffer, GL_INVALID_VALUE for
    /// a negative size.
    pub fn copy_stencil_pixels(&mut self, x: i32, y: i32, width: i32, height: i32) -> GlResult {
        self.command(|c| {
            if width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            if c.stencil_bits() == 0 {
                return Err(GlError::InvalidOperation);
            }
            if !c.state.pixels.raster_pos.valid || width == 0 || height == 0 {
                return Ok(());
            }
            let (fw, fh) = (c.framebuffer.width() as i64, c.framebuffer.height() as i64);
            let (x0, y0) = ((x as i64).max(0), (y as i64).max(0));
            let x1 = (x as i64 + width as i64).min(fw);
            let y1 = (y as i64 + height as i64).min(fh);
            if x1 <= x0 || y1 <= y0 {
                return Ok(());
            }
            let skipped = [(x0 - x as i64) as u32, (y0 - y as i64) as u32];
            let (w, h) = ((x1 - x0) as u32, (y1 - y0) as u32);
            let values = c.framebuffer.read_stencil(x0 as i32, y0 as i32, w, h);
            c.write_stencil_rect(w, h, &values, skipped);
            Ok(())
        })
    }

    /// Writes `values` (`width` x `height`, first row first) zoomed from
    /// the raster position into the stencil buffer, through the write mask
    /// and the scissor box; `skipped` groups before the first move the
    /// origin by their zoomed size (glCopyPixels' source cut to the
    /// framebuffer).
    fn write_stencil_rect(&mut self, width: u32, height: u32, values: &[u8], skipped: [u32; 2]) {
        let rp = self.state.pixels.raster_pos;
        let [zx, zy] = self.state.pixels.zoom.map(|z| z as f64);
        let xr = rp.window[0] as f64 + zx * skipped[0] as f64;
        let yr = rp.window[1] as f64 + zy * skipped[1] as f64;
        if !(zx.is_finite() && zy.is_finite() && xr.is_finite() && yr.is_finite()) {
            return;
        }
        let s = &self.state;
        let mask = s.stencil.write_mask as u8;
        let (mut lo, mut hi) = (
            [0i64, 0],
            [
                self.framebuffer.width() as i64,
                self.framebuffer.height() as i64,
            ],
        );
        if s.scissor_test {
            let [sx, sy, sw, sh] = s.scissor.map(|v| v as i64);
            lo = [lo[0].max(sx), lo[1].max(sy)];
            hi = [hi[0].min(sx + sw), hi[1].min(sy + sh)];
        }
        let w = width as usize;
        for m in 0..height as usize {
            let (ya, yb) = zoom_span(yr + zy * m as f64, yr + zy * (m + 1) as f64);
            for n in 0..w {
                let (xa, xb) = zoom_span(xr + zx * n as f64, xr + zx * (n + 1) as f64);
                let v = values[m * w + n];
                for y in ya.max(lo[1])..yb.min(hi[1]) {
                    for x in xa.max(lo[0])..xb.min(hi[0]) {
                        self.framebuffer.write_stencil(x as u32, y as u32, v, mask);
                    }
                }
            }
        }
    }
}
