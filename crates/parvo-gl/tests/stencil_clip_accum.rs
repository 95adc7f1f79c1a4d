//! The stencil buffer, user clip planes and the accumulation buffer
//! through the Rust API, on exact values: the stencil operations a draw
//! performs (GL 1.5 §4.1.4–4.1.5), the pixels on each side of an oblique
//! clip plane and the plane's eye-space storage (§2.11), and glAccum's
//! results in the buffer and the colour buffer (§4.2.4).

use parvo::accum::AccumOp;
use parvo::pipeline::{CompareFunc, Primitive, StencilOp};
use parvo_gl::{Cap, ClearMask, Context, GlError};

const SIZE: u32 = 64;

/// A window-filling quad in the current colour (identity transforms).
fn full_quad(gl: &mut Context) {
    gl.begin(Primitive::Quads).unwrap();
    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        gl.vertex2f(x, y);
    }
    gl.end().unwrap();
}

/// Pixel (x, y)'s centre in normalized device coordinates.
fn ndc(x: u32, y: u32) -> (f64, f64) {
    let c = |v: u32| (v as f64 + 0.5) / (SIZE as f64 / 2.0) - 1.0;
    (c(x), c(y))
}

/// GL 1.5 §4.1.4: each draw's fragments take zpass where the test passes
/// (GL_EQUAL 3 then GL_INCR_WRAP to 4), fail where it fails (GL_INVERT),
/// and only passing fragments write colour; the write mask keeps the
/// other bits; glClear of the stencil honours the scissor.
#[test]
fn a_draw_performs_the_stencil_operations() {
    let mut gl = Context::new(SIZE, SIZE).unwrap();
    assert_eq!(gl.stencil_bits(), 8);
    gl.clear_stencil(3).unwrap();
    gl.clear(ClearMask::STENCIL | ClearMask::COLOR).unwrap();
    // A scissored clear to 0x80 of the left half.
    gl.enable(Cap::ScissorTest).unwrap();
    gl.scissor(0, 0, 32, 64).unwrap();
    gl.clear_stencil(0x80).unwrap();
    gl.clear(ClearMask::STENCIL).unwrap();
    gl.disable(Cap::ScissorTest).unwrap();
    assert_eq!(gl.framebuffer().stencil_at(31, 5), 0x80);
    assert_eq!(gl.framebuffer().stencil_at(32, 5), 3);

    gl.enable(Cap::StencilTest).unwrap();
    gl.stencil_func(CompareFunc::Equal, 3, 0xFF).unwrap();
    gl.stencil_op(StencilOp::Invert, StencilOp::Keep, StencilOp::IncrWrap)
        .unwrap();
    gl.color3f(1.0, 0.0, 0.0);
    full_quad(&mut gl);
    let fb = gl.framebuffer();
    // Right half passed: 3 + 1, red; left half failed: !0x80, black.
    assert_eq!(fb.stencil_at(40, 40), 4);
    assert_eq!(fb.pixel(40, 40), [255, 0, 0, 255]);
    assert_eq!(fb.stencil_at(10, 40), 0x7F);
    assert_eq!(fb.pixel(10, 40), [0, 0, 0, 0]);

    // The write mask 0xF0 over 0x7F and 4 with GL_REPLACE of 0xAB.
    gl.stencil_func(CompareFunc::Always, 0xAB, 0xFF).unwrap();
    gl.stencil_op(StencilOp::Keep, StencilOp::Keep, StencilOp::Replace)
        .unwrap();
    gl.stencil_mask(0xF0).unwrap();
    full_quad(&mut gl);
    assert_eq!(gl.framebuffer().stencil_at(10, 40), 0xAF);
    assert_eq!(gl.framebuffer().stencil_at(40, 40), 0xA4);

    // Without a stencil buffer the test passes and nothing is written.
    gl.set_stencil_buffer(false);
    assert_eq!(gl.stencil_bits(), 0);
    gl.stencil_func(CompareFunc::Never, 0, 0xFF).unwrap();
    gl.color3f(0.0, 1.0, 0.0);
    full_quad(&mut gl);
    assert_eq!(gl.framebuffer().pixel(10, 40), [0, 255, 0, 255]);
    assert_eq!(gl.framebuffer().stencil_at(10, 40), 0xAF);
}

