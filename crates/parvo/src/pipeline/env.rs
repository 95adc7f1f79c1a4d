//! The texture environment: how a texture unit combines its texel with the
//! incoming fragment colour (GL 1.5 §3.8.13, tables 3.22 and 3.23).
//!
//! These are the fixed functions; GL_COMBINE, whose sources go beyond the
//! unit's texel and the incoming colour, is [`super::combine`].

use super::state::{TexEnv, TexEnvMode};
use crate::cpu::Isa;
use crate::raster::{group, group_mut, Bits, ALL_GROUPS, BLOCK_PIXELS};
use crate::texture::BaseFormat;

/// One environment function: the result for fragment colour `cf`, texel
/// `ct` (expanded RGBA, as [`BaseFormat::expand`] gives it) of base format
/// `format`, and environment colour `cc`.
pub type EnvFn = fn(BaseFormat, [f32; 4], [f32; 4], &[f32; 4]) -> [f32; 4];

/// The function of `mode`, resolved once per draw; `None` for
/// GL_COMBINE, which is a [`super::combine::CombineProgram`], and for
/// GL_BUMP_PARVO, whose unit changes the normal, not the colour.
pub fn function(mode: TexEnvMode) -> Option<EnvFn> {
    Some(match mode {
        TexEnvMode::Replace => replace,
        TexEnvMode::Modulate => modulate,
        TexEnvMode::Decal => decal,
        TexEnvMode::Blend => blend,
        TexEnvMode::Add => add,
        TexEnvMode::Combine | TexEnvMode::Bump => return None,
    })
}

/// Colours of a whole block, structure-of-arrays: `c[component][pixel]`.
pub type BlockColors = [[f32; BLOCK_PIXELS]; 4];

/// An environment function over a block's pixels in lanes: `cf` becomes the
/// result for the texels `ct`, with the environment colour `cc`, in the
/// groups of sixteen lanes whose bit is set in the last argument (see
/// [`crate::raster::GROUP`]).
pub type EnvBlockFn = fn(&mut BlockColors, &BlockColors, &[f32; 4], u8);

