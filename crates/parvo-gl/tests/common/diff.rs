//! The parvo-vs-Mesa differential machinery shared by `tests/mesa_diff.rs`
//! (the cell-by-cell programs in `tests/c`) and `tests/examples_diff.rs`
//! (the gallery programs in `examples/`): finding the C compiler and Mesa,
//! building a C program against Mesa and against `libparvo_gl.so`, running
//! it under each of Mesa's drivers and under parvo, and comparing the
//! images under a per-image [`ImageRule`].

use super::compare::{self, Agreement, Tolerance};
use super::image::Image;
use super::{netpbm, toolchain};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// The parvo-vs-Mesa rule, applied per compared image: at most 0.05 % of the
/// pixels (rounded up to whole pixels) may differ from Mesa by more than 2
/// levels in any channel, and row padding must be identical. parvo passes an
/// image if it meets the rule against softpipe OR against llvmpipe.
///
/// Measured (see the notes): softpipe and llvmpipe differ by at most 1 level
/// except on at most 0.01 % of pixels (single edge pixels). 2 levels allows one
/// extra rounding step (e.g. a blend or filter weight rounded differently);
/// 0.05 % is about 5 times Mesa's own edge disagreement, i.e. a few edge
/// pixels where fill-rule or sub-pixel conventions differ, while a wrong
/// texel, wrap, env mode or clip shows as hundreds of pixels. parvo's worst
/// image today has 2 such pixels (0.005 %), against softpipe only.
pub const TOLERANCE: Tolerance = Tolerance {
    level: 2,
    max_percent: 0.05,
};

/// [`TOLERANCE`] with room for llvmpipe's mip-level blend weight
/// ('brilinear': the weight between two levels approximated), for the
/// images held against llvmpipe alone where mipmaps decide the colour (see
/// the rules beside each use).
pub const LLVMPIPE_BLEND_WEIGHT: Tolerance = Tolerance {
    level: 12,
    max_percent: TOLERANCE.max_percent,
};

/// Which Mesa image(s) an image of parvo's is held against.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reference {
    /// Softpipe or llvmpipe: parvo passes if it meets the rule against either.
    EitherDriver,
    /// Softpipe only (index 0 of [`MESA_DRIVERS`]).
    Softpipe,
    /// Llvmpipe only (index 1 of [`MESA_DRIVERS`]).
    Llvmpipe,
}

impl Reference {
    /// Whether the driver at `index` of [`MESA_DRIVERS`] is a reference.
    pub fn includes(self, index: usize) -> bool {
        match self {
            Reference::EitherDriver => true,
            Reference::Softpipe => index == 0,
            Reference::Llvmpipe => index == 1,
        }
    }
}

/// How one image is compared: against which driver, with which tolerance.
#[derive(Debug, Clone, Copy)]
pub struct ImageRule {
    pub reference: Reference,
    pub tolerance: Tolerance,
}

/// The rule for every image no program lists an exception for.
pub const DEFAULT_RULE: ImageRule = ImageRule {
    reference: Reference::EitherDriver,
    tolerance: TOLERANCE,
};

/// Mesa's drivers: a name for messages and the environment that selects it.
pub const MESA_DRIVERS: [(&str, &[(&str, &str)]); 2] = [
    ("softpipe", &[("GALLIUM_DRIVER", "softpipe")]),
    (
        "llvmpipe",
        &[("GALLIUM_DRIVER", "llvmpipe"), ("LP_NUM_THREADS", "2")],
    ),
];

/// The file a program writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Output {
    /// The `tests/c/harness.h` format: several images, some maybe not compared.
    Harness,
    /// One binary PPM (P6), as the `examples/` programs write.
    Ppm,
}

/// One C program run: where its source is, how it is run, what it writes.
#[derive(Debug, Clone)]
pub struct Program {
    /// For messages and file names (unique within `group`).
    pub name: String,
    /// The C source.
    pub source: PathBuf,
    /// Arguments after the output path.
    pub args: Vec<String>,
    /// The format of the output file.
    pub output: Output,
    /// The scratch directory group under cargo's test tmp dir.
    pub group: &'static str,
}

impl Program {
    fn work_dir(&self) -> PathBuf {
        work_dir(self.group, &self.name)
    }

    fn parse(&self, bytes: &[u8]) -> Result<Vec<Image>, String> {
        match self.output {
            Output::Harness => super::image::parse_images(bytes),
            Output::Ppm => super::image::parse_ppm(bytes).map(|image| vec![image]),
        }
    }
}

/// What the tests need from the machine, found once.
pub struct Setup {
    /// The C compiler command.
    pub cc: String,
}

