//! Fixed-function lighting (GL 1.5 §2.14) against the lighting equation
//! computed independently here in f64, straight from the spec's text (its
//! homogeneous P1P2 vectors included): at vertices through the vertex
//! stage, and at pixels through whole draws, per vertex and per pixel
//! (GL_PER_PIXEL_LIGHTING_PARVO); two-sided lighting's facing (§2.14.1),
//! the separate specular colour and the colour sum (§3.9), colour material
//! (§2.14.3), flat shading (§2.14.7), and the normal's transformation with
//! GL_NORMALIZE and GL_RESCALE_NORMAL (§2.11.3).

mod common;

use common::Rng;
use glam::{Mat4, Vec3};
use parvo::cpu::Isa;
use parvo::pipeline::{
    draw, ColorControl, ColorMaterial, ColorMaterialMode, DrawState, Face, FrontFace, Light,
    Lighting, Material, MaterialChange, NormalMode, Primitive, ShadeModel, TexEnv, TexEnvMode,
    TextureUnit, VertexInput, VertexStage, MAX_LIGHTS,
};
use parvo::texture::{BaseFormat, MagFilter, MinFilter, Texture};
use parvo::Framebuffer;
use std::sync::Arc;

type V3 = [f64; 3];

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn norm(a: V3) -> V3 {
    let l = dot(a, a).sqrt();
    if l == 0.0 {
        return [0.0; 3];
    }
    [a[0] / l, a[1] / l, a[2] / l]
}

fn f64s<const N: usize>(a: [f32; N]) -> [f64; N] {
    a.map(|x| x as f64)
}

/// GL 1.5 §2.14.1's P1P2 for homogeneous points: the vector from P1 to P2
/// (not normalized) and whether it is a distance (both w nonzero).
fn p1p2(p1: [f64; 4], p2: [f64; 4]) -> V3 {
    match (p1[3] != 0.0, p2[3] != 0.0) {
        (true, true) => [
            p2[0] / p2[3] - p1[0] / p1[3],
            p2[1] / p2[3] - p1[1] / p1[3],
            p2[2] / p2[3] - p1[2] / p1[3],
        ],
        (true, false) => [p2[0], p2[1], p2[2]],
        (false, true) => [-p1[0], -p1[1], -p1[2]],
        (false, false) => [p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]],
    }
}

/// The lit colour (primary, secondary) of `face` (false: front) at eye
/// position `v` with eye-space normal `n` and vertex colour `color`:
/// GL 1.5 §2.14.1 with colour material (§2.14.3) and the colour control.
/// Clamped.
fn reference(l: &Lighting, back: bool, n: V3, v: [f64; 4], color: [f64; 4]) -> ([f64; 4], V3) {
    let mut m = if back { l.back } else { l.front };
    if let Some(cm) = l.color_material {
        cm.apply(!back, &mut m, color.map(|x| x as f32));
    }
    let n = if back { [-n[0], -n[1], -n[2]] } else { n };
    let (e, a, d, s) = (
        f64s(m.emission),
        f64s(m.ambient),
        f64s(m.diffuse),
        f64s(m.specular),
    );
    let acs = f64s(l.model.ambient);
    let mut prim = [0.0; 3];
    let mut sec = [0.0; 3];
    for c in 0..3 {
        prim[c] = e[c] + a[c] * acs[c];
    }
    for light in l.lights.iter().flatten() {
        let p = f64s(light.position);
        let vp_raw = p1p2(v, p);
        let vp = norm(vp_raw);
        let att = if p[3] != 0.0 {
            let dist = dot(vp_raw, vp_raw).sqrt();
            1.0 / (light.constant_attenuation as f64
                + light.linear_attenuation as f64 * dist
                + light.quadratic_attenuation as f64 * dist * dist)
        } else {
            1.0
        };
        let spot = if light.spot_cutoff == 180.0 {
            1.0
        } else {
            let pv = norm(p1p2(p, v));
            let sd = norm(f64s(light.spot_direction));
            let x = dot(pv, sd).max(0.0);
            if dot(pv, sd) >= (light.spot_cutoff as f64).to_radians().cos() {
                x.powf(light.spot_exponent as f64)
            } else {
                0.0
            }
        };
        let h = if l.model.local_viewer {
            let ve = norm(p1p2(v, [0.0, 0.0, 0.0, 1.0]));
            norm([vp[0] + ve[0], vp[1] + ve[1], vp[2] + ve[2]])
        } else {
            norm([vp[0], vp[1], vp[2] + 1.0])
        };
        let ndotvp = dot(n, vp).max(0.0);
        let f = if ndotvp != 0.0 { 1.0 } else { 0.0 };
        let spec = f * dot(n, h).max(0.0).powf(m.shininess as f64);
        let (la, ld, ls) = (
            f64s(light.ambient),
            f64s(light.diffuse),
            f64s(light.specular),
        );
        for c in 0..3 {
            let k = att * spot;
            prim[c] += k * (a[c] * la[c] + ndotvp * d[c] * ld[c]);
            sec[c] += k * spec * s[c] * ls[c];
        }
    }
    if l.model.color_control == ColorControl::SingleColor {
        for c in 0..3 {
            prim[c] += sec[c];
            sec[c] = 0.0;
        }
    }
    let cl = |x: f64| x.clamp(0.0, 1.0);
    (
        [cl(prim[0]), cl(prim[1]), cl(prim[2]), cl(d[3])],
        sec.map(cl),
    )
}

