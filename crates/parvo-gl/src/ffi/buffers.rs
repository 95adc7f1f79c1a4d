//! Buffer objects (GL 1.5 §2.9): glGenBuffers, glBindBuffer,
//! glBufferData, glBufferSubData, glGetBufferSubData, glMapBuffer,
//! glUnmapBuffer, glDeleteBuffers, glIsBuffer, glGetBufferParameteriv,
//! glGetBufferPointerv, with their ARB names; vertex arrays and
//! glDrawElements' indices sourced from them.
//!
//! A buffer's data store is parvo's own memory, so reads from it are
//! bounds-checked: an array element past the end of its buffer reads as
//! the fill values, indices past it refuse the draw (GL_INVALID_OPERATION),
//! and drawing from a mapped buffer is GL_INVALID_OPERATION (§2.9.2).
//! None of these commands is compiled into display lists (§5.4).

use super::arrays::{type_size, ClientArrays};
use super::binding::OsContext;
use super::query::Value;
use super::{fail, refuse_in_begin, with_gl, write_out};
use crate::gl::*;
use crate::GlError;
use std::collections::{BTreeSet, HashMap};
use std::ffi::c_void;

/// One buffer object's state (GL 1.5 table 2.6).
#[derive(Debug, Clone, Default)]
pub(crate) struct Buffer {
    /// The data store (GL_BUFFER_SIZE bytes).
    pub data: Vec<u8>,
    /// GL_BUFFER_USAGE.
    pub usage: GLenum,
    /// GL_BUFFER_ACCESS while mapped (GL_BUFFER_MAPPED), `None` otherwise.
    pub mapped: Option<GLenum>,
    /// GL_BUFFER_ACCESS when not mapped.
    pub access: GLenum,
}

/// The buffer objects of a context and its two bindings.
#[derive(Debug, Default)]
pub(crate) struct BufferObjects {
    /// Buffer objects by name (created by their first glBindBuffer).
    pub objects: HashMap<GLuint, Buffer>,
    /// Names glGenBuffers handed out that are not objects yet.
    pub reserved: BTreeSet<GLuint>,
    /// GL_ARRAY_BUFFER_BINDING.
    pub array_binding: GLuint,
    /// GL_ELEMENT_ARRAY_BUFFER_BINDING.
    pub element_binding: GLuint,
    /// Where glGenBuffers looks for its next name.
    next_name: GLuint,
}

impl BufferObjects {
    /// The binding of `target`, or `None` for another enum.
    fn binding(&mut self, target: GLenum) -> Option<&mut GLuint> {
        match target {
            GL_ARRAY_BUFFER => Some(&mut self.array_binding),
            GL_ELEMENT_ARRAY_BUFFER => Some(&mut self.element_binding),
            _ => None,
        }
    }

    /// An unused name: the next after the last one handed out, skipping
    /// names in use (0 when every name is used).
    fn unused_name(&mut self) -> GLuint {
        let start = self.next_name.max(1);
        let used = |n: &GLuint| self.objects.contains_key(n) || self.reserved.contains(n);
        let found = (start..=GLuint::MAX)
            .chain(1..start)
            .find(|n| !used(n))
            .unwrap_or(0);
        self.next_name = found.wrapping_add(1);
        found
    }
}

/// The buffer bound to `target`: GL_INVALID_ENUM for an unknown target,
/// GL_INVALID_OPERATION when 0 is bound.
fn bound(os: &mut OsContext, target: GLenum) -> Result<&mut Buffer, GlError> {
    let name = *os.buffers.binding(target).ok_or(GlError::InvalidEnum)?;
    if name == 0 {
        return Err(GlError::InvalidOperation);
    }
    Ok(os.buffers.objects.entry(name).or_default())
}

/// Whether `usage` is one of the nine usages.
fn valid_usage(usage: GLenum) -> bool {
    matches!(
        usage,
        GL_STREAM_DRAW
            | GL_STREAM_READ
            | GL_STREAM_COPY
            | GL_STATIC_DRAW
            | GL_STATIC_READ
            | GL_STATIC_COPY
            | GL_DYNAMIC_DRAW
            | GL_DYNAMIC_READ
            | GL_DYNAMIC_COPY
    )
}

