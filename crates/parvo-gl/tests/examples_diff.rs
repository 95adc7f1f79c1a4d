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
//! Programs that use parvo's extensions (GL_PER_PIXEL_LIGHTING_PARVO,
//! GL_BUMP_PARVO: `examples/parvo_ext.h`) cannot run them on Mesa. They
//! look the extensions up at run time and, where they are missing (Mesa)
//! or when given `--gl-only`, draw a GL-only fallback instead. Each is
//! tested twice: its `--gl-only` run is a [`Case`] compared with Mesa like
//! any other program, and its full run is a [`ParvoOnly`]: built against
//! parvo alone, it must run without a GL error (the programs exit with 3
//! on one), and cell by cell it must differ from its own `--gl-only`
//! picture where it uses an extension and equal it, byte for byte, where
//! it draws with GL alone ([`Cell`]).
//!
//! Without a C compiler or Mesa's OSMesa the tests print `SKIPPED: ...` and
//! pass.

#[allow(dead_code)] // the diff helpers this test does not use
mod common;

use common::compare::Tolerance;
use common::diff::{
    self, ImageRule, Output, Program, Reference, DEFAULT_RULE, LLVMPIPE_BLEND_WEIGHT, TOLERANCE,
};
use common::image::Image;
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
/// The GL-only fallbacks (768x256, 768x512, 768x384): lecture_orange 6,
/// bump_vs_plain 43, per_pixel_lighting 2 (parvo: 0 from llvmpipe, 0 from
/// softpipe, 0 from llvmpipe). So those pictures are held to the default
/// rule against either driver. The environment pictures of issue 8:
/// shadow_map (1024x480) parvo vs llvmpipe 0 over 2 levels (softpipe vs
/// llvmpipe 7141: softpipe's depth compare under GL_LINEAR), held to the
/// default rule; cube_map_reflection (1280x320) parvo vs llvmpipe 1446
/// over 2 and 47 over 12 levels, all on the mipmapped mirrors' rims, where
/// the footprints are largest (softpipe vs llvmpipe 7136 over 2; see the
/// cube-map rules in `mesa_diff.rs`), held to llvmpipe with its blend
/// weight; env_map_from_scene below its own rule.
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
    // A lit scene from display lists: nested lists, glCallLists over a
    // glListBase, glPushAttrib(GL_LIGHTING_BIT) in a list, per-vertex
    // lighting with a positional and a directional light (§5.4, §2.14,
    // §6.1.14).
    Case {
        name: "lit_lists",
        program: "lit_lists",
        args: &[],
        rule: DEFAULT_RULE,
    },
    // The GL-only fallbacks of the programs with parvo extensions
    // ([`PARVO_ONLY`]): the lecture's orange lit per vertex (§2.14) with
    // the peel on one unit (§3.13), the brick wall lit per vertex beside
    // DOT3 (§3.13.2), the coarse sphere lit per vertex twice.
    // An evaluated Bezier surface: glMap2 positions and texture
    // coordinates, GL_AUTO_NORMAL under GL lighting, a glMap1 curve with a
    // colour map (§5.1).
    Case {
        name: "bezier_surface",
        program: "bezier_surface",
        args: &[],
        rule: DEFAULT_RULE,
    },
    // Picking with gluPickMatrix and GL_SELECT, the hits marked (§5.2).
    Case {
        name: "picking",
        program: "picking",
        args: &[],
        rule: DEFAULT_RULE,
    },
    // Text from a 5x7 glBitmap font at three sizes, labels at projected
    // raster positions, depth tested, glWindowPos (§2.13, §3.7).
    Case {
        name: "bitmapped_text",
        program: "bitmapped_text",
        args: &[],
        rule: DEFAULT_RULE,
    },
    Case {
        name: "lecture_orange_gl_only",
        program: "lecture_orange",
        args: &["--gl-only"],
        rule: DEFAULT_RULE,
    },
    Case {
        name: "bump_vs_plain_gl_only",
        program: "bump_vs_plain",
        args: &["--gl-only"],
        rule: DEFAULT_RULE,
    },
    Case {
        name: "per_pixel_lighting_gl_only",
        program: "per_pixel_lighting",
        args: &["--gl-only"],
        rule: DEFAULT_RULE,
    },
    // The two-pass shadow map, GL lighting in both parts, nearest beside
    // percentage-closer filtering (§2.14, §3.5.5, §3.8.2, §3.8.14).
    Case {
        name: "shadow_map",
        program: "shadow_map",
        args: &[],
        rule: DEFAULT_RULE,
    },
    // A mipmapped cube map reflected (GL_REFLECTION_MAP), and an 8x8 one
    // magnified with and without GL_TEXTURE_CUBE_MAP_SEAMLESS (§2.11.4,
    // §3.8.6).
    Case {
        name: "cube_map_reflection",
        program: "cube_map_reflection",
        args: &[],
        rule: ImageRule {
            reference: Reference::Llvmpipe,
            tolerance: LLVMPIPE_BLEND_WEIGHT,
        },
    },
    // A cube map captured from a lit room with glCopyTexImage2D, a sphere
    // map resampled from it, mirrors with each (§2.11.4, §3.8.2, §3.8.6).
    Case {
        name: "env_map_from_scene",
        program: "env_map_from_scene",
        args: &[],
        rule: ImageRule {
            reference: Reference::Llvmpipe,
            tolerance: THREE_MIPMAPPED_PASSES,
        },
    },
    // The lit torus and sphere mirrored in a stencilled floor, the mirror
    // image cut at the floor by a user clip plane, a stencilled planar
    // shadow (GL 1.5 §2.11, §2.14, §4.1.4, §4.1.7). Measured: 1 pixel
    // over 2 levels from llvmpipe.
    Case {
        name: "stencil_reflection",
        program: "stencil_reflection",
        args: &[],
        rule: DEFAULT_RULE,
    },
    // A lit height-field terrain under GL_LINEAR, GL_EXP and GL_EXP2 fog
    // (768x256; GL 1.5 §3.10, §2.14.3). Measured: no pixel over 1 level
    // from llvmpipe.
    Case {
        name: "fogged_landscape",
        program: "fogged_landscape",
        args: &[],
        rule: DEFAULT_RULE,
    },
];

