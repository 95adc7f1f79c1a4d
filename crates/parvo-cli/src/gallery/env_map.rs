//! Environment maps made from a rendered scene (GL 1.5 §3.8.2 copies,
//! §3.8.6 cube maps, §2.11.4 GL_REFLECTION_MAP and GL_SPHERE_MAP).
//!
//! A lit room is rendered six times from its centre, once per cube face
//! (a 90° gluPerspective looking down each axis with the face's "up" of
//! table 3.19), and each view is taken into its face with
//! glCopyTexImage2D. A sphere map for the final camera is then resampled
//! from that cube map: a grid over the map's disc whose texture
//! coordinates are, per vertex, the world direction the mirror ball
//! reflects the view into there, drawn with the cube map and copied into a
//! 2D texture. Finally a mirror sphere and a ring in the room reflect the
//! cube map (GL_REFLECTION_MAP, the texture matrix taking eye-space
//! directions back to the world) beside the same with the sphere map
//! (GL_SPHERE_MAP) — which is right only for the view it was made for, and
//! smears where the map's rim (the direction straight away from the eye)
//! is stretched around the silhouette.

use super::common::cell;
use super::shapes::{cube, floor, sphere, torus, wall, Shade};
use super::Picture;
use crate::textures;
use glam::{Mat4, Vec3};
use parvo::pipeline::{ColorMaterialMode, CompareFunc, Face, Primitive, TexEnvMode};
use parvo::texture::{BaseFormat, CubeFace, MagFilter, MinFilter, Wrap};
use parvo_gl::{
    glu, Cap, ClearMask, Context, CopyFormat, GlResult, LightParam, MatrixMode, TexEnvParam,
    TexGenCoord, TexGenFunction, TexGenParam, TexParam, TextureTarget,
};

/// The picture.
pub const PICTURE: Picture = Picture {
    name: "env_map_from_scene",
    about: "a cube map rendered from a lit room (six views copied into the faces) and a sphere map resampled from it: mirror objects with GL_REFLECTION_MAP (left) and GL_SPHERE_MAP (right); below, the captured faces and the sphere map",
    size: (960, 960),
    render,
};

/// Side of each captured face.
const FACE: i32 = 128;
/// Side of the resampled sphere map.
const SPHERE_MAP: i32 = 256;
/// The final camera.
const EYE: [f32; 3] = [0.3, 0.7, 3.2];

/// The view matrix of the final camera (gluLookAt at the room's centre).
fn view() -> Mat4 {
    Mat4::look_at_rh(Vec3::from(EYE), Vec3::ZERO, Vec3::Y)
}

/// Per face, the direction a capture looks along and its "up": the
/// face's −t axis of table 3.19 (window y grows with t).
pub fn face_camera(face: CubeFace) -> ([f32; 3], [f32; 3]) {
    match face {
        CubeFace::PositiveX => ([1.0, 0.0, 0.0], [0.0, -1.0, 0.0]),
        CubeFace::NegativeX => ([-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]),
        CubeFace::PositiveY => ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
        CubeFace::NegativeY => ([0.0, -1.0, 0.0], [0.0, 0.0, -1.0]),
        CubeFace::PositiveZ => ([0.0, 0.0, 1.0], [0.0, -1.0, 0.0]),
        CubeFace::NegativeZ => ([0.0, 0.0, -1.0], [0.0, -1.0, 0.0]),
    }
}

/// A flat material colour for GL_COLOR_MATERIAL (the shapes' colour with
/// no baked-in shading).
fn paint(color: [f32; 3]) -> Shade {
    Shade {
        color,
        light: [0.0, 1.0, 0.0],
        ambient: 1.0,
    }
}

