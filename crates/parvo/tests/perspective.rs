//! Perspective-correct interpolation of varyings (GL 1.5 §3.5.1,
//! equation 3.6), checked against ray–plane intersection in f64.

mod common;

use common::*;

/// Side of the render target.
const SIZE: u32 = 512;
/// Texture side the errors are measured in.
const TEXELS: f64 = 256.0;

/// A planar quad in eye space with texture coordinates that are an affine
/// function of position on its plane, and the camera that sees it.
struct Scene {
    /// glFrustum (l, r, b, t, n) and far.
    lrbtn: [f64; 5],
    far: f64,
    /// Corners, eye space, in order around the quad.
    quad: [[f64; 3]; 4],
    /// (s, t) at the corners.
    st: [[f64; 2]; 4],
}

/// What the comparison of the engine against the analytic truth found.
#[derive(Debug)]
struct Report {
    /// Covered pixels compared.
    pixels: usize,
    /// Largest |Δs| or |Δt|, in texels.
    max_err: f64,
    /// Where it was.
    worst: (u32, u32),
}

impl Scene {
    fn projection(&self) -> M4 {
        let [l, r, b, t, n] = self.lrbtn;
        frustum(l, r, b, t, n, self.far)
    }

    /// The eye-space corners moved along their depth so that they project
    /// to the 1/256-pixel positions the rasterizer snaps them to: the
    /// triangle the rasterizer really interpolates over (GL 1.5 §3.5.1
    /// applies equation 3.6 to the window coordinates it has).
    fn snapped_corners(&self) -> [[f64; 3]; 4] {
        let proj = self.projection();
        let n = self.lrbtn[4];
        self.quad.map(|[x, y, z]| {
            let c = mul(&proj, [x, y, z, 1.0]).map(|v| v as f32 as f64);
            let snap = |ndc: f64| ((ndc + 1.0) * 0.5 * SIZE as f64 * 256.0).round() / 256.0;
            let (wx, wy) = (snap(c[0] / c[3]), snap(c[1] / c[3]));
            let dir = eye_ray(self.lrbtn, SIZE as f64, SIZE as f64, wx, wy);
            dir.map(|d| d * c[3] / n)
        })
    }

    /// Renders the quad (as two triangles) with the rasterizer and compares
    /// each covered pixel's (s, t) with the exact value at the point where
    /// the eye ray through the pixel centre meets the triangle that covers
    /// it: the quad as given, or as snapped to the sub-pixel grid.
    fn compare(&self, perspective: bool, snapped: bool) -> Report {
        let proj = self.projection();
        let vert = |i: usize| {
            let [x, y, z] = self.quad[i];
            let c = mul(&proj, [x, y, z, 1.0]);
            clip_vertex(c.map(|v| v as f32), &self.st[i].map(|v| v as f32))
        };
        let order = [[0, 1, 2], [0, 2, 3]];
        let tris = order.map(|t| t.map(vert));
        let cap = raster(SIZE, SIZE, &tris, 2, perspective);
        let corners = if snapped {
            self.snapped_corners()
        } else {
            self.quad
        };
        let mut report = Report {
            pixels: 0,
            max_err: 0.0,
            worst: (0, 0),
        };
        for y in 0..SIZE {
            for x in 0..SIZE {
                let Some(sample) = cap.sample_at(x, y) else {
                    continue;
                };
                let dir = eye_ray(
                    self.lrbtn,
                    SIZE as f64,
                    SIZE as f64,
                    x as f64 + 0.5,
                    y as f64 + 0.5,
                );
                // The triangle the centre is deepest inside.
                let (b, tri) = order
                    .iter()
                    .map(|t| {
                        let (_, b) = ray_triangle(dir, &t.map(|i| corners[i])).expect("hit");
                        (b, *t)
                    })
                    .max_by(|a, b| {
                        let m = |b: &[f64; 3]| b[0].min(b[1]).min(b[2]);
                        m(&a.0).total_cmp(&m(&b.0))
                    })
                    .unwrap();
                let truth: [f64; 2] =
                    std::array::from_fn(|k| (0..3).map(|i| b[i] * self.st[tri[i]][k]).sum());
                let err = (0..2)
                    .map(|k| (sample.varyings[k] as f64 - truth[k]).abs() * TEXELS)
                    .fold(0.0, f64::max);
                report.pixels += 1;
                if err > report.max_err {
                    report.max_err = err;
                    report.worst = (x, y);
                }
            }
        }
        report
    }
}

