//! Fog (GL 1.5 §3.10): the fog coordinate per vertex (the eye-space
//! distance, approximated by |z_e| as the spec allows, or the vertex's
//! glFogCoord), interpolated as one more varying, and per pixel in lanes
//! the fog factor f of GL_LINEAR, GL_EXP or GL_EXP2, clamped to [0, 1],
//! and C' = f·C + (1 − f)·C_f on R, G, B (alpha unchanged). It runs after
//! the colour sum (§3.9) and before the coverage of smooth points and
//! lines is applied (§3.11).

use super::env::BlockColors;
use crate::raster::{group, group_mut, Bits, BLOCK_PIXELS, GROUP};

/// GL_FOG_MODE.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum FogMode {
    /// GL_LINEAR: f = (end − c) / (end − start).
    Linear,
    /// GL_EXP (the initial mode): f = exp(−density · c).
    #[default]
    Exp,
    /// GL_EXP2: f = exp(−(density · c)²).
    Exp2,
}

/// GL_FOG_COORDINATE_SOURCE.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum FogSource {
    /// GL_FRAGMENT_DEPTH (the initial source): c is the eye-space distance,
    /// which parvo approximates by |z_e| at each vertex, interpolated.
    #[default]
    FragmentDepth,
    /// GL_FOG_COORDINATE: c is the vertex's fog coordinate
    /// ([`super::VertexInput::fog_coord`]), interpolated.
    FogCoordinate,
}

/// The fog state of a draw (glFog), when GL_FOG is on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fog {
    /// GL_FOG_MODE.
    pub mode: FogMode,
    /// GL_FOG_DENSITY (≥ 0).
    pub density: f32,
    /// GL_FOG_START.
    pub start: f32,
    /// GL_FOG_END.
    pub end: f32,
    /// GL_FOG_COLOR, components in [0, 1].
    pub color: [f32; 4],
    /// GL_FOG_COORDINATE_SOURCE.
    pub source: FogSource,
}

impl Default for Fog {
    fn default() -> Self {
        Fog {
            mode: FogMode::Exp,
            density: 1.0,
            start: 0.0,
            end: 1.0,
            color: [0.0; 4],
            source: FogSource::FragmentDepth,
        }
    }
}

impl Fog {
    /// The fog coordinate of a vertex at eye position `eye` (before the
    /// divide by w_e, as |z_e| is taken) with glFogCoord `coord`.
    #[inline]
    pub fn vertex_coord(&self, eye_z: f32, coord: f32) -> f32 {
        match self.source {
            FogSource::FragmentDepth => eye_z.abs(),
            FogSource::FogCoordinate => coord,
        }
    }
}

/// A draw's fog, resolved once: the constants of its factor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResolvedFog {
    mode: FogMode,
    /// GL_LINEAR: end and 1 / (end − start) (0 when start = end, so that f
    /// is 0 or 1, never NaN); GL_EXP, GL_EXP2: the density.
    a: f32,
    b: f32,
    color: [f32; 3],
}

impl ResolvedFog {
    /// Resolves `fog`.
    pub fn new(fog: &Fog) -> ResolvedFog {
        let (a, b) = match fog.mode {
            FogMode::Linear => {
                let span = fog.end - fog.start;
                let inv = if span != 0.0 && span.is_finite() {
                    1.0 / span
                } else {
                    0.0
                };
                (fog.end, inv)
            }
            FogMode::Exp | FogMode::Exp2 => (fog.density, 0.0),
        };
        ResolvedFog {
            mode: fog.mode,
            a,
            b,
            color: [fog.color[0], fog.color[1], fog.color[2]],
        }
    }

    /// The fog factor at fog coordinate `c`, clamped to [0, 1] (NaN to 0).
    #[inline(always)]
    pub fn factor(&self, c: f32) -> f32 {
        let f = match self.mode {
            // With start = end the factor is a step at c = end.
            FogMode::Linear if self.b == 0.0 => {
                if c <= self.a {
                    1.0
                } else {
                    0.0
                }
            }
            FogMode::Linear => (self.a - c) * self.b,
            FogMode::Exp => (-(self.a * c)).exp(),
            FogMode::Exp2 => {
                let dc = self.a * c;
                (-(dc * dc)).exp()
            }
        };
        // Not `clamp`: max(NaN, 0) is 0, so a NaN coordinate fogs fully.
        #[allow(clippy::manual_clamp)]
        f.max(0.0).min(1.0)
    }

