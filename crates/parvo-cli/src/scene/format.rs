//! The scene file's shape, as serde reads it from TOML: every table and key
//! of `docs/scene-format.md`. Unknown keys are refused
//! (`deny_unknown_fields`), so a typo is an error with its place in the
//! file rather than a silently ignored setting.

use super::combine;
use serde::de::{self, Deserializer};
use serde::Deserialize;
use toml::Spanned;

/// A whole scene file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// Picture size and background.
    #[serde(default)]
    pub output: Output,
    /// The camera.
    pub camera: Camera,
    /// GL lighting: absent means GL_LIGHTING off.
    pub lighting: Option<Lighting>,
    /// The lights (GL_LIGHT0 ...), when `lighting` is given.
    #[serde(default, rename = "light")]
    pub lights: Vec<Spanned<Light>>,
    /// GL fog.
    pub fog: Option<Fog>,
    /// User clip planes in world coordinates, for every object.
    #[serde(default, rename = "clip_plane")]
    pub clip_planes: Vec<Spanned<ClipPlane>>,
    /// The objects, drawn in file order.
    #[serde(default, rename = "object")]
    pub objects: Vec<Spanned<Object>>,
    /// Keyframe animation.
    pub animation: Option<Animation>,
}

/// `[[clip_plane]]`: one user clip plane (glClipPlane) of the whole scene.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClipPlane {
    /// (a, b, c, d): points with a x + b y + c z + d ≥ 0 in world
    /// coordinates are kept.
    pub plane: [f64; 4],
}

/// `[output]`: the picture.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Output {
    /// Width and height in pixels (`--size` overrides).
    #[serde(default = "default_size")]
    pub size: [Side; 2],
    /// The clear colour (r, g, b), each in [0, 1].
    #[serde(default = "default_background")]
    pub background: [Unit; 3],
}

impl Default for Output {
    fn default() -> Output {
        Output {
            size: default_size(),
            background: default_background(),
        }
    }
}

fn default_size() -> [Side; 2] {
    [Side(320), Side(240)]
}

fn default_background() -> [Unit; 3] {
    [Unit(0.08), Unit(0.08), Unit(0.1)]
}

/// `[camera]`: gluLookAt and gluPerspective (or glFrustum / glOrtho).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Camera {
    /// The eye position.
    pub eye: [f64; 3],
    /// The point looked at.
    #[serde(default)]
    pub target: [f64; 3],
    /// The up direction.
    #[serde(default = "default_up")]
    pub up: [f64; 3],
    /// The vertical field of view in degrees (gluPerspective), used unless
    /// `frustum` or `ortho` is given.
    #[serde(default = "default_fov")]
    pub fov: Spanned<f64>,
    /// glFrustum's left, right, bottom, top at the near plane.
    pub frustum: Option<[f64; 4]>,
    /// glOrtho's left, right, bottom, top.
    pub ortho: Option<[f64; 4]>,
    /// The near plane distance.
    #[serde(default = "default_near")]
    pub near: Spanned<f64>,
    /// The far plane distance.
    #[serde(default = "default_far")]
    pub far: Spanned<f64>,
    /// GL_PERSPECTIVE_CORRECTION_HINT: true for GL_NICEST (perspective-
    /// correct), false for GL_FASTEST (affine).
    #[serde(default = "yes")]
    pub perspective_correct: bool,
}

fn default_up() -> [f64; 3] {
    [0.0, 1.0, 0.0]
}
fn default_fov() -> Spanned<f64> {
    Spanned::new(0..0, 45.0)
}
fn default_near() -> Spanned<f64> {
    Spanned::new(0..0, 0.1)
}
fn default_far() -> Spanned<f64> {
    Spanned::new(0..0, 100.0)
}
fn yes() -> bool {
    true
}

/// `[lighting]`: glLightModel and the per-pixel switch.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Lighting {
    /// GL_LIGHT_MODEL_AMBIENT.
    #[serde(default = "default_model_ambient")]
    pub ambient: [f32; 3],
    /// GL_LIGHT_MODEL_LOCAL_VIEWER.
    #[serde(default)]
    pub local_viewer: bool,
    /// GL_LIGHT_MODEL_TWO_SIDE.
    #[serde(default)]
    pub two_side: bool,
    /// GL_SEPARATE_SPECULAR_COLOR.
    #[serde(default)]
    pub separate_specular: bool,
    /// GL_PER_PIXEL_LIGHTING_PARVO.
    #[serde(default)]
    pub per_pixel: bool,
}