/// The room around the origin, lit by a lamp under its ceiling: a
/// checkered floor, four walls of their own colours, a ceiling, and a few
/// objects along the walls. The modelview holds the camera's view.
fn room(gl: &mut Context, floor_tex: u32) -> GlResult {
    gl.enable(Cap::Lighting)?;
    gl.enable(Cap::Light(0))?;
    gl.enable(Cap::ColorMaterial)?;
    gl.enable(Cap::Normalize)?;
    gl.color_material(Face::FrontAndBack, ColorMaterialMode::AmbientAndDiffuse)?;
    gl.light(0, LightParam::Position([0.0, 2.6, 0.5, 1.0]))?;
    gl.light(0, LightParam::Diffuse([0.9, 0.88, 0.8, 1.0]))?;
    gl.light(0, LightParam::Ambient([0.25, 0.25, 0.27, 1.0]))?;
    gl.light(0, LightParam::QuadraticAttenuation(0.02))?;

    // The floor, checkered, its texture modulating the lit colour.
    gl.bind_texture(TextureTarget::Texture2D, floor_tex)?;
    gl.enable(Cap::Texture2D)?;
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Modulate))?;
    gl.push_matrix()?;
    gl.translatef(0.0, -1.5, 0.0)?;
    floor(gl, 4.0, 16, Some(&paint([0.9, 0.9, 0.9])))?;
    gl.pop_matrix()?;
    gl.disable(Cap::Texture2D)?;

    // Walls (each `wall` faces +z from z = 0: turned about y into place)
    // and the ceiling.
    let walls: [(f32, [f32; 3]); 4] = [
        (0.0, [0.55, 0.7, 0.95]),
        (90.0, [0.95, 0.6, 0.5]),
        (180.0, [0.95, 0.9, 0.6]),
        (-90.0, [0.6, 0.9, 0.6]),
    ];
    for (angle, color) in walls {
        gl.push_matrix()?;
        gl.rotatef(angle, 0.0, 1.0, 0.0)?;
        gl.translatef(0.0, -1.5, -4.0)?;
        wall(gl, 4.0, 5.0, 12, Some(&paint(color)))?;
        gl.pop_matrix()?;
    }
    gl.push_matrix()?;
    gl.translatef(0.0, 3.5, 0.0)?;
    gl.rotatef(180.0, 1.0, 0.0, 0.0)?;
    floor(gl, 4.0, 8, Some(&paint([0.85, 0.85, 0.85])))?;
    gl.pop_matrix()?;

    // Objects along the walls.
    let objects: [([f32; 3], [f32; 3], u8); 5] = [
        ([2.6, -0.9, -2.6], [0.9, 0.2, 0.15], 0),
        ([-2.6, -0.7, -2.3], [0.95, 0.8, 0.1], 1),
        ([2.4, -1.1, 2.4], [0.2, 0.75, 0.3], 2),
        ([-2.5, -0.9, 2.5], [0.2, 0.35, 0.9], 0),
        ([0.0, -0.7, -3.0], [0.8, 0.3, 0.8], 1),
    ];
    for (at, color, shape) in objects {
        gl.push_matrix()?;
        gl.translatef(at[0], at[1], at[2])?;
        match shape {
            0 => cube(gl, 0.6, Some(&paint(color)))?,
            1 => sphere(gl, 0.8, 32, 16, Some(&paint(color)))?,
            _ => {
                gl.rotatef(-90.0, 1.0, 0.0, 0.0)?;
                torus(gl, 0.5, 0.2, 32, 16, Some(&paint(color)))?;
            }
        }
        gl.pop_matrix()?;
    }
    gl.disable(Cap::ColorMaterial)?;
    gl.disable(Cap::Lighting)
}

/// The room seen from its centre down each axis, copied into the faces of
/// a new cube map (mipmapped by GL_GENERATE_MIPMAP). Returns its name.
fn capture_cube(gl: &mut Context, floor_tex: u32) -> GlResult<u32> {
    let name = gl.gen_textures(1)?[0];
    gl.bind_texture(TextureTarget::CubeMap, name)?;
    gl.tex_parameter(TextureTarget::CubeMap, TexParam::GenerateMipmap(true))?;
    gl.tex_parameter(
        TextureTarget::CubeMap,
        TexParam::MinFilter(MinFilter::LinearMipmapLinear),
    )?;
    gl.tex_parameter(
        TextureTarget::CubeMap,
        TexParam::MagFilter(MagFilter::Linear),
    )?;
    for wrap in [
        TexParam::WrapS(Wrap::ClampToEdge),
        TexParam::WrapT(Wrap::ClampToEdge),
    ] {
        gl.tex_parameter(TextureTarget::CubeMap, wrap)?;
    }
    gl.viewport(0, 0, FACE, FACE)?;
    gl.scissor(0, 0, FACE, FACE)?;
    for face in CubeFace::ALL {
        gl.clear(ClearMask::COLOR | ClearMask::DEPTH)?;
        gl.matrix_mode(MatrixMode::Projection)?;
        gl.load_identity()?;
        glu::perspective(gl, 90.0, 1.0, 0.1, 20.0)?;
        gl.matrix_mode(MatrixMode::Modelview)?;
        gl.load_identity()?;
        let (d, up) = face_camera(face);
        glu::look_at(
            gl,
            0.0,
            0.0,
            0.0,
            d[0] as f64,
            d[1] as f64,
            d[2] as f64,
            up[0] as f64,
            up[1] as f64,
            up[2] as f64,
        )?;
        room(gl, floor_tex)?;
        gl.bind_texture(TextureTarget::CubeMap, name)?;
        gl.copy_tex_image_2d(
            TextureTarget::CubeMapFace(face),
            0,
            CopyFormat::Color(BaseFormat::Rgb),
            0,
            0,
            FACE,
            FACE,
            0,
        )?;
    }
    Ok(name)
}

