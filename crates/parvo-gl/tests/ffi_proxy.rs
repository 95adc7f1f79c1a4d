//! GL_PROXY_TEXTURE_2D through the C ABI (GL 1.5 §3.8.1): whether an image
//! would fit, asked without creating it, as GLU's gluBuild2DMipmaps asks.

mod ffi_common;
use ffi_common::*;
use std::ptr;

fn proxy_level(level: GLint, pname: GLenum) -> GLint {
    let mut v = -1;
    // SAFETY: room for one value.
    unsafe { glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, level, pname, &mut v) };
    v
}

fn proxy_image(level: GLint, internal: GLint, w: GLsizei, h: GLsizei, border: GLint) {
    // SAFETY: NULL data (a proxy never reads any).
    unsafe {
        glTexImage2D(
            GL_PROXY_TEXTURE_2D,
            level,
            internal,
            w,
            h,
            border,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            ptr::null(),
        )
    };
}

// An image that fits sets the proxy level's state; one that does not sets
// it to zero with no error; neither creates a texture.
#[test]
fn proxies_say_whether_an_image_fits() {
    let _s = Session::new(4, 4);
    // Never specified: width 0, internal format 1 (table 6.16).
    assert_eq!(proxy_level(3, GL_TEXTURE_WIDTH), 0);
    assert_eq!(proxy_level(3, GL_TEXTURE_INTERNAL_FORMAT), 1);
    proxy_image(1, GL_RGB8 as GLint, 300, 20, 0);
    expect_error(GL_NO_ERROR);
    assert_eq!(proxy_level(1, GL_TEXTURE_WIDTH), 300);
    assert_eq!(proxy_level(1, GL_TEXTURE_HEIGHT), 20);
    assert_eq!(proxy_level(1, GL_TEXTURE_INTERNAL_FORMAT), GL_RGB8 as GLint);
    assert_eq!(proxy_level(1, GL_TEXTURE_RED_SIZE), 8);
    assert_eq!(proxy_level(1, GL_TEXTURE_ALPHA_SIZE), 0);
    proxy_image(0, 1, 64, 64, 1);
    assert_eq!(proxy_level(0, GL_TEXTURE_BORDER), 1);
    assert_eq!(proxy_level(0, GL_TEXTURE_LUMINANCE_SIZE), 8);
    // Level 1 holds at most 8192 (+ border): larger is "does not fit".
    let max = parvo::MAX_TEXTURE_SIZE as GLsizei;
    proxy_image(1, GL_RGBA as GLint, max / 2, 4, 0);
    assert_eq!(proxy_level(1, GL_TEXTURE_WIDTH), max / 2);
    proxy_image(1, GL_RGBA as GLint, max / 2 + 1, 4, 0);
    expect_error(GL_NO_ERROR);
    for pname in [
        GL_TEXTURE_WIDTH,
        GL_TEXTURE_HEIGHT,
        GL_TEXTURE_BORDER,
        GL_TEXTURE_INTERNAL_FORMAT,
        GL_TEXTURE_RED_SIZE,
    ] {
        assert_eq!(proxy_level(1, pname), 0);
    }
    // The bound texture is untouched.
    let mut w = -1;
    // SAFETY: room for one value.
    unsafe { glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &mut w) };
    assert_eq!(w, 0);
    expect_error(GL_NO_ERROR);
}

// The arguments are checked as for GL_TEXTURE_2D, with the same errors.
#[test]
fn proxies_check_their_arguments() {
    let _s = Session::new(4, 4);
    proxy_image(0, 77, 4, 4, 0);
    expect_error(GL_INVALID_VALUE);
    proxy_image(0, GL_RGBA as GLint, -1, 4, 0);
    expect_error(GL_INVALID_VALUE);
    proxy_image(0, GL_RGBA as GLint, 4, 4, 2);
    expect_error(GL_INVALID_VALUE);
    proxy_image(99, GL_RGBA as GLint, 4, 4, 0);
    expect_error(GL_INVALID_VALUE);
    // SAFETY: NULL data.
    unsafe {
        glTexImage2D(
            GL_PROXY_TEXTURE_2D,
            0,
            GL_RGBA as GLint,
            4,
            4,
            0,
            0x7777,
            GL_UNSIGNED_BYTE,
            ptr::null(),
        )
    };
    expect_error(GL_INVALID_ENUM);
    // GL 1.5 §3.6.4: a packed type whose components the format does not
    // match, and a packed type with a sized depth format.
    for (internal, format, ty) in [
        (GL_RGBA as GLint, GL_LUMINANCE, GL_UNSIGNED_SHORT_5_6_5),
        (GL_RGBA as GLint, GL_RGB, GL_UNSIGNED_INT_8_8_8_8_REV),
        (
            GL_DEPTH_COMPONENT24 as GLint,
            GL_DEPTH_COMPONENT,
            GL_UNSIGNED_INT_2_10_10_10_REV,
        ),
    ] {
        for target in [GL_PROXY_TEXTURE_2D, GL_TEXTURE_2D] {
            // SAFETY: NULL data.
            unsafe { glTexImage2D(target, 0, internal, 4, 4, 0, format, ty, ptr::null()) };
            expect_error(GL_INVALID_OPERATION);
        }
    }
    assert_eq!(proxy_level(99, GL_TEXTURE_WIDTH), -1);
    expect_error(GL_INVALID_VALUE);
    assert_eq!(proxy_level(0, 0x7777), -1);
    expect_error(GL_INVALID_ENUM);
    glBegin(GL_TRIANGLES);
    proxy_image(0, GL_RGBA as GLint, 4, 4, 0);
    glEnd();
    expect_error(GL_INVALID_OPERATION);
}
