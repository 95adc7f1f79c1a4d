//! GL_PROXY_TEXTURE_2D (GL 1.5 §3.8.1 "Alternate image specification…",
//! proxy textures): glTexImage2D on the proxy target checks whether parvo
//! could hold the image and records its level state (or zeros), which
//! glGetTexLevelParameter reports. GLU's gluBuild2DMipmaps probes sizes
//! this way.

use super::binding::OsContext;
use super::decode::base_internal_format;
use super::{decode, fail};
use crate::gl::*;
use crate::GlError;
use parvo::texture::{BaseFormat, PixelFormat, PixelType};

/// `GL_PROXY_TEXTURE_2D`.
pub(crate) const GL_PROXY_TEXTURE_2D: GLenum = 0x8064;

/// The state of one level of the proxy texture (all zero when the last
/// glTexImage2D on it could not be held).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ProxyLevel {
    /// GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT (without the border).
    pub size: [i32; 2],
    /// GL_TEXTURE_BORDER.
    pub border: i32,
    /// GL_TEXTURE_INTERNAL_FORMAT as given.
    pub internal_format: i32,
    /// The base format (for the component sizes).
    pub base: Option<BaseFormat>,
}

/// glTexImage2D(GL_PROXY_TEXTURE_2D, …): the usual enum and value errors;
/// then a texture parvo cannot hold (a side past GL_MAX_TEXTURE_SIZE >>
/// level, a depth format with colour data) sets the level's state to zero
/// without an error.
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
    let Some(f) = decode::<PixelFormat>(os, format) else {
        return;
    };
    if decode::<PixelType>(os, ty).is_none() {
        return;
    }
    let Some(base) = base_internal_format(internalformat) else {
        return fail(os, GlError::InvalidValue);
    };
    let max_level = parvo::texture::object::MAX_LEVELS as GLint;
    if width < 0 || height < 0 || !(0..max_level).contains(&level) || !(0..=1).contains(&border) {
        return fail(os, GlError::InvalidValue);
    }
    let max = (parvo::MAX_TEXTURE_SIZE >> level) as i64;
    let (w, h) = (
        width as i64 - 2 * border as i64,
        height as i64 - 2 * border as i64,
    );
    let holds = (0..=max).contains(&w)
        && (0..=max).contains(&h)
        && ((base == BaseFormat::DepthComponent) == (f == PixelFormat::DepthComponent));
    let state = if holds {
        ProxyLevel {
            size: [w as i32, h as i32],
            border,
            internal_format: internalformat,
            base: Some(base),
        }
    } else {
        ProxyLevel::default()
    };
    let levels = &mut os.proxy_levels;
    if levels.len() <= level as usize {
        levels.resize(level as usize + 1, ProxyLevel::default());
    }
    levels[level as usize] = state;
}

/// glGetTexLevelParameter of the proxy target.
pub(crate) fn level_parameter(os: &mut OsContext, level: GLint, pname: GLenum) -> Option<GLint> {
    let max_level = parvo::texture::object::MAX_LEVELS as GLint;
    if !(0..max_level).contains(&level) {
        fail(os, GlError::InvalidValue);
        return None;
    }
    let p = os
        .proxy_levels
        .get(level as usize)
        .copied()
        .unwrap_or_default();
    let bits = |has: fn(BaseFormat) -> bool| p.base.map_or(0, |f| if has(f) { 8 } else { 0 });
    Some(match pname {
        GL_TEXTURE_WIDTH => p.size[0],
        GL_TEXTURE_HEIGHT => p.size[1],
        GL_TEXTURE_BORDER => p.border,
        GL_TEXTURE_INTERNAL_FORMAT => p.internal_format,
        GL_TEXTURE_RED_SIZE | GL_TEXTURE_GREEN_SIZE | GL_TEXTURE_BLUE_SIZE => {
            bits(|f| matches!(f, BaseFormat::Rgb | BaseFormat::Rgba))
        }
        GL_TEXTURE_ALPHA_SIZE => bits(|f| {
            matches!(
                f,
                BaseFormat::Alpha | BaseFormat::LuminanceAlpha | BaseFormat::Rgba
            )
        }),
        GL_TEXTURE_LUMINANCE_SIZE => {
            bits(|f| matches!(f, BaseFormat::Luminance | BaseFormat::LuminanceAlpha))
        }
        GL_TEXTURE_INTENSITY_SIZE => bits(|f| f == BaseFormat::Intensity),
        GL_TEXTURE_DEPTH_SIZE => {
            if p.base == Some(BaseFormat::DepthComponent) {
                24
            } else {
                0
            }
        }
        GL_TEXTURE_COMPRESSED => 0,
        _ => {
            fail(os, GlError::InvalidEnum);
            return None;
        }
    })
}
