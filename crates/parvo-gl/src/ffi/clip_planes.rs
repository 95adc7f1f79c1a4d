//! User clip planes' entry points (GL 1.5 §2.11): glClipPlane,
//! glGetClipPlane, and GL_MAX_CLIP_PLANES. GL_CLIP_PLANE0..5 are
//! capabilities (`ffi/state.rs`).

use super::query::Value;
use super::{fail, gl_cmd, read_vec, refuse_in_begin, with_gl, write_out};
use crate::gl::*;
use crate::GlError;
use parvo::raster::MAX_CLIP_PLANES;

/// The index of GL_CLIP_PLANE0 + i, if i < 6.
pub(crate) fn plane_index(plane: GLenum) -> Option<usize> {
    let i = plane.checked_sub(GL_CLIP_PLANE0)? as usize;
    (i < MAX_CLIP_PLANES).then_some(i)
}

/// `glClipPlane`: the plane (a, b, c, d) in object coordinates, stored in
/// eye space; GL_INVALID_ENUM for a plane other than GL_CLIP_PLANE0..5.
/// NULL is ignored.
///
/// # Safety
/// `equation` must be NULL or point to four doubles.
#[no_mangle]
pub unsafe extern "C" fn glClipPlane(plane: GLenum, equation: *const GLdouble) {
    // SAFETY: NULL or four doubles, per the contract; read when the command
    // is issued (it may be compiled into a display list).
    let equation = unsafe { read_vec::<GLdouble, 4>(equation) };
    gl_cmd(move |os| {
        if refuse_in_begin(os) {
            return;
        }
        let Some(i) = plane_index(plane) else {
            return fail(os, GlError::InvalidEnum);
        };
        if let Some(eq) = equation {
            let _ = os.gl.clip_plane(i, eq);
        }
    })
}

/// `glGetClipPlane`: the eye-space plane; GL_INVALID_ENUM for a plane
/// other than GL_CLIP_PLANE0..5. NULL is ignored.
///
/// # Safety
/// `equation` must be NULL or have room for four doubles.
#[no_mangle]
pub unsafe extern "C" fn glGetClipPlane(plane: GLenum, equation: *mut GLdouble) {
    with_gl((), |os| {
        if refuse_in_begin(os) {
            return;
        }
        let Some(i) = plane_index(plane) else {
            return fail(os, GlError::InvalidEnum);
        };
        if let Ok(p) = os.gl.get_clip_plane(i) {
            // SAFETY: NULL or room for four doubles, per the contract.
            unsafe { write_out(equation, &p) };
        }
    })
}

/// The glGet values of the clip planes' state, `None` for another `pname`.
pub(crate) fn query(pname: GLenum) -> Option<Vec<Value>> {
    match pname {
        GL_MAX_CLIP_PLANES => Some(vec![Value::Int(MAX_CLIP_PLANES as i64)]),
        _ => None,
    }
}

exports! {
    glClipPlane,
    glGetClipPlane,
}
