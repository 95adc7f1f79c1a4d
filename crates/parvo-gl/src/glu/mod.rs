//! The GLU helpers parvo provides: gluPerspective, gluLookAt, gluOrtho2D,
//! each multiplying the current matrix as GLU specifies; gluScaleImage and
//! gluBuild1DMipmaps, gluBuild2DMipmaps, gluBuild3DMipmaps.

mod mipmap;
mod scale;

pub use mipmap::{
    build_1d_mipmaps, build_2d_mipmaps, build_2d_mipmaps_for, build_3d_mipmaps, closest_fit,
    nearest_power,
};
pub use scale::{scale_image, scale_image_with, GluError};

use crate::context::{Context, GlResult};
use glam::{DMat4, DVec3};

/// gluPerspective: a symmetric frustum of vertical field of view `fovy`
/// degrees. Degenerate input (zero aspect, near = far, fovy a multiple of
/// 180) leaves the matrix unchanged, as GLU does.
pub fn perspective(ctx: &mut Context, fovy: f64, aspect: f64, near: f64, far: f64) -> GlResult {
    let half = (fovy / 2.0).to_radians();
    let sine = half.sin();
    let dz = far - near;
    if dz == 0.0
        || sine == 0.0
        || aspect == 0.0
        || !(dz.is_finite() && sine.is_finite() && aspect.is_finite())
    {
        return ctx.mult_matrixd(&DMat4::IDENTITY.to_cols_array());
    }
    let cot = half.cos() / sine;
    let m = [
        cot / aspect,
        0.0,
        0.0,
        0.0,
        0.0,
        cot,
        0.0,
        0.0,
        0.0,
        0.0,
        -(far + near) / dz,
        -1.0,
        0.0,
        0.0,
        -2.0 * near * far / dz,
        0.0,
    ];
    ctx.mult_matrixd(&m)
}

/// gluLookAt: the eye at `eye` looking at `center`, with `up` up.
#[allow(clippy::too_many_arguments)]
pub fn look_at(
    ctx: &mut Context,
    eye_x: f64,
    eye_y: f64,
    eye_z: f64,
    center_x: f64,
    center_y: f64,
    center_z: f64,
    up_x: f64,
    up_y: f64,
    up_z: f64,
) -> GlResult {
    let eye = DVec3::new(eye_x, eye_y, eye_z);
    let forward = (DVec3::new(center_x, center_y, center_z) - eye).normalize_or_zero();
    let up = DVec3::new(up_x, up_y, up_z);
    let side = forward.cross(up).normalize_or_zero();
    let up = side.cross(forward);
    let m = DMat4::from_cols_array(&[
        side.x, up.x, -forward.x, 0.0, side.y, up.y, -forward.y, 0.0, side.z, up.z, -forward.z,
        0.0, 0.0, 0.0, 0.0, 1.0,
    ]);
    ctx.mult_matrixd(&m.to_cols_array())?;
    ctx.translated(-eye_x, -eye_y, -eye_z)
}

/// gluPickMatrix (GLU 1.3 §4.2): restricts drawing to the `dx` x `dy`
/// region of `viewport` (x, y, width, height) centred on window (`x`, `y`)
/// by multiplying the current matrix by a translation and a scale that
/// take that region to the whole view volume. A non-positive region does
/// nothing, as GLU does.
pub fn pick_matrix(
    ctx: &mut Context,
    x: f64,
    y: f64,
    dx: f64,
    dy: f64,
    viewport: [i32; 4],
) -> GlResult {
    if dx <= 0.0 || dy <= 0.0 {
        return Ok(());
    }
    let [vx, vy, vw, vh] = viewport.map(f64::from);
    ctx.translated((vw - 2.0 * (x - vx)) / dx, (vh - 2.0 * (y - vy)) / dy, 0.0)?;
    ctx.scaled(vw / dx, vh / dy, 1.0)
}

/// gluOrtho2D: glOrtho with near −1 and far 1.
pub fn ortho_2d(ctx: &mut Context, left: f64, right: f64, bottom: f64, top: f64) -> GlResult {
    ctx.ortho(left, right, bottom, top, -1.0, 1.0)
}
