//! The raster position and pixel rectangles through the C ABI:
//! glRasterPos*/glWindowPos* and their glGet values (GL 1.5 §2.13, table
//! 6.9), glBitmap (§3.7), glDrawPixels and glCopyPixels (§4.3.1, §4.3.3),
//! glPixelTransfer/glPixelMap and their queries (§3.6.3, table 6.17), the
//! pixel-store modes (table 6.16) and the errors of each.

mod ffi_common;
use ffi_common::*;
use parvo_gl::ffi::raster_pos::*;

const GL_CURRENT_RASTER_COLOR: GLenum = 0x0B04;
const GL_CURRENT_RASTER_TEXTURE_COORDS: GLenum = 0x0B06;
const GL_CURRENT_RASTER_POSITION: GLenum = 0x0B07;
const GL_CURRENT_RASTER_POSITION_VALID: GLenum = 0x0B08;
const GL_CURRENT_RASTER_DISTANCE: GLenum = 0x0B09;
const GL_ZOOM_X: GLenum = 0x0D16;
const GL_RED_SCALE: GLenum = 0x0D14;
const GL_MAP_COLOR: GLenum = 0x0D10;
const GL_PIXEL_MAP_R_TO_R: GLenum = 0x0C76;
const GL_PIXEL_MAP_I_TO_R: GLenum = 0x0C72;
const GL_PIXEL_MAP_R_TO_R_SIZE: GLenum = 0x0CB6;
const GL_COLOR: GLenum = 0x1800;
const GL_STENCIL: GLenum = 0x1802;
const GL_BITMAP: GLenum = 0x1A00;

fn get_f(pname: GLenum) -> Vec<f32> {
    let mut v = [f32::NAN; 16];
    // SAFETY: room for 16 values.
    unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
    v.into_iter().take_while(|x| !x.is_nan()).collect()
}

fn get_i(pname: GLenum) -> i32 {
    let mut v = -7;
    // SAFETY: one value.
    unsafe { glGetIntegerv(pname, &mut v) };
    v
}

// GL 1.5 §2.13 and table 6.9: the raster position's state through glGet.
#[test]
fn raster_position_queries_per_2_13() {
    let _s = Session::new(20, 10);
    assert_eq!(get_f(GL_CURRENT_RASTER_POSITION), [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(get_i(GL_CURRENT_RASTER_POSITION_VALID), 1);
    glColor4f(0.5, 0.25, 1.0, 1.0);
    glTexCoord2f(0.5, 0.75);
    glTranslatef(0.0, 0.0, -0.5);
    glRasterPos2i(0, 0);
    assert_eq!(get_f(GL_CURRENT_RASTER_POSITION), [10.0, 5.0, 0.25, 1.0]);
    assert_eq!(get_f(GL_CURRENT_RASTER_COLOR), [0.5, 0.25, 1.0, 1.0]);
    assert_eq!(
        get_f(GL_CURRENT_RASTER_TEXTURE_COORDS),
        [0.5, 0.75, 0.0, 1.0]
    );
    assert_eq!(get_f(GL_CURRENT_RASTER_DISTANCE), [0.5]);
    let v: [f64; 3] = [2.0, 0.0, 0.0];
    // SAFETY: three values.
    unsafe { glRasterPos3dv(v.as_ptr()) };
    assert_eq!(get_i(GL_CURRENT_RASTER_POSITION_VALID), 0);
    let w: [i16; 2] = [3, 4];
    // SAFETY: two values.
    unsafe { glWindowPos2sv(w.as_ptr()) };
    assert_eq!(get_i(GL_CURRENT_RASTER_POSITION_VALID), 1);
    assert_eq!(get_f(GL_CURRENT_RASTER_POSITION), [3.0, 4.0, 0.0, 1.0]);
    // NULL vectors are ignored.
    // SAFETY: NULL is allowed.
    unsafe { glRasterPos4fv(std::ptr::null()) };
    expect_error(GL_NO_ERROR);
    glBegin(GL_POINTS);
    glWindowPos2f(0.0, 0.0);
    glEnd();
    expect_error(GL_INVALID_OPERATION);
}

// GL 1.5 §3.7: glBitmap draws its set bits with the raster colour and
// moves; NULL with a size only moves.
#[test]
fn bitmap_per_3_7() {
    let s = Session::new(16, 8);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glColor3f(1.0, 0.0, 0.0);
    glWindowPos2i(2, 1);
    let bits: [u8; 2] = [0b1000_0001, 0b0100_0000];
    // SAFETY: two rows of one byte.
    unsafe { glBitmap(8, 2, 0.0, 0.0, 10.0, 0.0, bits.as_ptr()) };
    // SAFETY: NULL draws nothing.
    unsafe { glBitmap(8, 8, 0.0, 0.0, -1.0, 2.0, std::ptr::null()) };
    glFinish();
    expect_error(GL_NO_ERROR);
    assert_eq!(s.pixel(2, 1), [255, 0, 0, 255]);
    assert_eq!(s.pixel(9, 1), [255, 0, 0, 255]);
    assert_eq!(s.pixel(3, 2), [255, 0, 0, 255]);
    assert_eq!(s.pixel(3, 1), [0, 0, 0, 0]);
    assert_eq!(get_f(GL_CURRENT_RASTER_POSITION)[..2], [11.0, 3.0]);
    // SAFETY: the size is refused before the pointer is read.
    unsafe { glBitmap(-1, 2, 0.0, 0.0, 1.0, 0.0, bits.as_ptr()) };
    expect_error(GL_INVALID_VALUE);
}

// GL 1.5 §4.3.1, §4.3.3: glDrawPixels and glCopyPixels, their errors.
#[test]
fn draw_and_copy_pixels_per_4_3() {
    let s = Session::new(8, 8);
    let px: [u8; 8] = [10, 20, 30, 255, 40, 50, 60, 255];
    glWindowPos2i(1, 1);
    // SAFETY: two RGBA pixels.
    unsafe { glDrawPixels(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.as_ptr().cast()) };
    glWindowPos2i(4, 4);
    glPixelZoom(1.0, 2.0);
    glCopyPixels(1, 1, 2, 1, GL_COLOR);
    glFinish();
    expect_error(GL_NO_ERROR);
    assert_eq!(s.pixel(1, 1), [10, 20, 30, 255]);
    assert_eq!(s.pixel(2, 1), [40, 50, 60, 255]);
    assert_eq!(s.pixel(4, 4), [10, 20, 30, 255]);
    assert_eq!(s.pixel(5, 5), [40, 50, 60, 255]);
    assert_eq!(get_f(GL_ZOOM_X), [1.0]);
    // Errors.
    // SAFETY: refused before reading.
    unsafe { glDrawPixels(1, 1, GL_RGBA, GL_BITMAP, px.as_ptr().cast()) };
    expect_error(GL_INVALID_ENUM);
    // SAFETY: refused before reading.
    unsafe { glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, px.as_ptr().cast()) };
    expect_error(GL_INVALID_OPERATION);
    // SAFETY: refused before reading.
    unsafe { glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.as_ptr().cast()) };
    expect_error(GL_INVALID_VALUE);
    // SAFETY: NULL draws nothing (Mesa's behaviour).
    unsafe { glDrawPixels(1 << 20, 1 << 20, GL_RGBA, GL_FLOAT, std::ptr::null()) };
    expect_error(GL_NO_ERROR);
    glCopyPixels(0, 0, 1, 1, GL_STENCIL);
    expect_error(GL_INVALID_OPERATION);
    glCopyPixels(0, 0, 1, 1, GL_RGBA);
    expect_error(GL_INVALID_ENUM);
    glCopyPixels(0, 0, -1, 1, GL_COLOR);
    expect_error(GL_INVALID_VALUE);
}

