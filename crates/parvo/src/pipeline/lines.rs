//! Draws with points, line segments, polygon modes or the polygon stipple:
//! GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP (GL 1.5 §2.6.1, §3.3,
//! §3.4), glPolygonMode with edge flags (§2.6.2, §3.5.4) and
//! glPolygonStipple (§3.5.5).
//!
//! The vertex stage is the triangles' ([`VertexStage`]). Assembly, clipping
//! and set-up run in submission order into a pair of batches, a
//! [`TriangleBatch`] for filled polygons and a [`LineBatch`] for points and
//! segments whose records remember how many triangles came before them;
//! [`rasterize_mixed`] walks both per tile in that order. A point or a
//! segment hands the fragment stage whole 8x8 blocks as a triangle does:
//! the covered pixels in the mask, and the varyings evaluated from planes
//! over the screen. A segment's attribute planes vary along it and are
//! constant across it: along the minor axis for aliased segments (the
//! replicated fragments of a wide line share their data, §3.4.2), across
//! the segment's direction for smooth ones (the spec's t of §3.4.1); so
//! the 2x2 quads' differences give the fragment stage the along-line rate
//! for the level of detail. Points have constant planes. Smooth points and
//! segments put their coverage in the block for the fragment stage to
//! multiply into alpha after texturing (§3.12).

use super::draw::{culled, polygon_facing};
use super::fragment::FragmentStage;
use super::lighting::ColorSlots;
use super::primitive::Primitive;
use super::sink::{PrimitiveSink, SinkVertex};
use super::state::{DrawState, ShadeModel};
use super::vertex::{slot, VertexInput, VertexStage};
use crate::cpu::Isa;
use crate::framebuffer::{Framebuffer, Tile};
use crate::raster::line::{
    clip_segment_with, point_square, rasterize_mixed, AliasedLine, Disc, LineBatch, LineStipple,
    Shape, SmoothLine,
};
use crate::raster::{
    inside_view_volume, Block, BlockShader, ClipVertex, DepthTest, Facing, Plane, TriangleBatch,
    Varyings, ViewportTransform, MAX_VARYINGS,
};
use crate::MAX_TEXTURE_UNITS;
use glam::Vec4;
use std::cell::RefCell;

/// The largest aliased point size and line width (GL_ALIASED_POINT_SIZE_RANGE
/// and GL_ALIASED_LINE_WIDTH_RANGE are [1, this]); wider requests are
/// clamped to it.
pub const MAX_ALIASED_SIZE: f32 = 255.0;

/// The smooth point sizes and line widths (GL_SMOOTH_POINT_SIZE_RANGE,
/// GL_SMOOTH_LINE_WIDTH_RANGE): [this, [`MAX_ALIASED_SIZE`]], in steps of
/// [`SMOOTH_GRANULARITY`].
pub const MIN_SMOOTH_SIZE: f32 = 0.125;

/// The step between supported smooth sizes and widths
/// (GL_SMOOTH_POINT_SIZE_GRANULARITY, GL_SMOOTH_LINE_WIDTH_GRANULARITY): a
/// requested size is rounded to the nearest multiple.
pub const SMOOTH_GRANULARITY: f32 = 0.125;

/// How a polygon face is rasterized (glPolygonMode).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum PolygonMode {
    /// GL_POINT: the vertices that start boundary edges, as points.
    Point,
    /// GL_LINE: the boundary edges, as line segments.
    Line,
    /// GL_FILL (the default).
    #[default]
    Fill,
}

/// GL 1.4 point parameters (glPointParameter, GL 1.5 §3.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointParams {
    /// GL_POINT_SIZE_MIN (initially 0).
    pub size_min: f32,
    /// GL_POINT_SIZE_MAX (initially [`MAX_ALIASED_SIZE`]).
    pub size_max: f32,
    /// GL_POINT_FADE_THRESHOLD_SIZE (initially 1).
    pub fade_threshold: f32,
    /// GL_POINT_DISTANCE_ATTENUATION (a, b, c), initially (1, 0, 0).
    pub attenuation: [f32; 3],
}

impl Default for PointParams {
    fn default() -> Self {
        PointParams {
            size_min: 0.0,
            size_max: MAX_ALIASED_SIZE,
            fade_threshold: 1.0,
            attenuation: [1.0, 0.0, 0.0],
        }
    }
}

/// The rasterization state of points, lines and polygons that triangles
/// alone do not read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RasterState {
    /// glPointSize (> 0).
    pub point_size: f32,
    /// GL_POINT_SMOOTH.
    pub point_smooth: bool,
    /// glPointParameter.
    pub point: PointParams,
    /// glLineWidth (> 0).
    pub line_width: f32,
    /// GL_LINE_SMOOTH.
    pub line_smooth: bool,
    /// glLineStipple when GL_LINE_STIPPLE is on.
    pub line_stipple: Option<LineStipple>,
    /// glPolygonMode of front faces, then of back faces.
    pub polygon_mode: [PolygonMode; 2],
    /// The polygon stipple when GL_POLYGON_STIPPLE is on: row y (window y
    /// mod 32) has bit x set when window column x mod 32 is drawn.
    pub polygon_stipple: Option<[u32; 32]>,
}

