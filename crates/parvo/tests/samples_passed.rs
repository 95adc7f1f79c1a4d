//! The samples-passed count behind occlusion queries (GL 1.5 §4.1.6): with
//! one sample per pixel, the fragments that pass every per-fragment test
//! up to and including the depth test, counted only by draws that ask
//! (`DrawState::count_samples`), the same for any thread count.

use parvo::framebuffer::Clear;
use parvo::pipeline::{self, CompareFunc, DrawState, Primitive, VertexInput};
use parvo::Framebuffer;

const N: u32 = 64;

/// The window rectangle [x0, x1) x [y0, y1) as a quad at NDC depth `z`
/// with alpha `a` (identity matrices).
fn rect(x0: u32, y0: u32, x1: u32, y1: u32, z: f32, a: f32) -> [VertexInput; 4] {
    let ndc = |v: u32| 2.0 * v as f32 / N as f32 - 1.0;
    [(x0, y0), (x1, y0), (x1, y1), (x0, y1)].map(|(x, y)| VertexInput {
        position: [ndc(x), ndc(y), z, 1.0],
        color: [1.0, 1.0, 1.0, a],
        ..Default::default()
    })
}

fn fresh() -> Framebuffer {
    let mut fb = Framebuffer::new(N, N).unwrap();
    fb.clear(&Clear {
        color: Some([0.0; 4]),
        color_mask: [true; 4],
        depth: Some(1.0),
        scissor: None,
    });
    fb
}

fn counting() -> DrawState {
    let mut s = DrawState::new(N as i32, N as i32);
    s.count_samples = true;
    s
}

#[test]
fn a_rectangle_counts_its_pixels_and_only_when_asked() {
    let mut fb = fresh();
    let mut quiet = counting();
    quiet.count_samples = false;
    pipeline::draw(
        &mut fb,
        &quiet,
        Primitive::Quads,
        &rect(0, 0, 64, 64, 0.0, 1.0),
    );
    assert_eq!(fb.samples_passed(), 0);
    // 40 x 24 pixels, across tile and block edges.
    pipeline::draw(
        &mut fb,
        &counting(),
        Primitive::Quads,
        &rect(5, 7, 45, 31, 0.0, 1.0),
    );
    assert_eq!(fb.samples_passed(), 40 * 24);
}

// §4.1.6: the count is of fragments passing the depth test; the early
// test (in the rasterizer) and the late one (after the alpha test) agree.
#[test]
fn depth_and_alpha_tests_decide_what_counts() {
    for alpha_test in [false, true] {
        let mut fb = fresh();
        let mut s = counting();
        s.depth_test = Some(CompareFunc::Less);
        if alpha_test {
            s.alpha_test = Some((CompareFunc::Greater, 0.5));
        }
        // The near left half, then a far full square: only the right half
        // of the second passes.
        pipeline::draw(
            &mut fb,
            &s,
            Primitive::Quads,
            &rect(0, 0, 32, 64, -0.5, 1.0),
        );
        let first = fb.samples_passed();
        assert_eq!(first, 32 * 64);
        pipeline::draw(&mut fb, &s, Primitive::Quads, &rect(0, 0, 64, 64, 0.5, 1.0));
        assert_eq!(
            fb.samples_passed() - first,
            32 * 64,
            "alpha test {alpha_test}"
        );
        // A draw the alpha test rejects entirely counts nothing (with the
        // test on); without it, the nearer square passes the depth test.
        let before = fb.samples_passed();
        pipeline::draw(&mut fb, &s, Primitive::Quads, &rect(0, 0, 8, 8, -0.9, 0.25));
        let want = if alpha_test { 0 } else { 64 };
        assert_eq!(fb.samples_passed() - before, want);
    }
}

// Points and lines count as triangles do (the same fragment stage).
#[test]
fn points_count() {
    let mut fb = fresh();
    let ndc = |v: f32| 2.0 * v / N as f32 - 1.0;
    let points: Vec<VertexInput> = (0..10)
        .map(|i| VertexInput {
            position: [ndc(3.5 + 6.0 * i as f32), ndc(9.5), 0.0, 1.0],
            color: [1.0; 4],
            ..Default::default()
        })
        .collect();
    pipeline::draw(&mut fb, &counting(), Primitive::Points, &points);
    assert_eq!(fb.samples_passed(), 10);
}

// The count is a sum of per-tile sums: the same for every thread count.
#[test]
fn the_count_is_the_same_for_every_thread_count() {
    let mut counts = Vec::new();
    for threads in [1, 2, 3, 8] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let n = pool.install(|| {
            let mut fb = fresh();
            let mut s = counting();
            s.depth_test = Some(CompareFunc::LessEqual);
            for k in 0..20u32 {
                let (x, y) = (k * 3 % 50, k * 7 % 40);
                let z = k as f32 / 20.0 - 0.5;
                pipeline::draw(
                    &mut fb,
                    &s,
                    Primitive::Quads,
                    &rect(x, y, x + 14, y + 22, z, 1.0),
                );
            }
            fb.samples_passed()
        });
        counts.push(n);
    }
    assert!(counts.windows(2).all(|w| w[0] == w[1]), "{counts:?}");
    assert!(counts[0] > 0);
}
