//! The level of detail (GL 1.5 §3.8.8): from the screen-space derivatives
//! of a fragment's texture coordinates to the scale factor ρ and λ = log2 ρ.

/// GL_MAX_TEXTURE_LOD_BIAS: the sum of the texture object's and the texture
/// unit's biases is clamped to ± this (GL 1.5 equation 3.16).
pub const MAX_LOD_BIAS: f32 = (super::object::MAX_LEVELS - 1) as f32;

/// The unit bias to hand to the texture so that, once the texture object's
/// own `object_bias` is added, the sum is the spec's
/// clamp(object + unit, −MAX_LOD_BIAS, MAX_LOD_BIAS).
#[inline]
pub fn clamped_unit_bias(unit_bias: f32, object_bias: f32) -> f32 {
    (unit_bias + object_bias).clamp(-MAX_LOD_BIAS, MAX_LOD_BIAS) - object_bias
}

/// The screen-space derivatives of (s, t), after the projective divide, at
/// a fragment: how far the fragment's footprint reaches in the texture.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Derivatives {
    /// ∂s/∂x.
    pub ds_dx: f32,
    /// ∂t/∂x.
    pub dt_dx: f32,
    /// ∂s/∂y.
    pub ds_dy: f32,
    /// ∂t/∂y.
    pub dt_dy: f32,
}

impl Derivatives {
    /// The derivatives of a 2x2 quad from its four values of s and t
    /// (pixel i at (i & 1, i >> 1)): the differences along its bottom row
    /// and its left column, as GL implementations take them.
    #[inline]
    pub fn from_quad(s: &[f32; 4], t: &[f32; 4]) -> Derivatives {
        Derivatives {
            ds_dx: s[1] - s[0],
            dt_dx: t[1] - t[0],
            ds_dy: s[2] - s[0],
            dt_dy: t[2] - t[0],
        }
    }

    /// The derivatives in texels of a `width` x `height` image:
    /// (∂u/∂x, ∂v/∂x, ∂u/∂y, ∂v/∂y) with u = s·width, v = t·height.
    #[inline]
    pub fn in_texels(&self, width: f32, height: f32) -> [f32; 4] {
        [
            self.ds_dx * width,
            self.dt_dx * height,
            self.ds_dy * width,
            self.dt_dy * height,
        ]
    }
}

/// ρ of GL 1.5 equation 3.18, exactly: the larger of the lengths of the
/// texel-space derivative vectors along x and along y (not the max-of-abs
/// approximation the spec also allows).
#[inline]
pub fn rho(d: &Derivatives, width: f32, height: f32) -> f32 {
    let [dudx, dvdx, dudy, dvdy] = d.in_texels(width, height);
    let rx = (dudx * dudx + dvdx * dvdx).sqrt();
    let ry = (dudy * dudy + dvdy * dvdy).sqrt();
    rx.max(ry)
}

/// λ = log2 ρ (GL 1.5 equation 3.17), before biases and clamping. ρ = 0
/// (constant coordinates) gives −∞, which magnifies.
///
/// Computed as [`log2`]`(√max(|∂x|², |∂y|²))`: one square root (an
/// instruction, not a library call) rather than [`rho`]'s two, which is
/// the same ρ bit for bit (the rounded square root is monotonic, so the
/// larger square has the larger root; `max` returns the non-NaN operand
/// in both forms), and the logarithm written here rather than libm's.
#[inline]
pub fn lambda(d: &Derivatives, width: f32, height: f32) -> f32 {
    let [dudx, dvdx, dudy, dvdy] = d.in_texels(width, height);
    log2(
        (dudx * dudx + dvdx * dvdx)
            .max(dudy * dudy + dvdy * dvdy)
            .sqrt(),
    )
}

