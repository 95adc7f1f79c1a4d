//! Writing framebuffers as PNG files, atomically: a PNG is written to a
//! temporary file beside its destination and renamed into place, so no
//! half-written file is ever left under the final name.

use anyhow::{Context as _, Result};
use parvo::Framebuffer;
use std::path::Path;

/// Writes the colour buffer of `fb` (alpha dropped, as a picture) to `path`.
pub fn write(fb: &Framebuffer, path: &Path) -> Result<()> {
    let rgba = fb.to_rgba8_top_down();
    let rgb: Vec<u8> = rgba
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    write_rgb(fb.width(), fb.height(), rgb, path)
}

/// Writes `width` x `height` RGB8 pixels, top row first, to `path`.
pub fn write_rgb(width: u32, height: u32, rgb: Vec<u8>, path: &Path) -> Result<()> {
    let img = image::RgbImage::from_raw(width, height, rgb).context("image size")?;
    let tmp = path.with_extension("png.tmp");
    let written = img
        .save_with_format(&tmp, image::ImageFormat::Png)
        .with_context(|| format!("cannot write {}", tmp.display()))
        .and_then(|()| {
            std::fs::rename(&tmp, path)
                .with_context(|| format!("cannot write {} (renaming into it)", path.display()))
        });
    if written.is_err() {
        // Nothing half-written is left behind.
        let _ = std::fs::remove_file(&tmp);
    }
    written
}
