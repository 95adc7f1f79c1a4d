//! `parvo bench`: frame times of fixed scenes, median over many frames
//! (the machines are shared and noisy: medians, not means).

use crate::gallery::common::textured_square;
use anyhow::{anyhow, Result};
use parvo::texture::{BaseFormat, MagFilter, MinFilter, PixelFormat, PixelType};
use parvo_gl::{Cap, ClearMask, Context, TexParam, TextureTarget};
use std::time::Instant;

use crate::minify::Filter;
use crate::plane::Plane;
use crate::quality::{self, Pattern};

/// The scenes `parvo bench` knows (fill-flat: the same quad untextured,
/// to separate rasterization from texturing; plane-*: the receding plane
/// of `parvo quality` with the checkerboard, minified).
pub const SCENES: [&str; 6] = [
    "fill-flat",
    "fill-nearest",
    "fill-linear",
    "plane-trilinear",
    "plane-aniso16",
    "plane-ewa",
];

/// A 1024x1024 full-screen quad with a 256x256 texture repeated 3 times
/// (magnified), the scene of `bench/fill_quad.c`.
fn fill_scene(filter: (MinFilter, MagFilter), size: u32) -> Result<Context> {
    let mut gl = Context::new(size, size)?;
    let n = 256u32;
    let tex: Vec<u8> = (0..n * n)
        .flat_map(|i| {
            let (x, y) = (i % n, i / n);
            [
                (x * 255 / n) as u8,
                (y * 255 / n) as u8,
                (((x / 16 + y / 16) % 2) * 255) as u8,
                255,
            ]
        })
        .collect();
    let name = gl.gen_textures(1)?[0];
    gl.bind_texture(TextureTarget::Texture2D, name)?;
    gl.tex_image_2d(
        TextureTarget::Texture2D,
        0,
        BaseFormat::Rgba,
        n as i32,
        n as i32,
        0,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        Some(&tex),
    )?;
    gl.tex_parameter(TextureTarget::Texture2D, TexParam::MinFilter(filter.0))?;
    gl.tex_parameter(TextureTarget::Texture2D, TexParam::MagFilter(filter.1))?;
    gl.enable(Cap::Texture2D)?;
    Ok(gl)
}

fn fill_frame(gl: &mut Context) -> Result<()> {
    gl.clear(ClearMask::COLOR)?;
    textured_square(gl, [0.0, 0.0, 3.0, 3.0])?;
    gl.finish()?;
    Ok(())
}

/// Times `frames` frames of `frame` and returns the sorted frame times.
fn time_frames(frames: usize, mut frame: impl FnMut() -> Result<()>) -> Result<Vec<f64>> {
    frame()?;
    let mut times = Vec::with_capacity(frames.max(1));
    for _ in 0..frames.max(1) {
        let t0 = Instant::now();
        frame()?;
        times.push(t0.elapsed().as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    Ok(times)
}

/// The filter of a `plane-*` scene.
fn plane_filter(scene: &str) -> Option<Filter> {
    match scene {
        "plane-trilinear" => Some(Filter::LinearMipmapLinear),
        "plane-aniso16" => Some(Filter::Aniso16),
        "plane-ewa" => Some(Filter::Ewa),
        _ => None,
    }
}

/// A bench scene, ready to draw frame after frame.
pub struct Scene {
    gl: Context,
    kind: SceneKind,
    /// Pixels the scene draws per frame.
    pub covered: f64,
}

enum SceneKind {
    Fill,
    Plane(Box<Plane>),
}

impl Scene {
    /// The scene `name` (one of [`SCENES`]) at `size` x `size`.
    pub fn new(name: &str, size: u32) -> Result<Scene> {
        if let Some(filter) = plane_filter(name) {
            let plane = Plane::new(size, size);
            let mut gl = quality::scene_context(size, Pattern::Checker)?;
            filter.apply(&mut gl)?;
            let covered = (0..size)
                .flat_map(|y| (0..size).map(move |x| (x, y)))
                .filter(|&(x, y)| plane.covers_centre(x, y))
                .count() as f64;
            return Ok(Scene {
                gl,
                kind: SceneKind::Plane(Box::new(plane)),
                covered,
            });
        }
        let filter = match name {
            "fill-flat" | "fill-nearest" => (MinFilter::Nearest, MagFilter::Nearest),
            "fill-linear" => (MinFilter::Linear, MagFilter::Linear),
            _ => {
                return Err(anyhow!(
                    "unknown scene {name:?}; scenes: {}",
                    SCENES.join(", ")
                ))
            }
        };
        let mut gl = fill_scene(filter, size)?;
        if name == "fill-flat" {
            gl.disable(Cap::Texture2D)?;
        }
        Ok(Scene {
            gl,
            kind: SceneKind::Fill,
            covered: size as f64 * size as f64,
        })
    }

    /// Draws one frame (clear, draw, finish).
    pub fn frame(&mut self) -> Result<()> {
        match &self.kind {
            SceneKind::Fill => fill_frame(&mut self.gl),
            SceneKind::Plane(plane) => quality::frame(&mut self.gl, plane),
        }
    }
}

/// Runs `scene` for `frames` frames at `size`x`size` (after one untimed
/// frame) and prints the median.
pub fn run(scene: &str, frames: usize, size: u32) -> Result<()> {
    let mut s = Scene::new(scene, size)?;
    let times = time_frames(frames, || s.frame())?;
    let covered = s.covered;
    let median = times[times.len() / 2];
    let pixels = size as f64 * size as f64;
    println!(
        "{scene}: median {:.3} ms/frame, {:.1} Mpix/s of framebuffer, {:.1} Mpix/s drawn \
         ({:.0}% covered; {} frames, {} threads, {:?} kernels)",
        median * 1e3,
        pixels / median / 1e6,
        covered / median / 1e6,
        100.0 * covered / pixels,
        times.len(),
        rayon_threads(),
        parvo::cpu::Isa::detect()
    );
    Ok(())
}

/// The threads the tiles are drawn on (RAYON_NUM_THREADS, else the cores).
fn rayon_threads() -> usize {
    rayon::current_num_threads()
}
