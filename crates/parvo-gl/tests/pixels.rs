//! The raster position and pixel rectangles through the Rust API:
//! glRasterPos and glWindowPos (GL 1.5 §2.13), glBitmap (§3.7),
//! glDrawPixels with the pixel transfer and zoom (§3.6.4–3.6.5, §4.3.1),
//! glCopyPixels (§4.3.3) and the pixel-store modes (§3.6.1).

use parvo::pipeline::{CompareFunc, Primitive};
use parvo::texture::PixelFormat;
use parvo_gl::{
    Cap, ClearMask, Context, CopyPixelsType, GlError, MatrixMode, PixelDataType, PixelMap,
    PixelStoreParam, PixelTransferParam,
};

fn gl(w: u32, h: u32) -> Context {
    Context::new(w, h).unwrap()
}

/// The pixels of the framebuffer that are not black, as (x, y).
fn lit(gl: &Context) -> Vec<(u32, u32)> {
    let fb = gl.framebuffer();
    let mut v = Vec::new();
    for y in 0..fb.height() {
        for x in 0..fb.width() {
            if fb.pixel(x, y)[..3] != [0, 0, 0] {
                v.push((x, y));
            }
        }
    }
    v
}

/// GL 1.5 §2.13: the raster position is a vertex: transformed to window
/// coordinates, with the current colour and texture coordinates (through
/// the texture matrix), its eye distance, and valid only inside the view
/// volume; an invalid one keeps its other values.
#[test]
fn raster_pos_is_transformed_and_clipped_per_2_13() {
    let mut gl = gl(64, 32);
    let p = *gl.raster_pos_state();
    assert!(p.valid);
    assert_eq!(p.window, [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(p.color, [1.0; 4]);
    gl.color4f(0.25, 0.5, 0.75, 1.0);
    gl.tex_coord4f(1.0, 2.0, 3.0, 1.0);
    gl.matrix_mode(MatrixMode::Texture).unwrap();
    gl.scalef(2.0, 2.0, 2.0).unwrap();
    gl.matrix_mode(MatrixMode::Modelview).unwrap();
    gl.translatef(0.0, 0.0, -0.5).unwrap();
    gl.raster_pos(0.5, -0.5, 0.0, 1.0).unwrap();
    let p = *gl.raster_pos_state();
    assert!(p.valid);
    assert_eq!(p.window, [48.0, 8.0, 0.25, 1.0]);
    assert_eq!(p.color, [0.25, 0.5, 0.75, 1.0]);
    assert_eq!(p.texcoords[0], [2.0, 4.0, 6.0, 1.0]);
    // Units without texturing get their coordinates too.
    assert_eq!(p.texcoords[1], [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(p.distance, (0.5f32 * 0.5 + 0.5 * 0.5 + 0.5 * 0.5).sqrt());
    // Outside the view volume (x > w, or behind: w < 0): invalid.
    gl.color4f(1.0, 0.0, 0.0, 1.0);
    gl.raster_pos(1.5, 0.0, 0.0, 1.0).unwrap();
    let q = *gl.raster_pos_state();
    assert!(!q.valid);
    assert_eq!(q.window, p.window);
    assert_eq!(q.color, p.color);
    gl.raster_pos(0.0, 0.0, 0.0, -1.0).unwrap();
    assert!(!gl.raster_pos_state().valid);
    // The viewport and depth range map it.
    gl.load_identity().unwrap();
    gl.viewport(10, 20, 20, 10).unwrap();
    gl.depth_range(0.5, 1.0).unwrap();
    gl.raster_pos(-1.0, 1.0, 1.0, 1.0).unwrap();
    assert_eq!(gl.raster_pos_state().window, [10.0, 30.0, 1.0, 1.0]);
    // In homogeneous form.
    gl.raster_pos(0.5, 0.5, 0.0, 2.0).unwrap();
    assert_eq!(gl.raster_pos_state().window, [22.5, 26.25, 0.75, 2.0]);
    // Not between glBegin and glEnd.
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(
        gl.raster_pos(0.0, 0.0, 0.0, 1.0),
        Err(GlError::InvalidOperation)
    );
    gl.end().unwrap();
}

/// GL 1.5 §2.13 with lighting: the raster colour is the lit colour.
#[test]
fn raster_color_is_lit_per_2_13() {
    let mut gl = gl(16, 16);
    gl.enable(Cap::Lighting).unwrap();
    gl.color4f(1.0, 0.0, 0.0, 1.0);
    gl.raster_pos(0.0, 0.0, 0.0, 1.0).unwrap();
    // No light on: the scene ambient 0.2 times the material ambient 0.2,
    // alpha the diffuse material's (1).
    let c = gl.raster_pos_state().color;
    for k in 0..3 {
        assert!((c[k] - 0.04).abs() < 1e-6, "{c:?}");
    }
    assert!((c[3] - 1.0).abs() < 1e-6, "{c:?}");
}

/// GL 1.4 §2.13: glWindowPos sets window coordinates directly, z through
/// the depth range, the current colour unlit and texture coordinates
/// untransformed, distance 0, always valid.
#[test]
fn window_pos_per_2_13() {
    let mut gl = gl(16, 16);
    gl.raster_pos(9.0, 0.0, 0.0, 1.0).unwrap();
    assert!(!gl.raster_pos_state().valid);
    gl.depth_range(0.2, 0.6).unwrap();
    gl.matrix_mode(MatrixMode::Texture).unwrap();
    gl.scalef(2.0, 2.0, 2.0).unwrap();
    gl.enable(Cap::Lighting).unwrap();
    gl.color4f(0.5, 0.25, 1.0, 0.5);
    gl.tex_coord4f(1.0, 2.0, 3.0, 4.0);
    gl.window_pos(-3.5, 100.0, 0.5).unwrap();
    let p = *gl.raster_pos_state();
    assert!(p.valid);
    assert_eq!(p.window[..2], [-3.5, 100.0]);
    assert!((p.window[2] - 0.4).abs() < 1e-6);
    assert_eq!(p.window[3], 1.0);
    assert_eq!(p.color, [0.5, 0.25, 1.0, 0.5]);
    assert_eq!(p.texcoords[0], [1.0, 2.0, 3.0, 4.0]);
    assert_eq!(p.distance, 0.0);
}

/// An 8x8 'F' (rows bottom to top, MSB = leftmost pixel).
const F: [u8; 8] = [0x60, 0x60, 0x60, 0x7C, 0x60, 0x60, 0x7E, 0x00];

/// GL 1.5 §3.7: a bitmap's set bits become fragments of the raster colour
/// at (floor(xr − xo) + i, floor(yr − yo) + j); the raster position then
/// moves by (xmove, ymove).
#[test]
fn bitmap_bits_per_3_7() {
    let mut gl = gl(32, 16);
    gl.pixel_store(false, PixelStoreParam::Alignment, 1)
        .unwrap();
    gl.color4f(0.0, 1.0, 0.0, 1.0);
    gl.window_pos(3.7, 2.2, 0.0).unwrap();
    gl.bitmap(8, 8, 1.0, 0.0, 9.0, 1.0, Some(&F)).unwrap();
    let mut want = Vec::new();
    for (j, &row) in F.iter().enumerate() {
        for i in 0..8 {
            if row >> (7 - i) & 1 == 1 {
                want.push((2 + i as u32, 2 + j as u32));
            }
        }
    }
    want.sort_by_key(|&(x, y)| (y, x));
    assert_eq!(lit(&gl), want);
    assert_eq!(gl.framebuffer().pixel(3, 3), [0, 255, 0, 255]);
    let p = *gl.raster_pos_state();
    assert_eq!(p.window[0], 12.7);
    assert_eq!(p.window[1], 3.2);
    // A NULL bitmap of size zero only moves.
    gl.bitmap(0, 0, 0.0, 0.0, -2.0, 0.5, None).unwrap();
    assert_eq!(gl.raster_pos_state().window[..2], [10.7, 3.7]);
    assert_eq!(
        gl.bitmap(-1, 8, 0.0, 0.0, 1.0, 1.0, Some(&F)),
        Err(GlError::InvalidValue)
    );
    assert_eq!(gl.raster_pos_state().window[..2], [10.7, 3.7]);
}

/// GL 1.5 §3.6.1 and §3.7: GL_UNPACK_LSB_FIRST, skip pixels and rows,
/// row length and alignment pick the bitmap's bits.
#[test]
fn bitmap_unpack_modes_per_3_6_1() {
    // One row of 3 bits: LSB first picks bits 0..3 of the byte.
    let mut gl = gl(16, 4);
    gl.pixel_store(false, PixelStoreParam::LsbFirst, 1).unwrap();
    gl.window_pos(0.0, 0.0, 0.0).unwrap();
    gl.bitmap(3, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0b0000_0101]))
        .unwrap();
    assert_eq!(lit(&gl), vec![(0, 0), (2, 0)]);
    // MSB first, skip 6 pixels: bits 6, 7 of byte 0 then bit 0 of byte 1;
    // 2 rows with the default alignment 4 and a row length of 16.
    let mut gl = self::gl(16, 4);
    gl.pixel_store(false, PixelStoreParam::SkipPixels, 6)
        .unwrap();
    gl.pixel_store(false, PixelStoreParam::SkipRows, 1).unwrap();
    gl.pixel_store(false, PixelStoreParam::RowLength, 16)
        .unwrap();
    let data = [
        0xFF,
        0xFF,
        0xFF,
        0xFF, // skipped row
        0b0000_0010,
        0b1000_0000,
        0,
        0, // row 0: pixel 6 on, 7 off, 8 on
        0b0000_0001,
        0b0000_0000,
        0,
        0, // row 1: pixel 7 on
    ];
    gl.bitmap(3, 2, 0.0, 0.0, 0.0, 0.0, Some(&data)).unwrap();
    assert_eq!(lit(&gl), vec![(0, 0), (2, 0), (1, 1)]);
}

/// GL 1.5 §3.7: an invalid raster position draws nothing and does not
/// move; a bitmap's fragments take the raster depth through the depth
/// test and the raster alpha through the alpha test.
#[test]
fn bitmap_fragments_per_3_7_and_4_1() {
    let mut gl = gl(16, 16);
    gl.raster_pos(5.0, 0.0, 0.0, 1.0).unwrap();
    gl.bitmap(8, 8, 0.0, 0.0, 1.0, 1.0, Some(&[0xFF; 32]))
        .unwrap();
    assert!(lit(&gl).is_empty());
    assert!(!gl.raster_pos_state().valid);
    // Depth: the bitmap at z = 0.75 behind the cleared 0.5 on the left.
    gl.enable(Cap::DepthTest).unwrap();
    gl.clear_depth(0.5).unwrap();
    gl.clear(ClearMask::DEPTH).unwrap();
    gl.window_pos(0.0, 0.0, 0.75).unwrap();
    gl.bitmap(8, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0xFF, 0, 0, 0]))
        .unwrap();
    assert!(lit(&gl).is_empty());
    gl.window_pos(0.0, 0.0, 0.25).unwrap();
    gl.bitmap(8, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0xF0, 0, 0, 0]))
        .unwrap();
    assert_eq!(lit(&gl), vec![(0, 0), (1, 0), (2, 0), (3, 0)]);
    assert_eq!(gl.framebuffer().depth_at(0, 0), 0.25);
    // Alpha test against the raster colour's alpha.
    gl.disable(Cap::DepthTest).unwrap();
    gl.enable(Cap::AlphaTest).unwrap();
    gl.alpha_func(CompareFunc::Greater, 0.5).unwrap();
    gl.color4f(1.0, 1.0, 1.0, 0.25);
    gl.window_pos(0.0, 5.0, 0.0).unwrap();
    gl.bitmap(8, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0xFF, 0, 0, 0]))
        .unwrap();
    assert_eq!(lit(&gl).len(), 4);
}

