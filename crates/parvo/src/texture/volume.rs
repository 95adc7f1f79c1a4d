//! 1D and 3D textures (GL 1.5 §3.8.1, glTexImage1D and glTexImage3D): how
//! their levels are stored in a [`Texture`], their sizes, completeness
//! (§3.8.10) and mipmap generation.
//!
//! A **1D texture** is a texture of [`Dimensions::One`] whose levels are
//! `width` x 1 images in the 2D levels: the 2D sampler reads them, with
//! the vertex stage giving every fragment t = ½ (`pipeline::vertex`), so
//! that both of GL_LINEAR's rows are row 0 with the second's weight
//! exactly 0 and GL_NEAREST's row is row 0 for every wrap mode of t; ρ
//! then has no t term, as §3.8.8 has for 1D (∂v/∂x = ∂v/∂y = 0). The
//! 2D completeness rules on `w` x 1 images are the 1D rules.
//!
//! A **3D texture** ([`Dimensions::Three`]) stores level `l` of
//! `w` x `h` x `d` texels as one `w` x `h·d` [`Image`]: slice k (r = k)
//! is rows `k·h .. (k + 1)·h`, so texel (i, j, k) is the image's texel
//! (i, k·h + j) and the image's texels in order are GL's 3D image order
//! (§3.8.1: i fastest, then j, then k). Its sampler is
//! [`super::volume_sampler::VolumeSampler`].

use super::image::store_texel;
use super::object::Dimensions;
use super::{BaseFormat, Image, Texture, MAX_LEVELS};
use crate::color::unorm8;
use crate::Error;

/// GL_MAX_3D_TEXTURE_SIZE: the largest side of a 3D texture's level 0.
pub const MAX_3D_TEXTURE_SIZE: u32 = 256;

/// The number of levels a 3D texture can hold: log2(GL_MAX_3D_TEXTURE_SIZE) + 1.
pub const MAX_3D_LEVELS: usize = MAX_3D_TEXTURE_SIZE.trailing_zeros() as usize + 1;

impl Texture {
    /// An empty 1D texture (GL_TEXTURE_1D) with the GL initial sampling
    /// state.
    pub fn new_1d() -> Texture {
        let mut tex = Texture::default();
        tex.dims = Dimensions::One;
        tex
    }

    /// An empty 3D texture (GL_TEXTURE_3D) with the GL initial sampling
    /// state.
    pub fn new_3d() -> Texture {
        let mut tex = Texture::default();
        tex.dims = Dimensions::Three;
        tex
    }

    /// The texture's dimensionality.
    #[inline]
    pub fn dimensions(&self) -> Dimensions {
        self.dims
    }

    /// Whether this is a 3D texture ([`Texture::new_3d`]).
    #[inline]
    pub fn is_3d(&self) -> bool {
        self.dims == Dimensions::Three
    }

    /// Whether this is a 1D texture ([`Texture::new_1d`]).
    #[inline]
    pub fn is_1d(&self) -> bool {
        self.dims == Dimensions::One
    }

    /// Width, height and depth of `level`, if specified (depth 1 for 1D
    /// and 2D levels; height 1 for 1D levels).
    pub fn level_size(&self, level: usize) -> Option<[u32; 3]> {
        let img = self.level(level)?;
        match self.dims {
            Dimensions::Three => {
                let [h, d] = self.volume_sides.get(level).copied().unwrap_or([0; 2]);
                Some([img.width(), h, d])
            }
            _ => Some([img.width(), img.height(), 1]),
        }
    }

    /// glTexImage3D: specifies level `level` of a 3D texture as a
    /// `width` x `height` x `depth` image of base format `format` from
    /// unpacked RGBA pixels (i fastest, then j, then k), or zero contents
    /// when `pixels` is `None`. A side of 0 gives an empty level, which
    /// makes the texture incomplete.
    ///
    /// Errors: not a 3D texture or a depth format
    /// ([`Error::InvalidOperation`]: ARB_depth_texture has no 3D depth
    /// textures); `level ≥ MAX_3D_LEVELS` or a wrong pixel count
    /// ([`Error::InvalidValue`]); a side over GL_MAX_3D_TEXTURE_SIZE
    /// ([`Error::InvalidSize`]); no memory ([`Error::OutOfMemory`]). The
    /// texture is unchanged on error.
    pub fn upload_3d(
        &mut self,
        level: usize,
        format: BaseFormat,
        size: [u32; 3],
        pixels: Option<&[[f32; 4]]>,
    ) -> Result<(), Error> {
        if !self.is_3d() || format == BaseFormat::DepthComponent {
            return Err(Error::InvalidOperation(
                "glTexImage3D needs a 3D texture of a colour format".into(),
            ));
        }
        if level >= MAX_3D_LEVELS {
            return Err(Error::InvalidValue(format!(
                "3D mip level {level} over {}",
                MAX_3D_LEVELS - 1
            )));
        }
        let [w, h, d] = size;
        if w.max(h).max(d) > MAX_3D_TEXTURE_SIZE {
            return Err(Error::InvalidSize {
                width: w.max(h).max(d) as i64,
                height: h as i64,
                max: MAX_3D_TEXTURE_SIZE,
            });
        }
        let image = match pixels {
            Some(p) => Image::from_rgba(w, h * d, format, p)?,
            None => Image::try_zeroed(w, h * d)?,
        };
        self.put_volume_level(level, format, image, [h, d]);
        Ok(())
    }