impl Default for RasterState {
    fn default() -> Self {
        RasterState {
            point_size: 1.0,
            point_smooth: false,
            point: PointParams::default(),
            line_width: 1.0,
            line_smooth: false,
            line_stipple: None,
            polygon_mode: [PolygonMode::Fill; 2],
            polygon_stipple: None,
        }
    }
}

impl Primitive {
    /// Whether the mode draws points.
    pub fn is_points(self) -> bool {
        self == Primitive::Points
    }

    /// Whether the mode draws line segments.
    pub fn is_lines(self) -> bool {
        matches!(
            self,
            Primitive::Lines | Primitive::LineStrip | Primitive::LineLoop
        )
    }
}

/// Whether a draw of `mode` takes this path rather than the triangles'
/// alone: points, lines, a polygon mode other than fill, or the polygon
/// stipple.
pub(super) fn takes(state: &DrawState, mode: Primitive) -> bool {
    let r = &state.raster;
    mode.is_points()
        || mode.is_lines()
        || r.polygon_mode != [PolygonMode::Fill; 2]
        || r.polygon_stipple.is_some()
}

/// [`super::draw()`] with each vertex's edge flag (glEdgeFlag, GL 1.5
/// §2.6.2): in polygon modes GL_POINT and GL_LINE of GL_TRIANGLES,
/// GL_QUADS and GL_POLYGON, only the vertices (edges) whose flag is set are
/// drawn. A vertex without a flag (`edge_flags` shorter than `vertices`)
/// has its flag set.
pub fn draw_flagged(
    fb: &mut Framebuffer,
    state: &DrawState,
    mode: Primitive,
    vertices: &[VertexInput],
    edge_flags: &[bool],
) {
    if takes(state, mode) {
        draw_prims(fb, state, mode, vertices, None, Some(edge_flags));
    } else {
        super::draw(fb, state, mode, vertices);
    }
}

/// [`super::draw_indexed()`] with each vertex's edge flag (indexed like
/// `vertices`), as [`draw_flagged`].
pub fn draw_indexed_flagged(
    fb: &mut Framebuffer,
    state: &DrawState,
    mode: Primitive,
    vertices: &[VertexInput],
    indices: &[u32],
    edge_flags: &[bool],
) {
    if takes(state, mode) {
        draw_prims(fb, state, mode, vertices, Some(indices), Some(edge_flags));
    } else {
        super::draw_indexed(fb, state, mode, vertices, indices);
    }
}

/// The buffers of this path, kept in the framebuffer's draw scratch.
#[derive(Default)]
pub struct LineScratch {
    clip: Vec<[f32; 4]>,
    varyings: Vec<f32>,
    tris: TriangleBatch,
    lines: LineBatch,
    polygon: Vec<PolyVertex>,
    next: Vec<PolyVertex>,
    window: Vec<[f32; 4]>,
}

/// A polygon vertex while it is clipped: the vertex, the flag of the edge
/// it starts, and the draw's vertex it is (`None` for one clipping made).
#[derive(Clone, Copy)]
struct PolyVertex {
    v: ClipVertex,
    flag: bool,
    source: Option<usize>,
}

/// Records set up before they are rasterized (then the batches are
/// emptied and the draw goes on).
const FLUSH: usize = 1 << 14;

/// Everything the assembly and set-up of one draw reads.
struct Prims<'a, 's> {
    state: &'a DrawState,
    /// Where the primitives go instead of rasterization (selection and
    /// feedback), with unit 0's coordinates' varyings.
    sink: Option<(&'a RefCell<&'s mut dyn PrimitiveSink>, Option<usize>)>,
    vertices: &'a [VertexInput],
    indices: Option<&'a [u32]>,
    edge_flags: Option<&'a [bool]>,
    /// The interpolated varyings.
    nvary: usize,
    /// The varyings stored per vertex: the interpolated ones, then those
    /// two-sided lighting chooses from (the back colours).
    stride: usize,
    /// Where the lit colours are, for flat shading and two-sided lighting.
    colors: ColorSlots,
    viewport: ViewportTransform,
    bounds: [i32; 4],
    perspective: bool,
    flat: bool,
    /// The user clip planes, in clip space.
    user: crate::raster::UserPlanes,
}

