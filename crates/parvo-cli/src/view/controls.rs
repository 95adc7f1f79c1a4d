//! The viewer's state, apart from any window: the orbit camera (orbit,
//! pan, zoom about the scene's target) and the toggles the keys cycle,
//! turned into the scene's camera and the renderer's [`Overrides`].

use crate::scene::format::{Camera, SceneFile};
use crate::scene::Overrides;
use parvo::texture::{AreaFilter, MinFilter};

/// The min filters the F key cycles through after the scene's own.
const MIN_FILTERS: [MinFilter; 6] = [
    MinFilter::Nearest,
    MinFilter::Linear,
    MinFilter::NearestMipmapNearest,
    MinFilter::LinearMipmapNearest,
    MinFilter::NearestMipmapLinear,
    MinFilter::LinearMipmapLinear,
];

/// The anisotropies the A key cycles through after the scene's own.
const ANISOTROPIES: [f32; 5] = [1.0, 2.0, 4.0, 8.0, 16.0];

/// The camera as the mouse moves it: yaw and pitch of the eye about the
/// target, its distance, and the target moved by panning.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Orbit {
    /// Angle about the up (y) axis, radians.
    pub yaw: f64,
    /// Angle above the horizontal, radians, within ±89°.
    pub pitch: f64,
    /// Eye-to-target distance.
    pub distance: f64,
    /// The point orbited.
    pub target: [f64; 3],
}

impl Orbit {
    /// The orbit that puts the eye where `camera` has it.
    pub fn from_camera(camera: &Camera) -> Orbit {
        let d = [0, 1, 2].map(|k| camera.eye[k] - camera.target[k]);
        let distance = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt().max(1e-3);
        Orbit {
            yaw: d[0].atan2(d[2]),
            pitch: (d[1] / distance).clamp(-1.0, 1.0).asin(),
            distance,
            target: camera.target,
        }
    }

    /// The eye position.
    pub fn eye(&self) -> [f64; 3] {
        let (cp, sp) = (self.pitch.cos(), self.pitch.sin());
        let (cy, sy) = (self.yaw.cos(), self.yaw.sin());
        let t = self.target;
        [
            t[0] + self.distance * cp * sy,
            t[1] + self.distance * sp,
            t[2] + self.distance * cp * cy,
        ]
    }

    /// Turns by a mouse drag of (dx, dy) pixels.
    pub fn rotate(&mut self, dx: f64, dy: f64) {
        let limit = 89f64.to_radians();
        self.yaw -= dx * 0.01;
        self.pitch = (self.pitch + dy * 0.01).clamp(-limit, limit);
    }

    /// Moves the target in the view plane by a drag of (dx, dy) pixels.
    pub fn pan(&mut self, dx: f64, dy: f64) {
        let k = self.distance * 0.002;
        let (cy, sy) = (self.yaw.cos(), self.yaw.sin());
        // The view's right vector is (cos yaw, 0, −sin yaw); up is y for
        // the small pitches panning is used at.
        self.target[0] -= dx * k * cy;
        self.target[2] += dx * k * sy;
        self.target[1] += dy * k;
    }

    /// Zooms by `steps` wheel notches (positive: closer).
    pub fn zoom(&mut self, steps: f64) {
        self.distance = (self.distance * 0.9f64.powf(steps)).clamp(1e-2, 1e4);
    }
}

/// What the keys have set.
#[derive(Debug, Clone, PartialEq)]
pub struct Controls {
    /// The orbit, once the mouse has moved the camera (`None`: the scene's).
    pub orbit: Option<Orbit>,
    /// Index into the min filters after the scene's own (0: the scene's).
    pub min_filter: usize,
    /// Index into the anisotropies (0: the scene's).
    pub anisotropy: usize,
    /// 0: the scene's area filter, 1: none, 2: EWA.
    pub area: usize,
    /// 0: the scene's interpolation, 1: perspective-correct, 2: affine.
    pub perspective: usize,
    /// Tint mip levels.
    pub tint: bool,
    /// The overrides' switches (wireframe, textures, lighting, fog).
    pub wireframe: bool,
    /// Texturing on.
    pub textures: bool,
    /// Lighting on.
    pub lighting: bool,
    /// Fog on.
    pub fog: bool,
    /// The animation is paused.
    pub paused: bool,
}

impl Default for Controls {
    fn default() -> Controls {
        Controls {
            orbit: None,
            min_filter: 0,
            anisotropy: 0,
            area: 0,
            perspective: 0,
            tint: false,
            wireframe: false,
            textures: true,
            lighting: true,
            fog: true,
            paused: false,
        }
    }
}

/// A key the viewer acts on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Action {
    /// F: the next min filter.
    MinFilter,
    /// A: the next anisotropy.
    Anisotropy,
    /// E: the next area filter.
    AreaFilter,
    /// P: perspective-correct / affine.
    Perspective,
    /// M: tint mip levels.
    Tint,
    /// W: wireframe.
    Wireframe,
    /// T: textures.
    Textures,
    /// L: lighting.
    Lighting,
    /// G: fog.
    Fog,
    /// Space: pause the animation.
    Pause,
    /// R: the scene's camera and settings back.
    Reset,
}

