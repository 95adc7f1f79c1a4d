//! Depth textures, the texture comparison and polygon offset through the
//! engine: ARB_depth_texture and ARB_shadow (GL 1.5 §3.8.14, the texture
//! comparison functions, EXT_shadow_funcs for the six beyond GL_LEQUAL and
//! GL_GEQUAL), percentage-closer filtering against its closed form, and
//! GL 1.5 §3.5.5 (polygon offset) against its formula.

use parvo::cpu::Isa;
use parvo::framebuffer::Clear;
use parvo::pipeline::{draw, DrawState, Primitive, TexEnv, TexEnvMode, TextureUnit, VertexInput};
use parvo::raster::{CompareFunc, PolygonOffset, MIN_RESOLVABLE_DEPTH};
use parvo::texture::{
    DepthPrecision, DepthTextureMode, MagFilter, MinFilter, ResolvedSampler, ShadowSampler,
    Texture, TextureCompareMode, Wrap,
};
use parvo::Framebuffer;
use std::sync::Arc;

const SIZE: u32 = 16;

const FUNCS: [CompareFunc; 8] = [
    CompareFunc::LessEqual,
    CompareFunc::GreaterEqual,
    CompareFunc::Less,
    CompareFunc::Greater,
    CompareFunc::Equal,
    CompareFunc::NotEqual,
    CompareFunc::Always,
    CompareFunc::Never,
];

const MODES: [DepthTextureMode; 3] = [
    DepthTextureMode::Luminance,
    DepthTextureMode::Intensity,
    DepthTextureMode::Alpha,
];

/// The spec's "r OP D" for each function (ARB_shadow, EXT_shadow_funcs),
/// written out independently of the engine's comparison.
fn spec_compare(func: CompareFunc, r: f32, d: f32) -> bool {
    match func {
        CompareFunc::LessEqual => r <= d,
        CompareFunc::GreaterEqual => r >= d,
        CompareFunc::Less => r < d,
        CompareFunc::Greater => r > d,
        CompareFunc::Equal => r == d,
        CompareFunc::NotEqual => r != d,
        CompareFunc::Always => true,
        CompareFunc::Never => false,
    }
}

/// A depth texture of `w` x `h` texels with the depths `f(i, j)`, 32-bit
/// (the stored values are the f32 given, for values an f32 holds).
fn depth_texture(w: u32, h: u32, f: impl Fn(u32, u32) -> f32) -> Texture {
    let mut tex = Texture::new();
    let d: Vec<f32> = (0..h)
        .flat_map(|j| (0..w).map(move |i| (i, j)))
        .map(|(i, j)| f(i, j))
        .collect();
    tex.upload_depth(0, DepthPrecision::Bits32, w, h, Some(&d))
        .unwrap();
    tex.sampler.min_filter = MinFilter::Nearest;
    tex.sampler.mag_filter = MagFilter::Nearest;
    tex.sampler.wrap_s = Wrap::ClampToEdge;
    tex.sampler.wrap_t = Wrap::ClampToEdge;
    tex
}

/// Draws the window-filling quad with texture coordinates `coord(corner)`
/// (corners bottom left first, counter-clockwise), fragment colour
/// `color`, texture environment `mode`; returns the RGBA8 pixels.
fn render(
    tex: &Texture,
    mode: TexEnvMode,
    color: [f32; 4],
    coord: impl Fn(usize) -> [f32; 4],
    isa: Isa,
) -> Vec<[u8; 4]> {
    let mut fb = Framebuffer::new(SIZE, SIZE).unwrap();
    let mut state = DrawState::new(SIZE as i32, SIZE as i32);
    state.isa = isa;
    state.units[0] = Some(TextureUnit {
        texture: Arc::new(tex.clone()),
        env: TexEnv {
            mode,
            ..TexEnv::default()
        },
    });
    let corners = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]];
    let verts: Vec<VertexInput> = (0..4)
        .map(|k| {
            let mut v = VertexInput {
                position: [corners[k][0], corners[k][1], 0.0, 1.0],
                color,
                ..VertexInput::default()
            };
            v.texcoords[0] = coord(k);
            v
        })
        .collect();
    draw(&mut fb, &state, Primitive::Quads, &verts);
    fb.read_rgba8(0, 0, SIZE, SIZE)
}

