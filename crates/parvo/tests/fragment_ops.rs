//! Per-fragment operations through `pipeline::draw`, with exact expected
//! bytes: the scissor test (GL 1.5 §4.1.2), the alpha test (§4.1.4), the
//! depth test (§4.1.5) and glDepthRange (§2.11.1), blending (§4.1.7) and
//! the colour mask (§4.2.2).

use parvo::framebuffer::Clear;
use parvo::pipeline::{self, Blend, BlendFactor, CompareFunc, DrawState, Primitive, VertexInput};
use parvo::Framebuffer;

const N: u32 = 16;

/// The eight comparison functions with, for incoming values below, equal
/// to and above the reference, whether each passes (GL 1.5 §4.1.4, §4.1.5).
const FUNCS: [(CompareFunc, [bool; 3]); 8] = [
    (CompareFunc::Never, [false, false, false]),
    (CompareFunc::Less, [true, false, false]),
    (CompareFunc::Equal, [false, true, false]),
    (CompareFunc::LessEqual, [true, true, false]),
    (CompareFunc::Greater, [false, false, true]),
    (CompareFunc::NotEqual, [true, false, true]),
    (CompareFunc::GreaterEqual, [false, true, true]),
    (CompareFunc::Always, [true, true, true]),
];

/// A window-aligned rectangle [x0, x1) x [y0, y1) of an N x N window as a
/// GL_QUADS quad at NDC depth `z` with colour `c` (identity matrices).
fn rect(x0: u32, y0: u32, x1: u32, y1: u32, z: f32, c: [f32; 4]) -> [VertexInput; 4] {
    let ndc = |v: u32| 2.0 * v as f32 / N as f32 - 1.0;
    [(x0, y0), (x1, y0), (x1, y1), (x0, y1)].map(|(x, y)| VertexInput {
        position: [ndc(x), ndc(y), z, 1.0],
        color: c,
        ..Default::default()
    })
}

fn clear(fb: &mut Framebuffer, color: [f32; 4], depth: f32) {
    fb.clear(&Clear {
        color: Some(color),
        color_mask: [true; 4],
        depth: Some(depth),
        scissor: None,
    });
}

fn quads(fb: &mut Framebuffer, state: &DrawState, rects: &[[VertexInput; 4]]) {
    let v: Vec<VertexInput> = rects.iter().flatten().copied().collect();
    pipeline::draw(fb, state, Primitive::Quads, &v);
}

const RED: [u8; 4] = [255, 0, 0, 255];
const GREEN: [u8; 4] = [0, 255, 0, 255];

/// Three columns at depths 0.25, 0.5 and 0.75 drawn over depth 0.5.
fn depth_columns() -> [[VertexInput; 4]; 3] {
    let g = [0.0, 1.0, 0.0, 1.0];
    [
        rect(0, 0, 4, N, -0.5, g),
        rect(4, 0, 8, N, 0.0, g),
        rect(8, 0, 12, N, 0.5, g),
    ]
}

// GL 1.5 §4.1.5: each depth function against a stored 0.5, with depth
// writes on and off; only passing fragments are drawn and (with the mask
// on) write their depth.
#[test]
fn depth_functions() {
    for (func, pass) in FUNCS {
        for write in [true, false] {
            let mut fb = Framebuffer::new(N, N).unwrap();
            clear(&mut fb, [1.0, 0.0, 0.0, 1.0], 0.5);
            let mut state = DrawState::new(N as i32, N as i32);
            state.depth_test = Some(func);
            state.depth_write = write;
            quads(&mut fb, &state, &depth_columns());
            for (col, z) in [(1, 0.25), (5, 0.5), (9, 0.75)] {
                let k = col / 4;
                let want = if pass[k as usize] { GREEN } else { RED };
                let want_z = if pass[k as usize] && write { z } else { 0.5 };
                for y in [0, 7, 15] {
                    assert_eq!(fb.pixel(col, y), want, "{func:?} write={write} column {k}");
                    assert_eq!(
                        fb.depth_at(col, y),
                        want_z,
                        "{func:?} write={write} column {k}"
                    );
                }
            }
            assert_eq!(fb.pixel(13, 3), RED);
            assert_eq!(fb.depth_at(13, 3), 0.5);
        }
    }
}

