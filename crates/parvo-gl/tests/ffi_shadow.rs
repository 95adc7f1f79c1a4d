//! Shadow mapping through the C ABI: ARB_depth_texture, ARB_shadow and
//! EXT_shadow_funcs parameters and their queries, depth images and
//! GL_TEXTURE_DEPTH_SIZE, glCopyTexImage2D / glCopyTexSubImage2D (GL 1.5
//! §3.8.2) with their GL errors, glPolygonOffset(EXT) (§3.5.5) with its
//! enables and glGet, the extension string, and a whole shadow-map frame.

mod ffi_common;
use ffi_common::*;
use std::ffi::CStr;

fn tex_param_i(pname: GLenum) -> GLint {
    let mut v = [-7; 4];
    // SAFETY: room for four values.
    unsafe { glGetTexParameteriv(GL_TEXTURE_2D, pname, v.as_mut_ptr()) };
    v[0]
}

fn tex_param_f(pname: GLenum) -> GLfloat {
    let mut v = [-7.0; 4];
    // SAFETY: room for four values.
    unsafe { glGetTexParameterfv(GL_TEXTURE_2D, pname, v.as_mut_ptr()) };
    v[0]
}

fn level_i(level: GLint, pname: GLenum) -> GLint {
    let mut v = [-7; 1];
    // SAFETY: room for one value.
    unsafe { glGetTexLevelParameteriv(GL_TEXTURE_2D, level, pname, v.as_mut_ptr()) };
    v[0]
}

fn get_f(pname: GLenum) -> GLfloat {
    let mut v = [-7.0; 16];
    // SAFETY: room for 16 values.
    unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
    v[0]
}

fn bound_texture() -> GLuint {
    let mut t = 0;
    // SAFETY: one value.
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    t
}

/// glGetString(GL_EXTENSIONS) names the extensions whose entry points
/// and enums are now there.
#[test]
fn extensions_are_announced() {
    let _s = Session::new(4, 4);
    // SAFETY: glGetString returns a NUL-terminated static string.
    let ext = unsafe { CStr::from_ptr(glGetString(GL_EXTENSIONS).cast()) }
        .to_str()
        .unwrap()
        .to_string();
    for name in [
        "GL_ARB_depth_texture",
        "GL_ARB_shadow",
        "GL_EXT_shadow_funcs",
        "GL_EXT_polygon_offset",
    ] {
        assert!(ext.split(' ').any(|e| e == name), "{name} in {ext}");
    }
}

/// ARB_shadow, EXT_shadow_funcs and ARB_depth_texture through glTexParameter
/// and glGetTexParameter: the initial values (GL_NONE, GL_LEQUAL,
/// GL_LUMINANCE), every value set by the i, f and v forms and read back,
/// GL_INVALID_ENUM for the others.
#[test]
fn compare_parameters_round_trip() {
    let _s = Session::new(4, 4);
    bound_texture();
    assert_eq!(tex_param_i(GL_TEXTURE_COMPARE_MODE), GL_NONE as GLint);
    assert_eq!(tex_param_i(GL_TEXTURE_COMPARE_FUNC), GL_LEQUAL as GLint);
    assert_eq!(tex_param_i(GL_DEPTH_TEXTURE_MODE), GL_LUMINANCE as GLint);
    glTexParameteri(
        GL_TEXTURE_2D,
        GL_TEXTURE_COMPARE_MODE,
        GL_COMPARE_R_TO_TEXTURE as GLint,
    );
    assert_eq!(
        tex_param_i(GL_TEXTURE_COMPARE_MODE),
        GL_COMPARE_R_TO_TEXTURE as GLint
    );
    for func in [
        GL_LEQUAL,
        GL_GEQUAL,
        GL_LESS,
        GL_GREATER,
        GL_EQUAL,
        GL_NOTEQUAL,
        GL_ALWAYS,
        GL_NEVER,
    ] {
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, func as GLfloat);
        assert_eq!(tex_param_i(GL_TEXTURE_COMPARE_FUNC), func as GLint);
        assert_eq!(tex_param_f(GL_TEXTURE_COMPARE_FUNC), func as GLfloat);
    }
    for mode in [GL_INTENSITY, GL_ALPHA, GL_LUMINANCE] {
        let v = [mode as GLint];
        // SAFETY: one value.
        unsafe { glTexParameteriv(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, v.as_ptr()) };
        assert_eq!(tex_param_i(GL_DEPTH_TEXTURE_MODE), mode as GLint);
    }
    expect_error(GL_NO_ERROR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_LEQUAL as GLint);
    expect_error(GL_INVALID_ENUM);
    glTexParameteri(
        GL_TEXTURE_2D,
        GL_TEXTURE_COMPARE_FUNC,
        GL_COMPARE_R_TO_TEXTURE as GLint,
    );
    expect_error(GL_INVALID_ENUM);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RGBA as GLint);
    expect_error(GL_INVALID_ENUM);
    assert_eq!(
        tex_param_i(GL_TEXTURE_COMPARE_MODE),
        GL_COMPARE_R_TO_TEXTURE as GLint
    );
}

