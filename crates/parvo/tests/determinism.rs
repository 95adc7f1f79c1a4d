//! The image does not depend on the number of threads: tiles are rasterized
//! in parallel but each walks its triangles in submission order, so the
//! order of fragments at every pixel is the order GL 1.5 §2.6 and §4.1
//! require, whatever the thread count.

mod common;

use common::*;
use parvo::cpu::Isa;
use parvo::pipeline::{
    self, Blend, BlendFactor, CompareFunc, DrawState, Primitive, TexEnv, TexEnvMode, TextureUnit,
    VertexInput,
};
use parvo::texture::{BaseFormat, Image, MagFilter, MinFilter, Texture};
use parvo::Framebuffer;
use std::sync::Arc;

const W: u32 = 203;
const H: u32 = 150;

/// An 8x8 RGBA texture with varied colours and alphas, sampled nearest.
fn texture() -> Arc<Texture> {
    let texels = (0..64u32)
        .map(|i| {
            let (x, y) = (i % 8, i / 8);
            [
                (x * 32) as u8,
                (y * 32) as u8,
                ((x ^ y) * 32) as u8,
                (64 + i * 3) as u8,
            ]
        })
        .collect();
    let mut tex = Texture::new();
    tex.set_level(
        0,
        BaseFormat::Rgba,
        Image::from_texels(8, 8, texels).unwrap(),
    )
    .unwrap();
    tex.sampler.min_filter = MinFilter::Nearest;
    tex.sampler.mag_filter = MagFilter::Nearest;
    Arc::new(tex)
}

/// `n` random triangles in eye space in front of the camera, some crossing
/// the near plane and the window edges.
fn triangles(rng: &mut Rng, n: usize) -> Vec<VertexInput> {
    let mut out = Vec::new();
    for _ in 0..n {
        let c = [
            rng.range(-6.0, 6.0),
            rng.range(-5.0, 5.0),
            rng.range(-20.0, -0.5),
        ];
        for _ in 0..3 {
            out.push(VertexInput {
                position: [
                    (c[0] + rng.range(-4.0, 4.0)) as f32,
                    (c[1] + rng.range(-4.0, 4.0)) as f32,
                    (c[2] + rng.range(-3.0, 3.0)) as f32,
                    1.0,
                ],
                color: std::array::from_fn(|_| rng.unit() as f32),
                texcoords: [[
                    rng.range(-1.0, 2.0) as f32,
                    rng.range(-1.0, 2.0) as f32,
                    0.0,
                    1.0,
                ]; parvo::MAX_TEXTURE_UNITS],
                ..Default::default()
            });
        }
    }
    out
}

/// Renders the busy scene: opaque textured triangles with the depth test,
/// translucent blended ones without depth writes, and alpha-tested
/// textured ones; returns colour bytes and depths.
fn render() -> (Vec<u8>, Vec<u32>) {
    render_with_isa(Isa::detect())
}

fn render_with_isa(isa: Isa) -> (Vec<u8>, Vec<u32>) {
    let mut rng = Rng(2024);
    let mut fb = Framebuffer::new(W, H).unwrap();
    let mut state = DrawState::new(W as i32, H as i32);
    state.isa = isa;
    state.transforms.projection = to_mat4(&perspective(55.0, W as f64 / H as f64, 0.7, 30.0));
    state.depth_test = Some(CompareFunc::Less);
    let unit = TextureUnit {
        texture: texture(),
        env: TexEnv {
            mode: TexEnvMode::Modulate,
            ..Default::default()
        },
    };

    state.units[0] = Some(unit.clone());
    pipeline::draw(
        &mut fb,
        &state,
        Primitive::Triangles,
        &triangles(&mut rng, 150),
    );

    state.units[0] = None;
    state.depth_write = false;
    state.blend = Some(Blend::func(
        BlendFactor::SrcAlpha,
        BlendFactor::OneMinusSrcAlpha,
    ));
    pipeline::draw(
        &mut fb,
        &state,
        Primitive::Triangles,
        &triangles(&mut rng, 150),
    );

    state.depth_write = true;
    state.blend = Some(Blend::func(BlendFactor::One, BlendFactor::One));
    state.units[0] = Some(unit);
    state.alpha_test = Some((CompareFunc::Greater, 0.4));
    pipeline::draw(
        &mut fb,
        &state,
        Primitive::TriangleStrip,
        &triangles(&mut rng, 100),
    );

    let depth = (0..H)
        .flat_map(|y| (0..W).map(move |x| (x, y)))
        .map(|(x, y)| fb.depth_at(x, y).to_bits())
        .collect();
    (fb.to_rgba8_top_down(), depth)
}

