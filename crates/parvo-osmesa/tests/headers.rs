//! parvo's installed headers (`include/GL/gl.h`, `glu.h`, `osmesa.h`) are
//! kept true here:
//!
//! - the functions they declare are exactly the library's exports;
//! - every prototype is compatible with Mesa's: a C translation unit
//!   includes Mesa's `<GL/gl.h>`, `<GL/glext.h>` (with
//!   GL_GLEXT_PROTOTYPES), `<GL/glu.h>` and `<GL/osmesa.h>` and then
//!   parvo's headers with their include guards renamed, so the compiler
//!   checks each redeclaration (and each typedef) against Mesa's;
//! - every value is Mesa's (a generated C file of `_Static_assert`s after
//!   Mesa's headers) and parvo's own (`crates/parvo-gl/src/gl.rs`, whose
//!   constants the headers must all define); the extension macros are
//!   exactly GL_EXTENSIONS' list;
//! - they are enough for real programs: Mesa's `<GL/glext.h>` can follow
//!   them, every differential program of `crates/parvo-gl/tests/c` and
//!   every example compiles against them, and a program built with
//!   `pkg-config --cflags --libs osmesa` against the install runs.
//!
//! Needs a C compiler, binutils and Mesa's headers (libosmesa6-dev,
//! libglu1-mesa-dev); without them the tests print `SKIPPED: ...`.

mod support;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use OSMesa::parvo_gl;

/// The C compiler, if it and Mesa's headers are there (else prints why not).
fn cc_with_mesa_headers() -> Option<String> {
    let cc = std::env::var("CC")
        .ok()
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "cc".into());
    if !support::have(&cc) {
        support::skip("no C compiler found (set $CC or install cc; .ci/run does)");
        return None;
    }
    let probe = work_dir().join("probe.c");
    std::fs::write(
        &probe,
        "#include <GL/gl.h>\n#include <GL/glext.h>\n#include <GL/glu.h>\n#include <GL/osmesa.h>\n",
    )
    .unwrap();
    let ok = Command::new(&cc)
        .args(["-fsyntax-only", "-std=c11"])
        .arg(&probe)
        .status()
        .map(|s| s.success())
        .unwrap_or(false);
    if !ok {
        support::skip("Mesa's GL headers not found (install libosmesa6-dev libglu1-mesa-dev)");
        return None;
    }
    Some(cc)
}

fn work_dir() -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("parvo-osmesa/headers");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// parvo's header `name` (`gl.h`, `glu.h`, `osmesa.h`), as installed.
fn header(name: &str) -> String {
    let path = support::prefix().include_dir.join("GL").join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

const HEADERS: [&str; 3] = ["gl.h", "glu.h", "osmesa.h"];

/// The include guards, renamed for the translation unit that includes
/// Mesa's headers first.
const GUARDS: [(&str, &str); 4] = [
    ("__gl_h_", "PARVO_GL_H_"),
    ("__GL_H__", "PARVO_GL_H2_"),
    ("__glu_h__", "PARVO_GLU_H_"),
    ("OSMESA_H", "PARVO_OSMESA_H_"),
];

/// The functions a header declares: each `GLAPI ... name(` prototype.
fn declared_functions(text: &str) -> Vec<String> {
    text.lines()
        .filter(|l| l.starts_with("GLAPI "))
        .map(|l| {
            let before = l.split('(').next().unwrap();
            before
                .split_whitespace()
                .last()
                .unwrap()
                .trim_start_matches('*')
                .to_string()
        })
        .collect()
}

/// The object-like macros a header defines with a value: (name, value).
fn defines(text: &str) -> Vec<(String, String)> {
    text.lines()
        .filter_map(|l| l.strip_prefix("#define "))
        .filter_map(|rest| {
            let mut parts = rest.splitn(2, ' ');
            let name = parts.next()?.to_string();
            let value = parts.next()?.trim().to_string();
            (!value.is_empty() && !name.contains('(')).then_some((name, value))
        })
        .collect()
}

/// A header define's numeric value.
fn number(value: &str) -> Option<i64> {
    match value.strip_prefix("0x") {
        Some(hex) => i64::from_str_radix(hex, 16).ok(),
        None => value.parse().ok(),
    }
}

/// The constants of `crates/parvo-gl/src/gl.rs`: name → value.
fn parvo_constants() -> BTreeMap<String, i64> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../parvo-gl/src/gl.rs");
    let text = std::fs::read_to_string(&path).unwrap();
    let mut constants = BTreeMap::new();
    for line in text.lines() {
        let Some(rest) = line.strip_prefix("pub const ") else {
            continue;
        };
        let name = rest.split(':').next().unwrap().to_string();
        let value = rest.split('=').nth(1).unwrap().trim().trim_end_matches(';');
        let value = match number(value) {
            Some(v) => v,
            // The two that name the engine's constants.
            None => match name.as_str() {
                "GL_TEXTURE_AREA_FILTER_PARVO" => parvo_gl::gl::GL_TEXTURE_AREA_FILTER_PARVO as i64,
                "GL_EWA_PARVO" => parvo_gl::gl::GL_EWA_PARVO as i64,
                _ => panic!("gl.rs: {name} = {value} is not a number"),
            },
        };
        constants.insert(name, value);
    }
    constants
}

