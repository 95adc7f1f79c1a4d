//! The packed pixel types of GL 1.2 and the signed types through the Rust
//! API, in both directions: glDrawPixels and glTexImage2D unpack them
//! (GL 1.5 §3.6.4, tables 3.8–3.11), glReadPixels and glGetTexImage pack
//! them (§4.3.2, §6.1.4); the formats each type takes (GL_INVALID_OPERATION
//! otherwise); GL_*_SWAP_BYTES on whole elements; packed textures sampled
//! with GL_NEAREST (§3.8.1: conversion to the internal format). Every
//! expectation is computed from the tables with integer arithmetic.

use parvo::pipeline::{Primitive, TexEnvMode};
use parvo::texture::{BaseFormat, MagFilter, MinFilter, PackedType, PixelFormat, PixelType};
use parvo_gl::{Cap, Context, GlError, PixelStoreParam, TexEnvParam, TexParam, TextureTarget};

const T2D: TextureTarget = TextureTarget::Texture2D;
const W: usize = 16;

/// round(a / b) for positive integers (no ties occur where it is used:
/// b is odd or 255 and the numerators are even multiples).
fn div_round(a: u64, b: u64) -> u64 {
    (2 * a + b) / (2 * b)
}

/// An n-bit field value as the 8 bits the framebuffer and RGBA8 textures
/// keep: round(f · 255 / (2^n − 1)) (GL 1.5 §3.8.1, §4.3.2).
fn to8(f: u32, bits: u32) -> u8 {
    div_round(f as u64 * 255, (1u64 << bits) - 1) as u8
}

/// An 8-bit value packed into an n-bit field: round(v · (2^n − 1) / 255).
fn from8(v: u8, bits: u32) -> u32 {
    div_round(v as u64 * ((1u64 << bits) - 1), 255) as u32
}

/// The native-order bytes of element `e` of `p`.
fn elem_bytes(p: PackedType, e: u32) -> Vec<u8> {
    match p.size() {
        1 => vec![e as u8],
        2 => (e as u16).to_ne_bytes().to_vec(),
        _ => e.to_ne_bytes().to_vec(),
    }
}

/// The element read back from native-order bytes.
fn elem_of(p: PackedType, b: &[u8]) -> u32 {
    match p.size() {
        1 => b[0] as u32,
        2 => u16::from_ne_bytes([b[0], b[1]]) as u32,
        _ => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
    }
}

/// W groups of field values covering each field's extremes (0 and
/// 2^n − 1 in the first two pixels) and a spread of values between.
fn field_values(p: PackedType) -> Vec<[u32; 4]> {
    (0..W)
        .map(|i| {
            std::array::from_fn(|k| match p.field(k) {
                None => 0,
                Some(f) => match i {
                    0 => 0,
                    1 => f.max(),
                    _ => {
                        ((i as u32 * 37 + k as u32 * 11).wrapping_mul(2_654_435_761) >> 7) & f.max()
                    }
                },
            })
        })
        .collect()
}

/// The formats `p` takes (table 3.8).
fn formats(p: PackedType) -> Vec<PixelFormat> {
    if p.components() == 3 {
        vec![PixelFormat::Rgb]
    } else {
        vec![PixelFormat::Rgba, PixelFormat::Bgra]
    }
}

/// The RGBA place of component k of a group of `format`.
fn slot(format: PixelFormat, k: usize) -> usize {
    match format {
        PixelFormat::Bgra | PixelFormat::Bgr => [2, 1, 0, 3][k],
        _ => k,
    }
}

/// The RGBA8 pixel a group of field values becomes (missing A is 1).
fn rgba8(p: PackedType, format: PixelFormat, v: [u32; 4]) -> [u8; 4] {
    let mut out = [0, 0, 0, 255];
    for k in 0..p.components() {
        out[slot(format, k)] = to8(v[k], p.field(k).unwrap().bits);
    }
    out
}

/// The element a pixel stored as RGBA8 packs back into.
fn repack(p: PackedType, format: PixelFormat, px: [u8; 4]) -> u32 {
    let vals = std::array::from_fn(|k| match p.field(k) {
        Some(f) => from8(px[slot(format, k)], f.bits),
        None => 0,
    });
    p.join(vals)
}

