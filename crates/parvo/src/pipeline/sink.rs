//! Primitives handed to the caller instead of rasterized: the hook behind
//! GL's selection and feedback modes (GL 1.5 §5.2, §5.3).
//!
//! [`draw_to_sink`] runs a draw through the vertex stage, assembly,
//! clipping, facing, culling and the polygon modes exactly as the points
//! and lines path does (`pipeline/lines.rs`), and gives each primitive
//! that would reach rasterization to a [`PrimitiveSink`] in submission
//! order: points, segments (with whether the stipple counter was reset
//! before it) and filled polygons (whole, after clipping). Nothing is
//! written to the framebuffer. Normal draws never come here.

use super::state::DrawState;
use super::{Primitive, VertexInput};
use crate::framebuffer::Framebuffer;

/// A vertex of a primitive given to a [`PrimitiveSink`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SinkVertex {
    /// Window x, y, z (z in the depth range) and the clip w.
    pub window: [f32; 4],
    /// The vertex's colour after lighting, flat shading and the choice of
    /// face (the primary colour).
    pub color: [f32; 4],
    /// Texture unit 0's coordinates (s, t, r, q) after texgen and the
    /// texture matrix, whether or not the unit's texturing is on.
    pub texcoord: [f32; 4],
}

/// What receives the primitives of [`draw_to_sink`].
pub trait PrimitiveSink {
    /// A point that survived clipping.
    fn point(&mut self, v: &SinkVertex);
    /// A segment after clipping; `reset` when the line stipple counter was
    /// reset before it (the first segment of a GL_LINES pair, of a strip or
    /// loop, or of a polygon's outline).
    fn line(&mut self, a: &SinkVertex, b: &SinkVertex, reset: bool);
    /// A filled polygon after clipping, facing and culling, its vertices
    /// in order.
    fn polygon(&mut self, vertices: &[SinkVertex]);
}

/// Runs a draw of `vertices` (through `indices` when given; with the edge
/// flags `edge_flags`, as [`super::draw_flagged`]) as `mode` under `state`,
/// giving its primitives to `sink` instead of rasterizing them. `fb` lends
/// its reusable buffers and is not drawn into; the scissor box does not
/// apply (it is a per-fragment test).
pub fn draw_to_sink(
    fb: &mut Framebuffer,
    state: &DrawState,
    mode: Primitive,
    vertices: &[VertexInput],
    indices: Option<&[u32]>,
    edge_flags: Option<&[bool]>,
    sink: &mut dyn PrimitiveSink,
) {
    super::lines::draw_prims_to_sink(fb, state, mode, vertices, indices, edge_flags, sink)
}
