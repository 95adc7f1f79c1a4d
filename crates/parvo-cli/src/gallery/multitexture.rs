//! Multitexture (GL 1.5 §3.8.17, §3.13): units applied in order, each
//! taking the previous unit's result. A brick wall times a light map on
//! two units; and DOT3 bump mapping with GL_COMBINE (ARB_texture_env_dot3):
//! unit 0 computes N·L from a normal map and the light vector carried in
//! the primary colour, unit 1 adds an ambient term, unit 2 multiplies by
//! the surface colour — the lecture's orange with its dimples from a bump
//! map.

use super::common::{cell, texture_rgba8};
use super::Picture;
use crate::textures;
use glam::Vec3;
use parvo::pipeline::{CombineRgb, CombineSource, Primitive, RgbOperand, TexEnvMode};
use parvo::texture::{MagFilter, MinFilter, Wrap};
use parvo_gl::{glu, Cap, ClearMask, Context, GlResult, MatrixMode, TexEnvParam};
use std::f32::consts::{PI, TAU};

/// Base texture times light map.
pub const LIGHT_MAP: Picture = Picture {
    name: "multitexture_light_map",
    about: "two units: a brick texture (left), a 16x16 light map (middle), their product in one pass (right)",
    size: (960, 320),
    render: render_light_map,
};

/// DOT3 bump mapping.
pub const DOT3: Picture = Picture {
    name: "combine_dot3",
    about: "GL_COMBINE on three units: DOT3_RGB of a normal map and the light in the primary colour, INTERPOLATE for ambient + diffuse, MODULATE by the colour; flat, and the lecture's orange",
    size: (960, 480),
    render: render_dot3,
};

fn wall_view(gl: &mut Context) -> GlResult {
    gl.matrix_mode(MatrixMode::Projection)?;
    gl.load_identity()?;
    glu::perspective(gl, 40.0, 1.0, 0.5, 20.0)?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.load_identity()?;
    gl.translatef(0.0, 0.0, -3.4)?;
    gl.rotatef(-25.0, 0.0, 1.0, 0.0)
}

/// The wall (−1, −1)–(1, 1): unit 0's (s, t) repeat the bricks four
/// times, unit 1's cover the light map once.
fn wall(gl: &mut Context) -> GlResult {
    gl.color3f(1.0, 1.0, 1.0);
    gl.begin(Primitive::Quads)?;
    for (x, y) in [(-1.0f32, -1.0f32), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        let (s, t) = ((x + 1.0) / 2.0, (y + 1.0) / 2.0);
        gl.multi_tex_coord4f(0, 4.0 * s, 4.0 * t, 0.0, 1.0)?;
        gl.multi_tex_coord4f(1, s, t, 0.0, 1.0)?;
        gl.vertex2f(x, y);
    }
    gl.end()
}

fn render_light_map(gl: &mut Context) -> GlResult {
    gl.clear_color(0.08, 0.08, 0.1, 1.0)?;
    gl.clear(ClearMask::COLOR)?;
    let bricks = textures::bricks(128);
    let light = textures::light_map(16);
    gl.active_texture(0)?;
    texture_rgba8(
        gl,
        128,
        &bricks,
        MinFilter::Linear,
        MagFilter::Linear,
        Wrap::Repeat,
    )?;
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Modulate))?;
    gl.active_texture(1)?;
    texture_rgba8(
        gl,
        16,
        &light,
        MinFilter::Linear,
        MagFilter::Linear,
        Wrap::ClampToEdge,
    )?;
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Modulate))?;
    for (col, units) in [[true, false], [false, true], [true, true]]
        .iter()
        .enumerate()
    {
        cell(gl, 3, 1, col as u32, 0, 4)?;
        for (unit, on) in units.iter().enumerate() {
            gl.active_texture(unit)?;
            if *on {
                gl.enable(Cap::Texture2D)?;
            } else {
                gl.disable(Cap::Texture2D)?;
            }
        }
        wall_view(gl)?;
        wall(gl)?;
    }
    gl.active_texture(0)
}

/// The light vector (x, y, z in [−1, 1]) as a colour, 0.5 + 0.5 v.
fn encode(v: Vec3) -> [f32; 3] {
    let v = v.normalize_or_zero();
    [0.5 + 0.5 * v.x, 0.5 + 0.5 * v.y, 0.5 + 0.5 * v.z]
}