/// The ground plane y = −1 receding from z = −2 to z = −1024 under a 90°
/// frustum: every vertex projects to an exact 1/256-pixel position, so the
/// only error left is the interpolation's.
fn ground_plane() -> Scene {
    Scene {
        lrbtn: [-1.0, 1.0, -1.0, 1.0, 1.0],
        far: 4096.0,
        quad: [
            [-2.0, -1.0, -2.0],
            [2.0, -1.0, -2.0],
            [2.0, -1.0, -1024.0],
            [-2.0, -1.0, -1024.0],
        ],
        st: [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
    }
}

/// A quad tilted about two axes under gluPerspective(60°, 1, 0.5, 100),
/// inside the view volume, with vertices at arbitrary window positions.
fn tilted_quad() -> Scene {
    Scene {
        lrbtn: perspective_lrbtn(60.0, 1.0, 0.5),
        far: 100.0,
        quad: [
            [-1.2, -0.96, -2.5],
            [0.96, -0.72, -4.0],
            [1.52, 1.12, -9.0],
            [0.0, 0.0, 0.0], // made by `parallelogram`
        ],
        st: [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
    }
}

/// A planar quad: corner 3 = corner 0 + corner 2 − corner 1.
fn parallelogram(mut s: Scene) -> Scene {
    let q = s.quad;
    s.quad[3] = std::array::from_fn(|k| q[0][k] + q[2][k] - q[1][k]);
    s
}

// GL 1.5 §3.5.1, eq. 3.6: perspective-correct (s, t) on a receding ground
// plane (vertices exactly on the sub-pixel grid) match the ray–plane
// intersection to within 1/1000 of a texel of a 256² texture.
#[test]
fn ground_plane_matches_ray_plane_intersection() {
    let r = ground_plane().compare(true, false);
    println!("{r:?}");
    assert!(r.pixels > 30_000, "{r:?}");
    assert!(r.max_err <= 1e-3, "{r:?}");
}

// GL 1.5 §3.5.1, eq. 3.6, on a doubly tilted quad with vertices at
// arbitrary window positions: within 1/1000 texel of the ray–triangle
// truth of the quad as given. Coverage uses positions snapped to 1/256
// pixel, but the attribute planes are set up over the unsnapped
// positions, so snapping moves no texture coordinate (against the
// triangles as snapped, the error is the snapping's, several 10⁻³ texel).
#[test]
fn tilted_quad_matches_ray_plane_intersection() {
    let scene = parallelogram(tilted_quad());
    let r = scene.compare(true, false);
    println!("{r:?}");
    assert!(r.pixels > 30_000, "{r:?}");
    assert!(r.max_err <= 1e-3, "{r:?}");
    let r = scene.compare(true, true);
    println!("{r:?}");
    assert!(r.max_err > 1e-3, "{r:?}");
}

// GL 1.5 §3.5.1 allows screen-linear interpolation only as an
// approximation: with perspective correction off, texture coordinates are
// off by many texels (the affine warp), on the ground plane and on the
// tilted quad.
#[test]
fn affine_interpolation_warps_the_texture() {
    let r = ground_plane().compare(false, false);
    println!("{r:?}");
    assert!(r.max_err > 10.0, "{r:?}");
    let r = parallelogram(tilted_quad()).compare(false, true);
    println!("{r:?}");
    assert!(r.max_err > 1.0, "{r:?}");
}

/// Draws the ground plane through `pipeline::draw` with colour (s, t, 0, 1)
/// and returns the largest difference, in 8-bit steps, between a covered
/// pixel's red and green and the ray–plane truth.
fn ground_plane_through_pipeline(perspective_correct: bool) -> f64 {
    use parvo::pipeline::{self, DrawState, Primitive, VertexInput};
    let scene = ground_plane();
    let mut fb = parvo::Framebuffer::new(SIZE, SIZE).unwrap();
    let mut state = DrawState::new(SIZE as i32, SIZE as i32);
    state.transforms.projection = to_mat4(&scene.projection());
    state.perspective_correct = perspective_correct;
    let v: Vec<VertexInput> = [0, 1, 2, 3]
        .map(|i| VertexInput {
            position: [
                scene.quad[i][0] as f32,
                scene.quad[i][1] as f32,
                scene.quad[i][2] as f32,
                1.0,
            ],
            color: [scene.st[i][0] as f32, scene.st[i][1] as f32, 0.0, 1.0],
            ..Default::default()
        })
        .to_vec();
    pipeline::draw(&mut fb, &state, Primitive::Quads, &v);
    let plane = [scene.quad[0], scene.quad[1], scene.quad[2]];
    let mut worst: f64 = 0.0;
    for y in 0..SIZE {
        for x in 0..SIZE {
            let px = fb.pixel(x, y);
            if px[3] == 0 {
                continue;
            }
            let dir = eye_ray(
                scene.lrbtn,
                SIZE as f64,
                SIZE as f64,
                x as f64 + 0.5,
                y as f64 + 0.5,
            );
            let (_, b) = ray_triangle(dir, &plane).unwrap();
            for (k, &got) in px.iter().take(2).enumerate() {
                let truth: f64 = (0..3).map(|i| b[i] * scene.st[i][k]).sum();
                worst = worst.max((got as f64 - truth * 255.0).abs());
            }
        }
    }
    worst
}

// GL 1.5 §3.5.1, eq. 3.6, applies to colours too: through the whole
// pipeline the ground plane's colours are the 8-bit rounding of the
// ray–plane truth, and visibly wrong when interpolated affinely.
#[test]
fn colours_through_the_pipeline_are_perspective_correct() {
    let correct = ground_plane_through_pipeline(true);
    assert!(correct <= 0.5 + 1e-3, "{correct}");
    let affine = ground_plane_through_pipeline(false);
    assert!(affine > 50.0, "{affine}");
}
