//! Procedural textures for the gallery, as RGBA8 rows (row 0 = t = 0).

/// A `size` x `size` checkerboard of `cells` x `cells` squares in two colours.
pub fn checker(size: u32, cells: u32, a: [u8; 4], b: [u8; 4]) -> Vec<u8> {
    let mut out = Vec::with_capacity((size * size * 4) as usize);
    for j in 0..size {
        for i in 0..size {
            let odd = (i * cells / size + j * cells / size) % 2 == 1;
            out.extend_from_slice(if odd { &b } else { &a });
        }
    }
    out
}

/// A test card: a colour gradient (with a grid of 8x8 cells when `size` is
/// at least 64) and marker cells: red at (0, 0), green at the s = 1 end and
/// blue at the t = 1 end, so orientation and wrapping are visible at a
/// glance.
pub fn test_card(size: u32) -> Vec<u8> {
    let mut out = Vec::with_capacity((size * size * 4) as usize);
    let cell = (size / 8).max(1);
    for j in 0..size {
        for i in 0..size {
            let s = (i as f32 + 0.5) / size as f32;
            let t = (j as f32 + 0.5) / size as f32;
            let mut c = [
                (60.0 + 150.0 * s) as u8,
                (60.0 + 120.0 * t) as u8,
                (200.0 - 120.0 * s * t) as u8,
                255,
            ];
            if size >= 64 && (i % cell == 0 || j % cell == 0) {
                c = [240, 240, 240, 255];
            }
            let (ci, cj) = (i / cell, j / cell);
            if ci == 0 && cj == 0 {
                c = [220, 30, 30, 255];
            } else if ci == 7 && cj == 0 {
                c = [30, 200, 60, 255];
            } else if ci == 0 && cj == 7 {
                c = [40, 70, 230, 255];
            }
            out.extend_from_slice(&c);
        }
    }
    out
}

/// A small texture with translucent texels for the environment modes: a
/// 2x2-cell pattern of colours whose alpha runs from 0 to 1 across s.
pub fn translucent(size: u32) -> Vec<u8> {
    let colors = [[230, 60, 40], [250, 210, 40], [40, 160, 230], [90, 200, 90]];
    let mut out = Vec::with_capacity((size * size * 4) as usize);
    for j in 0..size {
        for i in 0..size {
            let k = ((i * 2 / size) + 2 * (j * 2 / size)) as usize;
            let a = (255 * i / (size - 1).max(1)) as u8;
            let [r, g, b] = colors[k];
            out.extend_from_slice(&[r, g, b, a]);
        }
    }
    out
}

/// The line of text that [`fine_text`] repeats.
pub const TEXT: &str = "MULTUM IN PARVO TEXTURE MAPPING ";

/// A `size` x `size` page of fine text: dark 5x7 glyphs of [`TEXT`] with
/// 1-texel strokes on a light page, in cells of 6x8 texels (one blank
/// column and row between glyphs), every row of text starting one glyph
/// later than the one above; the top text row is at t = 1, upright when t
/// grows up the screen. Grey (r = g = b), opaque.
pub fn fine_text(size: u32) -> Vec<u8> {
    use crate::font;
    let (cw, ch) = (font::WIDTH + 1, font::HEIGHT + 1);
    let text: Vec<char> = TEXT.chars().collect();
    let per_row = size as usize / cw;
    let mut out = Vec::with_capacity((size * size * 4) as usize);
    for j in 0..size as usize {
        // Row 0 of the image is t = 0, the bottom: count rows from the top.
        let from_top = size as usize - 1 - j;
        let (line, gy) = (from_top / ch, from_top % ch);
        for i in 0..size as usize {
            let (cell, gx) = (i / cw, i % cw);
            let ink = cell < per_row && {
                let c = text[(line + cell) % text.len()];
                font::ink(c, gx, gy)
            };
            let v = if ink { 20 } else { 235 };
            out.extend_from_slice(&[v, v, v, 255]);
        }
    }
    out
}

