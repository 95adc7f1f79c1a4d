//! The stencil buffer's GL state (GL 1.5 §4.1.4, §4.2.2, §4.2.3; table
//! 6.17): glStencilFunc, glStencilOp, glStencilMask, glClearStencil and
//! GL_STENCIL_TEST, resolved into the engine's
//! [`parvo::pipeline::Stencil`] for a draw.

use super::{Context, GlResult};
use parvo::pipeline::{CompareFunc, DrawState, Stencil, StencilOp, STENCIL_BITS};

/// The stencil state as glGet reports it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StencilGlState {
    /// GL_STENCIL_TEST.
    pub enabled: bool,
    /// GL_STENCIL_FUNC.
    pub func: CompareFunc,
    /// GL_STENCIL_REF as given (glGet reports it unclamped; the test uses
    /// it clamped to [0, 2^s − 1]).
    pub reference: i32,
    /// GL_STENCIL_VALUE_MASK as given (all 32 bits kept, as glGet reports).
    pub value_mask: u32,
    /// GL_STENCIL_FAIL.
    pub fail: StencilOp,
    /// GL_STENCIL_PASS_DEPTH_FAIL.
    pub zfail: StencilOp,
    /// GL_STENCIL_PASS_DEPTH_PASS.
    pub zpass: StencilOp,
    /// GL_STENCIL_WRITEMASK as given.
    pub write_mask: u32,
    /// GL_STENCIL_CLEAR_VALUE as given (glClear writes its low bits).
    pub clear: i32,
}

impl Default for StencilGlState {
    /// The initial state (table 6.17): off, GL_ALWAYS with reference 0, all
    /// mask bits set, every operation GL_KEEP, clearing to 0.
    fn default() -> Self {
        StencilGlState {
            enabled: false,
            func: CompareFunc::Always,
            reference: 0,
            value_mask: u32::MAX,
            fail: StencilOp::Keep,
            zfail: StencilOp::Keep,
            zpass: StencilOp::Keep,
            write_mask: u32::MAX,
            clear: 0,
        }
    }
}

impl StencilGlState {
    /// The engine's stencil state: the reference clamped to the buffer's
    /// range, the masks cut to its bits.
    pub fn resolve(&self) -> Stencil {
        let max = (1i64 << STENCIL_BITS) - 1;
        Stencil {
            func: self.func,
            reference: (self.reference as i64).clamp(0, max) as u8,
            value_mask: self.value_mask as u8,
            fail: self.fail,
            zfail: self.zfail,
            zpass: self.zpass,
            write_mask: self.write_mask as u8,
        }
    }

    /// Fills in a draw's stencil test: on when GL_STENCIL_TEST is and the
    /// context has a stencil buffer (without one, GL 1.5 §4.1.4 has the
    /// test always pass and change nothing).
    pub(super) fn resolve_into(&self, d: &mut DrawState, has_buffer: bool) {
        d.stencil = (self.enabled && has_buffer).then(|| self.resolve());
    }
}

impl Context {
    /// Gives the context a stencil buffer of
    /// [`STENCIL_BITS`](parvo::pipeline::STENCIL_BITS) bits or none (as
    /// OSMesa's stencil bits ask). Without one the stencil test always
    /// passes and glClear leaves nothing to clear; a context starts with
    /// one.
    pub fn set_stencil_buffer(&mut self, present: bool) {
        self.stencil_buffer = present;
    }

    /// GL_STENCIL_BITS: 8 with a stencil buffer, else 0.
    pub fn stencil_bits(&self) -> u32 {
        if self.stencil_buffer {
            STENCIL_BITS
        } else {
            0
        }
    }

    /// glStencilFunc: the comparison, reference and value mask.
    pub fn stencil_func(&mut self, func: CompareFunc, reference: i32, mask: u32) -> GlResult {
        self.command(|c| {
            let s = &mut c.state.stencil;
            (s.func, s.reference, s.value_mask) = (func, reference, mask);
            Ok(())
        })
    }

    /// glStencilOp: the operations on stencil fail, depth fail and pass.
    pub fn stencil_op(&mut self, fail: StencilOp, zfail: StencilOp, zpass: StencilOp) -> GlResult {
        self.command(|c| {
            let s = &mut c.state.stencil;
            (s.fail, s.zfail, s.zpass) = (fail, zfail, zpass);
            Ok(())
        })
    }

    /// glStencilMask: the bits draws and glClear may write.
    pub fn stencil_mask(&mut self, mask: u32) -> GlResult {
        self.command(|c| {
            c.state.stencil.write_mask = mask;
            Ok(())
        })
    }

    /// glClearStencil.
    pub fn clear_stencil(&mut self, value: i32) -> GlResult {
        self.command(|c| {
            c.state.stencil.clear = value;
            Ok(())
        })
    }
}
