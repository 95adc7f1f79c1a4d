//! Shadow mapping's entry points: glCopyTexImage2D and glCopyTexSubImage2D
//! (GL 1.5 §3.8.2; ARB_depth_texture for the depth formats),
//! glPolygonOffset (GL 1.5 §3.5.5) and EXT_polygon_offset's
//! glPolygonOffsetEXT; the GL enums of the depth-texture and comparison
//! parameters (ARB_depth_texture, ARB_shadow, EXT_shadow_funcs), which
//! glTexParameter and glGetTexParameter (in `texture.rs`) decode with them.

use super::decode::{base_internal_format, GlEnum};
use super::{fail, gl_cmd, refuse_in_begin};
use crate::gl::*;
use crate::{CopyFormat, GlError, TextureTarget};
use parvo::raster::MIN_RESOLVABLE_DEPTH;
use parvo::texture::{BaseFormat, DepthPrecision, DepthTextureMode, TextureCompareMode};

impl GlEnum for TextureCompareMode {
    fn from_gl(v: GLenum) -> Option<Self> {
        match v {
            GL_NONE => Some(TextureCompareMode::None),
            GL_COMPARE_R_TO_TEXTURE => Some(TextureCompareMode::CompareRToTexture),
            _ => None,
        }
    }
    fn to_gl(self) -> GLenum {
        match self {
            TextureCompareMode::None => GL_NONE,
            TextureCompareMode::CompareRToTexture => GL_COMPARE_R_TO_TEXTURE,
        }
    }
}

impl GlEnum for DepthTextureMode {
    fn from_gl(v: GLenum) -> Option<Self> {
        match v {
            GL_LUMINANCE => Some(DepthTextureMode::Luminance),
            GL_INTENSITY => Some(DepthTextureMode::Intensity),
            GL_ALPHA => Some(DepthTextureMode::Alpha),
            _ => None,
        }
    }
    fn to_gl(self) -> GLenum {
        match self {
            DepthTextureMode::Luminance => GL_LUMINANCE,
            DepthTextureMode::Intensity => GL_INTENSITY,
            DepthTextureMode::Alpha => GL_ALPHA,
        }
    }
}

/// The precision of a depth `internalformat` (ARB_depth_texture):
/// GL_DEPTH_COMPONENT (24 bits, as the depth buffer), _16, _24, _32; `None`
/// for any other value.
pub(crate) fn depth_precision(internal: GLint) -> Option<DepthPrecision> {
    match internal as GLenum {
        GL_DEPTH_COMPONENT => Some(DepthPrecision::UNSIZED),
        GL_DEPTH_COMPONENT16 => Some(DepthPrecision::Bits16),
        GL_DEPTH_COMPONENT24 => Some(DepthPrecision::Bits24),
        GL_DEPTH_COMPONENT32 => Some(DepthPrecision::Bits32),
        _ => None,
    }
}

/// `glCopyTexImage2D`: level `level` of the texture bound to GL_TEXTURE_2D
/// (or of a face of the cube map bound to GL_TEXTURE_CUBE_MAP)
/// from the `width` x `height` rectangle at window (x, y) of the colour
/// buffer, or of the depth buffer for a depth `internalformat`
/// (ARB_depth_texture). Texels from outside the framebuffer are zero.
/// Errors: GL_INVALID_ENUM (target); GL_INVALID_VALUE (an internal format
/// not accepted, a level outside 0 ..= log2(GL_MAX_TEXTURE_SIZE), a
/// border other than 0 or 1, a negative or oversized size);
/// GL_INVALID_OPERATION for a depth format on a context without a depth
/// buffer (OSMesa depth bits 0), and inside glBegin/glEnd.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCopyTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
) {
    gl_cmd(move |os| {
        let Some(t) = super::cube::image_target(os, target) else {
            return;
        };
        let Some(base) = base_internal_format(internalformat as GLint) else {
            return fail(os, GlError::InvalidValue);
        };
        let format = match depth_precision(internalformat as GLint) {
            Some(_) if os.depth_bits == 0 => return fail(os, GlError::InvalidOperation),
            Some(p) => CopyFormat::Depth(p),
            None => CopyFormat::Color(base),
        };
        if os
            .gl
            .copy_tex_image_2d(t, level, format, x, y, width, height, border)
            .is_ok()
        {
            os.note_image(t, level as usize, internalformat as GLint);
            if t == TextureTarget::Texture2D {
                super::texture::note_generated_levels(os, level);
            }
        }
    })
}

/// `glCopyTexSubImage2D`: replaces the `width` x `height` rectangle at
/// (`xoffset`, `yoffset`) of level `level` with the framebuffer's at
/// window (x, y): depths for a depth level, colours otherwise. Errors:
/// GL_INVALID_ENUM (target); GL_INVALID_VALUE (level, a negative size, a
/// rectangle outside the level); GL_INVALID_OPERATION for a level never
/// specified, a depth level on a context without a depth buffer, and
/// inside glBegin/glEnd.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCopyTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    gl_cmd(move |os| {
        let Some(t) = super::cube::image_target(os, target) else {
            return;
        };
        let depth_level = (0..parvo::texture::MAX_LEVELS as GLint).contains(&level)
            && os
                .gl
                .bound_texture()
                .and_then(|tex| tex.level_format(level as usize))
                == Some(BaseFormat::DepthComponent);
        if depth_level && os.depth_bits == 0 {
            return fail(os, GlError::InvalidOperation);
        }
        if os
            .gl
            .copy_tex_sub_image_2d(t, level, xoffset, yoffset, x, y, width, height)
            .is_ok()
        {
            super::texture::note_generated_levels(os, level);
        }
    })
}

/// `glPolygonOffset`: the factor and units of GL 1.5 §3.5.5, applied while
/// GL_POLYGON_OFFSET_FILL is enabled (r = 2^-24 for parvo's depth buffer).
/// GL_INVALID_OPERATION inside glBegin/glEnd.
#[no_mangle]
pub extern "C" fn glPolygonOffset(factor: GLfloat, units: GLfloat) {
    gl_cmd(move |os| {
        if refuse_in_begin(os) {
            return;
        }
        let _ = os.gl.polygon_offset(factor, units);
    })
}

/// `glPolygonOffsetEXT` (EXT_polygon_offset): `bias` is a depth
/// difference itself, not a multiple of r; parvo keeps it as the units
/// `bias / r` (r = 2^-24, so exactly `bias · 2^24`), as Mesa converts it
/// with its depth buffer's r, and GL_POLYGON_OFFSET_BIAS_EXT reads back
/// units · r.
#[no_mangle]
pub extern "C" fn glPolygonOffsetEXT(factor: GLfloat, bias: GLfloat) {
    glPolygonOffset(factor, (bias as f64 / MIN_RESOLVABLE_DEPTH) as f32)
}

exports! {
    glCopyTexImage2D,
    glCopyTexSubImage2D,
    glPolygonOffset,
    glPolygonOffsetEXT,
}
