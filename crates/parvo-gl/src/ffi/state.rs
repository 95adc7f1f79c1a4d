//! Per-fragment and rasterization state (GL 1.5 chapters 3–4, §5.6):
//! glEnable and friends, depth, viewport, scissor, clear, masks, culling,
//! shading, alpha test, blending, hints, texture-unit selection, and
//! glFinish / glFlush.

use super::binding::OsContext;
use super::{decode, fail, gl_cmd, refuse_in_begin, texture_unit, with_gl};
use crate::gl::*;
use crate::{Cap, ClearMask, GlError, HintMode, HintTarget, RasterCap, TexGenCoord};

/// What a glEnable capability refers to.
enum Capability {
    /// One parvo implements.
    Parvo(Cap),
    /// A client array (GL_VERTEX_ARRAY, ...), as glEnableClientState.
    Client(GLenum),
    /// A valid GL capability parvo does not implement: remembered for
    /// glIsEnabled, with no effect on drawing.
    Other(GLenum),
}

fn capability(cap: GLenum) -> Option<Capability> {
    Some(match cap {
        GL_TEXTURE_1D => Capability::Parvo(Cap::Texture1D),
        GL_TEXTURE_2D => Capability::Parvo(Cap::Texture2D),
        GL_TEXTURE_3D => Capability::Parvo(Cap::Texture3D),
        GL_TEXTURE_CUBE_MAP => Capability::Parvo(Cap::TextureCubeMap),
        GL_TEXTURE_CUBE_MAP_SEAMLESS => Capability::Parvo(Cap::TextureCubeMapSeamless),
        GL_DEPTH_TEST => Capability::Parvo(Cap::DepthTest),
        GL_CULL_FACE => Capability::Parvo(Cap::CullFace),
        GL_BLEND => Capability::Parvo(Cap::Blend),
        GL_ALPHA_TEST => Capability::Parvo(Cap::AlphaTest),
        GL_SCISSOR_TEST => Capability::Parvo(Cap::ScissorTest),
        GL_DITHER => Capability::Parvo(Cap::Dither),
        GL_TEXTURE_GEN_S => Capability::Parvo(Cap::TextureGen(TexGenCoord::S)),
        GL_TEXTURE_GEN_T => Capability::Parvo(Cap::TextureGen(TexGenCoord::T)),
        GL_TEXTURE_GEN_R => Capability::Parvo(Cap::TextureGen(TexGenCoord::R)),
        GL_TEXTURE_GEN_Q => Capability::Parvo(Cap::TextureGen(TexGenCoord::Q)),
        GL_NORMALIZE => Capability::Parvo(Cap::Normalize),
        GL_POINT_SMOOTH => Capability::Parvo(Cap::Raster(RasterCap::PointSmooth)),
        GL_LINE_SMOOTH => Capability::Parvo(Cap::Raster(RasterCap::LineSmooth)),
        GL_LINE_STIPPLE => Capability::Parvo(Cap::Raster(RasterCap::LineStipple)),
        GL_POLYGON_STIPPLE => Capability::Parvo(Cap::Raster(RasterCap::PolygonStipple)),
        GL_RESCALE_NORMAL => Capability::Parvo(Cap::RescaleNormal),
        GL_POLYGON_OFFSET_FILL => Capability::Parvo(Cap::PolygonOffsetFill),
        GL_POLYGON_OFFSET_LINE => Capability::Parvo(Cap::PolygonOffsetLine),
        GL_POLYGON_OFFSET_POINT => Capability::Parvo(Cap::PolygonOffsetPoint),
        GL_VERTEX_ARRAY
        | GL_NORMAL_ARRAY
        | GL_COLOR_ARRAY
        | GL_TEXTURE_COORD_ARRAY
        | GL_INDEX_ARRAY
        | GL_EDGE_FLAG_ARRAY
        | GL_TANGENT_ARRAY_PARVO => Capability::Client(cap),
        GL_LIGHTING => Capability::Parvo(Cap::Lighting),
        GL_LIGHT0..=GL_LIGHT7 => Capability::Parvo(Cap::Light((cap - GL_LIGHT0) as usize)),
        GL_COLOR_MATERIAL => Capability::Parvo(Cap::ColorMaterial),
        GL_PER_PIXEL_LIGHTING_PARVO => Capability::Parvo(Cap::PerPixelLighting),
        GL_COLOR_LOGIC_OP => Capability::Parvo(Cap::FragOps(crate::FragCap::ColorLogicOp)),
        GL_FOG => Capability::Parvo(Cap::FragOps(crate::FragCap::Fog)),
        GL_COLOR_SUM => Capability::Parvo(Cap::FragOps(crate::FragCap::ColorSum)),
        GL_STENCIL_TEST => Capability::Parvo(Cap::StencilTest),
        GL_CLIP_PLANE0..=GL_CLIP_PLANE5 => {
            Capability::Parvo(Cap::ClipPlane((cap - GL_CLIP_PLANE0) as usize))
        }
        GL_AUTO_NORMAL
        | GL_MAP1_COLOR_4..=GL_MAP1_VERTEX_4
        | GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4 => {
            Capability::Parvo(Cap::Eval(super::eval::eval_cap(cap)?))
        }
        // One sample per pixel: kept, without effect (context/multisample.rs).
        GL_MULTISAMPLE
        | GL_SAMPLE_ALPHA_TO_COVERAGE
        | GL_SAMPLE_ALPHA_TO_ONE
        | GL_SAMPLE_COVERAGE => Capability::Other(cap),
        GL_FOG_COORDINATE_ARRAY | GL_SECONDARY_COLOR_ARRAY => Capability::Client(cap),
        GL_POLYGON_SMOOTH => Capability::Other(cap),
        _ => return None,
    })
}

