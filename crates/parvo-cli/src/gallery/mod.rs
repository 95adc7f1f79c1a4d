//! The gallery: one picture per technique, each drawn through the
//! GL-shaped Rust API exactly as a GL 1.x program would draw it.

pub(crate) mod bump_textures;
mod bump_wall;
pub(crate) mod common;
pub(crate) mod cube_map;
mod env;
pub(crate) mod env_map;
mod filters;
pub mod index;
mod lecture;
mod lecture_mipmap;
mod minification;
pub(crate) mod mipmaps;
mod multitexture;
mod orange;
mod per_pixel;
mod perspective;
mod points_lines;
pub(crate) mod projector;
mod shadow;
pub(crate) mod shapes;
pub(crate) mod solid;
mod texgen;
mod wrap;

use anyhow::{anyhow, Context as _, Result};
use parvo_gl::{Context, GlResult};
use std::path::Path;

/// One gallery picture.
pub struct Picture {
    /// File stem of the PNG.
    pub name: &'static str,
    /// What it shows.
    pub about: &'static str,
    /// Width and height in pixels.
    pub size: (u32, u32),
    /// Draws the picture into a fresh context of `size`.
    pub render: fn(&mut Context) -> GlResult,
}

/// Every picture, in gallery order.
pub fn pictures() -> Vec<Picture> {
    let mut all = vec![
        lecture::PICTURE,
        perspective::PICTURE,
        filters::MAGNIFICATION,
        minification::CHECKER,
        minification::TEXT,
        mipmaps::TINTED,
        mipmaps::LAYOUT,
        lecture_mipmap::PICTURE,
    ];
    all.extend(wrap::pictures());
    all.extend(env::pictures());
    all.extend([
        projector::SLIDE,
        projector::SPOTLIGHT,
        texgen::STRIPES,
        texgen::SPHERE_MAP,
        multitexture::LIGHT_MAP,
        multitexture::DOT3,
        orange::LECTURE_ORANGE,
        bump_wall::BUMP_VS_PLAIN,
        per_pixel::PER_VERTEX_VS_PER_PIXEL,
        shadow::PICTURE,
        points_lines::PICTURE,
        cube_map::REFLECTION,
        env_map::PICTURE,
        solid::PICTURE,
    ]);
    all
}

/// Renders one picture into a new framebuffer.
pub fn render(p: &Picture) -> Result<Context> {
    let mut gl = Context::new(p.size.0, p.size.1)?;
    (p.render)(&mut gl).map_err(|e| anyhow!("{}: {e}", p.name))?;
    if let Some(e) = gl.get_error() {
        return Err(anyhow!("{}: GL error left pending: {e}", p.name));
    }
    Ok(gl)
}

/// `parvo gallery`: renders the pictures whose name contains `only` (all
/// when `None`) into `out`, printing each file written.
pub fn run(out: &Path, only: Option<&str>, list: bool) -> Result<()> {
    let all = pictures();
    let chosen: Vec<&Picture> = all
        .iter()
        .filter(|p| only.is_none_or(|o| p.name.contains(o)))
        .collect();
    if list {
        for p in &chosen {
            println!("{:<28} {}x{}  {}", p.name, p.size.0, p.size.1, p.about);
        }
        return Ok(());
    }
    if chosen.is_empty() {
        return Err(anyhow!(
            "no gallery picture matches {:?}",
            only.unwrap_or("")
        ));
    }
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let mut summary = crate::progress::Summary::new();
    let bar = crate::progress::bar(chosen.len() as u64, "pictures");
    for p in &chosen {
        bar.set_message(p.name);
        let gl = render(p)?;
        let path = out.join(format!("{}.png", p.name));
        crate::png::write(gl.framebuffer(), &path)?;
        bar.println(format!(
            "wrote {}  ({}x{})",
            path.display(),
            p.size.0,
            p.size.1
        ));
        summary.wrote(path.display().to_string());
        bar.inc(1);
    }
    bar.finish_and_clear();
    // The page lists every picture whose PNG is in the folder now: those
    // just written and those of earlier runs.
    let present: Vec<&Picture> = all
        .iter()
        .filter(|p| out.join(format!("{}.png", p.name)).is_file())
        .collect();
    let page = out.join("index.html");
    write_atomically(&page, index::html(&present).as_bytes())?;
    summary.wrote(page.display().to_string());
    println!("{}", summary.line());
    Ok(())
}

/// Writes `bytes` to a temporary file beside `path`, then renames it in.
fn write_atomically(path: &Path, bytes: &[u8]) -> Result<()> {
    let tmp = path.with_extension("html.tmp");
    let written = std::fs::write(&tmp, bytes)
        .with_context(|| format!("cannot write {}", tmp.display()))
        .and_then(|()| {
            std::fs::rename(&tmp, path).with_context(|| format!("cannot write {}", path.display()))
        });
    if written.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    written
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_picture_renders_without_gl_errors_and_is_not_blank() {
        for p in pictures() {
            let gl = render(&p).unwrap();
            let fb = gl.framebuffer();
            let first = fb.pixel(0, 0);
            let varied = (0..fb.height())
                .step_by(7)
                .any(|y| (0..fb.width()).step_by(7).any(|x| fb.pixel(x, y) != first));
            assert!(varied, "{} is a flat colour", p.name);
        }
    }

    #[test]
    fn names_are_unique() {
        let mut names: Vec<_> = pictures().iter().map(|p| p.name).collect();
        names.sort();
        let n = names.len();
        names.dedup();
        assert_eq!(n, names.len());
    }
}
