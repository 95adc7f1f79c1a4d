//! GL_PROXY_TEXTURE_2D (GL 1.5 §3.8.1, "proxy textures"): glTexImage2D
//! asking whether an image could be created, without creating it.
//!
//! A proxy level holds only the state glGetTexLevelParameter reports:
//! width, height, border, internal format and component sizes. An image
//! parvo could store sets that state; one it could not (larger than
//! GL_MAX_TEXTURE_SIZE at its level) sets it all to zero, with no error.
//! The arguments are otherwise checked as for GL_TEXTURE_2D (enums,
//! internal format, negative sizes, level and border), with the same
//! errors. GLU's gluBuild2DMipmaps asks a proxy which size fits before it
//! scales an image, so Mesa's libGLU needs this to run on parvo.

use super::binding::OsContext;
use super::decode::base_internal_format;
use super::texture::format_and_type;
use super::{fail, refuse_in_begin};
use crate::gl::*;
use crate::GlError;
use parvo::texture::object::MAX_LEVELS;
use parvo::texture::BaseFormat;
use parvo::MAX_TEXTURE_SIZE;

/// The state of one proxy level.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct ProxyLevel {
    width: GLint,
    height: GLint,
    border: GLint,
    /// The `internalformat` argument (0 after an image that does not fit).
    internal_format: GLint,
    /// Its base format (`None` after an image that does not fit).
    base: Option<BaseFormat>,
}

/// The proxy levels of GL_PROXY_TEXTURE_2D; `None` for a level never
/// specified.
pub(crate) type ProxyLevels = [Option<ProxyLevel>; MAX_LEVELS];

/// glTexImage2D(GL_PROXY_TEXTURE_2D, ...): checks the arguments as for
/// GL_TEXTURE_2D and records whether the image fits.
#[allow(clippy::too_many_arguments)]
pub(crate) fn tex_image(
    os: &mut OsContext,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
) {
    let Some((f, t)) = format_and_type(os, format, ty) else {
        return;
    };
    // GL 1.5 §3.6.4: a packed type must match the format.
    if let Err(e) = t.check_format(f) {
        return fail(os, e.into());
    }
    let Some(base) = base_internal_format(internalformat) else {
        return fail(os, GlError::InvalidValue);
    };
    if !(0..MAX_LEVELS as GLint).contains(&level) || !(0..=1).contains(&border) {
        return fail(os, GlError::InvalidValue);
    }
    if width < 2 * border || height < 2 * border {
        return fail(os, GlError::InvalidValue);
    }
    let max = (MAX_TEXTURE_SIZE >> level) as GLint + 2 * border;
    let fits = width <= max && height <= max;
    os.proxy_2d[level as usize] = Some(if fits {
        ProxyLevel {
            width,
            height,
            border,
            internal_format: internalformat,
            base: Some(base),
        }
    } else {
        ProxyLevel {
            width: 0,
            height: 0,
            border: 0,
            internal_format: 0,
            base: None,
        }
    });
}

/// glGetTexLevelParameter(GL_PROXY_TEXTURE_2D, level, pname): the proxy
/// level's state; a level never specified reports width 0 and internal
/// format 1, as a texture's does (GL 1.5 table 6.16).
pub(crate) fn level_parameter(os: &mut OsContext, level: GLint, pname: GLenum) -> Option<GLint> {
    if refuse_in_begin(os) {
        return None;
    }
    if !(0..MAX_LEVELS as GLint).contains(&level) {
        fail(os, GlError::InvalidValue);
        return None;
    }
    let p = os.proxy_2d[level as usize].unwrap_or(ProxyLevel {
        width: 0,
        height: 0,
        border: 0,
        internal_format: super::internal_format::UNSPECIFIED_INTERNAL_FORMAT,
        base: None,
    });
    use BaseFormat::*;
    let bits = |has: &[BaseFormat]| p.base.map_or(0, |b| if has.contains(&b) { 8 } else { 0 });
    Some(match pname {
        GL_TEXTURE_WIDTH => p.width,
        GL_TEXTURE_HEIGHT => p.height,
        GL_TEXTURE_BORDER => p.border,
        GL_TEXTURE_INTERNAL_FORMAT => p.internal_format,
        GL_TEXTURE_RED_SIZE | GL_TEXTURE_GREEN_SIZE | GL_TEXTURE_BLUE_SIZE => bits(&[Rgb, Rgba]),
        GL_TEXTURE_ALPHA_SIZE => bits(&[Alpha, LuminanceAlpha, Rgba]),
        GL_TEXTURE_LUMINANCE_SIZE => bits(&[Luminance, LuminanceAlpha]),
        GL_TEXTURE_INTENSITY_SIZE => bits(&[Intensity]),
        GL_TEXTURE_DEPTH_SIZE | GL_TEXTURE_COMPRESSED => 0,
        _ => {
            fail(os, GlError::InvalidEnum);
            return None;
        }
    })
}