fn byte(v: f32) -> u8 {
    (v * 255.0).round() as u8
}

/// GL 1.5 §3.8.14 (texture comparison, table of the eight functions) and
/// the depth texture modes: for a texel of depth D and r exactly D, the
/// next f32 above and the next below, each function gives 1 or 0 as the
/// spec's comparison says, and each GL_DEPTH_TEXTURE_MODE turns it into
/// the texel GL_REPLACE writes: LUMINANCE (v, v, v) with the fragment's
/// alpha, INTENSITY (v, v, v, v), ALPHA the fragment's RGB with v. Half the
/// cases pass r through q = 2 (r/q is then exactly r).
#[test]
fn every_compare_function_and_mode_at_exact_depths() {
    let d = 0.375f32 + 1.0 / 4096.0;
    let tex = depth_texture(1, 1, |_, _| d);
    let stored = tex.level(0).unwrap().depth().unwrap()[0];
    assert_eq!(stored, d);
    let frag = [0.2, 0.4, 0.6, 0.8];
    let fb = frag.map(byte);
    let above = f32::from_bits(d.to_bits() + 1);
    let below = f32::from_bits(d.to_bits() - 1);
    for func in FUNCS {
        for mode in MODES {
            for (k, r) in [d, above, below].into_iter().enumerate() {
                let mut t = tex.clone();
                t.sampler.compare_mode = TextureCompareMode::CompareRToTexture;
                t.sampler.compare_func = func;
                t.sampler.depth_mode = mode;
                let q = if k % 2 == 0 { 1.0 } else { 2.0 };
                let img = render(
                    &t,
                    TexEnvMode::Replace,
                    frag,
                    |_| [0.5 * q, 0.5 * q, r * q, q],
                    Isa::detect(),
                );
                let v = if spec_compare(func, r, d) { 255 } else { 0 };
                let want = match mode {
                    DepthTextureMode::Luminance => [v, v, v, fb[3]],
                    DepthTextureMode::Intensity => [v; 4],
                    DepthTextureMode::Alpha => [fb[0], fb[1], fb[2], v],
                };
                assert!(
                    img.iter().all(|&p| p == want),
                    "{func:?} {mode:?} r {r} (D {d}): {:?}, want {want:?}",
                    img[0]
                );
            }
        }
    }
}

/// GL 1.5 §3.8.14: r is clamped to [0, 1] before the comparison, so a
/// texel of depth 1 passes GL_LEQUAL for any r ≥ 1 and a texel of depth 0
/// passes GL_GEQUAL for any r ≤ 0; GL_MODULATE multiplies the fragment's
/// colour by the result.
#[test]
fn r_is_clamped_and_modulate_scales() {
    for (d, r, func) in [
        (1.0, 7.5, CompareFunc::LessEqual),
        (0.0, -2.0, CompareFunc::GreaterEqual),
        (1.0, 1.0, CompareFunc::Equal),
    ] {
        let mut tex = depth_texture(1, 1, |_, _| d);
        tex.sampler.compare_mode = TextureCompareMode::CompareRToTexture;
        tex.sampler.compare_func = func;
        let img = render(
            &tex,
            TexEnvMode::Modulate,
            [0.2, 0.4, 0.6, 1.0],
            |_| [0.5, 0.5, r, 1.0],
            Isa::detect(),
        );
        assert!(
            img.iter().all(|&p| p == [51, 102, 153, 255]),
            "{d} {r} {func:?}"
        );
    }
}

