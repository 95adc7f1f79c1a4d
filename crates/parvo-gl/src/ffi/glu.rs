//! GLU entry points (`<GL/glu.h>`): gluPerspective, gluLookAt, gluOrtho2D,
//! gluPickMatrix,
//! gluScaleImage, gluBuild2DMipmaps and gluErrorString.
//!
//! The GLU functions that return an error return it as GLU does: 0 for
//! success, else the GLU_* code (GLU_INVALID_ENUM for a format or type parvo
//! lacks: parvo reads GL_UNSIGNED_BYTE and GL_FLOAT pixels only). They set
//! no GL error of their own; the GL commands they issue may.

use super::binding::OsContext;
use super::decode::{base_internal_format, GlEnum};
use super::pixels::{client_image_bytes, client_volume_bytes};
use super::{gl_cmd, refuse_in_begin, with_gl};
use crate::gl::*;
use crate::glu::GluError;
use crate::GlError;
use parvo::texture::{PixelFormat, PixelType};
use std::ffi::c_void;

/// `gluPerspective`: multiplies the current matrix by a perspective
/// projection of vertical field of view `fovy` degrees.
#[no_mangle]
pub extern "C" fn gluPerspective(
    fovy: GLdouble,
    aspect: GLdouble,
    z_near: GLdouble,
    z_far: GLdouble,
) {
    gl_cmd(move |os| {
        let _ = crate::glu::perspective(&mut os.gl, fovy, aspect, z_near, z_far);
    })
}

/// `gluLookAt`: multiplies the current matrix by a viewing transform from
/// `eye` towards `center` with `up` up.
#[allow(clippy::too_many_arguments)]
#[no_mangle]
pub extern "C" fn gluLookAt(
    eye_x: GLdouble,
    eye_y: GLdouble,
    eye_z: GLdouble,
    center_x: GLdouble,
    center_y: GLdouble,
    center_z: GLdouble,
    up_x: GLdouble,
    up_y: GLdouble,
    up_z: GLdouble,
) {
    gl_cmd(move |os| {
        let _ = crate::glu::look_at(
            &mut os.gl, eye_x, eye_y, eye_z, center_x, center_y, center_z, up_x, up_y, up_z,
        );
    })
}

/// `gluOrtho2D`: glOrtho with near −1 and far 1.
#[no_mangle]
pub extern "C" fn gluOrtho2D(left: GLdouble, right: GLdouble, bottom: GLdouble, top: GLdouble) {
    gl_cmd(move |os| {
        let _ = crate::glu::ortho_2d(&mut os.gl, left, right, bottom, top);
    })
}

/// `gluPickMatrix`: the picking region (`x`, `y`) ± (`dx`, `dy`) / 2 of
/// `viewport` made the whole view volume; NULL `viewport` is ignored.
///
/// # Safety
/// `viewport` must be NULL or point to four integers.
#[no_mangle]
pub unsafe extern "C" fn gluPickMatrix(
    x: GLdouble,
    y: GLdouble,
    dx: GLdouble,
    dy: GLdouble,
    viewport: *mut GLint,
) {
    // SAFETY: NULL or four readable integers, per the contract.
    let Some(vp) = (unsafe { super::read_vec::<GLint, 4>(viewport) }) else {
        return;
    };
    with_gl((), |os| {
        let _ = crate::glu::pick_matrix(&mut os.gl, x, y, dx, dy, vp);
    })
}

/// A GLU result as the C functions return it: 0 or the GLU error code.
fn glu_code(r: Result<(), GluError>) -> GLint {
    match r {
        Ok(()) => 0,
        Err(e) => e.code() as GLint,
    }
}

/// The pixel format and type of a GLU image argument (GLU_INVALID_ENUM for
/// one parvo does not read; no GL error is recorded).
fn glu_format_and_type(format: GLenum, ty: GLenum) -> Result<(PixelFormat, PixelType), GluError> {
    let f = PixelFormat::from_gl(format).ok_or(GluError::InvalidEnum)?;
    let t = PixelType::from_gl(ty).ok_or(GluError::InvalidEnum)?;
    if matches!(t, PixelType::Packed(_)) {
        return Err(GluError::InvalidEnum);
    }
    Ok((f, t))
}

