//! The lecture's slide projector (GL 1.5 §2.11.4 eye-linear texgen, the
//! GL_TEXTURE matrix of §2.11.2, the per-pixel divide by q of §3.8.7) and
//! a spotlight made from a texture the same way.
//!
//! Eye-linear texgen with the identity's rows as planes on s, t, r, q; on
//! the texture stack glTranslated(½, ½, ½), glScaled(½, ½, ½),
//! gluPerspective and gluLookAt of the projector — the lecture's
//! `projectTexture()`. The lecture gives the planes once at start-up, under
//! an identity modelview, so that they generate eye coordinates; here they
//! are given right after the camera's gluLookAt, so that GL carries them by
//! the inverse of the view and they generate world coordinates, which the
//! projector's matrices expect (the other way is to multiply the texture
//! matrix by the inverse of the view).
//!
//! Two passes: the scene dimly lit, then the projector's light added
//! (glBlendFunc(GL_ONE, GL_ONE), glDepthFunc(GL_LEQUAL) on the same
//! geometry). Behind the projector q < 0, and GL's divide throws the image
//! there too, point-mirrored; the usual remedy, shown on the right, is a
//! second unit whose s is generated from the projector's q (its plane is
//! the last row of the projector's matrices) into a two-texel black/white
//! texture, so the light is multiplied by 0 where q < 0.

use super::common::{cell, texture_rgba8};
use super::shapes::{cube, floor, sphere, torus, wall, Shade};
use super::Picture;
use crate::textures;
use glam::{DMat4, DVec3};
use parvo::pipeline::{BlendFactor, CompareFunc, TexEnvMode};
use parvo::texture::{MagFilter, MinFilter, Wrap};
use parvo_gl::{
    glu, Cap, ClearMask, Context, GlResult, MatrixMode, TexEnvParam, TexGenCoord, TexGenFunction,
    TexGenParam,
};

/// The slide projector, without and with the remedy for q < 0.
pub const SLIDE: Picture = Picture {
    name: "projector_slide",
    about: "the lecture's slide projector: eye-linear texgen + texture matrix; left: the back-projection GL makes where q < 0, right: removed by a q test on unit 1",
    size: (1024, 480),
    render: render_slide,
};

/// A spotlight from a radial texture, projected the same way.
pub const SPOTLIGHT: Picture = Picture {
    name: "projector_spotlight",
    about: "a spotlight made from a projected radial texture, added over the dim scene",
    size: (640, 480),
    render: render_spotlight,
};

const CAMERA: [f64; 3] = [0.8, 4.2, 9.5];
const LOOK_AT: [f64; 3] = [0.0, 0.9, 0.5];

/// Where a projector stands, where it aims, and its field of view.
#[derive(Clone, Copy)]
struct Projector {
    at: [f64; 3],
    aim: [f64; 3],
    fov: f64,
}

/// The slide projector stands low in the middle of the floor, aiming away
/// from the camera at the objects: the floor between it and the camera is
/// behind it, where GL's divide by a negative q throws the image again.
const SLIDE_PROJECTOR: Projector = Projector {
    at: [0.2, 0.45, 2.8],
    aim: [-0.1, 0.9, -1.0],
    fov: 34.0,
};

/// The spotlight hangs above and to the left.
const SPOT_PROJECTOR: Projector = Projector {
    at: [-2.0, 3.5, 2.0],
    aim: [0.4, 0.4, -0.5],
    fov: 50.0,
};

impl Projector {
    /// T(½) S(½) P V, as the texture stack builds it.
    fn matrix(&self) -> DMat4 {
        DMat4::from_translation(DVec3::splat(0.5))
            * DMat4::from_scale(DVec3::splat(0.5))
            * DMat4::perspective_rh_gl(self.fov.to_radians(), 1.0, 1.0, 20.0)
            * DMat4::look_at_rh(self.at.into(), self.aim.into(), DVec3::Y)
    }
}

