//! Lighting through the C ABI (GL 1.5 §2.14, §6.1.3): every entry point's
//! set/get round trip in its float and integer forms, positions and spot
//! directions in eye space, the errors of §2.14.2 as GL codes, NULL
//! vectors, glIsEnabled and glGet of the lighting state, and a lit draw.

mod ffi_common;
use ffi_common::*;

fn light_f(light: GLenum, pname: GLenum) -> [GLfloat; 4] {
    let mut v = [-7.0; 4];
    // SAFETY: room for four values.
    unsafe { glGetLightfv(light, pname, v.as_mut_ptr()) };
    v
}

fn light_i(light: GLenum, pname: GLenum) -> [GLint; 4] {
    let mut v = [-7; 4];
    // SAFETY: room for four values.
    unsafe { glGetLightiv(light, pname, v.as_mut_ptr()) };
    v
}

fn material_f(face: GLenum, pname: GLenum) -> [GLfloat; 4] {
    let mut v = [-7.0; 4];
    // SAFETY: room for four values.
    unsafe { glGetMaterialfv(face, pname, v.as_mut_ptr()) };
    v
}

fn material_i(face: GLenum, pname: GLenum) -> [GLint; 4] {
    let mut v = [-7; 4];
    // SAFETY: room for four values.
    unsafe { glGetMaterialiv(face, pname, v.as_mut_ptr()) };
    v
}

fn get_f(pname: GLenum) -> [GLfloat; 16] {
    let mut v = [-7.0; 16];
    // SAFETY: room for 16 values.
    unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
    v
}

fn get_i(pname: GLenum) -> GLint {
    let mut v = [-7; 16];
    // SAFETY: room for 16 values.
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    v[0]
}

fn close(a: &[f32], b: &[f32]) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-5)
}

