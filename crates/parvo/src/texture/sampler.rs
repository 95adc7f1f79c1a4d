//! A texture's sampling state resolved once per draw: [`ResolvedSampler`].
//!
//! Everything a lookup needs that the draw fixes — the base image and
//! format, the border texel, the image filters specialised on the wrap
//! modes, the levels from the base to q (GL 1.5 §3.8.9), the min/mag switch
//! point c, the LOD bias and clamps, and which kind of filter applies — is
//! decided here when the draw starts, so the per-quad and per-pixel work
//! is only the arithmetic of the lookup itself.

use super::filter::{border_texel, image_filter, lerp, ImageFilterFn};
use super::lanes::{LaneSampler, Rgba16Lanes, Rgba16Out, Rgba8Lanes, LANES, WIDE};
use super::quad::QuadSampler;
use super::{aniso, ewa, lod, AreaFilter, BaseFormat, Derivatives, Image, MagFilter, MinFilter};
use super::{Texture, Wrap, MAX_LEVELS};
use crate::cpu::Isa;

/// One mip level as a lookup reads it: its image, the filter (GL_NEAREST
/// or GL_LINEAR, specialised on the wrap modes) and, where the wrap modes
/// and the image allow, the whole-quad SSE2 sampler and the eight-lane
/// AVX2 sampler for the same filter.
#[derive(Debug, Clone, Copy)]
pub struct Level<'a> {
    image: &'a Image,
    linear: bool,
    filter: ImageFilterFn,
    quad: Option<QuadSampler<'a>>,
    lanes: Option<LaneSampler<'a>>,
}

impl<'a> Level<'a> {
    fn new(
        image: &'a Image,
        linear: bool,
        tex: &Texture,
        filters: [ImageFilterFn; 2],
        isa: Isa,
    ) -> Self {
        Level {
            image,
            linear,
            filter: filters[linear as usize],
            quad: QuadSampler::new(image, &tex.sampler, linear),
            lanes: LaneSampler::new(image, &tex.sampler, linear, isa),
        }
    }

    /// The image of this level.
    pub fn image(&self) -> &'a Image {
        self.image
    }

    /// Whether this level is filtered with GL_LINEAR (else GL_NEAREST).
    pub fn is_linear(&self) -> bool {
        self.linear
    }

    /// The filtered texel at (s, t), `border` the border texel.
    #[inline]
    fn pixel(&self, border: &[f32; 4], s: f32, t: f32) -> [f32; 4] {
        (self.filter)(self.image, border, s, t)
    }

    /// The filtered texels at a quad's four (s, t): in SSE2 lanes where
    /// that applies, else pixel by pixel (the same bits either way).
    #[inline]
    fn quad(&self, border: &[f32; 4], s: &[f32; 4], t: &[f32; 4]) -> [[f32; 4]; 4] {
        match &self.quad {
            Some(q) => q.sample(s, t),
            None => std::array::from_fn(|i| self.pixel(border, s[i], t[i])),
        }
    }
}

/// The level or levels one lookup reads ([`ResolvedSampler::choose_levels`]).
#[derive(Debug, Clone, Copy)]
pub enum LevelChoice<'r> {
    /// One level.
    One(&'r Level<'r>),
    /// Two adjacent levels, blended `(1 − weight)·first + weight·second`
    /// (the *_MIPMAP_LINEAR filters, `weight` > 0).
    Two {
        /// The finer level.
        first: &'r Level<'r>,
        /// The coarser level.
        second: &'r Level<'r>,
        /// frac(λ).
        weight: f32,
    },
}

/// How a resolved sampler looks texels up, decided per draw.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FilterKind {
    /// λ cannot matter and neither wrap mode reaches the border: the base
    /// level, all four pixels of a quad at once in SSE2 lanes.
    Quad,
    /// λ cannot matter (the min and mag filters are the same single-level
    /// filter): the base level through a filter specialised on the wrap
    /// modes.
    SingleLevel,
    /// λ per quad selects the level or levels (the GL filters).
    Lambda,
    /// The whole footprint per pixel: anisotropic or EWA filtering.
    Footprint,
}

/// The levels each of `Q` quads reads ([`ResolvedSampler::pick_levels`]):
/// per quad the first level (an offset from the base level, or the
/// magnification level), the second of a two-level blend (or none) and
/// the blend weight.
#[derive(Debug, Clone, Copy)]
pub struct LevelPicks<const Q: usize> {
    first: [i32; Q],
    second: [i32; Q],
    weight: [f32; Q],
    /// Anisotropic probes per quad: 1 for the plain λ path, N > 1 for N
    /// probes along `axis` at the probes' λ, 0 for a quad the lanes do not
    /// take (non-finite input: it goes the per-quad way).
    probes: [u32; Q],
    /// (∂s, ∂t) along the probes' axis, per quad.
    axis: [[f32; 2]; Q],
}

/// [`LevelPicks`]' number for the base level with the mag filter.
const MAG_LEVEL: i32 = -2;

/// [`LevelPicks`]' number for no second level.
const NO_LEVEL: i32 = -1;

/// The level choice a group of `Q` quads shares (see
/// [`ResolvedSampler::sample_lanes_wide`]).
#[derive(Clone, Copy)]
enum Shared<'r, const Q: usize> {
    /// One level for all.
    One(&'r Level<'r>),
    /// Two levels for all, each quad with its weight.
    Two(&'r Level<'r>, &'r Level<'r>, [f32; Q]),
}

