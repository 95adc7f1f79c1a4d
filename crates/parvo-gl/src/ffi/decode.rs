//! GL enum values ↔ the typed Rust enums of the engine and of
//! [`crate::Context`]. An unknown value decodes to `None`, which the entry
//! point reports as GL_INVALID_ENUM.

use crate::gl::*;
use crate::{TexGenCoord, TexGenFunction};
use parvo::pipeline::{
    AlphaOperand, BlendFactor, BumpMap, ColorControl, ColorMaterialMode, CombineAlpha, CombineRgb,
    CombineSource, CompareFunc, CullFace, Face, FrontFace, Primitive, RgbOperand, ShadeModel,
    TexEnvMode,
};
use parvo::texture::{BaseFormat, MagFilter, MinFilter, PackedType, PixelFormat, PixelType, Wrap};

/// A Rust enum with a GL enum value for each variant.
pub(crate) trait GlEnum: Sized + Copy {
    /// The variant for GL value `v`, or `None` if `v` names none.
    fn from_gl(v: GLenum) -> Option<Self>;
    /// The GL value of this variant (what glGet returns).
    fn to_gl(self) -> GLenum;
}

/// Implements [`GlEnum`] from a one-to-one table.
macro_rules! gl_enum {
    ($ty:ty { $($gl:ident => $v:path),* $(,)? }) => {
        impl GlEnum for $ty {
            fn from_gl(v: GLenum) -> Option<Self> {
                match v {
                    $($gl => Some($v),)*
                    _ => None,
                }
            }
            fn to_gl(self) -> GLenum {
                match self {
                    $($v => $gl,)*
                }
            }
        }
    };
}

gl_enum!(Primitive {
    GL_TRIANGLES => Primitive::Triangles,
    GL_TRIANGLE_STRIP => Primitive::TriangleStrip,
    GL_TRIANGLE_FAN => Primitive::TriangleFan,
    GL_QUADS => Primitive::Quads,
    GL_QUAD_STRIP => Primitive::QuadStrip,
    GL_POLYGON => Primitive::Polygon,
    GL_POINTS => Primitive::Points,
    GL_LINES => Primitive::Lines,
    GL_LINE_STRIP => Primitive::LineStrip,
    GL_LINE_LOOP => Primitive::LineLoop,
});

gl_enum!(parvo::pipeline::PolygonMode {
    GL_POINT => parvo::pipeline::PolygonMode::Point,
    GL_LINE => parvo::pipeline::PolygonMode::Line,
    GL_FILL => parvo::pipeline::PolygonMode::Fill,
});

gl_enum!(MinFilter {
    GL_NEAREST => MinFilter::Nearest,
    GL_LINEAR => MinFilter::Linear,
    GL_NEAREST_MIPMAP_NEAREST => MinFilter::NearestMipmapNearest,
    GL_LINEAR_MIPMAP_NEAREST => MinFilter::LinearMipmapNearest,
    GL_NEAREST_MIPMAP_LINEAR => MinFilter::NearestMipmapLinear,
    GL_LINEAR_MIPMAP_LINEAR => MinFilter::LinearMipmapLinear,
});

gl_enum!(MagFilter {
    GL_NEAREST => MagFilter::Nearest,
    GL_LINEAR => MagFilter::Linear,
});

gl_enum!(Wrap {
    GL_REPEAT => Wrap::Repeat,
    GL_CLAMP => Wrap::Clamp,
    GL_CLAMP_TO_EDGE => Wrap::ClampToEdge,
    GL_CLAMP_TO_BORDER => Wrap::ClampToBorder,
    GL_MIRRORED_REPEAT => Wrap::MirroredRepeat,
});

gl_enum!(TexEnvMode {
    GL_REPLACE => TexEnvMode::Replace,
    GL_MODULATE => TexEnvMode::Modulate,
    GL_DECAL => TexEnvMode::Decal,
    GL_BLEND => TexEnvMode::Blend,
    GL_ADD => TexEnvMode::Add,
    GL_COMBINE => TexEnvMode::Combine,
    GL_BUMP_PARVO => TexEnvMode::Bump,
});

