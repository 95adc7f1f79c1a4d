//! Evaluators (GL 1.5 §5.1): glMap1 and glMap2 for every target, the
//! enables, glEvalCoord, glMapGrid, glEvalMesh, glEvalPoint and
//! GL_AUTO_NORMAL.
//!
//! A map is a Bézier curve or tensor-product surface over its domain: the
//! parameter u is taken to u' = (u − u1) / (u2 − u1) and the control points
//! R_i are weighted by the Bernstein polynomials of degree order − 1. The
//! values are computed in f64 by de Casteljau's construction, which also
//! gives the partial derivatives GL_AUTO_NORMAL needs.
//!
//! An evaluated vertex is made as if glColor, glNormal, glTexCoord and then
//! glVertex had been called with the maps' values, except that the current
//! colour, normal and texture coordinates keep their values (§5.1: the
//! current values are not changed by evaluation).

use super::{Context, GlError, GlResult};
use parvo::pipeline::Primitive;

/// The most grid steps glEvalMesh puts in one primitive where splitting
/// changes nothing (points, and quad strips between two quads).
const MESH_BATCH: i64 = 1 << 16;

/// The largest map order (GL_MAX_EVAL_ORDER), Mesa's too.
pub const MAX_EVAL_ORDER: usize = 30;

/// What a map's values are (the targets of glMap1 and glMap2, with the
/// MAP1 or MAP2 prefix).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MapTarget {
    /// GL_MAP*_VERTEX_3: x, y, z (w = 1).
    Vertex3,
    /// GL_MAP*_VERTEX_4: x, y, z, w.
    Vertex4,
    /// GL_MAP*_INDEX: a colour index (stored; parvo draws in RGBA, so the
    /// value is not used).
    Index,
    /// GL_MAP*_COLOR_4: r, g, b, a.
    Color4,
    /// GL_MAP*_NORMAL: x, y, z.
    Normal,
    /// GL_MAP*_TEXTURE_COORD_1: s.
    TexCoord1,
    /// GL_MAP*_TEXTURE_COORD_2: s, t.
    TexCoord2,
    /// GL_MAP*_TEXTURE_COORD_3: s, t, r.
    TexCoord3,
    /// GL_MAP*_TEXTURE_COORD_4: s, t, r, q.
    TexCoord4,
}

impl MapTarget {
    /// Every target, in the order of the state arrays.
    pub const ALL: [MapTarget; 9] = [
        MapTarget::Vertex3,
        MapTarget::Vertex4,
        MapTarget::Index,
        MapTarget::Color4,
        MapTarget::Normal,
        MapTarget::TexCoord1,
        MapTarget::TexCoord2,
        MapTarget::TexCoord3,
        MapTarget::TexCoord4,
    ];

    /// The position of the target in [`MapTarget::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }

    /// The values per control point (k of GL 1.5 table 5.1).
    pub fn components(self) -> usize {
        match self {
            MapTarget::Index | MapTarget::TexCoord1 => 1,
            MapTarget::TexCoord2 => 2,
            MapTarget::Vertex3 | MapTarget::Normal | MapTarget::TexCoord3 => 3,
            MapTarget::Vertex4 | MapTarget::Color4 | MapTarget::TexCoord4 => 4,
        }
    }

    /// The single control point of a map before any glMap call (GL 1.5
    /// table 6.20: the initial current value of the attribute).
    fn initial_point(self) -> &'static [f32] {
        match self {
            MapTarget::Vertex3 | MapTarget::TexCoord3 => &[0.0, 0.0, 0.0],
            MapTarget::Vertex4 | MapTarget::TexCoord4 => &[0.0, 0.0, 0.0, 1.0],
            MapTarget::Index => &[1.0],
            MapTarget::Color4 => &[1.0, 1.0, 1.0, 1.0],
            MapTarget::Normal => &[0.0, 0.0, 1.0],
            MapTarget::TexCoord1 => &[0.0],
            MapTarget::TexCoord2 => &[0.0, 0.0],
        }
    }

    fn is_texcoord(self) -> bool {
        matches!(
            self,
            MapTarget::TexCoord1
                | MapTarget::TexCoord2
                | MapTarget::TexCoord3
                | MapTarget::TexCoord4
        )
    }
}

