//! 1D and 3D textures through the Rust `Context` (GL 1.5 §3.8.1, §3.8.7,
//! §3.8.8, §3.8.9, §3.8.10, §3.8.15): exact 1D values for every wrap mode
//! and both filters against the spec's formulas (t ignored), borders,
//! 1D λ without a t term; 3D GL_LINEAR (trilinear in the volume) at known
//! points against its closed form, GL_TEXTURE_WRAP_R, 3D level selection
//! against the closed-form λ with the r derivatives; the unit's target
//! precedence; SKIP_IMAGES / IMAGE_HEIGHT on 3D uploads and reads; bad
//! input with GL's errors.

use parvo::pipeline::{Primitive, TexEnvMode};
use parvo::texture::{BaseFormat, MagFilter, MinFilter, PixelFormat, PixelType, Wrap};
use parvo_gl::{
    Cap, Context, GlError, MatrixMode, PixelDataType, PixelStoreParam, TexEnvParam, TexParam,
    TextureTarget,
};

const T1D: TextureTarget = TextureTarget::Texture1D;
const T2D: TextureTarget = TextureTarget::Texture2D;
const T3D: TextureTarget = TextureTarget::Texture3D;
const UB: PixelType = PixelType::UnsignedByte;

/// A `w` x `h` context whose projection maps window pixels to object
/// units, GL_REPLACE on unit 0.
fn window(w: u32, h: u32) -> Context {
    let mut gl = Context::new(w, h).unwrap();
    gl.matrix_mode(MatrixMode::Projection).unwrap();
    gl.ortho(0.0, w as f64, 0.0, h as f64, -1.0, 1.0).unwrap();
    gl.matrix_mode(MatrixMode::Modelview).unwrap();
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Replace)).unwrap();
    gl
}

/// A quad over the whole `w` x `h` window with texture coordinates
/// `corners` at (0, 0), (w, 0), (w, h), (0, h).
fn quad(gl: &mut Context, w: f32, h: f32, corners: [[f32; 4]; 4]) {
    gl.begin(Primitive::Quads).unwrap();
    for (k, [x, y]) in [[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]]
        .into_iter()
        .enumerate()
    {
        let [s, t, r, q] = corners[k];
        gl.tex_coord4f(s, t, r, q);
        gl.vertex2f(x, y);
    }
    gl.end().unwrap();
}

fn pixel(gl: &mut Context, x: i32, y: i32) -> [u8; 4] {
    let mut out = [0u8; 4];
    gl.read_pixels(x, y, 1, 1, PixelFormat::Rgba, UB, &mut out)
        .unwrap();
    out
}

fn params(gl: &mut Context, target: TextureTarget, ps: &[TexParam]) {
    for &p in ps {
        gl.tex_parameter(target, p).unwrap();
    }
}

/// The spec's texel index along one axis of `n` texels for GL_NEAREST at
/// s (GL 1.5 §3.8.7–3.8.8), `None` for the border.
fn nearest_index(wrap: Wrap, s: f64, n: i64) -> Option<i64> {
    let nf = n as f64;
    let i = match wrap {
        Wrap::Repeat => ((s - s.floor()) * nf).floor() as i64,
        Wrap::MirroredRepeat => (mirror(s) * nf).floor() as i64,
        Wrap::Clamp | Wrap::ClampToEdge => (s.clamp(0.0, 1.0) * nf).floor() as i64,
        Wrap::ClampToBorder => (s.clamp(-0.5 / nf, 1.0 + 0.5 / nf) * nf).floor() as i64,
    };
    match wrap {
        Wrap::Repeat => Some(i.rem_euclid(n)),
        Wrap::ClampToBorder => (0..n).contains(&i).then_some(i),
        _ => Some(i.clamp(0, n - 1)),
    }
}

/// GL 1.4's mirrored repeat of s.
fn mirror(s: f64) -> f64 {
    let f = s - s.floor();
    if (s.floor() as i64).rem_euclid(2) == 0 {
        f
    } else {
        1.0 - f
    }
}

/// The spec's two GL_LINEAR texels (`None`: the border) and α.
fn linear_taps(wrap: Wrap, s: f64, n: i64) -> (Option<i64>, Option<i64>, f64) {
    let nf = n as f64;
    let s = match wrap {
        Wrap::Repeat => s - s.floor(),
        Wrap::MirroredRepeat => mirror(s),
        Wrap::Clamp => s.clamp(0.0, 1.0),
        Wrap::ClampToEdge => s.clamp(0.5 / nf, 1.0 - 0.5 / nf),
        Wrap::ClampToBorder => s.clamp(-0.5 / nf, 1.0 + 0.5 / nf),
    };
    let u = s * nf - 0.5;
    let i0 = u.floor() as i64;
    let alpha = u - u.floor();
    let fix = |i: i64| match wrap {
        Wrap::Repeat => Some(i.rem_euclid(n)),
        Wrap::MirroredRepeat | Wrap::ClampToEdge => Some(i.clamp(0, n - 1)),
        Wrap::Clamp | Wrap::ClampToBorder => (0..n).contains(&i).then_some(i),
    };
    (fix(i0), fix(i0 + 1), alpha)
}

const WRAPS: [Wrap; 5] = [
    Wrap::Repeat,
    Wrap::Clamp,
    Wrap::ClampToEdge,
    Wrap::ClampToBorder,
    Wrap::MirroredRepeat,
];

