//! Selection and feedback through the Rust API (GL 1.5 §5.2, §5.3): the
//! feedback buffer's exact contents for points, lines and polygons (clipped
//! ones included), GL_LINE_RESET_TOKEN on strips, every feedback type,
//! glPassThrough and the pixel tokens, hit records with exact depths for a
//! clipped triangle, overflow returning −1, the name stack's errors, and
//! that nothing reaches the framebuffer. With identity transforms and a
//! 100 x 100 viewport, window x = 50 (x + 1), y = 50 (y + 1), z = (z + 1) / 2.

use parvo::pipeline::{CullFace, Face, Primitive};
use parvo_gl::{
    Cap, ClearMask, Context, FeedbackType, GlError, LightModelParam, RenderMode,
    MAX_NAME_STACK_DEPTH,
};

const POINT: f32 = 0x0701 as f32;
const LINE: f32 = 0x0702 as f32;
const POLYGON: f32 = 0x0703 as f32;
const BITMAP: f32 = 0x0704 as f32;
const DRAW_PIXEL: f32 = 0x0705 as f32;
const COPY_PIXEL: f32 = 0x0706 as f32;
const LINE_RESET: f32 = 0x0707 as f32;
const PASS_THROUGH: f32 = 0x0700 as f32;

fn context() -> Context {
    Context::new(100, 100).unwrap()
}

fn draw(gl: &mut Context, mode: Primitive, vertices: &[[f32; 3]]) {
    gl.begin(mode).unwrap();
    for v in vertices {
        gl.vertex3f(v[0], v[1], v[2]);
    }
    gl.end().unwrap();
}

/// GL 1.5 §5.3: points (one outside the view volume: none), a strip's
/// reset then line tokens, a GL_LINES segment clipped at x = 1, and a
/// triangle clipped at x = 1 into a quadrilateral, with GL_3D_COLOR.
#[test]
fn feedback_of_points_lines_and_clipped_polygons() {
    let mut gl = context();
    gl.feedback_buffer(1000, FeedbackType::D3Color).unwrap();
    assert_eq!(gl.render_mode(RenderMode::Feedback), Ok(0));
    gl.color4f(1.0, 0.0, 0.0, 1.0);
    draw(
        &mut gl,
        Primitive::Points,
        &[[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]],
    );
    gl.color4f(0.0, 1.0, 0.0, 0.5);
    draw(
        &mut gl,
        Primitive::LineStrip,
        &[[-0.5, -0.5, 0.0], [0.5, -0.5, 0.5], [0.5, 0.5, -0.5]],
    );
    draw(
        &mut gl,
        Primitive::Lines,
        &[[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]],
    );
    gl.color4f(0.0, 0.0, 1.0, 1.0);
    draw(
        &mut gl,
        Primitive::Triangles,
        &[[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 0.5, 0.0]],
    );
    let n = gl.render_mode(RenderMode::Render).unwrap();
    let red = [1.0, 0.0, 0.0, 1.0];
    let green = [0.0, 1.0, 0.0, 0.5];
    let blue = [0.0, 0.0, 1.0, 1.0];
    let mut want = vec![POINT, 50.0, 50.0, 0.5];
    want.extend(red);
    for (tok, a, b) in [
        (LINE_RESET, [25.0, 25.0, 0.5], [75.0, 25.0, 0.75]),
        (LINE, [75.0, 25.0, 0.75], [75.0, 75.0, 0.25]),
        (LINE_RESET, [50.0, 50.0, 0.5], [100.0, 50.0, 0.5]),
    ] {
        want.push(tok);
        want.extend(a);
        want.extend(green);
        want.extend(b);
        want.extend(green);
    }
    want.extend([POLYGON, 4.0]);
    for p in [[50.0, 50.0], [100.0, 50.0], [100.0, 62.5], [50.0, 75.0]] {
        want.extend([p[0], p[1], 0.5]);
        want.extend(blue);
    }
    assert_eq!(gl.feedback_data(), &want[..]);
    assert_eq!(n, want.len() as i32);
}

