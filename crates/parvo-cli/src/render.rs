//! `parvo render`: a scene file to a PNG, a numbered PNG per frame of a
//! range, or an animated GIF; every file written to a temporary name and
//! renamed into place.

use crate::progress::{self, Summary};
use crate::scene::{Overrides, Renderer, Scene};
use anyhow::{anyhow, bail, Context as _, Result};
use std::path::{Path, PathBuf};

/// A half-open range of frames `start .. end` (`A..=B` is `A .. B+1`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FrameRange {
    /// The first frame.
    pub start: u32,
    /// One past the last frame.
    pub end: u32,
}

impl FrameRange {
    /// Parses `A..B` (frames A to B−1) or `A..=B` (A to B); a backwards or
    /// empty range is an error saying so.
    pub fn parse(text: &str) -> Result<FrameRange> {
        let bad = || anyhow!("bad frame range `{text}`: expected A..B or A..=B, e.g. 0..48");
        let (a, b, inclusive) = if let Some((a, b)) = text.split_once("..=") {
            (a, b, true)
        } else if let Some((a, b)) = text.split_once("..") {
            (a, b, false)
        } else {
            return Err(bad());
        };
        let start: u32 = a.trim().parse().map_err(|_| bad())?;
        let b: u32 = b.trim().parse().map_err(|_| bad())?;
        let end = if inclusive {
            b.checked_add(1).ok_or_else(bad)?
        } else {
            b
        };
        if end < start {
            bail!("frame range `{text}` is backwards: it ends before it starts");
        }
        if end == start {
            bail!("frame range `{text}` is empty: it has no frames");
        }
        Ok(FrameRange { start, end })
    }

    /// The number of frames.
    pub fn len(&self) -> u32 {
        self.end - self.start
    }

    /// Always false: a parsed range has a frame.
    pub fn is_empty(&self) -> bool {
        self.end == self.start
    }
}

/// What `parvo render` was asked.
#[derive(Debug, Clone)]
pub struct Options {
    /// The scene file.
    pub scene: PathBuf,
    /// The output: `x.png`, `dir/frame_####.png` with a range, or `x.gif`.
    pub out: PathBuf,
    /// Overrides the scene's size.
    pub size: Option<(u32, u32)>,
    /// Render threads (default: every core).
    pub threads: Option<usize>,
    /// The frames (default: frame 0, or the whole animation for a GIF).
    pub frames: Option<FrameRange>,
}

/// Parses `WxH`.
pub fn parse_size(text: &str) -> Result<(u32, u32)> {
    let bad = || anyhow!("bad size `{text}`: expected WxH, e.g. 640x480, each 1 to 16384");
    let (w, h) = text.split_once(['x', 'X']).ok_or_else(bad)?;
    let (w, h): (u32, u32) = (w.parse().map_err(|_| bad())?, h.parse().map_err(|_| bad())?);
    let max = parvo::MAX_TEXTURE_SIZE;
    if w == 0 || h == 0 || w > max || h > max {
        return Err(bad());
    }
    Ok((w, h))
}

/// `out` with its run of `#` replaced by `frame`, zero-padded to the
/// run's length.
pub fn frame_path(out: &Path, frame: u32) -> PathBuf {
    let text = out.to_string_lossy();
    let Some(start) = text.find('#') else {
        return out.to_path_buf();
    };
    let run = text[start..].chars().take_while(|&c| c == '#').count();
    let number = format!("{frame:0run$}");
    PathBuf::from(format!(
        "{}{number}{}",
        &text[..start],
        &text[start + run..]
    ))
}

fn is_gif(out: &Path) -> bool {
    out.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("gif"))
}

/// Runs `parvo render`.
pub fn run(o: &Options) -> Result<()> {
    let pool = thread_pool(o.threads)?;
    pool.install(|| render(o))
}

/// A rayon pool of `threads` (every core when `None`).
pub fn thread_pool(threads: Option<usize>) -> Result<rayon::ThreadPool> {
    if threads == Some(0) {
        bail!("--threads must be at least 1");
    }
    let mut b = rayon::ThreadPoolBuilder::new();
    if let Some(n) = threads {
        b = b.num_threads(n);
    }
    b.build().context("starting the render threads")
}

