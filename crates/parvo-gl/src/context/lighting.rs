//! Lighting (GL 1.5 §2.14): glLight, glMaterial, glLightModel and
//! glColorMaterial, their queries, and the state the draw's
//! [`parvo::pipeline::Lighting`] is resolved from.
//!
//! Light positions and spot directions are stored in eye space, as GL
//! stores and returns them: transformed by the modelview matrix in force
//! when glLight is called (the direction by its upper-left 3x3). While
//! GL_COLOR_MATERIAL is enabled, the material components glColorMaterial
//! names track the current colour at all times: enabling it, calling
//! glColorMaterial, and every glColor copy the current colour into them,
//! and glMaterial leaves them alone (as Mesa does). glMaterial between
//! glBegin and glEnd applies from the next vertex on.

use super::{Cap, Context, GlError, GlResult};
use glam::{Mat3, Vec3, Vec4};
use parvo::pipeline::{
    ColorControl, ColorMaterial, ColorMaterialMode, Face, Light, LightModel, Lighting, Material,
    MaterialChange, MAX_LIGHTS,
};

/// A glLight parameter and its value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LightParam {
    /// GL_AMBIENT.
    Ambient([f32; 4]),
    /// GL_DIFFUSE.
    Diffuse([f32; 4]),
    /// GL_SPECULAR.
    Specular([f32; 4]),
    /// GL_POSITION, in object coordinates (stored times the modelview).
    Position([f32; 4]),
    /// GL_SPOT_DIRECTION, in object coordinates (stored times the
    /// modelview's upper-left 3x3).
    SpotDirection([f32; 3]),
    /// GL_SPOT_EXPONENT: [0, 128], else GL_INVALID_VALUE.
    SpotExponent(f32),
    /// GL_SPOT_CUTOFF: [0, 90] or 180, else GL_INVALID_VALUE.
    SpotCutoff(f32),
    /// GL_CONSTANT_ATTENUATION: ≥ 0, else GL_INVALID_VALUE.
    ConstantAttenuation(f32),
    /// GL_LINEAR_ATTENUATION: ≥ 0, else GL_INVALID_VALUE.
    LinearAttenuation(f32),
    /// GL_QUADRATIC_ATTENUATION: ≥ 0, else GL_INVALID_VALUE.
    QuadraticAttenuation(f32),
}

/// A glMaterial parameter and its value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MaterialParam {
    /// GL_AMBIENT.
    Ambient([f32; 4]),
    /// GL_DIFFUSE.
    Diffuse([f32; 4]),
    /// GL_SPECULAR.
    Specular([f32; 4]),
    /// GL_EMISSION.
    Emission([f32; 4]),
    /// GL_AMBIENT_AND_DIFFUSE: both at once.
    AmbientAndDiffuse([f32; 4]),
    /// GL_SHININESS: [0, 128], else GL_INVALID_VALUE.
    Shininess(f32),
}

/// A glLightModel parameter and its value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LightModelParam {
    /// GL_LIGHT_MODEL_AMBIENT.
    Ambient([f32; 4]),
    /// GL_LIGHT_MODEL_LOCAL_VIEWER.
    LocalViewer(bool),
    /// GL_LIGHT_MODEL_TWO_SIDE.
    TwoSide(bool),
    /// GL_LIGHT_MODEL_COLOR_CONTROL.
    ColorControl(ColorControl),
}

/// The lighting state of a context (GL 1.5 tables 6.10–6.11).
#[derive(Debug, Clone, PartialEq)]
pub struct LightingState {
    /// GL_LIGHTING.
    pub enabled: bool,
    /// Each light's parameters (positions and directions in eye space).
    pub lights: [Light; MAX_LIGHTS],
    /// GL_LIGHT0 .. GL_LIGHT7.
    pub light_enabled: [bool; MAX_LIGHTS],
    /// The front material.
    pub front: Material,
    /// The back material.
    pub back: Material,
    /// The light model.
    pub model: LightModel,
    /// glColorMaterial (GL_COLOR_MATERIAL_FACE, _PARAMETER).
    pub color_material: ColorMaterial,
    /// GL_COLOR_MATERIAL.
    pub color_material_enabled: bool,
    /// GL_PER_PIXEL_LIGHTING_PARVO.
    pub per_pixel: bool,
    /// glMaterial between glBegin and glEnd: the materials at glBegin and
    /// the changes since.
    pending: Option<Pending>,
}

/// Material changes inside an open glBegin.
#[derive(Debug, Clone, PartialEq)]
struct Pending {
    front: Material,
    back: Material,
    changes: Vec<MaterialChange>,
}

