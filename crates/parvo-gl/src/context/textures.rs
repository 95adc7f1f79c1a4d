//! Texture objects and their commands: glGenTextures, glBindTexture,
//! glDeleteTextures, glIsTexture, glTexImage2D, glTexSubImage2D,
//! glTexParameter, glTexEnv with GL_COMBINE (GL 1.5 §3.8, §3.13).

use super::{Context, GlError, GlResult};
use parvo::pipeline::{
    AlphaOperand, BumpMap, CombineAlpha, CombineRgb, CombineSource, RgbOperand, TexEnv, TexEnvMode,
};
use parvo::raster::CompareFunc;
use parvo::texture::{
    AreaFilter, BaseFormat, CubeFace, DepthPrecision, DepthTextureMode, MagFilter, MinFilter,
    PixelFormat, PixelType, Texture, TextureCompareMode, Wrap,
};
use parvo::{MAX_TEXTURE_SIZE, MAX_TEXTURE_UNITS};
use std::sync::Arc;

/// A texture target: 2D textures and cube maps (ARB_texture_cube_map).
///
/// The object targets ([`TextureTarget::Texture2D`], [`TextureTarget::CubeMap`])
/// name what glBindTexture, glTexParameter and glGenerateMipmap act on;
/// the image targets ([`TextureTarget::Texture2D`] and the six
/// [`TextureTarget::CubeMapFace`]s) what glTexImage2D, glTexSubImage2D and
/// glGetTexLevelParameter act on. Any other use is GL_INVALID_ENUM.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TextureTarget {
    /// GL_TEXTURE_1D (an object and an image target).
    Texture1D,
    /// GL_TEXTURE_2D.
    Texture2D,
    /// GL_TEXTURE_3D (an object and an image target).
    Texture3D,
    /// GL_TEXTURE_CUBE_MAP: the cube map bound to the active unit.
    CubeMap,
    /// GL_TEXTURE_CUBE_MAP_POSITIVE_X … _NEGATIVE_Z: one face of the bound
    /// cube map.
    CubeMapFace(CubeFace),
}

/// A texture-object parameter and its value (glTexParameter).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TexParam {
    /// GL_TEXTURE_MIN_FILTER.
    MinFilter(MinFilter),
    /// GL_TEXTURE_MAG_FILTER.
    MagFilter(MagFilter),
    /// GL_TEXTURE_MAX_ANISOTROPY_EXT (EXT_texture_filter_anisotropic):
    /// GL_INVALID_VALUE below 1 or NaN; values over
    /// [`parvo::texture::MAX_ANISOTROPY`] are clamped to it.
    MaxAnisotropy(f32),
    /// parvo's GL_TEXTURE_AREA_FILTER_PARVO (see [`AreaFilter`]).
    AreaFilter(AreaFilter),
    /// GL_TEXTURE_WRAP_S.
    WrapS(Wrap),
    /// GL_TEXTURE_WRAP_T.
    WrapT(Wrap),
    /// GL_TEXTURE_WRAP_R (GL 1.2; used by 3D textures).
    WrapR(Wrap),
    /// GL_TEXTURE_BORDER_COLOR (clamped to [0, 1]).
    BorderColor([f32; 4]),
    /// GL_TEXTURE_MIN_LOD.
    MinLod(f32),
    /// GL_TEXTURE_MAX_LOD.
    MaxLod(f32),
    /// GL_TEXTURE_BASE_LEVEL (GL_INVALID_VALUE if negative).
    BaseLevel(i32),
    /// GL_TEXTURE_MAX_LEVEL (GL_INVALID_VALUE if negative).
    MaxLevel(i32),
    /// GL_TEXTURE_LOD_BIAS.
    LodBias(f32),
    /// GL_GENERATE_MIPMAP (GL 1.4 §3.8.8): when true, every change to the
    /// base level regenerates levels base + 1 ..= q.
    GenerateMipmap(bool),
    /// parvo extension (no GL enum; the C ABI may give it a parvo value):
    /// mipmap generation, automatic and by glGenerateMipmap, averages colour
    /// in linear light, for sRGB content.
    GenerateMipmapLinearLight(bool),
    /// GL_TEXTURE_COMPARE_MODE (ARB_shadow).
    CompareMode(TextureCompareMode),
    /// GL_TEXTURE_COMPARE_FUNC (ARB_shadow: GL_LEQUAL, GL_GEQUAL;
    /// EXT_shadow_funcs: the other six).
    CompareFunc(CompareFunc),
    /// GL_DEPTH_TEXTURE_MODE (ARB_depth_texture).
    DepthTextureMode(DepthTextureMode),
}

