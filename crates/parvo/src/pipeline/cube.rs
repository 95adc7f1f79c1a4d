//! The fragment stage's cube-map units (ARB_texture_cube_map,
//! ARB_seamless_cube_map): a unit bound to a complete cube map samples it
//! in direction (s/q, t/q, r/q) per pixel (GL 1.5 §3.8.6; the divide is
//! skipped where q is 1 throughout the draw, as for 2D units).
//!
//! Per block, in lanes: the direction, its face ([`major_face`]) and the
//! face's (s, t) ([`face_coords`]) of every pixel of the live groups. Then
//! without the seamless option:
//!
//! - a quad whose four pixels select one face is exactly a 2D quad of that
//!   face: λ per quad from its differences ([`ResolvedSampler::pick_levels`]
//!   over all quads at once), and groups of four quads, or pairs, that lie
//!   on one face go through that face's SIMD lane sampler
//!   ([`ResolvedSampler::sample_lanes_wide`], [`ResolvedSampler::sample_lanes`]),
//!   else quad by quad ([`ResolvedSampler::sample_quad`]);
//! - a quad whose pixels select different faces is sampled pixel by pixel
//!   ([`CubeSampler::sample_quad_pixel`]: each pixel's footprint is the
//!   quad's four directions projected onto its own face).
//!
//! With the seamless option every pixel goes the per-pixel way, through
//! the seamless filters. Either way the choice depends on the directions
//! alone, so the image is the same on every instruction set.
//!
//! [`ResolvedSampler::pick_levels`]: crate::texture::ResolvedSampler::pick_levels
//! [`ResolvedSampler::sample_lanes_wide`]: crate::texture::ResolvedSampler::sample_lanes_wide
//! [`ResolvedSampler::sample_lanes`]: crate::texture::ResolvedSampler::sample_lanes
//! [`ResolvedSampler::sample_quad`]: crate::texture::ResolvedSampler::sample_quad

use super::env::BlockColors;
use crate::raster::{Bits, Block, BLOCK_PIXELS, BLOCK_QUADS, GROUP};
use crate::texture::cube::{face_coords, major_face, CubeSampler};
use crate::texture::lanes::{LANES, WIDE};

/// [`sample_block`]'s number for a quad whose pixels select different
/// faces.
const MIXED: u8 = u8::MAX;

/// A cube unit's texels at the live quads (bit q of `quads`) of a block,
/// into `out`. `v` are the unit's s, t, r, q varyings, `projective` whether
/// q varies over the draw; `s`, `t` are scratch lanes for the face
/// coordinates; `groups` the live groups of sixteen lanes. Inlined into
/// the fragment stage's per-instruction-set functions.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn sample_block(
    cube: &CubeSampler,
    v: [&[f32; BLOCK_PIXELS]; 4],
    projective: bool,
    s: &mut [f32; BLOCK_PIXELS],
    t: &mut [f32; BLOCK_PIXELS],
    groups: u8,
    quads: u16,
    out: &mut BlockColors,
) {
    let [vs, vt, vr, vq] = v;
    let mut dir = [[0.0f32; BLOCK_PIXELS]; 3];
    let mut face = [0u8; BLOCK_PIXELS];
    // Plain loops over the live groups' lanes.
    for g in Bits(groups as u64) {
        let lanes = g * GROUP..g * GROUP + GROUP;
        if projective {
            for p in lanes.clone() {
                dir[0][p] = vs[p] / vq[p];
                dir[1][p] = vt[p] / vq[p];
                dir[2][p] = vr[p] / vq[p];
            }
        } else {
            for p in lanes.clone() {
                dir[0][p] = vs[p];
                dir[1][p] = vt[p];
                dir[2][p] = vr[p];
            }
        }
        for p in lanes {
            let (x, y, z) = (dir[0][p], dir[1][p], dir[2][p]);
            let f = major_face(x, y, z);
            let (fs, ft) = face_coords(f, x, y, z);
            face[p] = f;
            s[p] = fs;
            t[p] = ft;
        }
    }
    // Each live quad's face, or MIXED.
    let mut quad_face = [MIXED; BLOCK_QUADS];
    for q in Bits(quads as u64) {
        let f = &face[4 * q..4 * q + 4];
        if f[1] == f[0] && f[2] == f[0] && f[3] == f[0] {
            quad_face[q] = f[0];
        }
    }
    let mut per_pixel = 0u16;
    if cube.is_seamless() {
        per_pixel = quads;
    } else {
        let picks = cube.face(0).pick_levels::<BLOCK_QUADS>(s, t);
        let picks = picks.as_ref();
        for group in 0..BLOCK_PIXELS / WIDE {
            let live = ((quads >> (4 * group)) & 0xF) as u8;
            let mut single = 0u8;
            for k in 0..4 {
                if live & (1 << k) != 0 && quad_face[4 * group + k] != MIXED {
                    single |= 1 << k;
                }
            }
            per_pixel |= ((live & !single) as u16) << (4 * group);
            if single == 0 {
                continue;
            }
            // Sixteen lanes when the single-face quads share their face.
            let r = group * WIDE..group * WIDE + WIDE;
            if let Some(f) = shared_face(&quad_face[4 * group..4 * group + 4], single) {
                let wide = cube.face(f).sample_lanes_wide(
                    s[r.clone()].try_into().expect("16 lanes"),
                    t[r.clone()].try_into().expect("16 lanes"),
                    single,
                    picks,
                    4 * group,
                );
                if let Some(texels) = wide {
                    store_lanes(out, r.start, &texels);
                    continue;
                }
            }
            for half in 0..2 {
                let pair = 2 * group + half;
                let live = (single >> (2 * half)) & 0b11;
                if live == 0 {
                    continue;
                }
                let r = pair * LANES..pair * LANES + LANES;
                if let Some(f) = shared_face(&quad_face[2 * pair..2 * pair + 2], live) {
                    let lanes = cube.face(f).sample_lanes(
                        s[r.clone()].try_into().expect("8 lanes"),
                        t[r.clone()].try_into().expect("8 lanes"),
                        live,
                        picks,
                        2 * pair,
                    );
                    if let Some(texels) = lanes {
                        store_lanes(out, r.start, &texels);
                        continue;
                    }
                }
                for q in Bits((live as u64) << (2 * pair)) {
                    let f = quad_face[q] as usize;
                    let texels = cube
                        .face(f)
                        .sample_quad(Block::quad_of(s, q), Block::quad_of(t, q));
                    for (i, texel) in texels.iter().enumerate() {
                        for (o, c) in out.iter_mut().zip(texel) {
                            o[4 * q + i] = *c;
                        }
                    }
                }
            }
        }
    }
    for q in Bits(per_pixel as u64) {
        let dirs: [[f32; 3]; 4] =
            std::array::from_fn(|i| [dir[0][4 * q + i], dir[1][4 * q + i], dir[2][4 * q + i]]);
        for i in 0..4 {
            let texel = cube.sample_quad_pixel(&dirs, i);
            for (o, c) in out.iter_mut().zip(texel) {
                o[4 * q + i] = c;
            }
        }
    }
}