fn rgba_bytes(w: usize, h: usize, f: impl Fn(usize, usize) -> [u8; 4]) -> Vec<u8> {
    let mut v = Vec::new();
    for j in 0..h {
        for i in 0..w {
            v.extend_from_slice(&f(i, j));
        }
    }
    v
}

/// GL 1.5 §3.6.4, §4.3.1: glDrawPixels puts pixel (i, j) at the raster
/// position plus (i, j), exactly.
#[test]
fn draw_pixels_exact_per_3_6_4() {
    let mut gl = gl(16, 16);
    let data = rgba_bytes(3, 2, |i, j| [10 * i as u8 + 1, 100 + j as u8, 7, 255]);
    gl.window_pos(4.0, 5.0, 0.0).unwrap();
    gl.draw_pixels(
        3,
        2,
        PixelFormat::Rgba,
        PixelDataType::UnsignedByte,
        Some(&data),
    )
    .unwrap();
    for j in 0..2u32 {
        for i in 0..3u32 {
            assert_eq!(
                gl.framebuffer().pixel(4 + i, 5 + j),
                [10 * i as u8 + 1, 100 + j as u8, 7, 255]
            );
        }
    }
    assert_eq!(lit(&gl).len(), 6);
    // The raster position does not move.
    assert_eq!(gl.raster_pos_state().window[..2], [4.0, 5.0]);
}

