//! Per-fragment operations beyond glBlendFunc (GL 1.5 §4.1):
//! glBlendFuncSeparate, glBlendEquation, glBlendColor (§4.1.7),
//! glLogicOp with GL_COLOR_LOGIC_OP (§4.1.10), and fog (§3.10: glFog,
//! glFogCoord, GL_FOG, GL_FOG_HINT).

use super::{clamp01, Context, GlError, GlResult, HintMode};
use parvo::pipeline::{BlendEquation, BlendFactor, DrawState, Fog, FogMode, FogSource, LogicOp};

/// A parameter of glFog.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FogParam {
    /// GL_FOG_MODE.
    Mode(FogMode),
    /// GL_FOG_DENSITY (GL_INVALID_VALUE if negative).
    Density(f32),
    /// GL_FOG_START.
    Start(f32),
    /// GL_FOG_END.
    End(f32),
    /// GL_FOG_COLOR (clamped to [0, 1]).
    Color([f32; 4]),
    /// GL_FOG_INDEX (colour-index mode: recorded).
    Index(f32),
    /// GL_FOG_COORDINATE_SOURCE.
    CoordSource(FogSource),
}

/// The fog state (GL 1.5 table 6.9) and the current fog coordinate.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FogGlState {
    /// GL_FOG.
    pub enabled: bool,
    /// glFog's mode, density, start, end, colour and coordinate source.
    pub params: Fog,
    /// GL_FOG_INDEX.
    pub index: f32,
    /// GL_CURRENT_FOG_COORDINATE (glFogCoord).
    pub coord: f32,
    /// GL_FOG_HINT (recorded: fog is computed per pixel whatever it is).
    pub hint: HintMode,
}

/// A capability of the per-fragment operations (glEnable).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FragCap {
    /// GL_COLOR_LOGIC_OP: glLogicOp replaces blending.
    ColorLogicOp,
    /// GL_FOG.
    Fog,
    /// GL_COLOR_SUM: without lighting, the secondary colour is added after
    /// texturing (GL 1.5 §3.9).
    ColorSum,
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
    /// glFog, GL_FOG and glFogCoord.
    pub fog: FogGlState,
    /// GL_COLOR_SUM.
    pub color_sum: bool,
    /// GL_CURRENT_SECONDARY_COLOR (glSecondaryColor; r, g, b).
    pub secondary_color: [f32; 3],
}

impl FragOpsState {
    /// glEnable / glDisable of `cap`.
    pub fn set(&mut self, cap: FragCap, on: bool) {
        match cap {
            FragCap::ColorLogicOp => self.logic_op_enabled = on,
            FragCap::Fog => self.fog.enabled = on,
            FragCap::ColorSum => self.color_sum = on,
        }
    }

    /// glIsEnabled of `cap`.
    pub fn enabled(&self, cap: FragCap) -> bool {
        match cap {
            FragCap::ColorLogicOp => self.logic_op_enabled,
            FragCap::Fog => self.fog.enabled,
            FragCap::ColorSum => self.color_sum,
        }
    }

    /// Fills in a draw's state.
    pub(super) fn resolve(&self, d: &mut DrawState) {
        d.logic_op = self.logic_op_enabled.then_some(self.logic_op);
        d.fog = self.fog.enabled.then_some(self.fog.params);
        d.color_sum = self.color_sum;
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

    /// glBlendEquation (GL 1.4; EXT_blend_minmax, EXT_blend_subtract):
    /// the RGB and alpha equations alike.
    pub fn blend_equation(&mut self, equation: BlendEquation) -> GlResult {
        self.blend_equation_separate(equation, equation)
    }

    /// glBlendEquationSeparate (GL 2.0; EXT_blend_equation_separate): the
    /// RGB and alpha equations apart.
    pub fn blend_equation_separate(
        &mut self,
        rgb: BlendEquation,
        alpha: BlendEquation,
    ) -> GlResult {
        self.command(|c| {
            let b = &mut c.state.blend;
            (b.equation, b.equation_alpha) = (rgb, alpha);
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

    /// glFog: GL_INVALID_VALUE for a negative density (GL 1.5 §3.10).
    pub fn fog(&mut self, param: FogParam) -> GlResult {
        self.command(|c| {
            let f = &mut c.state.fragops.fog;
            match param {
                FogParam::Mode(m) => f.params.mode = m,
                FogParam::Density(d) if d < 0.0 || d.is_nan() => return Err(GlError::InvalidValue),
                FogParam::Density(d) => f.params.density = d,
                FogParam::Start(v) => f.params.start = v,
                FogParam::End(v) => f.params.end = v,
                FogParam::Color(col) => f.params.color = col.map(clamp01),
                FogParam::Index(i) => f.index = i,
                FogParam::CoordSource(src) => f.params.source = src,
            }
            Ok(())
        })
    }

    /// glFogCoord: the current fog coordinate (allowed between glBegin
    /// and glEnd; each vertex takes it).
    pub fn fog_coord(&mut self, coord: f32) {
        self.state.fragops.fog.coord = coord;
    }

    /// glSecondaryColor3f (GL 1.4 §2.7): the current secondary colour
    /// (allowed between glBegin and glEnd; each vertex takes it).
    pub fn secondary_color3f(&mut self, r: f32, g: f32, b: f32) {
        self.state.fragops.secondary_color = [r, g, b];
    }
}
