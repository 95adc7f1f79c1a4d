//! Points, lines and polygon modes through whole draws, each test naming
//! the GL 1.5 section it checks.

use parvo::cpu::Isa;
use parvo::pipeline::{
    draw, draw_flagged, CullFace, DrawState, PolygonMode, Primitive, ShadeModel, VertexInput,
};
use parvo::raster::line::LineStipple;
use parvo::Framebuffer;
use std::collections::BTreeSet;

/// The draw state of a `w` x `h` window whose object coordinates are
/// window coordinates (glOrtho(0, w, 0, h, −1, 1)).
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

fn vc(x: f32, y: f32, c: [f32; 4]) -> VertexInput {
    VertexInput {
        position: [x, y, 0.0, 1.0],
        color: c,
        ..VertexInput::default()
    }
}

/// The pixels whose red channel is set.
fn lit(fb: &Framebuffer) -> BTreeSet<(i64, i64)> {
    let mut out = BTreeSet::new();
    for y in 0..fb.height() {
        for x in 0..fb.width() {
            if fb.pixel(x, y)[0] != 0 {
                out.insert((x as i64, y as i64));
            }
        }
    }
    out
}

fn render(state: &DrawState, mode: Primitive, verts: &[VertexInput]) -> Framebuffer {
    let mut fb =
        Framebuffer::new(state.viewport.width as u32, state.viewport.height as u32).unwrap();
    draw(&mut fb, state, mode, verts);
    fb
}

fn line_pixels(a: [f32; 2], b: [f32; 2]) -> Vec<(i64, i64)> {
    let s = window_state(32, 16);
    lit(&render(
        &s,
        Primitive::Lines,
        &[v(a[0], a[1]), v(b[0], b[1])],
    ))
    .into_iter()
    .collect()
}

/// GL 1.5 §3.4.1: the diamond-exit rule, with the ties the (ε, ε²)
/// perturbation decides, on hand-built segments.
#[test]
fn diamond_exit_rule_on_hand_built_segments() {
    let row = |xs: std::ops::Range<i64>, y: i64| xs.map(|x| (x, y)).collect::<Vec<_>>();
    // Endpoints on pixel centres: the first fragment is drawn, the last not.
    assert_eq!(line_pixels([0.5, 0.5], [4.5, 0.5]), row(0..4, 0));
    assert_eq!(line_pixels([4.5, 0.5], [0.5, 0.5]), row(1..5, 0));
    let col: Vec<_> = (0..5).map(|y| (2, y)).collect();
    assert_eq!(line_pixels([2.5, 0.5], [2.5, 5.5]), col);
    let diag: Vec<_> = (0..4).map(|i| (i, i)).collect();
    assert_eq!(line_pixels([0.5, 0.5], [4.5, 4.5]), diag);
    // Shallow (slope 1/4): y(cᵢ) = 0.5 + i/4; exactly through a corner at
    // i = 2 and 6, where a positive slope takes the lower row.
    let shallow = vec![
        (0, 0),
        (1, 0),
        (2, 0),
        (3, 1),
        (4, 1),
        (5, 1),
        (6, 1),
        (7, 2),
    ];
    assert_eq!(line_pixels([0.5, 0.5], [8.5, 2.5]), shallow);
    // Negative slope: the corner ties take the upper row.
    let falling = vec![
        (0, 2),
        (1, 2),
        (2, 2),
        (3, 1),
        (4, 1),
        (5, 1),
        (6, 1),
        (7, 0),
    ];
    assert_eq!(line_pixels([0.5, 2.5], [8.5, 0.5]), falling);
    // Steep (y-major, dx/dy = 1/4): a tie between columns takes the right.
    let steep: Vec<_> = [0, 0, 1, 1, 1, 1, 2, 2]
        .iter()
        .enumerate()
        .map(|(j, &x)| (x, j as i64))
        .collect();
    assert_eq!(line_pixels([0.5, 0.5], [2.5, 8.5]), steep);
    // Endpoints on diamond corners: the start on the left corner of pixel
    // 0's diamond is inside the exit wedge, the end on the right corner of
    // pixel 2's diamond lies past its exit.
    assert_eq!(line_pixels([0.0, 0.5], [3.0, 0.5]), row(0..3, 0));
    // Tiny segments: inside one diamond (nothing), or leaving it (one).
    assert_eq!(line_pixels([1.2, 1.3], [1.4, 1.35]), vec![]);
    assert_eq!(line_pixels([1.8, 1.5], [2.1, 1.5]), vec![(1, 1)]);
    // Zero length.
    assert_eq!(line_pixels([2.5, 2.5], [2.5, 2.5]), vec![]);
    // Leaving the window on both sides: clipped, every column drawn.
    assert_eq!(line_pixels([-10.3, 5.5], [50.7, 5.5]), row(0..32, 5));
    // A strip's shared vertex is drawn once.
    let s = window_state(32, 16);
    let strip = [v(0.5, 0.5), v(4.5, 0.5), v(8.5, 0.5)];
    let mut fb = Framebuffer::new(32, 16).unwrap();
    let mut blend = s.clone();
    blend.blend = Some(parvo::pipeline::Blend::func(
        parvo::pipeline::BlendFactor::One,
        parvo::pipeline::BlendFactor::One,
    ));
    let dim = [0.25, 0.25, 0.25, 1.0];
    let strip: Vec<_> = strip
        .iter()
        .map(|p| vc(p.position[0], p.position[1], dim))
        .collect();
    draw(&mut fb, &blend, Primitive::LineStrip, &strip);
    for x in 0..8 {
        assert_eq!(fb.pixel(x, 0)[0], 64, "pixel {x} drawn once");
    }
    assert_eq!(fb.pixel(8, 0)[0], 0);
}

