//! Points and line segments in window space (GL 1.5 §3.3, §3.4): clipping
//! of segments in clip space, the diamond-exit rule for aliased lines in
//! fixed point, wide lines by replication in the minor direction, line
//! stipple, smooth lines and points by exact coverage, and their binning
//! and block walk beside the triangles of the same draw.
//!
//! A point or a segment becomes a [`Record`] of a [`LineBatch`]: its shape,
//! its pixel bounding box and its planes (depth, 1/w, the varyings), laid
//! out as a triangle's so that a block of a line is interpolated by the
//! same code as a block of a triangle (`BlockOrigin`). Each record
//! remembers how many triangles of its paired [`TriangleBatch`] came
//! before it, and a tile walks both in that merged order
//! ([`rasterize_mixed`]): the triangles, lines and points of a draw reach
//! every pixel in submission order whatever the thread count.
//!
//! # The diamond-exit rule in fixed point
//!
//! Endpoints are snapped to [`SUBPIXEL_BITS`] bits as triangle vertices
//! are. For an x-major segment (|Δx| ≥ |Δy|) from a to b, column i (centre
//! cᵢ = i + ½) can hold only the fragment whose diamond the line crosses at
//! x = cᵢ: row j = ⌊y(cᵢ)⌋. That fragment is produced when the segment
//! exits its diamond, which (for a line of slope at most 1) is when a lies
//! before the diamond's exit corner and b does not: with (u, v) a point's
//! offset from the fragment's centre, a is before the right-hand corner of
//! a rightward segment when u + |v| < ½, and for a leftward segment when
//! −u + |v| < ½. Every quantity is an exact integer of the snapped
//! coordinates.
//!
//! Ties are decided by the spec's perturbation: both endpoints move by
//! (ε, ε²). For x-major segments a tie in the exit test then falls outside
//! for rightward segments and inside for leftward ones, and a line passing
//! exactly through a corner between two rows takes the lower row when its
//! slope is positive, the upper otherwise. For y-major segments the roles
//! of x and y swap, the perturbation's ε now lies across the line: a line
//! through a corner between two columns takes the right-hand one, and a
//! tie in the exit test falls inside when the point lies left of the
//! fragment's centre. A zero-length segment produces nothing.
//!
//! llvmpipe (`lp_setup_line.c`) draws the same single fragment per column
//! (a parallelogram one pixel high, rasterized by its fill rule), and
//! decides its first and last columns by diamond tests on the endpoints'
//! own pixels; it differs from this rule when an endpoint lies before its
//! pixel's centre in a row the line has left by the centre (llvmpipe drops
//! that column, the rule draws the neighbouring row's fragment) and in
//! ties. softpipe walks lines with Bresenham's algorithm from the rounded
//! endpoints.

use super::depth::DepthTest;
use super::setup::{Edge, Facing, Plane, SetupTriangle, TriangleBatch, TriangleHeader};
use super::traverse::{
    groups_of, raster_blocks, tiles_per_task, with_block, Block, BlockOrigin, BlockShader, BLOCK,
};
use super::{ClipVertex, MAX_VARYINGS, SUBPIXEL_BITS};
use crate::cpu::Isa;
use crate::framebuffer::{Framebuffer, Tile, TILE};
use rayon::prelude::*;

/// One pixel in fixed point.
const ONE: i64 = 1 << SUBPIXEL_BITS;
/// Half a pixel in fixed point.
const HALF: i64 = ONE / 2;

/// Snaps a window coordinate to fixed point, clamped to ±2^21 pixels as
/// triangle vertices are (so that the products below stay within i64).
#[inline]
fn snap(v: f32) -> i64 {
    const LIMIT: f32 = (1u32 << 21) as f32;
    (v.clamp(-LIMIT, LIMIT) * ONE as f32).round() as i64
}

/// glLineStipple: fragment number s of a segment is drawn when bit
/// ⌊s / factor⌋ mod 16 of the pattern is set (GL 1.5 §3.4.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct LineStipple {
    /// The repeat factor, 1 to 256.
    pub factor: u32,
    /// The 16-bit pattern, bit 0 first.
    pub pattern: u16,
}

impl LineStipple {
    /// Whether fragment number `s` is drawn.
    #[inline]
    pub fn passes(&self, s: u64) -> bool {
        let bit = (s / self.factor.max(1) as u64) % 16;
        (self.pattern >> bit) & 1 == 1
    }
}

/// An aliased segment of integer width, in fixed point, in (major, minor)
/// coordinates: (x, y) for an x-major segment, (y, x) for a y-major one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AliasedLine {
    /// Start, offset by −(w − 1)/2 in the minor direction.
    a: [i64; 2],
    /// End, offset likewise.
    b: [i64; 2],
    /// Whether the major axis is x.
    x_major: bool,
    /// Fragments across the line (the rounded width).
    width: u32,
    /// The lowest and highest major pixel coordinate with a fragment.
    lo: i64,
    hi: i64,
    /// The major coordinate of the first fragment along the segment, and
    /// the direction (+1 or −1) the segment runs along the major axis.
    first: i64,
    dir: i64,
    /// The stipple and the counter at the first fragment.
    stipple: Option<(LineStipple, u64)>,
}

