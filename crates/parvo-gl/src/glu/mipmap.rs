//! gluBuild2DMipmaps (GLU 1.3 §3.2) with libGLU's semantics: an image whose
//! sides are not powers of two is first scaled to the nearest powers of two
//! that fit, by area averaging; then levels are built by 2x2 box filtering
//! down to 1x1 and each is specified with glTexImage2D.
//!
//! GLU works in the client's component type: for GL_UNSIGNED_BYTE each
//! level is bytes, with the rounded 2x2 average `(a + b + c + d + 2) / 4`
//! (`(a + b) / 2` once a side is 1, see [`box_2x2`]) and the truncated area
//! average when scaling; for GL_FLOAT each level stays float until GL
//! stores it.

use super::scale::GluError;
use crate::context::{Context, PixelStoreParam, TextureTarget};
use parvo::texture::{box_2x2, pixel, BaseFormat, Image, PixelFormat, PixelStore, PixelType};
use parvo::MAX_TEXTURE_SIZE;

/// libGLU's nearest power of two: `n` rounded to a power of two by its two
/// leading bits — up when the bit after the leading one is set (3 → 4,
/// 6 → 8, 12 → 16), down otherwise (5 → 4, 11 → 8). 0 for 0.
pub fn nearest_power(n: u32) -> u64 {
    if n == 0 {
        return 0;
    }
    let top = 1u64 << (31 - n.leading_zeros());
    if top >= 2 && n as u64 & (top >> 1) != 0 {
        2 * top
    } else {
        top
    }
}

/// The level-0 size gluBuild2DMipmaps uses for a `width` x `height` image:
/// the [`nearest_power`] of each side, then both sides halved (each at
/// least 1) until the texture fits, as libGLU finds it with a level-1 proxy
/// texture: level 1 must fit GL_MAX_TEXTURE_SIZE / 2.
pub fn closest_fit(width: u32, height: u32) -> (u32, u32) {
    let limit = (MAX_TEXTURE_SIZE / 2) as u64;
    let (mut w, mut h) = (nearest_power(width).max(1), nearest_power(height).max(1));
    loop {
        let half = |n: u64| if n > 1 { n / 2 } else { n };
        let (w1, h1) = (half(w), half(h));
        if w1 <= limit && h1 <= limit {
            return (w as u32, h as u32);
        }
        (w, h) = (w1, h1);
    }
}

/// One mip level in GLU's working type.
enum Level {
    /// GL_UNSIGNED_BYTE: RGBA bytes.
    Bytes(Image),
    /// GL_FLOAT: RGBA floats, rows first.
    Floats {
        width: u32,
        height: u32,
        pixels: Vec<[f32; 4]>,
    },
}

impl Level {
    fn size(&self) -> (u32, u32) {
        match self {
            Level::Bytes(img) => (img.width(), img.height()),
            Level::Floats { width, height, .. } => (*width, *height),
        }
    }

    /// GLU's 2x2 halving in the level's type.
    fn halve(&self) -> Level {
        match self {
            Level::Bytes(img) => Level::Bytes(box_2x2(img)),
            Level::Floats {
                width,
                height,
                pixels,
            } => {
                let (w, h) = (*width as usize, *height as usize);
                let (cw, ch) = ((w / 2).max(1), (h / 2).max(1));
                let at = |x: usize, y: usize| pixels[y * w + x];
                let mut out = Vec::with_capacity(cw * ch);
                for j in 0..ch {
                    for i in 0..cw {
                        out.push(if w >= 2 && h >= 2 {
                            let q = [
                                at(2 * i, 2 * j),
                                at(2 * i + 1, 2 * j),
                                at(2 * i, 2 * j + 1),
                                at(2 * i + 1, 2 * j + 1),
                            ];
                            std::array::from_fn(|c| (q[0][c] + q[1][c] + q[2][c] + q[3][c]) / 4.0)
                        } else if h == 1 {
                            let (a, b) = (at(2 * i, 0), at(2 * i + 1, 0));
                            std::array::from_fn(|c| (a[c] + b[c]) / 2.0)
                        } else {
                            let (a, b) = (at(0, 2 * j), at(0, 2 * j + 1));
                            std::array::from_fn(|c| (a[c] + b[c]) / 2.0)
                        });
                    }
                }
                Level::Floats {
                    width: cw as u32,
                    height: ch as u32,
                    pixels: out,
                }
            }
        }
    }

    /// The level as tightly packed GL_RGBA client data, and its type.
    fn client_data(&self) -> (PixelType, Vec<u8>) {
        match self {
            Level::Bytes(img) => (
                PixelType::UnsignedByte,
                img.texels().iter().flatten().copied().collect(),
            ),
            Level::Floats { pixels, .. } => (
                PixelType::Float,
                pixels
                    .iter()
                    .flatten()
                    .flat_map(|c| c.to_ne_bytes())
                    .collect(),
            ),
        }
    }
}

