//! Finding the C compiler, compiling the C programs and running them.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Libraries that link a C program against Mesa on Debian/Ubuntu
/// (libosmesa6-dev, libglu1-mesa-dev). libOSMesa carries the GL entry points
/// itself; adding -lGL (glvnd) is not needed.
pub const MESA_LIBS: &[&str] = &["-lOSMesa", "-lGLU", "-lm"];

/// Flags for every compile. The programs are plain C99 and warning-free with
/// gcc 12 `-Wall -Wextra -Werror`; `-Werror` is left out so that a newer
/// compiler's new warning cannot fail the test.
const CFLAGS: &[&str] = &["-std=c99", "-O1", "-Wall", "-Wextra"];

/// The repository's `examples/` directory (the gallery programs).
pub fn examples_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

/// The directory holding the C programs and `harness.h`. Written from the
/// including crate's manifest directory, a sibling of `crates/parvo-gl`,
/// so that `crates/parvo-osmesa`'s tests can include these helpers too.
pub fn c_source_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../parvo-gl")
        .join("tests")
        .join("c")
}

/// The C compiler: `$CC` if set, else `cc`; `None` if it does not run.
pub fn find_c_compiler() -> Option<String> {
    let cc = std::env::var("CC")
        .ok()
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "cc".into());
    let works = Command::new(&cc)
        .arg("--version")
        .output()
        .map(|o| o.status.success());
    works.unwrap_or(false).then_some(cc)
}

/// Compiles `source` into `exe` with extra link arguments; on failure returns
/// the compiler's stderr.
pub fn compile(cc: &str, source: &Path, exe: &Path, link_args: &[String]) -> Result<(), String> {
    let output = Command::new(cc)
        .args(CFLAGS)
        .arg("-I")
        .arg(c_source_dir())
        .arg(source)
        .arg("-o")
        .arg(exe)
        .args(link_args)
        .output()
        .map_err(|e| format!("cannot run {cc}: {e}"))?;
    if output.status.success() {
        Ok(())
    } else {
        Err(String::from_utf8_lossy(&output.stderr).into_owned())
    }
}

/// Runs `exe OUTPUT` with extra environment variables and returns the bytes it
/// wrote to OUTPUT; on failure, the exit status and stderr.
pub fn run(exe: &Path, output: &Path, env: &[(&str, &str)]) -> Result<Vec<u8>, String> {
    run_with_args(exe, output, &[], env)
}

/// [`run`] with more arguments after OUTPUT (`exe OUTPUT ARGS...`).
pub fn run_with_args(
    exe: &Path,
    output: &Path,
    args: &[String],
    env: &[(&str, &str)],
) -> Result<Vec<u8>, String> {
    let _ = std::fs::remove_file(output);
    let mut command = Command::new(exe);
    command.arg(output).args(args);
    // cargo test puts target/<profile> on LD_LIBRARY_PATH, which the loader
    // searches before the program's rpath: it could load a stale
    // libparvo_gl.so from an earlier `cargo build` instead of the one the
    // program was linked against.
    command.env_remove("LD_LIBRARY_PATH");
    for (key, value) in env {
        command.env(key, value);
    }
    let result = command
        .output()
        .map_err(|e| format!("cannot run {}: {e}", exe.display()))?;
    if !result.status.success() {
        return Err(format!(
            "{} exited with {} (2 = OSMesa/IO failure, 3 = GL error, 4 = glReadPixels overrun): {}",
            exe.display(),
            result.status,
            String::from_utf8_lossy(&result.stderr).trim()
        ));
    }
    std::fs::read(output).map_err(|e| format!("cannot read {}: {e}", output.display()))
}

/// The undefined symbols named in a linker error (`undefined reference to `x'`).
pub fn undefined_symbols(linker_stderr: &str) -> Vec<String> {
    let mut symbols: Vec<String> = linker_stderr
        .lines()
        .filter_map(|line| line.split("undefined reference to `").nth(1))
        .filter_map(|rest| rest.split('\'').next())
        .map(str::to_string)
        .collect();
    symbols.sort();
    symbols.dedup();
    symbols
}
