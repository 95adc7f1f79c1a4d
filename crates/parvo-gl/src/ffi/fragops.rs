//! The per-fragment operations' entry points beyond glBlendFunc (GL 1.5
//! §4.1.7, §4.1.10): glBlendFuncSeparate, glBlendEquation, glBlendColor
//! (GL 1.4, and their EXT names: EXT_blend_func_separate,
//! EXT_blend_minmax / EXT_blend_subtract, EXT_blend_color), glLogicOp;
//! fog (§3.10): glFog*, glFogCoord* (and EXT_fog_coord's names); and
//! their glGet state.

use super::query::Value;
use super::{decode, gl_cmd, GlEnum};
use crate::gl::*;
use crate::{FogParam, GlError, GlState, HintMode};
use parvo::pipeline::{FogMode, FogSource};

/// `glBlendFuncSeparate`: GL_INVALID_ENUM for an unknown factor, or
/// GL_SRC_ALPHA_SATURATE as a destination factor.
#[no_mangle]
pub extern "C" fn glBlendFuncSeparate(
    src_rgb: GLenum,
    dst_rgb: GLenum,
    src_alpha: GLenum,
    dst_alpha: GLenum,
) {
    gl_cmd(move |os| {
        let Some(sr) = decode(os, src_rgb) else {
            return;
        };
        let Some(dr) = decode(os, dst_rgb) else {
            return;
        };
        let Some(sa) = decode(os, src_alpha) else {
            return;
        };
        let Some(da) = decode(os, dst_alpha) else {
            return;
        };
        let _ = os.gl.blend_func_separate(sr, dr, sa, da);
    })
}

/// `glBlendEquation`: GL_INVALID_ENUM for an unknown equation.
#[no_mangle]
pub extern "C" fn glBlendEquation(mode: GLenum) {
    gl_cmd(move |os| {
        if let Some(e) = decode(os, mode) {
            let _ = os.gl.blend_equation(e);
        }
    })
}

/// `glBlendEquationSeparate` (GL 2.0, EXT_blend_equation_separate): the
/// RGB and alpha equations apart; GL_INVALID_ENUM for an unknown one.
#[no_mangle]
pub extern "C" fn glBlendEquationSeparate(mode_rgb: GLenum, mode_alpha: GLenum) {
    gl_cmd(move |os| {
        let Some(rgb) = decode(os, mode_rgb) else {
            return;
        };
        let Some(alpha) = decode(os, mode_alpha) else {
            return;
        };
        let _ = os.gl.blend_equation_separate(rgb, alpha);
    })
}

/// `glBlendColor` (components clamped to [0, 1]).
#[no_mangle]
pub extern "C" fn glBlendColor(r: GLclampf, g: GLclampf, b: GLclampf, a: GLclampf) {
    gl_cmd(move |os| {
        let _ = os.gl.blend_color(r, g, b, a);
    })
}

/// `glLogicOp`: GL_INVALID_ENUM for an unknown operation.
#[no_mangle]
pub extern "C" fn glLogicOp(opcode: GLenum) {
    gl_cmd(move |os| {
        if let Some(op) = decode(os, opcode) {
            let _ = os.gl.logic_op(op);
        }
    })
}

/// The glGet values of the state above, `None` for another `pname`.
pub(crate) fn query(s: &GlState, pname: GLenum) -> Option<Vec<Value>> {
    let enum_ = |v: GLenum| vec![Value::Int(v as i64)];
    let b = &s.blend;
    Some(match pname {
        GL_BLEND_SRC_RGB => enum_(b.src.to_gl()),
        GL_BLEND_DST_RGB => enum_(b.dst.to_gl()),
        GL_BLEND_SRC_ALPHA => enum_(b.src_alpha.to_gl()),
        GL_BLEND_DST_ALPHA => enum_(b.dst_alpha.to_gl()),
        GL_BLEND_EQUATION => enum_(b.equation.to_gl()),
        GL_BLEND_EQUATION_ALPHA => enum_(b.equation_alpha.to_gl()),
        GL_BLEND_COLOR => b.color.iter().map(|&c| Value::Norm(c as f64)).collect(),
        GL_LOGIC_OP_MODE => enum_(s.fragops.logic_op.to_gl()),
        _ => return fog_query(s, pname),
    })
}

