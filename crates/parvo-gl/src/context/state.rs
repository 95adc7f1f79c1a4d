//! The GL state a [`Context`](super::Context) keeps, readable through
//! [`Context::state`](super::Context::state) (what glGet* reports).

use super::lighting::LightingState;
use super::matrix::{
    MatrixMode, MatrixStack, MAX_MODELVIEW_DEPTH, MAX_PROJECTION_DEPTH, MAX_TEXTURE_DEPTH,
};
use super::texgen::{initial_texgen, TexGenCoord, TexGenState};
use parvo::pipeline::{Blend, CompareFunc, CullFace, FrontFace, ShadeModel, TexEnv};
use parvo::texture::PixelStore;
use parvo::MAX_TEXTURE_UNITS;

/// A capability of glEnable / glDisable / glIsEnabled.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Cap {
    /// GL_TEXTURE_1D, of the active texture unit (the lowest precedence,
    /// GL 1.5 §3.8.15).
    Texture1D,
    /// GL_TEXTURE_2D, of the active texture unit.
    Texture2D,
    /// GL_TEXTURE_3D, of the active texture unit (wins over GL_TEXTURE_2D
    /// and GL_TEXTURE_1D).
    Texture3D,
    /// GL_TEXTURE_CUBE_MAP, of the active texture unit (wins over
    /// GL_TEXTURE_2D on the same unit, GL 1.5 §3.8.15).
    TextureCubeMap,
    /// GL_TEXTURE_CUBE_MAP_SEAMLESS (ARB_seamless_cube_map, global): cube
    /// maps filter across their faces' edges.
    TextureCubeMapSeamless,
    /// GL_TEXTURE_GEN_S, _T, _R, _Q, of the active texture unit.
    TextureGen(TexGenCoord),
    /// GL_NORMALIZE: normals are scaled to unit length after the modelview
    /// transform (wins over GL_RESCALE_NORMAL when both are on).
    Normalize,
    /// GL_RESCALE_NORMAL: normals are rescaled by the factor that undoes a
    /// uniform scale in the modelview.
    RescaleNormal,
    /// GL_DEPTH_TEST.
    DepthTest,
    /// GL_CULL_FACE.
    CullFace,
    /// GL_BLEND.
    Blend,
    /// GL_ALPHA_TEST.
    AlphaTest,
    /// GL_SCISSOR_TEST.
    ScissorTest,
    /// GL_DITHER (on by default; parvo's colour buffer is RGBA8, so dithering
    /// changes nothing).
    Dither,
    /// GL_POLYGON_OFFSET_FILL: glPolygonOffset applies to filled polygons.
    PolygonOffsetFill,
    /// GL_POLYGON_OFFSET_LINE (recorded; lines are not drawn yet).
    PolygonOffsetLine,
    /// GL_POLYGON_OFFSET_POINT (recorded; points are not drawn yet).
    PolygonOffsetPoint,
    /// GL_POINT_SMOOTH, GL_LINE_SMOOTH, GL_LINE_STIPPLE, GL_POLYGON_STIPPLE.
    Raster(super::raster::RasterCap),
    /// GL_MAP1_*, GL_MAP2_*, GL_AUTO_NORMAL.
    Eval(super::eval::EvalCap),
    /// GL_LIGHTING.
    Lighting,
    /// GL_LIGHT0 + i (GL_INVALID_ENUM for i ≥ GL_MAX_LIGHTS).
    Light(usize),
    /// GL_COLOR_MATERIAL.
    ColorMaterial,
    /// GL_PER_PIXEL_LIGHTING_PARVO (parvo extension): light every pixel.
    PerPixelLighting,
    /// GL_COLOR_LOGIC_OP and the other per-fragment operations of
    /// `context/fragops.rs`.
    FragOps(super::fragops::FragCap),
    /// GL_STENCIL_TEST (GL 1.5 §4.1.4).
    StencilTest,
    /// GL_CLIP_PLANEi (GL 1.5 §2.11), i < 6.
    ClipPlane(usize),
}

impl Cap {
    /// GL_INVALID_ENUM for a capability that does not exist (a light past
    /// GL_LIGHT7).
    pub fn check(self) -> Result<Cap, super::GlError> {
        match self {
            Cap::Light(i) if i >= parvo::pipeline::MAX_LIGHTS => Err(super::GlError::InvalidEnum),
            Cap::ClipPlane(i) if i >= parvo::raster::MAX_CLIP_PLANES => {
                Err(super::GlError::InvalidEnum)
            }
            _ => Ok(self),
        }
    }
}