/// GL 1.5 §3.8.14: without comparison (GL_TEXTURE_COMPARE_MODE GL_NONE)
/// a depth texture gives its depth through the depth texture mode; with
/// comparison a depth texture of every precision compares its quantized
/// depth (ARB_depth_texture: 16 bits round 0.3 to 19661/65535).
#[test]
fn depth_itself_without_compare_and_precisions() {
    let tex = depth_texture(1, 1, |_, _| 0.6);
    for mode in MODES {
        let mut t = tex.clone();
        t.sampler.depth_mode = mode;
        let img = render(
            &t,
            TexEnvMode::Replace,
            [1.0; 4],
            |_| [0.5, 0.5, 0.9, 1.0],
            Isa::detect(),
        );
        let v = byte(0.6);
        let want = match mode {
            DepthTextureMode::Luminance => [v, v, v, 255],
            DepthTextureMode::Intensity => [v; 4],
            DepthTextureMode::Alpha => [255, 255, 255, v],
        };
        assert!(img.iter().all(|&p| p == want), "{mode:?} {:?}", img[0]);
    }
    let q16 = (19661.0f64 / 65535.0) as f32;
    let mut t = Texture::new();
    t.upload_depth(0, DepthPrecision::Bits16, 1, 1, Some(&[0.3]))
        .unwrap();
    assert_eq!(t.level(0).unwrap().depth().unwrap()[0], q16);
    t.sampler.min_filter = MinFilter::Nearest;
    t.sampler.compare_mode = TextureCompareMode::CompareRToTexture;
    t.sampler.compare_func = CompareFunc::Equal;
    for (r, pass) in [(q16, 255), (0.3, 0)] {
        let img = render(
            &t,
            TexEnvMode::Replace,
            [1.0; 4],
            |_| [0.5, 0.5, r, 1.0],
            Isa::detect(),
        );
        assert_eq!(img[0], [pass, pass, pass, 255], "r {r}");
    }
}

/// One axis of GL_LINEAR with GL_CLAMP_TO_EDGE, in f64: the two texels
/// and the weight of the second (GL 1.5 §3.8.8, equation 3.23 with
/// i0 = ⌊u − ½⌋, α = frac(u − ½)).
fn taps(s: f64, size: u32) -> (usize, usize, f64) {
    let u = s * size as f64 - 0.5;
    let i0 = u.floor();
    let a = u - i0;
    let clamp = |i: f64| i.clamp(0.0, size as f64 - 1.0) as usize;
    (clamp(i0), clamp(i0 + 1.0), a)
}

/// The closed form of percentage-closer filtering: the bilinear weights
/// of the four texels whose comparison passes.
fn pcf(depth: &[f32], w: u32, h: u32, s: f64, t: f64, r: f32, func: CompareFunc) -> f64 {
    let (i0, i1, a) = taps(s, w);
    let (j0, j1, b) = taps(t, h);
    let pass = |i: usize, j: usize| spec_compare(func, r, depth[j * w as usize + i]) as u8 as f64;
    (1.0 - a) * (1.0 - b) * pass(i0, j0)
        + a * (1.0 - b) * pass(i1, j0)
        + (1.0 - a) * b * pass(i0, j1)
        + a * b * pass(i1, j1)
}

