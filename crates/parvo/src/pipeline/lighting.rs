//! Fixed-function lighting (GL 1.5 §2.14): lights, materials, the light
//! model and colour material; the lighting equation, evaluated per vertex
//! in the vertex stage or — with the parvo extension
//! GL_PER_PIXEL_LIGHTING_PARVO — per pixel in the fragment stage; the
//! choice of a two-sided primitive's colours by its facing; and the colour
//! sum that adds a separate specular colour after texturing (§3.9).
//!
//! # The equation
//!
//! For a vertex at eye position V with eye-space normal n, GL 1.5 §2.14.1
//! gives its colour as
//!
//! ```text
//! c = e_cm + a_cm·a_cs
//!   + Σ_i att_i · spot_i · ( a_cm·a_cli + (n ⊙ VP_i) d_cm·d_cli
//!                            + f_i (n ⊙ ĥ_i)^s_rm s_cm·s_cli )
//! ```
//!
//! over the enabled lights i, where u ⊙ v = max(u·v, 0); VP_i is the unit
//! vector from V to the light's position P_i (P_i's direction when its w
//! is 0); att_i = 1 / (k0 + k1‖VP_i‖ + k2‖VP_i‖²) for a positional light, 1
//! for a directional one; spot_i = (−VP_i ⊙ ŝ_i)^s_rl inside the cone
//! (−VP_i·ŝ_i ≥ cos c_rl), 0 outside, 1 when the cutoff c_rl is 180;
//! ĥ_i is VP_i + (0, 0, 1) (infinite viewer) or VP_i + VP_e (local
//! viewer, VP_e the unit vector from V to the eye), normalized; f_i = 1
//! when n·VP_i > 0, else 0. The alpha is the diffuse material's. Every
//! component is then clamped to [0, 1] (§2.14.6; NaN becomes 0). With
//! GL_SEPARATE_SPECULAR_COLOR the specular terms form a secondary colour
//! instead, added to the textured colour by the colour sum.
//!
//! # Resolved per draw
//!
//! `ResolvedLighting` holds what a draw's lights and materials make
//! constant: the enabled lights in order, positional lights' P/w,
//! directional lights' unit VP and (for the infinite viewer) ĥ, the spot
//! cones' unit directions and cosines, the products a_cm·a_cli, d_cm·d_cli,
//! s_cm·s_cli and e_cm + a_cm·a_cs per face, and which material components
//! colour material takes from the vertex colour instead. `light_normal`
//! is the equation over N lanes; the vertex stage runs it with N = 1, the
//! fragment stage with N = 16, so a pixel at a vertex gets the vertex's
//! colour up to the interpolation of its inputs (the same operations in
//! the same order, never a fused multiply-add).

use super::state::{DrawState, FrontFace, NormalMode, ShadeModel};
use super::vertex::{slot, VaryingLayout};
use crate::cpu::Isa;
use crate::raster::{group, group_mut, Bits, Facing, BLOCK_PIXELS, GROUP, LIGHTING_VARYINGS};

/// The number of lights (GL_MAX_LIGHTS).
pub const MAX_LIGHTS: usize = 8;

/// One light source's parameters (glLight), as GL stores them: the
/// position and the spot direction in eye space (transformed by the
/// modelview matrix in force when they were given).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Light {
    /// GL_AMBIENT (a_cli).
    pub ambient: [f32; 4],
    /// GL_DIFFUSE (d_cli).
    pub diffuse: [f32; 4],
    /// GL_SPECULAR (s_cli).
    pub specular: [f32; 4],
    /// GL_POSITION (P_pli), eye space; w = 0 for a directional light.
    pub position: [f32; 4],
    /// GL_SPOT_DIRECTION (s_dli), eye space (need not be unit length).
    pub spot_direction: [f32; 3],
    /// GL_SPOT_EXPONENT (s_rli), in [0, 128].
    pub spot_exponent: f32,
    /// GL_SPOT_CUTOFF (c_rli) in degrees: [0, 90], or 180 for no cone.
    pub spot_cutoff: f32,
    /// GL_CONSTANT_ATTENUATION (k0i).
    pub constant_attenuation: f32,
    /// GL_LINEAR_ATTENUATION (k1i).
    pub linear_attenuation: f32,
    /// GL_QUADRATIC_ATTENUATION (k2i).
    pub quadratic_attenuation: f32,
}

impl Light {
    /// Light `index`'s initial parameters (GL 1.5 table 2.10): black
    /// ambient; diffuse and specular white for light 0, black for the
    /// others; at (0, 0, 1, 0), a directional light along −z; spot
    /// direction (0, 0, −1), exponent 0, cutoff 180; attenuation (1, 0, 0).
    pub fn initial(index: usize) -> Light {
        let colour = if index == 0 {
            [1.0; 4]
        } else {
            [0.0, 0.0, 0.0, 1.0]
        };
        Light {
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: colour,
            specular: colour,
            position: [0.0, 0.0, 1.0, 0.0],
            spot_direction: [0.0, 0.0, -1.0],
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            constant_attenuation: 1.0,
            linear_attenuation: 0.0,
            quadratic_attenuation: 0.0,
        }
    }
}

/// One face's material (glMaterial).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// GL_AMBIENT (a_cm).
    pub ambient: [f32; 4],
    /// GL_DIFFUSE (d_cm); its alpha is the lit colour's.
    pub diffuse: [f32; 4],
    /// GL_SPECULAR (s_cm).
    pub specular: [f32; 4],
    /// GL_EMISSION (e_cm).
    pub emission: [f32; 4],
    /// GL_SHININESS (s_rm), in [0, 128].
    pub shininess: f32,
}

impl Default for Material {
    /// GL 1.5 table 2.10: ambient (0.2, 0.2, 0.2, 1), diffuse
    /// (0.8, 0.8, 0.8, 1), specular and emission (0, 0, 0, 1), shininess 0.
    fn default() -> Material {
        Material {
            ambient: [0.2, 0.2, 0.2, 1.0],
            diffuse: [0.8, 0.8, 0.8, 1.0],
            specular: [0.0, 0.0, 0.0, 1.0],
            emission: [0.0, 0.0, 0.0, 1.0],
            shininess: 0.0,
        }
    }
}

