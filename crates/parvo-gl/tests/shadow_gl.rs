//! Shadow mapping through the GL-shaped Rust API: depth textures
//! (ARB_depth_texture), their comparison parameters (ARB_shadow,
//! EXT_shadow_funcs), glCopyTexImage2D and glCopyTexSubImage2D (GL 1.5
//! §3.8.2) of colour and depth with their errors, glPolygonOffset
//! (§3.5.5) as state and in a draw, and glReadPixels of depth (§4.3.2).

use parvo::pipeline::{CompareFunc, Primitive};
use parvo::raster::MIN_RESOLVABLE_DEPTH;
use parvo::texture::{
    BaseFormat, DepthPrecision, DepthTextureMode, MinFilter, PixelFormat, PixelType,
    TextureCompareMode,
};
use parvo_gl::{Cap, ClearMask, Context, CopyFormat, GlError, TexParam, TextureTarget};

const T2D: TextureTarget = TextureTarget::Texture2D;
const W: u32 = 24;
const H: u32 = 20;

fn gl() -> Context {
    let mut gl = Context::new(W, H).unwrap();
    let t = gl.gen_textures(1).unwrap()[0];
    gl.bind_texture(T2D, t).unwrap();
    gl
}

/// Fills the colour buffer with a pattern: pixel (x, y) gets
/// (10x, 10y, x + y, 255), drawn as one scissored clear per pixel.
fn paint(gl: &mut Context) {
    gl.enable(Cap::ScissorTest).unwrap();
    for y in 0..H as i32 {
        for x in 0..W as i32 {
            gl.scissor(x, y, 1, 1).unwrap();
            let c = pattern(x, y);
            gl.clear_color(
                c[0] as f32 / 255.0,
                c[1] as f32 / 255.0,
                c[2] as f32 / 255.0,
                1.0,
            )
            .unwrap();
            gl.clear(ClearMask::COLOR).unwrap();
        }
    }
    gl.disable(Cap::ScissorTest).unwrap();
}

fn pattern(x: i32, y: i32) -> [u8; 4] {
    [(10 * x) as u8, (10 * y) as u8, (x + y) as u8, 255]
}

/// Draws a tilted triangle over the window with the depth test on
/// (GL_ALWAYS), writing depths in (0, 1) that vary across it.
fn tilted(gl: &mut Context) {
    gl.clear(ClearMask::DEPTH).unwrap();
    gl.enable(Cap::DepthTest).unwrap();
    gl.depth_func(CompareFunc::Always).unwrap();
    gl.begin(Primitive::Triangles).unwrap();
    gl.vertex3f(-1.5, -1.5, -0.9);
    gl.vertex3f(3.0, -1.5, 0.4);
    gl.vertex3f(-1.5, 3.0, 0.8);
    gl.end().unwrap();
    gl.disable(Cap::DepthTest).unwrap();
}

/// GL 1.5 §3.8.2: glCopyTexImage2D of the colour buffer into each colour
/// base format gives the pixels converted as glTexImage2D converts them;
/// a rectangle reaching outside the framebuffer gets zero there; a border
/// of 1 takes the outer ring as the (stripped) border.
#[test]
fn copy_colour_round_trip_per_3_8_2() {
    let mut gl = gl();
    paint(&mut gl);
    gl.copy_tex_image_2d(T2D, 0, BaseFormat::Rgba, 3, 2, 8, 5, 0)
        .unwrap();
    let img = gl.bound_texture().unwrap().level(0).unwrap().clone();
    assert_eq!((img.width(), img.height()), (8, 5));
    for j in 0..5 {
        for i in 0..8 {
            assert_eq!(
                img.texel(i, j),
                pattern(3 + i as i32, 2 + j as i32),
                "({i}, {j})"
            );
        }
    }
    // Luminance takes R (GL 1.5 §3.8.1).
    gl.copy_tex_image_2d(T2D, 1, BaseFormat::Luminance, 3, 2, 4, 2, 0)
        .unwrap();
    let lum = gl.bound_texture().unwrap().level(1).unwrap().texel(1, 1);
    assert_eq!(lum, [40, 40, 40, 255]);
    // Partly outside: 4 columns left of x = 0 and 3 rows above the top.
    gl.copy_tex_image_2d(T2D, 0, BaseFormat::Rgb, -4, H as i32 - 5, 8, 8, 0)
        .unwrap();
    let img = gl.bound_texture().unwrap().level(0).unwrap().clone();
    for j in 0..8 {
        for i in 0..8 {
            let (x, y) = (i as i32 - 4, H as i32 - 5 + j as i32);
            let inside = x >= 0 && y < H as i32;
            let want = if inside {
                let p = pattern(x, y);
                [p[0], p[1], p[2], 255]
            } else {
                [0, 0, 0, 255]
            };
            assert_eq!(img.texel(i, j), want, "({i}, {j})");
        }
    }
    // Entirely outside: all zero, no panic.
    gl.copy_tex_image_2d(T2D, 0, BaseFormat::Rgba, -1000, 5000, 4, 4, 0)
        .unwrap();
    assert!(gl
        .bound_texture()
        .unwrap()
        .level(0)
        .unwrap()
        .texels()
        .iter()
        .all(|t| *t == [0; 4]));
    // A border: the 6x6 rectangle at (1, 1) keeps its inner 4x4.
    gl.copy_tex_image_2d(T2D, 0, BaseFormat::Rgba, 1, 1, 6, 6, 1)
        .unwrap();
    let img = gl.bound_texture().unwrap().level(0).unwrap().clone();
    assert_eq!((img.width(), img.height()), (4, 4));
    assert_eq!(img.texel(0, 0), pattern(2, 2));
}

