//! Drawing a scene through the GL-shaped Rust API, as a GL 1.x program
//! would: gluPerspective and gluLookAt, glLight and glMaterial in world
//! space, glFog, then per object its units' state (glTexParameter,
//! glTexEnv, glTexGen, the TEXTURE matrix), its transform and its
//! vertices. The built-in shapes are the gallery's.

use super::assets::{Mesh, TexImage, UnitImage};
use super::format::{self, SceneFile, Shape};
use super::Scene;
use crate::gallery::mipmaps::{tint_texel, LEVEL_TINTS};
use crate::gallery::shapes::{self, Shade};
use anyhow::{anyhow, Result};
use parvo::pipeline::{
    BlendFactor, ColorControl, CompareFunc, CullFace, Face, FogMode, PolygonMode, Primitive,
    TexEnvMode,
};
use parvo::texture::{
    AreaFilter, BaseFormat, MagFilter, MinFilter, PixelFormat, PixelType, TextureCompareMode, Wrap,
};
use parvo_gl::{
    glu, Cap, ClearMask, Context, FogParam, GlResult, HintMode, HintTarget, LightModelParam,
    LightParam, MaterialParam, MatrixMode, TexEnvParam, TexGenCoord, TexGenFunction, TexGenParam,
    TexParam, TextureTarget,
};

const T2D: TextureTarget = TextureTarget::Texture2D;
const CUBE: TextureTarget = TextureTarget::CubeMap;
const T1D: TextureTarget = TextureTarget::Texture1D;
const T3D: TextureTarget = TextureTarget::Texture3D;

/// Every unit target's enable, in GL's precedence order (§3.8.15: cube
/// map over 3D over 2D over 1D).
const TARGET_CAPS: [Cap; 4] = [
    Cap::TextureCubeMap,
    Cap::Texture3D,
    Cap::Texture2D,
    Cap::Texture1D,
];

/// The target of a unit holding `image`, and its enable.
fn unit_target(image: &UnitImage) -> (TextureTarget, Cap) {
    match image {
        UnitImage::Flat(_) => (T2D, Cap::Texture2D),
        UnitImage::Cube(_) => (CUBE, Cap::TextureCubeMap),
        UnitImage::Volume { .. } => (T3D, Cap::Texture3D),
        UnitImage::Row(_) => (T1D, Cap::Texture1D),
        UnitImage::Captured { .. } => (CUBE, Cap::TextureCubeMap),
    }
}

/// What the viewer changes over the scene file's own settings.
#[derive(Debug, Clone, PartialEq)]
pub struct Overrides {
    /// Every unit's min filter.
    pub min_filter: Option<MinFilter>,
    /// Every unit's maximum anisotropy.
    pub anisotropy: Option<f32>,
    /// Every unit's area filter.
    pub area_filter: Option<AreaFilter>,
    /// Perspective-correct (true) or affine (false) interpolation.
    pub perspective_correct: Option<bool>,
    /// Tint every unit's mip levels.
    pub tint_levels: Option<bool>,
    /// Draw every object as lines (glPolygonMode GL_LINE).
    pub wireframe: bool,
    /// Texturing on.
    pub textures: bool,
    /// Lighting on (when the scene lights).
    pub lighting: bool,
    /// Fog on (when the scene has fog).
    pub fog: bool,
}

impl Default for Overrides {
    fn default() -> Overrides {
        Overrides {
            min_filter: None,
            anisotropy: None,
            area_filter: None,
            perspective_correct: None,
            tint_levels: None,
            wireframe: false,
            textures: true,
            lighting: true,
            fog: true,
        }
    }
}

/// A context with a scene's textures uploaded, ready to draw its frames.
pub struct Renderer {
    /// The GL context drawn into.
    pub gl: Context,
    /// Per object, per unit, the texture name.
    names: Vec<Vec<u32>>,
    /// Per object, per unit, whether its levels are currently tinted.
    tinted: Vec<Vec<bool>>,
    /// The shadow map's texture, when a light casts shadows.
    shadow: Option<u32>,
    /// The cube maps captured from the scene before each frame.
    captures: Vec<Capture>,
}

/// A unit's environment cube map, captured from the scene.
#[derive(Debug, Clone, Copy)]
struct Capture {
    /// The object whose unit it is (left out of its own capture).
    object: usize,
    /// The cube map.
    texture: u32,
    /// Each face's side.
    side: u32,
    /// The point seen from, in world coordinates.
    center: [f64; 3],
}

impl Renderer {
    /// A `width` x `height` context with every texture of `scene` made.
    pub fn new(scene: &Scene, width: u32, height: u32) -> Result<Renderer> {
        let mut gl = Context::new(width, height)?;
        let mut names = Vec::new();
        let mut tinted = Vec::new();
        let mut captures = Vec::new();
        for (object, images) in scene.file.objects.iter().zip(&scene.images) {
            let mut object_names = Vec::new();
            let mut object_tints = Vec::new();
            for (u, image) in images.iter().enumerate() {
                let unit = object.get_ref().textures.get(u).map(|t| t.get_ref());
                let srgb = unit.is_some_and(|t| t.srgb);
                let tint = unit.is_some_and(|t| t.tint_levels);
                let name = gl.gen_textures(1).map_err(gl_err)?[0];
                match image {
                    UnitImage::Flat(image) => {
                        upload(&mut gl, name, image, srgb, tint).map_err(gl_err)?
                    }
                    UnitImage::Cube(faces) => {
                        upload_cube(&mut gl, name, faces, srgb).map_err(gl_err)?
                    }
                    UnitImage::Volume { side, rgba } => {
                        upload_volume(&mut gl, name, *side, rgba).map_err(gl_err)?
                    }
                    UnitImage::Row(rgba) => upload_row(&mut gl, name, rgba).map_err(gl_err)?,
                    UnitImage::Captured { size, center } => {
                        let side = (*size).min(width).min(height);
                        allocate_cube(&mut gl, name, side).map_err(gl_err)?;
                        captures.push(Capture {
                            object: names.len(),
                            texture: name,
                            side,
                            center: *center,
                        });
                    }
                }
                object_names.push(name);
                object_tints.push(tint);
            }
            names.push(object_names);
            tinted.push(object_tints);
        }
        let casts = scene
            .file
            .lights
            .iter()
            .any(|l| l.get_ref().shadow.is_some());
        let shadow = if casts {
            Some(gl.gen_textures(1).map_err(gl_err)?[0])
        } else {
            None
        };
        Ok(Renderer {
            gl,
            names,
            tinted,
            shadow,
            captures,
        })
    }

