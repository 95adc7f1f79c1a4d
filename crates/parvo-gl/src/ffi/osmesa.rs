//! The OSMesa entry points (Mesa's `<GL/osmesa.h>`): off-screen contexts
//! rendering into a buffer the caller owns.
//!
//! They take and return what Mesa's do (its gallium OSMesa, as in Mesa
//! 22.3), so that a program written for Mesa runs unchanged; see
//! [`super::buffer_format`] for the buffer formats and types and the
//! `ffi::binding` module for how the caller's buffer and the depth values
//! are kept in step with parvo's framebuffer. Where Mesa would crash or
//! leave the result undefined, parvo refuses safely:
//! - a NULL, stale or foreign context handle is refused (NULL, GL_FALSE,
//!   zeros), never followed; OSMesaPixelStore and OSMesaGetIntegerv with no
//!   current context do nothing;
//! - a NULL attribute list is an empty one; an unknown attribute, format,
//!   profile or a version parvo does not have makes creation fail;
//! - a context current on another thread cannot be made current (GL_FALSE);
//! - `sharelist` must be NULL or a live context, but nothing is shared;
//! - stencil bits with depth bits give a 24-bit depth buffer and an 8-bit
//!   stencil buffer (Mesa's Z24_S8); stencil bits without depth bits give
//!   neither, as in Mesa; accumulation bits give a 16-bit signed
//!   accumulation buffer (`parvo::accum`), as Mesa's;
//! - OSMesaColorClamp has no effect: parvo's colours are always clamped.
//!
//! A buffer too small for the width, height, row length and type given to
//! OSMesaMakeCurrent cannot be detected (C passes only a pointer); as with
//! Mesa, parvo then writes past its end.

use super::binding::{depth_buffer_bits, ClientBuffer, OsContext};
use super::buffer_format::{OsFormat, PixelLayout};
use super::current::{self, OSMesaContext};
use super::guard::guard;
use super::query::GL_API_VERSION;
use crate::gl::*;
use crate::Context;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::ptr;

/// `OSMESAproc`: the type OSMesaGetProcAddress returns.
#[allow(non_camel_case_types)]
pub type OSMESAproc = Option<unsafe extern "C" fn()>;

/// The depth bits OSMesaCreateContext asks for, as Mesa's does.
const DEFAULT_DEPTH_BITS: GLint = 24;
/// The stencil bits OSMesaCreateContext asks for.
const DEFAULT_STENCIL_BITS: GLint = 8;

/// The largest buffer side (OSMESA_MAX_WIDTH, OSMESA_MAX_HEIGHT).
const MAX_SIZE: GLint = parvo::MAX_TEXTURE_SIZE as GLint;

fn create(
    format: GLenum,
    depth_bits: GLint,
    stencil_bits: GLint,
    accum_bits: GLint,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    let Some(format) = OsFormat::from_osmesa(format) else {
        return ptr::null_mut();
    };
    if !sharelist.is_null() && current::lookup(sharelist).is_none() {
        return ptr::null_mut();
    }
    if depth_bits < 0 || stencil_bits < 0 || accum_bits < 0 {
        return ptr::null_mut();
    }
    let Ok(gl) = Context::new(1, 1) else {
        return ptr::null_mut();
    };
    let depth = depth_buffer_bits(depth_bits, stencil_bits);
    let mut os = OsContext::new(gl, format, depth);
    os.gl.set_stencil_buffer(stencil_bits > 0 && depth > 0);
    os.gl.set_accum_buffer(accum_bits > 0);
    current::register(os)
}

/// `OSMesaCreateContext`: a context for buffers of `format` (an
/// OSMESA_RGBA, BGRA, ARGB, RGB, BGR, RGB_565 or COLOR_INDEX value), with
/// a 24-bit depth buffer. Returns NULL for an unknown format or an invalid
/// `sharelist`.
#[no_mangle]
pub extern "C" fn OSMesaCreateContext(format: GLenum, sharelist: OSMesaContext) -> OSMesaContext {
    guard(ptr::null_mut(), || {
        create(
            format,
            DEFAULT_DEPTH_BITS,
            DEFAULT_STENCIL_BITS,
            0,
            sharelist,
        )
    })
}