/// The block form of `mode`'s function for a texture of base format
/// `format`, resolved once per draw: the per-pixel function inlined with the
/// format fixed, over every lane of the block (the compiler vectorises it;
/// the operations and their order are the per-pixel function's, so the
/// results are bit for bit the same).
///
/// `isa` selects the instruction set the loop is compiled for; it must be
/// one the CPU supports (else the baseline serves). `None` for GL_COMBINE
/// (a [`super::combine::CombineProgram`]).
pub fn block_function(mode: TexEnvMode, format: BaseFormat, isa: Isa) -> Option<EnvBlockFn> {
    let isa = if isa.is_supported() {
        isa
    } else {
        Isa::Baseline
    };
    macro_rules! on_block {
        ($f:ident, $format:expr) => {{
            #[inline(always)]
            fn body(cf: &mut BlockColors, ct: &BlockColors, cc: &[f32; 4], groups: u8) {
                #[inline(always)]
                fn lanes<const N: usize>(
                    cf: [&mut [f32; N]; 4],
                    ct: [&[f32; N]; 4],
                    cc: &[f32; 4],
                ) {
                    let [c0, c1, c2, c3] = cf;
                    for p in 0..N {
                        let out = $f(
                            $format,
                            [c0[p], c1[p], c2[p], c3[p]],
                            [ct[0][p], ct[1][p], ct[2][p], ct[3][p]],
                            cc,
                        );
                        c0[p] = out[0];
                        c1[p] = out[1];
                        c2[p] = out[2];
                        c3[p] = out[3];
                    }
                }
                if groups == ALL_GROUPS {
                    let [c0, c1, c2, c3] = cf;
                    lanes([c0, c1, c2, c3], [&ct[0], &ct[1], &ct[2], &ct[3]], cc);
                    return;
                }
                for g in Bits(groups as u64) {
                    let [c0, c1, c2, c3] = &mut *cf;
                    lanes(
                        [
                            group_mut(c0, g),
                            group_mut(c1, g),
                            group_mut(c2, g),
                            group_mut(c3, g),
                        ],
                        [
                            group(&ct[0], g),
                            group(&ct[1], g),
                            group(&ct[2], g),
                            group(&ct[3], g),
                        ],
                        cc,
                    );
                }
            }
            fn baseline(cf: &mut BlockColors, ct: &BlockColors, cc: &[f32; 4], groups: u8) {
                body(cf, ct, cc, groups)
            }
            #[cfg(target_arch = "x86_64")]
            fn avx2(cf: &mut BlockColors, ct: &BlockColors, cc: &[f32; 4], groups: u8) {
                #[target_feature(enable = "avx2")]
                fn wide(cf: &mut BlockColors, ct: &BlockColors, cc: &[f32; 4], groups: u8) {
                    body(cf, ct, cc, groups)
                }
                // SAFETY: `block_function` hands this out only when the CPU
                // supports AVX2.
                unsafe { wide(cf, ct, cc, groups) }
            }
            #[cfg(target_arch = "x86_64")]
            fn avx512(cf: &mut BlockColors, ct: &BlockColors, cc: &[f32; 4], groups: u8) {
                #[target_feature(enable = "avx512f,avx512bw,avx512vl,avx512dq,avx2")]
                fn wide(cf: &mut BlockColors, ct: &BlockColors, cc: &[f32; 4], groups: u8) {
                    body(cf, ct, cc, groups)
                }
                // SAFETY: `block_function` hands this out only when the CPU
                // supports AVX-512.
                unsafe { wide(cf, ct, cc, groups) }
            }
            match isa {
                #[cfg(target_arch = "x86_64")]
                Isa::Avx512 => avx512 as EnvBlockFn,
                #[cfg(target_arch = "x86_64")]
                Isa::Avx2 => avx2 as EnvBlockFn,
                _ => baseline as EnvBlockFn,
            }
        }};
    }
    macro_rules! per_format {
        ($f:ident) => {
            match format {
                BaseFormat::Alpha => on_block!($f, BaseFormat::Alpha),
                BaseFormat::Luminance => on_block!($f, BaseFormat::Luminance),
                BaseFormat::LuminanceAlpha => on_block!($f, BaseFormat::LuminanceAlpha),
                BaseFormat::Intensity => on_block!($f, BaseFormat::Intensity),
                BaseFormat::Rgb => on_block!($f, BaseFormat::Rgb),
                BaseFormat::Rgba => on_block!($f, BaseFormat::Rgba),
                // The fragment stage hands a depth texture's environment
                // the depth texture mode's format; this arm is its initial
                // GL_LUMINANCE.
                BaseFormat::DepthComponent => on_block!($f, BaseFormat::Luminance),
            }
        };
    }
    Some(match mode {
        TexEnvMode::Replace => per_format!(replace),
        TexEnvMode::Modulate => per_format!(modulate),
        TexEnvMode::Decal => per_format!(decal),
        TexEnvMode::Blend => per_format!(blend),
        TexEnvMode::Add => per_format!(add),
        TexEnvMode::Combine | TexEnvMode::Bump => return None,
    })
}

/// Applies `env` to fragment colour `cf` with texel `ct` of base format
/// `format` (the per-call form of [`function`]); `None` for GL_COMBINE
/// and GL_BUMP_PARVO.
#[inline]
pub fn apply(env: &TexEnv, format: BaseFormat, cf: [f32; 4], ct: [f32; 4]) -> Option<[f32; 4]> {
    function(env.mode).map(|f| f(format, cf, ct, &env.color))
}

/// The colour components r, g, b of `c` with alpha `a`.
#[inline(always)]
fn rgb_a(c: [f32; 4], a: f32) -> [f32; 4] {
    [c[0], c[1], c[2], a]
}

