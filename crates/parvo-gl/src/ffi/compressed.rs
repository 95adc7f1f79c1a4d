//! The compressed-texture commands (GL 1.5 §3.8.3, §6.1.4; GL 1.3 core,
//! ARB_texture_compression).
//!
//! parvo supports no specific compressed format: GL_NUM_COMPRESSED_TEXTURE_
//! FORMATS is 0 and GL_COMPRESSED_TEXTURE_FORMATS lists none. A program that
//! asks for a generic compressed internal format (GL_COMPRESSED_RGB, ...)
//! through glTexImage gets it stored uncompressed, which the spec allows.
//! So every glCompressedTexImage and glCompressedTexSubImage call names a
//! format the implementation does not have, GL_INVALID_ENUM (§3.8.3: the
//! generic formats are not accepted either), after the usual
//! GL_INVALID_OPERATION inside glBegin and GL_INVALID_ENUM for a target the
//! command does not take; no level is ever compressed, so
//! glGetCompressedTexImage of an existing level is GL_INVALID_OPERATION.

use super::query::Value;
use super::{fail, gl_cmd, refuse_in_begin, with_gl};
use crate::gl::*;
use crate::GlError;
use parvo::texture::object::MAX_LEVELS;
use std::ffi::c_void;

/// GL_PROXY_TEXTURE_1D and GL_PROXY_TEXTURE_3D (GL 1.5 table 3.16ff).
const PROXY_TEXTURE_1D: GLenum = 0x8063;
const PROXY_TEXTURE_3D: GLenum = 0x8070;

/// The image dimensions a compressed command works on.
#[derive(Clone, Copy)]
enum Dims {
    One,
    Two,
    Three,
}

/// Whether `target` is one a glCompressedTexImage/SubImage`dims`D takes
/// (proxies only for the image commands).
fn takes(dims: Dims, target: GLenum, proxy_ok: bool) -> bool {
    match dims {
        Dims::One => target == GL_TEXTURE_1D || (proxy_ok && target == PROXY_TEXTURE_1D),
        Dims::Two => {
            target == GL_TEXTURE_2D
                || (GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)
                    .contains(&target)
                || (proxy_ok
                    && (target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_CUBE_MAP))
        }
        Dims::Three => target == GL_TEXTURE_3D || (proxy_ok && target == PROXY_TEXTURE_3D),
    }
}

/// A glCompressedTex(Sub)Image call: every format is one parvo does not
/// support, so it records its error and does nothing.
///
/// GL 1.5 §5.4: the image commands are compiled into display lists (their
/// errors come when the list executes), except on a proxy target.
fn refuse(dims: Dims, target: GLenum, proxy_ok: bool) {
    let command = move |os: &mut super::binding::OsContext| {
        if refuse_in_begin(os) {
            return;
        }
        if !takes(dims, target, proxy_ok) {
            return fail(os, GlError::InvalidEnum);
        }
        // No specific compressed format is supported (§3.8.3).
        fail(os, GlError::InvalidEnum)
    };
    if matches!(
        target,
        PROXY_TEXTURE_1D | GL_PROXY_TEXTURE_2D | PROXY_TEXTURE_3D | GL_PROXY_TEXTURE_CUBE_MAP
    ) {
        with_gl((), command)
    } else {
        gl_cmd(command)
    }
}

/// `glCompressedTexImage1D`: GL_INVALID_ENUM (no compressed format).
#[no_mangle]
pub extern "C" fn glCompressedTexImage1D(
    target: GLenum,
    _level: GLint,
    _internalformat: GLenum,
    _width: GLsizei,
    _border: GLint,
    _image_size: GLsizei,
    _data: *const c_void,
) {
    refuse(Dims::One, target, true)
}

/// `glCompressedTexImage2D`: GL_INVALID_ENUM (no compressed format).
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCompressedTexImage2D(
    target: GLenum,
    _level: GLint,
    _internalformat: GLenum,
    _width: GLsizei,
    _height: GLsizei,
    _border: GLint,
    _image_size: GLsizei,
    _data: *const c_void,
) {
    refuse(Dims::Two, target, true)
}

/// `glCompressedTexImage3D`: GL_INVALID_ENUM (no compressed format).
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCompressedTexImage3D(
    target: GLenum,
    _level: GLint,
    _internalformat: GLenum,
    _width: GLsizei,
    _height: GLsizei,
    _depth: GLsizei,
    _border: GLint,
    _image_size: GLsizei,
    _data: *const c_void,
) {
    refuse(Dims::Three, target, true)
}

