//! Tile binning and block traversal.
//!
//! Each triangle is binned into the framebuffer tiles its bounding box
//! touches; the tiles are then rasterized in parallel, one thread per tile,
//! each walking its triangles in submission order. Within a tile a triangle
//! is walked in 8x8 [`Block`]s: coverage, early depth and interpolation are
//! done for a whole block, which then goes to the fragment stage (a
//! [`BlockShader`]) in one call. Every value a pixel gets is a function of
//! that pixel and its triangle alone (planes are evaluated at each block
//! from the triangle's plane equations, never accumulated across blocks),
//! so the image is bit-identical for any number of threads.

use super::depth::DepthTest;
use super::setup::{Facing, Plane, SetupTriangle, TriangleBatch};
use super::{MAX_VARYINGS, SUBPIXEL_BITS};
use crate::cpu::Isa;
use crate::framebuffer::{Framebuffer, Tile};
use rayon::prelude::*;

/// Side of a block in pixels.
pub const BLOCK: u32 = 8;

/// Pixels in a block.
pub const BLOCK_PIXELS: usize = (BLOCK * BLOCK) as usize;

/// 2x2 quads in a block.
pub const BLOCK_QUADS: usize = BLOCK_PIXELS / 4;

// The rasterizer's block is the framebuffer's storage block: a block's
// pixels are 64 consecutive values of its tile, in the block's lane order.
const _: () = assert!(BLOCK == crate::framebuffer::BLOCK);

/// x offset within its block of pixel `p` (quad-major order: pixel p is
/// pixel `p % 4` of quad `p / 4`; quad q is at (2·(q % 4), 2·(q / 4));
/// pixel i of a quad at (i & 1, i >> 1)).
#[inline]
pub const fn pixel_x(p: usize) -> u32 {
    let q = p / 4;
    (2 * (q % 4) + (p & 1)) as u32
}

/// y offset within its block of pixel `p` (see [`pixel_x`]).
#[inline]
pub const fn pixel_y(p: usize) -> u32 {
    let q = p / 4;
    (2 * (q / 4) + ((p >> 1) & 1)) as u32
}

/// [`pixel_x`] of every pixel, as floats.
const PX: [f32; BLOCK_PIXELS] = {
    let mut o = [0.0; BLOCK_PIXELS];
    let mut p = 0;
    while p < BLOCK_PIXELS {
        o[p] = pixel_x(p) as f32;
        p += 1;
    }
    o
};

/// [`pixel_y`] of every pixel, as floats.
const PY: [f32; BLOCK_PIXELS] = {
    let mut o = [0.0; BLOCK_PIXELS];
    let mut p = 0;
    while p < BLOCK_PIXELS {
        o[p] = pixel_y(p) as f32;
        p += 1;
    }
    o
};

/// An 8x8 block of one triangle, as the rasterizer hands it to the
/// fragment stage: which pixels are covered, and every pixel's depth and
/// varyings, structure-of-arrays in quad-major order (see [`pixel_x`]), so
/// the four pixels of each 2x2 quad are adjacent lanes and a quad's
/// screen-space differences are always at hand.
///
/// Only quads with a covered pixel carry values; the others are stale.
/// All four pixels of a live quad carry values, covered or not.
#[derive(Clone)]
pub struct Block {
    /// Window x of the block's lower-left pixel.
    pub x: u32,
    /// Window y of the block's lower-left pixel.
    pub y: u32,
    /// Bit p set when pixel p is covered (and passed the early depth test).
    pub mask: u64,
    /// Window depth per pixel.
    pub z: [f32; BLOCK_PIXELS],
    /// Interpolated varyings, `varyings[k][p]` for varying k at pixel p.
    pub varyings: [[f32; BLOCK_PIXELS]; MAX_VARYINGS],
    /// How many varyings are live.
    pub nvary: usize,
    /// The triangle's winding.
    pub facing: Facing,
    /// Lanes the shader may use as it likes while it shades the block (its
    /// texture coordinates and texels): kept with the block so that they
    /// are neither allocated nor cleared per block. The rasterizer never
    /// reads them.
    pub scratch: [[f32; BLOCK_PIXELS]; SCRATCH_LANES],
    /// Whether the fragment stage multiplies each pixel's alpha by
    /// [`Block::coverage`] after texturing (GL 1.5 §3.12: smooth points
    /// and lines); the rasterizer of triangles leaves it off.
    pub alpha_scale: bool,
    /// Per-pixel coverage (and point fade) read when `alpha_scale` is on.
    pub coverage: [f32; BLOCK_PIXELS],
}