/// GL_LIGHT_MODEL_COLOR_CONTROL.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum ColorControl {
    /// GL_SINGLE_COLOR (the initial value): the specular terms are part of
    /// the primary colour.
    #[default]
    SingleColor,
    /// GL_SEPARATE_SPECULAR_COLOR: they form a secondary colour, added
    /// after texturing (GL 1.5 §3.9).
    SeparateSpecularColor,
}

/// The light model (glLightModel).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightModel {
    /// GL_LIGHT_MODEL_AMBIENT (a_cs), initially (0.2, 0.2, 0.2, 1).
    pub ambient: [f32; 4],
    /// GL_LIGHT_MODEL_LOCAL_VIEWER (v_bs): ĥ from the direction to the eye
    /// rather than (0, 0, 1).
    pub local_viewer: bool,
    /// GL_LIGHT_MODEL_TWO_SIDE (t_bs): back faces lit with the back
    /// material and the negated normal.
    pub two_side: bool,
    /// GL_LIGHT_MODEL_COLOR_CONTROL.
    pub color_control: ColorControl,
}

impl Default for LightModel {
    fn default() -> LightModel {
        LightModel {
            ambient: [0.2, 0.2, 0.2, 1.0],
            local_viewer: false,
            two_side: false,
            color_control: ColorControl::SingleColor,
        }
    }
}

/// The faces glMaterial and glColorMaterial name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Face {
    /// GL_FRONT.
    Front,
    /// GL_BACK.
    Back,
    /// GL_FRONT_AND_BACK (glColorMaterial's initial face).
    #[default]
    FrontAndBack,
}

impl Face {
    /// Whether the front material is named.
    pub fn front(self) -> bool {
        self != Face::Back
    }

    /// Whether the back material is named.
    pub fn back(self) -> bool {
        self != Face::Front
    }
}

/// Which material components track the current colour (glColorMaterial's
/// `mode`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum ColorMaterialMode {
    /// GL_EMISSION.
    Emission,
    /// GL_AMBIENT.
    Ambient,
    /// GL_DIFFUSE.
    Diffuse,
    /// GL_SPECULAR.
    Specular,
    /// GL_AMBIENT_AND_DIFFUSE (the initial value).
    #[default]
    AmbientAndDiffuse,
}

/// glColorMaterial: which components of which faces' materials are the
/// vertex colour while GL_COLOR_MATERIAL is enabled.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct ColorMaterial {
    /// The faces (initially GL_FRONT_AND_BACK).
    pub face: Face,
    /// The components (initially GL_AMBIENT_AND_DIFFUSE).
    pub mode: ColorMaterialMode,
}

impl ColorMaterial {
    /// Which components of the front (`front`) or back material track the
    /// colour: emission, ambient, diffuse, specular.
    pub fn tracks(&self, front: bool) -> [bool; 4] {
        let t = Tracks::of(Some(*self), front);
        [t.emission, t.ambient, t.diffuse, t.specular]
    }

    /// `material` with the tracked components of face `front` (or the
    /// back) replaced by `color`.
    pub fn apply(&self, front: bool, material: &mut Material, color: [f32; 4]) {
        let t = Tracks::of(Some(*self), front);
        if t.emission {
            material.emission = color;
        }
        if t.ambient {
            material.ambient = color;
        }
        if t.diffuse {
            material.diffuse = color;
        }
        if t.specular {
            material.specular = color;
        }
    }
}

/// A material change between the vertices of a draw (glMaterial between
/// glBegin and glEnd): the draw's vertices from `first_vertex` on (until
/// the next change) are lit with these materials.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MaterialChange {
    /// The first vertex (index into the draw's vertices) the change
    /// applies to.
    pub first_vertex: u32,
    /// The front material from there on.
    pub front: Material,
    /// The back material from there on.
    pub back: Material,
}

/// A draw's lighting: [`DrawState::lighting`] when GL_LIGHTING is on.
#[derive(Debug, Clone, PartialEq)]
pub struct Lighting {
    /// Each light, `None` where GL_LIGHTi is disabled.
    pub lights: [Option<Light>; MAX_LIGHTS],
    /// The front material.
    pub front: Material,
    /// The back material (used with two-sided lighting).
    pub back: Material,
    /// The light model.
    pub model: LightModel,
    /// glColorMaterial when GL_COLOR_MATERIAL is enabled.
    pub color_material: Option<ColorMaterial>,
    /// GL_PER_PIXEL_LIGHTING_PARVO: the equation evaluated at every pixel
    /// from the interpolated normal and eye position (see
    /// [`Lighting::per_pixel_in`] for when a draw honours it).
    pub per_pixel: bool,
    /// Material changes between the draw's vertices, in vertex order
    /// (before the first, `front` and `back` apply).
    pub material_changes: Vec<MaterialChange>,
}

impl Default for Lighting {
    /// GL's initial lighting state with GL_LIGHTING on: no light enabled,
    /// the initial materials and light model, colour material off.
    fn default() -> Lighting {
        Lighting {
            lights: [None; MAX_LIGHTS],
            front: Material::default(),
            back: Material::default(),
            model: LightModel::default(),
            color_material: None,
            per_pixel: false,
            material_changes: Vec::new(),
        }
    }
}

impl Lighting {
    /// Whether a draw with `state` lights per pixel: GL_PER_PIXEL_LIGHTING_PARVO
    /// is on or a bump unit is enabled (GL_BUMP_PARVO implies it), shading
    /// is smooth (flat shading takes the provoking vertex's colour, which
    /// is lit per vertex) and the material does not change between the
    /// draw's vertices (the fragment stage lights every pixel with one
    /// material). Otherwise the draw lights per vertex.
    pub fn per_pixel_in(&self, state: &DrawState) -> bool {
        (self.per_pixel || super::bump::bump_unit(state).is_some())
            && state.shade_model == ShadeModel::Smooth
            && self.material_changes.is_empty()
    }

