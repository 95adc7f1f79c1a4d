//! `cargo xtask install --prefix DIR [--debug]`: builds parvo's drop-in
//! libOSMesa (`cargo build --release -p parvo-osmesa`, or the dev profile
//! with `--debug`) and lays it out under DIR (see the library's docs).

use std::path::PathBuf;
use std::process::{Command, ExitCode};

const USAGE: &str = "usage: cargo xtask install --prefix DIR [--debug]

Builds parvo's libOSMesa.so.8 and installs it under DIR:
  DIR/lib/libOSMesa.so.8, DIR/lib/libOSMesa.so -> libOSMesa.so.8,
  DIR/include/GL/{gl,glu,osmesa}.h, DIR/lib/pkgconfig/osmesa.pc.
Then run a program built for Mesa's OSMesa on parvo with
  LD_LIBRARY_PATH=DIR/lib ./program";

fn main() -> ExitCode {
    match run(std::env::args().skip(1).collect()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("{message}");
            ExitCode::FAILURE
        }
    }
}

fn run(args: Vec<String>) -> Result<(), String> {
    let mut args = args.into_iter();
    match args.next().as_deref() {
        Some("install") => {}
        Some("-h" | "--help") => {
            println!("{USAGE}");
            return Ok(());
        }
        _ => return Err(USAGE.to_string()),
    }
    let (mut prefix, mut debug) = (None, false);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--prefix" => prefix = Some(PathBuf::from(args.next().ok_or(USAGE)?)),
            "--debug" => debug = true,
            _ => return Err(format!("unknown argument {arg}\n{USAGE}")),
        }
    }
    let prefix = prefix.ok_or(USAGE)?;

    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut build = Command::new(cargo);
    build
        .current_dir(xtask::repository_root())
        .args(["build", "-p", "parvo-osmesa"]);
    if !debug {
        build.arg("--release");
    }
    let status = build
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build failed: {status}"));
    }
    // This program runs from TARGET/<profile>/xtask: the library is in
    // TARGET/<release|debug>/.
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let target = exe
        .parent()
        .and_then(|p| p.parent())
        .ok_or("cannot find the target directory")?;
    let library = target
        .join(if debug { "debug" } else { "release" })
        .join("libOSMesa.so");
    let layout = xtask::install(&library, &prefix).map_err(|e| e.to_string())?;
    println!(
        "installed {} (with {}), headers in {}, pkg-config in {}",
        layout.lib_dir.join(xtask::SONAME).display(),
        xtask::DEV_LINK,
        layout.include_dir.join("GL").display(),
        layout.pkgconfig_dir.join("osmesa.pc").display()
    );
    println!(
        "run a program built for Mesa's OSMesa on parvo: LD_LIBRARY_PATH={} ./program",
        layout.lib_dir.display()
    );
    Ok(())
}