// GL 1.5 §4.1.5: with the depth test disabled, fragments pass and the depth
// buffer is not updated.
#[test]
fn disabled_depth_test_neither_tests_nor_writes() {
    let mut fb = Framebuffer::new(N, N).unwrap();
    clear(&mut fb, [1.0, 0.0, 0.0, 1.0], 0.5);
    let state = DrawState::new(N as i32, N as i32);
    quads(&mut fb, &state, &depth_columns());
    for col in [1, 5, 9] {
        assert_eq!(fb.pixel(col, 4), GREEN);
        assert_eq!(fb.depth_at(col, 4), 0.5);
    }
}

// GL 1.5 §2.11.1: glDepthRange maps NDC z ∈ [−1, 1] onto [near, far].
#[test]
fn depth_range_maps_window_z() {
    let mut fb = Framebuffer::new(N, N).unwrap();
    let mut state = DrawState::new(N as i32, N as i32);
    state.viewport.near = 0.25;
    state.viewport.far = 0.75;
    state.depth_test = Some(CompareFunc::Always);
    let g = [0.0, 1.0, 0.0, 1.0];
    quads(
        &mut fb,
        &state,
        &[
            rect(0, 0, 4, N, -1.0, g),
            rect(4, 0, 8, N, 0.0, g),
            rect(8, 0, 12, N, 1.0, g),
        ],
    );
    assert_eq!(fb.depth_at(1, 1), 0.25);
    assert_eq!(fb.depth_at(5, 1), 0.5);
    assert_eq!(fb.depth_at(9, 1), 0.75);
    // A reversed range (near > far) is allowed.
    state.viewport.near = 1.0;
    state.viewport.far = 0.0;
    quads(&mut fb, &state, &[rect(0, 0, 4, N, -0.5, g)]);
    assert_eq!(fb.depth_at(1, 1), 0.75);
}

// GL 1.5 §4.1.4: each alpha function against reference 0.5, for fragments
// of alpha 0.25, 0.5 and 0.75.
#[test]
fn alpha_functions() {
    for (func, pass) in FUNCS {
        let mut fb = Framebuffer::new(N, N).unwrap();
        let mut state = DrawState::new(N as i32, N as i32);
        state.alpha_test = Some((func, 0.5));
        let rects = [0.25, 0.5, 0.75]
            .map(|a| [0.0, 1.0, 0.0, a])
            .iter()
            .enumerate()
            .map(|(k, &c)| rect(4 * k as u32, 0, 4 * k as u32 + 4, N, 0.0, c))
            .collect::<Vec<_>>();
        quads(&mut fb, &state, &rects);
        for (k, a) in [64u8, 128, 191].into_iter().enumerate() {
            let want = if pass[k] { [0, 255, 0, a] } else { [0; 4] };
            assert_eq!(fb.pixel(4 * k as u32 + 1, 8), want, "{func:?} alpha {a}");
        }
    }
}

// GL 1.5 §4.1: the alpha test precedes the depth test, so a fragment that
// fails it writes no depth and hides nothing behind it.
#[test]
fn alpha_rejected_fragments_write_no_depth() {
    let mut fb = Framebuffer::new(N, N).unwrap();
    let mut state = DrawState::new(N as i32, N as i32);
    state.depth_test = Some(CompareFunc::Less);
    state.alpha_test = Some((CompareFunc::Greater, 0.5));
    quads(
        &mut fb,
        &state,
        &[rect(0, 0, N, N, -0.5, [1.0, 0.0, 0.0, 0.25])],
    );
    assert_eq!(fb.depth_at(3, 3), 1.0);
    quads(
        &mut fb,
        &state,
        &[rect(0, 0, N, N, 0.5, [0.0, 1.0, 0.0, 1.0])],
    );
    assert_eq!(fb.pixel(3, 3), GREEN);
    assert_eq!(fb.depth_at(3, 3), 0.75);
}

fn blended(clear_to: [f32; 4], blend: Blend, src: [f32; 4], mask: [bool; 4]) -> [u8; 4] {
    let mut fb = Framebuffer::new(N, N).unwrap();
    clear(&mut fb, clear_to, 1.0);
    let mut state = DrawState::new(N as i32, N as i32);
    state.blend = Some(blend);
    state.color_mask = mask;
    quads(&mut fb, &state, &[rect(2, 2, 10, 10, 0.0, src)]);
    assert_eq!(
        fb.pixel(12, 12),
        clear_to.map(parvo::color::unorm8),
        "outside untouched"
    );
    fb.pixel(5, 5)
}