/// ARB_depth_texture with GL 1.5 §3.8.2: glCopyTexImage2D with a depth
/// internal format reads the depth buffer, quantized to the format's
/// precision (16, 24 or 32 bits, and 24 for the unsized format); outside
/// the framebuffer the depth is zero.
#[test]
fn copy_depth_round_trip() {
    let mut gl = gl();
    tilted(&mut gl);
    let fb_depth = gl.framebuffer().read_depth(-2, 0, 10, 8);
    assert!(fb_depth.iter().any(|&d| d > 0.05 && d < 0.95));
    for (format, p) in [
        (
            CopyFormat::Depth(DepthPrecision::Bits16),
            DepthPrecision::Bits16,
        ),
        (DepthPrecision::Bits24.into(), DepthPrecision::Bits24),
        (DepthPrecision::Bits32.into(), DepthPrecision::Bits32),
        (BaseFormat::DepthComponent.into(), DepthPrecision::UNSIZED),
        (
            CopyFormat::Color(BaseFormat::DepthComponent),
            DepthPrecision::UNSIZED,
        ),
    ] {
        gl.copy_tex_image_2d(T2D, 0, format, -2, 0, 10, 8, 0)
            .unwrap();
        let tex = gl.bound_texture().unwrap();
        assert_eq!(tex.level_format(0), Some(BaseFormat::DepthComponent));
        let img = tex.level(0).unwrap();
        assert_eq!(img.depth_bits(), p.bits());
        let want: Vec<f32> = fb_depth.iter().map(|&d| p.quantize(d)).collect();
        assert_eq!(img.depth().unwrap(), &want[..], "{p:?}");
        // The two columns left of the window are zero.
        assert!((0..8).all(|j| img.depth().unwrap()[j * 10] == 0.0));
    }
    // glCopyTexSubImage2D into a depth level reads depths too.
    gl.tex_image_2d_depth(
        T2D,
        0,
        DepthPrecision::Bits24,
        4,
        4,
        0,
        PixelType::Float,
        None,
    )
    .unwrap();
    gl.copy_tex_sub_image_2d(T2D, 0, 1, 2, 5, 6, 3, 2).unwrap();
    let img = gl.bound_texture().unwrap().level(0).unwrap();
    let q = |x, y| DepthPrecision::Bits24.quantize(gl.framebuffer().depth_at(x, y));
    let d = img.depth().unwrap();
    assert_eq!(d[2 * 4 + 1], q(5, 6));
    assert_eq!(d[3 * 4 + 3], q(7, 7));
    assert_eq!(d[0], 0.0);
}

