//! Vertex specification: glBegin/glEnd with the current attributes
//! (GL 1.5 §2.6–2.7) and vertex arrays (§2.8).

use super::{Context, GlError, GlResult};
use parvo::pipeline::{Primitive, VertexInput};
use parvo::MAX_TEXTURE_UNITS;

impl Context {
    /// glBegin: GL_INVALID_OPERATION inside another glBegin.
    pub fn begin(&mut self, mode: Primitive) -> GlResult {
        self.command(|c| {
            let mut vertices = std::mem::take(&mut c.spare_vertices);
            vertices.clear();
            c.edge_flags.clear();
            c.begin = Some((mode, vertices));
            c.state.lighting.begin();
            Ok(())
        })
    }

    /// glEnd: draws the vertices since glBegin. GL_INVALID_OPERATION
    /// without a glBegin.
    pub fn end(&mut self) -> GlResult {
        let r = match self.begin.take() {
            None => Err(GlError::InvalidOperation),
            Some((mode, vertices)) => {
                self.draw(mode, &vertices);
                self.state.lighting.end();
                self.spare_vertices = vertices;
                Ok(())
            }
        };
        self.record(r)
    }

    /// The vertex the current attributes make at `position`.
    fn current_vertex(&self, position: [f32; 4]) -> VertexInput {
        let s = &self.state;
        VertexInput {
            position,
            color: s.color,
            normal: s.normal,
            texcoords: std::array::from_fn(|u| s.units[u].texcoord),
            tangent: s.tangent,
            fog_coord: s.fragops.fog.coord,
            secondary_color: s.fragops.secondary_color,
        }
    }

