//! Cube maps through the C ABI (ARB_texture_cube_map, GL 1.5 §3.8.1,
//! §3.8.6, §3.8.10, §3.8.12, §6.1.3; ARB_seamless_cube_map): the targets
//! every texture entry point takes, the errors (GL_INVALID_ENUM for a face
//! target where GL_TEXTURE_CUBE_MAP is meant and the reverse,
//! GL_INVALID_VALUE for a face that is not square, GL_INVALID_OPERATION
//! for a name bound to the other target), the queries, the enables, the
//! extension strings, and a textured draw.

mod ffi_common;
use ffi_common::*;
use std::ffi::CStr;
use std::ptr;

const FACES: [GLenum; 6] = [
    GL_TEXTURE_CUBE_MAP_POSITIVE_X,
    GL_TEXTURE_CUBE_MAP_NEGATIVE_X,
    GL_TEXTURE_CUBE_MAP_POSITIVE_Y,
    GL_TEXTURE_CUBE_MAP_NEGATIVE_Y,
    GL_TEXTURE_CUBE_MAP_POSITIVE_Z,
    GL_TEXTURE_CUBE_MAP_NEGATIVE_Z,
];

fn int(pname: GLenum) -> GLint {
    let mut v = [-7; 4];
    // SAFETY: room for four values.
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    v[0]
}

fn level_int(target: GLenum, level: GLint, pname: GLenum) -> GLint {
    let mut v = -7;
    // SAFETY: one value.
    unsafe { glGetTexLevelParameteriv(target, level, pname, &mut v) };
    v
}

fn param_int(target: GLenum, pname: GLenum) -> GLint {
    let mut v = -7;
    // SAFETY: one value.
    unsafe { glGetTexParameteriv(target, pname, &mut v) };
    v
}

/// glTexImage2D of an `n` x `n` level of face target `target`, every texel
/// `rgba`, with internal format `internal`.
fn face_image(target: GLenum, level: GLint, internal: GLint, n: GLsizei, rgba: [u8; 4]) {
    let data: Vec<u8> = (0..n * n).flat_map(|_| rgba).collect();
    // SAFETY: n x n RGBA bytes with the default unpack alignment of 4.
    unsafe {
        glTexImage2D(
            target,
            level,
            internal,
            n,
            n,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            data.as_ptr().cast(),
        )
    };
}

