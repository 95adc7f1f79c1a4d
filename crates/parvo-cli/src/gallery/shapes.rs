//! Meshes the gallery draws in immediate mode, with normals, texture
//! coordinates and analytic tangents (glTangent4fPARVO: ∂P/∂s normalized,
//! w = +1 since n × t is ∂P/∂t's direction on every shape here), as a GL
//! 1.x program would emit them. The pictures made before parvo had GL
//! lighting colour their vertices with a fixed diffuse term computed here
//! ([`Shade`]); with GL lighting on, pass `None`.

use parvo::pipeline::Primitive;
use parvo_gl::{Context, GlResult};
use std::f32::consts::{PI, TAU};

/// How a shape colours its vertices: `color` times ambient + diffuse for a
/// light from direction `light` (object space, towards the light), or
/// plain white when `None`.
#[derive(Debug, Clone, Copy)]
pub struct Shade {
    /// The surface colour (r, g, b).
    pub color: [f32; 3],
    /// Unit vector towards the light, in object space.
    pub light: [f32; 3],
    /// The ambient fraction in [0, 1].
    pub ambient: f32,
}

impl Shade {
    fn apply(shade: Option<&Shade>, gl: &mut Context, n: [f32; 3]) {
        match shade {
            None => gl.color3f(1.0, 1.0, 1.0),
            Some(s) => {
                let d = (n[0] * s.light[0] + n[1] * s.light[1] + n[2] * s.light[2]).max(0.0);
                let k = s.ambient + (1.0 - s.ambient) * d;
                gl.color3f(s.color[0] * k, s.color[1] * k, s.color[2] * k);
            }
        }
    }
}

/// One vertex: colour from the normal, the normal, the unit tangent along
/// s, (s, t), the position.
fn vertex(
    gl: &mut Context,
    shade: Option<&Shade>,
    p: [f32; 3],
    n: [f32; 3],
    tangent: [f32; 3],
    st: [f32; 2],
) {
    vertex_on(gl, shade, 1, p, n, tangent, st)
}

/// [`vertex`] with (s, t) on texture units 0 .. `units`.
fn vertex_on(
    gl: &mut Context,
    shade: Option<&Shade>,
    units: usize,
    p: [f32; 3],
    n: [f32; 3],
    tangent: [f32; 3],
    st: [f32; 2],
) {
    Shade::apply(shade, gl, n);
    gl.normal3f(n[0], n[1], n[2]);
    gl.tangent3f(tangent[0], tangent[1], tangent[2]);
    gl.tex_coord2f(st[0], st[1]);
    for u in 1..units {
        // Units past the eight are refused (and recorded) by GL.
        let _ = gl.multi_tex_coord4f(u, st[0], st[1], 0.0, 1.0);
    }
    gl.vertex3f(p[0], p[1], p[2]);
}

/// A torus around the z axis: tube centre radius `major`, tube radius
/// `minor`, `rings` x `sides` quads; s runs around the ring, t around the
/// tube.
pub fn torus(
    gl: &mut Context,
    major: f32,
    minor: f32,
    rings: u32,
    sides: u32,
    shade: Option<&Shade>,
) -> GlResult {
    torus_on(gl, major, minor, rings, sides, shade, 1)
}

/// [`torus`] with its (s, t) on texture units 0 .. `units`.
pub fn torus_on(
    gl: &mut Context,
    major: f32,
    minor: f32,
    rings: u32,
    sides: u32,
    shade: Option<&Shade>,
    units: usize,
) -> GlResult {
    let at = |i: u32, j: u32| {
        let (u, v) = (TAU * i as f32 / rings as f32, TAU * j as f32 / sides as f32);
        let n = [v.cos() * u.cos(), v.cos() * u.sin(), v.sin()];
        let c = major + minor * v.cos();
        let p = [c * u.cos(), c * u.sin(), minor * v.sin()];
        // ∂P/∂u ∝ (−sin u, cos u, 0); n × it is ∂P/∂v's direction.
        let t = [-u.sin(), u.cos(), 0.0];
        (p, n, t, [i as f32 / rings as f32, j as f32 / sides as f32])
    };
    gl.begin(Primitive::Quads)?;
    for i in 0..rings {
        for j in 0..sides {
            for (a, b) in [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)] {
                let (p, n, t, st) = at(a, b);
                vertex_on(gl, shade, units, p, n, t, st);
            }
        }
    }
    gl.end()
}

/// A sphere of `radius` at the origin, `slices` around z and `stacks`
/// from pole to pole; s runs around, t from the south pole up.
pub fn sphere(
    gl: &mut Context,
    radius: f32,
    slices: u32,
    stacks: u32,
    shade: Option<&Shade>,
) -> GlResult {
    sphere_on(gl, radius, slices, stacks, shade, 1)
}

/// [`sphere`] with its (s, t) on texture units 0 .. `units`.
pub fn sphere_on(
    gl: &mut Context,
    radius: f32,
    slices: u32,
    stacks: u32,
    shade: Option<&Shade>,
    units: usize,
) -> GlResult {
    let at = |i: u32, j: u32| {
        let (u, v) = (
            TAU * i as f32 / slices as f32,
            PI * j as f32 / stacks as f32 - PI / 2.0,
        );
        let n = [v.cos() * u.cos(), v.cos() * u.sin(), v.sin()];
        // ∂P/∂u ∝ (−sin u, cos u, 0), defined at the poles too (each pole
        // vertex has its slice's u); n × it is ∂P/∂v's direction.
        let t = [-u.sin(), u.cos(), 0.0];
        (
            n.map(|c| c * radius),
            n,
            t,
            [i as f32 / slices as f32, j as f32 / stacks as f32],
        )
    };
    gl.begin(Primitive::Quads)?;
    for i in 0..slices {
        for j in 0..stacks {
            for (a, b) in [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)] {
                let (p, n, t, st) = at(a, b);
                vertex_on(gl, shade, units, p, n, t, st);
            }
        }
    }
    gl.end()
}

