//! Multisample state (GL 1.5 §3.2.1, §4.1.3, ARB_multisample).
//!
//! parvo's framebuffer has one sample per pixel: GL_SAMPLE_BUFFERS is 0
//! and GL_SAMPLES 0, and the spec then gives GL_MULTISAMPLE, the sample
//! coverage and alpha-to-coverage no effect. The state is kept and
//! reported, so programs that set it run and draw as without it (the
//! capabilities are kept by the C ABI's capability table).

use super::{Context, GlResult};

/// glSampleCoverage's values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampleCoverage {
    /// GL_SAMPLE_COVERAGE_VALUE, clamped to [0, 1] (initially 1).
    pub value: f32,
    /// GL_SAMPLE_COVERAGE_INVERT (initially false).
    pub invert: bool,
}

impl Default for SampleCoverage {
    fn default() -> SampleCoverage {
        SampleCoverage {
            value: 1.0,
            invert: false,
        }
    }
}

impl Context {
    /// glSampleCoverage: `value` is clamped to [0, 1] (NaN counts as 0).
    pub fn sample_coverage(&mut self, value: f32, invert: bool) -> GlResult {
        self.command(|c| {
            c.state.sample_coverage = SampleCoverage {
                value: if value.is_nan() {
                    0.0
                } else {
                    value.clamp(0.0, 1.0)
                },
                invert,
            };
            Ok(())
        })
    }
}
