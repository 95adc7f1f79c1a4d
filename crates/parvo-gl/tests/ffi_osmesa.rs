//! The OSMesa entry points through the C ABI: contexts, binding to a
//! caller-owned buffer, and the picture arriving in that buffer.

mod ffi_common;
use ffi_common::*;
use std::ptr;

// OSMesa: after glFinish the caller's buffer holds the picture, bottom row
// first (OSMESA_Y_UP default); GL 1.5 §4.2.3 glClear, §2.6 glBegin/glEnd.
#[test]
fn round_trip_into_caller_buffer() {
    let s = Session::new(16, 8);
    glClearColor(0.0, 0.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    pixel_projection(16, 8);
    glColor3ub(255, 128, 0);
    rect(0.0, 0.0, 8.0, 4.0);
    glFinish();
    expect_error(GL_NO_ERROR);
    assert_eq!(s.pixel(0, 0), [255, 128, 0, 255]);
    assert_eq!(s.pixel(7, 3), [255, 128, 0, 255]);
    assert_eq!(s.pixel(8, 0), [0, 0, 255, 255]);
    assert_eq!(s.pixel(0, 4), [0, 0, 255, 255]);
    assert_eq!(s.pixel(15, 7), [0, 0, 255, 255]);
    // Rendering after glFinish reaches the buffer at the next glFlush.
    glColor3f(0.0, 1.0, 0.0);
    rect(8.0, 4.0, 16.0, 8.0);
    assert_eq!(s.pixel(15, 7), [0, 0, 255, 255]);
    glFlush();
    assert_eq!(s.pixel(15, 7), [0, 255, 0, 255]);
}

// OSMesaPixelStore(OSMESA_Y_UP, 0): the buffer's first row is the top.
#[test]
fn y_down_flips_rows() {
    let s = Session::new(4, 4);
    OSMesaPixelStore(OSMESA_Y_UP as GLint, 0);
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    pixel_projection(4, 4);
    glColor3f(1.0, 0.0, 0.0);
    rect(0.0, 0.0, 4.0, 1.0); // window row 0: the bottom
    glFinish();
    assert_eq!(s.pixel(0, 3), [255, 0, 0, 255]);
    assert_eq!(s.pixel(0, 0), [0, 0, 0, 255]);
    let mut v = -1;
    // SAFETY: a valid GLint to write to.
    unsafe { OSMesaGetIntegerv(OSMESA_Y_UP as GLint, &mut v) };
    assert_eq!(v, 0);
}

// OSMESA_ROW_LENGTH: rows are `row length` pixels apart in the buffer;
// OSMESA_BGRA stores B, G, R, A.
#[test]
fn row_length_and_bgra_layout() {
    let ctx = OSMesaCreateContext(OSMESA_BGRA, ptr::null_mut());
    assert!(!ctx.is_null());
    let mut buf = vec![7u8; 6 * 2 * 4];
    // SAFETY: 6 x 2 BGRA pixels, alive until the context is destroyed.
    let ok = unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 2) };
    assert_eq!(ok, GL_TRUE);
    OSMesaPixelStore(OSMESA_ROW_LENGTH as GLint, 6);
    glClearColor(1.0, 0.0, 0.2, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    OSMesaDestroyContext(ctx);
    let px = |x: usize, y: usize| &buf[(y * 6 + x) * 4..(y * 6 + x) * 4 + 4];
    assert_eq!(px(0, 0), &[51, 0, 255, 255]);
    assert_eq!(px(3, 1), &[51, 0, 255, 255]);
    // Pixels 4 and 5 of each row are outside the image: untouched.
    assert_eq!(px(4, 0), &[7, 7, 7, 7]);
    assert_eq!(px(5, 1), &[7, 7, 7, 7]);
}

