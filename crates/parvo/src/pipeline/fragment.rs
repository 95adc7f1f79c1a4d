//! The fragment stage: per 8x8 block from the rasterizer, the texture units
//! (projective divide in lanes over the block; level of detail, sampling
//! and environment per 2x2 quad), the alpha test, the late depth test,
//! blending and the colour write.

use super::bump::BumpStage;
use super::combine::{CombineProgram, CombineSource, SourceLanes};
use super::env::{self, BlockColors};
use super::lighting::{self, PixelLighting};
use super::state::{DrawState, TexEnvMode, TextureUnit};
use super::vertex::{slot, VaryingLayout};
use crate::color::from_unorm8;
use crate::cpu::Isa;
use crate::framebuffer::Tile;
use crate::raster::{
    group, group_mut, groups_of, Bits, Block, BlockShader, DepthTest, ALL_GROUPS, BLOCK_PIXELS,
    BLOCK_QUADS, GROUP, SCRATCH_LANES,
};
use crate::texture::lanes::{LANES, WIDE};
use crate::texture::simd::unorm8x4;
use crate::texture::{lod, CubeSampler, ResolvedSampler, ShadowSampler, VolumeSampler};
use crate::MAX_TEXTURE_UNITS;

/// The block's lanes after its coordinates (the scratch lanes from index
/// 2): unit u's texels from `4u` when the draw keeps every unit's texels
/// (else every unit's from 0), then the primary colour.
const PRIMARY_LANES: usize = 4 * MAX_TEXTURE_UNITS;

// Coordinates, a texel set per unit and the primary colour fit the
// scratch.
const _: () = assert!(2 + PRIMARY_LANES + 4 <= SCRATCH_LANES);

/// How a unit's environment changes the colour, resolved per draw.
enum UnitEnv {
    /// A fixed function (GL_REPLACE .. GL_ADD) for the unit's base format.
    Fixed(env::EnvBlockFn),
    /// GL_COMBINE.
    Combine(CombineProgram),
    /// Texture blending off (a GL_COMBINE that reads a unit which is not
    /// enabled): the colour passes through.
    PassThrough,
}

/// An enabled unit, with what the fragment stage needs resolved per draw.
pub(crate) struct ActiveUnit<'a> {
    /// The first of its coordinates among the block's varyings.
    slot: usize,
    pub(crate) unit: &'a TextureUnit,
    /// The unit's environment, for its base format.
    env: UnitEnv,
    /// The unit's texture sampling, resolved for the draw (a cube map's +X
    /// face, for its format).
    pub(crate) sampler: ResolvedSampler<'a>,
    /// For a depth texture, its sampling (with the texture comparison):
    /// the unit samples through `super::shadow` instead.
    pub(crate) shadow: Option<ShadowSampler>,
    /// A cube map's sampling, when the unit's texture is one: it then
    /// samples in direction (s, t, r)/q ([`super::cube`]).
    pub(crate) cube: Option<CubeSampler<'a>>,
    /// A 3D texture's sampling, when the unit's texture is one: it then
    /// samples at (s, t, r)/q ([`super::volume`]).
    pub(crate) volume: Option<VolumeSampler<'a>>,
    /// Whether q varies over the draw: else every vertex has q = 1
    /// exactly, and s/q, t/q are s, t (the interpolated q would only add
    /// rounding).
    projective: bool,
    /// Whether an environment reads the unit's texels (else they are not
    /// looked up).
    sampled: bool,
    /// The first of the lanes (after the coordinates) its texels go to.
    texels: usize,
}