fn client(p: PackedType, vals: &[[u32; 4]]) -> Vec<u8> {
    vals.iter()
        .flat_map(|&v| elem_bytes(p, p.join(v)))
        .collect()
}

fn read(gl: &mut Context, format: PixelFormat, ty: PixelType, bytes: usize) -> Vec<u8> {
    let mut out = vec![0xCD; bytes];
    gl.read_pixels_as(0, 0, W as i32, 1, format, ty, &mut out)
        .unwrap();
    out
}

/// GL 1.5 §3.6.4 and §4.3.2: for every packed type and every format it
/// takes, glDrawPixels of known bit patterns lands in the framebuffer as
/// round(f · 255 / (2^n − 1)) in the components' RGBA places, and
/// glReadPixels in the same type gives the fields back, round(v ·
/// (2^n − 1) / 255) of the stored bytes (the identity for fields of 8
/// bits or fewer).
#[test]
fn draw_and_read_every_packed_type_exactly() {
    for p in PackedType::ALL {
        for format in formats(p) {
            let ty = PixelType::Packed(p);
            let vals = field_values(p);
            let mut gl = Context::new(W as u32, 1).unwrap();
            gl.window_pos(0.0, 0.0, 0.0).unwrap();
            gl.draw_pixels(W as i32, 1, format, ty, Some(&client(p, &vals)))
                .unwrap();
            let got = read(&mut gl, PixelFormat::Rgba, PixelType::UnsignedByte, 4 * W);
            for (i, v) in vals.iter().enumerate() {
                let want = rgba8(p, format, *v);
                assert_eq!(got[4 * i..4 * i + 4], want, "{p:?} {format:?} pixel {i}");
            }
            let back = read(&mut gl, format, ty, p.size() * W);
            for (i, v) in vals.iter().enumerate() {
                let e = elem_of(p, &back[p.size() * i..]);
                let want = repack(p, format, rgba8(p, format, *v));
                assert_eq!(e, want, "{p:?} {format:?} pixel {i}");
                if (0..p.components()).all(|k| p.field(k).unwrap().bits <= 8) {
                    assert_eq!(e, p.join(*v), "{p:?} {format:?} pixel {i}: identity");
                }
            }
        }
    }
}

fn bind_new_texture(gl: &mut Context) {
    let name = gl.gen_textures(1).unwrap()[0];
    gl.bind_texture(T2D, name).unwrap();
}

/// GL 1.5 §3.8.1 and §6.1.4: glTexImage2D in every packed type and format
/// it takes, then glGetTexImage in the same type, gives the elements
/// through the RGBA8 texels; glTexSubImage2D too.
#[test]
fn texture_upload_and_get_tex_image_every_packed_type() {
    for p in PackedType::ALL {
        for format in formats(p) {
            let ty = PixelType::Packed(p);
            let vals = field_values(p);
            let internal = if p.components() == 3 {
                BaseFormat::Rgb
            } else {
                BaseFormat::Rgba
            };
            let mut gl = Context::new(4, 4).unwrap();
            bind_new_texture(&mut gl);
            let data = client(p, &vals);
            gl.tex_image_2d(T2D, 0, internal, W as i32, 1, 0, format, ty, Some(&data))
                .unwrap();
            let mut out = vec![0u8; p.size() * W];
            gl.get_tex_image(T2D, 0, format, ty, &mut out).unwrap();
            let mut rgba = vec![0u8; 4 * W];
            let ub = PixelType::UnsignedByte;
            gl.get_tex_image(T2D, 0, PixelFormat::Rgba, ub, &mut rgba)
                .unwrap();
            for (i, v) in vals.iter().enumerate() {
                let px = rgba8(p, format, *v);
                assert_eq!(rgba[4 * i..4 * i + 4], px, "{p:?} {format:?} texel {i}");
                let e = elem_of(p, &out[p.size() * i..]);
                assert_eq!(e, repack(p, format, px), "{p:?} {format:?} texel {i}");
            }
            // glTexSubImage2D: pixel 3 replaced by pixel 1's pattern.
            let one = elem_bytes(p, p.join(vals[1]));
            gl.tex_sub_image_2d(T2D, 0, 3, 0, 1, 1, format, ty, &one)
                .unwrap();
            gl.get_tex_image(T2D, 0, PixelFormat::Rgba, ub, &mut rgba)
                .unwrap();
            assert_eq!(rgba[12..16], rgba8(p, format, vals[1]), "{p:?} sub-image");
        }
    }
}

