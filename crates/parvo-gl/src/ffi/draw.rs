//! Vertex arrays (GL 1.5 §2.8): the pointer commands, client state, and
//! glDrawArrays / glDrawElements / glArrayElement.
//!
//! The caller's arrays are read here, at draw time, converted to floats
//! (colours and normals normalized per GL 1.5 table 2.6) and handed to the
//! Context as plain slices, rebased so that only the elements the draw uses
//! are converted.

use super::arrays::{ArrayPointer, ClientArrays, Conversion};
use super::binding::OsContext;
use super::decode::GlEnum;
use super::{fail, refuse_in_begin, with_gl};
use crate::gl::*;
use crate::{ClientArray, GlError, VertexArrays};
use parvo::pipeline::Primitive;
use std::ffi::c_void;

/// Turns array `array` on or off (glEnableClientState).
pub(crate) fn set_client_state(os: &mut OsContext, array: GLenum, on: bool) {
    let a = &mut os.arrays;
    match array {
        GL_VERTEX_ARRAY => a.vertex.enabled = on,
        GL_NORMAL_ARRAY => a.normal.enabled = on,
        GL_COLOR_ARRAY => a.color.enabled = on,
        GL_TEXTURE_COORD_ARRAY => a.texcoord[a.client_active_unit].enabled = on,
        GL_EDGE_FLAG_ARRAY => a.edge_flag.enabled = on,
        GL_TANGENT_ARRAY_PARVO => a.tangent.enabled = on,
        GL_FOG_COORDINATE_ARRAY => a.fog_coord.enabled = on,
        GL_SECONDARY_COLOR_ARRAY => a.secondary_color.enabled = on,
        // The colour-index array does not affect RGBA rendering.
        GL_INDEX_ARRAY => os.index_array.enabled = on,
        _ => fail(os, GlError::InvalidEnum),
    }
}

/// Whether array `array` is on (`None` after GL_INVALID_ENUM).
pub(crate) fn client_state(os: &mut OsContext, array: GLenum) -> Option<bool> {
    let a = &os.arrays;
    Some(match array {
        GL_VERTEX_ARRAY => a.vertex.enabled,
        GL_NORMAL_ARRAY => a.normal.enabled,
        GL_COLOR_ARRAY => a.color.enabled,
        GL_TEXTURE_COORD_ARRAY => a.texcoord[a.client_active_unit].enabled,
        GL_EDGE_FLAG_ARRAY => a.edge_flag.enabled,
        GL_TANGENT_ARRAY_PARVO => a.tangent.enabled,
        GL_FOG_COORDINATE_ARRAY => a.fog_coord.enabled,
        GL_SECONDARY_COLOR_ARRAY => a.secondary_color.enabled,
        GL_INDEX_ARRAY => os.index_array.enabled,
        _ => {
            fail(os, GlError::InvalidEnum);
            return None;
        }
    })
}

/// `glEnableClientState`: GL_INVALID_ENUM for an unknown array.
#[no_mangle]
pub extern "C" fn glEnableClientState(array: GLenum) {
    with_gl((), |os| set_client_state(os, array, true))
}

/// `glDisableClientState`.
#[no_mangle]
pub extern "C" fn glDisableClientState(array: GLenum) {
    with_gl((), |os| set_client_state(os, array, false))
}

/// Which array a pointer command sets.
#[derive(Clone, Copy)]
pub(crate) enum Which {
    Vertex,
    Normal,
    Color,
    TexCoord,
    /// GL_TANGENT_ARRAY_PARVO.
    Tangent,
    FogCoord,
    SecondaryColor,
}

