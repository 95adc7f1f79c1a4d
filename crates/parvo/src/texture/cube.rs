//! Cube-map textures (ARB_texture_cube_map, GL 1.5 §3.8.6) and seamless
//! cube-map filtering (ARB_seamless_cube_map, GL 3.2 §3.8.8).
//!
//! # Storage
//!
//! A cube map is a [`Texture`] made by [`Texture::new_cube`]: its sampling
//! parameters ([`Texture::sampler`]) and mipmap generation are the cube's,
//! its six faces are six mip pyramids ([`CubeFaces`], each face a
//! [`Texture`] whose own levels are the face's images). A face's level is
//! specified exactly as a 2D texture's level is: [`Texture::set_face_level`]
//! with a ready [`Image`] (what glCopyTexImage2D into a face calls, as it
//! calls [`Texture::set_level`] for GL_TEXTURE_2D), [`Texture::upload_face`]
//! from unpacked pixels (glTexImage2D), [`Texture::face_sub_image`]
//! (glTexSubImage2D). Every face image must be square.
//!
//! # Face selection (GL 1.5 §3.8.6, table 3.19)
//!
//! The direction (rx, ry, rz) = (s/q, t/q, r/q) selects the face of its
//! major axis, the coordinate of largest magnitude, and the face's (s, t)
//! are ½(sc/|ma| + 1), ½(tc/|ma| + 1):
//!
//! | major axis | face | sc | tc | ma |
//! |---|---|---|---|---|
//! | +rx | POSITIVE_X | −rz | −ry | rx |
//! | −rx | NEGATIVE_X | +rz | −ry | rx |
//! | +ry | POSITIVE_Y | +rx | +rz | ry |
//! | −ry | NEGATIVE_Y | +rx | −rz | ry |
//! | +rz | POSITIVE_Z | +rx | −ry | rz |
//! | −rz | NEGATIVE_Z | −rx | −ry | rz |
//!
//! The spec leaves ties to the implementation; parvo's rule, a function of
//! (rx, ry, rz) alone ([`major_face`]):
//!
//! - z is the major axis if |rz| ≥ |rx| and |rz| ≥ |ry|; else y if
//!   |ry| ≥ |rx|; else x. Ties therefore go to z over y over x (the order
//!   Direct3D prescribes and Mesa's llvmpipe uses; softpipe prefers x).
//! - The face is the negative one when the major coordinate's sign bit is
//!   set: −0 selects the negative face, +0 the positive one.
//! - A NaN coordinate is never the major axis (its magnitude counts as
//!   less than any other), unless all three are NaN (then z, by the tie
//!   rule); a NaN minor coordinate makes that face coordinate NaN.
//! - When |ma| is 0 (the zero vector) or NaN, both face coordinates are
//!   +∞ ([`face_coords`]), which every wrap mode and filter takes to an edge
//!   texel. No input panics.
//!
//! # Level of detail (GL 1.5 §3.8.8)
//!
//! λ is GL's exact ρ over the face coordinates (s, t), as for a 2D texture
//! of the face's size, from the differences across the pixel's 2x2 quad.
//! When the four pixels of a quad select different faces, each pixel takes
//! the differences of the quad's four directions *projected onto its own
//! face* ([`face_coords`] of the other pixels' directions in that face's
//! frame): the footprint is then measured in the frame the pixel is
//! filtered in, which for a quad on one face is the 2D rule on that face,
//! and across an edge the two sides measure the same cone of directions.
//! A direction at 90° or more from the face (its major coordinate for that
//! face ≤ 0) projects to +∞, so a footprint that spans it picks the coarsest
//! level.
//!
//! # Filters and wrap
//!
//! Without GL_TEXTURE_CUBE_MAP_SEAMLESS each face is filtered as the 2D
//! texture it is, with every min and mag filter, the texture's wrap modes
//! on the face's (s, t), anisotropy and EWA ([`ResolvedSampler`] per face,
//! its SIMD lanes where a group of quads lies on one face).
//!
//! With it (ARB_seamless_cube_map), the wrap modes are ignored: GL_NEAREST
//! takes the face's texel clamped to its edge; GL_LINEAR takes its 2x2
//! taps across the edge from the adjacent face, in that face's orientation
//! (found by folding the cube, [`neighbour_texel`]), and at a corner, where
//! one tap lies off both edges, that tap is the average of the other
//! three, which come from the three faces meeting at the corner. The
//! mipmap filters blend two such levels. Anisotropic probes that leave the
//! face are re-projected onto the cube (their direction selects its face
//! again). EWA is not seamless: with the seamless option on, the EWA area
//! filter gives way to the GL filters (anisotropic ones if
//! GL_TEXTURE_MAX_ANISOTROPY_EXT > 1).

use super::filter::lerp;
use super::lod::Derivatives;
use super::sampler::ResolvedSampler;
use super::simd::texel_to_f32;
use super::{aniso, BaseFormat, FilterKind, Image, MinFilter, Sampler, Texture, MAX_LEVELS};
use crate::cpu::Isa;
use crate::{Error, MAX_TEXTURE_SIZE};

/// GL_MAX_CUBE_MAP_TEXTURE_SIZE: the largest side of a face image, that of
/// a 2D texture.
pub const MAX_CUBE_MAP_TEXTURE_SIZE: u32 = MAX_TEXTURE_SIZE;

/// A face of a cube map, in the order of the GL targets
/// GL_TEXTURE_CUBE_MAP_POSITIVE_X (0x8515) … NEGATIVE_Z (0x851A).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum CubeFace {
    /// GL_TEXTURE_CUBE_MAP_POSITIVE_X.
    PositiveX,
    /// GL_TEXTURE_CUBE_MAP_NEGATIVE_X.
    NegativeX,
    /// GL_TEXTURE_CUBE_MAP_POSITIVE_Y.
    PositiveY,
    /// GL_TEXTURE_CUBE_MAP_NEGATIVE_Y.
    NegativeY,
    /// GL_TEXTURE_CUBE_MAP_POSITIVE_Z.
    PositiveZ,
    /// GL_TEXTURE_CUBE_MAP_NEGATIVE_Z.
    NegativeZ,
}

impl CubeFace {
    /// The six faces in GL's order.
    pub const ALL: [CubeFace; 6] = [
        CubeFace::PositiveX,
        CubeFace::NegativeX,
        CubeFace::PositiveY,
        CubeFace::NegativeY,
        CubeFace::PositiveZ,
        CubeFace::NegativeZ,
    ];

    /// 0 ..= 5 in GL's order: twice the axis (x 0, y 1, z 2), plus 1 for
    /// the negative face.
    #[inline]
    pub fn index(self) -> usize {
        self as usize
    }

    /// The face of [`CubeFace::index`] `i`, `None` past 5.
    #[inline]
    pub fn from_index(i: usize) -> Option<CubeFace> {
        CubeFace::ALL.get(i).copied()
    }
}

