//! GL_COMBINE through whole draws (`pipeline::draw`), with exact expected
//! bytes: the functions of GL 1.5 table 3.24 (with ARB_texture_env_dot3's
//! dot products), the arguments of tables 3.25 and 3.26 (with
//! ARB_texture_env_crossbar's TEXTUREn), the base formats' source
//! components (ARB_texture_env_combine table 3.23), the scales and the
//! clamp (§3.8.13), multitexture order (§3.8.15) and the crossbar's
//! disabled-unit rule.
//!
//! The textures are 1x1 with GL_NEAREST, so every fragment sees the same
//! texel; their components are multiples of 0.2 (bytes 51, 102, ...,
//! exactly k/5), the colours multiples of 1/8. Each expected byte is the
//! spec's value rounded as the framebuffer rounds (round(255·c)), and
//! the comments give the arithmetic; none falls near a rounding tie.

use parvo::cpu::Isa;
use parvo::framebuffer::Clear;
use parvo::pipeline::{
    self, AlphaOperand, Combine, CombineAlpha, CombineRgb, CombineSource, CompareFunc, DrawState,
    Primitive, RgbOperand, TexEnv, TexEnvMode, TextureUnit, VertexInput,
};
use parvo::texture::{BaseFormat, MagFilter, MinFilter, Texture};
use parvo::{Framebuffer, MAX_TEXTURE_UNITS};
use std::sync::Arc;

const N: u32 = 16;

/// The texel most tests put on unit 0 (bytes 51, 102, 153, 204).
const A: [f32; 4] = [0.2, 0.4, 0.6, 0.8];
/// A second texel (bytes 153, 51, 102, 102).
const B: [f32; 4] = [0.6, 0.2, 0.4, 0.4];
/// A third texel (bytes 204, 204, 51, 153).
const X: [f32; 4] = [0.8, 0.8, 0.2, 0.6];
/// The primary colour of most draws.
const P: [f32; 4] = [0.25, 0.125, 0.75, 0.25];
/// The environment colour of most units.
const C: [f32; 4] = [0.75, 0.5, 0.25, 0.25];

type Units = [Option<TextureUnit>; MAX_TEXTURE_UNITS];

/// A 1x1 texture of base format `format` from the pixel `rgba` (as
/// glTexImage2D converts it), sampled with GL_NEAREST.
fn texture(format: BaseFormat, rgba: [f32; 4]) -> Arc<Texture> {
    let mut tex = Texture::new();
    tex.upload(0, format, 1, 1, Some(&[rgba])).unwrap();
    tex.sampler.min_filter = MinFilter::Nearest;
    tex.sampler.mag_filter = MagFilter::Nearest;
    Arc::new(tex)
}

fn rgba(texel: [f32; 4]) -> Arc<Texture> {
    texture(BaseFormat::Rgba, texel)
}

/// A unit in GL_COMBINE mode with environment colour `C`.
fn combined(tex: Arc<Texture>, combine: Combine) -> Option<TextureUnit> {
    Some(TextureUnit {
        texture: tex,
        env: TexEnv {
            mode: TexEnvMode::Combine,
            color: C,
            combine,
            ..TexEnv::default()
        },
    })
}

/// A unit in a fixed mode.
fn fixed(tex: Arc<Texture>, mode: TexEnvMode) -> Option<TextureUnit> {
    Some(TextureUnit {
        texture: tex,
        env: TexEnv {
            mode,
            color: C,
            ..TexEnv::default()
        },
    })
}

/// The same function, sources and operands for RGB and alpha: `Arg0..2`
/// the sources with SRC_COLOR / SRC_ALPHA.
fn both(rgb: CombineRgb, alpha: CombineAlpha, sources: [CombineSource; 3]) -> Combine {
    Combine {
        rgb,
        alpha,
        rgb_source: sources,
        rgb_operand: [RgbOperand::SrcColor; 3],
        alpha_source: sources,
        alpha_operand: [AlphaOperand::SrcAlpha; 3],
        ..Combine::default()
    }
}

/// GL_REPLACE of one source, in RGB and alpha.
fn replace(source: CombineSource) -> Combine {
    both(
        CombineRgb::Replace,
        CombineAlpha::Replace,
        [source, CombineSource::Previous, CombineSource::Constant],
    )
}

fn no_units() -> Units {
    Default::default()
}