impl Controls {
    /// Applies a key.
    pub fn act(&mut self, action: Action) {
        match action {
            Action::MinFilter => self.min_filter = (self.min_filter + 1) % (MIN_FILTERS.len() + 1),
            Action::Anisotropy => {
                self.anisotropy = (self.anisotropy + 1) % (ANISOTROPIES.len() + 1)
            }
            Action::AreaFilter => self.area = (self.area + 1) % 3,
            Action::Perspective => self.perspective = (self.perspective + 1) % 3,
            Action::Tint => self.tint = !self.tint,
            Action::Wireframe => self.wireframe = !self.wireframe,
            Action::Textures => self.textures = !self.textures,
            Action::Lighting => self.lighting = !self.lighting,
            Action::Fog => self.fog = !self.fog,
            Action::Pause => self.paused = !self.paused,
            Action::Reset => *self = Controls::default(),
        }
    }

    /// The orbit, started from the scene's camera on first use.
    pub fn orbit_mut(&mut self, camera: &Camera) -> &mut Orbit {
        self.orbit.get_or_insert_with(|| Orbit::from_camera(camera))
    }

    /// The renderer's overrides.
    pub fn overrides(&self) -> Overrides {
        Overrides {
            min_filter: self.min_filter.checked_sub(1).map(|i| MIN_FILTERS[i]),
            anisotropy: self.anisotropy.checked_sub(1).map(|i| ANISOTROPIES[i]),
            area_filter: match self.area {
                1 => Some(AreaFilter::None),
                2 => Some(AreaFilter::Ewa),
                _ => None,
            },
            perspective_correct: match self.perspective {
                1 => Some(true),
                2 => Some(false),
                _ => None,
            },
            tint_levels: self.tint.then_some(true),
            wireframe: self.wireframe,
            textures: self.textures,
            lighting: self.lighting,
            fog: self.fog,
        }
    }

    /// `state` with the orbit's camera (unchanged until the mouse moves it).
    pub fn apply_camera(&self, state: &mut SceneFile) {
        if let Some(o) = &self.orbit {
            state.camera.eye = o.eye();
            state.camera.target = o.target;
        }
    }

    /// The state shown in the title.
    pub fn describe(&self) -> String {
        let min = match self.min_filter.checked_sub(1).map(|i| MIN_FILTERS[i]) {
            None => "scene's".to_string(),
            Some(f) => format!("{f:?}"),
        };
        let aniso = match self.anisotropy.checked_sub(1).map(|i| ANISOTROPIES[i]) {
            None => "scene's".to_string(),
            Some(a) => format!("{a}x"),
        };
        let area = ["scene's", "none", "EWA"][self.area];
        let interp = ["scene's", "perspective", "affine"][self.perspective];
        let on = |b: bool| if b { "on" } else { "off" };
        format!(
            "[F]min {min} [A]aniso {aniso} [E]area {area} [P]{interp} [M]tint {} [W]wire {} \
             [T]tex {} [L]light {} [G]fog {}{}",
            on(self.tint),
            on(self.wireframe),
            on(self.textures),
            on(self.lighting),
            on(self.fog),
            if self.paused { " paused" } else { "" }
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn camera(eye: [f64; 3], target: [f64; 3]) -> Camera {
        let text = format!("eye = {eye:?}\ntarget = {target:?}\n");
        toml::from_str(&text).unwrap()
    }

    #[test]
    fn the_orbit_starts_at_the_scenes_eye() {
        let c = camera([1.0, 2.0, 3.0], [0.5, 0.0, -1.0]);
        let eye = Orbit::from_camera(&c).eye();
        for k in 0..3 {
            assert!((eye[k] - c.eye[k]).abs() < 1e-9, "{eye:?}");
        }
    }

    #[test]
    fn orbiting_keeps_the_distance_and_zoom_changes_it() {
        let c = camera([0.0, 0.0, 5.0], [0.0; 3]);
        let mut o = Orbit::from_camera(&c);
        o.rotate(100.0, 40.0);
        let e = o.eye();
        let d = (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt();
        assert!((d - 5.0).abs() < 1e-9);
        o.rotate(0.0, 1e6);
        assert!(o.pitch <= 89f64.to_radians());
        o.zoom(1.0);
        assert!((o.distance - 4.5).abs() < 1e-9);
        o.pan(10.0, 0.0);
        assert!(o.target[0] != 0.0);
    }

    #[test]
    fn keys_cycle_back_to_the_scenes_settings() {
        let mut c = Controls::default();
        assert_eq!(c.overrides(), Overrides::default());
        for _ in 0..7 {
            c.act(Action::MinFilter);
        }
        assert_eq!(c.min_filter, 0);
        c.act(Action::MinFilter);
        assert_eq!(c.overrides().min_filter, Some(MinFilter::Nearest));
        c.act(Action::AreaFilter);
        c.act(Action::AreaFilter);
        assert_eq!(c.overrides().area_filter, Some(AreaFilter::Ewa));
        c.act(Action::Perspective);
        c.act(Action::Perspective);
        assert_eq!(c.overrides().perspective_correct, Some(false));
        c.act(Action::Wireframe);
        assert!(c.overrides().wireframe);
        assert!(c.describe().contains("affine"));
        c.act(Action::Reset);
        assert_eq!(c, Controls::default());
    }
}
