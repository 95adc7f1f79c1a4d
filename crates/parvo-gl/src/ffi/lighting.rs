//! Lighting entry points (GL 1.5 §2.14, §6.1.3): glLight{f,i}\[v\],
//! glGetLight{f,i}v, glMaterial{f,i}\[v\], glGetMaterial{f,i}v,
//! glLightModel{f,i}\[v\] and glColorMaterial; and the lighting state glGet
//! reports (GL_MAX_LIGHTS, GL_LIGHT_MODEL_*, GL_COLOR_MATERIAL_FACE and
//! _PARAMETER).
//!
//! Errors, per §2.14 and the manual pages: GL_INVALID_ENUM for a light past
//! GL_LIGHT7, an unknown parameter or value, a vector parameter given to a
//! scalar form (glLightf(…, GL_POSITION, …)), and GL_FRONT_AND_BACK to
//! glGetMaterial; GL_INVALID_VALUE for a spot exponent or shininess outside
//! [0, 128], a spot cutoff outside [0, 90] other than 180, and a negative
//! attenuation; GL_INVALID_OPERATION between glBegin and glEnd, except for
//! glMaterial, which GL allows there. A NULL vector is ignored.
//!
//! The integer forms take colours as GL 1.5 table 2.6 maps signed
//! integers (2c + 1) / (2³² − 1), and everything else as it is; the
//! integer queries return colours as c · (2³¹ − 1) (as Mesa does) and the
//! rest rounded to the nearest integer.

use super::arrays::{int_to_float, Conversion};
use super::binding::OsContext;
use super::decode::GlEnum;
use super::query::Value;
use super::texture::color_to_int;
use super::{decode, fail, gl_cmd, refuse_in_begin, with_gl, write_out};
use crate::gl::*;
use crate::{GlError, GlState, LightModelParam, LightParam, MaterialParam};
use parvo::pipeline::{ColorControl, ColorMaterialMode, Face, MAX_LIGHTS};

/// How many values a parameter has and whether they are a colour.
#[derive(Clone, Copy)]
struct Shape {
    len: usize,
    color: bool,
}

const COLOR: Shape = Shape {
    len: 4,
    color: true,
};
const SCALAR: Shape = Shape {
    len: 1,
    color: false,
};

/// A parameter's values: `read(shape)` yields them, or `None` for a
/// scalar form given a vector parameter (GL_INVALID_ENUM).
type Read<'a> = &'a dyn Fn(Shape) -> Option<[f32; 4]>;

/// The scalar forms' reader: one value, taken as it is.
fn scalar(v: f32) -> impl Fn(Shape) -> Option<[f32; 4]> {
    move |s: Shape| (s.len == 1).then_some([v, 0.0, 0.0, 0.0])
}

/// The float vector forms' reader.
///
/// # Safety
/// `p` must be non-NULL and hold the parameter's values.
unsafe fn floats(p: *const GLfloat) -> impl Fn(Shape) -> Option<[f32; 4]> {
    move |s: Shape| {
        let mut out = [0.0; 4];
        for (k, o) in out.iter_mut().enumerate().take(s.len) {
            // SAFETY: `p` holds the parameter's values, per the contract.
            *o = unsafe { p.add(k).read_unaligned() };
        }
        Some(out)
    }
}

/// The integer vector forms' reader: colours normalized (table 2.6),
/// other values as they are.
///
/// # Safety
/// `p` must be non-NULL and hold the parameter's values.
unsafe fn ints(p: *const GLint) -> impl Fn(Shape) -> Option<[f32; 4]> {
    move |s: Shape| {
        let mut out = [0.0; 4];
        for (k, o) in out.iter_mut().enumerate().take(s.len) {
            // SAFETY: `p` holds the parameter's values, per the contract.
            let v = unsafe { p.add(k).read_unaligned() } as i64;
            *o = if s.color {
                int_to_float(v, 32, true, Conversion::Normalized)
            } else {
                v as f32
            };
        }
        Some(out)
    }
}

/// A reader over values read now, when the command is issued (display
/// lists keep values, not pointers): `read` at `shape`, or nothing for a
/// parameter without one (the command then fails when executed).
fn eager(
    read: impl Fn(Shape) -> Option<[f32; 4]>,
    shape: Option<Shape>,
) -> impl Fn(Shape) -> Option<[f32; 4]> + Send + Sync {
    let v = shape.and_then(read);
    move |_| v
}

