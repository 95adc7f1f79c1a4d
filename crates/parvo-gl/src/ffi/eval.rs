//! Evaluators (GL 1.5 §5.1): glMap1{f,d}, glMap2{f,d}, glEvalCoord1/2 in
//! every form, glMapGrid1/2{f,d}, glEvalMesh1/2, glEvalPoint1/2 and
//! glGetMap{f,d,i}v. The maps' enables (GL_MAP1_*, GL_MAP2_*,
//! GL_AUTO_NORMAL) go through glEnable (`ffi/state.rs`).

use super::binding::OsContext;
use super::query::Value;
use super::{fail, gl_cmd, read_vec, refuse_in_begin, with_gl, write_out};
use crate::gl::*;
use crate::{EvalCap, GlError, MapQuery, MapTarget, MeshMode, MAX_EVAL_ORDER};

/// The target of a GL_MAP1_* (`false`) or GL_MAP2_* (`true`) value.
pub(crate) fn map_target(v: GLenum) -> Option<(bool, MapTarget)> {
    let (two_d, base) = match v {
        GL_MAP1_COLOR_4..=GL_MAP1_VERTEX_4 => (false, v - GL_MAP1_COLOR_4),
        GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4 => (true, v - GL_MAP2_COLOR_4),
        _ => return None,
    };
    // GL's order: COLOR_4, INDEX, NORMAL, TEXTURE_COORD_1..4, VERTEX_3, _4.
    let t = [
        MapTarget::Color4,
        MapTarget::Index,
        MapTarget::Normal,
        MapTarget::TexCoord1,
        MapTarget::TexCoord2,
        MapTarget::TexCoord3,
        MapTarget::TexCoord4,
        MapTarget::Vertex3,
        MapTarget::Vertex4,
    ][base as usize];
    Some((two_d, t))
}

/// The evaluator capability a glEnable value names, if any.
pub(crate) fn eval_cap(v: GLenum) -> Option<EvalCap> {
    if v == GL_AUTO_NORMAL {
        return Some(EvalCap::AutoNormal);
    }
    map_target(v).map(|(two_d, t)| {
        if two_d {
            EvalCap::Map2(t)
        } else {
            EvalCap::Map1(t)
        }
    })
}

/// Decodes a glMap target of the wanted dimension, recording the error
/// (GL_INVALID_OPERATION inside glBegin, else GL_INVALID_ENUM).
fn decode_target(os: &mut OsContext, target: GLenum, two_d: bool) -> Option<MapTarget> {
    if refuse_in_begin(os) {
        return None;
    }
    match map_target(target) {
        Some((d, t)) if d == two_d => Some(t),
        _ => {
            fail(os, GlError::InvalidEnum);
            None
        }
    }
}

/// Whether a map direction's order and stride are valid for points of
/// `k` values (else the Context reports the error, before anything is
/// read).
fn valid(order: GLint, stride: GLint, k: usize) -> bool {
    (1..=MAX_EVAL_ORDER as GLint).contains(&order) && stride >= k as GLint
}

/// The `k` values at each of `offsets` (in values of `T` from `p`), packed,
/// as f32: only the control points themselves are read, however large the
/// strides between them.
///
/// # Safety
/// `p` must hold `offset + k` readable values for each offset.
unsafe fn gather<T: Copy + Into<f64>>(
    p: *const T,
    offsets: impl Iterator<Item = usize>,
    k: usize,
) -> Vec<f32> {
    let mut out = Vec::new();
    for at in offsets {
        for c in 0..k {
            // SAFETY: within the point at `at`, per the contract.
            out.push(unsafe { p.add(at + c).read_unaligned() }.into() as f32);
        }
    }
    out
}

/// glMap1 for either type.
///
/// # Safety
/// `points` must be NULL or hold the control points glMap1 names.
unsafe fn map1<T: Copy + Into<f64>>(
    target: GLenum,
    u1: f64,
    u2: f64,
    stride: GLint,
    order: GLint,
    points: *const T,
) {
    // The points are read when the command is issued (GL 1.5 §5.4: glMap
    // is compiled into display lists with its points); its errors come
    // when it executes.
    let packed = match map_target(target) {
        Some((false, t)) if valid(order, stride, t.components()) && !points.is_null() => {
            let (k, s) = (t.components(), stride as usize);
            // SAFETY: the caller's buffer holds the points at the stride.
            Some(unsafe { gather(points, (0..order as usize).map(|i| i * s), k) })
        }
        _ => None,
    };
    gl_cmd(move |os| {
        let Some(t) = decode_target(os, target, false) else {
            return;
        };
        let k = t.components();
        if !valid(order, stride, k) {
            // The Context names the error (GL_INVALID_VALUE).
            let _ = os
                .gl
                .map1(t, u1 as f32, u2 as f32, stride.max(0) as usize, order, &[]);
            return;
        }
        let Some(packed) = &packed else {
            return fail(os, GlError::InvalidValue);
        };
        let _ = os.gl.map1(t, u1 as f32, u2 as f32, k, order, packed);
    })
}

