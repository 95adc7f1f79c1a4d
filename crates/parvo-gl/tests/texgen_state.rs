//! glTexGen, GL_COMBINE and multitexture state through the Rust API
//! ([`Context`]): initial values, set/get round trips, the eye-plane
//! transform, the errors, and the independence of the eight units.

use glam::{DMat4, DVec3, DVec4, Mat4, Vec3};
use parvo::pipeline::{
    AlphaOperand, CombineAlpha, CombineRgb, CombineSource, Primitive, RgbOperand, TexEnvMode,
};
use parvo::MAX_TEXTURE_UNITS;
use parvo_gl::{
    Cap, Context, GlError, MatrixMode, TexEnvParam, TexGenCoord, TexGenFunction, TexGenParam,
    TexGenState, TextureTarget,
};
use TexGenCoord::{Q, R, S, T};

fn gl() -> Context {
    Context::new(8, 8).unwrap()
}

/// GL 1.5 §2.11.4 (last paragraph): generation off, GL_EYE_LINEAR, and
/// both planes (1, 0, 0, 0) for s, (0, 1, 0, 0) for t, zero for r and q,
/// on every unit.
#[test]
fn initial_texgen_state_per_2_11_4() {
    let mut gl = gl();
    for unit in 0..MAX_TEXTURE_UNITS {
        gl.active_texture(unit).unwrap();
        for (k, plane) in [
            (S, [1.0, 0.0, 0.0, 0.0]),
            (T, [0.0, 1.0, 0.0, 0.0]),
            (R, [0.0; 4]),
            (Q, [0.0; 4]),
        ] {
            let want = TexGenState {
                enabled: false,
                function: TexGenFunction::EyeLinear,
                object_plane: plane,
                eye_plane: plane,
            };
            assert_eq!(gl.get_tex_gen(k).unwrap(), want, "unit {unit} {k:?}");
            assert!(!gl.is_enabled(Cap::TextureGen(k)).unwrap());
        }
    }
    assert!(!gl.is_enabled(Cap::Normalize).unwrap());
    assert!(!gl.is_enabled(Cap::RescaleNormal).unwrap());
}

/// GL 1.5 §2.11.4: every function on the coordinates it is allowed for,
/// and the object plane stored as given.
#[test]
fn modes_and_object_planes_round_trip() {
    let mut gl = gl();
    let all = [
        TexGenFunction::ObjectLinear,
        TexGenFunction::EyeLinear,
        TexGenFunction::SphereMap,
        TexGenFunction::ReflectionMap,
        TexGenFunction::NormalMap,
    ];
    for k in TexGenCoord::ALL {
        for f in all {
            let r = gl.tex_gen(k, TexGenParam::Mode(f));
            if f.allowed_for(k) {
                assert_eq!(r, Ok(()), "{k:?} {f:?}");
                assert_eq!(gl.get_tex_gen(k).unwrap().function, f);
            } else {
                assert_eq!(r, Err(GlError::InvalidEnum), "{k:?} {f:?}");
                assert_eq!(gl.get_error(), Some(GlError::InvalidEnum));
            }
        }
        let p = [k.index() as f32 + 0.5, -2.0, 1e-20, 3e30];
        gl.tex_gen(k, TexGenParam::ObjectPlane(p)).unwrap();
        assert_eq!(gl.get_tex_gen(k).unwrap().object_plane, p);
    }
    assert_eq!(gl.get_error(), None);
}