fn default_model_ambient() -> [f32; 3] {
    [0.2, 0.2, 0.2]
}

/// `[[light]]`: one glLight.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Light {
    /// Name for animation tracks (`light.NAME.position`).
    pub name: Option<String>,
    /// GL_POSITION in world coordinates (w = 0: a direction).
    pub position: [f32; 4],
    /// GL_AMBIENT.
    #[serde(default)]
    pub ambient: [f32; 3],
    /// GL_DIFFUSE.
    #[serde(default = "white")]
    pub diffuse: [f32; 3],
    /// GL_SPECULAR.
    #[serde(default = "white")]
    pub specular: [f32; 3],
    /// GL_SPOT_DIRECTION (world coordinates).
    pub spot_direction: Option<[f32; 3]>,
    /// GL_SPOT_CUTOFF in degrees (180: no spot).
    #[serde(default = "default_cutoff")]
    pub spot_cutoff: f32,
    /// GL_SPOT_EXPONENT.
    #[serde(default)]
    pub spot_exponent: f32,
    /// GL_CONSTANT/LINEAR/QUADRATIC_ATTENUATION.
    #[serde(default = "default_attenuation")]
    pub attenuation: [f32; 3],
    /// This light casts shadows through a shadow map (at most one light,
    /// positional).
    pub shadow: Option<Spanned<ShadowMap>>,
}

/// `shadow = { ... }` of a light: the two-pass shadow map's frustum.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShadowMap {
    /// The point the light's frustum looks at.
    #[serde(default)]
    pub target: [f64; 3],
    /// The frustum's field of view in degrees.
    #[serde(default = "default_shadow_fov")]
    pub fov: f64,
    /// Its near and far distances.
    #[serde(default = "default_shadow_range")]
    pub range: [f64; 2],
    /// The map's side in texels (at most the picture's smaller side).
    #[serde(default = "default_shadow_size")]
    pub size: Side,
    /// glPolygonOffset(factor, units) of the depth pass.
    #[serde(default = "default_shadow_offset")]
    pub offset: [f32; 2],
}

fn default_shadow_fov() -> f64 {
    60.0
}
fn default_shadow_range() -> [f64; 2] {
    [0.5, 50.0]
}
fn default_shadow_size() -> Side {
    Side(256)
}
fn default_shadow_offset() -> [f32; 2] {
    [3.0, 8.0]
}

fn white() -> [f32; 3] {
    [1.0, 1.0, 1.0]
}
fn default_cutoff() -> f32 {
    180.0
}
fn default_attenuation() -> [f32; 3] {
    [1.0, 0.0, 0.0]
}

/// `[fog]`: glFog.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fog {
    /// GL_FOG_MODE.
    #[serde(default)]
    pub mode: FogMode,
    /// GL_FOG_DENSITY (exp, exp2).
    #[serde(default = "one")]
    pub density: f32,
    /// GL_FOG_START (linear).
    #[serde(default)]
    pub start: f32,
    /// GL_FOG_END (linear).
    #[serde(default = "one")]
    pub end: f32,
    /// GL_FOG_COLOR (r, g, b).
    #[serde(default)]
    pub color: [f32; 3],
}

fn one() -> f32 {
    1.0
}

/// GL_FOG_MODE.
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum FogMode {
    /// GL_LINEAR.
    Linear,
    /// GL_EXP.
    #[default]
    Exp,
    /// GL_EXP2.
    Exp2,
}