impl Prims<'_, '_> {
    /// The sink's vertex at window position `p` with varyings `v`.
    fn sink_vertex(&self, p: &[f32; 4], v: &[f32], tex: Option<usize>) -> SinkVertex {
        let four = |at: usize| [v[at], v[at + 1], v[at + 2], v[at + 3]];
        SinkVertex {
            window: [p[0], p[1], p[2], 1.0 / p[3]],
            color: four(slot::COLOR),
            texcoord: tex.map_or([0.0, 0.0, 0.0, 1.0], four),
        }
    }

    /// The draw's vertex at position `k` of its sequence.
    fn index(&self, k: usize) -> Option<usize> {
        let i = match self.indices {
            None => k,
            Some(ix) => *ix.get(k)? as usize,
        };
        (i < self.vertices.len()).then_some(i)
    }

    fn edge_flag(&self, i: usize) -> bool {
        self.edge_flags
            .and_then(|f| f.get(i).copied())
            .unwrap_or(true)
    }

    /// Vertex `i` after the vertex stage, with the colour of `colour_of`
    /// (flat shading) when given.
    fn clip_vertex(&self, sc: &LineScratch, i: usize, colour_of: Option<usize>) -> ClipVertex {
        let n = self.stride;
        let mut varyings: Varyings = [0.0; MAX_VARYINGS];
        varyings[..n].copy_from_slice(&sc.varyings[i * n..(i + 1) * n]);
        if let Some(p) = colour_of {
            self.colors
                .flat(&mut varyings, &sc.varyings[p * n..(p + 1) * n]);
        }
        ClipVertex {
            position: sc.clip[i],
            varyings,
        }
    }

    /// The eye-space distance of clip position `clip` (GL 1.5 §3.3: from
    /// the eye at (0, 0, 0, 1)), through the inverse projection.
    fn eye_distance(&self, clip: &[f32; 4]) -> f32 {
        let inv = self.state.transforms.projection.inverse();
        let e: Vec4 = inv * Vec4::from_array(*clip);
        (e.truncate() / e.w).length()
    }

    /// The eye-space distance of the draw's vertex `i`.
    fn vertex_eye_distance(&self, i: usize) -> f32 {
        let e = self.state.transforms.modelview * Vec4::from_array(self.vertices[i].position);
        (e.truncate() / e.w).length()
    }

    /// The planes of a segment from window positions `pa` to `pb` with
    /// varyings `va`, `vb`, whose parameter t grows by `grad` per pixel:
    /// depth, 1/w and the varyings (over w when perspective-correct), the
    /// first `2 + nvary` of the array.
    fn segment_planes(
        &self,
        pa: &[f32; 4],
        va: &[f32],
        pb: &[f32; 4],
        vb: &[f32],
        grad: [f64; 2],
    ) -> [Plane; 2 + MAX_VARYINGS] {
        let plane = |fa: f64, fb: f64| Plane {
            f0: fa,
            dx: (fb - fa) * grad[0],
            dy: (fb - fa) * grad[1],
        };
        let (wa, wb) = if self.perspective {
            (pa[3] as f64, pb[3] as f64)
        } else {
            (1.0, 1.0)
        };
        let mut out = [Plane::default(); 2 + MAX_VARYINGS];
        out[0] = plane(pa[2] as f64, pb[2] as f64);
        out[1] = plane(wa, wb);
        for k in 0..self.nvary {
            out[2 + k] = plane(va[k] as f64 * wa, vb[k] as f64 * wb);
        }
        out
    }

    /// Sets up the segment between window positions `pa` and `pb` (already
    /// clipped), its stipple counter at `*counter` (advanced by the
    /// segment's fragments).
    fn push_segment(
        &self,
        sc: &mut LineScratch,
        (pa, va): (&[f32; 4], &[f32]),
        (pb, vb): (&[f32; 4], &[f32]),
        counter: &mut u64,
    ) {
        if let Some((sink, tex)) = self.sink {
            let (a, b) = (self.sink_vertex(pa, va, tex), self.sink_vertex(pb, vb, tex));
            sink.borrow_mut().line(&a, &b, *counter == 0);
            *counter = 1;
            return;
        }
        let r = &self.state.raster;
        let (a, b) = ([pa[0], pa[1]], [pb[0], pb[1]]);
        let (dx, dy) = (pb[0] as f64 - pa[0] as f64, pb[1] as f64 - pa[1] as f64);
        let tri_before = sc.tris.len() as u32;
        let origin = [pa[0] as f64, pa[1] as f64];
        if r.line_smooth {
            let width = smooth_size(r.line_width);
            let count = AliasedLine::new(a, b, 1, None, 0).map_or(0, |l| l.count());
            let stipple = r.line_stipple.map(|s| (s, *counter, count));
            *counter += count;
            let Some(line) = SmoothLine::new(a, b, width, stipple) else {
                return;
            };
            let len2 = dx * dx + dy * dy;
            let planes = self.segment_planes(pa, va, pb, vb, [dx / len2, dy / len2]);
            sc.lines.push(
                Shape::Smooth(line),
                [0; 4],
                self.bounds,
                origin,
                planes[..2 + self.nvary].iter().copied(),
                self.nvary,
                tri_before,
                1.0,
            );
            return;
        }
        let width = aliased_size(r.line_width);
        let Some(line) = AliasedLine::new(a, b, width, r.line_stipple, *counter) else {
            return;
        };
        *counter += line.count();
        let grad = if line.x_major() {
            [1.0 / dx, 0.0]
        } else {
            [0.0, 1.0 / dy]
        };
        if !(grad[0].is_finite() && grad[1].is_finite()) {
            return;
        }
        let planes = self.segment_planes(pa, va, pb, vb, grad);
        sc.lines.push(
            Shape::Aliased(line),
            [0; 4],
            self.bounds,
            origin,
            planes[..2 + self.nvary].iter().copied(),
            self.nvary,
            tri_before,
            1.0,
        );
    }

