//! Selection and feedback (GL 1.5 §5.2, §5.3): glRenderMode,
//! glSelectBuffer, glInitNames, glPushName, glPopName, glLoadName,
//! glFeedbackBuffer and glPassThrough.
//!
//! The Context keeps its own buffers of the sizes given; glRenderMode
//! copies what the mode it leaves wrote into the caller's buffer (GL's
//! contents are only defined once glRenderMode has returned).

use super::binding::OsContext;
use super::query::Value;
use super::{fail, gl_cmd, refuse_in_begin, with_gl};
use crate::gl::*;
use crate::{FeedbackType, GlError, RenderMode, MAX_NAME_STACK_DEPTH};

/// The caller's selection and feedback buffers (addresses and sizes), kept
/// with the context between glSelectBuffer / glFeedbackBuffer and
/// glRenderMode.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub(crate) struct ClientBuffers {
    select: (usize, usize),
    feedback: (usize, usize),
}

fn render_mode_of(v: GLenum) -> Option<RenderMode> {
    Some(match v {
        GL_RENDER => RenderMode::Render,
        GL_SELECT => RenderMode::Select,
        GL_FEEDBACK => RenderMode::Feedback,
        _ => return None,
    })
}

fn render_mode_gl(m: RenderMode) -> GLenum {
    match m {
        RenderMode::Render => GL_RENDER,
        RenderMode::Select => GL_SELECT,
        RenderMode::Feedback => GL_FEEDBACK,
    }
}

fn feedback_type_of(v: GLenum) -> Option<FeedbackType> {
    Some(match v {
        GL_2D => FeedbackType::D2,
        GL_3D => FeedbackType::D3,
        GL_3D_COLOR => FeedbackType::D3Color,
        GL_3D_COLOR_TEXTURE => FeedbackType::D3ColorTexture,
        GL_4D_COLOR_TEXTURE => FeedbackType::D4ColorTexture,
        _ => return None,
    })
}

fn feedback_type_gl(t: FeedbackType) -> GLenum {
    match t {
        FeedbackType::D2 => GL_2D,
        FeedbackType::D3 => GL_3D,
        FeedbackType::D3Color => GL_3D_COLOR,
        FeedbackType::D3ColorTexture => GL_3D_COLOR_TEXTURE,
        FeedbackType::D4ColorTexture => GL_4D_COLOR_TEXTURE,
    }
}

/// Copies `values` to the caller's buffer `(address, size)`.
///
/// # Safety
/// The address must be NULL or have room for `size` values of `T`.
unsafe fn copy_out<T: Copy>((address, size): (usize, usize), values: &[T]) {
    let p = address as *mut T;
    if p.is_null() {
        return;
    }
    for (k, &v) in values.iter().take(size).enumerate() {
        // SAFETY: k < size, within the caller's buffer, per the contract.
        unsafe { p.add(k).write_unaligned(v) };
    }
}

/// `glRenderMode`: the number of hit records or feedback values the mode
/// left wrote (−1 on overflow; 0 leaving GL_RENDER), copied into the
/// caller's buffer. GL_INVALID_ENUM for an unknown mode,
/// GL_INVALID_OPERATION inside glBegin or entering a mode whose buffer was
/// never given (then 0).
#[no_mangle]
pub extern "C" fn glRenderMode(mode: GLenum) -> GLint {
    with_gl(0, |os| {
        if refuse_in_begin(os) {
            return 0;
        }
        let Some(m) = render_mode_of(mode) else {
            fail(os, GlError::InvalidEnum);
            return 0;
        };
        let left = os.gl.select_state().mode;
        let Ok(r) = os.gl.render_mode(m) else {
            return 0;
        };
        let buffers = os.select_buffers;
        match left {
            // SAFETY: the buffer glSelectBuffer gave, of its size.
            RenderMode::Select => unsafe { copy_out(buffers.select, os.gl.selection_buffer()) },
            // SAFETY: the buffer glFeedbackBuffer gave, of its size.
            RenderMode::Feedback => unsafe { copy_out(buffers.feedback, os.gl.feedback_data()) },
            RenderMode::Render => {}
        }
        r
    })
}

