//! Texture entry points (GL 1.5 §3.8, §3.13): texture objects, images,
//! parameters and the texture environment.

use super::binding::OsContext;
use super::decode::{base_internal_format, GlEnum};
use super::pixels::client_image_bytes;
use super::{decode, fail, gl_cmd, refuse_in_begin, with_gl, write_out};
use crate::gl::*;
use crate::{GlError, TexEnvParam, TexParam, TextureTarget};
use parvo::texture::{
    AreaFilter, BaseFormat, MagFilter, MinFilter, PixelFormat, PixelType, Sampler, Wrap,
};
use std::ffi::c_void;

use super::cube::{image_target, object_target};
use super::proxy::{self, Proxy};

/// `glGenTextures`: `n` unused names into `textures`. GL_INVALID_VALUE for
/// a negative `n`; NULL `textures` is ignored.
///
/// # Safety
/// `textures` must be NULL or have room for `n` names.
#[no_mangle]
pub unsafe extern "C" fn glGenTextures(n: GLsizei, textures: *mut GLuint) {
    with_gl((), |os| {
        if textures.is_null() && n > 0 {
            return;
        }
        if let Ok(names) = os.gl.gen_textures(n) {
            // SAFETY: room for `n` names, per the contract.
            unsafe { write_out(textures, &names) };
        }
    })
}

/// `glBindTexture`: GL_INVALID_ENUM for a target other than GL_TEXTURE_2D
/// and GL_TEXTURE_CUBE_MAP, GL_INVALID_OPERATION for a name created for the
/// other target.
#[no_mangle]
pub extern "C" fn glBindTexture(target: GLenum, texture: GLuint) {
    gl_cmd(move |os| {
        if let Some(t) = object_target(os, target) {
            let _ = os.gl.bind_texture(t, texture);
        }
    })
}

/// `glDeleteTextures`: GL_INVALID_VALUE for a negative `n`; NULL is ignored.
///
/// # Safety
/// `textures` must be NULL or hold `n` names.
#[no_mangle]
pub unsafe extern "C" fn glDeleteTextures(n: GLsizei, textures: *const GLuint) {
    with_gl((), |os| {
        if refuse_in_begin(os) {
            return;
        }
        if n < 0 {
            return fail(os, GlError::InvalidValue);
        }
        if textures.is_null() || n == 0 {
            return;
        }
        // SAFETY: `textures` holds `n` names, per the contract.
        let names = unsafe { std::slice::from_raw_parts(textures, n as usize) }.to_vec();
        if os.gl.delete_textures(&names).is_ok() {
            for &name in names.iter().filter(|&&name| name != 0) {
                os.internal_formats.forget(name);
            }
        }
    })
}

/// `glIsTexture`.
#[no_mangle]
pub extern "C" fn glIsTexture(texture: GLuint) -> GLboolean {
    with_gl(GL_FALSE, |os| {
        os.gl
            .is_texture(texture)
            .map_or(GL_FALSE, |b| b as GLboolean)
    })
}

/// Decodes a pixel format and type (GL_INVALID_ENUM for unknown ones).
pub(crate) fn format_and_type(
    os: &mut OsContext,
    format: GLenum,
    ty: GLenum,
) -> Option<(PixelFormat, PixelType)> {
    let f = decode::<PixelFormat>(os, format)?;
    let t = decode::<PixelType>(os, ty)?;
    Some((f, t))
}

/// `glTexImage2D`: `pixels` NULL specifies storage without data. The
/// target is GL_TEXTURE_2D or a cube map face. Errors: GL_INVALID_ENUM
/// (target, format, type), GL_INVALID_VALUE (internal format, negative or
/// oversized size, a face image that is not square, level, border),
/// GL_INVALID_OPERATION inside glBegin.
///
/// # Safety
/// `pixels` must be NULL or hold the image as the unpack modes lay it out.
#[no_mangle]
pub unsafe extern "C" fn glTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    if let Some(p) = Proxy::of(target) {
        // Proxy queries execute immediately (GL 1.5 §5.4).
        return with_gl((), |os| {
            if refuse_in_begin(os) {
                return;
            }
            match p {
                Proxy::TwoD | Proxy::CubeMap => {
                    let size = [width, height, 1];
                    proxy::tex_image(os, p, level, internalformat, size, border, format, ty);
                }
                _ => fail(os, GlError::InvalidEnum),
            }
        });
    }
    // SAFETY: NULL or the image's bytes under the unpack modes.
    unsafe {
        super::lists::pixel_cmd(
            pixels.cast(),
            move |os| image_len(os, width, height, format, ty),
            move |os, data| {
                tex_image_2d(
                    os,
                    target,
                    level,
                    internalformat,
                    width,
                    height,
                    border,
                    format,
                    ty,
                    data,
                )
            },
        )
    }
}

