//! Client pixel data: formats, types, and the pixel-store modes of
//! glPixelStorei (GL 1.5 §3.6.1, §3.6.4 unpacking; §4.3.2 packing).

use super::convert::{read_group, write_group, Component};
use super::packed::PackedType;
use crate::color::unorm8;
use crate::Error;

/// The `format` argument of glTexImage2D / glReadPixels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PixelFormat {
    /// GL_RED.
    Red,
    /// GL_GREEN.
    Green,
    /// GL_BLUE.
    Blue,
    /// GL_ALPHA.
    Alpha,
    /// GL_RGB.
    Rgb,
    /// GL_RGBA.
    Rgba,
    /// GL_BGR.
    Bgr,
    /// GL_BGRA.
    Bgra,
    /// GL_LUMINANCE.
    Luminance,
    /// GL_LUMINANCE_ALPHA.
    LuminanceAlpha,
    /// GL_DEPTH_COMPONENT (ARB_depth_texture): one depth value per pixel.
    /// [`unpack`] gives it as R (its conversion to [0, 1] is a colour
    /// component's, GL 1.5 §3.6.4); only depth textures take it
    /// ([`super::depth`]).
    DepthComponent,
}

impl PixelFormat {
    /// Components per pixel.
    pub fn components(self) -> usize {
        match self {
            PixelFormat::Red
            | PixelFormat::Green
            | PixelFormat::Blue
            | PixelFormat::Alpha
            | PixelFormat::Luminance
            | PixelFormat::DepthComponent => 1,
            PixelFormat::LuminanceAlpha => 2,
            PixelFormat::Rgb | PixelFormat::Bgr => 3,
            PixelFormat::Rgba | PixelFormat::Bgra => 4,
        }
    }
}

/// The `type` argument of glTexImage2D, glDrawPixels, glReadPixels and
/// glGetTexImage (GL 1.5 table 3.5, GL_BITMAP aside).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PixelType {
    /// GL_UNSIGNED_BYTE: c / 255.
    UnsignedByte,
    /// GL_BYTE: (2c + 1) / 255.
    Byte,
    /// GL_UNSIGNED_SHORT: c / 65535.
    UnsignedShort,
    /// GL_SHORT: (2c + 1) / 65535.
    Short,
    /// GL_UNSIGNED_INT: c / (2^32 − 1), computed in f64 and rounded once.
    UnsignedInt,
    /// GL_INT: (2c + 1) / (2^32 − 1).
    Int,
    /// GL_FLOAT.
    Float,
    /// One of the packed types of table 3.8: a whole group in one element.
    Packed(PackedType),
}

impl PixelType {
    /// Bytes per element: a component of the scalar types, a whole group
    /// of a packed type. GL_*_SWAP_BYTES reverses each element.
    pub fn size(self) -> usize {
        match self {
            PixelType::UnsignedByte | PixelType::Byte => 1,
            PixelType::UnsignedShort | PixelType::Short => 2,
            PixelType::UnsignedInt | PixelType::Int | PixelType::Float => 4,
            PixelType::Packed(p) => p.size(),
        }
    }

    /// Elements per group of `format`: its components, or 1 for a packed
    /// type (GL 1.5 §3.6.4).
    pub fn elements(self, format: PixelFormat) -> usize {
        match self {
            PixelType::Packed(_) => 1,
            _ => format.components(),
        }
    }

    /// Checks that `format` may be used with this type: a packed type's
    /// component count must match the format's (table 3.8),
    /// [`Error::InvalidOperation`] otherwise.
    pub fn check_format(self, format: PixelFormat) -> Result<(), Error> {
        match self {
            PixelType::Packed(p) if !p.accepts(format) => Err(Error::InvalidOperation(format!(
                "pixel type {p:?} does not take format {format:?}"
            ))),
            _ => Ok(()),
        }
    }
}