    /// Whether the specular terms form a secondary colour.
    pub fn separate_specular(&self) -> bool {
        self.model.color_control == ColorControl::SeparateSpecularColor
    }
}

/// What lighting adds to a draw's varyings ([`VaryingLayout::with_lighting`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct LitVaryings {
    /// A secondary colour (r, g, b): per-vertex lighting with
    /// GL_SEPARATE_SPECULAR_COLOR.
    pub secondary: bool,
    /// The back face's colours (primary, then secondary with
    /// `secondary`), stored with each vertex and chosen at assembly:
    /// per-vertex two-sided lighting. Not interpolated.
    pub back: bool,
    /// Per-pixel lighting: the eye-space normal (3) and position (3).
    pub per_pixel: bool,
    /// With `per_pixel`: the normal's length too (1), when the draw does
    /// not normalize normals.
    pub normal_length: bool,
    /// With `per_pixel`: the eye-space tangent and its handedness (4),
    /// for a bump unit.
    pub tangent: bool,
}

impl LitVaryings {
    /// The varyings a draw with `state` needs for its lighting.
    pub fn of(state: &DrawState) -> LitVaryings {
        let Some(l) = &state.lighting else {
            // GL 1.5 §3.9: without lighting, GL_COLOR_SUM adds the
            // vertices' secondary colour (glSecondaryColor).
            return LitVaryings {
                secondary: state.color_sum,
                ..LitVaryings::default()
            };
        };
        if l.per_pixel_in(state) {
            LitVaryings {
                per_pixel: true,
                normal_length: state.normal_mode != NormalMode::Normalize,
                tangent: super::bump::bump_unit(state).is_some(),
                ..LitVaryings::default()
            }
        } else {
            LitVaryings {
                secondary: l.separate_specular(),
                back: l.model.two_side,
                ..LitVaryings::default()
            }
        }
    }

    /// How many varyings they take after the texture coordinates.
    pub const fn count(&self) -> usize {
        let secondary = if self.secondary { 3 } else { 0 };
        let back = if self.back { 4 + secondary } else { 0 };
        let pixel = if self.per_pixel {
            6 + self.normal_length as usize + 4 * self.tangent as usize
        } else {
            0
        };
        secondary + back + pixel
    }
}

// The widest layouts fit the varyings the rasterizer keeps for lighting:
// per vertex, a secondary colour and the back face's primary and secondary
// colours; per pixel, the normal, the position, the normal's length and a
// bump unit's tangent.
const _: () = assert!(
    LitVaryings {
        secondary: true,
        back: true,
        per_pixel: false,
        normal_length: false,
        tangent: false,
    }
    .count()
        <= LIGHTING_VARYINGS
);
const _: () = assert!(
    LitVaryings {
        secondary: false,
        back: false,
        per_pixel: true,
        normal_length: true,
        tangent: true,
    }
    .count()
        <= LIGHTING_VARYINGS
);

/// Which material components a face takes from the vertex colour.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
struct Tracks {
    emission: bool,
    ambient: bool,
    diffuse: bool,
    specular: bool,
}

impl Tracks {
    fn of(cm: Option<ColorMaterial>, front: bool) -> Tracks {
        let Some(cm) = cm else {
            return Tracks::default();
        };
        let on = if front {
            cm.face.front()
        } else {
            cm.face.back()
        };
        if !on {
            return Tracks::default();
        }
        use ColorMaterialMode::*;
        Tracks {
            emission: cm.mode == Emission,
            ambient: matches!(cm.mode, Ambient | AmbientAndDiffuse),
            diffuse: matches!(cm.mode, Diffuse | AmbientAndDiffuse),
            specular: cm.mode == Specular,
        }
    }
}

/// A spot light's cone, resolved.
#[derive(Debug, Clone, Copy, Default)]
struct Spot {
    /// ŝ: the unit spot direction (zero if it was zero).
    direction: [f32; 3],
    /// cos c_rl.
    cos_cutoff: f32,
    /// s_rl.
    exponent: f32,
}

/// An enabled light, resolved for a draw.
#[derive(Debug, Clone, Copy, Default)]
struct LightConsts {
    /// w ≠ 0.
    positional: bool,
    /// A positional light's P/w.
    position: [f32; 3],
    /// A directional light's VP: its unit direction.
    direction: [f32; 3],
    /// A directional light's ĥ for the infinite viewer.
    half: [f32; 3],
    /// (k0, k1, k2), `None` for a directional light or (1, 0, 0).
    attenuation: Option<[f32; 3]>,
    /// The cone, `None` for a cutoff of 180.
    spot: Option<Spot>,
    /// a_cli, d_cli, s_cli (r, g, b), for the components colour material
    /// takes from the vertex colour.
    colors: [[f32; 3]; 3],
}

/// One face's material, resolved for a draw and its lights.
#[derive(Debug, Clone, Copy)]
pub(crate) struct FaceConsts {
    emission: [f32; 3],
    ambient: [f32; 3],
    /// d_cm's alpha.
    alpha: f32,
    shininess: f32,
    /// e_cm + a_cm·a_cs.
    scene: [f32; 3],
    /// Per enabled light (in order): a_cm·a_cli, d_cm·d_cli, s_cm·s_cli.
    products: [[[f32; 3]; 3]; MAX_LIGHTS],
    /// Every specular product is zero and the specular is not tracked:
    /// the specular terms are skipped.
    no_specular: bool,
    tracks: Tracks,
}

/// A draw's lighting, resolved when it starts (see the module's doc).
#[derive(Debug, Clone)]
pub(crate) struct ResolvedLighting {
    lights: [LightConsts; MAX_LIGHTS],
    count: usize,
    model_ambient: [f32; 3],
    local_viewer: bool,
    separate: bool,
    two_side: bool,
    /// Front, back.
    faces: [FaceConsts; 2],
    /// Material changes between the vertices: (first vertex, faces).
    runs: Vec<(u32, [FaceConsts; 2])>,
}

