//! The current tangent (parvo extension, for bump mapping): glTangent*PARVO.
//! GL 1.x has no tangent attribute; parvo adds one, kept and sent with each
//! vertex like the current normal (GL 1.5 §2.7), and an array of them
//! ([`super::VertexArrays::tangent`]). The engine's `parvo::pipeline::bump`
//! says what bump units do with it.

use super::Context;

impl Context {
    /// glTangent4fPARVO: the current tangent (x, y, z) in object space,
    /// pointing along increasing s on the surface, and the handedness w
    /// (the bitangent is sign(w)·(n × t); w = 0 counts as positive). Its
    /// length is the ratio of object-space length to units of s along the
    /// tangent (1 for the usual unit tangents). Allowed between glBegin and
    /// glEnd.
    pub fn tangent4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        self.state.tangent = [x, y, z, w];
    }

    /// glTangent3fPARVO: the tangent with w = 1 (right-handed).
    pub fn tangent3f(&mut self, x: f32, y: f32, z: f32) {
        self.tangent4f(x, y, z, 1.0)
    }

    /// glTangent3dPARVO.
    pub fn tangent3d(&mut self, x: f64, y: f64, z: f64) {
        self.tangent4f(x as f32, y as f32, z as f32, 1.0)
    }

    /// glTangent4dPARVO.
    pub fn tangent4d(&mut self, x: f64, y: f64, z: f64, w: f64) {
        self.tangent4f(x as f32, y as f32, z as f32, w as f32)
    }
}
