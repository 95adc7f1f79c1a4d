//! Triangle setup: the perspective divide and viewport transform, snapping to
//! fixed point with [`SUBPIXEL_BITS`] sub-pixel bits, edge functions with the
//! top-left fill rule, and plane equations for depth, 1/w and every varying.

use super::clip::ClipVertex;
use super::traverse::Bits;
use super::{Varyings, MAX_VARYINGS, SUBPIXEL_BITS};
use crate::framebuffer::TILE;

/// The viewport transform of GL 1.5 §2.11.1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewportTransform {
    /// Lower-left x.
    pub x: f32,
    /// Lower-left y.
    pub y: f32,
    /// Width.
    pub width: f32,
    /// Height.
    pub height: f32,
    /// glDepthRange near.
    pub near: f32,
    /// glDepthRange far.
    pub far: f32,
}

/// A vertex in window coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindowVertex {
    /// Window x.
    pub x: f32,
    /// Window y.
    pub y: f32,
    /// Window z, in the depth range.
    pub z: f32,
    /// 1 / w_clip.
    pub inv_w: f32,
    /// The varyings, not divided by w.
    pub varyings: Varyings,
}

impl ViewportTransform {
    /// Divides by w and maps to window coordinates. `v` must have w > 0,
    /// which clipping guarantees.
    pub fn apply(&self, v: &ClipVertex) -> WindowVertex {
        let [x, y, z, inv_w] = self.position(&v.position);
        WindowVertex {
            x,
            y,
            z,
            inv_w,
            varyings: v.varyings,
        }
    }

    /// The window position (x, y, z, 1/w) of clip position `p` (w > 0).
    #[inline]
    pub fn position(&self, p: &[f32; 4]) -> [f32; 4] {
        let [x, y, z, w] = *p;
        let inv_w = 1.0 / w;
        let (xd, yd, zd) = (x * inv_w, y * inv_w, z * inv_w);
        [
            self.x + (xd + 1.0) * 0.5 * self.width,
            self.y + (yd + 1.0) * 0.5 * self.height,
            (self.near + (zd + 1.0) * 0.5 * (self.far - self.near)).clamp(0.0, 1.0),
            inv_w,
        ]
    }
}

/// Which way a triangle faces, from its winding in window coordinates
/// (GL 1.5 §2.14.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Facing {
    /// Counter-clockwise in window coordinates (positive area).
    Ccw,
    /// Clockwise.
    Cw,
}

/// An edge function E(X, Y) = a·X + b·Y + c over fixed-point pixel
/// coordinates; a pixel is inside when E ≥ 0 for all three edges.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Edge {
    /// Coefficient of X.
    pub a: i64,
    /// Coefficient of Y.
    pub b: i64,
    /// Constant, including the fill-rule bias.
    pub c: i64,
}

impl Edge {
    /// E at fixed-point (X, Y).
    #[inline]
    pub fn at(&self, x: i64, y: i64) -> i64 {
        self.a * x + self.b * y + self.c
    }
}

/// A linear function f(x, y) = f0 + dx·(x − x0) + dy·(y − y0) over window
/// coordinates, (x0, y0) being the triangle's reference vertex.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Plane {
    /// Value at the reference vertex.
    pub f0: f64,
    /// ∂f/∂x.
    pub dx: f64,
    /// ∂f/∂y.
    pub dy: f64,
}

impl Plane {
    /// f at offset (ox, oy) from the reference vertex.
    #[inline]
    pub fn at(&self, ox: f64, oy: f64) -> f64 {
        self.f0 + self.dx * ox + self.dy * oy
    }
}

/// A set-up triangle as a [`TriangleBatch`] stores it: coverage, bounding
/// box and plane reference point; its planes live in the batch's plane
/// arena, only as many as it has live varyings.
#[derive(Debug, Clone, Copy)]
pub struct TriangleHeader {
    /// The three edge functions.
    pub edges: [Edge; 3],
    /// Inclusive pixel bounding box (x_min, y_min, x_max, y_max), already
    /// clipped to the raster bounds; never empty.
    pub bbox: [i32; 4],
    /// Reference point of the planes, window coordinates.
    pub origin: [f64; 2],
    /// Index in the batch's plane arena of the triangle's first plane:
    /// depth, then 1/w, then its live varyings.
    pub planes: u32,
    /// How many varyings are live.
    pub live: u8,
    /// Winding in window coordinates.
    pub facing: Facing,
}