/// A hint mode (glHint).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum HintMode {
    /// GL_FASTEST.
    Fastest,
    /// GL_NICEST.
    Nicest,
    /// GL_DONT_CARE (the initial value).
    #[default]
    DontCare,
}

/// What glHint can be asked about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum HintTarget {
    /// GL_PERSPECTIVE_CORRECTION_HINT: GL_FASTEST selects affine
    /// (screen-linear) interpolation of colours and texture coordinates.
    PerspectiveCorrection,
    /// GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT, GL_POLYGON_SMOOTH_HINT,
    /// GL_FOG_HINT: recorded, no effect.
    Other(u32),
}

/// One texture unit's state.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitState {
    /// Whether GL_TEXTURE_1D is enabled on this unit.
    pub texture_1d: bool,
    /// The texture object bound to GL_TEXTURE_1D (0 = the default 1D
    /// texture).
    pub binding_1d: u32,
    /// Whether GL_TEXTURE_3D is enabled on this unit.
    pub texture_3d: bool,
    /// The texture object bound to GL_TEXTURE_3D (0 = the default 3D
    /// texture).
    pub binding_3d: u32,
    /// Whether GL_TEXTURE_2D is enabled on this unit.
    pub texture_2d: bool,
    /// The texture object bound to GL_TEXTURE_2D (0 = the default texture).
    pub binding: u32,
    /// Whether GL_TEXTURE_CUBE_MAP is enabled on this unit.
    pub texture_cube_map: bool,
    /// The texture object bound to GL_TEXTURE_CUBE_MAP (0 = the default
    /// cube map, another object than the default 2D texture).
    pub cube_binding: u32,
    /// The unit's texture environment.
    pub env: TexEnv,
    /// The unit's TEXTURE matrix stack.
    pub matrix: MatrixStack,
    /// The unit's current texture coordinates (s, t, r, q).
    pub texcoord: [f32; 4],
    /// The unit's texture-coordinate generation for s, t, r, q (glTexGen).
    pub texgen: [TexGenState; 4],
}

impl Default for UnitState {
    fn default() -> Self {
        UnitState {
            texture_1d: false,
            binding_1d: 0,
            texture_3d: false,
            binding_3d: 0,
            texture_2d: false,
            binding: 0,
            texture_cube_map: false,
            cube_binding: 0,
            env: TexEnv::default(),
            matrix: MatrixStack::new(MAX_TEXTURE_DEPTH),
            texcoord: [0.0, 0.0, 0.0, 1.0],
            texgen: initial_texgen(),
        }
    }
}

