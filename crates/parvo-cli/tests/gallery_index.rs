//! `parvo gallery` writes index.html beside the PNGs, and the page
//! references only files that exist.

use parvo_cli::gallery::index::image_sources;
use std::path::Path;
use std::process::Command;

fn gallery(out: &Path, only: Option<&str>) {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_parvo"));
    cmd.args(["gallery", "--out", out.to_str().unwrap()]);
    if let Some(o) = only {
        cmd.args(["--only", o]);
    }
    let run = cmd.output().unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(stdout.contains("index.html"), "{stdout}");
}

/// The page's image sources, each checked to exist beside it.
fn sources(out: &Path) -> Vec<String> {
    let page = std::fs::read_to_string(out.join("index.html")).unwrap();
    let srcs = image_sources(&page);
    for src in &srcs {
        assert!(!src.contains('/') && !src.contains(".."), "{src}");
        assert!(
            out.join(src).is_file(),
            "index.html references missing {src}"
        );
    }
    for href in page.split("href=\"").skip(1) {
        let target = href.split('"').next().unwrap();
        assert!(
            out.join(target).exists(),
            "index.html links to missing {target}"
        );
    }
    srcs
}

#[test]
fn index_references_every_picture_and_only_files_that_exist() {
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("gallery_index");
    let _ = std::fs::remove_dir_all(&out);
    // A partial run first: the page lists only what is there.
    gallery(&out, Some("wrap_"));
    let partial = sources(&out);
    assert_eq!(partial.len(), 5, "{partial:?}");
    assert!(partial.iter().all(|s| s.starts_with("wrap_")));
    // The whole gallery: every picture, once.
    gallery(&out, None);
    let all = sources(&out);
    let pictures = parvo_cli::gallery::pictures();
    assert_eq!(all.len(), pictures.len());
    for p in &pictures {
        assert!(
            all.contains(&format!("{}.png", p.name)),
            "{} missing",
            p.name
        );
    }
    let page = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(page.contains("Lecture: ") && page.contains("Calls: "));
    assert!(!out.join("index.html.tmp").exists());
}