// GL 1.5 §3.6.3 and table 6.17: transfer modes and maps, set and queried.
#[test]
fn pixel_transfer_and_maps_per_3_6_3() {
    let _s = Session::new(4, 4);
    glPixelTransferf(GL_RED_SCALE, 0.5);
    glPixelTransferi(GL_MAP_COLOR, 1);
    assert_eq!(get_f(GL_RED_SCALE), [0.5]);
    assert_eq!(get_i(GL_MAP_COLOR), 1);
    glPixelTransferf(0x1234, 1.0);
    expect_error(GL_INVALID_ENUM);
    let map: [u16; 3] = [0, 32768, 65535];
    // SAFETY: three values.
    unsafe { glPixelMapusv(GL_PIXEL_MAP_R_TO_R, 3, map.as_ptr()) };
    expect_error(GL_NO_ERROR);
    assert_eq!(get_i(GL_PIXEL_MAP_R_TO_R_SIZE), 3);
    let mut back = [0.0f32; 3];
    // SAFETY: room for the map's 3 entries.
    unsafe { glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, back.as_mut_ptr()) };
    assert_eq!(back, [0.0, 32768.0 / 65535.0, 1.0]);
    let mut us = [0u16; 3];
    // SAFETY: room for 3 entries.
    unsafe { glGetPixelMapusv(GL_PIXEL_MAP_R_TO_R, us.as_mut_ptr()) };
    assert_eq!(us, map);
    // SAFETY: refused before reading.
    unsafe { glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, back.as_ptr()) };
    expect_error(GL_INVALID_VALUE);
    // SAFETY: refused before reading.
    unsafe { glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, back.as_ptr()) };
    expect_error(GL_INVALID_VALUE);
}

