//! Cube maps through the Rust `Context` (ARB_texture_cube_map, GL 1.5
//! §3.8.6, §3.8.8, §3.8.10, §3.8.12, §3.8.15; ARB_seamless_cube_map):
//! targets and errors, completeness, the unit's target precedence,
//! GL_REFLECTION_MAP and GL_NORMAL_MAP texgen driving a cube map, λ on a
//! face against its closed form, the seamless option at an edge, mipmap
//! generation and gluBuild2DMipmaps per face.

use glam::{DMat3, DMat4, DVec3};
use parvo::pipeline::{Primitive, TexEnvMode};
use parvo::texture::{BaseFormat, MagFilter, MinFilter, PixelFormat, PixelType, Wrap};
use parvo_gl::{
    glu, Cap, ClearMask, Context, CubeFace, GlError, MatrixMode, TexEnvParam, TexGenCoord,
    TexGenFunction, TexGenParam, TexParam, TextureTarget,
};

const CUBE: TextureTarget = TextureTarget::CubeMap;
const T2D: TextureTarget = TextureTarget::Texture2D;

fn face(f: CubeFace) -> TextureTarget {
    TextureTarget::CubeMapFace(f)
}

/// The colour of face `k` of the flat cube maps below.
const FACE_RGB: [[u8; 3]; 6] = [
    [230, 40, 40],
    [40, 200, 200],
    [60, 220, 60],
    [200, 60, 200],
    [50, 70, 240],
    [240, 210, 40],
];

/// Specifies level `level` of face `f` of the bound cube map as `n` x `n`
/// texels of `rgb`.
fn flat_face(
    gl: &mut Context,
    f: CubeFace,
    level: i32,
    n: i32,
    rgb: [u8; 3],
) -> Result<(), GlError> {
    let data: Vec<u8> = (0..n * n)
        .flat_map(|_| [rgb[0], rgb[1], rgb[2], 255])
        .collect();
    gl.tex_image_2d(
        face(f),
        level,
        BaseFormat::Rgba,
        n,
        n,
        0,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        Some(&data),
    )
}

/// A context whose projection maps x, y in [−2, 2] to the window, with
/// cube map 1 bound and enabled on unit 0: each face flat [`FACE_RGB`],
/// `n` x `n`, GL_NEAREST, GL_REPLACE.
fn flat_cube_context(size: u32, n: i32) -> Context {
    let mut gl = Context::new(size, size).unwrap();
    gl.matrix_mode(MatrixMode::Projection).unwrap();
    gl.ortho(-2.0, 2.0, -2.0, 2.0, 1.0, 20.0).unwrap();
    gl.matrix_mode(MatrixMode::Modelview).unwrap();
    gl.bind_texture(CUBE, 1).unwrap();
    for f in CubeFace::ALL {
        flat_face(&mut gl, f, 0, n, FACE_RGB[f.index()]).unwrap();
    }
    for p in [
        TexParam::MinFilter(MinFilter::Nearest),
        TexParam::MagFilter(MagFilter::Nearest),
        TexParam::WrapS(Wrap::ClampToEdge),
        TexParam::WrapT(Wrap::ClampToEdge),
    ] {
        gl.tex_parameter(CUBE, p).unwrap();
    }
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Replace)).unwrap();
    gl.enable(Cap::TextureCubeMap).unwrap();
    gl
}

/// Table 3.19 in f64: the face of direction `d` and its (s, t), and how
/// far `d` is from a tie (the major magnitude's relative lead).
fn table_3_19(d: DVec3) -> (usize, f64, f64, f64) {
    let a = d.abs();
    let (k, ma) = if a.x >= a.y && a.x >= a.z {
        (0, a.x)
    } else if a.y >= a.z {
        (1, a.y)
    } else {
        (2, a.z)
    };
    let neg = d[k] < 0.0;
    let (sc, tc) = match (k, neg) {
        (0, false) => (-d.z, -d.y),
        (0, true) => (d.z, -d.y),
        (1, false) => (d.x, d.z),
        (1, true) => (d.x, -d.z),
        (2, false) => (d.x, -d.y),
        _ => (-d.x, -d.y),
    };
    let mut others = [a.x, a.y, a.z];
    others[k] = 0.0;
    let lead = (ma - others[0].max(others[1]).max(others[2])) / ma;
    (
        2 * k + neg as usize,
        (sc / ma + 1.0) / 2.0,
        (tc / ma + 1.0) / 2.0,
        lead,
    )
}

