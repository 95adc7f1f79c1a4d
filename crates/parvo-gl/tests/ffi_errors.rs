//! GL error codes through the C ABI (GL 1.5 §2.5): invalid enums, glBegin /
//! glEnd misuse, commands forbidden inside glBegin/glEnd, matrix stack
//! limits, negative sizes and NULL pointers; glTexGen, GL_COMBINE and
//! texture units past the last.

mod ffi_common;
use ffi_common::*;
use std::ptr;

// GL 1.5 §2.5: an enum out of range is GL_INVALID_ENUM and the command
// has no effect; the first error sticks until glGetError.
#[test]
fn invalid_enums_are_reported_and_ignored() {
    let _s = Session::new(4, 4);
    glDepthFunc(0x1234);
    expect_error(GL_INVALID_ENUM);
    let mut f = 0;
    // SAFETY: one GLint.
    unsafe { glGetIntegerv(GL_DEPTH_FUNC, &mut f) };
    assert_eq!(f as GLenum, GL_LESS);
    glEnable(0xBEEF);
    expect_error(GL_INVALID_ENUM);
    glMatrixMode(GL_TEXTURE_2D);
    glCullFace(GL_CW);
    glShadeModel(GL_REPLACE);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    assert_eq!(glGetError(), GL_NO_ERROR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_NEAREST as GLint);
    expect_error(GL_INVALID_ENUM);
    glTexParameteri(GL_TEXTURE_1D + 7, GL_TEXTURE_WRAP_S, GL_REPEAT as GLint);
    expect_error(GL_INVALID_ENUM);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR as GLint);
    expect_error(GL_INVALID_ENUM);
    assert!(glGetString(0x9999).is_null());
    expect_error(GL_INVALID_ENUM);
    glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE);
    expect_error(GL_INVALID_ENUM);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_LINEAR);
    expect_error(GL_INVALID_ENUM);
    glActiveTexture(GL_TEXTURE0 + parvo::MAX_TEXTURE_UNITS as GLenum);
    expect_error(GL_INVALID_ENUM);
    // SAFETY: no memory is read for an invalid mode.
    unsafe { glDrawArrays(0x77, 0, 3) };
    expect_error(GL_INVALID_ENUM);
    // GL_INVALID_VALUE for glClear bits that name no buffer.
    glClear(0x8000_0000);
    expect_error(GL_INVALID_VALUE);
    // Valid capabilities parvo does not implement are accepted.
    glEnable(GL_LIGHTING);
    expect_error(GL_NO_ERROR);
    assert_eq!(glIsEnabled(GL_LIGHTING), GL_TRUE);
    glDisable(GL_LIGHTING);
    assert_eq!(glIsEnabled(GL_LIGHTING), GL_FALSE);
}

// GL 1.5 §2.6.3: glBegin inside glBegin and glEnd without glBegin are
// GL_INVALID_OPERATION; only attribute commands are allowed in between.
#[test]
fn begin_end_misuse() {
    let _s = Session::new(4, 4);
    glEnd();
    expect_error(GL_INVALID_OPERATION);
    glBegin(GL_TRIANGLES);
    glBegin(GL_TRIANGLES);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glBindTexture(GL_TEXTURE_2D, 1);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glEnable(GL_DEPTH_TEST);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glMatrixMode(GL_PROJECTION);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glClear(GL_COLOR_BUFFER_BIT);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    // Even a bad enum is refused as an operation, inside glBegin.
    glDepthFunc(0x1234);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    // Attributes are fine.
    glColor4f(1.0, 0.0, 0.0, 1.0);
    glTexCoord2f(0.5, 0.5);
    glNormal3f(0.0, 0.0, 1.0);
    glVertex2f(0.0, 0.0);
    assert_eq!(glGetError(), GL_NO_ERROR);
    glEnd();
    expect_error(GL_NO_ERROR);
    assert_eq!(
        glIsEnabled(GL_DEPTH_TEST),
        GL_FALSE,
        "refused glEnable had no effect"
    );
    // Points and lines draw nothing but keep the pairing rules.
    glBegin(GL_LINES);
    glBegin(GL_QUADS);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glFinish();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glEnd();
    glEnd();
    expect_error(GL_INVALID_OPERATION);
}