/// GL 1.5 §3.8.7–3.8.8 in one dimension: every wrap mode, GL_NEAREST and
/// GL_LINEAR, the border colour where the spec takes the border texel,
/// across s in [−1.3, 2.3]; t runs from −37 to 51 up the window and
/// changes nothing (a 1D texture has no t), whatever GL_TEXTURE_WRAP_T.
#[test]
fn one_d_values_match_the_spec_for_every_wrap_mode() {
    let (w, h) = (128u32, 4u32);
    let texels: [u8; 4] = [10, 90, 170, 250];
    let border = 0.4f32;
    for wrap in WRAPS {
        for linear in [false, true] {
            let mut gl = window(w, h);
            gl.bind_texture(T1D, 3).unwrap();
            let data: Vec<u8> = texels.iter().flat_map(|&l| [l, l, l, 255]).collect();
            gl.tex_image_1d(
                0,
                BaseFormat::Rgba,
                4,
                0,
                PixelFormat::Rgba,
                UB,
                Some(&data),
            )
            .unwrap();
            let (min, mag) = if linear {
                (MinFilter::Linear, MagFilter::Linear)
            } else {
                (MinFilter::Nearest, MagFilter::Nearest)
            };
            params(
                &mut gl,
                T1D,
                &[
                    TexParam::MinFilter(min),
                    TexParam::MagFilter(mag),
                    TexParam::WrapS(wrap),
                    TexParam::WrapT(Wrap::ClampToBorder),
                    TexParam::BorderColor([border, border, border, 1.0]),
                ],
            );
            gl.enable(Cap::Texture1D).unwrap();
            let (s0, s1) = (-1.3f32, 2.3f32);
            let c = |s: f32, t: f32| [s, t, 0.0, 1.0];
            quad(
                &mut gl,
                w as f32,
                h as f32,
                [c(s0, -37.0), c(s1, -37.0), c(s1, 51.0), c(s0, 51.0)],
            );
            let value =
                |i: Option<i64>| i.map_or(border as f64 * 255.0, |i| texels[i as usize] as f64);
            for y in 0..h as i32 {
                for x in 0..w as i32 {
                    let s = s0 as f64 + (s1 - s0) as f64 * (x as f64 + 0.5) / w as f64;
                    let want = if linear {
                        let (i0, i1, a) = linear_taps(wrap, s, 4);
                        (1.0 - a) * value(i0) + a * value(i1)
                    } else {
                        value(nearest_index(wrap, s, 4))
                    };
                    let got = pixel(&mut gl, x, y)[0] as f64;
                    // Nearest: exact away from texel edges; linear: the
                    // 8-bit rounding of the blend (and the f32 s).
                    let edge = ((s * 4.0) - (s * 4.0).round()).abs() < 1e-3
                        || ((s * 4.0 - 0.5) - (s * 4.0 - 0.5).round()).abs() < 1e-3;
                    if !linear && edge {
                        continue;
                    }
                    let tol = if linear { 1.0 } else { 0.5 };
                    assert!(
                        (got - want).abs() <= tol,
                        "{wrap:?} linear={linear} x={x} y={y} s={s}: {got} vs {want}"
                    );
                }
            }
        }
    }
}

/// GL 1.5 §3.8.1: a 1D image's border is the texel at each end; parvo
/// strips it (as for 2D), so the level is the inner texels, and
/// GL_TEXTURE_WIDTH is the inner width. Height and depth are 1.
#[test]
fn one_d_border_is_stripped() {
    let mut gl = window(8, 1);
    gl.bind_texture(T1D, 1).unwrap();
    let data: Vec<u8> = [1u8, 50, 100, 150, 200, 255]
        .iter()
        .flat_map(|&l| [l, 0, 0, 255])
        .collect();
    gl.tex_image_1d(
        0,
        BaseFormat::Rgba,
        6,
        1,
        PixelFormat::Rgba,
        UB,
        Some(&data),
    )
    .unwrap();
    let tex = gl.bound_object(T1D).unwrap();
    assert_eq!(tex.level_size(0), Some([4, 1, 1]));
    let reds: Vec<u8> = tex
        .level(0)
        .unwrap()
        .texels()
        .iter()
        .map(|t| t[0])
        .collect();
    assert_eq!(reds, [50, 100, 150, 200]);
    // Width 2·border − 1: GL_INVALID_VALUE; the level is unchanged.
    assert_eq!(
        gl.tex_image_1d(0, BaseFormat::Rgba, 1, 1, PixelFormat::Rgba, UB, None),
        Err(GlError::InvalidValue)
    );
}

/// Fills level `level` of the bound 1D texture with `n` texels of `rgb`.
fn flat_1d(gl: &mut Context, level: i32, n: i32, rgb: [u8; 3]) {
    let data: Vec<u8> = (0..n).flat_map(|_| [rgb[0], rgb[1], rgb[2], 255]).collect();
    gl.tex_image_1d(
        level,
        BaseFormat::Rgba,
        n,
        0,
        PixelFormat::Rgba,
        UB,
        Some(&data),
    )
    .unwrap();
}

/// The colour of level `l` in the mipmap tests.
fn level_rgb(l: usize) -> [u8; 3] {
    [
        [255, 0, 0],
        [0, 255, 0],
        [0, 0, 255],
        [255, 255, 0],
        [0, 255, 255],
        [255, 0, 255],
        [255, 255, 255],
    ][l]
}

