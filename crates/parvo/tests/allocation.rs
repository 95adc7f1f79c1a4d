//! A draw in steady state allocates nothing: the framebuffer keeps the
//! draw's buffers (transformed vertices, set-up triangles and their
//! planes, bins, clipper polygons) from one draw to the next.

mod common;

use common::*;
use parvo::pipeline::{
    self, CombineRgb, CombineSource, CompareFunc, DrawState, Primitive, TexEnv, TexEnvMode,
    TextureUnit, VertexInput,
};
use parvo::texture::{BaseFormat, Image, Texture};
use parvo::Framebuffer;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

/// The system allocator, counting the bytes asked for.
struct Counting;

static BYTES: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every call is forwarded unchanged to the system allocator.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        BYTES.fetch_add(layout.size(), Ordering::Relaxed);
        // SAFETY: the caller's contract is System's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: as above.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        BYTES.fetch_add(new_size, Ordering::Relaxed);
        // SAFETY: as above.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// A grid of `n` x `n` quads as an indexed triangle list over the window,
/// a little in perspective, some of it off screen (clipped).
fn grid(n: usize) -> (Vec<VertexInput>, Vec<u32>) {
    let mut vertices = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            let (u, v) = (i as f32 / n as f32, j as f32 / n as f32);
            vertices.push(VertexInput {
                position: [u * 2.6 - 1.3, v * 2.0 - 1.0, -2.0 - v, 1.0],
                texcoords: [[u, v, 0.0, 1.0]; parvo::MAX_TEXTURE_UNITS],
                ..Default::default()
            });
        }
    }
    let mut indices = Vec::new();
    let at = |i: usize, j: usize| (j * (n + 1) + i) as u32;
    for j in 0..n {
        for i in 0..n {
            indices.extend([at(i, j), at(i + 1, j), at(i + 1, j + 1)]);
            indices.extend([at(i, j), at(i + 1, j + 1), at(i, j + 1)]);
        }
    }
    (vertices, indices)
}

/// Bytes allocated while `f` runs.
fn allocated(f: impl FnOnce()) -> usize {
    let before = BYTES.load(Ordering::Relaxed);
    f();
    BYTES.load(Ordering::Relaxed) - before
}

