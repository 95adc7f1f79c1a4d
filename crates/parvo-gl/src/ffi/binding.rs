//! One OSMesa context: the GL context, and the caller's colour buffer it
//! is bound to.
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
//!   the buffer held);
//! - after rendering, the framebuffer is copied out to the buffer by
//!   `glFinish`, `glFlush`, `glReadPixels`, `OSMesaGetColorBuffer`, and when
//!   `OSMesaMakeCurrent` binds another buffer or context (switching away).
//!
//! A C program that reads its buffer after `glFinish` (as OSMesa programs
//! do) therefore sees exactly the picture. Destroying a context does not
//! write to its buffer, since the caller may already have freed it.

use super::arrays::ClientArrays;
use crate::gl::*;
use crate::Context;
use parvo::framebuffer::TILE;
use parvo::Framebuffer;
use rayon::prelude::*;
use std::collections::BTreeSet;

/// The byte layout of one pixel in the caller's buffer (the OSMesa format).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum ColorLayout {
    /// OSMESA_RGBA: R, G, B, A.
    Rgba,
    /// OSMESA_BGRA: B, G, R, A.
    Bgra,
    /// OSMESA_ARGB: A, R, G, B.
    Argb,
    /// OSMESA_RGB: R, G, B.
    Rgb,
    /// OSMESA_BGR: B, G, R.
    Bgr,
}

impl ColorLayout {
    /// The layout of an OSMesa format, or `None` for one parvo lacks
    /// (OSMESA_COLOR_INDEX, OSMESA_RGB_565, anything else).
    pub(crate) fn from_osmesa(format: GLenum) -> Option<ColorLayout> {
        Some(match format {
            OSMESA_RGBA => ColorLayout::Rgba,
            OSMESA_BGRA => ColorLayout::Bgra,
            OSMESA_ARGB => ColorLayout::Argb,
            OSMESA_RGB => ColorLayout::Rgb,
            OSMESA_BGR => ColorLayout::Bgr,
            _ => return None,
        })
    }

    /// The OSMesa format value (OSMESA_FORMAT).
    pub(crate) fn to_osmesa(self) -> GLenum {
        match self {
            ColorLayout::Rgba => OSMESA_RGBA,
            ColorLayout::Bgra => OSMESA_BGRA,
            ColorLayout::Argb => OSMESA_ARGB,
            ColorLayout::Rgb => OSMESA_RGB,
            ColorLayout::Bgr => OSMESA_BGR,
        }
    }

    /// For each byte of a stored pixel, the RGBA component it holds.
    fn components(self) -> &'static [usize] {
        match self {
            ColorLayout::Rgba => &[0, 1, 2, 3],
            ColorLayout::Bgra => &[2, 1, 0, 3],
            ColorLayout::Argb => &[3, 0, 1, 2],
            ColorLayout::Rgb => &[0, 1, 2],
            ColorLayout::Bgr => &[2, 1, 0],
        }
    }

    /// Bytes per pixel.
    pub(crate) fn bytes_per_pixel(self) -> usize {
        self.components().len()
    }
}

/// The caller's colour buffer (from `OSMesaMakeCurrent`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct ClientBuffer {
    /// First byte of the buffer (never NULL).
    pub ptr: *mut u8,
    /// Width in pixels (at least 1).
    pub width: u32,
    /// Height in pixels (at least 1).
    pub height: u32,
}

// SAFETY: the pointer is only dereferenced while the owning context's mutex
// is held, and OSMesa's contract makes the caller keep the buffer alive and
// unaliased by other writers while it is bound; moving the address between
// threads is then harmless.
unsafe impl Send for ClientBuffer {}

/// An OSMesa context: GL state plus what OSMesa adds around it.
pub(crate) struct OsContext {
    /// The GL state machine and its framebuffer.
    pub gl: Context,
    /// The pixel layout of bound buffers.
    pub layout: ColorLayout,
    /// The depth bits asked for at creation (reported by GL_DEPTH_BITS).
    pub depth_bits: i32,
    /// The bound buffer, once `OSMesaMakeCurrent` has given one.
    pub buffer: Option<ClientBuffer>,
    /// OSMESA_ROW_LENGTH: pixels per buffer row; 0 means the width.
    pub row_length: i32,
    /// OSMESA_Y_UP: whether the buffer's first row is the bottom one.
    pub y_up: bool,
    /// Whether the first binding has set the viewport yet.
    pub viewport_initialized: bool,
    /// Whether the framebuffer holds rendering not yet copied to the buffer.
    pub dirty: bool,
    /// The levels of GL_PROXY_TEXTURE_2D (`ffi/proxy.rs`).
    pub proxy_levels: Vec<super::proxy::ProxyLevel>,
    /// Set by OSMesaDestroyContext; a destroyed context ignores all calls.
    pub destroyed: bool,
    /// The client-side vertex arrays (glVertexPointer and friends).
    pub arrays: ClientArrays,
    /// GL capabilities parvo accepts but does not implement (GL_LIGHTING,
    /// GL_FOG, ...) that are enabled, so that glIsEnabled reports them.
    pub other_caps: BTreeSet<GLenum>,
    /// The `internalformat` each texture level was specified with.
    pub internal_formats: super::internal_format::InternalFormats,
    /// The converted arrays and indices of the last vertex-array draw, kept
    /// for the next one.
    pub converted: super::draw::Converted,
}

