//! A block's colours converted to RGBA8 in lanes: [`crate::color::unorm8`]
//! per component (clamp to [0, 1], scale by 255, add ½, truncate), eight
//! pixels per AVX2 instruction where the draw's instruction set has it,
//! else the scalar form, which is the reference and gives the same bytes.

use super::env::BlockColors;
use crate::color::unorm8;
use crate::cpu::Isa;
use crate::raster::BLOCK_PIXELS;

/// The RGBA8 texel of every pixel of `color`, as little-endian `u32`
/// (red in the low byte).
#[inline]
pub fn pack_block(color: &BlockColors, isa: Isa) -> [u32; BLOCK_PIXELS] {
    #[cfg(target_arch = "x86_64")]
    if isa != Isa::Baseline && isa.is_supported() {
        // SAFETY: the CPU supports `isa`, which includes AVX2.
        return unsafe { avx2::pack_block(color) };
    }
    let _ = isa;
    pack_block_scalar(color)
}

/// Packs `color` ([`pack_block`]) and stores the pixels of `mask` (bit
/// p for pixel p) into `dst`, leaving the others: sixteen lanes per
/// masked AVX-512 store where the draw has AVX-512.
#[inline]
pub fn pack_store(color: &BlockColors, dst: &mut [[u8; 4]; BLOCK_PIXELS], mask: u64, isa: Isa) {
    #[cfg(target_arch = "x86_64")]
    if isa == Isa::Avx512 && isa.is_supported() {
        // SAFETY: the CPU supports AVX-512 (checked just above).
        unsafe { avx512::pack_store(color, dst, mask) };
        return;
    }
    #[cfg(target_arch = "x86_64")]
    if isa == Isa::Avx2 && isa.is_supported() {
        // SAFETY: the CPU supports AVX2 (checked just above).
        unsafe { avx2::pack_store(color, dst, mask) };
        return;
    }
    let packed = pack_block(color, isa);
    if mask == u64::MAX {
        for (d, p) in dst.iter_mut().zip(packed) {
            *d = p.to_le_bytes();
        }
        return;
    }
    for (p, (d, px)) in dst.iter_mut().zip(packed).enumerate() {
        if mask & (1 << p) != 0 {
            *d = px.to_le_bytes();
        }
    }
}

/// The scalar form of [`pack_block`].
pub fn pack_block_scalar(color: &BlockColors) -> [u32; BLOCK_PIXELS] {
    std::array::from_fn(|p| u32::from_le_bytes(std::array::from_fn(|c| unorm8(color[c][p]))))
}

#[cfg(target_arch = "x86_64")]
mod avx512 {
    use super::{BlockColors, BLOCK_PIXELS};
    use std::arch::x86_64::*;