/// Deterministic pseudo-random numbers in [0, 1).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// ARB_shadow with GL_LINEAR (GL 1.5 §3.8.14, "r may be computed by
/// comparing more than one depth texture value"): the comparison per texel
/// before filtering, combined with the bilinear weights, equals the closed
/// form on a constructed 8x8 depth map at random (s, t, r) for every
/// function, to f32 rounding; GL_NEAREST gives exactly 0 or 1, the nearest
/// texel's result.
#[test]
fn pcf_equals_the_weighted_fraction() {
    let mut rng = Lcg(7);
    let depths: Vec<f32> = (0..64).map(|_| rng.next() as f32).collect();
    let mut tex = depth_texture(8, 8, |i, j| depths[(j * 8 + i) as usize]);
    tex.sampler.compare_mode = TextureCompareMode::CompareRToTexture;
    for func in FUNCS {
        tex.sampler.compare_func = func;
        for linear in [false, true] {
            let f = if linear {
                MagFilter::Linear
            } else {
                MagFilter::Nearest
            };
            tex.sampler.mag_filter = f;
            tex.sampler.min_filter = if linear {
                MinFilter::Linear
            } else {
                MinFilter::Nearest
            };
            let rs = ResolvedSampler::new(&tex, 0.0).unwrap();
            let sh = ShadowSampler::new(&tex).unwrap();
            for _ in 0..2000 {
                let (s, t) = (rng.next() * 1.2 - 0.1, rng.next() * 1.2 - 0.1);
                // r near the depths, sometimes exactly one of them.
                let r = if rng.next() < 0.2 {
                    depths[(rng.next() * 64.0) as usize]
                } else {
                    rng.next() as f32
                };
                let got = sh.sample(&rs, s as f32, t as f32, r, 0.0)[0] as f64;
                let want = if linear {
                    pcf(&depths, 8, 8, s as f32 as f64, t as f32 as f64, r, func)
                } else {
                    let i = ((s as f32 as f64 * 8.0).floor().clamp(0.0, 7.0)) as usize;
                    let j = ((t as f32 as f64 * 8.0).floor().clamp(0.0, 7.0)) as usize;
                    spec_compare(func, r, depths[j * 8 + i]) as u8 as f64
                };
                assert!(
                    (got - want).abs() < 1e-6,
                    "{func:?} linear {linear} s {s} t {t} r {r}: {got} vs {want}"
                );
            }
        }
    }
}

/// PCF through a whole draw: a quad magnifying a 4x4 depth map over a
/// 16x16 window (s = (x + ½)/16 exactly, a constant r) gives the closed
/// form's weighted fraction at every pixel, to one 8-bit step, and the
/// same bytes on every instruction set.
#[test]
fn pcf_through_a_draw() {
    let depths: [f32; 16] = [
        0.1, 0.9, 0.3, 0.7, 0.6, 0.2, 0.8, 0.4, 0.5, 0.5, 0.1, 0.9, 0.0, 1.0, 0.45, 0.55,
    ];
    let mut tex = depth_texture(4, 4, |i, j| depths[(j * 4 + i) as usize]);
    tex.sampler.mag_filter = MagFilter::Linear;
    tex.sampler.min_filter = MinFilter::Linear;
    tex.sampler.compare_mode = TextureCompareMode::CompareRToTexture;
    let st = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    let r = 0.5f32;
    let base = render(
        &tex,
        TexEnvMode::Replace,
        [1.0; 4],
        |k| [st[k][0], st[k][1], r, 1.0],
        Isa::Baseline,
    );
    for y in 0..SIZE {
        for x in 0..SIZE {
            let (s, t) = ((x as f64 + 0.5) / 16.0, (y as f64 + 0.5) / 16.0);
            let want = pcf(&depths, 4, 4, s, t, r, CompareFunc::LessEqual) * 255.0;
            let got = base[(y * SIZE + x) as usize][0] as f64;
            assert!((got - want).abs() <= 1.0, "({x}, {y}): {got} vs {want}");
        }
    }
    // Fractions strictly between 0 and 1 occur: this is filtering.
    assert!(base.iter().any(|p| p[0] > 10 && p[0] < 245));
    for isa in [Isa::Avx2, Isa::Avx512] {
        if isa.is_supported() {
            let got = render(
                &tex,
                TexEnvMode::Replace,
                [1.0; 4],
                |k| [st[k][0], st[k][1], r, 1.0],
                isa,
            );
            assert_eq!(got, base, "{isa:?}");
        }
    }
}