/// A triangle ready to rasterize, as the rasterizer reads it from its
/// [`TriangleBatch`]: the [`TriangleHeader`] (through `Deref`) and the
/// triangle's planes.
#[derive(Debug, Clone, Copy)]
pub struct SetupTriangle<'a> {
    /// Edges, bounding box, origin and facing.
    pub header: &'a TriangleHeader,
    /// Window depth.
    pub z: Plane,
    /// 1/w (perspective) or the constant 1 (affine).
    pub inv_w: Plane,
    /// Varyings divided by w (perspective) or as they are (affine), the
    /// live ones only: plane i is that of varying `slots[i]`.
    pub varyings: &'a [Plane],
    /// How many varyings are live (`varyings.len()`).
    pub nvary: usize,
    /// The varying each plane belongs to ([`VaryingSlots`]).
    pub slots: &'a [u8; MAX_VARYINGS],
}

/// Which varyings a batch's triangles get planes for: all but those no
/// stage of the draw reads (the r and q of a plain 2D texture unit, say),
/// whose lanes the rasterizer then leaves as they were.
#[derive(Debug, Clone, Copy)]
pub struct VaryingSlots {
    unread: u64,
    /// The read varyings in ascending order: plane i of a triangle is
    /// varying `index[i]`'s.
    index: [u8; MAX_VARYINGS],
}

impl VaryingSlots {
    /// Every varying read: plane i is varying i's.
    pub const ALL: VaryingSlots = VaryingSlots {
        unread: 0,
        index: IDENTITY_SLOTS,
    };

    /// All varyings but those whose bit is set in `unread`.
    pub fn without(unread: u64) -> VaryingSlots {
        let mut index = [0u8; MAX_VARYINGS];
        for (i, k) in Bits(!unread & low_bits(MAX_VARYINGS)).enumerate() {
            index[i] = k as u8;
        }
        VaryingSlots { unread, index }
    }

    /// The varyings of the first `nvary` with a plane, ascending.
    #[inline(always)]
    fn read(&self, nvary: usize) -> &[u8] {
        let n = (!self.unread & low_bits(nvary)).count_ones() as usize;
        &self.index[..n]
    }
}

impl Default for VaryingSlots {
    fn default() -> VaryingSlots {
        VaryingSlots::ALL
    }
}

/// Plane i for varying i.
pub const IDENTITY_SLOTS: [u8; MAX_VARYINGS] = {
    let mut s = [0u8; MAX_VARYINGS];
    let mut i = 0;
    while i < MAX_VARYINGS {
        s[i] = i as u8;
        i += 1;
    }
    s
};

impl std::ops::Deref for SetupTriangle<'_> {
    type Target = TriangleHeader;
    #[inline]
    fn deref(&self) -> &TriangleHeader {
        self.header
    }
}

/// Set-up triangles in submission order with their planes in one arena,
/// and their bins: for each framebuffer tile, the triangles whose bounding
/// box touches it, in submission order. Kept and reused across draws, so
/// that a draw in steady state allocates nothing.
#[derive(Debug, Clone, Default)]
pub struct TriangleBatch {
    tris: Vec<TriangleHeader>,
    planes: Vec<Plane>,
    /// `bin_items[bin_start[t]..bin_start[t + 1]]` are tile t's triangles.
    bin_start: Vec<u32>,
    bin_items: Vec<u32>,
    /// (tiles across, tiles up, triangles) the bins were made for.
    binned: Option<(u32, u32, usize)>,
    /// glPolygonOffset for the triangles pushed, when
    /// GL_POLYGON_OFFSET_FILL is on: applied to each depth plane.
    pub polygon_offset: Option<super::PolygonOffset>,
    /// The varyings the triangles pushed get planes for. Set it before
    /// pushing; it holds for the whole batch.
    pub slots: VaryingSlots,
}

impl TriangleBatch {
    /// An empty batch.
    pub fn new() -> TriangleBatch {
        TriangleBatch::default()
    }

    /// Empties the batch, keeping its memory.
    pub fn clear(&mut self) {
        self.tris.clear();
        self.planes.clear();
        self.binned = None;
    }

    /// How many triangles the batch holds.
    pub fn len(&self) -> usize {
        self.tris.len()
    }

    /// Whether the batch holds no triangle.
    pub fn is_empty(&self) -> bool {
        self.tris.is_empty()
    }

