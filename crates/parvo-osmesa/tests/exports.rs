//! The library itself: Mesa's soname, exactly parvo-gl's entry points, and
//! OSMesaGetProcAddress finding each of them.
//!
//! Needs binutils (`nm`, `objdump`) and, for OSMesaGetProcAddress, a C
//! compiler; without them the tests print `SKIPPED: ...` and pass.

mod support;

// The library crate is called OSMesa, after the library it builds.
use OSMesa as parvo_osmesa;

use std::process::Command;

fn binutils() -> bool {
    if support::have("nm") && support::have("objdump") {
        true
    } else {
        support::skip("nm or objdump (binutils) not found");
        false
    }
}

// The soname is Mesa's, so that programs linked against either library
// record libOSMesa.so.8 and the loader takes whichever it finds first.
#[test]
fn soname_is_mesas() {
    if !binutils() {
        return;
    }
    let out = support::run_ok(
        Command::new("objdump")
            .arg("-p")
            .arg(support::built_library()),
    );
    let text = String::from_utf8_lossy(&out.stdout);
    let soname = text
        .lines()
        .find_map(|l| l.trim().strip_prefix("SONAME"))
        .map(str::trim);
    assert_eq!(soname, Some(parvo_osmesa::SONAME));
    assert_eq!(parvo_osmesa::SONAME, xtask::SONAME);
}

// Every entry point of parvo-gl's C ABI is exported, and nothing else: the
// list `nm -D --defined-only` gives is parvo-gl's proc table, and (when
// cargo built it, as `cargo test --workspace` does) libparvo_gl.so's.
#[test]
fn exports_every_entry_point_of_parvo_gl() {
    if !binutils() {
        return;
    }
    let ours = support::exported_functions(&support::built_library());
    let mut table: Vec<String> = parvo_osmesa::parvo_gl::ffi::exported_names()
        .iter()
        .map(|s| s.to_string())
        .collect();
    table.sort();
    let missing: Vec<&String> = table.iter().filter(|n| !ours.contains(n)).collect();
    let extra: Vec<&String> = ours.iter().filter(|n| !table.contains(n)).collect();
    assert!(
        missing.is_empty() && extra.is_empty(),
        "libOSMesa.so lacks {missing:?} and has {extra:?} beyond parvo-gl's proc table"
    );
    match support::parvo_gl_library() {
        Some(lib) => assert_eq!(support::exported_functions(&lib), ours, "{}", lib.display()),
        None => println!("libparvo_gl.so not built in this run: compared with the proc table only"),
    }
}

// OSMesaGetProcAddress returns, for every name nm lists, the address dlsym
// finds, and NULL for names the library lacks; a context made and drawn
// into through those pointers alone works (tests/c/procs.c).
#[test]
fn proc_address_of_every_export_works() {
    if !binutils() {
        return;
    }
    let Some(cc) = support_cc() else {
        return;
    };
    let layout = support::prefix();
    let library = layout.lib_dir.join(xtask::SONAME);
    let names = support::exported_functions(&library);
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("parvo-osmesa/procs");
    std::fs::create_dir_all(&dir).unwrap();
    let list = dir.join("names.txt");
    std::fs::write(&list, names.join("\n")).unwrap();
    let exe = dir.join("procs");
    let source = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/c/procs.c");
    support::run_ok(
        Command::new(&cc)
            .args(["-std=c99", "-O1", "-Wall", "-Wextra", "-I"])
            .arg(&layout.include_dir)
            .arg(&source)
            .arg("-o")
            .arg(&exe)
            .arg("-ldl"),
    );
    let out = support::run_ok(Command::new(&exe).arg(&library).arg(&list));
    assert_eq!(
        String::from_utf8_lossy(&out.stdout).trim(),
        format!("ok {}", names.len())
    );
}

/// The C compiler, or `None` after printing why the test is skipped.
fn support_cc() -> Option<String> {
    let cc = std::env::var("CC")
        .ok()
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "cc".into());
    if support::have(&cc) {
        Some(cc)
    } else {
        support::skip("no C compiler found (set $CC or install cc; .ci/run does)");
        None
    }
}
