//! Mipmaps through the C ABI: every glTexParameter of GL 1.5 §3.8.4 (and
//! EXT_texture_filter_anisotropic, SGIS_generate_mipmap, parvo's area
//! filter) set and read back with GL's conversions (GL 1.5 §6.1.2-6.1.3),
//! their errors, glGetTexLevelParameter (table 6.16), gluBuild2DMipmaps and
//! gluScaleImage (GLU 1.3 §3.1-3.2), glGenerateMipmap and GL_GENERATE_MIPMAP
//! (GL 1.4 §3.8.8).
//!
//! Where GL leaves a conversion open, the expected values are the ones Mesa
//! (softpipe) gives for the same calls, measured with a C program.

mod ffi_common;
use ffi_common::*;
use std::ffi::CStr;

const T2D: GLenum = GL_TEXTURE_2D;

fn get_i(pname: GLenum) -> GLint {
    let mut v = [-77; 4];
    // SAFETY: room for 4 values.
    unsafe { glGetTexParameteriv(T2D, pname, v.as_mut_ptr()) };
    v[0]
}

fn get_f(pname: GLenum) -> GLfloat {
    let mut v = [-77.0; 4];
    // SAFETY: room for 4 values.
    unsafe { glGetTexParameterfv(T2D, pname, v.as_mut_ptr()) };
    v[0]
}

fn level_i(level: GLint, pname: GLenum) -> GLint {
    let mut v = -77;
    // SAFETY: one value.
    unsafe { glGetTexLevelParameteriv(T2D, level, pname, &mut v) };
    v
}

fn float_state(pname: GLenum) -> GLfloat {
    let mut v = [-77.0; 16];
    // SAFETY: room for 16 values.
    unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
    v[0]
}

/// A fresh texture object bound to GL_TEXTURE_2D.
fn new_texture() -> GLuint {
    let mut name = 0;
    // SAFETY: one name.
    unsafe { glGenTextures(1, &mut name) };
    glBindTexture(T2D, name);
    name
}

/// Specifies `level` as `w` x `h` RGBA bytes.
fn tex_image(level: GLint, internal: GLenum, w: i32, h: i32, texels: &[[u8; 4]]) {
    assert_eq!(texels.len(), (w * h) as usize);
    // SAFETY: `texels` holds w·h RGBA pixels (alignment 4 fits RGBA rows).
    unsafe {
        glTexImage2D(
            T2D,
            level,
            internal as GLint,
            w,
            h,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            texels.as_ptr().cast(),
        )
    };
}

fn grey(v: u8) -> [u8; 4] {
    [v, v, v, 255]
}

/// The texels of `level` of the bound texture, read back by drawing it
/// pixel for texel (base = max level = `level`, GL_NEAREST, GL_REPLACE) into
/// the bottom-left `w` x `h` pixels of the session's buffer.
fn read_level(s: &Session, level: GLint, w: i32, h: i32) -> Vec<[u8; 4]> {
    glTexParameteri(T2D, GL_TEXTURE_BASE_LEVEL, level);
    glTexParameteri(T2D, GL_TEXTURE_MAX_LEVEL, level);
    glTexParameteri(T2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as GLint);
    glTexParameteri(T2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as GLint);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as GLint);
    glEnable(T2D);
    glViewport(0, 0, s.width, s.height);
    pixel_projection(s.width, s.height);
    glClear(GL_COLOR_BUFFER_BIT);
    let (x1, y1) = (w as f32, h as f32);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0, 0.0);
    glVertex2f(0.0, 0.0);
    glTexCoord2f(1.0, 0.0);
    glVertex2f(x1, 0.0);
    glTexCoord2f(1.0, 1.0);
    glVertex2f(x1, y1);
    glTexCoord2f(0.0, 1.0);
    glVertex2f(0.0, y1);
    glEnd();
    glFinish();
    expect_error(GL_NO_ERROR);
    (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .map(|(x, y)| s.pixel(x, y))
        .collect()
}