/// GL 1.5 §3.4.2: a wide non-antialiased segment is the width-1 segment
/// offset by −(w − 1)/2 across its major axis, each fragment replicated
/// into a column (x-major) or row (y-major) of w.
#[test]
fn wide_lines_replicate_columns_and_rows() {
    let mut s = window_state(32, 32);
    let draw_w = |s: &mut DrawState, w: f32, a: [f32; 2], b: [f32; 2]| {
        s.raster.line_width = w;
        lit(&render(
            s,
            Primitive::Lines,
            &[v(a[0], a[1]), v(b[0], b[1])],
        ))
    };
    let grid = |xs: std::ops::Range<i64>, ys: std::ops::Range<i64>| {
        let mut o = BTreeSet::new();
        for x in xs {
            for y in ys.clone() {
                o.insert((x, y));
            }
        }
        o
    };
    assert_eq!(
        draw_w(&mut s, 3.0, [2.5, 5.5], [9.5, 5.5]),
        grid(2..9, 4..7)
    );
    // Width 2: the offset segment runs along y = 5, between rows, where
    // the perturbation puts it just above: row 5, and its ends, now on the
    // diamonds' lower corners, fall outside the start's diamond (column 2
    // is not drawn) and outside the end's (column 9 is).
    assert_eq!(
        draw_w(&mut s, 2.0, [2.5, 5.5], [9.5, 5.5]),
        grid(3..10, 5..7)
    );
    // Rounded: 2.4 is 2, 0.3 is 1.
    assert_eq!(
        draw_w(&mut s, 2.4, [2.5, 5.5], [9.5, 5.5]),
        grid(3..10, 5..7)
    );
    assert_eq!(
        draw_w(&mut s, 0.3, [2.5, 5.5], [9.5, 5.5]),
        grid(2..9, 5..6)
    );
    // y-major, width 4: columns 4..8 (the offset segment at x = 4).
    assert_eq!(
        draw_w(&mut s, 4.0, [5.5, 3.5], [5.5, 12.5]),
        grid(4..8, 3..12)
    );
    // A diagonal of width 3: in each column, 3 fragments centred on the
    // width-1 segment's.
    let thin = draw_w(&mut s, 1.0, [3.3, 4.1], [25.2, 17.9]);
    let wide = draw_w(&mut s, 3.0, [3.3, 4.1], [25.2, 17.9]);
    let cols: BTreeSet<i64> = wide.iter().map(|p| p.0).collect();
    for x in cols {
        let ys: Vec<i64> = wide.iter().filter(|p| p.0 == x).map(|p| p.1).collect();
        assert_eq!(ys.len(), 3, "column {x}");
        assert_eq!(ys[2] - ys[0], 2);
        assert!(thin.contains(&(x, ys[1])), "column {x} centred");
    }
    // Huge widths are clamped, never panic.
    let all = draw_w(&mut s, 1e30, [0.5, 16.5], [31.5, 16.5]);
    assert_eq!(all.len(), 31 * 32);
}

