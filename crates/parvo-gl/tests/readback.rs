//! glReadPixels in every format and type (GL 1.5 §4.3.2, tables
//! 4.6–4.7) with the pack modes and the pixel transfer, and glGetTexImage
//! (§6.1.4, table 6.1), through the Rust API.

use parvo::texture::{BaseFormat, PixelFormat, PixelType};
use parvo_gl::{
    Cap, ClearMask, Context, GlError, PixelDataType, PixelStoreParam, PixelTransferParam,
    TextureTarget,
};

const PX: [u8; 4] = [200, 100, 10, 128];

/// A 2x1 framebuffer: PX at (0, 0), (255, 255, 255, 255) at (1, 0).
fn gl() -> Context {
    let mut gl = Context::new(2, 1).unwrap();
    let data = [PX, [255; 4]].concat();
    gl.window_pos(0.0, 0.0, 0.0).unwrap();
    gl.draw_pixels(
        2,
        1,
        PixelFormat::Rgba,
        PixelDataType::UnsignedByte,
        Some(&data),
    )
    .unwrap();
    gl
}

fn read(gl: &mut Context, w: i32, format: PixelFormat, ty: PixelDataType) -> Vec<u8> {
    let mut out = vec![0xCD; 64];
    gl.read_pixels_as(0, 0, w, 1, format, ty, &mut out).unwrap();
    out
}

/// GL 1.5 §4.3.2: the components of each format, GL_LUMINANCE = R + G + B
/// clamped; table 4.7: each type's conversion.
#[test]
fn every_format_and_type_per_4_3_2() {
    let gl = gl();
    use PixelDataType::*;
    use PixelFormat::*;
    let ub = |f| read(&mut gl.clone(), 1, f, UnsignedByte);
    assert_eq!(ub(Rgba)[..4], PX);
    assert_eq!(ub(Rgb)[..4], [200, 100, 10, 0xCD]);
    assert_eq!(ub(Bgra)[..4], [10, 100, 200, 128]);
    assert_eq!(ub(Bgr)[..3], [10, 100, 200]);
    assert_eq!(ub(Red)[..2], [200, 0xCD]);
    assert_eq!(ub(Green)[0], 100);
    assert_eq!(ub(Blue)[0], 10);
    assert_eq!(ub(Alpha)[0], 128);
    assert_eq!(ub(Luminance)[..2], [255, 0xCD]);
    assert_eq!(ub(LuminanceAlpha)[..2], [255, 128]);
    let mut g = gl.clone();
    // Signed: ((2^b − 1) c − 1) / 2.
    assert_eq!(read(&mut g, 2, Red, Byte)[..2], [99, 127]);
    let s = read(&mut g, 2, Red, Short);
    assert_eq!(i16::from_ne_bytes([s[0], s[1]]) as i32, (200 * 257 - 1) / 2);
    assert_eq!(i16::from_ne_bytes([s[2], s[3]]), 32767);
    let s = read(&mut g, 1, Green, UnsignedShort);
    assert_eq!(u16::from_ne_bytes([s[0], s[1]]), 100 * 257);
    let s = read(&mut g, 1, Alpha, UnsignedInt);
    assert_eq!(
        u32::from_ne_bytes([s[0], s[1], s[2], s[3]]),
        128 * 0x0101_0101
    );
    let s = read(&mut g, 2, Red, Int);
    assert_eq!(i32::from_ne_bytes([s[4], s[5], s[6], s[7]]), i32::MAX);
    let s = read(&mut g, 1, Blue, Float);
    assert_eq!(f32::from_ne_bytes([s[0], s[1], s[2], s[3]]), 10.0 / 255.0);
    // The old entry point agrees with the new one where both apply.
    let mut a = vec![0u8; 8];
    g.read_pixels(0, 0, 2, 1, Rgba, PixelType::UnsignedShort, &mut a)
        .unwrap_err();
    let mut a = vec![0u8; 16];
    g.read_pixels(0, 0, 2, 1, Rgba, PixelType::UnsignedShort, &mut a)
        .unwrap();
    assert_eq!(a, read(&mut g, 2, Rgba, UnsignedShort)[..16]);
}

/// GL 1.5 §4.3.2 and table 4.5: the pack modes, GL_PACK_SWAP_BYTES
/// included; bytes between rows and skipped groups are left untouched.
#[test]
fn pack_modes_per_4_3_2() {
    let mut gl = gl();
    gl.pixel_store(true, PixelStoreParam::SwapBytes, 1).unwrap();
    let s = read(&mut gl, 1, PixelFormat::Red, PixelDataType::UnsignedShort);
    assert_eq!(
        u16::from_ne_bytes([s[0], s[1]]),
        (200u16 * 257).swap_bytes()
    );
    gl.pixel_store(true, PixelStoreParam::SwapBytes, 0).unwrap();
    gl.pixel_store(true, PixelStoreParam::SkipPixels, 1)
        .unwrap();
    gl.pixel_store(true, PixelStoreParam::Alignment, 1).unwrap();
    let s = read(&mut gl, 1, PixelFormat::Rgb, PixelDataType::UnsignedByte);
    assert_eq!(s[..7], [0xCD, 0xCD, 0xCD, 200, 100, 10, 0xCD]);
    let mut short = [0u8; 5];
    assert_eq!(
        gl.read_pixels_as(
            0,
            0,
            1,
            1,
            PixelFormat::Rgb,
            PixelDataType::UnsignedByte,
            &mut short
        ),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        gl.read_pixels_as(
            0,
            0,
            -1,
            1,
            PixelFormat::Rgb,
            PixelDataType::UnsignedByte,
            &mut short
        ),
        Err(GlError::InvalidValue)
    );
}