/// ARB_shadow with a mipmap filter (GL 1.5 §3.8.9 with §3.8.14): the
/// comparison is made on each level, and GL_LINEAR_MIPMAP_LINEAR blends
/// the two levels' PCF results by frac(λ); GL_NEAREST_MIPMAP_NEAREST
/// compares one level's nearest texel.
#[test]
fn mipmapped_compare_on_each_level() {
    let mut tex = Texture::new();
    let l0: Vec<f32> = (0..16).map(|k| (k as f32) / 16.0).collect();
    tex.upload_depth(0, DepthPrecision::Bits32, 4, 4, Some(&l0))
        .unwrap();
    tex.upload_depth(1, DepthPrecision::Bits32, 2, 2, Some(&[0.2, 0.9, 0.9, 0.2]))
        .unwrap();
    tex.upload_depth(2, DepthPrecision::Bits32, 1, 1, Some(&[0.6]))
        .unwrap();
    tex.sampler.compare_mode = TextureCompareMode::CompareRToTexture;
    tex.sampler.wrap_s = Wrap::ClampToEdge;
    tex.sampler.wrap_t = Wrap::ClampToEdge;
    tex.sampler.mag_filter = MagFilter::Linear;
    tex.sampler.min_filter = MinFilter::LinearMipmapLinear;
    assert!(tex.is_complete());
    let (s, t, r) = (0.4f32, 0.3f32, 0.5f32);
    let l1 = [0.2, 0.9, 0.9, 0.2];
    let rs = ResolvedSampler::new(&tex, 0.0).unwrap();
    let sh = ShadowSampler::new(&tex).unwrap();
    for lambda in [0.25f32, 0.5, 1.75] {
        let got = sh.sample(&rs, s, t, r, lambda)[0] as f64;
        let f = CompareFunc::LessEqual;
        let (p0, p1) = (
            pcf(&l0, 4, 4, s as f64, t as f64, r, f),
            pcf(&l1, 2, 2, s as f64, t as f64, r, f),
        );
        let p2 = spec_compare(f, r, 0.6) as u8 as f64;
        let (a, b, w) = match lambda {
            l if l < 1.0 => (p0, p1, l as f64),
            l => (p1, p2, l as f64 - 1.0),
        };
        let want = (1.0 - w) * a + w * b;
        assert!((got - want).abs() < 1e-6, "λ {lambda}: {got} vs {want}");
    }
    tex.sampler.min_filter = MinFilter::NearestMipmapNearest;
    let rs = ResolvedSampler::new(&tex, 0.0).unwrap();
    let sh = ShadowSampler::new(&tex).unwrap();
    // λ = 1.2 takes level 1, whose texel at (0.4, 0.3) is (0, 0): 0.2.
    assert_eq!(sh.sample(&rs, s, t, 0.1, 1.2)[0], 1.0);
    assert_eq!(sh.sample(&rs, s, t, 0.3, 1.2)[0], 0.0);
    // λ = 2 takes level 2: 0.6.
    assert_eq!(sh.sample(&rs, s, t, 0.55, 2.0)[0], 1.0);
    assert_eq!(sh.sample(&rs, s, t, 0.65, 2.0)[0], 0.0);
}

/// Draws one triangle with window-space depth varying over it (depth
/// test GL_ALWAYS, depth written) and returns the depth buffer.
fn tilted_depths(offset: Option<PolygonOffset>, z: [f32; 3]) -> Framebuffer {
    let mut fb = Framebuffer::new(SIZE, SIZE).unwrap();
    let mut state = DrawState::new(SIZE as i32, SIZE as i32);
    state.depth_test = Some(CompareFunc::Always);
    state.polygon_offset = offset;
    let pos = [[-0.9, -0.8], [0.95, -0.6], [-0.3, 0.9]];
    let verts: Vec<VertexInput> = (0..3)
        .map(|k| VertexInput {
            position: [pos[k][0], pos[k][1], z[k], 1.0],
            ..VertexInput::default()
        })
        .collect();
    draw(&mut fb, &state, Primitive::Triangles, &verts);
    fb
}