/// GL 1.5 §3.4.2: the stipple pattern per fragment, its factor, and the
/// counter: reset for each segment of GL_LINES, continued along a strip.
#[test]
fn stipple_patterns_and_counter_reset() {
    let mut s = window_state(64, 8);
    let xs = |fb: &Framebuffer| lit(fb).into_iter().map(|p| p.0).collect::<Vec<_>>();
    s.raster.line_stipple = Some(LineStipple {
        factor: 1,
        pattern: 0x00FF,
    });
    let fb = render(&s, Primitive::Lines, &[v(0.5, 2.5), v(40.5, 2.5)]);
    let want: Vec<i64> = (0..40).filter(|x| (x % 16) < 8).collect();
    assert_eq!(xs(&fb), want);
    s.raster.line_stipple = Some(LineStipple {
        factor: 3,
        pattern: 0x0F0F,
    });
    let fb = render(&s, Primitive::Lines, &[v(0.5, 2.5), v(60.5, 2.5)]);
    let want: Vec<i64> = (0..60)
        .filter(|x| (0x0F0F >> ((x / 3) % 16)) & 1 == 1)
        .collect();
    assert_eq!(xs(&fb), want);
    // Two segments of six fragments with pattern 0x000F.
    s.raster.line_stipple = Some(LineStipple {
        factor: 1,
        pattern: 0x000F,
    });
    let pts = [v(0.5, 2.5), v(6.5, 2.5), v(6.5, 2.5), v(12.5, 2.5)];
    let fb = render(&s, Primitive::Lines, &pts);
    assert_eq!(xs(&fb), vec![0, 1, 2, 3, 6, 7, 8, 9]);
    let fb = render(
        &s,
        Primitive::LineStrip,
        &[v(0.5, 2.5), v(6.5, 2.5), v(12.5, 2.5)],
    );
    assert_eq!(xs(&fb), vec![0, 1, 2, 3]);
    // The loop's closing segment continues the count: 0..6 then 6..12
    // forward, then 12 back to 0 from s = 12 (bits 12..15 clear, then the
    // pattern restarts at s = 16, fragment 4 of the closing segment).
    s.raster.line_stipple = Some(LineStipple {
        factor: 1,
        pattern: 0x000F,
    });
    let lp = [v(0.5, 2.5), v(6.5, 2.5), v(12.5, 5.5)];
    let fb = render(&s, Primitive::LineLoop, &lp);
    assert!(lit(&fb).contains(&(0, 2)) && !lit(&fb).contains(&(6, 2)));
    // Wide stippled lines keep or drop whole columns.
    s.raster.line_width = 3.0;
    let fb = render(&s, Primitive::Lines, &[v(0.5, 3.5), v(12.5, 3.5)]);
    for x in 0..12 {
        let n = (0..8).filter(|&y| fb.pixel(x, y)[0] != 0).count();
        assert_eq!(n, if x < 4 { 3 } else { 0 }, "column {x}");
    }
}

