//! The fill rule: GL 1.5 §3.5.1 requires that where two polygons share an
//! edge, a fragment on it is produced exactly once ("no double hits, no
//! cracks"); parvo uses the top-left rule in fixed point. Meshes that tile
//! the screen must cover every pixel exactly once, and a triangle must
//! never touch a pixel whose centre is outside it.

mod common;

use common::*;
use parvo::pipeline::{self, Blend, BlendFactor, DrawState, Primitive, VertexInput};
use parvo::Framebuffer;

type Tri = [[f64; 2]; 3];

/// Hit counts of `tris` (window coordinates) rasterized into a
/// `width` x `height` target, each triangle in both windings.
fn hits_both_windings(width: u32, height: u32, tris: &[Tri]) -> [Vec<u32>; 2] {
    let ccw: Vec<_> = tris.iter().map(|t| window_tri(width, height, *t)).collect();
    let cw: Vec<_> = tris
        .iter()
        .map(|t| window_tri(width, height, [t[0], t[2], t[1]]))
        .collect();
    [
        raster(width, height, &ccw, 0, true).all_hits(),
        raster(width, height, &cw, 0, true).all_hits(),
    ]
}

/// Asserts every pixel was covered exactly once.
fn assert_exactly_once(what: &str, width: u32, hits: &[u32]) {
    for (i, &h) in hits.iter().enumerate() {
        let (x, y) = (i as u32 % width, i as u32 / width);
        assert_eq!(h, 1, "{what}: pixel ({x}, {y}) covered {h} times");
    }
}

/// Twice the signed area of a triangle (positive counter-clockwise).
fn area2(t: &Tri) -> f64 {
    (t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[2][0] - t[0][0]) * (t[1][1] - t[0][1])
}

/// The test's own sanity check: a mesh whose triangles all have the same
/// orientation (and whose outline is convex) tiles its outline with no
/// fold-over, so "exactly once" is the right expectation.
fn assert_no_fold_over(what: &str, tris: &[Tri]) {
    let pos = tris.iter().filter(|t| area2(t) > 0.0).count();
    assert!(
        pos == tris.len() || pos == 0,
        "{what}: the test mesh folds over"
    );
}

fn check_tiling(what: &str, width: u32, height: u32, tris: &[Tri]) {
    assert_no_fold_over(what, tris);
    let [a, b] = hits_both_windings(width, height, tris);
    assert_exactly_once(&format!("{what} (as given)"), width, &a);
    assert_exactly_once(&format!("{what} (reversed)"), width, &b);
}

/// A grid of quads over [x0, x1] x [y0, y1] with `nx` x `ny` cells whose
/// interior vertices are moved by `jitter(i, j)`; each cell is split along
/// one of its diagonals as `split(i, j)` says.
fn grid(
    [x0, y0, x1, y1]: [f64; 4],
    nx: usize,
    ny: usize,
    mut jitter: impl FnMut(usize, usize) -> [f64; 2],
    mut split: impl FnMut(usize, usize) -> bool,
) -> Vec<Tri> {
    let mut p = vec![[0.0; 2]; (nx + 1) * (ny + 1)];
    for j in 0..=ny {
        for i in 0..=nx {
            let mut q = [
                x0 + (x1 - x0) * i as f64 / nx as f64,
                y0 + (y1 - y0) * j as f64 / ny as f64,
            ];
            if i > 0 && i < nx && j > 0 && j < ny {
                let d = jitter(i, j);
                q = [q[0] + d[0], q[1] + d[1]];
            }
            p[j * (nx + 1) + i] = q;
        }
    }
    let at = |i: usize, j: usize| p[j * (nx + 1) + i];
    let mut tris = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            if split(i, j) {
                tris.push([a, b, c]);
                tris.push([a, c, d]);
            } else {
                tris.push([a, b, d]);
                tris.push([b, c, d]);
            }
        }
    }
    tris
}

/// A fan around `centre` out to a ring of `n` points at `radius`, starting
/// at angle `phase` (radians).
fn fan(centre: [f64; 2], radius: f64, n: usize, phase: f64) -> Vec<Tri> {
    let ring: Vec<[f64; 2]> = (0..n)
        .map(|k| {
            let a = phase + std::f64::consts::TAU * k as f64 / n as f64;
            [centre[0] + radius * a.cos(), centre[1] + radius * a.sin()]
        })
        .collect();
    (0..n)
        .map(|k| [centre, ring[k], ring[(k + 1) % n]])
        .collect()
}

