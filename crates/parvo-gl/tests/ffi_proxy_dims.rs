//! 1D and 3D textures and the proxy targets through the C ABI (GL 1.5
//! §3.8.1 "proxy textures", §3.8.12, §6.1.3): GL_PROXY_TEXTURE_1D, _3D and
//! _CUBE_MAP at and beyond the limits, their errors, the glGet state
//! (bindings, GL_MAX_3D_TEXTURE_SIZE, GL_TEXTURE_WRAP_R, GL_TEXTURE_DEPTH),
//! bad targets, NULL pixels and glGetTexImage of a 3D texture.

mod ffi_common;
use ffi_common::*;
use std::ptr;

fn level_int(target: GLenum, level: GLint, pname: GLenum) -> GLint {
    let mut v = -7;
    // SAFETY: room for one value.
    unsafe { glGetTexLevelParameteriv(target, level, pname, &mut v) };
    v
}

fn get_int(pname: GLenum) -> GLint {
    let mut v = -7;
    // SAFETY: every pname here has one value.
    unsafe { glGetIntegerv(pname, &mut v) };
    v
}

fn proxy_3d(level: GLint, internal: GLenum, size: [GLsizei; 3], border: GLint, format: GLenum) {
    // SAFETY: NULL pixels: a proxy reads none.
    unsafe {
        glTexImage3D(
            GL_PROXY_TEXTURE_3D,
            level,
            internal as GLint,
            size[0],
            size[1],
            size[2],
            border,
            format,
            GL_UNSIGNED_BYTE,
            ptr::null(),
        )
    }
}

fn proxy_1d(level: GLint, width: GLsizei, border: GLint) {
    // SAFETY: NULL pixels.
    unsafe {
        glTexImage1D(
            GL_PROXY_TEXTURE_1D,
            level,
            GL_RGBA as GLint,
            width,
            border,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            ptr::null(),
        )
    }
}

fn proxy_cube(level: GLint, w: GLsizei, h: GLsizei) {
    // SAFETY: NULL pixels.
    unsafe {
        glTexImage2D(
            GL_PROXY_TEXTURE_CUBE_MAP,
            level,
            GL_RGB as GLint,
            w,
            h,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            ptr::null(),
        )
    }
}

/// The state of a proxy level that does not fit: all zero (§3.8.1).
fn assert_empty(target: GLenum, level: GLint) {
    for pname in [
        GL_TEXTURE_WIDTH,
        GL_TEXTURE_HEIGHT,
        GL_TEXTURE_DEPTH,
        GL_TEXTURE_BORDER,
        GL_TEXTURE_INTERNAL_FORMAT,
        GL_TEXTURE_RED_SIZE,
    ] {
        assert_eq!(
            level_int(target, level, pname),
            0,
            "{target:#x} {level} {pname:#x}"
        );
    }
}

/// GL_PROXY_TEXTURE_3D: sides at GL_MAX_3D_TEXTURE_SIZE / 2^level (+ the
/// border) fit, one more does not (state zero, no error); the level limit
/// is log2(GL_MAX_3D_TEXTURE_SIZE); depth formats are refused; nothing is
/// created.
#[test]
fn proxy_3d_at_and_beyond_the_limits() {
    let _s = Session::new(4, 4);
    let max = get_int(GL_MAX_3D_TEXTURE_SIZE);
    assert_eq!(max, parvo::texture::MAX_3D_TEXTURE_SIZE as GLint);
    expect_error(GL_NO_ERROR);
    assert_eq!(
        level_int(GL_PROXY_TEXTURE_3D, 2, GL_TEXTURE_INTERNAL_FORMAT),
        1
    );
    proxy_3d(0, GL_RGB8, [max, 2, max], 0, GL_RGB);
    expect_error(GL_NO_ERROR);
    assert_eq!(level_int(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_WIDTH), max);
    assert_eq!(level_int(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_HEIGHT), 2);
    assert_eq!(level_int(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_DEPTH), max);
    assert_eq!(
        level_int(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_INTERNAL_FORMAT),
        GL_RGB8 as GLint
    );
    assert_eq!(level_int(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_BLUE_SIZE), 8);
    proxy_3d(0, GL_RGB8, [max, 2, max + 1], 0, GL_RGB);
    expect_error(GL_NO_ERROR);
    assert_empty(GL_PROXY_TEXTURE_3D, 0);
    proxy_3d(0, GL_RGBA, [max + 2, 3, 3], 1, GL_RGBA);
    assert_eq!(level_int(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_BORDER), 1);
    proxy_3d(1, GL_RGBA, [max / 2 + 1, 1, 1], 0, GL_RGBA);
    assert_empty(GL_PROXY_TEXTURE_3D, 1);
    let last = max.trailing_zeros() as GLint;
    proxy_3d(last, GL_LUMINANCE, [1, 1, 1], 0, GL_LUMINANCE);
    assert_eq!(
        level_int(GL_PROXY_TEXTURE_3D, last, GL_TEXTURE_LUMINANCE_SIZE),
        8
    );
    expect_error(GL_NO_ERROR);
    // Errors as glTexImage3D's.
    proxy_3d(last + 1, GL_RGBA, [1, 1, 1], 0, GL_RGBA);
    expect_error(GL_INVALID_VALUE);
    proxy_3d(0, GL_RGBA, [1, -1, 1], 0, GL_RGBA);
    expect_error(GL_INVALID_VALUE);
    proxy_3d(0, GL_RGBA, [4, 4, 4], 2, GL_RGBA);
    expect_error(GL_INVALID_VALUE);
    proxy_3d(0, 0x1234, [4, 4, 4], 0, GL_RGBA);
    expect_error(GL_INVALID_VALUE);
    proxy_3d(0, GL_RGBA, [4, 4, 4], 0, 0x1234);
    expect_error(GL_INVALID_ENUM);
    proxy_3d(0, GL_DEPTH_COMPONENT, [4, 4, 4], 0, GL_DEPTH_COMPONENT);
    expect_error(GL_INVALID_OPERATION);
    assert_eq!(
        level_int(GL_PROXY_TEXTURE_3D, last + 1, GL_TEXTURE_WIDTH),
        -7
    );
    expect_error(GL_INVALID_VALUE);
    // No texture was made.
    assert_eq!(level_int(GL_TEXTURE_3D, 0, GL_TEXTURE_WIDTH), 0);
    expect_error(GL_NO_ERROR);
}

