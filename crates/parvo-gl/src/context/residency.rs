//! Texture residency (GL 1.1 §3.8.11; GL 1.5 §3.8.12): glPrioritizeTextures
//! and glAreTexturesResident. parvo's textures live in memory the CPU
//! samples directly, so every texture is resident; priorities are kept
//! (clamped to [0, 1]) for GL_TEXTURE_PRIORITY and change nothing else.

use super::{Context, GlError, GlResult};

impl Context {
    /// glPrioritizeTextures: texture `names[i]` gets `priorities[i]`
    /// clamped to [0, 1]; zero and names that name no texture are ignored
    /// (GL 1.5 §3.8.12).
    pub fn prioritize_textures(&mut self, names: &[u32], priorities: &[f32]) -> GlResult {
        self.command(|c| {
            for (&name, &p) in names.iter().zip(priorities) {
                if name != 0 && c.names_a_texture(name) {
                    c.priorities.insert(name, super::clamp01(p));
                }
            }
            Ok(())
        })
    }

    /// glAreTexturesResident: `true` (every texture is resident).
    /// GL_INVALID_VALUE, with `false`, when a name is zero or names no
    /// texture.
    pub fn are_textures_resident(&mut self, names: &[u32]) -> GlResult<bool> {
        self.command(|c| {
            if names.iter().any(|&n| n == 0 || !c.names_a_texture(n)) {
                return Err(GlError::InvalidValue);
            }
            Ok(true)
        })
    }

    /// GL_TEXTURE_PRIORITY of texture `name` (1 until prioritized).
    pub fn texture_priority(&self, name: u32) -> f32 {
        self.priorities.get(&name).copied().unwrap_or(1.0)
    }
}