// GL 1.5 §3.8.4 and §6.1.3: enum parameters read back as set, from the
// integer and the float forms, as integers and as floats.
#[test]
fn filter_and_wrap_parameters_round_trip() {
    let _s = Session::new(4, 4);
    new_texture();
    assert_eq!(
        get_i(GL_TEXTURE_MIN_FILTER) as GLenum,
        GL_NEAREST_MIPMAP_LINEAR
    );
    for f in [
        GL_NEAREST,
        GL_LINEAR,
        GL_NEAREST_MIPMAP_NEAREST,
        GL_LINEAR_MIPMAP_NEAREST,
        GL_NEAREST_MIPMAP_LINEAR,
        GL_LINEAR_MIPMAP_LINEAR,
    ] {
        glTexParameteri(T2D, GL_TEXTURE_MIN_FILTER, f as GLint);
        assert_eq!(get_i(GL_TEXTURE_MIN_FILTER) as GLenum, f);
        glTexParameteri(T2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as GLint);
        glTexParameterf(T2D, GL_TEXTURE_MIN_FILTER, f as GLfloat);
        assert_eq!(get_f(GL_TEXTURE_MIN_FILTER), f as GLfloat);
    }
    for f in [GL_NEAREST, GL_LINEAR] {
        let v = f as GLint;
        // SAFETY: one value.
        unsafe { glTexParameteriv(T2D, GL_TEXTURE_MAG_FILTER, &v) };
        assert_eq!(get_i(GL_TEXTURE_MAG_FILTER) as GLenum, f);
    }
    for w in [
        GL_REPEAT,
        GL_CLAMP,
        GL_CLAMP_TO_EDGE,
        GL_CLAMP_TO_BORDER,
        GL_MIRRORED_REPEAT,
    ] {
        glTexParameteri(T2D, GL_TEXTURE_WRAP_S, w as GLint);
        let v = w as GLfloat;
        // SAFETY: one value.
        unsafe { glTexParameterfv(T2D, GL_TEXTURE_WRAP_T, &v) };
        assert_eq!(get_i(GL_TEXTURE_WRAP_S) as GLenum, w);
        assert_eq!(get_i(GL_TEXTURE_WRAP_T) as GLenum, w);
    }
    expect_error(GL_NO_ERROR);
}

// GL 1.5 §3.8.4, §6.1.2: the border colour is clamped to [0, 1] when set;
// as integers it reads back as c·(2^31 − 1) (Mesa's values).
#[test]
fn border_color_clamps_and_converts() {
    let _s = Session::new(4, 4);
    new_texture();
    let c = [0.5f32, -1.0, 2.0, 0.25];
    // SAFETY: four values each.
    let (f, i) = unsafe {
        glTexParameterfv(T2D, GL_TEXTURE_BORDER_COLOR, c.as_ptr());
        let mut f = [0.0f32; 4];
        let mut i = [0i32; 4];
        glGetTexParameterfv(T2D, GL_TEXTURE_BORDER_COLOR, f.as_mut_ptr());
        glGetTexParameteriv(T2D, GL_TEXTURE_BORDER_COLOR, i.as_mut_ptr());
        (f, i)
    };
    assert_eq!(f, [0.5, 0.0, 1.0, 0.25]);
    assert_eq!(i, [1073741823, 0, 2147483647, 536870911]);
    // Integers map [−2^31, 2^31 − 1] onto [−1, 1] by (2c + 1)/(2^32 − 1)
    // (table 2.6), so 0 is a hair above 0; then the clamp to [0, 1].
    let ints = [i32::MAX, 0, i32::MAX / 2 + 1, -5];
    // SAFETY: four values.
    unsafe { glTexParameteriv(T2D, GL_TEXTURE_BORDER_COLOR, ints.as_ptr()) };
    let mut f = [0.0f32; 4];
    // SAFETY: four values.
    unsafe { glGetTexParameterfv(T2D, GL_TEXTURE_BORDER_COLOR, f.as_mut_ptr()) };
    assert_eq!(f[0], 1.0);
    assert_eq!(f[1], (1.0 / 4294967295.0f64) as f32);
    assert!((f[2] - 0.5).abs() < 1e-6, "{}", f[2]);
    assert_eq!(f[3], 0.0);
    expect_error(GL_NO_ERROR);
}

