//! The colour and depth targets.
//!
//! Pixels are stored in square tiles of [`TILE`] x [`TILE`] so that each tile
//! can be handed to one thread as a disjoint `&mut` (no locks, no `unsafe`),
//! and so that one tile's colour and depth stay together in cache. Within a
//! tile, pixels are stored the way the rasterizer hands them to the fragment
//! stage: in [`BLOCK`] x [`BLOCK`] blocks (row-major within the tile), each
//! block's 64 pixels in quad-major order (its 2x2 quads row-major, each
//! quad's pixels row-major; see [`crate::raster::pixel_x`]), so that a
//! block's depths and colours are 64 consecutive values the depth test and
//! the colour write take in SIMD lanes. [`Tile::index`] maps a pixel to its
//! place, [`Tile::read_row`] reads a row back in order. Window coordinates
//! are GL's: (0, 0) is the lower-left pixel.

pub use crate::color::unorm8;
use crate::pipeline::draw::DrawScratch;
use crate::Error;
use rayon::prelude::*;

/// Side of a framebuffer tile, in pixels.
pub const TILE: u32 = 64;

/// One tile of the framebuffer: colour and depth of up to TILE x TILE pixels.
#[derive(Debug, Clone)]
pub struct Tile {
    /// Window x of the tile's lower-left pixel.
    pub x0: u32,
    /// Window y of the tile's lower-left pixel.
    pub y0: u32,
    /// Pixels of the tile inside the framebuffer, horizontally.
    pub width: u32,
    /// Pixels of the tile inside the framebuffer, vertically.
    pub height: u32,
    /// RGBA8 colour of TILE x TILE pixels in block order (see the module
    /// notes and [`Tile::index`]); read it through [`Tile::color_at`] or
    /// [`Tile::read_row`], which see a deferred clear.
    pub(crate) color: Vec<[u8; 4]>,
    /// Depth in [0, 1], same layout as `color`.
    pub(crate) depth: Vec<f32>,
    /// Stencil values ([`crate::pipeline::stencil`]), same layout as
    /// `color`.
    pub(crate) stencil: Vec<u8>,
    /// A glClear of the whole tile not yet written into its pixels: the
    /// rasterizer writes it when it first draws into the tile, while the
    /// tile is about to be in cache anyway; a tile nothing draws into is
    /// never written at all.
    pending: Option<PendingClear>,
    /// Fragments that passed the depth test here while a draw counted them
    /// ([`crate::pipeline::DrawState::count_samples`]; GL 1.5 §4.1.6
    /// occlusion queries): a per-tile sum, so that threads never share it.
    pub(crate) samples_passed: u64,
}

/// A whole-tile clear not yet written ([`Tile::flush_clear`]).
#[derive(Debug, Clone, Copy, PartialEq)]
struct PendingClear {
    color: Option<[u8; 4]>,
    depth: Option<f32>,
    stencil: Option<u8>,
}

/// Side of the blocks a tile stores its pixels in (the rasterizer's block).
pub const BLOCK: u32 = 8;

const _: () = assert!(TILE.is_multiple_of(BLOCK) && BLOCK == 8);

impl Tile {
    /// The index into `color`/`depth` of window pixel (x, y) in this tile:
    /// the block's, times 64, plus the pixel's place in the block in
    /// quad-major order.
    #[inline]
    pub fn index(&self, x: u32, y: u32) -> usize {
        let (dx, dy) = (x - self.x0, y - self.y0);
        let block = (dy / BLOCK) * (TILE / BLOCK) + dx / BLOCK;
        let (px, py) = (dx % BLOCK, dy % BLOCK);
        let quad = (py / 2) * (BLOCK / 2) + px / 2;
        ((block * BLOCK * BLOCK) + quad * 4 + (py & 1) * 2 + (px & 1)) as usize
    }

    /// Writes a deferred clear into the tile's pixels. The rasterizer calls
    /// it before it draws into the tile; every other access goes through
    /// [`Framebuffer::tiles_mut`] (which flushes) or the readers here
    /// (which see the clear).
    #[inline(always)]
    pub fn flush_clear(&mut self) {
        self.flush_clear_for(true, true);
    }

