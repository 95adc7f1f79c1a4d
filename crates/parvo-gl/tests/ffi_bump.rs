//! Bump mapping through the C ABI (the parvo extension): the enum values;
//! glTangent{3,4}{f,d}[v]PARVO and GL_CURRENT_TANGENT_PARVO; the tangent
//! array (glTangentPointerPARVO, GL_TANGENT_ARRAY_PARVO, its glGet state)
//! with GL 1.5 §2.8's errors and table 2.6's normalization of integers;
//! glTexEnv of GL_BUMP_PARVO, GL_BUMP_MAP_PARVO, GL_BUMP_SCALE_PARVO with
//! glGetTexEnv and the errors of §3.13; and a normal-mapped draw, the same
//! from glBegin/glEnd, glDrawArrays and glArrayElement, against the
//! lighting of the map's normal (§2.14.1).

mod ffi_common;
use ffi_common::*;
use std::ffi::c_void;

fn get_f(pname: GLenum) -> [GLfloat; 4] {
    let mut v = [-7.0; 4];
    // SAFETY: room for four values.
    unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
    v
}

fn get_i(pname: GLenum) -> GLint {
    let mut v = [-7; 16];
    // SAFETY: room for 16 values.
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    v[0]
}

fn env_i(pname: GLenum) -> GLint {
    let mut v = [-7; 4];
    // SAFETY: room for four values.
    unsafe { glGetTexEnviv(GL_TEXTURE_ENV, pname, v.as_mut_ptr()) };
    v[0]
}

fn env_f(pname: GLenum) -> GLfloat {
    let mut v = [-7.0; 4];
    // SAFETY: room for four values.
    unsafe { glGetTexEnvfv(GL_TEXTURE_ENV, pname, v.as_mut_ptr()) };
    v[0]
}

/// The extension's values, in the free 0x6A04.. range after parvo's
/// earlier extensions (0x6A00–0x6A03).
#[test]
fn enum_values() {
    assert_eq!(GL_BUMP_PARVO, 0x6A04);
    assert_eq!(GL_BUMP_MAP_PARVO, 0x6A05);
    assert_eq!(GL_HEIGHT_MAP_PARVO, 0x6A06);
    assert_eq!(GL_TANGENT_NORMAL_MAP_PARVO, 0x6A07);
    assert_eq!(GL_BUMP_SCALE_PARVO, 0x6A08);
    assert_eq!(GL_TANGENT_ARRAY_PARVO, 0x6A09);
    assert_eq!(GL_CURRENT_TANGENT_PARVO, 0x6A0A);
    assert_eq!(GL_TANGENT_ARRAY_SIZE_PARVO, 0x6A0B);
    assert_eq!(GL_TANGENT_ARRAY_TYPE_PARVO, 0x6A0C);
    assert_eq!(GL_TANGENT_ARRAY_STRIDE_PARVO, 0x6A0D);
}

/// The current tangent through every form: initially (1, 0, 0, 1); the
/// three-component forms set w = 1; NULL vectors are ignored; the
/// integer query of a tangent component maps [−1, 1] to the integer
/// range as for the normal (GL 1.5 §6.1.2).
#[test]
fn current_tangent() {
    let _s = Session::new(4, 4);
    assert_eq!(get_f(GL_CURRENT_TANGENT_PARVO), [1.0, 0.0, 0.0, 1.0]);
    glTangent4fPARVO(0.0, 1.0, 0.0, -1.0);
    assert_eq!(get_f(GL_CURRENT_TANGENT_PARVO), [0.0, 1.0, 0.0, -1.0]);
    glTangent3fPARVO(0.5, 0.25, 0.0);
    assert_eq!(get_f(GL_CURRENT_TANGENT_PARVO), [0.5, 0.25, 0.0, 1.0]);
    glTangent4dPARVO(0.0, 0.0, 2.0, -1.0);
    assert_eq!(get_f(GL_CURRENT_TANGENT_PARVO), [0.0, 0.0, 2.0, -1.0]);
    glTangent3dPARVO(1.0, 2.0, 3.0);
    assert_eq!(get_f(GL_CURRENT_TANGENT_PARVO), [1.0, 2.0, 3.0, 1.0]);
    // SAFETY: three or four values, or NULL.
    unsafe {
        glTangent4fvPARVO([0.25f32, 0.5, 0.75, -1.0].as_ptr());
        assert_eq!(get_f(GL_CURRENT_TANGENT_PARVO), [0.25, 0.5, 0.75, -1.0]);
        glTangent3fvPARVO(std::ptr::null());
        glTangent4dvPARVO(std::ptr::null());
        assert_eq!(get_f(GL_CURRENT_TANGENT_PARVO), [0.25, 0.5, 0.75, -1.0]);
        glTangent3dvPARVO([0.0f64, -1.0, 0.0].as_ptr());
        assert_eq!(get_f(GL_CURRENT_TANGENT_PARVO), [0.0, -1.0, 0.0, 1.0]);
        glTangent3fvPARVO([1.0f32, 0.0, 0.0].as_ptr());
    }
    let mut iv = [0; 4];
    // SAFETY: room for four values.
    unsafe { glGetIntegerv(GL_CURRENT_TANGENT_PARVO, iv.as_mut_ptr()) };
    assert_eq!(iv, [i32::MAX, 0, 0, i32::MAX]);
    // Allowed inside glBegin/glEnd.
    glBegin(GL_POINTS);
    glTangent3fPARVO(0.0, 1.0, 0.0);
    glEnd();
    assert_eq!(get_f(GL_CURRENT_TANGENT_PARVO), [0.0, 1.0, 0.0, 1.0]);
    expect_error(GL_NO_ERROR);
}