/// The environment variable that turns a skip into a failure: `.ci/run`
/// sets it, so CI cannot pass the Mesa differential tests by skipping
/// them; a developer's machine without Mesa may still skip.
pub const REQUIRE_MESA: &str = "PARVO_REQUIRE_MESA";

/// The machine setup, or `None` after printing why the tests are skipped
/// (a panic instead when [`REQUIRE_MESA`] is set).
pub fn setup() -> Option<&'static Setup> {
    static SETUP: OnceLock<Result<Setup, String>> = OnceLock::new();
    match SETUP.get_or_init(find_setup) {
        Ok(setup) => Some(setup),
        Err(reason) => {
            assert!(
                std::env::var_os(REQUIRE_MESA).is_none(),
                "{reason}: {REQUIRE_MESA} is set (as .ci/run sets it), so the Mesa \
                 differential tests may not skip"
            );
            // println! is captured by the test runner; a direct write to
            // stderr is not, so the skip shows in a plain `cargo test` once.
            static SHOWN: std::sync::Once = std::sync::Once::new();
            SHOWN.call_once(|| {
                let _ = writeln!(std::io::stderr(), "SKIPPED: {reason}");
            });
            println!("SKIPPED: {reason}");
            None
        }
    }
}

fn find_setup() -> Result<Setup, String> {
    let cc = toolchain::find_c_compiler()
        .ok_or("no C compiler found (set $CC or install cc; .ci/run does)")?;
    let dir = work_dir("mesa_diff", "osmesa_probe");
    let source = dir.join("probe.c");
    let probe = "#include <GL/gl.h>\n#include <GL/glu.h>\n#include <GL/osmesa.h>\n\
                 int main(void) {\n  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, 0);\n\
                 return c ? 0 : 1;\n}\n";
    std::fs::write(&source, probe)
        .map_err(|e| format!("cannot write {}: {e}", source.display()))?;
    let exe = dir.join("probe");
    let libs: Vec<String> = toolchain::MESA_LIBS.iter().map(|s| s.to_string()).collect();
    if let Err(stderr) = toolchain::compile(&cc, &source, &exe, &libs) {
        let first = stderr.lines().next().unwrap_or("").to_string();
        return Err(format!(
            "Mesa OSMesa not found (install libosmesa6-dev libglu1-mesa-dev, or run .ci/run): {first}"
        ));
    }
    let status = std::process::Command::new(&exe)
        .env("GALLIUM_DRIVER", "softpipe")
        .status();
    if !status.map(|s| s.success()).unwrap_or(false) {
        return Err("Mesa OSMesa not found: OSMesaCreateContextExt failed".into());
    }
    Ok(Setup { cc })
}

/// A scratch directory for one program under cargo's test tmp dir.
pub fn work_dir(group: &str, name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(group)
        .join(name);
    std::fs::create_dir_all(&dir)
        .unwrap_or_else(|e| panic!("cannot create {}: {e}", dir.display()));
    dir
}

/// The images of one program rendered by each Mesa driver, in `MESA_DRIVERS` order.
pub struct MesaRender {
    pub images: [Vec<Image>; 2],
}

/// Compiles the program against Mesa and runs it under softpipe and llvmpipe.
pub fn render_with_mesa(setup: &Setup, program: &Program) -> MesaRender {
    let name = &program.name;
    let dir = program.work_dir();
    let exe = dir.join(format!("{name}_mesa"));
    let libs: Vec<String> = toolchain::MESA_LIBS.iter().map(|s| s.to_string()).collect();
    if let Err(stderr) = toolchain::compile(&setup.cc, &program.source, &exe, &libs) {
        panic!(
            "{} does not compile/link against Mesa:\n{stderr}",
            program.source.display()
        );
    }
    let images = MESA_DRIVERS.map(|(driver, env)| {
        let output = dir.join(format!("{name}.{driver}.bin"));
        let bytes = toolchain::run_with_args(&exe, &output, &program.args, env)
            .unwrap_or_else(|e| panic!("{name} under Mesa {driver}: {e}"));
        program
            .parse(&bytes)
            .unwrap_or_else(|e| panic!("{name} under Mesa {driver}: {e}"))
    });
    assert_eq!(
        images[0].len(),
        images[1].len(),
        "{name}: softpipe and llvmpipe wrote different numbers of images"
    );
    MesaRender { images }
}

