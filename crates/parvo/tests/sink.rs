//! The primitive sink behind selection and feedback (GL 1.5 §5.2–5.3):
//! what `draw_to_sink` hands over for each polygon mode, with edge flags,
//! culling, the scissor box and flat shading, and that it draws nothing.

use parvo::pipeline::{
    draw_to_sink, CullFace, DrawState, PolygonMode, Primitive, PrimitiveSink, ShadeModel,
    SinkVertex, VertexInput,
};
use parvo::Framebuffer;

/// What the sink saw, window x and y only, and the first colour channel.
#[derive(Default, Debug, PartialEq)]
struct Log(Vec<String>);

impl PrimitiveSink for Log {
    fn point(&mut self, v: &SinkVertex) {
        self.0.push(format!("P {:?}", xy(v)));
    }
    fn line(&mut self, a: &SinkVertex, b: &SinkVertex, reset: bool) {
        self.0.push(format!(
            "L{} {:?} {:?}",
            if reset { "R" } else { "" },
            xy(a),
            xy(b)
        ));
    }
    fn polygon(&mut self, vs: &[SinkVertex]) {
        let v: Vec<_> = vs.iter().map(xy).collect();
        let red: Vec<f32> = vs.iter().map(|v| v.color[0]).collect();
        self.0.push(format!("G {v:?} {red:?}"));
    }
}

fn xy(v: &SinkVertex) -> (f32, f32) {
    (v.window[0], v.window[1])
}

/// Window coordinates are object coordinates: glOrtho(0, 16, 0, 16, −1, 1).
fn state() -> DrawState {
    let mut s = DrawState::new(16, 16);
    s.transforms.projection = glam::Mat4::orthographic_rh_gl(0.0, 16.0, 0.0, 16.0, -1.0, 1.0);
    s
}

fn v(x: f32, y: f32, red: f32) -> VertexInput {
    VertexInput {
        position: [x, y, 0.0, 1.0],
        color: [red, 0.0, 0.0, 1.0],
        ..VertexInput::default()
    }
}

fn quad() -> Vec<VertexInput> {
    vec![
        v(2.0, 2.0, 0.1),
        v(10.0, 2.0, 0.2),
        v(10.0, 10.0, 0.3),
        v(2.0, 10.0, 0.4),
    ]
}

fn sink(s: &DrawState, mode: Primitive, vs: &[VertexInput], flags: Option<&[bool]>) -> Vec<String> {
    let mut fb = Framebuffer::new(16, 16).unwrap();
    let mut log = Log::default();
    draw_to_sink(&mut fb, s, mode, vs, None, flags, &mut log);
    assert!(fb.read_rgba8(0, 0, 16, 16).iter().all(|p| *p == [0; 4]));
    log.0
}

/// GL 1.5 §2.6.2, §3.5.4: a filled quad whole; GL_LINE its flagged edges
/// (the first after the counter's reset); GL_POINT its flagged vertices.
#[test]
fn polygon_modes_with_edge_flags() {
    let mut s = state();
    assert_eq!(
        sink(&s, Primitive::Quads, &quad(), None),
        ["G [(2.0, 2.0), (10.0, 2.0), (10.0, 10.0), (2.0, 10.0)] [0.1, 0.2, 0.3, 0.4]"]
    );
    let flags = [true, false, true, true];
    s.raster.polygon_mode = [PolygonMode::Line; 2];
    assert_eq!(
        sink(&s, Primitive::Quads, &quad(), Some(&flags)),
        [
            "LR (2.0, 2.0) (10.0, 2.0)",
            "L (10.0, 10.0) (2.0, 10.0)",
            "L (2.0, 10.0) (2.0, 2.0)"
        ]
    );
    s.raster.polygon_mode = [PolygonMode::Point; 2];
    assert_eq!(
        sink(&s, Primitive::Quads, &quad(), Some(&flags)),
        ["P (2.0, 2.0)", "P (10.0, 10.0)", "P (2.0, 10.0)"]
    );
}

/// GL 1.5 §2.14.1, §2.13.7, §4.1.2: culling removes a polygon before the
/// sink; flat shading gives every vertex the provoking colour; the scissor
/// box (a fragment test) does not apply.
#[test]
fn culling_flat_shading_and_no_scissor() {
    let mut s = state();
    s.cull = Some(CullFace::Front);
    assert!(sink(&s, Primitive::Quads, &quad(), None).is_empty());
    s.cull = None;
    s.shade_model = ShadeModel::Flat;
    s.scissor = Some([0, 0, 1, 1]);
    assert_eq!(
        sink(&s, Primitive::Quads, &quad(), None),
        ["G [(2.0, 2.0), (10.0, 2.0), (10.0, 10.0), (2.0, 10.0)] [0.4, 0.4, 0.4, 0.4]"]
    );
    // A strip: the reset only before its first segment; a point outside
    // the view volume is not handed over.
    s.shade_model = ShadeModel::Smooth;
    let strip = [v(1.0, 1.0, 0.0), v(5.0, 1.0, 0.0), v(5.0, 5.0, 0.0)];
    assert_eq!(
        sink(&s, Primitive::LineStrip, &strip, None),
        ["LR (1.0, 1.0) (5.0, 1.0)", "L (5.0, 1.0) (5.0, 5.0)"]
    );
    assert_eq!(
        sink(
            &s,
            Primitive::Points,
            &[v(3.0, 3.0, 0.0), v(30.0, 3.0, 0.0)],
            None
        ),
        ["P (3.0, 3.0)"]
    );
}