    /// Stores a 3D level: its stacked image and its height and depth.
    fn put_volume_level(&mut self, level: usize, format: BaseFormat, image: Image, hd: [u32; 2]) {
        self.put_level(level, format, image);
        if self.volume_sides.len() <= level {
            self.volume_sides.resize(level + 1, [0; 2]);
        }
        self.volume_sides[level] = hd;
    }

    /// glTexSubImage3D: replaces the box of `size` texels at `offset`
    /// (x, y, z) of level `level` with unpacked RGBA pixels (i fastest,
    /// then j, then k), converted by the level's base format.
    ///
    /// Errors: a level never specified ([`Error::InvalidOperation`]); a box
    /// reaching outside the level or a wrong pixel count
    /// ([`Error::InvalidValue`]). The level is unchanged on error.
    pub fn sub_image_3d(
        &mut self,
        level: usize,
        offset: [u32; 3],
        size: [u32; 3],
        pixels: &[[f32; 4]],
    ) -> Result<(), Error> {
        let (Some(full), Some(format)) = (self.level_size(level), self.level_format(level)) else {
            return Err(Error::InvalidOperation(format!(
                "sub-image of undefined 3D mip level {level}"
            )));
        };
        let outside = (0..3).any(|a| offset[a] as u64 + size[a] as u64 > full[a] as u64);
        if outside || !self.is_3d() {
            return Err(Error::InvalidValue(format!(
                "sub-image {size:?} at {offset:?} outside the {full:?} level"
            )));
        }
        let count = size.iter().map(|&v| v as usize).product::<usize>();
        if pixels.len() != count {
            return Err(Error::InvalidValue(format!(
                "sub-image {size:?} needs {count} pixels, {} given",
                pixels.len()
            )));
        }
        let [w, h, _] = size.map(|v| v as usize);
        if count == 0 {
            return Ok(());
        }
        let [fw, fh, _] = full.map(|v| v as usize);
        let [x, y, z] = offset.map(|v| v as usize);
        let Some(image) = self.level_mut(level) else {
            return Ok(());
        };
        let texels = image.texels_mut();
        for (n, row) in pixels.chunks_exact(w).enumerate() {
            let (j, k) = (n % h, n / h);
            let start = ((z + k) * fh + y + j) * fw + x;
            for (dst, &p) in texels[start..start + w].iter_mut().zip(row) {
                *dst = store_texel(format, p);
            }
        }
        Ok(())
    }

    /// GL 1.5 §3.8.10 for a 3D texture: the base level exists with three
    /// nonzero sides; with a mipmap min filter also base ≤ max level and
    /// every level base ..= q present, each side halved per level (floor,
    /// at least 1), of the base format.
    pub(super) fn volume_is_complete(&self) -> bool {
        let sp = &self.sampler;
        let base = sp.base_level as usize;
        let (Some(size), Some(format)) = (self.level_size(base), self.level_format(base)) else {
            return false;
        };
        if size.contains(&0) {
            return false;
        }
        if !sp.min_filter.uses_mipmaps() {
            return true;
        }
        if sp.base_level > sp.max_level {
            return false;
        }
        let q = self.max_mip_level();
        (base..=q).enumerate().all(|(k, l)| {
            let want = size.map(|v| v.checked_shr(k as u32).unwrap_or(0).max(1));
            self.level_size(l) == Some(want) && self.level_format(l) == Some(format)
        })
    }

