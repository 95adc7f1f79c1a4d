//! Bump mapping, a parvo extension: a texture unit whose environment mode
//! is GL_BUMP_PARVO perturbs the per-pixel normal before the lighting
//! equation runs, and adds no colour of its own.
//!
//! # What the unit's texture holds
//!
//! [`Bump::map`] says (GL_BUMP_MAP_PARVO):
//!
//! - [`BumpMap::Height`] (GL_HEIGHT_MAP_PARVO, the initial value): a
//!   height field h(s, t) in [0, 1] — the texel's L, I or R, or A for a
//!   GL_ALPHA texture. Blinn's method ("Simulation of wrinkled surfaces",
//!   SIGGRAPH 1978): the surface P displaced along its unit normal by
//!   B = scale·h has the normal
//!
//!   ```text
//!   N' = N + (B_u (N × P_v) − B_v (N × P_u)) / |N|
//!   ```
//!
//!   to first order. With the surface's tangent T̂ (along P_u, increasing s),
//!   bitangent B̂ = ±N̂ × T̂ (along P_v) and |P_u| = |P_v| = 1/r, this is
//!   N̂' ∝ N̂ − scale·r·(∂h/∂s·T̂ + ∂h/∂t·B̂). The derivatives are central
//!   differences of the unit's filtered texture (its own filters: bilinear
//!   for GL_LINEAR) at ±½ texel of the base level along s and t:
//!   ∂h/∂s = (h(s + ½/W, t) − h(s − ½/W, t))·W, ∂h/∂t likewise with H.
//!   r is the texture-to-object ratio, 1/|t| for the tangent t the
//!   application gave (units of s per object-space unit along the
//!   surface): a tangent of length |∂P/∂s| makes `scale` a height in
//!   object units, a unit tangent (what [`crate::mesh::tangents`] and
//!   most tools give) a height in units of s. The ratio along t is taken
//!   to be the same (the parameterization is assumed conformal locally).
//!   s and t are the unit's coordinates as it samples them (after texgen
//!   and the TEXTURE matrix), so for object-unit heights the tangent is
//!   ∂P/∂s of that s: a map that the texture matrix repeats n times
//!   wants a tangent n times shorter than the vertex's own ∂P/∂s (its
//!   bumps are then n times steeper, as the same heights squeezed n times
//!   are). With unit tangents the slopes are the map's own however often
//!   it repeats, as a normal map's are.
//! - [`BumpMap::TangentNormal`] (GL_TANGENT_NORMAL_MAP_PARVO): a
//!   tangent-space normal map, RGB = ½ + ½·n with n in the frame
//!   (T̂, B̂, N̂); N̂' ∝ scale·n_x·T̂ + scale·n_y·B̂ + n_z·N̂ (a scale of 1, the
//!   initial value, is the map as stored). The tangent's length does not
//!   count.
//!
//! The frame is built per pixel from the interpolated eye-space normal
//! (normalized), the interpolated eye-space tangent made orthogonal to it
//! (Gram–Schmidt) and normalized, and the handedness (the sign of the
//! interpolated fourth tangent varying; its magnitude is r). The new
//! normal is normalized and, without GL_NORMALIZE, given the interpolated
//! normal's length, as the unbumped per-pixel normal is; a back face of a
//! two-sided draw takes its negation. It goes to
//! `PixelLighting::light_group`, then the units texture the lit colour
//! as they texture any colour (the bump unit itself passes it through), so
//! a colour texture on a later unit under GL_MODULATE gives the textured,
//! bumpy surface.
//!
//! # When it applies
//!
//! The first enabled unit in GL_BUMP_PARVO mode is the bump unit; it
//! implies per-pixel lighting ([`super::Lighting::per_pixel_in`]), so it
//! needs GL_LIGHTING, smooth shading and no glMaterial between the
//! vertices (else the draw lights per vertex and the unit only passes the
//! colour through). Later units in the mode pass the colour through. A
//! combine on another unit may still read the bump unit's texels
//! (ARB_texture_env_crossbar). The tangent reaches the vertex stage as
//! [`super::VertexInput::tangent`] (glTangent*PARVO, the tangent array);
//! it is transformed by the modelview's upper-left 3x3, as a vector in
//! the surface is.
//!
//! # Bad input
//!
//! A zero or non-finite normal, tangent or ratio gives no NaN: a zero
//! normal stays zero, a tangent along the normal (or zero) leaves the
//! normal unperturbed, a non-finite ratio counts as 0 (no height bump).