/// A one-dimensional map (glMap1).
#[derive(Debug, Clone, PartialEq)]
pub struct Map1 {
    /// The order (degree + 1), in [1, [`MAX_EVAL_ORDER`]].
    pub order: usize,
    /// The domain [u1, u2] (u1 ≠ u2).
    pub domain: [f32; 2],
    /// `order` control points of the target's k values each, packed.
    pub points: Vec<f32>,
}

/// A two-dimensional map (glMap2).
#[derive(Debug, Clone, PartialEq)]
pub struct Map2 {
    /// The orders in u and in v.
    pub order: [usize; 2],
    /// The domain u1, u2, v1, v2.
    pub domain: [f32; 4],
    /// uorder × vorder control points of k values each, packed with v
    /// varying fastest: point (i, j) starts at (i · vorder + j) · k.
    pub points: Vec<f32>,
}

/// The evaluator state of a context (GL 1.5 table 6.20).
#[derive(Debug, Clone, PartialEq)]
pub struct EvalState {
    /// The one-dimensional maps, by [`MapTarget::index`].
    pub map1: [Map1; 9],
    /// The two-dimensional maps, by [`MapTarget::index`].
    pub map2: [Map2; 9],
    /// GL_MAP1_* enables.
    pub map1_enabled: [bool; 9],
    /// GL_MAP2_* enables.
    pub map2_enabled: [bool; 9],
    /// GL_AUTO_NORMAL.
    pub auto_normal: bool,
    /// glMapGrid1: n, then u1, u2 (GL_MAP1_GRID_SEGMENTS, GL_MAP1_GRID_DOMAIN).
    pub grid1: (i32, [f32; 2]),
    /// glMapGrid2: nu, nv, then u1, u2, v1, v2.
    pub grid2: ([i32; 2], [f32; 4]),
}

impl Default for EvalState {
    fn default() -> Self {
        EvalState {
            map1: MapTarget::ALL.map(|t| Map1 {
                order: 1,
                domain: [0.0, 1.0],
                points: t.initial_point().to_vec(),
            }),
            map2: MapTarget::ALL.map(|t| Map2 {
                order: [1, 1],
                domain: [0.0, 1.0, 0.0, 1.0],
                points: t.initial_point().to_vec(),
            }),
            map1_enabled: [false; 9],
            map2_enabled: [false; 9],
            auto_normal: false,
            grid1: (1, [0.0, 1.0]),
            grid2: ([1, 1], [0.0, 1.0, 0.0, 1.0]),
        }
    }
}

/// How glEvalMesh draws its grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MeshMode {
    /// GL_POINT.
    Point,
    /// GL_LINE.
    Line,
    /// GL_FILL (glEvalMesh2 only).
    Fill,
}

/// A capability of the evaluators (glEnable).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum EvalCap {
    /// GL_MAP1_* of a target.
    Map1(MapTarget),
    /// GL_MAP2_* of a target.
    Map2(MapTarget),
    /// GL_AUTO_NORMAL.
    AutoNormal,
}

impl EvalState {
    /// glEnable / glDisable of an evaluator capability.
    pub(crate) fn set(&mut self, cap: EvalCap, on: bool) {
        match cap {
            EvalCap::Map1(t) => self.map1_enabled[t.index()] = on,
            EvalCap::Map2(t) => self.map2_enabled[t.index()] = on,
            EvalCap::AutoNormal => self.auto_normal = on,
        }
    }

    /// glIsEnabled of an evaluator capability.
    pub(crate) fn enabled(&self, cap: EvalCap) -> bool {
        match cap {
            EvalCap::Map1(t) => self.map1_enabled[t.index()],
            EvalCap::Map2(t) => self.map2_enabled[t.index()],
            EvalCap::AutoNormal => self.auto_normal,
        }
    }