/// Validates and stores a pointer command's arguments.
pub(crate) fn set_pointer(
    os: &mut OsContext,
    which: Which,
    size: GLint,
    ty: GLenum,
    stride: GLsizei,
    ptr: *const c_void,
) {
    let (sizes, types): (&[GLint], &[GLenum]) = match which {
        Which::Vertex => (&[2, 3, 4], &[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
        Which::TexCoord => (&[1, 2, 3, 4], &[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
        Which::Normal => (&[3], &[GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
        Which::Tangent => (&[3, 4], &[GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
        Which::FogCoord => (&[1], &[GL_FLOAT, GL_DOUBLE]),
        Which::Color | Which::SecondaryColor => (
            if matches!(which, Which::Color) {
                &[3, 4]
            } else {
                &[3]
            },
            &[
                GL_BYTE,
                GL_UNSIGNED_BYTE,
                GL_SHORT,
                GL_UNSIGNED_SHORT,
                GL_INT,
                GL_UNSIGNED_INT,
                GL_FLOAT,
                GL_DOUBLE,
            ],
        ),
    };
    if !sizes.contains(&size) || stride < 0 {
        return fail(os, GlError::InvalidValue);
    }
    if !types.contains(&ty) {
        return fail(os, GlError::InvalidEnum);
    }
    let buffer = os.buffers.array_binding;
    let a = &mut os.arrays;
    let slot = match which {
        Which::Vertex => &mut a.vertex,
        Which::Normal => &mut a.normal,
        Which::Color => &mut a.color,
        Which::TexCoord => &mut a.texcoord[a.client_active_unit],
        Which::Tangent => &mut a.tangent,
        Which::FogCoord => &mut a.fog_coord,
        Which::SecondaryColor => &mut a.secondary_color,
    };
    slot.size = size;
    slot.ty = ty;
    slot.stride = stride;
    slot.ptr = ptr;
    slot.buffer = buffer;
}

/// `glVertexPointer`: size 2–4; GL_SHORT, GL_INT, GL_FLOAT or GL_DOUBLE.
/// The memory is read at draw time.
#[no_mangle]
pub extern "C" fn glVertexPointer(size: GLint, ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    with_gl((), |os| {
        set_pointer(os, Which::Vertex, size, ty, stride, ptr)
    })
}

/// `glTexCoordPointer` of the client-active unit: size 1–4.
#[no_mangle]
pub extern "C" fn glTexCoordPointer(size: GLint, ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    with_gl((), |os| {
        set_pointer(os, Which::TexCoord, size, ty, stride, ptr)
    })
}

/// `glColorPointer`: size 3 or 4; any integer type, GL_FLOAT, GL_DOUBLE.
#[no_mangle]
pub extern "C" fn glColorPointer(size: GLint, ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    with_gl((), |os| {
        set_pointer(os, Which::Color, size, ty, stride, ptr)
    })
}

/// `glFogCoordPointer` (GL 1.4; EXT_fog_coord): GL_FLOAT or GL_DOUBLE,
/// one value per element.
#[no_mangle]
pub extern "C" fn glFogCoordPointer(ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    with_gl((), |os| {
        set_pointer(os, Which::FogCoord, 1, ty, stride, ptr)
    })
}

/// `glSecondaryColorPointer` (GL 1.4; EXT_secondary_color): size 3, the
/// colour types.
#[no_mangle]
pub extern "C" fn glSecondaryColorPointer(
    size: GLint,
    ty: GLenum,
    stride: GLsizei,
    ptr: *const c_void,
) {
    with_gl((), |os| {
        set_pointer(os, Which::SecondaryColor, size, ty, stride, ptr)
    })
}

/// `glNormalPointer`: GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT or GL_DOUBLE.
#[no_mangle]
pub extern "C" fn glNormalPointer(ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    with_gl((), |os| set_pointer(os, Which::Normal, 3, ty, stride, ptr))
}

/// `glTangentPointerPARVO` (parvo extension): the tangent array, size 3
/// (w = 1) or 4; GL_BYTE, GL_SHORT, GL_INT (normalized, as normals are),
/// GL_FLOAT or GL_DOUBLE. GL_TANGENT_ARRAY_PARVO turns it on.
#[no_mangle]
pub extern "C" fn glTangentPointerPARVO(
    size: GLint,
    ty: GLenum,
    stride: GLsizei,
    ptr: *const c_void,
) {
    with_gl((), |os| {
        set_pointer(os, Which::Tangent, size, ty, stride, ptr)
    })
}

/// Converts elements `first .. first + count` of an active array to
/// tightly packed floats in `out`; `false` when memory for them cannot be
/// had.
///
/// # Safety
/// Those elements must be readable (GL's contract for client arrays).
unsafe fn convert(
    arr: &ArrayPointer,
    first: usize,
    count: usize,
    conv: Conversion,
    out: &mut Vec<f32>,
) -> bool {
    let size = arr.size as usize;
    out.clear();
    let Some(len) = count.checked_mul(size) else {
        return false;
    };
    if out.try_reserve(len).is_err() {
        return false;
    }
    for i in first..first + count {
        // SAFETY: element i is readable, per the contract.
        let v = unsafe { arr.read(i, conv, [0.0, 0.0, 0.0, 1.0]) };
        out.extend_from_slice(&v[..size]);
    }
    true
}

/// The enabled arrays' elements of a draw, converted to floats: for each
/// array (vertex, normal, colour, then the texture units' coordinates) its
/// size when enabled, and its data. Kept in the context between draws, so
/// that the buffers are reused.
#[derive(Default)]
pub(crate) struct Converted {
    size: [Option<usize>; ARRAYS],
    data: [Vec<f32>; ARRAYS],
    /// The arrays read where they are rather than converted, when
    /// `in_place` allowed it.
    borrowed: [Option<Borrowed>; ARRAYS],
    /// Whether [`Converted::fill`] may leave GL_FLOAT arrays of the
    /// caller's memory where they are (a draw executed now; never a
    /// compiled one, which must copy).
    in_place: bool,
    /// The draw's indices, widened to u32 (glDrawElements).
    indices: Vec<u32>,
    /// The smallest and largest of `indices` (after rebasing).
    span: (u32, u32),
}

/// A GL_FLOAT array read in the caller's memory: `len` floats from
/// address `ptr`, element i at `i * stride` (an address rather than a
/// pointer: the context is `Send`, and the view never outlives the draw).
#[derive(Clone, Copy)]
struct Borrowed {
    ptr: usize,
    len: usize,
    stride: usize,
}

/// The caller's floats of elements `first .. first + count` of `arr`
/// where they lie, when the draw can read them there: a GL_FLOAT array in
/// client memory (or wholly inside its buffer), aligned for f32, with a
/// stride of whole floats.
fn borrowable(arr: &ArrayPointer, first: usize, count: usize) -> Option<Borrowed> {
    if arr.ty != GL_FLOAT || arr.ptr.is_null() || count == 0 || !(1..=4).contains(&arr.size) {
        return None;
    }
    let stride = arr.effective_stride();
    let size = arr.size as usize;
    if !stride.is_multiple_of(4) || !(arr.ptr as usize).is_multiple_of(4) {
        return None;
    }
    let start = first.checked_mul(stride)?;
    let span = (count - 1).checked_mul(stride)?.checked_add(4 * size)?;
    let end = start.checked_add(span)?;
    if arr.bytes != usize::MAX && end > arr.bytes {
        return None;
    }
    // The address arithmetic must not wrap either.
    (arr.ptr as usize).checked_add(end)?;
    Some(Borrowed {
        ptr: arr.ptr as usize + start,
        len: span / 4,
        stride: stride / 4,
    })
}

impl Converted {
    /// Converts the enabled arrays' elements `first .. first + count`;
    /// `false` when memory for them cannot be had.
    ///
    /// # Safety
    /// The enabled arrays' elements `first .. first + count` must be readable.
    unsafe fn fill(&mut self, arrays: &ClientArrays, first: usize, count: usize) -> bool {
        for (k, (arr, conv)) in arrays_in_order(arrays).into_iter().enumerate() {
            self.size[k] = None;
            self.borrowed[k] = None;
            if !arr.active() {
                continue;
            }
            if self.in_place {
                if let Some(b) = borrowable(arr, first, count) {
                    self.borrowed[k] = Some(b);
                    self.size[k] = Some(arr.size as usize);
                    continue;
                }
            }
            // SAFETY: the array is active and its elements in range are
            // readable, per this function's contract.
            if !unsafe { convert(arr, first, count, conv, &mut self.data[k]) } {
                return false;
            }
            self.size[k] = Some(arr.size as usize);
        }
        true
    }

    /// The arrays as the Context takes them.
    ///
    /// # Safety
    /// When the last [`Converted::fill`] ran `in_place`, the caller's
    /// memory it read must still be readable (the draw that filled it is
    /// still executing).
    unsafe fn arrays(&self) -> VertexArrays<'_> {
        let view = |k: usize| {
            self.size[k].map(|size| match self.borrowed[k] {
                Some(b) => ClientArray {
                    size,
                    stride: b.stride,
                    // SAFETY: `borrowable` checked that the `len` floats
                    // from `ptr` are elements of the draw (readable, per
                    // the draw's contract, or inside the buffer), aligned;
                    // the caller guarantees they still are.
                    data: unsafe { std::slice::from_raw_parts(b.ptr as *const f32, b.len) },
                },
                None => ClientArray {
                    size,
                    stride: 0,
                    data: &self.data[k],
                },
            })
        };
        VertexArrays {
            vertex: view(0),
            normal: view(1),
            color: view(2),
            texcoord: std::array::from_fn(|u| view(3 + u)),
            edge_flag: view(EDGE_FLAGS),
            tangent: view(TANGENTS),
            fog_coord: view(FOG_COORDS),
            secondary_color: view(SECONDARY_COLORS),
        }
    }
}

/// How many arrays [`Converted`] holds: vertex, normal, colour, the
/// units' coordinates, the edge flags, the fog coordinates, the secondary
/// colours, the tangents.
const ARRAYS: usize = 7 + parvo::MAX_TEXTURE_UNITS;

/// The edge flags' place among them.
const EDGE_FLAGS: usize = 3 + parvo::MAX_TEXTURE_UNITS;
/// The fog coordinates' place.
const FOG_COORDS: usize = EDGE_FLAGS + 1;
/// The secondary colours' place.
const SECONDARY_COLORS: usize = EDGE_FLAGS + 2;

/// The tangents' place.
const TANGENTS: usize = EDGE_FLAGS + 3;

/// The client arrays in [`Converted`]'s order, with their conversions.
fn arrays_in_order(a: &super::arrays::ClientArrays) -> [(&ArrayPointer, Conversion); ARRAYS] {
    std::array::from_fn(|k| match k {
        0 => (&a.vertex, Conversion::Direct),
        1 => (&a.normal, Conversion::Normalized),
        2 => (&a.color, Conversion::Normalized),
        EDGE_FLAGS => (&a.edge_flag, Conversion::Direct),
        TANGENTS => (&a.tangent, Conversion::Normalized),
        FOG_COORDS => (&a.fog_coord, Conversion::Direct),
        SECONDARY_COLORS => (&a.secondary_color, Conversion::Normalized),
        _ => (&a.texcoord[k - 3], Conversion::Direct),
    })
}

/// The primitive of a draw mode, `Err` for an unknown mode.
fn draw_mode(mode: GLenum) -> Result<Option<Primitive>, GlError> {
    Primitive::from_gl(mode)
        .map(Some)
        .ok_or(GlError::InvalidEnum)
}

/// `glDrawArrays`: elements `first .. first + count` of the enabled
/// arrays. GL_INVALID_ENUM for an unknown mode, GL_INVALID_VALUE for a
/// negative `first` or `count`, GL_INVALID_OPERATION inside glBegin.
///
/// # Safety
/// The enabled arrays must hold those elements.
#[no_mangle]
pub unsafe extern "C" fn glDrawArrays(mode: GLenum, first: GLint, count: GLsizei) {
    super::lists::client_cmd(
        // SAFETY: the caller guarantees the enabled arrays hold elements
        // first .. first + count.
        |os| unsafe { draw_arrays(os, mode, first, count) },
        |os| {
            // The elements are read now, when the command is compiled.
            let mut snap = Converted::default();
            let valid = draw_mode(mode).is_ok() && first >= 0 && count > 0;
            let arrays = super::buffers::resolve(os);
            // SAFETY: as above.
            let ok = valid
                && arrays.as_ref().is_ok_and(|a| {
                    a.vertex.active() && unsafe { snap.fill(a, first as usize, count as usize) }
                });
            let refused = arrays.err();
            move |os: &mut OsContext| {
                if let Some(prim) = draw_checks(os, mode, first.min(count)) {
                    if let Some(e) = refused {
                        return fail(os, e);
                    }
                    // SAFETY: a compiled draw copies its arrays (`snap` is
                    // never filled in place).
                    let arrays = unsafe { snap.arrays() };
                    if ok && os.gl.draw_arrays(prim, 0, count, &arrays).is_ok() {
                        os.dirty = true;
                    }
                }
            }
        },
    )
}

/// The checks every array draw makes when executed: GL_INVALID_OPERATION
/// inside glBegin, GL_INVALID_ENUM for an unknown mode, GL_INVALID_VALUE
/// for a negative `n`; the primitive to draw, if any.
fn draw_checks(os: &mut OsContext, mode: GLenum, n: GLsizei) -> Option<Primitive> {
    if refuse_in_begin(os) {
        return None;
    }
    let prim = match draw_mode(mode) {
        Ok(p) => p,
        Err(e) => {
            fail(os, e);
            return None;
        }
    };
    if n < 0 {
        fail(os, GlError::InvalidValue);
        return None;
    }
    prim
}

/// glDrawArrays executed on the caller's arrays.
///
/// # Safety
/// The enabled arrays must hold elements `first .. first + count`.
unsafe fn draw_arrays(os: &mut OsContext, mode: GLenum, first: GLint, count: GLsizei) {
    let Some(prim) = draw_checks(os, mode, first.min(count)) else {
        return;
    };
    let arrays = match super::buffers::resolve(os) {
        Ok(a) => a,
        Err(e) => return fail(os, e),
    };
    if count == 0 || !arrays.vertex.active() {
        return;
    }
    let mut conv = std::mem::take(&mut os.converted);
    conv.in_place = true;
    // SAFETY: the caller guarantees the enabled arrays hold elements
    // first .. first + count.
    if !unsafe { conv.fill(&arrays, first as usize, count as usize) } {
        os.converted = conv;
        return fail(os, GlError::OutOfMemory);
    }
    // SAFETY: the arrays filled in place are the caller's, readable for
    // the whole of this call.
    if os
        .gl
        .draw_arrays(prim, 0, count, &unsafe { conv.arrays() })
        .is_ok()
    {
        os.dirty = true;
    }
    os.converted = conv;
}

/// Reads `count` indices of type `ty` from `indices` into `out`; `false`
/// when memory for them cannot be had.
///
/// # Safety
/// `indices` must point to `count` readable indices of `ty`.
unsafe fn read_indices(
    ty: GLenum,
    count: usize,
    indices: *const c_void,
    out: &mut Vec<u32>,
) -> Option<(u32, u32)> {
    out.clear();
    out.try_reserve(count).ok()?;
    // One loop per type (the type's test out of the loop), the smallest
    // and largest index found on the way.
    let (mut lo, mut hi) = (u32::MAX, 0);
    let mut seen = |i: u32| {
        lo = lo.min(i);
        hi = hi.max(i);
        i
    };
    match ty {
        GL_UNSIGNED_BYTE => {
            let p = indices.cast::<u8>();
            // SAFETY: index i of `count` is readable, per the contract.
            out.extend((0..count).map(|i| seen(unsafe { p.add(i).read() } as u32)));
        }
        GL_UNSIGNED_SHORT => {
            let p = indices.cast::<u16>();
            // SAFETY: as above; the read is unaligned-safe.
            out.extend((0..count).map(|i| seen(unsafe { p.add(i).read_unaligned() } as u32)));
        }
        _ => {
            let p = indices.cast::<u32>();
            // SAFETY: as above.
            out.extend((0..count).map(|i| seen(unsafe { p.add(i).read_unaligned() })));
        }
    }
    Some((lo, hi))
}

/// `glDrawElements`: the elements named by `count` indices of type
/// GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT or GL_UNSIGNED_INT (else
/// GL_INVALID_ENUM). GL_INVALID_VALUE for a negative count. NULL `indices`
/// draws nothing (parvo has no buffer objects).
///
/// # Safety
/// `indices` must be NULL or hold `count` indices, and the enabled arrays
/// must hold every element they name.
#[no_mangle]
pub unsafe extern "C" fn glDrawElements(
    mode: GLenum,
    count: GLsizei,
    ty: GLenum,
    indices: *const c_void,
) {
    let indices = SendPtr(indices);
    super::lists::client_cmd(
        // SAFETY: forwarded contract.
        |os| unsafe { draw_elements(os, mode, count, ty, indices.0) },
        |os| {
            // The indices and the elements they name are read now.
            let mut snap = Converted::default();
            let valid = draw_mode(mode).is_ok() && count > 0 && index_type(ty);
            let sources = element_sources(os, ty, count, indices.0);
            // SAFETY: forwarded contract.
            let ok = valid
                && sources.as_ref().is_ok_and(|(a, idx)| {
                    !idx.is_null()
                        && a.vertex.active()
                        && unsafe { snap.fill_indexed(a, ty, count as usize, *idx) }
                });
            let refused = sources.err().filter(|_| valid);
            move |os: &mut OsContext| {
                let Some(prim) = element_checks(os, mode, count, ty) else {
                    return;
                };
                if let Some(e) = refused {
                    return fail(os, e);
                }
                // SAFETY: a compiled draw copies its arrays (`snap` is never
                // filled in place).
                let arrays = unsafe { snap.arrays() };
                if ok
                    && os
                        .gl
                        .draw_elements_spanning(prim, &snap.indices, snap.span, &arrays)
                        .is_ok()
                {
                    os.dirty = true;
                }
            }
        },
    )
}

/// A pointer carried into a closure that runs at once, on this thread.
#[derive(Clone, Copy)]
struct SendPtr(*const c_void);

/// Whether `ty` is an index type of glDrawElements.
fn index_type(ty: GLenum) -> bool {
    matches!(ty, GL_UNSIGNED_BYTE | GL_UNSIGNED_SHORT | GL_UNSIGNED_INT)
}

/// glDrawElements' checks when executed (those of [`draw_checks`] and
/// GL_INVALID_ENUM for an index type).
fn element_checks(
    os: &mut OsContext,
    mode: GLenum,
    count: GLsizei,
    ty: GLenum,
) -> Option<Primitive> {
    if refuse_in_begin(os) {
        return None;
    }
    if let Err(e) = draw_mode(mode) {
        fail(os, e);
        return None;
    }
    if !index_type(ty) {
        fail(os, GlError::InvalidEnum);
        return None;
    }
    draw_checks(os, mode, count)
}

impl Converted {
    /// Reads `count` indices of `ty` and converts the elements they span,
    /// the indices rebased to the first; `false` when memory cannot be had.
    ///
    /// # Safety
    /// `indices` must hold `count` indices, and the enabled arrays every
    /// element they name.
    unsafe fn fill_indexed(
        &mut self,
        arrays: &ClientArrays,
        ty: GLenum,
        count: usize,
        indices: *const c_void,
    ) -> bool {
        let mut idx = std::mem::take(&mut self.indices);
        // SAFETY: `indices` holds `count` indices of `ty`, per the contract.
        let span = unsafe { read_indices(ty, count, indices, &mut idx) };
        let ok = span.is_some_and(|(lo, hi)| {
            let lo = lo.min(hi);
            if lo != 0 {
                for i in &mut idx {
                    *i -= lo;
                }
            }
            self.span = (0, hi - lo);
            // SAFETY: every indexed element is readable, per the contract;
            // lo ..= hi spans exactly the indexed range.
            unsafe { self.fill(arrays, lo as usize, (hi - lo) as usize + 1) }
        });
        self.indices = idx;
        ok
    }
}

/// The arrays and the indices' memory of an element draw, resolved
/// through the bound buffer objects.
fn element_sources(
    os: &OsContext,
    ty: GLenum,
    count: GLsizei,
    indices: *const c_void,
) -> Result<(ClientArrays, *const c_void), GlError> {
    let arrays = super::buffers::resolve(os)?;
    let indices = super::buffers::resolve_indices(os, ty, count.max(0) as usize, indices)?;
    Ok((arrays, indices))
}

/// glDrawElements executed on the caller's indices and arrays.
///
/// # Safety
/// As [`glDrawElements`].
unsafe fn draw_elements(
    os: &mut OsContext,
    mode: GLenum,
    count: GLsizei,
    ty: GLenum,
    indices: *const c_void,
) {
    let Some(prim) = element_checks(os, mode, count, ty) else {
        return;
    };
    if count == 0 {
        return;
    }
    let (arrays, indices) = match element_sources(os, ty, count, indices) {
        Ok(s) => s,
        Err(e) => return fail(os, e),
    };
    if indices.is_null() || !arrays.vertex.active() {
        return;
    }
    let mut conv = std::mem::take(&mut os.converted);
    conv.in_place = true;
    // SAFETY: forwarded contract.
    if !unsafe { conv.fill_indexed(&arrays, ty, count as usize, indices) } {
        os.converted = conv;
        return fail(os, GlError::OutOfMemory);
    }
    // SAFETY: the arrays filled in place are the caller's, readable for
    // the whole of this call.
    let views = unsafe { conv.arrays() };
    if os
        .gl
        .draw_elements_spanning(prim, &conv.indices, conv.span, &views)
        .is_ok()
    {
        os.dirty = true;
    }
    os.converted = conv;
}

/// `glArrayElement`: element `i` of each enabled array becomes the current
/// attribute, and the vertex array's element a vertex (GL 1.5 §2.8).
///
/// # Safety
/// The enabled arrays must hold element `i`.
#[no_mangle]
pub unsafe extern "C" fn glArrayElement(i: GLint) {
    super::lists::client_cmd(
        |os| {
            if i < 0 {
                return fail(os, GlError::InvalidValue);
            }
            let arrays = match super::buffers::resolve(os) {
                Ok(a) => a,
                Err(e) => return fail(os, e),
            };
            // SAFETY: the caller guarantees the enabled arrays hold element i.
            unsafe { read_element(&arrays, i as usize) }.apply(os)
        },
        |os| {
            // The element is read now, when the command is compiled.
            // SAFETY: as above.
            let e = match super::buffers::resolve(os) {
                Ok(a) if i >= 0 => Ok(unsafe { read_element(&a, i as usize) }),
                Ok(_) => Err(GlError::InvalidValue),
                Err(e) => Err(e),
            };
            move |os: &mut OsContext| match &e {
                Ok(e) => e.apply(os),
                Err(err) => fail(os, *err),
            }
        },
    )
}

/// Element `i` of each enabled array, read and converted.
#[derive(Clone, Copy, Default)]
struct Element {
    normal: Option<[f32; 4]>,
    color: Option<[f32; 4]>,
    texcoord: [Option<[f32; 4]>; parvo::MAX_TEXTURE_UNITS],
    tangent: Option<[f32; 4]>,
    edge_flag: Option<[f32; 4]>,
    fog_coord: Option<[f32; 4]>,
    secondary_color: Option<[f32; 4]>,
    vertex: Option<[f32; 4]>,
}

/// Reads element `i` of the enabled arrays.
///
/// # Safety
/// The enabled arrays must hold element `i`.
unsafe fn read_element(a: &ClientArrays, i: usize) -> Element {
    let fill = [0.0, 0.0, 0.0, 1.0];
    // SAFETY: each array read is active, and the caller guarantees it
    // holds element i.
    let read = |arr: &ArrayPointer, conv| arr.active().then(|| unsafe { arr.read(i, conv, fill) });
    Element {
        normal: read(&a.normal, Conversion::Normalized),
        color: read(&a.color, Conversion::Normalized),
        texcoord: std::array::from_fn(|u| read(&a.texcoord[u], Conversion::Direct)),
        tangent: read(&a.tangent, Conversion::Normalized),
        edge_flag: read(&a.edge_flag, Conversion::Direct),
        fog_coord: read(&a.fog_coord, Conversion::Direct),
        secondary_color: read(&a.secondary_color, Conversion::Normalized),
        vertex: read(&a.vertex, Conversion::Direct),
    }
}

impl Element {
    /// Makes the element's attributes current, then its vertex a vertex
    /// (GL 1.5 §2.8).
    fn apply(&self, os: &mut OsContext) {
        if let Some(n) = self.normal {
            os.gl.normal3f(n[0], n[1], n[2]);
        }
        if let Some(c) = self.color {
            os.gl.color4f(c[0], c[1], c[2], c[3]);
        }
        for (u, t) in self.texcoord.iter().enumerate() {
            if let Some(t) = t {
                let _ = os.gl.multi_tex_coord4f(u, t[0], t[1], t[2], t[3]);
            }
        }
        if let Some(t) = self.tangent {
            os.gl.tangent4f(t[0], t[1], t[2], t[3]);
        }
        if let Some(f) = self.edge_flag {
            os.gl.edge_flag(f[0] != 0.0);
        }
        if let Some(f) = self.fog_coord {
            os.gl.fog_coord(f[0]);
        }
        if let Some(c) = self.secondary_color {
            os.gl.secondary_color3f(c[0], c[1], c[2]);
        }
        if let Some(v) = self.vertex {
            os.gl.vertex4f(v[0], v[1], v[2], v[3]);
        }
    }
}

exports! {
    glEnableClientState,
    glDisableClientState,
    glVertexPointer,
    glTexCoordPointer,
    glColorPointer,
    glNormalPointer,
    glTangentPointerPARVO,
    glDrawArrays,
    glDrawElements,
    glArrayElement,
    glFogCoordPointer,
    glSecondaryColorPointer;
    alias glFogCoordPointerEXT => glFogCoordPointer(ty: GLenum, stride: GLsizei, ptr: *const c_void);
    alias glSecondaryColorPointerEXT => glSecondaryColorPointer(size: GLint, ty: GLenum, stride: GLsizei, ptr: *const c_void);
}
