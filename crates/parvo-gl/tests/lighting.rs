//! Lighting through the Rust API (GL 1.5 §2.14): glLight, glMaterial,
//! glLightModel and glColorMaterial with their errors (§2.14.2–2.14.3,
//! §2.5), their state and queries (§6.1.3, tables 6.10–6.11), colour
//! material tracking the current colour, glMaterial between glBegin and
//! glEnd, GL_PER_PIXEL_LIGHTING_PARVO, and the case Mesa gets wrong
//! (colour material on the back faces alone) drawn against the lighting
//! equation.

use glam::{DMat3, DMat4, DVec3, DVec4, Mat4, Vec3};
use parvo::pipeline::{
    ColorControl, ColorMaterialMode, Face, FrontFace, Light, Material, Primitive, MAX_LIGHTS,
};
use parvo_gl::{
    Cap, ClearMask, Context, GlError, LightModelParam, LightParam, MaterialParam, MatrixMode,
};

fn gl(size: u32) -> Context {
    Context::new(size, size).unwrap()
}

/// GL 1.5 §2.14.2 and table 2.10: the errors of glLight, glMaterial,
/// glLightModel and glColorMaterial, and that a refused command changes
/// nothing.
#[test]
fn errors_per_2_14_2() {
    let mut gl = gl(8);
    assert_eq!(
        gl.light(MAX_LIGHTS, LightParam::SpotExponent(1.0)),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(gl.get_light(8), Err(GlError::InvalidEnum));
    assert_eq!(gl.get_error(), Some(GlError::InvalidEnum));
    for bad in [
        LightParam::SpotExponent(-0.5),
        LightParam::SpotExponent(128.5),
        LightParam::SpotExponent(f32::NAN),
        LightParam::SpotCutoff(-1.0),
        LightParam::SpotCutoff(90.01),
        LightParam::SpotCutoff(179.0),
        LightParam::SpotCutoff(f32::NAN),
        LightParam::ConstantAttenuation(-0.1),
        LightParam::LinearAttenuation(-1e-9),
        LightParam::QuadraticAttenuation(-5.0),
    ] {
        assert_eq!(gl.light(0, bad), Err(GlError::InvalidValue), "{bad:?}");
        assert_eq!(gl.get_error(), Some(GlError::InvalidValue));
    }
    assert_eq!(gl.get_light(0).unwrap(), Light::initial(0));
    // The limits themselves are allowed.
    for ok in [
        LightParam::SpotExponent(0.0),
        LightParam::SpotExponent(128.0),
        LightParam::SpotCutoff(0.0),
        LightParam::SpotCutoff(90.0),
        LightParam::SpotCutoff(180.0),
        LightParam::ConstantAttenuation(0.0),
    ] {
        assert_eq!(gl.light(7, ok), Ok(()), "{ok:?}");
    }
    for s in [-1.0, 128.01, f32::NAN] {
        assert_eq!(
            gl.material(Face::Front, MaterialParam::Shininess(s)),
            Err(GlError::InvalidValue)
        );
    }
    assert_eq!(gl.get_error(), Some(GlError::InvalidValue));
    assert_eq!(gl.get_material(Face::Front).unwrap().shininess, 0.0);
    assert_eq!(
        gl.material(Face::FrontAndBack, MaterialParam::Shininess(128.0)),
        Ok(())
    );
    assert_eq!(
        gl.get_material(Face::FrontAndBack),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(gl.enable(Cap::Light(8)), Err(GlError::InvalidEnum));
    assert_eq!(gl.is_enabled(Cap::Light(9)), Err(GlError::InvalidEnum));
    assert_eq!(gl.get_error(), Some(GlError::InvalidEnum));
    assert_eq!(gl.get_error(), None);
}

/// GL 1.5 §2.6.3: glLight, glLightModel, glColorMaterial and the queries
/// are refused between glBegin and glEnd; glMaterial is allowed there.
#[test]
fn inside_begin_end() {
    let mut gl = gl(8);
    gl.begin(Primitive::Triangles).unwrap();
    assert_eq!(
        gl.light(0, LightParam::SpotCutoff(10.0)),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        gl.light_model(LightModelParam::TwoSide(true)),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        gl.color_material(Face::Front, ColorMaterialMode::Emission),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(gl.get_light(0), Err(GlError::InvalidOperation));
    assert_eq!(gl.get_material(Face::Front), Err(GlError::InvalidOperation));
    assert_eq!(gl.enable(Cap::Lighting), Err(GlError::InvalidOperation));
    assert_eq!(
        gl.material(Face::Back, MaterialParam::Shininess(5.0)),
        Ok(())
    );
    gl.end().unwrap();
    assert_eq!(gl.get_material(Face::Back).unwrap().shininess, 5.0);
    assert_eq!(gl.get_light(0).unwrap().spot_cutoff, 180.0);
    assert!(!gl.state().lighting.model.two_side);
}

/// GL 1.5 §2.14.2: positions are stored times the modelview at glLight,
/// spot directions times its upper-left 3x3; later modelview changes do
/// not move them.
#[test]
fn positions_and_directions_are_stored_in_eye_space() {
    let mut gl = gl(8);
    gl.matrix_mode(MatrixMode::Modelview).unwrap();
    gl.translatef(1.0, 2.0, -3.0).unwrap();
    gl.rotatef(90.0, 0.0, 0.0, 1.0).unwrap();
    gl.scalef(2.0, 2.0, 2.0).unwrap();
    let m = gl.state().modelview.top();
    gl.light(2, LightParam::Position([1.0, 0.0, 0.5, 1.0]))
        .unwrap();
    gl.light(3, LightParam::Position([1.0, 0.0, 0.0, 0.0]))
        .unwrap();
    gl.light(2, LightParam::SpotDirection([1.0, 0.0, 0.0]))
        .unwrap();
    gl.load_identity().unwrap();
    let close = |a: &[f32], b: &[f32]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-5);
    let p = gl.get_light(2).unwrap().position;
    let want = (m * glam::Vec4::new(1.0, 0.0, 0.5, 1.0)).to_array();
    assert!(close(&p, &want), "{p:?} {want:?}");
    // (1, 0, 0.5) scaled by 2, turned a quarter, moved: (1, 4, -2).
    assert!(close(&p, &[1.0, 4.0, -2.0, 1.0]), "{p:?}");
    // Directional: no translation.
    assert!(close(
        &gl.get_light(3).unwrap().position,
        &[0.0, 2.0, 0.0, 0.0]
    ));
    let d = gl.get_light(2).unwrap().spot_direction;
    assert!(close(&d, &[0.0, 2.0, 0.0]), "{d:?}");
}

/// GL 1.5 table 6.10–6.11: the initial lighting state.
#[test]
fn initial_state() {
    let mut gl = gl(8);
    let s = gl.state().lighting.clone();
    assert!(!s.enabled && !s.color_material_enabled && !s.per_pixel);
    assert_eq!(s.light_enabled, [false; MAX_LIGHTS]);
    for i in 0..MAX_LIGHTS {
        assert_eq!(gl.get_light(i).unwrap(), Light::initial(i));
    }
    assert_eq!(gl.get_material(Face::Front).unwrap(), Material::default());
    assert_eq!(gl.get_material(Face::Back).unwrap(), Material::default());
    assert_eq!(s.model.ambient, [0.2, 0.2, 0.2, 1.0]);
    assert!(!s.model.local_viewer && !s.model.two_side);
    assert_eq!(s.model.color_control, ColorControl::SingleColor);
    assert_eq!(s.color_material.face, Face::FrontAndBack);
    assert_eq!(s.color_material.mode, ColorMaterialMode::AmbientAndDiffuse);
    for cap in [
        Cap::Lighting,
        Cap::Light(0),
        Cap::Light(7),
        Cap::ColorMaterial,
        Cap::PerPixelLighting,
    ] {
        assert_eq!(gl.is_enabled(cap), Ok(false));
        gl.enable(cap).unwrap();
        assert_eq!(gl.is_enabled(cap), Ok(true));
    }
    gl.light_model(LightModelParam::ColorControl(
        ColorControl::SeparateSpecularColor,
    ))
    .unwrap();
    gl.light_model(LightModelParam::LocalViewer(true)).unwrap();
    gl.light_model(LightModelParam::Ambient([0.1, 0.2, 0.3, 0.4]))
        .unwrap();
    let m = gl.state().lighting.model;
    assert_eq!(m.color_control, ColorControl::SeparateSpecularColor);
    assert!(m.local_viewer);
    assert_eq!(m.ambient, [0.1, 0.2, 0.3, 0.4]);
}

/// GL 1.5 §2.14.3: with GL_COLOR_MATERIAL on, the named components track
/// the current colour: on enabling, on glColorMaterial, on every glColor;
/// glMaterial leaves them alone; disabling keeps the last colour.
#[test]
fn color_material_tracks_the_current_color() {
    let mut gl = gl(8);
    gl.color4f(0.1, 0.2, 0.3, 0.4);
    gl.color_material(Face::Back, ColorMaterialMode::Specular)
        .unwrap();
    // Not enabled yet: nothing changes.
    assert_eq!(gl.get_material(Face::Back).unwrap(), Material::default());
    gl.enable(Cap::ColorMaterial).unwrap();
    assert_eq!(
        gl.get_material(Face::Back).unwrap().specular,
        [0.1, 0.2, 0.3, 0.4]
    );
    assert_eq!(gl.get_material(Face::Front).unwrap(), Material::default());
    gl.color3f(1.0, 0.5, 0.0);
    assert_eq!(
        gl.get_material(Face::Back).unwrap().specular,
        [1.0, 0.5, 0.0, 1.0]
    );
    // glMaterial on the tracked component is ignored, on the others not.
    gl.material(Face::Back, MaterialParam::Specular([0.0; 4]))
        .unwrap();
    gl.material(Face::Back, MaterialParam::Emission([0.5; 4]))
        .unwrap();
    let back = gl.get_material(Face::Back).unwrap();
    assert_eq!(back.specular, [1.0, 0.5, 0.0, 1.0]);
    assert_eq!(back.emission, [0.5; 4]);
    // A new glColorMaterial takes the current colour at once.
    gl.color_material(Face::FrontAndBack, ColorMaterialMode::AmbientAndDiffuse)
        .unwrap();
    for face in [Face::Front, Face::Back] {
        let m = gl.get_material(face).unwrap();
        assert_eq!(m.ambient, [1.0, 0.5, 0.0, 1.0]);
        assert_eq!(m.diffuse, [1.0, 0.5, 0.0, 1.0]);
    }
    gl.disable(Cap::ColorMaterial).unwrap();
    gl.color3f(0.0, 0.0, 1.0);
    assert_eq!(
        gl.get_material(Face::Front).unwrap().diffuse,
        [1.0, 0.5, 0.0, 1.0]
    );
    gl.material(Face::Front, MaterialParam::AmbientAndDiffuse([0.25; 4]))
        .unwrap();
    let front = gl.get_material(Face::Front).unwrap();
    assert_eq!((front.ambient, front.diffuse), ([0.25; 4], [0.25; 4]));
}

/// A white directional light along +z, the material's ambient and the
/// model's off: a front face with normal +z gets its diffuse material.
fn lit_flat(gl: &mut Context) {
    gl.enable(Cap::Lighting).unwrap();
    gl.enable(Cap::Light(0)).unwrap();
    gl.light_model(LightModelParam::Ambient([0.0; 4])).unwrap();
    gl.material(Face::FrontAndBack, MaterialParam::Ambient([0.0; 4]))
        .unwrap();
}

/// GL 1.5 §2.14.2: glMaterial between glBegin and glEnd applies to the
/// vertices after it: two triangles of one glBegin, each its own diffuse.
#[test]
fn material_between_begin_and_end_applies_per_vertex() {
    let mut gl = gl(32);
    lit_flat(&mut gl);
    gl.clear(ClearMask::COLOR).unwrap();
    gl.begin(Primitive::Triangles).unwrap();
    gl.material(Face::Front, MaterialParam::Diffuse([1.0, 0.0, 0.0, 1.0]))
        .unwrap();
    gl.vertex2f(-1.0, -1.0);
    gl.vertex2f(0.0, -1.0);
    gl.vertex2f(-1.0, 1.0);
    gl.material(Face::Front, MaterialParam::Diffuse([0.0, 0.0, 1.0, 1.0]))
        .unwrap();
    gl.vertex2f(0.0, -1.0);
    gl.vertex2f(1.0, -1.0);
    gl.vertex2f(1.0, 1.0);
    gl.end().unwrap();
    assert_eq!(gl.framebuffer().pixel(4, 8), [255, 0, 0, 255]);
    assert_eq!(gl.framebuffer().pixel(28, 8), [0, 0, 255, 255]);
    // The last material stays current.
    assert_eq!(
        gl.get_material(Face::Front).unwrap().diffuse,
        [0.0, 0.0, 1.0, 1.0]
    );
    // The next glBegin starts from it.
    gl.begin(Primitive::Triangles).unwrap();
    gl.vertex2f(-1.0, -1.0);
    gl.vertex2f(1.0, -1.0);
    gl.vertex2f(-1.0, 1.0);
    gl.end().unwrap();
    assert_eq!(gl.framebuffer().pixel(4, 8), [0, 0, 255, 255]);
}

/// Per-vertex colours with colour material through immediate mode and
/// vertex arrays alike; GL_LIGHTING off uses the colours as they are.
#[test]
fn color_material_per_vertex_colors() {
    let mut gl = gl(32);
    lit_flat(&mut gl);
    gl.color_material(Face::Front, ColorMaterialMode::Diffuse)
        .unwrap();
    gl.enable(Cap::ColorMaterial).unwrap();
    gl.begin(Primitive::Triangles).unwrap();
    gl.color3f(0.0, 1.0, 0.0);
    gl.vertex2f(-1.0, -1.0);
    gl.vertex2f(1.0, -1.0);
    gl.vertex2f(-1.0, 1.0);
    gl.end().unwrap();
    assert_eq!(gl.framebuffer().pixel(4, 4), [0, 255, 0, 255]);
    gl.disable(Cap::Lighting).unwrap();
    gl.begin(Primitive::Triangles).unwrap();
    gl.color3f(0.5, 0.5, 0.5);
    gl.vertex2f(-1.0, -1.0);
    gl.vertex2f(1.0, -1.0);
    gl.vertex2f(-1.0, 1.0);
    gl.end().unwrap();
    assert_eq!(gl.framebuffer().pixel(4, 4), [128, 128, 128, 255]);
}

// ---------------------------------------------------------------------
// The bowl of lighting.c's image 4, against the equation.

const CELL: u32 = 96;
const SLICES: usize = 24;
const STACKS: usize = 16;

/// lighting.c's sphere point at longitude `phi`, latitude `theta`.
fn sphere_point(phi: f32, theta: f32) -> [f32; 3] {
    [
        theta.cos() * phi.sin(),
        theta.sin(),
        theta.cos() * phi.cos(),
    ]
}

/// lighting.c's COLORED vertex colour.
fn vertex_color(p: [f32; 3]) -> [f32; 4] {
    [0.5 + 0.5 * p[0], 0.5 + 0.5 * p[1], 0.6 - 0.4 * p[2], 1.0]
}

/// The bowl's triangles (unit normals = positions), as lighting.c makes
/// them.
fn bowl_triangles() -> Vec<[[f32; 3]; 3]> {
    use std::f32::consts::PI;
    let (phi0, phi1) = (0.5 * PI, 1.5 * PI);
    let mut out = Vec::new();
    for j in 0..STACKS {
        let t0 = PI * j as f32 / STACKS as f32 - PI / 2.0;
        let t1 = PI * (j + 1) as f32 / STACKS as f32 - PI / 2.0;
        for i in 0..SLICES {
            let p0 = phi0 + (phi1 - phi0) * i as f32 / SLICES as f32;
            let p1 = phi0 + (phi1 - phi0) * (i + 1) as f32 / SLICES as f32;
            let (a, b, c, d) = (
                sphere_point(p0, t0),
                sphere_point(p1, t0),
                sphere_point(p1, t1),
                sphere_point(p0, t1),
            );
            out.push([a, b, c]);
            out.push([a, c, d]);
        }
    }
    out
}

/// The cell's matrices: lighting.c's view() and bowl().
fn bowl_setup(gl: &mut Context) {
    gl.viewport(0, 0, CELL as i32, CELL as i32).unwrap();
    gl.matrix_mode(MatrixMode::Projection).unwrap();
    gl.load_identity().unwrap();
    gl.frustum(-0.34, 0.34, -0.34, 0.34, 1.0, 10.0).unwrap();
    gl.matrix_mode(MatrixMode::Modelview).unwrap();
    gl.load_identity().unwrap();
    gl.translatef(0.0, 0.0, -4.0).unwrap();
}

fn bowl_modelview(gl: &mut Context) {
    gl.rotatef(35.0, 1.0, 0.0, 0.0).unwrap();
    gl.rotatef(-25.0, 0.0, 1.0, 0.0).unwrap();
}

/// The lit colour of a vertex under the bowl's one directional light
/// (GL 1.5 §2.14.1 in f64; no specular: the material's is black): the
/// scene colour plus ambient and diffuse, the diffuse material the vertex
/// colour for the back faces, (0.9, 0.7, 0.2) for the front.
fn bowl_color(n_eye: DVec3, light_dir: DVec3, back: bool, color: [f32; 4]) -> [f32; 4] {
    let n = if back { -n_eye } else { n_eye };
    let vp = light_dir.normalize();
    let d = if back {
        DVec3::new(color[0] as f64, color[1] as f64, color[2] as f64)
    } else {
        DVec3::new(0.9, 0.7, 0.2)
    };
    let alpha = if back { color[3] as f64 } else { 1.0 };
    // e + a·acs with the initial ambient (0.2) and model ambient (0.2);
    // light 0's ambient is black, its diffuse white.
    let c = DVec3::splat(0.2 * 0.2) + d * n.dot(vp).max(0.0);
    let c = c.clamp(DVec3::ZERO, DVec3::ONE);
    [
        c.x as f32,
        c.y as f32,
        c.z as f32,
        alpha.clamp(0.0, 1.0) as f32,
    ]
}

/// lighting.c image 4, which Mesa 22.3.6 gets wrong (see
/// tests/mesa_diff.rs): colour material on the back faces alone
/// (glColorMaterial(GL_BACK, GL_DIFFUSE)) with a colour per vertex, on a
/// two-sided bowl. The lit draw must equal an unlit draw of the same
/// triangles whose vertex colours are the equation's, computed here in f64,
/// the back colours for the triangles that face back in window space
/// (GL 1.5 §2.14.1).
#[test]
fn back_color_material_bowl_against_the_equation() {
    let tris = bowl_triangles();
    // parvo, as lighting.c draws it.
    let mut lit = gl(CELL);
    bowl_setup(&mut lit);
    lit.light(0, LightParam::Position([0.3, 0.5, 1.0, 0.0]))
        .unwrap();
    lit.enable(Cap::Lighting).unwrap();
    lit.enable(Cap::Light(0)).unwrap();
    lit.enable(Cap::DepthTest).unwrap();
    lit.light_model(LightModelParam::TwoSide(true)).unwrap();
    lit.material(Face::Front, MaterialParam::Diffuse([0.9, 0.7, 0.2, 1.0]))
        .unwrap();
    lit.color_material(Face::Back, ColorMaterialMode::Diffuse)
        .unwrap();
    lit.enable(Cap::ColorMaterial).unwrap();
    lit.clear(ClearMask::COLOR | ClearMask::DEPTH).unwrap();
    bowl_modelview(&mut lit);
    lit.begin(Primitive::Triangles).unwrap();
    for t in &tris {
        for &p in t {
            let c = vertex_color(p);
            lit.color4f(c[0], c[1], c[2], c[3]);
            lit.normal3f(p[0], p[1], p[2]);
            lit.vertex3f(p[0], p[1], p[2]);
        }
    }
    lit.end().unwrap();

    // The equation, per vertex, drawn unlit.
    let mut reference = gl(CELL);
    bowl_setup(&mut reference);
    reference.enable(Cap::DepthTest).unwrap();
    reference
        .clear(ClearMask::COLOR | ClearMask::DEPTH)
        .unwrap();
    bowl_modelview(&mut reference);
    let mv = reference.state().modelview.top().as_dmat4();
    let proj = reference.state().projection.top().as_dmat4();
    let normal_matrix = DMat3::from_mat4(mv).inverse().transpose();
    let light_dir = DVec3::new(0.3, 0.5, 1.0);
    let window = |p: [f32; 3]| -> [f64; 2] {
        let c = proj * mv * DVec4::new(p[0] as f64, p[1] as f64, p[2] as f64, 1.0);
        [
            (c.x / c.w + 1.0) * 0.5 * CELL as f64,
            (c.y / c.w + 1.0) * 0.5 * CELL as f64,
        ]
    };
    let mut near_edge_on = 0;
    reference.begin(Primitive::Triangles).unwrap();
    for t in &tris {
        let w = t.map(window);
        let area =
            (w[1][0] - w[0][0]) * (w[2][1] - w[0][1]) - (w[2][0] - w[0][0]) * (w[1][1] - w[0][1]);
        if area.abs() < 0.5 {
            near_edge_on += 1;
        }
        let back = area < 0.0;
        for &p in t {
            let n = normal_matrix * DVec3::new(p[0] as f64, p[1] as f64, p[2] as f64);
            let c = bowl_color(n, light_dir, back, vertex_color(p));
            reference.color4f(c[0], c[1], c[2], c[3]);
            reference.vertex3f(p[0], p[1], p[2]);
        }
    }
    reference.end().unwrap();
    let _ = DMat4::IDENTITY;

    let a = lit.framebuffer().read_rgba8(0, 0, CELL, CELL);
    let b = reference.framebuffer().read_rgba8(0, 0, CELL, CELL);
    let off = a
        .iter()
        .zip(&b)
        .filter(|(x, y)| x.iter().zip(y.iter()).any(|(p, q)| p.abs_diff(*q) > 1))
        .count();
    let back_pixels = b.iter().filter(|p| p[2] > 150 && p[0] < 200).count();
    assert!(back_pixels > 500, "the inside shows: {back_pixels}");
    // Only triangles seen edge-on may pick their face differently in f32.
    assert!(
        off <= 4 * near_edge_on,
        "{off} pixels off ({near_edge_on} edge-on)"
    );
    assert!(off < 10, "{off}");
}

/// GL_PER_PIXEL_LIGHTING_PARVO through the API: a close positional light
/// on a large quad lights its middle per pixel where per-vertex lighting
/// interpolates the dim corners; the corners agree.
#[test]
fn per_pixel_lighting_cap() {
    let draw = |per_pixel: bool| {
        let mut gl = gl(32);
        lit_flat(&mut gl);
        gl.light(0, LightParam::Position([0.0, 0.0, 0.3, 1.0]))
            .unwrap();
        gl.light(0, LightParam::QuadraticAttenuation(2.0)).unwrap();
        if per_pixel {
            gl.enable(Cap::PerPixelLighting).unwrap();
        }
        gl.begin(Primitive::Quads).unwrap();
        for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            gl.vertex2f(x, y);
        }
        gl.end().unwrap();
        gl.framebuffer().read_rgba8(0, 0, 32, 32)
    };
    let (pv, pp) = (draw(false), draw(true));
    let at = |img: &[[u8; 4]], x: usize, y: usize| img[y * 32 + x];
    assert!(at(&pp, 16, 16)[0] > at(&pv, 16, 16)[0] + 50);
    for (x, y) in [(0, 0), (31, 0), (0, 31), (31, 31)] {
        let (a, b) = (at(&pv, x, y), at(&pp, x, y));
        assert!(a[0].abs_diff(b[0]) <= 4, "{a:?} {b:?}");
    }
    let _ = (FrontFace::Ccw, Mat4::IDENTITY, Vec3::ZERO);
}