/// Pixel-store modes for one direction (pack or unpack), GL 1.5 table 3.1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PixelStore {
    /// GL_*_ALIGNMENT: 1, 2, 4 or 8.
    pub alignment: u32,
    /// GL_*_ROW_LENGTH: pixels per row in memory; 0 means the image width.
    pub row_length: u32,
    /// GL_*_SKIP_ROWS.
    pub skip_rows: u32,
    /// GL_*_SKIP_PIXELS.
    pub skip_pixels: u32,
}

impl Default for PixelStore {
    /// The GL initial state: alignment 4, everything else 0.
    fn default() -> Self {
        PixelStore {
            alignment: 4,
            row_length: 0,
            skip_rows: 0,
            skip_pixels: 0,
        }
    }
}

impl PixelStore {
    /// Checks the modes as glPixelStorei does: the alignment must be 1, 2, 4
    /// or 8 (GL_INVALID_VALUE otherwise).
    pub fn validate(&self) -> Result<(), Error> {
        match self.alignment {
            1 | 2 | 4 | 8 => Ok(()),
            a => Err(Error::InvalidValue(format!(
                "pixel-store alignment {a}: must be 1, 2, 4 or 8"
            ))),
        }
    }

    /// Where a `width` x `height` rectangle of `format`/`ty` pixels lies in
    /// client memory under these modes (GL 1.5 §3.6.4, §4.3.2; a packed
    /// type's group is one element). Errors: an invalid alignment
    /// ([`Error::InvalidValue`]), a format the packed type does not take
    /// ([`Error::InvalidOperation`]).
    pub fn layout(
        &self,
        width: u32,
        height: u32,
        format: PixelFormat,
        ty: PixelType,
    ) -> Result<PixelLayout, Error> {
        self.validate()?;
        ty.check_format(format)?;
        let n = ty.elements(format) as u128;
        let size = ty.size() as u128;
        let align = self.alignment as u128;
        let l = if self.row_length > 0 {
            self.row_length
        } else {
            width
        } as u128;
        // k, the row stride in components: n·l when the component size is at
        // least the alignment, else rounded up to a multiple of a/s.
        let k = if size >= align {
            n * l
        } else {
            (align / size) * (size * n * l).div_ceil(align)
        };
        let row_stride = k * size;
        let pixel_size = n * size;
        let start = self.skip_pixels as u128 * pixel_size + self.skip_rows as u128 * row_stride;
        let needed = if width == 0 || height == 0 {
            0
        } else {
            start + (height as u128 - 1) * row_stride + width as u128 * pixel_size
        };
        let to_usize = |v: u128| usize::try_from(v).unwrap_or(usize::MAX);
        Ok(PixelLayout {
            start: to_usize(start),
            row_stride: to_usize(row_stride),
            pixel_size: pixel_size as usize,
            needed: to_usize(needed),
        })
    }
}

/// The placement of a pixel rectangle in client memory.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PixelLayout {
    /// Byte offset of the first pixel (after the skipped rows and pixels).
    pub start: usize,
    /// Bytes from the start of one row to the next.
    pub row_stride: usize,
    /// Bytes per pixel (components × component size).
    pub pixel_size: usize,
    /// Bytes the rectangle reaches: the end of its last pixel (0 for an
    /// empty rectangle). Saturates at `usize::MAX`.
    pub needed: usize,
}

impl PixelLayout {
    /// Byte offset of pixel `i` of row `j`; only valid once the buffer has
    /// been checked against [`PixelLayout::needed`].
    #[inline]
    fn offset(&self, i: usize, j: usize) -> usize {
        self.start + j * self.row_stride + i * self.pixel_size
    }
}

/// Positions of each RGBA component in a pixel group (`None`: absent),
/// with L going to R, G and B (GL 1.5 §3.6.4, "Conversion to RGB").
fn component_slots(format: PixelFormat) -> [Option<usize>; 4] {
    match format {
        PixelFormat::Red => [Some(0), None, None, None],
        PixelFormat::Green => [None, Some(0), None, None],
        PixelFormat::Blue => [None, None, Some(0), None],
        PixelFormat::Alpha => [None, None, None, Some(0)],
        PixelFormat::Rgb => [Some(0), Some(1), Some(2), None],
        PixelFormat::Rgba => [Some(0), Some(1), Some(2), Some(3)],
        PixelFormat::Bgr => [Some(2), Some(1), Some(0), None],
        PixelFormat::Bgra => [Some(2), Some(1), Some(0), Some(3)],
        PixelFormat::Luminance => [Some(0), Some(0), Some(0), None],
        PixelFormat::LuminanceAlpha => [Some(0), Some(0), Some(0), Some(1)],
        PixelFormat::DepthComponent => [Some(0), None, None, None],
    }
}

