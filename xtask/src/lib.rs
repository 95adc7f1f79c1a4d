//! The repository's tasks, run as `cargo xtask TASK` (an alias in
//! `.cargo/config.toml`).
//!
//! `install` lays out parvo's drop-in libOSMesa under a prefix, as Mesa's
//! packages lay out theirs:
//!
//! ```text
//! PREFIX/lib/libOSMesa.so.8              the library (soname libOSMesa.so.8)
//! PREFIX/lib/libOSMesa.so -> libOSMesa.so.8
//! PREFIX/lib/pkgconfig/osmesa.pc
//! PREFIX/include/GL/gl.h, glu.h, osmesa.h
//! ```
//!
//! [`install`] does the layout from a built library; the binary builds
//! the library first (`cargo build --release -p parvo-osmesa`). The tests
//! of `parvo-osmesa` lay out their debug build with the same function.

use std::fs;
use std::io;
use std::path::{Path, PathBuf};

/// The library's file name and soname.
pub const SONAME: &str = "libOSMesa.so.8";
/// The development symlink the linker finds for `-lOSMesa`.
pub const DEV_LINK: &str = "libOSMesa.so";
/// The headers installed under `include/GL/`.
pub const HEADERS: [&str; 3] = ["gl.h", "glu.h", "osmesa.h"];

/// What [`install`] laid out.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Layout {
    /// `PREFIX/lib`: put it on `LD_LIBRARY_PATH` to run Mesa programs on parvo.
    pub lib_dir: PathBuf,
    /// `PREFIX/include`: for `-I`.
    pub include_dir: PathBuf,
    /// `PREFIX/lib/pkgconfig`: for `PKG_CONFIG_PATH`.
    pub pkgconfig_dir: PathBuf,
}

/// The repository's root (this crate's parent directory).
pub fn repository_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask sits in the repository root")
        .to_path_buf()
}

/// The directory holding parvo's `GL/*.h`.
pub fn header_source_dir() -> PathBuf {
    repository_root().join("crates/parvo-osmesa/include")
}

/// The contents of `osmesa.pc` for an install under `prefix`.
pub fn pkg_config(prefix: &Path, version: &str) -> String {
    format!(
        "prefix={}\n\
         libdir=${{prefix}}/lib\n\
         includedir=${{prefix}}/include\n\
         \n\
         Name: osmesa\n\
         Description: parvo, a software renderer of the fixed-function GL texture pipeline, as an off-screen GL library (Mesa's OSMesa interface)\n\
         Version: {version}\n\
         Libs: -L${{libdir}} -lOSMesa\n\
         Cflags: -I${{includedir}}\n",
        prefix.display()
    )
}

/// Lays out the built `library` (a `libOSMesa.so` from `parvo-osmesa`)
/// under `prefix`, replacing what an earlier install left there. The
/// library is copied to a temporary name and renamed into place, so that
/// a program running from an earlier install keeps its mapped copy.
pub fn install(library: &Path, prefix: &Path) -> io::Result<Layout> {
    fs::create_dir_all(prefix)?;
    let prefix = fs::canonicalize(prefix)?;
    let lib_dir = prefix.join("lib");
    let include_dir = prefix.join("include");
    let pkgconfig_dir = lib_dir.join("pkgconfig");
    let gl_dir = include_dir.join("GL");
    for dir in [&lib_dir, &pkgconfig_dir, &gl_dir] {
        fs::create_dir_all(dir)?;
    }

    let target = lib_dir.join(SONAME);
    let partial = lib_dir.join(format!(".{SONAME}.partial"));
    fs::copy(library, &partial)
        .map_err(|e| io::Error::new(e.kind(), format!("copying {}: {e}", library.display())))?;
    fs::rename(&partial, &target)?;
    let link = lib_dir.join(DEV_LINK);
    match fs::symlink_metadata(&link) {
        Ok(_) => fs::remove_file(&link)?,
        Err(e) if e.kind() == io::ErrorKind::NotFound => {}
        Err(e) => return Err(e),
    }
    symlink(Path::new(SONAME), &link)?;

    let source = header_source_dir().join("GL");
    for header in HEADERS {
        fs::copy(source.join(header), gl_dir.join(header))?;
    }
    fs::write(
        pkgconfig_dir.join("osmesa.pc"),
        pkg_config(&prefix, env!("CARGO_PKG_VERSION")),
    )?;
    Ok(Layout {
        lib_dir,
        include_dir,
        pkgconfig_dir,
    })
}

#[cfg(unix)]
fn symlink(to: &Path, link: &Path) -> io::Result<()> {
    std::os::unix::fs::symlink(to, link)
}

#[cfg(not(unix))]
fn symlink(to: &Path, link: &Path) -> io::Result<()> {
    fs::copy(link.with_file_name(to), link).map(|_| ())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lays_out_a_library_headers_and_pkg_config() {
        let dir = std::env::temp_dir().join(format!("xtask-install-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).unwrap();
        let fake = dir.join("libOSMesa.so");
        fs::write(&fake, b"not really a library").unwrap();
        for _ in 0..2 {
            // Twice: an install over an install replaces it.
            let layout = install(&fake, &dir.join("prefix")).unwrap();
            let lib = layout.lib_dir.join(SONAME);
            assert_eq!(fs::read(&lib).unwrap(), b"not really a library");
            assert_eq!(
                fs::read_link(layout.lib_dir.join(DEV_LINK)).unwrap(),
                Path::new(SONAME)
            );
            for h in HEADERS {
                assert!(layout.include_dir.join("GL").join(h).is_file());
            }
            let pc = fs::read_to_string(layout.pkgconfig_dir.join("osmesa.pc")).unwrap();
            assert!(pc.contains("Libs: -L${libdir} -lOSMesa"));
            assert!(pc.starts_with(&format!(
                "prefix={}\n",
                fs::canonicalize(dir.join("prefix")).unwrap().display()
            )));
        }
        fs::remove_dir_all(&dir).unwrap();
    }
}
