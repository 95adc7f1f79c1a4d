//! # parvo-gl
//!
//! An OpenGL 1.x-shaped state machine over the parvo engine: [`Context`]
//! with matrix stacks, glBegin/glEnd, vertex arrays, texture objects and
//! eight texture units, glTexParameter, glTexEnv (GL_COMBINE included),
//! glTexGen, and GL's error codes; the GLU helpers in [`glu`].
//!
//! ```
//! use parvo_gl::{Context, ClearMask};
//! use parvo::pipeline::Primitive;
//!
//! let mut gl = Context::new(64, 64).unwrap();
//! gl.clear_color(0.0, 0.0, 0.0, 1.0).unwrap();
//! gl.clear(ClearMask::COLOR).unwrap();
//! gl.begin(Primitive::Triangles).unwrap();
//! gl.color3f(1.0, 0.0, 0.0);
//! gl.vertex2f(-1.0, -1.0);
//! gl.vertex2f(1.0, -1.0);
//! gl.vertex2f(0.0, 1.0);
//! gl.end().unwrap();
//! assert_eq!(gl.framebuffer().pixel(32, 20), [255, 0, 0, 255]);
//! ```

pub mod context;
pub mod ffi;
pub mod gl;
pub mod glu;
pub mod lists;

pub use context::{
    Cap, ClearMask, ClientArray, ClipPlaneState, Context, CopyFormat, FogGlState, FogParam,
    FragCap, FragOpsState, GlError, GlResult, GlState, HintMode, HintTarget, LightModelParam,
    LightParam, LightingState, MaterialParam, MatrixMode, PixelStoreParam, PointParam,
    PolygonOffsetState, RasterCap, RasterGlState, StencilGlState, TexEnvParam, TexGenCoord,
    TexGenFunction, TexGenParam, TexGenState, TexParam, TextureTarget, VertexArrays,
};
pub use context::{
    ColorBuffer, ColorBuffers, ColorIndexState, QueryState, QueryTarget, SampleCoverage,
};
pub use context::{
    CopyPixelsType, PixelDataType, PixelGlState, PixelMap, PixelTransfer, PixelTransferParam,
    StoreModes,
};
pub use context::{EvalCap, EvalState, Map1, Map2, MapQuery, MapTarget, MeshMode, MAX_EVAL_ORDER};
pub use context::{FeedbackToken, FeedbackType, RenderMode, SelectState, MAX_NAME_STACK_DEPTH};
pub use lists::{ListMode, ListNameType, MAX_LIST_NESTING};
pub use parvo::texture::CubeFace;

/// The engine types that [`Context`]'s methods take and return (filters,
/// wrap modes, formats, primitives, the environment, blending, lighting
/// and fog enums, the framebuffer), so that a program depends on
/// `parvo_gl` alone.
pub use parvo::{
    pipeline::{
        AlphaOperand, BlendEquation, BlendFactor, BumpMap, ColorControl, ColorMaterialMode,
        CombineAlpha, CombineRgb, CombineSource, CompareFunc, CullFace, Face, FogMode, FogSource,
        FrontFace, LogicOp, PolygonMode, Primitive, RgbOperand, ShadeModel, TexEnvMode,
    },
    texture::{
        AreaFilter, BaseFormat, DepthTextureMode, MagFilter, MinFilter, PixelFormat, PixelType,
        TextureCompareMode, Wrap, MAX_ANISOTROPY,
    },
    Error, Framebuffer, MAX_TEXTURE_SIZE, MAX_TEXTURE_UNITS,
};