/// The shape of glLightModel's `pname`.
fn light_model_shape(pname: GLenum) -> Option<Shape> {
    match pname {
        GL_LIGHT_MODEL_AMBIENT => Some(COLOR),
        GL_LIGHT_MODEL_LOCAL_VIEWER | GL_LIGHT_MODEL_TWO_SIDE | GL_LIGHT_MODEL_COLOR_CONTROL => {
            Some(SCALAR)
        }
        _ => None,
    }
}

/// The index of light `light`, recording GL_INVALID_ENUM past GL_LIGHT7.
fn light_index(os: &mut OsContext, light: GLenum) -> Option<usize> {
    let i = light.wrapping_sub(GL_LIGHT0) as usize;
    if i < MAX_LIGHTS {
        Some(i)
    } else {
        fail(os, GlError::InvalidEnum);
        None
    }
}

/// The shape of glLight's `pname`.
fn light_shape(pname: GLenum) -> Option<Shape> {
    Some(match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR => COLOR,
        GL_POSITION => Shape {
            len: 4,
            color: false,
        },
        GL_SPOT_DIRECTION => Shape {
            len: 3,
            color: false,
        },
        GL_SPOT_EXPONENT
        | GL_SPOT_CUTOFF
        | GL_CONSTANT_ATTENUATION
        | GL_LINEAR_ATTENUATION
        | GL_QUADRATIC_ATTENUATION => SCALAR,
        _ => return None,
    })
}

fn light(os: &mut OsContext, light: GLenum, pname: GLenum, read: Read) {
    if refuse_in_begin(os) {
        return;
    }
    let Some(i) = light_index(os, light) else {
        return;
    };
    let Some(shape) = light_shape(pname) else {
        return fail(os, GlError::InvalidEnum);
    };
    let Some(v) = read(shape) else {
        return fail(os, GlError::InvalidEnum);
    };
    let param = match pname {
        GL_AMBIENT => LightParam::Ambient(v),
        GL_DIFFUSE => LightParam::Diffuse(v),
        GL_SPECULAR => LightParam::Specular(v),
        GL_POSITION => LightParam::Position(v),
        GL_SPOT_DIRECTION => LightParam::SpotDirection([v[0], v[1], v[2]]),
        GL_SPOT_EXPONENT => LightParam::SpotExponent(v[0]),
        GL_SPOT_CUTOFF => LightParam::SpotCutoff(v[0]),
        GL_CONSTANT_ATTENUATION => LightParam::ConstantAttenuation(v[0]),
        GL_LINEAR_ATTENUATION => LightParam::LinearAttenuation(v[0]),
        _ => LightParam::QuadraticAttenuation(v[0]),
    };
    let _ = os.gl.light(i, param);
}

/// `glLightf`: a scalar parameter of `light` (GL_SPOT_EXPONENT,
/// GL_SPOT_CUTOFF, GL_*_ATTENUATION).
#[no_mangle]
pub extern "C" fn glLightf(l: GLenum, pname: GLenum, param: GLfloat) {
    gl_cmd(move |os| light(os, l, pname, &scalar(param)))
}

/// `glLighti`: glLightf with an integer.
#[no_mangle]
pub extern "C" fn glLighti(l: GLenum, pname: GLenum, param: GLint) {
    gl_cmd(move |os| light(os, l, pname, &scalar(param as f32)))
}

/// `glLightfv`: any parameter of `light`; GL_POSITION and
/// GL_SPOT_DIRECTION are transformed by the current modelview matrix.
/// NULL is ignored.
///
/// # Safety
/// `params` must be NULL or hold the parameter's values (4 for a colour
/// or the position, 3 for the spot direction).
#[no_mangle]
pub unsafe extern "C" fn glLightfv(l: GLenum, pname: GLenum, params: *const GLfloat) {
    if params.is_null() {
        return;
    }
    // SAFETY: non-NULL, holding the values, per the contract.
    let read = eager(unsafe { floats(params) }, light_shape(pname));
    gl_cmd(move |os| light(os, l, pname, &read))
}

