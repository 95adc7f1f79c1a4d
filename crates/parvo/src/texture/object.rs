//! A texture object: its mip levels, base format and sampling parameters;
//! level specification (glTexImage2D, glTexSubImage2D), completeness
//! (GL 1.5 §3.8.10) and sampling with level-of-detail selection
//! (GL 1.5 §3.8.8, §3.8.9).

use super::image::store_texel;
use super::sampler::ResolvedSampler;
use super::{BaseFormat, Derivatives, Image, MagFilter, MinFilter, Wrap};
use crate::{Error, MAX_TEXTURE_SIZE};

/// GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT: the largest degree of anisotropy
/// sampling honours (EXT_texture_filter_anisotropic).
pub const MAX_ANISOTROPY: f32 = 16.0;

/// An area filter beyond the GL mipmap filters: parvo's
/// `GL_TEXTURE_AREA_FILTER_PARVO` texture parameter.
///
/// The C ABI spells it with [`GL_TEXTURE_AREA_FILTER_PARVO`] as the
/// glTexParameteri pname and [`GL_NONE`](AreaFilter::GL_NONE) or
/// [`GL_EWA_PARVO`] as the value. The values are in the range the GL enum
/// registry sets aside for experimental extensions (0x6000–0x7FFF), so they
/// cannot collide with any registered GL enum.
///
/// Anisotropic filtering is not a variant: as in
/// EXT_texture_filter_anisotropic it follows from
/// [`Sampler::max_anisotropy`] > 1 whatever this is set to, except that
/// [`AreaFilter::Ewa`] takes precedence when both apply.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum AreaFilter {
    /// GL_NONE (the default): the GL filters, anisotropic when
    /// GL_TEXTURE_MAX_ANISOTROPY_EXT > 1.
    #[default]
    None,
    /// GL_EWA_PARVO: Heckbert's elliptical weighted average (see
    /// [`super::ewa`]); used when minifying with a mipmap min filter.
    Ewa,
}

impl AreaFilter {
    /// The C ABI value meaning [`AreaFilter::None`] (GL_NONE).
    pub const GL_NONE: u32 = 0;

    /// The filter for a C ABI value, `None` for an unknown value (the GL
    /// layer reports GL_INVALID_ENUM).
    pub fn from_gl(value: u32) -> Option<AreaFilter> {
        match value {
            AreaFilter::GL_NONE => Some(AreaFilter::None),
            GL_EWA_PARVO => Some(AreaFilter::Ewa),
            _ => None,
        }
    }

    /// The C ABI value of this filter.
    pub fn to_gl(self) -> u32 {
        match self {
            AreaFilter::None => AreaFilter::GL_NONE,
            AreaFilter::Ewa => GL_EWA_PARVO,
        }
    }
}

/// glTexParameteri pname of parvo's area filter extension: the value is
/// GL_NONE (0) or [`GL_EWA_PARVO`] (see [`AreaFilter`]).
pub const GL_TEXTURE_AREA_FILTER_PARVO: u32 = 0x6A00;

/// The value of [`GL_TEXTURE_AREA_FILTER_PARVO`] selecting
/// [`AreaFilter::Ewa`].
pub const GL_EWA_PARVO: u32 = 0x6A01;

/// The sampling state of a texture object (glTexParameter).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sampler {
    /// GL_TEXTURE_MIN_FILTER.
    pub min_filter: MinFilter,
    /// GL_TEXTURE_MAG_FILTER.
    pub mag_filter: MagFilter,
    /// GL_TEXTURE_WRAP_S.
    pub wrap_s: Wrap,
    /// GL_TEXTURE_WRAP_T.
    pub wrap_t: Wrap,
    /// GL_TEXTURE_WRAP_R (GL 1.2; read by 3D textures only).
    pub wrap_r: Wrap,
    /// GL_TEXTURE_BORDER_COLOR, each component in [0, 1].
    pub border_color: [f32; 4],
    /// GL_TEXTURE_MIN_LOD.
    pub min_lod: f32,
    /// GL_TEXTURE_MAX_LOD.
    pub max_lod: f32,
    /// GL_TEXTURE_BASE_LEVEL.
    pub base_level: u32,
    /// GL_TEXTURE_MAX_LEVEL.
    pub max_level: u32,
    /// GL_TEXTURE_LOD_BIAS (per texture object).
    pub lod_bias: f32,
    /// GL_TEXTURE_MAX_ANISOTROPY_EXT, in [1, [`MAX_ANISOTROPY`]]; set it
    /// through [`Sampler::set_max_anisotropy`] to have it checked. Sampling
    /// clamps any other value into range (NaN as 1).
    pub max_anisotropy: f32,
    /// parvo's GL_TEXTURE_AREA_FILTER_PARVO.
    pub area_filter: AreaFilter,
    /// GL_TEXTURE_COMPARE_MODE (ARB_shadow; read for depth textures only).
    pub compare_mode: super::depth::TextureCompareMode,
    /// GL_TEXTURE_COMPARE_FUNC (ARB_shadow, EXT_shadow_funcs; initially
    /// GL_LEQUAL).
    pub compare_func: crate::raster::CompareFunc,
    /// GL_DEPTH_TEXTURE_MODE (ARB_depth_texture; initially GL_LUMINANCE).
    pub depth_mode: super::depth::DepthTextureMode,
}

