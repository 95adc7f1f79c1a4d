//! PyOpenGL on parvo: `tests/python/scene.py`, a textured, mipmapped
//! (gluBuild2DMipmaps from Mesa's libGLU), lit scene, run with
//! `PYOPENGL_PLATFORM=osmesa` under Mesa's llvmpipe and softpipe and with
//! parvo's install first on `LD_LIBRARY_PATH`.
//!
//! PyOpenGL loads its OSMesa library through ctypes by name (PyOpenGL 4:
//! `libOSMesa.so`, then `libOSMesa.so.9` … `.0`; 3.1 did the same through
//! `ctypes.util.find_library`); there is no variable naming a path, so the
//! loader's search decides, and LD_LIBRARY_PATH puts parvo's prefix first.
//! The script prints GL_RENDERER, which proves which library drew. Every GL
//! call is checked (PyOpenGL's error checking, and glGetError after each
//! step), and parvo's picture must match llvmpipe's (whose mipmap level
//! choice is the spec's; see IMAGE_RULES in mesa_diff.rs) within
//! `common::diff::TOLERANCE`.
//!
//! PyOpenGL is installed by the test, from the package registry, into a
//! virtual environment under cargo's tmp dir (kept for later runs). The
//! test prints `SKIPPED: ...` and passes when python3 or its venv module
//! is missing, when Mesa's libOSMesa is not installed (it is the
//! reference), or when the registry cannot be reached; any other failure
//! fails it.

#[allow(dead_code)] // the helpers of the other differential tests
#[path = "../../parvo-gl/tests/common/mod.rs"]
mod common;
mod support;

use common::diff::{self, ImageRule, MesaRender, Reference, MESA_DRIVERS};
use common::image::parse_images;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The virtual environment with PyOpenGL, made (once) if need be; `None`
/// after printing why not.
fn python_with_pyopengl() -> Option<PathBuf> {
    let venv = Path::new(env!("CARGO_TARGET_TMPDIR")).join("parvo-osmesa/pyopengl-venv");
    let python = venv.join("bin/python");
    let imports = |python: &Path| {
        Command::new(python)
            .args(["-c", "import OpenGL"])
            .env("PYOPENGL_PLATFORM", "osmesa")
            .output()
            .map(|o| o.status.success())
            .unwrap_or(false)
    };
    if imports(&python) {
        return Some(python);
    }
    if !support::have("python3") {
        support::skip_optional("python3 not found");
        return None;
    }
    let _ = std::fs::remove_dir_all(&venv);
    let made = Command::new("python3")
        .args(["-m", "venv"])
        .arg(&venv)
        .output()
        .unwrap_or_else(|e| panic!("cannot run python3: {e}"));
    if !made.status.success() {
        support::skip_optional(&format!(
            "python3 cannot make a virtual environment (install python3-venv): {}",
            String::from_utf8_lossy(&made.stderr).trim()
        ));
        return None;
    }
    let pip = Command::new(venv.join("bin/pip"))
        .args([
            "install",
            "--disable-pip-version-check",
            "--quiet",
            "--timeout",
            "30",
            "PyOpenGL",
        ])
        .output()
        .unwrap_or_else(|e| panic!("cannot run pip: {e}"));
    if !pip.status.success() {
        let stderr = String::from_utf8_lossy(&pip.stderr);
        let unreachable = [
            "NewConnectionError",
            "Failed to establish a new connection",
            "Temporary failure in name resolution",
            "Network is unreachable",
            "Max retries exceeded",
            "ConnectTimeout",
            "ReadTimeout",
            "No matching distribution found",
            "Could not find a version",
        ]
        .iter()
        .any(|m| stderr.contains(m));
        let _ = std::fs::remove_dir_all(&venv);
        if unreachable {
            support::skip_optional(&format!(
                "the package registry cannot be reached to install PyOpenGL: {}",
                stderr.lines().last().unwrap_or("").trim()
            ));
            return None;
        }
        panic!("pip install PyOpenGL failed:\n{stderr}");
    }
    assert!(imports(&python), "PyOpenGL installed but does not import");
    Some(python)
}

/// Whether Mesa's libOSMesa (the reference) is installed.
fn mesa_osmesa_installed() -> bool {
    Command::new("ldconfig")
        .arg("-p")
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).contains("libOSMesa.so"))
        .unwrap_or(false)
        || ["/usr/lib/x86_64-linux-gnu", "/usr/lib64", "/usr/lib"]
            .iter()
            .any(|d| Path::new(d).join("libOSMesa.so.8").exists())
}

#[test]
fn pyopengl_scene_matches_mesa() {
    if !mesa_osmesa_installed() {
        return support::skip(
            "Mesa's libOSMesa not found (install libosmesa6-dev libglu1-mesa-dev)",
        );
    }
    let Some(python) = python_with_pyopengl() else {
        return;
    };
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/python/scene.py");
    let dir = diff::work_dir("pyopengl", "scene");
    let run = |label: &str, env: &[(&str, &std::ffi::OsStr)]| {
        let output = dir.join(format!("scene.{label}.bin"));
        let _ = std::fs::remove_file(&output);
        let mut command = Command::new(&python);
        command
            .arg(&script)
            .arg(&output)
            .env_remove("LD_LIBRARY_PATH")
            .env("PYOPENGL_PLATFORM", "osmesa");
        for (k, v) in env {
            command.env(k, v);
        }
        let out = support::run_ok(&mut command);
        let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
        let renderer = stdout
            .lines()
            .find_map(|l| l.strip_prefix("GL_RENDERER: "))
            .unwrap_or_else(|| panic!("{label}: no GL_RENDERER in {stdout:?}"))
            .to_string();
        let bytes = std::fs::read(&output).unwrap();
        let images = parse_images(&bytes).unwrap_or_else(|e| panic!("{label}: {e}"));
        (renderer, images)
    };
    let mesa = MESA_DRIVERS.map(|(driver, env)| {
        let env: Vec<(&str, &std::ffi::OsStr)> = env
            .iter()
            .map(|(k, v)| (*k, std::ffi::OsStr::new(*v)))
            .collect();
        let (renderer, images) = run(driver, &env);
        assert!(
            renderer.contains(driver),
            "asked for {driver}, ran {renderer}"
        );
        images
    });
    let lib_dir = support::prefix().lib_dir.clone();
    let (renderer, parvo) = run("parvo", &[("LD_LIBRARY_PATH", lib_dir.as_os_str())]);
    assert!(
        renderer.starts_with("parvo"),
        "PyOpenGL loaded {renderer}, not parvo's libOSMesa from {}",
        lib_dir.display()
    );
    let mesa = MesaRender { images: mesa };
    let rule = ImageRule {
        reference: Reference::Llvmpipe,
        tolerance: diff::TOLERANCE,
    };
    diff::report_mesa_agreement("pyopengl_scene", &mesa, &|_| rule);
    diff::compare_with_mesa("pyopengl_scene", &dir, &parvo, &mesa, &|_| rule);
}