    /// Triangle `n`, in submission order.
    #[inline]
    pub fn triangle(&self, n: usize) -> SetupTriangle<'_> {
        let header = &self.tris[n];
        let first = header.planes as usize;
        let nvary = header.live as usize;
        let planes = &self.planes[first..first + 2 + nvary];
        SetupTriangle {
            header,
            z: planes[0],
            inv_w: planes[1],
            varyings: &planes[2..],
            nvary,
            slots: &self.slots.index,
        }
    }

    /// Sets up the triangle (v0, v1, v2) at the end of the batch (see
    /// [`setup_triangle`]); returns whether it was kept.
    pub fn push(
        &mut self,
        v: [&WindowVertex; 3],
        nvary: usize,
        perspective: bool,
        bounds: [i32; 4],
    ) -> bool {
        self.push_parts(
            v.map(|p| [p.x, p.y, p.z, p.inv_w]),
            [&v[0].varyings[..], &v[1].varyings[..], &v[2].varyings[..]],
            nvary,
            perspective,
            bounds,
            None,
        )
    }

    /// [`TriangleBatch::push`] with the window positions (x, y, z, 1/w) and
    /// the varyings apart (each slice holding at least `nvary`), and the
    /// facing given (the whole polygon's) rather than taken from the
    /// snapped triangle.
    #[inline(always)]
    pub(crate) fn push_parts(
        &mut self,
        pos: [[f32; 4]; 3],
        varyings: [&[f32]; 3],
        nvary: usize,
        perspective: bool,
        bounds: [i32; 4],
        facing: Option<Facing>,
    ) -> bool {
        let nvary = nvary
            .min(MAX_VARYINGS)
            .min(varyings[0].len())
            .min(varyings[1].len())
            .min(varyings[2].len());
        let first = self.planes.len();
        let Some(mut header) = setup_parts(
            pos,
            varyings,
            self.slots.read(nvary),
            perspective,
            bounds,
            &mut self.planes,
        ) else {
            return false;
        };
        header.planes = u32::try_from(first).expect("batch plane arena under 2^32");
        if let Some(offset) = &self.polygon_offset {
            offset.apply(&mut self.planes[first]);
        }
        if let Some(f) = facing {
            header.facing = f;
        }
        self.tris.push(header);
        self.binned = None;
        true
    }

    /// Bins the triangles into the `tiles_x` x `tiles_y` tiles of a
    /// framebuffer (tile t at column t % tiles_x, row t / tiles_x), unless
    /// they already are. Every bounding box must lie in the framebuffer.
    #[inline]
    pub fn bin(&mut self, tiles_x: u32, tiles_y: u32) {
        let key = (tiles_x, tiles_y, self.tris.len());
        if self.binned == Some(key) {
            return;
        }
        let ntiles = (tiles_x * tiles_y) as usize;
        let start = &mut self.bin_start;
        start.clear();
        start.resize(ntiles + 1, 0);
        for t in &self.tris {
            for_tiles(t.bbox, tiles_x, |tile| start[tile + 1] += 1);
        }
        for i in 1..=ntiles {
            start[i] += start[i - 1];
        }
        self.bin_items.clear();
        self.bin_items.resize(start[ntiles] as usize, 0);
        // Fill, using each bin's start as its cursor; afterwards start[t]
        // is bin t's end, which is bin t + 1's start: shift back by one.
        let items = &mut self.bin_items;
        for (n, t) in self.tris.iter().enumerate() {
            for_tiles(t.bbox, tiles_x, |tile| {
                items[start[tile] as usize] = n as u32;
                start[tile] += 1;
            });
        }
        for i in (1..=ntiles).rev() {
            start[i] = start[i - 1];
        }
        start[0] = 0;
        self.binned = Some(key);
    }

    /// Whether the bins are current for a `tiles_x` x `tiles_y` grid.
    pub fn is_binned(&self, tiles_x: u32, tiles_y: u32) -> bool {
        self.binned == Some((tiles_x, tiles_y, self.tris.len()))
    }

    /// The triangles binned into tile `t`, in submission order (empty
    /// before [`TriangleBatch::bin`]).
    #[inline]
    pub fn bin_of(&self, t: usize) -> &[u32] {
        if self.binned.is_none() {
            return &[];
        }
        let (a, b) = (self.bin_start[t] as usize, self.bin_start[t + 1] as usize);
        &self.bin_items[a..b]
    }
}

/// The mask of bits 0..n.
#[inline(always)]
fn low_bits(n: usize) -> u64 {
    1u64.checked_shl(n as u32).map_or(u64::MAX, |b| b - 1)
}

/// `[f(&a[0]), f(&a[1]), f(&a[2])]`, always inlined (`[T; 3]::map` may
/// not be).
#[inline(always)]
fn map3<T, U>(a: &[T; 3], f: impl Fn(&T) -> U) -> [U; 3] {
    [f(&a[0]), f(&a[1]), f(&a[2])]
}

