//! Evaluators through the Rust API (GL 1.5 §5.1), observed through the
//! feedback buffer (§5.3) with identity transforms and a 100 x 100
//! viewport (window x = 50 (x + 1), y = 50 (y + 1), z = (z + 1) / 2):
//! Bernstein evaluation against the closed form at the domain's ends and
//! inside, the colour and texture maps, the current values left alone,
//! glEvalMesh against glEvalCoord at the grid points, the grid's exact end,
//! GL_AUTO_NORMAL on known surfaces, glGetMap, and the errors.

use parvo::pipeline::Primitive;
use parvo_gl::{
    Cap, Context, EvalCap, FeedbackType, GlError, LightModelParam, MapQuery, MapTarget, MeshMode,
    RenderMode, MAX_EVAL_ORDER,
};

fn context() -> Context {
    let mut gl = Context::new(100, 100).unwrap();
    gl.feedback_buffer(1 << 16, FeedbackType::D3ColorTexture)
        .unwrap();
    gl
}

/// The feedback of `f`'s commands.
fn feedback(gl: &mut Context, f: impl FnOnce(&mut Context)) -> Vec<f32> {
    gl.render_mode(RenderMode::Feedback).unwrap();
    f(gl);
    let n = gl.render_mode(RenderMode::Render).unwrap();
    assert!(n >= 0);
    gl.feedback_data().to_vec()
}

/// The vertices (11 values each) of a feedback made only of points.
fn points(d: &[f32]) -> Vec<[f32; 11]> {
    d.chunks_exact(12)
        .map(|c| {
            assert_eq!(c[0], 0x0701 as f32);
            std::array::from_fn(|k| c[k + 1])
        })
        .collect()
}

fn bernstein(n: usize, i: usize, t: f64) -> f64 {
    let binom = (0..i).fold(1.0, |b, k| b * (n - k) as f64 / (k + 1) as f64);
    binom * t.powi(i as i32) * (1.0 - t).powi((n - i) as i32)
}

fn close(a: f32, b: f64, what: &str) {
    assert!((a as f64 - b).abs() < 2e-5, "{what}: {a} vs {b}");
}

