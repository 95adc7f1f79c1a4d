//! Mipmaps: the levels of a real pyramid made visible, by tinting each
//! level its own colour on the receding plane, and by drawing every level
//! texel for pixel in the classic storage layouts.

use super::Picture;
use crate::minify::mipmapped_texture;
use crate::plane::Plane;
use crate::textures;
use parvo::pipeline::Primitive;
use parvo::texture::{BaseFormat, MagFilter, MinFilter, PixelFormat, PixelType};
use parvo_gl::{Cap, ClearMask, Context, GlError, GlResult, MatrixMode, TexParam, TextureTarget};

/// The tint of each level, 0 first: red, orange, yellow, green, cyan,
/// blue, violet, magenta, white.
pub const LEVEL_TINTS: [[f32; 3]; 9] = [
    [1.0, 0.2, 0.2],
    [1.0, 0.6, 0.1],
    [1.0, 0.95, 0.2],
    [0.3, 0.9, 0.3],
    [0.2, 0.9, 0.95],
    [0.25, 0.4, 1.0],
    [0.6, 0.3, 1.0],
    [1.0, 0.3, 0.9],
    [1.0, 1.0, 1.0],
];

/// The tinted-levels picture.
pub const TINTED: Picture = Picture {
    name: "mip_levels_tinted",
    about: "each mip level of a 256² checkerboard tinted its own colour (0 red, 1 orange, \
        2 yellow, 3 green, 4 cyan, 5 blue, 6 violet, 7 magenta, 8 white) on the receding plane \
        with GL_LINEAR_MIPMAP_LINEAR: the bands are where λ selects each level, blended between",
    size: (1024, 512),
    render: tinted,
};

/// The storage-layout picture.
pub const LAYOUT: Picture = Picture {
    name: "mip_pyramid_layout",
    about: "a real 256² pyramid (gluBuild2DMipmaps), each level drawn texel for pixel with \
        GL_TEXTURE_BASE_LEVEL = GL_TEXTURE_MAX_LEVEL = k and GL_NEAREST: left, Williams' layout \
        (R, G, B of a level in three quadrants, the next level recursively in the fourth); \
        right, the levels side by side, levels 1..8 in a column beside level 0 costing 1/3 of it",
    size: (1024, 512),
    render: layout,
};

/// `c` tinted by `tint`: the tint scaled by the texel's brightness, so the
/// pattern stays visible under the colour.
pub(crate) fn tint_texel(c: [u8; 4], tint: [f32; 3]) -> [u8; 4] {
    let lum = (c[0] as f32 * 0.299 + c[1] as f32 * 0.587 + c[2] as f32 * 0.114) / 255.0;
    let k = 0.3 + 0.7 * lum;
    let [r, g, b] = tint.map(|t| (t * k * 255.0).round() as u8);
    [r, g, b, c[3]]
}

fn tinted(gl: &mut Context) -> GlResult {
    let size = 256;
    let rgba = textures::checker(size, 32, [235, 235, 235, 255], [70, 70, 70, 255]);
    mipmapped_texture(gl, size, &rgba)?;
    // Re-specify every level of the real pyramid with its texels tinted.
    for (level, tint) in LEVEL_TINTS.iter().enumerate() {
        let image = gl
            .bound_texture()
            .and_then(|t| t.level(level))
            .cloned()
            .ok_or(GlError::InvalidOperation)?;
        let bytes: Vec<u8> = image
            .texels()
            .iter()
            .flat_map(|&c| tint_texel(c, *tint))
            .collect();
        gl.tex_image_2d(
            TextureTarget::Texture2D,
            level as i32,
            BaseFormat::Rgba,
            image.width() as i32,
            image.height() as i32,
            0,
            PixelFormat::Rgba,
            PixelType::UnsignedByte,
            Some(&bytes),
        )?;
    }
    let target = TextureTarget::Texture2D;
    gl.tex_parameter(target, TexParam::MinFilter(MinFilter::LinearMipmapLinear))?;
    gl.tex_parameter(target, TexParam::MagFilter(MagFilter::Linear))?;
    gl.enable(Cap::Texture2D)?;
    gl.clear_color(0.55, 0.62, 0.75, 1.0)?;
    gl.clear(ClearMask::COLOR)?;
    let (w, h) = (gl.framebuffer().width(), gl.framebuffer().height());
    Plane::new(w, h).draw(gl)
}

/// Draws level `level` of the bound texture over the window rectangle
/// (`x`, `y`, side `n`), texel for pixel, its colour multiplied by `color`
/// (GL_MODULATE). The projection must map window pixels one to one.
fn draw_level(gl: &mut Context, level: i32, x: f32, y: f32, n: f32, color: [f32; 3]) -> GlResult {
    let target = TextureTarget::Texture2D;
    gl.tex_parameter(target, TexParam::BaseLevel(level))?;
    gl.tex_parameter(target, TexParam::MaxLevel(level))?;
    gl.begin(Primitive::Quads)?;
    gl.color3f(color[0], color[1], color[2]);
    for (s, t) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        gl.tex_coord2f(s, t);
        gl.vertex2f(x + s * n, y + t * n);
    }
    gl.end()
}

fn layout(gl: &mut Context) -> GlResult {
    let size = 256u32;
    mipmapped_texture(gl, size, &textures::test_card(size))?;
    let target = TextureTarget::Texture2D;
    gl.tex_parameter(target, TexParam::MinFilter(MinFilter::Nearest))?;
    gl.tex_parameter(target, TexParam::MagFilter(MagFilter::Nearest))?;
    let levels = size.trailing_zeros() as i32;
    if gl
        .bound_texture()
        .and_then(|t| t.level(levels as usize))
        .is_none()
    {
        return Err(GlError::InvalidOperation);
    }
    gl.clear_color(0.1, 0.1, 0.12, 1.0)?;
    gl.clear(ClearMask::COLOR)?;
    let (w, h) = (gl.framebuffer().width(), gl.framebuffer().height());
    gl.matrix_mode(MatrixMode::Projection)?;
    gl.load_identity()?;
    gl.ortho(0.0, w as f64, 0.0, h as f64, -1.0, 1.0)?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.load_identity()?;
    gl.enable(Cap::Texture2D)?;

    // Williams: the square of side 2n at (x, y) holds R top left, G top
    // right, B bottom left, and the next level's square bottom right.
    let (mut x, y, mut n) = (0.0f32, 0.0f32, size as f32);
    for level in 0..=levels {
        draw_level(gl, level, x, y + n, n, [1.0, 0.0, 0.0])?;
        draw_level(gl, level, x + n, y + n, n, [0.0, 1.0, 0.0])?;
        draw_level(gl, level, x, y, n, [0.0, 0.0, 1.0])?;
        x += n;
        n /= 2.0;
    }

    // Side by side: level 0, then levels 1.. stacked down its right side.
    let (x0, y0) = (512.0 + 64.0, 128.0);
    let n0 = size as f32;
    draw_level(gl, 0, x0, y0, n0, [1.0; 3])?;
    let mut top = y0 + n0;
    for level in 1..=levels {
        let n = (size >> level) as f32;
        top -= n;
        draw_level(gl, level, x0 + n0, top, n, [1.0; 3])?;
    }
    gl.tex_parameter(target, TexParam::BaseLevel(0))?;
    gl.tex_parameter(target, TexParam::MaxLevel(1000))
}