/// Sets capability `cap` on or off.
fn set_capability(os: &mut OsContext, cap: GLenum, on: bool) {
    if refuse_in_begin(os) {
        return;
    }
    match capability(cap) {
        Some(Capability::Parvo(c)) => {
            let _ = if on {
                os.gl.enable(c)
            } else {
                os.gl.disable(c)
            };
        }
        Some(Capability::Client(array)) => super::draw::set_client_state(os, array, on),
        Some(Capability::Other(c)) => {
            if on {
                os.other_caps.insert(c);
            } else {
                os.other_caps.remove(&c);
            }
        }
        None => fail(os, GlError::InvalidEnum),
    }
}

/// Whether capability `cap` is on (`None` after recording an error).
pub(crate) fn capability_enabled(os: &mut OsContext, cap: GLenum) -> Option<bool> {
    if refuse_in_begin(os) {
        return None;
    }
    match capability(cap) {
        Some(Capability::Parvo(c)) => os.gl.is_enabled(c).ok(),
        Some(Capability::Client(array)) => super::draw::client_state(os, array),
        Some(Capability::Other(c)) => Some(os.other_caps.contains(&c)),
        None => {
            fail(os, GlError::InvalidEnum);
            None
        }
    }
}

/// `glEnable`: GL_INVALID_ENUM for an unknown capability. Capabilities
/// parvo does not implement (GL_FOG, GL_STENCIL_TEST, ...) are remembered
/// and have no effect.
#[no_mangle]
pub extern "C" fn glEnable(cap: GLenum) {
    gl_cmd(move |os| set_capability(os, cap, true))
}

/// `glDisable`.
#[no_mangle]
pub extern "C" fn glDisable(cap: GLenum) {
    gl_cmd(move |os| set_capability(os, cap, false))
}

/// `glIsEnabled`: GL_FALSE (with GL_INVALID_ENUM) for an unknown capability.
#[no_mangle]
pub extern "C" fn glIsEnabled(cap: GLenum) -> GLboolean {
    with_gl(GL_FALSE, |os| {
        capability_enabled(os, cap).map_or(GL_FALSE, |on| on as GLboolean)
    })
}

