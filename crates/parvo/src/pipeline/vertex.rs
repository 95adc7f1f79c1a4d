//! The vertex stage: object → eye → clip, the eye-space normal, texture
//! coordinate generation and the texture matrices (GL 1.5 §2.10, §2.11).

use super::lighting::{LitVaryings, ResolvedLighting};
use super::state::{DrawState, NormalMode};
use super::texgen::TexGen;
use crate::raster::{ClipVertex, MAX_VARYINGS};
use crate::MAX_TEXTURE_UNITS;
use glam::{Mat3, Mat4, Vec3, Vec4};

/// One vertex as the application specified it (glVertex and the current
/// colour, normal and texture coordinates).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VertexInput {
    /// Object coordinates (x, y, z, w).
    pub position: [f32; 4],
    /// Primary colour (r, g, b, a).
    pub color: [f32; 4],
    /// Normal (nx, ny, nz), in object space.
    pub normal: [f32; 3],
    /// Texture coordinates (s, t, r, q) per unit.
    pub texcoords: [[f32; 4]; MAX_TEXTURE_UNITS],
    /// Tangent (tx, ty, tz, w), in object space (parvo extension, for
    /// bump units): (tx, ty, tz) points along increasing s on the surface
    /// and its length counts (see [`super::bump`]); w's sign is the
    /// handedness, the bitangent being sign(w)·(n × t).
    pub tangent: [f32; 4],
    /// The fog coordinate (glFogCoord), read when fog takes it as its
    /// source (GL_FOG_COORDINATE).
    pub fog_coord: f32,
    /// The secondary colour (glSecondaryColor; r, g, b), added after
    /// texturing under GL_COLOR_SUM when lighting is off.
    pub secondary_color: [f32; 3],
}

impl Default for VertexInput {
    fn default() -> Self {
        VertexInput {
            position: [0.0, 0.0, 0.0, 1.0],
            color: [1.0; 4],
            normal: [0.0, 0.0, 1.0],
            texcoords: [[0.0, 0.0, 0.0, 1.0]; MAX_TEXTURE_UNITS],
            tangent: [1.0, 0.0, 0.0, 1.0],
            fog_coord: 0.0,
            secondary_color: [0.0; 3],
        }
    }
}

/// Where each attribute lives among a clip vertex's varyings.
pub mod slot {
    /// First of the four colour varyings (r, g, b, a).
    pub const COLOR: usize = 0;
    /// The first varying after the colour: the enabled units' coordinates
    /// follow, four each, in unit order ([`super::VaryingLayout`]).
    pub const TEXCOORDS: usize = 4;
}

// A colour and every unit's (s, t, r, q) fit in a vertex's varyings.
const _: () = assert!(slot::TEXCOORDS + 4 * MAX_TEXTURE_UNITS <= MAX_VARYINGS);

// And with every unit on, lighting's widest varyings (checked against
// LIGHTING_VARYINGS in `lighting.rs`) and the fog coordinate.
const FOG_VARYINGS: usize = 1;
const _: () = assert!(
    slot::TEXCOORDS + 4 * MAX_TEXTURE_UNITS + crate::raster::LIGHTING_VARYINGS + FOG_VARYINGS
        <= MAX_VARYINGS
);

/// Which varyings a draw's vertices carry: the colour, then (s, t, r, q)
/// for each enabled unit, packed in unit order, so that a draw with one
/// unit on interpolates eight varyings whichever unit it is; then what
/// lighting adds ([`LitVaryings`]): a secondary colour, or per pixel the
/// eye-space normal and position (and the normal's length; with a bump
/// unit, the eye-space tangent and its handedness); and last, stored with
/// each vertex but not interpolated, the back face's colours of two-sided
/// lighting, which primitive assembly puts in the front colours' place for
/// a back-facing primitive.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct VaryingLayout {
    texcoord: [Option<u8>; MAX_TEXTURE_UNITS],
    len: usize,
    secondary: Option<u8>,
    normal: Option<u8>,
    normal_length: Option<u8>,
    tangent: Option<u8>,
    fog: Option<u8>,
    back: Option<u8>,
    stored: usize,
}

