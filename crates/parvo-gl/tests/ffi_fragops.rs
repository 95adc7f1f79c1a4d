//! Blending beyond glBlendFunc and the logical operation through the C ABI
//! (GL 1.5 §4.1.7, §4.1.10): glBlendEquation(EXT), glBlendColor(EXT),
//! glBlendFuncSeparate(EXT), glLogicOp with GL_COLOR_LOGIC_OP, their glGet
//! state (§6.2, table 6.21), their GL errors, the entry points in
//! OSMesaGetProcAddress, and whole draws.

mod ffi_common;
use ffi_common::*;
use std::ffi::CString;

fn get_i(pname: GLenum) -> [GLint; 4] {
    let mut v = [-7; 4];
    // SAFETY: room for four values.
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    v
}

fn get_f(pname: GLenum) -> [GLfloat; 4] {
    let mut v = [-7.0; 4];
    // SAFETY: room for four values.
    unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
    v
}

/// Table 6.21's initial values, and each command's state read back.
#[test]
fn state_and_queries() {
    let _s = Session::new(4, 4);
    assert_eq!(get_i(GL_BLEND_EQUATION)[0], GL_FUNC_ADD as GLint);
    assert_eq!(get_i(GL_BLEND_SRC_RGB)[0], GL_ONE as GLint);
    assert_eq!(get_i(GL_BLEND_DST_ALPHA)[0], GL_ZERO as GLint);
    assert_eq!(get_f(GL_BLEND_COLOR), [0.0; 4]);
    assert_eq!(get_i(GL_LOGIC_OP_MODE)[0], GL_COPY as GLint);
    assert_eq!(glIsEnabled(GL_COLOR_LOGIC_OP), GL_FALSE);

    glBlendFuncSeparate(
        GL_SRC_ALPHA,
        GL_ONE_MINUS_SRC_ALPHA,
        GL_ONE,
        GL_CONSTANT_ALPHA,
    );
    assert_eq!(get_i(GL_BLEND_SRC)[0], GL_SRC_ALPHA as GLint);
    assert_eq!(get_i(GL_BLEND_DST)[0], GL_ONE_MINUS_SRC_ALPHA as GLint);
    assert_eq!(get_i(GL_BLEND_SRC_RGB)[0], GL_SRC_ALPHA as GLint);
    assert_eq!(get_i(GL_BLEND_DST_RGB)[0], GL_ONE_MINUS_SRC_ALPHA as GLint);
    assert_eq!(get_i(GL_BLEND_SRC_ALPHA)[0], GL_ONE as GLint);
    assert_eq!(get_i(GL_BLEND_DST_ALPHA)[0], GL_CONSTANT_ALPHA as GLint);
    // glBlendFunc sets both.
    glBlendFunc(GL_DST_COLOR, GL_ZERO);
    assert_eq!(get_i(GL_BLEND_SRC_ALPHA)[0], GL_DST_COLOR as GLint);
    assert_eq!(get_i(GL_BLEND_DST_ALPHA)[0], GL_ZERO as GLint);
    glBlendFuncSeparateEXT(GL_ONE, GL_ONE, GL_ZERO, GL_ZERO);
    assert_eq!(get_i(GL_BLEND_SRC_ALPHA)[0], GL_ZERO as GLint);

    for eq in [
        GL_FUNC_SUBTRACT,
        GL_FUNC_REVERSE_SUBTRACT,
        GL_MIN,
        GL_MAX,
        GL_FUNC_ADD,
    ] {
        glBlendEquation(eq);
        assert_eq!(get_i(GL_BLEND_EQUATION)[0], eq as GLint);
    }
    glBlendEquationEXT(GL_MAX);
    assert_eq!(get_i(GL_BLEND_EQUATION)[0], GL_MAX as GLint);

    glBlendColor(0.25, 0.5, -1.0, 2.0);
    assert_eq!(get_f(GL_BLEND_COLOR), [0.25, 0.5, 0.0, 1.0]);
    glBlendColorEXT(1.0, 0.0, 0.5, 0.75);
    assert_eq!(get_f(GL_BLEND_COLOR), [1.0, 0.0, 0.5, 0.75]);

    for op in GL_CLEAR..=GL_SET {
        glLogicOp(op);
        assert_eq!(get_i(GL_LOGIC_OP_MODE)[0], op as GLint);
    }
    glEnable(GL_COLOR_LOGIC_OP);
    assert_eq!(glIsEnabled(GL_COLOR_LOGIC_OP), GL_TRUE);
    let mut b = [7u8; 1];
    // SAFETY: one value.
    unsafe { glGetBooleanv(GL_COLOR_LOGIC_OP, b.as_mut_ptr()) };
    assert_eq!(b[0], GL_TRUE);
    expect_error(GL_NO_ERROR);
}