    /// Draws `state` (the scene at some time) over the whole framebuffer.
    pub fn draw(&mut self, scene: &Scene, state: &SceneFile, ov: &Overrides) -> Result<()> {
        self.retint(scene, ov).map_err(gl_err)?;
        for c in &self.captures {
            capture(&mut self.gl, scene, state, &self.names, c, ov).map_err(gl_err)?;
        }
        draw(&mut self.gl, scene, state, &self.names, self.shadow, ov).map_err(gl_err)?;
        if let Some(e) = self.gl.get_error() {
            return Err(anyhow!("GL error while drawing the scene: {e}"));
        }
        Ok(())
    }

    /// Re-specifies the units whose tint the overrides change.
    fn retint(&mut self, scene: &Scene, ov: &Overrides) -> GlResult {
        for (o, object) in scene.file.objects.iter().enumerate() {
            for (u, image) in scene.images[o].iter().enumerate() {
                // Cube maps are not tinted.
                let UnitImage::Flat(image) = image else {
                    continue;
                };
                let unit = object.get_ref().textures.get(u).map(|t| t.get_ref());
                let want = ov
                    .tint_levels
                    .unwrap_or(unit.is_some_and(|t| t.tint_levels));
                if want != self.tinted[o][u] {
                    let srgb = unit.is_some_and(|t| t.srgb);
                    upload(&mut self.gl, self.names[o][u], image, srgb, want)?;
                    self.tinted[o][u] = want;
                }
            }
        }
        Ok(())
    }
}

fn gl_err(e: impl std::fmt::Display) -> anyhow::Error {
    anyhow!("GL refused the scene: {e}")
}

/// Specifies texture `name` from `image` with its whole pyramid
/// (glGenerateMipmap, in linear light for sRGB content), each level tinted
/// its own colour when `tint`.
fn upload(gl: &mut Context, name: u32, image: &TexImage, srgb: bool, tint: bool) -> GlResult {
    gl.active_texture(0)?;
    gl.bind_texture(T2D, name)?;
    tex_image(gl, 0, image.width, image.height, &image.rgba)?;
    gl.tex_parameter(T2D, TexParam::GenerateMipmapLinearLight(srgb))?;
    gl.generate_mipmap(T2D)?;
    if tint {
        for (level, tint) in LEVEL_TINTS.iter().enumerate() {
            let Some(img) = gl.bound_texture().and_then(|t| t.level(level)).cloned() else {
                break;
            };
            let bytes: Vec<u8> = img
                .texels()
                .iter()
                .flat_map(|&c| tint_texel(c, *tint))
                .collect();
            tex_image(gl, level as i32, img.width(), img.height(), &bytes)?;
        }
    }
    Ok(())
}

/// Specifies cube map `name` from its six faces with their pyramids.
fn upload_cube(gl: &mut Context, name: u32, faces: &[TexImage; 6], srgb: bool) -> GlResult {
    gl.active_texture(0)?;
    gl.bind_texture(CUBE, name)?;
    for (face, image) in parvo_gl::CubeFace::ALL.into_iter().zip(faces) {
        gl.tex_image_2d(
            TextureTarget::CubeMapFace(face),
            0,
            BaseFormat::Rgba,
            image.width as i32,
            image.height as i32,
            0,
            PixelFormat::Rgba,
            PixelType::UnsignedByte,
            Some(&image.rgba),
        )?;
    }
    gl.tex_parameter(CUBE, TexParam::GenerateMipmapLinearLight(srgb))?;
    gl.generate_mipmap(CUBE)
}

/// Allocates cube map `name` with six `side`² RGB faces (no texels yet)
/// that rebuild their pyramids when copied into (GL_GENERATE_MIPMAP).
fn allocate_cube(gl: &mut Context, name: u32, side: u32) -> GlResult {
    gl.active_texture(0)?;
    gl.bind_texture(CUBE, name)?;
    for face in parvo_gl::CubeFace::ALL {
        gl.tex_image_2d(
            TextureTarget::CubeMapFace(face),
            0,
            BaseFormat::Rgb,
            side as i32,
            side as i32,
            0,
            PixelFormat::Rgb,
            PixelType::UnsignedByte,
            None,
        )?;
    }
    gl.tex_parameter(CUBE, TexParam::GenerateMipmap(true))
}