/// ARB_depth_texture: glTexImage2D with each depth internal format and
/// type, GL_TEXTURE_DEPTH_SIZE and GL_TEXTURE_INTERNAL_FORMAT; a depth
/// format with colour pixels (or the reverse) is GL_INVALID_OPERATION.
#[test]
fn depth_images_and_their_queries() {
    let _s = Session::new(4, 4);
    bound_texture();
    let shorts = [0u16, 30000, 65535, 12];
    for (internal, ty, bits) in [
        (GL_DEPTH_COMPONENT16, GL_UNSIGNED_SHORT, 16),
        (GL_DEPTH_COMPONENT24, GL_UNSIGNED_INT, 24),
        (GL_DEPTH_COMPONENT32, GL_FLOAT, 32),
        (GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, 24),
    ] {
        // SAFETY: at least 2x2 values of the largest type (16 bytes).
        unsafe {
            glTexImage2D(
                GL_TEXTURE_2D,
                0,
                internal as GLint,
                2,
                2,
                0,
                GL_DEPTH_COMPONENT,
                ty,
                [shorts, shorts].as_ptr().cast(),
            )
        };
        expect_error(GL_NO_ERROR);
        assert_eq!(level_i(0, GL_TEXTURE_DEPTH_SIZE), bits);
        assert_eq!(level_i(0, GL_TEXTURE_INTERNAL_FORMAT), internal as GLint);
        assert_eq!(level_i(0, GL_TEXTURE_LUMINANCE_SIZE), 0);
    }
    let px = [0u8; 16];
    // SAFETY: 16 bytes hold a 1x1 pixel of any type here.
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as GLint,
            1,
            1,
            0,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            px.as_ptr().cast(),
        );
    }
    expect_error(GL_INVALID_OPERATION);
    // SAFETY: as above.
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_DEPTH_COMPONENT16 as GLint,
            1,
            1,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_ptr().cast(),
        );
    }
    expect_error(GL_INVALID_OPERATION);
    // SAFETY: as above.
    unsafe {
        glTexSubImage2D(
            GL_TEXTURE_2D,
            0,
            0,
            0,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_ptr().cast(),
        );
    }
    expect_error(GL_INVALID_OPERATION);
    // SAFETY: as above.
    unsafe {
        glTexSubImage2D(
            GL_TEXTURE_2D,
            0,
            1,
            1,
            1,
            1,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            px.as_ptr().cast(),
        );
    }
    expect_error(GL_NO_ERROR);
}

/// GL 1.5 §3.5.5 and table 6.13: glPolygonOffset's factor and units
/// through glGetFloatv, the three enables through glIsEnabled and
/// glGetBooleanv; EXT_polygon_offset's bias is units · 2^-24; inside
/// glBegin/glEnd GL_INVALID_OPERATION.
#[test]
fn polygon_offset_state() {
    let _s = Session::new(4, 4);
    assert_eq!(get_f(GL_POLYGON_OFFSET_FACTOR), 0.0);
    assert_eq!(get_f(GL_POLYGON_OFFSET_UNITS), 0.0);
    glPolygonOffset(1.25, -3.0);
    assert_eq!(get_f(GL_POLYGON_OFFSET_FACTOR), 1.25);
    assert_eq!(get_f(GL_POLYGON_OFFSET_UNITS), -3.0);
    for cap in [
        GL_POLYGON_OFFSET_FILL,
        GL_POLYGON_OFFSET_LINE,
        GL_POLYGON_OFFSET_POINT,
    ] {
        assert_eq!(glIsEnabled(cap), GL_FALSE);
        glEnable(cap);
        assert_eq!(glIsEnabled(cap), GL_TRUE);
        let mut b = [7u8; 16];
        // SAFETY: room for 16 values.
        unsafe { glGetBooleanv(cap, b.as_mut_ptr()) };
        assert_eq!(b[0], GL_TRUE);
        glDisable(cap);
        assert_eq!(glIsEnabled(cap), GL_FALSE);
    }
    glPolygonOffsetEXT(2.0, 1.0 / 1024.0);
    assert_eq!(get_f(GL_POLYGON_OFFSET_FACTOR), 2.0);
    assert_eq!(get_f(GL_POLYGON_OFFSET_UNITS), 16384.0);
    assert_eq!(get_f(GL_POLYGON_OFFSET_BIAS_EXT), 1.0 / 1024.0);
    glBegin(GL_TRIANGLES);
    glPolygonOffset(9.0, 9.0);
    glEnd();
    expect_error(GL_INVALID_OPERATION);
    assert_eq!(get_f(GL_POLYGON_OFFSET_FACTOR), 2.0);
}

