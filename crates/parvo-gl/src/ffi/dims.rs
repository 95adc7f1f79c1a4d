//! 1D and 3D texture images in the C ABI (GL 1.5 §3.8.1–3.8.2):
//! glTexImage1D, glTexImage3D, glTexSubImage1D, glTexSubImage3D,
//! glCopyTexImage1D, glCopyTexSubImage1D, glCopyTexSubImage3D (and the
//! EXT_texture3D / EXT_subtexture / EXT_copy_texture names of the 3D ones).
//! The proxy targets GL_PROXY_TEXTURE_1D and _3D go to `ffi/proxy.rs`.
//! glBindTexture, glTexParameter (GL_TEXTURE_WRAP_R), glGetTexImage and
//! glGetTexLevelParameter (GL_TEXTURE_DEPTH) take GL_TEXTURE_1D and
//! GL_TEXTURE_3D through the targets of `ffi/cube.rs`.

use super::binding::OsContext;
use super::decode::{base_internal_format, GlEnum};
use super::pixels::{client_image_bytes, client_volume_bytes};
use super::proxy::{self, Proxy};
use super::texture::format_and_type;
use super::{fail, gl_cmd, refuse_in_begin, with_gl};
use crate::gl::*;
use crate::GlError;
use parvo::texture::{BaseFormat, PixelFormat, PixelType, MAX_3D_TEXTURE_SIZE};
use std::ffi::c_void;

/// Whether a side is beyond any level's (GL_INVALID_VALUE from the image
/// command either way): checked before the client's memory is measured,
/// so that no absurd size reaches a slice.
fn absurd(sides: &[GLsizei], max: u32) -> bool {
    sides.iter().any(|&v| v < 0 || v as i64 > max as i64 + 2)
}

/// The checks every 1D and 3D upload makes when it executes, in order:
/// the target, the format and type (GL_INVALID_ENUM), then the sides
/// (GL_INVALID_VALUE); the pixel format and type if they pass.
fn checked_upload(
    os: &mut OsContext,
    target: GLenum,
    want: GLenum,
    format: GLenum,
    ty: GLenum,
    sides: &[GLsizei],
    max: u32,
) -> Option<(PixelFormat, PixelType)> {
    if refuse_target(os, target, want) {
        return None;
    }
    let ft = format_and_type(os, format, ty)?;
    if absurd(sides, max) {
        fail(os, GlError::InvalidValue);
        return None;
    }
    Some(ft)
}

/// Remembers the `internalformat` of a level just specified, for
/// GL_TEXTURE_INTERNAL_FORMAT.
fn note(os: &mut super::binding::OsContext, three_d: bool, level: GLint, internalformat: GLint) {
    let name = os.bound_dims_name(three_d);
    os.internal_formats
        .record_dims(name, three_d, level as usize, internalformat);
}

/// Refuses a target other than `want` (GL_INVALID_ENUM) and any command
/// inside glBegin/glEnd (GL_INVALID_OPERATION); true when refused.
fn refuse_target(os: &mut super::binding::OsContext, target: GLenum, want: GLenum) -> bool {
    if refuse_in_begin(os) {
        return true;
    }
    if target != want {
        fail(os, GlError::InvalidEnum);
        return true;
    }
    false
}

/// The bytes a row of `width` pixels in `format` and `ty` occupies under
/// the unpack modes, if the arguments are valid (what a 1D upload reads
/// when it is issued).
fn row_bytes(os: &OsContext, width: GLsizei, format: GLenum, ty: GLenum) -> Option<usize> {
    let (f, t) = (PixelFormat::from_gl(format)?, PixelType::from_gl(ty)?);
    let valid = !absurd(&[width], parvo::MAX_TEXTURE_SIZE);
    valid.then(|| client_image_bytes(&os.gl.state().unpack, width, 1, f, t))
}

/// The bytes a `size` box occupies under the unpack modes (with
/// GL_UNPACK_IMAGE_HEIGHT and GL_UNPACK_SKIP_IMAGES), if the arguments are
/// valid (what a 3D upload reads when it is issued).
fn volume_bytes(os: &OsContext, size: [GLsizei; 3], format: GLenum, ty: GLenum) -> Option<usize> {
    let (f, t) = (PixelFormat::from_gl(format)?, PixelType::from_gl(ty)?);
    let s = os.gl.state();
    let dims = size.map(|v| v as u32);
    (!absurd(&size, MAX_3D_TEXTURE_SIZE))
        .then(|| client_volume_bytes(&s.unpack, &s.pixels.unpack_modes, dims, f, t))
}

