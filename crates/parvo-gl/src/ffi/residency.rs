//! glPrioritizeTextures and glAreTexturesResident (GL 1.1 §3.8.11, GL 1.5
//! §3.8.12), and their EXT_texture_object names.

use super::{fail, gl_cmd, refuse_in_begin, with_gl};
use crate::gl::*;
use crate::GlError;

/// `n` values of `T` at `p` (none for NULL or n ≤ 0).
///
/// # Safety
/// `p` must be NULL or hold `n` values.
unsafe fn slice_of<'a, T>(p: *const T, n: GLsizei) -> &'a [T] {
    if p.is_null() || n <= 0 {
        return &[];
    }
    // SAFETY: `n` readable values, per the contract.
    unsafe { std::slice::from_raw_parts(p, n as usize) }
}

/// `glPrioritizeTextures`: GL_INVALID_VALUE for a negative `n`; zero and
/// unknown names are ignored.
///
/// # Safety
/// `textures` and `priorities` must be NULL or hold `n` values each.
#[no_mangle]
pub unsafe extern "C" fn glPrioritizeTextures(
    n: GLsizei,
    textures: *const GLuint,
    priorities: *const GLclampf,
) {
    // Read when issued: glPrioritizeTextures is compiled into display
    // lists (GL 1.5 §5.4).
    let given = (n > 0 && !textures.is_null() && !priorities.is_null()).then(|| {
        // SAFETY: `n` values each, per the contract.
        let (names, prios) = unsafe { (slice_of(textures, n), slice_of(priorities, n)) };
        (names.to_vec(), prios.to_vec())
    });
    gl_cmd(move |os| {
        if refuse_in_begin(os) {
            return;
        }
        if n < 0 {
            return fail(os, GlError::InvalidValue);
        }
        if let Some((names, prios)) = &given {
            let _ = os.gl.prioritize_textures(names, prios);
        }
    })
}

/// `glAreTexturesResident`: GL_TRUE, leaving `residences` as it is (every
/// parvo texture is resident). GL_INVALID_VALUE (and GL_FALSE) for a
/// negative `n` or a name that is zero or names no texture.
///
/// # Safety
/// `textures` must be NULL or hold `n` names; `residences` is not written.
#[no_mangle]
pub unsafe extern "C" fn glAreTexturesResident(
    n: GLsizei,
    textures: *const GLuint,
    _residences: *mut GLboolean,
) -> GLboolean {
    with_gl(GL_FALSE, |os| {
        if refuse_in_begin(os) {
            return GL_FALSE;
        }
        if n < 0 || (n > 0 && textures.is_null()) {
            fail(os, GlError::InvalidValue);
            return GL_FALSE;
        }
        // SAFETY: `n` names, per the contract.
        let names = unsafe { slice_of(textures, n) };
        match os.gl.are_textures_resident(names) {
            Ok(true) => GL_TRUE,
            _ => GL_FALSE,
        }
    })
}

exports! {
    glPrioritizeTextures,
    glAreTexturesResident;
    unsafe alias glPrioritizeTexturesEXT => glPrioritizeTextures(n: GLsizei, textures: *const GLuint, priorities: *const GLclampf);
    unsafe alias glAreTexturesResidentEXT => glAreTexturesResident(n: GLsizei, textures: *const GLuint, residences: *mut GLboolean) -> GLboolean;
}
