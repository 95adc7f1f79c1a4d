//! One texture image (one mip level): texels stored as expanded RGBA8.

use super::BaseFormat;
use crate::color::unorm8;
use crate::Error;

/// A texture image of `width` x `height` texels, row 0 first (the bottom row
/// in GL terms, t = 0), each texel expanded to RGBA8 by its base format.
///
/// An image of a depth texture (GL_DEPTH_COMPONENT, ARB_depth_texture)
/// also holds a depth plane: one f32 per texel, already quantized to the
/// precision of its internal format ([`super::depth::DepthPrecision`]),
/// which depth sampling and comparison read; its RGBA8 texels are then the
/// depth as 8-bit luminance, for whatever reads texels only.
#[derive(Debug, Clone, PartialEq)]
pub struct Image {
    width: u32,
    height: u32,
    texels: Vec<[u8; 4]>,
    /// The depth plane of a depth texture's image, row-major like `texels`.
    depth: Option<Box<[f32]>>,
    /// Bits of the depth plane's precision (0 without one).
    depth_bits: u8,
}

impl Image {
    /// An image with every texel set to `fill`.
    pub fn filled(width: u32, height: u32, fill: [u8; 4]) -> Image {
        Image {
            width,
            height,
            texels: vec![fill; width as usize * height as usize],
            depth: None,
            depth_bits: 0,
        }
    }

    /// An image from texels in rows, row 0 first; `None` if the count is
    /// not `width * height`.
    pub fn from_texels(width: u32, height: u32, texels: Vec<[u8; 4]>) -> Option<Image> {
        (texels.len() == width as usize * height as usize).then_some(Image {
            width,
            height,
            texels,
            depth: None,
            depth_bits: 0,
        })
    }

    /// An image with every texel zero, refusing (rather than aborting) when
    /// the memory cannot be had.
    pub fn try_zeroed(width: u32, height: u32) -> Result<Image, Error> {
        let mut texels = Vec::new();
        let count = width as usize * height as usize;
        texels
            .try_reserve_exact(count)
            .map_err(|_| Error::OutOfMemory(format!("{width}x{height} texture image")))?;
        texels.resize(count, [0; 4]);
        Ok(Image {
            width,
            height,
            texels,
            depth: None,
            depth_bits: 0,
        })
    }

    /// An image from unpacked RGBA pixels (rows, row 0 first): each pixel is
    /// converted to `format` and expanded back to RGBA
    /// ([`BaseFormat::expand`]), then stored as 8-bit unsigned normalized
    /// components, as Mesa stores the unsized internal formats.
    ///
    /// Errors if `pixels` does not hold exactly `width * height` pixels.
    pub fn from_rgba(
        width: u32,
        height: u32,
        format: BaseFormat,
        pixels: &[[f32; 4]],
    ) -> Result<Image, Error> {
        let count = width as usize * height as usize;
        if pixels.len() != count {
            return Err(Error::InvalidValue(format!(
                "{width}x{height} image needs {count} pixels, {} given",
                pixels.len()
            )));
        }
        let mut image = Image::try_zeroed(width, height)?;
        for (dst, &src) in image.texels.iter_mut().zip(pixels) {
            *dst = store_texel(format, src);
        }
        Ok(image)
    }

    /// Width in texels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in texels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// All texels, row-major, row 0 first.
    pub fn texels(&self) -> &[[u8; 4]] {
        &self.texels
    }

    /// All texels, mutable.
    pub fn texels_mut(&mut self) -> &mut [[u8; 4]] {
        &mut self.texels
    }

    /// The texel at column `i`, row `j` (both in range; panics otherwise).
    #[inline]
    pub fn texel(&self, i: u32, j: u32) -> [u8; 4] {
        self.texels[j as usize * self.width as usize + i as usize]
    }

    /// The depth plane, row-major, row 0 first: `Some` for an image of a
    /// depth texture.
    #[inline]
    pub fn depth(&self) -> Option<&[f32]> {
        self.depth.as_deref()
    }

    /// The bits of precision of the depth plane (16, 24 or 32; 0 for an
    /// image without one): GL_TEXTURE_DEPTH_SIZE.
    #[inline]
    pub fn depth_bits(&self) -> u32 {
        self.depth_bits as u32
    }

    /// The depth plane and the RGBA8 texels together, mutable (to change
    /// a depth texel and its 8-bit copy at once); `None` without a depth
    /// plane.
    pub fn depth_and_texels_mut(&mut self) -> Option<(&mut [f32], &mut [[u8; 4]])> {
        let depth = self.depth.as_deref_mut()?;
        Some((depth, &mut self.texels))
    }

    /// Gives the image a depth plane of `bits` precision, the values
    /// `depth` (one per texel, already quantized), and sets the RGBA8
    /// texels to the depths as 8-bit luminance. Errors if the count is not
    /// `width * height`.
    pub fn set_depth(&mut self, bits: u32, depth: Box<[f32]>) -> Result<(), Error> {
        if depth.len() != self.texels.len() {
            return Err(Error::InvalidValue(format!(
                "{}x{} depth image needs {} values, {} given",
                self.width,
                self.height,
                self.texels.len(),
                depth.len()
            )));
        }
        for (t, &d) in self.texels.iter_mut().zip(depth.iter()) {
            *t = store_texel(BaseFormat::DepthComponent, [d, 0.0, 0.0, 0.0]);
        }
        self.depth = Some(depth);
        self.depth_bits = bits.min(255) as u8;
        Ok(())
    }
}

/// One unpacked RGBA pixel as the stored RGBA8 texel of base format `format`.
#[inline]
pub fn store_texel(format: BaseFormat, rgba: [f32; 4]) -> [u8; 4] {
    format.expand(rgba).map(unorm8)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// GL 1.5 §3.8.1, table 3.15: the stored texel of each base format.
    #[test]
    fn from_rgba_expands_then_quantizes() {
        let px = [[0.2, 0.4, 0.6, 0.8]];
        let cases = [
            (BaseFormat::Alpha, [0, 0, 0, 204]),
            (BaseFormat::Luminance, [51, 51, 51, 255]),
            (BaseFormat::LuminanceAlpha, [51, 51, 51, 204]),
            (BaseFormat::Intensity, [51, 51, 51, 51]),
            (BaseFormat::Rgb, [51, 102, 153, 255]),
            (BaseFormat::Rgba, [51, 102, 153, 204]),
        ];
        for (format, want) in cases {
            let img = Image::from_rgba(1, 1, format, &px).unwrap();
            assert_eq!(img.texels(), &[want], "{format:?}");
        }
        // NaN and out-of-range components clamp (NaN to 0).
        let img = Image::from_rgba(1, 1, BaseFormat::Rgba, &[[f32::NAN, 2.0, -1.0, 0.5]]);
        assert_eq!(img.unwrap().texels(), &[[0, 255, 0, 128]]);
    }

    /// GL 1.5 §3.8.1: the pixel count must match the image size.
    #[test]
    fn from_rgba_checks_count() {
        assert!(Image::from_rgba(2, 1, BaseFormat::Rgb, &[[0.0; 4]]).is_err());
        let empty = Image::from_rgba(0, 7, BaseFormat::Rgb, &[]).unwrap();
        assert_eq!(
            (empty.width(), empty.height(), empty.texels().len()),
            (0, 7, 0)
        );
    }
}