use super::env::BlockColors;
use super::fragment::ActiveUnit;
use super::lighting::PixelLighting;
use super::state::{DrawState, TexEnvMode};
use super::vertex::{slot, VaryingLayout};
use crate::cpu::Isa;
use crate::raster::{group, group_mut, Bits, Facing, BLOCK_PIXELS, GROUP};
use crate::texture::BaseFormat;
use crate::MAX_TEXTURE_UNITS;
use glam::{Mat3, Vec3};

/// What a bump unit's texture holds (GL_BUMP_MAP_PARVO).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum BumpMap {
    /// GL_HEIGHT_MAP_PARVO (the initial value): heights in [0, 1], Blinn's
    /// method.
    #[default]
    Height,
    /// GL_TANGENT_NORMAL_MAP_PARVO: a tangent-space normal map,
    /// RGB = ½ + ½·n.
    TangentNormal,
}

/// A texture unit's bump-mapping parameters (glTexEnv with
/// GL_BUMP_MAP_PARVO and GL_BUMP_SCALE_PARVO), read when its mode is
/// [`TexEnvMode::Bump`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bump {
    /// What the texture holds.
    pub map: BumpMap,
    /// GL_BUMP_SCALE_PARVO: the height the range [0, 1] of a height map
    /// stands for (see the module's doc), or the factor on a normal map's
    /// x and y. Initially 1.
    pub scale: f32,
}

impl Default for Bump {
    fn default() -> Bump {
        Bump {
            map: BumpMap::Height,
            scale: 1.0,
        }
    }
}

/// The bump unit of a draw with `state`: its first enabled unit whose
/// environment mode is GL_BUMP_PARVO.
pub fn bump_unit(state: &DrawState) -> Option<usize> {
    (0..MAX_TEXTURE_UNITS).find(|&u| {
        state.units[u]
            .as_ref()
            .is_some_and(|unit| unit.env.mode == TexEnvMode::Bump)
    })
}

/// The tangent varyings of a vertex with object-space tangent `t`
/// (x, y, z, w) under the modelview's upper-left 3x3 `m`: the eye-space
/// tangent m·t, then sign(w)·r with the texture-to-object ratio
/// r = 1/|t| (0 when |t| is 0 or not finite). A non-finite eye-space
/// tangent becomes zero.
#[inline]
pub fn eye_tangent(m: &Mat3, t: [f32; 4]) -> [f32; 4] {
    let obj = Vec3::new(t[0], t[1], t[2]);
    let len = obj.length();
    let ratio = if len > 0.0 && len.is_finite() {
        1.0 / len
    } else {
        0.0
    };
    let ratio = if ratio.is_finite() { ratio } else { 0.0 };
    let sign = if t[3] < 0.0 { -1.0 } else { 1.0 };
    let e = *m * obj;
    let e = if e.is_finite() { e } else { Vec3::ZERO };
    [e.x, e.y, e.z, sign * ratio]
}

/// `v` at unit length, or zero when its length is zero or not finite.
#[inline(always)]
fn unit_or_zero(v: [f32; 3]) -> [f32; 3] {
    let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let ok = len > 0.0 && len < f32::INFINITY;
    let inv = if ok { 1.0 / len } else { 0.0 };
    [
        if ok { v[0] * inv } else { 0.0 },
        if ok { v[1] * inv } else { 0.0 },
        if ok { v[2] * inv } else { 0.0 },
    ]
}

