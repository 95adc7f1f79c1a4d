//! Building mip pyramids from a base image: GLU's 2x2 box filter
//! ([`box_2x2`]), the any-size reduction of glGenerateMipmap and
//! GL_GENERATE_MIPMAP ([`downsample`], [`Texture::generate_mipmaps`]), a
//! linear-light (gamma-correct) option for sRGB content, and the storage a
//! pyramid costs ([`PyramidStorage`]).
//!
//! All filters work on the stored RGBA8 texels with exact integer weights, so
//! their results are exact to the byte and independent of float rounding.

use super::{BaseFormat, Image, Texture, MAX_LEVELS};
use crate::Error;

/// The mipmap-generation state of a texture object.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct MipmapGeneration {
    /// GL_GENERATE_MIPMAP (GL 1.4 §3.8.8): when true, every change to the
    /// base level regenerates levels base + 1 ..= q.
    pub auto: bool,
    /// parvo extension: generated levels average in linear light (the
    /// colour components are decoded from sRGB, averaged, and encoded back);
    /// used by automatic generation and by glGenerateMipmap.
    pub linear_light: bool,
}

/// The size of the next mip level: each side halved with floor, at least 1
/// (GL 1.5 §3.8.10); an empty side (0) stays empty.
#[inline]
pub fn half_size(width: u32, height: u32) -> (u32, u32) {
    let half = |n: u32| if n == 0 { 0 } else { (n / 2).max(1) };
    (half(width), half(height))
}

/// One GLU box-filter step (gluBuild2DMipmaps' halving of an image whose
/// sides are powers of two): each child texel is the rounded average of its
/// 2x2 parents, `(a + b + c + d + 2) / 4` per component; when one side is
/// already 1, the two parents along the other side are averaged as GLU does
/// it, `(a + b) / 2` (truncated). A 1x1 image is returned unchanged.
///
/// Odd sides (which GLU never halves) lose their last row or column, as in
/// GLU; use [`downsample`] for those.
pub fn box_2x2(image: &Image) -> Image {
    let (w, h) = (image.width(), image.height());
    let (cw, ch) = half_size(w, h);
    if w <= 1 && h <= 1 {
        return image.clone();
    }
    let mut texels = Vec::with_capacity(cw as usize * ch as usize);
    for j in 0..ch {
        for i in 0..cw {
            let texel = if w >= 2 && h >= 2 {
                let (x, y) = (2 * i, 2 * j);
                let q = [
                    image.texel(x, y),
                    image.texel(x + 1, y),
                    image.texel(x, y + 1),
                    image.texel(x + 1, y + 1),
                ];
                std::array::from_fn(|c| {
                    let sum: u32 = q.iter().map(|t| t[c] as u32).sum();
                    ((sum + 2) / 4) as u8
                })
            } else {
                let (a, b) = if h == 1 {
                    (image.texel(2 * i, 0), image.texel(2 * i + 1, 0))
                } else {
                    (image.texel(0, 2 * j), image.texel(0, 2 * j + 1))
                };
                std::array::from_fn(|c| ((a[c] as u32 + b[c] as u32) / 2) as u8)
            };
            texels.push(texel);
        }
    }
    Image::from_texels(cw, ch, texels).expect("child size matches its texel count")
}

/// The parents of one child texel along one axis: up to three
/// (parent index, weight) pairs. Weights are in units of 1/child-size parent
/// texels and sum to the parent size.
#[derive(Debug, Clone, Copy)]
struct Taps {
    index: [u32; 3],
    weight: [u32; 3],
    count: usize,
}

