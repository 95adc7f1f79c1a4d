//! Selection and feedback (GL 1.5 §5.2, §5.3): glRenderMode, glSelectBuffer,
//! the name stack (glInitNames, glPushName, glPopName, glLoadName), hit
//! records, glFeedbackBuffer, the feedback tokens and glPassThrough.
//!
//! In GL_SELECT and GL_FEEDBACK modes a draw does not rasterize: its
//! primitives, after clipping, facing, culling and the polygon modes, go to
//! a [`PrimitiveSink`] (`parvo::pipeline::sink`) that records a hit or
//! writes feedback tokens, and nothing reaches the framebuffer (glClear,
//! glBitmap, glDrawPixels and glCopyPixels draw nothing either).
//!
//! The buffers are the Context's own, of the sizes given; the values that
//! would go past a buffer's end are counted but not written, and the count
//! makes glRenderMode return −1 (overflow). What was written stays readable
//! ([`Context::selection_buffer`], [`Context::feedback_data`]) until the
//! mode is entered again.

use super::{Context, GlError, GlResult};
use parvo::pipeline::pixels::RasterPos;
use parvo::pipeline::{PrimitiveSink, SinkVertex};

/// The deepest the name stack gets (GL_MAX_NAME_STACK_DEPTH), Mesa's too.
pub const MAX_NAME_STACK_DEPTH: usize = 64;

/// glRenderMode's modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum RenderMode {
    /// GL_RENDER (the initial mode): draws rasterize.
    #[default]
    Render,
    /// GL_SELECT: draws record hits.
    Select,
    /// GL_FEEDBACK: draws write feedback tokens.
    Feedback,
}

/// What each feedback vertex holds (glFeedbackBuffer's type, GL 1.5 table
/// 5.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum FeedbackType {
    /// GL_2D: x, y.
    #[default]
    D2,
    /// GL_3D: x, y, z.
    D3,
    /// GL_3D_COLOR: x, y, z, r, g, b, a.
    D3Color,
    /// GL_3D_COLOR_TEXTURE: x, y, z, r, g, b, a, s, t, r, q.
    D3ColorTexture,
    /// GL_4D_COLOR_TEXTURE: x, y, z, w, r, g, b, a, s, t, r, q.
    D4ColorTexture,
}

/// The feedback tokens (GL 1.5 table 5.3), as their GL values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u32)]
pub enum FeedbackToken {
    /// GL_PASS_THROUGH_TOKEN.
    PassThrough = 0x0700,
    /// GL_POINT_TOKEN.
    Point = 0x0701,
    /// GL_LINE_TOKEN.
    Line = 0x0702,
    /// GL_POLYGON_TOKEN.
    Polygon = 0x0703,
    /// GL_BITMAP_TOKEN.
    Bitmap = 0x0704,
    /// GL_DRAW_PIXEL_TOKEN.
    DrawPixel = 0x0705,
    /// GL_COPY_PIXEL_TOKEN.
    CopyPixel = 0x0706,
    /// GL_LINE_RESET_TOKEN.
    LineReset = 0x0707,
}

/// A buffer of at most `size` values; what goes past is only counted.
#[derive(Debug, Clone, PartialEq, Default)]
struct Bounded<T> {
    size: usize,
    values: Vec<T>,
    count: usize,
}

impl<T> Bounded<T> {
    fn put(&mut self, v: T) {
        if self.count < self.size {
            self.values.push(v);
        }
        self.count += 1;
    }

    fn restart(&mut self) {
        self.values.clear();
        self.count = 0;
    }

    fn overflowed(&self) -> bool {
        self.count > self.size
    }
}