/// The bytes an image of `width` x `height` in `format` and `ty` occupies
/// under the unpack modes, if the arguments are valid.
fn image_len(
    os: &OsContext,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
) -> Option<usize> {
    let f = PixelFormat::from_gl(format)?;
    let t = PixelType::from_gl(ty)?;
    if width < 0 || height < 0 {
        return None;
    }
    Some(client_image_bytes(
        &os.gl.state().unpack,
        width,
        height,
        f,
        t,
    ))
}

/// glTexImage2D executed, with the caller's bytes (`None` for NULL).
#[allow(clippy::too_many_arguments)]
fn tex_image_2d(
    os: &mut OsContext,
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    data: Option<&[u8]>,
) {
    let Some(t) = image_target(os, target) else {
        return;
    };
    let Some((f, ty)) = format_and_type(os, format, ty) else {
        return;
    };
    let Some(internal) = base_internal_format(internalformat) else {
        return fail(os, GlError::InvalidValue);
    };
    if width < 0 || height < 0 {
        return fail(os, GlError::InvalidValue);
    }
    let done = match super::shadow::depth_precision(internalformat) {
        Some(p) if f == PixelFormat::DepthComponent => os
            .gl
            .tex_image_2d_depth(t, level, p, width, height, border, ty, data),
        _ => os
            .gl
            .tex_image_2d(t, level, internal, width, height, border, f, ty, data),
    };
    if done.is_ok() {
        os.note_image(t, level as usize, internalformat);
        if t == TextureTarget::Texture2D {
            note_generated_levels(os, level);
        }
    }
}

/// After a change to `level`: if GL_GENERATE_MIPMAP regenerated the levels
/// above the base (GL 1.4 §3.8.8), they take the base level's internal
/// format.
pub(crate) fn note_generated_levels(os: &mut OsContext, level: GLint) {
    let Some(tex) = os.gl.bound_texture() else {
        return;
    };
    let base = tex.sampler.base_level;
    if generate_mipmap_on(tex) && level as u32 == base {
        let name = os.bound_texture_name();
        os.internal_formats.record_generated(name, base as usize);
    }
}

/// GL_GENERATE_MIPMAP of a texture.
fn generate_mipmap_on(tex: &parvo::texture::Texture) -> bool {
    tex.generation.auto
}

/// `glTexSubImage2D`: replaces a rectangle of an existing level of
/// GL_TEXTURE_2D or a cube map face; NULL `pixels` does nothing.
///
/// # Safety
/// `pixels` must be NULL or hold the rectangle as the unpack modes lay it
/// out.
#[no_mangle]
pub unsafe extern "C" fn glTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    // SAFETY: NULL or the rectangle's bytes under the unpack modes.
    unsafe {
        super::lists::pixel_cmd(
            pixels.cast(),
            move |os| image_len(os, width, height, format, ty),
            move |os, data| {
                tex_sub_image_2d(
                    os, target, level, xoffset, yoffset, width, height, format, ty, data,
                )
            },
        )
    }
}

/// glTexSubImage2D executed, with the caller's bytes (`None` for NULL).
#[allow(clippy::too_many_arguments)]
fn tex_sub_image_2d(
    os: &mut OsContext,
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    data: Option<&[u8]>,
) {
    let Some(t) = image_target(os, target) else {
        return;
    };
    let Some((f, ty)) = format_and_type(os, format, ty) else {
        return;
    };
    if width < 0 || height < 0 {
        return fail(os, GlError::InvalidValue);
    }
    let Some(data) = data else {
        return;
    };
    if os
        .gl
        .tex_sub_image_2d(t, level, xoffset, yoffset, width, height, f, ty, data)
        .is_ok()
    {
        match t {
            TextureTarget::CubeMapFace(face) => os.note_generated_face_levels(face, level as usize),
            _ => note_generated_levels(os, level),
        }
    }
}