/// GL 1.5 table 2.10 / 6.10 through glGetLight and glGetMaterial: light 0
/// white, the others black; the initial material.
#[test]
fn initial_values_through_the_queries() {
    let _s = Session::new(4, 4);
    assert_eq!(light_f(GL_LIGHT0, GL_DIFFUSE), [1.0; 4]);
    assert_eq!(light_f(GL_LIGHT0, GL_SPECULAR), [1.0; 4]);
    assert_eq!(light_f(GL_LIGHT5, GL_DIFFUSE), [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(light_f(GL_LIGHT7, GL_AMBIENT), [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(light_f(GL_LIGHT3, GL_POSITION), [0.0, 0.0, 1.0, 0.0]);
    assert_eq!(light_f(GL_LIGHT3, GL_SPOT_DIRECTION)[..3], [0.0, 0.0, -1.0]);
    assert_eq!(light_f(GL_LIGHT1, GL_SPOT_CUTOFF)[0], 180.0);
    assert_eq!(light_f(GL_LIGHT1, GL_CONSTANT_ATTENUATION)[0], 1.0);
    assert_eq!(light_i(GL_LIGHT0, GL_DIFFUSE), [i32::MAX; 4]);
    assert_eq!(light_i(GL_LIGHT1, GL_SPOT_CUTOFF)[0], 180);
    assert_eq!(material_f(GL_FRONT, GL_AMBIENT), [0.2, 0.2, 0.2, 1.0]);
    assert_eq!(material_f(GL_BACK, GL_DIFFUSE), [0.8, 0.8, 0.8, 1.0]);
    assert_eq!(material_f(GL_BACK, GL_EMISSION), [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(material_f(GL_FRONT, GL_SHININESS)[0], 0.0);
    assert_eq!(material_f(GL_FRONT, GL_COLOR_INDEXES)[..3], [0.0, 1.0, 1.0]);
    assert_eq!(get_i(GL_MAX_LIGHTS), 8);
    assert_eq!(get_f(GL_LIGHT_MODEL_AMBIENT)[..4], [0.2, 0.2, 0.2, 1.0]);
    assert_eq!(get_i(GL_LIGHT_MODEL_LOCAL_VIEWER), 0);
    assert_eq!(get_i(GL_LIGHT_MODEL_TWO_SIDE), 0);
    assert_eq!(
        get_i(GL_LIGHT_MODEL_COLOR_CONTROL),
        GL_SINGLE_COLOR as GLint
    );
    assert_eq!(get_i(GL_COLOR_MATERIAL_FACE), GL_FRONT_AND_BACK as GLint);
    assert_eq!(
        get_i(GL_COLOR_MATERIAL_PARAMETER),
        GL_AMBIENT_AND_DIFFUSE as GLint
    );
    assert_eq!(get_i(GL_SHADE_MODEL), GL_SMOOTH as GLint);
    expect_error(GL_NO_ERROR);
}

/// Every glLight parameter set by the float and integer forms and read
/// back by both; colours from integers normalized (table 2.6).
#[test]
fn light_round_trips() {
    let _s = Session::new(4, 4);
    let c = [0.25f32, 0.5, 0.75, 1.0];
    // SAFETY: four values each.
    unsafe {
        glLightfv(GL_LIGHT2, GL_AMBIENT, c.as_ptr());
        glLightiv(
            GL_LIGHT2,
            GL_DIFFUSE,
            [i32::MAX, 0, i32::MIN, i32::MAX].as_ptr(),
        );
        glLightfv(GL_LIGHT2, GL_SPECULAR, c.as_ptr());
        glLightiv(GL_LIGHT2, GL_SPOT_DIRECTION, [1, 2, 3].as_ptr());
        glLightiv(GL_LIGHT2, GL_POSITION, [4, 5, 6, 1].as_ptr());
    }
    glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 12.5);
    glLighti(GL_LIGHT2, GL_SPOT_CUTOFF, 45);
    glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, 0.5);
    glLighti(GL_LIGHT2, GL_LINEAR_ATTENUATION, 2);
    glLightf(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, 0.125);
    expect_error(GL_NO_ERROR);
    assert_eq!(light_f(GL_LIGHT2, GL_AMBIENT), c);
    let d = light_f(GL_LIGHT2, GL_DIFFUSE);
    assert!(close(&d, &[1.0, 0.0, -1.0, 1.0]), "{d:?}");
    assert_eq!(light_f(GL_LIGHT2, GL_SPOT_DIRECTION)[..3], [1.0, 2.0, 3.0]);
    assert_eq!(light_f(GL_LIGHT2, GL_POSITION), [4.0, 5.0, 6.0, 1.0]);
    assert_eq!(light_f(GL_LIGHT2, GL_SPOT_EXPONENT)[0], 12.5);
    assert_eq!(light_i(GL_LIGHT2, GL_SPOT_EXPONENT)[0], 13);
    assert_eq!(light_i(GL_LIGHT2, GL_SPOT_CUTOFF)[0], 45);
    assert_eq!(light_f(GL_LIGHT2, GL_CONSTANT_ATTENUATION)[0], 0.5);
    assert_eq!(light_f(GL_LIGHT2, GL_LINEAR_ATTENUATION)[0], 2.0);
    assert_eq!(light_f(GL_LIGHT2, GL_QUADRATIC_ATTENUATION)[0], 0.125);
    assert_eq!(light_i(GL_LIGHT2, GL_POSITION), [4, 5, 6, 1]);
    let a = light_i(GL_LIGHT2, GL_AMBIENT);
    assert_eq!(a[3], i32::MAX);
    assert_eq!(a[1], (0.5f64 * 2147483647.0) as i32);
    // A query writes only as many values as the parameter has.
    let mut v = [-7.0f32; 4];
    // SAFETY: room for four values.
    unsafe { glGetLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, v.as_mut_ptr()) };
    assert_eq!(v[3], -7.0);
}

/// GL 1.5 §2.14.2: the position times the modelview at glLight, the spot
/// direction times its upper-left 3x3, as glGetLight returns them.
#[test]
fn positions_in_eye_space() {
    let _s = Session::new(4, 4);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(1.0, 2.0, 3.0);
    glRotatef(90.0, 0.0, 1.0, 0.0);
    // SAFETY: four and three values.
    unsafe {
        glLightfv(GL_LIGHT0, GL_POSITION, [1.0f32, 0.0, 0.0, 1.0].as_ptr());
        glLightfv(GL_LIGHT1, GL_POSITION, [1.0f32, 0.0, 0.0, 0.0].as_ptr());
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, [0.0f32, 0.0, -1.0].as_ptr());
    }
    glLoadIdentity();
    // A quarter turn about y takes +x to −z.
    let p = light_f(GL_LIGHT0, GL_POSITION);
    assert!(close(&p, &[1.0, 2.0, 2.0, 1.0]), "{p:?}");
    let p = light_f(GL_LIGHT1, GL_POSITION);
    assert!(close(&p, &[0.0, 0.0, -1.0, 0.0]), "{p:?}");
    let d = light_f(GL_LIGHT0, GL_SPOT_DIRECTION);
    assert!(close(&d[..3], &[-1.0, 0.0, 0.0]), "{d:?}");
}

/// glMaterial, glLightModel and glColorMaterial round trips.
#[test]
fn material_and_model_round_trips() {
    let _s = Session::new(4, 4);
    let c = [0.1f32, 0.2, 0.3, 0.4];
    // SAFETY: four values each.
    unsafe {
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, c.as_ptr());
        glMaterialiv(GL_BACK, GL_EMISSION, [i32::MAX, 0, 0, i32::MAX].as_ptr());
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, c.as_ptr());
        glMaterialfv(GL_FRONT, GL_COLOR_INDEXES, [1.0f32, 2.0, 3.0].as_ptr());
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, c.as_ptr());
    }
    glMateriali(GL_BACK, GL_SHININESS, 77);
    glMaterialf(GL_FRONT, GL_SHININESS, 12.25);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 0.5);
    glLightModeli(
        GL_LIGHT_MODEL_COLOR_CONTROL,
        GL_SEPARATE_SPECULAR_COLOR as GLint,
    );
    glColorMaterial(GL_BACK, GL_SPECULAR);
    expect_error(GL_NO_ERROR);
    assert_eq!(material_f(GL_FRONT, GL_AMBIENT), c);
    assert_eq!(material_f(GL_FRONT, GL_DIFFUSE), c);
    assert_eq!(material_f(GL_BACK, GL_DIFFUSE), [0.8, 0.8, 0.8, 1.0]);
    assert!(close(
        &material_f(GL_BACK, GL_EMISSION),
        &[1.0, 0.0, 0.0, 1.0]
    ));
    assert_eq!(material_f(GL_BACK, GL_SPECULAR), c);
    assert_eq!(material_f(GL_BACK, GL_SHININESS)[0], 77.0);
    assert_eq!(material_i(GL_FRONT, GL_SHININESS)[0], 12);
    assert_eq!(
        material_i(GL_FRONT, GL_AMBIENT)[3],
        (0.4f32 as f64 * 2147483647.0) as i32
    );
    assert_eq!(get_f(GL_LIGHT_MODEL_AMBIENT)[..4], c);
    assert_eq!(get_i(GL_LIGHT_MODEL_LOCAL_VIEWER), 1);
    assert_eq!(get_i(GL_LIGHT_MODEL_TWO_SIDE), 1);
    assert_eq!(
        get_i(GL_LIGHT_MODEL_COLOR_CONTROL),
        GL_SEPARATE_SPECULAR_COLOR as GLint
    );
    assert_eq!(get_i(GL_COLOR_MATERIAL_FACE), GL_BACK as GLint);
    assert_eq!(get_i(GL_COLOR_MATERIAL_PARAMETER), GL_SPECULAR as GLint);
    // glColor with GL_COLOR_MATERIAL on goes into the tracked component.
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(0.5, 0.25, 0.125, 1.0);
    assert_eq!(material_f(GL_BACK, GL_SPECULAR), [0.5, 0.25, 0.125, 1.0]);
    assert_eq!(material_f(GL_FRONT, GL_SPECULAR), c);
    expect_error(GL_NO_ERROR);
}

