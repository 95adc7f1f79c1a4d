//! Textures: images and pixel formats, wrap modes, filters, sampling.
//!
//! This module knows nothing of triangles. The fragment stage hands it texture
//! coordinates (after the projective divide) and a level of detail λ, and gets
//! back an RGBA colour with the texture's base-format semantics (see
//! [`BaseFormat::expand`]).

pub mod aniso;
pub mod convert;
pub mod cube;
pub mod depth;
pub mod ewa;
pub mod filter;
pub mod format;
pub mod image;
pub mod lanes;
pub mod lod;
pub mod mipmap;
pub mod object;
pub mod packed;
pub mod pixel;
pub mod quad;
pub mod sampler;
pub mod shadow;
pub mod simd;
pub mod volume;
pub mod volume_sampler;
pub mod wrap;

pub use cube::{CubeFace, CubeSampler};
pub use depth::{DepthPrecision, DepthTextureMode, TextureCompareMode};
pub use filter::{sample_linear, sample_nearest, MagFilter, MinFilter};
pub use format::BaseFormat;
pub use image::Image;
pub use lod::Derivatives;
pub use mipmap::{box_2x2, downsample, MipmapGeneration, PyramidStorage};
pub use object::{
    AreaFilter, Dimensions, Sampler, Texture, GL_EWA_PARVO, GL_TEXTURE_AREA_FILTER_PARVO,
    MAX_ANISOTROPY, MAX_LEVELS,
};
pub use packed::PackedType;
pub use pixel::{pack, unpack, PixelFormat, PixelLayout, PixelStore, PixelType};
pub use sampler::{FilterKind, ResolvedSampler};
pub use shadow::ShadowSampler;
pub use volume::{MAX_3D_LEVELS, MAX_3D_TEXTURE_SIZE};
pub use volume_sampler::VolumeSampler;
pub use wrap::{LinearTaps, TexelIndex, Wrap};