/// A glTexParameter / glTexEnv value as C passed it.
#[derive(Clone, Copy)]
enum Arg<'a> {
    /// An integer scalar or vector (the `i` / `iv` forms).
    Int(&'a [GLint]),
    /// A float scalar or vector (the `f` / `fv` forms).
    Float(&'a [GLfloat]),
}

impl Arg<'_> {
    /// The first value as an enum.
    fn as_enum(self) -> GLenum {
        match self {
            Arg::Int(v) => v[0] as GLenum,
            Arg::Float(v) => v[0] as GLenum,
        }
    }
    /// The first value as a float.
    fn as_float(self) -> f32 {
        match self {
            Arg::Int(v) => v[0] as f32,
            Arg::Float(v) => v[0],
        }
    }
    /// The first value as an integer (floats round to nearest).
    fn as_int(self) -> i32 {
        match self {
            Arg::Int(v) => v[0],
            Arg::Float(v) => v[0].round() as i32,
        }
    }
    /// Four colour components, or `None` for a scalar; integers map from
    /// [−2^31, 2^31 − 1] to [−1, 1] (GL 1.5 table 2.6).
    fn as_color(self) -> Option<[f32; 4]> {
        match self {
            Arg::Int(v) if v.len() >= 4 => {
                Some(std::array::from_fn(|k| super::Component::norm(v[k])))
            }
            Arg::Float(v) if v.len() >= 4 => Some([v[0], v[1], v[2], v[3]]),
            _ => None,
        }
    }
}

/// Decodes an enum-valued parameter, recording GL_INVALID_ENUM.
fn value<T: GlEnum>(os: &mut OsContext, arg: Arg) -> Option<T> {
    super::decode_any(&mut os.gl, arg.as_enum())
}

/// The glTexParameter of `pname` with `arg` (target GL_TEXTURE_2D or
/// GL_TEXTURE_CUBE_MAP).
fn tex_parameter(os: &mut OsContext, target: GLenum, pname: GLenum, arg: Arg) {
    let Some(t) = object_target(os, target) else {
        return;
    };
    let p = match pname {
        GL_TEXTURE_MIN_FILTER => value(os, arg).map(TexParam::MinFilter),
        GL_TEXTURE_MAG_FILTER => value(os, arg).map(TexParam::MagFilter),
        GL_TEXTURE_WRAP_S => value(os, arg).map(TexParam::WrapS),
        GL_TEXTURE_WRAP_T => value(os, arg).map(TexParam::WrapT),
        GL_TEXTURE_WRAP_R => value(os, arg).map(TexParam::WrapR),
        GL_TEXTURE_BORDER_COLOR => match arg.as_color() {
            Some(c) => Some(TexParam::BorderColor(c)),
            None => return fail(os, GlError::InvalidEnum),
        },
        GL_TEXTURE_MIN_LOD => Some(TexParam::MinLod(arg.as_float())),
        GL_TEXTURE_MAX_LOD => Some(TexParam::MaxLod(arg.as_float())),
        GL_TEXTURE_BASE_LEVEL => Some(TexParam::BaseLevel(arg.as_int())),
        GL_TEXTURE_MAX_LEVEL => Some(TexParam::MaxLevel(arg.as_int())),
        GL_TEXTURE_LOD_BIAS => Some(TexParam::LodBias(arg.as_float())),
        GL_TEXTURE_MAX_ANISOTROPY_EXT => Some(TexParam::MaxAnisotropy(arg.as_float())),
        GL_TEXTURE_AREA_FILTER_PARVO => match AreaFilter::from_gl(arg.as_enum()) {
            Some(f) => Some(TexParam::AreaFilter(f)),
            None => return fail(os, GlError::InvalidEnum),
        },
        // GL 1.4 §3.8.4: a boolean; any nonzero value (after rounding a
        // float to an integer, as Mesa does) is GL_TRUE.
        GL_GENERATE_MIPMAP => Some(TexParam::GenerateMipmap(arg.as_int() != 0)),
        GL_GENERATE_MIPMAP_LINEAR_LIGHT_PARVO => {
            Some(TexParam::GenerateMipmapLinearLight(arg.as_int() != 0))
        }
        GL_TEXTURE_PRIORITY => {
            let unit = &os.gl.state().units[os.gl.state().active_unit];
            let name = match t {
                TextureTarget::CubeMap => unit.cube_binding,
                _ => unit.binding,
            };
            let _ = os.gl.prioritize_textures(&[name], &[arg.as_float()]);
            None
        }
        // ARB_shadow, EXT_shadow_funcs (all eight functions), ARB_depth_texture.
        GL_TEXTURE_COMPARE_MODE => value(os, arg).map(TexParam::CompareMode),
        GL_TEXTURE_COMPARE_FUNC => value(os, arg).map(TexParam::CompareFunc),
        GL_DEPTH_TEXTURE_MODE => value(os, arg).map(TexParam::DepthTextureMode),
        _ => return fail(os, GlError::InvalidEnum),
    };
    if let Some(p) = p {
        let _ = os.gl.tex_parameter(t, p);
    }
}

