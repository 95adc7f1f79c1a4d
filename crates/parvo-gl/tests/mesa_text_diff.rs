//! Programs whose output is text rather than images (`tests/c_text/*.c`):
//! each is built against Mesa and against parvo, run (under softpipe and
//! llvmpipe for Mesa), and the text each writes to its output file must be
//! the same. For selection and feedback (GL 1.5 §5.2, §5.3) the buffers'
//! contents are the ground truth, and they are text.

// The image helpers of `common` are not used by a text comparison.
#[allow(dead_code)]
mod common;

use common::{diff, toolchain};

/// Runs `tests/c_text/NAME.c` against Mesa's two drivers and parvo and
/// compares their text.
fn check_text_program(name: &str) {
    let Some(setup) = diff::setup() else { return };
    let source = toolchain::c_source_dir()
        .parent()
        .expect("tests/")
        .join("c_text")
        .join(format!("{name}.c"));
    let dir = diff::work_dir("mesa_text_diff", name);
    let mesa_exe = dir.join(format!("{name}_mesa"));
    let libs: Vec<String> = toolchain::MESA_LIBS.iter().map(|s| s.to_string()).collect();
    toolchain::compile(&setup.cc, &source, &mesa_exe, &libs)
        .unwrap_or_else(|e| panic!("{name} against Mesa: {e}"));
    let lib_dir = diff::parvo_library_dir();
    let parvo_exe = dir.join(format!("{name}_parvo"));
    let link = vec![
        format!("-L{}", lib_dir.display()),
        "-lparvo_gl".to_string(),
        format!("-Wl,-rpath,{}", lib_dir.display()),
        "-lm".to_string(),
    ];
    toolchain::compile(&setup.cc, &source, &parvo_exe, &link)
        .unwrap_or_else(|e| panic!("{name} against parvo: {e}"));
    let text = |exe: &std::path::Path, tag: &str, env: &[(&str, &str)]| {
        let out = dir.join(format!("{name}.{tag}.txt"));
        let bytes = toolchain::run(exe, &out, env).unwrap_or_else(|e| panic!("{name} {tag}: {e}"));
        String::from_utf8(bytes).unwrap_or_else(|e| panic!("{name} {tag}: not text: {e}"))
    };
    let parvo = text(&parvo_exe, "parvo", &[]);
    println!("{name} under parvo:\n{parvo}");
    for (driver, env) in diff::MESA_DRIVERS {
        let mesa = text(&mesa_exe, driver, env);
        let differing: Vec<String> = parvo
            .lines()
            .zip(mesa.lines())
            .filter(|(p, m)| p != m)
            .map(|(p, m)| format!("  parvo: {p}\n  {driver}: {m}"))
            .collect();
        assert!(
            differing.is_empty() && parvo.lines().count() == mesa.lines().count(),
            "{name}: parvo's text differs from Mesa {driver}'s ({} vs {} lines):\n{}",
            parvo.lines().count(),
            mesa.lines().count(),
            differing.join("\n")
        );
    }
}

/// Feedback tokens and values, hit records, evaluated vertices in
/// feedback, glGetMap and the errors of §5.1–5.3, as Mesa prints them.
#[test]
fn select_feedback() {
    check_text_program("select_feedback");
}
