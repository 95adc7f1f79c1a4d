//! Solid textures (GL_TEXTURE_3D, GL 1.5 §3.8; object-linear texgen on s,
//! t and r, §2.11.4): objects carved out of a block of wood and a block of
//! marble. Each 64³ volume is computed once (rings around an axis or veins
//! along a plane, both disturbed by a lattice-noise turbulence), mipmapped
//! by glGenerateMipmap (its levels shrink in all three dimensions) and
//! sampled trilinearly in the volume with GL_LINEAR_MIPMAP_LINEAR; the
//! texture coordinates are the object's own coordinates, so the grain runs
//! through the object and shows on every cut — the cube's faces show end
//! grain and side grain of the same rings.

use super::common::cell;
use super::shapes::{cube, sphere, torus, Shade};
use super::Picture;
use parvo::texture::{BaseFormat, MagFilter, MinFilter, PixelFormat, PixelType, Wrap};
use parvo_gl::{
    glu, Cap, ClearMask, Context, GlResult, MatrixMode, TexEnvParam, TexGenCoord, TexGenFunction,
    TexGenParam, TexParam, TextureTarget,
};

/// The picture.
pub const PICTURE: Picture = Picture {
    name: "solid_texture_wood_marble",
    about: "3D textures: a wooden sphere, a marble torus and a wooden cube cut from 64³ volumes (object-linear texgen on s, t, r, trilinear mipmaps)",
    size: (960, 320),
    render,
};

const T3D: TextureTarget = TextureTarget::Texture3D;

/// The side of the volumes.
const N: usize = 64;

/// A hash of a lattice point to [0, 1).
fn lattice(x: i32, y: i32, z: i32) -> f32 {
    let mut h = (x as u32).wrapping_mul(0x8DA6_B343)
        ^ (y as u32).wrapping_mul(0xD816_3841)
        ^ (z as u32).wrapping_mul(0xCB1A_B31F);
    h ^= h >> 13;
    h = h.wrapping_mul(0x5BD1_E995);
    h ^= h >> 15;
    (h & 0xFFFF) as f32 / 65536.0
}

/// Value noise at p: the lattice values blended with a smooth step.
fn noise(p: [f32; 3]) -> f32 {
    let cell = p.map(|c| c.floor());
    let f = [0, 1, 2].map(|k| {
        let t = p[k] - cell[k];
        t * t * (3.0 - 2.0 * t)
    });
    let [x, y, z] = cell.map(|c| c as i32);
    let mut v = 0.0;
    for dz in 0..2 {
        for dy in 0..2 {
            for dx in 0..2 {
                let w = [dx, dy, dz]
                    .iter()
                    .zip(f)
                    .map(|(&d, t)| if d == 1 { t } else { 1.0 - t })
                    .product::<f32>();
                v += w * lattice(x + dx, y + dy, z + dz);
            }
        }
    }
    v
}

/// Four octaves of |noise − ½|: a turbulence in about [0, 1].
fn turbulence(p: [f32; 3]) -> f32 {
    (0..4)
        .map(|o| {
            let s = (1 << o) as f32;
            (noise(p.map(|c| c * s)) - 0.5).abs() * 2.0 / s
        })
        .sum::<f32>()
        / 1.9
}

fn mix(a: [f32; 3], b: [f32; 3], t: f32) -> [f32; 3] {
    [0, 1, 2].map(|k| a[k] + (b[k] - a[k]) * t)
}

/// Wood at p in [0, 1)³: rings around the axis through (0.5, ·, 0.45),
/// wobbling with the turbulence, darker late wood in each ring.
pub fn wood(p: [f32; 3]) -> [f32; 3] {
    let (x, z) = (p[0] - 0.5, p[2] - 0.45);
    let r = (x * x + z * z).sqrt() * 9.0 + turbulence(p.map(|c| c * 4.0)) * 0.9 + p[1] * 0.6;
    // A smooth periodic profile (no step where one ring meets the next,
    // which trilinear magnification would show as the texel grid).
    let ring = 0.5 - 0.5 * (std::f32::consts::TAU * r).cos();
    let late = ring.powf(3.0);
    let grain = noise([p[0] * 90.0, p[1] * 6.0, p[2] * 90.0]) * 0.12;
    let early = [0.80, 0.58, 0.34];
    let dark = [0.45, 0.26, 0.12];
    mix(early, dark, (late + grain).min(1.0))
}

/// Marble at p: veins where sin of a slanted plane's distance, disturbed
/// by the turbulence, is near zero.
pub fn marble(p: [f32; 3]) -> [f32; 3] {
    let u = (p[0] * 1.3 + p[1] * 0.8 + p[2] * 0.5) * 7.0 + turbulence(p.map(|c| c * 3.0)) * 9.0;
    let vein = 1.0 - u.sin().abs().powf(0.35);
    let base = mix(
        [0.93, 0.92, 0.88],
        [0.82, 0.84, 0.80],
        noise(p.map(|c| c * 10.0)),
    );
    mix(base, [0.18, 0.30, 0.26], vein)
}

