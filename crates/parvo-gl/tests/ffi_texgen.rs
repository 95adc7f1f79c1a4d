//! glTexGen, GL_COMBINE and the eight texture units through the C ABI:
//! every entry point's set/get round trip, the eye-plane transform, the
//! capabilities and their glGet, the identity strings, and draws on the
//! last unit by immediate mode and by vertex arrays.

mod ffi_common;
use ffi_common::*;
use glam::{DMat4, DVec3, DVec4};
use std::ffi::CStr;

fn get_gen_i(coord: GLenum, pname: GLenum) -> [GLint; 4] {
    let mut v = [-7; 4];
    // SAFETY: room for four values.
    unsafe { glGetTexGeniv(coord, pname, v.as_mut_ptr()) };
    v
}

fn get_gen_f(coord: GLenum, pname: GLenum) -> [GLfloat; 4] {
    let mut v = [-7.0; 4];
    // SAFETY: room for four values.
    unsafe { glGetTexGenfv(coord, pname, v.as_mut_ptr()) };
    v
}

fn get_gen_d(coord: GLenum, pname: GLenum) -> [GLdouble; 4] {
    let mut v = [-7.0; 4];
    // SAFETY: room for four values.
    unsafe { glGetTexGendv(coord, pname, v.as_mut_ptr()) };
    v
}

fn get_int(pname: GLenum) -> GLint {
    let mut v = [0; 16];
    // SAFETY: room for 16 values, the most any state has.
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    v[0]
}

fn get_bool(pname: GLenum) -> GLboolean {
    let mut v = [7; 16];
    // SAFETY: room for 16 values.
    unsafe { glGetBooleanv(pname, v.as_mut_ptr()) };
    v[0]
}

fn env_i(pname: GLenum) -> GLint {
    let mut v = [0; 4];
    // SAFETY: room for four values.
    unsafe { glGetTexEnviv(GL_TEXTURE_ENV, pname, v.as_mut_ptr()) };
    v[0]
}

fn env_f(pname: GLenum) -> GLfloat {
    let mut v = [0.0; 4];
    // SAFETY: room for four values.
    unsafe { glGetTexEnvfv(GL_TEXTURE_ENV, pname, v.as_mut_ptr()) };
    v[0]
}

/// GL 1.5 §2.11.4 and §6.1.3: the initial state through glGetTexGen, as
/// integers, floats and doubles.
#[test]
fn initial_state_through_get_tex_gen() {
    let _s = Session::new(4, 4);
    for coord in [GL_S, GL_T, GL_R, GL_Q] {
        assert_eq!(
            get_gen_i(coord, GL_TEXTURE_GEN_MODE)[0],
            GL_EYE_LINEAR as GLint
        );
        assert_eq!(
            get_gen_f(coord, GL_TEXTURE_GEN_MODE)[0],
            GL_EYE_LINEAR as f32
        );
        assert_eq!(
            get_gen_d(coord, GL_TEXTURE_GEN_MODE)[0],
            GL_EYE_LINEAR as f64
        );
        let want = match coord {
            GL_S => [1.0, 0.0, 0.0, 0.0],
            GL_T => [0.0, 1.0, 0.0, 0.0],
            _ => [0.0; 4],
        };
        for pname in [GL_OBJECT_PLANE, GL_EYE_PLANE] {
            assert_eq!(get_gen_f(coord, pname), want.map(|x| x as f32));
            assert_eq!(get_gen_d(coord, pname), want);
            assert_eq!(get_gen_i(coord, pname), want.map(|x| x as GLint));
        }
    }
    for cap in [
        GL_TEXTURE_GEN_S,
        GL_TEXTURE_GEN_T,
        GL_TEXTURE_GEN_R,
        GL_TEXTURE_GEN_Q,
        GL_NORMALIZE,
        GL_RESCALE_NORMAL,
    ] {
        assert_eq!(glIsEnabled(cap), GL_FALSE);
        assert_eq!(get_bool(cap), GL_FALSE);
    }
    expect_error(GL_NO_ERROR);
}

