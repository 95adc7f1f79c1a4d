//! Keyframe animation: each track moves one property of the scene
//! (camera, light or object) through its keys, linearly between them and
//! held before the first and after the last.

use super::format::SceneFile;

/// What a track moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    /// `camera.eye`.
    CameraEye,
    /// `camera.target`.
    CameraTarget,
    /// `light.NAME.position` (index into the lights).
    LightPosition(usize),
    /// `object.NAME.translate`.
    Translate(usize),
    /// `object.NAME.rotate` (angle, axis).
    Rotate(usize),
    /// `object.NAME.scale`.
    Scale(usize),
    /// `object.NAME.color`.
    Color(usize),
    /// `object.NAME.texture.N.translate` (the unit's TEXTURE matrix).
    TextureTranslate(usize, usize),
    /// `object.NAME.texture.N.rotate`.
    TextureRotate(usize, usize),
}

impl Target {
    /// The number of values a key of this target has.
    pub fn arity(self) -> usize {
        match self {
            Target::CameraEye | Target::CameraTarget => 3,
            Target::Translate(_) | Target::Scale(_) => 3,
            Target::LightPosition(_) | Target::Rotate(_) | Target::Color(_) => 4,
            Target::TextureTranslate(..) => 2,
            Target::TextureRotate(..) => 1,
        }
    }

    /// Resolves a property path against the scene's named lights and
    /// objects; the error says what was expected.
    pub fn parse(property: &str, scene: &SceneFile) -> Result<Target, String> {
        let parts: Vec<&str> = property.split('.').collect();
        let find_object = |name: &str| {
            scene
                .objects
                .iter()
                .position(|o| o.get_ref().name.as_deref() == Some(name))
                .ok_or_else(|| format!("no object is named `{name}`"))
        };
        match parts.as_slice() {
            ["camera", "eye"] => Ok(Target::CameraEye),
            ["camera", "target"] => Ok(Target::CameraTarget),
            ["light", name, "position"] => scene
                .lights
                .iter()
                .position(|l| l.get_ref().name.as_deref() == Some(*name))
                .map(Target::LightPosition)
                .ok_or_else(|| format!("no light is named `{name}`")),
            ["object", name, "translate"] => find_object(name).map(Target::Translate),
            ["object", name, "rotate"] => find_object(name).map(Target::Rotate),
            ["object", name, "scale"] => find_object(name).map(Target::Scale),
            ["object", name, "color"] => find_object(name).map(Target::Color),
            ["object", name, "texture", unit, what @ ("translate" | "rotate")] => {
                let object = find_object(name)?;
                let units = scene.objects[object].get_ref().textures.len();
                let unit: usize = unit.parse().ok().filter(|&u| u < units).ok_or_else(|| {
                    format!("object `{name}` has no texture unit `{unit}` (it has {units})")
                })?;
                Ok(if *what == "translate" {
                    Target::TextureTranslate(object, unit)
                } else {
                    Target::TextureRotate(object, unit)
                })
            }
            _ => Err(format!(
                "unknown property `{property}`, expected camera.eye, camera.target, \
                 light.NAME.position, object.NAME.translate, .rotate, .scale, .color, \
                 or object.NAME.texture.N.translate or .rotate"
            )),
        }
    }
}

/// A checked track: increasing times, each key of the target's arity.
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    /// What it moves.
    pub target: Target,
    /// Key times in seconds, strictly increasing.
    pub times: Vec<f64>,
    /// One value per key.
    pub values: Vec<Vec<f64>>,
}

impl Track {
    /// The property's value at time `t`.
    pub fn sample(&self, t: f64) -> Vec<f64> {
        let last = self.times.len() - 1;
        if t <= self.times[0] {
            return self.values[0].clone();
        }
        if t >= self.times[last] {
            return self.values[last].clone();
        }
        let i = self.times.partition_point(|&k| k <= t) - 1;
        let f = (t - self.times[i]) / (self.times[i + 1] - self.times[i]);
        self.values[i]
            .iter()
            .zip(&self.values[i + 1])
            .map(|(a, b)| a + (b - a) * f)
            .collect()
    }
}