/// GL 1.5 §3.8.2's errors through the C ABI: GL_INVALID_ENUM for a target
/// other than GL_TEXTURE_2D; GL_INVALID_VALUE for an internal format not
/// accepted, a negative level, size or border, a sub-rectangle outside the
/// level; GL_INVALID_OPERATION for a sub-image of an undefined level,
/// inside glBegin/glEnd, and (ARB_depth_texture) a depth copy on a
/// context without a depth buffer.
#[test]
fn copy_errors_through_c() {
    let _s = Session::new(16, 16);
    bound_texture();
    glCopyTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, 4, 4, 0);
    expect_error(GL_INVALID_ENUM);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_BGRA, 0, 0, 4, 4, 0);
    expect_error(GL_INVALID_VALUE);
    glCopyTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 0, 0, 4, 4, 0);
    expect_error(GL_INVALID_VALUE);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, -4, 4, 0);
    expect_error(GL_INVALID_VALUE);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 3);
    expect_error(GL_INVALID_VALUE);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2);
    expect_error(GL_INVALID_OPERATION);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, -3, -3, 4, 4, 0);
    expect_error(GL_NO_ERROR);
    assert_eq!(level_i(0, GL_TEXTURE_INTERNAL_FORMAT), GL_RGB8 as GLint);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 3, 0, 0, 0, 2, 2);
    expect_error(GL_INVALID_VALUE);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, -2, 2);
    expect_error(GL_INVALID_VALUE);
    glCopyTexSubImage2D(GL_TEXTURE_3D, 0, 0, 0, 0, 0, 2, 2);
    expect_error(GL_INVALID_ENUM);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 14, 14, 2, 2);
    expect_error(GL_NO_ERROR);
    glBegin(GL_TRIANGLES);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0);
    glEnd();
    expect_error(GL_INVALID_OPERATION);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 0, 0, 4, 4, 0);
    expect_error(GL_NO_ERROR);
    assert_eq!(level_i(0, GL_TEXTURE_DEPTH_SIZE), 24);

    // A context without a depth buffer.
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, std::ptr::null_mut());
    let mut buf = vec![0u8; 4 * 4 * 4];
    // SAFETY: the buffer holds 4x4 RGBA pixels and outlives the binding.
    assert_eq!(
        unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4) },
        GL_TRUE
    );
    bound_texture();
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 2, 2, 0);
    expect_error(GL_INVALID_OPERATION);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 2, 2, 0);
    expect_error(GL_NO_ERROR);
    OSMesaDestroyContext(ctx);
}

/// A whole shadow-map frame through the C ABI (GL 1.5 §3.8.14, §3.5.5,
/// §3.8.2): a square in front of a floor, the depth copied with
/// glCopyTexImage2D under glPolygonOffset; the floor drawn again with
/// (s, t, r) its window position and depth through the texture matrix,
/// s moved by half a texel: GL_NEAREST gives black behind the square and
/// white elsewhere; GL_LINEAR (PCF) gives ½ where a pixel's two taps
/// straddle the square's left or right edge.
#[test]
fn a_shadow_frame_through_c() {
    let s = Session::new(32, 32);
    let tex = bound_texture();
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    let floor = || {
        glBegin(GL_QUADS);
        for (x, y) in [(-1.0f32, -1.0f32), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            glTexCoord4f(x, y, 0.5, 1.0);
            glVertex3f(x, y, 0.5);
        }
        glEnd();
    };
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0, 64.0);
    floor();
    glBegin(GL_QUADS);
    for (x, y) in [(-0.5f32, -0.5f32), (0.0, -0.5), (0.0, 0.0), (-0.5, 0.0)] {
        glVertex3f(x, y, -0.5);
    }
    glEnd();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 32, 32, 0);
    expect_error(GL_NO_ERROR);
    // (x, y, z) in [-1, 1] to [0, 1]: the window position and depth.
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5 + 1.0 / 64.0, 0.5, 0.5);
    glScalef(0.5, 0.5, 0.5);
    glMatrixMode(GL_MODELVIEW);
    glTexParameteri(
        GL_TEXTURE_2D,
        GL_TEXTURE_COMPARE_MODE,
        GL_COMPARE_R_TO_TEXTURE as GLint,
    );
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE as GLint);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE as GLint);
    glEnable(GL_TEXTURE_2D);
    for filter in [GL_NEAREST, GL_LINEAR] {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter as GLint);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter as GLint);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        floor();
        glFinish();
        expect_error(GL_NO_ERROR);
        // The square covered pixels 8..16 both ways. Pixel x samples at
        // u = x + 1 texels: texel x + 1 with GL_NEAREST, texels x and
        // x + 1 at ½ each with GL_LINEAR.
        let linear = filter == GL_LINEAR;
        assert_eq!(s.pixel(12, 12), [0, 0, 0, 255], "{filter:#x}");
        assert_eq!(s.pixel(3, 25), [255, 255, 255, 255], "{filter:#x}");
        assert_eq!(s.pixel(20, 4), [255, 255, 255, 255], "{filter:#x}");
        let (left, right) = (s.pixel(7, 12)[0], s.pixel(15, 12)[0]);
        if linear {
            assert!((127..=128).contains(&left), "{left}");
            assert!((127..=128).contains(&right), "{right}");
        } else {
            assert_eq!((left, right), (0, 255));
        }
    }
    // SAFETY: one name.
    unsafe { glDeleteTextures(1, &tex) };
}