/// GL 1.5 §3.8.2's errors for glCopyTexImage2D and glCopyTexSubImage2D:
/// GL_INVALID_VALUE for a negative level, size or border (or a border
/// over 1), a level past log2(max), a rectangle outside the level;
/// GL_INVALID_OPERATION for a sub-image of an undefined level and inside
/// glBegin/glEnd. The texture is unchanged on error.
#[test]
fn copy_errors_per_3_8_2() {
    let mut gl = gl();
    let rgba = BaseFormat::Rgba;
    let e = Err(GlError::InvalidValue);
    assert_eq!(gl.copy_tex_image_2d(T2D, -1, rgba, 0, 0, 4, 4, 0), e);
    assert_eq!(gl.copy_tex_image_2d(T2D, 15, rgba, 0, 0, 1, 1, 0), e);
    assert_eq!(gl.copy_tex_image_2d(T2D, 0, rgba, 0, 0, -1, 4, 0), e);
    assert_eq!(gl.copy_tex_image_2d(T2D, 0, rgba, 0, 0, 4, -4, 0), e);
    assert_eq!(gl.copy_tex_image_2d(T2D, 0, rgba, 0, 0, 4, 4, 2), e);
    assert_eq!(gl.copy_tex_image_2d(T2D, 0, rgba, 0, 0, 4, 4, -1), e);
    assert_eq!(gl.copy_tex_image_2d(T2D, 0, rgba, 0, 0, 1, 1, 1), e);
    assert_eq!(gl.copy_tex_image_2d(T2D, 0, rgba, 0, 0, 16385, 1, 0), e);
    assert_eq!(gl.bound_texture().unwrap().level(0), None);
    assert_eq!(
        gl.copy_tex_sub_image_2d(T2D, 0, 0, 0, 0, 0, 1, 1),
        Err(GlError::InvalidOperation)
    );
    gl.copy_tex_image_2d(T2D, 0, rgba, 0, 0, 4, 4, 0).unwrap();
    for (xo, yo, w, h) in [
        (-1, 0, 1, 1),
        (0, -1, 1, 1),
        (3, 0, 2, 1),
        (0, 2, 1, 3),
        (0, 0, -1, 1),
    ] {
        assert_eq!(
            gl.copy_tex_sub_image_2d(T2D, 0, xo, yo, 0, 0, w, h),
            e,
            "{xo} {yo} {w} {h}"
        );
    }
    assert_eq!(gl.copy_tex_sub_image_2d(T2D, -1, 0, 0, 0, 0, 1, 1), e);
    // An empty rectangle at the far corner, and one reading far outside.
    gl.copy_tex_sub_image_2d(T2D, 0, 4, 4, 0, 0, 0, 0).unwrap();
    gl.copy_tex_sub_image_2d(T2D, 0, 0, 0, -99, -99, 4, 4)
        .unwrap();
    assert!(gl
        .bound_texture()
        .unwrap()
        .level(0)
        .unwrap()
        .texels()
        .iter()
        .all(|t| *t == [0; 4]));
    gl.begin(Primitive::Triangles).unwrap();
    assert_eq!(
        gl.copy_tex_image_2d(T2D, 0, rgba, 0, 0, 4, 4, 0),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(gl.polygon_offset(1.0, 1.0), Err(GlError::InvalidOperation));
    gl.end().unwrap();
    assert_eq!(gl.get_error(), Some(GlError::InvalidValue));
}

/// ARB_depth_texture: depth pixels of each type (GL 1.5 §3.6.4: unsigned
/// c / (2^b − 1), floats clamped) into each depth format; GL_DEPTH_COMPONENT
/// pixels and depth internal formats go together only (else
/// GL_INVALID_OPERATION), also for glTexSubImage2D.
#[test]
fn depth_images_from_every_type() {
    let mut gl = gl();
    let bytes: [u8; 2] = [0, 255];
    gl.pixel_store(false, parvo_gl::PixelStoreParam::Alignment, 1)
        .unwrap();
    gl.tex_image_2d(
        T2D,
        0,
        BaseFormat::DepthComponent,
        2,
        1,
        0,
        PixelFormat::DepthComponent,
        PixelType::UnsignedByte,
        Some(&bytes),
    )
    .unwrap();
    assert_eq!(
        gl.bound_texture()
            .unwrap()
            .level(0)
            .unwrap()
            .depth()
            .unwrap(),
        &[0.0, 1.0]
    );
    let shorts: Vec<u8> = [1000u16, 65535]
        .iter()
        .flat_map(|v| v.to_ne_bytes())
        .collect();
    gl.tex_image_2d_depth(
        T2D,
        0,
        DepthPrecision::Bits16,
        2,
        1,
        0,
        PixelType::UnsignedShort,
        Some(&shorts),
    )
    .unwrap();
    let d = gl
        .bound_texture()
        .unwrap()
        .level(0)
        .unwrap()
        .depth()
        .unwrap()
        .to_vec();
    assert_eq!(d, vec![(1000.0f64 / 65535.0) as f32, 1.0]);
    let ints: Vec<u8> = [u32::MAX / 2, 0]
        .iter()
        .flat_map(|v| v.to_ne_bytes())
        .collect();
    gl.tex_image_2d_depth(
        T2D,
        0,
        DepthPrecision::Bits24,
        2,
        1,
        0,
        PixelType::UnsignedInt,
        Some(&ints),
    )
    .unwrap();
    let d = gl
        .bound_texture()
        .unwrap()
        .level(0)
        .unwrap()
        .depth()
        .unwrap()
        .to_vec();
    assert_eq!(d, vec![DepthPrecision::Bits24.quantize(0.5), 0.0]);
    let floats: Vec<u8> = [0.25f32, 7.0]
        .iter()
        .flat_map(|v| v.to_ne_bytes())
        .collect();
    gl.tex_image_2d_depth(
        T2D,
        0,
        DepthPrecision::Bits32,
        2,
        1,
        0,
        PixelType::Float,
        Some(&floats),
    )
    .unwrap();
    let d = gl
        .bound_texture()
        .unwrap()
        .level(0)
        .unwrap()
        .depth()
        .unwrap()
        .to_vec();
    assert_eq!(d, vec![0.25, 1.0]);
    // Sub-images of depth pixels.
    let f: Vec<u8> = 0.75f32.to_ne_bytes().to_vec();
    gl.tex_sub_image_2d(
        T2D,
        0,
        1,
        0,
        1,
        1,
        PixelFormat::DepthComponent,
        PixelType::Float,
        &f,
    )
    .unwrap();
    assert_eq!(
        gl.bound_texture()
            .unwrap()
            .level(0)
            .unwrap()
            .depth()
            .unwrap(),
        &[0.25, 0.75]
    );
    // Mismatched formats.
    let op = Err(GlError::InvalidOperation);
    let rgba = [0u8; 8];
    assert_eq!(
        gl.tex_image_2d(
            T2D,
            0,
            BaseFormat::Rgba,
            1,
            1,
            0,
            PixelFormat::DepthComponent,
            PixelType::Float,
            Some(&rgba)
        ),
        op
    );
    assert_eq!(
        gl.tex_image_2d(
            T2D,
            0,
            BaseFormat::DepthComponent,
            1,
            1,
            0,
            PixelFormat::Rgba,
            PixelType::UnsignedByte,
            Some(&rgba)
        ),
        op
    );
    assert_eq!(
        gl.tex_sub_image_2d(
            T2D,
            0,
            0,
            0,
            1,
            1,
            PixelFormat::Rgba,
            PixelType::UnsignedByte,
            &rgba
        ),
        op
    );
    gl.tex_image_2d(
        T2D,
        1,
        BaseFormat::Rgb,
        1,
        1,
        0,
        PixelFormat::Rgb,
        PixelType::UnsignedByte,
        Some(&rgba),
    )
    .unwrap();
    assert_eq!(
        gl.tex_sub_image_2d(
            T2D,
            1,
            0,
            0,
            1,
            1,
            PixelFormat::DepthComponent,
            PixelType::Float,
            &rgba
        ),
        op
    );
    assert_eq!(
        gl.tex_image_2d_depth(
            T2D,
            -1,
            DepthPrecision::Bits16,
            1,
            1,
            0,
            PixelType::Float,
            None
        ),
        Err(GlError::InvalidValue)
    );
}

/// ARB_shadow, EXT_shadow_funcs, ARB_depth_texture: the parameters reach
/// the texture object, with GL's initial values (GL_NONE, GL_LEQUAL,
/// GL_LUMINANCE).
#[test]
fn compare_parameters_are_texture_state() {
    let mut gl = gl();
    let s = gl.bound_texture().map(|t| t.sampler).unwrap_or_default();
    assert_eq!(s.compare_mode, TextureCompareMode::None);
    assert_eq!(s.compare_func, CompareFunc::LessEqual);
    assert_eq!(s.depth_mode, DepthTextureMode::Luminance);
    gl.tex_parameter(
        T2D,
        TexParam::CompareMode(TextureCompareMode::CompareRToTexture),
    )
    .unwrap();
    gl.tex_parameter(T2D, TexParam::CompareFunc(CompareFunc::NotEqual))
        .unwrap();
    gl.tex_parameter(T2D, TexParam::DepthTextureMode(DepthTextureMode::Alpha))
        .unwrap();
    let s = gl.bound_texture().unwrap().sampler;
    assert_eq!(s.compare_mode, TextureCompareMode::CompareRToTexture);
    assert_eq!(s.compare_func, CompareFunc::NotEqual);
    assert_eq!(s.depth_mode, DepthTextureMode::Alpha);
}

/// GL 1.5 §3.5.5 and table 6.13: glPolygonOffset's state and enables, and
/// its effect in a draw read back through glReadPixels(GL_DEPTH_COMPONENT,
/// GL_FLOAT): with GL_POLYGON_OFFSET_FILL the depths move by units · 2^-24
/// on a triangle parallel to the window (m = 0); POINT and LINE are state
/// only.
#[test]
fn polygon_offset_state_and_effect() {
    let mut gl = gl();
    assert_eq!(gl.state().polygon_offset, Default::default());
    gl.polygon_offset(1.5, 64.0).unwrap();
    assert_eq!(
        (
            gl.state().polygon_offset.factor,
            gl.state().polygon_offset.units
        ),
        (1.5, 64.0)
    );
    for cap in [
        Cap::PolygonOffsetFill,
        Cap::PolygonOffsetLine,
        Cap::PolygonOffsetPoint,
    ] {
        assert!(!gl.is_enabled(cap).unwrap());
        gl.enable(cap).unwrap();
        assert!(gl.is_enabled(cap).unwrap());
        gl.disable(cap).unwrap();
    }
    let depth_at = |gl: &mut Context| -> f32 {
        let mut out = [0u8; 4];
        gl.read_pixels(
            12,
            10,
            1,
            1,
            PixelFormat::DepthComponent,
            PixelType::Float,
            &mut out,
        )
        .unwrap();
        f32::from_ne_bytes(out)
    };
    let draw = |gl: &mut Context| {
        gl.clear(ClearMask::DEPTH).unwrap();
        gl.enable(Cap::DepthTest).unwrap();
        gl.depth_func(CompareFunc::Always).unwrap();
        gl.begin(Primitive::Quads).unwrap();
        for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            gl.vertex3f(x, y, 0.25);
        }
        gl.end().unwrap();
    };
    draw(&mut gl);
    let plain = depth_at(&mut gl);
    assert_eq!(plain, 0.625);
    gl.enable(Cap::PolygonOffsetLine).unwrap();
    draw(&mut gl);
    assert_eq!(
        depth_at(&mut gl),
        plain,
        "GL_POLYGON_OFFSET_LINE leaves polygons alone"
    );
    gl.enable(Cap::PolygonOffsetFill).unwrap();
    draw(&mut gl);
    let moved = depth_at(&mut gl);
    assert_eq!(moved as f64, 0.625 + 64.0 * MIN_RESOLVABLE_DEPTH);
    // glReadPixels of depth as integers: round(d · (2^b − 1)).
    let mut out = [0u8; 2];
    gl.read_pixels(
        12,
        10,
        1,
        1,
        PixelFormat::DepthComponent,
        PixelType::UnsignedShort,
        &mut out,
    )
    .unwrap();
    assert_eq!(
        u16::from_ne_bytes(out),
        (moved as f64 * 65535.0).round() as u16
    );
    let mut short = [0u8; 1];
    assert_eq!(
        gl.read_pixels(
            0,
            0,
            2,
            1,
            PixelFormat::DepthComponent,
            PixelType::UnsignedByte,
            &mut short
        ),
        Err(GlError::InvalidOperation)
    );
}

