//! The procedural textures of the bump-mapping pictures: the orange's
//! dimples as a height map, its peel's colour, and a brick wall's heights
//! (all tileable, RGBA8 rows with row 0 at t = 0).

use crate::textures;

/// The dimples of [`textures::dimples`] (their radii times `radius`) as
/// a height map (L = R = G = B, A = 1): the field scaled to [0, 1] (1 on
/// the peel, 0 at the deepest pit), and the range of the field it spans.
/// With unit tangents, GL_BUMP_SCALE_PARVO = 2·k·range/size tilts the
/// normal as the normal map of strength k does
/// ([`textures::normal_map`]).
pub fn dimple_heights(size: u32, radius: f32) -> (Vec<u8>, f32) {
    let field = textures::dimple_field(size, radius);
    let low = field.iter().copied().fold(0.0f32, f32::min);
    let range = -low;
    let rgba = field
        .iter()
        .flat_map(|&h| {
            let l = (((h - low) / range) * 255.0).round() as u8;
            [l, l, l, 255]
        })
        .collect();
    (rgba, range)
}

/// A tileable smooth noise in [−1, 1] at texel (i, j) of a `size`² tile:
/// a few waves of whole numbers of periods per tile.
fn waves(i: u32, j: u32, size: u32, seed: u32) -> f32 {
    let (x, y) = (i as f32 / size as f32, j as f32 / size as f32);
    let mut v = 0.0;
    let mut total = 0.0;
    for k in 0..6u32 {
        let h = seed.wrapping_mul(2_654_435_761).wrapping_add(k * 40_503);
        // Both frequencies non-zero: no wave runs along a row or a column
        // of tiles, where its repeats would line up into stripes.
        let fx = (h % 4) as f32 + 2.0;
        let fy = [-3.0, -2.0, -1.0, 1.0, 2.0, 3.0][((h / 4) % 6) as usize];
        let phase = (h % 1000) as f32 / 1000.0 * std::f32::consts::TAU;
        let amp = 1.0 / (1.0 + k as f32);
        v += amp * (std::f32::consts::TAU * (fx * x + fy * y) + phase).sin();
        total += amp;
    }
    v / total
}

/// A tileable value noise in [−1, 1] at texel (i, j) of a `size`² tile:
/// random values on a `cells`² lattice (wrapping), blended with
/// smoothstep weights.
fn value_noise(i: u32, j: u32, size: u32, cells: u32, seed: u32) -> f32 {
    let at = |x: u32, y: u32| grain((x % cells).wrapping_add(seed), (y % cells) ^ seed);
    let (fx, fy) = (
        (i as f32 + 0.5) * cells as f32 / size as f32,
        (j as f32 + 0.5) * cells as f32 / size as f32,
    );
    let (x0, y0) = (fx.floor(), fy.floor());
    let smooth = |t: f32| t * t * (3.0 - 2.0 * t);
    let (wx, wy) = (smooth(fx - x0), smooth(fy - y0));
    let (x0, y0) = (x0 as u32, y0 as u32);
    let top = at(x0, y0) * (1.0 - wx) + at(x0 + 1, y0) * wx;
    let bottom = at(x0, y0 + 1) * (1.0 - wx) + at(x0 + 1, y0 + 1) * wx;
    top * (1.0 - wy) + bottom * wy
}

/// Per-texel grain in [−1, 1].
fn grain(i: u32, j: u32) -> f32 {
    let mut h = i.wrapping_mul(374_761_393) ^ j.wrapping_mul(668_265_263);
    h = (h ^ (h >> 13)).wrapping_mul(1_274_126_177);
    ((h ^ (h >> 16)) & 0xFFFF) as f32 / 32767.5 - 1.0
}

/// The colour of orange peel, tile by tile with [`dimple_heights`] of the
/// same size and `radius`: a deep orange mottled towards yellow and red, with a fine
/// grain, and the oil glands at the pits' centres a little darker and
/// redder (so that the unbumped peel already shows them, flat).
pub fn orange_peel(size: u32, radius: f32) -> Vec<u8> {
    let field = textures::dimple_field(size, radius);
    let mut out = Vec::with_capacity((size * size * 4) as usize);
    for j in 0..size {
        for i in 0..size {
            let m = waves(i, j, size, 7);
            let g = grain(i, j);
            let pit = (-field[(j * size + i) as usize]).min(1.0);
            let base = [1.0f32, 0.52, 0.07];
            let c = [
                base[0] - 0.05 * pit + 0.02 * g,
                base[1] + 0.035 * m - 0.10 * pit + 0.02 * g,
                base[2] + 0.02 * m - 0.03 * pit,
            ];
            let c = c.map(|x| (x.clamp(0.0, 1.0) * 255.0).round() as u8);
            out.extend_from_slice(&[c[0], c[1], c[2], 255]);
        }
    }
    out
}

/// The heights of [`textures::bricks`] (4 courses of 2 bricks per tile,
/// running bond, 3 texels of mortar): the bricks' faces at about 1 with a
/// little roughness, bevelled over 4 texels down into the mortar at 0.15;
/// as a height field (values in [0, 1]) and as an RGBA8 height map.
pub fn brick_heights(size: u32) -> (Vec<f32>, Vec<u8>) {
    let course = size / 4;
    let brick = size / 2;
    let mut field = Vec::with_capacity((size * size) as usize);
    for j in 0..size {
        let row = j / course;
        let offset = if row % 2 == 1 { brick / 2 } else { 0 };
        for i in 0..size {
            let x = (i + offset) % size;
            let (bx, by) = ((x % brick) as f32, (j % course) as f32);
            // Distance into the brick from the mortar around it (the
            // mortar is texels 0..3 of each brick cell).
            let dx = (bx - 2.5).min(brick as f32 - 0.5 - bx);
            let dy = (by - 2.5).min(course as f32 - 0.5 - by);
            let d = dx.min(dy);
            let bevel = (d / 4.0).clamp(0.0, 1.0);
            let smooth = bevel * bevel * (3.0 - 2.0 * bevel);
            let rough = 0.05 * value_noise(i, j, size, 32, 11) + 0.01 * grain(i, j);
            let h = if d <= 0.0 {
                0.15 + 0.02 * grain(i, j)
            } else {
                0.15 + 0.8 * smooth + rough * smooth
            };
            field.push(h.clamp(0.0, 1.0));
        }
    }
    let rgba = field
        .iter()
        .flat_map(|&h| {
            let l = (h * 255.0).round() as u8;
            [l, l, l, 255]
        })
        .collect();
    (field, rgba)
}