// GL 1.5 §2.11.2: pushing a full stack is GL_STACK_OVERFLOW, popping the
// last matrix GL_STACK_UNDERFLOW; neither changes the stack.
#[test]
fn matrix_stack_limits() {
    let _s = Session::new(4, 4);
    glPopMatrix();
    expect_error(GL_STACK_UNDERFLOW);
    let mut max = 0;
    // SAFETY: one GLint.
    unsafe { glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &mut max) };
    assert!(max >= 32);
    for _ in 1..max {
        glPushMatrix();
    }
    expect_error(GL_NO_ERROR);
    glPushMatrix();
    expect_error(GL_STACK_OVERFLOW);
    let mut depth = 0;
    // SAFETY: one GLint.
    unsafe { glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &mut depth) };
    assert_eq!(depth, max);
    glMatrixMode(GL_TEXTURE);
    glPopMatrix();
    expect_error(GL_STACK_UNDERFLOW);
}

// Negative sizes are GL_INVALID_VALUE (glViewport, glScissor,
// glTexImage2D, glGenTextures, glDeleteTextures, glDrawArrays,
// glDrawElements, glReadPixels) and leave state alone.
#[test]
fn negative_sizes() {
    let _s = Session::new(4, 4);
    glViewport(0, 0, -1, 4);
    expect_error(GL_INVALID_VALUE);
    glScissor(0, 0, 4, -4);
    expect_error(GL_INVALID_VALUE);
    let mut names = [0u32; 2];
    // SAFETY (all calls): the pointers are valid for the counts given, and
    // nothing is read or written for a negative count.
    unsafe {
        glGenTextures(-1, names.as_mut_ptr());
        expect_error(GL_INVALID_VALUE);
        glDeleteTextures(-2, names.as_ptr());
        expect_error(GL_INVALID_VALUE);
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as GLint,
            -2,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            ptr::null(),
        );
        expect_error(GL_INVALID_VALUE);
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            99,
            2,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            ptr::null(),
        );
        expect_error(GL_INVALID_VALUE);
        glDrawArrays(GL_TRIANGLES, 0, -3);
        expect_error(GL_INVALID_VALUE);
        glDrawElements(GL_TRIANGLES, -3, GL_UNSIGNED_SHORT, ptr::null());
        expect_error(GL_INVALID_VALUE);
        glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, ptr::null());
        expect_error(GL_INVALID_ENUM);
        glReadPixels(
            0,
            0,
            -1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            names.as_mut_ptr().cast(),
        );
        expect_error(GL_INVALID_VALUE);
        glVertexPointer(5, GL_FLOAT, 0, ptr::null());
        expect_error(GL_INVALID_VALUE);
        glVertexPointer(3, GL_FLOAT, -4, ptr::null());
        expect_error(GL_INVALID_VALUE);
        glColorPointer(4, GL_BGRA, 0, ptr::null());
        expect_error(GL_INVALID_ENUM);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 3);
    expect_error(GL_INVALID_VALUE);
    glPixelStorei(GL_PACK_ROW_LENGTH, -1);
    expect_error(GL_INVALID_VALUE);
    glPixelStorei(0x1234, 1);
    expect_error(GL_INVALID_ENUM);
    let mut vp = [0; 4];
    // SAFETY: room for four GLints.
    unsafe { glGetIntegerv(GL_VIEWPORT, vp.as_mut_ptr()) };
    assert_eq!(vp, [0, 0, 4, 4]);
}