/// GL 1.5 §4.3.2: reads go through the pixel transfer; depth through the
/// depth scale and bias.
#[test]
fn transfer_and_depth_per_4_3_2() {
    let mut gl = gl();
    gl.pixel_transfer(PixelTransferParam::Scale(0), 0.5)
        .unwrap();
    gl.pixel_transfer(PixelTransferParam::Bias(3), 0.5).unwrap();
    let s = read(&mut gl, 1, PixelFormat::Rgba, PixelDataType::UnsignedByte);
    assert_eq!(s[..4], [100, 100, 10, 255]);
    gl.pixel_transfer(PixelTransferParam::Scale(0), 1.0)
        .unwrap();
    gl.pixel_transfer(PixelTransferParam::Bias(3), 0.0).unwrap();
    gl.clear_depth(0.5).unwrap();
    gl.clear(ClearMask::DEPTH).unwrap();
    let s = read(
        &mut gl,
        1,
        PixelFormat::DepthComponent,
        PixelDataType::UnsignedShort,
    );
    assert_eq!(u16::from_ne_bytes([s[0], s[1]]), 32768);
    gl.pixel_transfer(PixelTransferParam::DepthScale, 0.5)
        .unwrap();
    let s = read(
        &mut gl,
        1,
        PixelFormat::DepthComponent,
        PixelDataType::Float,
    );
    assert_eq!(f32::from_ne_bytes([s[0], s[1], s[2], s[3]]), 0.25);
    gl.enable(Cap::DepthTest).unwrap();
}

/// GL 1.5 §6.1.4 and table 6.1: glGetTexImage returns a level as its
/// base format's components; GL_LUMINANCE is R there.
#[test]
fn get_tex_image_per_6_1_4() {
    let mut gl = Context::new(4, 4).unwrap();
    let t = gl.gen_textures(1).unwrap()[0];
    gl.bind_texture(TextureTarget::Texture2D, t).unwrap();
    let data: Vec<u8> = (0..16).map(|i| i * 10).collect();
    gl.tex_image_2d(
        TextureTarget::Texture2D,
        0,
        BaseFormat::Rgba,
        2,
        2,
        0,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        Some(&data),
    )
    .unwrap();
    let mut out = vec![0u8; 16];
    gl.get_tex_image(
        TextureTarget::Texture2D,
        0,
        PixelFormat::Rgba,
        PixelDataType::UnsignedByte,
        &mut out,
    )
    .unwrap();
    assert_eq!(out, data);
    gl.tex_image_2d(
        TextureTarget::Texture2D,
        0,
        BaseFormat::Luminance,
        2,
        1,
        0,
        PixelFormat::Luminance,
        PixelType::UnsignedByte,
        Some(&[40, 250]),
    )
    .unwrap();
    let mut out = vec![0u8; 8];
    gl.get_tex_image(
        TextureTarget::Texture2D,
        0,
        PixelFormat::Rgba,
        PixelDataType::UnsignedByte,
        &mut out,
    )
    .unwrap();
    assert_eq!(out, [40, 0, 0, 255, 250, 0, 0, 255]);
    let mut out = vec![0u8; 2];
    gl.get_tex_image(
        TextureTarget::Texture2D,
        0,
        PixelFormat::Luminance,
        PixelDataType::UnsignedByte,
        &mut out,
    )
    .unwrap();
    assert_eq!(out, [40, 250]);
    assert_eq!(
        gl.get_tex_image(
            TextureTarget::Texture2D,
            -1,
            PixelFormat::Rgba,
            PixelDataType::UnsignedByte,
            &mut out
        ),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        gl.get_tex_image(
            TextureTarget::Texture2D,
            0,
            PixelFormat::DepthComponent,
            PixelDataType::Float,
            &mut out
        ),
        Err(GlError::InvalidOperation)
    );
}

/// GL 1.5 §3.8.1 and §3.6.5: a texture image is unpacked with
/// GL_UNPACK_SWAP_BYTES and goes through the pixel transfer.
#[test]
fn tex_image_unpack_goes_through_transfer_per_3_8_1() {
    let mut gl = Context::new(4, 4).unwrap();
    let t = gl.gen_textures(1).unwrap()[0];
    gl.bind_texture(TextureTarget::Texture2D, t).unwrap();
    gl.pixel_transfer(PixelTransferParam::Scale(0), 0.5)
        .unwrap();
    gl.pixel_store(false, PixelStoreParam::SwapBytes, 1)
        .unwrap();
    let data: Vec<u8> = [65535u16, 0x00FF, 0, 65535]
        .iter()
        .flat_map(|v| v.swap_bytes().to_ne_bytes())
        .collect();
    gl.tex_image_2d(
        TextureTarget::Texture2D,
        0,
        BaseFormat::Rgba,
        1,
        1,
        0,
        PixelFormat::Rgba,
        PixelType::UnsignedShort,
        Some(&data),
    )
    .unwrap();
    gl.pixel_transfer(PixelTransferParam::Scale(0), 1.0)
        .unwrap();
    let mut out = vec![0u8; 4];
    gl.get_tex_image(
        TextureTarget::Texture2D,
        0,
        PixelFormat::Rgba,
        PixelDataType::UnsignedByte,
        &mut out,
    )
    .unwrap();
    assert_eq!(out, [128, 1, 0, 255]);
}