/// A spotlight's cross-section: warm white in a disc of radius 0.4 (in
/// texture coordinates, centred), falling off smoothly to black at 0.48 and
/// black beyond, with a faint ring, so the edge texels are black and a
/// clamped lookup outside the cone gives no light.
pub fn spotlight(size: u32) -> Vec<u8> {
    let mut out = Vec::with_capacity((size * size * 4) as usize);
    for j in 0..size {
        for i in 0..size {
            let x = (i as f32 + 0.5) / size as f32 - 0.5;
            let y = (j as f32 + 0.5) / size as f32 - 0.5;
            let r = (x * x + y * y).sqrt();
            let edge = ((0.48 - r) / 0.08).clamp(0.0, 1.0);
            let falloff = edge * edge * (3.0 - 2.0 * edge);
            let ring = 1.0 - 0.15 * (-((r - 0.3) / 0.02).powi(2)).exp();
            let k = falloff * ring;
            out.extend_from_slice(&[(255.0 * k) as u8, (240.0 * k) as u8, (200.0 * k) as u8, 255]);
        }
    }
    out
}

/// Contour stripes in s (constant in t): a narrow dark band and a wide
/// coloured one per period, the colour changing every period of four.
pub fn stripes(size: u32) -> Vec<u8> {
    let colors = [
        [235, 120, 40],
        [250, 210, 70],
        [80, 180, 230],
        [120, 210, 110],
    ];
    let mut out = Vec::with_capacity((size * size * 4) as usize);
    for _ in 0..size {
        for i in 0..size {
            let band = i * 4 / size;
            let within = (i * 4 % size) as f32 / size as f32;
            let c = if within < 0.25 {
                [30, 30, 40]
            } else {
                colors[band as usize]
            };
            out.extend_from_slice(&[c[0], c[1], c[2], 255]);
        }
    }
    out
}

/// A sphere map of an outdoor environment (GL 1.5 §2.11.4's mapping run
/// backwards): texel (s, t) inside the unit disc is the mirror ball's
/// normal n = (x, y, √(1 − x² − y²)) with x = 2s − 1, y = 2t − 1, which
/// reflects the view direction (0, 0, −1) into r = (2nₓn_z, 2n_yn_z,
/// 2n_z² − 1); the texel is the environment seen along r: a sky graded to
/// the zenith with a sun, over a checkered ground plane fading into haze.
/// Texels outside the disc repeat the rim.
pub fn sphere_map(size: u32) -> Vec<u8> {
    let sun = {
        let v = [0.45f32, 0.55, 0.7];
        let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        v.map(|c| c / l)
    };
    let mut out = Vec::with_capacity((size * size * 4) as usize);
    for j in 0..size {
        for i in 0..size {
            let mut x = 2.0 * (i as f32 + 0.5) / size as f32 - 1.0;
            let mut y = 2.0 * (j as f32 + 0.5) / size as f32 - 1.0;
            // Outside the disc, the rim's colour: a filtered lookup at the
            // map's singular edge (silhouettes) then finds no black.
            let d = (x * x + y * y).sqrt();
            if d > 0.999 {
                x *= 0.999 / d;
                y *= 0.999 / d;
            }
            let d2 = x * x + y * y;
            let n = [x, y, (1.0 - d2).max(0.0).sqrt()];
            let r = [
                2.0 * n[0] * n[2],
                2.0 * n[1] * n[2],
                2.0 * n[2] * n[2] - 1.0,
            ];
            let haze = [0.85f32, 0.88, 0.92];
            let c = if r[1] >= 0.0 {
                let k = r[1].powf(0.6);
                let sky = [0.25, 0.45, 0.85];
                let mut c: [f32; 3] = std::array::from_fn(|m| haze[m] + (sky[m] - haze[m]) * k);
                let cos = r[0] * sun[0] + r[1] * sun[1] + r[2] * sun[2];
                if cos > 0.995 {
                    c = [1.0, 0.97, 0.85];
                } else if cos > 0.97 {
                    let g = (cos - 0.97) / 0.025;
                    c = std::array::from_fn(|m| c[m] + (1.0 - c[m]) * g * g);
                }
                c
            } else {
                // The ground y = −1 along r, checkered, fading to the haze
                // towards the horizon.
                let t = -1.0 / r[1];
                let (gx, gz) = (r[0] * t, r[2] * t);
                let odd = ((gx.floor() + gz.floor()) as i64).rem_euclid(2) == 1;
                let g = if odd {
                    [0.25, 0.45, 0.2]
                } else {
                    [0.55, 0.6, 0.35]
                };
                let fade = (-r[1]).powf(0.5);
                std::array::from_fn(|m| haze[m] + (g[m] - haze[m]) * fade)
            };
            let rgb = c;
            out.extend_from_slice(&[
                (rgb[0] * 255.0) as u8,
                (rgb[1] * 255.0) as u8,
                (rgb[2] * 255.0) as u8,
                255,
            ]);
        }
    }
    out
}