gl_enum!(BumpMap {
    GL_HEIGHT_MAP_PARVO => BumpMap::Height,
    GL_TANGENT_NORMAL_MAP_PARVO => BumpMap::TangentNormal,
});

gl_enum!(CombineRgb {
    GL_REPLACE => CombineRgb::Replace,
    GL_MODULATE => CombineRgb::Modulate,
    GL_ADD => CombineRgb::Add,
    GL_ADD_SIGNED => CombineRgb::AddSigned,
    GL_INTERPOLATE => CombineRgb::Interpolate,
    GL_SUBTRACT => CombineRgb::Subtract,
    GL_DOT3_RGB => CombineRgb::Dot3Rgb,
    GL_DOT3_RGBA => CombineRgb::Dot3Rgba,
});

// ARB_texture_env_dot3: the dot products are RGB functions only.
gl_enum!(CombineAlpha {
    GL_REPLACE => CombineAlpha::Replace,
    GL_MODULATE => CombineAlpha::Modulate,
    GL_ADD => CombineAlpha::Add,
    GL_ADD_SIGNED => CombineAlpha::AddSigned,
    GL_INTERPOLATE => CombineAlpha::Interpolate,
    GL_SUBTRACT => CombineAlpha::Subtract,
});

gl_enum!(RgbOperand {
    GL_SRC_COLOR => RgbOperand::SrcColor,
    GL_ONE_MINUS_SRC_COLOR => RgbOperand::OneMinusSrcColor,
    GL_SRC_ALPHA => RgbOperand::SrcAlpha,
    GL_ONE_MINUS_SRC_ALPHA => RgbOperand::OneMinusSrcAlpha,
});

gl_enum!(AlphaOperand {
    GL_SRC_ALPHA => AlphaOperand::SrcAlpha,
    GL_ONE_MINUS_SRC_ALPHA => AlphaOperand::OneMinusSrcAlpha,
});

/// GL_SOURCEn_RGB / _ALPHA: GL_TEXTURE, GL_TEXTURE0 + i for each unit i
/// (ARB_texture_env_crossbar), GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS.
impl GlEnum for CombineSource {
    fn from_gl(v: GLenum) -> Option<Self> {
        Some(match v {
            GL_TEXTURE => CombineSource::Texture,
            GL_CONSTANT => CombineSource::Constant,
            GL_PRIMARY_COLOR => CombineSource::PrimaryColor,
            GL_PREVIOUS => CombineSource::Previous,
            _ => CombineSource::TextureUnit(super::texture_unit(v)? as u8),
        })
    }
    fn to_gl(self) -> GLenum {
        match self {
            CombineSource::Texture => GL_TEXTURE,
            CombineSource::Constant => GL_CONSTANT,
            CombineSource::PrimaryColor => GL_PRIMARY_COLOR,
            CombineSource::Previous => GL_PREVIOUS,
            CombineSource::TextureUnit(u) => GL_TEXTURE0 + u as GLenum,
        }
    }
}

gl_enum!(TexGenCoord {
    GL_S => TexGenCoord::S,
    GL_T => TexGenCoord::T,
    GL_R => TexGenCoord::R,
    GL_Q => TexGenCoord::Q,
});

gl_enum!(TexGenFunction {
    GL_OBJECT_LINEAR => TexGenFunction::ObjectLinear,
    GL_EYE_LINEAR => TexGenFunction::EyeLinear,
    GL_SPHERE_MAP => TexGenFunction::SphereMap,
    GL_REFLECTION_MAP => TexGenFunction::ReflectionMap,
    GL_NORMAL_MAP => TexGenFunction::NormalMap,
});

gl_enum!(CompareFunc {
    GL_NEVER => CompareFunc::Never,
    GL_LESS => CompareFunc::Less,
    GL_EQUAL => CompareFunc::Equal,
    GL_LEQUAL => CompareFunc::LessEqual,
    GL_GREATER => CompareFunc::Greater,
    GL_NOTEQUAL => CompareFunc::NotEqual,
    GL_GEQUAL => CompareFunc::GreaterEqual,
    GL_ALWAYS => CompareFunc::Always,
});