/// GL 1.5 §3.5.5: with GL_POLYGON_OFFSET_FILL every fragment's depth moves
/// by o = m · factor + r · units, m = max(|∂z/∂x|, |∂z/∂y|) of the
/// triangle's window depth, r = 2^-24 (parvo's minimum resolvable
/// difference for its f32 depth buffer, GL_DEPTH_BITS 24); the read-back
/// depths differ from the unoffset ones by o (to f32 rounding), and the
/// result is clamped to [0, 1].
#[test]
fn polygon_offset_matches_its_formula() {
    let z = [-0.6f32, 0.3, 0.8];
    // Window positions and depths in f64 (viewport 16x16, depth range
    // [0, 1]), and the plane's slopes.
    let pos = [[-0.9, -0.8], [0.95, -0.6], [-0.3, 0.9]];
    let win: Vec<[f64; 3]> = (0..3)
        .map(|k| {
            [
                (pos[k][0] + 1.0) * 8.0,
                (pos[k][1] + 1.0) * 8.0,
                (z[k] as f64 + 1.0) * 0.5,
            ]
        })
        .collect();
    let (d1, d2) = (
        [
            win[1][0] - win[0][0],
            win[1][1] - win[0][1],
            win[1][2] - win[0][2],
        ],
        [
            win[2][0] - win[0][0],
            win[2][1] - win[0][1],
            win[2][2] - win[0][2],
        ],
    );
    let det = d1[0] * d2[1] - d2[0] * d1[1];
    let dzdx = (d1[2] * d2[1] - d2[2] * d1[1]) / det;
    let dzdy = (d2[2] * d1[0] - d1[2] * d2[0]) / det;
    let m = dzdx.abs().max(dzdy.abs());
    assert!(m > 0.02, "the triangle is tilted: m = {m}");
    let plain = tilted_depths(None, z);
    let mut covered = 0;
    for (factor, units) in [(1.0f32, 1.0f32), (2.5, -4.0), (-1.0, 1000.0), (0.0, 3.0)] {
        let o = m * factor as f64 + units as f64 * MIN_RESOLVABLE_DEPTH;
        let fb = tilted_depths(Some(PolygonOffset { factor, units }), z);
        for y in 0..SIZE {
            for x in 0..SIZE {
                let (a, b) = (plain.depth_at(x, y), fb.depth_at(x, y));
                if a == 1.0 && b == 1.0 {
                    continue; // not covered (the clear depth)
                }
                covered += 1;
                // The plane at the pixel centre, in f64, plus o.
                let (px, py) = (x as f64 + 0.5 - win[0][0], y as f64 + 0.5 - win[0][1]);
                let want = (win[0][2] + dzdx * px + dzdy * py + o).clamp(0.0, 1.0);
                assert!(
                    (b as f64 - want).abs() < 4e-7,
                    "({x}, {y}) factor {factor} units {units}: {b} vs {want}"
                );
                assert!(
                    ((b as f64 - a as f64) - o).abs() < 4e-7,
                    "({x}, {y}): moved {} not {o}",
                    b - a
                );
            }
        }
    }
    assert!(covered > 100);
    // Clamped to [0, 1]: a large offset either way.
    for (units, want) in [(1e9f32, 1.0f32), (-1e9, 0.0)] {
        let fb = tilted_depths(Some(PolygonOffset { factor: 0.0, units }), z);
        let plain_covered = |x, y| plain.depth_at(x, y) != 1.0;
        for y in 0..SIZE {
            for x in 0..SIZE {
                if plain_covered(x, y) {
                    assert_eq!(fb.depth_at(x, y), want, "({x}, {y}) units {units}");
                }
            }
        }
    }
}

