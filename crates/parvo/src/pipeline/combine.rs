//! GL_COMBINE, the programmable texture environment (ARB_texture_env_combine,
//! _crossbar and _dot3; GL 1.5 §3.8.13, tables 3.24–3.26).
//!
//! A unit in GL_COMBINE mode computes its RGB and its alpha separately,
//! each as one of a few functions of up to three arguments. Each argument
//! is a source (this unit's texel, another unit's texel, the constant
//! colour, the primary colour or the previous unit's result) with an
//! operand that picks its colour or alpha, or one minus them; the result is
//! scaled and clamped to [0, 1].
//!
//! # Evaluation in lanes
//!
//! [`CombineProgram`] is one unit's combine resolved when the draw starts:
//! each argument's source becomes a place in the block (the block's colour,
//! the constant colour splatted across a group, or four arrays of the
//! fragment stage's lanes, [`SourceLanes`]), and the block function is
//! chosen for the draw's instruction set. Per group of sixteen lanes it
//! fetches the arguments with their operands, applies the RGB and alpha
//! functions, then the scales and the clamp, and writes the result over the
//! block's colour. The mode is decided once per group, never per pixel;
//! each GL concept (an argument with its operand, each function, the scale
//! and clamp) is one small function over a group's lanes.
//!
//! # Decisions the specification leaves to read
//!
//! - **The scales apply to the dot products, and GL_ALPHA_SCALE to
//!   GL_DOT3_RGBA's alpha.** ARB_texture_env_combine: "The RGB and ALPHA
//!   results of the texture function are then multiplied by the values of
//!   RGB_SCALE_ARB and ALPHA_SCALE, respectively. The results are clamped
//!   to \[0,1\]." ARB_texture_env_dot3 (issue 2) drops the EXT version's
//!   exemption of the dot products from the scales, and says of
//!   DOT3_RGBA_ARB: "This value is placed into all four r,g,b,a components
//!   of the output. Note that the result generated from COMBINE_ALPHA_ARB
//!   function is ignored." The dot product placed in alpha is then the
//!   alpha result, and alpha results are multiplied by ALPHA_SCALE. The
//!   core specification (GL 1.3 onwards; GL 1.5 §3.8.13) carries both texts
//!   over. (Mesa's fixed-function fragment program does the same; its
//!   older swrast copies the RGB-scaled value into alpha.)
//! - **Only the arguments a function reads are references.**
//!   ARB_texture_env_crossbar: "If a texture environment for a given
//!   texture unit references a texture unit that is disabled or does not
//!   have a valid texture object bound to it, then it is as if texture
//!   blending is disabled for the given texture unit." A source is taken
//!   as referenced when the unit's RGB or alpha function reads it
//!   ([`Combine::sources_read`]: GL_REPLACE reads Arg0, GL_INTERPOLATE
//!   Arg0..Arg2, the others Arg0 and Arg1; GL_DOT3_RGBA no alpha
//!   argument), as Mesa does. Such a unit passes its input colour through
//!   unchanged; its own texels stay available to the other units. A
//!   GL_TEXTUREn beyond the units the engine has counts as a disabled
//!   unit. (Later core texts call the result of such a reference
//!   undefined; the extension's rule is one result they allow.)

use super::env::BlockColors;
use crate::cpu::Isa;
use crate::raster::{group, group_mut, Bits, BLOCK_PIXELS, GROUP};
use crate::MAX_TEXTURE_UNITS;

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

/// GL_COMBINE_ALPHA (GL 1.5 table 3.24: the RGB functions but the dot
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

/// GL_SOURCEn_RGB / GL_SOURCEn_ALPHA (GL 1.5 tables 3.25 and 3.26).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CombineSource {
    /// GL_TEXTURE: this unit's texel.
    Texture,
    /// GL_TEXTUREn (ARB_texture_env_crossbar): unit n's texel. If unit n
    /// is not enabled, the referring unit passes its input through as if
    /// its texture blending were off (ARB_texture_env_crossbar; see the
    /// module's notes).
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

impl CombineRgb {
    /// How many arguments the function reads (GL 1.5 table 3.24): one for
    /// GL_REPLACE, three for GL_INTERPOLATE, two for the others.
    pub fn arity(self) -> usize {
        match self {
            CombineRgb::Replace => 1,
            CombineRgb::Interpolate => 3,
            _ => 2,
        }
    }
}

impl CombineAlpha {
    /// How many arguments the function reads (GL 1.5 table 3.24).
    pub fn arity(self) -> usize {
        match self {
            CombineAlpha::Replace => 1,
            CombineAlpha::Interpolate => 3,
            _ => 2,
        }
    }
}

impl Combine {
    /// The sources the unit's functions read: the RGB function's arguments,
    /// then the alpha function's (none under GL_DOT3_RGBA, whose alpha
    /// function is not used). These are the references of the crossbar
    /// rule (see the module's notes).
    pub fn sources_read(&self) -> impl Iterator<Item = CombineSource> + '_ {
        let alpha = if self.rgb == CombineRgb::Dot3Rgba {
            0
        } else {
            self.alpha.arity()
        };
        self.rgb_source[..self.rgb.arity()]
            .iter()
            .chain(&self.alpha_source[..alpha])
            .copied()
    }
}

/// Where a draw's fragment stage keeps a combine's sources for a block:
/// arrays of lanes (one per component, R, G, B, A), indices into the slice
/// [`CombineProgram::apply`] reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SourceLanes {
    /// Per texture unit, the first of the four arrays holding its texels,
    /// or `None` where they are not kept (the unit is not enabled, or it is
    /// not the unit the program is for and the draw keeps one unit's
    /// texels at a time).
    pub texels: [Option<usize>; MAX_TEXTURE_UNITS],
    /// The first of the four arrays holding the primary colour, or `None`
    /// when the block's colour is still the primary colour where the unit
    /// runs (no unit before it changed it): GL_PRIMARY_COLOR is then
    /// GL_PREVIOUS.
    pub primary: Option<usize>,
}

/// A combine function without the dot products (GL 1.5 table 3.24).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Function {
    Replace,
    Modulate,
    Add,
    AddSigned,
    Interpolate,
    Subtract,
}

