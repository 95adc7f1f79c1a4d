//! Clipping in homogeneous clip space against the view volume
//! (GL 1.5 §2.11): −w ≤ x, y, z ≤ w. A polygon is clipped plane by plane
//! (Sutherland–Hodgman); since every kept point satisfies w ≥ |x|, |y|, |z|
//! and the degenerate w = 0 is refused, w ≤ 0 never reaches the divide.

use super::{Varyings, MAX_VARYINGS};

/// A vertex after the vertex stage: clip coordinates and varyings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClipVertex {
    /// Clip coordinates (x, y, z, w).
    pub position: [f32; 4],
    /// Attributes to interpolate.
    pub varyings: Varyings,
}

/// The most vertices a triangle can have after clipping against 6 planes.
pub const MAX_CLIPPED: usize = 9;

/// Signed distance of a clip-space point inside plane `p` (≥ 0 inside).
/// Planes 0..6 are w+x, w−x, w+y, w−y, w+z, w−z.
#[inline]
fn distance(p: usize, v: &[f32; 4]) -> f32 {
    let [x, y, z, w] = *v;
    match p {
        0 => w + x,
        1 => w - x,
        2 => w + y,
        3 => w - y,
        4 => w + z,
        _ => w - z,
    }
}

/// Outcode: bit p set when the point is outside plane p.
#[inline]
fn outcode(v: &[f32; 4]) -> u8 {
    let mut code = 0;
    for p in 0..6 {
        if distance(p, v) < 0.0 {
            code |= 1 << p;
        }
    }
    code
}

/// The point where edge (inside → outside) meets plane `p`.
///
/// The edge is always parametrised from its inside end, so that the edge
/// shared by two triangles is cut at bit-identically the same point whichever
/// triangle cuts it: no cracks, no double hits.
fn intersect(p: usize, inside: &ClipVertex, outside: &ClipVertex, nvary: usize) -> ClipVertex {
    let di = distance(p, &inside.position);
    let do_ = distance(p, &outside.position);
    let t = di / (di - do_);
    let lerp = |a: f32, b: f32| a + t * (b - a);
    let mut out = *inside;
    for k in 0..4 {
        out.position[k] = lerp(inside.position[k], outside.position[k]);
    }
    // Land exactly on the plane, so the divide puts the point on the
    // view-volume boundary and no further.
    match p {
        0 => out.position[0] = -out.position[3],
        1 => out.position[0] = out.position[3],
        2 => out.position[1] = -out.position[3],
        3 => out.position[1] = out.position[3],
        4 => out.position[2] = -out.position[3],
        _ => out.position[2] = out.position[3],
    }
    for k in 0..nvary.min(MAX_VARYINGS) {
        out.varyings[k] = lerp(inside.varyings[k], outside.varyings[k]);
    }
    out
}

/// Whether every coordinate is finite.
#[inline]
fn finite(v: &ClipVertex) -> bool {
    v.position.iter().all(|c| c.is_finite())
}

/// Whether clip position `p` is finite, strictly in front of the eye
/// (w > 0) and inside all six planes: a triangle of three such vertices
/// passes [`clip_triangle`] unchanged.
#[inline]
pub fn inside_view_volume(p: &[f32; 4]) -> bool {
    p.iter().all(|c| c.is_finite()) && outcode(p) == 0 && p[3] > 0.0
}

/// Clips triangle `tri` to the view volume and returns the resulting convex
/// polygon (0 or 3..=9 vertices, in the triangle's winding) in `out`.
/// `nvary` is how many varyings are live. A triangle with a non-finite
/// coordinate is dropped (GL leaves its result undefined; parvo draws
/// nothing rather than garbage).
pub fn clip_triangle(tri: &[ClipVertex; 3], nvary: usize, out: &mut Vec<ClipVertex>) {
    out.clear();
    if !tri.iter().all(finite) {
        return;
    }
    let codes = tri.map(|v| outcode(&v.position));
    if codes[0] & codes[1] & codes[2] != 0 {
        return; // all three outside one plane
    }
    let inside_w = |v: &ClipVertex| v.position[3] > 0.0;
    if codes[0] | codes[1] | codes[2] == 0 {
        if tri.iter().all(inside_w) {
            out.extend_from_slice(tri);
        }
        return;
    }
    // Sutherland–Hodgman in two fixed buffers: against a convex polygon
    // each plane adds at most one vertex, so MAX_CLIPPED would do; rounding
    // may bend a polygon a little, and should it ever outgrow the buffers,
    // the same steps run again in growable ones.
    const ZERO: ClipVertex = ClipVertex {
        position: [0.0; 4],
        varyings: [0.0; MAX_VARYINGS],
    };
    let mut bufs = [[ZERO; CLIP_BUFFER], [ZERO; CLIP_BUFFER]];
    let [poly, next] = &mut bufs;
    let (mut poly, mut next) = (&mut poly[..], &mut next[..]);
    poly[..3].copy_from_slice(tri);
    let mut len = 3;
    let any = codes[0] | codes[1] | codes[2];
    for p in 0..6 {
        if any & (1 << p) == 0 {
            continue;
        }
        if 2 * len > CLIP_BUFFER {
            return clip_growable(tri, any, nvary, out);
        }
        len = clip_plane(p, &poly[..len], nvary, |i, v| next[i] = v);
        std::mem::swap(&mut poly, &mut next);
        if len < 3 {
            return;
        }
    }
    let poly = &poly[..len];
    // A point on every plane at once has w = 0 (x = y = z = w = 0): refuse it.
    if poly.iter().all(|v| v.position[3] > 0.0) {
        out.extend_from_slice(poly);
    }
}