/// `OSMesaCreateContextExt`: as OSMesaCreateContext, with the depth,
/// stencil and accumulation sizes given (negative sizes fail). The depth
/// buffer is chosen as Mesa chooses it: 24 bits for 24 or more (or any
/// depth with stencil), 16 for 16 to 23, none otherwise.
#[no_mangle]
pub extern "C" fn OSMesaCreateContextExt(
    format: GLenum,
    depth_bits: GLint,
    stencil_bits: GLint,
    accum_bits: GLint,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    guard(ptr::null_mut(), || {
        create(format, depth_bits, stencil_bits, accum_bits, sharelist)
    })
}

/// `OSMesaCreateContextAttribs`: a context from a zero-terminated list of
/// (attribute, value) pairs: OSMESA_FORMAT (default OSMESA_RGBA),
/// OSMESA_DEPTH_BITS, OSMESA_STENCIL_BITS, OSMESA_ACCUM_BITS (default 0),
/// OSMESA_PROFILE (OSMESA_COMPAT_PROFILE only: parvo has no core profile),
/// OSMESA_CONTEXT_MAJOR_VERSION and _MINOR_VERSION (default 1.0; at most
/// the version glGetString(GL_VERSION) reports). Anything else fails
/// (NULL), as do a negative size or a version below 1.0. A NULL list is
/// an empty one.
///
/// # Safety
/// `attrib_list` must be NULL or point to pairs ending with a 0 attribute.
#[no_mangle]
pub unsafe extern "C" fn OSMesaCreateContextAttribs(
    attrib_list: *const c_int,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    guard(ptr::null_mut(), || {
        let (mut format, mut depth, mut stencil, mut accum) = (OSMESA_RGBA, 0, 0, 0);
        let (mut major, mut minor) = (1, 0);
        if !attrib_list.is_null() {
            let mut i = 0;
            loop {
                // SAFETY: the caller's list holds pairs until a 0 attribute;
                // we read a value only after a non-zero attribute.
                let attr = unsafe { *attrib_list.add(i) };
                if attr == 0 {
                    break;
                }
                // SAFETY: as above: a non-zero attribute is followed by its value.
                let value = unsafe { *attrib_list.add(i + 1) };
                match attr as GLenum {
                    OSMESA_FORMAT => format = value as GLenum,
                    OSMESA_DEPTH_BITS => depth = value,
                    OSMESA_STENCIL_BITS => stencil = value,
                    OSMESA_ACCUM_BITS => accum = value,
                    OSMESA_PROFILE if value as GLenum == OSMESA_COMPAT_PROFILE => {}
                    OSMESA_CONTEXT_MAJOR_VERSION if value >= 1 => major = value,
                    OSMESA_CONTEXT_MINOR_VERSION if value >= 0 => minor = value,
                    _ => return ptr::null_mut(),
                }
                i += 2;
            }
        }
        if (major, minor) > GL_API_VERSION {
            return ptr::null_mut();
        }
        create(format, depth, stencil, accum, sharelist)
    })
}

/// `OSMesaDestroyContext`: frees `ctx`; if it is current on this thread,
/// no context is current afterwards. Unknown handles are ignored. The
/// context's buffer is not written (the caller may have freed it), and the
/// depth values OSMesaGetDepthBuffer handed out are freed.
#[no_mangle]
pub extern "C" fn OSMesaDestroyContext(ctx: OSMesaContext) {
    guard((), || {
        let Some(shared) = current::unregister(ctx) else {
            return;
        };
        {
            let mut os = current::lock(&shared);
            os.destroyed = true;
            os.depth_values = None;
        }
        if matches!(current::current(), Some((h, _)) if h == ctx) {
            current::set_current(None);
        }
    })
}