/// The face the quads in `live` (bit k: `faces[k]`) all lie on, if one.
#[inline(always)]
fn shared_face(faces: &[u8], live: u8) -> Option<usize> {
    let lead = faces[live.trailing_zeros() as usize];
    (0..faces.len())
        .filter(|&k| live & (1 << k) != 0)
        .all(|k| faces[k] == lead)
        .then_some(lead as usize)
}

/// Texels of `N` lanes into lanes `start..start + N` of a block's colours.
#[inline(always)]
fn store_lanes<const N: usize>(out: &mut BlockColors, start: usize, texels: &[[f32; N]; 4]) {
    for (o, c) in out.iter_mut().zip(texels) {
        o[start..start + N].copy_from_slice(c);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cpu::Isa;
    use crate::texture::{AreaFilter, BaseFormat, CubeFace, MagFilter, MinFilter, Texture, Wrap};

    /// xorshift64*.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f32 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            ((self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 40) as f32) / (1u64 << 24) as f32
        }
    }

    /// A 16x16 cube map with a full pyramid of random texels.
    fn noisy_cube() -> Texture {
        let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
        let mut tex = Texture::new_cube();
        for face in CubeFace::ALL {
            let mut n = 16;
            let mut level = 0;
            while n >= 1 {
                let px: Vec<[f32; 4]> = (0..n * n)
                    .map(|_| [rng.next(), rng.next(), rng.next(), rng.next()])
                    .collect();
                tex.upload_face(face, level, BaseFormat::Rgba, n, n, Some(&px))
                    .unwrap();
                n /= 2;
                level += 1;
            }
        }
        tex
    }

    /// Blocks of directions: per quad a base direction (random, some on
    /// face edges and corners) and a footprint of random size, so that
    /// quads lie on one face or straddle two or three, and footprints
    /// magnify and minify; and some special values.
    fn blocks() -> Vec<[[f32; BLOCK_PIXELS]; 4]> {
        let mut rng = Rng(12345);
        let mut out = Vec::new();
        for b in 0..24 {
            let mut v = [[0.0f32; BLOCK_PIXELS]; 4];
            for q in 0..BLOCK_QUADS {
                let mut base: [f32; 3] = std::array::from_fn(|_| 2.0 * rng.next() - 1.0);
                if q % 3 == 0 {
                    // On an edge or a corner.
                    let k = (rng.next() * 3.0) as usize % 3;
                    base[k] = base[(k + 1) % 3];
                    if q % 2 == 0 {
                        base[(k + 2) % 3] = -base[k];
                    }
                }
                let scale = [1e-4, 1e-3, 1e-2, 0.05, 0.3][(q + b) % 5];
                let dx: [f32; 3] = std::array::from_fn(|_| scale * (rng.next() - 0.5));
                let dy: [f32; 3] = std::array::from_fn(|_| scale * (rng.next() - 0.5));
                for i in 0..4 {
                    let (fx, fy) = ((i & 1) as f32, (i >> 1) as f32);
                    for c in 0..3 {
                        v[c][4 * q + i] = base[c] + fx * dx[c] + fy * dy[c];
                    }
                    v[3][4 * q + i] = 0.5 + rng.next();
                }
            }
            if b == 23 {
                // Zeros, NaN, infinities, huge values.
                let special = [
                    0.0,
                    -0.0,
                    f32::NAN,
                    f32::INFINITY,
                    -f32::INFINITY,
                    1e30,
                    -1e-30,
                ];
                for p in 0..BLOCK_PIXELS {
                    for (c, lane) in v.iter_mut().enumerate().take(3) {
                        if (p + c) % 3 == 0 {
                            lane[p] = special[(p / 3 + c) % special.len()];
                        }
                    }
                }
            }
            out.push(v);
        }
        out
    }

    /// GL 1.5 §3.8.6 and §3.8.8 per block, and ARCHITECTURE.md's rule of
    /// one image for every instruction set: the block path (lane samplers
    /// for quads on one face, quad by quad, per pixel for quads across
    /// faces) gives, bit for bit, what the
    /// per-pixel reference [`CubeSampler::sample_quad_pixel`] gives, under
    /// every min and mag filter, wrap mode, anisotropy and the seamless
    /// option, on every instruction set; EWA matches the reference up to
    /// rounding.
    #[test]
    fn block_path_matches_the_per_pixel_reference() {
        let mut tex = noisy_cube();
        let blocks = blocks();
        let mut cases = 0;
        for min in [
            MinFilter::Nearest,
            MinFilter::Linear,
            MinFilter::NearestMipmapNearest,
            MinFilter::LinearMipmapNearest,
            MinFilter::NearestMipmapLinear,
            MinFilter::LinearMipmapLinear,
        ] {
            for (mag, aniso, area) in [
                (MagFilter::Nearest, 1.0, AreaFilter::None),
                (MagFilter::Linear, 1.0, AreaFilter::None),
                (MagFilter::Linear, 4.0, AreaFilter::None),
                (MagFilter::Linear, 1.0, AreaFilter::Ewa),
            ] {
                for wrap in [Wrap::ClampToEdge, Wrap::Repeat, Wrap::ClampToBorder] {
                    tex.sampler.min_filter = min;
                    tex.sampler.mag_filter = mag;
                    tex.sampler.max_anisotropy = aniso;
                    tex.sampler.area_filter = area;
                    tex.sampler.wrap_s = wrap;
                    tex.sampler.wrap_t = wrap;
                    tex.sampler.border_color = [0.2, 0.4, 0.6, 0.8];
                    for seamless in [false, true] {
                        let reference =
                            CubeSampler::new(&tex, 0.25, Isa::Baseline, seamless).unwrap();
                        for isa in [Isa::Baseline, Isa::Avx2, Isa::Avx512] {
                            if !isa.is_supported() {
                                continue;
                            }
                            let cube = CubeSampler::new(&tex, 0.25, isa, seamless).unwrap();
                            for (b, v) in blocks.iter().enumerate() {
                                for projective in [false, true] {
                                    let mut s = [0.0; BLOCK_PIXELS];
                                    let mut t = [0.0; BLOCK_PIXELS];
                                    let mut out = [[0.0; BLOCK_PIXELS]; 4];
                                    let quads = if b % 4 == 3 {
                                        0b1011_0110_1001_0111
                                    } else {
                                        0xFFFF
                                    };
                                    let groups = 0b1111;
                                    let lanes = [&v[0], &v[1], &v[2], &v[3]];
                                    sample_block(
                                        &cube, lanes, projective, &mut s, &mut t, groups, quads,
                                        &mut out,
                                    );
                                    for q in Bits(quads as u64) {
                                        let dirs: [[f32; 3]; 4] = std::array::from_fn(|i| {
                                            let p = 4 * q + i;
                                            let w = if projective { v[3][p] } else { 1.0 };
                                            if projective {
                                                [v[0][p] / w, v[1][p] / w, v[2][p] / w]
                                            } else {
                                                [v[0][p], v[1][p], v[2][p]]
                                            }
                                        });
                                        for i in 0..4 {
                                            let want = reference.sample_quad_pixel(&dirs, i);
                                            let got: [f32; 4] =
                                                std::array::from_fn(|c| out[c][4 * q + i]);
                                            let same = if area == AreaFilter::Ewa
                                                && !seamless
                                                && min.uses_mipmaps()
                                            {
                                                got.iter().zip(&want).all(|(a, b)| {
                                                    (a - b).abs() < 1e-5
                                                        || (a.is_nan() && b.is_nan())
                                                })
                                            } else {
                                                got.map(f32::to_bits) == want.map(f32::to_bits)
                                            };
                                            assert!(same, "{min:?} {mag:?} {aniso} {area:?} {wrap:?} seamless {seamless} {isa:?} block {b} quad {q} pixel {i}: {got:?} vs {want:?} dirs {dirs:?}");
                                        }
                                    }
                                    cases += 1;
                                }
                            }
                        }
                    }
                }
            }
        }
        assert!(cases > 1000);
    }
}
