//! The command families of GL 1.5 are complete in parvo's C ABI: for each
//! command the specification gives in several forms (component counts
//! 1–4, the types b s i f d ub us ui, the vector form `v`; GL 1.5 §2.3's
//! "Command Syntax" and figure 2.2), every form is exported, and so is
//! each form of the ARB names a family keeps. The forms are written here
//! from the specification's command lists (§2.7, §2.9, §2.10, §2.11,
//! §2.14, §3.3, §3.6, §3.8, §3.10, §5.1, §6.1); `core_commands.rs` compares
//! the whole list with Mesa's exports, this test checks parvo's own.

// The library crate is called OSMesa, after the library it builds.
use OSMesa as parvo_osmesa;

use parvo_osmesa::parvo_gl::ffi::exported_names;

/// The names a brace pattern stands for: `glVertex{2,3}{f,d}{,v}` is
/// glVertex2f, glVertex2fv, glVertex2d, … (every choice of every group).
fn expand(pattern: &str) -> Vec<String> {
    let Some(open) = pattern.find('{') else {
        return vec![pattern.to_string()];
    };
    let close = open + pattern[open..].find('}').expect("unclosed {");
    let (head, tail) = (&pattern[..open], &pattern[close + 1..]);
    pattern[open + 1..close]
        .split(',')
        .flat_map(|choice| expand(&format!("{head}{choice}{tail}")))
        .collect()
}

/// Every family, as brace patterns, with the section that lists it.
const FAMILIES: &[(&str, &str)] = &[
    ("§2.7", "glVertex{2,3,4}{s,i,f,d}{,v}"),
    ("§2.7", "glTexCoord{1,2,3,4}{s,i,f,d}{,v}"),
    ("§2.7", "glMultiTexCoord{1,2,3,4}{s,i,f,d}{,v}"),
    (
        "§2.7, ARB_multitexture",
        "glMultiTexCoord{1,2,3,4}{s,i,f,d}{,v}ARB",
    ),
    ("§2.7", "glNormal3{b,s,i,f,d}{,v}"),
    ("§2.7", "glFogCoord{f,d}{,v}"),
    ("§2.7", "glColor{3,4}{b,s,i,f,d,ub,us,ui}{,v}"),
    ("§2.7", "glSecondaryColor3{b,s,i,f,d,ub,us,ui}{,v}"),
    ("§2.7, EXT_secondary_color", "glSecondaryColor3{f,fv,ub}EXT"),
    ("§2.7, EXT_fog_coord", "glFogCoord{f,d}EXT"),
    ("§2.7", "glIndex{s,i,f,d,ub}{,v}"),
    ("§2.6.2", "glEdgeFlag{,v}"),
    ("§2.10", "glRect{s,i,f,d}{,v}"),
    ("§2.11.1", "gl{Load,Mult}{,Transpose}Matrix{f,d}"),
    (
        "§2.11.1, ARB_transpose_matrix",
        "gl{Load,Mult}TransposeMatrix{f,d}ARB",
    ),
    ("§2.11.2", "gl{Rotate,Translate,Scale}{f,d}"),
    ("§2.11.4", "glTexGen{i,f,d}{,v}"),
    ("§2.13", "glRasterPos{2,3,4}{s,i,f,d}{,v}"),
    ("§2.13", "glWindowPos{2,3}{s,i,f,d}{,v}"),
    ("§2.14.2", "glMaterial{i,f}{,v}"),
    ("§2.14.2", "glLight{i,f}{,v}"),
    ("§2.14.2", "glLightModel{i,f}{,v}"),
    ("§3.3", "glPointParameter{i,f}{,v}"),
    ("§3.3, ARB_point_parameters", "glPointParameterf{,v}ARB"),
    ("§3.3, EXT_point_parameters", "glPointParameterf{,v}EXT"),
    ("§3.6.1", "glPixelStore{i,f}"),
    ("§3.6.3", "glPixelTransfer{i,f}"),
    ("§3.6.3", "glPixelMap{ui,us,f}v"),
    ("§3.8.4", "glTexParameter{i,f}{,v}"),
    ("§3.8.13", "glTexEnv{i,f}{,v}"),
    ("§3.10", "glFog{i,f}{,v}"),
    ("§4.1.3", "glClear{Color,Index,Depth,Accum,Stencil}"),
    ("§5.1", "glMap{1,2}{f,d}"),
    ("§5.1", "glEvalCoord{1,2}{f,d}{,v}"),
    ("§5.1", "glMapGrid{1,2}{f,d}"),
    ("§5.1", "glEvalMesh{1,2}"),
    ("§5.1", "glEvalPoint{1,2}"),
    ("§6.1.1", "glGet{Boolean,Integer,Float,Double}v"),
    ("§6.1.3", "glGetTexEnv{i,f}v"),
    ("§6.1.3", "glGetTexGen{i,f,d}v"),
    ("§6.1.3", "glGetLight{i,f}v"),
    ("§6.1.3", "glGetMaterial{i,f}v"),
    ("§6.1.3", "glGetMap{i,f,d}v"),
    ("§6.1.3", "glGetPixelMap{ui,us,f}v"),
    ("§6.1.3", "glGetTexParameter{i,f}v"),
    ("§6.1.3", "glGetTexLevelParameter{i,f}v"),
    ("§6.1.12", "glGetQueryObject{i,ui}v"),
    ("§6.1.12, ARB_occlusion_query", "glGetQueryObject{i,ui}vARB"),
    ("§3.8.1", "glTexImage{1,2,3}D"),
    ("§3.8.2", "glTexSubImage{1,2,3}D"),
    ("§3.8.2", "glCopyTexSubImage{1,2,3}D"),
    ("§3.8.2", "glCopyTexImage{1,2}D"),
    ("§3.8.3", "glCompressedTex{,Sub}Image{1,2,3}D"),
    (
        "§3.8.3, ARB_texture_compression",
        "glCompressedTex{,Sub}Image{1,2,3}DARB",
    ),
];

