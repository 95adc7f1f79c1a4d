//! The raster position and pixel rectangles (GL 1.5 §2.13, §3.6–3.7,
//! §4.3): glRasterPos*, glWindowPos* (GL 1.4), glBitmap, glPixelZoom,
//! glPixelTransfer, glPixelMap, glGetPixelMap, glDrawPixels,
//! glCopyPixels, and the glGet values of their state.

// The glRasterPos* / glWindowPos* variants convert every type alike
// (`as f64`, also from f64).
#![allow(clippy::unnecessary_cast)]

use super::binding::OsContext;
use super::decode::GlEnum;
use super::query::Value;
use super::{decode, fail, gl_cmd, refuse_in_begin, with_gl};
use crate::context::{
    bitmap_layout, CopyPixelsType, PixelDataType, PixelMap, PixelTransferParam, MAX_PIXEL_MAP,
};
use crate::gl::*;
use crate::GlError;
use parvo::texture::PixelFormat;
use std::ffi::c_void;

// The enum values of this module (GL 1.5 tables 6.9, 6.16–6.17).
const GL_PIXEL_MAP_I_TO_I_SIZE: GLenum = 0x0CB0;
const GL_PIXEL_MAP_A_TO_A_SIZE: GLenum = 0x0CB9;
const GL_MAX_PIXEL_MAP_TABLE: GLenum = 0x0D34;
const GL_COLOR_INDEX: GLenum = 0x1900;

fn raster_pos(x: f64, y: f64, z: f64, w: f64) {
    gl_cmd(move |os| {
        let _ = os.gl.raster_pos(x as f32, y as f32, z as f32, w as f32);
    })
}

fn window_pos(x: f64, y: f64, z: f64) {
    gl_cmd(move |os| {
        let _ = os.gl.window_pos(x as f32, y as f32, z as f32);
    })
}

/// `glRasterPos2s` (GL 1.5 §2.13).
#[no_mangle]
pub extern "C" fn glRasterPos2s(x: GLshort, y: GLshort) {
    raster_pos(x as f64, y as f64, 0.0, 1.0)
}

/// `glRasterPos2sv`: NULL is ignored.
///
/// # Safety
/// `v` must be NULL or point to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos2sv(v: *const GLshort) {
    // SAFETY: 2 readable values, per the contract.
    if let Some(v) = unsafe { super::read_vec::<GLshort, 2>(v) } {
        raster_pos(v[0] as f64, v[1] as f64, 0.0, 1.0)
    }
}

/// `glRasterPos2i` (GL 1.5 §2.13).
#[no_mangle]
pub extern "C" fn glRasterPos2i(x: GLint, y: GLint) {
    raster_pos(x as f64, y as f64, 0.0, 1.0)
}

/// `glRasterPos2iv`: NULL is ignored.
///
/// # Safety
/// `v` must be NULL or point to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos2iv(v: *const GLint) {
    // SAFETY: 2 readable values, per the contract.
    if let Some(v) = unsafe { super::read_vec::<GLint, 2>(v) } {
        raster_pos(v[0] as f64, v[1] as f64, 0.0, 1.0)
    }
}

/// `glRasterPos2f` (GL 1.5 §2.13).
#[no_mangle]
pub extern "C" fn glRasterPos2f(x: GLfloat, y: GLfloat) {
    raster_pos(x as f64, y as f64, 0.0, 1.0)
}

/// `glRasterPos2fv`: NULL is ignored.
///
/// # Safety
/// `v` must be NULL or point to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos2fv(v: *const GLfloat) {
    // SAFETY: 2 readable values, per the contract.
    if let Some(v) = unsafe { super::read_vec::<GLfloat, 2>(v) } {
        raster_pos(v[0] as f64, v[1] as f64, 0.0, 1.0)
    }
}

/// `glRasterPos2d` (GL 1.5 §2.13).
#[no_mangle]
pub extern "C" fn glRasterPos2d(x: GLdouble, y: GLdouble) {
    raster_pos(x as f64, y as f64, 0.0, 1.0)
}

/// `glRasterPos2dv`: NULL is ignored.
///
/// # Safety
/// `v` must be NULL or point to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos2dv(v: *const GLdouble) {
    // SAFETY: 2 readable values, per the contract.
    if let Some(v) = unsafe { super::read_vec::<GLdouble, 2>(v) } {
        raster_pos(v[0] as f64, v[1] as f64, 0.0, 1.0)
    }
}

