//! The OSMesa entry points (Mesa's `<GL/osmesa.h>`): off-screen contexts
//! rendering into a buffer the caller owns.
//!
//! See the `ffi::binding` module for how the caller's buffer is kept in step with
//! parvo's framebuffer. Differences from Mesa, all documented here:
//! - only GL_UNSIGNED_BYTE buffers, in OSMESA_RGBA, BGRA, ARGB, RGB or BGR
//!   (OSMESA_COLOR_INDEX and OSMESA_RGB_565 make context creation fail);
//! - `sharelist` must be NULL or a live context, but nothing is shared;
//! - OSMesaGetDepthBuffer reports no depth buffer (parvo's depth is f32,
//!   stored in tiles, and has no client-visible layout).

use super::binding::{ClientBuffer, ColorLayout, OsContext};
use super::current::{self, OSMesaContext};
use super::guard::guard;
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

fn create(
    format: GLenum,
    depth_bits: GLint,
    stencil_bits: GLint,
    accum_bits: GLint,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    let Some(layout) = ColorLayout::from_osmesa(format) else {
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
    // parvo has no stencil or accumulation buffer; asking for one is not
    // an error (GL_STENCIL_BITS then reports 0).
    current::register(OsContext::new(gl, layout, depth_bits))
}

/// `OSMesaCreateContext`: a context for buffers of `format`, with a depth
/// and a stencil buffer. Returns NULL for an unsupported format or an
/// invalid `sharelist`.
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
/// stencil and accumulation sizes given (negative sizes fail).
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
/// (attribute, value) pairs. Only the compatibility profile exists; a core
/// profile or a version over 2.1 fails.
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
        let mut major = 1;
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
                    OSMESA_PROFILE if value as GLenum != OSMESA_COMPAT_PROFILE => {
                        return ptr::null_mut()
                    }
                    OSMESA_PROFILE => {}
                    OSMESA_CONTEXT_MAJOR_VERSION => major = value,
                    OSMESA_CONTEXT_MINOR_VERSION => {}
                    _ => return ptr::null_mut(),
                }
                i += 2;
            }
        }
        if major > 2 {
            return ptr::null_mut();
        }
        create(format, depth, stencil, accum, sharelist)
    })
}

/// `OSMesaDestroyContext`: frees `ctx`; if it is current on this thread,
/// no context is current afterwards. Unknown handles are ignored. The
/// context's buffer is not written (the caller may have freed it).
#[no_mangle]
pub extern "C" fn OSMesaDestroyContext(ctx: OSMesaContext) {
    guard((), || {
        let Some(shared) = current::unregister(ctx) else {
            return;
        };
        current::lock(&shared).destroyed = true;
        if matches!(current::current(), Some((h, _)) if h == ctx) {
            current::set_current(None);
        }
    })
}

/// `OSMesaMakeCurrent`: binds `ctx` to the caller's `buffer` of `width` x
/// `height` pixels of `type` (GL_UNSIGNED_BYTE only) and makes it current
/// on this thread. `ctx` and `buffer` both NULL releases the current
/// context. On the first binding the viewport and scissor box are set to
/// the whole buffer. Returns GL_FALSE (changing nothing) for an unknown
/// context, a NULL buffer, another type, or a size under 1 or over
/// OSMESA_MAX_WIDTH/HEIGHT.
///
/// # Safety
/// `buffer` must hold `max(row length, width) * height` pixels and stay
/// valid until the context is bound elsewhere, released or destroyed.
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
        let max = parvo::MAX_TEXTURE_SIZE as GLsizei;
        if buffer.is_null()
            || ty != GL_UNSIGNED_BYTE
            || !(1..=max).contains(&width)
            || !(1..=max).contains(&height)
        {
            return GL_FALSE;
        }
        release_current();
        let mut os = current::lock(&shared);
        let bound = os.bind(ClientBuffer {
            ptr: buffer.cast(),
            width: width as u32,
            height: height as u32,
        });
        drop(os);
        if bound.is_err() {
            return GL_FALSE;
        }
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
/// width; negative is GL_INVALID_VALUE) or OSMESA_Y_UP (non-zero: the
/// buffer's first row is the bottom one) of the current context; other
/// names are GL_INVALID_ENUM.
#[no_mangle]
pub extern "C" fn OSMesaPixelStore(pname: GLint, value: GLint) {
    guard((), || {
        current::with_current((), |os| {
            // Rendering so far is laid out with the old settings.
            os.sync_to_client();
            match pname as GLenum {
                OSMESA_ROW_LENGTH if value < 0 => os.record_error_code(GL_INVALID_VALUE),
                OSMESA_ROW_LENGTH => os.row_length = value,
                OSMESA_Y_UP => os.y_up = value != 0,
                _ => os.record_error_code(GL_INVALID_ENUM),
            }
        })
    })
}