    /// Clips the segment between the draw's vertices `i` and `j` (flat
    /// shaded with `j`'s colour) and sets it up.
    fn segment(&self, sc: &mut LineScratch, i: usize, j: usize, counter: &mut u64) {
        let colour = self.flat.then_some(j);
        let (a, b) = (
            self.clip_vertex(sc, i, colour),
            self.clip_vertex(sc, j, colour),
        );
        let Some((a, b)) = clip_segment_with(&a, &b, &self.user, self.nvary) else {
            return;
        };
        let (pa, pb) = (
            self.viewport.position(&a.position),
            self.viewport.position(&b.position),
        );
        self.push_segment(sc, (&pa, &a.varyings), (&pb, &b.varyings), counter);
    }

    /// Sets up a point at clip position `v` (dropped outside the view
    /// volume) whose eye distance is `distance()`.
    fn push_point(&self, sc: &mut LineScratch, v: &ClipVertex, distance: impl Fn() -> f32) {
        // GL 1.5 §2.11: a point is kept or dropped whole, by its vertex.
        if !inside_view_volume(&v.position) || !self.user.inside(&v.position) {
            return;
        }
        if let Some((sink, tex)) = self.sink {
            let w = self.viewport.position(&v.position);
            sink.borrow_mut()
                .point(&self.sink_vertex(&w, &v.varyings, tex));
            return;
        }
        let r = &self.state.raster;
        let p = &r.point;
        let mut size = r.point_size;
        let mut fade = 1.0f32;
        if p.attenuation != [1.0, 0.0, 0.0] {
            // GL 1.5 §3.3, equation 3.1, then the fade of equations 3.2–3.3
            // (applied here to single-sampled points, as Mesa's swrast did).
            let d = distance();
            let [a, b, c] = p.attenuation;
            let derived =
                (size * (1.0 / (a + b * d + c * d * d)).sqrt()).clamp(p.size_min, p.size_max);
            if !derived.is_finite() {
                return;
            }
            size = derived;
            if derived < p.fade_threshold {
                size = p.fade_threshold;
                let f = derived / p.fade_threshold;
                fade = f * f;
            }
        }
        if size.is_nan() || size <= 0.0 {
            return;
        }
        let w = self.viewport.position(&v.position);
        let origin = [w[0] as f64, w[1] as f64];
        let constant = |f: f64| Plane {
            f0: f,
            dx: 0.0,
            dy: 0.0,
        };
        let n = self.nvary;
        let planes = [constant(w[2] as f64), constant(1.0)]
            .into_iter()
            .chain(v.varyings[..n].iter().map(|&x| constant(x as f64)));
        let tri_before = sc.tris.len() as u32;
        if r.point_smooth {
            let disc = Disc {
                centre: origin,
                radius: smooth_size(size) as f64 / 2.0,
            };
            sc.lines.push(
                Shape::Disc(disc),
                [0; 4],
                self.bounds,
                origin,
                planes,
                n,
                tri_before,
                fade,
            );
        } else {
            let square = point_square(w[0], w[1], aliased_size(size));
            sc.lines.push(
                Shape::Square,
                square,
                self.bounds,
                origin,
                planes,
                n,
                tri_before,
                fade,
            );
        }
    }

    /// A polygon of the draw's vertices `v` (at most 4, or the whole
    /// GL_POLYGON through `all`), flat shaded with `provoking`: facing and
    /// culling, then filled, outlined or dotted per its face's mode.
    fn polygon(&self, sc: &mut LineScratch, v: &[usize], flags: &[bool], provoking: usize) {
        let colour = self.flat.then_some(provoking);
        let mut poly = std::mem::take(&mut sc.polygon);
        poly.clear();
        let mut inside = true;
        for (k, &i) in v.iter().enumerate() {
            inside &= inside_view_volume(&sc.clip[i]) && self.user.inside(&sc.clip[i]);
            poly.push(PolyVertex {
                v: self.clip_vertex(sc, i, colour),
                flag: flags[k],
                source: Some(i),
            });
        }
        if !inside {
            let mut next = std::mem::take(&mut sc.next);
            clip_polygon(&mut poly, &mut next, &self.user, self.stride);
            sc.next = next;
        }
        if poly.len() >= 3 {
            self.clipped_polygon(sc, &mut poly);
        }
        sc.polygon = poly;
    }