/// The box-filter taps of scaling `input` texels to `output` along an axis:
/// output `j` covers input `[j·input/output, (j+1)·input/output)`, and each
/// input texel weighs its overlap, in units of 1/output texel (the weights of
/// one output sum to `input`).
fn area_taps(input: u32, output: u32) -> Vec<Vec<(usize, u64)>> {
    let (p, c) = (input as u64, output as u64);
    (0..c)
        .map(|j| {
            let (lo, hi) = (j * p, (j + 1) * p);
            (lo / c..hi.div_ceil(c))
                .map(|k| (k as usize, ((k + 1) * c).min(hi) - (k * c).max(lo)))
                .filter(|&(_, w)| w > 0)
                .collect()
        })
        .collect()
}

/// libGLU's scaling of the user's image to the level-0 size: an exact
/// halving of both sides is the 2x2 box; otherwise each output texel is the
/// area average of the input under it (truncated for bytes, as libGLU's
/// conversion of the float average truncates; computed exactly here, where
/// libGLU's single-precision sums can land one below an exact integer).
fn scale_level(level: &Level, wo: u32, ho: u32) -> Level {
    let (wi, hi) = level.size();
    if wi == 2 * wo && hi == 2 * ho {
        return level.halve();
    }
    let (xt, yt) = (area_taps(wi, wo), area_taps(hi, ho));
    let area = wi as u64 * hi as u64;
    match level {
        Level::Bytes(img) => {
            let mut texels = Vec::with_capacity(wo as usize * ho as usize);
            for ty in &yt {
                for tx in &xt {
                    let mut sum = [0u64; 4];
                    for &(y, wy) in ty {
                        for &(x, wx) in tx {
                            let t = img.texel(x as u32, y as u32);
                            for c in 0..4 {
                                sum[c] += wx * wy * t[c] as u64;
                            }
                        }
                    }
                    texels.push(sum.map(|s| (s / area) as u8));
                }
            }
            Level::Bytes(Image::from_texels(wo, ho, texels).expect("size matches"))
        }
        Level::Floats { pixels, .. } => {
            let mut out = Vec::with_capacity(wo as usize * ho as usize);
            for ty in &yt {
                for tx in &xt {
                    let mut sum = [0f64; 4];
                    for &(y, wy) in ty {
                        for &(x, wx) in tx {
                            let p = pixels[y * wi as usize + x];
                            for c in 0..4 {
                                sum[c] += (wx * wy) as f64 * p[c] as f64;
                            }
                        }
                    }
                    out.push(sum.map(|s| (s / area as f64) as f32));
                }
            }
            Level::Floats {
                width: wo,
                height: ho,
                pixels: out,
            }
        }
    }
}

/// Sets the four unpack modes GLU touches.
fn set_unpack(ctx: &mut Context, s: &PixelStore) {
    let as_i32 = |v: u32| i32::try_from(v).unwrap_or(i32::MAX);
    // These only fail between glBegin and glEnd, where the GL error is
    // recorded and the uploads that follow fail too.
    let _ = ctx.pixel_store(false, PixelStoreParam::Alignment, as_i32(s.alignment));
    let _ = ctx.pixel_store(false, PixelStoreParam::RowLength, as_i32(s.row_length));
    let _ = ctx.pixel_store(false, PixelStoreParam::SkipRows, as_i32(s.skip_rows));
    let _ = ctx.pixel_store(false, PixelStoreParam::SkipPixels, as_i32(s.skip_pixels));
}

/// gluBuild1DMipmaps (GLU 1.3 §3.2) on the texture bound to
/// GL_TEXTURE_1D: the `width`-pixel row of `format`/`ty` at `data` scaled
/// to the nearest power of two that fits (as a level-1 proxy finds it),
/// then halved down to one texel, each level specified with glTexImage1D —
/// the levels gluBuild2DMipmaps builds from a `width` x 1 image (libGLU's
/// rounding: `(a + b) / 2` for bytes). Errors as [`build_2d_mipmaps`]'.
pub fn build_1d_mipmaps(
    ctx: &mut Context,
    internal: BaseFormat,
    width: i32,
    format: PixelFormat,
    ty: PixelType,
    data: &[u8],
) -> Result<(), GluError> {
    let target = TextureTarget::Texture1D;
    build_2d_mipmaps_for(ctx, target, internal, width, 1, format, ty, data)
}