/// Softpipe-vs-llvmpipe agreement of every compared image (and, with
/// `all`, of the images not compared too).
pub fn mesa_agreement(name: &str, mesa: &MesaRender, all: bool) -> Vec<(usize, Agreement)> {
    let [softpipe, llvmpipe] = &mesa.images;
    softpipe
        .iter()
        .zip(llvmpipe)
        .enumerate()
        .filter(|(_, (s, _))| all || s.compared)
        .map(|(k, (s, l))| {
            let agreement = compare::measure(s, l)
                .unwrap_or_else(|e| panic!("{name} image {k}: softpipe vs llvmpipe: {e}"));
            (k, agreement)
        })
        .collect()
}

/// Prints how well Mesa's two drivers agree, warning if they break `TOLERANCE`
/// themselves (then the program is not a fair test of parvo).
pub fn report_mesa_agreement(name: &str, mesa: &MesaRender, rule_for: &dyn Fn(usize) -> ImageRule) {
    for (k, agreement) in mesa_agreement(name, mesa, false) {
        println!(
            "{name} image {k}: softpipe vs llvmpipe: {}",
            compare::summary(&agreement)
        );
        let rule = rule_for(k);
        if rule.reference != Reference::EitherDriver {
            println!(
                "{name} image {k}: compared against {:?} only (see IMAGE_RULES)",
                rule.reference
            );
        } else if !TOLERANCE.accepts(&agreement) {
            eprintln!(
                "WARNING: {name} image {k}: Mesa's softpipe and llvmpipe do not agree within \
                 the parvo tolerance ({}); the program may test implementation-defined behaviour",
                compare::summary(&agreement)
            );
        }
    }
}

/// The directory holding the `libparvo_gl.so` built for this test profile:
/// the test binary is `target/<profile>/deps/<test>-<hash>` and cargo puts
/// the cdylib next to it in `deps/` (and, for a plain build, in
/// `target/<profile>/`). `$PARVO_GL_LIB_DIR`, if set, overrides the search
/// (e.g. to test a release build of the library).
pub fn parvo_library_dir() -> PathBuf {
    if let Some(dir) = std::env::var_os("PARVO_GL_LIB_DIR").filter(|d| !d.is_empty()) {
        return PathBuf::from(dir);
    }
    let exe = std::env::current_exe().expect("current_exe");
    let deps = exe
        .parent()
        .expect("test binary has a parent directory")
        .to_path_buf();
    let profile = deps
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| deps.clone());
    for dir in [deps.clone(), profile.clone()] {
        if dir.join("libparvo_gl.so").is_file() {
            return dir;
        }
    }
    panic!(
        "libparvo_gl.so not found in {} or {}: parvo-gl must build as a cdylib \
         (crate-type = [\"rlib\", \"cdylib\"])",
        profile.display(),
        deps.display()
    );
}

/// The parvo half of a test: links the program against `libparvo_gl.so`
/// alone, runs it, and compares every compared image with Mesa's under its
/// rule (`rule_for(k)` for image k). On failure writes the images (PAM) and
/// difference maps (PPM) to the program's work dir and panics with their
/// paths.
///
/// Until libparvo_gl.so exports every GL/GLU/OSMesa symbol a program uses,
/// the link fails and the panic lists the missing symbols.
pub fn compare_parvo_with_mesa(
    setup: &Setup,
    program: &Program,
    mesa: &MesaRender,
    rule_for: &dyn Fn(usize) -> ImageRule,
) {
    let name = &program.name;
    let lib_dir = parvo_library_dir();
    let dir = program.work_dir();
    let exe = dir.join(format!("{name}_parvo"));
    let link_args = vec![
        format!("-L{}", lib_dir.display()),
        "-lparvo_gl".to_string(),
        format!("-Wl,-rpath,{}", lib_dir.display()),
        "-lm".to_string(),
    ];
    if let Err(stderr) = toolchain::compile(&setup.cc, &program.source, &exe, &link_args) {
        let missing = toolchain::undefined_symbols(&stderr);
        if missing.is_empty() {
            panic!(
                "{} does not compile/link against parvo:\n{stderr}",
                program.source.display()
            );
        }
        panic!(
            "{} does not link against {}: parvo's C ABI does not export these {} \
             symbols yet:\n  {}",
            program.source.display(),
            lib_dir.join("libparvo_gl.so").display(),
            missing.len(),
            missing.join(" ")
        );
    }
    let output = dir.join(format!("{name}.parvo.bin"));
    let bytes = toolchain::run_with_args(&exe, &output, &program.args, &[])
        .unwrap_or_else(|e| panic!("{name} under parvo: {e}"));
    let parvo = program
        .parse(&bytes)
        .unwrap_or_else(|e| panic!("{name} under parvo: {e}"));
    compare_with_mesa(name, &dir, &parvo, mesa, rule_for);
}

