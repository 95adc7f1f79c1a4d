//! Blending beyond glBlendFunc and the logical operation through
//! `pipeline::draw`, with exact expected bytes: glBlendEquation,
//! glBlendColor's factors and glBlendFuncSeparate (GL 1.5 §4.1.7, tables
//! 4.1 and 4.2; the destination read back from the 8-bit buffer), the
//! logical operation replacing blending (§4.1.10, table 4.5) under the
//! colour mask (§4.2.2), and the same image on every instruction set.

use parvo::color::unorm8;
use parvo::cpu::Isa;
use parvo::framebuffer::Clear;
use parvo::pipeline::{
    self, Blend, BlendEquation, BlendFactor, DrawState, LogicOp, Primitive, VertexInput,
};
use parvo::Framebuffer;

const N: u32 = 16;

fn quad(c0: [f32; 4], c1: [f32; 4]) -> Vec<VertexInput> {
    // Left edge c0, right edge c1: a smooth ramp across the window.
    [
        (-1.0, -1.0, c0),
        (1.0, -1.0, c1),
        (1.0, 1.0, c1),
        (-1.0, 1.0, c0),
    ]
    .map(|(x, y, color)| VertexInput {
        position: [x, y, 0.0, 1.0],
        color,
        ..Default::default()
    })
    .to_vec()
}

/// Clears to `under`, draws a flat quad of `src` with `blend` (and
/// `logic`), returns a pixel.
fn one(under: [f32; 4], src: [f32; 4], blend: Option<Blend>, logic: Option<LogicOp>) -> [u8; 4] {
    let mut fb = Framebuffer::new(N, N).unwrap();
    fb.clear(&Clear {
        color: Some(under),
        color_mask: [true; 4],
        depth: Some(1.0),
        scissor: None,
    });
    let mut state = DrawState::new(N as i32, N as i32);
    state.blend = blend;
    state.logic_op = logic;
    pipeline::draw(&mut fb, &state, Primitive::Quads, &quad(src, src));
    fb.pixel(5, 5)
}

fn from8(b: [u8; 4]) -> [f32; 4] {
    b.map(|v| v as f32 / 255.0)
}

/// GL 1.5 §4.1.7, table 4.1: each equation on the 8-bit destination.
#[test]
fn equations_per_4_1_7() {
    let under = from8([128, 64, 192, 255]);
    let src = from8([64, 128, 32, 51]);
    let d = under;
    let s = src;
    let want = |f: &dyn Fn(f32, f32) -> f32| -> [u8; 4] {
        std::array::from_fn(|k| unorm8(f(s[k], d[k]).clamp(0.0, 1.0)))
    };
    let mut b = Blend::func(BlendFactor::One, BlendFactor::One);
    for (eq, f) in [
        (BlendEquation::Add, (|s, d| s + d) as fn(f32, f32) -> f32),
        (BlendEquation::Subtract, |s, d| s - d),
        (BlendEquation::ReverseSubtract, |s, d| d - s),
        (BlendEquation::Min, |s: f32, d| s.min(d)),
        (BlendEquation::Max, |s: f32, d| s.max(d)),
    ] {
        (b.equation, b.equation_alpha) = (eq, eq);
        assert_eq!(one(under, src, Some(b), None), want(&f), "{eq:?}");
    }
    assert_eq!(
        {
            (b.equation, b.equation_alpha) = (
                BlendEquation::ReverseSubtract,
                BlendEquation::ReverseSubtract,
            );
            one(under, src, Some(b), None)
        },
        [64, 0, 160, 204]
    );
}

/// GL 1.4 glBlendColor and glBlendFuncSeparate through a draw: 50% of the
/// constant colour's alpha for RGB, the destination's alpha kept.
#[test]
fn constant_colour_and_separate_factors() {
    let b = Blend {
        src: BlendFactor::ConstantAlpha,
        dst: BlendFactor::OneMinusConstantAlpha,
        src_alpha: BlendFactor::Zero,
        dst_alpha: BlendFactor::One,
        equation: BlendEquation::Add,
        equation_alpha: BlendEquation::Add,
        color: [0.0, 0.0, 0.0, 0.5],
    };
    let got = one([0.0, 0.0, 1.0, 0.2], [1.0, 1.0, 0.0, 0.9], Some(b), None);
    assert_eq!(got, [128, 128, 128, 51]);
    let c = Blend {
        src: BlendFactor::ConstantColor,
        dst: BlendFactor::Zero,
        color: [0.25, 0.5, 0.75, 1.0],
        ..Blend::func(BlendFactor::ConstantColor, BlendFactor::Zero)
    };
    assert_eq!(one([0.0; 4], [1.0; 4], Some(c), None), [64, 128, 191, 255]);
}

