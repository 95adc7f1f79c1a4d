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

/// Fog (GL 1.5 §3.10, table 6.9): initial state, glFog* and glFogCoord*
/// read back, GL_FOG_HINT recorded, the errors.
#[test]
fn fog_state_and_errors() {
    let _s = Session::new(4, 4);
    assert_eq!(glIsEnabled(GL_FOG), GL_FALSE);
    assert_eq!(get_i(GL_FOG_MODE)[0], GL_EXP as GLint);
    assert_eq!(get_f(GL_FOG_DENSITY)[0], 1.0);
    assert_eq!(get_f(GL_FOG_START)[0], 0.0);
    assert_eq!(get_f(GL_FOG_END)[0], 1.0);
    assert_eq!(get_f(GL_FOG_COLOR), [0.0; 4]);
    assert_eq!(
        get_i(GL_FOG_COORDINATE_SOURCE)[0],
        GL_FRAGMENT_DEPTH as GLint
    );
    assert_eq!(get_i(GL_FOG_HINT)[0], GL_DONT_CARE as GLint);
    glEnable(GL_FOG);
    assert_eq!(glIsEnabled(GL_FOG), GL_TRUE);
    glFogi(GL_FOG_MODE, GL_LINEAR as GLint);
    assert_eq!(get_i(GL_FOG_MODE)[0], GL_LINEAR as GLint);
    glFogf(GL_FOG_MODE, GL_EXP2 as GLfloat);
    assert_eq!(get_i(GL_FOG_MODE)[0], GL_EXP2 as GLint);
    glFogf(GL_FOG_DENSITY, 0.25);
    glFogi(GL_FOG_START, 3);
    let end = [7.5f32];
    // SAFETY: one value.
    unsafe { glFogfv(GL_FOG_END, end.as_ptr()) };
    assert_eq!(
        (
            get_f(GL_FOG_DENSITY)[0],
            get_f(GL_FOG_START)[0],
            get_f(GL_FOG_END)[0]
        ),
        (0.25, 3.0, 7.5)
    );
    let color = [0.25f32, 2.0, -1.0, 0.5];
    // SAFETY: four values.
    unsafe { glFogfv(GL_FOG_COLOR, color.as_ptr()) };
    assert_eq!(get_f(GL_FOG_COLOR), [0.25, 1.0, 0.0, 0.5]);
    let icolor = [GLint::MAX, 0, GLint::MAX, 0];
    // SAFETY: four values.
    unsafe { glFogiv(GL_FOG_COLOR, icolor.as_ptr()) };
    assert_eq!(get_f(GL_FOG_COLOR)[0], 1.0);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE as GLint);
    assert_eq!(
        get_i(GL_FOG_COORDINATE_SOURCE)[0],
        GL_FOG_COORDINATE as GLint
    );
    glFogCoordf(4.5);
    assert_eq!(get_f(GL_CURRENT_FOG_COORDINATE)[0], 4.5);
    glFogCoorddEXT(-2.0);
    assert_eq!(get_f(GL_CURRENT_FOG_COORDINATE)[0], -2.0);
    glHint(GL_FOG_HINT, GL_NICEST);
    assert_eq!(get_i(GL_FOG_HINT)[0], GL_NICEST as GLint);
    expect_error(GL_NO_ERROR);

    glFogf(GL_FOG_DENSITY, -1.0);
    expect_error(GL_INVALID_VALUE);
    assert_eq!(get_f(GL_FOG_DENSITY)[0], 0.25);
    glFogi(GL_FOG_MODE, GL_NEAREST as GLint);
    expect_error(GL_INVALID_ENUM);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_LINEAR as GLint);
    expect_error(GL_INVALID_ENUM);
    glFogf(GL_FOG_COLOR, 1.0);
    expect_error(GL_INVALID_ENUM);
    glFogf(0x0B67, 1.0);
    expect_error(GL_INVALID_ENUM);
    glBegin(GL_POINTS);
    glFogCoordf(1.0); // allowed between glBegin and glEnd
    glFogf(GL_FOG_START, 1.0);
    glFogi(GL_FOG_COLOR, 1);
    glEnd();
    expect_error(GL_INVALID_OPERATION);
    assert_eq!(get_f(GL_FOG_START)[0], 3.0);
    for name in [
        "glFogf",
        "glFogiv",
        "glFogCoordf",
        "glFogCoorddv",
        "glFogCoordfEXT",
    ] {
        let c = CString::new(name).unwrap();
        // SAFETY: a NUL-terminated name.
        assert!(
            unsafe { OSMesaGetProcAddress(c.as_ptr()) }.is_some(),
            "{name}"
        );
    }
}

/// A whole draw: linear fog over GL_FOG_COORDINATE with per-vertex
/// coordinates, and GL_FRAGMENT_DEPTH under an orthographic projection.
#[test]
fn fog_draws() {
    let s = Session::new(8, 8);
    pixel_projection(8, 8);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR as GLint);
    glFogf(GL_FOG_START, 0.0);
    glFogf(GL_FOG_END, 4.0);
    let blue = [0.0f32, 0.0, 1.0, 1.0];
    // SAFETY: four values.
    unsafe { glFogfv(GL_FOG_COLOR, blue.as_ptr()) };
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE as GLint);
    glColor4f(1.0, 0.0, 0.0, 0.25);
    glFogCoordf(1.0);
    rect(0.0, 0.0, 8.0, 4.0);
    glFinish();
    assert_eq!(s.pixel(3, 1), [191, 0, 64, 64]);
    // Depth: glOrtho(…, −1, 1) puts z_e = −z_o; a quad at z_o = 0.5 has
    // |z_e| = 0.5, f = (4 − 0.5) / 4.
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH as GLint);
    glBegin(GL_QUADS);
    for (x, y) in [(0.0, 4.0), (8.0, 4.0), (8.0, 8.0), (0.0, 8.0)] {
        glVertex3f(x, y, 0.5);
    }
    glEnd();
    glFinish();
    assert_eq!(s.pixel(3, 6), [223, 0, 32, 64]);
    expect_error(GL_NO_ERROR);
}