    /// Mipmap generation of a 3D texture (GL_GENERATE_MIPMAP,
    /// glGenerateMipmap): levels base + 1 ..= q, each from the one before
    /// by a box filter over all three dimensions (each side halved, floor,
    /// at least 1; an odd side weighs each parent texel by its overlap
    /// with the child's interval), rounded to 8 bits per component.
    pub(super) fn generate_volume_mipmaps(&mut self) -> Result<(), Error> {
        let base = self.sampler.base_level as usize;
        let (Some(size), Some(format)) = (self.level_size(base), self.level_format(base)) else {
            return Err(Error::InvalidOperation(format!(
                "mipmap generation from undefined base level {base}"
            )));
        };
        if size.contains(&0) {
            return Ok(());
        }
        let q = self.max_mip_level().min(MAX_3D_LEVELS - 1);
        for level in base + 1..=q {
            let (Some(parent), Some(psize)) = (self.level(level - 1), self.level_size(level - 1))
            else {
                break;
            };
            let csize = psize.map(|v| (v / 2).max(1));
            let texels = downsample_volume(parent.texels(), psize, csize);
            let [w, h, d] = csize;
            let image = Image::from_texels(w, h * d, texels)
                .ok_or_else(|| Error::InvalidValue("3D mipmap size".into()))?;
            self.put_volume_level(level, format, image, [h, d]);
        }
        Ok(())
    }
}

/// Per child index along one axis of `n` parents and `m` children, the
/// parents it covers and their weights (their overlap with the child's
/// interval, summing to 1).
fn axis_weights(n: u32, m: u32) -> Vec<Vec<(usize, f32)>> {
    (0..m)
        .map(|c| {
            if n == m {
                return vec![(c as usize, 1.0)];
            }
            let scale = n as f64 / m as f64;
            let (lo, hi) = (c as f64 * scale, (c + 1) as f64 * scale);
            (lo.floor() as u32..(hi.ceil() as u32).min(n))
                .map(|p| {
                    let overlap = (hi.min(p as f64 + 1.0) - lo.max(p as f64)) / scale;
                    (p as usize, overlap as f32)
                })
                .filter(|&(_, w)| w > 0.0)
                .collect()
        })
        .collect()
}

/// A `psize` volume of RGBA8 texels (i fastest) resampled to `csize` by
/// area averaging: each output texel the average of the input under it,
/// each input texel weighed by its overlap (a 2x2x2 box for an exact
/// halving; a stretch where a side grows), rounded to 8 bits.
pub fn resample_volume(texels: &[[u8; 4]], psize: [u32; 3], csize: [u32; 3]) -> Vec<[u8; 4]> {
    downsample_volume(texels, psize, csize)
}

/// A `csize` box reduction of a `psize` volume's RGBA8 texels (i fastest).
fn downsample_volume(texels: &[[u8; 4]], psize: [u32; 3], csize: [u32; 3]) -> Vec<[u8; 4]> {
    let [wi, wj, wk] = [0, 1, 2].map(|a| axis_weights(psize[a], csize[a]));
    let (pw, ph) = (psize[0] as usize, psize[1] as usize);
    let mut out = Vec::with_capacity(csize.iter().map(|&v| v as usize).product());
    for k in &wk {
        for j in &wj {
            for i in &wi {
                let mut acc = [0.0f32; 4];
                for &(pk, ak) in k {
                    for &(pj, aj) in j {
                        for &(pi, ai) in i {
                            let t = texels[(pk * ph + pj) * pw + pi];
                            let w = ak * aj * ai;
                            for c in 0..4 {
                                acc[c] += w * t[c] as f32;
                            }
                        }
                    }
                }
                out.push(acc.map(|v| unorm8(v / 255.0)));
            }
        }
    }
    out
}