/// GL 1.5 §2.11.4: GL_SPHERE_MAP on r or q and GL_REFLECTION_MAP or
/// GL_NORMAL_MAP on q are GL_INVALID_ENUM, and leave the mode unchanged.
#[test]
fn forbidden_modes_are_invalid_enum_and_change_nothing() {
    let mut gl = gl();
    for (k, f) in [
        (R, TexGenFunction::SphereMap),
        (Q, TexGenFunction::SphereMap),
        (Q, TexGenFunction::ReflectionMap),
        (Q, TexGenFunction::NormalMap),
    ] {
        assert_eq!(
            gl.tex_gen(k, TexGenParam::Mode(f)),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(gl.get_error(), Some(GlError::InvalidEnum));
        assert_eq!(
            gl.get_tex_gen(k).unwrap().function,
            TexGenFunction::EyeLinear
        );
    }
}

/// Equation 2.18: GL_EYE_PLANE is stored as p M⁻¹ with M the modelview at
/// the call, and reported so; changing the modelview afterwards does not
/// change it.
#[test]
fn eye_plane_is_stored_transformed_by_the_inverse_modelview() {
    let mut gl = gl();
    gl.translatef(1.0, -2.0, 3.0).unwrap();
    gl.rotatef(30.0, 0.0, 0.0, 1.0).unwrap();
    let m = DMat4::from_translation(DVec3::new(1.0, -2.0, 3.0))
        * DMat4::from_axis_angle(DVec3::Z, 30f64.to_radians());
    let p = [0.5, -1.0, 2.0, 4.0];
    gl.tex_gen(T, TexGenParam::EyePlane(p)).unwrap();
    let inv = m.inverse();
    let pd = DVec4::from(p.map(f64::from));
    let want = [inv.x_axis, inv.y_axis, inv.z_axis, inv.w_axis].map(|c| c.dot(pd));
    let got = gl.get_tex_gen(T).unwrap().eye_plane;
    for k in 0..4 {
        assert!((got[k] as f64 - want[k]).abs() < 1e-5, "{got:?} {want:?}");
    }
    // A point x and its image M x: the stored plane at M x equals the given
    // plane at x.
    let x = DVec4::new(0.3, 0.7, -1.1, 1.0);
    let at_mx = DVec4::from(got.map(f64::from)).dot(m * x);
    assert!((at_mx - pd.dot(x)).abs() < 1e-5);
    // The modelview moving on leaves the stored plane alone.
    gl.load_identity().unwrap();
    gl.scalef(2.0, 2.0, 2.0).unwrap();
    assert_eq!(gl.get_tex_gen(T).unwrap().eye_plane, got);
    // The object plane is never transformed.
    gl.tex_gen(T, TexGenParam::ObjectPlane(p)).unwrap();
    assert_eq!(gl.get_tex_gen(T).unwrap().object_plane, p);
    // Under the identity the eye plane is stored as given.
    gl.load_identity().unwrap();
    gl.tex_gen(S, TexGenParam::EyePlane(p)).unwrap();
    assert_eq!(gl.get_tex_gen(S).unwrap().eye_plane, p);
    // Only the MODELVIEW matters, whatever the matrix mode.
    gl.matrix_mode(MatrixMode::Texture).unwrap();
    gl.load_matrix(Mat4::from_scale(Vec3::splat(3.0))).unwrap();
    gl.tex_gen(R, TexGenParam::EyePlane(p)).unwrap();
    assert_eq!(gl.get_tex_gen(R).unwrap().eye_plane, p);
}

/// GL 1.5 §2.6.3: glTexGen and glGetTexGen between glBegin and glEnd are
/// GL_INVALID_OPERATION and change nothing.
#[test]
fn texgen_inside_begin_is_invalid_operation() {
    let mut gl = gl();
    gl.begin(Primitive::Triangles).unwrap();
    assert_eq!(
        gl.tex_gen(S, TexGenParam::Mode(TexGenFunction::SphereMap)),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(gl.get_tex_gen(S), Err(GlError::InvalidOperation));
    assert_eq!(
        gl.enable(Cap::TextureGen(S)),
        Err(GlError::InvalidOperation)
    );
    gl.end().unwrap();
    assert_eq!(gl.get_error(), Some(GlError::InvalidOperation));
    assert_eq!(
        gl.get_tex_gen(S).unwrap().function,
        TexGenFunction::EyeLinear
    );
    assert!(!gl.is_enabled(Cap::TextureGen(S)).unwrap());
}

/// GL 1.5 §2.11.3 and §2.11.4: GL_NORMALIZE, GL_RESCALE_NORMAL and
/// GL_TEXTURE_GEN_S/T/R/Q are capabilities; the texgen ones belong to the
/// active unit.
#[test]
fn normal_and_texgen_capabilities() {
    let mut gl = gl();
    for c in [Cap::Normalize, Cap::RescaleNormal] {
        gl.enable(c).unwrap();
        assert!(gl.is_enabled(c).unwrap());
        gl.disable(c).unwrap();
        assert!(!gl.is_enabled(c).unwrap());
    }
    gl.active_texture(3).unwrap();
    gl.enable(Cap::TextureGen(R)).unwrap();
    assert!(gl.get_tex_gen(R).unwrap().enabled);
    gl.active_texture(4).unwrap();
    assert!(!gl.is_enabled(Cap::TextureGen(R)).unwrap());
    gl.active_texture(3).unwrap();
    assert!(gl.is_enabled(Cap::TextureGen(R)).unwrap());
    assert!(!gl.is_enabled(Cap::TextureGen(S)).unwrap());
}

/// ARB_texture_env_combine (GL 1.5 §3.13.2, table 6.19): the initial
/// GL_COMBINE state, and every parameter round trips.
#[test]
fn combine_parameters_round_trip() {
    let mut gl = gl();
    let env = |gl: &Context| gl.state().units[gl.state().active_unit].env;
    assert_eq!(env(&gl).combine, Default::default());
    let c = env(&gl).combine;
    assert_eq!(c.rgb, CombineRgb::Modulate);
    assert_eq!(
        c.rgb_source,
        [
            CombineSource::Texture,
            CombineSource::Previous,
            CombineSource::Constant
        ]
    );
    assert_eq!(
        c.rgb_operand,
        [
            RgbOperand::SrcColor,
            RgbOperand::SrcColor,
            RgbOperand::SrcAlpha
        ]
    );
    assert_eq!((c.rgb_scale, c.alpha_scale), (1.0, 1.0));

    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Combine)).unwrap();
    assert_eq!(env(&gl).mode, TexEnvMode::Combine);
    for f in [
        CombineRgb::Replace,
        CombineRgb::Add,
        CombineRgb::AddSigned,
        CombineRgb::Interpolate,
        CombineRgb::Subtract,
        CombineRgb::Dot3Rgb,
        CombineRgb::Dot3Rgba,
    ] {
        gl.tex_env(TexEnvParam::CombineRgb(f)).unwrap();
        assert_eq!(env(&gl).combine.rgb, f);
    }
    for f in [CombineAlpha::Replace, CombineAlpha::Subtract] {
        gl.tex_env(TexEnvParam::CombineAlpha(f)).unwrap();
        assert_eq!(env(&gl).combine.alpha, f);
    }
    let sources = [
        CombineSource::PrimaryColor,
        CombineSource::TextureUnit(7),
        CombineSource::TextureUnit(0),
    ];
    for (n, src) in sources.into_iter().enumerate() {
        gl.tex_env(TexEnvParam::RgbSource(n, src)).unwrap();
        gl.tex_env(TexEnvParam::AlphaSource(2 - n, src)).unwrap();
        gl.tex_env(TexEnvParam::RgbOperand(n, RgbOperand::OneMinusSrcAlpha))
            .unwrap();
        gl.tex_env(TexEnvParam::AlphaOperand(n, AlphaOperand::OneMinusSrcAlpha))
            .unwrap();
    }
    gl.tex_env(TexEnvParam::RgbScale(4.0)).unwrap();
    gl.tex_env(TexEnvParam::AlphaScale(2.0)).unwrap();
    let c = env(&gl).combine;
    assert_eq!(c.rgb_source, sources);
    assert_eq!(c.alpha_source, [sources[2], sources[1], sources[0]]);
    assert_eq!(c.rgb_operand, [RgbOperand::OneMinusSrcAlpha; 3]);
    assert_eq!(c.alpha_operand, [AlphaOperand::OneMinusSrcAlpha; 3]);
    assert_eq!((c.rgb_scale, c.alpha_scale), (4.0, 2.0));
    // The combine state is kept when the mode changes.
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Modulate)).unwrap();
    assert_eq!(env(&gl).combine, c);
    assert_eq!(gl.get_error(), None);
}

