//! Geometry helpers (GL 1.5 §2.8, §2.10, §6.1.11): glRect in every type,
//! glInterleavedArrays, glDrawRangeElements, glMultiDrawArrays,
//! glMultiDrawElements, glGetPointerv.

use super::draw::{
    glColorPointer, glDrawArrays, glDrawElements, glNormalPointer, glTexCoordPointer,
    glVertexPointer, set_client_state,
};
use super::{fail, gl_cmd, read_vec, refuse_in_begin, with_gl, write_out};
use crate::gl::*;
use crate::GlError;
use std::ffi::c_void;

/// glRect with float corners (compiled: it is glBegin, four vertices and
/// glEnd).
fn rect(x1: f32, y1: f32, x2: f32, y2: f32) {
    gl_cmd(move |os| {
        if os.gl.rect(x1, y1, x2, y2).is_ok() {
            os.dirty = true;
        }
    })
}

/// Defines glRect{t} and glRect{t}v.
macro_rules! rect_fns {
    ($($name:ident, $vname:ident, $t:ty;)*) => {$(
        #[doc = concat!("`", stringify!($name), "`: the rectangle (x1, y1)–(x2, y2) as a GL_POLYGON (GL 1.5 §2.10); GL_INVALID_OPERATION inside glBegin/glEnd.")]
        #[no_mangle]
        pub extern "C" fn $name(x1: $t, y1: $t, x2: $t, y2: $t) {
            rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32)
        }

        #[doc = concat!("`", stringify!($vname), "`: `", stringify!($name), "` with the corners as two vectors; NULL is ignored.")]
        ///
        /// # Safety
        /// `v1` and `v2` must be NULL or point to two values each.
        #[no_mangle]
        pub unsafe extern "C" fn $vname(v1: *const $t, v2: *const $t) {
            // SAFETY: NULL or two values each, per the contract.
            let (Some([x1, y1]), Some([x2, y2])) = (unsafe { read_vec::<$t, 2>(v1) }, unsafe { read_vec::<$t, 2>(v2) }) else {
                return;
            };
            rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32)
        }
    )*};
}

rect_fns! {
    glRectd, glRectdv, GLdouble;
    glRectf, glRectfv, GLfloat;
    glRecti, glRectiv, GLint;
    glRects, glRectsv, GLshort;
}

/// One row of GL 1.5 table 2.5: which arrays a format enables, their
/// sizes, the colour type, and the offsets (in bytes) of the colour, the
/// normal and the vertex within an element, and the element's size.
struct Interleaved {
    tex: Option<i32>,
    color: Option<(i32, GLenum, usize)>,
    normal: Option<usize>,
    vertex: (i32, usize),
    stride: usize,
}

/// The table 2.5 row of `format`.
fn interleaved(format: GLenum) -> Option<Interleaved> {
    const F: usize = 4;
    const C: usize = 4; // four unsigned bytes, a float's size
    let row = |tex, color, normal, vertex, stride| Interleaved {
        tex,
        color,
        normal,
        vertex,
        stride,
    };
    Some(match format {
        GL_V2F => row(None, None, None, (2, 0), 2 * F),
        GL_V3F => row(None, None, None, (3, 0), 3 * F),
        GL_C4UB_V2F => row(
            None,
            Some((4, GL_UNSIGNED_BYTE, 0)),
            None,
            (2, C),
            C + 2 * F,
        ),
        GL_C4UB_V3F => row(
            None,
            Some((4, GL_UNSIGNED_BYTE, 0)),
            None,
            (3, C),
            C + 3 * F,
        ),
        GL_C3F_V3F => row(None, Some((3, GL_FLOAT, 0)), None, (3, 3 * F), 6 * F),
        GL_N3F_V3F => row(None, None, Some(0), (3, 3 * F), 6 * F),
        GL_C4F_N3F_V3F => row(
            None,
            Some((4, GL_FLOAT, 0)),
            Some(4 * F),
            (3, 7 * F),
            10 * F,
        ),
        GL_T2F_V3F => row(Some(2), None, None, (3, 2 * F), 5 * F),
        GL_T4F_V4F => row(Some(4), None, None, (4, 4 * F), 8 * F),
        GL_T2F_C4UB_V3F => row(
            Some(2),
            Some((4, GL_UNSIGNED_BYTE, 2 * F)),
            None,
            (3, C + 2 * F),
            C + 5 * F,
        ),
        GL_T2F_C3F_V3F => row(Some(2), Some((3, GL_FLOAT, 2 * F)), None, (3, 5 * F), 8 * F),
        GL_T2F_N3F_V3F => row(Some(2), None, Some(2 * F), (3, 5 * F), 8 * F),
        GL_T2F_C4F_N3F_V3F => row(
            Some(2),
            Some((4, GL_FLOAT, 2 * F)),
            Some(6 * F),
            (3, 9 * F),
            12 * F,
        ),
        GL_T4F_C4F_N3F_V4F => row(
            Some(4),
            Some((4, GL_FLOAT, 4 * F)),
            Some(8 * F),
            (4, 11 * F),
            15 * F,
        ),
        _ => return None,
    })
}

