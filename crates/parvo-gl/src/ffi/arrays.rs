//! Client-side vertex arrays (GL 1.5 §2.8): the pointers C gives to
//! glVertexPointer and friends, and reading one element out of them at draw
//! time.
//!
//! The arrays are the caller's memory, so they stay here in the C layer;
//! at glDrawArrays / glDrawElements / glArrayElement each element is read,
//! converted to floats (GL 1.5 §2.8 and table 2.6) and handed to the Rust
//! [`crate::Context`] as ordinary immediate-mode attributes. A draw
//! executed at once reads aligned GL_FLOAT arrays where they lie, without
//! a copy (`ffi/draw.rs`, `Converted`); a compiled one copies them.

use crate::gl::*;
use std::ffi::c_void;

/// How integer components become floats.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Conversion {
    /// Integers are taken as they are (vertices, texture coordinates).
    Direct,
    /// Integers map to [0, 1] or [-1, 1] per GL 1.5 table 2.6 (colours,
    /// normals).
    Normalized,
}

/// One client array: where it is and how its elements are laid out.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ArrayPointer {
    /// Components per element (1 to 4).
    pub size: i32,
    /// GL_BYTE, ..., GL_DOUBLE.
    pub ty: GLenum,
    /// Bytes between consecutive elements as given; 0 means tightly packed.
    pub stride: i32,
    /// First byte of element 0, as the caller gave it.
    pub ptr: *const c_void,
    /// Whether glEnableClientState turned the array on.
    pub enabled: bool,
    /// The buffer object bound to GL_ARRAY_BUFFER when the pointer was
    /// given (GL 1.5 §2.9.1; then `ptr` is an offset into it), 0 for
    /// client memory.
    pub buffer: GLuint,
    /// The bytes readable from `ptr` (a buffer-sourced array, once
    /// resolved for a draw: the rest of the buffer), `usize::MAX` for
    /// client memory, whose extent only the caller knows. Reads past it
    /// yield the fill values.
    pub bytes: usize,
}

impl ArrayPointer {
    /// An array in its initial state (GL 1.5 table 6.6): disabled, NULL.
    pub(crate) const fn initial(size: i32) -> ArrayPointer {
        ArrayPointer {
            size,
            ty: GL_FLOAT,
            stride: 0,
            ptr: std::ptr::null(),
            enabled: false,
            buffer: 0,
            bytes: usize::MAX,
        }
    }

    /// The stride actually used between elements, in bytes.
    pub(crate) fn effective_stride(&self) -> usize {
        if self.stride > 0 {
            self.stride as usize
        } else {
            self.size as usize * type_size(self.ty).unwrap_or(4)
        }
    }

    /// Whether the array is on and has memory to read.
    pub(crate) fn active(&self) -> bool {
        self.enabled && (self.buffer != 0 || !self.ptr.is_null())
    }

    /// Reads element `index` as (x, y, z, w), filling missing components
    /// from `fill` (GL's (0, 0, 0, 1) or a colour's alpha 1).
    ///
    /// # Safety
    /// The array must be [`active`](Self::active), and the caller's memory
    /// at `ptr + index * stride` must hold `size` components of `ty` (GL's
    /// contract for client arrays).
    pub(crate) unsafe fn read(&self, index: usize, conv: Conversion, fill: [f32; 4]) -> [f32; 4] {
        let mut out = fill;
        let Some(elem) = type_size(self.ty) else {
            return out;
        };
        let base = self.ptr as *const u8;
        let offset = index.wrapping_mul(self.effective_stride());
        let size = self.size.clamp(0, 4) as usize;
        if self.bytes != usize::MAX
            && index
                .checked_mul(self.effective_stride())
                .and_then(|o| o.checked_add(size * elem))
                .is_none_or(|end| end > self.bytes)
        {
            return out;
        }
        for (k, slot) in out
            .iter_mut()
            .enumerate()
            .take(self.size.clamp(0, 4) as usize)
        {
            // SAFETY: the caller guarantees element `index` is readable;
            // reads are unaligned since C arrays need not be aligned for
            // packed strides.
            *slot = unsafe {
                read_component(
                    base.wrapping_add(offset).wrapping_add(k * elem),
                    self.ty,
                    conv,
                )
            };
        }
        out
    }
}