/// The box-filter taps of each child along an axis of `parent` texels
/// reduced to `child` texels: child `i` covers parents
/// `[i·parent/child, (i+1)·parent/child)`, and each parent contributes the
/// length of its overlap with that interval.
fn axis_taps(parent: u32, child: u32) -> Vec<Taps> {
    let (p, c) = (parent as u64, child as u64);
    (0..c)
        .map(|i| {
            let (lo, hi) = (i * p, (i + 1) * p);
            let mut taps = Taps {
                index: [0; 3],
                weight: [0; 3],
                count: 0,
            };
            let mut k = lo / c;
            while k * c < hi && taps.count < 3 {
                let overlap = ((k + 1) * c).min(hi) - (k * c).max(lo);
                if overlap > 0 {
                    taps.index[taps.count] = k as u32;
                    taps.weight[taps.count] = overlap as u32;
                    taps.count += 1;
                }
                k += 1;
            }
            taps
        })
        .collect()
}

/// The sRGB electro-optical transfer function (IEC 61966-2-1): an encoded
/// component in [0, 1] to linear light.
#[inline]
pub fn srgb_to_linear(c: f64) -> f64 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// The inverse of [`srgb_to_linear`]: linear light in [0, 1] to the sRGB
/// encoding.
#[inline]
pub fn linear_to_srgb(l: f64) -> f64 {
    if l <= 0.003_130_8 {
        l * 12.92
    } else {
        1.055 * l.powf(1.0 / 2.4) - 0.055
    }
}

/// One glGenerateMipmap reduction step for an image of any size (GL 3.0
/// §3.8.8, ARB_framebuffer_object): each side halves with floor, at least 1,
/// and each child texel is the box-filtered average of the parent texels its
/// footprint covers, every parent contributing with the exact fraction of it
/// that lies under the child (a box `W / floor(W/2)` parents wide: 3 → 1
/// averages three texels equally; 5 → 2 gives child 0 parents 0, 1 and half
/// of 2). Results are rounded to nearest (halves up).
///
/// With `linear_light` (a parvo extension for sRGB colour content) R, G and
/// B are decoded with the sRGB EOTF, averaged, and encoded back; alpha is
/// averaged as stored.
pub fn downsample(image: &Image, linear_light: bool) -> Image {
    let (w, h) = (image.width(), image.height());
    let (cw, ch) = half_size(w, h);
    if cw == 0 || ch == 0 {
        return Image::filled(cw, ch, [0; 4]);
    }
    let (xt, yt) = (axis_taps(w, cw), axis_taps(h, ch));
    let total = w as u64 * h as u64;
    let decode: Vec<f64> = if linear_light {
        (0..=255u8)
            .map(|v| srgb_to_linear(v as f64 / 255.0))
            .collect()
    } else {
        Vec::new()
    };
    let mut texels = Vec::with_capacity(cw as usize * ch as usize);
    for ty in &yt {
        for tx in &xt {
            let mut sum = [0u64; 4];
            let mut lin = [0f64; 3];
            for b in 0..ty.count {
                for a in 0..tx.count {
                    let wgt = ty.weight[b] as u64 * tx.weight[a] as u64;
                    let t = image.texel(tx.index[a], ty.index[b]);
                    for c in 0..4 {
                        sum[c] += wgt * t[c] as u64;
                    }
                    if linear_light {
                        for c in 0..3 {
                            lin[c] += wgt as f64 * decode[t[c] as usize];
                        }
                    }
                }
            }
            let texel: [u8; 4] = std::array::from_fn(|c| {
                if linear_light && c < 3 {
                    let l = (lin[c] / total as f64).clamp(0.0, 1.0);
                    (linear_to_srgb(l) * 255.0 + 0.5).floor().min(255.0) as u8
                } else {
                    ((sum[c] + total / 2) / total) as u8
                }
            });
            texels.push(texel);
        }
    }
    Image::from_texels(cw, ch, texels).expect("child size matches its texel count")
}

