//! A 3D texture's sampling for one draw (GL 1.5 §3.8.8–3.8.9 in three
//! dimensions): resolved once when the draw starts, then per 2x2 quad the
//! level of detail from the derivatives of (s, t, r), the level choice, and
//! GL_NEAREST or GL_LINEAR (eight texels, trilinear in the volume) on the
//! chosen levels with the wrap modes of s, t and r.
//!
//! λ is the 2D path's computation with the r terms added (equations
//! 3.17–3.18): u = s·w, v = t·h, w = r·d over the base level,
//! ρ = max(|(∂u/∂x, ∂v/∂x, ∂w/∂x)|, |(∂u/∂y, ∂v/∂y, ∂w/∂y)|), one square
//! root of the larger square and [`super::lod::log2`]; the quad's
//! derivatives are the differences along its bottom row and left column
//! ([`super::Derivatives::from_quad`]'s). The level choice is the 2D
//! sampler's rule for rule (λ' = clamp(λ + bias), the switch point c,
//! ⌈λ + ½⌉ − 1 and ⌊λ⌋ with frac(λ)), checked against it in the tests.
//! Scalar code in a fixed order: the same bits on every instruction set.

use super::filter::{border_texel, lerp};
use super::lod::log2;
use super::simd::texel_to_f32;
use super::volume::MAX_3D_LEVELS;
use super::{BaseFormat, Image, MagFilter, MinFilter, TexelIndex, Texture, Wrap};

/// One level of a 3D texture: its stacked image and its three sides.
#[derive(Debug, Clone, Copy)]
struct VolumeLevel<'a> {
    image: &'a Image,
    size: [u32; 3],
}

/// How the min filter uses the levels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum MinLevels {
    /// GL_NEAREST, GL_LINEAR: the base level.
    Base,
    /// *_MIPMAP_NEAREST: one level.
    Nearest,
    /// *_MIPMAP_LINEAR: two levels, blended.
    Linear,
}

/// A 3D texture's sampling for a draw on one unit (see the module page).
#[derive(Debug, Clone)]
pub struct VolumeSampler<'a> {
    format: BaseFormat,
    border: [f32; 4],
    wraps: [Wrap; 3],
    mag_linear: bool,
    min_linear: bool,
    min: MinLevels,
    /// Levels base ..= q (entries past `last` unused).
    levels: [VolumeLevel<'a>; MAX_3D_LEVELS],
    /// q − base.
    last: usize,
    c: f32,
    lod_bias: f32,
    min_lod: f32,
    max_lod: f32,
    unit_bias: f32,
    base_size: [f32; 3],
}