/// gluBuild3DMipmaps (GLU 1.3 §3.2) on the texture bound to
/// GL_TEXTURE_3D: the `size` image of `format`/`ty` at `data`, unpacked
/// with the context's unpack modes (GL_UNPACK_IMAGE_HEIGHT and
/// GL_UNPACK_SKIP_IMAGES included), each side scaled to its
/// [`nearest_power`] and then all halved until level 1 fits
/// GL_MAX_3D_TEXTURE_SIZE / 2 (as libGLU asks a level-1 proxy), by area
/// averaging; then each level the 2x2x2 box average of the one before
/// (rounded; a side of 1 stays 1) down to 1x1x1, each specified with
/// glTexImage3D. The unpack modes are left as they were.
///
/// Errors: a side below 1 ([`GluError::InvalidValue`]); `data` shorter than
/// the image ([`GluError::InvalidOperation`]); a refused glTexImage3D (its
/// GL error is recorded too).
pub fn build_3d_mipmaps(
    ctx: &mut Context,
    internal: BaseFormat,
    size: [i32; 3],
    format: PixelFormat,
    ty: PixelType,
    data: &[u8],
) -> Result<(), GluError> {
    use parvo::texture::volume::resample_volume;
    if size.iter().any(|&v| v < 1) {
        return Err(GluError::InvalidValue);
    }
    let user = size.map(|v| v as u32);
    let rgba = ctx.unpack_volume(user, format, ty, data)?;
    let texels = pixel::to_rgba8(&rgba);
    let limit = (parvo::texture::MAX_3D_TEXTURE_SIZE / 2) as u64;
    let mut fit = user.map(|v| nearest_power(v).max(1));
    while fit.iter().any(|&v| (if v > 1 { v / 2 } else { v }) > limit) {
        fit = fit.map(|v| if v > 1 { v / 2 } else { v });
    }
    let fit = fit.map(|v| v as u32);
    let mut level = if fit == user {
        texels
    } else {
        resample_volume(&texels, user, fit)
    };
    let saved = (ctx.state().unpack, ctx.state().pixels.unpack_modes);
    set_unpack(
        ctx,
        &PixelStore {
            alignment: 1,
            row_length: 0,
            skip_rows: 0,
            skip_pixels: 0,
        },
    );
    let _ = ctx.pixel_store(false, PixelStoreParam::ImageHeight, 0);
    let _ = ctx.pixel_store(false, PixelStoreParam::SkipImages, 0);
    let mut result = Ok(());
    let mut side = fit;
    let levels = fit.iter().max().copied().unwrap_or(1).trailing_zeros() as i32;
    for n in 0..=levels {
        if n > 0 {
            let half = side.map(|v| (v / 2).max(1));
            level = resample_volume(&level, side, half);
            side = half;
        }
        let bytes: Vec<u8> = level.iter().flatten().copied().collect();
        let dims = side.map(|v| v as i32);
        let ub = PixelType::UnsignedByte;
        let r = ctx.tex_image_3d(n, internal, dims, 0, PixelFormat::Rgba, ub, Some(&bytes));
        if let Err(e) = r {
            result = Err(e.into());
            break;
        }
    }
    set_unpack(ctx, &saved.0);
    let as_i32 = |v: u32| i32::try_from(v).unwrap_or(i32::MAX);
    let _ = ctx.pixel_store(
        false,
        PixelStoreParam::ImageHeight,
        as_i32(saved.1.image_height),
    );
    let _ = ctx.pixel_store(
        false,
        PixelStoreParam::SkipImages,
        as_i32(saved.1.skip_images),
    );
    result
}

/// gluBuild2DMipmaps on the texture bound to GL_TEXTURE_2D: reads the
/// `width` x `height` image of `format`/`ty` from `data` with the context's
/// unpack modes; if a side is not a power of two, scales the image to
/// [`closest_fit`]; specifies it as level 0 of base format `internal`, then
/// each 2x2 box-filtered level down to 1x1 (levels 1 ..= log2 of the larger
/// side), each with glTexImage2D. The unpack modes are left as they were.
///
/// Errors: a side below 1 ([`GluError::InvalidValue`]); `data` shorter than
/// the image ([`GluError::InvalidOperation`]); a refused glTexImage2D (its
/// GL error is recorded too, and mapped to the GLU error).
#[allow(clippy::too_many_arguments)]
pub fn build_2d_mipmaps(
    ctx: &mut Context,
    internal: BaseFormat,
    width: i32,
    height: i32,
    format: PixelFormat,
    ty: PixelType,
    data: &[u8],
) -> Result<(), GluError> {
    let target = TextureTarget::Texture2D;
    build_2d_mipmaps_for(ctx, target, internal, width, height, format, ty, data)
}

