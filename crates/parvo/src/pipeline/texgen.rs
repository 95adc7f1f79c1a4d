//! Texture-coordinate generation (glTexGen, GL 1.5 §2.11.4).
//!
//! Each of a unit's coordinates s, t, r, q is either the vertex's own
//! coordinate or generated from the vertex's position and normal by one of
//! five functions, one per [`TexGenMode`]. The generated coordinates then
//! go through the unit's texture matrix like any other.

/// How one texture coordinate is generated (GL_TEXTURE_GEN_MODE).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TexGenMode {
    /// GL_OBJECT_LINEAR: the plane `p` (GL_OBJECT_PLANE) dotted with the
    /// object-space position, g = p₁x₀ + p₂y₀ + p₃z₀ + p₄w₀.
    ObjectLinear([f32; 4]),
    /// GL_EYE_LINEAR: the plane dotted with the eye-space position. The
    /// plane is the one GL stores, already in eye space: the plane the
    /// application gave times the inverse of the modelview matrix in force
    /// when it gave it ([`eye_plane`]).
    EyeLinear([f32; 4]),
    /// GL_SPHERE_MAP: the sphere-map coordinates of the eye-space
    /// reflection vector (s and t only; the GL layer refuses it for r, q).
    SphereMap,
    /// GL_REFLECTION_MAP: the eye-space reflection vector's x, y, z for
    /// s, t, r (not q).
    ReflectionMap,
    /// GL_NORMAL_MAP: the eye-space normal's x, y, z for s, t, r (not q).
    NormalMap,
}

/// A unit's texture-coordinate generation: for s, t, r, q in turn, the
/// mode when GL_TEXTURE_GEN_S/T/R/Q is enabled, `None` when the vertex's
/// own coordinate is used.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TexGen {
    /// s, t, r, q.
    pub coords: [Option<TexGenMode>; 4],
}

impl TexGen {
    /// No coordinate generated (GL's initial state).
    pub const OFF: TexGen = TexGen { coords: [None; 4] };

    /// Whether any coordinate is generated.
    pub fn is_on(&self) -> bool {
        self.coords.iter().any(Option::is_some)
    }

    /// Whether a generated coordinate reads the eye-space position.
    pub fn needs_eye(&self) -> bool {
        self.coords.iter().flatten().any(|m| {
            matches!(
                m,
                TexGenMode::EyeLinear(_) | TexGenMode::SphereMap | TexGenMode::ReflectionMap
            )
        })
    }

    /// Whether a generated coordinate reads the eye-space normal.
    pub fn needs_normal(&self) -> bool {
        self.coords.iter().flatten().any(|m| {
            matches!(
                m,
                TexGenMode::SphereMap | TexGenMode::ReflectionMap | TexGenMode::NormalMap
            )
        })
    }

    /// The unit's coordinates for a vertex: `given` (the vertex's own
    /// s, t, r, q) with the generated coordinates in place. `object` is the
    /// object-space position, `eye` the eye-space position and `normal`
    /// the eye-space normal (as [`super::NormalMode`] leaves it); `eye` and
    /// `normal` are read only when [`TexGen::needs_eye`] and
    /// [`TexGen::needs_normal`] say so.
    pub fn generate(
        &self,
        given: [f32; 4],
        object: [f32; 4],
        eye: [f32; 4],
        normal: [f32; 3],
    ) -> [f32; 4] {
        let mut out = given;
        // The reflection vector, computed once for the coordinates that
        // share it.
        let mut reflection = None;
        let mut r = || *reflection.get_or_insert_with(|| reflect(eye, normal));
        for (k, mode) in self.coords.iter().enumerate() {
            let Some(mode) = mode else { continue };
            out[k] = match *mode {
                TexGenMode::ObjectLinear(p) => dot4(p, object),
                TexGenMode::EyeLinear(p) => dot4(p, eye),
                TexGenMode::SphereMap => {
                    let r = r();
                    sphere_map(r)[k.min(1)]
                }
                TexGenMode::ReflectionMap => r()[k.min(2)],
                TexGenMode::NormalMap => normal[k.min(2)],
            };
        }
        out
    }
}

/// The eye-space plane GL stores for GL_EYE_PLANE `plane` given while
/// `modelview` was in force: p' = p M⁻¹ (GL 1.5 equation 2.18). A
/// singular modelview leaves the plane as given.
pub fn eye_plane(plane: [f32; 4], modelview: glam::Mat4) -> [f32; 4] {
    let m = modelview.as_dmat4();
    let det = m.determinant();
    if det == 0.0 || !det.is_finite() {
        return plane;
    }
    let inv = m.inverse();
    // A row vector times the inverse: the inverse's columns dotted with p.
    let p = glam::DVec4::from_array(plane.map(f64::from));
    [
        inv.x_axis.dot(p) as f32,
        inv.y_axis.dot(p) as f32,
        inv.z_axis.dot(p) as f32,
        inv.w_axis.dot(p) as f32,
    ]
}

fn dot4(p: [f32; 4], v: [f32; 4]) -> f32 {
    // In f64: a plane far from the origin must not cancel its own digits.
    (p[0] as f64 * v[0] as f64
        + p[1] as f64 * v[1] as f64
        + p[2] as f64 * v[2] as f64
        + p[3] as f64 * v[3] as f64) as f32
}