impl VaryingLayout {
    /// The layout for the units whose `enabled` entry is set.
    pub fn new(enabled: &[bool; MAX_TEXTURE_UNITS]) -> VaryingLayout {
        VaryingLayout::with_lighting(enabled, LitVaryings::default())
    }

    /// The layout for the units whose `enabled` entry is set and the
    /// varyings `lit` of a draw's lighting.
    pub fn with_lighting(enabled: &[bool; MAX_TEXTURE_UNITS], lit: LitVaryings) -> VaryingLayout {
        VaryingLayout::for_draw(enabled, lit, false)
    }

    /// The layout for the units whose `enabled` entry is set, the
    /// varyings `lit` of a draw's lighting and, with `fog`, the fog
    /// coordinate (one varying after lighting's).
    pub fn for_draw(
        enabled: &[bool; MAX_TEXTURE_UNITS],
        lit: LitVaryings,
        fog: bool,
    ) -> VaryingLayout {
        let mut texcoord = [None; MAX_TEXTURE_UNITS];
        let mut next = slot::TEXCOORDS;
        for (slot, on) in texcoord.iter_mut().zip(enabled) {
            if *on {
                *slot = Some(next as u8);
                next += 4;
            }
        }
        // `n` varyings from `next` if `on`.
        fn take(next: &mut usize, on: bool, n: usize) -> Option<u8> {
            let at = on.then_some(*next as u8);
            *next += if on { n } else { 0 };
            at
        }
        let secondary = take(&mut next, lit.secondary, 3);
        let normal = take(&mut next, lit.per_pixel, 6);
        let normal_length = take(&mut next, lit.per_pixel && lit.normal_length, 1);
        let tangent = take(&mut next, lit.per_pixel && lit.tangent, 4);
        let fog = take(&mut next, fog, 1);
        let len = next;
        let back = take(&mut next, lit.back, if lit.secondary { 7 } else { 4 });
        VaryingLayout {
            texcoord,
            len,
            secondary,
            normal,
            normal_length,
            tangent,
            fog,
            back,
            stored: next,
        }
    }

    /// The first of the secondary colour's three varyings (r, g, b), if
    /// the vertices carry one.
    #[inline]
    pub fn secondary(&self) -> Option<usize> {
        self.secondary.map(usize::from)
    }

    /// Per-pixel lighting: the first of the eye-space normal's three
    /// varyings; the eye position's three follow.
    #[inline]
    pub fn normal(&self) -> Option<usize> {
        self.normal.map(usize::from)
    }

    /// Per-pixel lighting without GL_NORMALIZE: the normal's length.
    #[inline]
    pub fn normal_length(&self) -> Option<usize> {
        self.normal_length.map(usize::from)
    }

    /// Bump mapping (per pixel): the first of the eye-space tangent's
    /// three varyings; the fourth is the handedness times the tangent's
    /// texture-to-object ratio ([`super::bump::eye_tangent`]).
    #[inline]
    pub fn tangent(&self) -> Option<usize> {
        self.tangent.map(usize::from)
    }

    /// GL_FOG: the fog coordinate's varying.
    #[inline]
    pub fn fog(&self) -> Option<usize> {
        self.fog.map(usize::from)
    }

    /// Two-sided lighting: the first of the back colours' varyings (the
    /// primary's four, then the secondary's three if there is one),
    /// stored after the interpolated ones.
    #[inline]
    pub fn back_colors(&self) -> Option<usize> {
        self.back.map(usize::from)
    }

    /// How many varyings each vertex stores: [`VaryingLayout::len`] and
    /// the back colours.
    #[inline]
    pub fn stored_len(&self) -> usize {
        self.stored
    }

    /// The first of unit `unit`'s four coordinate varyings, if it is
    /// enabled.
    #[inline]
    pub fn texcoord(&self, unit: usize) -> Option<usize> {
        self.texcoord[unit].map(usize::from)
    }

    /// How many varyings are live (interpolated).
    #[inline]
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether only the colour is live.
    pub fn is_empty(&self) -> bool {
        self.len == slot::TEXCOORDS
    }
}