/// Arrays of lanes in [`Block::scratch`]: two, and one per varying (room
/// for a shader's coordinates, a texel per texture unit and a copy of the
/// colour).
pub const SCRATCH_LANES: usize = 2 + MAX_VARYINGS;

impl Block {
    pub(crate) fn new(facing: Facing, nvary: usize) -> Block {
        Block {
            x: 0,
            y: 0,
            mask: 0,
            z: [0.0; BLOCK_PIXELS],
            varyings: [[0.0; BLOCK_PIXELS]; MAX_VARYINGS],
            nvary,
            facing,
            scratch: [[0.0; BLOCK_PIXELS]; SCRATCH_LANES],
            alpha_scale: false,
            coverage: [1.0; BLOCK_PIXELS],
        }
    }

    /// Bit q set when quad q has a covered pixel.
    #[inline]
    pub fn live_quads(&self) -> u16 {
        // Every 4th bit, gathered by folding: each step halves the number
        // of runs, doubling their length (1 bit per nibble, 2 per byte, 4
        // per 16 bits, 8 per 32, 16).
        let m = live_quads(self.mask) & 0x1111_1111_1111_1111;
        let m = (m | (m >> 3)) & 0x0303_0303_0303_0303;
        let m = (m | (m >> 6)) & 0x000F_000F_000F_000F;
        let m = (m | (m >> 12)) & 0x0000_00FF_0000_00FF;
        (m | (m >> 24)) as u16
    }

    /// The index in `tile`'s buffers of the block's lower-left pixel; pixel
    /// p is at this plus p (tiles store blocks in lane order).
    #[inline]
    pub fn tile_base(&self, tile: &Tile) -> usize {
        tile.index(self.x, self.y)
    }

    /// The 4 values of quad `q` in a per-pixel array.
    #[inline]
    pub fn quad_of(values: &[f32; BLOCK_PIXELS], q: usize) -> &[f32; 4] {
        values[4 * q..4 * q + 4].try_into().expect("4 lanes")
    }
}

/// Lanes in a group: four quads, sixteen pixels (one AVX-512 register of
/// f32). The block's loops skip whole groups without a covered pixel, so
/// small triangles cost a quarter block, not a whole one.
pub const GROUP: usize = 16;

/// Bit g set when group g (pixels 16g..16g + 16) of a block has a bit in
/// `mask`.
#[inline]
pub fn groups_of(mask: u64) -> u8 {
    let mut g = 0u8;
    for k in 0..BLOCK_PIXELS / GROUP {
        g |= (((mask >> (GROUP * k)) & 0xFFFF != 0) as u8) << k;
    }
    g
}

/// Every group of a block.
pub const ALL_GROUPS: u8 = (1 << (BLOCK_PIXELS / GROUP)) - 1;

/// Group g of a block's lanes, as a fixed-size array (so that loops over
/// it vectorise without bounds checks).
#[inline(always)]
pub fn group(lanes: &[f32; BLOCK_PIXELS], g: usize) -> &[f32; GROUP] {
    lanes[g * GROUP..g * GROUP + GROUP]
        .try_into()
        .expect("a group of lanes")
}