impl Sampler {
    /// glTexParameterf(GL_TEXTURE_MAX_ANISOTROPY_EXT): values over
    /// [`MAX_ANISOTROPY`] are clamped to it, as the extension allows.
    ///
    /// Errors: a value below 1 or NaN ([`Error::InvalidValue`], the
    /// extension's GL_INVALID_VALUE); the sampler is unchanged then.
    pub fn set_max_anisotropy(&mut self, value: f32) -> Result<(), Error> {
        if value < 1.0 || value.is_nan() {
            return Err(Error::InvalidValue(format!(
                "GL_TEXTURE_MAX_ANISOTROPY_EXT {value} below 1"
            )));
        }
        self.max_anisotropy = value.min(MAX_ANISOTROPY);
        Ok(())
    }

    /// The degree of anisotropy sampling uses: [`Sampler::max_anisotropy`]
    /// clamped to [1, [`MAX_ANISOTROPY`]], NaN as 1.
    #[inline]
    pub fn effective_anisotropy(&self) -> f32 {
        if self.max_anisotropy.is_nan() {
            1.0
        } else {
            self.max_anisotropy.clamp(1.0, MAX_ANISOTROPY)
        }
    }
}

impl Default for Sampler {
    /// The GL initial state (GL 1.5 table 6.17).
    fn default() -> Self {
        Sampler {
            min_filter: MinFilter::NearestMipmapLinear,
            mag_filter: MagFilter::Linear,
            wrap_s: Wrap::Repeat,
            wrap_t: Wrap::Repeat,
            wrap_r: Wrap::Repeat,
            border_color: [0.0; 4],
            min_lod: -1000.0,
            max_lod: 1000.0,
            base_level: 0,
            max_level: 1000,
            lod_bias: 0.0,
            max_anisotropy: 1.0,
            area_filter: AreaFilter::None,
            compare_mode: super::depth::TextureCompareMode::None,
            compare_func: crate::raster::CompareFunc::LessEqual,
            depth_mode: super::depth::DepthTextureMode::Luminance,
        }
    }
}

/// The number of mip levels a texture can hold: log2(MAX_TEXTURE_SIZE) + 1.
pub const MAX_LEVELS: usize = 15;

/// A 2D texture: up to [`MAX_LEVELS`] images, a base internal format and the
/// sampling parameters.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Texture {
    levels: Vec<Option<Image>>,
    formats: Vec<Option<BaseFormat>>,
    /// Sampling parameters.
    pub sampler: Sampler,
    /// Mipmap generation (GL_GENERATE_MIPMAP and parvo's linear-light mode).
    pub generation: super::mipmap::MipmapGeneration,
    /// The six faces when this is a cube map ([`Texture::new_cube`]); its
    /// own levels are then unused.
    pub(super) cube: Option<Box<super::cube::CubeFaces>>,
    /// How many dimensions the images have (1D textures ride the 2D
    /// levels as `width` x 1 images; see [`super::volume`]).
    pub(super) dims: Dimensions,
    /// A 3D texture's height and depth of each level (index = level; 0
    /// where not specified). Its levels are stored as `width` x
    /// `height·depth` images, slice k's rows after slice k − 1's
    /// ([`super::volume`]).
    pub(super) volume_sides: Vec<[u32; 2]>,
}

/// The dimensionality of a texture's images: which of GL_TEXTURE_1D,
/// GL_TEXTURE_2D (and the cube map's faces) or GL_TEXTURE_3D it was made
/// for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Dimensions {
    /// GL_TEXTURE_1D: images of height 1 whose t is ignored.
    One,
    /// GL_TEXTURE_2D and cube maps.
    #[default]
    Two,
    /// GL_TEXTURE_3D.
    Three,
}

/// `floor(log2(n))` for `n ≥ 1`; 0 for `n = 0`.
#[inline]
fn floor_log2(n: u32) -> u32 {
    31 - n.max(1).leading_zeros()
}

/// Checks a mip level number.
fn check_level(level: usize) -> Result<(), Error> {
    if level >= MAX_LEVELS {
        return Err(Error::InvalidValue(format!(
            "mip level {level} over {}",
            MAX_LEVELS - 1
        )));
    }
    Ok(())
}

/// Checks an image size against GL_MAX_TEXTURE_SIZE (0 is allowed: an empty
/// level).
fn check_size(width: u32, height: u32) -> Result<(), Error> {
    if width > MAX_TEXTURE_SIZE || height > MAX_TEXTURE_SIZE {
        return Err(Error::InvalidSize {
            width: width as i64,
            height: height as i64,
            max: MAX_TEXTURE_SIZE,
        });
    }
    Ok(())
}

impl Texture {
    /// An empty texture with the GL initial sampling state.
    pub fn new() -> Texture {
        Texture::default()
    }