impl From<CombineAlpha> for Function {
    fn from(f: CombineAlpha) -> Function {
        match f {
            CombineAlpha::Replace => Function::Replace,
            CombineAlpha::Modulate => Function::Modulate,
            CombineAlpha::Add => Function::Add,
            CombineAlpha::AddSigned => Function::AddSigned,
            CombineAlpha::Interpolate => Function::Interpolate,
            CombineAlpha::Subtract => Function::Subtract,
        }
    }
}

/// The RGB function as the program runs it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum RgbFunction {
    /// The same function in each of R, G and B.
    PerComponent(Function),
    /// GL_DOT3_RGB.
    Dot3Rgb,
    /// GL_DOT3_RGBA (the alpha function is not run).
    Dot3Rgba,
}

/// Where an argument's source is in the block, resolved for the draw.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Place {
    /// The block's colour: the previous unit's result.
    Previous,
    /// The program's splatted constant colour.
    Constant,
    /// Four arrays of lanes, from this index.
    Lanes(u8),
}

/// A group's lanes of one component.
type Lanes = [f32; GROUP];

/// The block function of a program, for one instruction set.
type RunFn = fn(&CombineProgram, &mut BlockColors, &[[f32; BLOCK_PIXELS]], u8);

/// One texture unit's GL_COMBINE, resolved when the draw starts (see the
/// module's notes): the functions, each argument's place and operand, the
/// scales, and the block loop for the draw's instruction set.
#[derive(Debug, Clone)]
pub struct CombineProgram {
    rgb: RgbFunction,
    alpha: Function,
    rgb_args: [(Place, RgbOperand); 3],
    alpha_args: [(Place, AlphaOperand); 3],
    rgb_arity: usize,
    /// 0 under GL_DOT3_RGBA.
    alpha_arity: usize,
    rgb_scale: f32,
    alpha_scale: f32,
    /// GL_TEXTURE_ENV_COLOR.
    constant: [f32; 4],
    run: RunFn,
}

impl CombineProgram {
    /// Resolves `combine` for texture unit `unit`, whose environment colour
    /// is `constant`, with its sources where `lanes` says, for instruction
    /// set `isa` (one the CPU does not run falls back to the baseline).
    ///
    /// `None` when a source the functions read has no lanes: a GL_TEXTUREn
    /// of a unit that is not enabled. The unit's texture blending is then
    /// off and its input colour passes through (ARB_texture_env_crossbar).
    pub fn new(
        combine: &Combine,
        constant: [f32; 4],
        unit: usize,
        lanes: &SourceLanes,
        isa: Isa,
    ) -> Option<CombineProgram> {
        let place = |source: CombineSource| -> Option<Place> {
            let at = |first: usize| u8::try_from(first).ok().map(Place::Lanes);
            let texels = |n: usize| lanes.texels.get(n).copied().flatten().and_then(at);
            match source {
                CombineSource::Texture => texels(unit),
                CombineSource::TextureUnit(n) => texels(n as usize),
                CombineSource::Constant => Some(Place::Constant),
                CombineSource::PrimaryColor => match lanes.primary {
                    Some(first) => at(first),
                    None => Some(Place::Previous),
                },
                CombineSource::Previous => Some(Place::Previous),
            }
        };
        let (rgb_arity, alpha_arity) = match combine.rgb {
            CombineRgb::Dot3Rgba => (2, 0),
            rgb => (rgb.arity(), combine.alpha.arity()),
        };
        // Unread arguments are never fetched: their places do not matter.
        let mut rgb_args = [(Place::Constant, RgbOperand::SrcColor); 3];
        let rgb_in = combine.rgb_source.iter().zip(combine.rgb_operand);
        for (arg, (&source, operand)) in rgb_args.iter_mut().zip(rgb_in).take(rgb_arity) {
            *arg = (place(source)?, operand);
        }
        let mut alpha_args = [(Place::Constant, AlphaOperand::SrcAlpha); 3];
        let alpha_in = combine.alpha_source.iter().zip(combine.alpha_operand);
        for (arg, (&source, operand)) in alpha_args.iter_mut().zip(alpha_in).take(alpha_arity) {
            *arg = (place(source)?, operand);
        }
        let rgb = match combine.rgb {
            CombineRgb::Replace => RgbFunction::PerComponent(Function::Replace),
            CombineRgb::Modulate => RgbFunction::PerComponent(Function::Modulate),
            CombineRgb::Add => RgbFunction::PerComponent(Function::Add),
            CombineRgb::AddSigned => RgbFunction::PerComponent(Function::AddSigned),
            CombineRgb::Interpolate => RgbFunction::PerComponent(Function::Interpolate),
            CombineRgb::Subtract => RgbFunction::PerComponent(Function::Subtract),
            CombineRgb::Dot3Rgb => RgbFunction::Dot3Rgb,
            CombineRgb::Dot3Rgba => RgbFunction::Dot3Rgba,
        };
        let isa = if isa.is_supported() {
            isa
        } else {
            Isa::Baseline
        };
        let run: RunFn = match isa {
            #[cfg(target_arch = "x86_64")]
            Isa::Avx512 => run_avx512,
            #[cfg(target_arch = "x86_64")]
            Isa::Avx2 => run_avx2,
            _ => run_baseline,
        };
        Some(CombineProgram {
            rgb,
            alpha: combine.alpha.into(),
            rgb_args,
            alpha_args,
            rgb_arity,
            alpha_arity,
            rgb_scale: combine.rgb_scale,
            alpha_scale: combine.alpha_scale,
            constant,
            run,
        })
    }

    /// Runs the program over the groups of sixteen lanes whose bit is set
    /// in `groups` (see [`crate::raster::GROUP`]): `color` (the previous
    /// unit's result) becomes this unit's, with its other sources read
    /// from `lanes` where the program's [`SourceLanes`] said.
    ///
    /// Panics if `lanes` is shorter than those places need.
    #[inline]
    pub fn apply(&self, color: &mut BlockColors, lanes: &[[f32; BLOCK_PIXELS]], groups: u8) {
        (self.run)(self, color, lanes, groups)
    }