/// GL 1.5 §3.8.8 for 1D: ρ = |∂u/∂x| (and ∂u/∂y), no t term. Here s
/// advances k/64 per pixel on a 64-texel texture, so λ = log2 k and
/// GL_NEAREST_MIPMAP_NEAREST takes level ⌈λ + ½⌉ − 1 (0 for λ ≤ ½); t
/// changes by 40 per pixel up the window, which in 2D would take the
/// smallest level.
#[test]
fn one_d_lambda_has_no_t_term() {
    for (k, want) in [
        (0.9f32, 0),
        (1.2, 0),
        (3.0, 2),
        (6.0, 3),
        (12.0, 4),
        (100.0, 6),
    ] {
        let mut gl = window(16, 4);
        gl.bind_texture(T1D, 1).unwrap();
        for l in 0..=6 {
            flat_1d(&mut gl, l, 64 >> l, level_rgb(l as usize));
        }
        params(
            &mut gl,
            T1D,
            &[
                TexParam::MinFilter(MinFilter::NearestMipmapNearest),
                TexParam::MagFilter(MagFilter::Nearest),
            ],
        );
        gl.enable(Cap::Texture1D).unwrap();
        let s1 = 16.0 * k / 64.0;
        let c = |s: f32, t: f32| [s, t, 0.0, 1.0];
        quad(
            &mut gl,
            16.0,
            4.0,
            [c(0.0, 0.0), c(s1, 0.0), c(s1, 160.0), c(0.0, 160.0)],
        );
        let got = pixel(&mut gl, 7, 2);
        let rgb = level_rgb(want);
        assert_eq!(&got[..3], &rgb, "k={k}");
    }
}

/// A 4x4x4 RGB volume whose texel (i, j, k) is (20 + 40i, 20 + 40j,
/// 20 + 40k), on 3D texture 5.
fn ramp_volume(gl: &mut Context) {
    gl.bind_texture(T3D, 5).unwrap();
    let mut data = Vec::new();
    for k in 0..4u8 {
        for j in 0..4u8 {
            for i in 0..4u8 {
                data.extend([20 + 40 * i, 20 + 40 * j, 20 + 40 * k]);
            }
        }
    }
    gl.pixel_store(false, PixelStoreParam::Alignment, 1)
        .unwrap();
    gl.tex_image_3d(
        0,
        BaseFormat::Rgb,
        [4, 4, 4],
        0,
        PixelFormat::Rgb,
        UB,
        Some(&data),
    )
    .unwrap();
}

/// GL 1.5 §3.8.8 in three dimensions, GL_LINEAR: τ = Σ over the eight
/// texels around (u − ½, v − ½, w − ½) of (1−α|α)(1−β|β)(1−γ|γ)·τ_ijk. On
/// the linear ramp each component is 20 + 40·(x·4 − ½) for x = s, t, r
/// inside the texel centres, checked on a quad at each of several r.
#[test]
fn three_d_linear_is_trilinear_in_the_volume() {
    for r in [0.125f32, 0.3, 0.5, 0.77, 0.875] {
        let mut gl = window(32, 32);
        ramp_volume(&mut gl);
        params(
            &mut gl,
            T3D,
            &[
                TexParam::MinFilter(MinFilter::Linear),
                TexParam::MagFilter(MagFilter::Linear),
                TexParam::WrapS(Wrap::ClampToEdge),
                TexParam::WrapT(Wrap::ClampToEdge),
                TexParam::WrapR(Wrap::ClampToEdge),
            ],
        );
        gl.enable(Cap::Texture3D).unwrap();
        let (a, b) = (0.125f32, 0.875f32);
        quad(
            &mut gl,
            32.0,
            32.0,
            [
                [a, a, r, 1.0],
                [b, a, r, 1.0],
                [b, b, r, 1.0],
                [a, b, r, 1.0],
            ],
        );
        for y in (0..32).step_by(3) {
            for x in (0..32).step_by(3) {
                let s = a as f64 + (b - a) as f64 * (x as f64 + 0.5) / 32.0;
                let t = a as f64 + (b - a) as f64 * (y as f64 + 0.5) / 32.0;
                let want = [s, t, r as f64].map(|c| 20.0 + 40.0 * (c * 4.0 - 0.5));
                let got = pixel(&mut gl, x, y);
                for c in 0..3 {
                    assert!(
                        (got[c] as f64 - want[c]).abs() <= 1.0,
                        "r={r} ({x}, {y}) component {c}: {} vs {}",
                        got[c],
                        want[c]
                    );
                }
            }
        }
    }
}

/// GL 1.5 §3.8.7 for r (GL_TEXTURE_WRAP_R): at r = 1 the two slices are
/// k = 3 and k = 4 with γ = ½; slice 4 is slice 0 under GL_REPEAT, slice 3
/// under GL_CLAMP_TO_EDGE, the border colour under GL_CLAMP_TO_BORDER; and
/// GL_NEAREST at r = 1.1 is slice 0 under GL_REPEAT, 3 clamped.
#[test]
fn wrap_r_decides_the_far_slice() {
    let cases = [
        (Wrap::Repeat, true, 1.0f32, (20.0 + 140.0) / 2.0),
        (Wrap::ClampToEdge, true, 1.0, 140.0),
        (Wrap::ClampToBorder, true, 1.0, (140.0 + 255.0) / 2.0),
        (Wrap::Repeat, false, 1.1, 20.0),
        (Wrap::ClampToEdge, false, 1.1, 140.0),
        (Wrap::MirroredRepeat, false, 1.1, 140.0),
    ];
    for (wrap, linear, r, want) in cases {
        let mut gl = window(4, 4);
        ramp_volume(&mut gl);
        let f = if linear {
            MagFilter::Linear
        } else {
            MagFilter::Nearest
        };
        params(
            &mut gl,
            T3D,
            &[
                TexParam::MinFilter(MinFilter::Nearest),
                TexParam::MagFilter(f),
                TexParam::WrapR(wrap),
                TexParam::BorderColor([1.0; 4]),
            ],
        );
        gl.enable(Cap::Texture3D).unwrap();
        let c = [0.5, 0.5, r, 1.0];
        quad(&mut gl, 4.0, 4.0, [c; 4]);
        let got = pixel(&mut gl, 1, 1)[2] as f64;
        assert!(
            (got - want).abs() <= 1.0,
            "{wrap:?} {linear} {r}: {got} vs {want}"
        );
    }
}

