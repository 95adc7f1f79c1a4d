//! Display lists through the C ABI (GL 1.5 §5.4): glNewList, glEndList,
//! glCallList, glCallLists, glListBase, glGenLists, glDeleteLists,
//! glIsList.
//!
//! Commands are closures over the OSMesa context ([`crate::lists`]); an
//! entry point that display lists compile runs its body through
//! `gl_cmd` instead of `with_gl`. glCallList and glCallLists are
//! compiled as calls: the lists they name are looked up when executed.

use super::binding::OsContext;
use super::query::Value;
use super::{fail, gl_cmd, refuse_in_begin, with_gl};
use crate::gl::*;
use crate::lists::{self, ListMode, ListNameType};
use crate::GlError;
use std::ffi::c_void;

/// The mode of glNewList's `mode` argument.
fn list_mode(mode: GLenum) -> Option<ListMode> {
    match mode {
        GL_COMPILE => Some(ListMode::Compile),
        GL_COMPILE_AND_EXECUTE => Some(ListMode::CompileAndExecute),
        _ => None,
    }
}

/// The glCallLists type of `ty`.
fn name_type(ty: GLenum) -> Option<ListNameType> {
    Some(match ty {
        GL_BYTE => ListNameType::Byte,
        GL_UNSIGNED_BYTE => ListNameType::UnsignedByte,
        GL_SHORT => ListNameType::Short,
        GL_UNSIGNED_SHORT => ListNameType::UnsignedShort,
        GL_INT => ListNameType::Int,
        GL_UNSIGNED_INT => ListNameType::UnsignedInt,
        GL_FLOAT => ListNameType::Float,
        GL_2_BYTES => ListNameType::TwoBytes,
        GL_3_BYTES => ListNameType::ThreeBytes,
        GL_4_BYTES => ListNameType::FourBytes,
        _ => return None,
    })
}

/// `glNewList`: GL_INVALID_VALUE for list 0, GL_INVALID_ENUM for an
/// unknown mode, GL_INVALID_OPERATION while a list is being compiled or
/// inside glBegin/glEnd.
#[no_mangle]
pub extern "C" fn glNewList(list: GLuint, mode: GLenum) {
    with_gl((), |os| {
        if refuse_in_begin(os) {
            return;
        }
        if os.lists.compiling().is_some() {
            return fail(os, GlError::InvalidOperation);
        }
        let Some(mode) = list_mode(mode) else {
            return fail(os, GlError::InvalidEnum);
        };
        if let Err(e) = os.lists.begin(list, mode) {
            fail(os, e);
        }
    })
}

/// `glEndList`: GL_INVALID_OPERATION with no list being compiled or
/// inside glBegin/glEnd.
#[no_mangle]
pub extern "C" fn glEndList() {
    with_gl((), |os| {
        if refuse_in_begin(os) {
            return;
        }
        if let Err(e) = os.lists.end() {
            fail(os, e);
        }
    })
}

/// Executes or compiles glCallList(`list`).
fn call(os: &mut OsContext, list: GLuint) {
    lists::call_list(os, list);
}

/// `glCallList`: executes `list` (compiled as a call). An undefined list,
/// or nesting deeper than GL_MAX_LIST_NESTING (64), is ignored.
#[no_mangle]
pub extern "C" fn glCallList(list: GLuint) {
    gl_cmd(move |os| call(os, list))
}

/// `glCallLists`: `n` offsets of type `ty` in `lists`, each added to
/// GL_LIST_BASE when executed (the offsets are read when the command is
/// issued). GL_INVALID_VALUE for a negative `n`, GL_INVALID_ENUM for an
/// unknown type; NULL `lists` calls nothing.
///
/// # Safety
/// `lists` must be NULL or hold `n` names of `ty`.
#[no_mangle]
pub unsafe extern "C" fn glCallLists(n: GLsizei, ty: GLenum, names: *const c_void) {
    let Some(t) = name_type(ty) else {
        return gl_cmd(|os| fail(os, GlError::InvalidEnum));
    };
    if n < 0 {
        return gl_cmd(|os| fail(os, GlError::InvalidValue));
    }
    if names.is_null() || n == 0 {
        return;
    }
    let Some(len) = (n as usize).checked_mul(t.size()) else {
        return gl_cmd(|os| fail(os, GlError::OutOfMemory));
    };
    // SAFETY: non-NULL and holding `n` names of `ty`, per the contract.
    let bytes = unsafe { std::slice::from_raw_parts(names.cast::<u8>(), len) };
    let offsets = t.decode(bytes);
    gl_cmd(move |os| lists::call_lists(os, &offsets))
}

/// `glListBase` (compiled).
#[no_mangle]
pub extern "C" fn glListBase(base: GLuint) {
    gl_cmd(move |os| os.lists.set_base(base))
}