/// `gluScaleImage` (GLU 1.3 §3.1): scales the `width_in` x `height_in`
/// image at `data_in` (laid out by the unpack modes) to `width_out` x
/// `height_out` at `data_out` (laid out by the pack modes), filtering as
/// libGLU does (see [`crate::glu::scale_image`]). Returns 0, or
/// GLU_INVALID_ENUM (format, types), GLU_INVALID_VALUE (a negative size),
/// GLU_INVALID_OPERATION (NULL image pointers with a nonzero size, no
/// current context, or inside glBegin/glEnd).
///
/// # Safety
/// `data_in` must hold the input image and `data_out` have room for the
/// output image, as the pixel-store modes lay them out.
#[allow(clippy::too_many_arguments)]
#[no_mangle]
pub unsafe extern "C" fn gluScaleImage(
    format: GLenum,
    width_in: GLint,
    height_in: GLint,
    type_in: GLenum,
    data_in: *const c_void,
    width_out: GLint,
    height_out: GLint,
    type_out: GLenum,
    data_out: *mut c_void,
) -> GLint {
    let no_context = GluError::InvalidOperation.code() as GLint;
    with_gl(no_context, |os| {
        glu_code((|| {
            let (f, tin) = glu_format_and_type(format, type_in)?;
            let (_, tout) = glu_format_and_type(format, type_out)?;
            if width_in < 0 || height_in < 0 || width_out < 0 || height_out < 0 {
                return Err(GluError::InvalidValue);
            }
            if os.in_begin() {
                return Err(GluError::InvalidOperation);
            }
            let s = os.gl.state();
            let len_in = client_image_bytes(&s.unpack, width_in, height_in, f, tin);
            let len_out = client_image_bytes(&s.pack, width_out, height_out, f, tout);
            if (len_in > 0 && data_in.is_null()) || (len_out > 0 && data_out.is_null()) {
                return Err(GluError::InvalidOperation);
            }
            let input: &[u8] = if len_in == 0 {
                &[]
            } else {
                // SAFETY: non-NULL, and the caller's input image spans
                // `len_in` bytes under the unpack modes, per the contract.
                unsafe { std::slice::from_raw_parts(data_in.cast::<u8>(), len_in) }
            };
            let output: &mut [u8] = if len_out == 0 {
                &mut []
            } else {
                // SAFETY: non-NULL, with room for `len_out` bytes under the
                // pack modes, per the contract; it does not overlap `input`
                // unless the caller breaks GLU's own contract.
                unsafe { std::slice::from_raw_parts_mut(data_out.cast::<u8>(), len_out) }
            };
            crate::glu::scale_image(
                &os.gl, f, width_in, height_in, tin, input, width_out, height_out, tout, output,
            )
        })())
    })
}

/// `gluBuild2DMipmaps` (GLU 1.3 §3.2): level 0 from the image at `data`
/// (scaled to powers of two first if needed) and every 2x2 box-filtered
/// level down to 1x1, on the texture bound to GL_TEXTURE_2D or a face of
/// the bound cube map (`target` GL_TEXTURE_CUBE_MAP_POSITIVE_X …, see
/// [`crate::glu::build_2d_mipmaps_for`]). Returns 0, or GLU_INVALID_ENUM
/// (target, format, type), GLU_INVALID_VALUE (a side below 1, NULL
/// `data`), GLU_INVALID_OPERATION (no current context). An
/// `internal_format` glTexImage2D refuses records GL_INVALID_VALUE and
/// returns 0, as libGLU (which leaves it to GL) does.
///
/// # Safety
/// `data` must be NULL or hold the image as the unpack modes lay it out.
#[no_mangle]
pub unsafe extern "C" fn gluBuild2DMipmaps(
    target: GLenum,
    internal_format: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    data: *const c_void,
) -> GLint {
    let no_context = GluError::InvalidOperation.code() as GLint;
    with_gl(no_context, |os| {
        glu_code((|| {
            let (f, t) = glu_format_and_type(format, ty)?;
            let image = match target {
                GL_TEXTURE_2D => crate::TextureTarget::Texture2D,
                _ => match super::cube::face_of(target) {
                    Some(face) => crate::TextureTarget::CubeMapFace(face),
                    None => return Err(GluError::InvalidEnum),
                },
            };
            if width < 1 || height < 1 || data.is_null() {
                return Err(GluError::InvalidValue);
            }
            if refuse_in_begin(os) {
                return Ok(());
            }
            let Some(internal) = base_internal_format(internal_format) else {
                os.gl.record_error(GlError::InvalidValue);
                return Ok(());
            };
            let len = client_image_bytes(&os.gl.state().unpack, width, height, f, t);
            // SAFETY: non-NULL, and the caller's image spans `len` bytes
            // under the unpack modes, per the contract.
            let bytes = unsafe { std::slice::from_raw_parts(data.cast::<u8>(), len) };
            let r = crate::glu::build_2d_mipmaps_for(
                &mut os.gl, image, internal, width, height, f, t, bytes,
            );
            if r.is_ok() {
                record_pyramid_formats(os, image, internal_format);
            }
            r
        })())
    })
}

