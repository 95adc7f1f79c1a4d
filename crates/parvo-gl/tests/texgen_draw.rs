//! Texture-coordinate generation through real draws (GL 1.5 §2.11.4): for
//! each generation function the texel drawn at every pixel well inside a
//! triangle is the one that the coordinates generated at its vertices, by
//! the spec's formulas evaluated here in f64, pick once interpolated to the
//! pixel centre.
//!
//! The texture is 256 x 256 with texel (i, j) = (i, j, 0, 255), sampled
//! with GL_NEAREST and GL_REPLACE, so a pixel's red and green are
//! ⌊256 s⌋ and ⌊256 t⌋. The projection is orthographic (w = 1), so the
//! interpolation is linear in the window and the expected coordinate at a
//! pixel is the barycentric mix of the vertices' coordinates.

use glam::{DMat4, DVec3, DVec4, Mat4, Vec3};
use parvo::pipeline::{Primitive, TexEnvMode};
use parvo::texture::{BaseFormat, MagFilter, MinFilter, PixelFormat, PixelType, Wrap};
use parvo_gl::{
    Cap, Context, MatrixMode, TexEnvParam, TexGenCoord, TexGenFunction, TexGenParam, TexParam,
    TextureTarget,
};

const W: u32 = 64;
const H: u32 = 64;
/// The coordinate texture's side.
const N: usize = 256;
const T2D: TextureTarget = TextureTarget::Texture2D;
use TexGenCoord::{Q, R, S, T};

/// The projection every test draws with: x, y in [−2, 2] fill the window.
fn projection() -> DMat4 {
    DMat4::orthographic_rh_gl(-2.0, 2.0, -2.0, 2.0, 1.0, 20.0)
}

/// A context with the projection, and on `unit` the coordinate texture
/// (GL_NEAREST, GL_CLAMP_TO_EDGE, GL_REPLACE) enabled.
fn context(unit: usize) -> Context {
    let mut gl = Context::new(W, H).unwrap();
    gl.matrix_mode(MatrixMode::Projection).unwrap();
    gl.load_matrix(projection().as_mat4()).unwrap();
    gl.matrix_mode(MatrixMode::Modelview).unwrap();
    gl.active_texture(unit).unwrap();
    let texels: Vec<u8> = (0..N * N)
        .flat_map(|k| [(k % N) as u8, (k / N) as u8, 0, 255])
        .collect();
    gl.bind_texture(T2D, 1).unwrap();
    gl.tex_image_2d(
        T2D,
        0,
        BaseFormat::Rgba,
        N as i32,
        N as i32,
        0,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        Some(&texels),
    )
    .unwrap();
    for p in [
        TexParam::MinFilter(MinFilter::Nearest),
        TexParam::MagFilter(MagFilter::Nearest),
        TexParam::WrapS(Wrap::ClampToEdge),
        TexParam::WrapT(Wrap::ClampToEdge),
    ] {
        gl.tex_parameter(T2D, p).unwrap();
    }
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Replace)).unwrap();
    gl.enable(Cap::Texture2D).unwrap();
    gl
}

/// Sets `coord`'s function (and plane) and enables its generation.
fn generate(gl: &mut Context, coord: TexGenCoord, f: TexGenFunction, plane: Option<TexGenParam>) {
    gl.tex_gen(coord, TexGenParam::Mode(f)).unwrap();
    if let Some(p) = plane {
        gl.tex_gen(coord, p).unwrap();
    }
    gl.enable(Cap::TextureGen(coord)).unwrap();
}

/// One vertex: object position and normal.
#[derive(Clone, Copy)]
struct Vertex {
    pos: DVec3,
    normal: DVec3,
}

fn v(pos: [f64; 3], normal: [f64; 3]) -> Vertex {
    Vertex {
        pos: DVec3::from(pos),
        normal: DVec3::from(normal),
    }
}

/// Draws the triangle with each vertex's normal.
fn draw(gl: &mut Context, tri: &[Vertex; 3]) {
    gl.begin(Primitive::Triangles).unwrap();
    for v in tri {
        gl.normal3d(v.normal.x, v.normal.y, v.normal.z);
        gl.vertex3d(v.pos.x, v.pos.y, v.pos.z);
    }
    gl.end().unwrap();
    assert_eq!(gl.get_error(), None);
}

