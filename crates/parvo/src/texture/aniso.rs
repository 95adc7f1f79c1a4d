//! Anisotropic filtering (EXT_texture_filter_anisotropic, section 3.8.5 of
//! the extension's additions to GL 1.2).
//!
//! With the texel-space derivative vectors of the footprint,
//! `Px = |(∂u/∂x, ∂v/∂x)|` and `Py = |(∂u/∂y, ∂v/∂y)|` (exact lengths, the
//! same ones ρ of GL 1.5 eq. 3.18 takes), `Pmax = max(Px, Py)` and
//! `Pmin = min(Px, Py)`:
//!
//! - `N = min(⌈Pmax / Pmin⌉, maxAniso)` probes,
//! - `λ' = log2(Pmax / N)`, which replaces `log2 ρ`; the unit's and the
//!   object's biases and the MIN/MAX_LOD clamp then apply as usual,
//! - probe `i = 1..N` at the pixel offset `i / (N + 1) − ½` along the screen
//!   axis of the longer vector (x if `Px > Py`, else y), each filtered by the
//!   texture's own min/mag filter at `λ'` (trilinear for
//!   GL_LINEAR_MIPMAP_LINEAR), and the mean of the probes is the result.
//!
//! Choices the extension leaves open, documented here:
//!
//! - `maxAniso` is GL_TEXTURE_MAX_ANISOTROPY_EXT clamped to
//!   [1, [`MAX_ANISOTROPY`]] and rounded down to an integer, so a fractional
//!   setting never takes more probes than asked for.
//! - `Pmin = 0` with `Pmax > 0` (a footprint collapsed to a line) gives
//!   `N = maxAniso`; `Pmax = 0` gives one probe (magnification).
//! - With one probe the result is exactly the isotropic
//!   [`Texture::sample`] at `λ = log2 ρ` plus the unit bias, so
//!   GL_TEXTURE_MAX_ANISOTROPY_EXT = 1 (and isotropic footprints) cost and
//!   return what the plain path does, bit for bit.
//! - The filter applies whatever the min filter is; with GL_NEAREST or
//!   GL_LINEAR (no mipmaps) the probes all read the base level, which
//!   still supersamples the footprint.

use super::object::MAX_ANISOTROPY;
#[cfg(doc)]
use super::Texture;
use super::{lod, Derivatives, ResolvedSampler};

/// The most probes a degree of anisotropy `max_aniso` allows: clamped to
/// [1, [`MAX_ANISOTROPY`]], NaN as 1, rounded down.
#[inline]
pub fn probe_cap(max_aniso: f32) -> f32 {
    if max_aniso.is_nan() {
        1.0
    } else {
        max_aniso.clamp(1.0, MAX_ANISOTROPY).floor()
    }
}

/// The probes of one anisotropic sample: how many, at which λ', and the
/// step in (s, t) from one pixel edge to the other along the major axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Probes {
    /// N, in [1, [`MAX_ANISOTROPY`]].
    pub count: u32,
    /// λ' = log2(Pmax / N), before biases and clamps.
    pub lambda: f32,
    /// (∂s, ∂t) along the screen axis of the longer derivative vector.
    pub axis: [f32; 2],
}

impl Probes {
    /// The probes for derivatives `d` on a `width` x `height` level with a
    /// degree of anisotropy `max_aniso` (clamped to [1, MAX_ANISOTROPY],
    /// NaN as 1, rounded down).
    pub fn new(d: &Derivatives, width: f32, height: f32, max_aniso: f32) -> Probes {
        Probes::new_with_cap(d, width, height, probe_cap(max_aniso))
    }

    /// [`Probes::new`] with the cap on N already resolved ([`probe_cap`]).
    #[inline(always)]
    pub fn new_with_cap(d: &Derivatives, width: f32, height: f32, cap: f32) -> Probes {
        let [dudx, dvdx, dudy, dvdy] = d.in_texels(width, height);
        let px = (dudx * dudx + dvdx * dvdx).sqrt();
        let py = (dudy * dudy + dvdy * dvdy).sqrt();
        let (pmax, pmin, axis) = if px > py {
            (px, py, [d.ds_dx, d.dt_dx])
        } else {
            (py, px, [d.ds_dy, d.dt_dy])
        };
        // ⌈Pmax / Pmin⌉ capped in float first: the ratio may be ∞ or NaN
        // (0 / 0, which `max` maps to 1).
        let count = (pmax / pmin).ceil().max(1.0).min(cap) as u32;
        Probes {
            count,
            // The engine's log2 (as λ = log2 ρ uses), not libm's.
            lambda: lod::log2(pmax / count as f32),
            axis,
        }
    }