/// glMap2 for either type.
///
/// # Safety
/// `points` must be NULL or hold the control points glMap2 names.
unsafe fn map2<T: Copy + Into<f64>>(
    target: GLenum,
    u: (f64, f64, GLint, GLint),
    v: (f64, f64, GLint, GLint),
    points: *const T,
) {
    // Read when issued, as glMap1 (`map1`).
    let packed = match map_target(target) {
        Some((true, t))
            if valid(u.3, u.2, t.components())
                && valid(v.3, v.2, t.components())
                && !points.is_null() =>
        {
            let (us, vs, vo) = (u.2 as usize, v.2 as usize, v.3 as usize);
            let offsets = (0..u.3 as usize).flat_map(|i| (0..vo).map(move |j| i * us + j * vs));
            // SAFETY: the caller's buffer holds the points at the strides.
            Some(unsafe { gather(points, offsets, t.components()) })
        }
        _ => None,
    };
    gl_cmd(move |os| {
        let Some(t) = decode_target(os, target, true) else {
            return;
        };
        let k = t.components();
        let (uf, vf) = ((u.0 as f32, u.1 as f32), (v.0 as f32, v.1 as f32));
        if !valid(u.3, u.2, k) || !valid(v.3, v.2, k) {
            // The Context names the error (GL_INVALID_VALUE).
            let _ = os.gl.map2(
                t,
                (uf.0, uf.1, u.2.max(0) as usize, u.3),
                (vf.0, vf.1, v.2.max(0) as usize, v.3),
                &[],
            );
            return;
        }
        let Some(packed) = &packed else {
            return fail(os, GlError::InvalidValue);
        };
        let vo = v.3 as usize;
        // Packed with v fastest: u stride vorder · k, v stride k.
        let _ = os
            .gl
            .map2(t, (uf.0, uf.1, vo * k, u.3), (vf.0, vf.1, k, v.3), packed);
    })
}

/// `glMap1f`: GL_INVALID_ENUM for a target that is not GL_MAP1_*,
/// GL_INVALID_VALUE for u1 = u2, an order outside [1, GL_MAX_EVAL_ORDER],
/// a stride below the target's values or NULL points.
///
/// # Safety
/// `points` must be NULL or hold `(order − 1) · stride + k` floats.
#[no_mangle]
pub unsafe extern "C" fn glMap1f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    stride: GLint,
    order: GLint,
    points: *const GLfloat,
) {
    // SAFETY: forwarded contract.
    unsafe { map1(target, u1 as f64, u2 as f64, stride, order, points) }
}

/// `glMap1d`: as glMap1f (the points are kept as floats).
///
/// # Safety
/// `points` must be NULL or hold `(order − 1) · stride + k` doubles.
#[no_mangle]
pub unsafe extern "C" fn glMap1d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    stride: GLint,
    order: GLint,
    points: *const GLdouble,
) {
    // SAFETY: forwarded contract.
    unsafe { map1(target, u1, u2, stride, order, points) }
}

/// `glMap2f`: errors as glMap1f, for each direction.
///
/// # Safety
/// `points` must be NULL or hold the uorder × vorder points at their
/// strides.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glMap2f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    ustride: GLint,
    uorder: GLint,
    v1: GLfloat,
    v2: GLfloat,
    vstride: GLint,
    vorder: GLint,
    points: *const GLfloat,
) {
    // SAFETY: forwarded contract.
    unsafe {
        map2(
            target,
            (u1 as f64, u2 as f64, ustride, uorder),
            (v1 as f64, v2 as f64, vstride, vorder),
            points,
        )
    }
}

/// `glMap2d`: as glMap2f.
///
/// # Safety
/// `points` must be NULL or hold the uorder × vorder points at their
/// strides.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glMap2d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    ustride: GLint,
    uorder: GLint,
    v1: GLdouble,
    v2: GLdouble,
    vstride: GLint,
    vorder: GLint,
    points: *const GLdouble,
) {
    // SAFETY: forwarded contract.
    unsafe {
        map2(
            target,
            (u1, u2, ustride, uorder),
            (v1, v2, vstride, vorder),
            points,
        )
    }
}

/// `glEvalCoord1f`.
#[no_mangle]
pub extern "C" fn glEvalCoord1f(u: GLfloat) {
    gl_cmd(move |os| os.gl.eval_coord1(u))
}