const ALL_FORMATS: [PixelFormat; 11] = [
    PixelFormat::Red,
    PixelFormat::Green,
    PixelFormat::Blue,
    PixelFormat::Alpha,
    PixelFormat::Rgb,
    PixelFormat::Rgba,
    PixelFormat::Bgr,
    PixelFormat::Bgra,
    PixelFormat::Luminance,
    PixelFormat::LuminanceAlpha,
    PixelFormat::DepthComponent,
];

/// GL 1.5 §3.6.4 (table 3.8), §4.3.2, §3.8.1: a packed type with a format
/// whose component count differs is GL_INVALID_OPERATION for every
/// command, with or without data, and changes nothing.
#[test]
fn mismatched_formats_are_invalid_operation() {
    let io = Err(GlError::InvalidOperation);
    for p in PackedType::ALL {
        let ty = PixelType::Packed(p);
        for format in ALL_FORMATS {
            if p.accepts(format) {
                continue;
            }
            let what = format!("{p:?} {format:?}");
            let data = vec![0x5Au8; 64];
            let mut gl = Context::new(4, 4).unwrap();
            gl.window_pos(0.0, 0.0, 0.0).unwrap();
            let rgba = BaseFormat::Rgba;
            for d in [Some(&data[..]), None] {
                assert_eq!(gl.draw_pixels(2, 2, format, ty, d), io, "{what}");
                bind_new_texture(&mut gl);
                let r = gl.tex_image_2d(T2D, 0, rgba, 2, 2, 0, format, ty, d);
                assert_eq!(r, io, "{what}");
                assert_eq!(gl.tex_level_size(0), None, "{what}: no image");
            }
            let unsized_depth = parvo::texture::DepthPrecision::UNSIZED;
            let r = gl.tex_image_2d_depth(T2D, 0, unsized_depth, 2, 2, 0, ty, None);
            assert_eq!(r, io, "{what}: depth");
            // A defined level, then a mismatched sub-image and read-back.
            let ub = PixelType::UnsignedByte;
            gl.tex_image_2d(T2D, 0, rgba, 2, 2, 0, PixelFormat::Rgba, ub, Some(&data))
                .unwrap();
            let r = gl.tex_sub_image_2d(T2D, 0, 0, 0, 1, 1, format, ty, &data);
            assert_eq!(r, io, "{what}");
            let mut out = vec![0xCDu8; 64];
            assert_eq!(gl.read_pixels_as(0, 0, 2, 2, format, ty, &mut out), io);
            assert_eq!(gl.get_tex_image(T2D, 0, format, ty, &mut out), io);
            assert!(out.iter().all(|&b| b == 0xCD), "{what}: nothing written");
        }
    }
}

/// GL 1.5 §3.6.4 and §4.3.2: GL_UNPACK_SWAP_BYTES and GL_PACK_SWAP_BYTES
/// reverse the bytes of each whole packed element (a no-op for the byte
/// types).
#[test]
fn swap_bytes_reverse_whole_elements() {
    for p in PackedType::ALL {
        let format = formats(p)[0];
        let ty = PixelType::Packed(p);
        let vals = field_values(p);
        let swapped: Vec<u8> = vals
            .iter()
            .flat_map(|&v| {
                let mut b = elem_bytes(p, p.join(v));
                b.reverse();
                b
            })
            .collect();
        let mut gl = Context::new(W as u32, 1).unwrap();
        gl.pixel_store(false, PixelStoreParam::SwapBytes, 1)
            .unwrap();
        gl.window_pos(0.0, 0.0, 0.0).unwrap();
        gl.draw_pixels(W as i32, 1, format, ty, Some(&swapped))
            .unwrap();
        let got = read(&mut gl, PixelFormat::Rgba, PixelType::UnsignedByte, 4 * W);
        let plain = read(&mut gl, format, ty, p.size() * W);
        gl.pixel_store(true, PixelStoreParam::SwapBytes, 1).unwrap();
        let rev = read(&mut gl, format, ty, p.size() * W);
        for (i, v) in vals.iter().enumerate() {
            assert_eq!(got[4 * i..4 * i + 4], rgba8(p, format, *v), "{p:?} {i}");
            let s = p.size();
            let mut r = plain[s * i..s * (i + 1)].to_vec();
            r.reverse();
            assert_eq!(rev[s * i..s * (i + 1)], r, "{p:?} {i}: packed swapped");
        }
        // The texture path too.
        let mut gl = Context::new(4, 4).unwrap();
        gl.pixel_store(false, PixelStoreParam::SwapBytes, 1)
            .unwrap();
        bind_new_texture(&mut gl);
        let internal = BaseFormat::Rgba;
        gl.tex_image_2d(T2D, 0, internal, W as i32, 1, 0, format, ty, Some(&swapped))
            .unwrap();
        let mut rgba = vec![0u8; 4 * W];
        let ub = PixelType::UnsignedByte;
        gl.get_tex_image(T2D, 0, PixelFormat::Rgba, ub, &mut rgba)
            .unwrap();
        for (i, v) in vals.iter().enumerate() {
            assert_eq!(
                rgba[4 * i..4 * i + 4],
                rgba8(p, format, *v),
                "{p:?} tex {i}"
            );
        }
    }
}