/// Draws the window-filling quad in colour `primary` with `units` (and
/// `state_fn`'s changes to the state) on every instruction set; checks
/// that every pixel and every instruction set give the same bytes, and
/// returns them.
fn draw_with(primary: [f32; 4], units: &Units, state_fn: impl Fn(&mut DrawState)) -> [u8; 4] {
    let image = |isa: Isa| {
        let mut fb = Framebuffer::new(N, N).unwrap();
        // Magenta, so that a fragment that fails a test shows.
        fb.clear(&Clear {
            color: Some([1.0, 0.0, 1.0, 1.0]),
            color_mask: [true; 4],
            depth: None,
            scissor: None,
        });
        let mut state = DrawState::new(N as i32, N as i32);
        state.isa = isa;
        state.units = units.clone();
        state_fn(&mut state);
        let corners = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]];
        let verts: Vec<VertexInput> = corners
            .iter()
            .map(|&[x, y]| VertexInput {
                position: [x, y, 0.0, 1.0],
                color: primary,
                texcoords: [[(x + 1.0) / 2.0, (y + 1.0) / 2.0, 0.0, 1.0]; MAX_TEXTURE_UNITS],
                ..VertexInput::default()
            })
            .collect();
        pipeline::draw(&mut fb, &state, Primitive::Quads, &verts);
        fb.read_rgba8(0, 0, N, N)
    };
    let base = image(Isa::Baseline);
    assert!(base.iter().all(|p| *p == base[0]), "not uniform: {base:?}");
    for isa in [Isa::Avx2, Isa::Avx512] {
        if isa.is_supported() {
            assert!(image(isa) == base, "{isa:?} differs from the baseline");
        }
    }
    base[0]
}

fn draw(primary: [f32; 4], units: &Units) -> [u8; 4] {
    draw_with(primary, units, |_| {})
}

/// One unit 0 with texel `A` and `combine`, primary colour `P`.
fn on_unit0(combine: Combine) -> [u8; 4] {
    let mut units = no_units();
    units[0] = combined(rgba(A), combine);
    draw(P, &units)
}

use CombineSource::{Constant, Previous, PrimaryColor, Texture as Tex, TextureUnit as TexN};

// GL 1.5 table 3.24 with the initial sources (table 6.19): Arg0 = the
// texel A, Arg1 = the previous colour (the primary colour P on the first
// unit), Arg2 = the constant C, whose alpha (1/4) is Arg2 in RGB too by
// the initial GL_OPERAND2_RGB = GL_SRC_ALPHA.
#[test]
fn every_function_per_table_3_24() {
    let f = |rgb, alpha| {
        on_unit0(Combine {
            rgb,
            alpha,
            ..Combine::default()
        })
    };
    use CombineAlpha as Fa;
    use CombineRgb as Fc;
    // Arg0: A.
    assert_eq!(f(Fc::Replace, Fa::Replace), [51, 102, 153, 204]);
    // Arg0·Arg1: 0.05, 0.05, 0.45; 0.2 (×255: 12.75, 12.75, 114.75; 51).
    assert_eq!(f(Fc::Modulate, Fa::Modulate), [13, 13, 115, 51]);
    // Arg0 + Arg1: 0.45, 0.525, 1.35 → 1; 1.05 → 1.
    assert_eq!(f(Fc::Add, Fa::Add), [115, 134, 255, 255]);
    // Arg0 + Arg1 − ½: −0.05 → 0, 0.025, 0.85; 0.55 (6.375, 216.75;
    // 140.25).
    assert_eq!(f(Fc::AddSigned, Fa::AddSigned), [0, 6, 217, 140]);
    // Arg0·Arg2 + Arg1·(1 − Arg2), Arg2 = ¼: 0.05 + 0.1875 = 0.2375,
    // 0.1 + 0.09375 = 0.19375, 0.15 + 0.5625 = 0.7125; 0.2 + 0.1875 =
    // 0.3875 (60.56, 49.41, 181.69; 98.81).
    assert_eq!(f(Fc::Interpolate, Fa::Interpolate), [61, 49, 182, 99]);
    // Arg0 − Arg1: −0.05 → 0, 0.275, −0.15 → 0; 0.55 (70.125; 140.25).
    assert_eq!(f(Fc::Subtract, Fa::Subtract), [0, 70, 0, 140]);
    // The alpha function is chosen apart from the RGB one.
    assert_eq!(f(Fc::Replace, Fa::Subtract), [51, 102, 153, 140]);
    assert_eq!(f(Fc::Subtract, Fa::Replace), [0, 70, 0, 204]);
    assert_eq!(f(Fc::Modulate, Fa::Add), [13, 13, 115, 255]);
}