// GL 1.5 §3.8.4, §6.1.2: LOD and level parameters. Floats read back exactly
// as floats and rounded to nearest as integers; integer parameters given as
// floats are rounded (Mesa: 1.7 → 2, 2.5 → 3).
#[test]
fn lod_and_level_parameters_round_trip() {
    let _s = Session::new(4, 4);
    new_texture();
    assert_eq!(get_f(GL_TEXTURE_MIN_LOD), -1000.0);
    assert_eq!(get_f(GL_TEXTURE_MAX_LOD), 1000.0);
    assert_eq!(get_i(GL_TEXTURE_BASE_LEVEL), 0);
    assert_eq!(get_i(GL_TEXTURE_MAX_LEVEL), 1000);
    assert_eq!(get_f(GL_TEXTURE_LOD_BIAS), 0.0);
    glTexParameterf(T2D, GL_TEXTURE_MIN_LOD, 2.5);
    assert_eq!(
        (get_f(GL_TEXTURE_MIN_LOD), get_i(GL_TEXTURE_MIN_LOD)),
        (2.5, 3)
    );
    glTexParameterf(T2D, GL_TEXTURE_MIN_LOD, -2.5);
    assert_eq!(get_i(GL_TEXTURE_MIN_LOD), -3);
    glTexParameterf(T2D, GL_TEXTURE_MAX_LOD, 2.7);
    assert_eq!(
        (get_f(GL_TEXTURE_MAX_LOD), get_i(GL_TEXTURE_MAX_LOD)),
        (2.7, 3)
    );
    glTexParameteri(T2D, GL_TEXTURE_MAX_LOD, 4);
    assert_eq!(get_f(GL_TEXTURE_MAX_LOD), 4.0);
    glTexParameterf(T2D, GL_TEXTURE_BASE_LEVEL, 1.7);
    assert_eq!(get_i(GL_TEXTURE_BASE_LEVEL), 2);
    glTexParameterf(T2D, GL_TEXTURE_MAX_LEVEL, 2.5);
    assert_eq!(
        (get_i(GL_TEXTURE_MAX_LEVEL), get_f(GL_TEXTURE_MAX_LEVEL)),
        (3, 3.0)
    );
    glTexParameterf(T2D, GL_TEXTURE_LOD_BIAS, 1.6);
    assert_eq!(
        (get_f(GL_TEXTURE_LOD_BIAS), get_i(GL_TEXTURE_LOD_BIAS)),
        (1.6, 2)
    );
    // Not clamped when set (the sum of biases is clamped when used).
    glTexParameterf(T2D, GL_TEXTURE_LOD_BIAS, 100.0);
    assert_eq!(get_f(GL_TEXTURE_LOD_BIAS), 100.0);
    // Per texture object: a second object has the initial values.
    new_texture();
    assert_eq!(get_f(GL_TEXTURE_LOD_BIAS), 0.0);
    assert_eq!(get_i(GL_TEXTURE_BASE_LEVEL), 0);
    expect_error(GL_NO_ERROR);
}

// EXT_texture_filter_anisotropic: initial 1; values over the maximum are
// clamped to GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT = 16; below 1 (and NaN) is
// GL_INVALID_VALUE and changes nothing.
#[test]
fn max_anisotropy_parameter() {
    let _s = Session::new(4, 4);
    new_texture();
    assert_eq!(float_state(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT), 16.0);
    assert_eq!(get_f(GL_TEXTURE_MAX_ANISOTROPY_EXT), 1.0);
    glTexParameterf(T2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 4.5);
    assert_eq!(get_f(GL_TEXTURE_MAX_ANISOTROPY_EXT), 4.5);
    assert_eq!(get_i(GL_TEXTURE_MAX_ANISOTROPY_EXT), 5);
    glTexParameteri(T2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 100);
    assert_eq!(get_f(GL_TEXTURE_MAX_ANISOTROPY_EXT), 16.0);
    expect_error(GL_NO_ERROR);
    for bad in [0.5, 0.0, -3.0, f32::NAN] {
        glTexParameterf(T2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, bad);
        expect_error(GL_INVALID_VALUE);
        assert_eq!(get_f(GL_TEXTURE_MAX_ANISOTROPY_EXT), 16.0);
    }
    glTexParameteri(T2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 0);
    expect_error(GL_INVALID_VALUE);
    glTexParameterf(T2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 1.0);
    assert_eq!(get_f(GL_TEXTURE_MAX_ANISOTROPY_EXT), 1.0);
    expect_error(GL_NO_ERROR);
}