/// `[[object]]`: one shape or mesh with its transform, material and units.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Object {
    /// Name for animation tracks (`object.NAME.translate`).
    pub name: Option<String>,
    /// A built-in shape; exactly one of `shape` and `mesh`.
    pub shape: Option<Shape>,
    /// An OBJ file (its MTL beside it), relative to the scene file.
    pub mesh: Option<Spanned<String>>,
    /// The shape's size: a cube's half side, a sphere's or cylinder's
    /// radius, a plane's half side, a torus' ring radius.
    #[serde(default = "default_extent")]
    pub size: Positive,
    /// A torus' tube radius, a cylinder's height.
    #[serde(default = "default_extent2")]
    pub size2: Positive,
    /// Tessellation (slices, stacks / rings, sides / subdivisions).
    #[serde(default = "default_segments")]
    pub segments: [Segments; 2],
    /// glTranslate.
    #[serde(default)]
    pub translate: [f32; 3],
    /// glRotate: angle in degrees, then the axis.
    #[serde(default = "default_rotate")]
    pub rotate: [f32; 4],
    /// glScale.
    #[serde(default = "one3")]
    pub scale: [f32; 3],
    /// glColor (r, g, b, a): the vertex colour, and the material's ambient
    /// and diffuse under lighting unless `material` says otherwise.
    #[serde(default = "white4")]
    pub color: [f32; 4],
    /// glMaterial (front and back).
    pub material: Option<Material>,
    /// glPolygonMode(GL_FRONT_AND_BACK, GL_LINE).
    #[serde(default)]
    pub wireframe: bool,
    /// A stencil mirror (a `plane`): the other objects are drawn reflected
    /// through it where it covers the picture, before it is drawn.
    #[serde(default)]
    pub mirror: bool,
    /// GL_CULL_FACE (back faces).
    #[serde(default)]
    pub cull: bool,
    /// Blending: `alpha` (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) or `add`
    /// (GL_ONE, GL_ONE).
    pub blend: Option<BlendMode>,
    /// User clip planes in the object's own coordinates (given under its
    /// transform), after the scene's.
    pub clip_planes: Option<Spanned<Vec<[f64; 4]>>>,
    /// The texture units, 0 first.
    #[serde(default, rename = "texture")]
    pub textures: Vec<Spanned<TextureUnit>>,
}

fn default_extent() -> Positive {
    Positive(1.0)
}
fn default_extent2() -> Positive {
    Positive(0.35)
}
fn default_segments() -> [Segments; 2] {
    [Segments(32), Segments(16)]
}
fn default_rotate() -> [f32; 4] {
    [0.0, 0.0, 1.0, 0.0]
}
fn one3() -> [f32; 3] {
    [1.0, 1.0, 1.0]
}
fn white4() -> [f32; 4] {
    [1.0, 1.0, 1.0, 1.0]
}

/// The built-in shapes.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Shape {
    /// A cube of half side `size`.
    Cube,
    /// A sphere of radius `size`.
    Sphere,
    /// The square y = 0, |x|, |z| ≤ `size`, facing +y.
    Plane,
    /// A torus around z: ring radius `size`, tube radius `size2`.
    Torus,
    /// A capped cylinder along y: radius `size`, height `size2`.
    Cylinder,
    /// The Utah teapot, `size` · 2 wide, standing on y = 0 (spout +x).
    Teapot,
}

/// Blending presets.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum BlendMode {
    /// GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA.
    Alpha,
    /// GL_ONE, GL_ONE.
    Add,
}

/// `material`: glMaterial.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    /// GL_AMBIENT (defaults to the object's colour).
    pub ambient: Option<[f32; 3]>,
    /// GL_DIFFUSE (defaults to the object's colour).
    pub diffuse: Option<[f32; 3]>,
    /// GL_SPECULAR.
    #[serde(default)]
    pub specular: [f32; 3],
    /// GL_EMISSION.
    #[serde(default)]
    pub emission: [f32; 3],
    /// GL_SHININESS in [0, 128].
    #[serde(default)]
    pub shininess: f32,
}

