//! Bump mapping beside the plain texture, and beside GL's own way: a
//! brick wall under a point light in two places. Per column: the bricks
//! texture alone, lit per pixel (flat: the light only moves a gradient);
//! the same with a height map of the bricks on a GL_BUMP_PARVO unit
//! (Blinn's method: the bevels light up on the light's side and darken on
//! the other, and swap when the light moves); and DOT3 with GL_COMBINE
//! (ARB_texture_env_dot3) of the normal map made from the same heights,
//! the light vector carried per vertex in the primary colour. All three
//! compute ¼ + ¾·max(N·L, 0) times the bricks, so they differ only in
//! where the normal comes from and where L is computed.

use super::bump_textures::brick_heights;
use super::common::cell;
use super::orange::tiled_texture;
use super::Picture;
use crate::textures;
use glam::Vec3;
use parvo::pipeline::{
    BumpMap, CombineRgb, CombineSource, Face, Primitive, RgbOperand, TexEnvMode,
};
use parvo_gl::{
    glu, Cap, ClearMask, Context, GlResult, LightModelParam, LightParam, MaterialParam, MatrixMode,
    TexEnvParam,
};

/// The picture.
pub const BUMP_VS_PLAIN: Picture = Picture {
    name: "bump_vs_plain",
    about: "a brick wall under a point light in two places: the plain texture lit per pixel, a height map on a GL_BUMP_PARVO unit, and DOT3 with GL_COMBINE of the same bricks' normal map",
    size: (1080, 720),
    render,
};

/// Bricks per tile: 4 courses of 2; the wall repeats the tile twice each
/// way.
const TILE: u32 = 128;
const REPEAT: [f32; 2] = [2.0, 2.0];

/// The DOT3 normal map's strength; the height map's scale matches it.
const STRENGTH: f32 = 1.5;

/// The two light positions, in the wall's coordinates (the wall is
/// (−1, −1)–(1, 1) at z = 0): close to it, upper left and lower right.
const LIGHTS: [[f32; 3]; 2] = [[-0.85, 0.75, 0.55], [0.8, -0.65, 0.5]];

/// The wall's tessellation (the DOT3 light vector is per vertex).
const GRID: u32 = 16;

/// The camera: 40° of view, the wall 3.3 in front, turned 20° about y.
fn wall_view(gl: &mut Context) -> GlResult {
    gl.matrix_mode(MatrixMode::Projection)?;
    gl.load_identity()?;
    glu::perspective(gl, 40.0, 1.0, 0.5, 20.0)?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.load_identity()?;
    gl.translatef(0.0, 0.0, -3.3)?;
    gl.rotatef(-20.0, 0.0, 1.0, 0.0)
}

/// The wall as GRID² quads facing +z, tangent +x (s) and bitangent +y
/// (t), (s, t) over [0, 1]² on units 0 .. `units`; with `dot3_light`, each
/// vertex's colour is the unit vector to that light in the wall's tangent
/// space (which is its object space), encoded as ½ + ½L.
fn wall(gl: &mut Context, units: usize, dot3_light: Option<[f32; 3]>) -> GlResult {
    gl.normal3f(0.0, 0.0, 1.0);
    gl.tangent3f(1.0, 0.0, 0.0);
    gl.color3f(1.0, 1.0, 1.0);
    gl.begin(Primitive::Quads)?;
    for j in 0..GRID {
        for i in 0..GRID {
            for (a, b) in [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)] {
                let (s, t) = (a as f32 / GRID as f32, b as f32 / GRID as f32);
                let p = Vec3::new(2.0 * s - 1.0, 2.0 * t - 1.0, 0.0);
                if let Some(light) = dot3_light {
                    let l = (Vec3::from_array(light) - p).normalize();
                    gl.color3f(0.5 + 0.5 * l.x, 0.5 + 0.5 * l.y, 0.5 + 0.5 * l.z);
                }
                for u in 0..units {
                    gl.multi_tex_coord4f(u, s, t, 0.0, 1.0)?;
                }
                gl.vertex3f(p.x, p.y, p.z);
            }
        }
    }
    gl.end()
}

/// GL lighting giving ¼ + ¾·max(N·L, 0) for white: light 0 at `light`
/// (in the wall's coordinates, so given under the wall's modelview),
/// diffuse ¾, no specular; the scene ambient ¼; a white material.
fn wall_lighting(gl: &mut Context, light: [f32; 3]) -> GlResult {
    gl.enable(Cap::Lighting)?;
    gl.enable(Cap::Light(0))?;
    gl.enable(Cap::PerPixelLighting)?;
    gl.light(0, LightParam::Position([light[0], light[1], light[2], 1.0]))?;
    gl.light(0, LightParam::Diffuse([0.75, 0.75, 0.75, 1.0]))?;
    gl.light(0, LightParam::Specular([0.0, 0.0, 0.0, 1.0]))?;
    gl.light_model(LightModelParam::Ambient([0.25, 0.25, 0.25, 1.0]))?;
    gl.material(Face::Front, MaterialParam::AmbientAndDiffuse([1.0; 4]))?;
    gl.material(Face::Front, MaterialParam::Specular([0.0, 0.0, 0.0, 1.0]))
}

