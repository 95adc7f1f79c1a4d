//! The state a draw is made with, resolved once when the draw starts.

use super::bump::Bump;
use super::combine::Combine;
use super::lighting::Lighting;
use super::texgen::TexGen;
use crate::cpu::Isa;
use crate::texture::Texture;
use crate::MAX_TEXTURE_UNITS;
use glam::Mat4;
use std::sync::Arc;

pub use crate::raster::CompareFunc;

/// Which faces glCullFace removes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum CullFace {
    /// GL_FRONT.
    Front,
    /// GL_BACK (the default).
    #[default]
    Back,
    /// GL_FRONT_AND_BACK.
    FrontAndBack,
}

/// Which winding is front-facing (glFrontFace).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum FrontFace {
    /// GL_CCW (the default).
    #[default]
    Ccw,
    /// GL_CW.
    Cw,
}

/// glShadeModel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum ShadeModel {
    /// GL_FLAT: the provoking vertex's colour over the whole primitive.
    Flat,
    /// GL_SMOOTH (the default).
    #[default]
    Smooth,
}

/// A blend factor (glBlendFunc, GL 1.5 tables 4.1 and 4.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BlendFactor {
    /// GL_ZERO.
    Zero,
    /// GL_ONE.
    One,
    /// GL_SRC_COLOR.
    SrcColor,
    /// GL_ONE_MINUS_SRC_COLOR.
    OneMinusSrcColor,
    /// GL_DST_COLOR.
    DstColor,
    /// GL_ONE_MINUS_DST_COLOR.
    OneMinusDstColor,
    /// GL_SRC_ALPHA.
    SrcAlpha,
    /// GL_ONE_MINUS_SRC_ALPHA.
    OneMinusSrcAlpha,
    /// GL_DST_ALPHA.
    DstAlpha,
    /// GL_ONE_MINUS_DST_ALPHA.
    OneMinusDstAlpha,
    /// GL_SRC_ALPHA_SATURATE.
    SrcAlphaSaturate,
    /// GL_CONSTANT_COLOR (GL 1.4, the colour of glBlendColor).
    ConstantColor,
    /// GL_ONE_MINUS_CONSTANT_COLOR.
    OneMinusConstantColor,
    /// GL_CONSTANT_ALPHA.
    ConstantAlpha,
    /// GL_ONE_MINUS_CONSTANT_ALPHA.
    OneMinusConstantAlpha,
}

/// glBlendEquation (GL 1.5 §4.1.7, table 4.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum BlendEquation {
    /// GL_FUNC_ADD (the default): s·S + d·D.
    #[default]
    Add,
    /// GL_FUNC_SUBTRACT: s·S − d·D.
    Subtract,
    /// GL_FUNC_REVERSE_SUBTRACT: d·D − s·S.
    ReverseSubtract,
    /// GL_MIN: min(s, d), the factors unused.
    Min,
    /// GL_MAX: max(s, d), the factors unused.
    Max,
}

/// Blending state: glBlendFuncSeparate (glBlendFunc sets RGB and alpha
/// alike), glBlendEquation and glBlendColor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Blend {
    /// Source factor for R, G, B.
    pub src: BlendFactor,
    /// Destination factor for R, G, B.
    pub dst: BlendFactor,
    /// Source factor for A.
    pub src_alpha: BlendFactor,
    /// Destination factor for A.
    pub dst_alpha: BlendFactor,
    /// The equation of R, G, B (glBlendEquation sets both; GL 2.0's
    /// glBlendEquationSeparate, EXT_blend_equation_separate, each).
    pub equation: BlendEquation,
    /// The equation of A.
    pub equation_alpha: BlendEquation,
    /// GL_BLEND_COLOR, components in [0, 1].
    pub color: [f32; 4],
}

impl Blend {
    /// glBlendFunc(`src`, `dst`): the same factors for RGB and alpha, the
    /// other state initial (GL_FUNC_ADD, a blend colour of 0).
    pub const fn func(src: BlendFactor, dst: BlendFactor) -> Blend {
        Blend {
            src,
            dst,
            src_alpha: src,
            dst_alpha: dst,
            equation: BlendEquation::Add,
            equation_alpha: BlendEquation::Add,
            color: [0.0; 4],
        }
    }
}

impl Default for Blend {
    fn default() -> Self {
        Blend::func(BlendFactor::One, BlendFactor::Zero)
    }
}

