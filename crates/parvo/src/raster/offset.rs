//! Polygon offset (glPolygonOffset, GL 1.5 §3.5.5), applied to a
//! triangle's depth plane at setup: every fragment's depth moves by
//!
//! ```text
//! o = m · factor + r · units
//! ```
//!
//! where m is the triangle's maximum depth slope in window coordinates,
//! here max(|∂z/∂x|, |∂z/∂y|) (the spec allows it in place of the
//! gradient's length), and r is [`MIN_RESOLVABLE_DEPTH`]. Adding o to the
//! plane's constant moves the depth of every fragment of the triangle by o;
//! the rasterizer clamps each fragment's depth to [0, 1] afterwards, as
//! the spec asks of the offset depth, and the depth test then sees it. A
//! draw without GL_POLYGON_OFFSET_FILL never reaches this code.

use super::setup::Plane;

/// r of GL 1.5 §3.5.5, the smallest difference in window depth
/// guaranteed to be resolvable: 2^-24.
///
/// parvo's depth buffer stores f32 depths in [0, 1] (GL_DEPTH_BITS reports
/// 24). An f32 in [½, 1) has a spacing of 2^-24, and below ½ a finer one,
/// so a difference of 2^-24 is resolved at every depth in [0, 1): it is
/// the smallest constant that is, the same as a 24-bit fixed-point
/// buffer's 1/(2^24 − 1) to within 6·10^-8 of it.
pub const MIN_RESOLVABLE_DEPTH: f64 = 1.0 / (1u64 << 24) as f64;

/// glPolygonOffset's factor and units, for a draw with
/// GL_POLYGON_OFFSET_FILL on.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PolygonOffset {
    /// GL_POLYGON_OFFSET_FACTOR: scales the maximum depth slope.
    pub factor: f32,
    /// GL_POLYGON_OFFSET_UNITS: scales [`MIN_RESOLVABLE_DEPTH`].
    pub units: f32,
}

impl PolygonOffset {
    /// The offset o for a triangle whose window depth is `z` (in f64, as
    /// setup keeps its planes): m · factor + r · units with
    /// m = max(|∂z/∂x|, |∂z/∂y|). A non-finite slope (a degenerate plane)
    /// counts as 0.
    #[inline]
    pub fn offset(&self, z: &Plane) -> f64 {
        let m = z.dx.abs().max(z.dy.abs());
        let m = if m.is_finite() { m } else { 0.0 };
        m * self.factor as f64 + MIN_RESOLVABLE_DEPTH * self.units as f64
    }

    /// Moves the depth plane `z` by [`PolygonOffset::offset`].
    #[inline]
    pub fn apply(&self, z: &mut Plane) {
        let o = self.offset(z);
        if o.is_finite() {
            z.f0 += o;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// GL 1.5 §3.5.5: o = m · factor + r · units, m the larger slope.
    #[test]
    fn offset_formula() {
        let z = Plane {
            f0: 0.5,
            dx: -0.01,
            dy: 0.003,
        };
        let o = PolygonOffset {
            factor: 2.0,
            units: 4.0,
        };
        assert_eq!(o.offset(&z), 0.01 * 2.0 + 4.0 / 16_777_216.0);
        let mut moved = z;
        o.apply(&mut moved);
        assert_eq!(moved.f0, 0.5 + o.offset(&z));
        assert_eq!((moved.dx, moved.dy), (z.dx, z.dy));
        // Negative factors and units pull towards the viewer.
        let back = PolygonOffset {
            factor: -1.0,
            units: -1.0,
        };
        assert_eq!(back.offset(&z), -0.01 - MIN_RESOLVABLE_DEPTH);
        let nan = Plane {
            f0: 0.5,
            dx: f64::NAN,
            dy: 0.0,
        };
        assert_eq!(o.offset(&nan), 4.0 * MIN_RESOLVABLE_DEPTH);
        assert_eq!(MIN_RESOLVABLE_DEPTH, 2f64.powi(-24));
    }
}