/// The scene seen from `c.center` down each axis (90° square views, the
/// gallery's face cameras), drawn in the framebuffer's corner without
/// `c.object` and copied into the faces by glCopyTexSubImage2D. Shadows
/// are left out of the capture.
fn capture(
    gl: &mut Context,
    scene: &Scene,
    s: &SceneFile,
    names: &[Vec<u32>],
    c: &Capture,
    ov: &Overrides,
) -> GlResult {
    let side = c.side as i32;
    gl.viewport(0, 0, side, side)?;
    let [r, g, b] = s.output.background.map(|c| c.0);
    gl.clear_color(r, g, b, 1.0)?;
    gl.enable(Cap::DepthTest)?;
    gl.depth_func(CompareFunc::Less)?;
    gl.enable(Cap::Normalize)?;
    gl.hint(HintTarget::PerspectiveCorrection, HintMode::Nicest)?;
    let [x, y, z] = c.center;
    for face in parvo_gl::CubeFace::ALL {
        gl.clear(ClearMask::COLOR | ClearMask::DEPTH)?;
        gl.matrix_mode(MatrixMode::Projection)?;
        gl.load_identity()?;
        let far = *s.camera.far.get_ref();
        glu::perspective(gl, 90.0, 1.0, 0.05, far)?;
        gl.matrix_mode(MatrixMode::Modelview)?;
        gl.load_identity()?;
        let (d, up) = crate::gallery::env_map::face_camera(face);
        let [dx, dy, dz] = d.map(f64::from);
        let [ux, uy, uz] = up.map(f64::from);
        glu::look_at(gl, x, y, z, x + dx, y + dy, z + dz, ux, uy, uz)?;
        lighting(gl, s, ov.lighting)?;
        fog(gl, s.fog.as_ref().filter(|_| ov.fog))?;
        scene_clip_planes(gl, s)?;
        let eye_to_world = eye_to_world([x, y, z], [x + dx, y + dy, z + dz], [ux, uy, uz]);
        let pass = Pass::Capture { skip: c.object };
        draw_objects(gl, scene, s, names, ov, pass, &eye_to_world)?;
        gl.active_texture(0)?;
        gl.bind_texture(CUBE, c.texture)?;
        let target = TextureTarget::CubeMapFace(face);
        gl.copy_tex_sub_image_2d(target, 0, 0, 0, 0, 0, side, side)?;
    }
    Ok(())
}

/// Specifies 3D texture `name` from a `side`³ RGBA volume with its
/// pyramid (glGenerateMipmap shrinks all three dimensions).
fn upload_volume(gl: &mut Context, name: u32, side: u32, rgba: &[u8]) -> GlResult {
    gl.active_texture(0)?;
    gl.bind_texture(T3D, name)?;
    let n = side as i32;
    let (format, ty) = (PixelFormat::Rgba, PixelType::UnsignedByte);
    gl.tex_image_3d(0, BaseFormat::Rgba, [n; 3], 0, format, ty, Some(rgba))?;
    gl.generate_mipmap(T3D)
}

/// Specifies 1D texture `name` from a row of RGBA texels with its pyramid.
fn upload_row(gl: &mut Context, name: u32, rgba: &[u8]) -> GlResult {
    gl.active_texture(0)?;
    gl.bind_texture(T1D, name)?;
    let (format, ty) = (PixelFormat::Rgba, PixelType::UnsignedByte);
    let width = (rgba.len() / 4) as i32;
    gl.tex_image_1d(0, BaseFormat::Rgba, width, 0, format, ty, Some(rgba))?;
    gl.generate_mipmap(T1D)
}

fn tex_image(gl: &mut Context, level: i32, w: u32, h: u32, rgba: &[u8]) -> GlResult {
    gl.tex_image_2d(
        T2D,
        level,
        BaseFormat::Rgba,
        w as i32,
        h as i32,
        0,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        Some(rgba),
    )
}

/// Which pass of a frame draws the objects.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Pass {
    /// The picture (without the shadowing light when there is one).
    Base,
    /// An environment capture: the picture but for object `skip`.
    Capture {
        /// The object whose environment is captured.
        skip: usize,
    },
    /// The mirror object alone, into the stencil.
    MirrorMask {
        /// The mirror.
        mirror: usize,
    },
    /// Every object but the mirror, reflected through it.
    Reflected {
        /// The mirror.
        mirror: usize,
    },
    /// Depth only, from the shadowing light.
    Depth,
    /// The shadowing light alone, added through its shadow map (`texture`)
    /// on the unit past each object's own.
    Shadowed {
        /// The shadow map.
        texture: u32,
    },
}

/// The shadowing light: its index and its map, when lighting is on.
fn shadow_light<'a>(s: &'a SceneFile, ov: &Overrides) -> Option<(usize, &'a format::ShadowMap)> {
    if !(ov.lighting && s.lighting.is_some()) {
        return None;
    }
    s.lights
        .iter()
        .enumerate()
        .find_map(|(i, l)| l.get_ref().shadow.as_ref().map(|m| (i, m.get_ref())))
}

fn draw(
    gl: &mut Context,
    scene: &Scene,
    s: &SceneFile,
    names: &[Vec<u32>],
    shadow_texture: Option<u32>,
    ov: &Overrides,
) -> GlResult {
    let (w, h) = (gl.framebuffer().width(), gl.framebuffer().height());
    let shadow = shadow_light(s, ov).zip(shadow_texture);
    if let Some(((i, map), texture)) = shadow {
        depth_pass(gl, scene, s, names, i, map, texture, ov)?;
    }
    gl.viewport(0, 0, w as i32, h as i32)?;
    let [r, g, b] = s.output.background.map(|c| c.0);
    gl.clear_color(r, g, b, 1.0)?;
    gl.clear(ClearMask::COLOR | ClearMask::DEPTH)?;
    gl.enable(Cap::DepthTest)?;
    gl.depth_func(CompareFunc::Less)?;
    gl.enable(Cap::Normalize)?;
    let correct = ov
        .perspective_correct
        .unwrap_or(s.camera.perspective_correct);
    let hint = if correct {
        HintMode::Nicest
    } else {
        HintMode::Fastest
    };
    gl.hint(HintTarget::PerspectiveCorrection, hint)?;
    camera(gl, &s.camera, w as f64 / h as f64)?;
    let view = eye_to_world(s.camera.eye, s.camera.target, s.camera.up);
    scene_clip_planes(gl, s)?;
    lighting(gl, s, ov.lighting)?;
    fog(gl, s.fog.as_ref().filter(|_| ov.fog))?;
    let Some(((i, _), texture)) = shadow else {
        if let Some(m) = s.objects.iter().position(|o| o.get_ref().mirror) {
            reflection(gl, scene, s, names, ov, m, &view)?;
        }
        return draw_objects(gl, scene, s, names, ov, Pass::Base, &view);
    };
    // The light's contribution is drawn apart, added where its map says
    // a point is lit (GL_ONE, GL_ONE over the same depths).
    gl.disable(Cap::Light(i))?;
    draw_objects(gl, scene, s, names, ov, Pass::Base, &view)?;
    for k in 0..s.lights.len() {
        if k != i {
            gl.disable(Cap::Light(k))?;
        }
    }
    gl.enable(Cap::Light(i))?;
    gl.light_model(LightModelParam::Ambient([0.0, 0.0, 0.0, 1.0]))?;
    if s.fog.is_some() && ov.fog {
        gl.fog(FogParam::Color([0.0, 0.0, 0.0, 1.0]))?;
    }
    gl.enable(Cap::Blend)?;
    gl.blend_func(BlendFactor::One, BlendFactor::One)?;
    gl.depth_func(CompareFunc::LessEqual)?;
    draw_objects(gl, scene, s, names, ov, Pass::Shadowed { texture }, &view)?;
    gl.disable(Cap::Blend)?;
    gl.depth_func(CompareFunc::Less)
}