/// [`group`], mutable.
#[inline(always)]
pub fn group_mut(lanes: &mut [f32; BLOCK_PIXELS], g: usize) -> &mut [f32; GROUP] {
    (&mut lanes[g * GROUP..g * GROUP + GROUP])
        .try_into()
        .expect("a group of lanes")
}

/// The indices of the set bits of a mask (of pixels, quads or groups),
/// lowest first.
#[derive(Debug, Clone, Copy)]
pub struct Bits(pub u64);

impl Iterator for Bits {
    type Item = usize;
    #[inline]
    fn next(&mut self) -> Option<usize> {
        if self.0 == 0 {
            return None;
        }
        let i = self.0.trailing_zeros() as usize;
        self.0 &= self.0 - 1;
        Some(i)
    }
}

/// Bit mask of the 4 pixels of each quad whose quad has a bit in `mask`.
#[inline]
pub fn live_quads(mask: u64) -> u64 {
    // Fold each nibble onto its lowest bit, then spread back.
    let m = mask | (mask >> 1);
    let m = (m | (m >> 2)) & 0x1111_1111_1111_1111;
    m * 0xF
}

/// What runs for each block with covered pixels: the fragment stage.
pub trait BlockShader: Sync {
    /// Shades the covered pixels of `block` into `tile`. The shader may
    /// overwrite the block's varyings (they are not used again) and use
    /// its scratch lanes.
    fn shade(&self, tile: &mut Tile, block: &mut Block);

    /// Whether shading reads or writes the depth buffer, and the stencil
    /// buffer (a late depth test, the stencil test): the rasterizer then
    /// writes a tile's deferred clear of that buffer before it draws
    /// ([`Tile::flush_clear_for`]). Conservatively both, unless a shader
    /// says otherwise.
    fn touches_depth_stencil(&self) -> (bool, bool) {
        (true, true)
    }
}

/// Rasterizes the triangles of `batches`, in order (batch by batch, each
/// in its submission order), into `fb`, clipped to `bounds` (x0, y0, x1,
/// y1, upper bounds exclusive, within the framebuffer). With `depth`, the
/// depth test runs before the shader (early depth) and only passing pixels
/// are shaded. Batches not yet binned for `fb`'s tiles are binned here.
///
/// `isa` selects the instruction set the block loops run in (see
/// [`Isa`]); it must be one the CPU supports, and every choice gives the
/// same image.
pub fn rasterize<S: BlockShader>(
    fb: &mut Framebuffer,
    batches: &mut [TriangleBatch],
    bounds: [i32; 4],
    depth: Option<DepthTest>,
    shader: &S,
    isa: Isa,
) {
    let isa = if isa.is_supported() {
        isa
    } else {
        Isa::Baseline
    };
    if batches.iter().all(TriangleBatch::is_empty) {
        return;
    }
    let tiles_x = fb.tiles_x();
    let tiles_y = fb.tiles().len() as u32 / tiles_x;
    if batches.iter().any(|b| !b.is_binned(tiles_x, tiles_y)) {
        batches.par_iter_mut().for_each(|b| b.bin(tiles_x, tiles_y));
    }
    let batches = &*batches;
    fb.tiles_mut_deferred()
        .par_iter_mut()
        .enumerate()
        .with_max_len(tiles_per_task())
        .for_each(|(t, tile)| {
            if batches.iter().all(|b| b.bin_of(t).is_empty()) {
                return;
            }
            with_block(|block| raster_tile(isa, tile, t, batches, bounds, depth, shader, block));
        });
}

thread_local! {
    /// Each thread's block for [`rasterize`], made (and zeroed) once per
    /// thread rather than once per tile: its lanes are written before they
    /// are read.
    static THREAD_BLOCK: std::cell::RefCell<Option<Box<Block>>> = const { std::cell::RefCell::new(None) };
}