/// The tangent array's state and errors (GL 1.5 §2.8): size 3 or 4, else
/// GL_INVALID_VALUE; a negative stride GL_INVALID_VALUE; GL_BYTE,
/// GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE, else GL_INVALID_ENUM; a refused
/// command changes nothing; GL_TANGENT_ARRAY_PARVO is a client state.
#[test]
fn tangent_array_state() {
    let _s = Session::new(4, 4);
    let data = [0.0f32; 16];
    let p = data.as_ptr().cast::<c_void>();
    assert_eq!(get_i(GL_TANGENT_ARRAY_SIZE_PARVO), 3);
    assert_eq!(get_i(GL_TANGENT_ARRAY_TYPE_PARVO), GL_FLOAT as GLint);
    assert_eq!(get_i(GL_TANGENT_ARRAY_STRIDE_PARVO), 0);
    assert_eq!(glIsEnabled(GL_TANGENT_ARRAY_PARVO), GL_FALSE);
    glTangentPointerPARVO(4, GL_SHORT, 12, p);
    expect_error(GL_NO_ERROR);
    assert_eq!(get_i(GL_TANGENT_ARRAY_SIZE_PARVO), 4);
    assert_eq!(get_i(GL_TANGENT_ARRAY_TYPE_PARVO), GL_SHORT as GLint);
    assert_eq!(get_i(GL_TANGENT_ARRAY_STRIDE_PARVO), 12);
    for (size, ty, stride, err) in [
        (2, GL_FLOAT, 0, GL_INVALID_VALUE),
        (5, GL_FLOAT, 0, GL_INVALID_VALUE),
        (3, GL_FLOAT, -4, GL_INVALID_VALUE),
        (3, GL_UNSIGNED_BYTE, 0, GL_INVALID_ENUM),
        (3, GL_UNSIGNED_SHORT, 0, GL_INVALID_ENUM),
    ] {
        glTangentPointerPARVO(size, ty, stride, p);
        expect_error(err);
        assert_eq!(get_i(GL_TANGENT_ARRAY_SIZE_PARVO), 4);
        assert_eq!(get_i(GL_TANGENT_ARRAY_TYPE_PARVO), GL_SHORT as GLint);
    }
    glEnableClientState(GL_TANGENT_ARRAY_PARVO);
    assert_eq!(glIsEnabled(GL_TANGENT_ARRAY_PARVO), GL_TRUE);
    let mut b = [9u8; 1];
    // SAFETY: room for one value.
    unsafe { glGetBooleanv(GL_TANGENT_ARRAY_PARVO, b.as_mut_ptr()) };
    assert_eq!(b[0], GL_TRUE);
    glDisableClientState(GL_TANGENT_ARRAY_PARVO);
    assert_eq!(glIsEnabled(GL_TANGENT_ARRAY_PARVO), GL_FALSE);
    expect_error(GL_NO_ERROR);
}