impl Default for LightingState {
    fn default() -> LightingState {
        LightingState {
            enabled: false,
            lights: std::array::from_fn(Light::initial),
            light_enabled: [false; MAX_LIGHTS],
            front: Material::default(),
            back: Material::default(),
            model: LightModel::default(),
            color_material: ColorMaterial::default(),
            color_material_enabled: false,
            per_pixel: false,
            pending: None,
        }
    }
}

impl LightingState {
    /// The draw's lighting: `None` with GL_LIGHTING off.
    pub(crate) fn resolve(&self) -> Option<Lighting> {
        if !self.enabled {
            return None;
        }
        let (front, back, changes) = match &self.pending {
            Some(p) => (p.front, p.back, p.changes.clone()),
            None => (self.front, self.back, Vec::new()),
        };
        Some(Lighting {
            lights: std::array::from_fn(|i| self.light_enabled[i].then_some(self.lights[i])),
            front,
            back,
            model: self.model,
            color_material: self.color_material_enabled.then_some(self.color_material),
            per_pixel: self.per_pixel,
            material_changes: changes,
        })
    }

    /// The current colour into the tracked material components, while
    /// GL_COLOR_MATERIAL is enabled.
    pub(crate) fn track_color(&mut self, color: [f32; 4]) {
        if !self.color_material_enabled {
            return;
        }
        let cm = self.color_material;
        cm.apply(true, &mut self.front, color);
        cm.apply(false, &mut self.back, color);
    }

    /// glEnable / glDisable of a lighting capability. Enabling
    /// GL_COLOR_MATERIAL copies the current colour `color` into the
    /// tracked components.
    pub(crate) fn set_cap(&mut self, cap: Cap, on: bool, color: [f32; 4]) {
        match cap {
            Cap::Lighting => self.enabled = on,
            Cap::Light(i) => self.light_enabled[i] = on,
            Cap::ColorMaterial => {
                self.color_material_enabled = on;
                self.track_color(color);
            }
            Cap::PerPixelLighting => self.per_pixel = on,
            _ => {}
        }
    }

    /// glIsEnabled of a lighting capability.
    pub(crate) fn is_enabled(&self, cap: Cap) -> bool {
        match cap {
            Cap::Lighting => self.enabled,
            Cap::Light(i) => self.light_enabled[i],
            Cap::ColorMaterial => self.color_material_enabled,
            Cap::PerPixelLighting => self.per_pixel,
            _ => false,
        }
    }

    /// A glBegin opens: no material change yet.
    pub(crate) fn begin(&mut self) {
        self.pending = None;
    }

    /// The glBegin's draw is done.
    pub(crate) fn end(&mut self) {
        self.pending = None;
    }
}

/// The light index of `light`, or GL_INVALID_ENUM past GL_LIGHT7.
fn light_index(light: usize) -> GlResult<usize> {
    if light < MAX_LIGHTS {
        Ok(light)
    } else {
        Err(GlError::InvalidEnum)
    }
}

/// `v` if `ok`, else GL_INVALID_VALUE.
fn valid(v: f32, ok: bool) -> GlResult<f32> {
    if ok {
        Ok(v)
    } else {
        Err(GlError::InvalidValue)
    }
}

impl Context {
    /// glLight on light `light` (0 for GL_LIGHT0): GL_INVALID_ENUM past
    /// GL_LIGHT7; GL_INVALID_VALUE for a spot exponent outside [0, 128], a
    /// cutoff outside [0, 90] other than 180, or a negative attenuation;
    /// GL_INVALID_OPERATION between glBegin and glEnd. The position is
    /// stored times the current modelview matrix, the spot direction times
    /// its upper-left 3x3.
    pub fn light(&mut self, light: usize, param: LightParam) -> GlResult {
        self.command(|c| {
            let i = light_index(light)?;
            let modelview = c.state.modelview.top();
            let l = &mut c.state.lighting.lights[i];
            match param {
                LightParam::Ambient(v) => l.ambient = v,
                LightParam::Diffuse(v) => l.diffuse = v,
                LightParam::Specular(v) => l.specular = v,
                LightParam::Position(p) => {
                    l.position = (modelview * Vec4::from_array(p)).to_array();
                }
                LightParam::SpotDirection(d) => {
                    l.spot_direction =
                        (Mat3::from_mat4(modelview) * Vec3::from_array(d)).to_array();
                }
                LightParam::SpotExponent(e) => {
                    l.spot_exponent = valid(e, (0.0..=128.0).contains(&e))?;
                }
                LightParam::SpotCutoff(a) => {
                    l.spot_cutoff = valid(a, (0.0..=90.0).contains(&a) || a == 180.0)?;
                }
                LightParam::ConstantAttenuation(k) => l.constant_attenuation = valid(k, k >= 0.0)?,
                LightParam::LinearAttenuation(k) => l.linear_attenuation = valid(k, k >= 0.0)?,
                LightParam::QuadraticAttenuation(k) => {
                    l.quadratic_attenuation = valid(k, k >= 0.0)?;
                }
            }
            Ok(())
        })
    }