gl_enum!(BlendFactor {
    GL_ZERO => BlendFactor::Zero,
    GL_ONE => BlendFactor::One,
    GL_SRC_COLOR => BlendFactor::SrcColor,
    GL_ONE_MINUS_SRC_COLOR => BlendFactor::OneMinusSrcColor,
    GL_DST_COLOR => BlendFactor::DstColor,
    GL_ONE_MINUS_DST_COLOR => BlendFactor::OneMinusDstColor,
    GL_SRC_ALPHA => BlendFactor::SrcAlpha,
    GL_ONE_MINUS_SRC_ALPHA => BlendFactor::OneMinusSrcAlpha,
    GL_DST_ALPHA => BlendFactor::DstAlpha,
    GL_ONE_MINUS_DST_ALPHA => BlendFactor::OneMinusDstAlpha,
    GL_SRC_ALPHA_SATURATE => BlendFactor::SrcAlphaSaturate,
    GL_CONSTANT_COLOR => BlendFactor::ConstantColor,
    GL_ONE_MINUS_CONSTANT_COLOR => BlendFactor::OneMinusConstantColor,
    GL_CONSTANT_ALPHA => BlendFactor::ConstantAlpha,
    GL_ONE_MINUS_CONSTANT_ALPHA => BlendFactor::OneMinusConstantAlpha,
});

gl_enum!(parvo::pipeline::StencilOp {
    GL_KEEP => parvo::pipeline::StencilOp::Keep,
    GL_ZERO => parvo::pipeline::StencilOp::Zero,
    GL_REPLACE => parvo::pipeline::StencilOp::Replace,
    GL_INCR => parvo::pipeline::StencilOp::Incr,
    GL_DECR => parvo::pipeline::StencilOp::Decr,
    GL_INVERT => parvo::pipeline::StencilOp::Invert,
    GL_INCR_WRAP => parvo::pipeline::StencilOp::IncrWrap,
    GL_DECR_WRAP => parvo::pipeline::StencilOp::DecrWrap,
});

gl_enum!(parvo::pipeline::BlendEquation {
    GL_FUNC_ADD => parvo::pipeline::BlendEquation::Add,
    GL_FUNC_SUBTRACT => parvo::pipeline::BlendEquation::Subtract,
    GL_FUNC_REVERSE_SUBTRACT => parvo::pipeline::BlendEquation::ReverseSubtract,
    GL_MIN => parvo::pipeline::BlendEquation::Min,
    GL_MAX => parvo::pipeline::BlendEquation::Max,
});

gl_enum!(parvo::pipeline::LogicOp {
    GL_CLEAR => parvo::pipeline::LogicOp::Clear,
    GL_AND => parvo::pipeline::LogicOp::And,
    GL_AND_REVERSE => parvo::pipeline::LogicOp::AndReverse,
    GL_COPY => parvo::pipeline::LogicOp::Copy,
    GL_AND_INVERTED => parvo::pipeline::LogicOp::AndInverted,
    GL_NOOP => parvo::pipeline::LogicOp::Noop,
    GL_XOR => parvo::pipeline::LogicOp::Xor,
    GL_OR => parvo::pipeline::LogicOp::Or,
    GL_NOR => parvo::pipeline::LogicOp::Nor,
    GL_EQUIV => parvo::pipeline::LogicOp::Equiv,
    GL_INVERT => parvo::pipeline::LogicOp::Invert,
    GL_OR_REVERSE => parvo::pipeline::LogicOp::OrReverse,
    GL_COPY_INVERTED => parvo::pipeline::LogicOp::CopyInverted,
    GL_OR_INVERTED => parvo::pipeline::LogicOp::OrInverted,
    GL_NAND => parvo::pipeline::LogicOp::Nand,
    GL_SET => parvo::pipeline::LogicOp::Set,
});

gl_enum!(CullFace {
    GL_FRONT => CullFace::Front,
    GL_BACK => CullFace::Back,
    GL_FRONT_AND_BACK => CullFace::FrontAndBack,
});

gl_enum!(FrontFace {
    GL_CCW => FrontFace::Ccw,
    GL_CW => FrontFace::Cw,
});