// GL 1.5 table 6.16: every pixel-store mode is settable and queryable.
#[test]
fn every_pixel_store_mode_per_table_6_16() {
    let _s = Session::new(4, 4);
    for (pname, value) in [
        (GL_UNPACK_SWAP_BYTES, 1),
        (GL_UNPACK_LSB_FIRST, 1),
        (GL_UNPACK_IMAGE_HEIGHT, 7),
        (GL_UNPACK_SKIP_IMAGES, 3),
        (GL_PACK_SWAP_BYTES, 1),
        (GL_PACK_LSB_FIRST, 1),
        (GL_PACK_IMAGE_HEIGHT, 5),
        (GL_PACK_SKIP_IMAGES, 2),
        (GL_UNPACK_ROW_LENGTH, 9),
        (GL_PACK_SKIP_PIXELS, 4),
    ] {
        assert_eq!(get_i(pname), 0, "{pname:#x}");
        glPixelStorei(pname, value);
        expect_error(GL_NO_ERROR);
        assert_eq!(get_i(pname), value, "{pname:#x}");
    }
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, -1);
    expect_error(GL_INVALID_VALUE);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 0);
    assert_eq!(get_i(GL_UNPACK_SWAP_BYTES), 0);
}

// GL 1.5 §3.6.1: GL_UNPACK_SWAP_BYTES swaps each component's bytes.
#[test]
fn swap_bytes_per_3_6_1() {
    let s = Session::new(4, 4);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 1);
    // Each component stored byte-swapped.
    let px: Vec<u8> = [0xFF00u16, 0x00FF, 0x8000, 0xFFFF]
        .iter()
        .flat_map(|v| v.swap_bytes().to_ne_bytes())
        .collect();
    // SAFETY: one RGBA pixel of four shorts.
    unsafe { glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_SHORT, px.as_ptr().cast()) };
    glFinish();
    expect_error(GL_NO_ERROR);
    // 0xFF00 / 65535 = 0.9961 → 254, 0x00FF → 1, 0x8000 → 128.
    assert_eq!(s.pixel(0, 0), [254, 1, 128, 255]);
}

const GL_PROXY_TEXTURE_2D: GLenum = 0x8064;

fn level_i(target: GLenum, level: i32, pname: GLenum) -> i32 {
    let mut v = -7;
    // SAFETY: one value.
    unsafe { glGetTexLevelParameteriv(target, level, pname, &mut v) };
    v
}

// GL 1.5 §3.8.1 (proxy textures): glTexImage2D on GL_PROXY_TEXTURE_2D
// sets only the proxy's level state — to the image's when parvo could
// hold it, else to zero without an error; the usual errors still apply.
#[test]
fn proxy_texture_2d_per_3_8_1() {
    let _s = Session::new(4, 4);
    let p = GL_PROXY_TEXTURE_2D;
    // SAFETY: NULL data.
    unsafe {
        glTexImage2D(
            p,
            0,
            GL_RGBA as i32,
            64,
            32,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            std::ptr::null(),
        )
    };
    expect_error(GL_NO_ERROR);
    assert_eq!(level_i(p, 0, GL_TEXTURE_WIDTH), 64);
    assert_eq!(level_i(p, 0, GL_TEXTURE_HEIGHT), 32);
    assert_eq!(level_i(p, 0, GL_TEXTURE_INTERNAL_FORMAT), GL_RGBA as i32);
    assert_eq!(level_i(p, 0, GL_TEXTURE_RED_SIZE), 8);
    // The real texture is untouched.
    assert_eq!(level_i(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 0);
    // Too large: zeros, no error.
    // SAFETY: NULL data.
    unsafe {
        glTexImage2D(
            p,
            0,
            GL_RGB as i32,
            32768,
            1,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            std::ptr::null(),
        )
    };
    expect_error(GL_NO_ERROR);
    assert_eq!(level_i(p, 0, GL_TEXTURE_WIDTH), 0);
    assert_eq!(level_i(p, 0, GL_TEXTURE_INTERNAL_FORMAT), 0);
    assert_eq!(level_i(p, 0, GL_TEXTURE_RED_SIZE), 0);
    // SAFETY: NULL data.
    unsafe {
        glTexImage2D(
            p,
            1,
            GL_RGB as i32,
            16384,
            2,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            std::ptr::null(),
        )
    };
    assert_eq!(level_i(p, 1, GL_TEXTURE_WIDTH), 0);
    // SAFETY: NULL data.
    unsafe {
        glTexImage2D(
            p,
            1,
            GL_RGB as i32,
            8192,
            2,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            std::ptr::null(),
        )
    };
    assert_eq!(level_i(p, 1, GL_TEXTURE_WIDTH), 8192);
    // The usual errors.
    // SAFETY: NULL data.
    unsafe {
        glTexImage2D(
            p,
            0,
            GL_RGB as i32,
            -1,
            2,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            std::ptr::null(),
        )
    };
    expect_error(GL_INVALID_VALUE);
    // SAFETY: NULL data.
    unsafe {
        glTexImage2D(
            p,
            0,
            GL_RGB as i32,
            1,
            2,
            0,
            GL_RGB,
            0x1234,
            std::ptr::null(),
        )
    };
    expect_error(GL_INVALID_ENUM);
    assert_eq!(level_i(p, 99, GL_TEXTURE_WIDTH), -7);
    expect_error(GL_INVALID_VALUE);
}
