//! State queries (GL 1.5 §6.1): glGetError, glGetString, and glGetBooleanv /
//! glGetIntegerv / glGetFloatv / glGetDoublev.

use super::binding::OsContext;
use super::decode::GlEnum;
use super::texture::color_to_int;
use super::{fail, refuse_in_begin, with_gl, write_out};
use crate::context::matrix::{MAX_MODELVIEW_DEPTH, MAX_PROJECTION_DEPTH, MAX_TEXTURE_DEPTH};
use crate::gl::*;
use crate::{GlError, HintMode, MatrixMode};
use std::ffi::c_char;

/// `glGetError`: the first error since the last call, or GL_NO_ERROR.
#[no_mangle]
pub extern "C" fn glGetError() -> GLenum {
    with_gl(GL_NO_ERROR, |os| {
        os.gl.get_error().map_or(GL_NO_ERROR, |e| e.code())
    })
}

/// GL_VENDOR.
const VENDOR: &[u8] = b"parvo\0";
/// GL_RENDERER.
const RENDERER: &[u8] = b"parvo software renderer\0";

/// The number GL_VERSION starts with, `major.minor`: the one place parvo's
/// GL version is written. GL_VERSION and [`GL_API_VERSION`] (which
/// OSMesaCreateContextAttribs checks a requested version against) are
/// read from it.
///
/// 1.5: every command of GL 1.0–1.5 (GL 1.5 has no shaders) that Mesa's
/// libOSMesa exports is exported and implemented
/// (`parvo-osmesa/tests/core_commands.rs` keeps that true). Where the
/// spec lets an implementation offer less, parvo does: no specific
/// compressed texture format (GL_NUM_COMPRESSED_TEXTURE_FORMATS is 0), one
/// sample per pixel (GL_SAMPLE_BUFFERS is 0), a single-buffered RGBA
/// context without colour-index mode or auxiliary buffers, and not the
/// optional imaging subset (GL_ARB_imaging is not announced).
macro_rules! version_number {
    () => {
        "1.5"
    };
}

/// GL_VERSION: the version number, then parvo's own version.
const VERSION: &[u8] = concat!(
    version_number!(),
    " parvo ",
    env!("CARGO_PKG_VERSION"),
    "\0"
)
.as_bytes();

/// The GL version GL_VERSION reports, as (major, minor).
pub const GL_API_VERSION: (i32, i32) = parse_version(version_number!());

/// (major, minor) of a `major.minor` version number.
const fn parse_version(s: &str) -> (i32, i32) {
    let b = s.as_bytes();
    let (mut i, mut major, mut minor) = (0, 0, 0);
    while i < b.len() && b[i] != b'.' {
        major = major * 10 + (b[i] - b'0') as i32;
        i += 1;
    }
    i += 1;
    while i < b.len() {
        minor = minor * 10 + (b[i] - b'0') as i32;
        i += 1;
    }
    (major, minor)
}

/// GL_EXTENSIONS: the extensions whose entry points and enums parvo honours.
/// EXT_texture_env_combine has the same enum values as the ARB extension,
/// whose superset parvo accepts (as Mesa does); EXT_texture_env_dot3 has
/// other values and is not offered. EXT_texture_cube_map has the values of
/// ARB_texture_cube_map; EXT_texture3D's (glTexImage3DEXT,
/// glTexSubImage3DEXT) those of GL 1.2's 3D textures.
const EXTENSIONS: &[u8] = b"GL_ARB_multitexture GL_ARB_texture_border_clamp \
GL_ARB_texture_mirrored_repeat GL_EXT_texture_edge_clamp GL_SGIS_texture_edge_clamp \
GL_SGIS_texture_lod GL_EXT_texture_lod_bias GL_EXT_texture_env_add GL_EXT_bgra \
GL_EXT_texture_filter_anisotropic GL_SGIS_generate_mipmap GL_ARB_texture_env_combine \
GL_ARB_texture_env_crossbar GL_ARB_texture_env_dot3 GL_EXT_texture_env_combine \
GL_EXT_rescale_normal GL_NV_texgen_reflection GL_ARB_depth_texture GL_ARB_shadow \
GL_EXT_shadow_funcs GL_EXT_polygon_offset GL_ARB_point_parameters GL_EXT_point_parameters \
GL_EXT_separate_specular_color GL_ARB_texture_cube_map GL_EXT_texture_cube_map \
GL_ARB_seamless_cube_map GL_EXT_blend_color GL_EXT_blend_minmax GL_EXT_blend_subtract \
GL_EXT_blend_func_separate GL_EXT_fog_coord GL_EXT_secondary_color GL_EXT_texture3D \
GL_ARB_occlusion_query GL_ARB_transpose_matrix GL_EXT_stencil_wrap \
GL_EXT_blend_equation_separate GL_ARB_vertex_buffer_object GL_ARB_texture_compression \
GL_ARB_multisample GL_EXT_packed_pixels\0";

