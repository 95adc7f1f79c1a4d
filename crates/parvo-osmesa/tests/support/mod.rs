//! What the drop-in tests share: the libOSMesa.so cargo built for this
//! test profile, laid out once per test binary by the same function as
//! `cargo xtask install`, and running programs against it.
#![allow(dead_code)] // each test binary uses a part

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

/// The libOSMesa.so cargo built for this test profile: the test binary is
/// `target/<profile>/deps/<test>-<hash>` and the cdylib is in `deps/` and
/// in `target/<profile>/`.
pub fn built_library() -> PathBuf {
    let exe = std::env::current_exe().expect("current_exe");
    let deps = exe.parent().expect("test binary has a directory");
    let profile = deps.parent().unwrap_or(deps);
    for dir in [profile, deps] {
        let lib = dir.join("libOSMesa.so");
        if lib.is_file() {
            return lib;
        }
    }
    panic!(
        "libOSMesa.so not found in {} or {}: cargo builds it for the tests of parvo-osmesa",
        profile.display(),
        deps.display()
    );
}

/// The libparvo_gl.so beside it, if cargo built parvo-gl's cdylib too (it
/// does in `cargo test --workspace`).
pub fn parvo_gl_library() -> Option<PathBuf> {
    let lib = built_library();
    let dir = lib.parent()?;
    [dir.to_path_buf(), dir.join("deps")]
        .into_iter()
        .map(|d| d.join("libparvo_gl.so"))
        .find(|p| p.is_file())
}

/// An install prefix holding this build, laid out by `xtask::install` once
/// per test binary (under cargo's tmp dir, one prefix per binary so that
/// binaries never race on one).
pub fn prefix() -> &'static xtask::Layout {
    static LAYOUT: OnceLock<xtask::Layout> = OnceLock::new();
    LAYOUT.get_or_init(|| {
        let exe = std::env::current_exe().expect("current_exe");
        let name = exe.file_name().unwrap().to_string_lossy().into_owned();
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
            .join("parvo-osmesa")
            .join(name)
            .join("prefix");
        xtask::install(&built_library(), &dir).expect("lay out the install prefix")
    })
}

/// Whether `tool --version` (or `tool -V`) runs.
pub fn have(tool: &str) -> bool {
    ["--version", "-V"].iter().any(|flag| {
        Command::new(tool)
            .arg(flag)
            .output()
            .map(|o| o.status.success())
            .unwrap_or(false)
    })
}

/// The environment variable that turns a missing tool or a missing Mesa
/// into a failure: `.ci/run` installs them and sets it, so CI cannot pass
/// these tests by skipping them.
pub const REQUIRE_MESA: &str = "PARVO_REQUIRE_MESA";

/// Skips a test for want of a tool or a Mesa package that `.ci/run`
/// installs: prints `SKIPPED: reason` where a plain `cargo test` shows it
/// (stderr) and where `--nocapture` does (stdout); panics instead when
/// [`REQUIRE_MESA`] is set.
pub fn skip(reason: &str) {
    assert!(
        std::env::var_os(REQUIRE_MESA).is_none(),
        "{reason}: {REQUIRE_MESA} is set (as .ci/run sets it), so this test may not skip"
    );
    skip_optional(reason);
}

/// Skips a test for want of something CI may lack too (python3's venv,
/// the package registry): prints `SKIPPED: reason`, whatever the
/// environment says.
pub fn skip_optional(reason: &str) {
    eprintln!("SKIPPED: {reason}");
    println!("SKIPPED: {reason}");
}

/// Runs `command`, panicking with its output unless it succeeds.
pub fn run_ok(command: &mut Command) -> Output {
    let out = command
        .output()
        .unwrap_or_else(|e| panic!("cannot run {command:?}: {e}"));
    assert!(
        out.status.success(),
        "{command:?} failed ({}):\n{}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// The symbols `nm -D --defined-only` lists as defined functions (T) of
/// `library`, sorted.
pub fn exported_functions(library: &Path) -> Vec<String> {
    let out = run_ok(
        Command::new("nm")
            .args(["-D", "--defined-only"])
            .arg(library),
    );
    let mut names: Vec<String> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|line| {
            let mut fields = line.split_whitespace();
            let (_, kind, name) = (fields.next()?, fields.next()?, fields.next()?);
            (kind == "T").then(|| name.to_string())
        })
        .collect();
    names.sort();
    names
}