/// The whole shadow-map path through the Rust API (GL 1.5 §3.8.14 with
/// §2.11.4's eye-linear texgen in its simplest form, the texture matrix
/// doing the projection): the depth of a floor with a square in front of
/// it, copied into a depth texture; then the floor drawn again with r the
/// floor's own depth: pixels behind the square compare as shadowed
/// (GL_LEQUAL fails), the others as lit.
#[test]
fn a_shadow_through_the_api() {
    let mut gl = gl();
    gl.clear(ClearMask::COLOR | ClearMask::DEPTH).unwrap();
    gl.enable(Cap::DepthTest).unwrap();
    let floor = |gl: &mut Context| {
        gl.begin(Primitive::Quads).unwrap();
        for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            // (s, t) = the window position in [0, 1]; r = 0.7 is nearer
            // than the floor's depth 0.75 (a margin against the map's
            // 24-bit quantization) and farther than the square's 0.25.
            gl.tex_coord4f((x + 1.0) / 2.0, (y + 1.0) / 2.0, 0.7, 1.0);
            gl.vertex3f(x, y, 0.5);
        }
        gl.end().unwrap();
    };
    floor(&mut gl);
    gl.begin(Primitive::Quads).unwrap();
    for (x, y) in [(-0.5, -0.5), (0.0, -0.5), (0.0, 0.0), (-0.5, 0.0)] {
        gl.vertex3f(x, y, -0.5);
    }
    gl.end().unwrap();
    gl.copy_tex_image_2d(
        T2D,
        0,
        BaseFormat::DepthComponent,
        0,
        0,
        W as i32,
        H as i32,
        0,
    )
    .unwrap();
    gl.tex_parameter(T2D, TexParam::MinFilter(MinFilter::Nearest))
        .unwrap();
    gl.tex_parameter(
        T2D,
        TexParam::CompareMode(TextureCompareMode::CompareRToTexture),
    )
    .unwrap();
    gl.enable(Cap::Texture2D).unwrap();
    gl.clear(ClearMask::COLOR | ClearMask::DEPTH).unwrap();
    floor(&mut gl);
    let fb = gl.framebuffer();
    // The square covered window x in [6, 12), y in [5, 10).
    assert_eq!(fb.pixel(8, 7), [0, 0, 0, 255]);
    assert_eq!(fb.pixel(2, 2), [255, 255, 255, 255]);
    assert_eq!(fb.pixel(20, 15), [255, 255, 255, 255]);
}