/// glTexEnv of the extension (GL 1.5 §3.13's errors): GL_BUMP_PARVO is a
/// GL_TEXTURE_ENV_MODE; GL_BUMP_MAP_PARVO takes GL_HEIGHT_MAP_PARVO or
/// GL_TANGENT_NORMAL_MAP_PARVO (else GL_INVALID_ENUM); GL_BUMP_SCALE_PARVO
/// any finite float (else GL_INVALID_VALUE), in the float and integer
/// forms; all per unit, read back by glGetTexEnv.
#[test]
fn tex_env_parameters() {
    let _s = Session::new(4, 4);
    assert_eq!(env_i(GL_BUMP_MAP_PARVO), GL_HEIGHT_MAP_PARVO as GLint);
    assert_eq!(env_f(GL_BUMP_SCALE_PARVO), 1.0);
    glActiveTexture(GL_TEXTURE2);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BUMP_PARVO as GLint);
    glTexEnvi(
        GL_TEXTURE_ENV,
        GL_BUMP_MAP_PARVO,
        GL_TANGENT_NORMAL_MAP_PARVO as GLint,
    );
    glTexEnvf(GL_TEXTURE_ENV, GL_BUMP_SCALE_PARVO, 0.125);
    expect_error(GL_NO_ERROR);
    assert_eq!(env_i(GL_TEXTURE_ENV_MODE), GL_BUMP_PARVO as GLint);
    assert_eq!(
        env_i(GL_BUMP_MAP_PARVO),
        GL_TANGENT_NORMAL_MAP_PARVO as GLint
    );
    assert_eq!(env_f(GL_BUMP_SCALE_PARVO), 0.125);
    glTexEnvi(GL_TEXTURE_ENV, GL_BUMP_SCALE_PARVO, 3);
    assert_eq!(env_f(GL_BUMP_SCALE_PARVO), 3.0);
    glTexEnvi(GL_TEXTURE_ENV, GL_BUMP_MAP_PARVO, GL_REPLACE as GLint);
    expect_error(GL_INVALID_ENUM);
    glTexEnvf(GL_TEXTURE_ENV, GL_BUMP_SCALE_PARVO, f32::NAN);
    expect_error(GL_INVALID_VALUE);
    glTexEnvf(GL_TEXTURE_ENV, GL_BUMP_SCALE_PARVO, f32::INFINITY);
    expect_error(GL_INVALID_VALUE);
    assert_eq!(
        env_i(GL_BUMP_MAP_PARVO),
        GL_TANGENT_NORMAL_MAP_PARVO as GLint
    );
    assert_eq!(env_f(GL_BUMP_SCALE_PARVO), 3.0);
    glActiveTexture(GL_TEXTURE0);
    assert_eq!(env_i(GL_BUMP_MAP_PARVO), GL_HEIGHT_MAP_PARVO as GLint);
    // Not a GL_TEXTURE_FILTER_CONTROL parameter.
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_BUMP_SCALE_PARVO, 1.0);
    expect_error(GL_INVALID_ENUM);
    glBegin(GL_POINTS);
    glTexEnvf(GL_TEXTURE_ENV, GL_BUMP_SCALE_PARVO, 2.0);
    glEnd();
    expect_error(GL_INVALID_OPERATION);
}

/// The normal map's one texel: n = (0.48, −0.36, 0.8) as ½ + ½ n.
const TEXEL: [u8; 3] = [189, 82, 229];

/// A lit 16 x 16 context with a 1x1 normal map on unit 0 (GL_BUMP_PARVO,
/// GL_TANGENT_NORMAL_MAP_PARVO), light 0 directional from (0, 0.6, 0.8),
/// white diffuse only.
fn normal_mapped() -> Session {
    let s = Session::new(16, 16);
    let mut tex = 0;
    // SAFETY: one name; one RGB texel.
    unsafe {
        glGenTextures(1, &mut tex);
        glBindTexture(GL_TEXTURE_2D, tex);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGB as GLint,
            1,
            1,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            TEXEL.as_ptr().cast(),
        );
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as GLint);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BUMP_PARVO as GLint);
    glTexEnvi(
        GL_TEXTURE_ENV,
        GL_BUMP_MAP_PARVO,
        GL_TANGENT_NORMAL_MAP_PARVO as GLint,
    );
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    // SAFETY: four values each.
    unsafe {
        glLightfv(GL_LIGHT0, GL_POSITION, [0.0f32, 0.6, 0.8, 0.0].as_ptr());
        glLightfv(GL_LIGHT0, GL_SPECULAR, [0.0f32; 4].as_ptr());
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.0f32, 0.0, 0.0, 1.0].as_ptr());
        glMaterialfv(GL_FRONT, GL_AMBIENT, [0.0f32; 4].as_ptr());
        glMaterialfv(GL_FRONT, GL_DIFFUSE, [1.0f32; 4].as_ptr());
    }
    glNormal3f(0.0, 0.0, 1.0);
    s
}

