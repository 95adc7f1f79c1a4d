//! Differential test of parvo's C ABI against Mesa.
//!
//! Every C program in `tests/c` is a plain GL 1.x + OSMesa program. Each is
//! compiled twice with the system C compiler: against Mesa
//! (`-lOSMesa -lGLU -lm`) and against the `libparvo_gl.so` cargo builds for
//! this test profile (`-lparvo_gl -lm`). The Mesa build runs under both of
//! Mesa's software drivers (softpipe and llvmpipe, chosen with
//! `GALLIUM_DRIVER`), the parvo build once, and the images are compared with
//! the rule in [`TOLERANCE`] (or, for the few images listed in
//! [`IMAGE_RULES`], a documented per-image rule). The GL spec sections each program checks are
//! named in the program's header comment and in the test's doc comment.
//!
//! Without a C compiler or Mesa's OSMesa the tests print `SKIPPED: ...` and
//! pass; `.ci/run` installs both.
//!
//! `cargo test -p parvo-gl --test mesa_diff -- --ignored --nocapture` runs
//! [`measure_mesa_driver_agreement`], which prints the softpipe-vs-llvmpipe
//! table recorded in the notes that justify [`TOLERANCE`].

#[allow(dead_code)] // the helpers only tests/examples_diff.rs uses
mod common;

use common::compare::Tolerance;
use common::diff::{
    self, ImageRule, Output, Program, Reference, DEFAULT_RULE, LLVMPIPE_BLEND_WEIGHT, TOLERANCE,
};
use common::toolchain;

