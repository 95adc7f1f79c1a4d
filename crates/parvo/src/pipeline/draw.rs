//! One draw: vertex stage → primitive assembly → clipping → setup →
//! rasterization with the fragment stage.
//!
//! The geometry runs in parallel: the vertex stage over chunks of
//! vertices, assembly, clipping, setup and binning over chunks of
//! triangles, each chunk into its own [`TriangleBatch`]. The rasterizer
//! walks the batches in order, so every tile sees its triangles in
//! submission order and the image is the same for any thread count. The
//! buffers live in a [`DrawScratch`] the framebuffer keeps, so that a draw
//! in steady state allocates nothing.

use super::fragment::FragmentStage;
use super::lighting::{is_front, ColorSlots};
use super::primitive::Primitive;
use super::state::{CullFace, DrawState, ShadeModel};
use super::vertex::{VertexInput, VertexStage};
use crate::cpu::Isa;
use crate::framebuffer::Framebuffer;
use crate::raster::{
    clip_triangle_with, inside_view_volume, rasterize, ClipVertex, DepthTest, Facing,
    TriangleBatch, VaryingSlots, Varyings, ViewportTransform, MAX_VARYINGS,
};
use crate::MAX_TEXTURE_UNITS;
use rayon::prelude::*;

/// The fewest vertices or triangles worth a parallel chunk of their own.
const MIN_CHUNK: usize = 1024;

/// The fewest triangles a draw sets up before rasterizing them (about 6 MB
/// of set-up triangles with a colour and one unit's coordinates, so that
/// the tiles find them in cache).
const SEGMENT: usize = 1 << 14;

/// A vertex after the vertex stage, with its window position when it is
/// inside the view volume.
#[derive(Debug, Clone, Copy)]
struct Transformed {
    /// Clip coordinates (its varyings are in [`DrawScratch::varyings`]).
    clip: [f32; 4],
    /// Window (x, y, z, 1/w); meaningful only when `inside`.
    window: [f32; 4],
    /// Whether the vertex is inside the view volume (see
    /// [`inside_view_volume`]): a triangle of three such vertices needs no
    /// clipping and can use the window positions as they are.
    inside: bool,
}

/// The `c`th chunk of the vertex stage: (c, (its transformed vertices,
/// their varyings)).
type VertexChunk<'a> = (usize, (&'a mut [Transformed], &'a mut [f32]));

/// Where a draw's vertices come from when they are not a slice already:
/// the vertex stage asks for them a few dozen at a time, so that each run
/// is built and transformed while it is in cache. (The GL layer's client
/// arrays are one: expanded into a whole array of [`VertexInput`] first,
/// 200-odd bytes a vertex, a large mesh would go through memory twice.)
pub trait VertexSource: Sync {
    /// How many vertices there are.
    fn len(&self) -> usize;

    /// Whether there are none.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Vertices `first..first + out.len()` into `out` (never past
    /// [`VertexSource::len`]).
    fn fetch(&self, first: usize, out: &mut [VertexInput]);
}

/// A draw's vertices: a slice, or a [`VertexSource`].
#[derive(Clone, Copy)]
enum Vertices<'a> {
    Slice(&'a [VertexInput]),
    Source(&'a dyn VertexSource),
}

impl Vertices<'_> {
    fn len(&self) -> usize {
        match self {
            Vertices::Slice(v) => v.len(),
            Vertices::Source(s) => s.len(),
        }
    }
}

/// Vertices a [`VertexSource`] hands the vertex stage at a time (64 of
/// about 200 bytes: they stay in the first-level cache).
const SOURCE_RUN: usize = 64;

const UNTRANSFORMED: Transformed = Transformed {
    clip: [0.0; 4],
    window: [0.0; 4],
    inside: false,
};