/// GL 1.5 §3.8.8–3.8.9 in 3D: ρ = max(|(∂u, ∂v, ∂w)/∂x|, |…/∂y|) with
/// w = r·depth. On a 32³ pyramid (each level flat) with s and t constant
/// and r advancing k/32 per pixel, λ = log2 k and
/// GL_NEAREST_MIPMAP_NEAREST picks ⌈λ + ½⌉ − 1; with the r terms left
/// out it would magnify (level 0) everywhere.
#[test]
fn three_d_levels_follow_lambda_with_r() {
    for (k, want) in [(1.2f32, 0), (3.0, 2), (6.0, 3), (12.0, 4), (40.0, 5)] {
        let mut gl = window(16, 4);
        gl.bind_texture(T3D, 2).unwrap();
        for l in 0..=5usize {
            let n = 32 >> l;
            let rgb = level_rgb(l);
            let data: Vec<u8> = (0..n * n * n)
                .flat_map(|_| [rgb[0], rgb[1], rgb[2], 255])
                .collect();
            gl.tex_image_3d(
                l as i32,
                BaseFormat::Rgba,
                [n; 3],
                0,
                PixelFormat::Rgba,
                UB,
                Some(&data),
            )
            .unwrap();
        }
        params(
            &mut gl,
            T3D,
            &[
                TexParam::MinFilter(MinFilter::NearestMipmapNearest),
                TexParam::MagFilter(MagFilter::Nearest),
            ],
        );
        gl.enable(Cap::Texture3D).unwrap();
        let r1 = 16.0 * k / 32.0;
        let c = |r: f32| [0.3, 0.6, r, 1.0];
        quad(&mut gl, 16.0, 4.0, [c(0.0), c(r1), c(r1), c(0.0)]);
        let got = pixel(&mut gl, 9, 1);
        assert_eq!(&got[..3], &level_rgb(want), "k={k}");
    }
}

/// GL 1.5 §3.8.15: with several targets enabled on a unit, the cube map
/// wins over 3D, 3D over 2D, 2D over 1D; an incomplete winner turns the
/// unit off (no fall-back to the next target).
#[test]
fn target_precedence_cube_3d_2d_1d() {
    let mut gl = window(2, 2);
    let rgba = |c: [u8; 3], n: usize| -> Vec<u8> {
        (0..n).flat_map(|_| [c[0], c[1], c[2], 255]).collect()
    };
    let nearest = [
        TexParam::MinFilter(MinFilter::Nearest),
        TexParam::MagFilter(MagFilter::Nearest),
    ];
    gl.bind_texture(T1D, 1).unwrap();
    gl.tex_image_1d(
        0,
        BaseFormat::Rgba,
        1,
        0,
        PixelFormat::Rgba,
        UB,
        Some(&rgba([200, 0, 0], 1)),
    )
    .unwrap();
    params(&mut gl, T1D, &nearest);
    gl.bind_texture(T2D, 2).unwrap();
    gl.tex_image_2d(
        T2D,
        0,
        BaseFormat::Rgba,
        1,
        1,
        0,
        PixelFormat::Rgba,
        UB,
        Some(&rgba([0, 200, 0], 1)),
    )
    .unwrap();
    params(&mut gl, T2D, &nearest);
    gl.bind_texture(T3D, 3).unwrap();
    gl.tex_image_3d(
        0,
        BaseFormat::Rgba,
        [1; 3],
        0,
        PixelFormat::Rgba,
        UB,
        Some(&rgba([0, 0, 200], 1)),
    )
    .unwrap();
    params(&mut gl, T3D, &nearest);
    let cube = TextureTarget::CubeMap;
    gl.bind_texture(cube, 4).unwrap();
    for f in parvo_gl::CubeFace::ALL {
        let face = TextureTarget::CubeMapFace(f);
        gl.tex_image_2d(
            face,
            0,
            BaseFormat::Rgba,
            1,
            1,
            0,
            PixelFormat::Rgba,
            UB,
            Some(&rgba([200, 200, 0], 1)),
        )
        .unwrap();
    }
    params(&mut gl, cube, &nearest);
    let draw = |gl: &mut Context| -> [u8; 3] {
        gl.color3f(0.5, 0.5, 0.5);
        quad(gl, 2.0, 2.0, [[0.5, 0.5, 1.0, 1.0]; 4]);
        let p = pixel(gl, 0, 0);
        [p[0], p[1], p[2]]
    };
    gl.enable(Cap::Texture1D).unwrap();
    assert_eq!(draw(&mut gl), [200, 0, 0]);
    gl.enable(Cap::Texture2D).unwrap();
    assert_eq!(draw(&mut gl), [0, 200, 0]);
    gl.enable(Cap::Texture3D).unwrap();
    assert_eq!(draw(&mut gl), [0, 0, 200]);
    gl.enable(Cap::TextureCubeMap).unwrap();
    assert_eq!(draw(&mut gl), [200, 200, 0]);
    gl.disable(Cap::TextureCubeMap).unwrap();
    assert_eq!(draw(&mut gl), [0, 0, 200]);
    // An incomplete 3D texture (its base level not specified): the unit
    // is off, the fragment keeps its colour (no 2D fall-back).
    gl.tex_parameter(T3D, TexParam::BaseLevel(1)).unwrap();
    assert_eq!(draw(&mut gl), [128, 128, 128]);
    gl.disable(Cap::Texture3D).unwrap();
    gl.disable(Cap::Texture2D).unwrap();
    assert_eq!(draw(&mut gl), [200, 0, 0]);
    assert!(gl.is_enabled(Cap::Texture1D).unwrap());
    assert!(!gl.is_enabled(Cap::Texture3D).unwrap());
}