/// `glInterleavedArrays` (GL 1.5 §2.8, table 2.5; executes immediately):
/// sets the vertex, normal, colour and (client-active unit's) texture
/// coordinate arrays from one interleaved block and enables exactly those
/// the format has (the edge-flag and index arrays are disabled).
/// GL_INVALID_ENUM for an unknown format, GL_INVALID_VALUE for a negative
/// stride (0: the format's element size).
#[no_mangle]
pub extern "C" fn glInterleavedArrays(format: GLenum, stride: GLsizei, pointer: *const c_void) {
    let ok = with_gl(None, |os| {
        if refuse_in_begin(os) {
            return None;
        }
        let Some(row) = interleaved(format) else {
            fail(os, GlError::InvalidEnum);
            return None;
        };
        if stride < 0 {
            fail(os, GlError::InvalidValue);
            return None;
        }
        for (array, on) in [
            (GL_EDGE_FLAG_ARRAY, false),
            (GL_INDEX_ARRAY, false),
            (GL_SECONDARY_COLOR_ARRAY, false),
            (GL_FOG_COORDINATE_ARRAY, false),
            (GL_TEXTURE_COORD_ARRAY, row.tex.is_some()),
            (GL_COLOR_ARRAY, row.color.is_some()),
            (GL_NORMAL_ARRAY, row.normal.is_some()),
            (GL_VERTEX_ARRAY, true),
        ] {
            set_client_state(os, array, on);
        }
        Some((row.tex, row.color, row.normal, row.vertex, row.stride))
    });
    let Some((tex, color, normal, (vsize, voff), size)) = ok else {
        return;
    };
    let s = if stride == 0 { size as GLsizei } else { stride };
    let at = |off: usize| pointer.cast::<u8>().wrapping_add(off).cast::<c_void>();
    if let Some(t) = tex {
        glTexCoordPointer(t, GL_FLOAT, s, pointer);
    }
    if let Some((c, ty, off)) = color {
        glColorPointer(c, ty, s, at(off));
    }
    if let Some(off) = normal {
        glNormalPointer(GL_FLOAT, s, at(off));
    }
    glVertexPointer(vsize, GL_FLOAT, s, at(voff));
}

/// `glDrawRangeElements` (GL 1.2): glDrawElements whose indices the
/// caller promises lie in [start, end]; GL_INVALID_VALUE when end < start
/// (or a negative count), and its other errors those of glDrawElements.
///
/// # Safety
/// As [`glDrawElements`].
#[no_mangle]
pub unsafe extern "C" fn glDrawRangeElements(
    mode: GLenum,
    start: GLuint,
    end: GLuint,
    count: GLsizei,
    ty: GLenum,
    indices: *const c_void,
) {
    if end < start {
        return gl_cmd(|os| {
            if !refuse_in_begin(os) {
                fail(os, GlError::InvalidValue)
            }
        });
    }
    // SAFETY: forwarded contract.
    unsafe { glDrawElements(mode, count, ty, indices) }
}