/// `v` scaled to unit length, or zero if its length is zero (or not a
/// number): lighting never divides by zero.
#[inline(always)]
fn unit(v: [f32; 3]) -> [f32; 3] {
    let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let inv = if len > 0.0 { 1.0 / len } else { 0.0 };
    [v[0] * inv, v[1] * inv, v[2] * inv]
}

/// Clamps to [0, 1], NaN to 0 (`f32::max` takes the number).
#[inline(always)]
// Not `clamp`, which keeps NaN.
#[allow(clippy::manual_clamp)]
fn clamp01(x: f32) -> f32 {
    x.max(0.0).min(1.0)
}

fn rgb(c: [f32; 4]) -> [f32; 3] {
    [c[0], c[1], c[2]]
}

fn mul3(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [a[0] * b[0], a[1] * b[1], a[2] * b[2]]
}

impl FaceConsts {
    fn new(
        m: &Material,
        lights: &[LightConsts],
        model_ambient: [f32; 3],
        tracks: Tracks,
    ) -> FaceConsts {
        let (emission, ambient) = (rgb(m.emission), rgb(m.ambient));
        let mut products = [[[0.0; 3]; 3]; MAX_LIGHTS];
        for (p, l) in products.iter_mut().zip(lights) {
            *p = [
                mul3(ambient, l.colors[0]),
                mul3(rgb(m.diffuse), l.colors[1]),
                mul3(rgb(m.specular), l.colors[2]),
            ];
        }
        let scene = [
            emission[0] + ambient[0] * model_ambient[0],
            emission[1] + ambient[1] * model_ambient[1],
            emission[2] + ambient[2] * model_ambient[2],
        ];
        let no_specular = !tracks.specular
            && products[..lights.len()]
                .iter()
                .all(|p| p[2].iter().all(|&x| x == 0.0));
        FaceConsts {
            emission,
            ambient,
            alpha: m.diffuse[3],
            shininess: m.shininess,
            scene,
            products,
            no_specular,
            tracks,
        }
    }
}

impl ResolvedLighting {
    /// Resolves `l`; with `runs`, its material changes too (the vertex
    /// stage's; the fragment stage lights with one material).
    pub(crate) fn new(l: &Lighting, runs: bool) -> ResolvedLighting {
        let local_viewer = l.model.local_viewer;
        let mut lights = [LightConsts::default(); MAX_LIGHTS];
        let mut count = 0;
        for light in l.lights.iter().flatten() {
            let [x, y, z, w] = light.position;
            let positional = w != 0.0;
            let direction = if positional {
                [0.0; 3]
            } else {
                unit([x, y, z])
            };
            let half = unit([direction[0], direction[1], direction[2] + 1.0]);
            let k = [
                light.constant_attenuation,
                light.linear_attenuation,
                light.quadratic_attenuation,
            ];
            let spot = (light.spot_cutoff != 180.0).then(|| Spot {
                direction: unit(light.spot_direction),
                cos_cutoff: (light.spot_cutoff as f64).to_radians().cos() as f32,
                exponent: light.spot_exponent,
            });
            lights[count] = LightConsts {
                positional,
                position: if positional {
                    [x / w, y / w, z / w]
                } else {
                    [0.0; 3]
                },
                direction,
                half,
                attenuation: (positional && k != [1.0, 0.0, 0.0]).then_some(k),
                spot,
                colors: [rgb(light.ambient), rgb(light.diffuse), rgb(light.specular)],
            };
            count += 1;
        }
        let model_ambient = rgb(l.model.ambient);
        let faces_of = |front: &Material, back: &Material| {
            [
                FaceConsts::new(
                    front,
                    &lights[..count],
                    model_ambient,
                    Tracks::of(l.color_material, true),
                ),
                FaceConsts::new(
                    back,
                    &lights[..count],
                    model_ambient,
                    Tracks::of(l.color_material, false),
                ),
            ]
        };
        let faces = faces_of(&l.front, &l.back);
        let runs = if runs {
            l.material_changes
                .iter()
                .map(|c| (c.first_vertex, faces_of(&c.front, &c.back)))
                .collect()
        } else {
            Vec::new()
        };
        ResolvedLighting {
            lights,
            count,
            model_ambient,
            local_viewer,
            separate: l.separate_specular(),
            two_side: l.model.two_side,
            faces,
            runs,
        }
    }

    /// The front and back materials of the draw's vertex `index`.
    #[inline]
    pub(crate) fn faces_at(&self, index: usize) -> &[FaceConsts; 2] {
        if self.runs.is_empty() {
            return &self.faces;
        }
        let k = self.runs.partition_point(|r| r.0 as usize <= index);
        if k == 0 {
            &self.faces
        } else {
            &self.runs[k - 1].1
        }
    }
}

