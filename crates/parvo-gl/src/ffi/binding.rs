//! One OSMesa context: the GL context, the caller's colour buffer it is
//! bound to, and the depth values it hands out.
//!
//! # Where the picture lives
//!
//! Mesa's OSMesa renders straight into the caller's memory. parvo renders
//! into its own tiled [`parvo::Framebuffer`] (so that tiles can be drawn in
//! parallel) and keeps the caller's buffer in step with it:
//!
//! - when a context is bound to a buffer (`OSMesaMakeCurrent`), the
//!   buffer's pixels are loaded into the framebuffer, because in OSMesa the
//!   buffer *is* the colour buffer (drawing without glClear draws over what
//!   the buffer held; classic Mesa did this, Mesa's gallium OSMesa keeps its
//!   own copy instead, so programs that draw without glClear after a
//!   binding see what the buffer held on parvo and Mesa's last rendering of
//!   that size on Mesa 22);
//! - after rendering, the framebuffer is copied out to the buffer by
//!   `glFinish`, `glFlush`, `glReadPixels`, `OSMesaGetColorBuffer`, and when
//!   `OSMesaMakeCurrent` binds another buffer or context (switching away).
//!
//! A C program that reads its buffer after `glFinish` (as OSMesa programs
//! do) therefore sees exactly the picture, in the layout of its format and
//! type ([`super::buffer_format`]). Destroying a context does not write to
//! its buffer, since the caller may already have freed it.
//!
//! # The depth buffer
//!
//! parvo's depth is f32 in tiles. `OSMesaGetDepthBuffer` hands out a copy
//! in the layout Mesa's does: one value per pixel, bottom row first,
//! `width` values per row, as GLushort (16-bit depth) or GLuint (24-bit
//! depth, in the low 24 bits; the high 8, Mesa's stencil, are 0), the
//! window z in [0, 1] scaled to the integer range and rounded (GL 1.5
//! §2.11.1: z · (2^n − 1)). The copy is refreshed whenever the colour
//! buffer is, and read only: writing to it does not change parvo's depth.

use super::arrays::ClientArrays;
use super::buffer_format::{OsFormat, PixelLayout};
use crate::gl::*;
use crate::Context;
use parvo::framebuffer::{Tile, TILE};
use parvo::Framebuffer;
use rayon::prelude::*;
use std::collections::BTreeSet;
use std::thread::ThreadId;

/// The caller's colour buffer (from `OSMesaMakeCurrent`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct ClientBuffer {
    /// First byte of the buffer (never NULL).
    pub ptr: *mut u8,
    /// Width in pixels (at least 1).
    pub width: u32,
    /// Height in pixels (at least 1).
    pub height: u32,
    /// The type given to OSMesaMakeCurrent (OSMESA_TYPE).
    pub ty: GLenum,
    /// How its pixels are stored.
    pub layout: PixelLayout,
}

// SAFETY: the pointer is only dereferenced while the owning context's mutex
// is held, and OSMesa's contract makes the caller keep the buffer alive and
// unaliased by other writers while it is bound; moving the address between
// threads is then harmless.
unsafe impl Send for ClientBuffer {}

/// The depth values OSMesaGetDepthBuffer hands out (see the module notes).
#[derive(Debug)]
pub(crate) enum DepthValues {
    /// 16-bit depth: one GLushort per pixel.
    U16(Vec<u16>),
    /// 24-bit depth: one GLuint per pixel, depth in the low 24 bits.
    U32(Vec<u32>),
}

impl DepthValues {
    /// The first value, bytes per value and the number of values.
    pub(crate) fn raw(&mut self) -> (*mut std::ffi::c_void, usize, usize) {
        match self {
            DepthValues::U16(v) => (v.as_mut_ptr().cast(), 2, v.len()),
            DepthValues::U32(v) => (v.as_mut_ptr().cast(), 4, v.len()),
        }
    }
}

