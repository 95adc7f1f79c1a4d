//! Texture filters: GL_NEAREST, GL_LINEAR and the mipmap minification
//! filters (GL 1.5 §3.8.8, §3.8.9).
//!
//! [`sample_nearest`] and [`sample_linear`] filter one image; the choice of
//! image (mip level) and the min/mag switch are in [`super::Texture::sample`].

use super::pixel::clamp01;
use super::wrap::{with_wrap_modes, TexelIndex, WrapMode, WrapPairVisitor};
use super::{BaseFormat, Image, Sampler};

/// The minification filter (GL_TEXTURE_MIN_FILTER).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum MinFilter {
    /// GL_NEAREST.
    Nearest,
    /// GL_LINEAR.
    Linear,
    /// GL_NEAREST_MIPMAP_NEAREST.
    NearestMipmapNearest,
    /// GL_LINEAR_MIPMAP_NEAREST.
    LinearMipmapNearest,
    /// GL_NEAREST_MIPMAP_LINEAR (the GL default).
    #[default]
    NearestMipmapLinear,
    /// GL_LINEAR_MIPMAP_LINEAR.
    LinearMipmapLinear,
}

impl MinFilter {
    /// Whether this filter reads mip levels other than the base level.
    pub fn uses_mipmaps(self) -> bool {
        !matches!(self, MinFilter::Nearest | MinFilter::Linear)
    }
}

/// The magnification filter (GL_TEXTURE_MAG_FILTER).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum MagFilter {
    /// GL_NEAREST.
    Nearest,
    /// GL_LINEAR (the GL default).
    #[default]
    Linear,
}

impl MagFilter {
    /// Whether this is GL_LINEAR.
    pub fn is_linear(self) -> bool {
        self == MagFilter::Linear
    }
}

/// The border colour as a texel of base format `format` (GL 1.5 §3.8.5:
/// the border colour is converted as a texel of the internal format would
/// be), clamped to [0, 1] with NaN as 0.
#[inline]
pub fn border_texel(format: BaseFormat, border: [f32; 4]) -> [f32; 4] {
    format.expand(border.map(clamp01))
}

/// The texel at (i, j) of `image` as floats, or `border` when either index
/// is on the border.
#[inline]
fn fetch(image: &Image, border: &[f32; 4], i: TexelIndex, j: TexelIndex) -> [f32; 4] {
    match (i, j) {
        (Some(i), Some(j)) => super::simd::texel_to_f32(image.texel(i, j)),
        _ => *border,
    }
}

/// A filter of one image specialised on its wrap modes: the texel colour at
/// (s, t), with `border` the border colour as a texel.
pub type ImageFilterFn = fn(&Image, &[f32; 4], f32, f32) -> [f32; 4];

/// GL_NEAREST on one image with wrap modes `S`, `T`.
#[inline]
pub fn nearest_with<S: WrapMode, T: WrapMode>(
    image: &Image,
    border: &[f32; 4],
    s: f32,
    t: f32,
) -> [f32; 4] {
    fetch(
        image,
        border,
        S::nearest(s, image.width()),
        T::nearest(t, image.height()),
    )
}

/// GL_LINEAR on one image with wrap modes `S`, `T`.
#[inline]
pub fn linear_with<S: WrapMode, T: WrapMode>(
    image: &Image,
    border: &[f32; 4],
    s: f32,
    t: f32,
) -> [f32; 4] {
    let u = S::linear(s, image.width());
    let v = T::linear(t, image.height());
    let (a, b) = (u.alpha, v.alpha);
    let w = [(1.0 - a) * (1.0 - b), a * (1.0 - b), (1.0 - a) * b, a * b];
    if let (Some(i0), Some(i1), Some(j0), Some(j1)) = (u.i0, u.i1, v.i0, v.i1) {
        // All four taps inside the image: the vector blend.
        let texels = [
            image.texel(i0, j0),
            image.texel(i1, j0),
            image.texel(i0, j1),
            image.texel(i1, j1),
        ];
        return super::simd::blend4(&texels, &w);
    }
    let t00 = fetch(image, border, u.i0, v.i0);
    let t10 = fetch(image, border, u.i1, v.i0);
    let t01 = fetch(image, border, u.i0, v.i1);
    let t11 = fetch(image, border, u.i1, v.i1);
    std::array::from_fn(|k| {
        (w[0] * t00[k] + w[1] * t10[k] + w[2] * t01[k] + w[3] * t11[k]).min(1.0)
    })
}