/// `glEvalCoord1d`.
#[no_mangle]
pub extern "C" fn glEvalCoord1d(u: GLdouble) {
    gl_cmd(move |os| os.gl.eval_coord1(u as f32))
}

/// `glEvalCoord2f`.
#[no_mangle]
pub extern "C" fn glEvalCoord2f(u: GLfloat, v: GLfloat) {
    gl_cmd(move |os| os.gl.eval_coord2(u, v))
}

/// `glEvalCoord2d`.
#[no_mangle]
pub extern "C" fn glEvalCoord2d(u: GLdouble, v: GLdouble) {
    gl_cmd(move |os| os.gl.eval_coord2(u as f32, v as f32))
}

/// `glEvalCoord1fv`: NULL is ignored.
///
/// # Safety
/// `u` must be NULL or point to one float.
#[no_mangle]
pub unsafe extern "C" fn glEvalCoord1fv(u: *const GLfloat) {
    // SAFETY: NULL or one value, per the contract.
    if let Some([u]) = unsafe { read_vec::<GLfloat, 1>(u) } {
        glEvalCoord1f(u)
    }
}

/// `glEvalCoord1dv`: NULL is ignored.
///
/// # Safety
/// `u` must be NULL or point to one double.
#[no_mangle]
pub unsafe extern "C" fn glEvalCoord1dv(u: *const GLdouble) {
    // SAFETY: NULL or one value, per the contract.
    if let Some([u]) = unsafe { read_vec::<GLdouble, 1>(u) } {
        glEvalCoord1d(u)
    }
}

/// `glEvalCoord2fv`: NULL is ignored.
///
/// # Safety
/// `u` must be NULL or point to two floats.
#[no_mangle]
pub unsafe extern "C" fn glEvalCoord2fv(u: *const GLfloat) {
    // SAFETY: NULL or two values, per the contract.
    if let Some([u, v]) = unsafe { read_vec::<GLfloat, 2>(u) } {
        glEvalCoord2f(u, v)
    }
}

/// `glEvalCoord2dv`: NULL is ignored.
///
/// # Safety
/// `u` must be NULL or point to two doubles.
#[no_mangle]
pub unsafe extern "C" fn glEvalCoord2dv(u: *const GLdouble) {
    // SAFETY: NULL or two values, per the contract.
    if let Some([u, v]) = unsafe { read_vec::<GLdouble, 2>(u) } {
        glEvalCoord2d(u, v)
    }
}

/// `glMapGrid1f`: GL_INVALID_VALUE for n ≤ 0.
#[no_mangle]
pub extern "C" fn glMapGrid1f(n: GLint, u1: GLfloat, u2: GLfloat) {
    gl_cmd(move |os| {
        let _ = os.gl.map_grid1(n, u1, u2);
    })
}

/// `glMapGrid1d`.
#[no_mangle]
pub extern "C" fn glMapGrid1d(n: GLint, u1: GLdouble, u2: GLdouble) {
    glMapGrid1f(n, u1 as f32, u2 as f32)
}

/// `glMapGrid2f`: GL_INVALID_VALUE for un ≤ 0 or vn ≤ 0.
#[no_mangle]
pub extern "C" fn glMapGrid2f(
    un: GLint,
    u1: GLfloat,
    u2: GLfloat,
    vn: GLint,
    v1: GLfloat,
    v2: GLfloat,
) {
    gl_cmd(move |os| {
        let _ = os.gl.map_grid2(un, u1, u2, vn, v1, v2);
    })
}

/// `glMapGrid2d`.
#[no_mangle]
pub extern "C" fn glMapGrid2d(
    un: GLint,
    u1: GLdouble,
    u2: GLdouble,
    vn: GLint,
    v1: GLdouble,
    v2: GLdouble,
) {
    glMapGrid2f(un, u1 as f32, u2 as f32, vn, v1 as f32, v2 as f32)
}

/// The mesh mode of glEvalMesh, GL_INVALID_ENUM for another value.
fn mesh_mode(os: &mut OsContext, mode: GLenum, fill_ok: bool) -> Option<MeshMode> {
    if refuse_in_begin(os) {
        return None;
    }
    match mode {
        GL_POINT => Some(MeshMode::Point),
        GL_LINE => Some(MeshMode::Line),
        GL_FILL if fill_ok => Some(MeshMode::Fill),
        _ => {
            fail(os, GlError::InvalidEnum);
            None
        }
    }
}