/// `glGenerateMipmap` (ARB_framebuffer_object, GL 3.0 §3.8.8): replaces
/// levels base + 1 ..= q of the texture bound to `target` by box-filter
/// reductions of the base level, for any size; for GL_TEXTURE_CUBE_MAP,
/// every face's. Errors: GL_INVALID_ENUM for a target other than
/// GL_TEXTURE_2D and GL_TEXTURE_CUBE_MAP, GL_INVALID_OPERATION if the base
/// level is not specified (for a cube map: if the six base levels are not
/// cube complete) or inside glBegin/glEnd.
#[no_mangle]
pub extern "C" fn glGenerateMipmap(target: GLenum) {
    gl_cmd(move |os| {
        let Some(t) = object_target(os, target) else {
            return;
        };
        if t == TextureTarget::CubeMap {
            if os.gl.generate_mipmap(t).is_ok() {
                os.note_generated_cube();
            }
            return;
        }
        if os.gl.generate_mipmap(t).is_ok() {
            let name = os.bound_texture_name();
            let base = os.gl.bound_texture().map_or(0, |t| t.sampler.base_level);
            os.internal_formats.record_generated(name, base as usize);
        }
    })
}

/// Defines the four glTexParameter-shaped entry points.
macro_rules! param_fns {
    ($f:ident, $i:ident, $fv:ident, $iv:ident, $apply:ident, $what:literal) => {
        #[doc = concat!("`", stringify!($i), "`: ", $what, " with an integer.")]
        #[no_mangle]
        pub extern "C" fn $i(target: GLenum, pname: GLenum, param: GLint) {
            gl_cmd(move |os| $apply(os, target, pname, Arg::Int(&[param])))
        }

        #[doc = concat!("`", stringify!($f), "`: ", $what, " with a float.")]
        #[no_mangle]
        pub extern "C" fn $f(target: GLenum, pname: GLenum, param: GLfloat) {
            gl_cmd(move |os| $apply(os, target, pname, Arg::Float(&[param])))
        }

        #[doc = concat!("`", stringify!($iv), "`: ", $what, " with integers (4 for a colour). NULL is ignored.")]
        ///
        /// # Safety
        /// `params` must be NULL or hold the parameter's values.
        #[no_mangle]
        pub unsafe extern "C" fn $iv(target: GLenum, pname: GLenum, params: *const GLint) {
            if params.is_null() {
                return;
            }
            let n = vector_len(pname);
            // SAFETY: `params` holds the parameter's `n` values, per the contract.
            let v = unsafe { std::slice::from_raw_parts(params, n) };
            gl_cmd(move |os| $apply(os, target, pname, Arg::Int(v)))
        }

        #[doc = concat!("`", stringify!($fv), "`: ", $what, " with floats (4 for a colour). NULL is ignored.")]
        ///
        /// # Safety
        /// `params` must be NULL or hold the parameter's values.
        #[no_mangle]
        pub unsafe extern "C" fn $fv(target: GLenum, pname: GLenum, params: *const GLfloat) {
            if params.is_null() {
                return;
            }
            let n = vector_len(pname);
            // SAFETY: `params` holds the parameter's `n` values, per the contract.
            let v = unsafe { std::slice::from_raw_parts(params, n) };
            gl_cmd(move |os| $apply(os, target, pname, Arg::Float(v)))
        }
    };
}

