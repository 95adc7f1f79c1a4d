//! glSampleCoverage (GL 1.5 §4.1.3, ARB_multisample; the semantics are in
//! `context/multisample.rs`) and the multisample glGet state.

use super::gl_cmd;
use super::query::Value;
use crate::gl::*;
use crate::GlState;

/// `glSampleCoverage`: the value is clamped to [0, 1]; no effect on
/// drawing (one sample per pixel).
#[no_mangle]
pub extern "C" fn glSampleCoverage(value: GLclampf, invert: GLboolean) {
    gl_cmd(move |os| {
        let _ = os.gl.sample_coverage(value, invert != 0);
    })
}

/// The glGet values of the multisample state, or `None` if `pname` is not
/// one of them.
pub(crate) fn query(s: &GlState, pname: GLenum) -> Option<Vec<Value>> {
    Some(match pname {
        GL_SAMPLE_BUFFERS | GL_SAMPLES => vec![Value::Int(0)],
        GL_SAMPLE_COVERAGE_VALUE => vec![Value::Float(s.sample_coverage.value as f64)],
        GL_SAMPLE_COVERAGE_INVERT => vec![Value::Bool(s.sample_coverage.invert)],
        _ => return None,
    })
}

exports! {
    glSampleCoverage;
    alias glSampleCoverageARB => glSampleCoverage(value: GLclampf, invert: GLboolean);
}