    /// The enabled map of highest precedence among `targets` (the vertex
    /// maps: 4 over 3; the texture maps: 4 over 3 over 2 over 1).
    fn first_enabled(enabled: &[bool; 9], targets: &[MapTarget]) -> Option<MapTarget> {
        targets.iter().copied().find(|t| enabled[t.index()])
    }
}

const VERTEX_MAPS: [MapTarget; 2] = [MapTarget::Vertex4, MapTarget::Vertex3];
const TEXTURE_MAPS: [MapTarget; 4] = [
    MapTarget::TexCoord4,
    MapTarget::TexCoord3,
    MapTarget::TexCoord2,
    MapTarget::TexCoord1,
];

/// De Casteljau's construction on `n` points of `k` values (packed, in
/// `work`, consumed) at parameter `t`: the value, and the derivative with
/// respect to `t` (zero for a single point).
fn de_casteljau(work: &mut [f64], n: usize, k: usize, t: f64) -> ([f64; 4], [f64; 4]) {
    let mut value = [0.0; 4];
    let mut deriv = [0.0; 4];
    // Reduce to two points; their difference times the degree is the
    // derivative, their interpolation the value.
    for level in (2..n).rev() {
        for i in 0..level {
            for c in 0..k {
                let (a, b) = (work[i * k + c], work[(i + 1) * k + c]);
                work[i * k + c] = a + t * (b - a);
            }
        }
    }
    if n == 1 {
        value[..k].copy_from_slice(&work[..k]);
        return (value, deriv);
    }
    let degree = (n - 1) as f64;
    for c in 0..k {
        let (a, b) = (work[c], work[k + c]);
        value[c] = a + t * (b - a);
        deriv[c] = degree * (b - a);
    }
    (value, deriv)
}

impl Map1 {
    /// The value at u and its derivative with respect to u.
    fn eval(&self, k: usize, u: f64) -> ([f64; 4], [f64; 4]) {
        let [u1, u2] = self.domain.map(f64::from);
        let t = (u - u1) / (u2 - u1);
        let mut work = [0.0f64; MAX_EVAL_ORDER * 4];
        for (w, &p) in work.iter_mut().zip(&self.points) {
            *w = p as f64;
        }
        let (v, d) = de_casteljau(&mut work, self.order, k, t);
        (v, d.map(|x| x / (u2 - u1)))
    }
}

impl Map2 {
    /// The value at (u, v) and its partial derivatives with respect to u
    /// and to v.
    fn eval(&self, k: usize, u: f64, v: f64) -> ([f64; 4], [f64; 4], [f64; 4]) {
        let [u1, u2, v1, v2] = self.domain.map(f64::from);
        let (s, t) = ((u - u1) / (u2 - u1), (v - v1) / (v2 - v1));
        let [nu, nv] = self.order;
        // Each row i (fixed u index) reduced along v: its value and its v
        // derivative, as control points of curves in u.
        let mut rows = [0.0f64; MAX_EVAL_ORDER * 4];
        let mut rows_dv = [0.0f64; MAX_EVAL_ORDER * 4];
        let mut work = [0.0f64; MAX_EVAL_ORDER * 4];
        for i in 0..nu {
            let row = &self.points[i * nv * k..(i + 1) * nv * k];
            for (w, &p) in work.iter_mut().zip(row) {
                *w = p as f64;
            }
            let (val, dv) = de_casteljau(&mut work, nv, k, t);
            rows[i * k..(i + 1) * k].copy_from_slice(&val[..k]);
            rows_dv[i * k..(i + 1) * k].copy_from_slice(&dv[..k]);
        }
        let mut w2 = rows;
        let (value, du) = de_casteljau(&mut w2, nu, k, s);
        let (dv, _) = de_casteljau(&mut rows_dv, nu, k, s);
        (value, du.map(|x| x / (u2 - u1)), dv.map(|x| x / (v2 - v1)))
    }
}

/// The grid parameter of step `i` of `n` over [a, b]: exactly `b` at
/// `i = n` (GL 1.5 §5.1).
fn grid_value(i: i32, n: i32, a: f32, b: f32) -> f32 {
    if i == n {
        return b;
    }
    (a as f64 + i as f64 * (b as f64 - a as f64) / n as f64) as f32
}

