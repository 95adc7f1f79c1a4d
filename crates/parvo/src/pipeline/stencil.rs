//! The stencil test and the stencil operations (GL 1.5 §4.1.4, with
//! EXT_stencil_wrap's GL_INCR_WRAP and GL_DECR_WRAP, core since GL 1.4).
//!
//! The stencil buffer holds [`STENCIL_BITS`] bits per pixel. A fragment
//! passes when `(ref & mask) func (stored & mask)`; the stored value is
//! then replaced, through the write mask, by the result of one of three
//! operations: `fail` when the stencil test fails, `zfail` when it passes
//! and the depth test fails, `zpass` when both pass (or the depth test is
//! off, or the context has no depth buffer). The depth test runs here with
//! it, so that the operation knows its result; a draw without the stencil
//! test never enters this module.

use super::state::CompareFunc;
use crate::raster::{DepthTest, BLOCK_PIXELS};

/// Bits of the stencil buffer (GL_STENCIL_BITS of a context that has one).
pub const STENCIL_BITS: u32 = 8;

/// The largest stencil value, 2^[`STENCIL_BITS`] − 1.
pub const STENCIL_MAX: u8 = u8::MAX;

/// A stencil operation (glStencilOp, GL 1.5 §4.1.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum StencilOp {
    /// GL_KEEP (the initial operation of all three): the value is kept.
    #[default]
    Keep,
    /// GL_ZERO: 0.
    Zero,
    /// GL_REPLACE: the reference value.
    Replace,
    /// GL_INCR: plus one, clamped to the largest value.
    Incr,
    /// GL_DECR: minus one, clamped to 0.
    Decr,
    /// GL_INVERT: the bits inverted.
    Invert,
    /// GL_INCR_WRAP: plus one, the largest value wrapping to 0.
    IncrWrap,
    /// GL_DECR_WRAP: minus one, 0 wrapping to the largest value.
    DecrWrap,
}

impl StencilOp {
    /// The new stencil value for stored value `s` and reference `reference`
    /// (before the write mask).
    #[inline]
    pub fn apply(self, s: u8, reference: u8) -> u8 {
        match self {
            StencilOp::Keep => s,
            StencilOp::Zero => 0,
            StencilOp::Replace => reference,
            StencilOp::Incr => s.saturating_add(1),
            StencilOp::Decr => s.saturating_sub(1),
            StencilOp::Invert => !s,
            StencilOp::IncrWrap => s.wrapping_add(1),
            StencilOp::DecrWrap => s.wrapping_sub(1),
        }
    }
}

/// The stencil state of a draw with GL_STENCIL_TEST on (and a stencil
/// buffer): glStencilFunc, glStencilOp and glStencilMask.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Stencil {
    /// The comparison of glStencilFunc.
    pub func: CompareFunc,
    /// The reference value, already clamped to [0, [`STENCIL_MAX`]]
    /// (GL 1.5 §4.1.4 clamps it to the buffer's range).
    pub reference: u8,
    /// The mask both sides of the comparison are ANDed with.
    pub value_mask: u8,
    /// The operation when the stencil test fails.
    pub fail: StencilOp,
    /// The operation when the stencil test passes and the depth test fails.
    pub zfail: StencilOp,
    /// The operation when both tests pass (or the depth test is off).
    pub zpass: StencilOp,
    /// glStencilMask: the bits the operations may write.
    pub write_mask: u8,
}

impl Default for Stencil {
    /// The initial state: GL_ALWAYS, reference 0, all masks ones, every
    /// operation GL_KEEP.
    fn default() -> Self {
        Stencil {
            func: CompareFunc::Always,
            reference: 0,
            value_mask: STENCIL_MAX,
            fail: StencilOp::Keep,
            zfail: StencilOp::Keep,
            zpass: StencilOp::Keep,
            write_mask: STENCIL_MAX,
        }
    }
}

impl Stencil {
    /// Whether the stencil test passes for stored value `stored`.
    #[inline]
    pub fn passes(&self, stored: u8) -> bool {
        let m = self.value_mask;
        // u8 → f32 is exact: the shared comparison decides on integers.
        self.func
            .passes((self.reference & m) as f32, (stored & m) as f32)
    }

    /// Writes `op`'s result over `stored` through the write mask.
    #[inline]
    pub fn update(&self, op: StencilOp, stored: &mut u8) {
        let new = op.apply(*stored, self.reference);
        let w = self.write_mask;
        *stored = (*stored & !w) | (new & w);
    }