// The reference formulas of GL 1.5 §2.11.3–2.11.4, in f64.

fn dot4(p: [f64; 4], v: DVec4) -> f64 {
    DVec4::from(p).dot(v)
}

/// Equation 2.18: the eye plane stored for `p` given under `m`, p M⁻¹.
fn eye_plane(p: [f64; 4], m: DMat4) -> [f64; 4] {
    let inv = m.inverse();
    let p = DVec4::from(p);
    [
        inv.x_axis.dot(p),
        inv.y_axis.dot(p),
        inv.z_axis.dot(p),
        inv.w_axis.dot(p),
    ]
}

/// §2.11.3: the eye-space normal, n M⁻¹ (upper 3x3), unit length if
/// `normalize`.
fn eye_normal(n: DVec3, m: DMat4, normalize: bool) -> DVec3 {
    let inv = glam::DMat3::from_mat4(m).inverse();
    let e = inv.transpose() * n;
    if normalize {
        e.normalize()
    } else {
        e
    }
}

/// Equation 2.19: r = u − 2 n (n·u), u the unit vector to the vertex.
fn reflection(eye: DVec4, n: DVec3) -> DVec3 {
    let u = eye.truncate().normalize();
    u - 2.0 * n * n.dot(u)
}

/// Equation 2.20: the sphere-map (s, t) of a reflection vector.
fn sphere(r: DVec3) -> [f64; 2] {
    let m = 2.0 * (r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0)).sqrt();
    [r.x / m + 0.5, r.y / m + 0.5]
}

/// The window position of object point `p` under `modelview`.
fn window(p: DVec3, modelview: DMat4) -> [f64; 2] {
    let c = projection() * modelview * p.extend(1.0);
    let ndc = c / c.w;
    [
        (ndc.x + 1.0) / 2.0 * W as f64,
        (ndc.y + 1.0) / 2.0 * H as f64,
    ]
}

/// Checks every pixel well inside the triangle with window vertices `win`
/// whose vertices have texture coordinates `stq` (s, t, q after the
/// texture matrix): its red and green are ⌊256 s/q⌋, ⌊256 t/q⌋ of the
/// interpolated coordinates. Pixels within 2% of a texel edge are skipped.
/// Returns how many pixels were checked.
fn check(gl: &Context, win: [[f64; 2]; 3], stq: [[f64; 3]; 3]) -> usize {
    let [a, b, c] = win;
    let area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    let mut checked = 0;
    for y in 0..H {
        for x in 0..W {
            let p = [x as f64 + 0.5, y as f64 + 0.5];
            let edge = |u: [f64; 2], v: [f64; 2]| {
                ((v[0] - u[0]) * (p[1] - u[1]) - (p[0] - u[0]) * (v[1] - u[1])) / area
            };
            let l = [edge(b, c), edge(c, a), edge(a, b)];
            if l.iter().any(|&w| w < 0.05) {
                continue;
            }
            let mix = |k: usize| l[0] * stq[0][k] + l[1] * stq[1][k] + l[2] * stq[2][k];
            let (s, t) = (mix(0) / mix(2), mix(1) / mix(2));
            let (fs, ft) = (s * N as f64, t * N as f64);
            let near_edge = |f: f64| (f - f.round()).abs() < 0.02;
            if near_edge(fs) || near_edge(ft) {
                continue;
            }
            let texel = |f: f64| f.floor().clamp(0.0, (N - 1) as f64) as u8;
            let got = gl.framebuffer().pixel(x, y);
            assert_eq!(
                [got[0], got[1]],
                [texel(fs), texel(ft)],
                "pixel ({x}, {y}): s = {s}, t = {t}"
            );
            assert_eq!([got[2], got[3]], [0, 255]);
            checked += 1;
        }
    }
    checked
}

/// Asserts each vertex's s and t are well inside (0, 1) (the test's own
/// sanity: coordinates the texture can tell apart).
#[track_caller]
fn inside(stq: &[[f64; 3]; 3]) {
    for c in stq {
        for &x in &c[..2] {
            let x = x / c[2];
            assert!((0.03..0.97).contains(&x), "{stq:?}");
        }
    }
}

