//! Programs built for Mesa's OSMesa, run unchanged on parvo.
//!
//! Each C program in `tests/c` (and a few of `crates/parvo-gl/tests/c`) is
//! compiled and linked once, against Mesa (`-lOSMesa -lGLU`), and run
//! three times: under Mesa's softpipe and llvmpipe, and with parvo's
//! install prefix (laid out by `xtask::install`, as `cargo xtask install`
//! does) first on `LD_LIBRARY_PATH`, so that the loader takes parvo's
//! `libOSMesa.so.8` for Mesa's. The program prints GL_RENDERER, which
//! proves which library ran, and parvo's pictures must match Mesa's under
//! the differential tolerance of `crates/parvo-gl/tests/mesa_diff.rs`
//! (`common::diff::TOLERANCE`).
//!
//! Without a C compiler or Mesa's OSMesa and GLU the tests print
//! `SKIPPED: ...` and pass.

#[allow(dead_code)] // the helpers of the other differential tests
#[path = "../../parvo-gl/tests/common/mod.rs"]
mod common;
mod support;

use common::compare::{self, Tolerance};
use common::diff::{self, ImageRule, MesaRender, Reference, Setup, DEFAULT_RULE, MESA_DRIVERS};
use common::image::{parse_images, Image};
use common::toolchain;
use std::path::{Path, PathBuf};
use std::process::Command;

/// A C program of this crate's `tests/c`.
fn source(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/c")
        .join(format!("{name}.c"))
}

/// One program built against Mesa, ready to run three ways.
struct Built {
    name: String,
    exe: PathBuf,
    dir: PathBuf,
    /// Whether the program prints a `GL_RENDERER: ...` line (this crate's
    /// programs do; parvo-gl's do not, and the loader is asked instead).
    prints_renderer: bool,
}

/// Compiles `source` against Mesa with `libs` (Mesa's `-lOSMesa -lGLU` in
/// some order), or `None` (printing why) without the tools.
fn build(name: &str, source: &Path, libs: &[&str]) -> Option<(&'static Setup, Built)> {
    let setup = diff::setup()?;
    let dir = diff::work_dir("dropin", name);
    let exe = dir.join(format!("{name}_mesa"));
    let libs: Vec<String> = libs.iter().map(|s| s.to_string()).collect();
    if let Err(stderr) = toolchain::compile(&setup.cc, source, &exe, &libs) {
        panic!(
            "{} does not build against Mesa:\n{stderr}",
            source.display()
        );
    }
    Some((
        setup,
        Built {
            name: name.to_string(),
            exe,
            dir,
            prints_renderer: source.parent()
                == Some(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/c")),
        },
    ))
}

/// Where a program runs: a Mesa driver, or parvo through the loader.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Run {
    /// Mesa's driver `MESA_DRIVERS[i]`.
    Mesa(usize),
    /// parvo's libOSMesa.so.8, found first on LD_LIBRARY_PATH.
    Parvo,
}

impl Built {
    /// Runs the program (`exe OUTPUT ARGS...`) and returns what it wrote to
    /// OUTPUT and to stdout.
    fn run(&self, how: Run, args: &[&str]) -> (Vec<u8>, String) {
        let label = match how {
            Run::Mesa(i) => MESA_DRIVERS[i].0,
            Run::Parvo => "parvo",
        };
        let output = self.dir.join(format!("{}.{label}.bin", self.name));
        let _ = std::fs::remove_file(&output);
        let out = support::run_ok(self.command(how).arg(&output).args(args));
        let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
        if self.prints_renderer {
            let renderer = stdout
                .lines()
                .find_map(|l| l.strip_prefix("GL_RENDERER: "))
                .unwrap_or_else(|| panic!("{}: no GL_RENDERER line in {stdout:?}", self.name));
            // GL_RENDERER proves which library the loader took.
            match how {
                Run::Parvo => assert!(renderer.starts_with("parvo"), "{label}: {renderer}"),
                Run::Mesa(_) => assert!(
                    renderer.contains(label),
                    "{}: asked for {label}, ran {renderer}",
                    self.name
                ),
            }
        } else {
            // The loader, asked with the same environment, says which
            // libOSMesa.so.8 the program maps.
            let trace = support::run_ok(self.command(how).env("LD_TRACE_LOADED_OBJECTS", "1"));
            let trace = String::from_utf8_lossy(&trace.stdout);
            let mapped = trace
                .lines()
                .find(|l| l.trim_start().starts_with("libOSMesa.so.8 => "))
                .unwrap_or_else(|| panic!("{}: libOSMesa.so.8 not in {trace}", self.name));
            let ours = support::prefix().lib_dir.join(xtask::SONAME);
            let ours = mapped.contains(&*ours.to_string_lossy());
            assert_eq!(ours, how == Run::Parvo, "{label}: {mapped}");
        }
        let bytes = std::fs::read(&output)
            .unwrap_or_else(|e| panic!("cannot read {}: {e}", output.display()));
        (bytes, stdout)
    }