/// The most tiles a parallel task of the rasterizer takes: one, with more
/// than one thread. A draw's work is often in a few neighbouring tiles (a
/// strip of a mesh, a small object), which rayon's default splitting would
/// hand to one thread as one run.
pub(crate) fn tiles_per_task() -> usize {
    if rayon::current_num_threads() > 1 {
        1
    } else {
        usize::MAX
    }
}

/// Runs `f` with this thread's block (a new one should it be in use).
pub(crate) fn with_block(f: impl FnOnce(&mut Block)) {
    THREAD_BLOCK.with(|cell| match cell.try_borrow_mut() {
        Ok(mut slot) => f(slot.get_or_insert_with(|| Box::new(Block::new(Facing::Ccw, 0)))),
        Err(_) => f(&mut Block::new(Facing::Ccw, 0)),
    })
}

/// Every triangle binned into tile `t`, in order.
#[inline(always)]
fn tile_triangles<S: BlockShader>(
    tile: &mut Tile,
    t: usize,
    batches: &[TriangleBatch],
    bounds: [i32; 4],
    depth: Option<DepthTest>,
    shader: &S,
    block: &mut Block,
) {
    // A deferred glClear is written now, into the tile about to be drawn
    // (and so in cache), with the tile's instruction set.
    let (d, st) = shader.touches_depth_stencil();
    let needs_z = d || depth.is_some();
    tile.flush_clear_for(needs_z, st);
    for batch in batches {
        for &n in batch.bin_of(t) {
            let tri = batch.triangle(n as usize);
            raster_blocks(tile, &tri, bounds, depth, needs_z, shader, block);
        }
    }
}

/// The coverage of one block by one edge function whose value at the
/// block's lower-left pixel centre is `e0` and whose per-pixel steps are
/// `sx`, `sy`: bit p set when E ≥ 0 at pixel p. For an edge that crosses
/// the block: E changes sign inside it, so |E| ≤ 7·(|sx| + |sy|) < 2^42
/// everywhere in it (snapped coordinates are within ±2^29, steps within
/// ±2^38), and the sums are exact in f64 (integers below 2^53), where they
/// run as lanes of multiplies rather than 64-bit integer multiplies.
#[inline(always)]
fn edge_mask(e0: i64, sx: i64, sy: i64) -> u64 {
    debug_assert!(e0.unsigned_abs() < 1 << 45);
    let (e0, sx, sy) = (e0 as f64, sx as f64, sy as f64);
    let mut m = 0u64;
    for p in 0..BLOCK_PIXELS {
        let e = e0 + sx * PX[p] as f64 + sy * PY[p] as f64;
        m |= ((e >= 0.0) as u64) << p;
    }
    m
}

/// The pixels of a block at (bx, by) inside [lo, hi) on both axes.
#[inline(always)]
fn range_mask(bx: u32, by: u32, lo: [u32; 2], hi: [u32; 2]) -> u64 {
    let mut m = 0u64;
    for p in 0..BLOCK_PIXELS {
        let (x, y) = (bx + pixel_x(p), by + pixel_y(p));
        let inside = x >= lo[0] && x < hi[0] && y >= lo[1] && y < hi[1];
        m |= (inside as u64) << p;
    }
    m
}

