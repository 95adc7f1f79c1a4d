//! Bump mapping (the parvo extension GL_BUMP_PARVO, `pipeline/bump.rs`)
//! against closed forms: Blinn's perturbed normal ("Simulation of wrinkled
//! surfaces", SIGGRAPH 1978, N' = N + (B_u (N × P_v) − B_v (N × P_u)) / |N|)
//! for height maps of known slope, the tangent-space frame for normal
//! maps, both lit with GL 1.5 §2.14.1's equation computed here in f64;
//! the agreement with GL's own way, DOT3 with GL_COMBINE
//! (ARB_texture_env_dot3, GL 1.5 §3.13.2 table 3.24); the unit's place in
//! the texture environments (§3.8.15: later units texture the lit colour);
//! one image for every instruction set and thread count; and bad normals
//! and tangents.

mod common;

use common::Rng;
use glam::Mat4;
use parvo::cpu::Isa;
use parvo::pipeline::{
    draw, Bump, BumpMap, ColorControl, CombineRgb, CombineSource, DrawState, Light, Lighting,
    Material, NormalMode, Primitive, RgbOperand, ShadeModel, TexEnv, TexEnvMode, TextureUnit,
    VertexInput,
};
use parvo::texture::{BaseFormat, MagFilter, MinFilter, Texture, Wrap};
use parvo::Framebuffer;
use std::sync::Arc;

type V3 = [f64; 3];

const SIZE: u32 = 64;

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn norm(a: V3) -> V3 {
    let l = dot(a, a).sqrt();
    [a[0] / l, a[1] / l, a[2] / l]
}

/// The lit colour of eye-space unit normal `n` under `l`'s directional
/// lights (infinite viewer, single colour, no colour material): GL 1.5
/// §2.14.1, clamped.
fn lit(l: &Lighting, n: V3) -> [f64; 4] {
    let m = l.front;
    let f = |c: [f32; 4]| c.map(f64::from);
    let (e, a, d, s) = (f(m.emission), f(m.ambient), f(m.diffuse), f(m.specular));
    let acs = f(l.model.ambient);
    let mut c = [0.0; 4];
    for k in 0..3 {
        c[k] = e[k] + a[k] * acs[k];
    }
    for light in l.lights.iter().flatten() {
        let p = f(light.position);
        assert_eq!(p[3], 0.0, "directional lights only");
        let vp = norm([p[0], p[1], p[2]]);
        let h = norm([vp[0], vp[1], vp[2] + 1.0]);
        let ndotvp = dot(n, vp).max(0.0);
        let spec = if ndotvp > 0.0 {
            dot(n, h).max(0.0).powf(m.shininess as f64)
        } else {
            0.0
        };
        let (la, ld, ls) = (f(light.ambient), f(light.diffuse), f(light.specular));
        for k in 0..3 {
            c[k] += a[k] * la[k] + ndotvp * d[k] * ld[k] + spec * s[k] * ls[k];
        }
    }
    c[3] = d[3];
    c.map(|x| x.clamp(0.0, 1.0))
}

fn level(c: f64) -> i32 {
    (c * 255.0).round() as i32
}

/// A directional light from `dir` with a diffuse and a specular part, a
/// material with both: the colour moves with every degree of the normal.
fn lighting(dir: [f32; 3]) -> Lighting {
    let mut l = Lighting::default();
    let mut light = Light::initial(0);
    light.position = [dir[0], dir[1], dir[2], 0.0];
    light.diffuse = [0.8, 0.7, 0.6, 1.0];
    light.specular = [0.4, 0.4, 0.4, 1.0];
    l.lights[0] = Some(light);
    l.front = Material {
        ambient: [0.2, 0.2, 0.2, 1.0],
        diffuse: [0.9, 0.8, 0.7, 1.0],
        specular: [0.6, 0.6, 0.6, 1.0],
        emission: [0.0, 0.0, 0.0, 1.0],
        shininess: 6.0,
    };
    l
}