// parvo's area filter: GL_TEXTURE_AREA_FILTER_PARVO (0x6A00) takes GL_NONE
// or GL_EWA_PARVO (0x6A01); anything else is GL_INVALID_ENUM.
#[test]
fn area_filter_parameter() {
    let _s = Session::new(4, 4);
    assert_eq!(GL_TEXTURE_AREA_FILTER_PARVO, 0x6A00);
    assert_eq!(GL_EWA_PARVO, 0x6A01);
    new_texture();
    assert_eq!(get_i(GL_TEXTURE_AREA_FILTER_PARVO) as GLenum, GL_NONE);
    glTexParameteri(T2D, GL_TEXTURE_AREA_FILTER_PARVO, GL_EWA_PARVO as GLint);
    assert_eq!(get_i(GL_TEXTURE_AREA_FILTER_PARVO) as GLenum, GL_EWA_PARVO);
    assert_eq!(get_f(GL_TEXTURE_AREA_FILTER_PARVO), GL_EWA_PARVO as GLfloat);
    expect_error(GL_NO_ERROR);
    for bad in [GL_EWA_PARVO + 1, GL_LINEAR, 1] {
        glTexParameteri(T2D, GL_TEXTURE_AREA_FILTER_PARVO, bad as GLint);
        expect_error(GL_INVALID_ENUM);
        assert_eq!(get_i(GL_TEXTURE_AREA_FILTER_PARVO) as GLenum, GL_EWA_PARVO);
    }
    glTexParameterf(T2D, GL_TEXTURE_AREA_FILTER_PARVO, GL_NONE as GLfloat);
    assert_eq!(get_i(GL_TEXTURE_AREA_FILTER_PARVO) as GLenum, GL_NONE);
    expect_error(GL_NO_ERROR);
}

// SGIS_generate_mipmap / GL 1.4 §3.8.4: a boolean, initially GL_FALSE; any
// nonzero integer is GL_TRUE (floats round first: Mesa reads 0.3 as false).
#[test]
fn generate_mipmap_parameter() {
    let _s = Session::new(4, 4);
    new_texture();
    assert_eq!(get_i(GL_GENERATE_MIPMAP), 0);
    glTexParameteri(T2D, GL_GENERATE_MIPMAP, 5);
    assert_eq!(get_i(GL_GENERATE_MIPMAP), 1);
    assert_eq!(get_f(GL_GENERATE_MIPMAP), 1.0);
    glTexParameterf(T2D, GL_GENERATE_MIPMAP, 0.3);
    assert_eq!(get_i(GL_GENERATE_MIPMAP), 0);
    glTexParameteri(T2D, GL_GENERATE_MIPMAP, GL_TRUE as GLint);
    assert_eq!(get_i(GL_GENERATE_MIPMAP), 1);
    expect_error(GL_NO_ERROR);
}

// GL 1.5 §2.5, §3.8.4: each bad value with its error, and the parameter is
// left unchanged.
#[test]
fn bad_parameter_values_and_their_errors() {
    let _s = Session::new(4, 4);
    new_texture();
    glTexParameteri(T2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR as GLint);
    expect_error(GL_INVALID_ENUM);
    assert_eq!(get_i(GL_TEXTURE_MAG_FILTER) as GLenum, GL_LINEAR);
    glTexParameteri(T2D, GL_TEXTURE_MIN_FILTER, 0x1234);
    expect_error(GL_INVALID_ENUM);
    assert_eq!(
        get_i(GL_TEXTURE_MIN_FILTER) as GLenum,
        GL_NEAREST_MIPMAP_LINEAR
    );
    glTexParameteri(T2D, GL_TEXTURE_WRAP_S, GL_LINEAR as GLint);
    expect_error(GL_INVALID_ENUM);
    glTexParameteri(T2D, GL_TEXTURE_BASE_LEVEL, -1);
    expect_error(GL_INVALID_VALUE);
    glTexParameteri(T2D, GL_TEXTURE_MAX_LEVEL, -1);
    expect_error(GL_INVALID_VALUE);
    assert_eq!(get_i(GL_TEXTURE_BASE_LEVEL), 0);
    assert_eq!(get_i(GL_TEXTURE_MAX_LEVEL), 1000);
    // A colour needs the vector form.
    glTexParameterf(T2D, GL_TEXTURE_BORDER_COLOR, 0.5);
    expect_error(GL_INVALID_ENUM);
    // Unknown parameter and target.
    glTexParameteri(T2D, 0x7777, 0);
    expect_error(GL_INVALID_ENUM);
    glTexParameteri(
        GL_PROXY_TEXTURE_2D,
        GL_TEXTURE_MIN_FILTER,
        GL_LINEAR as GLint,
    );
    expect_error(GL_INVALID_ENUM);
    assert_eq!(get_i(0x7777), -77);
    expect_error(GL_INVALID_ENUM);
    // Not between glBegin and glEnd (GL 1.5 §2.6.3).
    glBegin(GL_TRIANGLES);
    glTexParameteri(T2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR as GLint);
    glEnd();
    expect_error(GL_INVALID_OPERATION);
    assert_eq!(
        get_i(GL_TEXTURE_MIN_FILTER) as GLenum,
        GL_NEAREST_MIPMAP_LINEAR
    );
}