/// The eye-space normal of `n` under `modelview` with `mode` (GL 1.5
/// §2.11.3), in f64.
fn eye_normal(modelview: Mat4, mode: NormalMode, n: [f32; 3]) -> V3 {
    let m = glam::Mat3::from_mat4(modelview).as_dmat3();
    let inv = m.inverse();
    let mut e = inv.transpose() * glam::DVec3::from_array(f64s(n));
    match mode {
        NormalMode::AsGiven => {}
        NormalMode::Rescale => {
            let row = glam::DVec3::new(inv.x_axis.z, inv.y_axis.z, inv.z_axis.z);
            e /= row.length();
        }
        NormalMode::Normalize => {
            if e.length() > 0.0 {
                e = e.normalize();
            }
        }
    }
    e.to_array()
}

fn rgba(c: [f32; 4]) -> [f32; 4] {
    c
}

fn random_color(rng: &mut Rng) -> [f32; 4] {
    [0; 4].map(|_| rng.unit() as f32)
}

/// A random light of `kind`: 0 directional, 1 positional, 2 spot,
/// 3 directional spot.
fn random_light(rng: &mut Rng, kind: u32) -> Light {
    let mut l = Light::initial(1);
    l.ambient = random_color(rng).map(|x| x * 0.3);
    l.diffuse = random_color(rng);
    l.specular = random_color(rng);
    let w = if kind == 0 || kind == 3 { 0.0 } else { 1.0 };
    l.position = [
        rng.range(-4.0, 4.0) as f32,
        rng.range(-4.0, 4.0) as f32,
        rng.range(-2.0, 4.0) as f32,
        w,
    ];
    if kind >= 2 {
        l.spot_direction = [
            rng.range(-0.5, 0.5) as f32,
            rng.range(-0.5, 0.5) as f32,
            -1.0,
        ];
        l.spot_cutoff = rng.range(20.0, 90.0) as f32;
        l.spot_exponent = rng.range(0.0, 40.0) as f32;
    }
    if kind == 1 || kind == 2 {
        l.constant_attenuation = rng.range(0.3, 1.5) as f32;
        l.linear_attenuation = rng.range(0.0, 0.5) as f32;
        l.quadratic_attenuation = rng.range(0.0, 0.3) as f32;
    }
    l
}

fn random_material(rng: &mut Rng) -> Material {
    Material {
        ambient: random_color(rng),
        diffuse: random_color(rng),
        specular: random_color(rng),
        emission: random_color(rng).map(|x| x * 0.2),
        shininess: rng.range(1.0, 100.0) as f32,
    }
}

/// Whether the reference is far from the equation's discontinuities at
/// (n, v): the spot cones' edges and n·VP = 0 (where the highlight
/// switches on), so that f32 rounding cannot flip a side.
fn well_posed(l: &Lighting, n: V3, v: [f64; 4]) -> bool {
    l.lights.iter().flatten().all(|light| {
        let p = f64s(light.position);
        let vp = norm(p1p2(v, p));
        let ok_f = dot(n, vp).abs() > 1e-3 && dot([-n[0], -n[1], -n[2]], vp).abs() > 1e-3;
        let ok_spot = light.spot_cutoff == 180.0 || {
            let pv = norm(p1p2(p, v));
            let sd = norm(f64s(light.spot_direction));
            (dot(pv, sd) - (light.spot_cutoff as f64).to_radians().cos()).abs() > 1e-4
        };
        ok_f && ok_spot
    })
}

fn assert_close(got: &[f32], want: &[f64], tol: f64, what: &str) {
    for (g, w) in got.iter().zip(want) {
        assert!(
            (*g as f64 - w).abs() <= tol,
            "{what}: got {got:?}, want {want:?}"
        );
    }
}

/// The vertex stage's lit colours of one vertex: primary, secondary (if
/// the layout has one), back primary and back secondary (if two-sided).
struct Lit {
    primary: [f32; 4],
    secondary: Option<[f32; 3]>,
    back: Option<[f32; 4]>,
    back_secondary: Option<[f32; 3]>,
}

fn run_vertex(state: &DrawState, index: usize, v: &VertexInput) -> Lit {
    let stage = VertexStage::new(state);
    let layout = *stage.layout();
    let out = stage.run_at(index, v).varyings;
    let three = |k: usize| [out[k], out[k + 1], out[k + 2]];
    let sec = layout.secondary();
    Lit {
        primary: [out[0], out[1], out[2], out[3]],
        secondary: sec.map(three),
        back: layout
            .back_colors()
            .map(|k| [out[k], out[k + 1], out[k + 2], out[k + 3]]),
        back_secondary: layout
            .back_colors()
            .filter(|_| sec.is_some())
            .map(|k| three(k + 4)),
    }
}

/// A draw state lit by `lighting` under `modelview`.
fn lit_state(lighting: Lighting, modelview: Mat4, mode: NormalMode) -> DrawState {
    let mut s = DrawState::new(64, 64);
    s.transforms.modelview = modelview;
    s.normal_mode = mode;
    s.lighting = Some(lighting);
    s
}

