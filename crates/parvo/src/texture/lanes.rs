//! Sampling eight pixels at once in AVX2 lanes, with hardware gathers: the
//! single-level GL_NEAREST and GL_LINEAR filters for GL_REPEAT and
//! GL_CLAMP_TO_EDGE (the wrap modes that never yield the border), and the
//! blend of two levels of the *_MIPMAP_LINEAR filters.
//!
//! The kernels are chosen at run time: [`LaneSampler::new`] returns `None`
//! unless the CPU has AVX2, and the caller then takes the scalar path
//! ([`super::quad`], [`super::filter`]), which stays the reference. Every
//! result is, bit for bit, what the scalar functions of [`super::wrap`] and
//! [`super::filter`] give: the same IEEE operations in the same order (no
//! fused multiply-add), tested on random and special coordinates.
//!
//! Results come out structure-of-arrays: one array of lanes per colour
//! component, as the fragment stage keeps its colours. Where the draw's
//! instruction set is AVX-512, the wide calls run sixteen lanes in one
//! AVX-512 kernel, the same operations again, tested against the scalar
//! filters the same way.

use super::quad::EdgeWrap;
use super::{Image, Sampler};
use crate::cpu::Isa;

/// Lanes per AVX2 call.
pub const LANES: usize = 8;

/// Lanes per wide call: AVX-512 where the draw has it, else two AVX2 calls.
pub const WIDE: usize = 16;

/// Eight RGBA colours, one array per component.
pub type Rgba8Lanes = [[f32; LANES]; 4];

/// Sixteen RGBA colours, one array per component.
pub type Rgba16Lanes = [[f32; WIDE]; 4];

/// Whether this CPU runs the AVX2 kernels (checked once, then cached by
/// the standard library).
#[inline]
pub fn available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// One image sampled in AVX2 lanes, resolved once per draw (or per level).
#[derive(Debug, Clone, Copy)]
pub struct LaneSampler<'a> {
    image: &'a Image,
    wrap_s: EdgeWrap,
    wrap_t: EdgeWrap,
    linear: bool,
    /// The AVX-512 kernels serve the wide calls.
    wide: bool,
}

impl<'a> LaneSampler<'a> {
    /// The lane sampler for `image` with `sampler`'s wrap modes and
    /// GL_LINEAR (`linear`) or GL_NEAREST, if this case is covered: the
    /// draw's instruction set `isa` includes AVX2 and the CPU has it, both
    /// wrap modes are border-free, and the image is not empty.
    pub fn new(
        image: &'a Image,
        sampler: &Sampler,
        linear: bool,
        isa: Isa,
    ) -> Option<LaneSampler<'a>> {
        if isa == Isa::Baseline || !available() || image.width() == 0 || image.height() == 0 {
            return None;
        }
        Some(LaneSampler {
            image,
            wrap_s: EdgeWrap::of(sampler.wrap_s)?,
            wrap_t: EdgeWrap::of(sampler.wrap_t)?,
            linear,
            wide: isa == Isa::Avx512 && Isa::Avx512.is_supported(),
        })
    }

    /// The filtered texels at sixteen (s, t): one AVX-512 call, or two
    /// AVX2 calls, the same bits either way.
    #[inline]
    pub fn sample_wide(&self, s: &[f32; WIDE], t: &[f32; WIDE]) -> Rgba16Lanes {
        let mut out = [[0.0; WIDE]; 4];
        self.sample_wide_into(s, t, out.each_mut());
        out
    }

    /// [`LaneSampler::sample_wide`] written straight into `out` (one
    /// array of lanes per component, such as a block's colours at a
    /// group), with no copy in between.
    #[inline(always)]
    pub fn sample_wide_into(&self, s: &[f32; WIDE], t: &[f32; WIDE], out: Rgba16Out) {
        #[cfg(target_arch = "x86_64")]
        if self.wide {
            // SAFETY: `wide` is set only when the CPU has the AVX-512
            // features `avx512::sample` requires.
            return unsafe { avx512::store_into(avx512::sample(self, s, t), out) };
        }
        let (s0, s1) = split(s);
        let (t0, t1) = split(t);
        write(join(self.sample(s0, t0), self.sample(s1, t1)), out)
    }

    /// [`LaneSampler::sample_two_wide`] written straight into `out`.
    #[inline(always)]
    pub fn sample_two_wide_into(
        first: &LaneSampler,
        second: &LaneSampler,
        weight: &[f32; WIDE],
        s: &[f32; WIDE],
        t: &[f32; WIDE],
        out: Rgba16Out,
    ) {
        #[cfg(target_arch = "x86_64")]
        if first.wide && second.wide {
            // SAFETY: as in `sample_wide_into`.
            return unsafe {
                avx512::store_into(avx512::sample_two(first, second, weight, s, t), out)
            };
        }
        write(
            LaneSampler::sample_two_wide(first, second, weight, s, t),
            out,
        )
    }

    /// [`LaneSampler::sample_two`] on sixteen lanes.
    #[inline]
    pub fn sample_two_wide(
        first: &LaneSampler,
        second: &LaneSampler,
        weight: &[f32; WIDE],
        s: &[f32; WIDE],
        t: &[f32; WIDE],
    ) -> Rgba16Lanes {
        #[cfg(target_arch = "x86_64")]
        if first.wide && second.wide {
            // SAFETY: as in `sample_wide`.
            return unsafe { avx512::store(avx512::sample_two(first, second, weight, s, t)) };
        }
        let (s0, s1) = split(s);
        let (t0, t1) = split(t);
        let (w0, w1) = split(weight);
        join(
            LaneSampler::sample_two(first, second, w0, s0, t0),
            LaneSampler::sample_two(first, second, w1, s1, t1),
        )
    }

    /// The filtered texels at eight (s, t).
    #[inline]
    pub fn sample(&self, s: &[f32; LANES], t: &[f32; LANES]) -> Rgba8Lanes {
        #[cfg(target_arch = "x86_64")]
        {
            // SAFETY: `new` only builds a LaneSampler when the CPU has AVX2,
            // the target feature `avx2::sample` requires.
            unsafe { avx2::store(avx2::sample(self, s, t)) }
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            let _ = (s, t);
            unreachable!("LaneSampler is only built on x86_64 with AVX2")
        }
    }

    /// The *_MIPMAP_LINEAR blend of two levels at eight (s, t):
    /// `(1 − f)·a + f·b` per component, clamped above at 1
    /// ([`super::filter::lerp`]), with `a` from `first`, `b` from `second`
    /// and `f` = `weight` per lane.
    #[inline]
    pub fn sample_two(
        first: &LaneSampler,
        second: &LaneSampler,
        weight: &[f32; LANES],
        s: &[f32; LANES],
        t: &[f32; LANES],
    ) -> Rgba8Lanes {
        #[cfg(target_arch = "x86_64")]
        {
            // SAFETY: as in `sample`: both samplers exist, so the CPU has
            // AVX2.
            unsafe { avx2::store(avx2::sample_two(first, second, weight, s, t)) }
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            let _ = (first, second, weight, s, t);
            unreachable!("LaneSampler is only built on x86_64 with AVX2")
        }
    }
}

