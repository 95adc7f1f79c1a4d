//! Points and lines (GL 1.5 §3.3–3.5): a torus in glPolygonMode GL_LINE
//! (back faces culled) beside the filled and the dotted torus; stippled and
//! wide lines; aliased against smooth (blended) lines and points.

use super::common::cell;
use super::shapes::{torus, Shade};
use super::Picture;
use parvo::pipeline::{BlendFactor, CullFace, PolygonMode, Primitive};
use parvo_gl::{glu, Cap, ClearMask, Context, GlResult, MatrixMode, RasterCap};
use std::f32::consts::PI;

/// The picture.
pub const PICTURE: Picture = Picture {
    name: "points_lines",
    about: "a torus as GL_LINE (culled), GL_FILL and GL_POINT; stippled and wide lines; aliased vs smooth lines and points",
    size: (960, 640),
    render,
};

/// Towards the light, in object space.
const LIGHT: [f32; 3] = [0.3, 0.5, 0.8];

fn perspective_cell(gl: &mut Context) -> GlResult {
    gl.matrix_mode(MatrixMode::Projection)?;
    gl.load_identity()?;
    glu::perspective(gl, 36.0, 1.0, 1.0, 20.0)?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.load_identity()?;
    gl.translatef(0.0, 0.0, -4.6)?;
    gl.rotatef(-58.0, 1.0, 0.0, 0.0)
}

/// Window-coordinate projection for a cell of `w` x `h`.
fn window_cell(gl: &mut Context, w: f64, h: f64) -> GlResult {
    gl.matrix_mode(MatrixMode::Projection)?;
    gl.load_identity()?;
    gl.ortho(0.0, w, 0.0, h, -1.0, 1.0)?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.load_identity()
}

fn render(gl: &mut Context) -> GlResult {
    gl.clear_color(0.06, 0.06, 0.09, 1.0)?;
    gl.clear(ClearMask::COLOR | ClearMask::DEPTH)?;
    let shade = Shade {
        color: [0.95, 0.7, 0.35],
        light: LIGHT,
        ambient: 0.3,
    };
    // Top row: the same torus outlined, filled and dotted.
    for (col, mode) in [PolygonMode::Line, PolygonMode::Fill, PolygonMode::Point]
        .into_iter()
        .enumerate()
    {
        cell(gl, 3, 2, col as u32, 0, 4)?;
        gl.clear(ClearMask::DEPTH)?;
        perspective_cell(gl)?;
        gl.enable(Cap::DepthTest)?;
        if mode != PolygonMode::Fill {
            gl.enable(Cap::CullFace)?;
            gl.cull_face(CullFace::Back)?;
        }
        gl.polygon_mode(CullFace::FrontAndBack, mode)?;
        gl.point_size(2.0)?;
        torus(gl, 1.0, 0.42, 36, 18, Some(&shade))?;
        gl.polygon_mode(CullFace::FrontAndBack, PolygonMode::Fill)?;
        gl.point_size(1.0)?;
        gl.disable(Cap::CullFace)?;
        gl.disable(Cap::DepthTest)?;
    }
    let (cw, ch) = (312.0, 312.0);
    // Bottom left: stippled lines of widths 1 to 6 in a fan.
    cell(gl, 3, 2, 0, 1, 4)?;
    window_cell(gl, cw, ch)?;
    gl.enable(Cap::Raster(RasterCap::LineStipple))?;
    for k in 0..12 {
        let a = PI * (k as f32 + 0.5) / 12.0;
        gl.line_width(1.0 + (k % 6) as f32)?;
        gl.line_stipple(
            1 + (k % 3),
            [0x00FF, 0x0F0F, 0x3F5A, 0xFFF0][k as usize % 4],
        )?;
        gl.begin(Primitive::Lines)?;
        gl.color3f(1.0, 0.85, 0.3);
        gl.vertex2f(156.0 + 30.0 * a.cos(), 40.0 + 30.0 * a.sin());
        gl.color3f(0.3, 0.6, 1.0);
        gl.vertex2f(156.0 + 140.0 * a.cos(), 40.0 + 250.0 * a.sin());
        gl.end()?;
    }
    gl.disable(Cap::Raster(RasterCap::LineStipple))?;
    gl.line_width(1.0)?;
    // Bottom middle: aliased (left) and smooth (right) lines, blended.
    cell(gl, 3, 2, 1, 1, 4)?;
    window_cell(gl, cw, ch)?;
    gl.enable(Cap::Blend)?;
    gl.blend_func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha)?;
    for (side, smooth) in [(0.0f32, false), (156.0, true)] {
        if smooth {
            gl.enable(Cap::Raster(RasterCap::LineSmooth))?;
        }
        for k in 0..9 {
            let a = 0.5 * PI * k as f32 / 8.0;
            gl.line_width(1.0 + 0.5 * (k % 4) as f32)?;
            gl.begin(Primitive::Lines)?;
            gl.color3f(0.4, 1.0, 0.8);
            gl.vertex2f(side + 8.0, 8.0);
            gl.vertex2f(side + 8.0 + 140.0 * a.cos(), 8.0 + 290.0 * a.sin());
            gl.end()?;
        }
        gl.disable(Cap::Raster(RasterCap::LineSmooth))?;
    }
    gl.line_width(1.0)?;
    // Bottom right: aliased (top rows) and smooth (bottom rows) points.
    cell(gl, 3, 2, 2, 1, 4)?;
    window_cell(gl, cw, ch)?;
    for (row, smooth) in [(0, false), (1, true)] {
        if smooth {
            gl.enable(Cap::Raster(RasterCap::PointSmooth))?;
        }
        for k in 0..6 {
            gl.point_size(3.0 + 5.0 * k as f32)?;
            gl.begin(Primitive::Points)?;
            gl.color3f(1.0, 0.5 + 0.08 * k as f32, 0.3);
            gl.vertex2f(
                28.0 + 50.0 * k as f32 + 0.3,
                220.0 - 140.0 * row as f32 + 0.4,
            );
            gl.end()?;
        }
        gl.disable(Cap::Raster(RasterCap::PointSmooth))?;
    }
    gl.point_size(1.0)?;
    gl.disable(Cap::Blend)?;
    gl.disable(Cap::ScissorTest)
}
