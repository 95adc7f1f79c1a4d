//! Cube maps through whole draws (ARB_texture_cube_map, GL 1.5 §3.8.6,
//! §3.8.8; ARB_seamless_cube_map): every pixel shows the face its
//! interpolated direction (s, t, r)/q selects by table 3.19, and every
//! filter gives the same bytes on every instruction set and thread count.

mod common;

use parvo::cpu::Isa;
use parvo::pipeline::{draw, DrawState, Primitive, TexEnv, TexEnvMode, TextureUnit, VertexInput};
use parvo::texture::{AreaFilter, BaseFormat, CubeFace, MagFilter, MinFilter, Texture, Wrap};
use parvo::Framebuffer;
use std::sync::Arc;

const SIZE: u32 = 96;

/// The colour of face `k` at level `l` of [`cube`]'s flat faces.
fn face_colour(k: usize, l: usize) -> [u8; 4] {
    [
        (30 + 40 * k) as u8,
        (20 * l) as u8,
        (200 - 30 * k) as u8,
        255,
    ]
}

/// An `n` x `n` cube map with all its levels: flat face colours, or (with
/// `pattern`) a checkerboard of the face colour and its darker half.
fn cube(n: u32, pattern: bool) -> Texture {
    let mut tex = Texture::new_cube();
    for face in CubeFace::ALL {
        let (mut side, mut level) = (n, 0);
        loop {
            let c = face_colour(face.index(), level).map(|v| v as f32 / 255.0);
            let px: Vec<[f32; 4]> = (0..side * side)
                .map(|p| {
                    let (i, j) = (p % side, p / side);
                    if pattern && (i / 2 + j / 2) % 2 == 1 {
                        [c[0] * 0.5, c[1] * 0.5, c[2] * 0.5, 1.0]
                    } else {
                        c
                    }
                })
                .collect();
            tex.upload_face(face, level, BaseFormat::Rgba, side, side, Some(&px))
                .unwrap();
            if side == 1 {
                break;
            }
            side /= 2;
            level += 1;
        }
    }
    tex.sampler.wrap_s = Wrap::ClampToEdge;
    tex.sampler.wrap_t = Wrap::ClampToEdge;
    tex
}

/// Draws the window-filling quad (corners bottom left first, counter-
/// clockwise) with unit 0's coordinates `st[k]` at corner k and depth
/// `w[k]` (the vertex is divided by it: a perspective quad when they
/// differ), the texture replacing the colour.
fn render(
    tex: &Texture,
    coords: [[f32; 4]; 4],
    w: [f32; 4],
    isa: Isa,
    seamless: bool,
) -> Vec<[u8; 4]> {
    let mut fb = Framebuffer::new(SIZE, SIZE).unwrap();
    let mut state = DrawState::new(SIZE as i32, SIZE as i32);
    state.isa = isa;
    state.seamless_cube_map = seamless;
    state.units[0] = Some(TextureUnit {
        texture: Arc::new(tex.clone()),
        env: TexEnv {
            mode: TexEnvMode::Replace,
            ..TexEnv::default()
        },
    });
    let corners = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]];
    let verts: Vec<VertexInput> = (0..4)
        .map(|k| {
            let mut v = VertexInput {
                position: [corners[k][0] * w[k], corners[k][1] * w[k], 0.0, w[k]],
                ..VertexInput::default()
            };
            v.texcoords[0] = coords[k];
            v
        })
        .collect();
    draw(&mut fb, &state, Primitive::Quads, &verts);
    fb.read_rgba8(0, 0, SIZE, SIZE)
}

/// Table 3.19's face of a direction, in f64, and how far it is from a tie
/// (the major magnitude's lead over the next, relative).
fn face_of(d: [f64; 3]) -> (usize, f64) {
    let a = d.map(f64::abs);
    let mut order = [0usize, 1, 2];
    order.sort_by(|&i, &j| a[j].partial_cmp(&a[i]).unwrap());
    let k = order[0];
    (2 * k + (d[k] < 0.0) as usize, (a[k] - a[order[1]]) / a[k])
}