/// Per-image exceptions to [`DEFAULT_RULE`]: (program, image indices, rule).
///
/// They exist for the mipmap images, where Mesa's two drivers approximate
/// the spec differently and disagree with each other far beyond
/// [`TOLERANCE`] (measured with `measure_mesa_driver_agreement`; the
/// numbers are softpipe vs llvmpipe, then parvo vs the chosen driver):
///
/// - Softpipe for the frontal quads of `mipmap_levels` (images 0-2): the
///   LOD is exact there (axis-aligned, constant), and softpipe's trilinear
///   blend weight is the spec's (75/25 at λ = 0.25 gives 191.25 → 192)
///   while llvmpipe's is not (202: about 0.79/0.21): the drivers differ by
///   up to 12 levels on all mipmap-linear pixels (50%, 50%, 12.5% of the
///   images). parvo vs softpipe: at most 1 level.
/// - Llvmpipe for the receding planes with a single level per pixel
///   (`mipmap_levels` 3-4 with flat-coloured levels, `mipmap_filters` 0-1
///   with the checkerboard): llvmpipe's ρ is the spec's exact form, which
///   parvo matches pixel for pixel on the flat levels, while softpipe
///   approximates ρ and moves the level boundaries (softpipe vs llvmpipe:
///   1.7% of pixels over 8 levels on the flat levels).
/// - Llvmpipe with 12 levels for the receding planes that blend two levels
///   (`mipmap_levels` 5-6, `mipmap_filters` 2-4): softpipe's ρ
///   approximation moves the blend by up to 53 levels (14-15% of pixels
///   over 8 levels vs llvmpipe or parvo), while llvmpipe's level choice is
///   exact and its only error is the blend weight, measured at up to 11
///   levels on the frontal quads above; 12 allows that plus one rounding
///   step. (parvo vs llvmpipe there: at most 12 levels on the flat levels;
///   on the checkerboard at most 6 for GL_LINEAR_MIPMAP_LINEAR, and for
///   GL_NEAREST_MIPMAP_LINEAR 2 pixels (0.005%) over 8 levels, at most 24.)
///
/// Anisotropic filtering (EXT_texture_filter_anisotropic leaves the filter
/// to the implementation; parvo probes along the major axis, Mesa runs an
/// elliptical Gaussian) is compared only where the result is pinned down,
/// in `aniso_footprints.c` (numbers measured against Mesa 22.3.6):
///
/// - Softpipe for the level choice on flat-coloured levels under
///   GL_LINEAR_MIPMAP_LINEAR (`aniso_footprints` 0-1, anisotropy 4 and
///   16): every footprint has an integer λ' = log2(Pmax / N), which is also
///   softpipe's level, and parvo equals softpipe on every pixel (max
///   difference 0). Llvmpipe applies no maxAniso cap to its level and
///   differs on the capped cells (25% and 6.25% of the pixels, by up to 255).
///   Any wrong level is a whole cell (6.25%) off by 100+ levels; with
///   anisotropy off, 14 of the 16 cells are.
/// - Llvmpipe for the same under GL_LINEAR_MIPMAP_NEAREST, anisotropy 16
///   (`aniso_footprints` 2, the one cell past the cap left out): softpipe
///   filters isotropically under a *_MIPMAP_NEAREST filter (81% of the
///   pixels differ), llvmpipe anisotropically, and parvo equals llvmpipe on
///   every pixel.
/// - [`DEFAULT_RULE`] for the columns (stripes along the footprint's major
///   axis, `aniso_footprints` 3-7): softpipe vs llvmpipe at most 2 levels,
///   parvo's anisotropy 4 and 16 and its EWA (vs Mesa's anisotropy 16) at
///   most 2 levels from both drivers on ratio 2..4 (images 3-5); on ratio
///   2..8 (images 6-7) at most 3, and over 2 on 2 and 1 pixels (19
///   allowed). With anisotropy off parvo is over 2 levels away on 41% and
///   48% of the pixels, by up to 25 and 43.
///
/// Percentage-closer filtering (`shadow_map` 1, GL_LINEAR with
/// GL_COMPARE_R_TO_TEXTURE; numbers measured against Mesa 22.3.6): GL 1.5
/// §3.8.14 leaves the combination of several comparisons to the
/// implementation. Llvmpipe compares each of the 2x2 texels and blends the
/// results with the bilinear weights, as hardware does and as parvo does;
/// softpipe filters the depths first and compares the filtered depth once,
/// so its edges stay hard (0 or 1). Softpipe vs llvmpipe: 1.9% of the
/// pixels over 2 levels, by up to 237; parvo vs llvmpipe: at most 1 level on
/// every pixel. The image is held against llvmpipe only, and parvo's PCF is
/// checked against the closed form (the bilinear weights of the passing
/// texels) in `crates/parvo/tests/shadow.rs`.
/// Points and lines (`points_lines.c`; Mesa 22.3.6). softpipe walks lines
/// with Bresenham from rounded endpoints and disagrees with llvmpipe on
/// 0.1-8% of the pixels of every image; llvmpipe follows the diamond-exit
/// rule, and parvo is held against it:
///
/// - [`DEFAULT_RULE`] for the wire shapes (image 0: 1 pixel differs from
///   llvmpipe), the aliased points (3: none), the textured and flat-shaded
///   lines and points (5: 12 pixels, 0.03%), the attenuated points (6: none)
///   and the polygon stipple with edge flags (7: 1 pixel).
/// - Llvmpipe with 0.15% for the polygon modes (image 1: 39 pixels,
///   0.11%): the poles of the tessellated sphere, whose quads collapse to
///   zero-length edges, and the front-fill/back-line cell, where back-face
///   lines and front-face fill tie in depth along the silhouette.
/// - Llvmpipe with 0.5% for the wide and stippled lines (image 2: 170
///   pixels, 0.46%): Mesa's draw module turns wide lines into quads (their
///   ends do not follow the diamond rule) and advances the stipple counter
///   by each segment's fractional major-axis length, where GL 1.5 §3.4.2
///   counts fragments; `crates/parvo/tests/lines.rs` checks both against
///   the spec's rules instead.
///
/// Not compared: the smooth points and lines (image 4), whose coverage
/// parvo computes exactly (the area of the disc or of the width-w
/// rectangle in each pixel, GL 1.5 §3.3, §3.4.4; checked against the
/// closed form in `crates/parvo/tests/lines.rs`) and Mesa approximates
/// (about 3% of the pixels differ by up to 128 from either driver).
/// Cube maps (`cube_map.c`, Mesa 22.3.6): GL_NEAREST and GL_LINEAR on the
/// reflective sphere and the normal-mapped torus (images 0-3), the 8x8
/// cube map magnified (7) and the same with GL_TEXTURE_CUBE_MAP_SEAMLESS
/// (8) are held to [`DEFAULT_RULE`]: parvo vs llvmpipe at most 2 levels
/// (image 8, seamless: 0 — llvmpipe averages the corner tap from the other
/// three as parvo does, softpipe clamps it and is 0.15% off). With mipmaps
/// the drivers part (softpipe vs llvmpipe 6.7% of pixels over 2 levels):
/// softpipe's cube λ is max(|∂r|) · size / 2 over the unprojected
/// direction (exact only for |ma| = 1), llvmpipe's comes from the face
/// coordinates as the spec's does, with its blend weight approximated.
///
/// - Llvmpipe with 12 levels for the sphere and the torus under
///   GL_LINEAR_MIPMAP_LINEAR (`cube_map` 4-5): parvo vs llvmpipe over 12
///   levels on 4 and 3 pixels (on the sphere's rim, where the footprints
///   are largest and a quad's pixels reflect onto different faces, whose
///   footprint parvo measures in each pixel's own face), over 2 levels on
///   1.9% and 1.1% (the blend weight, as above); vs
///   softpipe 7.3% and 7.0% over 2 levels. parvo's λ on a face is checked
///   against its closed form in `tests/cube_map.rs`
///   (`lambda_on_a_face_matches_its_closed_form`, |Δλ| ≤ 0.03).
/// - Llvmpipe for the explicit (s, t, r) quad under
///   GL_NEAREST_MIPMAP_NEAREST (`cube_map` 6): 4 pixels over 2 levels;
///   softpipe's λ moves the level boundaries over 36% of it.
///
/// Not compared (flagged IMAGE_NOT_COMPARED in `mipmap_filters.c`, which
/// gives the numbers): the checkerboard under anisotropy 4 and 16 and under
/// parvo's EWA, where Mesa's Gaussian differs from any box-like filter on
/// about a quarter of the pixels, magnified ones included.
///
/// Not compared either (`lighting.c` image 4): colour material tracking
/// the back faces alone (glColorMaterial(GL_BACK, GL_DIFFUSE)) with a
/// colour per vertex on a two-sided bowl, which Mesa 22.3.6 gets wrong:
/// softpipe and llvmpipe differ from each other on 8% of the pixels, by up
/// to 224 levels, and from the lighting equation (GL_FRONT_AND_BACK and
/// GL_FRONT tracking, and GL_BACK with one colour, agree within 1 level,
/// images 2 and 0-1). parvo's image of that case is held against the
/// equation instead, in `tests/lighting.rs`.
///
/// 3D textures (`texture_1d_3d.c`, Mesa 22.3.6): every image under
/// [`DEFAULT_RULE`] (parvo vs the nearer driver at most 1 level) except
/// the mipmapped 32³ volume on a receding plane under
/// GL_LINEAR_MIPMAP_LINEAR (image 6), where the drivers part as on the 2D
/// receding planes: softpipe's 3D ρ approximation moves the blend (softpipe
/// vs llvmpipe 7.6% of the pixels over 2 levels, up to 22), llvmpipe's
/// level choice follows the spec's ρ with the r terms and its blend weight
/// is approximated — Llvmpipe with [`LLVMPIPE_BLEND_WEIGHT`] (parvo vs
/// llvmpipe at most 5 levels, 0.7% over 2; vs softpipe 8.3% over 2).
/// parvo's 3D λ and level choice are checked against the closed form in
/// `tests/dims_textures.rs` (`three_d_levels_follow_lambda_with_r`).
const IMAGE_RULES: &[(&str, &[usize], ImageRule)] = &[
    (
        "texture_1d_3d",
        &[6],
        ImageRule {
            reference: Reference::Llvmpipe,
            tolerance: LLVMPIPE_BLEND_WEIGHT,
        },
    ),
    (
        "mipmap_levels",
        &[0, 1, 2],
        ImageRule {
            reference: Reference::Softpipe,
            tolerance: TOLERANCE,
        },
    ),
    (
        "mipmap_levels",
        &[3, 4],
        ImageRule {
            reference: Reference::Llvmpipe,
            tolerance: TOLERANCE,
        },
    ),
    (
        "mipmap_filters",
        &[0, 1],
        ImageRule {
            reference: Reference::Llvmpipe,
            tolerance: TOLERANCE,
        },
    ),
    (
        "mipmap_levels",
        &[5, 6],
        ImageRule {
            reference: Reference::Llvmpipe,
            tolerance: LLVMPIPE_BLEND_WEIGHT,
        },
    ),
    (
        "mipmap_filters",
        &[2, 3, 4],
        ImageRule {
            reference: Reference::Llvmpipe,
            tolerance: LLVMPIPE_BLEND_WEIGHT,
        },
    ),
    (
        "aniso_footprints",
        &[0, 1],
        ImageRule {
            reference: Reference::Softpipe,
            tolerance: TOLERANCE,
        },
    ),
    (
        "shadow_map",
        &[1],
        ImageRule {
            reference: Reference::Llvmpipe,
            tolerance: TOLERANCE,
        },
    ),
    (
        "aniso_footprints",
        &[2],
        ImageRule {
            reference: Reference::Llvmpipe,
            tolerance: TOLERANCE,
        },
    ),
    (
        "points_lines",
        &[1],
        ImageRule {
            reference: Reference::Llvmpipe,
            tolerance: Tolerance {
                level: TOLERANCE.level,
                max_percent: 0.15,
            },
        },
    ),
    (
        "points_lines",
        &[2],
        ImageRule {
            reference: Reference::Llvmpipe,
            tolerance: Tolerance {
                level: TOLERANCE.level,
                max_percent: 0.5,
            },
        },
    ),
    (
        "cube_map",
        &[4, 5],
        ImageRule {
            reference: Reference::Llvmpipe,
            tolerance: LLVMPIPE_BLEND_WEIGHT,
        },
    ),
    (
        "cube_map",
        &[6],
        ImageRule {
            reference: Reference::Llvmpipe,
            tolerance: TOLERANCE,
        },
    ),
];

