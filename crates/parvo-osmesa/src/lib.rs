//! # parvo-osmesa
//!
//! parvo as a drop-in for Mesa's off-screen GL library: this crate builds
//! `libOSMesa.so` with Mesa's soname, `libOSMesa.so.8`, exporting every
//! GL, GLU and OSMesa entry point of [`parvo_gl`]'s C ABI. A program
//! built against Mesa's libOSMesa (`cc prog.c -lOSMesa -lGLU`) runs on
//! parvo unchanged when the loader finds this library first
//! (`LD_LIBRARY_PATH`, or an install prefix). `cargo xtask install
//! --prefix DIR` lays it out with parvo's headers (`include/GL/gl.h`,
//! `glu.h`, `osmesa.h`, declaring exactly what the library exports) and
//! `lib/pkgconfig/osmesa.pc`.
//!
//! The crate has no code of its own. rustc exports the `#[no_mangle]`
//! functions of the `parvo_gl` rlib from this cdylib as it does from
//! `libparvo_gl.so`; `tests/exports.rs` checks that the two libraries
//! export the same symbols and that OSMesaGetProcAddress finds each.

// The library must be called OSMesa, as Mesa's is.
#![allow(non_snake_case)]

/// The C ABI whose entry points this library exports.
pub use parvo_gl;

/// The library's soname (Mesa's), set by `build.rs`.
pub const SONAME: &str = "libOSMesa.so.8";