/// glLogicOp (GL 1.5 §4.1.10, table 4.5): the operation on the bits of the
/// source s and destination d values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum LogicOp {
    /// GL_CLEAR: 0.
    Clear,
    /// GL_AND: s ∧ d.
    And,
    /// GL_AND_REVERSE: s ∧ ¬d.
    AndReverse,
    /// GL_COPY (the default): s.
    #[default]
    Copy,
    /// GL_AND_INVERTED: ¬s ∧ d.
    AndInverted,
    /// GL_NOOP: d.
    Noop,
    /// GL_XOR: s xor d.
    Xor,
    /// GL_OR: s ∨ d.
    Or,
    /// GL_NOR: ¬(s ∨ d).
    Nor,
    /// GL_EQUIV: ¬(s xor d).
    Equiv,
    /// GL_INVERT: ¬d.
    Invert,
    /// GL_OR_REVERSE: s ∨ ¬d.
    OrReverse,
    /// GL_COPY_INVERTED: ¬s.
    CopyInverted,
    /// GL_OR_INVERTED: ¬s ∨ d.
    OrInverted,
    /// GL_NAND: ¬(s ∧ d).
    Nand,
    /// GL_SET: all ones.
    Set,
}

/// The texture environment function (GL_TEXTURE_ENV_MODE, GL 1.5 §3.13).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum TexEnvMode {
    /// GL_REPLACE.
    Replace,
    /// GL_MODULATE (the default).
    #[default]
    Modulate,
    /// GL_DECAL.
    Decal,
    /// GL_BLEND (uses GL_TEXTURE_ENV_COLOR).
    Blend,
    /// GL_ADD.
    Add,
    /// GL_COMBINE: the functions of [`TexEnv::combine`].
    Combine,
    /// GL_BUMP_PARVO (parvo extension): the unit's texture perturbs the
    /// per-pixel normal as [`TexEnv::bump`] says, and adds no colour
    /// (see [`super::bump`]).
    Bump,
}

/// One texture unit's environment (glTexEnv).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TexEnv {
    /// GL_TEXTURE_ENV_MODE.
    pub mode: TexEnvMode,
    /// GL_TEXTURE_ENV_COLOR, components in [0, 1].
    pub color: [f32; 4],
    /// GL_TEXTURE_LOD_BIAS of GL_TEXTURE_FILTER_CONTROL (per unit).
    pub lod_bias: f32,
    /// The GL_COMBINE functions, sources, operands and scales (used when
    /// `mode` is [`TexEnvMode::Combine`]).
    pub combine: Combine,
    /// What the texture of a [`TexEnvMode::Bump`] unit holds, and the bump
    /// scale (parvo extension).
    pub bump: Bump,
}

impl Default for TexEnv {
    fn default() -> Self {
        TexEnv {
            mode: TexEnvMode::Modulate,
            color: [0.0; 4],
            lod_bias: 0.0,
            combine: Combine::default(),
            bump: Bump::default(),
        }
    }
}

/// An enabled texture unit: the bound texture and its environment.
#[derive(Debug, Clone)]
pub struct TextureUnit {
    /// The texture of the unit's enabled target: bound to GL_TEXTURE_2D, or
    /// a cube map ([`Texture::is_cube`]) bound to GL_TEXTURE_CUBE_MAP.
    pub texture: Arc<Texture>,
    /// The unit's texture environment.
    pub env: TexEnv,
}

/// What happens to normals after the modelview transform (GL 1.5 §2.11.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum NormalMode {
    /// Neither GL_NORMALIZE nor GL_RESCALE_NORMAL (the initial state): the
    /// transformed normal as it comes.
    #[default]
    AsGiven,
    /// GL_RESCALE_NORMAL (without GL_NORMALIZE): scaled by the factor that
    /// undoes a uniform scale in the modelview.
    Rescale,
    /// GL_NORMALIZE: scaled to unit length.
    Normalize,
}

/// glViewport and glDepthRange.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Viewport {
    /// Lower-left x in window coordinates.
    pub x: i32,
    /// Lower-left y in window coordinates.
    pub y: i32,
    /// Width in pixels.
    pub width: i32,
    /// Height in pixels.
    pub height: i32,
    /// glDepthRange near, in [0, 1].
    pub near: f32,
    /// glDepthRange far, in [0, 1].
    pub far: f32,
}

/// The transforms of the vertex stage.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transforms {
    /// The top of the MODELVIEW stack.
    pub modelview: Mat4,
    /// The top of the PROJECTION stack.
    pub projection: Mat4,
    /// The top of each unit's TEXTURE stack.
    pub texture: [Mat4; MAX_TEXTURE_UNITS],
}

impl Default for Transforms {
    fn default() -> Self {
        Transforms {
            modelview: Mat4::IDENTITY,
            projection: Mat4::IDENTITY,
            texture: [Mat4::IDENTITY; MAX_TEXTURE_UNITS],
        }
    }
}