/// GL 1.5 §3.3: an aliased point of odd size is the square centred on its
/// pixel, of even size the square centred on the nearest pixel corner; the
/// size is rounded.
#[test]
fn point_squares_for_odd_and_even_sizes() {
    let mut s = window_state(32, 32);
    let square = |x0: i64, x1: i64, y0: i64, y1: i64| {
        let mut o = BTreeSet::new();
        for x in x0..=x1 {
            for y in y0..=y1 {
                o.insert((x, y));
            }
        }
        o
    };
    let mut at = |size: f32, x: f32, y: f32| {
        s.raster.point_size = size;
        lit(&render(&s, Primitive::Points, &[v(x, y)]))
    };
    assert_eq!(at(1.0, 3.7, 2.2), square(3, 3, 2, 2));
    assert_eq!(at(3.0, 5.2, 5.9), square(4, 6, 4, 6));
    assert_eq!(at(2.0, 5.2, 5.9), square(4, 5, 5, 6));
    assert_eq!(at(4.0, 10.6, 3.4), square(9, 12, 1, 4));
    assert_eq!(at(5.0, 10.99, 20.01), square(8, 12, 18, 22));
    assert_eq!(at(2.6, 5.2, 5.9), square(4, 6, 4, 6));
    assert_eq!(at(0.2, 5.2, 5.9), square(5, 5, 5, 5));
    // Clipped by the window only: a point whose centre is inside is drawn
    // whole up to the edge; one whose centre is outside is not drawn.
    assert_eq!(at(5.0, 0.5, 0.5), square(0, 2, 0, 2));
    assert_eq!(at(9.0, -0.5, 10.5), BTreeSet::new());
}

/// Area of `inside` over pixel (x, y), by an n x n grid of samples.
fn sampled_area(x: i64, y: i64, n: u32, inside: impl Fn(f64, f64) -> bool) -> f64 {
    let mut hits = 0;
    for i in 0..n {
        for j in 0..n {
            let px = x as f64 + (i as f64 + 0.5) / n as f64;
            let py = y as f64 + (j as f64 + 0.5) / n as f64;
            hits += inside(px, py) as u32;
        }
    }
    hits as f64 / (n * n) as f64
}

/// GL 1.5 §3.3 and §3.4.4: a smooth point's coverage is the area of its
/// disc in each pixel, a smooth line's the area of the width-w rectangle;
/// the coverage multiplies alpha (§3.12), which the framebuffer keeps.
#[test]
fn smooth_coverage_is_the_area_in_each_pixel() {
    let mut s = window_state(24, 24);
    s.raster.point_smooth = true;
    s.raster.point_size = 7.5;
    let (cx, cy, r) = (11.3, 12.6, 3.75);
    let fb = render(&s, Primitive::Points, &[vc(cx as f32, cy as f32, [1.0; 4])]);
    for y in 0..24 {
        for x in 0..24 {
            let area = sampled_area(x, y, 400, |px, py| {
                (px - cx).powi(2) + (py - cy).powi(2) < r * r
            });
            let got = fb.pixel(x as u32, y as u32)[3] as f64 / 255.0;
            assert!(
                (got - area).abs() < 2.5 / 255.0,
                "({x}, {y}): {got} vs {area}"
            );
        }
    }
    // A smooth line: the rectangle of width 2.5 along (3.2, 4.1)–(20.7, 15.3).
    let mut s = window_state(24, 24);
    s.raster.line_smooth = true;
    s.raster.line_width = 2.5;
    let (a, b) = ([3.2f64, 4.1f64], [20.7f64, 15.3f64]);
    let fb = render(
        &s,
        Primitive::Lines,
        &[
            vc(a[0] as f32, a[1] as f32, [1.0; 4]),
            vc(b[0] as f32, b[1] as f32, [1.0; 4]),
        ],
    );
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len = (dx * dx + dy * dy).sqrt();
    for y in 0..24 {
        for x in 0..24 {
            let area = sampled_area(x, y, 400, |px, py| {
                let (ox, oy) = (px - a[0], py - a[1]);
                let along = (ox * dx + oy * dy) / len;
                let across = (-ox * dy + oy * dx) / len;
                (0.0..=len).contains(&along) && across.abs() <= 1.25
            });
            let got = fb.pixel(x as u32, y as u32)[3] as f64 / 255.0;
            assert!(
                (got - area).abs() < 2.5 / 255.0,
                "({x}, {y}): {got} vs {area}"
            );
        }
    }
}

