//! gluScaleImage (GLU 1.3 §3.1) and GLU's error codes.
//!
//! The image is read with the unpack modes, converted to 16-bit components
//! (bytes `c·257`, floats `f·65535` truncated), resampled, and written with
//! the pack modes (bytes `c >> 8`, floats `c / 65535`), as Mesa's libGLU does.
//! Resampling follows libGLU too: an exact halving of both sides is the
//! rounded 2x2 average; otherwise each output pixel averages the input over
//! a box centred on it, as wide as one output pixel when shrinking (area
//! averaging) and one input pixel when enlarging (which interpolates
//! linearly between neighbours, wrapping around at the edges), in the same
//! single-precision arithmetic.

use crate::context::{Context, GlError};
use parvo::texture::convert::{write_group, Component};
use parvo::texture::{PixelFormat, PixelStore, PixelType};

/// A GLU error (the value GLU functions return instead of 0).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, thiserror::Error)]
pub enum GluError {
    /// GLU_INVALID_ENUM: a format or type GLU does not accept.
    #[error("GLU_INVALID_ENUM: an enumerated argument is not allowed here")]
    InvalidEnum,
    /// GLU_INVALID_VALUE: a size out of range (negative, or zero where GLU
    /// needs at least 1).
    #[error("GLU_INVALID_VALUE: a numeric argument is out of range")]
    InvalidValue,
    /// GLU_OUT_OF_MEMORY: scratch images could not be had.
    #[error("GLU_OUT_OF_MEMORY: not enough memory")]
    OutOfMemory,
    /// GLU_INVALID_OPERATION: the command cannot be done as asked (here also:
    /// a client buffer shorter than its description, or a GL command GLU
    /// issued was refused).
    #[error("GLU_INVALID_OPERATION: the operation is not allowed")]
    InvalidOperation,
}

impl GluError {
    /// The GLU enum value of this error.
    pub fn code(self) -> u32 {
        match self {
            GluError::InvalidEnum => 100_900,
            GluError::InvalidValue => 100_901,
            GluError::OutOfMemory => 100_902,
            GluError::InvalidOperation => 100_904,
        }
    }
}

impl From<parvo::Error> for GluError {
    fn from(e: parvo::Error) -> Self {
        match e {
            parvo::Error::InvalidSize { .. } | parvo::Error::InvalidValue(_) => {
                GluError::InvalidValue
            }
            parvo::Error::DataTooShort { .. } | parvo::Error::InvalidOperation(_) => {
                GluError::InvalidOperation
            }
            parvo::Error::OutOfMemory(_) => GluError::OutOfMemory,
        }
    }
}

impl From<GlError> for GluError {
    fn from(e: GlError) -> Self {
        match e {
            GlError::InvalidEnum => GluError::InvalidEnum,
            GlError::InvalidValue => GluError::InvalidValue,
            GlError::OutOfMemory => GluError::OutOfMemory,
            _ => GluError::InvalidOperation,
        }
    }
}

/// gluScaleImage with the context's unpack modes for `data_in` and pack modes
/// for `data_out`; see [`scale_image_with`].
#[allow(clippy::too_many_arguments)]
pub fn scale_image(
    ctx: &Context,
    format: PixelFormat,
    width_in: i32,
    height_in: i32,
    type_in: PixelType,
    data_in: &[u8],
    width_out: i32,
    height_out: i32,
    type_out: PixelType,
    data_out: &mut [u8],
) -> Result<(), GluError> {
    let s = ctx.state();
    scale_image_with(
        &s.unpack, &s.pack, format, width_in, height_in, type_in, data_in, width_out, height_out,
        type_out, data_out,
    )
}