/// log2 x rounded to f32: −∞ for ±0, +∞ for +∞, NaN for NaN and
/// negative x; for positive finite x (denormals included), the exact
/// value up to a relative error of 2⁻³⁴ before the one rounding to f32,
/// so correctly rounded but for values within 2⁻³⁴ of a rounding
/// boundary, and exact at powers of two (x = 2ᵏ gives k). Against
/// glibc's `log2f` (which errs by up to 0.75 ulp), over every positive
/// finite f32: they differ on 313 553 of 2 139 095 039 inputs (0.015 %),
/// by one ulp, and glibc's is the nearer to the exact value on 3 of them
/// (`log2_against_libm_exhaustively`).
///
/// In f64: x = 2ᵏ·z with z in [0.71875, 1.4375), split into 32 intervals
/// by the leading mantissa bits of z; each has a short reciprocal 1/c of
/// its centre (1 for the interval starting at 1) with log2 c tabulated,
/// so that r = z/c − 1 is exact, |r| ≤ 1/32, and log2 x = k + log2 c +
/// log2(1 + r), the last by its Taylor polynomial of degree 7
/// (truncation error ≤ |r|⁷/8 ≈ 2⁻³⁸ relative; the f64 roundings where
/// log2 c and log2(1 + r) nearly cancel, just below x = 2ᵏ, bring the
/// bound to 2⁻³⁴, which the tests check).
///
/// Written without branches, so that a loop of it over lanes vectorises
/// (the table lookup becoming a gather): the same operations on every
/// input, the special inputs replaced by a harmless 1 and their results
/// selected at the end.
#[inline(always)]
pub fn log2(x: f32) -> f32 {
    let normal = x > 0.0 && x < f32::INFINITY;
    let special = if x == 0.0 {
        f32::NEG_INFINITY
    } else if x == f32::INFINITY {
        f32::INFINITY
    } else {
        f32::NAN
    };
    // Exact, denormals becoming normal f64 values.
    let y = if normal { x } else { 1.0 };
    let bits = (y as f64).to_bits();
    let tmp = bits.wrapping_sub(LOG2_OFF);
    let i = ((tmp >> 47) & 31) as usize;
    let k = (tmp as i64) >> 52;
    let z = f64::from_bits(bits.wrapping_sub(tmp & (0xfff << 52)));
    let (invc, logc) = LOG2_TABLE[i];
    // z has 24 significant bits and invc at most 21: the product is exact,
    // and so is the difference from 1 (Sterbenz).
    let r = z * invc - 1.0;
    // log2(1 + r) = (r − r²/2 + r³/3 − … + r⁷/7) / ln 2, by Estrin.
    let r2 = r * r;
    let a = C[0] + C[1] * r;
    let b = C[2] + C[3] * r;
    let c = C[4] + C[5] * r;
    let p = r * (a + r2 * (b + r2 * (c + r2 * C[6])));
    let v = ((logc + k as f64) + p) as f32;
    if normal {
        v
    } else {
        special
    }
}