/// The client array state of one context.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ClientArrays {
    /// GL_VERTEX_ARRAY.
    pub vertex: ArrayPointer,
    /// GL_NORMAL_ARRAY.
    pub normal: ArrayPointer,
    /// GL_COLOR_ARRAY.
    pub color: ArrayPointer,
    /// GL_TEXTURE_COORD_ARRAY, per texture unit.
    pub texcoord: [ArrayPointer; parvo::MAX_TEXTURE_UNITS],
    /// GL_EDGE_FLAG_ARRAY (glEdgeFlagPointer: one GLboolean per element).
    pub edge_flag: ArrayPointer,
    /// GL_TANGENT_ARRAY_PARVO (glTangentPointerPARVO, parvo extension).
    pub tangent: ArrayPointer,
    /// GL_FOG_COORDINATE_ARRAY (glFogCoordPointer: one value per element).
    pub fog_coord: ArrayPointer,
    /// GL_SECONDARY_COLOR_ARRAY (glSecondaryColorPointer: three
    /// components).
    pub secondary_color: ArrayPointer,
    /// glClientActiveTexture: the unit glTexCoordPointer and the
    /// GL_TEXTURE_COORD_ARRAY client state refer to.
    pub client_active_unit: usize,
}

impl ClientArrays {
    /// Every array, mutable.
    pub(crate) fn all_mut(&mut self) -> impl Iterator<Item = &mut ArrayPointer> {
        [
            &mut self.vertex,
            &mut self.normal,
            &mut self.color,
            &mut self.edge_flag,
            &mut self.tangent,
            &mut self.fog_coord,
            &mut self.secondary_color,
        ]
        .into_iter()
        .chain(self.texcoord.iter_mut())
    }
}

impl Default for ClientArrays {
    fn default() -> Self {
        ClientArrays {
            vertex: ArrayPointer::initial(4),
            normal: ArrayPointer::initial(3),
            color: ArrayPointer::initial(4),
            texcoord: [ArrayPointer::initial(4); parvo::MAX_TEXTURE_UNITS],
            edge_flag: ArrayPointer {
                ty: GL_UNSIGNED_BYTE,
                ..ArrayPointer::initial(1)
            },
            tangent: ArrayPointer::initial(3),
            fog_coord: ArrayPointer::initial(1),
            secondary_color: ArrayPointer::initial(3),
            client_active_unit: 0,
        }
    }
}

// SAFETY: the pointers are addresses of the caller's memory, read only
// during draw calls made while the owning context's lock is held; GL makes
// the caller keep them valid while they are in use.
unsafe impl Send for ClientArrays {}

/// Bytes per component of a GL data type, or `None` if it is not one.
pub(crate) fn type_size(ty: GLenum) -> Option<usize> {
    Some(match ty {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT => 2,
        GL_INT | GL_UNSIGNED_INT | GL_FLOAT => 4,
        GL_DOUBLE => 8,
        _ => return None,
    })
}

/// Reads one component of type `ty` at `p` and converts it to float.
///
/// # Safety
/// `p` must be readable for `type_size(ty)` bytes.
unsafe fn read_component(p: *const u8, ty: GLenum, conv: Conversion) -> f32 {
    // SAFETY (all arms): `p` is readable for the size of the type read, per
    // this function's contract; `read_unaligned` needs no alignment.
    unsafe {
        match ty {
            GL_BYTE => int_to_float(p.cast::<i8>().read_unaligned() as i64, 8, true, conv),
            GL_UNSIGNED_BYTE => int_to_float(p.read_unaligned() as i64, 8, false, conv),
            GL_SHORT => int_to_float(p.cast::<i16>().read_unaligned() as i64, 16, true, conv),
            GL_UNSIGNED_SHORT => {
                int_to_float(p.cast::<u16>().read_unaligned() as i64, 16, false, conv)
            }
            GL_INT => int_to_float(p.cast::<i32>().read_unaligned() as i64, 32, true, conv),
            GL_UNSIGNED_INT => {
                int_to_float(p.cast::<u32>().read_unaligned() as i64, 32, false, conv)
            }
            GL_FLOAT => p.cast::<f32>().read_unaligned(),
            GL_DOUBLE => p.cast::<f64>().read_unaligned() as f32,
            _ => 0.0,
        }
    }
}