/// Room in the clipper's fixed buffers.
const CLIP_BUFFER: usize = 16;

/// The most user clip planes (GL_MAX_CLIP_PLANES, GL 1.5 §2.11).
pub const MAX_CLIP_PLANES: usize = 6;

/// A draw's enabled user clip planes, in clip space and in plane order:
/// a point v is kept by plane p when p · v ≥ 0 (GL 1.5 §2.11, the eye-space
/// plane carried to clip space by the inverse projection, so that
/// p_clip · v_clip = p_eye · v_eye). The empty set clips nothing and costs
/// nothing.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct UserPlanes {
    planes: [[f32; 4]; MAX_CLIP_PLANES],
    len: usize,
}

impl UserPlanes {
    /// No user clip planes.
    pub const NONE: UserPlanes = UserPlanes {
        planes: [[0.0; 4]; MAX_CLIP_PLANES],
        len: 0,
    };

    /// The planes `planes` (at most [`MAX_CLIP_PLANES`]; more are ignored).
    pub fn new(planes: &[[f32; 4]]) -> UserPlanes {
        let mut out = UserPlanes::NONE;
        for p in planes.iter().take(MAX_CLIP_PLANES) {
            out.planes[out.len] = *p;
            out.len += 1;
        }
        out
    }

    /// Whether there is no plane.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The planes, in order.
    #[inline]
    pub fn planes(&self) -> &[[f32; 4]] {
        &self.planes[..self.len]
    }

    /// p · v for plane `k`.
    #[inline]
    pub fn distance(&self, k: usize, v: &[f32; 4]) -> f32 {
        let p = &self.planes[k];
        p[0] * v[0] + p[1] * v[1] + p[2] * v[2] + p[3] * v[3]
    }

    /// Whether clip position `v` is on the kept side of every plane.
    #[inline]
    pub fn inside(&self, v: &[f32; 4]) -> bool {
        (0..self.len).all(|k| self.distance(k, v) >= 0.0)
    }
}

/// [`clip_triangle`], then the user clip planes `user`: the convex
/// polygon left (0 or 3.. vertices) in `out` (`next` is a spare buffer,
/// kept by the caller so that clipping allocates nothing in steady
/// state). Each plane's cut is
/// parametrised from the edge's inside end, as the view volume's is, so
/// that two triangles sharing an edge cut it at the same point.
pub fn clip_triangle_with(
    tri: &[ClipVertex; 3],
    user: &UserPlanes,
    nvary: usize,
    out: &mut Vec<ClipVertex>,
    next: &mut Vec<ClipVertex>,
) {
    clip_triangle(tri, nvary, out);
    if user.is_empty() || out.len() < 3 {
        return;
    }
    for k in 0..user.len {
        if out.iter().all(|v| user.distance(k, &v.position) >= 0.0) {
            continue;
        }
        // Reuse the caller's buffer as the source, a local one as the
        // destination; the result goes back into `out`.
        next.clear();
        let n = out.len();
        for i in 0..n {
            let (a, b) = (&out[i], &out[(i + 1) % n]);
            let (da, db) = (user.distance(k, &a.position), user.distance(k, &b.position));
            if da >= 0.0 {
                next.push(*a);
                if db < 0.0 {
                    next.push(lerp_vertex(a, b, da / (da - db), nvary));
                }
            } else if db >= 0.0 {
                next.push(lerp_vertex(b, a, db / (db - da), nvary));
            }
        }
        std::mem::swap(out, next);
        if out.len() < 3 {
            out.clear();
            return;
        }
    }
}