/// `glRasterPos3s` (GL 1.5 §2.13).
#[no_mangle]
pub extern "C" fn glRasterPos3s(x: GLshort, y: GLshort, z: GLshort) {
    raster_pos(x as f64, y as f64, z as f64, 1.0)
}

/// `glRasterPos3sv`: NULL is ignored.
///
/// # Safety
/// `v` must be NULL or point to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos3sv(v: *const GLshort) {
    // SAFETY: 3 readable values, per the contract.
    if let Some(v) = unsafe { super::read_vec::<GLshort, 3>(v) } {
        raster_pos(v[0] as f64, v[1] as f64, v[2] as f64, 1.0)
    }
}

/// `glRasterPos3i` (GL 1.5 §2.13).
#[no_mangle]
pub extern "C" fn glRasterPos3i(x: GLint, y: GLint, z: GLint) {
    raster_pos(x as f64, y as f64, z as f64, 1.0)
}

/// `glRasterPos3iv`: NULL is ignored.
///
/// # Safety
/// `v` must be NULL or point to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos3iv(v: *const GLint) {
    // SAFETY: 3 readable values, per the contract.
    if let Some(v) = unsafe { super::read_vec::<GLint, 3>(v) } {
        raster_pos(v[0] as f64, v[1] as f64, v[2] as f64, 1.0)
    }
}

/// `glRasterPos3f` (GL 1.5 §2.13).
#[no_mangle]
pub extern "C" fn glRasterPos3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    raster_pos(x as f64, y as f64, z as f64, 1.0)
}

/// `glRasterPos3fv`: NULL is ignored.
///
/// # Safety
/// `v` must be NULL or point to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos3fv(v: *const GLfloat) {
    // SAFETY: 3 readable values, per the contract.
    if let Some(v) = unsafe { super::read_vec::<GLfloat, 3>(v) } {
        raster_pos(v[0] as f64, v[1] as f64, v[2] as f64, 1.0)
    }
}

/// `glRasterPos3d` (GL 1.5 §2.13).
#[no_mangle]
pub extern "C" fn glRasterPos3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    raster_pos(x as f64, y as f64, z as f64, 1.0)
}

/// `glRasterPos3dv`: NULL is ignored.
///
/// # Safety
/// `v` must be NULL or point to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos3dv(v: *const GLdouble) {
    // SAFETY: 3 readable values, per the contract.
    if let Some(v) = unsafe { super::read_vec::<GLdouble, 3>(v) } {
        raster_pos(v[0] as f64, v[1] as f64, v[2] as f64, 1.0)
    }
}

/// `glRasterPos4s` (GL 1.5 §2.13).
#[no_mangle]
pub extern "C" fn glRasterPos4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    raster_pos(x as f64, y as f64, z as f64, w as f64)
}

/// `glRasterPos4sv`: NULL is ignored.
///
/// # Safety
/// `v` must be NULL or point to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos4sv(v: *const GLshort) {
    // SAFETY: 4 readable values, per the contract.
    if let Some(v) = unsafe { super::read_vec::<GLshort, 4>(v) } {
        raster_pos(v[0] as f64, v[1] as f64, v[2] as f64, v[3] as f64)
    }
}

/// `glRasterPos4i` (GL 1.5 §2.13).
#[no_mangle]
pub extern "C" fn glRasterPos4i(x: GLint, y: GLint, z: GLint, w: GLint) {
    raster_pos(x as f64, y as f64, z as f64, w as f64)
}

/// `glRasterPos4iv`: NULL is ignored.
///
/// # Safety
/// `v` must be NULL or point to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos4iv(v: *const GLint) {
    // SAFETY: 4 readable values, per the contract.
    if let Some(v) = unsafe { super::read_vec::<GLint, 4>(v) } {
        raster_pos(v[0] as f64, v[1] as f64, v[2] as f64, v[3] as f64)
    }
}

/// `glRasterPos4f` (GL 1.5 §2.13).
#[no_mangle]
pub extern "C" fn glRasterPos4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    raster_pos(x as f64, y as f64, z as f64, w as f64)
}