    /// glVertex4f. Outside glBegin/glEnd it has no effect (GL leaves it
    /// undefined).
    pub fn vertex4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        let v = self.current_vertex([x, y, z, w]);
        if let Some((_, vertices)) = &mut self.begin {
            vertices.push(v);
            self.edge_flags.push(self.state.raster.edge_flag);
        }
    }

    /// glVertex2f.
    pub fn vertex2f(&mut self, x: f32, y: f32) {
        self.vertex4f(x, y, 0.0, 1.0)
    }

    /// glVertex3f.
    pub fn vertex3f(&mut self, x: f32, y: f32, z: f32) {
        self.vertex4f(x, y, z, 1.0)
    }

    /// glVertex2d.
    pub fn vertex2d(&mut self, x: f64, y: f64) {
        self.vertex4f(x as f32, y as f32, 0.0, 1.0)
    }

    /// glVertex3d.
    pub fn vertex3d(&mut self, x: f64, y: f64, z: f64) {
        self.vertex4f(x as f32, y as f32, z as f32, 1.0)
    }

    /// glVertex4d.
    pub fn vertex4d(&mut self, x: f64, y: f64, z: f64, w: f64) {
        self.vertex4f(x as f32, y as f32, z as f32, w as f32)
    }

    /// glMultiTexCoord4f for unit `unit` (0-based): GL_INVALID_ENUM for a
    /// unit past GL_MAX_TEXTURE_UNITS.
    pub fn multi_tex_coord4f(&mut self, unit: usize, s: f32, t: f32, r: f32, q: f32) -> GlResult {
        let res = if unit < MAX_TEXTURE_UNITS {
            self.state.units[unit].texcoord = [s, t, r, q];
            Ok(())
        } else {
            Err(GlError::InvalidEnum)
        };
        self.record(res)
    }

    /// glTexCoord4f (unit 0).
    pub fn tex_coord4f(&mut self, s: f32, t: f32, r: f32, q: f32) {
        self.state.units[0].texcoord = [s, t, r, q];
    }

    /// glTexCoord1f.
    pub fn tex_coord1f(&mut self, s: f32) {
        self.tex_coord4f(s, 0.0, 0.0, 1.0)
    }

    /// glTexCoord2f.
    pub fn tex_coord2f(&mut self, s: f32, t: f32) {
        self.tex_coord4f(s, t, 0.0, 1.0)
    }

    /// glTexCoord3f.
    pub fn tex_coord3f(&mut self, s: f32, t: f32, r: f32) {
        self.tex_coord4f(s, t, r, 1.0)
    }

    /// glTexCoord2d.
    pub fn tex_coord2d(&mut self, s: f64, t: f64) {
        self.tex_coord4f(s as f32, t as f32, 0.0, 1.0)
    }

    /// glTexCoord4d.
    pub fn tex_coord4d(&mut self, s: f64, t: f64, r: f64, q: f64) {
        self.tex_coord4f(s as f32, t as f32, r as f32, q as f32)
    }

    /// glColor4f. GL 1.5 §2.14 clamps colours to [0, 1] when they are used;
    /// the current colour keeps the value given. With GL_COLOR_MATERIAL
    /// enabled it also goes into the tracked material components.
    pub fn color4f(&mut self, r: f32, g: f32, b: f32, a: f32) {
        self.state.color = [r, g, b, a];
        self.state.lighting.track_color(self.state.color);
    }

    /// glColor3f.
    pub fn color3f(&mut self, r: f32, g: f32, b: f32) {
        self.color4f(r, g, b, 1.0)
    }

    /// glColor3d.
    pub fn color3d(&mut self, r: f64, g: f64, b: f64) {
        self.color4f(r as f32, g as f32, b as f32, 1.0)
    }

    /// glColor4d.
    pub fn color4d(&mut self, r: f64, g: f64, b: f64, a: f64) {
        self.color4f(r as f32, g as f32, b as f32, a as f32)
    }

    /// glColor4ub: each component c becomes c / 255 (GL 1.5 table 2.6).
    pub fn color4ub(&mut self, r: u8, g: u8, b: u8, a: u8) {
        self.color4f(
            r as f32 / 255.0,
            g as f32 / 255.0,
            b as f32 / 255.0,
            a as f32 / 255.0,
        )
    }

    /// glColor3ub.
    pub fn color3ub(&mut self, r: u8, g: u8, b: u8) {
        self.color4ub(r, g, b, 255)
    }

    /// glNormal3f.
    pub fn normal3f(&mut self, x: f32, y: f32, z: f32) {
        self.state.normal = [x, y, z];
    }

    /// glNormal3d.
    pub fn normal3d(&mut self, x: f64, y: f64, z: f64) {
        self.normal3f(x as f32, y as f32, z as f32)
    }

    /// glActiveTexture, with a 0-based unit: GL_INVALID_ENUM past
    /// GL_MAX_TEXTURE_UNITS.
    pub fn active_texture(&mut self, unit: usize) -> GlResult {
        self.command(|c| {
            if unit >= MAX_TEXTURE_UNITS {
                return Err(GlError::InvalidEnum);
            }
            c.state.active_unit = unit;
            Ok(())
        })
    }

    /// glClientActiveTexture, with a 0-based unit.
    pub fn client_active_texture(&mut self, unit: usize) -> GlResult {
        self.command(|c| {
            if unit >= MAX_TEXTURE_UNITS {
                return Err(GlError::InvalidEnum);
            }
            c.state.client_active_unit = unit;
            Ok(())
        })
    }

    /// glDrawArrays: vertices `first .. first + count` of `arrays`.
    /// GL_INVALID_VALUE for a negative count; GL_INVALID_OPERATION if an
    /// enabled array is shorter than the range.
    pub fn draw_arrays(
        &mut self,
        mode: Primitive,
        first: i32,
        count: i32,
        arrays: &VertexArrays,
    ) -> GlResult {
        self.command(|c| {
            if count < 0 || first < 0 {
                return Err(GlError::InvalidValue);
            }
            let (first, count) = (first as usize, count as usize);
            if arrays.vertex.is_none() {
                // GL 1.5 §2.8: without the vertex array enabled nothing is drawn.
                return Ok(());
            }
            let elements = first..first.saturating_add(count);
            let d = c.draw_state();
            if c.rendering() && parvo::pipeline::draws_triangles(&d, mode) {
                // Rendered triangles: the vertices are built as the draw's
                // vertex stage reads them (see draw_elements).
                let source = c.array_source(elements, arrays)?;
                parvo::pipeline::draw_from(&mut c.framebuffer, &d, mode, &source);
                return Ok(());
            }
            let mut vertices = std::mem::take(&mut c.spare_vertices);
            let r = c.fetch_vertex_range(&mut vertices, elements.clone(), arrays);
            c.fetch_edge_flags(elements, arrays);
            if r.is_ok() {
                c.draw_with(&d, mode, &vertices);
            }
            c.spare_vertices = vertices;
            r
        })
    }

    /// glDrawElements with the indices already widened to u32.
    ///
    /// When the indices name a range of elements not much longer than
    /// themselves (as a mesh's do), each element of the range is fetched
    /// and transformed once, however many indices name it; otherwise each
    /// index fetches its own copy.
    pub fn draw_elements(
        &mut self,
        mode: Primitive,
        indices: &[u32],
        arrays: &VertexArrays,
    ) -> GlResult {
        let (lo, hi) = indices
            .iter()
            .fold((u32::MAX, 0), |(lo, hi), &i| (lo.min(i), hi.max(i)));
        self.draw_elements_spanning(mode, indices, (lo, hi), arrays)
    }

    /// [`Context::draw_elements`] with the smallest and largest index
    /// already known (the C ABI finds them as it reads the indices).
    pub(crate) fn draw_elements_spanning(
        &mut self,
        mode: Primitive,
        indices: &[u32],
        (lo, hi): (u32, u32),
        arrays: &VertexArrays,
    ) -> GlResult {
        debug_assert!(indices.iter().all(|&i| (lo..=hi).contains(&i)));
        self.command(|c| {
            if arrays.vertex.is_none() {
                return Ok(());
            }
            if indices.is_empty() {
                return Ok(());
            }
            let (lo, hi) = (lo as usize, hi as usize);
            let mut vertices = std::mem::take(&mut c.spare_vertices);
            let mut rebased = std::mem::take(&mut c.spare_indices);
            let ranged = hi - lo < 2 * indices.len() + 1024;
            let d = c.draw_state();
            let r = if ranged && c.rendering() && parvo::pipeline::draws_triangles(&d, mode) {
                // Rendered triangles: the vertices are built as the draw's
                // vertex stage reads them (no edge flags: they only matter
                // to the polygon modes).
                c.array_source(lo..hi + 1, arrays).and_then(|source| {
                    let indices = rebase(indices, lo, &mut rebased)?;
                    parvo::pipeline::draw_indexed_from(
                        &mut c.framebuffer,
                        &d,
                        mode,
                        &source,
                        indices,
                    );
                    Ok(())
                })
            } else if ranged {
                c.fetch_edge_flags(lo..hi + 1, arrays);
                c.fetch_vertex_range(&mut vertices, lo..hi + 1, arrays)
                    .and_then(|()| rebase(indices, lo, &mut rebased))
                    .map(|indices| {
                        if !c.rendering() {
                            return c.sink_draw(&d, mode, &vertices, Some(indices));
                        }
                        parvo::pipeline::draw_indexed_flagged(
                            &mut c.framebuffer,
                            &d,
                            mode,
                            &vertices,
                            indices,
                            &c.edge_flags,
                        );
                    })
            } else {
                let elements = indices.iter().map(|&i| i as usize);
                c.fetch_edge_flags(elements.clone(), arrays);
                c.fetch_vertices(&mut vertices, elements, arrays)
                    .map(|()| c.draw_with(&d, mode, &vertices))
            };
            c.spare_vertices = vertices;
            c.spare_indices = rebased;
            r
        })
    }

    /// The edge flags of array elements `elements` into `self.edge_flags`:
    /// GL_EDGE_FLAG_ARRAY's where it is on (an element past its end, or
    /// zero, clears the flag), else the current flag.
    fn fetch_edge_flags(&mut self, elements: impl Iterator<Item = usize>, arrays: &VertexArrays) {
        self.edge_flags.clear();
        let current = self.state.raster.edge_flag;
        match &arrays.edge_flag {
            Some(a) => self.edge_flags.extend(elements.map(|i| {
                a.fetch(i, [1.0, 0.0, 0.0, 1.0])
                    .is_some_and(|v| v[0] != 0.0)
            })),
            None => self.edge_flags.extend(elements.map(|_| current)),
        }
    }

    /// Fills `vertices` with the vertices of array elements `elements`. An
    /// element past the end of an enabled array is GL_INVALID_OPERATION,
    /// and more elements than memory can hold GL_OUT_OF_MEMORY, both before
    /// anything is drawn.
    fn fetch_vertices(
        &self,
        vertices: &mut Vec<VertexInput>,
        elements: impl ExactSizeIterator<Item = usize>,
        arrays: &VertexArrays,
    ) -> GlResult {
        vertices.clear();
        vertices
            .try_reserve(elements.len())
            .map_err(|_| GlError::OutOfMemory)?;
        if arrays.vertex.is_none() {
            return Ok(());
        }
        let base = self.current_vertex([0.0, 0.0, 0.0, 1.0]);
        for i in elements {
            vertices.push(array_vertex(i, &base, arrays).ok_or(GlError::InvalidOperation)?);
        }
        Ok(())
    }

    /// [`Context::fetch_vertices`] of a range of elements, in parallel
    /// chunks: each enabled array is checked once for the range's last
    /// element (an array holds every element before one it holds), then
    /// the vertices are built straight into `vertices`, in order.
    fn fetch_vertex_range(
        &self,
        vertices: &mut Vec<VertexInput>,
        elements: std::ops::Range<usize>,
        arrays: &VertexArrays,
    ) -> GlResult {
        use rayon::prelude::*;
        vertices.clear();
        vertices
            .try_reserve(elements.len())
            .map_err(|_| GlError::OutOfMemory)?;
        if arrays.vertex.is_none() || elements.is_empty() {
            return Ok(());
        }
        let source = self.array_source(elements.clone(), arrays)?;
        vertices.par_extend(
            elements
                .into_par_iter()
                .with_min_len(4096)
                .map(|i| source.vertex(i)),
        );
        Ok(())
    }

    /// The vertices of array elements `elements` as a
    /// [`parvo::pipeline::VertexSource`], which the draw reads a few dozen
    /// at a time: GL_INVALID_OPERATION, before anything is drawn, if an
    /// enabled array does not hold the range's last element (an array holds
    /// every element before one it holds).
    fn array_source<'a, 'b>(
        &self,
        elements: std::ops::Range<usize>,
        arrays: &'a VertexArrays<'b>,
    ) -> Result<ArraySource<'a, 'b>, GlError> {
        let base = self.current_vertex([0.0, 0.0, 0.0, 1.0]);
        if let Some(last) = elements.end.checked_sub(1) {
            let holds = |a: &Option<ClientArray>| {
                a.as_ref().is_none_or(|a| a.fetch(last, [0.0; 4]).is_some())
            };
            let all = [
                &arrays.vertex,
                &arrays.color,
                &arrays.normal,
                &arrays.tangent,
                &arrays.fog_coord,
                &arrays.secondary_color,
            ];
            if !all.into_iter().chain(&arrays.texcoord).all(holds) {
                return Err(GlError::InvalidOperation);
            }
        }
        Ok(ArraySource {
            base,
            arrays,
            elements,
        })
    }
}