/// The selection and feedback state of a context (GL 1.5 table 6.31).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SelectState {
    /// glRenderMode.
    pub mode: RenderMode,
    /// Whether glSelectBuffer has been called.
    select_given: bool,
    select: Bounded<u32>,
    /// Hit records written since GL_SELECT was entered.
    hits: i32,
    /// The pending hit's minimum and maximum window z.
    hit: Option<(f32, f32)>,
    names: Vec<u32>,
    /// Whether glFeedbackBuffer has been called.
    feedback_given: bool,
    feedback_type: FeedbackType,
    feedback: Bounded<f32>,
}

impl SelectState {
    /// The name stack's depth (GL_NAME_STACK_DEPTH).
    pub fn name_stack_depth(&self) -> usize {
        self.names.len()
    }

    /// glSelectBuffer's size (GL_SELECTION_BUFFER_SIZE).
    pub fn selection_buffer_size(&self) -> usize {
        self.select.size
    }

    /// glFeedbackBuffer's size and type (GL_FEEDBACK_BUFFER_SIZE, _TYPE).
    pub fn feedback_buffer(&self) -> (usize, FeedbackType) {
        (self.feedback.size, self.feedback_type)
    }

    /// Counts window depth `z` into the pending hit.
    fn hit_z(&mut self, z: f32) {
        let (lo, hi) = self.hit.get_or_insert((z, z));
        *lo = lo.min(z);
        *hi = hi.max(z);
    }

    /// Writes the pending hit record, if any: the number of names, the
    /// minimum and maximum depth times 2^32 − 1 rounded, then the names
    /// from the bottom of the stack (GL 1.5 §5.2).
    fn write_hit(&mut self) {
        let Some((lo, hi)) = self.hit.take() else {
            return;
        };
        let scale = |z: f32| (z.clamp(0.0, 1.0) as f64 * u32::MAX as f64).round() as u32;
        self.select.put(self.names.len() as u32);
        self.select.put(scale(lo));
        self.select.put(scale(hi));
        for k in 0..self.names.len() {
            let n = self.names[k];
            self.select.put(n);
        }
        self.hits += 1;
    }

    fn feedback_vertex(&mut self, v: &SinkVertex) {
        let f = &mut self.feedback;
        let [x, y, z, w] = v.window;
        f.put(x);
        f.put(y);
        let t = self.feedback_type;
        if t != FeedbackType::D2 {
            f.put(z);
        }
        if t == FeedbackType::D4ColorTexture {
            f.put(w);
        }
        if !matches!(t, FeedbackType::D2 | FeedbackType::D3) {
            v.color.iter().for_each(|&c| f.put(c));
        }
        if matches!(
            t,
            FeedbackType::D3ColorTexture | FeedbackType::D4ColorTexture
        ) {
            v.texcoord.iter().for_each(|&c| f.put(c));
        }
    }

    fn token(&mut self, t: FeedbackToken) {
        self.feedback.put(t as u32 as f32);
    }
}

impl PrimitiveSink for SelectState {
    fn point(&mut self, v: &SinkVertex) {
        match self.mode {
            RenderMode::Select => self.hit_z(v.window[2]),
            RenderMode::Feedback => {
                self.token(FeedbackToken::Point);
                self.feedback_vertex(v);
            }
            RenderMode::Render => {}
        }
    }

    fn line(&mut self, a: &SinkVertex, b: &SinkVertex, reset: bool) {
        match self.mode {
            RenderMode::Select => {
                self.hit_z(a.window[2]);
                self.hit_z(b.window[2]);
            }
            RenderMode::Feedback => {
                self.token(if reset {
                    FeedbackToken::LineReset
                } else {
                    FeedbackToken::Line
                });
                self.feedback_vertex(a);
                self.feedback_vertex(b);
            }
            RenderMode::Render => {}
        }
    }

    fn polygon(&mut self, vertices: &[SinkVertex]) {
        match self.mode {
            RenderMode::Select => vertices.iter().for_each(|v| self.hit_z(v.window[2])),
            RenderMode::Feedback => {
                self.token(FeedbackToken::Polygon);
                self.feedback.put(vertices.len() as f32);
                vertices.iter().for_each(|v| self.feedback_vertex(v));
            }
            RenderMode::Render => {}
        }
    }
}

