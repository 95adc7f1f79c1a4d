//! Scene files: a TOML description of a camera, lights, fog, objects
//! (built-in shapes or OBJ meshes) with their texture units, and keyframe
//! animation (`docs/scene-format.md`). [`Scene::load`] reads and checks a
//! file and decodes every file it names; [`build`] draws it onto a
//! `parvo_gl::Context`.

pub mod animate;
pub mod assets;
pub mod build;
pub mod combine;
pub mod format;
pub mod parse;
pub mod teapot;

pub use build::{Overrides, Renderer};
pub use parse::SceneError;

use assets::{Mesh, UnitImage};
use format::SceneFile;
use parse::Source;
use std::path::{Path, PathBuf};

/// A loaded scene: the parsed file, its decoded images and meshes, its
/// checked animation tracks, and notes on what was defaulted.
#[derive(Debug, Clone)]
pub struct Scene {
    /// The scene file's path.
    pub path: PathBuf,
    /// The file as written (the state at time 0 before tracks apply).
    pub file: SceneFile,
    /// Per object, its mesh when it names one.
    pub meshes: Vec<Option<Mesh>>,
    /// Per object, per texture unit, the unit's image.
    pub images: Vec<Vec<UnitImage>>,
    /// The animation tracks.
    pub tracks: Vec<animate::Track>,
    /// What the loader computed or defaulted (missing normals, ...).
    pub notes: Vec<String>,
}

