//! The files a scene names: PNG and JPEG textures (the image crate) and
//! OBJ meshes with their MTL (tobj), decoded once when the scene loads.
//! Errors are plain messages; the caller places them at the key that
//! named the file.

use crate::gallery::bump_textures;
use crate::textures;
use std::path::Path;

use super::format::Procedural;

/// An RGBA8 image, row 0 at t = 0 (the bottom, as glTexImage2D takes it).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TexImage {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// RGBA8 texels, bottom row first.
    pub rgba: Vec<u8>,
}

/// What a texture unit holds: a 2D image or a cube map's six faces
/// (+X, −X, +Y, −Y, +Z, −Z, square and of one size).
#[derive(Debug, Clone, PartialEq)]
pub enum UnitImage {
    /// GL_TEXTURE_2D.
    Flat(TexImage),
    /// GL_TEXTURE_CUBE_MAP.
    Cube(Box<[TexImage; 6]>),
    /// GL_TEXTURE_3D: a `side`³ RGBA volume, x fastest, then y, then z.
    Volume {
        /// The side in texels.
        side: u32,
        /// The texels.
        rgba: Vec<u8>,
    },
    /// GL_TEXTURE_1D: a row of RGBA texels.
    Row(Vec<u8>),
    /// GL_TEXTURE_CUBE_MAP captured from the scene around `center` before
    /// each frame, faces of `size` texels (at most the picture's side).
    Captured {
        /// The faces' side.
        size: u32,
        /// The point seen from (world coordinates).
        center: [f64; 3],
    },
}

/// A procedural solid texture: `side`³ texels of `kind`, sampled at the
/// texel centres of [0, 1)³ (the gallery's wood and marble).
pub fn volume(kind: super::format::ProceduralVolume, side: u32) -> UnitImage {
    use super::format::ProceduralVolume as V;
    let n = side as usize;
    let mut rgba = Vec::with_capacity(n * n * n * 4);
    for k in 0..n {
        for j in 0..n {
            for i in 0..n {
                let p = [i, j, k].map(|c| (c as f32 + 0.5) / n as f32);
                let c = match kind {
                    V::Wood => crate::gallery::solid::wood(p),
                    V::Marble => crate::gallery::solid::marble(p),
                    // Eight cells a side, alternating in all three axes.
                    V::Checker3d => {
                        let odd = [i, j, k].iter().map(|&c| c * 8 / n).sum::<usize>() % 2;
                        if odd == 1 {
                            [0.9, 0.2, 0.15]
                        } else {
                            [0.95, 0.95, 0.9]
                        }
                    }
                };
                rgba.extend(c.map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8));
                rgba.push(255);
            }
        }
    }
    UnitImage::Volume { side, rgba }
}

/// A procedural 1D texture of `width` texels of `kind`.
pub fn row(kind: super::format::ProceduralRow, width: u32) -> UnitImage {
    use super::format::ProceduralRow as R;
    let n = width as usize;
    let mut rgba = Vec::with_capacity(n * 4);
    for i in 0..n {
        let x = (i as f32 + 0.5) / n as f32;
        let c = match kind {
            // Hue from red through green and blue back to red.
            R::Rainbow => [0.0f32, 1.0 / 3.0, 2.0 / 3.0].map(|o| {
                let d = ((x - o).rem_euclid(1.0) - 0.5).abs();
                (d * 6.0 - 1.0).clamp(0.0, 1.0)
            }),
            // A dark line at the start of each of the row's repeats: contours.
            R::Contours => {
                if x < 0.12 {
                    [0.1, 0.1, 0.15]
                } else {
                    [0.95, 0.9, 0.75]
                }
            }
        };
        rgba.extend(c.map(|v| (v * 255.0).round() as u8));
        rgba.push(255);
    }
    UnitImage::Row(rgba)
}

/// The six faces of a cube map from files; each must be square and all of
/// one size (GL's cube completeness).
pub fn read_cube(paths: &[std::path::PathBuf], max: u32) -> Result<UnitImage, String> {
    if paths.len() != 6 {
        return Err(format!(
            "expected 6 cube faces (+X, -X, +Y, -Y, +Z, -Z), found {}",
            paths.len()
        ));
    }
    // A cube face's t grows down the face (GL 1.5 table 3.19: tc is −r_y
    // on the side faces), so a face file's top row is row 0: the rows
    // that `read_image` put bottom first go back to the file's order.
    let faces: Vec<TexImage> = paths
        .iter()
        .map(|p| read_image(p, max).map(top_row_first))
        .collect::<Result<_, _>>()?;
    let side = faces[0].width;
    if let Some((i, f)) = faces
        .iter()
        .enumerate()
        .find(|(_, f)| f.width != side || f.height != side)
    {
        return Err(format!(
            "cube face {} `{}` is {}x{}: expected square faces all {side}x{side}",
            i + 1,
            paths[i].display(),
            f.width,
            f.height
        ));
    }
    let faces: [TexImage; 6] = faces.try_into().map_err(|_| "six faces".to_string())?;
    Ok(UnitImage::Cube(Box::new(faces)))
}