/// GL_EXTENSIONS, asked of parvo-gl through its C ABI.
fn gl_extensions() -> Vec<String> {
    use parvo_gl::ffi::osmesa::*;
    use parvo_gl::gl::*;
    let ctx = OSMesaCreateContext(OSMESA_RGBA, std::ptr::null_mut());
    let mut px = [0u8; 4];
    // SAFETY: one RGBA pixel, alive until the context is destroyed below.
    let made = unsafe { OSMesaMakeCurrent(ctx, px.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 1, 1) };
    assert_eq!(made, GL_TRUE);
    let p = parvo_gl::ffi::query::glGetString(GL_EXTENSIONS);
    // SAFETY: glGetString returns a static NUL-terminated string.
    let list = unsafe { std::ffi::CStr::from_ptr(p.cast()) }
        .to_string_lossy()
        .split_whitespace()
        .map(str::to_string)
        .collect();
    OSMesaDestroyContext(ctx);
    list
}

fn compile(cc: &str, source: &Path, extra: &[&str]) -> Result<(), String> {
    let out = Command::new(cc)
        .args(["-std=c11", "-Wall", "-Wextra", "-Werror", "-c", "-o"])
        .arg(source.with_extension("o"))
        .args(extra)
        .arg(source)
        .output()
        .map_err(|e| e.to_string())?;
    if out.status.success() {
        Ok(())
    } else {
        Err(String::from_utf8_lossy(&out.stderr).into_owned())
    }
}

// The functions declared are exactly the functions exported.
#[test]
fn declared_functions_are_the_exports() {
    if !support::have("nm") {
        return support::skip("nm (binutils) not found");
    }
    let mut declared: Vec<String> = HEADERS
        .iter()
        .flat_map(|h| declared_functions(&header(h)))
        .collect();
    declared.sort();
    let exported = support::exported_functions(&support::built_library());
    let undeclared: Vec<&String> = exported.iter().filter(|n| !declared.contains(n)).collect();
    let unexported: Vec<&String> = declared.iter().filter(|n| !exported.contains(n)).collect();
    assert!(
        undeclared.is_empty() && unexported.is_empty(),
        "exported but not declared in crates/parvo-osmesa/include/GL: {undeclared:?}; \
         declared but not exported: {unexported:?}"
    );
    let mut unique = declared.clone();
    unique.dedup();
    assert_eq!(unique, declared, "a function declared twice");
}

// Every prototype and typedef is compatible with Mesa's: the compiler
// checks each redeclaration after Mesa's headers.
#[test]
fn prototypes_are_mesas() {
    let Some(cc) = cc_with_mesa_headers() else {
        return;
    };
    let mut unit = String::from(
        "#define GL_GLEXT_PROTOTYPES 1\n#include <GL/gl.h>\n#include <GL/glext.h>\n\
         #include <GL/glu.h>\n#include <GL/osmesa.h>\n",
    );
    for h in HEADERS {
        let mut text = header(h);
        for (guard, renamed) in GUARDS {
            text = text
                .lines()
                .map(|l| {
                    if l.starts_with("#ifndef ")
                        || l.starts_with("#define ")
                        || l.starts_with("#endif")
                    {
                        l.replace(guard, renamed)
                    } else {
                        l.to_string()
                    }
                })
                .collect::<Vec<_>>()
                .join("\n");
        }
        for line in text.lines() {
            // The values are checked by `values_are_mesas_and_parvos`;
            // parvo's own include of gl.h would find Mesa's (already in).
            let value_define = line.starts_with("#define GL")
                || line.starts_with("#define OSMESA_")
                || line.starts_with("#define __GL");
            if value_define && !line.contains("PARVO_") || line.starts_with("#include") {
                continue;
            }
            unit.push_str(line);
            unit.push('\n');
        }
    }
    let source = work_dir().join("prototypes.c");
    std::fs::write(&source, &unit).unwrap();
    compile(&cc, &source, &[]).unwrap_or_else(|e| {
        panic!(
            "parvo's headers disagree with Mesa's ({}):\n{e}",
            source.display()
        )
    });
}