fn render_with_threads(n: usize) -> (Vec<u8>, Vec<u32>) {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .unwrap()
        .install(render)
}

// GL 1.5 §2.6 and §4.1 (fragments reach each pixel in primitive order):
// 1, 2 and 7 threads give bit-identical colour and depth buffers.
#[test]
fn thread_count_does_not_change_the_image() {
    let one = render_with_threads(1);
    let distinct: std::collections::HashSet<&[u8]> = one.0.chunks(4).collect();
    assert!(
        distinct.len() > 1000,
        "the scene is busy ({} colours)",
        distinct.len()
    );
    for n in [2, 7] {
        let other = render_with_threads(n);
        assert!(one.0 == other.0, "colour differs with {n} threads");
        assert!(one.1 == other.1, "depth differs with {n} threads");
    }
}

// The block loops compiled for SSE2, AVX2 and AVX-512 perform the same
// operations in the same order: every instruction set the CPU has gives
// bit-identical colour and depth buffers.
#[test]
fn instruction_set_does_not_change_the_image() {
    let base = render_with_isa(Isa::Baseline);
    for isa in [Isa::Avx2, Isa::Avx512] {
        if !isa.is_supported() {
            println!("{isa:?} not on this CPU");
            continue;
        }
        let other = render_with_isa(isa);
        assert!(base.0 == other.0, "colour differs under {isa:?}");
        assert!(base.1 == other.1, "depth differs under {isa:?}");
    }
}

/// `n` small translucent triangles blended over each other (their order
/// shows in every overlap), some crossing the near plane and the window.
fn blended_scene(rng: &mut Rng, n: usize) -> (DrawState, Vec<VertexInput>) {
    let mut state = DrawState::new(W as i32, H as i32);
    state.transforms.projection = to_mat4(&perspective(55.0, W as f64 / H as f64, 0.7, 30.0));
    state.blend = Some(Blend::func(
        BlendFactor::SrcAlpha,
        BlendFactor::OneMinusSrcAlpha,
    ));
    let mut out = Vec::new();
    for _ in 0..n {
        let c = [
            rng.range(-8.0, 8.0),
            rng.range(-6.0, 6.0),
            rng.range(-12.0, -0.2),
        ];
        let s = rng.range(0.05, 1.5);
        for _ in 0..3 {
            out.push(VertexInput {
                position: [
                    (c[0] + rng.range(-s, s)) as f32,
                    (c[1] + rng.range(-s, s)) as f32,
                    (c[2] + rng.range(-s, s)) as f32,
                    1.0,
                ],
                color: std::array::from_fn(|_| rng.unit() as f32),
                ..Default::default()
            });
        }
    }
    (state, out)
}

fn with_threads<T: Send>(n: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .unwrap()
        .install(f)
}

