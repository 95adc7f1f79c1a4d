//! `parvo view` under Xvfb: a real window, drawn for N frames, whose
//! screenshot equals `parvo render` of the same scene at the same size.
//!
//! The test starts its own `Xvfb` (choosing a free display with
//! `-displayfd`). Where Xvfb is not installed it skips, unless
//! `PARVO_REQUIRE_XVFB=1` (set by `.ci/run`), where it fails.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// A running Xvfb, ended when dropped.
struct Xvfb {
    child: Child,
    display: String,
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Starts Xvfb, or says why it could not (the test then skips or fails).
fn start_xvfb() -> Result<Xvfb, String> {
    let mut child = Command::new("Xvfb")
        .args([
            "-displayfd",
            "1",
            "-screen",
            "0",
            "640x480x24",
            "-nolisten",
            "tcp",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .map_err(|e| format!("cannot start Xvfb: {e}"))?;
    let mut line = String::new();
    let stdout = child.stdout.take().ok_or("no stdout from Xvfb")?;
    BufReader::new(stdout)
        .read_line(&mut line)
        .map_err(|e| format!("reading Xvfb's display: {e}"))?;
    let number = line.trim();
    if number.is_empty() || !number.chars().all(|c| c.is_ascii_digit()) {
        let _ = child.kill();
        let _ = child.wait();
        return Err(format!("Xvfb gave no display number ({line:?})"));
    }
    Ok(Xvfb {
        display: format!(":{number}"),
        child,
    })
}

/// Xvfb, or `None` to skip on a machine without it (never in CI).
fn xvfb() -> Option<Xvfb> {
    match start_xvfb() {
        Ok(x) => Some(x),
        Err(why) if std::env::var("PARVO_REQUIRE_XVFB").as_deref() == Ok("1") => {
            panic!("PARVO_REQUIRE_XVFB=1 but {why}")
        }
        Err(why) => {
            eprintln!("skipping the viewer test: {why}");
            None
        }
    }
}

fn scene(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenes")
        .join(name)
        .to_string_lossy()
        .into_owned()
}

/// Runs parvo with `args` (and DISPLAY), ending it if it hangs.
fn parvo(args: &[&str], display: Option<&str>) -> std::process::Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_parvo"));
    cmd.args(args).stdout(Stdio::piped()).stderr(Stdio::piped());
    match display {
        Some(d) => cmd.env("DISPLAY", d),
        None => cmd.env_remove("DISPLAY"),
    };
    let mut child = cmd.spawn().unwrap();
    let deadline = Instant::now() + Duration::from_secs(120);
    while child.try_wait().unwrap().is_none() {
        if Instant::now() > deadline {
            let _ = child.kill();
            panic!("parvo {args:?} did not finish");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    child.wait_with_output().unwrap()
}

fn pixels(path: &Path) -> (u32, u32, Vec<u8>) {
    let img = image::open(path).unwrap().to_rgb8();
    (img.width(), img.height(), img.into_raw())
}

fn dir(test: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("viewer_xvfb")
        .join(test);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn the_viewers_screenshot_equals_parvo_render() {
    let Some(x) = xvfb() else { return };
    let d = dir("screenshot");
    // A still scene after several frames, and an animated one at the
    // frame its screenshot was taken (frames 0, 1, 2, 3: the last is 3).
    for (name, frames, render_frames) in
        [("shapes.toml", "3", "0..1"), ("animated.toml", "4", "3..4")]
    {
        let shot = d.join(format!("{name}.view.png"));
        let run = parvo(
            &[
                "view",
                &scene(name),
                "--size",
                "96x64",
                "--screenshot",
                shot.to_str().unwrap(),
                "--frames",
                frames,
            ],
            Some(&x.display),
        );
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
        let rendered = d.join(format!("{name}.render.####.png"));
        let run = parvo(
            &[
                "render",
                &scene(name),
                "--size",
                "96x64",
                "-o",
                rendered.to_str().unwrap(),
                "--frames",
                render_frames,
            ],
            None,
        );
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
        let start = render_frames.split("..").next().unwrap();
        let rendered = d.join(format!("{name}.render.{:0>4}.png", start));
        let (a, b) = (pixels(&shot), pixels(&rendered));
        assert_eq!((a.0, a.1), (96, 64));
        assert!(
            a == b,
            "{name}: the viewer's screenshot differs from parvo render"
        );
    }
}

#[test]
fn the_viewer_without_a_display_fails_clearly() {
    let d = dir("no_display").join("none.png");
    let run = parvo(
        &[
            "view",
            &scene("shapes.toml"),
            "--screenshot",
            d.to_str().unwrap(),
        ],
        None,
    );
    assert!(!run.status.success());
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(err.contains("cannot open a window"), "{err}");
    assert!(!d.exists());
    let run = parvo(&["view", &scene("shapes.toml"), "--frames", "3"], None);
    assert!(String::from_utf8_lossy(&run.stderr).contains("--frames needs --screenshot"));
}