/// `glGenLists` (executes immediately): the first of `range` new empty
/// lists, 0 for range 0 or when no run of names is free.
/// GL_INVALID_VALUE for a negative range, GL_INVALID_OPERATION inside
/// glBegin/glEnd.
#[no_mangle]
pub extern "C" fn glGenLists(range: GLsizei) -> GLuint {
    with_gl(0, |os| {
        if refuse_in_begin(os) {
            return 0;
        }
        match os.lists.gen(range) {
            Ok(n) => n,
            Err(e) => {
                fail(os, e);
                0
            }
        }
    })
}

/// `glDeleteLists` (executes immediately): unused names are ignored.
/// GL_INVALID_VALUE for a negative range, GL_INVALID_OPERATION inside
/// glBegin/glEnd.
#[no_mangle]
pub extern "C" fn glDeleteLists(list: GLuint, range: GLsizei) {
    with_gl((), |os| {
        if refuse_in_begin(os) {
            return;
        }
        if let Err(e) = os.lists.delete(list, range) {
            fail(os, e);
        }
    })
}

/// `glIsList` (executes immediately): whether `list` is a defined list;
/// GL_FALSE and GL_INVALID_OPERATION inside glBegin/glEnd.
#[no_mangle]
pub extern "C" fn glIsList(list: GLuint) -> GLboolean {
    with_gl(GL_FALSE, |os| {
        if refuse_in_begin(os) {
            return GL_FALSE;
        }
        if os.lists.is_list(list) {
            GL_TRUE
        } else {
            GL_FALSE
        }
    })
}

/// Issues a command that reads client pixels: `len` bytes from `ptr`
/// (`len` computed from the state now; `None` when the arguments do not
/// give a size, which `run` then refuses). Outside a list `run` executes at
/// once on the caller's memory. While a list is compiled the bytes are
/// copied now, with the unpack state in effect now (GL 1.5 §5.4: pixels
/// are unpacked when the command is issued), and `run` executes under that
/// state whenever the list is executed. NULL `ptr` gives `run` no data.
///
/// # Safety
/// `ptr` must be NULL or hold the `len` bytes.
pub(crate) unsafe fn pixel_cmd(
    ptr: *const u8,
    len: impl FnOnce(&OsContext) -> Option<usize>,
    run: impl Fn(&mut OsContext, Option<&[u8]>) + Send + Sync + 'static,
) {
    let compiled = super::with_gl_any(None, |os| {
        lists::reset_depth(os);
        let n = if ptr.is_null() { None } else { len(os) };
        // SAFETY: non-NULL and holding `n` bytes, per the contract.
        let data = n.map(|n| unsafe { std::slice::from_raw_parts(ptr, n) });
        if os.lists.compiling().is_none() {
            run(os, data);
            return None;
        }
        let mut copy = Vec::new();
        if let Some(d) = data {
            if copy.try_reserve_exact(d.len()).is_err() {
                fail(os, GlError::OutOfMemory);
                return None;
            }
            copy.extend_from_slice(d);
        }
        Some((os.gl.unpack_state(), data.map(|_| copy)))
    });
    if let Some((unpack, bytes)) = compiled {
        gl_cmd(move |os| {
            let saved = os.gl.unpack_state();
            os.gl.set_unpack_state(unpack);
            run(os, bytes.as_deref());
            os.gl.set_unpack_state(saved);
        })
    }
}

/// Issues a command that reads client memory other than pixels (the vertex
/// arrays): outside a list, `now` executes at once on the caller's memory;
/// while a list is compiled, `snapshot` reads what the command needs now
/// and returns the command to record (GL 1.5 §5.4: vertex array pointers
/// are dereferenced when the command is compiled).
pub(crate) fn client_cmd<C: Fn(&mut OsContext) + Send + Sync + 'static>(
    now: impl FnOnce(&mut OsContext),
    snapshot: impl FnOnce(&mut OsContext) -> C,
) {
    let compiled = super::with_gl_any(None, |os| {
        lists::reset_depth(os);
        if os.lists.compiling().is_none() {
            now(os);
            None
        } else {
            Some(snapshot(os))
        }
    });
    if let Some(cmd) = compiled {
        gl_cmd(cmd)
    }
}

/// The display-list state of glGet (GL 1.5 table 6.38): GL_LIST_BASE,
/// GL_LIST_INDEX, GL_LIST_MODE (0 when no list is being compiled, as Mesa
/// reports), GL_MAX_LIST_NESTING.
pub(crate) fn query(os: &OsContext, pname: GLenum) -> Option<Vec<Value>> {
    let l = &os.lists;
    let v = match pname {
        GL_LIST_BASE => l.base() as i64,
        GL_LIST_INDEX => l.list_index() as i64,
        GL_LIST_MODE => match l.compiling() {
            Some(ListMode::Compile) => GL_COMPILE as i64,
            Some(ListMode::CompileAndExecute) => GL_COMPILE_AND_EXECUTE as i64,
            None => 0,
        },
        GL_MAX_LIST_NESTING => lists::MAX_LIST_NESTING as i64,
        _ => return None,
    };
    Some(vec![Value::Int(v)])
}

exports! {
    glNewList,
    glEndList,
    glCallList,
    glCallLists,
    glListBase,
    glGenLists,
    glDeleteLists,
    glIsList,
}
