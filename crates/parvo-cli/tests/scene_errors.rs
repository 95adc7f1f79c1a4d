//! Scene-file mistakes: each kind gives its message at the right file,
//! line and column (the place of the offending key or value), and bad
//! files named by a scene (corrupt or truncated PNG, JPEG, OBJ, MTL,
//! oversized textures, missing paths) are refused with a clear message.

use parvo_cli::scene::{Scene, SceneError};
use std::path::{Path, PathBuf};

/// A fresh folder under the target directory for one test.
fn folder(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("scene_errors")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

const CAMERA: &str = "[camera]\neye = [0, 1, 4]\n";

/// Loads `text` written as `scene.toml` in `dir`, expecting an error.
fn error_in(dir: &Path, text: &str) -> SceneError {
    let path = dir.join("scene.toml");
    std::fs::write(&path, text).unwrap();
    match Scene::load(&path) {
        Ok(_) => panic!("the scene loaded:\n{text}"),
        Err(e) => e,
    }
}

/// Checks the error's place and that its message contains each of `words`.
fn expect(e: &SceneError, line: usize, column: usize, words: &[&str]) {
    let shown = e.to_string();
    assert_eq!((e.line, e.column), (line, column), "{shown}");
    assert!(shown.contains("scene.toml:"), "{shown}");
    assert!(
        shown.starts_with(&format!("{}:{line}:{column}: ", e.file.display())),
        "{shown}"
    );
    for w in words {
        assert!(shown.contains(w), "`{w}` not in: {shown}");
    }
}

#[test]
fn unknown_key_names_the_key_and_the_expected_ones() {
    let dir = folder("unknown_key");
    let e = error_in(&dir, &format!("{CAMERA}fov = 45\nzoom = 2\n"));
    expect(
        &e,
        4,
        1,
        &["unknown field `zoom`", "expected one of", "`eye`"],
    );
}

#[test]
fn unknown_table_is_refused() {
    let dir = folder("unknown_table");
    let e = error_in(&dir, &format!("{CAMERA}[lights]\nx = 1\n"));
    expect(&e, 3, 2, &["unknown field `lights`"]);
}

#[test]
fn bad_enum_value_lists_the_accepted_ones() {
    let dir = folder("bad_enum");
    let text = format!(
        "{CAMERA}[[object]]\nshape = \"cube\"\n[[object.texture]]\nprocedural = \"checker\"\nmin_filter = \"trilinear\"\n"
    );
    let e = error_in(&dir, &text);
    expect(
        &e,
        7,
        14,
        &[
            "unknown variant `trilinear`",
            "linear_mipmap_linear",
            "nearest",
        ],
    );
}

#[test]
fn wrong_type_says_what_was_expected() {
    let dir = folder("wrong_type");
    let e = error_in(&dir, "[camera]\neye = \"far away\"\n");
    expect(&e, 2, 7, &["invalid type", "expected an array"]);
}

#[test]
fn missing_camera_is_reported() {
    let dir = folder("missing_camera");
    let e = error_in(&dir, "[[object]]\nshape = \"cube\"\n");
    assert!(e.to_string().contains("missing field `camera`"), "{e}");
}

#[test]
fn out_of_range_values_are_placed_at_the_value() {
    let dir = folder("bad_values");
    let e = error_in(
        &dir,
        &format!("{CAMERA}[[object]]\nshape = \"sphere\"\nsize = -1\n"),
    );
    expect(&e, 5, 8, &["expected a positive number, found -1"]);
    let e = error_in(&dir, &format!("[output]\nsize = [0, 10]\n{CAMERA}"));
    expect(&e, 2, 8, &["expected a size from 1 to 16384, found 0"]);
    let e = error_in(&dir, &format!("[output]\nbackground = [0, 2, 0]\n{CAMERA}"));
    expect(&e, 2, 14, &["expected a number from 0 to 1, found 2"]);
    let e = error_in(&dir, &format!("{CAMERA}near = 5\nfar = 1\n"));
    expect(
        &e,
        4,
        7,
        &["expected `far` greater than `near` (5), found 1"],
    );
    let e = error_in(&dir, &format!("{CAMERA}fov = 190\n"));
    expect(&e, 3, 7, &["field of view between 0 and 180"]);
    let e = error_in(
        &dir,
        &format!("{CAMERA}[[object]]\nshape = \"cube\"\n[[object.texture]]\nprocedural = \"checker\"\nanisotropy = 0.5\n"),
    );
    expect(&e, 5, 1, &["expected `anisotropy` of 1 or more, found 0.5"]);
}

#[test]
fn toml_syntax_error_is_placed() {
    let dir = folder("syntax");
    let e = error_in(&dir, &format!("{CAMERA}target = [0, 0\n"));
    assert_eq!(e.line, 3, "{e}");
    assert!(e.to_string().contains("scene.toml:3:"), "{e}");
}

#[test]
fn an_object_needs_one_shape_or_mesh() {
    let dir = folder("shape_or_mesh");
    let e = error_in(
        &dir,
        &format!("{CAMERA}[[object]]\ntranslate = [1, 0, 0]\n"),
    );
    expect(&e, 3, 1, &["exactly one of `shape` or `mesh`"]);
    let e = error_in(
        &dir,
        &format!("{CAMERA}[[object]]\nshape = \"cube\"\n[[object.texture]]\nwrap = \"clamp\"\n"),
    );
    expect(
        &e,
        5,
        1,
        &["exactly one of `image`, `procedural`, `cube_faces`, `cube_map`, `volume`, `row` or `environment`"],
    );
}

#[test]
fn missing_files_are_placed_at_the_key_naming_them() {
    let dir = folder("missing_files");
    let text = format!(
        "{CAMERA}[[object]]\nshape = \"cube\"\n[[object.texture]]\nimage = \"no/such.png\"\n"
    );
    let e = error_in(&dir, &text);
    expect(&e, 6, 9, &["cannot open", "no/such.png"]);
    let e = error_in(&dir, &format!("{CAMERA}[[object]]\nmesh = \"gone.obj\"\n"));
    expect(&e, 4, 8, &["cannot open", "gone.obj"]);
    let missing = dir.join("nothing_here.toml");
    let e = Scene::load(&missing).unwrap_err();
    assert!(e.to_string().contains("cannot read the scene file"), "{e}");
}

#[test]
fn animation_tracks_are_checked() {
    let dir = folder("tracks");
    let head =
        format!("{CAMERA}[[object]]\nname = \"a\"\nshape = \"cube\"\n[animation]\nframes = 4\n");
    let e = error_in(
        &dir,
        &format!("{head}[[animation.track]]\nproperty = \"object.b.translate\"\ntimes = [0]\nvalues = [[0, 0, 0]]\n"),
    );
    expect(&e, 8, 1, &["no object is named `b`"]);
    let e = error_in(
        &dir,
        &format!(
            "{head}[[animation.track]]\nproperty = \"camera.zoom\"\ntimes = [0]\nvalues = [[0]]\n"
        ),
    );
    expect(&e, 8, 1, &["unknown property `camera.zoom`", "camera.eye"]);
    let e = error_in(
        &dir,
        &format!("{head}[[animation.track]]\nproperty = \"camera.eye\"\ntimes = [0, 1]\nvalues = [[0, 0]]\n"),
    );
    expect(&e, 8, 1, &["as many values as times"]);
    let e = error_in(
        &dir,
        &format!("{head}[[animation.track]]\nproperty = \"camera.eye\"\ntimes = [1, 0]\nvalues = [[0, 0, 0], [1, 1, 1]]\n"),
    );
    expect(&e, 8, 1, &["strictly increasing"]);
}

/// A scene with one cube wearing `image`.
fn textured(image: &str) -> String {
    format!("{CAMERA}[[object]]\nshape = \"cube\"\n[[object.texture]]\nimage = \"{image}\"\n")
}

fn png_bytes(w: u32, h: u32) -> Vec<u8> {
    let img = image::RgbImage::from_pixel(w, h, image::Rgb([200, 100, 50]));
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Png).unwrap();
    out.into_inner()
}

