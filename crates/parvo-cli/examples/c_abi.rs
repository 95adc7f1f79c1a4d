//! The C face, called from Rust: the entry points `libparvo_gl.so` exports
//! (OSMesaCreateContextExt, OSMesaMakeCurrent, glClear, glBegin, glColor3f,
//! glVertex2f, glEnd, glFinish) drawing a triangle into the caller's
//! buffer, exactly as a C program linked against parvo (or Mesa's
//! libOSMesa) would; then the buffer written as a PNG. The C programs
//! under `examples/` do the same from C.
//!
//! `cargo run --example c_abi [OUT.png]`

use parvo_gl::ffi::{osmesa, query, state, vertex};
use parvo_gl::gl;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "c_abi.png".into());
    let (w, h) = (160usize, 120usize);
    let mut buffer = vec![0u8; w * h * 4];
    let ctx = osmesa::OSMesaCreateContextExt(gl::OSMESA_RGBA, 16, 0, 0, std::ptr::null_mut());
    if ctx.is_null() {
        return Err("OSMesaCreateContextExt failed".into());
    }
    // SAFETY: `buffer` holds w x h RGBA8 pixels and outlives the context,
    // which is destroyed below before `buffer` is read and dropped.
    let ok = unsafe {
        osmesa::OSMesaMakeCurrent(
            ctx,
            buffer.as_mut_ptr().cast(),
            gl::GL_UNSIGNED_BYTE,
            w as i32,
            h as i32,
        )
    };
    if ok != gl::GL_TRUE {
        return Err("OSMesaMakeCurrent failed".into());
    }
    state::glClearColor(0.1, 0.1, 0.15, 1.0);
    state::glClear(gl::GL_COLOR_BUFFER_BIT);
    vertex::glBegin(gl::GL_TRIANGLES);
    vertex::glColor3f(1.0, 0.2, 0.2);
    vertex::glVertex2f(-0.8, -0.8);
    vertex::glColor3f(0.2, 1.0, 0.2);
    vertex::glVertex2f(0.8, -0.8);
    vertex::glColor3f(0.2, 0.4, 1.0);
    vertex::glVertex2f(0.0, 0.8);
    vertex::glEnd();
    state::glFinish();
    let error = query::glGetError();
    osmesa::OSMesaDestroyContext(ctx);
    if error != gl::GL_NO_ERROR {
        return Err(format!("GL error 0x{error:04x}").into());
    }
    // OSMesa's buffer has row 0 at the bottom.
    let rows: Vec<u8> = buffer
        .chunks_exact(w * 4)
        .rev()
        .flatten()
        .copied()
        .collect();
    image::RgbaImage::from_raw(w as u32, h as u32, rows)
        .ok_or("buffer size")?
        .save(&out)?;
    println!("wrote {out}");
    Ok(())
}