impl Scene {
    /// Reads, parses and checks the scene file at `path` and every file it
    /// names (relative to the scene file's folder).
    pub fn load(path: &Path) -> Result<Scene, SceneError> {
        let source = Source::read(path)?;
        let file = source.parse()?;
        let dir = path.parent().unwrap_or(Path::new("")).to_path_buf();
        let mut notes = Vec::new();
        check_camera(&source, &file)?;
        check_clip_planes(&source, &file)?;
        check_mirror(&source, &file)?;
        if let Some(light) = file.lights.get(parvo::pipeline::MAX_LIGHTS) {
            return Err(source.error_at(
                &light.span(),
                format!(
                    "too many lights: expected at most {}",
                    parvo::pipeline::MAX_LIGHTS
                ),
            ));
        }
        let mut shadows = file
            .lights
            .iter()
            .filter_map(|l| l.get_ref().shadow.as_ref());
        if let Some(sh) = shadows.nth(1) {
            return Err(source.error_at(&sh.span(), "only one light can cast shadows"));
        }
        for light in &file.lights {
            let (l, Some(sh)) = (light.get_ref(), light.get_ref().shadow.as_ref()) else {
                continue;
            };
            let m = sh.get_ref();
            let [near, far] = m.range;
            let problem = if l.position[3] == 0.0 {
                Some("a shadow needs a positional light (w = 1), not a direction".to_string())
            } else if !(near > 0.0 && far > near && far.is_finite()) {
                Some(format!(
                    "expected `range` with 0 < near < far, found [{near}, {far}]"
                ))
            } else if !(m.fov > 0.0 && m.fov < 180.0) {
                Some(format!(
                    "expected `fov` between 0 and 180 degrees, found {}",
                    m.fov
                ))
            } else {
                None
            };
            if let Some(p) = problem {
                return Err(source.error_at(&sh.span(), p));
            }
        }
        let mut meshes = Vec::new();
        let mut images = Vec::new();
        for object in &file.objects {
            let o = object.get_ref();
            let mesh = match (&o.shape, &o.mesh) {
                (Some(format::Shape::Teapot), None) => {
                    Some(teapot::mesh(o.segments[0].0.min(16), o.size.0))
                }
                (Some(_), None) => None,
                (None, Some(mesh)) => {
                    let at = dir.join(mesh.get_ref());
                    Some(
                        assets::read_obj(&at, &mut notes)
                            .map_err(|m| source.error_at(&mesh.span(), m))?,
                    )
                }
                _ => {
                    return Err(source.error_at(
                        &object.span(),
                        "an object needs exactly one of `shape` or `mesh`",
                    ))
                }
            };
            if let Some(planes) = &o.clip_planes {
                let total = file.clip_planes.len() + planes.get_ref().len();
                if total > MAX_CLIP_PLANES {
                    return Err(source.error_at(
                        &planes.span(),
                        format!(
                            "too many clip planes: the scene's {} and the object's {} are more \
                             than {MAX_CLIP_PLANES}",
                            file.clip_planes.len(),
                            planes.get_ref().len()
                        ),
                    ));
                }
                if let Some(p) = planes.get_ref().iter().find(|p| !plane_ok(p)) {
                    return Err(source.error_at(&planes.span(), plane_message(p)));
                }
            }
            if o.textures.len() > parvo::MAX_TEXTURE_UNITS {
                return Err(source.error_at(
                    &o.textures[parvo::MAX_TEXTURE_UNITS].span(),
                    format!(
                        "too many texture units: expected at most {}",
                        parvo::MAX_TEXTURE_UNITS
                    ),
                ));
            }
            let mut units = Vec::new();
            for unit in &o.textures {
                let u = unit.get_ref();
                let sources = [
                    u.image.is_some(),
                    u.procedural.is_some(),
                    u.cube_faces.is_some(),
                    u.cube_map.is_some(),
                    u.volume.is_some(),
                    u.row.is_some(),
                    u.environment.is_some(),
                ];
                if sources.iter().filter(|&&b| b).count() != 1 {
                    return Err(source.error_at(
                        &unit.span(),
                        "a texture unit needs exactly one of `image`, `procedural`, \
                         `cube_faces`, `cube_map`, `volume`, `row` or `environment`",
                    ));
                }
                let image = if let Some(file) = &u.image {
                    UnitImage::Flat(
                        assets::read_image(&dir.join(file.get_ref()), parvo::MAX_TEXTURE_SIZE)
                            .map_err(|m| source.error_at(&file.span(), m))?,
                    )
                } else if let Some(kind) = u.procedural {
                    UnitImage::Flat(assets::procedural(kind, u.procedural_size.0))
                } else if let Some(files) = &u.cube_faces {
                    let paths: Vec<PathBuf> = files.get_ref().iter().map(|f| dir.join(f)).collect();
                    assets::read_cube(&paths, parvo::texture::cube::MAX_CUBE_MAP_TEXTURE_SIZE)
                        .map_err(|m| source.error_at(&files.span(), m))?
                } else if let Some(kind) = u.volume {
                    let side = u.volume_size.get_ref().0;
                    let max = parvo::texture::volume::MAX_3D_TEXTURE_SIZE;
                    if side > max {
                        return Err(source.error_at(
                            &u.volume_size.span(),
                            format!("expected a volume side from 1 to {max}, found {side}"),
                        ));
                    }
                    assets::volume(kind, side)
                } else if let Some(env) = &u.environment {
                    let e = env.get_ref();
                    if !e.capture {
                        return Err(source.error_at(
                            &env.span(),
                            "expected `capture = true` (a cube map from files is `cube_faces`)",
                        ));
                    }
                    let [x, y, z] = o.translate.map(f64::from);
                    UnitImage::Captured {
                        size: e.size.0,
                        center: e.center.unwrap_or([x, y, z]),
                    }
                } else if let Some(kind) = u.row {
                    assets::row(kind, u.procedural_size.0)
                } else {
                    assets::sky_cube(u.procedural_size.0)
                };
                if u.volume.is_none() && (u.wrap_r.is_some() || u.volume_size.span() != (0..0)) {
                    return Err(source.error_at(
                        &unit.span(),
                        "`wrap_r` and `volume_size` are used only with `volume`",
                    ));
                }
                if u.anisotropy < 1.0 || !u.anisotropy.is_finite() {
                    return Err(source.error_at(
                        &unit.span(),
                        format!("expected `anisotropy` of 1 or more, found {}", u.anisotropy),
                    ));
                }
                if let Some(p) = &u.projector {
                    if !(p.fov > 0.0 && p.fov < 180.0 && p.aspect > 0.0 && p.aspect.is_finite()) {
                        return Err(source.error_at(
                            &unit.span(),
                            format!(
                                "expected a projector `fov` between 0 and 180 degrees and a \
                                 positive `aspect`, found {} and {}",
                                p.fov, p.aspect
                            ),
                        ));
                    }
                    if p.position == p.target {
                        return Err(source.error_at(
                            &unit.span(),
                            "a projector's `position` and `target` must differ",
                        ));
                    }
                }
                if let Some(key) = u.combine_keys().first_given() {
                    if u.env != format::EnvMode::Combine {
                        return Err(source.error_at(
                            &unit.span(),
                            format!("`{key}` is used only with `env = \"combine\"`"),
                        ));
                    }
                }
                units.push(image);
            }
            // An OBJ whose MTL names a diffuse texture, given no unit of its
            // own, gets that texture on unit 0.
            if let (Some(m), true) = (&mesh, units.is_empty()) {
                if let Some(tex) = &m.diffuse_texture {
                    let span = o.mesh.as_ref().map(|m| m.span()).unwrap_or(0..0);
                    let image = assets::read_image(tex, parvo::MAX_TEXTURE_SIZE)
                        .map_err(|e| source.error_at(&span, format!("its MTL's map_Kd: {e}")))?;
                    units.push(UnitImage::Flat(image));
                    notes.push(format!(
                        "{}: texture unit 0 from the MTL's map_Kd `{}`",
                        path.display(),
                        tex.display()
                    ));
                }
            }
            meshes.push(mesh);
            images.push(units);
        }
        let mut tracks = Vec::new();
        if let Some(anim) = &file.animation {
            for track in &anim.tracks {
                let t = track.get_ref();
                let target = animate::Target::parse(&t.property, &file)
                    .and_then(|target| animate::check(target, &t.times, &t.values).map(|()| target))
                    .map_err(|m| source.error_at(&track.span(), m))?;
                tracks.push(animate::Track {
                    target,
                    times: t.times.clone(),
                    values: t.values.clone(),
                });
            }
        }
        Ok(Scene {
            path: path.to_path_buf(),
            file,
            meshes,
            images,
            tracks,
            notes,
        })
    }