// ARB_texture_env_dot3 (GL 1.5 table 3.24): 4·Σ(Arg0 − ½)(Arg1 − ½) in R,
// G, B; for DOT3_RGBA in A too, the alpha function unused.
#[test]
fn dot3_rgb_and_rgba_per_table_3_24() {
    // A with P: 4·((−0.3)(−0.25) + (−0.1)(−0.375) + (0.1)(0.25)) =
    // 4·0.1375 = 0.55 (140.25); DOT3_RGB keeps the alpha function
    // (MODULATE: 0.8·0.25 = 0.2).
    let mut c = Combine {
        rgb: CombineRgb::Dot3Rgb,
        ..Combine::default()
    };
    assert_eq!(on_unit0(c), [140, 140, 140, 51]);
    c.rgb = CombineRgb::Dot3Rgba;
    assert_eq!(on_unit0(c), [140; 4]);
    // DOT3_RGBA ignores the alpha function and its arguments, even one
    // naming a unit that is not enabled.
    for alpha in [
        CombineAlpha::Replace,
        CombineAlpha::Add,
        CombineAlpha::Subtract,
        CombineAlpha::Interpolate,
    ] {
        c.alpha = alpha;
        c.alpha_source = [TexN(5), Constant, TexN(7)];
        assert_eq!(on_unit0(c), [140; 4], "{alpha:?}");
    }
    // Arg1 = (¼, ½, ¾) (the constant colour's complement through
    // ONE_MINUS_SRC_COLOR): 4·((−0.3)(−0.25) + 0 + (0.1)(0.25)) = 0.4.
    let mut c = Combine {
        rgb: CombineRgb::Dot3Rgba,
        rgb_source: [Tex, Constant, Constant],
        rgb_operand: [
            RgbOperand::SrcColor,
            RgbOperand::OneMinusSrcColor,
            RgbOperand::SrcAlpha,
        ],
        ..Combine::default()
    };
    assert_eq!(on_unit0(c), [102; 4]);
    // GL_RGB_SCALE scales R, G, B; GL_ALPHA_SCALE DOT3_RGBA's alpha (see
    // pipeline::combine's notes): 0.8 (204), 1.6 → 1.
    c.alpha_scale = 2.0;
    assert_eq!(on_unit0(c), [102, 102, 102, 204]);
    c.rgb_scale = 2.0;
    c.alpha_scale = 1.0;
    assert_eq!(on_unit0(c), [204, 204, 204, 102]);
    c.rgb_scale = 4.0;
    c.alpha_scale = 4.0;
    assert_eq!(on_unit0(c), [255; 4]);
    // DOT3_RGB: RGB_SCALE applies, the alpha function keeps its own scale.
    c.rgb = CombineRgb::Dot3Rgb;
    c.rgb_scale = 2.0;
    c.alpha = CombineAlpha::Replace;
    c.alpha_scale = 1.0;
    assert_eq!(on_unit0(c), [204, 204, 204, 204]);
    // A dot product below 0 clamps: Arg1 = C = (¾, ½, ¼):
    // 4·((−0.3)(0.25) + 0 + (0.1)(−0.25)) = −0.4.
    c.rgb_operand[1] = RgbOperand::SrcColor;
    assert_eq!(on_unit0(c), [0, 0, 0, 204]);
}

// GL 1.5 §3.8.13: the results times GL_RGB_SCALE / GL_ALPHA_SCALE, then
// clamped to [0, 1].
#[test]
fn every_scale_then_the_clamp() {
    // REPLACE of (0.2, 0.4, 0.6; 0.2).
    let mut units = no_units();
    let mut c = replace(Tex);
    for (rgb_scale, alpha_scale, want) in [
        (1.0, 1.0, [51, 102, 153, 51]),
        // 0.4, 0.8, 1.2 → 1; 0.4.
        (2.0, 2.0, [102, 204, 255, 102]),
        // 0.8, 1.6 → 1, 2.4 → 1; 0.8.
        (4.0, 4.0, [204, 255, 255, 204]),
        (1.0, 4.0, [51, 102, 153, 204]),
        (4.0, 1.0, [204, 255, 255, 51]),
        (2.0, 1.0, [102, 204, 255, 51]),
    ] {
        c.rgb_scale = rgb_scale;
        c.alpha_scale = alpha_scale;
        units[0] = combined(rgba([0.2, 0.4, 0.6, 0.2]), c);
        assert_eq!(draw(P, &units), want, "{rgb_scale} {alpha_scale}");
    }
    // The scale comes before the clamp: ADD_SIGNED of A and P is
    // (−0.05, 0.025, 0.85; 0.55), times 2 (−0.1 → 0, 0.05, 1.7 → 1;
    // 1.1 → 1); 0.05·255 = 12.75.
    c = Combine {
        rgb: CombineRgb::AddSigned,
        alpha: CombineAlpha::AddSigned,
        rgb_scale: 2.0,
        alpha_scale: 2.0,
        ..Combine::default()
    };
    assert_eq!(on_unit0(c), [0, 13, 255, 255]);
}