/// `glRasterPos4fv`: NULL is ignored.
///
/// # Safety
/// `v` must be NULL or point to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos4fv(v: *const GLfloat) {
    // SAFETY: 4 readable values, per the contract.
    if let Some(v) = unsafe { super::read_vec::<GLfloat, 4>(v) } {
        raster_pos(v[0] as f64, v[1] as f64, v[2] as f64, v[3] as f64)
    }
}

/// `glRasterPos4d` (GL 1.5 §2.13).
#[no_mangle]
pub extern "C" fn glRasterPos4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    raster_pos(x as f64, y as f64, z as f64, w as f64)
}

/// `glRasterPos4dv`: NULL is ignored.
///
/// # Safety
/// `v` must be NULL or point to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos4dv(v: *const GLdouble) {
    // SAFETY: 4 readable values, per the contract.
    if let Some(v) = unsafe { super::read_vec::<GLdouble, 4>(v) } {
        raster_pos(v[0] as f64, v[1] as f64, v[2] as f64, v[3] as f64)
    }
}

/// `glWindowPos2s` (GL 1.4 §2.13).
#[no_mangle]
pub extern "C" fn glWindowPos2s(x: GLshort, y: GLshort) {
    window_pos(x as f64, y as f64, 0.0)
}

/// `glWindowPos2sv`: NULL is ignored.
///
/// # Safety
/// `v` must be NULL or point to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos2sv(v: *const GLshort) {
    // SAFETY: 2 readable values, per the contract.
    if let Some(v) = unsafe { super::read_vec::<GLshort, 2>(v) } {
        window_pos(v[0] as f64, v[1] as f64, 0.0)
    }
}

/// `glWindowPos2i` (GL 1.4 §2.13).
#[no_mangle]
pub extern "C" fn glWindowPos2i(x: GLint, y: GLint) {
    window_pos(x as f64, y as f64, 0.0)
}

/// `glWindowPos2iv`: NULL is ignored.
///
/// # Safety
/// `v` must be NULL or point to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos2iv(v: *const GLint) {
    // SAFETY: 2 readable values, per the contract.
    if let Some(v) = unsafe { super::read_vec::<GLint, 2>(v) } {
        window_pos(v[0] as f64, v[1] as f64, 0.0)
    }
}

/// `glWindowPos2f` (GL 1.4 §2.13).
#[no_mangle]
pub extern "C" fn glWindowPos2f(x: GLfloat, y: GLfloat) {
    window_pos(x as f64, y as f64, 0.0)
}

/// `glWindowPos2fv`: NULL is ignored.
///
/// # Safety
/// `v` must be NULL or point to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos2fv(v: *const GLfloat) {
    // SAFETY: 2 readable values, per the contract.
    if let Some(v) = unsafe { super::read_vec::<GLfloat, 2>(v) } {
        window_pos(v[0] as f64, v[1] as f64, 0.0)
    }
}

/// `glWindowPos2d` (GL 1.4 §2.13).
#[no_mangle]
pub extern "C" fn glWindowPos2d(x: GLdouble, y: GLdouble) {
    window_pos(x as f64, y as f64, 0.0)
}

/// `glWindowPos2dv`: NULL is ignored.
///
/// # Safety
/// `v` must be NULL or point to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos2dv(v: *const GLdouble) {
    // SAFETY: 2 readable values, per the contract.
    if let Some(v) = unsafe { super::read_vec::<GLdouble, 2>(v) } {
        window_pos(v[0] as f64, v[1] as f64, 0.0)
    }
}

/// `glWindowPos3s` (GL 1.4 §2.13).
#[no_mangle]
pub extern "C" fn glWindowPos3s(x: GLshort, y: GLshort, z: GLshort) {
    window_pos(x as f64, y as f64, z as f64)
}

/// `glWindowPos3sv`: NULL is ignored.
///
/// # Safety
/// `v` must be NULL or point to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos3sv(v: *const GLshort) {
    // SAFETY: 3 readable values, per the contract.
    if let Some(v) = unsafe { super::read_vec::<GLshort, 3>(v) } {
        window_pos(v[0] as f64, v[1] as f64, v[2] as f64)
    }
}