/// The frame (T̂, B̂, N̂) of one pixel from its interpolated normal `n`,
/// tangent `t` and fourth tangent varying `w` (handedness times ratio).
#[inline(always)]
fn frame(n: [f32; 3], t: [f32; 3], w: f32) -> [[f32; 3]; 3] {
    let nu = unit_or_zero(n);
    let d = nu[0] * t[0] + nu[1] * t[1] + nu[2] * t[2];
    let tu = unit_or_zero([t[0] - nu[0] * d, t[1] - nu[1] * d, t[2] - nu[2] * d]);
    let sg = if w < 0.0 { -1.0f32 } else { 1.0 };
    let b = [
        (nu[1] * tu[2] - nu[2] * tu[1]) * sg,
        (nu[2] * tu[0] - nu[0] * tu[2]) * sg,
        (nu[0] * tu[1] - nu[1] * tu[0]) * sg,
    ];
    [tu, b, nu]
}

/// Blinn's perturbed normal (unnormalized) of frame `f` for the height's
/// derivatives (∂h/∂s, ∂h/∂t) times scale·r in `k`.
#[inline(always)]
fn blinn(f: &[[f32; 3]; 3], k: [f32; 2]) -> [f32; 3] {
    let [tu, b, nu] = f;
    [
        nu[0] - (tu[0] * k[0] + b[0] * k[1]),
        nu[1] - (tu[1] * k[0] + b[1] * k[1]),
        nu[2] - (tu[2] * k[0] + b[2] * k[1]),
    ]
}

/// The tangent-space normal `m` (x, y already scaled) in frame `f`
/// (unnormalized).
#[inline(always)]
fn from_tangent_space(f: &[[f32; 3]; 3], m: [f32; 3]) -> [f32; 3] {
    let [tu, b, nu] = f;
    [
        tu[0] * m[0] + b[0] * m[1] + nu[0] * m[2],
        tu[1] * m[0] + b[1] * m[1] + nu[1] * m[2],
        tu[2] * m[0] + b[2] * m[1] + nu[2] * m[2],
    ]
}

/// A draw's bump unit, resolved when the draw starts.
#[derive(Debug, Clone, Copy)]
pub(crate) struct BumpStage {
    /// The unit.
    pub(crate) unit: usize,
    map: BumpMap,
    scale: f32,
    /// Half a texel of the base level along s and t.
    half_texel: [f32; 2],
    /// The base level's width and height: 1 / (twice half a texel).
    size: [f32; 2],
    /// The component holding a height map's heights (0, or 3 for A).
    channel: usize,
    /// The tangent's first varying among the block's varyings after the
    /// colour.
    tangent: usize,
}