// OSMesa renders into the caller's buffer: what the buffer held before
// binding is the colour buffer's content (no glClear here).
#[test]
fn binding_loads_the_buffer_contents() {
    let ctx = OSMesaCreateContext(OSMESA_RGBA, ptr::null_mut());
    let mut buf: Vec<u8> = (0..4 * 4 * 4).map(|i| i as u8).collect();
    let before = buf.clone();
    // SAFETY: 4 x 4 RGBA pixels, alive until the context is destroyed.
    unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4) };
    let mut px = [0u8; 4];
    // SAFETY: room for one RGBA pixel.
    unsafe {
        glReadPixels(
            1,
            2,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_mut_ptr().cast(),
        )
    };
    glFinish();
    OSMesaDestroyContext(ctx);
    assert_eq!(buf, before);
    let err = glGetError(); // no context now: returns 0
    assert_eq!(err, GL_NO_ERROR);
    // glReadPixels reads pixel (1, 2) of the loaded buffer.
    assert_eq!(px, [36, 37, 38, 39]);
}

// Mesa's osmesa.h: MakeCurrent returns GL_FALSE for an invalid context,
// a NULL buffer, a type other than GL_UNSIGNED_BYTE, or a size under 1.
#[test]
fn make_current_refuses_bad_arguments() {
    let ctx = OSMesaCreateContext(OSMESA_RGBA, ptr::null_mut());
    let mut buf = vec![0u8; 64];
    let p = buf.as_mut_ptr().cast();
    // SAFETY (all calls): `p` holds 4 x 4 RGBA pixels; refused calls do not
    // touch it.
    unsafe {
        assert_eq!(
            OSMesaMakeCurrent(ctx, ptr::null_mut(), GL_UNSIGNED_BYTE, 4, 4),
            GL_FALSE
        );
        assert_eq!(OSMesaMakeCurrent(ctx, p, GL_BYTE, 4, 4), GL_FALSE);
        assert_eq!(
            OSMesaMakeCurrent(ctx, p, GL_UNSIGNED_SHORT_5_6_5, 4, 4),
            GL_FALSE
        );
        assert_eq!(OSMesaMakeCurrent(ctx, p, GL_UNSIGNED_BYTE, 0, 4), GL_FALSE);
        assert_eq!(OSMesaMakeCurrent(ctx, p, GL_UNSIGNED_BYTE, 4, -1), GL_FALSE);
        assert_eq!(
            OSMesaMakeCurrent(ctx, p, GL_UNSIGNED_BYTE, 1 << 20, 1),
            GL_FALSE
        );
        // A pointer we never handed out is refused, not dereferenced.
        let bogus = 0xdead_bee0usize as OSMesaContext;
        assert_eq!(
            OSMesaMakeCurrent(bogus, p, GL_UNSIGNED_BYTE, 4, 4),
            GL_FALSE
        );
        assert!(OSMesaGetCurrentContext().is_null());
        assert_eq!(OSMesaMakeCurrent(ctx, p, GL_UNSIGNED_BYTE, 4, 4), GL_TRUE);
        assert_eq!(OSMesaGetCurrentContext(), ctx);
        // NULL context and NULL buffer: release.
        assert_eq!(
            OSMesaMakeCurrent(ptr::null_mut(), ptr::null_mut(), 0, 0, 0),
            GL_TRUE
        );
        assert!(OSMesaGetCurrentContext().is_null());
    }
    OSMesaDestroyContext(ctx);
    // Destroying twice, or a bogus handle, is ignored.
    OSMesaDestroyContext(ctx);
    OSMesaDestroyContext(0x41 as OSMesaContext); // never a handle: not a multiple of 16
}

