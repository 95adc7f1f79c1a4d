//! Texture-coordinate generation at vertices (GL 1.5 §2.11.4, equations
//! 2.17–2.20; §2.11.3 for the normal GL_NORMALIZE and GL_RESCALE_NORMAL
//! hand it): the vertex stage's output for each mode against the formula
//! computed independently in f64, through the texture matrix, on two units.

use glam::{DMat3, DMat4, DVec3, DVec4, Mat4};
use parvo::pipeline::{
    eye_plane, DrawState, NormalMode, TexEnv, TexGen, TexGenMode, TextureUnit, VertexInput,
    VertexStage,
};
use parvo::texture::{BaseFormat, Image, Texture};
use std::sync::Arc;

fn texture() -> Arc<Texture> {
    let mut tex = Texture::new();
    tex.set_level(
        0,
        BaseFormat::Rgba,
        Image::from_texels(1, 1, vec![[255; 4]]).unwrap(),
    )
    .unwrap();
    Arc::new(tex)
}

fn modelview() -> DMat4 {
    DMat4::from_translation(DVec3::new(0.5, -1.0, -6.0))
        * DMat4::from_axis_angle(DVec3::new(1.0, 2.0, 0.5).normalize(), 0.8)
        * DMat4::from_scale(DVec3::new(1.5, 0.7, 2.0))
}

/// The formula's coordinates in f64.
fn expected(
    mode: &TexGenMode,
    k: usize,
    obj: DVec4,
    mv: DMat4,
    n_obj: DVec3,
    normal_mode: NormalMode,
) -> f64 {
    let eye = mv * obj;
    let inv3 = DMat3::from_mat4(mv).inverse();
    let mut n = inv3.transpose() * n_obj;
    match normal_mode {
        NormalMode::AsGiven => {}
        NormalMode::Rescale => {
            n /= DVec3::new(inv3.x_axis.z, inv3.y_axis.z, inv3.z_axis.z).length()
        }
        NormalMode::Normalize => n = n.normalize(),
    }
    let u = eye.truncate().normalize();
    let r = u - 2.0 * n * n.dot(u);
    match *mode {
        TexGenMode::ObjectLinear(p) => DVec4::from_array(p.map(f64::from)).dot(obj),
        TexGenMode::EyeLinear(p) => DVec4::from_array(p.map(f64::from)).dot(eye),
        TexGenMode::SphereMap => {
            let m = 2.0 * (r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0)).sqrt();
            [r.x / m + 0.5, r.y / m + 0.5][k]
        }
        TexGenMode::ReflectionMap => r[k],
        TexGenMode::NormalMap => n[k],
    }
}

/// Every mode on every coordinate it allows, under each normal mode, on
/// unit 5 with a texture matrix, unit 2 without: the vertex stage gives
/// the formula's value to f32 precision.
#[test]
fn every_mode_matches_its_formula_at_vertices() {
    let mv = modelview();
    let tex_matrix = DMat4::from_translation(DVec3::new(0.25, 0.5, 0.0))
        * DMat4::from_scale(DVec3::new(2.0, -1.0, 0.5));
    let plane = [0.3f32, -1.25, 0.75, 2.0];
    for normal_mode in [
        NormalMode::AsGiven,
        NormalMode::Rescale,
        NormalMode::Normalize,
    ] {
        for mode in [
            TexGenMode::ObjectLinear(plane),
            TexGenMode::EyeLinear(eye_plane(plane, mv.as_mat4())),
            TexGenMode::SphereMap,
            TexGenMode::ReflectionMap,
            TexGenMode::NormalMap,
        ] {
            let coords = match mode {
                TexGenMode::SphereMap => 2,
                TexGenMode::ReflectionMap | TexGenMode::NormalMap => 3,
                _ => 4,
            };
            let mut state = DrawState::new(64, 64);
            state.transforms.modelview = mv.as_mat4();
            state.transforms.texture[5] = tex_matrix.as_mat4();
            state.normal_mode = normal_mode;
            for u in [2, 5] {
                state.units[u] = Some(TextureUnit {
                    texture: texture(),
                    env: TexEnv::default(),
                });
                let mut g = TexGen::OFF;
                for c in g.coords.iter_mut().take(coords) {
                    *c = Some(mode);
                }
                state.texgen[u] = g;
            }
            let stage = VertexStage::new(&state);
            for (obj, n) in [
                ([1.0, 2.0, -0.5, 1.0], [0.0, 0.0, 1.0]),
                ([-2.0, 0.25, 3.0, 1.0], [0.6, -0.8, 0.0]),
                ([0.1, -0.3, 0.2, 1.0], [2.0, 1.0, -3.0]),
            ] {
                let given = [7.0, 8.0, 9.0, 1.0];
                let mut v = VertexInput {
                    position: obj,
                    normal: n,
                    ..VertexInput::default()
                };
                v.texcoords = [given; parvo::MAX_TEXTURE_UNITS];
                let out = stage.run(&v);
                let o = DVec4::from_array(obj.map(f64::from));
                let nv = DVec3::from_array(n.map(f64::from));
                let mut want = given.map(f64::from);
                for (k, w) in want.iter_mut().enumerate().take(coords) {
                    *w = expected(&mode, k, o, mv, nv, normal_mode);
                }
                for u in [2, 5] {
                    let want = if u == 5 {
                        (tex_matrix * DVec4::from_array(want)).to_array()
                    } else {
                        want
                    };
                    let slot = stage.layout().texcoord(u).unwrap();
                    for (k, want) in want.iter().enumerate() {
                        let got = out.varyings[slot + k] as f64;
                        let tol = 2e-5 * want.abs().max(1.0);
                        assert!(
                            (got - want).abs() <= tol,
                            "{mode:?} {normal_mode:?} unit {u} coord {k}: {got} vs {want}"
                        );
                    }
                }
            }
        }
    }
}