// A draw large enough for the geometry to run in many parallel chunks
// still reaches every pixel in submission order: one draw with 1, 2 and 7
// threads, and the same triangles as many small draws, are bit-identical.
#[test]
fn chunked_geometry_keeps_submission_order() {
    let (state, vertices) = blended_scene(&mut Rng(7), 20_000);
    let one_draw = || {
        let mut fb = Framebuffer::new(W, H).unwrap();
        pipeline::draw(&mut fb, &state, Primitive::Triangles, &vertices);
        // A second draw reuses the first one's buffers.
        pipeline::draw(&mut fb, &state, Primitive::Triangles, &vertices[..3000]);
        fb.to_rgba8_top_down()
    };
    let reference = with_threads(1, || {
        let mut fb = Framebuffer::new(W, H).unwrap();
        for small in vertices.chunks(300).chain(vertices[..3000].chunks(300)) {
            pipeline::draw(&mut fb, &state, Primitive::Triangles, small);
        }
        fb.to_rgba8_top_down()
    });
    let distinct: std::collections::HashSet<&[u8]> = reference.chunks(4).collect();
    assert!(distinct.len() > 1000, "busy ({} colours)", distinct.len());
    for n in [1, 2, 7] {
        assert!(
            with_threads(n, one_draw) == reference,
            "differs with {n} threads"
        );
    }
}

// draw_indexed transforms each vertex once; the picture is the one the
// expanded vertex list gives, flat shading's provoking vertex included.
#[test]
fn indexed_draw_matches_the_expanded_vertices() {
    let mut rng = Rng(99);
    let (mut state, vertices) = blended_scene(&mut rng, 3000);
    let indices: Vec<u32> = (0..12_000)
        .map(|_| (rng.unit() * vertices.len() as f64) as u32 % vertices.len() as u32)
        .collect();
    let expanded: Vec<VertexInput> = indices.iter().map(|&i| vertices[i as usize]).collect();
    for (mode, flat) in [
        (Primitive::Triangles, false),
        (Primitive::TriangleStrip, true),
        (Primitive::Quads, true),
    ] {
        state.shade_model = if flat {
            pipeline::ShadeModel::Flat
        } else {
            pipeline::ShadeModel::Smooth
        };
        let mut a = Framebuffer::new(W, H).unwrap();
        pipeline::draw_indexed(&mut a, &state, mode, &vertices, &indices);
        let mut b = Framebuffer::new(W, H).unwrap();
        pipeline::draw(&mut b, &state, mode, &expanded);
        assert!(
            a.to_rgba8_top_down() == b.to_rgba8_top_down(),
            "{mode:?} differs"
        );
    }
}

/// A mipmapped 16³ volume of varied colours (GL_LINEAR_MIPMAP_LINEAR) and
/// a mipmapped 32-texel 1D texture (GL_LINEAR_MIPMAP_NEAREST).
fn volume_and_line() -> (Arc<Texture>, Arc<Texture>) {
    let mut vol = Texture::new_3d();
    let px: Vec<[f32; 4]> = (0..16 * 16 * 16u32)
        .map(|n| {
            let (i, j, k) = (n % 16, n / 16 % 16, n / 256);
            [i as f32 / 15.0, j as f32 / 15.0, k as f32 / 15.0, 1.0]
        })
        .collect();
    vol.upload_3d(0, BaseFormat::Rgba, [16, 16, 16], Some(&px))
        .unwrap();
    vol.generate_mipmaps(false).unwrap();
    vol.sampler.min_filter = MinFilter::LinearMipmapLinear;
    let mut line = Texture::new_1d();
    let row: Vec<[f32; 4]> = (0..32)
        .map(|i| [(i % 5) as f32 / 4.0, (i % 3) as f32 / 2.0, 0.5, 1.0])
        .collect();
    line.upload(0, BaseFormat::Rgb, 32, 1, Some(&row)).unwrap();
    line.generate_mipmaps(false).unwrap();
    line.sampler.min_filter = MinFilter::LinearMipmapNearest;
    (Arc::new(vol), Arc::new(line))
}

