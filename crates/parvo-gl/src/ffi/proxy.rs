//! The proxy targets (GL 1.5 §3.8.1, "proxy textures"):
//! GL_PROXY_TEXTURE_1D, GL_PROXY_TEXTURE_2D, GL_PROXY_TEXTURE_3D and
//! GL_PROXY_TEXTURE_CUBE_MAP — glTexImage1D/2D/3D asking whether an image
//! could be created, without creating it.
//!
//! A proxy level holds only the state glGetTexLevelParameter reports:
//! width, height, depth, border, internal format and component sizes. An
//! image parvo could store sets that state; one it could not (a side
//! larger than the target's maximum at its level: GL_MAX_TEXTURE_SIZE,
//! GL_MAX_3D_TEXTURE_SIZE, GL_MAX_CUBE_MAP_TEXTURE_SIZE) sets it all to
//! zero, with no error. The arguments are otherwise checked as for the
//! target's own images (enums, internal format, negative sizes, level and
//! border, a cube face's squareness, a 3D depth format), with the same
//! errors. GLU's gluBuild*Mipmaps ask a proxy which size fits before they
//! scale an image, so Mesa's libGLU needs this to run on parvo.
//! GL_PROXY_TEXTURE_CUBE_MAP takes glTexImage2D (its images are the
//! faces'); its levels are asked with glGetTexLevelParameter of the proxy
//! target itself (ARB_texture_cube_map).

use super::binding::OsContext;
use super::decode::base_internal_format;
use super::texture::format_and_type;
use super::{fail, refuse_in_begin};
use crate::gl::*;
use crate::GlError;
use parvo::texture::object::MAX_LEVELS;
use parvo::texture::{BaseFormat, MAX_3D_TEXTURE_SIZE};
use parvo::MAX_TEXTURE_SIZE;

/// A proxy target.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Proxy {
    /// GL_PROXY_TEXTURE_1D.
    OneD,
    /// GL_PROXY_TEXTURE_2D.
    TwoD,
    /// GL_PROXY_TEXTURE_3D.
    ThreeD,
    /// GL_PROXY_TEXTURE_CUBE_MAP.
    CubeMap,
}

impl Proxy {
    /// The proxy target `target` names, if it is one.
    pub(crate) fn of(target: GLenum) -> Option<Proxy> {
        Some(match target {
            GL_PROXY_TEXTURE_1D => Proxy::OneD,
            GL_PROXY_TEXTURE_2D => Proxy::TwoD,
            GL_PROXY_TEXTURE_3D => Proxy::ThreeD,
            GL_PROXY_TEXTURE_CUBE_MAP => Proxy::CubeMap,
            _ => return None,
        })
    }

    /// The largest side of level 0, and the number of levels.
    fn limits(self) -> (u32, usize) {
        match self {
            Proxy::ThreeD => (MAX_3D_TEXTURE_SIZE, parvo::texture::MAX_3D_LEVELS),
            Proxy::CubeMap => (parvo::texture::cube::MAX_CUBE_MAP_TEXTURE_SIZE, MAX_LEVELS),
            Proxy::OneD | Proxy::TwoD => (MAX_TEXTURE_SIZE, MAX_LEVELS),
        }
    }

    fn index(self) -> usize {
        self as usize
    }
}

/// The state of one proxy level.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct ProxyLevel {
    width: GLint,
    height: GLint,
    depth: GLint,
    border: GLint,
    /// The `internalformat` argument (0 after an image that does not fit).
    internal_format: GLint,
    /// Its base format (`None` after an image that does not fit).
    base: Option<BaseFormat>,
}

/// The proxy levels of the four proxy targets (in [`Proxy`] order);
/// `None` for a level never specified.
pub(crate) type ProxyLevels = [[Option<ProxyLevel>; MAX_LEVELS]; 4];

/// A level that does not fit, or was never specified.
const EMPTY: ProxyLevel = ProxyLevel {
    width: 0,
    height: 0,
    depth: 0,
    border: 0,
    internal_format: 0,
    base: None,
};