/// A `w` x `h` texture from per-texel RGBA, with `filter` for both
/// minification and magnification, clamped to the edge.
fn texture(w: u32, h: u32, texel: impl Fn(u32, u32) -> [f32; 4], filter: MinFilter) -> Texture {
    let px: Vec<[f32; 4]> = (0..h)
        .flat_map(|j| (0..w).map(move |i| (i, j)))
        .map(|(i, j)| texel(i, j))
        .collect();
    let mut tex = Texture::new();
    tex.upload(0, BaseFormat::Rgba, w, h, Some(&px)).unwrap();
    tex.sampler.min_filter = filter;
    tex.sampler.mag_filter = if filter == MinFilter::Nearest {
        MagFilter::Nearest
    } else {
        MagFilter::Linear
    };
    tex.sampler.wrap_s = Wrap::ClampToEdge;
    tex.sampler.wrap_t = Wrap::ClampToEdge;
    tex
}

fn bump_unit(tex: Texture, map: BumpMap, scale: f32) -> TextureUnit {
    TextureUnit {
        texture: Arc::new(tex),
        env: TexEnv {
            mode: TexEnvMode::Bump,
            bump: Bump { map, scale },
            ..TexEnv::default()
        },
    }
}

fn state(l: Lighting, units: Vec<TextureUnit>) -> DrawState {
    let mut s = DrawState::new(SIZE as i32, SIZE as i32);
    s.lighting = Some(l);
    for (k, u) in units.into_iter().enumerate() {
        s.units[k] = Some(u);
    }
    s
}

/// The window-filling quad z = 0 facing +z, (s, t) = ((x + 1)/2, (y + 1)/2)
/// on every unit, with `tangent` and `normal` at every vertex.
fn plane(tangent: [f32; 4], normal: [f32; 3]) -> Vec<VertexInput> {
    [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]
        .map(|[x, y]| VertexInput {
            position: [x, y, 0.0, 1.0],
            normal,
            tangent,
            texcoords: [[(x + 1.0) / 2.0, (y + 1.0) / 2.0, 0.0, 1.0]; parvo::MAX_TEXTURE_UNITS],
            ..VertexInput::default()
        })
        .to_vec()
}

fn render(s: &DrawState, prim: Primitive, verts: &[VertexInput]) -> Vec<[u8; 4]> {
    let mut fb = Framebuffer::new(SIZE, SIZE).unwrap();
    draw(&mut fb, s, prim, verts);
    fb.read_rgba8(0, 0, SIZE, SIZE)
}

fn pixel(img: &[[u8; 4]], x: u32, y: u32) -> [u8; 4] {
    img[(y * SIZE + x) as usize]
}

/// Texels per side of the ramps, and the ramp's step per texel: 16 levels,
/// so that every texel is exact in 8 bits and h = (16/255)(W·s − ½)
/// between the first and the last texel centres.
const W: u32 = 16;
const STEP: f64 = 16.0 / 255.0;