/// [`build_2d_mipmaps`] into image target `target`: GL_TEXTURE_2D or a
/// face of the bound cube map (GLU 1.3 accepts the cube map faces
/// wherever it takes GL_TEXTURE_2D; a face's levels must be square, else
/// the first glTexImage2D refuses them with GL_INVALID_VALUE), or
/// GL_TEXTURE_1D ([`build_1d_mipmaps`]: `height` is taken as 1).
/// GL_TEXTURE_CUBE_MAP, which names no image, and GL_TEXTURE_3D are
/// [`GluError::InvalidEnum`].
#[allow(clippy::too_many_arguments)]
pub fn build_2d_mipmaps_for(
    ctx: &mut Context,
    target: TextureTarget,
    internal: BaseFormat,
    width: i32,
    height: i32,
    format: PixelFormat,
    ty: PixelType,
    data: &[u8],
) -> Result<(), GluError> {
    if matches!(target, TextureTarget::CubeMap | TextureTarget::Texture3D) {
        return Err(GluError::InvalidEnum);
    }
    // A 1D image is one row.
    let height = if target == TextureTarget::Texture1D {
        1
    } else {
        height
    };
    if width < 1 || height < 1 {
        return Err(GluError::InvalidValue);
    }
    let (w, h) = (width as u32, height as u32);
    let rgba = pixel::unpack(w, h, format, ty, &ctx.state().unpack, data)?;
    let user = match ty {
        PixelType::UnsignedByte => {
            let texels = pixel::to_rgba8(&rgba);
            Level::Bytes(Image::from_texels(w, h, texels).expect("unpack gives w·h pixels"))
        }
        _ => Level::Floats {
            width: w,
            height: h,
            pixels: rgba,
        },
    };
    let (pw, ph) = closest_fit(w, h);
    let mut level = if (w, h) == (pw, ph) {
        user
    } else {
        scale_level(&user, pw, ph)
    };
    let levels = pw.max(ph).trailing_zeros() as i32;

    let saved = ctx.state().unpack;
    set_unpack(
        ctx,
        &PixelStore {
            alignment: 1,
            row_length: 0,
            skip_rows: 0,
            skip_pixels: 0,
        },
    );
    let mut result = Ok(());
    for n in 0..=levels {
        if n > 0 {
            level = level.halve();
        }
        let (lw, lh) = level.size();
        let (lty, bytes) = level.client_data();
        let (lw, lh) = (lw as i32, lh as i32);
        let rgba = PixelFormat::Rgba;
        let r = match target {
            TextureTarget::Texture1D => {
                ctx.tex_image_1d(n, internal, lw, 0, rgba, lty, Some(&bytes))
            }
            _ => ctx.tex_image_2d(target, n, internal, lw, lh, 0, rgba, lty, Some(&bytes)),
        };
        if let Err(e) = r {
            result = Err(e.into());
            break;
        }
    }
    set_unpack(ctx, &saved);
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    /// libGLU nearestPower: rounding by the two leading bits.
    #[test]
    fn nearest_power_table() {
        let cases = [
            (1, 1),
            (2, 2),
            (3, 4),
            (4, 4),
            (5, 4),
            (6, 8),
            (7, 8),
            (11, 8),
            (12, 16),
            (23, 16),
            (24, 32),
            (100, 128),
            (64, 64),
            (u32::MAX, 1 << 32),
        ];
        for (n, want) in cases {
            assert_eq!(nearest_power(n), want, "{n}");
        }
        assert_eq!(nearest_power(0), 0);
    }

    /// libGLU closestFit: powers of two, both sides halved together until
    /// level 1 fits GL_MAX_TEXTURE_SIZE / 2.
    #[test]
    fn closest_fit_halves_both_sides() {
        let max = MAX_TEXTURE_SIZE;
        assert_eq!(closest_fit(3, 5), (4, 4));
        assert_eq!(closest_fit(1, 1), (1, 1));
        assert_eq!(closest_fit(640, 480), (512, 512));
        assert_eq!(closest_fit(max, 4), (max, 4));
        // 24576 → 32768: too big; both sides halve (4 → 2).
        assert_eq!(closest_fit(24576, 4), (max, 2));
        assert_eq!(closest_fit(u32::MAX, 1), (max, 1));
        assert_eq!(closest_fit(u32::MAX, u32::MAX), (max, max));
    }

    /// The area taps of every output sum to the input size.
    #[test]
    fn area_taps_weights_sum() {
        for (i, o) in [(3, 4), (5, 4), (3, 2), (7, 16), (100, 64), (1, 8)] {
            for taps in area_taps(i, o) {
                assert_eq!(taps.iter().map(|t| t.1).sum::<u64>(), i as u64, "{i}->{o}");
            }
        }
        // 3 → 4: output 0 covers input [0, 0.75): input 0 with weight 3 of 4.
        assert_eq!(area_taps(3, 4)[1], vec![(0, 1), (1, 2)]);
    }
}
