//! GL_COMBINE's whole state for a scene file's texture unit (GL 1.5
//! §3.8.13, tables 3.24–3.26): the RGB and alpha functions, the three
//! sources and operands of each, the two scales; the constant colour is
//! the unit's `env_color` (GL_TEXTURE_ENV_COLOR). Every unit is given the
//! full state each time it is set up, GL's initial values where the file
//! says nothing, so no object inherits another's combiner.

use parvo::pipeline::{AlphaOperand, CombineAlpha, CombineRgb, CombineSource, RgbOperand};
use parvo_gl::{Context, GlResult, TexEnvParam};
use serde::de::{self, Deserializer};
use serde::Deserialize;

/// GL_COMBINE_RGB functions.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum RgbFunction {
    /// GL_REPLACE: Arg0.
    Replace,
    /// GL_MODULATE: Arg0 × Arg1.
    Modulate,
    /// GL_ADD: Arg0 + Arg1.
    Add,
    /// GL_ADD_SIGNED: Arg0 + Arg1 − ½.
    AddSigned,
    /// GL_INTERPOLATE: Arg0 × Arg2 + Arg1 × (1 − Arg2).
    Interpolate,
    /// GL_SUBTRACT: Arg0 − Arg1.
    Subtract,
    /// GL_DOT3_RGB.
    Dot3Rgb,
    /// GL_DOT3_RGBA (the dot product in alpha too).
    Dot3Rgba,
}

/// GL_COMBINE_ALPHA functions (the RGB ones but the dot products).
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum AlphaFunction {
    /// GL_REPLACE.
    Replace,
    /// GL_MODULATE.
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

/// A source argument: `texture`, `texture0` .. `texture7`, `constant`,
/// `primary_color` or `previous`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Source(pub CombineSource);

impl<'de> Deserialize<'de> for Source {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Source, D::Error> {
        let name = String::deserialize(d)?;
        let units = parvo::MAX_TEXTURE_UNITS;
        let source = match name.as_str() {
            "texture" => CombineSource::Texture,
            "constant" => CombineSource::Constant,
            "primary_color" => CombineSource::PrimaryColor,
            "previous" => CombineSource::Previous,
            other => match other.strip_prefix("texture").map(str::parse::<usize>) {
                Some(Ok(n)) if n < units && other[7..] == n.to_string() => {
                    CombineSource::TextureUnit(n as u8)
                }
                _ => {
                    return Err(de::Error::custom(format!(
                        "unknown source `{name}`, expected `texture`, `texture0` .. `texture{}`, \
                         `constant`, `primary_color` or `previous`",
                        units - 1
                    )))
                }
            },
        };
        Ok(Source(source))
    }
}

/// GL_OPERANDn_RGB values.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum RgbOperandName {
    /// GL_SRC_COLOR.
    SrcColor,
    /// GL_ONE_MINUS_SRC_COLOR.
    OneMinusSrcColor,
    /// GL_SRC_ALPHA.
    SrcAlpha,
    /// GL_ONE_MINUS_SRC_ALPHA.
    OneMinusSrcAlpha,
}

/// GL_OPERANDn_ALPHA values.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum AlphaOperandName {
    /// GL_SRC_ALPHA.
    SrcAlpha,
    /// GL_ONE_MINUS_SRC_ALPHA.
    OneMinusSrcAlpha,
}

/// GL_RGB_SCALE or GL_ALPHA_SCALE: 1, 2 or 4.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scale(pub f32);

impl<'de> Deserialize<'de> for Scale {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Scale, D::Error> {
        let v = f64::deserialize(d)?;
        if ![1.0, 2.0, 4.0].contains(&v) {
            return Err(de::Error::custom(format!(
                "expected a scale of 1, 2 or 4, found {v}"
            )));
        }
        Ok(Scale(v as f32))
    }
}

/// Up to three arguments (Arg0, Arg1, Arg2); those not given keep GL's
/// initial values.
#[derive(Debug, Clone, PartialEq)]
pub struct Args<T>(pub Vec<T>);

impl<'de, T: Deserialize<'de>> Deserialize<'de> for Args<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Args<T>, D::Error> {
        let v = Vec::<T>::deserialize(d)?;
        if v.is_empty() || v.len() > 3 {
            return Err(de::Error::custom(format!(
                "expected 1 to 3 arguments (Arg0, Arg1, Arg2), found {}",
                v.len()
            )));
        }
        Ok(Args(v))
    }
}

/// A unit's combiner keys as the file gives them.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CombineKeys<'a> {
    /// `combine_rgb`.
    pub rgb: Option<RgbFunction>,
    /// `combine_alpha`.
    pub alpha: Option<AlphaFunction>,
    /// `source_rgb`.
    pub source_rgb: Option<&'a Args<Source>>,
    /// `operand_rgb`.
    pub operand_rgb: Option<&'a Args<RgbOperandName>>,
    /// `source_alpha`.
    pub source_alpha: Option<&'a Args<Source>>,
    /// `operand_alpha`.
    pub operand_alpha: Option<&'a Args<AlphaOperandName>>,
    /// `rgb_scale`.
    pub rgb_scale: Option<Scale>,
    /// `alpha_scale`.
    pub alpha_scale: Option<Scale>,
}