// GL 1.5 §3.8.8, §3.13: the texture unit's LOD bias, per unit; the limit
// GL_MAX_TEXTURE_LOD_BIAS; both extensions announced.
#[test]
fn unit_lod_bias_and_limits() {
    let _s = Session::new(4, 4);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -1.25);
    glActiveTexture(GL_TEXTURE0 + 1);
    glTexEnvi(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 2);
    let mut f = 0.0;
    // SAFETY: one value.
    unsafe { glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &mut f) };
    assert_eq!(f, 2.0);
    glActiveTexture(GL_TEXTURE0);
    // SAFETY: one value.
    unsafe { glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &mut f) };
    assert_eq!(f, -1.25);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_ENV_MODE, 1.0);
    expect_error(GL_INVALID_ENUM);
    let max_bias = float_state(GL_MAX_TEXTURE_LOD_BIAS);
    assert_eq!(max_bias, (parvo::texture::object::MAX_LEVELS - 1) as f32);
    // SAFETY: glGetString returns a static NUL-terminated string.
    let ext = unsafe { CStr::from_ptr(glGetString(GL_EXTENSIONS).cast()) };
    let ext = ext.to_str().unwrap();
    for name in [
        "GL_EXT_texture_filter_anisotropic",
        "GL_SGIS_generate_mipmap",
        "GL_EXT_texture_lod_bias",
    ] {
        assert!(ext.split(' ').any(|e| e == name), "{name} in {ext}");
    }
    expect_error(GL_NO_ERROR);
}

// GL 1.5 table 6.16 and GLU 1.3 §3.2: gluBuild2DMipmaps of 8x4 makes
// levels 8x4, 4x2, 2x1, 1x1, each with the internal format as given (3).
#[test]
fn level_parameters_after_glu_build_2d_mipmaps() {
    let _s = Session::new(4, 4);
    new_texture();
    let image: Vec<u8> = (0..8 * 4 * 4).map(|i| (i * 2) as u8).collect();
    // SAFETY: 8x4 RGBA bytes.
    let r = unsafe {
        gluBuild2DMipmaps(
            T2D,
            3,
            8,
            4,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            image.as_ptr().cast(),
        )
    };
    assert_eq!(r, 0);
    for (level, (w, h)) in [(8, 4), (4, 2), (2, 1), (1, 1)].into_iter().enumerate() {
        let level = level as GLint;
        assert_eq!(level_i(level, GL_TEXTURE_WIDTH), w, "level {level}");
        assert_eq!(level_i(level, GL_TEXTURE_HEIGHT), h, "level {level}");
        assert_eq!(level_i(level, GL_TEXTURE_INTERNAL_FORMAT), 3);
        assert_eq!(level_i(level, GL_TEXTURE_BORDER), 0);
        assert_eq!(level_i(level, GL_TEXTURE_RED_SIZE), 8);
        assert_eq!(level_i(level, GL_TEXTURE_ALPHA_SIZE), 0);
    }
    // Level 4 is not specified: sizes 0, internal format 1 (GL 1.5 table 6.16).
    assert_eq!(level_i(4, GL_TEXTURE_WIDTH), 0);
    assert_eq!(level_i(4, GL_TEXTURE_INTERNAL_FORMAT), 1);
    assert_eq!(level_i(4, GL_TEXTURE_RED_SIZE), 0);
    let mut f = 0.0;
    // SAFETY: one value.
    unsafe { glGetTexLevelParameterfv(T2D, 1, GL_TEXTURE_WIDTH, &mut f) };
    assert_eq!(f, 4.0);
    expect_error(GL_NO_ERROR);
    // Levels outside 0 ..= log2(GL_MAX_TEXTURE_SIZE) = 14: GL_INVALID_VALUE,
    // output untouched; an unknown pname: GL_INVALID_ENUM.
    for bad in [-1, 15, 1000] {
        assert_eq!(level_i(bad, GL_TEXTURE_WIDTH), -77);
        expect_error(GL_INVALID_VALUE);
    }
    assert_eq!(level_i(14, GL_TEXTURE_WIDTH), 0);
    expect_error(GL_NO_ERROR);
    assert_eq!(level_i(0, 0x1234), -77);
    expect_error(GL_INVALID_ENUM);
}