/// Blinn 1978 on a plane: a height map with a constant slope,
/// h(s, t) = k·s (or k·t) with k = 16·16/255 per unit of s, tilts the
/// shading normal by the closed-form angle θ = atan(k·scale·r), where r,
/// the texture-to-object ratio, is 1/|tangent| (units of s per object
/// unit: 1 for a unit tangent, ½ for the quad's own ∂P/∂s = (2, 0, 0)),
/// towards −T̂ for a slope along s and −B̂ along t (B̂ = w·N̂ × T̂, so a
/// mirrored frame flips the t tilt). Every pixel whose ±½-texel
/// neighbours stay on the ramp is lit as GL 1.5 §2.14.1 lights the tilted
/// normal, within one level.
#[test]
fn height_slope_tilts_the_normal_by_the_closed_form_angle() {
    let k = STEP * W as f64;
    let ramp_s = texture(W, W, |i, _| [(16 * i) as f32 / 255.0; 4], MinFilter::Linear);
    let ramp_t = texture(W, W, |_, j| [(16 * j) as f32 / 255.0; 4], MinFilter::Linear);
    let mut checked = 0;
    for (along_t, ramp) in [(false, &ramp_s), (true, &ramp_t)] {
        for tangent in [
            [1.0, 0.0, 0.0, 1.0],
            [2.0, 0.0, 0.0, 1.0],
            [0.5, 0.0, 0.0, -1.0],
        ] {
            for scale in [0.3f32, 1.0, -0.7] {
                for dir in [[0.6, 0.0, 0.8], [-0.5, 0.3, 0.8], [0.1, -0.7, 0.6]] {
                    let l = lighting(dir);
                    let s = state(
                        l.clone(),
                        vec![bump_unit(ramp.clone(), BumpMap::Height, scale)],
                    );
                    let img = render(&s, Primitive::Quads, &plane(tangent, [0.0, 0.0, 1.0]));
                    // tan θ = k·scale·r; the tilt is towards −T̂ (x) or −B̂
                    // (w·y).
                    let r = 1.0 / tangent[0] as f64;
                    let tan = k * scale as f64 * r;
                    let n = if along_t {
                        norm([0.0, -tan * tangent[3] as f64, 1.0])
                    } else {
                        norm([-tan, 0.0, 1.0])
                    };
                    let angle = n[2].acos();
                    assert!((angle - tan.abs().atan()).abs() < 1e-12);
                    let want = lit(&l, n).map(level);
                    for y in 4..60 {
                        for x in 4..60 {
                            let got = pixel(&img, x, y);
                            for c in 0..4 {
                                assert!(
                                    (got[c] as i32 - want[c]).abs() <= 1,
                                    "t {along_t} tangent {tangent:?} scale {scale} light \
                                     {dir:?} at ({x}, {y}): {got:?}, want {want:?}"
                                );
                            }
                            checked += 1;
                        }
                    }
                }
            }
        }
    }
    assert_eq!(checked, 54 * 56 * 56);
}

/// Blinn's tilt is not a constant: the slope's sign and size show. A
/// height map h = k·s lit from +x darkens (the normal leans away), from
/// −x brightens, and a bigger scale darkens more (GL 1.5 §2.14.1's n·VP).
#[test]
fn the_tilt_follows_the_slope() {
    let ramp = texture(W, W, |i, _| [(16 * i) as f32 / 255.0; 4], MinFilter::Linear);
    let flat = |dir| {
        let s = state(lighting(dir), vec![]);
        pixel(
            &render(
                &s,
                Primitive::Quads,
                &plane([1.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0]),
            ),
            32,
            32,
        )[0]
    };
    let bumped = |dir, scale| {
        let s = state(
            lighting(dir),
            vec![bump_unit(ramp.clone(), BumpMap::Height, scale)],
        );
        pixel(
            &render(
                &s,
                Primitive::Quads,
                &plane([1.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0]),
            ),
            32,
            32,
        )[0]
    };
    let right = [0.8, 0.0, 0.6];
    let left = [-0.8, 0.0, 0.6];
    assert!(bumped(right, 0.2) < flat(right));
    assert!(bumped(right, 0.4) < bumped(right, 0.2));
    assert!(bumped(left, 0.2) > flat(left));
}

