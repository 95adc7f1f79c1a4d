//! Perspective-correct interpolation at the horizon (GL 1.5 §3.5.1,
//! equation 3.6; §3.8.8 GL_NEAREST texel selection), against the exact
//! ray–plane intersection in f64.
//!
//! A ground plane y = 0 receding towards the horizon is drawn with a
//! texture whose texels encode their own indices (red = i, green = j) under
//! GL_NEAREST and GL_REPEAT. At every covered pixel the eye ray through the
//! pixel centre is intersected with the plane; where that point lies more
//! than 10⁻³ texel from a texel edge, the pixel must show exactly the texel
//! it falls in, up to what the f32 vertex pipeline of any GL allows: the
//! bar is the count of Mesa's best driver on the same scene
//! (`tests/c_truth/ground_plane.c`, run under softpipe and llvmpipe when a
//! C compiler and Mesa's OSMesa are present; else the counts measured with
//! Mesa 22.3 on Debian 12, written beside each scene).

#[allow(dead_code)] // the Mesa-diff helpers this test does not use
mod common;

use common::toolchain;
use parvo::pipeline::Primitive;
use parvo::texture::{BaseFormat, MagFilter, MinFilter, PixelFormat, PixelType};
use parvo_gl::{glu, Cap, ClearMask, Context, MatrixMode, TexParam, TextureTarget};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

const T2D: TextureTarget = TextureTarget::Texture2D;

/// A ground-plane scene: camera, window, the plane's extent and its
/// texture coordinates.
struct Scene {
    width: u32,
    height: u32,
    fovy: f64,
    near: f64,
    far: f64,
    eye: [f64; 3],
    center: [f64; 3],
    /// x range of the plane.
    x: [f64; 2],
    /// z range of the plane (near edge first).
    z: [f64; 2],
    /// s over the x range, t over the z range.
    s: [f64; 2],
    t: [f64; 2],
    /// Texture side (a power of two up to 256: indices fit a byte).
    tex: u32,
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn normalize(a: [f64; 3]) -> [f64; 3] {
    let l = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    a.map(|v| v / l)
}

impl Scene {
    /// The texel coordinates (u, v) = (s, t) · size where the eye ray
    /// through window point (wx, wy) meets the plane, or `None` when it
    /// misses the drawn rectangle.
    fn truth(&self, wx: f64, wy: f64) -> Option<(f64, f64)> {
        let f = 1.0 / (self.fovy.to_radians() / 2.0).tan();
        let aspect = self.width as f64 / self.height as f64;
        let ex = (2.0 * wx / self.width as f64 - 1.0) * aspect / f;
        let ey = (2.0 * wy / self.height as f64 - 1.0) / f;
        // gluLookAt's basis: side, up, −forward.
        let fwd = normalize(sub(self.center, self.eye));
        let side = normalize(cross(fwd, [0.0, 1.0, 0.0]));
        let up = cross(side, fwd);
        let dir: [f64; 3] = std::array::from_fn(|k| ex * side[k] + ey * up[k] + fwd[k]);
        if dir[1] >= 0.0 {
            return None;
        }
        let k = -self.eye[1] / dir[1];
        let (x, z) = (self.eye[0] + k * dir[0], self.eye[2] + k * dir[2]);
        let fx = (x - self.x[0]) / (self.x[1] - self.x[0]);
        let fz = (z - self.z[0]) / (self.z[1] - self.z[0]);
        if !(0.0..=1.0).contains(&fx) || !(0.0..=1.0).contains(&fz) {
            return None;
        }
        let n = self.tex as f64;
        let s = self.s[0] + fx * (self.s[1] - self.s[0]);
        let t = self.t[0] + fz * (self.t[1] - self.t[0]);
        Some((s * n, t * n))
    }