const _: () = assert!(MAX_3D_LEVELS <= MAX_LEVELS);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::MinFilter;

    fn grey(v: f32, n: usize) -> Vec<[f32; 4]> {
        vec![[v, v, v, 1.0]; n]
    }

    /// GL 1.5 §3.8.1: texel (i, j, k) is pixel i + w·(j + h·k) of the
    /// client image; sub-images land in the same places.
    #[test]
    fn layout_and_sub_image() {
        let mut tex = Texture::new_3d();
        let px: Vec<[f32; 4]> = (0..24).map(|n| [n as f32 / 255.0, 0.0, 0.0, 1.0]).collect();
        tex.upload_3d(0, BaseFormat::Rgba, [2, 3, 4], Some(&px))
            .unwrap();
        assert_eq!(tex.level_size(0), Some([2, 3, 4]));
        let img = tex.level(0).unwrap();
        assert_eq!(img.texel(1, 2 * 3 + 1)[0], 1 + 2 * (1 + 3 * 2));
        tex.sub_image_3d(0, [1, 1, 2], [1, 2, 2], &grey(1.0, 4))
            .unwrap();
        let img = tex.level(0).unwrap();
        for (j, k) in [(1, 2), (2, 2), (1, 3), (2, 3)] {
            assert_eq!(img.texel(1, k * 3 + j)[0], 255, "{j} {k}");
        }
        assert_eq!(img.texel(0, 2 * 3 + 1)[0], 2 * (1 + 3 * 2));
        assert!(tex
            .sub_image_3d(0, [1, 1, 3], [1, 2, 2], &grey(1.0, 4))
            .is_err());
        assert!(tex.sub_image_3d(1, [0; 3], [1; 3], &grey(1.0, 1)).is_err());
    }

    /// GL 1.5 §3.8.10: 3D mipmap completeness halves all three sides.
    #[test]
    fn completeness_halves_three_sides() {
        let mut tex = Texture::new_3d();
        tex.upload_3d(0, BaseFormat::Rgb, [4, 2, 8], None).unwrap();
        tex.sampler.min_filter = MinFilter::Linear;
        assert!(tex.is_complete());
        tex.sampler.min_filter = MinFilter::LinearMipmapLinear;
        assert!(!tex.is_complete());
        assert_eq!(tex.max_mip_level(), 3);
        for (l, s) in [(1, [2, 1, 4]), (2, [1, 1, 2])] {
            tex.upload_3d(l, BaseFormat::Rgb, s, None).unwrap();
        }
        assert!(!tex.is_complete());
        tex.upload_3d(3, BaseFormat::Rgb, [1, 1, 2], None).unwrap();
        assert!(!tex.is_complete(), "level 3 must be 1x1x1");
        tex.upload_3d(3, BaseFormat::Rgb, [1, 1, 1], None).unwrap();
        assert!(tex.is_complete());
        tex.upload_3d(0, BaseFormat::Rgb, [4, 0, 8], None).unwrap();
        assert!(!tex.is_complete());
    }

    /// Generated 3D levels average 2x2x2 parents (and every parent of a
    /// side of 1 once).
    #[test]
    fn generated_levels_are_box_averages() {
        let mut tex = Texture::new_3d();
        let px: Vec<[f32; 4]> = (0..8)
            .map(|n| [(n * 20) as f32 / 255.0, 0.0, 0.0, 1.0])
            .collect();
        tex.upload_3d(0, BaseFormat::Rgb, [2, 2, 2], Some(&px))
            .unwrap();
        tex.generate_mipmaps(false).unwrap();
        assert_eq!(tex.level_size(1), Some([1, 1, 1]));
        assert_eq!(tex.level(1).unwrap().texel(0, 0), [70, 0, 0, 255]);
        let mut flat = Texture::new_3d();
        flat.upload_3d(0, BaseFormat::Rgb, [1, 1, 4], Some(&px[..4]))
            .unwrap();
        flat.generate_mipmaps(false).unwrap();
        assert_eq!(
            flat.level(1).unwrap().texels(),
            &[[10, 0, 0, 255], [50, 0, 0, 255]]
        );
        assert_eq!(flat.level(2).unwrap().texels(), &[[30, 0, 0, 255]]);
        let mut odd = Texture::new_3d();
        odd.upload_3d(0, BaseFormat::Rgb, [5, 1, 1], Some(&px[..5]))
            .unwrap();
        odd.generate_mipmaps(false).unwrap();
        // Children cover parents [0, 2.5) and [2.5, 5): weights 0.4, 0.4,
        // 0.2 and 0.2, 0.4, 0.4 of 0, 20, 40, 60, 80.
        let want: &[[u8; 4]] = &[[16, 0, 0, 255], [64, 0, 0, 255]];
        assert_eq!(odd.level(1).unwrap().texels(), want);
    }

    /// Bad input: sides over the limit, levels past the last, depth formats.
    #[test]
    fn refuses_bad_images() {
        let mut tex = Texture::new_3d();
        let big = MAX_3D_TEXTURE_SIZE + 1;
        assert!(tex
            .upload_3d(0, BaseFormat::Rgb, [1, 1, big], None)
            .is_err());
        assert!(tex
            .upload_3d(MAX_3D_LEVELS, BaseFormat::Rgb, [1; 3], None)
            .is_err());
        assert!(tex
            .upload_3d(0, BaseFormat::DepthComponent, [1; 3], None)
            .is_err());
        assert!(Texture::new()
            .upload_3d(0, BaseFormat::Rgb, [1; 3], None)
            .is_err());
        assert!(tex
            .upload_3d(0, BaseFormat::Rgb, [2, 1, 1], Some(&grey(0.0, 1)))
            .is_err());
        assert!(tex.level(0).is_none());
    }
}