    fn clipped_polygon(&self, sc: &mut LineScratch, poly: &mut [PolyVertex]) {
        let mut window = std::mem::take(&mut sc.window);
        window.clear();
        window.extend(poly.iter().map(|p| self.viewport.position(&p.v.position)));
        // Two-sided lighting: a back-facing polygon takes its back colours,
        // in every polygon mode (GL 1.5 §2.14.1).
        if let Some(facing) = polygon_facing(&window) {
            if self.colors.takes_back(facing, self.state.front_face) {
                for p in poly.iter_mut() {
                    self.colors.use_back(&mut p.v.varyings);
                }
            }
        }
        self.outlined_polygon(sc, poly, &window);
        sc.window = window;
    }

    /// [`Prims::clipped_polygon`] with the window positions `window`.
    fn outlined_polygon(&self, sc: &mut LineScratch, poly: &[PolyVertex], window: &[[f32; 4]]) {
        // Facing from the whole polygon (GL 1.5 §2.14.1); a polygon of zero
        // area faces the front.
        let facing = polygon_facing(window).unwrap_or(match self.state.front_face {
            super::state::FrontFace::Ccw => Facing::Ccw,
            super::state::FrontFace::Cw => Facing::Cw,
        });
        if culled(self.state, facing) {
            return;
        }
        let front = matches!(
            (facing, self.state.front_face),
            (Facing::Ccw, super::state::FrontFace::Ccw) | (Facing::Cw, super::state::FrontFace::Cw)
        );
        let mode = self.state.raster.polygon_mode[if front { 0 } else { 1 }];
        let n = poly.len();
        match mode {
            PolygonMode::Fill if self.sink.is_some() => {
                if let Some((sink, tex)) = self.sink {
                    let mut out = [SinkVertex {
                        window: [0.0; 4],
                        color: [0.0; 4],
                        texcoord: [0.0; 4],
                    }; 16];
                    let mut all = Vec::new();
                    let verts: &[SinkVertex] = if n <= out.len() {
                        for (o, (p, w)) in out.iter_mut().zip(poly.iter().zip(window)) {
                            *o = self.sink_vertex(w, &p.v.varyings, tex);
                        }
                        &out[..n]
                    } else {
                        all.extend(
                            poly.iter()
                                .zip(window)
                                .map(|(p, w)| self.sink_vertex(w, &p.v.varyings, tex)),
                        );
                        &all
                    };
                    sink.borrow_mut().polygon(verts);
                }
            }
            PolygonMode::Fill => {
                for k in 1..n - 1 {
                    sc.tris.push_parts(
                        [window[0], window[k], window[k + 1]],
                        [
                            &poly[0].v.varyings,
                            &poly[k].v.varyings,
                            &poly[k + 1].v.varyings,
                        ],
                        self.nvary,
                        self.perspective,
                        self.bounds,
                        Some(facing),
                    );
                }
            }
            PolygonMode::Line => {
                // The stipple counter restarts with each polygon and runs
                // on along its edges.
                let mut counter = 0;
                for k in 0..n {
                    if poly[k].flag {
                        let m = (k + 1) % n;
                        self.push_segment(
                            sc,
                            (&window[k], &poly[k].v.varyings),
                            (&window[m], &poly[m].v.varyings),
                            &mut counter,
                        );
                    }
                }
            }
            PolygonMode::Point => {
                for p in poly.iter().filter(|p| p.flag) {
                    match p.source {
                        Some(i) => self.push_point(sc, &p.v, || self.vertex_eye_distance(i)),
                        None => self.push_point(sc, &p.v, || self.eye_distance(&p.v.position)),
                    }
                }
            }
        }
    }
}

/// A requested aliased size or width: rounded to the nearest integer, at
/// least 1, at most [`MAX_ALIASED_SIZE`] (GL 1.5 §3.3, §3.4.2).
fn aliased_size(s: f32) -> u32 {
    if s.is_nan() {
        return 1;
    }
    s.round().clamp(1.0, MAX_ALIASED_SIZE) as u32
}

/// A requested smooth size or width: the nearest supported one.
fn smooth_size(s: f32) -> f32 {
    if s.is_nan() {
        return 1.0;
    }
    ((s / SMOOTH_GRANULARITY).round() * SMOOTH_GRANULARITY).clamp(MIN_SMOOTH_SIZE, MAX_ALIASED_SIZE)
}