    /// Light `light`'s parameters as glGetLight reports them (position and
    /// spot direction in eye space): GL_INVALID_ENUM past GL_LIGHT7,
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn get_light(&mut self, light: usize) -> GlResult<Light> {
        self.command(|c| Ok(c.state.lighting.lights[light_index(light)?]))
    }

    /// glMaterial on `face`: GL_INVALID_VALUE for a shininess outside
    /// [0, 128]. Allowed between glBegin and glEnd, where it applies to
    /// the vertices given after it. Components that GL_COLOR_MATERIAL
    /// makes track the current colour are left as they are.
    pub fn material(&mut self, face: Face, param: MaterialParam) -> GlResult {
        let r = self.set_material(face, param);
        self.record(r)
    }

    fn set_material(&mut self, face: Face, param: MaterialParam) -> GlResult {
        if let MaterialParam::Shininess(s) = param {
            valid(s, (0.0..=128.0).contains(&s))?;
        }
        let vertices = self.begin.as_ref().map(|(_, v)| v.len());
        let l = &mut self.state.lighting;
        if vertices.is_some() && l.pending.is_none() {
            l.pending = Some(Pending {
                front: l.front,
                back: l.back,
                changes: Vec::new(),
            });
        }
        let tracked = l.color_material_enabled.then_some(l.color_material);
        for (front, m) in [(true, &mut l.front), (false, &mut l.back)] {
            if !(if front { face.front() } else { face.back() }) {
                continue;
            }
            // The tracked components keep the current colour.
            let keep = *m;
            match param {
                MaterialParam::Ambient(v) => m.ambient = v,
                MaterialParam::Diffuse(v) => m.diffuse = v,
                MaterialParam::Specular(v) => m.specular = v,
                MaterialParam::Emission(v) => m.emission = v,
                MaterialParam::AmbientAndDiffuse(v) => {
                    m.ambient = v;
                    m.diffuse = v;
                }
                MaterialParam::Shininess(s) => m.shininess = s,
            }
            if let Some(cm) = tracked {
                let [emission, ambient, diffuse, specular] = cm.tracks(front);
                if emission {
                    m.emission = keep.emission;
                }
                if ambient {
                    m.ambient = keep.ambient;
                }
                if diffuse {
                    m.diffuse = keep.diffuse;
                }
                if specular {
                    m.specular = keep.specular;
                }
            }
        }
        if let (Some(n), Some(p)) = (vertices, &mut l.pending) {
            let change = MaterialChange {
                first_vertex: n as u32,
                front: l.front,
                back: l.back,
            };
            match p.changes.last_mut() {
                Some(last) if last.first_vertex == change.first_vertex => *last = change,
                _ => p.changes.push(change),
            }
        }
        Ok(())
    }

    /// The material of `face` as glGetMaterial reports it:
    /// GL_INVALID_ENUM for [`Face::FrontAndBack`], GL_INVALID_OPERATION
    /// between glBegin and glEnd.
    pub fn get_material(&mut self, face: Face) -> GlResult<Material> {
        self.command(|c| match face {
            Face::Front => Ok(c.state.lighting.front),
            Face::Back => Ok(c.state.lighting.back),
            Face::FrontAndBack => Err(GlError::InvalidEnum),
        })
    }

    /// glLightModel: GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn light_model(&mut self, param: LightModelParam) -> GlResult {
        self.command(|c| {
            let m = &mut c.state.lighting.model;
            match param {
                LightModelParam::Ambient(v) => m.ambient = v,
                LightModelParam::LocalViewer(b) => m.local_viewer = b,
                LightModelParam::TwoSide(b) => m.two_side = b,
                LightModelParam::ColorControl(cc) => m.color_control = cc,
            }
            Ok(())
        })
    }

    /// glColorMaterial: GL_INVALID_OPERATION between glBegin and glEnd.
    /// With GL_COLOR_MATERIAL enabled the newly named components take the
    /// current colour at once.
    pub fn color_material(&mut self, face: Face, mode: ColorMaterialMode) -> GlResult {
        self.command(|c| {
            c.state.lighting.color_material = ColorMaterial { face, mode };
            let color = c.state.color;
            c.state.lighting.track_color(color);
            Ok(())
        })
    }
}