/// The point a fraction `t` of the way from `from` to `to`, position and
/// the first `nvary` varyings.
#[inline]
fn lerp_vertex(from: &ClipVertex, to: &ClipVertex, t: f32, nvary: usize) -> ClipVertex {
    let mut out = *from;
    for k in 0..4 {
        out.position[k] = from.position[k] + t * (to.position[k] - from.position[k]);
    }
    for k in 0..nvary.min(MAX_VARYINGS) {
        out.varyings[k] = from.varyings[k] + t * (to.varyings[k] - from.varyings[k]);
    }
    out
}

/// One Sutherland–Hodgman step: `poly` clipped to plane `p`, the vertices
/// handed in order to `put` (index, vertex); returns how many. At most
/// twice `poly.len()`.
#[inline]
fn clip_plane(
    p: usize,
    poly: &[ClipVertex],
    nvary: usize,
    mut put: impl FnMut(usize, ClipVertex),
) -> usize {
    let mut n = 0;
    for i in 0..poly.len() {
        let a = &poly[i];
        let b = &poly[(i + 1) % poly.len()];
        let da = distance(p, &a.position);
        let db = distance(p, &b.position);
        if da >= 0.0 {
            put(n, *a);
            n += 1;
            if db < 0.0 {
                put(n, intersect(p, a, b, nvary));
                n += 1;
            }
        } else if db >= 0.0 {
            put(n, intersect(p, b, a, nvary));
            n += 1;
        }
    }
    n
}