/// GL 1.5 §3.6.4's zoom rule: group (n, m) fills the fragments whose
/// centres lie in [xr + zx·n, xr + zx·(n+1)) x [yr + zy·m, …), negative
/// zooms mirror.
#[test]
fn draw_pixels_zoom_per_3_6_4() {
    let mut gl = gl(16, 16);
    let data = rgba_bytes(2, 1, |i, _| {
        [
            if i == 0 { 255 } else { 0 },
            0,
            if i == 1 { 255 } else { 0 },
            255,
        ]
    });
    gl.pixel_zoom(2.5, -2.0).unwrap();
    gl.window_pos(2.0, 8.0, 0.0).unwrap();
    gl.draw_pixels(
        2,
        1,
        PixelFormat::Rgba,
        PixelDataType::UnsignedByte,
        Some(&data),
    )
    .unwrap();
    // x: [2, 4.5) → columns 2..4 (centre 4.5 is the next one's left edge);
    // [4.5, 7) → 4..7; y: (6, 8] → rows 6, 7.
    let fb = gl.framebuffer();
    for y in 6..8 {
        for x in 2..4 {
            assert_eq!(fb.pixel(x, y), [255, 0, 0, 255], "{x},{y}");
        }
        for x in 4..7 {
            assert_eq!(fb.pixel(x, y), [0, 0, 255, 255], "{x},{y}");
        }
    }
    assert_eq!(lit(&gl).len(), 10);
}

