//! User clip planes (GL 1.5 §2.11): up to six planes p, given in object
//! coordinates and stored in eye space (p · M⁻¹ with the modelview M of
//! the time glClipPlane was called); a vertex is kept when
//! p_eye · v_eye ≥ 0. The draw carries each enabled plane to clip space
//! once, p_clip = p_eye · P⁻¹ with the projection P, so that
//! p_clip · v_clip = p_eye · v_eye and the clipper cuts every primitive
//! in clip space beside the view volume ([`crate::raster::UserPlanes`]).

use super::state::DrawState;
use crate::raster::{UserPlanes, MAX_CLIP_PLANES};
use glam::{DMat4, DVec4};

/// Each plane's eye-space coefficients (a, b, c, d) when GL_CLIP_PLANEi
/// is on, in plane order.
pub type EyePlanes = [Option<[f64; 4]>; MAX_CLIP_PLANES];

/// The enabled planes of `state` in clip space. A projection without an
/// inverse maps the scene onto a lower-dimensional set that covers no
/// area; its planes are then left out (nothing it draws has area to clip).
pub fn user_planes(state: &DrawState) -> UserPlanes {
    if state.clip_planes.iter().all(Option::is_none) {
        return UserPlanes::NONE;
    }
    let projection = state.transforms.projection.as_dmat4();
    if projection.determinant() == 0.0 {
        return UserPlanes::NONE;
    }
    let to_clip = projection.inverse().transpose();
    let mut planes = [[0.0f32; 4]; MAX_CLIP_PLANES];
    let mut n = 0;
    for p in state.clip_planes.iter().flatten() {
        let c = to_clip * DVec4::from_array(*p);
        if c.is_finite() {
            planes[n] = c.as_vec4().to_array();
            n += 1;
        }
    }
    UserPlanes::new(&planes[..n])
}

/// The eye-space plane of glClipPlane(`plane`) under modelview `m`:
/// p · M⁻¹ (GL 1.5 §2.11). A singular modelview has no inverse; the plane
/// is then all zeros, which keeps every point.
pub fn eye_plane(plane: [f64; 4], m: DMat4) -> [f64; 4] {
    if m.determinant() == 0.0 {
        return [0.0; 4];
    }
    // The row vector p times M⁻¹ is (M⁻¹)ᵀ p.
    let e = m.inverse().transpose() * DVec4::from_array(plane);
    if e.is_finite() {
        e.to_array()
    } else {
        [0.0; 4]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{DVec3, Mat4};

    /// The plane through a translated origin: glClipPlane(x ≥ 0) under a
    /// translation by +2 in x keeps eye x ≥ 2.
    #[test]
    fn eye_plane_follows_the_modelview() {
        let m = DMat4::from_translation(DVec3::new(2.0, 0.0, 0.0));
        assert_eq!(eye_plane([1.0, 0.0, 0.0, 0.0], m), [1.0, 0.0, 0.0, -2.0]);
        // A singular modelview: the plane keeps everything.
        assert_eq!(eye_plane([1.0, 0.0, 0.0, 0.0], DMat4::ZERO), [0.0; 4]);
    }

    /// p_clip · v_clip = p_eye · v_eye under a perspective projection.
    #[test]
    fn clip_space_plane_gives_the_eye_distance() {
        let mut state = DrawState::new(8, 8);
        let proj = Mat4::perspective_rh_gl(1.0, 1.0, 0.5, 10.0);
        state.transforms.projection = proj;
        let p = [0.3, -0.2, 0.5, 0.7];
        state.clip_planes[2] = Some(p);
        let user = user_planes(&state);
        assert_eq!(user.planes().len(), 1);
        let eye = [0.4f32, 0.25, -3.0, 1.0];
        let clip = (proj * glam::Vec4::from_array(eye)).to_array();
        let want: f64 = (0..4).map(|i| p[i] * eye[i] as f64).sum();
        assert!((user.distance(0, &clip) as f64 - want).abs() < 1e-5);
    }
}