/// Calls `f` with the index of every tile (in a grid `tiles_x` across)
/// that pixel box `bbox` touches, row by row.
#[inline(always)]
fn for_tiles(bbox: [i32; 4], tiles_x: u32, mut f: impl FnMut(usize)) {
    let [x0, y0, x1, y1] = bbox;
    let (tx0, tx1) = (x0 as u32 / TILE, x1 as u32 / TILE);
    let (ty0, ty1) = (y0 as u32 / TILE, y1 as u32 / TILE);
    for ty in ty0..=ty1 {
        for tx in tx0..=tx1 {
            f((ty * tiles_x + tx) as usize);
        }
    }
}

/// Snaps a window coordinate to fixed point, clamped to ±2^21 pixels (far
/// beyond any framebuffer) so the edge arithmetic cannot overflow: fixed
/// coordinates stay within ±2^29, differences within ±2^30, and the
/// products in the area and edge constants within ±2^61.
#[inline]
fn snap(v: f32) -> i64 {
    const LIMIT: f32 = (1u32 << 21) as f32;
    (v.clamp(-LIMIT, LIMIT) * (1 << SUBPIXEL_BITS) as f32).round() as i64
}

/// Sets up the triangle (v0, v1, v2) into `out`. Returns `false` (and
/// leaves `out` as it was) for a triangle of zero area, or one whose
/// bounding box misses `bounds` (x0, y0, x1, y1 with the upper bounds
/// exclusive). `perspective` selects perspective-correct interpolation;
/// `false` gives affine (screen-linear) varyings.
pub fn setup_triangle(
    v: [&WindowVertex; 3],
    nvary: usize,
    perspective: bool,
    bounds: [i32; 4],
    out: &mut TriangleBatch,
) -> bool {
    out.push(v, nvary, perspective, bounds)
}