/// GL 1.5 §3.8.6: through a draw, every pixel away from a face boundary
/// shows the face its interpolated direction selects — affine direction
/// fields across five faces each (the slices z = ±0.6 of the cube's
/// directions, x = ±0.5, y = ±0.4), and a projective one (q varying).
#[test]
fn every_pixel_shows_the_face_its_direction_selects() {
    let mut tex = cube(8, false);
    tex.sampler.min_filter = MinFilter::Nearest;
    tex.sampler.mag_filter = MagFilter::Nearest;
    let mut checked = 0;
    let fields: Vec<[[f32; 4]; 4]> = vec![
        // (s, t, r, q) at the four corners: s, t over [-2, 2], r fixed.
        [
            [-2.0, -2.0, 0.6, 1.0],
            [2.0, -2.0, 0.6, 1.0],
            [2.0, 2.0, 0.6, 1.0],
            [-2.0, 2.0, 0.6, 1.0],
        ],
        [
            [-2.0, -2.0, -0.6, 1.0],
            [2.0, -2.0, -0.6, 1.0],
            [2.0, 2.0, -0.6, 1.0],
            [-2.0, 2.0, -0.6, 1.0],
        ],
        [
            [0.5, -2.0, -2.0, 1.0],
            [0.5, 2.0, -2.0, 1.0],
            [0.5, 2.0, 2.0, 1.0],
            [0.5, -2.0, 2.0, 1.0],
        ],
        [
            [-0.5, -2.0, -2.0, 1.0],
            [-0.5, 2.0, -2.0, 1.0],
            [-0.5, 2.0, 2.0, 1.0],
            [-0.5, -2.0, 2.0, 1.0],
        ],
        [
            [-2.0, 0.4, -2.0, 1.0],
            [2.0, 0.4, -2.0, 1.0],
            [2.0, 0.4, 2.0, 1.0],
            [-2.0, 0.4, 2.0, 1.0],
        ],
        [
            [-2.0, -0.4, -2.0, 1.0],
            [2.0, -0.4, -2.0, 1.0],
            [2.0, -0.4, 2.0, 1.0],
            [-2.0, -0.4, 2.0, 1.0],
        ],
        // Projective: q from 0.5 to 2 (the direction is (s, t, r)/q; a
        // negative q would turn it round).
        [
            [-1.0, -1.0, 0.5, 0.5],
            [2.0, -2.0, 0.5, 2.0],
            [2.0, 2.0, -1.0, 1.0],
            [-1.5, 1.0, 0.3, 0.7],
        ],
    ];
    for coords in &fields {
        let img = render(&tex, *coords, [1.0; 4], Isa::detect(), false);
        for y in 0..SIZE {
            for x in 0..SIZE {
                // Bilinear interpolation of the corners at the pixel centre
                // (the quad is affine on the screen).
                let (u, v) = (
                    (x as f64 + 0.5) / SIZE as f64,
                    (y as f64 + 0.5) / SIZE as f64,
                );
                let c = |k: usize, i: usize| coords[k][i] as f64;
                // Two triangles (0, 1, 2) and (0, 2, 3): barycentric.
                let at = |i: usize| {
                    if u >= v {
                        c(0, i) + u * (c(1, i) - c(0, i)) + v * (c(2, i) - c(1, i))
                    } else {
                        c(0, i) + v * (c(3, i) - c(0, i)) + u * (c(2, i) - c(3, i))
                    }
                };
                if (u - v).abs() < 2.0 / SIZE as f64 {
                    continue; // on the diagonal, either triangle
                }
                let q = at(3);
                let d = [at(0) / q, at(1) / q, at(2) / q];
                let (face, lead) = face_of(d);
                if lead < 0.02 {
                    continue;
                }
                let got = img[(y * SIZE + x) as usize];
                assert_eq!(
                    got,
                    face_colour(face, 0),
                    "pixel ({x}, {y}) direction {d:?}"
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 40_000, "{checked}");
}

/// Every min and mag filter, wrap mode, anisotropy, EWA and the seamless
/// option on a perspective view of a direction field that sweeps across
/// all six faces with λ from magnification to the last level: the same
/// bytes on every instruction set (ARCHITECTURE.md's rule).
#[test]
fn every_filter_gives_the_same_bytes_on_every_instruction_set() {
    let mut tex = cube(32, true);
    // (s, t, r, q) with q varying: the directions turn through more than
    // 180° over the quad; the vertex depths make it perspective.
    let coords = [
        [-3.0, -1.0, 1.0, 1.0],
        [3.0, -1.5, 0.5, 1.0],
        [2.0, 2.5, -2.0, 0.8],
        [-1.0, 2.0, -3.0, 1.2],
    ];
    let w = [1.0, 1.0, 6.0, 6.0];
    let mut distinct = std::collections::HashSet::new();
    for min in [
        MinFilter::Nearest,
        MinFilter::Linear,
        MinFilter::NearestMipmapNearest,
        MinFilter::LinearMipmapNearest,
        MinFilter::NearestMipmapLinear,
        MinFilter::LinearMipmapLinear,
    ] {
        for (mag, aniso, area) in [
            (MagFilter::Nearest, 1.0, AreaFilter::None),
            (MagFilter::Linear, 1.0, AreaFilter::None),
            (MagFilter::Linear, 8.0, AreaFilter::None),
            (MagFilter::Linear, 1.0, AreaFilter::Ewa),
        ] {
            for wrap in [Wrap::ClampToEdge, Wrap::Repeat, Wrap::ClampToBorder] {
                tex.sampler.min_filter = min;
                tex.sampler.mag_filter = mag;
                tex.sampler.max_anisotropy = aniso;
                tex.sampler.area_filter = area;
                tex.sampler.wrap_s = wrap;
                tex.sampler.wrap_t = wrap;
                for seamless in [false, true] {
                    let base = render(&tex, coords, w, Isa::Baseline, seamless);
                    for isa in [Isa::Avx2, Isa::Avx512] {
                        if isa.is_supported() {
                            let got = render(&tex, coords, w, isa, seamless);
                            assert!(
                                got == base,
                                "{min:?} {mag:?} {aniso} {area:?} {wrap:?} seamless {seamless} {isa:?}"
                            );
                        }
                    }
                    distinct.insert(base);
                }
            }
        }
    }
    // The filters do differ.
    assert!(distinct.len() > 40, "{}", distinct.len());
}

/// Bad directions (q through 0 and negative, huge and zero coordinates)
/// never panic and give the same bytes on every instruction set.
#[test]
fn bad_directions_are_harmless() {
    let mut tex = cube(16, true);
    tex.sampler.min_filter = MinFilter::LinearMipmapLinear;
    for (coords, w) in [
        (
            [
                [0.0, 0.0, 0.0, 1.0],
                [1e30, 0.0, 0.0, -1.0],
                [0.0, -1e30, 3e38, 0.0],
                [0.0, 0.0, 0.0, 0.0],
            ],
            [1.0, 1.0, 1.0, 1.0],
        ),
        (
            [
                [-1.0, 0.5, 1.0, -1.0],
                [1.0, 0.5, 1.0, 1.0],
                [1.0, -0.5, 1.0, 1.0],
                [-1.0, -0.5, 1.0, -1.0],
            ],
            [1.0, 1.0, 4.0, 4.0],
        ),
    ] {
        for seamless in [false, true] {
            for aniso in [1.0, 16.0] {
                tex.sampler.max_anisotropy = aniso;
                let base = render(&tex, coords, w, Isa::Baseline, seamless);
                for isa in [Isa::Avx2, Isa::Avx512] {
                    if isa.is_supported() {
                        assert!(render(&tex, coords, w, isa, seamless) == base);
                    }
                }
            }
        }
    }
}

/// An incomplete cube map is not resolved: the unit is as if disabled
/// (GL 1.5 §3.8.10; the GL layer leaves such a unit out of the draw, and
/// the engine refuses it too), so the fragment keeps its colour.
#[test]
fn an_unresolvable_cube_map_leaves_the_unit_out() {
    let mut tex = Texture::new_cube();
    tex.upload_face(
        CubeFace::PositiveX,
        0,
        BaseFormat::Rgba,
        4,
        4,
        Some(&[[1.0; 4]; 16]),
    )
    .unwrap();
    assert!(!tex.is_complete());
    let img = render(
        &tex,
        [[0.0, 0.0, 1.0, 1.0]; 4],
        [1.0; 4],
        Isa::detect(),
        false,
    );
    // The vertex colour (white) passes through untextured.
    assert!(
        img.iter().all(|&p| p == [255, 255, 255, 255]),
        "{:?}",
        img[0]
    );
}

/// ARCHITECTURE.md's other rule: one image for every thread count, on a
/// cube map draw under the mipmap filters with the seamless option.
#[test]
fn thread_count_does_not_change_the_image() {
    let mut tex = cube(32, true);
    tex.sampler.min_filter = MinFilter::LinearMipmapLinear;
    let coords = [
        [-3.0, -1.0, 1.0, 1.0],
        [3.0, -1.5, 0.5, 1.0],
        [2.0, 2.5, -2.0, 0.8],
        [-1.0, 2.0, -3.0, 1.2],
    ];
    for seamless in [false, true] {
        let with_threads = |n: usize| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .unwrap()
                .install(|| render(&tex, coords, [1.0, 1.0, 6.0, 6.0], Isa::detect(), seamless))
        };
        let one = with_threads(1);
        assert!(
            with_threads(2) == one && with_threads(5) == one,
            "seamless {seamless}"
        );
    }
}
