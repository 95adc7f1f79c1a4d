//! `parvo info`: what this build of parvo offers — the GL strings and
//! extensions, the limits, the texture and file formats, the SIMD paths
//! the CPU runs and the one chosen, and the render threads.

use parvo::cpu::Isa;
use parvo_gl::ffi::{osmesa, query};
use parvo_gl::gl;
use std::ffi::CStr;

/// The GL strings (vendor, renderer, version, extensions) as glGetString
/// returns them under a current 1x1 OSMesa context; empty if none could
/// be made.
pub fn gl_strings() -> [String; 4] {
    let mut pixel = [0u8; 4];
    let ctx = osmesa::OSMesaCreateContextExt(gl::OSMESA_RGBA, 0, 0, 0, std::ptr::null_mut());
    if ctx.is_null() {
        return Default::default();
    }
    // SAFETY: `pixel` holds the 1x1 RGBA8 buffer the context draws into;
    // it outlives the context, which is released and destroyed below
    // before `pixel` goes out of scope.
    let bound = unsafe {
        osmesa::OSMesaMakeCurrent(ctx, pixel.as_mut_ptr().cast(), gl::GL_UNSIGNED_BYTE, 1, 1)
    };
    let mut out: [String; 4] = Default::default();
    if bound == gl::GL_TRUE {
        let names = [
            gl::GL_VENDOR,
            gl::GL_RENDERER,
            gl::GL_VERSION,
            gl::GL_EXTENSIONS,
        ];
        for (slot, name) in out.iter_mut().zip(names) {
            let s = query::glGetString(name);
            if !s.is_null() {
                // SAFETY: glGetString returns a static NUL-terminated string.
                *slot = unsafe { CStr::from_ptr(s.cast()) }
                    .to_string_lossy()
                    .into_owned();
            }
        }
    }
    // SAFETY: releasing the current context (null context and buffer).
    unsafe {
        osmesa::OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
    }
    osmesa::OSMesaDestroyContext(ctx);
    out
}

fn isa_name(isa: Isa) -> &'static str {
    match isa {
        Isa::Baseline => "baseline (SSE2)",
        Isa::Avx2 => "AVX2",
        Isa::Avx512 => "AVX-512",
    }
}

/// The report, as lines of text.
pub fn report() -> String {
    let [vendor, renderer, version, extensions] = gl_strings();
    let mut out = String::new();
    let mut line = |s: String| {
        out.push_str(&s);
        out.push('\n');
    };
    line(format!("parvo {}", env!("CARGO_PKG_VERSION")));
    line(format!("GL_VENDOR      {vendor}"));
    line(format!("GL_RENDERER    {renderer}"));
    line(format!("GL_VERSION     {version}"));
    line("GL_EXTENSIONS".into());
    for e in extensions.split_whitespace() {
        line(format!("  {e}"));
    }
    line("parvo extensions (Rust API and C enums)".into());
    for e in [
        "EWA area filter (GL_TEXTURE_AREA_FILTER_PARVO = GL_EWA_PARVO)",
        "bump mapping (GL_BUMP_PARVO, height and tangent-space normal maps, glTangent*PARVO)",
        "per-pixel lighting (GL_PER_PIXEL_LIGHTING_PARVO)",
        "mipmaps in linear light for sRGB content",
    ] {
        line(format!("  {e}"));
    }
    line("limits".into());
    let limits = [
        ("GL_MAX_TEXTURE_SIZE", parvo::MAX_TEXTURE_SIZE.to_string()),
        (
            "GL_MAX_VIEWPORT_DIMS",
            parvo_gl::context::MAX_VIEWPORT_DIMS.to_string(),
        ),
        ("GL_MAX_TEXTURE_UNITS", parvo::MAX_TEXTURE_UNITS.to_string()),
        ("GL_MAX_LIGHTS", parvo::pipeline::MAX_LIGHTS.to_string()),
        (
            "GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT",
            parvo::texture::object::MAX_ANISOTROPY.to_string(),
        ),
        (
            "GL_MAX_MODELVIEW_STACK_DEPTH",
            parvo_gl::context::matrix::MAX_MODELVIEW_DEPTH.to_string(),
        ),
        (
            "GL_MAX_PROJECTION_STACK_DEPTH",
            parvo_gl::context::matrix::MAX_PROJECTION_DEPTH.to_string(),
        ),
        (
            "GL_MAX_TEXTURE_STACK_DEPTH",
            parvo_gl::context::matrix::MAX_TEXTURE_DEPTH.to_string(),
        ),
    ];
    for (name, value) in limits {
        line(format!("  {name:<34} {value}"));
    }
    line("formats".into());
    line("  texture base formats  ALPHA LUMINANCE LUMINANCE_ALPHA INTENSITY RGB RGBA DEPTH_COMPONENT".into());
    line("  texture files         PNG, JPEG (scene files, `image = ...`)".into());
    line("  meshes                OBJ with MTL (`mesh = ...`)".into());
    line("  scenes                TOML (docs/scene-format.md)".into());
    line("  output                PNG; animated GIF".into());
    line("SIMD".into());
    for isa in [Isa::Baseline, Isa::Avx2, Isa::Avx512] {
        let mark = if isa.is_supported() { "yes" } else { "no" };
        line(format!("  {:<16} {mark}", isa_name(isa)));
    }
    line(format!(
        "  chosen           {} (PARVO_ISA=baseline|avx2|avx512 lowers it)",
        isa_name(Isa::detect())
    ));
    line("threads".into());
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    line(format!("  cores            {cores}"));
    line(format!(
        "  render threads   {} (RAYON_NUM_THREADS or --threads sets it; the image is the same)",
        rayon::current_num_threads()
    ));
    out
}

/// Runs `parvo info`.
pub fn run() -> anyhow::Result<()> {
    print!("{}", report());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_report_has_the_gl_strings_limits_and_isas() {
        let r = report();
        assert!(r.contains("GL_ARB_multitexture"), "{r}");
        assert!(r.contains("GL_VERSION     1."), "{r}");
        assert!(
            r.contains("GL_MAX_TEXTURE_SIZE                16384"),
            "{r}"
        );
        assert!(r.contains("baseline (SSE2)  yes"), "{r}");
        assert!(r.contains("render threads"), "{r}");
    }
}
