//! The colour sum without lighting through `pipeline::draw` (GL 1.5 §2.7,
//! §3.9): GL_COLOR_SUM adds the vertices' secondary colour after
//! texturing, clamped, alpha untouched; off, it is ignored; flat shading
//! takes the provoking vertex's; the same image on every instruction set.

use parvo::cpu::Isa;
use parvo::framebuffer::Clear;
use parvo::pipeline::{self, DrawState, Primitive, ShadeModel, VertexInput};
use parvo::Framebuffer;

fn quad(color: [f32; 4], secondary: [[f32; 3]; 4]) -> Vec<VertexInput> {
    [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
        .iter()
        .zip(secondary)
        .map(|(&(x, y), s)| VertexInput {
            position: [x, y, 0.0, 1.0],
            color,
            secondary_color: s,
            ..Default::default()
        })
        .collect()
}

fn render(state: &DrawState, v: &[VertexInput], size: u32) -> Framebuffer {
    let mut fb = Framebuffer::new(size, size).unwrap();
    fb.clear(&Clear {
        color: Some([0.0; 4]),
        color_mask: [true; 4],
        depth: Some(1.0),
        scissor: None,
    });
    pipeline::draw(&mut fb, state, Primitive::Quads, v);
    fb
}

/// GL 1.5 §3.9: C = C_pri + C_sec, clamped; A = A_pri.
#[test]
fn secondary_colour_added_per_3_9() {
    let mut state = DrawState::new(8, 8);
    let v = quad([0.5, 0.25, 0.75, 0.5], [[0.25, 1.0, 0.0]; 4]);
    assert_eq!(
        render(&state, &v, 8).pixel(3, 3),
        [128, 64, 191, 128],
        "off"
    );
    state.color_sum = true;
    assert_eq!(render(&state, &v, 8).pixel(3, 3), [191, 255, 191, 128]);
}

/// Flat shading takes the provoking (last) vertex's secondary colour.
#[test]
fn flat_shading_takes_the_provoking_secondary() {
    let mut state = DrawState::new(8, 8);
    state.color_sum = true;
    state.shade_model = ShadeModel::Flat;
    let s = [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.0, 0.0, 0.5],
    ];
    let fb = render(&state, &quad([0.0, 0.0, 0.0, 1.0], s), 8);
    // GL_QUADS: the provoking vertex of each quad is its last (index 3).
    assert_eq!(fb.pixel(1, 1), [0, 0, 128, 255]);
    assert_eq!(fb.pixel(6, 6), [0, 0, 128, 255]);
}

#[test]
fn same_image_on_every_instruction_set() {
    let image = |isa: Isa| {
        let mut state = DrawState::new(64, 64);
        state.isa = isa;
        state.color_sum = true;
        let s = [
            [0.9, 0.0, 0.3],
            [0.1, 0.7, 0.0],
            [0.0, 0.2, 0.9],
            [0.5, 0.5, 0.5],
        ];
        render(&state, &quad([0.3, 0.4, 0.2, 0.6], s), 64).read_rgba8(0, 0, 64, 64)
    };
    let base = image(Isa::Baseline);
    for isa in [Isa::Avx2, Isa::Avx512] {
        if isa.is_supported() {
            assert!(image(isa) == base, "{isa:?}");
        }
    }
}