/// The six mip pyramids of a cube map, in [`CubeFace`] order. Each face is
/// a [`Texture`] used for its levels only (the cube's sampler applies).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CubeFaces {
    faces: [Texture; 6],
}

impl CubeFaces {
    /// Face +X.
    #[inline]
    pub(super) fn first(&self) -> &Texture {
        &self.faces[0]
    }

    /// GL 1.5 §3.8.10: cube complete — the six base levels exist, square
    /// with a nonzero side, of one size and one base format — and, when the
    /// min filter uses mipmaps, each face mipmap complete (base ≤ max level,
    /// every level base ..= q present with the halved size and the base
    /// format).
    pub(super) fn is_complete(&self, sp: &Sampler) -> bool {
        let base = sp.base_level as usize;
        let (Some(img0), Some(format)) =
            (self.faces[0].level(base), self.faces[0].level_format(base))
        else {
            return false;
        };
        let n = img0.width();
        if n == 0 || img0.height() != n {
            return false;
        }
        let same_base = self.faces.iter().all(|f| {
            matches!((f.level(base), f.level_format(base)),
                (Some(i), Some(fm)) if i.width() == n && i.height() == n && fm == format)
        });
        if !same_base {
            return false;
        }
        if !sp.min_filter.uses_mipmaps() {
            return true;
        }
        if sp.base_level > sp.max_level {
            return false;
        }
        let q = self.faces[0].max_mip_level_with(sp);
        self.faces.iter().all(|f| {
            (base..=q).enumerate().all(|(k, d)| {
                let side = n.checked_shr(k as u32).unwrap_or(0).max(1);
                matches!((f.level(d), f.level_format(d)),
                    (Some(i), Some(fm)) if i.width() == side && i.height() == side && fm == format)
            })
        })
    }
}

/// Checks that a face image is square (ARB_texture_cube_map: GL_INVALID_VALUE).
fn check_square(width: u32, height: u32) -> Result<(), Error> {
    if width != height {
        return Err(Error::InvalidValue(format!(
            "cube map face image {width}x{height} is not square"
        )));
    }
    Ok(())
}

impl Texture {
    /// An empty cube map with the GL initial sampling state (GL's initial
    /// wrap modes are GL_REPEAT for cube maps too; applications usually set
    /// GL_CLAMP_TO_EDGE or turn the seamless option on).
    pub fn new_cube() -> Texture {
        let mut tex = Texture::default();
        tex.cube = Some(Box::default());
        tex
    }

    /// Whether this is a cube map ([`Texture::new_cube`]).
    #[inline]
    pub fn is_cube(&self) -> bool {
        self.cube.is_some()
    }

    /// The levels of face `face` of a cube map, `None` for a 2D texture.
    /// (Its [`Texture::sampler`] is not the cube's and means nothing.)
    pub fn face(&self, face: CubeFace) -> Option<&Texture> {
        self.cube.as_ref().map(|c| &c.faces[face.index()])
    }

    /// The face's levels, mutable, for the face commands below.
    fn face_mut(&mut self, face: CubeFace) -> Result<&mut Texture, Error> {
        match &mut self.cube {
            Some(c) => Ok(&mut c.faces[face.index()]),
            None => Err(Error::InvalidOperation(
                "a cube map face of a texture that is not a cube map".into(),
            )),
        }
    }

    /// Specifies level `level` of face `face` from a ready image: the face
    /// counterpart of [`Texture::set_level`], and what a copy into a face
    /// (glCopyTexImage2D with a GL_TEXTURE_CUBE_MAP_* target) calls.
    ///
    /// Errors: a texture that is not a cube map ([`Error::InvalidOperation`]);
    /// a non-square image or `level ≥ MAX_LEVELS` ([`Error::InvalidValue`]);
    /// a side over GL_MAX_CUBE_MAP_TEXTURE_SIZE ([`Error::InvalidSize`]).
    pub fn set_face_level(
        &mut self,
        face: CubeFace,
        level: usize,
        format: BaseFormat,
        image: Image,
    ) -> Result<(), Error> {
        check_square(image.width(), image.height())?;
        self.face_mut(face)?.set_level(level, format, image)
    }

    /// glTexImage2D with a face target: [`Texture::upload`] into face
    /// `face`. Errors as [`Texture::set_face_level`] and
    /// [`Texture::upload`]; the texture is unchanged on error.
    pub fn upload_face(
        &mut self,
        face: CubeFace,
        level: usize,
        format: BaseFormat,
        width: u32,
        height: u32,
        pixels: Option<&[[f32; 4]]>,
    ) -> Result<(), Error> {
        check_square(width, height)?;
        self.face_mut(face)?
            .upload(level, format, width, height, pixels)
    }

    /// glTexSubImage2D with a face target: [`Texture::sub_image`] of face
    /// `face`. Errors as [`Texture::sub_image`], and
    /// [`Error::InvalidOperation`] for a texture that is not a cube map.
    #[allow(clippy::too_many_arguments)]
    pub fn face_sub_image(
        &mut self,
        face: CubeFace,
        level: usize,
        xoffset: u32,
        yoffset: u32,
        width: u32,
        height: u32,
        pixels: &[[f32; 4]],
    ) -> Result<(), Error> {
        self.face_mut(face)?
            .sub_image(level, xoffset, yoffset, width, height, pixels)
    }

    /// [`Texture::generate_mipmaps`] of one face (GL_GENERATE_MIPMAP after
    /// a change to the face's base level), with the cube's base and max
    /// level. Errors: not a cube map, or the face's base level undefined
    /// ([`Error::InvalidOperation`]).
    pub fn generate_face_mipmaps(
        &mut self,
        face: CubeFace,
        linear_light: bool,
    ) -> Result<(), Error> {
        let sampler = self.sampler;
        let f = self.face_mut(face)?;
        f.sampler = sampler;
        f.generate_mipmaps(linear_light)
    }

    /// glGenerateMipmap(GL_TEXTURE_CUBE_MAP) (GL 3.0 §3.8.8): every face's
    /// levels base + 1 ..= q from its base level. Errors: not a cube map,
    /// or the six base levels not cube complete (GL_INVALID_OPERATION);
    /// nothing changes then.
    pub fn generate_cube_mipmaps(&mut self, linear_light: bool) -> Result<(), Error> {
        let base_only = Sampler {
            min_filter: MinFilter::Nearest,
            ..self.sampler
        };
        let complete = self
            .cube
            .as_ref()
            .is_some_and(|c| c.is_complete(&base_only));
        if !complete {
            return Err(Error::InvalidOperation(
                "glGenerateMipmap of a cube map whose base levels are not cube complete".into(),
            ));
        }
        for face in CubeFace::ALL {
            self.generate_face_mipmaps(face, linear_light)?;
        }
        Ok(())
    }