/// `glGenBuffers`: `n` unused names. GL_INVALID_VALUE for a negative
/// `n`; NULL `buffers` is ignored.
///
/// # Safety
/// `buffers` must be NULL or have room for `n` names.
#[no_mangle]
pub unsafe extern "C" fn glGenBuffers(n: GLsizei, buffers: *mut GLuint) {
    with_gl((), |os| {
        if n < 0 {
            return fail(os, GlError::InvalidValue);
        }
        if buffers.is_null() {
            return;
        }
        for k in 0..n as usize {
            let name = os.buffers.unused_name();
            os.buffers.reserved.insert(name);
            // SAFETY: room for n names, per the contract.
            unsafe { buffers.add(k).write_unaligned(name) };
        }
    })
}

/// `glDeleteBuffers`: deletes the named buffers (unmapping them); a
/// deleted buffer that is bound, to a target or to a vertex array, is
/// unbound (binding 0). Unused names and 0 are ignored. GL_INVALID_VALUE
/// for a negative `n`.
///
/// # Safety
/// `buffers` must be NULL or hold `n` names.
#[no_mangle]
pub unsafe extern "C" fn glDeleteBuffers(n: GLsizei, buffers: *const GLuint) {
    with_gl((), |os| {
        if n < 0 {
            return fail(os, GlError::InvalidValue);
        }
        if buffers.is_null() {
            return;
        }
        for k in 0..n as usize {
            // SAFETY: n names, per the contract.
            let name = unsafe { buffers.add(k).read_unaligned() };
            if name == 0 {
                continue;
            }
            os.buffers.reserved.remove(&name);
            if os.buffers.objects.remove(&name).is_none() {
                continue;
            }
            let b = &mut os.buffers;
            for binding in [&mut b.array_binding, &mut b.element_binding] {
                if *binding == name {
                    *binding = 0;
                }
            }
            for arr in os.arrays.all_mut() {
                if arr.buffer == name {
                    arr.buffer = 0;
                }
            }
        }
    })
}

/// `glBindBuffer`: binds `buffer` (creating the object at its first
/// bind) to GL_ARRAY_BUFFER or GL_ELEMENT_ARRAY_BUFFER (else
/// GL_INVALID_ENUM); 0 unbinds.
#[no_mangle]
pub extern "C" fn glBindBuffer(target: GLenum, buffer: GLuint) {
    with_gl((), |os| {
        if refuse_in_begin(os) {
            return;
        }
        let Some(binding) = os.buffers.binding(target) else {
            return fail(os, GlError::InvalidEnum);
        };
        *binding = buffer;
        if buffer != 0 {
            os.buffers.reserved.remove(&buffer);
            os.buffers.objects.entry(buffer).or_insert_with(|| Buffer {
                usage: GL_STATIC_DRAW,
                access: GL_READ_WRITE,
                ..Buffer::default()
            });
        }
    })
}

/// `glIsBuffer`: whether `buffer` names a buffer object (a name from
/// glGenBuffers is one only once bound).
#[no_mangle]
pub extern "C" fn glIsBuffer(buffer: GLuint) -> GLboolean {
    with_gl(GL_FALSE, |os| {
        if refuse_in_begin(os) {
            return GL_FALSE;
        }
        (buffer != 0 && os.buffers.objects.contains_key(&buffer)) as GLboolean
    })
}

/// `glBufferData`: a new data store of `size` bytes for the bound buffer,
/// copied from `data` (left zero for NULL); a mapped buffer is unmapped.
/// Errors: GL_INVALID_ENUM (target, usage), GL_INVALID_VALUE (negative
/// size), GL_INVALID_OPERATION (buffer 0 bound), GL_OUT_OF_MEMORY.
///
/// # Safety
/// `data` must be NULL or hold `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glBufferData(
    target: GLenum,
    size: GLsizeiptr,
    data: *const c_void,
    usage: GLenum,
) {
    with_gl((), |os| {
        if refuse_in_begin(os) {
            return;
        }
        if os.buffers.binding(target).is_none() || !valid_usage(usage) {
            return fail(os, GlError::InvalidEnum);
        }
        if size < 0 {
            return fail(os, GlError::InvalidValue);
        }
        let b = match bound(os, target) {
            Ok(b) => b,
            Err(e) => return fail(os, e),
        };
        let mut store = Vec::new();
        if store.try_reserve_exact(size as usize).is_err() {
            return fail(os, GlError::OutOfMemory);
        }
        if data.is_null() {
            store.resize(size as usize, 0);
        } else {
            // SAFETY: `size` readable bytes, per the contract.
            store.extend_from_slice(unsafe {
                std::slice::from_raw_parts(data.cast::<u8>(), size as usize)
            });
        }
        b.data = store;
        b.usage = usage;
        b.mapped = None;
    })
}

