//! Heckbert's elliptical weighted average filter (P. Heckbert, "Fundamentals
//! of Texture Mapping and Image Warping", 1989, §3.5.8), parvo's
//! `GL_TEXTURE_AREA_FILTER_PARVO` = `GL_EWA_PARVO` (see
//! [`super::AreaFilter`]).
//!
//! A pixel's preimage in the texture is, to first order, the image of the
//! pixel under the Jacobian `J = [∂(u, v)/∂(x, y)]` whose columns are the
//! texel-space derivative vectors. EWA filters the texture with a Gaussian
//! whose covariance is that image's:
//!
//! 1. The footprint covariance `M = J Jᵀ` in base-level texels (a conic:
//!    the ellipse `xᵀ M⁻¹ x = 1` is the image of the unit circle of screen
//!    space). Its eccentricity is bounded by widening the minor axis until
//!    `major / minor ≤` [`MAX_ECCENTRICITY`] (isotropic variance is added),
//!    so the texel count per pixel stays bounded, as pbrt's EWA does.
//! 2. The level: the minor axis length `m` picks `λ = log2 m + bias −`
//!    [`LEVEL_SHIFT`], clamped to [GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD],
//!    on the levels [base, q]; the two levels around λ are filtered and
//!    blended by frac(λ), so the result is continuous in the footprint
//!    (λ ≤ 0 uses the base level alone).
//! 3. On a level, the Gaussian prefilter has covariance
//!    `σp² M_level + σr² I`, with `σp²` ([`PIXEL_VARIANCE`]) chosen so the
//!    truncated weights have the variance of a one-pixel box (1/12), so
//!    the filter averages as widely as the pixel's true preimage does; and
//!    `σr²` ([`RECONSTRUCTION_VARIANCE`], level texels²) that of a
//!    one-texel box, the reconstruction term that keeps texel centres
//!    inside a thin footprint. Texels whose centre lies
//!    within [`CUTOFF_SIGMAS`] standard deviations (Mahalanobis distance)
//!    are weighted by the Gaussian, read from a precomputed table (no
//!    per-texel `exp`), and normalised by the sum of the weights.
//! 4. Texels are fetched through the sampler's wrap modes, per texel centre
//!    as GL_NEAREST would ([`texel_index`]); border texels take the border
//!    colour.
//!
//! The work is the ellipse's area, with little per texel: the texels are
//! visited line by line along the bounding box's longer side (rows, or
//! columns for a tall box, so the lines are few and long), each line's span
//! solved from the conic (`Ellipse`), a batch of spans ahead of the texel
//! loops; along a span the quadratic form is kept by forward differences
//! and indexes the weight table directly. A box inside the level reads
//! rows (or strided columns) of the image as slices; a box over an edge
//! reads through wrap maps computed once per level for its columns and
//! rows (`wrap_map`).
//!
//! Magnification is GL's: when λ = log2 ρ with the biases and clamps is at
//! most the switch point c (GL 1.5 §3.8.9), the plain mag filter applies,
//! exactly as [`Texture::sample`]. The biases (unit and object) scale the
//! footprint by 2^bias, which also moves the level by the bias, as a GL LOD
//! bias does. Work per sample is bounded by [`MAX_TEXELS_PER_LEVEL`] texels
//! on each of two levels: a footprint larger than that (only possible when
//! the level is clamped, at q or by GL_TEXTURE_MAX_LOD) is shrunk to fit.

#[cfg(test)]
use super::filter::border_texel;
use super::filter::lerp;
use super::wrap::TexelIndex;
use super::{Derivatives, Image, ResolvedSampler, Wrap};
#[cfg(any(doc, test))]
use super::{Sampler, Texture};
use std::sync::OnceLock;

/// The largest ratio of the footprint's major to minor axis EWA honours.
pub const MAX_ECCENTRICITY: f32 = 16.0;

/// The per-axis variance of the weights this filter uses, a unit
/// Gaussian cut off at [`CUTOFF_SIGMAS`] = 1.75 with its value there
/// subtracted (`exp(−r²/2) − exp(−R²/2)`, normalised): 0.43979.
pub const TRUNCATED_GAUSSIAN_VARIANCE: f32 = 0.439_79;

/// σp²: the variance, in pixels² per screen axis, given to the Gaussian
/// before truncation so that the weights as used have the variance of a
/// one-pixel box, 1/12.
pub const PIXEL_VARIANCE: f32 = (1.0 / 12.0) / TRUNCATED_GAUSSIAN_VARIANCE;

/// σr²: the isotropic variance added on the filtered level, in its
/// texels²: that of a one-texel box, the texel's own extent, so the filter
/// is `(1/12)(M + I)` in level texels, as effective variance (pbrt-v4's
/// EWA adds I to the conic in the same way).
pub const RECONSTRUCTION_VARIANCE: f32 = PIXEL_VARIANCE;

/// The level is chosen so that the minor axis spans 2^LEVEL_SHIFT texels
/// or more: half a level finer than the minor axis alone would pick,
/// which the quality test found as good as a whole level finer at half
/// the texels.
pub const LEVEL_SHIFT: f32 = 0.5;

/// The Gaussian is cut off at this many standard deviations (with
/// [`PIXEL_VARIANCE`] keeping the variance of the weights): the shorter
/// the cut, the closer the filter to the pixel's box and the fewer texels
/// it reads. `parvo quality`'s EWA RMSE at 256², 512² and 1024², checker
/// then text: cut at 2.5: 0.0280, 0.0282, 0.0475 / 0.0411, 0.0806, 0.1130;
/// at 2: 0.0246, 0.0258, 0.0465 / 0.0405, 0.0803, 0.1128 (11% fewer
/// texels); at 1.75: 0.0235, 0.0252, 0.0463 / 0.0405, 0.0802, 0.1128
/// (about 4% faster again).
pub const CUTOFF_SIGMAS: f32 = 1.75;

/// The most texels filtered on one level for one sample.
pub const MAX_TEXELS_PER_LEVEL: usize = 4096;

/// Entries of the weight table, over the squared Mahalanobis distance
/// from 0 to [`CUTOFF_SIGMAS`]².
const TABLE_SIZE: usize = 256;

/// The Gaussian weights `exp(−r²/2) − exp(−R²/2)` (zero at the cutoff, so
/// the filter is continuous as texel centres cross it) at
/// `r² = (k + ½)/TABLE_SIZE · R²`.
#[cfg(test)]
fn weight_table() -> &'static [f32] {
    &padded_weight_table()[1..=TABLE_SIZE]
}

/// [`weight_table`] with its first and last entries repeated before and
/// after it, for Q a rounding error outside [0, TABLE_SIZE)
/// ([`weight_slot`]).
fn padded_weight_table() -> &'static [f32; TABLE_SIZE + 2] {
    static TABLE: OnceLock<[f32; TABLE_SIZE + 2]> = OnceLock::new();
    TABLE.get_or_init(|| {
        let r2 = (CUTOFF_SIGMAS * CUTOFF_SIGMAS) as f64;
        let edge = (-0.5 * r2).exp();
        std::array::from_fn(|k| {
            let k = k.clamp(1, TABLE_SIZE) - 1;
            let q = (k as f64 + 0.5) / TABLE_SIZE as f64 * r2;
            ((-0.5 * q).exp() - edge) as f32
        })
    })
}

/// 1.5 · 2²³: a float in [−2²², 2²²) plus this rounds to an integer, which
/// the low bits of the sum hold (offset by 2²²).
const ROUND: f32 = 12_582_912.0;