/// λ = log2 ρ ([`lambda`], bit for bit) of `Q` quads at once, from their
/// coordinates in quad-major lanes (quad k's pixel i at lane 4k + i, pixel
/// i at (i & 1, i >> 1), as [`Derivatives::from_quad`] takes them), over a
/// `width` x `height` base level: written as plain loops over the quads so
/// that they run in SIMD lanes.
///
/// `isa` chooses the logarithm's kernel: with AVX-512, sixteen quads' log2
/// in one AVX-512 kernel ([`log2_16`]); every kernel gives the same bits.
#[inline(always)]
pub fn lambda_quads<const Q: usize>(
    s: &[f32],
    t: &[f32],
    width: f32,
    height: f32,
    isa: crate::cpu::Isa,
) -> [f32; Q] {
    #[cfg(target_arch = "x86_64")]
    if Q == 16
        && isa == crate::cpu::Isa::Avx512
        && isa.is_supported()
        && s.len() >= 64
        && t.len() >= 64
    {
        let (s, t): (&[f32; 64], &[f32; 64]) = (
            s[..64].try_into().expect("64 lanes"),
            t[..64].try_into().expect("64 lanes"),
        );
        // SAFETY: the CPU supports AVX-512 (checked just above).
        let l = unsafe { log2_16(&rho_16(s, t, width, height)) };
        let mut out = [0.0f32; Q];
        out.copy_from_slice(&l);
        return out;
    }
    // A plain loop rather than `std::array::from_fn`, whose closure is not
    // inlined into the callers' per-instruction-set functions.
    let mut rho = [0.0f32; Q];
    for (k, o) in rho.iter_mut().enumerate() {
        let d = Derivatives {
            ds_dx: s[4 * k + 1] - s[4 * k],
            dt_dx: t[4 * k + 1] - t[4 * k],
            ds_dy: s[4 * k + 2] - s[4 * k],
            dt_dy: t[4 * k + 2] - t[4 * k],
        };
        let [dudx, dvdx, dudy, dvdy] = d.in_texels(width, height);
        *o = (dudx * dudx + dvdx * dvdx)
            .max(dudy * dudy + dvdy * dvdy)
            .sqrt();
    }
    #[cfg(target_arch = "x86_64")]
    if Q == 16 && isa == crate::cpu::Isa::Avx512 && isa.is_supported() {
        let x: &[f32; 16] = rho[..].try_into().expect("16 lanes");
        // SAFETY: the CPU supports AVX-512 (checked just above).
        let l = unsafe { log2_16(x) };
        let mut out = [0.0f32; Q];
        out.copy_from_slice(&l);
        return out;
    }
    let _ = isa;
    let mut out = [0.0f32; Q];
    for (o, &r) in out.iter_mut().zip(&rho) {
        *o = log2(r);
    }
    out
}

/// ρ of sixteen quads ([`lambda_quads`]' loop, bit for bit) in AVX-512
/// lanes, from their 64 coordinates in quad-major lanes: each quad's
/// pixels 0, 1 and 2 picked out by two-register permutes, then the same
/// differences, products, sums, `f32::max` (the non-NaN operand) and
/// square root.
///
/// # Safety
/// The CPU must support AVX-512 F.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
pub unsafe fn rho_16(s: &[f32; 64], t: &[f32; 64], width: f32, height: f32) -> [f32; 16] {
    use std::arch::x86_64::*;
    // Pixel i of every quad: lanes 4k + i of the 64, quads 0–7 from the
    // first two registers into lanes 0–7, quads 8–15 from the last two
    // into lanes 8–15.
    let pixel = |v: &[f32; 64], i: i32| -> __m512 {
        // SAFETY: `v` is 64 readable floats; loadu needs no alignment.
        let z: [__m512; 4] =
            std::array::from_fn(|k| unsafe { _mm512_loadu_ps(v.as_ptr().add(16 * k)) });
        let idx = _mm512_setr_epi32(
            i,
            4 + i,
            8 + i,
            12 + i,
            16 + i,
            20 + i,
            24 + i,
            28 + i,
            i,
            4 + i,
            8 + i,
            12 + i,
            16 + i,
            20 + i,
            24 + i,
            28 + i,
        );
        let lo = _mm512_permutex2var_ps(z[0], idx, z[1]);
        let hi = _mm512_permutex2var_ps(z[2], idx, z[3]);
        _mm512_mask_blend_ps(0xFF00, lo, hi)
    };
    let (s0, s1, s2) = (pixel(s, 0), pixel(s, 1), pixel(s, 2));
    let (t0, t1, t2) = (pixel(t, 0), pixel(t, 1), pixel(t, 2));
    let (w, h) = (_mm512_set1_ps(width), _mm512_set1_ps(height));
    let dudx = _mm512_mul_ps(_mm512_sub_ps(s1, s0), w);
    let dvdx = _mm512_mul_ps(_mm512_sub_ps(t1, t0), h);
    let dudy = _mm512_mul_ps(_mm512_sub_ps(s2, s0), w);
    let dvdy = _mm512_mul_ps(_mm512_sub_ps(t2, t0), h);
    let x = _mm512_add_ps(_mm512_mul_ps(dudx, dudx), _mm512_mul_ps(dvdx, dvdx));
    let y = _mm512_add_ps(_mm512_mul_ps(dudy, dudy), _mm512_mul_ps(dvdy, dvdy));
    // x.max(y): vmaxps gives its second operand when either is NaN, so y
    // where x is NaN; x where y is NaN, as f32::max.
    let m = _mm512_max_ps(x, y);
    let m = _mm512_mask_mov_ps(m, _mm512_cmp_ps_mask::<_CMP_UNORD_Q>(y, y), x);
    let r = _mm512_sqrt_ps(m);
    // SAFETY: __m512 and [f32; 16] have the same size, and every bit
    // pattern is a valid value of both.
    unsafe { std::mem::transmute::<__m512, [f32; 16]>(r) }
}