/// How the min filter uses the levels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum MinLevels {
    /// GL_NEAREST or GL_LINEAR: the base level only.
    Base,
    /// *_MIPMAP_NEAREST: the nearest level.
    Nearest,
    /// *_MIPMAP_LINEAR: the two levels around λ.
    Linear,
}

/// A texture's sampling for one draw on one texture unit, resolved from the
/// texture object and the unit's LOD bias when the draw starts: the one
/// place where the draw's decisions live (base image and format, border
/// texel, wrap-specialised filters, the levels from the base to q with the
/// SSE2 quad sampler where it applies, the min/mag switch point c, the LOD
/// bias and clamps, the base size, and the [`FilterKind`]). Its lookups
/// return exactly what [`Texture::sample`] and
/// [`Texture::sample_footprint`] define, bit for bit.
#[derive(Debug, Clone)]
pub struct ResolvedSampler<'a> {
    tex: &'a Texture,
    format: BaseFormat,
    border: [f32; 4],
    /// The GL_NEAREST and GL_LINEAR image filters, indexed by `linear`.
    filters: [ImageFilterFn; 2],
    /// The base level with the mag filter.
    mag: Level<'a>,
    /// Levels base, base + 1, …, q with the min filter (entries past
    /// `last` unused); a missing level is the base image.
    levels: [Level<'a>; MAX_LEVELS],
    /// q − base.
    last: usize,
    min: MinLevels,
    /// The min/mag switch point c (GL 1.5 §3.8.9).
    c: f32,
    lod_bias: f32,
    min_lod: f32,
    max_lod: f32,
    /// The unit's LOD bias, clamped with the object's (equation 3.16).
    unit_bias: f32,
    base_size: [f32; 2],
    /// The effective degree of anisotropy.
    max_anisotropy: f32,
    area: Area,
    kind: FilterKind,
    /// The draw's instruction set (for the λ kernel).
    isa: Isa,
}

/// Which area filter [`ResolvedSampler::sample_footprint`] applies to
/// finite inputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Area {
    /// None: the plain λ path.
    None,
    /// EXT_texture_filter_anisotropic.
    Anisotropic,
    /// parvo's EWA.
    Ewa,
}

impl<'a> ResolvedSampler<'a> {
    /// Resolves `tex`'s sampling for a draw on a unit whose LOD bias,
    /// clamped with the texture's ([`lod::clamped_unit_bias`]), is
    /// `unit_bias`. `None` when the texture has no base level (a unit that
    /// then samples transparent black, or is not enabled at all).
    pub fn new(tex: &'a Texture, unit_bias: f32) -> Option<ResolvedSampler<'a>> {
        ResolvedSampler::with_isa(tex, unit_bias, Isa::Baseline)
    }

    /// [`ResolvedSampler::new`] for a draw whose instruction set is `isa`
    /// ([`Isa`]): with AVX2 in it, [`ResolvedSampler::sample_lanes`] works
    /// on eight lanes at a time where the wrap modes allow. The results are
    /// the same bits for every `isa`.
    pub fn with_isa(tex: &'a Texture, unit_bias: f32, isa: Isa) -> Option<ResolvedSampler<'a>> {
        ResolvedSampler::resolve(tex, tex, unit_bias, isa)
    }

    /// [`ResolvedSampler::with_isa`] for one face of a cube map: the
    /// sampling parameters of `cube`, the levels of `face` (see
    /// [`super::cube`]).
    pub(crate) fn for_face(
        cube: &'a Texture,
        face: &'a Texture,
        unit_bias: f32,
        isa: Isa,
    ) -> Option<ResolvedSampler<'a>> {
        ResolvedSampler::resolve(cube, face, unit_bias, isa)
    }

    /// The sampling of `tex`'s parameters over the levels of `images`.
    fn resolve(
        tex: &'a Texture,
        images: &'a Texture,
        unit_bias: f32,
        isa: Isa,
    ) -> Option<ResolvedSampler<'a>> {
        let sp = &tex.sampler;
        let base_level = sp.base_level as usize;
        let base = images.level(base_level)?;
        let format = images.level_format(base_level)?;
        let filters = [image_filter(false, sp), image_filter(true, sp)];
        let mag = Level::new(base, sp.mag_filter.is_linear(), tex, filters, isa);
        let min_linear = matches!(
            sp.min_filter,
            MinFilter::Linear | MinFilter::LinearMipmapNearest | MinFilter::LinearMipmapLinear
        );
        let min = match sp.min_filter {
            MinFilter::Nearest | MinFilter::Linear => MinLevels::Base,
            MinFilter::NearestMipmapNearest | MinFilter::LinearMipmapNearest => MinLevels::Nearest,
            MinFilter::NearestMipmapLinear | MinFilter::LinearMipmapLinear => MinLevels::Linear,
        };
        let first = Level::new(base, min_linear, tex, filters, isa);
        let mut levels = [first; MAX_LEVELS];
        // q − base ≤ log2(MAX_TEXTURE_SIZE) < MAX_LEVELS.
        let last = if min == MinLevels::Base {
            0
        } else {
            (images.max_mip_level_with(sp) - base_level).min(MAX_LEVELS - 1)
        };
        for (k, level) in levels.iter_mut().enumerate().take(last + 1).skip(1) {
            let image = images.level(base_level + k).unwrap_or(base);
            *level = Level::new(image, min_linear, tex, filters, isa);
        }
        let c = match (sp.mag_filter, sp.min_filter) {
            (
                MagFilter::Linear,
                MinFilter::NearestMipmapNearest | MinFilter::NearestMipmapLinear,
            ) => 0.5,
            _ => 0.0,
        };
        let area = if sp.area_filter == AreaFilter::Ewa && sp.min_filter.uses_mipmaps() {
            Area::Ewa
        } else if sp.effective_anisotropy() > 1.0 {
            Area::Anisotropic
        } else {
            Area::None
        };
        let kind = if area != Area::None {
            FilterKind::Footprint
        } else if tex.needs_lambda() {
            FilterKind::Lambda
        } else if mag.quad.is_some() {
            FilterKind::Quad
        } else {
            FilterKind::SingleLevel
        };
        Some(ResolvedSampler {
            tex,
            format,
            border: border_texel(format, sp.border_color),
            filters,
            mag,
            levels,
            last,
            min,
            c,
            lod_bias: sp.lod_bias,
            min_lod: sp.min_lod,
            max_lod: sp.max_lod,
            unit_bias,
            base_size: [base.width() as f32, base.height() as f32],
            max_anisotropy: sp.effective_anisotropy(),
            area,
            kind,
            isa,
        })
    }