/// Draws a `w` x `h` texture over a `w` x `h` framebuffer with
/// GL_NEAREST and GL_REPLACE (each pixel centre on its texel's centre)
/// and reads the picture back as RGBA8.
fn sample_nearest(gl: &mut Context, w: u32, h: u32) -> Vec<u8> {
    gl.tex_parameter(T2D, TexParam::MinFilter(MinFilter::Nearest))
        .unwrap();
    gl.tex_parameter(T2D, TexParam::MagFilter(MagFilter::Nearest))
        .unwrap();
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Replace)).unwrap();
    gl.enable(Cap::Texture2D).unwrap();
    gl.matrix_mode(parvo_gl::MatrixMode::Projection).unwrap();
    gl.load_identity().unwrap();
    gl.ortho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0).unwrap();
    gl.matrix_mode(parvo_gl::MatrixMode::Modelview).unwrap();
    gl.begin(Primitive::Quads).unwrap();
    for (s, t) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        gl.tex_coord2f(s, t);
        gl.vertex2f(s, t);
    }
    gl.end().unwrap();
    let mut out = vec![0u8; (4 * w * h) as usize];
    gl.read_pixels_as(
        0,
        0,
        w as i32,
        h as i32,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        &mut out,
    )
    .unwrap();
    out
}

/// GL 1.5 §3.8.1 (conversion to the internal format) and §3.8.8: a
/// GL_UNSIGNED_SHORT_5_6_5 and a GL_UNSIGNED_SHORT_4_4_4_4 texture
/// sampled with GL_NEAREST give every texel's fields expanded to 8 bits,
/// round(f · 255 / (2^n − 1)), e.g. 5-bit 16 → 132, 6-bit 1 → 4.
#[test]
fn packed_textures_sample_their_expanded_colours() {
    let (w, h) = (8u32, 8u32);
    let cases: [(PackedType, PixelFormat, BaseFormat); 2] = [
        (
            PackedType::UnsignedShort565,
            PixelFormat::Rgb,
            BaseFormat::Rgb,
        ),
        (
            PackedType::UnsignedShort4444,
            PixelFormat::Rgba,
            BaseFormat::Rgba,
        ),
    ];
    for (p, format, internal) in cases {
        // Texel i takes field values i, i + 1, ... modulo each width: all
        // 32 (64) values of each field appear across the 64 texels.
        let vals: Vec<[u32; 4]> = (0..w * h)
            .map(|i| {
                std::array::from_fn(|k| match p.field(k) {
                    Some(f) => (i + 7 * k as u32) & f.max(),
                    None => 0,
                })
            })
            .collect();
        let mut gl = Context::new(w, h).unwrap();
        bind_new_texture(&mut gl);
        let data = client(p, &vals);
        let ty = PixelType::Packed(p);
        gl.tex_image_2d(
            T2D,
            0,
            internal,
            w as i32,
            h as i32,
            0,
            format,
            ty,
            Some(&data),
        )
        .unwrap();
        let got = sample_nearest(&mut gl, w, h);
        for (i, v) in vals.iter().enumerate() {
            assert_eq!(
                got[4 * i..4 * i + 4],
                rgba8(p, format, *v),
                "{p:?} texel {i}"
            );
        }
    }
    assert_eq!(to8(16, 5), 132);
    assert_eq!(to8(1, 6), 4);
    assert_eq!(to8(7, 4), 119);
}