/// The depth buffer a context has, chosen at creation from the depth and
/// stencil bits asked for, as Mesa chooses: with stencil bits, a 24-bit
/// depth buffer (beside the 8-bit stencil buffer) if depth bits are asked
/// for too and none otherwise; without, 24 bits for 24 or more, 16 for 16 to
/// 23, none below 16.
pub(crate) fn depth_buffer_bits(depth_bits: i32, stencil_bits: i32) -> i32 {
    match (depth_bits, stencil_bits) {
        (d, s) if d > 0 && s > 0 => 24,
        (_, s) if s > 0 => 0,
        (d, _) if d >= 24 => 24,
        (d, _) if d >= 16 => 16,
        _ => 0,
    }
}

/// An OSMesa context: GL state plus what OSMesa adds around it.
pub(crate) struct OsContext {
    /// The GL state machine and its framebuffer.
    pub gl: Context,
    /// The colour format of bound buffers (OSMESA_FORMAT).
    pub format: OsFormat,
    /// The depth buffer's bits: 0, 16 or 24 ([`depth_buffer_bits`];
    /// GL_DEPTH_BITS).
    pub depth_bits: i32,
    /// The bound buffer, once `OSMesaMakeCurrent` has given one.
    pub buffer: Option<ClientBuffer>,
    /// The depth values handed out by OSMesaGetDepthBuffer, once asked for.
    pub depth_values: Option<DepthValues>,
    /// OSMESA_ROW_LENGTH: pixels per buffer row; 0 means the width.
    pub row_length: i32,
    /// OSMESA_Y_UP: whether the buffer's first row is the bottom one.
    pub y_up: bool,
    /// Whether the first binding has set the viewport yet.
    pub viewport_initialized: bool,
    /// Whether the framebuffer holds rendering not yet copied to the buffer.
    pub dirty: bool,
    /// Set by OSMesaDestroyContext; a destroyed context ignores all calls.
    pub destroyed: bool,
    /// The thread the context is current on, if any: a context is current
    /// on one thread at a time.
    pub owner: Option<ThreadId>,
    /// The client-side vertex arrays (glVertexPointer and friends).
    pub arrays: ClientArrays,
    /// GL capabilities parvo accepts but does not implement (GL_LIGHTING,
    /// GL_FOG, ...) that are enabled, so that glIsEnabled reports them.
    pub other_caps: BTreeSet<GLenum>,
    /// The `internalformat` each texture level was specified with.
    pub internal_formats: super::internal_format::InternalFormats,
    /// The levels of the proxy targets (GL_PROXY_TEXTURE_1D, _2D, _3D,
    /// _CUBE_MAP).
    pub proxies: super::proxy::ProxyLevels,
    /// The converted arrays and indices of the last vertex-array draw, kept
    /// for the next one.
    pub converted: super::draw::Converted,
    /// glIndexPointer's colour-index array (kept, never drawn from).
    pub index_array: super::color_index::IndexArray,
    /// The display lists of the C ABI, commands over this context
    /// (`ffi/lists.rs`).
    pub lists: crate::lists::DisplayLists<OsContext>,
    /// The buffer objects and their bindings (`ffi/buffers.rs`).
    pub buffers: super::buffers::BufferObjects,
    /// What the C layer keeps on the attribute stacks (`ffi/attrib.rs`).
    pub attribs: super::attrib::AttribStacks,
    /// The caller's glSelectBuffer and glFeedbackBuffer buffers.
    pub select_buffers: super::select::ClientBuffers,
}

impl crate::lists::HasLists for OsContext {
    fn lists(&mut self) -> &mut crate::lists::DisplayLists<OsContext> {
        &mut self.lists
    }
}