// GL 1.5 §4.1.7, tables 4.1 and 4.2: source and destination factors, the
// destination read back from the 8-bit buffer, the result clamped.
#[test]
fn blend_functions_exact_bytes() {
    use BlendFactor::*;
    let all = [true; 4];
    let b = Blend::func;
    assert_eq!(
        blended(
            [0.0, 0.0, 1.0, 1.0],
            b(SrcAlpha, OneMinusSrcAlpha),
            [1.0, 0.0, 0.0, 0.25],
            all
        ),
        [64, 0, 191, 207]
    );
    assert_eq!(
        blended([0.6, 0.2, 0.0, 0.6], b(One, One), [0.6, 0.2, 0.0, 0.6], all),
        [255, 102, 0, 255]
    );
    // DST_COLOR, ZERO modulates by the stored bytes (128, 255, 51, 255).
    assert_eq!(
        blended(
            [128.0 / 255.0, 1.0, 0.2, 1.0],
            b(DstColor, Zero),
            [0.25; 4],
            all
        ),
        [32, 64, 13, 64]
    );
    // SRC_ALPHA_SATURATE: f = min(As, 1 − Ad) on RGB, 1 on alpha.
    assert_eq!(
        blended(
            [0.0, 0.0, 0.0, 128.0 / 255.0],
            b(SrcAlphaSaturate, One),
            [1.0, 1.0, 1.0, 0.8],
            all
        ),
        [127, 127, 127, 255]
    );
    // ZERO, ONE_MINUS_SRC_COLOR.
    assert_eq!(
        blended(
            [1.0, 1.0, 1.0, 1.0],
            b(Zero, OneMinusSrcColor),
            [0.25, 0.5, 1.0, 0.0],
            all
        ),
        [191, 128, 0, 255]
    );
}

// GL 1.5 §4.2.2: glColorMask keeps the masked channels, with and without
// blending.
#[test]
fn color_mask_keeps_masked_channels() {
    let keep = [true, false, true, false];
    let under = [0.2, 0.4, 0.6, 0.8];
    let replace = Blend::func(BlendFactor::One, BlendFactor::Zero);
    assert_eq!(
        blended(under, replace, [1.0; 4], keep),
        [255, 102, 255, 204]
    );
    let add = Blend::func(BlendFactor::One, BlendFactor::One);
    assert_eq!(
        blended(under, add, [0.2; 4], [false, true, false, true]),
        [51, 153, 153, 255]
    );
    let mut fb = Framebuffer::new(N, N).unwrap();
    let mut state = DrawState::new(N as i32, N as i32);
    state.color_mask = [false; 4];
    state.depth_test = Some(CompareFunc::Always);
    quads(&mut fb, &state, &[rect(0, 0, N, N, 0.0, [1.0; 4])]);
    assert_eq!(fb.pixel(4, 4), [0; 4]);
    assert_eq!(
        fb.depth_at(4, 4),
        0.5,
        "the colour mask does not mask depth"
    );
}

// GL 1.5 §4.1.2: only pixels inside the scissor rectangle are drawn.
#[test]
fn scissor_rectangle() {
    let mut fb = Framebuffer::new(N, N).unwrap();
    let mut state = DrawState::new(N as i32, N as i32);
    state.scissor = Some([2, 3, 5, 4]);
    quads(&mut fb, &state, &[rect(0, 0, N, N, 0.0, [1.0; 4])]);
    for y in 0..N {
        for x in 0..N {
            let inside = (2..7).contains(&x) && (3..7).contains(&y);
            assert_eq!(
                fb.pixel(x, y),
                if inside { [255; 4] } else { [0; 4] },
                "({x}, {y})"
            );
        }
    }
    state.scissor = Some([20, 0, 5, 5]);
    let mut fb = Framebuffer::new(N, N).unwrap();
    quads(&mut fb, &state, &[rect(0, 0, N, N, 0.0, [1.0; 4])]);
    assert!(fb.to_rgba8_top_down().iter().all(|&b| b == 0));
}