/// GL 1.5 §4.3.2, table 3.11: glReadPixels as GL_BGRA with
/// GL_UNSIGNED_INT_8_8_8_8_REV gives A << 24 | R << 16 | G << 8 | B, the
/// RGBA bytes reordered; GL_RGBA with GL_UNSIGNED_INT_8_8_8_8 gives
/// R << 24 | G << 16 | B << 8 | A.
#[test]
fn read_8888_rev_bgra_is_the_rgba_bytes_reordered() {
    let px: Vec<u8> = (0..W as u8)
        .flat_map(|i| [i * 16, 255 - i * 9, i * 3 + 1, 128 ^ i])
        .collect();
    let mut gl = Context::new(W as u32, 1).unwrap();
    gl.window_pos(0.0, 0.0, 0.0).unwrap();
    gl.draw_pixels(
        W as i32,
        1,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        Some(&px),
    )
    .unwrap();
    let rgba = read(&mut gl, PixelFormat::Rgba, PixelType::UnsignedByte, 4 * W);
    assert_eq!(rgba, px);
    let rev = PixelType::Packed(PackedType::UnsignedInt8888Rev);
    let fwd = PixelType::Packed(PackedType::UnsignedInt8888);
    let a = read(&mut gl, PixelFormat::Bgra, rev, 4 * W);
    let b = read(&mut gl, PixelFormat::Rgba, fwd, 4 * W);
    for i in 0..W {
        let [r, g, bl, al] = [0, 1, 2, 3].map(|k| px[4 * i + k] as u32);
        let e = u32::from_ne_bytes(a[4 * i..4 * i + 4].try_into().unwrap());
        assert_eq!(e, al << 24 | r << 16 | g << 8 | bl, "pixel {i}");
        let e = u32::from_ne_bytes(b[4 * i..4 * i + 4].try_into().unwrap());
        assert_eq!(e, r << 24 | g << 16 | bl << 8 | al, "pixel {i}");
    }
    // On a little-endian machine the first is the bytes of GL_BGRA as
    // unsigned bytes.
    if cfg!(target_endian = "little") {
        let bgra = read(&mut gl, PixelFormat::Bgra, PixelType::UnsignedByte, 4 * W);
        assert_eq!(a, bgra);
    }
}

/// GL 1.5 table 2.9 and §3.8.1: textures take the signed types, (2c + 1)
/// / (2^b − 1) clamped to [0, 1]: the most negative value 0, the most
/// positive 1, and 0 as 1/(2^b − 1).
#[test]
fn signed_types_upload_textures() {
    let mut gl = Context::new(4, 4).unwrap();
    bind_new_texture(&mut gl);
    let rgba = BaseFormat::Rgba;
    let lum = PixelFormat::Luminance;
    let ub = PixelType::UnsignedByte;
    let mut out = [0u8; 16];
    let mut get = |gl: &mut Context| {
        gl.get_tex_image(T2D, 0, PixelFormat::Rgba, ub, &mut out)
            .unwrap();
        [out[0], out[4], out[8], out[12]]
    };
    let bytes: Vec<u8> = [-128i8, 127, 0, 63].iter().map(|&c| c as u8).collect();
    gl.tex_image_2d(T2D, 0, rgba, 4, 1, 0, lum, PixelType::Byte, Some(&bytes))
        .unwrap();
    // 63: 127/255 → 127.
    assert_eq!(get(&mut gl), [0, 255, 1, 127]);
    let shorts: Vec<u8> = [i16::MIN, i16::MAX, 0, 16383]
        .iter()
        .flat_map(|c| c.to_ne_bytes())
        .collect();
    gl.tex_image_2d(T2D, 0, rgba, 4, 1, 0, lum, PixelType::Short, Some(&shorts))
        .unwrap();
    // 16383: 32767/65535 · 255 = 127.498… → 127.
    assert_eq!(get(&mut gl), [0, 255, 0, 127]);
    let ints: Vec<u8> = [i32::MIN, i32::MAX, 0, -1]
        .iter()
        .flat_map(|c| c.to_ne_bytes())
        .collect();
    gl.tex_image_2d(T2D, 0, rgba, 4, 1, 0, lum, PixelType::Int, Some(&ints))
        .unwrap();
    // −1: (−2 + 1)/(2^32 − 1) < 0 → 0.
    assert_eq!(get(&mut gl), [0, 255, 0, 0]);
}