/// A tangent-space normal map of one constant normal n (RGB = ½ + ½ n,
/// 8 bits) gives, at every pixel, the lighting of the decoded normal in
/// the frame (T̂, B̂, N̂): GL 1.5 §2.14.1 in f64 within one level, and the
/// very bytes of per-pixel lighting of that normal given as the vertex
/// normal (the same equation on the same f32 normal). Rotated frames
/// (the tangent along y, the normal along x) and the mirrored frame too.
#[test]
fn tangent_normal_map_gives_the_lighting_of_its_normal() {
    let normals = [[0.3, -0.4, 0.866], [-0.6, 0.1, 0.79], [0.0, 0.0, 1.0]];
    for n in normals {
        let n = norm(n);
        let rgb = n.map(|c| ((0.5 + 0.5 * c) * 255.0).round() / 255.0);
        let tex = texture(
            4,
            4,
            |_, _| [rgb[0] as f32, rgb[1] as f32, rgb[2] as f32, 1.0],
            MinFilter::Linear,
        );
        let m = rgb.map(|c| 2.0 * c - 1.0);
        for w in [1.0f32, -1.0] {
            let l = lighting([0.3, 0.5, 0.8]);
            let s = state(
                l.clone(),
                vec![bump_unit(tex.clone(), BumpMap::TangentNormal, 1.0)],
            );
            let img = render(
                &s,
                Primitive::Quads,
                &plane([1.0, 0.0, 0.0, w], [0.0, 0.0, 1.0]),
            );
            // T̂ = x, B̂ = w·y, N̂ = z.
            let eye = norm([m[0], w as f64 * m[1], m[2]]);
            let want = lit(&l, eye).map(level);
            // The same normal as the vertex normal, lit per pixel.
            let mut l2 = l.clone();
            l2.per_pixel = true;
            let mut plain = state(l2, vec![]);
            plain.normal_mode = NormalMode::AsGiven;
            let eye32 = [eye[0] as f32, eye[1] as f32, eye[2] as f32];
            let reference = render(
                &plain,
                Primitive::Quads,
                &plane([1.0, 0.0, 0.0, 1.0], eye32),
            );
            for y in 0..SIZE {
                for x in 0..SIZE {
                    let got = pixel(&img, x, y);
                    for c in 0..4 {
                        assert!(
                            (got[c] as i32 - want[c]).abs() <= 1,
                            "{n:?} {w}: {got:?} {want:?}"
                        );
                    }
                    let r = pixel(&reference, x, y);
                    for c in 0..4 {
                        assert!((got[c] as i32 - r[c] as i32).abs() <= 1, "{got:?} {r:?}");
                    }
                }
            }
        }
    }
    // A rotated frame: the surface's normal along +x (the quad seen edge
    // on is not drawn, so only the vertex frame turns): T = y, N = x, and
    // w = 1 gives B̂ = N̂ × T̂ = z. The map's normal (0.6, 0, 0.8) is then
    // 0.6 y + 0.8 x in eye space.
    let n = [0.6, 0.0, 0.8];
    let rgb = n.map(|c: f64| ((0.5 + 0.5 * c) * 255.0).round() / 255.0);
    let m = rgb.map(|c| 2.0 * c - 1.0);
    let tex = texture(
        2,
        2,
        |_, _| [rgb[0] as f32, rgb[1] as f32, rgb[2] as f32, 1.0],
        MinFilter::Nearest,
    );
    let l = lighting([0.2, 0.9, 0.4]);
    let s = state(l.clone(), vec![bump_unit(tex, BumpMap::TangentNormal, 1.0)]);
    let img = render(
        &s,
        Primitive::Quads,
        &plane([0.0, 1.0, 0.0, 1.0], [1.0, 0.0, 0.0]),
    );
    let want = lit(&l, norm([m[2], m[0], m[1]])).map(level);
    let got = pixel(&img, 20, 40);
    for c in 0..4 {
        assert!((got[c] as i32 - want[c]).abs() <= 1, "{got:?} {want:?}");
    }
}

