//! Gives the cdylib Mesa's soname, so that a program linked with
//! `-lOSMesa` against this library (or against Mesa's) records
//! `libOSMesa.so.8` and the loader takes whichever it finds first.

fn main() {
    // The link argument is meaningful for ELF targets only.
    let os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    if os == "linux" {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libOSMesa.so.8");
    }
    println!("cargo:rerun-if-changed=build.rs");
}