/// The lighting equation (see the module's doc) over `N` lanes: the
/// primary colour (r, g, b, a, clamped) and, when the draw separates it,
/// the secondary colour (r, g, b, clamped; else left as it is) of `face`'s
/// material for eye-space normals `n` at eye positions `v` (x, y, z, after
/// the divide by w), with the vertex colours `color` for the components
/// colour material tracks.
///
/// The normal is used as given (the vertex stage has already rescaled or
/// normalized it; a back face's is negated by the caller). This is the
/// hook for a per-pixel normal that does not come from interpolation (a
/// normal map): any normal may be lit with it.
#[inline(always)]
#[allow(clippy::needless_range_loop)]
pub(crate) fn light_normal<const N: usize>(
    lit: &ResolvedLighting,
    face: &FaceConsts,
    n: &[[f32; N]; 3],
    v: &[[f32; N]; 3],
    color: &[[f32; N]; 4],
    primary: &mut [[f32; N]; 4],
    secondary: &mut [[f32; N]; 3],
) {
    let t = face.tracks;
    // e_cm + a_cm·a_cs.
    for c in 0..3 {
        let (p, col) = (&mut primary[c], &color[c]);
        if !t.emission && !t.ambient {
            *p = [face.scene[c]; N];
        } else {
            for l in 0..N {
                let e = if t.emission { col[l] } else { face.emission[c] };
                let a = if t.ambient { col[l] } else { face.ambient[c] };
                p[l] = e + a * lit.model_ambient[c];
            }
        }
    }
    if lit.separate {
        *secondary = [[0.0; N]; 3];
    }
    for i in 0..lit.count {
        let light = &lit.lights[i];
        let products = &face.products[i];
        // VP and the attenuation.
        let mut vp = [[0.0f32; N]; 3];
        let mut k = [1.0f32; N];
        if light.positional {
            let p = light.position;
            for l in 0..N {
                let d = [p[0] - v[0][l], p[1] - v[1][l], p[2] - v[2][l]];
                let dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
                let dist = dd.sqrt();
                let inv = if dist > 0.0 { 1.0 / dist } else { 0.0 };
                for c in 0..3 {
                    vp[c][l] = d[c] * inv;
                }
                if let Some([k0, k1, k2]) = light.attenuation {
                    k[l] = 1.0 / (k0 + k1 * dist + k2 * dd);
                }
            }
        } else {
            for c in 0..3 {
                vp[c] = [light.direction[c]; N];
            }
        }
        // The spot: (−VP ⊙ ŝ)^s_rl inside the cone, 0 outside.
        if let Some(spot) = &light.spot {
            let s = spot.direction;
            let mut cos = [0.0f32; N];
            for l in 0..N {
                cos[l] = -(vp[0][l] * s[0] + vp[1][l] * s[1] + vp[2][l] * s[2]);
            }
            for l in 0..N {
                let f = if cos[l] >= spot.cos_cutoff {
                    if spot.exponent == 0.0 {
                        1.0
                    } else {
                        cos[l].max(0.0).powf(spot.exponent)
                    }
                } else {
                    0.0
                };
                k[l] *= f;
            }
        }
        // n·VP, and n ⊙ ĥ.
        let mut ndotvp = [0.0f32; N];
        for l in 0..N {
            ndotvp[l] = n[0][l] * vp[0][l] + n[1][l] * vp[1][l] + n[2][l] * vp[2][l];
        }
        let mut spec = [0.0f32; N];
        if !face.no_specular {
            let mut h = [[0.0f32; N]; 3];
            if !light.positional && !lit.local_viewer {
                for c in 0..3 {
                    h[c] = [light.half[c]; N];
                }
            } else {
                for l in 0..N {
                    let to_eye = if lit.local_viewer {
                        unit([-v[0][l], -v[1][l], -v[2][l]])
                    } else {
                        [0.0, 0.0, 1.0]
                    };
                    let u = unit([
                        vp[0][l] + to_eye[0],
                        vp[1][l] + to_eye[1],
                        vp[2][l] + to_eye[2],
                    ]);
                    for c in 0..3 {
                        h[c][l] = u[c];
                    }
                }
            }
            let mut ndoth = [0.0f32; N];
            for l in 0..N {
                ndoth[l] = (n[0][l] * h[0][l] + n[1][l] * h[1][l] + n[2][l] * h[2][l]).max(0.0);
            }
            // f_i: no highlight where the light is behind the surface.
            for l in 0..N {
                spec[l] = if ndotvp[l] > 0.0 {
                    if face.shininess == 0.0 {
                        1.0
                    } else {
                        ndoth[l].powf(face.shininess)
                    }
                } else {
                    0.0
                };
            }
        }
        for l in 0..N {
            ndotvp[l] = ndotvp[l].max(0.0);
        }
        // The light's terms, with the tracked components from the colour.
        for c in 0..3 {
            let col = &color[c];
            let (p, s) = (&mut primary[c], &mut secondary[c]);
            for l in 0..N {
                let a = if t.ambient {
                    col[l] * light.colors[0][c]
                } else {
                    products[0][c]
                };
                let d = if t.diffuse {
                    col[l] * light.colors[1][c]
                } else {
                    products[1][c]
                };
                let term = a + ndotvp[l] * d;
                if face.no_specular {
                    p[l] += k[l] * term;
                    continue;
                }
                let sp = if t.specular {
                    col[l] * light.colors[2][c]
                } else {
                    products[2][c]
                };
                if lit.separate {
                    p[l] += k[l] * term;
                    s[l] += k[l] * (spec[l] * sp);
                } else {
                    p[l] += k[l] * (term + spec[l] * sp);
                }
            }
        }
    }
    for c in 0..3 {
        for x in &mut primary[c] {
            *x = clamp01(*x);
        }
    }
    for l in 0..N {
        primary[3][l] = clamp01(if t.diffuse { color[3][l] } else { face.alpha });
    }
    if lit.separate {
        for s in secondary.iter_mut() {
            for x in s {
                *x = clamp01(*x);
            }
        }
    }
}

/// The lit colours of one vertex: front primary, front secondary, back
/// primary, back secondary (the back ones only with two-sided lighting).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct VertexColors {
    pub front: [f32; 4],
    pub front_secondary: [f32; 3],
    pub back: [f32; 4],
    pub back_secondary: [f32; 3],
}

impl ResolvedLighting {
    /// The equation at one vertex of the draw (vertex `index`, for the
    /// material changes): eye normal `n`, eye position `v` (after the
    /// divide), colour `color`.
    #[inline]
    pub(crate) fn light_vertex(
        &self,
        index: usize,
        n: [f32; 3],
        v: [f32; 3],
        color: [f32; 4],
    ) -> VertexColors {
        let faces = self.faces_at(index);
        let lane = |x: [f32; 3]| [[x[0]], [x[1]], [x[2]]];
        let (nv, vv) = (lane(n), lane(v));
        let col = [[color[0]], [color[1]], [color[2]], [color[3]]];
        let mut p = [[0.0f32; 1]; 4];
        let mut s = [[0.0f32; 1]; 3];
        light_normal::<1>(self, &faces[0], &nv, &vv, &col, &mut p, &mut s);
        let mut out = VertexColors {
            front: [p[0][0], p[1][0], p[2][0], p[3][0]],
            front_secondary: [s[0][0], s[1][0], s[2][0]],
            back: [0.0; 4],
            back_secondary: [0.0; 3],
        };
        if self.two_side {
            let neg = lane([-n[0], -n[1], -n[2]]);
            light_normal::<1>(self, &faces[1], &neg, &vv, &col, &mut p, &mut s);
            out.back = [p[0][0], p[1][0], p[2][0], p[3][0]];
            out.back_secondary = [s[0][0], s[1][0], s[2][0]];
        }
        out
    }
}