/// The stencil mirror `m` (examples/stencil_reflection.c): its pixels
/// marked 1 in the stencil (colour and depth writes off), then every
/// other object drawn where the stencil is 1 under the reflection R =
/// O S(1, −1, 1) O⁻¹ through the mirror's plane (O its transform), lights
/// given again under the reflected view, the winding flipped, and the
/// last clip plane keeping only what lies behind the mirror. The mirror
/// itself is drawn after, over it (its `blend` and `color` alpha).
fn reflection(
    gl: &mut Context,
    scene: &Scene,
    s: &SceneFile,
    names: &[Vec<u32>],
    ov: &Overrides,
    m: usize,
    view: &[f64; 16],
) -> GlResult {
    use parvo::pipeline::{FrontFace, StencilOp};
    gl.clear_stencil(0)?;
    gl.clear(ClearMask::STENCIL)?;
    gl.enable(Cap::StencilTest)?;
    gl.stencil_func(CompareFunc::Always, 1, !0)?;
    gl.stencil_op(StencilOp::Keep, StencilOp::Keep, StencilOp::Replace)?;
    gl.color_mask(false, false, false, false)?;
    gl.depth_mask(false)?;
    draw_objects(
        gl,
        scene,
        s,
        names,
        ov,
        Pass::MirrorMask { mirror: m },
        view,
    )?;
    gl.color_mask(true, true, true, true)?;
    gl.depth_mask(true)?;
    gl.stencil_func(CompareFunc::Equal, 1, !0)?;
    gl.stencil_op(StencilOp::Keep, StencilOp::Keep, StencilOp::Keep)?;
    let o = s.objects[m].get_ref();
    let [angle, ax, ay, az] = o.rotate;
    let axis = glam::Vec3::new(ax, ay, az).normalize_or(glam::Vec3::Z);
    let placed = glam::Mat4::from_translation(o.translate.into())
        * glam::Mat4::from_axis_angle(axis, angle.to_radians())
        * glam::Mat4::from_scale(o.scale.into());
    let mirror =
        placed * glam::Mat4::from_scale(glam::Vec3::new(1.0, -1.0, 1.0)) * placed.inverse();
    let plane = MAX_CLIP_PLANES - 1;
    gl.push_matrix()?;
    gl.mult_matrix(placed)?;
    gl.clip_plane(plane, [0.0, -1.0, 0.0, 0.0])?;
    gl.pop_matrix()?;
    gl.enable(Cap::ClipPlane(plane))?;
    gl.push_matrix()?;
    gl.mult_matrix(mirror)?;
    lighting(gl, s, ov.lighting)?;
    gl.front_face(FrontFace::Cw)?;
    draw_objects(gl, scene, s, names, ov, Pass::Reflected { mirror: m }, view)?;
    gl.front_face(FrontFace::Ccw)?;
    gl.pop_matrix()?;
    gl.disable(Cap::ClipPlane(plane))?;
    gl.disable(Cap::StencilTest)?;
    lighting(gl, s, ov.lighting)
}

/// Pass 1 of the shadow map: the scene's depth from light `i` into the
/// framebuffer's lower-left corner (colour writes off, polygon offset),
/// taken into `texture` by glCopyTexImage2D as GL_DEPTH_COMPONENT, ready
/// for GL_COMPARE_R_TO_TEXTURE with percentage-closer filtering.
#[allow(clippy::too_many_arguments)]
fn depth_pass(
    gl: &mut Context,
    scene: &Scene,
    s: &SceneFile,
    names: &[Vec<u32>],
    i: usize,
    map: &format::ShadowMap,
    texture: u32,
    ov: &Overrides,
) -> GlResult {
    let (w, h) = (gl.framebuffer().width(), gl.framebuffer().height());
    let side = map.size.0.min(w).min(h) as i32;
    gl.viewport(0, 0, side, side)?;
    gl.clear(ClearMask::DEPTH)?;
    gl.enable(Cap::DepthTest)?;
    gl.depth_func(CompareFunc::Less)?;
    light_view(gl, s, i, map)?;
    scene_clip_planes(gl, s)?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.color_mask(false, false, false, false)?;
    gl.enable(Cap::PolygonOffsetFill)?;
    gl.polygon_offset(map.offset[0], map.offset[1])?;
    gl.disable(Cap::Lighting)?;
    draw_objects(gl, scene, s, names, ov, Pass::Depth, &IDENTITY)?;
    gl.disable(Cap::PolygonOffsetFill)?;
    gl.color_mask(true, true, true, true)?;
    gl.active_texture(0)?;
    gl.bind_texture(T2D, texture)?;
    gl.copy_tex_image_2d(T2D, 0, BaseFormat::DepthComponent, 0, 0, side, side, 0)?;
    for p in [
        TexParam::WrapS(Wrap::ClampToBorder),
        TexParam::WrapT(Wrap::ClampToBorder),
        TexParam::BorderColor([1.0; 4]),
        TexParam::MinFilter(MinFilter::Linear),
        TexParam::MagFilter(MagFilter::Linear),
        TexParam::CompareMode(TextureCompareMode::CompareRToTexture),
        TexParam::CompareFunc(CompareFunc::LessEqual),
    ] {
        gl.tex_parameter(T2D, p)?;
    }
    Ok(())
}