/// The buffers of a draw, kept from one draw to the next (a framebuffer
/// owns one): transformed vertices, and one batch of set-up, binned
/// triangles per chunk of triangles with its clipper polygon.
#[derive(Default)]
pub struct DrawScratch {
    vertices: Vec<Transformed>,
    /// The transformed vertices' varyings, as many per vertex as the
    /// draw's layout has (packed: a vertex is read by several triangles,
    /// and the slots a draw does not use would only take cache).
    varyings: Vec<f32>,
    chunks: Vec<Chunk>,
    /// The chunks' batches, in order, as the rasterizer takes them.
    batches: Vec<TriangleBatch>,
    /// The buffers of draws with points, lines or polygon modes.
    pub(super) lines: super::lines::LineScratch,
}

/// The reusable per-chunk buffers besides the batch.
#[derive(Default)]
struct Chunk {
    /// The clipped polygon.
    polygon: Vec<ClipVertex>,
    /// The user clip planes' spare polygon.
    spare: Vec<ClipVertex>,
    /// Its window positions.
    window: Vec<[f32; 4]>,
}

impl Clone for DrawScratch {
    /// A fresh, empty scratch: the buffers hold nothing worth copying.
    fn clone(&self) -> DrawScratch {
        DrawScratch::default()
    }
}

impl std::fmt::Debug for DrawScratch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DrawScratch")
            .field("vertices", &self.vertices.capacity())
            .field("batches", &self.batches.len())
            .finish_non_exhaustive()
    }
}

/// Draws `vertices` as primitives of `mode` into `fb` with `state`.
///
/// Incomplete primitives (trailing vertices) are ignored as GL ignores them;
/// vertices with non-finite coordinates drop their triangles.
pub fn draw(fb: &mut Framebuffer, state: &DrawState, mode: Primitive, vertices: &[VertexInput]) {
    draw_impl(fb, state, mode, Vertices::Slice(vertices), None)
}

/// [`draw`] with the vertices from `source`, fetched as the vertex stage
/// needs them. Points, lines and the polygon modes (see
/// [`draws_triangles`]) take the vertices as one array, with every edge
/// flag set.
pub fn draw_from(
    fb: &mut Framebuffer,
    state: &DrawState,
    mode: Primitive,
    source: &dyn VertexSource,
) {
    draw_impl(fb, state, mode, Vertices::Source(source), None)
}

/// [`draw_indexed`] with the vertices from `source`, as [`draw_from`].
pub fn draw_indexed_from(
    fb: &mut Framebuffer,
    state: &DrawState,
    mode: Primitive,
    source: &dyn VertexSource,
    indices: &[u32],
) {
    draw_impl(fb, state, mode, Vertices::Source(source), Some(indices))
}

/// Whether a draw of `mode` with `state` goes through the triangle path,
/// where a [`VertexSource`] is read run by run (else its vertices are
/// gathered into one array first, and edge flags matter).
pub fn draws_triangles(state: &DrawState, mode: Primitive) -> bool {
    !super::lines::takes(state, mode)
}

/// Draws the vertices `indices` names, in that order, as primitives of
/// `mode` (glDrawElements): each vertex of `vertices` runs through the
/// vertex stage once, however many indices name it. A triangle with an
/// index past the end of `vertices` is dropped.
pub fn draw_indexed(
    fb: &mut Framebuffer,
    state: &DrawState,
    mode: Primitive,
    vertices: &[VertexInput],
    indices: &[u32],
) {
    draw_impl(fb, state, mode, Vertices::Slice(vertices), Some(indices))
}

/// The draw's viewport transform and the window rectangle it may write
/// (x0, y0, x1, y1; the framebuffer cut by the scissor box when
/// GL_SCISSOR_TEST is on), or `None` when that rectangle is empty.
pub(super) fn window(fb: &Framebuffer, state: &DrawState) -> Option<(ViewportTransform, [i32; 4])> {
    let viewport = viewport_transform(state);
    let mut bounds = [0, 0, fb.width() as i32, fb.height() as i32];
    if let Some([sx, sy, sw, sh]) = state.scissor {
        bounds = [
            bounds[0].max(sx),
            bounds[1].max(sy),
            bounds[2].min(sx.saturating_add(sw.max(0))),
            bounds[3].min(sy.saturating_add(sh.max(0))),
        ];
        if bounds[0] >= bounds[2] || bounds[1] >= bounds[3] {
            return None;
        }
    }
    Some((viewport, bounds))
}