/// The f32 values of an evaluation.
fn to_f32(v: [f64; 4]) -> [f32; 4] {
    v.map(|x| x as f32)
}

/// The texture coordinates of an evaluated texture map of `k` values, the
/// missing ones as glTexCoord fills them (0, 0, 1).
fn texcoord_of(v: [f64; 4], k: usize) -> [f32; 4] {
    let mut out = [0.0, 0.0, 0.0, 1.0];
    out[..k].copy_from_slice(&to_f32(v)[..k]);
    out
}

impl Context {
    /// glMap1 for `target`: `order` control points of the target's k values
    /// each, point i at `points[i * stride ..]`, over the domain
    /// [u1, u2]. GL_INVALID_VALUE for u1 = u2, an order outside
    /// [1, [`MAX_EVAL_ORDER`]], a stride below k, or `points` too short;
    /// GL_INVALID_OPERATION for a texture map while the active texture unit
    /// is not unit 0 (GL 1.5 §2.7.1 and §5.1), or inside glBegin.
    pub fn map1(
        &mut self,
        target: MapTarget,
        u1: f32,
        u2: f32,
        stride: usize,
        order: i32,
        points: &[f32],
    ) -> GlResult {
        self.command(|c| {
            let k = target.components();
            let order = check_map_args(u1, u2, stride, order, k)?;
            if target.is_texcoord() && c.state.active_unit != 0 {
                return Err(GlError::InvalidOperation);
            }
            if points.len() < (order - 1) * stride + k {
                return Err(GlError::InvalidValue);
            }
            let mut packed = Vec::with_capacity(order * k);
            for i in 0..order {
                packed.extend_from_slice(&points[i * stride..i * stride + k]);
            }
            c.state.eval.map1[target.index()] = Map1 {
                order,
                domain: [u1, u2],
                points: packed,
            };
            Ok(())
        })
    }

    /// glMap2 for `target`: uorder × vorder control points, point (i, j)
    /// at `points[i * ustride + j * vstride ..]`, over [u1, u2] × [v1, v2].
    /// Errors as [`Context::map1`], for each direction.
    #[allow(clippy::too_many_arguments)]
    pub fn map2(
        &mut self,
        target: MapTarget,
        u: (f32, f32, usize, i32),
        v: (f32, f32, usize, i32),
        points: &[f32],
    ) -> GlResult {
        self.command(|c| {
            let k = target.components();
            let (u1, u2, ustride, uorder) = u;
            let (v1, v2, vstride, vorder) = v;
            let uorder = check_map_args(u1, u2, ustride, uorder, k)?;
            let vorder = check_map_args(v1, v2, vstride, vorder, k)?;
            if target.is_texcoord() && c.state.active_unit != 0 {
                return Err(GlError::InvalidOperation);
            }
            if points.len() < (uorder - 1) * ustride + (vorder - 1) * vstride + k {
                return Err(GlError::InvalidValue);
            }
            let mut packed = Vec::with_capacity(uorder * vorder * k);
            for i in 0..uorder {
                for j in 0..vorder {
                    let at = i * ustride + j * vstride;
                    packed.extend_from_slice(&points[at..at + k]);
                }
            }
            c.state.eval.map2[target.index()] = Map2 {
                order: [uorder, vorder],
                domain: [u1, u2, v1, v2],
                points: packed,
            };
            Ok(())
        })
    }

    /// glMapGrid1: `n` steps over [u1, u2]. GL_INVALID_VALUE for n ≤ 0.
    pub fn map_grid1(&mut self, n: i32, u1: f32, u2: f32) -> GlResult {
        self.command(|c| {
            if n <= 0 {
                return Err(GlError::InvalidValue);
            }
            c.state.eval.grid1 = (n, [u1, u2]);
            Ok(())
        })
    }