/// Clips polygon `poly` to the view volume in place (Sutherland–Hodgman,
/// `next` a spare buffer), keeping edge flags as GL 1.5 §2.12 says: an
/// original edge cut short keeps its flag, an edge clipping adds along the
/// volume's boundary is a boundary edge. Non-finite polygons and any with
/// a vertex left at w ≤ 0 become empty.
fn clip_polygon(
    poly: &mut Vec<PolyVertex>,
    next: &mut Vec<PolyVertex>,
    user: &crate::raster::UserPlanes,
    nvary: usize,
) {
    if !poly
        .iter()
        .all(|p| p.v.position.iter().all(|c| c.is_finite()))
    {
        poly.clear();
        return;
    }
    // Planes 0..6 are the view volume's, then the user clip planes.
    let dist = |p: usize, v: &[f32; 4]| -> f32 {
        let [x, y, z, w] = *v;
        match p {
            0 => w + x,
            1 => w - x,
            2 => w + y,
            3 => w - y,
            4 => w + z,
            5 => w - z,
            _ => user.distance(p - 6, v),
        }
    };
    let cut = |p: usize, a: &PolyVertex, b: &PolyVertex| -> ClipVertex {
        // From the inside end, as the triangle clipper does.
        let (da, db) = (dist(p, &a.v.position), dist(p, &b.v.position));
        let t = da / (da - db);
        let mut out = a.v;
        for k in 0..4 {
            out.position[k] = a.v.position[k] + t * (b.v.position[k] - a.v.position[k]);
        }
        for k in 0..nvary.min(MAX_VARYINGS) {
            out.varyings[k] = a.v.varyings[k] + t * (b.v.varyings[k] - a.v.varyings[k]);
        }
        out
    };
    for p in 0..6 + user.planes().len() {
        next.clear();
        let n = poly.len();
        for k in 0..n {
            let (a, b) = (&poly[k], &poly[(k + 1) % n]);
            let (da, db) = (dist(p, &a.v.position), dist(p, &b.v.position));
            if da >= 0.0 {
                next.push(*a);
                if db < 0.0 {
                    next.push(PolyVertex {
                        v: cut(p, a, b),
                        flag: true,
                        source: None,
                    });
                }
            } else if db >= 0.0 {
                next.push(PolyVertex {
                    v: cut(p, b, a),
                    flag: a.flag,
                    source: None,
                });
            }
        }
        std::mem::swap(poly, next);
        if poly.len() < 3 {
            poly.clear();
            return;
        }
    }
    if !poly.iter().all(|p| p.v.position[3] > 0.0) {
        poly.clear();
    }
}

/// The fragment stage behind the polygon stipple (GL 1.5 §3.5.5): a
/// block's pixels whose window position's bit in the pattern is clear are
/// discarded before shading (the depth test then runs in the fragment
/// stage, after the stipple).
struct Stippled<'a, S> {
    inner: &'a S,
    rows: &'a [u32; 32],
}

impl<S: BlockShader> BlockShader for Stippled<'_, S> {
    fn shade(&self, tile: &mut Tile, block: &mut Block) {
        let mut keep = 0u64;
        for p in 0..crate::raster::BLOCK_PIXELS {
            let x = block.x + crate::raster::pixel_x(p);
            let y = block.y + crate::raster::pixel_y(p);
            keep |= (((self.rows[(y % 32) as usize] >> (x % 32)) & 1) as u64) << p;
        }
        block.mask &= keep;
        if block.mask != 0 {
            self.inner.shade(tile, block);
        }
    }

    fn touches_depth_stencil(&self) -> (bool, bool) {
        self.inner.touches_depth_stencil()
    }
}

/// Runs the vertex stage over `vertices` into `sc`'s clip positions and
/// varyings (`stride` per vertex); returns per unit whether some vertex
/// has q ≠ 1.
fn transform(
    vertex_stage: &VertexStage,
    vertices: &[VertexInput],
    sc: &mut LineScratch,
) -> [bool; MAX_TEXTURE_UNITS] {
    let layout = *vertex_stage.layout();
    sc.clip.clear();
    sc.clip.resize(vertices.len(), [0.0; 4]);
    let stride = layout.stored_len();
    sc.varyings.clear();
    sc.varyings.resize(vertices.len() * stride, 0.0);
    let mut projective = [false; MAX_TEXTURE_UNITS];
    for (i, ((clip, vary), v)) in sc
        .clip
        .iter_mut()
        .zip(sc.varyings.chunks_exact_mut(stride.max(1)))
        .zip(vertices)
        .enumerate()
    {
        vertex_stage.run_into(i, v, clip, &mut vary[..stride]);
        for (u, p) in projective.iter_mut().enumerate() {
            if let Some(k) = layout.texcoord(u) {
                *p |= vary[k + 3] != 1.0;
            }
        }
    }
    if stride == 0 {
        // chunks_exact_mut(1) over an empty buffer ran nothing.
        for (i, (clip, v)) in sc.clip.iter_mut().zip(vertices).enumerate() {
            vertex_stage.run_into(i, v, clip, &mut []);
        }
    }
    projective
}