/// A texture-environment parameter and its value (glTexEnv).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TexEnvParam {
    /// GL_TEXTURE_ENV / GL_TEXTURE_ENV_MODE.
    Mode(TexEnvMode),
    /// GL_TEXTURE_ENV / GL_TEXTURE_ENV_COLOR (clamped to [0, 1]).
    Color([f32; 4]),
    /// GL_TEXTURE_FILTER_CONTROL / GL_TEXTURE_LOD_BIAS.
    LodBias(f32),
    /// GL_TEXTURE_ENV / GL_COMBINE_RGB (GL 1.5 table 3.24).
    CombineRgb(CombineRgb),
    /// GL_TEXTURE_ENV / GL_COMBINE_ALPHA (table 3.24 without the dot
    /// products, which the type cannot name).
    CombineAlpha(CombineAlpha),
    /// GL_TEXTURE_ENV / GL_SOURCEn_RGB for argument `n` in 0 ..= 2
    /// (GL_INVALID_ENUM past 2, and for a [`CombineSource::TextureUnit`]
    /// past GL_MAX_TEXTURE_UNITS).
    RgbSource(usize, CombineSource),
    /// GL_TEXTURE_ENV / GL_SOURCEn_ALPHA, as [`TexEnvParam::RgbSource`].
    AlphaSource(usize, CombineSource),
    /// GL_TEXTURE_ENV / GL_OPERANDn_RGB for argument `n` in 0 ..= 2.
    RgbOperand(usize, RgbOperand),
    /// GL_TEXTURE_ENV / GL_OPERANDn_ALPHA for argument `n` in 0 ..= 2.
    AlphaOperand(usize, AlphaOperand),
    /// GL_TEXTURE_ENV / GL_RGB_SCALE: 1, 2 or 4 (else GL_INVALID_VALUE).
    RgbScale(f32),
    /// GL_TEXTURE_ENV / GL_ALPHA_SCALE: 1, 2 or 4 (else GL_INVALID_VALUE).
    AlphaScale(f32),
    /// GL_TEXTURE_ENV / GL_BUMP_MAP_PARVO (parvo extension): what the
    /// texture of a unit in [`TexEnvMode::Bump`] holds.
    BumpMap(BumpMap),
    /// GL_TEXTURE_ENV / GL_BUMP_SCALE_PARVO (parvo extension): the bump
    /// scale (GL_INVALID_VALUE if not finite).
    BumpScale(f32),
}

/// The largest mip level index: log2(GL_MAX_TEXTURE_SIZE).
pub const MAX_LEVEL: i32 = MAX_TEXTURE_SIZE.trailing_zeros() as i32;

impl Context {
    /// The texture bound to GL_TEXTURE_2D on the active unit, mutable.
    pub(super) fn bound_texture_mut(&mut self) -> &mut Texture {
        let name = self.state.units[self.state.active_unit].binding;
        let tex = self
            .textures
            .entry(name)
            .or_insert_with(|| Arc::new(Texture::new()));
        Arc::make_mut(tex)
    }

    /// The texture bound to GL_TEXTURE_2D on the active unit.
    pub fn bound_texture(&self) -> Option<&Texture> {
        let name = self.state.units[self.state.active_unit].binding;
        self.textures.get(&name).map(|t| t.as_ref())
    }

    /// glGenTextures: `n` names not in use. GL_INVALID_VALUE if negative.
    pub fn gen_textures(&mut self, n: i32) -> GlResult<Vec<u32>> {
        self.command(|c| {
            if n < 0 {
                return Err(GlError::InvalidValue);
            }
            let mut names = Vec::with_capacity(n as usize);
            while names.len() < n as usize {
                let name = c.next_texture_name;
                c.next_texture_name = c
                    .next_texture_name
                    .checked_add(1)
                    .ok_or(GlError::OutOfMemory)?;
                // A generated name is in use, but names no object until it
                // is first bound (so glIsTexture is false until then).
                if !c.names_a_texture(name) && c.reserved_names.insert(name) {
                    names.push(name);
                }
            }
            Ok(names)
        })
    }