/// Where a vertex's stored colours are, for flat shading and two-sided
/// lighting at primitive assembly (resolved per draw from the layout).
#[derive(Debug, Clone, Copy)]
pub(crate) struct ColorSlots {
    /// The secondary colour's first varying (3).
    secondary: Option<usize>,
    /// The back colour's first varying (4, then 3 for the back secondary
    /// with `secondary`).
    back: Option<usize>,
}

impl ColorSlots {
    /// The colour slots of `layout`.
    pub(crate) fn new(layout: &VaryingLayout) -> ColorSlots {
        ColorSlots {
            secondary: layout.secondary(),
            back: layout.back_colors(),
        }
    }

    /// Flat shading: every colour of `out` (front and back, primary and
    /// secondary) from the provoking vertex's varyings `provoking`.
    #[inline]
    pub(crate) fn flat(&self, out: &mut [f32], provoking: &[f32]) {
        out[slot::COLOR..slot::COLOR + 4].copy_from_slice(&provoking[slot::COLOR..slot::COLOR + 4]);
        if let Some(k) = self.secondary {
            out[k..k + 3].copy_from_slice(&provoking[k..k + 3]);
        }
        if let Some(k) = self.back {
            let n = if self.secondary.is_some() { 7 } else { 4 };
            out[k..k + n].copy_from_slice(&provoking[k..k + n]);
        }
    }

    /// Whether a primitive of this winding takes its back colours: with
    /// two-sided lighting, when it is back-facing (GL 1.5 §2.14.1: facing
    /// from the window-space polygon, as `front_face` says).
    #[inline]
    pub(crate) fn takes_back(&self, facing: Facing, front_face: FrontFace) -> bool {
        self.back.is_some() && !is_front(facing, front_face)
    }

    /// Copies the back colours of `v`'s varyings over its front ones.
    #[inline]
    pub(crate) fn use_back(&self, v: &mut [f32]) {
        let Some(k) = self.back else { return };
        v.copy_within(k..k + 4, slot::COLOR);
        if let Some(s) = self.secondary {
            v.copy_within(k + 4..k + 7, s);
        }
    }
}

/// Whether a primitive of winding `facing` is front-facing.
#[inline]
pub(crate) fn is_front(facing: Facing, front_face: FrontFace) -> bool {
    matches!(
        (facing, front_face),
        (Facing::Ccw, FrontFace::Ccw) | (Facing::Cw, FrontFace::Cw)
    )
}

/// Per-pixel lighting in the fragment stage (GL_PER_PIXEL_LIGHTING_PARVO),
/// resolved per draw.
pub(crate) struct PixelLighting {
    lit: ResolvedLighting,
    /// The first of the normal's three varyings among the block's
    /// varyings after the colour; the eye position's three follow.
    normal: usize,
    /// The normal's length, when the draw does not normalize.
    length: Option<usize>,
    front_face: FrontFace,
}

/// A block's colour lanes.
type Lanes4 = [[f32; BLOCK_PIXELS]; 4];

impl PixelLighting {
    /// The per-pixel lighting of a draw with `state` and `layout`, if it
    /// lights per pixel.
    pub(crate) fn new(state: &DrawState, layout: &VaryingLayout) -> Option<PixelLighting> {
        let l = state.lighting.as_ref()?;
        let normal = layout.normal()?;
        l.per_pixel_in(state).then(|| PixelLighting {
            lit: ResolvedLighting::new(l, false),
            normal: normal - slot::TEXCOORDS,
            length: layout.normal_length().map(|k| k - slot::TEXCOORDS),
            front_face: state.front_face,
        })
    }

    /// The first of the normal's three varyings among the block's
    /// varyings after the colour (the eye position's follow), and the
    /// normal's length's when the draw does not normalize.
    pub(crate) fn normal_slots(&self) -> (usize, Option<usize>) {
        (self.normal, self.length)
    }

    /// Whether a block of winding `facing` is lit with the back material
    /// and the negated normal (two-sided lighting, a back face).
    #[inline(always)]
    pub(crate) fn lights_back(&self, facing: Facing) -> bool {
        self.lit.two_side && !is_front(facing, self.front_face)
    }

    /// Where the secondary colour is left among the varyings after the
    /// colour (over the normal, which lighting has consumed), if the draw
    /// separates it.
    pub(crate) fn secondary(&self) -> Option<usize> {
        self.lit.separate.then_some(self.normal)
    }

    /// The equation for sixteen pixels of one group with the draw's
    /// lights and the front or `back` material: eye-space normals `n` (the
    /// back's already negated), eye positions `v`, vertex colours `color`
    /// (for colour material); the primary colour into `primary`, the
    /// secondary into `secondary` when the draw separates it. The hook for
    /// a per-pixel normal from elsewhere than interpolation (a normal
    /// map): [`PixelLighting::shade`] takes its normals from the
    /// varyings, another stage may give any.
    #[inline(always)]
    pub(crate) fn light_group(
        &self,
        back: bool,
        n: &[[f32; GROUP]; 3],
        v: &[[f32; GROUP]; 3],
        color: &[[f32; GROUP]; 4],
        primary: &mut [[f32; GROUP]; 4],
        secondary: &mut [[f32; GROUP]; 3],
    ) {
        let face = &self.lit.faces[back as usize];
        light_normal::<GROUP>(&self.lit, face, n, v, color, primary, secondary);
    }