/// The light's projection on the projection stack and its view on the
/// modelview stack.
fn light_view(gl: &mut Context, s: &SceneFile, i: usize, map: &format::ShadowMap) -> GlResult {
    gl.matrix_mode(MatrixMode::Projection)?;
    gl.load_identity()?;
    glu::perspective(gl, map.fov, 1.0, map.range[0], map.range[1])?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.load_identity()?;
    light_look_at(gl, s, i, map)
}

fn light_look_at(gl: &mut Context, s: &SceneFile, i: usize, map: &format::ShadowMap) -> GlResult {
    let p = s.lights[i].get_ref().position;
    let [px, py, pz] = [p[0], p[1], p[2]].map(|c| (c / p[3]) as f64);
    look_at_from(gl, [px, py, pz], map.target)
}

/// gluLookAt from `eye` towards `target` with an up direction not along
/// the view: +y, or −z for a view straight up or down.
fn look_at_from(gl: &mut Context, eye: [f64; 3], target: [f64; 3]) -> GlResult {
    let ([px, py, pz], [tx, ty, tz]) = (eye, target);
    let d = [tx - px, ty - py, tz - pz];
    let up = if d[0].abs() < 1e-6 && d[2].abs() < 1e-6 {
        [0.0, 0.0, -1.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    glu::look_at(gl, px, py, pz, tx, ty, tz, up[0], up[1], up[2])
}

/// The shadow map on unit `unit`: eye-linear texgen with the identity's
/// rows as planes under the camera's view (world coordinates), then
/// T(½) S(½) P V of the light on its TEXTURE matrix, GL_MODULATE.
fn shadow_unit(gl: &mut Context, s: &SceneFile, unit: usize, texture: u32) -> GlResult {
    let Some((i, map)) = shadow_light(s, &Overrides::default()) else {
        return Ok(());
    };
    gl.active_texture(unit)?;
    gl.bind_texture(T2D, texture)?;
    gl.enable(Cap::Texture2D)?;
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Modulate))?;
    crate::gallery::projector::projector_texgen(gl, |gl| {
        glu::perspective(gl, map.fov, 1.0, map.range[0], map.range[1])?;
        light_look_at(gl, s, i, map)
    })?;
    gl.active_texture(0)
}

/// Every object, for `pass`.
fn draw_objects(
    gl: &mut Context,
    scene: &Scene,
    s: &SceneFile,
    names: &[Vec<u32>],
    ov: &Overrides,
    pass: Pass,
    eye_to_world: &[f64; 16],
) -> GlResult {
    let lit = ov.lighting && s.lighting.is_some() && pass != Pass::Depth;
    for (o, object) in s.objects.iter().enumerate() {
        let drawn = match pass {
            Pass::Capture { skip } | Pass::Reflected { mirror: skip } => o != skip,
            Pass::MirrorMask { mirror } => o == mirror,
            _ => true,
        };
        if !drawn {
            continue;
        }
        let object = object.get_ref();
        let units = if ov.textures && pass != Pass::Depth {
            names[o].len()
        } else {
            0
        };
        let targets: Vec<(TextureTarget, Cap)> = scene.images[o].iter().map(unit_target).collect();
        let captured: Vec<bool> = scene.images[o]
            .iter()
            .map(|i| matches!(i, UnitImage::Captured { .. }))
            .collect();
        let world = (&captured[..], eye_to_world);
        units_state(gl, object, &names[o][..units], &targets, world, ov)?;
        if let Pass::Shadowed { texture } = pass {
            // The view matrix alone is on the stack: world-space planes.
            if units < parvo::MAX_TEXTURE_UNITS {
                shadow_unit(gl, s, units, texture)?;
            }
        }
        gl.push_matrix()?;
        let [x, y, z] = object.translate;
        gl.translatef(x, y, z)?;
        let [angle, ax, ay, az] = object.rotate;
        if angle != 0.0 {
            gl.rotatef(angle, ax, ay, az)?;
        }
        let [sx, sy, sz] = object.scale;
        gl.scalef(sx, sy, sz)?;
        // The object's planes, under its transform: object coordinates.
        let own = object.clip_planes.as_ref().map_or(&[][..], |p| p.get_ref());
        for (k, &plane) in own.iter().enumerate() {
            let k = s.clip_planes.len() + k;
            gl.clip_plane(k, plane)?;
            gl.enable(Cap::ClipPlane(k))?;
        }
        let mesh = scene.meshes[o].as_ref();
        let mut color = object.color;
        if let (Some(d), true) = (mesh.and_then(|m| m.diffuse), color == [1.0; 4]) {
            color = [d[0], d[1], d[2], 1.0];
        }
        material(
            gl,
            object,
            color,
            lit,
            matches!(pass, Pass::Shadowed { .. }),
        )?;
        per_object(gl, object, ov, true)?;
        if let Pass::Shadowed { .. } = pass {
            gl.enable(Cap::Blend)?;
            gl.blend_func(BlendFactor::One, BlendFactor::One)?;
        }
        let shade = Shade {
            color: [color[0], color[1], color[2]],
            light: [0.0, 0.0, 1.0],
            ambient: 1.0,
        };
        let shade = Some(&shade);
        let units = units.max(1);
        let (size, size2) = (object.size.0, object.size2.0);
        let [a, b] = object.segments.map(|n| n.0);
        match (object.shape, mesh) {
            (_, Some(mesh)) => draw_mesh(gl, mesh, color, units)?,
            (Some(Shape::Cube), _) => shapes::cube_on(gl, size, shade, units)?,
            (Some(Shape::Sphere), _) => shapes::sphere_on(gl, size, a, b, shade, units)?,
            (Some(Shape::Plane), _) => shapes::floor_on(gl, size, a, shade, units)?,
            (Some(Shape::Torus), _) => shapes::torus_on(gl, size, size2, a, b, shade, units)?,
            (Some(Shape::Cylinder), _) => shapes::cylinder_on(gl, size, size2, a, b, shade, units)?,
            // A teapot's mesh is made when the scene loads.
            (Some(Shape::Teapot), None) | (None, None) => {}
        }
        per_object(gl, object, ov, false)?;
        for k in s.clip_planes.len()..s.clip_planes.len() + own.len() {
            gl.disable(Cap::ClipPlane(k))?;
        }
        gl.pop_matrix()?;
    }
    // Leave every unit off and its matrix the identity.
    units_state(gl, &format::Object::empty(), &[], &[], (&[], &IDENTITY), ov)
}