// GL 1.5 tables 3.25 and 3.26: each operand, on each argument.
#[test]
fn every_operand_per_tables_3_25_and_3_26() {
    use AlphaOperand as Ao;
    use RgbOperand as Ro;
    // On A = (0.2, 0.4, 0.6; 0.8).
    let rgb = [
        (Ro::SrcColor, [51, 102, 153]),
        (Ro::OneMinusSrcColor, [204, 153, 102]),
        (Ro::SrcAlpha, [204; 3]),
        (Ro::OneMinusSrcAlpha, [51; 3]),
    ];
    let alpha = [(Ao::SrcAlpha, 204), (Ao::OneMinusSrcAlpha, 51)];
    for (ro, want) in rgb {
        for (ao, a) in alpha {
            // Arg0 of REPLACE.
            let mut c = replace(Tex);
            c.rgb_operand[0] = ro;
            c.alpha_operand[0] = ao;
            assert_eq!(on_unit0(c), [want[0], want[1], want[2], a], "{ro:?} {ao:?}");
            // Arg1 of MODULATE, Arg0 = 1 as one minus the alpha of a
            // constant colour of alpha 0 (then the product is Arg1).
            let mut c = both(
                CombineRgb::Modulate,
                CombineAlpha::Modulate,
                [Constant, Tex, Previous],
            );
            c.rgb_operand = [Ro::OneMinusSrcAlpha, ro, Ro::SrcColor];
            c.alpha_operand = [Ao::OneMinusSrcAlpha, ao, Ao::SrcAlpha];
            let mut units = no_units();
            units[0] = combined(rgba(A), c);
            units[0].as_mut().unwrap().env.color = [0.0; 4];
            assert_eq!(draw(P, &units), [want[0], want[1], want[2], a], "Arg1");
            // Arg2 of INTERPOLATE with Arg0 = 1, Arg1 = 0 (the constant
            // (1, 1, 1, 1) as SRC_COLOR and ONE_MINUS_SRC_COLOR): the
            // result is Arg2.
            let mut c = both(
                CombineRgb::Interpolate,
                CombineAlpha::Interpolate,
                [Constant, Constant, Tex],
            );
            c.rgb_operand = [Ro::SrcColor, Ro::OneMinusSrcColor, ro];
            c.alpha_operand = [Ao::SrcAlpha, Ao::OneMinusSrcAlpha, ao];
            units[0] = combined(rgba(A), c);
            units[0].as_mut().unwrap().env.color = [1.0; 4];
            assert_eq!(draw(P, &units), [want[0], want[1], want[2], a], "Arg2");
        }
    }
}

// GL 1.5 tables 3.25 and 3.26: each source, as Arg0 of REPLACE on unit 0
// (GL_PREVIOUS is the primary colour there) and on unit 1 after a unit
// that changed the colour.
#[test]
fn every_source_per_tables_3_25_and_3_26() {
    // Unit 0.
    assert_eq!(on_unit0(replace(Tex)), [51, 102, 153, 204]);
    assert_eq!(on_unit0(replace(TexN(0))), [51, 102, 153, 204]);
    // C = (0.75, 0.5, 0.25; 0.25): 191.25, 127.5 (C is exact in f32, and
    // 0.5·255 + 0.5 = 128 exactly), 63.75; 63.75.
    assert_eq!(on_unit0(replace(Constant)), [191, 128, 64, 64]);
    // P = (0.25, 0.125, 0.75; 0.25): 63.75, 31.875, 191.25; 63.75.
    assert_eq!(on_unit0(replace(PrimaryColor)), [64, 32, 191, 64]);
    assert_eq!(on_unit0(replace(Previous)), [64, 32, 191, 64]);

    // Unit 1 after unit 0's GL_REPLACE of B (fixed mode): GL_PREVIOUS is
    // B, GL_PRIMARY_COLOR still P, GL_TEXTURE unit 1's texel X,
    // GL_TEXTURE0 B, GL_TEXTURE1 X.
    let after = |source| {
        let mut units = no_units();
        units[0] = fixed(rgba(B), TexEnvMode::Replace);
        units[1] = combined(rgba(X), replace(source));
        draw(P, &units)
    };
    assert_eq!(after(Previous), [153, 51, 102, 102]);
    assert_eq!(after(PrimaryColor), [64, 32, 191, 64]);
    assert_eq!(after(Tex), [204, 204, 51, 153]);
    assert_eq!(after(TexN(0)), [153, 51, 102, 102]);
    assert_eq!(after(TexN(1)), [204, 204, 51, 153]);
    assert_eq!(after(Constant), [191, 128, 64, 64]);
    // RGB and alpha take their sources apart.
    let mut c = replace(PrimaryColor);
    c.alpha_source[0] = TexN(0);
    let mut units = no_units();
    units[0] = fixed(rgba(B), TexEnvMode::Replace);
    units[1] = combined(rgba(X), c);
    assert_eq!(draw(P, &units), [64, 32, 191, 102]);
}

