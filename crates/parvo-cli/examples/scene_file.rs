//! The command's face, as a library: load a scene file and render two
//! frames of its animation, the first with the scene's own filters, the
//! second with the viewer's GL_NEAREST override (on the tinted floor of
//! `animated.toml` only level 0, red, remains), and write them as PNGs.
//!
//! `cargo run --example scene_file [SCENE.toml] [OUT_PREFIX]`

use parvo_cli::scene::{Overrides, Renderer, Scene};
use parvo_gl::MinFilter;

fn main() -> anyhow::Result<()> {
    let mut args = std::env::args().skip(1);
    let path = args.next().unwrap_or_else(|| {
        concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/animated.toml").into()
    });
    let prefix = args.next().unwrap_or_else(|| "scene_file".into());
    let scene = Scene::load(path.as_ref())?;
    for note in &scene.notes {
        eprintln!("note: {note}");
    }
    let (w, h) = scene.size();
    let mut renderer = Renderer::new(&scene, w, h)?;
    let nearest = Overrides {
        min_filter: Some(MinFilter::Nearest),
        ..Overrides::default()
    };
    for (i, ov) in [Overrides::default(), nearest].iter().enumerate() {
        let frame = (i as u32 * 4) % scene.frame_count();
        renderer.draw(&scene, &scene.at_frame(frame), ov)?;
        let out = format!("{prefix}_{i}.png");
        parvo_cli::png::write(renderer.gl.framebuffer(), out.as_ref())?;
        println!("wrote {out} (frame {frame})");
    }
    Ok(())
}
