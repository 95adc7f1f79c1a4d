//! The name → address table behind OSMesaGetProcAddress, joined from the
//! `exports!` list every ffi module ends with (see `exports`).

use super::exports::{Alias, Export};

/// Joins the named modules' `EXPORTS` and `ALIASES` lists.
macro_rules! table_of {
    ($($module:ident),* $(,)?) => {
        /// Every module's `EXPORTS`, in the order listed.
        const TABLES: &[&[Export]] = &[$(super::$module::EXPORTS),*];
        /// Every module's `ALIASES`, in the order listed.
        const ALIAS_TABLES: &[&[Alias]] = &[$(super::$module::ALIASES),*];
    };
}

table_of![
    color_buffers,
    color_index,
    compressed,
    multisample,
    queries,
    stencil,
    clip_planes,
    accum,
    attrib,
    geometry,
    buffers,
    lists,
    select,
    residency,
    eval,
    fragops,
    draw,
    glu,
    lighting,
    matrix,
    osmesa,
    pixels,
    query,
    raster,
    raster_pos,
    state,
    texgen,
    dims,
    shadow,
    texture,
    vertex,
];

/// The number of entries in all of `tables`.
const fn total<T>(tables: &[&[T]]) -> usize {
    let mut n = 0;
    let mut i = 0;
    while i < tables.len() {
        n += tables[i].len();
        i += 1;
    }
    n
}

/// The names of every export of `TABLES`, in order.
const fn export_names<const N: usize>() -> [&'static str; N] {
    let mut out = [""; N];
    let (mut t, mut k) = (0, 0);
    while t < TABLES.len() {
        let mut i = 0;
        while i < TABLES[t].len() {
            out[k] = TABLES[t][i].0;
            k += 1;
            i += 1;
        }
        t += 1;
    }
    out
}

/// Every alias pair of `ALIAS_TABLES`, in order.
const fn alias_pairs<const N: usize>() -> [Alias; N] {
    let mut out = [("", ""); N];
    let (mut t, mut k) = (0, 0);
    while t < ALIAS_TABLES.len() {
        let mut i = 0;
        while i < ALIAS_TABLES[t].len() {
            out[k] = ALIAS_TABLES[t][i];
            k += 1;
            i += 1;
        }
        t += 1;
    }
    out
}

/// Every name the table knows: every exported entry point.
pub(crate) const NAMES: &[&str] = &export_names::<{ total(TABLES) }>();

/// Every alias (an ARB, EXT… name of a core function) with its core name.
pub(crate) const ALIASES: &[Alias] = &alias_pairs::<{ total(ALIAS_TABLES) }>();

/// The address of the exported function called `name`, if any.
pub(crate) fn address_of(name: &str) -> Option<*const ()> {
    TABLES
        .iter()
        .flat_map(|table| table.iter())
        .find(|(n, _)| *n == name)
        .map(|&(_, address)| address)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_resolves_and_unknown_names_do_not() {
        for name in NAMES {
            assert!(address_of(name).is_some(), "{name}");
        }
        assert!(address_of("glNoSuchFunction").is_none());
    }

    #[test]
    fn no_name_is_listed_twice() {
        let mut names = NAMES.to_vec();
        names.sort_unstable();
        let before = names.len();
        names.dedup();
        assert_eq!(names.len(), before, "a name is in two exports! lists");
    }

    #[test]
    fn every_alias_is_exported_with_its_core_function() {
        for &(alias, core) in ALIASES {
            assert!(NAMES.contains(&alias), "{alias}");
            assert!(NAMES.contains(&core), "{alias} => {core}");
            assert_ne!(alias, core);
        }
    }
}
