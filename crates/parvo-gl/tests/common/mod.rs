//! Helpers for the Mesa-diff integration tests (`tests/mesa_diff.rs`,
//! `tests/examples_diff.rs`).

pub mod compare;
pub mod diff;
pub mod image;
pub mod netpbm;
pub mod toolchain;
