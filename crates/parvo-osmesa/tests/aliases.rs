//! The ARB/EXT aliases of the C ABI: each is declared once, paired with its
//! core function in its module's `exports!`, and behaves as that function.
//! The extension specifications (ARB_multitexture, EXT_blend_minmax,
//! EXT_blend_color, ARB_point_parameters, EXT_fog_coord,
//! EXT_secondary_color, …) define those names as the core commands GL 1.2–
//! 1.5 later adopted (GL 1.5 appendices C–F); the state they set is read
//! back with glGet (GL 1.5 §6.1, tables 6.5, 6.11, 6.12, 6.21).

// The library crate is called OSMesa, after the library it builds.
use OSMesa as parvo_osmesa;

use parvo_osmesa::parvo_gl::ffi::osmesa::*;
use parvo_osmesa::parvo_gl::ffi::query::{glGetError, glGetFloatv, glGetIntegerv};
use parvo_osmesa::parvo_gl::ffi::{aliases, exported_names};
use parvo_osmesa::parvo_gl::gl::*;
use std::ffi::CString;

/// The extension suffixes of the names a core function may have.
const SUFFIXES: &[&str] = &["ARB", "EXT"];

/// Suffixed names that are not aliases: commands of their own that only
/// resemble a core one. glPolygonOffsetEXT's bias is in depth-buffer
/// units, not the core command's resolvable steps (EXT_polygon_offset).
const OWN_BEHAVIOUR: &[&str] = &["glPolygonOffsetEXT"];

/// `name` without its extension suffix, if it has one.
fn core_name(name: &str) -> Option<&str> {
    SUFFIXES.iter().find_map(|s| name.strip_suffix(s))
}

// Every suffixed name parvo exports is an alias paired with the core name
// it strips to (or one of the few commands of their own), and that core
// name is exported too.
#[test]
fn every_suffixed_name_is_an_alias_of_an_exported_core_name() {
    let names = exported_names();
    let pairs = aliases();
    for &name in names {
        let Some(core) = core_name(name) else {
            continue;
        };
        assert!(
            names.contains(&core),
            "{name} is exported but {core} is not"
        );
        if OWN_BEHAVIOUR.contains(&name) {
            assert!(!pairs.iter().any(|&(a, _)| a == name), "{name}");
        } else {
            assert!(
                pairs.contains(&(name, core)),
                "{name} is not declared `alias {name} => {core}` in its exports!"
            );
        }
    }
}

// The pairing data itself: each alias is its core name plus a suffix, both
// are exported, no alias is declared twice, and the set is not empty (the
// test above would pass vacuously if `aliases()` lost its entries).
#[test]
fn every_declared_pair_is_a_suffix_of_its_core_name() {
    let names = exported_names();
    let pairs = aliases();
    assert!(pairs.len() >= 70, "only {} aliases", pairs.len());
    for (i, &(alias, core)) in pairs.iter().enumerate() {
        assert_eq!(core_name(alias), Some(core), "{alias} => {core}");
        assert!(names.contains(&alias) && names.contains(&core), "{alias}");
        assert!(
            !pairs[..i].iter().any(|&(a, _)| a == alias),
            "{alias} twice"
        );
    }
}

/// The address OSMesaGetProcAddress gives for `name`.
fn proc(name: &str) -> unsafe extern "C" fn() {
    let c = CString::new(name).unwrap();
    // SAFETY: a NUL-terminated name.
    unsafe { OSMesaGetProcAddress(c.as_ptr()) }.unwrap_or_else(|| panic!("{name} not found"))
}

// OSMesaGetProcAddress resolves every alias and its core name.
#[test]
fn proc_address_resolves_both_names_of_every_pair() {
    for &(alias, core) in aliases() {
        proc(alias);
        proc(core);
    }
}

/// A current 4×4 RGBA context, destroyed on drop.
struct Session {
    ctx: parvo_osmesa::parvo_gl::ffi::OSMesaContext,
    _buf: Vec<u8>,
}

impl Session {
    fn new() -> Session {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, std::ptr::null_mut());
        assert!(!ctx.is_null());
        let mut buf = vec![0u8; 4 * 4 * 4];
        // SAFETY: the buffer holds 4×4 RGBA pixels and outlives the binding.
        let ok = unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4) };
        assert_eq!(ok, GL_TRUE);
        Session { ctx, _buf: buf }
    }
}

impl Drop for Session {
    fn drop(&mut self) {
        OSMesaDestroyContext(self.ctx);
    }
}

fn get_i(pname: GLenum) -> GLint {
    let mut v = [-7; 16];
    // SAFETY: room for any state's values.
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    v[0]
}

fn get_f4(pname: GLenum) -> [GLfloat; 4] {
    let mut v = [-7.0; 16];
    // SAFETY: room for any state's values.
    unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
    [v[0], v[1], v[2], v[3]]
}

/// The pointer OSMesaGetProcAddress gives for `name`, as the C type `F`.
///
/// # Safety
/// `F` must be the entry point's C signature.
unsafe fn typed<F: Copy>(name: &str) -> F {
    let f = proc(name);
    assert_eq!(std::mem::size_of::<F>(), std::mem::size_of_val(&f));
    // SAFETY: a function pointer of the entry point's own signature.
    unsafe { std::mem::transmute_copy(&f) }
}

type Enum1 = unsafe extern "C" fn(GLenum);
type EnumFloat = unsafe extern "C" fn(GLenum, GLfloat);
type Float1 = unsafe extern "C" fn(GLfloat);
type Float3 = unsafe extern "C" fn(GLfloat, GLfloat, GLfloat);
type Float4 = unsafe extern "C" fn(GLfloat, GLfloat, GLfloat, GLfloat);
type EnumFloat4 = unsafe extern "C" fn(GLenum, GLfloat, GLfloat, GLfloat, GLfloat);