gl_enum!(Face {
    GL_FRONT => Face::Front,
    GL_BACK => Face::Back,
    GL_FRONT_AND_BACK => Face::FrontAndBack,
});

gl_enum!(ColorMaterialMode {
    GL_EMISSION => ColorMaterialMode::Emission,
    GL_AMBIENT => ColorMaterialMode::Ambient,
    GL_DIFFUSE => ColorMaterialMode::Diffuse,
    GL_SPECULAR => ColorMaterialMode::Specular,
    GL_AMBIENT_AND_DIFFUSE => ColorMaterialMode::AmbientAndDiffuse,
});

gl_enum!(ColorControl {
    GL_SINGLE_COLOR => ColorControl::SingleColor,
    GL_SEPARATE_SPECULAR_COLOR => ColorControl::SeparateSpecularColor,
});

gl_enum!(ShadeModel {
    GL_FLAT => ShadeModel::Flat,
    GL_SMOOTH => ShadeModel::Smooth,
});

gl_enum!(PixelFormat {
    GL_RED => PixelFormat::Red,
    GL_GREEN => PixelFormat::Green,
    GL_BLUE => PixelFormat::Blue,
    GL_ALPHA => PixelFormat::Alpha,
    GL_RGB => PixelFormat::Rgb,
    GL_RGBA => PixelFormat::Rgba,
    GL_BGR => PixelFormat::Bgr,
    GL_BGRA => PixelFormat::Bgra,
    GL_LUMINANCE => PixelFormat::Luminance,
    GL_LUMINANCE_ALPHA => PixelFormat::LuminanceAlpha,
    GL_DEPTH_COMPONENT => PixelFormat::DepthComponent,
});

gl_enum!(PackedType {
    GL_UNSIGNED_BYTE_3_3_2 => PackedType::UnsignedByte332,
    GL_UNSIGNED_BYTE_2_3_3_REV => PackedType::UnsignedByte233Rev,
    GL_UNSIGNED_SHORT_5_6_5 => PackedType::UnsignedShort565,
    GL_UNSIGNED_SHORT_5_6_5_REV => PackedType::UnsignedShort565Rev,
    GL_UNSIGNED_SHORT_4_4_4_4 => PackedType::UnsignedShort4444,
    GL_UNSIGNED_SHORT_4_4_4_4_REV => PackedType::UnsignedShort4444Rev,
    GL_UNSIGNED_SHORT_5_5_5_1 => PackedType::UnsignedShort5551,
    GL_UNSIGNED_SHORT_1_5_5_5_REV => PackedType::UnsignedShort1555Rev,
    GL_UNSIGNED_INT_8_8_8_8 => PackedType::UnsignedInt8888,
    GL_UNSIGNED_INT_8_8_8_8_REV => PackedType::UnsignedInt8888Rev,
    GL_UNSIGNED_INT_10_10_10_2 => PackedType::UnsignedInt1010102,
    GL_UNSIGNED_INT_2_10_10_10_REV => PackedType::UnsignedInt2101010Rev,
});

/// The pixel types of GL 1.5 table 3.5 (GL_BITMAP aside): the scalar
/// types and the packed ones of table 3.8.
impl GlEnum for PixelType {
    fn from_gl(v: GLenum) -> Option<Self> {
        Some(match v {
            GL_UNSIGNED_BYTE => PixelType::UnsignedByte,
            GL_BYTE => PixelType::Byte,
            GL_UNSIGNED_SHORT => PixelType::UnsignedShort,
            GL_SHORT => PixelType::Short,
            GL_UNSIGNED_INT => PixelType::UnsignedInt,
            GL_INT => PixelType::Int,
            GL_FLOAT => PixelType::Float,
            _ => PixelType::Packed(PackedType::from_gl(v)?),
        })
    }
    fn to_gl(self) -> GLenum {
        match self {
            PixelType::UnsignedByte => GL_UNSIGNED_BYTE,
            PixelType::Byte => GL_BYTE,
            PixelType::UnsignedShort => GL_UNSIGNED_SHORT,
            PixelType::Short => GL_SHORT,
            PixelType::UnsignedInt => GL_UNSIGNED_INT,
            PixelType::Int => GL_INT,
            PixelType::Float => GL_FLOAT,
            PixelType::Packed(p) => p.to_gl(),
        }
    }
}