/// r = u − 2 n (n·u), with u the unit vector from the eye to the vertex
/// (GL 1.5 equation 2.19). A vertex at the eye has no direction: u = 0,
/// so r = 0.
fn reflect(eye: [f32; 4], n: [f32; 3]) -> [f32; 3] {
    let [x, y, z] = [eye[0] as f64, eye[1] as f64, eye[2] as f64];
    let len = (x * x + y * y + z * z).sqrt();
    let u = if len > 0.0 && len.is_finite() {
        [x / len, y / len, z / len]
    } else {
        [0.0; 3]
    };
    let n = n.map(f64::from);
    let nu = n[0] * u[0] + n[1] * u[1] + n[2] * u[2];
    [0, 1, 2].map(|k| (u[k] - 2.0 * n[k] * nu) as f32)
}

/// s = rx/m + ½, t = ry/m + ½ with m = 2 √(rx² + ry² + (rz + 1)²)
/// (GL 1.5 equation 2.20). Where m = 0 (r = (0, 0, −1), pointing straight
/// back at the eye) the map's centre, (½, ½).
fn sphere_map(r: [f32; 3]) -> [f32; 2] {
    let [x, y, z] = r.map(f64::from);
    let m = 2.0 * (x * x + y * y + (z + 1.0) * (z + 1.0)).sqrt();
    if m > 0.0 {
        [(x / m + 0.5) as f32, (y / m + 0.5) as f32]
    } else {
        [0.5, 0.5]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{Mat4, Vec3};

    /// GL 1.5 §2.11.4: the eye plane is transformed by the inverse of the
    /// modelview in force when it is given, so a plane given under M
    /// evaluated at M·x gives the plane at x.
    #[test]
    fn eye_plane_follows_the_modelview_at_specification() {
        let m = Mat4::from_translation(Vec3::new(3.0, -2.0, 5.0))
            * Mat4::from_rotation_y(0.7)
            * Mat4::from_scale(Vec3::new(2.0, 0.5, 1.5));
        let plane = [0.3, -1.2, 0.8, 4.0];
        let p = eye_plane(plane, m);
        for obj in [
            [1.0, 2.0, 3.0, 1.0],
            [-4.0, 0.5, 7.0, 1.0],
            [0.0, 0.0, 0.0, 2.0],
        ] {
            let eye = (m * glam::Vec4::from_array(obj)).to_array();
            let want = dot4(plane, obj);
            let got = dot4(p, eye);
            assert!(
                (want - got).abs() < 1e-5 * want.abs().max(1.0),
                "{want} {got}"
            );
        }
        // A singular modelview keeps the plane.
        assert_eq!(eye_plane(plane, Mat4::ZERO), plane);
    }

    /// GL 1.5 equations 2.19 and 2.20 on hand-computed vectors.
    #[test]
    fn sphere_and_reflection_maps_against_the_formulas() {
        // Looking down −z at a surface facing the eye: r = (0, 0, 1),
        // m = 4, so (s, t) = (½, ½).
        let g = TexGen {
            coords: [
                Some(TexGenMode::SphereMap),
                Some(TexGenMode::SphereMap),
                Some(TexGenMode::ReflectionMap),
                None,
            ],
        };
        let out = g.generate([9.0; 4], [0.0; 4], [0.0, 0.0, -5.0, 1.0], [0.0, 0.0, 1.0]);
        assert_eq!(out, [0.5, 0.5, 1.0, 9.0]);
        // A normal tilted 45° about y: u = (0,0,−1), n = (1,0,1)/√2,
        // n·u = −1/√2, r = u − 2n(n·u) = (1, 0, 0); m = 2√2.
        let h = std::f32::consts::FRAC_1_SQRT_2;
        let out = g.generate([0.0; 4], [0.0; 4], [0.0, 0.0, -1.0, 1.0], [h, 0.0, h]);
        let m = 2.0 * 2f32.sqrt();
        assert!((out[0] - (1.0 / m + 0.5)).abs() < 1e-6, "{out:?}");
        assert!((out[1] - 0.5).abs() < 1e-6);
        assert!((out[2] - 0.0).abs() < 1e-6);
        // Reflection straight back: the map's centre, no NaN.
        let out = g.generate([0.0; 4], [0.0; 4], [0.0, 0.0, 1.0, 1.0], [0.0, 0.0, 0.0]);
        assert_eq!(&out[..2], &[0.5, 0.5]);
        // A vertex at the eye: u = 0, r = 0, finite.
        let out = g.generate([0.0; 4], [0.0; 4], [0.0; 4], [0.0, 0.0, 1.0]);
        assert!(out.iter().all(|c| c.is_finite()), "{out:?}");
    }

    #[test]
    fn normal_map_and_linear_modes() {
        let g = TexGen {
            coords: [
                Some(TexGenMode::NormalMap),
                Some(TexGenMode::NormalMap),
                Some(TexGenMode::ObjectLinear([1.0, 2.0, 3.0, 4.0])),
                Some(TexGenMode::EyeLinear([0.0, 0.0, -1.0, 0.5])),
            ],
        };
        let out = g.generate(
            [0.0; 4],
            [1.0, 1.0, 1.0, 1.0],
            [0.0, 0.0, -3.0, 1.0],
            [0.6, 0.8, 0.0],
        );
        assert_eq!(out, [0.6, 0.8, 10.0, 3.5]);
        assert!(g.needs_eye() && g.needs_normal());
        assert!(!TexGen::OFF.is_on());
    }
}