/// The range `offset .. offset + size` of the bound buffer, checked:
/// GL_INVALID_VALUE outside the store or negative, GL_INVALID_OPERATION
/// while it is mapped or with buffer 0.
fn sub_range(
    os: &mut OsContext,
    target: GLenum,
    offset: GLintptr,
    size: GLsizeiptr,
) -> Result<(&mut Buffer, std::ops::Range<usize>), GlError> {
    let b = bound(os, target)?;
    if offset < 0 || size < 0 {
        return Err(GlError::InvalidValue);
    }
    let (o, n) = (offset as usize, size as usize);
    if o.checked_add(n).is_none_or(|end| end > b.data.len()) {
        return Err(GlError::InvalidValue);
    }
    if b.mapped.is_some() {
        return Err(GlError::InvalidOperation);
    }
    Ok((b, o..o + n))
}

/// `glBufferSubData`: replaces bytes `offset .. offset + size` of the bound
/// buffer's store from `data` (NULL is ignored).
///
/// # Safety
/// `data` must be NULL or hold `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glBufferSubData(
    target: GLenum,
    offset: GLintptr,
    size: GLsizeiptr,
    data: *const c_void,
) {
    with_gl((), |os| {
        if refuse_in_begin(os) {
            return;
        }
        match sub_range(os, target, offset, size) {
            Ok((b, r)) if !data.is_null() => {
                // SAFETY: `size` readable bytes, per the contract.
                let src = unsafe { std::slice::from_raw_parts(data.cast::<u8>(), r.len()) };
                b.data[r].copy_from_slice(src);
            }
            Ok(_) => {}
            Err(e) => fail(os, e),
        }
    })
}

/// `glGetBufferSubData`: copies bytes `offset .. offset + size` of the
/// bound buffer's store into `data` (NULL is ignored).
///
/// # Safety
/// `data` must be NULL or have room for `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferSubData(
    target: GLenum,
    offset: GLintptr,
    size: GLsizeiptr,
    data: *mut c_void,
) {
    with_gl((), |os| {
        if refuse_in_begin(os) {
            return;
        }
        match sub_range(os, target, offset, size) {
            Ok((b, r)) if !data.is_null() => {
                // SAFETY: room for `size` bytes, per the contract.
                unsafe { write_out(data.cast::<u8>(), &b.data[r]) };
            }
            Ok(_) => {}
            Err(e) => fail(os, e),
        }
    })
}

/// `glMapBuffer`: the bound buffer's store, for the caller to read or
/// write with `access` (GL_READ_ONLY, GL_WRITE_ONLY, GL_READ_WRITE, else
/// GL_INVALID_ENUM) until glUnmapBuffer. GL_INVALID_OPERATION (and NULL)
/// when it is already mapped or buffer 0 is bound.
#[no_mangle]
pub extern "C" fn glMapBuffer(target: GLenum, access: GLenum) -> *mut c_void {
    with_gl(std::ptr::null_mut(), |os| {
        if refuse_in_begin(os) {
            return std::ptr::null_mut();
        }
        if os.buffers.binding(target).is_none()
            || !matches!(access, GL_READ_ONLY | GL_WRITE_ONLY | GL_READ_WRITE)
        {
            fail(os, GlError::InvalidEnum);
            return std::ptr::null_mut();
        }
        match bound(os, target) {
            Ok(b) if b.mapped.is_none() => {
                b.mapped = Some(access);
                b.access = access;
                b.data.as_mut_ptr().cast()
            }
            Ok(_) => {
                fail(os, GlError::InvalidOperation);
                std::ptr::null_mut()
            }
            Err(e) => {
                fail(os, e);
                std::ptr::null_mut()
            }
        }
    })
}