/// gluScaleImage: scales a `width_in` x `height_in` image of `format` and
/// `type_in` (read with `unpack`) to `width_out` x `height_out` of
/// `type_out` (written with `pack`), as described in the module docs.
///
/// A zero size does nothing and succeeds (as libGLU); a negative one is
/// [`GluError::InvalidValue`]. Input or output buffers shorter than their
/// layouts need are [`GluError::InvalidOperation`], and nothing is written.
#[allow(clippy::too_many_arguments)]
pub fn scale_image_with(
    unpack: &PixelStore,
    pack: &PixelStore,
    format: PixelFormat,
    width_in: i32,
    height_in: i32,
    type_in: PixelType,
    data_in: &[u8],
    width_out: i32,
    height_out: i32,
    type_out: PixelType,
    data_out: &mut [u8],
) -> Result<(), GluError> {
    // parvo's GLU scales the scalar types only (GLU 1.3's packed types
    // are refused as an unknown type).
    if matches!(type_in, PixelType::Packed(_)) || matches!(type_out, PixelType::Packed(_)) {
        return Err(GluError::InvalidEnum);
    }
    if width_in == 0 || height_in == 0 || width_out == 0 || height_out == 0 {
        return Ok(());
    }
    if width_in < 0 || height_in < 0 || width_out < 0 || height_out < 0 {
        return Err(GluError::InvalidValue);
    }
    let (wi, hi, wo, ho) = (
        width_in as u32,
        height_in as u32,
        width_out as u32,
        height_out as u32,
    );
    let layout = pack.layout(wo, ho, format, type_out)?;
    if data_out.len() < layout.needed {
        return Err(GluError::InvalidOperation);
    }
    let rgba = parvo::texture::unpack(wi, hi, format, type_in, unpack, data_in)?;
    let before: Vec<[u16; 4]> = rgba.iter().map(|p| p.map(|c| to_u16(c, type_in))).collect();
    let after = scale_internal(wi, hi, &before, wo, ho)?;
    let slots = client_slots(format);
    let size = type_out.size();
    for j in 0..ho as usize {
        for i in 0..wo as usize {
            let px = after[j * wo as usize + i];
            let at = layout.start + j * layout.row_stride + i * layout.pixel_size;
            for (n, &slot) in slots.iter().enumerate() {
                let dst = &mut data_out[at + n * size..][..size];
                let v = px[slot];
                match type_out {
                    PixelType::UnsignedByte => dst[0] = (v >> 8) as u8,
                    PixelType::UnsignedShort => dst.copy_from_slice(&v.to_ne_bytes()),
                    // libGLU widens its 16-bit value to 32 bits by v·65537.
                    PixelType::UnsignedInt => {
                        dst.copy_from_slice(&(v as u32 * 65537).to_ne_bytes())
                    }
                    PixelType::Float => {
                        dst.copy_from_slice(&(v as f32 / 65535.0).to_ne_bytes());
                    }
                    // The signed types: v / 65535 converted as
                    // glReadPixels converts it.
                    _ => {
                        let c = Component::Float(v as f32 / 65535.0);
                        write_group(type_out, &[c], false, dst);
                    }
                }
            }
        }
    }
    Ok(())
}

/// An unpacked component (in [0, 1]) as libGLU's 16-bit internal value.
fn to_u16(c: f32, ty: PixelType) -> u16 {
    match ty {
        PixelType::UnsignedByte => parvo::color::unorm8(c) as u16 * 257,
        PixelType::UnsignedShort => (65535.0 * c).round() as u16,
        PixelType::UnsignedInt => (65535.0 * c as f64) as u16,
        // Truncated, as C converts the float product.
        PixelType::Float => (65535.0 * c) as u16,
        _ => (65535.0 * c).round() as u16,
    }
}

/// The RGBA component stored in each client component of `format`, in
/// memory order (luminance is taken from R, where unpacking put it).
fn client_slots(format: PixelFormat) -> &'static [usize] {
    match format {
        PixelFormat::Red | PixelFormat::Luminance | PixelFormat::DepthComponent => &[0],
        PixelFormat::Green => &[1],
        PixelFormat::Blue => &[2],
        PixelFormat::Alpha => &[3],
        PixelFormat::Rgb => &[0, 1, 2],
        PixelFormat::Rgba => &[0, 1, 2, 3],
        PixelFormat::Bgr => &[2, 1, 0],
        PixelFormat::Bgra => &[2, 1, 0, 3],
        PixelFormat::LuminanceAlpha => &[0, 3],
    }
}