/// [`log2`] of sixteen values in one AVX-512 kernel: the same f64
/// operations in the same order (no fused multiply-add), the table read by
/// two-register permutes; equal to [`log2`] bit for bit (tested).
///
/// # Safety
/// The CPU must support AVX-512 F and DQ.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq")]
pub unsafe fn log2_16(x: &[f32; 16]) -> [f32; 16] {
    use std::arch::x86_64::*;
    // SAFETY: `x` is 16 readable floats; loadu needs no alignment.
    let v = unsafe { _mm512_loadu_ps(x.as_ptr()) };
    let normal = _mm512_cmp_ps_mask::<_CMP_GT_OQ>(v, _mm512_setzero_ps())
        & _mm512_cmp_ps_mask::<_CMP_LT_OQ>(v, _mm512_set1_ps(f32::INFINITY));
    let zero = _mm512_cmp_ps_mask::<_CMP_EQ_OQ>(v, _mm512_setzero_ps());
    let inf = _mm512_cmp_ps_mask::<_CMP_EQ_OQ>(v, _mm512_set1_ps(f32::INFINITY));
    let special = _mm512_mask_blend_ps(
        inf,
        _mm512_mask_blend_ps(
            zero,
            _mm512_set1_ps(f32::NAN),
            _mm512_set1_ps(f32::NEG_INFINITY),
        ),
        _mm512_set1_ps(f32::INFINITY),
    );
    let y = _mm512_mask_blend_ps(normal, _mm512_set1_ps(1.0), v);
    let table = |column: usize| -> [__m512d; 4] {
        std::array::from_fn(|q| {
            let e: [f64; 8] = std::array::from_fn(|j| {
                let (invc, logc) = LOG2_TABLE[8 * q + j];
                if column == 0 {
                    invc
                } else {
                    logc
                }
            });
            // SAFETY: `e` is 8 readable f64.
            unsafe { _mm512_loadu_pd(e.as_ptr()) }
        })
    };
    let (invc_t, logc_t) = (table(0), table(1));
    let lookup = |t: &[__m512d; 4], i: __m512i| {
        let lo = _mm512_permutex2var_pd(t[0], i, t[1]);
        let hi = _mm512_permutex2var_pd(t[2], i, t[3]);
        _mm512_mask_blend_pd(_mm512_test_epi64_mask(i, _mm512_set1_epi64(16)), lo, hi)
    };
    let c = |k: usize| _mm512_set1_pd(C[k]);
    let one = _mm512_set1_pd(1.0);
    let half = |h: __m256| -> __m256 {
        let d = _mm512_cvtps_pd(h);
        let bits = _mm512_castpd_si512(d);
        let tmp = _mm512_sub_epi64(bits, _mm512_set1_epi64(LOG2_OFF as i64));
        let i = _mm512_and_si512(_mm512_srli_epi64::<47>(tmp), _mm512_set1_epi64(31));
        let k = _mm512_srai_epi64::<52>(tmp);
        let z = _mm512_castsi512_pd(_mm512_sub_epi64(
            bits,
            _mm512_and_si512(tmp, _mm512_set1_epi64(0xfff << 52)),
        ));
        let (invc, logc) = (lookup(&invc_t, i), lookup(&logc_t, i));
        let r = _mm512_sub_pd(_mm512_mul_pd(z, invc), one);
        let r2 = _mm512_mul_pd(r, r);
        let a = _mm512_add_pd(c(0), _mm512_mul_pd(c(1), r));
        let b = _mm512_add_pd(c(2), _mm512_mul_pd(c(3), r));
        let cc = _mm512_add_pd(c(4), _mm512_mul_pd(c(5), r));
        let inner = _mm512_add_pd(cc, _mm512_mul_pd(r2, c(6)));
        let inner = _mm512_add_pd(b, _mm512_mul_pd(r2, inner));
        let p = _mm512_mul_pd(r, _mm512_add_pd(a, _mm512_mul_pd(r2, inner)));
        let v = _mm512_add_pd(_mm512_add_pd(logc, _mm512_cvtepi64_pd(k)), p);
        _mm512_cvtpd_ps(v)
    };
    let lo = half(_mm512_castps512_ps256(y));
    let hi = half(_mm256_castpd_ps(_mm512_extractf64x4_pd::<1>(
        _mm512_castps_pd(y),
    )));
    let both = _mm512_insertf32x8::<1>(_mm512_castps256_ps512(lo), hi);
    let out = _mm512_mask_blend_ps(normal, special, both);
    // SAFETY: __m512 and [f32; 16] have the same size, and every bit
    // pattern is a valid value of both.
    unsafe { std::mem::transmute::<__m512, [f32; 16]>(out) }
}