fn jpeg_bytes(w: u32, h: u32) -> Vec<u8> {
    let img = image::RgbImage::from_fn(w, h, |x, y| image::Rgb([(x * 7) as u8, (y * 5) as u8, 90]));
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Jpeg).unwrap();
    out.into_inner()
}

#[test]
fn corrupt_and_truncated_images_are_refused() {
    let dir = folder("images");
    let png = png_bytes(16, 16);
    let jpeg = jpeg_bytes(32, 32);
    // The good ones load.
    std::fs::write(dir.join("good.png"), &png).unwrap();
    std::fs::write(dir.join("good.jpg"), &jpeg).unwrap();
    for good in ["good.png", "good.jpg"] {
        let path = dir.join("scene.toml");
        std::fs::write(&path, textured(good)).unwrap();
        Scene::load(&path).unwrap_or_else(|e| panic!("{good}: {e}"));
    }
    let mut corrupt_png = png.clone();
    for b in &mut corrupt_png[40..] {
        *b ^= 0x5a;
    }
    let mut corrupt_jpeg = jpeg.clone();
    for b in &mut corrupt_jpeg[2..40] {
        *b = 0xff;
    }
    let cases: [(&str, Vec<u8>, &str); 5] = [
        (
            "truncated.png",
            png[..png.len() / 2].to_vec(),
            "not a valid image",
        ),
        ("corrupt.png", corrupt_png, "not a valid image"),
        (
            "truncated.jpg",
            jpeg[..jpeg.len() / 2].to_vec(),
            "is a truncated JPEG",
        ),
        ("corrupt.jpg", corrupt_jpeg, "not a valid image"),
        (
            "text.png",
            b"hello, not an image".to_vec(),
            "not a PNG or JPEG",
        ),
    ];
    for (name, bytes, words) in cases {
        std::fs::write(dir.join(name), bytes).unwrap();
        let e = error_in(&dir, &textured(name));
        expect(&e, 6, 9, &[name, words]);
    }
}