/// `glLightiv`: glLightfv with integers (colours normalized).
///
/// # Safety
/// As [`glLightfv`].
#[no_mangle]
pub unsafe extern "C" fn glLightiv(l: GLenum, pname: GLenum, params: *const GLint) {
    if params.is_null() {
        return;
    }
    // SAFETY: non-NULL, holding the values, per the contract.
    let read = eager(unsafe { ints(params) }, light_shape(pname));
    gl_cmd(move |os| light(os, l, pname, &read))
}

/// A queried parameter's values and shape.
fn get_light(os: &mut OsContext, light: GLenum, pname: GLenum) -> Option<(Shape, [f32; 4])> {
    if refuse_in_begin(os) {
        return None;
    }
    let i = light_index(os, light)?;
    let Some(shape) = light_shape(pname) else {
        fail(os, GlError::InvalidEnum);
        return None;
    };
    let l = os.gl.get_light(i).ok()?;
    let d = l.spot_direction;
    let v = match pname {
        GL_AMBIENT => l.ambient,
        GL_DIFFUSE => l.diffuse,
        GL_SPECULAR => l.specular,
        GL_POSITION => l.position,
        GL_SPOT_DIRECTION => [d[0], d[1], d[2], 0.0],
        GL_SPOT_EXPONENT => [l.spot_exponent, 0.0, 0.0, 0.0],
        GL_SPOT_CUTOFF => [l.spot_cutoff, 0.0, 0.0, 0.0],
        GL_CONSTANT_ATTENUATION => [l.constant_attenuation, 0.0, 0.0, 0.0],
        GL_LINEAR_ATTENUATION => [l.linear_attenuation, 0.0, 0.0, 0.0],
        _ => [l.quadratic_attenuation, 0.0, 0.0, 0.0],
    };
    Some((shape, v))
}

/// The integer form of queried values.
fn to_ints(shape: Shape, v: [f32; 4]) -> Vec<GLint> {
    v[..shape.len]
        .iter()
        .map(|&x| {
            if shape.color {
                color_to_int(x)
            } else {
                // `as` saturates, and takes NaN to 0.
                x.round() as GLint
            }
        })
        .collect()
}

/// `glGetLightfv`: the position and spot direction in eye space, as
/// stored. NULL `params` is ignored.
///
/// # Safety
/// `params` must be NULL or have room for the values (up to 4).
#[no_mangle]
pub unsafe extern "C" fn glGetLightfv(l: GLenum, pname: GLenum, params: *mut GLfloat) {
    with_gl((), |os| {
        if let Some((shape, v)) = get_light(os, l, pname) {
            // SAFETY: room for the values, per the contract.
            unsafe { write_out(params, &v[..shape.len]) };
        }
    })
}

/// `glGetLightiv`: colours as c · (2³¹ − 1), the rest rounded.
///
/// # Safety
/// As [`glGetLightfv`].
#[no_mangle]
pub unsafe extern "C" fn glGetLightiv(l: GLenum, pname: GLenum, params: *mut GLint) {
    with_gl((), |os| {
        if let Some((shape, v)) = get_light(os, l, pname) {
            // SAFETY: room for the values, per the contract.
            unsafe { write_out(params, &to_ints(shape, v)) };
        }
    })
}

/// The shape of glMaterial's `pname`; GL_COLOR_INDEXES (colour-index
/// lighting, accepted and unused) has three.
fn material_shape(pname: GLenum) -> Option<Shape> {
    Some(match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE => COLOR,
        GL_SHININESS => SCALAR,
        GL_COLOR_INDEXES => Shape {
            len: 3,
            color: false,
        },
        _ => return None,
    })
}

fn material(os: &mut OsContext, face: GLenum, pname: GLenum, read: Read) {
    let Some(f) = super::decode_any::<Face>(&mut os.gl, face) else {
        return;
    };
    let Some(shape) = material_shape(pname) else {
        return fail(os, GlError::InvalidEnum);
    };
    let Some(v) = read(shape) else {
        return fail(os, GlError::InvalidEnum);
    };
    let param = match pname {
        GL_AMBIENT => MaterialParam::Ambient(v),
        GL_DIFFUSE => MaterialParam::Diffuse(v),
        GL_SPECULAR => MaterialParam::Specular(v),
        GL_EMISSION => MaterialParam::Emission(v),
        GL_AMBIENT_AND_DIFFUSE => MaterialParam::AmbientAndDiffuse(v),
        GL_SHININESS => MaterialParam::Shininess(v[0]),
        _ => return,
    };
    let _ = os.gl.material(f, param);
}