/// The fragment stage of one draw.
pub struct FragmentStage<'a> {
    state: &'a DrawState,
    /// The enabled units, in unit order (held inline: a draw allocates
    /// nothing here).
    units: [Option<ActiveUnit<'a>>; MAX_TEXTURE_UNITS],
    /// Some unit reads another's texels (ARB_texture_env_crossbar): every
    /// unit samples, into its own lanes, before any environment runs.
    /// Else each unit samples then applies its environment, all in the
    /// same lanes.
    sample_first: bool,
    /// Some unit reads the primary colour after another unit changed the
    /// block's colour: it is kept in its own lanes first.
    keep_primary: bool,
    /// Depth test run here, after the alpha test, when the rasterizer
    /// cannot run it early.
    late_depth: Option<DepthTest>,
    /// No blending and a full colour mask: a passing fragment replaces the
    /// whole pixel.
    replace_all: bool,
    /// The instruction set the block loops run in (one the CPU supports).
    isa: Isa,
    /// GL_PER_PIXEL_LIGHTING_PARVO: the lighting equation at every pixel,
    /// before the texture units.
    lighting: Option<PixelLighting>,
    /// The secondary colour's first varying after the colour, when the
    /// colour sum adds one after the texture units (GL 1.5 §3.9).
    color_sum: Option<usize>,
    /// GL_BUMP_PARVO: the unit whose texture perturbs the per-pixel normal
    /// (with `lighting`).
    bump: Option<BumpStage>,
    /// GL_FOG (GL 1.5 §3.10): the resolved fog and its coordinate's
    /// varying after the colour, applied after the colour sum.
    fog: Option<(super::fog::ResolvedFog, usize)>,
}

impl<'a> FragmentStage<'a> {
    /// Resolves the fragment state of a draw. `late_depth` is the depth
    /// test when it must follow the alpha test.
    ///
    /// `projective[u]` is false when every vertex of the draw has q = 1 on
    /// unit u (after the texture matrix): the divide is then skipped.
    ///
    /// The environments: a fixed mode is its block function for the
    /// unit's base format; a GL_COMBINE is a [`CombineProgram`] whose
    /// sources are placed in the block's lanes, or a pass-through when it
    /// reads a unit that is not enabled (ARB_texture_env_crossbar).
    pub fn new(
        state: &'a DrawState,
        layout: &VaryingLayout,
        late_depth: Option<DepthTest>,
        projective: [bool; MAX_TEXTURE_UNITS],
    ) -> Self {
        let isa = if state.isa.is_supported() {
            state.isa
        } else {
            Isa::Baseline
        };
        let mut units: [Option<ActiveUnit<'a>>; MAX_TEXTURE_UNITS] = std::array::from_fn(|index| {
            let unit = state.units[index].as_ref()?;
            let tex = &unit.texture;
            let bias = lod::clamped_unit_bias(unit.env.lod_bias, tex.sampler.lod_bias);
            let cube = match tex.is_cube() {
                true => Some(CubeSampler::new(tex, bias, isa, state.seamless_cube_map)?),
                false => None,
            };
            let sampler = match &cube {
                Some(c) => c.face(0).clone(),
                None => ResolvedSampler::with_isa(tex, bias, isa)?,
            };
            // A depth texture's texels have its depth texture mode's format
            // (2D depth textures only: cube maps are colour textures here).
            let shadow = match cube {
                Some(_) => None,
                None => ShadowSampler::new(tex),
            };
            let volume = match tex.is_3d() {
                true => Some(VolumeSampler::new(tex, bias)?),
                false => None,
            };
            let format = shadow
                .as_ref()
                .map_or(sampler.format(), ShadowSampler::format);
            Some(ActiveUnit {
                slot: layout.texcoord(index)?,
                unit,
                env: match env::block_function(unit.env.mode, format, isa) {
                    Some(f) => UnitEnv::Fixed(f),
                    None => UnitEnv::PassThrough,
                },
                sampler,
                shadow,
                cube,
                volume,
                projective: projective[index],
                sampled: false,
                texels: 0,
            })
        });
        let enabled: [bool; MAX_TEXTURE_UNITS] = std::array::from_fn(|u| units[u].is_some());
        let unit_of = |u: usize, source: CombineSource| match source {
            CombineSource::Texture => Some(u),
            CombineSource::TextureUnit(n) => Some(n as usize),
            _ => None,
        };
        // Which combines run (they read only enabled units), whether one
        // reads another unit's texels, and whose texels are read.
        let mut blends = [true; MAX_TEXTURE_UNITS];
        let mut sample_first = false;
        let mut sampled = [false; MAX_TEXTURE_UNITS];
        for (u, au) in units.iter().enumerate() {
            let Some(au) = au else { continue };
            let env = &au.unit.env;
            if env.mode != TexEnvMode::Combine {
                // A bump unit's texels are sampled by the bump stage (and
                // here only if a combine reads them).
                sampled[u] |= env.mode != TexEnvMode::Bump;
                continue;
            }
            let reads = || env.combine.sources_read().filter_map(|s| unit_of(u, s));
            blends[u] = reads().all(|n| enabled.get(n) == Some(&true));
            if blends[u] {
                sample_first |= reads().any(|n| n != u);
                for n in reads() {
                    sampled[n] = true;
                }
            }
        }
        // The programs, in unit order: the primary colour is the block's
        // colour until the first unit that blends.
        let mut changed = false;
        let mut keep_primary = false;
        for (u, au) in units.iter_mut().enumerate() {
            let Some(au) = au else { continue };
            au.sampled = sampled[u];
            au.texels = if sample_first { 4 * u } else { 0 };
            if !blends[u] || au.unit.env.mode == TexEnvMode::Bump {
                continue;
            }
            let env = &au.unit.env;
            if env.mode == TexEnvMode::Combine {
                let lanes = SourceLanes {
                    texels: std::array::from_fn(|n| {
                        let kept = enabled[n] && (sample_first || n == u);
                        kept.then_some(if sample_first { 4 * n } else { 0 })
                    }),
                    primary: changed.then_some(PRIMARY_LANES),
                };
                keep_primary |= changed
                    && env
                        .combine
                        .sources_read()
                        .any(|s| s == CombineSource::PrimaryColor);
                // Every unit it reads is enabled: the program resolves.
                if let Some(program) = CombineProgram::new(&env.combine, env.color, u, &lanes, isa)
                {
                    au.env = UnitEnv::Combine(program);
                }
            }
            changed = true;
        }
        let lighting = PixelLighting::new(state, layout);
        let bump = lighting
            .as_ref()
            .and_then(|_| BumpStage::new(state, layout, &units));
        FragmentStage {
            state,
            units,
            sample_first,
            keep_primary,
            late_depth,
            replace_all: state.blend.is_none()
                && state.logic_op.is_none()
                && state.color_mask == [true; 4],
            isa,
            color_sum: lighting::color_sum_slot(layout, lighting.as_ref()),
            fog: state
                .fog
                .as_ref()
                .zip(layout.fog())
                .map(|(f, k)| (super::fog::ResolvedFog::new(f), k - slot::TEXCOORDS)),
            lighting,
            bump,
        }
    }
}