/// GL's way and the extension's agree: on a flat quad under a constant
/// directional light, DOT3_RGB (ARB_texture_env_dot3, GL 1.5 table 3.24:
/// 4·Σ(A − ½)(B − ½) of the normal-map texel and the light vector
/// ½ + ½L in the primary colour) and the per-pixel normal-map path
/// (N̂' = the decoded texel, normalized, lit with a diffuse light of 1
/// and nothing else) differ by no more than the 8-bit quantization of
/// the normal map (the DOT3 path does not renormalize it) and of the
/// colour: 2 levels, over a map of random normals.
#[test]
fn normal_map_agrees_with_dot3() {
    let mut rng = Rng(5);
    let mut texels = Vec::new();
    for _ in 0..64 {
        let n = norm([
            rng.range(-0.7, 0.7),
            rng.range(-0.7, 0.7),
            rng.range(0.4, 1.0),
        ]);
        texels.push(n.map(|c| (((0.5 + 0.5 * c) * 255.0).round() / 255.0) as f32));
    }
    let tex = texture(
        8,
        8,
        |i, j| {
            let t = texels[(j * 8 + i) as usize];
            [t[0], t[1], t[2], 1.0]
        },
        MinFilter::Nearest,
    );
    for light in [[0.3, 0.4, 0.866], [-0.5, 0.2, 0.84], [0.0, -0.6, 0.8]] {
        let ld = norm(light);
        // Per pixel: diffuse 1, nothing else.
        let mut l = Lighting::default();
        let mut li = Light::initial(0);
        li.position = [ld[0] as f32, ld[1] as f32, ld[2] as f32, 0.0];
        li.specular = [0.0; 4];
        l.lights[0] = Some(li);
        l.model.ambient = [0.0, 0.0, 0.0, 1.0];
        l.front = Material {
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: [1.0; 4],
            specular: [0.0, 0.0, 0.0, 1.0],
            ..Material::default()
        };
        let s = state(l, vec![bump_unit(tex.clone(), BumpMap::TangentNormal, 1.0)]);
        let per_pixel = render(
            &s,
            Primitive::Quads,
            &plane([1.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0]),
        );
        // DOT3: no lighting, the light vector as the primary colour.
        let mut dot3 = DrawState::new(SIZE as i32, SIZE as i32);
        let mut env = TexEnv {
            mode: TexEnvMode::Combine,
            ..TexEnv::default()
        };
        env.combine.rgb = CombineRgb::Dot3Rgb;
        env.combine.rgb_source[0] = CombineSource::Texture;
        env.combine.rgb_operand[0] = RgbOperand::SrcColor;
        env.combine.rgb_source[1] = CombineSource::PrimaryColor;
        env.combine.rgb_operand[1] = RgbOperand::SrcColor;
        dot3.units[0] = Some(TextureUnit {
            texture: Arc::new(tex.clone()),
            env,
        });
        let mut verts = plane([1.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0]);
        let enc = ld.map(|c| (0.5 + 0.5 * c) as f32);
        for v in &mut verts {
            v.color = [enc[0], enc[1], enc[2], 1.0];
        }
        let gl_way = render(&dot3, Primitive::Quads, &verts);
        let mut worst = 0;
        for (a, b) in per_pixel.iter().zip(&gl_way) {
            for c in 0..3 {
                worst = worst.max((a[c] as i32 - b[c] as i32).abs());
            }
        }
        assert!(worst <= 2, "light {light:?}: worst {worst} levels");
    }
}

/// A constant height map has no slope: the image is per-pixel lighting's
/// (GL_PER_PIXEL_LIGHTING_PARVO) within one level, on a curved mesh lit
/// by two lights with separate specular, every normal mode.
#[test]
fn flat_height_map_is_plain_per_pixel_lighting() {
    let flat = texture(8, 8, |_, _| [0.5; 4], MinFilter::Linear);
    let verts = bowl(12);
    for mode in [NormalMode::AsGiven, NormalMode::Normalize] {
        let mut l = lighting([0.3, 0.5, 0.8]);
        l.lights[1] = Some(Light {
            position: [-0.4, -0.2, 0.9, 0.0],
            ..Light::initial(0)
        });
        l.model.color_control = ColorControl::SeparateSpecularColor;
        let mut s = state(
            l.clone(),
            vec![bump_unit(flat.clone(), BumpMap::Height, 3.0)],
        );
        s.normal_mode = mode;
        let bumped = render(&s, Primitive::Quads, &verts);
        let mut l2 = l.clone();
        l2.per_pixel = true;
        let mut s2 = state(l2, vec![]);
        s2.normal_mode = mode;
        let plain = render(&s2, Primitive::Quads, &verts);
        let lit_pixels = plain.iter().filter(|p| p[0] > 40).count();
        assert!(lit_pixels > 1000, "{lit_pixels}");
        for (a, b) in bumped.iter().zip(&plain) {
            for c in 0..4 {
                assert!(
                    (a[c] as i32 - b[c] as i32).abs() <= 1,
                    "{mode:?}: {a:?} {b:?}"
                );
            }
        }
    }
}