/// GL 1.5 §2.11.4: each of glTexGen{i,f,d} and glTexGen{i,f,d}v sets the
/// mode; the vector forms set planes (integers taken as they are, not
/// normalized), and the queries convert them (§6.1.2: round to nearest).
#[test]
fn every_entry_point_round_trips() {
    let _s = Session::new(4, 4);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR as GLint);
    glTexGenf(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP as GLfloat);
    glTexGend(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP as GLdouble);
    let m = GL_OBJECT_LINEAR as GLint;
    // SAFETY: one value each.
    unsafe {
        glTexGeniv(GL_Q, GL_TEXTURE_GEN_MODE, &m);
        glTexGenfv(GL_R, GL_TEXTURE_GEN_MODE, &(GL_NORMAL_MAP as GLfloat));
        glTexGendv(GL_T, GL_TEXTURE_GEN_MODE, &(GL_EYE_LINEAR as GLdouble));
    }
    expect_error(GL_NO_ERROR);
    assert_eq!(
        get_gen_i(GL_S, GL_TEXTURE_GEN_MODE)[0],
        GL_OBJECT_LINEAR as GLint
    );
    assert_eq!(
        get_gen_i(GL_T, GL_TEXTURE_GEN_MODE)[0],
        GL_EYE_LINEAR as GLint
    );
    assert_eq!(
        get_gen_i(GL_R, GL_TEXTURE_GEN_MODE)[0],
        GL_NORMAL_MAP as GLint
    );
    assert_eq!(
        get_gen_i(GL_Q, GL_TEXTURE_GEN_MODE)[0],
        GL_OBJECT_LINEAR as GLint
    );

    let pi = [3, -4, 5, 2_000_000];
    let pf = [0.25f32, -1.5, 2.75, -0.5];
    let pd = [1.0e-3f64, 7.5, -2.5, 1.25];
    // SAFETY: four values each.
    unsafe {
        glTexGeniv(GL_S, GL_OBJECT_PLANE, pi.as_ptr());
        glTexGenfv(GL_T, GL_OBJECT_PLANE, pf.as_ptr());
        glTexGendv(GL_R, GL_OBJECT_PLANE, pd.as_ptr());
    }
    expect_error(GL_NO_ERROR);
    assert_eq!(get_gen_i(GL_S, GL_OBJECT_PLANE), pi);
    assert_eq!(get_gen_f(GL_S, GL_OBJECT_PLANE), pi.map(|x| x as f32));
    assert_eq!(get_gen_f(GL_T, GL_OBJECT_PLANE), pf);
    // Rounded to nearest (−1.5 and 2.75, −0.5: ties away from zero).
    assert_eq!(get_gen_i(GL_T, GL_OBJECT_PLANE), [0, -2, 3, -1]);
    assert_eq!(
        get_gen_d(GL_R, GL_OBJECT_PLANE),
        pd.map(|x| x as f32 as f64)
    );
    // Under the identity modelview the eye plane is stored as given.
    // SAFETY: four values each.
    unsafe {
        glTexGenfv(GL_Q, GL_EYE_PLANE, pf.as_ptr());
        glTexGeniv(GL_R, GL_EYE_PLANE, pi.as_ptr());
        glTexGendv(GL_S, GL_EYE_PLANE, pd.as_ptr());
    }
    assert_eq!(get_gen_f(GL_Q, GL_EYE_PLANE), pf);
    assert_eq!(get_gen_i(GL_R, GL_EYE_PLANE), pi);
    assert_eq!(get_gen_f(GL_S, GL_EYE_PLANE), pd.map(|x| x as f32));
    // The object planes were not touched by the eye planes.
    assert_eq!(get_gen_f(GL_T, GL_OBJECT_PLANE), pf);
    // NULL vectors are ignored.
    // SAFETY: NULL is allowed.
    unsafe {
        glTexGenfv(GL_S, GL_OBJECT_PLANE, std::ptr::null());
        glTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, std::ptr::null());
        glTexGendv(GL_S, GL_EYE_PLANE, std::ptr::null());
        glGetTexGenfv(GL_S, GL_OBJECT_PLANE, std::ptr::null_mut());
    }
    expect_error(GL_NO_ERROR);
    assert_eq!(get_gen_i(GL_S, GL_OBJECT_PLANE), pi);
}