impl AliasedLine {
    /// The segment from window (x, y) `a` to `b`, `width` fragments wide,
    /// its stipple counter starting at `count` (ignored without a
    /// stipple). `None` when it produces no fragment.
    pub fn new(
        a: [f32; 2],
        b: [f32; 2],
        width: u32,
        stipple: Option<LineStipple>,
        count: u64,
    ) -> Option<AliasedLine> {
        let (fa, fb) = ([snap(a[0]), snap(a[1])], [snap(b[0]), snap(b[1])]);
        let x_major = (fb[0] - fa[0]).abs() >= (fb[1] - fa[1]).abs();
        let width = width.max(1);
        let off = (width as i64 - 1) * HALF;
        let (a, b) = if x_major {
            ([fa[0], fa[1] - off], [fb[0], fb[1] - off])
        } else {
            ([fa[1], fa[0] - off], [fb[1], fb[0] - off])
        };
        let dm = b[0] - a[0];
        if dm == 0 {
            // Zero length (an x-major segment with Δx = 0 has Δy = 0).
            return None;
        }
        let dir = dm.signum();
        let mut line = AliasedLine {
            a,
            b,
            x_major,
            width,
            lo: 0,
            hi: 0,
            first: 0,
            dir,
            stipple: stipple.map(|s| (s, count)),
        };
        // The lit columns are contiguous: the first is the start's column
        // or the next, the last the end's or the one before.
        let (ma, mb) = (a[0].div_euclid(ONE), b[0].div_euclid(ONE));
        let first = (-1..=1).map(|k| ma + k * dir).find(|&m| line.lit(m))?;
        let last = (-1..=1).map(|k| mb - k * dir).find(|&m| line.lit(m))?;
        if (last - first) * dir < 0 {
            return None;
        }
        line.first = first;
        line.lo = first.min(last);
        line.hi = first.max(last);
        Some(line)
    }

    /// How many fragments the segment produces along its length (what it
    /// adds to the stipple counter).
    pub fn count(&self) -> u64 {
        (self.hi - self.lo + 1) as u64
    }

    /// Whether the major axis is x.
    pub fn x_major(&self) -> bool {
        self.x_major
    }

    /// The lowest and highest major coordinate with fragments.
    pub fn major_range(&self) -> (i64, i64) {
        (self.lo, self.hi)
    }

    /// The minor pixel coordinate of the (lowest) fragment in major
    /// column `m`: the row (for x-major) whose diamond the line crosses at
    /// the column's centre.
    #[inline]
    pub fn minor_at(&self, m: i64) -> i64 {
        let (a, b) = (self.a, self.b);
        let (dm, dn) = (b[0] - a[0], b[1] - a[1]);
        let cm = m * ONE + HALF;
        let (mut num, mut den) = (a[1] * dm + dn * (cm - a[0]), dm * ONE);
        if den < 0 {
            num = -num;
            den = -den;
        }
        let q = num.div_euclid(den);
        // A line exactly through a corner: the perturbation (ε, ε²) moves
        // an x-major line of positive slope down, others up (or right).
        if self.x_major && num.rem_euclid(den) == 0 && (dn > 0) == (dm > 0) && dn != 0 {
            q - 1
        } else {
            q
        }
    }

    /// Whether point `p` (major, minor) lies before the exit corner of the
    /// diamond of fragment (m, n), for a segment running in `self.dir`.
    #[inline]
    fn before_exit(&self, p: [i64; 2], m: i64, n: i64) -> bool {
        let u = p[0] - (m * ONE + HALF);
        let v = p[1] - (n * ONE + HALF);
        let e = u * self.dir + v.abs();
        if self.x_major {
            // The perturbation's ε lies along the line.
            if self.dir > 0 {
                e < HALF
            } else {
                e <= HALF
            }
        } else {
            // ε lies across the line, ε² along it.
            e < HALF || (e == HALF && v < 0)
        }
    }

    /// Whether major column `m` holds a fragment (the rule itself, as the
    /// set-up uses it at the ends).
    #[inline]
    pub fn lit(&self, m: i64) -> bool {
        let n = self.minor_at(m);
        self.before_exit(self.a, m, n) && !self.before_exit(self.b, m, n)
    }

    /// Whether the fragments of column `m` pass the stipple.
    #[inline]
    fn stippled_in(&self, m: i64) -> bool {
        match self.stipple {
            None => true,
            Some((s, start)) => s.passes(start + ((m - self.first) * self.dir) as u64),
        }
    }

    /// Inclusive pixel bounding box (x0, y0, x1, y1).
    fn bbox(&self) -> [i64; 4] {
        let (n0, n1) = (self.minor_at(self.lo), self.minor_at(self.hi));
        let (nlo, nhi) = (n0.min(n1), n0.max(n1) + self.width as i64 - 1);
        if self.x_major {
            [self.lo, nlo, self.hi, nhi]
        } else {
            [nlo, self.lo, nhi, self.hi]
        }
    }
}

/// A smooth (antialiased) segment: the rectangle of its width centred on
/// it, no longer than it (GL 1.5 §3.4.4), in window coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SmoothLine {
    /// The start.
    a: [f64; 2],
    /// Unit direction.
    d: [f64; 2],
    /// Length.
    len: f64,
    /// Half the width.
    half: f64,
    /// The stipple, the counter at the start, and the segment's fragment
    /// count (the aliased rule's, spread evenly along the segment).
    stipple: Option<(LineStipple, u64, u64)>,
}

impl SmoothLine {
    /// The rectangle of `width` along a → b; `None` for zero length.
    pub fn new(
        a: [f32; 2],
        b: [f32; 2],
        width: f32,
        stipple: Option<(LineStipple, u64, u64)>,
    ) -> Option<SmoothLine> {
        let a = [a[0] as f64, a[1] as f64];
        let (dx, dy) = (b[0] as f64 - a[0], b[1] as f64 - a[1]);
        let len = (dx * dx + dy * dy).sqrt();
        if !(len > 0.0 && len.is_finite()) {
            return None;
        }
        Some(SmoothLine {
            a,
            d: [dx / len, dy / len],
            len,
            half: width as f64 / 2.0,
            stipple,
        })
    }