/// Checks a track's keys against its target (the message says what was
/// expected).
pub fn check(target: Target, times: &[f64], values: &[Vec<f64>]) -> Result<(), String> {
    if times.is_empty() {
        return Err("expected at least one key time".into());
    }
    if times.len() != values.len() {
        return Err(format!(
            "expected as many values as times ({}), found {}",
            times.len(),
            values.len()
        ));
    }
    if times.iter().any(|t| !t.is_finite()) || times.windows(2).any(|w| w[0] >= w[1]) {
        return Err("expected finite key times in strictly increasing order".into());
    }
    let n = target.arity();
    if let Some(v) = values.iter().find(|v| v.len() != n) {
        return Err(format!(
            "expected {n} numbers in each value, found {}",
            v.len()
        ));
    }
    if values.iter().flatten().any(|v| !v.is_finite()) {
        return Err("expected finite numbers in the values".into());
    }
    Ok(())
}

/// The scene at time `t`: a copy of `base` with every track applied.
pub fn at_time(base: &SceneFile, tracks: &[Track], t: f64) -> SceneFile {
    let mut s = base.clone();
    for track in tracks {
        let v = track.sample(t);
        let f3 = |v: &[f64]| [v[0] as f32, v[1] as f32, v[2] as f32];
        match track.target {
            Target::CameraEye => s.camera.eye = [v[0], v[1], v[2]],
            Target::CameraTarget => s.camera.target = [v[0], v[1], v[2]],
            Target::LightPosition(i) => {
                s.lights[i].get_mut().position = [v[0], v[1], v[2], v[3]].map(|c| c as f32)
            }
            Target::Translate(i) => s.objects[i].get_mut().translate = f3(&v),
            Target::Rotate(i) => {
                s.objects[i].get_mut().rotate = [v[0], v[1], v[2], v[3]].map(|c| c as f32)
            }
            Target::Scale(i) => s.objects[i].get_mut().scale = f3(&v),
            Target::Color(i) => {
                s.objects[i].get_mut().color = [v[0], v[1], v[2], v[3]].map(|c| c as f32)
            }
            Target::TextureTranslate(i, u) => {
                s.objects[i].get_mut().textures[u]
                    .get_mut()
                    .matrix
                    .translate = [v[0] as f32, v[1] as f32]
            }
            Target::TextureRotate(i, u) => {
                s.objects[i].get_mut().textures[u].get_mut().matrix.rotate = v[0] as f32
            }
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn track(times: &[f64], values: &[f64]) -> Track {
        Track {
            target: Target::TextureRotate(0, 0),
            times: times.to_vec(),
            values: values.iter().map(|&v| vec![v]).collect(),
        }
    }

    #[test]
    fn sample_holds_outside_and_interpolates_between_keys() {
        let t = track(&[1.0, 2.0, 4.0], &[10.0, 20.0, 0.0]);
        assert_eq!(t.sample(0.0), vec![10.0]);
        assert_eq!(t.sample(1.0), vec![10.0]);
        assert_eq!(t.sample(1.5), vec![15.0]);
        assert_eq!(t.sample(2.0), vec![20.0]);
        assert_eq!(t.sample(3.0), vec![10.0]);
        assert_eq!(t.sample(9.0), vec![0.0]);
    }

    #[test]
    fn check_refuses_bad_keys() {
        let target = Target::CameraEye;
        assert!(check(target, &[], &[]).is_err());
        assert!(check(target, &[0.0, 0.0], &[vec![0.0; 3], vec![0.0; 3]]).is_err());
        assert!(check(target, &[0.0], &[vec![0.0; 2]]).is_err());
        assert!(check(target, &[0.0], &[vec![f64::NAN; 3]]).is_err());
        assert!(check(target, &[0.0, 1.0], &[vec![0.0; 3]]).is_err());
        assert!(check(target, &[0.0, 1.0], &[vec![0.0; 3], vec![1.0; 3]]).is_ok());
    }
}