    /// [`PixelLighting::shade`] compiled for the draw's instruction set
    /// `isa` (one the CPU supports), out of line: the fragment stage of a
    /// draw without per-pixel lighting keeps its size, and so the same
    /// inlining of its other block loops.
    #[inline(never)]
    pub(crate) fn shade_isa(
        &self,
        isa: Isa,
        color: &mut Lanes4,
        coords: &mut [[f32; BLOCK_PIXELS]],
        facing: Facing,
        groups: u8,
    ) {
        #[cfg(target_arch = "x86_64")]
        {
            #[target_feature(enable = "avx2")]
            fn avx2(
                l: &PixelLighting,
                color: &mut Lanes4,
                coords: &mut [[f32; BLOCK_PIXELS]],
                facing: Facing,
                groups: u8,
            ) {
                l.shade(color, coords, facing, groups)
            }
            #[target_feature(enable = "avx512f,avx512bw,avx512vl,avx512dq,avx2")]
            fn avx512(
                l: &PixelLighting,
                color: &mut Lanes4,
                coords: &mut [[f32; BLOCK_PIXELS]],
                facing: Facing,
                groups: u8,
            ) {
                l.shade(color, coords, facing, groups)
            }
            match isa {
                // SAFETY: the fragment stage passes an Isa the CPU
                // supports, so the enabled target features are present.
                Isa::Avx512 => unsafe { avx512(self, color, coords, facing, groups) },
                // SAFETY: as above.
                Isa::Avx2 => unsafe { avx2(self, color, coords, facing, groups) },
                Isa::Baseline => self.shade(color, coords, facing, groups),
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            let _ = isa;
            self.shade(color, coords, facing, groups)
        }
    }

    /// Lights the live `groups` of a block of winding `facing`: reads the
    /// interpolated normal (renormalized, and scaled to the interpolated
    /// length unless the draw normalizes), eye position and vertex colour
    /// (`color`), writes the primary colour over `color` and the
    /// secondary colour (when separate) over the normal's varyings in
    /// `coords` (the block's varyings after the colour).
    #[inline(always)]
    pub(crate) fn shade(
        &self,
        color: &mut Lanes4,
        coords: &mut [[f32; BLOCK_PIXELS]],
        facing: Facing,
        groups: u8,
    ) {
        let back = self.lights_back(facing);
        let sign = if back { -1.0f32 } else { 1.0 };
        for g in Bits(groups as u64) {
            let mut n = [[0.0f32; GROUP]; 3];
            let mut v = [[0.0f32; GROUP]; 3];
            let mut col = [[0.0f32; GROUP]; 4];
            for c in 0..3 {
                n[c] = *group(&coords[self.normal + c], g);
                v[c] = *group(&coords[self.normal + 3 + c], g);
            }
            for (dst, src) in col.iter_mut().zip(color.iter()) {
                *dst = *group(src, g);
            }
            let length = self.length.map(|k| *group(&coords[k], g));
            for l in 0..GROUP {
                let u = unit([n[0][l], n[1][l], n[2][l]]);
                let s = match &length {
                    Some(len) => sign * len[l],
                    None => sign,
                };
                for c in 0..3 {
                    n[c][l] = u[c] * s;
                }
            }
            let mut p = [[0.0f32; GROUP]; 4];
            let mut s = [[0.0f32; GROUP]; 3];
            self.light_group(back, &n, &v, &col, &mut p, &mut s);
            for (dst, src) in color.iter_mut().zip(&p) {
                *group_mut(dst, g) = *src;
            }
            if self.lit.separate {
                for c in 0..3 {
                    *group_mut(&mut coords[self.normal + c], g) = s[c];
                }
            }
        }
    }
}

/// The colour sum (GL 1.5 §3.9) in the live `groups`: the secondary
/// colour `secondary` (r, g, b) added to the block's colour after
/// texturing, clamped to [0, 1] (NaN to 0); alpha unchanged.
#[inline(always)]
pub(crate) fn color_sum(color: &mut Lanes4, secondary: &[[f32; BLOCK_PIXELS]], groups: u8) {
    for (c, s) in color.iter_mut().zip(secondary).take(3) {
        for g in Bits(groups as u64) {
            let (o, s) = (group_mut(c, g), group(s, g));
            for l in 0..GROUP {
                o[l] = clamp01(o[l] + s[l]);
            }
        }
    }
}

/// Where the fragment stage of a draw with `state` finds its secondary
/// colour among the block's varyings after the colour, if it has one.
pub(crate) fn color_sum_slot(
    layout: &VaryingLayout,
    pixel: Option<&PixelLighting>,
) -> Option<usize> {
    match pixel {
        Some(p) => p.secondary(),
        None => layout.secondary().map(|k| k - slot::TEXCOORDS),
    }
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;

    /// SplitMix64, in [lo, hi).
    struct Rng(u64);
    impl Rng {
        fn range(&mut self, lo: f32, hi: f32) -> f32 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            lo + (hi - lo) * ((z >> 40) as f32 / (1u64 << 24) as f32)
        }
        fn color(&mut self) -> [f32; 4] {
            [0; 4].map(|_| self.range(0.0, 1.0))
        }
    }