/// Compares parvo's images of a program (however they were rendered) with
/// Mesa's, image by image under `rule_for(k)`; on failure writes the
/// images and difference maps to `dir` and panics with their paths.
pub fn compare_with_mesa(
    name: &str,
    dir: &Path,
    parvo: &[Image],
    mesa: &MesaRender,
    rule_for: &dyn Fn(usize) -> ImageRule,
) {
    assert_eq!(
        parvo.len(),
        mesa.images[0].len(),
        "{name}: parvo wrote {} images, Mesa {}",
        parvo.len(),
        mesa.images[0].len()
    );

    let mut failures = Vec::new();
    for (k, image) in parvo.iter().enumerate() {
        if !mesa.images[0][k].compared {
            let path = dir.join(format!("{name}.{k}.parvo.not-compared.pam"));
            let _ = netpbm::write_pam(&path, image);
            print_not_compared(name, k, image, mesa);
            continue;
        }
        let mut lines = Vec::new();
        let mut accepted = false;
        let rule = rule_for(k);
        for (driver_index, (driver, _)) in MESA_DRIVERS.iter().enumerate() {
            let reference = rule.reference.includes(driver_index);
            let role = if reference { "" } else { " (not a reference)" };
            match compare::measure(image, &mesa.images[driver_index][k]) {
                Ok(agreement) => {
                    accepted |= reference && rule.tolerance.accepts(&agreement);
                    lines.push(format!(
                        "  vs {driver}{role}: {}",
                        compare::summary(&agreement)
                    ));
                }
                Err(e) => lines.push(format!("  vs {driver}: {e}")),
            }
        }
        println!("{name} image {k}: parvo\n{}", lines.join("\n"));
        if !accepted {
            let written = write_failure_images(dir, name, k, image, mesa);
            failures.push(format!(
                "{name} image {k}: parvo differs from Mesa ({:?}) by more than {} levels on more \
                 than {}% of the pixels ({} allowed):\n{}\n  images: {}",
                rule.reference,
                rule.tolerance.level,
                rule.tolerance.max_percent,
                rule.tolerance.allowed_pixels(image.pixel_count()),
                lines.join("\n"),
                written.join("\n          ")
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Prints how far an image that is not compared is from Mesa's, for the
/// record (the numbers the C programs quote for them).
fn print_not_compared(name: &str, k: usize, image: &Image, mesa: &MesaRender) {
    let lines: Vec<String> = MESA_DRIVERS
        .iter()
        .enumerate()
        .map(|(driver_index, (driver, _))| {
            match compare::measure(image, &mesa.images[driver_index][k]) {
                Ok(agreement) => format!("  vs {driver}: {}", compare::summary(&agreement)),
                Err(e) => format!("  vs {driver}: {e}"),
            }
        })
        .collect();
    println!(
        "{name} image {k}: parvo, NOT compared\n{}",
        lines.join("\n")
    );
}

/// Writes the parvo and Mesa images of a failing comparison and returns their paths.
fn write_failure_images(
    dir: &Path,
    name: &str,
    k: usize,
    parvo: &Image,
    mesa: &MesaRender,
) -> Vec<String> {
    let mut written = Vec::new();
    let mut write = |path: PathBuf, result: std::io::Result<()>| match result {
        Ok(()) => written.push(path.display().to_string()),
        Err(e) => written.push(format!("(could not write {}: {e})", path.display())),
    };
    let path = dir.join(format!("{name}.{k}.parvo.pam"));
    write(path.clone(), netpbm::write_pam(&path, parvo));
    for (driver_index, (driver, _)) in MESA_DRIVERS.iter().enumerate() {
        let reference = &mesa.images[driver_index][k];
        let path = dir.join(format!("{name}.{k}.{driver}.pam"));
        write(path.clone(), netpbm::write_pam(&path, reference));
        if reference.width == parvo.width
            && reference.height == parvo.height
            && reference.channels == parvo.channels
        {
            let path = dir.join(format!("{name}.{k}.diff-{driver}.ppm"));
            write(
                path.clone(),
                netpbm::write_difference_ppm(&path, parvo, reference, TOLERANCE.level),
            );
        }
    }
    written
}

/// Mesa-vs-Mesa first (for the log), then parvo-vs-Mesa.
pub fn check_program(program: &Program, rule_for: &dyn Fn(usize) -> ImageRule) {
    let Some(setup) = setup() else { return };
    let mesa = render_with_mesa(setup, program);
    report_mesa_agreement(&program.name, &mesa, rule_for);
    compare_parvo_with_mesa(setup, program, &mesa, rule_for);
}