    /// The program run as `how` asks: under a Mesa driver, or with parvo's
    /// install first on LD_LIBRARY_PATH.
    fn command(&self, how: Run) -> Command {
        let mut command = Command::new(&self.exe);
        // cargo test puts target/<profile> on LD_LIBRARY_PATH; set it here.
        command.env_remove("LD_LIBRARY_PATH");
        match how {
            Run::Mesa(i) => {
                for (k, v) in MESA_DRIVERS[i].1 {
                    command.env(k, v);
                }
            }
            Run::Parvo => {
                command.env("LD_LIBRARY_PATH", &support::prefix().lib_dir);
            }
        }
        command
    }

    /// Mesa's images under both drivers, then parvo's, compared under
    /// `rule_for`; returns parvo's stdout.
    fn compare_images(&self, args: &[&str], rule_for: &dyn Fn(usize) -> ImageRule) -> String {
        let parse = |bytes: Vec<u8>, who: &str| {
            parse_images(&bytes).unwrap_or_else(|e| panic!("{} under {who}: {e}", self.name))
        };
        let mesa = MesaRender {
            images: [0, 1].map(|i| parse(self.run(Run::Mesa(i), args).0, MESA_DRIVERS[i].0)),
        };
        diff::report_mesa_agreement(&self.name, &mesa, rule_for);
        let (bytes, stdout) = self.run(Run::Parvo, args);
        let parvo = parse(bytes, "parvo");
        diff::compare_with_mesa(&self.name, &self.dir, &parvo, &mesa, rule_for);
        stdout
    }
}

// Mesa's libGLU on parvo's GL: quadrics with texture coordinates and
// normals and a mipmapped texture built by Mesa's gluBuild2DMipmaps from a
// 100x60 image (through GL_PROXY_TEXTURE_2D and Mesa's own scaling), under
// Mesa's gluPerspective and gluLookAt, unlit and then lit by two lights.
// The glu* functions come from Mesa's libGLU, glTexImage2D from parvo's
// libOSMesa.
//
// Against llvmpipe only, whose level selection is the spec's exact ρ
// (softpipe approximates ρ, which moves the GL_LINEAR_MIPMAP_NEAREST level
// boundaries on the sphere; see IMAGE_RULES in mesa_diff.rs).
#[test]
fn mesa_glu_draws_through_parvo() {
    let Some((_, built)) = build(
        "glu_scene",
        &source("glu_scene"),
        &["-lGLU", "-lOSMesa", "-ldl", "-lm"],
    ) else {
        return;
    };
    let rule = ImageRule {
        reference: Reference::Llvmpipe,
        tolerance: diff::TOLERANCE,
    };
    let stdout = built.compare_images(&[], &|_| rule);
    let from = |symbol: &str| {
        stdout
            .lines()
            .find_map(|l| l.strip_prefix(&format!("{symbol}: ")))
            .unwrap_or_else(|| panic!("no {symbol} line in {stdout:?}"))
            .to_string()
    };
    let parvo_lib = support::prefix().lib_dir.join(xtask::SONAME);
    assert_eq!(Path::new(&from("glTexImage2D")), parvo_lib);
    for glu in ["gluSphere", "gluBuild2DMipmaps"] {
        let lib = from(glu);
        assert!(
            lib.contains("libGLU"),
            "{glu} from {lib}, not Mesa's libGLU"
        );
    }
}

/// One record of `buffers.c`: a format/type pair's binding and bytes.
#[derive(Debug, Clone)]
struct BufferCase {
    format: u32,
    ty: u32,
    made: bool,
    width: usize,
    height: usize,
    row_length: usize,
    y_up: bool,
    bits: [i32; 4],
    guard_ok: bool,
    bytes: Vec<u8>,
    /// OSMesaGetDepthBuffer: (width, height, bytes per value, raw values).
    depth: Option<(usize, usize, usize, Vec<u8>)>,
}