/// `glSelectBuffer`: GL_INVALID_VALUE for a negative size (or a NULL
/// buffer of non-zero size), GL_INVALID_OPERATION in GL_SELECT mode.
///
/// # Safety
/// `buffer` must stay valid, with room for `size` values, until
/// glRenderMode leaves GL_SELECT.
#[no_mangle]
pub unsafe extern "C" fn glSelectBuffer(size: GLsizei, buffer: *mut GLuint) {
    with_gl((), |os| {
        if buffer.is_null() && size > 0 {
            if !refuse_in_begin(os) {
                fail(os, GlError::InvalidValue);
            }
            return;
        }
        if os.gl.select_buffer(size).is_ok() {
            os.select_buffers.select = (buffer as usize, size as usize);
        }
    })
}

/// `glFeedbackBuffer`: GL_INVALID_ENUM for an unknown type,
/// GL_INVALID_VALUE for a negative size (or a NULL buffer of non-zero
/// size), GL_INVALID_OPERATION in GL_FEEDBACK mode.
///
/// # Safety
/// `buffer` must stay valid, with room for `size` values, until
/// glRenderMode leaves GL_FEEDBACK.
#[no_mangle]
pub unsafe extern "C" fn glFeedbackBuffer(size: GLsizei, ty: GLenum, buffer: *mut GLfloat) {
    with_gl((), |os| {
        if refuse_in_begin(os) {
            return;
        }
        let Some(t) = feedback_type_of(ty) else {
            return fail(os, GlError::InvalidEnum);
        };
        if buffer.is_null() && size > 0 {
            return fail(os, GlError::InvalidValue);
        }
        if os.gl.feedback_buffer(size, t).is_ok() {
            os.select_buffers.feedback = (buffer as usize, size as usize);
        }
    })
}

/// `glInitNames`: empties the name stack (GL_SELECT mode only).
#[no_mangle]
pub extern "C" fn glInitNames() {
    gl_cmd(move |os| {
        let _ = os.gl.init_names();
    })
}

/// `glPushName`: GL_STACK_OVERFLOW on a full stack (GL_SELECT mode only).
#[no_mangle]
pub extern "C" fn glPushName(name: GLuint) {
    gl_cmd(move |os| {
        let _ = os.gl.push_name(name);
    })
}

/// `glPopName`: GL_STACK_UNDERFLOW on an empty stack (GL_SELECT mode only).
#[no_mangle]
pub extern "C" fn glPopName() {
    gl_cmd(move |os| {
        let _ = os.gl.pop_name();
    })
}

/// `glLoadName`: GL_INVALID_OPERATION on an empty stack (GL_SELECT mode
/// only).
#[no_mangle]
pub extern "C" fn glLoadName(name: GLuint) {
    gl_cmd(move |os| {
        let _ = os.gl.load_name(name);
    })
}

/// `glPassThrough`: a GL_PASS_THROUGH_TOKEN and `token` in GL_FEEDBACK
/// mode.
#[no_mangle]
pub extern "C" fn glPassThrough(token: GLfloat) {
    gl_cmd(move |os| {
        let _ = os.gl.pass_through(token);
    })
}

/// The selection and feedback state glGet reports, if `pname` names some.
pub(crate) fn query(os: &OsContext, pname: GLenum) -> Option<Vec<Value>> {
    let s = os.gl.select_state();
    let int = |v: i64| vec![Value::Int(v)];
    Some(match pname {
        GL_RENDER_MODE => int(render_mode_gl(s.mode) as i64),
        GL_NAME_STACK_DEPTH => int(s.name_stack_depth() as i64),
        GL_MAX_NAME_STACK_DEPTH => int(MAX_NAME_STACK_DEPTH as i64),
        GL_SELECTION_BUFFER_SIZE => int(s.selection_buffer_size() as i64),
        GL_FEEDBACK_BUFFER_SIZE => int(s.feedback_buffer().0 as i64),
        GL_FEEDBACK_BUFFER_TYPE => int(feedback_type_gl(s.feedback_buffer().1) as i64),
        _ => return None,
    })
}

exports! {
    glRenderMode,
    glSelectBuffer,
    glFeedbackBuffer,
    glInitNames,
    glPushName,
    glPopName,
    glLoadName,
    glPassThrough,
}