/// Assembles the `n` vertices of the draw's sequence as `mode` and sets
/// up (or sinks) each primitive in order, calling `flush` whenever the
/// batches are full.
fn assemble(
    prims: &Prims,
    sc: &mut LineScratch,
    mode: Primitive,
    n: usize,
    flush: &mut dyn FnMut(&mut LineScratch),
) {
    let full = |sc: &LineScratch| sc.tris.len() + sc.lines.len() >= FLUSH;
    let mut counter = 0u64;
    let seq = |k: usize| prims.index(k);
    match mode {
        Primitive::Points => {
            for k in 0..n {
                if let Some(i) = seq(k) {
                    let v = prims.clip_vertex(sc, i, None);
                    prims.push_point(sc, &v, || prims.vertex_eye_distance(i));
                }
                if full(sc) {
                    flush(sc);
                }
            }
        }
        Primitive::Lines | Primitive::LineStrip | Primitive::LineLoop => {
            let segments = match mode {
                Primitive::Lines => n / 2,
                Primitive::LineStrip => n.saturating_sub(1),
                _ if n >= 2 => n,
                _ => 0,
            };
            for s in 0..segments {
                let (a, b) = match mode {
                    Primitive::Lines => {
                        // GL 1.5 §3.4.2: the counter restarts with each
                        // segment of GL_LINES.
                        counter = 0;
                        (2 * s, 2 * s + 1)
                    }
                    _ => (s, (s + 1) % n),
                };
                if let (Some(i), Some(j)) = (seq(a), seq(b)) {
                    prims.segment(sc, i, j, &mut counter);
                }
                if full(sc) {
                    flush(sc);
                }
            }
        }
        _ => {
            // Polygons: each triangle of a strip or fan (all edges boundary
            // edges, GL 1.5 §2.6.2), each quad (a quad strip's in winding
            // order), or the whole GL_POLYGON, with its flags.
            let count = match mode {
                Primitive::Triangles => n / 3,
                Primitive::TriangleStrip | Primitive::TriangleFan => n.saturating_sub(2),
                Primitive::Quads => n / 4,
                Primitive::QuadStrip => n.saturating_sub(2) / 2,
                _ => (n >= 3) as usize,
            };
            let all: Vec<usize> = if mode == Primitive::Polygon && count == 1 {
                (0..n).collect()
            } else {
                Vec::new()
            };
            let mut ix = [0usize; 4];
            let (mut verts, mut flags) = (Vec::new(), Vec::new());
            for p in 0..count {
                let (seq_k, provoking): (&[usize], usize) = match mode {
                    Primitive::Triangles => {
                        ix[..3].copy_from_slice(&[3 * p, 3 * p + 1, 3 * p + 2]);
                        (&ix[..3], 3 * p + 2)
                    }
                    Primitive::TriangleStrip => {
                        let t = Primitive::TriangleStrip.triangle(p);
                        ix[..3].copy_from_slice(&t.v);
                        (&ix[..3], t.provoking)
                    }
                    Primitive::TriangleFan => {
                        ix[..3].copy_from_slice(&[0, p + 1, p + 2]);
                        (&ix[..3], p + 2)
                    }
                    Primitive::Quads => {
                        ix = [4 * p, 4 * p + 1, 4 * p + 2, 4 * p + 3];
                        (&ix[..], 4 * p + 3)
                    }
                    Primitive::QuadStrip => {
                        let b = 2 * p;
                        ix = [b, b + 1, b + 3, b + 2];
                        (&ix[..], b + 3)
                    }
                    _ => (&all[..], 0),
                };
                let flagged = matches!(
                    mode,
                    Primitive::Triangles | Primitive::Quads | Primitive::Polygon
                );
                verts.clear();
                flags.clear();
                let mut ok = true;
                for &k in seq_k {
                    match seq(k) {
                        Some(i) => {
                            verts.push(i);
                            flags.push(!flagged || prims.edge_flag(i));
                        }
                        None => ok = false,
                    }
                }
                let Some(pv) = seq(provoking) else { continue };
                if ok {
                    prims.polygon(sc, &verts, &flags, pv);
                }
                if full(sc) {
                    flush(sc);
                }
            }
        }
    }
}

