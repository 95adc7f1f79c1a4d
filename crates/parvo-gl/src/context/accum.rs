//! The accumulation buffer's GL state and commands (GL 1.5 §4.2.3,
//! §4.2.4): glAccum, glClearAccum, and the buffer a context may have
//! ([`parvo::accum::AccumBuffer`]).

use super::{Context, GlError, GlResult};
use parvo::accum::{AccumBuffer, AccumOp, ACCUM_BITS};

impl Context {
    /// Gives the context an accumulation buffer of
    /// [`ACCUM_BITS`](parvo::accum::ACCUM_BITS) bits per component
    /// (cleared to 0), or takes it away. A context starts without one, as
    /// OSMesa's do unless accumulation bits are asked for.
    pub fn set_accum_buffer(&mut self, present: bool) {
        self.accum = if present {
            AccumBuffer::new(self.framebuffer.width(), self.framebuffer.height()).ok()
        } else {
            None
        };
    }

    /// GL_ACCUM_RED_BITS (and green, blue, alpha): 16 with an
    /// accumulation buffer, else 0.
    pub fn accum_bits(&self) -> u32 {
        if self.accum.is_some() {
            ACCUM_BITS
        } else {
            0
        }
    }

    /// The accumulation buffer, if the context has one.
    pub fn accum_buffer(&self) -> Option<&AccumBuffer> {
        self.accum.as_ref()
    }

    /// glClearAccum: the clear value, each component clamped to [−1, 1].
    pub fn clear_accum(&mut self, r: f32, g: f32, b: f32, a: f32) -> GlResult {
        self.command(|c| {
            c.state.clear_accum =
                [r, g, b, a].map(|v| if v.is_nan() { 0.0 } else { v.clamp(-1.0, 1.0) });
            Ok(())
        })
    }

    /// glAccum: GL_INVALID_OPERATION without an accumulation buffer
    /// (GL 1.5 §4.2.4) or inside glBegin. The operation covers the
    /// scissor rectangle when the scissor test is on; GL_RETURN writes
    /// through the colour mask.
    pub fn accum(&mut self, op: AccumOp) -> GlResult {
        self.command(|c| {
            let Some(acc) = c.accum.as_mut() else {
                return Err(GlError::InvalidOperation);
            };
            let s = &c.state;
            let scissor = s.scissor_test.then_some(s.scissor);
            acc.apply(op, &mut c.framebuffer, scissor, s.color_mask);
            Ok(())
        })
    }
}