// GL 1.5 table 6.16, table 3.15: the internal format reads back as the
// application gave it, and the component sizes follow the base format
// (the values Mesa reports, all 8 bits in parvo).
#[test]
fn internal_format_and_component_sizes() {
    let _s = Session::new(4, 4);
    new_texture();
    let texels = [grey(0); 4];
    // (format, red/green/blue, alpha, luminance, intensity)
    let table: [(GLenum, i32, i32, i32, i32); 12] = [
        (1, 0, 0, 8, 0),
        (2, 0, 8, 8, 0),
        (3, 8, 0, 0, 0),
        (4, 8, 8, 0, 0),
        (GL_RGB, 8, 0, 0, 0),
        (GL_RGBA8, 8, 8, 0, 0),
        (GL_RGB8, 8, 0, 0, 0),
        (GL_LUMINANCE, 0, 0, 8, 0),
        (GL_LUMINANCE8_ALPHA8, 0, 8, 8, 0),
        (GL_INTENSITY, 0, 0, 0, 8),
        (GL_ALPHA, 0, 8, 0, 0),
        (GL_INTENSITY8, 0, 0, 0, 8),
    ];
    for (format, rgb, a, l, i) in table {
        tex_image(0, format, 2, 2, &texels);
        expect_error(GL_NO_ERROR);
        assert_eq!(level_i(0, GL_TEXTURE_INTERNAL_FORMAT) as GLenum, format);
        assert_eq!(level_i(0, GL_TEXTURE_COMPONENTS) as GLenum, format);
        for pname in [
            GL_TEXTURE_RED_SIZE,
            GL_TEXTURE_GREEN_SIZE,
            GL_TEXTURE_BLUE_SIZE,
        ] {
            assert_eq!(level_i(0, pname), rgb, "0x{format:x}");
        }
        assert_eq!(level_i(0, GL_TEXTURE_ALPHA_SIZE), a, "0x{format:x}");
        assert_eq!(level_i(0, GL_TEXTURE_LUMINANCE_SIZE), l, "0x{format:x}");
        assert_eq!(level_i(0, GL_TEXTURE_INTENSITY_SIZE), i, "0x{format:x}");
        assert_eq!(level_i(0, GL_TEXTURE_DEPTH_SIZE), 0);
    }
    // A refused glTexImage2D leaves the recorded format alone.
    tex_image(0, 99, 2, 2, &texels);
    expect_error(GL_INVALID_VALUE);
    assert_eq!(
        level_i(0, GL_TEXTURE_INTERNAL_FORMAT) as GLenum,
        GL_INTENSITY8
    );
    // A deleted and re-created name starts afresh.
    let name = new_texture();
    tex_image(0, GL_RGB8, 2, 2, &texels);
    // SAFETY: one name.
    unsafe { glDeleteTextures(1, &name) };
    glBindTexture(T2D, name);
    assert_eq!(level_i(0, GL_TEXTURE_INTERNAL_FORMAT), 1);
    tex_image(0, GL_RGB, 2, 2, &texels);
    assert_eq!(level_i(0, GL_TEXTURE_INTERNAL_FORMAT) as GLenum, GL_RGB);
    expect_error(GL_NO_ERROR);
}

