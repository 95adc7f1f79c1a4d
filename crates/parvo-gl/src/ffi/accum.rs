//! The accumulation buffer's entry points (GL 1.5 §4.2.3, §4.2.4):
//! glAccum, glClearAccum, and the glGet values GL_ACCUM_*_BITS and
//! GL_ACCUM_CLEAR_VALUE.

use super::binding::OsContext;
use super::query::Value;
use super::{fail, gl_cmd, refuse_in_begin};
use crate::gl::*;
use crate::GlError;
use parvo::accum::AccumOp;

/// `glAccum`: GL_INVALID_ENUM for an unknown operation,
/// GL_INVALID_OPERATION without an accumulation buffer.
#[no_mangle]
pub extern "C" fn glAccum(op: GLenum, value: GLfloat) {
    gl_cmd(move |os| {
        if refuse_in_begin(os) {
            return;
        }
        let op = match op {
            GL_ACCUM => AccumOp::Accum(value),
            GL_LOAD => AccumOp::Load(value),
            GL_RETURN => AccumOp::Return(value),
            GL_MULT => AccumOp::Mult(value),
            GL_ADD => AccumOp::Add(value),
            _ => return fail(os, GlError::InvalidEnum),
        };
        if os.gl.accum(op).is_ok() && matches!(op, AccumOp::Return(_)) {
            os.dirty = true;
        }
    })
}

/// `glClearAccum` (each component clamped to [−1, 1]).
#[no_mangle]
pub extern "C" fn glClearAccum(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) {
    gl_cmd(move |os| {
        let _ = os.gl.clear_accum(red, green, blue, alpha);
    })
}

/// The glGet values of the accumulation buffer's state, `None` for
/// another `pname`.
pub(crate) fn query(os: &OsContext, pname: GLenum) -> Option<Vec<Value>> {
    match pname {
        GL_ACCUM_RED_BITS | GL_ACCUM_GREEN_BITS | GL_ACCUM_BLUE_BITS | GL_ACCUM_ALPHA_BITS => {
            Some(vec![Value::Int(os.gl.accum_bits() as i64)])
        }
        GL_ACCUM_CLEAR_VALUE => Some(
            os.gl
                .state()
                .clear_accum
                .iter()
                .map(|&c| Value::Norm(c as f64))
                .collect(),
        ),
        _ => None,
    }
}

exports! {
    glAccum,
    glClearAccum,
}