/// The capabilities: glEnable, glIsEnabled and glGetBooleanv of
/// GL_LIGHTING, GL_LIGHT0..7, GL_COLOR_MATERIAL and
/// GL_PER_PIXEL_LIGHTING_PARVO; GL_LIGHT0 + 8 is no capability.
#[test]
fn capabilities() {
    let _s = Session::new(4, 4);
    let mut caps = vec![GL_LIGHTING, GL_COLOR_MATERIAL, GL_PER_PIXEL_LIGHTING_PARVO];
    caps.extend((0..8).map(|i| GL_LIGHT0 + i));
    for cap in caps {
        assert_eq!(glIsEnabled(cap), GL_FALSE);
        glEnable(cap);
        assert_eq!(glIsEnabled(cap), GL_TRUE);
        assert_eq!(get_i(cap), 1);
        glDisable(cap);
        assert_eq!(glIsEnabled(cap), GL_FALSE);
    }
    expect_error(GL_NO_ERROR);
    glEnable(GL_LIGHT0 + 8);
    expect_error(GL_INVALID_ENUM);
    assert_eq!(glIsEnabled(GL_LIGHT0 + 8), GL_FALSE);
    expect_error(GL_INVALID_ENUM);
    assert_eq!(GL_PER_PIXEL_LIGHTING_PARVO, 0x6A03);
    // GL_LIGHT_MODEL_COLOR_CONTROL is EXT_separate_specular_color's.
    // SAFETY: glGetString returns a static NUL-terminated string.
    let ext = unsafe { std::ffi::CStr::from_ptr(glGetString(GL_EXTENSIONS).cast()) };
    let ext = ext.to_str().unwrap();
    assert!(ext
        .split(' ')
        .any(|e| e == "GL_EXT_separate_specular_color"));
}