/// GL 1.5 §3.3, equation 3.1: the derived size is the size times
/// √(1 / (a + b·d + c·d²)), d the eye distance, clamped to
/// [GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX]; below the fade threshold the
/// point is drawn at the threshold with its alpha faded by (size /
/// threshold)².
#[test]
fn point_attenuation_follows_the_formula() {
    let mut s = DrawState::new(128, 128);
    s.transforms.projection = glam::Mat4::perspective_rh_gl(1.2, 1.0, 0.5, 200.0);
    s.raster.point_size = 40.0;
    s.raster.point.attenuation = [0.5, 0.1, 0.02];
    let count = |s: &DrawState, p: [f32; 3]| {
        let fb = render(
            s,
            Primitive::Points,
            &[VertexInput {
                position: [p[0], p[1], p[2], 1.0],
                color: [1.0; 4],
                ..VertexInput::default()
            }],
        );
        (lit(&fb).len(), fb)
    };
    for d in [1.0f32, 3.0, 7.5, 20.0, 60.0] {
        let [a, b, c] = s.raster.point.attenuation;
        let want = (40.0 * (1.0 / (a + b * d + c * d * d)).sqrt()).clamp(0.0, 255.0);
        let side = (want.round().max(1.0)) as usize;
        assert_eq!(count(&s, [0.0, 0.0, -d]).0, side * side, "d = {d}");
    }
    // The distance is Euclidean, not |z|: off the axis the point is smaller.
    // (Here 20.3 → 20 where |z| would give 21.4 → 21.)
    let (d, x) = (10.0f32, 4.0f32);
    let [a, b, c] = s.raster.point.attenuation;
    let e = (d * d + x * x).sqrt();
    let want = (40.0 * (1.0 / (a + b * e + c * e * e)).sqrt()).round() as usize;
    assert_eq!(want, 20);
    assert_eq!(count(&s, [x, 0.0, -d]).0, want * want);
    // Clamps.
    s.raster.point.size_min = 9.0;
    assert_eq!(count(&s, [0.0, 0.0, -60.0]).0, 81);
    s.raster.point.size_min = 0.0;
    s.raster.point.size_max = 5.0;
    assert_eq!(count(&s, [0.0, 0.0, -1.0]).0, 25);
    // Fade: derived 40·√(1/16) = 10 below a threshold of 20 → a 20-pixel
    // square with alpha (10/20)² = 1/4.
    s.raster.point.size_max = 255.0;
    s.raster.point.attenuation = [16.0, 0.0, 0.0];
    s.raster.point.fade_threshold = 20.0;
    let (n, fb) = count(&s, [0.0, 0.0, -5.0]);
    assert_eq!(n, 400);
    assert_eq!(fb.pixel(64, 64)[3], 64);
    assert_eq!(fb.pixel(64, 64)[0], 255);
}