/// GL 1.5 §3.6.4 and table 2.9: component types, formats and their
/// expansion to RGBA; §3.6.5: scale, bias and the colour maps.
#[test]
fn draw_pixels_formats_and_transfer_per_3_6_5() {
    let mut gl = gl(8, 8);
    gl.window_pos(0.0, 0.0, 0.0).unwrap();
    // LUMINANCE as GL_BYTE: (2c + 1)/255.
    gl.draw_pixels(
        1,
        1,
        PixelFormat::Luminance,
        PixelDataType::Byte,
        Some(&[63]),
    )
    .unwrap();
    assert_eq!(gl.framebuffer().pixel(0, 0), [127, 127, 127, 255]);
    // BGR as GL_UNSIGNED_SHORT.
    let d: Vec<u8> = [0u16, 32768, 65535]
        .iter()
        .flat_map(|v| v.to_ne_bytes())
        .collect();
    gl.draw_pixels(
        1,
        1,
        PixelFormat::Bgr,
        PixelDataType::UnsignedShort,
        Some(&d),
    )
    .unwrap();
    assert_eq!(gl.framebuffer().pixel(0, 0), [255, 128, 0, 255]);
    // Float, with scale and bias.
    gl.pixel_transfer(PixelTransferParam::Scale(0), 0.5)
        .unwrap();
    gl.pixel_transfer(PixelTransferParam::Bias(1), 0.25)
        .unwrap();
    let d: Vec<u8> = [1.0f32, 0.0, 2.0, 1.0]
        .iter()
        .flat_map(|v| v.to_ne_bytes())
        .collect();
    gl.draw_pixels(1, 1, PixelFormat::Rgba, PixelDataType::Float, Some(&d))
        .unwrap();
    assert_eq!(gl.framebuffer().pixel(0, 0), [128, 64, 255, 255]);
    // GL_MAP_COLOR: R → R inverted.
    gl.pixel_transfer(PixelTransferParam::Scale(0), 1.0)
        .unwrap();
    gl.pixel_transfer(PixelTransferParam::Bias(1), 0.0).unwrap();
    gl.pixel_map(PixelMap::RgbaToRgba(0), &[1.0, 0.0]).unwrap();
    gl.pixel_transfer(PixelTransferParam::MapColor, 1.0)
        .unwrap();
    gl.draw_pixels(
        1,
        1,
        PixelFormat::Red,
        PixelDataType::UnsignedByte,
        Some(&[255]),
    )
    .unwrap();
    assert_eq!(gl.framebuffer().pixel(0, 0), [0, 0, 0, 0]);
    assert_eq!(
        gl.get_pixel_map(PixelMap::RgbaToRgba(0)).unwrap(),
        vec![1.0, 0.0]
    );
    assert_eq!(gl.get_pixel_map(PixelMap::IToI).unwrap(), vec![0.0]);
    // The index maps need a power-of-two size.
    assert_eq!(
        gl.pixel_map(PixelMap::IToRgba(0), &[0.0; 3]),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        gl.pixel_map(PixelMap::RgbaToRgba(0), &[]),
        Err(GlError::InvalidValue)
    );
    // Errors and harmless input.
    assert_eq!(
        gl.draw_pixels(-1, 1, PixelFormat::Rgba, PixelDataType::UnsignedByte, None),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        gl.draw_pixels(
            2,
            2,
            PixelFormat::Rgba,
            PixelDataType::UnsignedByte,
            Some(&[0; 4])
        ),
        Err(GlError::InvalidOperation)
    );
    gl.draw_pixels(
        1 << 30,
        1 << 30,
        PixelFormat::Rgba,
        PixelDataType::UnsignedByte,
        None,
    )
    .unwrap();
}

