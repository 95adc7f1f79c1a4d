//! Per-vertex beside per-pixel lighting on a coarse sphere (12 x 8
//! quads): the same GL lights and material, evaluated at the vertices and
//! interpolated (GL's Gouraud shading, left), or evaluated at every pixel
//! from the interpolated normal and eye position
//! (GL_PER_PIXEL_LIGHTING_PARVO, right). The light is placed so that the
//! highlight's peak falls in the middle of a facet, between vertices:
//! Gouraud shading misses it (and draws the facets' outline in the
//! diffuse shading), per-pixel lighting finds it round.

use super::common::cell;
use super::shapes::sphere;
use super::Picture;
use glam::{Mat3, Vec3};
use parvo::pipeline::Face;
use parvo_gl::{
    glu, Cap, ClearMask, Context, GlResult, LightModelParam, LightParam, MaterialParam, MatrixMode,
};
use std::f32::consts::{PI, TAU};

/// The picture.
pub const PER_VERTEX_VS_PER_PIXEL: Picture = Picture {
    name: "lighting_per_vertex_vs_per_pixel",
    about: "a coarse sphere (12 x 8 quads), one light, a shiny material: lit per vertex (Gouraud, left) and per pixel (GL_PER_PIXEL_LIGHTING_PARVO, right)",
    size: (800, 400),
    render,
};

const SLICES: u32 = 12;
const STACKS: u32 = 8;

/// The sphere's turn: 60° about x then 10° about z (so its pole leans to
/// the viewer and no facet edge runs straight across the picture).
fn turn() -> Mat3 {
    Mat3::from_rotation_x(-60f32.to_radians()) * Mat3::from_rotation_z(10f32.to_radians())
}

/// The direction to the light (eye space) that puts the infinite viewer's
/// highlight on the middle of facet (i, j): the direction (0, 0, 1)
/// mirrored about that point's normal, so that ĥ is the normal there.
fn light_for_facet(i: u32, j: u32) -> Vec3 {
    let u = TAU * (i as f32 + 0.5) / SLICES as f32;
    let v = PI * (j as f32 + 0.5) / STACKS as f32 - PI / 2.0;
    let n = turn() * Vec3::new(v.cos() * u.cos(), v.cos() * u.sin(), v.sin());
    let e = Vec3::Z;
    (2.0 * n.dot(e) * n - e).normalize()
}

fn render(gl: &mut Context) -> GlResult {
    gl.clear_color(0.08, 0.08, 0.1, 1.0)?;
    gl.clear(ClearMask::COLOR | ClearMask::DEPTH)?;
    gl.enable(Cap::DepthTest)?;
    gl.enable(Cap::CullFace)?;
    gl.enable(Cap::Lighting)?;
    gl.enable(Cap::Light(0))?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.load_identity()?;
    let l = light_for_facet(7, 6);
    gl.light(0, LightParam::Position([l.x, l.y, l.z, 0.0]))?;
    gl.light(0, LightParam::Diffuse([0.9, 0.9, 0.9, 1.0]))?;
    gl.light(0, LightParam::Specular([1.0, 1.0, 1.0, 1.0]))?;
    gl.light_model(LightModelParam::Ambient([0.15, 0.15, 0.18, 1.0]))?;
    gl.material(
        Face::Front,
        MaterialParam::AmbientAndDiffuse([0.15, 0.35, 0.85, 1.0]),
    )?;
    gl.material(Face::Front, MaterialParam::Specular([0.9, 0.9, 0.9, 1.0]))?;
    gl.material(Face::Front, MaterialParam::Shininess(60.0))?;
    for col in 0..2 {
        cell(gl, 2, 1, col, 0, 4)?;
        if col == 1 {
            gl.enable(Cap::PerPixelLighting)?;
        }
        gl.matrix_mode(MatrixMode::Projection)?;
        gl.load_identity()?;
        glu::perspective(gl, 30.0, 1.0, 1.0, 20.0)?;
        gl.matrix_mode(MatrixMode::Modelview)?;
        gl.load_identity()?;
        gl.translatef(0.0, 0.0, -4.6)?;
        gl.rotatef(-60.0, 1.0, 0.0, 0.0)?;
        gl.rotatef(10.0, 0.0, 0.0, 1.0)?;
        sphere(gl, 1.0, SLICES, STACKS, None)?;
    }
    gl.disable(Cap::PerPixelLighting)
}