/// `glMaterialf`: GL_SHININESS of `face` (allowed between glBegin and
/// glEnd).
#[no_mangle]
pub extern "C" fn glMaterialf(face: GLenum, pname: GLenum, param: GLfloat) {
    gl_cmd(move |os| material(os, face, pname, &scalar(param)))
}

/// `glMateriali`: glMaterialf with an integer.
#[no_mangle]
pub extern "C" fn glMateriali(face: GLenum, pname: GLenum, param: GLint) {
    gl_cmd(move |os| material(os, face, pname, &scalar(param as f32)))
}

/// `glMaterialfv`: any material parameter of `face`. NULL is ignored.
///
/// # Safety
/// `params` must be NULL or hold the parameter's values (4 for a colour).
#[no_mangle]
pub unsafe extern "C" fn glMaterialfv(face: GLenum, pname: GLenum, params: *const GLfloat) {
    if params.is_null() {
        return;
    }
    // SAFETY: non-NULL, holding the values, per the contract.
    let read = eager(unsafe { floats(params) }, material_shape(pname));
    gl_cmd(move |os| material(os, face, pname, &read))
}

/// `glMaterialiv`: glMaterialfv with integers (colours normalized).
///
/// # Safety
/// As [`glMaterialfv`].
#[no_mangle]
pub unsafe extern "C" fn glMaterialiv(face: GLenum, pname: GLenum, params: *const GLint) {
    if params.is_null() {
        return;
    }
    // SAFETY: non-NULL, holding the values, per the contract.
    let read = eager(unsafe { ints(params) }, material_shape(pname));
    gl_cmd(move |os| material(os, face, pname, &read))
}

fn get_material(os: &mut OsContext, face: GLenum, pname: GLenum) -> Option<(Shape, [f32; 4])> {
    let f = decode::<Face>(os, face)?;
    let Some(shape) = material_shape(pname).filter(|_| pname != GL_AMBIENT_AND_DIFFUSE) else {
        fail(os, GlError::InvalidEnum);
        return None;
    };
    let m = os.gl.get_material(f).ok()?;
    Some((
        shape,
        match pname {
            GL_AMBIENT => m.ambient,
            GL_DIFFUSE => m.diffuse,
            GL_SPECULAR => m.specular,
            GL_EMISSION => m.emission,
            GL_SHININESS => [m.shininess, 0.0, 0.0, 0.0],
            // The colour-index material's initial (0, 1, 1).
            _ => [0.0, 1.0, 1.0, 0.0],
        },
    ))
}

/// `glGetMaterialfv`: GL_FRONT or GL_BACK (GL_INVALID_ENUM for
/// GL_FRONT_AND_BACK). NULL `params` is ignored.
///
/// # Safety
/// `params` must be NULL or have room for the values (up to 4).
#[no_mangle]
pub unsafe extern "C" fn glGetMaterialfv(face: GLenum, pname: GLenum, params: *mut GLfloat) {
    with_gl((), |os| {
        if let Some((shape, v)) = get_material(os, face, pname) {
            // SAFETY: room for the values, per the contract.
            unsafe { write_out(params, &v[..shape.len]) };
        }
    })
}

/// `glGetMaterialiv`: colours as c · (2³¹ − 1), the shininess rounded.
///
/// # Safety
/// As [`glGetMaterialfv`].
#[no_mangle]
pub unsafe extern "C" fn glGetMaterialiv(face: GLenum, pname: GLenum, params: *mut GLint) {
    with_gl((), |os| {
        if let Some((shape, v)) = get_material(os, face, pname) {
            // SAFETY: room for the values, per the contract.
            unsafe { write_out(params, &to_ints(shape, v)) };
        }
    })
}

