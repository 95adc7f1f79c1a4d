//! Base internal formats (GL 1.5 §3.8.1, table 3.15).

/// The base internal format of a texture: which components it has.
///
/// Texels are stored expanded to RGBA ([`BaseFormat::expand`]), so that one
/// filter serves every format; the texture environment then reads only the
/// components the base format defines.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BaseFormat {
    /// A only.
    Alpha,
    /// L only.
    Luminance,
    /// L and A.
    LuminanceAlpha,
    /// I only (used as R, G, B and A).
    Intensity,
    /// R, G, B.
    Rgb,
    /// R, G, B, A.
    Rgba,
    /// GL_DEPTH_COMPONENT (ARB_depth_texture): one depth value per texel,
    /// kept as f32 beside the RGBA8 texels (see [`super::depth`]). The
    /// texture environment never sees this format: sampling turns the
    /// depth, or the result of the depth comparison, into a texel of the
    /// GL_DEPTH_TEXTURE_MODE's format (LUMINANCE, INTENSITY or ALPHA).
    DepthComponent,
}

impl BaseFormat {
    /// Converts a pixel's RGBA components (from unpacking) to this base
    /// format, and expands the result back to RGBA as the texture
    /// environment sees it: L → (L, L, L, 1), I → (I, I, I, I),
    /// A → (0, 0, 0, A), RGB → (R, G, B, 1). GL 1.5 §3.8.1 takes L and I
    /// from R. A depth texel's RGBA8 copy is its depth as luminance
    /// (D, D, D, 1), GL_DEPTH_TEXTURE_MODE's initial GL_LUMINANCE; the depth
    /// itself is the R component here.
    pub fn expand(self, rgba: [f32; 4]) -> [f32; 4] {
        let [r, g, b, a] = rgba;
        match self {
            BaseFormat::Alpha => [0.0, 0.0, 0.0, a],
            BaseFormat::Luminance | BaseFormat::DepthComponent => [r, r, r, 1.0],
            BaseFormat::LuminanceAlpha => [r, r, r, a],
            BaseFormat::Intensity => [r, r, r, r],
            BaseFormat::Rgb => [r, g, b, 1.0],
            BaseFormat::Rgba => [r, g, b, a],
        }
    }
}