/// The [`padded_weight_table`] entry for `q − ½` = `h` (Q as the texel
/// loop keeps it, shifted by −½): ⌊Q⌋ + 1, clamped to the table; one
/// float add and an integer subtract, where `as i32` would cost a
/// saturating conversion. (Q an exact integer k may give k − 1, the
/// round-to-even tie, a choice between neighbouring table entries.)
#[inline(always)]
fn weight_slot(h: f32) -> usize {
    let k = (h + ROUND).to_bits().wrapping_sub(ROUND.to_bits() - 1);
    k.min(TABLE_SIZE as u32 + 1) as usize
}

/// The texel a wrap mode gives for the texel centre `i + ½` (in texels,
/// unwrapped) on a side of `size` texels: what `wrap.nearest((i + ½) /
/// size, size)` gives, computed on integers.
#[inline]
pub fn texel_index(wrap: Wrap, i: i64, size: u32) -> TexelIndex {
    if size == 0 {
        return None;
    }
    let n = size as i64;
    let k = match wrap {
        Wrap::Repeat => i.rem_euclid(n),
        Wrap::Clamp | Wrap::ClampToEdge => i.clamp(0, n - 1),
        Wrap::ClampToBorder => {
            if !(0..n).contains(&i) {
                return None;
            }
            i
        }
        Wrap::MirroredRepeat => {
            let m = i.rem_euclid(2 * n);
            if m < n {
                m
            } else {
                2 * n - 1 - m
            }
        }
    };
    Some(k as u32)
}

/// Moves a texel-space centre `u` on a side of `size` texels to where
/// the filter reads the same texels and the arithmetic stays exact: by
/// whole periods into [0, size) for GL_REPEAT and [0, 2·size) for
/// GL_MIRRORED_REPEAT; for the clamp modes, by whole texels (so the
/// texel centres keep their phase and the weights theirs) to at most
/// `ext + 2` texels beyond an edge, past which every texel of an ellipse of
/// half-extent `ext` reads the edge or the border anyway.
#[inline]
fn reduce(u: f32, wrap: Wrap, size: u32, ext: f32) -> f32 {
    let n = size as f32;
    match wrap {
        Wrap::Repeat => rem_period(u, n),
        Wrap::MirroredRepeat => rem_period(u, 2.0 * n),
        Wrap::Clamp | Wrap::ClampToEdge | Wrap::ClampToBorder => {
            let (lo, hi) = (-ext - 1.0, n + ext + 1.0);
            // (Far out, where f32 has no fraction left, the shift is
            // inexact: the clamp keeps the result in range.)
            if u < lo {
                (u + (lo - u).ceil()).max(lo - 1.0).min(lo + 1.0)
            } else if u > hi {
                (u - (u - hi).ceil()).max(hi - 1.0).min(hi + 1.0)
            } else {
                u
            }
        }
    }
}

/// A symmetric 2x2 matrix `[[a, b], [b, c]]`: a covariance or a conic.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sym2 {
    /// Top left.
    pub a: f32,
    /// Off-diagonal.
    pub b: f32,
    /// Bottom right.
    pub c: f32,
}

impl Sym2 {
    /// The eigenvalues, larger first (both ≥ 0 for a covariance).
    pub fn eigenvalues(&self) -> (f32, f32) {
        let mean = 0.5 * (self.a + self.c);
        let half = 0.5 * (self.a - self.c);
        let r = (half * half + self.b * self.b).sqrt();
        (mean + r, (mean - r).max(0.0))
    }

    /// The determinant.
    pub fn det(&self) -> f32 {
        self.a * self.c - self.b * self.b
    }
}

/// The footprint covariance `M = J Jᵀ` in texels of a `width` x `height`
/// level for derivatives `d` scaled by `scale`, with its eccentricity
/// bounded by [`MAX_ECCENTRICITY`]; and its minor axis length (the square
/// root of the smaller eigenvalue).
pub fn footprint(d: &Derivatives, width: f32, height: f32, scale: f32) -> (Sym2, f32) {
    let [ux, vx, uy, vy] = d.in_texels(width, height).map(|v| v * scale);
    let mut m = Sym2 {
        a: ux * ux + uy * uy,
        b: ux * vx + uy * vy,
        c: vx * vx + vy * vy,
    };
    let (major, minor) = m.eigenvalues();
    let e2 = MAX_ECCENTRICITY * MAX_ECCENTRICITY;
    let mut minor = minor;
    if major > e2 * minor {
        // Add δI so that (minor + δ) · E² = major + δ.
        let delta = (major - e2 * minor) / (e2 - 1.0);
        m.a += delta;
        m.c += delta;
        minor += delta;
    }
    (m, minor.sqrt())
}

/// The per-footprint part of an EWA sample, resolved once for the four
/// pixels of a quad: GL's min/mag decision and, when minifying, the
/// footprint covariance and the levels with their blend weight.
#[derive(Debug, Clone, Copy)]
pub enum EwaFootprint {
    /// λ' ≤ c: the plain mag filter at the plain path's λ.
    Magnify(f32),
    /// Minification: covariance `m0` in base-level texels, levels base +
    /// `k1` and base + `k2` blended by `f`.
    Minify {
        /// The footprint covariance, eccentricity bounded.
        m0: Sym2,
        /// The finer level's offset from the base.
        k1: usize,
        /// The coarser level's offset from the base.
        k2: usize,
        /// The coarser level's weight.
        f: f32,
    },
}

impl EwaFootprint {
    /// The footprint `d` under `rs`; `plain` is the plain path's λ
    /// ([`ResolvedSampler::plain_lambda`] of `d`).
    pub fn new(rs: &ResolvedSampler, d: &Derivatives, plain: f32) -> EwaFootprint {
        // GL's min/mag switch on λ = log2 ρ (GL 1.5 §3.8.9).
        if rs.magnifies(rs.biased_lambda(plain)) {
            return EwaFootprint::Magnify(plain);
        }
        let [w0, h0] = rs.base_size();
        let bias = rs.unit_bias() + rs.texture().sampler.lod_bias;
        let scale = if bias == 0.0 { 1.0 } else { bias.exp2() };
        let (m0, minor) = footprint(d, w0, h0, scale);
        let lambda = rs.clamp_lod(minor.log2() - LEVEL_SHIFT);
        let (k1, k2, f) = if lambda > 0.0 {
            rs.linear_mips(lambda)
        } else {
            (0, 0, 0.0)
        };
        EwaFootprint::Minify { m0, k1, k2, f }
    }

    /// The EWA sample at (s, t) (finite), and the number of texels read.
    pub fn sample(&self, rs: &ResolvedSampler, s: f32, t: f32) -> ([f32; 4], usize) {
        let (m0, k1, k2, f) = match *self {
            EwaFootprint::Magnify(plain) => return (rs.sample(s, t, plain), 0),
            EwaFootprint::Minify { m0, k1, k2, f } => (m0, k1, k2, f),
        };
        let at = |k: usize| filter_level(rs.level_image(k), rs, s, t, &m0);
        let (a, na) = at(k1);
        if f == 0.0 || k1 == k2 {
            return (a, na);
        }
        let (b, nb) = at(k2);
        (lerp(a, b, f), na + nb)
    }
}

/// EWA sample at (s, t) with footprint `d` and the unit's LOD bias of `rs`
/// (see the module notes). Expects finite inputs
/// ([`ResolvedSampler::sample_footprint`] checks them) and a mipmap min
/// filter.
pub fn sample_ewa(rs: &ResolvedSampler, s: f32, t: f32, d: &Derivatives) -> [f32; 4] {
    sample_ewa_counted(rs, s, t, d).0
}

