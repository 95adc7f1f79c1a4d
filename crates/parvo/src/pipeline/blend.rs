//! Blending (GL 1.5 §4.1.7, tables 4.1 and 4.2: glBlendFuncSeparate,
//! glBlendEquation, glBlendColor) and the logical operation that replaces
//! it (§4.1.10, table 4.5).

use super::state::{Blend, BlendEquation, BlendFactor, LogicOp};

/// The factor `f` for source `s`, destination `d` and constant colour `c`.
#[inline]
fn factor(f: BlendFactor, s: [f32; 4], d: [f32; 4], c: [f32; 4]) -> [f32; 4] {
    use BlendFactor::*;
    match f {
        Zero => [0.0; 4],
        One => [1.0; 4],
        SrcColor => s,
        OneMinusSrcColor => [1.0 - s[0], 1.0 - s[1], 1.0 - s[2], 1.0 - s[3]],
        DstColor => d,
        OneMinusDstColor => [1.0 - d[0], 1.0 - d[1], 1.0 - d[2], 1.0 - d[3]],
        SrcAlpha => [s[3]; 4],
        OneMinusSrcAlpha => [1.0 - s[3]; 4],
        DstAlpha => [d[3]; 4],
        OneMinusDstAlpha => [1.0 - d[3]; 4],
        SrcAlphaSaturate => {
            let f = s[3].min(1.0 - d[3]);
            [f, f, f, 1.0]
        }
        ConstantColor => c,
        OneMinusConstantColor => [1.0 - c[0], 1.0 - c[1], 1.0 - c[2], 1.0 - c[3]],
        ConstantAlpha => [c[3]; 4],
        OneMinusConstantAlpha => [1.0 - c[3]; 4],
    }
}

/// Blends source `s` with destination `d` under `b`'s equations (R, G, B
/// by `b.equation`, A by `b.equation_alpha`: glBlendEquationSeparate),
/// with `b.src`/`b.dst` weighting R, G, B and `b.src_alpha`/`b.dst_alpha`
/// weighting A; clamped to [0, 1].
#[inline]
pub fn apply(b: &Blend, s: [f32; 4], d: [f32; 4]) -> [f32; 4] {
    let mut out = [0.0; 4];
    let mut fs = factor(b.src, s, d, b.color);
    let mut fd = factor(b.dst, s, d, b.color);
    fs[3] = factor(b.src_alpha, s, d, b.color)[3];
    fd[3] = factor(b.dst_alpha, s, d, b.color)[3];
    for k in 0..4 {
        let eq = if k < 3 { b.equation } else { b.equation_alpha };
        let (a, c) = (s[k] * fs[k], d[k] * fd[k]);
        out[k] = match eq {
            // GL_MIN and GL_MAX ignore the factors.
            BlendEquation::Min => s[k].min(d[k]),
            BlendEquation::Max => s[k].max(d[k]),
            BlendEquation::Subtract => a - c,
            BlendEquation::ReverseSubtract => c - a,
            BlendEquation::Add => a + c,
        };
    }
    for v in &mut out {
        *v = v.clamp(0.0, 1.0);
    }
    out
}

/// The logical operation `op` on source `s` and destination `d` (each
/// component's eight bits).
#[inline]
pub fn logic_op(op: LogicOp, s: [u8; 4], d: [u8; 4]) -> [u8; 4] {
    let mut out = [0u8; 4];
    for k in 0..4 {
        out[k] = logic_op_u8(op, s[k], d[k]);
    }
    out
}