/// The glFog parameter `pname` with values `v` (four read, as many as
/// `pname` takes used; `enum_value` the first as an enum).
fn fog_param(pname: GLenum, v: [f32; 4], enum_value: GLenum) -> Result<FogParam, GlError> {
    Ok(match pname {
        GL_FOG_MODE => FogParam::Mode(match enum_value {
            GL_LINEAR => FogMode::Linear,
            GL_EXP => FogMode::Exp,
            GL_EXP2 => FogMode::Exp2,
            _ => return Err(GlError::InvalidEnum),
        }),
        GL_FOG_COORDINATE_SOURCE => FogParam::CoordSource(match enum_value {
            GL_FRAGMENT_DEPTH => FogSource::FragmentDepth,
            GL_FOG_COORDINATE => FogSource::FogCoordinate,
            _ => return Err(GlError::InvalidEnum),
        }),
        GL_FOG_DENSITY => FogParam::Density(v[0]),
        GL_FOG_START => FogParam::Start(v[0]),
        GL_FOG_END => FogParam::End(v[0]),
        GL_FOG_INDEX => FogParam::Index(v[0]),
        GL_FOG_COLOR => FogParam::Color(v),
        _ => return Err(GlError::InvalidEnum),
    })
}

/// How many values glFog*v reads for `pname` (0 for an unknown one).
fn fog_count(pname: GLenum) -> usize {
    match pname {
        GL_FOG_COLOR => 4,
        GL_FOG_MODE
        | GL_FOG_COORDINATE_SOURCE
        | GL_FOG_DENSITY
        | GL_FOG_START
        | GL_FOG_END
        | GL_FOG_INDEX => 1,
        _ => 0,
    }
}

fn set_fog(os: &mut super::binding::OsContext, pname: GLenum, v: [f32; 4], e: GLenum) {
    match fog_param(pname, v, e) {
        Ok(p) => {
            let _ = os.gl.fog(p);
        }
        Err(err) => {
            if !super::refuse_in_begin(os) {
                super::fail(os, err)
            }
        }
    }
}

/// `glFogf`: GL_INVALID_ENUM for an unknown or vector-only parameter
/// (GL_FOG_COLOR) or a bad mode, GL_INVALID_VALUE for a negative density.
#[no_mangle]
pub extern "C" fn glFogf(pname: GLenum, param: GLfloat) {
    gl_cmd(move |os| {
        if super::refuse_in_begin(os) {
            return;
        }
        if pname == GL_FOG_COLOR {
            return super::fail(os, GlError::InvalidEnum);
        }
        set_fog(os, pname, [param, 0.0, 0.0, 0.0], param as GLenum)
    })
}

/// `glFogi`: as [`glFogf`].
#[no_mangle]
pub extern "C" fn glFogi(pname: GLenum, param: GLint) {
    gl_cmd(move |os| {
        if super::refuse_in_begin(os) {
            return;
        }
        if pname == GL_FOG_COLOR {
            return super::fail(os, GlError::InvalidEnum);
        }
        set_fog(os, pname, [param as f32, 0.0, 0.0, 0.0], param as GLenum)
    })
}

/// `glFogfv`.
///
/// # Safety
/// `params` must be NULL or hold the parameter's values (four for
/// GL_FOG_COLOR, else one).
#[no_mangle]
pub unsafe extern "C" fn glFogfv(pname: GLenum, params: *const GLfloat) {
    if params.is_null() {
        return;
    }
    let n = fog_count(pname);
    let mut v = [0.0; 4];
    for (k, out) in v.iter_mut().enumerate().take(n) {
        // SAFETY: `params` holds `n` values, per the contract.
        *out = unsafe { *params.add(k) };
    }
    gl_cmd(move |os| set_fog(os, pname, v, v[0] as GLenum))
}