/// A fixed pseudo-random choice per grid cell.
fn coin(i: usize, j: usize) -> bool {
    Rng((i * 100_003 + j) as u64).next_u64() & 1 == 1
}

/// Rounds to the 1/256-pixel grid.
fn q8(v: f64) -> f64 {
    (v * 256.0).round() / 256.0
}

// GL 1.5 §3.5.1: two triangles covering the whole window (exactly, and
// overhanging it so they are clipped) cover each pixel once, also on
// windows whose size is not a multiple of the tile.
#[test]
fn full_screen_pair_covers_each_pixel_once() {
    for (w, h) in [(256, 256), (203, 141), (64, 1), (1, 97)] {
        let (fw, fh) = (w as f64, h as f64);
        for m in [0.0, 7.25, 3000.0] {
            let (a, b, c, d) = ([-m, -m], [fw + m, -m], [fw + m, fh + m], [-m, fh + m]);
            check_tiling(
                &format!("pair {w}x{h} m={m}"),
                w,
                h,
                &[[a, b, c], [a, c, d]],
            );
            check_tiling(
                &format!("pair' {w}x{h} m={m}"),
                w,
                h,
                &[[a, b, d], [b, c, d]],
            );
        }
    }
}

// GL 1.5 §3.5.1: fans around a centre on a pixel centre, on a sub-pixel
// boundary, and at an arbitrary point, with spokes along exact horizontals
// and verticals (n divisible by 4, phase 0) and at random angles.
#[test]
fn fans_cover_each_pixel_once() {
    let (w, h) = (256u32, 256u32);
    let centres = [
        [128.5, 128.5],
        [100.0 + 3.0 / 256.0, 77.0 - 5.0 / 256.0],
        [64.0, 192.0],
        [31.337, 200.123],
    ];
    for c in centres {
        for (n, phase) in [(4, 0.0), (8, 0.0), (12, 0.0), (37, 0.1), (100, 0.3)] {
            check_tiling(&format!("fan {c:?} n={n}"), w, h, &fan(c, 500.0, n, phase));
        }
    }
}

// GL 1.5 §3.5.1: grids of quads split both ways; lines through pixel
// centres, on pixel edges, with vertices jittered to the 1/256 grid, to
// pixel centres, and to arbitrary positions (a random triangulated point
// set), crossing tile boundaries of a non-tile-multiple window.
#[test]
fn grids_cover_each_pixel_once() {
    let (w, h) = (203u32, 141u32);
    let mut rng = Rng(0x5eed);
    let region = [-20.5, -20.5, 236.5, 172.5];
    let cases: Vec<(&str, Vec<Tri>)> = vec![
        (
            "lines on centres, /",
            grid(region, 16, 12, |_, _| [0.0; 2], |_, _| true),
        ),
        (
            "lines on centres, \\",
            grid(region, 16, 12, |_, _| [0.0; 2], |_, _| false),
        ),
        (
            "lines on pixel edges, mixed",
            grid(
                [-16.0, -16.0, 240.0, 176.0],
                16,
                12,
                |_, _| [0.0; 2],
                |i, j| (i + j) % 2 == 0,
            ),
        ),
        (
            "jitter to 1/256",
            grid(
                region,
                20,
                15,
                |_, _| [q8(rng.range(-3.0, 3.0)), q8(rng.range(-2.5, 2.5))],
                |i, j| (i * 7 + j * 3) % 5 < 2,
            ),
        ),
        (
            "jitter to pixel centres",
            grid(
                region,
                20,
                15,
                |_, _| [rng.range(-3.0, 3.0).round(), rng.range(-2.5, 2.5).round()],
                |i, _| i % 2 == 0,
            ),
        ),
        (
            "random points",
            grid(
                region,
                24,
                18,
                |_, _| [rng.range(-2.5, 2.5), rng.range(-2.5, 2.5)],
                coin,
            ),
        ),
        (
            "tiny cells",
            grid(
                [-1.0, -1.0, 204.0, 142.0],
                160,
                110,
                |_, _| [rng.range(-0.25, 0.25), rng.range(-0.25, 0.25)],
                coin,
            ),
        ),
    ];
    for (name, tris) in &cases {
        check_tiling(name, w, h, tris);
    }
}