/// glTexImage1D/2D/3D of `proxy`: checks the arguments as for its
/// target and records whether the image fits. `size` is (width, height,
/// depth), with 1 for the sides a 1D or 2D image does not have.
#[allow(clippy::too_many_arguments)]
pub(crate) fn tex_image(
    os: &mut OsContext,
    proxy: Proxy,
    level: GLint,
    internalformat: GLint,
    size: [GLsizei; 3],
    border: GLint,
    format: GLenum,
    ty: GLenum,
) {
    if refuse_in_begin(os) {
        return;
    }
    let Some((f, t)) = format_and_type(os, format, ty) else {
        return;
    };
    // GL 1.5 §3.6.4: a packed type must match the format.
    if let Err(e) = t.check_format(f) {
        return fail(os, e.into());
    }
    let Some(base) = base_internal_format(internalformat) else {
        return fail(os, GlError::InvalidValue);
    };
    let (max, levels) = proxy.limits();
    if !(0..levels as GLint).contains(&level) || !(0..=1).contains(&border) {
        return fail(os, GlError::InvalidValue);
    }
    // The sides the target has carry the border; the others are 1.
    let sides = match proxy {
        Proxy::OneD => 1,
        Proxy::TwoD | Proxy::CubeMap => 2,
        Proxy::ThreeD => 3,
    };
    if size[..sides].iter().any(|&n| n < 2 * border) || size[sides..].iter().any(|&n| n != 1) {
        return fail(os, GlError::InvalidValue);
    }
    if proxy == Proxy::CubeMap && size[0] != size[1] {
        return fail(os, GlError::InvalidValue);
    }
    let depth = (
        base == BaseFormat::DepthComponent,
        f == parvo::texture::PixelFormat::DepthComponent,
    );
    let depth_refused = matches!(proxy, Proxy::ThreeD | Proxy::CubeMap) && (depth.0 || depth.1);
    if depth.0 != depth.1 || depth_refused {
        return fail(os, GlError::InvalidOperation);
    }
    let most = (max >> level) as GLint + 2 * border;
    let fits = size[..sides].iter().all(|&n| n <= most);
    os.proxies[proxy.index()][level as usize] = Some(if fits {
        ProxyLevel {
            width: size[0],
            height: size[1],
            depth: size[2],
            border,
            internal_format: internalformat,
            base: Some(base),
        }
    } else {
        EMPTY
    });
}

/// glGetTexLevelParameter(`proxy`, level, pname): the proxy level's
/// state; a level never specified reports width 0 and internal format 1,
/// as a texture's does (GL 1.5 table 6.16).
pub(crate) fn level_parameter(
    os: &mut OsContext,
    proxy: Proxy,
    level: GLint,
    pname: GLenum,
) -> Option<GLint> {
    if refuse_in_begin(os) {
        return None;
    }
    if !(0..proxy.limits().1 as GLint).contains(&level) {
        fail(os, GlError::InvalidValue);
        return None;
    }
    let p = os.proxies[proxy.index()][level as usize].unwrap_or(ProxyLevel {
        internal_format: super::internal_format::UNSPECIFIED_INTERNAL_FORMAT,
        ..EMPTY
    });
    use BaseFormat::*;
    let bits = |has: &[BaseFormat]| p.base.map_or(0, |b| if has.contains(&b) { 8 } else { 0 });
    Some(match pname {
        GL_TEXTURE_WIDTH => p.width,
        GL_TEXTURE_HEIGHT => p.height,
        GL_TEXTURE_DEPTH => p.depth,
        GL_TEXTURE_BORDER => p.border,
        GL_TEXTURE_INTERNAL_FORMAT => p.internal_format,
        GL_TEXTURE_RED_SIZE | GL_TEXTURE_GREEN_SIZE | GL_TEXTURE_BLUE_SIZE => bits(&[Rgb, Rgba]),
        GL_TEXTURE_ALPHA_SIZE => bits(&[Alpha, LuminanceAlpha, Rgba]),
        GL_TEXTURE_LUMINANCE_SIZE => bits(&[Luminance, LuminanceAlpha]),
        GL_TEXTURE_INTENSITY_SIZE => bits(&[Intensity]),
        GL_TEXTURE_DEPTH_SIZE | GL_TEXTURE_COMPRESSED => 0,
        _ => {
            fail(os, GlError::InvalidEnum);
            return None;
        }
    })
}