/// GL 1.5 §4.3.1: GL_DEPTH_COMPONENT fragments take their depth from the
/// data (through the depth scale and bias) and the raster colour.
#[test]
fn draw_depth_pixels_per_4_3_1() {
    let mut gl = gl(8, 8);
    gl.enable(Cap::DepthTest).unwrap();
    gl.depth_func(CompareFunc::Always).unwrap();
    gl.color4f(1.0, 0.0, 1.0, 1.0);
    gl.window_pos(1.0, 1.0, 0.0).unwrap();
    let d: Vec<u8> = [0.25f32, 0.5]
        .iter()
        .flat_map(|v| v.to_ne_bytes())
        .collect();
    gl.draw_pixels(
        2,
        1,
        PixelFormat::DepthComponent,
        PixelDataType::Float,
        Some(&d),
    )
    .unwrap();
    assert_eq!(gl.framebuffer().depth_at(1, 1), 0.25);
    assert_eq!(gl.framebuffer().depth_at(2, 1), 0.5);
    assert_eq!(gl.framebuffer().pixel(2, 1), [255, 0, 255, 255]);
    gl.pixel_transfer(PixelTransferParam::DepthScale, 2.0)
        .unwrap();
    gl.pixel_transfer(PixelTransferParam::DepthBias, -0.25)
        .unwrap();
    gl.draw_pixels(
        2,
        1,
        PixelFormat::DepthComponent,
        PixelDataType::Float,
        Some(&d),
    )
    .unwrap();
    assert_eq!(gl.framebuffer().depth_at(1, 1), 0.25);
    assert_eq!(gl.framebuffer().depth_at(2, 1), 0.75);
}

