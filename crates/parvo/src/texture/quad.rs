//! Sampling the four pixels of a 2x2 quad at once, for the common case: one
//! image (no mipmapping), GL_REPEAT or GL_CLAMP_TO_EDGE on each axis, so no
//! tap ever reaches the border. The wrap arithmetic runs in the four lanes
//! of an SSE2 register (x86_64's baseline) and gives, bit for bit, what the
//! scalar functions of [`super::wrap`] and [`super::filter`] give — the
//! same IEEE operations in the same order; the tests check it.

use super::{Image, Sampler, Wrap};

/// A wrap mode that never yields the border.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EdgeWrap {
    /// GL_REPEAT.
    Repeat,
    /// GL_CLAMP_TO_EDGE.
    ClampToEdge,
}

impl EdgeWrap {
    pub(super) fn of(w: Wrap) -> Option<EdgeWrap> {
        match w {
            Wrap::Repeat => Some(EdgeWrap::Repeat),
            Wrap::ClampToEdge => Some(EdgeWrap::ClampToEdge),
            _ => None,
        }
    }
}

/// A single-level sampler for whole quads, resolved once per draw.
#[derive(Debug, Clone, Copy)]
pub struct QuadSampler<'a> {
    image: &'a Image,
    wrap_s: EdgeWrap,
    wrap_t: EdgeWrap,
    linear: bool,
}

impl<'a> QuadSampler<'a> {
    /// The quad sampler for `image` with `sampler`'s wrap modes and
    /// GL_LINEAR (`linear`) or GL_NEAREST, if this case is covered: both
    /// wrap modes border-free, a non-empty image, an x86_64 build.
    pub fn new(image: &'a Image, sampler: &Sampler, linear: bool) -> Option<QuadSampler<'a>> {
        if !cfg!(target_arch = "x86_64") || image.width() == 0 || image.height() == 0 {
            return None;
        }
        Some(QuadSampler {
            image,
            wrap_s: EdgeWrap::of(sampler.wrap_s)?,
            wrap_t: EdgeWrap::of(sampler.wrap_t)?,
            linear,
        })
    }

    /// The filtered texels at the four (s, t).
    #[inline]
    pub fn sample(&self, s: &[f32; 4], t: &[f32; 4]) -> [[f32; 4]; 4] {
        #[cfg(target_arch = "x86_64")]
        {
            // SAFETY: SSE2 is part of the x86_64 baseline, so the target
            // feature `sse2::sample` requires is always present.
            unsafe { sse2::sample(self, s, t) }
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            // `new` refuses to build a QuadSampler off x86_64.
            let _ = (s, t);
            unreachable!("QuadSampler is only built on x86_64")
        }
    }
}

#[cfg(target_arch = "x86_64")]
mod sse2 {
    use super::{EdgeWrap, QuadSampler};
    use crate::texture::simd::{blend4, texel_to_f32};
    use std::arch::x86_64::*;

    fn lanes_f(v: __m128) -> [f32; 4] {
        // SAFETY: __m128 and [f32; 4] have the same size, and every bit
        // pattern is a valid value of both.
        unsafe { std::mem::transmute::<__m128, [f32; 4]>(v) }
    }

    fn lanes_i(v: __m128i) -> [i32; 4] {
        // SAFETY: __m128i and [i32; 4] have the same size, and every bit
        // pattern is a valid value of both.
        unsafe { std::mem::transmute::<__m128i, [i32; 4]>(v) }
    }

    fn load(v: &[f32; 4]) -> __m128 {
        // SAFETY: as in `lanes_f`, the other way round.
        unsafe { std::mem::transmute::<[f32; 4], __m128>(*v) }
    }

    /// `wrap::floor` in each lane.
    #[target_feature(enable = "sse2")]
    fn floor(x: __m128) -> __m128 {
        let sign = _mm_set1_ps(-0.0);
        let two23 = _mm_set1_ps(8_388_608.0);
        let small = _mm_cmplt_ps(_mm_andnot_ps(sign, x), two23);
        let c = _mm_or_ps(_mm_and_ps(x, sign), two23);
        let r = _mm_sub_ps(_mm_add_ps(x, c), c);
        let r = _mm_sub_ps(r, _mm_and_ps(_mm_cmpgt_ps(r, x), _mm_set1_ps(1.0)));
        _mm_or_ps(_mm_and_ps(small, r), _mm_andnot_ps(small, x))
    }