/// The world direction the mirror ball of a sphere map reflects the view
/// into at map point (x, y) in [−1, 1]² (clamped to the disc): the
/// eye-space reflection of GL 1.5 equation 2.20 run backwards, taken to
/// the world by the inverse of the view's rotation.
fn sphere_map_direction(x: f32, y: f32, eye_to_world: &Mat4) -> Vec3 {
    let d = (x * x + y * y).sqrt();
    let (x, y) = if d > 0.999 {
        (x * 0.999 / d, y * 0.999 / d)
    } else {
        (x, y)
    };
    let n = Vec3::new(x, y, (1.0 - x * x - y * y).max(0.0).sqrt());
    let r = Vec3::new(2.0 * n.x * n.z, 2.0 * n.y * n.z, 2.0 * n.z * n.z - 1.0);
    eye_to_world.transform_vector3(r)
}

/// The sphere map for the final camera, resampled from cube map `cube`:
/// a 64x64 grid over the map whose vertices carry their world directions
/// as (s, t, r), drawn with the cube map and copied into a new 2D texture.
fn resample_sphere_map(gl: &mut Context, cube: u32) -> GlResult<u32> {
    let eye_to_world = view().inverse();
    gl.viewport(0, 0, SPHERE_MAP, SPHERE_MAP)?;
    gl.scissor(0, 0, SPHERE_MAP, SPHERE_MAP)?;
    gl.clear(ClearMask::COLOR | ClearMask::DEPTH)?;
    gl.matrix_mode(MatrixMode::Projection)?;
    gl.load_identity()?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.load_identity()?;
    gl.bind_texture(TextureTarget::CubeMap, cube)?;
    gl.enable(Cap::TextureCubeMap)?;
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Replace))?;
    let n = 64;
    gl.begin(Primitive::Quads)?;
    for j in 0..n {
        for i in 0..n {
            for (a, b) in [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)] {
                let x = 2.0 * a as f32 / n as f32 - 1.0;
                let y = 2.0 * b as f32 / n as f32 - 1.0;
                let d = sphere_map_direction(x, y, &eye_to_world);
                gl.tex_coord3f(d.x, d.y, d.z);
                gl.vertex2f(x, y);
            }
        }
    }
    gl.end()?;
    gl.disable(Cap::TextureCubeMap)?;
    let name = gl.gen_textures(1)?[0];
    gl.bind_texture(TextureTarget::Texture2D, name)?;
    gl.tex_parameter(TextureTarget::Texture2D, TexParam::GenerateMipmap(true))?;
    gl.tex_parameter(
        TextureTarget::Texture2D,
        TexParam::MinFilter(MinFilter::LinearMipmapLinear),
    )?;
    gl.tex_parameter(TextureTarget::Texture2D, TexParam::WrapS(Wrap::ClampToEdge))?;
    gl.tex_parameter(TextureTarget::Texture2D, TexParam::WrapT(Wrap::ClampToEdge))?;
    gl.copy_tex_image_2d(
        TextureTarget::Texture2D,
        0,
        CopyFormat::Color(BaseFormat::Rgb),
        0,
        0,
        SPHERE_MAP,
        SPHERE_MAP,
        0,
    )?;
    Ok(name)
}