/// How many values a vector-form parameter has: 4 for colours, else 1.
fn vector_len(pname: GLenum) -> usize {
    match pname {
        GL_TEXTURE_BORDER_COLOR | GL_TEXTURE_ENV_COLOR => 4,
        _ => 1,
    }
}

param_fns!(
    glTexParameterf,
    glTexParameteri,
    glTexParameterfv,
    glTexParameteriv,
    tex_parameter,
    "sets a parameter of the texture bound to the active unit"
);

/// The glTexEnv of `target`/`pname` with `arg`. The GL_COMBINE parameters
/// (ARB_texture_env_combine, _crossbar, _dot3): GL_INVALID_ENUM for a value
/// the parameter does not take (GL_DOT3_RGB for GL_COMBINE_ALPHA,
/// GL_SRC_COLOR for GL_OPERANDn_ALPHA, GL_TEXTUREn past the units),
/// GL_INVALID_VALUE for a scale other than 1, 2 or 4.
fn tex_env(os: &mut OsContext, target: GLenum, pname: GLenum, arg: Arg) {
    if refuse_in_begin(os) {
        return;
    }
    let p = match (target, pname) {
        (GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) => value(os, arg).map(TexEnvParam::Mode),
        (GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR) => match arg.as_color() {
            Some(c) => Some(TexEnvParam::Color(c)),
            None => return fail(os, GlError::InvalidEnum),
        },
        (GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) => {
            Some(TexEnvParam::LodBias(arg.as_float()))
        }
        (GL_TEXTURE_ENV, GL_COMBINE_RGB) => value(os, arg).map(TexEnvParam::CombineRgb),
        (GL_TEXTURE_ENV, GL_COMBINE_ALPHA) => value(os, arg).map(TexEnvParam::CombineAlpha),
        (GL_TEXTURE_ENV, GL_RGB_SCALE) => Some(TexEnvParam::RgbScale(arg.as_float())),
        (GL_TEXTURE_ENV, GL_ALPHA_SCALE) => Some(TexEnvParam::AlphaScale(arg.as_float())),
        (GL_TEXTURE_ENV, GL_BUMP_MAP_PARVO) => value(os, arg).map(TexEnvParam::BumpMap),
        (GL_TEXTURE_ENV, GL_BUMP_SCALE_PARVO) => Some(TexEnvParam::BumpScale(arg.as_float())),
        (GL_TEXTURE_ENV, _) => match CombineArg::from_gl(pname) {
            Some(CombineArg::RgbSource(n)) => value(os, arg).map(|v| TexEnvParam::RgbSource(n, v)),
            Some(CombineArg::AlphaSource(n)) => {
                value(os, arg).map(|v| TexEnvParam::AlphaSource(n, v))
            }
            Some(CombineArg::RgbOperand(n)) => {
                value(os, arg).map(|v| TexEnvParam::RgbOperand(n, v))
            }
            Some(CombineArg::AlphaOperand(n)) => {
                value(os, arg).map(|v| TexEnvParam::AlphaOperand(n, v))
            }
            None => return fail(os, GlError::InvalidEnum),
        },
        _ => return fail(os, GlError::InvalidEnum),
    };
    if let Some(p) = p {
        let _ = os.gl.tex_env(p);
    }
}

/// A per-argument GL_COMBINE parameter: GL_SOURCEn_RGB, GL_SOURCEn_ALPHA,
/// GL_OPERANDn_RGB or GL_OPERANDn_ALPHA, with its argument n.
#[derive(Clone, Copy)]
enum CombineArg {
    RgbSource(usize),
    AlphaSource(usize),
    RgbOperand(usize),
    AlphaOperand(usize),
}

impl CombineArg {
    fn from_gl(pname: GLenum) -> Option<CombineArg> {
        let n = |first: GLenum| (pname - first) as usize;
        Some(match pname {
            GL_SOURCE0_RGB..=GL_SOURCE2_RGB => CombineArg::RgbSource(n(GL_SOURCE0_RGB)),
            GL_SOURCE0_ALPHA..=GL_SOURCE2_ALPHA => CombineArg::AlphaSource(n(GL_SOURCE0_ALPHA)),
            GL_OPERAND0_RGB..=GL_OPERAND2_RGB => CombineArg::RgbOperand(n(GL_OPERAND0_RGB)),
            GL_OPERAND0_ALPHA..=GL_OPERAND2_ALPHA => CombineArg::AlphaOperand(n(GL_OPERAND0_ALPHA)),
            _ => return None,
        })
    }
}