    /// `wrap::frac01` in each lane.
    #[target_feature(enable = "sse2")]
    fn frac01(s: __m128) -> __m128 {
        let f = _mm_sub_ps(s, floor(s));
        let ok = _mm_and_ps(
            _mm_cmpge_ps(f, _mm_setzero_ps()),
            _mm_cmple_ps(f, _mm_set1_ps(1.0)),
        );
        _mm_and_ps(ok, f)
    }

    /// `x.max(lo).min(hi)` with NaN giving `lo`, as `wrap::clamp_nan_low`.
    #[target_feature(enable = "sse2")]
    fn clamp_nan_low(x: __m128, lo: f32, hi: f32) -> __m128 {
        // maxps returns its second operand when either is NaN.
        _mm_min_ps(_mm_max_ps(x, _mm_set1_ps(lo)), _mm_set1_ps(hi))
    }

    /// `a < b ? a : b` on i32 lanes (SSE2 has no pminsd).
    #[target_feature(enable = "sse2")]
    fn min_i32(a: __m128i, b: __m128i) -> __m128i {
        let lt = _mm_cmplt_epi32(a, b);
        _mm_or_si128(_mm_and_si128(lt, a), _mm_andnot_si128(lt, b))
    }

    /// The GL_NEAREST index of each lane (`wrap::*_nearest`).
    #[target_feature(enable = "sse2")]
    fn nearest(s: __m128, size: u32, wrap: EdgeWrap) -> [i32; 4] {
        let n = size as f32;
        let ni = _mm_set1_epi32(size as i32);
        match wrap {
            EdgeWrap::Repeat => {
                let i = _mm_cvttps_epi32(_mm_mul_ps(frac01(s), _mm_set1_ps(n)));
                // i ≥ size (frac01 rounded up to 1): i − size.
                let over = _mm_cmpgt_epi32(i, _mm_sub_epi32(ni, _mm_set1_epi32(1)));
                lanes_i(_mm_sub_epi32(i, _mm_and_si128(over, ni)))
            }
            EdgeWrap::ClampToEdge => {
                let u = clamp_nan_low(_mm_mul_ps(s, _mm_set1_ps(n)), 0.5, n - 0.5);
                lanes_i(min_i32(
                    _mm_cvttps_epi32(u),
                    _mm_set1_epi32(size as i32 - 1),
                ))
            }
        }
    }

    /// The GL_LINEAR taps and weight of each lane (`wrap::*_linear`).
    #[target_feature(enable = "sse2")]
    fn linear(s: __m128, size: u32, wrap: EdgeWrap) -> ([i32; 4], [i32; 4], __m128) {
        let n = size as f32;
        let ni = _mm_set1_epi32(size as i32);
        let one = _mm_set1_epi32(1);
        let u = match wrap {
            EdgeWrap::Repeat => _mm_mul_ps(frac01(s), _mm_set1_ps(n)),
            EdgeWrap::ClampToEdge => clamp_nan_low(_mm_mul_ps(s, _mm_set1_ps(n)), 0.5, n - 0.5),
        };
        let v = _mm_sub_ps(u, _mm_set1_ps(0.5));
        let fl = floor(v);
        let alpha = _mm_sub_ps(v, fl);
        let i0 = _mm_cvttps_epi32(fl);
        let (i0, i1) = match wrap {
            EdgeWrap::Repeat => {
                // i0 in [−1, n − 1]: add n where negative; i1 wraps to 0.
                let i0 = _mm_add_epi32(
                    i0,
                    _mm_and_si128(_mm_cmplt_epi32(i0, _mm_setzero_si128()), ni),
                );
                let i1 = _mm_add_epi32(i0, one);
                let i1 = _mm_andnot_si128(_mm_cmpeq_epi32(i1, ni), i1);
                (i0, i1)
            }
            EdgeWrap::ClampToEdge => {
                let last = _mm_sub_epi32(ni, one);
                let i0 = _mm_andnot_si128(_mm_cmplt_epi32(i0, _mm_setzero_si128()), i0);
                let i0 = min_i32(i0, last);
                (i0, min_i32(_mm_add_epi32(i0, one), last))
            }
        };
        (lanes_i(i0), lanes_i(i1), alpha)
    }