    /// glMapGrid2: `nu` steps over [u1, u2] and `nv` over [v1, v2].
    /// GL_INVALID_VALUE for nu ≤ 0 or nv ≤ 0.
    pub fn map_grid2(&mut self, nu: i32, u1: f32, u2: f32, nv: i32, v1: f32, v2: f32) -> GlResult {
        self.command(|c| {
            if nu <= 0 || nv <= 0 {
                return Err(GlError::InvalidValue);
            }
            c.state.eval.grid2 = ([nu, nv], [u1, u2, v1, v2]);
            Ok(())
        })
    }

    /// glEvalCoord1 at `u`: the enabled one-dimensional maps make a vertex
    /// (none without GL_MAP1_VERTEX_3 or _4).
    pub fn eval_coord1(&mut self, u: f32) {
        let e = &self.state.eval;
        let Some(vt) = EvalState::first_enabled(&e.map1_enabled, &VERTEX_MAPS) else {
            return;
        };
        let u = u as f64;
        let eval = |t: MapTarget| e.map1[t.index()].eval(t.components(), u).0;
        let position = eval(vt);
        let color = e.map1_enabled[MapTarget::Color4.index()].then(|| eval(MapTarget::Color4));
        let normal = e.map1_enabled[MapTarget::Normal.index()].then(|| eval(MapTarget::Normal));
        let tex = EvalState::first_enabled(&e.map1_enabled, &TEXTURE_MAPS)
            .map(|t| texcoord_of(eval(t), t.components()));
        let position = match vt {
            MapTarget::Vertex4 => to_f32(position),
            _ => {
                let p = to_f32(position);
                [p[0], p[1], p[2], 1.0]
            }
        };
        self.evaluated_vertex(position, color.map(to_f32), normal.map(to_f32), tex);
    }

    /// glEvalCoord2 at (`u`, `v`): the enabled two-dimensional maps make a
    /// vertex; with GL_AUTO_NORMAL its normal is the normalized cross
    /// product of the vertex map's partial derivatives (for
    /// GL_MAP2_VERTEX_4, of the projected point x/w, y/w, z/w).
    pub fn eval_coord2(&mut self, u: f32, v: f32) {
        let e = &self.state.eval;
        let Some(vt) = EvalState::first_enabled(&e.map2_enabled, &VERTEX_MAPS) else {
            return;
        };
        let (u, v) = (u as f64, v as f64);
        let eval = |t: MapTarget| e.map2[t.index()].eval(t.components(), u, v);
        let (p, du, dv) = eval(vt);
        let color = e.map2_enabled[MapTarget::Color4.index()].then(|| eval(MapTarget::Color4).0);
        let mut normal =
            e.map2_enabled[MapTarget::Normal.index()].then(|| to_f32(eval(MapTarget::Normal).0));
        if e.auto_normal {
            normal = Some(auto_normal(vt, p, du, dv));
        }
        let tex = EvalState::first_enabled(&e.map2_enabled, &TEXTURE_MAPS)
            .map(|t| texcoord_of(eval(t).0, t.components()));
        let position = match vt {
            MapTarget::Vertex4 => to_f32(p),
            _ => {
                let p = to_f32(p);
                [p[0], p[1], p[2], 1.0]
            }
        };
        self.evaluated_vertex(position, color.map(to_f32), normal, tex);
    }

    /// A vertex with the evaluated attributes in place of the current ones
    /// (GL 1.5 §5.1), which are then restored.
    fn evaluated_vertex(
        &mut self,
        position: [f32; 4],
        color: Option<[f32; 4]>,
        normal: Option<[f32; 4]>,
        tex: Option<[f32; 4]>,
    ) {
        let saved = (
            self.state.color,
            self.state.normal,
            self.state.units[0].texcoord,
        );
        if let Some([r, g, b, a]) = color {
            self.color4f(r, g, b, a);
        }
        if let Some([x, y, z, _]) = normal {
            self.state.normal = [x, y, z];
        }
        if let Some(t) = tex {
            self.state.units[0].texcoord = t;
        }
        self.vertex4f(position[0], position[1], position[2], position[3]);
        if color.is_some() {
            let [r, g, b, a] = saved.0;
            self.color4f(r, g, b, a);
        }
        self.state.normal = saved.1;
        self.state.units[0].texcoord = saved.2;
    }

