//! The depth test (GL 1.5 §4.1.5) and the comparison functions it shares
//! with the alpha test.

use super::traverse::BLOCK_PIXELS;

/// A comparison function (glDepthFunc, glAlphaFunc).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum CompareFunc {
    /// GL_NEVER.
    Never,
    /// GL_LESS (the depth-test default).
    #[default]
    Less,
    /// GL_EQUAL.
    Equal,
    /// GL_LEQUAL.
    LessEqual,
    /// GL_GREATER.
    Greater,
    /// GL_NOTEQUAL.
    NotEqual,
    /// GL_GEQUAL.
    GreaterEqual,
    /// GL_ALWAYS (the alpha-test default).
    Always,
}

impl CompareFunc {
    /// Whether `incoming` passes against `stored`.
    #[inline]
    pub fn passes(self, incoming: f32, stored: f32) -> bool {
        match self {
            CompareFunc::Never => false,
            CompareFunc::Less => incoming < stored,
            CompareFunc::Equal => incoming == stored,
            CompareFunc::LessEqual => incoming <= stored,
            CompareFunc::Greater => incoming > stored,
            CompareFunc::NotEqual => incoming != stored,
            CompareFunc::GreaterEqual => incoming >= stored,
            CompareFunc::Always => true,
        }
    }
}

impl CompareFunc {
    /// Bit p set when `incoming[p]` passes against `stored[p]`: the
    /// function chosen once, then one comparison per lane.
    #[inline(always)]
    pub fn pass_mask(self, incoming: &[f32; BLOCK_PIXELS], stored: &[f32; BLOCK_PIXELS]) -> u64 {
        #[inline(always)]
        fn lanes(
            a: &[f32; BLOCK_PIXELS],
            b: &[f32; BLOCK_PIXELS],
            f: impl Fn(f32, f32) -> bool,
        ) -> u64 {
            let mut m = 0u64;
            for p in 0..BLOCK_PIXELS {
                m |= (f(a[p], b[p]) as u64) << p;
            }
            m
        }
        match self {
            CompareFunc::Never => 0,
            CompareFunc::Less => lanes(incoming, stored, |a, b| a < b),
            CompareFunc::Equal => lanes(incoming, stored, |a, b| a == b),
            CompareFunc::LessEqual => lanes(incoming, stored, |a, b| a <= b),
            CompareFunc::Greater => lanes(incoming, stored, |a, b| a > b),
            CompareFunc::NotEqual => lanes(incoming, stored, |a, b| a != b),
            CompareFunc::GreaterEqual => lanes(incoming, stored, |a, b| a >= b),
            CompareFunc::Always => u64::MAX,
        }
    }
}

/// The depth test of a draw: the function, and whether passing fragments
/// write their depth (glDepthMask).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DepthTest {
    /// glDepthFunc.
    pub func: CompareFunc,
    /// glDepthMask.
    pub write: bool,
}

impl DepthTest {
    /// Tests the pixels of a block in `mask` (bit p for pixel p, stored
    /// at `depth[base + p]`) whose depths are `z` against the stored
    /// depths, writes the passing ones if the mask allows, and returns the
    /// passing mask. In lanes: every pixel is compared, the mask then
    /// selects.
    #[inline(always)]
    pub fn apply_block(
        &self,
        depth: &mut [f32],
        base: usize,
        z: &[f32; BLOCK_PIXELS],
        mask: u64,
    ) -> u64 {
        let stored: &mut [f32; BLOCK_PIXELS] = (&mut depth[base..base + BLOCK_PIXELS])
            .try_into()
            .expect("a block of depths");
        let out = self.func.pass_mask(z, stored) & mask;
        if self.write {
            for (p, (d, &z)) in stored.iter_mut().zip(z.iter()).enumerate() {
                if out & (1 << p) != 0 {
                    *d = z;
                }
            }
        }
        out
    }
}