/// [`clip_triangle`]'s steps in growable buffers, for a polygon that
/// outgrows the fixed ones.
#[cold]
fn clip_growable(tri: &[ClipVertex; 3], any: u8, nvary: usize, out: &mut Vec<ClipVertex>) {
    let mut poly: Vec<ClipVertex> = tri.to_vec();
    let mut next: Vec<ClipVertex> = Vec::new();
    for p in 0..6 {
        if any & (1 << p) == 0 {
            continue;
        }
        next.clear();
        clip_plane(p, &poly, nvary, |_, v| next.push(v));
        std::mem::swap(&mut poly, &mut next);
        if poly.len() < 3 {
            return;
        }
    }
    if poly.iter().all(|v| v.position[3] > 0.0) {
        out.extend_from_slice(&poly);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f32, y: f32, z: f32, w: f32) -> ClipVertex {
        ClipVertex {
            position: [x, y, z, w],
            varyings: [0.0; MAX_VARYINGS],
        }
    }

    #[test]
    fn inside_triangle_is_unchanged() {
        let tri = [
            v(0.0, 0.0, 0.0, 1.0),
            v(0.5, 0.0, 0.0, 1.0),
            v(0.0, 0.5, 0.0, 1.0),
        ];
        let mut out = Vec::new();
        clip_triangle(&tri, 0, &mut out);
        assert_eq!(out.len(), 3);
    }

    #[test]
    fn triangle_behind_the_eye_is_dropped() {
        let tri = [
            v(0.0, 0.0, 0.0, -1.0),
            v(0.5, 0.0, 0.0, -1.0),
            v(0.0, 0.5, 0.0, -1.0),
        ];
        let mut out = Vec::new();
        clip_triangle(&tri, 0, &mut out);
        assert!(out.is_empty());
    }

    #[test]
    fn near_plane_crossing_keeps_w_positive() {
        // One vertex behind the eye (w < 0), two in front.
        let tri = [
            v(0.0, 0.0, -3.0, -1.0),
            v(0.5, 0.0, 0.5, 1.0),
            v(-0.5, 0.3, 0.5, 1.0),
        ];
        let mut out = Vec::new();
        clip_triangle(&tri, 0, &mut out);
        assert!(out.len() >= 3);
        for p in &out {
            let [x, y, z, w] = p.position;
            assert!(w > 0.0);
            assert!(x.abs() <= w && y.abs() <= w && z.abs() <= w * (1.0 + 1e-6));
        }
    }

    #[test]
    fn non_finite_and_degenerate_are_dropped() {
        let mut out = Vec::new();
        clip_triangle(
            &[
                v(f32::NAN, 0.0, 0.0, 1.0),
                v(0.5, 0.0, 0.0, 1.0),
                v(0.0, 0.5, 0.0, 1.0),
            ],
            0,
            &mut out,
        );
        assert!(out.is_empty());
        clip_triangle(
            &[
                v(0.0, 0.0, 0.0, 0.0),
                v(0.0, 0.0, 0.0, 0.0),
                v(0.0, 0.0, 0.0, 0.0),
            ],
            0,
            &mut out,
        );
        assert!(out.is_empty());
        clip_triangle(
            &[
                v(1e30, 0.0, 0.0, 1.0),
                v(-1e30, 1e30, 0.0, 1.0),
                v(0.0, -1e30, 0.0, 1.0),
            ],
            0,
            &mut out,
        );
        for p in &out {
            assert!(p.position.iter().all(|c| c.is_finite()));
        }
    }

    /// GL 1.5 §2.11: a triangle cut by the oblique plane x + 2y − 0.5 ≥ 0
    /// (in clip space, w = 1): the polygon left is the triangle's part on
    /// the plane's side, its new vertices on the plane where the edges
    /// cross it (the exact points (0.5, 0) on the bottom edge and (0, 0.25)
    /// on the left one), with the varyings interpolated there; every kept
    /// vertex has p · v ≥ 0.
    #[test]
    fn oblique_user_plane_cuts_at_the_exact_points() {
        let mut tri = [
            v(0.0, 0.0, 0.0, 1.0),
            v(1.0, 0.0, 0.0, 1.0),
            v(0.0, 1.0, 0.0, 1.0),
        ];
        // Varying 0 = x, varying 1 = y: the cut points carry their position.
        for t in tri.iter_mut() {
            t.varyings[0] = t.position[0];
            t.varyings[1] = t.position[1];
        }
        let user = UserPlanes::new(&[[1.0, 2.0, 0.0, -0.5]]);
        let (mut out, mut spare) = (Vec::new(), Vec::new());
        clip_triangle_with(&tri, &user, 2, &mut out, &mut spare);
        // Kept: (1, 0) and (0, 1); cut: (0.5, 0) on the bottom edge and
        // (0, 0.25) on the left edge. Four vertices, in the winding.
        let got: Vec<[f32; 2]> = out.iter().map(|v| [v.position[0], v.position[1]]).collect();
        let want = [[0.5, 0.0], [1.0, 0.0], [0.0, 1.0], [0.0, 0.25]];
        assert_eq!(got.len(), 4, "{got:?}");
        // The cycle may start anywhere: rotate to the first wanted point.
        let start = got
            .iter()
            .position(|p| (p[0] - 0.5).abs() < 1e-6 && p[1].abs() < 1e-6)
            .expect("the bottom cut");
        for (k, w) in want.iter().enumerate() {
            let p = got[(start + k) % 4];
            assert!(
                (p[0] - w[0]).abs() < 1e-6 && (p[1] - w[1]).abs() < 1e-6,
                "{got:?}"
            );
        }
        for v in &out {
            assert!(user.distance(0, &v.position) >= -1e-6);
            assert_eq!(v.varyings[0], v.position[0]);
            assert_eq!(v.varyings[1], v.position[1]);
        }
        // All outside: nothing; all inside: unchanged; no planes: unchanged.
        let away = UserPlanes::new(&[[-1.0, -1.0, 0.0, -2.0]]);
        clip_triangle_with(&tri, &away, 2, &mut out, &mut spare);
        assert!(out.is_empty());
        clip_triangle_with(
            &tri,
            &UserPlanes::new(&[[1.0, 1.0, 0.0, 1.0]]),
            2,
            &mut out,
            &mut spare,
        );
        assert_eq!(out.len(), 3);
        clip_triangle_with(&tri, &UserPlanes::NONE, 2, &mut out, &mut spare);
        assert_eq!(out.as_slice(), &tri);
    }

    /// Six user planes together cut a triangle that covers the view volume
    /// (clipped to its square first) to the regular hexagon of apothem 1/2
    /// they bound: six vertices, each on two planes.
    #[test]
    fn six_user_planes_make_a_hexagon() {
        let tri = [
            v(-40.0, -40.0, 0.0, 5.0),
            v(40.0, -40.0, 0.0, 5.0),
            v(0.0, 40.0, 0.0, 5.0),
        ];
        let planes: Vec<[f32; 4]> = (0..6)
            .map(|k| {
                let a = std::f32::consts::TAU * k as f32 / 6.0;
                [-a.cos(), -a.sin(), 0.0, 0.5]
            })
            .collect();
        let user = UserPlanes::new(&planes);
        let (mut out, mut spare) = (Vec::new(), Vec::new());
        clip_triangle_with(&tri, &user, 0, &mut out, &mut spare);
        assert_eq!(out.len(), 6);
        for v in &out {
            let on = (0..6)
                .filter(|&k| user.distance(k, &v.position).abs() < 1e-4)
                .count();
            assert_eq!(on, 2, "{:?}", v.position);
            assert!((0..6).all(|k| user.distance(k, &v.position) > -1e-4));
        }
    }
}