/// [`logic_op`] on one value.
#[inline]
pub fn logic_op_u8(op: LogicOp, s: u8, d: u8) -> u8 {
    use LogicOp::*;
    match op {
        Clear => 0,
        And => s & d,
        AndReverse => s & !d,
        Copy => s,
        AndInverted => !s & d,
        Noop => d,
        Xor => s ^ d,
        Or => s | d,
        Nor => !(s | d),
        Equiv => !(s ^ d),
        Invert => !d,
        OrReverse => s | !d,
        CopyInverted => !s,
        OrInverted => !s | d,
        Nand => !(s & d),
        Set => 0xFF,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn func(src: BlendFactor, dst: BlendFactor) -> Blend {
        Blend::func(src, dst)
    }

    /// GL 1.5 §4.1.7: the factors of table 4.2 and the saturate factor.
    #[test]
    fn alpha_blending_and_saturate() {
        let b = func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha);
        let out = apply(&b, [1.0, 0.0, 0.0, 0.25], [0.0, 0.0, 1.0, 1.0]);
        assert_eq!(out, [0.25, 0.0, 0.75, 0.25 * 0.25 + 0.75]);
        let sat = func(BlendFactor::SrcAlphaSaturate, BlendFactor::One);
        let out = apply(&sat, [1.0, 1.0, 1.0, 0.8], [0.0, 0.0, 0.0, 0.5]);
        assert_eq!(out, [0.5, 0.5, 0.5, 1.0]);
    }

    /// GL 1.5 §4.1.7, table 4.1: the five equations on exact values, MIN
    /// and MAX ignoring the factors, results clamped to [0, 1].
    #[test]
    fn blend_equations_on_exact_values() {
        let s = [0.75, 0.25, 0.5, 1.0];
        let d = [0.5, 0.5, 0.25, 0.5];
        let mut b = func(BlendFactor::One, BlendFactor::One);
        assert_eq!(apply(&b, s, d), [1.0, 0.75, 0.75, 1.0]);
        (b.equation, b.equation_alpha) = (BlendEquation::Subtract, BlendEquation::Subtract);
        assert_eq!(apply(&b, s, d), [0.25, 0.0, 0.25, 0.5]);
        (b.equation, b.equation_alpha) = (
            BlendEquation::ReverseSubtract,
            BlendEquation::ReverseSubtract,
        );
        assert_eq!(apply(&b, s, d), [0.0, 0.25, 0.0, 0.0]);
        b.src = BlendFactor::Zero; // ignored by MIN and MAX
        (b.equation, b.equation_alpha) = (BlendEquation::Min, BlendEquation::Min);
        assert_eq!(apply(&b, s, d), [0.5, 0.25, 0.25, 0.5]);
        (b.equation, b.equation_alpha) = (BlendEquation::Max, BlendEquation::Max);
        assert_eq!(apply(&b, s, d), [0.75, 0.5, 0.5, 1.0]);
    }

    /// glBlendEquationSeparate (GL 2.0 §4.1.8, EXT_blend_equation_separate):
    /// the alpha equation apart from the RGB one, both ways round.
    #[test]
    fn separate_equations_for_alpha() {
        let s = [0.75, 0.25, 0.5, 0.25];
        let d = [0.5, 0.5, 0.25, 0.75];
        let mut b = func(BlendFactor::One, BlendFactor::One);
        (b.equation, b.equation_alpha) = (BlendEquation::Add, BlendEquation::ReverseSubtract);
        assert_eq!(apply(&b, s, d), [1.0, 0.75, 0.75, 0.5]);
        (b.equation, b.equation_alpha) = (BlendEquation::Min, BlendEquation::Max);
        assert_eq!(apply(&b, s, d), [0.5, 0.25, 0.25, 0.75]);
        (b.equation, b.equation_alpha) = (BlendEquation::Subtract, BlendEquation::Min);
        assert_eq!(apply(&b, s, d), [0.25, 0.0, 0.25, 0.25]);
    }

    /// GL 1.4 glBlendColor's four factors and glBlendFuncSeparate's alpha
    /// factors, apart from the RGB ones.
    #[test]
    fn constant_and_separate_factors() {
        let s = [1.0, 1.0, 1.0, 1.0];
        let d = [1.0, 1.0, 1.0, 1.0];
        let mut b = func(BlendFactor::ConstantColor, BlendFactor::Zero);
        b.color = [0.25, 0.5, 0.75, 0.125];
        assert_eq!(apply(&b, s, d), [0.25, 0.5, 0.75, 0.125]);
        b.src = BlendFactor::OneMinusConstantColor;
        b.src_alpha = BlendFactor::OneMinusConstantColor;
        assert_eq!(apply(&b, s, d), [0.75, 0.5, 0.25, 0.875]);
        b.src = BlendFactor::ConstantAlpha;
        b.src_alpha = BlendFactor::ConstantAlpha;
        assert_eq!(apply(&b, s, d), [0.125; 4]);
        b.src = BlendFactor::OneMinusConstantAlpha;
        b.src_alpha = BlendFactor::OneMinusConstantAlpha;
        assert_eq!(apply(&b, s, d), [0.875; 4]);
        // Separate: RGB takes the source, alpha the destination.
        let sep = Blend {
            src: BlendFactor::One,
            dst: BlendFactor::Zero,
            src_alpha: BlendFactor::Zero,
            dst_alpha: BlendFactor::One,
            ..Blend::default()
        };
        let out = apply(&sep, [0.25, 0.5, 0.75, 0.25], [0.0, 0.0, 0.0, 0.75]);
        assert_eq!(out, [0.25, 0.5, 0.75, 0.75]);
    }

    /// GL 1.5 §4.1.10, table 4.5: all sixteen operations on the bits of
    /// s = 0b1100 1010 and d = 0b1010 0110.
    #[test]
    fn all_sixteen_logic_ops() {
        let (s, d) = (0b1100_1010u8, 0b1010_0110u8);
        use LogicOp::*;
        let want = [
            (Clear, 0),
            (And, s & d),
            (AndReverse, s & !d),
            (Copy, s),
            (AndInverted, !s & d),
            (Noop, d),
            (Xor, s ^ d),
            (Or, s | d),
            (Nor, !(s | d)),
            (Equiv, !(s ^ d)),
            (Invert, !d),
            (OrReverse, s | !d),
            (CopyInverted, !s),
            (OrInverted, !s | d),
            (Nand, !(s & d)),
            (Set, 0xFF),
        ];
        assert_eq!(
            want.map(|(_, v)| v),
            [
                0x00, 0x82, 0x48, 0xCA, 0x24, 0xA6, 0x6C, 0xEE, 0x11, 0x93, 0x59, 0xDB, 0x35, 0xB7,
                0x7D, 0xFF
            ]
        );
        for (op, v) in want {
            assert_eq!(
                logic_op(op, [s, d, 0, 0xFF], [d, s, 0xFF, 0])[0],
                v,
                "{op:?}"
            );
        }
        assert_eq!(logic_op(Xor, [1, 2, 3, 4], [1, 2, 3, 4]), [0; 4]);
    }
}