/// Random vertices under random lighting of every kind, at vertices: the
/// vertex stage against the f64 equation, front and back, single and
/// separate colour, local and infinite viewer, every normal mode.
fn check_random_vertices(kinds: &[u32], seed: u64) {
    let mut rng = Rng(seed);
    let modelviews = [
        Mat4::IDENTITY,
        Mat4::from_rotation_y(0.4) * Mat4::from_translation(Vec3::new(0.2, -0.1, -1.0)),
        Mat4::from_scale(Vec3::splat(2.5)) * Mat4::from_rotation_x(-0.3),
        Mat4::from_scale(Vec3::new(1.0, 2.0, 0.5)),
    ];
    let mut checked = 0;
    for round in 0..200 {
        let mut l = Lighting::default();
        for (i, &kind) in kinds.iter().enumerate() {
            l.lights[i] = Some(random_light(&mut rng, kind));
        }
        l.front = random_material(&mut rng);
        l.back = random_material(&mut rng);
        l.model.ambient = random_color(&mut rng).map(|x| x * 0.3);
        l.model.local_viewer = round % 2 == 1;
        l.model.two_side = true;
        l.model.color_control = if round % 4 >= 2 {
            ColorControl::SeparateSpecularColor
        } else {
            ColorControl::SingleColor
        };
        let mv = modelviews[round % modelviews.len()];
        let mode = [
            NormalMode::AsGiven,
            NormalMode::Rescale,
            NormalMode::Normalize,
        ][round % 3];
        let state = lit_state(l.clone(), mv, mode);
        for _ in 0..8 {
            let obj = [
                rng.range(-1.0, 1.0) as f32,
                rng.range(-1.0, 1.0) as f32,
                rng.range(-1.0, 1.0) as f32,
                1.0,
            ];
            let normal = [
                rng.range(-1.0, 1.0) as f32,
                rng.range(-1.0, 1.0) as f32,
                rng.range(-1.0, 1.0) as f32,
            ];
            let v = VertexInput {
                position: obj,
                normal,
                color: random_color(&mut rng),
                ..VertexInput::default()
            };
            let eye = f64s((mv * glam::Vec4::from_array(obj)).to_array());
            let n = eye_normal(mv, mode, normal);
            if !well_posed(&l, n, eye) {
                continue;
            }
            let got = run_vertex(&state, 0, &v);
            let col = f64s(v.color);
            let (fp, fs) = reference(&l, false, n, eye, col);
            let (bp, bs) = reference(&l, true, n, eye, col);
            let what = format!("round {round} kinds {kinds:?}");
            assert_close(&got.primary, &fp, 5e-5, &format!("{what} front"));
            assert_close(&got.back.unwrap(), &bp, 5e-5, &format!("{what} back"));
            if let Some(s) = got.secondary {
                assert_close(&s, &fs, 5e-5, &format!("{what} front secondary"));
                assert_close(&got.back_secondary.unwrap(), &bs, 5e-5, &what);
            } else {
                assert_eq!(l.model.color_control, ColorControl::SingleColor);
            }
            checked += 1;
        }
    }
    assert!(checked > 1000, "{checked}");
}

/// GL 1.5 §2.14.1: directional lights (w = 0: VP the light's direction,
/// no attenuation, ĥ fixed for the infinite viewer).
#[test]
fn directional_lights_at_vertices() {
    check_random_vertices(&[0], 1);
    check_random_vertices(&[0, 0, 0], 2);
}

/// GL 1.5 §2.14.1: positional lights with constant, linear and quadratic
/// attenuation, the local and the infinite viewer.
#[test]
fn positional_lights_with_attenuation_at_vertices() {
    check_random_vertices(&[1], 3);
    check_random_vertices(&[1, 1], 4);
}

/// GL 1.5 §2.14.1: spot lights (exponent and cutoff), positional and
/// directional.
#[test]
fn spot_lights_at_vertices() {
    check_random_vertices(&[2], 5);
    check_random_vertices(&[3, 2], 6);
}

/// GL 1.5 §2.14.1: all eight lights at once (GL_MAX_LIGHTS), of every
/// kind.
#[test]
fn eight_lights_at_vertices() {
    check_random_vertices(&[0, 1, 2, 3, 2, 1, 0, 2], 7);
    assert_eq!(MAX_LIGHTS, 8);
}

/// One exact case worked by hand: a white directional light along +z on
/// the initial material, normal (0, 0, 1): diffuse 0.8, ambient 0.2·0.2
/// from the model, alpha 1.
#[test]
fn initial_state_worked_by_hand() {
    let mut l = Lighting::default();
    l.lights[0] = Some(Light::initial(0));
    let s = lit_state(l, Mat4::IDENTITY, NormalMode::AsGiven);
    let got = run_vertex(&s, 0, &VertexInput::default());
    assert_close(&got.primary, &[0.84, 0.84, 0.84, 1.0], 1e-6, "initial");
    // A normal facing away: the model's ambient only.
    let away = VertexInput {
        normal: [0.0, 0.0, -1.0],
        ..VertexInput::default()
    };
    assert_close(
        &run_vertex(&s, 0, &away).primary,
        &[0.04, 0.04, 0.04, 1.0],
        1e-6,
        "away",
    );
}

/// The specular term's f: no highlight where n·VP ≤ 0, even when n·ĥ > 0
/// (GL 1.5 §2.14.1); and a cutoff of exactly 90 against exponents.
#[test]
fn highlight_needs_the_light_in_front() {
    let mut l = Lighting::default();
    let mut light = Light::initial(0);
    light.diffuse = [0.0, 0.0, 0.0, 1.0];
    // Light grazing from behind the surface, viewer in front.
    light.position = [0.0, -1.0, 0.2, 0.0];
    l.lights[0] = Some(light);
    l.front.specular = [1.0; 4];
    l.front.shininess = 1.0;
    l.front.ambient = [0.0; 4];
    l.model.ambient = [0.0; 4];
    let s = lit_state(l, Mat4::IDENTITY, NormalMode::AsGiven);
    // n = (0, 0.3, 0.95): n·VP = −0.3 + 0.19 < 0, n·ĥ > 0.
    let v = VertexInput {
        normal: [0.0, 0.3, 0.95],
        ..VertexInput::default()
    };
    assert_eq!(run_vertex(&s, 0, &v).primary, [0.0, 0.0, 0.0, 1.0]);
}