/// `glWindowPos3i` (GL 1.4 §2.13).
#[no_mangle]
pub extern "C" fn glWindowPos3i(x: GLint, y: GLint, z: GLint) {
    window_pos(x as f64, y as f64, z as f64)
}

/// `glWindowPos3iv`: NULL is ignored.
///
/// # Safety
/// `v` must be NULL or point to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos3iv(v: *const GLint) {
    // SAFETY: 3 readable values, per the contract.
    if let Some(v) = unsafe { super::read_vec::<GLint, 3>(v) } {
        window_pos(v[0] as f64, v[1] as f64, v[2] as f64)
    }
}

/// `glWindowPos3f` (GL 1.4 §2.13).
#[no_mangle]
pub extern "C" fn glWindowPos3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    window_pos(x as f64, y as f64, z as f64)
}

/// `glWindowPos3fv`: NULL is ignored.
///
/// # Safety
/// `v` must be NULL or point to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos3fv(v: *const GLfloat) {
    // SAFETY: 3 readable values, per the contract.
    if let Some(v) = unsafe { super::read_vec::<GLfloat, 3>(v) } {
        window_pos(v[0] as f64, v[1] as f64, v[2] as f64)
    }
}

/// `glWindowPos3d` (GL 1.4 §2.13).
#[no_mangle]
pub extern "C" fn glWindowPos3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    window_pos(x as f64, y as f64, z as f64)
}

/// `glWindowPos3dv`: NULL is ignored.
///
/// # Safety
/// `v` must be NULL or point to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos3dv(v: *const GLdouble) {
    // SAFETY: 3 readable values, per the contract.
    if let Some(v) = unsafe { super::read_vec::<GLdouble, 3>(v) } {
        window_pos(v[0] as f64, v[1] as f64, v[2] as f64)
    }
}

/// `glBitmap` (GL 1.5 §3.7): NULL `bitmap` draws nothing but still moves
/// the raster position (Mesa's behaviour). GL_INVALID_VALUE for a negative
/// size.
///
/// # Safety
/// `bitmap` must be NULL or hold the bitmap as the unpack modes lay it out.
#[no_mangle]
pub unsafe extern "C" fn glBitmap(
    width: GLsizei,
    height: GLsizei,
    xorig: GLfloat,
    yorig: GLfloat,
    xmove: GLfloat,
    ymove: GLfloat,
    bitmap: *const GLubyte,
) {
    let size = (width > 0 && height > 0).then_some((width as u32, height as u32));
    // SAFETY: NULL or the bitmap's bytes under the unpack modes.
    unsafe {
        super::lists::pixel_cmd(
            bitmap,
            move |os| size.map(|(w, h)| bitmap_layout(&os.gl.state().unpack, w, h).1),
            move |os, data| {
                let _ = os
                    .gl
                    .bitmap(width, height, xorig, yorig, xmove, ymove, data);
                os.dirty = true;
            },
        )
    }
}

/// `glPixelZoom`.
#[no_mangle]
pub extern "C" fn glPixelZoom(xfactor: GLfloat, yfactor: GLfloat) {
    gl_cmd(move |os| {
        let _ = os.gl.pixel_zoom(xfactor, yfactor);
    })
}

fn transfer_param(pname: GLenum) -> Option<PixelTransferParam> {
    use PixelTransferParam::*;
    Some(match pname {
        GL_MAP_COLOR => MapColor,
        GL_MAP_STENCIL => MapStencil,
        GL_INDEX_SHIFT => IndexShift,
        GL_INDEX_OFFSET => IndexOffset,
        GL_RED_SCALE => Scale(0),
        GL_GREEN_SCALE => Scale(1),
        GL_BLUE_SCALE => Scale(2),
        GL_ALPHA_SCALE => Scale(3),
        GL_RED_BIAS => Bias(0),
        GL_GREEN_BIAS => Bias(1),
        GL_BLUE_BIAS => Bias(2),
        GL_ALPHA_BIAS => Bias(3),
        GL_DEPTH_SCALE => DepthScale,
        GL_DEPTH_BIAS => DepthBias,
        _ => return None,
    })
}

fn pixel_transfer(os: &mut OsContext, pname: GLenum, value: f32) {
    if refuse_in_begin(os) {
        return;
    }
    match transfer_param(pname) {
        Some(p) => {
            let _ = os.gl.pixel_transfer(p, value);
        }
        None => fail(os, GlError::InvalidEnum),
    }
}

