//! Points and lines through whole draws (GL 1.5 §3.3, §3.4).

use parvo::pipeline::{draw, DrawState, Primitive, VertexInput};
use parvo::Framebuffer;

fn window_state(w: u32, h: u32) -> DrawState {
    let mut s = DrawState::new(w as i32, h as i32);
    s.transforms.projection =
        glam::Mat4::orthographic_rh_gl(0.0, w as f32, 0.0, h as f32, -1.0, 1.0);
    s
}

fn v(x: f32, y: f32) -> VertexInput {
    VertexInput {
        position: [x, y, 0.0, 1.0],
        ..VertexInput::default()
    }
}

fn lit(fb: &Framebuffer) -> Vec<(u32, u32)> {
    let mut out = Vec::new();
    for y in 0..fb.height() {
        for x in 0..fb.width() {
            if fb.pixel(x, y)[0] != 0 {
                out.push((x, y));
            }
        }
    }
    out
}

#[test]
fn smoke() {
    let mut fb = Framebuffer::new(16, 16).unwrap();
    let s = window_state(16, 16);
    draw(&mut fb, &s, Primitive::Lines, &[v(0.5, 0.5), v(4.5, 0.5)]);
    assert_eq!(lit(&fb), vec![(0, 0), (1, 0), (2, 0), (3, 0)]);
}