/// GL_INVALID_ENUM for a face target where only GL_TEXTURE_CUBE_MAP is
/// allowed and the reverse; GL_INVALID_OPERATION for binding a name to the
/// other target than the one its first bind fixed; GL_INVALID_VALUE for a
/// face image that is not square; names, deletion and the default objects
/// (ARB_texture_cube_map, GL 1.5 §3.8.1, §3.8.12).
#[test]
fn targets_and_errors() {
    let mut gl = Context::new(8, 8).unwrap();
    let px = PixelFormat::Rgba;
    let ub = PixelType::UnsignedByte;
    // Object targets only for glBindTexture, glTexParameter, glGenerateMipmap.
    let f = face(CubeFace::PositiveY);
    assert_eq!(gl.bind_texture(f, 1), Err(GlError::InvalidEnum));
    assert_eq!(
        gl.tex_parameter(f, TexParam::MinFilter(MinFilter::Linear)),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(gl.generate_mipmap(f), Err(GlError::InvalidEnum));
    // Image targets only for glTexImage2D and glTexSubImage2D.
    assert_eq!(
        gl.tex_image_2d(CUBE, 0, BaseFormat::Rgb, 2, 2, 0, px, ub, None),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        gl.tex_sub_image_2d(CUBE, 0, 0, 0, 1, 1, px, ub, &[0; 4]),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(gl.get_error(), Some(GlError::InvalidEnum));
    // The default cube map (name 0) takes face images.
    gl.tex_image_2d(f, 0, BaseFormat::Rgb, 2, 2, 0, px, ub, None)
        .unwrap();
    assert_eq!(
        gl.bound_cube_map()
            .unwrap()
            .face(CubeFace::PositiveY)
            .unwrap()
            .level(0)
            .unwrap()
            .width(),
        2
    );
    // Non-square faces, and the image left as it was.
    assert_eq!(
        gl.tex_image_2d(f, 0, BaseFormat::Rgb, 4, 2, 0, px, ub, None),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        gl.tex_image_2d(f, 1, BaseFormat::Rgb, 1, 2, 0, px, ub, None),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        gl.bound_cube_map()
            .unwrap()
            .face(CubeFace::PositiveY)
            .unwrap()
            .level(0)
            .unwrap()
            .width(),
        2
    );
    // Sub-images: of defined levels only, inside them.
    gl.tex_sub_image_2d(f, 0, 1, 1, 1, 1, px, ub, &[9; 4])
        .unwrap();
    assert_eq!(
        gl.tex_sub_image_2d(f, 1, 0, 0, 1, 1, px, ub, &[9; 4]),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        gl.tex_sub_image_2d(f, 0, 2, 0, 1, 1, px, ub, &[9; 4]),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        gl.bound_cube_map()
            .unwrap()
            .face(CubeFace::PositiveY)
            .unwrap()
            .level(0)
            .unwrap()
            .texels()[3],
        [9, 9, 9, 255]
    );
    // The 2D default texture is another object.
    assert!(gl.bound_texture().unwrap().level(0).is_none());
    // A name's target is fixed by its first bind.
    gl.bind_texture(T2D, 5).unwrap();
    assert_eq!(gl.bind_texture(CUBE, 5), Err(GlError::InvalidOperation));
    gl.bind_texture(CUBE, 6).unwrap();
    assert_eq!(gl.bind_texture(T2D, 6), Err(GlError::InvalidOperation));
    assert_eq!(gl.state().units[0].binding, 5);
    assert_eq!(gl.state().units[0].cube_binding, 6);
    gl.bind_texture(T2D, 0).unwrap();
    gl.bind_texture(CUBE, 0).unwrap();
    gl.bind_texture(CUBE, 6).unwrap();
    assert!(gl.is_texture(6).unwrap() && gl.is_texture(5).unwrap());
    // glTexParameter on the cube map, not the 2D texture.
    gl.tex_parameter(CUBE, TexParam::MinFilter(MinFilter::Linear))
        .unwrap();
    assert_eq!(
        gl.bound_cube_map().unwrap().sampler.min_filter,
        MinFilter::Linear
    );
    assert_eq!(
        gl.bound_texture().unwrap().sampler.min_filter,
        MinFilter::NearestMipmapLinear
    );
    // glGenTextures skips names in use as cube maps.
    let names = gl.gen_textures(8).unwrap();
    assert!(!names.contains(&6) && !names.contains(&5));
    // Deleting a bound cube map reverts the unit to the default one.
    gl.delete_textures(&[6]).unwrap();
    assert_eq!(gl.state().units[0].cube_binding, 0);
    assert!(!gl.is_texture(6).unwrap());
    // Name 6 is free again, for either target.
    gl.bind_texture(T2D, 6).unwrap();
    // glGenerateMipmap on a cube map whose faces are not cube complete.
    while gl.get_error().is_some() {}
    gl.bind_texture(CUBE, 7).unwrap();
    gl.tex_image_2d(f, 0, BaseFormat::Rgb, 2, 2, 0, px, ub, None)
        .unwrap();
    assert_eq!(gl.generate_mipmap(CUBE), Err(GlError::InvalidOperation));
    assert_eq!(gl.get_error(), Some(GlError::InvalidOperation));
    assert_eq!(gl.get_error(), None);
}

/// Draws the window-filling quad with texture coordinates `dirs` (s, t, r)
/// at the corners, bottom left first, under the [−2, 2] projection.
fn quad(gl: &mut Context, dirs: [[f64; 3]; 4]) {
    let corners = [[-2.0, -2.0], [2.0, -2.0], [2.0, 2.0], [-2.0, 2.0]];
    gl.begin(Primitive::Quads).unwrap();
    for (c, d) in corners.iter().zip(dirs) {
        gl.tex_coord4d(d[0], d[1], d[2], 1.0);
        gl.vertex3d(c[0], c[1], -5.0);
    }
    gl.end().unwrap();
}

/// GL 1.5 §3.8.15: on one unit, GL_TEXTURE_CUBE_MAP enabled wins over
/// GL_TEXTURE_2D; §3.8.10: an incomplete cube map turns texturing off on
/// its unit (the 2D texture is not used instead).
#[test]
fn cube_map_wins_over_2d_and_incomplete_means_off() {
    let mut gl = flat_cube_context(16, 2);
    // A grey 2D texture on the same unit, enabled too.
    gl.bind_texture(T2D, 2).unwrap();
    gl.tex_image_2d(
        T2D,
        0,
        BaseFormat::Luminance,
        1,
        1,
        0,
        PixelFormat::Luminance,
        PixelType::UnsignedByte,
        Some(&[128]),
    )
    .unwrap();
    gl.tex_parameter(T2D, TexParam::MinFilter(MinFilter::Nearest))
        .unwrap();
    gl.enable(Cap::Texture2D).unwrap();
    let at = |gl: &mut Context| {
        gl.clear(ClearMask::COLOR).unwrap();
        quad(gl, [[0.1, 0.1, 1.0]; 4]);
        gl.framebuffer().pixel(8, 8)
    };
    let z = FACE_RGB[CubeFace::PositiveZ.index()];
    assert_eq!(at(&mut gl), [z[0], z[1], z[2], 255]);
    assert!(gl.is_enabled(Cap::TextureCubeMap).unwrap());
    gl.disable(Cap::TextureCubeMap).unwrap();
    assert_eq!(at(&mut gl), [128, 128, 128, 255]);
    gl.enable(Cap::TextureCubeMap).unwrap();
    // A mipmap min filter without the levels: incomplete, texturing off.
    gl.tex_parameter(CUBE, TexParam::MinFilter(MinFilter::LinearMipmapLinear))
        .unwrap();
    assert_eq!(at(&mut gl), [255, 255, 255, 255]);
    // A face of another size: incomplete whatever the filter.
    gl.tex_parameter(CUBE, TexParam::MinFilter(MinFilter::Nearest))
        .unwrap();
    assert_eq!(at(&mut gl), [z[0], z[1], z[2], 255]);
    flat_face(&mut gl, CubeFace::NegativeX, 0, 4, [0, 0, 0]).unwrap();
    assert_eq!(at(&mut gl), [255, 255, 255, 255]);
    // Another unit's cube map enable is its own.
    gl.active_texture(1).unwrap();
    assert!(!gl.is_enabled(Cap::TextureCubeMap).unwrap());
}

/// One vertex of a tessellated sphere: object position and normal.
type Vertex = (DVec3, DVec3);

/// The front half (z ≥ 0) of a sphere of radius `r`, as triangles.
fn front_hemisphere(r: f64, rings: usize, segments: usize) -> Vec<[Vertex; 3]> {
    let point = |i: usize, j: usize| {
        // Polar angle from +z, azimuth around it.
        let theta = std::f64::consts::FRAC_PI_2 * i as f64 / rings as f64;
        let phi = std::f64::consts::TAU * j as f64 / segments as f64;
        let n = DVec3::new(
            theta.sin() * phi.cos(),
            theta.sin() * phi.sin(),
            theta.cos(),
        );
        (n * r, n)
    };
    let mut tris = Vec::new();
    for i in 0..rings {
        for j in 0..segments {
            let (a, b, c, d) = (
                point(i, j),
                point(i + 1, j),
                point(i + 1, j + 1),
                point(i, j + 1),
            );
            if i > 0 {
                tris.push([a, b, d]);
            }
            tris.push([b, c, d]);
        }
    }
    tris
}

/// GL 1.5 §2.11.4 driving §3.8.6: GL_REFLECTION_MAP and GL_NORMAL_MAP on
/// s, t, r into a cube map of six flat colours. The formula's vectors are
/// computed per vertex in f64 (r = u − 2n(n·u) with u the unit eye
/// vector, and the eye normal), interpolated to each pixel centre (the
/// projection is orthographic, so linearly in the window), and the pixel
/// shows the face table 3.19 selects for that direction.
#[test]
fn reflection_and_normal_map_texgen_select_the_faces() {
    for mode in [TexGenFunction::ReflectionMap, TexGenFunction::NormalMap] {
        let size = 128u32;
        let mut gl = flat_cube_context(size, 4);
        let mv = DMat4::from_translation(DVec3::new(0.1, -0.05, -6.0))
            * DMat4::from_axis_angle(DVec3::new(1.0, 0.4, 0.2).normalize(), 0.7);
        gl.load_matrix(mv.as_mat4()).unwrap();
        gl.enable(Cap::Normalize).unwrap();
        for c in [TexGenCoord::S, TexGenCoord::T, TexGenCoord::R] {
            gl.tex_gen(c, TexGenParam::Mode(mode)).unwrap();
            gl.enable(Cap::TextureGen(c)).unwrap();
        }
        gl.clear(ClearMask::COLOR).unwrap();
        // The hemisphere facing the eye after the rotation: tessellate the
        // whole sphere's front in eye space by undoing the rotation.
        let rot = DMat3::from_mat4(mv);
        let tris: Vec<[Vertex; 3]> = front_hemisphere(1.8, 12, 24)
            .into_iter()
            .map(|t| t.map(|(p, n)| (rot.inverse() * p, rot.inverse() * n)))
            .collect();
        gl.begin(Primitive::Triangles).unwrap();
        for t in &tris {
            for (p, n) in t {
                gl.normal3d(n.x, n.y, n.z);
                gl.vertex3d(p.x, p.y, p.z);
            }
        }
        gl.end().unwrap();
        assert_eq!(gl.get_error(), None);
        let normal_matrix = DMat3::from_mat4(mv).inverse().transpose();
        let mut checked = 0;
        let mut faces_seen = [0usize; 6];
        for t in &tris {
            let eye = t.map(|(p, _)| (mv * p.extend(1.0)).truncate());
            let n = t.map(|(_, n)| (normal_matrix * n).normalize());
            let vec: [DVec3; 3] = std::array::from_fn(|k| match mode {
                TexGenFunction::ReflectionMap => {
                    let u = eye[k].normalize();
                    u - 2.0 * n[k] * n[k].dot(u)
                }
                _ => n[k],
            });
            let win = eye.map(|e| {
                [
                    (e.x + 2.0) / 4.0 * size as f64,
                    (e.y + 2.0) / 4.0 * size as f64,
                ]
            });
            let [a, b, c] = win;
            let area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
            let lo = |k: usize| {
                win.iter()
                    .map(|w| w[k])
                    .fold(f64::MAX, f64::min)
                    .floor()
                    .max(0.0) as u32
            };
            let hi = |k: usize| {
                win.iter()
                    .map(|w| w[k])
                    .fold(f64::MIN, f64::max)
                    .ceil()
                    .min(size as f64) as u32
            };
            for y in lo(1)..hi(1) {
                for x in lo(0)..hi(0) {
                    let p = [x as f64 + 0.5, y as f64 + 0.5];
                    let edge = |u: [f64; 2], v: [f64; 2]| {
                        ((v[0] - u[0]) * (p[1] - u[1]) - (p[0] - u[0]) * (v[1] - u[1])) / area
                    };
                    let l = [edge(b, c), edge(c, a), edge(a, b)];
                    if l.iter().any(|&w| w < 0.02) {
                        continue;
                    }
                    let d = vec[0] * l[0] + vec[1] * l[1] + vec[2] * l[2];
                    let (f, _, _, lead) = table_3_19(d);
                    if lead < 0.01 {
                        continue;
                    }
                    let got = gl.framebuffer().pixel(x, y);
                    let want = FACE_RGB[f];
                    assert_eq!(
                        got,
                        [want[0], want[1], want[2], 255],
                        "{mode:?} pixel ({x}, {y}), direction {d}"
                    );
                    checked += 1;
                    faces_seen[f] += 1;
                }
            }
        }
        assert!(checked > 8000, "{mode:?}: {checked}");
        // The reflections reach five faces at least (all but the one
        // behind), the normals the three facing the eye and more.
        let reached = faces_seen.iter().filter(|&&n| n > 20).count();
        assert!(reached >= 4, "{mode:?}: {faces_seen:?}");
    }
}

/// GL 1.5 §3.8.8 on a cube face: λ = log2 ρ with ρ the exact one over the
/// face coordinates s = ½(sc/|ma| + 1), t = ½(tc/|ma| + 1) (their
/// derivatives computed here in f64 from the direction field's), read out
/// of GL_LINEAR_MIPMAP_LINEAR over flat grey levels (grey = 28 λ), on a
/// direction field whose |ma| varies across the face (so s, t are
/// projective), on two faces.
#[test]
fn lambda_on_a_face_matches_its_closed_form() {
    const SIZE: u32 = 64;
    const N: i32 = 512;
    const STEP: f64 = 28.0;
    // Direction at normalised window coordinates (x, y) in [−1, 1]:
    // corners given, interpolated affinely (an orthographic quad).
    let fields: [[[f64; 3]; 4]; 2] = [
        // +Z, |ma| from 0.6 to 1.6 left to right.
        [
            [-0.5, -0.5, 0.6],
            [0.5, -0.5, 1.6],
            [0.5, 0.5, 1.6],
            [-0.5, 0.5, 0.6],
        ],
        // −Y: ry from −0.7 to −1.5 bottom to top, rotated in the face.
        [
            [-0.4, -0.7, 0.3],
            [0.5, -0.7, -0.4],
            [0.3, -1.5, -0.5],
            [-0.5, -1.5, 0.4],
        ],
    ];
    for dirs in fields {
        let mut gl = Context::new(SIZE, SIZE).unwrap();
        gl.matrix_mode(MatrixMode::Projection).unwrap();
        gl.ortho(-2.0, 2.0, -2.0, 2.0, 1.0, 20.0).unwrap();
        gl.matrix_mode(MatrixMode::Modelview).unwrap();
        gl.bind_texture(CUBE, 1).unwrap();
        for f in CubeFace::ALL {
            let (mut side, mut level) = (N, 0);
            loop {
                let g = (STEP * level as f64) as u8;
                flat_face(&mut gl, f, level, side, [g, g, g]).unwrap();
                if side == 1 {
                    break;
                }
                side /= 2;
                level += 1;
            }
        }
        gl.tex_parameter(CUBE, TexParam::MinFilter(MinFilter::LinearMipmapLinear))
            .unwrap();
        gl.tex_parameter(CUBE, TexParam::MagFilter(MagFilter::Linear))
            .unwrap();
        gl.tex_env(TexEnvParam::Mode(TexEnvMode::Replace)).unwrap();
        gl.enable(Cap::TextureCubeMap).unwrap();
        gl.clear(ClearMask::COLOR).unwrap();
        quad(&mut gl, dirs);
        // The direction at window point (wx, wy): bilinear in the corners
        // is affine here because the corners are (window) coplanar per
        // triangle; evaluate per triangle as the rasterizer does.
        let dir_at = |wx: f64, wy: f64| {
            let (u, v) = (wx / SIZE as f64, wy / SIZE as f64);
            let c = |k: usize| DVec3::from(dirs[k]);
            if u >= v {
                c(0) + (c(1) - c(0)) * u + (c(2) - c(1)) * v
            } else {
                c(0) + (c(3) - c(0)) * v + (c(2) - c(3)) * u
            }
        };
        let mut checked = 0;
        let mut worst: f64 = 0.0;
        for y in 0..SIZE {
            for x in 0..SIZE {
                // The quad's footprint: from its lower-left pixel centre one
                // pixel right and up; its midpoint (x & !1) + 1.
                let (qx, qy) = ((x & !1) as f64 + 1.0, (y & !1) as f64 + 1.0);
                if (qx - qy).abs() < 3.0 {
                    continue; // the quad may straddle the two triangles
                }
                let (face, _, _, lead) = table_3_19(dir_at(qx, qy));
                if lead < 0.05 {
                    continue;
                }
                let h = 1e-4;
                let st = |wx: f64, wy: f64| {
                    let (f, s, t, _) = table_3_19(dir_at(wx, wy));
                    assert_eq!(f, face);
                    (s * N as f64, t * N as f64)
                };
                let (ax, bx) = (st(qx + h, qy), st(qx - h, qy));
                let (ay, by) = (st(qx, qy + h), st(qx, qy - h));
                let dx = ((ax.0 - bx.0) / (2.0 * h), (ax.1 - bx.1) / (2.0 * h));
                let dy = ((ay.0 - by.0) / (2.0 * h), (ay.1 - by.1) / (2.0 * h));
                let rho = (dx.0 * dx.0 + dx.1 * dx.1)
                    .sqrt()
                    .max((dy.0 * dy.0 + dy.1 * dy.1).sqrt());
                let l = rho.log2();
                if !(0.3..=8.7).contains(&l) {
                    continue;
                }
                let got = gl.framebuffer().pixel(x, y)[0] as f64 / STEP;
                worst = worst.max((got - l).abs());
                assert!(
                    (got - l).abs() <= 0.06,
                    "pixel ({x}, {y}): λ read {got:.3}, closed form {l:.3}"
                );
                checked += 1;
            }
        }
        eprintln!("checked {checked} pixels, worst |Δλ| = {worst:.3}");
        assert!(checked > 2500, "{checked}");
    }
}

/// ARB_seamless_cube_map through a draw: with GL_LINEAR across the edge
/// of +X and −Z (flat colours a and b, 4x4 faces), without the option each
/// side shows its own face's colour up to the edge (GL_CLAMP_TO_EDGE);
/// with it, within half a texel of the edge the colour is (1 − α)a + αb
/// with α = frac(s·4 − ½) on +X (the other side mirrored).
#[test]
fn seamless_blends_across_the_edge() {
    let size = 64u32;
    let mut gl = flat_cube_context(size, 4);
    gl.tex_parameter(CUBE, TexParam::MinFilter(MinFilter::Linear))
        .unwrap();
    gl.tex_parameter(CUBE, TexParam::MagFilter(MagFilter::Linear))
        .unwrap();
    // Directions from (1, 0, −0.5) (on +X, s = 0.75) to (0.5, 0, −1) (on
    // −Z, s = 0.75) across the edge x = −z: s on +X is ½(−z/x + 1).
    let dirs = [
        [1.0, -0.3, -0.5],
        [0.5, -0.3, -1.0],
        [0.5, 0.3, -1.0],
        [1.0, 0.3, -0.5],
    ];
    let a = FACE_RGB[0].map(f64::from);
    let b = FACE_RGB[5].map(f64::from);
    for seamless in [false, true] {
        if seamless {
            gl.enable(Cap::TextureCubeMapSeamless).unwrap();
        }
        assert_eq!(
            gl.is_enabled(Cap::TextureCubeMapSeamless).unwrap(),
            seamless
        );
        gl.clear(ClearMask::COLOR).unwrap();
        quad(&mut gl, dirs);
        let mut blended = 0;
        for x in 0..size {
            let y = size / 2;
            let u = (x as f64 + 0.5) / size as f64;
            let d = DVec3::new(1.0 + (0.5 - 1.0) * u, 0.0, -0.5 + (-1.0 + 0.5) * u);
            let (f, s, _, lead) = table_3_19(d);
            if lead < 0.01 {
                continue;
            }
            // Distance from the edge in texels (the edge is s = 1 on +X, s
            // = 0 on −Z).
            let texels_off = if f == 0 { (1.0 - s) * 4.0 } else { s * 4.0 };
            let (own, other) = if f == 0 { (a, b) } else { (b, a) };
            let want: [f64; 3] = if seamless && texels_off < 0.5 {
                let alpha = 0.5 - texels_off;
                std::array::from_fn(|c| (1.0 - alpha) * own[c] + alpha * other[c])
            } else {
                own
            };
            let got = gl.framebuffer().pixel(x, y);
            for c in 0..3 {
                assert!(
                    (got[c] as f64 - want[c]).abs() <= 1.5,
                    "seamless {seamless}, x {x}: {got:?} vs {want:?}"
                );
            }
            if seamless && texels_off < 0.4 {
                blended += 1;
            }
        }
        if seamless {
            assert!(blended >= 4, "{blended}");
        }
    }
}

/// glGenerateMipmap(GL_TEXTURE_CUBE_MAP) builds every face; GL_GENERATE_MIPMAP
/// regenerates the face whose base level changes; gluBuild2DMipmaps takes a
/// face target (GL 3.0 §3.8.8, GL 1.4 §3.8.8, GLU 1.3 §3.2).
#[test]
fn mipmaps_per_face() {
    let mut gl = flat_cube_context(16, 8);
    assert!(gl.bound_cube_map().unwrap().is_complete());
    gl.tex_parameter(CUBE, TexParam::MinFilter(MinFilter::LinearMipmapLinear))
        .unwrap();
    assert!(!gl.bound_cube_map().unwrap().is_complete());
    gl.generate_mipmap(CUBE).unwrap();
    let cube = gl.bound_cube_map().unwrap();
    assert!(cube.is_complete());
    for f in CubeFace::ALL {
        let rgb = FACE_RGB[f.index()];
        assert_eq!(
            cube.face(f).unwrap().level(3).unwrap().texels(),
            &[[rgb[0], rgb[1], rgb[2], 255]]
        );
    }
    // GL_GENERATE_MIPMAP: a new base level on −Y regenerates −Y only.
    gl.tex_parameter(CUBE, TexParam::GenerateMipmap(true))
        .unwrap();
    flat_face(&mut gl, CubeFace::NegativeY, 0, 8, [10, 20, 30]).unwrap();
    let cube = gl.bound_cube_map().unwrap();
    assert_eq!(
        cube.face(CubeFace::NegativeY)
            .unwrap()
            .level(2)
            .unwrap()
            .texels()[0],
        [10, 20, 30, 255]
    );
    assert_eq!(
        cube.face(CubeFace::PositiveY)
            .unwrap()
            .level(2)
            .unwrap()
            .texels()[0][0],
        FACE_RGB[2][0]
    );
    assert!(cube.is_complete());
    // gluBuild2DMipmaps per face: a 6x6 image becomes 8x8 (nearest power
    // of two) and its pyramid, on that face alone.
    gl.bind_texture(CUBE, 9).unwrap();
    let img: Vec<u8> = (0..36).flat_map(|k| [k as u8 * 7, 0, 0, 255]).collect();
    for f in CubeFace::ALL {
        glu::build_2d_mipmaps_for(
            &mut gl,
            face(f),
            BaseFormat::Rgba,
            6,
            6,
            PixelFormat::Rgba,
            PixelType::UnsignedByte,
            &img,
        )
        .unwrap();
    }
    let cube = gl.bound_cube_map().unwrap();
    assert_eq!(
        cube.face(CubeFace::NegativeZ)
            .unwrap()
            .level(0)
            .unwrap()
            .width(),
        8
    );
    assert_eq!(
        cube.face(CubeFace::NegativeZ)
            .unwrap()
            .level(3)
            .unwrap()
            .width(),
        1
    );
    gl.tex_parameter(CUBE, TexParam::MinFilter(MinFilter::LinearMipmapLinear))
        .unwrap();
    assert!(gl.bound_cube_map().unwrap().is_complete());
    // A non-square image cannot become a face: GLU hands the refusal on.
    let wide: Vec<u8> = vec![0; 8 * 4 * 4];
    assert!(glu::build_2d_mipmaps_for(
        &mut gl,
        face(CubeFace::PositiveX),
        BaseFormat::Rgba,
        8,
        4,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        &wide
    )
    .is_err());
    assert_eq!(gl.get_error(), Some(GlError::InvalidValue));
    assert!(glu::build_2d_mipmaps_for(
        &mut gl,
        CUBE,
        BaseFormat::Rgba,
        8,
        8,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        &[0; 256]
    )
    .is_err());
}