/// `glGetString`: GL_VENDOR, GL_RENDERER, GL_VERSION or GL_EXTENSIONS, as a
/// static NUL-terminated string; NULL (with GL_INVALID_ENUM) for others.
#[no_mangle]
pub extern "C" fn glGetString(name: GLenum) -> *const GLubyte {
    with_gl(std::ptr::null(), |os| {
        if refuse_in_begin(os) {
            return std::ptr::null();
        }
        let s: &'static [u8] = match name {
            GL_VENDOR => VENDOR,
            GL_RENDERER => RENDERER,
            GL_VERSION => VERSION,
            GL_EXTENSIONS => EXTENSIONS,
            _ => {
                fail(os, GlError::InvalidEnum);
                return std::ptr::null();
            }
        };
        s.as_ptr().cast::<c_char>().cast()
    })
}

/// One queried value and how it converts between the glGet types.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Value {
    /// Integer state (sizes, counts, enums).
    Int(i64),
    /// Boolean state.
    Bool(bool),
    /// Float state (matrices, LOD): rounds to nearest as an integer.
    Float(f64),
    /// Colour-like state in [−1, 1] (colours, depth range, clear depth,
    /// normals): maps to the full integer range as an integer, as Mesa does.
    Norm(f64),
}

impl Value {
    pub(crate) fn to_int(self) -> i32 {
        match self {
            Value::Int(v) => v.clamp(i32::MIN as i64, i32::MAX as i64) as i32,
            Value::Bool(b) => b as i32,
            Value::Float(v) => v.round().clamp(i32::MIN as f64, i32::MAX as f64) as i32,
            Value::Norm(v) => color_to_int(v as f32),
        }
    }
    fn to_double(self) -> f64 {
        match self {
            Value::Int(v) => v as f64,
            Value::Bool(b) => b as i32 as f64,
            Value::Float(v) | Value::Norm(v) => v,
        }
    }
    fn to_bool(self) -> GLboolean {
        (self.to_double() != 0.0) as GLboolean
    }
}