/// ARB_texture_env_combine and _crossbar: a scale other than 1, 2, 4 is
/// GL_INVALID_VALUE; an argument past 2 or a unit past the last is
/// GL_INVALID_ENUM; inside glBegin GL_INVALID_OPERATION. None changes the
/// state.
#[test]
fn combine_errors() {
    let mut gl = gl();
    let before = gl.state().units[0].env;
    for bad in [0.0, 0.5, 3.0, 8.0, -1.0, f32::NAN, f32::INFINITY] {
        assert_eq!(
            gl.tex_env(TexEnvParam::RgbScale(bad)),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            gl.tex_env(TexEnvParam::AlphaScale(bad)),
            Err(GlError::InvalidValue)
        );
        gl.get_error();
    }
    let unit8 = CombineSource::TextureUnit(MAX_TEXTURE_UNITS as u8);
    for p in [
        TexEnvParam::RgbSource(0, unit8),
        TexEnvParam::AlphaSource(1, unit8),
        TexEnvParam::RgbSource(3, CombineSource::Texture),
        TexEnvParam::AlphaOperand(3, AlphaOperand::SrcAlpha),
        TexEnvParam::RgbOperand(usize::MAX, RgbOperand::SrcColor),
    ] {
        assert_eq!(gl.tex_env(p), Err(GlError::InvalidEnum), "{p:?}");
        gl.get_error();
    }
    gl.begin(Primitive::Triangles).unwrap();
    assert_eq!(
        gl.tex_env(TexEnvParam::CombineRgb(CombineRgb::Add)),
        Err(GlError::InvalidOperation)
    );
    gl.end().unwrap();
    gl.get_error();
    assert_eq!(gl.state().units[0].env, before);
}