/// Clamps a float component to [0, 1], NaN to 0.
#[inline]
pub(crate) fn clamp01(c: f32) -> f32 {
    if c > 0.0 {
        c.min(1.0)
    } else {
        0.0
    }
}

/// Reads a `width` x `height` rectangle of client pixels (first row first)
/// into RGBA floats in [0, 1] per GL 1.5 §3.6.4: each group's components go
/// to their RGBA places; GL_LUMINANCE and GL_LUMINANCE_ALPHA copy L into R,
/// G and B ("Conversion to RGB"); then missing R, G, B become 0 and missing
/// A becomes 1 ("Final Expansion to RGBA"). Components convert per
/// [`read_group`] (native byte order; packed types per tables 3.8–3.11)
/// and are clamped to [0, 1], NaN to 0.
///
/// Errors: an invalid alignment ([`Error::InvalidValue`]), a format the
/// packed type does not take ([`Error::InvalidOperation`]), or `data`
/// shorter than the rectangle reaches ([`Error::DataTooShort`]).
pub fn unpack(
    width: u32,
    height: u32,
    format: PixelFormat,
    ty: PixelType,
    store: &PixelStore,
    data: &[u8],
) -> Result<Vec<[f32; 4]>, Error> {
    let layout = store.layout(width, height, format, ty)?;
    if data.len() < layout.needed {
        return Err(Error::DataTooShort {
            needed: layout.needed,
            given: data.len(),
        });
    }
    let (w, h) = (width as usize, height as usize);
    let mut out = Vec::new();
    out.try_reserve_exact(w * h)
        .map_err(|_| Error::OutOfMemory(format!("{width}x{height} unpacked pixels")))?;
    let slots = component_slots(format);
    let defaults = [0.0, 0.0, 0.0, 1.0];
    let n = format.components();
    for j in 0..h {
        for i in 0..w {
            let group = &data[layout.offset(i, j)..][..layout.pixel_size];
            let c = read_group(ty, n, group, false);
            out.push(std::array::from_fn(|k| match slots[k] {
                Some(s) => clamp01(c[s]),
                None => defaults[k],
            }));
        }
    }
    Ok(out)
}

/// The components of one packed group, in memory order, as unorm8 values
/// (GL 1.5 §4.3.2: L = R + G + B, clamped to [0, 1]).
fn pack_components(format: PixelFormat, p: [u8; 4]) -> ([u8; 4], usize) {
    let [r, g, b, a] = p;
    let l = (r as u16 + g as u16 + b as u16).min(255) as u8;
    match format {
        PixelFormat::Red => ([r, 0, 0, 0], 1),
        PixelFormat::Green => ([g, 0, 0, 0], 1),
        PixelFormat::Blue => ([b, 0, 0, 0], 1),
        PixelFormat::Alpha => ([a, 0, 0, 0], 1),
        PixelFormat::Rgb => ([r, g, b, 0], 3),
        PixelFormat::Rgba => ([r, g, b, a], 4),
        PixelFormat::Bgr => ([b, g, r, 0], 3),
        PixelFormat::Bgra => ([b, g, r, a], 4),
        PixelFormat::Luminance => ([l, 0, 0, 0], 1),
        PixelFormat::LuminanceAlpha => ([l, a, 0, 0], 2),
        // Colour pixels have no depth; `pack` refuses the format first.
        PixelFormat::DepthComponent => ([r, 0, 0, 0], 1),
    }
}

