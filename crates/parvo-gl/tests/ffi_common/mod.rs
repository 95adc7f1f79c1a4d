//! Shared helpers of the C ABI tests: an OSMesa context bound to a Vec<u8>.
#![allow(dead_code, unused_imports)]

pub use parvo_gl::ffi::dims::*;
pub use parvo_gl::ffi::draw::*;
pub use parvo_gl::ffi::fragops::*;
pub use parvo_gl::ffi::glu::*;
pub use parvo_gl::ffi::lighting::*;
pub use parvo_gl::ffi::matrix::*;
pub use parvo_gl::ffi::osmesa::*;
pub use parvo_gl::ffi::pixels::*;
pub use parvo_gl::ffi::query::*;
pub use parvo_gl::ffi::raster::*;
pub use parvo_gl::ffi::shadow::*;
pub use parvo_gl::ffi::state::*;
pub use parvo_gl::ffi::texgen::*;
pub use parvo_gl::ffi::texture::*;
pub use parvo_gl::ffi::vertex::*;
pub use parvo_gl::ffi::OSMesaContext;
pub use parvo_gl::gl::*;

/// An RGBA OSMesa context current on this thread, drawing into `buf`.
pub struct Session {
    pub ctx: OSMesaContext,
    pub buf: Vec<u8>,
    pub width: i32,
    pub height: i32,
}

impl Session {
    /// A `width` x `height` context with a 24-bit depth buffer.
    pub fn new(width: i32, height: i32) -> Session {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, std::ptr::null_mut());
        assert!(!ctx.is_null());
        let mut s = Session {
            ctx,
            buf: vec![0; (width * height * 4) as usize],
            width,
            height,
        };
        // SAFETY: the buffer holds width * height RGBA pixels and outlives
        // the binding (the session destroys the context first).
        let ok = unsafe {
            OSMesaMakeCurrent(
                s.ctx,
                s.buf.as_mut_ptr().cast(),
                GL_UNSIGNED_BYTE,
                width,
                height,
            )
        };
        assert_eq!(ok, GL_TRUE);
        s
    }

    /// Pixel (x, y) of the caller buffer, bottom row first (OSMESA_Y_UP).
    pub fn pixel(&self, x: i32, y: i32) -> [u8; 4] {
        let i = ((y * self.width + x) * 4) as usize;
        [
            self.buf[i],
            self.buf[i + 1],
            self.buf[i + 2],
            self.buf[i + 3],
        ]
    }
}

impl Drop for Session {
    fn drop(&mut self) {
        OSMesaDestroyContext(self.ctx);
    }
}

/// Sets up a pixel-exact 2D projection: one unit per pixel.
pub fn pixel_projection(w: i32, h: i32) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, w as f64, 0.0, h as f64, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/// Draws the axis-aligned rectangle [x0, x1] x [y0, y1] as a quad.
pub fn rect(x0: f32, y0: f32, x1: f32, y1: f32) {
    glBegin(GL_QUADS);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
}

/// glGetError, asserting it is `expected`, then that the flag is clear.
#[track_caller]
pub fn expect_error(expected: GLenum) {
    assert_eq!(glGetError(), expected, "glGetError");
    assert_eq!(
        glGetError(),
        GL_NO_ERROR,
        "error flag should be clear after glGetError"
    );
}

/// A new texture object bound to GL_TEXTURE_2D with `texels` (`width` x
/// `height` RGBA bytes, rows tightly packed) as its level 0 and `filter`
/// as both its minification and magnification filter; returns its name.
pub fn bind_rgba8_texture(width: i32, height: i32, texels: &[u8], filter: GLenum) -> GLuint {
    assert_eq!(texels.len(), (4 * width * height) as usize);
    let mut name = 0;
    // SAFETY: one name; `texels` holds the image (rows of 4·width bytes,
    // which any unpack alignment allows).
    unsafe {
        glGenTextures(1, &mut name);
        glBindTexture(GL_TEXTURE_2D, name);
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as GLint,
            width,
            height,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            texels.as_ptr().cast(),
        );
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter as GLint);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter as GLint);
    name
}
