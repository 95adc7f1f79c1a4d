//! The `exports!` list each ffi module ends with: the one place an entry
//! point joins the C ABI.
//!
//! A module names every `#[no_mangle]` function it defines, then its
//! aliases, each paired once with the core function it forwards to:
//!
//! ```text
//! exports! {
//!     glBlendEquation, glBlendColor;
//!     alias glBlendEquationEXT => glBlendEquation(mode: GLenum);
//!     unsafe alias glGenQueriesARB => glGenQueries(n: GLsizei, ids: *mut GLuint);
//! }
//! ```
//!
//! Doc comments written before an alias (the extension that names it) are
//! added to its wrapper's. The macro defines each alias's wrapper (`#[no_mangle]`, documented as the
//! core function's other name; `unsafe alias` for a core function that is
//! `unsafe`), the module's [`EXPORTS`](Export) (every name with its address,
//! the aliases included) and its `ALIASES` (alias → core name pairs).
//! `procs` joins the modules' lists into OSMesaGetProcAddress's table. A
//! name listed that the module does not define fails to compile; one
//! defined but not listed fails `parvo-osmesa`'s export test, which
//! compares the table with the library's dynamic symbols.

/// One entry of an `EXPORTS` list: the C name and the function's address.
pub(crate) type Export = (&'static str, *const ());

/// One entry of an `ALIASES` list: the alias's C name and its core name.
pub(crate) type Alias = (&'static str, &'static str);

/// Declares a module's exported entry points and defines its aliases'
/// wrappers; see the [module docs](self).
macro_rules! exports {
    ($($name:ident),* $(,)? ; $($aliases:tt)*) => {
        exports!(@alias [$($name)*] [] $($aliases)*);
    };
    ($($name:ident),* $(,)?) => {
        exports!(@alias [$($name)*] []);
    };
    (@alias [$($name:ident)*] [$(($alias:ident $core:ident))*]) => {
        /// The entry points this module exports, with their addresses.
        pub(crate) const EXPORTS: &[$crate::ffi::exports::Export] = &[
            $((stringify!($name), $name as *const ()),)*
            $((stringify!($alias), $alias as *const ()),)*
        ];

        /// This module's aliases, each with the core name it forwards to.
        #[allow(dead_code)]
        pub(crate) const ALIASES: &[$crate::ffi::exports::Alias] = &[
            $((stringify!($alias), stringify!($core)),)*
        ];
    };
    (@alias [$($name:ident)*] [$($pair:tt)*]
        $(#[$attr:meta])*
        alias $alias:ident => $core:ident($($arg:ident: $t:ty),* $(,)?) $(-> $r:ty)?;
        $($rest:tt)*
    ) => {
        #[doc = concat!("`", stringify!($alias), "`: another name of [`", stringify!($core), "`], which it calls.")]
        #[doc = ""]
        $(#[$attr])*
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub extern "C" fn $alias($($arg: $t),*) $(-> $r)? {
            $core($($arg),*)
        }
        exports!(@alias [$($name)*] [$($pair)* ($alias $core)] $($rest)*);
    };
    (@alias [$($name:ident)*] [$($pair:tt)*]
        $(#[$attr:meta])*
        unsafe alias $alias:ident => $core:ident($($arg:ident: $t:ty),* $(,)?) $(-> $r:ty)?;
        $($rest:tt)*
    ) => {
        #[doc = concat!("`", stringify!($alias), "`: another name of [`", stringify!($core), "`], which it calls.")]
        #[doc = ""]
        $(#[$attr])*
        #[doc = ""]
        #[doc = "# Safety"]
        #[doc = concat!("As [`", stringify!($core), "`].")]
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn $alias($($arg: $t),*) $(-> $r)? {
            // SAFETY: the caller keeps the core function's contract (an
            // `unsafe alias` of a safe function keeps its unsafe signature).
            #[allow(unused_unsafe)]
            unsafe {
                $core($($arg),*)
            }
        }
        exports!(@alias [$($name)*] [$($pair)* ($alias $core)] $($rest)*);
    };
}
