//! Issue 9's measure of completeness: every GL 1.0–1.5 core command
//! (fixed function: GL 1.5 has no shaders) that Mesa's libOSMesa exports
//! is exported by parvo's library, or is on [`STILL_MISSING`].
//!
//! The GL 1.0–1.5 commands are read from Mesa's own headers: `GL/gl.h`
//! declares GL 1.1 (which includes 1.0), 1.2 and 1.3 under its "OpenGL
//! 1.x" comments (its GL_ARB_imaging section, the optional imaging subset
//! of GL 1.2–1.5, is left out: parvo does not advertise it; glBlendColor
//! and glBlendEquation, core since 1.4, come back with `GL/glext.h`), and
//! `GL/glext.h` declares 1.4 and 1.5 in their `GL_VERSION_1_x` blocks.
//! Mesa's exports are `nm -D` of its libOSMesa.so.8.
//!
//! [`STILL_MISSING`] must equal what is missing, both ways: a command that
//! lands must leave the list, so the list is always the truth. Issue 9
//! closes when it is empty. Needs binutils and Mesa's packages (.ci/run
//! installs them; without them the test prints `SKIPPED: ...`, or fails
//! when PARVO_REQUIRE_MESA is set).

mod support;

use std::collections::BTreeSet;
use std::path::Path;

/// The GL 1.0–1.5 commands Mesa exports that parvo does not yet.
const STILL_MISSING: &[&str] = &[];

/// Mesa's library and headers.
const MESA_LIBRARY: &str = "/usr/lib/x86_64-linux-gnu/libOSMesa.so.8";
const GL_H: &str = "/usr/include/GL/gl.h";
const GLEXT_H: &str = "/usr/include/GL/glext.h";

/// The name declared on a prototype line (`... APIENTRY glName (`), if any.
fn declared(line: &str) -> Option<&str> {
    let at = line.find("APIENTRY")?;
    let rest = line[at + "APIENTRY".len()..].trim_start();
    let name: &str = rest
        .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .next()?;
    name.starts_with("gl").then_some(name)
}

/// The GL 1.1, 1.2 and 1.3 commands of Mesa's gl.h (its sections start at
/// the comment lines " * OpenGL 1.2", " * GL_ARB_imaging", " * OpenGL 1.3"
/// and " * GL_ARB_multitexture", in that order).
fn gl_h_commands(text: &str) -> BTreeSet<String> {
    let mut core = true;
    let mut names = BTreeSet::new();
    for line in text.lines() {
        if line.starts_with(" * OpenGL 1.2") || line.starts_with(" * OpenGL 1.3") {
            core = true;
        } else if line.starts_with(" * GL_ARB_imaging")
            || line.starts_with(" * GL_ARB_multitexture")
        {
            core = false;
        }
        if let Some(name) = declared(line).filter(|_| core) {
            names.insert(name.to_string());
        }
    }
    names
}

/// The GL 1.4 and 1.5 commands of Mesa's glext.h.
fn glext_h_commands(text: &str) -> BTreeSet<String> {
    let mut inside = false;
    let mut names = BTreeSet::new();
    for line in text.lines() {
        let line = line.trim_end();
        if line == "#ifndef GL_VERSION_1_4" || line == "#ifndef GL_VERSION_1_5" {
            inside = true;
        } else if line.starts_with("#endif /* GL_VERSION_1_") {
            inside = false;
        } else if let Some(name) = declared(line).filter(|_| inside) {
            names.insert(name.to_string());
        }
    }
    names
}

#[test]
fn every_gl_1_5_command_mesa_exports_is_exported() {
    if !support::have("nm") {
        return support::skip("nm (binutils) not found");
    }
    let (Ok(gl_h), Ok(glext_h)) = (
        std::fs::read_to_string(GL_H),
        std::fs::read_to_string(GLEXT_H),
    ) else {
        return support::skip("Mesa's GL headers not found (install libosmesa6-dev)");
    };
    if !Path::new(MESA_LIBRARY).is_file() {
        return support::skip("Mesa's libOSMesa.so.8 not found (install libosmesa6-dev)");
    }
    let old = gl_h_commands(&gl_h);
    let new = glext_h_commands(&glext_h);
    // Mesa 22's headers: 336 + 4 + 46 in gl.h, 47 + 19 in glext.h. Far
    // fewer means the headers' layout changed under the parser.
    assert!(
        old.len() >= 380 && new.len() >= 60,
        "{} + {} commands read",
        old.len(),
        new.len()
    );
    for name in [
        "glBegin",
        "glTexImage3D",
        "glActiveTexture",
        "glBlendColor",
        "glMapBuffer",
    ] {
        assert!(old.contains(name) || new.contains(name), "{name} not read");
    }
    assert!(!old.contains("glColorTable"), "the imaging subset was read");

    let mesa: BTreeSet<String> = support::exported_functions(Path::new(MESA_LIBRARY))
        .into_iter()
        .collect();
    let ours: BTreeSet<String> = support::exported_functions(&support::built_library())
        .into_iter()
        .collect();
    let missing: Vec<&String> = old
        .union(&new)
        .filter(|n| mesa.contains(*n) && !ours.contains(*n))
        .collect();
    println!(
        "GL 1.0-1.5 commands Mesa exports: {}; parvo misses {}:",
        old.union(&new).filter(|n| mesa.contains(*n)).count(),
        missing.len()
    );
    for name in &missing {
        println!("  {name}");
    }
    let listed: BTreeSet<&str> = STILL_MISSING.iter().copied().collect();
    let found: BTreeSet<&str> = missing.iter().map(|s| s.as_str()).collect();
    let landed: Vec<&&str> = listed.difference(&found).collect();
    let unlisted: Vec<&&str> = found.difference(&listed).collect();
    assert!(
        landed.is_empty() && unlisted.is_empty(),
        "STILL_MISSING is out of date: exported now (remove them): {landed:?}; \
         missing but not listed (a regression?): {unlisted:?}"
    );
}
