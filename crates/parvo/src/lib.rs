//! # parvo — the engine
//!
//! A CPU implementation of the fixed-function OpenGL 1.x texture-mapping
//! pipeline, with explicit state and no globals. The layers (the
//! repository's `docs/ARCHITECTURE.md` draws them):
//!
//! - [`raster`]: homogeneous clipping, fixed-point triangle setup with the
//!   top-left rule, tile binning and 8x8-block traversal with the depth
//!   test. Knows nothing of textures.
//! - [`texture`]: images and pixel formats, wrap modes, filters, λ, mipmaps,
//!   area filters, and their SIMD lanes. Knows nothing of triangles.
//! - [`pipeline`]: the vertex stage (transforms, texture matrices), primitive
//!   assembly, the draw, and the fragment stage (texturing, texture
//!   environment, alpha test, depth test, blending) that joins the two
//!   leaves.
//! - [`framebuffer`]: colour, depth and stencil targets, stored in tiles of
//!   blocks; [`accum`]: the accumulation buffer beside them.
//! - [`cpu`]: the SIMD instruction set the block loops run in, chosen at
//!   run time.
//! - [`mesh`]: mesh utilities (per-vertex tangents for bump mapping).

pub mod accum;
pub mod color;
pub mod cpu;
pub mod error;
pub mod framebuffer;
pub mod mesh;
pub mod pipeline;
pub mod raster;
pub mod texture;

pub use error::Error;
pub use framebuffer::Framebuffer;

/// The number of texture units the engine supports (GL_MAX_TEXTURE_UNITS).
pub const MAX_TEXTURE_UNITS: usize = 8;

/// The largest texture side and framebuffer side accepted (GL_MAX_TEXTURE_SIZE).
pub const MAX_TEXTURE_SIZE: u32 = 16384;