fn mat(m: DMat4) -> Mat4 {
    m.as_mat4()
}

/// GL 1.5 §2.11.4, GL_OBJECT_LINEAR: g = p · (x₀, y₀, z₀, w₀) in object
/// space, whatever the modelview.
#[test]
fn object_linear_matches_the_plane_in_object_space() {
    let mut gl = context(0);
    let mv = DMat4::from_translation(DVec3::new(0.2, -0.1, -5.0))
        * DMat4::from_axis_angle(DVec3::Z, 0.5);
    gl.load_matrix(mat(mv)).unwrap();
    let (ps, pt) = ([0.2, 0.1, 0.05, 0.5], [-0.1, 0.25, 0.3, 0.5]);
    generate(
        &mut gl,
        S,
        TexGenFunction::ObjectLinear,
        Some(TexGenParam::ObjectPlane(ps.map(|x| x as f32))),
    );
    generate(
        &mut gl,
        T,
        TexGenFunction::ObjectLinear,
        Some(TexGenParam::ObjectPlane(pt.map(|x| x as f32))),
    );
    let tri = [
        v([-1.2, -1.0, 0.3], [0.0, 0.0, 1.0]),
        v([1.3, -0.8, -0.2], [0.0, 0.0, 1.0]),
        v([0.1, 1.4, 0.0], [0.0, 0.0, 1.0]),
    ];
    draw(&mut gl, &tri);
    let stq = tri.map(|v| {
        let o = v.pos.extend(1.0);
        [dot4(ps, o), dot4(pt, o), 1.0]
    });
    inside(&stq);
    let n = check(&gl, tri.map(|v| window(v.pos, mv)), stq);
    assert!(n > 300, "{n} pixels checked");
}

/// GL 1.5 §2.11.4, GL_EYE_LINEAR and equation 2.18: the plane is fixed in
/// eye space by the modelview at glTexGen time; a later modelview moves
/// the geometry, not the plane.
#[test]
fn eye_linear_uses_the_plane_transformed_at_specification() {
    let mut gl = context(0);
    let m0 = DMat4::from_translation(DVec3::new(0.3, -0.2, -4.0))
        * DMat4::from_axis_angle(DVec3::new(0.3, 1.0, 0.2).normalize(), 0.4);
    gl.load_matrix(mat(m0)).unwrap();
    let (ps, pt) = ([0.2, 0.05, 0.0, 0.5], [0.0, 0.22, 0.01, 0.45]);
    generate(
        &mut gl,
        S,
        TexGenFunction::EyeLinear,
        Some(TexGenParam::EyePlane(ps.map(|x| x as f32))),
    );
    generate(
        &mut gl,
        T,
        TexGenFunction::EyeLinear,
        Some(TexGenParam::EyePlane(pt.map(|x| x as f32))),
    );
    let m1 = DMat4::from_translation(DVec3::new(0.0, 0.0, -5.0))
        * DMat4::from_axis_angle(DVec3::Z, -0.35);
    gl.load_matrix(mat(m1)).unwrap();
    let tri = [
        v([-1.3, -1.2, 0.0], [0.0, 0.0, 1.0]),
        v([1.4, -0.9, 0.5], [0.0, 0.0, 1.0]),
        v([-0.2, 1.5, -0.5], [0.0, 0.0, 1.0]),
    ];
    draw(&mut gl, &tri);
    let (es, et) = (eye_plane(ps, m0), eye_plane(pt, m0));
    let stq = tri.map(|v| {
        let e = m1 * v.pos.extend(1.0);
        [dot4(es, e), dot4(et, e), 1.0]
    });
    inside(&stq);
    let n = check(&gl, tri.map(|v| window(v.pos, m1)), stq);
    assert!(n > 300, "{n} pixels checked");
}