/// The setup of one triangle from its window positions (x, y, z, 1/w) and
/// varyings: the header (its `planes` index left 0), its planes (depth,
/// 1/w, then those of the varyings `read`, each index within the
/// varyings) appended to `planes`.
#[inline(always)]
fn setup_parts(
    win: [[f32; 4]; 3],
    varyings: [&[f32]; 3],
    read: &[u8],
    perspective: bool,
    bounds: [i32; 4],
    planes: &mut Vec<Plane>,
) -> Option<TriangleHeader> {
    let fx = map3(&win, |p| snap(p[0]));
    let fy = map3(&win, |p| snap(p[1]));
    let area = (fx[1] - fx[0]) * (fy[2] - fy[0]) - (fx[2] - fx[0]) * (fy[1] - fy[0]);
    if area == 0 {
        return None;
    }
    let facing = if area > 0 { Facing::Ccw } else { Facing::Cw };
    // Orient counter-clockwise so that the inside is E ≥ 0 on every edge.
    let order = if area > 0 { [0, 1, 2] } else { [0, 2, 1] };
    let (px, py) = (map3(&order, |&i| fx[i]), map3(&order, |&i| fy[i]));

    let mut edges = [Edge { a: 0, b: 0, c: 0 }; 3];
    for (k, edge) in edges.iter_mut().enumerate() {
        let (ax, ay) = (px[k], py[k]);
        let (bx, by) = (px[(k + 1) % 3], py[(k + 1) % 3]);
        let (dx, dy) = (bx - ax, by - ay);
        // E = dx·(Y − ay) − dy·(X − ax): positive left of a→b.
        let mut c = dy * ax - dx * ay;
        // Top-left rule (y up, counter-clockwise): a left edge runs
        // downwards, a top edge runs right to left. Pixel centres exactly on
        // any other edge belong to the neighbour across it.
        let top_left = dy < 0 || (dy == 0 && dx < 0);
        if !top_left {
            c -= 1;
        }
        *edge = Edge { a: -dy, b: dx, c };
    }

    // Pixel bounding box: pixels whose centres can lie inside.
    let one = 1i64 << SUBPIXEL_BITS;
    let half = one / 2;
    let pix_lo = |m: i64| (m - half + one - 1).div_euclid(one);
    let pix_hi = |m: i64| (m - half).div_euclid(one);
    let min_x = pix_lo(*px.iter().min().unwrap()).max(bounds[0] as i64);
    let min_y = pix_lo(*py.iter().min().unwrap()).max(bounds[1] as i64);
    let max_x = pix_hi(*px.iter().max().unwrap()).min(bounds[2] as i64 - 1);
    let max_y = pix_hi(*py.iter().max().unwrap()).min(bounds[3] as i64 - 1);
    if min_x > max_x || min_y > max_y {
        return None;
    }

    // Plane equations over the unsnapped positions, in f64: snapping moves
    // a vertex by up to 1/512 pixel, which near the horizon is a large part
    // of a texel. Coverage alone uses the snapped positions. Should
    // snapping have made a degenerate or flipped triangle of a sliver, the
    // snapped positions serve (the sliver covers next to nothing).
    let unsnapped = map3(&win, |p| [p[0] as f64, p[1] as f64]);
    let to_f = |m: i64| m as f64 / one as f64;
    let snapped: [[f64; 2]; 3] = map3(&[0, 1, 2], |&i| [to_f(fx[i]), to_f(fy[i])]);
    let cross = |p: &[[f64; 2]; 3]| {
        (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1])
    };
    let pos = if cross(&unsnapped) * area as f64 > 0.0 {
        unsnapped
    } else {
        snapped
    };
    let [x0, y0] = pos[0];
    let (dx1, dy1) = (pos[1][0] - x0, pos[1][1] - y0);
    let (dx2, dy2) = (pos[2][0] - x0, pos[2][1] - y0);
    // One divide per triangle, not two per plane (f64: the planes keep
    // far more digits than the f32 lanes they are evaluated into).
    let inv_det = 1.0 / (dx1 * dy2 - dx2 * dy1);
    let plane = |f: [f64; 3]| {
        let (d1, d2) = (f[1] - f[0], f[2] - f[0]);
        Plane {
            f0: f[0],
            dx: (d1 * dy2 - d2 * dy1) * inv_det,
            dy: (d2 * dx1 - d1 * dx2) * inv_det,
        }
    };
    let w = if perspective {
        map3(&win, |p| p[3] as f64)
    } else {
        [1.0; 3]
    };
    // Straight into the arena: a scratch array of MAX_VARYINGS planes
    // would be filled and copied for every triangle however few are live.
    planes.reserve(2 + read.len());
    planes.push(plane(map3(&win, |p| p[2] as f64)));
    planes.push(plane(w));
    let [v0, v1, v2] = varyings;
    let n = read.len();
    if read.last().is_none_or(|&k| k as usize + 1 == n) {
        // The first n varyings (the usual case): straight slices.
        for ((a, b), c) in v0[..n].iter().zip(&v1[..n]).zip(&v2[..n]) {
            planes.push(plane([
                *a as f64 * w[0],
                *b as f64 * w[1],
                *c as f64 * w[2],
            ]));
        }
    } else {
        for &k in read {
            let k = k as usize;
            planes.push(plane([
                v0[k] as f64 * w[0],
                v1[k] as f64 * w[1],
                v2[k] as f64 * w[2],
            ]));
        }
    }
    Some(TriangleHeader {
        edges,
        bbox: [min_x as i32, min_y as i32, max_x as i32, max_y as i32],
        origin: [x0, y0],
        planes: 0,
        live: read.len() as u8,
        facing,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A batch whose slots leave varyings out gives its triangles the
    /// planes of the others only, the same planes as with every varying
    /// read, and says which varying each belongs to.
    #[test]
    fn unread_varyings_get_no_planes() {
        let pos = [
            [10.25, 3.5, 0.25, 0.5],
            [40.0, 9.75, 0.5, 0.25],
            [22.5, 31.0, 0.75, 1.0],
        ];
        let v: [Vec<f32>; 3] =
            std::array::from_fn(|i| (0..10).map(|k| (k * 7 + i * 3) as f32 * 0.37).collect());
        let varyings = [&v[0][..], &v[1][..], &v[2][..]];
        let bounds = [0, 0, 64, 64];
        let mut all = TriangleBatch::new();
        assert!(all.push_parts(pos, varyings, 10, true, bounds, None));
        let every = all.triangle(0);
        assert_eq!(every.nvary, 10);
        for unread in [
            0b1100_0000u64,
            0b10,
            0b11_1111_1111,
            1 << 9 | 1,
            u64::MAX << 10,
        ] {
            let mut some = TriangleBatch::new();
            some.slots = VaryingSlots::without(unread);
            assert!(some.push_parts(pos, varyings, 10, true, bounds, None));
            let tri = some.triangle(0);
            let read: Vec<usize> = (0..10).filter(|k| unread & (1 << k) == 0).collect();
            assert_eq!(tri.nvary, read.len(), "unread {unread:b}");
            assert_eq!((tri.z, tri.inv_w), (every.z, every.inv_w));
            for (i, &k) in read.iter().enumerate() {
                assert_eq!(tri.slots[i] as usize, k);
                assert_eq!(tri.varyings[i], every.varyings[k], "varying {k}");
            }
        }
    }
}