    /// Samples a cube map in direction `dir` = (rx, ry, rz) with level of
    /// detail `lambda` (log2 ρ on the selected face plus the unit's bias),
    /// without the seamless option: the reference form of what a draw does
    /// per pixel. Resolves the sampling state on every call; transparent
    /// black for a texture that is not a cube map or has no base levels.
    pub fn sample_cube(&self, dir: [f32; 3], lambda: f32) -> [f32; 4] {
        CubeSampler::new(self, 0.0, Isa::Baseline, false)
            .map_or([0.0; 4], |c| c.sample_direction(dir, lambda))
    }
}

/// The face whose major axis `(x, y, z)` has, as a [`CubeFace::index`]:
/// z if |z| ≥ |x| and |z| ≥ |y|, else y if |y| ≥ |x|, else x, a NaN
/// magnitude counting as −1; the negative face when that coordinate's sign
/// bit is set. See the module notes for ties, zeros and NaN.
#[inline(always)]
pub fn major_face(x: f32, y: f32, z: f32) -> u8 {
    // A NaN magnitude loses every comparison (as −1).
    let mag = |v: f32| if v.is_nan() { -1.0 } else { v.abs() };
    let (ax, ay, az) = (mag(x), mag(y), mag(z));
    let z_major = az >= ax && az >= ay;
    let y_major = !z_major && ay >= ax;
    let (axis, major) = if z_major {
        (2u8, z)
    } else if y_major {
        (1, y)
    } else {
        (0, x)
    };
    2 * axis + major.is_sign_negative() as u8
}

/// The coordinates (s, t) of direction `(x, y, z)` on face `face` (a
/// [`CubeFace::index`]) by table 3.19, ½(sc/m + 1) and ½(tc/m + 1) with
/// m the direction's coordinate along the face's outward axis; when m is
/// not positive (the direction is 90° or more from the face, or zero, or
/// NaN) both are +∞. For the face [`major_face`] selects, m = |ma|.
#[inline(always)]
pub fn face_coords(face: u8, x: f32, y: f32, z: f32) -> (f32, f32) {
    let neg = face & 1 == 1;
    let axis = face >> 1;
    // The major component and (sc, tc) of the positive face of the axis.
    let (a, b, c) = if axis == 0 {
        (x, -z, -y)
    } else if axis == 1 {
        (y, x, z)
    } else {
        (z, x, -y)
    };
    // The negative face mirrors sc for x and z, tc for y.
    let m = if neg { -a } else { a };
    let sc = if neg && axis != 1 { -b } else { b };
    let tc = if neg && axis == 1 { -c } else { c };
    let s = (sc / m + 1.0) * 0.5;
    let t = (tc / m + 1.0) * 0.5;
    if m > 0.0 {
        (s, t)
    } else {
        (f32::INFINITY, f32::INFINITY)
    }
}

/// The face [`major_face`] selects and the coordinates on it.
#[inline(always)]
pub fn select(dir: [f32; 3]) -> (CubeFace, f32, f32) {
    let f = major_face(dir[0], dir[1], dir[2]);
    let (s, t) = face_coords(f, dir[0], dir[1], dir[2]);
    (CubeFace::ALL[f as usize], s, t)
}

/// The direction through point (sc, tc) of face `face`'s plane (major
/// coordinate ±1): table 3.19 inverted.
#[inline]
pub fn face_direction(face: u8, sc: f32, tc: f32) -> [f32; 3] {
    match face {
        0 => [1.0, -tc, -sc],
        1 => [-1.0, -tc, sc],
        2 => [sc, 1.0, tc],
        3 => [sc, -1.0, -tc],
        4 => [sc, -tc, 1.0],
        _ => [-sc, -tc, -1.0],
    }
}

/// The texel of an `n` x `n` level that texel (`i`, `j`) of face `face`
/// is when it lies one texel beyond exactly one edge of the face
/// (`i` or `j` in {−1, n}, the other in 0..n): the adjacent face and the
/// texel there, found by folding the cube.
///
/// In units of half a texel, the texel centres of a face lie at odd
/// integers in (−n, n) on its plane at distance n from the centre. The
/// centre beyond an edge is at n + 1 along the minor axis that left the
/// face; folding it over the edge onto the adjacent face puts it at n on
/// that axis and n − 1 on the old major axis, which is exactly the centre
/// of the adjacent face's edge texel in the same row. `None` for a
/// corner (both out) or a texel on the face.
pub fn neighbour_texel(face: u8, i: i32, j: i32, n: i32) -> Option<(u8, i32, i32)> {
    let out = |k: i32| k < 0 || k >= n;
    if out(i) == out(j) {
        return None;
    }
    let (a, b) = (2 * i + 1 - n, 2 * j + 1 - n);
    // The face's point, as integers: table 3.19 inverted with |ma| = n.
    let mut p = match face {
        0 => [n, -b, -a],
        1 => [-n, -b, a],
        2 => [a, n, b],
        3 => [a, -n, -b],
        4 => [a, -b, n],
        _ => [-a, -b, -n],
    };
    let major = (face >> 1) as usize;
    let past = (0..3).find(|&k| p[k].abs() > n)?;
    p[past] = n * p[past].signum();
    p[major] = (n - 1) * p[major].signum();
    let g = 2 * past as u8 + (p[past] < 0) as u8;
    // Table 3.19 on the folded point, m = n, sc and tc odd in (−n, n).
    let (sc, tc) = match g {
        0 => (-p[2], -p[1]),
        1 => (p[2], -p[1]),
        2 => (p[0], p[2]),
        3 => (p[0], -p[2]),
        4 => (p[0], -p[1]),
        _ => (-p[0], -p[1]),
    };
    Some((g, (sc + n - 1) / 2, (tc + n - 1) / 2))
}

/// A cube map's sampling for one draw on one unit: each face's
/// [`ResolvedSampler`] (the cube's parameters over the face's levels) and
/// whether GL_TEXTURE_CUBE_MAP_SEAMLESS is on.
#[derive(Debug, Clone)]
pub struct CubeSampler<'a> {
    faces: [ResolvedSampler<'a>; 6],
    seamless: bool,
    /// The seamless path's filters: GL_LINEAR for the mag and min filter.
    mag_linear: bool,
    min_linear: bool,
    /// The seamless path's anisotropy: the probe cap, when above 1.
    aniso_cap: Option<f32>,
}