/// `glTexImage1D`: level `level` of the texture bound to GL_TEXTURE_1D (or
/// the proxy level of GL_PROXY_TEXTURE_1D); NULL `pixels` specifies
/// storage without data. Errors: GL_INVALID_ENUM (target, format, type),
/// GL_INVALID_VALUE (internal format, level, border, width),
/// GL_INVALID_OPERATION (a depth format mismatch, inside glBegin).
///
/// # Safety
/// `pixels` must be NULL or hold the row as the unpack modes lay it out.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    if target == GL_PROXY_TEXTURE_1D {
        // Proxy queries execute immediately (GL 1.5 §5.4).
        return with_gl((), |os| {
            let size = [width, 1, 1];
            proxy::tex_image(
                os,
                Proxy::OneD,
                level,
                internalformat,
                size,
                border,
                format,
                ty,
            );
        });
    }
    let len = move |os: &OsContext| row_bytes(os, width, format, ty);
    let run = move |os: &mut OsContext, data: Option<&[u8]>| {
        // The internal format's GL_INVALID_VALUE after the sides' is the
        // same error as before them.
        let Some((f, t)) = checked_upload(
            os,
            target,
            GL_TEXTURE_1D,
            format,
            ty,
            &[width],
            parvo::MAX_TEXTURE_SIZE,
        ) else {
            return;
        };
        let Some(internal) = base_internal_format(internalformat) else {
            return fail(os, GlError::InvalidValue);
        };
        if os
            .gl
            .tex_image_1d(level, internal, width, border, f, t, data)
            .is_ok()
        {
            note(os, false, level, internalformat);
        }
    };
    // SAFETY: NULL or the row's bytes under the unpack modes (GL 1.5
    // §3.6.4), per the contract; read when issued (the command may be
    // compiled into a display list).
    unsafe { super::lists::pixel_cmd(pixels.cast(), len, run) }
}

/// `glTexImage3D`: level `level` of the texture bound to GL_TEXTURE_3D (or
/// the proxy level of GL_PROXY_TEXTURE_3D), unpacked with the unpack
/// modes including GL_UNPACK_IMAGE_HEIGHT and GL_UNPACK_SKIP_IMAGES; NULL
/// `pixels` specifies storage without data. Errors: GL_INVALID_ENUM
/// (target, format, type), GL_INVALID_VALUE (internal format, level past
/// log2(GL_MAX_3D_TEXTURE_SIZE), border, sides), GL_INVALID_OPERATION (a
/// depth format, inside glBegin).
///
/// # Safety
/// `pixels` must be NULL or hold the image as the unpack modes lay it out.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glTexImage3D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    let size = [width, height, depth];
    if target == GL_PROXY_TEXTURE_3D {
        // Proxy queries execute immediately (GL 1.5 §5.4).
        return with_gl((), |os| {
            let p = Proxy::ThreeD;
            proxy::tex_image(os, p, level, internalformat, size, border, format, ty);
        });
    }
    let len = move |os: &OsContext| volume_bytes(os, size, format, ty);
    let run = move |os: &mut OsContext, data: Option<&[u8]>| {
        // The internal format's GL_INVALID_VALUE after the sides' is the
        // same error as before them.
        let Some((f, t)) = checked_upload(
            os,
            target,
            GL_TEXTURE_3D,
            format,
            ty,
            &size,
            MAX_3D_TEXTURE_SIZE,
        ) else {
            return;
        };
        let Some(internal) = base_internal_format(internalformat) else {
            return fail(os, GlError::InvalidValue);
        };
        if os
            .gl
            .tex_image_3d(level, internal, size, border, f, t, data)
            .is_ok()
        {
            note(os, true, level, internalformat);
        }
    };
    // SAFETY: NULL or the image's bytes under the unpack modes (GL 1.5
    // §3.8.1), per the contract; read when issued.
    unsafe { super::lists::pixel_cmd(pixels.cast(), len, run) }
}

/// `glTexSubImage1D`: replaces texels `xoffset ..` of a level of the
/// GL_TEXTURE_1D texture; NULL `pixels` does nothing. Errors:
/// GL_INVALID_ENUM (target, format, type), GL_INVALID_VALUE (level,
/// negative width or offset, a span outside the level),
/// GL_INVALID_OPERATION (a level not defined).
///
/// # Safety
/// `pixels` must be NULL or hold the row as the unpack modes lay it out.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    width: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    let len = move |os: &OsContext| row_bytes(os, width, format, ty);
    let run = move |os: &mut OsContext, data: Option<&[u8]>| {
        let Some((f, t)) = checked_upload(
            os,
            target,
            GL_TEXTURE_1D,
            format,
            ty,
            &[width],
            parvo::MAX_TEXTURE_SIZE,
        ) else {
            return;
        };
        let Some(data) = data else {
            return;
        };
        let _ = os.gl.tex_sub_image_1d(level, xoffset, width, f, t, data);
    };
    // SAFETY: NULL or the row's bytes under the unpack modes, per the
    // contract; read when issued.
    unsafe { super::lists::pixel_cmd(pixels.cast(), len, run) }
}