#[test]
fn textures_larger_than_the_limit_are_refused() {
    let dir = folder("too_large");
    let side = parvo::MAX_TEXTURE_SIZE + 1;
    std::fs::write(dir.join("wide.png"), png_bytes(side, 1)).unwrap();
    let e = error_in(&dir, &textured("wide.png"));
    expect(
        &e,
        6,
        9,
        &["wide.png", "larger than the texture limit of 16384x16384"],
    );
}

#[test]
fn corrupt_and_truncated_meshes_are_refused() {
    let dir = folder("meshes");
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    let cases = [
        (
            "bad_number.obj",
            "v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n",
            "not a valid OBJ",
        ),
        (
            "out_of_range.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n",
            "not a valid OBJ",
        ),
        (
            "truncated.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1",
            "not a valid OBJ",
        ),
        ("no_faces.obj", "v 0 0 0\nv 1 0 0\n", "has no faces"),
        (
            "missing_mtl.obj",
            "mtllib nowhere.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
            "MTL",
        ),
        (
            "bad_mtl.obj",
            "mtllib bad.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m\nf 1 2 3\n",
            "MTL",
        ),
    ];
    std::fs::write(dir.join("bad.mtl"), "newmtl m\nKd 1 one 1\n").unwrap();
    std::fs::write(dir.join("good.obj"), obj).unwrap();
    let path = dir.join("scene.toml");
    std::fs::write(&path, format!("{CAMERA}[[object]]\nmesh = \"good.obj\"\n")).unwrap();
    let scene = Scene::load(&path).unwrap();
    // Normals computed and texture coordinates projected, and said so.
    assert_eq!(scene.notes.len(), 2, "{:?}", scene.notes);
    assert!(scene.notes[0].contains("computed smooth normals"));
    assert!(scene.notes[1].contains("no texture coordinates"));
    let mesh = scene.meshes[0].as_ref().unwrap();
    assert_eq!(mesh.normals, vec![[0.0, 0.0, 1.0]; 3]);
    assert_eq!(mesh.uvs, vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]);
    for (name, text, words) in cases {
        std::fs::write(dir.join(name), text).unwrap();
        let e = error_in(&dir, &format!("{CAMERA}[[object]]\nmesh = \"{name}\"\n"));
        expect(&e, 4, 8, &[name, words]);
    }
}

