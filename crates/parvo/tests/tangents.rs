//! `parvo::mesh::tangents`, the per-vertex tangent frame of an indexed
//! triangle mesh (Lengyel, "Computing tangent space basis vectors for an
//! arbitrary mesh", 2001: per-triangle ∂P/∂s, ∂P/∂t accumulated per
//! vertex, Gram–Schmidt against the normal, handedness from the
//! bitangent's side), against analytic frames: a plane, a sphere; mirrored
//! texture coordinates; degenerate triangles.

use parvo::mesh::tangents;
use std::f64::consts::{PI, TAU};

fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn xyz(t: [f32; 4]) -> [f32; 3] {
    [t[0], t[1], t[2]]
}

/// Every tangent is finite, unit length, orthogonal to its (non-zero)
/// normal, with w = ±1.
fn check_frame(t: &[[f32; 4]], normals: &[[f32; 3]]) {
    for (t, n) in t.iter().zip(normals) {
        assert!(t.iter().all(|x| x.is_finite()), "{t:?}");
        assert!((dot(xyz(*t), xyz(*t)) - 1.0).abs() < 1e-5, "{t:?}");
        assert!(t[3] == 1.0 || t[3] == -1.0, "{t:?}");
        let nn = dot(*n, *n);
        if nn > 0.0 && nn.is_finite() {
            assert!(dot(xyz(*t), *n).abs() < 1e-5 * nn.sqrt(), "{t:?} {n:?}");
        }
    }
}

/// Positions, normals, texture coordinates, triangle indices.
type Mesh = (Vec<[f32; 3]>, Vec<[f32; 3]>, Vec<[f32; 2]>, Vec<u32>);

/// An n x n grid of quads (two triangles each) over positions `p(i, j)`
/// and texture coordinates `uv(i, j)` for i, j in 0..=n.
fn grid(
    n: u32,
    p: impl Fn(u32, u32) -> [f32; 3],
    normal: impl Fn(u32, u32) -> [f32; 3],
    uv: impl Fn(u32, u32) -> [f32; 2],
) -> Mesh {
    let (mut ps, mut ns, mut uvs, mut idx) = (vec![], vec![], vec![], vec![]);
    for j in 0..=n {
        for i in 0..=n {
            ps.push(p(i, j));
            ns.push(normal(i, j));
            uvs.push(uv(i, j));
        }
    }
    let at = |i: u32, j: u32| j * (n + 1) + i;
    for j in 0..n {
        for i in 0..n {
            idx.extend([at(i, j), at(i + 1, j), at(i + 1, j + 1)]);
            idx.extend([at(i, j), at(i + 1, j + 1), at(i, j + 1)]);
        }
    }
    (ps, ns, uvs, idx)
}

/// A plane z = 0 with (s, t) = (x, y)/3 has T = x̂, w = 1 at every
/// vertex (∂P/∂s = (3, 0, 0), normalized); turned in its plane, T turns
/// with it; with t = −y/3 the frame is mirrored (w = −1).
#[test]
fn plane() {
    for (angle, flip) in [
        (0.0f64, 1.0f32),
        (0.7, 1.0),
        (2.5, 1.0),
        (0.0, -1.0),
        (1.1, -1.0),
    ] {
        let (c, s) = (angle.cos() as f32, angle.sin() as f32);
        let (ps, ns, uvs, idx) = grid(
            4,
            |i, j| [i as f32 - 2.0, j as f32 * 0.5, 0.0],
            |_, _| [0.0, 0.0, 1.0],
            |i, j| {
                let (x, y) = (i as f32 - 2.0, j as f32 * 0.5);
                // (s, t) of the point turned by −angle: s grows along
                // (cos a, sin a).
                [(c * x + s * y) / 3.0, flip * (-s * x + c * y) / 3.0]
            },
        );
        let t = tangents(&ps, &ns, &uvs, &idx);
        check_frame(&t, &ns);
        for t in &t {
            assert!(
                (t[0] - c).abs() < 1e-5 && (t[1] - s).abs() < 1e-5,
                "{angle}: {t:?}"
            );
            assert_eq!(t[3], flip, "{angle}");
        }
    }
}