/// GL 1.5 §2.11.4 with q generated too: projective texturing, s/q and t/q
/// of the interpolated coordinates (§3.8.8).
#[test]
fn projective_object_linear_divides_by_q() {
    let mut gl = context(0);
    let mv = DMat4::from_translation(DVec3::new(0.0, 0.0, -5.0));
    gl.load_matrix(mat(mv)).unwrap();
    let (ps, pt, pq) = (
        [0.15, 0.0, 0.0, 0.4],
        [0.0, 0.15, 0.0, 0.4],
        [0.05, 0.25, 0.0, 1.0],
    );
    for (k, p) in [(S, ps), (T, pt), (Q, pq)] {
        let plane = TexGenParam::ObjectPlane(p.map(|x| x as f32));
        generate(&mut gl, k, TexGenFunction::ObjectLinear, Some(plane));
    }
    let tri = [
        v([-1.5, -1.5, 0.0], [0.0, 0.0, 1.0]),
        v([1.5, -1.3, 0.0], [0.0, 0.0, 1.0]),
        v([0.0, 1.6, 0.0], [0.0, 0.0, 1.0]),
    ];
    draw(&mut gl, &tri);
    let stq = tri.map(|v| {
        let o = v.pos.extend(1.0);
        [dot4(ps, o), dot4(pt, o), dot4(pq, o)]
    });
    inside(&stq);
    // q really varies, so the divide matters.
    assert!((stq[0][2] - stq[2][2]).abs() > 0.5);
    let n = check(&gl, tri.map(|v| window(v.pos, mv)), stq);
    assert!(n > 300, "{n} pixels checked");
}

/// A triangle facing the eye with tilted unit normals.
fn tilted(scale: f64) -> [Vertex; 3] {
    let n = |x: f64, y: f64| DVec3::new(x, y, 1.0).normalize().to_array();
    [
        v([-1.4 * scale, -1.2 * scale, 0.0], n(0.3, 0.1)),
        v([1.5 * scale, -scale, 0.0], n(-0.25, 0.3)),
        v([0.1 * scale, 1.5 * scale, 0.0], n(0.1, -0.4)),
    ]
}

/// The sphere-map (s, t, 1) of each vertex under `mv`.
fn sphere_coords(tri: &[Vertex; 3], mv: DMat4, normalize: bool) -> [[f64; 3]; 3] {
    tri.map(|v| {
        let e = mv * v.pos.extend(1.0);
        let [s, t] = sphere(reflection(e, eye_normal(v.normal, mv, normalize)));
        [s, t, 1.0]
    })
}

/// GL 1.5 §2.11.4, GL_SPHERE_MAP: equations 2.19 and 2.20 on the
/// eye-space position and normal.
#[test]
fn sphere_map_matches_equations_2_19_and_2_20() {
    let mut gl = context(0);
    let mv =
        DMat4::from_translation(DVec3::new(0.1, 0.0, -5.0)) * DMat4::from_axis_angle(DVec3::Y, 0.2);
    gl.load_matrix(mat(mv)).unwrap();
    generate(&mut gl, S, TexGenFunction::SphereMap, None);
    generate(&mut gl, T, TexGenFunction::SphereMap, None);
    let tri = tilted(1.0);
    draw(&mut gl, &tri);
    let stq = sphere_coords(&tri, mv, false);
    inside(&stq);
    let n = check(&gl, tri.map(|v| window(v.pos, mv)), stq);
    assert!(n > 300, "{n} pixels checked");
}

/// GL 1.5 §2.11.3: a scaled modelview scales the eye-space normal unless
/// GL_NORMALIZE (or, for a uniform scale, GL_RESCALE_NORMAL) is on, and
/// the sphere map sees the difference.
#[test]
fn sphere_map_with_and_without_normalize_under_a_scaled_modelview() {
    let mv =
        DMat4::from_translation(DVec3::new(0.0, 0.0, -5.0)) * DMat4::from_scale(DVec3::splat(0.5));
    let tri = tilted(2.0);
    let win = tri.map(|v| window(v.pos, mv));
    let raw = sphere_coords(&tri, mv, false);
    let unit = sphere_coords(&tri, mv, true);
    inside(&raw);
    inside(&unit);
    // The two differ by many texels at some vertex.
    let apart = (0..3).any(|k| (raw[k][0] - unit[k][0]).abs() * N as f64 > 8.0);
    assert!(apart, "{raw:?} {unit:?}");
    for (caps, want) in [
        (&[][..], raw),
        (&[Cap::Normalize][..], unit),
        (&[Cap::RescaleNormal][..], unit),
        (&[Cap::Normalize, Cap::RescaleNormal][..], unit),
    ] {
        let mut gl = context(0);
        gl.load_matrix(mat(mv)).unwrap();
        for &c in caps {
            gl.enable(c).unwrap();
        }
        generate(&mut gl, S, TexGenFunction::SphereMap, None);
        generate(&mut gl, T, TexGenFunction::SphereMap, None);
        draw(&mut gl, &tri);
        let n = check(&gl, win, want);
        assert!(n > 300, "{caps:?}: {n} pixels checked");
    }
}