/// GL_PROXY_TEXTURE_1D and GL_PROXY_TEXTURE_CUBE_MAP: the maximum fits, one
/// more does not; a cube proxy face must be square (GL_INVALID_VALUE);
/// each proxy keeps its own levels.
#[test]
fn proxy_1d_and_cube_map() {
    let _s = Session::new(4, 4);
    let max = get_int(GL_MAX_TEXTURE_SIZE);
    proxy_1d(0, max, 0);
    expect_error(GL_NO_ERROR);
    assert_eq!(level_int(GL_PROXY_TEXTURE_1D, 0, GL_TEXTURE_WIDTH), max);
    assert_eq!(level_int(GL_PROXY_TEXTURE_1D, 0, GL_TEXTURE_HEIGHT), 1);
    assert_eq!(level_int(GL_PROXY_TEXTURE_1D, 0, GL_TEXTURE_DEPTH), 1);
    proxy_1d(0, max + 2, 1);
    assert_eq!(level_int(GL_PROXY_TEXTURE_1D, 0, GL_TEXTURE_BORDER), 1);
    proxy_1d(3, max / 8 + 1, 0);
    expect_error(GL_NO_ERROR);
    assert_empty(GL_PROXY_TEXTURE_1D, 3);
    proxy_1d(0, 1, 1);
    expect_error(GL_INVALID_VALUE);
    // The 1D proxy's level 0 is unchanged by the error; the 2D proxy's was
    // never specified.
    assert_eq!(level_int(GL_PROXY_TEXTURE_1D, 0, GL_TEXTURE_WIDTH), max + 2);
    assert_eq!(level_int(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 0);
    let cube = get_int(GL_MAX_CUBE_MAP_TEXTURE_SIZE);
    proxy_cube(0, cube, cube);
    expect_error(GL_NO_ERROR);
    assert_eq!(
        level_int(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH),
        cube
    );
    assert_eq!(
        level_int(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_INTERNAL_FORMAT),
        GL_RGB as GLint
    );
    proxy_cube(0, cube + 1, cube + 1);
    assert_empty(GL_PROXY_TEXTURE_CUBE_MAP, 0);
    proxy_cube(1, 4, 8);
    expect_error(GL_INVALID_VALUE);
    // The proxies' targets with the wrong command: GL_INVALID_ENUM.
    proxy_3d(0, GL_RGBA, [1, 1, 1], 0, GL_RGBA);
    // SAFETY: NULL pixels.
    unsafe {
        glTexImage2D(
            GL_PROXY_TEXTURE_3D,
            0,
            GL_RGBA as GLint,
            1,
            1,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            ptr::null(),
        );
    }
    expect_error(GL_INVALID_ENUM);
    // SAFETY: NULL pixels.
    unsafe {
        glTexImage1D(
            GL_PROXY_TEXTURE_2D,
            0,
            GL_RGBA as GLint,
            1,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            ptr::null(),
        );
        glTexImage3D(
            GL_PROXY_TEXTURE_1D,
            0,
            GL_RGBA as GLint,
            1,
            1,
            1,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            ptr::null(),
        );
    }
    expect_error(GL_INVALID_ENUM);
}

/// The glGet / glIsEnabled state of GL_TEXTURE_1D and GL_TEXTURE_3D, and
/// GL_TEXTURE_WRAP_R (GL 1.5 tables 6.15–6.16).
#[test]
fn state_queries() {
    let _s = Session::new(4, 4);
    assert_eq!(get_int(GL_TEXTURE_BINDING_1D), 0);
    glBindTexture(GL_TEXTURE_1D, 4);
    glBindTexture(GL_TEXTURE_3D, 5);
    assert_eq!(get_int(GL_TEXTURE_BINDING_1D), 4);
    assert_eq!(get_int(GL_TEXTURE_BINDING_3D), 5);
    assert_eq!(get_int(GL_TEXTURE_BINDING_2D), 0);
    glBindTexture(GL_TEXTURE_2D, 5);
    expect_error(GL_INVALID_OPERATION);
    assert_eq!(glIsTexture(5), GL_TRUE);
    glEnable(GL_TEXTURE_3D);
    assert_eq!(glIsEnabled(GL_TEXTURE_3D), GL_TRUE);
    assert_eq!(glIsEnabled(GL_TEXTURE_1D), GL_FALSE);
    let mut v = -7;
    // SAFETY: one value.
    unsafe { glGetTexParameteriv(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, &mut v) };
    assert_eq!(v as GLenum, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE as GLint);
    // SAFETY: one value.
    unsafe { glGetTexParameteriv(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, &mut v) };
    assert_eq!(v as GLenum, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_LINEAR as GLint);
    expect_error(GL_INVALID_ENUM);
    // Levels: NULL pixels allocate; height and depth reported.
    // SAFETY: NULL pixels.
    unsafe {
        glTexImage3D(
            GL_TEXTURE_3D,
            0,
            GL_RGBA as GLint,
            8,
            4,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            ptr::null(),
        );
        glTexImage1D(
            GL_TEXTURE_1D,
            1,
            GL_LUMINANCE as GLint,
            6,
            0,
            GL_LUMINANCE,
            GL_UNSIGNED_BYTE,
            ptr::null(),
        );
    }
    expect_error(GL_NO_ERROR);
    assert_eq!(level_int(GL_TEXTURE_3D, 0, GL_TEXTURE_WIDTH), 8);
    assert_eq!(level_int(GL_TEXTURE_3D, 0, GL_TEXTURE_HEIGHT), 4);
    assert_eq!(level_int(GL_TEXTURE_3D, 0, GL_TEXTURE_DEPTH), 2);
    assert_eq!(
        level_int(GL_TEXTURE_3D, 0, GL_TEXTURE_INTERNAL_FORMAT),
        GL_RGBA as GLint
    );
    assert_eq!(level_int(GL_TEXTURE_1D, 1, GL_TEXTURE_WIDTH), 6);
    assert_eq!(level_int(GL_TEXTURE_1D, 1, GL_TEXTURE_HEIGHT), 1);
    assert_eq!(level_int(GL_TEXTURE_1D, 1, GL_TEXTURE_DEPTH), 1);
    assert_eq!(level_int(GL_TEXTURE_1D, 1, GL_TEXTURE_LUMINANCE_SIZE), 8);
    assert_eq!(
        level_int(GL_TEXTURE_1D, 1, GL_TEXTURE_INTERNAL_FORMAT),
        GL_LUMINANCE as GLint
    );
    // SAFETY: NULL pixels.
    unsafe {
        glTexImage3D(
            GL_TEXTURE_3D,
            1,
            GL_RGB8 as GLint,
            4,
            2,
            1,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            ptr::null(),
        );
    }
    assert_eq!(
        level_int(GL_TEXTURE_3D, 1, GL_TEXTURE_INTERNAL_FORMAT),
        GL_RGB8 as GLint
    );
    assert_eq!(level_int(GL_TEXTURE_3D, 2, GL_TEXTURE_INTERNAL_FORMAT), 1);
    assert_eq!(level_int(GL_TEXTURE_3D, 9, GL_TEXTURE_WIDTH), -7);
    expect_error(GL_INVALID_VALUE);
    // Bad targets for each command.
    // SAFETY: NULL pixels.
    unsafe {
        glTexImage1D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as GLint,
            1,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            ptr::null(),
        );
    }
    expect_error(GL_INVALID_ENUM);
    // SAFETY: NULL pixels.
    unsafe {
        glTexSubImage3D(
            GL_TEXTURE_2D,
            0,
            0,
            0,
            0,
            1,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            ptr::null(),
        );
    }
    expect_error(GL_INVALID_ENUM);
    glCopyTexImage1D(GL_TEXTURE_3D, 0, GL_RGB, 0, 0, 1, 0);
    expect_error(GL_INVALID_ENUM);
    glCopyTexSubImage3D(GL_TEXTURE_1D, 0, 0, 0, 0, 0, 0, 1, 1);
    expect_error(GL_INVALID_ENUM);
    glCopyTexSubImage2D(GL_TEXTURE_3D, 0, 0, 0, 0, 0, 1, 1);
    expect_error(GL_INVALID_ENUM);
    // Inside glBegin/glEnd: GL_INVALID_OPERATION.
    glBegin(GL_TRIANGLES);
    glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 0, 0, 0, 1);
    glEnd();
    expect_error(GL_INVALID_OPERATION);
}