/// `glPixelTransferf`: GL_INVALID_ENUM for an unknown parameter.
#[no_mangle]
pub extern "C" fn glPixelTransferf(pname: GLenum, param: GLfloat) {
    gl_cmd(move |os| pixel_transfer(os, pname, param))
}

/// `glPixelTransferi`.
#[no_mangle]
pub extern "C" fn glPixelTransferi(pname: GLenum, param: GLint) {
    gl_cmd(move |os| pixel_transfer(os, pname, param as f32))
}

fn pixel_map_of(map: GLenum) -> Option<PixelMap> {
    Some(match map {
        GL_PIXEL_MAP_I_TO_I => PixelMap::IToI,
        0x0C71 => PixelMap::SToS,
        0x0C72..=0x0C75 => PixelMap::IToRgba((map - 0x0C72) as usize),
        0x0C76..=GL_PIXEL_MAP_A_TO_A => PixelMap::RgbaToRgba((map - 0x0C76) as usize),
        _ => return None,
    })
}

/// glPixelMap with `size` values converted by `conv`.
///
/// # Safety
/// `values` must be NULL or point to `size` values.
unsafe fn pixel_map<T: Copy>(
    map: GLenum,
    size: GLsizei,
    values: *const T,
    conv: impl Fn(T) -> f32,
) {
    // The values are read when the command is issued.
    let f: Option<Vec<f32>> = (!values.is_null() && size >= 1 && size as usize <= MAX_PIXEL_MAP)
        .then(|| {
            // SAFETY: `size` readable values, per the contract.
            let v = unsafe { std::slice::from_raw_parts(values, size as usize) };
            v.iter().map(|&x| conv(x)).collect()
        });
    gl_cmd(move |os| {
        if refuse_in_begin(os) {
            return;
        }
        let Some(m) = pixel_map_of(map) else {
            return fail(os, GlError::InvalidEnum);
        };
        if size < 1 || size as usize > MAX_PIXEL_MAP {
            return fail(os, GlError::InvalidValue);
        }
        if let Some(f) = &f {
            let _ = os.gl.pixel_map(m, f);
        }
    })
}

/// `glPixelMapfv`: GL_INVALID_ENUM for an unknown map, GL_INVALID_VALUE
/// for a size outside [1, GL_MAX_PIXEL_MAP_TABLE] (or not a power of two
/// for the I_TO_* and S_TO_S maps).
///
/// # Safety
/// `values` must be NULL or point to `mapsize` values.
#[no_mangle]
pub unsafe extern "C" fn glPixelMapfv(map: GLenum, mapsize: GLsizei, values: *const GLfloat) {
    // SAFETY: forwarded contract.
    unsafe { pixel_map(map, mapsize, values, |x| x) }
}

/// `glPixelMapuiv`: colour entries are c / (2^32 − 1).
///
/// # Safety
/// `values` must be NULL or point to `mapsize` values.
#[no_mangle]
pub unsafe extern "C" fn glPixelMapuiv(map: GLenum, mapsize: GLsizei, values: *const GLuint) {
    let colour = pixel_map_of(map)
        .is_some_and(|m| matches!(m, PixelMap::IToRgba(_) | PixelMap::RgbaToRgba(_)));
    // SAFETY: forwarded contract.
    unsafe {
        pixel_map(map, mapsize, values, |x| {
            if colour {
                (x as f64 / u32::MAX as f64) as f32
            } else {
                x as f32
            }
        })
    }
}

/// `glPixelMapusv`: colour entries are c / 65535.
///
/// # Safety
/// `values` must be NULL or point to `mapsize` values.
#[no_mangle]
pub unsafe extern "C" fn glPixelMapusv(map: GLenum, mapsize: GLsizei, values: *const GLushort) {
    let colour = pixel_map_of(map)
        .is_some_and(|m| matches!(m, PixelMap::IToRgba(_) | PixelMap::RgbaToRgba(_)));
    // SAFETY: forwarded contract.
    unsafe {
        pixel_map(map, mapsize, values, |x| {
            if colour {
                x as f32 / 65535.0
            } else {
                x as f32
            }
        })
    }
}