// ARB_texture_env_combine table 3.23 (GL 1.5 table 3.15's components as
// the combiner sees them): ALPHA (0, 0, 0, A), LUMINANCE (L, L, L, 1),
// LUMINANCE_ALPHA (L, L, L, A), INTENSITY (I, I, I, I), RGB (R, G, B, 1),
// RGBA (R, G, B, A); L and I from R. From the pixel A.
#[test]
fn texture_sources_per_base_format() {
    for (format, want) in [
        (BaseFormat::Alpha, [0, 0, 0, 204]),
        (BaseFormat::Luminance, [51, 51, 51, 255]),
        (BaseFormat::LuminanceAlpha, [51, 51, 51, 204]),
        (BaseFormat::Intensity, [51, 51, 51, 51]),
        (BaseFormat::Rgb, [51, 102, 153, 255]),
        (BaseFormat::Rgba, [51, 102, 153, 204]),
    ] {
        let mut units = no_units();
        units[0] = combined(texture(format, A), replace(Tex));
        assert_eq!(draw(P, &units), want, "{format:?}");
        // Through the crossbar, the same components.
        units[1] = combined(rgba(X), replace(TexN(0)));
        assert_eq!(draw(P, &units), want, "{format:?} as TEXTURE0");
        // As SRC_ALPHA of a luminance texture: 1.
        let mut c = replace(TexN(0));
        c.rgb_operand[0] = RgbOperand::SrcAlpha;
        units[1] = combined(rgba(X), c);
        assert_eq!(draw(P, &units)[..3], [want[3]; 3], "{format:?}");
    }
}

// ARB_texture_env_crossbar: units read each other's texels, forwards and
// backwards, each taking the previous unit's result (GL 1.5 §3.8.15).
#[test]
fn crossbar_between_three_units() {
    // Unit 0: REPLACE(TEXTURE2) = X = (0.8, 0.8, 0.2; 0.6).
    // Unit 1: ADD(PREVIOUS, TEXTURE0): X + A = (1.0, 1.2 → 1, 0.8;
    //         1.4 → 1).
    // Unit 2: SUBTRACT(PREVIOUS, TEXTURE1): − B = (0.4, 0.8, 0.4; 0.6).
    let mut units = no_units();
    units[0] = combined(rgba(A), replace(TexN(2)));
    units[1] = combined(
        rgba(B),
        both(CombineRgb::Add, CombineAlpha::Add, [Previous, TexN(0), Tex]),
    );
    units[2] = combined(
        rgba(X),
        both(
            CombineRgb::Subtract,
            CombineAlpha::Subtract,
            [Previous, TexN(1), Tex],
        ),
    );
    assert_eq!(draw(P, &units), [102, 204, 102, 153]);

    // Two units: unit 0 takes unit 1's texel, unit 1 modulates it by unit
    // 0's: B·A = (0.12, 0.08, 0.24; 0.32) (30.6, 20.4, 61.2; 81.6).
    let mut units = no_units();
    units[0] = combined(rgba(A), replace(TexN(1)));
    units[1] = combined(
        rgba(B),
        both(
            CombineRgb::Modulate,
            CombineAlpha::Modulate,
            [Previous, TexN(0), Tex],
        ),
    );
    assert_eq!(draw(P, &units), [31, 20, 61, 82]);

    // Fixed-mode units among crossbar ones keep their own texels: unit 0
    // MODULATE by A (P·A = (0.05, 0.05, 0.45; 0.2)), unit 2 reads unit 0's
    // texel and adds it ((0.25, 0.45, 1.05 → 1; 1.0)), unit 3 MODULATE by
    // its B: (0.15, 0.09, 0.4; 0.4) (38.25, 22.95, 102; 102).
    let mut units = no_units();
    units[0] = fixed(rgba(A), TexEnvMode::Modulate);
    units[2] = combined(
        rgba(X),
        both(CombineRgb::Add, CombineAlpha::Add, [Previous, TexN(0), Tex]),
    );
    units[3] = fixed(rgba(B), TexEnvMode::Modulate);
    assert_eq!(draw(P, &units), [38, 23, 102, 102]);
}