/// Equation 2.18: the eye plane given under a translation and rotation is
/// stored as p M⁻¹, glGetTexGen reports it so, and a later change of the
/// modelview leaves it.
#[test]
fn eye_plane_transform_through_the_c_abi() {
    let _s = Session::new(4, 4);
    glMatrixMode(GL_MODELVIEW);
    glTranslated(2.0, 0.5, -3.0);
    glRotated(40.0, 1.0, 1.0, 0.0);
    let m = DMat4::from_translation(DVec3::new(2.0, 0.5, -3.0))
        * DMat4::from_axis_angle(DVec3::new(1.0, 1.0, 0.0).normalize(), 40f64.to_radians());
    let p = [0.5f64, -1.0, 0.25, 2.0];
    // SAFETY: four values.
    unsafe { glTexGendv(GL_T, GL_EYE_PLANE, p.as_ptr()) };
    glLoadIdentity();
    glScalef(3.0, 3.0, 3.0);
    let inv = m.inverse();
    let pv = DVec4::from(p);
    let want = [inv.x_axis, inv.y_axis, inv.z_axis, inv.w_axis].map(|c| c.dot(pv));
    let got = get_gen_d(GL_T, GL_EYE_PLANE);
    for k in 0..4 {
        assert!((got[k] - want[k]).abs() < 1e-5, "{got:?} {want:?}");
    }
    let gf = get_gen_f(GL_T, GL_EYE_PLANE);
    assert_eq!(gf.map(f64::from), got);
    expect_error(GL_NO_ERROR);
}

/// GL 1.5 §2.11.4 and §6.1.3: GL_TEXTURE_GEN_S..Q are per-unit
/// capabilities reported by glIsEnabled and glGet as booleans, as are
/// GL_NORMALIZE and GL_RESCALE_NORMAL (§2.11.3).
#[test]
fn capabilities_and_their_queries() {
    let _s = Session::new(4, 4);
    glActiveTexture(GL_TEXTURE5);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_Q);
    glEnable(GL_NORMALIZE);
    glEnable(GL_RESCALE_NORMAL);
    expect_error(GL_NO_ERROR);
    for (cap, on) in [
        (GL_TEXTURE_GEN_S, GL_FALSE),
        (GL_TEXTURE_GEN_T, GL_TRUE),
        (GL_TEXTURE_GEN_R, GL_FALSE),
        (GL_TEXTURE_GEN_Q, GL_TRUE),
        (GL_NORMALIZE, GL_TRUE),
        (GL_RESCALE_NORMAL, GL_TRUE),
    ] {
        assert_eq!(glIsEnabled(cap), on, "0x{cap:04X}");
        assert_eq!(get_bool(cap), on, "0x{cap:04X}");
        assert_eq!(get_int(cap), on as GLint, "0x{cap:04X}");
    }
    // Another unit has its own texgen enables; the normal caps are global.
    glActiveTexture(GL_TEXTURE2);
    assert_eq!(glIsEnabled(GL_TEXTURE_GEN_T), GL_FALSE);
    assert_eq!(get_bool(GL_TEXTURE_GEN_Q), GL_FALSE);
    assert_eq!(glIsEnabled(GL_NORMALIZE), GL_TRUE);
    glActiveTexture(GL_TEXTURE5);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_RESCALE_NORMAL);
    assert_eq!(glIsEnabled(GL_TEXTURE_GEN_T), GL_FALSE);
    assert_eq!(glIsEnabled(GL_RESCALE_NORMAL), GL_FALSE);
    assert_eq!(glIsEnabled(GL_TEXTURE_GEN_Q), GL_TRUE);
    expect_error(GL_NO_ERROR);
}