    /// [`Tile::flush_clear`] for a draw that writes colour and reads or
    /// writes depth only if `depth`, stencil only if `stencil`: the clear
    /// of a buffer the draw does not touch stays deferred (a draw without
    /// the depth test need not fill the depth buffer it never reads).
    #[inline(always)]
    pub fn flush_clear_for(&mut self, depth: bool, stencil: bool) {
        let Some(mut p) = self.pending.take() else {
            return;
        };
        if let Some(c) = p.color.take() {
            self.color.fill(c);
        }
        if depth {
            if let Some(d) = p.depth.take() {
                self.depth.fill(d);
            }
        }
        if stencil {
            if let Some(s) = p.stencil.take() {
                self.stencil.fill(s);
            }
        }
        if p.depth.is_some() || p.stencil.is_some() {
            self.pending = Some(p);
        }
    }

    /// The colour at buffer index `i` ([`Tile::index`]).
    #[inline]
    pub fn color_at(&self, i: usize) -> [u8; 4] {
        match self.pending {
            Some(PendingClear { color: Some(c), .. }) => c,
            _ => self.color[i],
        }
    }

    /// The depth at buffer index `i` ([`Tile::index`]).
    #[inline]
    pub fn depth_at(&self, i: usize) -> f32 {
        match self.pending {
            Some(PendingClear { depth: Some(d), .. }) => d,
            _ => self.depth[i],
        }
    }

    /// The stencil value at buffer index `i` ([`Tile::index`]).
    #[inline]
    pub fn stencil_at(&self, i: usize) -> u8 {
        match self.pending {
            Some(PendingClear {
                stencil: Some(s), ..
            }) => s,
            _ => self.stencil[i],
        }
    }

    /// Sets the colour of window pixel (x, y), which must be in the tile
    /// (the tile has no deferred clear: it comes from
    /// [`Framebuffer::tiles_mut`]).
    #[inline]
    pub fn set_color(&mut self, x: u32, y: u32, c: [u8; 4]) {
        self.flush_clear();
        let i = self.index(x, y);
        self.color[i] = c;
    }

    /// Copies row `y` (window coordinates) of the tile, its `width` pixels
    /// left to right, into `out[..width]`.
    pub fn read_row(&self, y: u32, out: &mut [[u8; 4]]) {
        let width = (self.width as usize).min(out.len());
        self.read_row_bytes(y, out[..width].as_flattened_mut());
    }

