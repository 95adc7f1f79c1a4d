//! Projective texturing as the lecture writes it (GL 1.5 §2.11.4 eye-linear
//! texgen, §2.11.2 the texture matrix, §3.8.7 the divide by q), checked
//! against the analytic projection of each pixel's world point through the
//! projector.
//!
//! The camera looks at a floor; eye-linear texgen with identity planes,
//! given while the modelview holds the camera's view, generates world
//! coordinates (the planes are carried by the inverse of that modelview);
//! the texture matrix T(½) S(½) P_projector V_projector then takes them to
//! the projector's image. For every pixel the test casts the eye ray
//! through the pixel centre, meets the floor, projects that point through
//! the projector in f64, and compares the texel parvo fetched (GL_NEAREST
//! on a texture whose texels encode their own indices) with the texel the
//! projection names.

use glam::{DMat4, DVec3, DVec4, Mat4};
use parvo::pipeline::{
    self, eye_plane, DrawState, Primitive, TexEnv, TexEnvMode, TexGen, TexGenMode, TextureUnit,
    VertexInput,
};
use parvo::texture::{BaseFormat, Image, MagFilter, MinFilter, Texture, Wrap};
use parvo::Framebuffer;
use std::sync::Arc;

const W: u32 = 320;
const H: u32 = 240;
const TEXELS: u32 = 64;
const FOVY: f64 = 50.0;
const NEAR: f64 = 0.5;
const FAR: f64 = 100.0;

/// A texture whose texel (i, j) is (4i, 4j, 128, 255): a fetched colour
/// names the texel it came from.
fn index_texture(wrap: Wrap) -> Arc<Texture> {
    let texels = (0..TEXELS * TEXELS)
        .map(|k| [((k % TEXELS) * 4) as u8, ((k / TEXELS) * 4) as u8, 128, 255])
        .collect();
    let mut tex = Texture::new();
    tex.set_level(
        0,
        BaseFormat::Rgba,
        Image::from_texels(TEXELS, TEXELS, texels).unwrap(),
    )
    .unwrap();
    tex.sampler.min_filter = MinFilter::Nearest;
    tex.sampler.mag_filter = MagFilter::Nearest;
    tex.sampler.wrap_s = wrap;
    tex.sampler.wrap_t = wrap;
    Arc::new(tex)
}

struct Rig {
    camera: DMat4,
    projection: DMat4,
    /// T(½) S(½) P V of the projector.
    projector: DMat4,
}

impl Rig {
    fn new(projector_at: DVec3, projector_to: DVec3, fov: f64) -> Rig {
        let camera = DMat4::look_at_rh(DVec3::new(0.0, 4.0, 9.0), DVec3::ZERO, DVec3::Y);
        let projection =
            DMat4::perspective_rh_gl(FOVY.to_radians(), W as f64 / H as f64, NEAR, FAR);
        let projector = DMat4::from_translation(DVec3::splat(0.5))
            * DMat4::from_scale(DVec3::splat(0.5))
            * DMat4::perspective_rh_gl(fov.to_radians(), 1.0, 1.0, 50.0)
            * DMat4::look_at_rh(projector_at, projector_to, DVec3::Y);
        Rig {
            camera,
            projection,
            projector,
        }
    }

    /// Renders the floor y = 0, |x|, |z| ≤ 30, with the projector on unit 0.
    fn render(&self, wrap: Wrap) -> Vec<[u8; 4]> {
        let mut fb = Framebuffer::new(W, H).unwrap();
        let mut state = DrawState::new(W as i32, H as i32);
        state.transforms.modelview = self.camera.as_mat4();
        state.transforms.projection = self.projection.as_mat4();
        state.transforms.texture[0] = self.projector.as_mat4();
        // The lecture's planes: the identity's rows, given while the
        // modelview is the camera's view.
        let identity = Mat4::IDENTITY.transpose().to_cols_array_2d();
        let mv = state.transforms.modelview;
        state.texgen[0] = TexGen {
            coords: identity.map(|row| Some(TexGenMode::EyeLinear(eye_plane(row, mv)))),
        };
        state.units[0] = Some(TextureUnit {
            texture: index_texture(wrap),
            env: TexEnv {
                mode: TexEnvMode::Replace,
                ..TexEnv::default()
            },
        });
        let corners = [[-30.0, 30.0], [30.0, 30.0], [30.0, -30.0], [-30.0, -30.0]];
        let verts: Vec<VertexInput> = corners
            .iter()
            .map(|&[x, z]| VertexInput {
                position: [x, 0.0, z, 1.0],
                ..VertexInput::default()
            })
            .collect();
        pipeline::draw(&mut fb, &state, Primitive::Quads, &verts);
        fb.read_rgba8(0, 0, W, H)
    }