/// GL 1.5 §2.14.2 and §2.5 as GL codes, with the state left unchanged.
#[test]
fn errors() {
    let _s = Session::new(4, 4);
    glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1.0);
    expect_error(GL_INVALID_ENUM);
    glLightf(GL_LIGHT0 - 1, GL_SPOT_EXPONENT, 1.0);
    expect_error(GL_INVALID_ENUM);
    glLightf(GL_LIGHT0, GL_POSITION, 1.0);
    expect_error(GL_INVALID_ENUM);
    glLightf(GL_LIGHT0, GL_SHININESS, 1.0);
    expect_error(GL_INVALID_ENUM);
    for (pname, v) in [
        (GL_SPOT_EXPONENT, -1.0),
        (GL_SPOT_EXPONENT, 129.0),
        (GL_SPOT_CUTOFF, 91.0),
        (GL_SPOT_CUTOFF, -0.5),
        (GL_SPOT_CUTOFF, 170.0),
        (GL_CONSTANT_ATTENUATION, -1.0),
        (GL_LINEAR_ATTENUATION, -1.0),
        (GL_QUADRATIC_ATTENUATION, -1.0),
    ] {
        glLightf(GL_LIGHT1, pname, v);
        expect_error(GL_INVALID_VALUE);
    }
    glLighti(GL_LIGHT1, GL_SPOT_CUTOFF, 181);
    expect_error(GL_INVALID_VALUE);
    assert_eq!(light_f(GL_LIGHT1, GL_SPOT_CUTOFF)[0], 180.0);
    assert_eq!(light_f(GL_LIGHT1, GL_SPOT_EXPONENT)[0], 0.0);
    let mut v = [-7.0f32; 4];
    // SAFETY: room for four values.
    unsafe { glGetLightfv(GL_LIGHT0 + 8, GL_AMBIENT, v.as_mut_ptr()) };
    expect_error(GL_INVALID_ENUM);
    assert_eq!(v, [-7.0; 4]);
    // SAFETY: as above.
    unsafe { glGetLightfv(GL_LIGHT0, GL_SHININESS, v.as_mut_ptr()) };
    expect_error(GL_INVALID_ENUM);

    glMaterialf(GL_FRONT, GL_SHININESS, 128.5);
    expect_error(GL_INVALID_VALUE);
    glMaterialf(GL_FRONT, GL_AMBIENT, 0.5);
    expect_error(GL_INVALID_ENUM);
    glMaterialf(0x0406 /* GL_LEFT */, GL_SHININESS, 1.0);
    expect_error(GL_INVALID_ENUM);
    glMaterialf(GL_FRONT, GL_SPOT_CUTOFF, 1.0);
    expect_error(GL_INVALID_ENUM);
    // SAFETY: room for four values.
    unsafe { glGetMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, v.as_mut_ptr()) };
    expect_error(GL_INVALID_ENUM);
    // SAFETY: as above.
    unsafe { glGetMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, v.as_mut_ptr()) };
    expect_error(GL_INVALID_ENUM);
    assert_eq!(v, [-7.0; 4]);

    glLightModelf(GL_LIGHT_MODEL_AMBIENT, 1.0);
    expect_error(GL_INVALID_ENUM);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SMOOTH as GLint);
    expect_error(GL_INVALID_ENUM);
    glLightModeli(GL_SHININESS, 1);
    expect_error(GL_INVALID_ENUM);
    glColorMaterial(GL_FRONT, GL_SHININESS);
    expect_error(GL_INVALID_ENUM);
    glColorMaterial(0x0406 /* GL_LEFT */, GL_DIFFUSE);
    expect_error(GL_INVALID_ENUM);
    assert_eq!(
        get_i(GL_COLOR_MATERIAL_PARAMETER),
        GL_AMBIENT_AND_DIFFUSE as GLint
    );

    // NULL vectors are ignored.
    // SAFETY: NULL is allowed.
    unsafe {
        glLightfv(GL_LIGHT0, GL_AMBIENT, std::ptr::null());
        glLightiv(GL_LIGHT0, GL_AMBIENT, std::ptr::null());
        glMaterialfv(GL_FRONT, GL_AMBIENT, std::ptr::null());
        glMaterialiv(GL_FRONT, GL_AMBIENT, std::ptr::null());
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, std::ptr::null());
        glLightModeliv(GL_LIGHT_MODEL_AMBIENT, std::ptr::null());
        glGetLightfv(GL_LIGHT0, GL_AMBIENT, std::ptr::null_mut());
        glGetLightiv(GL_LIGHT0, GL_AMBIENT, std::ptr::null_mut());
        glGetMaterialfv(GL_FRONT, GL_AMBIENT, std::ptr::null_mut());
        glGetMaterialiv(GL_FRONT, GL_AMBIENT, std::ptr::null_mut());
    }
    expect_error(GL_NO_ERROR);

    // Between glBegin and glEnd: only glMaterial.
    glBegin(GL_TRIANGLES);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 1.0);
    expect_error(GL_INVALID_OPERATION);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    expect_error(GL_INVALID_OPERATION);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    expect_error(GL_INVALID_OPERATION);
    // SAFETY: room for four values.
    unsafe { glGetLightfv(GL_LIGHT0, GL_AMBIENT, v.as_mut_ptr()) };
    expect_error(GL_INVALID_OPERATION);
    // SAFETY: as above.
    unsafe { glGetMaterialfv(GL_FRONT, GL_AMBIENT, v.as_mut_ptr()) };
    expect_error(GL_INVALID_OPERATION);
    glMaterialf(GL_FRONT, GL_SHININESS, 3.0);
    expect_error(GL_NO_ERROR);
    glEnd();
    assert_eq!(material_f(GL_FRONT, GL_SHININESS)[0], 3.0);
    expect_error(GL_NO_ERROR);
}