    /// glEvalPoint1: glEvalCoord1 at step `i` of the glMapGrid1 grid.
    pub fn eval_point1(&mut self, i: i32) {
        let (n, [u1, u2]) = self.state.eval.grid1;
        self.eval_coord1(grid_value(i, n, u1, u2));
    }

    /// glEvalPoint2: glEvalCoord2 at step (`i`, `j`) of the glMapGrid2 grid.
    pub fn eval_point2(&mut self, i: i32, j: i32) {
        let ([nu, nv], [u1, u2, v1, v2]) = self.state.eval.grid2;
        self.eval_coord2(grid_value(i, nu, u1, u2), grid_value(j, nv, v1, v2));
    }

    /// glEvalMesh1 over steps `i1 ..= i2` of the grid: GL_POINT as
    /// GL_POINTS, GL_LINE as one GL_LINE_STRIP (GL 1.5 §5.1).
    /// GL_INVALID_ENUM for GL_FILL; GL_INVALID_OPERATION inside glBegin.
    pub fn eval_mesh1(&mut self, mode: MeshMode, i1: i32, i2: i32) -> GlResult {
        if self.in_begin() {
            return self.record(Err(GlError::InvalidOperation));
        }
        let prim = match mode {
            MeshMode::Point => Primitive::Points,
            MeshMode::Line => Primitive::LineStrip,
            MeshMode::Fill => return self.record(Err(GlError::InvalidEnum)),
        };
        if prim == Primitive::Points {
            // Points are independent: in batches, so that a huge range
            // never holds more than a batch of vertices.
            let mut a = i1 as i64;
            while a <= i2 as i64 {
                let b = (a + MESH_BATCH - 1).min(i2 as i64);
                self.begin(prim)?;
                for i in a..=b {
                    self.eval_point1(i as i32);
                }
                self.end()?;
                a = b + 1;
            }
            return Ok(());
        }
        self.begin(prim)?;
        for i in i1..=i2 {
            self.eval_point1(i);
        }
        self.end()
    }

    /// glEvalMesh2 over steps `i1 ..= i2` by `j1 ..= j2` of the grid, as
    /// the spec's equivalent code (GL 1.5 §5.1): GL_FILL one GL_QUAD_STRIP
    /// per step of j, of the vertices (i, j), (i, j + 1) for each i;
    /// GL_LINE the strips of constant v, then those of constant u;
    /// GL_POINT one GL_POINTS, j in the outer loop. GL_INVALID_OPERATION
    /// inside glBegin.
    pub fn eval_mesh2(&mut self, mode: MeshMode, i1: i32, i2: i32, j1: i32, j2: i32) -> GlResult {
        if self.in_begin() {
            return self.record(Err(GlError::InvalidOperation));
        }
        match mode {
            MeshMode::Fill => {
                for j in j1..j2 {
                    // A quad strip split where two of its quads meet makes
                    // the same quads: in batches of columns, as points.
                    let mut a = i1 as i64;
                    loop {
                        let b = (a + MESH_BATCH).min(i2 as i64);
                        self.begin(Primitive::QuadStrip)?;
                        for i in a..=b {
                            self.eval_point2(i as i32, j);
                            self.eval_point2(i as i32, j + 1);
                        }
                        self.end()?;
                        if b >= i2 as i64 {
                            break;
                        }
                        a = b;
                    }
                }
            }
            MeshMode::Line => {
                for j in j1..=j2 {
                    self.begin(Primitive::LineStrip)?;
                    for i in i1..=i2 {
                        self.eval_point2(i, j);
                    }
                    self.end()?;
                }
                for i in i1..=i2 {
                    self.begin(Primitive::LineStrip)?;
                    for j in j1..=j2 {
                        self.eval_point2(i, j);
                    }
                    self.end()?;
                }
            }
            MeshMode::Point => {
                self.begin(Primitive::Points)?;
                let mut held = 0;
                for j in j1..=j2 {
                    for i in i1..=i2 {
                        if held == MESH_BATCH {
                            self.end()?;
                            self.begin(Primitive::Points)?;
                            held = 0;
                        }
                        self.eval_point2(i, j);
                        held += 1;
                    }
                }
                self.end()?;
            }
        }
        Ok(())
    }
}