// ARB_texture_env_crossbar: "If a texture environment for a given texture
// unit references a texture unit that is disabled or does not have a
// valid texture object bound to it, then it is as if texture blending is
// disabled for the given texture unit." The referring unit passes its
// input through; its own texels stay available to the others.
#[test]
fn a_reference_to_a_disabled_unit_disables_the_referring_units_blending() {
    // Unit 0: REPLACE by A. Unit 1: reads TEXTURE3 (unit 3 off): passes A
    // through. Unit 2: MODULATE(PREVIOUS, TEXTURE1): A·B = (31, 20, 61,
    // 82).
    let mut units = no_units();
    units[0] = fixed(rgba(A), TexEnvMode::Replace);
    units[1] = combined(rgba(B), replace(TexN(3)));
    assert_eq!(draw(P, &units), [51, 102, 153, 204]);
    units[2] = combined(
        rgba(X),
        both(
            CombineRgb::Modulate,
            CombineAlpha::Modulate,
            [Previous, TexN(1), Tex],
        ),
    );
    assert_eq!(draw(P, &units), [31, 20, 61, 82]);
    // A reference from the alpha function alone counts.
    let mut c = replace(Tex);
    c.alpha_source[0] = TexN(6);
    units[1] = combined(rgba(B), c);
    assert_eq!(draw(P, &units), [31, 20, 61, 82]);
    // Arguments the function does not read do not (REPLACE reads Arg0):
    // unit 1 replaces with B, unit 2 gives B·B = (0.36, 0.04, 0.16; 0.16)
    // (91.8, 10.2, 40.8; 40.8).
    let mut c = replace(Tex);
    c.rgb_source[1] = TexN(6);
    c.alpha_source[2] = TexN(7);
    units[1] = combined(rgba(B), c);
    assert_eq!(draw(P, &units), [92, 10, 41, 41]);
    // On the first unit: the primary colour passes.
    let mut units = no_units();
    units[0] = combined(rgba(A), replace(TexN(4)));
    assert_eq!(draw(P, &units), [64, 32, 191, 64]);
    // And a unit after it still sees the primary colour as GL_PREVIOUS and
    // as GL_PRIMARY_COLOR: ADD(PREVIOUS, PRIMARY_COLOR) = 2P =
    // (0.5, 0.25, 1.5 → 1; 0.5).
    units[1] = combined(
        rgba(B),
        both(
            CombineRgb::Add,
            CombineAlpha::Add,
            [Previous, PrimaryColor, Tex],
        ),
    );
    assert_eq!(draw(P, &units), [128, 64, 255, 128]);
}

// GL_PRIMARY_COLOR after units that changed the colour, with and without
// the crossbar, and after a disabled unit (GL 1.5 table 3.25: Cf is the
// fragment's colour before texturing).
#[test]
fn primary_colour_after_other_units() {
    // Unit 0 REPLACE by A; unit 5 ADD(PREVIOUS, PRIMARY_COLOR) = A + P =
    // (0.45, 0.525, 1.35 → 1; 1.05 → 1).
    let add_primary = both(
        CombineRgb::Add,
        CombineAlpha::Add,
        [Previous, PrimaryColor, Tex],
    );
    let mut units = no_units();
    units[0] = fixed(rgba(A), TexEnvMode::Replace);
    units[5] = combined(rgba(B), add_primary);
    assert_eq!(draw(P, &units), [115, 134, 255, 255]);
    // The same with a crossbar in the draw (unit 0 now takes TEXTURE5 = B,
    // then B + P = (0.85, 0.325, 1.15 → 1; 0.65): 216.75, 82.875, 165.75).
    units[0] = combined(rgba(A), replace(TexN(5)));
    assert_eq!(draw(P, &units), [217, 83, 255, 166]);
    // MODULATE(TEXTURE, PRIMARY_COLOR) on the first unit is the fixed
    // MODULATE: P·A.
    let mut units = no_units();
    units[0] = combined(
        rgba(A),
        both(
            CombineRgb::Modulate,
            CombineAlpha::Modulate,
            [Tex, PrimaryColor, Constant],
        ),
    );
    let got = draw(P, &units);
    assert_eq!(got, [13, 13, 115, 51]);
    units[0] = fixed(rgba(A), TexEnvMode::Modulate);
    assert_eq!(draw(P, &units), got);
}