impl CombineKeys<'_> {
    /// The name of the first combiner key given, if any (they mean
    /// something only with `env = "combine"`).
    pub fn first_given(&self) -> Option<&'static str> {
        [
            (self.rgb.is_some(), "combine_rgb"),
            (self.alpha.is_some(), "combine_alpha"),
            (self.source_rgb.is_some(), "source_rgb"),
            (self.operand_rgb.is_some(), "operand_rgb"),
            (self.source_alpha.is_some(), "source_alpha"),
            (self.operand_alpha.is_some(), "operand_alpha"),
            (self.rgb_scale.is_some(), "rgb_scale"),
            (self.alpha_scale.is_some(), "alpha_scale"),
        ]
        .into_iter()
        .find_map(|(given, name)| given.then_some(name))
    }

    /// Sets the active unit's whole combiner state: the keys given, GL's
    /// initial values (table 6.19) for the rest.
    pub fn apply(&self, gl: &mut Context) -> GlResult {
        let rgb = match self.rgb.unwrap_or(RgbFunction::Modulate) {
            RgbFunction::Replace => CombineRgb::Replace,
            RgbFunction::Modulate => CombineRgb::Modulate,
            RgbFunction::Add => CombineRgb::Add,
            RgbFunction::AddSigned => CombineRgb::AddSigned,
            RgbFunction::Interpolate => CombineRgb::Interpolate,
            RgbFunction::Subtract => CombineRgb::Subtract,
            RgbFunction::Dot3Rgb => CombineRgb::Dot3Rgb,
            RgbFunction::Dot3Rgba => CombineRgb::Dot3Rgba,
        };
        gl.tex_env(TexEnvParam::CombineRgb(rgb))?;
        let alpha = match self.alpha.unwrap_or(AlphaFunction::Modulate) {
            AlphaFunction::Replace => CombineAlpha::Replace,
            AlphaFunction::Modulate => CombineAlpha::Modulate,
            AlphaFunction::Add => CombineAlpha::Add,
            AlphaFunction::AddSigned => CombineAlpha::AddSigned,
            AlphaFunction::Interpolate => CombineAlpha::Interpolate,
            AlphaFunction::Subtract => CombineAlpha::Subtract,
        };
        gl.tex_env(TexEnvParam::CombineAlpha(alpha))?;
        let initial_sources = [
            CombineSource::Texture,
            CombineSource::Previous,
            CombineSource::Constant,
        ];
        for (n, &initial) in initial_sources.iter().enumerate() {
            let pick = |a: Option<&Args<Source>>| a.and_then(|a| a.0.get(n)).map(|s| s.0);
            let rgb_source = pick(self.source_rgb).unwrap_or(initial);
            gl.tex_env(TexEnvParam::RgbSource(n, rgb_source))?;
            let alpha_source = pick(self.source_alpha).unwrap_or(initial);
            gl.tex_env(TexEnvParam::AlphaSource(n, alpha_source))?;
            let rgb_operand = match self.operand_rgb.and_then(|a| a.0.get(n)) {
                Some(RgbOperandName::SrcColor) => RgbOperand::SrcColor,
                Some(RgbOperandName::OneMinusSrcColor) => RgbOperand::OneMinusSrcColor,
                Some(RgbOperandName::SrcAlpha) => RgbOperand::SrcAlpha,
                Some(RgbOperandName::OneMinusSrcAlpha) => RgbOperand::OneMinusSrcAlpha,
                // Colours for Arg0 and Arg1, alpha for Arg2.
                None if n < 2 => RgbOperand::SrcColor,
                None => RgbOperand::SrcAlpha,
            };
            gl.tex_env(TexEnvParam::RgbOperand(n, rgb_operand))?;
            let alpha_operand = match self.operand_alpha.and_then(|a| a.0.get(n)) {
                Some(AlphaOperandName::OneMinusSrcAlpha) => AlphaOperand::OneMinusSrcAlpha,
                Some(AlphaOperandName::SrcAlpha) | None => AlphaOperand::SrcAlpha,
            };
            gl.tex_env(TexEnvParam::AlphaOperand(n, alpha_operand))?;
        }
        gl.tex_env(TexEnvParam::RgbScale(self.rgb_scale.map_or(1.0, |s| s.0)))?;
        gl.tex_env(TexEnvParam::AlphaScale(
            self.alpha_scale.map_or(1.0, |s| s.0),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Deserialize)]
    struct One {
        s: Source,
    }

    fn source(name: &str) -> Result<CombineSource, String> {
        toml::from_str::<One>(&format!("s = \"{name}\""))
            .map(|o| o.s.0)
            .map_err(|e| e.message().to_string())
    }

    #[test]
    fn source_names_cover_every_unit_and_no_more() {
        assert_eq!(source("texture"), Ok(CombineSource::Texture));
        assert_eq!(source("texture0"), Ok(CombineSource::TextureUnit(0)));
        let last = parvo::MAX_TEXTURE_UNITS - 1;
        assert_eq!(
            source(&format!("texture{last}")),
            Ok(CombineSource::TextureUnit(last as u8))
        );
        for bad in ["texture8", "texture+1", "texture-1", "textures", "tex"] {
            let e = source(bad).unwrap_err();
            assert!(e.contains("unknown source"), "{bad}: {e}");
        }
    }
}