#[test]
fn brace_patterns_expand_to_every_choice() {
    assert_eq!(expand("glA{1,2}{,v}"), ["glA1", "glA1v", "glA2", "glA2v"]);
    assert_eq!(expand("glB"), ["glB"]);
    assert_eq!(expand("glColor{3,4}{b,s,i,f,d,ub,us,ui}{,v}").len(), 32);
}

// Each form of each family is exported; the failure lists every missing
// one with its section.
#[test]
fn every_form_of_every_family_is_exported() {
    let names = exported_names();
    let mut missing = Vec::new();
    let mut checked = 0;
    for &(section, pattern) in FAMILIES {
        for name in expand(pattern) {
            checked += 1;
            if !names.contains(&name.as_str()) {
                missing.push(format!("{name} ({section})"));
            }
        }
    }
    assert!(missing.is_empty(), "not exported: {missing:?}");
    assert!(checked >= 380, "only {checked} forms checked");
}

// The families whose forms take a component count and a type: an exported
// name of that shape is one of the family's forms (no stray form such as
// glVertex1f or glNormal2f).
#[test]
fn no_form_outside_its_family_is_exported() {
    let families: Vec<String> = FAMILIES.iter().flat_map(|(_, p)| expand(p)).collect();
    for stem in [
        "glVertex",
        "glTexCoord",
        "glNormal",
        "glRasterPos",
        "glWindowPos",
        "glColor",
        "glSecondaryColor",
        "glMultiTexCoord",
        "glEvalCoord",
    ] {
        for &name in exported_names() {
            let Some(rest) = name.strip_prefix(stem) else {
                continue;
            };
            if rest.starts_with(|c: char| c.is_ascii_digit()) {
                assert!(
                    families.iter().any(|f| f == name),
                    "{name} is no form of {stem}"
                );
            }
        }
    }
}
