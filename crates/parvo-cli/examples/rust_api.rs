//! The Rust face: a lit, mipmapped, anisotropically filtered checkerboard
//! floor under a torus of GL_SPHERE_MAP reflections, drawn with
//! `parvo_gl` alone (every type it needs is re-exported there), written
//! as a PNG.
//!
//! `cargo run --example rust_api [OUT.png]`

use parvo_gl::{
    glu, Cap, ClearMask, CompareFunc, Context, LightParam, MagFilter, MatrixMode, MinFilter,
    Primitive, TexEnvMode, TexEnvParam, TexGenCoord, TexGenFunction, TexGenParam, TexParam,
    TextureTarget, Wrap,
};
use parvo_gl::{BaseFormat, PixelFormat, PixelType};

const T2D: TextureTarget = TextureTarget::Texture2D;

/// A `size`² checkerboard of 8x8 cells, RGBA8.
fn checker(size: u32) -> Vec<u8> {
    (0..size * size)
        .flat_map(|i| {
            let (x, y) = (i % size, i / size);
            if (x * 8 / size + y * 8 / size).is_multiple_of(2) {
                [230, 230, 230, 255]
            } else {
                [40, 60, 120, 255]
            }
        })
        .collect()
}

fn draw(gl: &mut Context) -> Result<(), Box<dyn std::error::Error>> {
    gl.clear_color(0.1, 0.1, 0.12, 1.0)?;
    gl.clear(ClearMask::COLOR | ClearMask::DEPTH)?;
    gl.enable(Cap::DepthTest)?;
    gl.depth_func(CompareFunc::Less)?;
    gl.matrix_mode(MatrixMode::Projection)?;
    gl.load_identity()?;
    glu::perspective(gl, 45.0, 4.0 / 3.0, 0.1, 100.0)?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.load_identity()?;
    glu::look_at(gl, 0.0, 1.2, 4.0, 0.0, 0.2, 0.0, 0.0, 1.0, 0.0)?;

    // The floor: trilinear with 16x anisotropy, lit.
    let floor = gl.gen_textures(1)?[0];
    gl.bind_texture(T2D, floor)?;
    let rgba = checker(256);
    gl.tex_image_2d(
        T2D,
        0,
        BaseFormat::Rgba,
        256,
        256,
        0,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        Some(&rgba),
    )?;
    gl.generate_mipmap(T2D)?;
    gl.tex_parameter(T2D, TexParam::MinFilter(MinFilter::LinearMipmapLinear))?;
    gl.tex_parameter(T2D, TexParam::MagFilter(MagFilter::Linear))?;
    gl.tex_parameter(T2D, TexParam::WrapS(Wrap::Repeat))?;
    gl.tex_parameter(T2D, TexParam::WrapT(Wrap::Repeat))?;
    gl.tex_parameter(T2D, TexParam::MaxAnisotropy(16.0))?;
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Modulate))?;
    gl.enable(Cap::Texture2D)?;
    gl.enable(Cap::Lighting)?;
    gl.enable(Cap::Light(0))?;
    gl.light(0, LightParam::Position([1.0, 3.0, 2.0, 0.0]))?;
    gl.begin(Primitive::Quads)?;
    gl.normal3f(0.0, 1.0, 0.0);
    for (x, z, s, t) in [
        (-8.0, 8.0, 0.0, 0.0),
        (8.0, 8.0, 8.0, 0.0),
        (8.0, -8.0, 8.0, 8.0),
        (-8.0, -8.0, 0.0, 8.0),
    ] {
        gl.tex_coord2f(s, t);
        gl.vertex3f(x, -0.5, z);
    }
    gl.end()?;
    gl.disable(Cap::Lighting)?;

    // A sphere-mapped quad strip ring, its coordinates generated.
    for c in [TexGenCoord::S, TexGenCoord::T] {
        gl.tex_gen(c, TexGenParam::Mode(TexGenFunction::SphereMap))?;
        gl.enable(Cap::TextureGen(c))?;
    }
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Replace))?;
    gl.begin(Primitive::QuadStrip)?;
    for i in 0..=48 {
        let a = i as f32 / 48.0 * std::f32::consts::TAU;
        let (c, s) = (a.cos(), a.sin());
        for (r, y) in [(0.6, 0.6), (0.9, 0.1)] {
            gl.normal3f(c, 0.5, s);
            gl.vertex3f(r * c, y, r * s);
        }
    }
    gl.end()?;
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "rust_api.png".into());
    let mut gl = Context::new(320, 240)?;
    draw(&mut gl)?;
    if let Some(e) = gl.get_error() {
        return Err(format!("GL error: {e}").into());
    }
    let fb: &parvo_gl::Framebuffer = gl.framebuffer();
    image::RgbaImage::from_raw(fb.width(), fb.height(), fb.to_rgba8_top_down())
        .ok_or("framebuffer size")?
        .save(&out)?;
    println!("wrote {out}");
    Ok(())
}