// GL 1.5 §3.8.15: with all eight units, each applies in unit order to the
// previous one's result; a unit that is off passes its input through.
#[test]
fn eight_units_apply_in_order() {
    let add = |color: [f32; 4]| {
        let mut u = combined(
            rgba(A),
            both(
                CombineRgb::Add,
                CombineAlpha::Add,
                [Previous, Constant, Tex],
            ),
        );
        u.as_mut().unwrap().env.color = color;
        u
    };
    let modulate = |color: [f32; 4]| {
        let mut u = combined(
            rgba(A),
            both(
                CombineRgb::Modulate,
                CombineAlpha::Modulate,
                [Previous, Constant, Tex],
            ),
        );
        u.as_mut().unwrap().env.color = color;
        u
    };
    // Eight ADDs of 1/32 from 0: 0.25 (63.75); of 1/16 in G, 1/64 in B,
    // 1/8 in A: 0.5 (exactly 127.5 + 0.5 = 128), 0.125 (31.875), 1.
    let units: Units = std::array::from_fn(|_| add([1.0 / 32.0, 1.0 / 16.0, 1.0 / 64.0, 0.125]));
    assert_eq!(draw([0.0; 4], &units), [64, 128, 32, 255]);
    // Alternating ADD ¼ and MODULATE ½ from ½: ((((½ + ¼)·½ + ¼)·½ + ¼)·½
    // + ¼)·½ = 0.265625 (67.73); in the other order 0.5 (128).
    let units: Units = std::array::from_fn(|u| {
        if u % 2 == 0 {
            add([0.25; 4])
        } else {
            modulate([0.5; 4])
        }
    });
    assert_eq!(draw([0.5; 4], &units), [68; 4]);
    let units: Units = std::array::from_fn(|u| {
        if u % 2 == 1 {
            add([0.25; 4])
        } else {
            modulate([0.5; 4])
        }
    });
    assert_eq!(draw([0.5; 4], &units), [128; 4]);
    // Units 1, 4 and 6 off: ADD ¼, MODULATE ½, ADD ¼, MODULATE ½, ADD ¼
    // from 0 on units 0, 2, 3, 5, 7: ((¼·½ + ¼)·½) + ¼ = 0.4375 (111.56).
    let mut units: Units = Default::default();
    units[0] = add([0.25; 4]);
    units[2] = modulate([0.5; 4]);
    units[3] = add([0.25; 4]);
    units[5] = modulate([0.5; 4]);
    units[7] = add([0.25; 4]);
    assert_eq!(draw([0.0; 4], &units), [112; 4]);
    // Each unit clamps: from ½, ADD ¾ twice then MODULATE ½:
    // min(1, ½ + ¾) = 1, 1, then 0.5 (not (½ + ¾ + ¾)·½ = 1).
    let mut units: Units = Default::default();
    units[0] = add([0.75; 4]);
    units[1] = add([0.75; 4]);
    units[2] = modulate([0.5; 4]);
    assert_eq!(draw([0.5; 4], &units), [128; 4]);
}

// No NaN leaves a combine (GL 1.5 §3.8.13's clamp to [0, 1]): a NaN
// constant colour gives 0, which passes GL_ALPHA_TEST's GL_LESS 0.5 (a NaN
// alpha would fail every comparison but GL_NOTEQUAL and GL_ALWAYS).
#[test]
fn nan_inputs_give_no_nan() {
    let mut units = no_units();
    units[0] = combined(rgba(A), replace(Constant));
    units[0].as_mut().unwrap().env.color = [f32::NAN; 4];
    let got = draw_with(P, &units, |s| s.alpha_test = Some((CompareFunc::Less, 0.5)));
    assert_eq!(got, [0, 0, 0, 0]);
    // A NaN primary colour modulated: also 0, and the fragment passes.
    units[0] = combined(
        rgba(A),
        both(
            CombineRgb::Modulate,
            CombineAlpha::Modulate,
            [Tex, PrimaryColor, Constant],
        ),
    );
    let got = draw_with([f32::NAN; 4], &units, |s| {
        s.alpha_test = Some((CompareFunc::Less, 0.5))
    });
    assert_eq!(got, [0, 0, 0, 0]);
}

/// A `size` x `size` RGBA texture of smoothly varying texels, GL_LINEAR.
fn gradient(size: u32, seed: u32) -> Arc<Texture> {
    let px: Vec<[f32; 4]> = (0..size * size)
        .map(|k| {
            let (i, j) = ((k % size) as f32, (k / size) as f32);
            let s = seed as f32;
            [
                (i * 0.13 + s * 0.3).sin() * 0.5 + 0.5,
                (j * 0.17 + s).cos() * 0.5 + 0.5,
                ((i + j) * 0.05 + s * 0.7).sin() * 0.5 + 0.5,
                (i * j * 0.01 + s).cos() * 0.5 + 0.5,
            ]
        })
        .collect();
    let mut tex = Texture::new();
    tex.upload(0, BaseFormat::Rgba, size, size, Some(&px))
        .unwrap();
    tex.sampler.min_filter = MinFilter::Linear;
    tex.sampler.mag_filter = MagFilter::Linear;
    Arc::new(tex)
}