/// glTexSubImage3D then glGetTexImage(GL_TEXTURE_3D) round trip, with
/// GL_UNPACK_IMAGE_HEIGHT in the upload (§3.8.1, §6.1.4).
#[test]
fn sub_image_and_get_tex_image_3d() {
    let _s = Session::new(4, 4);
    glBindTexture(GL_TEXTURE_3D, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    // SAFETY: NULL pixels.
    unsafe {
        glTexImage3D(
            GL_TEXTURE_3D,
            0,
            GL_LUMINANCE as GLint,
            2,
            2,
            3,
            0,
            GL_LUMINANCE,
            GL_UNSIGNED_BYTE,
            ptr::null(),
        );
    }
    // A 2x1x2 box from memory with 2 rows per image.
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 2);
    let box_ = [11u8, 12, 0, 0, 21, 22];
    // SAFETY: (2 − 1) images of 2 rows of 2 bytes, plus one row: 6 bytes.
    unsafe {
        glTexSubImage3D(
            GL_TEXTURE_3D,
            0,
            0,
            1,
            1,
            2,
            1,
            2,
            GL_LUMINANCE,
            GL_UNSIGNED_BYTE,
            box_.as_ptr().cast(),
        );
    }
    expect_error(GL_NO_ERROR);
    let mut out = [0xEEu8; 12];
    // SAFETY: 2x2x3 one-byte texels.
    unsafe {
        glGetTexImage(
            GL_TEXTURE_3D,
            0,
            GL_LUMINANCE,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        )
    };
    expect_error(GL_NO_ERROR);
    assert_eq!(out, [0, 0, 0, 0, 0, 0, 11, 12, 0, 0, 21, 22]);
}