/// `[[object.texture]]`: one texture unit's complete state.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TextureUnit {
    /// A PNG or JPEG file, relative to the scene file.
    pub image: Option<Spanned<String>>,
    /// A procedural image instead of a file.
    pub procedural: Option<Procedural>,
    /// A cube map of six square PNG/JPEG faces of one size, in the order
    /// +X, −X, +Y, −Y, +Z, −Z (GL_TEXTURE_CUBE_MAP on this unit).
    pub cube_faces: Option<Spanned<Vec<String>>>,
    /// A procedural cube map instead of files.
    pub cube_map: Option<ProceduralCube>,
    /// A cube map captured from the scene itself each frame.
    pub environment: Option<Spanned<Environment>>,
    /// A procedural solid texture (GL_TEXTURE_3D on this unit).
    pub volume: Option<ProceduralVolume>,
    /// The volume's side in texels (1 ..= 256, GL_MAX_3D_TEXTURE_SIZE).
    #[serde(default = "default_volume_size")]
    pub volume_size: Spanned<Side>,
    /// A procedural row (GL_TEXTURE_1D on this unit), `procedural_size`
    /// texels long.
    pub row: Option<ProceduralRow>,
    /// The procedural image's side in texels.
    #[serde(default = "default_procedural_size")]
    pub procedural_size: Side,
    /// GL_TEXTURE_MIN_FILTER.
    #[serde(default)]
    pub min_filter: MinFilter,
    /// GL_TEXTURE_MAG_FILTER.
    #[serde(default)]
    pub mag_filter: MagFilter,
    /// GL_TEXTURE_WRAP_S and _T.
    #[serde(default)]
    pub wrap: Wrap,
    /// GL_TEXTURE_WRAP_S, overriding `wrap`.
    pub wrap_s: Option<Wrap>,
    /// GL_TEXTURE_WRAP_T, overriding `wrap`.
    pub wrap_t: Option<Wrap>,
    /// GL_TEXTURE_WRAP_R (a volume's third axis), overriding `wrap`.
    pub wrap_r: Option<Wrap>,
    /// GL_TEXTURE_BORDER_COLOR.
    #[serde(default)]
    pub border_color: [f32; 4],
    /// GL_TEXTURE_MAX_ANISOTROPY_EXT (≥ 1).
    #[serde(default = "one")]
    pub anisotropy: f32,
    /// GL_TEXTURE_AREA_FILTER_PARVO.
    #[serde(default)]
    pub area_filter: AreaFilter,
    /// GL_TEXTURE_LOD_BIAS.
    #[serde(default)]
    pub lod_bias: f32,
    /// Build the pyramid averaging in linear light (sRGB content).
    #[serde(default)]
    pub srgb: bool,
    /// Tint each mip level its own colour (level 0 red, 1 orange, ...).
    #[serde(default)]
    pub tint_levels: bool,
    /// GL_TEXTURE_ENV_MODE.
    #[serde(default)]
    pub env: EnvMode,
    /// GL_TEXTURE_ENV_COLOR.
    #[serde(default)]
    pub env_color: [f32; 4],
    /// GL_COMBINE_RGB when `env = "combine"` (GL's GL_MODULATE if not
    /// given).
    pub combine_rgb: Option<combine::RgbFunction>,
    /// GL_COMBINE_ALPHA when `env = "combine"`.
    pub combine_alpha: Option<combine::AlphaFunction>,
    /// GL_SOURCE0_RGB .. GL_SOURCE2_RGB (1 to 3 of them).
    pub source_rgb: Option<combine::Args<combine::Source>>,
    /// GL_OPERAND0_RGB .. GL_OPERAND2_RGB.
    pub operand_rgb: Option<combine::Args<combine::RgbOperandName>>,
    /// GL_SOURCE0_ALPHA .. GL_SOURCE2_ALPHA.
    pub source_alpha: Option<combine::Args<combine::Source>>,
    /// GL_OPERAND0_ALPHA .. GL_OPERAND2_ALPHA.
    pub operand_alpha: Option<combine::Args<combine::AlphaOperandName>>,
    /// GL_RGB_SCALE: 1, 2 or 4.
    pub rgb_scale: Option<combine::Scale>,
    /// GL_ALPHA_SCALE: 1, 2 or 4.
    pub alpha_scale: Option<combine::Scale>,
    /// GL_BUMP_SCALE_PARVO when `env = "bump"`.
    #[serde(default = "one")]
    pub bump_scale: f32,
    /// `height` (Blinn) or `normal` (tangent-space normal map) for a bump unit.
    #[serde(default)]
    pub bump_map: BumpMap,
    /// glTexGen for s and t (and r, q for `eye_linear`/`object_linear`).
    pub texgen: Option<TexGen>,
    /// The texgen planes for s, t, r, q (object or eye linear).
    pub texgen_planes: Option<[[f32; 4]; 4]>,
    /// The TEXTURE matrix: glTranslate, glRotate (degrees about z), glScale.
    #[serde(default)]
    pub matrix: TextureMatrix,
    /// A slide projector: the image projected from a point (eye-linear
    /// texgen of world coordinates, the projector's T(½) S(½) P V on the
    /// TEXTURE matrix); replaces `texgen` and `matrix`.
    pub projector: Option<Projector>,
}

/// `environment = { ... }` of a texture unit: a cube map rendered from
/// the scene around a point (six 90° views copied into the faces by
/// glCopyTexSubImage2D), for a reflective object.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Environment {
    /// Must be `true`: the faces are captured from the scene.
    pub capture: bool,
    /// Each face's side in texels (at most the picture's smaller side).
    #[serde(default = "default_environment_size")]
    pub size: Side,
    /// Where the faces are seen from (world coordinates); the object's
    /// `translate` when not given.
    pub center: Option<[f64; 3]>,
}

fn default_environment_size() -> Side {
    Side(64)
}