/// GL 1.5 table 5.2: each type's vertex layout; GL_4D_COLOR_TEXTURE's w is
/// the clip w; texture coordinates come through the texture matrix whether
/// or not texturing is on.
#[test]
fn every_feedback_type() {
    let cases: [(FeedbackType, Vec<f32>); 5] = [
        (FeedbackType::D2, vec![50.0, 75.0]),
        (FeedbackType::D3, vec![50.0, 75.0, 0.5]),
        (
            FeedbackType::D3Color,
            vec![50.0, 75.0, 0.5, 0.25, 0.5, 0.75, 1.0],
        ),
        (
            FeedbackType::D3ColorTexture,
            vec![50.0, 75.0, 0.5, 0.25, 0.5, 0.75, 1.0, 0.5, 0.25, 0.0, 1.0],
        ),
        (
            FeedbackType::D4ColorTexture,
            vec![
                50.0, 75.0, 0.5, 2.0, 0.25, 0.5, 0.75, 1.0, 0.5, 0.25, 0.0, 1.0,
            ],
        ),
    ];
    for (ty, vertex) in cases {
        let mut gl = context();
        gl.feedback_buffer(64, ty).unwrap();
        gl.render_mode(RenderMode::Feedback).unwrap();
        gl.color4f(0.25, 0.5, 0.75, 1.0);
        gl.tex_coord2f(0.5, 0.25);
        gl.begin(Primitive::Points).unwrap();
        gl.vertex4f(0.0, 1.0, 0.0, 2.0);
        gl.end().unwrap();
        let n = gl.render_mode(RenderMode::Render).unwrap();
        let mut want = vec![POINT];
        want.extend(&vertex);
        assert_eq!(gl.feedback_data(), &want[..], "{ty:?}");
        assert_eq!(n as usize, want.len());
    }
}

/// GL 1.5 §5.3: a buffer too small keeps what fits and glRenderMode
/// returns −1; glPassThrough writes its token only in feedback mode.
#[test]
fn feedback_overflow_and_pass_through() {
    let mut gl = context();
    gl.pass_through(3.0).unwrap();
    gl.feedback_buffer(5, FeedbackType::D3Color).unwrap();
    gl.render_mode(RenderMode::Feedback).unwrap();
    gl.pass_through(7.5).unwrap();
    draw(&mut gl, Primitive::Points, &[[0.0, 0.0, 0.0]]);
    assert_eq!(gl.render_mode(RenderMode::Render), Ok(-1));
    assert_eq!(gl.feedback_data(), &[PASS_THROUGH, 7.5, POINT, 50.0, 50.0]);
    // Exactly full is not an overflow.
    gl.feedback_buffer(2, FeedbackType::D2).unwrap();
    gl.render_mode(RenderMode::Feedback).unwrap();
    gl.pass_through(1.0).unwrap();
    assert_eq!(gl.render_mode(RenderMode::Render), Ok(2));
    // A zero-sized buffer overflows on the first value.
    gl.feedback_buffer(0, FeedbackType::D2).unwrap();
    gl.render_mode(RenderMode::Feedback).unwrap();
    assert_eq!(gl.render_mode(RenderMode::Render), Ok(0));
    gl.render_mode(RenderMode::Feedback).unwrap();
    gl.pass_through(1.0).unwrap();
    assert_eq!(gl.render_mode(RenderMode::Render), Ok(-1));
    assert!(gl.feedback_data().is_empty());
}

/// GL 1.5 §5.3: glBitmap, glDrawPixels and glCopyPixels give their token
/// and the raster position's vertex, and glBitmap still moves the raster
/// position; an invalid raster position gives nothing.
#[test]
fn pixel_tokens() {
    let mut gl = context();
    gl.feedback_buffer(100, FeedbackType::D3).unwrap();
    gl.render_mode(RenderMode::Feedback).unwrap();
    gl.raster_pos(0.0, 0.0, 0.0, 1.0).unwrap();
    gl.bitmap(0, 0, 0.0, 0.0, 10.0, 5.0, None).unwrap();
    gl.draw_pixels(
        1,
        1,
        parvo::texture::PixelFormat::Rgba,
        parvo_gl::PixelDataType::UnsignedByte,
        Some(&[255; 4]),
    )
    .unwrap();
    gl.copy_pixels(0, 0, 2, 2, parvo_gl::CopyPixelsType::Color)
        .unwrap();
    gl.raster_pos(3.0, 0.0, 0.0, 1.0).unwrap();
    gl.bitmap(0, 0, 0.0, 0.0, 10.0, 5.0, None).unwrap();
    gl.render_mode(RenderMode::Render).unwrap();
    assert_eq!(
        gl.feedback_data(),
        &[BITMAP, 50.0, 50.0, 0.5, DRAW_PIXEL, 60.0, 55.0, 0.5, COPY_PIXEL, 60.0, 55.0, 0.5]
    );
}

