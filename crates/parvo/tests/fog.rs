//! Fog through `pipeline::draw` (GL 1.5 §3.10): the three modes at chosen
//! eye depths (GL_FRAGMENT_DEPTH, c = |z_e|) and fog coordinates
//! (GL_FOG_COORDINATE), after the colour sum and before blending, alpha
//! untouched, points and lines fogged too, and the same image on every
//! instruction set.

use parvo::color::unorm8;
use parvo::cpu::Isa;
use parvo::framebuffer::Clear;
use parvo::pipeline::{self, DrawState, Fog, FogMode, FogSource, Primitive, VertexInput};
use parvo::Framebuffer;

const N: u32 = 16;

fn quad(z: f32, fog: [f32; 4], color: [f32; 4]) -> Vec<VertexInput> {
    [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
        .iter()
        .zip(fog)
        .map(|(&(x, y), f)| VertexInput {
            position: [x, y, z, 1.0],
            color,
            fog_coord: f,
            ..Default::default()
        })
        .collect()
}

fn render(state: &DrawState, prim: Primitive, v: &[VertexInput], size: u32) -> Framebuffer {
    let mut fb = Framebuffer::new(size, size).unwrap();
    fb.clear(&Clear {
        color: Some([0.0; 4]),
        color_mask: [true; 4],
        depth: Some(1.0),
        scissor: None,
    });
    pipeline::draw(&mut fb, state, prim, v);
    fb
}

fn fogged(fog: Fog, z: f32, coord: f32) -> [u8; 4] {
    let mut state = DrawState::new(N as i32, N as i32);
    state.fog = Some(fog);
    let fb = render(
        &state,
        Primitive::Quads,
        &quad(z, [coord; 4], [1.0, 0.0, 0.0, 0.5]),
        N,
    );
    fb.pixel(5, 5)
}

/// The expected bytes for fog factor `f` over red, fog colour blue.
fn want(f: f32) -> [u8; 4] {
    [unorm8(f), 0, unorm8(1.0 - f), unorm8(0.5)]
}

/// GL 1.5 §3.10, equations 3.24–3.26, with c = |z_e| (identity matrices:
/// z_e is the vertex's z).
#[test]
fn modes_at_chosen_depths_per_3_10() {
    let base = Fog {
        color: [0.0, 0.0, 1.0, 1.0],
        ..Fog::default()
    };
    let linear = Fog {
        mode: FogMode::Linear,
        start: 0.25,
        end: 0.75,
        ..base
    };
    assert_eq!(fogged(linear, -0.5, 0.0), want(0.5));
    assert_eq!(fogged(linear, 0.5, 0.0), want(0.5), "|z_e|");
    assert_eq!(fogged(linear, -0.125, 0.0), want(1.0));
    assert_eq!(fogged(linear, -0.875, 0.0), want(0.0));
    let exp = Fog {
        mode: FogMode::Exp,
        density: 2.0,
        ..base
    };
    assert_eq!(fogged(exp, -0.5, 0.0), want((-1.0f32).exp()));
    let exp2 = Fog {
        mode: FogMode::Exp2,
        density: 2.0,
        ..base
    };
    assert_eq!(fogged(exp2, -0.25, 0.0), want((-0.25f32).exp()));
}

/// GL_FOG_COORDINATE: c is the vertex's fog coordinate, not the depth.
#[test]
fn fog_coordinate_source() {
    let fog = Fog {
        mode: FogMode::Linear,
        start: 0.0,
        end: 10.0,
        color: [0.0, 0.0, 1.0, 0.0],
        source: FogSource::FogCoordinate,
        ..Fog::default()
    };
    assert_eq!(fogged(fog, -0.9, 2.5), want(0.75));
    assert_eq!(fogged(fog, 0.0, 10.0), want(0.0));
    assert_eq!(fogged(fog, 0.0, -5.0), want(1.0), "clamped");
}

/// Points and lines take the fog too (the same varying).
#[test]
fn points_and_lines_are_fogged() {
    let mut state = DrawState::new(N as i32, N as i32);
    state.fog = Some(Fog {
        mode: FogMode::Linear,
        start: 0.0,
        end: 1.0,
        color: [0.0, 0.0, 1.0, 1.0],
        ..Fog::default()
    });
    let v: Vec<VertexInput> = [[-0.5, 0.0625], [0.5, 0.0625]]
        .iter()
        .map(|&[x, y]| VertexInput {
            position: [x, y, -0.5, 1.0],
            color: [1.0, 0.0, 0.0, 0.5],
            ..Default::default()
        })
        .collect();
    let fb = render(&state, Primitive::Lines, &v, N);
    assert_eq!(fb.pixel(8, 8), want(0.5));
    let fb = render(&state, Primitive::Points, &v[..1], N);
    assert_eq!(fb.pixel(4, 8), want(0.5));
}

/// Smoothly varying fog coordinates under each mode: the same bytes on
/// every instruction set.
#[test]
fn same_image_on_every_instruction_set() {
    for mode in [FogMode::Linear, FogMode::Exp, FogMode::Exp2] {
        for source in [FogSource::FragmentDepth, FogSource::FogCoordinate] {
            let image = |isa: Isa| {
                let mut state = DrawState::new(64, 64);
                state.isa = isa;
                state.fog = Some(Fog {
                    mode,
                    density: 1.7,
                    start: -0.3,
                    end: 2.9,
                    color: [0.2, 0.7, 0.4, 1.0],
                    source,
                });
                let mut v = quad(0.0, [0.0, 3.0, -1.0, 1e30], [0.9, 0.3, 0.6, 1.0]);
                for (k, p) in v.iter_mut().enumerate() {
                    p.position[2] = [-0.9, 0.4, 0.95, -0.1][k];
                    p.position[3] = [1.0, 2.0, 0.5, 1.5][k];
                }
                render(&state, Primitive::Quads, &v, 64).read_rgba8(0, 0, 64, 64)
            };
            let base = image(Isa::Baseline);
            for isa in [Isa::Avx2, Isa::Avx512] {
                if isa.is_supported() {
                    assert!(image(isa) == base, "{mode:?} {source:?} {isa:?}");
                }
            }
        }
    }
}
