//! Cube maps (ARB_texture_cube_map, GL 1.5 §3.8.6; ARB_seamless_cube_map):
//! an environment (sky, sun and a checkered ground) rendered into the six
//! faces, shown unfolded, reflected by GL_REFLECTION_MAP in a sphere and a
//! torus, and at 8x8 texels a face on a magnified sphere, with its seams
//! (GL_CLAMP_TO_EDGE per face) and without them (GL_TEXTURE_CUBE_MAP_SEAMLESS).

use super::common::cell;
use super::shapes::{sphere, torus};
use super::Picture;
use glam::Vec3;
use parvo::pipeline::{Primitive, TexEnvMode};
use parvo::texture::cube::face_direction;
use parvo::texture::{BaseFormat, MagFilter, MinFilter, PixelFormat, PixelType, Wrap};
use parvo_gl::{
    glu, Cap, ClearMask, Context, CubeFace, GlResult, MatrixMode, TexEnvParam, TexGenCoord,
    TexGenFunction, TexGenParam, TexParam, TextureTarget,
};

/// The picture.
pub const REFLECTION: Picture = Picture {
    name: "cube_map_reflection",
    about: "a cube map: the six faces unfolded, reflected in a sphere and a torus (GL_REFLECTION_MAP), an 8x8 one with and without GL_TEXTURE_CUBE_MAP_SEAMLESS",
    size: (1280, 320),
    render,
};

const CUBE: TextureTarget = TextureTarget::CubeMap;

/// The environment's colour in direction `d` (y up): a sky darkening
/// towards the zenith with a sun, a checkered ground fading into haze.
fn environment(d: Vec3) -> [u8; 3] {
    let d = d.normalize();
    let haze = Vec3::new(0.86, 0.88, 0.9);
    let c = if d.y >= 0.0 {
        let zenith = Vec3::new(0.12, 0.3, 0.75);
        let sky = haze.lerp(zenith, d.y.powf(0.6));
        let sun = Vec3::new(0.5, 0.45, -0.74).normalize();
        let glow = d.dot(sun).max(0.0).powf(400.0) * 4.0 + d.dot(sun).max(0.0).powf(12.0) * 0.25;
        sky + Vec3::new(1.0, 0.85, 0.5) * glow
    } else {
        // The ground plane one unit below, in unit checks.
        let p = d * (-1.0 / d.y);
        let check = ((p.x.floor() + p.z.floor()) as i64).rem_euclid(2) == 0;
        let ground = if check {
            Vec3::new(0.55, 0.42, 0.25)
        } else {
            Vec3::new(0.2, 0.45, 0.22)
        };
        ground.lerp(haze, (1.0 + d.y).powf(6.0))
    };
    c.to_array()
        .map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
}

/// A cube map of the environment, `n` x `n` texels per face, with the
/// given filters (mipmaps by glGenerateMipmap when `min` uses them),
/// GL_CLAMP_TO_EDGE.
fn environment_cube(gl: &mut Context, n: u32, min: MinFilter) -> GlResult<u32> {
    let name = gl.gen_textures(1)?[0];
    gl.bind_texture(CUBE, name)?;
    for (face, rgba) in CubeFace::ALL.into_iter().zip(environment_faces(n)) {
        gl.tex_image_2d(
            TextureTarget::CubeMapFace(face),
            0,
            BaseFormat::Rgb,
            n as i32,
            n as i32,
            0,
            PixelFormat::Rgba,
            PixelType::UnsignedByte,
            Some(&rgba),
        )?;
    }
    for p in [
        TexParam::MinFilter(min),
        TexParam::MagFilter(MagFilter::Linear),
        TexParam::WrapS(Wrap::ClampToEdge),
        TexParam::WrapT(Wrap::ClampToEdge),
    ] {
        gl.tex_parameter(CUBE, p)?;
    }
    if min.uses_mipmaps() {
        gl.generate_mipmap(CUBE)?;
    }
    Ok(name)
}

/// The environment's six faces, `n` x `n` RGBA8 texels each, in
/// `CubeFace::ALL` order (+X, −X, +Y, −Y, +Z, −Z).
pub(crate) fn environment_faces(n: u32) -> [Vec<u8>; 6] {
    CubeFace::ALL.map(|face| {
        let mut rgba = Vec::with_capacity((n * n * 4) as usize);
        for j in 0..n {
            for i in 0..n {
                let sc = (2 * i + 1) as f32 / n as f32 - 1.0;
                let tc = (2 * j + 1) as f32 / n as f32 - 1.0;
                let d = face_direction(face.index() as u8, sc, tc);
                rgba.extend(environment(Vec3::from(d)));
                rgba.push(255);
            }
        }
        rgba
    })
}