    /// The stencil test, the depth test `depth` (if on) and the stencil
    /// operations for the pixels of a block in `mask` (pixel p stored at
    /// `stencil[base + p]`, `depth[base + p]`, with fragment depth
    /// `z[p]`). Returns the pixels that passed both tests; their depth is
    /// written if the depth test's mask allows.
    #[inline]
    pub fn apply_block(
        &self,
        stencil: &mut [u8],
        depth: &mut [f32],
        base: usize,
        z: &[f32; BLOCK_PIXELS],
        mask: u64,
        depth_test: Option<DepthTest>,
    ) -> u64 {
        let stored: &mut [u8; BLOCK_PIXELS] = (&mut stencil[base..base + BLOCK_PIXELS])
            .try_into()
            .expect("a block of stencil values");
        let mut passed = 0u64;
        for (p, s) in stored.iter_mut().enumerate() {
            if mask & (1 << p) != 0 && self.passes(*s) {
                passed |= 1 << p;
            }
        }
        let survivors = match depth_test {
            Some(d) => d.apply_block(depth, base, z, passed),
            None => passed,
        };
        let neutral = self.fail == StencilOp::Keep
            && self.zfail == StencilOp::Keep
            && self.zpass == StencilOp::Keep;
        if self.write_mask == 0 || neutral {
            return survivors;
        }
        for (p, s) in stored.iter_mut().enumerate() {
            let bit = 1u64 << p;
            if mask & bit == 0 {
                continue;
            }
            let op = if passed & bit == 0 {
                self.fail
            } else if survivors & bit == 0 {
                self.zfail
            } else {
                self.zpass
            };
            self.update(op, s);
        }
        survivors
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ALL_OPS: [StencilOp; 8] = [
        StencilOp::Keep,
        StencilOp::Zero,
        StencilOp::Replace,
        StencilOp::Incr,
        StencilOp::Decr,
        StencilOp::Invert,
        StencilOp::IncrWrap,
        StencilOp::DecrWrap,
    ];

    /// GL 1.5 §4.1.4 and EXT_stencil_wrap: every operation on 0, 1, 254
    /// and 255 (the clamps and the wraps at both ends), reference 7.
    #[test]
    fn every_operation_on_the_extremes() {
        let expect: [[u8; 4]; 8] = [
            [0, 1, 254, 255],   // keep
            [0, 0, 0, 0],       // zero
            [7, 7, 7, 7],       // replace
            [1, 2, 255, 255],   // incr, clamped
            [0, 0, 253, 254],   // decr, clamped
            [255, 254, 1, 0],   // invert
            [1, 2, 255, 0],     // incr_wrap
            [255, 0, 253, 254], // decr_wrap
        ];
        for (op, want) in ALL_OPS.iter().zip(expect) {
            let got = [0u8, 1, 254, 255].map(|s| op.apply(s, 7));
            assert_eq!(got, want, "{op:?}");
        }
    }

    /// Every comparison against stored values below, equal to and above
    /// the reference, through the value mask: (ref & mask) func (s & mask).
    #[test]
    fn every_function_through_the_value_mask() {
        use CompareFunc::*;
        let table = [
            (Never, [false, false, false]),
            (Less, [false, false, true]),
            (LessEqual, [false, true, true]),
            (Greater, [true, false, false]),
            (GreaterEqual, [true, true, false]),
            (Equal, [false, true, false]),
            (NotEqual, [true, false, true]),
            (Always, [true, true, true]),
        ];
        // Reference 0x35 masked by 0x0F is 5; stored 0xF4, 0x05, 0x16
        // masked are 4, 5, 6: the high bits must not count.
        for (func, want) in table {
            let s = Stencil {
                func,
                reference: 0x35,
                value_mask: 0x0F,
                ..Stencil::default()
            };
            let got = [0xF4u8, 0x05, 0x16].map(|v| s.passes(v));
            assert_eq!(got, want, "{func:?}");
        }
    }

    /// The write mask keeps the bits it does not name (GL 1.5 §4.2.2).
    #[test]
    fn write_mask_keeps_the_other_bits() {
        let s = Stencil {
            write_mask: 0x0F,
            reference: 0xAB,
            ..Stencil::default()
        };
        let mut v = 0x50u8;
        s.update(StencilOp::Replace, &mut v);
        assert_eq!(v, 0x5B);
        s.update(StencilOp::Invert, &mut v);
        assert_eq!(v, 0x54);
        let mut w = 0x0Fu8;
        s.update(StencilOp::IncrWrap, &mut w);
        // 0x0F + 1 = 0x10: only its low nibble (0) is written.
        assert_eq!(w, 0x00);
    }

    /// The three outcomes pick fail, zfail and zpass, and only the
    /// surviving pixels write their depth.
    #[test]
    fn block_takes_the_operation_of_each_outcome() {
        let s = Stencil {
            func: CompareFunc::Equal,
            reference: 1,
            fail: StencilOp::Replace,
            zfail: StencilOp::Incr,
            zpass: StencilOp::Zero,
            ..Stencil::default()
        };
        let mut stencil = vec![0u8; BLOCK_PIXELS];
        let mut depth = vec![0.5f32; BLOCK_PIXELS];
        stencil[1] = 1;
        stencil[2] = 1;
        let mut z = [0.25f32; BLOCK_PIXELS];
        z[2] = 0.75; // fails the depth test
        let d = DepthTest {
            func: CompareFunc::Less,
            write: true,
        };
        // Pixels 0, 1, 2 covered; 3 not (stencil 0 stays 0 untouched).
        let out = s.apply_block(&mut stencil, &mut depth, 0, &z, 0b0111, Some(d));
        assert_eq!(out, 0b0010);
        // 0: stencil fail → replace (1); 1: pass → zero; 2: zfail → incr.
        assert_eq!(&stencil[..4], &[1, 0, 2, 0]);
        assert_eq!(&depth[..4], &[0.5, 0.25, 0.5, 0.5]);
        // Without a depth test every stencil pass is a zpass.
        let mut st2 = vec![1u8; BLOCK_PIXELS];
        let out = s.apply_block(&mut st2, &mut depth, 0, &z, 0b11, None);
        assert_eq!(out, 0b11);
        assert_eq!(&st2[..3], &[0, 0, 1]);
    }
}
