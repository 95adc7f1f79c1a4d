//! Triangle setup: the perspective divide and viewport transform, snapping to
//! fixed point with [`SUBPIXEL_BITS`] sub-pixel bits, edge functions with the
//! top-left fill rule, and plane equations for depth, 1/w and every varying.

use super::clip::ClipVertex;
use super::{Varyings, MAX_VARYINGS, SUBPIXEL_BITS};

/// The viewport transform of GL 1.5 §2.11.1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewportTransform {
    /// Lower-left x.
    pub x: f32,
    /// Lower-left y.
    pub y: f32,
    /// Width.
    pub width: f32,
    /// Height.
    pub height: f32,
    /// glDepthRange near.
    pub near: f32,
    /// glDepthRange far.
    pub far: f32,
}

/// A vertex in window coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindowVertex {
    /// Window x.
    pub x: f32,
    /// Window y.
    pub y: f32,
    /// Window z, in the depth range.
    pub z: f32,
    /// 1 / w_clip.
    pub inv_w: f32,
    /// The varyings, not divided by w.
    pub varyings: Varyings,
}

impl ViewportTransform {
    /// Divides by w and maps to window coordinates. `v` must have w > 0,
    /// which clipping guarantees.
    pub fn apply(&self, v: &ClipVertex) -> WindowVertex {
        let [x, y, z, w] = v.position;
        let inv_w = 1.0 / w;
        let (xd, yd, zd) = (x * inv_w, y * inv_w, z * inv_w);
        WindowVertex {
            x: self.x + (xd + 1.0) * 0.5 * self.width,
            y: self.y + (yd + 1.0) * 0.5 * self.height,
            z: (self.near + (zd + 1.0) * 0.5 * (self.far - self.near)).clamp(0.0, 1.0),
            inv_w,
            varyings: v.varyings,
        }
    }
}

/// Which way a triangle faces, from its winding in window coordinates
/// (GL 1.5 §2.14.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Facing {
    /// Counter-clockwise in window coordinates (positive area).
    Ccw,
    /// Clockwise.
    Cw,
}

/// An edge function E(X, Y) = a·X + b·Y + c over fixed-point pixel
/// coordinates; a pixel is inside when E ≥ 0 for all three edges.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Edge {
    /// Coefficient of X.
    pub a: i64,
    /// Coefficient of Y.
    pub b: i64,
    /// Constant, including the fill-rule bias.
    pub c: i64,
}

impl Edge {
    /// E at fixed-point (X, Y).
    #[inline]
    pub fn at(&self, x: i64, y: i64) -> i64 {
        self.a * x + self.b * y + self.c
    }
}

/// A linear function f(x, y) = f0 + dx·(x − x0) + dy·(y − y0) over window
/// coordinates, (x0, y0) being the triangle's reference vertex.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Plane {
    /// Value at the reference vertex.
    pub f0: f64,
    /// ∂f/∂x.
    pub dx: f64,
    /// ∂f/∂y.
    pub dy: f64,
}

impl Plane {
    /// f at offset (ox, oy) from the reference vertex.
    #[inline]
    pub fn at(&self, ox: f64, oy: f64) -> f64 {
        self.f0 + self.dx * ox + self.dy * oy
    }
}

/// A triangle ready to rasterize.
#[derive(Debug, Clone)]
pub struct SetupTriangle {
    /// The three edge functions.
    pub edges: [Edge; 3],
    /// Inclusive pixel bounding box (x_min, y_min, x_max, y_max), already
    /// clipped to the raster bounds; never empty.
    pub bbox: [i32; 4],
    /// Reference point of the planes, window coordinates.
    pub origin: [f64; 2],
    /// Window depth.
    pub z: Plane,
    /// 1/w (perspective) or the constant 1 (affine).
    pub inv_w: Plane,
    /// Varyings divided by w (perspective) or as they are (affine).
    pub varyings: [Plane; MAX_VARYINGS],
    /// How many varyings are live.
    pub nvary: usize,
    /// Winding in window coordinates.
    pub facing: Facing,
}

/// Snaps a window coordinate to fixed point, clamped to ±2^21 pixels (far
/// beyond any framebuffer) so the edge arithmetic cannot overflow: fixed
/// coordinates stay within ±2^29, differences within ±2^30, and the
/// products in the area and edge constants within ±2^61.
#[inline]
fn snap(v: f32) -> i64 {
    const LIMIT: f32 = (1u32 << 21) as f32;
    (v.clamp(-LIMIT, LIMIT) * (1 << SUBPIXEL_BITS) as f32).round() as i64
}

