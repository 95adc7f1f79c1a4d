//! Blending beyond glBlendFunc and the logical operation through the Rust
//! API (GL 1.5 §4.1.7, §4.1.10): state, errors and a whole draw.

use parvo::pipeline::{BlendEquation, BlendFactor, LogicOp, Primitive};
use parvo_gl::{Cap, ClearMask, Context, FragCap, GlError};

/// GL 1.5 §4.1.7: GL_SRC_ALPHA_SATURATE is a source factor only; the
/// commands are refused between glBegin and glEnd; refused commands change
/// nothing; glBlendColor clamps.
#[test]
fn state_and_errors_per_4_1_7() {
    let mut gl = Context::new(4, 4).unwrap();
    use BlendFactor::*;
    assert_eq!(
        gl.blend_func_separate(One, SrcAlphaSaturate, One, One),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(gl.get_error(), Some(GlError::InvalidEnum));
    assert_eq!(gl.state().blend.dst, Zero);
    gl.blend_func_separate(SrcAlphaSaturate, ConstantColor, Zero, DstAlpha)
        .unwrap();
    let b = gl.state().blend;
    assert_eq!(
        (b.src, b.dst, b.src_alpha, b.dst_alpha),
        (SrcAlphaSaturate, ConstantColor, Zero, DstAlpha)
    );
    gl.blend_color(-0.5, 0.25, 1.5, f32::NAN).unwrap();
    assert_eq!(gl.state().blend.color, [0.0, 0.25, 1.0, 0.0]);
    gl.begin(Primitive::Triangles).unwrap();
    assert_eq!(
        gl.blend_equation(BlendEquation::Min),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(gl.logic_op(LogicOp::Xor), Err(GlError::InvalidOperation));
    assert_eq!(
        gl.blend_color(1.0, 1.0, 1.0, 1.0),
        Err(GlError::InvalidOperation)
    );
    gl.end().unwrap();
    assert_eq!(gl.state().blend.equation, BlendEquation::Add);
    assert_eq!(gl.state().fragops.logic_op, LogicOp::Copy);
    gl.enable(Cap::FragOps(FragCap::ColorLogicOp)).unwrap();
    assert_eq!(gl.is_enabled(Cap::FragOps(FragCap::ColorLogicOp)), Ok(true));
}

/// A draw with GL_COLOR_LOGIC_OP (GL_INVERT) ignores the blend state; with
/// it off, GL_MAX blends.
#[test]
fn logic_op_then_max() {
    let mut gl = Context::new(8, 8).unwrap();
    gl.clear_color(0.2, 0.4, 0.6, 0.8).unwrap();
    gl.clear(ClearMask::COLOR).unwrap();
    gl.enable(Cap::Blend).unwrap();
    gl.blend_func(BlendFactor::One, BlendFactor::One).unwrap();
    gl.enable(Cap::FragOps(FragCap::ColorLogicOp)).unwrap();
    gl.logic_op(LogicOp::Invert).unwrap();
    let quad = |gl: &mut Context| {
        gl.begin(Primitive::Quads).unwrap();
        for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            gl.vertex2f(x, y);
        }
        gl.end().unwrap();
    };
    gl.color4f(0.0, 0.0, 0.0, 0.0);
    quad(&mut gl);
    let px = |gl: &Context| gl.framebuffer().pixel(3, 3);
    assert_eq!(px(&gl), [255 - 51, 255 - 102, 255 - 153, 255 - 204]);
    gl.disable(Cap::FragOps(FragCap::ColorLogicOp)).unwrap();
    gl.blend_equation(BlendEquation::Max).unwrap();
    gl.color4f(1.0, 0.0, 1.0, 0.0);
    quad(&mut gl);
    assert_eq!(px(&gl), [255, 153, 255, 51]);
}
