//! Scene keys reach GL's state: pictures whose pixels follow analytically
//! from the file (an orthographic camera looking down at a plane that
//! fills the view, lighting off).

use parvo_cli::scene::{Overrides, Renderer, Scene};
use std::path::{Path, PathBuf};

/// RGB8 rows, top first, of the scene `text` (written into a fresh folder).
fn render(name: &str, text: &str) -> (u32, Vec<[u8; 3]>) {
    let dir: PathBuf = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("scene_state")
        .join(name);
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("scene.toml");
    std::fs::write(&path, text).unwrap();
    let scene = Scene::load(&path).unwrap();
    let (w, h) = scene.size();
    let mut r = Renderer::new(&scene, w, h).unwrap();
    r.draw(&scene, &scene.at_frame(0), &Overrides::default())
        .unwrap();
    let px =
        r.gl.framebuffer()
            .to_rgba8_top_down()
            .chunks_exact(4)
            .map(|p| [p[0], p[1], p[2]])
            .collect();
    (w, px)
}

/// 16 x 16 pixels, black background, looking down -y at the plane
/// y = 0 (x to the right, -z up), |x|, |z| ≤ 1 filling the view.
const TOP_VIEW: &str = "[output]\nsize = [16, 16]\nbackground = [0, 0, 0]\n\
    [camera]\neye = [0, 5, 0]\nup = [0, 0, -1]\northo = [-1, 1, -1, 1]\nnear = 1\nfar = 10\n";

const PLANE: &str = "[[object]]\nshape = \"plane\"\nsize = 1\nsegments = [1, 1]\n";

/// GL 1.5 §3.8.13: GL_REPLACE of GL_CONSTANT with GL_SRC_COLOR and
/// GL_RGB_SCALE 2 gives 2 × the env colour; the next object's unit starts
/// from GL's initial combiner (Arg0 × Arg1 = texture × primary colour),
/// not from the first object's.
#[test]
fn the_combiner_takes_the_file_and_does_not_leak() {
    let left = "[[object]]\nshape = \"plane\"\nsize = 1\nsegments = [1, 1]\n\
        scale = [0.5, 1, 1]\ntranslate = [-0.5, 0.1, 0]\n\
        [[object.texture]]\nprocedural = \"checker\"\nprocedural_size = 8\nenv = \"combine\"\n\
        combine_rgb = \"replace\"\nsource_rgb = [\"constant\"]\nrgb_scale = 2\n\
        env_color = [0.1, 0.2, 0.3, 1]\n";
    let right = "[[object]]\nshape = \"plane\"\nsize = 1\nsegments = [1, 1]\n\
        scale = [0.5, 1, 1]\ntranslate = [0.5, 0, 0]\ncolor = [0.5, 0.5, 0.5, 1]\n\
        [[object.texture]]\nprocedural = \"checker\"\nprocedural_size = 8\nenv = \"combine\"\n\
        min_filter = \"nearest\"\nmag_filter = \"nearest\"\n";
    let (w, both) = render("combine", &format!("{TOP_VIEW}{left}{right}"));
    let (_, alone) = render("combine_alone", &format!("{TOP_VIEW}{right}"));
    let (_, modulated) = render(
        "combine_modulate",
        &format!(
            "{TOP_VIEW}{}",
            right.replace("env = \"combine\"", "env = \"modulate\"")
        ),
    );
    for y in 0..16 {
        for x in 0..16 {
            let i = (y * w + x) as usize;
            if x < 8 {
                // 2 × (0.1, 0.2, 0.3).
                let p = both[i];
                for (c, want) in p.iter().zip([51u8, 102, 153]) {
                    assert!(c.abs_diff(want) <= 1, "({x}, {y}): {p:?}");
                }
            } else {
                // The same as drawn alone, and as GL_MODULATE.
                assert_eq!(both[i], alone[i], "({x}, {y})");
                assert_eq!(both[i], modulated[i], "({x}, {y})");
            }
        }
    }
}