/// Draws `vertices` with additive blending of colour 1/255, so that each
/// pixel's red channel counts its fragments (GL 1.5 §4.1.7 with ONE, ONE).
fn counting_draw(w: u32, h: u32, mode: Primitive, pts: &[[f64; 2]]) -> Framebuffer {
    let mut fb = Framebuffer::new(w, h).unwrap();
    let mut state = DrawState::new(w as i32, h as i32);
    state.blend = Some(Blend::func(BlendFactor::One, BlendFactor::One));
    let verts: Vec<VertexInput> = pts
        .iter()
        .map(|&[x, y]| VertexInput {
            position: [
                (2.0 * x / w as f64 - 1.0) as f32,
                (2.0 * y / h as f64 - 1.0) as f32,
                0.0,
                1.0,
            ],
            color: [1.0 / 255.0, 0.0, 0.0, 1.0],
            ..Default::default()
        })
        .collect();
    pipeline::draw(&mut fb, &state, mode, &verts);
    fb
}

/// [`assert_no_fold_over`] for the triangles `mode` assembles from `pts`.
fn assert_mode_no_fold_over(what: &str, mode: Primitive, pts: &[[f64; 2]]) {
    let tris: Vec<Tri> = mode
        .assemble(pts.len())
        .iter()
        .map(|a| a.v.map(|i| pts[i]))
        .collect();
    assert_no_fold_over(what, &tris);
}

fn assert_counts_once(what: &str, fb: &Framebuffer) {
    for y in 0..fb.height() {
        for x in 0..fb.width() {
            let n = fb.pixel(x, y)[0];
            assert_eq!(n, 1, "{what}: pixel ({x}, {y}) covered {n} times");
        }
    }
}

// GL 1.5 §3.5.1 through primitive assembly (§2.6.1): a triangle strip
// zig-zagging across the window, a triangle fan, a quad strip and a grid of
// GL_QUADS, counted with additive blending.
#[test]
fn strips_fans_and_quads_through_the_pipeline_cover_each_pixel_once() {
    let (w, h) = (256u32, 128u32);
    let mut rng = Rng(7);
    // Strip: alternate a bottom and a top chain, each moving right.
    let (mut xb, mut xt) = (-30.0, -30.0);
    let mut strip = Vec::new();
    while xb < 300.0 || xt < 300.0 {
        strip.push([xb, -10.0 + rng.range(-3.0, 3.0)]);
        strip.push([xt, 140.0 + rng.range(-3.0, 3.0)]);
        xb += rng.range(2.0, 25.0);
        xt += rng.range(2.0, 25.0);
    }
    assert_mode_no_fold_over("triangle strip", Primitive::TriangleStrip, &strip);
    let fb = counting_draw(w, h, Primitive::TriangleStrip, &strip);
    assert_counts_once("triangle strip", &fb);
    // Quad strip: the same chains on two horizontals (convex quads).
    for (k, p) in strip.iter_mut().enumerate() {
        p[1] = if k % 2 == 0 { -10.0 } else { 140.0 };
    }
    assert_mode_no_fold_over("quad strip", Primitive::QuadStrip, &strip);
    let fb = counting_draw(w, h, Primitive::QuadStrip, &strip);
    assert_counts_once("quad strip", &fb);

    // Fan: centre, then the ring, closed by repeating the first ring point.
    let mut ring: Vec<[f64; 2]> = fan([97.5, 60.25], 400.0, 29, 0.2)
        .iter()
        .map(|t| t[1])
        .collect();
    ring.push(ring[0]);
    let mut pts = vec![[97.5, 60.25]];
    pts.extend(ring.iter().copied());
    let fb = counting_draw(w, h, Primitive::TriangleFan, &pts);
    assert_counts_once("triangle fan", &fb);
    // The same outline as one GL_POLYGON.
    let fb = counting_draw(w, h, Primitive::Polygon, &ring[..ring.len() - 1]);
    assert_counts_once("polygon", &fb);

    // GL_QUADS over a jittered grid (each quad convex).
    let nx = 12;
    let ny = 6;
    let mut p = vec![[0.0; 2]; (nx + 1) * (ny + 1)];
    for j in 0..=ny {
        for i in 0..=nx {
            let mut q = [
                -8.0 + 272.0 * i as f64 / nx as f64,
                -8.0 + 144.0 * j as f64 / ny as f64,
            ];
            if i > 0 && i < nx && j > 0 && j < ny {
                q[0] += rng.range(-4.0, 4.0);
                q[1] += rng.range(-3.0, 3.0);
            }
            p[j * (nx + 1) + i] = q;
        }
    }
    let mut quads = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            let at = |i: usize, j: usize| p[j * (nx + 1) + i];
            quads.extend([at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]);
        }
    }
    assert_mode_no_fold_over("quads", Primitive::Quads, &quads);
    let fb = counting_draw(w, h, Primitive::Quads, &quads);
    assert_counts_once("quads", &fb);
}