/// A curved grid over the window (z = −0.3 + 0.3xy, normals leaning with
/// the position, tangents along x with some z), n x n quads, texture
/// coordinates over [0, 2]².
fn bowl(n: usize) -> Vec<VertexInput> {
    let mut verts = Vec::new();
    let at = |i: usize, j: usize| {
        let (x, y) = (
            -1.0 + 2.0 * i as f32 / n as f32,
            -1.0 + 2.0 * j as f32 / n as f32,
        );
        VertexInput {
            position: [x, y, -0.3 + 0.3 * x * y, 1.0],
            normal: [-0.3 * y + 0.4 * x, -0.3 * x, 1.0],
            tangent: [1.0, 0.0, 0.3 * y, 1.0],
            texcoords: [[x + 1.0, y + 1.0, 0.0, 1.0]; parvo::MAX_TEXTURE_UNITS],
            ..VertexInput::default()
        }
    };
    for j in 0..n {
        for i in 0..n {
            for (di, dj) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
                verts.push(at(i + di, j + dj));
            }
        }
    }
    verts
}

/// A tileable height field of bumps, `size`², as RGBA (L in R, G, B).
fn bumps(size: u32) -> Texture {
    let mut t = texture(
        size,
        size,
        |i, j| {
            let (u, v) = (i as f32 / size as f32, j as f32 / size as f32);
            let h = 0.5
                + 0.25
                    * (std::f32::consts::TAU * 3.0 * u).sin()
                    * (std::f32::consts::TAU * 2.0 * v).cos()
                + 0.2 * (std::f32::consts::TAU * 7.0 * (u + v)).sin();
            [h, h, h, 1.0]
        },
        MinFilter::LinearMipmapLinear,
    );
    t.sampler.wrap_s = Wrap::Repeat;
    t.sampler.wrap_t = Wrap::Repeat;
    t.generate_mipmaps(false).unwrap();
    t
}

/// GL 1.5 §3.8.15: the bump unit adds no colour — a colour texture on the
/// next unit under GL_MODULATE multiplies the lit (bumped) colour, pixel
/// for pixel what the bumped draw alone gives times the texel; without
/// GL_LIGHTING the bump unit passes the colour through; under flat shading
/// the draw lights per vertex and the unit only passes the colour.
#[test]
fn bump_unit_adds_no_colour() {
    let verts = bowl(8);
    let l = lighting([0.3, 0.5, 0.8]);
    let alone = render(
        &state(l.clone(), vec![bump_unit(bumps(32), BumpMap::Height, 0.05)]),
        Primitive::Quads,
        &verts,
    );
    let texel = [0.5, 0.75, 1.0, 1.0];
    let colour = TextureUnit {
        texture: Arc::new(texture(1, 1, |_, _| texel, MinFilter::Nearest)),
        env: TexEnv::default(),
    };
    let with_colour = render(
        &state(
            l.clone(),
            vec![bump_unit(bumps(32), BumpMap::Height, 0.05), colour.clone()],
        ),
        Primitive::Quads,
        &verts,
    );
    let mut differ_from_plain = 0;
    let plain = {
        let mut l2 = l.clone();
        l2.per_pixel = true;
        render(&state(l2, vec![]), Primitive::Quads, &verts)
    };
    for ((a, b), p) in alone.iter().zip(&with_colour).zip(&plain) {
        for c in 0..4 {
            let want = a[c] as f64 * texel[c] as f64;
            assert!((b[c] as f64 - want).abs() <= 1.0, "{a:?} {b:?}");
        }
        differ_from_plain += (a != p) as usize;
    }
    assert!(differ_from_plain > 1000, "{differ_from_plain}");
    // No lighting: the colour passes.
    let mut unlit = DrawState::new(SIZE as i32, SIZE as i32);
    unlit.units[0] = Some(bump_unit(bumps(32), BumpMap::Height, 0.05));
    let none = render(&unlit, Primitive::Quads, &verts);
    assert!(none.iter().all(|p| *p == [255; 4]));
    // Flat shading: per vertex, as without the unit.
    let mut flat = state(l.clone(), vec![bump_unit(bumps(32), BumpMap::Height, 0.05)]);
    flat.shade_model = ShadeModel::Flat;
    let mut flat_plain = state(l, vec![]);
    flat_plain.shade_model = ShadeModel::Flat;
    assert!(
        render(&flat, Primitive::Quads, &verts) == render(&flat_plain, Primitive::Quads, &verts)
    );
}