fn z32(z: f32) -> u32 {
    (z as f64 * u32::MAX as f64).round() as u32
}

/// GL 1.5 §5.2: a triangle through the near plane (z from −2 to 0.5) hits
/// with the depths of its clipped polygon, 0 and 0.75 scaled to
/// 2^32 − 1; a name change writes the record; a point outside the view
/// volume, a culled triangle and an empty name change write none.
#[test]
fn hit_records_with_exact_depths() {
    let mut gl = context();
    gl.select_buffer(64).unwrap();
    assert_eq!(gl.render_mode(RenderMode::Select), Ok(0));
    gl.init_names().unwrap();
    gl.push_name(1).unwrap();
    draw(
        &mut gl,
        Primitive::Triangles,
        &[[-0.5, -0.5, -2.0], [0.5, -0.5, 0.5], [0.0, 0.5, 0.5]],
    );
    gl.load_name(2).unwrap();
    draw(
        &mut gl,
        Primitive::Points,
        &[[0.0, 0.0, 0.2], [0.0, 3.0, 0.0]],
    );
    gl.load_name(3).unwrap();
    gl.enable(Cap::CullFace).unwrap();
    gl.cull_face(CullFace::Back).unwrap();
    draw(
        &mut gl,
        Primitive::Triangles,
        &[[0.0, 0.0, 0.0], [0.0, 0.5, 0.0], [0.5, 0.0, 0.0]],
    );
    gl.push_name(4).unwrap();
    draw(
        &mut gl,
        Primitive::Lines,
        &[[0.0, 0.0, -0.5], [0.5, 0.0, 0.9]],
    );
    assert_eq!(gl.render_mode(RenderMode::Render), Ok(3));
    let zp = (0.2f32 + 1.0) * 0.5;
    assert_eq!(
        gl.selection_buffer(),
        &[
            1,
            0,
            z32(0.75),
            1,
            1,
            z32(zp),
            z32(zp),
            2,
            2,
            z32(0.25),
            z32((0.9f32 + 1.0) * 0.5),
            3,
            4
        ]
    );
    assert_eq!(z32(1.0), u32::MAX);
}

/// GL 1.5 §5.2: a record that does not fit is cut and glRenderMode
/// returns −1; a valid raster position is a hit.
#[test]
fn select_overflow_and_raster_position_hits() {
    let mut gl = context();
    gl.select_buffer(3).unwrap();
    gl.render_mode(RenderMode::Select).unwrap();
    gl.push_name(9).unwrap();
    gl.raster_pos(0.0, 0.0, 0.5, 1.0).unwrap();
    assert_eq!(gl.render_mode(RenderMode::Render), Ok(-1));
    assert_eq!(gl.selection_buffer(), &[1, z32(0.75), z32(0.75)]);
    // The name stack is empty again after leaving GL_SELECT.
    assert_eq!(gl.select_state().name_stack_depth(), 0);
}