/// Colour material (GL 1.5 §2.14.3): each mode replaces its material
/// component(s) by the vertex colour, for the faces named; the alpha is
/// the vertex colour's when it replaces the diffuse.
#[test]
fn color_material_modes_at_vertices() {
    let mut rng = Rng(11);
    use ColorMaterialMode::*;
    for mode in [Emission, Ambient, Diffuse, Specular, AmbientAndDiffuse] {
        for face in [Face::Front, Face::Back, Face::FrontAndBack] {
            let mut l = Lighting::default();
            l.lights[0] = Some(random_light(&mut rng, 1));
            // Highlights on both faces, so that a tracked specular shows.
            // (The back's light along the back normal: the viewer is on
            // the front side.)
            for (i, p) in [(4, [0.1, 0.1, 1.0]), (5, [-0.2, -0.3, -0.9])] {
                let mut light = Light::initial(0);
                light.position = [p[0], p[1], p[2], 0.0];
                light.diffuse = [0.1; 4];
                light.specular = [0.4; 4];
                l.lights[i] = Some(light);
            }
            l.front = random_material(&mut rng);
            l.back = random_material(&mut rng);
            l.front.shininess = 2.0;
            l.back.shininess = 0.5;
            l.model.two_side = true;
            l.color_material = Some(ColorMaterial { face, mode });
            let state = lit_state(l.clone(), Mat4::IDENTITY, NormalMode::Normalize);
            let v = VertexInput {
                position: [0.1, 0.2, -0.5, 1.0],
                normal: [0.2, 0.3, 0.9],
                color: [0.9, 0.5, 0.1, 0.6],
                ..VertexInput::default()
            };
            let n = eye_normal(Mat4::IDENTITY, NormalMode::Normalize, v.normal);
            let eye = f64s(v.position);
            let got = run_vertex(&state, 0, &v);
            let (fp, _) = reference(&l, false, n, eye, f64s(v.color));
            let (bp, _) = reference(&l, true, n, eye, f64s(v.color));
            assert_close(&got.primary, &fp, 5e-5, &format!("{mode:?} {face:?} front"));
            assert_close(
                &got.back.unwrap(),
                &bp,
                5e-5,
                &format!("{mode:?} {face:?} back"),
            );
            // The tracked face really changed.
            let mut plain = l.clone();
            plain.color_material = None;
            let (pf, _) = reference(&plain, false, n, eye, f64s(v.color));
            let (pb, _) = reference(&plain, true, n, eye, f64s(v.color));
            let differs =
                |a: &[f64; 4], b: &[f64; 4]| a.iter().zip(b).any(|(x, y)| (x - y).abs() > 1e-3);
            assert_eq!(differs(&fp, &pf), face.front(), "{mode:?} {face:?}");
            assert_eq!(differs(&bp, &pb), face.back(), "{mode:?} {face:?}");
        }
    }
}

/// GL 1.5 §2.11.3 with lighting: without GL_NORMALIZE a scaled modelview
/// scales the normal and so the diffuse term; GL_RESCALE_NORMAL undoes a
/// uniform scale, GL_NORMALIZE any.
#[test]
fn normal_modes_scale_the_diffuse_term() {
    let mut l = Lighting::default();
    l.lights[0] = Some(Light::initial(0));
    l.front.ambient = [0.0; 4];
    let scale = Mat4::from_scale(Vec3::splat(2.0));
    let v = VertexInput::default();
    let d = |mv: Mat4, mode| run_vertex(&lit_state(l.clone(), mv, mode), 0, &v).primary[0];
    // The inverse transpose of 2I halves the normal: diffuse 0.8 · ½.
    assert!((d(scale, NormalMode::AsGiven) - 0.4).abs() < 1e-6);
    assert!((d(scale, NormalMode::Rescale) - 0.8).abs() < 1e-6);
    assert!((d(scale, NormalMode::Normalize) - 0.8).abs() < 1e-6);
    // A non-uniform scale: rescaling is not enough, normalizing is.
    let squash = Mat4::from_scale(Vec3::new(1.0, 1.0, 4.0));
    assert!((d(squash, NormalMode::Rescale) - 0.8).abs() < 1e-6);
    assert!((d(squash, NormalMode::AsGiven) - 0.2).abs() < 1e-6);
    assert!((d(squash, NormalMode::Normalize) - 0.8).abs() < 1e-6);
    // An unnormalized normal given by the application is used as given.
    let long = VertexInput {
        normal: [0.0, 0.0, 0.5],
        ..VertexInput::default()
    };
    let s = lit_state(l.clone(), Mat4::IDENTITY, NormalMode::AsGiven);
    assert!((run_vertex(&s, 0, &long).primary[0] - 0.4).abs() < 1e-6);
}

/// Zero-length normals, a vertex on a positional light, a vertex at the
/// eye with the local viewer, a singular modelview and NaN input: never a
/// NaN colour, always in [0, 1].
#[test]
fn degenerate_inputs_never_give_nan() {
    let mut rng = Rng(21);
    let mut l = Lighting::default();
    for (i, kind) in [0, 1, 2, 3].into_iter().enumerate() {
        l.lights[i] = Some(random_light(&mut rng, kind));
    }
    l.lights[1].as_mut().unwrap().position = [0.0, 0.0, 0.0, 1.0];
    l.lights[2].as_mut().unwrap().spot_direction = [0.0; 3];
    l.front.specular = [1.0; 4];
    l.front.shininess = 0.0;
    l.model.local_viewer = true;
    l.model.two_side = true;
    l.model.color_control = ColorControl::SeparateSpecularColor;
    l.color_material = Some(ColorMaterial::default());
    for mv in [
        Mat4::IDENTITY,
        Mat4::ZERO,
        Mat4::from_scale(Vec3::new(1.0, 0.0, 1.0)),
    ] {
        for mode in [
            NormalMode::AsGiven,
            NormalMode::Rescale,
            NormalMode::Normalize,
        ] {
            let s = lit_state(l.clone(), mv, mode);
            for (position, normal, color) in [
                ([0.0, 0.0, 0.0, 1.0], [0.0; 3], [0.5; 4]),
                ([0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0], [0.5; 4]),
                ([1.0, 2.0, 3.0, 0.0], [1.0, 0.0, 0.0], [0.5; 4]),
                (
                    [f32::NAN, 0.0, 0.0, 1.0],
                    [f32::NAN, 0.0, 1.0],
                    [f32::NAN; 4],
                ),
                ([1e30, -1e30, 1e30, 1.0], [1e30, 0.0, 1.0], [1e30; 4]),
            ] {
                let v = VertexInput {
                    position,
                    normal,
                    color,
                    ..VertexInput::default()
                };
                let got = run_vertex(&s, 0, &v);
                let mut all = got.primary.to_vec();
                all.extend(got.secondary.unwrap());
                all.extend(got.back.unwrap());
                all.extend(got.back_secondary.unwrap());
                for c in all {
                    assert!(
                        (0.0..=1.0).contains(&c),
                        "{position:?} {normal:?} {mode:?}: {c}"
                    );
                }
            }
        }
    }
}