    /// Eight lights of every kind (directional, positional with each
    /// attenuation, spots with and without an exponent), a shiny material,
    /// with colour material and the local viewer as given.
    fn busy_lighting(
        rng: &mut Rng,
        cm: Option<ColorMaterialMode>,
        local: bool,
        separate: bool,
    ) -> Lighting {
        let mut l = Lighting::default();
        for (i, slot) in l.lights.iter_mut().enumerate() {
            let mut light = Light::initial(i);
            light.ambient = rng.color();
            light.diffuse = rng.color();
            light.specular = rng.color();
            let w = if i % 3 == 0 { 0.0 } else { 1.0 };
            light.position = [
                rng.range(-3.0, 3.0),
                rng.range(-3.0, 3.0),
                rng.range(-1.0, 3.0),
                w,
            ];
            if i % 2 == 1 {
                light.spot_direction = [rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), -1.0];
                light.spot_cutoff = rng.range(10.0, 90.0);
                light.spot_exponent = if i % 4 == 1 {
                    0.0
                } else {
                    rng.range(0.0, 128.0)
                };
            }
            light.constant_attenuation = rng.range(0.5, 2.0);
            light.linear_attenuation = rng.range(0.0, 1.0);
            light.quadratic_attenuation = rng.range(0.0, 1.0);
            *slot = Some(light);
        }
        for m in [&mut l.front, &mut l.back] {
            m.ambient = rng.color();
            m.diffuse = rng.color();
            m.specular = rng.color();
            m.emission = rng.color();
            m.shininess = rng.range(0.0, 128.0);
        }
        l.model.local_viewer = local;
        l.model.two_side = true;
        if separate {
            l.model.color_control = ColorControl::SeparateSpecularColor;
        }
        l.color_material = cm.map(|mode| ColorMaterial {
            face: Face::FrontAndBack,
            mode,
        });
        l
    }

    /// The fragment stage's sixteen lanes give every lane the bits the
    /// vertex stage's single lane gives the same inputs: the guarantee
    /// that per-pixel lighting equals per-vertex lighting where the
    /// interpolated inputs equal a vertex's (GL 1.5 §2.14.1 evaluated by
    /// one function).
    #[test]
    fn sixteen_lanes_equal_one_lane_bit_for_bit() {
        let mut rng = Rng(7);
        use ColorMaterialMode::*;
        for cm in [
            None,
            Some(Emission),
            Some(Ambient),
            Some(Diffuse),
            Some(Specular),
            Some(AmbientAndDiffuse),
        ] {
            for local in [false, true] {
                for separate in [false, true] {
                    let l = busy_lighting(&mut rng, cm, local, separate);
                    let lit = ResolvedLighting::new(&l, false);
                    for face in &lit.faces {
                        let mut n = [[0.0; GROUP]; 3];
                        let mut v = [[0.0; GROUP]; 3];
                        let mut col = [[0.0; GROUP]; 4];
                        for lane in 0..GROUP {
                            for c in 0..3 {
                                n[c][lane] = rng.range(-1.0, 1.0);
                                v[c][lane] = rng.range(-4.0, 4.0);
                            }
                            for c in col.iter_mut() {
                                c[lane] = rng.range(-0.2, 1.2);
                            }
                        }
                        // Special lanes: a zero normal, a vertex at the eye, a
                        // vertex on a light.
                        n[0][0] = 0.0;
                        n[1][0] = 0.0;
                        n[2][0] = 0.0;
                        for c in 0..3 {
                            v[c][1] = 0.0;
                        }
                        let p = l.lights[1].unwrap().position;
                        for c in 0..3 {
                            v[c][2] = p[c];
                        }
                        let mut p16 = [[0.0; GROUP]; 4];
                        let mut s16 = [[0.0; GROUP]; 3];
                        light_normal::<GROUP>(&lit, face, &n, &v, &col, &mut p16, &mut s16);
                        for lane in 0..GROUP {
                            let n1 = [[n[0][lane]], [n[1][lane]], [n[2][lane]]];
                            let v1 = [[v[0][lane]], [v[1][lane]], [v[2][lane]]];
                            let c1 = [
                                [col[0][lane]],
                                [col[1][lane]],
                                [col[2][lane]],
                                [col[3][lane]],
                            ];
                            let mut p1 = [[0.0; 1]; 4];
                            let mut s1 = [[0.0; 1]; 3];
                            light_normal::<1>(&lit, face, &n1, &v1, &c1, &mut p1, &mut s1);
                            for c in 0..4 {
                                assert_eq!(
                                    p1[c][0].to_bits(),
                                    p16[c][lane].to_bits(),
                                    "{cm:?} lane {lane}"
                                );
                                assert!((0.0..=1.0).contains(&p1[c][0]));
                            }
                            if separate {
                                for c in 0..3 {
                                    assert_eq!(s1[c][0].to_bits(), s16[c][lane].to_bits());
                                    assert!((0.0..=1.0).contains(&s1[c][0]));
                                }
                            }
                        }
                    }
                }
            }
        }
    }

    /// GL 1.5 table 2.10's initial values.
    #[test]
    fn initial_values() {
        let l0 = Light::initial(0);
        assert_eq!(l0.diffuse, [1.0; 4]);
        assert_eq!(l0.specular, [1.0; 4]);
        assert_eq!(l0.ambient, [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(l0.position, [0.0, 0.0, 1.0, 0.0]);
        assert_eq!(l0.spot_direction, [0.0, 0.0, -1.0]);
        assert_eq!(l0.spot_cutoff, 180.0);
        let l3 = Light::initial(3);
        assert_eq!(l3.diffuse, [0.0, 0.0, 0.0, 1.0]);
        let m = Material::default();
        assert_eq!(m.ambient, [0.2, 0.2, 0.2, 1.0]);
        assert_eq!(m.diffuse, [0.8, 0.8, 0.8, 1.0]);
        assert_eq!(m.shininess, 0.0);
        assert_eq!(LightModel::default().ambient, [0.2, 0.2, 0.2, 1.0]);
        let cm = ColorMaterial::default();
        assert_eq!(
            (cm.face, cm.mode),
            (Face::FrontAndBack, ColorMaterialMode::AmbientAndDiffuse)
        );
    }

    /// Material changes between vertices: each vertex finds the last
    /// change at or before it.
    #[test]
    fn material_runs_by_vertex() {
        let mut l = Lighting::default();
        l.lights[0] = Some(Light::initial(0));
        let red = Material {
            diffuse: [1.0, 0.0, 0.0, 1.0],
            ..Material::default()
        };
        let blue = Material {
            diffuse: [0.0, 0.0, 1.0, 0.5],
            ..Material::default()
        };
        l.material_changes = vec![
            MaterialChange {
                first_vertex: 3,
                front: red,
                back: red,
            },
            MaterialChange {
                first_vertex: 5,
                front: blue,
                back: blue,
            },
        ];
        let lit = ResolvedLighting::new(&l, true);
        let alpha = |i| lit.faces_at(i)[0].alpha;
        assert_eq!(
            [alpha(0), alpha(2), alpha(3), alpha(4), alpha(5), alpha(99)],
            [1.0, 1.0, 1.0, 1.0, 0.5, 0.5]
        );
        assert_eq!(lit.faces_at(4)[0].products[0][1], [1.0, 0.0, 0.0]);
        assert_eq!(lit.faces_at(2)[0].products[0][1], [0.8, 0.8, 0.8]);
    }
}