/// GL 1.5 §5.1, equation 5.1: a cubic over [2, 4] at u = 2, 4 and inside,
/// against Σ B_i^3(u') R_i; the colour and texture maps likewise; the
/// current colour and texture coordinates are not changed.
#[test]
fn bernstein_against_the_closed_form() {
    let mut gl = context();
    let ctrl: [[f32; 3]; 4] = [
        [-0.8, -0.6, 0.0],
        [-0.2, 0.9, 0.5],
        [0.4, -0.7, -0.5],
        [0.9, 0.3, 0.25],
    ];
    let flat: Vec<f32> = ctrl.iter().flatten().copied().collect();
    gl.map1(MapTarget::Vertex3, 2.0, 4.0, 3, 4, &flat).unwrap();
    let colors = [0.0, 0.2, 1.0, 1.0, 1.0, 0.6, 0.0, 0.5];
    gl.map1(MapTarget::Color4, 2.0, 4.0, 4, 2, &colors).unwrap();
    gl.map1(
        MapTarget::TexCoord2,
        2.0,
        4.0,
        2,
        3,
        &[0.0, 1.0, 0.5, 0.0, 1.0, 1.0],
    )
    .unwrap();
    for t in [MapTarget::Vertex3, MapTarget::Color4, MapTarget::TexCoord2] {
        gl.enable(Cap::Eval(EvalCap::Map1(t))).unwrap();
    }
    gl.color4f(0.1, 0.2, 0.3, 0.4);
    gl.tex_coord4f(0.7, 0.7, 0.7, 0.7);
    let us = [2.0f32, 2.5, 3.0, 3.3, 4.0];
    let d = feedback(&mut gl, |gl| {
        gl.begin(Primitive::Points).unwrap();
        for &u in &us {
            gl.eval_coord1(u);
        }
        gl.end().unwrap();
    });
    let got = points(&d);
    assert_eq!(got.len(), us.len());
    for (v, &u) in got.iter().zip(&us) {
        let t = (u as f64 - 2.0) / 2.0;
        let p = |c: usize| {
            (0..4)
                .map(|i| bernstein(3, i, t) * ctrl[i][c] as f64)
                .sum::<f64>()
        };
        close(v[0], 50.0 * (p(0) + 1.0), "x");
        close(v[1], 50.0 * (p(1) + 1.0), "y");
        close(v[2], (p(2) + 1.0) / 2.0, "z");
        for c in 0..4 {
            close(
                v[3 + c],
                (1.0 - t) * colors[c] as f64 + t * colors[4 + c] as f64,
                "rgba",
            );
        }
        let s = [0.0, 0.5, 1.0];
        let tt = [1.0, 0.0, 1.0];
        let q = |w: &[f64; 3]| (0..3).map(|i| bernstein(2, i, t) * w[i]).sum::<f64>();
        close(v[7], q(&s), "s");
        close(v[8], q(&tt), "t");
        assert_eq!([v[9], v[10]], [0.0, 1.0]);
    }
    // The ends are the end control points, exactly.
    assert_eq!(
        [got[0][0], got[0][1]],
        [50.0 * (1.0 - 0.8), 50.0 * (1.0 - 0.6)]
    );
    assert_eq!(gl.state().color, [0.1, 0.2, 0.3, 0.4]);
    assert_eq!(gl.state().units[0].texcoord, [0.7; 4]);
    // Without a vertex map no vertex is made.
    gl.disable(Cap::Eval(EvalCap::Map1(MapTarget::Vertex3)))
        .unwrap();
    let d = feedback(&mut gl, |gl| {
        gl.begin(Primitive::Points).unwrap();
        gl.eval_coord1(3.0);
        gl.end().unwrap();
    });
    assert!(d.is_empty());
}

/// GL 1.5 §5.1: GL_MAP1_VERTEX_4 wins over _3, and a rational point is
/// divided by its w.
#[test]
fn vertex_4_wins_and_divides() {
    let mut gl = context();
    gl.map1(MapTarget::Vertex3, 0.0, 1.0, 3, 1, &[0.9, 0.9, 0.9])
        .unwrap();
    gl.map1(
        MapTarget::Vertex4,
        0.0,
        1.0,
        4,
        2,
        &[0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 0.0, 4.0],
    )
    .unwrap();
    gl.enable(Cap::Eval(EvalCap::Map1(MapTarget::Vertex3)))
        .unwrap();
    gl.enable(Cap::Eval(EvalCap::Map1(MapTarget::Vertex4)))
        .unwrap();
    let d = feedback(&mut gl, |gl| {
        gl.begin(Primitive::Points).unwrap();
        gl.eval_coord1(0.5);
        gl.end().unwrap();
    });
    // (1, 1, 0, 2.5) → (0.4, 0.4, 0).
    let v = points(&d)[0];
    close(v[0], 70.0, "x");
    close(v[1], 70.0, "y");
}