/// `glHint`: GL_INVALID_ENUM for an unknown target or mode. Only
/// GL_PERSPECTIVE_CORRECTION_HINT changes rendering (GL_FASTEST: affine).
#[no_mangle]
pub extern "C" fn glHint(target: GLenum, mode: GLenum) {
    gl_cmd(move |os| {
        if refuse_in_begin(os) {
            return;
        }
        let t = match target {
            GL_PERSPECTIVE_CORRECTION_HINT => HintTarget::PerspectiveCorrection,
            GL_POINT_SMOOTH_HINT
            | GL_LINE_SMOOTH_HINT
            | GL_POLYGON_SMOOTH_HINT
            | GL_FOG_HINT
            | GL_GENERATE_MIPMAP_HINT
            | GL_TEXTURE_COMPRESSION_HINT => HintTarget::Other(target),
            _ => return fail(os, GlError::InvalidEnum),
        };
        let m = match mode {
            GL_FASTEST => HintMode::Fastest,
            GL_NICEST => HintMode::Nicest,
            GL_DONT_CARE => HintMode::DontCare,
            _ => return fail(os, GlError::InvalidEnum),
        };
        let _ = os.gl.hint(t, m);
    })
}

/// `glDepthFunc`.
#[no_mangle]
pub extern "C" fn glDepthFunc(func: GLenum) {
    gl_cmd(move |os| {
        if let Some(f) = decode(os, func) {
            let _ = os.gl.depth_func(f);
        }
    })
}

/// `glDepthMask`.
#[no_mangle]
pub extern "C" fn glDepthMask(flag: GLboolean) {
    gl_cmd(move |os| {
        let _ = os.gl.depth_mask(flag != GL_FALSE);
    })
}

/// `glClearDepth` (clamped to [0, 1]).
#[no_mangle]
pub extern "C" fn glClearDepth(depth: GLclampd) {
    gl_cmd(move |os| {
        let _ = os.gl.clear_depth(depth);
    })
}

/// `glDepthRange` (each clamped to [0, 1]).
#[no_mangle]
pub extern "C" fn glDepthRange(near: GLclampd, far: GLclampd) {
    gl_cmd(move |os| {
        let _ = os.gl.depth_range(near, far);
    })
}

/// `glViewport`: GL_INVALID_VALUE for a negative width or height.
#[no_mangle]
pub extern "C" fn glViewport(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    gl_cmd(move |os| {
        let _ = os.gl.viewport(x, y, width, height);
    })
}

/// `glScissor`: GL_INVALID_VALUE for a negative width or height.
#[no_mangle]
pub extern "C" fn glScissor(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    gl_cmd(move |os| {
        let _ = os.gl.scissor(x, y, width, height);
    })
}

/// `glClear`: GL_INVALID_VALUE for bits other than the colour, depth,
/// stencil and accumulation bits. A bit for a buffer the context does not
/// have clears nothing.
#[no_mangle]
pub extern "C" fn glClear(mask: GLbitfield) {
    gl_cmd(move |os| {
        let known =
            GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
        if refuse_in_begin(os) {
            return;
        }
        if mask & !known != 0 {
            return fail(os, GlError::InvalidValue);
        }
        let m = ClearMask {
            color: mask & GL_COLOR_BUFFER_BIT != 0,
            depth: mask & GL_DEPTH_BUFFER_BIT != 0 && os.depth_bits > 0,
            stencil: mask & GL_STENCIL_BUFFER_BIT != 0,
            accum: mask & GL_ACCUM_BUFFER_BIT != 0,
        };
        if os.gl.clear(m).is_ok() && m.color {
            os.dirty = true;
        }
    })
}

/// `glClearColor` (each component clamped to [0, 1]).
#[no_mangle]
pub extern "C" fn glClearColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    gl_cmd(move |os| {
        let _ = os.gl.clear_color(red, green, blue, alpha);
    })
}

/// `glColorMask`.
#[no_mangle]
pub extern "C" fn glColorMask(red: GLboolean, green: GLboolean, blue: GLboolean, alpha: GLboolean) {
    gl_cmd(move |os| {
        let b = |v: GLboolean| v != GL_FALSE;
        let _ = os.gl.color_mask(b(red), b(green), b(blue), b(alpha));
    })
}

/// `glCullFace`.
#[no_mangle]
pub extern "C" fn glCullFace(mode: GLenum) {
    gl_cmd(move |os| {
        if let Some(m) = decode(os, mode) {
            let _ = os.gl.cull_face(m);
        }
    })
}