// GL 1.5 §3.5.1: an axis-aligned square whose corners are pixel centres
// holds (n+1)² centres on its closed region, n² of them strictly after the
// fill rule gives each shared-edge-free boundary to one side only. parvo's
// convention (raster/setup.rs) keeps left and top edges (GL window y up).
#[test]
fn square_on_pixel_centres_gets_its_left_and_top_edges() {
    let (w, h) = (16u32, 16u32);
    let (a, b, c, d) = ([2.5, 3.5], [6.5, 3.5], [6.5, 7.5], [2.5, 7.5]);
    for tris in [[[a, b, c], [a, c, d]], [[a, b, d], [b, c, d]]] {
        for hits in hits_both_windings(w, h, &tris) {
            let covered: Vec<(u32, u32)> = (0..w * h)
                .filter(|&i| hits[i as usize] > 0)
                .map(|i| (i % w, i / w))
                .collect();
            assert!(hits.iter().all(|&n| n <= 1));
            let expected: Vec<(u32, u32)> =
                (4..8).flat_map(|y| (2..6).map(move |x| (x, y))).collect();
            assert_eq!(covered, expected);
        }
    }
}

/// Signed distance (pixels) of `p` from the line a→b, positive on the left.
fn side(a: [f64; 2], b: [f64; 2], p: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    (dx * (p[1] - a[1]) - dy * (p[0] - a[0])) / (dx * dx + dy * dy).sqrt()
}

// GL 1.5 §3.5.1: a fragment is produced for a pixel centre inside the
// triangle, and for no other. Random triangles — slivers, huge, tiny, off
// screen — touch every pixel whose centre is inside by more than the
// snapping tolerance and none whose centre is outside by more than it.
#[test]
fn triangles_touch_exactly_the_centres_inside_them() {
    let (w, h) = (128u32, 96u32);
    let tol = 0.01;
    let mut rng = Rng(42);
    for n in 0..400 {
        let scale = [2.0, 20.0, 200.0, 1000.0][n % 4];
        let c = [rng.range(-20.0, 148.0), rng.range(-20.0, 116.0)];
        let mut tri: Tri = std::array::from_fn(|_| {
            [
                c[0] + rng.range(-scale, scale),
                c[1] + rng.range(-scale, scale),
            ]
        });
        if n % 5 == 0 {
            // A sliver: the third vertex near the first edge.
            let t = rng.unit();
            tri[2] = [
                tri[0][0] + t * (tri[1][0] - tri[0][0]) + rng.range(-0.7, 0.7),
                tri[0][1] + t * (tri[1][1] - tri[0][1]) + rng.range(-0.7, 0.7),
            ];
        }
        if n % 7 == 0 {
            tri = tri.map(|p| p.map(q8));
        }
        let area = side(tri[0], tri[1], tri[2]);
        let ccw = if area > 0.0 {
            tri
        } else {
            [tri[0], tri[2], tri[1]]
        };
        let hits = raster(w, h, &[window_tri(w, h, tri)], 0, true).all_hits();
        for y in 0..h {
            for x in 0..w {
                let p = [x as f64 + 0.5, y as f64 + 0.5];
                let d = (0..3)
                    .map(|k| side(ccw[k], ccw[(k + 1) % 3], p))
                    .fold(f64::INFINITY, f64::min);
                let got = hits[(y * w + x) as usize];
                assert!(got <= 1, "triangle {n} {tri:?}: ({x}, {y}) hit {got} times");
                if d > tol {
                    assert_eq!(
                        got, 1,
                        "triangle {n} {tri:?}: ({x}, {y}) inside by {d} missed"
                    );
                } else if d < -tol {
                    assert_eq!(
                        got, 0,
                        "triangle {n} {tri:?}: ({x}, {y}) outside by {d} hit"
                    );
                }
            }
        }
    }
}