fn parse_buffers(bytes: &[u8]) -> Vec<BufferCase> {
    let mut at = 0;
    let u32_at = |at: &mut usize| {
        let v = u32::from_ne_bytes(bytes[*at..*at + 4].try_into().unwrap());
        *at += 4;
        v
    };
    let mut cases: Vec<BufferCase> = Vec::new();
    while at < bytes.len() {
        let magic = &bytes[at..at + 4];
        at += 4;
        match magic {
            b"PVBF" => {
                let mut f: Vec<u32> = (0..7).map(|_| u32_at(&mut at)).collect();
                let bits = [0; 4].map(|_| u32_at(&mut at) as i32);
                let guard_ok = u32_at(&mut at) != 0;
                let n = u32_at(&mut at) as usize;
                let data = bytes[at..at + n].to_vec();
                at += n;
                f.truncate(7);
                cases.push(BufferCase {
                    format: f[0],
                    ty: f[1],
                    made: f[2] != 0,
                    width: f[3] as usize,
                    height: f[4] as usize,
                    row_length: f[5] as usize,
                    y_up: f[6] != 0,
                    bits,
                    guard_ok,
                    bytes: data,
                    depth: None,
                });
            }
            b"PVDP" => {
                let ok = u32_at(&mut at) != 0;
                let (w, h, bpv) = (
                    u32_at(&mut at) as usize,
                    u32_at(&mut at) as usize,
                    u32_at(&mut at) as usize,
                );
                let n = u32_at(&mut at) as usize;
                let data = bytes[at..at + n].to_vec();
                at += n;
                let case = cases.last_mut().expect("a depth record follows a buffer");
                case.depth = ok.then_some((w, h, bpv, data));
            }
            other => panic!("bad record {other:?} at {}", at - 4),
        }
    }
    cases
}

// OSMesa's values (Mesa's <GL/osmesa.h>, <GL/gl.h>).
const OSMESA_RGBA: u32 = 0x1908;
const OSMESA_BGRA: u32 = 0x1;
const OSMESA_ARGB: u32 = 0x2;
const OSMESA_RGB: u32 = 0x1907;
const OSMESA_BGR: u32 = 0x4;
const GL_UNSIGNED_BYTE: u32 = 0x1401;
const GL_UNSIGNED_SHORT: u32 = 0x1403;
const GL_FLOAT: u32 = 0x1406;
const GL_UNSIGNED_SHORT_5_6_5: u32 = 0x8363;

impl BufferCase {
    /// The buffer as an RGBA8 image (alpha 255 where the format has none),
    /// bottom row first, decoded as Mesa lays the format/type out.
    fn to_rgba8(&self) -> Image {
        let (w, h) = (self.width, self.height);
        let stride_px = if self.row_length > 0 {
            self.row_length
        } else {
            w
        };
        let comp = match self.ty {
            GL_UNSIGNED_SHORT | GL_UNSIGNED_SHORT_5_6_5 => 2,
            GL_FLOAT => 4,
            _ => 1,
        };
        let order: &[usize] = match (self.format, self.ty) {
            (_, GL_UNSIGNED_SHORT_5_6_5) => &[],
            (OSMESA_BGRA, GL_UNSIGNED_BYTE) => &[2, 1, 0, 3],
            (OSMESA_ARGB, GL_UNSIGNED_BYTE) => &[3, 0, 1, 2],
            (OSMESA_RGB, _) => &[0, 1, 2],
            (OSMESA_BGR, _) => &[2, 1, 0],
            _ => &[0, 1, 2, 3],
        };
        let bpp = if order.is_empty() {
            2
        } else {
            order.len() * comp
        };
        let mut data = Vec::with_capacity(w * h * 4);
        for y in 0..h {
            let row = if self.y_up { y } else { h - 1 - y };
            for x in 0..w {
                let px = &self.bytes[(row * stride_px + x) * bpp..][..bpp];
                let mut c = [0, 0, 0, 255u8];
                if order.is_empty() {
                    let v = u16::from_ne_bytes([px[0], px[1]]) as u32;
                    let widen = |x: u32, max: u32| ((x * 255 + max / 2) / max) as u8;
                    c = [
                        widen(v >> 11, 31),
                        widen((v >> 5) & 63, 63),
                        widen(v & 31, 31),
                        255,
                    ];
                } else {
                    for (k, &ch) in order.iter().enumerate() {
                        let b = &px[k * comp..(k + 1) * comp];
                        c[ch] = match comp {
                            1 => b[0],
                            2 => ((u16::from_ne_bytes([b[0], b[1]]) as u32 + 128) / 257) as u8,
                            _ => {
                                let v = f32::from_ne_bytes([b[0], b[1], b[2], b[3]]);
                                (v.clamp(0.0, 1.0) * 255.0).round() as u8
                            }
                        };
                    }
                }
                data.extend_from_slice(&c);
            }
        }
        Image {
            width: w,
            height: h,
            channels: 4,
            stride: w * 4,
            compared: true,
            data,
        }
    }