/// [`sample_ewa`], with the number of texels it read.
pub fn sample_ewa_counted(
    rs: &ResolvedSampler,
    s: f32,
    t: f32,
    d: &Derivatives,
) -> ([f32; 4], usize) {
    EwaFootprint::new(rs, d, rs.plain_lambda(d)).sample(rs, s, t)
}

/// `x` rounded down to an integer, saturating (NaN gives 0): `f32::floor`
/// is a library call on baseline x86-64, this is three instructions.
#[inline]
fn floor_i32(x: f32) -> i32 {
    let t = x as i32;
    t.saturating_sub(((t as f32) > x) as i32)
}

/// `u.rem_euclid(p)` for `p > 0`, computed as `u − ⌊u/p⌋·p`, which is
/// exact whenever the product is (`rem_euclid` is a library call on
/// baseline x86-64); `rem_euclid` itself when that leaves [0, p).
#[inline]
fn rem_period(u: f32, p: f32) -> f32 {
    let r = u - floor_i32(u / p) as f32 * p;
    if (0.0..p).contains(&r) {
        r
    } else {
        u.rem_euclid(p)
    }
}

/// One level's filter in that level's texel space, in the frame of its
/// scan: `x` along the lines the texels are visited in (the texture's u
/// for rows, v for columns), `y` across them. The texels filtered are
/// those whose centre `(x + ½, y + ½)`, at `(dx, dy)` from the centre,
/// has `Q = qa·dx² + 2·qb·dx·dy + qc·dy² < TABLE_SIZE`: the conic of the
/// filter's covariance, scaled so that Q reaches the table's size on the
/// cutoff ellipse ([`CUTOFF_SIGMAS`]) and indexes [`padded_weight_table`]
/// directly.
#[derive(Debug, Clone, Copy)]
struct Ellipse {
    /// The centre, along and across the lines.
    x: f32,
    y: f32,
    qa: f32,
    /// Twice the off-diagonal coefficient.
    qb2: f32,
    qc: f32,
    /// How far a line's midpoint moves per unit of dy: `b / c` of the
    /// covariance (in the scan's frame).
    slope: f32,
    /// A line's half-length is `width · √(R² − dy²/c)`, `width = √(det / c)`.
    width: f32,
    /// `1 / c`.
    inv_c: f32,
    /// The half-extents of the ellipse along and across the lines.
    ext_x: f32,
    ext_y: f32,
    /// The bounding box along and across the lines, inclusive (unwrapped).
    along: (i32, i32),
    lines: (i32, i32),
}

/// The texels of one line inside an [`Ellipse`]: `x0..=x1` (unwrapped)
/// along line `y`, with `q` the form at `x0` and `dq` its forward
/// difference there (`Q(x0 + 1) − Q(x0)`).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Span {
    y: i32,
    x0: i32,
    x1: i32,
    q: f32,
    dq: f32,
}

impl Ellipse {
    /// The filter of covariance `cov` (in level texels², in the scan's
    /// frame), centred on (0, 0) until [`Ellipse::place`]d. Meaningful for
    /// a positive definite and finite `cov`, which the caller checks.
    fn new(cov: &Sym2) -> Ellipse {
        let r2 = CUTOFF_SIGMAS * CUTOFF_SIGMAS;
        let det = cov.det();
        let inv_c = 1.0 / cov.c;
        let k = TABLE_SIZE as f32 / (det * r2);
        Ellipse {
            x: 0.0,
            y: 0.0,
            qa: cov.c * k,
            qb2: -2.0 * cov.b * k,
            qc: cov.a * k,
            slope: cov.b * inv_c,
            width: (det * inv_c).sqrt(),
            inv_c,
            ext_x: (r2 * cov.a).sqrt(),
            ext_y: (r2 * cov.c).sqrt(),
            along: (0, -1),
            lines: (0, -1),
        }
    }

    /// The most texels the spans can hold: lines × the widest span (the
    /// chord through the centre), each with one texel of slack.
    fn cost(&self) -> f32 {
        (2.0 * self.ext_y + 2.0) * (2.0 * CUTOFF_SIGMAS * self.width + 2.0)
    }

    /// Centres the ellipse on (x, y) and takes its bounding box: texel
    /// centres from ⌈x − ext − ½⌉ = round(x − ext) to ⌊x + ext − ½⌋ =
    /// round(x + ext − 1).
    fn place(&mut self, x: f32, y: f32) {
        self.x = x;
        self.y = y;
        self.along = (round_i32(x - self.ext_x), round_i32(x + self.ext_x - 1.0));
        self.lines = (round_i32(y - self.ext_y), round_i32(y + self.ext_y - 1.0));
    }

    /// The second difference of Q along a line (constant).
    #[inline]
    fn ddq(&self) -> f32 {
        2.0 * self.qa
    }

    /// Calls `visit` with the span of every line in order and its texel
    /// count, cut to the first `budget` texels (the last span visited may
    /// be shortened); returns the texels visited.
    ///
    /// Q ≤ TABLE_SIZE is a quadratic in dx on each line: texel x is inside
    /// when |x + ½ − mid| ≤ half (mid and half from the conic), so x runs
    /// from ⌈mid − half − ½⌉ = round(mid − half) to ⌊mid + half − ½⌋ =
    /// round(mid + half − 1) (ties are texel centres on the cutoff), kept
    /// inside the box. The spans are solved a batch of lines at a time,
    /// without branches (so the compiler can solve several lines at once),
    /// ahead of the texel loops, which then run back to back.
    #[inline(always)]
    fn for_each_span(&self, budget: usize, mut visit: impl FnMut(&Span, usize)) -> usize {
        const BATCH: usize = 8;
        let r2 = CUTOFF_SIGMAS * CUTOFF_SIGMAS;
        let (lo, hi) = (self.along.0 as f32, self.along.1 as f32);
        let (mut x0s, mut x1s) = ([0.0f32; BATCH], [0.0f32; BATCH]);
        let (mut qs, mut dqs) = ([0.0f32; BATCH], [0.0f32; BATCH]);
        let mut left = budget;
        let (first, last) = (self.lines.0 as i64, self.lines.1 as i64);
        let mut y = first;
        while y <= last && left > 0 {
            let dy0 = y as f32 + 0.5 - self.y;
            for k in 0..BATCH {
                let dy = dy0 + k as f32;
                let h2 = r2 - dy * dy * self.inv_c;
                // A line that misses the ellipse gets an empty span.
                let root = (if h2 > 0.0 { h2 } else { 0.0 }).sqrt();
                let half = if h2 >= 0.0 { self.width * root } else { -1.0 };
                let mid = self.x + self.slope * dy;
                let x0 = round_f32(mid - half);
                let x1 = round_f32(mid + half - 1.0);
                let x0 = if x0 > lo { x0 } else { lo };
                x1s[k] = if x1 < hi { x1 } else { hi };
                x0s[k] = x0;
                let dx = x0 + 0.5 - self.x;
                qs[k] = (self.qa * dx + self.qb2 * dy) * dx + self.qc * dy * dy;
                dqs[k] = self.qa * (2.0 * dx + 1.0) + self.qb2 * dy;
            }
            let m = ((last - y + 1) as usize).min(BATCH);
            for k in 0..m {
                if x0s[k] > x1s[k] {
                    continue;
                }
                let (x0, x1) = (x0s[k] as i32, x1s[k] as i32);
                let n = ((x1 - x0) as usize + 1).min(left);
                if n == 0 {
                    break;
                }
                left -= n;
                let span = Span {
                    y: (y + k as i64) as i32,
                    x0,
                    x1,
                    q: qs[k],
                    dq: dqs[k],
                };
                visit(&span, n);
            }
            y += BATCH as i64;
        }
        budget - left
    }
}