    /// Eight rows of the tile at once, the rows of its block row starting
    /// at window row `y` (a multiple of [`BLOCK`] from the tile's `y0`, the
    /// eight rows inside the tile): row `y + i`'s `width` pixels as RGBA
    /// bytes into `rows[i][at..at + 4·width]`. What eight calls of
    /// [`Tile::read_row_bytes`] write, read block by block: each group of
    /// 16 pixels (two rows of eight, quad by quad) is one run of 64 bytes
    /// whose even 8-byte pairs are the lower row and odd ones the upper.
    pub fn read_block_rows(&self, y: u32, rows: &mut [&mut [u8]; BLOCK as usize], at: usize) {
        let dy = y - self.y0;
        debug_assert!(dy.is_multiple_of(BLOCK) && dy + BLOCK <= self.height);
        let width = self.width as usize;
        if let Some(PendingClear { color: Some(c), .. }) = self.pending {
            let px = [c; TILE as usize];
            for row in rows.iter_mut() {
                row[at..at + 4 * width].copy_from_slice(px[..width].as_flattened());
            }
            return;
        }
        let per_block = (BLOCK * BLOCK) as usize;
        let first = (dy / BLOCK) as usize * (TILE / BLOCK) as usize * per_block;
        let src = self.color[first..first + (TILE / BLOCK) as usize * per_block].as_flattened();
        let whole = width / BLOCK as usize;
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (just checked).
            unsafe { copy_block_rows_avx2(&src[..256 * whole], rows, at) };
        } else {
            copy_block_rows(&src[..256 * whole], rows, at);
        }
        #[cfg(not(target_arch = "x86_64"))]
        copy_block_rows(&src[..256 * whole], rows, at);
        let rest = width % BLOCK as usize;
        for (i, row) in rows.iter_mut().enumerate() {
            for x in 0..rest {
                let px = self.index(self.x0 + (BLOCK as usize * whole + x) as u32, y + i as u32);
                let o = at + 4 * (BLOCK as usize * whole + x);
                row[o..o + 4].copy_from_slice(&self.color[px]);
            }
        }
    }

    /// [`Tile::read_row`] as RGBA bytes: row `y`'s first `out.len() / 4`
    /// pixels (at most `width`) into `out`.
    pub fn read_row_bytes(&self, y: u32, out: &mut [u8]) {
        let width = (self.width as usize).min(out.len() / 4);
        if let Some(PendingClear { color: Some(c), .. }) = self.pending {
            let row = [u32::from_le_bytes(c); TILE as usize];
            let bytes: [[u8; 4]; TILE as usize] = row.map(u32::to_le_bytes);
            out[..4 * width].copy_from_slice(&bytes.as_flattened()[..4 * width]);
            return;
        }
        let dy = y - self.y0;
        let per_block = (BLOCK * BLOCK) as usize;
        let first = (dy / BLOCK) as usize * (TILE / BLOCK) as usize * per_block;
        // Within each block the row is four horizontal pixel pairs, one in
        // each quad of the block's quad row.
        let within = ((dy % BLOCK / 2) * (BLOCK / 2) * 4 + (dy & 1) * 2) as usize;
        let row = self.color[first..first + (TILE / BLOCK) as usize * per_block].as_flattened();
        let (whole, rest) = (width / 8, width % 8);
        for (b, dst) in out[..32 * whole].chunks_exact_mut(32).enumerate() {
            let src = &row[4 * (b * per_block + within)..];
            for k in 0..4 {
                let pair: &[u8; 8] = src[16 * k..16 * k + 8].try_into().expect("a pair");
                dst[8 * k..8 * k + 8].copy_from_slice(pair);
            }
        }
        let block = 4 * (whole * per_block + within);
        for x in 0..rest {
            let at = block + 4 * ((x / 2) * 4 + (x & 1));
            out[4 * (8 * whole + x)..4 * (8 * whole + x) + 4].copy_from_slice(&row[at..at + 4]);
        }
    }
}

/// The whole blocks `src` (256 bytes each) of a block row into its eight
/// rows from byte `at` ([`Tile::read_block_rows`]): in each block's four
/// runs of 64 bytes, the even 8-byte pairs go to the lower row of the run's
/// quad row, the odd ones to the upper.
fn copy_block_rows(src: &[u8], rows: &mut [&mut [u8]; BLOCK as usize], at: usize) {
    for (b, block) in src.chunks_exact(256).enumerate() {
        let o = at + 32 * b;
        for (g, run) in block.chunks_exact(64).enumerate() {
            let (lower, upper) = rows.split_at_mut(2 * g + 1);
            let (lower, upper) = (&mut lower[2 * g][o..o + 32], &mut upper[0][o..o + 32]);
            for k in 0..4 {
                lower[8 * k..8 * k + 8].copy_from_slice(&run[16 * k..16 * k + 8]);
                upper[8 * k..8 * k + 8].copy_from_slice(&run[16 * k + 8..16 * k + 16]);
            }
        }
    }
}