// Creation takes what Mesa's takes: every OSMESA format (a colour-index
// context is created but binds to no buffer), no negative size, a live
// sharelist; OSMesaCreateContextAttribs refuses the core profile, unknown
// attributes and versions above GL_VERSION's.
#[test]
fn create_takes_what_mesa_takes() {
    let ci = OSMesaCreateContext(OSMESA_COLOR_INDEX, ptr::null_mut());
    assert!(!ci.is_null());
    let mut buf = vec![0u8; 64];
    for ty in [GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT] {
        // SAFETY: 4 x 4 pixels of up to 4 bytes; refused anyway.
        let ok = unsafe { OSMesaMakeCurrent(ci, buf.as_mut_ptr().cast(), ty, 2, 2) };
        assert_eq!(ok, GL_FALSE);
    }
    OSMesaDestroyContext(ci);
    let c565 = OSMesaCreateContext(OSMESA_RGB_565, ptr::null_mut());
    assert!(!c565.is_null());
    OSMesaDestroyContext(c565);
    assert!(OSMesaCreateContext(0x7777, ptr::null_mut()).is_null());
    assert!(OSMesaCreateContextExt(OSMESA_RGBA, -1, 0, 0, ptr::null_mut()).is_null());
    assert!(OSMesaCreateContextExt(OSMESA_RGBA, 0, -1, 0, ptr::null_mut()).is_null());
    assert!(OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, -1, ptr::null_mut()).is_null());
    assert!(OSMesaCreateContext(OSMESA_RGBA, 0x1231 as OSMesaContext).is_null());
    let attribs = |list: &[GLenum]| {
        let list: Vec<i32> = list.iter().map(|&v| v as i32).collect();
        // SAFETY: a zero-terminated attribute list.
        let ctx = unsafe { OSMesaCreateContextAttribs(list.as_ptr(), ptr::null_mut()) };
        let made = !ctx.is_null();
        OSMesaDestroyContext(ctx);
        made
    };
    let (major, minor) = (OSMESA_CONTEXT_MAJOR_VERSION, OSMESA_CONTEXT_MINOR_VERSION);
    assert!(attribs(&[
        OSMESA_FORMAT,
        OSMESA_BGR,
        OSMESA_DEPTH_BITS,
        16,
        0
    ]));
    assert!(attribs(&[OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0]));
    assert!(!attribs(&[OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0]));
    assert!(!attribs(&[OSMESA_PROFILE, 0x1234, 0]));
    assert!(!attribs(&[OSMESA_FORMAT, 0x7777, 0]));
    assert!(!attribs(&[0x7777, 1, 0]));
    assert!(!attribs(&[OSMESA_DEPTH_BITS, (-1i32) as GLenum, 0]));
    assert!(attribs(&[major, 1, minor, 0, 0]));
    assert!(attribs(&[major, 1, minor, 1, 0]));
    assert!(attribs(&[major, 1, minor, 5, 0]));
    assert!(!attribs(&[major, 1, minor, 6, 0]), "GL_VERSION says 1.5");
    assert!(!attribs(&[major, 2, 0]));
    assert!(!attribs(&[
        major,
        3,
        minor,
        3,
        OSMESA_PROFILE,
        OSMESA_COMPAT_PROFILE,
        0
    ]));
    assert!(!attribs(&[major, 0, 0]));
    assert!(!attribs(&[minor, (-1i32) as GLenum, 0]));
    // A NULL list is an empty one: RGBA, no depth buffer.
    // SAFETY: NULL is allowed.
    let ctx = unsafe { OSMesaCreateContextAttribs(ptr::null(), ptr::null_mut()) };
    assert!(!ctx.is_null());
    let mut px = [0u8; 4];
    // SAFETY: one RGBA pixel, alive until the context is destroyed.
    unsafe { OSMesaMakeCurrent(ctx, px.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 1, 1) };
    let mut bits = [-1; 2];
    // SAFETY: room for one GLint each.
    unsafe {
        glGetIntegerv(GL_DEPTH_BITS, &mut bits[0]);
        OSMesaGetIntegerv(OSMESA_FORMAT as GLint, &mut bits[1]);
    }
    assert_eq!(bits, [0, OSMESA_RGBA as GLint]);
    OSMesaDestroyContext(ctx);
}

// Destroying the current context leaves no context current, and GL calls
// then do nothing and return 0 / NULL.
#[test]
fn destroy_uncurrents_and_calls_without_context_do_nothing() {
    let s = Session::new(2, 2);
    assert_eq!(OSMesaGetCurrentContext(), s.ctx);
    OSMesaDestroyContext(s.ctx);
    assert!(OSMesaGetCurrentContext().is_null());
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    glBegin(GL_POINTS);
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert!(glGetString(GL_VERSION).is_null());
    assert_eq!(glIsEnabled(GL_DEPTH_TEST), GL_FALSE);
    let mut v = [-5; 4];
    // SAFETY: room for four GLints.
    unsafe { glGetIntegerv(GL_VIEWPORT, v.as_mut_ptr()) };
    assert_eq!(v, [-5; 4]);
    assert_eq!(s.buf, vec![0; 16], "nothing drawn into the buffer");
}