/// Sixteen lanes of each of four components to be written in place.
pub type Rgba16Out<'o> = [&'o mut [f32; WIDE]; 4];

/// Sixteen lanes' values into their places.
#[inline]
pub fn write(v: Rgba16Lanes, out: Rgba16Out) {
    for (o, c) in out.into_iter().zip(v) {
        *o = c;
    }
}

/// The two halves of sixteen lanes.
#[inline]
fn split(v: &[f32; WIDE]) -> (&[f32; LANES], &[f32; LANES]) {
    let (a, b) = v.split_at(LANES);
    (
        a.try_into().expect("8 lanes"),
        b.try_into().expect("8 lanes"),
    )
}

/// Sixteen lanes from two halves.
#[inline]
fn join(a: Rgba8Lanes, b: Rgba8Lanes) -> Rgba16Lanes {
    std::array::from_fn(|c| {
        std::array::from_fn(|k| if k < LANES { a[c][k] } else { b[c][k - LANES] })
    })
}

#[cfg(target_arch = "x86_64")]
mod avx512 {
    use super::{EdgeWrap, LaneSampler, Rgba16Lanes, WIDE};
    use std::arch::x86_64::*;

    #[inline]
    #[target_feature(enable = "avx512f")]
    pub(super) fn store(v: [__m512; 4]) -> Rgba16Lanes {
        // SAFETY: [__m512; 4] and [[f32; 16]; 4] have the same size, and
        // every bit pattern is a valid value of both. (One transmute, not
        // `array::map`, whose closure is not always inlined.)
        unsafe { std::mem::transmute::<[__m512; 4], Rgba16Lanes>(v) }
    }

    /// Four registers into their components' lanes.
    #[inline]
    #[target_feature(enable = "avx512f")]
    pub(super) fn store_into(v: [__m512; 4], out: super::Rgba16Out) {
        for (o, c) in out.into_iter().zip(v) {
            // SAFETY: `o` is 16 writable floats; storeu has no alignment
            // need.
            unsafe { _mm512_storeu_ps(o.as_mut_ptr(), c) };
        }
    }

    #[inline]
    #[target_feature(enable = "avx512f")]
    fn load(v: &[f32; WIDE]) -> __m512 {
        // SAFETY: `v` is 16 readable floats; loadu has no alignment need.
        unsafe { _mm512_loadu_ps(v.as_ptr()) }
    }

    /// `wrap::floor` in each lane (as in the AVX2 kernel: the same but for
    /// the sign of a −0 result, which never reaches an index or weight).
    #[inline]
    #[target_feature(enable = "avx512f")]
    fn floor(x: __m512) -> __m512 {
        _mm512_roundscale_ps::<{ _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC }>(x)
    }