    /// A place's four components in group `g` (`constant` is the constant
    /// colour across a group's lanes).
    #[inline(always)]
    fn fetch<'a>(
        place: Place,
        color: &'a BlockColors,
        lanes: &'a [[f32; BLOCK_PIXELS]],
        constant: &'a [Lanes; 4],
        g: usize,
    ) -> [&'a Lanes; 4] {
        match place {
            Place::Previous => [
                group(&color[0], g),
                group(&color[1], g),
                group(&color[2], g),
                group(&color[3], g),
            ],
            Place::Constant => [&constant[0], &constant[1], &constant[2], &constant[3]],
            Place::Lanes(i) => {
                let i = i as usize;
                [
                    group(&lanes[i], g),
                    group(&lanes[i + 1], g),
                    group(&lanes[i + 2], g),
                    group(&lanes[i + 3], g),
                ]
            }
        }
    }

    /// The program on group `g`: every argument is fetched before the
    /// block's colour (which may be one) is overwritten.
    #[inline(always)]
    fn group(
        &self,
        color: &mut BlockColors,
        lanes: &[[f32; BLOCK_PIXELS]],
        constant: &[Lanes; 4],
        g: usize,
    ) {
        let mut rgb = [[[0.0; GROUP]; 3]; 3];
        let mut alpha = [[0.0; GROUP]; 3];
        {
            let color = &*color;
            for (arg, &(place, operand)) in rgb.iter_mut().zip(&self.rgb_args).take(self.rgb_arity)
            {
                rgb_argument(operand, Self::fetch(place, color, lanes, constant, g), arg);
            }
            for (arg, &(place, operand)) in alpha
                .iter_mut()
                .zip(&self.alpha_args)
                .take(self.alpha_arity)
            {
                alpha_argument(
                    operand,
                    Self::fetch(place, color, lanes, constant, g)[3],
                    arg,
                );
            }
        }
        let [r, gr, b, a] = color;
        let out = [group_mut(r, g), group_mut(gr, g), group_mut(b, g)];
        let a = group_mut(a, g);
        match self.rgb {
            RgbFunction::PerComponent(f) => {
                for (k, out) in out.into_iter().enumerate() {
                    function(f, [&rgb[0][k], &rgb[1][k], &rgb[2][k]], out);
                    scale_clamp(out, self.rgb_scale);
                }
            }
            RgbFunction::Dot3Rgb | RgbFunction::Dot3Rgba => {
                let mut dot = [0.0; GROUP];
                dot3(&rgb[0], &rgb[1], &mut dot);
                for out in out {
                    *out = dot;
                    scale_clamp(out, self.rgb_scale);
                }
                if self.rgb == RgbFunction::Dot3Rgba {
                    // The dot product is the alpha result: GL_ALPHA_SCALE
                    // applies (see the module's notes).
                    *a = dot;
                    scale_clamp(a, self.alpha_scale);
                    return;
                }
            }
        }
        function(self.alpha, [&alpha[0], &alpha[1], &alpha[2]], a);
        scale_clamp(a, self.alpha_scale);
    }
}

/// The program over the live groups, inlined into one function per
/// instruction set.
#[inline(always)]
fn run(p: &CombineProgram, color: &mut BlockColors, lanes: &[[f32; BLOCK_PIXELS]], groups: u8) {
    let c = p.constant;
    let constant = [[c[0]; GROUP], [c[1]; GROUP], [c[2]; GROUP], [c[3]; GROUP]];
    for g in Bits(groups as u64) {
        p.group(color, lanes, &constant, g);
    }
}

fn run_baseline(
    p: &CombineProgram,
    color: &mut BlockColors,
    lanes: &[[f32; BLOCK_PIXELS]],
    groups: u8,
) {
    run(p, color, lanes, groups)
}

#[cfg(target_arch = "x86_64")]
fn run_avx2(
    p: &CombineProgram,
    color: &mut BlockColors,
    lanes: &[[f32; BLOCK_PIXELS]],
    groups: u8,
) {
    #[target_feature(enable = "avx2")]
    fn wide(
        p: &CombineProgram,
        color: &mut BlockColors,
        lanes: &[[f32; BLOCK_PIXELS]],
        groups: u8,
    ) {
        run(p, color, lanes, groups)
    }
    // SAFETY: `CombineProgram::new` chooses this only when the CPU supports
    // AVX2.
    unsafe { wide(p, color, lanes, groups) }
}

#[cfg(target_arch = "x86_64")]
fn run_avx512(
    p: &CombineProgram,
    color: &mut BlockColors,
    lanes: &[[f32; BLOCK_PIXELS]],
    groups: u8,
) {
    #[target_feature(enable = "avx512f,avx512bw,avx512vl,avx512dq,avx2")]
    fn wide(
        p: &CombineProgram,
        color: &mut BlockColors,
        lanes: &[[f32; BLOCK_PIXELS]],
        groups: u8,
    ) {
        run(p, color, lanes, groups)
    }
    // SAFETY: `CombineProgram::new` chooses this only when the CPU supports
    // AVX-512.
    unsafe { wide(p, color, lanes, groups) }
}

/// `1 − x` in each lane.
#[inline(always)]
fn one_minus(x: &Lanes, out: &mut Lanes) {
    for (o, x) in out.iter_mut().zip(x) {
        *o = 1.0 - x;
    }
}

/// One RGB argument from its source's components `src` (R, G, B, A) and
/// its operand (GL 1.5 table 3.25): the colour, one minus it, the alpha in
/// each of R, G, B, or one minus that.
#[inline(always)]
fn rgb_argument(operand: RgbOperand, src: [&Lanes; 4], out: &mut [Lanes; 3]) {
    match operand {
        RgbOperand::SrcColor => {
            for (o, s) in out.iter_mut().zip(src) {
                *o = *s;
            }
        }
        RgbOperand::OneMinusSrcColor => {
            for (o, s) in out.iter_mut().zip(src) {
                one_minus(s, o);
            }
        }
        RgbOperand::SrcAlpha => {
            for o in out.iter_mut() {
                *o = *src[3];
            }
        }
        RgbOperand::OneMinusSrcAlpha => {
            let [r, g, b] = out;
            one_minus(src[3], r);
            *g = *r;
            *b = *r;
        }
    }
}