impl OsContext {
    /// A new, unbound context for buffers of `format` with a depth buffer
    /// of `depth_bits` (0, 16 or 24).
    pub(crate) fn new(mut gl: Context, format: OsFormat, depth_bits: i32) -> OsContext {
        gl.set_depth_buffer(depth_bits > 0);
        OsContext {
            gl,
            format,
            depth_bits,
            buffer: None,
            depth_values: None,
            row_length: 0,
            y_up: true,
            viewport_initialized: false,
            dirty: false,
            destroyed: false,
            owner: None,
            arrays: ClientArrays::default(),
            // GL_MULTISAMPLE starts enabled (GL 1.5 table 6.17).
            other_caps: BTreeSet::from([GL_MULTISAMPLE]),
            internal_formats: Default::default(),
            proxies: Default::default(),
            converted: Default::default(),
            index_array: Default::default(),
            lists: Default::default(),
            buffers: Default::default(),
            attribs: Default::default(),
            select_buffers: Default::default(),
        }
    }

    /// Sets GL error `code` (sticky: the first error stays until glGetError).
    pub(crate) fn record_error_code(&mut self, code: GLenum) {
        self.gl.record_error(super::gl_error_from_code(code));
    }

    /// The name of the texture bound to GL_TEXTURE_2D on the active unit.
    pub(crate) fn bound_texture_name(&self) -> GLuint {
        let s = self.gl.state();
        s.units[s.active_unit].binding
    }

    /// The name of the texture bound to GL_TEXTURE_3D (`three_d`) or
    /// GL_TEXTURE_1D on the active unit.
    pub(crate) fn bound_dims_name(&self, three_d: bool) -> GLuint {
        let u = &self.gl.state().units[self.gl.state().active_unit];
        if three_d {
            u.binding_3d
        } else {
            u.binding_1d
        }
    }

    /// Whether a glBegin is open.
    pub(crate) fn in_begin(&self) -> bool {
        self.gl.in_begin()
    }

    /// The bits of red, green, blue and alpha of the colour buffer: of
    /// the bound buffer's layout, or of the format's 8-bit layout before
    /// any binding.
    pub(crate) fn color_bits(&self) -> [i32; 4] {
        self.buffer
            .map(|b| b.layout)
            .or_else(|| PixelLayout::new(self.format, GL_UNSIGNED_BYTE))
            .or_else(|| PixelLayout::new(self.format, GL_UNSIGNED_SHORT_5_6_5))
            .map_or([0; 4], PixelLayout::color_bits)
    }

    /// Binds the caller's buffer: resizes the framebuffer if the size
    /// changed, loads the buffer's pixels, and on the first binding sets
    /// the viewport and scissor box to the whole buffer (as Mesa does:
    /// later bindings, of any size, keep them).
    pub(crate) fn bind(&mut self, buf: ClientBuffer) -> Result<(), parvo::Error> {
        let fb = self.gl.framebuffer();
        if fb.width() != buf.width || fb.height() != buf.height {
            self.gl.resize(buf.width, buf.height)?;
        }
        self.buffer = Some(buf);
        self.load_from_client();
        if self.depth_values.is_some() {
            self.export_depth();
        }
        if !self.viewport_initialized {
            self.viewport_initialized = true;
            let (w, h) = (buf.width as i32, buf.height as i32);
            let _ = self.gl.viewport(0, 0, w, h);
            let _ = self.gl.scissor(0, 0, w, h);
        }
        Ok(())
    }

    /// Bytes from the start of one buffer row to the next.
    fn stride(&self, buf: &ClientBuffer) -> usize {
        let row = (self.row_length.max(0) as u32).max(buf.width);
        row as usize * buf.layout.bytes_per_pixel()
    }

    /// The buffer row that holds window row `y` (OSMESA_Y_UP).
    fn buffer_row(&self, buf: &ClientBuffer, y: u32) -> usize {
        if self.y_up {
            y as usize
        } else {
            (buf.height - 1 - y) as usize
        }
    }