param_fns!(
    glTexEnvf,
    glTexEnvi,
    glTexEnvfv,
    glTexEnviv,
    tex_env,
    "sets a texture-environment parameter of the active unit"
);

/// A queried parameter: integers, floats or colour components.
enum Got {
    Int(i32),
    Float(f32),
    Color([f32; 4]),
}

/// Mesa's float → integer conversion for colour-like queries: c × (2^31 − 1).
pub(crate) fn color_to_int(c: f32) -> i32 {
    (c as f64 * 2147483647.0) as i32
}

/// Writes a query result to an integer output.
///
/// # Safety
/// `params` must be NULL or have room for the result.
unsafe fn put_int(params: *mut GLint, got: Got) {
    // SAFETY: room for the result, per the contract.
    unsafe {
        match got {
            Got::Int(v) => write_out(params, &[v]),
            Got::Float(v) => write_out(params, &[v.round() as i32]),
            Got::Color(c) => write_out(params, &c.map(color_to_int)),
        }
    }
}

/// Writes a query result to a float output.
///
/// # Safety
/// `params` must be NULL or have room for the result.
unsafe fn put_float(params: *mut GLfloat, got: Got) {
    // SAFETY: room for the result, per the contract.
    unsafe {
        match got {
            Got::Int(v) => write_out(params, &[v as f32]),
            Got::Float(v) => write_out(params, &[v]),
            Got::Color(c) => write_out(params, &c),
        }
    }
}

/// The value of texture parameter `pname` of the texture bound to `target`
/// (GL_TEXTURE_2D or GL_TEXTURE_CUBE_MAP).
fn get_tex_parameter(os: &mut OsContext, target: GLenum, pname: GLenum) -> Option<Got> {
    let t = object_target(os, target)?;
    let tex = os.gl.bound_object(t);
    let s: Sampler = tex.map(|t| t.sampler).unwrap_or_default();
    let e = |v: GLenum| Got::Int(v as i32);
    Some(match pname {
        GL_TEXTURE_MIN_FILTER => e(MinFilter::to_gl(s.min_filter)),
        GL_TEXTURE_MAG_FILTER => e(MagFilter::to_gl(s.mag_filter)),
        GL_TEXTURE_WRAP_S => e(Wrap::to_gl(s.wrap_s)),
        GL_TEXTURE_WRAP_T => e(Wrap::to_gl(s.wrap_t)),
        GL_TEXTURE_WRAP_R => e(Wrap::to_gl(s.wrap_r)),
        GL_TEXTURE_BORDER_COLOR => Got::Color(s.border_color),
        GL_TEXTURE_MIN_LOD => Got::Float(s.min_lod),
        GL_TEXTURE_MAX_LOD => Got::Float(s.max_lod),
        GL_TEXTURE_BASE_LEVEL => Got::Int(s.base_level as i32),
        GL_TEXTURE_MAX_LEVEL => Got::Int(s.max_level as i32),
        GL_TEXTURE_LOD_BIAS => Got::Float(s.lod_bias),
        GL_TEXTURE_MAX_ANISOTROPY_EXT => Got::Float(s.max_anisotropy),
        GL_TEXTURE_AREA_FILTER_PARVO => e(s.area_filter.to_gl()),
        GL_GENERATE_MIPMAP => Got::Int(tex.is_some_and(generate_mipmap_on) as i32),
        GL_GENERATE_MIPMAP_LINEAR_LIGHT_PARVO => {
            Got::Int(tex.is_some_and(|t| t.generation.linear_light) as i32)
        }
        GL_TEXTURE_COMPARE_MODE => e(s.compare_mode.to_gl()),
        GL_TEXTURE_COMPARE_FUNC => e(s.compare_func.to_gl()),
        GL_DEPTH_TEXTURE_MODE => e(s.depth_mode.to_gl()),
        GL_TEXTURE_PRIORITY => {
            let unit = &os.gl.state().units[os.gl.state().active_unit];
            let name = match t {
                TextureTarget::CubeMap => unit.cube_binding,
                _ => unit.binding,
            };
            Got::Float(os.gl.texture_priority(name))
        }
        GL_TEXTURE_RESIDENT => Got::Int(1),
        _ => {
            fail(os, GlError::InvalidEnum);
            return None;
        }
    })
}

