//! `parvo view`: a window (minifb) showing a scene, drawn continuously at
//! the window's size through the same [`Renderer`] as `parvo render`, so
//! an untouched view is the rendered picture. The mouse orbits (left
//! drag), pans (right drag, or shift + left) and zooms (wheel); the keys
//! of [`controls::Action`] toggle filters and effects; the title shows the
//! state and the frame time. `--screenshot FILE --frames N` draws N frames
//! and saves the last, for tests under Xvfb.

pub mod controls;

use crate::scene::{Renderer, Scene};
use anyhow::{anyhow, Context as _, Result};
use controls::{Action, Controls};
use minifb::{Key, KeyRepeat, MouseButton, MouseMode, Window, WindowOptions};
use std::path::PathBuf;
use std::time::Instant;

/// What `parvo view` was asked.
#[derive(Debug, Clone)]
pub struct Options {
    /// The scene file.
    pub scene: PathBuf,
    /// The window's initial size (default: the scene's).
    pub size: Option<(u32, u32)>,
    /// Save the last frame here and close.
    pub screenshot: Option<PathBuf>,
    /// With `screenshot`: the frames to draw first (default 1).
    pub frames: Option<u32>,
    /// Render threads.
    pub threads: Option<usize>,
}

const KEYS: [(Key, Action); 11] = [
    (Key::F, Action::MinFilter),
    (Key::A, Action::Anisotropy),
    (Key::E, Action::AreaFilter),
    (Key::P, Action::Perspective),
    (Key::M, Action::Tint),
    (Key::W, Action::Wireframe),
    (Key::T, Action::Textures),
    (Key::L, Action::Lighting),
    (Key::G, Action::Fog),
    (Key::Space, Action::Pause),
    (Key::R, Action::Reset),
];

/// Runs `parvo view`.
pub fn run(o: &Options) -> Result<()> {
    if o.frames == Some(0) {
        return Err(anyhow!("--frames must be at least 1"));
    }
    if o.frames.is_some() && o.screenshot.is_none() {
        return Err(anyhow!("--frames needs --screenshot FILE"));
    }
    let pool = crate::render::thread_pool(o.threads)?;
    pool.install(|| view(o))
}

fn view(o: &Options) -> Result<()> {
    let scene = Scene::load(&o.scene)?;
    for note in &scene.notes {
        eprintln!("parvo: note: {note}");
    }
    let (w, h) = o.size.unwrap_or(scene.size());
    let name = o.scene.display().to_string();
    let mut window = Window::new(
        &format!("parvo view — {name}"),
        w as usize,
        h as usize,
        WindowOptions {
            resize: o.screenshot.is_none(),
            ..WindowOptions::default()
        },
    )
    .map_err(|e| anyhow!("cannot open a window (is DISPLAY set to a running X server?): {e}"))?;
    let mut renderer = Renderer::new(&scene, w, h)?;
    let mut controls = Controls::default();
    let mut buffer: Vec<u32> = Vec::new();
    let mut frame: u32 = 0;
    let mut drawn: u32 = 0;
    let mut last_mouse: Option<(f32, f32)> = None;
    let budget = o.screenshot.as_ref().map(|_| o.frames.unwrap_or(1));
    while window.is_open() && !window.is_key_down(Key::Escape) && !window.is_key_down(Key::Q) {
        if budget.is_none() {
            handle_input(&window, &scene, &mut controls, &mut last_mouse);
        }
        let (ww, wh) = window.get_size();
        let (ww, wh) = (ww.max(1) as u32, wh.max(1) as u32);
        if budget.is_none()
            && (ww, wh)
                != (
                    renderer.gl.framebuffer().width(),
                    renderer.gl.framebuffer().height(),
                )
        {
            renderer.gl.resize(ww, wh)?;
        }
        let start = Instant::now();
        let mut state = scene.at_frame(frame % scene.frame_count());
        controls.apply_camera(&mut state);
        renderer.draw(&scene, &state, &controls.overrides())?;
        let ms = start.elapsed().as_secs_f64() * 1e3;
        let fb = renderer.gl.framebuffer();
        let (fw, fh) = (fb.width() as usize, fb.height() as usize);
        buffer.clear();
        buffer.extend(
            fb.to_rgba8_top_down()
                .chunks_exact(4)
                .map(|p| u32::from_be_bytes([0, p[0], p[1], p[2]])),
        );
        drawn += 1;
        if budget == Some(drawn) {
            let path = o
                .screenshot
                .as_ref()
                .expect("a budget comes with a screenshot");
            crate::png::write(renderer.gl.framebuffer(), path)?;
            println!("wrote {} ({fw}x{fh}, frame {frame})", path.display());
            return Ok(());
        }
        window.set_title(&format!(
            "parvo view — {name} — frame {frame} — {ms:.1} ms — {}",
            controls.describe()
        ));
        window
            .update_with_buffer(&buffer, fw, fh)
            .context("showing the frame")?;
        if !controls.paused {
            frame = frame.wrapping_add(1);
        }
    }
    Ok(())
}

fn handle_input(
    window: &Window,
    scene: &Scene,
    controls: &mut Controls,
    last_mouse: &mut Option<(f32, f32)>,
) {
    for (key, action) in KEYS {
        if window.is_key_pressed(key, KeyRepeat::No) {
            controls.act(action);
        }
    }
    let mouse = window.get_mouse_pos(MouseMode::Pass);
    let left = window.get_mouse_down(MouseButton::Left);
    let right = window.get_mouse_down(MouseButton::Right);
    let shift = window.is_key_down(Key::LeftShift) || window.is_key_down(Key::RightShift);
    if let (Some((x, y)), Some((px, py))) = (mouse, *last_mouse) {
        let (dx, dy) = ((x - px) as f64, (y - py) as f64);
        if (left || right) && (dx != 0.0 || dy != 0.0) {
            let orbit = controls.orbit_mut(&scene.file.camera);
            if right || shift {
                orbit.pan(dx, dy);
            } else {
                orbit.rotate(dx, dy);
            }
        }
    }
    *last_mouse = mouse;
    if let Some((_, wheel)) = window.get_scroll_wheel() {
        if wheel != 0.0 {
            controls
                .orbit_mut(&scene.file.camera)
                .zoom(wheel.signum() as f64);
        }
    }
}
