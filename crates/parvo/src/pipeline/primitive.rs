//! Primitive assembly: how a glBegin mode turns a vertex sequence into
//! triangles (GL 1.5 §2.6.1), and which vertex provokes flat shading
//! (GL 1.5 table 2.9). Points and line segments are assembled in
//! `pipeline/lines.rs`.

/// A glBegin mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Primitive {
    /// GL_TRIANGLES.
    Triangles,
    /// GL_TRIANGLE_STRIP.
    TriangleStrip,
    /// GL_TRIANGLE_FAN.
    TriangleFan,
    /// GL_QUADS.
    Quads,
    /// GL_QUAD_STRIP.
    QuadStrip,
    /// GL_POLYGON.
    Polygon,
    /// GL_POINTS (assembled by `pipeline/lines.rs`; no triangles).
    Points,
    /// GL_LINES (no triangles).
    Lines,
    /// GL_LINE_STRIP (no triangles).
    LineStrip,
    /// GL_LINE_LOOP (no triangles).
    LineLoop,
}

/// One assembled triangle: three vertex indices in the winding GL gives
/// them, and the provoking vertex for flat shading.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Assembled {
    /// Vertex indices, in winding order.
    pub v: [usize; 3],
    /// The vertex whose colour flat shading uses.
    pub provoking: usize,
}

impl Primitive {
    /// The triangles that `n` vertices make in this mode, in order.
    /// Trailing vertices that make no whole primitive are ignored, as GL
    /// ignores them.
    pub fn assemble(self, n: usize) -> Vec<Assembled> {
        (0..self.triangle_count(n))
            .map(|i| self.triangle(i))
            .collect()
    }

    /// How many triangles `n` vertices make in this mode.
    pub fn triangle_count(self, n: usize) -> usize {
        match self {
            Primitive::Triangles => n / 3,
            Primitive::TriangleStrip | Primitive::TriangleFan | Primitive::Polygon => {
                n.saturating_sub(2)
            }
            Primitive::Quads => n / 4 * 2,
            Primitive::QuadStrip => n.saturating_sub(2) / 2 * 2,
            Primitive::Points | Primitive::Lines | Primitive::LineStrip | Primitive::LineLoop => 0,
        }
    }

    /// Triangle `i` (below [`Primitive::triangle_count`]) of this mode's
    /// sequence: vertex indices in winding order and the provoking vertex.
    #[inline]
    pub fn triangle(self, i: usize) -> Assembled {
        match self {
            Primitive::Triangles => {
                let b = 3 * i;
                Assembled {
                    v: [b, b + 1, b + 2],
                    provoking: b + 2,
                }
            }
            Primitive::TriangleStrip => Assembled {
                // Every other triangle is reversed to keep the strip's winding.
                v: if i.is_multiple_of(2) {
                    [i, i + 1, i + 2]
                } else {
                    [i + 1, i, i + 2]
                },
                provoking: i + 2,
            },
            Primitive::TriangleFan => Assembled {
                v: [0, i + 1, i + 2],
                provoking: i + 2,
            },
            Primitive::Quads => {
                let b = 4 * (i / 2);
                Assembled {
                    v: if i.is_multiple_of(2) {
                        [b, b + 1, b + 2]
                    } else {
                        [b, b + 2, b + 3]
                    },
                    provoking: b + 3,
                }
            }
            Primitive::QuadStrip => {
                // Quad (b, b+1, b+3, b+2) in winding order.
                let b = 2 * (i / 2);
                Assembled {
                    v: if i.is_multiple_of(2) {
                        [b, b + 1, b + 3]
                    } else {
                        [b, b + 3, b + 2]
                    },
                    provoking: b + 3,
                }
            }
            Primitive::Polygon => Assembled {
                v: [0, i + 1, i + 2],
                provoking: 0,
            },
            // No triangles (triangle_count is 0).
            Primitive::Points | Primitive::Lines | Primitive::LineStrip | Primitive::LineLoop => {
                Assembled {
                    v: [i; 3],
                    provoking: i,
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The sequences of GL 1.5 §2.6.1, written out as loops.
    fn reference(mode: Primitive, n: usize) -> Vec<Assembled> {
        let mut out = Vec::new();
        let mut push = |v: [usize; 3], provoking| out.push(Assembled { v, provoking });
        match mode {
            Primitive::Triangles => {
                for i in (0..n / 3 * 3).step_by(3) {
                    push([i, i + 1, i + 2], i + 2);
                }
            }
            Primitive::TriangleStrip => {
                for i in 0..n.saturating_sub(2) {
                    let v = if i % 2 == 0 {
                        [i, i + 1, i + 2]
                    } else {
                        [i + 1, i, i + 2]
                    };
                    push(v, i + 2);
                }
            }
            Primitive::TriangleFan => {
                for i in 1..n.saturating_sub(1) {
                    push([0, i, i + 1], i + 1);
                }
            }
            Primitive::Quads => {
                for i in (0..n / 4 * 4).step_by(4) {
                    push([i, i + 1, i + 2], i + 3);
                    push([i, i + 2, i + 3], i + 3);
                }
            }
            Primitive::QuadStrip => {
                for k in 0..n.saturating_sub(2) / 2 {
                    let i = 2 * k;
                    push([i, i + 1, i + 3], i + 3);
                    push([i, i + 3, i + 2], i + 3);
                }
            }
            Primitive::Polygon => {
                for i in 1..n.saturating_sub(1) {
                    push([0, i, i + 1], 0);
                }
            }
            _ => {}
        }
        out
    }

    #[test]
    fn random_access_matches_the_sequences() {
        use Primitive::*;
        for mode in [
            Triangles,
            TriangleStrip,
            TriangleFan,
            Quads,
            QuadStrip,
            Polygon,
        ] {
            for n in 0..24 {
                assert_eq!(mode.assemble(n), reference(mode, n), "{mode:?} n={n}");
            }
        }
    }

    #[test]
    fn counts_follow_gl_2_6_1() {
        assert_eq!(Primitive::Triangles.assemble(7).len(), 2);
        assert_eq!(Primitive::TriangleStrip.assemble(5).len(), 3);
        assert_eq!(Primitive::TriangleFan.assemble(5).len(), 3);
        assert_eq!(Primitive::Quads.assemble(9).len(), 4);
        assert_eq!(Primitive::QuadStrip.assemble(7).len(), 4);
        assert_eq!(Primitive::Polygon.assemble(2).len(), 0);
        assert_eq!(Primitive::Polygon.assemble(6).len(), 4);
    }

    #[test]
    fn strip_keeps_winding_and_provoking_vertex() {
        let t = Primitive::TriangleStrip.assemble(4);
        assert_eq!(t[0].v, [0, 1, 2]);
        assert_eq!(t[1].v, [2, 1, 3]);
        assert_eq!(t[1].provoking, 3);
        let q = Primitive::QuadStrip.assemble(4);
        assert_eq!(q[0].provoking, 3);
        assert_eq!(Primitive::Polygon.assemble(4)[1].provoking, 0);
    }
}