// OSMesaGetColorBuffer / OSMesaGetIntegerv report the binding; the first
// binding sets the viewport to the whole buffer.
#[test]
fn buffer_and_size_queries() {
    let s = Session::new(5, 3);
    let (mut w, mut h, mut f) = (0, 0, 0);
    let mut p: *mut std::ffi::c_void = ptr::null_mut();
    // SAFETY: valid output locations.
    let ok = unsafe { OSMesaGetColorBuffer(s.ctx, &mut w, &mut h, &mut f, &mut p) };
    assert_eq!(ok, GL_TRUE);
    assert_eq!((w, h, f as GLenum), (5, 3, OSMESA_RGBA));
    assert_eq!(p as *const u8, s.buf.as_ptr());
    let get = |pname: GLenum| {
        let mut v = -1;
        // SAFETY: a valid GLint.
        unsafe { OSMesaGetIntegerv(pname as GLint, &mut v) };
        v
    };
    assert_eq!(get(OSMESA_WIDTH), 5);
    assert_eq!(get(OSMESA_HEIGHT), 3);
    assert_eq!(get(OSMESA_TYPE) as GLenum, GL_UNSIGNED_BYTE);
    assert_eq!(get(OSMESA_Y_UP), 1);
    // Unknown names and bad values change nothing and, as in Mesa, are no
    // GL errors.
    assert_eq!(get(0x7777), -1);
    expect_error(GL_NO_ERROR);
    let mut vp = [0; 4];
    // SAFETY: room for four GLints.
    unsafe { glGetIntegerv(GL_VIEWPORT, vp.as_mut_ptr()) };
    assert_eq!(vp, [0, 0, 5, 3]);
    OSMesaPixelStore(OSMESA_ROW_LENGTH as GLint, -1);
    OSMesaPixelStore(0x7777, 1);
    expect_error(GL_NO_ERROR);
    assert_eq!(get(OSMESA_ROW_LENGTH), 0);
}

// OSMesaGetProcAddress finds every exported entry point by its C name.
#[test]
fn proc_address_knows_every_entry_point() {
    let src = concat!(env!("CARGO_MANIFEST_DIR"), "/src/ffi");
    let mut names = Vec::new();
    for entry in std::fs::read_dir(src).unwrap() {
        let text = std::fs::read_to_string(entry.unwrap().path()).unwrap();
        for line in text.lines() {
            let line = line.trim();
            for prefix in ["pub extern \"C\" fn ", "pub unsafe extern \"C\" fn "] {
                if let Some(rest) = line.strip_prefix(prefix) {
                    let name: String = rest.chars().take_while(|c| c.is_alphanumeric()).collect();
                    if !name.is_empty() {
                        names.push(name);
                    }
                }
            }
        }
        // Macro-generated entry points: the first two macro arguments.
        for mac in ["\nattrib!(", "\nmulti_attrib!("] {
            for (at, _) in text.match_indices(mac) {
                let args = &text[at + mac.len()..];
                names.extend(args.split(',').take(2).map(|a| a.trim().to_string()));
            }
        }
    }
    assert!(names.len() > 150, "{} names", names.len());
    for name in &names {
        let c = std::ffi::CString::new(name.as_str()).unwrap();
        // SAFETY: a NUL-terminated name.
        let p = unsafe { OSMesaGetProcAddress(c.as_ptr()) };
        assert!(p.is_some(), "{name} not found");
    }
    let c = std::ffi::CString::new("glNoSuchThing").unwrap();
    // SAFETY: a NUL-terminated name.
    assert!(unsafe { OSMesaGetProcAddress(c.as_ptr()) }.is_none());
    // SAFETY: NULL is allowed.
    assert!(unsafe { OSMesaGetProcAddress(ptr::null()) }.is_none());
    let f = glFinish as extern "C" fn();
    let c = std::ffi::CString::new("glFinish").unwrap();
    // SAFETY: a NUL-terminated name.
    let p = unsafe { OSMesaGetProcAddress(c.as_ptr()) }.unwrap();
    assert_eq!(p as usize, f as usize);
}