/// GL_INVALID_ENUM for unknown equations, factors and operations and for
/// GL_SRC_ALPHA_SATURATE as a destination; GL_INVALID_OPERATION between
/// glBegin and glEnd; a refused command changes nothing.
#[test]
fn errors() {
    let _s = Session::new(4, 4);
    glBlendEquation(GL_ONE);
    expect_error(GL_INVALID_ENUM);
    glBlendEquation(0x800C);
    expect_error(GL_INVALID_ENUM);
    assert_eq!(get_i(GL_BLEND_EQUATION)[0], GL_FUNC_ADD as GLint);
    glBlendFuncSeparate(GL_ONE, GL_SRC_ALPHA_SATURATE, GL_ONE, GL_ONE);
    expect_error(GL_INVALID_ENUM);
    glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_SRC_ALPHA_SATURATE);
    expect_error(GL_INVALID_ENUM);
    glBlendFuncSeparate(GL_ONE, GL_ONE, GL_FUNC_ADD, GL_ONE);
    expect_error(GL_INVALID_ENUM);
    assert_eq!(get_i(GL_BLEND_DST_RGB)[0], GL_ZERO as GLint);
    glLogicOp(0x1510);
    expect_error(GL_INVALID_ENUM);
    glLogicOp(GL_ZERO);
    expect_error(GL_INVALID_ENUM);
    assert_eq!(get_i(GL_LOGIC_OP_MODE)[0], GL_COPY as GLint);
    glBlendFunc(GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA);
    expect_error(GL_NO_ERROR);
    glBegin(GL_TRIANGLES);
    glBlendEquation(GL_MIN);
    glBlendColor(1.0, 1.0, 1.0, 1.0);
    glLogicOp(GL_XOR);
    glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
    glEnd();
    expect_error(GL_INVALID_OPERATION);
    assert_eq!(get_i(GL_BLEND_EQUATION)[0], GL_FUNC_ADD as GLint);
    assert_eq!(get_f(GL_BLEND_COLOR), [0.0; 4]);
}

/// Every new entry point is reachable through OSMesaGetProcAddress.
#[test]
fn proc_addresses() {
    for name in [
        "glBlendEquation",
        "glBlendEquationEXT",
        "glBlendColor",
        "glBlendColorEXT",
        "glBlendFuncSeparate",
        "glBlendFuncSeparateEXT",
        "glLogicOp",
    ] {
        let c = CString::new(name).unwrap();
        // SAFETY: a NUL-terminated name.
        assert!(
            unsafe { OSMesaGetProcAddress(c.as_ptr()) }.is_some(),
            "{name}"
        );
    }
}

/// Whole draws: reverse subtract with the constant colour, then XOR
/// (replacing that blending) twice, which restores the pixel.
#[test]
fn draws() {
    let s = Session::new(8, 8);
    pixel_projection(8, 8);
    glClearColor(0.5, 0.5, 0.5, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendColor(0.0, 0.0, 0.0, 0.5);
    glBlendFuncSeparate(GL_CONSTANT_ALPHA, GL_ONE, GL_ZERO, GL_ONE);
    glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
    glColor4f(1.0, 0.4, 0.0, 0.0);
    rect(0.0, 0.0, 4.0, 8.0);
    glFinish();
    // d − s·½: 128 − 127.5, 128 − 51, 128; alpha kept.
    assert_eq!(s.pixel(1, 1), [1, 77, 128, 255]);
    assert_eq!(s.pixel(6, 1), [128, 128, 128, 255]);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glColor4ub(0xF0, 0x0F, 0xFF, 0x00);
    rect(0.0, 0.0, 8.0, 8.0);
    glFinish();
    assert_eq!(s.pixel(1, 1), [1 ^ 0xF0, 77 ^ 0x0F, 128 ^ 0xFF, 255]);
    assert_eq!(s.pixel(6, 1), [128 ^ 0xF0, 128 ^ 0x0F, 128 ^ 0xFF, 255]);
    rect(0.0, 0.0, 8.0, 8.0);
    glFinish();
    assert_eq!(s.pixel(1, 1), [1, 77, 128, 255]);
    glDisable(GL_COLOR_LOGIC_OP);
    glBlendEquation(GL_MIN);
    glColor4f(0.0, 1.0, 1.0, 1.0);
    rect(0.0, 0.0, 8.0, 8.0);
    glFinish();
    assert_eq!(s.pixel(6, 1), [0, 128, 128, 255]);
    expect_error(GL_NO_ERROR);
}