/// `x` rounded to the nearest integer (ties to even) for |x| < 2²², as
/// a float; larger `x` come back as some float near them.
#[inline(always)]
fn round_f32(x: f32) -> f32 {
    (x + ROUND) - ROUND
}

/// `x` rounded to the nearest integer (ties to even) for |x| < 2²²:
/// `f32::round` is a library call on baseline x86-64, this is an add.
/// Larger `x` give some integer, never a panic.
#[inline(always)]
fn round_i32(x: f32) -> i32 {
    ((x + ROUND).to_bits() as i32).wrapping_sub(ROUND.to_bits() as i32)
}

/// The running sums of one level's filter.
#[derive(Debug, Default)]
struct Sums {
    /// Σ weight · texel (0–255 components).
    acc: [f32; 4],
    /// Σ weight over texels.
    wsum: f32,
    /// Σ weight over border texels.
    wborder: f32,
}

impl Sums {
    /// Adds `texels` (a span's, in order) with the table weights that Q,
    /// starting at `q` with difference `dq` and second difference `ddq`,
    /// picks: the texel loop, incremental in Q, its sums in registers.
    #[inline(always)]
    fn add(
        &mut self,
        texels: impl Iterator<Item = [u8; 4]>,
        table: &[f32; TABLE_SIZE + 2],
        q: f32,
        mut dq: f32,
        ddq: f32,
    ) {
        let mut acc = self.acc;
        let mut wsum = self.wsum;
        let mut h = q - 0.5;
        for t in texels {
            let wt = table[weight_slot(h)];
            h += dq;
            dq += ddq;
            for c in 0..4 {
                acc[c] += wt * f32::from(t[c]);
            }
            wsum += wt;
        }
        self.acc = acc;
        self.wsum = wsum;
    }

    /// [`Sums::add`] for texels that may be on the border (`None`).
    fn add_with_border(
        &mut self,
        texels: impl Iterator<Item = Option<[u8; 4]>>,
        table: &[f32; TABLE_SIZE + 2],
        q: f32,
        mut dq: f32,
        ddq: f32,
    ) {
        let mut h = q - 0.5;
        for t in texels {
            let wt = table[weight_slot(h)];
            h += dq;
            dq += ddq;
            match t {
                Some(t) => {
                    for (a, c) in self.acc.iter_mut().zip(t) {
                        *a += wt * c as f32;
                    }
                    self.wsum += wt;
                }
                None => self.wborder += wt,
            }
        }
    }
}

/// A wrap map entry for a texel on the border.
const BORDER: u32 = u32::MAX;

/// Fills `out` with the texels [`texel_index`] gives for the unwrapped
/// indices `start, start + 1, …` on a side of `size > 0` texels, each
/// times `stride` (the offset of its texels in the image), [`BORDER`] for
/// the border; incrementally, with one division per call.
fn wrap_map(wrap: Wrap, start: i64, size: u32, stride: u32, out: &mut [u32]) {
    let n = size as i64;
    match wrap {
        Wrap::Repeat => {
            let mut k = start.rem_euclid(n) as u32;
            for o in out {
                *o = k * stride;
                k += 1;
                if k == size {
                    k = 0;
                }
            }
        }
        Wrap::MirroredRepeat => {
            let mut m = start.rem_euclid(2 * n);
            for o in out {
                *o = if m < n { m } else { 2 * n - 1 - m } as u32 * stride;
                m += 1;
                if m == 2 * n {
                    m = 0;
                }
            }
        }
        Wrap::Clamp | Wrap::ClampToEdge => {
            for (o, i) in out.iter_mut().zip(start..) {
                *o = i.clamp(0, n - 1) as u32 * stride;
            }
        }
        Wrap::ClampToBorder => {
            for (o, i) in out.iter_mut().zip(start..) {
                *o = if (0..n).contains(&i) {
                    i as u32 * stride
                } else {
                    BORDER
                };
            }
        }
    }
}

/// The widest bounding box side the wrap maps take; larger (which the
/// work bound on the covariance rules out) falls back to GL_LINEAR.
const MAX_BOX_SIDE: i64 = 1 << 16;