fn render(o: &Options) -> Result<()> {
    let scene = Scene::load(&o.scene)?;
    for note in &scene.notes {
        eprintln!("parvo: note: {note}");
    }
    let (w, h) = o.size.unwrap_or(scene.size());
    let gif = is_gif(&o.out);
    let numbered = o.out.to_string_lossy().contains('#');
    let frames = match o.frames {
        Some(r) => r,
        None if gif => FrameRange {
            start: 0,
            end: scene.frame_count(),
        },
        None => FrameRange { start: 0, end: 1 },
    };
    if !gif && !numbered && frames.len() > 1 {
        bail!(
            "{} frames would all be written to `{}`: put #### in the name for the frame number \
             (e.g. out/frame_####.png) or write a .gif",
            frames.len(),
            o.out.display()
        );
    }
    if let Some(dir) = o.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("cannot create the output folder `{}`", dir.display()))?;
    }
    let mut renderer = Renderer::new(&scene, w, h)?;
    let mut summary = Summary::new();
    let bar = progress::bar(frames.len() as u64, "frames");
    let mut gif_frames = Vec::new();
    for frame in frames.start..frames.end {
        let state = scene.at_frame(frame);
        renderer.draw(&scene, &state, &Overrides::default())?;
        let fb = renderer.gl.framebuffer();
        if gif {
            gif_frames.push(fb.to_rgba8_top_down());
        } else {
            let path = frame_path(&o.out, frame);
            crate::png::write(fb, &path)?;
            summary.wrote(path.display().to_string());
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    if gif {
        write_gif(&o.out, w, h, scene.fps(), gif_frames)?;
        summary.wrote(o.out.display().to_string());
    }
    println!("{} ({w}x{h})", summary.line());
    Ok(())
}

/// Writes RGBA8 top-down frames as a looping animated GIF at `fps`,
/// through a temporary file renamed into place.
pub fn write_gif(out: &Path, w: u32, h: u32, fps: f64, frames: Vec<Vec<u8>>) -> Result<()> {
    use image::codecs::gif::{GifEncoder, Repeat};
    let tmp = out.with_extension("gif.tmp");
    let result = (|| -> Result<()> {
        let file = std::fs::File::create(&tmp)
            .with_context(|| format!("cannot write `{}`", tmp.display()))?;
        let mut enc = GifEncoder::new_with_speed(std::io::BufWriter::new(file), 10);
        enc.set_repeat(Repeat::Infinite)?;
        let delay = image::Delay::from_numer_denom_ms((1000.0 / fps).round().max(10.0) as u32, 1);
        for rgba in frames {
            let img = image::RgbaImage::from_raw(w, h, rgba).context("frame size")?;
            enc.encode_frame(image::Frame::from_parts(img, 0, 0, delay))
                .with_context(|| format!("encoding `{}`", tmp.display()))?;
        }
        drop(enc);
        std::fs::rename(&tmp, out)
            .with_context(|| format!("cannot write `{}` (renaming into it)", out.display()))
    })();
    if result.is_err() {
        // Nothing half-written is left behind.
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_ranges_parse_half_open_and_inclusive() {
        assert_eq!(
            FrameRange::parse("0..4").unwrap(),
            FrameRange { start: 0, end: 4 }
        );
        assert_eq!(
            FrameRange::parse("2..=4").unwrap(),
            FrameRange { start: 2, end: 5 }
        );
        let e = FrameRange::parse("5..2").unwrap_err().to_string();
        assert!(e.contains("backwards"), "{e}");
        let e = FrameRange::parse("3..3").unwrap_err().to_string();
        assert!(e.contains("empty"), "{e}");
        assert!(FrameRange::parse("a..b").is_err());
        assert!(FrameRange::parse("7").is_err());
        assert!(FrameRange::parse("0..=4294967295").is_err());
    }

    #[test]
    fn frame_paths_pad_to_the_run_of_hashes() {
        assert_eq!(
            frame_path(Path::new("out/f_####.png"), 7),
            PathBuf::from("out/f_0007.png")
        );
        assert_eq!(
            frame_path(Path::new("f#.png"), 123),
            PathBuf::from("f123.png")
        );
        assert_eq!(frame_path(Path::new("a.png"), 3), PathBuf::from("a.png"));
    }

    #[test]
    fn sizes_parse_and_refuse_out_of_range() {
        assert_eq!(parse_size("64x48").unwrap(), (64, 48));
        assert!(parse_size("0x5").is_err());
        assert!(parse_size("16385x1").is_err());
        assert!(parse_size("64").is_err());
    }
}