    /// The floor point seen through the centre of pixel (x, y), or `None`
    /// where the ray misses the floor.
    fn floor_point(&self, x: u32, y: u32) -> Option<DVec3> {
        let ndc = DVec4::new(
            (x as f64 + 0.5) / W as f64 * 2.0 - 1.0,
            (y as f64 + 0.5) / H as f64 * 2.0 - 1.0,
            -1.0,
            1.0,
        );
        let inv = (self.projection * self.camera).inverse();
        let near = inv * ndc;
        let far = inv * DVec4::new(ndc.x, ndc.y, 1.0, 1.0);
        let (a, b) = (near.truncate() / near.w, far.truncate() / far.w);
        let t = a.y / (a.y - b.y);
        let p = a + (b - a) * t;
        (t > 0.0 && p.x.abs() < 30.0 && p.z.abs() < 30.0).then_some(p)
    }

    /// The projector's (s/q, t/q, q) at world point `p`.
    fn project(&self, p: DVec3) -> (f64, f64, f64) {
        let c = self.projector * p.extend(1.0);
        (c.x / c.w, c.y / c.w, c.w)
    }
}

/// Compares every pixel: where the projected texel is unambiguous (the
/// point is more than `margin` texels from a texel edge) parvo must have
/// fetched exactly it. Returns (pixels compared, pixels behind the
/// projector among them).
fn check(rig: &Rig, wrap: Wrap, margin: f64) -> (usize, usize) {
    let img = rig.render(wrap);
    if let Ok(dir) = std::env::var("PARVO_TEST_IMAGES") {
        // Bottom row first, as GL reads it: flipped for the PPM.
        let mut ppm = format!("P6 {W} {H} 255\n").into_bytes();
        for y in (0..H).rev() {
            for x in 0..W {
                ppm.extend_from_slice(&img[(y * W + x) as usize][..3]);
            }
        }
        let name = format!(
            "{dir}/projective-{margin}-{wrap:?}-{}.ppm",
            rig.projector.x_axis.x
        );
        std::fs::write(name, ppm).unwrap();
    }
    let (mut compared, mut behind) = (0, 0);
    let n = TEXELS as f64;
    for y in 0..H {
        for x in 0..W {
            let Some(p) = rig.floor_point(x, y) else {
                continue;
            };
            let (s, t, q) = rig.project(p);
            let (u, v) = (s * n, t * n);
            let inside = (0.0..n).contains(&u) && (0.0..n).contains(&v);
            if !inside || q.abs() < 1e-3 {
                continue;
            }
            let edge = |c: f64| (c - c.round()).abs();
            if edge(u) < margin || edge(v) < margin {
                continue;
            }
            let want = [(u.floor() as u8) * 4, (v.floor() as u8) * 4, 128, 255];
            let got = img[(y * W + x) as usize];
            assert_eq!(
                got, want,
                "pixel ({x}, {y}) world {p:?} projects to texel ({u:.4}, {v:.4}), q {q:.4}"
            );
            compared += 1;
            behind += (q < 0.0) as usize;
        }
    }
    (compared, behind)
}

/// The lecture's slide projector, in front of and above the floor: every
/// pixel fetches the texel the analytic projection names.
#[test]
fn projector_matches_the_analytic_projection() {
    let rig = Rig::new(DVec3::new(-3.0, 6.0, 4.0), DVec3::new(1.0, 0.0, -2.0), 40.0);
    let (compared, _) = check(&rig, Wrap::ClampToEdge, 0.02);
    assert!(compared > 10_000, "{compared}");
}

/// A grazing projector (nearly parallel to the floor): the texels stretch
/// over many pixels and q varies by orders of magnitude across the image.
#[test]
fn grazing_projector_matches_the_analytic_projection() {
    let rig = Rig::new(
        DVec3::new(0.0, 0.3, 12.0),
        DVec3::new(0.0, 0.0, -30.0),
        30.0,
    );
    let (compared, _) = check(&rig, Wrap::ClampToEdge, 0.02);
    assert!(compared > 2_000, "{compared}");
}

/// Behind the projector q < 0 and GL divides all the same (GL 1.5 §3.8.7
/// says nothing of the sign of q): the image appears again, point-mirrored,
/// on the floor behind the projector. parvo does what GL does; the
/// gallery's projector shows the remedy.
#[test]
fn behind_the_projector_the_image_is_back_projected_as_gl_does() {
    // The projector stands on the floor in the middle of the view, aiming
    // away from the camera: the camera sees the floor behind it too.
    let rig = Rig::new(DVec3::new(0.0, 1.0, 0.0), DVec3::new(0.0, 0.5, -10.0), 60.0);
    let (compared, behind) = check(&rig, Wrap::Repeat, 0.02);
    assert!(behind > 1_000, "{behind} of {compared}");
    assert!(compared - behind > 1_000, "{behind} of {compared}");
}