/// `glMultiDrawArrays` (GL 1.4 §2.8): glDrawArrays(mode, `first[i]`,
/// `count[i]`) for each of `primcount` draws. GL_INVALID_VALUE for a
/// negative `primcount`; NULL arrays draw nothing.
///
/// # Safety
/// `first` and `count` must be NULL or hold `primcount` values, and each
/// draw must satisfy glDrawArrays' contract.
#[no_mangle]
pub unsafe extern "C" fn glMultiDrawArrays(
    mode: GLenum,
    first: *const GLint,
    count: *const GLsizei,
    primcount: GLsizei,
) {
    if primcount < 0 {
        return gl_cmd(|os| fail(os, GlError::InvalidValue));
    }
    if first.is_null() || count.is_null() {
        return;
    }
    for i in 0..primcount as usize {
        // SAFETY: `primcount` values in each, per the contract.
        let (f, c) = unsafe { (first.add(i).read_unaligned(), count.add(i).read_unaligned()) };
        // SAFETY: forwarded contract.
        unsafe { glDrawArrays(mode, f, c) };
    }
}

/// `glMultiDrawElements` (GL 1.4 §2.8): glDrawElements(mode, `count[i]`,
/// type, `indices[i]`) for each of `primcount` draws. GL_INVALID_VALUE for
/// a negative `primcount`; NULL arrays draw nothing.
///
/// # Safety
/// `count` and `indices` must be NULL or hold `primcount` values, and each
/// draw must satisfy glDrawElements' contract.
#[no_mangle]
pub unsafe extern "C" fn glMultiDrawElements(
    mode: GLenum,
    count: *const GLsizei,
    ty: GLenum,
    indices: *const *const c_void,
    primcount: GLsizei,
) {
    if primcount < 0 {
        return gl_cmd(|os| fail(os, GlError::InvalidValue));
    }
    if count.is_null() || indices.is_null() {
        return;
    }
    for i in 0..primcount as usize {
        // SAFETY: `primcount` values in each, per the contract.
        let (c, p) = unsafe {
            (
                count.add(i).read_unaligned(),
                indices.add(i).read_unaligned(),
            )
        };
        // SAFETY: forwarded contract.
        unsafe { glDrawElements(mode, c, ty, p) };
    }
}

/// `glGetPointerv` (GL 1.5 §6.1.11): the pointer (or, for an array sourced
/// from a buffer object, the offset) last given for an array:
/// GL_VERTEX_ARRAY_POINTER, GL_NORMAL_ARRAY_POINTER, GL_COLOR_ARRAY_POINTER,
/// GL_TEXTURE_COORD_ARRAY_POINTER (the client-active unit's),
/// GL_EDGE_FLAG_ARRAY_POINTER, GL_FOG_COORD_ARRAY_POINTER,
/// GL_SECONDARY_COLOR_ARRAY_POINTER, GL_INDEX_ARRAY_POINTER (always NULL:
/// parvo keeps no index array). GL_INVALID_ENUM for another name.
///
/// # Safety
/// `params` must be NULL or have room for one pointer.
#[no_mangle]
pub unsafe extern "C" fn glGetPointerv(pname: GLenum, params: *mut *mut c_void) {
    with_gl((), |os| {
        let a = &os.arrays;
        let p = match pname {
            GL_VERTEX_ARRAY_POINTER => a.vertex.ptr,
            GL_NORMAL_ARRAY_POINTER => a.normal.ptr,
            GL_COLOR_ARRAY_POINTER => a.color.ptr,
            GL_TEXTURE_COORD_ARRAY_POINTER => a.texcoord[a.client_active_unit].ptr,
            GL_EDGE_FLAG_ARRAY_POINTER => a.edge_flag.ptr,
            GL_FOG_COORD_ARRAY_POINTER => a.fog_coord.ptr,
            GL_SECONDARY_COLOR_ARRAY_POINTER => a.secondary_color.ptr,
            GL_INDEX_ARRAY_POINTER => std::ptr::null(),
            _ => return fail(os, GlError::InvalidEnum),
        };
        // SAFETY: room for one pointer, per the contract.
        unsafe { write_out(params, &[p.cast_mut()]) };
    })
}

exports! {
    glRectd,
    glRectdv,
    glRectf,
    glRectfv,
    glRecti,
    glRectiv,
    glRects,
    glRectsv,
    glInterleavedArrays,
    glDrawRangeElements,
    glMultiDrawArrays,
    glMultiDrawElements,
    glGetPointerv;
    /// EXT_vertex_array's name.
    unsafe alias glGetPointervEXT => glGetPointerv(pname: GLenum, params: *mut *mut c_void);
}