/// GL 1.5 §3.8.2 with the face targets of §3.8.6: glCopyTexImage2D and
/// glCopyTexSubImage2D into each face of the bound cube map take the
/// framebuffer's pixels into that face alone (the way an environment is
/// captured from six renders); GL_TEXTURE_CUBE_MAP names no image
/// (GL_INVALID_ENUM), a non-square copy into a face is GL_INVALID_VALUE,
/// and a depth format on a face GL_INVALID_OPERATION (ARB_depth_texture has
/// 2D depth textures only).
#[test]
fn copies_into_cube_map_faces() {
    use parvo::texture::CubeFace;
    let mut gl = Context::new(W, H).unwrap();
    let cube = gl.gen_textures(1).unwrap()[0];
    gl.bind_texture(TextureTarget::CubeMap, cube).unwrap();
    paint(&mut gl);
    for (k, face) in CubeFace::ALL.into_iter().enumerate() {
        // Face k takes the 8x8 square at (k, k).
        let k = k as i32;
        gl.copy_tex_image_2d(
            TextureTarget::CubeMapFace(face),
            0,
            CopyFormat::Color(BaseFormat::Rgba),
            k,
            k,
            8,
            8,
            0,
        )
        .unwrap();
        let img = gl
            .bound_image_levels(TextureTarget::CubeMapFace(face))
            .and_then(|t| t.level(0))
            .unwrap();
        for j in 0..8 {
            for i in 0..8 {
                let got = img.texel(i as u32, j as u32);
                assert_eq!(got, pattern(k + i, k + j), "{face:?} ({i}, {j})");
            }
        }
    }
    // A sub-image copy changes only its rectangle of its face.
    gl.copy_tex_sub_image_2d(
        TextureTarget::CubeMapFace(CubeFace::NegativeY),
        0,
        2,
        3,
        10,
        11,
        4,
        4,
    )
    .unwrap();
    let img = gl
        .bound_image_levels(TextureTarget::CubeMapFace(CubeFace::NegativeY))
        .and_then(|t| t.level(0))
        .unwrap();
    assert_eq!(img.texel(2, 3), pattern(10, 11));
    assert_eq!(img.texel(0, 0), pattern(3, 3));

    let err = |gl: &mut Context| gl.get_error();
    let _ = gl.copy_tex_image_2d(
        TextureTarget::CubeMap,
        0,
        CopyFormat::Color(BaseFormat::Rgb),
        0,
        0,
        8,
        8,
        0,
    );
    assert_eq!(err(&mut gl), Some(GlError::InvalidEnum));
    let _ = gl.copy_tex_image_2d(
        TextureTarget::CubeMapFace(CubeFace::PositiveX),
        0,
        CopyFormat::Color(BaseFormat::Rgb),
        0,
        0,
        8,
        4,
        0,
    );
    assert_eq!(err(&mut gl), Some(GlError::InvalidValue));
    let _ = gl.copy_tex_image_2d(
        TextureTarget::CubeMapFace(CubeFace::PositiveX),
        0,
        CopyFormat::Color(BaseFormat::DepthComponent),
        0,
        0,
        8,
        8,
        0,
    );
    assert_eq!(err(&mut gl), Some(GlError::InvalidOperation));
}