    /// glBindTexture: binds `name` to the active unit's `target`, creating
    /// the object on first bind (GL 1.5 §3.8.12). Errors: a face target
    /// (GL_INVALID_ENUM); a name whose object was created for the other
    /// target (GL_INVALID_OPERATION).
    pub fn bind_texture(&mut self, target: TextureTarget, name: u32) -> GlResult {
        self.command(|c| {
            match target {
                TextureTarget::Texture2D => {}
                TextureTarget::CubeMap => return c.bind_cube_map(name),
                TextureTarget::Texture1D | TextureTarget::Texture3D => {
                    return c.bind_dims(target, name)
                }
                TextureTarget::CubeMapFace(_) => return Err(GlError::InvalidEnum),
            }
            if c.created_for(name)
                .is_some_and(|t| t != TextureTarget::Texture2D)
            {
                return Err(GlError::InvalidOperation);
            }
            c.textures
                .entry(name)
                .or_insert_with(|| Arc::new(Texture::new()));
            let unit = c.state.active_unit;
            c.state.units[unit].binding = name;
            Ok(())
        })
    }

    /// glDeleteTextures: unknown names and 0 are ignored; a deleted texture
    /// bound to a unit reverts that unit to texture 0.
    pub fn delete_textures(&mut self, names: &[u32]) -> GlResult {
        self.command(|c| {
            for &name in names {
                c.reserved_names.remove(&name);
                c.priorities.remove(&name);
                if name == 0 {
                    continue;
                }
                c.delete_cube_map(name);
                c.delete_dims(name);
                if c.textures.remove(&name).is_none() {
                    continue;
                }
                for unit in &mut c.state.units {
                    if unit.binding == name {
                        unit.binding = 0;
                    }
                }
            }
            Ok(())
        })
    }

    /// glIsTexture: whether `name` names a texture object.
    pub fn is_texture(&mut self, name: u32) -> GlResult<bool> {
        self.command(|c| Ok(name != 0 && c.names_a_texture(name)))
    }