/// [`copy_block_rows`] in AVX2 registers: each run is two loads, two
/// shuffles and two stores.
///
/// # Safety
/// The CPU must support AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn copy_block_rows_avx2(src: &[u8], rows: &mut [&mut [u8]; BLOCK as usize], at: usize) {
    use std::arch::x86_64::*;
    for (b, block) in src.chunks_exact(256).enumerate() {
        let o = at + 32 * b;
        for (g, run) in block.chunks_exact(64).enumerate() {
            let (lower, upper) = rows.split_at_mut(2 * g + 1);
            let (lower, upper) = (&mut lower[2 * g][o..o + 32], &mut upper[0][o..o + 32]);
            // SAFETY: `run` is 64 readable bytes and `lower`, `upper` 32
            // writable ones each (the slices' lengths); the unaligned loads
            // and stores need no alignment.
            unsafe {
                let a = _mm256_loadu_si256(run.as_ptr() as *const __m256i);
                let c = _mm256_loadu_si256(run.as_ptr().add(32) as *const __m256i);
                // a = pairs 0..4 (lower, upper, lower, upper), c = 4..8.
                let even = _mm256_unpacklo_epi64(a, c); // p0 p4 p2 p6
                let odd = _mm256_unpackhi_epi64(a, c); // p1 p5 p3 p7
                let even = _mm256_permute4x64_epi64::<0b11_01_10_00>(even); // p0 p2 p4 p6
                let odd = _mm256_permute4x64_epi64::<0b11_01_10_00>(odd);
                _mm256_storeu_si256(lower.as_mut_ptr() as *mut __m256i, even);
                _mm256_storeu_si256(upper.as_mut_ptr() as *mut __m256i, odd);
            }
        }
    }
}

/// A colour (RGBA8) and depth (f32) framebuffer.
#[derive(Debug, Clone)]
pub struct Framebuffer {
    width: u32,
    height: u32,
    tiles_x: u32,
    tiles: Vec<Tile>,
    /// The draws' buffers, kept for the next draw.
    scratch: DrawScratch,
}

/// What glClear clears, and with what.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clear {
    /// Clear colour (glClearColor), or `None` to leave colour alone.
    pub color: Option<[f32; 4]>,
    /// glColorMask: which colour channels may be written.
    pub color_mask: [bool; 4],
    /// Clear depth (glClearDepth), or `None` to leave depth alone.
    pub depth: Option<f32>,
    /// The scissor rectangle (x, y, width, height), if the scissor test is on.
    pub scissor: Option<[i32; 4]>,
}

impl Framebuffer {
    /// A framebuffer of `width` x `height`, colour cleared to transparent
    /// black and depth to 1.
    pub fn new(width: u32, height: u32) -> Result<Framebuffer, Error> {
        if width == 0
            || height == 0
            || width > crate::MAX_TEXTURE_SIZE
            || height > crate::MAX_TEXTURE_SIZE
        {
            return Err(Error::InvalidSize {
                width: width as i64,
                height: height as i64,
                max: crate::MAX_TEXTURE_SIZE,
            });
        }
        let tiles_x = width.div_ceil(TILE);
        let tiles_y = height.div_ceil(TILE);
        let mut tiles = Vec::with_capacity((tiles_x * tiles_y) as usize);
        for ty in 0..tiles_y {
            for tx in 0..tiles_x {
                let (x0, y0) = (tx * TILE, ty * TILE);
                tiles.push(Tile {
                    x0,
                    y0,
                    width: TILE.min(width - x0),
                    height: TILE.min(height - y0),
                    color: vec![[0; 4]; (TILE * TILE) as usize],
                    depth: vec![1.0; (TILE * TILE) as usize],
                    stencil: vec![0; (TILE * TILE) as usize],
                    pending: None,
                    samples_passed: 0,
                });
            }
        }
        Ok(Framebuffer {
            width,
            height,
            tiles_x,
            tiles,
            scratch: DrawScratch::default(),
        })
    }