/// `glUnmapBuffer`: ends the bound buffer's mapping; GL_TRUE (parvo's
/// store is never corrupted). GL_INVALID_OPERATION (and GL_FALSE) when it
/// is not mapped or buffer 0 is bound.
#[no_mangle]
pub extern "C" fn glUnmapBuffer(target: GLenum) -> GLboolean {
    with_gl(GL_FALSE, |os| {
        if refuse_in_begin(os) {
            return GL_FALSE;
        }
        match bound(os, target) {
            Ok(b) if b.mapped.is_some() => {
                b.mapped = None;
                GL_TRUE
            }
            Ok(_) => {
                fail(os, GlError::InvalidOperation);
                GL_FALSE
            }
            Err(e) => {
                fail(os, e);
                GL_FALSE
            }
        }
    })
}

/// `glGetBufferParameteriv`: GL_BUFFER_SIZE, GL_BUFFER_USAGE,
/// GL_BUFFER_ACCESS, GL_BUFFER_MAPPED of the bound buffer.
///
/// # Safety
/// `params` must be NULL or have room for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    with_gl((), |os| {
        if refuse_in_begin(os) {
            return;
        }
        if os.buffers.binding(target).is_none() {
            return fail(os, GlError::InvalidEnum);
        }
        if !matches!(
            pname,
            GL_BUFFER_SIZE | GL_BUFFER_USAGE | GL_BUFFER_ACCESS | GL_BUFFER_MAPPED
        ) {
            return fail(os, GlError::InvalidEnum);
        }
        let b = match bound(os, target) {
            Ok(b) => b,
            Err(e) => return fail(os, e),
        };
        let v = match pname {
            GL_BUFFER_SIZE => b.data.len().min(i32::MAX as usize) as GLint,
            GL_BUFFER_USAGE => b.usage as GLint,
            GL_BUFFER_ACCESS => b.access as GLint,
            _ => b.mapped.is_some() as GLint,
        };
        // SAFETY: room for one value, per the contract.
        unsafe { write_out(params, &[v]) };
    })
}

/// `glGetBufferPointerv`: GL_BUFFER_MAP_POINTER of the bound buffer (NULL
/// when it is not mapped).
///
/// # Safety
/// `params` must be NULL or have room for one pointer.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferPointerv(
    target: GLenum,
    pname: GLenum,
    params: *mut *mut c_void,
) {
    with_gl((), |os| {
        if refuse_in_begin(os) {
            return;
        }
        if os.buffers.binding(target).is_none() || pname != GL_BUFFER_MAP_POINTER {
            return fail(os, GlError::InvalidEnum);
        }
        let p = match bound(os, target) {
            Ok(b) if b.mapped.is_some() => b.data.as_mut_ptr().cast(),
            Ok(_) => std::ptr::null_mut(),
            Err(e) => return fail(os, e),
        };
        // SAFETY: room for one pointer, per the contract.
        unsafe { write_out(params, &[p]) };
    })
}

/// The client arrays with each buffer-sourced array pointed at its
/// buffer's store (and bounded by it), for a draw. GL_INVALID_OPERATION
/// when an enabled array's buffer is mapped.
pub(crate) fn resolve(os: &OsContext) -> Result<ClientArrays, GlError> {
    let mut arrays = os.arrays.clone();
    for arr in arrays.all_mut() {
        if arr.buffer == 0 {
            continue;
        }
        let Some(b) = os.buffers.objects.get(&arr.buffer) else {
            arr.enabled = false;
            continue;
        };
        if arr.enabled && b.mapped.is_some() {
            return Err(GlError::InvalidOperation);
        }
        let offset = arr.ptr as usize;
        arr.bytes = b.data.len().saturating_sub(offset);
        arr.ptr = b
            .data
            .as_ptr()
            .wrapping_add(offset.min(b.data.len()))
            .cast();
    }
    Ok(arrays)
}

