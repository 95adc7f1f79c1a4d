//! Fog on pixel rectangles (GL 1.5 §2.13, §3.6.4, §3.10): the fragments of
//! glDrawPixels and glBitmap take the current raster position's associated
//! data, whose raster distance is their fog coordinate — the eye distance
//! of the glRasterPos vertex, or the fog coordinate current at glRasterPos
//! under GL_FOG_COORDINATE; glWindowPos gives distance 0 (or the fog
//! coordinate). Checked on GL_LINEAR's exact factors. Not held against
//! Mesa: Mesa 22.3.6 (softpipe and llvmpipe) draws glDrawPixels and
//! glBitmap fragments unfogged (measured with a C program of raster
//! positions at eye depths 1..8 under the three modes: every rectangle in
//! the plain raster colour), which the spec does not allow.

use parvo::pipeline::{FogMode, FogSource};
use parvo::texture::PixelFormat;
use parvo_gl::{Cap, ClearMask, Context, FogParam, FragCap, PixelDataType};

/// A 4x4 context with GL_LINEAR fog from 0 to 10 in black, clear white.
fn fogged() -> Context {
    let mut gl = Context::new(4, 4).unwrap();
    gl.clear_color(1.0, 1.0, 1.0, 1.0).unwrap();
    gl.clear(ClearMask::COLOR).unwrap();
    gl.enable(Cap::FragOps(FragCap::Fog)).unwrap();
    gl.fog(FogParam::Mode(FogMode::Linear)).unwrap();
    gl.fog(FogParam::Start(0.0)).unwrap();
    gl.fog(FogParam::End(10.0)).unwrap();
    gl.fog(FogParam::Color([0.0, 0.0, 0.0, 1.0])).unwrap();
    gl
}

/// One white pixel drawn at the current raster position.
fn white_pixel(gl: &mut Context) -> [u8; 4] {
    let white = [255u8; 4];
    gl.draw_pixels(
        1,
        1,
        PixelFormat::Rgba,
        PixelDataType::UnsignedByte,
        Some(&white),
    )
    .unwrap();
    gl.framebuffer().pixel(0, 0)
}

/// Under an orthographic projection, raster positions at eye (−0.4,
/// −0.4, z) for z = −1 and −7.5 land on pixel (0, 0) at different depths;
/// the fog factor follows each one's eye distance √(0.32 + z²):
/// f = (10 − d) / 10 on white.
#[test]
fn draw_pixels_fog_uses_the_raster_distance() {
    let mut gl = fogged();
    gl.matrix_mode(parvo_gl::MatrixMode::Projection).unwrap();
    gl.ortho(-0.5, 4.0, -0.5, 4.0, 0.0, 10.0).unwrap();
    gl.matrix_mode(parvo_gl::MatrixMode::Modelview).unwrap();
    for z in [-1.0f32, -7.5] {
        gl.clear(ClearMask::COLOR).unwrap();
        gl.raster_pos(-0.4, -0.4, z, 1.0).unwrap();
        assert!(gl.raster_pos_state().valid);
        let d = gl.raster_pos_state().distance;
        assert!((d - (0.32 + z * z).sqrt()).abs() < 1e-5, "{d}");
        let f = (10.0 - d) / 10.0;
        let want = (f * 255.0 + 0.5) as u8;
        assert_eq!(white_pixel(&mut gl), [want, want, want, 255], "z = {z}");
    }
}

/// Under GL_FOG_COORDINATE the raster distance is the fog coordinate of
/// glRasterPos (and of glWindowPos); glWindowPos otherwise gives 0: no fog
/// at GL_LINEAR's start.
#[test]
fn fog_coordinate_source_and_window_pos() {
    let mut gl = fogged();
    gl.fog(FogParam::CoordSource(FogSource::FogCoordinate))
        .unwrap();
    gl.fog_coord(4.0);
    gl.raster_pos(-1.0 + 0.1, -1.0 + 0.1, 0.0, 1.0).unwrap();
    assert_eq!(gl.raster_pos_state().distance, 4.0);
    // f = 0.6: 153.
    assert_eq!(white_pixel(&mut gl), [153, 153, 153, 255]);
    gl.fog_coord(8.0);
    gl.window_pos(0.0, 0.0, 0.0).unwrap();
    assert_eq!(gl.raster_pos_state().distance, 8.0);
    // f = 0.2: 51.
    assert_eq!(white_pixel(&mut gl), [51, 51, 51, 255]);
    gl.fog(FogParam::CoordSource(FogSource::FragmentDepth))
        .unwrap();
    gl.window_pos(0.0, 0.0, 0.5).unwrap();
    assert_eq!(gl.raster_pos_state().distance, 0.0);
    assert_eq!(white_pixel(&mut gl), [255, 255, 255, 255]);
}