/// One enabled unit's part of the vertex stage.
#[derive(Debug, Clone, Copy)]
struct UnitStage {
    /// Its first varying.
    slot: usize,
    texgen: TexGen,
    /// The top of its TEXTURE stack, or `None` for the identity (the
    /// coordinates pass unchanged, without rounding).
    matrix: Option<Mat4>,
    /// Whether the unit's texture is 1D: its t is then ½·q at every
    /// vertex, so that t/q = ½ exactly at every fragment and the 2D
    /// sampler reads row 0 of the `width` x 1 levels with ∂t = 0
    /// (`texture::volume`).
    one_d: bool,
}

/// The vertex stage of one draw, resolved when the draw starts: the
/// matrices, the normal transform, and per enabled unit its texgen and
/// texture matrix.
#[derive(Debug, Clone)]
pub struct VertexStage {
    modelview: Mat4,
    projection: Mat4,
    /// Object to eye normals: the transpose of the inverse of the
    /// modelview's upper-left 3x3, times GL_RESCALE_NORMAL's factor.
    normal_matrix: Mat3,
    /// The modelview's upper-left 3x3, which takes tangents (vectors in
    /// the surface) to eye space.
    tangent_matrix: Mat3,
    /// GL_NORMALIZE.
    normalize: bool,
    /// Whether some unit's texgen reads the eye position or the normal.
    needs_eye: bool,
    needs_normal: bool,
    /// Whether some unit is enabled.
    any_unit: bool,
    units: [Option<UnitStage>; MAX_TEXTURE_UNITS],
    layout: VaryingLayout,
    /// GL_LIGHTING: the lighting, resolved, and whether it is per pixel.
    lighting: Option<(ResolvedLighting, bool)>,
    /// GL_FOG: the fog state and its varying.
    fog: Option<(super::fog::Fog, usize)>,
}

impl VertexStage {
    /// Resolves the vertex stage of a draw with `state`.
    pub fn new(state: &DrawState) -> VertexStage {
        let t = &state.transforms;
        let enabled: [bool; MAX_TEXTURE_UNITS] = std::array::from_fn(|u| state.units[u].is_some());
        let layout = VaryingLayout::for_draw(&enabled, LitVaryings::of(state), state.fog.is_some());
        let units = std::array::from_fn(|u| {
            let slot = layout.texcoord(u)?;
            let m = t.texture[u];
            Some(UnitStage {
                slot,
                texgen: state.texgen[u],
                matrix: (m != Mat4::IDENTITY).then_some(m),
                one_d: state.units[u].as_ref().is_some_and(|tu| tu.texture.is_1d()),
            })
        });
        let texgen_on = units.iter().flatten().map(|u: &UnitStage| &u.texgen);
        let needs_eye = texgen_on.clone().any(TexGen::needs_eye);
        let needs_normal = texgen_on.clone().any(TexGen::needs_normal);
        VertexStage {
            modelview: t.modelview,
            projection: t.projection,
            normal_matrix: normal_matrix(t.modelview, state.normal_mode),
            tangent_matrix: Mat3::from_mat4(t.modelview),
            normalize: state.normal_mode == NormalMode::Normalize,
            needs_eye,
            needs_normal,
            any_unit: enabled.contains(&true),
            units,
            layout,
            lighting: state
                .lighting
                .as_ref()
                .map(|l| (ResolvedLighting::new(l, true), l.per_pixel_in(state))),
            fog: state.fog.zip(layout.fog()),
        }
    }

    /// The draw's varyings.
    pub fn layout(&self) -> &VaryingLayout {
        &self.layout
    }

    /// The eye-space normal of an object-space normal, as texgen (and
    /// lighting) see it: transformed, rescaled or normalized as the draw's
    /// [`NormalMode`] says. A zero normal stays zero when normalized.
    pub fn eye_normal(&self, n: [f32; 3]) -> [f32; 3] {
        let e = self.normal_matrix * Vec3::from_array(n);
        if self.normalize {
            let len = e.length();
            if len > 0.0 && len.is_finite() {
                return (e / len).to_array();
            }
        }
        e.to_array()
    }

    /// Runs the vertex stage on one vertex (as the draw's first vertex).
    #[inline]
    pub fn run(&self, v: &VertexInput) -> ClipVertex {
        self.run_at(0, v)
    }