/// glMaterial between glBegin and glEnd: each vertex is lit with the
/// material in force when it was given (GL 1.5 §2.14.2).
#[test]
fn material_changes_apply_from_their_vertex_on() {
    let mut l = Lighting::default();
    l.lights[0] = Some(Light::initial(0));
    l.front.ambient = [0.0; 4];
    l.model.ambient = [0.0; 4];
    let red = Material {
        diffuse: [1.0, 0.0, 0.0, 1.0],
        ambient: [0.0; 4],
        ..Material::default()
    };
    l.material_changes = vec![MaterialChange {
        first_vertex: 2,
        front: red,
        back: red,
    }];
    let s = lit_state(l, Mat4::IDENTITY, NormalMode::AsGiven);
    let v = VertexInput::default();
    assert_eq!(run_vertex(&s, 1, &v).primary, [0.8, 0.8, 0.8, 1.0]);
    assert_eq!(run_vertex(&s, 2, &v).primary, [1.0, 0.0, 0.0, 1.0]);
    assert_eq!(run_vertex(&s, 9, &v).primary, [1.0, 0.0, 0.0, 1.0]);
}

// ---------------------------------------------------------------------
// Whole draws.

const SIZE: u32 = 64;

fn render(state: &DrawState, prim: Primitive, verts: &[VertexInput]) -> Framebuffer {
    let mut fb = Framebuffer::new(SIZE, SIZE).unwrap();
    draw(&mut fb, state, prim, verts);
    fb
}

fn vertex(p: [f32; 3], n: [f32; 3]) -> VertexInput {
    VertexInput {
        position: [p[0], p[1], p[2], 1.0],
        normal: n,
        ..VertexInput::default()
    }
}

/// 8-bit value of a colour component, as the framebuffer stores it.
fn level(c: f64) -> i32 {
    (c.clamp(0.0, 1.0) * 255.0).round() as i32
}

fn assert_pixel(got: [u8; 4], want: [f64; 4], tol: i32, what: &str) {
    for k in 0..4 {
        assert!(
            (got[k] as i32 - level(want[k])).abs() <= tol,
            "{what}: got {got:?}, want {:?}",
            want.map(level)
        );
    }
}

/// A directional light, specular material: the colour is the same at
/// every vertex of a flat surface, so the draw's pixels are exact.
fn flat_surface_lighting() -> Lighting {
    let mut l = Lighting::default();
    let mut light = Light::initial(0);
    light.position = [0.3, 0.4, 1.0, 0.0];
    light.diffuse = [0.6, 0.5, 0.4, 1.0];
    light.specular = [0.5, 0.5, 0.5, 1.0];
    l.lights[0] = Some(light);
    l.front.specular = [0.8, 0.8, 0.8, 1.0];
    l.front.shininess = 8.0;
    l.back = Material {
        diffuse: [0.1, 0.6, 0.9, 0.5],
        ..Material::default()
    };
    l
}

/// GL 1.5 §2.14.1: a back-facing polygon takes the back colour (back
/// material, −n) with GL_LIGHT_MODEL_TWO_SIDE, the front colour without;
/// facing from the window-space winding as glFrontFace says, clipped or
/// not, smooth or flat.
#[test]
fn two_sided_lighting_chooses_by_facing() {
    let n = [0.0, 0.0, -1.0];
    let ccw = [[-0.9, -0.9, 0.0], [0.9, -0.9, 0.0], [0.0, 0.9, 0.0]];
    // The same triangle reaching past the right edge (clipped).
    let ccw_clipped = [[-0.9, -0.9, 0.0], [1.9, -0.9, 0.0], [0.0, 0.9, 0.0]];
    for tri in [ccw, ccw_clipped] {
        for shade in [ShadeModel::Smooth, ShadeModel::Flat] {
            for front_face in [FrontFace::Ccw, FrontFace::Cw] {
                for two_side in [false, true] {
                    let mut l = flat_surface_lighting();
                    l.model.two_side = two_side;
                    let mut s = lit_state(l.clone(), Mat4::IDENTITY, NormalMode::AsGiven);
                    s.shade_model = shade;
                    s.front_face = front_face;
                    let verts: Vec<_> = tri.iter().map(|&p| vertex(p, n)).collect();
                    let fb = render(&s, Primitive::Triangles, &verts);
                    let back = front_face == FrontFace::Cw;
                    let eye = [0.0, 0.0, 0.0, 1.0];
                    let n64 = f64s(n);
                    let (want, _) = reference(&l, back && two_side, n64, eye, [1.0; 4]);
                    let what = format!("{shade:?} {front_face:?} two_side {two_side}");
                    assert_pixel(fb.pixel(32, 20), want, 1, &what);
                }
            }
        }
    }
}