/// GL_REPLACE (table 3.22).
pub fn replace(format: BaseFormat, cf: [f32; 4], ct: [f32; 4], _cc: &[f32; 4]) -> [f32; 4] {
    use BaseFormat::*;
    match format {
        Alpha => rgb_a(cf, ct[3]),
        Luminance | DepthComponent | Rgb => rgb_a(ct, cf[3]),
        LuminanceAlpha | Intensity | Rgba => ct,
    }
}

/// GL_MODULATE (table 3.22).
pub fn modulate(format: BaseFormat, cf: [f32; 4], ct: [f32; 4], _cc: &[f32; 4]) -> [f32; 4] {
    use BaseFormat::*;
    let product = [cf[0] * ct[0], cf[1] * ct[1], cf[2] * ct[2], cf[3] * ct[3]];
    match format {
        Alpha => rgb_a(cf, product[3]),
        Luminance | DepthComponent | Rgb => rgb_a(product, cf[3]),
        LuminanceAlpha | Intensity | Rgba => product,
    }
}

/// GL_DECAL (table 3.22). GL leaves it undefined for the formats other than
/// RGB and RGBA; parvo then passes the fragment colour through unchanged,
/// as Mesa does.
pub fn decal(format: BaseFormat, cf: [f32; 4], ct: [f32; 4], _cc: &[f32; 4]) -> [f32; 4] {
    let at = ct[3];
    match format {
        BaseFormat::Rgb => rgb_a(ct, cf[3]),
        BaseFormat::Rgba => {
            let mix = |k: usize| cf[k] * (1.0 - at) + ct[k] * at;
            [mix(0), mix(1), mix(2), cf[3]]
        }
        _ => cf,
    }
}

/// GL_BLEND (table 3.23): the fragment colour blended towards the
/// environment colour by the texel.
pub fn blend(format: BaseFormat, cf: [f32; 4], ct: [f32; 4], cc: &[f32; 4]) -> [f32; 4] {
    use BaseFormat::*;
    let mix = |k: usize| cf[k] * (1.0 - ct[k]) + cc[k] * ct[k];
    let mixed = [mix(0), mix(1), mix(2), mix(3)];
    match format {
        Alpha => rgb_a(cf, cf[3] * ct[3]),
        Luminance | DepthComponent | Rgb => rgb_a(mixed, cf[3]),
        LuminanceAlpha | Rgba => rgb_a(mixed, cf[3] * ct[3]),
        Intensity => mixed,
    }
}

/// GL_ADD (table 3.23, GL_EXT_texture_env_add), clamped to 1.
pub fn add(format: BaseFormat, cf: [f32; 4], ct: [f32; 4], _cc: &[f32; 4]) -> [f32; 4] {
    use BaseFormat::*;
    let sum = |k: usize| (cf[k] + ct[k]).min(1.0);
    let sums = [sum(0), sum(1), sum(2), sum(3)];
    match format {
        Alpha => rgb_a(cf, cf[3] * ct[3]),
        Luminance | DepthComponent | Rgb => rgb_a(sums, cf[3]),
        LuminanceAlpha | Rgba => rgb_a(sums, cf[3] * ct[3]),
        Intensity => sums,
    }
}

#[cfg(test)]
mod block_tests {
    use super::*;