    /// Specifies level `level` from a ready image (glTexImage2D).
    ///
    /// Errors: `level ≥ MAX_LEVELS` ([`Error::InvalidValue`]); a side over
    /// GL_MAX_TEXTURE_SIZE ([`Error::InvalidSize`]).
    pub fn set_level(
        &mut self,
        level: usize,
        format: BaseFormat,
        image: Image,
    ) -> Result<(), Error> {
        check_level(level)?;
        check_size(image.width(), image.height())?;
        self.put_level(level, format, image);
        Ok(())
    }

    /// Stores `image` as level `level` (< [`MAX_LEVELS`]) without checking
    /// its sides (a 3D level's stacked slices may be taller than
    /// GL_MAX_TEXTURE_SIZE).
    pub(super) fn put_level(&mut self, level: usize, format: BaseFormat, image: Image) {
        if self.levels.len() <= level {
            self.levels.resize(level + 1, None);
            self.formats.resize(level + 1, None);
        }
        self.levels[level] = Some(image);
        self.formats[level] = Some(format);
    }

    /// glTexImage2D: specifies level `level` as a `width` x `height` image of
    /// base format `format` from unpacked RGBA pixels (rows, row 0 first), or
    /// with unspecified (here: zero) contents when `pixels` is `None`. For
    /// [`BaseFormat::DepthComponent`] R is the depth, stored as
    /// [`Texture::upload_depth`] stores it at the unsized precision.
    /// Sides of 0 give an empty level, which makes the texture incomplete.
    ///
    /// Errors: `level ≥ MAX_LEVELS` or a pixel count other than
    /// `width * height` ([`Error::InvalidValue`]); a side over
    /// GL_MAX_TEXTURE_SIZE ([`Error::InvalidSize`]); no memory
    /// ([`Error::OutOfMemory`]). The texture is unchanged on error.
    pub fn upload(
        &mut self,
        level: usize,
        format: BaseFormat,
        width: u32,
        height: u32,
        pixels: Option<&[[f32; 4]]>,
    ) -> Result<(), Error> {
        check_level(level)?;
        check_size(width, height)?;
        if format == BaseFormat::DepthComponent {
            // R is the depth (ARB_depth_texture), at the unsized precision.
            let depths = pixels.map(|p| p.iter().map(|c| c[0]).collect::<Vec<f32>>());
            let precision = super::depth::DepthPrecision::UNSIZED;
            return self.upload_depth(level, precision, width, height, depths.as_deref());
        }
        let image = match pixels {
            Some(p) => Image::from_rgba(width, height, format, p)?,
            None => Image::try_zeroed(width, height)?,
        };
        self.set_level(level, format, image)
    }

    /// glTexSubImage2D: replaces the `width` x `height` rectangle at
    /// (`xoffset`, `yoffset`) of level `level` with unpacked RGBA pixels
    /// (rows, row 0 first), converted by the level's base format.
    ///
    /// Errors: `level ≥ MAX_LEVELS`, a rectangle reaching outside the level
    /// or a pixel count other than `width * height` ([`Error::InvalidValue`]);
    /// a level never specified ([`Error::InvalidOperation`]). The level is
    /// unchanged on error.
    pub fn sub_image(
        &mut self,
        level: usize,
        xoffset: u32,
        yoffset: u32,
        width: u32,
        height: u32,
        pixels: &[[f32; 4]],
    ) -> Result<(), Error> {
        check_level(level)?;
        let Some(format) = self.level_format(level) else {
            return Err(Error::InvalidOperation(format!(
                "sub-image of undefined mip level {level}"
            )));
        };
        if format == BaseFormat::DepthComponent {
            // R is the depth: the depth plane changes with the texels.
            let depths: Vec<f32> = pixels.iter().map(|c| c[0]).collect();
            return self.sub_image_depth(level, xoffset, yoffset, width, height, &depths);
        }
        let Some(image) = self.level_mut(level) else {
            return Err(Error::InvalidOperation(format!(
                "sub-image of undefined mip level {level}"
            )));
        };
        let (iw, ih) = (image.width(), image.height());
        if xoffset as u64 + width as u64 > iw as u64 || yoffset as u64 + height as u64 > ih as u64 {
            return Err(Error::InvalidValue(format!(
                "sub-image {width}x{height} at ({xoffset}, {yoffset}) outside the {iw}x{ih} level"
            )));
        }
        let (w, h) = (width as usize, height as usize);
        if pixels.len() != w * h {
            return Err(Error::InvalidValue(format!(
                "sub-image {width}x{height} needs {} pixels, {} given",
                w * h,
                pixels.len()
            )));
        }
        if w == 0 {
            return Ok(());
        }
        let stride = iw as usize;
        let texels = image.texels_mut();
        for (row, src) in pixels.chunks_exact(w).enumerate() {
            let start = (yoffset as usize + row) * stride + xoffset as usize;
            for (dst, &p) in texels[start..start + w].iter_mut().zip(src) {
                *dst = store_texel(format, p);
            }
        }
        Ok(())
    }

    /// The image at `level`, if specified.
    pub fn level(&self, level: usize) -> Option<&Image> {
        self.levels.get(level).and_then(|l| l.as_ref())
    }

