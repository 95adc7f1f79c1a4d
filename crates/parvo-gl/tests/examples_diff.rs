//! Differential test of the gallery programs in `examples/` against Mesa.
//!
//! Each example is a standalone GL 1.3 + GLU + OSMesa program writing one
//! binary PPM (512x512). Like `tests/mesa_diff.rs` (whose machinery,
//! `tests/common/diff.rs`, this test shares), every program is compiled
//! against Mesa and against the `libparvo_gl.so` cargo builds for this test
//! profile, run under Mesa's softpipe and llvmpipe and under parvo, and
//! parvo's picture must meet [`TOLERANCE`] against either driver, or the
//! rule written beside it in [`CASES`].
//!
//! Without a C compiler or Mesa's OSMesa the tests print `SKIPPED: ...` and
//! pass.

#[allow(dead_code)] // the diff helpers this test does not use
mod common;

#[allow(unused_imports)] // named in the docs
use common::diff::TOLERANCE;
use common::diff::{self, ImageRule, Output, Program, DEFAULT_RULE};
use common::toolchain;

/// One run of an example: the program, its arguments after the output
/// path, and the rule its picture is compared under.
struct Case {
    /// A unique name (the program's, or the program's plus a suffix).
    name: &'static str,
    /// The file stem in `examples/`.
    program: &'static str,
    args: &'static [&'static str],
    rule: ImageRule,
}

/// Every run, with its rule.
///
/// Measured (Mesa 22.3.6, 512x512 = 262144 pixels; the default rule
/// allows 132 over 2 levels), softpipe vs llvmpipe, pixels over 2 levels:
/// projector 3 (with or without the cutoff), texgen_stripes 4, sphere_map
/// 6, dot3 13, all single silhouette or polygon-edge pixels; light_map 131,
/// on its mipmapped floor, where the drivers' level blend differs by 1-3
/// levels over much of the floor and by more than 2 on those 131 pixels
/// (parvo there: 4 pixels over 2 levels from llvmpipe, 231 from softpipe).
/// So every picture is held to the default rule against either driver.
const CASES: &[Case] = &[
    // The slide projector and the spotlight, with the back-projection
    // cutoff (GL 1.5 §2.11.4 eye-linear texgen, the TEXTURE matrix,
    // §3.8.7 GL_CLAMP_TO_BORDER, §4.1.8 additive passes).
    Case {
        name: "projector",
        program: "projector",
        args: &[],
        rule: DEFAULT_RULE,
    },
    // The same without the cutoff unit: the mirrored slide behind the
    // projector, where q < 0 (and q crosses 0 inside the left wall's
    // triangles).
    Case {
        name: "projector_no_cutoff",
        program: "projector",
        args: &["--no-cutoff"],
        rule: DEFAULT_RULE,
    },
    // Object-linear vs eye-linear stripes (§2.11.4).
    Case {
        name: "texgen_stripes",
        program: "texgen_stripes",
        args: &[],
        rule: DEFAULT_RULE,
    },
    // GL_SPHERE_MAP (§2.11.4).
    Case {
        name: "sphere_map",
        program: "sphere_map",
        args: &[],
        rule: DEFAULT_RULE,
    },
    // Base texture times light map on two units (§3.8.15, §3.13).
    Case {
        name: "light_map",
        program: "light_map",
        args: &[],
        rule: DEFAULT_RULE,
    },
    // DOT3 bump mapping with GL_COMBINE (§3.13.2, tables 3.24-3.26).
    Case {
        name: "dot3",
        program: "dot3",
        args: &[],
        rule: DEFAULT_RULE,
    },
];

fn case(name: &str) -> &'static Case {
    CASES
        .iter()
        .find(|c| c.name == name)
        .unwrap_or_else(|| panic!("no case {name}"))
}

fn program(case: &Case) -> Program {
    Program {
        name: case.name.to_string(),
        source: toolchain::examples_dir().join(format!("{}.c", case.program)),
        args: case.args.iter().map(|s| s.to_string()).collect(),
        output: Output::Ppm,
        group: "examples_diff",
    }
}

fn check(name: &str) {
    let case = case(name);
    diff::check_program(&program(case), &|_| case.rule);
}

#[test]
fn projector() {
    check("projector");
}

#[test]
fn projector_no_cutoff() {
    check("projector_no_cutoff");
}

#[test]
fn texgen_stripes() {
    check("texgen_stripes");
}

#[test]
fn sphere_map() {
    check("sphere_map");
}

#[test]
fn light_map() {
    check("light_map");
}

#[test]
fn dot3() {
    check("dot3");
}

/// Every `examples/*.c` is run by some case, and every case has a test.
#[test]
fn every_example_has_a_case() {
    let mut found: Vec<String> = std::fs::read_dir(toolchain::examples_dir())
        .expect("examples/ exists")
        .filter_map(|entry| entry.ok()?.file_name().into_string().ok())
        .filter_map(|file| file.strip_suffix(".c").map(str::to_string))
        .collect();
    found.sort();
    let mut run: Vec<String> = CASES.iter().map(|c| c.program.to_string()).collect();
    run.sort();
    run.dedup();
    assert_eq!(found, run);
    // The tests above, by name (a case without a test would go unrun).
    let tested = [
        "projector",
        "projector_no_cutoff",
        "texgen_stripes",
        "sphere_map",
        "light_map",
        "dot3",
    ];
    let mut names: Vec<&str> = CASES.iter().map(|c| c.name).collect();
    names.sort();
    let mut tested = tested.to_vec();
    tested.sort();
    assert_eq!(names, tested);
}

/// The PPM reader the comparisons rely on.
#[test]
fn parses_a_binary_ppm_bottom_row_first() {
    let mut bytes = b"P6\n# a comment\n2 2\n255\n".to_vec();
    bytes.extend_from_slice(&[1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]);
    let image = common::image::parse_ppm(&bytes).unwrap();
    assert_eq!((image.width, image.height, image.channels), (2, 2, 3));
    assert_eq!(image.pixel(0, 1), &[1, 2, 3]); // the file's first row is the top
    assert_eq!(image.pixel(1, 0), &[10, 11, 12]);
    assert!(common::image::parse_ppm(b"P6\n2 2\n255\n\x01").is_err());
    assert!(common::image::parse_ppm(b"P3\n1 1\n255\n0 0 0").is_err());
}