/// A lit bumpy scene for the ISA and thread tests: the bowl under a
/// perspective, two-sided (the far side's back faces show), separate
/// specular, mipmapped height or normal maps on unit 1 (unit 0 a colour
/// texture, so the bump unit is not the first), GL_NORMALIZE.
fn busy(map: BumpMap) -> DrawState {
    let mut l = lighting([0.3, 0.5, 0.8]);
    l.model.two_side = true;
    l.model.color_control = ColorControl::SeparateSpecularColor;
    l.back.diffuse = [0.2, 0.7, 0.3, 1.0];
    let colour = TextureUnit {
        texture: Arc::new(bumps(16)),
        env: TexEnv::default(),
    };
    let tex = match map {
        BumpMap::Height => bumps(64),
        BumpMap::TangentNormal => {
            let mut t = bumps(64);
            t.sampler.min_filter = MinFilter::Linear;
            t
        }
    };
    let mut s = state(l, vec![colour, bump_unit(tex, map, 0.08)]);
    s.normal_mode = NormalMode::Normalize;
    s.transforms.projection = Mat4::perspective_rh_gl(1.2, 1.0, 0.2, 10.0);
    s.transforms.modelview = Mat4::from_translation(glam::Vec3::new(0.0, 0.0, -1.5))
        * Mat4::from_rotation_x(-0.6)
        * Mat4::from_rotation_y(0.5);
    s
}

/// One image for every instruction set and thread count (ARCHITECTURE's
/// rules): the bump stage's sampling and per-lane frames give the same
/// bytes under SSE2, AVX2 and AVX-512, and with 1, 2, 3 and 8 threads.
#[test]
fn one_image_for_every_isa_and_thread_count() {
    let verts = bowl(40);
    for map in [BumpMap::Height, BumpMap::TangentNormal] {
        let mut s = busy(map);
        s.isa = Isa::Baseline;
        let base = render(&s, Primitive::Quads, &verts);
        let varied = base.iter().filter(|p| **p != base[0]).count();
        assert!(varied > 2000, "{map:?}: {varied}");
        for isa in [Isa::Avx2, Isa::Avx512] {
            if isa.is_supported() {
                s.isa = isa;
                assert!(
                    render(&s, Primitive::Quads, &verts) == base,
                    "{map:?} {isa:?}"
                );
            }
        }
        s.isa = Isa::detect();
        for threads in [1, 2, 3, 8] {
            let got = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| render(&s, Primitive::Quads, &verts));
            assert!(got == base, "{map:?}: {threads} threads");
        }
    }
}