/// The image filter for `linear` (else nearest) with the sampler's wrap
/// modes, resolved once (per draw, or per sample on the general path).
pub fn image_filter(linear: bool, sampler: &Sampler) -> ImageFilterFn {
    struct Pick(bool);
    impl WrapPairVisitor for Pick {
        type Output = ImageFilterFn;
        fn visit<S: WrapMode, T: WrapMode>(self) -> ImageFilterFn {
            if self.0 {
                linear_with::<S, T>
            } else {
                nearest_with::<S, T>
            }
        }
    }
    with_wrap_modes(sampler.wrap_s, sampler.wrap_t, Pick(linear))
}

/// GL_NEAREST on one image (GL 1.5 §3.8.8): the texel whose square holds
/// (s, t) after wrapping, or the border colour expanded by `format`.
#[inline]
pub fn sample_nearest(
    image: &Image,
    format: BaseFormat,
    sampler: &Sampler,
    s: f32,
    t: f32,
) -> [f32; 4] {
    let border = border_texel(format, sampler.border_color);
    image_filter(false, sampler)(image, &border, s, t)
}

/// GL_LINEAR on one image (GL 1.5 §3.8.8, equation 3.23): the weighted
/// average of the 2x2 texels nearest (s, t), border texels taking the border
/// colour expanded by `format`.
#[inline]
pub fn sample_linear(
    image: &Image,
    format: BaseFormat,
    sampler: &Sampler,
    s: f32,
    t: f32,
) -> [f32; 4] {
    let border = border_texel(format, sampler.border_color);
    image_filter(true, sampler)(image, &border, s, t)
}

