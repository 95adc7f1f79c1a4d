//! Display lists through the Rust API (GL 1.5 §5.4): glNewList, glEndList,
//! glCallList, glCallLists, glListBase, glGenLists, glDeleteLists,
//! glIsList, over the shared mechanism of [`crate::lists`].
//!
//! A Rust command joins the list being compiled when it is given to
//! [`Context::list_command`]; between [`Context::new_list`] and
//! [`Context::end_list`] the typed methods called directly still execute
//! at once (the Rust API has no hidden recording).

use super::{Context, GlError, GlResult};
use crate::lists::{self, DisplayLists, HasLists, ListMode, ListNameType};

impl HasLists for Context {
    fn lists(&mut self) -> &mut DisplayLists<Context> {
        &mut self.lists
    }
}

impl Context {
    /// The display lists and their compilation state (GL_LIST_INDEX,
    /// GL_LIST_MODE, GL_LIST_BASE).
    pub fn display_lists(&self) -> &DisplayLists<Context> {
        &self.lists
    }

    /// Runs `f` on the context now, or compiles it into the list being
    /// compiled (running it too under [`ListMode::CompileAndExecute`]).
    /// Errors the commands in `f` generate are recorded when `f` runs.
    pub fn list_command(&mut self, f: impl Fn(&mut Context) + Send + Sync + 'static) {
        lists::submit(self, f);
    }

    /// glNewList: GL_INVALID_VALUE for name 0, GL_INVALID_OPERATION while
    /// a list is being compiled or inside glBegin/glEnd.
    pub fn new_list(&mut self, name: u32, mode: ListMode) -> GlResult {
        self.command(|c| c.lists.begin(name, mode))
    }

    /// glEndList: GL_INVALID_OPERATION with no list being compiled or
    /// inside glBegin/glEnd.
    pub fn end_list(&mut self) -> GlResult {
        self.command(|c| c.lists.end())
    }

    /// glCallList: executes list `name` (compiled as a call when a list is
    /// being compiled). An undefined list, or nesting deeper than
    /// [`lists::MAX_LIST_NESTING`], is ignored.
    pub fn call_list(&mut self, name: u32) {
        lists::submit(self, move |c: &mut Context| lists::call_list(c, name));
    }

    /// glCallLists: `names` are offsets of type `ty` in the caller's
    /// bytes, each added to the list base when executed. GL_INVALID_VALUE
    /// for a negative `n`; `bytes` shorter than `n` names calls the whole
    /// names it holds.
    pub fn call_lists(&mut self, n: i32, ty: ListNameType, bytes: &[u8]) -> GlResult {
        if n < 0 {
            return self.record(Err(GlError::InvalidValue));
        }
        let len = (n as usize).saturating_mul(ty.size()).min(bytes.len());
        let offsets = ty.decode(&bytes[..len]);
        lists::submit(self, move |c: &mut Context| lists::call_lists(c, &offsets));
        Ok(())
    }

    /// glListBase (compiled).
    pub fn list_base(&mut self, base: u32) {
        lists::submit(self, move |c: &mut Context| c.lists.set_base(base));
    }

    /// glGenLists (executes immediately): the first of `range` new, empty
    /// lists, 0 for range 0 or when no run of names is free.
    /// GL_INVALID_VALUE for a negative range, GL_INVALID_OPERATION inside
    /// glBegin/glEnd.
    pub fn gen_lists(&mut self, range: i32) -> GlResult<u32> {
        self.command(|c| c.lists.gen(range))
    }

    /// glDeleteLists (executes immediately). GL_INVALID_VALUE for a
    /// negative range, GL_INVALID_OPERATION inside glBegin/glEnd.
    pub fn delete_lists(&mut self, first: u32, range: i32) -> GlResult {
        self.command(|c| c.lists.delete(first, range))
    }

    /// glIsList (executes immediately).
    pub fn is_list(&self, name: u32) -> bool {
        self.lists.is_list(name)
    }
}

/// The client unpack state (glPixelStore's unpack modes) that a command's
/// pixels are laid out by. A command compiled into a display list unpacks
/// its pixels with the state in effect when it was issued (GL 1.5 §5.4),
/// so the list keeps the bytes with this state beside them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnpackState {
    /// Alignment, row length, skipped rows and pixels.
    pub store: parvo::texture::PixelStore,
    /// Byte swapping, bit order, image height, skipped images.
    pub modes: super::StoreModes,
}

impl Context {
    /// The unpack state in effect now.
    pub fn unpack_state(&self) -> UnpackState {
        UnpackState {
            store: self.state.unpack,
            modes: self.state.pixels.unpack_modes,
        }
    }

    /// Runs `f` with `unpack` in effect, then restores the unpack state
    /// (the replay of a compiled pixel command).
    pub fn with_unpack<R>(&mut self, unpack: UnpackState, f: impl FnOnce(&mut Context) -> R) -> R {
        let saved = self.unpack_state();
        self.set_unpack_state(unpack);
        let r = f(self);
        self.set_unpack_state(saved);
        r
    }

    /// Replaces the whole unpack state (glPixelStore's unpack modes).
    pub fn set_unpack_state(&mut self, unpack: UnpackState) {
        self.state.unpack = unpack.store;
        self.state.pixels.unpack_modes = unpack.modes;
    }
}