/// The scene's objects with vertex colours `shade` gives them, where the
/// light comes from `light` (a point), times `intensity`.
fn objects(gl: &mut Context, ambient: f32, light: [f64; 3], intensity: f32) -> GlResult {
    let towards = |at: [f64; 3]| {
        let d = DVec3::from(light) - DVec3::from(at);
        d.normalize().as_vec3().to_array()
    };
    let shade = |color: [f32; 3], at: [f64; 3]| Shade {
        color: color.map(|c| c * intensity),
        light: towards(at),
        ambient,
    };
    floor(gl, 6.0, 24, Some(&shade([0.85, 0.85, 0.8], [0.0; 3])))?;
    // A screen at the back.
    gl.push_matrix()?;
    gl.translatef(0.0, 0.0, -3.0)?;
    wall(
        gl,
        6.0,
        5.0,
        12,
        Some(&shade([0.9, 0.9, 0.9], [0.0, 1.5, -3.0])),
    )?;
    gl.pop_matrix()?;
    gl.push_matrix()?;
    gl.translatef(-1.0, 0.6, -0.6)?;
    gl.rotatef(25.0, 0.0, 1.0, 0.0)?;
    cube(gl, 0.6, Some(&shade([0.9, 0.55, 0.45], [-1.0, 0.6, -0.6])))?;
    gl.pop_matrix()?;
    gl.push_matrix()?;
    gl.translatef(1.0, 0.7, -1.0)?;
    sphere(
        gl,
        0.7,
        40,
        20,
        Some(&shade([0.6, 0.75, 0.95], [1.0, 0.7, -1.0])),
    )?;
    gl.pop_matrix()?;
    gl.push_matrix()?;
    gl.translatef(0.1, 0.18, 0.4)?;
    gl.rotatef(-90.0, 1.0, 0.0, 0.0)?;
    torus(
        gl,
        0.45,
        0.18,
        36,
        16,
        Some(&shade([0.7, 0.9, 0.6], [0.1, 0.18, 0.4])),
    )?;
    gl.pop_matrix()
}

/// The camera on the modelview, the perspective on the projection.
fn camera(gl: &mut Context, aspect: f64) -> GlResult {
    gl.matrix_mode(MatrixMode::Projection)?;
    gl.load_identity()?;
    glu::perspective(gl, 45.0, aspect, 0.5, 50.0)?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.load_identity()?;
    let ([ex, ey, ez], [cx, cy, cz]) = (CAMERA, LOOK_AT);
    glu::look_at(gl, ex, ey, ez, cx, cy, cz, 0.0, 1.0, 0.0)
}

/// The lecture's projector on the active unit: identity eye planes (given
/// under the camera's view: world coordinates) and its texture matrix.
fn project_texture(gl: &mut Context, p: &Projector) -> GlResult {
    projector_texgen(gl, |gl| {
        glu::perspective(gl, p.fov, 1.0, 1.0, 20.0)?;
        let ([px, py, pz], [ax, ay, az]) = (p.at, p.aim);
        glu::look_at(gl, px, py, pz, ax, ay, az, 0.0, 1.0, 0.0)
    })
}

/// The slide projector's coordinates on the active unit: eye-linear
/// texgen of s, t, r, q with the identity's rows as planes (eye
/// coordinates under the current modelview), then on the TEXTURE matrix
/// T(½) S(½) and what `light` multiplies on (the light's projection and
/// view), taking clip space to the map's [0, 1]; leaves GL_MODELVIEW
/// current.
pub(crate) fn projector_texgen(
    gl: &mut Context,
    light: impl FnOnce(&mut Context) -> GlResult,
) -> GlResult {
    let rows = [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    for (coord, plane) in TexGenCoord::ALL.into_iter().zip(rows) {
        gl.tex_gen(coord, TexGenParam::Mode(TexGenFunction::EyeLinear))?;
        gl.tex_gen(coord, TexGenParam::EyePlane(plane))?;
        gl.enable(Cap::TextureGen(coord))?;
    }
    gl.matrix_mode(MatrixMode::Texture)?;
    gl.load_identity()?;
    gl.translated(0.5, 0.5, 0.5)?;
    gl.scaled(0.5, 0.5, 0.5)?;
    light(gl)?;
    gl.matrix_mode(MatrixMode::Modelview)
}

/// The remedy on the active unit: s is the projector's q (the last row of
/// its matrices, as an eye plane under the camera's view), scaled by the
/// texture matrix so that the two-texel texture is black for q < 0 and
/// white for q > 0.
fn q_test(gl: &mut Context, p: &Projector) -> GlResult {
    let black_white = [[0, 0, 0, 255], [255; 4], [0, 0, 0, 255], [255; 4]].concat();
    texture_rgba8(
        gl,
        2,
        &black_white,
        MinFilter::Nearest,
        MagFilter::Nearest,
        Wrap::ClampToEdge,
    )?;
    let m = p.matrix();
    let q_row = m.row(3).as_vec4().to_array();
    gl.tex_gen(TexGenCoord::S, TexGenParam::Mode(TexGenFunction::EyeLinear))?;
    gl.tex_gen(TexGenCoord::S, TexGenParam::EyePlane(q_row))?;
    gl.enable(Cap::TextureGen(TexGenCoord::S))?;
    gl.matrix_mode(MatrixMode::Texture)?;
    gl.load_identity()?;
    gl.translated(0.5, 0.0, 0.0)?;
    gl.scaled(1e3, 1.0, 1.0)?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Modulate))
}