/// The texture matrix taking (x, y, z) in [−1, 1] to s = (a + 1)/2 and
/// t = (b + 1)/2 for the components a, b picked by `pick` (0, 1, 2 = s, t, r).
fn pick_two(pick: [usize; 2]) -> Mat4 {
    let mut cols = [[0.0f32; 4]; 4];
    cols[pick[0]][0] = 0.5;
    cols[pick[1]][1] = 0.5;
    cols[3] = [0.5, 0.5, 0.0, 1.0];
    Mat4::from_cols_array_2d(&cols)
}

/// Draws `tri` under `mv` with s, t, r generated by `f` and checks each of
/// the pairs (s, t) and (s, r) through the texture matrix against
/// `expected` (the generated vector per vertex).
fn check_vector_mode(
    f: TexGenFunction,
    mv: DMat4,
    tri: [Vertex; 3],
    expected: impl Fn(&Vertex) -> DVec3,
) {
    for pick in [[0, 1], [0, 2], [2, 1]] {
        let mut gl = context(0);
        gl.matrix_mode(MatrixMode::Texture).unwrap();
        gl.load_matrix(pick_two(pick)).unwrap();
        gl.matrix_mode(MatrixMode::Modelview).unwrap();
        gl.load_matrix(mat(mv)).unwrap();
        for k in [S, T, R] {
            generate(&mut gl, k, f, None);
        }
        draw(&mut gl, &tri);
        let stq = tri.each_ref().map(|v| {
            let g = expected(v).to_array();
            [(g[pick[0]] + 1.0) / 2.0, (g[pick[1]] + 1.0) / 2.0, 1.0]
        });
        inside(&stq);
        let n = check(&gl, tri.map(|v| window(v.pos, mv)), stq);
        assert!(n > 300, "{f:?} {pick:?}: {n} pixels checked");
    }
}

/// GL 1.3 §2.10.4 (GL 1.5 §2.11.4), GL_REFLECTION_MAP: s, t, r are the
/// eye-space reflection vector of equation 2.19.
#[test]
fn reflection_map_gives_the_reflection_vector() {
    let mv =
        DMat4::from_translation(DVec3::new(0.0, 0.1, -3.0)) * DMat4::from_axis_angle(DVec3::X, 0.3);
    // Normals tilted by about 30°, so that r leaves the eye axis and every
    // component stays inside (−1, 1).
    let n = |x: f64, y: f64| DVec3::new(x, y, 1.0).normalize().to_array();
    let tri = [
        v([-1.2, -1.2, 0.0], n(0.5, 0.2)),
        v([1.3, -1.0, 0.0], n(-0.4, 0.4)),
        v([0.0, 1.3, 0.0], n(0.1, -0.5)),
    ];
    check_vector_mode(TexGenFunction::ReflectionMap, mv, tri, |v| {
        let e = mv * v.pos.extend(1.0);
        reflection(e, eye_normal(v.normal, mv, false))
    });
}

/// GL 1.5 §2.11.4, GL_NORMAL_MAP: s, t, r are the eye-space normal.
#[test]
fn normal_map_gives_the_eye_space_normal() {
    let mv = DMat4::from_translation(DVec3::new(0.0, 0.0, -5.0))
        * DMat4::from_axis_angle(DVec3::new(1.0, 1.0, 0.0).normalize(), 0.3);
    let n = |x: f64, y: f64, z: f64| DVec3::new(x, y, z).normalize().to_array();
    let tri = [
        v([-1.2, -1.2, 0.0], n(0.6, 0.2, 0.5)),
        v([1.3, -1.0, 0.0], n(-0.5, 0.4, -0.2)),
        v([0.0, 1.3, 0.0], n(0.1, -0.6, 0.5)),
    ];
    check_vector_mode(TexGenFunction::NormalMap, mv, tri, |v| {
        eye_normal(v.normal, mv, false)
    });
}