    /// The rectangle's corners.
    fn corners(&self) -> [[f64; 2]; 4] {
        let n = [-self.d[1] * self.half, self.d[0] * self.half];
        let b = [
            self.a[0] + self.d[0] * self.len,
            self.a[1] + self.d[1] * self.len,
        ];
        [
            [self.a[0] + n[0], self.a[1] + n[1]],
            [b[0] + n[0], b[1] + n[1]],
            [b[0] - n[0], b[1] - n[1]],
            [self.a[0] - n[0], self.a[1] - n[1]],
        ]
    }

    /// The area of pixel (x, y)'s square inside the rectangle.
    pub fn coverage(&self, x: i64, y: i64) -> f64 {
        // The square in the line's coordinates (along, across).
        let to_line = |px: f64, py: f64| {
            let (ox, oy) = (px - self.a[0], py - self.a[1]);
            [
                ox * self.d[0] + oy * self.d[1],
                -ox * self.d[1] + oy * self.d[0],
            ]
        };
        let (x, y) = (x as f64, y as f64);
        let square = [
            to_line(x, y),
            to_line(x + 1.0, y),
            to_line(x + 1.0, y + 1.0),
            to_line(x, y + 1.0),
        ];
        // Half-planes along ≥ 0, along ≤ len, across ≥ −h, across ≤ h.
        let planes: [(usize, f64, f64); 4] = [
            (0, 1.0, 0.0),
            (0, -1.0, self.len),
            (1, 1.0, self.half),
            (1, -1.0, self.half),
        ];
        let dist = |p: &[f64; 2], (k, s, c): (usize, f64, f64)| s * p[k] + c;
        if planes
            .iter()
            .all(|&pl| square.iter().all(|p| dist(p, pl) >= 0.0))
        {
            return 1.0;
        }
        if planes
            .iter()
            .any(|&pl| square.iter().all(|p| dist(p, pl) <= 0.0))
        {
            return 0.0;
        }
        let mut poly = [[0.0f64; 2]; 12];
        let mut next = [[0.0f64; 2]; 12];
        poly[..4].copy_from_slice(&square);
        let mut n = 4;
        for pl in planes {
            let mut m = 0;
            for i in 0..n {
                let (p, q) = (poly[i], poly[(i + 1) % n]);
                let (dp, dq) = (dist(&p, pl), dist(&q, pl));
                if dp >= 0.0 {
                    next[m] = p;
                    m += 1;
                }
                if (dp >= 0.0) != (dq >= 0.0) {
                    let t = dp / (dp - dq);
                    next[m] = [p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])];
                    m += 1;
                }
            }
            std::mem::swap(&mut poly, &mut next);
            n = m;
            if n < 3 {
                return 0.0;
            }
        }
        let mut area = 0.0;
        for i in 0..n {
            let (p, q) = (poly[i], poly[(i + 1) % n]);
            area += p[0] * q[1] - q[0] * p[1];
        }
        (area / 2.0).abs().min(1.0)
    }

    /// Whether pixel (x, y) passes the stipple: the segment's fragment
    /// count spread evenly along it, the pixel's number from its centre's
    /// position along the segment.
    fn stippled_in(&self, x: i64, y: i64) -> bool {
        let Some((s, start, count)) = self.stipple else {
            return true;
        };
        let (ox, oy) = (x as f64 + 0.5 - self.a[0], y as f64 + 0.5 - self.a[1]);
        let t = (ox * self.d[0] + oy * self.d[1]) / self.len;
        let k = (t * count as f64)
            .floor()
            .clamp(0.0, count.saturating_sub(1) as f64);
        s.passes(start + k as u64)
    }

    /// Inclusive pixel bounding box of the squares the rectangle touches.
    fn bbox(&self) -> [i64; 4] {
        let c = self.corners();
        let lo = |k: usize| c.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min);
        let hi = |k: usize| c.iter().map(|p| p[k]).fold(f64::NEG_INFINITY, f64::max);
        let fl = |v: f64| v.clamp(-4.0e6, 4.0e6).floor() as i64;
        [fl(lo(0)), fl(lo(1)), fl(hi(0)), fl(hi(1))]
    }
}

/// The area of the disc of `radius` centred at the origin inside the box
/// [x0, x1] × [y0, y1] (x0 ≤ x1, y0 ≤ y1), in closed form: the integral
/// over x of the overlap of [−h(x), h(x)] with [y0, y1], h = √(r² − x²).
pub fn disc_box_area(radius: f64, x0: f64, x1: f64, y0: f64, y1: f64) -> f64 {
    let r = radius;
    if r <= 0.0 {
        return 0.0;
    }
    let (a, b) = (x0.max(-r), x1.min(r));
    if a >= b {
        return 0.0;
    }
    // ∫ √(r² − x²) dx.
    let g = |x: f64| {
        let x = x.clamp(-r, r);
        (x * (r * r - x * x).max(0.0).sqrt() + r * r * (x / r).clamp(-1.0, 1.0).asin()) / 2.0
    };
    let hint = |lo: f64, hi: f64| if hi > lo { g(hi) - g(lo) } else { 0.0 };
    // ∫ over [a, b] of clamp(y, −h(x), h(x)).
    let f = |y: f64| {
        if y.abs() >= r {
            return y.signum() * (g(b) - g(a));
        }
        let xs = (r * r - y * y).sqrt();
        let inner = (b.min(xs) - a.max(-xs)).max(0.0);
        let outer = hint(a, b.min(-xs)) + hint(a.max(xs), b);
        y * inner + y.signum() * outer
    };
    (f(y1) - f(y0)).max(0.0)
}

/// A smooth point: a disc (GL 1.5 §3.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disc {
    /// Centre, window coordinates.
    pub centre: [f64; 2],
    /// Radius (half the size).
    pub radius: f64,
}

impl Disc {
    /// The area of pixel (x, y)'s square inside the disc.
    pub fn coverage(&self, x: i64, y: i64) -> f64 {
        let (ox, oy) = (x as f64 - self.centre[0], y as f64 - self.centre[1]);
        disc_box_area(self.radius, ox, ox + 1.0, oy, oy + 1.0).min(1.0)
    }