/// GL 1.5 §3.8.1 with ARB_texture_cube_map's face targets: a face takes a
/// packed image (and a packed sub-image) as a 2D texture does, and a
/// mismatched format is GL_INVALID_OPERATION there too.
#[test]
fn cube_faces_take_packed_types() {
    use parvo::texture::CubeFace;
    let face = TextureTarget::CubeMapFace(CubeFace::NegativeY);
    let p = PackedType::UnsignedShort1555Rev;
    let ty = PixelType::Packed(p);
    let vals: Vec<[u32; 4]> = (0..4u32).map(|i| [i * 10, 31 - i, i * 7, i & 1]).collect();
    let mut gl = Context::new(4, 4).unwrap();
    let name = gl.gen_textures(1).unwrap()[0];
    gl.bind_texture(TextureTarget::CubeMap, name).unwrap();
    let rgba = BaseFormat::Rgba;
    let data = client(p, &vals);
    let bgra = PixelFormat::Bgra;
    gl.tex_image_2d(face, 0, rgba, 2, 2, 0, bgra, ty, Some(&data))
        .unwrap();
    let sub = client(PackedType::UnsignedShort565, &[[31, 0, 16, 0]]);
    let t565 = PixelType::Packed(PackedType::UnsignedShort565);
    gl.tex_sub_image_2d(face, 0, 1, 1, 1, 1, PixelFormat::Rgb, t565, &sub)
        .unwrap();
    let lum = PixelFormat::Luminance;
    assert_eq!(
        gl.tex_image_2d(face, 0, rgba, 2, 2, 0, lum, ty, Some(&data)),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        gl.tex_sub_image_2d(face, 0, 0, 0, 1, 1, PixelFormat::Bgr, t565, &sub),
        Err(GlError::InvalidOperation)
    );
    let tex = gl.bound_cube_map().unwrap();
    let texels = tex
        .face(CubeFace::NegativeY)
        .unwrap()
        .level(0)
        .unwrap()
        .texels();
    for (i, v) in vals.iter().enumerate().take(3) {
        assert_eq!(texels[i], rgba8(p, bgra, *v), "texel {i}");
    }
    assert_eq!(texels[3], [255, 0, 132, 255]);
}

/// GL 1.5 §4.3.2: `Context::read_pixels` (the Rust API's glReadPixels)
/// honours GL_PACK_SWAP_BYTES, colour and depth.
#[test]
fn read_pixels_honours_pack_swap_bytes() {
    let mut gl = Context::new(1, 1).unwrap();
    gl.window_pos(0.0, 0.0, 0.0).unwrap();
    let px = [10u8, 20, 30, 40];
    gl.draw_pixels(1, 1, PixelFormat::Rgba, PixelType::UnsignedByte, Some(&px))
        .unwrap();
    gl.pixel_store(true, PixelStoreParam::SwapBytes, 1).unwrap();
    let mut out = [0u8; 4];
    let t = PixelType::Packed(PackedType::UnsignedInt8888);
    gl.read_pixels(0, 0, 1, 1, PixelFormat::Rgba, t, &mut out)
        .unwrap();
    assert_eq!(out, 0x0A14_1E28u32.to_be_bytes());
    // A depth of 0x1234 / 65535 drawn, then read with swapped bytes.
    gl.enable(Cap::DepthTest).unwrap();
    let us = PixelType::UnsignedShort;
    let z = 0x1234u16.to_ne_bytes();
    gl.draw_pixels(1, 1, PixelFormat::DepthComponent, us, Some(&z))
        .unwrap();
    let mut d = [0u8; 2];
    gl.read_pixels(0, 0, 1, 1, PixelFormat::DepthComponent, us, &mut d)
        .unwrap();
    let mut want = z;
    want.reverse();
    assert_eq!(d, want);
}