/// The final camera on the projection and modelview stacks.
fn camera(gl: &mut Context) -> GlResult {
    gl.matrix_mode(MatrixMode::Projection)?;
    gl.load_identity()?;
    glu::perspective(gl, 55.0, 1.0, 0.1, 20.0)?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.load_identity()?;
    let [ex, ey, ez] = EYE.map(f64::from);
    glu::look_at(gl, ex, ey, ez, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
}

/// The mirror objects at the room's centre: a sphere and a tilted ring.
fn mirrors(gl: &mut Context) -> GlResult {
    sphere(gl, 0.55, 64, 32, None)?;
    gl.push_matrix()?;
    gl.rotatef(-65.0, 1.0, 0.0, 0.0)?;
    gl.rotatef(20.0, 0.0, 1.0, 0.0)?;
    torus(gl, 1.0, 0.16, 96, 24, None)?;
    gl.pop_matrix()
}

/// s, t (and r) generated by `function`, or none.
fn texgen(gl: &mut Context, function: Option<TexGenFunction>, coords: &[TexGenCoord]) -> GlResult {
    for &c in coords {
        match function {
            Some(f) => {
                gl.tex_gen(c, TexGenParam::Mode(f))?;
                gl.enable(Cap::TextureGen(c))?;
            }
            None => gl.disable(Cap::TextureGen(c))?,
        }
    }
    Ok(())
}

fn render(gl: &mut Context) -> GlResult {
    gl.clear_color(0.05, 0.05, 0.06, 1.0)?;
    gl.enable(Cap::DepthTest)?;
    gl.depth_func(CompareFunc::LessEqual)?;
    gl.enable(Cap::ScissorTest)?;
    let checker = textures::checker(64, 8, [235, 235, 230, 255], [60, 60, 70, 255]);
    let floor_tex = super::common::texture_rgba8(
        gl,
        64,
        &checker,
        MinFilter::LinearMipmapLinear,
        MagFilter::Linear,
        Wrap::Repeat,
    )?;
    gl.generate_mipmap(TextureTarget::Texture2D)?;
    let cube_map = capture_cube(gl, floor_tex)?;
    let sphere_map = resample_sphere_map(gl, cube_map)?;

    gl.disable(Cap::ScissorTest)?;
    gl.viewport(0, 0, 960, 960)?;
    gl.clear(ClearMask::COLOR | ClearMask::DEPTH)?;
    let cs = [TexGenCoord::S, TexGenCoord::T, TexGenCoord::R];
    for (col, cubed) in [(0, true), (1, false)] {
        cell(gl, 2, 2, col, 0, 4)?;
        gl.clear(ClearMask::DEPTH)?;
        camera(gl)?;
        room(gl, floor_tex)?;
        gl.tex_env(TexEnvParam::Mode(TexEnvMode::Replace))?;
        if cubed {
            // Eye-space reflections back to the world the faces were
            // captured in: the inverse of the view's rotation.
            gl.matrix_mode(MatrixMode::Texture)?;
            gl.load_matrix(Mat4::from_mat3(glam::Mat3::from_mat4(view()).transpose()))?;
            gl.matrix_mode(MatrixMode::Modelview)?;
            gl.bind_texture(TextureTarget::CubeMap, cube_map)?;
            gl.enable(Cap::TextureCubeMap)?;
            texgen(gl, Some(TexGenFunction::ReflectionMap), &cs)?;
            mirrors(gl)?;
            texgen(gl, None, &cs)?;
            gl.disable(Cap::TextureCubeMap)?;
            gl.matrix_mode(MatrixMode::Texture)?;
            gl.load_identity()?;
            gl.matrix_mode(MatrixMode::Modelview)?;
        } else {
            gl.bind_texture(TextureTarget::Texture2D, sphere_map)?;
            gl.enable(Cap::Texture2D)?;
            texgen(gl, Some(TexGenFunction::SphereMap), &cs[..2])?;
            mirrors(gl)?;
            texgen(gl, None, &cs[..2])?;
            gl.disable(Cap::Texture2D)?;
        }
    }

    // The captured faces unfolded as seen from inside (as the cube-map
    // picture shows its faces), and the resampled sphere map.
    cell(gl, 2, 2, 0, 1, 4)?;
    gl.bind_texture(TextureTarget::CubeMap, cube_map)?;
    gl.enable(Cap::TextureCubeMap)?;
    super::cube_map::unfolded(gl)?;
    gl.disable(Cap::TextureCubeMap)?;

    cell(gl, 2, 2, 1, 1, 4)?;
    gl.matrix_mode(MatrixMode::Projection)?;
    gl.load_identity()?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.load_identity()?;
    gl.bind_texture(TextureTarget::Texture2D, sphere_map)?;
    gl.enable(Cap::Texture2D)?;
    super::common::textured_square(gl, [0.0, 0.0, 1.0, 1.0])?;
    gl.disable(Cap::Texture2D)
}