/// `glFogiv`: GL_FOG_COLOR's integers map to [−1, 1] (GL 1.5 §2.14,
/// table 2.9), the others convert directly.
///
/// # Safety
/// As [`glFogfv`].
#[no_mangle]
pub unsafe extern "C" fn glFogiv(pname: GLenum, params: *const GLint) {
    if params.is_null() {
        return;
    }
    let n = fog_count(pname);
    let mut raw = [0i32; 4];
    for (k, out) in raw.iter_mut().enumerate().take(n) {
        // SAFETY: `params` holds `n` values, per the contract.
        *out = unsafe { *params.add(k) };
    }
    let v = if pname == GL_FOG_COLOR {
        raw.map(|i| ((2.0 * i as f64 + 1.0) / 4294967295.0) as f32)
    } else {
        raw.map(|i| i as f32)
    };
    gl_cmd(move |os| set_fog(os, pname, v, raw[0] as GLenum))
}

/// `glFogCoordf` (GL 1.4; EXT_fog_coord's glFogCoordfEXT): the current
/// fog coordinate.
#[no_mangle]
pub extern "C" fn glFogCoordf(coord: GLfloat) {
    gl_cmd(move |os| os.gl.fog_coord(coord))
}

/// `glFogCoordd`.
#[no_mangle]
pub extern "C" fn glFogCoordd(coord: GLdouble) {
    glFogCoordf(coord as f32)
}

/// `glFogCoordfv`.
///
/// # Safety
/// `coord` must be NULL or point to one value.
#[no_mangle]
pub unsafe extern "C" fn glFogCoordfv(coord: *const GLfloat) {
    if !coord.is_null() {
        // SAFETY: one value, per the contract.
        glFogCoordf(unsafe { *coord })
    }
}

/// `glFogCoorddv`.
///
/// # Safety
/// `coord` must be NULL or point to one value.
#[no_mangle]
pub unsafe extern "C" fn glFogCoorddv(coord: *const GLdouble) {
    if !coord.is_null() {
        // SAFETY: one value, per the contract.
        glFogCoordd(unsafe { *coord })
    }
}

/// The glGet values of the fog state, `None` for another `pname`.
fn fog_query(s: &GlState, pname: GLenum) -> Option<Vec<Value>> {
    let f = &s.fragops.fog;
    let p = &f.params;
    let enum_ = |v: GLenum| vec![Value::Int(v as i64)];
    Some(match pname {
        GL_FOG_MODE => enum_(match p.mode {
            FogMode::Linear => GL_LINEAR,
            FogMode::Exp => GL_EXP,
            FogMode::Exp2 => GL_EXP2,
        }),
        GL_FOG_COORDINATE_SOURCE => enum_(match p.source {
            FogSource::FragmentDepth => GL_FRAGMENT_DEPTH,
            FogSource::FogCoordinate => GL_FOG_COORDINATE,
        }),
        GL_FOG_DENSITY => vec![Value::Float(p.density as f64)],
        GL_FOG_START => vec![Value::Float(p.start as f64)],
        GL_FOG_END => vec![Value::Float(p.end as f64)],
        GL_FOG_INDEX => vec![Value::Float(f.index as f64)],
        GL_FOG_COLOR => p.color.iter().map(|&c| Value::Norm(c as f64)).collect(),
        GL_CURRENT_FOG_COORDINATE => vec![Value::Float(f.coord as f64)],
        GL_CURRENT_SECONDARY_COLOR => {
            let c = s.fragops.secondary_color;
            [c[0], c[1], c[2], 0.0]
                .iter()
                .map(|&v| Value::Norm(v as f64))
                .collect()
        }
        GL_FOG_HINT => enum_(match f.hint {
            HintMode::Fastest => GL_FASTEST,
            HintMode::Nicest => GL_NICEST,
            HintMode::DontCare => GL_DONT_CARE,
        }),
        _ => return None,
    })
}