/// Everything a draw needs, resolved before the draw starts.
#[derive(Debug, Clone)]
pub struct DrawState {
    /// MODELVIEW, PROJECTION and TEXTURE matrices.
    pub transforms: Transforms,
    /// Viewport and depth range.
    pub viewport: Viewport,
    /// glCullFace when GL_CULL_FACE is enabled, else `None`.
    pub cull: Option<CullFace>,
    /// glFrontFace.
    pub front_face: FrontFace,
    /// glShadeModel.
    pub shade_model: ShadeModel,
    /// `false` when GL_PERSPECTIVE_CORRECTION_HINT is GL_FASTEST: attributes
    /// are then interpolated linearly in screen space (affine).
    pub perspective_correct: bool,
    /// The instruction set the draw's block loops run in ([`Isa::detect`]
    /// by default; every choice gives the same image).
    pub isa: Isa,
    /// glDepthFunc when GL_DEPTH_TEST is enabled, else `None`.
    pub depth_test: Option<CompareFunc>,
    /// glDepthMask.
    pub depth_write: bool,
    /// glAlphaFunc (function, reference) when GL_ALPHA_TEST is enabled.
    pub alpha_test: Option<(CompareFunc, f32)>,
    /// glStencilFunc, glStencilOp and glStencilMask when GL_STENCIL_TEST
    /// is on and there is a stencil buffer (GL 1.5 §4.1.4), else `None`.
    pub stencil: Option<super::stencil::Stencil>,
    /// glBlendFunc when GL_BLEND is enabled.
    pub blend: Option<Blend>,
    /// glLogicOp when GL_COLOR_LOGIC_OP is enabled: it replaces blending
    /// (GL 1.5 §4.1.10).
    pub logic_op: Option<LogicOp>,
    /// glFog when GL_FOG is enabled (GL 1.5 §3.10), else `None`.
    pub fog: Option<super::fog::Fog>,
    /// GL_COLOR_SUM (GL 1.5 §3.9): without lighting, the vertices'
    /// secondary colour is added after texturing. (With lighting, the sum
    /// follows GL_SEPARATE_SPECULAR_COLOR.)
    pub color_sum: bool,
    /// glColorMask.
    pub color_mask: [bool; 4],
    /// The scissor rectangle (x, y, width, height) when GL_SCISSOR_TEST is on.
    pub scissor: Option<[i32; 4]>,
    /// The user clip planes in eye space, each when its GL_CLIP_PLANEi is
    /// on (GL 1.5 §2.11; [`super::clip_planes`]).
    pub clip_planes: super::clip_planes::EyePlanes,
    /// Texture units with texturing on, in unit order; `None` for a unit
    /// whose texturing is off (disabled, or its texture is incomplete).
    pub units: [Option<TextureUnit>; MAX_TEXTURE_UNITS],
    /// Each unit's texture-coordinate generation (read for enabled units).
    pub texgen: [TexGen; MAX_TEXTURE_UNITS],
    /// GL_NORMALIZE / GL_RESCALE_NORMAL.
    pub normal_mode: NormalMode,
    /// glPolygonOffset when GL_POLYGON_OFFSET_FILL is on (GL 1.5 §3.5.5):
    /// added to each triangle's depth plane at setup.
    pub polygon_offset: Option<crate::raster::PolygonOffset>,
    /// Points, lines, polygon modes and stipples (`pipeline/lines.rs`).
    pub raster: super::lines::RasterState,
    /// The lights, materials and light model when GL_LIGHTING is on, else
    /// `None` (the vertex colour is used as it is).
    pub lighting: Option<Lighting>,
    /// GL_TEXTURE_CUBE_MAP_SEAMLESS (ARB_seamless_cube_map): cube maps are
    /// filtered across their faces' edges ([`crate::texture::cube`]).
    pub seamless_cube_map: bool,
    /// Whether the draw adds the fragments that pass the depth test to the
    /// framebuffer's samples-passed count (an occlusion query is active,
    /// GL 1.5 §4.1.6; [`crate::Framebuffer::samples_passed`]).
    pub count_samples: bool,
}

impl DrawState {
    /// The GL initial state for a `width` x `height` window.
    pub fn new(width: i32, height: i32) -> DrawState {
        DrawState {
            transforms: Transforms::default(),
            viewport: Viewport {
                x: 0,
                y: 0,
                width,
                height,
                near: 0.0,
                far: 1.0,
            },
            cull: None,
            front_face: FrontFace::Ccw,
            shade_model: ShadeModel::Smooth,
            perspective_correct: true,
            isa: Isa::detect(),
            depth_test: None,
            depth_write: true,
            alpha_test: None,
            stencil: None,
            blend: None,
            logic_op: None,
            fog: None,
            color_sum: false,
            color_mask: [true; 4],
            scissor: None,
            clip_planes: [None; crate::raster::MAX_CLIP_PLANES],
            units: Default::default(),
            texgen: [TexGen::OFF; MAX_TEXTURE_UNITS],
            normal_mode: NormalMode::AsGiven,
            polygon_offset: None,
            raster: super::lines::RasterState::default(),
            lighting: None,
            seamless_cube_map: false,
            count_samples: false,
        }
    }
}