/// GL 1.5 §3.8.1: a 3D image in client memory is `depth` images of
/// `height` rows; GL_UNPACK_IMAGE_HEIGHT sets the rows per image in memory
/// and GL_UNPACK_SKIP_IMAGES the images skipped first (with SKIP_ROWS and
/// SKIP_PIXELS inside each). glGetTexImage packs with the GL_PACK_ ones.
#[test]
fn skip_images_and_image_height_shape_3d_uploads() {
    let mut gl = window(2, 2);
    gl.bind_texture(T3D, 1).unwrap();
    // Memory: images of 3 rows of 3 one-byte luminance pixels; skip one
    // image, one row and one pixel; the texture is 2x2x2.
    let value = |img: usize, row: usize, px: usize| (100 * img + 10 * row + px) as u8;
    let mem: Vec<u8> = (0..3)
        .flat_map(|img| (0..3).flat_map(move |row| (0..3).map(move |px| value(img, row, px))))
        .collect();
    for (p, v) in [
        (PixelStoreParam::Alignment, 1),
        (PixelStoreParam::RowLength, 3),
        (PixelStoreParam::ImageHeight, 3),
        (PixelStoreParam::SkipImages, 1),
        (PixelStoreParam::SkipRows, 1),
        (PixelStoreParam::SkipPixels, 1),
    ] {
        gl.pixel_store(false, p, v).unwrap();
    }
    gl.tex_image_3d(
        0,
        BaseFormat::Luminance,
        [2, 2, 2],
        0,
        PixelFormat::Luminance,
        UB,
        Some(&mem),
    )
    .unwrap();
    let tex = gl.bound_object(T3D).unwrap();
    let got: Vec<u8> = tex
        .level(0)
        .unwrap()
        .texels()
        .iter()
        .map(|t| t[0])
        .collect();
    let want: Vec<u8> = (0..2)
        .flat_map(|k| (0..2).flat_map(move |j| (0..2).map(move |i| value(1 + k, 1 + j, 1 + i))))
        .collect();
    assert_eq!(got, want);
    // Too little memory for the skipped images: GL_INVALID_OPERATION.
    assert_eq!(
        gl.tex_image_3d(
            0,
            BaseFormat::Luminance,
            [2, 2, 2],
            0,
            PixelFormat::Luminance,
            UB,
            Some(&mem[..20])
        ),
        Err(GlError::InvalidOperation)
    );
    // A sub-box with the same modes: texel (1, 0, 1) from image 1's
    // row 1, pixel 1.
    gl.tex_sub_image_3d(0, [1, 0, 1], [1, 1, 1], PixelFormat::Luminance, UB, &mem)
        .unwrap();
    let tex = gl.bound_object(T3D).unwrap();
    assert_eq!(tex.level(0).unwrap().texels()[5][0], value(1, 1, 1));
    // glGetTexImage: two images of 3 rows, skipping one.
    gl.pixel_store(true, PixelStoreParam::Alignment, 1).unwrap();
    gl.pixel_store(true, PixelStoreParam::ImageHeight, 3)
        .unwrap();
    gl.pixel_store(true, PixelStoreParam::SkipImages, 1)
        .unwrap();
    let mut out = vec![0xEEu8; 4 * 6];
    gl.get_tex_image(
        T3D,
        0,
        PixelFormat::Luminance,
        PixelDataType::UnsignedByte,
        &mut out,
    )
    .unwrap();
    let texels: Vec<u8> = gl
        .bound_object(T3D)
        .unwrap()
        .level(0)
        .unwrap()
        .texels()
        .iter()
        .map(|t| t[0])
        .collect();
    for k in 0..2 {
        for j in 0..2 {
            for i in 0..2 {
                assert_eq!(out[(1 + k) * 6 + j * 2 + i], texels[k * 4 + j * 2 + i]);
            }
        }
        assert_eq!(out[(1 + k) * 6 + 4], 0xEE, "padding rows untouched");
    }
    assert!(
        out[..6].iter().all(|&b| b == 0xEE),
        "the skipped image is untouched"
    );
}