/// glGetPixelMap's entries of `map` converted by `conv` into `values`.
///
/// # Safety
/// `values` must be NULL or have room for the map's entries.
unsafe fn get_pixel_map<T: Copy>(map: GLenum, values: *mut T, conv: impl Fn(f32, bool) -> T) {
    with_gl((), |os| {
        if refuse_in_begin(os) {
            return;
        }
        let Some(m) = pixel_map_of(map) else {
            return fail(os, GlError::InvalidEnum);
        };
        let colour = matches!(m, PixelMap::IToRgba(_) | PixelMap::RgbaToRgba(_));
        if let Ok(v) = os.gl.get_pixel_map(m) {
            let out: Vec<T> = v.iter().map(|&x| conv(x, colour)).collect();
            // SAFETY: room for the entries, per the contract.
            unsafe { super::write_out(values, &out) };
        }
    })
}

/// `glGetPixelMapfv`.
///
/// # Safety
/// `values` must be NULL or have room for the map's entries.
#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapfv(map: GLenum, values: *mut GLfloat) {
    // SAFETY: forwarded contract.
    unsafe { get_pixel_map(map, values, |x, _| x) }
}

/// `glGetPixelMapuiv`: colour entries scaled to 2^32 − 1.
///
/// # Safety
/// `values` must be NULL or have room for the map's entries.
#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapuiv(map: GLenum, values: *mut GLuint) {
    // SAFETY: forwarded contract.
    unsafe {
        get_pixel_map(map, values, |x, colour| {
            if colour {
                (x as f64 * u32::MAX as f64).round() as u32
            } else {
                x.clamp(0.0, u32::MAX as f32) as u32
            }
        })
    }
}

/// `glGetPixelMapusv`: colour entries scaled to 65535.
///
/// # Safety
/// `values` must be NULL or have room for the map's entries.
#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapusv(map: GLenum, values: *mut GLushort) {
    // SAFETY: forwarded contract.
    unsafe {
        get_pixel_map(map, values, |x, colour| {
            if colour {
                (x * 65535.0).round() as u16
            } else {
                x.clamp(0.0, 65535.0) as u16
            }
        })
    }
}

/// The type of glDrawPixels, glReadPixels and glGetTexImage data: every
/// type of GL 1.5 table 3.5 but GL_BITMAP (that and unknown types are
/// GL_INVALID_ENUM).
pub(crate) fn data_type(ty: GLenum) -> Option<PixelDataType> {
    <PixelDataType as super::decode::GlEnum>::from_gl(ty)
}

/// `glDrawPixels` (GL 1.5 §3.6.4, §4.3.1). Errors: GL_INVALID_ENUM for an
/// unknown format or type (GL_BITMAP too); GL_INVALID_OPERATION for
/// GL_STENCIL_INDEX without a stencil buffer and GL_COLOR_INDEX
/// (parvo does not convert colour indices); GL_INVALID_VALUE for a negative size. NULL `pixels` draws
/// nothing (Mesa's behaviour).
///
/// # Safety
/// `pixels` must be NULL or hold the rectangle as the unpack modes lay it out.
#[no_mangle]
pub unsafe extern "C" fn glDrawPixels(
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    // SAFETY: NULL or the rectangle's bytes under the unpack modes.
    unsafe {
        super::lists::pixel_cmd(
            pixels.cast(),
            move |os| draw_pixels_len(os, width, height, format, ty),
            move |os, data| draw_pixels(os, width, height, format, ty, data),
        )
    }
}

/// The bytes glDrawPixels reads, if its arguments give a size.
fn draw_pixels_len(
    os: &OsContext,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
) -> Option<usize> {
    // Stencil indices are unpacked as one-component groups.
    let f = if format == GL_STENCIL_INDEX {
        PixelFormat::Luminance
    } else {
        PixelFormat::from_gl(format)?
    };
    let t = data_type(ty)?;
    if width <= 0 || height <= 0 {
        return None;
    }
    let layout = os
        .gl
        .state()
        .unpack
        .layout(width as u32, height as u32, f, t)
        .ok()?;
    Some(layout.needed)
}