/// `projector = { ... }` of a texture unit.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Projector {
    /// Where the projector stands (world coordinates).
    pub position: [f64; 3],
    /// What it points at.
    #[serde(default)]
    pub target: [f64; 3],
    /// Its vertical field of view in degrees.
    #[serde(default = "default_shadow_fov")]
    pub fov: f64,
    /// Its width over its height.
    #[serde(default = "one_f64")]
    pub aspect: f64,
}

fn one_f64() -> f64 {
    1.0
}

fn default_volume_size() -> Spanned<Side> {
    Spanned::new(0..0, Side(32))
}

/// The procedural solid textures.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum ProceduralVolume {
    /// The gallery's wood: rings around the volume's y axis.
    Wood,
    /// The gallery's marble: veins along a slanted plane.
    Marble,
    /// An 8 x 8 x 8 checkerboard of red and white cells.
    Checker3d,
}

/// The procedural 1D textures.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum ProceduralRow {
    /// A hue ramp, red through green and blue back to red.
    Rainbow,
    /// A dark line at the row's start on cream: contour lines under
    /// linear texgen with a repeating wrap.
    Contours,
}

fn default_procedural_size() -> Side {
    Side(256)
}

/// The procedural images (the gallery's).
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Procedural {
    /// An 8x8 black-and-white checkerboard.
    Checker,
    /// The gradient test card with orientation markers.
    TestCard,
    /// A page of fine text.
    Text,
    /// Brick courses.
    Bricks,
    /// Stripes.
    Stripes,
    /// A sphere-map environment.
    SphereMap,
    /// A soft light map.
    LightMap,
    /// A spotlight pattern.
    Spotlight,
    /// The orange's dimples as a height map (for `env = "bump"`).
    Dimples,
    /// Orange peel's colour (tiles with `dimples` of the same size).
    OrangePeel,
    /// The bricks' heights (a height map matching `bricks`).
    BrickHeights,
    /// A slide for the projector.
    Slide,
}

/// The procedural cube maps.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum ProceduralCube {
    /// The gallery's sky with a sun over a checkered ground.
    Sky,
}

/// GL_TEXTURE_MIN_FILTER values.
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum MinFilter {
    /// GL_NEAREST.
    Nearest,
    /// GL_LINEAR.
    Linear,
    /// GL_NEAREST_MIPMAP_NEAREST.
    NearestMipmapNearest,
    /// GL_LINEAR_MIPMAP_NEAREST.
    LinearMipmapNearest,
    /// GL_NEAREST_MIPMAP_LINEAR.
    NearestMipmapLinear,
    /// GL_LINEAR_MIPMAP_LINEAR (trilinear).
    #[default]
    LinearMipmapLinear,
}

/// GL_TEXTURE_MAG_FILTER values.
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum MagFilter {
    /// GL_NEAREST.
    Nearest,
    /// GL_LINEAR.
    #[default]
    Linear,
}

/// GL_TEXTURE_WRAP values.
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Wrap {
    /// GL_REPEAT.
    #[default]
    Repeat,
    /// GL_CLAMP.
    Clamp,
    /// GL_CLAMP_TO_EDGE.
    ClampToEdge,
    /// GL_CLAMP_TO_BORDER.
    ClampToBorder,
    /// GL_MIRRORED_REPEAT.
    MirroredRepeat,
}

/// GL_TEXTURE_AREA_FILTER_PARVO values.
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum AreaFilter {
    /// GL_NONE.
    #[default]
    None,
    /// GL_EWA_PARVO.
    Ewa,
}

/// GL_TEXTURE_ENV_MODE values.
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum EnvMode {
    /// GL_REPLACE.
    Replace,
    /// GL_MODULATE.
    #[default]
    Modulate,
    /// GL_DECAL.
    Decal,
    /// GL_BLEND.
    Blend,
    /// GL_ADD.
    Add,
    /// GL_COMBINE (with `combine_rgb`, `source_rgb`, ...).
    Combine,
    /// GL_BUMP_PARVO.
    Bump,
}

/// GL_BUMP_MAP_PARVO values.
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum BumpMap {
    /// A height map (Blinn).
    #[default]
    Height,
    /// A tangent-space normal map.
    Normal,
}

/// glTexGen modes.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum TexGen {
    /// GL_OBJECT_LINEAR.
    ObjectLinear,
    /// GL_EYE_LINEAR (planes given in world coordinates).
    EyeLinear,
    /// GL_SPHERE_MAP.
    SphereMap,
    /// GL_REFLECTION_MAP.
    ReflectionMap,
    /// GL_NORMAL_MAP.
    NormalMap,
}