/// Writes RGBA8 pixels (row-major, first row first) to client memory in
/// `format`/`ty` with the pack modes `store` (GL 1.5 §4.3.2), as glReadPixels
/// does: GL_LUMINANCE is R + G + B clamped to 1; each component converts
/// per [`write_group`] (native byte order). Bytes between rows and skipped
/// pixels are left untouched.
///
/// Errors: an invalid alignment, fewer than `width * height` pixels
/// ([`Error::InvalidValue`]), or `out` shorter than the rectangle reaches
/// ([`Error::DataTooShort`]); nothing is written then.
pub fn pack(
    width: u32,
    height: u32,
    pixels: &[[u8; 4]],
    format: PixelFormat,
    ty: PixelType,
    store: &PixelStore,
    out: &mut [u8],
) -> Result<(), Error> {
    if format == PixelFormat::DepthComponent {
        return Err(Error::InvalidOperation(
            "pack: colour pixels have no GL_DEPTH_COMPONENT".into(),
        ));
    }
    let layout = store.layout(width, height, format, ty)?;
    let (w, h) = (width as usize, height as usize);
    let count = w as u128 * h as u128;
    if (pixels.len() as u128) < count {
        return Err(Error::InvalidValue(format!(
            "pack: {count} pixels needed, {} given",
            pixels.len()
        )));
    }
    if out.len() < layout.needed {
        return Err(Error::DataTooShort {
            needed: layout.needed,
            given: out.len(),
        });
    }
    for j in 0..h {
        for i in 0..w {
            let (comps, n) = pack_components(format, pixels[j * w + i]);
            let group = &mut out[layout.offset(i, j)..][..layout.pixel_size];
            let comps = comps.map(Component::Exact);
            write_group(ty, &comps[..n], false, group);
        }
    }
    Ok(())
}