impl ActiveUnit<'_> {
    /// The unit's filtered texels at the live quads (bit q of `quads`) in
    /// the live `groups` of a block whose coordinate varyings (those after
    /// the colour) are `coords`, into `out`, with `s`, `t` as scratch:
    /// through [`super::cube`] for a cube map, [`super::volume`] for a 3D
    /// texture, else the divide and the 2D sampling below.
    #[inline(always)]
    fn sample_into(
        &self,
        coords: &[[f32; BLOCK_PIXELS]],
        s: &mut [f32; BLOCK_PIXELS],
        t: &mut [f32; BLOCK_PIXELS],
        groups: u8,
        quads: u16,
        out: &mut BlockColors,
    ) {
        if let Some(cube) = &self.cube {
            let base = self.slot - slot::TEXCOORDS;
            let v = std::array::from_fn(|k| &coords[base + k]);
            super::cube::sample_block(cube, v, self.projective, s, t, groups, quads, out);
            return;
        }
        if let Some(volume) = &self.volume {
            let base = self.slot - slot::TEXCOORDS;
            let v = std::array::from_fn(|k| &coords[base + k]);
            super::volume::sample_block(volume, v, self.projective, quads, out);
            return;
        }
        if !self.projective {
            // s/q is s exactly: the varyings themselves, not a copy.
            let base = self.slot - slot::TEXCOORDS;
            self.sample_block(coords, &coords[base], &coords[base + 1], quads, out);
            return;
        }
        self.coordinates(coords, s, t, groups);
        self.sample_block(coords, s, t, quads, out);
    }

    /// The unit's s/q and t/q in lanes into `s`, `t` (the divide skipped
    /// where q is 1 throughout the draw), from the block's coordinate
    /// varyings `coords` (those after the colour), in the live `groups`.
    #[inline(always)]
    pub(crate) fn coordinates(
        &self,
        coords: &[[f32; BLOCK_PIXELS]],
        s: &mut [f32; BLOCK_PIXELS],
        t: &mut [f32; BLOCK_PIXELS],
        groups: u8,
    ) {
        let base = self.slot - slot::TEXCOORDS;
        let (vs, vt, vq) = (&coords[base], &coords[base + 1], &coords[base + 3]);
        if !self.projective {
            *s = *vs;
            *t = *vt;
        } else if groups == ALL_GROUPS {
            for p in 0..BLOCK_PIXELS {
                s[p] = vs[p] / vq[p];
                t[p] = vt[p] / vq[p];
            }
        } else {
            for g in Bits(groups as u64) {
                let (sg, vsg, vqg) = (group_mut(s, g), group(vs, g), group(vq, g));
                for l in 0..GROUP {
                    sg[l] = vsg[l] / vqg[l];
                }
                let (tg, vtg) = (group_mut(t, g), group(vt, g));
                for l in 0..GROUP {
                    tg[l] = vtg[l] / vqg[l];
                }
            }
        }
    }

    /// The unit's environment on the block's colour in the live `groups`,
    /// with its texels (and a combine's other sources) in `lanes`.
    #[inline(always)]
    fn apply_env(&self, color: &mut BlockColors, lanes: &[[f32; BLOCK_PIXELS]], groups: u8) {
        match &self.env {
            UnitEnv::Fixed(f) => f(
                color,
                texels(lanes, self.texels),
                &self.unit.env.color,
                groups,
            ),
            UnitEnv::Combine(program) => program.apply(color, lanes, groups),
            UnitEnv::PassThrough => {}
        }
    }

    /// The unit's filtered texels at the live quads (bit q of `quads`) of
    /// a block whose coordinates are `s`, `t`, into `out`: pairs of quads
    /// in eight lanes where the sampler can, else quad by quad. Inlined
    /// into the fragment stage's per-instruction-set functions.
    #[inline(always)]
    pub(crate) fn sample_block(
        &self,
        coords: &[[f32; BLOCK_PIXELS]],
        s: &[f32; BLOCK_PIXELS],
        t: &[f32; BLOCK_PIXELS],
        quads: u16,
        out: &mut BlockColors,
    ) {
        if let Some(shadow) = &self.shadow {
            let base = self.slot - slot::TEXCOORDS;
            let (vr, vq) = (&coords[base + 2], &coords[base + 3]);
            let p = self.projective;
            return super::shadow::sample_block(shadow, &self.sampler, s, t, vr, vq, p, quads, out);
        }
        // The levels of every quad at once, in lanes (for the λ filters).
        let picks = self.sampler.pick_levels::<BLOCK_QUADS>(s, t);
        let picks = picks.as_ref();
        // Groups of four quads in sixteen lanes, else pairs in eight, else
        // quad by quad.
        for group in 0..BLOCK_PIXELS / WIDE {
            let live = ((quads >> (4 * group)) & 0xF) as u8;
            if live == 0 {
                continue;
            }
            // The texels go straight into the block's colour lanes (built
            // without `array::map`, whose closure is not always inlined).
            let [c0, c1, c2, c3] = out.each_mut();
            let into = [
                group_mut(c0, group),
                group_mut(c1, group),
                group_mut(c2, group),
                group_mut(c3, group),
            ];
            if self.sampler.sample_lanes_wide_into(
                crate::raster::group(s, group),
                crate::raster::group(t, group),
                live,
                picks,
                4 * group,
                into,
            ) {
                continue;
            }
            for half in 0..2 {
                let pair = 2 * group + half;
                let live = (live >> (2 * half)) & 0b11;
                if live == 0 {
                    continue;
                }
                let r = pair * LANES..pair * LANES + LANES;
                let lanes = self.sampler.sample_lanes(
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
                for q in Bits((live as u64) << (2 * pair)) {
                    let texels = self
                        .sampler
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
}

// The colour is combined in place in varyings 0..4 and the coordinates
// follow them.
const _: () = assert!(slot::COLOR == 0 && slot::TEXCOORDS == 4);

/// The four arrays of texels from `first` among a block's lanes.
#[inline(always)]
fn texels(lanes: &[[f32; BLOCK_PIXELS]], first: usize) -> &BlockColors {
    lanes[first..first + 4]
        .try_into()
        .expect("four texel lanes")
}

/// [`texels`], mutable.
#[inline(always)]
fn texels_mut(lanes: &mut [[f32; BLOCK_PIXELS]], first: usize) -> &mut BlockColors {
    (&mut lanes[first..first + 4])
        .try_into()
        .expect("four texel lanes")
}

/// Texels of `N` lanes (one array per component) into lanes
/// `start..start + N` of a block's colours.
#[inline(always)]
fn store_lanes<const N: usize>(out: &mut BlockColors, start: usize, texels: &[[f32; N]; 4]) {
    for (o, c) in out.iter_mut().zip(texels) {
        o[start..start + N].copy_from_slice(c);
    }
}

impl BlockShader for FragmentStage<'_> {
    fn shade(&self, tile: &mut Tile, block: &mut Block) {
        #[cfg(target_arch = "x86_64")]
        {
            #[target_feature(enable = "avx2")]
            fn avx2(stage: &FragmentStage, tile: &mut Tile, block: &mut Block) {
                stage.shade_block(tile, block)
            }
            #[target_feature(enable = "avx512f,avx512bw,avx512vl,avx512dq,avx2")]
            fn avx512(stage: &FragmentStage, tile: &mut Tile, block: &mut Block) {
                stage.shade_block(tile, block)
            }
            match self.isa {
                // SAFETY: `FragmentStage::new` keeps the draw's Isa only if
                // the CPU supports it, so the target features are present.
                Isa::Avx512 => unsafe { avx512(self, tile, block) },
                // SAFETY: as above.
                Isa::Avx2 => unsafe { avx2(self, tile, block) },
                Isa::Baseline => self.shade_block(tile, block),
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        self.shade_block(tile, block)
    }

    fn touches_depth_stencil(&self) -> (bool, bool) {
        let stencil = self.state.stencil.is_some();
        (self.late_depth.is_some() || stencil, stencil)
    }
}

impl FragmentStage<'_> {
    /// Bit k set when the stage never reads varying k, which then needs
    /// no plane and no interpolation: the r and q of a unit that samples a
    /// plain 2D texture (no cube map, 3D texture or depth comparison, all
    /// of which read r) with q = 1 throughout the draw (so no divide reads
    /// q). Every other varying counts as read.
    pub fn unread_varyings(&self) -> u64 {
        let mut unread = 0u64;
        for au in self.units.iter().flatten() {
            let plain = au.cube.is_none() && au.volume.is_none() && au.shadow.is_none();
            if plain && !au.projective {
                unread |= 0b1100 << au.slot;
            }
        }
        unread
    }

    /// The bump stage and its unit, if the draw has one.
    #[inline(always)]
    fn bump_unit(&self) -> Option<(&BumpStage, &ActiveUnit<'_>)> {
        let b = self.bump.as_ref()?;
        Some((b, self.units[b.unit].as_ref()?))
    }

    /// The fragment stage on one block, inlined into one function per
    /// instruction set.
    #[inline(always)]
    fn shade_block(&self, tile: &mut Tile, block: &mut Block) {
        // Only the groups of sixteen lanes with a covered pixel are worked
        // on; the other lanes hold values that mean nothing. The colour is
        // combined in place in the block's colour varyings, the coordinates
        // and texels live in its scratch lanes: nothing is cleared or
        // copied per block (but the primary colour, when a GL_COMBINE
        // reads it after another unit). Plain loops rather than
        // `std::array::from_fn`, whose closures are not inlined into the
        // per-instruction-set functions.
        let groups = groups_of(block.mask);
        let quads = block.live_quads();
        let Block {
            varyings,
            scratch,
            z,
            mask: block_mask,
            alpha_scale,
            coverage,
            facing,
            ..
        } = block;
        let (color, coords) = varyings.split_at_mut(4);
        let color: &mut BlockColors = color.try_into().expect("four colour varyings");
        if let Some(l) = &self.lighting {
            match self.bump_unit() {
                Some((b, au)) => b.shade_isa(
                    self.isa, au, l, color, coords, scratch, *facing, groups, quads,
                ),
                None => l.shade_isa(self.isa, color, coords, *facing, groups),
            }
        }
        let (st, lanes) = scratch.split_at_mut(2);
        let [s, t] = st else {
            unreachable!("two coordinate lanes")
        };
        if self.keep_primary {
            let primary = &mut lanes[PRIMARY_LANES..PRIMARY_LANES + 4];
            for (p, c) in primary.iter_mut().zip(color.iter()) {
                for g in Bits(groups as u64) {
                    *group_mut(p, g) = *group(c, g);
                }
            }
        }
        if self.sample_first {
            for au in self.units.iter().flatten() {
                if au.sampled {
                    au.sample_into(coords, s, t, groups, quads, texels_mut(lanes, au.texels));
                }
            }
            for au in self.units.iter().flatten() {
                au.apply_env(color, lanes, groups);
            }
        } else {
            for au in self.units.iter().flatten() {
                if au.sampled {
                    au.sample_into(coords, s, t, groups, quads, texels_mut(lanes, au.texels));
                }
                // The uncovered pixels of live groups are never written.
                au.apply_env(color, lanes, groups);
            }
        }
        if let Some(k) = self.color_sum {
            lighting::color_sum(color, &coords[k..k + 3], groups);
        }
        if let Some((fog, k)) = &self.fog {
            fog.apply(color, &coords[*k], groups);
        }
        if *alpha_scale {
            // GL 1.5 §3.12: a smooth point's or line's coverage (and a
            // point's fade) scales the alpha after texturing.
            for g in Bits(groups as u64) {
                let (a, c) = (group_mut(&mut color[3], g), group(coverage, g));
                for l in 0..GROUP {
                    a[l] *= c[l];
                }
            }
        }
        let (color, z, block_mask) = (&*color, &*z, *block_mask);
        let base = tile.index(block.x, block.y);

        let mut mask = block_mask;
        if let Some((func, reference)) = self.state.alpha_test {
            for (p, &a) in color[3].iter().enumerate() {
                if !func.passes(a, reference) {
                    mask &= !(1 << p);
                }
            }
        }
        if let Some(st) = &self.state.stencil {
            // GL 1.5 §4.1.4–4.1.5: the stencil test, then the depth test,
            // then the stencil operation their results choose.
            mask = st.apply_block(
                &mut tile.stencil,
                &mut tile.depth,
                base,
                z,
                mask,
                self.late_depth,
            );
        } else if let Some(d) = self.late_depth {
            mask = d.apply_block(&mut tile.depth, base, z, mask);
        }
        // Past every test that discards (the early depth test ran in the
        // rasterizer, which handed over only its survivors): what an
        // occlusion query counts.
        if self.state.count_samples {
            tile.samples_passed += u64::from(mask.count_ones());
        }
        let pixel = |p: usize| -> [f32; 4] { std::array::from_fn(|c| color[c][p]) };
        if self.replace_all {
            // The block is 64 consecutive pixels of the tile, in lane order.
            let dst: &mut [[u8; 4]; BLOCK_PIXELS] = (&mut tile.color[base..base + BLOCK_PIXELS])
                .try_into()
                .expect("a block of pixels");
            super::pack::pack_store(color, dst, mask, self.isa);
            return;
        }
        let cmask = self.state.color_mask;
        for p in Bits(mask) {
            let dst = &mut tile.color[base + p];
            let out = match (&self.state.logic_op, &self.state.blend) {
                // GL 1.5 §4.1.10: the logical operation replaces blending.
                (Some(op), _) => super::blend::logic_op(*op, unorm8x4(pixel(p)), *dst),
                (None, Some(b)) => unorm8x4(super::blend::apply(b, pixel(p), dst.map(from_unorm8))),
                (None, None) => unorm8x4(pixel(p)),
            };
            for k in 0..4 {
                if cmask[k] {
                    dst[k] = out[k];
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{draw, DrawState, Primitive, TexEnv, TexEnvMode, VertexInput};
    use super::*;
    use crate::cpu::Isa;
    use crate::framebuffer::Framebuffer;
    use crate::texture::aniso::tests::pyramid;
    use crate::texture::{AreaFilter, Texture};
    use std::sync::Arc;

    const SIZE: u32 = 64;

    /// Draws the window-filling quad with texture coordinates (s, t) at the
    /// corners (bottom left first, counter-clockwise) and q = `q_top` on the
    /// top edge, 1 on the bottom: a plane receding upwards when q_top < 1.
    fn render(tex: &Texture, st: [[f32; 2]; 4], q_top: f32) -> Vec<[u8; 4]> {
        render_with(tex, st, q_top, Isa::detect())
    }

    fn render_with(tex: &Texture, st: [[f32; 2]; 4], q_top: f32, isa: Isa) -> Vec<[u8; 4]> {
        let mut fb = Framebuffer::new(SIZE, SIZE).unwrap();
        let mut state = DrawState::new(SIZE as i32, SIZE as i32);
        state.isa = isa;
        state.units[0] = Some(TextureUnit {
            texture: Arc::new(tex.clone()),
            env: TexEnv {
                mode: TexEnvMode::Replace,
                ..TexEnv::default()
            },
        });
        let corners = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]];
        let verts: Vec<VertexInput> = (0..4)
            .map(|k| {
                let q = if k >= 2 { q_top } else { 1.0 };
                let mut v = VertexInput {
                    position: [corners[k][0], corners[k][1], 0.0, 1.0],
                    ..VertexInput::default()
                };
                v.texcoords[0] = [st[k][0] * q, st[k][1] * q, 0.0, q];
                v
            })
            .collect();
        draw(&mut fb, &state, Primitive::Quads, &verts);
        fb.read_rgba8(0, 0, SIZE, SIZE)
    }

    fn checkerboard() -> Texture {
        pyramid(64, |i, j| ((i / 4 + j / 4) % 2) as f32)
    }

    const RECEDING: [[f32; 2]; 4] = [[0.0, 0.0], [2.0, 0.0], [2.0, 8.0], [0.0, 8.0]];

    /// EXT_texture_filter_anisotropic and the EWA extension through the
    /// fragment stage: on a receding plane both change the image from
    /// trilinear's; on an isotropic affine mapping anisotropic 16x is
    /// trilinear bit for bit (one probe per pixel).
    #[test]
    fn footprint_path_is_taken_per_draw() {
        let mut tex = checkerboard();
        let tri = render(&tex, RECEDING, 0.125);
        tex.sampler.max_anisotropy = 16.0;
        let aniso = render(&tex, RECEDING, 0.125);
        tex.sampler.area_filter = AreaFilter::Ewa;
        let ewa = render(&tex, RECEDING, 0.125);
        let differ = |a: &[[u8; 4]], b: &[[u8; 4]]| a.iter().zip(b).filter(|(x, y)| x != y).count();
        assert!(differ(&tri, &aniso) > 500, "{}", differ(&tri, &aniso));
        assert!(differ(&aniso, &ewa) > 500, "{}", differ(&aniso, &ewa));

        let square = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
        let mut tex = checkerboard();
        let tri = render(&tex, square, 1.0);
        tex.sampler.max_anisotropy = 16.0;
        assert_eq!(render(&tex, square, 1.0), tri);
        tex.sampler.max_anisotropy = 1.0;
        assert!(!tex.needs_footprint());
    }

    /// The lane paths (single level, groups of quads on the same levels
    /// under every mipmap filter, anisotropic probes) give the bytes of the
    /// per-quad path, on receding planes whose λ crosses many level
    /// boundaries, for every wrap mode (the border modes take the per-quad
    /// path throughout).
    #[test]
    fn lanes_match_the_per_quad_path_under_every_filter() {
        use crate::texture::{MagFilter, MinFilter, Wrap};
        let mut tex = pyramid(64, |i, j| ((i * 7 + j * 3) % 11) as f32 / 10.0);
        for wrap in [Wrap::Repeat, Wrap::ClampToEdge, Wrap::MirroredRepeat] {
            for min in [
                MinFilter::Nearest,
                MinFilter::Linear,
                MinFilter::NearestMipmapNearest,
                MinFilter::LinearMipmapNearest,
                MinFilter::NearestMipmapLinear,
                MinFilter::LinearMipmapLinear,
            ] {
                for (mag, aniso) in [
                    (MagFilter::Nearest, 1.0),
                    (MagFilter::Linear, 1.0),
                    (MagFilter::Linear, 16.0),
                    (MagFilter::Nearest, 3.5),
                ] {
                    tex.sampler.wrap_s = wrap;
                    tex.sampler.wrap_t = wrap;
                    tex.sampler.min_filter = min;
                    tex.sampler.mag_filter = mag;
                    tex.sampler.max_anisotropy = aniso;
                    for st in [RECEDING, [[0.0, 0.0], [1.5, 0.0], [1.5, 1.5], [0.0, 1.5]]] {
                        let base = render_with(&tex, st, 0.05, Isa::Baseline);
                        for isa in [Isa::Avx2, Isa::Avx512] {
                            if isa.is_supported() {
                                let got = render_with(&tex, st, 0.05, isa);
                                assert!(got == base, "{wrap:?} {min:?} {mag:?} {aniso} {isa:?}");
                            }
                        }
                    }
                }
            }
        }
    }

    /// Bad coordinates (q reaching 0 and going negative, so s/q is ±∞ and
    /// NaN; coordinates of 1e30) give the same bytes on every instruction
    /// set, under every filter kind, and never panic.
    #[test]
    fn bad_coordinates_match_across_instruction_sets() {
        use crate::texture::{MagFilter, MinFilter, Wrap};
        let mut tex = pyramid(64, |i, j| ((i * 5 + j * 3) % 7) as f32 / 6.0);
        let huge = [[0.0, 0.0], [1e30, 0.0], [1e30, -1e30], [0.0, 3e38]];
        for (st, q_top) in [
            (RECEDING, 0.0),
            (RECEDING, -0.5),
            (huge, 1.0),
            (huge, 1e-30),
        ] {
            for wrap in [Wrap::Repeat, Wrap::ClampToEdge, Wrap::ClampToBorder] {
                for (min, aniso, area) in [
                    (MinFilter::Linear, 1.0, AreaFilter::None),
                    (MinFilter::LinearMipmapLinear, 1.0, AreaFilter::None),
                    (MinFilter::NearestMipmapNearest, 1.0, AreaFilter::None),
                    (MinFilter::LinearMipmapLinear, 16.0, AreaFilter::None),
                    (MinFilter::LinearMipmapLinear, 1.0, AreaFilter::Ewa),
                ] {
                    tex.sampler.wrap_s = wrap;
                    tex.sampler.wrap_t = wrap;
                    tex.sampler.min_filter = min;
                    tex.sampler.mag_filter = MagFilter::Linear;
                    tex.sampler.max_anisotropy = aniso;
                    tex.sampler.area_filter = area;
                    let base = render_with(&tex, st, q_top, Isa::Baseline);
                    for isa in [Isa::Avx2, Isa::Avx512] {
                        if isa.is_supported() {
                            let got = render_with(&tex, st, q_top, isa);
                            assert!(
                                got == base,
                                "{wrap:?} {min:?} {aniso} {area:?} {isa:?} q {q_top}"
                            );
                        }
                    }
                }
            }
        }
    }

    /// A constant texture renders the same under every area filter (to the
    /// last bit of the 8-bit colour).
    #[test]
    fn constant_texture_same_under_every_filter() {
        let mut tex = pyramid(64, |_, _| 0.4);
        let tri = render(&tex, RECEDING, 0.125);
        tex.sampler.max_anisotropy = 16.0;
        let aniso = render(&tex, RECEDING, 0.125);
        tex.sampler.area_filter = AreaFilter::Ewa;
        let ewa = render(&tex, RECEDING, 0.125);
        for img in [&aniso, &ewa] {
            for (a, b) in img.iter().zip(&tri) {
                assert!(
                    a.iter().zip(b).all(|(x, y)| x.abs_diff(*y) <= 1),
                    "{a:?} {b:?}"
                );
            }
        }
    }
}