/// Sets up the triangle (v0, v1, v2). Returns `None` for a triangle of zero
/// area, or one whose bounding box misses `bounds` (x0, y0, x1, y1 with the
/// upper bounds exclusive). `perspective` selects perspective-correct
/// interpolation; `false` gives affine (screen-linear) varyings.
pub fn setup_triangle(
    v: [&WindowVertex; 3],
    nvary: usize,
    perspective: bool,
    bounds: [i32; 4],
) -> Option<SetupTriangle> {
    let fx = v.map(|p| snap(p.x));
    let fy = v.map(|p| snap(p.y));
    let area = (fx[1] - fx[0]) * (fy[2] - fy[0]) - (fx[2] - fx[0]) * (fy[1] - fy[0]);
    if area == 0 {
        return None;
    }
    let facing = if area > 0 { Facing::Ccw } else { Facing::Cw };
    // Orient counter-clockwise so that the inside is E ≥ 0 on every edge.
    let order = if area > 0 { [0, 1, 2] } else { [0, 2, 1] };
    let (px, py) = (order.map(|i| fx[i]), order.map(|i| fy[i]));

    let mut edges = [Edge { a: 0, b: 0, c: 0 }; 3];
    for (k, edge) in edges.iter_mut().enumerate() {
        let (ax, ay) = (px[k], py[k]);
        let (bx, by) = (px[(k + 1) % 3], py[(k + 1) % 3]);
        let (dx, dy) = (bx - ax, by - ay);
        // E = dx·(Y − ay) − dy·(X − ax): positive left of a→b.
        let mut c = dy * ax - dx * ay;
        // Top-left rule (y up, counter-clockwise): a left edge runs
        // downwards, a top edge runs right to left. Pixel centres exactly on
        // any other edge belong to the neighbour across it.
        let top_left = dy < 0 || (dy == 0 && dx < 0);
        if !top_left {
            c -= 1;
        }
        *edge = Edge { a: -dy, b: dx, c };
    }

    // Pixel bounding box: pixels whose centres can lie inside.
    let one = 1i64 << SUBPIXEL_BITS;
    let half = one / 2;
    let pix_lo = |m: i64| (m - half + one - 1).div_euclid(one);
    let pix_hi = |m: i64| (m - half).div_euclid(one);
    let min_x = pix_lo(*px.iter().min().unwrap()).max(bounds[0] as i64);
    let min_y = pix_lo(*py.iter().min().unwrap()).max(bounds[1] as i64);
    let max_x = pix_hi(*px.iter().max().unwrap()).min(bounds[2] as i64 - 1);
    let max_y = pix_hi(*py.iter().max().unwrap()).min(bounds[3] as i64 - 1);
    if min_x > max_x || min_y > max_y {
        return None;
    }

    // Plane equations over the unsnapped positions, in f64: snapping moves
    // a vertex by up to 1/512 pixel, which near the horizon is a large part
    // of a texel. Coverage alone uses the snapped positions. Should
    // snapping have made a degenerate or flipped triangle of a sliver, the
    // snapped positions serve (the sliver covers next to nothing).
    let unsnapped = v.map(|p| [p.x as f64, p.y as f64]);
    let to_f = |m: i64| m as f64 / one as f64;
    let snapped: [[f64; 2]; 3] = std::array::from_fn(|i| [to_f(fx[i]), to_f(fy[i])]);
    let cross = |p: &[[f64; 2]; 3]| {
        (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1])
    };
    let pos = if cross(&unsnapped) * area as f64 > 0.0 {
        unsnapped
    } else {
        snapped
    };
    let [x0, y0] = pos[0];
    let (dx1, dy1) = (pos[1][0] - x0, pos[1][1] - y0);
    let (dx2, dy2) = (pos[2][0] - x0, pos[2][1] - y0);
    let det = dx1 * dy2 - dx2 * dy1;
    let plane = |f: [f64; 3]| {
        let (d1, d2) = (f[1] - f[0], f[2] - f[0]);
        Plane {
            f0: f[0],
            dx: (d1 * dy2 - d2 * dy1) / det,
            dy: (d2 * dx1 - d1 * dx2) / det,
        }
    };
    let w = if perspective {
        v.map(|p| p.inv_w as f64)
    } else {
        [1.0; 3]
    };
    let mut varyings = [Plane::default(); MAX_VARYINGS];
    for (k, pl) in varyings
        .iter_mut()
        .enumerate()
        .take(nvary.min(MAX_VARYINGS))
    {
        *pl = plane([0, 1, 2].map(|i| v[i].varyings[k] as f64 * w[i]));
    }
    Some(SetupTriangle {
        edges,
        bbox: [min_x as i32, min_y as i32, max_x as i32, max_y as i32],
        origin: [x0, y0],
        z: plane(v.map(|p| p.z as f64)),
        inv_w: plane(w),
        varyings,
        nvary: nvary.min(MAX_VARYINGS),
        facing,
    })
}
