//! Display lists (GL 1.5 §5.4): named, recorded sequences of commands.
//!
//! One mechanism serves both APIs. [`DisplayLists<T>`] keeps the names,
//! the list being compiled, the list base and the nesting depth; a command
//! is a closure over the state it acts on (`T`): [`crate::Context`] for the
//! Rust API, the C ABI's OSMesa context for the C one. A command joins
//! lists by being handed to [`submit`] instead
//! of being run directly: while a list is being compiled the closure is
//! stored (and, under [`ListMode::CompileAndExecute`], also run); otherwise
//! it runs at once. Because the closure runs the command's own validation
//! when it is executed, the errors of a compiled command are generated when
//! the list is executed, as the spec says; arguments given by pointer (and
//! client state such as the unpack modes) are read before the closure is
//! made, when the command is issued.
//!
//! Which commands execute immediately (never compiled) is the spec's table
//! in §5.4; see `docs/ARCHITECTURE.md`.

use crate::GlError;
use std::collections::BTreeMap;
use std::fmt;
use std::sync::Arc;

/// The deepest glCallList nesting that executes (GL_MAX_LIST_NESTING);
/// calls deeper than this are ignored, as GL 1.5 §5.4 allows.
pub const MAX_LIST_NESTING: u32 = 64;

/// The most names one glGenLists makes (each is an empty list in
/// memory); more is GL_OUT_OF_MEMORY.
pub const MAX_GEN_RANGE: u64 = 1 << 20;

/// One recorded command: a closure over the state it acts on.
pub type Command<T> = Arc<dyn Fn(&mut T) + Send + Sync>;

/// The mode of glNewList.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ListMode {
    /// GL_COMPILE: commands are only recorded.
    Compile,
    /// GL_COMPILE_AND_EXECUTE: commands are executed, then recorded.
    CompileAndExecute,
}

/// The list being compiled.
struct Open<T> {
    name: u32,
    mode: ListMode,
    commands: Vec<Command<T>>,
}

/// Every display list of a context, and the state of their compilation
/// and execution (GL_LIST_INDEX, GL_LIST_MODE, GL_LIST_BASE).
pub struct DisplayLists<T> {
    /// The defined lists by name; an empty list is defined too (glGenLists
    /// creates empty lists).
    lists: BTreeMap<u32, Arc<[Command<T>]>>,
    open: Option<Open<T>>,
    base: u32,
    depth: u32,
}

impl<T> Default for DisplayLists<T> {
    fn default() -> Self {
        DisplayLists {
            lists: BTreeMap::new(),
            open: None,
            base: 0,
            depth: 0,
        }
    }
}

impl<T> Clone for DisplayLists<T> {
    fn clone(&self) -> Self {
        DisplayLists {
            lists: self.lists.clone(),
            open: self.open.as_ref().map(|o| Open {
                name: o.name,
                mode: o.mode,
                commands: o.commands.clone(),
            }),
            base: self.base,
            depth: self.depth,
        }
    }
}

impl<T> fmt::Debug for DisplayLists<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("DisplayLists")
            .field("lists", &self.lists.len())
            .field("compiling", &self.compiling())
            .field("base", &self.base)
            .finish()
    }
}

impl<T> DisplayLists<T> {
    /// No lists, none being compiled, base 0.
    pub fn new() -> Self {
        Self::default()
    }

    /// The mode of the list being compiled, if any.
    pub fn compiling(&self) -> Option<ListMode> {
        self.open.as_ref().map(|o| o.mode)
    }

    /// GL_LIST_INDEX: the name of the list being compiled, 0 if none.
    pub fn list_index(&self) -> u32 {
        self.open.as_ref().map_or(0, |o| o.name)
    }

    /// GL_LIST_BASE.
    pub fn base(&self) -> u32 {
        self.base
    }

    /// glListBase's effect.
    pub fn set_base(&mut self, base: u32) {
        self.base = base;
    }

    /// glGenLists: the first of `range` consecutive unused names, each
    /// made an empty list; 0 when `range` is 0 or no such run of names
    /// exists. GL_INVALID_VALUE for a negative range, GL_OUT_OF_MEMORY
    /// past [`MAX_GEN_RANGE`] names at once.
    pub fn gen(&mut self, range: i32) -> Result<u32, GlError> {
        if range < 0 {
            return Err(GlError::InvalidValue);
        }
        if range == 0 {
            return Ok(0);
        }
        if range as u64 > MAX_GEN_RANGE {
            // Each generated name is an empty list kept in memory.
            return Err(GlError::OutOfMemory);
        }
        let range = range as u64;
        // Candidate starts: 1 and just past each used name, in order.
        let mut start: u64 = 1;
        for &used in self.lists.keys() {
            let used = used as u64;
            if used >= start + range {
                break;
            }
            if used >= start {
                start = used + 1;
            }
        }
        if start + range - 1 > u32::MAX as u64 {
            return Ok(0);
        }
        for n in start..start + range {
            self.lists.insert(n as u32, Arc::from(Vec::new()));
        }
        Ok(start as u32)
    }

