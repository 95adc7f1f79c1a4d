//! The fragment stage's sampling of 3D textures (GL 1.5 §3.8.8 in three
//! dimensions): per live quad of a block, s/q, t/q and r/q, then
//! [`VolumeSampler::sample_quad`] (λ from the quad's derivatives of all
//! three coordinates, the levels, GL_NEAREST or trilinear GL_LINEAR in the
//! volume).
//!
//! A unit takes this path when its texture is a 3D texture, decided once
//! per draw (`FragmentStage::new`); the 2D paths are untouched by it. The
//! work is scalar and in a fixed order: the same bits on every instruction
//! set and thread count.

use super::env::BlockColors;
use crate::raster::{Bits, Block, BLOCK_PIXELS};
use crate::texture::VolumeSampler;

/// The unit's 3D texels at the live quads (bit q of `quads`) of a block
/// whose interpolated s, t, r, q are `v` (`projective` false when q is 1
/// throughout the draw, so that the coordinates are used as they are),
/// into `out`.
#[inline]
pub(super) fn sample_block(
    volume: &VolumeSampler,
    v: [&[f32; BLOCK_PIXELS]; 4],
    projective: bool,
    quads: u16,
    out: &mut BlockColors,
) {
    for q in Bits(quads as u64) {
        let coord = |c: usize| -> [f32; 4] {
            let x = Block::quad_of(v[c], q);
            if projective {
                let w = Block::quad_of(v[3], q);
                std::array::from_fn(|i| x[i] / w[i])
            } else {
                *x
            }
        };
        let texels = volume.sample_quad(&coord(0), &coord(1), &coord(2));
        for (i, texel) in texels.iter().enumerate() {
            for (o, c) in out.iter_mut().zip(texel) {
                o[4 * q + i] = *c;
            }
        }
    }
}
