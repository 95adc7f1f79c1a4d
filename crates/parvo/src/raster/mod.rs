//! The rasterizer: homogeneous clipping, triangle setup in fixed point with
//! the top-left fill rule, tile binning, and 8x8-block traversal with the
//! depth test. It knows nothing of textures: each covered block goes to a
//! [`BlockShader`] with its coverage and interpolated varyings.

pub mod clip;
pub mod depth;
pub mod line;
pub mod offset;
pub mod setup;
pub mod traverse;

pub use clip::{
    clip_triangle, clip_triangle_with, inside_view_volume, ClipVertex, UserPlanes, MAX_CLIP_PLANES,
};
pub use depth::{CompareFunc, DepthTest};
pub use offset::{PolygonOffset, MIN_RESOLVABLE_DEPTH};
pub use setup::{
    setup_triangle, Edge, Facing, Plane, SetupTriangle, TriangleBatch, TriangleHeader,
    VaryingSlots, ViewportTransform, WindowVertex,
};
pub use traverse::{
    group, group_mut, groups_of, live_quads, pixel_x, pixel_y, rasterize, Bits, Block, BlockShader,
    ALL_GROUPS, BLOCK, BLOCK_PIXELS, BLOCK_QUADS, GROUP, SCRATCH_LANES,
};

/// The most varyings (interpolated attributes) a vertex can carry: room
/// for a colour, four coordinates per texture unit, [`LIGHTING_VARYINGS`]
/// more and the fog coordinate (the pipeline checks its layouts against
/// it at compile time).
pub const MAX_VARYINGS: usize = 4 + 4 * crate::MAX_TEXTURE_UNITS + LIGHTING_VARYINGS + 1;

/// The varyings the pipeline's lighting may add after the texture
/// coordinates: its widest layout (per pixel with a bump unit: the normal,
/// the eye position, the normal's length, the tangent and its handedness;
/// per vertex, a secondary colour and the back face's two colours take
/// 10; `pipeline::lighting` checks both at compile time). A draw without
/// lighting does not use them.
pub const LIGHTING_VARYINGS: usize = 11;

/// A vertex's varyings: colour, texture coordinates, and so on; the
/// pipeline decides which slot holds what.
pub type Varyings = [f32; MAX_VARYINGS];

/// Sub-pixel precision of the fixed-point vertex positions, in bits.
pub const SUBPIXEL_BITS: u32 = 8;