    /// glIsList: whether `name` is a defined list.
    pub fn is_list(&self, name: u32) -> bool {
        self.lists.contains_key(&name)
    }

    /// glDeleteLists: deletes lists `first .. first + range` (unused names
    /// are ignored). GL_INVALID_VALUE for a negative range.
    pub fn delete(&mut self, first: u32, range: i32) -> Result<(), GlError> {
        if range < 0 {
            return Err(GlError::InvalidValue);
        }
        let last = (first as u64 + range as u64).min(u32::MAX as u64 + 1);
        let doomed: Vec<u32> = self
            .lists
            .range(first..)
            .map(|(&n, _)| n)
            .take_while(|&n| (n as u64) < last)
            .collect();
        for n in doomed {
            self.lists.remove(&n);
        }
        Ok(())
    }

    /// glNewList: starts compiling list `name`. GL_INVALID_VALUE for name
    /// 0, GL_INVALID_OPERATION while another list is being compiled. The
    /// list's old contents stay until glEndList replaces them.
    pub fn begin(&mut self, name: u32, mode: ListMode) -> Result<(), GlError> {
        if self.open.is_some() {
            return Err(GlError::InvalidOperation);
        }
        if name == 0 {
            return Err(GlError::InvalidValue);
        }
        self.open = Some(Open {
            name,
            mode,
            commands: Vec::new(),
        });
        Ok(())
    }

    /// glEndList: the compiled list replaces the named one.
    /// GL_INVALID_OPERATION when no list is being compiled.
    pub fn end(&mut self) -> Result<(), GlError> {
        let open = self.open.take().ok_or(GlError::InvalidOperation)?;
        self.lists.insert(open.name, Arc::from(open.commands));
        Ok(())
    }

    /// Records `cmd` into the list being compiled (nothing if none).
    pub fn record(&mut self, cmd: Command<T>) {
        if let Some(open) = &mut self.open {
            open.commands.push(cmd);
        }
    }

    /// The commands of list `name`, if it is defined.
    pub fn get(&self, name: u32) -> Option<Arc<[Command<T>]>> {
        self.lists.get(&name).cloned()
    }

    /// The number of commands list `name` holds (0 if undefined).
    pub fn len_of(&self, name: u32) -> usize {
        self.lists.get(&name).map_or(0, |l| l.len())
    }
}

/// Gives the display lists of a state `T` (implemented by the Rust
/// context and the C ABI's context).
pub trait HasLists: Sized {
    /// The lists.
    fn lists(&mut self) -> &mut DisplayLists<Self>;
}

/// Runs command `f` on `t`: records it into the list being compiled (after
/// running it, under GL_COMPILE_AND_EXECUTE), or runs it when no list is
/// being compiled.
pub fn submit<T: HasLists>(t: &mut T, f: impl Fn(&mut T) + Send + Sync + 'static) {
    match t.lists().compiling() {
        None => f(t),
        Some(mode) => {
            if mode == ListMode::CompileAndExecute {
                f(t);
            }
            // Executing `f` may not end the list (glEndList is never
            // compiled), so the list is still open here.
            t.lists().record(Arc::new(f));
        }
    }
}

/// Executes list `name` at nesting depth `depth` of the current
/// glCallList: a list that is undefined, or called deeper than
/// [`MAX_LIST_NESTING`], is ignored.
pub fn execute_at<T: HasLists>(t: &mut T, name: u32, depth: u32) {
    if depth >= MAX_LIST_NESTING {
        return;
    }
    let Some(list) = t.lists().get(name) else {
        return;
    };
    let saved = t.lists().depth;
    t.lists().depth = depth + 1;
    for cmd in list.iter() {
        cmd(t);
    }
    t.lists().depth = saved;
}

/// glCallList issued by the application or by a list being executed: the
/// nesting depth is that of the list executing now (0 at top level).
pub fn call_list<T: HasLists>(t: &mut T, name: u32) {
    let depth = t.lists().depth;
    execute_at(t, name, depth);
}

/// Resets the nesting depth for a call from the application (after a
/// panic in a list, the depth it left is not kept).
pub fn reset_depth<T: HasLists>(t: &mut T) {
    t.lists().depth = 0;
}