    /// The fragments that passed the depth test in draws that counted them
    /// ([`crate::pipeline::DrawState::count_samples`]) since the
    /// framebuffer was made: GL's samples-passed count at one sample per
    /// pixel (GL 1.5 §4.1.6). An occlusion query is the difference of two
    /// readings. The same for every thread count (a sum of per-tile sums).
    pub fn samples_passed(&self) -> u64 {
        self.tiles.iter().map(|t| t.samples_passed).sum()
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Tiles per row.
    pub fn tiles_x(&self) -> u32 {
        self.tiles_x
    }

    /// All tiles, row by row from the bottom.
    pub fn tiles(&self) -> &[Tile] {
        &self.tiles
    }

    /// All tiles, mutable, with any deferred clear written.
    pub fn tiles_mut(&mut self) -> &mut [Tile] {
        if self.tiles.iter().any(|t| t.pending.is_some()) {
            self.tiles.par_iter_mut().for_each(Tile::flush_clear);
        }
        &mut self.tiles
    }

    /// All tiles, mutable, deferred clears left pending: for the
    /// rasterizer, which flushes each tile it draws into
    /// ([`Tile::flush_clear`]).
    pub(crate) fn tiles_mut_deferred(&mut self) -> &mut [Tile] {
        &mut self.tiles
    }

    /// The draw buffers, taken out for a draw (and left empty here).
    pub(crate) fn take_scratch(&mut self) -> DrawScratch {
        std::mem::take(&mut self.scratch)
    }

    /// Gives the draw buffers back for the next draw.
    pub(crate) fn put_scratch(&mut self, scratch: DrawScratch) {
        self.scratch = scratch;
    }

    fn tile_of(&self, x: u32, y: u32) -> &Tile {
        &self.tiles[((y / TILE) * self.tiles_x + x / TILE) as usize]
    }

    /// The colour of window pixel (x, y); (0, 0) is the lower left.
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let t = self.tile_of(x, y);
        t.color_at(t.index(x, y))
    }

    /// The depth of window pixel (x, y).
    pub fn depth_at(&self, x: u32, y: u32) -> f32 {
        let t = self.tile_of(x, y);
        t.depth_at(t.index(x, y))
    }

    /// glClear.
    pub fn clear(&mut self, clear: &Clear) {
        let color = clear.color.map(|c| c.map(unorm8));
        let mask = clear.color_mask;
        let full_mask = mask == [true; 4];
        let scissor = clear.scissor;
        self.tiles.par_iter_mut().for_each(|tile| {
            if scissor.is_none() && (full_mask || color.is_none()) {
                // The whole tile (its padding too, which nothing reads):
                // deferred until something draws into it or reads it.
                let old = tile.pending.unwrap_or(PendingClear {
                    color: None,
                    depth: None,
                    stencil: None,
                });
                tile.pending = Some(PendingClear {
                    color: color.or(old.color),
                    depth: clear.depth.map(|d| d.clamp(0.0, 1.0)).or(old.depth),
                    stencil: old.stencil,
                });
                return;
            }
            tile.flush_clear();
            let (xa, ya, xb, yb) = match scissor {
                None => (
                    tile.x0,
                    tile.y0,
                    tile.x0 + tile.width,
                    tile.y0 + tile.height,
                ),
                Some([sx, sy, sw, sh]) => {
                    let cl = |v: i64, lo: u32, hi: u32| v.clamp(lo as i64, hi as i64) as u32;
                    let (lo_x, hi_x) = (tile.x0, tile.x0 + tile.width);
                    let (lo_y, hi_y) = (tile.y0, tile.y0 + tile.height);
                    (
                        cl(sx as i64, lo_x, hi_x),
                        cl(sy as i64, lo_y, hi_y),
                        cl(sx as i64 + sw.max(0) as i64, lo_x, hi_x),
                        cl(sy as i64 + sh.max(0) as i64, lo_y, hi_y),
                    )
                }
            };
            for y in ya..yb {
                for x in xa..xb {
                    let i = tile.index(x, y);
                    if let Some(c) = color {
                        if full_mask {
                            tile.color[i] = c;
                        } else {
                            for k in 0..4 {
                                if mask[k] {
                                    tile.color[i][k] = c[k];
                                }
                            }
                        }
                    }
                    if let Some(d) = clear.depth {
                        tile.depth[i] = d.clamp(0.0, 1.0);
                    }
                }
            }
        });
    }

    /// The stencil value of window pixel (x, y).
    pub fn stencil_at(&self, x: u32, y: u32) -> u8 {
        let t = self.tile_of(x, y);
        t.stencil_at(t.index(x, y))
    }