/// One alpha argument from its source's alpha `src` and its operand
/// (GL 1.5 table 3.26): the alpha or one minus it.
#[inline(always)]
fn alpha_argument(operand: AlphaOperand, src: &Lanes, out: &mut Lanes) {
    match operand {
        AlphaOperand::SrcAlpha => *out = *src,
        AlphaOperand::OneMinusSrcAlpha => one_minus(src, out),
    }
}

/// A function of table 3.24 on one component's arguments.
#[inline(always)]
fn function(f: Function, arg: [&Lanes; 3], out: &mut Lanes) {
    let [a0, a1, a2] = arg;
    match f {
        Function::Replace => replace(a0, out),
        Function::Modulate => modulate(a0, a1, out),
        Function::Add => add(a0, a1, out),
        Function::AddSigned => add_signed(a0, a1, out),
        Function::Interpolate => interpolate(a0, a1, a2, out),
        Function::Subtract => subtract(a0, a1, out),
    }
}

/// GL_REPLACE: Arg0.
#[inline(always)]
fn replace(a0: &Lanes, out: &mut Lanes) {
    *out = *a0;
}

/// GL_MODULATE: Arg0 × Arg1.
#[inline(always)]
fn modulate(a0: &Lanes, a1: &Lanes, out: &mut Lanes) {
    for l in 0..GROUP {
        out[l] = a0[l] * a1[l];
    }
}

/// GL_ADD: Arg0 + Arg1.
#[inline(always)]
fn add(a0: &Lanes, a1: &Lanes, out: &mut Lanes) {
    for l in 0..GROUP {
        out[l] = a0[l] + a1[l];
    }
}

/// GL_ADD_SIGNED: (Arg0 + Arg1) − ½.
#[inline(always)]
fn add_signed(a0: &Lanes, a1: &Lanes, out: &mut Lanes) {
    for l in 0..GROUP {
        out[l] = a0[l] + a1[l] - 0.5;
    }
}

/// GL_INTERPOLATE: Arg0 × Arg2 + Arg1 × (1 − Arg2).
#[inline(always)]
fn interpolate(a0: &Lanes, a1: &Lanes, a2: &Lanes, out: &mut Lanes) {
    for l in 0..GROUP {
        out[l] = a0[l] * a2[l] + a1[l] * (1.0 - a2[l]);
    }
}

/// GL_SUBTRACT: Arg0 − Arg1.
#[inline(always)]
fn subtract(a0: &Lanes, a1: &Lanes, out: &mut Lanes) {
    for l in 0..GROUP {
        out[l] = a0[l] - a1[l];
    }
}

/// GL_DOT3_RGB and GL_DOT3_RGBA (ARB_texture_env_dot3) from the RGB
/// arguments Arg0 and Arg1: 4 × ((r₀ − ½)(r₁ − ½) + (g₀ − ½)(g₁ − ½) +
/// (b₀ − ½)(b₁ − ½)), summed left to right.
#[inline(always)]
fn dot3(a0: &[Lanes; 3], a1: &[Lanes; 3], out: &mut Lanes) {
    for l in 0..GROUP {
        let r = (a0[0][l] - 0.5) * (a1[0][l] - 0.5);
        let g = (a0[1][l] - 0.5) * (a1[1][l] - 0.5);
        let b = (a0[2][l] - 0.5) * (a1[2][l] - 0.5);
        out[l] = 4.0 * (r + g + b);
    }
}