/// The state of a context, with GL's initial values (GL 1.5 §6.2).
#[derive(Debug, Clone, PartialEq)]
pub struct GlState {
    /// glMatrixMode.
    pub matrix_mode: MatrixMode,
    /// The MODELVIEW stack.
    pub modelview: MatrixStack,
    /// The PROJECTION stack.
    pub projection: MatrixStack,
    /// The texture units.
    pub units: [UnitState; MAX_TEXTURE_UNITS],
    /// glActiveTexture, as a unit index.
    pub active_unit: usize,
    /// glClientActiveTexture, as a unit index.
    pub client_active_unit: usize,
    /// The current colour (glColor).
    pub color: [f32; 4],
    /// The current normal (glNormal).
    pub normal: [f32; 3],
    /// The current tangent (x, y, z, w) (glTangent*PARVO, parvo extension).
    pub tangent: [f32; 4],
    /// glViewport (x, y, width, height).
    pub viewport: [i32; 4],
    /// glDepthRange (near, far).
    pub depth_range: [f32; 2],
    /// glScissor (x, y, width, height).
    pub scissor: [i32; 4],
    /// GL_DEPTH_TEST.
    pub depth_test: bool,
    /// glDepthFunc.
    pub depth_func: CompareFunc,
    /// glDepthMask.
    pub depth_mask: bool,
    /// glClearDepth.
    pub clear_depth: f32,
    /// glClearColor.
    pub clear_color: [f32; 4],
    /// glColorMask.
    pub color_mask: [bool; 4],
    /// GL_CULL_FACE.
    pub cull_enabled: bool,
    /// glCullFace.
    pub cull_face: CullFace,
    /// glFrontFace.
    pub front_face: FrontFace,
    /// glShadeModel.
    pub shade_model: ShadeModel,
    /// GL_ALPHA_TEST.
    pub alpha_test: bool,
    /// glAlphaFunc (function, reference in [0, 1]).
    pub alpha_func: (CompareFunc, f32),
    /// GL_BLEND.
    pub blend_enabled: bool,
    /// glBlendFunc.
    pub blend: Blend,
    /// GL_SCISSOR_TEST.
    pub scissor_test: bool,
    /// GL_DITHER.
    pub dither: bool,
    /// GL_NORMALIZE.
    pub normalize: bool,
    /// GL_RESCALE_NORMAL.
    pub rescale_normal: bool,
    /// GL_TEXTURE_CUBE_MAP_SEAMLESS.
    pub seamless_cube_map: bool,
    /// GL_PERSPECTIVE_CORRECTION_HINT.
    pub perspective_hint: HintMode,
    /// glPixelStore unpack modes.
    pub unpack: PixelStore,
    /// glPixelStore pack modes.
    pub pack: PixelStore,
    /// glPolygonOffset and its three enables.
    pub polygon_offset: super::PolygonOffsetState,
    /// Points, lines, polygon modes, stipples and the edge flag.
    pub raster: super::raster::RasterGlState,
    /// Lights, materials, the light model and colour material.
    pub lighting: LightingState,
    /// The raster position, pixel zoom, transfer and the other store modes.
    pub pixels: super::PixelGlState,
    /// The per-fragment operations of `context/fragops.rs`.
    pub fragops: super::fragops::FragOpsState,
    /// glDrawBuffer and glReadBuffer.
    pub color_buffers: super::ColorBuffers,
    /// The colour-index values (no effect in an RGBA context).
    pub color_index: super::ColorIndexState,
    /// glSampleCoverage (no effect with one sample per pixel).
    pub sample_coverage: super::SampleCoverage,
    /// The occlusion queries.
    pub queries: super::QueryState,
    /// glStencilFunc, glStencilOp, glStencilMask, glClearStencil and
    /// GL_STENCIL_TEST.
    pub stencil: super::stencil::StencilGlState,
    /// glClipPlane and GL_CLIP_PLANE0..5, in eye space.
    pub clip_planes: super::clip_planes::ClipPlaneState,
    /// GL_ACCUM_CLEAR_VALUE (glClearAccum), each in [−1, 1].
    pub clear_accum: [f32; 4],
    /// The evaluators' maps, enables and grids (`context/eval.rs`).
    pub eval: super::eval::EvalState,
}

impl GlState {
    /// GL's initial state for a `width` x `height` drawable.
    pub fn new(width: i32, height: i32) -> GlState {
        GlState {
            matrix_mode: MatrixMode::Modelview,
            modelview: MatrixStack::new(MAX_MODELVIEW_DEPTH),
            projection: MatrixStack::new(MAX_PROJECTION_DEPTH),
            units: Default::default(),
            active_unit: 0,
            client_active_unit: 0,
            color: [1.0; 4],
            normal: [0.0, 0.0, 1.0],
            tangent: [1.0, 0.0, 0.0, 1.0],
            viewport: [0, 0, width, height],
            depth_range: [0.0, 1.0],
            scissor: [0, 0, width, height],
            depth_test: false,
            depth_func: CompareFunc::Less,
            depth_mask: true,
            clear_depth: 1.0,
            clear_color: [0.0; 4],
            color_mask: [true; 4],
            cull_enabled: false,
            cull_face: CullFace::Back,
            front_face: FrontFace::Ccw,
            shade_model: ShadeModel::Smooth,
            alpha_test: false,
            alpha_func: (CompareFunc::Always, 0.0),
            blend_enabled: false,
            blend: Blend::default(),
            scissor_test: false,
            dither: true,
            normalize: false,
            rescale_normal: false,
            seamless_cube_map: false,
            perspective_hint: HintMode::DontCare,
            unpack: PixelStore::default(),
            pack: PixelStore::default(),
            polygon_offset: super::PolygonOffsetState::default(),
            raster: Default::default(),
            lighting: LightingState::default(),
            pixels: super::PixelGlState::new(),
            fragops: Default::default(),
            color_buffers: Default::default(),
            color_index: Default::default(),
            sample_coverage: Default::default(),
            queries: Default::default(),
            stencil: Default::default(),
            clip_planes: Default::default(),
            clear_accum: [0.0; 4],
            eval: Default::default(),
        }
    }
}