const CORNERS: [[f32; 2]; 4] = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]];

/// The map's normal in the frame T = (1, 0, 0), B = w·(0, 1, 0), N = z,
/// lit by the light above: max(n·L, 0) in 8 bits.
fn expected(w: f64) -> u8 {
    let m = TEXEL.map(|c| 2.0 * c as f64 / 255.0 - 1.0);
    let len = (m[0] * m[0] + m[1] * m[1] + m[2] * m[2]).sqrt();
    let d = (w * m[1] * 0.6 + m[2] * 0.8) / len;
    (d.max(0.0) * 255.0).round() as u8
}

/// A normal-mapped draw through C: glBegin/glEnd with glTangent4fPARVO
/// (both handednesses: the map's y flips with w), glDrawArrays with a
/// GL_SHORT tangent array (normalized per GL 1.5 table 2.6: 32767 is 1,
/// −32768 is −1) and glArrayElement all give the lighting of the map's
/// normal (GL 1.5 §2.14.1) at every pixel.
#[test]
fn normal_mapped_draws() {
    for w in [1.0f32, -1.0] {
        let s = normal_mapped();
        glBegin(GL_QUADS);
        glTangent4fPARVO(1.0, 0.0, 0.0, w);
        for [x, y] in CORNERS {
            glTexCoord2f((x + 1.0) / 2.0, (y + 1.0) / 2.0);
            glVertex2f(x, y);
        }
        glEnd();
        glFinish();
        let want = expected(w as f64);
        for y in 0..16 {
            for x in 0..16 {
                let p = s.pixel(x, y);
                assert!(p[0].abs_diff(want) <= 1, "w {w} ({x}, {y}): {p:?} {want}");
            }
        }
        expect_error(GL_NO_ERROR);
        drop(s);

        // The arrays: the same image.
        let s = normal_mapped();
        let reference = {
            glBegin(GL_QUADS);
            glTangent4fPARVO(1.0, 0.0, 0.0, w);
            for [x, y] in CORNERS {
                glTexCoord2f((x + 1.0) / 2.0, (y + 1.0) / 2.0);
                glVertex2f(x, y);
            }
            glEnd();
            glFinish();
            s.buf.clone()
        };
        let positions: Vec<f32> = CORNERS.iter().flatten().copied().collect();
        let coords: Vec<f32> = CORNERS
            .iter()
            .flat_map(|[x, y]| [(x + 1.0) / 2.0, (y + 1.0) / 2.0])
            .collect();
        let wi: i16 = if w > 0.0 { 32767 } else { -32768 };
        let tangents: Vec<i16> = (0..4).flat_map(|_| [32767, 0, 0, wi]).collect();
        // SAFETY: the arrays hold 4 elements each and outlive the draws.
        unsafe {
            glVertexPointer(2, GL_FLOAT, 0, positions.as_ptr().cast());
            glTexCoordPointer(2, GL_FLOAT, 0, coords.as_ptr().cast());
            glTangentPointerPARVO(4, GL_SHORT, 0, tangents.as_ptr().cast());
            glEnableClientState(GL_VERTEX_ARRAY);
            glEnableClientState(GL_TEXTURE_COORD_ARRAY);
            glEnableClientState(GL_TANGENT_ARRAY_PARVO);
            glClear(GL_COLOR_BUFFER_BIT);
            glTangent4fPARVO(0.0, 0.0, 1.0, 1.0);
            glDrawArrays(GL_QUADS, 0, 4);
            glFinish();
            assert!(s.buf == reference, "w {w}: glDrawArrays");
            glClear(GL_COLOR_BUFFER_BIT);
            glBegin(GL_QUADS);
            for k in 0..4 {
                glArrayElement(k);
            }
            glEnd();
            glFinish();
            assert!(s.buf == reference, "w {w}: glArrayElement");
            // glArrayElement left the last element's tangent current (a
            // signed 0 is (2·0 + 1)/(2¹⁶ − 1) by table 2.6).
            let zero = 1.0 / 65535.0;
            assert_eq!(get_f(GL_CURRENT_TANGENT_PARVO), [1.0, zero, zero, w]);
        }
        expect_error(GL_NO_ERROR);
    }
}