/// A brick wall: 4 courses of 2 bricks per texture, in running bond, with
/// light mortar and a little variation between bricks.
pub fn bricks(size: u32) -> Vec<u8> {
    let mut out = Vec::with_capacity((size * size * 4) as usize);
    let course = size / 4;
    let brick = size / 2;
    for j in 0..size {
        let row = j / course;
        let offset = if row % 2 == 1 { brick / 2 } else { 0 };
        for i in 0..size {
            let x = (i + offset) % size;
            let (bx, by) = (x % brick, j % course);
            let mortar = bx < 3 || by < 3;
            let id = (x / brick + 2 * row) % 5;
            let c = if mortar {
                [200, 195, 185]
            } else {
                let shade = [0, 14, -10, 22, -18][id as usize];
                [
                    (165 + shade) as u8,
                    (70 + shade / 2) as u8,
                    (50 + shade / 3) as u8,
                ]
            };
            out.extend_from_slice(&[c[0], c[1], c[2], 255]);
        }
    }
    out
}

/// A light map: a dim ambient with three soft spots of warm and cool
/// light, in `size` x `size` texels (meant to be small and bilinearly
/// magnified).
pub fn light_map(size: u32) -> Vec<u8> {
    let spots = [
        ([0.28f32, 0.7], 0.22, [1.0f32, 0.85, 0.6]),
        ([0.75, 0.62], 0.18, [0.6, 0.75, 1.0]),
        ([0.5, 0.2], 0.25, [1.0, 1.0, 0.9]),
    ];
    let mut out = Vec::with_capacity((size * size * 4) as usize);
    for j in 0..size {
        for i in 0..size {
            let (x, y) = (
                (i as f32 + 0.5) / size as f32,
                (j as f32 + 0.5) / size as f32,
            );
            let mut c = [0.15f32; 3];
            for (centre, radius, colour) in spots {
                let d2 = (x - centre[0]).powi(2) + (y - centre[1]).powi(2);
                let k = (-d2 / (radius * radius)).exp();
                for m in 0..3 {
                    c[m] += colour[m] * k;
                }
            }
            out.extend_from_slice(&[
                (c[0].min(1.0) * 255.0) as u8,
                (c[1].min(1.0) * 255.0) as u8,
                (c[2].min(1.0) * 255.0) as u8,
                255,
            ]);
        }
    }
    out
}

/// A tileable normal map of an orange's dimples: a jittered grid of small
/// round pits in a height field ([`dimple_field`]), its normals (from
/// central differences, wrapping at the edges) stored as 0.5 + 0.5 n in
/// RGB ([`normal_map`] with strength 1.2).
pub fn dimples(size: u32) -> Vec<u8> {
    normal_map(&dimple_field(size, 1.0), size, 1.2)
}

