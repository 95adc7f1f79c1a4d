//! The classic two-pass shadow map (ARB_depth_texture, ARB_shadow; GL 1.5
//! §3.8.14, §3.5.5, §3.8.2), drawn as a GL 1.x program draws it.
//!
//! Pass 1 renders the scene's depth from the light into a corner of the
//! framebuffer (colour writes off, glPolygonOffset(3, 8) against
//! self-shadowing) and glCopyTexImage2D takes it into a GL_DEPTH_COMPONENT
//! texture. Pass 2 draws the scene from the camera twice: dim (the ambient
//! part), then the light's diffuse part added (GL_ONE, GL_ONE) through the
//! shadow map — eye-linear texgen with the identity's rows as planes given
//! under the camera's view (world coordinates), T(½) S(½) P V of the light
//! on the texture stack, GL_TEXTURE_COMPARE_MODE = GL_COMPARE_R_TO_TEXTURE,
//! GL_MODULATE by the 0/1 (or filtered) result. Both parts are GL lighting
//! (a positional light, materials per object): the first the light model's
//! ambient and a little diffuse, the second the rest of the diffuse and the
//! specular, so a shadow keeps the ambient and loses the highlight. Left
//! GL_NEAREST, right GL_LINEAR: percentage-closer filtering softens the
//! map's texel steps. `examples/shadow_map.c` is the same program in C.

use super::common::cell;
use super::shapes::{cube, floor, sphere, torus};
use super::Picture;
use parvo::pipeline::{BlendFactor, CompareFunc, Face, TexEnvMode};
use parvo::texture::{BaseFormat, MagFilter, MinFilter, TextureCompareMode, Wrap};
use parvo_gl::{
    glu, Cap, ClearMask, Context, GlResult, LightModelParam, LightParam, MaterialParam, MatrixMode,
    TexEnvParam, TexGenCoord, TexParam, TextureTarget,
};

/// Nearest and percentage-closer shadows side by side.
pub const PICTURE: Picture = Picture {
    name: "shadow_map",
    about: "the two-pass shadow map: depth from the light (polygon offset), glCopyTexImage2D, GL_COMPARE_R_TO_TEXTURE; left GL_NEAREST, right GL_LINEAR (percentage-closer filtering)",
    size: (1024, 480),
    render,
};

/// The shadow map's side (drawn in the framebuffer's lower-left corner).
const MAP: i32 = 128;

const LIGHT_AT: [f64; 3] = [-2.5, 6.5, 3.0];
const LIGHT_AIM: [f64; 3] = [0.0, 0.3, -0.6];
const LIGHT_FOV: f64 = 62.0;
const LIGHT_NEAR: f64 = 3.0;
const LIGHT_FAR: f64 = 16.0;

const CAMERA: [f64; 3] = [1.2, 3.4, 5.6];
const LOOK_AT: [f64; 3] = [0.0, 0.8, -0.6];

/// The eye pass's first (unshadowed) part: the light model's ambient and
/// the light's diffuse intensity; the second, shadowed part adds the rest
/// of the diffuse (1 − DIM) and the specular.
const AMBIENT: f32 = 0.2;
const DIM: f32 = 0.15;

const T2D: TextureTarget = TextureTarget::Texture2D;

/// The material (ambient and diffuse) of the next object.
fn paint(gl: &mut Context, [r, g, b]: [f32; 3]) -> GlResult {
    gl.material(
        Face::FrontAndBack,
        MaterialParam::AmbientAndDiffuse([r, g, b, 1.0]),
    )
}

/// The scene's objects under the current lighting (materials per object;
/// the shapes' vertex colours are ignored while GL_LIGHTING is on).
fn objects(gl: &mut Context) -> GlResult {
    paint(gl, [0.85, 0.85, 0.8])?;
    floor(gl, 6.0, 24, None)?;
    gl.push_matrix()?;
    gl.translatef(-0.9, 0.6, -0.5)?;
    gl.rotatef(25.0, 0.0, 1.0, 0.0)?;
    paint(gl, [0.9, 0.55, 0.45])?;
    cube(gl, 0.6, None)?;
    gl.pop_matrix()?;
    gl.push_matrix()?;
    gl.translatef(1.1, 0.75, -1.2)?;
    paint(gl, [0.6, 0.75, 0.95])?;
    sphere(gl, 0.75, 40, 20, None)?;
    gl.pop_matrix()?;
    // A torus floating above the others, shadowing the cube and the floor.
    gl.push_matrix()?;
    gl.translatef(-0.3, 2.2, 0.2)?;
    gl.rotatef(-70.0, 1.0, 0.0, 0.0)?;
    paint(gl, [0.7, 0.9, 0.6])?;
    torus(gl, 0.5, 0.16, 36, 16, None)?;
    gl.pop_matrix()
}

/// GL lighting for one eye pass: the light at LIGHT_AT (given under the
/// camera's view, so in world coordinates) with `diffuse` and `specular`
/// intensities, and the light model's global ambient `ambient`.
fn lighting(gl: &mut Context, ambient: f32, diffuse: f32, specular: f32) -> GlResult {
    let [x, y, z] = LIGHT_AT.map(|c| c as f32);
    gl.enable(Cap::Lighting)?;
    gl.enable(Cap::Light(0))?;
    gl.light_model(LightModelParam::Ambient([ambient, ambient, ambient, 1.0]))?;
    gl.light(0, LightParam::Position([x, y, z, 1.0]))?;
    gl.light(0, LightParam::Ambient([0.0, 0.0, 0.0, 1.0]))?;
    gl.light(0, LightParam::Diffuse([diffuse, diffuse, diffuse, 1.0]))?;
    gl.light(0, LightParam::Specular([specular, specular, specular, 1.0]))?;
    gl.material(
        Face::FrontAndBack,
        MaterialParam::Specular([0.6, 0.6, 0.6, 1.0]),
    )?;
    gl.material(Face::FrontAndBack, MaterialParam::Shininess(40.0))
}