impl<'a> CubeSampler<'a> {
    /// Resolves cube map `tex` for a draw on a unit whose LOD bias, clamped
    /// with the texture's, is `unit_bias`, with the draw's instruction set
    /// and the seamless option. `None` when `tex` is not a cube map or a
    /// face has no base level.
    pub fn new(
        tex: &'a Texture,
        unit_bias: f32,
        isa: Isa,
        seamless: bool,
    ) -> Option<CubeSampler<'a>> {
        let cube = tex.cube.as_ref()?;
        let faces = cube
            .faces
            .each_ref()
            .map(|f| ResolvedSampler::for_face(tex, f, unit_bias, isa));
        if faces.iter().any(Option::is_none) {
            return None;
        }
        let sp = &tex.sampler;
        let aniso = aniso::probe_cap(sp.effective_anisotropy());
        Some(CubeSampler {
            faces: faces.map(|f| f.expect("checked above")),
            seamless,
            mag_linear: sp.mag_filter.is_linear(),
            min_linear: matches!(
                sp.min_filter,
                MinFilter::Linear | MinFilter::LinearMipmapNearest | MinFilter::LinearMipmapLinear
            ),
            aniso_cap: (aniso > 1.0).then_some(aniso),
        })
    }

    /// Face `face`'s sampling (a [`CubeFace::index`]).
    #[inline]
    pub fn face(&self, face: usize) -> &ResolvedSampler<'a> {
        &self.faces[face]
    }

    /// The base format of the base levels, which the environment uses.
    #[inline]
    pub fn format(&self) -> BaseFormat {
        self.faces[0].format()
    }

    /// Whether GL_TEXTURE_CUBE_MAP_SEAMLESS applies.
    #[inline]
    pub fn is_seamless(&self) -> bool {
        self.seamless
    }

    /// How each face looks texels up (the same for all six).
    #[inline]
    pub fn kind(&self) -> FilterKind {
        self.faces[0].kind()
    }

    /// The sample in direction `dir` at level of detail `lambda` (log2 ρ
    /// plus the unit's bias; not the footprint filters).
    pub fn sample_direction(&self, dir: [f32; 3], lambda: f32) -> [f32; 4] {
        let f = major_face(dir[0], dir[1], dir[2]);
        let (s, t) = face_coords(f, dir[0], dir[1], dir[2]);
        if self.seamless {
            self.seamless_sample(f, s, t, lambda)
        } else {
            self.faces[f as usize].sample(s, t, lambda)
        }
    }

    /// The derivatives of pixel `i` of a quad whose pixels have directions
    /// `dirs` (pixel k at (k & 1, k >> 1)), on the pixel's face `face`
    /// where its coordinates are `own`: the differences of the four
    /// directions projected onto that face (see the module notes).
    #[inline]
    pub fn derivatives(dirs: &[[f32; 3]; 4], i: usize, face: u8, own: (f32, f32)) -> Derivatives {
        let mut s = [0.0f32; 4];
        let mut t = [0.0f32; 4];
        for k in 0..3 {
            (s[k], t[k]) = if k == i {
                own
            } else {
                face_coords(face, dirs[k][0], dirs[k][1], dirs[k][2])
            };
        }
        Derivatives::from_quad(&s, &t)
    }

    /// Pixel `i` of a quad whose four pixels have directions `dirs`: its
    /// face and coordinates from its own direction, the footprint from
    /// [`CubeSampler::derivatives`], then the face's filters (every one,
    /// anisotropy and EWA included), or the seamless ones.
    pub fn sample_quad_pixel(&self, dirs: &[[f32; 3]; 4], i: usize) -> [f32; 4] {
        let [x, y, z] = dirs[i];
        let f = major_face(x, y, z);
        let (s, t) = face_coords(f, x, y, z);
        let d = CubeSampler::derivatives(dirs, i, f, (s, t));
        if self.seamless {
            self.seamless_footprint(f, s, t, &d)
        } else {
            self.faces[f as usize].sample_footprint(s, t, &d)
        }
    }

    /// The seamless filters with footprint `d` at (s, t) of face `f`:
    /// anisotropic probes when the anisotropy is over 1 and every input is
    /// finite (EXT_texture_filter_anisotropic, as [`aniso`] takes them,
    /// each probe re-projected onto the cube), else λ = log2 ρ plus the
    /// unit's bias.
    fn seamless_footprint(&self, f: u8, s: f32, t: f32, d: &Derivatives) -> [f32; 4] {
        let rs = &self.faces[f as usize];
        let plain = rs.plain_lambda(d);
        let finite = [s, t, d.ds_dx, d.dt_dx, d.ds_dy, d.dt_dy, rs.unit_bias()]
            .iter()
            .all(|v| v.is_finite());
        let Some(cap) = self.aniso_cap.filter(|_| finite) else {
            return self.seamless_sample(f, s, t, plain);
        };
        let [w, h] = rs.base_size();
        let probes = aniso::Probes::new_with_cap(d, w, h, cap);
        if probes.count <= 1 {
            return self.seamless_sample(f, s, t, plain);
        }
        let lambda = probes.lambda + rs.unit_bias();
        let mut sum = [0.0f32; 4];
        for i in 1..=probes.count {
            let o = probes.offset(i);
            let (ps, pt) = (s + o * probes.axis[0], t + o * probes.axis[1]);
            let [x, y, z] = face_direction(f, 2.0 * ps - 1.0, 2.0 * pt - 1.0);
            let g = major_face(x, y, z);
            let (gs, gt) = face_coords(g, x, y, z);
            let texel = self.seamless_sample(g, gs, gt, lambda);
            for (acc, c) in sum.iter_mut().zip(texel) {
                *acc += c;
            }
        }
        let inv = 1.0 / probes.count as f32;
        sum.map(|c| (c * inv).min(1.0))
    }

    /// The seamless sample at (s, t) of face `f` at level of detail
    /// `lambda`: the level or levels GL 1.5 §3.8.9 chooses, each filtered
    /// across the faces ([`CubeSampler::seamless_level`]).
    pub fn seamless_sample(&self, f: u8, s: f32, t: f32, lambda: f32) -> [f32; 4] {
        let (first, second, weight) = self.faces[f as usize].choose_level_numbers(lambda);
        let (k, linear) = match first {
            None => (0, self.mag_linear),
            Some(k) => (k, self.min_linear),
        };
        let a = self.seamless_level(k, linear, f, s, t);
        if weight == 0.0 {
            return a;
        }
        lerp(
            a,
            self.seamless_level(second, self.min_linear, f, s, t),
            weight,
        )
    }

    /// Level base + `k` of the six faces at (s, t) of face `f`: GL_NEAREST
    /// clamped to the face's edge, or GL_LINEAR with the taps off the face
    /// taken from the adjacent faces and a corner tap the mean of the other
    /// three (ARB_seamless_cube_map).
    pub fn seamless_level(&self, k: usize, linear: bool, f: u8, s: f32, t: f32) -> [f32; 4] {
        let k = k.min(MAX_LEVELS - 1);
        let image = |g: u8| self.faces[g as usize].level_image(k);
        let img = image(f);
        let n = img.width();
        if n == 0 {
            return [0.0; 4];
        }
        if !linear {
            let i = super::wrap::clamp_to_edge_nearest(s, n).unwrap_or(0);
            let j = super::wrap::clamp_to_edge_nearest(t, n).unwrap_or(0);
            return texel_to_f32(img.texel(i, j));
        }
        let (i0, a) = seamless_base(s, n);
        let (j0, b) = seamless_base(t, n);
        let n = n as i32;
        let taps = [(i0, j0), (i0 + 1, j0), (i0, j0 + 1), (i0 + 1, j0 + 1)];
        let inside = |i: i32| (0..n).contains(&i);
        let mut texel = [None; 4];
        for (slot, &(i, j)) in texel.iter_mut().zip(&taps) {
            *slot = if inside(i) && inside(j) {
                Some(img.texel(i as u32, j as u32))
            } else {
                neighbour_texel(f, i, j, n).map(|(g, gi, gj)| {
                    // The faces of a complete cube map have one size; an
                    // incomplete one's are clamped into range.
                    let other = image(g);
                    let (w, h) = (other.width(), other.height());
                    if w == 0 || h == 0 {
                        return [0; 4];
                    }
                    other.texel((gi as u32).min(w - 1), (gj as u32).min(h - 1))
                })
            };
        }
        let w = [(1.0 - a) * (1.0 - b), a * (1.0 - b), (1.0 - a) * b, a * b];
        if let [Some(t0), Some(t1), Some(t2), Some(t3)] = texel {
            return super::simd::blend4(&[t0, t1, t2, t3], &w);
        }
        // A corner: the missing tap is the mean of the three that exist.
        let mut c = [[0.0f32; 4]; 4];
        let mut corner = 0;
        for (k, tx) in texel.iter().enumerate() {
            match tx {
                Some(tx) => c[k] = texel_to_f32(*tx),
                None => corner = k,
            }
        }
        let [o0, o1, o2] = [(corner + 1) % 4, (corner + 2) % 4, (corner + 3) % 4];
        c[corner] = std::array::from_fn(|ch| (c[o0][ch] + c[o1][ch] + c[o2][ch]) / 3.0);
        std::array::from_fn(|ch| {
            (w[0] * c[0][ch] + w[1] * c[1][ch] + w[2] * c[2][ch] + w[3] * c[3][ch]).min(1.0)
        })
    }
}