    /// glTexImage2D: specifies `level` of the bound texture from client
    /// pixels laid out with the unpack modes, or storage only when `data`
    /// is `None`. A border of 1 is accepted and stripped (as Mesa does);
    /// the border colour then stands in for it.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image_2d(
        &mut self,
        target: TextureTarget,
        level: i32,
        internal: BaseFormat,
        width: i32,
        height: i32,
        border: i32,
        format: PixelFormat,
        ty: PixelType,
        data: Option<&[u8]>,
    ) -> GlResult {
        // GL 1.5 §3.6.4: a packed type must match the format, with or
        // without data.
        if let Err(e) = ty.check_format(format) {
            return self.command(|_| Err(e.into()));
        }
        // ARB_depth_texture: a depth internal format takes depth pixels
        // and only those.
        let depth = (
            internal == BaseFormat::DepthComponent,
            format == PixelFormat::DepthComponent,
        );
        match depth {
            (true, true) => {
                let p = DepthPrecision::UNSIZED;
                return self.tex_image_2d_depth(target, level, p, width, height, border, ty, data);
            }
            (true, false) | (false, true) => {
                return self.command(|_| Err(GlError::InvalidOperation))
            }
            (false, false) => {}
        }
        self.command(|c| {
            let face = image_target(target)?;
            if !(0..=MAX_LEVEL).contains(&level) || !(0..=1).contains(&border) {
                return Err(GlError::InvalidValue);
            }
            // ARB_texture_cube_map: face images are square.
            if face.is_some() && width != height {
                return Err(GlError::InvalidValue);
            }
            let max = (MAX_TEXTURE_SIZE >> level) as i32 + 2 * border;
            if width < 2 * border || height < 2 * border || width > max || height > max {
                return Err(GlError::InvalidValue);
            }
            let (w, h) = (width as u32, height as u32);
            let (iw, ih) = (w - 2 * border as u32, h - 2 * border as u32);
            let pixels = match data {
                None => None,
                Some(bytes) => {
                    let rgba = c.unpack_texels(w, h, format, ty, bytes)?;
                    Some(strip_border(rgba, w, h, border as u32))
                }
            };
            if let Some(face) = face {
                let tex = c.bound_cube_map_mut();
                tex.upload_face(face, level as usize, internal, iw, ih, pixels.as_deref())?;
                return super::cube::regenerate_face_if_auto(tex, face, level);
            }
            let tex = c.bound_texture_mut();
            tex.upload(level as usize, internal, iw, ih, pixels.as_deref())?;
            regenerate_if_auto(tex, level)
        })
    }

    /// glTexSubImage2D: replaces a rectangle of an existing level.
    /// GL_INVALID_OPERATION if the level is not defined, GL_INVALID_VALUE if
    /// the rectangle leaves it.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_sub_image_2d(
        &mut self,
        target: TextureTarget,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        width: i32,
        height: i32,
        format: PixelFormat,
        ty: PixelType,
        data: &[u8],
    ) -> GlResult {
        if format == PixelFormat::DepthComponent {
            let (x, y) = (xoffset, yoffset);
            return self.tex_sub_image_2d_depth(target, level, x, y, width, height, ty, data);
        }
        self.command(|c| {
            let face = image_target(target)?;
            if !(0..=MAX_LEVEL).contains(&level) || width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            if xoffset < 0 || yoffset < 0 {
                return Err(GlError::InvalidValue);
            }
            if let Some(face) = face {
                return c.cube_sub_image(
                    face,
                    level,
                    [xoffset, yoffset, width, height],
                    format,
                    ty,
                    data,
                );
            }
            let tex = c.bound_texture_mut();
            // ARB_depth_texture: colour pixels do not go into depth levels.
            let depth_level = tex.level_format(level as usize) == Some(BaseFormat::DepthComponent);
            if tex.level(level as usize).is_none() || depth_level {
                return Err(GlError::InvalidOperation);
            }
            let (w, h) = (width as u32, height as u32);
            let rgba = c.unpack_texels(w, h, format, ty, data)?;
            let tex = c.bound_texture_mut();
            tex.sub_image(level as usize, xoffset as u32, yoffset as u32, w, h, &rgba)?;
            regenerate_if_auto(tex, level)
        })
    }

    /// glTexParameter on the texture bound to the active unit's `target`
    /// (GL_INVALID_ENUM for a face target).
    pub fn tex_parameter(&mut self, target: TextureTarget, param: TexParam) -> GlResult {
        self.command(|c| {
            let tex = c.object_texture_mut(target)?;
            let sampler = &mut tex.sampler;
            match param {
                TexParam::MinFilter(f) => sampler.min_filter = f,
                TexParam::MagFilter(f) => sampler.mag_filter = f,
                TexParam::MaxAnisotropy(v) => sampler.set_max_anisotropy(v)?,
                TexParam::AreaFilter(f) => sampler.area_filter = f,
                TexParam::WrapS(w) => sampler.wrap_s = w,
                TexParam::WrapT(w) => sampler.wrap_t = w,
                TexParam::WrapR(w) => sampler.wrap_r = w,
                TexParam::BorderColor(col) => sampler.border_color = col.map(super::clamp01),
                TexParam::MinLod(v) => sampler.min_lod = v,
                TexParam::MaxLod(v) => sampler.max_lod = v,
                TexParam::BaseLevel(v) | TexParam::MaxLevel(v) if v < 0 => {
                    return Err(GlError::InvalidValue)
                }
                TexParam::BaseLevel(v) => sampler.base_level = v as u32,
                TexParam::MaxLevel(v) => sampler.max_level = v as u32,
                TexParam::LodBias(v) => sampler.lod_bias = v,
                TexParam::GenerateMipmap(on) => tex.generation.auto = on,
                TexParam::GenerateMipmapLinearLight(on) => tex.generation.linear_light = on,
                TexParam::CompareMode(m) => sampler.compare_mode = m,
                TexParam::CompareFunc(f) => sampler.compare_func = f,
                TexParam::DepthTextureMode(m) => sampler.depth_mode = m,
            }
            Ok(())
        })
    }

    /// glGenerateMipmap (GL 3.0 §3.8.8): replaces levels base + 1 ..= q of
    /// the bound texture with repeated box-filter reductions of the base
    /// level, for any size (each side halves with floor; odd sides weigh
    /// every parent by its overlap). GL_INVALID_OPERATION if the base level
    /// was never specified. For GL_TEXTURE_CUBE_MAP, every face, and
    /// GL_INVALID_OPERATION unless the base levels are cube complete.
    pub fn generate_mipmap(&mut self, target: TextureTarget) -> GlResult {
        self.command(|c| {
            let tex = c.object_texture_mut(target)?;
            let linear_light = tex.generation.linear_light;
            tex.generate_mipmaps(linear_light)?;
            Ok(())
        })
    }

    /// glTexEnv on the active unit. The GL_COMBINE parameters are kept
    /// whatever the mode (ARB_texture_env_combine, GL 1.5 §3.13.2); errors:
    /// GL_INVALID_ENUM for an argument index past 2 or a source naming a
    /// unit past GL_MAX_TEXTURE_UNITS, GL_INVALID_VALUE for a scale other
    /// than 1, 2 or 4, GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn tex_env(&mut self, param: TexEnvParam) -> GlResult {
        self.command(|c| {
            let unit = c.state.active_unit;
            let env: &mut TexEnv = &mut c.state.units[unit].env;
            let cb = &mut env.combine;
            match param {
                TexEnvParam::Mode(m) => env.mode = m,
                TexEnvParam::Color(col) => env.color = col.map(super::clamp01),
                TexEnvParam::LodBias(b) => env.lod_bias = b,
                TexEnvParam::CombineRgb(f) => cb.rgb = f,
                TexEnvParam::CombineAlpha(f) => cb.alpha = f,
                TexEnvParam::RgbSource(n, src) => *arg(&mut cb.rgb_source, n)? = source(src)?,
                TexEnvParam::AlphaSource(n, src) => *arg(&mut cb.alpha_source, n)? = source(src)?,
                TexEnvParam::RgbOperand(n, op) => *arg(&mut cb.rgb_operand, n)? = op,
                TexEnvParam::AlphaOperand(n, op) => *arg(&mut cb.alpha_operand, n)? = op,
                TexEnvParam::RgbScale(v) => cb.rgb_scale = scale(v)?,
                TexEnvParam::AlphaScale(v) => cb.alpha_scale = scale(v)?,
                TexEnvParam::BumpMap(m) => env.bump.map = m,
                TexEnvParam::BumpScale(v) if !v.is_finite() => return Err(GlError::InvalidValue),
                TexEnvParam::BumpScale(v) => env.bump.scale = v,
            }
            Ok(())
        })
    }
}