/// `OSMesaMakeCurrent`: binds `ctx` to the caller's `buffer` of `width` x
/// `height` pixels of `type` and makes it current on this thread. `ctx`
/// and `buffer` both NULL releases the current context. On the first
/// binding the viewport and scissor box are set to the whole buffer;
/// later bindings keep them, whatever the size (as in Mesa). Returns
/// GL_FALSE, changing nothing, for an unknown or destroyed context, a
/// context current on another thread, a NULL buffer, a type the context's
/// format does not take (see [`super::buffer_format`]), or a size under 1
/// or over OSMESA_MAX_WIDTH/HEIGHT.
///
/// # Safety
/// `buffer` must hold `max(row length, width) * height` pixels of the
/// format and type, and stay valid until the context is bound elsewhere,
/// released or destroyed.
#[no_mangle]
pub unsafe extern "C" fn OSMesaMakeCurrent(
    ctx: OSMesaContext,
    buffer: *mut c_void,
    ty: GLenum,
    width: GLsizei,
    height: GLsizei,
) -> GLboolean {
    guard(GL_FALSE, || {
        if ctx.is_null() && buffer.is_null() {
            release_current();
            return GL_TRUE;
        }
        let Some(shared) = current::lookup(ctx) else {
            return GL_FALSE;
        };
        let me = std::thread::current().id();
        let (format, owner) = {
            let os = current::lock(&shared);
            (os.format, os.owner)
        };
        let Some(layout) = PixelLayout::new(format, ty) else {
            return GL_FALSE;
        };
        let taken = |owner: Option<std::thread::ThreadId>| owner.is_some_and(|t| t != me);
        if buffer.is_null()
            || !(1..=MAX_SIZE).contains(&width)
            || !(1..=MAX_SIZE).contains(&height)
            || taken(owner)
        {
            return GL_FALSE;
        }
        release_current();
        let mut os = current::lock(&shared);
        // Another thread may have taken it since the check above.
        if taken(os.owner) || os.destroyed {
            return GL_FALSE;
        }
        let bound = os.bind(ClientBuffer {
            ptr: buffer.cast(),
            width: width as u32,
            height: height as u32,
            ty,
            layout,
        });
        if bound.is_err() {
            return GL_FALSE;
        }
        os.owner = Some(me);
        drop(os);
        current::set_current(Some((ctx, shared)));
        GL_TRUE
    })
}

/// Copies the current context's rendering to its buffer and un-currents it.
fn release_current() {
    if let Some((_, old)) = current::current() {
        current::lock(&old).sync_to_client();
    }
    current::set_current(None);
}

/// `OSMesaGetCurrentContext`: this thread's current context, or NULL.
#[no_mangle]
pub extern "C" fn OSMesaGetCurrentContext() -> OSMesaContext {
    guard(ptr::null_mut(), || match current::current() {
        Some((h, shared)) if !current::lock(&shared).destroyed => h,
        _ => ptr::null_mut(),
    })
}

/// `OSMesaPixelStore`: OSMESA_ROW_LENGTH (pixels per buffer row, 0 = the
/// width) or OSMESA_Y_UP (non-zero: the buffer's first row is the bottom
/// one) of the current context. Other names, a negative row length, or no
/// current context change nothing. No GL error is recorded, as in Mesa
/// (OSMesa calls are not GL commands: a GL error here would surface at the
/// program's next glGetError, after some unrelated command).
#[no_mangle]
pub extern "C" fn OSMesaPixelStore(pname: GLint, value: GLint) {
    guard((), || {
        current::with_current((), |os| {
            // Rendering so far is laid out with the old settings.
            os.sync_to_client();
            match pname as GLenum {
                OSMESA_ROW_LENGTH if value >= 0 => os.row_length = value,
                OSMESA_Y_UP => os.y_up = value != 0,
                _ => {}
            }
        })
    })
}

/// `OSMesaGetIntegerv`: OSMESA_WIDTH, HEIGHT (of the bound buffer, 0
/// before one), FORMAT, TYPE (the bound type, 0 before one), ROW_LENGTH,
/// Y_UP, MAX_WIDTH or MAX_HEIGHT of the current context into `*value`.
/// For an unknown name, a NULL `value` or no current context nothing is
/// written, and no GL error recorded (as in Mesa).
///
/// # Safety
/// `value` must be NULL or point to a writable GLint.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: GLint, value: *mut GLint) {
    guard((), || {
        current::with_current((), |os| {
            let (w, h, ty) = os.buffer.map_or((0, 0, 0), |b| {
                (b.width as GLint, b.height as GLint, b.ty as GLint)
            });
            let v = match pname as GLenum {
                OSMESA_WIDTH => w,
                OSMESA_HEIGHT => h,
                OSMESA_FORMAT => os.format.to_osmesa() as GLint,
                OSMESA_TYPE => ty,
                OSMESA_ROW_LENGTH => os.row_length,
                OSMESA_Y_UP => os.y_up as GLint,
                OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT => MAX_SIZE,
                _ => return,
            };
            // SAFETY: NULL or a writable GLint, per the contract.
            unsafe { put(value, v) };
        })
    })
}

/// Writes `v` to `p` unless `p` is NULL.
///
/// # Safety
/// `p` must be NULL or valid for a write of `T`.
unsafe fn put<T>(p: *mut T, v: T) {
    if !p.is_null() {
        // SAFETY: non-NULL, and the caller guarantees it is writable.
        unsafe { p.write_unaligned(v) };
    }
}