#[test]
fn targets_errors_and_queries() {
    let _s = Session::new(4, 4);
    assert_eq!(
        int(GL_MAX_CUBE_MAP_TEXTURE_SIZE),
        parvo::MAX_TEXTURE_SIZE as GLint
    );
    assert_eq!(int(GL_TEXTURE_BINDING_CUBE_MAP), 0);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 3);
    expect_error(GL_NO_ERROR);
    assert_eq!(int(GL_TEXTURE_BINDING_CUBE_MAP), 3);
    assert_eq!(int(GL_TEXTURE_BINDING_2D), 0);
    assert_eq!(glIsTexture(3), GL_TRUE);
    // Face targets where an object target is meant.
    glBindTexture(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 3);
    expect_error(GL_INVALID_ENUM);
    glTexParameteri(
        GL_TEXTURE_CUBE_MAP_NEGATIVE_Y,
        GL_TEXTURE_MIN_FILTER,
        GL_LINEAR as GLint,
    );
    expect_error(GL_INVALID_ENUM);
    glGenerateMipmap(GL_TEXTURE_CUBE_MAP_POSITIVE_Z);
    expect_error(GL_INVALID_ENUM);
    assert_eq!(
        param_int(GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_MIN_FILTER),
        -7
    );
    expect_error(GL_INVALID_ENUM);
    // GL_TEXTURE_CUBE_MAP where an image target is meant; the proxy.
    face_image(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA as GLint, 2, [0; 4]);
    expect_error(GL_INVALID_ENUM);
    // The cube-map proxy answers (ARB_texture_cube_map): tests/ffi_proxy_dims.rs.
    face_image(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA as GLint, 2, [0; 4]);
    expect_error(GL_NO_ERROR);
    assert_eq!(level_int(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH), 2);
    assert_eq!(level_int(GL_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH), -7);
    expect_error(GL_INVALID_ENUM);
    // SAFETY: NULL pixels: no memory is read.
    unsafe {
        glTexSubImage2D(
            GL_TEXTURE_CUBE_MAP,
            0,
            0,
            0,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            ptr::null(),
        )
    };
    expect_error(GL_INVALID_ENUM);
    // Non-square face images.
    // SAFETY: NULL pixels.
    unsafe {
        glTexImage2D(
            FACES[2],
            0,
            GL_RGB as GLint,
            4,
            2,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            ptr::null(),
        )
    };
    expect_error(GL_INVALID_VALUE);
    assert_eq!(level_int(FACES[2], 0, GL_TEXTURE_WIDTH), 0);
    // Each face its own levels and internal format.
    for (k, &f) in FACES.iter().enumerate() {
        let internal = if k % 2 == 0 { GL_RGB8 as GLint } else { 3 };
        face_image(f, 0, internal, 4, [k as u8 * 40, 0, 0, 255]);
    }
    expect_error(GL_NO_ERROR);
    for (k, &f) in FACES.iter().enumerate() {
        assert_eq!(level_int(f, 0, GL_TEXTURE_WIDTH), 4);
        assert_eq!(level_int(f, 0, GL_TEXTURE_HEIGHT), 4);
        let internal = if k % 2 == 0 { GL_RGB8 as GLint } else { 3 };
        assert_eq!(level_int(f, 0, GL_TEXTURE_INTERNAL_FORMAT), internal);
        assert_eq!(level_int(f, 1, GL_TEXTURE_WIDTH), 0);
        assert_eq!(level_int(f, 0, GL_TEXTURE_RED_SIZE), 8);
    }
    // The default 2D texture has none of them.
    assert_eq!(level_int(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 0);
    // glTexParameter / glGetTexParameter on the cube map.
    glTexParameteri(
        GL_TEXTURE_CUBE_MAP,
        GL_TEXTURE_MIN_FILTER,
        GL_LINEAR_MIPMAP_LINEAR as GLint,
    );
    glTexParameteri(
        GL_TEXTURE_CUBE_MAP,
        GL_TEXTURE_WRAP_S,
        GL_CLAMP_TO_EDGE as GLint,
    );
    glTexParameteri(
        GL_TEXTURE_CUBE_MAP,
        GL_TEXTURE_WRAP_R,
        GL_CLAMP_TO_EDGE as GLint,
    );
    expect_error(GL_NO_ERROR);
    assert_eq!(
        param_int(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER),
        GL_LINEAR_MIPMAP_LINEAR as GLint
    );
    assert_eq!(
        param_int(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S),
        GL_CLAMP_TO_EDGE as GLint
    );
    assert_eq!(
        param_int(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER),
        GL_NEAREST_MIPMAP_LINEAR as GLint
    );
    // glGenerateMipmap: every face, the levels taking each face's format.
    glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
    expect_error(GL_NO_ERROR);
    for (k, &f) in FACES.iter().enumerate() {
        assert_eq!(level_int(f, 2, GL_TEXTURE_WIDTH), 1);
        let internal = if k % 2 == 0 { GL_RGB8 as GLint } else { 3 };
        assert_eq!(level_int(f, 2, GL_TEXTURE_INTERNAL_FORMAT), internal);
    }
    // Sub-images of a face.
    let red = [255u8, 0, 0, 255];
    // SAFETY: one RGBA pixel.
    unsafe {
        glTexSubImage2D(
            FACES[4],
            0,
            3,
            3,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            red.as_ptr().cast(),
        )
    };
    expect_error(GL_NO_ERROR);
    // SAFETY: as above.
    unsafe {
        glTexSubImage2D(
            FACES[4],
            5,
            0,
            0,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            red.as_ptr().cast(),
        )
    };
    expect_error(GL_INVALID_OPERATION);
    // A name's target is fixed by its first bind.
    glBindTexture(GL_TEXTURE_2D, 3);
    expect_error(GL_INVALID_OPERATION);
    glBindTexture(GL_TEXTURE_2D, 8);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 8);
    expect_error(GL_INVALID_OPERATION);
    assert_eq!(int(GL_TEXTURE_BINDING_CUBE_MAP), 3);
    // glGenerateMipmap on cube map 9 with one face only.
    glBindTexture(GL_TEXTURE_CUBE_MAP, 9);
    face_image(FACES[0], 0, GL_RGBA as GLint, 4, red);
    glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
    expect_error(GL_INVALID_OPERATION);
    // Deleting a bound cube map: back to the default one.
    let names = [9u32, 3];
    // SAFETY: two names.
    unsafe { glDeleteTextures(2, names.as_ptr()) };
    assert_eq!(int(GL_TEXTURE_BINDING_CUBE_MAP), 0);
    assert_eq!(glIsTexture(3), GL_FALSE);
    assert_eq!(level_int(FACES[0], 0, GL_TEXTURE_WIDTH), 0);
    // Inside glBegin/glEnd: GL_INVALID_OPERATION.
    glBegin(GL_TRIANGLES);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 1);
    glEnd();
    expect_error(GL_INVALID_OPERATION);
}

