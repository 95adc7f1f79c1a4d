//! The gallery's `index.html`: every picture written, with its caption —
//! what the technique is, the lecture topic (slide) it illustrates, and
//! the GL or parvo calls that drew it.

use super::Picture;

/// The lecture topic and the calls of a picture, by name prefix; a
/// picture without an entry shows its caption alone.
const NOTES: &[(&str, &str, &str)] = &[
    ("lecture_cube", "Texture mapping: the textured cube (Draw())", "glBegin(GL_QUADS), glColor3d, glTexCoord2d, glVertex3d, GL_MODULATE"),
    ("perspective_affine_vs_correct", "Perspective-correct interpolation", "glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FASTEST / GL_NICEST)"),
    ("magnification_", "Magnification: nearest and linear", "glTexParameteri(GL_TEXTURE_MAG_FILTER, GL_NEAREST / GL_LINEAR)"),
    ("minification_", "Minification, mipmaps, anisotropy", "gluBuild2DMipmaps, GL_TEXTURE_MIN_FILTER (all six), GL_TEXTURE_MAX_ANISOTROPY_EXT, GL_TEXTURE_AREA_FILTER_PARVO = GL_EWA_PARVO"),
    ("mip_", "Mipmaps: the pyramid", "gluBuild2DMipmaps, glTexImage2D per level, GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL"),
    ("lecture_mipmap", "Mipmaps: the lecture's snippet", "gluBuild2DMipmaps, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT, GL_DECAL"),
    ("wrap_", "Wrap modes", "glTexParameteri(GL_TEXTURE_WRAP_S/T, GL_REPEAT / GL_CLAMP / GL_CLAMP_TO_EDGE / GL_CLAMP_TO_BORDER / GL_MIRRORED_REPEAT), GL_TEXTURE_BORDER_COLOR"),
    ("env_map", "Environment maps", "glCopyTexImage2D into cube faces, GL_REFLECTION_MAP, GL_SPHERE_MAP, GL_GENERATE_MIPMAP"),
    ("env_", "The texture environment", "glTexEnvi(GL_TEXTURE_ENV_MODE, GL_REPLACE / GL_MODULATE / GL_DECAL / GL_BLEND / GL_ADD), GL_TEXTURE_ENV_COLOR"),
    ("projector_", "Projective texturing: the slide projector", "glTexGen(GL_EYE_LINEAR) on s, t, r, q; glTranslated, glScaled, gluPerspective, gluLookAt on GL_TEXTURE; glBlendFunc(GL_ONE, GL_ONE)"),
    ("texgen_", "Texture-coordinate generation", "glTexGen(GL_OBJECT_LINEAR / GL_EYE_LINEAR / GL_SPHERE_MAP)"),
    ("multitexture_", "Multitexture: light maps", "glActiveTexture, glMultiTexCoord2f, GL_MODULATE on two units"),
    ("combine_", "Bump mapping with DOT3", "glTexEnvi(GL_COMBINE), GL_DOT3_RGB, GL_INTERPOLATE, GL_MODULATE"),
    ("lecture_orange", "Bump mapping: the orange", "glLight, glMaterial, GL_SEPARATE_SPECULAR_COLOR, GL_PER_PIXEL_LIGHTING_PARVO, GL_BUMP_PARVO (height map)"),
    ("bump_", "Bump mapping: height maps and DOT3", "GL_BUMP_PARVO, GL_BUMP_SCALE_PARVO, glTangent3fPARVO, GL_COMBINE with GL_DOT3_RGB"),
    ("lighting_", "Lighting per vertex and per pixel", "glLight, glMaterial, GL_PER_PIXEL_LIGHTING_PARVO"),
    ("shadow_", "Shadow maps", "glPolygonOffset, glCopyTexImage2D(GL_DEPTH_COMPONENT), GL_TEXTURE_COMPARE_MODE = GL_COMPARE_R_TO_TEXTURE, glTexGen(GL_EYE_LINEAR)"),
    ("points_lines", "Points, lines and polygon modes", "glPolygonMode, glLineWidth, glLineStipple, glPointSize, GL_LINE_SMOOTH, GL_POINT_SMOOTH"),
    ("cube_map", "Cube maps", "glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X ...), glTexGen(GL_REFLECTION_MAP), GL_TEXTURE_CUBE_MAP_SEAMLESS"),
    ("solid_texture", "3D textures: solid wood and marble", "glTexImage3D, GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, glTexGen(GL_OBJECT_LINEAR) on s, t, r"),
];

/// The lecture topic and the calls of picture `name` (empty when unknown).
pub fn notes(name: &str) -> (&'static str, &'static str) {
    NOTES
        .iter()
        .find(|(prefix, _, _)| name.starts_with(prefix))
        .map_or(("", ""), |&(_, slide, calls)| (slide, calls))
}

/// Escapes text for HTML.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The page for `pictures`, each shown from `NAME.png` beside it.
pub fn html(pictures: &[&Picture]) -> String {
    let mut out = String::from(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>parvo gallery</title>\n<style>\n\
         body { font-family: sans-serif; max-width: 70em; margin: auto; background: #fafafa; }\n\
         figure { margin: 2em 0; } img { max-width: 100%; border: 1px solid #ccc; }\n\
         .slide { color: #555; } code { font-size: 0.9em; }\n</style>\n</head>\n<body>\n\
         <h1>parvo gallery</h1>\n<p>Each picture drawn through parvo's GL-shaped Rust API, \
         as a GL 1.x program would draw it.</p>\n",
    );
    for p in pictures {
        let (slide, calls) = notes(p.name);
        out.push_str(&format!(
            "<figure id=\"{name}\">\n<img src=\"{name}.png\" width=\"{w}\" height=\"{h}\" alt=\"{name}\">\n\
             <figcaption><strong>{name}</strong> — {about}",
            name = escape(p.name),
            w = p.size.0,
            h = p.size.1,
            about = escape(p.about),
        ));
        if !slide.is_empty() {
            out.push_str(&format!(
                "<br><span class=\"slide\">Lecture: {}</span>",
                escape(slide)
            ));
        }
        if !calls.is_empty() {
            out.push_str(&format!("<br>Calls: <code>{}</code>", escape(calls)));
        }
        out.push_str("</figcaption>\n</figure>\n");
    }
    out.push_str("</body>\n</html>\n");
    out
}

/// The `src` attributes of every `<img>` in `html`.
pub fn image_sources(html: &str) -> Vec<String> {
    html.split("<img ")
        .skip(1)
        .filter_map(|tag| {
            let rest = tag.split_once("src=\"")?.1;
            Some(rest.split_once('"')?.0.to_string())
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_picture_has_a_lecture_topic_and_calls() {
        for p in super::super::pictures() {
            let (slide, calls) = notes(p.name);
            assert!(!slide.is_empty() && !calls.is_empty(), "{}", p.name);
        }
    }

    #[test]
    fn captions_are_escaped_and_sources_found() {
        let p = Picture {
            name: "a_b",
            about: "x < y & \"z\"",
            size: (4, 2),
            render: |_| Ok(()),
        };
        let page = html(&[&p]);
        assert!(page.contains("x &lt; y &amp; &quot;z&quot;"));
        assert_eq!(image_sources(&page), ["a_b.png"]);
    }
}
