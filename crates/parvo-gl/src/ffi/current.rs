//! Live contexts and the per-thread current context.
//!
//! An `OSMesaContext` handed to C is an opaque, never-dereferenced number:
//! a key into the registry of live contexts. Every handle C passes back is
//! looked up there, so a stale, foreign or garbage pointer is refused
//! instead of followed. The current context is per thread, as in Mesa.
//!
//! A context is current on at most one thread: OSMesaMakeCurrent refuses
//! (GL_FALSE) a context current on another thread, and a thread that ends
//! gives its current context up. Each context also sits behind its own
//! mutex, so that a C program that shares one across threads anyway (say,
//! by calling GL on a thread after another made the context current there
//! too) cannot cause a data race: the calls are serialised.

use super::binding::OsContext;
use crate::gl::GLenum;
use std::cell::RefCell;
use std::collections::BTreeMap;
use std::sync::{Arc, Mutex, MutexGuard, PoisonError};
use std::thread::ThreadId;

/// The C type behind `OSMesaContext` (`struct osmesa_context`): opaque.
#[repr(C)]
pub struct osmesa_context {
    _opaque: [u8; 0],
}

/// `OSMesaContext`: an opaque handle to an OSMesa rendering context.
#[allow(non_camel_case_types)]
pub type OSMesaContext = *mut osmesa_context;

/// A registered context.
pub(crate) type Shared = Arc<Mutex<OsContext>>;

struct Registry {
    next_id: usize,
    live: BTreeMap<usize, Shared>,
}

static REGISTRY: Mutex<Registry> = Mutex::new(Registry {
    next_id: 1,
    live: BTreeMap::new(),
});

/// The current context of this thread: its handle and the context.
struct Current {
    handle: usize,
    ctx: Shared,
    /// This thread.
    thread: ThreadId,
}

impl Drop for Current {
    /// Giving the context up (another made current, released, or the
    /// thread ending) frees it for other threads.
    fn drop(&mut self) {
        let mut ctx = lock(&self.ctx);
        if ctx.owner == Some(self.thread) {
            ctx.owner = None;
        }
    }
}

thread_local! {
    static CURRENT: RefCell<Option<Current>> = const { RefCell::new(None) };
}

fn registry() -> MutexGuard<'static, Registry> {
    REGISTRY.lock().unwrap_or_else(PoisonError::into_inner)
}

/// Locks a context, recovering it if a caught panic poisoned the lock.
pub(crate) fn lock(ctx: &Shared) -> MutexGuard<'_, OsContext> {
    ctx.lock().unwrap_or_else(PoisonError::into_inner)
}

/// Registers `ctx` and returns its new handle (never NULL).
pub(crate) fn register(ctx: OsContext) -> OSMesaContext {
    let mut reg = registry();
    // Handles step by 16 so they look like aligned pointers to C code that
    // prints or compares them; they are never dereferenced.
    let id = reg.next_id;
    reg.next_id += 1;
    let handle = id << 4;
    reg.live.insert(handle, Arc::new(Mutex::new(ctx)));
    handle as OSMesaContext
}

/// The live context behind `handle`, if it is one of ours.
pub(crate) fn lookup(handle: OSMesaContext) -> Option<Shared> {
    registry().live.get(&(handle as usize)).cloned()
}

/// Removes `handle` from the registry; returns the context if it was live.
pub(crate) fn unregister(handle: OSMesaContext) -> Option<Shared> {
    registry().live.remove(&(handle as usize))
}

/// Makes `ctx` (registered as `handle`) current on this thread, or none.
/// The caller has made this thread the context's owner (and holds no
/// context's lock: the previous current context is locked to give it up).
pub(crate) fn set_current(current: Option<(OSMesaContext, Shared)>) {
    let thread = std::thread::current().id();
    let _ = CURRENT.try_with(|c| {
        let new = current.map(|(handle, ctx)| Current {
            handle: handle as usize,
            ctx,
            thread,
        });
        let old = std::mem::replace(&mut *c.borrow_mut(), new);
        // Dropped outside the borrow: its Drop locks the old context.
        drop(old);
    });
}

/// This thread's current context handle and context, if any.
pub(crate) fn current() -> Option<(OSMesaContext, Shared)> {
    CURRENT
        .try_with(|c| {
            c.borrow()
                .as_ref()
                .map(|cur| (cur.handle as OSMesaContext, cur.ctx.clone()))
        })
        .ok()
        .flatten()
}

/// Runs `f` on this thread's current context; without one (or once it has
/// been destroyed) does nothing and returns `default`, as GL calls made
/// with no current context have no effect.
pub(crate) fn with_current<R>(default: R, f: impl FnOnce(&mut OsContext) -> R) -> R {
    let Some((_, ctx)) = current() else {
        return default;
    };
    let mut guard = lock(&ctx);
    if guard.destroyed {
        return default;
    }
    f(&mut guard)
}

/// Sets GL error `code` on the current context, if there is one.
pub(crate) fn record_error_on_current(code: GLenum) {
    with_current((), |c| c.record_error_code(code));
}