/// `indices` less `lo` (the first element of the range fetched), in
/// `rebased` unless `lo` is 0.
fn rebase<'a>(
    indices: &'a [u32],
    lo: usize,
    rebased: &'a mut Vec<u32>,
) -> Result<&'a [u32], GlError> {
    if lo == 0 {
        return Ok(indices);
    }
    rebased.clear();
    rebased
        .try_reserve(indices.len())
        .map_err(|_| GlError::OutOfMemory)?;
    rebased.extend(indices.iter().map(|&i| i - lo as u32));
    Ok(&rebased[..])
}

/// Array elements `elements` as vertices, built as the draw asks for them
/// ([`Context::array_source`]).
struct ArraySource<'a, 'b> {
    /// The current attributes, for the arrays that are not enabled.
    base: VertexInput,
    arrays: &'a VertexArrays<'b>,
    elements: std::ops::Range<usize>,
}

impl parvo::pipeline::VertexSource for ArraySource<'_, '_> {
    fn len(&self) -> usize {
        self.elements.len()
    }

    fn fetch(&self, first: usize, out: &mut [VertexInput]) {
        for (i, v) in (self.elements.start + first..).zip(out) {
            *v = self.vertex(i);
        }
    }
}

impl ArraySource<'_, '_> {
    /// The vertex of array element `i` (one of `elements`, which every
    /// enabled array was checked to hold when the source was made).
    fn vertex(&self, i: usize) -> VertexInput {
        array_vertex(i, &self.base, self.arrays).unwrap_or(self.base)
    }
}