/// `glTexSubImage3D`: replaces a box of a level of the GL_TEXTURE_3D
/// texture, unpacked as glTexImage3D unpacks; NULL `pixels` does nothing.
/// Errors: GL_INVALID_ENUM (target, format, type), GL_INVALID_VALUE
/// (level, negative sizes or offsets, a box outside the level),
/// GL_INVALID_OPERATION (a level not defined).
///
/// # Safety
/// `pixels` must be NULL or hold the box as the unpack modes lay it out.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    let size = [width, height, depth];
    let len = move |os: &OsContext| volume_bytes(os, size, format, ty);
    let run = move |os: &mut OsContext, data: Option<&[u8]>| {
        let Some((f, t)) = checked_upload(
            os,
            target,
            GL_TEXTURE_3D,
            format,
            ty,
            &size,
            MAX_3D_TEXTURE_SIZE,
        ) else {
            return;
        };
        let Some(data) = data else {
            return;
        };
        let offset = [xoffset, yoffset, zoffset];
        let _ = os.gl.tex_sub_image_3d(level, offset, size, f, t, data);
    };
    // SAFETY: NULL or the box's bytes under the unpack modes, per the
    // contract; read when issued.
    unsafe { super::lists::pixel_cmd(pixels.cast(), len, run) }
}

/// `glCopyTexImage1D`: level `level` of the GL_TEXTURE_1D texture from
/// `width` pixels of the colour buffer's row at window (x, y) (the depth
/// buffer's for a depth format). Errors: GL_INVALID_ENUM (target),
/// GL_INVALID_VALUE (internal format, level, border, width),
/// GL_INVALID_OPERATION (a depth format without a depth buffer, inside
/// glBegin).
#[no_mangle]
pub extern "C" fn glCopyTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    border: GLint,
) {
    gl_cmd(move |os| {
        if refuse_target(os, target, GL_TEXTURE_1D) {
            return;
        }
        let Some(base) = base_internal_format(internalformat as GLint) else {
            return fail(os, GlError::InvalidValue);
        };
        if base == BaseFormat::DepthComponent && os.depth_bits == 0 {
            return fail(os, GlError::InvalidOperation);
        }
        if os
            .gl
            .copy_tex_image_1d(level, base, x, y, width, border)
            .is_ok()
        {
            note(os, false, level, internalformat as GLint);
        }
    })
}

/// `glCopyTexSubImage1D`: replaces texels `xoffset ..` of a level of the
/// GL_TEXTURE_1D texture with the colour buffer's row at window (x, y).
/// Errors: GL_INVALID_ENUM (target), GL_INVALID_VALUE (level, negative
/// width or offset, a span outside the level), GL_INVALID_OPERATION (a
/// level not defined, inside glBegin).
#[no_mangle]
pub extern "C" fn glCopyTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
) {
    gl_cmd(move |os| {
        if refuse_target(os, target, GL_TEXTURE_1D) {
            return;
        }
        let _ = os.gl.copy_tex_sub_image_1d(level, xoffset, x, y, width);
    })
}

/// `glCopyTexSubImage3D`: replaces a rectangle of slice `zoffset` of a
/// level of the GL_TEXTURE_3D texture with the colour buffer's rectangle
/// at window (x, y). Errors: GL_INVALID_ENUM (target), GL_INVALID_VALUE
/// (level, negative sizes or offsets, a rectangle outside the level),
/// GL_INVALID_OPERATION (a level not defined, inside glBegin).
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCopyTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    gl_cmd(move |os| {
        if refuse_target(os, target, GL_TEXTURE_3D) {
            return;
        }
        let offset = [xoffset, yoffset, zoffset];
        let _ = os
            .gl
            .copy_tex_sub_image_3d(level, offset, x, y, width, height);
    })
}

exports! {
    glTexImage1D,
    glTexImage3D,
    glTexSubImage1D,
    glTexSubImage3D,
    glCopyTexImage1D,
    glCopyTexSubImage1D,
    glCopyTexSubImage3D;
    /// EXT_texture3D's name (its C prototype's GLenum `internalformat` has the
    /// same 32 bits as the GLint taken here).
    unsafe alias glTexImage3DEXT => glTexImage3D(target: GLenum, level: GLint, internalformat: GLint, width: GLsizei, height: GLsizei, depth: GLsizei, border: GLint, format: GLenum, ty: GLenum, pixels: *const c_void);
    /// EXT_texture3D's name.
    unsafe alias glTexSubImage3DEXT => glTexSubImage3D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, zoffset: GLint, width: GLsizei, height: GLsizei, depth: GLsizei, format: GLenum, ty: GLenum, pixels: *const c_void);
    /// EXT_copy_texture's name.
    alias glCopyTexSubImage3DEXT => glCopyTexSubImage3D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, zoffset: GLint, x: GLint, y: GLint, width: GLsizei, height: GLsizei);
}
