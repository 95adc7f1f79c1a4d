//! Depth textures (ARB_depth_texture; GL 1.4 §3.8.1 and table 3.16): the
//! precision of the depth internal formats, GL_DEPTH_TEXTURE_MODE, the
//! texture comparison parameters (ARB_shadow, GL 1.5 §3.8.14), and the
//! specification of depth levels.
//!
//! A depth texture's image keeps one f32 per texel beside its RGBA8
//! texels ([`Image::depth`]). The value stored is the depth quantized to
//! the precision the internal format implies — GL_DEPTH_COMPONENT16 to a
//! 16-bit unsigned normalized value, GL_DEPTH_COMPONENT24 (and the unsized
//! GL_DEPTH_COMPONENT, as Mesa chooses for it) to 24 bits, and
//! GL_DEPTH_COMPONENT32 to 32 bits — and then converted to the nearest
//! f32: `round(d · (2^b − 1)) / (2^b − 1)`, computed in f64 and rounded to
//! f32 once. (For 32 bits the f32 keeps fewer bits than the format
//! names; 24 bits and fewer round-trip exactly through the f32's 24-bit
//! significand to within one rounding.) Sampling reads the f32 and never
//! re-quantizes it.

use super::image::Image;
use super::{BaseFormat, Texture};
use crate::raster::CompareFunc;
use crate::Error;

/// The precision of a depth internal format (ARB_depth_texture).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum DepthPrecision {
    /// GL_DEPTH_COMPONENT16.
    Bits16,
    /// GL_DEPTH_COMPONENT24, and the unsized GL_DEPTH_COMPONENT.
    #[default]
    Bits24,
    /// GL_DEPTH_COMPONENT32.
    Bits32,
}

impl DepthPrecision {
    /// The precision the unsized GL_DEPTH_COMPONENT gets: 24 bits, the
    /// depth buffer's (GL_DEPTH_BITS).
    pub const UNSIZED: DepthPrecision = DepthPrecision::Bits24;

    /// The bits of the format (GL_TEXTURE_DEPTH_SIZE).
    pub fn bits(self) -> u32 {
        match self {
            DepthPrecision::Bits16 => 16,
            DepthPrecision::Bits24 => 24,
            DepthPrecision::Bits32 => 32,
        }
    }

    /// The precision of `bits` bits (16, 24 or 32); `None` otherwise.
    pub fn from_bits(bits: u32) -> Option<DepthPrecision> {
        match bits {
            16 => Some(DepthPrecision::Bits16),
            24 => Some(DepthPrecision::Bits24),
            32 => Some(DepthPrecision::Bits32),
            _ => None,
        }
    }

    /// `d` clamped to [0, 1] (NaN to 0), quantized to this many bits of
    /// unsigned normalized value, as the nearest f32:
    /// `round(d · (2^b − 1)) / (2^b − 1)` in f64, rounded once to f32.
    #[inline]
    pub fn quantize(self, d: f32) -> f32 {
        let d = if d > 0.0 { d.min(1.0) } else { 0.0 };
        let max = ((1u64 << self.bits()) - 1) as f64;
        ((d as f64 * max).round() / max) as f32
    }
}

/// GL_DEPTH_TEXTURE_MODE (ARB_depth_texture, GL 1.5 §3.8.14): how a depth
/// value, or the result of the depth comparison, becomes a texel for the
/// texture environment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum DepthTextureMode {
    /// GL_LUMINANCE (the initial value): (D, D, D, 1).
    #[default]
    Luminance,
    /// GL_INTENSITY: (D, D, D, D).
    Intensity,
    /// GL_ALPHA: (0, 0, 0, D).
    Alpha,
}

impl DepthTextureMode {
    /// The base format the texture environment treats the texel as.
    pub fn format(self) -> BaseFormat {
        match self {
            DepthTextureMode::Luminance => BaseFormat::Luminance,
            DepthTextureMode::Intensity => BaseFormat::Intensity,
            DepthTextureMode::Alpha => BaseFormat::Alpha,
        }
    }

