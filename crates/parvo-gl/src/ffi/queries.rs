//! The occlusion-query entry points (GL 1.5 §4.1.6, §6.1.12; their ARB
//! names from ARB_occlusion_query). The semantics are in
//! `context/queries.rs`.

use super::decode::GlEnum;
use super::{decode, fail, gl_cmd, refuse_in_begin, with_gl, write_out};
use crate::gl::*;
use crate::{GlError, QueryTarget};

impl GlEnum for QueryTarget {
    fn from_gl(v: GLenum) -> Option<QueryTarget> {
        (v == GL_SAMPLES_PASSED).then_some(QueryTarget::SamplesPassed)
    }

    fn to_gl(self) -> GLenum {
        GL_SAMPLES_PASSED
    }
}

/// The bits of the samples-passed counter GL_QUERY_COUNTER_BITS reports:
/// parvo counts in 64 bits (GL 1.5 asks for enough to count every pixel
/// of the largest viewport several times).
const COUNTER_BITS: GLint = 64;

/// `glGenQueries`: GL_INVALID_VALUE for a negative `n`.
///
/// # Safety
/// `ids` must be NULL or have room for `n` names.
#[no_mangle]
pub unsafe extern "C" fn glGenQueries(n: GLsizei, ids: *mut GLuint) {
    with_gl((), |os| {
        if let Ok(names) = os.gl.gen_queries(n) {
            // SAFETY: room for n names, per the contract.
            unsafe { write_out(ids, &names) };
        }
    })
}

/// `glDeleteQueries`: GL_INVALID_VALUE for a negative `n`; unknown names
/// and 0 are ignored.
///
/// # Safety
/// `ids` must be NULL or point to `n` names.
#[no_mangle]
pub unsafe extern "C" fn glDeleteQueries(n: GLsizei, ids: *const GLuint) {
    with_gl((), |os| {
        if refuse_in_begin(os) {
            return;
        }
        if n < 0 {
            return fail(os, GlError::InvalidValue);
        }
        if ids.is_null() || n == 0 {
            return;
        }
        // SAFETY: n readable names, per the contract.
        let names = unsafe { std::slice::from_raw_parts(ids, n as usize) }.to_vec();
        let _ = os.gl.delete_queries(&names);
    })
}

/// `glIsQuery`.
#[no_mangle]
pub extern "C" fn glIsQuery(id: GLuint) -> GLboolean {
    with_gl(0, |os| os.gl.is_query(id).unwrap_or(false) as GLboolean)
}

/// `glBeginQuery`: GL_INVALID_ENUM for a target other than
/// GL_SAMPLES_PASSED, GL_INVALID_OPERATION for name 0 or while a query is
/// active.
#[no_mangle]
pub extern "C" fn glBeginQuery(target: GLenum, id: GLuint) {
    gl_cmd(move |os| {
        if let Some(t) = decode(os, target) {
            let _ = os.gl.begin_query(t, id);
        }
    })
}

/// `glEndQuery`: GL_INVALID_OPERATION when no query is active.
#[no_mangle]
pub extern "C" fn glEndQuery(target: GLenum) {
    gl_cmd(move |os| {
        if let Some(t) = decode(os, target) {
            let _ = os.gl.end_query(t);
        }
    })
}

/// `glGetQueryiv`: GL_CURRENT_QUERY or GL_QUERY_COUNTER_BITS of the target.
///
/// # Safety
/// `params` must be NULL or have room for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetQueryiv(target: GLenum, pname: GLenum, params: *mut GLint) {
    with_gl((), |os| {
        let Some(QueryTarget::SamplesPassed) = decode(os, target) else {
            return;
        };
        let value = match pname {
            GL_CURRENT_QUERY => os.gl.state().queries.current() as GLint,
            GL_QUERY_COUNTER_BITS => COUNTER_BITS,
            _ => return fail(os, GlError::InvalidEnum),
        };
        // SAFETY: room for one value, per the contract.
        unsafe { write_out(params, &[value]) };
    })
}

/// GL_QUERY_RESULT or GL_QUERY_RESULT_AVAILABLE of query object `id`, or
/// `None` after recording the error (GL_INVALID_ENUM for another `pname`,
/// GL_INVALID_OPERATION for a name that is no query object or the active
/// one).
fn object_value(os: &mut super::binding::OsContext, id: GLuint, pname: GLenum) -> Option<u64> {
    if refuse_in_begin(os) {
        return None;
    }
    if !matches!(pname, GL_QUERY_RESULT | GL_QUERY_RESULT_AVAILABLE) {
        fail(os, GlError::InvalidEnum);
        return None;
    }
    let result = os.gl.query_result(id).ok()?;
    // Drawing is synchronous: a result is always available.
    Some(if pname == GL_QUERY_RESULT { result } else { 1 })
}

/// `glGetQueryObjectiv`: the result saturates at the largest GLint.
///
/// # Safety
/// `params` must be NULL or have room for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectiv(id: GLuint, pname: GLenum, params: *mut GLint) {
    with_gl((), |os| {
        if let Some(v) = object_value(os, id, pname) {
            // SAFETY: room for one value, per the contract.
            unsafe { write_out(params, &[v.min(GLint::MAX as u64) as GLint]) };
        }
    })
}

/// `glGetQueryObjectuiv`: the result saturates at the largest GLuint.
///
/// # Safety
/// `params` must be NULL or have room for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectuiv(id: GLuint, pname: GLenum, params: *mut GLuint) {
    with_gl((), |os| {
        if let Some(v) = object_value(os, id, pname) {
            // SAFETY: room for one value, per the contract.
            unsafe { write_out(params, &[v.min(GLuint::MAX as u64) as GLuint]) };
        }
    })
}

exports! {
    glGenQueries,
    glDeleteQueries,
    glIsQuery,
    glBeginQuery,
    glEndQuery,
    glGetQueryiv,
    glGetQueryObjectiv,
    glGetQueryObjectuiv;
    unsafe alias glGenQueriesARB => glGenQueries(n: GLsizei, ids: *mut GLuint);
    unsafe alias glDeleteQueriesARB => glDeleteQueries(n: GLsizei, ids: *const GLuint);
    alias glIsQueryARB => glIsQuery(id: GLuint) -> GLboolean;
    alias glBeginQueryARB => glBeginQuery(target: GLenum, id: GLuint);
    alias glEndQueryARB => glEndQuery(target: GLenum);
    unsafe alias glGetQueryivARB => glGetQueryiv(target: GLenum, pname: GLenum, params: *mut GLint);
    unsafe alias glGetQueryObjectivARB => glGetQueryObjectiv(id: GLuint, pname: GLenum, params: *mut GLint);
    unsafe alias glGetQueryObjectuivARB => glGetQueryObjectuiv(id: GLuint, pname: GLenum, params: *mut GLuint);
}