    /// The pixel offset of probe `i` (1-based) along the axis:
    /// `i / (N + 1) − ½`.
    #[inline]
    pub fn offset(&self, i: u32) -> f32 {
        i as f32 / (self.count + 1) as f32 - 0.5
    }
}

/// The per-footprint part of an anisotropic sample, resolved once for the
/// four pixels of a quad: the probes, and λ' with the unit's bias.
#[derive(Debug, Clone, Copy)]
pub struct AnisoFootprint {
    probes: Probes,
    /// λ' plus the unit's bias.
    lambda: f32,
}

impl AnisoFootprint {
    /// The probes for footprint `d` under `rs` (its base size, degree of
    /// anisotropy and unit bias).
    #[inline]
    pub fn new(rs: &ResolvedSampler, d: &Derivatives) -> AnisoFootprint {
        let [w, h] = rs.base_size();
        let probes = Probes::new(d, w, h, rs.max_anisotropy());
        AnisoFootprint {
            probes,
            lambda: probes.lambda + rs.unit_bias(),
        }
    }

    /// The anisotropic sample at (s, t); `plain` is the plain path's λ
    /// ([`ResolvedSampler::plain_lambda`] of the same footprint), which one
    /// probe uses.
    #[inline]
    pub fn sample(&self, rs: &ResolvedSampler, s: f32, t: f32, plain: f32) -> [f32; 4] {
        let probes = &self.probes;
        if probes.count <= 1 {
            return rs.sample(s, t, plain);
        }
        let mut sum = [0.0f32; 4];
        for i in 1..=probes.count {
            let o = probes.offset(i);
            let texel = rs.sample(s + o * probes.axis[0], t + o * probes.axis[1], self.lambda);
            for (acc, c) in sum.iter_mut().zip(texel) {
                *acc += c;
            }
        }
        let inv = 1.0 / probes.count as f32;
        sum.map(|c| (c * inv).min(1.0))
    }
}