    /// `wrap::frac01` in each lane.
    #[inline]
    #[target_feature(enable = "avx512f")]
    fn frac01(s: __m512) -> __m512 {
        let f = _mm512_sub_ps(s, floor(s));
        let ok = _mm512_cmp_ps_mask::<_CMP_GE_OQ>(f, _mm512_setzero_ps())
            & _mm512_cmp_ps_mask::<_CMP_LE_OQ>(f, _mm512_set1_ps(1.0));
        _mm512_maskz_mov_ps(ok, f)
    }

    /// `x.max(lo).min(hi)` with NaN giving `lo`, as `wrap::clamp_nan_low`.
    #[inline]
    #[target_feature(enable = "avx512f")]
    fn clamp_nan_low(x: __m512, lo: f32, hi: f32) -> __m512 {
        // vmaxps returns its second operand when either is NaN.
        _mm512_min_ps(_mm512_max_ps(x, _mm512_set1_ps(lo)), _mm512_set1_ps(hi))
    }

    /// The part of the wrap that does not depend on the level's size:
    /// frac(s) for GL_REPEAT, s itself for GL_CLAMP_TO_EDGE (so that the
    /// two levels of a *_MIPMAP_LINEAR lookup share it).
    #[inline]
    #[target_feature(enable = "avx512f")]
    fn prepare(s: __m512, wrap: EdgeWrap) -> __m512 {
        match wrap {
            EdgeWrap::Repeat => frac01(s),
            EdgeWrap::ClampToEdge => s,
        }
    }

    /// The GL_NEAREST index of each lane (`wrap::*_nearest`) from the
    /// prepared coordinate ([`prepare`]).
    #[inline]
    #[target_feature(enable = "avx512f")]
    fn nearest(s: __m512, size: u32, wrap: EdgeWrap) -> __m512i {
        let n = size as f32;
        let ni = _mm512_set1_epi32(size as i32);
        match wrap {
            EdgeWrap::Repeat => {
                let i = _mm512_cvttps_epi32(_mm512_mul_ps(s, _mm512_set1_ps(n)));
                // i ≥ size (frac01 rounded up to 1): i − size.
                let over = _mm512_cmpgt_epi32_mask(i, _mm512_set1_epi32(size as i32 - 1));
                _mm512_mask_sub_epi32(i, over, i, ni)
            }
            EdgeWrap::ClampToEdge => {
                let u = clamp_nan_low(_mm512_mul_ps(s, _mm512_set1_ps(n)), 0.5, n - 0.5);
                _mm512_min_epi32(_mm512_cvttps_epi32(u), _mm512_set1_epi32(size as i32 - 1))
            }
        }
    }

    /// The GL_LINEAR taps and weight of each lane (`wrap::*_linear`) from
    /// the prepared coordinate ([`prepare`]).
    #[inline]
    #[target_feature(enable = "avx512f")]
    fn linear(s: __m512, size: u32, wrap: EdgeWrap) -> (__m512i, __m512i, __m512) {
        let n = size as f32;
        let ni = _mm512_set1_epi32(size as i32);
        let one = _mm512_set1_epi32(1);
        let u = match wrap {
            EdgeWrap::Repeat => _mm512_mul_ps(s, _mm512_set1_ps(n)),
            EdgeWrap::ClampToEdge => {
                clamp_nan_low(_mm512_mul_ps(s, _mm512_set1_ps(n)), 0.5, n - 0.5)
            }
        };
        let v = _mm512_sub_ps(u, _mm512_set1_ps(0.5));
        let fl = floor(v);
        let alpha = _mm512_sub_ps(v, fl);
        let i0 = _mm512_cvttps_epi32(fl);
        match wrap {
            EdgeWrap::Repeat => {
                // i0 in [−1, n − 1]: add n where negative; i1 wraps to 0.
                let neg = _mm512_cmplt_epi32_mask(i0, _mm512_setzero_si512());
                let i0 = _mm512_mask_add_epi32(i0, neg, i0, ni);
                let i1 = _mm512_add_epi32(i0, one);
                let i1 = _mm512_maskz_mov_epi32(_mm512_cmpneq_epi32_mask(i1, ni), i1);
                (i0, i1, alpha)
            }
            EdgeWrap::ClampToEdge => {
                let last = _mm512_sub_epi32(ni, one);
                let i0 = _mm512_min_epi32(_mm512_max_epi32(i0, _mm512_setzero_si512()), last);
                (i0, _mm512_min_epi32(_mm512_add_epi32(i0, one), last), alpha)
            }
        }
    }

    /// Packed RGBA8 texels as four lanes of c/255.
    #[inline]
    #[target_feature(enable = "avx512f")]
    fn channels(texels: __m512i) -> [__m512; 4] {
        let mask = _mm512_set1_epi32(0xFF);
        let scale = _mm512_set1_ps(1.0 / 255.0);
        let channel = |c: __m512i| _mm512_mul_ps(_mm512_cvtepi32_ps(c), scale);
        [
            channel(_mm512_and_si512(texels, mask)),
            channel(_mm512_and_si512(_mm512_srli_epi32::<8>(texels), mask)),
            channel(_mm512_and_si512(_mm512_srli_epi32::<16>(texels), mask)),
            channel(_mm512_srli_epi32::<24>(texels)),
        ]
    }