    /// The image at `level`, mutable (glTexSubImage2D).
    pub fn level_mut(&mut self, level: usize) -> Option<&mut Image> {
        self.levels.get_mut(level).and_then(|l| l.as_mut())
    }

    /// The base internal format of `level`, if specified.
    pub fn level_format(&self, level: usize) -> Option<BaseFormat> {
        self.formats.get(level).copied().flatten()
    }

    /// The base format of the base level, which the texture environment uses
    /// (of the +X face's base level for a cube map).
    pub fn base_format(&self) -> Option<BaseFormat> {
        let images = self.cube.as_ref().map_or(self, |c| c.first());
        images.level_format(self.sampler.base_level as usize)
    }

    /// q of GL 1.5 §3.8.9: the last mip level sampling may use,
    /// `min(p, max_level)` with `p = floor(log2(max(w, h))) + base` for a
    /// base level of `w` x `h`; never below the base level.
    pub fn max_mip_level(&self) -> usize {
        let images = self.cube.as_ref().map_or(self, |c| c.first());
        images.max_mip_level_with(&self.sampler)
    }

    /// [`Texture::max_mip_level`] of this texture's levels with the base and
    /// max level of `sp` (for a cube map's face, the cube's sampler).
    pub(crate) fn max_mip_level_with(&self, sp: &Sampler) -> usize {
        let base = sp.base_level as usize;
        let Some([w, h, d]) = self.level_size(base) else {
            return base;
        };
        let p = base + floor_log2(w.max(h).max(d)) as usize;
        p.min(sp.max_level as usize).max(base)
    }

    /// Whether sampling with the current parameters is defined; if not, GL
    /// 1.5 §3.8.10 says the unit behaves as if texturing were disabled.
    ///
    /// The base level must exist with both sides nonzero. When the min filter
    /// uses mipmaps the texture must also be mipmap complete: base level ≤
    /// max level, and every level from the base to q exists with the base
    /// size halved per level (floor, at least 1) and the base format. A cube
    /// map must be cube complete instead (GL 1.5 §3.8.10, see
    /// [`super::cube`]).
    pub fn is_complete(&self) -> bool {
        if let Some(cube) = &self.cube {
            return cube.is_complete(&self.sampler);
        }
        if self.dims == Dimensions::Three {
            return self.volume_is_complete();
        }
        let sp = &self.sampler;
        let base = sp.base_level as usize;
        let (Some(img), Some(format)) = (self.level(base), self.level_format(base)) else {
            return false;
        };
        let (w, h) = (img.width(), img.height());
        if w == 0 || h == 0 {
            return false;
        }
        if !sp.min_filter.uses_mipmaps() {
            return true;
        }
        if sp.base_level > sp.max_level {
            return false;
        }
        let q = self.max_mip_level();
        (base..=q).enumerate().all(|(k, d)| {
            let k = k as u32;
            let want = (
                w.checked_shr(k).unwrap_or(0).max(1),
                h.checked_shr(k).unwrap_or(0).max(1),
            );
            match (self.level(d), self.level_format(d)) {
                (Some(l), Some(f)) => (l.width(), l.height()) == want && f == format,
                _ => false,
            }
        })
    }

    /// Whether λ can change what this texture's sampling returns: not when
    /// the min and mag filters are the same single-level filter.
    pub fn needs_lambda(&self) -> bool {
        !matches!(
            (self.sampler.min_filter, self.sampler.mag_filter),
            (MinFilter::Nearest, MagFilter::Nearest) | (MinFilter::Linear, MagFilter::Linear)
        )
    }

    /// Whether sampling needs the whole footprint ([`Texture::sample_footprint`])
    /// rather than λ alone: when GL_TEXTURE_MAX_ANISOTROPY_EXT is over 1, or
    /// the EWA area filter is on with a mipmap min filter. Decided once per
    /// draw.
    pub fn needs_footprint(&self) -> bool {
        let sp = &self.sampler;
        sp.effective_anisotropy() > 1.0
            || (sp.area_filter == AreaFilter::Ewa && sp.min_filter.uses_mipmaps())
    }

    /// Samples at (s, t) given the screen-space derivatives `d` of (s, t)
    /// there, the pixel's footprint, and the texture unit's LOD bias
    /// `unit_bias`. Returns expanded RGBA in [0, 1].
    ///
    /// - With the EWA area filter and a mipmap min filter: the elliptical
    ///   weighted average of [`super::ewa::sample_ewa`].
    /// - Else with GL_TEXTURE_MAX_ANISOTROPY_EXT > 1: the anisotropic
    ///   filter of EXT_texture_filter_anisotropic ([`super::aniso::sample_anisotropic`]).
    /// - Else, and whenever a coordinate, a derivative or the bias is not
    ///   finite: exactly [`Texture::sample`] with λ = log2 ρ + `unit_bias`,
    ///   as the fragment stage's plain path computes it.
    ///
    /// This resolves the sampling state on every call
    /// ([`ResolvedSampler::sample_footprint`] is the per-draw form).
    pub fn sample_footprint(&self, s: f32, t: f32, d: &Derivatives, unit_bias: f32) -> [f32; 4] {
        ResolvedSampler::new(self, unit_bias).map_or([0.0; 4], |r| r.sample_footprint(s, t, d))
    }