// GLU 1.3 §3.1: 2x2 → 1x1 is the 2x2 average, rounded as libGLU rounds
// (Mesa's libGLU gives exactly these bytes for this input).
#[test]
fn glu_scale_image_averages_2x2_to_1x1() {
    let _s = Session::new(4, 4);
    let input: [u8; 16] = [0, 0, 0, 0, 1, 2, 3, 4, 2, 4, 6, 8, 255, 255, 255, 255];
    let mut out = [0xAAu8; 8];
    // SAFETY: a 2x2 RGBA byte image in, room for 1x1 out.
    let r = unsafe {
        gluScaleImage(
            GL_RGBA,
            2,
            2,
            GL_UNSIGNED_BYTE,
            input.as_ptr().cast(),
            1,
            1,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        )
    };
    assert_eq!(r, 0);
    assert_eq!(out, [64, 65, 66, 67, 0xAA, 0xAA, 0xAA, 0xAA]);
    // SAFETY: as above; the bad arguments are refused before any access.
    let (bad_enum, bad_type, bad_value) = unsafe {
        let p = input.as_ptr().cast();
        let q = out.as_mut_ptr().cast();
        (
            gluScaleImage(0x1234, 2, 2, GL_UNSIGNED_BYTE, p, 1, 1, GL_UNSIGNED_BYTE, q),
            gluScaleImage(GL_RGBA, 2, 2, GL_UNSIGNED_BYTE, p, 1, 1, 0x1234, q),
            gluScaleImage(
                GL_RGBA,
                -2,
                2,
                GL_UNSIGNED_BYTE,
                p,
                1,
                1,
                GL_UNSIGNED_BYTE,
                q,
            ),
        )
    };
    assert_eq!(bad_enum, GLU_INVALID_ENUM as GLint);
    assert_eq!(bad_type, GLU_INVALID_ENUM as GLint);
    assert_eq!(bad_value, GLU_INVALID_VALUE as GLint);
    // parvo's GLU does not scale the packed pixel types (GL_INVALID_ENUM
    // as for an unknown type), in either direction.
    // SAFETY: as above; refused before any access.
    let (packed_in, packed_out) = unsafe {
        let p = input.as_ptr().cast();
        let q = out.as_mut_ptr().cast();
        let t = GL_UNSIGNED_INT_8_8_8_8;
        (
            gluScaleImage(GL_RGBA, 1, 1, t, p, 1, 1, GL_UNSIGNED_BYTE, q),
            gluScaleImage(GL_RGBA, 2, 2, GL_UNSIGNED_BYTE, p, 1, 1, t, q),
        )
    };
    assert_eq!(packed_in, GLU_INVALID_ENUM as GLint);
    assert_eq!(packed_out, GLU_INVALID_ENUM as GLint);
    assert_eq!(out, [64, 65, 66, 67, 0xAA, 0xAA, 0xAA, 0xAA]);
    // GLU errors are not GL errors.
    expect_error(GL_NO_ERROR);
    // SAFETY: gluErrorString returns static NUL-terminated strings.
    let text = |code| unsafe { CStr::from_ptr(gluErrorString(code).cast()) };
    assert_eq!(text(GLU_INVALID_ENUM).to_str(), Ok("invalid enumerant"));
    assert_eq!(text(GLU_INVALID_VALUE).to_str(), Ok("invalid value"));
}

// GLU 1.3 §3.2: gluBuild2DMipmaps errors as return values.
#[test]
fn glu_build_2d_mipmaps_errors() {
    let _s = Session::new(4, 4);
    new_texture();
    let image = [0u8; 8 * 4 * 4];
    let p = image.as_ptr().cast();
    // SAFETY: an 8x4 RGBA byte image where one is read at all.
    let (w0, fmt, ty, target, null) = unsafe {
        (
            gluBuild2DMipmaps(T2D, 3, 0, 4, GL_RGBA, GL_UNSIGNED_BYTE, p),
            gluBuild2DMipmaps(T2D, 3, 8, 4, 0x1234, GL_UNSIGNED_BYTE, p),
            gluBuild2DMipmaps(T2D, 3, 8, 4, GL_RGBA, 0x1234, p),
            gluBuild2DMipmaps(GL_TEXTURE_1D, 3, 8, 4, GL_RGBA, GL_UNSIGNED_BYTE, p),
            gluBuild2DMipmaps(T2D, 3, 8, 4, GL_RGBA, GL_UNSIGNED_BYTE, std::ptr::null()),
        )
    };
    assert_eq!(w0, GLU_INVALID_VALUE as GLint);
    assert_eq!(fmt, GLU_INVALID_ENUM as GLint);
    assert_eq!(ty, GLU_INVALID_ENUM as GLint);
    assert_eq!(target, GLU_INVALID_ENUM as GLint);
    assert_eq!(null, GLU_INVALID_VALUE as GLint);
    expect_error(GL_NO_ERROR);
    // A bad internal format is left to glTexImage2D, as libGLU does: GLU
    // returns 0 and GL records GL_INVALID_VALUE.
    // SAFETY: an 8x4 RGBA byte image.
    let r = unsafe { gluBuild2DMipmaps(T2D, 99, 8, 4, GL_RGBA, GL_UNSIGNED_BYTE, p) };
    assert_eq!(r, 0);
    expect_error(GL_INVALID_VALUE);
    assert_eq!(level_i(0, GL_TEXTURE_WIDTH), 0);
}