impl OsContext {
    /// A new, unbound context.
    pub(crate) fn new(gl: Context, layout: ColorLayout, depth_bits: i32) -> OsContext {
        OsContext {
            gl,
            layout,
            depth_bits,
            buffer: None,
            row_length: 0,
            y_up: true,
            viewport_initialized: false,
            dirty: false,
            proxy_levels: Vec::new(),
            destroyed: false,
            arrays: ClientArrays::default(),
            other_caps: BTreeSet::new(),
            internal_formats: Default::default(),
            converted: Default::default(),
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

    /// Whether a glBegin is open.
    pub(crate) fn in_begin(&self) -> bool {
        self.gl.in_begin()
    }

    /// Binds the caller's buffer: resizes the framebuffer if the size
    /// changed, loads the buffer's pixels, and on the first binding sets
    /// the viewport and scissor box to the whole buffer (as Mesa does).
    pub(crate) fn bind(&mut self, buf: ClientBuffer) -> Result<(), parvo::Error> {
        let fb = self.gl.framebuffer();
        if fb.width() != buf.width || fb.height() != buf.height {
            self.gl.resize(buf.width, buf.height)?;
        }
        self.buffer = Some(buf);
        self.load_from_client();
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
        row as usize * self.layout.bytes_per_pixel()
    }

    /// The buffer row that holds window row `y` (OSMESA_Y_UP).
    fn buffer_row(&self, buf: &ClientBuffer, y: u32) -> usize {
        if self.y_up {
            y as usize
        } else {
            (buf.height - 1 - y) as usize
        }
    }

    /// Copies the framebuffer's colour out to the bound buffer, if there is
    /// rendering not yet copied.
    pub(crate) fn sync_to_client(&mut self) {
        if !self.dirty {
            return;
        }
        self.dirty = false;
        let Some(buf) = self.buffer else { return };
        let fb = self.gl.framebuffer();
        if fb.width() != buf.width || fb.height() != buf.height {
            return;
        }
        let comps = self.layout.components();
        let bpp = comps.len();
        let stride = self.stride(&buf);
        // SAFETY: `buf` is the bound buffer; OSMesaMakeCurrent checked it is
        // non-NULL and the caller keeps it valid while bound.
        let bytes = unsafe { client_bytes(&buf, stride, bpp) };
        let rgba = comps == [0, 1, 2, 3];
        let (height, y_up) = (buf.height, self.y_up);
        let tiles_x = fb.tiles_x() as usize;
        let tiles = fb.tiles();
        // Bands of TILE buffer rows in parallel: each band is its own
        // disjoint part of the buffer.
        bytes
            .par_chunks_mut(stride * TILE as usize)
            .enumerate()
            .for_each(|(band, rows)| {
                let mut texels = [[0u8; 4]; TILE as usize];
                for (k, row) in rows.chunks_mut(stride).enumerate() {
                    let r = band * TILE as usize + k;
                    let y = if y_up {
                        r as u32
                    } else {
                        height - 1 - r as u32
                    };
                    let first = (y / TILE) as usize * tiles_x;
                    for tile in &tiles[first..first + tiles_x] {
                        if rgba {
                            // The common layout: a tile row is the buffer's
                            // bytes.
                            let at = tile.x0 as usize * 4;
                            tile.read_row_bytes(y, &mut row[at..at + tile.width as usize * 4]);
                            continue;
                        }
                        tile.read_row(y, &mut texels);
                        let texels = &texels[..tile.width as usize];
                        for (dx, c) in texels.iter().enumerate() {
                            let at = (tile.x0 as usize + dx) * bpp;
                            for (k, &comp) in comps.iter().enumerate() {
                                row[at + k] = c[comp];
                            }
                        }
                    }
                }
            });
    }

    /// Loads the bound buffer's pixels into the framebuffer's colour.
    pub(crate) fn load_from_client(&mut self) {
        let Some(buf) = self.buffer else { return };
        let comps = self.layout.components();
        let bpp = comps.len();
        let stride = self.stride(&buf);
        let rows: Vec<usize> = (0..buf.height).map(|y| self.buffer_row(&buf, y)).collect();
        // SAFETY: `buf` is the bound buffer, just validated by
        // OSMesaMakeCurrent; the caller keeps it valid while bound.
        let bytes: &[u8] = unsafe { client_bytes(&buf, stride, bpp) };
        let fb: &mut Framebuffer = self.gl.framebuffer_mut();
        if fb.width() != buf.width || fb.height() != buf.height {
            return;
        }
        for tile in fb.tiles_mut() {
            for y in tile.y0..tile.y0 + tile.height {
                let row = rows[y as usize] * stride;
                for dx in 0..tile.width {
                    let at = row + (tile.x0 + dx) as usize * bpp;
                    let mut c = [0, 0, 0, 255];
                    for (k, &comp) in comps.iter().enumerate() {
                        c[comp] = bytes[at + k];
                    }
                    tile.set_color(tile.x0 + dx, y, c);
                }
            }
        }
        self.dirty = false;
    }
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