    #[target_feature(enable = "sse2")]
    pub(super) fn sample(q: &QuadSampler, s: &[f32; 4], t: &[f32; 4]) -> [[f32; 4]; 4] {
        let img = q.image;
        let (w, h) = (img.width(), img.height());
        let (s, t) = (load(s), load(t));
        let texel = |i: i32, j: i32| img.texel(i as u32, j as u32);
        if !q.linear {
            let i = nearest(s, w, q.wrap_s);
            let j = nearest(t, h, q.wrap_t);
            return std::array::from_fn(|k| texel_to_f32(texel(i[k], j[k])));
        }
        let (i0, i1, a) = linear(s, w, q.wrap_s);
        let (j0, j1, b) = linear(t, h, q.wrap_t);
        let one = _mm_set1_ps(1.0);
        let (na, nb) = (_mm_sub_ps(one, a), _mm_sub_ps(one, b));
        let w00 = lanes_f(_mm_mul_ps(na, nb));
        let w10 = lanes_f(_mm_mul_ps(a, nb));
        let w01 = lanes_f(_mm_mul_ps(na, b));
        let w11 = lanes_f(_mm_mul_ps(a, b));
        std::array::from_fn(|k| {
            let texels = [
                texel(i0[k], j0[k]),
                texel(i1[k], j0[k]),
                texel(i0[k], j1[k]),
                texel(i1[k], j1[k]),
            ];
            blend4(&texels, &[w00[k], w10[k], w01[k], w11[k]])
        })
    }
}

#[cfg(all(test, target_arch = "x86_64"))]
pub(crate) mod tests {
    use super::*;
    use crate::texture::filter::image_filter;
    use crate::texture::BaseFormat;

    /// A `w` x `h` image of distinct, varied texels (the SIMD samplers'
    /// tests use it too).
    pub(crate) fn image(w: u32, h: u32) -> Image {
        let texels = (0..w * h)
            .map(|i| {
                [
                    (i * 37) as u8,
                    (i * 101 + 7) as u8,
                    (i * 13) as u8,
                    (i ^ 0xA5) as u8,
                ]
            })
            .collect();
        Image::from_texels(w, h, texels).unwrap()
    }

    #[test]
    fn quad_sampler_equals_the_scalar_filters_bit_for_bit() {
        let mut state = 0x2545_F491_4F6C_DD1Du64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let specials = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.5,
            1e-8,
            -1e-8,
            0.999_999_94,
            1e10,
            -1e10,
            1e30,
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            8_388_607.5,
        ];
        for (w, h) in [(1, 1), (3, 2), (4, 4), (64, 5), (256, 256), (1000, 7)] {
            let img = image(w, h);
            for ws in [Wrap::Repeat, Wrap::ClampToEdge] {
                for wt in [Wrap::Repeat, Wrap::ClampToEdge] {
                    for linear in [false, true] {
                        let sampler = Sampler {
                            wrap_s: ws,
                            wrap_t: wt,
                            ..Sampler::default()
                        };
                        let q = QuadSampler::new(&img, &sampler, linear).unwrap();
                        let scalar = image_filter(linear, &sampler);
                        let border = crate::texture::filter::border_texel(
                            BaseFormat::Rgba,
                            sampler.border_color,
                        );
                        for round in 0..600 {
                            let pick = |r: u64| -> f32 {
                                if r.is_multiple_of(7) {
                                    specials[(r / 7) as usize % specials.len()]
                                } else {
                                    ((r >> 11) as f64 / (1u64 << 53) as f64 * 6.0 - 2.5) as f32
                                }
                            };
                            let s: [f32; 4] = std::array::from_fn(|_| pick(next()));
                            let t: [f32; 4] = std::array::from_fn(|_| pick(next()));
                            let got = q.sample(&s, &t);
                            for k in 0..4 {
                                let want = scalar(&img, &border, s[k], t[k]);
                                assert_eq!(
                                    got[k].map(f32::to_bits),
                                    want.map(f32::to_bits),
                                    "{w}x{h} {ws:?}/{wt:?} linear={linear} round {round} s={} t={}",
                                    s[k],
                                    t[k]
                                );
                            }
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn only_border_free_modes_are_covered() {
        let img = image(4, 4);
        for w in [Wrap::Clamp, Wrap::ClampToBorder, Wrap::MirroredRepeat] {
            let sampler = Sampler {
                wrap_s: w,
                ..Sampler::default()
            };
            assert!(QuadSampler::new(&img, &sampler, true).is_none());
        }
    }
}