/// GL 1.5 §3.5.4 and §2.6.2: polygon modes per face after culling, with
/// edge flags: only boundary edges are outlined, only their starting
/// vertices dotted; strips ignore the flags.
#[test]
fn polygon_mode_with_culling_and_edge_flags() {
    let mut s = window_state(32, 32);
    let quad = [v(4.5, 4.5), v(20.5, 4.5), v(20.5, 20.5), v(4.5, 20.5)];
    s.raster.polygon_mode = [PolygonMode::Line; 2];
    let outline = lit(&render(&s, Primitive::Quads, &quad));
    // Four edges, no diagonal.
    assert!(outline.contains(&(4, 10)) && outline.contains(&(20, 10)));
    assert!(outline.contains(&(10, 4)) && outline.contains(&(10, 20)));
    assert!(!outline.contains(&(12, 12)));
    assert_eq!(outline.len(), 64);
    // Culling first: the back-facing (clockwise) quad is culled.
    let cw: Vec<_> = quad.iter().rev().copied().collect();
    s.cull = Some(CullFace::Back);
    assert!(lit(&render(&s, Primitive::Quads, &cw)).is_empty());
    assert_eq!(lit(&render(&s, Primitive::Quads, &quad)), outline);
    s.cull = None;
    // Front filled, back outlined.
    s.raster.polygon_mode = [PolygonMode::Fill, PolygonMode::Line];
    assert_eq!(lit(&render(&s, Primitive::Quads, &quad)).len(), 256);
    assert_eq!(lit(&render(&s, Primitive::Quads, &cw)).len(), 64);
    // Edge flags: vertex 1's edge (1 → 2, the right side) is not drawn.
    s.raster.polygon_mode = [PolygonMode::Line; 2];
    let mut fb = Framebuffer::new(32, 32).unwrap();
    draw_flagged(
        &mut fb,
        &s,
        Primitive::Quads,
        &quad,
        &[true, false, true, true],
    );
    let flagged = lit(&fb);
    assert!(!flagged.contains(&(20, 10)) && flagged.contains(&(4, 10)));
    // Points: only flagged vertices.
    s.raster.polygon_mode = [PolygonMode::Point; 2];
    let mut fb = Framebuffer::new(32, 32).unwrap();
    draw_flagged(
        &mut fb,
        &s,
        Primitive::Polygon,
        &quad,
        &[true, false, false, true],
    );
    assert_eq!(lit(&fb), [(4, 4), (4, 20)].into_iter().collect());
    // A strip ignores the flags: every edge of each triangle, the shared
    // diagonal included.
    s.raster.polygon_mode = [PolygonMode::Line; 2];
    let strip = [v(4.5, 4.5), v(20.5, 4.5), v(4.5, 20.5), v(20.5, 20.5)];
    let mut fb = Framebuffer::new(32, 32).unwrap();
    draw_flagged(&mut fb, &s, Primitive::TriangleStrip, &strip, &[false; 4]);
    assert!(lit(&fb).contains(&(12, 12)));
    // Flat shading takes the polygon's provoking vertex for every edge.
    s.shade_model = ShadeModel::Flat;
    let colours = [
        [1.0, 0.0, 0.0, 1.0],
        [0.0, 1.0, 0.0, 1.0],
        [0.0, 0.0, 1.0, 1.0],
    ];
    let tri: Vec<_> = [v(4.5, 4.5), v(20.5, 4.5), v(4.5, 20.5)]
        .iter()
        .zip(colours)
        .map(|(p, c)| vc(p.position[0], p.position[1], c))
        .collect();
    let fb = render(&s, Primitive::Triangles, &tri);
    assert_eq!(fb.pixel(10, 4), [0, 0, 255, 255]);
    assert_eq!(fb.pixel(4, 10), [0, 0, 255, 255]);
}

/// GL 1.5 §3.5.5: the polygon stipple masks filled polygons by window
/// position (bit x mod 32 of row y mod 32), not lines or points, and runs
/// before the depth test.
#[test]
fn polygon_stipple_masks_by_window_position() {
    let mut s = window_state(40, 40);
    let mut rows = [0u32; 32];
    for (y, r) in rows.iter_mut().enumerate() {
        *r = if y % 2 == 0 { 0x0F0F_0F0F } else { 0xF0F0_F0F0 } ^ (y as u32);
    }
    s.raster.polygon_stipple = Some(rows);
    s.depth_test = Some(parvo::pipeline::CompareFunc::Less);
    let quad = [v(0.0, 0.0), v(40.0, 0.0), v(40.0, 40.0), v(0.0, 40.0)];
    let mut fb = Framebuffer::new(40, 40).unwrap();
    draw(&mut fb, &s, Primitive::Quads, &quad);
    for y in 0..40u32 {
        for x in 0..40u32 {
            let on = (rows[(y % 32) as usize] >> (x % 32)) & 1 == 1;
            assert_eq!(fb.pixel(x, y)[0] != 0, on, "({x}, {y})");
            // The stippled-out pixels kept their depth.
            assert_eq!(fb.depth_at(x, y) < 1.0, on);
        }
    }
    let fb = render(&s, Primitive::Lines, &[v(0.5, 3.5), v(39.5, 3.5)]);
    assert_eq!(lit(&fb).len(), 39);
}