// Every value: Mesa's where Mesa's headers have the name, parvo's own
// (gl.rs) for every name, every gl.rs constant declared, and the extension
// macros exactly GL_EXTENSIONS.
#[test]
fn values_are_mesas_and_parvos() {
    let Some(cc) = cc_with_mesa_headers() else {
        return;
    };
    let parvo = parvo_constants();
    let extensions = gl_extensions();
    let (major, minor) = parvo_gl::ffi::query::GL_API_VERSION;
    // GL_VERSION_1_1 up to GL_VERSION's own (Mesa's headers define each
    // version a context offers).
    assert_eq!(major, 1, "a GL 2 context would have shaders");
    let version_macros: Vec<String> = (1..=minor).map(|m| format!("GL_VERSION_1_{m}")).collect();
    let mut unit = String::from(
        "#include <GL/gl.h>\n#include <GL/glext.h>\n#include <GL/glu.h>\n#include <GL/osmesa.h>\n",
    );
    // Names Mesa's headers do not have: parvo's own enums, and
    // EXT_texture_edge_clamp, which Mesa offers but today's Khronos
    // headers dropped (its one enum is GL 1.2's GL_CLAMP_TO_EDGE).
    let mut not_in_mesa = Vec::new();
    let mut problems = Vec::new();
    let mut declared = BTreeMap::new();
    let mut flags = Vec::new();
    for h in HEADERS {
        for (name, value) in defines(&header(h)) {
            if GUARDS.iter().any(|(g, _)| *g == name) || !name.starts_with(['G', 'O']) {
                continue;
            }
            if name.starts_with("GLAPI") || name == "APIENTRY" || name.starts_with("APIENTRY") {
                continue;
            }
            let Some(v) = number(&value) else {
                problems.push(format!("{h}: {name} = {value} is not a number"));
                continue;
            };
            let prefix_ok = match h {
                "gl.h" => name.starts_with("GL_"),
                "glu.h" => name.starts_with("GLU_"),
                _ => name.starts_with("OSMESA_"),
            };
            if !prefix_ok {
                problems.push(format!("{h} defines {name}"));
            }
            declared.insert(name.clone(), v);
            let base = name
                .strip_suffix("_ARB")
                .or_else(|| name.strip_suffix("_EXT"))
                .or_else(|| name.strip_suffix("_SGIS"))
                .or_else(|| name.strip_suffix("_NV"))
                .unwrap_or(&name);
            let is_flag = v == 1 && (extensions.contains(&name) || version_macros.contains(&name));
            if is_flag {
                flags.push(name.clone());
            } else if name.starts_with("OSMESA_") && name.ends_with("_VERSION") {
                // The interface version (Mesa 11.2's): checked against Mesa.
            } else if parvo.get(&name).or_else(|| parvo.get(base)) != Some(&v) {
                problems.push(format!(
                    "{h}: {name} = {value}, but gl.rs has {:?} for it (or {base})",
                    parvo.get(&name).or_else(|| parvo.get(base))
                ));
            }
            if name.ends_with("_PARVO")
                || name == "GL_EXT_texture_edge_clamp"
                || name == "GL_CLAMP_TO_EDGE_EXT"
            {
                not_in_mesa.push(name.clone());
                continue;
            }
            unit.push_str(&format!(
                "#ifdef {name}\n_Static_assert(({name}) == ({value}), \"{h}: {name} is not Mesa's value\");\n\
                 #else\n#error \"{h}: Mesa's headers have no {name}\"\n#endif\n"
            ));
        }
    }
    for (name, v) in &parvo {
        let header_value = declared.get(name);
        if header_value != Some(v) {
            problems.push(format!(
                "gl.rs has {name} = 0x{v:04X}, the headers {header_value:?}: add \
                 `#define {name} 0x{v:04X}` to crates/parvo-osmesa/include/GL/"
            ));
        }
    }
    let mut wanted: Vec<String> = extensions.clone();
    wanted.extend(version_macros);
    wanted.sort();
    flags.sort();
    if flags != wanted {
        problems.push(format!(
            "the headers' extension and version macros {flags:?} are not GL_EXTENSIONS and \
             GL_VERSION ({wanted:?})"
        ));
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
    println!("not in Mesa's headers, checked against gl.rs only: {not_in_mesa:?}");
    let source = work_dir().join("values.c");
    std::fs::write(&source, &unit).unwrap();
    compile(&cc, &source, &[])
        .unwrap_or_else(|e| panic!("a value differs from Mesa's ({}):\n{e}", source.display()));
}

// The headers are enough for real programs: Mesa's <GL/glext.h> can follow
// them without a warning, and every differential program and example
// compiles against them (with parvo's <GL/*.h> found first).
#[test]
fn real_programs_compile_against_the_headers() {
    let Some(cc) = cc_with_mesa_headers() else {
        return;
    };
    let include = support::prefix().include_dir.clone();
    let source = work_dir().join("with_glext.c");
    std::fs::write(
        &source,
        "#include <GL/gl.h>\n#include <GL/glext.h>\n#include <GL/glu.h>\n#include <GL/osmesa.h>\n\
         int main(void) { return GL_TEXTURE0 == GL_TEXTURE0_ARB ? 0 : 1; }\n",
    )
    .unwrap();
    let i = format!("-I{}", include.display());
    compile(&cc, &source, &[&i]).unwrap_or_else(|e| panic!("with Mesa's glext.h:\n{e}"));

    let tests_c = Path::new(env!("CARGO_MANIFEST_DIR")).join("../parvo-gl/tests/c");
    let examples = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let harness = format!("-I{}", tests_c.display());
    let mut failures = Vec::new();
    let mut n = 0;
    for dir in [&tests_c, &examples] {
        let mut programs: Vec<PathBuf> = std::fs::read_dir(dir)
            .unwrap()
            .filter_map(|e| Some(e.ok()?.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "c"))
            .collect();
        programs.sort();
        for program in programs {
            n += 1;
            let out = Command::new(&cc)
                .args(["-std=c99", "-fsyntax-only", "-Wall", "-Wextra"])
                .arg(&i)
                .arg(&harness)
                .arg(&program)
                .output()
                .unwrap();
            if !out.status.success() {
                failures.push(format!(
                    "{}:\n{}",
                    program.display(),
                    String::from_utf8_lossy(&out.stderr)
                ));
            }
        }
    }
    assert!(n > 20, "{n} programs");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

// Installed, it builds programs: `pkg-config --cflags --libs osmesa`
// against the prefix gives parvo's headers and library, and the program
// runs on parvo.
#[test]
fn pkg_config_builds_a_program_against_the_install() {
    let Some(cc) = cc_with_mesa_headers() else {
        return;
    };
    if !support::have("pkg-config") {
        return support::skip("pkg-config not found");
    }
    let layout = support::prefix();
    let flags = support::run_ok(
        Command::new("pkg-config")
            .args(["--cflags", "--libs", "osmesa"])
            .env("PKG_CONFIG_PATH", &layout.pkgconfig_dir)
            .env_remove("PKG_CONFIG_LIBDIR"),
    );
    let flags = String::from_utf8_lossy(&flags.stdout).into_owned();
    assert!(
        flags.contains(&format!("-I{}", layout.include_dir.display())),
        "{flags}"
    );
    assert!(
        flags.contains(&format!("-L{}", layout.lib_dir.display())),
        "{flags}"
    );
    let source = work_dir().join("hello.c");
    std::fs::write(
        &source,
        "#include <GL/osmesa.h>\n#include <stdio.h>\n\
         int main(void) {\n  static GLubyte px[4];\n\
           OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, NULL);\n\
           if (!c || !OSMesaMakeCurrent(c, px, GL_UNSIGNED_BYTE, 1, 1)) return 2;\n\
           glClearColor(0, 1, 0, 1); glClear(GL_COLOR_BUFFER_BIT); glFinish();\n\
           printf(\"%s %d\\n\", (const char *)glGetString(GL_RENDERER), px[1]);\n\
           OSMesaDestroyContext(c); return 0;\n}\n",
    )
    .unwrap();
    let exe = work_dir().join("hello");
    support::run_ok(
        Command::new(&cc)
            .arg(&source)
            .arg("-o")
            .arg(&exe)
            .args(flags.split_whitespace()),
    );
    let out = support::run_ok(
        Command::new(&exe)
            .env_remove("LD_LIBRARY_PATH")
            .env("LD_LIBRARY_PATH", &layout.lib_dir),
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.starts_with("parvo") && text.trim_end().ends_with(" 255"),
        "{text}"
    );
}