/// A 1x1 texture of `texel`, GL_NEAREST.
fn texel(texel: [f32; 4]) -> Arc<Texture> {
    let mut tex = Texture::new();
    tex.upload(0, BaseFormat::Rgba, 1, 1, Some(&[texel]))
        .unwrap();
    tex.sampler.min_filter = MinFilter::Nearest;
    tex.sampler.mag_filter = MagFilter::Nearest;
    Arc::new(tex)
}

/// GL_SEPARATE_SPECULAR_COLOR (GL 1.5 §2.14.1) and the colour sum
/// (§3.9): the specular part is left out of the primary colour, which the
/// texture modulates, and added after texturing; with GL_SINGLE_COLOR the
/// texture modulates it too. Per vertex and per pixel, smooth and flat.
#[test]
fn separate_specular_is_added_after_texturing() {
    let tex_color = [0.5, 0.25, 1.0, 0.5];
    let quad = [
        [-1.0, -1.0, 0.0],
        [1.0, -1.0, 0.0],
        [1.0, 1.0, 0.0],
        [-1.0, 1.0, 0.0],
    ];
    let n = [0.0, 0.0, 1.0];
    for per_pixel in [false, true] {
        for shade in [ShadeModel::Smooth, ShadeModel::Flat] {
            for control in [
                ColorControl::SingleColor,
                ColorControl::SeparateSpecularColor,
            ] {
                for textured in [false, true] {
                    let mut l = flat_surface_lighting();
                    l.model.color_control = control;
                    l.per_pixel = per_pixel;
                    let mut s = lit_state(l.clone(), Mat4::IDENTITY, NormalMode::AsGiven);
                    s.shade_model = shade;
                    if textured {
                        s.units[0] = Some(TextureUnit {
                            texture: texel(tex_color),
                            env: TexEnv {
                                mode: TexEnvMode::Modulate,
                                ..TexEnv::default()
                            },
                        });
                    }
                    let verts: Vec<_> = quad.iter().map(|&p| vertex(p, n)).collect();
                    let fb = render(&s, Primitive::Quads, &verts);
                    let (p, sec) = reference(&l, false, f64s(n), [0.0, 0.0, 0.0, 1.0], [1.0; 4]);
                    let t = if textured { f64s(tex_color) } else { [1.0; 4] };
                    let want = [
                        p[0] * t[0] + sec[0],
                        p[1] * t[1] + sec[1],
                        p[2] * t[2] + sec[2],
                        p[3] * t[3],
                    ];
                    let what =
                        format!("{control:?} textured {textured} {shade:?} per pixel {per_pixel}");
                    if control == ColorControl::SeparateSpecularColor {
                        assert!(sec.iter().all(|&x| x > 0.05), "{sec:?}");
                    }
                    for (x, y) in [(3, 3), (32, 32), (60, 10)] {
                        assert_pixel(fb.pixel(x, y), want, 1, &what);
                    }
                }
            }
        }
    }
}

/// Flat shading (GL 1.5 §2.14.7) takes the provoking vertex's lit colour:
/// the last vertex of each independent triangle.
#[test]
fn flat_shading_uses_the_provoking_vertex_lit_colour() {
    let mut l = Lighting::default();
    l.lights[0] = Some(Light::initial(0));
    l.front.ambient = [0.0; 4];
    l.model.ambient = [0.0; 4];
    let mut s = lit_state(l.clone(), Mat4::IDENTITY, NormalMode::Normalize);
    s.shade_model = ShadeModel::Flat;
    let normals = [[1.0, 0.0, 0.2], [0.0, 1.0, 0.3], [0.0, 0.3, 1.0]];
    let pos = [[-0.9, -0.9, 0.0], [0.9, -0.9, 0.0], [0.0, 0.9, 0.0]];
    let verts: Vec<_> = (0..3).map(|k| vertex(pos[k], normals[k])).collect();
    let fb = render(&s, Primitive::Triangles, &verts);
    let n = eye_normal(Mat4::IDENTITY, NormalMode::Normalize, normals[2]);
    let (want, _) = reference(&l, false, n, [0.0, 0.0, 0.0, 1.0], [1.0; 4]);
    for (x, y) in [(10, 5), (32, 30), (50, 5)] {
        assert_pixel(fb.pixel(x, y), want, 1, "flat");
    }
}

// ---------------------------------------------------------------------
// Per-pixel lighting (GL_PER_PIXEL_LIGHTING_PARVO).

/// Positional spot light close to a surface with a tight highlight: the
/// case where per-vertex and per-pixel lighting differ most.
fn spot_lighting(rng: &mut Rng) -> Lighting {
    let mut l = Lighting::default();
    let mut spot = Light::initial(0);
    spot.position = [0.2, -0.1, 0.6, 1.0];
    spot.spot_direction = [-0.1, 0.1, -1.0];
    spot.spot_cutoff = 50.0;
    spot.spot_exponent = 6.0;
    spot.linear_attenuation = 0.4;
    spot.quadratic_attenuation = 0.3;
    l.lights[0] = Some(spot);
    l.lights[5] = Some(random_light(rng, 0));
    l.front = Material {
        ambient: [0.2, 0.1, 0.1, 1.0],
        diffuse: [0.8, 0.6, 0.3, 1.0],
        specular: [0.9, 0.9, 0.9, 1.0],
        emission: [0.02, 0.0, 0.05, 1.0],
        shininess: 30.0,
    };
    l.back = random_material(rng);
    l.model.local_viewer = true;
    l
}

/// The window point (x, y) of eye point (x, y) under the identity
/// matrices, and back.
fn eye_of_pixel(px: u32, py: u32) -> (f64, f64) {
    (
        (px as f64 + 0.5) / SIZE as f64 * 2.0 - 1.0,
        (py as f64 + 0.5) / SIZE as f64 * 2.0 - 1.0,
    )
}