/// `glGetTexParameteriv`: GL_INVALID_ENUM for an unknown parameter. NULL
/// `params` is ignored.
///
/// # Safety
/// `params` must be NULL or have room for the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glGetTexParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    with_gl((), |os| {
        if let Some(got) = get_tex_parameter(os, target, pname) {
            // SAFETY: room for the values, per the contract.
            unsafe { put_int(params, got) };
        }
    })
}

/// `glGetTexParameterfv`.
///
/// # Safety
/// `params` must be NULL or have room for the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glGetTexParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    with_gl((), |os| {
        if let Some(got) = get_tex_parameter(os, target, pname) {
            // SAFETY: room for the values, per the contract.
            unsafe { put_float(params, got) };
        }
    })
}

/// The value of texture-environment parameter `pname` of the active unit.
fn get_tex_env(os: &mut OsContext, target: GLenum, pname: GLenum) -> Option<Got> {
    if refuse_in_begin(os) {
        return None;
    }
    let s = os.gl.state();
    let env = s.units[s.active_unit].env;
    let cb = env.combine;
    let e = |v: GLenum| Got::Int(v as i32);
    Some(match (target, pname) {
        (GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) => e(env.mode.to_gl()),
        (GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR) => Got::Color(env.color),
        (GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) => Got::Float(env.lod_bias),
        (GL_TEXTURE_ENV, GL_COMBINE_RGB) => e(cb.rgb.to_gl()),
        (GL_TEXTURE_ENV, GL_COMBINE_ALPHA) => e(cb.alpha.to_gl()),
        (GL_TEXTURE_ENV, GL_RGB_SCALE) => Got::Float(cb.rgb_scale),
        (GL_TEXTURE_ENV, GL_ALPHA_SCALE) => Got::Float(cb.alpha_scale),
        (GL_TEXTURE_ENV, GL_BUMP_MAP_PARVO) => e(env.bump.map.to_gl()),
        (GL_TEXTURE_ENV, GL_BUMP_SCALE_PARVO) => Got::Float(env.bump.scale),
        (GL_TEXTURE_ENV, _) => match CombineArg::from_gl(pname) {
            Some(CombineArg::RgbSource(n)) => e(cb.rgb_source[n].to_gl()),
            Some(CombineArg::AlphaSource(n)) => e(cb.alpha_source[n].to_gl()),
            Some(CombineArg::RgbOperand(n)) => e(cb.rgb_operand[n].to_gl()),
            Some(CombineArg::AlphaOperand(n)) => e(cb.alpha_operand[n].to_gl()),
            None => {
                fail(os, GlError::InvalidEnum);
                return None;
            }
        },
        _ => {
            fail(os, GlError::InvalidEnum);
            return None;
        }
    })
}

/// `glGetTexEnviv`.
///
/// # Safety
/// `params` must be NULL or have room for the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glGetTexEnviv(target: GLenum, pname: GLenum, params: *mut GLint) {
    with_gl((), |os| {
        if let Some(got) = get_tex_env(os, target, pname) {
            // SAFETY: room for the values, per the contract.
            unsafe { put_int(params, got) };
        }
    })
}

/// `glGetTexEnvfv`.
///
/// # Safety
/// `params` must be NULL or have room for the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glGetTexEnvfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    with_gl((), |os| {
        if let Some(got) = get_tex_env(os, target, pname) {
            // SAFETY: room for the values, per the contract.
            unsafe { put_float(params, got) };
        }
    })
}