/// A 64³ RGB volume of `material`, mipmapped, as 3D texture `name`.
fn volume(gl: &mut Context, name: u32, material: fn([f32; 3]) -> [f32; 3]) -> GlResult {
    gl.bind_texture(T3D, name)?;
    let mut data = Vec::with_capacity(N * N * N * 3);
    for k in 0..N {
        for j in 0..N {
            for i in 0..N {
                let p = [i, j, k].map(|c| (c as f32 + 0.5) / N as f32);
                data.extend(material(p).map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8));
            }
        }
    }
    gl.pixel_store(false, parvo_gl::PixelStoreParam::Alignment, 1)?;
    let n = N as i32;
    let (rgb, ub) = (PixelFormat::Rgb, PixelType::UnsignedByte);
    gl.tex_image_3d(0, BaseFormat::Rgb, [n; 3], 0, rgb, ub, Some(&data))?;
    for p in [
        TexParam::MinFilter(MinFilter::LinearMipmapLinear),
        TexParam::MagFilter(MagFilter::Linear),
        TexParam::WrapS(Wrap::Repeat),
        TexParam::WrapT(Wrap::Repeat),
        TexParam::WrapR(Wrap::Repeat),
    ] {
        gl.tex_parameter(T3D, p)?;
    }
    gl.generate_mipmap(T3D)
}

/// Object-linear s, t, r: object coordinates times `scale`, plus ½.
fn solid_texgen(gl: &mut Context, scale: f32) -> GlResult {
    let planes = [
        (TexGenCoord::S, [scale, 0.0, 0.0, 0.5]),
        (TexGenCoord::T, [0.0, scale, 0.0, 0.5]),
        (TexGenCoord::R, [0.0, 0.0, scale, 0.5]),
    ];
    for (c, plane) in planes {
        gl.tex_gen(c, TexGenParam::Mode(TexGenFunction::ObjectLinear))?;
        gl.tex_gen(c, TexGenParam::ObjectPlane(plane))?;
        gl.enable(Cap::TextureGen(c))?;
    }
    Ok(())
}

/// The light of every object: from the upper left, in front.
const SHADE: Shade = Shade {
    color: [1.0, 1.0, 1.0],
    light: [-0.45, 0.55, 0.70],
    ambient: 0.28,
};

fn render(gl: &mut Context) -> GlResult {
    gl.clear_color(0.16, 0.17, 0.2, 1.0)?;
    gl.clear(ClearMask::COLOR | ClearMask::DEPTH)?;
    gl.enable(Cap::DepthTest)?;
    gl.tex_env(TexEnvParam::Mode(parvo::pipeline::TexEnvMode::Modulate))?;
    volume(gl, 1, wood)?;
    volume(gl, 2, marble)?;
    gl.enable(Cap::Texture3D)?;
    let objects: [(u32, f32, f32, [f32; 3]); 3] = [
        (1, 0.42, 20.0, [0.3, 1.0, 0.0]),
        (2, 0.36, 60.0, [1.0, 0.2, 0.1]),
        (1, 0.40, 30.0, [0.4, 1.0, 0.25]),
    ];
    for (col, (name, scale, angle, axis)) in objects.into_iter().enumerate() {
        cell(gl, 3, 1, col as u32, 0, 4)?;
        gl.matrix_mode(MatrixMode::Projection)?;
        gl.load_identity()?;
        glu::perspective(gl, 32.0, 1.0, 1.0, 20.0)?;
        gl.matrix_mode(MatrixMode::Modelview)?;
        gl.load_identity()?;
        gl.translatef(0.0, 0.0, -4.6)?;
        // The shading is per vertex in object space: rotate the light
        // back with the object so that it stays in front.
        gl.rotatef(angle, axis[0], axis[1], axis[2])?;
        gl.bind_texture(T3D, name)?;
        solid_texgen(gl, scale)?;
        let shade = Shade {
            light: rotate_back(SHADE.light, angle, axis),
            ..SHADE
        };
        match col {
            0 => sphere(gl, 1.15, 48, 32, Some(&shade))?,
            1 => torus(gl, 0.95, 0.42, 64, 32, Some(&shade))?,
            _ => cube(gl, 0.82, Some(&shade))?,
        }
    }
    Ok(())
}

/// `v` rotated by −`angle` degrees about `axis` (Rodrigues' formula).
fn rotate_back(v: [f32; 3], angle: f32, axis: [f32; 3]) -> [f32; 3] {
    let len = axis.iter().map(|c| c * c).sum::<f32>().sqrt();
    let k = axis.map(|c| c / len);
    let (s, c) = (-angle.to_radians()).sin_cos();
    let dot = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
    let cross = [
        k[1] * v[2] - k[2] * v[1],
        k[2] * v[0] - k[0] * v[2],
        k[0] * v[1] - k[1] * v[0],
    ];
    [0, 1, 2].map(|i| v[i] * c + cross[i] * s + k[i] * dot * (1.0 - c))
}