/// Converts an integer component of `bits` bits: directly, or normalized
/// per GL 1.5 table 2.6 (unsigned c / (2^b − 1); signed (2c + 1) / (2^b − 1)).
pub(crate) fn int_to_float(c: i64, bits: u32, signed: bool, conv: Conversion) -> f32 {
    match conv {
        Conversion::Direct => c as f32,
        Conversion::Normalized => {
            let max = ((1u64 << bits) - 1) as f64;
            if signed {
                ((2 * c + 1) as f64 / max) as f32
            } else {
                (c as f64 / max) as f32
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // GL 1.5 table 2.6: the integer-to-float conversions.
    #[test]
    fn table_2_6_normalization() {
        let n = Conversion::Normalized;
        assert_eq!(int_to_float(255, 8, false, n), 1.0);
        assert_eq!(int_to_float(0, 8, false, n), 0.0);
        assert_eq!(int_to_float(127, 8, true, n), 1.0);
        assert_eq!(int_to_float(-128, 8, true, n), -1.0);
        assert_eq!(int_to_float(65535, 16, false, n), 1.0);
        assert_eq!(int_to_float(-32768, 16, true, n), -1.0);
        assert_eq!(int_to_float(u32::MAX as i64, 32, false, n), 1.0);
        assert_eq!(int_to_float(i32::MIN as i64, 32, true, n), -1.0);
        assert_eq!(int_to_float(-7, 32, true, Conversion::Direct), -7.0);
    }

    // GL 1.5 §2.8: stride 0 means tightly packed; missing components fill.
    #[test]
    fn reads_strided_elements() {
        let data: [i16; 6] = [1, 2, 3, 4, 5, 6];
        let arr = ArrayPointer {
            size: 2,
            ty: GL_SHORT,
            stride: 6,
            ptr: data.as_ptr().cast(),
            enabled: true,
            ..ArrayPointer::initial(2)
        };
        // SAFETY: element 1 is at byte 6, two shorts: within `data`.
        let v = unsafe { arr.read(1, Conversion::Direct, [0.0, 0.0, 0.0, 1.0]) };
        assert_eq!(v, [4.0, 5.0, 0.0, 1.0]);
        let colors: [u8; 8] = [255, 0, 51, 255, 0, 255, 0, 0];
        let c = ArrayPointer {
            size: 4,
            ty: GL_UNSIGNED_BYTE,
            stride: 0,
            ptr: colors.as_ptr().cast(),
            enabled: true,
            ..ArrayPointer::initial(4)
        };
        assert_eq!(c.effective_stride(), 4);
        // A buffer-sourced array is bounded by its store: element 1 would
        // end past 6 bytes, so it reads as the fill values.
        let bounded = ArrayPointer { bytes: 6, ..c };
        // SAFETY: element 0 lies within the 6 bytes; element 1 is refused.
        unsafe {
            assert_eq!(bounded.read(0, Conversion::Direct, [0.0; 4])[0], 255.0);
            assert_eq!(bounded.read(1, Conversion::Direct, [9.0; 4]), [9.0; 4]);
        }
        assert_eq!(c.effective_stride(), 4);
        // SAFETY: element 0 is the first four bytes of `colors`.
        let v = unsafe { c.read(0, Conversion::Normalized, [0.0, 0.0, 0.0, 1.0]) };
        assert_eq!(v, [1.0, 0.0, 0.2, 1.0]);
    }
}