/// [`LLVMPIPE_BLEND_WEIGHT`] with room for llvmpipe's blend weight
/// compounded over three mipmapped passes (`env_map_from_scene`: the
/// floor's trilinear texture in each captured face, the captured cube
/// map's own mipmaps in the sphere map's resampling, both again in the
/// final mirrors). Measured (Mesa 22.3.6, 960x960 = 921600 pixels): parvo
/// vs llvmpipe 436 pixels over 12 levels, 113 over 16, 30 over 24; vs
/// softpipe 8070 over 16 (softpipe vs llvmpipe 7644), softpipe's cube λ
/// being max(|∂r|) over the unprojected direction (see `mesa_diff.rs`).
const THREE_MIPMAPPED_PASSES: Tolerance = Tolerance {
    level: 16,
    max_percent: TOLERANCE.max_percent,
};

/// What a cell of a parvo-only program's picture must be against the
/// same program's `--gl-only` picture.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Cell {
    /// Drawn with GL alone: the same bytes.
    Same,
    /// Drawn with an extension: at least 2 % of its pixels more than 2
    /// levels apart.
    Differs,
    /// Lit per pixel rather than per vertex, nothing else: not checked
    /// (the images differ a little, where Gouraud shading does).
    Any,
}

/// A program run with parvo's extensions, checked against its own
/// GL-only picture (see the module's doc). Its picture is a grid of
/// `cells` (columns, rows, row 0 on top), square cells of the largest side
/// that fits, centred, as the programs lay them out.
struct ParvoOnly {
    program: &'static str,
    /// The columns, the rows, and what each cell (row by row) must be.
    cells: (usize, usize, &'static [Cell]),
}

/// The programs with parvo extensions.
const PARVO_ONLY: &[ParvoOnly] = &[
    // The orange: the bump map's dimples in the third cell; the first two
    // lit per pixel (GL_PER_PIXEL_LIGHTING_PARVO).
    ParvoOnly {
        program: "lecture_orange",
        cells: (3, 1, &[Cell::Any, Cell::Any, Cell::Differs]),
    },
    // The wall: the plain column lit per pixel, the bump column bumped,
    // DOT3 GL's own.
    ParvoOnly {
        program: "bump_vs_plain",
        cells: (
            3,
            2,
            &[
                Cell::Any,
                Cell::Differs,
                Cell::Same,
                Cell::Any,
                Cell::Differs,
                Cell::Same,
            ],
        ),
    },
    // The coarse sphere: per vertex, then per pixel.
    ParvoOnly {
        program: "per_pixel_lighting",
        cells: (2, 1, &[Cell::Same, Cell::Differs]),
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

#[test]
fn lit_lists() {
    check("lit_lists");
}

#[test]
fn bezier_surface() {
    check("bezier_surface");
}

#[test]
fn picking() {
    check("picking");
}

#[test]
fn bitmapped_text() {
    check("bitmapped_text");
}

#[test]
fn lecture_orange_gl_only() {
    check("lecture_orange_gl_only");
}

#[test]
fn bump_vs_plain_gl_only() {
    check("bump_vs_plain_gl_only");
}

#[test]
fn per_pixel_lighting_gl_only() {
    check("per_pixel_lighting_gl_only");
}

#[test]
fn shadow_map() {
    check("shadow_map");
}

#[test]
fn cube_map_reflection() {
    check("cube_map_reflection");
}

#[test]
fn env_map_from_scene() {
    check("env_map_from_scene");
}

#[test]
fn stencil_reflection() {
    check("stencil_reflection");
}

#[test]
fn fogged_landscape() {
    check("fogged_landscape");
}

/// Compiles `program` against parvo alone and runs it with `args`: its
/// picture, or a panic with the compiler's or the program's complaint (a
/// GL error exits with 3).
fn run_parvo(setup: &diff::Setup, program: &str, name: &str, args: &[&str]) -> Image {
    let lib = diff::parvo_library_dir();
    let dir = diff::work_dir("examples_diff", name);
    let exe = dir.join(format!("{name}_parvo"));
    let source = toolchain::examples_dir().join(format!("{program}.c"));
    let link = vec![
        format!("-L{}", lib.display()),
        "-lparvo_gl".to_string(),
        format!("-Wl,-rpath,{}", lib.display()),
        "-lm".to_string(),
    ];
    toolchain::compile(&setup.cc, &source, &exe, &link)
        .unwrap_or_else(|e| panic!("{program} does not build against parvo:\n{e}"));
    let out = dir.join(format!("{name}.ppm"));
    let args: Vec<String> = args.iter().map(|a| a.to_string()).collect();
    let bytes = toolchain::run_with_args(&exe, &out, &args, &[])
        .unwrap_or_else(|e| panic!("{name} under parvo: {e}"));
    common::image::parse_ppm(&bytes).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// A parvo-only program: runs with its extensions without a GL error, is
/// not blank, and each cell is what [`Cell`] says against the `--gl-only`
/// picture.
fn check_parvo_only(program: &str) {
    let Some(setup) = diff::setup() else { return };
    let p = PARVO_ONLY
        .iter()
        .find(|p| p.program == program)
        .unwrap_or_else(|| panic!("no parvo-only program {program}"));
    let full = run_parvo(setup, program, &format!("{program}_parvo_only"), &[]);
    let gl_only = run_parvo(
        setup,
        program,
        &format!("{program}_parvo_gl_only"),
        &["--gl-only"],
    );
    assert_eq!((full.width, full.height), (gl_only.width, gl_only.height));
    let background = full.pixel(0, 0).to_vec();
    let lit = (0..full.height)
        .flat_map(|y| (0..full.width).map(move |x| (x, y)))
        .filter(|&(x, y)| full.pixel(x, y) != background.as_slice())
        .count();
    assert!(
        lit * 4 > full.pixel_count(),
        "{program}: only {lit} pixels drawn"
    );
    let (cols, rows, cells) = p.cells;
    assert_eq!(cells.len(), cols * rows);
    let side = (full.width / cols).min(full.height / rows);
    let (x0, y0) = (
        (full.width - cols * side) / 2,
        (full.height - rows * side) / 2,
    );
    for (k, want) in cells.iter().enumerate() {
        let (col, row) = (k % cols, k / cols);
        // Rows counted from the top; the image's y from the bottom.
        let ys = y0 + (rows - 1 - row) * side..y0 + (rows - row) * side;
        let xs = x0 + col * side..x0 + (col + 1) * side;
        let mut differ = 0;
        let mut unequal = 0;
        for y in ys.clone() {
            for x in xs.clone() {
                let (a, b) = (full.pixel(x, y), gl_only.pixel(x, y));
                unequal += (a != b) as usize;
                differ += a.iter().zip(b).any(|(p, q)| p.abs_diff(*q) > 2) as usize;
            }
        }
        println!(
            "{program} cell ({col}, {row}): {unequal} pixels not equal to --gl-only's, \
             {differ} more than 2 levels apart, of {}",
            side * side
        );
        match want {
            Cell::Same => assert_eq!(unequal, 0, "{program} cell ({col}, {row})"),
            Cell::Differs => assert!(
                differ * 50 > side * side,
                "{program} cell ({col}, {row}): only {differ} pixels differ"
            ),
            Cell::Any => {}
        }
    }
}

#[test]
fn lecture_orange_parvo_only() {
    check_parvo_only("lecture_orange");
}

#[test]
fn bump_vs_plain_parvo_only() {
    check_parvo_only("bump_vs_plain");
}

#[test]
fn per_pixel_lighting_parvo_only() {
    check_parvo_only("per_pixel_lighting");
}

/// The C programs that draw a picture of the Rust gallery, by name (the
/// picture's and the program's), and the most any channel of parvo's
/// render may differ from the gallery's PNG in `docs/gallery`.
const GALLERY_PICTURES: &[(&str, u8)] = &[
    ("shadow_map", 0),
    ("cube_map_reflection", 0),
    // glGenerateMipmap on the floor texture in the gallery,
    // GL_GENERATE_MIPMAP in C; the same box filter, one rounding apart.
    ("env_map_from_scene", 1),
];

/// The C programs draw the same triangles as the gallery's Rust code, so
/// parvo renders them as the gallery's PNGs show them (a C ABI that drew
/// differently from the Rust API would show here first).
#[test]
fn c_examples_draw_the_gallery_pictures() {
    let Some(setup) = diff::setup() else { return };
    let gallery = toolchain::examples_dir().join("../docs/gallery");
    for &(name, max_diff) in GALLERY_PICTURES {
        let ours = run_parvo(setup, name, &format!("{name}_gallery"), &[]);
        let png = image::open(gallery.join(format!("{name}.png")))
            .unwrap_or_else(|e| panic!("docs/gallery/{name}.png: {e}"))
            .to_rgb8();
        assert_eq!(
            (ours.width, ours.height),
            (png.width() as usize, png.height() as usize),
            "{name}"
        );
        let mut worst = 0;
        for (x, y, p) in png.enumerate_pixels() {
            // The PNG's first row is the top one; the PPM image's y is
            // counted from the bottom.
            let q = ours.pixel(x as usize, ours.height - 1 - y as usize);
            for c in 0..3 {
                worst = worst.max(p[c].abs_diff(q[c]));
            }
        }
        assert!(
            worst <= max_diff,
            "{name}: parvo's C render differs from docs/gallery/{name}.png by {worst} levels"
        );
    }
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
        "lit_lists",
        "lecture_orange_gl_only",
        "bump_vs_plain_gl_only",
        "per_pixel_lighting_gl_only",
        "shadow_map",
        "cube_map_reflection",
        "env_map_from_scene",
        "bezier_surface",
        "picking",
        "bitmapped_text",
        "stencil_reflection",
        "fogged_landscape",
    ];
    let mut names: Vec<&str> = CASES.iter().map(|c| c.name).collect();
    names.sort();
    let mut tested = tested.to_vec();
    tested.sort();
    assert_eq!(names, tested);
    // Every program with an extension has its GL-only case.
    for p in PARVO_ONLY {
        assert!(
            CASES
                .iter()
                .any(|c| c.program == p.program && c.args.contains(&"--gl-only")),
            "{}",
            p.program
        );
    }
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
