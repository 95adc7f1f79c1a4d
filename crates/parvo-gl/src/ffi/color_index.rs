//! The colour-index commands in an RGBA context (GL 1.5 §2.7, §2.8,
//! §4.2.2, §4.2.3): glIndex*, glIndexMask, glClearIndex, glIndexPointer.
//! They keep their state and change no pixel (`context/color_index.rs`).

use super::binding::OsContext;
use super::query::Value;
use super::{fail, gl_cmd, read_vec, refuse_in_begin, with_gl};
use crate::gl::*;
use crate::{GlError, GlState};

/// The colour-index array's state (glIndexPointer): kept for glGet and
/// glIsEnabled; an RGBA context draws nothing from it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct IndexArray {
    /// GL_INDEX_ARRAY.
    pub enabled: bool,
    /// GL_INDEX_ARRAY_TYPE (initially GL_FLOAT).
    pub type_: GLenum,
    /// GL_INDEX_ARRAY_STRIDE.
    pub stride: GLsizei,
    /// GL_INDEX_ARRAY_POINTER, as an address.
    pub pointer: usize,
}

impl Default for IndexArray {
    fn default() -> IndexArray {
        IndexArray {
            enabled: false,
            type_: GL_FLOAT,
            stride: 0,
            pointer: 0,
        }
    }
}

/// Sets the current index (allowed between glBegin and glEnd).
fn index(value: f32) {
    gl_cmd(move |os| os.gl.index(value))
}

/// `glIndexf`.
#[no_mangle]
pub extern "C" fn glIndexf(c: GLfloat) {
    index(c)
}

/// `glIndexd`.
#[no_mangle]
pub extern "C" fn glIndexd(c: GLdouble) {
    index(c as f32)
}

/// `glIndexi`.
#[no_mangle]
pub extern "C" fn glIndexi(c: GLint) {
    index(c as f32)
}

/// `glIndexs`.
#[no_mangle]
pub extern "C" fn glIndexs(c: GLshort) {
    index(c as f32)
}

/// `glIndexub` (GL 1.1).
#[no_mangle]
pub extern "C" fn glIndexub(c: GLubyte) {
    index(c as f32)
}

/// `glIndexfv`: NULL is ignored.
///
/// # Safety
/// `c` must be NULL or point to one float.
#[no_mangle]
pub unsafe extern "C" fn glIndexfv(c: *const GLfloat) {
    // SAFETY: NULL or one value, per the contract.
    if let Some([c]) = unsafe { read_vec::<GLfloat, 1>(c) } {
        index(c)
    }
}

/// `glIndexdv`: NULL is ignored.
///
/// # Safety
/// `c` must be NULL or point to one double.
#[no_mangle]
pub unsafe extern "C" fn glIndexdv(c: *const GLdouble) {
    // SAFETY: NULL or one value, per the contract.
    if let Some([c]) = unsafe { read_vec::<GLdouble, 1>(c) } {
        index(c as f32)
    }
}

/// `glIndexiv`: NULL is ignored.
///
/// # Safety
/// `c` must be NULL or point to one int.
#[no_mangle]
pub unsafe extern "C" fn glIndexiv(c: *const GLint) {
    // SAFETY: NULL or one value, per the contract.
    if let Some([c]) = unsafe { read_vec::<GLint, 1>(c) } {
        index(c as f32)
    }
}

/// `glIndexsv`: NULL is ignored.
///
/// # Safety
/// `c` must be NULL or point to one short.
#[no_mangle]
pub unsafe extern "C" fn glIndexsv(c: *const GLshort) {
    // SAFETY: NULL or one value, per the contract.
    if let Some([c]) = unsafe { read_vec::<GLshort, 1>(c) } {
        index(c as f32)
    }
}

/// `glIndexubv`: NULL is ignored.
///
/// # Safety
/// `c` must be NULL or point to one unsigned byte.
#[no_mangle]
pub unsafe extern "C" fn glIndexubv(c: *const GLubyte) {
    // SAFETY: NULL or one value, per the contract.
    if let Some([c]) = unsafe { read_vec::<GLubyte, 1>(c) } {
        index(c as f32)
    }
}

/// `glIndexMask`.
#[no_mangle]
pub extern "C" fn glIndexMask(mask: GLuint) {
    gl_cmd(move |os| {
        let _ = os.gl.index_mask(mask);
    })
}

/// `glClearIndex`.
#[no_mangle]
pub extern "C" fn glClearIndex(c: GLfloat) {
    gl_cmd(move |os| {
        let _ = os.gl.clear_index(c);
    })
}

/// `glIndexPointer`: GL_INVALID_ENUM for a type other than
/// GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE;
/// GL_INVALID_VALUE for a negative stride. The pointer is only kept.
#[no_mangle]
pub extern "C" fn glIndexPointer(type_: GLenum, stride: GLsizei, pointer: *const std::ffi::c_void) {
    with_gl((), |os| {
        if refuse_in_begin(os) {
            return;
        }
        if !matches!(
            type_,
            GL_UNSIGNED_BYTE | GL_SHORT | GL_INT | GL_FLOAT | GL_DOUBLE
        ) {
            return fail(os, GlError::InvalidEnum);
        }
        if stride < 0 {
            return fail(os, GlError::InvalidValue);
        }
        let enabled = os.index_array.enabled;
        os.index_array = IndexArray {
            enabled,
            type_,
            stride,
            pointer: pointer as usize,
        };
    })
}

/// The glGet values of the colour-index state, or `None` if `pname` is not
/// one of them.
pub(crate) fn query(os: &OsContext, s: &GlState, pname: GLenum) -> Option<Vec<Value>> {
    let ci = &s.color_index;
    Some(match pname {
        GL_CURRENT_INDEX => vec![Value::Float(ci.current as f64)],
        GL_INDEX_CLEAR_VALUE => vec![Value::Float(ci.clear as f64)],
        // The mask's bits as glGetIntegerv's GLint (all ones is −1, as in Mesa).
        GL_INDEX_WRITEMASK => vec![Value::Int(ci.write_mask as i32 as i64)],
        GL_INDEX_MODE => vec![Value::Bool(false)],
        GL_INDEX_BITS => vec![Value::Int(0)],
        GL_INDEX_ARRAY_TYPE => vec![Value::Int(os.index_array.type_ as i64)],
        GL_INDEX_ARRAY_STRIDE => vec![Value::Int(os.index_array.stride as i64)],
        _ => return None,
    })
}

exports! {
    glIndexf,
    glIndexd,
    glIndexi,
    glIndexs,
    glIndexub,
    glIndexfv,
    glIndexdv,
    glIndexiv,
    glIndexsv,
    glIndexubv,
    glIndexMask,
    glClearIndex,
    glIndexPointer,
}