/// GL 1.5 §2.11: a scene plane x ≥ 0 in world coordinates removes the
/// plane's left half; an object's plane in its own coordinates moves
/// with the object (translated by +0.5 in x, its plane x ≤ 0 keeps world
/// x ≤ 0.5).
#[test]
fn clip_planes_cut_in_world_and_object_coordinates() {
    let text = format!("{TOP_VIEW}[[clip_plane]]\nplane = [1, 0, 0, 0]\n{PLANE}");
    let (w, px) = render("clip_world", &text);
    for y in 0..16 {
        for x in 0..16 {
            let lit = px[(y * w + x) as usize] != [0, 0, 0];
            assert_eq!(lit, x >= 8, "({x}, {y})");
        }
    }
    let text = format!(
        "{TOP_VIEW}[[object]]\nshape = \"plane\"\nsize = 2\nsegments = [1, 1]\n\
         translate = [0.5, 0, 0]\nclip_planes = [[-1, 0, 0, 0]]\n"
    );
    let (w, px) = render("clip_object", &text);
    for y in 0..16 {
        for x in 0..16 {
            let lit = px[(y * w + x) as usize] != [0, 0, 0];
            assert_eq!(lit, x < 12, "({x}, {y})");
        }
    }
}

/// The top view's plane with an 8³ `checker3d` (one texel a cell,
/// nearest) whose s, t follow x, z and whose r is the constant `r`.
fn volume_slice(name: &str, r: f64, wrap_r: &str) -> Vec<[u8; 3]> {
    let text = format!(
        "{TOP_VIEW}{PLANE}[[object.texture]]\nvolume = \"checker3d\"\nvolume_size = 8\n\
         min_filter = \"nearest\"\nmag_filter = \"nearest\"\nwrap_r = \"{wrap_r}\"\n\
         texgen = \"object_linear\"\n\
         texgen_planes = [[0.5, 0, 0, 0.5], [0, 0, 0.5, 0.5], [0, 0, 0, {r}], [0, 0, 0, 1]]\n"
    );
    render(name, &text).1
}

/// GL 1.5 §3.8.1 and §3.8.7: r selects the volume's slice (texgen on r),
/// and GL_TEXTURE_WRAP_R decides what r past 1 reads: the next slice of
/// the checker inverts every cell; r = 1 + 1/16 repeats to slice 0 or
/// clamps to slice 7 (odd, like slice 1).
#[test]
fn volumes_are_sliced_by_r_and_wrapped_by_wrap_r() {
    let slice0 = volume_slice("slice0", 0.0625, "repeat");
    let slice1 = volume_slice("slice1", 0.1875, "repeat");
    let repeated = volume_slice("repeated", 1.0625, "repeat");
    let clamped = volume_slice("clamped", 1.0625, "clamp_to_edge");
    let white = |p: [u8; 3]| p[1] > 200;
    for (i, (&a, &b)) in slice0.iter().zip(&slice1).enumerate() {
        assert_ne!(white(a), white(b), "pixel {i}: {a:?} {b:?}");
    }
    assert!(slice0.iter().any(|&p| white(p)) && slice0.iter().any(|&p| !white(p)));
    assert_eq!(repeated, slice0);
    assert_eq!(clamped, slice1);
}

/// GL 1.5 §4.1.5: the reflection is drawn only where the stencil holds
/// the mirror's pixels. With a fully transparent mirror the picture
/// differs from the same scene without `mirror` only inside the mirror's
/// footprint (taken from the mirror drawn alone, opaque white), and does
/// differ there (the sphere's reflection).
#[test]
fn the_reflection_stays_inside_the_mirror() {
    let camera = "[output]\nsize = [40, 30]\nbackground = [0, 0, 0]\n\
        [camera]\neye = [0, 1.5, 3]\ntarget = [0, 0, 0]\n[lighting]\nambient = [1, 1, 1]\n";
    let floor = |mirror: bool, alpha: f32| {
        format!(
            "[[object]]\nshape = \"plane\"\nsize = 1\nsegments = [1, 1]\nmirror = {mirror}\n\
             blend = \"alpha\"\ncolor = [1, 1, 1, {alpha}]\n"
        )
    };
    let ball = "[[object]]\nshape = \"sphere\"\nsize = 0.4\ntranslate = [0.3, 0.5, -0.6]\n\
        color = [1, 0.5, 0.2, 1]\n";
    let (_, with) = render("mirror_on", &format!("{camera}{}{ball}", floor(true, 0.0)));
    let (_, without) = render(
        "mirror_off",
        &format!("{camera}{}{ball}", floor(false, 0.0)),
    );
    let (_, footprint) = render("mirror_alone", &format!("{camera}{}", floor(false, 1.0)));
    let mut inside = 0;
    for i in 0..with.len() {
        if with[i] != without[i] {
            assert_eq!(
                footprint[i],
                [255, 255, 255],
                "pixel {i} outside the mirror"
            );
            inside += 1;
        }
    }
    assert!(inside > 10, "only {inside} reflected pixels");
}