/// The feedback vertex of a raster position: its window position, colour
/// and unit 0's coordinates.
fn raster_vertex(rp: &RasterPos) -> SinkVertex {
    SinkVertex {
        window: rp.window,
        color: rp.color,
        texcoord: rp.texcoords[0],
    }
}

impl Context {
    /// glRenderMode: switches to `mode` and returns what the mode left
    /// says: from GL_SELECT the number of hit records (the pending one
    /// written first), from GL_FEEDBACK the number of values written, −1
    /// for either when its buffer overflowed, 0 from GL_RENDER.
    /// GL_INVALID_OPERATION entering GL_SELECT before glSelectBuffer or
    /// GL_FEEDBACK before glFeedbackBuffer, or inside glBegin.
    pub fn render_mode(&mut self, mode: RenderMode) -> GlResult<i32> {
        self.command(|c| {
            let s = &mut c.select;
            match mode {
                RenderMode::Select if !s.select_given => return Err(GlError::InvalidOperation),
                RenderMode::Feedback if !s.feedback_given => return Err(GlError::InvalidOperation),
                _ => {}
            }
            let result = match s.mode {
                RenderMode::Render => 0,
                RenderMode::Select => {
                    s.write_hit();
                    let r = if s.select.overflowed() { -1 } else { s.hits };
                    s.names.clear();
                    r
                }
                RenderMode::Feedback => {
                    if s.feedback.overflowed() {
                        -1
                    } else {
                        s.feedback.count as i32
                    }
                }
            };
            match mode {
                RenderMode::Select => {
                    s.select.restart();
                    s.hits = 0;
                    s.hit = None;
                    s.names.clear();
                }
                RenderMode::Feedback => s.feedback.restart(),
                RenderMode::Render => {}
            }
            s.mode = mode;
            Ok(result)
        })
    }

    /// glSelectBuffer: hit records go into a buffer of `size` values.
    /// GL_INVALID_VALUE for a negative size, GL_INVALID_OPERATION in
    /// GL_SELECT mode.
    pub fn select_buffer(&mut self, size: i32) -> GlResult {
        self.command(|c| {
            if size < 0 {
                return Err(GlError::InvalidValue);
            }
            if c.select.mode == RenderMode::Select {
                return Err(GlError::InvalidOperation);
            }
            let s = &mut c.select;
            s.select = Bounded {
                size: size as usize,
                values: Vec::new(),
                count: 0,
            };
            s.select_given = true;
            Ok(())
        })
    }

    /// glFeedbackBuffer: feedback of `ty` goes into a buffer of `size`
    /// values. GL_INVALID_VALUE for a negative size, GL_INVALID_OPERATION
    /// in GL_FEEDBACK mode.
    pub fn feedback_buffer(&mut self, size: i32, ty: FeedbackType) -> GlResult {
        self.command(|c| {
            if size < 0 {
                return Err(GlError::InvalidValue);
            }
            if c.select.mode == RenderMode::Feedback {
                return Err(GlError::InvalidOperation);
            }
            let s = &mut c.select;
            s.feedback = Bounded {
                size: size as usize,
                values: Vec::new(),
                count: 0,
            };
            s.feedback_type = ty;
            s.feedback_given = true;
            Ok(())
        })
    }

    /// The hit records written by the last GL_SELECT (complete once
    /// glRenderMode has left it), at most glSelectBuffer's size.
    pub fn selection_buffer(&self) -> &[u32] {
        &self.select.select.values
    }

    /// The values written by the last GL_FEEDBACK, at most
    /// glFeedbackBuffer's size.
    pub fn feedback_data(&self) -> &[f32] {
        &self.select.feedback.values
    }

    /// The selection and feedback state (glGet).
    pub fn select_state(&self) -> &SelectState {
        &self.select
    }