    /// The texel of value `v` (a depth or a comparison result), expanded
    /// to RGBA as [`BaseFormat::expand`] expands the mode's format.
    #[inline]
    pub fn expand(self, v: f32) -> [f32; 4] {
        match self {
            DepthTextureMode::Luminance => [v, v, v, 1.0],
            DepthTextureMode::Intensity => [v; 4],
            DepthTextureMode::Alpha => [0.0, 0.0, 0.0, v],
        }
    }
}

/// GL_TEXTURE_COMPARE_MODE (ARB_shadow, GL 1.5 §3.8.14).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum TextureCompareMode {
    /// GL_NONE (the initial value): a depth texture samples its depth.
    #[default]
    None,
    /// GL_COMPARE_R_TO_TEXTURE: a depth texture samples the result of
    /// comparing r/q, clamped to [0, 1], with its depths
    /// (GL_TEXTURE_COMPARE_FUNC).
    CompareRToTexture,
}

/// Which comparison a depth texture's sampling applies, if any: the
/// function when GL_TEXTURE_COMPARE_MODE is GL_COMPARE_R_TO_TEXTURE.
/// [`CompareFunc::passes`]`(r, D)` is the spec's "r OP D" (GL_LEQUAL:
/// r ≤ D gives 1).
pub fn comparison(mode: TextureCompareMode, func: CompareFunc) -> Option<CompareFunc> {
    match mode {
        TextureCompareMode::None => None,
        TextureCompareMode::CompareRToTexture => Some(func),
    }
}

/// Checks a level and size as [`Texture::upload`] does.
fn checked_image(width: u32, height: u32) -> Result<Image, Error> {
    if width > crate::MAX_TEXTURE_SIZE || height > crate::MAX_TEXTURE_SIZE {
        return Err(Error::InvalidSize {
            width: width as i64,
            height: height as i64,
            max: crate::MAX_TEXTURE_SIZE,
        });
    }
    Image::try_zeroed(width, height)
}

impl Texture {
    /// glTexImage2D with a depth internal format: specifies level `level`
    /// as a `width` x `height` depth image of `precision` from depth
    /// values (rows, row 0 first; each clamped to [0, 1] and quantized,
    /// see the module notes), or zero depths when `depths` is `None`.
    ///
    /// Errors: as [`Texture::upload`] (level, size, count, memory); the
    /// texture is unchanged on error.
    pub fn upload_depth(
        &mut self,
        level: usize,
        precision: DepthPrecision,
        width: u32,
        height: u32,
        depths: Option<&[f32]>,
    ) -> Result<(), Error> {
        if level >= super::MAX_LEVELS {
            return Err(Error::InvalidValue(format!(
                "mip level {level} over the maximum"
            )));
        }
        let mut image = checked_image(width, height)?;
        let count = width as usize * height as usize;
        let mut plane = Vec::new();
        plane
            .try_reserve_exact(count)
            .map_err(|_| Error::OutOfMemory(format!("{width}x{height} depth image")))?;
        match depths {
            Some(d) if d.len() != count => {
                return Err(Error::InvalidValue(format!(
                    "{width}x{height} depth image needs {count} values, {} given",
                    d.len()
                )))
            }
            Some(d) => plane.extend(d.iter().map(|&v| precision.quantize(v))),
            None => plane.resize(count, 0.0),
        }
        image.set_depth(precision.bits(), plane.into_boxed_slice())?;
        self.set_level(level, BaseFormat::DepthComponent, image)
    }