impl BumpStage {
    /// The bump unit of a draw with `state` and `layout` whose enabled
    /// units (as the fragment stage resolved them) are `units`, if it
    /// lights per pixel and has one.
    pub(crate) fn new(
        state: &DrawState,
        layout: &VaryingLayout,
        units: &[Option<ActiveUnit<'_>>; MAX_TEXTURE_UNITS],
    ) -> Option<BumpStage> {
        let u = bump_unit(state)?;
        // A cube map has no (s, t) to differentiate along: no bump.
        // Nor does a 3D texture's volume have a surface to bump.
        let au = units[u]
            .as_ref()
            .filter(|au| au.cube.is_none() && au.volume.is_none())?;
        let tangent = layout.tangent()? - slot::TEXCOORDS;
        let bump = au.unit.env.bump;
        let [w, h] = au.sampler.base_size();
        let format = au
            .shadow
            .as_ref()
            .map_or(au.sampler.format(), |s| s.format());
        Some(BumpStage {
            unit: u,
            map: bump.map,
            scale: if bump.scale.is_finite() {
                bump.scale
            } else {
                0.0
            },
            half_texel: [0.5 / w, 0.5 / h],
            size: [w, h],
            channel: if format == BaseFormat::Alpha { 3 } else { 0 },
            tangent,
        })
    }

    /// [`BumpStage::shade`] compiled for the draw's instruction set `isa`
    /// (one the CPU supports), out of line as per-pixel lighting is.
    #[inline(never)]
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn shade_isa(
        &self,
        isa: Isa,
        au: &ActiveUnit<'_>,
        light: &PixelLighting,
        color: &mut BlockColors,
        coords: &mut [[f32; BLOCK_PIXELS]],
        scratch: &mut [[f32; BLOCK_PIXELS]],
        facing: Facing,
        groups: u8,
        quads: u16,
    ) {
        #[cfg(target_arch = "x86_64")]
        {
            #[target_feature(enable = "avx2")]
            #[allow(clippy::too_many_arguments)]
            fn avx2(
                b: &BumpStage,
                au: &ActiveUnit<'_>,
                light: &PixelLighting,
                color: &mut BlockColors,
                coords: &mut [[f32; BLOCK_PIXELS]],
                scratch: &mut [[f32; BLOCK_PIXELS]],
                facing: Facing,
                groups: u8,
                quads: u16,
            ) {
                b.shade(au, light, color, coords, scratch, facing, groups, quads)
            }
            #[target_feature(enable = "avx512f,avx512bw,avx512vl,avx512dq,avx2")]
            #[allow(clippy::too_many_arguments)]
            fn avx512(
                b: &BumpStage,
                au: &ActiveUnit<'_>,
                light: &PixelLighting,
                color: &mut BlockColors,
                coords: &mut [[f32; BLOCK_PIXELS]],
                scratch: &mut [[f32; BLOCK_PIXELS]],
                facing: Facing,
                groups: u8,
                quads: u16,
            ) {
                b.shade(au, light, color, coords, scratch, facing, groups, quads)
            }
            match isa {
                // SAFETY: the fragment stage passes an Isa the CPU
                // supports, so the enabled target features are present.
                Isa::Avx512 => unsafe {
                    avx512(
                        self, au, light, color, coords, scratch, facing, groups, quads,
                    )
                },
                // SAFETY: as above.
                Isa::Avx2 => unsafe {
                    avx2(
                        self, au, light, color, coords, scratch, facing, groups, quads,
                    )
                },
                Isa::Baseline => {
                    self.shade(au, light, color, coords, scratch, facing, groups, quads)
                }
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            let _ = isa;
            self.shade(au, light, color, coords, scratch, facing, groups, quads)
        }
    }

    /// Lights the live `groups` of a block of winding `facing` with the
    /// bumped normal: samples the bump unit `au` at the block's live
    /// `quads` (four times, at ±½ texel along s and t, for a height map;
    /// once for a normal map) into `scratch` (the block's scratch lanes,
    /// the first two for the coordinates), builds each pixel's frame from
    /// the varyings `coords` (those after the colour), perturbs the
    /// normal, and lights it with `light`: the primary colour over
    /// `color`, the secondary (when separate) over the normal's varyings,
    /// as [`PixelLighting::shade`] leaves them.
    #[inline(always)]
    #[allow(clippy::too_many_arguments, clippy::needless_range_loop)]
    fn shade(
        &self,
        au: &ActiveUnit<'_>,
        light: &PixelLighting,
        color: &mut BlockColors,
        coords: &mut [[f32; BLOCK_PIXELS]],
        scratch: &mut [[f32; BLOCK_PIXELS]],
        facing: Facing,
        groups: u8,
        quads: u16,
    ) {
        let (st, lanes) = scratch.split_at_mut(2);
        let [s, t] = st else {
            unreachable!("two coordinate lanes")
        };
        au.coordinates(coords, s, t, groups);
        // Texels: a height map's four samples at (s ± ½, t), (s, t ± ½)
        // texel in lanes 0..16, a normal map's one in lanes 0..4.
        let (texels, shifted) = lanes.split_at_mut(16);
        match self.map {
            BumpMap::Height => {
                let [s2, t2] = &mut shifted[..2] else {
                    unreachable!("two shifted coordinate lanes")
                };
                let [hs, ht] = self.half_texel;
                let offsets = [[hs, 0.0], [-hs, 0.0], [0.0, ht], [0.0, -ht]];
                for (k, d) in offsets.iter().enumerate() {
                    for g in Bits(groups as u64) {
                        let (so, si) = (group_mut(s2, g), group(s, g));
                        for l in 0..GROUP {
                            so[l] = si[l] + d[0];
                        }
                        let (to, ti) = (group_mut(t2, g), group(t, g));
                        for l in 0..GROUP {
                            to[l] = ti[l] + d[1];
                        }
                    }
                    let out: &mut BlockColors = (&mut texels[4 * k..4 * k + 4])
                        .try_into()
                        .expect("four texel lanes");
                    au.sample_block(coords, s2, t2, quads, out);
                }
            }
            BumpMap::TangentNormal => {
                let out: &mut BlockColors =
                    (&mut texels[..4]).try_into().expect("four texel lanes");
                au.sample_block(coords, s, t, quads, out);
            }
        }
        let (nk, length) = light.normal_slots();
        let back = light.lights_back(facing);
        let sign = if back { -1.0f32 } else { 1.0 };
        let tk = self.tangent;
        for g in Bits(groups as u64) {
            let mut n = [[0.0f32; GROUP]; 3];
            let mut v = [[0.0f32; GROUP]; 3];
            let mut tg = [[0.0f32; GROUP]; 4];
            let mut col = [[0.0f32; GROUP]; 4];
            for c in 0..3 {
                n[c] = *group(&coords[nk + c], g);
                v[c] = *group(&coords[nk + 3 + c], g);
            }
            for c in 0..4 {
                tg[c] = *group(&coords[tk + c], g);
            }
            for (dst, src) in col.iter_mut().zip(color.iter()) {
                *dst = *group(src, g);
            }
            let len = length.map(|k| *group(&coords[k], g));
            // The bump per lane: (∂h/∂s, ∂h/∂t) or the decoded normal.
            let mut bump = [[0.0f32; GROUP]; 3];
            match self.map {
                BumpMap::Height => {
                    let ch = self.channel;
                    let (sp, sm) = (group(&texels[ch], g), group(&texels[4 + ch], g));
                    let (tp, tm) = (group(&texels[8 + ch], g), group(&texels[12 + ch], g));
                    for l in 0..GROUP {
                        let r = tg[3][l].abs();
                        let r = if r < f32::INFINITY { r } else { 0.0 };
                        let k = self.scale * r;
                        bump[0][l] = k * ((sp[l] - sm[l]) * self.size[0]);
                        bump[1][l] = k * ((tp[l] - tm[l]) * self.size[1]);
                    }
                }
                BumpMap::TangentNormal => {
                    for c in 0..3 {
                        let (src, f) = (group(&texels[c], g), if c < 2 { self.scale } else { 1.0 });
                        for l in 0..GROUP {
                            bump[c][l] = (2.0 * src[l] - 1.0) * f;
                        }
                    }
                }
            }
            for l in 0..GROUP {
                let f = frame(
                    [n[0][l], n[1][l], n[2][l]],
                    [tg[0][l], tg[1][l], tg[2][l]],
                    tg[3][l],
                );
                let p = match self.map {
                    BumpMap::Height => blinn(&f, [bump[0][l], bump[1][l]]),
                    BumpMap::TangentNormal => {
                        from_tangent_space(&f, [bump[0][l], bump[1][l], bump[2][l]])
                    }
                };
                let has_normal = f[2] != [0.0; 3];
                let u = unit_or_zero(p);
                let s = match &len {
                    Some(len) => sign * len[l],
                    None => sign,
                };
                for c in 0..3 {
                    n[c][l] = if has_normal { u[c] * s } else { 0.0 };
                }
            }
            let mut p = [[0.0f32; GROUP]; 4];
            let mut sec = [[0.0f32; GROUP]; 3];
            light.light_group(back, &n, &v, &col, &mut p, &mut sec);
            for (dst, src) in color.iter_mut().zip(&p) {
                *group_mut(dst, g) = *src;
            }
            if let Some(k) = light.secondary() {
                for c in 0..3 {
                    *group_mut(&mut coords[k + c], g) = sec[c];
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The frame is orthonormal and right-handed for w > 0, mirrored for
    /// w < 0, whatever the tangent's length or its part along the normal
    /// (Gram–Schmidt).
    #[test]
    fn frame_is_orthonormal_with_the_handedness() {
        let n = [0.2, -0.3, 2.0];
        let t = [3.0, 1.0, 1.5];
        for w in [1.0, -1.0, 0.5, -7.0] {
            let [tu, b, nu] = frame(n, t, w);
            let dot = |a: [f32; 3], c: [f32; 3]| a[0] * c[0] + a[1] * c[1] + a[2] * c[2];
            for v in [tu, b, nu] {
                assert!((dot(v, v) - 1.0).abs() < 1e-6);
            }
            assert!(dot(tu, nu).abs() < 1e-6 && dot(b, nu).abs() < 1e-6);
            assert!(dot(tu, b).abs() < 1e-6);
            // T̂ × B̂ = ±N̂.
            let c = [
                tu[1] * b[2] - tu[2] * b[1],
                tu[2] * b[0] - tu[0] * b[2],
                tu[0] * b[1] - tu[1] * b[0],
            ];
            assert!((dot(c, nu) - w.signum()).abs() < 1e-6, "{w}");
        }
    }

    /// Zero, NaN and infinite inputs give finite frames and normals.
    #[test]
    fn degenerate_frames_are_finite() {
        let bad = [0.0, f32::NAN, f32::INFINITY, -f32::INFINITY, 1e30, 1e-30];
        for &a in &bad {
            for &b in &bad {
                let f = frame([a, 0.0, b], [b, a, 1.0], a);
                for v in f {
                    assert!(v.iter().all(|x| x.is_finite()), "{a} {b}");
                }
                let p = blinn(&f, [a, b]);
                assert!(unit_or_zero(p).iter().all(|x| x.is_finite()));
            }
        }
        // A tangent along the normal: no tangent, the normal unperturbed.
        let f = frame([0.0, 0.0, 1.0], [0.0, 0.0, 5.0], 1.0);
        assert_eq!(f[0], [0.0; 3]);
        assert_eq!(unit_or_zero(blinn(&f, [3.0, 4.0])), [0.0, 0.0, 1.0]);
    }

    /// The vertex stage's tangent varyings: the eye-space tangent and the
    /// handedness times 1/|t|; bad tangents give zero.
    #[test]
    fn eye_tangent_ratio_and_handedness() {
        let m = Mat3::from_rotation_z(std::f32::consts::FRAC_PI_2);
        let e = eye_tangent(&m, [2.0, 0.0, 0.0, -1.0]);
        assert!((e[0]).abs() < 1e-6 && (e[1] - 2.0).abs() < 1e-6);
        assert_eq!(e[3], -0.5);
        assert_eq!(eye_tangent(&m, [0.0, 0.0, 0.0, 1.0]), [0.0, 0.0, 0.0, 0.0]);
        let nan = eye_tangent(&m, [f32::NAN, 1.0, 0.0, f32::NAN]);
        assert_eq!(nan, [0.0, 0.0, 0.0, 0.0]);
        let tiny = eye_tangent(&Mat3::IDENTITY, [1e-45, 0.0, 0.0, 1.0]);
        assert!(tiny.iter().all(|x| x.is_finite()));
    }
}