/// GL 1.5 §5.1: glEvalMesh1 and glEvalMesh2 (GL_POINT) make the vertices
/// glEvalCoord makes at u1 + iΔu (v1 + jΔv), with u2 exactly at i = n; the
/// GL_FILL mesh's quad strips hold the same vertices.
#[test]
fn mesh_against_coords() {
    let mut gl = context();
    let ctrl: Vec<f32> = (0..4 * 3 * 3)
        .map(|k| ((k * 37 % 17) as f32 / 17.0) - 0.5)
        .collect();
    gl.map2(
        MapTarget::Vertex3,
        (-1.0, 2.0, 9, 4),
        (0.5, 1.5, 3, 3),
        &ctrl,
    )
    .unwrap();
    gl.map1(MapTarget::Vertex3, 0.1, 0.7, 3, 3, &ctrl[..9])
        .unwrap();
    gl.enable(Cap::Eval(EvalCap::Map2(MapTarget::Vertex3)))
        .unwrap();
    gl.enable(Cap::Eval(EvalCap::Map1(MapTarget::Vertex3)))
        .unwrap();
    gl.map_grid1(3, 0.1, 0.7).unwrap();
    let mesh = feedback(&mut gl, |gl| gl.eval_mesh1(MeshMode::Point, 0, 3).unwrap());
    let coords = feedback(&mut gl, |gl| {
        gl.begin(Primitive::Points).unwrap();
        for i in 0..3 {
            gl.eval_coord1((0.1f64 + i as f64 * (0.7f64 - 0.1) / 3.0) as f32);
        }
        gl.eval_coord1(0.7);
        gl.end().unwrap();
    });
    assert_eq!(mesh, coords);
    gl.map_grid2(5, -1.0, 2.0, 4, 0.5, 1.5).unwrap();
    let grid = |i: i32, j: i32| {
        let u = if i == 5 {
            2.0
        } else {
            (-1.0 + i as f64 * 3.0 / 5.0) as f32
        };
        let v = if j == 4 {
            1.5
        } else {
            (0.5 + j as f64 * 1.0 / 4.0) as f32
        };
        (u, v)
    };
    let mesh = feedback(&mut gl, |gl| {
        gl.eval_mesh2(MeshMode::Point, 1, 5, 0, 4).unwrap()
    });
    let coords = feedback(&mut gl, |gl| {
        gl.begin(Primitive::Points).unwrap();
        for j in 0..=4 {
            for i in 1..=5 {
                let (u, v) = grid(i, j);
                gl.eval_coord2(u, v);
            }
        }
        gl.end().unwrap();
    });
    assert_eq!(mesh, coords);
    assert_eq!(points(&mesh).len(), 25);
    // GL_FILL: per j, a quad strip of (i, j), (i, j + 1).
    let fill = feedback(&mut gl, |gl| {
        gl.eval_mesh2(MeshMode::Fill, 0, 1, 0, 1).unwrap()
    });
    let strip = feedback(&mut gl, |gl| {
        gl.begin(Primitive::QuadStrip).unwrap();
        for i in 0..=1 {
            for j in 0..=1 {
                let (u, v) = grid(i, j);
                gl.eval_coord2(u, v);
            }
        }
        gl.end().unwrap();
    });
    assert_eq!(fill, strip);
    assert!(!fill.is_empty());
    // GL_LINE: strips of constant v, then of constant u: 2 + 2 strips of
    // one segment each for a 1 x 1 mesh.
    let lines = feedback(&mut gl, |gl| {
        gl.eval_mesh2(MeshMode::Line, 0, 1, 0, 1).unwrap()
    });
    assert_eq!(lines.len(), 4 * (1 + 2 * 11));
}