/// GL 1.5 §4.1.10: the logical operation on the 8-bit values replaces
/// blending, whatever the blend state; GL_COPY is a plain write.
#[test]
fn logic_ops_replace_blending_per_4_1_10() {
    let d = [0xA6u8, 0x0F, 0xF0, 0x55];
    let s = [0xCAu8, 0x3C, 0x99, 0xFF];
    let (under, src) = (from8(d), from8(s));
    let blend = Some(Blend::func(BlendFactor::One, BlendFactor::One));
    for op in [
        LogicOp::Clear,
        LogicOp::And,
        LogicOp::AndReverse,
        LogicOp::Copy,
        LogicOp::AndInverted,
        LogicOp::Noop,
        LogicOp::Xor,
        LogicOp::Or,
        LogicOp::Nor,
        LogicOp::Equiv,
        LogicOp::Invert,
        LogicOp::OrReverse,
        LogicOp::CopyInverted,
        LogicOp::OrInverted,
        LogicOp::Nand,
        LogicOp::Set,
    ] {
        let want = pipeline::blend::logic_op(op, s, d);
        assert_eq!(one(under, src, blend, Some(op)), want, "{op:?}");
        assert_eq!(one(under, src, None, Some(op)), want, "{op:?}");
    }
    assert_eq!(one(under, src, None, Some(LogicOp::Copy)), s);
    assert_eq!(
        one(under, src, None, Some(LogicOp::Xor)),
        [0x6C, 0x33, 0x69, 0xAA]
    );
}

/// The colour mask applies after the logical operation (GL 1.5 §4.2.2).
#[test]
fn colour_mask_after_logic_op() {
    let mut fb = Framebuffer::new(N, N).unwrap();
    fb.clear(&Clear {
        color: Some([1.0, 0.0, 1.0, 0.0]),
        color_mask: [true; 4],
        depth: Some(1.0),
        scissor: None,
    });
    let mut state = DrawState::new(N as i32, N as i32);
    state.logic_op = Some(LogicOp::Invert);
    state.color_mask = [true, false, true, false];
    pipeline::draw(&mut fb, &state, Primitive::Quads, &quad([0.0; 4], [0.0; 4]));
    assert_eq!(fb.pixel(3, 3), [0, 0, 0, 0]);
}

/// A smooth ramp blended and logic-opped gives the same bytes on every
/// instruction set.
#[test]
fn same_image_on_every_instruction_set() {
    let render = |isa: Isa, blend: Option<Blend>, logic: Option<LogicOp>| {
        let mut fb = Framebuffer::new(64, 64).unwrap();
        fb.clear(&Clear {
            color: Some([0.3, 0.6, 0.9, 0.5]),
            color_mask: [true; 4],
            depth: Some(1.0),
            scissor: None,
        });
        let mut state = DrawState::new(64, 64);
        state.isa = isa;
        state.blend = blend;
        state.logic_op = logic;
        let v = quad([0.9, 0.1, 0.4, 0.2], [0.1, 0.8, 0.7, 1.0]);
        pipeline::draw(&mut fb, &state, Primitive::Quads, &v);
        fb.read_rgba8(0, 0, 64, 64)
    };
    let mut cases = vec![(None, Some(LogicOp::Xor)), (None, Some(LogicOp::Nand))];
    for eq in [
        BlendEquation::Add,
        BlendEquation::Subtract,
        BlendEquation::ReverseSubtract,
        BlendEquation::Min,
        BlendEquation::Max,
    ] {
        let mut b = Blend::func(BlendFactor::ConstantColor, BlendFactor::OneMinusSrcAlpha);
        b.src_alpha = BlendFactor::DstAlpha;
        (b.equation, b.equation_alpha) = (eq, eq);
        b.color = [0.2, 0.4, 0.6, 0.8];
        cases.push((Some(b), None));
    }
    for (b, l) in cases {
        let base = render(Isa::Baseline, b, l);
        for isa in [Isa::Avx2, Isa::Avx512] {
            if isa.is_supported() {
                assert!(render(isa, b, l) == base, "{isa:?} {b:?} {l:?}");
            }
        }
    }
}