/// §2.11.4: the eye plane is fixed when it is given. A plane given under
/// one modelview and evaluated under another generates p·M₀⁻¹·M₁·x, not
/// p·x: the coordinates follow the eye, not the object.
#[test]
fn eye_plane_given_before_the_modelview_changes() {
    let m0 = modelview();
    let m1 = DMat4::from_rotation_y(1.1) * m0;
    let plane = [1.0f32, 0.0, 0.0, 0.0];
    let mut state = DrawState::new(64, 64);
    state.transforms.modelview = m1.as_mat4();
    state.units[0] = Some(TextureUnit {
        texture: texture(),
        env: TexEnv::default(),
    });
    state.texgen[0].coords[0] = Some(TexGenMode::EyeLinear(eye_plane(plane, m0.as_mat4())));
    let stage = VertexStage::new(&state);
    let obj = [1.0, 2.0, 3.0, 1.0];
    let out = stage.run(&VertexInput {
        position: obj,
        ..VertexInput::default()
    });
    let want = (m0.inverse() * m1 * DVec4::from_array(obj.map(f64::from))).x;
    let got = out.varyings[stage.layout().texcoord(0).unwrap()] as f64;
    assert!((got - want).abs() < 1e-5, "{got} vs {want}");
    // And under the modelview it was given with, the object's own x.
    state.transforms.modelview = m0.as_mat4();
    let out = VertexStage::new(&state).run(&VertexInput {
        position: obj,
        ..VertexInput::default()
    });
    assert!((out.varyings[4] - 1.0).abs() < 1e-5, "{}", out.varyings[4]);
}

/// NaN and infinite planes generate NaN and infinite coordinates (GL has
/// no error for them); the vertex stage passes them on without panicking
/// and the other coordinates stay as they are.
#[test]
fn non_finite_planes_do_not_disturb_other_coordinates() {
    let mut state = DrawState::new(64, 64);
    state.units[0] = Some(TextureUnit {
        texture: texture(),
        env: TexEnv::default(),
    });
    state.transforms.modelview = Mat4::IDENTITY;
    state.texgen[0].coords[0] = Some(TexGenMode::ObjectLinear([f32::NAN, 0.0, 0.0, 0.0]));
    state.texgen[0].coords[1] = Some(TexGenMode::EyeLinear([f32::INFINITY, 0.0, 0.0, 0.0]));
    let stage = VertexStage::new(&state);
    let mut v = VertexInput::default();
    v.texcoords[0] = [0.0, 0.0, 0.25, 1.0];
    let out = stage.run(&v);
    assert!(out.varyings[4].is_nan());
    assert!(!out.varyings[5].is_finite());
    assert_eq!(&out.varyings[6..8], &[0.25, 1.0]);
}