#[test]
fn a_repeated_draw_allocates_nothing_for_its_geometry() {
    let (w, h) = (300, 200);
    let mut fb = Framebuffer::new(w, h).unwrap();
    let mut state = DrawState::new(w as i32, h as i32);
    state.transforms.projection = to_mat4(&perspective(60.0, 1.5, 0.5, 10.0));
    state.depth_test = Some(CompareFunc::Less);
    // 2 · 120² = 28 800 triangles: several segments and parallel chunks.
    let (vertices, indices) = grid(120);
    let expanded: Vec<VertexInput> = indices.iter().map(|&i| vertices[i as usize]).collect();
    let draw = |fb: &mut Framebuffer, state: &DrawState| {
        pipeline::draw_indexed(fb, state, Primitive::Triangles, &vertices, &indices);
        pipeline::draw(fb, state, Primitive::Triangles, &expanded);
    };
    draw(&mut fb, &state);
    let untextured = allocated(|| draw(&mut fb, &state));
    assert_eq!(
        untextured, 0,
        "bytes allocated by a repeated untextured draw"
    );

    let mut tex = Texture::new();
    let texels = (0..64u32)
        .map(|i| [i as u8 * 4, 255 - i as u8, 0, 255])
        .collect();
    tex.set_level(
        0,
        BaseFormat::Rgba,
        Image::from_texels(8, 8, texels).unwrap(),
    )
    .unwrap();
    state.units[0] = Some(TextureUnit {
        texture: Arc::new(tex),
        env: TexEnv::default(),
    });
    draw(&mut fb, &state);
    let textured = allocated(|| draw(&mut fb, &state));
    // The fragment stage resolves its units per draw, inline; the
    // geometry, megabytes of it, reuses its buffers: nothing is allocated.
    assert_eq!(textured, 0, "bytes allocated by repeated textured draws");

    // GL_COMBINE programs are resolved inline too, with the crossbar (unit
    // 1 reads unit 0's texels) and the primary colour kept per block.
    let mut combine = TexEnv {
        mode: TexEnvMode::Combine,
        ..TexEnv::default()
    };
    combine.combine.rgb_source = [
        CombineSource::TextureUnit(0),
        CombineSource::Previous,
        CombineSource::PrimaryColor,
    ];
    combine.combine.rgb = CombineRgb::Interpolate;
    let texture = state.units[0].as_ref().unwrap().texture.clone();
    state.units[1] = Some(TextureUnit {
        texture,
        env: combine,
    });
    draw(&mut fb, &state);
    let combined = allocated(|| draw(&mut fb, &state));
    assert_eq!(combined, 0, "bytes allocated by repeated combine draws");

    // Lighting is resolved inline as well, per vertex (two-sided, with a
    // secondary colour) and per pixel.
    let mut lighting = pipeline::Lighting::default();
    lighting.lights[0] = Some(pipeline::Light::initial(0));
    lighting.model.two_side = true;
    lighting.model.color_control = pipeline::ColorControl::SeparateSpecularColor;
    state.lighting = Some(lighting);
    draw(&mut fb, &state);
    let lit = allocated(|| draw(&mut fb, &state));
    assert_eq!(lit, 0, "bytes allocated by repeated lit draws");
    state.lighting.as_mut().unwrap().per_pixel = true;
    draw(&mut fb, &state);
    let per_pixel = allocated(|| draw(&mut fb, &state));
    assert_eq!(per_pixel, 0, "bytes allocated by repeated per-pixel draws");
    // A cube map (six faces' samplers resolved inline), with and without
    // the seamless filters, on unit 1 after a 2D unit.
    let mut cube = Texture::new_cube();
    for face in parvo::texture::CubeFace::ALL {
        let v = face.index() as f32 / 6.0;
        cube.upload_face(
            face,
            0,
            BaseFormat::Rgba,
            4,
            4,
            Some(&[[v, 0.5, 1.0 - v, 1.0]; 16]),
        )
        .unwrap();
    }
    cube.sampler.min_filter = parvo::texture::MinFilter::Linear;
    state.units[1] = Some(TextureUnit {
        texture: Arc::new(cube),
        env: TexEnv::default(),
    });
    for seamless in [false, true] {
        state.seamless_cube_map = seamless;
        draw(&mut fb, &state);
        let cubed = allocated(|| draw(&mut fb, &state));
        assert_eq!(
            cubed, 0,
            "bytes allocated by repeated cube map draws ({seamless})"
        );
    }

    // A bump unit (parvo's GL_BUMP_PARVO) is resolved inline too: a height
    // map on unit 2, sampled four times per pixel into the block's lanes,
    // with lighting (which it needs) per pixel.
    let texture = state.units[0].as_ref().unwrap().texture.clone();
    state.units[2] = Some(TextureUnit {
        texture,
        env: TexEnv {
            mode: TexEnvMode::Bump,
            ..TexEnv::default()
        },
    });
    assert!(state.lighting.is_some());
    draw(&mut fb, &state);
    let bumped = allocated(|| draw(&mut fb, &state));
    assert_eq!(bumped, 0, "bytes allocated by repeated bump-mapped draws");

    // The stencil test and two user clip planes that cut the grid (each
    // chunk's spare polygon is kept like its clipper polygon).
    state.stencil = Some(pipeline::Stencil {
        zpass: pipeline::StencilOp::IncrWrap,
        ..pipeline::Stencil::default()
    });
    state.clip_planes[0] = Some([1.0, 0.3, 0.0, 0.2]);
    state.clip_planes[4] = Some([-0.2, 1.0, 0.1, 0.5]);
    draw(&mut fb, &state);
    let stencilled = allocated(|| draw(&mut fb, &state));
    assert_eq!(
        stencilled, 0,
        "bytes allocated by repeated stencilled, clipped draws"
    );
}
