//! Every example scene under `scenes/` renders, and its picture matches
//! the golden PNG under `scenes/golden/` within the stated tolerance:
//! no channel of any pixel differs by more than [`TOLERANCE`] levels of
//! 255. parvo's images are the same bit for bit for every thread count and
//! instruction set, so on one build the match is exact; the tolerance
//! leaves room only for the platform's `powf` in specular lighting.
//! `PARVO_BLESS=1` rewrites the goldens (then look at them).

use parvo_cli::scene::{Overrides, Renderer, Scene};
use std::path::{Path, PathBuf};

/// The largest difference allowed in any channel.
const TOLERANCE: u8 = 2;

fn scenes_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes")
}

/// The example scenes, sorted.
fn scene_files() -> Vec<PathBuf> {
    let mut all: Vec<PathBuf> = std::fs::read_dir(scenes_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    all.sort();
    all
}

/// RGB8 rows, top first, of `scene` at frame `frame` and its own size.
fn render(scene: &Scene, frame: u32) -> (u32, u32, Vec<u8>) {
    let (w, h) = scene.size();
    let mut r = Renderer::new(scene, w, h).unwrap();
    r.draw(scene, &scene.at_frame(frame), &Overrides::default())
        .unwrap();
    let rgb =
        r.gl.framebuffer()
            .to_rgba8_top_down()
            .chunks_exact(4)
            .flat_map(|p| [p[0], p[1], p[2]])
            .collect();
    (w, h, rgb)
}

fn check(name: &str, w: u32, h: u32, rgb: Vec<u8>) -> Result<(), String> {
    let golden = scenes_dir().join("golden").join(format!("{name}.png"));
    if std::env::var_os("PARVO_BLESS").is_some() {
        std::fs::create_dir_all(golden.parent().unwrap()).unwrap();
        image::RgbImage::from_raw(w, h, rgb)
            .unwrap()
            .save(&golden)
            .unwrap();
        return Ok(());
    }
    let want = image::open(&golden)
        .map_err(|e| format!("{name}: no golden {}: {e}", golden.display()))?
        .to_rgb8();
    if want.dimensions() != (w, h) {
        return Err(format!(
            "{name}: golden is {:?}, rendered {w}x{h}",
            want.dimensions()
        ));
    }
    let (mut worst, mut count) = (0u8, 0usize);
    for (a, b) in want.as_raw().iter().zip(&rgb) {
        let d = a.abs_diff(*b);
        worst = worst.max(d);
        count += usize::from(d > TOLERANCE);
    }
    if worst > TOLERANCE {
        let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("{name}.actual.png"));
        image::RgbImage::from_raw(w, h, rgb)
            .unwrap()
            .save(&out)
            .unwrap();
        return Err(format!(
            "{name}: {count} channels differ by more than {TOLERANCE} (worst {worst}); \
             the render is at {}",
            out.display()
        ));
    }
    Ok(())
}

#[test]
fn every_example_scene_matches_its_golden() {
    let files = scene_files();
    assert!(files.len() >= 6, "{files:?}");
    let mut failures = Vec::new();
    for path in files {
        let scene = Scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
        let (w, h, rgb) = render(&scene, 0);
        if let Err(e) = check(&stem, w, h, rgb) {
            failures.push(e);
        }
        // An animated scene is checked in the middle of its loop too.
        if scene.frame_count() > 1 {
            let mid = scene.frame_count() / 2;
            let (w, h, rgb) = render(&scene, mid);
            if let Err(e) = check(&format!("{stem}.frame{mid}"), w, h, rgb) {
                failures.push(e);
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn every_golden_has_its_scene() {
    let stems: Vec<String> = scene_files()
        .iter()
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    for entry in std::fs::read_dir(scenes_dir().join("golden")).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().into_owned();
        let stem = name.split('.').next().unwrap();
        assert!(stems.iter().any(|s| s == stem), "{name} has no scene");
    }
}

#[test]
fn an_animated_frame_differs_from_the_first() {
    let scene = Scene::load(&scenes_dir().join("animated.toml")).unwrap();
    assert!(scene.frame_count() > 1);
    assert_ne!(render(&scene, 0).2, render(&scene, 3).2);
}
