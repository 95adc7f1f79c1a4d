//! Cube maps in the C ABI (ARB_texture_cube_map, EXT_texture_cube_map —
//! the same values — and ARB_seamless_cube_map): the texture targets the
//! texture entry points take, and the names the C side keeps per face.
//!
//! No new entry point: glBindTexture, glTexParameter*, glGetTexParameter*
//! and glGenerateMipmap take GL_TEXTURE_CUBE_MAP; glTexImage2D,
//! glTexSubImage2D, glGetTexLevelParameter* and gluBuild2DMipmaps take the
//! six face targets GL_TEXTURE_CUBE_MAP_POSITIVE_X … NEGATIVE_Z; glEnable
//! takes GL_TEXTURE_CUBE_MAP (per unit) and GL_TEXTURE_CUBE_MAP_SEAMLESS;
//! glGet takes GL_TEXTURE_BINDING_CUBE_MAP and GL_MAX_CUBE_MAP_TEXTURE_SIZE.
//! A target of the wrong kind (a face where an object is meant or the
//! reverse) is GL_INVALID_ENUM, as an unknown one is; GL_PROXY_TEXTURE_CUBE_MAP
//! is `ffi/proxy.rs`'s.

use super::binding::OsContext;
use super::{fail, refuse_in_begin};
use crate::gl::*;
use crate::{GlError, TextureTarget};
use parvo::texture::CubeFace;

/// The face of a face target, `None` for any other value.
pub(crate) fn face_of(target: GLenum) -> Option<CubeFace> {
    match target {
        GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z => {
            CubeFace::from_index((target - GL_TEXTURE_CUBE_MAP_POSITIVE_X) as usize)
        }
        _ => None,
    }
}

/// Any texture target: GL_TEXTURE_1D, _2D, _3D, GL_TEXTURE_CUBE_MAP or a
/// face.
fn any_target(target: GLenum) -> Option<TextureTarget> {
    match target {
        GL_TEXTURE_1D => Some(TextureTarget::Texture1D),
        GL_TEXTURE_2D => Some(TextureTarget::Texture2D),
        GL_TEXTURE_3D => Some(TextureTarget::Texture3D),
        GL_TEXTURE_CUBE_MAP => Some(TextureTarget::CubeMap),
        _ => face_of(target).map(TextureTarget::CubeMapFace),
    }
}

/// An object target (GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP) of a command not
/// allowed inside glBegin/glEnd: GL_INVALID_OPERATION there, else
/// GL_INVALID_ENUM for any other value.
pub(crate) fn object_target(os: &mut OsContext, target: GLenum) -> Option<TextureTarget> {
    checked(os, target, |t| !matches!(t, TextureTarget::CubeMapFace(_)))
}

/// An image target (GL_TEXTURE_2D, the six faces), as [`object_target`].
pub(crate) fn image_target(os: &mut OsContext, target: GLenum) -> Option<TextureTarget> {
    checked(os, target, |t| t != TextureTarget::CubeMap)
}

fn checked(
    os: &mut OsContext,
    target: GLenum,
    allowed: impl Fn(TextureTarget) -> bool,
) -> Option<TextureTarget> {
    if refuse_in_begin(os) {
        return None;
    }
    match any_target(target).filter(|&t| allowed(t)) {
        Some(t) => Some(t),
        None => {
            fail(os, GlError::InvalidEnum);
            None
        }
    }
}

impl OsContext {
    /// The name of the texture bound to GL_TEXTURE_CUBE_MAP on the active
    /// unit.
    pub(crate) fn bound_cube_name(&self) -> GLuint {
        let s = self.gl.state();
        s.units[s.active_unit].cube_binding
    }

    /// After glTexImage2D (or gluBuild2DMipmaps) specified `level` of
    /// image target `target` with `internalformat`: remembered for
    /// glGetTexLevelParameter, with the levels GL_GENERATE_MIPMAP then
    /// regenerated.
    pub(crate) fn note_image(
        &mut self,
        target: TextureTarget,
        level: usize,
        internalformat: GLint,
    ) {
        let TextureTarget::CubeMapFace(face) = target else {
            let name = self.bound_texture_name();
            self.internal_formats.record(name, level, internalformat);
            return;
        };
        let name = self.bound_cube_name();
        self.internal_formats
            .record_face(name, face, level, internalformat);
        self.note_generated_face_levels(face, level);
    }

    /// After a change to `level` of face `face`: the levels GL_GENERATE_MIPMAP
    /// regenerated take the base level's internal format.
    pub(crate) fn note_generated_face_levels(&mut self, face: CubeFace, level: usize) {
        let Some(tex) = self.gl.bound_cube_map() else {
            return;
        };
        let base = tex.sampler.base_level as usize;
        if tex.generation.auto && level == base {
            let name = self.bound_cube_name();
            self.internal_formats
                .record_face_generated(name, face, base);
        }
    }

    /// After glGenerateMipmap(GL_TEXTURE_CUBE_MAP): every face's generated
    /// levels take its base level's internal format.
    pub(crate) fn note_generated_cube(&mut self) {
        let Some(tex) = self.gl.bound_cube_map() else {
            return;
        };
        let base = tex.sampler.base_level as usize;
        let name = self.bound_cube_name();
        for face in CubeFace::ALL {
            self.internal_formats
                .record_face_generated(name, face, base);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn face_targets_round_trip() {
        for face in CubeFace::ALL {
            let target = GL_TEXTURE_CUBE_MAP_POSITIVE_X + face.index() as GLenum;
            assert_eq!(face_of(target), Some(face));
        }
        assert_eq!(face_of(GL_TEXTURE_CUBE_MAP), None);
        assert_eq!(face_of(GL_PROXY_TEXTURE_CUBE_MAP), None);
        assert_eq!(face_of(0x851A), Some(CubeFace::NegativeZ));
        assert_eq!(
            any_target(GL_TEXTURE_CUBE_MAP),
            Some(TextureTarget::CubeMap)
        );
        assert_eq!(any_target(GL_TEXTURE_3D), Some(TextureTarget::Texture3D));
        assert_eq!(any_target(GL_PROXY_TEXTURE_3D), None);
    }
}