/// GL_AUTO_NORMAL's normal from the vertex map's value `p` and partial
/// derivatives: (∂p/∂u × ∂p/∂v) normalized (zero stays zero). For a
/// four-value map the derivatives are those of (x, y, z) / w, each times
/// w², which leaves the direction unchanged.
fn auto_normal(vt: MapTarget, p: [f64; 4], du: [f64; 4], dv: [f64; 4]) -> [f32; 4] {
    let project = |d: [f64; 4]| -> [f64; 3] {
        if vt == MapTarget::Vertex4 {
            let w = p[3];
            [
                d[0] * w - p[0] * d[3],
                d[1] * w - p[1] * d[3],
                d[2] * w - p[2] * d[3],
            ]
        } else {
            [d[0], d[1], d[2]]
        }
    };
    let (a, b) = (project(du), project(dv));
    let n = [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ];
    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    if len == 0.0 || !len.is_finite() {
        return [n[0] as f32, n[1] as f32, n[2] as f32, 0.0];
    }
    [
        (n[0] / len) as f32,
        (n[1] / len) as f32,
        (n[2] / len) as f32,
        0.0,
    ]
}

/// The checks glMap1 and glMap2 make of one direction's arguments, and the
/// order as a count.
fn check_map_args(u1: f32, u2: f32, stride: usize, order: i32, k: usize) -> GlResult<usize> {
    if u1 == u2 || !(1..=MAX_EVAL_ORDER as i32).contains(&order) || stride < k {
        return Err(GlError::InvalidValue);
    }
    Ok(order as usize)
}

/// What glGetMap asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MapQuery {
    /// GL_COEFF: the control points.
    Coeff,
    /// GL_ORDER: the order (two for a 2D map).
    Order,
    /// GL_DOMAIN: u1, u2 (and v1, v2 for a 2D map).
    Domain,
}

impl Context {
    /// glGetMap of the one-dimensional (`two_d = false`) or two-dimensional
    /// map of `target`: its control points, orders or domain.
    pub fn get_map(
        &mut self,
        two_d: bool,
        target: MapTarget,
        query: MapQuery,
    ) -> GlResult<Vec<f64>> {
        self.command(|c| {
            let e = &c.state.eval;
            let f = |v: &[f32]| v.iter().map(|&x| x as f64).collect::<Vec<_>>();
            Ok(if two_d {
                let m = &e.map2[target.index()];
                match query {
                    MapQuery::Coeff => f(&m.points),
                    MapQuery::Order => vec![m.order[0] as f64, m.order[1] as f64],
                    MapQuery::Domain => f(&m.domain),
                }
            } else {
                let m = &e.map1[target.index()];
                match query {
                    MapQuery::Coeff => f(&m.points),
                    MapQuery::Order => vec![m.order as f64],
                    MapQuery::Domain => f(&m.domain),
                }
            })
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn de_casteljau_matches_bernstein_cubic() {
        // GL 1.5 §5.1: p(u) = Σ B_i^3(u) R_i.
        let pts = [0.0, 1.0, 3.0, 7.0];
        for t in [0.0, 0.25, 0.5, 1.0] {
            let mut work = pts;
            let (v, d) = de_casteljau(&mut work, 4, 1, t);
            let s = 1.0 - t;
            let b = s * s * s * pts[0]
                + 3.0 * s * s * t * pts[1]
                + 3.0 * s * t * t * pts[2]
                + t * t * t * pts[3];
            let db = 3.0
                * (s * s * (pts[1] - pts[0])
                    + 2.0 * s * t * (pts[2] - pts[1])
                    + t * t * (pts[3] - pts[2]));
            assert!((v[0] - b).abs() < 1e-12);
            assert!((d[0] - db).abs() < 1e-12);
        }
    }

    #[test]
    fn grid_ends_exactly() {
        assert_eq!(grid_value(3, 3, 0.1, 0.7), 0.7);
        assert_eq!(grid_value(0, 3, 0.1, 0.7), 0.1);
    }
}