/// The identity matrix, column-major.
const IDENTITY: [f64; 16] = [
    1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
];

/// The inverse of gluLookAt(eye, target, up)'s rotation (its transpose),
/// column-major: eye-space directions to world directions.
fn eye_to_world(eye: [f64; 3], target: [f64; 3], up: [f64; 3]) -> [f64; 16] {
    let norm = |v: [f64; 3]| {
        let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        v.map(|c| c / l)
    };
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let f = norm([0, 1, 2].map(|k| target[k] - eye[k]));
    let side = norm(cross(f, up));
    let u = cross(side, f);
    [
        side[0], side[1], side[2], 0.0, u[0], u[1], u[2], 0.0, -f[0], -f[1], -f[2], 0.0, 0.0, 0.0,
        0.0, 1.0,
    ]
}

/// GL_MAX_CLIP_PLANES.
const MAX_CLIP_PLANES: usize = parvo::raster::clip::MAX_CLIP_PLANES;

/// The scene's clip planes, given under the view matrix alone (world
/// coordinates), on; the rest off.
fn scene_clip_planes(gl: &mut Context, s: &SceneFile) -> GlResult {
    for k in 0..MAX_CLIP_PLANES {
        match s.clip_planes.get(k) {
            Some(p) => {
                gl.clip_plane(k, p.get_ref().plane)?;
                gl.enable(Cap::ClipPlane(k))?;
            }
            None => gl.disable(Cap::ClipPlane(k))?,
        }
    }
    Ok(())
}

fn camera(gl: &mut Context, c: &format::Camera, aspect: f64) -> GlResult {
    let (near, far) = (*c.near.get_ref(), *c.far.get_ref());
    gl.matrix_mode(MatrixMode::Projection)?;
    gl.load_identity()?;
    if let Some([l, r, b, t]) = c.frustum {
        gl.frustum(l, r, b, t, near, far)?;
    } else if let Some([l, r, b, t]) = c.ortho {
        gl.ortho(l, r, b, t, near, far)?;
    } else {
        glu::perspective(gl, *c.fov.get_ref(), aspect, near, far)?;
    }
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.load_identity()?;
    let ([ex, ey, ez], [tx, ty, tz], [ux, uy, uz]) = (c.eye, c.target, c.up);
    glu::look_at(gl, ex, ey, ez, tx, ty, tz, ux, uy, uz)
}

fn rgba(c: [f32; 3]) -> [f32; 4] {
    [c[0], c[1], c[2], 1.0]
}

fn lighting(gl: &mut Context, s: &SceneFile, on: bool) -> GlResult {
    let model = s.lighting.as_ref().filter(|_| on);
    for i in 0..parvo::pipeline::MAX_LIGHTS {
        gl.disable(Cap::Light(i))?;
    }
    let Some(model) = model else {
        gl.disable(Cap::PerPixelLighting)?;
        return gl.disable(Cap::Lighting);
    };
    gl.enable(Cap::Lighting)?;
    gl.light_model(LightModelParam::Ambient(rgba(model.ambient)))?;
    gl.light_model(LightModelParam::LocalViewer(model.local_viewer))?;
    gl.light_model(LightModelParam::TwoSide(model.two_side))?;
    let control = if model.separate_specular {
        ColorControl::SeparateSpecularColor
    } else {
        ColorControl::SingleColor
    };
    gl.light_model(LightModelParam::ColorControl(control))?;
    if model.per_pixel {
        gl.enable(Cap::PerPixelLighting)?;
    } else {
        gl.disable(Cap::PerPixelLighting)?;
    }
    for (i, light) in s.lights.iter().enumerate() {
        let l = light.get_ref();
        gl.enable(Cap::Light(i))?;
        // Given under the view matrix alone: world coordinates.
        gl.light(i, LightParam::Position(l.position))?;
        gl.light(i, LightParam::Ambient(rgba(l.ambient)))?;
        gl.light(i, LightParam::Diffuse(rgba(l.diffuse)))?;
        gl.light(i, LightParam::Specular(rgba(l.specular)))?;
        gl.light(i, LightParam::SpotCutoff(l.spot_cutoff))?;
        gl.light(i, LightParam::SpotExponent(l.spot_exponent))?;
        gl.light(
            i,
            LightParam::SpotDirection(l.spot_direction.unwrap_or([0.0, 0.0, -1.0])),
        )?;
        let [c, lin, q] = l.attenuation;
        gl.light(i, LightParam::ConstantAttenuation(c))?;
        gl.light(i, LightParam::LinearAttenuation(lin))?;
        gl.light(i, LightParam::QuadraticAttenuation(q))?;
    }
    Ok(())
}

