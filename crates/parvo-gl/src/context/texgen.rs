//! Texture-coordinate generation: glTexGen and its state (GL 1.5 §2.11.4).
//!
//! Each texture unit keeps, for each of s, t, r and q, a generation
//! function (GL_TEXTURE_GEN_MODE), an object plane and an eye plane; the
//! coordinate is generated when GL_TEXTURE_GEN_S/T/R/Q is enabled on the
//! unit ([`super::Cap::TextureGen`]). The eye plane is stored as GL 1.5
//! equation 2.18 has it: the plane given times the inverse of the
//! modelview matrix in force when glTexGen was called.

use super::{Context, GlError, GlResult};
use parvo::pipeline::{eye_plane, TexGen, TexGenMode};

/// A texture coordinate (glTexGen `coord`, and GL_TEXTURE_GEN_S/T/R/Q).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TexGenCoord {
    /// GL_S.
    S,
    /// GL_T.
    T,
    /// GL_R.
    R,
    /// GL_Q.
    Q,
}

impl TexGenCoord {
    /// s, t, r, q in order.
    pub const ALL: [TexGenCoord; 4] = [
        TexGenCoord::S,
        TexGenCoord::T,
        TexGenCoord::R,
        TexGenCoord::Q,
    ];

    /// The coordinate's index in (s, t, r, q).
    pub fn index(self) -> usize {
        self as usize
    }
}

/// A texture-generation function (the value of GL_TEXTURE_GEN_MODE).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum TexGenFunction {
    /// GL_OBJECT_LINEAR: the object plane dotted with the object-space
    /// position.
    ObjectLinear,
    /// GL_EYE_LINEAR (the initial function): the eye plane dotted with the
    /// eye-space position.
    #[default]
    EyeLinear,
    /// GL_SPHERE_MAP: s and t only (GL_INVALID_ENUM for r and q).
    SphereMap,
    /// GL_REFLECTION_MAP: s, t and r only (GL_INVALID_ENUM for q).
    ReflectionMap,
    /// GL_NORMAL_MAP: s, t and r only (GL_INVALID_ENUM for q).
    NormalMap,
}

impl TexGenFunction {
    /// Whether GL 1.5 §2.11.4 allows the function for `coord`.
    pub fn allowed_for(self, coord: TexGenCoord) -> bool {
        match self {
            TexGenFunction::ObjectLinear | TexGenFunction::EyeLinear => true,
            TexGenFunction::SphereMap => matches!(coord, TexGenCoord::S | TexGenCoord::T),
            TexGenFunction::ReflectionMap | TexGenFunction::NormalMap => coord != TexGenCoord::Q,
        }
    }
}

/// A glTexGen parameter and its value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TexGenParam {
    /// GL_TEXTURE_GEN_MODE.
    Mode(TexGenFunction),
    /// GL_OBJECT_PLANE (p₁, p₂, p₃, p₄), stored as given.
    ObjectPlane([f32; 4]),
    /// GL_EYE_PLANE (p₁, p₂, p₃, p₄), given in the coordinates the current
    /// modelview matrix maps to eye space; stored in eye space.
    EyePlane([f32; 4]),
}

/// One coordinate's generation state on one texture unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TexGenState {
    /// GL_TEXTURE_GEN_S/T/R/Q.
    pub enabled: bool,
    /// GL_TEXTURE_GEN_MODE.
    pub function: TexGenFunction,
    /// GL_OBJECT_PLANE.
    pub object_plane: [f32; 4],
    /// GL_EYE_PLANE, in eye space (what glGetTexGen reports).
    pub eye_plane: [f32; 4],
}

impl TexGenState {
    /// GL's initial state for `coord` (GL 1.5 §2.11.4): disabled,
    /// GL_EYE_LINEAR, both planes (1, 0, 0, 0) for s, (0, 1, 0, 0) for t
    /// and zero for r and q.
    pub fn initial(coord: TexGenCoord) -> TexGenState {
        let plane = match coord {
            TexGenCoord::S => [1.0, 0.0, 0.0, 0.0],
            TexGenCoord::T => [0.0, 1.0, 0.0, 0.0],
            TexGenCoord::R | TexGenCoord::Q => [0.0; 4],
        };
        TexGenState {
            enabled: false,
            function: TexGenFunction::EyeLinear,
            object_plane: plane,
            eye_plane: plane,
        }
    }

    /// The engine's mode for this coordinate when it is generated.
    fn mode(&self) -> Option<TexGenMode> {
        self.enabled.then_some(match self.function {
            TexGenFunction::ObjectLinear => TexGenMode::ObjectLinear(self.object_plane),
            TexGenFunction::EyeLinear => TexGenMode::EyeLinear(self.eye_plane),
            TexGenFunction::SphereMap => TexGenMode::SphereMap,
            TexGenFunction::ReflectionMap => TexGenMode::ReflectionMap,
            TexGenFunction::NormalMap => TexGenMode::NormalMap,
        })
    }
}

/// The initial generation state of a unit's s, t, r and q.
pub(crate) fn initial_texgen() -> [TexGenState; 4] {
    TexGenCoord::ALL.map(TexGenState::initial)
}

/// A unit's generation as the engine takes it.
pub(crate) fn resolve(texgen: &[TexGenState; 4]) -> TexGen {
    TexGen {
        coords: texgen.each_ref().map(TexGenState::mode),
    }
}

impl Context {
    /// glTexGen on the active texture unit's `coord`. GL_INVALID_ENUM for
    /// GL_SPHERE_MAP on r or q and for GL_REFLECTION_MAP or GL_NORMAL_MAP
    /// on q; GL_INVALID_OPERATION between glBegin and glEnd. Planes are
    /// taken as given, NaN and infinities included (GL has no error for
    /// them). A GL_EYE_PLANE is transformed by the inverse of the current
    /// modelview matrix (left as given if that matrix is singular).
    pub fn tex_gen(&mut self, coord: TexGenCoord, param: TexGenParam) -> GlResult {
        self.command(|c| {
            let s = &mut c.state;
            let modelview = s.modelview.top();
            let g = &mut s.units[s.active_unit].texgen[coord.index()];
            match param {
                TexGenParam::Mode(f) if !f.allowed_for(coord) => return Err(GlError::InvalidEnum),
                TexGenParam::Mode(f) => g.function = f,
                TexGenParam::ObjectPlane(p) => g.object_plane = p,
                TexGenParam::EyePlane(p) => g.eye_plane = eye_plane(p, modelview),
            }
            Ok(())
        })
    }

    /// The generation state of the active unit's `coord` (what glGetTexGen
    /// reports). GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn get_tex_gen(&mut self, coord: TexGenCoord) -> GlResult<TexGenState> {
        self.command(|c| {
            let s = &c.state;
            Ok(s.units[s.active_unit].texgen[coord.index()])
        })
    }
}