/// The light's projection and view on the current matrix.
fn light_matrices(gl: &mut Context) -> GlResult {
    glu::perspective(gl, LIGHT_FOV, 1.0, LIGHT_NEAR, LIGHT_FAR)?;
    let ([px, py, pz], [ax, ay, az]) = (LIGHT_AT, LIGHT_AIM);
    glu::look_at(gl, px, py, pz, ax, ay, az, 0.0, 1.0, 0.0)
}

/// Pass 1: the light's depth into the lower-left MAP x MAP pixels, then
/// into a new depth texture (returned, bound).
fn shadow_map(gl: &mut Context) -> GlResult<u32> {
    gl.disable(Cap::ScissorTest)?;
    gl.viewport(0, 0, MAP, MAP)?;
    gl.clear(ClearMask::DEPTH)?;
    gl.matrix_mode(MatrixMode::Projection)?;
    gl.load_identity()?;
    glu::perspective(gl, LIGHT_FOV, 1.0, LIGHT_NEAR, LIGHT_FAR)?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.load_identity()?;
    let ([px, py, pz], [ax, ay, az]) = (LIGHT_AT, LIGHT_AIM);
    glu::look_at(gl, px, py, pz, ax, ay, az, 0.0, 1.0, 0.0)?;
    gl.color_mask(false, false, false, false)?;
    gl.enable(Cap::DepthTest)?;
    gl.depth_func(CompareFunc::Less)?;
    gl.enable(Cap::PolygonOffsetFill)?;
    gl.polygon_offset(3.0, 8.0)?;
    objects(gl)?;
    gl.disable(Cap::PolygonOffsetFill)?;
    gl.color_mask(true, true, true, true)?;
    let tex = gl.gen_textures(1)?[0];
    gl.bind_texture(T2D, tex)?;
    gl.copy_tex_image_2d(T2D, 0, BaseFormat::DepthComponent, 0, 0, MAP, MAP, 0)?;
    // Outside the light's frustum: the border's depth 1, lit.
    gl.tex_parameter(T2D, TexParam::WrapS(Wrap::ClampToBorder))?;
    gl.tex_parameter(T2D, TexParam::WrapT(Wrap::ClampToBorder))?;
    gl.tex_parameter(T2D, TexParam::BorderColor([1.0; 4]))?;
    gl.tex_parameter(
        T2D,
        TexParam::CompareMode(TextureCompareMode::CompareRToTexture),
    )?;
    gl.tex_parameter(T2D, TexParam::CompareFunc(CompareFunc::LessEqual))?;
    Ok(tex)
}

/// Pass 2 in the current viewport: dim, then the light added through the
/// shadow map filtered with `linear`.
fn eye_pass(gl: &mut Context, aspect: f64, linear: bool) -> GlResult {
    gl.matrix_mode(MatrixMode::Projection)?;
    gl.load_identity()?;
    glu::perspective(gl, 45.0, aspect, 0.5, 50.0)?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.load_identity()?;
    let ([ex, ey, ez], [cx, cy, cz]) = (CAMERA, LOOK_AT);
    glu::look_at(gl, ex, ey, ez, cx, cy, cz, 0.0, 1.0, 0.0)?;
    gl.enable(Cap::DepthTest)?;
    gl.depth_func(CompareFunc::Less)?;
    lighting(gl, AMBIENT, DIM, 0.0)?;
    objects(gl)?;

    let (min, mag) = if linear {
        (MinFilter::Linear, MagFilter::Linear)
    } else {
        (MinFilter::Nearest, MagFilter::Nearest)
    };
    gl.tex_parameter(T2D, TexParam::MinFilter(min))?;
    gl.tex_parameter(T2D, TexParam::MagFilter(mag))?;
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Modulate))?;
    super::projector::projector_texgen(gl, light_matrices)?;
    gl.enable(Cap::Texture2D)?;
    gl.enable(Cap::Blend)?;
    gl.blend_func(BlendFactor::One, BlendFactor::One)?;
    gl.depth_func(CompareFunc::LessEqual)?;
    lighting(gl, 0.0, 1.0 - DIM, 0.5)?;
    objects(gl)?;

    gl.disable(Cap::Lighting)?;
    gl.disable(Cap::Blend)?;
    gl.disable(Cap::Texture2D)?;
    for coord in TexGenCoord::ALL {
        gl.disable(Cap::TextureGen(coord))?;
    }
    gl.matrix_mode(MatrixMode::Texture)?;
    gl.load_identity()?;
    gl.matrix_mode(MatrixMode::Modelview)
}

fn render(gl: &mut Context) -> GlResult {
    let tex = shadow_map(gl)?;
    gl.clear_color(0.05, 0.05, 0.07, 1.0)?;
    gl.clear(ClearMask::COLOR | ClearMask::DEPTH)?;
    for (col, linear) in [(0, false), (1, true)] {
        cell(gl, 2, 1, col, 0, 4)?;
        gl.clear(ClearMask::DEPTH)?;
        eye_pass(gl, 504.0 / 472.0, linear)?;
    }
    gl.disable(Cap::ScissorTest)?;
    gl.delete_textures(&[tex])
}