/// `image` with its rows reversed.
fn top_row_first(mut image: TexImage) -> TexImage {
    let row = image.width as usize * 4;
    image.rgba = image
        .rgba
        .chunks_exact(row)
        .rev()
        .flatten()
        .copied()
        .collect();
    image
}

/// The gallery's sky cube map, `size` texels a side per face.
pub fn sky_cube(size: u32) -> UnitImage {
    let faces = crate::gallery::cube_map::environment_faces(size).map(|rgba| TexImage {
        width: size,
        height: size,
        rgba,
    });
    UnitImage::Cube(Box::new(faces))
}

/// Reads a PNG or JPEG (decided by its content, not its name), refusing
/// images wider or taller than `max` texels before decoding them.
pub fn read_image(path: &Path, max: u32) -> Result<TexImage, String> {
    let bytes =
        std::fs::read(path).map_err(|e| format!("cannot open `{}`: {e}", path.display()))?;
    let format = match image::guess_format(&bytes) {
        Ok(f @ (image::ImageFormat::Png | image::ImageFormat::Jpeg)) => f,
        _ => {
            return Err(format!(
                "`{}` is not a PNG or JPEG image (expected PNG or JPEG data)",
                path.display()
            ))
        }
    };
    // A JPEG ends with its end-of-image marker; without it the file was
    // cut short (the decoder would fill the missing rows in grey).
    if format == image::ImageFormat::Jpeg && !bytes.ends_with(&[0xFF, 0xD9]) {
        return Err(format!(
            "`{}` is a truncated JPEG (expected the end-of-image marker at its end)",
            path.display()
        ));
    }
    let mut reader = image::ImageReader::with_format(std::io::Cursor::new(&bytes), format);
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(max);
    limits.max_image_height = Some(max);
    reader.limits(limits);
    let img = reader.decode().map_err(|e| match e {
        image::ImageError::Limits(_) => format!(
            "`{}` is larger than the texture limit of {max}x{max} texels",
            path.display()
        ),
        e => format!("`{}` is not a valid image: {e}", path.display()),
    })?;
    let img = image::imageops::flip_vertical(&img.to_rgba8());
    Ok(TexImage {
        width: img.width(),
        height: img.height(),
        rgba: img.into_raw(),
    })
}

/// The gallery's procedural image `kind` at `size` texels a side.
pub fn procedural(kind: Procedural, size: u32) -> TexImage {
    let rgba = match kind {
        Procedural::Checker => textures::checker(size, 8, [235, 235, 235, 255], [30, 30, 30, 255]),
        Procedural::TestCard => textures::test_card(size),
        Procedural::Text => textures::fine_text(size),
        Procedural::Bricks => textures::bricks(size),
        Procedural::Stripes => textures::stripes(size),
        Procedural::SphereMap => textures::sphere_map(size),
        Procedural::LightMap => textures::light_map(size),
        Procedural::Spotlight => textures::spotlight(size),
        Procedural::Dimples => bump_textures::dimple_heights(size, 0.75).0,
        Procedural::OrangePeel => bump_textures::orange_peel(size, 0.75),
        Procedural::BrickHeights => bump_textures::brick_heights(size).1,
        Procedural::Slide => textures::slide(size),
    };
    TexImage {
        width: size,
        height: size,
        rgba,
    }
}

/// A triangle mesh with every attribute per vertex.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// Object-space positions.
    pub positions: Vec<[f32; 3]>,
    /// Unit normals.
    pub normals: Vec<[f32; 3]>,
    /// Texture coordinates.
    pub uvs: Vec<[f32; 2]>,
    /// Tangents for bump mapping (xyz, handedness).
    pub tangents: Vec<[f32; 4]>,
    /// Triangles, three indices each.
    pub indices: Vec<u32>,
    /// The first material's diffuse colour, if the MTL gives one.
    pub diffuse: Option<[f32; 3]>,
    /// The first material's diffuse texture (map_Kd), resolved beside the
    /// OBJ, if the MTL names one.
    pub diffuse_texture: Option<std::path::PathBuf>,
}