/// Tile `t`'s triangles ([`tile_triangles`], and with it
/// [`raster_blocks`]) compiled for `isa`, chosen once per tile.
#[allow(clippy::too_many_arguments)]
fn raster_tile<S: BlockShader>(
    isa: Isa,
    tile: &mut Tile,
    t: usize,
    batches: &[TriangleBatch],
    bounds: [i32; 4],
    depth: Option<DepthTest>,
    shader: &S,
    block: &mut Block,
) {
    #[cfg(target_arch = "x86_64")]
    {
        #[target_feature(enable = "avx2")]
        fn avx2<S: BlockShader>(
            tile: &mut Tile,
            t: usize,
            batches: &[TriangleBatch],
            bounds: [i32; 4],
            depth: Option<DepthTest>,
            shader: &S,
            block: &mut Block,
        ) {
            tile_triangles(tile, t, batches, bounds, depth, shader, block)
        }
        #[target_feature(enable = "avx512f,avx512bw,avx512vl,avx512dq,avx2")]
        fn avx512<S: BlockShader>(
            tile: &mut Tile,
            t: usize,
            batches: &[TriangleBatch],
            bounds: [i32; 4],
            depth: Option<DepthTest>,
            shader: &S,
            block: &mut Block,
        ) {
            tile_triangles(tile, t, batches, bounds, depth, shader, block)
        }
        match isa {
            // SAFETY: `rasterize` only passes an Isa the CPU supports, so
            // the enabled target features are present.
            Isa::Avx512 => unsafe { avx512(tile, t, batches, bounds, depth, shader, block) },
            // SAFETY: as above.
            Isa::Avx2 => unsafe { avx2(tile, t, batches, bounds, depth, shader, block) },
            Isa::Baseline => tile_triangles(tile, t, batches, bounds, depth, shader, block),
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        let _ = isa;
        tile_triangles(tile, t, batches, bounds, depth, shader, block)
    }
}

/// Walks the blocks of one triangle inside one tile.
///
/// A block that one edge leaves wholly outside is skipped, a block inside
/// all three edges is covered without per-pixel tests, and only blocks on
/// an edge test their pixels. Edge values are exact integers, so the
/// coverage is the same as testing every pixel centre.
///
/// The block's depths are interpolated only with `needs_z`: when there is
/// an early `depth` test or the shader reads them (its late depth or
/// stencil test, [`BlockShader::touches_depth_stencil`]).
#[inline(always)]
pub(crate) fn raster_blocks<S: BlockShader>(
    tile: &mut Tile,
    tri: &SetupTriangle,
    bounds: [i32; 4],
    depth: Option<DepthTest>,
    needs_z: bool,
    shader: &S,
    block: &mut Block,
) {
    let lo_x = (tri.bbox[0].max(bounds[0]) as u32).max(tile.x0);
    let lo_y = (tri.bbox[1].max(bounds[1]) as u32).max(tile.y0);
    let hi_x = ((tri.bbox[2] + 1).min(bounds[2]) as u32).min(tile.x0 + tile.width);
    let hi_y = ((tri.bbox[3] + 1).min(bounds[3]) as u32).min(tile.y0 + tile.height);
    if lo_x >= hi_x || lo_y >= hi_y {
        return;
    }
    block.facing = tri.facing;
    block.nvary = tri.nvary;
    let one = 1i64 << SUBPIXEL_BITS;
    let half = one / 2;
    let edges = tri.edges;
    // Per-pixel steps of each edge function along x and y.
    let sx = edges.map(|e| e.a * one);
    let sy = edges.map(|e| e.b * one);
    let span = (BLOCK - 1) as i64;
    // The lowest and highest values of each edge over a block, relative to
    // its first pixel: the same for every block of the triangle.
    let lo_off: [i64; 3] = std::array::from_fn(|k| (sx[k] * span).min(0) + (sy[k] * span).min(0));
    let hi_off: [i64; 3] = std::array::from_fn(|k| (sx[k] * span).max(0) + (sy[k] * span).max(0));
    // Pixels outside the triangle's bounding box fail its edge tests; only
    // the raster bounds (scissor, framebuffer) and the tile need a mask.
    let clip_lo = [
        (bounds[0].max(0) as u32).max(tile.x0),
        (bounds[1].max(0) as u32).max(tile.y0),
    ];
    let clip_hi = [
        (bounds[2].max(0) as u32).min(tile.x0 + tile.width),
        (bounds[3].max(0) as u32).min(tile.y0 + tile.height),
    ];
    let bx0 = lo_x - (lo_x - tile.x0) % BLOCK;
    let by0 = lo_y - (lo_y - tile.y0) % BLOCK;
    let step = BLOCK as i64;
    // Plain loops over the block rows and columns (`step_by` costs more
    // than the body of a small triangle's loop).
    let mut next_by = by0;
    while next_by < hi_y {
        let by = next_by;
        next_by += BLOCK;
        // Edge values at the row's first block, stepped exactly (integers)
        // from block to block.
        let (cx, cy) = (bx0 as i64 * one + half, by as i64 * one + half);
        let mut e0: [i64; 3] = std::array::from_fn(|k| edges[k].at(cx, cy));
        let mut next_bx = bx0;
        while next_bx < hi_x {
            let bx = next_bx;
            next_bx += BLOCK;
            let e = e0;
            for k in 0..3 {
                e0[k] += sx[k] * step;
            }
            let mut outside = false;
            let mut mask = u64::MAX;
            for k in 0..3 {
                let lo = e[k] + lo_off[k];
                let hi = e[k] + hi_off[k];
                outside |= hi < 0;
                // An edge the block lies wholly inside adds no test.
                if lo < 0 && hi >= 0 {
                    mask &= edge_mask(e[k], sx[k], sy[k]);
                }
            }
            if outside {
                continue;
            }
            let in_range = bx >= clip_lo[0]
                && by >= clip_lo[1]
                && bx + BLOCK <= clip_hi[0]
                && by + BLOCK <= clip_hi[1];
            if !in_range {
                mask &= range_mask(bx, by, clip_lo, clip_hi);
            }
            if mask == 0 {
                continue;
            }
            block.x = bx;
            block.y = by;
            let origin = BlockOrigin::new(tri, bx, by);
            if needs_z {
                origin.interpolate_depth(tri, block, groups_of(mask));
            }
            if let Some(d) = depth {
                let base = block.tile_base(tile);
                mask = d.apply_block(&mut tile.depth, base, &block.z, mask);
                if mask == 0 {
                    continue;
                }
            }
            block.mask = mask;
            origin.interpolate_varyings(tri, block, groups_of(mask));
            shader.shade(tile, block);
        }
    }
}

/// A block's position relative to its triangle's plane equations.
///
/// Each plane is evaluated in f64 at the block's lower-left pixel centre
/// and stepped from there in f32 by whole pixels (at most 7): the f32
/// error is then relative to the value near the pixel, not to the value
/// at the triangle's reference vertex, which can be far larger (near the
/// horizon, 1/w and the varyings over w shrink towards zero across the
/// triangle and would otherwise lose their digits to cancellation).
pub(crate) struct BlockOrigin {
    ox: f64,
    oy: f64,
}

impl BlockOrigin {
    #[inline(always)]
    pub(crate) fn new(tri: &SetupTriangle, bx: u32, by: u32) -> BlockOrigin {
        BlockOrigin {
            ox: bx as f64 + 0.5 - tri.origin[0],
            oy: by as f64 + 0.5 - tri.origin[1],
        }
    }

    /// The plane at every pixel of the block, in f32.
    #[inline(always)]
    fn eval(&self, p: &Plane, out: &mut [f32; BLOCK_PIXELS], groups: u8) {
        let base = p.at(self.ox, self.oy) as f32;
        let (dx, dy) = (p.dx as f32, p.dy as f32);
        if dx.to_bits() == 0 && dy.to_bits() == 0 {
            // A constant (+0 steps): every lane is base + 0 + 0, which is
            // base + 0, bit for bit (the first +0 turns a −0 base into +0,
            // the second changes nothing).
            let c = base + 0.0;
            for g in Bits(groups as u64) {
                *group_mut(out, g) = [c; GROUP];
            }
            return;
        }
        if groups == ALL_GROUPS {
            for ((o, x), y) in out.iter_mut().zip(&PX).zip(&PY) {
                *o = base + dx * x + dy * y;
            }
            return;
        }
        for g in Bits(groups as u64) {
            let (o, x, y) = (group_mut(out, g), group(&PX, g), group(&PY, g));
            for l in 0..GROUP {
                o[l] = base + dx * x[l] + dy * y[l];
            }
        }
    }

    /// Window depth, clamped to [0, 1], at every pixel of the groups in
    /// `groups`.
    #[inline(always)]
    pub(crate) fn interpolate_depth(&self, tri: &SetupTriangle, block: &mut Block, groups: u8) {
        self.eval(&tri.z, &mut block.z, groups);
        if groups == ALL_GROUPS {
            for z in &mut block.z {
                *z = z.clamp(0.0, 1.0);
            }
            return;
        }
        for g in Bits(groups as u64) {
            for z in group_mut(&mut block.z, g) {
                *z = z.clamp(0.0, 1.0);
            }
        }
    }

    /// Perspective-correct varyings, (v/w) / (1/w) with one divide per
    /// pixel, at every pixel of the groups in `groups` (in lanes: a dead
    /// quad in a live group costs less than deciding to skip it), for the
    /// varyings the triangle has planes for (the unread ones keep their
    /// lanes).
    #[inline(always)]
    pub(crate) fn interpolate_varyings(&self, tri: &SetupTriangle, block: &mut Block, groups: u8) {
        let iw = &tri.inv_w;
        if iw.f0 == 1.0 && iw.dx == 0.0 && iw.dy == 0.0 {
            // 1/w is 1 everywhere (w = 1 at every vertex: an orthographic
            // or affine draw): w = 1/1 = 1 and v·1 = v exactly, so the
            // divide and the multiplies are skipped with the same bits.
            for (plane, &k) in tri.varyings.iter().zip(tri.slots) {
                self.eval(plane, &mut block.varyings[k as usize], groups);
            }
            return;
        }
        let mut w = [0.0f32; BLOCK_PIXELS];
        self.eval(&tri.inv_w, &mut w, groups);
        let mut v = [0.0f32; BLOCK_PIXELS];
        if groups == ALL_GROUPS {
            for x in &mut w {
                *x = 1.0 / *x;
            }
            for (plane, &k) in tri.varyings.iter().zip(tri.slots) {
                self.eval(plane, &mut v, groups);
                let out = &mut block.varyings[k as usize];
                for ((o, a), b) in out.iter_mut().zip(&v).zip(&w) {
                    *o = a * b;
                }
            }
            return;
        }
        for g in Bits(groups as u64) {
            for x in group_mut(&mut w, g) {
                *x = 1.0 / *x;
            }
        }
        for (plane, &k) in tri.varyings.iter().zip(tri.slots) {
            self.eval(plane, &mut v, groups);
            for g in Bits(groups as u64) {
                let (o, a, b) = (
                    group_mut(&mut block.varyings[k as usize], g),
                    group(&v, g),
                    group(&w, g),
                );
                for l in 0..GROUP {
                    o[l] = a[l] * b[l];
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// [`Block::live_quads`]' folds give bit q exactly when quad q (pixels
    /// 4q..4q + 4) has a covered pixel, as the plain loop over quads does.
    #[test]
    fn live_quads_is_the_quads_with_a_covered_pixel() {
        let mut block = Block::new(Facing::Ccw, 0);
        let mut x = 0x9E37_79B9_7F4A_7C15u64;
        let mut masks = vec![0, u64::MAX, 1, 1 << 63, 0x8000_0000_0000_0001];
        masks.extend((0..64).map(|p| 1u64 << p));
        for _ in 0..4000 {
            // xorshift, thinned so that sparse masks occur too.
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            masks.push(x & x.rotate_left(23) & x.rotate_left(41));
            masks.push(x);
        }
        for mask in masks {
            block.mask = mask;
            let want = (0..BLOCK_QUADS).fold(0u16, |m, q| {
                m | ((((mask >> (4 * q)) & 0xF != 0) as u16) << q)
            });
            assert_eq!(block.live_quads(), want, "mask {mask:#018x}");
        }
    }
}