/// GL 1.5 §3.4.1: colours are interpolated perspective-correctly along a
/// line: at window parameter s along the major axis, t = (s / w_b) /
/// ((1 − s) / w_a + s / w_b).
#[test]
fn perspective_correct_colour_along_a_line() {
    let (w, h) = (128u32, 64u32);
    let mut s = DrawState::new(w as i32, h as i32);
    let proj = glam::Mat4::perspective_rh_gl(1.0, 2.0, 0.5, 100.0);
    s.transforms.projection = proj;
    let a = [-1.0f32, -0.4, -1.5];
    let b = [3.0f32, 0.3, -30.0];
    let verts = [
        VertexInput {
            position: [a[0], a[1], a[2], 1.0],
            color: [0.0, 0.0, 0.0, 1.0],
            ..VertexInput::default()
        },
        VertexInput {
            position: [b[0], b[1], b[2], 1.0],
            color: [1.0, 1.0, 1.0, 1.0],
            ..VertexInput::default()
        },
    ];
    let mut fb = Framebuffer::new(w, h).unwrap();
    draw(&mut fb, &s, Primitive::Lines, &verts);
    let win = |p: [f32; 3]| {
        let c = proj * glam::Vec4::new(p[0], p[1], p[2], 1.0);
        (
            (c.x / c.w + 1.0) as f64 * 0.5 * w as f64,
            (c.y / c.w + 1.0) as f64 * 0.5 * h as f64,
            c.w as f64,
        )
    };
    let (xa, _, wa) = win(a);
    let (xb, _, wb) = win(b);
    let mut checked = 0;
    for y in 0..h {
        for x in 0..w {
            let p = fb.pixel(x, y);
            if p[3] == 0 {
                continue;
            }
            let sx = ((x as f64 + 0.5 - xa) / (xb - xa)).clamp(0.0, 1.0);
            let t = (sx / wb) / ((1.0 - sx) / wa + sx / wb);
            assert!(
                (p[1] as f64 - t * 255.0).abs() <= 1.0,
                "({x}, {y}): {} vs {}",
                p[1],
                t * 255.0
            );
            checked += 1;
        }
    }
    assert!(checked > 40);
}