    /// Runs the vertex stage on vertex `index` of the draw (the index
    /// picks its material when the material changes between vertices).
    #[inline]
    pub fn run_at(&self, index: usize, v: &VertexInput) -> ClipVertex {
        let mut out = ClipVertex {
            position: [0.0; 4],
            varyings: [0.0; MAX_VARYINGS],
        };
        let n = self.layout.stored_len();
        self.run_into(index, v, &mut out.position, &mut out.varyings[..n]);
        out
    }

    /// Runs the vertex stage on vertex `index` of the draw: its clip
    /// position into `position`, its varyings (as many as
    /// [`VaryingLayout::stored_len`]) into `varyings`.
    #[inline]
    pub fn run_into(
        &self,
        index: usize,
        v: &VertexInput,
        position: &mut [f32; 4],
        varyings: &mut [f32],
    ) {
        let obj = Vec4::from_array(v.position);
        let eye = self.modelview * obj;
        *position = (self.projection * eye).to_array();
        let mut normal = None;
        match &self.lighting {
            None => {
                varyings[slot::COLOR..slot::COLOR + 4]
                    .copy_from_slice(&v.color.map(|c| c.clamp(0.0, 1.0)));
                // GL_COLOR_SUM without lighting (GL 1.5 §2.7, §3.9).
                if let Some(k) = self.layout.secondary() {
                    varyings[k..k + 3]
                        .copy_from_slice(&v.secondary_color.map(|c| c.clamp(0.0, 1.0)));
                }
            }
            Some((lit, per_pixel)) => {
                let n = self.eye_normal(v.normal);
                normal = Some(n);
                self.light(lit, *per_pixel, index, v, eye, n, varyings);
            }
        }
        if let Some((fog, k)) = &self.fog {
            varyings[*k] = fog.vertex_coord(eye.z, v.fog_coord);
        }
        if !self.any_unit {
            return;
        }
        let normal = match normal {
            Some(n) => n,
            None if self.needs_normal => self.eye_normal(v.normal),
            None => [0.0; 3],
        };
        let eye = if self.needs_eye {
            eye.to_array()
        } else {
            [0.0; 4]
        };
        for (u, unit) in self.units.iter().enumerate() {
            let Some(unit) = unit else { continue };
            let mut tc = v.texcoords[u];
            if unit.texgen.is_on() {
                tc = unit.texgen.generate(tc, v.position, eye, normal);
            }
            if let Some(m) = unit.matrix {
                tc = (m * Vec4::from_array(tc)).to_array();
            }
            if unit.one_d {
                tc[1] = 0.5 * tc[3];
            }
            varyings[unit.slot..unit.slot + 4].copy_from_slice(&tc);
        }
    }
}

impl VertexStage {
    /// GL_LIGHTING at one vertex: per vertex, its lit colours into the
    /// colour, secondary and back colour varyings; per pixel, its colour
    /// as given (for colour material), eye-space normal `n`, position and
    /// the normal's length for the fragment stage to light.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn light(
        &self,
        lit: &ResolvedLighting,
        per_pixel: bool,
        index: usize,
        v: &VertexInput,
        eye: Vec4,
        n: [f32; 3],
        varyings: &mut [f32],
    ) {
        // GL 1.5 §2.14.1: V after the divide by its w (a vertex at
        // infinity, w = 0, is taken as it is).
        let w = eye.w;
        let pos = if w != 0.0 {
            [eye.x / w, eye.y / w, eye.z / w]
        } else {
            [eye.x, eye.y, eye.z]
        };
        let l = &self.layout;
        if per_pixel {
            varyings[slot::COLOR..slot::COLOR + 4].copy_from_slice(&v.color);
            if let Some(k) = l.normal() {
                varyings[k..k + 3].copy_from_slice(&n);
                varyings[k + 3..k + 6].copy_from_slice(&pos);
            }
            if let Some(k) = l.normal_length() {
                varyings[k] = Vec3::from_array(n).length();
            }
            if let Some(k) = l.tangent() {
                let t = super::bump::eye_tangent(&self.tangent_matrix, v.tangent);
                varyings[k..k + 4].copy_from_slice(&t);
            }
            return;
        }
        let c = lit.light_vertex(index, n, pos, v.color);
        varyings[slot::COLOR..slot::COLOR + 4].copy_from_slice(&c.front);
        if let Some(k) = l.secondary() {
            varyings[k..k + 3].copy_from_slice(&c.front_secondary);
        }
        if let Some(k) = l.back_colors() {
            varyings[k..k + 4].copy_from_slice(&c.back);
            if l.secondary().is_some() {
                varyings[k + 4..k + 7].copy_from_slice(&c.back_secondary);
            }
        }
    }
}

