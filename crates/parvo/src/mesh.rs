//! Mesh utilities: the per-vertex tangent frame that bump units need
//! ([`crate::pipeline::bump`], [`crate::pipeline::VertexInput::tangent`])
//! for indexed triangle meshes, such as those loaded from OBJ files.

/// The per-vertex tangents of an indexed triangle mesh: for each vertex
/// (x, y, z, w), a unit tangent along increasing s orthogonal to the
/// vertex's normal, and the handedness w = ±1: the bitangent
/// w·(n × t) points along increasing t.
///
/// The standard construction (as in Lengyel's "Computing tangent space
/// basis vectors for an arbitrary mesh"): for each triangle (i0, i1, i2)
/// with edges e1 = p1 − p0, e2 = p2 − p0 and texture-coordinate
/// differences (Δs1, Δt1), (Δs2, Δt2), the surface derivatives
///
/// ```text
/// ∂P/∂s = (Δt2·e1 − Δt1·e2) / d,   ∂P/∂t = (Δs1·e2 − Δs2·e1) / d,
/// d = Δs1·Δt2 − Δs2·Δt1
/// ```
///
/// are added to each of its vertices' sums; each vertex's ∂P/∂s sum is
/// then made orthogonal to its normal (Gram–Schmidt: t − n(n·t), with n
/// normalized) and normalized, and w is the sign of (n × t)·Σ∂P/∂t (−1
/// for mirrored texture coordinates).
///
/// Degenerate input never gives a NaN: a triangle whose texture
/// coordinates have no area (|d| below 10⁻²⁰ of their size, or not
/// finite), or whose positions are not finite, adds nothing; a vertex left
/// without a tangent (or whose tangent is parallel to its normal) gets an
/// arbitrary unit vector orthogonal to its normal, w = 1; a zero normal
/// takes the tangent as it is (or the x axis). Indices past the vertices
/// are skipped, as is a final incomplete triangle.
///
/// The tangents are unit length, so a height-map bump unit's scale
/// (GL_BUMP_SCALE_PARVO) is then a height in units of s; scale each
/// tangent by |∂P/∂s| to make it a height in object units.
///
/// `positions`, `normals` and `uvs` are per vertex (the shortest of them
/// decides how many vertices there are); `indices` lists the triangles.
pub fn tangents(
    positions: &[[f32; 3]],
    normals: &[[f32; 3]],
    uvs: &[[f32; 2]],
    indices: &[u32],
) -> Vec<[f32; 4]> {
    let n = positions.len().min(normals.len()).min(uvs.len());
    let mut ds = vec![[0.0f64; 3]; n];
    let mut dt = vec![[0.0f64; 3]; n];
    for tri in indices.chunks_exact(3) {
        let [a, b, c] = [tri[0] as usize, tri[1] as usize, tri[2] as usize];
        if a >= n || b >= n || c >= n {
            continue;
        }
        let p = |i: usize| positions[i].map(f64::from);
        let uv = |i: usize| uvs[i].map(f64::from);
        let (p0, p1, p2) = (p(a), p(b), p(c));
        let (w0, w1, w2) = (uv(a), uv(b), uv(c));
        let e1 = sub(p1, p0);
        let e2 = sub(p2, p0);
        let (s1, t1) = (w1[0] - w0[0], w1[1] - w0[1]);
        let (s2, t2) = (w2[0] - w0[0], w2[1] - w0[1]);
        let d = s1 * t2 - s2 * t1;
        let size = (s1.abs() + t1.abs()) * (s2.abs() + t2.abs());
        if d.abs() <= 1e-20 * size || !d.is_finite() {
            continue;
        }
        let sdir = scale(sub(scale(e1, t2), scale(e2, t1)), 1.0 / d);
        let tdir = scale(sub(scale(e2, s1), scale(e1, s2)), 1.0 / d);
        if !sdir.iter().chain(&tdir).all(|x| x.is_finite()) {
            continue;
        }
        for i in [a, b, c] {
            ds[i] = add(ds[i], sdir);
            dt[i] = add(dt[i], tdir);
        }
    }
    (0..n)
        .map(|i| {
            let nrm = unit(normals[i].map(f64::from)).unwrap_or([0.0; 3]);
            let t = sub(ds[i], scale(nrm, dot(nrm, ds[i])));
            // Less than 10⁻⁶ of the sum left after Gram–Schmidt: the
            // tangent is along the normal, its direction only rounding.
            let along_normal = dot(t, t).sqrt() <= 1e-6 * dot(ds[i], ds[i]).sqrt();
            match unit(t).filter(|_| !along_normal) {
                Some(t) => {
                    let w = if dot(cross(nrm, t), dt[i]) < 0.0 {
                        -1.0
                    } else {
                        1.0
                    };
                    [t[0] as f32, t[1] as f32, t[2] as f32, w]
                }
                None => {
                    let t = any_orthogonal(nrm);
                    [t[0] as f32, t[1] as f32, t[2] as f32, 1.0]
                }
            }
        })
        .collect()
}

/// A unit vector orthogonal to unit (or zero) `n`: `n` crossed with the
/// axis it is least along, or the x axis for a zero `n`.
fn any_orthogonal(n: [f64; 3]) -> [f64; 3] {
    let a = n.map(f64::abs);
    let axis = if a[0] <= a[1] && a[0] <= a[2] {
        [1.0, 0.0, 0.0]
    } else if a[1] <= a[2] {
        [0.0, 1.0, 0.0]
    } else {
        [0.0, 0.0, 1.0]
    };
    unit(cross(axis, n)).unwrap_or([1.0, 0.0, 0.0])
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn scale(a: [f64; 3], k: f64) -> [f64; 3] {
    [a[0] * k, a[1] * k, a[2] * k]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `v` at unit length, `None` when its length is zero or not finite.
fn unit(v: [f64; 3]) -> Option<[f64; 3]> {
    let len = dot(v, v).sqrt();
    (len > 1e-30 && len.is_finite()).then(|| scale(v, 1.0 / len))
}