fn light_model(os: &mut OsContext, pname: GLenum, read: Read) {
    if refuse_in_begin(os) {
        return;
    }
    let Some(shape) = light_model_shape(pname) else {
        return fail(os, GlError::InvalidEnum);
    };
    let Some(v) = read(shape) else {
        return fail(os, GlError::InvalidEnum);
    };
    let param = match pname {
        GL_LIGHT_MODEL_AMBIENT => LightModelParam::Ambient(v),
        GL_LIGHT_MODEL_LOCAL_VIEWER => LightModelParam::LocalViewer(v[0] != 0.0),
        GL_LIGHT_MODEL_TWO_SIDE => LightModelParam::TwoSide(v[0] != 0.0),
        _ => {
            // An enum passed as a float is its integer value.
            let Some(cc) = super::decode_any::<ColorControl>(&mut os.gl, v[0] as GLenum) else {
                return;
            };
            LightModelParam::ColorControl(cc)
        }
    };
    let _ = os.gl.light_model(param);
}

/// `glLightModelf`: GL_LIGHT_MODEL_LOCAL_VIEWER, _TWO_SIDE (nonzero is
/// true) or _COLOR_CONTROL.
#[no_mangle]
pub extern "C" fn glLightModelf(pname: GLenum, param: GLfloat) {
    gl_cmd(move |os| light_model(os, pname, &scalar(param)))
}

/// `glLightModeli`: glLightModelf with an integer.
#[no_mangle]
pub extern "C" fn glLightModeli(pname: GLenum, param: GLint) {
    gl_cmd(move |os| light_model(os, pname, &scalar(param as f32)))
}

/// `glLightModelfv`: any light model parameter (GL_LIGHT_MODEL_AMBIENT
/// takes 4 values). NULL is ignored.
///
/// # Safety
/// `params` must be NULL or hold the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glLightModelfv(pname: GLenum, params: *const GLfloat) {
    if params.is_null() {
        return;
    }
    // SAFETY: non-NULL, holding the values, per the contract.
    let read = eager(unsafe { floats(params) }, light_model_shape(pname));
    gl_cmd(move |os| light_model(os, pname, &read))
}

/// `glLightModeliv`: glLightModelfv with integers (the ambient colour
/// normalized).
///
/// # Safety
/// As [`glLightModelfv`].
#[no_mangle]
pub unsafe extern "C" fn glLightModeliv(pname: GLenum, params: *const GLint) {
    if params.is_null() {
        return;
    }
    // SAFETY: non-NULL, holding the values, per the contract.
    let read = eager(unsafe { ints(params) }, light_model_shape(pname));
    gl_cmd(move |os| light_model(os, pname, &read))
}

/// `glColorMaterial`: which material components of which faces track the
/// current colour while GL_COLOR_MATERIAL is enabled.
#[no_mangle]
pub extern "C" fn glColorMaterial(face: GLenum, mode: GLenum) {
    gl_cmd(move |os| {
        let Some(f) = decode::<Face>(os, face) else {
            return;
        };
        let Some(m) = super::decode_any::<ColorMaterialMode>(&mut os.gl, mode) else {
            return;
        };
        let _ = os.gl.color_material(f, m);
    })
}

/// The lighting state glGet reports for `pname`, if it is lighting state
/// (the capabilities are reported with the others).
pub(crate) fn query(s: &GlState, pname: GLenum) -> Option<Vec<Value>> {
    let l = &s.lighting;
    Some(match pname {
        GL_MAX_LIGHTS => vec![Value::Int(MAX_LIGHTS as i64)],
        GL_LIGHT_MODEL_AMBIENT => l
            .model
            .ambient
            .iter()
            .map(|&x| Value::Norm(x as f64))
            .collect(),
        GL_LIGHT_MODEL_LOCAL_VIEWER => vec![Value::Bool(l.model.local_viewer)],
        GL_LIGHT_MODEL_TWO_SIDE => vec![Value::Bool(l.model.two_side)],
        GL_LIGHT_MODEL_COLOR_CONTROL => vec![Value::Int(l.model.color_control.to_gl() as i64)],
        GL_COLOR_MATERIAL_FACE => vec![Value::Int(l.color_material.face.to_gl() as i64)],
        GL_COLOR_MATERIAL_PARAMETER => vec![Value::Int(l.color_material.mode.to_gl() as i64)],
        _ => return None,
    })
}

exports! {
    glLightf,
    glLighti,
    glLightfv,
    glLightiv,
    glGetLightfv,
    glGetLightiv,
    glMaterialf,
    glMateriali,
    glMaterialfv,
    glMaterialiv,
    glGetMaterialfv,
    glGetMaterialiv,
    glLightModelf,
    glLightModeli,
    glLightModelfv,
    glLightModeliv,
    glColorMaterial,
}