/// Declares glSecondaryColor3{b,s,i,ub,us,ui,f,d} and their vector forms,
/// converting as GL 1.5 table 2.6 does for colours.
macro_rules! secondary_color {
    ($($name:ident, $vname:ident, $ty:ty, $conv:expr;)*) => {$(
        #[doc = concat!("`", stringify!($name), "` (GL 1.4 §2.7): the current secondary colour.")]
        #[no_mangle]
        pub extern "C" fn $name(r: $ty, g: $ty, b: $ty) {
            let conv = $conv;
            gl_cmd(move |os| os.gl.secondary_color3f(conv(r), conv(g), conv(b)))
        }

        #[doc = concat!("`", stringify!($vname), "`.")]
        ///
        /// # Safety
        /// `v` must be NULL or point to three values.
        #[no_mangle]
        pub unsafe extern "C" fn $vname(v: *const $ty) {
            if !v.is_null() {
                // SAFETY: three values, per the contract.
                let (r, g, b) = unsafe { (*v, *v.add(1), *v.add(2)) };
                $name(r, g, b)
            }
        }
    )*};
}

secondary_color! {
    glSecondaryColor3f, glSecondaryColor3fv, GLfloat, |c: GLfloat| c;
    glSecondaryColor3d, glSecondaryColor3dv, GLdouble, |c: GLdouble| c as f32;
    glSecondaryColor3ub, glSecondaryColor3ubv, GLubyte, |c: GLubyte| c as f32 / 255.0;
    glSecondaryColor3us, glSecondaryColor3usv, GLushort, |c: GLushort| c as f32 / 65535.0;
    glSecondaryColor3ui, glSecondaryColor3uiv, GLuint, |c: GLuint| (c as f64 / 4294967295.0) as f32;
    glSecondaryColor3b, glSecondaryColor3bv, GLbyte, |c: GLbyte| (2.0 * c as f32 + 1.0) / 255.0;
    glSecondaryColor3s, glSecondaryColor3sv, GLshort, |c: GLshort| (2.0 * c as f32 + 1.0) / 65535.0;
    glSecondaryColor3i, glSecondaryColor3iv, GLint, |c: GLint| ((2.0 * c as f64 + 1.0) / 4294967295.0) as f32;
}

exports! {
    glBlendFuncSeparate,
    glBlendEquation,
    glBlendEquationSeparate,
    glBlendColor,
    glLogicOp,
    glFogf,
    glFogi,
    glFogfv,
    glFogiv,
    glFogCoordf,
    glFogCoordd,
    glFogCoordfv,
    glFogCoorddv,
    glSecondaryColor3f,
    glSecondaryColor3fv,
    glSecondaryColor3d,
    glSecondaryColor3dv,
    glSecondaryColor3ub,
    glSecondaryColor3ubv,
    glSecondaryColor3us,
    glSecondaryColor3usv,
    glSecondaryColor3ui,
    glSecondaryColor3uiv,
    glSecondaryColor3b,
    glSecondaryColor3bv,
    glSecondaryColor3s,
    glSecondaryColor3sv,
    glSecondaryColor3i,
    glSecondaryColor3iv;
    alias glBlendFuncSeparateEXT => glBlendFuncSeparate(sr: GLenum, dr: GLenum, sa: GLenum, da: GLenum);
    alias glBlendEquationEXT => glBlendEquation(mode: GLenum);
    alias glBlendEquationSeparateEXT => glBlendEquationSeparate(mode_rgb: GLenum, mode_alpha: GLenum);
    alias glBlendColorEXT => glBlendColor(r: GLclampf, g: GLclampf, b: GLclampf, a: GLclampf);
    alias glFogCoordfEXT => glFogCoordf(coord: GLfloat);
    alias glFogCoorddEXT => glFogCoordd(coord: GLdouble);
    alias glSecondaryColor3fEXT => glSecondaryColor3f(r: GLfloat, g: GLfloat, b: GLfloat);
    alias glSecondaryColor3ubEXT => glSecondaryColor3ub(r: GLubyte, g: GLubyte, b: GLubyte);
    unsafe alias glSecondaryColor3fvEXT => glSecondaryColor3fv(v: *const GLfloat);
}