/// Blends two filtered samples: `(1 − f)·a + f·b` (GL 1.5 §3.8.9, the
/// *_MIPMAP_LINEAR blend between levels).
#[inline]
pub fn lerp(a: [f32; 4], b: [f32; 4], f: f32) -> [f32; 4] {
    std::array::from_fn(|k| ((1.0 - f) * a[k] + f * b[k]).min(1.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::from_unorm8;
    use crate::texture::Wrap;

    const B: f32 = 1.0 / 255.0;

    fn sampler(wrap: Wrap, border: [f32; 4]) -> Sampler {
        Sampler {
            wrap_s: wrap,
            wrap_t: wrap,
            border_color: border,
            ..Sampler::default()
        }
    }

    /// A 2x2 image of distinct RGBA texels, stored for base format `f`.
    fn image2x2(f: BaseFormat) -> Image {
        let px = [
            [0.0, 0.2, 0.4, 0.6],
            [0.2, 0.4, 0.6, 0.8],
            [0.4, 0.6, 0.8, 1.0],
            [1.0, 0.8, 0.6, 0.4],
        ];
        Image::from_rgba(2, 2, f, &px).unwrap()
    }

    const FORMATS: [BaseFormat; 6] = [
        BaseFormat::Alpha,
        BaseFormat::Luminance,
        BaseFormat::LuminanceAlpha,
        BaseFormat::Intensity,
        BaseFormat::Rgb,
        BaseFormat::Rgba,
    ];

    fn approx(a: [f32; 4], b: [f32; 4]) -> bool {
        a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-6)
    }

    /// GL 1.5 §3.8.8 and table 3.15: nearest returns the stored texel, with
    /// the format's expansion, for every base format.
    #[test]
    fn nearest_every_format() {
        let s = sampler(Wrap::Repeat, [0.0; 4]);
        let want = |f: BaseFormat| -> [[f32; 4]; 4] {
            match f {
                BaseFormat::Alpha => [
                    [0.0, 0.0, 0.0, 153.0 * B],
                    [0.0, 0.0, 0.0, 204.0 * B],
                    [0.0, 0.0, 0.0, 1.0],
                    [0.0, 0.0, 0.0, 102.0 * B],
                ],
                BaseFormat::Luminance | BaseFormat::DepthComponent => [
                    [0.0, 0.0, 0.0, 1.0],
                    [51.0 * B, 51.0 * B, 51.0 * B, 1.0],
                    [102.0 * B, 102.0 * B, 102.0 * B, 1.0],
                    [1.0, 1.0, 1.0, 1.0],
                ],
                BaseFormat::LuminanceAlpha => [
                    [0.0, 0.0, 0.0, 153.0 * B],
                    [51.0 * B, 51.0 * B, 51.0 * B, 204.0 * B],
                    [102.0 * B, 102.0 * B, 102.0 * B, 1.0],
                    [1.0, 1.0, 1.0, 102.0 * B],
                ],
                BaseFormat::Intensity => [[0.0; 4], [51.0 * B; 4], [102.0 * B; 4], [1.0; 4]],
                BaseFormat::Rgb => [
                    [0.0, 51.0 * B, 102.0 * B, 1.0],
                    [51.0 * B, 102.0 * B, 153.0 * B, 1.0],
                    [102.0 * B, 153.0 * B, 204.0 * B, 1.0],
                    [1.0, 204.0 * B, 153.0 * B, 1.0],
                ],
                BaseFormat::Rgba => [
                    [0.0, 51.0 * B, 102.0 * B, 153.0 * B],
                    [51.0 * B, 102.0 * B, 153.0 * B, 204.0 * B],
                    [102.0 * B, 153.0 * B, 204.0 * B, 1.0],
                    [1.0, 204.0 * B, 153.0 * B, 102.0 * B],
                ],
            }
        };
        for f in FORMATS {
            let img = image2x2(f);
            let w = want(f);
            assert_eq!(sample_nearest(&img, f, &s, 0.25, 0.25), w[0], "{f:?}");
            assert_eq!(sample_nearest(&img, f, &s, 0.75, 0.25), w[1], "{f:?}");
            assert_eq!(sample_nearest(&img, f, &s, 0.25, 0.75), w[2], "{f:?}");
            assert_eq!(sample_nearest(&img, f, &s, 0.75, 0.75), w[3], "{f:?}");
        }
    }

    /// GL 1.5 §3.8.8, equation 3.23: linear at the centre of a 2x2 image is
    /// the mean of the four texels; at a texel centre it is that texel.
    #[test]
    fn linear_every_format() {
        let s = sampler(Wrap::ClampToEdge, [0.0; 4]);
        for f in FORMATS {
            let img = image2x2(f);
            let t = img.texels();
            let mean: [f32; 4] =
                std::array::from_fn(|k| t.iter().map(|p| p[k] as f32).sum::<f32>() / 4.0 * B);
            assert!(approx(sample_linear(&img, f, &s, 0.5, 0.5), mean), "{f:?}");
            let corner = sample_linear(&img, f, &s, 0.75, 0.25);
            assert_eq!(corner, t[1].map(from_unorm8), "{f:?}");
        }
        // A 3/4 : 1/4 blend along s on an RGBA image (texels 0 and 1).
        let img = image2x2(BaseFormat::Rgba);
        let got = sample_linear(&img, BaseFormat::Rgba, &s, 0.375, 0.25);
        let want = [12.75 * B, 63.75 * B, 114.75 * B, 165.75 * B];
        assert!(approx(got, want), "{got:?}");
    }

    /// GL 1.5 §3.8.5 / §3.8.8: GL_CLAMP blends the border colour into linear
    /// samples at the edge; GL_CLAMP_TO_EDGE never does; GL_CLAMP_TO_BORDER
    /// is all border outside.
    #[test]
    fn border_colour_by_wrap_mode() {
        let f = BaseFormat::Rgba;
        let img = Image::from_rgba(2, 2, f, &[[1.0, 1.0, 1.0, 1.0]; 4]).unwrap();
        let red = [1.0, 0.0, 0.0, 0.0];
        // At s = 0, t = 0.5 (between rows 0 and 1 on texel column 0): half
        // the weight is on the border column.
        let clamp = sample_linear(&img, f, &sampler(Wrap::Clamp, red), 0.0, 0.5);
        assert_eq!(clamp, [1.0, 0.5, 0.5, 0.5]);
        let edge = sample_linear(&img, f, &sampler(Wrap::ClampToEdge, red), 0.0, 0.5);
        assert_eq!(edge, [1.0; 4]);
        let border = sample_linear(&img, f, &sampler(Wrap::ClampToBorder, red), 0.0, 0.5);
        assert_eq!(border, [1.0, 0.5, 0.5, 0.5]);
        // Far outside: GL_CLAMP still blends half border, the border mode
        // is pure border, edge is pure texel.
        let clamp = sample_linear(&img, f, &sampler(Wrap::Clamp, red), -3.0, 0.5);
        assert_eq!(clamp, [1.0, 0.5, 0.5, 0.5]);
        let border = sample_linear(&img, f, &sampler(Wrap::ClampToBorder, red), -3.0, 0.5);
        assert_eq!(border, red);
        let edge = sample_linear(&img, f, &sampler(Wrap::ClampToEdge, red), -3.0, 0.5);
        assert_eq!(edge, [1.0; 4]);
        // Nearest: only GL_CLAMP_TO_BORDER reads the border.
        for (w, want) in [
            (Wrap::Clamp, [1.0; 4]),
            (Wrap::ClampToEdge, [1.0; 4]),
            (Wrap::ClampToBorder, red),
        ] {
            assert_eq!(
                sample_nearest(&img, f, &sampler(w, red), 1.2, 0.5),
                want,
                "{w:?}"
            );
        }
    }

    /// GL 1.5 §3.8.5: the border colour is taken as a texel of the base
    /// format: LUMINANCE uses R as L and A = 1, ALPHA keeps only A, etc.
    #[test]
    fn border_colour_follows_base_format() {
        let border = [0.25, 0.5, 0.75, 0.125];
        let cases = [
            (BaseFormat::Alpha, [0.0, 0.0, 0.0, 0.125]),
            (BaseFormat::Luminance, [0.25, 0.25, 0.25, 1.0]),
            (BaseFormat::LuminanceAlpha, [0.25, 0.25, 0.25, 0.125]),
            (BaseFormat::Intensity, [0.25; 4]),
            (BaseFormat::Rgb, [0.25, 0.5, 0.75, 1.0]),
            (BaseFormat::Rgba, border),
        ];
        for (f, want) in cases {
            let img = Image::from_rgba(1, 1, f, &[[1.0; 4]]).unwrap();
            let s = sampler(Wrap::ClampToBorder, border);
            assert_eq!(sample_nearest(&img, f, &s, 2.0, 0.5), want, "{f:?}");
            assert_eq!(sample_linear(&img, f, &s, 2.0, 0.5), want, "{f:?}");
        }
        // Out-of-range border components are clamped.
        assert_eq!(
            border_texel(BaseFormat::Rgba, [2.0, -1.0, f32::NAN, 0.5]),
            [1.0, 0.0, 0.0, 0.5]
        );
    }

    /// Robustness: hostile coordinates and empty images never panic and give
    /// components in [0, 1].
    #[test]
    fn hostile_coordinates() {
        let f = BaseFormat::Rgba;
        let img = image2x2(f);
        let empty = Image::filled(0, 0, [0; 4]);
        let bad = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e30, -1e30];
        for w in [
            Wrap::Repeat,
            Wrap::Clamp,
            Wrap::ClampToEdge,
            Wrap::ClampToBorder,
            Wrap::MirroredRepeat,
        ] {
            let s = sampler(w, [0.5; 4]);
            for &x in &bad {
                for im in [&img, &empty] {
                    for c in sample_nearest(im, f, &s, x, 0.3)
                        .into_iter()
                        .chain(sample_linear(im, f, &s, 0.3, x))
                    {
                        assert!((0.0..=1.0).contains(&c), "{w:?} {x}");
                    }
                }
            }
        }
    }
}