/// GL 1.5 §2.11.4 has no error for a non-finite plane: it is stored, and
/// the draw samples real texels (the sampler takes NaN and ±∞ coordinates
/// to texels inside the image) without a panic.
#[test]
fn nan_and_infinite_planes_draw_without_panic() {
    let mut gl = context(0);
    gl.load_matrix(mat(DMat4::from_translation(DVec3::new(0.0, 0.0, -5.0))))
        .unwrap();
    let planes = [
        (S, [f32::NAN, 0.0, 0.0, 0.5]),
        (T, [0.0, f32::INFINITY, 0.0, 0.5]),
        (Q, [0.0, 0.0, 0.0, f32::NEG_INFINITY]),
    ];
    for (k, p) in planes {
        generate(
            &mut gl,
            k,
            TexGenFunction::ObjectLinear,
            Some(TexGenParam::ObjectPlane(p)),
        );
    }
    assert!(gl.get_tex_gen(S).unwrap().object_plane[0].is_nan());
    gl.tex_gen(T, TexGenParam::EyePlane([f32::NAN; 4])).unwrap();
    generate(
        &mut gl,
        R,
        TexGenFunction::EyeLinear,
        Some(TexGenParam::EyePlane([f32::INFINITY, 0.0, 0.0, 1.0])),
    );
    draw(&mut gl, &tilted(1.0));
    let px = gl.framebuffer().pixel(W / 2, H / 2);
    assert_eq!([px[2], px[3]], [0, 255], "a texel of the texture: {px:?}");
    // With q = 0 at every vertex, s/q is ±∞ or NaN.
    gl.tex_gen(Q, TexGenParam::ObjectPlane([0.0; 4])).unwrap();
    draw(&mut gl, &tilted(1.0));
    let px = gl.framebuffer().pixel(W / 2, H / 2);
    assert_eq!([px[2], px[3]], [0, 255], "{px:?}");
    // Keep the modelview in use (a GL_EYE_PLANE given under a singular
    // modelview is stored as given).
    gl.load_matrix(Mat4::from_scale(Vec3::ZERO)).unwrap();
    gl.tex_gen(S, TexGenParam::EyePlane([1.0, 2.0, 3.0, 4.0]))
        .unwrap();
    assert_eq!(gl.get_tex_gen(S).unwrap().eye_plane, [1.0, 2.0, 3.0, 4.0]);
}

/// GL 1.5 §2.11.4 and §3.8.14: generation belongs to the active unit; a
/// draw on unit 5 generates with unit 5's state while unit 0, with its
/// own (different) generation, has texturing off.
#[test]
fn generation_is_per_unit() {
    let mut gl = context(5);
    let mv = DMat4::from_translation(DVec3::new(0.0, 0.0, -5.0));
    gl.load_matrix(mat(mv)).unwrap();
    let (ps, pt) = ([0.2, 0.0, 0.0, 0.5], [0.0, 0.2, 0.0, 0.5]);
    generate(
        &mut gl,
        S,
        TexGenFunction::ObjectLinear,
        Some(TexGenParam::ObjectPlane(ps.map(|x| x as f32))),
    );
    generate(
        &mut gl,
        T,
        TexGenFunction::ObjectLinear,
        Some(TexGenParam::ObjectPlane(pt.map(|x| x as f32))),
    );
    gl.active_texture(0).unwrap();
    generate(&mut gl, S, TexGenFunction::SphereMap, None);
    assert!(!gl.is_enabled(Cap::Texture2D).unwrap());
    assert!(gl.is_enabled(Cap::TextureGen(S)).unwrap());
    assert!(!gl.is_enabled(Cap::TextureGen(T)).unwrap());
    let tri = tilted(1.0);
    draw(&mut gl, &tri);
    let stq = tri.map(|v| {
        let o = v.pos.extend(1.0);
        [dot4(ps, o), dot4(pt, o), 1.0]
    });
    inside(&stq);
    let n = check(&gl, tri.map(|v| window(v.pos, mv)), stq);
    assert!(n > 300, "{n} pixels checked");
}