#[test]
fn cube_maps_need_six_square_faces_of_one_size() {
    let dir = folder("cube_faces");
    std::fs::write(dir.join("a.png"), png_bytes(8, 8)).unwrap();
    std::fs::write(dir.join("b.png"), png_bytes(8, 4)).unwrap();
    let scene = |faces: &str| {
        format!(
            "{CAMERA}[[object]]\nshape = \"sphere\"\n[[object.texture]]\ncube_faces = [{faces}]\n"
        )
    };
    let e = error_in(&dir, &scene("\"a.png\", \"a.png\""));
    expect(&e, 6, 14, &["expected 6 cube faces", "found 2"]);
    let e = error_in(
        &dir,
        &scene("\"a.png\", \"a.png\", \"a.png\", \"a.png\", \"b.png\", \"a.png\""),
    );
    expect(
        &e,
        6,
        14,
        &["cube face 5", "b.png", "is 8x4", "square faces all 8x8"],
    );
    let e = error_in(
        &dir,
        &scene("\"a.png\", \"a.png\", \"a.png\", \"a.png\", \"a.png\", \"gone.png\""),
    );
    expect(&e, 6, 14, &["cannot open", "gone.png"]);
    let path = dir.join("scene.toml");
    std::fs::write(
        &path,
        scene("\"a.png\", \"a.png\", \"a.png\", \"a.png\", \"a.png\", \"a.png\""),
    )
    .unwrap();
    Scene::load(&path).unwrap();
}

#[test]
fn shadow_lights_are_checked() {
    let dir = folder("shadows");
    let light =
        |pos: &str, shadow: &str| format!("[[light]]\nposition = {pos}\nshadow = {shadow}\n");
    let head = format!("{CAMERA}[lighting]\n");
    let e = error_in(
        &dir,
        &format!("{head}{}", light("[0, 5, 0, 0]", "{ size = 64 }")),
    );
    expect(&e, 6, 10, &["a shadow needs a positional light"]);
    let e = error_in(
        &dir,
        &format!("{head}{}", light("[0, 5, 0, 1]", "{ range = [2, 1] }")),
    );
    expect(&e, 6, 10, &["0 < near < far", "[2, 1]"]);
    let two = format!(
        "{head}{}{}",
        light("[0, 5, 0, 1]", "{}"),
        light("[1, 5, 0, 1]", "{}")
    );
    let e = error_in(&dir, &two);
    expect(&e, 9, 10, &["only one light can cast shadows"]);
    let e = error_in(
        &dir,
        &format!("{head}{}", light("[0, 5, 0, 1]", "{ blur = 2 }")),
    );
    expect(&e, 6, 12, &["unknown field `blur`"]);
}

#[test]
fn projectors_are_checked() {
    let dir = folder("projector");
    let unit = |p: &str| {
        format!("{CAMERA}[[object]]\nshape = \"plane\"\n[[object.texture]]\nprocedural = \"slide\"\nprojector = {p}\n")
    };
    let e = error_in(&dir, &unit("{ position = [1, 2, 3], fov = 0 }"));
    expect(
        &e,
        5,
        1,
        &["projector `fov` between 0 and 180", "found 0 and 1"],
    );
    let e = error_in(&dir, &unit("{ position = [0, 0, 0] }"));
    expect(&e, 5, 1, &["`position` and `target` must differ"]);
    let e = error_in(&dir, &unit("{ target = [0, 0, 0] }"));
    expect(&e, 7, 13, &["missing field `position`"]);
}