/// The list offsets of glCallLists' `lists` array for each type it takes
/// (GL 1.5 §5.4, table 5.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ListNameType {
    /// GL_BYTE.
    Byte,
    /// GL_UNSIGNED_BYTE.
    UnsignedByte,
    /// GL_SHORT.
    Short,
    /// GL_UNSIGNED_SHORT.
    UnsignedShort,
    /// GL_INT.
    Int,
    /// GL_UNSIGNED_INT.
    UnsignedInt,
    /// GL_FLOAT.
    Float,
    /// GL_2_BYTES: big-endian pairs of unsigned bytes.
    TwoBytes,
    /// GL_3_BYTES.
    ThreeBytes,
    /// GL_4_BYTES.
    FourBytes,
}

impl ListNameType {
    /// Bytes per name.
    pub fn size(self) -> usize {
        match self {
            ListNameType::Byte | ListNameType::UnsignedByte => 1,
            ListNameType::Short | ListNameType::UnsignedShort | ListNameType::TwoBytes => 2,
            ListNameType::ThreeBytes => 3,
            _ => 4,
        }
    }

    /// The offsets in `bytes` (native byte order for the integer and
    /// float types, big-endian for GL_n_BYTES); a trailing partial name is
    /// dropped. Signed and float offsets wrap to u32 as GL adds them to the
    /// base in unsigned arithmetic.
    pub fn decode(self, bytes: &[u8]) -> Vec<u32> {
        bytes
            .chunks_exact(self.size())
            .map(|b| match self {
                ListNameType::Byte => b[0] as i8 as i32 as u32,
                ListNameType::UnsignedByte => b[0] as u32,
                ListNameType::Short => i16::from_ne_bytes([b[0], b[1]]) as i32 as u32,
                ListNameType::UnsignedShort => u16::from_ne_bytes([b[0], b[1]]) as u32,
                ListNameType::Int => i32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as u32,
                ListNameType::UnsignedInt => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
                ListNameType::Float => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as i64 as u32,
                ListNameType::TwoBytes => (b[0] as u32) << 8 | b[1] as u32,
                ListNameType::ThreeBytes => (b[0] as u32) << 16 | (b[1] as u32) << 8 | b[2] as u32,
                ListNameType::FourBytes => u32::from_be_bytes([b[0], b[1], b[2], b[3]]),
            })
            .collect()
    }
}

/// glCallLists' effect, executed: each offset plus the list base at
/// execution time names a list to call.
pub fn call_lists<T: HasLists>(t: &mut T, offsets: &[u32]) {
    for &o in offsets {
        let name = t.lists().base.wrapping_add(o);
        call_list(t, name);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Default)]
    struct Log {
        lists: DisplayLists<Log>,
        seen: Vec<u32>,
    }
    impl HasLists for Log {
        fn lists(&mut self) -> &mut DisplayLists<Log> {
            &mut self.lists
        }
    }

    #[test]
    fn gen_finds_the_first_free_run() {
        let mut l = DisplayLists::<Log>::new();
        assert_eq!(l.gen(3), Ok(1));
        assert_eq!(l.gen(2), Ok(4));
        l.delete(2, 1).unwrap();
        assert_eq!(l.gen(2), Ok(6));
        assert_eq!(l.gen(1), Ok(2));
        assert_eq!(l.gen(0), Ok(0));
        assert_eq!(l.gen(-1), Err(GlError::InvalidValue));
        assert!(l.is_list(7) && !l.is_list(8) && !l.is_list(0));
    }

    #[test]
    fn nesting_stops_at_the_limit() {
        let mut log = Log::default();
        log.lists.begin(1, ListMode::Compile).unwrap();
        submit(&mut log, |l: &mut Log| {
            let d = l.lists.depth;
            l.seen.push(d)
        });
        submit(&mut log, |l: &mut Log| call_list(l, 1));
        log.lists.end().unwrap();
        assert!(log.seen.is_empty());
        call_list(&mut log, 1);
        assert_eq!(log.seen, (1..=MAX_LIST_NESTING).collect::<Vec<_>>());
        assert_eq!(log.lists.depth, 0);
    }

    #[test]
    fn n_bytes_are_big_endian() {
        assert_eq!(ListNameType::TwoBytes.decode(&[1, 2, 3]), vec![258]);
        assert_eq!(ListNameType::ThreeBytes.decode(&[0, 1, 2]), vec![258]);
        assert_eq!(ListNameType::Byte.decode(&[255]), vec![u32::MAX]);
    }
}