/// glDrawPixels executed, with the caller's bytes (`None` for NULL).
fn draw_pixels(
    os: &mut OsContext,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: Option<&[u8]>,
) {
    if refuse_in_begin(os) {
        return;
    }
    if format == GL_STENCIL_INDEX {
        return draw_stencil(os, width, height, ty, pixels);
    }
    if format == GL_COLOR_INDEX {
        if data_type(ty).is_none() && ty != GL_BITMAP {
            return fail(os, GlError::InvalidEnum);
        }
        return fail(os, GlError::InvalidOperation);
    }
    let Some(f) = decode::<PixelFormat>(os, format) else {
        return;
    };
    let Some(t) = data_type(ty) else {
        return fail(os, GlError::InvalidEnum);
    };
    if width < 0 || height < 0 {
        return fail(os, GlError::InvalidValue);
    }
    let data = match pixels {
        Some(p) if width > 0 && height > 0 => {
            if os
                .gl
                .state()
                .unpack
                .layout(width as u32, height as u32, f, t)
                .is_err()
            {
                return fail(os, GlError::InvalidValue);
            }
            Some(p)
        }
        _ => None,
    };
    let _ = os.gl.draw_pixels(width, height, f, t, data);
    os.dirty = true;
}

/// glDrawPixels(GL_STENCIL_INDEX) executed, with the caller's bytes as
/// `pixel_cmd` read them (`None` for NULL): GL_INVALID_ENUM for an unknown
/// type (GL_BITMAP included), GL_INVALID_VALUE for a negative size,
/// GL_INVALID_OPERATION without a stencil buffer.
fn draw_stencil(
    os: &mut OsContext,
    width: GLsizei,
    height: GLsizei,
    ty: GLenum,
    pixels: Option<&[u8]>,
) {
    let Some(t) = data_type(ty) else {
        return fail(os, GlError::InvalidEnum);
    };
    if width < 0 || height < 0 {
        return fail(os, GlError::InvalidValue);
    }
    let data = match pixels {
        Some(p) if width > 0 && height > 0 => Some(p),
        _ => None,
    };
    let _ = os.gl.draw_stencil_pixels(width, height, t, data);
}

/// `glCopyPixels` (GL 1.5 §4.3.3): GL_COLOR, GL_DEPTH or GL_STENCIL
/// (GL_INVALID_OPERATION without a stencil buffer), other types
/// GL_INVALID_ENUM.
#[no_mangle]
pub extern "C" fn glCopyPixels(x: GLint, y: GLint, width: GLsizei, height: GLsizei, ty: GLenum) {
    gl_cmd(move |os| {
        if refuse_in_begin(os) {
            return;
        }
        let t = match ty {
            GL_COLOR => CopyPixelsType::Color,
            GL_DEPTH => CopyPixelsType::Depth,
            GL_STENCIL => {
                let _ = os.gl.copy_stencil_pixels(x, y, width, height);
                return;
            }
            _ => return fail(os, GlError::InvalidEnum),
        };
        let _ = os.gl.copy_pixels(x, y, width, height, t);
        os.dirty = true;
    })
}