// GL 3.0 §3.8.8: glGenerateMipmap on a 5x3 base level: 2x1 then 1x1, each
// side halved with floor, every parent texel weighted by its overlap. With
// texel (x, y) = 30x + 3y: level 1 = (27, 99), level 2 = 63.
#[test]
fn generate_mipmap_on_a_non_power_of_two_texture() {
    let s = Session::new(8, 8);
    new_texture();
    let texels: Vec<[u8; 4]> = (0..3)
        .flat_map(|y| (0..5).map(move |x| grey(30 * x + 3 * y)))
        .collect();
    tex_image(0, GL_RGBA, 5, 3, &texels);
    glGenerateMipmap(T2D);
    expect_error(GL_NO_ERROR);
    assert_eq!(
        (level_i(1, GL_TEXTURE_WIDTH), level_i(1, GL_TEXTURE_HEIGHT)),
        (2, 1)
    );
    assert_eq!(
        (level_i(2, GL_TEXTURE_WIDTH), level_i(2, GL_TEXTURE_HEIGHT)),
        (1, 1)
    );
    assert_eq!(level_i(2, GL_TEXTURE_INTERNAL_FORMAT) as GLenum, GL_RGBA);
    assert_eq!(level_i(3, GL_TEXTURE_WIDTH), 0);
    assert_eq!(read_level(&s, 1, 2, 1), vec![grey(27), grey(99)]);
    assert_eq!(read_level(&s, 2, 1, 1), vec![grey(63)]);
    // The EXT alias; errors: bad target, no base level.
    glGenerateMipmapEXT(T2D);
    expect_error(GL_NO_ERROR);
    glGenerateMipmap(GL_PROXY_TEXTURE_2D);
    expect_error(GL_INVALID_ENUM);
    new_texture();
    glGenerateMipmap(T2D);
    expect_error(GL_INVALID_OPERATION);
}

// GL 1.4 §3.8.8 (SGIS_generate_mipmap): with GL_GENERATE_MIPMAP on, a
// glTexSubImage2D of the base level regenerates the levels above it.
#[test]
fn generate_mipmap_parameter_updates_after_tex_sub_image() {
    let s = Session::new(8, 8);
    new_texture();
    glTexParameteri(T2D, GL_GENERATE_MIPMAP, GL_TRUE as GLint);
    tex_image(0, GL_RGB8, 4, 4, &[grey(0); 16]);
    assert_eq!(level_i(2, GL_TEXTURE_WIDTH), 1);
    assert_eq!(level_i(2, GL_TEXTURE_INTERNAL_FORMAT) as GLenum, GL_RGB8);
    let patch = [grey(200); 4];
    // SAFETY: 2x2 RGBA bytes.
    unsafe {
        glTexSubImage2D(
            T2D,
            0,
            0,
            0,
            2,
            2,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            patch.as_ptr().cast(),
        )
    };
    expect_error(GL_NO_ERROR);
    let level1 = read_level(&s, 1, 2, 2);
    assert_eq!(level1, vec![grey(200), grey(0), grey(0), grey(0)]);
    assert_eq!(read_level(&s, 2, 1, 1), vec![grey(50)]);
    // Off: a change to the base level leaves the other levels alone
    // (base and max level are back to 0 for the upload).
    glTexParameteri(T2D, GL_GENERATE_MIPMAP, GL_FALSE as GLint);
    glTexParameteri(T2D, GL_TEXTURE_BASE_LEVEL, 0);
    // SAFETY: 2x2 RGBA bytes.
    unsafe {
        glTexSubImage2D(
            T2D,
            0,
            2,
            2,
            2,
            2,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            patch.as_ptr().cast(),
        )
    };
    assert_eq!(read_level(&s, 2, 1, 1), vec![grey(50)]);
    expect_error(GL_NO_ERROR);
}

// parvo's GL_GENERATE_MIPMAP_LINEAR_LIGHT_PARVO: glGenerateMipmap of a
// black/white pair averages to 128 as stored, to 188 in linear light (the
// sRGB encoding of 0.5); alpha is averaged as stored either way.
#[test]
fn linear_light_generation_parameter() {
    let s = Session::new(4, 4);
    new_texture();
    assert_eq!(get_i(GL_GENERATE_MIPMAP_LINEAR_LIGHT_PARVO), 0);
    let pair = [[0, 0, 0, 0], [255, 255, 255, 255]];
    tex_image(0, GL_RGBA, 2, 1, &pair);
    glGenerateMipmap(T2D);
    assert_eq!(read_level(&s, 1, 1, 1), vec![[128, 128, 128, 128]]);
    glTexParameteri(T2D, GL_GENERATE_MIPMAP_LINEAR_LIGHT_PARVO, GL_TRUE as GLint);
    assert_eq!(get_i(GL_GENERATE_MIPMAP_LINEAR_LIGHT_PARVO), 1);
    // read_level left the texture at level 1 only; generate from level 0.
    glTexParameteri(T2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(T2D, GL_TEXTURE_MAX_LEVEL, 1000);
    glGenerateMipmap(T2D);
    assert_eq!(read_level(&s, 1, 1, 1), vec![[188, 188, 188, 128]]);
    expect_error(GL_NO_ERROR);
}