// NULL pointers where GL takes arrays: ignored, never dereferenced.
// glTexImage2D with NULL data allocates the level without data.
#[test]
fn null_pointers_are_safe() {
    let _s = Session::new(4, 4);
    // SAFETY (all calls): NULL is handled by each entry point.
    unsafe {
        glLoadMatrixf(ptr::null());
        glMultMatrixd(ptr::null());
        glVertex3fv(ptr::null());
        glColor4ubv(ptr::null());
        glTexCoord2fv(ptr::null());
        glMultiTexCoord2fv(GL_TEXTURE0, ptr::null());
        glGenTextures(3, ptr::null_mut());
        glDeleteTextures(3, ptr::null());
        glGetIntegerv(GL_VIEWPORT, ptr::null_mut());
        glGetFloatv(GL_MODELVIEW_MATRIX, ptr::null_mut());
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, ptr::null());
        glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, ptr::null_mut());
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, ptr::null_mut());
        glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, ptr::null());
        OSMesaGetIntegerv(OSMESA_WIDTH as GLint, ptr::null_mut());
        OSMesaGetColorBuffer(
            ptr::null_mut(),
            ptr::null_mut(),
            ptr::null_mut(),
            ptr::null_mut(),
            ptr::null_mut(),
        );
    }
    expect_error(GL_NO_ERROR);
    let mut t = 0u32;
    // SAFETY: one name; NULL data is storage without data.
    unsafe {
        glGenTextures(1, &mut t);
        glBindTexture(GL_TEXTURE_2D, t);
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGB as GLint,
            8,
            4,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            ptr::null(),
        );
    }
    expect_error(GL_NO_ERROR);
    let (mut w, mut h) = (0, 0);
    // SAFETY: one GLint each.
    unsafe {
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &mut w);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &mut h);
    }
    assert_eq!((w, h), (8, 4));
    assert_eq!(glIsTexture(t), GL_TRUE);
    // SAFETY: gluErrorString returns a static NUL-terminated string.
    let msg = unsafe { std::ffi::CStr::from_ptr(gluErrorString(GL_STACK_OVERFLOW).cast()) };
    assert_eq!(msg.to_str(), Ok("stack overflow"));
    assert!(gluErrorString(0x4242).is_null());
}

/// GL 1.5 §2.11.4 and the glTexGen manual page: GL_INVALID_ENUM for an
/// unknown coordinate, parameter or mode, for GL_SPHERE_MAP on r or q, for
/// GL_REFLECTION_MAP / GL_NORMAL_MAP on q, and for a plane given to a scalar
/// form; GL_INVALID_OPERATION inside glBegin/glEnd. None changes the state.
#[test]
fn texgen_errors() {
    let _s = Session::new(4, 4);
    let mode = |coord| {
        let mut m = 0;
        // SAFETY: one GLint.
        unsafe { glGetTexGeniv(coord, GL_TEXTURE_GEN_MODE, &mut m) };
        m as GLenum
    };
    // Unknown coordinates (GL_TEXTURE_GEN_S is a capability, not a coord).
    for coord in [GL_TEXTURE_GEN_S, GL_Q + 1, 0, 0x1234] {
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR as GLint);
        expect_error(GL_INVALID_ENUM);
        let mut v = [9.0f32; 4];
        // SAFETY: room for four floats.
        unsafe { glGetTexGenfv(coord, GL_OBJECT_PLANE, v.as_mut_ptr()) };
        expect_error(GL_INVALID_ENUM);
        assert_eq!(v, [9.0; 4], "nothing written on error");
    }
    // Unknown parameters and modes.
    glTexGeni(GL_S, GL_TEXTURE_ENV_MODE, GL_OBJECT_LINEAR as GLint);
    expect_error(GL_INVALID_ENUM);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_LINEAR as GLint);
    expect_error(GL_INVALID_ENUM);
    glTexGenf(GL_T, GL_TEXTURE_GEN_MODE, 0.5);
    expect_error(GL_INVALID_ENUM);
    let mut v = [0; 4];
    // SAFETY: room for four GLints.
    unsafe { glGetTexGeniv(GL_S, GL_TEXTURE_GEN_S, v.as_mut_ptr()) };
    expect_error(GL_INVALID_ENUM);
    // Modes not allowed for the coordinate.
    for (coord, m) in [
        (GL_R, GL_SPHERE_MAP),
        (GL_Q, GL_SPHERE_MAP),
        (GL_Q, GL_REFLECTION_MAP),
        (GL_Q, GL_NORMAL_MAP),
    ] {
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, m as GLint);
        expect_error(GL_INVALID_ENUM);
        // SAFETY: one value.
        unsafe { glTexGendv(coord, GL_TEXTURE_GEN_MODE, &(m as GLdouble)) };
        expect_error(GL_INVALID_ENUM);
        assert_eq!(mode(coord), GL_EYE_LINEAR);
    }
    // Allowed: reflection and normal maps on r.
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP as GLint);
    expect_error(GL_NO_ERROR);
    // A plane through a scalar form.
    glTexGeni(GL_S, GL_OBJECT_PLANE, 1);
    expect_error(GL_INVALID_ENUM);
    glTexGenf(GL_S, GL_EYE_PLANE, 1.0);
    expect_error(GL_INVALID_ENUM);
    glTexGend(GL_T, GL_OBJECT_PLANE, 1.0);
    expect_error(GL_INVALID_ENUM);
    let mut p = [0.0f32; 4];
    // SAFETY: room for four floats.
    unsafe { glGetTexGenfv(GL_S, GL_OBJECT_PLANE, p.as_mut_ptr()) };
    assert_eq!(p, [1.0, 0.0, 0.0, 0.0]);
    // Inside glBegin/glEnd, even with bad arguments.
    glBegin(GL_TRIANGLES);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP as GLint);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glTexGeni(0x1234, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP as GLint);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    // SAFETY: four floats / room for four floats.
    unsafe {
        glTexGenfv(GL_S, GL_EYE_PLANE, [1.0f32; 4].as_ptr());
        assert_eq!(glGetError(), GL_INVALID_OPERATION);
        glGetTexGenfv(GL_S, GL_EYE_PLANE, p.as_mut_ptr());
    }
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glEnable(GL_TEXTURE_GEN_S);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glEnd();
    expect_error(GL_NO_ERROR);
    assert_eq!(mode(GL_S), GL_EYE_LINEAR);
    assert_eq!(glIsEnabled(GL_TEXTURE_GEN_S), GL_FALSE);
    // SAFETY: room for four floats.
    unsafe { glGetTexGenfv(GL_S, GL_EYE_PLANE, p.as_mut_ptr()) };
    assert_eq!(p, [1.0, 0.0, 0.0, 0.0]);
    // GL has no error for non-finite planes: stored as given.
    let nan = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1.0];
    // SAFETY: four floats / room for four floats and four GLints.
    unsafe {
        glTexGenfv(GL_Q, GL_OBJECT_PLANE, nan.as_ptr());
        glGetTexGenfv(GL_Q, GL_OBJECT_PLANE, p.as_mut_ptr());
        glGetTexGeniv(GL_Q, GL_OBJECT_PLANE, v.as_mut_ptr());
    }
    expect_error(GL_NO_ERROR);
    assert!(p[0].is_nan() && p[1] == f32::INFINITY && p[2] == f32::NEG_INFINITY);
    assert_eq!(v, [0, GLint::MAX, GLint::MIN, 1]);
}