    /// Fogs the block's colour in the live `groups` with the interpolated
    /// fog coordinates `coord`. Plain loops, inlined into the fragment
    /// stage's per-instruction-set functions; `exp` is the platform's,
    /// lane by lane, the same function whatever the instruction set.
    #[inline(always)]
    pub fn apply(&self, color: &mut BlockColors, coord: &[f32; BLOCK_PIXELS], groups: u8) {
        for g in Bits(groups as u64) {
            let c = group(coord, g);
            let mut f = [0.0f32; GROUP];
            for l in 0..GROUP {
                f[l] = self.factor(c[l]);
            }
            for (k, fog) in self.color.iter().enumerate() {
                let ch = group_mut(&mut color[k], g);
                for l in 0..GROUP {
                    ch[l] = f[l] * ch[l] + (1.0 - f[l]) * fog;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn resolved(mode: FogMode, density: f32, start: f32, end: f32) -> ResolvedFog {
        ResolvedFog::new(&Fog {
            mode,
            density,
            start,
            end,
            ..Fog::default()
        })
    }

    /// GL 1.5 §3.10, equations 3.24–3.26, at chosen coordinates.
    #[test]
    fn fog_factors_per_3_10() {
        let lin = resolved(FogMode::Linear, 1.0, 2.0, 10.0);
        assert_eq!(lin.factor(2.0), 1.0);
        assert_eq!(lin.factor(6.0), 0.5);
        assert_eq!(lin.factor(8.0), 0.25);
        assert_eq!(lin.factor(10.0), 0.0);
        assert_eq!(lin.factor(0.0), 1.0, "clamped");
        assert_eq!(lin.factor(20.0), 0.0, "clamped");
        let exp = resolved(FogMode::Exp, 0.5, 0.0, 1.0);
        assert_eq!(exp.factor(0.0), 1.0);
        assert_eq!(exp.factor(2.0), (-1.0f32).exp());
        assert!((exp.factor(4.0) - 0.135_335_28).abs() < 1e-7);
        let exp2 = resolved(FogMode::Exp2, 0.5, 0.0, 1.0);
        assert_eq!(exp2.factor(2.0), (-1.0f32).exp());
        assert!((exp2.factor(4.0) - 0.018_315_64).abs() < 1e-7);
        // Negative fog coordinates (glFogCoord): exp grows past 1, clamped.
        assert_eq!(exp.factor(-3.0), 1.0);
        // Bad input: NaN and infinities give factors in [0, 1].
        for f in [lin, exp, exp2] {
            for c in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e30] {
                let v = f.factor(c);
                assert!((0.0..=1.0).contains(&v), "{c} {v}");
            }
        }
        // start = end: a step, never NaN.
        let step = resolved(FogMode::Linear, 1.0, 3.0, 3.0);
        assert_eq!(
            (step.factor(2.0), step.factor(3.0), step.factor(4.0)),
            (1.0, 1.0, 0.0)
        );
    }

    /// C' = f·C + (1 − f)·C_f on RGB, alpha untouched.
    #[test]
    fn blends_towards_the_fog_colour() {
        let fog = ResolvedFog::new(&Fog {
            mode: FogMode::Linear,
            start: 0.0,
            end: 4.0,
            color: [1.0, 0.5, 0.0, 0.25],
            ..Fog::default()
        });
        let mut color: BlockColors = [
            [0.0; BLOCK_PIXELS],
            [1.0; BLOCK_PIXELS],
            [0.5; BLOCK_PIXELS],
            [0.75; BLOCK_PIXELS],
        ];
        let coord = [1.0; BLOCK_PIXELS];
        fog.apply(&mut color, &coord, 0b1111);
        assert_eq!(color[0][0], 0.25);
        assert_eq!(color[1][5], 0.875);
        assert_eq!(color[2][63], 0.375);
        assert_eq!(color[3][9], 0.75);
    }

    #[test]
    fn vertex_coordinate_sources() {
        let mut fog = Fog::default();
        assert_eq!(fog.vertex_coord(-3.5, 9.0), 3.5);
        fog.source = FogSource::FogCoordinate;
        assert_eq!(fog.vertex_coord(-3.5, -9.0), -9.0);
    }
}