    fn render(&self, perspective: bool) -> Vec<u8> {
        let (w, h) = (self.width, self.height);
        let mut gl = Context::new(w, h).unwrap();
        let n = self.tex;
        let texels: Vec<u8> = (0..n * n)
            .flat_map(|k| [(k % n) as u8, (k / n) as u8, 255, 255])
            .collect();
        gl.bind_texture(T2D, 1).unwrap();
        gl.tex_image_2d(
            T2D,
            0,
            BaseFormat::Rgba,
            n as i32,
            n as i32,
            0,
            PixelFormat::Rgba,
            PixelType::UnsignedByte,
            Some(&texels),
        )
        .unwrap();
        gl.tex_parameter(T2D, TexParam::MinFilter(MinFilter::Nearest))
            .unwrap();
        gl.tex_parameter(T2D, TexParam::MagFilter(MagFilter::Nearest))
            .unwrap();
        gl.enable(Cap::Texture2D).unwrap();
        if !perspective {
            gl.hint(
                parvo_gl::HintTarget::PerspectiveCorrection,
                parvo_gl::HintMode::Fastest,
            )
            .unwrap();
        }
        gl.matrix_mode(MatrixMode::Projection).unwrap();
        glu::perspective(&mut gl, self.fovy, w as f64 / h as f64, self.near, self.far).unwrap();
        gl.matrix_mode(MatrixMode::Modelview).unwrap();
        let [ex, ey, ez] = self.eye;
        let [cx, cy, cz] = self.center;
        glu::look_at(&mut gl, ex, ey, ez, cx, cy, cz, 0.0, 1.0, 0.0).unwrap();
        gl.clear(ClearMask::COLOR).unwrap();
        gl.begin(Primitive::Quads).unwrap();
        for (i, j) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
            gl.tex_coord2d(self.s[i], self.t[j]);
            gl.vertex3d(self.x[i], 0.0, self.z[j]);
        }
        gl.end().unwrap();
        let mut out = vec![0u8; (w * h * 4) as usize];
        gl.read_pixels(
            0,
            0,
            w as i32,
            h as i32,
            PixelFormat::Rgba,
            PixelType::UnsignedByte,
            &mut out,
        )
        .unwrap();
        out
    }

    /// (pixels compared, pixels on the wrong texel, worst texel distance,
    /// where).
    fn wrong_texels(&self, perspective: bool) -> Count {
        self.count(&self.render(perspective))
    }

    /// The scene rendered by Mesa's `driver` through OSMesa, or why not.
    fn render_with_mesa(&self, driver: &str) -> Result<Vec<u8>, String> {
        let (dir, exe) = mesa_program()?;
        let out = dir.join(format!("{driver}-{}x{}.rgba", self.width, self.height));
        let _ = std::fs::remove_file(&out);
        let num = |v: f64| format!("{v:?}");
        let mut args: Vec<String> = vec![
            out.display().to_string(),
            self.width.to_string(),
            self.height.to_string(),
            self.tex.to_string(),
        ];
        args.extend(
            [self.fovy, self.near, self.far]
                .iter()
                .chain(&self.eye)
                .chain(&self.center)
                .chain(&self.x)
                .chain(&self.z)
                .chain(&self.s)
                .chain(&self.t)
                .map(|&v| num(v)),
        );
        let status = std::process::Command::new(&exe)
            .args(&args)
            .env_remove("LD_LIBRARY_PATH")
            .env("GALLIUM_DRIVER", driver)
            .status()
            .map_err(|e| e.to_string())?;
        if !status.success() {
            return Err(format!("ground_plane under {driver}: {status}"));
        }
        std::fs::read(&out).map_err(|e| e.to_string())
    }

    fn count(&self, img: &[u8]) -> Count {
        assert_eq!(img.len(), (self.width * self.height * 4) as usize);
        let n = self.tex as i64;
        let (mut compared, mut wrong, mut worst, mut at) = (0, 0, 0.0f64, (0, 0));
        for y in 0..self.height {
            for x in 0..self.width {
                let p = &img[((y * self.width + x) * 4) as usize..][..4];
                if p[2] != 255 {
                    continue;
                }
                let Some((u, v)) = self.truth(x as f64 + 0.5, y as f64 + 0.5) else {
                    continue;
                };
                let edge = |c: f64| {
                    let f = c - c.floor();
                    f.min(1.0 - f)
                };
                if edge(u) <= 1e-3 || edge(v) <= 1e-3 {
                    continue;
                }
                compared += 1;
                let (ti, tj) = (
                    (u.floor() as i64).rem_euclid(n),
                    (v.floor() as i64).rem_euclid(n),
                );
                if (p[0] as i64, p[1] as i64) != (ti, tj) {
                    wrong += 1;
                    // Distance in texels, modulo the repeat.
                    let d = |got: i64, want: i64| {
                        let d = (got - want).rem_euclid(n);
                        d.min(n - d) as f64
                    };
                    let dist = d(p[0] as i64, ti).max(d(p[1] as i64, tj));
                    if dist > worst {
                        worst = dist;
                        at = (x, y);
                    }
                }
            }
        }
        Count {
            compared,
            wrong,
            worst,
            at,
        }
    }
}