/// ARB_texture_env_combine, _crossbar and _dot3: a value a combine
/// parameter does not take is GL_INVALID_ENUM (GL_DOT3_RGB for
/// GL_COMBINE_ALPHA, GL_SRC_COLOR for an alpha operand, GL_TEXTURE8 as a
/// source, an unknown parameter), a scale other than 1, 2, 4
/// GL_INVALID_VALUE; none changes the state.
#[test]
fn combine_errors() {
    let _s = Session::new(4, 4);
    let get = |pname| {
        let mut v = 0;
        // SAFETY: one GLint.
        unsafe { glGetTexEnviv(GL_TEXTURE_ENV, pname, &mut v) };
        v as GLenum
    };
    for (pname, bad) in [
        (GL_COMBINE_RGB, GL_DECAL),
        (GL_COMBINE_RGB, GL_COMBINE),
        (GL_COMBINE_ALPHA, GL_DOT3_RGB),
        (GL_COMBINE_ALPHA, GL_DOT3_RGBA),
        (GL_SOURCE0_RGB, GL_TEXTURE0 + 8),
        (GL_SOURCE2_ALPHA, GL_TEXTURE0 + 31),
        (GL_SOURCE1_RGB, GL_SRC_COLOR),
        (GL_OPERAND0_RGB, GL_ONE),
        (GL_OPERAND1_ALPHA, GL_SRC_COLOR),
        (GL_OPERAND2_ALPHA, GL_ONE_MINUS_SRC_COLOR),
    ] {
        let before = get(pname);
        glTexEnvi(GL_TEXTURE_ENV, pname, bad as GLint);
        expect_error(GL_INVALID_ENUM);
        glTexEnvf(GL_TEXTURE_ENV, pname, bad as GLfloat);
        expect_error(GL_INVALID_ENUM);
        assert_eq!(get(pname), before, "0x{pname:04X}");
    }
    for bad in [0.0f32, 3.0, 8.0, -2.0, 1.5, f32::NAN] {
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, bad);
        expect_error(GL_INVALID_VALUE);
        glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, bad);
        expect_error(GL_INVALID_VALUE);
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 3);
    expect_error(GL_INVALID_VALUE);
    let mut scale = 0.0f32;
    // SAFETY: one float.
    unsafe { glGetTexEnvfv(GL_TEXTURE_ENV, GL_ALPHA_SCALE, &mut scale) };
    assert_eq!(scale, 1.0);
    // GL_SOURCE3_RGB and GL_OPERAND3_ALPHA (NV_texture_env_combine4) are
    // not parameters here; nor is a combine parameter of the filter
    // control target.
    for pname in [0x8583, 0x859B, GL_SOURCE2_RGB + 0x100] {
        glTexEnvi(GL_TEXTURE_ENV, pname, GL_TEXTURE as GLint);
        expect_error(GL_INVALID_ENUM);
        let mut v = 0;
        // SAFETY: one GLint.
        unsafe { glGetTexEnviv(GL_TEXTURE_ENV, pname, &mut v) };
        expect_error(GL_INVALID_ENUM);
    }
    glTexEnvi(GL_TEXTURE_FILTER_CONTROL, GL_COMBINE_RGB, GL_ADD as GLint);
    expect_error(GL_INVALID_ENUM);
    let mut v = 0;
    // SAFETY: one GLint.
    unsafe { glGetTexEnviv(GL_TEXTURE_FILTER_CONTROL, GL_SOURCE0_RGB, &mut v) };
    expect_error(GL_INVALID_ENUM);
    // Inside glBegin/glEnd.
    glBegin(GL_QUADS);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_ADD as GLint);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    // SAFETY: one GLint.
    unsafe { glGetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_RGB, &mut v) };
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glEnd();
    expect_error(GL_NO_ERROR);
    assert_eq!(get(GL_COMBINE_RGB), GL_MODULATE);
}