/// `glEvalMesh1`: GL_POINT or GL_LINE (else GL_INVALID_ENUM).
#[no_mangle]
pub extern "C" fn glEvalMesh1(mode: GLenum, i1: GLint, i2: GLint) {
    gl_cmd(move |os| {
        if let Some(m) = mesh_mode(os, mode, false) {
            if os.gl.eval_mesh1(m, i1, i2).is_ok() {
                os.dirty = true;
            }
        }
    })
}

/// `glEvalMesh2`: GL_POINT, GL_LINE or GL_FILL (else GL_INVALID_ENUM).
#[no_mangle]
pub extern "C" fn glEvalMesh2(mode: GLenum, i1: GLint, i2: GLint, j1: GLint, j2: GLint) {
    gl_cmd(move |os| {
        if let Some(m) = mesh_mode(os, mode, true) {
            if os.gl.eval_mesh2(m, i1, i2, j1, j2).is_ok() {
                os.dirty = true;
            }
        }
    })
}

/// `glEvalPoint1`.
#[no_mangle]
pub extern "C" fn glEvalPoint1(i: GLint) {
    gl_cmd(move |os| os.gl.eval_point1(i))
}

/// `glEvalPoint2`.
#[no_mangle]
pub extern "C" fn glEvalPoint2(i: GLint, j: GLint) {
    gl_cmd(move |os| os.gl.eval_point2(i, j))
}

/// glGetMap's values, or `None` after recording the error.
fn get_map(os: &mut OsContext, target: GLenum, query: GLenum) -> Option<Vec<f64>> {
    if refuse_in_begin(os) {
        return None;
    }
    let q = match query {
        GL_COEFF => MapQuery::Coeff,
        GL_ORDER => MapQuery::Order,
        GL_DOMAIN => MapQuery::Domain,
        _ => {
            fail(os, GlError::InvalidEnum);
            return None;
        }
    };
    let Some((two_d, t)) = map_target(target) else {
        fail(os, GlError::InvalidEnum);
        return None;
    };
    os.gl.get_map(two_d, t, q).ok()
}

/// Defines one glGetMap*v entry point.
macro_rules! get_map_fn {
    ($name:ident, $t:ty, $conv:expr) => {
        #[doc = concat!("`", stringify!($name), "`: a map's control points (GL_COEFF), orders (GL_ORDER) or domain (GL_DOMAIN); GL_INVALID_ENUM for another target or query; NULL `v` is ignored.")]
        ///
        /// # Safety
        /// `v` must be NULL or have room for the values asked for.
        #[no_mangle]
        pub unsafe extern "C" fn $name(target: GLenum, query: GLenum, v: *mut $t) {
            with_gl((), |os| {
                if let Some(values) = get_map(os, target, query) {
                    let conv: fn(f64) -> $t = $conv;
                    let out: Vec<$t> = values.into_iter().map(conv).collect();
                    // SAFETY: room for the values, per the contract.
                    unsafe { write_out(v, &out) };
                }
            })
        }
    };
}

get_map_fn!(glGetMapfv, GLfloat, |x| x as f32);
get_map_fn!(glGetMapdv, GLdouble, |x| x);
get_map_fn!(glGetMapiv, GLint, |x| Value::Float(x).to_int());

/// The evaluator state glGet reports, if `pname` names some.
pub(crate) fn query(os: &OsContext, pname: GLenum) -> Option<Vec<Value>> {
    let e = &os.gl.state().eval;
    let floats = |v: &[f32]| v.iter().map(|&x| Value::Float(x as f64)).collect();
    Some(match pname {
        GL_MAX_EVAL_ORDER => vec![Value::Int(MAX_EVAL_ORDER as i64)],
        GL_MAP1_GRID_SEGMENTS => vec![Value::Int(e.grid1.0 as i64)],
        GL_MAP1_GRID_DOMAIN => floats(&e.grid1.1),
        GL_MAP2_GRID_SEGMENTS => e.grid2.0.iter().map(|&n| Value::Int(n as i64)).collect(),
        GL_MAP2_GRID_DOMAIN => floats(&e.grid2.1),
        _ => return None,
    })
}

exports! {
    glMap1f,
    glMap1d,
    glMap2f,
    glMap2d,
    glEvalCoord1f,
    glEvalCoord1d,
    glEvalCoord2f,
    glEvalCoord2d,
    glEvalCoord1fv,
    glEvalCoord1dv,
    glEvalCoord2fv,
    glEvalCoord2dv,
    glMapGrid1f,
    glMapGrid1d,
    glMapGrid2f,
    glMapGrid2d,
    glEvalMesh1,
    glEvalMesh2,
    glEvalPoint1,
    glEvalPoint2,
    glGetMapfv,
    glGetMapdv,
    glGetMapiv,
}