/// The base internal format of a glTexImage2D `internalformat`: the base
/// names, the sized names of GL 1.5 table 3.16, and the GL 1.0 component
/// counts 1 to 4. `None` for anything else (GL_INVALID_VALUE there).
pub(crate) fn base_internal_format(internal: GLint) -> Option<BaseFormat> {
    Some(match internal as GLenum {
        // GL 1.5 §3.8.1: a generic compressed format may be stored
        // uncompressed (parvo compresses nothing).
        GL_ALPHA | GL_ALPHA4 | GL_ALPHA8 | GL_ALPHA12 | GL_ALPHA16 | GL_COMPRESSED_ALPHA => {
            BaseFormat::Alpha
        }
        1
        | GL_LUMINANCE
        | GL_LUMINANCE4
        | GL_LUMINANCE8
        | GL_LUMINANCE12
        | GL_LUMINANCE16
        | GL_COMPRESSED_LUMINANCE => BaseFormat::Luminance,
        2
        | GL_LUMINANCE_ALPHA
        | GL_LUMINANCE4_ALPHA4
        | GL_LUMINANCE6_ALPHA2
        | GL_LUMINANCE8_ALPHA8
        | GL_LUMINANCE12_ALPHA4
        | GL_LUMINANCE12_ALPHA12
        | GL_LUMINANCE16_ALPHA16
        | GL_COMPRESSED_LUMINANCE_ALPHA => BaseFormat::LuminanceAlpha,
        GL_INTENSITY
        | GL_INTENSITY4
        | GL_INTENSITY8
        | GL_INTENSITY12
        | GL_INTENSITY16
        | GL_COMPRESSED_INTENSITY => BaseFormat::Intensity,
        3 | GL_RGB | GL_R3_G3_B2 | GL_RGB4 | GL_RGB5 | GL_RGB8 | GL_RGB10 | GL_RGB12 | GL_RGB16
        | GL_COMPRESSED_RGB => BaseFormat::Rgb,
        4 | GL_RGBA | GL_RGBA2 | GL_RGBA4 | GL_RGB5_A1 | GL_RGBA8 | GL_RGB10_A2 | GL_RGBA12
        | GL_RGBA16 | GL_COMPRESSED_RGBA => BaseFormat::Rgba,
        GL_DEPTH_COMPONENT | GL_DEPTH_COMPONENT16 | GL_DEPTH_COMPONENT24 | GL_DEPTH_COMPONENT32 => {
            BaseFormat::DepthComponent
        }
        _ => return None,
    })
}

