//! `parvo render` as a user runs it: the files it writes, frame ranges,
//! threads, GIFs, and bad input (a clear message, a non-zero exit and
//! nothing half-written).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn parvo(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_parvo"))
        .args(args)
        .output()
        .expect("run parvo")
}

fn folder(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("render_cli")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn scene(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenes")
        .join(name)
        .to_string_lossy()
        .into_owned()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The files in `dir`, sorted.
fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// Expects failure with `words` in standard error.
fn fails(out: &Output, words: &[&str]) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "succeeded; stderr: {err}");
    for w in words {
        assert!(err.contains(w), "`{w}` not in: {err}");
    }
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn render_writes_the_scene_at_the_requested_size() {
    let dir = folder("size");
    let out = dir.join("shapes.png");
    let run = parvo(&[
        "render",
        &scene("shapes.toml"),
        "-o",
        s(&out),
        "--size",
        "64x48",
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        stdout.contains("wrote") && stdout.contains("64x48"),
        "{stdout}"
    );
    let img = image::open(&out).unwrap().to_rgb8();
    assert_eq!(img.dimensions(), (64, 48));
    assert_eq!(listing(&dir), ["shapes.png"]);
}

#[test]
fn the_image_is_the_same_for_any_thread_count() {
    let dir = folder("threads");
    let mut images = Vec::new();
    for n in ["1", "3"] {
        let out = dir.join(format!("t{n}.png"));
        let run = parvo(&[
            "render",
            &scene("shapes.toml"),
            "-o",
            s(&out),
            "--threads",
            n,
        ]);
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
        images.push(image::open(&out).unwrap().to_rgb8().into_raw());
    }
    assert_eq!(images[0], images[1]);
}

#[test]
fn frames_in_two_ranges_equal_the_same_frames_in_one() {
    let dir = folder("ranges");
    let (one, two) = (dir.join("one"), dir.join("two"));
    let pattern = |d: &Path| d.join("frame_####.png").to_string_lossy().into_owned();
    let anim = scene("animated.toml");
    for (d, range) in [(&one, "0..12"), (&two, "0..5"), (&two, "5..=11")] {
        let run = parvo(&[
            "render",
            &anim,
            "-o",
            &pattern(d),
            "--frames",
            range,
            "--size",
            "48x36",
        ]);
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
    }
    let names = listing(&one);
    assert_eq!(names.len(), 12);
    assert_eq!(names[0], "frame_0000.png");
    assert_eq!(names[11], "frame_0011.png");
    assert_eq!(listing(&two), names);
    let mut distinct = std::collections::HashSet::new();
    for n in &names {
        let a = std::fs::read(one.join(n)).unwrap();
        let b = std::fs::read(two.join(n)).unwrap();
        assert!(a == b, "{n} differs between the ranges");
        distinct.insert(a);
    }
    // The animation moves: the frames are not all one picture.
    assert!(distinct.len() > 6);
}

#[test]
fn a_gif_holds_the_whole_loop() {
    use image::AnimationDecoder;
    let dir = folder("gif");
    let out = dir.join("loop.gif");
    let run = parvo(&[
        "render",
        &scene("animated.toml"),
        "-o",
        s(&out),
        "--size",
        "40x30",
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let file = std::io::BufReader::new(std::fs::File::open(&out).unwrap());
    let frames = image::codecs::gif::GifDecoder::new(file)
        .unwrap()
        .into_frames()
        .collect_frames()
        .unwrap();
    assert_eq!(frames.len(), 12);
    assert_eq!(frames[0].buffer().dimensions(), (40, 30));
    assert_eq!(listing(&dir), ["loop.gif"]);
}

#[test]
fn bad_frame_ranges_and_sizes_are_refused() {
    let dir = folder("bad_ranges");
    let out = dir.join("f_####.png");
    let anim = scene("animated.toml");
    fails(
        &parvo(&["render", &anim, "-o", s(&out), "--frames", "5..2"]),
        &["backwards"],
    );
    fails(
        &parvo(&["render", &anim, "-o", s(&out), "--frames", "3..3"]),
        &["empty"],
    );
    fails(
        &parvo(&["render", &anim, "-o", s(&out), "--frames", "x"]),
        &["expected A..B"],
    );
    fails(
        &parvo(&["render", &anim, "-o", s(&out), "--size", "0x10"]),
        &["expected WxH"],
    );
    fails(
        &parvo(&["render", &anim, "-o", s(&out), "--threads", "0"]),
        &["at least 1"],
    );
    let flat = dir.join("flat.png");
    fails(
        &parvo(&["render", &anim, "-o", s(&flat), "--frames", "0..3"]),
        &["put #### in the name"],
    );
    assert!(listing(&dir).is_empty(), "{:?}", listing(&dir));
}

#[test]
fn missing_and_broken_inputs_fail_cleanly() {
    let dir = folder("bad_inputs");
    let out = dir.join("out.png");
    fails(
        &parvo(&["render", s(&dir.join("none.toml")), "-o", s(&out)]),
        &["none.toml", "cannot read the scene file"],
    );
    std::fs::write(dir.join("broken.png"), b"\x89PNG\r\n\x1a\nnot really").unwrap();
    std::fs::write(
        dir.join("scene.toml"),
        "[camera]\neye = [0, 0, 3]\n[[object]]\nshape = \"cube\"\n[[object.texture]]\nimage = \"broken.png\"\n",
    )
    .unwrap();
    fails(
        &parvo(&["render", s(&dir.join("scene.toml")), "-o", s(&out)]),
        &["scene.toml:6:9:", "broken.png", "not a valid image"],
    );
    assert!(!out.exists());
}

#[test]
fn an_output_that_cannot_be_written_leaves_nothing() {
    let dir = folder("unwritable");
    // A path under a regular file, and a path that is a folder.
    std::fs::write(dir.join("file"), b"x").unwrap();
    let under_file = dir.join("file").join("out.png");
    fails(
        &parvo(&["render", &scene("shapes.toml"), "-o", s(&under_file)]),
        &["cannot"],
    );
    let folder_out = dir.join("a_folder");
    std::fs::create_dir(&folder_out).unwrap();
    fails(
        &parvo(&["render", &scene("shapes.toml"), "-o", s(&folder_out)]),
        &["cannot write"],
    );
    assert_eq!(listing(&dir), ["a_folder", "file"]);
    assert!(listing(&folder_out).is_empty());
    fails(
        &parvo(&["render", &scene("animated.toml"), "-o", s(&folder_out)]),
        &["cannot write"],
    );
    let gif_in_folder = dir.join("g.gif");
    std::fs::create_dir(&gif_in_folder).unwrap();
    fails(
        &parvo(&[
            "render",
            &scene("animated.toml"),
            "-o",
            s(&gif_in_folder),
            "--size",
            "8x8",
        ]),
        &["renaming into"],
    );
    assert_eq!(listing(&dir), ["a_folder", "file", "g.gif"]);
    assert!(listing(&folder_out).is_empty() && listing(&gif_in_folder).is_empty());
}