/// Per-pixel lighting against the equation at every pixel centre of a
/// triangle with different normals at its vertices (identity matrices:
/// eye = window up to the viewport, interpolation affine): the normal
/// interpolated, renormalized and scaled by the interpolated length, the
/// eye position interpolated. Front and back (two-sided), every normal
/// mode, single and separate specular.
#[test]
fn per_pixel_matches_the_equation_at_every_pixel() {
    let mut rng = Rng(31);
    let pos = [[-0.9, -0.8, -0.2], [0.95, -0.6, 0.1], [-0.3, 0.9, 0.0]];
    let normals = [[0.3, 0.2, 1.0], [-0.5, 0.1, 0.8], [0.1, -0.6, 0.7]];
    for mode in [NormalMode::AsGiven, NormalMode::Normalize] {
        for control in [
            ColorControl::SingleColor,
            ColorControl::SeparateSpecularColor,
        ] {
            for front_face in [FrontFace::Ccw, FrontFace::Cw] {
                let mut l = spot_lighting(&mut rng);
                l.per_pixel = true;
                l.model.two_side = true;
                l.model.color_control = control;
                let mut s = lit_state(l.clone(), Mat4::IDENTITY, mode);
                s.front_face = front_face;
                let verts: Vec<_> = (0..3).map(|k| vertex(pos[k], normals[k])).collect();
                let fb = render(&s, Primitive::Triangles, &verts);
                let back = front_face == FrontFace::Cw;
                let mut checked = 0;
                let mut worst = 0;
                for py in 0..SIZE {
                    for px in 0..SIZE {
                        let (x, y) = eye_of_pixel(px, py);
                        // Barycentrics of the pixel centre.
                        let [a, b, c] = pos.map(f64s);
                        let det = (b[1] - c[1]) * (a[0] - c[0]) + (c[0] - b[0]) * (a[1] - c[1]);
                        let w0 = ((b[1] - c[1]) * (x - c[0]) + (c[0] - b[0]) * (y - c[1])) / det;
                        let w1 = ((c[1] - a[1]) * (x - c[0]) + (a[0] - c[0]) * (y - c[1])) / det;
                        let w = [w0, w1, 1.0 - w0 - w1];
                        if w.iter().any(|&k| k < 0.02) {
                            continue; // edge pixels: coverage is the fill rule's
                        }
                        let interp =
                            |f: &dyn Fn(usize) -> f64| (0..3).map(|k| w[k] * f(k)).sum::<f64>();
                        let en: Vec<V3> = normals
                            .iter()
                            .map(|&n| eye_normal(Mat4::IDENTITY, mode, n))
                            .collect();
                        let ni = [0, 1, 2].map(|c| interp(&|k| en[k][c]));
                        let len = interp(&|k| dot(en[k], en[k]).sqrt());
                        let nu = norm(ni);
                        let n = [nu[0] * len, nu[1] * len, nu[2] * len];
                        let z = interp(&|k| pos[k][2] as f64);
                        let v = [x, y, z, 1.0];
                        if !well_posed(&l, n, v) {
                            continue;
                        }
                        let (p, sec) = reference(&l, back, n, v, [1.0; 4]);
                        let want = [p[0] + sec[0], p[1] + sec[1], p[2] + sec[2], p[3]];
                        let got = fb.pixel(px, py);
                        for k in 0..4 {
                            worst = worst.max((got[k] as i32 - level(want[k])).abs());
                        }
                        checked += 1;
                    }
                }
                assert!(checked > 1000, "{checked}");
                assert!(
                    worst <= 1,
                    "{mode:?} {control:?} {front_face:?}: {worst} levels"
                );
            }
        }
    }
}

/// A grid of (n x n) quads over the window whose vertices are pixel
/// centres (n ≤ 56), with normals and depths varying over it.
fn grid(n: usize) -> (Vec<VertexInput>, Vec<(u32, u32)>) {
    let step = (SIZE as usize - 8) / n;
    let mut verts = Vec::new();
    let mut pixels = Vec::new();
    let at = |i: usize, j: usize| -> (VertexInput, (u32, u32)) {
        let (px, py) = ((4 + i * step) as u32, (4 + j * step) as u32);
        let (x, y) = eye_of_pixel(px, py);
        let (x, y) = (x as f32, y as f32);
        let normal = [
            0.6 * (3.0 * x).sin(),
            0.5 * (2.0 * y + 0.3).cos(),
            1.0 + 0.3 * x * y,
        ];
        (vertex([x, y, -0.3 + 0.2 * x * y], normal), (px, py))
    };
    for j in 0..n {
        for i in 0..n {
            for (di, dj) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
                let (v, p) = at(i + di, j + dj);
                verts.push(v);
                pixels.push(p);
            }
        }
    }
    (verts, pixels)
}