/// Bad input (GL 1.5 §3.8.1, §3.8.2, §3.8.12): GL's errors, and the
/// texture unchanged.
#[test]
fn bad_input_gives_gl_errors() {
    let mut gl = window(4, 4);
    let f = PixelFormat::Rgba;
    let max3 = parvo::texture::MAX_3D_TEXTURE_SIZE as i32;
    gl.bind_texture(T3D, 7).unwrap();
    // Negative sides, a level past log2(GL_MAX_3D_TEXTURE_SIZE), border 2,
    // sides over the maximum: GL_INVALID_VALUE.
    for (level, size, border) in [
        (0, [2, -1, 2], 0),
        (0, [2, 2, -2], 0),
        (9, [1, 1, 1], 0),
        (-1, [1, 1, 1], 0),
        (0, [4, 4, 4], 2),
        (0, [max3 + 1, 1, 1], 0),
        (1, [max3 / 2 + 1, 1, 1], 0),
        (0, [1, 1, 1], 1),
    ] {
        assert_eq!(
            gl.tex_image_3d(level, BaseFormat::Rgba, size, border, f, UB, None),
            Err(GlError::InvalidValue),
            "{level} {size:?} {border}"
        );
    }
    // At the limit: fine (storage only, NULL pixels: zeros).
    gl.tex_image_3d(0, BaseFormat::Rgba, [max3, 1, 2], 0, f, UB, None)
        .unwrap();
    gl.tex_image_3d(0, BaseFormat::Rgba, [max3 + 2, 3, 3], 1, f, UB, None)
        .unwrap();
    assert_eq!(
        gl.bound_object(T3D).unwrap().level_size(0),
        Some([max3 as u32, 1, 1])
    );
    // Non-powers of two are accepted, as for 2D; a depth of 0 is an
    // empty level (no error), which leaves the texture incomplete.
    gl.tex_image_3d(0, BaseFormat::Rgba, [3, 5, 7], 0, f, UB, None)
        .unwrap();
    assert!(gl
        .bound_object(T3D)
        .unwrap()
        .level(0)
        .unwrap()
        .texels()
        .iter()
        .all(|t| *t == [0; 4]));
    gl.tex_image_3d(0, BaseFormat::Rgba, [4, 4, 0], 0, f, UB, None)
        .unwrap();
    assert!(!gl.bound_object(T3D).unwrap().is_complete());
    // No 3D depth textures (ARB_depth_texture): GL_INVALID_OPERATION.
    assert_eq!(
        gl.tex_image_3d(
            0,
            BaseFormat::DepthComponent,
            [1; 3],
            0,
            PixelFormat::DepthComponent,
            UB,
            None
        ),
        Err(GlError::InvalidOperation)
    );
    // Sub-images: outside the level (GL_INVALID_VALUE), negative offsets,
    // an undefined level (GL_INVALID_OPERATION).
    gl.tex_image_3d(0, BaseFormat::Rgba, [2, 2, 2], 0, f, UB, None)
        .unwrap();
    let px = [0u8; 64];
    assert_eq!(
        gl.tex_sub_image_3d(0, [1, 0, 0], [2, 1, 1], f, UB, &px),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        gl.tex_sub_image_3d(0, [0, 0, -1], [1, 1, 1], f, UB, &px),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        gl.tex_sub_image_3d(3, [0; 3], [1; 3], f, UB, &px),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        gl.tex_sub_image_3d(0, [0; 3], [2, 2, 2], f, UB, &px[..8]),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        gl.copy_tex_sub_image_3d(0, [0, 0, 2], 0, 0, 1, 1),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        gl.copy_tex_sub_image_3d(2, [0; 3], 0, 0, 1, 1),
        Err(GlError::InvalidOperation)
    );
    // 1D: width over the maximum, negative, border 2.
    gl.bind_texture(T1D, 8).unwrap();
    let max = parvo::MAX_TEXTURE_SIZE as i32;
    for (level, width, border) in [
        (0, max + 1, 0),
        (0, -1, 0),
        (0, 4, 2),
        (15, 1, 0),
        (3, max / 8 + 1, 0),
    ] {
        assert_eq!(
            gl.tex_image_1d(level, BaseFormat::Rgba, width, border, f, UB, None),
            Err(GlError::InvalidValue),
            "{level} {width} {border}"
        );
    }
    assert_eq!(
        gl.tex_sub_image_1d(0, 0, 1, f, UB, &px),
        Err(GlError::InvalidOperation)
    );
    gl.tex_image_1d(0, BaseFormat::Rgba, 4, 0, f, UB, None)
        .unwrap();
    assert_eq!(
        gl.tex_sub_image_1d(0, 3, 2, f, UB, &px),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        gl.copy_tex_sub_image_1d(0, -1, 0, 0, 1),
        Err(GlError::InvalidValue)
    );
    // A depth format takes depth pixels only.
    assert_eq!(
        gl.tex_image_1d(0, BaseFormat::DepthComponent, 4, 0, f, UB, None),
        Err(GlError::InvalidOperation)
    );
    // A name's target is fixed by its first bind.
    assert_eq!(gl.bind_texture(T2D, 8), Err(GlError::InvalidOperation));
    assert_eq!(gl.bind_texture(T3D, 8), Err(GlError::InvalidOperation));
    assert_eq!(
        gl.bind_texture(TextureTarget::CubeMap, 7),
        Err(GlError::InvalidOperation)
    );
    // 2D commands do not take the 1D and 3D targets.
    assert_eq!(
        gl.tex_image_2d(T3D, 0, BaseFormat::Rgba, 1, 1, 0, f, UB, None),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        gl.tex_sub_image_2d(T1D, 0, 0, 0, 1, 1, f, UB, &px),
        Err(GlError::InvalidEnum)
    );
    // Deleting a bound 3D texture reverts the unit to the default one.
    gl.delete_textures(&[7]).unwrap();
    assert_eq!(gl.state().units[0].binding_3d, 0);
    assert!(!gl.is_texture(7).unwrap());
}

