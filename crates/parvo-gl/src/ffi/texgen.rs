//! Texture-coordinate generation entry points (GL 1.5 §2.11.4, §6.1.3):
//! glTexGen{i,f,d}, glTexGen{i,f,d}v and glGetTexGen{i,f,d}v, on the
//! active texture unit.
//!
//! Errors, per §2.11.4 and the glTexGen manual page: GL_INVALID_ENUM for an
//! unknown coordinate, parameter or mode, for GL_SPHERE_MAP on r or q, for
//! GL_REFLECTION_MAP or GL_NORMAL_MAP on q, and for a plane given to a
//! scalar form (glTexGeni(…, GL_OBJECT_PLANE, …)); GL_INVALID_OPERATION
//! between glBegin and glEnd. A NULL vector is ignored.

use super::binding::OsContext;
use super::decode::GlEnum;
use super::{decode, fail, gl_cmd, with_gl, write_out};
use crate::gl::*;
use crate::{GlError, TexGenCoord, TexGenFunction, TexGenParam};

/// What glTexGen's `pname` names.
#[derive(Clone, Copy, PartialEq)]
enum Pname {
    Mode,
    ObjectPlane,
    EyePlane,
}

impl Pname {
    fn from_gl(pname: GLenum) -> Option<Pname> {
        Some(match pname {
            GL_TEXTURE_GEN_MODE => Pname::Mode,
            GL_OBJECT_PLANE => Pname::ObjectPlane,
            GL_EYE_PLANE => Pname::EyePlane,
            _ => return None,
        })
    }

    /// How many values the parameter has.
    fn len(self) -> usize {
        match self {
            Pname::Mode => 1,
            Pname::ObjectPlane | Pname::EyePlane => 4,
        }
    }
}

/// The glTexGen of `coord`/`pname`. `read(n)` yields the parameter's `n`
/// values, or `None` for a scalar form given a plane (GL_INVALID_ENUM).
fn tex_gen(
    os: &mut OsContext,
    coord: GLenum,
    pname: GLenum,
    read: impl FnOnce(usize) -> Option<[f64; 4]>,
) {
    let Some(k) = decode::<TexGenCoord>(os, coord) else {
        return;
    };
    let Some(p) = Pname::from_gl(pname) else {
        return fail(os, GlError::InvalidEnum);
    };
    let Some(v) = read(p.len()) else {
        return fail(os, GlError::InvalidEnum);
    };
    let plane = || v.map(|x| x as f32);
    let param = match p {
        Pname::Mode => {
            // An enum passed as a float or double is its integer value.
            let Some(f) = super::decode_any::<TexGenFunction>(&mut os.gl, v[0] as GLenum) else {
                return;
            };
            TexGenParam::Mode(f)
        }
        Pname::ObjectPlane => TexGenParam::ObjectPlane(plane()),
        Pname::EyePlane => TexGenParam::EyePlane(plane()),
    };
    let _ = os.gl.tex_gen(k, param);
}

/// The scalar forms' reader: one value, none for a plane.
fn scalar(param: f64) -> impl FnOnce(usize) -> Option<[f64; 4]> {
    move |n| (n == 1).then_some([param, 0.0, 0.0, 0.0])
}

/// The vector forms' reader over `params`.
///
/// # Safety
/// `params` must be non-NULL and hold the parameter's values.
unsafe fn vector<T: Copy + Into<f64>>(params: *const T) -> impl FnOnce(usize) -> Option<[f64; 4]> {
    move |n| {
        let mut out = [0.0; 4];
        for (k, o) in out.iter_mut().enumerate().take(n) {
            // SAFETY: `params` holds `n` values, per the contract.
            *o = unsafe { params.add(k).read_unaligned() }.into();
        }
        Some(out)
    }
}

/// A reader over the values of `pname` read now, when the command is
/// issued (display lists keep values, not pointers).
fn eager(
    read: impl FnOnce(usize) -> Option<[f64; 4]>,
    pname: GLenum,
) -> impl Fn(usize) -> Option<[f64; 4]> + Copy + Send + Sync {
    let v = Pname::from_gl(pname).and_then(|p| read(p.len()));
    move |_| v
}

/// `glTexGeni`: sets GL_TEXTURE_GEN_MODE of `coord` on the active unit.
#[no_mangle]
pub extern "C" fn glTexGeni(coord: GLenum, pname: GLenum, param: GLint) {
    gl_cmd(move |os| tex_gen(os, coord, pname, scalar(param as f64)))
}

/// `glTexGenf`: glTexGeni with the mode as a float.
#[no_mangle]
pub extern "C" fn glTexGenf(coord: GLenum, pname: GLenum, param: GLfloat) {
    gl_cmd(move |os| tex_gen(os, coord, pname, scalar(param as f64)))
}

/// `glTexGend`: glTexGeni with the mode as a double.
#[no_mangle]
pub extern "C" fn glTexGend(coord: GLenum, pname: GLenum, param: GLdouble) {
    gl_cmd(move |os| tex_gen(os, coord, pname, scalar(param)))
}