/// The bits of the start of z's range in [`log2`], 0.71875.
const LOG2_OFF: u64 = 0x3fe7_0000_0000_0000;

/// The Taylor coefficients of log2(1 + r) = Σ (−1)ⁿ⁺¹ rⁿ / (n ln 2),
/// n = 1..7.
const C: [f64; 7] = {
    let l = std::f64::consts::LOG2_E;
    [l, -l / 2.0, l / 3.0, -l / 4.0, l / 5.0, -l / 6.0, l / 7.0]
};

/// Per interval of z in [`log2`]: (1/c with at most 21 significant
/// bits, log2 c = −log2(1/c)).
#[allow(clippy::excessive_precision)]
const LOG2_TABLE: [(f64, f64); 32] = [
    (1.3763446807861328, -0.4608418123289433), // [0.71875, 0.734375)
    (1.3473682403564453, -0.430144198188557),  // [0.734375, 0.75)
    (1.3195877075195312, -0.4000872438041952), // [0.75, 0.765625)
    (1.292928695678711, -0.37064271348746436), // [0.765625, 0.78125)
    (1.2673263549804688, -0.34178808729151405), // [0.78125, 0.796875)
    (1.2427177429199219, -0.31349865589895876), // [0.796875, 0.8125)
    (1.2190475463867188, -0.28575439634254934), // [0.8125, 0.828125)
    (1.1962623596191406, -0.25853383051621337), // [0.828125, 0.84375)
    (1.1743125915527344, -0.23181649214043396), // [0.84375, 0.859375)
    (1.1531524658203125, -0.20558327373638344), // [0.859375, 0.875)
    (1.1327438354492188, -0.17982163952396474), // [0.875, 0.890625)
    (1.1130428314208984, -0.1545091106399582), // [0.890625, 0.90625)
    (1.0940170288085938, -0.12963519442526747), // [0.90625, 0.921875)
    (1.0756301879882812, -0.10518215070072849), // [0.921875, 0.9375)
    (1.057851791381836, -0.0811375151493068),  // [0.9375, 0.953125)
    (1.0406513214111328, -0.05748676303225268), // [0.953125, 0.96875)
    (1.0240001678466797, -0.03421595181403851), // [0.96875, 0.984375)
    (1.00787353515625, -0.01131462529706668),  // [0.984375, 1.0)
    (1.0, -0.0),                               // [1.0, 1.03125)
    (0.9552240371704102, 0.06608895398164688), // [1.03125, 1.0625)
    (0.9275360107421875, 0.10852480074351178), // [1.0625, 1.09375)
    (0.9014081954956055, 0.1497475279635357),  // [1.09375, 1.125)
    (0.8767127990722656, 0.18982378495829594), // [1.125, 1.15625)
    (0.8533334732055664, 0.2288184540197553),  // [1.15625, 1.1875)
    (0.8311691284179688, 0.26678602474704105), // [1.1875, 1.21875)
    (0.8101263046264648, 0.3037812426273089),  // [1.21875, 1.25)
    (0.7901229858398438, 0.3398508627981353),  // [1.25, 1.28125)
    (0.7710847854614258, 0.3750385929317454),  // [1.28125, 1.3125)
    (0.7529411315917969, 0.4093910221290297),  // [1.3125, 1.34375)
    (0.7356319427490234, 0.4429439688010957),  // [1.34375, 1.375)
    (0.7191009521484375, 0.47573377493174046), // [1.375, 1.40625)
    (0.7032966613769531, 0.5077947261900243),  // [1.40625, 1.4375)
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rho_is_the_longer_derivative_vector_per_eq_3_18() {
        // 45° rotation, 2 texels per pixel: ρ = 2 exactly (max-of-abs
        // would say 2·cos 45° ≈ 1.41).
        let c = std::f32::consts::FRAC_1_SQRT_2;
        let d = Derivatives {
            ds_dx: 2.0 * c / 64.0,
            dt_dx: 2.0 * c / 64.0,
            ds_dy: -2.0 * c / 64.0,
            dt_dy: 2.0 * c / 64.0,
        };
        assert!((rho(&d, 64.0, 64.0) - 2.0).abs() < 1e-6);
        assert!((lambda(&d, 64.0, 64.0) - 1.0).abs() < 1e-6);
        // Anisotropic: x stretches 8 texels, y 1: ρ = 8.
        let d = Derivatives {
            ds_dx: 8.0 / 32.0,
            dt_dx: 0.0,
            ds_dy: 0.0,
            dt_dy: 1.0 / 16.0,
        };
        assert_eq!(rho(&d, 32.0, 16.0), 8.0);
        assert_eq!(lambda(&Derivatives::default(), 4.0, 4.0), f32::NEG_INFINITY);
    }

    /// The AVX-512 log2 and the per-quad λ on every instruction set equal
    /// the scalar forms bit for bit, on random, special and denormal
    /// inputs.
    #[test]
    fn lane_forms_equal_the_scalar_forms() {
        let mut x = 0x1234_5678_9ABC_DEF0u64;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        let specials = [
            0.0,
            -0.0,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            -1.0,
            f32::MIN_POSITIVE,
            1e-45,
            f32::MAX,
            1.0,
            2.0,
            0.5,
        ];
        #[cfg(target_arch = "x86_64")]
        if crate::cpu::Isa::Avx512.is_supported() {
            for _ in 0..20_000 {
                let x: [f32; 16] = std::array::from_fn(|k| {
                    let r = next();
                    if k % 5 == 0 {
                        specials[(r % specials.len() as u64) as usize]
                    } else {
                        f32::from_bits(r as u32)
                    }
                });
                // SAFETY: the CPU supports AVX-512 (checked above).
                let got = unsafe { log2_16(&x) };
                for k in 0..16 {
                    let want = log2(x[k]);
                    assert!(
                        got[k].to_bits() == want.to_bits() || (got[k].is_nan() && want.is_nan()),
                        "{} → {} vs {want}",
                        x[k],
                        got[k]
                    );
                }
            }
        }
        for _ in 0..20_000 {
            let mut lane = || {
                let r = next();
                if r % 11 == 0 {
                    specials[(r / 11) as usize % specials.len()]
                } else {
                    ((r >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0) as f32
                        * [1e-6f32, 1e-2, 1.0, 1e3][(r % 4) as usize]
                }
            };
            let s: [f32; 16] = std::array::from_fn(|_| lane());
            let t: [f32; 16] = std::array::from_fn(|_| lane());
            let got = lambda_quads::<4>(&s, &t, 256.0, 64.0, crate::cpu::Isa::Baseline);
            let s16: [f32; 64] = std::array::from_fn(|i| s[i % 16] * (1.0 + (i / 16) as f32));
            let t16: [f32; 64] = std::array::from_fn(|i| t[i % 16] * (1.0 + (i / 16) as f32));
            let base = lambda_quads::<16>(&s16, &t16, 256.0, 64.0, crate::cpu::Isa::Baseline);
            for isa in [crate::cpu::Isa::Avx2, crate::cpu::Isa::Avx512] {
                if isa.is_supported() {
                    let wide = lambda_quads::<16>(&s16, &t16, 256.0, 64.0, isa);
                    for k in 0..16 {
                        assert!(
                            wide[k].to_bits() == base[k].to_bits()
                                || (wide[k].is_nan() && base[k].is_nan()),
                            "{isa:?}"
                        );
                    }
                }
            }
            for k in 0..4 {
                let q = |v: &[f32; 16]| -> [f32; 4] { std::array::from_fn(|i| v[4 * k + i]) };
                let want = lambda(&Derivatives::from_quad(&q(&s), &q(&t)), 256.0, 64.0);
                assert!(
                    got[k].to_bits() == want.to_bits() || (got[k].is_nan() && want.is_nan()),
                    "{} vs {want}",
                    got[k]
                );
            }
        }
    }

    /// `log2` against f64's log2 over random and special inputs: within
    /// half an f32 ulp plus 2⁻³⁴ relative, exact at powers of two, and the
    /// special values.
    #[test]
    fn log2_is_correctly_rounded_up_to_2_pow_minus_34() {
        let check = |x: f32| {
            if x == 0.0 {
                return;
            }
            let got = log2(x);
            let want = (x as f64).log2();
            let ulp = (f32::from_bits(got.abs().to_bits() + 1) - got.abs()) as f64;
            let err = (got as f64 - want).abs();
            assert!(
                err <= 0.5 * ulp + want.abs() * 2f64.powi(-34),
                "x {x:e} ({:#x}): {got:e} vs {want:e}, {} ulp",
                x.to_bits(),
                err / ulp
            );
        };
        let mut seed = 0x9E37_79B9_7F4A_7C15u64;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        for _ in 0..2_000_000 {
            let r = next();
            // Any positive finite f32, and values near 1 and near powers of
            // two, where log2 c and the polynomial nearly cancel.
            let x = f32::from_bits((r as u32) & 0x7fff_ffff);
            if x.is_finite() && x > 0.0 {
                check(x);
            }
            let near = 1.0f32.to_bits() as i64 + ((r >> 32) as i64 % 4096) - 2048;
            let e = ((r >> 50) as i32 % 60) - 30;
            check(f32::from_bits(near as u32) * 2f32.powi(e));
        }
        for b in 1..=0x7f_ffffu32 {
            if b % 97 == 0 || b < 4096 {
                check(f32::from_bits(b)); // denormals
            }
        }
        for k in -149..=127 {
            let x = 2f64.powi(k) as f32;
            assert_eq!(log2(x), k as f32, "2^{k}");
            check(f32::from_bits(x.to_bits() + 1));
            check(f32::from_bits(x.to_bits() - 1));
        }
        check(f32::MAX);
        check(f32::MIN_POSITIVE);
        assert_eq!(log2(0.0), f32::NEG_INFINITY);
        assert_eq!(log2(-0.0), f32::NEG_INFINITY);
        assert_eq!(log2(f32::INFINITY), f32::INFINITY);
        assert!(log2(f32::NAN).is_nan());
        assert!(log2(-1.0).is_nan());
        assert!(log2(f32::NEG_INFINITY).is_nan());
    }

    /// Every positive finite f32 against libm's `log2f` (run with
    /// `--ignored --nocapture`; 15 s in release): within one ulp
    /// everywhere, how many differ, and at how many of those libm's is the
    /// nearer to the exact value (f64's log2).
    #[test]
    #[ignore]
    fn log2_against_libm_exhaustively() {
        let (mut differ, mut total, mut libm_nearer) = (0u64, 0u64, 0u64);
        for b in 1..0x7f80_0000u32 {
            let x = f32::from_bits(b);
            let (got, want) = (log2(x), x.log2());
            total += 1;
            if got != want {
                differ += 1;
                let ulps = (got.to_bits() as i64 - want.to_bits() as i64).abs();
                assert!(
                    ulps <= 1 && got.signum() == want.signum(),
                    "{x:e}: {got} {want}"
                );
                let exact = (x as f64).log2();
                if (want as f64 - exact).abs() < (got as f64 - exact).abs() {
                    libm_nearer += 1;
                }
            }
        }
        eprintln!(
            "log2 differs from libm's log2f on {differ} of {total} inputs, by 1 ulp; \
             libm's nearer the exact value on {libm_nearer}"
        );
    }

    /// λ is log2 ρ up to the rounding of the logarithm, and keeps ρ's
    /// special values.
    #[test]
    fn lambda_is_log2_rho() {
        let mut seed = 0x2545_F491u32;
        let mut rnd = move || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            seed as f32 / u32::MAX as f32 - 0.5
        };
        for _ in 0..100_000 {
            let d = Derivatives {
                ds_dx: rnd(),
                dt_dx: rnd() * 0.1,
                ds_dy: rnd() * 0.01,
                dt_dy: rnd(),
            };
            let (w, h) = (256.0, 64.0);
            // One square root of the larger square is ρ's larger root.
            let r = rho(&d, w, h);
            assert_eq!(lambda(&d, w, h).to_bits(), log2(r).to_bits(), "{d:?}");
            let want = (r as f64).log2();
            let got = lambda(&d, w, h) as f64;
            assert!((got - want).abs() <= 1.2e-7 * want.abs().max(0.5), "{d:?}");
        }
        // Non-finite derivatives: the same special values as log2 ρ.
        let specials = [0.0, -0.0, 0.5, -3.0, 1e-30, 1e30, f32::NAN, f32::INFINITY];
        for &a in &specials {
            for &b in &specials {
                for &c in &specials {
                    let d = Derivatives {
                        ds_dx: a,
                        dt_dx: b,
                        ds_dy: c,
                        dt_dy: 0.25,
                    };
                    let r = rho(&d, 4.0, 4.0);
                    let want = if r > 0.0 {
                        log2(r)
                    } else if r == 0.0 {
                        f32::NEG_INFINITY
                    } else {
                        f32::NAN
                    };
                    let got = lambda(&d, 4.0, 4.0);
                    assert!(
                        got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()),
                        "{d:?}: {got} {want}"
                    );
                }
            }
        }
    }

    #[test]
    fn bias_sum_is_clamped_per_eq_3_16() {
        assert_eq!(clamped_unit_bias(1.0, 2.0) + 2.0, 3.0);
        assert_eq!(clamped_unit_bias(10.0, 10.0) + 10.0, MAX_LOD_BIAS);
        assert_eq!(clamped_unit_bias(-30.0, 1.0) + 1.0, -MAX_LOD_BIAS);
    }

    #[test]
    fn quad_differences() {
        let d = Derivatives::from_quad(&[0.0, 0.25, 0.5, 0.75], &[1.0, 1.0, 2.0, 2.0]);
        assert_eq!(
            d,
            Derivatives {
                ds_dx: 0.25,
                dt_dx: 0.0,
                ds_dy: 0.5,
                dt_dy: 1.0
            }
        );
    }
}