/// GL 1.5 §2.7, §3.8.12, §3.13: each of the eight units has its own
/// enable, binding, environment, texgen, texture matrix and current
/// coordinates; GL_TEXTURE8 and beyond are GL_INVALID_ENUM.
#[test]
fn eight_independent_units() {
    let mut gl = gl();
    assert_eq!(MAX_TEXTURE_UNITS, 8);
    for u in 0..MAX_TEXTURE_UNITS {
        gl.active_texture(u).unwrap();
        gl.bind_texture(TextureTarget::Texture2D, 10 + u as u32)
            .unwrap();
        if u % 2 == 1 {
            gl.enable(Cap::Texture2D).unwrap();
        }
        gl.tex_env(TexEnvParam::Color([u as f32 / 8.0, 0.0, 0.0, 1.0]))
            .unwrap();
        gl.tex_env(TexEnvParam::RgbSource(
            1,
            CombineSource::TextureUnit(u as u8),
        ))
        .unwrap();
        gl.tex_gen(S, TexGenParam::ObjectPlane([u as f32, 0.0, 0.0, 0.0]))
            .unwrap();
        gl.enable(Cap::TextureGen(TexGenCoord::ALL[u % 4])).unwrap();
        gl.matrix_mode(MatrixMode::Texture).unwrap();
        gl.load_matrix(Mat4::from_translation(Vec3::new(u as f32, 0.0, 0.0)))
            .unwrap();
        for _ in 0..u {
            gl.push_matrix().unwrap();
        }
        gl.multi_tex_coord4f(u, u as f32, 1.0, 2.0, 3.0).unwrap();
    }
    assert_eq!(gl.get_error(), None);
    let s = gl.state().clone();
    for (u, unit) in s.units.iter().enumerate() {
        assert_eq!(unit.binding, 10 + u as u32);
        assert_eq!(unit.texture_2d, u % 2 == 1);
        assert_eq!(unit.env.color[0], u as f32 / 8.0);
        assert_eq!(
            unit.env.combine.rgb_source[1],
            CombineSource::TextureUnit(u as u8)
        );
        assert_eq!(unit.texgen[0].object_plane[0], u as f32);
        for (k, g) in unit.texgen.iter().enumerate() {
            assert_eq!(g.enabled, k == u % 4, "unit {u} coord {k}");
        }
        assert_eq!(unit.matrix.top().w_axis.x, u as f32);
        assert_eq!(unit.matrix.depth(), u + 1);
        assert_eq!(unit.texcoord, [u as f32, 1.0, 2.0, 3.0]);
    }
    assert_eq!(gl.active_texture(8), Err(GlError::InvalidEnum));
    assert_eq!(gl.get_error(), Some(GlError::InvalidEnum));
    assert_eq!(gl.client_active_texture(8), Err(GlError::InvalidEnum));
    assert_eq!(
        gl.multi_tex_coord4f(8, 0.0, 0.0, 0.0, 1.0),
        Err(GlError::InvalidEnum)
    );
    gl.get_error();
    assert_eq!(gl.state().active_unit, 7);
}

/// GL 1.5 §2.11.2: each unit's TEXTURE stack overflows on its own, with
/// GL_STACK_OVERFLOW, and underflows with GL_STACK_UNDERFLOW.
#[test]
fn texture_stack_overflow_per_unit() {
    let mut gl = gl();
    gl.matrix_mode(MatrixMode::Texture).unwrap();
    gl.active_texture(6).unwrap();
    let max = gl.state().units[6].matrix.max_depth();
    assert!(max >= 2);
    for _ in 1..max {
        gl.push_matrix().unwrap();
    }
    assert_eq!(gl.push_matrix(), Err(GlError::StackOverflow));
    assert_eq!(gl.get_error(), Some(GlError::StackOverflow));
    assert_eq!(gl.state().units[6].matrix.depth(), max);
    // Unit 7's stack is still empty but for its one matrix.
    gl.active_texture(7).unwrap();
    assert_eq!(gl.pop_matrix(), Err(GlError::StackUnderflow));
    gl.push_matrix().unwrap();
    assert_eq!(gl.state().units[7].matrix.depth(), 2);
}