/// `OSMesaGetColorBuffer`: the buffer `c` is bound to, after copying the
/// rendering into it, with its size and the context's format. GL_FALSE
/// (and zeros) for an unknown or never bound context. NULL output pointers
/// are skipped.
///
/// # Safety
/// Each output pointer must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetColorBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    format: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    guard(GL_FALSE, || {
        let bound = current::lookup(c).and_then(|shared| {
            let mut os = current::lock(&shared);
            os.sync_to_client();
            os.buffer.map(|b| (b, os.format))
        });
        let (w, h, f, p, ok) = match bound {
            Some((b, format)) => (
                b.width as GLint,
                b.height as GLint,
                format.to_osmesa() as GLint,
                b.ptr.cast::<c_void>(),
                GL_TRUE,
            ),
            None => (0, 0, 0, ptr::null_mut(), GL_FALSE),
        };
        // SAFETY: each pointer is NULL or writable, per the contract.
        unsafe {
            put(width, w);
            put(height, h);
            put(format, f);
            put(buffer, p);
        }
        ok
    })
}

/// `OSMesaGetDepthBuffer`: the depth buffer of `c` as Mesa hands it out:
/// its size, the bytes per value (2 for a 16-bit depth buffer, 4 for a
/// 24-bit one) and a pointer to the values, bottom row first, each the
/// window z in [0, 1] times 2^bits − 1, rounded (a GLuint holds it in its
/// low 24 bits). The values are a copy of parvo's depth, taken now and
/// refreshed whenever the colour buffer is (glFinish, glFlush, ...); they
/// stay valid until the context is destroyed or bound to a buffer of
/// another size. GL_FALSE with zeros and NULL for a context without a
/// depth buffer, unknown, or never bound.
///
/// # Safety
/// Each output pointer must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetDepthBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    bytes_per_value: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    guard(GL_FALSE, || {
        let found = current::lookup(c).and_then(|shared| {
            let mut os = current::lock(&shared);
            let (w, h) = os.buffer.map(|b| (b.width, b.height))?;
            let (p, bpv, _) = os.export_depth()?.raw();
            Some((w as GLint, h as GLint, bpv as GLint, p))
        });
        let (w, h, bpv, p, ok) = match found {
            Some((w, h, bpv, p)) => (w, h, bpv, p, GL_TRUE),
            None => (0, 0, 0, ptr::null_mut(), GL_FALSE),
        };
        // SAFETY: each pointer is NULL or writable, per the contract.
        unsafe {
            put(width, w);
            put(height, h);
            put(bytes_per_value, bpv);
            put(buffer, p);
        }
        ok
    })
}

/// `OSMesaGetProcAddress`: the address of the exported GL, GLU or OSMesa
/// function called `name`, or NULL (also for a NULL name).
///
/// # Safety
/// `name` must be NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetProcAddress(name: *const c_char) -> OSMESAproc {
    guard(None, || {
        if name.is_null() {
            return None;
        }
        // SAFETY: non-NULL and NUL-terminated, per the contract.
        let name = unsafe { CStr::from_ptr(name) };
        let addr = super::procs::address_of(name.to_str().ok()?)?;
        // SAFETY: `addr` is the address of one of our `extern "C"`
        // functions; C casts the result back to that function's real type
        // before calling it, as with dlsym.
        Some(unsafe { std::mem::transmute::<*const (), unsafe extern "C" fn()>(addr) })
    })
}

/// `OSMesaColorClamp`: accepted, with no effect. Mesa lets a program turn
/// the clamping of fragment colours off for float buffers; parvo renders
/// in 8 bits per component, so its colours are always clamped to [0, 1]
/// (what OSMesaColorClamp(GL_TRUE) asks for).
#[no_mangle]
pub extern "C" fn OSMesaColorClamp(_enable: GLboolean) {}

/// `OSMesaPostprocess`: parvo has none of Mesa's post-processing filters;
/// accepted and ignored.
#[no_mangle]
pub extern "C" fn OSMesaPostprocess(
    _osmesa: OSMesaContext,
    _filter: *const c_char,
    _enable_value: std::ffi::c_uint,
) {
}

exports! {
    OSMesaCreateContext,
    OSMesaCreateContextExt,
    OSMesaCreateContextAttribs,
    OSMesaDestroyContext,
    OSMesaMakeCurrent,
    OSMesaGetCurrentContext,
    OSMesaPixelStore,
    OSMesaGetIntegerv,
    OSMesaGetColorBuffer,
    OSMesaGetDepthBuffer,
    OSMesaGetProcAddress,
    OSMesaColorClamp,
    OSMesaPostprocess,
}