/// GL 1.5 §3.8.13 (tables 3.24–3.26): the combiner's keys take only GL's
/// functions, sources, operands and scales, and only under GL_COMBINE.
#[test]
fn combiner_keys_are_checked() {
    let dir = folder("combine");
    let unit = |keys: &str| {
        format!("{CAMERA}[[object]]\nshape = \"cube\"\n[[object.texture]]\nprocedural = \"checker\"\n{keys}\n")
    };
    let e = error_in(&dir, &unit("rgb_scale = 2"));
    expect(
        &e,
        5,
        1,
        &["`rgb_scale` is used only with `env = \"combine\"`"],
    );
    let e = error_in(&dir, &unit("env = \"combine\"\nrgb_scale = 3"));
    expect(&e, 8, 13, &["a scale of 1, 2 or 4, found 3"]);
    let e = error_in(
        &dir,
        &unit("env = \"combine\"\nsource_rgb = [\"texture8\"]"),
    );
    expect(&e, 8, 14, &["unknown source `texture8`", "`texture7`"]);
    let e = error_in(
        &dir,
        &unit("env = \"combine\"\nsource_alpha = [\"texture\", \"previous\", \"constant\", \"texture\"]"),
    );
    expect(&e, 8, 16, &["1 to 3 arguments", "found 4"]);
    let e = error_in(
        &dir,
        &unit("env = \"combine\"\noperand_alpha = [\"src_color\"]"),
    );
    expect(
        &e,
        8,
        18,
        &["unknown variant `src_color`", "`one_minus_src_alpha`"],
    );
    let e = error_in(
        &dir,
        &unit("env = \"combine\"\ncombine_alpha = \"dot3_rgb\""),
    );
    expect(&e, 8, 17, &["unknown variant `dot3_rgb`"]);
}

/// GL 1.5 §3.8.1: a volume's side is at most GL_MAX_3D_TEXTURE_SIZE, the
/// volume and row sources name known kinds and exclude the other sources,
/// and GL_TEXTURE_WRAP_R belongs to a volume.
#[test]
fn volumes_and_rows_are_checked() {
    let dir = folder("volume");
    let unit =
        |keys: &str| format!("{CAMERA}[[object]]\nshape = \"cube\"\n[[object.texture]]\n{keys}\n");
    let e = error_in(&dir, &unit("volume = \"wood\"\nvolume_size = 257"));
    expect(&e, 7, 15, &["volume side from 1 to 256, found 257"]);
    let e = error_in(&dir, &unit("volume = \"wood\"\nvolume_size = 0"));
    expect(&e, 7, 15, &["size from 1"]);
    let e = error_in(&dir, &unit("volume = \"oak\""));
    expect(
        &e,
        6,
        10,
        &["unknown variant `oak`", "`wood`", "`marble`", "`checker3d`"],
    );
    let e = error_in(&dir, &unit("row = \"plaid\""));
    expect(
        &e,
        6,
        7,
        &["unknown variant `plaid`", "`rainbow`", "`contours`"],
    );
    let e = error_in(&dir, &unit("volume = \"wood\"\nrow = \"rainbow\""));
    expect(&e, 5, 1, &["exactly one of", "`row` or `environment`"]);
    let e = error_in(&dir, &unit("procedural = \"checker\"\nwrap_r = \"clamp\""));
    expect(
        &e,
        5,
        1,
        &["`wrap_r` and `volume_size` are used only with `volume`"],
    );
    let e = error_in(&dir, &unit("row = \"rainbow\"\nvolume_size = 8"));
    expect(&e, 5, 1, &["used only with `volume`"]);
}

