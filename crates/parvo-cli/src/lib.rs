//! The library behind the `parvo` command: the gallery, the quality
//! measurement and the bench scenes (shared with the criterion benches).

pub mod bench;
pub mod font;
pub mod gallery;
pub mod info;
pub mod minify;
pub mod plane;
pub mod png;
pub mod progress;
pub mod quality;
pub mod render;
pub mod scene;
pub mod textures;
pub mod view;