    /// Copies the framebuffer out to the bound buffer (and to the depth
    /// values, once handed out), if there is rendering not yet copied.
    pub(crate) fn sync_to_client(&mut self) {
        if !self.dirty {
            return;
        }
        self.dirty = false;
        if self.depth_values.is_some() {
            self.export_depth();
        }
        let Some(buf) = self.buffer else { return };
        let fb = self.gl.framebuffer();
        if fb.width() != buf.width || fb.height() != buf.height {
            return;
        }
        let layout = buf.layout;
        let bpp = layout.bytes_per_pixel();
        let stride = self.stride(&buf);
        // SAFETY: `buf` is the bound buffer; OSMesaMakeCurrent checked it is
        // non-NULL and the caller keeps it valid while bound.
        let bytes = unsafe { client_bytes(&buf, stride, bpp) };
        let rgba = layout.is_rgba8();
        let (height, y_up) = (buf.height, self.y_up);
        let tiles_x = fb.tiles_x() as usize;
        let tiles = fb.tiles();
        // Bands of TILE buffer rows in parallel: each band is its own
        // disjoint part of the buffer. One band per task: bands differ in
        // cost (drawn tiles are copied, cleared ones filled), and the
        // default split would give the upper and the lower half of the
        // image to one thread each.
        bytes
            .par_chunks_mut(stride * TILE as usize)
            .with_max_len(1)
            .enumerate()
            .for_each(|(band, rows)| {
                let mut texels = [[0u8; 4]; TILE as usize];
                // The band's rows, taken out one by one, or eight at a
                // time where they are a whole block row of the tiles.
                let mut slots: [Option<&mut [u8]>; TILE as usize] = [const { None }; TILE as usize];
                let n = rows
                    .chunks_mut(stride)
                    .zip(&mut slots)
                    .map(|(r, s)| *s = Some(r))
                    .count();
                let y_of = |k: usize| {
                    let r = (band * TILE as usize + k) as u32;
                    if y_up {
                        r
                    } else {
                        height - 1 - r
                    }
                };
                let mut k = 0;
                while k < n {
                    let y = y_of(k);
                    // The lowest window row of the block row buffer row k
                    // starts, if its eight rows are all in this band.
                    let block_row = match (rgba, y_up) {
                        (false, _) => None,
                        (true, true) => (y % 8 == 0 && k + 8 <= n && y + 8 <= height).then_some(y),
                        (true, false) => (y % 8 == 7 && k + 8 <= n).then(|| y - 7),
                    };
                    let first = (y / TILE) as usize * tiles_x;
                    let row_tiles = &tiles[first..first + tiles_x];
                    if let Some(y8) = block_row {
                        // Window row y8 + i is buffer row k + i (y up) or
                        // k + 7 − i.
                        let mut eight: [&mut [u8]; 8] = std::array::from_fn(|i| {
                            let at = if y_up { k + i } else { k + 7 - i };
                            slots[at].take().expect("a row of the band")
                        });
                        for tile in row_tiles {
                            tile.read_block_rows(y8, &mut eight, tile.x0 as usize * 4);
                        }
                        k += 8;
                        continue;
                    }
                    let row = slots[k].take().expect("a row of the band");
                    k += 1;
                    for tile in row_tiles {
                        if rgba {
                            // The common layout: a tile row is the buffer's
                            // bytes.
                            let at = tile.x0 as usize * 4;
                            tile.read_row_bytes(y, &mut row[at..at + tile.width as usize * 4]);
                            continue;
                        }
                        tile.read_row(y, &mut texels);
                        let texels = &texels[..tile.width as usize];
                        let at = tile.x0 as usize * bpp;
                        let out = &mut row[at..at + texels.len() * bpp];
                        for (c, px) in texels.iter().zip(out.chunks_exact_mut(bpp)) {
                            layout.encode(*c, px);
                        }
                    }
                }
            });
    }