    /// Writes stencil value `value` at window pixel (x, y) (inside the
    /// framebuffer) through the write mask `mask`: glDrawPixels and
    /// glCopyPixels of stencil indices.
    pub fn write_stencil(&mut self, x: u32, y: u32, value: u8, mask: u8) {
        let i = ((y / TILE) * self.tiles_x + x / TILE) as usize;
        let tile = &mut self.tiles[i];
        tile.flush_clear();
        let at = tile.index(x, y);
        let s = &mut tile.stencil[at];
        *s = (*s & !mask) | (value & mask);
    }

    /// glClear of the stencil buffer (GL 1.5 §4.2.3): `value` written
    /// through the write mask `mask` (glStencilMask) into the pixels of
    /// the scissor rectangle `scissor` (x, y, width, height), or of the
    /// whole framebuffer. A full-mask clear of the whole framebuffer is
    /// deferred as the colour and depth clears are.
    pub fn clear_stencil(&mut self, value: u8, mask: u8, scissor: Option<[i32; 4]>) {
        if mask == 0 {
            return;
        }
        let (width, height) = (self.width, self.height);
        self.tiles.par_iter_mut().for_each(|tile| {
            if scissor.is_none() && mask == u8::MAX {
                let old = tile.pending.unwrap_or(PendingClear {
                    color: None,
                    depth: None,
                    stencil: None,
                });
                tile.pending = Some(PendingClear {
                    stencil: Some(value),
                    ..old
                });
                return;
            }
            tile.flush_clear();
            let [xa, ya, xb, yb] = scissor_span(tile, scissor, width, height);
            for y in ya..yb {
                for x in xa..xb {
                    let i = tile.index(x, y);
                    let s = &mut tile.stencil[i];
                    *s = (*s & !mask) | (value & mask);
                }
            }
        });
    }

    /// `at` at every pixel of the rectangle (x, y, w, h) inside the
    /// framebuffer, bottom row first, the default value outside it: the
    /// shape of the `read_*` rectangles.
    fn read_rect<T: Copy + Default>(
        &self,
        x: i32,
        y: i32,
        w: u32,
        h: u32,
        at: impl Fn(&Self, u32, u32) -> T,
    ) -> Vec<T> {
        let mut out = vec![T::default(); w as usize * h as usize];
        for row in 0..h {
            let wy = y as i64 + row as i64;
            if wy < 0 || wy >= self.height as i64 {
                continue;
            }
            for col in 0..w {
                let wx = x as i64 + col as i64;
                if wx < 0 || wx >= self.width as i64 {
                    continue;
                }
                out[(row * w + col) as usize] = at(self, wx as u32, wy as u32);
            }
        }
        out
    }

    /// The stencil values of the rectangle (x, y, w, h), bottom row first,
    /// as glReadPixels(GL_STENCIL_INDEX) reads them; zero outside the
    /// framebuffer.
    pub fn read_stencil(&self, x: i32, y: i32, w: u32, h: u32) -> Vec<u8> {
        self.read_rect(x, y, w, h, Self::stencil_at)
    }

    /// The colour of the rectangle (x, y, w, h), clipped to the framebuffer,
    /// bottom row first as glReadPixels returns it. Pixels outside the
    /// framebuffer read as zero.
    pub fn read_rgba8(&self, x: i32, y: i32, w: u32, h: u32) -> Vec<[u8; 4]> {
        self.read_rect(x, y, w, h, Self::pixel)
    }

    /// The depth of the rectangle (x, y, w, h), bottom row first, as
    /// glReadPixels(GL_DEPTH_COMPONENT) and glCopyTexImage2D read it.
    /// Pixels outside the framebuffer read as zero, as [`Framebuffer::read_rgba8`]'s
    /// do (GL leaves them undefined).
    pub fn read_depth(&self, x: i32, y: i32, w: u32, h: u32) -> Vec<f32> {
        self.read_rect(x, y, w, h, Self::depth_at)
    }

