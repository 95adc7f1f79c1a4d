//! The lecture's orange in its three steps (part two, "Modeling an
//! Orange"): an orange-coloured sphere, too simple; the sphere with a
//! picture of orange peel pasted on, still smooth; and the peel's dimples
//! from a bump map, "altering normal vectors during the rendering
//! process". GL lighting throughout, per pixel (the bump unit needs it;
//! the first two steps use GL_PER_PIXEL_LIGHTING_PARVO so that the steps
//! differ only in what the lecture adds).

use super::bump_textures::{dimple_heights, orange_peel};
use super::common::{cell, texture_rgba8};
use super::shapes::sphere_on;
use super::Picture;
use parvo::pipeline::{BumpMap, ColorControl, Face, TexEnvMode};
use parvo::texture::{MagFilter, MinFilter, Wrap};
use parvo_gl::{
    glu, Cap, ClearMask, Context, GlResult, LightModelParam, LightParam, MaterialParam, MatrixMode,
    TexEnvParam, TextureTarget,
};

/// The picture.
pub const LECTURE_ORANGE: Picture = Picture {
    name: "lecture_orange",
    about: "the lecture's orange in three steps, lit per pixel: an orange sphere; with an orange-peel texture; with the peel's dimples from a height map (GL_BUMP_PARVO)",
    size: (1200, 400),
    render,
};

/// The side of the peel's tiles, in texels.
pub(crate) const TILE: u32 = 128;

/// How often the tile repeats around the sphere and from pole to pole
/// (about square on the surface at the equator, where one turn is twice
/// the meridian).
pub(crate) const REPEAT: [f32; 2] = [8.0, 4.0];

/// The normal-map strength of the DOT3 orange (`combine_dot3`); the
/// height map's bump scale matches it ([`dimple_heights`]).
pub(crate) const STRENGTH: f32 = 1.2;

/// The orange's dimples: smaller than the DOT3 map's (their radii times
/// this), as steep as a fraction of them.
const RADIUS: f32 = 0.75;
const DEPTH: f32 = 0.6;

/// One white light up and to the left in front of the viewer (given in
/// eye space), a dim blue-grey ambient, the specular part added after
/// texturing (GL_SEPARATE_SPECULAR_COLOR: white highlights on the coloured
/// peel), every pixel lit.
pub(crate) fn light_the_scene(gl: &mut Context, position: [f32; 4]) -> GlResult {
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.push_matrix()?;
    gl.load_identity()?;
    gl.enable(Cap::Lighting)?;
    gl.enable(Cap::Light(0))?;
    gl.light(0, LightParam::Position(position))?;
    gl.light(0, LightParam::Diffuse([1.0, 0.97, 0.92, 1.0]))?;
    gl.light(0, LightParam::Specular([0.9, 0.9, 0.9, 1.0]))?;
    gl.light_model(LightModelParam::Ambient([0.14, 0.14, 0.17, 1.0]))?;
    gl.light_model(LightModelParam::ColorControl(
        ColorControl::SeparateSpecularColor,
    ))?;
    gl.enable(Cap::PerPixelLighting)?;
    gl.pop_matrix()
}

/// The peel's material: white under a texture (GL_MODULATE gives the
/// texture's colour), or `color`; a waxy highlight.
pub(crate) fn peel_material(gl: &mut Context, color: [f32; 4]) -> GlResult {
    gl.material(Face::Front, MaterialParam::AmbientAndDiffuse(color))?;
    gl.material(Face::Front, MaterialParam::Specular([0.4, 0.4, 0.38, 1.0]))?;
    gl.material(Face::Front, MaterialParam::Shininess(28.0))
}

