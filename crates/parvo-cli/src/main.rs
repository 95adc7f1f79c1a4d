//! `parvo`: the command-line face of the parvo renderer.
//!
//! With no arguments it renders the gallery into `./gallery/`.

use parvo_cli::{bench, gallery, info, quality, render, view};

use anyhow::Result;
use clap::{Parser, Subcommand};
use std::path::PathBuf;

/// parvo — the OpenGL texture-mapping pipeline on the CPU.
#[derive(Parser, Debug)]
#[command(version, about)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Render the gallery of techniques into a directory (the default).
    Gallery {
        /// Where to write the PNGs.
        #[arg(long, default_value = "gallery")]
        out: PathBuf,
        /// Render only the pictures whose name contains this.
        #[arg(long)]
        only: Option<String>,
        /// List the pictures instead of rendering them.
        #[arg(long)]
        list: bool,
    },
    /// Render a scene file (docs/scene-format.md) to a PNG, a numbered PNG
    /// per frame of a range, or an animated GIF.
    Render {
        /// The scene file (TOML).
        scene: PathBuf,
        /// The output: OUT.png; with --frames, a name with #### for the
        /// frame number (out/frame_####.png); or OUT.gif for a loop.
        #[arg(short, long)]
        out: PathBuf,
        /// The picture size WxH (default: the scene's).
        #[arg(long, value_parser = render::parse_size)]
        size: Option<(u32, u32)>,
        /// Render threads (default: every core; the image is the same).
        #[arg(long)]
        threads: Option<usize>,
        /// The frames A..B (A to B-1) or A..=B (default: frame 0; a GIF
        /// gets the whole animation).
        #[arg(long, value_parser = render::FrameRange::parse)]
        frames: Option<render::FrameRange>,
    },
    /// Show a scene in a window: drag to orbit (right or shift-drag to
    /// pan), wheel to zoom; keys F min filter, A anisotropy, E area filter,
    /// P perspective/affine, M mip tint, W wireframe, T textures,
    /// L lighting, G fog, Space pause, R reset, Esc quit.
    View {
        /// The scene file (TOML).
        scene: PathBuf,
        /// The window's size WxH (default: the scene's).
        #[arg(long, value_parser = render::parse_size)]
        size: Option<(u32, u32)>,
        /// Draw --frames frames, save the last to FILE and close.
        #[arg(long)]
        screenshot: Option<PathBuf>,
        /// With --screenshot: the frames to draw (default 1).
        #[arg(long)]
        frames: Option<u32>,
        /// Render threads.
        #[arg(long)]
        threads: Option<usize>,
    },
    /// What this build offers: GL strings and extensions, limits, formats,
    /// SIMD paths, threads.
    Info,
    /// Time a fixed scene: the median frame time and Mpix/s.
    Bench {
        /// The scene: fill-flat, fill-nearest, fill-linear, plane-trilinear,
        /// plane-aniso16 or plane-ewa.
        #[arg(default_value = "fill-linear")]
        scene: String,
        /// Frames to time.
        #[arg(long, default_value_t = 100)]
        frames: usize,
        /// Framebuffer side in pixels.
        #[arg(long, default_value_t = 1024)]
        size: u32,
    },
    /// Minification filters against ground truth on a receding plane:
    /// RMSE, PSNR and time per frame, as markdown tables.
    Quality {
        /// Framebuffer side in pixels.
        #[arg(long, default_value_t = 512)]
        size: u32,
        /// Timed frames per filter (the median is reported).
        #[arg(long, default_value_t = 5)]
        frames: usize,
        /// Ground-truth subsamples per pixel side (n x n per pixel).
        #[arg(long, default_value_t = 32)]
        samples: u32,
        /// How the ground truth reads texels of level 0.
        #[arg(long, value_enum, default_value_t = quality::Reconstruction::Box)]
        truth: quality::Reconstruction,
        /// The textures to measure (repeatable; default both).
        #[arg(long = "texture", value_enum)]
        textures: Vec<quality::Pattern>,
        /// Write each filter's PNG and the ground truth's into this directory.
        #[arg(long)]
        out: Option<PathBuf>,
    },
}

fn main() -> std::process::ExitCode {
    match run(Cli::parse()) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            // The message and its causes, without a backtrace.
            eprintln!("parvo: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}

fn run(cli: Cli) -> Result<()> {
    match cli.command.unwrap_or(Command::Gallery {
        out: PathBuf::from("gallery"),
        only: None,
        list: false,
    }) {
        Command::Gallery { out, only, list } => gallery::run(&out, only.as_deref(), list),
        Command::Render {
            scene,
            out,
            size,
            threads,
            frames,
        } => render::run(&render::Options {
            scene,
            out,
            size,
            threads,
            frames,
        }),
        Command::Info => info::run(),
        Command::View {
            scene,
            size,
            screenshot,
            frames,
            threads,
        } => view::run(&view::Options {
            scene,
            size,
            screenshot,
            frames,
            threads,
        }),
        Command::Bench {
            scene,
            frames,
            size,
        } => bench::run(&scene, frames, size),
        Command::Quality {
            size,
            frames,
            samples,
            truth,
            textures,
            out,
        } => quality::run(&quality::Options {
            size,
            frames,
            samples,
            reconstruction: truth,
            patterns: if textures.is_empty() {
                vec![quality::Pattern::Checker, quality::Pattern::Text]
            } else {
                textures
            },
            out,
        }),
    }
}