    /// Loads the bound buffer's pixels into the framebuffer's colour.
    pub(crate) fn load_from_client(&mut self) {
        let Some(buf) = self.buffer else { return };
        let layout = buf.layout;
        let bpp = layout.bytes_per_pixel();
        let stride = self.stride(&buf);
        let rows: Vec<usize> = (0..buf.height).map(|y| self.buffer_row(&buf, y)).collect();
        // SAFETY: `buf` is the bound buffer, just validated by
        // OSMesaMakeCurrent; the caller keeps it valid while bound.
        let bytes: &[u8] = unsafe { client_bytes(&buf, stride, bpp) };
        let fb: &mut Framebuffer = self.gl.framebuffer_mut();
        if fb.width() != buf.width || fb.height() != buf.height {
            return;
        }
        fb.tiles_mut().par_iter_mut().for_each(|tile| {
            for y in tile.y0..tile.y0 + tile.height {
                let row = rows[y as usize] * stride;
                for dx in 0..tile.width {
                    let at = row + (tile.x0 + dx) as usize * bpp;
                    let c = layout.decode(&bytes[at..at + bpp]);
                    tile.set_color(tile.x0 + dx, y, c);
                }
            }
        });
        self.dirty = false;
    }

    /// Fills the depth values handed out by OSMesaGetDepthBuffer from the
    /// framebuffer (allocating them on the first call or after a resize)
    /// and returns them; `None` without a depth buffer or a bound buffer.
    pub(crate) fn export_depth(&mut self) -> Option<&mut DepthValues> {
        self.buffer?;
        let fb = self.gl.framebuffer();
        let (w, h) = (fb.width() as usize, fb.height() as usize);
        let values = match (self.depth_bits, self.depth_values.take()) {
            (16, Some(DepthValues::U16(v))) if v.len() == w * h => DepthValues::U16(v),
            (24, Some(DepthValues::U32(v))) if v.len() == w * h => DepthValues::U32(v),
            (16, _) => DepthValues::U16(vec![0; w * h]),
            (24, _) => DepthValues::U32(vec![0; w * h]),
            _ => return None,
        };
        let tiles_x = fb.tiles_x() as usize;
        let tiles = fb.tiles();
        let depth = |x: usize, y: usize| {
            let tile: &Tile = &tiles[(y / TILE as usize) * tiles_x + x / TILE as usize];
            tile.depth_at(tile.index(x as u32, y as u32))
        };
        let mut values = values;
        match &mut values {
            DepthValues::U16(v) => fill_depth(v, w, depth, |z| (z * 65535.0).round() as u16),
            DepthValues::U32(v) => fill_depth(v, w, depth, |z| (z * 16_777_215.0).round() as u32),
        }
        self.depth_values = Some(values);
        self.depth_values.as_mut()
    }
}

/// Fills `out` (rows of `width` values, bottom row first) with `to_int` of
/// each pixel's depth, clamped to [0, 1] (NaN read as 0).
fn fill_depth<T: Send>(
    out: &mut [T],
    width: usize,
    depth: impl Fn(usize, usize) -> f32 + Sync,
    to_int: impl Fn(f64) -> T + Sync,
) {
    out.par_chunks_mut(width).enumerate().for_each(|(y, row)| {
        for (x, v) in row.iter_mut().enumerate() {
            let z = depth(x, y) as f64;
            *v = to_int(if z.is_nan() { 0.0 } else { z.clamp(0.0, 1.0) });
        }
    });
}

/// The bound buffer as a byte slice covering every pixel parvo touches:
/// `stride * (height - 1) + width * bpp` bytes.
///
/// # Safety
/// `buf.ptr` must be valid for reads and writes of that many bytes for
/// `'a`, with no other access meanwhile (OSMesa's contract: the buffer holds
/// at least row length x height pixels and stays valid while bound; parvo
/// only touches it with the context lock held).
unsafe fn client_bytes<'a>(buf: &ClientBuffer, stride: usize, bpp: usize) -> &'a mut [u8] {
    let len = stride * (buf.height as usize - 1) + buf.width as usize * bpp;
    // SAFETY: per this function's contract, `buf.ptr` is valid for `len`
    // bytes and not otherwise accessed while the slice lives.
    unsafe { std::slice::from_raw_parts_mut(buf.ptr, len) }
}