/// GL 1.5 §4.3.3: glCopyPixels draws the rectangle read at (x, y) from
/// the raster position, zoomed; overlapping copies read before writing.
#[test]
fn copy_pixels_per_4_3_3() {
    let mut gl = gl(16, 16);
    let data = rgba_bytes(2, 2, |i, j| {
        [50 + 100 * i as u8, 50 + 100 * j as u8, 9, 255]
    });
    gl.window_pos(0.0, 0.0, 0.0).unwrap();
    gl.draw_pixels(
        2,
        2,
        PixelFormat::Rgba,
        PixelDataType::UnsignedByte,
        Some(&data),
    )
    .unwrap();
    gl.window_pos(1.0, 0.0, 0.0).unwrap();
    gl.copy_pixels(0, 0, 2, 2, CopyPixelsType::Color).unwrap();
    let fb = gl.framebuffer();
    assert_eq!(fb.pixel(0, 0), [50, 50, 9, 255]);
    assert_eq!(fb.pixel(1, 0), [50, 50, 9, 255]);
    assert_eq!(fb.pixel(2, 0), [150, 50, 9, 255]);
    assert_eq!(fb.pixel(2, 1), [150, 150, 9, 255]);
    gl.pixel_zoom(2.0, 2.0).unwrap();
    gl.window_pos(8.0, 8.0, 0.0).unwrap();
    gl.copy_pixels(1, 0, 2, 1, CopyPixelsType::Color).unwrap();
    let fb = gl.framebuffer();
    for (x, y) in [(8, 8), (9, 8), (8, 9), (9, 9)] {
        assert_eq!(fb.pixel(x, y), [50, 50, 9, 255]);
    }
    for (x, y) in [(10, 8), (11, 9)] {
        assert_eq!(fb.pixel(x, y), [150, 50, 9, 255]);
    }
    assert_eq!(fb.pixel(12, 8), [0, 0, 0, 0]);
    // Depth.
    gl.pixel_zoom(1.0, 1.0).unwrap();
    gl.clear_depth(0.5).unwrap();
    gl.clear(ClearMask::DEPTH).unwrap();
    gl.enable(Cap::DepthTest).unwrap();
    gl.depth_func(CompareFunc::Always).unwrap();
    gl.window_pos(4.0, 4.0, 0.0).unwrap();
    gl.pixel_transfer(PixelTransferParam::DepthBias, 0.25)
        .unwrap();
    gl.copy_pixels(0, 0, 1, 1, CopyPixelsType::Depth).unwrap();
    assert_eq!(gl.framebuffer().depth_at(4, 4), 0.75);
    assert_eq!(
        gl.copy_pixels(0, 0, -1, 1, CopyPixelsType::Color),
        Err(GlError::InvalidValue)
    );
    // A source reaching past the framebuffer: only its inside is copied,
    // in place; an absurd size costs nothing.
    let mut gl = self::gl(16, 16);
    gl.window_pos(0.0, 0.0, 0.0).unwrap();
    gl.draw_pixels(
        2,
        2,
        PixelFormat::Rgba,
        PixelDataType::UnsignedByte,
        Some(&data),
    )
    .unwrap();
    gl.window_pos(10.0, 10.0, 0.0).unwrap();
    gl.copy_pixels(-3, -2, i32::MAX, i32::MAX, CopyPixelsType::Color)
        .unwrap();
    assert_eq!(gl.framebuffer().pixel(13, 12), [50, 50, 9, 255]);
    assert_eq!(gl.framebuffer().pixel(14, 13), [150, 150, 9, 255]);
    assert_eq!(gl.framebuffer().pixel(12, 12), [0, 0, 0, 0]);
}

/// GL 1.5 §3.6.4: GL_UNPACK_LSB_FIRST also orders glPolygonStipple's bits.
#[test]
fn polygon_stipple_lsb_first_per_3_6_4() {
    let mut gl = gl(4, 4);
    gl.pixel_store(false, PixelStoreParam::LsbFirst, 1).unwrap();
    gl.polygon_stipple(&[0b0000_0001; 128]).unwrap();
    assert_eq!(gl.state().raster.stipple_rows[0] & 0xFF, 0b0000_0001);
    gl.pixel_store(false, PixelStoreParam::LsbFirst, 0).unwrap();
    gl.polygon_stipple(&[0b0000_0001; 128]).unwrap();
    assert_eq!(gl.state().raster.stipple_rows[0] & 0xFF, 0b1000_0000);
}