thread_local! {
    /// The wrap maps of the bounding box's columns and rows, reused from
    /// call to call.
    static WRAP_MAPS: std::cell::RefCell<Vec<u32>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// The Gaussian-weighted average over one level of the footprint `m0`
/// (base-level texels of `rs`) centred on (s, t), with `rs`'s wrap modes
/// and border, and the number of texels read.
fn filter_level(img: &Image, rs: &ResolvedSampler, s: f32, t: f32, m0: &Sym2) -> ([f32; 4], usize) {
    let border = rs.border();
    let base = rs.base_size();
    let (wrap_s, wrap_t) = rs.wraps();
    let (w, h) = (img.width(), img.height());
    if w == 0 || h == 0 {
        return (*border, 0);
    }
    let (kx, ky) = (w as f32 / base[0], h as f32 / base[1]);
    let cov = Sym2 {
        a: PIXEL_VARIANCE * m0.a * kx * kx + RECONSTRUCTION_VARIANCE,
        b: PIXEL_VARIANCE * m0.b * kx * ky,
        c: PIXEL_VARIANCE * m0.c * ky * ky + RECONSTRUCTION_VARIANCE,
    };
    // Scan along the longer side of the bounding box, so the spans are
    // few and long: rows (along u), or columns (along v) for a tall box.
    let columns = cov.a < cov.c;
    let mut scan = if columns {
        Sym2 {
            a: cov.c,
            b: cov.b,
            c: cov.a,
        }
    } else {
        cov
    };
    let mut e = Ellipse::new(&scan);
    // Bound the work.
    let cost = e.cost();
    if cost > MAX_TEXELS_PER_LEVEL as f32 || cost.is_nan() {
        // Shrinking the covariance by k shrinks lines and spans by √k
        // each; the +2 terms need a little margin.
        let k = 0.9 * MAX_TEXELS_PER_LEVEL as f32 / cost;
        scan = Sym2 {
            a: scan.a * k,
            b: scan.b * k,
            c: scan.c * k,
        };
        e = Ellipse::new(&scan);
    }
    let det = scan.det();
    if det <= 0.0 || !det.is_finite() || !scan.a.is_finite() || !scan.c.is_finite() {
        return (rs.linear_pixel(img, s, t), 4);
    }
    let (ext_u, ext_v) = if columns {
        (e.ext_y, e.ext_x)
    } else {
        (e.ext_x, e.ext_y)
    };
    let u = reduce(s * w as f32, wrap_s, w, ext_u);
    let v = reduce(t * h as f32, wrap_t, h, ext_v);
    if columns {
        e.place(v, u);
    } else {
        e.place(u, v);
    }
    let (us, vs) = if columns {
        (e.lines, e.along)
    } else {
        (e.along, e.lines)
    };
    let (box_w, box_h) = (us.1 as i64 - us.0 as i64 + 1, vs.1 as i64 - vs.0 as i64 + 1);
    if box_w > MAX_BOX_SIDE || box_h > MAX_BOX_SIDE {
        return (rs.linear_pixel(img, s, t), 4);
    }

    let table = padded_weight_table();
    let ddq = e.ddq();
    let texels = img.texels();
    let wu = w as usize;
    let mut sums = Sums::default();
    let inside = us.0 >= 0 && us.1 < w as i32 && vs.0 >= 0 && vs.1 < h as i32;
    let count = if inside {
        // The whole box is on the level: a row is a slice, a column a
        // slice stepped by the width.
        let (line_step, along_step) = if columns { (1, wu) } else { (wu, 1) };
        e.for_each_span(MAX_TEXELS_PER_LEVEL, |span, n| {
            let start = span.y as usize * line_step + span.x0 as usize * along_step;
            if columns {
                let column = texels[start..=start + (n - 1) * wu].iter().step_by(wu);
                sums.add(column.copied(), table, span.q, span.dq, ddq);
            } else {
                let row = &texels[start..start + n];
                sums.add(row.iter().copied(), table, span.q, span.dq, ddq);
            }
        })
    } else {
        WRAP_MAPS.with(|maps| {
            let mut maps = maps.borrow_mut();
            let (bw, bh) = (box_w.max(0) as usize, box_h.max(0) as usize);
            if maps.len() < bw + bh {
                maps.resize(bw + bh, 0);
            }
            // Texel offsets in the image: x for columns, y·w for rows.
            let (col_map, row_map) = maps.split_at_mut(bw);
            let row_map = &mut row_map[..bh];
            wrap_map(wrap_s, us.0 as i64, w, 1, col_map);
            wrap_map(wrap_t, vs.0 as i64, h, w, row_map);
            let (line_map, along_map, along_wrap) = if columns {
                (&*col_map, &*row_map, wrap_t)
            } else {
                (&*row_map, &*col_map, wrap_s)
            };
            e.for_each_span(MAX_TEXELS_PER_LEVEL, |span, n| {
                let line = line_map[(span.y - e.lines.0) as usize];
                let from = (span.x0 - e.along.0) as usize;
                let offsets = &along_map[from..from + n];
                if line == BORDER {
                    let none = offsets.iter().map(|_| None);
                    sums.add_with_border(none, table, span.q, span.dq, ddq);
                } else if along_wrap == Wrap::ClampToBorder {
                    let texel = |&x: &u32| (x != BORDER).then(|| texels[(line + x) as usize]);
                    sums.add_with_border(offsets.iter().map(texel), table, span.q, span.dq, ddq);
                } else {
                    let texel = |&x: &u32| texels[(line + x) as usize];
                    sums.add(offsets.iter().map(texel), table, span.q, span.dq, ddq);
                }
            })
        })
    };
    let total = sums.wsum + sums.wborder;
    if total <= 0.0 || total.is_nan() {
        return (rs.linear_pixel(img, s, t), count + 4);
    }
    let norm = 1.0 / (255.0 * total);
    let wb = sums.wborder * 255.0;
    let mut out = [0.0; 4];
    for ((o, a), b) in out.iter_mut().zip(sums.acc).zip(border) {
        *o = ((a + wb * b) * norm).min(1.0);
    }
    (out, count)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::aniso::tests::pyramid;
    use crate::texture::{lod, AreaFilter, BaseFormat, MinFilter, Wrap};

    const RED: [f32; 4] = [1.0, 0.0, 0.0, 1.0];
    const GREEN: [f32; 4] = [0.0, 1.0, 0.0, 1.0];

    fn close(a: [f32; 4], b: [f32; 4], tol: f32) -> bool {
        a.iter().zip(&b).all(|(x, y)| (x - y).abs() <= tol)
    }

    fn flat(tex: &mut Texture, level: usize, n: u32, c: [f32; 4]) {
        let px = vec![c; (n * n) as usize];
        tex.upload(level, BaseFormat::Rgba, n, n, Some(&px))
            .unwrap();
    }

    /// An EWA texture: a 2x2 red level 0 and a 1x1 green level 1.
    fn two_levels() -> Texture {
        let mut tex = Texture::new();
        flat(&mut tex, 0, 2, RED);
        flat(&mut tex, 1, 1, GREEN);
        tex.sampler.min_filter = MinFilter::LinearMipmapLinear;
        tex.sampler.area_filter = AreaFilter::Ewa;
        tex
    }

    /// An isotropic footprint of `texels` per pixel on a `size` level.
    fn iso(texels: f32, size: f32) -> Derivatives {
        Derivatives {
            ds_dx: texels / size,
            dt_dx: 0.0,
            ds_dy: 0.0,
            dt_dy: texels / size,
        }
    }

    /// GL 1.5 §3.8.7 via GL_NEAREST: the integer texel fetch equals the
    /// wrap functions at every texel centre, inside and outside [0, 1].
    #[test]
    fn texel_index_matches_wrap_nearest() {
        for wrap in [
            Wrap::Repeat,
            Wrap::Clamp,
            Wrap::ClampToEdge,
            Wrap::ClampToBorder,
            Wrap::MirroredRepeat,
        ] {
            for n in [1u32, 2, 3, 4, 5, 8] {
                for i in -4 * n as i64..4 * n as i64 {
                    let s = (i as f32 + 0.5) / n as f32;
                    assert_eq!(
                        texel_index(wrap, i, n),
                        wrap.nearest(s, n),
                        "{wrap:?} {n} {i}"
                    );
                }
            }
            assert_eq!(texel_index(wrap, 3, 0), None);
        }
    }

    /// EWA is a normalised average: a constant texture gives the constant
    /// for any footprint, wrap mode and position.
    #[test]
    fn constant_texture_gives_the_constant() {
        let c = [0.2, 0.4, 0.6, 0.8];
        let mut tex = pyramid(32, |_, _| 0.0);
        for l in 0..6 {
            let n = 32 >> l;
            tex.upload(l, BaseFormat::Rgba, n, n, Some(&vec![c; (n * n) as usize]))
                .unwrap();
        }
        tex.sampler.area_filter = AreaFilter::Ewa;
        tex.sampler.border_color = c;
        let want = tex
            .level(0)
            .unwrap()
            .texel(0, 0)
            .map(crate::color::from_unorm8);
        for wrap in [
            Wrap::Repeat,
            Wrap::ClampToEdge,
            Wrap::ClampToBorder,
            Wrap::MirroredRepeat,
        ] {
            tex.sampler.wrap_s = wrap;
            tex.sampler.wrap_t = wrap;
            for d in [
                iso(3.0, 32.0),
                Derivatives {
                    ds_dx: 0.5,
                    dt_dx: 0.1,
                    ds_dy: -0.01,
                    dt_dy: 0.02,
                },
                Derivatives {
                    ds_dx: 1e-3,
                    dt_dx: 0.0,
                    ds_dy: 0.0,
                    dt_dy: 40.0,
                },
                iso(1e6, 32.0),
            ] {
                for (s, t) in [(0.3, 0.6), (-2.7, 5.1), (0.0, 1.0)] {
                    let got = tex.sample_footprint(s, t, &d, 0.0);
                    // f32 sums over up to MAX_TEXELS_PER_LEVEL weights.
                    assert!(close(got, want, 1e-5), "{wrap:?} {d:?} {got:?}");
                }
            }
        }
    }

    /// Step 2 of the module notes with GL 1.5 §3.8.8–3.8.9's biases and
    /// clamps: on a 2-level flat-colour pyramid, λ = log2 m − LEVEL_SHIFT
    /// between 0 and 1 blends level 0 and level 1 by frac(λ).
    #[test]
    fn two_level_blend() {
        let mut tex = two_levels();
        let m = |lambda: f32| (lambda + LEVEL_SHIFT).exp2();
        let blend = |f: f32| [1.0 - f, f, 0.0, 1.0];
        for lambda in [0.25, 0.5, 0.8] {
            let got = tex.sample_footprint(0.5, 0.5, &iso(m(lambda), 2.0), 0.0);
            assert!(close(got, blend(lambda), 1e-5), "{lambda} {got:?}");
        }
        // λ ≤ 0 (still minifying by GL's ρ): level 0 alone; λ ≥ 1: level 1.
        let got = tex.sample_footprint(0.5, 0.5, &iso(m(-0.3).max(1.1), 2.0), 0.0);
        assert!(close(got, RED, 1e-6), "{got:?}");
        let got = tex.sample_footprint(0.5, 0.5, &iso(m(1.7), 2.0), 0.0);
        assert!(close(got, GREEN, 1e-6), "{got:?}");
        // A unit bias of ¼ moves λ = 0.25 to 0.5 (and scales the footprint);
        // so does the object's bias.
        let got = tex.sample_footprint(0.5, 0.5, &iso(m(0.25), 2.0), 0.25);
        assert!(close(got, blend(0.5), 1e-5), "{got:?}");
        tex.sampler.lod_bias = 0.25;
        let got = tex.sample_footprint(0.5, 0.5, &iso(m(0.25), 2.0), 0.0);
        assert!(close(got, blend(0.5), 1e-5), "{got:?}");
        tex.sampler.lod_bias = 0.0;
        // GL_TEXTURE_MAX_LOD clamps the EWA level too.
        tex.sampler.max_lod = 0.5;
        let got = tex.sample_footprint(0.5, 0.5, &iso(m(0.9), 2.0), 0.0);
        assert!(close(got, blend(0.5), 1e-5), "{got:?}");
        // Magnification (λ = log2 ρ ≤ 0) is the GL mag filter: red.
        let got = tex.sample_footprint(0.5, 0.5, &iso(0.5, 2.0), 0.0);
        assert_eq!(got, tex.sample(0.5, 0.5, -1.0));
    }

    /// GL 1.5 §3.8.7: EWA reads texels through the wrap modes: at s = 0 on
    /// a texture black in its left half and white in its right, a
    /// symmetric footprint gives ½ with GL_REPEAT (the right half wraps
    /// in) and with a white border under GL_CLAMP_TO_BORDER, black with
    /// GL_CLAMP_TO_EDGE and GL_MIRRORED_REPEAT.
    #[test]
    fn wrap_modes_are_respected() {
        let mut tex = pyramid(16, |i, _| if i < 8 { 0.0 } else { 1.0 });
        tex.sampler.area_filter = AreaFilter::Ewa;
        tex.sampler.max_level = 0;
        tex.sampler.border_color = [1.0; 4];
        let d = iso(2.0, 16.0);
        for (wrap, want) in [
            (Wrap::Repeat, 0.5),
            (Wrap::ClampToBorder, 0.5),
            (Wrap::ClampToEdge, 0.0),
            (Wrap::MirroredRepeat, 0.0),
        ] {
            tex.sampler.wrap_s = wrap;
            let got = tex.sample_footprint(0.0, 0.5, &d, 0.0)[0];
            assert!((got - want).abs() < 1e-6, "{wrap:?} {got}");
        }
    }

    /// Step 1 of the module notes: the eccentricity is clamped to
    /// MAX_ECCENTRICITY and no sample reads more than MAX_TEXELS_PER_LEVEL
    /// texels per level, however thin, large or rotated the footprint.
    #[test]
    fn bounded_texel_counts() {
        let (m, minor) = footprint(
            &Derivatives {
                ds_dx: 1.0,
                dt_dx: 1.0,
                ds_dy: 1e-9,
                dt_dy: -1e-9,
            },
            256.0,
            256.0,
            1.0,
        );
        let (l1, l2) = m.eigenvalues();
        assert!(
            (l1.sqrt() / minor - MAX_ECCENTRICITY).abs() < 1e-3,
            "{l1} {l2} {minor}"
        );
        let mut tex = pyramid(256, |i, j| ((i ^ j) & 1) as f32);
        tex.sampler.area_filter = AreaFilter::Ewa;
        let mut most = 0;
        for wrap in [Wrap::Repeat, Wrap::ClampToBorder, Wrap::MirroredRepeat] {
            tex.sampler.wrap_s = wrap;
            for k in 0..64 {
                let a = k as f32 * 0.1;
                for (major, minor) in [
                    (1000.0, 1.0),
                    (64.0, 0.01),
                    (1e6, 1e6),
                    (1e30, 1.0),
                    (3.0, 2.0),
                ] {
                    let d = Derivatives {
                        ds_dx: major * a.cos() / 256.0,
                        dt_dx: major * a.sin() / 256.0,
                        ds_dy: -minor * a.sin() / 256.0,
                        dt_dy: minor * a.cos() / 256.0,
                    };
                    let (c, n) =
                        sample_ewa_counted(&ResolvedSampler::new(&tex, 0.0).unwrap(), 0.3, 0.7, &d);
                    assert!(n <= 2 * MAX_TEXELS_PER_LEVEL, "{n}");
                    assert!(c.iter().all(|v| (0.0..=1.0).contains(v)), "{c:?}");
                    most = most.max(n);
                }
                // The max LOD clamp keeps a huge footprint on level 0.
                tex.sampler.max_lod = 0.0;
                let (_, n) = sample_ewa_counted(
                    &ResolvedSampler::new(&tex, 0.0).unwrap(),
                    0.3,
                    0.7,
                    &iso(900.0, 256.0),
                );
                assert!(n <= MAX_TEXELS_PER_LEVEL, "{n}");
                tex.sampler.max_lod = 1000.0;
            }
        }
        // Unclamped levels keep the count well under the cap.
        assert!(most < MAX_TEXELS_PER_LEVEL, "{most}");
    }

    /// Robustness: NaN and infinite coordinates, derivatives and biases
    /// fall back to the plain path, never panic and stay in [0, 1].
    #[test]
    fn nan_and_infinite_inputs() {
        let mut tex = pyramid(16, |i, j| ((i + j) % 3) as f32 / 2.0);
        let bad = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e30, -1e30, 0.0];
        for area in [AreaFilter::None, AreaFilter::Ewa] {
            tex.sampler.area_filter = area;
            tex.sampler.max_anisotropy = 16.0;
            for &x in &bad {
                let ds = [
                    Derivatives {
                        ds_dx: x,
                        ..iso(2.0, 16.0)
                    },
                    Derivatives {
                        dt_dy: x,
                        ..iso(2.0, 16.0)
                    },
                    Derivatives {
                        ds_dx: x,
                        dt_dx: x,
                        ds_dy: x,
                        dt_dy: x,
                    },
                ];
                for d in &ds {
                    for (s, t, b) in [(0.3, 0.3, 0.0), (x, 0.3, 0.0), (0.3, x, 0.0), (0.3, 0.3, x)]
                    {
                        let got = tex.sample_footprint(s, t, d, b);
                        assert!(got.iter().all(|v| (0.0..=1.0).contains(v)), "{got:?}");
                        let finite = [s, t, b, d.ds_dx, d.dt_dy].iter().all(|v| v.is_finite());
                        if !finite {
                            let plain = tex.sample(s, t, lod::lambda(d, 16.0, 16.0) + b);
                            assert_eq!(got.map(f32::to_bits), plain.map(f32::to_bits));
                        }
                    }
                }
            }
        }
    }

    /// A small deterministic generator (64-bit LCG) for the randomised
    /// tests: uniform in [0, 1).
    struct Lcg(u64);

    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }

        /// A random filter covariance (level texels²): axes from 0.3 to 12
        /// texels at any angle.
        fn covariance(&mut self) -> Sym2 {
            let (l1, l2) = (0.3 + 12.0 * self.next(), 0.3 + 4.0 * self.next());
            let a = std::f64::consts::PI * self.next();
            let (c, s) = (a.cos(), a.sin());
            Sym2 {
                a: (l1 * l1 * c * c + l2 * l2 * s * s) as f32,
                b: ((l1 * l1 - l2 * l2) * c * s) as f32,
                c: (l1 * l1 * s * s + l2 * l2 * c * c) as f32,
            }
        }
    }

    /// Q of the module notes, scaled as [`Ellipse`] scales it, evaluated
    /// directly (in f64) at texel centre (x + ½, y + ½).
    fn direct_q(cov: &Sym2, cx: f32, cy: f32, x: i64, y: i64) -> f64 {
        let (a, b, c) = (cov.a as f64, cov.b as f64, cov.c as f64);
        let (dx, dy) = (x as f64 + 0.5 - cx as f64, y as f64 + 0.5 - cy as f64);
        let r2 = (CUTOFF_SIGMAS * CUTOFF_SIGMAS) as f64;
        (c * dx * dx - 2.0 * b * dx * dy + a * dy * dy) / (a * c - b * b) / r2 * TABLE_SIZE as f64
    }

    /// Step 3 of the module notes: the spans solved line by line (the
    /// optimised iteration) visit exactly the texels whose centre is inside
    /// the cutoff ellipse. Against a brute-force scan of a box around it on
    /// random ellipses: the same sum of a weight that is continuous in Q
    /// and zero on the cutoff, within 1e-5; every texel visited inside up
    /// to rounding and every texel clearly inside visited; and the Q the
    /// texel loop keeps by forward differences equal to the direct Q.
    #[test]
    fn spans_visit_exactly_the_texels_inside_the_ellipse() {
        let smooth = |q: f64| (1.0 - q / TABLE_SIZE as f64).max(0.0);
        let mut rng = Lcg(7);
        for case in 0..500 {
            let cov = rng.covariance();
            let (cx, cy) = (
                (200.0 * rng.next() - 100.0) as f32,
                (200.0 * rng.next() - 100.0) as f32,
            );
            let mut e = Ellipse::new(&cov);
            e.place(cx, cy);
            let mut visited = std::collections::HashSet::new();
            let mut sum = 0.0;
            let count = e.for_each_span(MAX_TEXELS_PER_LEVEL, |span, n| {
                let mut q = span.q;
                let mut dq = span.dq;
                for x in span.x0 as i64..span.x0 as i64 + n as i64 {
                    let y = span.y as i64;
                    let want = direct_q(&cov, cx, cy, x, y);
                    assert!(
                        want < TABLE_SIZE as f64 + 1e-2,
                        "{case}: ({x}, {y}) Q {want}"
                    );
                    assert!(
                        (q as f64 - want).abs() < 1e-3 * (1.0 + want),
                        "{case}: {q} {want}"
                    );
                    q += dq;
                    dq += e.ddq();
                    assert!(visited.insert((x, y)), "{case}: ({x}, {y}) twice");
                    sum += smooth(want);
                }
            });
            assert_eq!(count, visited.len());
            let r = (CUTOFF_SIGMAS * cov.a.max(cov.c).sqrt()) as i64 + 3;
            let (ix, iy) = (cx.floor() as i64, cy.floor() as i64);
            let mut brute = 0.0;
            for y in iy - r..=iy + r {
                for x in ix - r..=ix + r {
                    let q = direct_q(&cov, cx, cy, x, y);
                    if q < TABLE_SIZE as f64 {
                        brute += smooth(q);
                    }
                    if q < TABLE_SIZE as f64 - 1e-2 {
                        assert!(visited.contains(&(x, y)), "{case}: ({x}, {y}) missed");
                    }
                }
            }
            assert!((sum - brute).abs() <= 1e-5 * brute, "{case}: {sum} {brute}");
        }
    }

    /// GL 1.5 §3.8.7: the wrap maps are [`texel_index`] (times the stride)
    /// at every index, for every wrap mode, inside and outside the level.
    #[test]
    fn wrap_maps_match_texel_index() {
        for wrap in [
            Wrap::Repeat,
            Wrap::Clamp,
            Wrap::ClampToEdge,
            Wrap::ClampToBorder,
            Wrap::MirroredRepeat,
        ] {
            for n in [1u32, 2, 3, 5, 8] {
                for start in -20i64..20 {
                    let mut map = [0u32; 40];
                    wrap_map(wrap, start, n, 7, &mut map);
                    for (k, &got) in map.iter().enumerate() {
                        let want = texel_index(wrap, start + k as i64, n).map_or(BORDER, |x| x * 7);
                        assert_eq!(got, want, "{wrap:?} {n} {start} {k}");
                    }
                }
            }
        }
    }

    /// The module notes, steps 3 and 4, written as directly as possible: a
    /// scan of a box around the ellipse with Q evaluated at each texel, the
    /// weight table, and every texel fetched through [`texel_index`].
    fn reference_level(img: &Image, sp: &Sampler, s: f32, t: f32, cov: &Sym2) -> [f32; 4] {
        let (w, h) = (img.width(), img.height());
        let (u, v) = (s * w as f32, t * h as f32);
        let border = border_texel(BaseFormat::Rgba, sp.border_color).map(|c| c * 255.0);
        let r = (CUTOFF_SIGMAS * cov.a.max(cov.c).sqrt()) as i64 + 3;
        let (mut acc, mut wsum) = ([0.0f64; 4], 0.0f64);
        for y in v.floor() as i64 - r..=v.floor() as i64 + r {
            for x in u.floor() as i64 - r..=u.floor() as i64 + r {
                let q = direct_q(cov, u, v, x, y);
                if q >= TABLE_SIZE as f64 {
                    continue;
                }
                let wt = weight_table()[q as usize] as f64;
                let texel = match (texel_index(sp.wrap_s, x, w), texel_index(sp.wrap_t, y, h)) {
                    (Some(i), Some(j)) => img.texel(i, j).map(|c| c as f32),
                    _ => border,
                };
                for (a, c) in acc.iter_mut().zip(texel) {
                    *a += wt * c as f64;
                }
                wsum += wt;
            }
        }
        acc.map(|a| (a / wsum / 255.0) as f32)
    }

    /// Steps 3 and 4 of the module notes: the optimised level filter (rows
    /// or columns, contiguous or through the wrap maps) gives what the
    /// direct definition gives, on a random non-square RGBA image, for
    /// every wrap mode pair (GL 1.5 §3.8.7), random footprints and
    /// positions in and outside [0, 1]. The tolerance allows for a texel
    /// whose Q rounds into the neighbouring table entry (the largest
    /// difference seen is 4e-5).
    #[test]
    fn level_filter_matches_its_definition() {
        let mut rng = Lcg(11);
        let (w, h) = (23u32, 14u32);
        let texels = (0..w * h)
            .map(|_| std::array::from_fn(|_| (rng.next() * 256.0) as u8))
            .collect();
        let img = Image::from_texels(w, h, texels).unwrap();
        let mut sp = Texture::new().sampler;
        sp.border_color = [0.9, 0.1, 0.5, 0.3];
        let border = border_texel(BaseFormat::Rgba, sp.border_color);
        let modes = [
            Wrap::Repeat,
            Wrap::ClampToEdge,
            Wrap::ClampToBorder,
            Wrap::MirroredRepeat,
        ];
        let mut worst = 0.0f32;
        for (case, (&wrap_s, &wrap_t)) in modes
            .iter()
            .flat_map(|a| modes.iter().map(move |b| (a, b)))
            .enumerate()
        {
            sp.wrap_s = wrap_s;
            sp.wrap_t = wrap_t;
            for _ in 0..60 {
                // m0 so that the filter covariance is a random one.
                let cov = rng.covariance();
                let m0 = Sym2 {
                    a: (cov.a - RECONSTRUCTION_VARIANCE) / PIXEL_VARIANCE,
                    b: cov.b / PIXEL_VARIANCE,
                    c: (cov.c - RECONSTRUCTION_VARIANCE) / PIXEL_VARIANCE,
                };
                let (s, t) = (
                    (3.0 * rng.next() - 1.0) as f32,
                    (3.0 * rng.next() - 1.0) as f32,
                );
                let mut tex = Texture::new();
                tex.set_level(0, BaseFormat::Rgba, img.clone()).unwrap();
                tex.sampler = sp;
                let rs = ResolvedSampler::new(&tex, 0.0).unwrap();
                assert_eq!(rs.border(), &border);
                let (got, n) = filter_level(&img, &rs, s, t, &m0);
                let want = reference_level(&img, &sp, s, t, &cov);
                assert!(n > 0);
                for (g, r) in got.iter().zip(want) {
                    worst = worst.max((g - r).abs());
                    assert!(
                        (g - r).abs() < 5e-4,
                        "{case} {wrap_s:?} {wrap_t:?} {got:?} {want:?} s {s} t {t} {cov:?}"
                    );
                }
            }
        }
        eprintln!("largest difference {worst}");
    }

    /// Step 3 of the module notes: TRUNCATED_GAUSSIAN_VARIANCE is the
    /// per-axis variance of the weight table as a radial 2D filter, so the
    /// weights really have a one-pixel box's variance.
    #[test]
    fn weight_table_variance() {
        let r2 = (CUTOFF_SIGMAS * CUTOFF_SIGMAS) as f64;
        // Over q = r², the area element is π dq: E[r²] = Σ w q / Σ w.
        let table = weight_table();
        let (num, den) = table
            .iter()
            .enumerate()
            .fold((0.0, 0.0), |(n, d), (k, &w)| {
                let q = (k as f64 + 0.5) / TABLE_SIZE as f64 * r2;
                (n + w as f64 * q, d + w as f64)
            });
        let per_axis = num / den / 2.0;
        assert!(
            (per_axis - TRUNCATED_GAUSSIAN_VARIANCE as f64).abs() < 1e-4,
            "{per_axis}"
        );
        assert!(table.windows(2).all(|p| p[0] > p[1]) && table[TABLE_SIZE - 1] > 0.0);
    }

    /// The receding plane of the quality test: a checkerboard of 8-texel
    /// cells on a 256² texture seen on a ground plane, rotated by 20° in
    /// the texture so footprints are not axis-aligned; (X, Y) are pixel
    /// coordinates of a 256² image, the horizon just above row 0.
    struct Plane {
        cos: f64,
        sin: f64,
    }

    const SIDE: u32 = 256;
    const Y0: f64 = 24.0;

    impl Plane {
        fn new() -> Plane {
            let a = 20f64.to_radians();
            Plane {
                cos: a.cos(),
                sin: a.sin(),
            }
        }

        /// Texel coordinates (u, v) on level 0 at pixel position (x, y).
        fn uv(&self, x: f64, y: f64) -> (f64, f64) {
            let k = SIDE as f64 + Y0;
            let (u, v) = ((x - 128.0) * k / (y + Y0), k * k / (y + Y0));
            (self.cos * u - self.sin * v, self.sin * u + self.cos * v)
        }

        /// (s, t) and their exact derivatives at pixel centre (x, y).
        fn at(&self, x: f64, y: f64) -> (f32, f32, Derivatives) {
            let k = SIDE as f64 + Y0;
            let (u, v) = self.uv(x, y);
            let w = y + Y0;
            // ∂(u, v)/∂(x, y) before the rotation.
            let (ux, uy, vx, vy) = (k / w, -(x - 128.0) * k / (w * w), 0.0, -k * k / (w * w));
            let rot = |a: f64, b: f64| (self.cos * a - self.sin * b, self.sin * a + self.cos * b);
            let (ux, vx) = rot(ux, vx);
            let (uy, vy) = rot(uy, vy);
            let n = SIDE as f64;
            let d = Derivatives {
                ds_dx: (ux / n) as f32,
                dt_dx: (vx / n) as f32,
                ds_dy: (uy / n) as f32,
                dt_dy: (vy / n) as f32,
            };
            ((u / n) as f32, (v / n) as f32, d)
        }
    }

    fn checker(i: i64, j: i64) -> f64 {
        ((i.rem_euclid(256) / 8 + j.rem_euclid(256) / 8) % 2) as f64
    }

    /// The ground truth: the texture (level 0, texels as squares) averaged
    /// over each pixel's exact preimage by `n` x `n` point samples.
    fn ground_truth(plane: &Plane, n: u32) -> Vec<f64> {
        let mut out = Vec::with_capacity((SIDE * SIDE) as usize);
        for y in 0..SIDE {
            for x in 0..SIDE {
                let mut sum = 0.0;
                for b in 0..n {
                    for a in 0..n {
                        let px = x as f64 + (a as f64 + 0.5) / n as f64;
                        let py = y as f64 + (b as f64 + 0.5) / n as f64;
                        let (u, v) = plane.uv(px, py);
                        sum += checker(u.floor() as i64, v.floor() as i64);
                    }
                }
                out.push(sum / (n * n) as f64);
            }
        }
        out
    }

    /// RMSE of a filter against the truth over the image.
    fn rmse(plane: &Plane, truth: &[f64], f: impl Fn(f32, f32, &Derivatives) -> f32) -> f64 {
        let mut sum = 0.0;
        for y in 0..SIDE {
            for x in 0..SIDE {
                let (s, t, d) = plane.at(x as f64 + 0.5, y as f64 + 0.5);
                let e = f(s, t, &d) as f64 - truth[(y * SIDE + x) as usize];
                sum += e * e;
            }
        }
        (sum / (SIDE * SIDE) as f64).sqrt()
    }

    /// Issue 3's quality order on the receding checkerboard, against a
    /// ground truth of 32 x 32 samples per pixel over its exact preimage:
    /// trilinear (GL 1.5 §3.8.9) > anisotropic 16x
    /// (EXT_texture_filter_anisotropic) > EWA.
    #[test]
    fn quality_order_on_receding_checkerboard() {
        let plane = Plane::new();
        let start = std::time::Instant::now();
        let truth = ground_truth(&plane, 32);
        let t_truth = start.elapsed();
        let mut tex = pyramid(256, |i, j| checker(i as i64, j as i64) as f32);
        let start = std::time::Instant::now();
        let tri = rmse(&plane, &truth, |s, t, d| {
            tex.sample(s, t, lod::lambda(d, 256.0, 256.0))[0]
        });
        let t_tri = start.elapsed();
        tex.sampler.max_anisotropy = 16.0;
        let start = std::time::Instant::now();
        let aniso = rmse(&plane, &truth, |s, t, d| {
            tex.sample_footprint(s, t, d, 0.0)[0]
        });
        let t_aniso = start.elapsed();
        tex.sampler.area_filter = AreaFilter::Ewa;
        let start = std::time::Instant::now();
        let ewa = rmse(&plane, &truth, |s, t, d| {
            tex.sample_footprint(s, t, d, 0.0)[0]
        });
        let t_ewa = start.elapsed();
        eprintln!(
            "RMSE trilinear {tri:.5} ({t_tri:?}), aniso16 {aniso:.5} ({t_aniso:?}), \
             EWA {ewa:.5} ({t_ewa:?}); truth {t_truth:?}"
        );
        assert!(aniso < tri, "aniso {aniso} trilinear {tri}");
        assert!(ewa < aniso, "EWA {ewa} aniso {aniso}");
    }
}