/// glCopyTexImage1D and glCopyTexSubImage3D (GL 1.5 §3.8.2) read the
/// colour buffer's pixels at window coordinates.
#[test]
fn copies_read_the_framebuffer() {
    let mut gl = window(4, 4);
    // Left half red, right half blue.
    gl.begin(Primitive::Quads).unwrap();
    gl.color3f(1.0, 0.0, 0.0);
    for [x, y] in [[0.0, 0.0], [2.0, 0.0], [2.0, 4.0], [0.0, 4.0]] {
        gl.vertex2f(x, y);
    }
    gl.color3f(0.0, 0.0, 1.0);
    for [x, y] in [[2.0, 0.0], [4.0, 0.0], [4.0, 4.0], [2.0, 4.0]] {
        gl.vertex2f(x, y);
    }
    gl.end().unwrap();
    gl.bind_texture(T1D, 1).unwrap();
    gl.copy_tex_image_1d(0, BaseFormat::Rgb, 1, 2, 2, 0)
        .unwrap();
    let row: Vec<[u8; 4]> = gl
        .bound_object(T1D)
        .unwrap()
        .level(0)
        .unwrap()
        .texels()
        .to_vec();
    assert_eq!(row, [[255, 0, 0, 255], [0, 0, 255, 255]]);
    gl.copy_tex_sub_image_1d(0, 0, 3, 0, 1).unwrap();
    assert_eq!(
        gl.bound_object(T1D).unwrap().level(0).unwrap().texels()[0],
        [0, 0, 255, 255]
    );
    gl.bind_texture(T3D, 2).unwrap();
    gl.tex_image_3d(0, BaseFormat::Rgb, [2, 1, 2], 0, PixelFormat::Rgb, UB, None)
        .unwrap();
    gl.copy_tex_sub_image_3d(0, [0, 0, 1], 1, 0, 2, 1).unwrap();
    // Slice 0 is still unspecified (NULL pixels); slice 1 is the copy.
    let t = gl
        .bound_object(T3D)
        .unwrap()
        .level(0)
        .unwrap()
        .texels()
        .to_vec();
    assert_eq!(t[2..], [[255, 0, 0, 255], [0, 0, 255, 255]]);
}

/// gluBuild1DMipmaps (GLU 1.3 §3.2): a power-of-two row is level 0 and
/// each level is the truncated average of texel pairs, `(a + b) / 2`, down
/// to one texel; a row of 6 is first scaled to 8. The texture is then
/// mipmap complete (§3.8.10).
#[test]
fn glu_build_1d_mipmaps() {
    let mut gl = window(2, 2);
    gl.bind_texture(T1D, 1).unwrap();
    let row: Vec<u8> = [0u8, 100, 201, 255]
        .iter()
        .flat_map(|&l| [l, 0, 0, 255])
        .collect();
    parvo_gl::glu::build_1d_mipmaps(&mut gl, BaseFormat::Rgba, 4, PixelFormat::Rgba, UB, &row)
        .unwrap();
    gl.tex_parameter(T1D, TexParam::MinFilter(MinFilter::LinearMipmapLinear))
        .unwrap();
    let tex = gl.bound_object(T1D).unwrap();
    assert!(tex.is_complete());
    let red = |l: usize| -> Vec<u8> {
        tex.level(l)
            .unwrap()
            .texels()
            .iter()
            .map(|t| t[0])
            .collect()
    };
    assert_eq!(red(0), [0, 100, 201, 255]);
    assert_eq!(red(1), [50, 228]);
    assert_eq!(red(2), [139]);
    assert_eq!(tex.level_size(2), Some([1, 1, 1]));
    let six: Vec<u8> = (0..6).flat_map(|i| [40 * i as u8, 0, 0, 255]).collect();
    parvo_gl::glu::build_1d_mipmaps(&mut gl, BaseFormat::Rgba, 6, PixelFormat::Rgba, UB, &six)
        .unwrap();
    let tex = gl.bound_object(T1D).unwrap();
    assert_eq!(tex.level_size(0), Some([8, 1, 1]));
    assert_eq!(tex.level_size(3), Some([1, 1, 1]));
    assert!(tex.is_complete());
    assert_eq!(
        parvo_gl::glu::build_1d_mipmaps(&mut gl, BaseFormat::Rgba, 0, PixelFormat::Rgba, UB, &six),
        Err(parvo_gl::glu::GluError::InvalidValue)
    );
}