/// `glFrontFace`.
#[no_mangle]
pub extern "C" fn glFrontFace(mode: GLenum) {
    gl_cmd(move |os| {
        if let Some(m) = decode(os, mode) {
            let _ = os.gl.front_face(m);
        }
    })
}

/// `glShadeModel`.
#[no_mangle]
pub extern "C" fn glShadeModel(mode: GLenum) {
    gl_cmd(move |os| {
        if let Some(m) = decode(os, mode) {
            let _ = os.gl.shade_model(m);
        }
    })
}

/// `glAlphaFunc` (the reference is clamped to [0, 1]).
#[no_mangle]
pub extern "C" fn glAlphaFunc(func: GLenum, reference: GLclampf) {
    gl_cmd(move |os| {
        if let Some(f) = decode(os, func) {
            let _ = os.gl.alpha_func(f, reference);
        }
    })
}

/// `glBlendFunc`: GL_INVALID_ENUM for an unknown factor, or
/// GL_SRC_ALPHA_SATURATE as the destination factor.
#[no_mangle]
pub extern "C" fn glBlendFunc(sfactor: GLenum, dfactor: GLenum) {
    gl_cmd(move |os| {
        let Some(s) = decode(os, sfactor) else { return };
        let Some(d) = decode(os, dfactor) else { return };
        let _ = os.gl.blend_func(s, d);
    })
}

/// `glActiveTexture`: GL_INVALID_ENUM past GL_MAX_TEXTURE_UNITS.
#[no_mangle]
pub extern "C" fn glActiveTexture(texture: GLenum) {
    gl_cmd(move |os| match texture_unit(texture) {
        _ if refuse_in_begin(os) => {}
        Some(unit) => {
            let _ = os.gl.active_texture(unit);
        }
        None => fail(os, GlError::InvalidEnum),
    })
}

/// `glClientActiveTexture`: the unit glTexCoordPointer and
/// GL_TEXTURE_COORD_ARRAY refer to; GL_INVALID_ENUM past
/// GL_MAX_TEXTURE_UNITS.
#[no_mangle]
pub extern "C" fn glClientActiveTexture(texture: GLenum) {
    with_gl((), |os| match texture_unit(texture) {
        _ if refuse_in_begin(os) => {}
        Some(unit) => {
            if os.gl.client_active_texture(unit).is_ok() {
                os.arrays.client_active_unit = unit;
            }
        }
        None => fail(os, GlError::InvalidEnum),
    })
}

/// `glFinish`: every command has completed; the picture is copied into the
/// OSMesa buffer.
#[no_mangle]
pub extern "C" fn glFinish() {
    with_gl((), |os| {
        if !refuse_in_begin(os) && os.gl.finish().is_ok() {
            os.sync_to_client();
        }
    })
}

/// `glFlush`: as glFinish (parvo draws synchronously).
#[no_mangle]
pub extern "C" fn glFlush() {
    glFinish()
}

/// Whether `cap` is on, if it is a capability (for glGet, which also
/// reports capabilities); records no error.
pub(crate) fn capability_enabled_quiet(os: &mut OsContext, cap: GLenum) -> Option<bool> {
    match capability(cap)? {
        Capability::Parvo(c) => os.gl.is_enabled(c).ok(),
        Capability::Client(array) => super::draw::client_state(os, array),
        Capability::Other(c) => Some(os.other_caps.contains(&c)),
    }
}

exports! {
    glEnable,
    glDisable,
    glIsEnabled,
    glHint,
    glDepthFunc,
    glDepthMask,
    glClearDepth,
    glDepthRange,
    glViewport,
    glScissor,
    glClear,
    glClearColor,
    glColorMask,
    glCullFace,
    glFrontFace,
    glShadeModel,
    glAlphaFunc,
    glBlendFunc,
    glActiveTexture,
    glClientActiveTexture,
    glFinish,
    glFlush;
    /// ARB_multitexture's name.
    alias glActiveTextureARB => glActiveTexture(texture: GLenum);
    /// ARB_multitexture's name.
    alias glClientActiveTextureARB => glClientActiveTexture(texture: GLenum);
}