/// The height field of [`dimples`] with the pits' radii times `radius`,
/// `size`² values row by row (row 0 at t = 0): 0 on the peel, down to
/// about −1 at a pit's centre (a little lower where pits overlap);
/// tileable.
pub fn dimple_field(size: u32, radius: f32) -> Vec<f32> {
    let n = size as usize;
    let cells = 12usize;
    let mut height = vec![0.0f32; n * n];
    let mut seed = 0x9E37_79B9u32;
    let mut rand = move || {
        seed ^= seed << 13;
        seed ^= seed >> 17;
        seed ^= seed << 5;
        (seed as f32) / (u32::MAX as f32)
    };
    let cell = n as f32 / cells as f32;
    let mut pits = Vec::new();
    for cy in 0..cells {
        for cx in 0..cells {
            let x = (cx as f32 + 0.25 + 0.5 * rand()) * cell;
            let y = (cy as f32 + 0.25 + 0.5 * rand()) * cell;
            let r = cell * (0.3 + 0.15 * rand()) * radius;
            pits.push((x, y, r));
        }
    }
    for j in 0..n {
        for i in 0..n {
            let mut h = 0.0;
            for &(x, y, r) in &pits {
                // Distance on the torus of the tile, so the map repeats.
                let wrap = |d: f32| {
                    let d = d.abs();
                    d.min(n as f32 - d)
                };
                let (dx, dy) = (wrap(i as f32 - x), wrap(j as f32 - y));
                let q = (dx * dx + dy * dy) / (r * r);
                if q < 1.0 {
                    h -= (1.0 - q) * (1.0 - q);
                }
            }
            height[j * n + i] = h;
        }
    }
    height
}

/// A tangent-space normal map (RGBA8, RGB = 0.5 + 0.5 n) of a tileable
/// `size`² height field: n ∝ (−k·hx, −k·hy, 1) with hx, hy the
/// differences of the heights one texel either side (wrapping) and k the
/// `strength`. A height map with GL_BUMP_SCALE_PARVO = 2k·(its range of
/// heights)/size and unit tangents perturbs the normal the same way.
pub fn normal_map(height: &[f32], size: u32, strength: f32) -> Vec<u8> {
    let n = size as usize;
    let mut out = Vec::with_capacity(n * n * 4);
    for j in 0..n {
        for i in 0..n {
            let hx = height[j * n + (i + 1) % n] - height[j * n + (i + n - 1) % n];
            let hy = height[((j + 1) % n) * n + i] - height[((j + n - 1) % n) * n + i];
            let v = [-hx * strength, -hy * strength, 1.0];
            let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            let enc = v.map(|c| ((0.5 + 0.5 * c / l) * 255.0).round() as u8);
            out.extend_from_slice(&[enc[0], enc[1], enc[2], 255]);
        }
    }
    out
}

/// A slide for the projector: a white frame around a 4x4 grid of
/// saturated colours, each cell with a white disc, and a red corner mark at
/// (0, 0) so that the image's orientation shows where it lands.
pub fn slide(size: u32) -> Vec<u8> {
    let colors = [
        [230, 40, 40],
        [250, 200, 30],
        [40, 170, 70],
        [40, 90, 230],
        [200, 60, 200],
        [30, 200, 210],
    ];
    let mut out = Vec::with_capacity((size * size * 4) as usize);
    let frame = size / 16;
    let inner = size - 2 * frame;
    for j in 0..size {
        for i in 0..size {
            let c = if i < frame || j < frame || i >= size - frame || j >= size - frame {
                [245, 245, 245]
            } else {
                let (x, y) = (i - frame, j - frame);
                let (cx, cy) = (x * 4 / inner, y * 4 / inner);
                let cell = inner as f32 / 4.0;
                let (u, v) = (
                    x as f32 - (cx as f32 + 0.5) * cell,
                    y as f32 - (cy as f32 + 0.5) * cell,
                );
                if cx == 0 && cy == 0 && (u < 0.0 && v < 0.0) {
                    [255, 0, 0]
                } else if u * u + v * v < (0.22 * cell) * (0.22 * cell) {
                    [250, 250, 250]
                } else {
                    colors[((cx + 4 * cy) % 6) as usize]
                }
            };
            out.extend_from_slice(&[c[0], c[1], c[2], 255]);
        }
    }
    out
}
