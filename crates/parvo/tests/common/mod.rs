//! Shared helpers for the engine's integration tests: GL projection
//! matrices in f64, eye rays through pixel centres, and a capturing
//! [`BlockShader`] that records what the rasterizer hands the fragment stage.

#![allow(dead_code)]

use parvo::framebuffer::Tile;
use parvo::raster::{
    clip_triangle, pixel_x, pixel_y, rasterize, setup_triangle, Block, BlockShader, ClipVertex,
    TriangleBatch, ViewportTransform, BLOCK_PIXELS, MAX_VARYINGS,
};
use parvo::Framebuffer;
use std::sync::Mutex;

/// A 4x4 matrix in f64, row-major: `m[row][col]`.
pub type M4 = [[f64; 4]; 4];

/// glFrustum (GL 1.5 §2.11.2, equation 2.6).
pub fn frustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> M4 {
    [
        [2.0 * n / (r - l), 0.0, (r + l) / (r - l), 0.0],
        [0.0, 2.0 * n / (t - b), (t + b) / (t - b), 0.0],
        [0.0, 0.0, -(f + n) / (f - n), -2.0 * f * n / (f - n)],
        [0.0, 0.0, -1.0, 0.0],
    ]
}

/// gluPerspective: a symmetric frustum of vertical field of view `fovy_deg`.
pub fn perspective(fovy_deg: f64, aspect: f64, n: f64, f: f64) -> M4 {
    let top = n * (fovy_deg.to_radians() / 2.0).tan();
    frustum(-top * aspect, top * aspect, -top, top, n, f)
}

/// `m · v`.
pub fn mul(m: &M4, v: [f64; 4]) -> [f64; 4] {
    std::array::from_fn(|r| (0..4).map(|c| m[r][c] * v[c]).sum())
}

/// The same matrix as a glam `Mat4` (column-major), for `DrawState`.
pub fn to_mat4(m: &M4) -> glam::Mat4 {
    glam::Mat4::from_cols_array_2d(&std::array::from_fn(|c| {
        std::array::from_fn(|r| m[r][c] as f32)
    }))
}

/// The eye-space direction of the ray through window point (wx, wy) of a
/// `width` x `height` viewport at the origin, for a glFrustum with
/// (l, r, b, t, n): the point on the near plane, which is at z = −n.
pub fn eye_ray(frustum_lrbtn: [f64; 5], width: f64, height: f64, wx: f64, wy: f64) -> [f64; 3] {
    let [l, r, b, t, n] = frustum_lrbtn;
    [l + (r - l) * wx / width, b + (t - b) * wy / height, -n]
}

/// The (l, r, b, t, n) of a gluPerspective.
pub fn perspective_lrbtn(fovy_deg: f64, aspect: f64, n: f64) -> [f64; 5] {
    let top = n * (fovy_deg.to_radians() / 2.0).tan();
    [-top * aspect, top * aspect, -top, top, n]
}

/// Ray–triangle intersection (origin at the eye): `Some((t, [b0, b1, b2]))`
/// with the hit at `t · dir` and barycentric weights of the three vertices,
/// or `None` when the ray is parallel to the triangle's plane. The weights
/// may be negative (hit outside the triangle) and `t` may be negative
/// (the plane is hit behind the eye).
pub fn ray_triangle(dir: [f64; 3], tri: &[[f64; 3]; 3]) -> Option<(f64, [f64; 3])> {
    let sub = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let e1 = sub(tri[1], tri[0]);
    let e2 = sub(tri[2], tri[0]);
    let p = cross(dir, e2);
    let det = dot(e1, p);
    if det.abs() < 1e-300 {
        return None;
    }
    let s = sub([0.0; 3], tri[0]);
    let b1 = dot(s, p) / det;
    let q = cross(s, e1);
    let b2 = dot(dir, q) / det;
    let t = dot(e2, q) / det;
    Some((t, [1.0 - b1 - b2, b1, b2]))
}

/// A clip vertex with position `p` and the first varyings set from `v`.
pub fn clip_vertex(p: [f32; 4], v: &[f32]) -> ClipVertex {
    let mut varyings = [0.0; MAX_VARYINGS];
    varyings[..v.len()].copy_from_slice(v);
    ClipVertex {
        position: p,
        varyings,
    }
}

/// What one covered pixel received from the rasterizer (from the last
/// triangle that covered it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Window depth.
    pub z: f32,
    /// Interpolated varyings.
    pub varyings: [f32; MAX_VARYINGS],
}