    fn bbox(&self) -> [i64; 4] {
        let fl = |v: f64| v.clamp(-4.0e6, 4.0e6).floor() as i64;
        let (c, r) = (self.centre, self.radius);
        // Squares touching the disc's interior.
        let hi = |v: f64| (v.clamp(-4.0e6, 4.0e6).ceil() as i64) - 1;
        [fl(c[0] - r), fl(c[1] - r), hi(c[0] + r), hi(c[1] + r)]
    }
}

/// The pixel square of an aliased point of integer `size` at window
/// position (x, y) (GL 1.5 §3.3: odd sizes centre on the point's pixel,
/// even ones on the nearest pixel corner): inclusive (x0, y0, x1, y1).
pub fn point_square(x: f32, y: f32, size: u32) -> [i64; 4] {
    let s = size.max(1) as f64;
    let lo = |v: f32| (v as f64 + 0.5 - s / 2.0).clamp(-4.0e6, 4.0e6).floor() as i64;
    let (x0, y0) = (lo(x), lo(y));
    [
        x0,
        y0,
        x0 + size.max(1) as i64 - 1,
        y0 + size.max(1) as i64 - 1,
    ]
}

/// What a record covers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    /// An aliased segment.
    Aliased(AliasedLine),
    /// A smooth segment.
    Smooth(SmoothLine),
    /// An aliased point: its bounding box is its square.
    Square,
    /// A smooth point.
    Disc(Disc),
}

impl Shape {
    /// The inclusive pixel bounding box of the shape.
    pub fn bbox(&self, square: [i64; 4]) -> [i64; 4] {
        match self {
            Shape::Aliased(l) => l.bbox(),
            Shape::Smooth(l) => l.bbox(),
            Shape::Square => square,
            Shape::Disc(d) => d.bbox(),
        }
    }
}

/// A set-up point or segment.
#[derive(Debug, Clone, Copy)]
pub struct Record {
    /// Bounding box (clipped to the raster bounds), plane origin, plane
    /// index, live varyings, facing; its edges are unused.
    pub header: TriangleHeader,
    /// What it covers.
    pub shape: Shape,
    /// How many triangles of the paired [`TriangleBatch`] come before it.
    pub tri_before: u32,
    /// A factor on the fragments' alpha (a point's fade), 1 for none.
    pub fade: f32,
}

/// Set-up points and segments in submission order with their planes, and
/// their bins (as [`TriangleBatch`] has them for triangles).
#[derive(Debug, Clone, Default)]
pub struct LineBatch {
    records: Vec<Record>,
    planes: Vec<Plane>,
    bin_start: Vec<u32>,
    bin_items: Vec<u32>,
    binned: Option<(u32, u32, usize)>,
}

/// The planes a record is interpolated with: depth, 1/w (or the constant 1
/// of an affine or point record), then the live varyings (over w where 1/w
/// is interpolated).
#[derive(Debug, Clone, Copy)]
pub struct RecordPlanes<'a> {
    /// Depth.
    pub z: Plane,
    /// 1/w.
    pub inv_w: Plane,
    /// The varyings.
    pub varyings: &'a [Plane],
}

impl LineBatch {
    /// Empties the batch, keeping its memory.
    pub fn clear(&mut self) {
        self.records.clear();
        self.planes.clear();
        self.binned = None;
    }

    /// How many records the batch holds.
    pub fn len(&self) -> usize {
        self.records.len()
    }

    /// Whether the batch is empty.
    pub fn is_empty(&self) -> bool {
        self.records.is_empty()
    }

    /// Record `n`.
    pub fn record(&self, n: usize) -> &Record {
        &self.records[n]
    }

    /// Appends a record covering `shape` (inclusive pixel box `square` for
    /// an aliased point) clipped to `bounds` (x0, y0, x1, y1, upper bounds
    /// exclusive), its planes given by `planes` (written into the arena
    /// from a plane origin `origin`: depth, 1/w, then `nvary` varyings).
    /// Returns whether it was kept (it touches the bounds).
    #[allow(clippy::too_many_arguments)]
    pub fn push(
        &mut self,
        shape: Shape,
        square: [i64; 4],
        bounds: [i32; 4],
        origin: [f64; 2],
        planes: impl IntoIterator<Item = Plane>,
        nvary: usize,
        tri_before: u32,
        fade: f32,
    ) -> bool {
        let b = shape.bbox(square);
        let bbox = [
            b[0].max(bounds[0] as i64),
            b[1].max(bounds[1] as i64),
            b[2].min(bounds[2] as i64 - 1),
            b[3].min(bounds[3] as i64 - 1),
        ];
        if bbox[0] > bbox[2] || bbox[1] > bbox[3] {
            return false;
        }
        let first = self.planes.len();
        self.planes.extend(planes);
        debug_assert_eq!(self.planes.len(), first + 2 + nvary);
        let nvary = nvary.min(MAX_VARYINGS);
        self.records.push(Record {
            header: TriangleHeader {
                edges: [Edge { a: 0, b: 0, c: 0 }; 3],
                bbox: bbox.map(|v| v as i32),
                origin,
                planes: u32::try_from(first).expect("batch plane arena under 2^32"),
                live: nvary as u8,
                facing: Facing::Ccw,
            },
            shape,
            tri_before,
            fade,
        });
        self.binned = None;
        true
    }

