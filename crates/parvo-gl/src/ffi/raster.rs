//! Points, lines and polygon modes (GL 1.5 §2.6.2, §3.3–3.5): glPointSize,
//! glPointParameter (and its ARB and EXT names), glLineWidth,
//! glLineStipple, glPolygonMode, glPolygonStipple, glGetPolygonStipple,
//! glEdgeFlag, glEdgeFlagPointer, and the glGet values of their state.

use super::binding::OsContext;
use super::decode::GlEnum;
use super::query::Value;
use super::{decode, fail, gl_cmd, read_vec, refuse_in_begin, with_gl};
use crate::context::{bitmap_layout, limits};
use crate::gl::*;
use crate::{GlError, PointParam};
use parvo::pipeline::{CullFace, PolygonMode};

/// `glPointSize`: GL_INVALID_VALUE for a size ≤ 0.
#[no_mangle]
pub extern "C" fn glPointSize(size: GLfloat) {
    gl_cmd(move |os| {
        let _ = os.gl.point_size(size);
    })
}

/// `glLineWidth`: GL_INVALID_VALUE for a width ≤ 0.
#[no_mangle]
pub extern "C" fn glLineWidth(width: GLfloat) {
    gl_cmd(move |os| {
        let _ = os.gl.line_width(width);
    })
}

/// `glLineStipple`: the factor is clamped to [1, 256].
#[no_mangle]
pub extern "C" fn glLineStipple(factor: GLint, pattern: GLushort) {
    gl_cmd(move |os| {
        let _ = os.gl.line_stipple(factor, pattern);
    })
}

/// `glPolygonMode`: GL_INVALID_ENUM for a face other than GL_FRONT,
/// GL_BACK, GL_FRONT_AND_BACK or a mode other than GL_POINT, GL_LINE,
/// GL_FILL.
#[no_mangle]
pub extern "C" fn glPolygonMode(face: GLenum, mode: GLenum) {
    gl_cmd(move |os| {
        let Some(face) = decode::<CullFace>(os, face) else {
            return;
        };
        let Some(mode) = decode::<PolygonMode>(os, mode) else {
            return;
        };
        let _ = os.gl.polygon_mode(face, mode);
    })
}

/// `glPolygonStipple`: the 32x32 pattern, unpacked with the unpack
/// pixel-store state. NULL is ignored.
///
/// # Safety
/// `mask` must be NULL or hold the pattern as the unpack state lays it out.
#[no_mangle]
pub unsafe extern "C" fn glPolygonStipple(mask: *const GLubyte) {
    // SAFETY: NULL or the pattern's bytes under the unpack modes.
    unsafe {
        super::lists::pixel_cmd(
            mask,
            |os| Some(bitmap_layout(&os.gl.state().unpack, 32, 32).1),
            |os, data| {
                if refuse_in_begin(os) {
                    return;
                }
                if let Some(d) = data {
                    let _ = os.gl.polygon_stipple(d);
                }
            },
        )
    }
}

/// `glGetPolygonStipple`: the pattern, packed with the pack pixel-store
/// state. NULL is ignored.
///
/// # Safety
/// `mask` must be NULL or have room for the pattern as the pack state lays
/// it out.
#[no_mangle]
pub unsafe extern "C" fn glGetPolygonStipple(mask: *mut GLubyte) {
    with_gl((), |os| {
        if refuse_in_begin(os) || mask.is_null() {
            return;
        }
        let (_, needed) = bitmap_layout(&os.gl.state().pack, 32, 32);
        // SAFETY: the caller guarantees room for the pattern's bytes.
        let out = unsafe { std::slice::from_raw_parts_mut(mask, needed) };
        let _ = os.gl.get_polygon_stipple(out);
    })
}

/// The parameter `pname` names; `vector` for the `v` forms, the only ones
/// that take GL_POINT_DISTANCE_ATTENUATION.
fn point_param(pname: GLenum, vector: bool) -> Option<PointParam> {
    Some(match pname {
        GL_POINT_SIZE_MIN => PointParam::SizeMin,
        GL_POINT_SIZE_MAX => PointParam::SizeMax,
        GL_POINT_FADE_THRESHOLD_SIZE => PointParam::FadeThreshold,
        GL_POINT_DISTANCE_ATTENUATION if vector => PointParam::DistanceAttenuation,
        _ => return None,
    })
}

/// glPointParameter with up to three values.
fn point_parameter(os: &mut OsContext, pname: GLenum, values: &[f32], vector: bool) {
    if refuse_in_begin(os) {
        return;
    }
    match point_param(pname, vector) {
        Some(p) => {
            let _ = os.gl.point_parameter(p, values);
        }
        None => fail(os, GlError::InvalidEnum),
    }
}

/// Reads the values of a `v` form: three for the attenuation, else one.
///
/// # Safety
/// `params` must be NULL or hold as many values as `pname` takes.
unsafe fn point_values<T: Copy + Into<f64>>(pname: GLenum, params: *const T) -> Option<[f32; 3]> {
    if pname == GL_POINT_DISTANCE_ATTENUATION {
        // SAFETY: three values, per the contract.
        let v: [T; 3] = unsafe { read_vec(params) }?;
        Some(v.map(|x| x.into() as f32))
    } else {
        // SAFETY: one value, per the contract.
        let [v]: [T; 1] = unsafe { read_vec(params) }?;
        Some([v.into() as f32, 0.0, 0.0])
    }
}

