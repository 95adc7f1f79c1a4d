//! Colour-index state in an RGBA context (GL 1.5 §2.7 glIndex, §4.2.2
//! glIndexMask, §4.2.3 glClearIndex).
//!
//! A parvo context is RGBA (GL_INDEX_MODE is false, GL_INDEX_BITS 0). The
//! spec keeps the colour-index state in every context and gives it no
//! effect in RGBA mode, so these commands set and report their values and
//! change no pixel: a program written for either mode runs, and draws what
//! its RGBA calls say.

use super::{Context, GlResult};

/// The colour-index values an RGBA context keeps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ColorIndexState {
    /// GL_CURRENT_INDEX (glIndex; initially 1).
    pub current: f32,
    /// GL_INDEX_CLEAR_VALUE (glClearIndex; initially 0).
    pub clear: f32,
    /// GL_INDEX_WRITEMASK (glIndexMask; initially all ones).
    pub write_mask: u32,
}

impl Default for ColorIndexState {
    fn default() -> ColorIndexState {
        ColorIndexState {
            current: 1.0,
            clear: 0.0,
            write_mask: u32::MAX,
        }
    }
}

impl Context {
    /// glIndex: sets the current colour index (allowed between glBegin and
    /// glEnd, like every current attribute).
    pub fn index(&mut self, index: f32) {
        self.state.color_index.current = index;
    }

    /// glClearIndex.
    pub fn clear_index(&mut self, index: f32) -> GlResult {
        self.command(|c| {
            c.state.color_index.clear = index;
            Ok(())
        })
    }

    /// glIndexMask.
    pub fn index_mask(&mut self, mask: u32) -> GlResult {
        self.command(|c| {
            c.state.color_index.write_mask = mask;
            Ok(())
        })
    }
}