/// GL 1.5 §2.11.4 and §2.10.2 feed r like s and t: GL_OBJECT_LINEAR on R
/// gives r = p·(x, y, z, w), and the TEXTURE matrix then moves r. A quad
/// at x in [0, 4] with r = x/4 (plane (1/4, 0, 0, 0)) samples slice k at
/// pixel column k of the ramp volume (GL_NEAREST); a texture-matrix
/// translation of r by ½ shifts it two slices (GL_REPEAT).
#[test]
fn texgen_r_and_the_texture_matrix_move_r() {
    use parvo_gl::{TexGenCoord, TexGenFunction, TexGenParam};
    for shift in [0.0f32, 0.5] {
        let mut gl = window(4, 1);
        ramp_volume(&mut gl);
        params(
            &mut gl,
            T3D,
            &[
                TexParam::MinFilter(MinFilter::Nearest),
                TexParam::MagFilter(MagFilter::Nearest),
            ],
        );
        gl.enable(Cap::Texture3D).unwrap();
        gl.tex_gen(
            TexGenCoord::R,
            TexGenParam::Mode(TexGenFunction::ObjectLinear),
        )
        .unwrap();
        gl.tex_gen(
            TexGenCoord::R,
            TexGenParam::ObjectPlane([0.25, 0.0, 0.0, 0.0]),
        )
        .unwrap();
        gl.enable(Cap::TextureGen(TexGenCoord::R)).unwrap();
        gl.matrix_mode(MatrixMode::Texture).unwrap();
        gl.translatef(0.0, 0.0, shift).unwrap();
        gl.matrix_mode(MatrixMode::Modelview).unwrap();
        quad(&mut gl, 4.0, 1.0, [[0.1, 0.1, 9.0, 1.0]; 4]);
        for x in 0..4 {
            let k = (x + (shift * 4.0) as i32) % 4;
            assert_eq!(
                pixel(&mut gl, x, 0)[2],
                20 + 40 * k as u8,
                "shift {shift} x {x}"
            );
            assert_eq!(pixel(&mut gl, x, 0)[0], 20, "s stays 0.1");
        }
    }
}

/// glGetTexImage of a 1D level (GL 1.5 §6.1.4): the row, packed.
#[test]
fn get_tex_image_1d() {
    let mut gl = window(1, 1);
    gl.bind_texture(T1D, 1).unwrap();
    let row = [9u8, 8, 7, 255, 1, 2, 3, 255, 200, 100, 50, 255];
    gl.tex_image_1d(0, BaseFormat::Rgb, 3, 0, PixelFormat::Rgba, UB, Some(&row))
        .unwrap();
    let mut out = [0u8; 9];
    gl.get_tex_image(
        T1D,
        0,
        PixelFormat::Rgb,
        PixelDataType::UnsignedByte,
        &mut out,
    )
    .unwrap();
    assert_eq!(out, [9, 8, 7, 1, 2, 3, 200, 100, 50]);
    assert_eq!(
        gl.get_tex_image(
            T3D,
            9,
            PixelFormat::Rgb,
            PixelDataType::UnsignedByte,
            &mut out
        ),
        Err(GlError::InvalidValue)
    );
}

/// gluBuild3DMipmaps (GLU 1.3 §3.2): a 4x2x2 volume is level 0, then
/// 2x1x1 (each texel the average of a 2x2x2 box), then 1x1x1; a 3x3x5
/// volume is first scaled to 4x4x4 (the nearest powers of two). The
/// unpack modes are as they were afterwards, and the texture complete.
#[test]
fn glu_build_3d_mipmaps() {
    let mut gl = window(2, 2);
    gl.bind_texture(T3D, 1).unwrap();
    // Red = 10·(i + 4j + 8k), an exact ramp.
    let data: Vec<u8> = (0..16u8).flat_map(|n| [10 * n, 0, 0, 255]).collect();
    parvo_gl::glu::build_3d_mipmaps(
        &mut gl,
        BaseFormat::Rgba,
        [4, 2, 2],
        PixelFormat::Rgba,
        UB,
        &data,
    )
    .unwrap();
    gl.tex_parameter(T3D, TexParam::MinFilter(MinFilter::NearestMipmapNearest))
        .unwrap();
    let tex = gl.bound_object(T3D).unwrap();
    assert!(tex.is_complete());
    assert_eq!(tex.level_size(1), Some([2, 1, 1]));
    assert_eq!(tex.level_size(2), Some([1, 1, 1]));
    let red = |l: usize| -> Vec<u8> {
        tex.level(l)
            .unwrap()
            .texels()
            .iter()
            .map(|t| t[0])
            .collect()
    };
    // Child 0: i ∈ {0, 1}, all j, k: mean of 10·(i + 4j + 8k) = 10·(0.5 + 2 + 4) = 65.
    assert_eq!(red(1), [65, 85]);
    assert_eq!(red(2), [75]);
    // GL_UNPACK_IMAGE_HEIGHT 3 is the height (the same layout); it is
    // restored afterwards.
    gl.pixel_store(false, PixelStoreParam::ImageHeight, 3)
        .unwrap();
    let odd = vec![128u8; 3 * 3 * 5 * 4];
    parvo_gl::glu::build_3d_mipmaps(
        &mut gl,
        BaseFormat::Rgba,
        [3, 3, 5],
        PixelFormat::Rgba,
        UB,
        &odd,
    )
    .unwrap();
    assert_eq!(gl.state().pixels.unpack_modes.image_height, 3);
    let tex = gl.bound_object(T3D).unwrap();
    assert_eq!(tex.level_size(0), Some([4, 4, 4]));
    assert!(tex
        .level(0)
        .unwrap()
        .texels()
        .iter()
        .all(|t| *t == [128, 128, 128, 128]));
    assert!(tex.is_complete());
    assert_eq!(gl.state().unpack.alignment, 4);
    assert_eq!(
        parvo_gl::glu::build_3d_mipmaps(
            &mut gl,
            BaseFormat::Rgba,
            [3, 0, 5],
            PixelFormat::Rgba,
            UB,
            &odd
        ),
        Err(parvo_gl::glu::GluError::InvalidValue)
    );
}