/// GL 1.5 §5.2: the name stack's errors in GL_SELECT mode, its commands
/// ignored in GL_RENDER, and glRenderMode's own errors.
#[test]
fn name_stack_and_mode_errors() {
    let mut gl = context();
    assert_eq!(
        gl.render_mode(RenderMode::Select),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        gl.render_mode(RenderMode::Feedback),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(gl.select_buffer(-1), Err(GlError::InvalidValue));
    assert_eq!(
        gl.feedback_buffer(-1, FeedbackType::D2),
        Err(GlError::InvalidValue)
    );
    // Ignored outside GL_SELECT.
    assert_eq!(gl.pop_name(), Ok(()));
    assert_eq!(gl.load_name(1), Ok(()));
    gl.select_buffer(16).unwrap();
    gl.render_mode(RenderMode::Select).unwrap();
    assert_eq!(gl.select_buffer(16), Err(GlError::InvalidOperation));
    assert_eq!(gl.pop_name(), Err(GlError::StackUnderflow));
    assert_eq!(gl.load_name(1), Err(GlError::InvalidOperation));
    for k in 0..MAX_NAME_STACK_DEPTH {
        gl.push_name(k as u32).unwrap();
    }
    assert_eq!(gl.push_name(99), Err(GlError::StackOverflow));
    assert_eq!(gl.select_state().name_stack_depth(), MAX_NAME_STACK_DEPTH);
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(
        gl.render_mode(RenderMode::Render),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(gl.push_name(1), Err(GlError::InvalidOperation));
    assert_eq!(gl.pass_through(1.0), Err(GlError::InvalidOperation));
    gl.end().unwrap();
    assert_eq!(gl.select_state().mode, RenderMode::Select);
    assert_eq!(gl.render_mode(RenderMode::Render), Ok(0));
}

/// GL 1.5 §5.2–5.3: in GL_SELECT and GL_FEEDBACK modes nothing is drawn
/// and glClear clears nothing; back in GL_RENDER drawing resumes.
#[test]
fn nothing_reaches_the_framebuffer() {
    let mut gl = context();
    gl.select_buffer(16).unwrap();
    gl.feedback_buffer(256, FeedbackType::D2).unwrap();
    let quad = [
        [-1.0, -1.0, 0.0],
        [1.0, -1.0, 0.0],
        [1.0, 1.0, 0.0],
        [-1.0, 1.0, 0.0],
    ];
    for mode in [RenderMode::Select, RenderMode::Feedback] {
        gl.render_mode(mode).unwrap();
        gl.clear_color(1.0, 1.0, 1.0, 1.0).unwrap();
        gl.clear(ClearMask::COLOR).unwrap();
        draw(&mut gl, Primitive::Quads, &quad);
        draw(&mut gl, Primitive::LineLoop, &quad);
        gl.raster_pos(0.0, 0.0, 0.0, 1.0).unwrap();
        gl.bitmap(1, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0x80])).unwrap();
        gl.render_mode(RenderMode::Render).unwrap();
        let px = gl.framebuffer().read_rgba8(0, 0, 100, 100);
        assert!(px.iter().all(|p| *p == [0, 0, 0, 0]), "{mode:?}");
    }
    draw(&mut gl, Primitive::Quads, &quad);
    assert_eq!(gl.framebuffer().read_rgba8(50, 50, 1, 1)[0], [255; 4]);
}

/// GL 1.5 §5.3 with lighting and two-sided colours: the feedback colour
/// is the lit one, of the face shown.
#[test]
fn feedback_colours_are_lit() {
    let mut gl = context();
    gl.enable(Cap::Lighting).unwrap();
    gl.enable(Cap::Light(0)).unwrap();
    gl.light_model(LightModelParam::Ambient([0.0; 4])).unwrap();
    gl.material(
        Face::FrontAndBack,
        parvo_gl::MaterialParam::Diffuse([0.5, 0.5, 0.5, 1.0]),
    )
    .unwrap();
    gl.feedback_buffer(64, FeedbackType::D3Color).unwrap();
    gl.render_mode(RenderMode::Feedback).unwrap();
    gl.normal3f(0.0, 0.0, 1.0);
    draw(&mut gl, Primitive::Points, &[[0.0, 0.0, 0.0]]);
    gl.render_mode(RenderMode::Render).unwrap();
    let d = gl.feedback_data();
    assert_eq!(&d[4..], &[0.5, 0.5, 0.5, 1.0]);
}

/// GL 1.5 §2.14.7 (colour clamping before rasterization) and §5.3: the
/// feedback colour is clamped to [0, 1].
#[test]
fn feedback_colours_are_clamped() {
    let mut gl = context();
    gl.feedback_buffer(64, FeedbackType::D3Color).unwrap();
    gl.render_mode(RenderMode::Feedback).unwrap();
    gl.color4f(2.0, -1.0, 0.5, 1.5);
    draw(&mut gl, Primitive::Points, &[[0.0, 0.0, 0.0]]);
    gl.render_mode(RenderMode::Render).unwrap();
    assert_eq!(&gl.feedback_data()[4..], &[1.0, 0.0, 0.5, 1.0]);
}