/// libGLU's resampling of 16-bit RGBA pixels (rows, row 0 first).
fn scale_internal(
    wi: u32,
    hi: u32,
    data: &[[u16; 4]],
    wo: u32,
    ho: u32,
) -> Result<Vec<[u16; 4]>, GluError> {
    let mut out = Vec::new();
    out.try_reserve_exact(wo as usize * ho as usize)
        .map_err(|_| GluError::OutOfMemory)?;
    let at = |x: i64, y: i64| data[(y * wi as i64 + x) as usize];
    if wi == 2 * wo && hi == 2 * ho {
        for j in 0..ho as i64 {
            for i in 0..wo as i64 {
                let q = [
                    at(2 * i, 2 * j),
                    at(2 * i + 1, 2 * j),
                    at(2 * i, 2 * j + 1),
                    at(2 * i + 1, 2 * j + 1),
                ];
                out.push(std::array::from_fn(|c| {
                    ((q.iter().map(|p| p[c] as u32).sum::<u32>() + 2) / 4) as u16
                }));
            }
        }
        return Ok(out);
    }
    let conv_y = hi as f32 / ho as f32;
    let conv_x = wi as f32 / wo as f32;
    // The box [low, high) of output pixel `n` along an axis.
    let bounds = |n: u32, conv: f32, shrinking: bool| -> (f32, f32) {
        let centre = (conv as f64 * (n as f64 + 0.5)) as f32;
        if shrinking {
            (centre - conv / 2.0, centre + conv / 2.0)
        } else {
            ((centre as f64 - 0.5) as f32, (centre as f64 + 0.5) as f32)
        }
    };
    for i in 0..ho {
        let (low_y, high_y) = bounds(i, conv_y, hi > ho);
        for j in 0..wo {
            let (low_x, high_x) = bounds(j, conv_x, wi > wo);
            let mut totals = [0f32; 4];
            let mut area = 0f32;
            let mut y = low_y;
            let mut y_int = y.floor() as i64;
            while y < high_y {
                let y_index = (y_int + hi as i64).rem_euclid(hi as i64);
                let next = (y_int + 1) as f32;
                let y_part = if high_y < next { high_y - y } else { next - y };
                let mut x = low_x;
                let mut x_int = x.floor() as i64;
                while x < high_x {
                    let x_index = (x_int + wi as i64).rem_euclid(wi as i64);
                    let next = (x_int + 1) as f32;
                    let x_part = if high_x < next { high_x - x } else { next - x };
                    let part = x_part * y_part;
                    area += part;
                    let p = at(x_index, y_index);
                    for c in 0..4 {
                        totals[c] += p[c] as f32 * part;
                    }
                    x_int += 1;
                    x = x_int as f32;
                }
                y_int += 1;
                y = y_int as f32;
            }
            // Rounded as libGLU rounds: +0.5 before the division.
            out.push(totals.map(|t| ((t as f64 + 0.5) / area as f64) as u16));
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn store(alignment: u32) -> PixelStore {
        PixelStore {
            alignment,
            ..PixelStore::default()
        }
    }

    fn lum(wi: i32, hi: i32, data: &[u8], wo: i32, ho: i32) -> Vec<u8> {
        let mut out = vec![0xEE; (wo * ho) as usize];
        let ub = PixelType::UnsignedByte;
        scale_image_with(
            &store(1),
            &store(1),
            PixelFormat::Luminance,
            wi,
            hi,
            ub,
            data,
            wo,
            ho,
            ub,
            &mut out,
        )
        .unwrap();
        out
    }

    /// GLU 1.3 §3.1: halving both sides is the rounded 2x2 average (in
    /// 16-bit, c·257, then >> 8).
    #[test]
    fn exact_halving_is_rounded_box() {
        #[rustfmt::skip]
        let img = [
            0, 10, 200, 201,
            40, 50, 202, 255,
        ];
        // (0+10+40+50)·257 = 25700, +2 → /4 = 6425 → >> 8 = 25;
        // (200+201+202+255)·257 = 220506 → (220506+2)/4 = 55127 → 215.
        assert_eq!(lum(4, 2, &img, 2, 1), [25, 215]);
        assert_eq!(lum(2, 2, &[0, 0, 0, 1], 1, 1), [0]);
    }

    /// GLU 1.3 §3.1: shrinking by a non-integer ratio averages over each
    /// output pixel's area.
    #[test]
    fn shrinking_averages_areas() {
        // 3 → 2: boxes [0, 1.5) and [1.5, 3); values 0, 100, 200 (·257).
        // Pixel 0: (0·1 + 25700·0.5 + 0.5) / 1.5 = 8567.0 → 33;
        // pixel 1: (25700·0.5 + 51400·1 + 0.5) / 1.5 = 42833.7 → 167.
        assert_eq!(lum(3, 1, &[0, 100, 200], 2, 1), [33, 167]);
        // 3 → 1 is the mean: (0 + 100 + 200)/3 = 100 (25700 → 100).
        assert_eq!(lum(3, 1, &[0, 100, 200], 1, 1), [100]);
        // Constant stays constant whatever the ratio.
        for (wi, wo) in [(7, 3), (5, 2), (9, 4), (17, 5)] {
            let data = vec![77u8; wi as usize];
            assert_eq!(
                lum(wi, 1, &data, wo, 1),
                vec![77; wo as usize],
                "{wi}->{wo}"
            );
        }
    }

    /// GLU 1.3 §3.1: enlarging interpolates linearly between neighbours,
    /// wrapping around at the edges as libGLU does.
    #[test]
    fn enlarging_interpolates_with_wrap() {
        // [0, 255] → 4: centres at 0.25, 0.75, 1.25, 1.75 of a one-pixel box:
        // ¼·255 (wrapped) = 16383.75 → 64; 64; ¾·65535 = 49151.25 → 191; 191.
        assert_eq!(lum(2, 1, &[0, 255], 4, 1), [64, 64, 191, 191]);
        // Same along t.
        assert_eq!(lum(1, 2, &[0, 255], 1, 4), [64, 64, 191, 191]);
        // An integer enlargement of a constant image is constant.
        assert_eq!(lum(1, 1, &[9], 3, 2), [9; 6]);
    }

    /// GLU 1.3 §3.1: unpack modes for the input, pack modes for the output,
    /// every format's components, float in and out.
    #[test]
    fn pixel_modes_formats_and_types() {
        // 1x2 BGR at unpack alignment 4 (row 1 starts at byte 4), shrunk in
        // t to 1x1: the box [0, 2) averages the two rows.
        let data = [10u8, 20, 30, 99, 30, 40, 50];
        let mut out = [0xEEu8; 3];
        let ub = PixelType::UnsignedByte;
        scale_image_with(
            &store(4),
            &store(1),
            PixelFormat::Bgr,
            1,
            2,
            ub,
            &data,
            1,
            1,
            ub,
            &mut out,
        )
        .unwrap();
        // B: (10·257 + 30·257 + 0.5)/2 = 5140.25 → 20; G → 30; R → 40.
        assert_eq!(out, [20, 30, 40]);

        // Float out: 16-bit / 65535; 2x1 LUMINANCE_ALPHA → 1x1.
        let mut fout = [0u8; 8];
        scale_image_with(
            &store(1),
            &store(4),
            PixelFormat::LuminanceAlpha,
            2,
            1,
            ub,
            &[0, 255, 255, 255],
            1,
            1,
            PixelType::Float,
            &mut fout,
        )
        .unwrap();
        let l = f32::from_ne_bytes(fout[..4].try_into().unwrap());
        let a = f32::from_ne_bytes(fout[4..].try_into().unwrap());
        // (0 + 65535 + 0.5)/2 = 32767.75 → 32767; alpha 65535 → 1.
        assert_eq!(l, 32767.0 / 65535.0);
        assert_eq!(a, 1.0);

        // Float in: 0.5 → 32767 (truncated) → >> 8 = 127.
        let half = 0.5f32.to_ne_bytes();
        let mut one = [0u8; 1];
        scale_image_with(
            &store(4),
            &store(1),
            PixelFormat::Alpha,
            1,
            1,
            PixelType::Float,
            &half,
            1,
            1,
            ub,
            &mut one,
        )
        .unwrap();
        assert_eq!(one, [127]);
    }

    /// GLU 1.3 §3.1 errors: negative sizes are GLU_INVALID_VALUE, zero
    /// sizes do nothing, short buffers are refused without writing.
    #[test]
    fn errors() {
        let ub = PixelType::UnsignedByte;
        let f = PixelFormat::Rgba;
        let mut out = [0xEEu8; 16];
        let s = store(4);
        let run = |wi, hi, data: &[u8], wo, ho, out: &mut [u8]| {
            scale_image_with(&s, &s, f, wi, hi, ub, data, wo, ho, ub, out)
        };
        assert_eq!(
            run(-1, 1, &[0; 4], 1, 1, &mut out),
            Err(GluError::InvalidValue)
        );
        assert_eq!(
            run(1, 1, &[0; 4], 1, -2, &mut out),
            Err(GluError::InvalidValue)
        );
        assert_eq!(run(0, -1, &[], 1, 1, &mut out), Ok(()));
        assert_eq!(
            run(2, 1, &[0; 4], 1, 1, &mut out),
            Err(GluError::InvalidOperation)
        );
        assert_eq!(
            run(1, 1, &[0; 4], 2, 3, &mut out),
            Err(GluError::InvalidOperation)
        );
        assert!(out.iter().all(|&b| b == 0xEE));
        assert_eq!(GluError::InvalidEnum.code(), 100_900);
        assert_eq!(GluError::InvalidValue.code(), 100_901);
        assert_eq!(GluError::OutOfMemory.code(), 100_902);
        assert_eq!(GluError::InvalidOperation.code(), 100_904);
    }
}