/// Combine argument `n` of `args`: GL_INVALID_ENUM past the third (there
/// is no GL_SOURCE3_RGB in ARB_texture_env_combine).
fn arg<T>(args: &mut [T; 3], n: usize) -> GlResult<&mut T> {
    args.get_mut(n).ok_or(GlError::InvalidEnum)
}

/// A combine source: GL_TEXTUREn must name one of the units
/// (ARB_texture_env_crossbar), else GL_INVALID_ENUM.
fn source(src: CombineSource) -> GlResult<CombineSource> {
    match src {
        CombineSource::TextureUnit(u) if u as usize >= MAX_TEXTURE_UNITS => {
            Err(GlError::InvalidEnum)
        }
        _ => Ok(src),
    }
}

/// GL_RGB_SCALE / GL_ALPHA_SCALE: exactly 1, 2 or 4, else GL_INVALID_VALUE.
fn scale(v: f32) -> GlResult<f32> {
    if [1.0, 2.0, 4.0].contains(&v) {
        Ok(v)
    } else {
        Err(GlError::InvalidValue)
    }
}

/// The face of an image target (`None` for GL_TEXTURE_2D);
/// GL_INVALID_ENUM for GL_TEXTURE_CUBE_MAP, which names no image.
fn image_target(target: TextureTarget) -> GlResult<Option<CubeFace>> {
    match target {
        TextureTarget::Texture2D => Ok(None),
        TextureTarget::CubeMapFace(face) => Ok(Some(face)),
        TextureTarget::CubeMap | TextureTarget::Texture1D | TextureTarget::Texture3D => {
            Err(GlError::InvalidEnum)
        }
    }
}

/// GL 1.4 §3.8.8: with GL_GENERATE_MIPMAP on, a change to the base level
/// regenerates the levels after it.
pub(super) fn regenerate_if_auto(tex: &mut Texture, level: i32) -> GlResult {
    if tex.generation.auto && level as u32 == tex.sampler.base_level {
        let linear_light = tex.generation.linear_light;
        tex.generate_mipmaps(linear_light)?;
    }
    Ok(())
}

/// The inner `width − 2b` x `height − 2b` pixels of an image with a border
/// of `b` texels.
fn strip_border(rgba: Vec<[f32; 4]>, width: u32, height: u32, b: u32) -> Vec<[f32; 4]> {
    if b == 0 {
        return rgba;
    }
    let (w, iw, ih) = (
        width as usize,
        (width - 2 * b) as usize,
        (height - 2 * b) as usize,
    );
    let b = b as usize;
    (0..ih)
        .flat_map(|row| rgba[(row + b) * w + b..][..iw].iter().copied())
        .collect()
}