/// GL_LINEAR's first tap and weight along one axis of an `n`-texel face
/// for the seamless filter: u = clamp(s·n, 0, n) − ½ (NaN as 0), the tap
/// ⌊u⌋ in −1 ..= n − 1 and the weight u − ⌊u⌋ of the next.
#[inline]
fn seamless_base(s: f32, n: u32) -> (i32, f32) {
    let u = (s * n as f32).max(0.0).min(n as f32) - 0.5;
    let f = super::wrap::floor(u);
    (f as i32, u - f)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::{MagFilter, Wrap};

    const FACES: [&str; 6] = ["+X", "-X", "+Y", "-Y", "+Z", "-Z"];

    /// GL 1.5 §3.8.6, table 3.19: the face and (s, t) of directions at the
    /// centre, towards each edge and at each corner of every face.
    #[test]
    fn face_selection_follows_table_3_19() {
        // (direction, face, s, t)
        let cases: [([f32; 3], usize, f32, f32); 12] = [
            ([1.0, 0.0, 0.0], 0, 0.5, 0.5),
            ([1.0, 0.5, -0.5], 0, 0.75, 0.25),
            ([-1.0, 0.5, -0.5], 1, 0.25, 0.25),
            ([-1.0, -0.5, 0.25], 1, 0.625, 0.75),
            ([0.5, 2.0, -1.0], 2, 0.625, 0.25),
            ([0.5, 1.0, 0.5], 2, 0.75, 0.75),
            ([0.5, -2.0, -1.0], 3, 0.625, 0.75),
            ([-0.5, -1.0, 0.5], 3, 0.25, 0.25),
            ([0.5, 0.5, 1.0], 4, 0.75, 0.25),
            ([-0.5, -0.25, 1.0], 4, 0.25, 0.625),
            ([0.5, 0.5, -1.0], 5, 0.25, 0.25),
            ([-0.5, -0.25, -2.0], 5, 0.625, 0.5625),
        ];
        for (dir, face, s, t) in cases {
            let (f, gs, gt) = select(dir);
            assert_eq!((f.index(), gs, gt), (face, s, t), "{dir:?}");
        }
        // Scaling by a positive factor changes nothing; the face's centre
        // is (½, ½).
        for (k, name) in FACES.iter().enumerate() {
            let axis = k / 2;
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            let mut d = [0.0f32; 3];
            d[axis] = sign * 3.5;
            assert_eq!(select(d), (CubeFace::ALL[k], 0.5, 0.5), "{name}");
        }
    }

    /// GL 1.5 §3.8.6: near each edge and corner, the face of the larger
    /// coordinate, s or t within a hair of 0 or 1; every face's four edges.
    #[test]
    fn near_edges_and_corners() {
        let e = 1.0 - 1e-6;
        for k in 0..6u8 {
            for (sc, tc) in [(e, 0.0), (-e, 0.0), (0.0, e), (0.0, -e), (e, e), (-e, e)] {
                let d = face_direction(k, sc, tc);
                let (f, s, t) = select(d);
                assert_eq!(f.index() as u8, k, "{} {sc} {tc}", FACES[k as usize]);
                assert!((s - (sc + 1.0) / 2.0).abs() < 1e-6 && (t - (tc + 1.0) / 2.0).abs() < 1e-6);
            }
        }
        // Just past an edge of +Z towards +X: +X, at its s = 0 edge... and
        // the corner of +X, +Y, +Z from three sides.
        assert_eq!(select([1.0, 0.0, 1.0 - 1e-6]).0, CubeFace::PositiveX);
        assert_eq!(select([1.0 - 1e-6, 0.0, 1.0]).0, CubeFace::PositiveZ);
        assert_eq!(select([1.0, 1.0 - 1e-6, 1.0 - 1e-6]).0, CubeFace::PositiveX);
        assert_eq!(select([1.0 - 1e-6, 1.0, 1.0 - 1e-6]).0, CubeFace::PositiveY);
    }

    /// GL 1.5 §3.8.6 leaves ties to the implementation: parvo's rule is z
    /// over y over x, the sign bit picks the face (−0 is negative); zero,
    /// NaN and infinite vectors select a defined face and never panic.
    #[test]
    fn ties_zeros_nan_and_infinities() {
        let f = |d: [f32; 3]| select(d).0;
        assert_eq!(f([1.0, 1.0, 1.0]), CubeFace::PositiveZ);
        assert_eq!(f([1.0, -1.0, 0.5]), CubeFace::NegativeY);
        assert_eq!(f([-2.0, 0.0, 2.0]), CubeFace::PositiveZ);
        assert_eq!(f([-2.0, 0.0, -2.0]), CubeFace::NegativeZ);
        assert_eq!(f([-3.0, 3.0, 1.0]), CubeFace::PositiveY);
        assert_eq!(f([0.0, 0.0, 0.0]), CubeFace::PositiveZ);
        assert_eq!(f([0.0, 0.0, -0.0]), CubeFace::NegativeZ);
        assert_eq!(f([-0.0, -0.0, -0.0]), CubeFace::NegativeZ);
        assert_eq!(f([-1.0, 0.0, -0.0]), CubeFace::NegativeX);
        assert_eq!(f([0.0, -0.0, 0.0]), CubeFace::PositiveZ);
        // The zero vector: +∞ coordinates.
        assert_eq!(
            select([0.0; 3]),
            (CubeFace::PositiveZ, f32::INFINITY, f32::INFINITY)
        );
        let nan = f32::NAN;
        assert_eq!(f([nan, 0.5, 0.2]), CubeFace::PositiveY);
        assert_eq!(f([0.1, nan, 0.2]), CubeFace::PositiveZ);
        assert_eq!(f([0.3, 0.5, nan]), CubeFace::PositiveY);
        assert_eq!(f([nan, nan, nan]), CubeFace::PositiveZ);
        assert_eq!(f([nan, nan, -nan]), CubeFace::NegativeZ);
        assert_eq!(f([nan, -2.0, nan]), CubeFace::NegativeY);
        assert_eq!(select([nan; 3]).1, f32::INFINITY);
        let inf = f32::INFINITY;
        assert_eq!(f([inf, 1.0, 1.0]), CubeFace::PositiveX);
        assert_eq!(f([1.0, -inf, inf]), CubeFace::PositiveZ);
        let (_, s, t) = select([inf, 1.0, 1.0]);
        assert_eq!((s, t), (0.5, 0.5));
        let (_, s, t) = select([1.0, -inf, inf]);
        assert!(s == 0.5 && t.is_nan());
        let (_, s, _) = select([1e-45, 0.0, 0.0]);
        assert_eq!(s, 0.5);
        // Every combination of special values: a face in range.
        let special = [0.0, -0.0, 1.0, -1.0, nan, inf, -inf, 1e38, -1e-45];
        for &x in &special {
            for &y in &special {
                for &z in &special {
                    assert!(major_face(x, y, z) < 6);
                }
            }
        }
    }

    /// ARB_seamless_cube_map's adjacent texels, by folding: every texel one
    /// beyond an edge of every face of a 4x4 level
    /// maps to an edge texel of the face across that edge, whose own
    /// neighbour across the same edge is the texel we came from, and whose
    /// texel centre is the nearest one on the cube.
    #[test]
    fn neighbour_texels_fold_the_cube() {
        let n = 4;
        for f in 0..6u8 {
            for k in 0..n {
                for (i, j, back) in [
                    (-1, k, (0, k)),
                    (n, k, (n - 1, k)),
                    (k, -1, (k, 0)),
                    (k, n, (k, n - 1)),
                ] {
                    let (g, gi, gj) = neighbour_texel(f, i, j, n).unwrap();
                    assert_ne!(g, f);
                    assert!((0..n).contains(&gi) && (0..n).contains(&gj));
                    assert!(gi == 0 || gi == n - 1 || gj == 0 || gj == n - 1);
                    // The folded texel centre's direction lies on the face
                    // g, next to the edge shared with f.
                    let centre = |face: u8, i: i32, j: i32| {
                        let sc = (2 * i + 1 - n) as f32 / n as f32;
                        let tc = (2 * j + 1 - n) as f32 / n as f32;
                        face_direction(face, sc, tc)
                    };
                    let dg = centre(g, gi, gj);
                    assert_eq!(major_face(dg[0], dg[1], dg[2]), g);
                    let df = centre(f, back.0, back.1);
                    let dist: f32 = (0..3).map(|c| (dg[c] - df[c]).abs()).sum();
                    // Across the edge the two centres are 1/n + 1/n apart
                    // along the cube's surface, one axis each.
                    assert!(
                        (dist - 2.0 / n as f32).abs() < 1e-6,
                        "{f} ({i}, {j}) -> {g} ({gi}, {gj})"
                    );
                }
            }
        }
        assert_eq!(neighbour_texel(0, -1, -1, 4), None);
        assert_eq!(neighbour_texel(0, 1, 2, 4), None);
        // n = 1: every face's four neighbours are the four faces around it.
        for f in 0..6u8 {
            let mut around: Vec<u8> = [(-1, 0), (1, 0), (0, -1), (0, 1)]
                .iter()
                .map(|&(i, j)| neighbour_texel(f, i, j, 1).unwrap())
                .map(|(g, gi, gj)| {
                    assert_eq!((gi, gj), (0, 0));
                    g
                })
                .collect();
            around.sort();
            let mut want: Vec<u8> = (0..6).filter(|&g| g >> 1 != f >> 1).collect();
            want.sort();
            assert_eq!(around, want, "{}", FACES[f as usize]);
        }
    }

    /// A cube map whose six faces are each a flat colour per level (face
    /// k, level l: red 40k + 10l), `n` x `n` down to 1x1.
    pub(crate) fn flat_cube(n: u32) -> Texture {
        let mut tex = Texture::new_cube();
        for face in CubeFace::ALL {
            let mut side = n;
            let mut level = 0;
            loop {
                let v = (40 * face.index() + 10 * level) as f32 / 255.0;
                let px = vec![[v, 0.5, 0.25, 1.0]; (side * side) as usize];
                tex.upload_face(face, level, BaseFormat::Rgba, side, side, Some(&px))
                    .unwrap();
                if side == 1 {
                    break;
                }
                side /= 2;
                level += 1;
            }
        }
        tex
    }

    /// GL 1.5 §3.8.10: cube completeness — six square base levels of one
    /// size and format; with a mipmap filter every face mipmap complete;
    /// face images must be square (GL_INVALID_VALUE).
    #[test]
    fn cube_completeness() {
        let mut tex = flat_cube(4);
        assert!(tex.is_cube() && tex.is_complete());
        assert_eq!(tex.max_mip_level(), 2);
        assert_eq!(tex.base_format(), Some(BaseFormat::Rgba));
        // A missing level on one face: incomplete for mipmaps only.
        let mut holes = Texture::new_cube();
        for face in CubeFace::ALL {
            holes
                .upload_face(face, 0, BaseFormat::Rgb, 4, 4, None)
                .unwrap();
        }
        assert!(!holes.is_complete());
        holes.sampler.min_filter = MinFilter::Linear;
        assert!(holes.is_complete());
        // Different sizes or formats across faces.
        let mut sizes = holes.clone();
        sizes
            .upload_face(CubeFace::NegativeZ, 0, BaseFormat::Rgb, 2, 2, None)
            .unwrap();
        assert!(!sizes.is_complete());
        let mut formats = holes.clone();
        formats
            .upload_face(CubeFace::PositiveY, 0, BaseFormat::Luminance, 4, 4, None)
            .unwrap();
        assert!(!formats.is_complete());
        // Five faces only.
        let mut five = Texture::new_cube();
        five.sampler.min_filter = MinFilter::Nearest;
        for face in &CubeFace::ALL[..5] {
            five.upload_face(*face, 0, BaseFormat::Rgb, 4, 4, None)
                .unwrap();
        }
        assert!(!five.is_complete());
        // Non-square: refused, the face unchanged.
        assert!(matches!(
            tex.upload_face(CubeFace::PositiveX, 0, BaseFormat::Rgba, 4, 2, None),
            Err(Error::InvalidValue(_))
        ));
        assert!(matches!(
            tex.set_face_level(
                CubeFace::PositiveX,
                1,
                BaseFormat::Rgba,
                Image::filled(2, 1, [0; 4])
            ),
            Err(Error::InvalidValue(_))
        ));
        assert!(tex.is_complete());
        // Sampling an incomplete cube map (faces of different sizes, one
        // empty) never panics, seamless or not.
        for seamless in [false, true] {
            let c = CubeSampler::new(&sizes, 0.0, Isa::Baseline, seamless).unwrap();
            for k in 0..200 {
                let a = k as f32 * 0.37;
                let dir = [a.cos(), (a * 1.7).sin(), (a * 0.3).cos() - 0.5];
                for l in [-1.0, 0.5, 3.0] {
                    c.sample_direction(dir, l);
                    for linear in [false, true] {
                        c.seamless_level(0, linear, (k % 6) as u8, 1.0, (k as f32 / 200.0).fract());
                    }
                }
            }
        }
        // Empty faces are incomplete.
        let mut empty = Texture::new_cube();
        empty.sampler.min_filter = MinFilter::Nearest;
        for face in CubeFace::ALL {
            empty
                .upload_face(face, 0, BaseFormat::Rgb, 0, 0, None)
                .unwrap();
        }
        assert!(!empty.is_complete());
        // Base/max level: a mipmap filter with base > max is incomplete.
        tex.sampler.base_level = 2;
        tex.sampler.max_level = 1;
        assert!(!tex.is_complete());
        tex.sampler.base_level = 1;
        tex.sampler.max_level = 1000;
        assert!(tex.is_complete());
        // Face operations on a 2D texture, 2D operations on a cube.
        let mut flat = Texture::new();
        assert!(matches!(
            flat.upload_face(CubeFace::PositiveX, 0, BaseFormat::Rgb, 1, 1, None),
            Err(Error::InvalidOperation(_))
        ));
        assert!(flat.face(CubeFace::PositiveX).is_none());
        assert_eq!(Texture::new_cube().sample(0.5, 0.5, 0.0), [0.0; 4]);
    }

    /// glGenerateMipmap on a cube (GL 3.0 §3.8.8): every face, from its base
    /// level, with the cube's base level; refused (GL_INVALID_OPERATION)
    /// unless the base levels are cube complete.
    #[test]
    fn cube_mipmap_generation() {
        let mut tex = Texture::new_cube();
        for face in CubeFace::ALL {
            let v = face.index() as f32 / 5.0;
            tex.upload_face(face, 0, BaseFormat::Rgba, 8, 8, Some(&[[v, v, v, 1.0]; 64]))
                .unwrap();
        }
        assert!(!tex.is_complete());
        tex.generate_cube_mipmaps(false).unwrap();
        assert!(tex.is_complete());
        for face in CubeFace::ALL {
            let f = tex.face(face).unwrap();
            assert_eq!(f.level(3).unwrap().width(), 1);
            assert_eq!(
                f.level(3).unwrap().texels()[0],
                f.level(0).unwrap().texels()[0]
            );
        }
        let mut partial = Texture::new_cube();
        partial
            .upload_face(CubeFace::PositiveX, 0, BaseFormat::Rgba, 8, 8, None)
            .unwrap();
        assert!(matches!(
            partial.generate_cube_mipmaps(false),
            Err(Error::InvalidOperation(_))
        ));
        assert!(partial
            .face(CubeFace::PositiveX)
            .unwrap()
            .level(1)
            .is_none());
    }

    /// GL 1.5 §3.8.8–3.8.9 on a cube: every min and mag filter on a
    /// flat-per-level cube, the face's colour and the spec's level choice,
    /// per face, with and without the seamless option.
    #[test]
    fn every_filter_reads_the_selected_face_and_level() {
        let mut tex = flat_cube(8);
        let red = |face: usize, level: usize| (40 * face + 10 * level) as f32 / 255.0;
        // Off-centre directions, and for the seamless filters (whose
        // coarse levels blend the adjacent faces in) the face centres.
        let off_centre: [[f32; 3]; 6] = [
            [1.0, 0.2, -0.3],
            [-1.0, -0.1, 0.4],
            [0.3, 1.0, 0.1],
            [-0.2, -1.0, 0.3],
            [0.1, 0.3, 1.0],
            [-0.4, 0.2, -1.0],
        ];
        let centres: [[f32; 3]; 6] = std::array::from_fn(|k| face_direction(k as u8, 0.0, 0.0));
        for min in [
            MinFilter::Nearest,
            MinFilter::Linear,
            MinFilter::NearestMipmapNearest,
            MinFilter::LinearMipmapNearest,
            MinFilter::NearestMipmapLinear,
            MinFilter::LinearMipmapLinear,
        ] {
            for mag in [MagFilter::Nearest, MagFilter::Linear] {
                tex.sampler.min_filter = min;
                tex.sampler.mag_filter = mag;
                for seamless in [false, true] {
                    let c = CubeSampler::new(&tex, 0.0, Isa::Baseline, seamless).unwrap();
                    let dirs = if seamless { &centres } else { &off_centre };
                    for (face, dir) in dirs.iter().enumerate() {
                        let at = |l: f32| c.sample_direction(*dir, l)[0];
                        assert!((at(-1.0) - red(face, 0)).abs() < 1e-6);
                        let want = match min {
                            MinFilter::Nearest | MinFilter::Linear => red(face, 0),
                            MinFilter::NearestMipmapNearest | MinFilter::LinearMipmapNearest => {
                                red(face, 2)
                            }
                            _ => 0.75 * red(face, 2) + 0.25 * red(face, 3),
                        };
                        assert!(
                            (at(2.25) - want).abs() < 1e-6,
                            "{min:?} {mag:?} {seamless} {face}"
                        );
                        // Beyond the last level.
                        let last = if min.uses_mipmaps() {
                            red(face, 3)
                        } else {
                            red(face, 0)
                        };
                        assert!(
                            (at(9.0) - last).abs() < 1e-6,
                            "{min:?} {mag:?} {seamless} {face} {}",
                            at(9.0) * 255.0
                        );
                    }
                }
            }
        }
    }

    /// [`ResolvedSampler::choose_level_numbers`] names the levels
    /// [`ResolvedSampler::choose_levels`] reads (GL 1.5 §3.8.9), for every
    /// min filter.
    #[test]
    fn level_numbers_agree_with_choose_levels() {
        use crate::texture::sampler::LevelChoice;
        let mut tex = crate::texture::aniso::tests::pyramid(32, |i, j| ((i + j) % 2) as f32);
        for min in [
            MinFilter::Nearest,
            MinFilter::NearestMipmapNearest,
            MinFilter::LinearMipmapNearest,
            MinFilter::NearestMipmapLinear,
            MinFilter::LinearMipmapLinear,
        ] {
            tex.sampler.min_filter = min;
            tex.sampler.mag_filter = MagFilter::Linear;
            let rs = ResolvedSampler::new(&tex, 0.0).unwrap();
            for k in -40..80 {
                let l = k as f32 * 0.13;
                let (first, second, w) = rs.choose_level_numbers(l);
                let image = |n: Option<usize>| match n {
                    None => rs.level_image(0),
                    Some(k) => rs.level_image(k),
                };
                match rs.choose_levels(l) {
                    LevelChoice::One(level) => {
                        assert_eq!(w, 0.0);
                        assert!(std::ptr::eq(level.image(), image(first)), "{min:?} {l}");
                        assert_eq!(
                            level.is_linear(),
                            first.is_none()
                                || min == MinFilter::LinearMipmapNearest
                                || min == MinFilter::LinearMipmapLinear
                        );
                    }
                    LevelChoice::Two {
                        first: a,
                        second: b,
                        weight,
                    } => {
                        assert_eq!(weight, w);
                        assert!(std::ptr::eq(a.image(), image(first)));
                        assert!(std::ptr::eq(b.image(), rs.level_image(second)));
                    }
                }
            }
        }
    }

    /// ARB_seamless_cube_map at face edges against hand-computed texels: a
    /// 2x2 cube whose texels are all distinct, sampled at points whose
    /// bilinear taps cross an edge and a corner; without the option, the
    /// taps clamp to the face's edge (GL_CLAMP_TO_EDGE).
    #[test]
    fn seamless_edges_and_corners_against_hand_computed_texels() {
        let mut tex = Texture::new_cube();
        // Face k, texel (i, j): red 100 + 30k + 10j + 5i (out of 255).
        let texel = |k: usize, i: usize, j: usize| (100 + 30 * k + 10 * j + 5 * i) as f32 / 255.0;
        for face in CubeFace::ALL {
            let k = face.index();
            let px: Vec<[f32; 4]> = (0..4)
                .map(|p| [texel(k, p % 2, p / 2), 0.0, 0.0, 1.0])
                .collect();
            tex.upload_face(face, 0, BaseFormat::Rgba, 2, 2, Some(&px))
                .unwrap();
        }
        tex.sampler.min_filter = MinFilter::Linear;
        tex.sampler.mag_filter = MagFilter::Linear;
        tex.sampler.wrap_s = Wrap::ClampToEdge;
        tex.sampler.wrap_t = Wrap::ClampToEdge;
        let seamless = CubeSampler::new(&tex, 0.0, Isa::Baseline, true).unwrap();
        let per_face = CubeSampler::new(&tex, 0.0, Isa::Baseline, false).unwrap();
        let red = |c: [f32; 4]| c[0];
        let q = |v: f32| (v * 255.0).round();

        // +X at s = 1 (its edge with −Z), t = ¼ (row 0's centre): u = 1.5,
        // taps i = 1 and 2 (off the face) with weight ½ each, row 0 only.
        let got = red(seamless.seamless_level(0, true, 0, 1.0, 0.25));
        // Tap (2, 0) of +X is −Z's texel (0, 0) (folding: +X's s = 1 edge
        // is −Z's s = 0 edge, rows kept).
        let want = 0.5 * texel(0, 1, 0) + 0.5 * texel(5, 0, 0);
        assert_eq!(q(got), q(want));
        assert_eq!(neighbour_texel(0, 2, 0, 2), Some((5, 0, 0)));
        // Without the option: the edge texel twice.
        assert_eq!(
            q(red(per_face.face(0).sample(1.0, 0.25, -1.0))),
            q(texel(0, 1, 0))
        );

        // +Y (sc = rx, tc = rz) at t = 1 is rz = +1, its edge with +Z
        // (sc = rx, tc = −ry), whose t = 0 edge is ry = +1: tap (i, 2) of +Y
        // is +Z's (i, 0).
        assert_eq!(neighbour_texel(2, 0, 2, 2), Some((4, 0, 0)));
        assert_eq!(neighbour_texel(2, 1, 2, 2), Some((4, 1, 0)));
        let got = red(seamless.seamless_level(0, true, 2, 0.25, 1.0));
        assert_eq!(q(got), q(0.5 * texel(2, 0, 1) + 0.5 * texel(4, 0, 0)));

        // The corner of +X, +Y and −Z: +X at s = 1, t = 0 (ry = +1 is +X's
        // t = 0 edge, rz = −1 its s = 1 edge): taps (1, −1), (2, −1), (1, 0),
        // (2, 0) with weights ¼ each; (2, −1) is off both edges and is the
        // mean of the other three.
        let a = texel(0, 1, 0);
        let (gb, bi, bj) = neighbour_texel(0, 2, 0, 2).unwrap();
        let (gc, ci, cj) = neighbour_texel(0, 1, -1, 2).unwrap();
        assert_eq!((gb, gc), (5, 2));
        let b = texel(gb as usize, bi as usize, bj as usize);
        let c = texel(gc as usize, ci as usize, cj as usize);
        let corner = (a + b + c) / 3.0;
        let got = red(seamless.seamless_level(0, true, 0, 1.0, 0.0));
        assert!((got - 0.25 * (a + b + c + corner)).abs() < 1e-6, "{got}");
        // The three texels meeting at the corner are the +X, −Z and +Y
        // corner texels there: +X (1, 0), −Z (0, 0), +Y (1, 0).
        assert_eq!((bi, bj, ci, cj), (0, 0, 1, 0));

        // Seamless is continuous across the edge: +X at s = 1 and −Z at
        // s = 0, same t, give the same colour.
        let t = 0.3;
        let x_side = seamless.seamless_level(0, true, 0, 1.0, t);
        let z_side = seamless.seamless_level(0, true, 5, 0.0, t);
        assert_eq!(x_side.map(q), z_side.map(q));
        // GL_NEAREST never leaves the face.
        assert_eq!(
            q(red(seamless.seamless_level(0, false, 0, 1.0, 0.0))),
            q(texel(0, 1, 0))
        );
    }
}