/// Draws the scene twice: dim, then with the light of `image` (RGBA8,
/// `size` square, wrapped with `wrap`) thrown from the projector, with the
/// q test on unit 1 when `remedy`.
fn two_passes(
    gl: &mut Context,
    aspect: f64,
    image: &[u8],
    size: u32,
    wrap: Wrap,
    projector: &Projector,
    remedy: bool,
) -> GlResult {
    camera(gl, aspect)?;
    gl.enable(Cap::DepthTest)?;
    gl.depth_func(CompareFunc::Less)?;
    objects(gl, 0.5, projector.at, 0.3)?;

    // The projector's light, added.
    gl.active_texture(0)?;
    texture_rgba8(gl, size, image, MinFilter::Linear, MagFilter::Linear, wrap)?;
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Modulate))?;
    project_texture(gl, projector)?;
    gl.enable(Cap::Texture2D)?;
    if remedy {
        gl.active_texture(1)?;
        q_test(gl, projector)?;
        gl.enable(Cap::Texture2D)?;
        gl.active_texture(0)?;
    }
    gl.enable(Cap::Blend)?;
    gl.blend_func(BlendFactor::One, BlendFactor::One)?;
    gl.depth_func(CompareFunc::LessEqual)?;
    // Diffuse light from the projector, without the ambient part.
    objects(gl, 0.5, projector.at, 0.8)?;

    // Back to the initial state for the next cell.
    gl.disable(Cap::Blend)?;
    for unit in [1, 0] {
        gl.active_texture(unit)?;
        gl.disable(Cap::Texture2D)?;
        for coord in TexGenCoord::ALL {
            gl.disable(Cap::TextureGen(coord))?;
        }
        gl.matrix_mode(MatrixMode::Texture)?;
        gl.load_identity()?;
        gl.matrix_mode(MatrixMode::Modelview)?;
    }
    Ok(())
}

fn render_slide(gl: &mut Context) -> GlResult {
    gl.clear_color(0.05, 0.05, 0.07, 1.0)?;
    gl.clear(ClearMask::COLOR | ClearMask::DEPTH)?;
    let slide = textures::slide(256);
    for (col, remedy) in [(0, false), (1, true)] {
        cell(gl, 2, 1, col, 0, 4)?;
        gl.clear(ClearMask::DEPTH)?;
        two_passes(
            gl,
            504.0 / 472.0,
            &slide,
            256,
            Wrap::ClampToBorder,
            &SLIDE_PROJECTOR,
            remedy,
        )?;
    }
    Ok(())
}

fn render_spotlight(gl: &mut Context) -> GlResult {
    gl.clear_color(0.05, 0.05, 0.07, 1.0)?;
    gl.clear(ClearMask::COLOR | ClearMask::DEPTH)?;
    let spot = textures::spotlight(128);
    two_passes(
        gl,
        640.0 / 480.0,
        &spot,
        128,
        Wrap::ClampToEdge,
        &SPOT_PROJECTOR,
        true,
    )
}