/// The cube (−h, −h, −h)–(h, h, h), each face with (s, t) over [0, 1]².
pub fn cube(gl: &mut Context, h: f32, shade: Option<&Shade>) -> GlResult {
    cube_on(gl, h, shade, 1)
}

/// [`cube`] with its (s, t) on texture units 0 .. `units`.
pub fn cube_on(gl: &mut Context, h: f32, shade: Option<&Shade>, units: usize) -> GlResult {
    // Per face: the normal and two in-face axes (s, t) with s × t = n.
    let faces: [([f32; 3], [f32; 3], [f32; 3]); 6] = [
        ([1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]),
        ([-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]),
        ([0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]),
        ([0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
        ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
        ([0.0, 0.0, -1.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
    ];
    gl.begin(Primitive::Quads)?;
    for (n, s, t) in faces {
        for (a, b) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            let p = [0, 1, 2].map(|k| h * (n[k] + a * s[k] + b * t[k]));
            let st = [(a + 1.0) / 2.0, (b + 1.0) / 2.0];
            vertex_on(gl, shade, units, p, n, s, st);
        }
    }
    gl.end()
}

/// The square y = 0, |x|, |z| ≤ `h`, facing +y, in `n` x `n` quads, with
/// (s, t) = (x, z) / (2h) + ½.
pub fn floor(gl: &mut Context, h: f32, n: u32, shade: Option<&Shade>) -> GlResult {
    floor_on(gl, h, n, shade, 1)
}

/// [`floor`] with its (s, t) on texture units 0 .. `units`.
pub fn floor_on(gl: &mut Context, h: f32, n: u32, shade: Option<&Shade>, units: usize) -> GlResult {
    let at = |i: u32, j: u32| {
        let (u, v) = (i as f32 / n as f32, j as f32 / n as f32);
        ([h * (2.0 * u - 1.0), 0.0, h * (1.0 - 2.0 * v)], [u, v])
    };
    gl.begin(Primitive::Quads)?;
    for i in 0..n {
        for j in 0..n {
            for (a, b) in [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)] {
                let (p, st) = at(a, b);
                // s along +x, t along −z: n × x̂ = −ẑ.
                let (n, t) = ([0.0, 1.0, 0.0], [1.0, 0.0, 0.0]);
                vertex_on(gl, shade, units, p, n, t, st);
            }
        }
    }
    gl.end()
}

/// The wall z = 0, |x| ≤ `half_width`, 0 ≤ y ≤ `height`, facing +z, in
/// `n` x `n` quads, with (s, t) over [0, 1]².
pub fn wall(
    gl: &mut Context,
    half_width: f32,
    height: f32,
    n: u32,
    shade: Option<&Shade>,
) -> GlResult {
    let at = |i: u32, j: u32| {
        let (u, v) = (i as f32 / n as f32, j as f32 / n as f32);
        ([half_width * (2.0 * u - 1.0), height * v, 0.0], [u, v])
    };
    gl.begin(Primitive::Quads)?;
    for i in 0..n {
        for j in 0..n {
            for (a, b) in [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)] {
                let (p, st) = at(a, b);
                vertex(gl, shade, p, [0.0, 0.0, 1.0], [1.0, 0.0, 0.0], st);
            }
        }
    }
    gl.end()
}

/// A capped cylinder along y, centred at the origin: `radius`, `height`,
/// `slices` around and `stacks` along the side; s runs around (from +x
/// towards −z), t up the side; each cap a fan of (s, t) = (x, z) / (2r) + ½.
pub fn cylinder_on(
    gl: &mut Context,
    radius: f32,
    height: f32,
    slices: u32,
    stacks: u32,
    shade: Option<&Shade>,
    units: usize,
) -> GlResult {
    let half = height / 2.0;
    let side = |i: u32, j: u32| {
        let u = TAU * i as f32 / slices as f32;
        let (c, s) = (u.cos(), u.sin());
        let y = -half + height * j as f32 / stacks as f32;
        // Around from +x towards −z: ∂P/∂u ∝ (−sin u, 0, −cos u), and
        // n × it = +y, the direction t grows in.
        (
            [radius * c, y, -radius * s],
            [c, 0.0, -s],
            [-s, 0.0, -c],
            [i as f32 / slices as f32, j as f32 / stacks as f32],
        )
    };
    gl.begin(Primitive::Quads)?;
    for i in 0..slices {
        for j in 0..stacks {
            for (a, b) in [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)] {
                let (p, n, t, st) = side(a, b);
                vertex_on(gl, shade, units, p, n, t, st);
            }
        }
    }
    gl.end()?;
    for (y, ny) in [(half, 1.0f32), (-half, -1.0)] {
        gl.begin(Primitive::Polygon)?;
        for k in 0..slices {
            // Counter-clockwise seen from outside the cap.
            let i = if ny > 0.0 { k } else { slices - k };
            let u = TAU * i as f32 / slices as f32;
            let (x, z) = (radius * u.cos(), -radius * u.sin());
            let st = [x / (2.0 * radius) + 0.5, 0.5 - z / (2.0 * radius)];
            vertex_on(
                gl,
                shade,
                units,
                [x, y, z],
                [0.0, ny, 0.0],
                [1.0, 0.0, 0.0],
                st,
            );
        }
        gl.end()?;
    }
    Ok(())
}