/// GL 1.5 §2.12: a segment crossing the near plane (one end behind the
/// eye, w < 0) is clipped in clip space, its colour interpolated at the
/// clip point; what is left is drawn.
#[test]
fn lines_clip_against_the_near_plane() {
    let (w, h) = (128u32, 128u32);
    let mut s = DrawState::new(w as i32, h as i32);
    let proj = glam::Mat4::perspective_rh_gl(1.2, 1.0, 1.0, 50.0);
    s.transforms.projection = proj;
    // From z = +2 (behind the eye) to z = −10, colour 0 → 1.
    let (a, b) = ([-1.0f32, -0.5, 2.0], [3.0f32, 1.5, -10.0]);
    let verts = [
        VertexInput {
            position: [a[0], a[1], a[2], 1.0],
            color: [0.0, 0.0, 0.0, 1.0],
            ..VertexInput::default()
        },
        VertexInput {
            position: [b[0], b[1], b[2], 1.0],
            color: [1.0, 1.0, 1.0, 1.0],
            ..VertexInput::default()
        },
    ];
    let mut fb = Framebuffer::new(w, h).unwrap();
    draw(&mut fb, &s, Primitive::Lines, &verts);
    let drawn: Vec<(u32, u32, u8)> = (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .filter_map(|(x, y)| {
            let p = fb.pixel(x, y);
            (p[3] != 0).then_some((x, y, p[1]))
        })
        .collect();
    assert!(drawn.len() > 20, "{}", drawn.len());
    // The near plane (z = −1 in eye space) is at parameter u = 3/12 of the
    // segment: the colour there is 0.25, and nothing is darker.
    let darkest = drawn.iter().map(|d| d.2).min().unwrap();
    assert!((darkest as f64 - 0.25 * 255.0).abs() < 6.0, "{darkest}");
}

/// Bad input is harmless: NaN and infinite coordinates, w ≤ 0, huge
/// coordinates, sizes and widths, every mode and polygon mode.
#[test]
fn bad_input_never_panics() {
    let bad = [
        f32::NAN,
        f32::INFINITY,
        f32::NEG_INFINITY,
        1e30,
        -1e30,
        0.0,
        -0.0,
    ];
    let mut verts = Vec::new();
    for &x in &bad {
        for &w in &[1.0f32, 0.0, -1.0, 1e-30, f32::NAN] {
            verts.push(VertexInput {
                position: [x, 0.3, x, w],
                color: [x, 0.5, 1.0, x],
                texcoords: [[x, x, 0.0, w]; parvo::MAX_TEXTURE_UNITS],
                ..VertexInput::default()
            });
            verts.push(v(3.0, 4.0));
        }
    }
    for mode in [
        Primitive::Points,
        Primitive::Lines,
        Primitive::LineStrip,
        Primitive::LineLoop,
        Primitive::Triangles,
        Primitive::Quads,
        Primitive::Polygon,
        Primitive::TriangleFan,
    ] {
        for (smooth, size) in [
            (false, 1e30f32),
            (true, 1e30),
            (false, f32::NAN),
            (true, 0.01),
        ] {
            let mut s = window_state(40, 30);
            s.raster.point_size = size;
            s.raster.line_width = size;
            s.raster.point_smooth = smooth;
            s.raster.line_smooth = smooth;
            s.raster.point.attenuation = [0.0, f32::NAN, -1.0];
            s.raster.line_stipple = Some(LineStipple {
                factor: 0,
                pattern: 0xA5A5,
            });
            for pm in [PolygonMode::Point, PolygonMode::Line] {
                s.raster.polygon_mode = [pm; 2];
                let mut fb = Framebuffer::new(40, 30).unwrap();
                draw(&mut fb, &s, mode, &verts);
                draw_flagged(&mut fb, &s, mode, &verts, &[false, true]);
            }
        }
    }
}

/// A scene of every kind of point and line, over many tiles.
fn scene(isa: Isa) -> Vec<[u8; 4]> {
    let (w, h) = (300u32, 200u32);
    let mut fb = Framebuffer::new(w, h).unwrap();
    let mut s = DrawState::new(w as i32, h as i32);
    s.isa = isa;
    s.transforms.projection = glam::Mat4::perspective_rh_gl(1.0, 1.5, 0.5, 50.0);
    s.depth_test = Some(parvo::pipeline::CompareFunc::Less);
    s.blend = Some(parvo::pipeline::Blend::func(
        parvo::pipeline::BlendFactor::SrcAlpha,
        parvo::pipeline::BlendFactor::OneMinusSrcAlpha,
    ));
    let mut verts = Vec::new();
    let mut k = 1u32;
    let mut rnd = || {
        k = k.wrapping_mul(1_103_515_245).wrapping_add(12345);
        (k >> 8) as f32 / (1u32 << 24) as f32
    };
    for _ in 0..3000 {
        verts.push(VertexInput {
            position: [
                rnd() * 8.0 - 4.0,
                rnd() * 6.0 - 3.0,
                -1.0 - rnd() * 10.0,
                1.0,
            ],
            color: [rnd(), rnd(), rnd(), 0.5 + rnd() / 2.0],
            ..VertexInput::default()
        });
    }
    for (i, mode) in [
        Primitive::Lines,
        Primitive::LineStrip,
        Primitive::Points,
        Primitive::Triangles,
    ]
    .into_iter()
    .enumerate()
    {
        for smooth in [false, true] {
            s.raster.line_smooth = smooth;
            s.raster.point_smooth = smooth;
            s.raster.line_width = 1.0 + i as f32 * 1.3;
            s.raster.point_size = 2.0 + i as f32 * 2.1;
            s.raster.line_stipple = (i % 2 == 1).then_some(LineStipple {
                factor: 2,
                pattern: 0x3F5A,
            });
            s.raster.polygon_mode = [PolygonMode::Line, PolygonMode::Fill];
            draw(&mut fb, &s, mode, &verts[i * 600..i * 600 + 900]);
        }
    }
    fb.read_rgba8(0, 0, w, h)
}

/// One image for every thread count and instruction set: lines and points
/// crossing tiles are binned and walked in submission order with the
/// triangles of the same draw.
#[test]
fn same_image_for_every_thread_count_and_isa() {
    let base = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| scene(Isa::Baseline));
    assert!(base.iter().filter(|p| p[3] != 0).count() > 5000);
    for threads in [1, 2, 3] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        for isa in [Isa::Baseline, Isa::Avx2, Isa::Avx512] {
            if !isa.is_supported() {
                continue;
            }
            let img = pool.install(|| scene(isa));
            assert!(img == base, "{threads} threads, {isa:?}");
        }
    }
}