    /// The number of frames of the animation (1 for a still scene).
    pub fn frame_count(&self) -> u32 {
        self.file.animation.as_ref().map_or(1, |a| a.frames.0)
    }

    /// Frames per second (24 for a still scene).
    pub fn fps(&self) -> f64 {
        self.file
            .animation
            .as_ref()
            .map_or(24.0, |a| a.fps.0 as f64)
    }

    /// The scene's state at frame `frame`.
    pub fn at_frame(&self, frame: u32) -> SceneFile {
        animate::at_time(&self.file, &self.tracks, frame as f64 / self.fps())
    }

    /// The picture size the file asks for.
    pub fn size(&self) -> (u32, u32) {
        let [w, h] = self.file.output.size;
        (w.0, h.0)
    }
}

/// GL_MAX_CLIP_PLANES.
const MAX_CLIP_PLANES: usize = parvo::raster::clip::MAX_CLIP_PLANES;

/// A plane is usable when finite with a normal (a, b, c) not zero.
fn plane_ok(p: &[f64; 4]) -> bool {
    p.iter().all(|c| c.is_finite()) && p[..3].iter().any(|&c| c != 0.0)
}

fn plane_message(p: &[f64; 4]) -> String {
    format!(
        "expected a clip plane [a, b, c, d] of finite numbers with (a, b, c) not zero, found {p:?}"
    )
}

/// The scene's own clip planes: at most GL_MAX_CLIP_PLANES, each usable.
fn check_clip_planes(source: &Source, file: &SceneFile) -> Result<(), SceneError> {
    if let Some(extra) = file.clip_planes.get(MAX_CLIP_PLANES) {
        return Err(source.error_at(
            &extra.span(),
            format!("too many clip planes: expected at most {MAX_CLIP_PLANES}"),
        ));
    }
    for p in &file.clip_planes {
        if !plane_ok(&p.get_ref().plane) {
            return Err(source.error_at(&p.span(), plane_message(&p.get_ref().plane)));
        }
    }
    Ok(())
}

/// At most one mirror, a `plane`, in a scene without a shadowing light,
/// leaving the last clip plane free for the reflection.
fn check_mirror(source: &Source, file: &SceneFile) -> Result<(), SceneError> {
    let mut mirrors = file.objects.iter().filter(|o| o.get_ref().mirror);
    let Some(first) = mirrors.next() else {
        return Ok(());
    };
    if let Some(second) = mirrors.next() {
        return Err(source.error_at(&second.span(), "only one object can be a mirror"));
    }
    if first.get_ref().shape != Some(format::Shape::Plane) {
        return Err(source.error_at(&first.span(), "a mirror must be a `plane`"));
    }
    if file.lights.iter().any(|l| l.get_ref().shadow.is_some()) {
        return Err(source.error_at(
            &first.span(),
            "a mirror cannot be combined with a shadow-casting light",
        ));
    }
    for o in &file.objects {
        let own = o
            .get_ref()
            .clip_planes
            .as_ref()
            .map_or(0, |p| p.get_ref().len());
        if file.clip_planes.len() + own >= MAX_CLIP_PLANES {
            return Err(source.error_at(
                &o.span(),
                format!(
                    "with a mirror, an object can have at most {} clip planes (the scene's and \
                     its own): the last is the mirror's",
                    MAX_CLIP_PLANES - 1
                ),
            ));
        }
    }
    Ok(())
}

fn check_camera(source: &Source, file: &SceneFile) -> Result<(), SceneError> {
    let c = &file.camera;
    let (near, far, fov) = (*c.near.get_ref(), *c.far.get_ref(), *c.fov.get_ref());
    if !(near.is_finite() && near > 0.0) {
        return Err(source.error_at(
            &c.near.span(),
            format!("expected a positive `near`, found {near}"),
        ));
    }
    if !(far.is_finite() && far > near) {
        return Err(source.error_at(
            &c.far.span(),
            format!("expected `far` greater than `near` ({near}), found {far}"),
        ));
    }
    if !(fov > 0.0 && fov < 180.0) {
        return Err(source.error_at(
            &c.fov.span(),
            format!("expected a field of view between 0 and 180 degrees, found {fov}"),
        ));
    }
    Ok(())
}