/// Converts RGBA float pixels to RGBA8 (for [`pack`] from float sources),
/// clamping to [0, 1] with NaN as 0.
pub fn to_rgba8(pixels: &[[f32; 4]]) -> Vec<[u8; 4]> {
    pixels.iter().map(|p| p.map(unorm8)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn store(alignment: u32, row_length: u32, skip_rows: u32, skip_pixels: u32) -> PixelStore {
        PixelStore {
            alignment,
            row_length,
            skip_rows,
            skip_pixels,
        }
    }

    fn floats(v: &[f32]) -> Vec<u8> {
        v.iter().flat_map(|f| f.to_ne_bytes()).collect()
    }

    const B: f32 = 1.0 / 255.0;

    /// GL 1.5 §3.6.4: the component placement of every format, unsigned byte.
    #[test]
    fn unpack_every_format_unsigned_byte() {
        let s = store(1, 0, 0, 0);
        let data = [10u8, 20, 30, 40];
        let (a, b, c, d) = (10.0 * B, 20.0 * B, 30.0 * B, 40.0 * B);
        let cases: [(PixelFormat, [f32; 4]); 10] = [
            (PixelFormat::Red, [a, 0.0, 0.0, 1.0]),
            (PixelFormat::Green, [0.0, a, 0.0, 1.0]),
            (PixelFormat::Blue, [0.0, 0.0, a, 1.0]),
            (PixelFormat::Alpha, [0.0, 0.0, 0.0, a]),
            (PixelFormat::Rgb, [a, b, c, 1.0]),
            (PixelFormat::Rgba, [a, b, c, d]),
            (PixelFormat::Bgr, [c, b, a, 1.0]),
            (PixelFormat::Bgra, [c, b, a, d]),
            (PixelFormat::Luminance, [a, a, a, 1.0]),
            (PixelFormat::LuminanceAlpha, [a, a, a, b]),
        ];
        for (format, want) in cases {
            let n = format.components();
            let got = unpack(1, 1, format, PixelType::UnsignedByte, &s, &data[..n]).unwrap();
            assert_eq!(got, vec![want], "{format:?}");
        }
    }

    /// GL 1.5 §3.6.4: every format with GL_FLOAT, clamped to [0, 1], NaN → 0.
    #[test]
    fn unpack_every_format_float_clamps() {
        let s = store(4, 0, 0, 0);
        let data = floats(&[0.25, 2.0, -1.0, f32::NAN]);
        let cases: [(PixelFormat, [f32; 4]); 10] = [
            (PixelFormat::Red, [0.25, 0.0, 0.0, 1.0]),
            (PixelFormat::Green, [0.0, 0.25, 0.0, 1.0]),
            (PixelFormat::Blue, [0.0, 0.0, 0.25, 1.0]),
            (PixelFormat::Alpha, [0.0, 0.0, 0.0, 0.25]),
            (PixelFormat::Rgb, [0.25, 1.0, 0.0, 1.0]),
            (PixelFormat::Rgba, [0.25, 1.0, 0.0, 0.0]),
            (PixelFormat::Bgr, [0.0, 1.0, 0.25, 1.0]),
            (PixelFormat::Bgra, [0.0, 1.0, 0.25, 0.0]),
            (PixelFormat::Luminance, [0.25, 0.25, 0.25, 1.0]),
            (PixelFormat::LuminanceAlpha, [0.25, 0.25, 0.25, 1.0]),
        ];
        for (format, want) in cases {
            let n = format.components();
            let got = unpack(1, 1, format, PixelType::Float, &s, &data[..4 * n]).unwrap();
            assert_eq!(got, vec![want], "{format:?}");
        }
    }

    /// GL 1.5 §3.6.4: rows of 3 RGB bytes are padded to 4 at alignment 4.
    #[test]
    fn unpack_alignment_pads_rows() {
        // 1x2 RGB: row 0 = 1,2,3 + pad, row 1 = 4,5,6.
        let data = [1u8, 2, 3, 99, 4, 5, 6];
        let got = unpack(
            1,
            2,
            PixelFormat::Rgb,
            PixelType::UnsignedByte,
            &store(4, 0, 0, 0),
            &data,
        )
        .unwrap();
        assert_eq!(
            got,
            vec![[B, 2.0 * B, 3.0 * B, 1.0], [4.0 * B, 5.0 * B, 6.0 * B, 1.0]]
        );
        // Alignment 1: no padding, the 99 is row 1's red.
        let got = unpack(
            1,
            2,
            PixelFormat::Rgb,
            PixelType::UnsignedByte,
            &store(1, 0, 0, 0),
            &data,
        )
        .unwrap();
        assert_eq!(got[1], [99.0 * B, 4.0 * B, 5.0 * B, 1.0]);
    }

    /// GL 1.5 §3.6.4: the row stride k = (a/s)·⌈s·n·l / a⌉ for every
    /// alignment, and k = n·l when s ≥ a.
    #[test]
    fn layout_row_stride_formula() {
        let lum = PixelFormat::Luminance;
        let ub = PixelType::UnsignedByte;
        for (a, stride) in [(1, 5), (2, 6), (4, 8), (8, 8)] {
            let l = store(a, 0, 0, 0).layout(5, 2, lum, ub).unwrap();
            assert_eq!(l.row_stride, stride, "alignment {a}");
            assert_eq!(l.needed, stride + 5);
        }
        // 3 floats of one component: 12 bytes; alignment 8 pads to 16,
        // alignment 4 (= s) does not.
        let f = PixelType::Float;
        assert_eq!(
            store(8, 0, 0, 0).layout(3, 2, lum, f).unwrap().row_stride,
            16
        );
        assert_eq!(
            store(4, 0, 0, 0).layout(3, 2, lum, f).unwrap().row_stride,
            12
        );
        assert_eq!(
            store(1, 0, 0, 0).layout(3, 2, lum, f).unwrap().row_stride,
            12
        );
        // Empty rectangles need nothing, whatever the skips.
        assert_eq!(store(4, 0, 7, 7).layout(0, 3, lum, ub).unwrap().needed, 0);
        assert_eq!(store(4, 0, 7, 7).layout(3, 0, lum, ub).unwrap().needed, 0);
    }

    /// GL 1.5 §3.6.4: row_length, skip_rows and skip_pixels select a
    /// sub-rectangle of a larger client image.
    #[test]
    fn unpack_row_length_and_skips() {
        // A 4x3 luminance image with bytes 0..12, row length 4, alignment 1.
        let data: Vec<u8> = (0..12).collect();
        let s = store(1, 4, 1, 2);
        let got = unpack(
            2,
            2,
            PixelFormat::Luminance,
            PixelType::UnsignedByte,
            &s,
            &data,
        )
        .unwrap();
        let r: Vec<f32> = got.iter().map(|p| p[0]).collect();
        assert_eq!(r, vec![6.0 * B, 7.0 * B, 10.0 * B, 11.0 * B]);
        // The last needed byte is 11: 12 bytes suffice, 11 do not.
        assert_eq!(
            unpack(
                2,
                2,
                PixelFormat::Luminance,
                PixelType::UnsignedByte,
                &s,
                &data[..11]
            ),
            Err(Error::DataTooShort {
                needed: 12,
                given: 11
            })
        );
    }

    /// GL 1.5 §3.6.4: skips and alignment with floats (row length 3 floats
    /// of RGBA, alignment 8).
    #[test]
    fn unpack_float_rows_with_skips() {
        let vals: Vec<f32> = (0..24).map(|v| v as f32 / 32.0).collect();
        let data = floats(&vals);
        // 3 RGBA floats per row = 48 bytes, already a multiple of 8.
        let s = store(8, 3, 1, 1);
        let got = unpack(1, 1, PixelFormat::Rgba, PixelType::Float, &s, &data).unwrap();
        // Row 1 starts at float 12; pixel 1 at float 16.
        assert_eq!(
            got,
            vec![[16.0 / 32.0, 17.0 / 32.0, 18.0 / 32.0, 19.0 / 32.0]]
        );
    }

    /// GL 1.5 §3.6.4: too-short data and bad alignments are errors.
    #[test]
    fn unpack_errors() {
        let d = [0u8; 7];
        assert_eq!(
            unpack(
                2,
                2,
                PixelFormat::Rgb,
                PixelType::UnsignedByte,
                &store(4, 0, 0, 0),
                &d
            ),
            Err(Error::DataTooShort {
                needed: 14,
                given: 7
            })
        );
        for a in [0, 3, 5, 16] {
            assert!(matches!(
                unpack(
                    1,
                    1,
                    PixelFormat::Red,
                    PixelType::UnsignedByte,
                    &store(a, 0, 0, 0),
                    &d
                ),
                Err(Error::InvalidValue(_))
            ));
        }
        // Enormous skips overflow nothing: they just need too much data.
        let huge = store(8, u32::MAX, u32::MAX, u32::MAX);
        assert!(matches!(
            unpack(
                u32::MAX,
                u32::MAX,
                PixelFormat::Rgba,
                PixelType::Float,
                &huge,
                &d
            ),
            Err(Error::DataTooShort { .. })
        ));
        assert_eq!(
            unpack(0, 5, PixelFormat::Rgba, PixelType::Float, &huge, &[]),
            Ok(vec![])
        );
    }

    /// GL 1.5 §4.3.2: packing every format, unsigned byte; L = R + G + B
    /// clamped.
    #[test]
    fn pack_every_format_unsigned_byte() {
        let s = store(1, 0, 0, 0);
        let px = [[10u8, 20, 30, 40]];
        let bright = [[200u8, 100, 0, 7]];
        type Case<'a> = (PixelFormat, &'a [[u8; 4]], &'a [u8]);
        let cases: [Case; 11] = [
            (PixelFormat::Red, &px, &[10]),
            (PixelFormat::Green, &px, &[20]),
            (PixelFormat::Blue, &px, &[30]),
            (PixelFormat::Alpha, &px, &[40]),
            (PixelFormat::Rgb, &px, &[10, 20, 30]),
            (PixelFormat::Rgba, &px, &[10, 20, 30, 40]),
            (PixelFormat::Bgr, &px, &[30, 20, 10]),
            (PixelFormat::Bgra, &px, &[30, 20, 10, 40]),
            (PixelFormat::Luminance, &px, &[60]),
            (PixelFormat::LuminanceAlpha, &px, &[60, 40]),
            (PixelFormat::Luminance, &bright, &[255]),
        ];
        for (format, pixels, want) in cases {
            let mut out = vec![0xEEu8; want.len()];
            pack(1, 1, pixels, format, PixelType::UnsignedByte, &s, &mut out).unwrap();
            assert_eq!(out, want, "{format:?}");
        }
    }

    /// GL 1.5 §4.3.2: float packing is c/255, luminance clamped to 1.
    #[test]
    fn pack_float() {
        let s = store(4, 0, 0, 0);
        let mut out = vec![0u8; 8];
        pack(
            1,
            1,
            &[[255, 255, 0, 51]],
            PixelFormat::LuminanceAlpha,
            PixelType::Float,
            &s,
            &mut out,
        )
        .unwrap();
        assert_eq!(out, floats(&[1.0, 51.0 * B]));
    }

    /// GL 1.5 §4.3.2: pack honours alignment, row length and skips, leaves
    /// padding untouched, and refuses short buffers without writing.
    #[test]
    fn pack_layout_and_errors() {
        let px = [[1u8, 2, 3, 0], [4, 5, 6, 0]];
        // 1x2 RGB at alignment 4 with one skipped row of length 2.
        let s = store(4, 2, 1, 0);
        // Row stride: 6 bytes → 8. Start 8; needed 8 + 8 + 3 = 19.
        let mut out = vec![0xEEu8; 19];
        pack(
            1,
            2,
            &px,
            PixelFormat::Rgb,
            PixelType::UnsignedByte,
            &s,
            &mut out,
        )
        .unwrap();
        let mut want = vec![0xEEu8; 19];
        want[8..11].copy_from_slice(&[1, 2, 3]);
        want[16..19].copy_from_slice(&[4, 5, 6]);
        assert_eq!(out, want);

        let mut short = vec![0xEEu8; 18];
        assert_eq!(
            pack(
                1,
                2,
                &px,
                PixelFormat::Rgb,
                PixelType::UnsignedByte,
                &s,
                &mut short
            ),
            Err(Error::DataTooShort {
                needed: 19,
                given: 18
            })
        );
        assert!(short.iter().all(|&b| b == 0xEE));
        assert!(matches!(
            pack(
                2,
                2,
                &px,
                PixelFormat::Rgb,
                PixelType::UnsignedByte,
                &s,
                &mut out
            ),
            Err(Error::InvalidValue(_))
        ));
        assert!(matches!(
            pack(
                1,
                1,
                &px,
                PixelFormat::Rgb,
                PixelType::UnsignedByte,
                &store(6, 0, 0, 0),
                &mut out
            ),
            Err(Error::InvalidValue(_))
        ));
    }

    /// GL 1.5 §3.6.4 and §4.3.2: pack then unpack with the same modes gives
    /// the pixels back, for every format that keeps all of R, G, B, A.
    #[test]
    fn pack_unpack_round_trip() {
        let px: Vec<[u8; 4]> = (0..15u8)
            .map(|i| [i * 17, 255 - i * 3, i * 5, 128 + i])
            .collect();
        for ty in [PixelType::UnsignedByte, PixelType::Float] {
            for format in [PixelFormat::Rgba, PixelFormat::Bgra] {
                for s in [store(1, 0, 0, 0), store(8, 7, 2, 1), store(2, 6, 1, 3)] {
                    let need = s.layout(5, 3, format, ty).unwrap().needed;
                    let mut buf = vec![0u8; need];
                    pack(5, 3, &px, format, ty, &s, &mut buf).unwrap();
                    let back = unpack(5, 3, format, ty, &s, &buf).unwrap();
                    let back8: Vec<[u8; 4]> = to_rgba8(&back);
                    assert_eq!(back8, px, "{format:?} {ty:?} {s:?}");
                }
            }
        }
    }
}