/// Draws `vertices` (through `indices` when given) as `mode` with the
/// points, lines and polygon modes of `state`.
pub(super) fn draw_prims(
    fb: &mut Framebuffer,
    state: &DrawState,
    mode: Primitive,
    vertices: &[VertexInput],
    indices: Option<&[u32]>,
    edge_flags: Option<&[bool]>,
) {
    let vertex_stage = VertexStage::new(state);
    let layout = *vertex_stage.layout();
    let nvary = layout.len();
    let Some((viewport, bounds)) = super::draw::window(fb, state) else {
        return;
    };
    let n = indices.map_or(vertices.len(), <[u32]>::len);
    if n == 0 {
        return;
    }
    let mut scratch = fb.take_scratch();
    let sc = &mut scratch.lines;
    let projective = transform(&vertex_stage, vertices, sc);
    let stride = layout.stored_len();
    let depth = state.depth_test.map(|func| DepthTest {
        func,
        write: state.depth_write,
    });
    let polygons = !(mode.is_points() || mode.is_lines());
    let stipple = state.raster.polygon_stipple.filter(|_| polygons);
    // The alpha test, the polygon stipple and the stencil test come before
    // the depth test.
    let late_only = state.alpha_test.is_some() || stipple.is_some() || state.stencil.is_some();
    let (early, late) = if late_only {
        (None, depth)
    } else {
        (depth, None)
    };
    let stage = FragmentStage::new(state, &layout, late, projective);
    let isa = if state.isa.is_supported() {
        state.isa
    } else {
        Isa::Baseline
    };
    let prims = Prims {
        state,
        sink: None,
        vertices,
        indices,
        edge_flags,
        nvary,
        stride,
        colors: ColorSlots::new(&layout),
        viewport,
        bounds,
        perspective: state.perspective_correct,
        flat: state.shade_model == ShadeModel::Flat,
        user: super::clip_planes::user_planes(state),
    };
    let flush = |fb: &mut Framebuffer, sc: &mut LineScratch| {
        match &stipple {
            Some(rows) => {
                let stippled = Stippled {
                    inner: &stage,
                    rows,
                };
                rasterize_mixed(
                    fb,
                    &mut sc.tris,
                    &mut sc.lines,
                    bounds,
                    early,
                    &stippled,
                    &stage,
                    isa,
                )
            }
            None => rasterize_mixed(
                fb,
                &mut sc.tris,
                &mut sc.lines,
                bounds,
                early,
                &stage,
                &stage,
                isa,
            ),
        }
        sc.tris.clear();
        sc.lines.clear();
    };
    sc.tris.clear();
    sc.lines.clear();
    // GL_POLYGON_OFFSET_FILL for the filled faces of a polygon-mode draw
    // (GL 1.5 §3.5.5; the offsets of GL_LINE and GL_POINT faces are not
    // applied yet).
    sc.tris.polygon_offset = state.polygon_offset;
    assemble(&prims, sc, mode, n, &mut |sc| flush(fb, sc));
    flush(fb, sc);
    fb.put_scratch(scratch);
}

/// [`super::sink::draw_to_sink`]: the draw's primitives to `sink`, unit
/// 0's coordinates computed whether or not its texturing is on.
pub(super) fn draw_prims_to_sink(
    fb: &mut Framebuffer,
    state: &DrawState,
    mode: Primitive,
    vertices: &[VertexInput],
    indices: Option<&[u32]>,
    edge_flags: Option<&[bool]>,
    sink: &mut dyn PrimitiveSink,
) {
    let n = indices.map_or(vertices.len(), <[u32]>::len);
    if n == 0 {
        return;
    }
    let mut s = state.clone();
    if s.units[0].is_none() {
        // A placeholder texture makes unit 0's coordinates computed (it is
        // never sampled).
        s.units[0] = Some(super::state::TextureUnit {
            texture: std::sync::Arc::new(crate::texture::Texture::new()),
            env: Default::default(),
        });
    }
    if let Some(l) = s.lighting.as_mut() {
        l.per_pixel = false;
    }
    let vertex_stage = VertexStage::new(&s);
    let layout = *vertex_stage.layout();
    let mut scratch = fb.take_scratch();
    let sc = &mut scratch.lines;
    transform(&vertex_stage, vertices, sc);
    sc.tris.clear();
    sc.lines.clear();
    let cell = RefCell::new(sink);
    let prims = Prims {
        state: &s,
        sink: Some((&cell, layout.texcoord(0))),
        vertices,
        indices,
        edge_flags,
        nvary: layout.len(),
        stride: layout.stored_len(),
        colors: ColorSlots::new(&layout),
        viewport: super::draw::viewport_transform(&s),
        bounds: [i32::MIN, i32::MIN, i32::MAX, i32::MAX],
        perspective: s.perspective_correct,
        flat: s.shade_model == ShadeModel::Flat,
        // Selection and feedback see the primitives after every clip,
        // the user clip planes' too (GL 1.5 §5.2, §5.3).
        user: super::clip_planes::user_planes(&s),
    };
    assemble(&prims, sc, mode, n, &mut |_| {});
    fb.put_scratch(scratch);
}
