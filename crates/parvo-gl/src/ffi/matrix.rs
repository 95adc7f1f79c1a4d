//! Matrix entry points (GL 1.5 §2.11.2): glMatrixMode, glLoadIdentity,
//! glLoadMatrix, glMultMatrix, glPushMatrix, glPopMatrix, glTranslate,
//! glRotate, glScale, glFrustum, glOrtho; and GL 1.3's glLoadTransposeMatrix
//! and glMultTransposeMatrix (ARB_transpose_matrix).

use super::{fail, gl_cmd, read_vec, refuse_in_begin};
use crate::gl::*;
use crate::{GlError, MatrixMode};

/// `glMatrixMode`: GL_MODELVIEW, GL_PROJECTION or GL_TEXTURE; other values
/// are GL_INVALID_ENUM.
#[no_mangle]
pub extern "C" fn glMatrixMode(mode: GLenum) {
    gl_cmd(move |os| {
        if refuse_in_begin(os) {
            return;
        }
        let m = match mode {
            GL_MODELVIEW => MatrixMode::Modelview,
            GL_PROJECTION => MatrixMode::Projection,
            GL_TEXTURE => MatrixMode::Texture,
            _ => return fail(os, GlError::InvalidEnum),
        };
        let _ = os.gl.matrix_mode(m);
    })
}

/// `glLoadIdentity`.
#[no_mangle]
pub extern "C" fn glLoadIdentity() {
    gl_cmd(move |os| {
        let _ = os.gl.load_identity();
    })
}

/// `glLoadMatrixf`: 16 values, column-major. NULL is ignored.
///
/// # Safety
/// `m` must be NULL or point to 16 floats.
#[no_mangle]
pub unsafe extern "C" fn glLoadMatrixf(m: *const GLfloat) {
    // SAFETY: NULL or 16 floats, per the contract.
    let Some(m) = (unsafe { read_vec::<f32, 16>(m) }) else {
        return;
    };
    gl_cmd(move |os| {
        let _ = os.gl.load_matrixf(&m);
    })
}

/// `glLoadMatrixd`: 16 values, column-major. NULL is ignored.
///
/// # Safety
/// `m` must be NULL or point to 16 doubles.
#[no_mangle]
pub unsafe extern "C" fn glLoadMatrixd(m: *const GLdouble) {
    // SAFETY: NULL or 16 doubles, per the contract.
    let Some(m) = (unsafe { read_vec::<f64, 16>(m) }) else {
        return;
    };
    gl_cmd(move |os| {
        let _ = os.gl.load_matrixd(&m);
    })
}

/// `glMultMatrixf`: multiplies the current matrix on the right. NULL is
/// ignored.
///
/// # Safety
/// `m` must be NULL or point to 16 floats.
#[no_mangle]
pub unsafe extern "C" fn glMultMatrixf(m: *const GLfloat) {
    // SAFETY: NULL or 16 floats, per the contract.
    let Some(m) = (unsafe { read_vec::<f32, 16>(m) }) else {
        return;
    };
    gl_cmd(move |os| {
        let _ = os.gl.mult_matrixf(&m);
    })
}

/// `glMultMatrixd`. NULL is ignored.
///
/// # Safety
/// `m` must be NULL or point to 16 doubles.
#[no_mangle]
pub unsafe extern "C" fn glMultMatrixd(m: *const GLdouble) {
    // SAFETY: NULL or 16 doubles, per the contract.
    let Some(m) = (unsafe { read_vec::<f64, 16>(m) }) else {
        return;
    };
    gl_cmd(move |os| {
        let _ = os.gl.mult_matrixd(&m);
    })
}

/// `glPushMatrix`: GL_STACK_OVERFLOW when the stack is full.
#[no_mangle]
pub extern "C" fn glPushMatrix() {
    gl_cmd(move |os| {
        let _ = os.gl.push_matrix();
    })
}

/// `glPopMatrix`: GL_STACK_UNDERFLOW when one matrix is left.
#[no_mangle]
pub extern "C" fn glPopMatrix() {
    gl_cmd(move |os| {
        let _ = os.gl.pop_matrix();
    })
}

/// `glTranslatef`.
#[no_mangle]
pub extern "C" fn glTranslatef(x: GLfloat, y: GLfloat, z: GLfloat) {
    gl_cmd(move |os| {
        let _ = os.gl.translatef(x, y, z);
    })
}

/// `glTranslated`.
#[no_mangle]
pub extern "C" fn glTranslated(x: GLdouble, y: GLdouble, z: GLdouble) {
    gl_cmd(move |os| {
        let _ = os.gl.translated(x, y, z);
    })
}

/// `glRotatef`: `angle` degrees about (x, y, z).
#[no_mangle]
pub extern "C" fn glRotatef(angle: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) {
    gl_cmd(move |os| {
        let _ = os.gl.rotatef(angle, x, y, z);
    })
}

/// `glRotated`.
#[no_mangle]
pub extern "C" fn glRotated(angle: GLdouble, x: GLdouble, y: GLdouble, z: GLdouble) {
    gl_cmd(move |os| {
        let _ = os.gl.rotated(angle, x, y, z);
    })
}

