//! glDrawBuffer and glReadBuffer (GL 1.5 §4.2.1, §4.3.2; the semantics are
//! in `context/color_buffers.rs`) and their glGet state.

use super::decode::GlEnum;
use super::query::Value;
use super::{decode, gl_cmd};
use crate::gl::*;
use crate::{ColorBuffer, GlState};

impl GlEnum for ColorBuffer {
    fn from_gl(v: GLenum) -> Option<ColorBuffer> {
        Some(match v {
            GL_NONE => ColorBuffer::None,
            GL_FRONT_LEFT => ColorBuffer::FrontLeft,
            GL_FRONT_RIGHT => ColorBuffer::FrontRight,
            GL_BACK_LEFT => ColorBuffer::BackLeft,
            GL_BACK_RIGHT => ColorBuffer::BackRight,
            GL_FRONT => ColorBuffer::Front,
            GL_BACK => ColorBuffer::Back,
            GL_LEFT => ColorBuffer::Left,
            GL_RIGHT => ColorBuffer::Right,
            GL_FRONT_AND_BACK => ColorBuffer::FrontAndBack,
            GL_AUX0..=GL_AUX3 => ColorBuffer::Aux(v - GL_AUX0),
            _ => return None,
        })
    }

    fn to_gl(self) -> GLenum {
        match self {
            ColorBuffer::None => GL_NONE,
            ColorBuffer::FrontLeft => GL_FRONT_LEFT,
            ColorBuffer::FrontRight => GL_FRONT_RIGHT,
            ColorBuffer::BackLeft => GL_BACK_LEFT,
            ColorBuffer::BackRight => GL_BACK_RIGHT,
            ColorBuffer::Front => GL_FRONT,
            ColorBuffer::Back => GL_BACK,
            ColorBuffer::Left => GL_LEFT,
            ColorBuffer::Right => GL_RIGHT,
            ColorBuffer::FrontAndBack => GL_FRONT_AND_BACK,
            ColorBuffer::Aux(i) => GL_AUX0 + i,
        }
    }
}

/// `glDrawBuffer`: GL_INVALID_ENUM for a name that is no colour buffer,
/// GL_INVALID_OPERATION for one the context does not have.
#[no_mangle]
pub extern "C" fn glDrawBuffer(mode: GLenum) {
    gl_cmd(move |os| {
        if let Some(buffer) = decode(os, mode) {
            let _ = os.gl.draw_buffer(buffer);
        }
    })
}

/// `glReadBuffer`: as [`glDrawBuffer`], and GL_INVALID_ENUM for GL_NONE
/// and GL_FRONT_AND_BACK.
#[no_mangle]
pub extern "C" fn glReadBuffer(mode: GLenum) {
    gl_cmd(move |os| {
        if let Some(buffer) = decode(os, mode) {
            let _ = os.gl.read_buffer(buffer);
        }
    })
}

/// The glGet values of the colour-buffer state, or `None` if `pname` is
/// not one of them.
pub(crate) fn query(s: &GlState, pname: GLenum) -> Option<Vec<Value>> {
    Some(match pname {
        GL_DRAW_BUFFER => vec![Value::Int(s.color_buffers.draw.to_gl() as i64)],
        GL_READ_BUFFER => vec![Value::Int(s.color_buffers.read.to_gl() as i64)],
        GL_AUX_BUFFERS => vec![Value::Int(0)],
        GL_STEREO => vec![Value::Bool(false)],
        _ => return None,
    })
}

exports! {
    glDrawBuffer,
    glReadBuffer,
}