/// GL_RGB_SCALE or GL_ALPHA_SCALE, then the clamp to [0, 1]; NaN becomes 0
/// (`f32::max` takes the number), so no NaN leaves a combine. The final
/// `+ 0.0` makes a zero +0: `max` may return either of −0 and +0 (which
/// one depends on how the compiler lowers it), and the lanes must give the
/// same bits on every instruction set and optimisation level.
#[inline(always)]
// Not `clamp`, which keeps NaN.
#[allow(clippy::manual_clamp)]
fn scale_clamp(x: &mut Lanes, scale: f32) {
    for v in x.iter_mut() {
        *v = (*v * scale).max(0.0).min(1.0) + 0.0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fragment stage's lanes as the tests lay them out: unit u's
    /// texels from 4u, the primary colour from 32.
    const PRIMARY: usize = 4 * MAX_TEXTURE_UNITS;
    type AllLanes = [[f32; BLOCK_PIXELS]; PRIMARY + 4];

    fn every_unit_kept(primary: Option<usize>) -> SourceLanes {
        SourceLanes {
            texels: std::array::from_fn(|n| Some(4 * n)),
            primary,
        }
    }

    /// Constant sources: the previous colour, each unit's texel, the
    /// primary colour, all the same in every lane.
    struct Uniform {
        previous: [f32; 4],
        texels: [[f32; 4]; MAX_TEXTURE_UNITS],
        primary: [f32; 4],
    }

    const P: [f32; 4] = [0.75, 0.5, 0.25, 0.5];
    const T: [f32; 4] = [0.5, 0.25, 1.0, 0.75];
    const CC: [f32; 4] = [0.25, 0.25, 0.5, 0.125];
    const F: [f32; 4] = [0.125, 0.375, 0.625, 0.875];

    fn uniform() -> Uniform {
        Uniform {
            previous: P,
            texels: std::array::from_fn(|n| {
                if n == 0 {
                    T
                } else {
                    [n as f32 / 8.0, 1.0 - n as f32 / 8.0, 0.5, n as f32 / 16.0]
                }
            }),
            primary: F,
        }
    }

    /// `combine` on unit 0 with constant `CC` over a block of `inputs`,
    /// on every instruction set (which must agree bit for bit); the
    /// result at one pixel.
    fn eval(combine: &Combine, inputs: &Uniform) -> [f32; 4] {
        let mut lanes: AllLanes = [[0.0; BLOCK_PIXELS]; PRIMARY + 4];
        for n in 0..MAX_TEXTURE_UNITS {
            for k in 0..4 {
                lanes[4 * n + k] = [inputs.texels[n][k]; BLOCK_PIXELS];
            }
        }
        for k in 0..4 {
            lanes[PRIMARY + k] = [inputs.primary[k]; BLOCK_PIXELS];
        }
        let mut results = Vec::new();
        for isa in [Isa::Baseline, Isa::Avx2, Isa::Avx512] {
            let program =
                CombineProgram::new(combine, CC, 0, &every_unit_kept(Some(PRIMARY)), isa).unwrap();
            let mut color: BlockColors = inputs.previous.map(|c| [c; BLOCK_PIXELS]);
            program.apply(&mut color, &lanes, 0xF);
            for c in &color {
                assert!(c.iter().all(|v| v.to_bits() == c[0].to_bits()));
            }
            results.push(std::array::from_fn::<f32, 4, _>(|k| color[k][0]));
        }
        for r in &results {
            assert_eq!(r.map(f32::to_bits), results[0].map(f32::to_bits));
        }
        results[0]
    }

    /// A combine with the same function, sources and operands in RGB and
    /// alpha where the alpha has them.
    fn combine(rgb: CombineRgb, alpha: CombineAlpha) -> Combine {
        Combine {
            rgb,
            alpha,
            ..Combine::default()
        }
    }

    // GL 1.5 table 3.24 with the initial sources (table 6.19): Arg0 = the
    // texel T, Arg1 = the previous colour P, Arg2 = the constant CC (its
    // alpha for the RGB function, by the initial GL_OPERAND2_RGB); every
    // value a sum of powers of two, so the results are exact.
    #[test]
    fn every_function_per_table_3_24() {
        use CombineAlpha as A;
        use CombineRgb as R;
        let cases = [
            // Arg0.
            (R::Replace, A::Replace, [0.5, 0.25, 1.0, 0.75]),
            // Arg0 · Arg1.
            (R::Modulate, A::Modulate, [0.375, 0.125, 0.25, 0.375]),
            // Arg0 + Arg1, clamped: 1.25, 0.75, 1.25; 1.25.
            (R::Add, A::Add, [1.0, 0.75, 1.0, 1.0]),
            // Arg0 + Arg1 − ½.
            (R::AddSigned, A::AddSigned, [0.75, 0.25, 0.75, 0.75]),
            // Arg0 · Arg2 + Arg1 · (1 − Arg2) with Arg2 = Ac = 0.125:
            // 0.5/8 + 0.75·7/8 = 0.71875, 0.25/8 + 0.5·7/8 = 0.46875,
            // 1/8 + 0.25·7/8 = 0.34375; 0.75/8 + 0.5·7/8 = 0.53125.
            (
                R::Interpolate,
                A::Interpolate,
                [0.71875, 0.46875, 0.34375, 0.53125],
            ),
            // Arg0 − Arg1, clamped at 0: −0.25, −0.25, 0.75; 0.25.
            (R::Subtract, A::Subtract, [0.0, 0.0, 0.75, 0.25]),
        ];
        for (rgb, alpha, want) in cases {
            assert_eq!(eval(&combine(rgb, alpha), &uniform()), want, "{rgb:?}");
        }
        // The RGB and alpha functions are independent.
        assert_eq!(
            eval(&combine(R::Modulate, A::Add), &uniform()),
            [0.375, 0.125, 0.25, 1.0]
        );
        assert_eq!(
            eval(&combine(R::Add, A::Replace), &uniform()),
            [1.0, 0.75, 1.0, 0.75]
        );
    }

    // GL 1.5 table 3.24 (ARB_texture_env_dot3): the dot product of Arg0
    // and Arg1 less ½, times 4, in R, G, B; and in A for GL_DOT3_RGBA,
    // whose alpha function is not used; the scales apply (RGB's to R, G,
    // B and ALPHA_SCALE to DOT3_RGBA's alpha, see the module's notes).
    #[test]
    fn dot3_per_table_3_24() {
        let mut inputs = uniform();
        inputs.texels[0] = [1.0, 0.75, 0.5, 0.0];
        inputs.previous = [1.0, 0.25, 0.75, 1.0];
        // 4 · (½·½ + ¼·(−¼) + 0·¼) = 0.75.
        let mut c = combine(CombineRgb::Dot3Rgb, CombineAlpha::Replace);
        assert_eq!(eval(&c, &inputs), [0.75, 0.75, 0.75, 0.0]);
        c.rgb_scale = 2.0;
        c.alpha_scale = 4.0;
        assert_eq!(eval(&c, &inputs), [1.0, 1.0, 1.0, 0.0]);
        c.alpha = CombineAlpha::Add;
        assert_eq!(eval(&c, &inputs), [1.0, 1.0, 1.0, 1.0]);

        // DOT3_RGBA: alpha is the dot product, whatever the alpha function
        // and its sources (here one naming a unit that has no lanes).
        let mut c = combine(CombineRgb::Dot3Rgba, CombineAlpha::Subtract);
        c.alpha_source = [CombineSource::TextureUnit(9); 3];
        inputs.previous = [0.75, 0.25, 0.75, 1.0];
        // 4 · (½·¼ + ¼·(−¼) + 0·¼) = 0.25.
        assert_eq!(eval(&c, &inputs), [0.25; 4]);
        c.rgb_scale = 2.0;
        assert_eq!(eval(&c, &inputs), [0.5, 0.5, 0.5, 0.25]);
        c.alpha_scale = 4.0;
        assert_eq!(eval(&c, &inputs), [0.5, 0.5, 0.5, 1.0]);
        c.rgb_scale = 4.0;
        c.alpha_scale = 2.0;
        assert_eq!(eval(&c, &inputs), [1.0, 1.0, 1.0, 0.5]);
        // A negative dot product clamps to 0: 4 · (½·(−¼) + ...) < 0.
        inputs.previous = [0.25, 0.5, 0.5, 1.0];
        assert_eq!(eval(&c, &inputs), [0.0; 4]);
    }

    // GL 1.5 tables 3.25 and 3.26: each operand on each argument.
    #[test]
    fn every_operand_per_tables_3_25_and_3_26() {
        use AlphaOperand as AO;
        use RgbOperand as RO;
        let rgb = [
            (RO::SrcColor, [0.5, 0.25, 1.0]),
            (RO::OneMinusSrcColor, [0.5, 0.75, 0.0]),
            (RO::SrcAlpha, [0.75; 3]),
            (RO::OneMinusSrcAlpha, [0.25; 3]),
        ];
        let alpha = [(AO::SrcAlpha, 0.75), (AO::OneMinusSrcAlpha, 0.25)];
        // Each argument position in turn holds the texel T with the
        // operand under test; the other arguments are fixed.
        for (operand, want) in rgb {
            for (a_operand, a_want) in alpha {
                // Arg0 of REPLACE.
                let mut c = combine(CombineRgb::Replace, CombineAlpha::Replace);
                c.rgb_operand[0] = operand;
                c.alpha_operand[0] = a_operand;
                let got = eval(&c, &uniform());
                assert_eq!(got, [want[0], want[1], want[2], a_want], "{operand:?} Arg0");

                // Arg1 of ADD, Arg0 the constant's alpha (1/8).
                let mut c = combine(CombineRgb::Add, CombineAlpha::Add);
                c.rgb_source = [
                    CombineSource::Constant,
                    CombineSource::Texture,
                    CombineSource::Previous,
                ];
                c.rgb_operand = [RO::SrcAlpha, operand, RO::SrcColor];
                c.alpha_source = c.rgb_source;
                c.alpha_operand = [AO::SrcAlpha, a_operand, AO::SrcAlpha];
                let got = eval(&c, &uniform());
                let add = |x: f32| (x + 0.125).min(1.0);
                assert_eq!(
                    got,
                    [add(want[0]), add(want[1]), add(want[2]), add(a_want)],
                    "{operand:?} Arg1"
                );

                // Arg2 of INTERPOLATE, Arg0 unit 2's alpha (1/8), Arg1 one
                // minus the constant's alpha (7/8).
                let mut c = combine(CombineRgb::Interpolate, CombineAlpha::Interpolate);
                c.rgb_source = [
                    CombineSource::TextureUnit(2),
                    CombineSource::Constant,
                    CombineSource::Texture,
                ];
                c.rgb_operand = [RO::SrcAlpha, RO::OneMinusSrcAlpha, operand];
                c.alpha_source = c.rgb_source;
                c.alpha_operand = [AO::SrcAlpha, AO::OneMinusSrcAlpha, a_operand];
                let lerp = |w: f32| 0.125 * w + 0.875 * (1.0 - w);
                let got = eval(&c, &uniform());
                assert_eq!(
                    got,
                    [lerp(want[0]), lerp(want[1]), lerp(want[2]), lerp(a_want)],
                    "{operand:?} Arg2"
                );
            }
        }
    }

    // GL 1.5 §3.8.13: the results are multiplied by GL_RGB_SCALE and
    // GL_ALPHA_SCALE (1, 2 or 4), then clamped to [0, 1].
    #[test]
    fn every_scale_then_the_clamp() {
        // MODULATE: T · P = (0.375, 0.125, 0.25), alpha 0.375.
        let modulate = [0.375, 0.125, 0.25, 0.375];
        for rgb_scale in [1.0, 2.0, 4.0] {
            for alpha_scale in [1.0, 2.0, 4.0] {
                let mut c = combine(CombineRgb::Modulate, CombineAlpha::Modulate);
                c.rgb_scale = rgb_scale;
                c.alpha_scale = alpha_scale;
                let scaled = |x: f32, s: f32| (x * s).min(1.0);
                let want = [
                    scaled(modulate[0], rgb_scale),
                    scaled(modulate[1], rgb_scale),
                    scaled(modulate[2], rgb_scale),
                    scaled(modulate[3], alpha_scale),
                ];
                assert_eq!(eval(&c, &uniform()), want, "{rgb_scale} {alpha_scale}");
            }
        }
        // Hand-computed: × 4 gives 1.5 → 1, 0.5, 1.0; alpha × 2 gives 0.75.
        let mut c = combine(CombineRgb::Modulate, CombineAlpha::Modulate);
        c.rgb_scale = 4.0;
        c.alpha_scale = 2.0;
        assert_eq!(eval(&c, &uniform()), [1.0, 0.5, 1.0, 0.75]);
        // The scale comes before the clamp: SUBTRACT's −0.25 stays below 0
        // at any scale, ADD_SIGNED's 0.25 · 4 reaches 1.
        let mut c = combine(CombineRgb::AddSigned, CombineAlpha::Subtract);
        c.rgb_scale = 4.0;
        c.alpha_scale = 4.0;
        // (0.75, 0.25, 0.75) · 4; alpha (0.75 − 0.5) · 4.
        assert_eq!(eval(&c, &uniform()), [1.0, 1.0, 1.0, 1.0]);
        let mut c = combine(CombineRgb::Subtract, CombineAlpha::Subtract);
        c.rgb_scale = 2.0;
        // (−0.25, −0.25, 0.75) · 2; alpha 0.25 (scale 1).
        assert_eq!(eval(&c, &uniform()), [0.0, 0.0, 1.0, 0.25]);
    }

    // GL 1.5 tables 3.25 and 3.26 (with ARB_texture_env_crossbar's
    // TEXTUREn): each source as Arg0 of REPLACE.
    #[test]
    fn every_source_per_tables_3_25_and_3_26() {
        let inputs = uniform();
        let mut cases = vec![
            (CombineSource::Texture, T),
            (CombineSource::Constant, CC),
            (CombineSource::PrimaryColor, F),
            (CombineSource::Previous, P),
        ];
        for n in 0..MAX_TEXTURE_UNITS {
            cases.push((CombineSource::TextureUnit(n as u8), inputs.texels[n]));
        }
        for (source, want) in cases {
            let mut c = combine(CombineRgb::Replace, CombineAlpha::Replace);
            c.rgb_source[0] = source;
            c.alpha_source[0] = source;
            assert_eq!(eval(&c, &inputs), want, "{source:?}");
            // RGB and alpha take their sources apart.
            c.alpha_source[0] = CombineSource::Constant;
            assert_eq!(eval(&c, &inputs), [want[0], want[1], want[2], CC[3]]);
        }
    }

    // Where the primary colour is still the block's colour, GL_PRIMARY_COLOR
    // reads it; TEXTURE is the program's own unit's texels.
    #[test]
    fn primary_colour_without_a_copy_and_texture_of_another_unit() {
        let mut c = combine(CombineRgb::Replace, CombineAlpha::Replace);
        c.rgb_source[0] = CombineSource::PrimaryColor;
        c.alpha_source[0] = CombineSource::Texture;
        let mut lanes: AllLanes = [[0.0; BLOCK_PIXELS]; PRIMARY + 4];
        lanes[4 * 3 + 3] = [0.625; BLOCK_PIXELS];
        let program =
            CombineProgram::new(&c, CC, 3, &every_unit_kept(None), Isa::Baseline).unwrap();
        let mut color: BlockColors = P.map(|c| [c; BLOCK_PIXELS]);
        program.apply(&mut color, &lanes, 0xF);
        assert_eq!(
            [color[0][7], color[1][7], color[2][7], color[3][7]],
            [0.75, 0.5, 0.25, 0.625]
        );
    }

    // ARB_texture_env_crossbar: a program reading a unit without texels
    // does not resolve (the unit's blending is then off); what the
    // functions do not read does not count.
    #[test]
    fn a_source_without_lanes_leaves_no_program() {
        let lanes = SourceLanes {
            texels: std::array::from_fn(|n| (n != 2).then_some(4 * n)),
            primary: None,
        };
        let new = |c: &Combine| CombineProgram::new(c, CC, 0, &lanes, Isa::Baseline);
        let mut c = combine(CombineRgb::Modulate, CombineAlpha::Modulate);
        c.rgb_source[1] = CombineSource::TextureUnit(2);
        assert!(new(&c).is_none());
        c.rgb_source[1] = CombineSource::TextureUnit(8);
        assert!(new(&c).is_none());
        c.rgb_source[1] = CombineSource::TextureUnit(255);
        assert!(new(&c).is_none());
        // REPLACE reads Arg0 only.
        c.rgb = CombineRgb::Replace;
        assert!(new(&c).is_some());
        c.alpha_source[2] = CombineSource::TextureUnit(2);
        assert!(new(&c).is_some());
        c.alpha = CombineAlpha::Interpolate;
        assert!(new(&c).is_none());
        // DOT3_RGBA reads no alpha argument.
        c.rgb = CombineRgb::Dot3Rgba;
        c.rgb_source[1] = CombineSource::Previous;
        assert!(new(&c).is_some());
    }

    // GL 1.5 table 3.24: the arguments each function reads.
    #[test]
    fn sources_read_follow_the_functions() {
        let mut c = Combine {
            rgb_source: [
                CombineSource::TextureUnit(0),
                CombineSource::TextureUnit(1),
                CombineSource::TextureUnit(2),
            ],
            alpha_source: [
                CombineSource::TextureUnit(3),
                CombineSource::TextureUnit(4),
                CombineSource::TextureUnit(5),
            ],
            ..Combine::default()
        };
        let read = |c: &Combine| -> Vec<u8> {
            c.sources_read()
                .map(|s| match s {
                    CombineSource::TextureUnit(n) => n,
                    _ => unreachable!(),
                })
                .collect()
        };
        assert_eq!(read(&c), [0, 1, 3, 4]);
        c.rgb = CombineRgb::Replace;
        c.alpha = CombineAlpha::Interpolate;
        assert_eq!(read(&c), [0, 3, 4, 5]);
        c.rgb = CombineRgb::Interpolate;
        c.alpha = CombineAlpha::Replace;
        assert_eq!(read(&c), [0, 1, 2, 3]);
        c.rgb = CombineRgb::Dot3Rgb;
        assert_eq!(read(&c), [0, 1, 3]);
        c.rgb = CombineRgb::Dot3Rgba;
        assert_eq!(read(&c), [0, 1]);
    }

    /// SplitMix64.
    struct Rng(u64);

    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        }

        fn below(&mut self, n: usize) -> usize {
            (self.next() % n as u64) as usize
        }

        /// Mostly colours in [0, 1], some outside, some special.
        fn value(&mut self) -> f32 {
            match self.below(16) {
                0 => f32::NAN,
                1 => f32::INFINITY,
                2 => f32::NEG_INFINITY,
                3 => 1e30,
                4 => -0.0,
                5 => 1.0,
                6 => -0.75,
                7 => 1.5,
                _ => (self.next() >> 40) as f32 / (1u64 << 24) as f32,
            }
        }

        fn source(&mut self) -> CombineSource {
            match self.below(5) {
                0 => CombineSource::Texture,
                1 => CombineSource::TextureUnit(self.below(MAX_TEXTURE_UNITS) as u8),
                2 => CombineSource::Constant,
                3 => CombineSource::PrimaryColor,
                _ => CombineSource::Previous,
            }
        }

        fn combine(&mut self) -> Combine {
            use AlphaOperand as AO;
            use CombineAlpha as A;
            use CombineRgb as R;
            use RgbOperand as RO;
            let rgb = [
                R::Replace,
                R::Modulate,
                R::Add,
                R::AddSigned,
                R::Interpolate,
                R::Subtract,
                R::Dot3Rgb,
                R::Dot3Rgba,
            ];
            let alpha = [
                A::Replace,
                A::Modulate,
                A::Add,
                A::AddSigned,
                A::Interpolate,
                A::Subtract,
            ];
            let rgb_op = [
                RO::SrcColor,
                RO::OneMinusSrcColor,
                RO::SrcAlpha,
                RO::OneMinusSrcAlpha,
            ];
            let alpha_op = [AO::SrcAlpha, AO::OneMinusSrcAlpha];
            let scales = [1.0, 2.0, 4.0];
            Combine {
                rgb: rgb[self.below(rgb.len())],
                alpha: alpha[self.below(alpha.len())],
                rgb_source: [self.source(), self.source(), self.source()],
                rgb_operand: [0; 3].map(|_| rgb_op[self.below(4)]),
                alpha_source: [self.source(), self.source(), self.source()],
                alpha_operand: [0; 3].map(|_| alpha_op[self.below(2)]),
                rgb_scale: scales[self.below(3)],
                alpha_scale: scales[self.below(3)],
            }
        }
    }

    /// The combine of one pixel, written straight from GL 1.5 tables
    /// 3.24–3.26 (the reference the lanes are held to, bit for bit).
    fn reference(
        c: &Combine,
        cc: [f32; 4],
        unit: usize,
        texels: &[[f32; 4]; MAX_TEXTURE_UNITS],
        primary: [f32; 4],
        previous: [f32; 4],
    ) -> [f32; 4] {
        let source = |s: CombineSource| match s {
            CombineSource::Texture => texels[unit],
            CombineSource::TextureUnit(n) => texels[n as usize],
            CombineSource::Constant => cc,
            CombineSource::PrimaryColor => primary,
            CombineSource::Previous => previous,
        };
        let rgb_arg = |n: usize| -> [f32; 3] {
            let v = source(c.rgb_source[n]);
            match c.rgb_operand[n] {
                RgbOperand::SrcColor => [v[0], v[1], v[2]],
                RgbOperand::OneMinusSrcColor => [1.0 - v[0], 1.0 - v[1], 1.0 - v[2]],
                RgbOperand::SrcAlpha => [v[3]; 3],
                RgbOperand::OneMinusSrcAlpha => [1.0 - v[3]; 3],
            }
        };
        let alpha_arg = |n: usize| -> f32 {
            let v = source(c.alpha_source[n])[3];
            match c.alpha_operand[n] {
                AlphaOperand::SrcAlpha => v,
                AlphaOperand::OneMinusSrcAlpha => 1.0 - v,
            }
        };
        let f = |f: Function, a0: f32, a1: f32, a2: f32| match f {
            Function::Replace => a0,
            Function::Modulate => a0 * a1,
            Function::Add => a0 + a1,
            Function::AddSigned => a0 + a1 - 0.5,
            Function::Interpolate => a0 * a2 + a1 * (1.0 - a2),
            Function::Subtract => a0 - a1,
        };
        // NaN to 0, which `clamp` would keep.
        #[allow(clippy::manual_clamp)]
        let clamp = |x: f32, scale: f32| (x * scale).max(0.0).min(1.0) + 0.0;
        let (a0, a1, a2) = (rgb_arg(0), rgb_arg(1), rgb_arg(2));
        let dot = || {
            let d = |k: usize| (a0[k] - 0.5) * (a1[k] - 0.5);
            4.0 * (d(0) + d(1) + d(2))
        };
        let alpha = || {
            let f = f(c.alpha.into(), alpha_arg(0), alpha_arg(1), alpha_arg(2));
            clamp(f, c.alpha_scale)
        };
        let per = |func: Function| {
            let rgb: [f32; 3] =
                std::array::from_fn(|k| clamp(f(func, a0[k], a1[k], a2[k]), c.rgb_scale));
            [rgb[0], rgb[1], rgb[2], alpha()]
        };
        match c.rgb {
            CombineRgb::Replace => per(Function::Replace),
            CombineRgb::Modulate => per(Function::Modulate),
            CombineRgb::Add => per(Function::Add),
            CombineRgb::AddSigned => per(Function::AddSigned),
            CombineRgb::Interpolate => per(Function::Interpolate),
            CombineRgb::Subtract => per(Function::Subtract),
            CombineRgb::Dot3Rgb => {
                let d = clamp(dot(), c.rgb_scale);
                [d, d, d, alpha()]
            }
            CombineRgb::Dot3Rgba => {
                let d = dot();
                let rgb = clamp(d, c.rgb_scale);
                [rgb, rgb, rgb, clamp(d, c.alpha_scale)]
            }
        }
    }

    /// The lanes equal the per-pixel reference bit for bit on every
    /// instruction set, for random programs on random, out-of-range and
    /// special inputs (NaN, ±∞, 1e30), never give NaN, stay in [0, 1], and
    /// leave the groups not asked for untouched.
    #[test]
    fn lanes_equal_the_reference_on_every_instruction_set() {
        let mut rng = Rng(0x5EED);
        for round in 0..3000 {
            let c = rng.combine();
            let unit = rng.below(MAX_TEXTURE_UNITS);
            let cc = [0; 4].map(|_| rng.value());
            let mut lanes: AllLanes = [[0.0; BLOCK_PIXELS]; PRIMARY + 4];
            for l in lanes.iter_mut() {
                for v in l.iter_mut() {
                    *v = rng.value();
                }
            }
            let mut previous: BlockColors = [[0.0; BLOCK_PIXELS]; 4];
            for l in previous.iter_mut() {
                for v in l.iter_mut() {
                    *v = rng.value();
                }
            }
            let copy = rng.below(2) == 0;
            let kept = every_unit_kept(copy.then_some(PRIMARY));
            let groups = (1 + rng.below(15)) as u8;
            let mut results = Vec::new();
            for isa in [Isa::Baseline, Isa::Avx2, Isa::Avx512] {
                let program = CombineProgram::new(&c, cc, unit, &kept, isa).unwrap();
                let mut color = previous;
                program.apply(&mut color, &lanes, groups);
                results.push(color);
            }
            for p in 0..BLOCK_PIXELS {
                let at = |b: &BlockColors| std::array::from_fn::<f32, 4, _>(|k| b[k][p]);
                let texels = std::array::from_fn(|n| std::array::from_fn(|k| lanes[4 * n + k][p]));
                let primary = if copy {
                    std::array::from_fn(|k| lanes[PRIMARY + k][p])
                } else {
                    at(&previous)
                };
                let want = if groups & (1 << (p / GROUP)) != 0 {
                    reference(&c, cc, unit, &texels, primary, at(&previous))
                } else {
                    at(&previous)
                };
                for (r, isa) in results.iter().zip(["baseline", "avx2", "avx512"]) {
                    let got = at(r);
                    assert_eq!(
                        got.map(f32::to_bits),
                        want.map(f32::to_bits),
                        "round {round} {isa} pixel {p}: {c:?}"
                    );
                    if groups & (1 << (p / GROUP)) != 0 {
                        assert!(got.iter().all(|v| (0.0..=1.0).contains(v)), "{got:?}");
                    }
                }
            }
        }
    }
}