/// A 64x64 image of the triangle fan `corners` with per-vertex colours
/// and coordinates, drawn with `units` on `isa`.
fn varied_image(units: &Units, isa: Isa) -> Vec<[u8; 4]> {
    let size = 64;
    let mut fb = Framebuffer::new(size, size).unwrap();
    let mut state = DrawState::new(size as i32, size as i32);
    state.isa = isa;
    state.units = units.clone();
    let corners = [[-0.9, -1.0], [1.0, -0.7], [0.8, 0.95], [-1.0, 0.6]];
    let colors = [
        [1.0, 0.2, 0.0, 1.0],
        [0.0, 0.9, 0.3, 0.5],
        [0.4, 0.1, 1.0, 0.0],
        [0.7, 0.7, 0.7, 0.8],
    ];
    let verts: Vec<VertexInput> = (0..4)
        .map(|k| {
            let [x, y] = corners[k];
            let q = if k >= 2 { 0.5 } else { 1.0 };
            VertexInput {
                position: [x, y, 0.0, 1.0],
                color: colors[k],
                texcoords: std::array::from_fn(|u| {
                    let f = 1.0 + u as f32 * 0.37;
                    [x * f * q, y * f * q, 0.0, q]
                }),
                ..VertexInput::default()
            }
        })
        .collect();
    pipeline::draw(&mut fb, &state, Primitive::TriangleFan, &verts);
    fb.read_rgba8(0, 0, size, size)
}

// The combine draws give the same bytes on every instruction set (the
// lanes themselves are compared bit for bit in pipeline::combine's tests),
// through the interleaved path, the crossbar path and the primary-colour
// copy, with every function and a few scales.
#[test]
fn combine_draws_match_across_instruction_sets() {
    let mut configs: Vec<Units> = Vec::new();
    let rgbs = [
        CombineRgb::Replace,
        CombineRgb::Modulate,
        CombineRgb::Add,
        CombineRgb::AddSigned,
        CombineRgb::Interpolate,
        CombineRgb::Subtract,
        CombineRgb::Dot3Rgb,
        CombineRgb::Dot3Rgba,
    ];
    let alphas = [
        CombineAlpha::Replace,
        CombineAlpha::Modulate,
        CombineAlpha::Add,
        CombineAlpha::AddSigned,
        CombineAlpha::Interpolate,
        CombineAlpha::Subtract,
    ];
    for (k, &rgb) in rgbs.iter().enumerate() {
        let alpha = alphas[k % alphas.len()];
        let mut c = Combine {
            rgb,
            alpha,
            rgb_source: [Tex, Previous, PrimaryColor],
            rgb_operand: [
                RgbOperand::SrcColor,
                RgbOperand::OneMinusSrcColor,
                RgbOperand::SrcAlpha,
            ],
            alpha_source: [Previous, Tex, Constant],
            alpha_operand: [
                AlphaOperand::SrcAlpha,
                AlphaOperand::OneMinusSrcAlpha,
                AlphaOperand::SrcAlpha,
            ],
            rgb_scale: [1.0, 2.0, 4.0][k % 3],
            alpha_scale: [4.0, 1.0, 2.0][k % 3],
        };
        // Interleaved: one unit, then two (primary colour copied).
        let mut units = no_units();
        units[1] = combined(gradient(8, k as u32), c);
        configs.push(units.clone());
        units[0] = fixed(gradient(4, 9), TexEnvMode::Modulate);
        configs.push(units.clone());
        // Crossbar: unit 1 reads unit 3's texel, unit 3 unit 0's.
        c.rgb_source[2] = TexN(3);
        units[1] = combined(gradient(8, k as u32), c);
        let mut c3 = c;
        c3.rgb_source = [TexN(0), Previous, Tex];
        c3.rgb = CombineRgb::Interpolate;
        units[3] = combined(gradient(16, 3), c3);
        configs.push(units);
    }
    for units in &configs {
        let base = varied_image(units, Isa::Baseline);
        for isa in [Isa::Avx2, Isa::Avx512] {
            if isa.is_supported() {
                assert!(varied_image(units, isa) == base, "{isa:?}");
            }
        }
    }
}
