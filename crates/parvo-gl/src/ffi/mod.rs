//! The C ABI: GL 1.x, GLU and OSMesa entry points under their C names and
//! signatures, so that a C program written for Mesa's OSMesa links against
//! `libparvo_gl.so` alone. The `parvo-osmesa` crate exports the same entry
//! points as `libOSMesa.so.8`, Mesa's name, so that programs already built
//! against Mesa run on parvo unchanged.
//!
//! Every entry point is a thin decoder: it checks the C arguments (NULL
//! pointers, negative sizes, enum values), turns them into the typed Rust
//! API of [`crate::Context`], and records GL errors the C way (glGetError).
//! Rules kept by every entry point:
//! - no panic crosses into C (`guard` catches it, sets GL_INVALID_OPERATION
//!   or GL_OUT_OF_MEMORY and returns a safe default);
//! - with no current context a call does nothing and returns 0 / NULL;
//! - pointers are NULL-checked wherever GL allows NULL (a NULL vector
//!   argument is ignored), and OSMesa handles are validated against the
//!   registry of live contexts before use.
//!
//! Each module ends with its `exports!` list (see `exports`): the names of
//! the entry points it defines and its ARB/EXT aliases, each paired with
//! its core function (the macro generates the alias's wrapper). `procs`
//! joins the modules' lists into OSMesaGetProcAddress's table,
//! [`exported_names`] and [`aliases`]. A new entry point joins the C ABI
//! by being defined and listed once in its module's `exports!`.

// First, so that every module below can use `exports!`.
#[macro_use]
mod exports;

pub mod accum;
mod arrays;
pub mod attrib;
mod binding;
pub mod buffer_format;
pub mod buffers;
pub mod clip_planes;
pub mod color_buffers;
pub mod color_index;
pub mod compressed;
mod cube;
mod current;
mod decode;
pub mod dims;
pub mod draw;
pub mod eval;
pub mod fragops;
pub mod geometry;
pub mod glu;
mod guard;
mod internal_format;
pub mod lighting;
pub mod lists;
pub mod matrix;
pub mod multisample;
pub mod osmesa;
pub mod pixels;
mod procs;
mod proxy;
pub mod queries;
pub mod query;
pub mod raster;
pub mod raster_pos;
pub mod residency;
pub mod select;
pub mod shadow;
pub mod state;
pub mod stencil;
pub mod texgen;
pub mod texture;
pub mod vertex;

pub use current::{osmesa_context, OSMesaContext};

/// The C name of every entry point the C ABI exports (OSMesaGetProcAddress
/// finds each), for tools and tests that check a build of the library.
pub fn exported_names() -> &'static [&'static str] {
    procs::NAMES
}

/// Every alias the C ABI exports (an ARB, EXT… name of a core entry
/// point) paired with the core entry point's name: the alias is a wrapper
/// that calls the core function, declared once in its module's `exports!`.
pub fn aliases() -> &'static [(&'static str, &'static str)] {
    procs::ALIASES
}

use crate::gl::*;
use crate::{Context, GlError};
use binding::OsContext;
use decode::GlEnum;

/// Runs an entry point's body `f` on the current context, inside the panic
/// guard; with no current context returns `default`.
pub(crate) fn with_gl<R: Copy>(default: R, f: impl FnOnce(&mut OsContext) -> R) -> R {
    guard::guard(default, || current::with_current(default, f))
}

/// As [`with_gl`], for a result that is not `Copy`.
pub(crate) fn with_gl_any<R>(default: R, f: impl FnOnce(&mut OsContext) -> R) -> R {
    guard::guard(None, || current::with_current(None, |os| Some(f(os)))).unwrap_or(default)
}

/// Runs a command that display lists compile (GL 1.5 §5.4): `f` runs on
/// the current context now, or is recorded into the list being compiled
/// (and run too under GL_COMPILE_AND_EXECUTE). Every argument `f` needs
/// must be captured by value: pointer arguments are read before `f` is
/// made, when the command is issued. A call from C is at the top of any
/// list nesting, so the nesting depth starts at 0.
pub(crate) fn gl_cmd(f: impl Fn(&mut OsContext) + Send + Sync + 'static) {
    with_gl((), |os| {
        crate::lists::reset_depth(os);
        crate::lists::submit(os, f)
    })
}