/// A mipmapped, repeating texture from RGBA8 rows on the active unit,
/// with the texture matrix repeating it `repeat` times in s and t.
pub(crate) fn tiled_texture(
    gl: &mut Context,
    size: u32,
    rgba: &[u8],
    repeat: [f32; 2],
) -> GlResult<u32> {
    let name = texture_rgba8(
        gl,
        size,
        rgba,
        MinFilter::LinearMipmapLinear,
        MagFilter::Linear,
        Wrap::Repeat,
    )?;
    gl.generate_mipmap(TextureTarget::Texture2D)?;
    gl.matrix_mode(MatrixMode::Texture)?;
    gl.load_identity()?;
    gl.scalef(repeat[0], repeat[1], 1.0)?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    Ok(name)
}

/// Makes unit `unit` a bump unit with the height map of the dimples
/// (their radii times `radius`; GL_BUMP_PARVO, GL_HEIGHT_MAP_PARVO), `depth` times as deep as the DOT3
/// normal map (its scale for unit tangents: 2·k·range/size, k the normal
/// map's strength, [`dimple_heights`]).
pub(crate) fn dimple_bump_unit(gl: &mut Context, unit: usize, radius: f32, depth: f32) -> GlResult {
    let (heights, range) = dimple_heights(TILE, radius);
    gl.active_texture(unit)?;
    tiled_texture(gl, TILE, &heights, REPEAT)?;
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Bump))?;
    gl.tex_env(TexEnvParam::BumpMap(BumpMap::Height))?;
    gl.tex_env(TexEnvParam::BumpScale(
        depth * 2.0 * STRENGTH * range / TILE as f32,
    ))?;
    gl.enable(Cap::Texture2D)?;
    gl.active_texture(0)
}

/// The camera on the orange: 30° of view, the sphere of radius 1.2 at
/// 4.3 in front, turned 70° about x so that its north pole leans towards
/// the viewer from the top.
pub(crate) fn orange_view(gl: &mut Context) -> GlResult {
    gl.matrix_mode(MatrixMode::Projection)?;
    gl.load_identity()?;
    glu::perspective(gl, 36.0, 1.0, 1.0, 20.0)?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.load_identity()?;
    gl.translatef(0.0, 0.0, -4.3)?;
    gl.rotatef(-100.0, 1.0, 0.0, 0.0)?;
    gl.rotatef(20.0, 0.0, 0.0, 1.0)
}

/// The orange's sphere: 96 x 48 quads, (s, t) on units 0 .. `units`.
pub(crate) fn orange_sphere(gl: &mut Context, units: usize) -> GlResult {
    sphere_on(gl, 1.2, 96, 48, None, units)
}

fn render(gl: &mut Context) -> GlResult {
    gl.clear_color(0.08, 0.08, 0.1, 1.0)?;
    gl.clear(ClearMask::COLOR | ClearMask::DEPTH)?;
    gl.enable(Cap::DepthTest)?;
    light_the_scene(gl, [-0.5, 0.55, 0.7, 0.0])?;
    let peel = orange_peel(TILE, RADIUS);

    // 1. An orange-coloured sphere.
    cell(gl, 3, 1, 0, 0, 4)?;
    peel_material(gl, [1.0, 0.5, 0.06, 1.0])?;
    orange_view(gl)?;
    orange_sphere(gl, 1)?;

    // 2. A picture of orange peel pasted on: unit 0 modulates the lit
    //    white by the peel's colour.
    cell(gl, 3, 1, 1, 0, 4)?;
    peel_material(gl, [1.0; 4])?;
    gl.active_texture(0)?;
    tiled_texture(gl, TILE, &peel, REPEAT)?;
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Modulate))?;
    gl.enable(Cap::Texture2D)?;
    orange_view(gl)?;
    orange_sphere(gl, 1)?;

    // 3. The dimples: unit 0 perturbs the normal from the height map,
    //    unit 1 modulates the lit colour by the peel.
    cell(gl, 3, 1, 2, 0, 4)?;
    dimple_bump_unit(gl, 0, RADIUS, DEPTH)?;
    gl.active_texture(1)?;
    tiled_texture(gl, TILE, &peel, REPEAT)?;
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Modulate))?;
    gl.enable(Cap::Texture2D)?;
    gl.active_texture(0)?;
    orange_view(gl)?;
    orange_sphere(gl, 2)
}