/// Anisotropic sample at (s, t) with footprint `d` and the unit's LOD bias
/// of `rs`, per EXT_texture_filter_anisotropic (see the module notes).
/// Expects finite inputs ([`ResolvedSampler::sample_footprint`] checks
/// them).
pub fn sample_anisotropic(rs: &ResolvedSampler, s: f32, t: f32, d: &Derivatives) -> [f32; 4] {
    AnisoFootprint::new(rs, d).sample(rs, s, t, rs.plain_lambda(d))
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::texture::{BaseFormat, MagFilter, MinFilter, Texture, Wrap};

    /// Derivatives of `sx` texels per pixel along x (on u) and `ty` along y
    /// (on v) on a `size` x `size` level.
    fn axes(sx: f32, ty: f32, size: f32) -> Derivatives {
        Derivatives {
            ds_dx: sx / size,
            dt_dx: 0.0,
            ds_dy: 0.0,
            dt_dy: ty / size,
        }
    }

    /// A `size` x `size` luminance texture with every level built by 2x2
    /// box filtering from `texel(i, j)` at level 0, in f32 then stored.
    pub(crate) fn pyramid(size: u32, texel: impl Fn(u32, u32) -> f32) -> Texture {
        let mut tex = Texture::new();
        let mut level: Vec<f32> = (0..size * size)
            .map(|k| texel(k % size, k / size))
            .collect();
        let mut n = size;
        let mut l = 0;
        loop {
            let px: Vec<[f32; 4]> = level.iter().map(|&v| [v, v, v, 1.0]).collect();
            tex.upload(l, BaseFormat::Luminance, n, n, Some(&px))
                .unwrap();
            if n == 1 {
                break;
            }
            let m = n / 2;
            let at = |i: u32, j: u32| level[(j * n + i) as usize];
            level = (0..m * m)
                .map(|k| {
                    let (i, j) = (2 * (k % m), 2 * (k / m));
                    (at(i, j) + at(i + 1, j) + at(i, j + 1) + at(i + 1, j + 1)) / 4.0
                })
                .collect();
            n = m;
            l += 1;
        }
        tex.sampler.min_filter = MinFilter::LinearMipmapLinear;
        tex.sampler.mag_filter = MagFilter::Linear;
        tex
    }

    /// EXT_texture_filter_anisotropic §3.8.5: N = min(⌈Pmax/Pmin⌉,
    /// maxAniso), λ' = log2(Pmax/N), probes along the longer vector at
    /// i/(N+1) − ½.
    #[test]
    fn probe_count_lambda_and_offsets() {
        let p = Probes::new(&axes(8.0, 1.0, 64.0), 64.0, 64.0, 16.0);
        assert_eq!(p.count, 8);
        assert_eq!(p.lambda, 0.0);
        assert_eq!(p.axis, [8.0 / 64.0, 0.0]);
        assert_eq!(p.offset(1), 1.0 / 9.0 - 0.5);
        assert_eq!(p.offset(8), 8.0 / 9.0 - 0.5);
        // Capped: 32:2 wants 16 probes, 4x gives 4 at log2(32/4) = 3.
        let p = Probes::new(&axes(2.0, 32.0, 64.0), 64.0, 64.0, 4.0);
        assert_eq!((p.count, p.lambda, p.axis), (4, 3.0, [0.0, 32.0 / 64.0]));
        // ⌈3.5⌉ = 4; a fractional maxAniso rounds down.
        let p = Probes::new(&axes(7.0, 2.0, 64.0), 64.0, 64.0, 16.0);
        assert_eq!(p.count, 4);
        let p = Probes::new(&axes(7.0, 2.0, 64.0), 64.0, 64.0, 2.9);
        assert_eq!(p.count, 2);
        // Degenerate footprints.
        let p = Probes::new(&axes(4.0, 0.0, 64.0), 64.0, 64.0, 16.0);
        assert_eq!((p.count, p.lambda), (16, -2.0));
        let p = Probes::new(&axes(0.0, 0.0, 64.0), 64.0, 64.0, 16.0);
        assert_eq!((p.count, p.lambda), (1, f32::NEG_INFINITY));
        // Out-of-range settings clamp; NaN is 1.
        assert_eq!(
            Probes::new(&axes(64.0, 1.0, 64.0), 64.0, 64.0, 99.0).count,
            16
        );
        assert_eq!(
            Probes::new(&axes(64.0, 1.0, 64.0), 64.0, 64.0, f32::NAN).count,
            1
        );
    }

    /// EXT_texture_filter_anisotropic: with TEXTURE_MAX_ANISOTROPY_EXT = 1
    /// the GL filters apply unchanged: the footprint entry point returns
    /// bit for bit what the plain path (λ = log2 ρ + unit bias) does, for
    /// every min filter and many footprints.
    #[test]
    fn anisotropy_one_is_the_plain_path_bitwise() {
        let mut tex = pyramid(64, |i, j| ((i * 7 + j * 13) % 17) as f32 / 16.0);
        let mut seed = 0x1234_5678u32;
        let mut rnd = move || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            seed as f32 / u32::MAX as f32
        };
        for min in [
            MinFilter::Nearest,
            MinFilter::Linear,
            MinFilter::NearestMipmapNearest,
            MinFilter::LinearMipmapNearest,
            MinFilter::NearestMipmapLinear,
            MinFilter::LinearMipmapLinear,
        ] {
            tex.sampler.min_filter = min;
            for _ in 0..500 {
                let (s, t) = (rnd() * 3.0 - 1.0, rnd() * 3.0 - 1.0);
                let d = Derivatives {
                    ds_dx: (rnd() - 0.5) * 0.5,
                    dt_dx: (rnd() - 0.5) * 0.05,
                    ds_dy: (rnd() - 0.5) * 0.01,
                    dt_dy: (rnd() - 0.5) * 0.3,
                };
                let bias = rnd() * 2.0 - 1.0;
                let plain = tex.sample(s, t, lod::lambda(&d, 64.0, 64.0) + bias);
                tex.sampler.max_anisotropy = 1.0;
                let one = tex.sample_footprint(s, t, &d, bias);
                assert_eq!(one.map(f32::to_bits), plain.map(f32::to_bits), "{min:?}");
                let rs = ResolvedSampler::new(&tex, bias).unwrap();
                assert_eq!(sample_anisotropic(&rs, s, t, &d), plain, "{min:?}");
                // An isotropic footprint needs one probe at 16x too.
                tex.sampler.max_anisotropy = 16.0;
                let iso = Derivatives {
                    dt_dy: d.ds_dx,
                    ds_dy: -d.dt_dx,
                    ..d
                };
                let plain = tex.sample(s, t, lod::lambda(&iso, 64.0, 64.0) + bias);
                assert_eq!(tex.sample_footprint(s, t, &iso, bias), plain, "{min:?}");
            }
        }
    }

    use crate::texture::lod;

    /// EXT_texture_filter_anisotropic: on a receding checkerboard
    /// footprint (8:1, the long axis across the cells), 16x averages the
    /// footprint far better than trilinear, which blurs by the long axis.
    #[test]
    fn receding_checkerboard_footprint_beats_trilinear() {
        // Cells of 8 texels; the footprint is 8 texels along v (across
        // the checks, where its box average is a triangle wave) and 1 along
        // u (where it stays sharp).
        let cell = |i: i32, j: i32| ((i.rem_euclid(64) / 8 + j.rem_euclid(64) / 8) % 2) as f64;
        let mut tex = pyramid(64, |i, j| cell(i as i32, j as i32) as f32);
        tex.sampler.wrap_s = Wrap::Repeat;
        tex.sampler.wrap_t = Wrap::Repeat;
        let d = axes(1.0, 8.0, 64.0);
        let (mut err_tri, mut err_aniso) = (0.0f64, 0.0f64);
        for k in 0..64 {
            let (s, t) = (
                (k as f32 * 0.61 + 0.25) / 64.0,
                (k as f32 * 0.37 + 3.0) / 64.0,
            );
            // The exact box average over the 1 x 8-texel footprint, by
            // 64 x 64 point samples of level 0.
            let mut truth = 0.0f64;
            for a in 0..64 {
                for b in 0..64 {
                    let u = s * 64.0 + (a as f32 + 0.5) / 64.0 - 0.5;
                    let v = t * 64.0 + 8.0 * ((b as f32 + 0.5) / 64.0 - 0.5);
                    let (i, j) = (u.floor() as i32, v.floor() as i32);
                    truth += cell(i, j);
                }
            }
            truth /= 4096.0;
            tex.sampler.max_anisotropy = 1.0;
            let tri = tex.sample_footprint(s, t, &d, 0.0)[0] as f64;
            tex.sampler.max_anisotropy = 16.0;
            let an = tex.sample_footprint(s, t, &d, 0.0)[0] as f64;
            err_tri += (tri - truth).abs();
            err_aniso += (an - truth).abs();
        }
        let (err_tri, err_aniso) = (err_tri / 64.0, err_aniso / 64.0);
        assert!(
            err_aniso < 0.35 * err_tri,
            "aniso {err_aniso} trilinear {err_tri}"
        );
        assert!(err_aniso < 0.05, "aniso {err_aniso}");
    }

    /// EXT_texture_filter_anisotropic: a constant texture stays constant
    /// under any footprint; results stay in [0, 1].
    #[test]
    fn constant_texture_and_range() {
        let tex = {
            let mut t = pyramid(16, |_, _| 0.6);
            t.sampler.max_anisotropy = 16.0;
            t
        };
        let want = tex.sample(0.3, 0.3, 0.0);
        for (sx, ty) in [(1.0, 30.0), (50.0, 0.5), (3.0, 3.0), (1e6, 1.0)] {
            let got = tex.sample_footprint(0.3, 0.7, &axes(sx, ty, 16.0), 0.0);
            for k in 0..4 {
                assert!((got[k] - want[k]).abs() < 1e-6, "{got:?}");
            }
        }
    }
}