// An alias called through OSMesaGetProcAddress sets the state its core
// command sets, and refuses what the core refuses with the same error
// (GL 1.5 §2.5): each pair is called in turn with different values.
#[test]
fn aliases_called_through_proc_address_behave_as_their_core() {
    let _s = Session::new();
    for (alias, core) in [
        ("glActiveTextureARB", "glActiveTexture"),
        ("glClientActiveTextureARB", "glClientActiveTexture"),
        ("glBlendEquationEXT", "glBlendEquation"),
    ] {
        let (state, a, b) = match core {
            "glActiveTexture" => (GL_ACTIVE_TEXTURE, GL_TEXTURE1, GL_TEXTURE2),
            "glClientActiveTexture" => (GL_CLIENT_ACTIVE_TEXTURE, GL_TEXTURE2, GL_TEXTURE1),
            _ => (GL_BLEND_EQUATION, GL_FUNC_SUBTRACT, GL_MIN),
        };
        // SAFETY: both take one GLenum.
        let (fa, fc) = unsafe { (typed::<Enum1>(alias), typed::<Enum1>(core)) };
        // SAFETY: plain values.
        unsafe { fa(a) };
        assert_eq!(get_i(state), a as GLint, "{alias}");
        // SAFETY: plain values.
        unsafe { fc(b) };
        assert_eq!(get_i(state), b as GLint, "{core}");
        // SAFETY: plain values; GL_ZERO is none of the accepted enums.
        unsafe { fa(GL_ZERO) };
        assert_eq!(glGetError(), GL_INVALID_ENUM, "{alias}(GL_ZERO)");
        assert_eq!(
            get_i(state),
            b as GLint,
            "{alias}(GL_ZERO) changed the state"
        );
    }
    reset_units();

    for name in [
        "glPointParameterfARB",
        "glPointParameterfEXT",
        "glPointParameterf",
    ] {
        // SAFETY: (GLenum, GLfloat).
        let f = unsafe { typed::<EnumFloat>(name) };
        let size = name.len() as GLfloat;
        // SAFETY: plain values.
        unsafe { f(GL_POINT_SIZE_MIN, size) };
        assert_eq!(get_f4(GL_POINT_SIZE_MIN)[0], size, "{name}");
        // SAFETY: plain values; a negative size is GL_INVALID_VALUE.
        unsafe { f(GL_POINT_SIZE_MIN, -1.0) };
        assert_eq!(glGetError(), GL_INVALID_VALUE, "{name}(-1)");
    }

    for (name, v) in [("glBlendColorEXT", 0.25), ("glBlendColor", 0.75)] {
        // SAFETY: four GLclampf.
        let f = unsafe { typed::<Float4>(name) };
        // SAFETY: plain values.
        unsafe { f(v, 1.0 - v, 0.0, 1.0) };
        assert_eq!(get_f4(GL_BLEND_COLOR), [v, 1.0 - v, 0.0, 1.0], "{name}");
    }

    for (name, v) in [("glFogCoordfEXT", 3.0), ("glFogCoordf", -2.0)] {
        // SAFETY: one GLfloat.
        let f = unsafe { typed::<Float1>(name) };
        // SAFETY: plain values.
        unsafe { f(v) };
        assert_eq!(get_f4(GL_CURRENT_FOG_COORDINATE)[0], v, "{name}");
    }

    for (name, v) in [("glSecondaryColor3fEXT", 0.5), ("glSecondaryColor3f", 0.25)] {
        // SAFETY: three GLfloat.
        let f = unsafe { typed::<Float3>(name) };
        // SAFETY: plain values.
        unsafe { f(v, 0.0, 1.0) };
        assert_eq!(
            get_f4(GL_CURRENT_SECONDARY_COLOR)[..3],
            [v, 0.0, 1.0],
            "{name}"
        );
    }

    let active = proc("glActiveTexture");
    for (name, v) in [("glMultiTexCoord4fARB", 0.5), ("glMultiTexCoord4f", 2.0)] {
        // SAFETY: (GLenum, four GLfloat).
        let f = unsafe { typed::<EnumFloat4>(name) };
        // SAFETY: plain values.
        unsafe { f(GL_TEXTURE1, v, -v, 0.0, 1.0) };
        // SAFETY: glActiveTexture takes one GLenum.
        unsafe { std::mem::transmute::<unsafe extern "C" fn(), Enum1>(active)(GL_TEXTURE1) };
        assert_eq!(
            get_f4(GL_CURRENT_TEXTURE_COORDS),
            [v, -v, 0.0, 1.0],
            "{name}"
        );
        // SAFETY: as above.
        unsafe { std::mem::transmute::<unsafe extern "C" fn(), Enum1>(active)(GL_TEXTURE0) };
        assert_eq!(
            get_f4(GL_CURRENT_TEXTURE_COORDS),
            [0.0, 0.0, 0.0, 1.0],
            "{name} unit 0"
        );
        // SAFETY: plain values; a unit past GL_MAX_TEXTURE_UNITS.
        unsafe { f(GL_TEXTURE0 + 1000, v, v, v, v) };
        assert_eq!(glGetError(), GL_INVALID_ENUM, "{name} past the units");
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
}

/// Makes unit 0 active again after the enum checks.
fn reset_units() {
    // SAFETY: glActiveTexture takes one GLenum.
    unsafe { typed::<Enum1>("glActiveTexture")(GL_TEXTURE0) };
    // SAFETY: as above.
    unsafe { typed::<Enum1>("glClientActiveTexture")(GL_TEXTURE0) };
}
