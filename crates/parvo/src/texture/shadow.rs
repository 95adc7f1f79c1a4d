//! Sampling depth textures: the depth itself, or the texture comparison of
//! ARB_shadow with percentage-closer filtering (GL 1.5 §3.8.14).
//!
//! A draw resolves a [`ShadowSampler`] for every unit whose texture has the
//! base format GL_DEPTH_COMPONENT (and only for those: colour textures keep
//! their own paths, which this module never touches). It samples beside
//! the unit's [`ResolvedSampler`], which chooses the level or levels as for
//! any texture (λ from the quad, GL 1.5 §3.8.8–3.8.9); this module reads
//! those levels' depth planes:
//!
//! - GL_TEXTURE_COMPARE_MODE = GL_NONE: the depth D, filtered as a one-
//!   component texture (GL_NEAREST, GL_LINEAR's bilinear weights, the
//!   *_MIPMAP_LINEAR blend between levels).
//! - GL_COMPARE_R_TO_TEXTURE: r = the interpolated r/q clamped to [0, 1]
//!   (NaN as 0), compared with **each texel before filtering**: GL_NEAREST
//!   gives 0 or 1; GL_LINEAR gives the bilinear weights of the four
//!   texels' 0/1 results (percentage-closer filtering, as hardware does:
//!   the spec leaves the combination to the implementation, asking for a
//!   value proportional to the passing texels); the mipmap filters do so on
//!   each level and blend the levels' results by frac(λ).
//!
//! Then the value v, depth or comparison result, becomes a texel by
//! GL_DEPTH_TEXTURE_MODE: (v, v, v, 1), (v, v, v, v) or (0, 0, 0, v), which
//! the environment reads as a LUMINANCE, INTENSITY or ALPHA texel.
//!
//! Border texels (GL_CLAMP, GL_CLAMP_TO_BORDER) have the depth of the
//! border colour's R, clamped to [0, 1]. The area filters (anisotropy, EWA)
//! do not apply to depth textures: their λ is the plain one. Every
//! operation is plain scalar f32 arithmetic in a fixed order (no fused
//! multiply-add), so the result is the same bits on every instruction set.

use super::depth::{comparison, DepthTextureMode};
use super::sampler::{Level, LevelChoice, ResolvedSampler};
use super::{BaseFormat, Derivatives, TexelIndex, Texture, Wrap};
use crate::raster::CompareFunc;

/// A depth texture's sampling state for one draw: the comparison (if
/// GL_TEXTURE_COMPARE_MODE compares), the depth texture mode, the wrap
/// modes and the border depth. It samples through the unit's
/// [`ResolvedSampler`], which chooses the levels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShadowSampler {
    compare: Option<CompareFunc>,
    mode: DepthTextureMode,
    wrap_s: Wrap,
    wrap_t: Wrap,
    border: f32,
    /// Whether λ can change the result (else the base level is read).
    lambda: bool,
}

impl ShadowSampler {
    /// The depth sampling of `tex` when its base level is a depth image,
    /// else `None` (the texture samples as a colour texture).
    pub fn new(tex: &Texture) -> Option<ShadowSampler> {
        if tex.base_format()? != BaseFormat::DepthComponent {
            return None;
        }
        let sp = &tex.sampler;
        Some(ShadowSampler {
            compare: comparison(sp.compare_mode, sp.compare_func),
            mode: sp.depth_mode,
            wrap_s: sp.wrap_s,
            wrap_t: sp.wrap_t,
            border: clamp01(sp.border_color[0]),
            lambda: tex.needs_lambda(),
        })
    }

    /// The base format the texture environment treats the texels as
    /// (GL_DEPTH_TEXTURE_MODE's).
    #[inline]
    pub fn format(&self) -> BaseFormat {
        self.mode.format()
    }

    /// The comparison applied, `None` when GL_TEXTURE_COMPARE_MODE is
    /// GL_NONE.
    #[inline]
    pub fn compare(&self) -> Option<CompareFunc> {
        self.compare
    }

    /// Whether the result depends on r (a comparison is on).
    #[inline]
    pub fn reads_r(&self) -> bool {
        self.compare.is_some()
    }

    /// One level's value at (s, t) for reference `r` (already clamped):
    /// the filtered depth, or the filtered comparison results.
    #[inline]
    fn level_value(&self, level: &Level, s: f32, t: f32, r: f32) -> f32 {
        let image = level.image();
        let (w, h) = (image.width(), image.height());
        let Some(depth) = image.depth() else {
            // Not a depth image (a level of another format in an
            // incomplete texture): zero, never a panic.
            return 0.0;
        };
        let fetch = |i: TexelIndex, j: TexelIndex| -> f32 {
            match (i, j) {
                (Some(i), Some(j)) => depth[j as usize * w as usize + i as usize],
                _ => self.border,
            }
        };
        let value = |d: f32| -> f32 {
            match self.compare {
                None => d,
                Some(f) => f.passes(r, d) as u32 as f32,
            }
        };
        if level.is_linear() {
            let u = self.wrap_s.linear(s, w);
            let v = self.wrap_t.linear(t, h);
            let (a, b) = (u.alpha, v.alpha);
            let weights = [(1.0 - a) * (1.0 - b), a * (1.0 - b), (1.0 - a) * b, a * b];
            let taps = [
                value(fetch(u.i0, v.i0)),
                value(fetch(u.i1, v.i0)),
                value(fetch(u.i0, v.i1)),
                value(fetch(u.i1, v.i1)),
            ];
            (weights[0] * taps[0]
                + weights[1] * taps[1]
                + weights[2] * taps[2]
                + weights[3] * taps[3])
                .min(1.0)
        } else {
            value(fetch(self.wrap_s.nearest(s, w), self.wrap_t.nearest(t, h)))
        }
    }