/// The TEXTURE matrix of a unit.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TextureMatrix {
    /// glTranslate (s, t).
    #[serde(default)]
    pub translate: [f32; 2],
    /// glRotate in degrees about the r axis.
    #[serde(default)]
    pub rotate: f32,
    /// glScale (s, t).
    #[serde(default = "one2")]
    pub scale: [f32; 2],
}

impl Default for TextureMatrix {
    fn default() -> TextureMatrix {
        TextureMatrix {
            translate: [0.0; 2],
            rotate: 0.0,
            scale: one2(),
        }
    }
}

fn one2() -> [f32; 2] {
    [1.0, 1.0]
}

/// `[animation]`: keyframe tracks over time.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Animation {
    /// Frames per second: frame n is at time n / fps.
    #[serde(default = "default_fps")]
    pub fps: Positive,
    /// The number of frames of the whole sequence (for GIF loops and
    /// `--frames` defaults).
    pub frames: Segments,
    /// The tracks.
    #[serde(default, rename = "track")]
    pub tracks: Vec<Spanned<Track>>,
}

fn default_fps() -> Positive {
    Positive(24.0)
}

/// `[[animation.track]]`: one animated property.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Track {
    /// What moves: `camera.eye`, `camera.target`, `light.NAME.position`,
    /// `object.NAME.translate`, `object.NAME.rotate`, `object.NAME.scale`,
    /// `object.NAME.color`, `object.NAME.texture.N.translate` or `.rotate`.
    pub property: String,
    /// Key times in seconds, increasing.
    pub times: Vec<f64>,
    /// One value per key time, of the property's length.
    pub values: Vec<Vec<f64>>,
}

/// A size in pixels or texels: 1 ..= parvo's maximum (16384).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Side(pub u32);

impl<'de> Deserialize<'de> for Side {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Side, D::Error> {
        let v = i64::deserialize(d)?;
        let max = parvo::MAX_TEXTURE_SIZE as i64;
        if !(1..=max).contains(&v) {
            return Err(de::Error::custom(format!(
                "expected a size from 1 to {max}, found {v}"
            )));
        }
        Ok(Side(v as u32))
    }
}

/// A strictly positive finite number.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Positive(pub f32);

impl<'de> Deserialize<'de> for Positive {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Positive, D::Error> {
        let v = f64::deserialize(d)?;
        if !(v.is_finite() && v > 0.0) {
            return Err(de::Error::custom(format!(
                "expected a positive number, found {v}"
            )));
        }
        Ok(Positive(v as f32))
    }
}

/// A count of segments or frames: 1 ..= 4096.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Segments(pub u32);

impl<'de> Deserialize<'de> for Segments {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Segments, D::Error> {
        let v = i64::deserialize(d)?;
        if !(1..=4096).contains(&v) {
            return Err(de::Error::custom(format!(
                "expected a count from 1 to 4096, found {v}"
            )));
        }
        Ok(Segments(v as u32))
    }
}

/// A colour channel in [0, 1].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit(pub f32);

impl<'de> Deserialize<'de> for Unit {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Unit, D::Error> {
        let v = f64::deserialize(d)?;
        if !(0.0..=1.0).contains(&v) {
            return Err(de::Error::custom(format!(
                "expected a number from 0 to 1, found {v}"
            )));
        }
        Ok(Unit(v as f32))
    }
}

impl Object {
    /// An object with every key at its default (no shape, no units).
    pub fn empty() -> Object {
        toml::from_str("").expect("every key of an object has a default")
    }
}

impl TextureUnit {
    /// The unit's combiner keys.
    pub fn combine_keys(&self) -> combine::CombineKeys<'_> {
        combine::CombineKeys {
            rgb: self.combine_rgb,
            alpha: self.combine_alpha,
            source_rgb: self.source_rgb.as_ref(),
            operand_rgb: self.operand_rgb.as_ref(),
            source_alpha: self.source_alpha.as_ref(),
            operand_alpha: self.operand_alpha.as_ref(),
            rgb_scale: self.rgb_scale,
            alpha_scale: self.alpha_scale,
        }
    }

    /// A unit with every key at its default, as an MTL's map_Kd gets.
    pub fn default_for_mtl() -> TextureUnit {
        toml::from_str("").expect("every key of a texture unit has a default")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn objects_and_units_have_defaults_for_every_key() {
        assert_eq!(Object::empty().textures.len(), 0);
        assert_eq!(TextureUnit::default_for_mtl().env, EnvMode::Modulate);
    }
}