/// ARB_texture_env_combine, _crossbar, _dot3 (GL 1.5 §3.13.2, table
/// 6.19): the initial values and every parameter through glTexEnv{i,f,iv,fv}
/// and glGetTexEnv{iv,fv}.
#[test]
fn combine_state_round_trips() {
    let _s = Session::new(4, 4);
    let initial = [
        (GL_COMBINE_RGB, GL_MODULATE),
        (GL_COMBINE_ALPHA, GL_MODULATE),
        (GL_SOURCE0_RGB, GL_TEXTURE),
        (GL_SOURCE1_RGB, GL_PREVIOUS),
        (GL_SOURCE2_RGB, GL_CONSTANT),
        (GL_SOURCE0_ALPHA, GL_TEXTURE),
        (GL_SOURCE1_ALPHA, GL_PREVIOUS),
        (GL_SOURCE2_ALPHA, GL_CONSTANT),
        (GL_OPERAND0_RGB, GL_SRC_COLOR),
        (GL_OPERAND1_RGB, GL_SRC_COLOR),
        (GL_OPERAND2_RGB, GL_SRC_ALPHA),
        (GL_OPERAND0_ALPHA, GL_SRC_ALPHA),
        (GL_OPERAND1_ALPHA, GL_SRC_ALPHA),
        (GL_OPERAND2_ALPHA, GL_SRC_ALPHA),
    ];
    for (pname, v) in initial {
        assert_eq!(env_i(pname), v as GLint, "0x{pname:04X}");
        assert_eq!(env_f(pname), v as GLfloat, "0x{pname:04X}");
    }
    assert_eq!(env_f(GL_RGB_SCALE), 1.0);
    assert_eq!(env_i(GL_ALPHA_SCALE), 1);

    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE as GLint);
    assert_eq!(env_i(GL_TEXTURE_ENV_MODE), GL_COMBINE as GLint);
    for f in [
        GL_REPLACE,
        GL_MODULATE,
        GL_ADD,
        GL_ADD_SIGNED,
        GL_INTERPOLATE,
        GL_SUBTRACT,
        GL_DOT3_RGB,
        GL_DOT3_RGBA,
    ] {
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, f as GLint);
        assert_eq!(env_i(GL_COMBINE_RGB), f as GLint);
        if !matches!(f, GL_DOT3_RGB | GL_DOT3_RGBA) {
            glTexEnvf(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, f as GLfloat);
            assert_eq!(env_i(GL_COMBINE_ALPHA), f as GLint);
        }
    }
    let sources = [
        GL_TEXTURE,
        GL_CONSTANT,
        GL_PRIMARY_COLOR,
        GL_PREVIOUS,
        GL_TEXTURE0,
        GL_TEXTURE3,
        GL_TEXTURE7,
    ];
    for (k, &src) in sources.iter().enumerate() {
        let n = (k % 3) as GLenum;
        let v = src as GLint;
        // SAFETY: one value each.
        unsafe {
            glTexEnviv(GL_TEXTURE_ENV, GL_SOURCE0_RGB + n, &v);
            glTexEnvfv(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA + n, &(src as GLfloat));
        }
        assert_eq!(env_i(GL_SOURCE0_RGB + n), v);
        assert_eq!(env_i(GL_SOURCE0_ALPHA + n), v);
    }
    for (k, op) in [
        GL_SRC_COLOR,
        GL_ONE_MINUS_SRC_COLOR,
        GL_SRC_ALPHA,
        GL_ONE_MINUS_SRC_ALPHA,
    ]
    .into_iter()
    .enumerate()
    {
        let n = (k % 3) as GLenum;
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB + n, op as GLint);
        assert_eq!(env_i(GL_OPERAND0_RGB + n), op as GLint);
    }
    for (n, op) in [GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA]
        .into_iter()
        .enumerate()
    {
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA + n as GLenum, op as GLint);
    }
    assert_eq!(env_i(GL_OPERAND0_ALPHA), GL_ONE_MINUS_SRC_ALPHA as GLint);
    assert_eq!(env_i(GL_OPERAND1_ALPHA), GL_SRC_ALPHA as GLint);
    assert_eq!(env_i(GL_OPERAND2_ALPHA), GL_ONE_MINUS_SRC_ALPHA as GLint);
    for (pname, v) in [
        (GL_RGB_SCALE, 2.0),
        (GL_ALPHA_SCALE, 4.0),
        (GL_RGB_SCALE, 1.0),
    ] {
        glTexEnvf(GL_TEXTURE_ENV, pname, v);
        assert_eq!(env_f(pname), v);
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_RGB_SCALE, 4);
    assert_eq!(env_i(GL_RGB_SCALE), 4);
    expect_error(GL_NO_ERROR);
    // Each unit has its own combine state.
    glActiveTexture(GL_TEXTURE6);
    assert_eq!(env_i(GL_COMBINE_RGB), GL_MODULATE as GLint);
    assert_eq!(env_i(GL_RGB_SCALE), 1);
    glActiveTexture(GL_TEXTURE0);
    assert_eq!(env_i(GL_COMBINE_RGB), GL_DOT3_RGBA as GLint);
}

