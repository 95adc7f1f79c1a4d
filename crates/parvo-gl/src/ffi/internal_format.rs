//! The internal format each texture level was specified with, as the C
//! program gave it, for glGetTexLevelParameteriv(GL_TEXTURE_INTERNAL_FORMAT).
//!
//! GL 1.5 §3.8.1 and table 6.16: the query returns the `internalformat`
//! argument of glTexImage2D as it was passed (3, GL_RGB8, GL_LUMINANCE, ...),
//! not only its base format; Mesa does the same. The engine stores the base
//! format only (that is all sampling needs), so the C ABI remembers the
//! argument beside it. A remembered value is reported only while it still
//! names the level's base format, so a level changed behind the C ABI's back
//! (through the Rust API) reports its base format instead of a stale value.
//! Levels made by mipmap generation take the base level's value, as in GL.

use super::decode::{base_format_to_gl, base_internal_format};
use crate::gl::*;
use parvo::texture::object::MAX_LEVELS;
use parvo::texture::{CubeFace, Texture};
use std::collections::HashMap;

/// GL 1.5 table 6.16: the internal format reported for a level never
/// specified (GL 3.0 changed this to GL_RGBA, which current Mesa reports).
pub(crate) const UNSPECIFIED_INTERNAL_FORMAT: GLint = 1;

/// The `internalformat` arguments, per texture name and level (and per
/// face for a cube map).
#[derive(Debug, Default)]
pub(crate) struct InternalFormats {
    by_texture: HashMap<GLuint, [Option<GLint>; MAX_LEVELS]>,
    by_face: HashMap<(GLuint, CubeFace), [Option<GLint>; MAX_LEVELS]>,
    /// The 1D (`false`) and 3D (`true`) textures' levels, by name (name 0
    /// names a default object per target).
    by_dims: HashMap<(GLuint, bool), [Option<GLint>; MAX_LEVELS]>,
}

impl InternalFormats {
    /// Remembers that `level` of texture `name` was specified with `format`.
    pub(crate) fn record(&mut self, name: GLuint, level: usize, format: GLint) {
        if level < MAX_LEVELS {
            self.by_texture.entry(name).or_default()[level] = Some(format);
        }
    }

    /// Gives every level after `base` the base level's remembered value
    /// (after mipmap generation replaced them).
    pub(crate) fn record_generated(&mut self, name: GLuint, base: usize) {
        if let Some(levels) = self.by_texture.get_mut(&name) {
            fill_after(levels, base);
        }
    }

    /// Forgets a deleted texture.
    pub(crate) fn forget(&mut self, name: GLuint) {
        self.by_texture.remove(&name);
        self.by_dims.remove(&(name, false));
        self.by_dims.remove(&(name, true));
        for face in CubeFace::ALL {
            self.by_face.remove(&(name, face));
        }
    }

    /// [`InternalFormats::record`] for face `face` of cube map `name`.
    pub(crate) fn record_face(
        &mut self,
        name: GLuint,
        face: CubeFace,
        level: usize,
        format: GLint,
    ) {
        if level < MAX_LEVELS {
            self.by_face.entry((name, face)).or_default()[level] = Some(format);
        }
    }

    /// [`InternalFormats::record_generated`] for face `face` of cube map `name`.
    pub(crate) fn record_face_generated(&mut self, name: GLuint, face: CubeFace, base: usize) {
        if let Some(levels) = self.by_face.get_mut(&(name, face)) {
            fill_after(levels, base);
        }
    }

    /// [`InternalFormats::reported`] for face `face` of cube map `name`,
    /// whose levels are `levels`.
    pub(crate) fn reported_face(
        &self,
        name: GLuint,
        face: CubeFace,
        levels: Option<&Texture>,
        level: usize,
    ) -> GLint {
        report(self.by_face.get(&(name, face)), levels, level)
    }

    /// Remembers `format` as the internal format of `level` of the 1D
    /// (`three_d` false) or 3D texture `name`.
    pub(crate) fn record_dims(&mut self, name: GLuint, three_d: bool, level: usize, format: GLint) {
        if level < MAX_LEVELS {
            self.by_dims.entry((name, three_d)).or_default()[level] = Some(format);
        }
    }

    /// GL_TEXTURE_INTERNAL_FORMAT of `level` of the 1D or 3D texture
    /// `name`, as [`InternalFormats::reported`].
    pub(crate) fn reported_dims(
        &self,
        name: GLuint,
        three_d: bool,
        tex: Option<&Texture>,
        level: usize,
    ) -> GLint {
        report(self.by_dims.get(&(name, three_d)), tex, level)
    }

    /// GL_TEXTURE_INTERNAL_FORMAT of `level` of `tex` (named `name`): the
    /// remembered argument if it still names the level's base format, else
    /// the base format's GL name; [`UNSPECIFIED_INTERNAL_FORMAT`] for a
    /// level not specified.
    pub(crate) fn reported(&self, name: GLuint, tex: Option<&Texture>, level: usize) -> GLint {
        report(self.by_texture.get(&name), tex, level)
    }
}

/// Gives every level after `base` the base level's remembered value.
fn fill_after(levels: &mut [Option<GLint>; MAX_LEVELS], base: usize) {
    if let Some(format) = levels.get(base).copied().flatten() {
        for slot in levels.iter_mut().skip(base + 1) {
            *slot = Some(format);
        }
    }
}

/// GL_TEXTURE_INTERNAL_FORMAT of `level` of `tex` from its remembered
/// arguments `record` (see [`InternalFormats::reported`]).
fn report(
    record: Option<&[Option<GLint>; MAX_LEVELS]>,
    tex: Option<&Texture>,
    level: usize,
) -> GLint {
    let Some(base) = tex.and_then(|t| t.level_format(level)) else {
        return UNSPECIFIED_INTERNAL_FORMAT;
    };
    record
        .and_then(|levels| levels.get(level).copied().flatten())
        .filter(|&f| base_internal_format(f) == Some(base))
        .unwrap_or(base_format_to_gl(base) as GLint)
}

#[cfg(test)]
mod tests {
    use super::*;
    use parvo::texture::BaseFormat;

    // GL 1.5 table 6.16: the query returns the argument as given, the base
    // format when the record is stale, 1 for an unspecified level.
    #[test]
    fn reports_the_argument_while_it_matches_the_level() {
        let mut tex = Texture::new();
        tex.upload(0, BaseFormat::Rgb, 2, 2, None).unwrap();
        tex.upload(1, BaseFormat::Rgb, 1, 1, None).unwrap();
        let mut formats = InternalFormats::default();
        formats.record(5, 0, 3);
        assert_eq!(formats.reported(5, Some(&tex), 0), 3);
        assert_eq!(formats.reported(5, Some(&tex), 1), GL_RGB as GLint);
        formats.record_generated(5, 0);
        assert_eq!(formats.reported(5, Some(&tex), 1), 3);
        assert_eq!(formats.reported(5, Some(&tex), 2), 1);
        formats.record(5, 0, GL_LUMINANCE8 as GLint);
        assert_eq!(formats.reported(5, Some(&tex), 0), GL_RGB as GLint);
        formats.forget(5);
        assert_eq!(formats.reported(5, Some(&tex), 1), GL_RGB as GLint);
        assert_eq!(formats.reported(5, None, 0), 1);
        formats.record(5, MAX_LEVELS, 3);
    }
}