    /// The block form equals the per-pixel form bit for bit, for every mode
    /// and base format, on colours that exercise the clamps.
    #[test]
    fn block_form_equals_the_pixel_form() {
        let value = |p: usize, k: usize| ((p * 37 + k * 11) % 23) as f32 / 17.0 - 0.1;
        let cf: BlockColors = std::array::from_fn(|k| std::array::from_fn(|p| value(p, k)));
        let ct: BlockColors = std::array::from_fn(|k| std::array::from_fn(|p| value(p + 5, k + 1)));
        let cc = [0.2, 0.4, 0.6, 0.8];
        for mode in [
            TexEnvMode::Replace,
            TexEnvMode::Modulate,
            TexEnvMode::Decal,
            TexEnvMode::Blend,
            TexEnvMode::Add,
        ] {
            for format in [
                BaseFormat::Alpha,
                BaseFormat::Luminance,
                BaseFormat::LuminanceAlpha,
                BaseFormat::Intensity,
                BaseFormat::Rgb,
                BaseFormat::Rgba,
            ] {
                for isa in [Isa::Baseline, Isa::Avx2, Isa::Avx512] {
                    let mut got = cf;
                    block_function(mode, format, isa).unwrap()(&mut got, &ct, &cc, 0xF);
                    for p in 0..BLOCK_PIXELS {
                        let want = function(mode).unwrap()(
                            format,
                            std::array::from_fn(|k| cf[k][p]),
                            std::array::from_fn(|k| ct[k][p]),
                            &cc,
                        );
                        let got: [f32; 4] = std::array::from_fn(|k| got[k][p]);
                        assert_eq!(
                            got.map(f32::to_bits),
                            want.map(f32::to_bits),
                            "{mode:?} {format:?} {isa:?} pixel {p}"
                        );
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env(mode: TexEnvMode) -> TexEnv {
        TexEnv {
            mode,
            color: [0.2, 0.4, 0.6, 0.8],
            lod_bias: 0.0,
            ..TexEnv::default()
        }
    }

    const CF: [f32; 4] = [0.5, 0.25, 1.0, 0.5];

    fn close(a: Option<[f32; 4]>, b: [f32; 4]) {
        let a = a.expect("a fixed function");
        for k in 0..4 {
            assert!((a[k] - b[k]).abs() < 1e-6, "{a:?} vs {b:?}");
        }
    }

    // GL 1.5 table 3.22: REPLACE, MODULATE, DECAL.
    #[test]
    fn replace_modulate_decal_per_table_3_22() {
        let rgba = [0.2, 0.4, 0.6, 0.5];
        close(
            apply(&env(TexEnvMode::Replace), BaseFormat::Rgba, CF, rgba),
            rgba,
        );
        close(
            apply(
                &env(TexEnvMode::Replace),
                BaseFormat::Rgb,
                CF,
                [0.2, 0.4, 0.6, 1.0],
            ),
            [0.2, 0.4, 0.6, 0.5],
        );
        close(
            apply(
                &env(TexEnvMode::Replace),
                BaseFormat::Alpha,
                CF,
                [0.0, 0.0, 0.0, 0.3],
            ),
            [0.5, 0.25, 1.0, 0.3],
        );
        close(
            apply(
                &env(TexEnvMode::Modulate),
                BaseFormat::Luminance,
                CF,
                [0.5, 0.5, 0.5, 1.0],
            ),
            [0.25, 0.125, 0.5, 0.5],
        );
        close(
            apply(
                &env(TexEnvMode::Modulate),
                BaseFormat::Intensity,
                CF,
                [0.5; 4],
            ),
            [0.25, 0.125, 0.5, 0.25],
        );
        close(
            apply(&env(TexEnvMode::Decal), BaseFormat::Rgba, CF, rgba),
            [0.35, 0.325, 0.8, 0.5],
        );
        close(
            apply(&env(TexEnvMode::Decal), BaseFormat::Luminance, CF, rgba),
            CF,
        );
    }

    // GL 1.5 table 3.23: BLEND and ADD.
    #[test]
    fn blend_add_per_table_3_23() {
        let i = [0.5; 4];
        close(
            apply(&env(TexEnvMode::Blend), BaseFormat::Intensity, CF, i),
            [0.35, 0.325, 0.8, 0.65],
        );
        close(
            apply(
                &env(TexEnvMode::Blend),
                BaseFormat::LuminanceAlpha,
                CF,
                [0.5, 0.5, 0.5, 0.5],
            ),
            [0.35, 0.325, 0.8, 0.25],
        );
        close(
            apply(
                &env(TexEnvMode::Add),
                BaseFormat::Rgb,
                CF,
                [0.6, 0.6, 0.6, 1.0],
            ),
            [1.0, 0.85, 1.0, 0.5],
        );
        close(
            apply(&env(TexEnvMode::Add), BaseFormat::Intensity, CF, [0.7; 4]),
            [1.0, 0.95, 1.0, 1.0],
        );
    }
}