/// The values of state `pname` (`None` after recording an error).
pub(crate) fn query(os: &mut OsContext, pname: GLenum) -> Option<Vec<Value>> {
    if refuse_in_begin(os) {
        return None;
    }
    use Value::*;
    let ints = |v: &[i32]| v.iter().map(|&x| Int(x as i64)).collect::<Vec<_>>();
    let enum_ = |v: GLenum| vec![Int(v as i64)];
    let norms = |v: &[f32]| v.iter().map(|&x| Norm(x as f64)).collect::<Vec<_>>();
    let matrix = |m: glam::Mat4| m.to_cols_array().iter().map(|&x| Float(x as f64)).collect();
    if let Some(on) = super::state::capability_enabled_quiet(os, pname) {
        return Some(vec![Bool(on)]);
    }
    if let Some(values) = super::raster::query(os, pname) {
        return Some(values);
    }
    if let Some(values) = super::stencil::query(os, pname) {
        return Some(values);
    }
    if let Some(values) = super::accum::query(os, pname) {
        return Some(values);
    }
    if let Some(values) = super::clip_planes::query(pname) {
        return Some(values);
    }
    if let Some(values) = super::raster_pos::query(os, pname) {
        return Some(values);
    }
    if let Some(values) = super::lists::query(os, pname) {
        return Some(values);
    }
    if let Some(values) = super::buffers::query(os, pname) {
        return Some(values);
    }
    if let Some(values) = super::attrib::query(os, pname) {
        return Some(values);
    }
    if let Some(values) = super::eval::query(os, pname) {
        return Some(values);
    }
    if let Some(values) = super::select::query(os, pname) {
        return Some(values);
    }
    let s = os.gl.state();
    if let Some(v) = super::lighting::query(s, pname) {
        return Some(v);
    }
    if let Some(v) = super::fragops::query(s, pname) {
        return Some(v);
    }
    if let Some(v) = super::color_buffers::query(s, pname)
        .or_else(|| super::color_index::query(os, s, pname))
        .or_else(|| super::multisample::query(s, pname))
        .or_else(|| super::compressed::query(pname))
    {
        return Some(v);
    }
    let unit = &s.units[s.active_unit];
    let arrays = &os.arrays;
    let tex_array = &arrays.texcoord[arrays.client_active_unit];
    let [red_bits, green_bits, blue_bits, alpha_bits] = os.color_bits();
    Some(match pname {
        GL_VIEWPORT => ints(&s.viewport),
        GL_SCISSOR_BOX => ints(&s.scissor),
        GL_DEPTH_RANGE => norms(&s.depth_range),
        GL_COLOR_CLEAR_VALUE => norms(&s.clear_color),
        GL_DEPTH_CLEAR_VALUE => norms(&[s.clear_depth]),
        GL_DEPTH_FUNC => enum_(s.depth_func.to_gl()),
        GL_DEPTH_WRITEMASK => vec![Bool(s.depth_mask)],
        GL_COLOR_WRITEMASK => s.color_mask.iter().map(|&b| Bool(b)).collect(),
        GL_CULL_FACE_MODE => enum_(s.cull_face.to_gl()),
        GL_FRONT_FACE => enum_(s.front_face.to_gl()),
        GL_SHADE_MODEL => enum_(s.shade_model.to_gl()),
        GL_ALPHA_TEST_FUNC => enum_(s.alpha_func.0.to_gl()),
        GL_ALPHA_TEST_REF => norms(&[s.alpha_func.1]),
        GL_BLEND_SRC => enum_(s.blend.src.to_gl()),
        GL_BLEND_DST => enum_(s.blend.dst.to_gl()),
        GL_MATRIX_MODE => enum_(match s.matrix_mode {
            MatrixMode::Modelview => GL_MODELVIEW,
            MatrixMode::Projection => GL_PROJECTION,
            MatrixMode::Texture => GL_TEXTURE,
        }),
        GL_MODELVIEW_MATRIX => matrix(s.modelview.top()),
        GL_PROJECTION_MATRIX => matrix(s.projection.top()),
        GL_TEXTURE_MATRIX => matrix(unit.matrix.top()),
        GL_TRANSPOSE_MODELVIEW_MATRIX => matrix(s.modelview.top().transpose()),
        GL_TRANSPOSE_PROJECTION_MATRIX => matrix(s.projection.top().transpose()),
        GL_TRANSPOSE_TEXTURE_MATRIX => matrix(unit.matrix.top().transpose()),
        GL_MODELVIEW_STACK_DEPTH => vec![Int(s.modelview.depth() as i64)],
        GL_PROJECTION_STACK_DEPTH => vec![Int(s.projection.depth() as i64)],
        GL_TEXTURE_STACK_DEPTH => vec![Int(unit.matrix.depth() as i64)],
        GL_MAX_MODELVIEW_STACK_DEPTH => vec![Int(MAX_MODELVIEW_DEPTH as i64)],
        GL_MAX_PROJECTION_STACK_DEPTH => vec![Int(MAX_PROJECTION_DEPTH as i64)],
        GL_MAX_TEXTURE_STACK_DEPTH => vec![Int(MAX_TEXTURE_DEPTH as i64)],
        GL_MAX_TEXTURE_SIZE => vec![Int(parvo::MAX_TEXTURE_SIZE as i64)],
        GL_MAX_VIEWPORT_DIMS => ints(&[crate::context::MAX_VIEWPORT_DIMS; 2]),
        GL_MAX_TEXTURE_UNITS => vec![Int(parvo::MAX_TEXTURE_UNITS as i64)],
        GL_MAX_TEXTURE_LOD_BIAS => {
            vec![Float(parvo::texture::lod::MAX_LOD_BIAS as f64)]
        }
        GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT => {
            vec![Float(parvo::texture::MAX_ANISOTROPY as f64)]
        }
        GL_ACTIVE_TEXTURE => enum_(GL_TEXTURE0 + s.active_unit as GLenum),
        GL_CLIENT_ACTIVE_TEXTURE => enum_(GL_TEXTURE0 + arrays.client_active_unit as GLenum),
        GL_TEXTURE_BINDING_2D => vec![Int(unit.binding as i64)],
        GL_TEXTURE_BINDING_CUBE_MAP => vec![Int(unit.cube_binding as i64)],
        GL_TEXTURE_BINDING_1D => vec![Int(unit.binding_1d as i64)],
        GL_TEXTURE_BINDING_3D => vec![Int(unit.binding_3d as i64)],
        GL_MAX_3D_TEXTURE_SIZE => vec![Int(parvo::texture::MAX_3D_TEXTURE_SIZE as i64)],
        GL_MAX_CUBE_MAP_TEXTURE_SIZE => {
            vec![Int(parvo::texture::cube::MAX_CUBE_MAP_TEXTURE_SIZE as i64)]
        }
        GL_CURRENT_COLOR => norms(&s.color),
        GL_CURRENT_NORMAL => norms(&s.normal),
        GL_CURRENT_TANGENT_PARVO => norms(&s.tangent),
        GL_CURRENT_TEXTURE_COORDS => unit.texcoord.iter().map(|&x| Float(x as f64)).collect(),
        GL_RED_BITS => vec![Int(red_bits as i64)],
        GL_GREEN_BITS => vec![Int(green_bits as i64)],
        GL_BLUE_BITS => vec![Int(blue_bits as i64)],
        GL_ALPHA_BITS => vec![Int(alpha_bits as i64)],
        GL_DEPTH_BITS => vec![Int(os.depth_bits as i64)],
        GL_SUBPIXEL_BITS => vec![Int(parvo::raster::SUBPIXEL_BITS as i64)],
        GL_DOUBLEBUFFER => vec![Bool(false)],
        GL_RGBA_MODE => vec![Bool(true)],
        GL_PERSPECTIVE_CORRECTION_HINT => enum_(match s.perspective_hint {
            HintMode::Fastest => GL_FASTEST,
            HintMode::Nicest => GL_NICEST,
            HintMode::DontCare => GL_DONT_CARE,
        }),
        GL_PACK_ALIGNMENT => vec![Int(s.pack.alignment as i64)],
        GL_PACK_ROW_LENGTH => vec![Int(s.pack.row_length as i64)],
        GL_PACK_SKIP_ROWS => vec![Int(s.pack.skip_rows as i64)],
        GL_PACK_SKIP_PIXELS => vec![Int(s.pack.skip_pixels as i64)],
        GL_UNPACK_ALIGNMENT => vec![Int(s.unpack.alignment as i64)],
        GL_UNPACK_ROW_LENGTH => vec![Int(s.unpack.row_length as i64)],
        GL_UNPACK_SKIP_ROWS => vec![Int(s.unpack.skip_rows as i64)],
        GL_UNPACK_SKIP_PIXELS => vec![Int(s.unpack.skip_pixels as i64)],
        GL_PACK_SWAP_BYTES | GL_PACK_LSB_FIRST | GL_UNPACK_SWAP_BYTES | GL_UNPACK_LSB_FIRST => {
            vec![Bool(false)]
        }
        GL_POLYGON_OFFSET_FACTOR => vec![Float(s.polygon_offset.factor as f64)],
        GL_POLYGON_OFFSET_UNITS => vec![Float(s.polygon_offset.units as f64)],
        // EXT_polygon_offset's bias: the units times r.
        GL_POLYGON_OFFSET_BIAS_EXT => vec![Float(
            s.polygon_offset.units as f64 * parvo::raster::MIN_RESOLVABLE_DEPTH,
        )],
        GL_VERTEX_ARRAY_SIZE => vec![Int(arrays.vertex.size as i64)],
        GL_VERTEX_ARRAY_TYPE => enum_(arrays.vertex.ty),
        GL_VERTEX_ARRAY_STRIDE => vec![Int(arrays.vertex.stride as i64)],
        GL_NORMAL_ARRAY_TYPE => enum_(arrays.normal.ty),
        GL_NORMAL_ARRAY_STRIDE => vec![Int(arrays.normal.stride as i64)],
        GL_FOG_COORDINATE_ARRAY_TYPE => enum_(arrays.fog_coord.ty),
        GL_FOG_COORDINATE_ARRAY_STRIDE => vec![Int(arrays.fog_coord.stride as i64)],
        GL_SECONDARY_COLOR_ARRAY_SIZE => vec![Int(arrays.secondary_color.size as i64)],
        GL_SECONDARY_COLOR_ARRAY_TYPE => enum_(arrays.secondary_color.ty),
        GL_SECONDARY_COLOR_ARRAY_STRIDE => vec![Int(arrays.secondary_color.stride as i64)],
        GL_COLOR_ARRAY_SIZE => vec![Int(arrays.color.size as i64)],
        GL_COLOR_ARRAY_TYPE => enum_(arrays.color.ty),
        GL_COLOR_ARRAY_STRIDE => vec![Int(arrays.color.stride as i64)],
        GL_TEXTURE_COORD_ARRAY_SIZE => vec![Int(tex_array.size as i64)],
        GL_TEXTURE_COORD_ARRAY_TYPE => enum_(tex_array.ty),
        GL_TEXTURE_COORD_ARRAY_STRIDE => vec![Int(tex_array.stride as i64)],
        GL_TANGENT_ARRAY_SIZE_PARVO => vec![Int(arrays.tangent.size as i64)],
        GL_TANGENT_ARRAY_TYPE_PARVO => enum_(arrays.tangent.ty),
        GL_TANGENT_ARRAY_STRIDE_PARVO => vec![Int(arrays.tangent.stride as i64)],
        _ => {
            fail(os, GlError::InvalidEnum);
            return None;
        }
    })
}

/// Defines one glGet*v entry point.
macro_rules! get_fn {
    ($name:ident, $t:ty, $conv:ident) => {
        #[doc = concat!("`", stringify!($name), "`: the values of state `pname` (GL_INVALID_ENUM for unknown state; NULL `params` is ignored).")]
        ///
        /// # Safety
        /// `params` must be NULL or have room for the state's values (up to
        /// 16, for a matrix).
        #[no_mangle]
        pub unsafe extern "C" fn $name(pname: GLenum, params: *mut $t) {
            with_gl((), |os| {
                if let Some(values) = query(os, pname) {
                    let out: Vec<$t> = values.iter().map(|v| v.$conv() as $t).collect();
                    // SAFETY: room for the values, per the contract.
                    unsafe { write_out(params, &out) };
                }
            })
        }
    };
}

get_fn!(glGetIntegerv, GLint, to_int);
get_fn!(glGetFloatv, GLfloat, to_double);
get_fn!(glGetDoublev, GLdouble, to_double);
get_fn!(glGetBooleanv, GLboolean, to_bool);

exports! {
    glGetError,
    glGetString,
    glGetIntegerv,
    glGetFloatv,
    glGetDoublev,
    glGetBooleanv,
}
