//! The depth test (GL 1.5 §4.1.5) and the comparison functions it shares
//! with the alpha test.

use super::traverse::{BLOCK_PIXELS, PIXEL_OFFSET};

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
    /// at `depth[base + PIXEL_OFFSET[p]]`) whose depths are `z` against
    /// the stored depths, writes the passing ones if the mask allows, and
    /// returns the passing mask.
    #[inline(always)]
    pub fn apply_block(
        &self,
        depth: &mut [f32],
        base: usize,
        z: &[f32; BLOCK_PIXELS],
        mask: u64,
    ) -> u64 {
        let mut out = 0;
        let mut m = mask;
        while m != 0 {
            let p = m.trailing_zeros() as usize;
            m &= m - 1;
            let d = &mut depth[base + PIXEL_OFFSET[p] as usize];
            if self.func.passes(z[p], *d) {
                out |= 1 << p;
                if self.write {
                    *d = z[p];
                }
            }
        }
        out
    }
}