/// The vertex of array element `i`: `base` (the current attributes) with
/// the enabled arrays' values; `None` if an enabled array is shorter.
#[inline]
fn array_vertex(i: usize, base: &VertexInput, arrays: &VertexArrays) -> Option<VertexInput> {
    let mut v = *base;
    v.position = arrays.vertex.as_ref()?.fetch(i, [0.0, 0.0, 0.0, 1.0])?;
    if let Some(a) = &arrays.color {
        v.color = a.fetch(i, [0.0, 0.0, 0.0, 1.0])?;
    }
    if let Some(a) = &arrays.normal {
        let n = a.fetch(i, [0.0; 4])?;
        v.normal = [n[0], n[1], n[2]];
    }
    if let Some(a) = &arrays.tangent {
        v.tangent = a.fetch(i, [0.0, 0.0, 0.0, 1.0])?;
    }
    if let Some(a) = &arrays.fog_coord {
        v.fog_coord = a.fetch(i, [0.0; 4])?[0];
    }
    if let Some(a) = &arrays.secondary_color {
        let c = a.fetch(i, [0.0; 4])?;
        v.secondary_color = [c[0], c[1], c[2]];
    }
    for (u, tc) in arrays.texcoord.iter().enumerate() {
        if let Some(a) = tc {
            v.texcoords[u] = a.fetch(i, [0.0, 0.0, 0.0, 1.0])?;
        }
    }
    Some(v)
}