    #[target_feature(enable = "avx512f")]
    pub(super) fn pack_store(color: &BlockColors, dst: &mut [[u8; 4]; BLOCK_PIXELS], mask: u64) {
        let zero = _mm512_setzero_ps();
        let one = _mm512_set1_ps(1.0);
        let scale = _mm512_set1_ps(255.0);
        let half = _mm512_set1_ps(0.5);
        for k in 0..BLOCK_PIXELS / 16 {
            let byte = |c: usize| {
                // SAFETY: lanes 16k..16k + 16 lie inside the 64 of the array.
                let v = unsafe { _mm512_loadu_ps(color[c].as_ptr().add(16 * k)) };
                // vmaxps returns its second operand (0) for NaN, as the
                // scalar clamp followed by a saturating cast gives 0.
                let v = _mm512_min_ps(_mm512_max_ps(v, zero), one);
                _mm512_cvttps_epi32(_mm512_add_ps(_mm512_mul_ps(v, scale), half))
            };
            let rg = _mm512_or_si512(byte(0), _mm512_slli_epi32::<8>(byte(1)));
            let ba = _mm512_or_si512(
                _mm512_slli_epi32::<16>(byte(2)),
                _mm512_slli_epi32::<24>(byte(3)),
            );
            let px = _mm512_or_si512(rg, ba);
            let lanes = (mask >> (16 * k)) as u16;
            if lanes == 0 {
                continue;
            }
            // SAFETY: pixels 16k..16k + 16 of `dst` are 16 writable u32
            // (a [u8; 4] is 4 bytes, alignment 1: the store is unaligned);
            // the mask stores only the lanes of `mask`.
            unsafe {
                _mm512_mask_storeu_epi32(dst.as_mut_ptr().add(16 * k) as *mut i32, lanes, px)
            };
        }
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::{BlockColors, BLOCK_PIXELS};
    use std::arch::x86_64::*;

    /// Pixels 8k..8k + 8 of `color` packed, one u32 per lane.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn pack8(color: &BlockColors, k: usize) -> __m256i {
        let zero = _mm256_setzero_ps();
        let one = _mm256_set1_ps(1.0);
        let scale = _mm256_set1_ps(255.0);
        let half = _mm256_set1_ps(0.5);
        let byte = |c: usize| {
            // SAFETY: lanes 8k..8k + 8 lie inside the 64 of the array.
            let v = unsafe { _mm256_loadu_ps(color[c].as_ptr().add(8 * k)) };
            // maxps returns its second operand (0) for NaN, as the scalar
            // clamp followed by a saturating cast gives 0.
            let v = _mm256_min_ps(_mm256_max_ps(v, zero), one);
            _mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(v, scale), half))
        };
        let rg = _mm256_or_si256(byte(0), _mm256_slli_epi32::<8>(byte(1)));
        let ba = _mm256_or_si256(
            _mm256_slli_epi32::<16>(byte(2)),
            _mm256_slli_epi32::<24>(byte(3)),
        );
        _mm256_or_si256(rg, ba)
    }

    #[target_feature(enable = "avx2")]
    pub(super) fn pack_block(color: &BlockColors) -> [u32; BLOCK_PIXELS] {
        let mut out = [0u32; BLOCK_PIXELS];
        for (k, chunk) in out.chunks_exact_mut(8).enumerate() {
            let px = pack8(color, k);
            // SAFETY: `chunk` is 8 writable u32; storeu needs no alignment.
            unsafe { _mm256_storeu_si256(chunk.as_mut_ptr() as *mut __m256i, px) };
        }
        out
    }

    /// [`super::pack_store`] eight lanes at a time: a plain store where all
    /// eight are in `mask`, a masked one (vpmaskmovd) where some are.
    #[target_feature(enable = "avx2")]
    pub(super) fn pack_store(color: &BlockColors, dst: &mut [[u8; 4]; BLOCK_PIXELS], mask: u64) {
        let bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
        for k in 0..BLOCK_PIXELS / 8 {
            let lanes = (mask >> (8 * k)) as u8;
            if lanes == 0 {
                continue;
            }
            let px = pack8(color, k);
            // SAFETY: pixels 8k..8k + 8 of `dst` are 8 writable u32 (a
            // [u8; 4] is 4 bytes, alignment 1; neither store needs more).
            let at = unsafe { dst.as_mut_ptr().add(8 * k) } as *mut i32;
            if lanes == 0xFF {
                // SAFETY: as above.
                unsafe { _mm256_storeu_si256(at as *mut __m256i, px) };
                continue;
            }
            // Lane i's mask is all ones when bit i of `lanes` is set.
            let sel = _mm256_and_si256(_mm256_set1_epi32(lanes as i32), bit);
            let sel = _mm256_cmpeq_epi32(sel, bit);
            // SAFETY: as above; the lanes outside `sel` are not written.
            unsafe { _mm256_maskstore_epi32(at, sel, px) };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every instruction set packs exactly as `unorm8` does, on values
    /// around every rounding edge and on NaN and infinities.
    #[test]
    fn packing_equals_unorm8_on_every_isa() {
        let special = [
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            -0.0,
            0.0,
            1.0,
            1.0000001,
            -1e-30,
            0.5,
            0.499_999_97,
        ];
        let mut values = Vec::new();
        for k in 0..=255 {
            let edge = (k as f32 + 0.5) / 255.0;
            values.extend([edge, f32::from_bits(edge.to_bits() - 1), edge.next_up()]);
        }
        values.extend(special);
        for start in (0..values.len()).step_by(7) {
            let color: BlockColors = std::array::from_fn(|c| {
                std::array::from_fn(|p| values[(start + p * 4 + c) % values.len()])
            });
            let want = pack_block_scalar(&color);
            for isa in [Isa::Baseline, Isa::Avx2, Isa::Avx512] {
                if isa.is_supported() {
                    assert_eq!(pack_block(&color, isa), want, "{isa:?}");
                    for mask in [u64::MAX, 0, 0x0123_4567_89AB_CDEF, 1 << 63, 0xF0] {
                        let mut dst = [[7u8; 4]; BLOCK_PIXELS];
                        pack_store(&color, &mut dst, mask, isa);
                        for p in 0..BLOCK_PIXELS {
                            let expect = if mask & (1 << p) != 0 {
                                want[p].to_le_bytes()
                            } else {
                                [7; 4]
                            };
                            assert_eq!(dst[p], expect, "{isa:?} mask {mask:x} pixel {p}");
                        }
                    }
                }
            }
        }
    }
}
