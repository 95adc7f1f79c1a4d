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
//!   to [0,1]." ARB_texture_env_dot3 (issue 2) drops the EXT version's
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
/// (`f32::max` takes the number), so no NaN leaves a combine.
#[inline(always)]
// Not `clamp`, which keeps NaN.
#[allow(clippy::manual_clamp)]
fn scale_clamp(x: &mut Lanes, scale: f32) {
    for v in x.iter_mut() {
        *v = (*v * scale).max(0.0).min(1.0);
    }
}