/// `glCompressedTexSubImage1D`: GL_INVALID_ENUM (no compressed format).
#[no_mangle]
pub extern "C" fn glCompressedTexSubImage1D(
    target: GLenum,
    _level: GLint,
    _xoffset: GLint,
    _width: GLsizei,
    _format: GLenum,
    _image_size: GLsizei,
    _data: *const c_void,
) {
    refuse(Dims::One, target, false)
}

/// `glCompressedTexSubImage2D`: GL_INVALID_ENUM (no compressed format).
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCompressedTexSubImage2D(
    target: GLenum,
    _level: GLint,
    _xoffset: GLint,
    _yoffset: GLint,
    _width: GLsizei,
    _height: GLsizei,
    _format: GLenum,
    _image_size: GLsizei,
    _data: *const c_void,
) {
    refuse(Dims::Two, target, false)
}

/// `glCompressedTexSubImage3D`: GL_INVALID_ENUM (no compressed format).
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCompressedTexSubImage3D(
    target: GLenum,
    _level: GLint,
    _xoffset: GLint,
    _yoffset: GLint,
    _zoffset: GLint,
    _width: GLsizei,
    _height: GLsizei,
    _depth: GLsizei,
    _format: GLenum,
    _image_size: GLsizei,
    _data: *const c_void,
) {
    refuse(Dims::Three, target, false)
}

/// `glGetCompressedTexImage`: GL_INVALID_ENUM for a target that is no
/// texture image, GL_INVALID_VALUE for a level outside [0, the largest],
/// else GL_INVALID_OPERATION: no level is compressed. Nothing is written.
#[no_mangle]
pub extern "C" fn glGetCompressedTexImage(target: GLenum, level: GLint, _img: *mut c_void) {
    with_gl((), |os| {
        if refuse_in_begin(os) {
            return;
        }
        let image = [Dims::One, Dims::Two, Dims::Three]
            .into_iter()
            .any(|d| takes(d, target, false));
        if !image {
            return fail(os, GlError::InvalidEnum);
        }
        if level < 0 || level as usize >= MAX_LEVELS {
            return fail(os, GlError::InvalidValue);
        }
        fail(os, GlError::InvalidOperation)
    })
}

/// The glGet values of the compression state, or `None` if `pname` is not
/// one of them.
pub(crate) fn query(pname: GLenum) -> Option<Vec<Value>> {
    Some(match pname {
        GL_NUM_COMPRESSED_TEXTURE_FORMATS => vec![Value::Int(0)],
        GL_COMPRESSED_TEXTURE_FORMATS => Vec::new(),
        _ => return None,
    })
}

exports! {
    glCompressedTexImage1D,
    glCompressedTexImage2D,
    glCompressedTexImage3D,
    glCompressedTexSubImage1D,
    glCompressedTexSubImage2D,
    glCompressedTexSubImage3D,
    glGetCompressedTexImage;
    alias glCompressedTexImage1DARB => glCompressedTexImage1D(target: GLenum, level: GLint, internalformat: GLenum, width: GLsizei, border: GLint, image_size: GLsizei, data: *const c_void);
    alias glCompressedTexImage2DARB => glCompressedTexImage2D(target: GLenum, level: GLint, internalformat: GLenum, width: GLsizei, height: GLsizei, border: GLint, image_size: GLsizei, data: *const c_void);
    alias glCompressedTexImage3DARB => glCompressedTexImage3D(target: GLenum, level: GLint, internalformat: GLenum, width: GLsizei, height: GLsizei, depth: GLsizei, border: GLint, image_size: GLsizei, data: *const c_void);
    alias glCompressedTexSubImage1DARB => glCompressedTexSubImage1D(target: GLenum, level: GLint, xoffset: GLint, width: GLsizei, format: GLenum, image_size: GLsizei, data: *const c_void);
    alias glCompressedTexSubImage2DARB => glCompressedTexSubImage2D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, width: GLsizei, height: GLsizei, format: GLenum, image_size: GLsizei, data: *const c_void);
    alias glCompressedTexSubImage3DARB => glCompressedTexSubImage3D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, zoffset: GLint, width: GLsizei, height: GLsizei, depth: GLsizei, format: GLenum, image_size: GLsizei, data: *const c_void);
    alias glGetCompressedTexImageARB => glGetCompressedTexImage(target: GLenum, level: GLint, img: *mut c_void);
}