/// GL 1.5 §2.7 and §2.11.2 with GL_MAX_TEXTURE_UNITS = 8: every unit has
/// its own binding, texture matrix stack, current coordinates, texgen and
/// client array, and the queries report the active (or client-active)
/// unit's.
#[test]
fn eight_units_through_the_queries() {
    let _s = Session::new(4, 4);
    assert_eq!(get_int(GL_MAX_TEXTURE_UNITS), 8);
    let coords: Vec<f32> = (0..8 * 2).map(|k| k as f32).collect();
    glMatrixMode(GL_TEXTURE);
    for u in 0..8u32 {
        glActiveTexture(GL_TEXTURE0 + u);
        glClientActiveTexture(GL_TEXTURE0 + u);
        glBindTexture(GL_TEXTURE_2D, 20 + u);
        for _ in 0..u {
            glPushMatrix();
        }
        glTranslatef(u as f32, 0.0, 0.0);
        glMultiTexCoord4f(GL_TEXTURE0 + u, u as f32, 0.5, 0.25, 2.0);
        glTexGeni(
            GL_S,
            GL_TEXTURE_GEN_MODE,
            GL_OBJECT_LINEAR as GLint + (u % 2) as GLint,
        );
        glTexCoordPointer(2, GL_FLOAT, 8 * u as GLsizei, coords.as_ptr().cast());
    }
    expect_error(GL_NO_ERROR);
    for u in 0..8u32 {
        glActiveTexture(GL_TEXTURE0 + u);
        glClientActiveTexture(GL_TEXTURE0 + u);
        assert_eq!(get_int(GL_ACTIVE_TEXTURE), (GL_TEXTURE0 + u) as GLint);
        assert_eq!(
            get_int(GL_CLIENT_ACTIVE_TEXTURE),
            (GL_TEXTURE0 + u) as GLint
        );
        assert_eq!(get_int(GL_TEXTURE_BINDING_2D), 20 + u as GLint);
        assert_eq!(get_int(GL_TEXTURE_STACK_DEPTH), u as GLint + 1);
        let mut m = [0.0f32; 16];
        // SAFETY: room for a matrix.
        unsafe { glGetFloatv(GL_TEXTURE_MATRIX, m.as_mut_ptr()) };
        assert_eq!(m[12], u as f32);
        let mut tc = [0.0f32; 4];
        // SAFETY: room for four values.
        unsafe { glGetFloatv(GL_CURRENT_TEXTURE_COORDS, tc.as_mut_ptr()) };
        assert_eq!(tc, [u as f32, 0.5, 0.25, 2.0]);
        assert_eq!(
            get_gen_i(GL_S, GL_TEXTURE_GEN_MODE)[0],
            (GL_OBJECT_LINEAR + u % 2) as GLint
        );
        assert_eq!(get_int(GL_TEXTURE_COORD_ARRAY_STRIDE), 8 * u as GLint);
    }
    expect_error(GL_NO_ERROR);
}

/// A 2 x 2 texture of four colours on the active unit, GL_NEAREST and
/// GL_REPLACE.
fn four_colour_texture() {
    let texels: [u8; 16] = [
        255, 0, 0, 255, 0, 255, 0, 255, //
        0, 0, 255, 255, 255, 255, 0, 255,
    ];
    glBindTexture(GL_TEXTURE_2D, 9);
    // SAFETY: 2 x 2 RGBA bytes.
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as GLint,
            2,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            texels.as_ptr().cast(),
        )
    };
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as GLint);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as GLint);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as GLint);
    glEnable(GL_TEXTURE_2D);
}