/// `tests/c_truth/ground_plane.c` compiled against Mesa once for all
/// tests: (scratch directory, executable), or why not.
fn mesa_program() -> Result<(PathBuf, PathBuf), String> {
    static PROGRAM: OnceLock<Result<(PathBuf, PathBuf), String>> = OnceLock::new();
    PROGRAM
        .get_or_init(|| {
            let cc = toolchain::find_c_compiler().ok_or("no C compiler")?;
            let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("horizon");
            std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
            let exe = dir.join("ground_plane_mesa");
            let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/c_truth/ground_plane.c");
            let libs: Vec<String> = toolchain::MESA_LIBS.iter().map(|s| s.to_string()).collect();
            toolchain::compile(&cc, &source, &exe, &libs)
                .map_err(|e| format!("no Mesa OSMesa: {}", e.lines().next().unwrap_or("")))?;
            Ok((dir, exe))
        })
        .clone()
}

/// What the comparison with the truth found.
#[derive(Debug, Clone, Copy)]
struct Count {
    /// Pixels compared.
    compared: usize,
    /// Of those, on the wrong texel.
    wrong: usize,
    /// The largest distance from the right texel, in texels.
    worst: f64,
    /// Where.
    at: (u32, u32),
}

/// The scene a user tried: y = 0 from x −20..20, z 1..−60, under
/// gluPerspective(50, 4/3, 0.1, 100) and gluLookAt(0.3, 1, 0, 0.8, 0.3, −6),
/// coordinates 0..24 by 0..40 on a 128² texture (up to 5120 texels).
fn user_scene(width: u32, height: u32) -> Scene {
    Scene {
        width,
        height,
        fovy: 50.0,
        near: 0.1,
        far: 100.0,
        eye: [0.3, 1.0, 0.0],
        center: [0.8, 0.3, -6.0],
        x: [-20.0, 20.0],
        z: [1.0, -60.0],
        s: [0.0, 24.0],
        t: [0.0, 40.0],
        tex: 128,
    }
}

/// parvo's wrong-texel count on `scene` must not exceed Mesa's best
/// driver's: measured now if Mesa is here, else `recorded` (softpipe,
/// llvmpipe).
fn check(name: &str, scene: &Scene, recorded: [usize; 2]) {
    let c = scene.wrong_texels(true);
    println!(
        "{name}: parvo {} of {} pixels on the wrong texel (worst {} texels at {:?})",
        c.wrong, c.compared, c.worst, c.at
    );
    assert!(c.compared > 100_000, "{name}: only {} compared", c.compared);
    let mesa: Vec<usize> = ["softpipe", "llvmpipe"]
        .iter()
        .zip(recorded)
        .map(|(driver, recorded)| match scene.render_with_mesa(driver) {
            Ok(img) => {
                let m = scene.count(&img);
                println!("{name}: Mesa {driver} {} of {}", m.wrong, m.compared);
                m.wrong
            }
            Err(why) => {
                println!("{name}: Mesa {driver} not run ({why}); recorded {recorded}");
                recorded
            }
        })
        .collect();
    let best = mesa.iter().copied().min().unwrap_or(0);
    assert!(
        c.wrong <= best,
        "{name}: parvo has {} pixels on the wrong texel (worst {} texels at {:?}), Mesa's best {best}",
        c.wrong,
        c.worst,
        c.at
    );
}

#[test]
fn user_plane_to_the_horizon_no_worse_than_mesa() {
    check("640x480", &user_scene(640, 480), [9, 5]);
    check("1024x768", &user_scene(1024, 768), [14, 21]);
}

/// A camera 5 cm above the ground looking almost along it: every row near
/// the horizon spans hundreds of texels, with coordinates up to 8192
/// texels on a 256² texture.
#[test]
fn grazing_plane_no_worse_than_mesa() {
    let scene = Scene {
        width: 800,
        height: 600,
        fovy: 40.0,
        near: 0.01,
        far: 500.0,
        eye: [-3.0, 0.05, 2.0],
        center: [4.0, 0.02, -30.0],
        x: [-30.0, 30.0],
        z: [4.0, -200.0],
        s: [0.0, 16.0],
        t: [0.0, 32.0],
        tex: 256,
    };
    check("grazing", &scene, [194, 180]);
}

/// The same scene with affine interpolation (GL_FASTEST) is wrong almost
/// everywhere: the comparison can fail.
#[test]
fn affine_interpolation_is_caught() {
    let scene = user_scene(640, 480);
    let c = scene.wrong_texels(false);
    assert!(c.wrong * 2 > c.compared, "{c:?}");
}
