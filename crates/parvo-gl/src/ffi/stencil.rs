//! The stencil buffer's entry points (GL 1.5 §4.1.4, §4.2.2, §4.2.3):
//! glStencilFunc, glStencilOp (with EXT_stencil_wrap's GL_INCR_WRAP and
//! GL_DECR_WRAP), glStencilMask, glClearStencil, and the glGet values of
//! their state (table 6.17) and GL_STENCIL_BITS.

use super::binding::OsContext;
use super::decode::GlEnum;
use super::query::Value;
use super::{decode, gl_cmd};
use crate::gl::*;
use parvo::pipeline::{CompareFunc, StencilOp};

/// `glStencilFunc`: GL_INVALID_ENUM for an unknown comparison.
#[no_mangle]
pub extern "C" fn glStencilFunc(func: GLenum, reference: GLint, mask: GLuint) {
    gl_cmd(move |os| {
        if let Some(f) = decode::<CompareFunc>(os, func) {
            let _ = os.gl.stencil_func(f, reference, mask);
        }
    })
}

/// `glStencilOp`: GL_INVALID_ENUM for an unknown operation.
#[no_mangle]
pub extern "C" fn glStencilOp(fail: GLenum, zfail: GLenum, zpass: GLenum) {
    gl_cmd(move |os| {
        let Some(f) = decode::<StencilOp>(os, fail) else {
            return;
        };
        let Some(zf) = decode::<StencilOp>(os, zfail) else {
            return;
        };
        let Some(zp) = decode::<StencilOp>(os, zpass) else {
            return;
        };
        let _ = os.gl.stencil_op(f, zf, zp);
    })
}

/// `glStencilMask`: the bits draws and glClear may write.
#[no_mangle]
pub extern "C" fn glStencilMask(mask: GLuint) {
    gl_cmd(move |os| {
        let _ = os.gl.stencil_mask(mask);
    })
}

/// `glClearStencil`.
#[no_mangle]
pub extern "C" fn glClearStencil(s: GLint) {
    gl_cmd(move |os| {
        let _ = os.gl.clear_stencil(s);
    })
}

/// The glGet values of the stencil state, `None` for another `pname`.
/// Masks read back clamped to the largest GLint, as Mesa's do.
pub(crate) fn query(os: &OsContext, pname: GLenum) -> Option<Vec<Value>> {
    let s = &os.gl.state().stencil;
    let int = |v: i64| Some(vec![Value::Int(v)]);
    match pname {
        GL_STENCIL_BITS => int(os.gl.stencil_bits() as i64),
        GL_STENCIL_FUNC => int(s.func.to_gl() as i64),
        // GL 1.5 §4.1.4 clamps the reference to the buffer's range.
        GL_STENCIL_REF => {
            let max = (1i64 << os.gl.stencil_bits()) - 1;
            int((s.reference as i64).clamp(0, max))
        }
        GL_STENCIL_VALUE_MASK => int(s.value_mask as i64),
        GL_STENCIL_WRITEMASK => int(s.write_mask as i64),
        GL_STENCIL_FAIL => int(s.fail.to_gl() as i64),
        GL_STENCIL_PASS_DEPTH_FAIL => int(s.zfail.to_gl() as i64),
        GL_STENCIL_PASS_DEPTH_PASS => int(s.zpass.to_gl() as i64),
        GL_STENCIL_CLEAR_VALUE => int(s.clear as i64),
        _ => None,
    }
}

exports! {
    glStencilFunc,
    glStencilOp,
    glStencilMask,
    glClearStencil,
}