/// glDrawElements' `indices` as memory to read `count` indices of `ty`
/// from: the caller's pointer, or with a GL_ELEMENT_ARRAY_BUFFER bound,
/// that offset into its store (GL_INVALID_OPERATION when the indices pass
/// its end or it is mapped).
pub(crate) fn resolve_indices(
    os: &OsContext,
    ty: GLenum,
    count: usize,
    indices: *const c_void,
) -> Result<*const c_void, GlError> {
    let name = os.buffers.element_binding;
    if name == 0 {
        return Ok(indices);
    }
    let Some(b) = os.buffers.objects.get(&name) else {
        return Ok(std::ptr::null());
    };
    if b.mapped.is_some() {
        return Err(GlError::InvalidOperation);
    }
    let offset = indices as usize;
    let size = type_size(ty).unwrap_or(4);
    match count.checked_mul(size).and_then(|n| n.checked_add(offset)) {
        Some(end) if end <= b.data.len() => Ok(b.data.as_ptr().wrapping_add(offset).cast()),
        _ => Err(GlError::InvalidOperation),
    }
}

/// The buffer bindings of glGet (GL 1.5 tables 6.7–6.8).
pub(crate) fn query(os: &OsContext, pname: GLenum) -> Option<Vec<Value>> {
    let a = &os.arrays;
    let v = match pname {
        GL_ARRAY_BUFFER_BINDING => os.buffers.array_binding,
        GL_ELEMENT_ARRAY_BUFFER_BINDING => os.buffers.element_binding,
        GL_VERTEX_ARRAY_BUFFER_BINDING => a.vertex.buffer,
        GL_NORMAL_ARRAY_BUFFER_BINDING => a.normal.buffer,
        GL_COLOR_ARRAY_BUFFER_BINDING => a.color.buffer,
        GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING => a.texcoord[a.client_active_unit].buffer,
        _ => return None,
    };
    Some(vec![Value::Int(v as i64)])
}

exports! {
    glGenBuffers,
    glDeleteBuffers,
    glBindBuffer,
    glIsBuffer,
    glBufferData,
    glBufferSubData,
    glGetBufferSubData,
    glMapBuffer,
    glUnmapBuffer,
    glGetBufferParameteriv,
    glGetBufferPointerv;
    /// ARB_vertex_buffer_object's name.
    unsafe alias glGenBuffersARB => glGenBuffers(n: GLsizei, buffers: *mut GLuint);
    /// ARB_vertex_buffer_object's name.
    unsafe alias glDeleteBuffersARB => glDeleteBuffers(n: GLsizei, buffers: *const GLuint);
    /// ARB_vertex_buffer_object's name.
    unsafe alias glBindBufferARB => glBindBuffer(target: GLenum, buffer: GLuint);
    /// ARB_vertex_buffer_object's name.
    unsafe alias glIsBufferARB => glIsBuffer(buffer: GLuint) -> GLboolean;
    /// ARB_vertex_buffer_object's name.
    unsafe alias glBufferDataARB => glBufferData(target: GLenum, size: GLsizeiptr, data: *const c_void, usage: GLenum);
    /// ARB_vertex_buffer_object's name.
    unsafe alias glBufferSubDataARB => glBufferSubData(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *const c_void);
    /// ARB_vertex_buffer_object's name.
    unsafe alias glGetBufferSubDataARB => glGetBufferSubData(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *mut c_void);
    /// ARB_vertex_buffer_object's name.
    unsafe alias glMapBufferARB => glMapBuffer(target: GLenum, access: GLenum) -> *mut c_void;
    /// ARB_vertex_buffer_object's name.
    unsafe alias glUnmapBufferARB => glUnmapBuffer(target: GLenum) -> GLboolean;
    /// ARB_vertex_buffer_object's name.
    unsafe alias glGetBufferParameterivARB => glGetBufferParameteriv(target: GLenum, pname: GLenum, params: *mut GLint);
    /// ARB_vertex_buffer_object's name.
    unsafe alias glGetBufferPointervARB => glGetBufferPointerv(target: GLenum, pname: GLenum, params: *mut *mut c_void);
}