fn fog(gl: &mut Context, f: Option<&format::Fog>) -> GlResult {
    let cap = Cap::FragOps(parvo_gl::FragCap::Fog);
    let Some(f) = f else {
        return gl.disable(cap);
    };
    gl.enable(cap)?;
    let mode = match f.mode {
        format::FogMode::Linear => FogMode::Linear,
        format::FogMode::Exp => FogMode::Exp,
        format::FogMode::Exp2 => FogMode::Exp2,
    };
    gl.fog(FogParam::Mode(mode))?;
    gl.fog(FogParam::Density(f.density))?;
    gl.fog(FogParam::Start(f.start))?;
    gl.fog(FogParam::End(f.end))?;
    gl.fog(FogParam::Color(rgba(f.color)))
}

/// glMaterial of an object (its emission left out when `added`: a pass
/// added over the first would count it twice).
fn material(
    gl: &mut Context,
    o: &format::Object,
    color: [f32; 4],
    lit: bool,
    added: bool,
) -> GlResult {
    if !lit {
        return Ok(());
    }
    let base = [color[0], color[1], color[2]];
    let m = o.material.clone().unwrap_or(format::Material {
        ambient: None,
        diffuse: None,
        specular: [0.0; 3],
        emission: [0.0; 3],
        shininess: 0.0,
    });
    let face = Face::FrontAndBack;
    gl.material(
        face,
        MaterialParam::Ambient(rgba(m.ambient.unwrap_or(base))),
    )?;
    let mut diffuse = rgba(m.diffuse.unwrap_or(base));
    diffuse[3] = color[3];
    gl.material(face, MaterialParam::Diffuse(diffuse))?;
    gl.material(face, MaterialParam::Specular(rgba(m.specular)))?;
    let emission = if added { [0.0; 3] } else { m.emission };
    gl.material(face, MaterialParam::Emission(rgba(emission)))?;
    gl.material(face, MaterialParam::Shininess(m.shininess))
}

/// Culling, polygon mode and blending of one object: set before it is
/// drawn (`on`), back to GL's defaults after.
fn per_object(gl: &mut Context, o: &format::Object, ov: &Overrides, on: bool) -> GlResult {
    if on && o.cull {
        gl.enable(Cap::CullFace)?;
    } else {
        gl.disable(Cap::CullFace)?;
    }
    let mode = if on && (o.wireframe || ov.wireframe) {
        PolygonMode::Line
    } else {
        PolygonMode::Fill
    };
    gl.polygon_mode(CullFace::FrontAndBack, mode)?;
    match o.blend.filter(|_| on) {
        None => gl.disable(Cap::Blend),
        Some(format::BlendMode::Alpha) => {
            gl.enable(Cap::Blend)?;
            gl.blend_func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha)
        }
        Some(format::BlendMode::Add) => {
            gl.enable(Cap::Blend)?;
            gl.blend_func(BlendFactor::One, BlendFactor::One)
        }
    }
}

/// Every unit's state for object `o`: units 0 .. names.len() on with the
/// object's settings, the rest off; texgen planes given under the view
/// matrix (world coordinates for eye-linear).
fn units_state(
    gl: &mut Context,
    o: &format::Object,
    names: &[u32],
    targets: &[(TextureTarget, Cap)],
    (captured, eye_to_world): (&[bool], &[f64; 16]),
    ov: &Overrides,
) -> GlResult {
    for u in 0..parvo::MAX_TEXTURE_UNITS {
        gl.active_texture(u)?;
        gl.matrix_mode(MatrixMode::Texture)?;
        gl.load_identity()?;
        gl.matrix_mode(MatrixMode::Modelview)?;
        let Some(&name) = names.get(u) else {
            for cap in TARGET_CAPS {
                gl.disable(cap)?;
            }
            for c in TexGenCoord::ALL {
                gl.disable(Cap::TextureGen(c))?;
            }
            continue;
        };
        let default_unit;
        let t = match o.textures.get(u) {
            Some(t) => t.get_ref(),
            None => {
                default_unit = format::TextureUnit::default_for_mtl();
                &default_unit
            }
        };
        // The unit enables its own target alone; a cube map clamps to its
        // faces' edges.
        let (target, on) = targets.get(u).copied().unwrap_or((T2D, Cap::Texture2D));
        let cube = target == CUBE;
        gl.bind_texture(target, name)?;
        for cap in TARGET_CAPS {
            if cap != on {
                gl.disable(cap)?;
            }
        }
        gl.enable(on)?;
        let min = ov.min_filter.unwrap_or(min_filter(t.min_filter));
        gl.tex_parameter(target, TexParam::MinFilter(min))?;
        gl.tex_parameter(target, TexParam::MagFilter(mag_filter(t.mag_filter)))?;
        let (ws, wt) = if cube {
            (Wrap::ClampToEdge, Wrap::ClampToEdge)
        } else {
            (
                wrap(t.wrap_s.unwrap_or(t.wrap)),
                wrap(t.wrap_t.unwrap_or(t.wrap)),
            )
        };
        gl.tex_parameter(target, TexParam::WrapS(ws))?;
        gl.tex_parameter(target, TexParam::WrapT(wt))?;
        if target == T3D {
            let wr = wrap(t.wrap_r.unwrap_or(t.wrap));
            gl.tex_parameter(target, TexParam::WrapR(wr))?;
        }
        gl.tex_parameter(target, TexParam::BorderColor(t.border_color))?;
        let aniso = ov.anisotropy.unwrap_or(t.anisotropy);
        gl.tex_parameter(target, TexParam::MaxAnisotropy(aniso))?;
        let area = ov.area_filter.unwrap_or(match t.area_filter {
            format::AreaFilter::None => AreaFilter::None,
            format::AreaFilter::Ewa => AreaFilter::Ewa,
        });
        gl.tex_parameter(target, TexParam::AreaFilter(area))?;
        gl.tex_parameter(target, TexParam::LodBias(t.lod_bias))?;
        env(gl, t)?;
        texgen(gl, t)?;
        if let Some(p) = &t.projector {
            projector(gl, p)?;
            continue;
        }
        // A captured cube map holds world directions: the TEXTURE matrix
        // takes GL_REFLECTION_MAP's eye-space vectors back to the world.
        if captured.get(u).copied().unwrap_or(false) {
            gl.matrix_mode(MatrixMode::Texture)?;
            gl.load_matrixd(eye_to_world)?;
            gl.matrix_mode(MatrixMode::Modelview)?;
            continue;
        }
        let m = &t.matrix;
        gl.matrix_mode(MatrixMode::Texture)?;
        gl.translatef(m.translate[0], m.translate[1], 0.0)?;
        if m.rotate != 0.0 {
            gl.rotatef(m.rotate, 0.0, 0.0, 1.0)?;
        }
        gl.scalef(m.scale[0], m.scale[1], 1.0)?;
        gl.matrix_mode(MatrixMode::Modelview)?;
    }
    gl.active_texture(0)
}