/// The draw's viewport transform (glViewport, glDepthRange).
pub(super) fn viewport_transform(state: &DrawState) -> ViewportTransform {
    let vp = &state.viewport;
    ViewportTransform {
        x: vp.x as f32,
        y: vp.y as f32,
        width: vp.width as f32,
        height: vp.height as f32,
        near: vp.near,
        far: vp.far,
    }
}

/// The chunk length that splits `n` items into a few chunks per thread,
/// no shorter than [`MIN_CHUNK`]. The image does not depend on it.
fn chunk_len(n: usize) -> usize {
    n.div_ceil(4 * rayon::current_num_threads()).max(MIN_CHUNK)
}

fn draw_impl(
    fb: &mut Framebuffer,
    state: &DrawState,
    mode: Primitive,
    vertices: Vertices<'_>,
    indices: Option<&[u32]>,
) {
    if super::lines::takes(state, mode) {
        let all;
        let vertices = match vertices {
            Vertices::Slice(v) => v,
            Vertices::Source(source) => {
                let mut v = vec![VertexInput::default(); source.len()];
                source.fetch(0, &mut v);
                all = v;
                &all[..]
            }
        };
        return super::lines::draw_prims(fb, state, mode, vertices, indices, None);
    }
    let vertex_stage = VertexStage::new(state);
    let layout = *vertex_stage.layout();
    let nvary = layout.len();
    let user = super::clip_planes::user_planes(state);
    // The varyings each vertex keeps: those interpolated, then the back
    // colours of two-sided lighting.
    let stride = layout.stored_len();
    let Some((viewport, bounds)) = super::draw::window(fb, state) else {
        return;
    };
    let ntri = mode.triangle_count(indices.map_or(vertices.len(), <[u32]>::len));
    if ntri == 0 {
        return;
    }

    let mut scratch = fb.take_scratch();

    // The vertex stage, in parallel chunks.
    let out = &mut scratch.vertices;
    out.resize(vertices.len(), UNTRANSFORMED);
    let out_varyings = &mut scratch.varyings;
    out_varyings.resize(vertices.len() * stride, 0.0);
    let vchunk = chunk_len(vertices.len());
    // Each chunk also says, per unit, whether a vertex has q ≠ 1 (then the
    // fragment stage divides by the interpolated q; else s/q is s, exactly).
    // Vertex `first + i` of `inputs` into `out[i]`, its varyings into
    // `vary`'s i-th run of `stride`.
    let run = |first: usize,
               inputs: &[VertexInput],
               out: &mut [Transformed],
               vary: &mut [f32],
               projective: &mut [bool; MAX_TEXTURE_UNITS]| {
        let vertices = out
            .iter_mut()
            .zip(vary.chunks_exact_mut(stride))
            .zip(inputs);
        for (i, ((o, vary), v)) in vertices.enumerate() {
            vertex_stage.run_into(first + i, v, &mut o.clip, vary);
            for (u, p) in projective.iter_mut().enumerate() {
                if let Some(k) = layout.texcoord(u) {
                    *p |= vary[k + 3] != 1.0;
                }
            }
            let inside = inside_view_volume(&o.clip) && user.inside(&o.clip);
            o.inside = inside;
            if inside {
                o.window = viewport.position(&o.clip);
            }
        }
    };
    let run_vertices = |(c, (out, vary)): VertexChunk| {
        let mut projective = [false; MAX_TEXTURE_UNITS];
        let first = c * vchunk;
        match vertices {
            Vertices::Slice(v) => run(first, &v[first..], out, vary, &mut projective),
            Vertices::Source(source) => {
                let mut inputs = [VertexInput::default(); SOURCE_RUN];
                let runs = out
                    .chunks_mut(SOURCE_RUN)
                    .zip(vary.chunks_mut(SOURCE_RUN * stride));
                for (r, (out, vary)) in runs.enumerate() {
                    let at = first + r * SOURCE_RUN;
                    let inputs = &mut inputs[..out.len()];
                    source.fetch(at, inputs);
                    run(at, inputs, out, vary, &mut projective);
                }
            }
        }
        projective
    };
    let projective = if vertices.len() <= vchunk {
        run_vertices((0, (out, out_varyings)))
    } else {
        out.par_chunks_mut(vchunk)
            .zip(out_varyings.par_chunks_mut(vchunk * stride))
            .enumerate()
            .map(run_vertices)
            .reduce(
                || [false; MAX_TEXTURE_UNITS],
                |a, b| std::array::from_fn(|u| a[u] | b[u]),
            )
    };

    let depth = state.depth_test.map(|func| DepthTest {
        func,
        write: state.depth_write,
    });
    // The alpha and stencil tests come before the depth test (GL 1.5
    // §4.1): with either on, depth must wait for them (the stencil
    // operations need its result).
    let (early, late) = if state.alpha_test.is_some() || state.stencil.is_some() {
        (None, depth)
    } else {
        (depth, None)
    };
    let stage = FragmentStage::new(state, &layout, late, projective);
    let tiles_x = fb.tiles_x();
    let geometry = Geometry {
        state,
        mode,
        vertices: &scratch.vertices,
        varyings: &scratch.varyings,
        indices,
        nvary,
        stride,
        colors: ColorSlots::new(&layout),
        viewport,
        bounds,
        tiles_x,
        tiles_y: fb.tiles().len() as u32 / tiles_x,
        user,
        slots: VaryingSlots::without(stage.unread_varyings()),
    };
    let isa = if state.isa.is_supported() {
        state.isa
    } else {
        Isa::Baseline
    };

    // Segment by segment, so that a segment's triangles are still in cache
    // when the tiles read them: assembly, clipping, setup and binning in
    // parallel chunks, each into its own batch; then the segment's
    // rasterization.
    let segment = segment_len();
    for first in (0..ntri).step_by(segment) {
        let end = (first + segment).min(ntri);
        let tchunk = chunk_len(end - first);
        let nchunks = (end - first).div_ceil(tchunk);
        if scratch.batches.len() < nchunks {
            scratch.batches.resize_with(nchunks, TriangleBatch::default);
            scratch.chunks.resize_with(nchunks, Chunk::default);
        }
        let job = |(c, (batch, chunk)): (usize, (&mut TriangleBatch, &mut Chunk))| {
            let start = first + c * tchunk;
            geometry.chunk(isa, start..(start + tchunk).min(end), batch, chunk);
        };
        let batches = &mut scratch.batches[..nchunks];
        let chunks = &mut scratch.chunks[..nchunks];
        if nchunks == 1 {
            batches.iter_mut().zip(chunks).enumerate().for_each(job);
        } else {
            batches
                .par_iter_mut()
                .zip(chunks.par_iter_mut())
                .enumerate()
                .for_each(job);
        }
        rasterize(fb, batches, bounds, early, &stage, isa);
    }
    fb.put_scratch(scratch);
}