    /// The depth values as u32s.
    fn depth_values(&self) -> Option<(usize, Vec<u32>)> {
        let (_, _, bpv, raw) = self.depth.as_ref()?;
        let values = raw
            .chunks_exact(*bpv)
            .map(|c| match bpv {
                2 => u16::from_ne_bytes([c[0], c[1]]) as u32,
                _ => u32::from_ne_bytes([c[0], c[1], c[2], c[3]]),
            })
            .collect();
        Some((*bpv, values))
    }

    fn label(&self) -> String {
        format!(
            "format 0x{:x} type 0x{:x} row length {} y_up {}",
            self.format, self.ty, self.row_length, self.y_up
        )
    }
}

// Every buffer format and type against Mesa's bytes: OSMesaMakeCurrent
// takes the same format/type pairs (parvo also takes OSMESA_BGR with
// GL_UNSIGNED_BYTE, which Mesa 22.3 refuses), writes the same layout
// (16-bit and float BGRA and ARGB in Mesa's RGBA order), within the
// tolerance once decoded to 8 bits (parvo renders in 8 bits: a GLushort
// holds c · 257, a float c / 255; RGB 565 within one step of its 5 or 6
// bits), never past the buffer; and OSMesaGetDepthBuffer's layout (bytes
// per value, row order) and values agree with Mesa's.
#[test]
fn every_buffer_format_and_type_against_mesas_bytes() {
    let Some((_, built)) = build("buffers", &source("buffers"), &["-lOSMesa", "-lm"]) else {
        return;
    };
    let mesa: [Vec<BufferCase>; 2] = [0, 1].map(|i| parse_buffers(&built.run(Run::Mesa(i), &[]).0));
    let parvo = parse_buffers(&built.run(Run::Parvo, &[]).0);
    assert_eq!(parvo.len(), mesa[0].len());
    let find = |cases: &[BufferCase], format, ty| {
        cases
            .iter()
            .find(|c| c.format == format && c.ty == ty && c.row_length == 0)
            .cloned()
            .unwrap()
    };
    let mut failures = Vec::new();
    for (k, p) in parvo.iter().enumerate() {
        let m = [&mesa[0][k], &mesa[1][k]];
        assert_eq!(
            (p.format, p.ty, p.row_length),
            (m[0].format, m[0].ty, m[0].row_length)
        );
        let label = p.label();
        // Which pairs are taken: Mesa's, plus BGR bytes.
        let parvo_only = p.format == OSMESA_BGR && p.ty == GL_UNSIGNED_BYTE;
        assert_eq!(m[0].made, m[1].made, "{label}: Mesa's drivers disagree");
        assert_eq!(
            p.made,
            m[0].made || parvo_only,
            "{label}: OSMesaMakeCurrent"
        );
        if !p.made {
            continue;
        }
        assert!(p.guard_ok, "{label}: parvo wrote past the buffer");
        // parvo's bits: 8 per component it keeps (5/6/5 for 565).
        let want_bits = match (p.format, p.ty) {
            (_, GL_UNSIGNED_SHORT_5_6_5) => [5, 6, 5, 0],
            (OSMESA_RGB | OSMESA_BGR, _) => [8, 8, 8, 0],
            _ => [8, 8, 8, 8],
        };
        assert_eq!(p.bits, want_bits, "{label}: GL_RED_BITS .. GL_ALPHA_BITS");
        // The references: Mesa's bytes of the same pair, except where
        // Mesa 22.3 has none (BGR bytes: its RGB bytes swapped, which the
        // decoding does) or writes nothing usable (RGB shorts: llvmpipe
        // writes nothing, softpipe garbage; its RGBA shorts instead).
        let references: Vec<BufferCase> = match (p.format, p.ty) {
            (OSMESA_BGR, GL_UNSIGNED_BYTE) => [0, 1]
                .map(|i| find(&mesa[i], OSMESA_RGB, GL_UNSIGNED_BYTE))
                .to_vec(),
            (OSMESA_RGB, GL_UNSIGNED_SHORT) => [0, 1]
                .map(|i| find(&mesa[i], OSMESA_RGBA, GL_UNSIGNED_SHORT))
                .to_vec(),
            _ => m.iter().map(|c| (*c).clone()).collect(),
        };
        let tolerance = if p.ty == GL_UNSIGNED_SHORT_5_6_5 {
            // One step of 5 bits is 8.2 levels of 8: parvo narrows its
            // 8-bit colour, Mesa the float one.
            Tolerance {
                level: 9,
                max_percent: diff::TOLERANCE.max_percent,
            }
        } else {
            diff::TOLERANCE
        };
        let mine = p.to_rgba8();
        let mut lines = Vec::new();
        let mut accepted = false;
        for (i, r) in references.iter().enumerate() {
            let mut theirs = r.to_rgba8();
            if p.format == OSMESA_RGB || p.format == OSMESA_BGR {
                // No alpha in the buffer (the RGBA reference's is dropped).
                for px in theirs.data.chunks_exact_mut(4) {
                    px[3] = 255;
                }
            }
            let a = compare::measure(&mine, &theirs).unwrap();
            accepted |= tolerance.accepts(&a);
            lines.push(format!(
                "  vs {}: {}",
                MESA_DRIVERS[i].0,
                compare::summary(&a)
            ));
        }
        println!("{label}\n{}", lines.join("\n"));
        if !accepted {
            failures.push(format!("{label}:\n{}", lines.join("\n")));
        }
        // The bytes the layout leaves alone (row length padding) are as
        // they were, as in Mesa.
        if p.row_length > 0 {
            let bpp = p.bytes.len() / (p.row_length * p.height);
            for row in p.bytes.chunks_exact(p.row_length * bpp) {
                assert!(
                    row[p.width * bpp..].iter().all(|&b| b == 0xA5),
                    "{label}: padding"
                );
            }
        }
        // The depth buffer.
        let (bpv, values) = p.depth_values().expect("a depth buffer");
        let (mesa_bpv, mesa_values) = references[0].depth_values().expect("Mesa's depth buffer");
        assert_eq!(bpv, mesa_bpv, "{label}: depth bytes per value");
        assert_eq!(values.len(), mesa_values.len());
        let max = if bpv == 2 { 65535.0 } else { 16_777_215.0 };
        // Cleared: 1.0; the quad (z_eye −0.25 under glOrtho(.., −1, 1):
        // z_ndc 0.25, window z 0.625), where the triangle is not nearer.
        let at = |z: f64| (z * max).round() as u32;
        assert_eq!(values[0], at(1.0), "{label}: cleared depth");
        assert_eq!(values[0], mesa_values[0]);
        let quad = 30 + p.width * 20; // pixel (30, 20), inside the quad only
        assert_eq!(values[quad], at(0.625), "{label}: the quad's depth");
        assert_eq!(mesa_values[quad], at(0.625), "{label}: Mesa's quad depth");
        // On the sloped triangle, within 2^-20 of the range (16 units of
        // 24 bits) or 2 units of Mesa's: both interpolate z in floats.
        let close = (max / 1_048_576.0f64).max(2.0);
        let worst = values
            .iter()
            .zip(&mesa_values)
            .map(|(&a, &b)| a.abs_diff(b))
            .max()
            .unwrap();
        let near = values
            .iter()
            .zip(&mesa_values)
            .filter(|(&a, &b)| (a.abs_diff(b) as f64) <= close)
            .count();
        println!("  depth: {bpv} bytes per value, worst difference {worst} units");
        // Edge pixels the two cover differently may differ wholly.
        let allowed = tolerance.allowed_pixels(values.len()).max(2);
        assert!(
            values.len() - near <= allowed,
            "{label}: {} depth values differ from Mesa's by more than {close} (worst {worst})",
            values.len() - near
        );
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

// Switching buffers, sizes and contexts: the viewport the first binding
// set survives a binding of another size (as in Mesa), OSMesaGetColorBuffer
// follows the binding, and what each buffer holds at the end, after the
// contexts moved on, is Mesa's picture.
#[test]
fn switching_buffers_sizes_and_contexts() {
    let Some((_, built)) = build("switching", &source("switching"), toolchain::MESA_LIBS) else {
        return;
    };
    let lines = |stdout: &str| -> Vec<String> {
        stdout
            .lines()
            .filter(|l| !l.starts_with("GL_RENDERER"))
            .map(str::to_string)
            .collect()
    };
    let mesa_lines = lines(&built.run(Run::Mesa(1), &[]).1);
    let parvo_stdout = built.compare_images(&[], &|_| DEFAULT_RULE);
    assert_eq!(lines(&parvo_stdout), mesa_lines);
    assert!(mesa_lines.contains(&"viewport a on a3 96x40: 0 0 64 64".to_string()));
}

// Bad input: every call whose result Mesa defines returns what Mesa's
// returns (NULL contexts, GL_FALSE bindings, GL's error codes), line for
// line; the calls on which Mesa would crash (NULL, destroyed or foreign
// contexts, no current context, a NULL attribute list, a context current
// on two threads at once) are refused, and the program lives.
#[test]
fn bad_input_is_refused_as_mesa_refuses_it() {
    let Some((_, built)) = build(
        "bad_input",
        &source("bad_input"),
        &["-lOSMesa", "-lpthread"],
    ) else {
        return;
    };
    let without_renderer = |stdout: &str| -> Vec<String> {
        stdout
            .lines()
            .filter(|l| !l.starts_with("GL_RENDERER"))
            .map(str::to_string)
            .collect()
    };
    let parvo = without_renderer(&built.run(Run::Parvo, &[]).1);
    for (i, (driver, _)) in MESA_DRIVERS.iter().enumerate() {
        let mesa = without_renderer(&built.run(Run::Mesa(i), &[]).1);
        assert_eq!(parvo, mesa, "vs {driver}");
    }
    let (alive, beyond) = built.run(Run::Parvo, &["--beyond-mesa"]);
    assert_eq!(alive, b"alive\n");
    let tail: Vec<&str> = beyond
        .lines()
        .skip_while(|l| *l != "-- beyond Mesa")
        .collect();
    let expected = [
        "-- beyond Mesa",
        "attribs NULL list: non-null",
        "depth buffer before any binding: 0",
        "... its pointer: null",
        "attribs core profile: null",
        "create with a bogus sharelist: null",
        "make current 16385 wide: 0",
        "colour buffer of NULL: 0",
        "depth buffer of NULL: 0",
        "OSMesaGetIntegerv without a context: -5",
        "glGetError without a context: 0",
        "glGetString without a context: null",
        "make current here: 1",
        "while current here:",
        "other thread: make current: 0, current: none",
        "still current here: 1",
        "released here:",
        "other thread: make current: 1, current: shared",
        "make current here after the thread ended: 1",
        "green from the other thread: 1",
        "current after destroying it: null",
        "make current destroyed: 0",
        "make current destroyed (2): 0",
        "-- alive",
    ];
    assert_eq!(tail, expected);
}

// A few of crates/parvo-gl's differential programs (tests/c), built
// against Mesa and run unchanged: the same pictures as when they are
// linked against libparvo_gl.so (mesa_diff.rs), now through the loader.
#[test]
fn mesa_programs_run_unchanged() {
    for name in [
        "textured_cube",
        "wrap_modes",
        "env_modes",
        "vertex_arrays",
        "read_pixels",
        "multitexture",
    ] {
        let source = toolchain::c_source_dir().join(format!("{name}.c"));
        let Some((_, built)) = build(name, &source, toolchain::MESA_LIBS) else {
            return;
        };
        built.compare_images(&[], &|_| DEFAULT_RULE);
    }
}

/// Every program in this crate's `tests/c` is run by a test.
#[test]
fn every_c_program_has_a_test() {
    let mut found: Vec<String> =
        std::fs::read_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/c"))
            .expect("tests/c exists")
            .filter_map(|entry| entry.ok()?.file_name().into_string().ok())
            .filter_map(|file| file.strip_suffix(".c").map(str::to_string))
            .collect();
    found.sort();
    // procs.c is run by tests/exports.rs.
    assert_eq!(
        found,
        ["bad_input", "buffers", "glu_scene", "procs", "switching"]
    );
}