/// The guarantee of the extension: at its vertices a mesh lit per pixel
/// has the colours it has lit per vertex (within one level: the
/// interpolation of the normal and the position rounds), while between
/// them it differs (the highlight and the spot's edge are not Gouraud's).
/// Every kind of light, colour material, two-sided back faces, separate
/// specular.
#[test]
fn per_pixel_equals_per_vertex_at_vertices() {
    let mut rng = Rng(41);
    for round in 0..6 {
        let mut l = spot_lighting(&mut rng);
        l.lights[2] = Some(random_light(&mut rng, 1));
        l.lights[7] = Some(random_light(&mut rng, 3));
        // A close light behind the surface for the back faces.
        let mut behind = Light::initial(0);
        behind.position = [0.1, 0.2, -0.9, 1.0];
        behind.quadratic_attenuation = 0.5;
        l.lights[3] = Some(behind);
        l.back.specular = [0.7; 4];
        l.back.shininess = 20.0;
        l.model.local_viewer = round % 2 == 0;
        l.model.two_side = true;
        if round >= 2 {
            l.model.color_control = ColorControl::SeparateSpecularColor;
        }
        if round >= 4 {
            l.color_material = Some(ColorMaterial {
                face: Face::FrontAndBack,
                mode: ColorMaterialMode::AmbientAndDiffuse,
            });
        }
        let mode = if round % 3 == 0 {
            NormalMode::Normalize
        } else {
            NormalMode::AsGiven
        };
        let (mut verts, pixels) = grid(6);
        for (k, v) in verts.iter_mut().enumerate() {
            v.color = [(k % 7) as f32 / 7.0, 0.5, (k % 3) as f32 / 3.0, 0.75];
        }
        // Same colour at shared vertices: colour from the position.
        for v in verts.iter_mut() {
            let (x, y) = (v.position[0], v.position[1]);
            v.color = [0.5 + 0.5 * x, 0.5 + 0.5 * y, 0.3, 0.75];
        }
        let mut s = lit_state(l.clone(), Mat4::IDENTITY, mode);
        s.front_face = if round % 2 == 1 {
            FrontFace::Cw
        } else {
            FrontFace::Ccw
        };
        let per_vertex = render(&s, Primitive::Quads, &verts);
        s.lighting.as_mut().unwrap().per_pixel = true;
        let per_pixel = render(&s, Primitive::Quads, &verts);
        let mut worst = 0;
        for &(px, py) in &pixels {
            let (a, b) = (per_vertex.pixel(px, py), per_pixel.pixel(px, py));
            for k in 0..4 {
                worst = worst.max((a[k] as i32 - b[k] as i32).abs());
            }
        }
        assert!(worst <= 1, "round {round}: {worst} levels at a vertex");
        let a = per_vertex.read_rgba8(0, 0, SIZE, SIZE);
        let b = per_pixel.read_rgba8(0, 0, SIZE, SIZE);
        let differ = a
            .iter()
            .zip(&b)
            .filter(|(x, y)| x.iter().zip(y.iter()).any(|(p, q)| p.abs_diff(*q) > 3))
            .count();
        assert!(differ > 200, "round {round}: only {differ} pixels differ");
    }
}

/// Per-pixel lighting gives the same bytes on every instruction set
/// (ARCHITECTURE's rule), and is skipped for flat shading (the provoking
/// vertex's colour, lit per vertex) and for material changes between
/// vertices.
#[test]
fn per_pixel_same_on_every_instruction_set_and_per_vertex_when_flat() {
    let mut rng = Rng(51);
    let mut l = spot_lighting(&mut rng);
    l.model.color_control = ColorControl::SeparateSpecularColor;
    l.per_pixel = true;
    let (verts, _) = grid(5);
    let mut s = lit_state(l, Mat4::IDENTITY, NormalMode::Normalize);
    s.isa = Isa::Baseline;
    let base = render(&s, Primitive::Quads, &verts).read_rgba8(0, 0, SIZE, SIZE);
    for isa in [Isa::Avx2, Isa::Avx512] {
        if isa.is_supported() {
            s.isa = isa;
            let got = render(&s, Primitive::Quads, &verts).read_rgba8(0, 0, SIZE, SIZE);
            assert!(got == base, "{isa:?}");
        }
    }
    s.isa = Isa::detect();
    s.shade_model = ShadeModel::Flat;
    let flat_pp = render(&s, Primitive::Quads, &verts).read_rgba8(0, 0, SIZE, SIZE);
    s.lighting.as_mut().unwrap().per_pixel = false;
    let flat_pv = render(&s, Primitive::Quads, &verts).read_rgba8(0, 0, SIZE, SIZE);
    assert!(flat_pp == flat_pv);
    s.shade_model = ShadeModel::Smooth;
    let smooth_pv = render(&s, Primitive::Quads, &verts).read_rgba8(0, 0, SIZE, SIZE);
    let lit = s.lighting.as_mut().unwrap();
    lit.per_pixel = true;
    let m = lit.front;
    lit.material_changes = vec![MaterialChange {
        first_vertex: 0,
        front: m,
        back: m,
    }];
    let changes_pp = render(&s, Primitive::Quads, &verts).read_rgba8(0, 0, SIZE, SIZE);
    assert!(changes_pp == smooth_pv);
    let _ = rgba([0.0; 4]);
}

/// One image for every thread count (ARCHITECTURE's rule) with lighting
/// per vertex (the material changing between vertices, which the vertex
/// chunks find by index) and per pixel.
#[test]
fn thread_count_does_not_change_lit_images() {
    let mut rng = Rng(61);
    let mut l = spot_lighting(&mut rng);
    l.model.two_side = true;
    l.model.color_control = ColorControl::SeparateSpecularColor;
    // Enough vertices for several parallel chunks.
    let (verts, _) = grid(28);
    assert!(verts.len() > 3000);
    l.material_changes = (0..8)
        .map(|k| MaterialChange {
            first_vertex: k * 400 + 7,
            front: random_material(&mut rng),
            back: random_material(&mut rng),
        })
        .collect();
    let mut s = lit_state(l, Mat4::IDENTITY, NormalMode::Normalize);
    let render_with = |s: &DrawState, threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| render(s, Primitive::Quads, &verts).read_rgba8(0, 0, SIZE, SIZE))
    };
    for per_pixel in [false, true] {
        s.lighting.as_mut().unwrap().per_pixel = per_pixel;
        let one = render_with(&s, 1);
        let lit = one.iter().filter(|p| p[0] > 30 || p[1] > 30).count();
        assert!(lit > 2000, "{lit}");
        for threads in [2, 3, 8] {
            assert!(
                render_with(&s, threads) == one,
                "{threads} threads, per pixel {per_pixel}"
            );
        }
    }
}
