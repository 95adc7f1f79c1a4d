//! The fragment stage's sampling of depth textures (ARB_depth_texture,
//! ARB_shadow; GL 1.5 §3.8.14): per live quad of a block, r/q beside the
//! s/q and t/q the stage divided in lanes, then [`ShadowSampler::sample_quad`].
//!
//! A unit takes this path when its texture's base format is
//! GL_DEPTH_COMPONENT, decided once per draw (`FragmentStage::new`); the
//! colour textures' paths are not touched by it. The work is scalar and in
//! a fixed order, so it gives the same bits on every instruction set.

use super::env::BlockColors;
use crate::raster::{Bits, Block, BLOCK_PIXELS};
use crate::texture::{ResolvedSampler, ShadowSampler};

/// The unit's depth-texture texels at the live quads (bit q of `quads`) of
/// a block whose s/q, t/q are `s`, `t` and whose interpolated r and q are
/// `vr`, `vq` (`projective` false when q is 1 throughout the draw, so r/q
/// is r), into `out`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn sample_block(
    shadow: &ShadowSampler,
    sampler: &ResolvedSampler,
    s: &[f32; BLOCK_PIXELS],
    t: &[f32; BLOCK_PIXELS],
    vr: &[f32; BLOCK_PIXELS],
    vq: &[f32; BLOCK_PIXELS],
    projective: bool,
    quads: u16,
    out: &mut BlockColors,
) {
    for q in Bits(quads as u64) {
        let mut r = [0.0f32; 4];
        if shadow.reads_r() {
            for (i, r) in r.iter_mut().enumerate() {
                let p = 4 * q + i;
                *r = if projective { vr[p] / vq[p] } else { vr[p] };
            }
        }
        let texels = shadow.sample_quad(sampler, Block::quad_of(s, q), Block::quad_of(t, q), &r);
        for (i, texel) in texels.iter().enumerate() {
            for (o, c) in out.iter_mut().zip(texel) {
                o[4 * q + i] = *c;
            }
        }
    }
}
