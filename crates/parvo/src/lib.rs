//! # parvo — the engine
//!
//! A CPU implementation of the fixed-function OpenGL 1.x texture-mapping
//! pipeline, with explicit state and no globals. The layers follow
//! `DESIGN.md`:
//!
//! - [`raster`]: homogeneous clipping, fixed-point triangle setup with the
//!   top-left rule, tile binning and 2x2-quad traversal. Knows nothing of
//!   textures.
//! - [`texture`]: images and pixel formats, wrap modes, filters. Knows nothing
//!   of triangles.
//! - [`pipeline`]: the vertex stage (transforms, texture matrices), primitive
//!   assembly, and the fragment stage (texturing, texture environment, alpha
//!   test, depth test, blending) that joins the two leaves.
//! - [`framebuffer`]: colour and depth targets, stored in tiles.

pub mod color;
pub mod cpu;
pub mod error;
pub mod framebuffer;
pub mod pipeline;
pub mod raster;
pub mod texture;

pub use error::Error;
pub use framebuffer::Framebuffer;

/// The number of texture units the engine supports (GL_MAX_TEXTURE_UNITS).
pub const MAX_TEXTURE_UNITS: usize = 4;

/// The largest texture side and framebuffer side accepted (GL_MAX_TEXTURE_SIZE).
pub const MAX_TEXTURE_SIZE: u32 = 16384;