/// The normal matrix of `modelview` (GL 1.5 §2.11.3): the transpose of the
/// inverse of its upper-left 3x3, scaled by GL_RESCALE_NORMAL's
/// f = 1 / √(m₃₁² + m₃₂² + m₃₃²) (the entries of the inverse's third row)
/// under [`NormalMode::Rescale`]. A singular modelview has no inverse: its
/// normals are zero.
fn normal_matrix(modelview: Mat4, mode: NormalMode) -> Mat3 {
    let m = Mat3::from_mat4(modelview).as_dmat3();
    let det = m.determinant();
    if det == 0.0 || !det.is_finite() {
        return Mat3::ZERO;
    }
    let inv = m.inverse();
    let mut n = inv.transpose();
    if mode == NormalMode::Rescale {
        let row3 = glam::DVec3::new(inv.x_axis.z, inv.y_axis.z, inv.z_axis.z);
        let len = row3.length();
        if len > 0.0 {
            n *= 1.0 / len;
        }
    }
    n.as_mat3()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stage(modelview: Mat4, mode: NormalMode) -> VertexStage {
        let mut s = DrawState::new(8, 8);
        s.transforms.modelview = modelview;
        s.normal_mode = mode;
        VertexStage::new(&s)
    }

    /// GL 1.5 §2.11.3: normals transform by the inverse transpose; a
    /// uniform scale s shrinks them by 1/s, which GL_RESCALE_NORMAL undoes
    /// exactly and GL_NORMALIZE undoes for any scale.
    #[test]
    fn normal_transform_rescale_and_normalize() {
        let m = Mat4::from_rotation_z(0.5) * Mat4::from_scale(Vec3::splat(4.0));
        let n = [0.6, 0.0, 0.8];
        let given = stage(m, NormalMode::AsGiven).eye_normal(n);
        let len = Vec3::from_array(given).length();
        assert!((len - 0.25).abs() < 1e-6, "{len}");
        let rescaled = stage(m, NormalMode::Rescale).eye_normal(n);
        assert!((Vec3::from_array(rescaled).length() - 1.0).abs() < 1e-6);
        let m2 = Mat4::from_scale(Vec3::new(1.0, 3.0, 0.5));
        let normalized = stage(m2, NormalMode::Normalize).eye_normal([0.0, 1.0, 1.0]);
        assert!((Vec3::from_array(normalized).length() - 1.0).abs() < 1e-6);
        // Direction: the inverse transpose of diag(1, 3, 0.5) is
        // diag(1, 1/3, 2).
        let want = Vec3::new(0.0, 1.0 / 3.0, 2.0).normalize();
        assert!((Vec3::from_array(normalized) - want).length() < 1e-6);
        // Zero normals and singular matrices stay finite.
        assert_eq!(
            stage(m, NormalMode::Normalize).eye_normal([0.0; 3]),
            [0.0; 3]
        );
        assert_eq!(
            stage(Mat4::ZERO, NormalMode::Normalize).eye_normal(n),
            [0.0; 3]
        );
    }

    #[test]
    fn layout_packs_enabled_units() {
        let mut on = [false; MAX_TEXTURE_UNITS];
        on[2] = true;
        on[MAX_TEXTURE_UNITS - 1] = true;
        let l = VaryingLayout::new(&on);
        assert_eq!(l.texcoord(2), Some(4));
        assert_eq!(l.texcoord(MAX_TEXTURE_UNITS - 1), Some(8));
        assert_eq!(l.texcoord(0), None);
        assert_eq!(l.len(), 12);
    }
}