/// The rule for image `k` of program `name`.
fn rule_for(name: &str, k: usize) -> ImageRule {
    IMAGE_RULES
        .iter()
        .find(|(program, images, _)| *program == name && images.contains(&k))
        .map_or(DEFAULT_RULE, |&(_, _, rule)| rule)
}

/// The `tests/c` program `name`.
fn program(name: &str) -> Program {
    Program {
        name: name.to_string(),
        source: toolchain::c_source_dir().join(format!("{name}.c")),
        args: Vec::new(),
        output: Output::Harness,
        group: "mesa_diff",
    }
}

/// Mesa-vs-Mesa first (for the log), then parvo-vs-Mesa, under [`rule_for`].
fn check_program(name: &str) {
    diff::check_program(&program(name), &|k| rule_for(name, k));
}

/// Declares the program list and one test per program.
macro_rules! mesa_diff_tests {
    ($($(#[doc = $doc:literal])* $name:ident,)*) => {
        /// Every program in `tests/c`, by file stem.
        const PROGRAMS: &[&str] = &[$(stringify!($name)),*];
        $(
            $(#[doc = $doc])*
            #[test]
            fn $name() {
                check_program(stringify!($name));
            }
        )*
    };
}

mesa_diff_tests! {
    /// Display lists (nesting, GL_COMPILE_AND_EXECUTE, glCallLists of every type with
    /// glListBase, glTexImage2D and vertex arrays read at compile time), glRect,
    /// glInterleavedArrays, glPushAttrib round trips, buffer-object arrays and indices,
    /// glDrawRangeElements and glMultiDraw* (GL 1.5 §5.4, §2.8-2.10, §6.1.14).
    display_lists,
    /// (a) The lecture's textured cube, GL_NEAREST and GL_LINEAR (GL 2.1 §2.11, §3.8.8-3.8.9, §4.1.5).
    textured_cube,
    /// (b) Receding plane, perspective-correct (NICEST; FASTEST not compared) and
    /// projective glTexCoord4f (GL 2.1 §3.5.1 eq. 3.9, §3.8, §5.6).
    perspective_plane,
    /// (c) GL_NEAREST vs GL_LINEAR magnification of a 4x4 texture (GL 2.1 §3.8.8-3.8.9).
    mag_filter,
    /// (d) REPEAT, CLAMP, CLAMP_TO_EDGE, CLAMP_TO_BORDER, MIRRORED_REPEAT, nearest and linear (GL 2.1 §3.8.7).
    wrap_modes,
    /// (e) REPLACE/MODULATE/DECAL/BLEND/ADD for the six base formats (GL 2.1 §3.8.13, tables 3.22-3.23).
    env_modes,
    /// (f) GL_FLOAT data and GL_UNPACK_ALIGNMENT/ROW_LENGTH/SKIP_ROWS/SKIP_PIXELS (GL 2.1 §3.6.1, §3.6.4, §3.8.1-3.8.2).
    unpack,
    /// (g) Near/far-plane clipping with vertices behind the eye (GL 2.1 §2.12).
    near_clip,
    /// (h) Depth functions, glDepthMask, glClearDepth (GL 2.1 §4.1.5, §4.2.2-4.2.3).
    depth_test,
    /// (h) Primitive types, flat/smooth shading, culling, front face (GL 2.1 §2.6.1, §2.14.7, §3.5.1).
    raster_state,
    /// (h) Alpha test functions and blend factors (GL 2.1 §4.1.4, §4.1.8).
    blend_alpha,
    /// Blend equations, glBlendColor factors, glBlendFuncSeparate (and the EXT names), the 16
    /// logical operations replacing blending (GL 1.5 §4.1.7 tables 4.1-4.2, §4.1.10, §4.2.2).
    blend_logic,
    /// Fog: GL_LINEAR, GL_EXP, GL_EXP2 over GL_FRAGMENT_DEPTH (|z_e|) and GL_FOG_COORDINATE
    /// (glFogCoordf), fog before blending (GL 1.5 §3.10, §2.7).
    fog,
    /// The colour sum without lighting (glSecondaryColor, GL_COLOR_SUM, flat shading) and the
    /// secondary colour and fog coordinate arrays (GL 1.5 §2.7, §2.8, §3.9, §3.10).
    color_sum,
    /// (h) Colour mask and scissor test (GL 2.1 §4.1.2, §4.2.2-4.2.3).
    mask_scissor,
    /// (i) glDrawArrays / glDrawElements with vertex, colour and texcoord arrays (GL 2.1 §2.8).
    vertex_arrays,
    /// (j) glReadPixels with GL_RGB/GL_RGBA and GL_PACK_ALIGNMENT 1, 2, 4, 8 (GL 2.1 §4.3.2).
    read_pixels,
    /// Matrix stacks, glLoadMatrix/glMultMatrix, GLU matrices, texture matrix, vertex call
    /// variants (GL 2.1 §2.11, §2.11.4, §2.7; GLU 1.3 §4.1).
    matrices,
    /// Mip level selection with flat-coloured levels uploaded one by one: each mipmap min
    /// filter at exact frontal LODs, LOD biases (object and unit), MIN/MAX_LOD, BASE/MAX_LEVEL,
    /// and a receding plane (GL 2.1 §3.8.8-3.8.10, §3.8.13).
    mipmap_levels,
    /// A receding checkerboard with gluBuild2DMipmaps under each mipmap min filter and with
    /// GL_TEXTURE_MAX_ANISOTROPY_EXT 1, 4, 16; frontal quads of known footprint
    /// (GL 2.1 §3.8.8-3.8.9, EXT_texture_filter_anisotropic, GLU 1.3 §3.2).
    mipmap_filters,
    /// Anisotropy 4 and 16 (and parvo's EWA) where the result is pinned down: the level
    /// λ' = log2(Pmax / N) on flat-coloured levels for 16 known footprints, and a texture
    /// constant along the footprints' major axis on a receding floor
    /// (GL 2.1 §3.8.8-3.8.9, EXT_texture_filter_anisotropic).
    aniso_footprints,
    /// Texture-coordinate generation: object and eye linear, projective q, sphere, reflection
    /// and normal maps (on unit 1), GL_NORMALIZE under a scaled modelview
    /// (GL 2.1 §2.11.2-2.11.4, §3.8.8; ARB_multitexture).
    texgen,
    /// The texgen modes on a tessellated, rotated sphere under GL_LINEAR: object linear, eye
    /// linear (planes under the identity and under another modelview), sphere, reflection and
    /// normal maps through a texture matrix (GL 1.5 §2.11.2-2.11.4).
    texgen_curved,
    /// Projective texturing as examples/projector.c does it: eye-linear planes under the
    /// camera, under the identity with V⁻¹ on the TEXTURE stack, object-linear with the model
    /// matrix; back-projection (q < 0) with CLAMP_TO_BORDER, the unit-1 cutoff, an off-axis
    /// glFrustum spotlight (GL 1.5 §2.11.2, §2.11.4, §3.8.7-3.8.8).
    texgen_projector,
    /// Multitexture: MODULATE/ADD/DECAL/BLEND on unit 1, unit 0 disabled, four units, client
    /// arrays per unit, per-unit texture matrices (GL 1.5 §2.7, §2.8, §2.11.2, §3.8.15, §3.13).
    multitexture,
    /// GL_COMBINE: every RGB and alpha function, operands, sources, scales, two units, the
    /// crossbar, LUMINANCE_ALPHA / ALPHA / INTENSITY textures (GL 1.5 §3.13.2, tables 3.24-3.26).
    combine_modes,
    /// The two-pass shadow map: depth from the light with glPolygonOffset, glCopyTexImage2D
    /// into a GL_DEPTH_COMPONENT texture, eye-linear texgen with T(1/2)S(1/2)P V of the light,
    /// GL_COMPARE_R_TO_TEXTURE with GL_NEAREST and GL_LINEAR (PCF), and the map itself through
    /// glCopyTexSubImage2D (GL 1.5 §3.8.14, §3.5.5, §3.8.2, §2.11.4; ARB_depth_texture,
    /// ARB_shadow).
    shadow_map,
    /// Points and lines: wire shapes, polygon modes with culling, wide and stippled lines,
    /// aliased and smooth points, textured and flat-shaded lines, point attenuation, polygon
    /// stipple and edge flags (GL 1.5 §2.6.2, §2.12, §3.3, §3.4, §3.5.4-3.5.5).
    points_lines,
    /// Lighting on hand-tessellated spheres: directional, positional (attenuated, local
    /// viewer) and spot lights, two-sided bowls, separate specular with a texture, colour
    /// material modes, eight lights, GL_RESCALE_NORMAL / GL_NORMALIZE, glMaterial inside
    /// glBegin/glEnd, flat shading (GL 2.1 §2.14.1-2.14.3, §2.14.6-2.14.7, §2.11.3, §3.9).
    lighting,
    /// Cube maps: a reflective sphere (GL_REFLECTION_MAP) and a normal-mapped torus
    /// (GL_NORMAL_MAP) under GL_NEAREST, GL_LINEAR and GL_LINEAR_MIPMAP_LINEAR, a quad of
    /// explicit (s, t, r), an 8x8 cube map magnified with and without GL_TEXTURE_CUBE_MAP_SEAMLESS
    /// (GL 2.1 §2.11.4, §3.8.6, §3.8.8-3.8.10, §3.8.15; ARB_seamless_cube_map).
    cube_map,
    /// Bitmapped text with an 8x8 font: glRasterPos/glWindowPos, glBitmap's bit order, moves,
    /// unpack modes (LSB_FIRST, skips, row length), invalid raster positions, the depth and
    /// alpha tests, blending and texturing of bitmap fragments (GL 1.5 §2.13, §3.6.1, §3.7).
    bitmap_text,
    /// Evaluators: a lit, textured bicubic patch with GL_AUTO_NORMAL, a rational patch with a
    /// colour map, meshes as lines and points, a coloured curve (GL 1.5 §5.1).
    evaluators,
    /// glDrawPixels in every colour format and component type, unpack skips, glPixelZoom
    /// (the zoomed rectangle rule), scale/bias and MAP_COLOR; glCopyPixels of colour and depth,
    /// GL_DEPTH_COMPONENT fragments, textured pixel rectangles (GL 1.5 §3.6.4-3.6.5, §4.3.1,
    /// §4.3.3). Mesa rounds the raster position of pixel rectangles to integers and does not
    /// keep the spec's edge rule, so the zooms put no pixel centre on a zoomed edge;
    /// llvmpipe's GL_MAP_COLOR lookup differs from softpipe's (0.5% of image 0), and parvo
    /// (the spec's round(c·(n − 1))) equals softpipe there. The bitmap program calls glFlush
    /// after state changes: Mesa's bitmap cache draws with the state of its flush.
    draw_pixels,
    /// glReadPixels in every colour format, GL_DEPTH_COMPONENT and every component type, the
    /// pack modes (GL_PACK_SWAP_BYTES too), the pixel transfer on reads, glGetTexImage and
    /// GL_PROXY_TEXTURE_2D (GL 1.5 §4.3.2, tables 4.5-4.7, §6.1.4, table 6.1, §3.8.1).
    read_formats,
    /// The stencil buffer: every function through the value mask, every operation as fail,
    /// zfail and zpass on 0 and 255 (INCR/DECR clamp, the _WRAP ones wrap), write masks, a
    /// scissored masked glClear, overdraw counting under the depth test, and the glGet state
    /// (GL 1.5 §4.1.4-4.1.5, §4.2.2-4.2.3, table 6.17; EXT_stencil_wrap).
    stencil,
    /// User clip planes: one, two and six oblique planes on a smooth triangle, a perspective
    /// sphere cut by a plane stored in eye space, lines, points and GL_LINE polygons clipped,
    /// the raster position invalidated by a plane, glGetClipPlane's p · M⁻¹ (GL 1.5 §2.11,
    /// §2.13). softpipe's line ends differ from llvmpipe's; parvo equals llvmpipe.
    clip_planes,
    /// The accumulation buffer: GL_LOAD, GL_ACCUM, GL_MULT, GL_ADD, GL_RETURN with clamped
    /// results, motion blur over eight frames, GL_RETURN through the colour mask and scissor,
    /// a scissored accumulation clear, GL_ACCUM_*_BITS and GL_ACCUM_CLEAR_VALUE (GL 1.5 §4.2.3,
    /// §4.2.4). Mesa's 16-bit values wrap past ±1 (GL leaves them undefined there; parvo
    /// clamps), so the program stays inside.
    accum,
    /// 1D and 3D textures: 1D GL_NEAREST / GL_LINEAR / mipmaps (t ignored), a volume sliced at
    /// several r (GL_LINEAR trilinear in the volume, GL_NEAREST), GL_TEXTURE_WRAP_R's modes, a
    /// mipmapped 32³ volume on a receding plane, the precedence cube > 3D > 2D > 1D, object-linear
    /// texgen on s, t, r (a solid texture), GL_UNPACK_SKIP_IMAGES / IMAGE_HEIGHT
    /// (GL 1.5 §3.8.1, §3.8.7-3.8.10, §3.8.15, §2.11.4).
    texture_1d_3d,
    /// The packed pixel types of GL 1.2 with the formats they take: textures uploaded and
    /// read back with glGetTexImage, glDrawPixels and glReadPixels, swap bytes on whole
    /// elements, signed texture uploads, and the mismatches' GL_INVALID_OPERATION (GL 1.5
    /// §3.6.4 tables 3.8-3.11, §3.8.1, §4.3.2, §6.1.4).
    packed_pixels,
}

/// The programs of `tests/c` whose output is text rather than images
/// (selection and feedback buffers, GL 1.5 §5.2–5.3: their contents are the
/// ground truth, and they are text), each compared line for line with the
/// text of both Mesa drivers.
const TEXT_PROGRAMS: &[&str] = &["select_feedback"];

/// Builds the text program `name` against Mesa and against parvo, runs it
/// (under softpipe and llvmpipe for Mesa) and requires parvo's text to be
/// each driver's.
fn check_text_program(name: &str) {
    let Some(setup) = diff::setup() else { return };
    let source = toolchain::c_source_dir().join(format!("{name}.c"));
    let dir = diff::work_dir("mesa_diff", name);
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

/// Feedback tokens and values (clipped lines, polygons, GL_4D_COLOR_TEXTURE,
/// pass-through and pixel tokens, overflow), hit records with their depths
/// and names (a triangle through the near plane, a culled one), evaluated
/// vertices in feedback, glGetMap, and the errors of §5.1–5.3.
#[test]
fn select_feedback() {
    check_text_program("select_feedback");
}

/// The lists above name every `tests/c/*.c` file, so no program goes untested.
#[test]
fn every_c_program_has_a_test() {
    let mut found: Vec<String> = std::fs::read_dir(toolchain::c_source_dir())
        .expect("tests/c exists")
        .filter_map(|entry| entry.ok()?.file_name().into_string().ok())
        .filter_map(|file| file.strip_suffix(".c").map(str::to_string))
        .collect();
    found.sort();
    let mut listed: Vec<String> = PROGRAMS
        .iter()
        .chain(TEXT_PROGRAMS)
        .map(|s| s.to_string())
        .collect();
    listed.sort();
    assert_eq!(found, listed);
}

/// Prints the softpipe-vs-llvmpipe agreement of every image of every program
/// as a Markdown table (run with `--ignored --nocapture`; the numbers behind
/// `TOLERANCE` and [`IMAGE_RULES`]).
#[test]
#[ignore = "measurement for the notes, not a check"]
fn measure_mesa_driver_agreement() {
    let Some(setup) = diff::setup() else { return };
    println!("| program | image | size | max diff | >1 level | >2 levels | >8 levels | padding |");
    println!("|---|---|---|---|---|---|---|---|");
    for name in PROGRAMS {
        let mesa = diff::render_with_mesa(setup, &program(name));
        for (k, a) in diff::mesa_agreement(name, &mesa, true) {
            let image = &mesa.images[0][k];
            let not_compared = if image.compared {
                ""
            } else {
                " (not compared)"
            };
            println!(
                "| {name} | {k}{not_compared} | {}x{}x{} | {} | {} ({:.3}%) | {} ({:.3}%) | {} ({:.3}%) | {} |",
                image.width,
                image.height,
                image.channels,
                a.max_difference(),
                a.pixels_over(1),
                a.percent_over(1),
                a.pixels_over(2),
                a.percent_over(2),
                a.pixels_over(8),
                a.percent_over(8),
                a.padding_mismatches
            );
        }
    }
}

/// Checks of the harness itself (no Mesa needed).
mod harness_self_tests {
    use super::common::compare::{measure, Tolerance};
    use super::common::image::{parse_images, Image};
    use super::common::toolchain::undefined_symbols;

    fn header(width: u32, height: u32, channels: u32, stride: u32, flags: u32) -> Vec<u8> {
        let mut bytes = b"PVIM".to_vec();
        for v in [width, height, channels, stride, flags] {
            bytes.extend_from_slice(&v.to_le_bytes());
        }
        bytes
    }

    fn rgb_image(data: Vec<u8>, width: usize, height: usize, stride: usize) -> Image {
        Image {
            width,
            height,
            channels: 3,
            stride,
            compared: true,
            data,
        }
    }

    #[test]
    fn parses_two_images_with_padding_and_flags() {
        let mut bytes = header(1, 2, 3, 4, 0);
        bytes.extend_from_slice(&[1, 2, 3, 0xCD, 4, 5, 6, 0xCD]);
        bytes.extend(header(1, 1, 4, 4, 1));
        bytes.extend_from_slice(&[9, 9, 9, 9]);
        let images = parse_images(&bytes).unwrap();
        assert_eq!(images.len(), 2);
        assert_eq!(images[0].pixel(0, 1), &[4, 5, 6]);
        assert_eq!(images[0].padding(1), &[0xCD]);
        assert!(images[0].compared);
        assert!(!images[1].compared);
    }

    #[test]
    fn rejects_truncated_and_empty_files() {
        let mut bytes = header(2, 2, 4, 8, 0);
        bytes.extend_from_slice(&[0; 15]);
        assert!(parse_images(&bytes).is_err());
        assert!(parse_images(&[]).is_err());
        assert!(parse_images(&header(4, 1, 4, 15, 0)).is_err());
    }

    #[test]
    fn measures_per_pixel_maximum_channel_difference() {
        let a = rgb_image(vec![10, 10, 10, 0, 200, 0, 0, 7], 2, 1, 8);
        let b = rgb_image(vec![12, 9, 10, 0, 100, 0, 0, 8], 2, 1, 8);
        let agreement = measure(&a, &b).unwrap();
        assert_eq!(agreement.max_difference(), 100);
        assert_eq!(agreement.pixels_over(1), 2);
        assert_eq!(agreement.pixels_over(2), 1);
        assert_eq!(agreement.padding_mismatches, 1);
        let c = rgb_image(vec![0; 6], 2, 1, 6);
        assert!(measure(&a, &c).is_err());
    }

    #[test]
    fn per_image_rules_override_the_default_only_where_listed() {
        use super::{rule_for, Reference, LLVMPIPE_BLEND_WEIGHT, TOLERANCE};
        let default = rule_for("textured_cube", 0);
        assert_eq!(default.reference, Reference::EitherDriver);
        assert_eq!(default.tolerance.level, TOLERANCE.level);
        assert_eq!(rule_for("mipmap_levels", 1).reference, Reference::Softpipe);
        let blend = rule_for("mipmap_filters", 3);
        assert_eq!(blend.reference, Reference::Llvmpipe);
        assert_eq!(blend.tolerance.level, LLVMPIPE_BLEND_WEIGHT.level);
        assert_eq!(
            rule_for("mipmap_filters", 7).reference,
            Reference::EitherDriver
        );
        assert_eq!(
            rule_for("aniso_footprints", 1).reference,
            Reference::Softpipe
        );
        assert_eq!(
            rule_for("aniso_footprints", 2).reference,
            Reference::Llvmpipe
        );
        assert_eq!(rule_for("cube_map", 5).reference, Reference::Llvmpipe);
        assert_eq!(
            rule_for("cube_map", 4).tolerance.level,
            LLVMPIPE_BLEND_WEIGHT.level
        );
        assert_eq!(rule_for("cube_map", 6).tolerance.level, TOLERANCE.level);
        assert_eq!(rule_for("cube_map", 8).reference, Reference::EitherDriver);
        let columns = rule_for("aniso_footprints", 3);
        assert_eq!(columns.reference, Reference::EitherDriver);
        assert_eq!(columns.tolerance.level, TOLERANCE.level);
        assert!(Reference::Softpipe.includes(0) && !Reference::Softpipe.includes(1));
        assert!(Reference::EitherDriver.includes(1));
    }

    #[test]
    fn tolerance_counts_whole_pixels_and_requires_equal_padding() {
        let rule = Tolerance {
            level: 2,
            max_percent: 0.25,
        };
        assert_eq!(rule.allowed_pixels(91), 1);
        assert_eq!(rule.allowed_pixels(10_000), 25);
        let a = rgb_image(vec![0, 0, 0, 0, 0, 0], 2, 1, 6);
        let one_off = rgb_image(vec![0, 0, 3, 0, 0, 0], 2, 1, 6);
        let two_off = rgb_image(vec![0, 0, 3, 9, 0, 0], 2, 1, 6);
        assert!(rule.accepts(&measure(&a, &one_off).unwrap()));
        assert!(!rule.accepts(&measure(&a, &two_off).unwrap()));
        let padded = rgb_image(vec![0, 0, 0, 1], 1, 1, 4);
        let other = rgb_image(vec![0, 0, 0, 2], 1, 1, 4);
        assert!(!rule.accepts(&measure(&padded, &other).unwrap()));
    }

    #[test]
    fn lists_undefined_symbols_from_linker_output() {
        let stderr = "/usr/bin/ld: a.o: in function `main':\n\
                      a.c:(.text+0x1): undefined reference to `glBegin'\n\
                      a.c:(.text+0x9): undefined reference to `OSMesaMakeCurrent'\n\
                      a.c:(.text+0xf): undefined reference to `glBegin'\n";
        assert_eq!(
            undefined_symbols(stderr),
            vec!["OSMesaMakeCurrent", "glBegin"]
        );
    }
}