/// One client vertex array, already converted to floats (the C ABI converts
/// GL_UNSIGNED_BYTE colours etc. as GL 1.5 table 2.6 says).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClientArray<'a> {
    /// Components per element (1 to 4).
    pub size: usize,
    /// Distance between consecutive elements, in floats; 0 = `size`.
    pub stride: usize,
    /// The data.
    pub data: &'a [f32],
}

impl ClientArray<'_> {
    /// Element `i`, missing components taken from `defaults`; `None` if the
    /// element is past the end of the data.
    pub fn fetch(&self, i: usize, defaults: [f32; 4]) -> Option<[f32; 4]> {
        let stride = if self.stride == 0 {
            self.size
        } else {
            self.stride
        };
        let start = i.checked_mul(stride)?;
        let e = self.data.get(start..start.checked_add(self.size)?)?;
        let mut out = defaults;
        out[..self.size.min(4)].copy_from_slice(&e[..self.size.min(4)]);
        Some(out)
    }
}

/// The enabled client arrays of a draw (glVertexPointer, glColorPointer,
/// glNormalPointer, glTexCoordPointer with glEnableClientState); `None` for
/// a disabled array, whose attribute then comes from the current value.
#[derive(Debug, Clone, Default)]
pub struct VertexArrays<'a> {
    /// GL_VERTEX_ARRAY.
    pub vertex: Option<ClientArray<'a>>,
    /// GL_COLOR_ARRAY.
    pub color: Option<ClientArray<'a>>,
    /// GL_NORMAL_ARRAY.
    pub normal: Option<ClientArray<'a>>,
    /// GL_TEXTURE_COORD_ARRAY of each unit.
    pub texcoord: [Option<ClientArray<'a>>; MAX_TEXTURE_UNITS],
    /// GL_EDGE_FLAG_ARRAY: one component per element, non-zero for a
    /// boundary edge.
    pub edge_flag: Option<ClientArray<'a>>,
    /// GL_TANGENT_ARRAY_PARVO (parvo extension): 3 or 4 components per
    /// element (w = 1 when 3).
    pub tangent: Option<ClientArray<'a>>,
    /// GL_FOG_COORDINATE_ARRAY: one component per element.
    pub fog_coord: Option<ClientArray<'a>>,
    /// GL_SECONDARY_COLOR_ARRAY: three components per element.
    pub secondary_color: Option<ClientArray<'a>>,
}

impl Context {
    /// glRect (GL 1.5 §2.10): the rectangle from corner (x1, y1) to
    /// (x2, y2) in the z = 0 plane, drawn exactly as glBegin(GL_POLYGON)
    /// with the vertices (x1, y1), (x2, y1), (x2, y2), (x1, y2) and glEnd.
    /// GL_INVALID_OPERATION inside glBegin/glEnd.
    pub fn rect(&mut self, x1: f32, y1: f32, x2: f32, y2: f32) -> GlResult {
        self.begin(parvo::pipeline::Primitive::Polygon)?;
        self.vertex2f(x1, y1);
        self.vertex2f(x2, y1);
        self.vertex2f(x2, y2);
        self.vertex2f(x1, y2);
        self.end()
    }
}