/// The most triangles set up before they are rasterized: [`SEGMENT`], or
/// more with many threads, so that each has enough tiles to work on. The
/// image does not depend on it.
fn segment_len() -> usize {
    SEGMENT.max(SEGMENT / 2 * rayon::current_num_threads())
}

/// What assembling, clipping and setting up a triangle reads.
struct Geometry<'a> {
    state: &'a DrawState,
    mode: Primitive,
    vertices: &'a [Transformed],
    /// `stride` varyings per vertex.
    varyings: &'a [f32],
    indices: Option<&'a [u32]>,
    /// The varyings interpolated.
    nvary: usize,
    /// The varyings stored per vertex (the interpolated ones, then the
    /// back colours of two-sided lighting).
    stride: usize,
    /// Where the colours are, for flat shading and two-sided lighting.
    colors: ColorSlots,
    viewport: ViewportTransform,
    bounds: [i32; 4],
    /// The framebuffer's tile grid.
    tiles_x: u32,
    tiles_y: u32,
    /// The user clip planes, in clip space.
    user: crate::raster::UserPlanes,
    /// The varyings that get planes: all but those the fragment stage
    /// never reads ([`FragmentStage::unread_varyings`]).
    slots: VaryingSlots,
}

impl Geometry<'_> {
    /// Triangles `range` of the draw into `batch` (emptied first), binned,
    /// in the block loops' instruction set `isa` (one the CPU supports).
    fn chunk(
        &self,
        isa: Isa,
        range: std::ops::Range<usize>,
        batch: &mut TriangleBatch,
        chunk: &mut Chunk,
    ) {
        #[inline(always)]
        fn run(
            g: &Geometry,
            range: std::ops::Range<usize>,
            batch: &mut TriangleBatch,
            chunk: &mut Chunk,
        ) {
            batch.clear();
            batch.polygon_offset = g.state.polygon_offset;
            batch.slots = g.slots;
            for i in range {
                g.triangle(i, batch, chunk);
            }
            batch.bin(g.tiles_x, g.tiles_y);
        }
        #[cfg(target_arch = "x86_64")]
        {
            #[target_feature(enable = "avx2")]
            fn avx2(
                g: &Geometry,
                range: std::ops::Range<usize>,
                batch: &mut TriangleBatch,
                chunk: &mut Chunk,
            ) {
                run(g, range, batch, chunk)
            }
            #[target_feature(enable = "avx512f,avx512bw,avx512vl,avx512dq,avx2")]
            fn avx512(
                g: &Geometry,
                range: std::ops::Range<usize>,
                batch: &mut TriangleBatch,
                chunk: &mut Chunk,
            ) {
                run(g, range, batch, chunk)
            }
            match isa {
                // SAFETY: `draw_impl` only passes an Isa the CPU supports,
                // so the enabled target features are present.
                Isa::Avx512 => unsafe { avx512(self, range, batch, chunk) },
                // SAFETY: as above.
                Isa::Avx2 => unsafe { avx2(self, range, batch, chunk) },
                Isa::Baseline => run(self, range, batch, chunk),
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            let _ = isa;
            run(self, range, batch, chunk)
        }
    }

    /// The transformed vertex at position `k` of the draw's sequence, and
    /// its varyings.
    #[inline]
    fn vertex(&self, k: usize) -> Option<(&Transformed, &[f32])> {
        let i = match self.indices {
            None => k,
            Some(ix) => ix[k] as usize,
        };
        let v = self.vertices.get(i)?;
        Some((v, &self.varyings[i * self.stride..(i + 1) * self.stride]))
    }

    /// Assembles triangle `i` of the draw, clips it, and sets up what is
    /// left into `batch`.
    #[inline(always)]
    fn triangle(&self, i: usize, batch: &mut TriangleBatch, chunk: &mut Chunk) {
        let prim = self.mode.triangle(i);
        let (Some((a, va)), Some((b, vb)), Some((c, vc))) = (
            self.vertex(prim.v[0]),
            self.vertex(prim.v[1]),
            self.vertex(prim.v[2]),
        ) else {
            return;
        };
        let (nvary, stride) = (self.nvary, self.stride);
        // Flat shading: the provoking vertex's colours at all three.
        let flat = match self.state.shade_model {
            ShadeModel::Flat => match self.vertex(prim.provoking) {
                Some((_, p)) => Some(p),
                None => return,
            },
            ShadeModel::Smooth => None,
        };
        let copy = |v: &[f32]| {
            let mut out: Varyings = [0.0; MAX_VARYINGS];
            out[..stride].copy_from_slice(v);
            if let Some(p) = flat {
                self.colors.flat(&mut out, p);
            }
            out
        };
        let perspective = self.state.perspective_correct;
        if a.inside && b.inside && c.inside {
            // Inside the view volume: clipping would return the triangle
            // as it is.
            let window = [a.window, b.window, c.window];
            let Some(facing) = self.facing(&window) else {
                return;
            };
            // Two-sided lighting: a back-facing triangle takes its back
            // colours.
            let back = self.colors.takes_back(facing, self.state.front_face);
            if flat.is_none() && !back {
                batch.push_parts(
                    window,
                    [va, vb, vc],
                    nvary,
                    perspective,
                    self.bounds,
                    Some(facing),
                );
            } else {
                let (mut v0, mut v1, mut v2) = (copy(va), copy(vb), copy(vc));
                if back {
                    for v in [&mut v0, &mut v1, &mut v2] {
                        self.colors.use_back(v);
                    }
                }
                batch.push_parts(
                    window,
                    [&v0, &v1, &v2],
                    nvary,
                    perspective,
                    self.bounds,
                    Some(facing),
                );
            }
            return;
        }
        let tri = [
            ClipVertex {
                position: a.clip,
                varyings: copy(va),
            },
            ClipVertex {
                position: b.clip,
                varyings: copy(vb),
            },
            ClipVertex {
                position: c.clip,
                varyings: copy(vc),
            },
        ];
        let polygon = &mut chunk.polygon;
        clip_triangle_with(&tri, &self.user, stride, polygon, &mut chunk.spare);
        if polygon.len() < 3 {
            return;
        }
        let window = &mut chunk.window;
        window.clear();
        window.extend(polygon.iter().map(|v| self.viewport.position(&v.position)));
        let Some(facing) = self.facing(window) else {
            return;
        };
        if self.colors.takes_back(facing, self.state.front_face) {
            for v in polygon.iter_mut() {
                self.colors.use_back(&mut v.varyings);
            }
        }
        for k in 1..window.len() - 1 {
            batch.push_parts(
                [window[0], window[k], window[k + 1]],
                [
                    &polygon[0].varyings,
                    &polygon[k].varyings,
                    &polygon[k + 1].varyings,
                ],
                nvary,
                perspective,
                self.bounds,
                Some(facing),
            );
        }
    }

    /// GL 1.5 §2.14.1: facing is a property of the whole (clipped)
    /// polygon, from its signed area in window coordinates; the fan's thin
    /// slivers must not decide it on their own. `None` for a polygon of
    /// zero area or one face culling removes.
    #[inline]
    fn facing(&self, window: &[[f32; 4]]) -> Option<Facing> {
        let facing = polygon_facing(window)?;
        (!culled(self.state, facing)).then_some(facing)
    }
}

/// The winding of a window-space polygon (positions x, y, z, 1/w) from its
/// signed area (GL 1.5 equation 2.6), or `None` for zero area.
pub(super) fn polygon_facing(window: &[[f32; 4]]) -> Option<Facing> {
    let n = window.len();
    let mut area = 0.0f64;
    for i in 0..n {
        let (a, b) = (&window[i], &window[(i + 1) % n]);
        area += a[0] as f64 * b[1] as f64 - b[0] as f64 * a[1] as f64;
    }
    if area > 0.0 {
        Some(Facing::Ccw)
    } else if area < 0.0 {
        Some(Facing::Cw)
    } else {
        None
    }
}

/// Whether face culling removes a triangle of this winding.
pub(super) fn culled(state: &DrawState, facing: Facing) -> bool {
    let Some(cull) = state.cull else {
        return false;
    };
    let front = is_front(facing, state.front_face);
    match cull {
        CullFace::Front => front,
        CullFace::Back => !front,
        CullFace::FrontAndBack => true,
    }
}