/// `OSMesaGetIntegerv`: OSMESA_WIDTH, HEIGHT, FORMAT, TYPE, ROW_LENGTH,
/// Y_UP, MAX_WIDTH or MAX_HEIGHT of the current context into `*value`.
/// Unknown names are GL_INVALID_ENUM; a NULL `value` is ignored.
///
/// # Safety
/// `value` must be NULL or point to a writable GLint.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: GLint, value: *mut GLint) {
    guard((), || {
        current::with_current((), |os| {
            let (w, h) = os
                .buffer
                .map_or((0, 0), |b| (b.width as GLint, b.height as GLint));
            let v = match pname as GLenum {
                OSMESA_WIDTH => w,
                OSMESA_HEIGHT => h,
                OSMESA_FORMAT => os.layout.to_osmesa() as GLint,
                OSMESA_TYPE => GL_UNSIGNED_BYTE as GLint,
                OSMESA_ROW_LENGTH => os.row_length,
                OSMESA_Y_UP => os.y_up as GLint,
                OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT => parvo::MAX_TEXTURE_SIZE as GLint,
                _ => {
                    os.record_error_code(GL_INVALID_ENUM);
                    return;
                }
            };
            if !value.is_null() {
                // SAFETY: non-NULL, and the caller passes a writable GLint.
                unsafe { value.write(v) };
            }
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
        unsafe { p.write(v) };
    }
}

/// `OSMesaGetColorBuffer`: the buffer `c` is bound to, after copying the
/// rendering into it. GL_FALSE (and zeros) for an unknown or unbound
/// context. NULL output pointers are skipped.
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
            os.buffer.map(|b| (b, os.layout))
        });
        let (w, h, f, p, ok) = match bound {
            Some((b, layout)) => (
                b.width as GLint,
                b.height as GLint,
                layout.to_osmesa() as GLint,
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

/// `OSMesaGetDepthBuffer`: parvo's depth buffer has no client-visible
/// layout, so this reports none: GL_FALSE with zero size and NULL.
///
/// # Safety
/// Each output pointer must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetDepthBuffer(
    _c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    bytes_per_value: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    guard(GL_FALSE, || {
        // SAFETY: each pointer is NULL or writable, per the contract.
        unsafe {
            put(width, 0);
            put(height, 0);
            put(bytes_per_value, 0);
            put(buffer, ptr::null_mut());
        }
        GL_FALSE
    })
}

/// `OSMesaGetProcAddress`: the address of the exported GL, GLU or OSMesa
/// function called `name`, or NULL.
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

/// `OSMesaColorClamp`: parvo always clamps colours; accepted and ignored.
#[no_mangle]
pub extern "C" fn OSMesaColorClamp(_enable: GLboolean) {}

/// `OSMesaPostprocess`: no post-processing filters exist; ignored.
#[no_mangle]
pub extern "C" fn OSMesaPostprocess(
    _osmesa: OSMesaContext,
    _filter: *const c_char,
    _enable_value: std::ffi::c_uint,
) {
}