/// Turns every unit off and GL lighting with it.
fn reset(gl: &mut Context) -> GlResult {
    for u in 0..3 {
        gl.active_texture(u)?;
        gl.disable(Cap::Texture2D)?;
    }
    gl.active_texture(0)?;
    gl.disable(Cap::Lighting)
}

fn render(gl: &mut Context) -> GlResult {
    gl.clear_color(0.08, 0.08, 0.1, 1.0)?;
    gl.clear(ClearMask::COLOR | ClearMask::DEPTH)?;
    gl.enable(Cap::DepthTest)?;
    let bricks = textures::bricks(TILE);
    let (field, heights) = brick_heights(TILE);
    let normals = textures::normal_map(&field, TILE, STRENGTH);
    for (row, light) in LIGHTS.iter().enumerate() {
        let row = row as u32;

        // The plain texture, lit per pixel.
        cell(gl, 3, 2, 0, row, 4)?;
        reset(gl)?;
        wall_view(gl)?;
        wall_lighting(gl, *light)?;
        gl.active_texture(0)?;
        tiled_texture(gl, TILE, &bricks, REPEAT)?;
        gl.tex_env(TexEnvParam::Mode(TexEnvMode::Modulate))?;
        gl.enable(Cap::Texture2D)?;
        wall(gl, 1, None)?;

        // Bump mapped: the heights on unit 0, the bricks on unit 1.
        cell(gl, 3, 2, 1, row, 4)?;
        reset(gl)?;
        wall_view(gl)?;
        wall_lighting(gl, *light)?;
        gl.active_texture(0)?;
        tiled_texture(gl, TILE, &heights, REPEAT)?;
        gl.tex_env(TexEnvParam::Mode(TexEnvMode::Bump))?;
        gl.tex_env(TexEnvParam::BumpMap(BumpMap::Height))?;
        // Heights in [0, 1] as they are: range 1.
        gl.tex_env(TexEnvParam::BumpScale(2.0 * STRENGTH / TILE as f32))?;
        gl.enable(Cap::Texture2D)?;
        gl.active_texture(1)?;
        tiled_texture(gl, TILE, &bricks, REPEAT)?;
        gl.tex_env(TexEnvParam::Mode(TexEnvMode::Modulate))?;
        gl.enable(Cap::Texture2D)?;
        wall(gl, 2, None)?;

        // DOT3: N·L on unit 0, ¼ + ¾ of it on unit 1, the bricks on unit 2.
        cell(gl, 3, 2, 2, row, 4)?;
        reset(gl)?;
        wall_view(gl)?;
        dot3_units(gl, &normals, &bricks)?;
        wall(gl, 3, Some(*light))?;
    }
    reset(gl)
}

/// Unit 0: GL_DOT3_RGB of the normal map and the primary colour; unit 1:
/// GL_INTERPOLATE of the previous result and white by the constant's
/// alpha ¾ (¼ + ¾·N·L); unit 2: GL_MODULATE by the bricks.
fn dot3_units(gl: &mut Context, normals: &[u8], bricks: &[u8]) -> GlResult {
    gl.active_texture(0)?;
    tiled_texture(gl, TILE, normals, REPEAT)?;
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Combine))?;
    gl.tex_env(TexEnvParam::CombineRgb(CombineRgb::Dot3Rgb))?;
    gl.tex_env(TexEnvParam::RgbSource(0, CombineSource::Texture))?;
    gl.tex_env(TexEnvParam::RgbOperand(0, RgbOperand::SrcColor))?;
    gl.tex_env(TexEnvParam::RgbSource(1, CombineSource::PrimaryColor))?;
    gl.tex_env(TexEnvParam::RgbOperand(1, RgbOperand::SrcColor))?;
    gl.enable(Cap::Texture2D)?;
    gl.active_texture(1)?;
    // A complete texture for the unit to be enabled; it is not read.
    tiled_texture(gl, 1, &[255; 4], [1.0, 1.0])?;
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Combine))?;
    gl.tex_env(TexEnvParam::Color([1.0, 1.0, 1.0, 0.75]))?;
    gl.tex_env(TexEnvParam::CombineRgb(CombineRgb::Interpolate))?;
    gl.tex_env(TexEnvParam::RgbSource(0, CombineSource::Previous))?;
    gl.tex_env(TexEnvParam::RgbOperand(0, RgbOperand::SrcColor))?;
    gl.tex_env(TexEnvParam::RgbSource(1, CombineSource::Constant))?;
    gl.tex_env(TexEnvParam::RgbOperand(1, RgbOperand::SrcColor))?;
    gl.tex_env(TexEnvParam::RgbSource(2, CombineSource::Constant))?;
    gl.tex_env(TexEnvParam::RgbOperand(2, RgbOperand::SrcAlpha))?;
    gl.enable(Cap::Texture2D)?;
    gl.active_texture(2)?;
    tiled_texture(gl, TILE, bricks, REPEAT)?;
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Modulate))?;
    gl.enable(Cap::Texture2D)?;
    gl.active_texture(0)
}