/// GL 1.5 §5.1: with GL_AUTO_NORMAL the normal is ∂p/∂u × ∂p/∂v,
/// normalized: on the plane z = x (diffuse 0.8, light along +z, no
/// ambient) the lit colour is 0.8 n_z = 0.8 / √2 everywhere, the same for
/// the plane's rational form with w = 2, and its opposite (clamped to 0)
/// with the u domain reversed.
#[test]
fn auto_normal_on_a_plane() {
    let mut gl = context();
    gl.enable(Cap::Lighting).unwrap();
    gl.enable(Cap::Light(0)).unwrap();
    gl.light_model(LightModelParam::Ambient([0.0; 4])).unwrap();
    gl.enable(Cap::Eval(EvalCap::AutoNormal)).unwrap();
    // Control points (x, y, x) on a 2 x 2 grid, u along x, v along y.
    let plane = [
        -0.5, -0.5, -0.5, -0.5, 0.5, -0.5, 0.5, -0.5, 0.5, 0.5, 0.5, 0.5,
    ];
    let rational: Vec<f32> = plane
        .chunks(3)
        .flat_map(|p| [2.0 * p[0], 2.0 * p[1], 2.0 * p[2], 2.0])
        .collect();
    let lit = |gl: &mut Context| -> Vec<f32> {
        let d = feedback(gl, |gl| {
            gl.begin(Primitive::Points).unwrap();
            for (u, v) in [(0.0, 0.0), (0.3, 0.8), (1.0, 1.0)] {
                gl.eval_coord2(u, v);
            }
            gl.end().unwrap();
        });
        points(&d).iter().map(|v| v[3]).collect()
    };
    let want = 0.8 / 2f64.sqrt();
    gl.map2(
        MapTarget::Vertex3,
        (0.0, 1.0, 6, 2),
        (0.0, 1.0, 3, 2),
        &plane,
    )
    .unwrap();
    gl.enable(Cap::Eval(EvalCap::Map2(MapTarget::Vertex3)))
        .unwrap();
    for r in lit(&mut gl) {
        close(r, want, "plane");
    }
    gl.map2(
        MapTarget::Vertex4,
        (0.0, 1.0, 8, 2),
        (0.0, 1.0, 4, 2),
        &rational,
    )
    .unwrap();
    gl.enable(Cap::Eval(EvalCap::Map2(MapTarget::Vertex4)))
        .unwrap();
    for r in lit(&mut gl) {
        close(r, want, "rational");
    }
    gl.disable(Cap::Eval(EvalCap::Map2(MapTarget::Vertex4)))
        .unwrap();
    gl.map2(
        MapTarget::Vertex3,
        (1.0, 0.0, 6, 2),
        (0.0, 1.0, 3, 2),
        &plane,
    )
    .unwrap();
    for r in lit(&mut gl) {
        assert_eq!(r, 0.0);
    }
    // Without GL_AUTO_NORMAL the current normal (0, 0, 1) is used.
    gl.disable(Cap::Eval(EvalCap::AutoNormal)).unwrap();
    for r in lit(&mut gl) {
        close(r, 0.8, "current normal");
    }
}