/// Loads an OBJ with its MTL, triangulated; computes smooth normals and
/// defaults texture coordinates (a planar projection of x, y over the
/// bounding box) where the file has none, appending a note saying so.
pub fn read_obj(path: &Path, notes: &mut Vec<String>) -> Result<Mesh, String> {
    let text = std::fs::read(path).map_err(|e| format!("cannot open `{}`: {e}", path.display()))?;
    let names_mtl = String::from_utf8_lossy(&text)
        .lines()
        .any(|l| l.trim_start().starts_with("mtllib"));
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ..Default::default()
    };
    let (models, materials) = tobj::load_obj(path, &options)
        .map_err(|e| format!("`{}` is not a valid OBJ file: {e}", path.display()))?;
    let materials = match materials {
        Ok(m) => m,
        Err(e) if names_mtl => {
            return Err(format!(
                "the MTL file named by `{}` could not be loaded: {e}",
                path.display()
            ))
        }
        Err(_) => Vec::new(),
    };
    let mut mesh = Mesh {
        positions: Vec::new(),
        normals: Vec::new(),
        uvs: Vec::new(),
        tangents: Vec::new(),
        indices: Vec::new(),
        diffuse: None,
        diffuse_texture: None,
    };
    let (mut had_normals, mut had_uvs) = (true, true);
    for model in &models {
        let m = &model.mesh;
        let base = mesh.positions.len() as u32;
        let count = m.positions.len() / 3;
        mesh.positions
            .extend(m.positions.chunks_exact(3).map(|p| [p[0], p[1], p[2]]));
        if m.normals.len() == count * 3 {
            mesh.normals
                .extend(m.normals.chunks_exact(3).map(|n| [n[0], n[1], n[2]]));
        } else {
            had_normals = false;
        }
        if m.texcoords.len() == count * 2 {
            mesh.uvs
                .extend(m.texcoords.chunks_exact(2).map(|t| [t[0], t[1]]));
        } else {
            had_uvs = false;
        }
        if m.indices.iter().any(|&i| i as usize >= count) {
            return Err(format!(
                "`{}` has a face index out of range",
                path.display()
            ));
        }
        mesh.indices.extend(m.indices.iter().map(|&i| i + base));
    }
    if mesh.indices.is_empty() {
        return Err(format!(
            "`{}` has no faces (expected at least one `f` line)",
            path.display()
        ));
    }
    if mesh.positions.iter().flatten().any(|c| !c.is_finite()) {
        return Err(format!(
            "`{}` has a vertex position that is not a finite number",
            path.display()
        ));
    }
    let name = path.display();
    if !had_normals {
        mesh.normals = smooth_normals(&mesh.positions, &mesh.indices);
        notes.push(format!(
            "{name}: no normals in the file; computed smooth normals"
        ));
    }
    if !had_uvs {
        mesh.uvs = planar_uvs(&mesh.positions);
        notes.push(format!(
            "{name}: no texture coordinates in the file; projected x, y over the bounding box"
        ));
    }
    mesh.tangents = parvo::mesh::tangents(&mesh.positions, &mesh.normals, &mesh.uvs, &mesh.indices);
    if let Some(mat) = models
        .iter()
        .find_map(|m| m.mesh.material_id)
        .and_then(|i| materials.get(i))
        .or(materials.first())
    {
        mesh.diffuse = mat.diffuse;
        mesh.diffuse_texture = mat
            .diffuse_texture
            .as_ref()
            .map(|t| path.parent().unwrap_or(Path::new(".")).join(t));
    }
    Ok(mesh)
}

/// Area-weighted vertex normals (a vertex no face gives a normal gets +z).
pub fn smooth_normals(positions: &[[f32; 3]], indices: &[u32]) -> Vec<[f32; 3]> {
    let mut acc = vec![[0.0f64; 3]; positions.len()];
    for tri in indices.chunks_exact(3) {
        let [a, b, c] = [0, 1, 2].map(|k| positions[tri[k] as usize].map(f64::from));
        let (u, v) = (
            [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
            [c[0] - a[0], c[1] - a[1], c[2] - a[2]],
        );
        let n = [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ];
        for &i in tri {
            for k in 0..3 {
                acc[i as usize][k] += n[k];
            }
        }
    }
    acc.iter()
        .map(|n| {
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            if len > 0.0 && len.is_finite() {
                n.map(|c| (c / len) as f32)
            } else {
                [0.0, 0.0, 1.0]
            }
        })
        .collect()
}

/// (x, y) mapped over the positions' bounding box onto [0, 1]².
pub fn planar_uvs(positions: &[[f32; 3]]) -> Vec<[f32; 2]> {
    let (mut lo, mut hi) = ([f32::MAX; 2], [f32::MIN; 2]);
    for p in positions {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let span = [0, 1].map(|k| if hi[k] > lo[k] { hi[k] - lo[k] } else { 1.0 });
    positions
        .iter()
        .map(|p| [(p[0] - lo[0]) / span[0], (p[1] - lo[1]) / span[1]])
        .collect()
}