    /// Runs a name stack command in GL_SELECT mode (ignored in the others,
    /// GL 1.5 §5.2), after writing the pending hit record.
    fn name_command(&mut self, f: impl FnOnce(&mut Vec<u32>) -> GlResult) -> GlResult {
        self.command(|c| {
            if c.select.mode != RenderMode::Select {
                return Ok(());
            }
            c.select.write_hit();
            f(&mut c.select.names)
        })
    }

    /// glInitNames: empties the name stack.
    pub fn init_names(&mut self) -> GlResult {
        self.name_command(|n| {
            n.clear();
            Ok(())
        })
    }

    /// glPushName: GL_STACK_OVERFLOW past [`MAX_NAME_STACK_DEPTH`].
    pub fn push_name(&mut self, name: u32) -> GlResult {
        self.name_command(|n| {
            if n.len() >= MAX_NAME_STACK_DEPTH {
                return Err(GlError::StackOverflow);
            }
            n.push(name);
            Ok(())
        })
    }

    /// glPopName: GL_STACK_UNDERFLOW on an empty stack.
    pub fn pop_name(&mut self) -> GlResult {
        self.name_command(|n| n.pop().map(|_| ()).ok_or(GlError::StackUnderflow))
    }

    /// glLoadName: replaces the top name; GL_INVALID_OPERATION on an empty
    /// stack.
    pub fn load_name(&mut self, name: u32) -> GlResult {
        self.name_command(|n| match n.last_mut() {
            Some(top) => {
                *top = name;
                Ok(())
            }
            None => Err(GlError::InvalidOperation),
        })
    }

    /// glPassThrough: in GL_FEEDBACK mode, GL_PASS_THROUGH_TOKEN and
    /// `token` into the buffer (ignored in the other modes).
    pub fn pass_through(&mut self, token: f32) -> GlResult {
        self.command(|c| {
            if c.select.mode == RenderMode::Feedback {
                c.select.token(FeedbackToken::PassThrough);
                c.select.feedback.put(token);
            }
            Ok(())
        })
    }

    /// Whether draws rasterize (GL_RENDER mode).
    pub(crate) fn rendering(&self) -> bool {
        self.select.mode == RenderMode::Render
    }

    /// A pixel rectangle command (glBitmap, glDrawPixels, glCopyPixels) in
    /// GL_SELECT or GL_FEEDBACK mode, with a valid raster position: in
    /// feedback its token and the raster position's vertex (GL 1.5 §5.3);
    /// in selection nothing (GL 1.5 appendix B).
    pub(crate) fn pixels_feedback(&mut self, token: FeedbackToken) {
        let rp = self.state.pixels.raster_pos;
        if self.select.mode == RenderMode::Feedback && rp.valid {
            self.select.token(token);
            self.select.feedback_vertex(&raster_vertex(&rp));
        }
    }

    /// In GL_SELECT mode, a valid raster position is a hit at its depth.
    pub(crate) fn raster_pos_hit(&mut self) {
        let rp = self.state.pixels.raster_pos;
        if self.select.mode == RenderMode::Select && rp.valid {
            self.select.hit_z(rp.window[2]);
        }
    }

    /// Draws in GL_SELECT or GL_FEEDBACK mode: the primitives of `mode`
    /// (the vertices through `indices` when given, with `self.edge_flags`)
    /// to the selection and feedback state.
    pub(crate) fn sink_draw(
        &mut self,
        d: &parvo::pipeline::DrawState,
        mode: parvo::pipeline::Primitive,
        vertices: &[parvo::pipeline::VertexInput],
        indices: Option<&[u32]>,
    ) {
        parvo::pipeline::draw_to_sink(
            &mut self.framebuffer,
            d,
            mode,
            vertices,
            indices,
            Some(&self.edge_flags),
            &mut self.select,
        );
    }
}
