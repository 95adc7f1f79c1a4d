//! The pipeline: the vertex stage, primitive assembly, and the fragment stage
//! that joins the rasterizer to the texture units.
//!
//! [`draw()`] (and [`draw_indexed()`] for indexed vertices) is the entry
//! point: it takes object-space vertices and the resolved [`DrawState`],
//! and writes fragments into a [`crate::Framebuffer`].

pub mod blend;
pub mod bump;
pub mod clip_planes;
pub mod combine;
mod cube;
pub mod draw;
pub mod env;
pub mod fog;
pub mod fragment;
pub mod lighting;
pub mod lines;
pub mod pack;
pub mod pixels;
pub mod primitive;
mod shadow;
pub mod sink;
pub mod state;
pub mod stencil;
pub mod texgen;
pub mod vertex;
mod volume;

pub use bump::{Bump, BumpMap};
pub use combine::{AlphaOperand, Combine, CombineAlpha, CombineRgb, CombineSource, RgbOperand};
pub use draw::{draw, draw_from, draw_indexed, draw_indexed_from, draws_triangles, VertexSource};
pub use fog::{Fog, FogMode, FogSource};
pub use lighting::{
    ColorControl, ColorMaterial, ColorMaterialMode, Face, Light, LightModel, Lighting, Material,
    MaterialChange, MAX_LIGHTS,
};
pub use lines::{draw_flagged, draw_indexed_flagged, PointParams, PolygonMode, RasterState};
pub use primitive::Primitive;
pub use sink::{draw_to_sink, PrimitiveSink, SinkVertex};
pub use state::*;
pub use stencil::{Stencil, StencilOp, STENCIL_BITS};
pub use texgen::{eye_plane, TexGen, TexGenMode};
pub use vertex::{VaryingLayout, VertexInput, VertexStage};
