//! Per-fragment operations beyond glBlendFunc (GL 1.5 §4.1):
//! glBlendFuncSeparate, glBlendEquation, glBlendColor (§4.1.7) and
//! glLogicOp with GL_COLOR_LOGIC_OP (§4.1.10).

use super::{clamp01, Context, GlError, GlResult};
use parvo::pipeline::{BlendEquation, BlendFactor, DrawState, LogicOp};

/// A capability of the per-fragment operations (glEnable).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FragCap {
    /// GL_COLOR_LOGIC_OP: glLogicOp replaces blending.
    ColorLogicOp,
}

/// The GL state of the per-fragment operations this module adds, as glGet
/// reports it (the blend factors, equation and colour live in
/// [`GlState::blend`](super::GlState::blend)).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FragOpsState {
    /// GL_COLOR_LOGIC_OP.
    pub logic_op_enabled: bool,
    /// glLogicOp (GL_LOGIC_OP_MODE, initially GL_COPY).
    pub logic_op: LogicOp,
}

impl FragOpsState {
    /// glEnable / glDisable of `cap`.
    pub fn set(&mut self, cap: FragCap, on: bool) {
        match cap {
            FragCap::ColorLogicOp => self.logic_op_enabled = on,
        }
    }

    /// glIsEnabled of `cap`.
    pub fn enabled(&self, cap: FragCap) -> bool {
        match cap {
            FragCap::ColorLogicOp => self.logic_op_enabled,
        }
    }

    /// Fills in a draw's state.
    pub(super) fn resolve(&self, d: &mut DrawState) {
        d.logic_op = self.logic_op_enabled.then_some(self.logic_op);
    }
}

impl Context {
    /// glBlendFuncSeparate (GL 1.4): the RGB and alpha factors apart.
    /// GL_SRC_ALPHA_SATURATE is a source factor only (GL_INVALID_ENUM as a
    /// destination factor, GL 1.5 §4.1.7).
    pub fn blend_func_separate(
        &mut self,
        src_rgb: BlendFactor,
        dst_rgb: BlendFactor,
        src_alpha: BlendFactor,
        dst_alpha: BlendFactor,
    ) -> GlResult {
        self.command(|c| {
            if dst_rgb == BlendFactor::SrcAlphaSaturate
                || dst_alpha == BlendFactor::SrcAlphaSaturate
            {
                return Err(GlError::InvalidEnum);
            }
            let b = &mut c.state.blend;
            b.src = src_rgb;
            b.dst = dst_rgb;
            b.src_alpha = src_alpha;
            b.dst_alpha = dst_alpha;
            Ok(())
        })
    }

    /// glBlendEquation (GL 1.4; EXT_blend_minmax, EXT_blend_subtract).
    pub fn blend_equation(&mut self, equation: BlendEquation) -> GlResult {
        self.command(|c| {
            c.state.blend.equation = equation;
            Ok(())
        })
    }

    /// glBlendColor (GL 1.4; EXT_blend_color): each component clamped to
    /// [0, 1].
    pub fn blend_color(&mut self, r: f32, g: f32, b: f32, a: f32) -> GlResult {
        self.command(|c| {
            c.state.blend.color = [r, g, b, a].map(clamp01);
            Ok(())
        })
    }

    /// glLogicOp.
    pub fn logic_op(&mut self, op: LogicOp) -> GlResult {
        self.command(|c| {
            c.state.fragops.logic_op = op;
            Ok(())
        })
    }
}