/// `glTexGeniv`: the mode, or a plane's four coefficients (taken as they
/// are, not normalized). NULL is ignored.
///
/// # Safety
/// `params` must be NULL or hold the parameter's values (4 for a plane).
#[no_mangle]
pub unsafe extern "C" fn glTexGeniv(coord: GLenum, pname: GLenum, params: *const GLint) {
    if params.is_null() {
        return;
    }
    // SAFETY: non-NULL, holding the parameter's values, per the contract.
    let read = eager(unsafe { vector(params) }, pname);
    gl_cmd(move |os| tex_gen(os, coord, pname, read))
}

/// `glTexGenfv`: the mode, or a plane's four coefficients. NULL is ignored.
///
/// # Safety
/// `params` must be NULL or hold the parameter's values (4 for a plane).
#[no_mangle]
pub unsafe extern "C" fn glTexGenfv(coord: GLenum, pname: GLenum, params: *const GLfloat) {
    if params.is_null() {
        return;
    }
    // SAFETY: non-NULL, holding the parameter's values, per the contract.
    let read = eager(unsafe { vector(params) }, pname);
    gl_cmd(move |os| tex_gen(os, coord, pname, read))
}

/// `glTexGendv`: the mode, or a plane's four coefficients (kept as floats).
/// NULL is ignored.
///
/// # Safety
/// `params` must be NULL or hold the parameter's values (4 for a plane).
#[no_mangle]
pub unsafe extern "C" fn glTexGendv(coord: GLenum, pname: GLenum, params: *const GLdouble) {
    if params.is_null() {
        return;
    }
    // SAFETY: non-NULL, holding the parameter's values, per the contract.
    let read = eager(unsafe { vector(params) }, pname);
    gl_cmd(move |os| tex_gen(os, coord, pname, read))
}

/// A glGetTexGen result.
enum Got {
    Mode(GLenum),
    Plane([f32; 4]),
}

/// The value of `pname` of the active unit's `coord` (`None` after
/// recording an error). The eye plane is reported as stored, in eye space.
fn get_tex_gen(os: &mut OsContext, coord: GLenum, pname: GLenum) -> Option<Got> {
    let k = decode::<TexGenCoord>(os, coord)?;
    let Some(p) = Pname::from_gl(pname) else {
        fail(os, GlError::InvalidEnum);
        return None;
    };
    let g = os.gl.get_tex_gen(k).ok()?;
    Some(match p {
        Pname::Mode => Got::Mode(g.function.to_gl()),
        Pname::ObjectPlane => Got::Plane(g.object_plane),
        Pname::EyePlane => Got::Plane(g.eye_plane),
    })
}

/// `glGetTexGeniv`: the mode, or a plane's coefficients rounded to the
/// nearest integer (GL 1.5 §6.1.2). NULL `params` is ignored.
///
/// # Safety
/// `params` must be NULL or have room for the values (4 for a plane).
#[no_mangle]
pub unsafe extern "C" fn glGetTexGeniv(coord: GLenum, pname: GLenum, params: *mut GLint) {
    with_gl((), |os| {
        let out: Vec<GLint> = match get_tex_gen(os, coord, pname) {
            None => return,
            Some(Got::Mode(m)) => vec![m as GLint],
            // `as` saturates, and takes NaN to 0.
            Some(Got::Plane(p)) => p.iter().map(|&x| x.round() as GLint).collect(),
        };
        // SAFETY: room for the values, per the contract.
        unsafe { write_out(params, &out) };
    })
}

/// `glGetTexGenfv`. NULL `params` is ignored.
///
/// # Safety
/// `params` must be NULL or have room for the values (4 for a plane).
#[no_mangle]
pub unsafe extern "C" fn glGetTexGenfv(coord: GLenum, pname: GLenum, params: *mut GLfloat) {
    with_gl((), |os| {
        let out: Vec<GLfloat> = match get_tex_gen(os, coord, pname) {
            None => return,
            Some(Got::Mode(m)) => vec![m as GLfloat],
            Some(Got::Plane(p)) => p.to_vec(),
        };
        // SAFETY: room for the values, per the contract.
        unsafe { write_out(params, &out) };
    })
}

/// `glGetTexGendv`. NULL `params` is ignored.
///
/// # Safety
/// `params` must be NULL or have room for the values (4 for a plane).
#[no_mangle]
pub unsafe extern "C" fn glGetTexGendv(coord: GLenum, pname: GLenum, params: *mut GLdouble) {
    with_gl((), |os| {
        let out: Vec<GLdouble> = match get_tex_gen(os, coord, pname) {
            None => return,
            Some(Got::Mode(m)) => vec![m as GLdouble],
            Some(Got::Plane(p)) => p.iter().map(|&x| x as GLdouble).collect(),
        };
        // SAFETY: room for the values, per the contract.
        unsafe { write_out(params, &out) };
    })
}

exports! {
    glTexGeni,
    glTexGenf,
    glTexGend,
    glTexGeniv,
    glTexGenfv,
    glTexGendv,
    glGetTexGeniv,
    glGetTexGenfv,
    glGetTexGendv,
}