/// Defines glPointParameterf-like and glPointParameterfv-like entry points.
macro_rules! point_parameter_fns {
    ($($f:ident, $fv:ident, $t:ty;)*) => {$(
        #[doc = concat!("`", stringify!($f), "`: GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX or GL_POINT_FADE_THRESHOLD_SIZE (GL_INVALID_VALUE if negative).")]
        #[no_mangle]
        pub extern "C" fn $f(pname: GLenum, param: $t) {
            gl_cmd(move |os| point_parameter(os, pname, &[param as f32], false))
        }

        #[doc = concat!("`", stringify!($fv), "`: as the scalar form, or GL_POINT_DISTANCE_ATTENUATION's (a, b, c). NULL is ignored.")]
        ///
        /// # Safety
        /// `params` must be NULL or hold the parameter's values.
        #[no_mangle]
        pub unsafe extern "C" fn $fv(pname: GLenum, params: *const $t) {
            // SAFETY: NULL or the parameter's values, per the contract.
            let Some(v) = (unsafe { point_values(pname, params) }) else {
                return;
            };
            gl_cmd(move |os| point_parameter(os, pname, &v, true))
        }
    )*};
}

point_parameter_fns! {
    glPointParameterf, glPointParameterfv, GLfloat;
    glPointParameteri, glPointParameteriv, GLint;
}

/// `glEdgeFlag`: the current edge flag (allowed between glBegin and glEnd).
#[no_mangle]
pub extern "C" fn glEdgeFlag(flag: GLboolean) {
    gl_cmd(move |os| os.gl.edge_flag(flag != GL_FALSE))
}

/// `glEdgeFlagv`: NULL is ignored.
///
/// # Safety
/// `flag` must be NULL or point to one GLboolean.
#[no_mangle]
pub unsafe extern "C" fn glEdgeFlagv(flag: *const GLboolean) {
    // SAFETY: NULL or one readable value, per the contract.
    let Some([f]) = (unsafe { read_vec::<GLboolean, 1>(flag) }) else {
        return;
    };
    gl_cmd(move |os| os.gl.edge_flag(f != GL_FALSE))
}

/// `glEdgeFlagPointer`: one GLboolean per element; GL_INVALID_VALUE for a
/// negative stride. The memory is read at draw time.
#[no_mangle]
pub extern "C" fn glEdgeFlagPointer(stride: GLsizei, ptr: *const GLvoid) {
    with_gl((), |os| {
        if stride < 0 {
            return fail(os, GlError::InvalidValue);
        }
        let buffer = os.buffers.array_binding;
        let a = &mut os.arrays.edge_flag;
        a.stride = stride;
        a.ptr = ptr;
        a.buffer = buffer;
    })
}

/// The glGet values of the point, line and polygon state, or `None` for
/// another `pname`.
pub(crate) fn query(os: &mut OsContext, pname: GLenum) -> Option<Vec<Value>> {
    use Value::*;
    let r = &os.gl.state().raster;
    let floats = |v: &[f32]| v.iter().map(|&x| Float(x as f64)).collect::<Vec<_>>();
    Some(match pname {
        GL_POINT_SIZE => floats(&[r.point_size]),
        GL_SMOOTH_POINT_SIZE_RANGE | GL_SMOOTH_LINE_WIDTH_RANGE => floats(&limits::SMOOTH_RANGE),
        GL_SMOOTH_POINT_SIZE_GRANULARITY | GL_SMOOTH_LINE_WIDTH_GRANULARITY => {
            floats(&[limits::GRANULARITY])
        }
        GL_ALIASED_POINT_SIZE_RANGE | GL_ALIASED_LINE_WIDTH_RANGE => floats(&limits::ALIASED_RANGE),
        GL_LINE_WIDTH => floats(&[r.line_width]),
        GL_LINE_STIPPLE_PATTERN => vec![Int(r.stipple_pattern as i64)],
        GL_LINE_STIPPLE_REPEAT => vec![Int(r.stipple_factor as i64)],
        GL_POLYGON_MODE => r
            .polygon_mode
            .iter()
            .map(|m| Int(m.to_gl() as i64))
            .collect(),
        GL_POINT_SIZE_MIN => floats(&[r.point.size_min]),
        GL_POINT_SIZE_MAX => floats(&[r.point.size_max]),
        GL_POINT_FADE_THRESHOLD_SIZE => floats(&[r.point.fade_threshold]),
        GL_POINT_DISTANCE_ATTENUATION => floats(&r.point.attenuation),
        GL_EDGE_FLAG => vec![Bool(r.edge_flag)],
        GL_EDGE_FLAG_ARRAY_STRIDE => vec![Int(os.arrays.edge_flag.stride as i64)],
        _ => return None,
    })
}

exports! {
    glPointSize,
    glLineWidth,
    glLineStipple,
    glPolygonMode,
    glPolygonStipple,
    glGetPolygonStipple,
    glPointParameterf,
    glPointParameterfv,
    glPointParameteri,
    glPointParameteriv,
    glEdgeFlag,
    glEdgeFlagv,
    glEdgeFlagPointer;
    alias glPointParameterfARB => glPointParameterf(pname: GLenum, param: GLfloat);
    unsafe alias glPointParameterfvARB => glPointParameterfv(pname: GLenum, params: *const GLfloat);
    alias glPointParameterfEXT => glPointParameterf(pname: GLenum, param: GLfloat);
    unsafe alias glPointParameterfvEXT => glPointParameterfv(pname: GLenum, params: *const GLfloat);
}