/// Bad input is harmless: zero, NaN, infinite and 1e30 normals and
/// tangents, and NaN handedness, give colours without NaN (a NaN would
/// reach the framebuffer as 0): a zero or NaN normal gives the colour of
/// a zero normal (the emission and the ambient terms), a zero, NaN or
/// normal-parallel tangent the unbumped normal's colour; the same on
/// every instruction set.
#[test]
fn bad_normals_and_tangents_give_no_nan() {
    let mut l = lighting([0.3, 0.5, 0.8]);
    l.front.emission = [0.1, 0.2, 0.3, 1.0];
    // The colour of a zero normal: e + a·a_cs + a·a_l (a_l = 0 here).
    let zero = lit(&l, [0.0; 3]).map(level);
    let ramp = texture(W, W, |i, _| [(16 * i) as f32 / 255.0; 4], MinFilter::Linear);
    let mut pp = l.clone();
    pp.per_pixel = true;
    let unbumped = render(
        &state(pp, vec![]),
        Primitive::Quads,
        &plane([1.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0]),
    );
    let nan = f32::NAN;
    let inf = f32::INFINITY;
    for map in [BumpMap::Height, BumpMap::TangentNormal] {
        let s = state(l.clone(), vec![bump_unit(ramp.clone(), map, 1.0)]);
        for normal in [[0.0; 3], [nan, 0.0, 1.0], [inf, 0.0, 0.0], [nan; 3]] {
            let img = render(&s, Primitive::Quads, &plane([1.0, 0.0, 0.0, 1.0], normal));
            for p in &img {
                for c in 0..3 {
                    assert!(
                        (p[c] as i32 - zero[c]).abs() <= 1,
                        "{normal:?}: {p:?} {zero:?}"
                    );
                }
            }
        }
        for tangent in [
            [0.0, 0.0, 0.0, 1.0],
            [nan, 0.0, 0.0, 1.0],
            [0.0, 0.0, 3.0, 1.0],
            [1.0, 0.0, 0.0, nan],
            [inf, 0.0, 0.0, 1.0],
        ] {
            let img = render(&s, Primitive::Quads, &plane(tangent, [0.0, 0.0, 1.0]));
            // The height map is unperturbed without a tangent (or a
            // ratio); the normal map's normal is then its z along N̂.
            if map == BumpMap::Height && tangent[3].is_finite() {
                for (a, b) in img.iter().zip(&unbumped) {
                    for c in 0..4 {
                        assert!(
                            (a[c] as i32 - b[c] as i32).abs() <= 1,
                            "{tangent:?}: {a:?} {b:?}"
                        );
                    }
                }
            }
            assert!(
                img.iter().all(|p| p[0] >= zero[0] as u8 - 1),
                "{map:?} {tangent:?}"
            );
        }
        // 1e30 everywhere: no panic, the same on every instruction set.
        let huge = plane([1e30, -1e30, 1e30, -1e30], [1e30, 1e30, -1e30]);
        let mut s2 = s.clone();
        s2.isa = Isa::Baseline;
        let base = render(&s2, Primitive::Quads, &huge);
        for isa in [Isa::Avx2, Isa::Avx512] {
            if isa.is_supported() {
                s2.isa = isa;
                assert!(render(&s2, Primitive::Quads, &huge) == base);
            }
        }
    }
}

/// The widest layouts fit the varyings a vertex carries: all eight units
/// on, with GL_FOG's coordinate, and either per-vertex two-sided lighting
/// with a separate specular colour (a secondary colour and the back
/// face's two colours) or a bump unit (the normal, the eye position, the
/// normal's length and the tangent): drawn without a panic, and the bump
/// draw lit as it is with fewer units.
#[test]
fn widest_layouts_fit_with_fog() {
    use parvo::pipeline::Fog;
    let flat = texture(2, 2, |_, _| [1.0; 4], MinFilter::Nearest);
    let white = TextureUnit {
        texture: Arc::new(flat.clone()),
        env: TexEnv::default(),
    };
    let mut l = lighting([0.3, 0.5, 0.8]);
    l.model.two_side = true;
    l.model.color_control = ColorControl::SeparateSpecularColor;
    let verts = plane([1.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0]);
    // Per vertex.
    let mut s = state(l.clone(), vec![white.clone(); parvo::MAX_TEXTURE_UNITS]);
    s.fog = Some(Fog {
        density: 0.0,
        ..Fog::default()
    });
    let per_vertex = render(&s, Primitive::Quads, &verts);
    // With a bump unit of a flat height map first.
    let mut units = vec![bump_unit(flat.clone(), BumpMap::Height, 1.0)];
    units.extend(vec![white.clone(); parvo::MAX_TEXTURE_UNITS - 1]);
    let mut s = state(l.clone(), units);
    s.fog = Some(Fog {
        density: 0.0,
        ..Fog::default()
    });
    let bumped = render(&s, Primitive::Quads, &verts);
    for (a, b) in per_vertex.iter().zip(&bumped) {
        for c in 0..4 {
            assert!((a[c] as i32 - b[c] as i32).abs() <= 1, "{a:?} {b:?}");
        }
    }
}