/// The glGet values of the raster position, zoom, pixel transfer, pixel
/// maps and the pixel-store modes kept here.
pub(crate) fn query(os: &mut OsContext, pname: GLenum) -> Option<Vec<Value>> {
    use Value::*;
    let s = os.gl.state();
    let p = &s.pixels;
    let rp = &p.raster_pos;
    let t = &p.transfer;
    let floats = |v: &[f32]| v.iter().map(|&x| Float(x as f64)).collect::<Vec<_>>();
    Some(match pname {
        GL_CURRENT_RASTER_POSITION => floats(&rp.window),
        GL_CURRENT_RASTER_POSITION_VALID => vec![Bool(rp.valid)],
        GL_CURRENT_RASTER_COLOR => rp.color.iter().map(|&c| Norm(c as f64)).collect(),
        GL_CURRENT_RASTER_INDEX => vec![Int(1)],
        GL_CURRENT_RASTER_TEXTURE_COORDS => floats(&rp.texcoords[s.active_unit]),
        GL_CURRENT_RASTER_DISTANCE => floats(&[rp.distance]),
        GL_ZOOM_X => floats(&[p.zoom[0]]),
        GL_ZOOM_Y => floats(&[p.zoom[1]]),
        GL_MAP_COLOR => vec![Bool(t.map_color)],
        GL_MAP_STENCIL => vec![Bool(t.map_stencil)],
        GL_INDEX_SHIFT => vec![Int(t.index_shift as i64)],
        GL_INDEX_OFFSET => vec![Int(t.index_offset as i64)],
        GL_RED_SCALE => floats(&[t.scale[0]]),
        GL_GREEN_SCALE => floats(&[t.scale[1]]),
        GL_BLUE_SCALE => floats(&[t.scale[2]]),
        GL_ALPHA_SCALE => floats(&[t.scale[3]]),
        GL_RED_BIAS => floats(&[t.bias[0]]),
        GL_GREEN_BIAS => floats(&[t.bias[1]]),
        GL_BLUE_BIAS => floats(&[t.bias[2]]),
        GL_ALPHA_BIAS => floats(&[t.bias[3]]),
        GL_DEPTH_SCALE => floats(&[t.depth_scale]),
        GL_DEPTH_BIAS => floats(&[t.depth_bias]),
        GL_MAX_PIXEL_MAP_TABLE => vec![Int(MAX_PIXEL_MAP as i64)],
        GL_PIXEL_MAP_I_TO_I_SIZE..=GL_PIXEL_MAP_A_TO_A_SIZE => {
            let m = pixel_map_of(pname - GL_PIXEL_MAP_I_TO_I_SIZE + GL_PIXEL_MAP_I_TO_I)?;
            vec![Int(t.maps[map_index(m)].len() as i64)]
        }
        GL_PACK_SWAP_BYTES => vec![Bool(p.pack_modes.swap_bytes)],
        GL_PACK_LSB_FIRST => vec![Bool(p.pack_modes.lsb_first)],
        GL_PACK_IMAGE_HEIGHT => vec![Int(p.pack_modes.image_height as i64)],
        GL_PACK_SKIP_IMAGES => vec![Int(p.pack_modes.skip_images as i64)],
        GL_UNPACK_SWAP_BYTES => vec![Bool(p.unpack_modes.swap_bytes)],
        GL_UNPACK_LSB_FIRST => vec![Bool(p.unpack_modes.lsb_first)],
        GL_UNPACK_IMAGE_HEIGHT => vec![Int(p.unpack_modes.image_height as i64)],
        GL_UNPACK_SKIP_IMAGES => vec![Int(p.unpack_modes.skip_images as i64)],
        _ => return None,
    })
}

/// The place of `m` among the ten maps.
fn map_index(m: PixelMap) -> usize {
    match m {
        PixelMap::IToI => 0,
        PixelMap::SToS => 1,
        PixelMap::IToRgba(k) => 2 + k,
        PixelMap::RgbaToRgba(k) => 6 + k,
    }
}

exports! {
    glRasterPos2s,
    glRasterPos2sv,
    glRasterPos2i,
    glRasterPos2iv,
    glRasterPos2f,
    glRasterPos2fv,
    glRasterPos2d,
    glRasterPos2dv,
    glRasterPos3s,
    glRasterPos3sv,
    glRasterPos3i,
    glRasterPos3iv,
    glRasterPos3f,
    glRasterPos3fv,
    glRasterPos3d,
    glRasterPos3dv,
    glRasterPos4s,
    glRasterPos4sv,
    glRasterPos4i,
    glRasterPos4iv,
    glRasterPos4f,
    glRasterPos4fv,
    glRasterPos4d,
    glRasterPos4dv,
    glWindowPos2s,
    glWindowPos2sv,
    glWindowPos2i,
    glWindowPos2iv,
    glWindowPos2f,
    glWindowPos2fv,
    glWindowPos2d,
    glWindowPos2dv,
    glWindowPos3s,
    glWindowPos3sv,
    glWindowPos3i,
    glWindowPos3iv,
    glWindowPos3f,
    glWindowPos3fv,
    glWindowPos3d,
    glWindowPos3dv,
    glBitmap,
    glPixelZoom,
    glPixelTransferf,
    glPixelTransferi,
    glPixelMapfv,
    glPixelMapuiv,
    glPixelMapusv,
    glGetPixelMapfv,
    glGetPixelMapuiv,
    glGetPixelMapusv,
    glDrawPixels,
    glCopyPixels,
}
