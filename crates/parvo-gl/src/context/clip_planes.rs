//! User clip planes' GL state (GL 1.5 §2.11; table 6.7): glClipPlane,
//! glGetClipPlane and GL_CLIP_PLANE0..5. A plane is stored in eye space,
//! p · M⁻¹ with the modelview M current when glClipPlane is called
//! ([`parvo::pipeline::clip_planes::eye_plane`]).

use super::{Context, GlError, GlResult};
use parvo::pipeline::clip_planes::{eye_plane, EyePlanes};
use parvo::raster::MAX_CLIP_PLANES;

/// The user clip planes as glGet reports them.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ClipPlaneState {
    /// Each plane's eye-space coefficients (initially all zero).
    pub planes: [[f64; 4]; MAX_CLIP_PLANES],
    /// GL_CLIP_PLANEi.
    pub enabled: [bool; MAX_CLIP_PLANES],
}

impl ClipPlaneState {
    /// The enabled planes of a draw, in eye space.
    pub fn resolve(&self) -> EyePlanes {
        std::array::from_fn(|i| self.enabled[i].then_some(self.planes[i]))
    }
}

impl Context {
    /// glClipPlane(GL_CLIP_PLANE0 + `plane`, `equation`): GL_INVALID_ENUM
    /// for a plane past [`MAX_CLIP_PLANES`] − 1.
    pub fn clip_plane(&mut self, plane: usize, equation: [f64; 4]) -> GlResult {
        self.command(|c| {
            if plane >= MAX_CLIP_PLANES {
                return Err(GlError::InvalidEnum);
            }
            let m = c.state.modelview.top().as_dmat4();
            c.state.clip_planes.planes[plane] = eye_plane(equation, m);
            Ok(())
        })
    }

    /// glGetClipPlane: the eye-space plane; GL_INVALID_ENUM for a plane
    /// past [`MAX_CLIP_PLANES`] − 1.
    pub fn get_clip_plane(&mut self, plane: usize) -> GlResult<[f64; 4]> {
        self.command(|c| {
            if plane >= MAX_CLIP_PLANES {
                return Err(GlError::InvalidEnum);
            }
            Ok(c.state.clip_planes.planes[plane])
        })
    }
}