/// `gluBuild1DMipmaps` (GLU 1.3 §3.2): level 0 of the texture bound to
/// GL_TEXTURE_1D from the row at `data` (scaled to a power of two first if
/// needed) and every halved level down to one texel
/// ([`crate::glu::build_1d_mipmaps`]). Returns 0, or GLU_INVALID_ENUM
/// (target, format, type), GLU_INVALID_VALUE (a width below 1, NULL
/// `data`), GLU_INVALID_OPERATION (no current context). An
/// `internal_format` glTexImage1D refuses records GL_INVALID_VALUE and
/// returns 0, as libGLU does.
///
/// # Safety
/// `data` must be NULL or hold the row as the unpack modes lay it out.
#[no_mangle]
pub unsafe extern "C" fn gluBuild1DMipmaps(
    target: GLenum,
    internal_format: GLint,
    width: GLsizei,
    format: GLenum,
    ty: GLenum,
    data: *const c_void,
) -> GLint {
    let no_context = GluError::InvalidOperation.code() as GLint;
    with_gl(no_context, |os| {
        glu_code((|| {
            let (f, t) = glu_format_and_type(format, ty)?;
            if target != GL_TEXTURE_1D {
                return Err(GluError::InvalidEnum);
            }
            if width < 1 || data.is_null() {
                return Err(GluError::InvalidValue);
            }
            if refuse_in_begin(os) {
                return Ok(());
            }
            let Some(internal) = base_internal_format(internal_format) else {
                os.gl.record_error(GlError::InvalidValue);
                return Ok(());
            };
            let len = client_image_bytes(&os.gl.state().unpack, width, 1, f, t);
            // SAFETY: non-NULL, and the caller's row spans `len` bytes
            // under the unpack modes, per the contract.
            let bytes = unsafe { std::slice::from_raw_parts(data.cast::<u8>(), len) };
            crate::glu::build_1d_mipmaps(&mut os.gl, internal, width, f, t, bytes)
        })())
    })
}

/// `gluBuild3DMipmaps` (GLU 1.3 §3.2): level 0 of the texture bound to
/// GL_TEXTURE_3D from the image at `data` (each side scaled to a power of
/// two first if needed) and every 2x2x2 box-filtered level down to 1x1x1
/// ([`crate::glu::build_3d_mipmaps`]). Returns 0, or GLU_INVALID_ENUM
/// (target, format, type), GLU_INVALID_VALUE (a side below 1 or absurdly
/// large, NULL `data`), GLU_INVALID_OPERATION (no current context). An
/// `internal_format` glTexImage3D refuses records GL_INVALID_VALUE and
/// returns 0.
///
/// # Safety
/// `data` must be NULL or hold the image as the unpack modes lay it out.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn gluBuild3DMipmaps(
    target: GLenum,
    internal_format: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    ty: GLenum,
    data: *const c_void,
) -> GLint {
    let no_context = GluError::InvalidOperation.code() as GLint;
    with_gl(no_context, |os| {
        glu_code((|| {
            let (f, t) = glu_format_and_type(format, ty)?;
            if target != GL_TEXTURE_3D {
                return Err(GluError::InvalidEnum);
            }
            let size = [width, height, depth];
            // Sides over 2^12 could not be read into memory at all.
            if size.iter().any(|&v| !(1..=1 << 12).contains(&v)) || data.is_null() {
                return Err(GluError::InvalidValue);
            }
            if refuse_in_begin(os) {
                return Ok(());
            }
            let Some(internal) = base_internal_format(internal_format) else {
                os.gl.record_error(GlError::InvalidValue);
                return Ok(());
            };
            let s = os.gl.state();
            let dims = size.map(|v| v as u32);
            let len = client_volume_bytes(&s.unpack, &s.pixels.unpack_modes, dims, f, t);
            // SAFETY: non-NULL, and the caller's image spans `len` bytes
            // under the unpack modes, per the contract.
            let bytes = unsafe { std::slice::from_raw_parts(data.cast::<u8>(), len) };
            crate::glu::build_3d_mipmaps(&mut os.gl, internal, size, f, t, bytes)
        })())
    })
}

/// Records `internal_format` for every level gluBuild2DMipmaps specified:
/// 0 up to log2 of level 0's larger side.
fn record_pyramid_formats(
    os: &mut OsContext,
    target: crate::TextureTarget,
    internal_format: GLint,
) {
    let Some(base) = os.gl.bound_image_levels(target).and_then(|t| t.level(0)) else {
        return;
    };
    let top = base.width().max(base.height()).max(1).ilog2() as usize;
    for level in 0..=top {
        os.note_image(target, level, internal_format);
    }
}

/// `gluErrorString`: a static description of a GL or GLU error code, or
/// NULL for a code that is neither. Needs no context.
#[no_mangle]
pub extern "C" fn gluErrorString(error_code: GLenum) -> *const GLubyte {
    let s: &'static [u8] = match error_code {
        GL_NO_ERROR => b"no error\0",
        GL_INVALID_ENUM => b"invalid enumerant\0",
        GL_INVALID_VALUE => b"invalid value\0",
        GL_INVALID_OPERATION => b"invalid operation\0",
        GL_STACK_OVERFLOW => b"stack overflow\0",
        GL_STACK_UNDERFLOW => b"stack underflow\0",
        GL_OUT_OF_MEMORY => b"out of memory\0",
        GLU_INVALID_ENUM => b"invalid enumerant\0",
        GLU_INVALID_VALUE => b"invalid value\0",
        GLU_OUT_OF_MEMORY => b"out of memory\0",
        GLU_INCOMPATIBLE_GL_VERSION => b"incompatible gl version\0",
        GLU_INVALID_OPERATION => b"invalid operation\0",
        _ => return std::ptr::null(),
    };
    s.as_ptr()
}

exports! {
    gluPerspective,
    gluLookAt,
    gluOrtho2D,
    gluPickMatrix,
    gluScaleImage,
    gluBuild1DMipmaps,
    gluBuild2DMipmaps,
    gluBuild3DMipmaps,
    gluErrorString,
}
