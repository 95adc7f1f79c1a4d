//! GL_COMBINE, the programmable texture environment (ARB_texture_env_combine,
//! _crossbar and _dot3; GL 1.5 §3.13.2, tables 3.24–3.26).
//!
//! A unit in GL_COMBINE mode computes its RGB and its alpha separately,
//! each as one of a few functions of up to three arguments. Each argument
//! is a source (this unit's texel, another unit's texel, the constant
//! colour, the primary colour or the previous unit's result) with an
//! operand that picks its colour or alpha, or one minus them; the result is
//! scaled and clamped to [0, 1].

/// GL_COMBINE_RGB (GL 1.5 table 3.24).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum CombineRgb {
    /// GL_REPLACE: Arg0.
    Replace,
    /// GL_MODULATE: Arg0 × Arg1 (the initial value).
    #[default]
    Modulate,
    /// GL_ADD: Arg0 + Arg1.
    Add,
    /// GL_ADD_SIGNED: Arg0 + Arg1 − ½.
    AddSigned,
    /// GL_INTERPOLATE: Arg0 × Arg2 + Arg1 × (1 − Arg2).
    Interpolate,
    /// GL_SUBTRACT: Arg0 − Arg1.
    Subtract,
    /// GL_DOT3_RGB: 4 × ((r₀−½)(r₁−½) + (g₀−½)(g₁−½) + (b₀−½)(b₁−½)) in
    /// each of R, G, B.
    Dot3Rgb,
    /// GL_DOT3_RGBA: the same dot product in R, G, B and A (the alpha
    /// function is then not used).
    Dot3Rgba,
}

/// GL_COMBINE_ALPHA (GL 1.5 table 3.25: the RGB functions but the dot
/// products).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum CombineAlpha {
    /// GL_REPLACE.
    Replace,
    /// GL_MODULATE (the initial value).
    #[default]
    Modulate,
    /// GL_ADD.
    Add,
    /// GL_ADD_SIGNED.
    AddSigned,
    /// GL_INTERPOLATE.
    Interpolate,
    /// GL_SUBTRACT.
    Subtract,
}

/// GL_SOURCEn_RGB / GL_SOURCEn_ALPHA (GL 1.5 table 3.26).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CombineSource {
    /// GL_TEXTURE: this unit's texel.
    Texture,
    /// GL_TEXTUREn (ARB_texture_env_crossbar): unit n's texel. If unit n
    /// is not enabled, the referring unit passes its input through as if
    /// its texturing were off (GL 1.5 §3.13.2).
    TextureUnit(u8),
    /// GL_CONSTANT: the unit's GL_TEXTURE_ENV_COLOR.
    Constant,
    /// GL_PRIMARY_COLOR: the fragment's colour before texturing.
    PrimaryColor,
    /// GL_PREVIOUS: the previous unit's result (the primary colour on
    /// unit 0).
    Previous,
}

/// GL_OPERANDn_RGB.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RgbOperand {
    /// GL_SRC_COLOR.
    SrcColor,
    /// GL_ONE_MINUS_SRC_COLOR.
    OneMinusSrcColor,
    /// GL_SRC_ALPHA (the source's alpha in each of R, G, B).
    SrcAlpha,
    /// GL_ONE_MINUS_SRC_ALPHA.
    OneMinusSrcAlpha,
}

/// GL_OPERANDn_ALPHA.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum AlphaOperand {
    /// GL_SRC_ALPHA.
    SrcAlpha,
    /// GL_ONE_MINUS_SRC_ALPHA.
    OneMinusSrcAlpha,
}

/// One unit's GL_COMBINE state (used when its GL_TEXTURE_ENV_MODE is
/// GL_COMBINE; kept whatever the mode, as GL keeps it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Combine {
    /// GL_COMBINE_RGB.
    pub rgb: CombineRgb,
    /// GL_COMBINE_ALPHA.
    pub alpha: CombineAlpha,
    /// GL_SOURCE0_RGB .. GL_SOURCE2_RGB.
    pub rgb_source: [CombineSource; 3],
    /// GL_OPERAND0_RGB .. GL_OPERAND2_RGB.
    pub rgb_operand: [RgbOperand; 3],
    /// GL_SOURCE0_ALPHA .. GL_SOURCE2_ALPHA.
    pub alpha_source: [CombineSource; 3],
    /// GL_OPERAND0_ALPHA .. GL_OPERAND2_ALPHA.
    pub alpha_operand: [AlphaOperand; 3],
    /// GL_RGB_SCALE: 1, 2 or 4.
    pub rgb_scale: f32,
    /// GL_ALPHA_SCALE: 1, 2 or 4.
    pub alpha_scale: f32,
}

impl Default for Combine {
    /// GL's initial values (GL 1.5 table 6.19): Arg0 = this texel, Arg1 =
    /// the previous result, Arg2 = the constant; colours for the first two
    /// RGB arguments, alpha for the third and for every alpha argument;
    /// scales 1.
    fn default() -> Self {
        Combine {
            rgb: CombineRgb::Modulate,
            alpha: CombineAlpha::Modulate,
            rgb_source: [
                CombineSource::Texture,
                CombineSource::Previous,
                CombineSource::Constant,
            ],
            rgb_operand: [
                RgbOperand::SrcColor,
                RgbOperand::SrcColor,
                RgbOperand::SrcAlpha,
            ],
            alpha_source: [
                CombineSource::Texture,
                CombineSource::Previous,
                CombineSource::Constant,
            ],
            alpha_operand: [AlphaOperand::SrcAlpha; 3],
            rgb_scale: 1.0,
            alpha_scale: 1.0,
        }
    }
}