/// GL 1.4 §2.7, §3.9: glSecondaryColor* and GL_COLOR_SUM, their state,
/// and a draw; glSecondaryColorPointer and glFogCoordPointer with their
/// client arrays through glDrawArrays and glArrayElement; the errors.
#[test]
fn secondary_colour_and_arrays() {
    let s = Session::new(8, 8);
    assert_eq!(glIsEnabled(GL_COLOR_SUM), GL_FALSE);
    assert_eq!(get_f(GL_CURRENT_SECONDARY_COLOR), [0.0; 4]);
    glSecondaryColor3ub(255, 0, 51);
    assert_eq!(get_f(GL_CURRENT_SECONDARY_COLOR), [1.0, 0.0, 0.2, 0.0]);
    glSecondaryColor3f(0.25, 0.5, 0.0);
    assert_eq!(get_f(GL_CURRENT_SECONDARY_COLOR), [0.25, 0.5, 0.0, 0.0]);
    glEnable(GL_COLOR_SUM);
    assert_eq!(glIsEnabled(GL_COLOR_SUM), GL_TRUE);

    pixel_projection(8, 8);
    glColor4f(0.5, 0.25, 0.0, 0.5);
    rect(0.0, 0.0, 8.0, 8.0);
    glFinish();
    assert_eq!(s.pixel(2, 2), [191, 191, 0, 128]);

    // Arrays: secondary colours (GL_UNSIGNED_BYTE, normalized) and fog
    // coordinates, on a quad fogged towards black.
    let pos: [f32; 8] = [0.0, 0.0, 8.0, 0.0, 8.0, 8.0, 0.0, 8.0];
    let sec: [u8; 12] = [0, 255, 0, 0, 255, 0, 0, 255, 0, 0, 255, 0];
    let fog: [f32; 4] = [0.5; 4];
    glVertexPointer(2, GL_FLOAT, 0, pos.as_ptr().cast());
    glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 0, sec.as_ptr().cast());
    glFogCoordPointer(GL_FLOAT, 0, fog.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glEnableClientState(GL_FOG_COORDINATE_ARRAY);
    assert_eq!(glIsEnabled(GL_SECONDARY_COLOR_ARRAY), GL_TRUE);
    assert_eq!(glIsEnabled(GL_FOG_COORDINATE_ARRAY), GL_TRUE);
    assert_eq!(get_i(GL_SECONDARY_COLOR_ARRAY_SIZE)[0], 3);
    assert_eq!(
        get_i(GL_SECONDARY_COLOR_ARRAY_TYPE)[0],
        GL_UNSIGNED_BYTE as GLint
    );
    assert_eq!(get_i(GL_FOG_COORDINATE_ARRAY_TYPE)[0], GL_FLOAT as GLint);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR as GLint);
    glFogf(GL_FOG_START, 0.0);
    glFogf(GL_FOG_END, 1.0);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE as GLint);
    glColor4f(0.5, 0.0, 0.0, 1.0);
    // SAFETY: the enabled arrays hold four elements.
    unsafe { glDrawArrays(GL_QUADS, 0, 4) };
    glFinish();
    // (0.5, 1, 0) fogged halfway to black.
    assert_eq!(s.pixel(4, 4), [64, 128, 0, 255]);
    glBegin(GL_QUADS);
    for i in 0..4 {
        // SAFETY: the enabled arrays hold element i.
        unsafe { glArrayElement(i) };
    }
    glEnd();
    glFinish();
    assert_eq!(s.pixel(4, 4), [64, 128, 0, 255]);
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDisableClientState(GL_FOG_COORDINATE_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    expect_error(GL_NO_ERROR);

    glSecondaryColorPointer(4, GL_FLOAT, 0, sec.as_ptr().cast());
    expect_error(GL_INVALID_VALUE);
    glSecondaryColorPointer(3, GL_FLOAT, -1, sec.as_ptr().cast());
    expect_error(GL_INVALID_VALUE);
    glFogCoordPointer(GL_INT, 0, fog.as_ptr().cast());
    expect_error(GL_INVALID_ENUM);
    for name in [
        "glSecondaryColor3f",
        "glSecondaryColor3ubv",
        "glSecondaryColor3fEXT",
        "glSecondaryColorPointer",
        "glFogCoordPointer",
        "glFogCoordPointerEXT",
    ] {
        let c = CString::new(name).unwrap();
        // SAFETY: a NUL-terminated name.
        assert!(
            unsafe { OSMesaGetProcAddress(c.as_ptr()) }.is_some(),
            "{name}"
        );
    }
}

/// GL 1.5 §3.9 then §3.10: the colour sum is clamped before fog (Mesa
/// 22.3.6 fogs the unclamped sum: 191 here).
#[test]
fn colour_sum_clamped_before_fog() {
    let s = Session::new(4, 4);
    pixel_projection(4, 4);
    glEnable(GL_COLOR_SUM);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR as GLint);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE as GLint);
    glFogf(GL_FOG_START, 0.0);
    glFogf(GL_FOG_END, 1.0);
    glFogCoordf(0.5);
    glColor4f(0.75, 0.0, 0.0, 1.0);
    glSecondaryColor3f(0.75, 0.0, 0.0);
    rect(0.0, 0.0, 4.0, 4.0);
    glFinish();
    assert_eq!(s.pixel(1, 1), [128, 0, 0, 255]);
    expect_error(GL_NO_ERROR);
}