/// A UV sphere (s = longitude / 2π, t = latitude from the south pole / π,
/// a seam of duplicated vertices): the computed tangents against the
/// analytic ∂P/∂s direction (−sin u, cos u, 0), w = 1 (n × T̂ is ∂P/∂t's
/// direction), within 0.4° away from the poles and the seam, 1.5° in the
/// two rows next to each pole, 4° on the seam (measured: 0.37°, 1.23°,
/// 3.72° at 48 x 24).
#[test]
fn sphere_matches_the_analytic_frame() {
    let (slices, stacks) = (48u32, 24u32);
    let point = |i: u32, j: u32| {
        let u = TAU * i as f64 / slices as f64;
        let v = PI * j as f64 / stacks as f64 - PI / 2.0;
        [v.cos() * u.cos(), v.cos() * u.sin(), v.sin()]
    };
    let (mut ps, mut ns, mut uvs, mut idx) = (vec![], vec![], vec![], vec![]);
    for j in 0..=stacks {
        for i in 0..=slices {
            let p = point(i, j).map(|c| c as f32);
            ps.push(p.map(|c| 1.5 * c));
            ns.push(p);
            uvs.push([i as f32 / slices as f32, j as f32 / stacks as f32]);
        }
    }
    let at = |i: u32, j: u32| j * (slices + 1) + i;
    for j in 0..stacks {
        for i in 0..slices {
            idx.extend([at(i, j), at(i + 1, j), at(i + 1, j + 1)]);
            idx.extend([at(i, j), at(i + 1, j + 1), at(i, j + 1)]);
        }
    }
    let t = tangents(&ps, &ns, &uvs, &idx);
    check_frame(&t, &ns);
    let mut worst = 0.0f64;
    for j in 1..stacks {
        for i in 0..=slices {
            let k = at(i, j) as usize;
            let u = TAU * i as f64 / slices as f64;
            let want = [-u.sin(), u.cos(), 0.0];
            let got = t[k];
            let cos = got[0] as f64 * want[0] + got[1] as f64 * want[1];
            let angle = cos.clamp(-1.0, 1.0).acos().to_degrees();
            // A seam vertex has triangles on one side only, and rows next
            // to the poles triangles with a degenerate edge: the
            // one-sided differences lean further from the derivative.
            let seam = i == 0 || i == slices;
            let near_pole = j <= 2 || j >= stacks - 2;
            let bound = match (seam, near_pole) {
                (true, _) => 4.0,
                (false, true) => 1.5,
                (false, false) => 0.4,
            };
            assert!(angle < bound, "({i}, {j}): {angle}°");
            assert_eq!(got[3], 1.0, "({i}, {j})");
            worst = worst.max(angle);
        }
    }
    assert!(worst < 4.0);
}

/// Mirrored texture coordinates (a model whose left half reuses the right
/// half's texture, s running backwards): T points along −x there and the
/// handedness is −1; on the other half +1. Shared seam vertices are split,
/// as mirrored meshes split them.
#[test]
fn mirrored_uvs_have_handedness_minus_one() {
    let (ps, ns, uvs, idx) = grid(
        6,
        |i, j| [i as f32 - 3.0, j as f32, 0.0],
        |_, _| [0.0, 0.0, 1.0],
        |i, j| [(i as f32 - 3.0).abs() / 3.0, j as f32 / 6.0],
    );
    // Split the grid at x = 0 into two halves so no vertex is shared.
    let t_right = {
        let keep: Vec<u32> = idx
            .chunks(3)
            .filter(|tri| tri.iter().all(|&k| ps[k as usize][0] >= 0.0))
            .flatten()
            .copied()
            .collect();
        tangents(&ps, &ns, &uvs, &keep)
    };
    let t_left = {
        let keep: Vec<u32> = idx
            .chunks(3)
            .filter(|tri| tri.iter().all(|&k| ps[k as usize][0] <= 0.0))
            .flatten()
            .copied()
            .collect();
        tangents(&ps, &ns, &uvs, &keep)
    };
    for (k, p) in ps.iter().enumerate() {
        if p[0] > 0.0 {
            assert_eq!(t_right[k], [1.0, 0.0, 0.0, 1.0], "{p:?}");
        }
        if p[0] < 0.0 {
            assert_eq!(t_left[k], [-1.0, 0.0, 0.0, -1.0], "{p:?}");
        }
    }
    check_frame(&t_left, &ns);
}

/// Degenerate input gives no NaN: triangles whose texture coordinates
/// have no area (all three the same, or collinear), positions that
/// coincide or are not finite, zero and NaN normals, indices past the
/// vertices and a final incomplete triangle. Vertices left without a
/// tangent get a unit vector orthogonal to their normal.
#[test]
fn degenerate_triangles_give_no_nan() {
    let nan = f32::NAN;
    let ps = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [1.0, 1.0, 0.0],
        [nan, 0.0, 1.0],
        [2.0, 2.0, 2.0],
        [2.0, 2.0, 2.0],
        [1e30, -1e30, 0.0],
    ];
    let ns = vec![
        [0.0, 0.0, 1.0],
        [0.0, 0.0, 1.0],
        [0.0, 0.0, 0.0],
        [nan, 0.0, 1.0],
        [0.0, 1.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 0.0, 2.0],
        [0.0, 0.0, 1.0],
    ];
    let uvs = vec![
        [0.5, 0.5],
        [0.5, 0.5],
        [0.5, 0.5],
        [0.0, 0.0],
        [1.0, 0.0],
        [0.0, 1.0],
        [0.3, 0.3],
        [0.6, 0.6],
    ];
    let idx = vec![
        0, 1, 2, // zero-area texture coordinates
        3, 6, 7, // collinear texture coordinates
        3, 4, 5, // a NaN position
        5, 6, 3, // coinciding positions
        0, 1, 99, // past the end
        7, 1, 2, // huge positions
        0, 1, // incomplete
    ];
    let t = tangents(&ps, &ns, &uvs, &idx);
    assert_eq!(t.len(), ps.len());
    check_frame(&t, &ns);
    // Only empty slices.
    assert!(tangents(&[], &[], &[], &[]).is_empty());
    assert_eq!(tangents(&ps, &ns[..3], &uvs, &idx).len(), 3);
}