    /// Samples at (s, t) with level of detail `lambda`, which is
    /// `log2 ρ` plus the unit's bias, as the fragment stage computes it.
    /// Returns expanded RGBA in [0, 1] (see [`BaseFormat::expand`]).
    ///
    /// GL 1.5 §3.8.8–§3.8.9: λ' = λ + GL_TEXTURE_LOD_BIAS, clamped to
    /// [GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD]. λ' ≤ c magnifies (the mag
    /// filter on the base level), where c = ½ if the mag filter is GL_LINEAR
    /// and the min filter is GL_NEAREST_MIPMAP_NEAREST or
    /// GL_NEAREST_MIPMAP_LINEAR, else c = 0; otherwise the min filter
    /// applies, with the spec's mip level selection. A NaN λ becomes
    /// GL_TEXTURE_MIN_LOD (so magnifies with the default -1000), and
    /// magnifies if the bounds are NaN too.
    ///
    /// A texture without a base level samples as transparent black; an
    /// otherwise incomplete one never panics but its result is unspecified.
    ///
    /// This resolves the sampling state on every call; a draw resolves it
    /// once ([`ResolvedSampler`]) and samples through that.
    pub fn sample(&self, s: f32, t: f32, lambda: f32) -> [f32; 4] {
        ResolvedSampler::new(self, 0.0).map_or([0.0; 4], |r| r.sample(s, t, lambda))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const RED: [f32; 4] = [1.0, 0.0, 0.0, 1.0];
    const GREEN: [f32; 4] = [0.0, 1.0, 0.0, 1.0];
    const BLUE: [f32; 4] = [0.0, 0.0, 1.0, 1.0];

    fn flat(tex: &mut Texture, level: usize, w: u32, h: u32, c: [f32; 4]) {
        let px = vec![c; (w * h) as usize];
        tex.upload(level, BaseFormat::Rgba, w, h, Some(&px))
            .unwrap();
    }

    /// A 4x4 red, 2x2 green, 1x1 blue pyramid.
    fn pyramid(min: MinFilter, mag: MagFilter) -> Texture {
        let mut tex = Texture::new();
        flat(&mut tex, 0, 4, 4, RED);
        flat(&mut tex, 1, 2, 2, GREEN);
        flat(&mut tex, 2, 1, 1, BLUE);
        tex.sampler.min_filter = min;
        tex.sampler.mag_filter = mag;
        tex
    }

    /// A 2x1 base level [black, white] and a 1x1 grey level 1; at s = 0.375
    /// nearest gives black (0), linear gives 0.25.
    fn black_white(min: MinFilter, mag: MagFilter) -> Texture {
        let mut tex = Texture::new();
        let px = [[0.0, 0.0, 0.0, 1.0], [1.0, 1.0, 1.0, 1.0]];
        tex.upload(0, BaseFormat::Luminance, 2, 1, Some(&px))
            .unwrap();
        tex.upload(
            1,
            BaseFormat::Luminance,
            1,
            1,
            Some(&[[0.6, 0.0, 0.0, 1.0]]),
        )
        .unwrap();
        tex.sampler.min_filter = min;
        tex.sampler.mag_filter = mag;
        tex
    }

    fn red_of(tex: &Texture, lambda: f32) -> f32 {
        tex.sample(0.375, 0.5, lambda)[0]
    }

    /// GL 1.5 §3.8.9: λ ≤ 0 magnifies, λ > 0 minifies (c = 0).
    #[test]
    fn min_mag_switch_at_zero() {
        let tex = black_white(MinFilter::Linear, MagFilter::Nearest);
        assert_eq!(red_of(&tex, -1.0), 0.0);
        assert_eq!(red_of(&tex, f32::NEG_INFINITY), 0.0);
        assert_eq!(red_of(&tex, 0.0), 0.0);
        assert_eq!(red_of(&tex, 0.001), 0.25);
        let tex = black_white(MinFilter::Nearest, MagFilter::Linear);
        assert_eq!(red_of(&tex, 0.0), 0.25);
        assert_eq!(red_of(&tex, 0.001), 0.0);
    }

    /// GL 1.5 §3.8.9: with a GL_LINEAR mag filter and a NEAREST_MIPMAP_*
    /// min filter, c = ½: λ in (0, ½] still magnifies.
    #[test]
    fn switch_point_half_for_linear_mag_nearest_mipmap() {
        for min in [
            MinFilter::NearestMipmapNearest,
            MinFilter::NearestMipmapLinear,
        ] {
            let tex = black_white(min, MagFilter::Linear);
            assert_eq!(red_of(&tex, 0.4), 0.25, "{min:?}");
            assert_eq!(red_of(&tex, 0.5), 0.25, "{min:?}");
        }
        // Just over ½ minifies: NEAREST_MIPMAP_NEAREST takes level 1,
        // NEAREST_MIPMAP_LINEAR blends levels 0 (black) and 1 by frac(λ).
        let grey = 153.0 * (1.0 / 255.0);
        let tex = black_white(MinFilter::NearestMipmapNearest, MagFilter::Linear);
        assert_eq!(red_of(&tex, 0.5001), grey);
        let tex = black_white(MinFilter::NearestMipmapLinear, MagFilter::Linear);
        let got = red_of(&tex, 0.75);
        assert!((got - 0.75 * grey).abs() < 1e-6, "{got}");
        // With a GL_NEAREST mag filter, c = 0: λ = 0.4 minifies with
        // NEAREST_MIPMAP_LINEAR, blending 60 % black level 0 and 40 % level 1.
        let tex = black_white(MinFilter::NearestMipmapLinear, MagFilter::Nearest);
        let got = red_of(&tex, 0.4);
        assert!((got - 0.4 * grey).abs() < 1e-6, "{got}");
        // LINEAR_MIPMAP_NEAREST at λ = 0.75 takes level 1.
        let tex = black_white(MinFilter::LinearMipmapNearest, MagFilter::Linear);
        assert_eq!(red_of(&tex, 0.75), grey);
    }

    /// GL 1.5 §3.8.9: NEAREST_MIPMAP_NEAREST and LINEAR_MIPMAP_NEAREST pick
    /// d = base for λ ≤ ½, else base + ⌈λ + ½⌉ − 1, at most q.
    #[test]
    fn mipmap_nearest_level_selection() {
        for min in [
            MinFilter::NearestMipmapNearest,
            MinFilter::LinearMipmapNearest,
        ] {
            let tex = pyramid(min, MagFilter::Nearest);
            let at = |l: f32| tex.sample(0.5, 0.5, l);
            assert_eq!(at(0.25), RED, "{min:?}");
            assert_eq!(at(0.5), RED, "{min:?}");
            assert_eq!(at(0.51), GREEN, "{min:?}");
            assert_eq!(at(1.5), GREEN, "{min:?}");
            assert_eq!(at(1.51), BLUE, "{min:?}");
            assert_eq!(at(7.0), BLUE, "{min:?}");
            assert_eq!(at(1e30), BLUE, "{min:?}");
            assert_eq!(at(f32::INFINITY), BLUE, "{min:?}");
        }
    }

    /// GL 1.5 §3.8.9: the *_MIPMAP_LINEAR filters blend levels
    /// base + ⌊λ⌋ and the next by frac(λ), and use level q alone beyond it.
    #[test]
    fn mipmap_linear_trilinear_blend() {
        for min in [
            MinFilter::NearestMipmapLinear,
            MinFilter::LinearMipmapLinear,
        ] {
            let tex = pyramid(min, MagFilter::Nearest);
            let at = |l: f32| tex.sample(0.5, 0.5, l);
            assert_eq!(at(0.5), [0.5, 0.5, 0.0, 1.0], "{min:?}");
            assert_eq!(at(0.25), [0.75, 0.25, 0.0, 1.0], "{min:?}");
            assert_eq!(at(1.0), GREEN, "{min:?}");
            assert_eq!(at(1.25), [0.0, 0.75, 0.25, 1.0], "{min:?}");
            assert_eq!(at(2.0), BLUE, "{min:?}");
            assert_eq!(at(9.5), BLUE, "{min:?}");
        }
    }

    /// GL 1.5 §3.8.9: base and max level bound the levels used, and levels
    /// count from the base level.
    #[test]
    fn base_and_max_level() {
        let mut tex = pyramid(MinFilter::LinearMipmapLinear, MagFilter::Nearest);
        tex.sampler.max_level = 1;
        assert_eq!(tex.max_mip_level(), 1);
        assert_eq!(tex.sample(0.5, 0.5, 5.0), GREEN);
        tex.sampler.max_level = 1000;
        tex.sampler.base_level = 1;
        assert_eq!(tex.max_mip_level(), 2);
        assert_eq!(tex.sample(0.5, 0.5, -1.0), GREEN);
        assert_eq!(tex.sample(0.5, 0.5, 0.5), [0.0, 0.5, 0.5, 1.0]);
        assert_eq!(tex.sample(0.5, 0.5, 3.0), BLUE);
        assert!(tex.is_complete());
    }

    /// GL 1.5 §3.8.8: the object's LOD bias is added to λ, then λ is clamped
    /// to [MIN_LOD, MAX_LOD].
    #[test]
    fn lod_bias_and_clamp() {
        let mut tex = pyramid(MinFilter::LinearMipmapLinear, MagFilter::Nearest);
        tex.sampler.lod_bias = 1.0;
        assert_eq!(tex.sample(0.5, 0.5, 0.5), [0.0, 0.5, 0.5, 1.0]);
        assert_eq!(tex.sample(0.5, 0.5, -1.0), RED);
        tex.sampler.lod_bias = 0.0;
        tex.sampler.max_lod = 0.5;
        assert_eq!(tex.sample(0.5, 0.5, 8.0), [0.5, 0.5, 0.0, 1.0]);
        tex.sampler.max_lod = 1000.0;
        tex.sampler.min_lod = 1.25;
        assert_eq!(tex.sample(0.5, 0.5, -3.0), [0.0, 0.75, 0.25, 1.0]);
    }

    /// EXT_texture_filter_anisotropic: TEXTURE_MAX_ANISOTROPY_EXT starts at
    /// 1, values below 1 (and NaN) are GL_INVALID_VALUE and leave it
    /// unchanged, values above the maximum clamp to it. The area filter's
    /// C ABI values round-trip.
    #[test]
    fn max_anisotropy_and_area_filter_parameters() {
        let mut sp = Sampler::default();
        assert_eq!((sp.max_anisotropy, sp.area_filter), (1.0, AreaFilter::None));
        sp.set_max_anisotropy(4.5).unwrap();
        assert_eq!(sp.max_anisotropy, 4.5);
        for bad in [0.999, 0.0, -3.0, f32::NAN] {
            assert!(matches!(
                sp.set_max_anisotropy(bad),
                Err(Error::InvalidValue(_))
            ));
            assert_eq!(sp.max_anisotropy, 4.5);
        }
        sp.set_max_anisotropy(1e9).unwrap();
        assert_eq!(sp.max_anisotropy, MAX_ANISOTROPY);
        sp.max_anisotropy = f32::NAN;
        assert_eq!(sp.effective_anisotropy(), 1.0);
        sp.max_anisotropy = 0.2;
        assert_eq!(sp.effective_anisotropy(), 1.0);
        for f in [AreaFilter::None, AreaFilter::Ewa] {
            assert_eq!(AreaFilter::from_gl(f.to_gl()), Some(f));
        }
        assert_eq!(AreaFilter::from_gl(GL_EWA_PARVO), Some(AreaFilter::Ewa));
        assert_eq!(AreaFilter::from_gl(0), Some(AreaFilter::None));
        assert_eq!(AreaFilter::from_gl(0x2601), None);
        // The footprint path is needed only when something uses it.
        let mut tex = pyramid(MinFilter::LinearMipmapLinear, MagFilter::Linear);
        assert!(!tex.needs_footprint());
        tex.sampler.area_filter = AreaFilter::Ewa;
        assert!(tex.needs_footprint());
        tex.sampler.min_filter = MinFilter::Linear;
        assert!(!tex.needs_footprint());
        tex.sampler.max_anisotropy = 2.0;
        assert!(tex.needs_footprint());
    }

    /// GL 1.5 §3.8.10: completeness of the base level and of the mipmap.
    #[test]
    fn completeness() {
        let tex = Texture::new();
        assert!(!tex.is_complete());

        // Full pyramid: complete.
        let mut tex = pyramid(MinFilter::LinearMipmapLinear, MagFilter::Linear);
        assert!(tex.is_complete());

        // Base level > max level: incomplete with a mipmap filter only.
        tex.sampler.base_level = 2;
        tex.sampler.max_level = 1;
        assert!(!tex.is_complete());
        tex.sampler.min_filter = MinFilter::Linear;
        assert!(tex.is_complete());
        tex.sampler = Sampler {
            min_filter: MinFilter::LinearMipmapLinear,
            ..Sampler::default()
        };

        // Missing level 2.
        let mut missing = Texture::new();
        flat(&mut missing, 0, 4, 4, RED);
        flat(&mut missing, 1, 2, 2, GREEN);
        assert!(!missing.is_complete());
        missing.sampler.min_filter = MinFilter::Nearest;
        assert!(missing.is_complete());
        missing.sampler.min_filter = MinFilter::NearestMipmapNearest;
        missing.sampler.max_level = 1;
        assert!(missing.is_complete());

        // Wrong size at level 1.
        let mut wrong = pyramid(MinFilter::NearestMipmapNearest, MagFilter::Linear);
        flat(&mut wrong, 1, 2, 1, GREEN);
        assert!(!wrong.is_complete());

        // Non-square: 4x1, 2x1, 1x1 (sides floor at 1).
        let mut thin = Texture::new();
        thin.sampler.min_filter = MinFilter::LinearMipmapNearest;
        flat(&mut thin, 0, 4, 1, RED);
        flat(&mut thin, 1, 2, 1, GREEN);
        assert!(!thin.is_complete());
        flat(&mut thin, 2, 1, 1, BLUE);
        assert!(thin.is_complete());

        // Mismatched base format at level 2.
        let mut mixed = pyramid(MinFilter::LinearMipmapLinear, MagFilter::Linear);
        mixed
            .upload(2, BaseFormat::Luminance, 1, 1, Some(&[BLUE]))
            .unwrap();
        assert!(!mixed.is_complete());

        // An empty base level is incomplete whatever the filter.
        let mut empty = Texture::new();
        empty.sampler.min_filter = MinFilter::Nearest;
        empty.upload(0, BaseFormat::Rgba, 0, 4, None).unwrap();
        assert!(!empty.is_complete());
        empty.upload(0, BaseFormat::Rgba, 4, 0, None).unwrap();
        assert!(!empty.is_complete());
    }

    /// GL 1.5 §3.8.1: glTexImage2D level and size checks; NULL data gives
    /// storage (zeroed here).
    #[test]
    fn upload_checks() {
        let mut tex = Texture::new();
        assert!(matches!(
            tex.upload(MAX_LEVELS, BaseFormat::Rgb, 1, 1, None),
            Err(Error::InvalidValue(_))
        ));
        assert!(matches!(
            tex.upload(0, BaseFormat::Rgb, MAX_TEXTURE_SIZE + 1, 1, None),
            Err(Error::InvalidSize { .. })
        ));
        assert!(matches!(
            tex.upload(0, BaseFormat::Rgb, 1, MAX_TEXTURE_SIZE + 1, None),
            Err(Error::InvalidSize { .. })
        ));
        assert!(matches!(
            tex.upload(0, BaseFormat::Rgb, 2, 2, Some(&[[0.0; 4]; 3])),
            Err(Error::InvalidValue(_))
        ));
        assert_eq!(tex.level(0), None);
        tex.upload(3, BaseFormat::Alpha, 2, 1, None).unwrap();
        assert_eq!(tex.level(3).unwrap().texels(), &[[0; 4]; 2]);
        assert_eq!(tex.level_format(3), Some(BaseFormat::Alpha));
        assert_eq!(tex.level(2), None);
        // Respecifying replaces the level and its format.
        tex.upload(
            3,
            BaseFormat::Luminance,
            1,
            1,
            Some(&[[0.2, 0.9, 0.9, 0.0]]),
        )
        .unwrap();
        assert_eq!(tex.level(3).unwrap().texels(), &[[51, 51, 51, 255]]);
        assert_eq!(tex.level_format(3), Some(BaseFormat::Luminance));
    }

    /// GL 1.5 §3.8.2: glTexSubImage2D replaces a rectangle, converts by the
    /// level's format, and refuses rectangles outside the level and
    /// undefined levels.
    #[test]
    fn sub_image_replaces_rectangle() {
        let mut tex = Texture::new();
        tex.upload(0, BaseFormat::Rgb, 3, 2, None).unwrap();
        let px = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]];
        tex.sub_image(0, 1, 1, 2, 1, &px).unwrap();
        let z = [0, 0, 0, 0];
        assert_eq!(
            tex.level(0).unwrap().texels(),
            &[z, z, z, z, [255, 0, 0, 255], [0, 255, 0, 255]]
        );
        assert!(matches!(
            tex.sub_image(0, 2, 1, 2, 1, &px),
            Err(Error::InvalidValue(_))
        ));
        assert!(matches!(
            tex.sub_image(0, 0, 2, 1, 1, &px[..1]),
            Err(Error::InvalidValue(_))
        ));
        assert!(matches!(
            tex.sub_image(0, u32::MAX, 0, 2, 1, &px),
            Err(Error::InvalidValue(_))
        ));
        assert!(matches!(
            tex.sub_image(0, 0, 0, 1, 1, &px),
            Err(Error::InvalidValue(_))
        ));
        assert!(matches!(
            tex.sub_image(1, 0, 0, 1, 1, &px[..1]),
            Err(Error::InvalidOperation(_))
        ));
        assert!(matches!(
            tex.sub_image(MAX_LEVELS, 0, 0, 1, 1, &px[..1]),
            Err(Error::InvalidValue(_))
        ));
        // An empty rectangle at the far corner is fine.
        tex.sub_image(0, 3, 2, 0, 0, &[]).unwrap();
    }

    /// Robustness: NaN λ magnifies; hostile coordinates and incomplete
    /// textures never panic.
    #[test]
    fn hostile_inputs_do_not_panic() {
        let tex = black_white(MinFilter::LinearMipmapLinear, MagFilter::Nearest);
        assert_eq!(red_of(&tex, f32::NAN), 0.0);
        let mut nan_bounds = tex.clone();
        nan_bounds.sampler.min_lod = f32::NAN;
        nan_bounds.sampler.max_lod = f32::NAN;
        assert_eq!(red_of(&nan_bounds, f32::NAN), 0.0);
        let bad = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e30, -1e30];
        let mut incomplete = pyramid(MinFilter::LinearMipmapLinear, MagFilter::Linear);
        incomplete.sampler.base_level = 1;
        incomplete.sampler.max_level = 0;
        let mut beyond = pyramid(MinFilter::NearestMipmapLinear, MagFilter::Linear);
        beyond.sampler.base_level = 14;
        let mut holes = Texture::new();
        flat(&mut holes, 0, 8, 8, RED);
        holes.sampler.min_filter = MinFilter::LinearMipmapLinear;
        for t in [&tex, &incomplete, &beyond, &holes, &Texture::new()] {
            for &x in &bad {
                for &l in &bad {
                    for c in t.sample(x, 0.3, l).into_iter().chain(t.sample(0.3, x, 2.5)) {
                        assert!((0.0..=1.0).contains(&c));
                    }
                }
            }
        }
        assert_eq!(Texture::new().sample(0.5, 0.5, 0.0), [0.0; 4]);
    }
}