/// Absurd sizes with a real (small) pointer: GL_INVALID_VALUE before any
/// memory is measured or read (no panic, nothing read past the buffer).
#[test]
fn absurd_sizes_are_refused_before_reading() {
    let _s = Session::new(4, 4);
    let px = [0u8; 16];
    glBindTexture(GL_TEXTURE_3D, 1);
    glBindTexture(GL_TEXTURE_1D, 2);
    // SAFETY: each call is refused before reading `px`.
    unsafe {
        let p = px.as_ptr().cast();
        glTexImage3D(
            GL_TEXTURE_3D,
            0,
            GL_RGBA as GLint,
            1 << 30,
            1 << 30,
            1 << 30,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            p,
        );
        expect_error(GL_INVALID_VALUE);
        glTexImage3D(
            GL_TEXTURE_3D,
            0,
            GL_RGBA as GLint,
            4,
            4,
            GLsizei::MAX,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            p,
        );
        expect_error(GL_INVALID_VALUE);
        glTexSubImage3D(
            GL_TEXTURE_3D,
            0,
            0,
            0,
            0,
            1,
            GLsizei::MAX,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            p,
        );
        expect_error(GL_INVALID_VALUE);
        glTexImage1D(
            GL_TEXTURE_1D,
            0,
            GL_RGBA as GLint,
            GLsizei::MAX,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            p,
        );
        expect_error(GL_INVALID_VALUE);
        glTexSubImage1D(GL_TEXTURE_1D, 0, 0, -1, GL_RGBA, GL_UNSIGNED_BYTE, p);
        expect_error(GL_INVALID_VALUE);
        // A depth of 0: an empty level, no error, nothing read.
        glTexImage3D(
            GL_TEXTURE_3D,
            0,
            GL_RGBA as GLint,
            4,
            4,
            0,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            p,
        );
        expect_error(GL_NO_ERROR);
    }
    assert_eq!(level_int(GL_TEXTURE_3D, 0, GL_TEXTURE_DEPTH), 0);
    assert_eq!(level_int(GL_TEXTURE_3D, 0, GL_TEXTURE_HEIGHT), 4);
}