#[test]
fn enables_and_extension_strings() {
    let _s = Session::new(4, 4);
    for cap in [GL_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP_SEAMLESS] {
        assert_eq!(glIsEnabled(cap), GL_FALSE);
        glEnable(cap);
        assert_eq!(glIsEnabled(cap), GL_TRUE);
        let mut b = 0;
        // SAFETY: one value.
        unsafe { glGetBooleanv(cap, &mut b) };
        assert_eq!(b, GL_TRUE);
    }
    expect_error(GL_NO_ERROR);
    // GL_TEXTURE_CUBE_MAP is per unit, the seamless option global.
    glActiveTexture(GL_TEXTURE3);
    assert_eq!(glIsEnabled(GL_TEXTURE_CUBE_MAP), GL_FALSE);
    assert_eq!(glIsEnabled(GL_TEXTURE_CUBE_MAP_SEAMLESS), GL_TRUE);
    glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    glActiveTexture(GL_TEXTURE0);
    assert_eq!(glIsEnabled(GL_TEXTURE_CUBE_MAP), GL_TRUE);
    assert_eq!(glIsEnabled(GL_TEXTURE_CUBE_MAP_SEAMLESS), GL_FALSE);
    // SAFETY: glGetString returns a static NUL-terminated string.
    let ext = unsafe { CStr::from_ptr(glGetString(GL_EXTENSIONS).cast()) };
    let ext: Vec<&str> = ext.to_str().unwrap().split(' ').collect();
    for name in [
        "GL_ARB_texture_cube_map",
        "GL_EXT_texture_cube_map",
        "GL_ARB_seamless_cube_map",
    ] {
        assert!(ext.contains(&name), "{name} missing from {ext:?}");
    }
}

/// A cube map drawn through the C ABI: a unit with GL_TEXTURE_CUBE_MAP on
/// samples the face (s, t, r) points at (GL 1.5 §3.8.6, table 3.19), and
/// wins over GL_TEXTURE_2D on the same unit (§3.8.15); gluBuild2DMipmaps
/// builds a face's pyramid.
#[test]
fn drawing_with_a_cube_map() {
    let s = Session::new(8, 8);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 1);
    for (k, &f) in FACES.iter().enumerate() {
        let data: Vec<u8> = (0..16)
            .flat_map(|_| [40 * k as u8 + 20, 100, 200 - 30 * k as u8, 255])
            .collect();
        // SAFETY: a 4x4 RGBA image.
        let r = unsafe {
            gluBuild2DMipmaps(
                f,
                GL_RGBA as GLint,
                4,
                4,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                data.as_ptr().cast(),
            )
        };
        assert_eq!(r, 0);
        assert_eq!(level_int(f, 2, GL_TEXTURE_WIDTH), 1);
    }
    // SAFETY: a 1-byte image.
    let r = unsafe {
        gluBuild2DMipmaps(
            GL_TEXTURE_CUBE_MAP,
            GL_RGBA as GLint,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            [0u8; 4].as_ptr().cast(),
        )
    };
    assert_eq!(r, GLU_INVALID_ENUM as GLint);
    glTexParameteri(
        GL_TEXTURE_CUBE_MAP,
        GL_TEXTURE_MIN_FILTER,
        GL_NEAREST_MIPMAP_NEAREST as GLint,
    );
    glTexParameteri(
        GL_TEXTURE_CUBE_MAP,
        GL_TEXTURE_MAG_FILTER,
        GL_NEAREST as GLint,
    );
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as GLint);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glEnable(GL_TEXTURE_2D);
    pixel_projection(8, 8);
    for (k, dir) in [
        [1.0f32, 0.2, -0.1],
        [-1.0, 0.1, 0.2],
        [0.2, 1.0, 0.1],
        [0.1, -1.0, 0.3],
        [0.1, 0.2, 1.0],
        [-0.2, 0.1, -1.0],
    ]
    .iter()
    .enumerate()
    {
        glTexCoord3f(dir[0], dir[1], dir[2]);
        rect(0.0, 0.0, 8.0, 8.0);
        glFinish();
        assert_eq!(
            s.pixel(4, 4),
            [40 * k as u8 + 20, 100, 200 - 30 * k as u8, 255],
            "face {k}"
        );
    }
    expect_error(GL_NO_ERROR);
}