/// GL 1.5 §2.7 and §2.11.2 with GL_MAX_TEXTURE_UNITS = 8: GL_TEXTURE7 is the
/// last unit, GL_TEXTURE8 is GL_INVALID_ENUM for every command taking a
/// unit, and each unit's TEXTURE stack overflows with GL_STACK_OVERFLOW.
#[test]
fn texture_units_past_the_last_and_stack_overflow() {
    let _s = Session::new(4, 4);
    let mut n = 0;
    // SAFETY: one GLint.
    unsafe { glGetIntegerv(GL_MAX_TEXTURE_UNITS, &mut n) };
    assert_eq!(n, 8);
    glActiveTexture(GL_TEXTURE7);
    glClientActiveTexture(GL_TEXTURE7);
    glMultiTexCoord2f(GL_TEXTURE7, 0.5, 0.5);
    expect_error(GL_NO_ERROR);
    let texture8 = GL_TEXTURE0 + 8;
    glActiveTexture(texture8);
    expect_error(GL_INVALID_ENUM);
    glActiveTextureARB(texture8);
    expect_error(GL_INVALID_ENUM);
    glClientActiveTexture(texture8);
    expect_error(GL_INVALID_ENUM);
    glMultiTexCoord2f(texture8, 0.5, 0.5);
    expect_error(GL_INVALID_ENUM);
    glMultiTexCoord4dARB(GL_TEXTURE0 - 1, 0.0, 0.0, 0.0, 1.0);
    expect_error(GL_INVALID_ENUM);
    let mut active = 0;
    // SAFETY: one GLint.
    unsafe { glGetIntegerv(GL_ACTIVE_TEXTURE, &mut active) };
    assert_eq!(active as GLenum, GL_TEXTURE7);
    // SAFETY: one GLint.
    unsafe { glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &mut active) };
    assert_eq!(active as GLenum, GL_TEXTURE7);
    // Unit 7's stack fills and overflows; unit 0's is untouched.
    let mut max = 0;
    // SAFETY: one GLint.
    unsafe { glGetIntegerv(GL_MAX_TEXTURE_STACK_DEPTH, &mut max) };
    assert!(max >= 2);
    glMatrixMode(GL_TEXTURE);
    for _ in 1..max {
        glPushMatrix();
    }
    expect_error(GL_NO_ERROR);
    glPushMatrix();
    expect_error(GL_STACK_OVERFLOW);
    let mut depth = 0;
    // SAFETY: one GLint.
    unsafe { glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &mut depth) };
    assert_eq!(depth, max);
    glActiveTexture(GL_TEXTURE0);
    // SAFETY: one GLint.
    unsafe { glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &mut depth) };
    assert_eq!(depth, 1);
    glPopMatrix();
    expect_error(GL_STACK_UNDERFLOW);
}
