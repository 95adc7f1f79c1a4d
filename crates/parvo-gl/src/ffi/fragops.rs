//! The per-fragment operations' entry points beyond glBlendFunc (GL 1.5
//! §4.1.7, §4.1.10): glBlendFuncSeparate, glBlendEquation, glBlendColor
//! (GL 1.4, and their EXT names: EXT_blend_func_separate,
//! EXT_blend_minmax / EXT_blend_subtract, EXT_blend_color), glLogicOp; and
//! their glGet state.

use super::query::Value;
use super::{decode, with_gl, GlEnum};
use crate::gl::*;
use crate::GlState;

/// `glBlendFuncSeparate`: GL_INVALID_ENUM for an unknown factor, or
/// GL_SRC_ALPHA_SATURATE as a destination factor.
#[no_mangle]
pub extern "C" fn glBlendFuncSeparate(
    src_rgb: GLenum,
    dst_rgb: GLenum,
    src_alpha: GLenum,
    dst_alpha: GLenum,
) {
    with_gl((), |os| {
        let Some(sr) = decode(os, src_rgb) else {
            return;
        };
        let Some(dr) = decode(os, dst_rgb) else {
            return;
        };
        let Some(sa) = decode(os, src_alpha) else {
            return;
        };
        let Some(da) = decode(os, dst_alpha) else {
            return;
        };
        let _ = os.gl.blend_func_separate(sr, dr, sa, da);
    })
}

/// `glBlendFuncSeparateEXT`: [`glBlendFuncSeparate`].
#[no_mangle]
pub extern "C" fn glBlendFuncSeparateEXT(sr: GLenum, dr: GLenum, sa: GLenum, da: GLenum) {
    glBlendFuncSeparate(sr, dr, sa, da)
}

/// `glBlendEquation`: GL_INVALID_ENUM for an unknown equation.
#[no_mangle]
pub extern "C" fn glBlendEquation(mode: GLenum) {
    with_gl((), |os| {
        if let Some(e) = decode(os, mode) {
            let _ = os.gl.blend_equation(e);
        }
    })
}

/// `glBlendEquationEXT`: [`glBlendEquation`].
#[no_mangle]
pub extern "C" fn glBlendEquationEXT(mode: GLenum) {
    glBlendEquation(mode)
}

/// `glBlendColor` (components clamped to [0, 1]).
#[no_mangle]
pub extern "C" fn glBlendColor(r: GLclampf, g: GLclampf, b: GLclampf, a: GLclampf) {
    with_gl((), |os| {
        let _ = os.gl.blend_color(r, g, b, a);
    })
}

/// `glBlendColorEXT`: [`glBlendColor`].
#[no_mangle]
pub extern "C" fn glBlendColorEXT(r: GLclampf, g: GLclampf, b: GLclampf, a: GLclampf) {
    glBlendColor(r, g, b, a)
}

/// `glLogicOp`: GL_INVALID_ENUM for an unknown operation.
#[no_mangle]
pub extern "C" fn glLogicOp(opcode: GLenum) {
    with_gl((), |os| {
        if let Some(op) = decode(os, opcode) {
            let _ = os.gl.logic_op(op);
        }
    })
}

/// The glGet values of the state above, `None` for another `pname`.
pub(crate) fn query(s: &GlState, pname: GLenum) -> Option<Vec<Value>> {
    let enum_ = |v: GLenum| vec![Value::Int(v as i64)];
    let b = &s.blend;
    Some(match pname {
        GL_BLEND_SRC_RGB => enum_(b.src.to_gl()),
        GL_BLEND_DST_RGB => enum_(b.dst.to_gl()),
        GL_BLEND_SRC_ALPHA => enum_(b.src_alpha.to_gl()),
        GL_BLEND_DST_ALPHA => enum_(b.dst_alpha.to_gl()),
        GL_BLEND_EQUATION => enum_(b.equation.to_gl()),
        GL_BLEND_COLOR => b.color.iter().map(|&c| Value::Norm(c as f64)).collect(),
        GL_LOGIC_OP_MODE => enum_(s.fragops.logic_op.to_gl()),
        _ => return None,
    })
}