/// GL 1.5 §3.5.5 with the depth test: a coplanar second triangle drawn
/// with GL_LESS fails everywhere without offset and passes everywhere
/// with glPolygonOffset(-1, -1) (pulled towards the viewer).
#[test]
fn offset_resolves_coplanar_triangles() {
    let z = [-0.6f32, 0.3, 0.8];
    let pos = [[-0.9, -0.8], [0.95, -0.6], [-0.3, 0.9]];
    for (offset, want) in [
        (None, [255, 255, 255, 255]),
        (
            Some(PolygonOffset {
                factor: -1.0,
                units: -1.0,
            }),
            [255, 0, 0, 255],
        ),
    ] {
        let mut fb = Framebuffer::new(SIZE, SIZE).unwrap();
        fb.clear(&Clear {
            color: None,
            color_mask: [true; 4],
            depth: Some(1.0),
            scissor: None,
        });
        let mut state = DrawState::new(SIZE as i32, SIZE as i32);
        state.depth_test = Some(CompareFunc::Less);
        let tri = |color: [f32; 4]| -> Vec<VertexInput> {
            (0..3)
                .map(|k| VertexInput {
                    position: [pos[k][0], pos[k][1], z[k], 1.0],
                    color,
                    ..VertexInput::default()
                })
                .collect()
        };
        draw(&mut fb, &state, Primitive::Triangles, &tri([1.0; 4]));
        state.polygon_offset = offset;
        draw(
            &mut fb,
            &state,
            Primitive::Triangles,
            &tri([1.0, 0.0, 0.0, 1.0]),
        );
        let img = fb.read_rgba8(0, 0, SIZE, SIZE);
        let inside: Vec<_> = img.iter().filter(|p| p[3] != 0).collect();
        assert!(inside.len() > 80, "{}", inside.len());
        assert!(inside.iter().all(|&&p| p == want), "{offset:?}");
    }
}

/// The rules of docs/ARCHITECTURE.md for the depth path: a receding,
/// mipmapped depth texture under every filter with comparison on and off,
/// with q reaching 0 and going negative (s/q, t/q, r/q ±∞ and NaN) and
/// coordinates of 1e30, gives the same bytes on every instruction set and
/// never panics (GL 1.5 §3.8.8–3.8.9 with §3.8.14).
#[test]
fn depth_path_is_the_same_on_every_instruction_set() {
    let mut tex = Texture::new();
    let mut side = 16u32;
    let mut level = 0;
    while side >= 1 {
        let d: Vec<f32> = (0..side * side)
            .map(|k| ((k * 7 + level * 3) % 11) as f32 / 10.0)
            .collect();
        tex.upload_depth(level as usize, DepthPrecision::Bits16, side, side, Some(&d))
            .unwrap();
        side /= 2;
        level += 1;
    }
    for (min, mag) in [
        (MinFilter::Nearest, MagFilter::Nearest),
        (MinFilter::Linear, MagFilter::Linear),
        (MinFilter::NearestMipmapNearest, MagFilter::Nearest),
        (MinFilter::LinearMipmapNearest, MagFilter::Linear),
        (MinFilter::NearestMipmapLinear, MagFilter::Linear),
        (MinFilter::LinearMipmapLinear, MagFilter::Linear),
    ] {
        for (compare, wrap) in [
            (TextureCompareMode::None, Wrap::Repeat),
            (TextureCompareMode::CompareRToTexture, Wrap::ClampToBorder),
            (TextureCompareMode::CompareRToTexture, Wrap::MirroredRepeat),
        ] {
            for q_top in [0.05f32, 0.0, -0.5] {
                let mut t = tex.clone();
                t.sampler.min_filter = min;
                t.sampler.mag_filter = mag;
                t.sampler.wrap_s = wrap;
                t.sampler.wrap_t = wrap;
                t.sampler.compare_mode = compare;
                t.sampler.border_color = [0.5; 4];
                assert!(t.is_complete());
                let st = [[0.0, 0.0], [3.0, 0.0], [3.0, 12.0], [1e30, 12.0]];
                let coord = |k: usize| {
                    let q = if k >= 2 { q_top } else { 1.0 };
                    [st[k][0] * q, st[k][1] * q, (0.2 + 0.2 * k as f32) * q, q]
                };
                let base = render(&t, TexEnvMode::Modulate, [1.0; 4], coord, Isa::Baseline);
                for isa in [Isa::Avx2, Isa::Avx512] {
                    if isa.is_supported() {
                        let got = render(&t, TexEnvMode::Modulate, [1.0; 4], coord, isa);
                        assert!(
                            got == base,
                            "{min:?} {compare:?} {wrap:?} q {q_top} {isa:?}"
                        );
                    }
                }
            }
        }
    }
}