/// The GL value reported for a base format (GL_TEXTURE_INTERNAL_FORMAT).
pub(crate) fn base_format_to_gl(f: BaseFormat) -> GLenum {
    match f {
        BaseFormat::Alpha => GL_ALPHA,
        BaseFormat::Luminance => GL_LUMINANCE,
        BaseFormat::LuminanceAlpha => GL_LUMINANCE_ALPHA,
        BaseFormat::Intensity => GL_INTENSITY,
        BaseFormat::Rgb => GL_RGB,
        BaseFormat::Rgba => GL_RGBA,
        BaseFormat::DepthComponent => GL_DEPTH_COMPONENT,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn round_trips<T: GlEnum + PartialEq + std::fmt::Debug>(values: &[GLenum]) {
        for &v in values {
            let t = T::from_gl(v).unwrap_or_else(|| panic!("0x{v:04X} should decode"));
            assert_eq!(t.to_gl(), v);
        }
    }

    // GL 1.5 §2.5: values outside a parameter's table are GL_INVALID_ENUM.
    #[test]
    fn tables_round_trip_and_reject_strangers() {
        round_trips::<MinFilter>(&[
            GL_NEAREST,
            GL_LINEAR,
            GL_NEAREST_MIPMAP_NEAREST,
            GL_LINEAR_MIPMAP_LINEAR,
        ]);
        round_trips::<Wrap>(&[
            GL_REPEAT,
            GL_CLAMP,
            GL_CLAMP_TO_EDGE,
            GL_CLAMP_TO_BORDER,
            GL_MIRRORED_REPEAT,
        ]);
        round_trips::<CompareFunc>(&[
            GL_NEVER,
            GL_LESS,
            GL_EQUAL,
            GL_LEQUAL,
            GL_GREATER,
            GL_NOTEQUAL,
            GL_GEQUAL,
            GL_ALWAYS,
        ]);
        round_trips::<BlendFactor>(&[
            GL_ZERO,
            GL_ONE,
            GL_SRC_ALPHA_SATURATE,
            GL_ONE_MINUS_DST_ALPHA,
        ]);
        round_trips::<BlendFactor>(&[GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA]);
        round_trips::<parvo::pipeline::BlendEquation>(&[
            GL_FUNC_ADD,
            GL_FUNC_SUBTRACT,
            GL_FUNC_REVERSE_SUBTRACT,
            GL_MIN,
            GL_MAX,
        ]);
        round_trips::<parvo::pipeline::LogicOp>(&(GL_CLEAR..=GL_SET).collect::<Vec<_>>());
        assert_eq!(parvo::pipeline::LogicOp::from_gl(GL_SET + 1), None);
        assert_eq!(MagFilter::from_gl(GL_LINEAR_MIPMAP_LINEAR), None);
        assert_eq!(Wrap::from_gl(GL_NEAREST), None);
        round_trips::<Primitive>(&[GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_POLYGON]);
        round_trips::<parvo::pipeline::PolygonMode>(&[GL_POINT, GL_LINE, GL_FILL]);
        assert_eq!(Primitive::from_gl(0x000A), None);
        assert_eq!(TexEnvMode::from_gl(GL_BLEND), Some(TexEnvMode::Blend));
        assert_eq!(GL_CLAMP_TO_EDGE, 0x812F);
        assert_eq!(GL_MIRRORED_REPEAT, 0x8370);
    }

    // ARB_texture_env_combine / _crossbar / _dot3 (GL 1.5 tables 3.24–3.26)
    // and glTexGen's enums (§2.11.4).
    #[test]
    fn combine_and_texgen_tables() {
        round_trips::<CombineRgb>(&[GL_REPLACE, GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA]);
        round_trips::<CombineAlpha>(&[GL_REPLACE, GL_MODULATE, GL_INTERPOLATE]);
        round_trips::<CombineSource>(&[
            GL_TEXTURE,
            GL_TEXTURE0,
            GL_TEXTURE7,
            GL_CONSTANT,
            GL_PRIMARY_COLOR,
            GL_PREVIOUS,
        ]);
        round_trips::<RgbOperand>(&[GL_SRC_COLOR, GL_ONE_MINUS_SRC_ALPHA]);
        round_trips::<TexGenCoord>(&[GL_S, GL_T, GL_R, GL_Q]);
        round_trips::<TexGenFunction>(&[GL_OBJECT_LINEAR, GL_NORMAL_MAP, GL_REFLECTION_MAP]);
        assert_eq!(CombineAlpha::from_gl(GL_DOT3_RGB), None);
        assert_eq!(AlphaOperand::from_gl(GL_SRC_COLOR), None);
        assert_eq!(CombineSource::from_gl(GL_TEXTURE0 + 8), None);
        assert_eq!(TexGenCoord::from_gl(GL_TEXTURE_GEN_S), None);
    }

    // GL 1.5 §3.8.1, table 3.16: sized formats map to their base format.
    #[test]
    fn internal_formats_map_to_base_formats() {
        assert_eq!(base_internal_format(3), Some(BaseFormat::Rgb));
        assert_eq!(
            base_internal_format(GL_RGBA8 as GLint),
            Some(BaseFormat::Rgba)
        );
        assert_eq!(
            base_internal_format(GL_LUMINANCE8_ALPHA8 as GLint),
            Some(BaseFormat::LuminanceAlpha)
        );
        assert_eq!(
            base_internal_format(GL_INTENSITY16 as GLint),
            Some(BaseFormat::Intensity)
        );
        assert_eq!(base_internal_format(5), None);
        assert_eq!(base_internal_format(GL_BGRA as GLint), None);
    }
}