/// GL 1.5 §5.1, §6.1.8: glGetMap's control points (packed), orders and
/// domains, the initial maps, and the errors: orders outside
/// [1, GL_MAX_EVAL_ORDER], strides below k, u1 = u2, short data, texture
/// maps off unit 0, inside glBegin, glMapGrid's n ≤ 0, glEvalMesh1's
/// GL_FILL.
#[test]
fn get_map_and_errors() {
    let mut gl = context();
    assert_eq!(
        gl.get_map(false, MapTarget::Color4, MapQuery::Coeff),
        Ok(vec![1.0; 4])
    );
    assert_eq!(
        gl.get_map(true, MapTarget::Normal, MapQuery::Coeff),
        Ok(vec![0.0, 0.0, 1.0])
    );
    // Stride 5 over k = 3: the gaps are not kept.
    let data: Vec<f32> = (0..15).map(|k| k as f32).collect();
    gl.map1(MapTarget::Normal, 1.0, -1.0, 5, 3, &data).unwrap();
    assert_eq!(
        gl.get_map(false, MapTarget::Normal, MapQuery::Coeff),
        Ok(vec![0.0, 1.0, 2.0, 5.0, 6.0, 7.0, 10.0, 11.0, 12.0])
    );
    assert_eq!(
        gl.get_map(false, MapTarget::Normal, MapQuery::Order),
        Ok(vec![3.0])
    );
    assert_eq!(
        gl.get_map(false, MapTarget::Normal, MapQuery::Domain),
        Ok(vec![1.0, -1.0])
    );
    // 2D: point (i, j) at i·ustride + j·vstride, returned with j fastest.
    gl.map2(
        MapTarget::TexCoord1,
        (0.0, 1.0, 1, 2),
        (0.0, 2.0, 2, 3),
        &data,
    )
    .unwrap();
    assert_eq!(
        gl.get_map(true, MapTarget::TexCoord1, MapQuery::Coeff),
        Ok(vec![0.0, 2.0, 4.0, 1.0, 3.0, 5.0])
    );
    assert_eq!(
        gl.get_map(true, MapTarget::TexCoord1, MapQuery::Order),
        Ok(vec![2.0, 3.0])
    );
    let max = MAX_EVAL_ORDER as i32;
    let big = vec![0.0; 4 * MAX_EVAL_ORDER + 4];
    gl.map1(MapTarget::Vertex4, 0.0, 1.0, 4, max, &big).unwrap();
    for (stride, order, u2) in [
        (4, 0, 1.0),
        (4, max + 1, 1.0),
        (4, -1, 1.0),
        (3, 2, 1.0),
        (4, 2, 0.0),
    ] {
        assert_eq!(
            gl.map1(MapTarget::Vertex4, 0.0, u2, stride, order, &big),
            Err(GlError::InvalidValue),
            "{stride} {order} {u2}"
        );
    }
    assert_eq!(
        gl.map1(MapTarget::Vertex4, 0.0, 1.0, 4, 3, &big[..11]),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        gl.map2(MapTarget::Vertex3, (0.0, 1.0, 3, 2), (0.0, 1.0, 2, 2), &big),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        gl.map2(MapTarget::Vertex3, (0.0, 1.0, 3, 2), (1.0, 1.0, 6, 2), &big),
        Err(GlError::InvalidValue)
    );
    // The refused calls changed nothing.
    assert_eq!(
        gl.get_map(false, MapTarget::Vertex4, MapQuery::Order),
        Ok(vec![max as f64])
    );
    gl.active_texture(1).unwrap();
    assert_eq!(
        gl.map1(MapTarget::TexCoord2, 0.0, 1.0, 2, 1, &big),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(gl.map1(MapTarget::Color4, 0.0, 1.0, 4, 1, &big), Ok(()));
    gl.active_texture(0).unwrap();
    assert_eq!(gl.map_grid1(0, 0.0, 1.0), Err(GlError::InvalidValue));
    assert_eq!(
        gl.map_grid2(1, 0.0, 1.0, -2, 0.0, 1.0),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        gl.eval_mesh1(MeshMode::Fill, 0, 1),
        Err(GlError::InvalidEnum)
    );
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(
        gl.map1(MapTarget::Vertex3, 0.0, 1.0, 3, 1, &big),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        gl.eval_mesh2(MeshMode::Fill, 0, 1, 0, 1),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        gl.eval_mesh1(MeshMode::Line, 0, 1),
        Err(GlError::InvalidOperation)
    );
    // glEvalCoord and glEvalPoint are allowed inside glBegin.
    gl.eval_coord1(0.5);
    gl.eval_point2(0, 0);
    gl.end().unwrap();
}

/// GL 1.5 §5.1: of the enabled texture maps the one of most coordinates
/// is used (GL_MAP*_TEXTURE_COORD_4 over _3 over _2 over _1), a smaller
/// one filling the rest as glTexCoord does (t = r = 0, q = 1); the
/// GL_MAP1_NORMAL map lights the vertex; GL_MAP1_INDEX is accepted and
/// changes nothing in RGBA.
#[test]
fn texture_map_precedence_and_normal_map() {
    let mut gl = context();
    gl.map1(MapTarget::Vertex3, 0.0, 1.0, 3, 1, &[0.0, 0.0, 0.0])
        .unwrap();
    gl.map1(MapTarget::TexCoord1, 0.0, 1.0, 1, 2, &[0.0, 1.0])
        .unwrap();
    gl.map1(MapTarget::TexCoord3, 0.0, 1.0, 3, 1, &[0.1, 0.2, 0.3])
        .unwrap();
    gl.map1(MapTarget::Index, 0.0, 1.0, 1, 1, &[7.0]).unwrap();
    for t in [MapTarget::Vertex3, MapTarget::TexCoord1, MapTarget::Index] {
        gl.enable(Cap::Eval(EvalCap::Map1(t))).unwrap();
    }
    let one = |gl: &mut Context| {
        let d = feedback(gl, |gl| {
            gl.begin(Primitive::Points).unwrap();
            gl.eval_coord1(0.25);
            gl.end().unwrap();
        });
        points(&d)[0]
    };
    assert_eq!(&one(&mut gl)[7..], &[0.25, 0.0, 0.0, 1.0]);
    gl.enable(Cap::Eval(EvalCap::Map1(MapTarget::TexCoord3)))
        .unwrap();
    let v = one(&mut gl);
    assert_eq!(&v[7..], &[0.1, 0.2, 0.3, 1.0]);
    assert_eq!(&v[3..7], &[1.0; 4]);
    // Lit with the normal map's (0, 0, −1) facing away from the light: only
    // the scene ambient times the material's (0.2 · 0.2).
    gl.enable(Cap::Lighting).unwrap();
    gl.enable(Cap::Light(0)).unwrap();
    gl.map1(MapTarget::Normal, 0.0, 1.0, 3, 1, &[0.0, 0.0, -1.0])
        .unwrap();
    gl.enable(Cap::Eval(EvalCap::Map1(MapTarget::Normal)))
        .unwrap();
    close(one(&mut gl)[3], 0.04, "lit by the evaluated normal");
    gl.disable(Cap::Eval(EvalCap::Map1(MapTarget::Normal)))
        .unwrap();
    close(one(&mut gl)[3], 0.04 + 0.8, "lit by the current normal");
    assert_eq!(gl.state().normal, [0.0, 0.0, 1.0]);
}

/// GL 1.5 §5.1: meshes longer than parvo's batches (which keep a huge
/// glEvalMesh from holding all its vertices at once) give the primitives
/// of the spec's equivalent code: the same points, the same quads.
#[test]
fn long_meshes_are_the_spec_code() {
    let mut gl = Context::new(100, 100).unwrap();
    gl.feedback_buffer(1 << 21, FeedbackType::D2).unwrap();
    let plane = [
        -0.9, -0.9, 0.0, 0.9, -0.9, 0.0, -0.9, 0.9, 0.0, 0.9, 0.9, 0.0,
    ];
    gl.map2(
        MapTarget::Vertex3,
        (0.0, 1.0, 3, 2),
        (0.0, 1.0, 6, 2),
        &plane,
    )
    .unwrap();
    gl.map1(MapTarget::Vertex3, 0.0, 1.0, 3, 2, &plane[..6])
        .unwrap();
    gl.enable(Cap::Eval(EvalCap::Map2(MapTarget::Vertex3)))
        .unwrap();
    gl.enable(Cap::Eval(EvalCap::Map1(MapTarget::Vertex3)))
        .unwrap();
    let n = 70_000;
    gl.map_grid1(n, 0.0, 1.0).unwrap();
    gl.map_grid2(n, 0.0, 1.0, 1, 0.0, 1.0).unwrap();
    let mesh = feedback(&mut gl, |gl| gl.eval_mesh1(MeshMode::Point, 0, n).unwrap());
    let spec = feedback(&mut gl, |gl| {
        gl.begin(Primitive::Points).unwrap();
        for i in 0..=n {
            gl.eval_point1(i);
        }
        gl.end().unwrap();
    });
    assert_eq!(mesh.len(), 3 * (n as usize + 1));
    assert_eq!(mesh, spec);
    let mesh = feedback(&mut gl, |gl| {
        gl.eval_mesh2(MeshMode::Fill, 0, n, 0, 1).unwrap()
    });
    let spec = feedback(&mut gl, |gl| {
        gl.begin(Primitive::QuadStrip).unwrap();
        for i in 0..=n {
            gl.eval_point2(i, 0);
            gl.eval_point2(i, 1);
        }
        gl.end().unwrap();
    });
    assert_eq!(mesh.len(), 10 * n as usize);
    assert_eq!(mesh, spec);
}