    /// The texels at row-major indices `idx`.
    #[inline]
    #[target_feature(enable = "avx512f")]
    fn fetch(q: &LaneSampler, idx: __m512i) -> [__m512; 4] {
        let base = q.image.texels().as_ptr() as *const i32;
        // SAFETY: every lane of `idx` is j·width + i with i < width and
        // j < height (the wrap functions keep them in range), so each
        // gathered i32 lies inside the image's texel buffer.
        let texels = unsafe { _mm512_i32gather_epi32::<4>(idx, base) };
        channels(texels)
    }

    /// The texels at `idx` and `idx + 1`, one 64-bit gather per eight
    /// lanes. Every lane's `idx` must be j·width + i with i + 1 < width.
    #[inline]
    #[target_feature(enable = "avx512f")]
    fn fetch_pairs(q: &LaneSampler, idx: __m512i) -> ([__m512; 4], [__m512; 4]) {
        let base = q.image.texels().as_ptr() as *const i64;
        // SAFETY: every lane's texel idx and its right neighbour idx + 1 lie
        // in the same row of the image (i + 1 < width), so each gathered
        // 8-byte pair lies inside the texel buffer; the scale of 4 makes
        // the i32 lanes texel indices.
        let (lo, hi) = unsafe {
            (
                _mm512_i32gather_epi64::<4>(_mm512_castsi512_si256(idx), base),
                _mm512_i32gather_epi64::<4>(_mm512_extracti64x4_epi64::<1>(idx), base),
            )
        };
        // lo holds lanes 0..8 as (left, right) dword pairs, hi lanes 8..16.
        let evens = _mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30);
        let odds = _mm512_setr_epi32(1, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23, 25, 27, 29, 31);
        let left = _mm512_permutex2var_epi32(lo, evens, hi);
        let right = _mm512_permutex2var_epi32(lo, odds, hi);
        (channels(left), channels(right))
    }

    /// The filtered texels at sixteen (s, t), as lanes.
    #[inline]
    #[target_feature(enable = "avx512f")]
    pub(super) fn sample(q: &LaneSampler, s: &[f32; WIDE], t: &[f32; WIDE]) -> [__m512; 4] {
        let (s, t) = (prepare(load(s), q.wrap_s), prepare(load(t), q.wrap_t));
        sample_prepared(q, s, t)
    }

    /// [`sample`] from prepared coordinates ([`prepare`]).
    #[inline]
    #[target_feature(enable = "avx512f")]
    fn sample_prepared(q: &LaneSampler, s: __m512, t: __m512) -> [__m512; 4] {
        let (w, h) = (q.image.width(), q.image.height());
        let width = _mm512_set1_epi32(w as i32);
        // j·width: a shift for the power-of-two widths (one cheap
        // instruction rather than a slow multiply), the same integer.
        let shift = _mm512_set1_epi32(w.trailing_zeros() as i32);
        let pow2 = w.is_power_of_two();
        let index = |i: __m512i, j: __m512i| {
            let row = if pow2 {
                _mm512_sllv_epi32(j, shift)
            } else {
                _mm512_mullo_epi32(j, width)
            };
            _mm512_add_epi32(row, i)
        };
        if !q.linear {
            let i = nearest(s, w, q.wrap_s);
            let j = nearest(t, h, q.wrap_t);
            return fetch(q, index(i, j));
        }
        let (i0, i1, a) = linear(s, w, q.wrap_s);
        let (j0, j1, b) = linear(t, h, q.wrap_t);
        let one = _mm512_set1_ps(1.0);
        let (na, nb) = (_mm512_sub_ps(one, a), _mm512_sub_ps(one, b));
        let w00 = _mm512_mul_ps(na, nb);
        let w10 = _mm512_mul_ps(a, nb);
        let w01 = _mm512_mul_ps(na, b);
        let w11 = _mm512_mul_ps(a, b);
        let adjacent = _mm512_cmpeq_epi32_mask(i1, _mm512_add_epi32(i0, _mm512_set1_epi32(1)));
        let ((t00, t10), (t01, t11)) = if adjacent == 0xFFFF {
            (fetch_pairs(q, index(i0, j0)), fetch_pairs(q, index(i0, j1)))
        } else {
            (
                (fetch(q, index(i0, j0)), fetch(q, index(i1, j0))),
                (fetch(q, index(i0, j1)), fetch(q, index(i1, j1))),
            )
        };
        std::array::from_fn(|k| {
            let sum = _mm512_add_ps(
                _mm512_add_ps(
                    _mm512_add_ps(_mm512_mul_ps(w00, t00[k]), _mm512_mul_ps(w10, t10[k])),
                    _mm512_mul_ps(w01, t01[k]),
                ),
                _mm512_mul_ps(w11, t11[k]),
            );
            // vminps returns its second operand (1) for a NaN sum.
            _mm512_min_ps(sum, one)
        })
    }

    /// `filter::lerp` of two levels' samples in sixteen lanes.
    #[inline]
    #[target_feature(enable = "avx512f")]
    pub(super) fn sample_two(
        first: &LaneSampler,
        second: &LaneSampler,
        weight: &[f32; WIDE],
        s: &[f32; WIDE],
        t: &[f32; WIDE],
    ) -> [__m512; 4] {
        // Levels of one texture share their wrap modes, so their prepared
        // coordinates.
        let (s, t) = (load(s), load(t));
        let (ps, pt) = (prepare(s, first.wrap_s), prepare(t, first.wrap_t));
        let a = sample_prepared(first, ps, pt);
        let b = if (second.wrap_s, second.wrap_t) == (first.wrap_s, first.wrap_t) {
            sample_prepared(second, ps, pt)
        } else {
            sample_prepared(second, prepare(s, second.wrap_s), prepare(t, second.wrap_t))
        };
        let f = load(weight);
        let one = _mm512_set1_ps(1.0);
        let nf = _mm512_sub_ps(one, f);
        std::array::from_fn(|k| {
            _mm512_min_ps(
                _mm512_add_ps(_mm512_mul_ps(nf, a[k]), _mm512_mul_ps(f, b[k])),
                one,
            )
        })
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::{EdgeWrap, LaneSampler, Rgba8Lanes, LANES};
    use std::arch::x86_64::*;

    #[inline]
    #[target_feature(enable = "avx2")]
    pub(super) fn store(v: [__m256; 4]) -> Rgba8Lanes {
        // SAFETY: [__m256; 4] and [[f32; 8]; 4] have the same size, and
        // every bit pattern is a valid value of both. (One transmute, not
        // `array::map`, whose closure is not always inlined.)
        unsafe { std::mem::transmute::<[__m256; 4], Rgba8Lanes>(v) }
    }

    #[inline]
    #[target_feature(enable = "avx2")]
    fn load(v: &[f32; LANES]) -> __m256 {
        // SAFETY: `v` is 8 readable floats; loadu has no alignment need.
        unsafe { _mm256_loadu_ps(v.as_ptr()) }
    }

    /// `wrap::floor` in each lane.
    #[inline]
    #[target_feature(enable = "avx2")]
    ///
    /// The rounding instruction gives the floor of every value, as
    /// `wrap::floor` does, but for −0, where it keeps the sign and
    /// `wrap::floor` gives +0: the difference cannot reach a texel index or
    /// weight (s − floor(s) is then ±0, which scales to index 0, and
    /// ±0 − ½ is −½ either way), which the tests check bit for bit.
    fn floor(x: __m256) -> __m256 {
        _mm256_round_ps::<{ _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC }>(x)
    }

    /// `wrap::frac01` in each lane.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn frac01(s: __m256) -> __m256 {
        let f = _mm256_sub_ps(s, floor(s));
        let ok = _mm256_and_ps(
            _mm256_cmp_ps::<_CMP_GE_OQ>(f, _mm256_setzero_ps()),
            _mm256_cmp_ps::<_CMP_LE_OQ>(f, _mm256_set1_ps(1.0)),
        );
        _mm256_and_ps(ok, f)
    }

    /// `x.max(lo).min(hi)` with NaN giving `lo`, as `wrap::clamp_nan_low`.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn clamp_nan_low(x: __m256, lo: f32, hi: f32) -> __m256 {
        // maxps returns its second operand when either is NaN.
        _mm256_min_ps(_mm256_max_ps(x, _mm256_set1_ps(lo)), _mm256_set1_ps(hi))
    }

    /// The GL_NEAREST index of each lane (`wrap::*_nearest`).
    #[inline]
    #[target_feature(enable = "avx2")]
    fn nearest(s: __m256, size: u32, wrap: EdgeWrap) -> __m256i {
        let n = size as f32;
        let ni = _mm256_set1_epi32(size as i32);
        match wrap {
            EdgeWrap::Repeat => {
                let i = _mm256_cvttps_epi32(_mm256_mul_ps(frac01(s), _mm256_set1_ps(n)));
                // i ≥ size (frac01 rounded up to 1): i − size.
                let over = _mm256_cmpgt_epi32(i, _mm256_sub_epi32(ni, _mm256_set1_epi32(1)));
                _mm256_sub_epi32(i, _mm256_and_si256(over, ni))
            }
            EdgeWrap::ClampToEdge => {
                let u = clamp_nan_low(_mm256_mul_ps(s, _mm256_set1_ps(n)), 0.5, n - 0.5);
                _mm256_min_epi32(_mm256_cvttps_epi32(u), _mm256_set1_epi32(size as i32 - 1))
            }
        }
    }

    /// The GL_LINEAR taps and weight of each lane (`wrap::*_linear`).
    #[inline]
    #[target_feature(enable = "avx2")]
    fn linear(s: __m256, size: u32, wrap: EdgeWrap) -> (__m256i, __m256i, __m256) {
        let n = size as f32;
        let ni = _mm256_set1_epi32(size as i32);
        let one = _mm256_set1_epi32(1);
        let u = match wrap {
            EdgeWrap::Repeat => _mm256_mul_ps(frac01(s), _mm256_set1_ps(n)),
            EdgeWrap::ClampToEdge => {
                clamp_nan_low(_mm256_mul_ps(s, _mm256_set1_ps(n)), 0.5, n - 0.5)
            }
        };
        let v = _mm256_sub_ps(u, _mm256_set1_ps(0.5));
        let fl = floor(v);
        let alpha = _mm256_sub_ps(v, fl);
        let i0 = _mm256_cvttps_epi32(fl);
        match wrap {
            EdgeWrap::Repeat => {
                // i0 in [−1, n − 1]: add n where negative; i1 wraps to 0.
                let neg = _mm256_cmpgt_epi32(_mm256_setzero_si256(), i0);
                let i0 = _mm256_add_epi32(i0, _mm256_and_si256(neg, ni));
                let i1 = _mm256_add_epi32(i0, one);
                let i1 = _mm256_andnot_si256(_mm256_cmpeq_epi32(i1, ni), i1);
                (i0, i1, alpha)
            }
            EdgeWrap::ClampToEdge => {
                let last = _mm256_sub_epi32(ni, one);
                let i0 = _mm256_min_epi32(_mm256_max_epi32(i0, _mm256_setzero_si256()), last);
                (i0, _mm256_min_epi32(_mm256_add_epi32(i0, one), last), alpha)
            }
        }
    }

    /// The texels at row-major indices `idx`, each component as c/255.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn fetch(q: &LaneSampler, idx: __m256i) -> [__m256; 4] {
        let base = q.image.texels().as_ptr() as *const i32;
        // SAFETY: every lane of `idx` is j·width + i with i < width and
        // j < height (the wrap functions above keep them in range), so each
        // gathered i32 lies inside the image's texel buffer.
        let texels = unsafe { _mm256_i32gather_epi32::<4>(base, idx) };
        channels(texels)
    }

    /// The texels at row-major indices `idx` and `idx + 1` (horizontal
    /// neighbours), each component as c/255: one 64-bit gather per four
    /// lanes instead of two 32-bit gathers per eight.
    ///
    /// Every lane's `idx` must be j·width + i with i + 1 < width.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn fetch_pairs(q: &LaneSampler, idx: __m256i) -> ([__m256; 4], [__m256; 4]) {
        let base = q.image.texels().as_ptr() as *const i64;
        // SAFETY: every lane's texel idx and its right neighbour idx + 1 lie
        // in the same row of the image (i + 1 < width), so each gathered
        // 8-byte pair lies inside the texel buffer; the scale of 4 makes
        // the i32 lanes texel indices.
        let (lo, hi) = unsafe {
            (
                _mm256_i32gather_epi64::<4>(base, _mm256_castsi256_si128(idx)),
                _mm256_i32gather_epi64::<4>(base, _mm256_extracti128_si256::<1>(idx)),
            )
        };
        // Each half holds (left, right) pairs: even dwords first, then odd.
        let split = _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7);
        let (lo, hi) = (
            _mm256_permutevar8x32_epi32(lo, split),
            _mm256_permutevar8x32_epi32(hi, split),
        );
        let left = _mm256_permute2x128_si256::<0x20>(lo, hi);
        let right = _mm256_permute2x128_si256::<0x31>(lo, hi);
        (channels(left), channels(right))
    }

    /// Packed RGBA8 texels as four lanes of c/255.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn channels(texels: __m256i) -> [__m256; 4] {
        let mask = _mm256_set1_epi32(0xFF);
        let scale = _mm256_set1_ps(1.0 / 255.0);
        let channel = |c: __m256i| _mm256_mul_ps(_mm256_cvtepi32_ps(c), scale);
        [
            channel(_mm256_and_si256(texels, mask)),
            channel(_mm256_and_si256(_mm256_srli_epi32::<8>(texels), mask)),
            channel(_mm256_and_si256(_mm256_srli_epi32::<16>(texels), mask)),
            channel(_mm256_srli_epi32::<24>(texels)),
        ]
    }

    /// The filtered texels at eight (s, t), as lanes.
    #[inline]
    #[target_feature(enable = "avx2")]
    pub(super) fn sample(q: &LaneSampler, s: &[f32; LANES], t: &[f32; LANES]) -> [__m256; 4] {
        let (w, h) = (q.image.width(), q.image.height());
        let (s, t) = (load(s), load(t));
        let width = _mm256_set1_epi32(w as i32);
        // j·width, a shift for the power-of-two widths (as in AVX-512).
        let shift = _mm256_set1_epi32(w.trailing_zeros() as i32);
        let pow2 = w.is_power_of_two();
        let index = |i: __m256i, j: __m256i| {
            let row = if pow2 {
                _mm256_sllv_epi32(j, shift)
            } else {
                _mm256_mullo_epi32(j, width)
            };
            _mm256_add_epi32(row, i)
        };
        if !q.linear {
            let i = nearest(s, w, q.wrap_s);
            let j = nearest(t, h, q.wrap_t);
            return fetch(q, index(i, j));
        }
        let (i0, i1, a) = linear(s, w, q.wrap_s);
        let (j0, j1, b) = linear(t, h, q.wrap_t);
        let one = _mm256_set1_ps(1.0);
        let (na, nb) = (_mm256_sub_ps(one, a), _mm256_sub_ps(one, b));
        let w00 = _mm256_mul_ps(na, nb);
        let w10 = _mm256_mul_ps(a, nb);
        let w01 = _mm256_mul_ps(na, b);
        let w11 = _mm256_mul_ps(a, b);
        // Where every lane's right tap is its left tap's neighbour (all but
        // the lanes at a wrap or clamp edge), two 64-bit gathers fetch both.
        let adjacent = _mm256_cmpeq_epi32(i1, _mm256_add_epi32(i0, _mm256_set1_epi32(1)));
        let ((t00, t10), (t01, t11)) = if _mm256_movemask_epi8(adjacent) == -1 {
            (fetch_pairs(q, index(i0, j0)), fetch_pairs(q, index(i0, j1)))
        } else {
            (
                (fetch(q, index(i0, j0)), fetch(q, index(i1, j0))),
                (fetch(q, index(i0, j1)), fetch(q, index(i1, j1))),
            )
        };
        std::array::from_fn(|k| {
            let sum = _mm256_add_ps(
                _mm256_add_ps(
                    _mm256_add_ps(_mm256_mul_ps(w00, t00[k]), _mm256_mul_ps(w10, t10[k])),
                    _mm256_mul_ps(w01, t01[k]),
                ),
                _mm256_mul_ps(w11, t11[k]),
            );
            // minps returns its second operand (1) for a NaN sum, as
            // f32::min does.
            _mm256_min_ps(sum, one)
        })
    }

    /// `filter::lerp` of two levels' samples in lanes.
    #[inline]
    #[target_feature(enable = "avx2")]
    pub(super) fn sample_two(
        first: &LaneSampler,
        second: &LaneSampler,
        weight: &[f32; LANES],
        s: &[f32; LANES],
        t: &[f32; LANES],
    ) -> [__m256; 4] {
        let a = sample(first, s, t);
        let b = sample(second, s, t);
        let f = load(weight);
        let one = _mm256_set1_ps(1.0);
        let nf = _mm256_sub_ps(one, f);
        std::array::from_fn(|k| {
            _mm256_min_ps(
                _mm256_add_ps(_mm256_mul_ps(nf, a[k]), _mm256_mul_ps(f, b[k])),
                one,
            )
        })
    }
}

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use super::*;
    use crate::texture::filter::{border_texel, image_filter, lerp};
    use crate::texture::quad::tests::image;
    use crate::texture::{BaseFormat, Wrap};

    const SPECIALS: [f32; 16] = [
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
        -8_388_609.0,
    ];

    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            self.0
        }
        fn coordinate(&mut self) -> f32 {
            let r = self.next();
            if r.is_multiple_of(7) {
                SPECIALS[(r / 7) as usize % SPECIALS.len()]
            } else {
                ((r >> 11) as f64 / (1u64 << 53) as f64 * 6.0 - 2.5) as f32
            }
        }
        fn lanes(&mut self) -> [f32; LANES] {
            std::array::from_fn(|_| self.coordinate())
        }
    }

    fn bits(c: [f32; 4]) -> [u32; 4] {
        c.map(f32::to_bits)
    }

    fn lane(v: &Rgba8Lanes, k: usize) -> [f32; 4] {
        std::array::from_fn(|c| v[c][k])
    }

    /// Every lane equals the scalar filter (GL 1.5 §3.8.7–3.8.8) bit for
    /// bit: sizes from 1x1 to 16384 wide, both border-free wrap modes on
    /// each axis, nearest and linear, random and special coordinates.
    #[test]
    fn lanes_equal_the_scalar_filters_bit_for_bit() {
        if !available() {
            eprintln!("SKIPPED: no AVX2 on this CPU");
            return;
        }
        let mut rng = Rng(0x2545_F491_4F6C_DD1D);
        for (w, h) in [
            (1, 1),
            (3, 2),
            (4, 4),
            (64, 5),
            (256, 256),
            (1000, 7),
            (16384, 2),
        ] {
            let img = image(w, h);
            for ws in [Wrap::Repeat, Wrap::ClampToEdge] {
                for wt in [Wrap::Repeat, Wrap::ClampToEdge] {
                    for linear in [false, true] {
                        let sampler = Sampler {
                            wrap_s: ws,
                            wrap_t: wt,
                            ..Sampler::default()
                        };
                        let q = LaneSampler::new(&img, &sampler, linear, Isa::Avx2).unwrap();
                        let scalar = image_filter(linear, &sampler);
                        let border = border_texel(BaseFormat::Rgba, sampler.border_color);
                        for round in 0..300 {
                            let (s, t) = (rng.lanes(), rng.lanes());
                            let got = q.sample(&s, &t);
                            for k in 0..LANES {
                                let want = scalar(&img, &border, s[k], t[k]);
                                assert_eq!(
                                    bits(lane(&got, k)),
                                    bits(want),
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

    /// The two-level blend equals `filter::lerp` of the scalar filters.
    #[test]
    fn two_level_blend_equals_the_scalar_lerp() {
        if !available() {
            eprintln!("SKIPPED: no AVX2 on this CPU");
            return;
        }
        let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
        let (a, b) = (image(64, 32), image(32, 16));
        let sampler = Sampler::default();
        let border = border_texel(BaseFormat::Rgba, sampler.border_color);
        for linear in [false, true] {
            let (qa, qb) = (
                LaneSampler::new(&a, &sampler, linear, Isa::Avx2).unwrap(),
                LaneSampler::new(&b, &sampler, linear, Isa::Avx2).unwrap(),
            );
            let scalar = image_filter(linear, &sampler);
            for _ in 0..500 {
                let (s, t) = (rng.lanes(), rng.lanes());
                let weight: [f32; LANES] =
                    std::array::from_fn(|_| (rng.next() >> 40) as f32 / (1u64 << 24) as f32);
                let got = LaneSampler::sample_two(&qa, &qb, &weight, &s, &t);
                for k in 0..LANES {
                    let want = lerp(
                        scalar(&a, &border, s[k], t[k]),
                        scalar(&b, &border, s[k], t[k]),
                        weight[k],
                    );
                    assert_eq!(bits(lane(&got, k)), bits(want), "s={} t={}", s[k], t[k]);
                }
            }
        }
    }

    /// The wide calls (AVX-512 where the CPU has it) equal the scalar
    /// filters bit for bit, single level and two levels.
    #[test]
    fn wide_lanes_equal_the_scalar_filters_bit_for_bit() {
        if !available() {
            eprintln!("SKIPPED: no AVX2 on this CPU");
            return;
        }
        let mut rng = Rng(0xD1B5_4A32_D192_ED03);
        let wide16 = |r: &mut Rng| -> [f32; WIDE] { std::array::from_fn(|_| r.coordinate()) };
        for isa in [Isa::Avx2, Isa::Avx512] {
            if !isa.is_supported() {
                continue;
            }
            for (w, h) in [(1, 1), (3, 2), (64, 5), (256, 256), (16384, 2)] {
                let (img, coarse) = (image(w, h), image((w / 2).max(1), (h / 2).max(1)));
                for ws in [Wrap::Repeat, Wrap::ClampToEdge] {
                    for wt in [Wrap::Repeat, Wrap::ClampToEdge] {
                        for linear in [false, true] {
                            let sampler = Sampler {
                                wrap_s: ws,
                                wrap_t: wt,
                                ..Sampler::default()
                            };
                            let q = LaneSampler::new(&img, &sampler, linear, isa).unwrap();
                            let qc = LaneSampler::new(&coarse, &sampler, linear, isa).unwrap();
                            let scalar = image_filter(linear, &sampler);
                            let border = border_texel(BaseFormat::Rgba, sampler.border_color);
                            for _ in 0..200 {
                                let (s, t) = (wide16(&mut rng), wide16(&mut rng));
                                let weight: [f32; WIDE] = std::array::from_fn(|_| {
                                    (rng.next() >> 40) as f32 / (1u64 << 24) as f32
                                });
                                let one = q.sample_wide(&s, &t);
                                let two = LaneSampler::sample_two_wide(&q, &qc, &weight, &s, &t);
                                for k in 0..WIDE {
                                    let a = scalar(&img, &border, s[k], t[k]);
                                    let b = scalar(&coarse, &border, s[k], t[k]);
                                    let got1: [f32; 4] = std::array::from_fn(|c| one[c][k]);
                                    let got2: [f32; 4] = std::array::from_fn(|c| two[c][k]);
                                    let ctx = format!(
                                        "{isa:?} {w}x{h} {ws:?}/{wt:?} linear={linear} s={} t={}",
                                        s[k], t[k]
                                    );
                                    assert_eq!(bits(got1), bits(a), "{ctx}");
                                    assert_eq!(bits(got2), bits(lerp(a, b, weight[k])), "{ctx}");
                                }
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
            assert!(LaneSampler::new(&img, &sampler, true, Isa::Avx2).is_none());
            let plain = Sampler::default();
            assert!(LaneSampler::new(&img, &plain, true, Isa::Baseline).is_none());
        }
    }
}