/// The value of level parameter `pname` of `level` of the bound texture's
/// image target `target` (GL_TEXTURE_2D or a cube map face; GL 1.5 §6.1.3,
/// table 6.16). Errors: GL_INVALID_ENUM (target, pname),
/// GL_INVALID_VALUE for a level outside 0 ..= log2(GL_MAX_TEXTURE_SIZE).
/// A level not specified has width, height, border and sizes 0 and internal
/// format 1.
fn get_tex_level_parameter(
    os: &mut OsContext,
    target: GLenum,
    level: GLint,
    pname: GLenum,
) -> Option<GLint> {
    if let Some(p) = Proxy::of(target) {
        return proxy::level_parameter(os, p, level, pname);
    }
    let t = image_target(os, target)?;
    let levels = match t {
        TextureTarget::Texture3D => parvo::texture::MAX_3D_LEVELS,
        _ => parvo::texture::object::MAX_LEVELS,
    };
    if !(0..levels as GLint).contains(&level) {
        fail(os, GlError::InvalidValue);
        return None;
    }
    let level = level as usize;
    let tex = os.gl.bound_image_levels(t);
    let img = tex.and_then(|t| t.level(level));
    let size = tex.and_then(|t| t.level_size(level)).unwrap_or([0; 3]);
    let format = tex.and_then(|t| t.level_format(level));
    let bits = |has: fn(BaseFormat) -> bool| format.map_or(0, |f| if has(f) { 8 } else { 0 });
    Some(match pname {
        GL_TEXTURE_WIDTH => size[0] as GLint,
        GL_TEXTURE_HEIGHT => size[1] as GLint,
        GL_TEXTURE_DEPTH => size[2] as GLint,
        GL_TEXTURE_INTERNAL_FORMAT => match t {
            TextureTarget::CubeMapFace(face) => {
                let name = os.bound_cube_name();
                os.internal_formats.reported_face(name, face, tex, level)
            }
            TextureTarget::Texture1D | TextureTarget::Texture3D => {
                let three_d = t == TextureTarget::Texture3D;
                let name = os.bound_dims_name(three_d);
                os.internal_formats.reported_dims(name, three_d, tex, level)
            }
            _ => {
                let name = os.bound_texture_name();
                os.internal_formats.reported(name, tex, level)
            }
        },
        // A border given to glTexImage2D is stripped (see Context::tex_image_2d).
        GL_TEXTURE_BORDER => 0,
        // Every component is stored in 8 bits (or more, as f32), and the
        // sizes follow the base format (GL 1.5 table 3.15).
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
        GL_TEXTURE_DEPTH_SIZE => img.map_or(0, |i| i.depth_bits() as GLint),
        GL_TEXTURE_COMPRESSED => 0,
        _ => {
            fail(os, GlError::InvalidEnum);
            return None;
        }
    })
}

/// `glGetTexLevelParameteriv`: GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT,
/// GL_TEXTURE_INTERNAL_FORMAT (the `internalformat` given to glTexImage2D),
/// GL_TEXTURE_BORDER, GL_TEXTURE_{RED,GREEN,BLUE,ALPHA,LUMINANCE,INTENSITY,
/// DEPTH}_SIZE or GL_TEXTURE_COMPRESSED of a level of the bound texture.
/// NULL `params` is ignored.
///
/// # Safety
/// `params` must be NULL or have room for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetTexLevelParameteriv(
    target: GLenum,
    level: GLint,
    pname: GLenum,
    params: *mut GLint,
) {
    with_gl((), |os| {
        if let Some(v) = get_tex_level_parameter(os, target, level, pname) {
            // SAFETY: room for one value, per the contract.
            unsafe { write_out(params, &[v]) };
        }
    })
}

/// `glGetTexLevelParameterfv`: as glGetTexLevelParameteriv, as a float.
///
/// # Safety
/// `params` must be NULL or have room for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetTexLevelParameterfv(
    target: GLenum,
    level: GLint,
    pname: GLenum,
    params: *mut GLfloat,
) {
    with_gl((), |os| {
        if let Some(v) = get_tex_level_parameter(os, target, level, pname) {
            // SAFETY: room for one value, per the contract.
            unsafe { write_out(params, &[v as GLfloat]) };
        }
    })
}

exports! {
    glGenTextures,
    glBindTexture,
    glDeleteTextures,
    glIsTexture,
    glTexImage2D,
    glTexSubImage2D,
    glGetTexParameteriv,
    glGetTexParameterfv,
    glGetTexEnviv,
    glGetTexEnvfv,
    glGetTexLevelParameteriv,
    glGetTexLevelParameterfv,
    glGenerateMipmap,
    glTexParameterf,
    glTexParameteri,
    glTexParameterfv,
    glTexParameteriv,
    glTexEnvf,
    glTexEnvi,
    glTexEnvfv,
    glTexEnviv;
    /// EXT_framebuffer_object's name.
    alias glGenerateMipmapEXT => glGenerateMipmap(target: GLenum);
}