/// GL 1.5 §4.1.5: with the depth test on, a stencil pass whose depth test
/// fails takes zfail, and a depth pass zpass.
#[test]
fn depth_results_choose_zfail_and_zpass() {
    let mut gl = Context::new(SIZE, SIZE).unwrap();
    gl.clear(ClearMask::STENCIL | ClearMask::DEPTH).unwrap();
    gl.enable(Cap::DepthTest).unwrap();
    gl.enable(Cap::StencilTest).unwrap();
    gl.stencil_op(StencilOp::Keep, StencilOp::Decr, StencilOp::Incr)
        .unwrap();
    // First quad at z = 0 passes everywhere (depth 0.5 < 1): 1.
    full_quad(&mut gl);
    // Second at z = 0.5 (depth 0.75) fails the depth test: decr to 0.
    gl.begin(Primitive::Quads).unwrap();
    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        gl.vertex3f(x, y, 0.5);
    }
    gl.end().unwrap();
    assert_eq!(gl.framebuffer().stencil_at(1, 1), 0);
    // Decr again clamps at 0; a third at z = -0.5 passes: 1.
    gl.begin(Primitive::Quads).unwrap();
    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        gl.vertex3f(x, y, 0.5);
    }
    gl.end().unwrap();
    assert_eq!(gl.framebuffer().stencil_at(1, 1), 0);
    gl.begin(Primitive::Quads).unwrap();
    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        gl.vertex3f(x, y, -0.5);
    }
    gl.end().unwrap();
    assert_eq!(gl.framebuffer().stencil_at(63, 63), 1);
}

/// GL 1.5 §2.11: a window-filling quad under the oblique plane
/// x + 2y − 0.25 ≥ 0 covers exactly the pixels whose centres are on the
/// kept side (a pixel is never further than its half-diagonal from the
/// line, so the band |d| < 0.05 is the only one left to the rasterizer).
#[test]
fn oblique_plane_keeps_the_pixels_on_its_side() {
    let mut gl = Context::new(SIZE, SIZE).unwrap();
    gl.clip_plane(0, [1.0, 2.0, 0.0, -0.25]).unwrap();
    gl.enable(Cap::ClipPlane(0)).unwrap();
    gl.color3f(1.0, 1.0, 1.0);
    full_quad(&mut gl);
    let (mut kept, mut cut) = (0, 0);
    for y in 0..SIZE {
        for x in 0..SIZE {
            let (nx, ny) = ndc(x, y);
            let d = nx + 2.0 * ny - 0.25;
            let drawn = gl.framebuffer().pixel(x, y)[0] == 255;
            if d > 0.05 {
                assert!(drawn, "({x}, {y}) kept side");
                kept += 1;
            } else if d < -0.05 {
                assert!(!drawn, "({x}, {y}) clipped side");
                cut += 1;
            } else if d > 0.0 {
                // Centre inside: the clipped polygon's edge is the line
                // itself, and the top-left rule draws the centre.
                assert!(drawn || d < 1e-6, "({x}, {y}) centre inside by {d}");
            }
        }
    }
    assert!(kept > 1000 && cut > 1000);
}