/// GL 1.5 §2.11: at most GL_MAX_CLIP_PLANES (6) user planes reach an
/// object, the scene's and its own together, and each needs a normal.
#[test]
fn clip_planes_are_checked() {
    let dir = folder("clip_planes");
    let plane = "[[clip_plane]]\nplane = [0, 1, 0, 0]\n";
    let e = error_in(&dir, &format!("{CAMERA}{}", plane.repeat(7)));
    expect(&e, 15, 1, &["too many clip planes", "at most 6"]);
    let e = error_in(
        &dir,
        &format!("{CAMERA}[[clip_plane]]\nplane = [0, 0, 0, 1]\n"),
    );
    expect(
        &e,
        3,
        1,
        &["(a, b, c) not zero", "found [0.0, 0.0, 0.0, 1.0]"],
    );
    let e = error_in(
        &dir,
        &format!("{CAMERA}[[clip_plane]]\nplane = [0, 1, 0]\n"),
    );
    expect(
        &e,
        4,
        9,
        &["invalid length 3", "expected an array of length 4"],
    );
    let own = |planes: &str| {
        format!(
            "{CAMERA}{}[[object]]\nshape = \"cube\"\nclip_planes = {planes}\n",
            plane.repeat(4)
        )
    };
    let e = error_in(&dir, &own("[[1, 0, 0, 0], [0, 0, 1, 0], [0, 1, 1, 0]]"));
    expect(
        &e,
        13,
        15,
        &[
            "too many clip planes",
            "the scene's 4 and the object's 3",
            "than 6",
        ],
    );
    let e = error_in(&dir, &own("[[0, 0, 0, 0]]"));
    expect(&e, 13, 15, &["(a, b, c) not zero"]);
}

/// GL 1.5 §3.8.6: a captured environment is a cube map made by the
/// scene itself; its keys are checked like any other unit's.
#[test]
fn captured_environments_are_checked() {
    let dir = folder("environment");
    let unit = |keys: &str| {
        format!("{CAMERA}[[object]]\nshape = \"sphere\"\n[[object.texture]]\n{keys}\n")
    };
    let e = error_in(&dir, &unit("environment = { capture = false }"));
    expect(&e, 6, 15, &["expected `capture = true`", "`cube_faces`"]);
    let e = error_in(&dir, &unit("environment = { capture = true, size = 0 }"));
    expect(&e, 6, 40, &["size from 1"]);
    let e = error_in(&dir, &unit("environment = { capture = true, faces = 6 }"));
    expect(&e, 6, 33, &["unknown field `faces`", "`center`"]);
    let e = error_in(&dir, &unit("environment = { size = 32 }"));
    expect(&e, 6, 15, &["missing field `capture`"]);
    let e = error_in(
        &dir,
        &unit("cube_map = \"sky\"\nenvironment = { capture = true }"),
    );
    expect(&e, 5, 1, &["exactly one of", "`row` or `environment`"]);
}

/// A stencil mirror (GL 1.5 §4.1.5) is one plane, without shadow maps,
/// with the last user clip plane (§2.11) left for its reflection.
#[test]
fn mirrors_are_checked() {
    let dir = folder("mirror");
    let plane = "[[object]]\nshape = \"plane\"\nmirror = true\n";
    let e = error_in(&dir, &format!("{CAMERA}{plane}{plane}"));
    expect(&e, 6, 1, &["only one object can be a mirror"]);
    let e = error_in(
        &dir,
        &format!("{CAMERA}[[object]]\nshape = \"cube\"\nmirror = true\n"),
    );
    expect(&e, 3, 1, &["a mirror must be a `plane`"]);
    let e = error_in(
        &dir,
        &format!("{CAMERA}[lighting]\n[[light]]\nposition = [0, 4, 0, 1]\nshadow = {{}}\n{plane}"),
    );
    expect(
        &e,
        7,
        1,
        &["cannot be combined with a shadow-casting light"],
    );
    let e = error_in(
        &dir,
        &format!(
            "{CAMERA}{}{plane}",
            "[[clip_plane]]\nplane = [0, 1, 0, 1]\n".repeat(6)
        ),
    );
    expect(&e, 15, 1, &["at most 5 clip planes", "the mirror's"]);
    let e = error_in(
        &dir,
        &format!("{CAMERA}[[object]]\nshape = \"plane\"\nmirror = 1\n"),
    );
    expect(&e, 5, 10, &["invalid type", "expected a boolean"]);
}