/// GL 1.5 §2.7, §2.8 and §3.8.14: unit 7 alone textures a draw, with its
/// own current coordinate (glMultiTexCoord), its own texture matrix and
/// its own coordinate array (glClientActiveTexture(GL_TEXTURE7)).
#[test]
fn the_last_unit_draws() {
    let s = Session::new(8, 8);
    pixel_projection(8, 8);
    glActiveTexture(GL_TEXTURE7);
    four_colour_texture();
    // Unit 0's coordinate would pick red; unit 7's picks green.
    glMultiTexCoord2f(GL_TEXTURE0, 0.25, 0.25);
    glMultiTexCoord2f(GL_TEXTURE7, 0.75, 0.25);
    rect(0.0, 0.0, 8.0, 8.0);
    glFinish();
    assert_eq!(s.pixel(4, 4), [0, 255, 0, 255]);
    // Unit 7's texture matrix moves t by ½: yellow.
    glMatrixMode(GL_TEXTURE);
    glTranslatef(0.0, 0.5, 0.0);
    glMatrixMode(GL_MODELVIEW);
    rect(0.0, 0.0, 8.0, 8.0);
    glFinish();
    assert_eq!(s.pixel(4, 4), [255, 255, 0, 255]);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    // Unit 7's coordinate array: the quad's left half blue.
    let pos: [f32; 8] = [0.0, 0.0, 8.0, 0.0, 8.0, 8.0, 0.0, 8.0];
    let tc: [f32; 8] = [0.25, 0.75, 0.25, 0.75, 0.25, 0.75, 0.25, 0.75];
    glVertexPointer(2, GL_FLOAT, 0, pos.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    glClientActiveTexture(GL_TEXTURE7);
    glTexCoordPointer(2, GL_FLOAT, 0, tc.as_ptr().cast());
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    // SAFETY: four vertices in both arrays.
    unsafe { glDrawArrays(GL_QUADS, 0, 4) };
    glFinish();
    assert_eq!(s.pixel(4, 4), [0, 0, 255, 255]);
    expect_error(GL_NO_ERROR);
}

/// GL 1.5 §2.11.4 through the C ABI: GL_EYE_LINEAR generation on unit 3
/// draws the texel the eye plane picks.
#[test]
fn eye_linear_generation_draws() {
    let s = Session::new(8, 8);
    pixel_projection(8, 8);
    glActiveTexture(GL_TEXTURE3);
    four_colour_texture();
    // s = x / 8 and t = 0.75 from planes given under a translation by
    // (−8, 0, 0): p M⁻¹ with p = (1/8, 0, 0, 1) gives (1/8, 0, 0, 2).
    glTranslatef(-8.0, 0.0, 0.0);
    let ps = [0.125f32, 0.0, 0.0, 1.0];
    let pt = [0.0f32, 0.0, 0.0, 0.75];
    // SAFETY: four values each.
    unsafe {
        glTexGenfv(GL_S, GL_EYE_PLANE, ps.as_ptr());
        glTexGenfv(GL_T, GL_EYE_PLANE, pt.as_ptr());
    }
    glLoadIdentity();
    assert_eq!(get_gen_f(GL_S, GL_EYE_PLANE), [0.125, 0.0, 0.0, 2.0]);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR as GLint);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR as GLint);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    // Under the identity, s = x/8 + 2 at window x; with GL_CLAMP_TO_EDGE
    // that would be the right column everywhere, so the texture matrix
    // takes the 2 off (the generated coordinates go through it, §2.11.4).
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE as GLint);
    glMatrixMode(GL_TEXTURE);
    glTranslatef(-2.0, 0.0, 0.0);
    glMatrixMode(GL_MODELVIEW);
    rect(0.0, 0.0, 8.0, 8.0);
    glFinish();
    // Left half: s < ½, t = ¾: blue; right half: yellow.
    assert_eq!(s.pixel(1, 4), [0, 0, 255, 255]);
    assert_eq!(s.pixel(6, 4), [255, 255, 0, 255]);
    expect_error(GL_NO_ERROR);
}

/// GL_VERSION says what parvo offers whole (1.5), and GL_EXTENSIONS
/// announces the combine, crossbar, dot3 and texgen extensions.
#[test]
fn identity_strings() {
    let _s = Session::new(4, 4);
    // SAFETY: glGetString returns a static NUL-terminated string.
    let version = unsafe { CStr::from_ptr(glGetString(GL_VERSION).cast()) };
    assert!(version.to_str().unwrap().starts_with("1.5 "), "{version:?}");
    // SAFETY: as above.
    let ext = unsafe { CStr::from_ptr(glGetString(GL_EXTENSIONS).cast()) };
    let ext: Vec<&str> = ext.to_str().unwrap().split(' ').collect();
    for name in [
        "GL_ARB_multitexture",
        "GL_ARB_texture_env_combine",
        "GL_ARB_texture_env_crossbar",
        "GL_ARB_texture_env_dot3",
        "GL_EXT_texture_env_combine",
        "GL_EXT_rescale_normal",
        "GL_NV_texgen_reflection",
        "GL_EXT_texture3D",
    ] {
        assert!(ext.contains(&name), "{name} missing from {ext:?}");
    }
    // Not offered: EXT_texture_env_dot3 (whose enums differ from the ARB
    // extension's).
    assert!(!ext.contains(&"GL_EXT_texture_env_dot3"));
    let mut seen = std::collections::HashSet::new();
    assert!(ext.iter().all(|e| seen.insert(*e)), "duplicates in {ext:?}");
}