/// The Rust error for a GL error code (GL_INVALID_OPERATION for an unknown
/// code, which only a bug could produce).
pub(crate) fn gl_error_from_code(code: GLenum) -> GlError {
    match code {
        GL_INVALID_ENUM => GlError::InvalidEnum,
        GL_INVALID_VALUE => GlError::InvalidValue,
        GL_STACK_OVERFLOW => GlError::StackOverflow,
        GL_STACK_UNDERFLOW => GlError::StackUnderflow,
        GL_OUT_OF_MEMORY => GlError::OutOfMemory,
        _ => GlError::InvalidOperation,
    }
}

/// For a command not allowed between glBegin and glEnd: records
/// GL_INVALID_OPERATION and returns `true` if a glBegin is open.
pub(crate) fn refuse_in_begin(os: &mut OsContext) -> bool {
    if os.in_begin() {
        os.gl.record_error(GlError::InvalidOperation);
        true
    } else {
        false
    }
}

/// Decodes enum argument `v` of a command not allowed between glBegin and
/// glEnd: GL_INVALID_OPERATION inside glBegin (the command is refused
/// whatever its arguments), else GL_INVALID_ENUM if `v` names no variant.
pub(crate) fn decode<T: GlEnum>(os: &mut OsContext, v: GLenum) -> Option<T> {
    if refuse_in_begin(os) {
        return None;
    }
    decode_any(&mut os.gl, v)
}

/// Decodes enum argument `v`, recording GL_INVALID_ENUM if it names no
/// variant (for commands allowed anywhere).
pub(crate) fn decode_any<T: GlEnum>(gl: &mut Context, v: GLenum) -> Option<T> {
    let t = T::from_gl(v);
    if t.is_none() {
        gl.record_error(GlError::InvalidEnum);
    }
    t
}

/// Records `e` unless an error is pending.
pub(crate) fn fail(os: &mut OsContext, e: GlError) {
    os.gl.record_error(e);
}

/// Reads `N` values of `T` from a C vector argument, or `None` for NULL.
///
/// # Safety
/// `p` must be NULL or point to `N` readable values of `T` (alignment is
/// not required).
pub(crate) unsafe fn read_vec<T: Copy, const N: usize>(p: *const T) -> Option<[T; N]> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-NULL, and the caller guarantees N readable values.
    Some(unsafe { p.cast::<[T; N]>().read_unaligned() })
}

/// Writes `values` to a C output array unless it is NULL.
///
/// # Safety
/// `p` must be NULL or point to room for `values.len()` values of `T`.
pub(crate) unsafe fn write_out<T: Copy>(p: *mut T, values: &[T]) {
    if p.is_null() {
        return;
    }
    for (k, &v) in values.iter().enumerate() {
        // SAFETY: non-NULL, with room for every value, per the contract.
        unsafe { p.add(k).write_unaligned(v) };
    }
}

/// A C component type of the glVertex / glColor / glNormal families, with
/// its two conversions to float (GL 1.5 §2.7 and table 2.6).
pub(crate) trait Component: Copy {
    /// The value as it is (vertices, texture coordinates).
    fn direct(self) -> f32;
    /// The value normalized per table 2.6 (colours, normals); floats pass.
    fn norm(self) -> f32;
}

macro_rules! int_component {
    ($($t:ty: $bits:literal, $signed:literal);* $(;)?) => {$(
        impl Component for $t {
            fn direct(self) -> f32 {
                self as f32
            }
            fn norm(self) -> f32 {
                arrays::int_to_float(self as i64, $bits, $signed, arrays::Conversion::Normalized)
            }
        }
    )*};
}

int_component!(i8: 8, true; u8: 8, false; i16: 16, true; u16: 16, false; i32: 32, true; u32: 32, false);

impl Component for f32 {
    fn direct(self) -> f32 {
        self
    }
    fn norm(self) -> f32 {
        self
    }
}

impl Component for f64 {
    fn direct(self) -> f32 {
        self as f32
    }
    fn norm(self) -> f32 {
        self as f32
    }
}

/// The texture unit index named by GL_TEXTURE0 + i, if below
/// GL_MAX_TEXTURE_UNITS.
pub(crate) fn texture_unit(texture: GLenum) -> Option<usize> {
    let unit = texture.checked_sub(GL_TEXTURE0)? as usize;
    (unit < parvo::MAX_TEXTURE_UNITS).then_some(unit)
}