fn env(gl: &mut Context, t: &format::TextureUnit) -> GlResult {
    use format::EnvMode as E;
    let mode = match t.env {
        E::Replace => TexEnvMode::Replace,
        E::Modulate => TexEnvMode::Modulate,
        E::Decal => TexEnvMode::Decal,
        E::Blend => TexEnvMode::Blend,
        E::Add => TexEnvMode::Add,
        E::Combine => TexEnvMode::Combine,
        E::Bump => TexEnvMode::Bump,
    };
    gl.tex_env(TexEnvParam::Mode(mode))?;
    gl.tex_env(TexEnvParam::Color(t.env_color))?;
    // The whole combiner every time, so no unit keeps another object's.
    t.combine_keys().apply(gl)?;
    if t.env == E::Bump {
        let map = match t.bump_map {
            format::BumpMap::Height => parvo::pipeline::BumpMap::Height,
            format::BumpMap::Normal => parvo::pipeline::BumpMap::TangentNormal,
        };
        gl.tex_env(TexEnvParam::BumpMap(map))?;
        gl.tex_env(TexEnvParam::BumpScale(t.bump_scale))?;
    }
    Ok(())
}

/// The active unit as a slide projector: eye-linear texgen with the
/// identity's rows as planes, given under the view matrix alone (world
/// coordinates), and T(½) S(½) P V of the projector on its TEXTURE matrix.
fn projector(gl: &mut Context, p: &format::Projector) -> GlResult {
    crate::gallery::projector::projector_texgen(gl, |gl| {
        glu::perspective(gl, p.fov, p.aspect, 0.1, 1000.0)?;
        look_at_from(gl, p.position, p.target)
    })
}

fn texgen(gl: &mut Context, t: &format::TextureUnit) -> GlResult {
    let Some(mode) = t.texgen else {
        for c in TexGenCoord::ALL {
            gl.disable(Cap::TextureGen(c))?;
        }
        return Ok(());
    };
    use format::TexGen as G;
    let (function, coords): (TexGenFunction, &[TexGenCoord]) = match mode {
        G::ObjectLinear => (TexGenFunction::ObjectLinear, &TexGenCoord::ALL),
        G::EyeLinear => (TexGenFunction::EyeLinear, &TexGenCoord::ALL),
        G::SphereMap => (TexGenFunction::SphereMap, &TexGenCoord::ALL[..2]),
        G::ReflectionMap => (TexGenFunction::ReflectionMap, &TexGenCoord::ALL[..3]),
        G::NormalMap => (TexGenFunction::NormalMap, &TexGenCoord::ALL[..3]),
    };
    let planes = t.texgen_planes.unwrap_or([
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]);
    for (i, &c) in TexGenCoord::ALL.iter().enumerate() {
        if !coords.contains(&c) {
            gl.disable(Cap::TextureGen(c))?;
            continue;
        }
        gl.tex_gen(c, TexGenParam::Mode(function))?;
        match mode {
            G::ObjectLinear => gl.tex_gen(c, TexGenParam::ObjectPlane(planes[i]))?,
            G::EyeLinear => gl.tex_gen(c, TexGenParam::EyePlane(planes[i]))?,
            _ => {}
        }
        gl.enable(Cap::TextureGen(c))?;
    }
    Ok(())
}

fn draw_mesh(gl: &mut Context, m: &Mesh, color: [f32; 4], units: usize) -> GlResult {
    gl.begin(Primitive::Triangles)?;
    gl.color4f(color[0], color[1], color[2], color[3]);
    for &i in &m.indices {
        let i = i as usize;
        let ([nx, ny, nz], [s, t], [tx, ty, tz, tw]) = (m.normals[i], m.uvs[i], m.tangents[i]);
        gl.normal3f(nx, ny, nz);
        gl.tangent4f(tx, ty, tz, tw);
        for u in 0..units {
            gl.multi_tex_coord4f(u, s, t, 0.0, 1.0)?;
        }
        let [x, y, z] = m.positions[i];
        gl.vertex3f(x, y, z);
    }
    gl.end()
}

/// The GL min filter of a scene-file name.
pub fn min_filter(f: format::MinFilter) -> MinFilter {
    use format::MinFilter as F;
    match f {
        F::Nearest => MinFilter::Nearest,
        F::Linear => MinFilter::Linear,
        F::NearestMipmapNearest => MinFilter::NearestMipmapNearest,
        F::LinearMipmapNearest => MinFilter::LinearMipmapNearest,
        F::NearestMipmapLinear => MinFilter::NearestMipmapLinear,
        F::LinearMipmapLinear => MinFilter::LinearMipmapLinear,
    }
}

fn mag_filter(f: format::MagFilter) -> MagFilter {
    match f {
        format::MagFilter::Nearest => MagFilter::Nearest,
        format::MagFilter::Linear => MagFilter::Linear,
    }
}

fn wrap(w: format::Wrap) -> Wrap {
    use format::Wrap as W;
    match w {
        W::Repeat => Wrap::Repeat,
        W::Clamp => Wrap::Clamp,
        W::ClampToEdge => Wrap::ClampToEdge,
        W::ClampToBorder => Wrap::ClampToBorder,
        W::MirroredRepeat => Wrap::MirroredRepeat,
    }
}