/// GL 1.5 §2.11: the plane is stored as p · M⁻¹ for the modelview of the
/// time of glClipPlane, and later modelview changes do not move it; the
/// index past 5 is GL_INVALID_ENUM.
#[test]
fn plane_is_stored_in_eye_space() {
    let mut gl = Context::new(8, 8).unwrap();
    gl.translatef(0.5, 0.0, 0.0).unwrap();
    gl.scalef(2.0, 1.0, 1.0).unwrap();
    // Object x ≥ 0 is eye x ≥ 0.5: (1, 0, 0, 0) · M⁻¹ = (0.5, 0, 0, −0.25).
    gl.clip_plane(3, [1.0, 0.0, 0.0, 0.0]).unwrap();
    assert_eq!(gl.get_clip_plane(3), Ok([0.5, 0.0, 0.0, -0.25]));
    assert_eq!(gl.clip_plane(6, [0.0; 4]), Err(GlError::InvalidEnum));
    assert_eq!(gl.get_clip_plane(6), Err(GlError::InvalidEnum));
    assert_eq!(gl.enable(Cap::ClipPlane(6)), Err(GlError::InvalidEnum));
    gl.enable(Cap::ClipPlane(3)).unwrap();
    // Drawn under the identity: only eye x ≥ 0.5 (window x ≥ 6) is kept.
    gl.load_identity().unwrap();
    gl.color3f(1.0, 1.0, 1.0);
    full_quad(&mut gl);
    for x in 0..8 {
        let drawn = gl.framebuffer().pixel(x, 3)[0] == 255;
        assert_eq!(drawn, x >= 6, "x = {x}");
    }
    // A point on the cut side is dropped whole, one on the kept side drawn.
    gl.clear(ClearMask::COLOR).unwrap();
    gl.begin(Primitive::Points).unwrap();
    gl.vertex2f(0.4, 0.0); // eye x 0.4 < 0.5: dropped
    gl.vertex2f(0.9, 0.0);
    gl.end().unwrap();
    assert_eq!(gl.framebuffer().pixel(5, 4), [0, 0, 0, 0]);
    assert_eq!(gl.framebuffer().pixel(7, 4), [255, 255, 255, 255]);
}

/// GL 1.5 §4.2.4 through the context: GL_INVALID_OPERATION without a
/// buffer; GL_LOAD, GL_ACCUM, GL_MULT, GL_ADD on the colour's exact
/// values; GL_RETURN into the colour buffer; the buffer follows resize.
#[test]
fn accum_through_the_context() {
    let mut gl = Context::new(4, 4).unwrap();
    assert_eq!(gl.accum_bits(), 0);
    assert_eq!(
        gl.accum(AccumOp::Accum(1.0)),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(gl.get_error(), Some(GlError::InvalidOperation));
    gl.set_accum_buffer(true);
    assert_eq!(gl.accum_bits(), 16);
    // 51/255 = 0.2 exactly as the colour reads.
    gl.clear_color(0.2, 0.4, 0.6, 0.8).unwrap();
    gl.clear(ClearMask::COLOR).unwrap();
    gl.accum(AccumOp::Load(1.0)).unwrap();
    gl.accum(AccumOp::Accum(-0.5)).unwrap();
    gl.accum(AccumOp::Mult(2.0)).unwrap();
    gl.accum(AccumOp::Add(0.1)).unwrap();
    let v = gl.accum_buffer().unwrap().value(2, 3);
    for (got, want) in v.iter().zip([0.3, 0.5, 0.7, 0.9]) {
        assert!((got - want).abs() < 1.5 / 32767.0, "{v:?}");
    }
    gl.accum(AccumOp::Return(1.0)).unwrap();
    // 0.3 → 76.5 rounds either way at 16 bits; the others are clear.
    let p = gl.framebuffer().pixel(1, 1);
    assert!(p[0] == 76 || p[0] == 77);
    assert_eq!(&p[1..], &[128, 179, 230]);
    gl.clear_accum(1.0, 1.0, 1.0, 1.0).unwrap();
    gl.clear(ClearMask::ACCUM).unwrap();
    assert_eq!(gl.accum_buffer().unwrap().value(0, 0), [1.0; 4]);
    gl.resize(6, 5).unwrap();
    assert_eq!(gl.accum_buffer().unwrap().width(), 6);
    assert_eq!(gl.accum_buffer().unwrap().value(5, 4), [0.0; 4]);
}