/// Random triangles textured by a 3D texture on unit 0 (random r) and a
/// 1D texture on unit 1.
fn render_dims(isa: Isa) -> Vec<u8> {
    let mut rng = Rng(99);
    let mut fb = Framebuffer::new(W, H).unwrap();
    let mut state = DrawState::new(W as i32, H as i32);
    state.isa = isa;
    state.transforms.projection = to_mat4(&perspective(55.0, W as f64 / H as f64, 0.7, 30.0));
    state.depth_test = Some(CompareFunc::Less);
    let (vol, line) = volume_and_line();
    let env = TexEnv {
        mode: TexEnvMode::Modulate,
        ..Default::default()
    };
    state.units[0] = Some(TextureUnit { texture: vol, env });
    state.units[1] = Some(TextureUnit { texture: line, env });
    let mut tris = triangles(&mut rng, 200);
    for v in &mut tris {
        v.texcoords[0][2] = rng.range(-0.5, 1.5) as f32;
        v.texcoords[1] = [rng.range(-1.0, 2.0) as f32, 0.3, 0.0, 1.0];
    }
    pipeline::draw(&mut fb, &state, Primitive::Triangles, &tris);
    fb.to_rgba8_top_down()
}

// 1D and 3D units give the same bits for 1, 2 and 7 threads and for every
// instruction set (the 3D sampler is scalar, in a fixed order).
#[test]
fn one_d_and_three_d_units_are_deterministic() {
    let base = with_threads(1, || render_dims(Isa::Baseline));
    let distinct: std::collections::HashSet<&[u8]> = base.chunks(4).collect();
    assert!(distinct.len() > 1000, "busy ({} colours)", distinct.len());
    for n in [2, 7] {
        assert!(
            base == with_threads(n, || render_dims(Isa::detect())),
            "{n} threads"
        );
    }
    for isa in [Isa::Avx2, Isa::Avx512] {
        if isa.is_supported() {
            assert!(base == with_threads(1, || render_dims(isa)), "{isa:?}");
        }
    }
}

/// Overdraw counted in the stencil buffer (GL_INCR_WRAP where depth
/// passes, GL_DECR where it fails), the colour written only where the
/// count is odd, two user clip planes cutting the triangles: the stencil
/// values and the colour, per pixel.
fn render_stencilled() -> (Vec<u8>, Vec<u8>) {
    let mut rng = Rng(77);
    let mut fb = Framebuffer::new(W, H).unwrap();
    let mut state = DrawState::new(W as i32, H as i32);
    state.transforms.projection = to_mat4(&perspective(55.0, W as f64 / H as f64, 0.7, 30.0));
    state.depth_test = Some(CompareFunc::Less);
    state.clip_planes[1] = Some([0.3, 1.0, 0.0, 2.0]);
    state.clip_planes[5] = Some([-1.0, 0.2, 0.1, 4.0]);
    state.stencil = Some(pipeline::Stencil {
        zfail: pipeline::StencilOp::Decr,
        zpass: pipeline::StencilOp::IncrWrap,
        ..pipeline::Stencil::default()
    });
    pipeline::draw(
        &mut fb,
        &state,
        Primitive::Triangles,
        &triangles(&mut rng, 400),
    );
    state.stencil = Some(pipeline::Stencil {
        func: CompareFunc::Equal,
        reference: 1,
        value_mask: 1,
        ..pipeline::Stencil::default()
    });
    state.depth_test = None;
    pipeline::draw(
        &mut fb,
        &state,
        Primitive::Triangles,
        &triangles(&mut rng, 100),
    );
    let stencil = (0..H)
        .flat_map(|y| (0..W).map(move |x| (x, y)))
        .map(|(x, y)| fb.stencil_at(x, y))
        .collect();
    (fb.to_rgba8_top_down(), stencil)
}

// GL 1.5 §4.1.4: the stencil operations run per fragment in primitive
// order, so 1, 2 and 7 threads leave the same stencil values and colours
// (with user clip planes cutting the triangles, §2.11).
#[test]
fn thread_count_does_not_change_the_stencil() {
    let run = |n: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
            .install(render_stencilled)
    };
    let one = run(1);
    let distinct: std::collections::HashSet<u8> = one.1.iter().copied().collect();
    assert!(distinct.len() > 4, "the overdraw varies ({distinct:?})");
    for n in [2, 7] {
        let other = run(n);
        assert!(one.0 == other.0, "colour differs with {n} threads");
        assert!(one.1 == other.1, "stencil differs with {n} threads");
    }
}