/// The depth plane of a depth image's next level (ARB_depth_texture
/// mipmaps): the same box filter as [`downsample`] (each parent weighted by
/// its overlap), in f64, then quantized again to the parent's precision
/// ([`super::depth::DepthPrecision`]). `None` for an image without a depth
/// plane.
pub fn downsample_depth(image: &Image) -> Option<Box<[f32]>> {
    let depth = image.depth()?;
    let precision = super::depth::DepthPrecision::from_bits(image.depth_bits()).unwrap_or_default();
    let (w, h) = (image.width(), image.height());
    let (cw, ch) = half_size(w, h);
    if cw == 0 || ch == 0 {
        return Some(Box::new([]));
    }
    let (xt, yt) = (axis_taps(w, cw), axis_taps(h, ch));
    // The weights sum to the parent's w · h per child.
    let total = w as f64 * h as f64;
    let mut out = Vec::with_capacity(cw as usize * ch as usize);
    for ty in &yt {
        for tx in &xt {
            let mut sum = 0.0f64;
            for b in 0..ty.count {
                for a in 0..tx.count {
                    let wgt = ty.weight[b] as f64 * tx.weight[a] as f64;
                    let d = depth[ty.index[b] as usize * w as usize + tx.index[a] as usize];
                    sum += wgt * d as f64;
                }
            }
            let mean = sum / total;
            out.push(precision.quantize(mean as f32));
        }
    }
    Some(out.into_boxed_slice())
}

/// The storage of a mip pyramid, in texels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PyramidStorage {
    /// Texels of the first (base) level.
    pub level0: u64,
    /// Texels of all levels together, the first included.
    pub total: u64,
}

impl PyramidStorage {
    /// The storage of the full pyramid of a `width` x `height` base level:
    /// every level down to 1x1, each side halving with floor (min 1).
    pub fn of_size(width: u32, height: u32) -> PyramidStorage {
        let level0 = width as u64 * height as u64;
        let (mut w, mut h, mut total) = (width, height, level0);
        while w > 1 || h > 1 {
            (w, h) = half_size(w, h);
            total += w as u64 * h as u64;
        }
        PyramidStorage { level0, total }
    }

    /// What the levels after the first cost, as a fraction of the first
    /// (0 for an empty base level).
    pub fn overhead(&self) -> f64 {
        if self.level0 == 0 {
            return 0.0;
        }
        (self.total - self.level0) as f64 / self.level0 as f64
    }
}

impl Texture {
    /// glGenerateMipmap: replaces levels base + 1 ..= q (q as in
    /// [`Texture::max_mip_level`], so limited by GL_TEXTURE_MAX_LEVEL and by
    /// the levels a texture can hold) with images derived from the base level
    /// by repeated [`downsample`], each of the base level's base format. The
    /// base level and all other levels are left unchanged (GL 3.0 §3.8.8).
    ///
    /// `linear_light` averages colour in linear light (a parvo extension, see
    /// [`downsample`]); for GL_INTENSITY the alpha then follows the averaged
    /// intensity, so that I stays one value.
    ///
    /// Errors: an undefined base level ([`Error::InvalidOperation`]). An
    /// empty base level (a side of 0) generates nothing. A cube map
    /// generates every face ([`Texture::generate_cube_mipmaps`]).
    pub fn generate_mipmaps(&mut self, linear_light: bool) -> Result<(), Error> {
        if self.is_cube() {
            return self.generate_cube_mipmaps(linear_light);
        }
        if self.is_3d() {
            return self.generate_volume_mipmaps();
        }
        let base = self.sampler.base_level as usize;
        let (Some(image), Some(format)) = (self.level(base), self.level_format(base)) else {
            return Err(Error::InvalidOperation(format!(
                "mipmap generation from undefined base level {base}"
            )));
        };
        if image.width() == 0 || image.height() == 0 {
            return Ok(());
        }
        let q = self.max_mip_level().min(MAX_LEVELS - 1);
        for level in base + 1..=q {
            let Some(parent) = self.level(level - 1) else {
                break;
            };
            let mut child = downsample(parent, linear_light);
            if let Some(depth) = downsample_depth(parent) {
                child.set_depth(parent.depth_bits(), depth)?;
            }
            if linear_light && format == BaseFormat::Intensity {
                for t in child.texels_mut() {
                    t[3] = t[0];
                }
            }
            self.set_level(level, format, child)?;
        }
        Ok(())
    }