impl<'a> VolumeSampler<'a> {
    /// Resolves the sampling of 3D texture `tex` for a draw on a unit
    /// whose LOD bias, clamped with the texture's, is `unit_bias`. `None`
    /// unless `tex` is a 3D texture with a base level.
    pub fn new(tex: &'a Texture, unit_bias: f32) -> Option<VolumeSampler<'a>> {
        if !tex.is_3d() {
            return None;
        }
        let sp = &tex.sampler;
        let base = sp.base_level as usize;
        let level = |l: usize| {
            Some(VolumeLevel {
                image: tex.level(l)?,
                size: tex.level_size(l)?,
            })
        };
        let first = level(base)?;
        let format = tex.level_format(base)?;
        let min = match sp.min_filter {
            MinFilter::Nearest | MinFilter::Linear => MinLevels::Base,
            MinFilter::NearestMipmapNearest | MinFilter::LinearMipmapNearest => MinLevels::Nearest,
            MinFilter::NearestMipmapLinear | MinFilter::LinearMipmapLinear => MinLevels::Linear,
        };
        let last = match min {
            MinLevels::Base => 0,
            _ => (tex.max_mip_level() - base).min(MAX_3D_LEVELS - 1),
        };
        let mut levels = [first; MAX_3D_LEVELS];
        for (k, l) in levels.iter_mut().enumerate().take(last + 1).skip(1) {
            *l = level(base + k).unwrap_or(first);
        }
        let c = match (sp.mag_filter, sp.min_filter) {
            (
                MagFilter::Linear,
                MinFilter::NearestMipmapNearest | MinFilter::NearestMipmapLinear,
            ) => 0.5,
            _ => 0.0,
        };
        Some(VolumeSampler {
            format,
            border: border_texel(format, sp.border_color),
            wraps: [sp.wrap_s, sp.wrap_t, sp.wrap_r],
            mag_linear: sp.mag_filter.is_linear(),
            min_linear: matches!(
                sp.min_filter,
                MinFilter::Linear | MinFilter::LinearMipmapNearest | MinFilter::LinearMipmapLinear
            ),
            min,
            levels,
            last,
            c,
            lod_bias: sp.lod_bias,
            min_lod: sp.min_lod,
            max_lod: sp.max_lod,
            unit_bias,
            base_size: first.size.map(|v| v as f32),
        })
    }

    /// The base format of the base level, which the environment uses.
    #[inline]
    pub fn format(&self) -> BaseFormat {
        self.format
    }

    /// λ of a quad whose four pixels (pixel i at (i & 1, i >> 1)) have
    /// coordinates `s`, `t`, `r`, plus the unit's bias.
    #[inline]
    pub fn quad_lambda(&self, s: &[f32; 4], t: &[f32; 4], r: &[f32; 4]) -> f32 {
        let dx = [s[1] - s[0], t[1] - t[0], r[1] - r[0]];
        let dy = [s[2] - s[0], t[2] - t[0], r[2] - r[0]];
        lambda_3d(dx, dy, self.base_size) + self.unit_bias
    }

    /// The four pixels of a 2x2 quad at their (s, t, r) after the
    /// projective divide, filtered with the quad's λ.
    pub fn sample_quad(&self, s: &[f32; 4], t: &[f32; 4], r: &[f32; 4]) -> [[f32; 4]; 4] {
        let lambda = self.quad_lambda(s, t, r);
        std::array::from_fn(|i| self.sample(s[i], t[i], r[i], lambda))
    }

    /// The texel at (s, t, r) with level of detail `lambda` (log2 ρ plus
    /// the unit's bias): the mag filter on the base level when λ' ≤ c (or
    /// NaN), else the min filter's level or levels (GL 1.5 §3.8.9).
    pub fn sample(&self, s: f32, t: f32, r: f32, lambda: f32) -> [f32; 4] {
        let (first, second, weight) = self.choose(lambda);
        let Some(k1) = first else {
            return self.filter(&self.levels[0], self.mag_linear, s, t, r);
        };
        let a = self.filter(&self.levels[k1], self.min_linear, s, t, r);
        if weight == 0.0 {
            return a;
        }
        let b = self.filter(&self.levels[second], self.min_linear, s, t, r);
        lerp(a, b, weight)
    }

    /// The levels a lookup at `lambda` reads: the first (`None`: the base
    /// level with the mag filter; `Some(k)`: level base + k with the min
    /// filter), the second, and the second's weight (0: the first alone).
    pub fn choose(&self, lambda: f32) -> (Option<usize>, usize, f32) {
        let lambda = (lambda + self.lod_bias).max(self.min_lod).min(self.max_lod);
        if lambda <= self.c || lambda.is_nan() {
            return (None, 0, 0.0);
        }
        match self.min {
            MinLevels::Base => (Some(0), 0, 0.0),
            MinLevels::Nearest => {
                let k = if lambda <= 0.5 {
                    0
                } else if lambda + 0.5 > self.last as f32 {
                    self.last
                } else {
                    ((lambda + 0.5).ceil() - 1.0) as usize
                };
                (Some(k), 0, 0.0)
            }
            MinLevels::Linear => {
                if lambda >= self.last as f32 {
                    return (Some(self.last), self.last, 0.0);
                }
                let k = lambda.floor();
                (Some(k as usize), k as usize + 1, lambda - k)
            }
        }
    }

    /// GL_NEAREST (`linear` false) or GL_LINEAR on one level.
    fn filter(&self, level: &VolumeLevel, linear: bool, s: f32, t: f32, r: f32) -> [f32; 4] {
        let [w, h, d] = level.size;
        let [ws, wt, wr] = self.wraps;
        if !linear {
            let i = ws.nearest(s, w);
            let j = wt.nearest(t, h);
            let k = wr.nearest(r, d);
            return self.fetch(level, i, j, k);
        }
        let (u, v, x) = (ws.linear(s, w), wt.linear(t, h), wr.linear(r, d));
        let (a, b, g) = (u.alpha, v.alpha, x.alpha);
        let mut acc = [0.0f32; 4];
        for (k, wk) in [(x.i0, 1.0 - g), (x.i1, g)] {
            for (j, wj) in [(v.i0, 1.0 - b), (v.i1, b)] {
                for (i, wi) in [(u.i0, 1.0 - a), (u.i1, a)] {
                    let texel = self.fetch(level, i, j, k);
                    let weight = wi * wj * wk;
                    for c in 0..4 {
                        acc[c] += weight * texel[c];
                    }
                }
            }
        }
        acc.map(|v| v.min(1.0))
    }

    /// Texel (i, j, k) of `level` as floats, or the border texel when an
    /// index is on the border.
    #[inline]
    fn fetch(&self, level: &VolumeLevel, i: TexelIndex, j: TexelIndex, k: TexelIndex) -> [f32; 4] {
        match (i, j, k) {
            (Some(i), Some(j), Some(k)) => {
                texel_to_f32(level.image.texel(i, k * level.size[1] + j))
            }
            _ => self.border,
        }
    }
}

/// λ = log2 ρ for 3D (GL 1.5 equations 3.17–3.18 with the r terms): `dx`
/// and `dy` are (∂s, ∂t, ∂r) along x and y, `size` the base level's
/// (w, h, d). As [`super::lod::lambda`]: the larger squared length, one
/// square root, parvo's log2.
#[inline]
pub fn lambda_3d(dx: [f32; 3], dy: [f32; 3], size: [f32; 3]) -> f32 {
    let sq = |d: [f32; 3]| {
        let [u, v, w] = [d[0] * size[0], d[1] * size[1], d[2] * size[2]];
        u * u + v * v + w * w
    };
    log2(sq(dx).max(sq(dy)).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::ResolvedSampler;

    /// An `n`³ volume whose texel (i, j, k) has R = i, G = j, B = k (as
    /// bytes) and A = 255.
    fn ramp(n: u32) -> Texture {
        let mut tex = Texture::new_3d();
        let px: Vec<[f32; 4]> = (0..n * n * n)
            .map(|x| {
                let (i, j, k) = (x % n, x / n % n, x / (n * n));
                [i as f32 / 255.0, j as f32 / 255.0, k as f32 / 255.0, 1.0]
            })
            .collect();
        tex.upload_3d(0, BaseFormat::Rgba, [n, n, n], Some(&px))
            .unwrap();
        tex
    }

    /// GL 1.5 §3.8.8, GL_LINEAR in 3D: τ = Σ (1−α|α)(1−β|β)(1−γ|γ)·τ_ijk
    /// over the eight texels around (u − ½, v − ½, w − ½); on a linear
    /// ramp, the interpolated index itself.
    #[test]
    fn trilinear_is_the_closed_form() {
        let mut tex = ramp(4);
        tex.sampler.min_filter = MinFilter::Linear;
        tex.sampler.mag_filter = MagFilter::Linear;
        let vs = VolumeSampler::new(&tex, 0.0).unwrap();
        for &(s, t, r) in &[(0.3, 0.55, 0.7), (0.5, 0.5, 0.5), (0.2, 0.8, 0.4)] {
            let got = vs.sample(s, t, r, -1.0);
            for (c, x) in [s, t, r].iter().enumerate() {
                let want = (x * 4.0 - 0.5) / 255.0;
                assert!((got[c] - want).abs() < 1e-6, "{c}: {} {want}", got[c]);
            }
        }
        // Nearest: the texel holding the point.
        tex.sampler.mag_filter = MagFilter::Nearest;
        let vs = VolumeSampler::new(&tex, 0.0).unwrap();
        let got = vs.sample(0.3, 0.55, 0.99, -1.0);
        assert_eq!(got, texel_to_f32([1, 2, 3, 255]));
    }

    /// GL 1.5 §3.8.7 for r: GL_REPEAT wraps the eighth texel to slice 0,
    /// GL_CLAMP_TO_BORDER gives it the border colour, GL_CLAMP_TO_EDGE
    /// the last slice.
    #[test]
    fn wrap_r_at_the_far_face() {
        let mut tex = ramp(4);
        tex.sampler.mag_filter = MagFilter::Linear;
        tex.sampler.border_color = [0.0, 0.0, 1.0, 1.0];
        // r = 1: w − ½ = 3.5, texels k = 3 and 4 with γ = ½.
        let at = |tex: &Texture| {
            VolumeSampler::new(tex, 0.0)
                .unwrap()
                .sample(0.5, 0.5, 1.0, -1.0)[2]
        };
        tex.sampler.wrap_r = Wrap::Repeat;
        assert!((at(&tex) - 1.5 / 255.0).abs() < 1e-6);
        tex.sampler.wrap_r = Wrap::ClampToEdge;
        assert!((at(&tex) - 3.0 / 255.0).abs() < 1e-6);
        tex.sampler.wrap_r = Wrap::ClampToBorder;
        assert!((at(&tex) - (1.5 / 255.0 + 0.5)).abs() < 1e-6);
    }

    /// λ with the r terms: ρ = max of the lengths of (∂u, ∂v, ∂w) along x
    /// and y, exactly, and the 2D λ when r does not change.
    #[test]
    fn lambda_has_r_derivatives() {
        let size = [64.0, 32.0, 16.0];
        // Along x: (1/64, 0, 0) → 1 texel; along y: (0, 0, 8/16) → 8.
        let l = lambda_3d([1.0 / 64.0, 0.0, 0.0], [0.0, 0.0, 0.5], size);
        assert_eq!(l, 3.0);
        let l = lambda_3d([3.0 / 64.0, 0.0, 4.0 / 16.0], [0.0; 3], size);
        assert_eq!(l, 5f32.log2());
        let d = crate::texture::Derivatives {
            ds_dx: 0.013,
            dt_dx: -0.04,
            ds_dy: 0.2,
            dt_dy: 0.07,
        };
        let l2 = crate::texture::lod::lambda(&d, 64.0, 32.0);
        let l3 = lambda_3d([0.013, -0.04, 0.0], [0.2, 0.07, 0.0], size);
        assert_eq!(l2.to_bits(), l3.to_bits());
    }

    /// The level choice is the 2D sampler's for every filter and λ.
    #[test]
    fn level_choice_matches_the_2d_sampler() {
        let mut vol = Texture::new_3d();
        let mut flat = Texture::new();
        for l in 0..=5u32 {
            let n = 32 >> l;
            vol.upload_3d(l as usize, BaseFormat::Rgb, [n, n, n], None)
                .unwrap();
            flat.upload(l as usize, BaseFormat::Rgb, n, n, None)
                .unwrap();
        }
        for min in [
            MinFilter::Nearest,
            MinFilter::NearestMipmapNearest,
            MinFilter::LinearMipmapNearest,
            MinFilter::NearestMipmapLinear,
            MinFilter::LinearMipmapLinear,
        ] {
            for mag in [MagFilter::Nearest, MagFilter::Linear] {
                for (bias, max_level) in [(0.0, 1000), (0.7, 3)] {
                    for tex in [&mut vol, &mut flat] {
                        tex.sampler.min_filter = min;
                        tex.sampler.mag_filter = mag;
                        tex.sampler.lod_bias = bias;
                        tex.sampler.max_level = max_level;
                    }
                    let vs = VolumeSampler::new(&vol, 0.0).unwrap();
                    let rs = ResolvedSampler::new(&flat, 0.0).unwrap();
                    for n in -40..=160 {
                        let l = n as f32 * 0.05;
                        let want = rs.choose_level_numbers(l);
                        assert_eq!(vs.choose(l), want, "{min:?} {mag:?} {l}");
                    }
                    assert_eq!(vs.choose(f32::NAN), rs.choose_level_numbers(f32::NAN));
                }
            }
        }
    }
}