/// Unit 0: N·L (GL_DOT3_RGB of the normal-map texel and the primary
/// colour); unit 1: ¼ + ¾ N·L (GL_INTERPOLATE between the previous result
/// and white by the constant's alpha: ambient plus diffuse); unit 2: times
/// the colour texture (GL_MODULATE with the previous result).
fn dot3_units(gl: &mut Context, color: &[u8], color_size: u32) -> GlResult {
    gl.active_texture(0)?;
    let normals = textures::dimples(128);
    texture_rgba8(
        gl,
        128,
        &normals,
        MinFilter::LinearMipmapLinear,
        MagFilter::Linear,
        Wrap::Repeat,
    )?;
    gl.generate_mipmap(parvo_gl::TextureTarget::Texture2D)?;
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Combine))?;
    gl.tex_env(TexEnvParam::CombineRgb(CombineRgb::Dot3Rgb))?;
    gl.tex_env(TexEnvParam::RgbSource(0, CombineSource::Texture))?;
    gl.tex_env(TexEnvParam::RgbOperand(0, RgbOperand::SrcColor))?;
    gl.tex_env(TexEnvParam::RgbSource(1, CombineSource::PrimaryColor))?;
    gl.tex_env(TexEnvParam::RgbOperand(1, RgbOperand::SrcColor))?;
    gl.enable(Cap::Texture2D)?;

    // Unit 1 needs a complete texture to be enabled; it does not read it.
    gl.active_texture(1)?;
    texture_rgba8(
        gl,
        1,
        &[255; 4],
        MinFilter::Nearest,
        MagFilter::Nearest,
        Wrap::Repeat,
    )?;
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Combine))?;
    gl.tex_env(TexEnvParam::Color([1.0, 1.0, 1.0, 0.75]))?;
    gl.tex_env(TexEnvParam::CombineRgb(CombineRgb::Interpolate))?;
    gl.tex_env(TexEnvParam::RgbSource(0, CombineSource::Previous))?;
    gl.tex_env(TexEnvParam::RgbSource(1, CombineSource::Constant))?;
    gl.tex_env(TexEnvParam::RgbSource(2, CombineSource::Constant))?;
    gl.tex_env(TexEnvParam::RgbOperand(2, RgbOperand::SrcAlpha))?;
    gl.enable(Cap::Texture2D)?;

    gl.active_texture(2)?;
    texture_rgba8(
        gl,
        color_size,
        color,
        MinFilter::Linear,
        MagFilter::Linear,
        Wrap::Repeat,
    )?;
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Modulate))?;
    gl.enable(Cap::Texture2D)?;
    gl.active_texture(0)
}

fn render_dot3(gl: &mut Context) -> GlResult {
    gl.clear_color(0.08, 0.08, 0.1, 1.0)?;
    gl.clear(ClearMask::COLOR | ClearMask::DEPTH)?;
    gl.enable(Cap::DepthTest)?;
    let orange = textures::checker(4, 1, [255, 150, 40, 255], [255, 150, 40, 255]);
    dot3_units(gl, &orange, 4)?;

    // A flat tile lit from the upper left: tangent space is the quad's
    // (s, t, n), so the light vector is the same at every vertex.
    cell(gl, 2, 1, 0, 0, 4)?;
    gl.matrix_mode(MatrixMode::Projection)?;
    gl.load_identity()?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.load_identity()?;
    let [r, g, b] = encode(Vec3::new(-0.6, 0.5, 0.6));
    gl.color3f(r, g, b);
    gl.begin(Primitive::Quads)?;
    for (x, y) in [(-0.9f32, -0.9f32), (0.9, -0.9), (0.9, 0.9), (-0.9, 0.9)] {
        gl.multi_tex_coord4f(0, (x + 0.9) * 0.8, (y + 0.9) * 0.8, 0.0, 1.0)?;
        gl.multi_tex_coord4f(2, 0.5, 0.5, 0.0, 1.0)?;
        gl.vertex2f(x, y);
    }
    gl.end()?;

    // The orange: per vertex, the light vector in the sphere's tangent
    // space (dP/du, dP/dv, n), as fixed-function DOT3 programs compute it.
    cell(gl, 2, 1, 1, 0, 4)?;
    gl.matrix_mode(MatrixMode::Projection)?;
    gl.load_identity()?;
    glu::perspective(gl, 35.0, 1.0, 1.0, 20.0)?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.load_identity()?;
    gl.translatef(0.0, 0.0, -4.2)?;
    gl.rotatef(-70.0, 1.0, 0.0, 0.0)?;
    // Towards the light, in the sphere's object space (upper left front
    // of the viewer, after the −70° turn about x).
    let light = glam::Mat3::from_rotation_x(70f32.to_radians()) * Vec3::new(-0.5, 0.6, 0.7);
    orange_sphere(gl, 1.2, light.normalize(), 96, 48)
}

/// A sphere about z of `radius` in `slices` x `stacks` quads with the
/// tangent-space light vector in each vertex's colour; the normal map
/// repeats 6 times around and 3 times from pole to pole.
fn orange_sphere(gl: &mut Context, radius: f32, light: Vec3, slices: u32, stacks: u32) -> GlResult {
    let at = |i: u32, j: u32| {
        let u = TAU * i as f32 / slices as f32;
        // Keep away from the poles, where the tangent frame degenerates.
        let v = (PI * j as f32 / stacks as f32 - PI / 2.0).clamp(-1.55, 1.55);
        let n = Vec3::new(v.cos() * u.cos(), v.cos() * u.sin(), v.sin());
        let tangent = Vec3::new(-u.sin(), u.cos(), 0.0);
        let bitangent = n.cross(tangent);
        let l = Vec3::new(light.dot(tangent), light.dot(bitangent), light.dot(n));
        (
            n * radius,
            l,
            [
                6.0 * i as f32 / slices as f32,
                3.0 * j as f32 / stacks as f32,
            ],
        )
    };
    gl.begin(Primitive::Quads)?;
    for i in 0..slices {
        for j in 0..stacks {
            for (a, b) in [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)] {
                let (p, l, st) = at(a, b);
                let [r, g, bl] = encode(l);
                gl.color3f(r, g, bl);
                gl.multi_tex_coord4f(0, st[0], st[1], 0.0, 1.0)?;
                gl.multi_tex_coord4f(2, 0.5, 0.5, 0.0, 1.0)?;
                gl.vertex3f(p.x, p.y, p.z);
            }
        }
    }
    gl.end()
}