    /// The storage of the levels sampling can use, base ..= q, as they are
    /// now (levels not specified count 0).
    pub fn pyramid_storage(&self) -> PyramidStorage {
        let base = self.sampler.base_level as usize;
        let size = |l: usize| {
            self.level(l)
                .map_or(0, |i| i.width() as u64 * i.height() as u64)
        };
        let total = (base..=self.max_mip_level().min(MAX_LEVELS - 1))
            .map(size)
            .sum();
        PyramidStorage {
            level0: size(base),
            total,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::MinFilter;

    /// An RGBA image from one value per texel, copied into all components.
    fn grey(w: u32, h: u32, v: &[u8]) -> Image {
        Image::from_texels(w, h, v.iter().map(|&x| [x, x, x, x]).collect()).unwrap()
    }

    fn reds(img: &Image) -> Vec<u8> {
        img.texels().iter().map(|t| t[0]).collect()
    }

    /// A small deterministic pseudo-random generator (xorshift).
    fn noise(seed: u32, n: usize) -> Vec<u8> {
        let mut s = seed.max(1);
        (0..n)
            .map(|_| {
                s ^= s << 13;
                s ^= s >> 17;
                s ^= s << 5;
                (s >> 24) as u8
            })
            .collect()
    }

    /// GL 1.5 §3.8.10: sides halve with floor, at least 1.
    #[test]
    fn half_size_floors_at_one() {
        assert_eq!(half_size(8, 4), (4, 2));
        assert_eq!(half_size(5, 3), (2, 1));
        assert_eq!(half_size(1, 7), (1, 3));
        assert_eq!(half_size(1, 1), (1, 1));
        assert_eq!(half_size(0, 4), (0, 2));
    }

    /// GLU 1.3 gluBuild2DMipmaps: 2x2 parents average with rounding,
    /// (a+b+c+d+2)/4, per component.
    #[test]
    fn box_2x2_rounds_the_four_parent_average() {
        // 4x2, row 0 first: [1 2 | 10 11] / [3 4 | 20 21].
        let img = Image::from_texels(
            4,
            2,
            vec![
                [1, 0, 255, 7],
                [2, 0, 255, 8],
                [10, 1, 0, 9],
                [11, 1, 0, 9],
                [3, 0, 254, 7],
                [4, 1, 254, 8],
                [20, 1, 0, 9],
                [21, 1, 1, 10],
            ],
        )
        .unwrap();
        let out = box_2x2(&img);
        assert_eq!((out.width(), out.height()), (2, 1));
        // (1+2+3+4+2)/4 = 3; (0+0+0+1+2)/4 = 0; (255+255+254+254+2)/4 = 255;
        // (7+8+7+8+2)/4 = 8. (10+11+20+21+2)/4 = 16; (1+1+1+1+2)/4 = 1;
        // (0+0+0+1+2)/4 = 0; (9+9+9+10+2)/4 = 9.
        assert_eq!(out.texels(), &[[3, 0, 255, 8], [16, 1, 0, 9]]);
        // Exactly halfway rounds up: (0+0+1+1+2)/4 = 1; (0+0+0+2+2)/4 = 1.
        assert_eq!(reds(&box_2x2(&grey(2, 2, &[0, 0, 1, 1]))), [1]);
        assert_eq!(reds(&box_2x2(&grey(2, 2, &[0, 0, 0, 1]))), [0]);
    }

    /// GLU 1.3 gluBuild2DMipmaps: a row or column of one texel averages
    /// pairs along the other side, truncated as GLU's 1-D halving does.
    #[test]
    fn box_2x2_one_dimensional_pairs() {
        assert_eq!(reds(&box_2x2(&grey(4, 1, &[0, 255, 10, 13]))), [127, 11]);
        assert_eq!(reds(&box_2x2(&grey(1, 4, &[0, 255, 10, 13]))), [127, 11]);
        assert_eq!(reds(&box_2x2(&grey(2, 1, &[3, 4]))), [3]);
        let one = grey(1, 1, &[42]);
        assert_eq!(box_2x2(&one), one);
    }

    /// GLU 1.3: a full chain 4x4 → 2x2 → 1x1 of a known image.
    #[test]
    fn box_2x2_chain_of_known_image() {
        #[rustfmt::skip]
        let img = grey(4, 4, &[
            0, 10, 20, 30,
            40, 50, 60, 70,
            80, 90, 100, 110,
            120, 130, 140, 255,
        ]);
        let l1 = box_2x2(&img);
        // (0+10+40+50+2)/4 = 25; (20+30+60+70+2)/4 = 45;
        // (80+90+120+130+2)/4 = 105; (100+110+140+255+2)/4 = 151.
        assert_eq!(reds(&l1), [25, 45, 105, 151]);
        // (25+45+105+151+2)/4 = 82.
        assert_eq!(reds(&box_2x2(&l1)), [82]);
    }

    /// GL 3.0 §3.8.8: for even sides the any-size reduction is the rounded
    /// 2x2 box average, equal to GLU's.
    #[test]
    fn downsample_even_sides_match_box() {
        for (w, h) in [(2, 2), (4, 2), (8, 8), (6, 4), (16, 2)] {
            let img = grey(w, h, &noise(w * 31 + h, (w * h) as usize));
            assert_eq!(downsample(&img, false), box_2x2(&img), "{w}x{h}");
        }
    }

    /// GL 3.0 §3.8.8: odd sides, every parent weighted by its overlap.
    #[test]
    fn downsample_odd_sides_exact_weights() {
        // 3 → 1: all three equally: (0 + 30 + 90) / 3 = 40.
        assert_eq!(reds(&downsample(&grey(3, 1, &[0, 30, 90]), false)), [40]);
        // 3x3 → 1x1: the mean of all nine, 1..=9 → 5; and 0..8·10 → 40.
        let nine: Vec<u8> = (1..=9).collect();
        assert_eq!(reds(&downsample(&grey(3, 3, &nine), false)), [5]);
        let tens: Vec<u8> = (0..9).map(|v| v * 10).collect();
        assert_eq!(reds(&downsample(&grey(3, 3, &tens), false)), [40]);
        // 5 → 2: child 0 = (2·p0 + 2·p1 + p2) / 5, child 1 = (p2 + 2·p3 + 2·p4) / 5.
        // p = 0, 50, 100, 150, 200: (0 + 100 + 100)/5 = 40; (100 + 300 + 400)/5 = 160.
        let row = [0, 50, 100, 150, 200];
        assert_eq!(reds(&downsample(&grey(5, 1, &row), false)), [40, 160]);
        // 5x2 → 2x1: rows averaged equally, columns as above.
        let two_rows = [0, 50, 100, 150, 200, 10, 60, 110, 160, 210];
        assert_eq!(reds(&downsample(&grey(5, 2, &two_rows), false)), [45, 165]);
        // 7 → 3: box 7/3 wide; child 1 = (2/3·p2 + p3 + 2/3·p4)·3/7 …
        // p = 0, 0, 70, 140, 70, 0, 0: child 1 = (2·70 + 3·140 + 2·70) / 7 = 100;
        // child 0 = (3·0 + 3·0 + 1·70) / 7 = 10; child 2 likewise 10.
        let seven = [0, 0, 70, 140, 70, 0, 0];
        assert_eq!(reds(&downsample(&grey(7, 1, &seven), false)), [10, 100, 10]);
        // 1x1 stays; 2x1 → 1x1 rounds (unlike GLU's 1-D truncation).
        assert_eq!(reds(&downsample(&grey(1, 1, &[9]), false)), [9]);
        assert_eq!(reds(&downsample(&grey(2, 1, &[3, 4]), false)), [4]);
    }

    /// GL 3.0 §3.8.8: 7x7 → 3x3, checked against the separable closed form.
    #[test]
    fn downsample_7x7_matches_closed_form() {
        let v = noise(77, 49);
        let img = grey(7, 7, &v);
        let out = downsample(&img, false);
        assert_eq!((out.width(), out.height()), (3, 3));
        // Weights of parents for each child, in sevenths·3: rows of `wt`.
        let wt = [
            [3u64, 3, 1, 0, 0, 0, 0],
            [0, 0, 2, 3, 2, 0, 0],
            [0, 0, 0, 0, 1, 3, 3],
        ];
        for cj in 0..3 {
            for ci in 0..3 {
                let mut s = 0u64;
                for y in 0..7 {
                    for x in 0..7 {
                        s += wt[cj][y] * wt[ci][x] * v[y * 7 + x] as u64;
                    }
                }
                let want = ((s + 49 / 2) / 49) as u8;
                assert_eq!(out.texel(ci as u32, cj as u32)[0], want, "({ci}, {cj})");
            }
        }
    }

    /// GL 3.0 §3.8.8: a constant image stays constant at every level, in
    /// both averaging modes, for many sizes.
    #[test]
    fn constant_images_stay_constant() {
        for (w, h) in [(1, 1), (2, 1), (3, 3), (5, 2), (7, 7), (13, 6), (1, 9)] {
            for c in [[0, 0, 0, 0], [255; 4], [17, 200, 99, 3]] {
                let mut img = Image::filled(w, h, c);
                while img.width() > 1 || img.height() > 1 {
                    for ll in [false, true] {
                        let d = downsample(&img, ll);
                        assert!(d.texels().iter().all(|&t| t == c), "{w}x{h} {c:?} {ll}");
                    }
                    img = downsample(&img, false);
                }
            }
        }
    }

    /// GL 3.0 §3.8.8: the weights of each child sum to one, so an image's
    /// mean is kept within rounding (each child is off by at most ½).
    #[test]
    fn weights_sum_to_one_mean_preserved() {
        for (w, h) in [(3, 3), (5, 2), (7, 7), (9, 5), (31, 17), (64, 3)] {
            let total_x: Vec<u32> = axis_taps(w, half_size(w, h).0)
                .iter()
                .map(|t| t.weight[..t.count].iter().sum())
                .collect();
            assert!(total_x.iter().all(|&s| s == w), "{w}: {total_x:?}");
            let v = noise(w * 7 + h, (w * h) as usize);
            let img = grey(w, h, &v);
            let out = downsample(&img, false);
            let mean_in = v.iter().map(|&x| x as f64).sum::<f64>() / v.len() as f64;
            let r = reds(&out);
            let mean_out = r.iter().map(|&x| x as f64).sum::<f64>() / r.len() as f64;
            assert!(
                (mean_in - mean_out).abs() <= 0.5,
                "{w}x{h}: {mean_in} vs {mean_out}"
            );
        }
    }

    /// parvo extension: averaging black and white in linear light gives
    /// sRGB 188 (linear ½), gamma-space averaging 128; alpha stays linear.
    #[test]
    fn linear_light_black_white() {
        let img = Image::from_texels(2, 1, vec![[0, 0, 0, 0], [255, 255, 255, 255]]).unwrap();
        assert_eq!(downsample(&img, true).texels(), &[[188, 188, 188, 128]]);
        assert_eq!(downsample(&img, false).texels(), &[[128, 128, 128, 128]]);
        // The transfer functions invert each other on every byte.
        for v in 0..=255u8 {
            let back = linear_to_srgb(srgb_to_linear(v as f64 / 255.0)) * 255.0;
            assert_eq!((back + 0.5).floor() as u8, v);
        }
    }

    /// The pyramid costs at most a third more than level 0 for square
    /// images; for w x h with w > h the 1-texel-high tail adds at most
    /// w / h texels more.
    #[test]
    fn pyramid_storage_one_third_bound() {
        for n in 1..=300u32 {
            let s = PyramidStorage::of_size(n, n);
            assert!(3 * (s.total - s.level0) <= s.level0, "{n}: {s:?}");
        }
        for k in 0..=14 {
            let n = 1u32 << k;
            let s = PyramidStorage::of_size(n, n);
            assert!(s.overhead() <= 1.0 / 3.0, "{n}");
            assert_eq!(3 * s.total, 4 * s.level0 - 1, "{n}: sum of 4^-k");
        }
        for w in 1..=64u32 {
            for h in 1..=64u32 {
                let s = PyramidStorage::of_size(w, h);
                let ratio = (w.max(h) / w.min(h)) as u64;
                assert!(
                    3 * (s.total - s.level0) <= s.level0 + 3 * ratio,
                    "{w}x{h}: {s:?}"
                );
            }
        }
        assert_eq!(PyramidStorage::of_size(4, 2).total, 8 + 2 + 1);
        assert_eq!(PyramidStorage::of_size(0, 0).overhead(), 0.0);
    }

    /// GL 3.0 §3.8.8: glGenerateMipmap fills base + 1 ..= q with the base
    /// format, leaves the base level alone, honours base and max level.
    #[test]
    fn generate_mipmaps_fills_levels_to_q() {
        let mut tex = Texture::new();
        let base = grey(5, 3, &noise(5, 15));
        tex.set_level(0, BaseFormat::Rgba, base.clone()).unwrap();
        tex.generate_mipmaps(false).unwrap();
        assert_eq!(tex.level(0), Some(&base));
        let l1 = tex.level(1).unwrap();
        assert_eq!((l1.width(), l1.height()), (2, 1));
        assert_eq!(l1, &downsample(&base, false));
        let l2 = tex.level(2).unwrap();
        assert_eq!((l2.width(), l2.height()), (1, 1));
        assert_eq!(l2, &downsample(l1, false));
        assert_eq!(tex.level(3), None);
        tex.sampler.min_filter = MinFilter::LinearMipmapLinear;
        assert!(tex.is_complete());
        assert_eq!(
            tex.pyramid_storage(),
            PyramidStorage {
                level0: 15,
                total: 18
            }
        );

        // Base level 1 and max level 2: only level 2 is (re)generated.
        let mut tex = Texture::new();
        tex.set_level(
            1,
            BaseFormat::Luminance,
            Image::filled(8, 8, [9, 9, 9, 255]),
        )
        .unwrap();
        tex.sampler.base_level = 1;
        tex.sampler.max_level = 2;
        tex.generate_mipmaps(false).unwrap();
        assert_eq!(tex.level(0), None);
        assert_eq!(tex.level(2), Some(&Image::filled(4, 4, [9, 9, 9, 255])));
        assert_eq!(tex.level_format(2), Some(BaseFormat::Luminance));
        assert_eq!(tex.level(3), None);
    }

    /// GL 3.0 §3.8.8 errors: no base level is refused; an empty one makes
    /// nothing; a huge base level index never panics.
    #[test]
    fn generate_mipmaps_bad_input() {
        let mut tex = Texture::new();
        assert!(matches!(
            tex.generate_mipmaps(false),
            Err(Error::InvalidOperation(_))
        ));
        tex.upload(0, BaseFormat::Rgb, 0, 4, None).unwrap();
        tex.generate_mipmaps(true).unwrap();
        assert_eq!(tex.level(1), None);
        tex.sampler.base_level = u32::MAX;
        assert!(tex.generate_mipmaps(false).is_err());
        // A base level at the last index has nothing after it.
        let mut last = Texture::new();
        last.set_level(
            MAX_LEVELS - 1,
            BaseFormat::Rgb,
            Image::filled(64, 1, [1; 4]),
        )
        .unwrap();
        last.sampler.base_level = (MAX_LEVELS - 1) as u32;
        last.generate_mipmaps(false).unwrap();
        assert_eq!(last.level(MAX_LEVELS), None);
    }

    /// parvo extension: linear-light generation keeps GL_INTENSITY's
    /// I = R = G = B = A.
    #[test]
    fn generate_mipmaps_linear_light_intensity() {
        let mut tex = Texture::new();
        let img = grey(2, 1, &[0, 255]);
        tex.set_level(0, BaseFormat::Intensity, img).unwrap();
        tex.generate_mipmaps(true).unwrap();
        assert_eq!(tex.level(1).unwrap().texels(), &[[188; 4]]);
    }
}