    /// glTexSubImage2D (or glCopyTexSubImage2D) into a depth level:
    /// replaces the `width` x `height` rectangle at (`xoffset`, `yoffset`)
    /// with depth values (rows, row 0 first), quantized to the level's
    /// precision.
    ///
    /// Errors: an undefined level or one that is not a depth image
    /// ([`Error::InvalidOperation`]); a rectangle reaching outside the
    /// level or a value count other than `width * height`
    /// ([`Error::InvalidValue`]). The level is unchanged on error.
    pub fn sub_image_depth(
        &mut self,
        level: usize,
        xoffset: u32,
        yoffset: u32,
        width: u32,
        height: u32,
        depths: &[f32],
    ) -> Result<(), Error> {
        let Some(image) = self.level_mut(level) else {
            return Err(Error::InvalidOperation(format!(
                "depth sub-image of undefined mip level {level}"
            )));
        };
        let (iw, ih) = (image.width(), image.height());
        let Some(precision) = DepthPrecision::from_bits(image.depth_bits()) else {
            return Err(Error::InvalidOperation(format!(
                "depth sub-image of mip level {level}, which is not a depth image"
            )));
        };
        if xoffset as u64 + width as u64 > iw as u64 || yoffset as u64 + height as u64 > ih as u64 {
            return Err(Error::InvalidValue(format!(
                "sub-image {width}x{height} at ({xoffset}, {yoffset}) outside the {iw}x{ih} level"
            )));
        }
        let (w, h) = (width as usize, height as usize);
        if depths.len() != w * h {
            return Err(Error::InvalidValue(format!(
                "depth sub-image {width}x{height} needs {} values, {} given",
                w * h,
                depths.len()
            )));
        }
        if w == 0 {
            return Ok(());
        }
        let stride = iw as usize;
        let Some((plane, texels)) = image.depth_and_texels_mut() else {
            unreachable!("a depth precision implies a depth plane")
        };
        for (row, src) in depths.chunks_exact(w).enumerate() {
            let start = (yoffset as usize + row) * stride + xoffset as usize;
            for (k, &d) in src.iter().enumerate() {
                let q = precision.quantize(d);
                plane[start + k] = q;
                texels[start + k] =
                    super::image::store_texel(BaseFormat::DepthComponent, [q, 0.0, 0.0, 0.0]);
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ARB_depth_texture: each sized format keeps its bits; 16-bit values
    /// round to k/65535, 24-bit to k/(2^24 − 1); out-of-range and NaN
    /// clamp.
    #[test]
    fn quantization_by_precision() {
        let p16 = DepthPrecision::Bits16;
        assert_eq!(p16.quantize(0.5), (32768.0f64 / 65535.0) as f32);
        assert_eq!(p16.quantize(1.0 / 65535.0), (1.0f64 / 65535.0) as f32);
        assert_eq!(p16.quantize(0.4 / 65535.0), 0.0);
        let p24 = DepthPrecision::Bits24;
        let k = 12_345_678u32;
        let exact = (k as f64 / 16_777_215.0) as f32;
        assert_eq!(p24.quantize(exact), exact);
        assert_eq!(DepthPrecision::Bits32.quantize(0.3), 0.3);
        for p in [p16, p24, DepthPrecision::Bits32] {
            assert_eq!(p.quantize(-1.0), 0.0);
            assert_eq!(p.quantize(2.0), 1.0);
            assert_eq!(p.quantize(f32::NAN), 0.0);
            assert_eq!(p.quantize(1.0), 1.0);
            assert_eq!(DepthPrecision::from_bits(p.bits()), Some(p));
        }
        assert_eq!(DepthPrecision::UNSIZED, p24);
    }

    /// ARB_depth_texture: depth levels, their sub-images and the RGBA8
    /// copy (the depth as luminance).
    #[test]
    fn depth_levels_and_sub_images() {
        let mut tex = Texture::new();
        tex.upload_depth(
            0,
            DepthPrecision::Bits16,
            2,
            2,
            Some(&[0.0, 0.25, 0.5, 2.0]),
        )
        .unwrap();
        assert_eq!(tex.level_format(0), Some(BaseFormat::DepthComponent));
        let img = tex.level(0).unwrap();
        assert_eq!(img.depth_bits(), 16);
        let q = |d: f32| DepthPrecision::Bits16.quantize(d);
        assert_eq!(img.depth().unwrap(), &[0.0, q(0.25), q(0.5), 1.0]);
        assert_eq!(img.texel(1, 1), [255, 255, 255, 255]);
        tex.sub_image_depth(0, 1, 0, 1, 2, &[0.75, 0.125]).unwrap();
        let img = tex.level(0).unwrap();
        assert_eq!(img.depth().unwrap(), &[0.0, q(0.75), q(0.5), q(0.125)]);
        assert_eq!(img.texel(1, 0)[0], 191);
        assert!(matches!(
            tex.sub_image_depth(0, 1, 1, 2, 1, &[0.0, 0.0]),
            Err(Error::InvalidValue(_))
        ));
        assert!(matches!(
            tex.sub_image_depth(1, 0, 0, 1, 1, &[0.0]),
            Err(Error::InvalidOperation(_))
        ));
        assert!(matches!(
            tex.upload_depth(0, DepthPrecision::Bits24, 2, 2, Some(&[0.0])),
            Err(Error::InvalidValue(_))
        ));
        tex.upload(1, BaseFormat::Rgb, 1, 1, None).unwrap();
        assert!(matches!(
            tex.sub_image_depth(1, 0, 0, 1, 1, &[0.0]),
            Err(Error::InvalidOperation(_))
        ));
        tex.upload_depth(1, DepthPrecision::Bits24, 1, 1, None)
            .unwrap();
        assert_eq!(tex.level(1).unwrap().depth().unwrap(), &[0.0]);
    }

    /// GL 3.0 §3.8.8 on a depth texture: each level the box-filtered
    /// depths of its parent, quantized to the parent's precision.
    #[test]
    fn depth_mipmaps_are_generated() {
        let mut tex = Texture::new();
        let d = [0.0, 0.5, 0.25, 0.75, 1.0, 1.0, 0.0, 0.125];
        tex.upload_depth(0, DepthPrecision::Bits16, 4, 2, Some(&d))
            .unwrap();
        tex.generate_mipmaps(false).unwrap();
        let q = |v: f64| DepthPrecision::Bits16.quantize(v as f32);
        let l0 = tex.level(0).unwrap().depth().unwrap().to_vec();
        let mean = |k: [usize; 4]| k.iter().map(|&i| l0[i] as f64).sum::<f64>() / 4.0;
        let l1 = tex.level(1).unwrap();
        assert_eq!((l1.width(), l1.height(), l1.depth_bits()), (2, 1, 16));
        assert_eq!(
            l1.depth().unwrap(),
            &[q(mean([0, 1, 4, 5])), q(mean([2, 3, 6, 7]))]
        );
        let l2 = tex.level(2).unwrap();
        let l1d = l1.depth().unwrap();
        assert_eq!(
            l2.depth().unwrap(),
            &[q((l1d[0] as f64 + l1d[1] as f64) / 2.0)]
        );
        assert_eq!(tex.level_format(2), Some(BaseFormat::DepthComponent));
        tex.sampler.min_filter = crate::texture::MinFilter::LinearMipmapLinear;
        assert!(tex.is_complete());
    }

    /// The colour entry points on a depth format keep the depth plane:
    /// R is the depth.
    #[test]
    fn colour_uploads_of_depth_format_fill_the_plane() {
        let mut tex = Texture::new();
        let px = [[0.5, 9.0, 9.0, 9.0], [0.25, 0.0, 0.0, 0.0]];
        tex.upload(0, BaseFormat::DepthComponent, 2, 1, Some(&px))
            .unwrap();
        let q = |d: f32| DepthPrecision::UNSIZED.quantize(d);
        assert_eq!(tex.level(0).unwrap().depth().unwrap(), &[q(0.5), q(0.25)]);
        tex.sub_image(0, 1, 0, 1, 1, &[[0.75, 0.0, 0.0, 1.0]])
            .unwrap();
        assert_eq!(tex.level(0).unwrap().depth().unwrap(), &[q(0.5), q(0.75)]);
        tex.upload(1, BaseFormat::DepthComponent, 1, 1, None)
            .unwrap();
        assert_eq!(tex.level(1).unwrap().depth().unwrap(), &[0.0]);
    }

    /// GL 1.5 §3.8.14: the depth texture modes' texels.
    #[test]
    fn depth_texture_modes_expand() {
        assert_eq!(DepthTextureMode::default(), DepthTextureMode::Luminance);
        assert_eq!(
            DepthTextureMode::Luminance.expand(0.5),
            [0.5, 0.5, 0.5, 1.0]
        );
        assert_eq!(DepthTextureMode::Intensity.expand(0.5), [0.5; 4]);
        assert_eq!(DepthTextureMode::Alpha.expand(0.5), [0.0, 0.0, 0.0, 0.5]);
        for m in [
            DepthTextureMode::Luminance,
            DepthTextureMode::Intensity,
            DepthTextureMode::Alpha,
        ] {
            assert_eq!(m.format().expand([0.25, 9.0, 9.0, 0.25]), m.expand(0.25));
        }
    }
}