/// A lit draw through the C ABI: two-sided lighting with a separate
/// specular colour, the back face of a quad taking the back material.
#[test]
fn lit_draw() {
    let s = Session::new(8, 8);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    // SAFETY: four values each.
    unsafe {
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.0f32; 4].as_ptr());
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, [0.0f32; 4].as_ptr());
        glMaterialfv(GL_BACK, GL_DIFFUSE, [0.0f32, 0.5, 1.0, 1.0].as_ptr());
        glMaterialfv(GL_FRONT, GL_DIFFUSE, [1.0f32, 0.5, 0.0, 1.0].as_ptr());
    }
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glNormal3f(0.0, 0.0, -1.0);
    // Clockwise in window space: a back face, lit with −n = +z.
    glBegin(GL_QUADS);
    glVertex2f(-1.0, -1.0);
    glVertex2f(-1.0, 1.0);
    glVertex2f(1.0, 1.0);
    glVertex2f(1.0, -1.0);
    glEnd();
    glFinish();
    assert_eq!(s.pixel(4, 4), [0, 128, 255, 255]);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    glBegin(GL_QUADS);
    glVertex2f(-1.0, -1.0);
    glVertex2f(-1.0, 1.0);
    glVertex2f(1.0, 1.0);
    glVertex2f(1.0, -1.0);
    glEnd();
    glFinish();
    // One-sided: the front colour, with n = −z facing away: black.
    assert_eq!(s.pixel(4, 4), [0, 0, 0, 255]);
    expect_error(GL_NO_ERROR);
}