/// `glScalef`.
#[no_mangle]
pub extern "C" fn glScalef(x: GLfloat, y: GLfloat, z: GLfloat) {
    gl_cmd(move |os| {
        let _ = os.gl.scalef(x, y, z);
    })
}

/// `glScaled`.
#[no_mangle]
pub extern "C" fn glScaled(x: GLdouble, y: GLdouble, z: GLdouble) {
    gl_cmd(move |os| {
        let _ = os.gl.scaled(x, y, z);
    })
}

/// `glFrustum`: GL_INVALID_VALUE for near or far ≤ 0, left = right,
/// bottom = top or near = far.
#[no_mangle]
pub extern "C" fn glFrustum(
    left: GLdouble,
    right: GLdouble,
    bottom: GLdouble,
    top: GLdouble,
    near: GLdouble,
    far: GLdouble,
) {
    gl_cmd(move |os| {
        let _ = os.gl.frustum(left, right, bottom, top, near, far);
    })
}

/// `glOrtho`: GL_INVALID_VALUE for left = right, bottom = top or near = far.
#[no_mangle]
pub extern "C" fn glOrtho(
    left: GLdouble,
    right: GLdouble,
    bottom: GLdouble,
    top: GLdouble,
    near: GLdouble,
    far: GLdouble,
) {
    gl_cmd(move |os| {
        let _ = os.gl.ortho(left, right, bottom, top, near, far);
    })
}

/// The column-major matrix of the row-major `m` (GL 1.5 §2.11.2: a
/// transposed load or multiply is the plain one of the transpose).
fn transposed<T: Copy>(m: [T; 16]) -> [T; 16] {
    let mut t = m;
    for row in 0..4 {
        for col in 0..4 {
            t[col * 4 + row] = m[row * 4 + col];
        }
    }
    t
}

/// `glLoadTransposeMatrixf` (GL 1.3): 16 values, row-major. NULL is ignored.
///
/// # Safety
/// `m` must be NULL or point to 16 floats.
#[no_mangle]
pub unsafe extern "C" fn glLoadTransposeMatrixf(m: *const GLfloat) {
    // SAFETY: NULL or 16 floats, per the contract.
    let Some(m) = (unsafe { read_vec::<f32, 16>(m) }) else {
        return;
    };
    let m = transposed(m);
    gl_cmd(move |os| {
        let _ = os.gl.load_matrixf(&m);
    })
}

/// `glLoadTransposeMatrixd` (GL 1.3): 16 values, row-major. NULL is ignored.
///
/// # Safety
/// `m` must be NULL or point to 16 doubles.
#[no_mangle]
pub unsafe extern "C" fn glLoadTransposeMatrixd(m: *const GLdouble) {
    // SAFETY: NULL or 16 doubles, per the contract.
    let Some(m) = (unsafe { read_vec::<f64, 16>(m) }) else {
        return;
    };
    let m = transposed(m);
    gl_cmd(move |os| {
        let _ = os.gl.load_matrixd(&m);
    })
}

/// `glMultTransposeMatrixf` (GL 1.3): 16 values, row-major. NULL is ignored.
///
/// # Safety
/// `m` must be NULL or point to 16 floats.
#[no_mangle]
pub unsafe extern "C" fn glMultTransposeMatrixf(m: *const GLfloat) {
    // SAFETY: NULL or 16 floats, per the contract.
    let Some(m) = (unsafe { read_vec::<f32, 16>(m) }) else {
        return;
    };
    let m = transposed(m);
    gl_cmd(move |os| {
        let _ = os.gl.mult_matrixf(&m);
    })
}

/// `glMultTransposeMatrixd` (GL 1.3): 16 values, row-major. NULL is ignored.
///
/// # Safety
/// `m` must be NULL or point to 16 doubles.
#[no_mangle]
pub unsafe extern "C" fn glMultTransposeMatrixd(m: *const GLdouble) {
    // SAFETY: NULL or 16 doubles, per the contract.
    let Some(m) = (unsafe { read_vec::<f64, 16>(m) }) else {
        return;
    };
    let m = transposed(m);
    gl_cmd(move |os| {
        let _ = os.gl.mult_matrixd(&m);
    })
}

exports! {
    glMatrixMode,
    glLoadIdentity,
    glLoadMatrixf,
    glLoadMatrixd,
    glMultMatrixf,
    glMultMatrixd,
    glPushMatrix,
    glPopMatrix,
    glTranslatef,
    glTranslated,
    glRotatef,
    glRotated,
    glScalef,
    glScaled,
    glFrustum,
    glOrtho,
    glLoadTransposeMatrixf,
    glLoadTransposeMatrixd,
    glMultTransposeMatrixf,
    glMultTransposeMatrixd;
    unsafe alias glLoadTransposeMatrixfARB => glLoadTransposeMatrixf(m: *const GLfloat);
    unsafe alias glLoadTransposeMatrixdARB => glLoadTransposeMatrixd(m: *const GLdouble);
    unsafe alias glMultTransposeMatrixfARB => glMultTransposeMatrixf(m: *const GLfloat);
    unsafe alias glMultTransposeMatrixdARB => glMultTransposeMatrixd(m: *const GLdouble);
}