/// A shader that counts the times each pixel is covered and keeps the last
/// values it received.
pub struct Capture {
    /// Framebuffer width.
    pub width: u32,
    /// Framebuffer height.
    pub height: u32,
    /// Per pixel (row-major from the bottom): how many fragments it got.
    pub hits: Mutex<Vec<u32>>,
    /// Per pixel: the last fragment's values.
    pub samples: Mutex<Vec<Option<Sample>>>,
}

impl Capture {
    /// An empty capture for a `width` x `height` target.
    pub fn new(width: u32, height: u32) -> Capture {
        let n = (width * height) as usize;
        Capture {
            width,
            height,
            hits: Mutex::new(vec![0; n]),
            samples: Mutex::new(vec![None; n]),
        }
    }

    /// Fragments pixel (x, y) received.
    pub fn hits_at(&self, x: u32, y: u32) -> u32 {
        self.hits.lock().unwrap()[(y * self.width + x) as usize]
    }

    /// The last fragment at pixel (x, y).
    pub fn sample_at(&self, x: u32, y: u32) -> Option<Sample> {
        self.samples.lock().unwrap()[(y * self.width + x) as usize]
    }

    /// All hit counts.
    pub fn all_hits(&self) -> Vec<u32> {
        self.hits.lock().unwrap().clone()
    }
}

impl BlockShader for Capture {
    fn shade(&self, _tile: &mut Tile, block: &mut Block) {
        let mut hits = self.hits.lock().unwrap();
        let mut samples = self.samples.lock().unwrap();
        for p in 0..BLOCK_PIXELS {
            if block.mask & (1 << p) == 0 {
                continue;
            }
            let (x, y) = (block.x + pixel_x(p), block.y + pixel_y(p));
            assert!(
                x < self.width && y < self.height,
                "fragment outside the target"
            );
            let idx = (y * self.width + x) as usize;
            hits[idx] += 1;
            samples[idx] = Some(Sample {
                z: block.z[p],
                varyings: std::array::from_fn(|k| block.varyings[k][p]),
            });
        }
    }
}

/// Runs clip → divide and viewport → setup → rasterize on `tris` (clip
/// coordinates) into a `width` x `height` target whose viewport is the
/// whole target, and returns what the rasterizer produced.
pub fn raster(
    width: u32,
    height: u32,
    tris: &[[ClipVertex; 3]],
    nvary: usize,
    perspective: bool,
) -> Capture {
    let viewport = ViewportTransform {
        x: 0.0,
        y: 0.0,
        width: width as f32,
        height: height as f32,
        near: 0.0,
        far: 1.0,
    };
    raster_with(width, height, &viewport, tris, nvary, perspective)
}

/// Like [`raster`] with an explicit viewport transform.
pub fn raster_with(
    width: u32,
    height: u32,
    viewport: &ViewportTransform,
    tris: &[[ClipVertex; 3]],
    nvary: usize,
    perspective: bool,
) -> Capture {
    let bounds = [0, 0, width as i32, height as i32];
    let mut setup = TriangleBatch::new();
    let mut poly = Vec::new();
    for tri in tris {
        clip_triangle(tri, nvary, &mut poly);
        if poly.len() < 3 {
            continue;
        }
        let win: Vec<_> = poly.iter().map(|v| viewport.apply(v)).collect();
        for k in 1..win.len() - 1 {
            setup_triangle(
                [&win[0], &win[k], &win[k + 1]],
                nvary,
                perspective,
                bounds,
                &mut setup,
            );
        }
    }
    let capture = Capture::new(width, height);
    let mut fb = Framebuffer::new(width, height).expect("valid size");
    rasterize(
        &mut fb,
        std::slice::from_mut(&mut setup),
        bounds,
        None,
        &capture,
        parvo::cpu::Isa::detect(),
    );
    capture
}

/// A 2D-window-coordinate triangle as clip vertices with w = 1 for a
/// `width` x `height` viewport: window (x, y) ↦ NDC (2x/width − 1, ...).
/// Exact in f32 when width and height are powers of two and the window
/// coordinates have few enough bits.
pub fn window_tri(width: u32, height: u32, pts: [[f64; 2]; 3]) -> [ClipVertex; 3] {
    pts.map(|[x, y]| {
        clip_vertex(
            [
                (2.0 * x / width as f64 - 1.0) as f32,
                (2.0 * y / height as f64 - 1.0) as f32,
                0.0,
                1.0,
            ],
            &[],
        )
    })
}

/// A tiny deterministic PRNG (SplitMix64), so tests need no extra crates.
pub struct Rng(pub u64);

impl Rng {
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
}