    /// The base format of the base level, which the texture environment
    /// uses.
    #[inline]
    pub fn format(&self) -> BaseFormat {
        self.format
    }

    /// How this sampler looks texels up.
    #[inline]
    pub fn kind(&self) -> FilterKind {
        self.kind
    }

    /// The texture resolved.
    #[inline]
    pub fn texture(&self) -> &'a Texture {
        self.tex
    }

    /// Width and height of the base level.
    #[inline]
    pub fn base_size(&self) -> [f32; 2] {
        self.base_size
    }

    /// The unit's LOD bias, clamped with the texture object's.
    #[inline]
    pub fn unit_bias(&self) -> f32 {
        self.unit_bias
    }

    /// The effective degree of anisotropy
    /// ([`super::Sampler::effective_anisotropy`]).
    #[inline]
    pub fn max_anisotropy(&self) -> f32 {
        self.max_anisotropy
    }

    /// The border colour as a texel of the base format.
    #[inline]
    pub fn border(&self) -> &[f32; 4] {
        &self.border
    }

    /// The wrap modes (s, t).
    #[inline]
    pub fn wraps(&self) -> (Wrap, Wrap) {
        (self.tex.sampler.wrap_s, self.tex.sampler.wrap_t)
    }

    /// GL_LINEAR on one image with the wrap modes and the border texel.
    #[inline]
    pub fn linear_pixel(&self, image: &Image, s: f32, t: f32) -> [f32; 4] {
        (self.filters[1])(image, &self.border, s, t)
    }

    /// The min filter's image at level base + `k` (`k` ≤ q − base); the
    /// base image for a level missing from an incomplete texture.
    #[inline]
    pub fn level_image(&self, k: usize) -> &'a Image {
        self.levels[k.min(self.last)].image
    }

    /// The clamps GL_TEXTURE_MIN_LOD and GL_TEXTURE_MAX_LOD applied to `x`
    /// (`max` and `min` return the non-NaN operand).
    #[inline]
    pub fn clamp_lod(&self, x: f32) -> f32 {
        x.max(self.min_lod).min(self.max_lod)
    }

    /// λ with the object's LOD bias and the clamps: GL 1.5 §3.8.8's λ'.
    #[inline]
    pub fn biased_lambda(&self, lambda: f32) -> f32 {
        self.clamp_lod(lambda + self.lod_bias)
    }

    /// Whether a clamped λ' magnifies: λ' ≤ c, or NaN (NaN bounds).
    #[inline]
    pub fn magnifies(&self, lambda_clamped: f32) -> bool {
        lambda_clamped <= self.c || lambda_clamped.is_nan()
    }

    /// λ as the plain path computes it: log2 ρ over the base level plus
    /// the unit's bias (the object's bias and the clamps are
    /// [`ResolvedSampler::choose_levels`]').
    #[inline]
    pub fn plain_lambda(&self, d: &Derivatives) -> f32 {
        lod::lambda(d, self.base_size[0], self.base_size[1]) + self.unit_bias
    }

    /// The four pixels of a 2x2 quad (pixel i at (i & 1, i >> 1)) at their
    /// (s, t) after the projective divide: expanded RGBA per pixel, with
    /// the quad's differences as the footprint where λ or the footprint
    /// matters.
    #[inline]
    pub fn sample_quad(&self, s: &[f32; 4], t: &[f32; 4]) -> [[f32; 4]; 4] {
        match self.kind {
            FilterKind::Quad | FilterKind::SingleLevel => self.mag.quad(&self.border, s, t),
            FilterKind::Lambda => {
                // One footprint per quad, from the differences across it;
                // λ is the quad's, so are the levels it picks.
                let d = Derivatives::from_quad(s, t);
                match self.choose_levels(self.plain_lambda(&d)) {
                    LevelChoice::One(level) => level.quad(&self.border, s, t),
                    LevelChoice::Two {
                        first,
                        second,
                        weight,
                    } => {
                        let a = first.quad(&self.border, s, t);
                        let b = second.quad(&self.border, s, t);
                        std::array::from_fn(|i| lerp(a[i], b[i], weight))
                    }
                }
            }
            FilterKind::Footprint => self.footprint_quad(s, t),
        }
    }

    /// The levels each of `Q` quads reads, from their coordinates in
    /// quad-major lanes (quad k's pixel i at lane 4k + i): what
    /// [`ResolvedSampler::choose_levels`] picks for each quad's λ, as
    /// numbers, computed in plain loops over the quads so that they run in
    /// SIMD lanes. `None` unless the filter kind is [`FilterKind::Lambda`].
    #[inline(always)]
    pub fn pick_levels<const Q: usize>(&self, s: &[f32], t: &[f32]) -> Option<LevelPicks<Q>> {
        let aniso = match (self.kind, self.area) {
            (FilterKind::Lambda, _) => false,
            (FilterKind::Footprint, Area::Anisotropic) => true,
            _ => return None,
        };
        let [w, h] = self.base_size;
        let plain = lod::lambda_quads::<Q>(s, t, w, h, self.isa);
        let last = self.last as i32;
        let lastf = self.last as f32;
        let mut picks = LevelPicks {
            first: [0; Q],
            second: [NO_LEVEL; Q],
            weight: [0.0; Q],
            probes: [1; Q],
            axis: [[0.0; 2]; Q],
        };
        #[cfg(target_arch = "x86_64")]
        if !aniso && Q == 16 && self.isa == Isa::Avx512 && Isa::Avx512.is_supported() {
            let plain: &[f32; 16] = plain[..].try_into().expect("16 quads");
            let first: &mut [i32; 16] = (&mut picks.first[..]).try_into().expect("16 quads");
            let second: &mut [i32; 16] = (&mut picks.second[..]).try_into().expect("16 quads");
            let weight: &mut [f32; 16] = (&mut picks.weight[..]).try_into().expect("16 quads");
            // SAFETY: the CPU supports AVX-512 (checked just above).
            unsafe { self.pick_16(plain, first, second, weight) };
            return Some(picks);
        }
        let mut lambda = [0.0f32; Q];
        for (k, l) in lambda.iter_mut().enumerate() {
            *l = plain[k] + self.unit_bias;
        }
        if aniso {
            let cap = aniso::probe_cap(self.max_anisotropy);
            for k in 0..Q {
                // aniso::Probes::new and footprint_quad's finiteness rule,
                // as plain lanes.
                let d = Derivatives {
                    ds_dx: s[4 * k + 1] - s[4 * k],
                    dt_dx: t[4 * k + 1] - t[4 * k],
                    ds_dy: s[4 * k + 2] - s[4 * k],
                    dt_dy: t[4 * k + 2] - t[4 * k],
                };
                let p = aniso::Probes::new_with_cap(&d, w, h, cap);
                let mut finite = [d.ds_dx, d.dt_dx, d.ds_dy, d.dt_dy, self.unit_bias]
                    .iter()
                    .all(|v| v.is_finite());
                for i in 0..4 {
                    finite &= s[4 * k + i].is_finite() && t[4 * k + i].is_finite();
                }
                let n = if finite { p.count.max(1) } else { 0 };
                picks.probes[k] = n;
                picks.axis[k] = p.axis;
                if n > 1 {
                    lambda[k] = p.lambda + self.unit_bias;
                }
            }
        }
        for (k, &lambda) in lambda.iter().enumerate() {
            // choose_levels, branch-free: the same operations on every lane.
            let l = self.biased_lambda(lambda);
            let magnify = l <= self.c || l.is_nan();
            let (first, second, weight) = match self.min {
                MinLevels::Base => (0, NO_LEVEL, 0.0),
                MinLevels::Nearest => {
                    let x = l + 0.5;
                    let ki = x as i32;
                    // Wrapping: for a huge λ, ki saturates and `up` is
                    // not the level taken (the last is).
                    let up = ki.wrapping_add(((ki as f32) < x) as i32).wrapping_sub(1);
                    let k = if l <= 0.5 {
                        0
                    } else if x > lastf {
                        last
                    } else {
                        up
                    };
                    (k, NO_LEVEL, 0.0)
                }
                MinLevels::Linear => {
                    let ki = l as i32;
                    let frac = l - ki as f32;
                    if l >= lastf {
                        (last, NO_LEVEL, 0.0)
                    } else if frac == 0.0 {
                        (ki, NO_LEVEL, 0.0)
                    } else {
                        (ki, ki + 1, frac)
                    }
                }
            };
            picks.first[k] = if magnify { MAG_LEVEL } else { first };
            picks.second[k] = if magnify { NO_LEVEL } else { second };
            picks.weight[k] = if magnify { 0.0 } else { weight };
        }
        Some(picks)
    }

    /// [`ResolvedSampler::pick_levels`]' choice for sixteen quads of the
    /// plain λ path in AVX-512 lanes, from their λ before the unit's bias:
    /// the same additions, the clamps with `f32::max`/`min`'s NaN rule (a
    /// NaN bound leaves the value alone), and the same integer and float
    /// steps of `choose_levels`, selected per lane by masks.
    ///
    /// # Safety
    /// The CPU must support AVX-512 F.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f")]
    unsafe fn pick_16(
        &self,
        plain: &[f32; 16],
        first: &mut [i32; 16],
        second: &mut [i32; 16],
        weight: &mut [f32; 16],
    ) {
        use std::arch::x86_64::*;
        // SAFETY: `plain` is 16 readable floats; loadu needs no alignment.
        let lambda = _mm512_add_ps(
            unsafe { _mm512_loadu_ps(plain.as_ptr()) },
            _mm512_set1_ps(self.unit_bias),
        );
        let x = _mm512_add_ps(lambda, _mm512_set1_ps(self.lod_bias));
        // vmaxps/vminps give their second operand when either is NaN: the
        // bound where x is NaN, as f32::max and min; a NaN bound is skipped.
        let x = if self.min_lod.is_nan() {
            x
        } else {
            _mm512_max_ps(x, _mm512_set1_ps(self.min_lod))
        };
        let l = if self.max_lod.is_nan() {
            x
        } else {
            _mm512_min_ps(x, _mm512_set1_ps(self.max_lod))
        };
        // Magnify: l ≤ c or NaN, that is, not l > c.
        let magnify = _mm512_cmp_ps_mask::<_CMP_NGT_UQ>(l, _mm512_set1_ps(self.c));
        let last = _mm512_set1_epi32(self.last as i32);
        let lastf = _mm512_set1_ps(self.last as f32);
        let none = _mm512_set1_epi32(NO_LEVEL);
        let zero = _mm512_setzero_ps();
        let (a, b, w) = match self.min {
            MinLevels::Base => (_mm512_setzero_si512(), none, zero),
            MinLevels::Nearest => {
                let x = _mm512_add_ps(l, _mm512_set1_ps(0.5));
                let ki = _mm512_cvttps_epi32(x);
                let below = _mm512_cmp_ps_mask::<_CMP_LT_OQ>(_mm512_cvtepi32_ps(ki), x);
                // ki + (ki < x) − 1
                let up = _mm512_mask_add_epi32(
                    _mm512_sub_epi32(ki, _mm512_set1_epi32(1)),
                    below,
                    ki,
                    _mm512_setzero_si512(),
                );
                let low = _mm512_cmp_ps_mask::<_CMP_LE_OQ>(l, _mm512_set1_ps(0.5));
                let high = _mm512_cmp_ps_mask::<_CMP_GT_OQ>(x, lastf);
                let k = _mm512_mask_mov_epi32(up, high & !low, last);
                let k = _mm512_maskz_mov_epi32(!low, k);
                (k, none, zero)
            }
            MinLevels::Linear => {
                let ki = _mm512_cvttps_epi32(l);
                let frac = _mm512_sub_ps(l, _mm512_cvtepi32_ps(ki));
                let top = _mm512_cmp_ps_mask::<_CMP_GE_OQ>(l, lastf);
                let whole = _mm512_cmp_ps_mask::<_CMP_EQ_OQ>(frac, zero) & !top;
                let two = !top & !whole;
                let a = _mm512_mask_mov_epi32(ki, top, last);
                let b = _mm512_mask_add_epi32(none, two, ki, _mm512_set1_epi32(1));
                (a, b, _mm512_maskz_mov_ps(two, frac))
            }
        };
        let a = _mm512_mask_mov_epi32(a, magnify, _mm512_set1_epi32(MAG_LEVEL));
        let b = _mm512_mask_mov_epi32(b, magnify, none);
        let w = _mm512_maskz_mov_ps(!magnify, w);
        // SAFETY: each output is 16 writable 32-bit values; storeu needs no
        // alignment.
        unsafe {
            _mm512_storeu_si512(first.as_mut_ptr() as *mut _, a);
            _mm512_storeu_si512(second.as_mut_ptr() as *mut _, b);
            _mm512_storeu_ps(weight.as_mut_ptr(), w);
        }
    }

    /// The level a pick number names.
    #[inline]
    fn picked(&self, n: i32) -> &Level<'a> {
        if n == MAG_LEVEL {
            &self.mag
        } else {
            &self.levels[n as usize]
        }
    }

    /// Two quads at once (lanes 0–3 the first quad's pixels, 4–7 the
    /// second's, each in [`ResolvedSampler::sample_quad`]'s order) in AVX2
    /// lanes: [`ResolvedSampler::sample_lanes_wide`] on eight lanes, the
    /// quads being `picks`' quads `first` and `first + 1`.
    #[inline]
    pub fn sample_lanes<const Q: usize>(
        &self,
        s: &[f32; LANES],
        t: &[f32; LANES],
        live: u8,
        picks: Option<&LevelPicks<Q>>,
        first: usize,
    ) -> Option<Rgba8Lanes> {
        let (shared, n) = self.shared_choice::<2, Q>(live, picks, first)?;
        if n != 1 {
            return None;
        }
        match shared {
            Shared::One(level) => Some(level.lanes?.sample(s, t)),
            Shared::Two(a, b, w) => {
                let weight = std::array::from_fn(|i| w[i / 4]);
                Some(LaneSampler::sample_two(&a.lanes?, &b.lanes?, &weight, s, t))
            }
        }
    }

    /// Four quads at once (lanes 4k..4k + 4 quad k's pixels, each in
    /// [`ResolvedSampler::sample_quad`]'s order), being `picks`' quads
    /// `first`..`first + 4`, in sixteen lanes (one AVX-512 call where the
    /// draw has it, else two AVX2 calls), or `None` where that path does
    /// not apply: the draw's instruction set lacks AVX2, a wrap mode can
    /// reach the border, the filter needs the footprint, or the live quads
    /// (bit k of `live`) pick different levels. `picks` are
    /// [`ResolvedSampler::pick_levels`]' for the filter kind that has them.
    /// Lanes of quads not in `live` get values that mean nothing; those of
    /// the live quads are, bit for bit, what `sample_quad` gives.
    #[inline]
    pub fn sample_lanes_wide<const Q: usize>(
        &self,
        s: &[f32; WIDE],
        t: &[f32; WIDE],
        live: u8,
        picks: Option<&LevelPicks<Q>>,
        first: usize,
    ) -> Option<Rgba16Lanes> {
        let mut out = [[0.0; WIDE]; 4];
        self.sample_lanes_wide_into(s, t, live, picks, first, out.each_mut())
            .then_some(out)
    }

    /// [`ResolvedSampler::sample_lanes_wide`] written straight into `out`
    /// (one array of lanes per component, such as a block's colours at a
    /// group): `false`, with `out` untouched, where the lane path does not
    /// apply.
    #[inline(always)]
    pub fn sample_lanes_wide_into<const Q: usize>(
        &self,
        s: &[f32; WIDE],
        t: &[f32; WIDE],
        live: u8,
        picks: Option<&LevelPicks<Q>>,
        first: usize,
        out: Rgba16Out,
    ) -> bool {
        if matches!(self.kind, FilterKind::Quad | FilterKind::SingleLevel) {
            // The common single-level case, straight to the kernel.
            return match self.mag.lanes.as_ref() {
                Some(l) => {
                    l.sample_wide_into(s, t, out);
                    true
                }
                None => false,
            };
        }
        let Some((shared, n)) = self.shared_choice::<4, Q>(live, picks, first) else {
            return false;
        };
        enum Kernel<'k> {
            One(LaneSampler<'k>),
            Two(LaneSampler<'k>, LaneSampler<'k>, [f32; WIDE]),
        }
        let kernel = match shared {
            Shared::One(level) => match level.lanes {
                Some(l) => Kernel::One(l),
                None => return false,
            },
            Shared::Two(a, b, w) => match (a.lanes, b.lanes) {
                (Some(a), Some(b)) => {
                    let weight: [f32; WIDE] = std::array::from_fn(|i| w[i / 4]);
                    Kernel::Two(a, b, weight)
                }
                _ => return false,
            },
        };
        if n == 1 {
            match &kernel {
                Kernel::One(l) => l.sample_wide_into(s, t, out),
                Kernel::Two(a, b, w) => LaneSampler::sample_two_wide_into(a, b, w, s, t, out),
            }
            return true;
        }
        let Some(p) = picks else {
            return false;
        };
        let at = |s: &[f32; WIDE], t: &[f32; WIDE]| match &kernel {
            Kernel::One(l) => l.sample_wide(s, t),
            Kernel::Two(a, b, w) => LaneSampler::sample_two_wide(a, b, w, s, t),
        };
        // EXT_texture_filter_anisotropic's N probes along each quad's axis,
        // as aniso::AnisoFootprint::sample takes them, in lanes.
        let mut sum = [[0.0f32; WIDE]; 4];
        for i in 1..=n {
            let o = i as f32 / (n + 1) as f32 - 0.5;
            let (mut ps, mut pt) = ([0.0f32; WIDE], [0.0f32; WIDE]);
            for l in 0..WIDE {
                let axis = p.axis[first + l / 4];
                ps[l] = s[l] + o * axis[0];
                pt[l] = t[l] + o * axis[1];
            }
            let texel = at(&ps, &pt);
            for (acc, c) in sum.iter_mut().zip(&texel) {
                for (a, v) in acc.iter_mut().zip(c) {
                    *a += v;
                }
            }
        }
        let inv = 1.0 / n as f32;
        for acc in &mut sum {
            for a in acc.iter_mut() {
                *a = (*a * inv).min(1.0);
            }
        }
        super::lanes::write(sum, out);
        true
    }

    /// The level choice the live ones (bit k of `live`) of `N` quads,
    /// `picks`' quads `first`.., share, with each quad's weight, and their
    /// common number of anisotropic probes (1: none); `None` if they choose
    /// differently or the filter kind has no lane path.
    #[inline]
    fn shared_choice<const N: usize, const Q: usize>(
        &self,
        live: u8,
        picks: Option<&LevelPicks<Q>>,
        first: usize,
    ) -> Option<(Shared<'_, N>, u32)> {
        match self.kind {
            FilterKind::Quad | FilterKind::SingleLevel => Some((Shared::One(&self.mag), 1)),
            FilterKind::Lambda | FilterKind::Footprint => {
                let p = picks?;
                let lead = first + live.trailing_zeros() as usize;
                let (a, b, n) = (p.first[lead], p.second[lead], p.probes[lead]);
                if n == 0 {
                    return None;
                }
                let mut w = [0.0; N];
                for (k, w) in w.iter_mut().enumerate() {
                    if live & (1 << k) == 0 {
                        continue;
                    }
                    let q = first + k;
                    if p.first[q] != a || p.second[q] != b || p.probes[q] != n {
                        return None;
                    }
                    *w = p.weight[q];
                }
                let shared = if b == NO_LEVEL {
                    Shared::One(self.picked(a))
                } else {
                    Shared::Two(self.picked(a), self.picked(b), w)
                };
                Some((shared, n))
            }
        }
    }

    /// The footprint filters on a quad: what [`ResolvedSampler::sample_footprint`]
    /// gives at each pixel with the quad's differences as the footprint,
    /// the per-quad part computed once.
    fn footprint_quad(&self, s: &[f32; 4], t: &[f32; 4]) -> [[f32; 4]; 4] {
        let d = Derivatives::from_quad(s, t);
        let plain = self.plain_lambda(&d);
        let finite = |v: f32| v.is_finite();
        if !([d.ds_dx, d.dt_dx, d.ds_dy, d.dt_dy, self.unit_bias]
            .into_iter()
            .all(finite))
        {
            return std::array::from_fn(|i| self.sample(s[i], t[i], plain));
        }
        match self.area {
            Area::Ewa => {
                let e = ewa::EwaFootprint::new(self, &d, plain);
                std::array::from_fn(|i| {
                    if finite(s[i]) && finite(t[i]) {
                        e.sample(self, s[i], t[i]).0
                    } else {
                        self.sample(s[i], t[i], plain)
                    }
                })
            }
            Area::Anisotropic => {
                let a = aniso::AnisoFootprint::new(self, &d);
                std::array::from_fn(|i| {
                    if finite(s[i]) && finite(t[i]) {
                        a.sample(self, s[i], t[i], plain)
                    } else {
                        self.sample(s[i], t[i], plain)
                    }
                })
            }
            Area::None => std::array::from_fn(|i| self.sample(s[i], t[i], plain)),
        }
    }

    /// Samples at (s, t) given the screen-space derivatives `d` of (s, t)
    /// there, with the unit's LOD bias: [`Texture::sample_footprint`].
    pub fn sample_footprint(&self, s: f32, t: f32, d: &Derivatives) -> [f32; 4] {
        let finite = [s, t, d.ds_dx, d.dt_dx, d.ds_dy, d.dt_dy, self.unit_bias]
            .iter()
            .all(|v| v.is_finite());
        if finite {
            match self.area {
                Area::Ewa => return ewa::sample_ewa(self, s, t, d),
                Area::Anisotropic => return aniso::sample_anisotropic(self, s, t, d),
                Area::None => {}
            }
        }
        self.sample(s, t, self.plain_lambda(d))
    }

    /// Samples at (s, t) with level of detail `lambda` (log2 ρ plus the
    /// unit's bias): [`Texture::sample`].
    #[inline]
    pub fn sample(&self, s: f32, t: f32, lambda: f32) -> [f32; 4] {
        match self.choose_levels(lambda) {
            LevelChoice::One(level) => level.pixel(&self.border, s, t),
            LevelChoice::Two {
                first,
                second,
                weight,
            } => lerp(
                first.pixel(&self.border, s, t),
                second.pixel(&self.border, s, t),
                weight,
            ),
        }
    }

    /// Which level or levels a lookup at level of detail `lambda` reads,
    /// and with which filter (GL 1.5 §3.8.8–3.8.9): λ' = λ +
    /// GL_TEXTURE_LOD_BIAS clamped to [MIN_LOD, MAX_LOD]; λ' ≤ c magnifies
    /// (c = ½ for a GL_LINEAR mag filter with GL_NEAREST_MIPMAP_*, else 0),
    /// and so does a NaN λ' (NaN bounds); otherwise the min filter's level
    /// selection.
    #[inline]
    pub fn choose_levels(&self, lambda: f32) -> LevelChoice<'_> {
        let lambda = self.biased_lambda(lambda);
        if self.magnifies(lambda) {
            return LevelChoice::One(&self.mag);
        }
        match self.min {
            MinLevels::Base => LevelChoice::One(&self.levels[0]),
            MinLevels::Nearest => LevelChoice::One(&self.levels[self.nearest_mip(lambda)]),
            MinLevels::Linear => {
                let (k1, k2, weight) = self.linear_mips(lambda);
                let first = &self.levels[k1];
                if weight == 0.0 {
                    LevelChoice::One(first)
                } else {
                    LevelChoice::Two {
                        first,
                        second: &self.levels[k2],
                        weight,
                    }
                }
            }
        }
    }

    /// [`ResolvedSampler::choose_levels`] as level numbers, for a filter
    /// that reads the same level of several images (the seamless cube map
    /// of [`super::cube`]): the first level (`None` for the base level with
    /// the mag filter, `Some(k)` for level base + k with the min filter),
    /// the second and the weight of the second (0: the first alone).
    #[inline]
    pub(crate) fn choose_level_numbers(&self, lambda: f32) -> (Option<usize>, usize, f32) {
        let lambda = self.biased_lambda(lambda);
        if self.magnifies(lambda) {
            return (None, 0, 0.0);
        }
        match self.min {
            MinLevels::Base => (Some(0), 0, 0.0),
            MinLevels::Nearest => (Some(self.nearest_mip(lambda)), 0, 0.0),
            MinLevels::Linear => {
                let (k1, k2, weight) = self.linear_mips(lambda);
                (Some(k1), k2, weight)
            }
        }
    }

    /// The level (as base + k, this returns k) of the *_MIPMAP_NEAREST
    /// filters for λ > 0 (GL 1.5 §3.8.9): the base level if λ ≤ ½, else
    /// base + ⌈λ + ½⌉ − 1, at most q. Not for a NaN λ.
    #[inline]
    fn nearest_mip(&self, lambda: f32) -> usize {
        if lambda <= 0.5 {
            return 0;
        }
        let x = lambda + 0.5;
        // ⌈x⌉ − 1 ≥ last exactly when x > last; below that x is in
        // (1, 15), where truncation is exact and ⌈x⌉ is one more unless x
        // is whole (`f32::ceil` is a library call on baseline x86-64).
        if x > self.last as f32 {
            return self.last;
        }
        let k = x as usize;
        k + ((k as f32) < x) as usize - 1
    }

    /// The two levels (as offsets from the base) and the weight of the
    /// second for the *_MIPMAP_LINEAR filters, λ > 0 (GL 1.5 §3.8.9):
    /// ⌊λ⌋ and ⌊λ⌋ + 1 with weight frac(λ), or level q alone once
    /// λ ≥ q − base. Not for a NaN λ.
    #[inline]
    pub fn linear_mips(&self, lambda: f32) -> (usize, usize, f32) {
        if lambda >= self.last as f32 {
            return (self.last, self.last, 0.0);
        }
        // 0 < λ < last < 15: truncation is ⌊λ⌋, exactly (and `f32::floor`
        // is a library call on baseline x86-64).
        let k = lambda as usize;
        (k, k + 1, lambda - k as f32)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::aniso::tests::pyramid;

    /// The levels' quad samplers exist exactly where the wrap modes allow
    /// them, and the kinds follow the filters.
    #[test]
    fn kinds_and_levels_resolved_per_draw() {
        let mut tex = pyramid(64, |i, j| ((i / 4 + j / 4) % 2) as f32);
        let rs = ResolvedSampler::new(&tex, 0.0).unwrap();
        assert_eq!(rs.kind(), FilterKind::Lambda);
        assert_eq!(rs.last, 6);
        assert!(rs.levels[..=6].iter().all(|l| l.quad.is_some()));
        assert_eq!(rs.levels[6].image().width(), 1);
        tex.sampler.min_filter = MinFilter::Linear;
        assert_eq!(
            ResolvedSampler::new(&tex, 0.0).unwrap().kind(),
            FilterKind::Quad
        );
        tex.sampler.wrap_t = Wrap::ClampToBorder;
        let rs = ResolvedSampler::new(&tex, 0.0).unwrap();
        assert_eq!(rs.kind(), FilterKind::SingleLevel);
        assert!(rs.mag.quad.is_none());
        tex.sampler.max_anisotropy = 4.0;
        assert_eq!(
            ResolvedSampler::new(&tex, 0.0).unwrap().kind(),
            FilterKind::Footprint
        );
        assert!(ResolvedSampler::new(&Texture::new(), 0.0).is_none());
    }

    /// The integer forms of ⌈λ + ½⌉ − 1 and ⌊λ⌋ agree with the float ones
    /// over λ in (0, 16], across every level count.
    #[test]
    fn level_selection_without_floor_and_ceil() {
        let tex = pyramid(4, |_, _| 0.5);
        let rs = ResolvedSampler::new(&tex, 0.0).unwrap();
        let mut specials = vec![0.5f32, 1.0, 1.5, 2.0, 10.0, f32::INFINITY, 1e30];
        for k in 0..=16 {
            for x in [k as f32, k as f32 + 0.5] {
                specials.extend([x, f32::from_bits(x.to_bits() + 1)]);
                if x > 0.0 {
                    specials.push(f32::from_bits(x.to_bits() - 1));
                }
            }
        }
        let many = (1..20_000).map(|i| i as f32 * 0.0008);
        for last in 0..MAX_LEVELS {
            let r = ResolvedSampler { last, ..rs.clone() };
            for l in specials.iter().copied().chain(many.clone()) {
                if l <= 0.0 {
                    continue;
                }
                let want_near = if l <= 0.5 {
                    0
                } else {
                    ((l + 0.5).ceil() - 1.0).min(last as f32) as usize
                };
                assert_eq!(r.nearest_mip(l), want_near, "{l} {last}");
                let want_lin = if l >= last as f32 {
                    (last, last, 0.0)
                } else {
                    let fl = l.floor();
                    (fl as usize, fl as usize + 1, l - fl)
                };
                assert_eq!(r.linear_mips(l), want_lin, "{l} {last}");
            }
        }
    }

    /// The AVX-512 level picks equal the lanes' scalar loop for both
    /// mipmap filters and GL_LINEAR, any level count, LOD bias and clamps
    /// (NaN bounds too), on random and special coordinates.
    #[test]
    fn level_picks_match_across_instruction_sets() {
        if !Isa::Avx512.is_supported() {
            return;
        }
        let mut seed = 0x9E37_79B9_7F4A_7C15u64;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        let specials = [
            0.0f32,
            -0.0,
            f32::NAN,
            f32::INFINITY,
            -f32::INFINITY,
            1e30,
            -1e30,
            1e-30,
        ];
        let mut tex = pyramid(64, |i, j| ((i + j) % 2) as f32);
        for round in 0..4000 {
            tex.sampler.min_filter = [
                MinFilter::LinearMipmapLinear,
                MinFilter::NearestMipmapLinear,
                MinFilter::LinearMipmapNearest,
                MinFilter::NearestMipmapNearest,
                MinFilter::Linear,
            ][round % 5];
            tex.sampler.mag_filter = if round % 3 == 0 {
                MagFilter::Nearest
            } else {
                MagFilter::Linear
            };
            let r = next();
            tex.sampler.lod_bias = [0.0, 0.75, -1.5, 3.0][(r % 4) as usize];
            tex.sampler.min_lod = [-1000.0, 0.5, 2.25, f32::NAN][((r >> 2) % 4) as usize];
            tex.sampler.max_lod = [1000.0, 3.5, 0.25, f32::NAN][((r >> 4) % 4) as usize];
            let bias = [0.0, -0.5, 1.25][((r >> 6) % 3) as usize];
            let scale = [1e-4f32, 0.01, 0.1, 1.0, 100.0][((r >> 8) % 5) as usize];
            let lane = |r: u64| {
                if r.is_multiple_of(13) {
                    specials[(r / 13) as usize % specials.len()]
                } else {
                    ((r >> 11) as f64 / (1u64 << 53) as f64) as f32 * scale
                }
            };
            let s: [f32; 64] = std::array::from_fn(|_| lane(next()));
            let t: [f32; 64] = std::array::from_fn(|_| lane(next()));
            let base = ResolvedSampler::with_isa(&tex, bias, Isa::Baseline).unwrap();
            let wide = ResolvedSampler::with_isa(&tex, bias, Isa::Avx512).unwrap();
            let a = base.pick_levels::<16>(&s, &t);
            let b = wide.pick_levels::<16>(&s, &t);
            match (a, b) {
                (None, None) => {}
                (Some(a), Some(b)) => {
                    assert_eq!(a.first, b.first, "round {round}");
                    assert_eq!(a.second, b.second, "round {round}");
                    assert_eq!(
                        a.weight.map(f32::to_bits),
                        b.weight.map(f32::to_bits),
                        "round {round}"
                    );
                    assert_eq!(a.probes, b.probes);
                }
                _ => panic!("round {round}: one instruction set has picks, the other none"),
            }
        }
    }
}