/// The six faces unfolded around the view towards −z: −X, −Z, +X, +Z in a
/// row, +Y above −Z, −Y below; each panel's corners carry the directions of
/// its face's corners, so the cube map shows the environment as seen from
/// inside the cube.
pub(crate) fn unfolded(gl: &mut Context) -> GlResult {
    gl.matrix_mode(MatrixMode::Projection)?;
    gl.load_identity()?;
    gl.ortho(0.0, 4.0, -0.5, 3.5, -1.0, 1.0)?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.load_identity()?;
    // (column, row) of the panel and the direction at panel point (u, v)
    // in [−1, 1]².
    type Panel = (f32, f32, fn(f32, f32) -> [f32; 3]);
    let panels: [Panel; 6] = [
        (0.0, 1.0, |u, v| [-1.0, v, -u]),
        (1.0, 1.0, |u, v| [u, v, -1.0]),
        (2.0, 1.0, |u, v| [1.0, v, u]),
        (3.0, 1.0, |u, v| [-u, v, 1.0]),
        (1.0, 2.0, |u, v| [u, 1.0, v]),
        (1.0, 0.0, |u, v| [u, -1.0, -v]),
    ];
    gl.begin(Primitive::Quads)?;
    for (col, row, dir) in panels {
        for (u, v) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            let d = dir(u, v);
            gl.tex_coord3f(d[0], d[1], d[2]);
            gl.vertex2f(col + (u + 1.0) / 2.0, row + (v + 1.0) / 2.0);
        }
    }
    gl.end()
}

fn perspective(gl: &mut Context) -> GlResult {
    gl.matrix_mode(MatrixMode::Projection)?;
    gl.load_identity()?;
    glu::perspective(gl, 38.0, 1.0, 1.0, 20.0)?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.load_identity()
}

fn reflection_map(gl: &mut Context, on: bool) -> GlResult {
    for c in [TexGenCoord::S, TexGenCoord::T, TexGenCoord::R] {
        if on {
            gl.tex_gen(c, TexGenParam::Mode(TexGenFunction::ReflectionMap))?;
            gl.enable(Cap::TextureGen(c))?;
        } else {
            gl.disable(Cap::TextureGen(c))?;
        }
    }
    Ok(())
}

fn render(gl: &mut Context) -> GlResult {
    gl.clear_color(0.08, 0.08, 0.1, 1.0)?;
    gl.clear(ClearMask::COLOR | ClearMask::DEPTH)?;
    gl.enable(Cap::DepthTest)?;
    gl.enable(Cap::Normalize)?;
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Replace))?;
    gl.enable(Cap::TextureCubeMap)?;
    environment_cube(gl, 128, MinFilter::LinearMipmapLinear)?;

    cell(gl, 4, 1, 0, 0, 4)?;
    unfolded(gl)?;

    // A sphere and a torus reflecting it, the eye looking slightly down.
    cell(gl, 4, 1, 1, 0, 4)?;
    perspective(gl)?;
    reflection_map(gl, true)?;
    gl.translatef(-0.55, 0.55, -5.0)?;
    gl.rotatef(15.0, 1.0, 0.0, 0.0)?;
    sphere(gl, 0.75, 64, 32, None)?;
    perspective(gl)?;
    gl.translatef(0.45, -0.6, -5.0)?;
    gl.rotatef(-60.0, 1.0, 0.0, 0.0)?;
    gl.rotatef(20.0, 0.0, 1.0, 0.0)?;
    torus(gl, 0.7, 0.3, 96, 48, None)?;

    // 8x8 faces, magnified: the seams of per-face filtering, then none.
    environment_cube(gl, 8, MinFilter::Linear)?;
    for (col, seamless) in [(2, false), (3, true)] {
        cell(gl, 4, 1, col, 0, 4)?;
        if seamless {
            gl.enable(Cap::TextureCubeMapSeamless)?;
        }
        perspective(gl)?;
        gl.translatef(0.0, 0.0, -4.4)?;
        gl.rotatef(15.0, 1.0, 0.0, 0.0)?;
        sphere(gl, 1.2, 96, 48, None)?;
    }
    gl.disable(Cap::TextureCubeMapSeamless)?;
    reflection_map(gl, false)?;
    gl.disable(Cap::TextureCubeMap)
}