    /// The value (depth or comparison result, before the depth texture
    /// mode) at (s, t) with reference `r` (clamped here) on the levels
    /// `choice`.
    #[inline]
    fn value(&self, choice: LevelChoice, s: f32, t: f32, r: f32) -> f32 {
        let r = clamp01(r);
        match choice {
            LevelChoice::One(level) => self.level_value(level, s, t, r),
            LevelChoice::Two {
                first,
                second,
                weight,
            } => {
                let a = self.level_value(first, s, t, r);
                let b = self.level_value(second, s, t, r);
                ((1.0 - weight) * a + weight * b).min(1.0)
            }
        }
    }

    /// The texel at (s, t) with reference coordinate `r` (r/q, clamped to
    /// [0, 1] here) at level of detail `lambda` (log2 ρ plus the unit's
    /// bias, as [`ResolvedSampler::sample`] takes it), expanded to RGBA by
    /// the depth texture mode. `rs` is the same texture's resolved sampler.
    /// The per-pixel reference of [`ShadowSampler::sample_quad`].
    pub fn sample(&self, rs: &ResolvedSampler, s: f32, t: f32, r: f32, lambda: f32) -> [f32; 4] {
        self.mode
            .expand(self.value(rs.choose_levels(lambda), s, t, r))
    }

    /// The four pixels of a 2x2 quad (pixel i at (i & 1, i >> 1)) at their
    /// (s, t) and reference r, with the quad's λ (from its differences, as
    /// for colour textures): each pixel what [`ShadowSampler::sample`]
    /// gives with that λ.
    #[inline]
    pub fn sample_quad(
        &self,
        rs: &ResolvedSampler,
        s: &[f32; 4],
        t: &[f32; 4],
        r: &[f32; 4],
    ) -> [[f32; 4]; 4] {
        let lambda = if self.lambda {
            rs.plain_lambda(&Derivatives::from_quad(s, t))
        } else {
            // The min and mag filters are one single-level filter: any λ
            // reads the base level with it.
            0.0
        };
        let choice = rs.choose_levels(lambda);
        std::array::from_fn(|i| self.mode.expand(self.value(choice, s[i], t[i], r[i])))
    }
}

/// Clamps to [0, 1], NaN to 0.
#[inline]
fn clamp01(v: f32) -> f32 {
    if v > 0.0 {
        v.min(1.0)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::{DepthPrecision, MagFilter, MinFilter, TextureCompareMode};

    /// A 2x2 depth texture (row 0: 0.25, 0.5; row 1: 0.75, 1.0), 32-bit.
    fn two_by_two() -> Texture {
        let mut tex = Texture::new();
        tex.upload_depth(
            0,
            DepthPrecision::Bits32,
            2,
            2,
            Some(&[0.25, 0.5, 0.75, 1.0]),
        )
        .unwrap();
        tex.sampler.min_filter = MinFilter::Nearest;
        tex.sampler.mag_filter = MagFilter::Nearest;
        tex
    }

    fn sample(tex: &Texture, s: f32, t: f32, r: f32) -> [f32; 4] {
        let rs = ResolvedSampler::new(tex, 0.0).unwrap();
        ShadowSampler::new(tex).unwrap().sample(&rs, s, t, r, 0.0)
    }

    /// GL 1.5 §3.8.14: without comparison a depth texture gives its depth
    /// through the depth texture mode.
    #[test]
    fn depth_without_compare() {
        let mut tex = two_by_two();
        assert_eq!(sample(&tex, 0.75, 0.25, 0.0), [0.5, 0.5, 0.5, 1.0]);
        tex.sampler.depth_mode = DepthTextureMode::Alpha;
        assert_eq!(sample(&tex, 0.25, 0.75, 0.0), [0.0, 0.0, 0.0, 0.75]);
        tex.sampler.mag_filter = MagFilter::Linear;
        tex.sampler.depth_mode = DepthTextureMode::Intensity;
        // The centre: the mean of the four depths.
        assert_eq!(sample(&tex, 0.5, 0.5, 0.0), [0.625; 4]);
        // Colour textures have no depth sampling.
        let mut rgb = Texture::new();
        rgb.upload(0, BaseFormat::Rgb, 1, 1, None).unwrap();
        assert!(ShadowSampler::new(&rgb).is_none());
    }

    /// ARB_shadow: r clamped to [0, 1] and compared per texel; NaN r is 0.
    #[test]
    fn compare_clamps_r() {
        let mut tex = two_by_two();
        tex.sampler.compare_mode = TextureCompareMode::CompareRToTexture;
        // GL_LEQUAL, texel 1.0: r = 5 clamps to 1 ≤ 1.
        assert_eq!(sample(&tex, 0.75, 0.75, 5.0)[0], 1.0);
        assert_eq!(sample(&tex, 0.25, 0.25, -3.0)[0], 1.0);
        tex.sampler.compare_func = CompareFunc::Greater;
        assert_eq!(sample(&tex, 0.25, 0.25, f32::NAN)[0], 0.0);
        assert_eq!(sample(&tex, 0.25, 0.25, 0.2500001)[0], 1.0);
    }
}