    /// The whole colour buffer, top row first (as image files store it).
    pub fn to_rgba8_top_down(&self) -> Vec<u8> {
        let mut out = vec![0u8; (self.width * self.height * 4) as usize];
        let mut row = vec![[0u8; 4]; TILE as usize];
        let stride = self.width as usize * 4;
        for tile in &self.tiles {
            for y in tile.y0..tile.y0 + tile.height {
                tile.read_row(y, &mut row);
                let at = (self.height - 1 - y) as usize * stride + tile.x0 as usize * 4;
                out[at..at + tile.width as usize * 4]
                    .copy_from_slice(row[..tile.width as usize].as_flattened());
            }
        }
        out
    }
}

/// The pixels of `tile` inside the scissor rectangle (or all of its
/// pixels inside the `width` x `height` framebuffer): [x0, y0, x1, y1],
/// upper bounds exclusive.
fn scissor_span(tile: &Tile, scissor: Option<[i32; 4]>, width: u32, height: u32) -> [u32; 4] {
    let (lo_x, hi_x) = (tile.x0, (tile.x0 + tile.width).min(width));
    let (lo_y, hi_y) = (tile.y0, (tile.y0 + tile.height).min(height));
    match scissor {
        None => [lo_x, lo_y, hi_x, hi_y],
        Some([sx, sy, sw, sh]) => {
            let cl = |v: i64, lo: u32, hi: u32| v.clamp(lo as i64, hi as i64) as u32;
            [
                cl(sx as i64, lo_x, hi_x),
                cl(sy as i64, lo_y, hi_y),
                cl(sx as i64 + sw.max(0) as i64, lo_x, hi_x),
                cl(sy as i64 + sh.max(0) as i64, lo_y, hi_y),
            ]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every pixel of a tile has its own index, the blocks are contiguous
    /// runs of 64 in quad-major order, and rows read back in order.
    #[test]
    fn block_order_is_a_permutation_and_rows_read_back() {
        let mut fb = Framebuffer::new(100, 70).unwrap();
        for tile in fb.tiles_mut() {
            let mut seen = vec![false; (TILE * TILE) as usize];
            for y in tile.y0..tile.y0 + TILE {
                for x in tile.x0..tile.x0 + TILE {
                    let i = tile.index(x, y);
                    assert!(!seen[i]);
                    seen[i] = true;
                    let (dx, dy) = (x - tile.x0, y - tile.y0);
                    let p = i % 64;
                    assert_eq!(i / 64, ((dy / 8) * 8 + dx / 8) as usize);
                    assert_eq!(crate::raster::pixel_x(p), dx % 8);
                    assert_eq!(crate::raster::pixel_y(p), dy % 8);
                }
            }
            for y in tile.y0..tile.y0 + tile.height {
                for x in tile.x0..tile.x0 + tile.width {
                    let i = tile.index(x, y);
                    tile.color[i] = [x as u8, y as u8, 7, 9];
                }
            }
        }
        for tile in fb.tiles() {
            let mut row = vec![[0u8; 4]; TILE as usize];
            for y in tile.y0..tile.y0 + tile.height {
                tile.read_row(y, &mut row);
                for x in 0..tile.width {
                    assert_eq!(row[x as usize], [(tile.x0 + x) as u8, y as u8, 7, 9]);
                }
            }
        }
        let img = fb.to_rgba8_top_down();
        assert_eq!(&img[..4], &[0, 69, 7, 9]);
        let last = img.len() - 4;
        assert_eq!(&img[last..], &[99, 0, 7, 9]);
    }

    /// Eight rows read at once are the eight rows read one by one, for
    /// whole and partial tiles, with and without a deferred clear, through
    /// the AVX2 copy and the plain one.
    #[test]
    fn block_rows_read_back_as_rows() {
        let mut fb = Framebuffer::new(77, 72).unwrap();
        for tile in fb.tiles_mut() {
            for (i, c) in tile.color.iter_mut().enumerate() {
                *c = [i as u8, (i >> 8) as u8, tile.x0 as u8, 3];
            }
        }
        fb.tiles[1].pending = Some(PendingClear {
            color: Some([1, 2, 3, 4]),
            depth: None,
            stencil: None,
        });
        for tile in fb.tiles() {
            for y in (tile.y0..tile.y0 + tile.height - 7).step_by(8) {
                let at = 12;
                let n = at + 4 * tile.width as usize + 5;
                let mut want = vec![vec![0xEEu8; n]; 8];
                for (i, row) in want.iter_mut().enumerate() {
                    tile.read_row_bytes(y + i as u32, &mut row[at..at + 4 * tile.width as usize]);
                }
                let mut got = vec![vec![0xEEu8; n]; 8];
                {
                    let mut rows: [&mut [u8]; 8] = got
                        .iter_mut()
                        .map(|r| r.as_mut_slice())
                        .collect::<Vec<_>>()
                        .try_into()
                        .unwrap();
                    tile.read_block_rows(y, &mut rows, at);
                }
                assert_eq!(got, want, "tile at {}, {} row {y}", tile.x0, tile.y0);
                // The plain copy on the whole blocks, against the AVX2 one.
                let whole = tile.width as usize / 8;
                let first = ((y - tile.y0) / 8) as usize * 8 * 64;
                let src = tile.color[first..first + 64 * whole].as_flattened();
                let mut plain = vec![vec![0u8; n]; 8];
                let mut rows: [&mut [u8]; 8] = plain
                    .iter_mut()
                    .map(|r| r.as_mut_slice())
                    .collect::<Vec<_>>()
                    .try_into()
                    .unwrap();
                copy_block_rows(src, &mut rows, at);
                #[cfg(target_arch = "x86_64")]
                if std::arch::is_x86_feature_detected!("avx2") {
                    let mut wide = vec![vec![0u8; n]; 8];
                    let mut wrows: [&mut [u8]; 8] = wide
                        .iter_mut()
                        .map(|r| r.as_mut_slice())
                        .collect::<Vec<_>>()
                        .try_into()
                        .unwrap();
                    // SAFETY: the CPU has AVX2 (just checked).
                    unsafe { copy_block_rows_avx2(src, &mut wrows, at) };
                    assert_eq!(wide, plain);
                }
            }
        }
    }

    /// A deferred glClear reads back as written, merges with a later clear
    /// of the other buffer, and is written before a scissored clear, a
    /// mutable access or a draw touches the tile (GL 1.5 §4.2.3).
    #[test]
    fn deferred_clears_read_back_and_merge() {
        let mut fb = Framebuffer::new(70, 70).unwrap();
        let clear = |color: Option<[f32; 4]>, depth: Option<f32>, scissor| Clear {
            color,
            color_mask: [true; 4],
            depth,
            scissor,
        };
        fb.clear(&clear(Some([1.0, 0.0, 0.0, 1.0]), Some(0.25), None));
        assert_eq!(fb.pixel(5, 66), [255, 0, 0, 255]);
        assert_eq!(fb.depth_at(69, 0), 0.25);
        // Colour only: the depth clear stays.
        fb.clear(&clear(Some([0.0, 1.0, 0.0, 1.0]), None, None));
        assert_eq!(fb.pixel(0, 0), [0, 255, 0, 255]);
        assert_eq!(fb.depth_at(0, 0), 0.25);
        // A scissored clear writes the deferred one first.
        fb.clear(&clear(Some([0.0, 0.0, 1.0, 1.0]), None, Some([0, 0, 2, 2])));
        assert_eq!(fb.pixel(1, 1), [0, 0, 255, 255]);
        assert_eq!(fb.pixel(2, 2), [0, 255, 0, 255]);
        assert_eq!(fb.depth_at(1, 1), 0.25);
        // A mutable access sees the cleared pixels.
        fb.clear(&clear(None, Some(0.75), None));
        let tile = &mut fb.tiles_mut()[3];
        assert_eq!(tile.depth[0], 0.75);
        assert_eq!(tile.color[0], [0, 255, 0, 255]);
        let mut row = vec![[0u8; 4]; TILE as usize];
        fb.tiles()[0].read_row(1, &mut row);
        assert_eq!(
            &row[..3],
            &[[0, 0, 255, 255], [0, 0, 255, 255], [0, 255, 0, 255]]
        );
    }
}