    /// Record `n`'s planes.
    pub fn planes_of(&self, n: usize) -> RecordPlanes<'_> {
        let h = &self.records[n].header;
        let first = h.planes as usize;
        let p = &self.planes[first..first + 2 + h.live as usize];
        RecordPlanes {
            z: p[0],
            inv_w: p[1],
            varyings: &p[2..],
        }
    }

    /// Bins the records into a `tiles_x` x `tiles_y` grid, unless they
    /// already are: an aliased segment into the tiles its fragments'
    /// band crosses, others into the tiles of their bounding box.
    pub fn bin(&mut self, tiles_x: u32, tiles_y: u32) {
        let key = (tiles_x, tiles_y, self.records.len());
        if self.binned == Some(key) {
            return;
        }
        let ntiles = (tiles_x * tiles_y) as usize;
        let start = &mut self.bin_start;
        start.clear();
        start.resize(ntiles + 1, 0);
        for r in &self.records {
            record_tiles(r, tiles_x, |t| start[t + 1] += 1);
        }
        for i in 1..=ntiles {
            start[i] += start[i - 1];
        }
        self.bin_items.clear();
        self.bin_items.resize(start[ntiles] as usize, 0);
        let items = &mut self.bin_items;
        for (n, r) in self.records.iter().enumerate() {
            record_tiles(r, tiles_x, |t| {
                items[start[t] as usize] = n as u32;
                start[t] += 1;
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
        self.binned == Some((tiles_x, tiles_y, self.records.len()))
    }

    /// The records binned into tile `t`, in submission order.
    pub fn bin_of(&self, t: usize) -> &[u32] {
        if self.binned.is_none() {
            return &[];
        }
        let (a, b) = (self.bin_start[t] as usize, self.bin_start[t + 1] as usize);
        &self.bin_items[a..b]
    }
}

/// Calls `f` with every tile (of a grid `tiles_x` across) record `r` may
/// have fragments in, each once, row by row for boxes.
fn record_tiles(r: &Record, tiles_x: u32, mut f: impl FnMut(usize)) {
    let [x0, y0, x1, y1] = r.header.bbox;
    let tile = TILE as i64;
    if let Shape::Aliased(l) = &r.shape {
        // Along the major axis, tile column by tile column (or row), the
        // minor range the fragments span there.
        let (mlo, mhi, nlo, nhi) = if l.x_major {
            (x0 as i64, x1 as i64, y0 as i64, y1 as i64)
        } else {
            (y0 as i64, y1 as i64, x0 as i64, x1 as i64)
        };
        let (mlo, mhi) = (mlo.max(l.lo), mhi.min(l.hi));
        if mlo > mhi {
            return;
        }
        for tm in mlo.div_euclid(tile)..=mhi.div_euclid(tile) {
            let (m0, m1) = ((tm * tile).max(mlo), (tm * tile + tile - 1).min(mhi));
            let (n0, n1) = (l.minor_at(m0), l.minor_at(m1));
            let lo = n0.min(n1).max(nlo);
            let hi = (n0.max(n1) + l.width as i64 - 1).min(nhi);
            if lo > hi {
                continue;
            }
            for tn in lo.div_euclid(tile)..=hi.div_euclid(tile) {
                let (tx, ty) = if l.x_major { (tm, tn) } else { (tn, tm) };
                f((ty as u32 * tiles_x + tx as u32) as usize);
            }
        }
        return;
    }
    let (tx0, tx1) = (x0 as u32 / TILE, x1 as u32 / TILE);
    let (ty0, ty1) = (y0 as u32 / TILE, y1 as u32 / TILE);
    for ty in ty0..=ty1 {
        for tx in tx0..=tx1 {
            f((ty * tiles_x + tx) as usize);
        }
    }
}

/// Signed distance inside clip plane `p` (0..6: w+x, w−x, w+y, w−y, w+z,
/// w−z).
#[inline]
fn distance(p: usize, v: &[f32; 4]) -> f32 {
    let [x, y, z, w] = *v;
    match p {
        0 => w + x,
        1 => w - x,
        2 => w + y,
        3 => w - y,
        4 => w + z,
        _ => w - z,
    }
}

/// Clips segment a → b to the view volume in clip space (GL 1.5 §2.12):
/// the part with −w ≤ x, y, z ≤ w, its new endpoints' varyings
/// interpolated at the clip points. `None` when nothing is left, when a
/// coordinate is not finite, or when an end would have w ≤ 0.
pub fn clip_segment(
    a: &ClipVertex,
    b: &ClipVertex,
    nvary: usize,
) -> Option<(ClipVertex, ClipVertex)> {
    clip_segment_with(a, b, &super::clip::UserPlanes::NONE, nvary)
}

/// [`clip_segment`] against the view volume and the user clip planes
/// `user` (GL 1.5 §2.11) at once: the parameter range the planes all keep.
pub fn clip_segment_with(
    a: &ClipVertex,
    b: &ClipVertex,
    user: &super::clip::UserPlanes,
    nvary: usize,
) -> Option<(ClipVertex, ClipVertex)> {
    if !a.position.iter().chain(&b.position).all(|c| c.is_finite()) {
        return None;
    }
    let (mut t0, mut t1) = (0.0f32, 1.0f32);
    let nuser = user.planes().len();
    for p in 0..6 + nuser {
        let (da, db) = if p < 6 {
            (distance(p, &a.position), distance(p, &b.position))
        } else {
            (
                user.distance(p - 6, &a.position),
                user.distance(p - 6, &b.position),
            )
        };
        if da < 0.0 && db < 0.0 {
            return None;
        }
        if da < 0.0 {
            t0 = t0.max(da / (da - db));
        } else if db < 0.0 {
            t1 = t1.min(da / (da - db));
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f32| -> ClipVertex {
        if t == 0.0 {
            return *a;
        }
        if t == 1.0 {
            return *b;
        }
        let mut v = *a;
        for k in 0..4 {
            v.position[k] = a.position[k] + t * (b.position[k] - a.position[k]);
        }
        for k in 0..nvary.min(MAX_VARYINGS) {
            v.varyings[k] = a.varyings[k] + t * (b.varyings[k] - a.varyings[k]);
        }
        v
    };
    let (p, q) = (at(t0), at(t1));
    (p.position[3] > 0.0 && q.position[3] > 0.0).then_some((p, q))
}

/// Bit of pixel (x, y) of a block (offsets 0..8) in the block's
/// quad-major order.
#[inline(always)]
fn bit(x: i64, y: i64) -> u64 {
    let q = (x / 2) + 4 * (y / 2);
    let i = (x & 1) + 2 * (y & 1);
    1u64 << (4 * q + i)
}

/// The region of a tile a record is drawn in: its bounding box, the raster
/// bounds and the tile, as [lo, hi) on both axes.
struct Region {
    lo: [i64; 2],
    hi: [i64; 2],
}

impl Region {
    /// The pixels of block (bx, by) inside the region.
    #[inline(always)]
    fn mask(&self, bx: i64, by: i64) -> u64 {
        if bx >= self.lo[0] && by >= self.lo[1] && bx + 8 <= self.hi[0] && by + 8 <= self.hi[1] {
            return u64::MAX;
        }
        let mut m = 0;
        for y in 0..8 {
            for x in 0..8 {
                let (px, py) = (bx + x, by + y);
                if px >= self.lo[0] && px < self.hi[0] && py >= self.lo[1] && py < self.hi[1] {
                    m |= bit(x, y);
                }
            }
        }
        m
    }
}

/// Shades the pixels `mask` of block (bx, by) of record `n` (its coverage,
/// when smooth, already in `block.coverage`).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn emit<S: BlockShader>(
    tile: &mut Tile,
    batch: &LineBatch,
    n: usize,
    region: &Region,
    (bx, by): (i64, i64),
    mut mask: u64,
    scaled: bool,
    depth: Option<DepthTest>,
    shader: &S,
    block: &mut Block,
) {
    mask &= region.mask(bx, by);
    if mask == 0 {
        return;
    }
    let rec = &batch.records[n];
    let planes = batch.planes_of(n);
    let tri = SetupTriangle {
        header: &rec.header,
        z: planes.z,
        inv_w: planes.inv_w,
        varyings: planes.varyings,
        nvary: rec.header.live as usize,
        slots: &super::setup::IDENTITY_SLOTS,
    };
    block.x = bx as u32;
    block.y = by as u32;
    block.facing = rec.header.facing;
    block.nvary = tri.nvary;
    let origin = BlockOrigin::new(&tri, bx as u32, by as u32);
    origin.interpolate_depth(&tri, block, groups_of(mask));
    if let Some(d) = depth {
        let base = block.tile_base(tile);
        mask = d.apply_block(&mut tile.depth, base, &block.z, mask);
        if mask == 0 {
            return;
        }
    }
    block.mask = mask;
    origin.interpolate_varyings(&tri, block, groups_of(mask));
    let fade = rec.fade;
    if scaled || fade != 1.0 {
        if !scaled {
            block.coverage = [1.0; 64];
        }
        if fade != 1.0 {
            for c in &mut block.coverage {
                *c *= fade;
            }
        }
        block.alpha_scale = true;
    }
    shader.shade(tile, block);
    block.alpha_scale = false;
}

/// Walks the blocks of record `n` inside `tile`.
#[inline(always)]
fn raster_record<S: BlockShader>(
    tile: &mut Tile,
    batch: &LineBatch,
    n: usize,
    bounds: [i32; 4],
    depth: Option<DepthTest>,
    shader: &S,
    block: &mut Block,
) {
    let rec = &batch.records[n];
    let b = rec.header.bbox;
    let region = Region {
        lo: [
            (b[0].max(bounds[0]) as i64).max(tile.x0 as i64),
            (b[1].max(bounds[1]) as i64).max(tile.y0 as i64),
        ],
        hi: [
            ((b[2] + 1).min(bounds[2]) as i64).min((tile.x0 + tile.width) as i64),
            ((b[3] + 1).min(bounds[3]) as i64).min((tile.y0 + tile.height) as i64),
        ],
    };
    if region.lo[0] >= region.hi[0] || region.lo[1] >= region.hi[1] {
        return;
    }
    let blk = BLOCK as i64;
    let first = |v: i64| v.div_euclid(blk) * blk;
    match &rec.shape {
        Shape::Aliased(l) => {
            // Block column by block column along the major axis (rows for
            // a y-major segment): each column's fragment, then the blocks
            // across that its run of `width` fragments touches.
            let (ma, mb, na, nb) = if l.x_major {
                (region.lo[0], region.hi[0], region.lo[1], region.hi[1])
            } else {
                (region.lo[1], region.hi[1], region.lo[0], region.hi[0])
            };
            let (mlo, mhi) = (ma.max(l.lo), (mb - 1).min(l.hi));
            if mlo > mhi {
                return;
            }
            let w = l.width as i64;
            let mut m0 = first(mlo);
            while m0 <= mhi {
                let mut minor = [i64::MIN; 8];
                let (mut nlo, mut nhi) = (i64::MAX, i64::MIN);
                for (k, slot) in minor.iter_mut().enumerate() {
                    let m = m0 + k as i64;
                    if m < mlo || m > mhi || !l.stippled_in(m) {
                        continue;
                    }
                    let n = l.minor_at(m);
                    *slot = n;
                    nlo = nlo.min(n);
                    nhi = nhi.max(n + w - 1);
                }
                let (nlo, nhi) = (nlo.max(na), nhi.min(nb - 1));
                if nlo <= nhi {
                    let mut n0 = first(nlo);
                    while n0 <= nhi {
                        let mut mask = 0u64;
                        for (k, &n) in minor.iter().enumerate() {
                            if n == i64::MIN {
                                continue;
                            }
                            let (r0, r1) = ((n - n0).max(0), (n + w - 1 - n0).min(7));
                            for r in r0..=r1 {
                                mask |= if l.x_major {
                                    bit(k as i64, r)
                                } else {
                                    bit(r, k as i64)
                                };
                            }
                        }
                        if mask != 0 {
                            let (bx, by) = if l.x_major { (m0, n0) } else { (n0, m0) };
                            emit(
                                tile,
                                batch,
                                n,
                                &region,
                                (bx, by),
                                mask,
                                false,
                                depth,
                                shader,
                                block,
                            );
                        }
                        n0 += blk;
                    }
                }
                m0 += blk;
            }
        }
        Shape::Square => {
            let mut by = first(region.lo[1]);
            while by < region.hi[1] {
                let mut bx = first(region.lo[0]);
                while bx < region.hi[0] {
                    emit(
                        tile,
                        batch,
                        n,
                        &region,
                        (bx, by),
                        u64::MAX,
                        false,
                        depth,
                        shader,
                        block,
                    );
                    bx += blk;
                }
                by += blk;
            }
        }
        Shape::Smooth(_) | Shape::Disc(_) => {
            let mut by = first(region.lo[1]);
            while by < region.hi[1] {
                let mut bx = first(region.lo[0]);
                while bx < region.hi[0] {
                    let mut mask = 0u64;
                    for y in 0..8 {
                        for x in 0..8 {
                            let (px, py) = (bx + x, by + y);
                            let c = match &rec.shape {
                                Shape::Smooth(l) if l.stippled_in(px, py) => l.coverage(px, py),
                                Shape::Disc(d) => d.coverage(px, py),
                                _ => 0.0,
                            };
                            let b = bit(x, y);
                            block.coverage[b.trailing_zeros() as usize] = c as f32;
                            if c > 0.0 {
                                mask |= b;
                            }
                        }
                    }
                    if mask != 0 {
                        emit(
                            tile,
                            batch,
                            n,
                            &region,
                            (bx, by),
                            mask,
                            true,
                            depth,
                            shader,
                            block,
                        );
                    }
                    bx += blk;
                }
                by += blk;
            }
        }
    }
}

/// Every triangle of `tris` and record of `lines` binned into tile `t`,
/// in submission order: before each record, the triangles that came
/// before it.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn tile_mixed<T: BlockShader, S: BlockShader>(
    tile: &mut Tile,
    t: usize,
    tris: &TriangleBatch,
    lines: &LineBatch,
    bounds: [i32; 4],
    depth: Option<DepthTest>,
    tri_shader: &T,
    shader: &S,
    block: &mut Block,
) {
    let (td, ts) = tri_shader.touches_depth_stencil();
    let (d, st) = shader.touches_depth_stencil();
    tile.flush_clear_for(td || d || depth.is_some(), ts || st);
    let tri_z = td || depth.is_some();
    let tb = tris.bin_of(t);
    let mut ti = 0;
    for &n in lines.bin_of(t) {
        let before = lines.records[n as usize].tri_before;
        while ti < tb.len() && tb[ti] < before {
            let tri = tris.triangle(tb[ti] as usize);
            raster_blocks(tile, &tri, bounds, depth, tri_z, tri_shader, block);
            ti += 1;
        }
        raster_record(tile, lines, n as usize, bounds, depth, shader, block);
    }
    for &k in &tb[ti..] {
        let tri = tris.triangle(k as usize);
        raster_blocks(tile, &tri, bounds, depth, tri_z, tri_shader, block);
    }
}

/// Rasterizes the triangles of `tris` and the points and segments of
/// `lines` in their merged submission order into `fb`, within `bounds`
/// (as [`super::rasterize`]). Triangles are shaded by `tri_shader`, points
/// and segments by `shader` (the same fragment stage, or a polygon
/// stipple in front of it for triangles). With `depth`, the depth test
/// runs before shading. `isa` selects the block loops' instruction set;
/// every choice gives the same image.
#[allow(clippy::too_many_arguments)]
pub fn rasterize_mixed<T: BlockShader, S: BlockShader>(
    fb: &mut Framebuffer,
    tris: &mut TriangleBatch,
    lines: &mut LineBatch,
    bounds: [i32; 4],
    depth: Option<DepthTest>,
    tri_shader: &T,
    shader: &S,
    isa: Isa,
) {
    let isa = if isa.is_supported() {
        isa
    } else {
        Isa::Baseline
    };
    if tris.is_empty() && lines.is_empty() {
        return;
    }
    let tiles_x = fb.tiles_x();
    let tiles_y = fb.tiles().len() as u32 / tiles_x;
    tris.bin(tiles_x, tiles_y);
    lines.bin(tiles_x, tiles_y);
    let (tris, lines) = (&*tris, &*lines);
    fb.tiles_mut_deferred()
        .par_iter_mut()
        .enumerate()
        .with_max_len(tiles_per_task())
        .for_each(|(t, tile)| {
            if tris.bin_of(t).is_empty() && lines.bin_of(t).is_empty() {
                return;
            }
            with_block(|b| {
                #[cfg(target_arch = "x86_64")]
                {
                    #[allow(clippy::too_many_arguments)]
                    #[target_feature(enable = "avx2")]
                    fn avx2<T: BlockShader, S: BlockShader>(
                        tile: &mut Tile,
                        t: usize,
                        tris: &TriangleBatch,
                        lines: &LineBatch,
                        bounds: [i32; 4],
                        depth: Option<DepthTest>,
                        ts: &T,
                        s: &S,
                        b: &mut Block,
                    ) {
                        tile_mixed(tile, t, tris, lines, bounds, depth, ts, s, b)
                    }
                    #[allow(clippy::too_many_arguments)]
                    #[target_feature(enable = "avx512f,avx512bw,avx512vl,avx512dq,avx2")]
                    fn avx512<T: BlockShader, S: BlockShader>(
                        tile: &mut Tile,
                        t: usize,
                        tris: &TriangleBatch,
                        lines: &LineBatch,
                        bounds: [i32; 4],
                        depth: Option<DepthTest>,
                        ts: &T,
                        s: &S,
                        b: &mut Block,
                    ) {
                        tile_mixed(tile, t, tris, lines, bounds, depth, ts, s, b)
                    }
                    match isa {
                        // SAFETY: `isa` is supported by the CPU (checked above).
                        Isa::Avx512 => unsafe {
                            avx512(tile, t, tris, lines, bounds, depth, tri_shader, shader, b)
                        },
                        // SAFETY: as above.
                        Isa::Avx2 => unsafe {
                            avx2(tile, t, tris, lines, bounds, depth, tri_shader, shader, b)
                        },
                        Isa::Baseline => {
                            tile_mixed(tile, t, tris, lines, bounds, depth, tri_shader, shader, b)
                        }
                    }
                }
                #[cfg(not(target_arch = "x86_64"))]
                {
                    let _ = isa;
                    tile_mixed(tile, t, tris, lines, bounds, depth, tri_shader, shader, b)
                }
            })
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The diamond-exit rule evaluated directly (GL 1.5 §3.4.1): fragment
    /// f is produced when the segment from a′ to b′ meets the open diamond
    /// |x − x_f| + |y − y_f| < ½ and b′ is not inside it, a′ and b′ being
    /// a and b moved by (ε, ε²) with a small ε (the coordinates are on the
    /// 1/256 grid, far coarser than ε).
    fn diamond_exit(a: [f64; 2], b: [f64; 2], fx: i64, fy: i64) -> bool {
        let eps = 1.0 / (1u64 << 20) as f64;
        let pa = [a[0] + eps, a[1] + eps * eps];
        let pb = [b[0] + eps, b[1] + eps * eps];
        let (cx, cy) = (fx as f64 + 0.5, fy as f64 + 0.5);
        let f = |t: f64| {
            let x = pa[0] + t * (pb[0] - pa[0]);
            let y = pa[1] + t * (pb[1] - pa[1]);
            (x - cx).abs() + (y - cy).abs()
        };
        // The minimum of a convex piecewise-linear function of t: at the
        // ends or where x = cx or y = cy.
        let mut ts = vec![0.0, 1.0];
        if pb[0] != pa[0] {
            ts.push((cx - pa[0]) / (pb[0] - pa[0]));
        }
        if pb[1] != pa[1] {
            ts.push((cy - pa[1]) / (pb[1] - pa[1]));
        }
        let min = ts
            .into_iter()
            .filter(|t| (0.0..=1.0).contains(t))
            .map(f)
            .fold(f64::INFINITY, f64::min);
        min < 0.5 && f(1.0) >= 0.5
    }

    fn fragments(a: [f32; 2], b: [f32; 2]) -> Vec<(i64, i64)> {
        let Some(l) = AliasedLine::new(a, b, 1, None, 0) else {
            return Vec::new();
        };
        let mut out: Vec<(i64, i64)> = (l.lo..=l.hi)
            .map(|m| {
                let n = l.minor_at(m);
                if l.x_major {
                    (m, n)
                } else {
                    (n, m)
                }
            })
            .collect();
        out.sort();
        out
    }

    fn reference(a: [f32; 2], b: [f32; 2]) -> Vec<(i64, i64)> {
        let q = |v: f32| (v * 256.0).round() as f64 / 256.0;
        let (a2, b2) = ([q(a[0]), q(a[1])], [q(b[0]), q(b[1])]);
        let mut out = Vec::new();
        let (x0, x1) = (
            a2[0].min(b2[0]).floor() as i64 - 2,
            a2[0].max(b2[0]).ceil() as i64 + 2,
        );
        let (y0, y1) = (
            a2[1].min(b2[1]).floor() as i64 - 2,
            a2[1].max(b2[1]).ceil() as i64 + 2,
        );
        for y in y0..=y1 {
            for x in x0..=x1 {
                if diamond_exit(a2, b2, x, y) {
                    out.push((x, y));
                }
            }
        }
        out.sort();
        out
    }

    #[test]
    fn fixed_point_rule_matches_the_diamonds() {
        // Random segments on the sub-pixel grid, many on ties.
        let mut s = 0x1234_5678u64;
        let mut rnd = |k: u64| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            s % k
        };
        for i in 0..20000 {
            let grid = if i % 3 == 0 {
                2
            } else if i % 3 == 1 {
                8
            } else {
                256
            };
            let mut c = || (rnd(12 * grid) as f32) / grid as f32;
            let (a, b) = ([c(), c()], [c(), c()]);
            assert_eq!(fragments(a, b), reference(a, b), "{a:?} → {b:?}");
        }
    }

    #[test]
    fn disc_area_closed_form() {
        // The whole disc, a half, a quarter.
        let r = 1.7;
        let full = std::f64::consts::PI * r * r;
        assert!((disc_box_area(r, -5.0, 5.0, -5.0, 5.0) - full).abs() < 1e-12);
        assert!((disc_box_area(r, 0.0, 5.0, -5.0, 5.0) - full / 2.0).abs() < 1e-12);
        assert!((disc_box_area(r, -5.0, 0.0, 0.0, 5.0) - full / 4.0).abs() < 1e-12);
        // Against a fine grid.
        let (x0, x1, y0, y1) = (0.3, 1.3, -1.2, -0.2);
        let n = 2000;
        let mut hits = 0;
        for i in 0..n {
            for j in 0..n {
                let x = x0 + (i as f64 + 0.5) / n as f64;
                let y = y0 + (j as f64 + 0.5) / n as f64;
                hits += (x * x + y * y < r * r) as u32;
            }
        }
        let grid = hits as f64 / (n * n) as f64;
        assert!((disc_box_area(r, x0, x1, y0, y1) - grid).abs() < 1e-3);
    }
}
