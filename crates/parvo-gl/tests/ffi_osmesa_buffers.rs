//! OSMesa buffers through the C ABI: every format and type, the depth
//! values OSMesaGetDepthBuffer hands out, contexts without depth, buffers
//! of new sizes, threads, and the identity strings. (The same against
//! Mesa's own bytes is `crates/parvo-osmesa/tests/dropin.rs`.)

mod ffi_common;
use ffi_common::*;
use std::ptr;

/// A context of `format` bound to a buffer of `ty` of `w` x `h` pixels of
/// `bpp` bytes, current on this thread.
struct Bound {
    ctx: OSMesaContext,
    /// The buffer, as u64 words: aligned for GLushort and GLfloat.
    words: Vec<u64>,
}

impl Bound {
    fn new(format: GLenum, depth: GLint, ty: GLenum, w: i32, h: i32, bpp: usize) -> Bound {
        let ctx = OSMesaCreateContextExt(format, depth, 0, 0, ptr::null_mut());
        assert!(!ctx.is_null());
        let mut words = vec![0u64; ((w * h) as usize * bpp).div_ceil(8)];
        // SAFETY: w * h pixels of bpp bytes; the words live in the returned
        // value, which destroys the context before freeing them.
        let ok = unsafe { OSMesaMakeCurrent(ctx, words.as_mut_ptr().cast(), ty, w, h) };
        assert_eq!(ok, GL_TRUE, "0x{format:x} / 0x{ty:x}");
        Bound { ctx, words }
    }

    /// A copy of the buffer's bytes.
    fn bytes(&self) -> Vec<u8> {
        self.words.iter().flat_map(|w| w.to_ne_bytes()).collect()
    }
}

impl Drop for Bound {
    fn drop(&mut self) {
        OSMesaDestroyContext(self.ctx);
    }
}

/// Clears to `clear` and draws the left half in `left` (RGBA floats).
fn clear_and_draw(w: i32, h: i32, clear: [f32; 4], left: [f32; 4]) {
    glClearColor(clear[0], clear[1], clear[2], clear[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    pixel_projection(w, h);
    glColor4f(left[0], left[1], left[2], left[3]);
    rect(0.0, 0.0, (w / 2) as f32, h as f32);
    glFinish();
    expect_error(GL_NO_ERROR);
}

fn u16s(b: &[u8]) -> Vec<u16> {
    b.chunks_exact(2)
        .map(|c| u16::from_ne_bytes([c[0], c[1]]))
        .collect()
}

fn f32s(b: &[u8]) -> Vec<f32> {
    b.chunks_exact(4)
        .map(|c| f32::from_ne_bytes([c[0], c[1], c[2], c[3]]))
        .collect()
}

// Every format/type pair Mesa takes, with Mesa's component order: 16-bit
// and float buffers of BGRA and ARGB are RGBA, as in Mesa; 16-bit values
// are the 8-bit ones times 257, floats the 8-bit ones over 255.
#[test]
fn every_format_and_type_holds_the_picture() {
    let (w, h) = (4, 2);
    let clear = [0.2, 0.4, 0.6, 0.8]; // 51, 102, 153, 204
    let left = [1.0, 0.0, 0.0, 1.0];
    type Check = fn(&[u8]);
    let cases: &[(GLenum, GLenum, usize, Check)] = &[
        (OSMESA_RGBA, GL_UNSIGNED_BYTE, 4, |p| {
            assert_eq!(p, [51, 102, 153, 204])
        }),
        (OSMESA_BGRA, GL_UNSIGNED_BYTE, 4, |p| {
            assert_eq!(p, [153, 102, 51, 204])
        }),
        (OSMESA_ARGB, GL_UNSIGNED_BYTE, 4, |p| {
            assert_eq!(p, [204, 51, 102, 153])
        }),
        (OSMESA_RGB, GL_UNSIGNED_BYTE, 3, |p| {
            assert_eq!(p, [51, 102, 153])
        }),
        (OSMESA_BGR, GL_UNSIGNED_BYTE, 3, |p| {
            assert_eq!(p, [153, 102, 51])
        }),
        (OSMESA_RGBA, GL_UNSIGNED_SHORT, 8, |p| {
            assert_eq!(u16s(p), [51 * 257, 102 * 257, 153 * 257, 204 * 257])
        }),
        (OSMESA_BGRA, GL_UNSIGNED_SHORT, 8, |p| {
            assert_eq!(u16s(p), [51 * 257, 102 * 257, 153 * 257, 204 * 257])
        }),
        (OSMESA_ARGB, GL_UNSIGNED_SHORT, 8, |p| {
            assert_eq!(u16s(p), [51 * 257, 102 * 257, 153 * 257, 204 * 257])
        }),
        (OSMESA_RGB, GL_UNSIGNED_SHORT, 6, |p| {
            assert_eq!(u16s(p), [51 * 257, 102 * 257, 153 * 257])
        }),
        (OSMESA_RGBA, GL_FLOAT, 16, |p| {
            assert_eq!(f32s(p), [0.2, 0.4, 0.6, 0.8])
        }),
        (OSMESA_BGRA, GL_FLOAT, 16, |p| {
            assert_eq!(f32s(p), [0.2, 0.4, 0.6, 0.8])
        }),
        (OSMESA_ARGB, GL_FLOAT, 16, |p| {
            assert_eq!(f32s(p), [0.2, 0.4, 0.6, 0.8])
        }),
        (OSMESA_RGB, GL_FLOAT, 12, |p| {
            assert_eq!(f32s(p), [0.2, 0.4, 0.6])
        }),
        // round(51·31/255) = 6, round(102·63/255) = 25, round(153·31/255) = 19.
        (OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, 2, |p| {
            assert_eq!(u16s(p), [6 << 11 | 25 << 5 | 19])
        }),
    ];
    for &(format, ty, bpp, check) in cases {
        let b = Bound::new(format, 0, ty, w, h, bpp);
        clear_and_draw(w, h, clear, left);
        // Pixel (3, 1) is cleared, pixel (0, 0) red.
        let bytes = b.bytes();
        let px = |x: usize, y: usize| &bytes[(y * w as usize + x) * bpp..][..bpp];
        check(px(3, 1));
        let red = px(0, 0);
        match (bpp, ty) {
            (_, GL_UNSIGNED_BYTE) => assert!(red.contains(&255) && red.contains(&0)),
            (_, GL_UNSIGNED_SHORT) => assert_eq!(u16s(red)[0], 65535, "0x{format:x}"),
            (_, GL_FLOAT) => assert_eq!(f32s(red)[0], 1.0),
            _ => assert_eq!(u16s(red), [31 << 11]),
        }
        let mut v = [0; 4];
        // SAFETY: room for one GLint each.
        unsafe {
            OSMesaGetIntegerv(OSMESA_TYPE as GLint, &mut v[0]);
            OSMesaGetIntegerv(OSMESA_FORMAT as GLint, &mut v[1]);
            glGetIntegerv(GL_RED_BITS, &mut v[2]);
            glGetIntegerv(GL_ALPHA_BITS, &mut v[3]);
        }
        let alpha = if bpp % 4 == 0 && format != OSMESA_RGB {
            8
        } else {
            0
        };
        let red_bits = if format == OSMESA_RGB_565 { 5 } else { 8 };
        assert_eq!(
            v,
            [ty as i32, format as i32, red_bits, alpha],
            "0x{format:x}"
        );
    }
}

// The buffer is the colour buffer: a 16-bit or float buffer's contents are
// loaded at binding (16-bit values rounded to 8 bits, floats clamped), and
// OSMESA_ROW_LENGTH and OSMESA_Y_UP lay out every type.
#[test]
fn wide_buffers_load_and_take_row_length_and_y_up() {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, ptr::null_mut());
    let mut shorts: Vec<u16> = vec![0; 3 * 2 * 4];
    shorts[..4].copy_from_slice(&[128, 129, 65535, 150 * 257]);
    // SAFETY: 3 x 2 RGBA GLushort pixels, alive until the context is destroyed.
    let ok = unsafe { OSMesaMakeCurrent(ctx, shorts.as_mut_ptr().cast(), GL_UNSIGNED_SHORT, 3, 2) };
    assert_eq!(ok, GL_TRUE);
    let mut px = [0u8; 4];
    // SAFETY: room for one RGBA pixel.
    unsafe {
        glReadPixels(
            0,
            0,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_mut_ptr().cast(),
        )
    };
    assert_eq!(px, [0, 1, 255, 150]);
    let mut floats: Vec<f32> = vec![-1.0; 4 * 2 * 4];
    floats[4..8].copy_from_slice(&[f32::NAN, 2.0, 0.5, 0.25]);
    // SAFETY: 4 x 2 RGBA GLfloat pixels (a row length of 4 for 3 wide),
    // alive until the context is destroyed.
    let ok = unsafe { OSMesaMakeCurrent(ctx, floats.as_mut_ptr().cast(), GL_FLOAT, 3, 2) };
    assert_eq!(ok, GL_TRUE);
    // SAFETY: room for one RGBA pixel.
    unsafe {
        glReadPixels(
            1,
            0,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_mut_ptr().cast(),
        )
    };
    assert_eq!(px, [0, 255, 128, 64]);
    OSMesaPixelStore(OSMESA_ROW_LENGTH as GLint, 4);
    OSMesaPixelStore(OSMESA_Y_UP as GLint, 0);
    glClearColor(0.0, 0.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    pixel_projection(3, 2);
    glColor3f(1.0, 1.0, 1.0);
    rect(0.0, 1.0, 3.0, 2.0); // window row 1: the top, the buffer's first row
    glFinish();
    assert_eq!(&floats[..4], &[1.0; 4]);
    assert_eq!(&floats[16..20], &[0.0, 0.0, 1.0, 1.0]);
    // Pixel 3 of each row is past the width: untouched.
    assert_eq!(&floats[12..16], &[-1.0; 4]);
    assert_eq!(&floats[28..32], &[-1.0; 4]);
    OSMesaDestroyContext(ctx);
    assert!(shorts[4..].iter().all(|&v| v == 0));
}

/// The depth buffer's values: (width, height, bytes per value, values).
fn depth_values(ctx: OSMesaContext) -> Option<(i32, i32, i32, Vec<u32>)> {
    let (mut w, mut h, mut bpv) = (-1, -1, -1);
    let mut p: *mut std::ffi::c_void = ptr::null_mut();
    // SAFETY: valid output locations.
    let ok = unsafe { OSMesaGetDepthBuffer(ctx, &mut w, &mut h, &mut bpv, &mut p) };
    if ok == GL_FALSE {
        assert_eq!((w, h, bpv), (0, 0, 0));
        assert!(p.is_null());
        return None;
    }
    let n = (w * h) as usize;
    // SAFETY: OSMesaGetDepthBuffer returned n values of bpv bytes at p.
    let values = unsafe {
        match bpv {
            2 => std::slice::from_raw_parts(p.cast::<u16>(), n)
                .iter()
                .map(|&v| v as u32)
                .collect(),
            4 => std::slice::from_raw_parts(p.cast::<u32>(), n).to_vec(),
            _ => panic!("{bpv} bytes per value"),
        }
    };
    Some((w, h, bpv, values))
}

// Mesa's choice of depth buffer for the bits asked for, and what
// GL_DEPTH_BITS and OSMesaGetDepthBuffer then report (as measured on Mesa
// 22.3.6).
#[test]
fn depth_buffer_follows_mesas_choice() {
    let cases = [
        // (depth, stencil) asked → depth bits, bytes per value
        ((0, 0), 0, 0),
        ((16, 0), 16, 2),
        ((24, 0), 24, 4),
        ((32, 0), 24, 4),
        ((8, 0), 0, 0),
        ((15, 0), 0, 0),
        ((0, 8), 0, 0),
        ((16, 8), 24, 4),
        ((1, 8), 24, 4),
    ];
    for ((depth, stencil), bits, bpv) in cases {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, 0, ptr::null_mut());
        // Before any binding: no buffer, so no depth values either.
        assert!(depth_values(ctx).is_none());
        let mut buf = [0u8; 4 * 4 * 4];
        // SAFETY: 4 x 4 RGBA pixels, alive until the context is destroyed.
        unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4) };
        let mut v = [-1; 2];
        // SAFETY: room for one GLint each.
        unsafe {
            glGetIntegerv(GL_DEPTH_BITS, &mut v[0]);
            glGetIntegerv(GL_STENCIL_BITS, &mut v[1]);
        }
        // Stencil bits with a depth buffer: Mesa's Z24_S8, 8 stencil bits.
        let stencil_bits = if bits == 24 && stencil > 0 { 8 } else { 0 };
        assert_eq!(v, [bits, stencil_bits], "{depth}/{stencil}");
        glClearDepth(0.5);
        glClear(GL_DEPTH_BUFFER_BIT);
        glFinish();
        match depth_values(ctx) {
            None => assert_eq!(bpv, 0, "{depth}/{stencil}"),
            Some((w, h, got_bpv, values)) => {
                assert_eq!((w, h, got_bpv), (4, 4, bpv), "{depth}/{stencil}");
                // 0.5 · (2^n − 1) rounds up: 0x8000, 0x800000 (as Mesa).
                let half = if bits == 16 { 0x8000 } else { 0x80_0000 };
                assert!(values.iter().all(|&z| z == half), "{values:x?}");
            }
        }
        OSMesaDestroyContext(ctx);
    }
}

// The depth values are the window z the spec gives (GL 1.5 §2.11.1: with
// glDepthRange(n, f), z_w = (f − n)/2 · z_ndc + (n + f)/2), times 2^n − 1
// and rounded; bottom row first whatever OSMESA_Y_UP says; refreshed at
// glFinish; rebound to another size, of the new size.
#[test]
fn depth_values_are_the_window_depth() {
    for (bits, max) in [(16, 65535.0f64), (24, 16_777_215.0)] {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, bits, 0, 0, ptr::null_mut());
        let mut buf = vec![0u8; 8 * 4 * 4];
        // SAFETY: 8 x 4 RGBA pixels, alive until the context is destroyed.
        unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 4) };
        OSMesaPixelStore(OSMESA_Y_UP as GLint, 0);
        glClearDepth(1.0);
        glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glDepthRange(0.25, 0.75);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0.0, 8.0, 0.0, 4.0, -1.0, 1.0); // z_ndc = −z_eye
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        // The bottom row at z_eye = −0.5 → z_ndc = 0.5 → z_w = 0.625.
        glBegin(GL_QUADS);
        glVertex3f(0.0, 0.0, -0.5);
        glVertex3f(8.0, 0.0, -0.5);
        glVertex3f(8.0, 1.0, -0.5);
        glVertex3f(0.0, 1.0, -0.5);
        glEnd();
        let (_, _, _, before) = depth_values(ctx).unwrap();
        let at = |v: f64| (v * max).round() as u32;
        assert_eq!(before[0], at(0.625));
        assert_eq!(before[8], at(1.0), "row 1 is still cleared");
        let (mut w, mut h, mut bpv) = (0, 0, 0);
        let mut p: *mut std::ffi::c_void = ptr::null_mut();
        // SAFETY: valid output locations.
        unsafe { OSMesaGetDepthBuffer(ctx, &mut w, &mut h, &mut bpv, &mut p) };
        // A ramp on row 2: z_eye from 0.5 at x = 0 to −0.5 at x = 8.
        glBegin(GL_QUADS);
        glVertex3f(0.0, 2.0, 0.5);
        glVertex3f(8.0, 2.0, -0.5);
        glVertex3f(8.0, 3.0, -0.5);
        glVertex3f(0.0, 3.0, 0.5);
        glEnd();
        glFinish();
        // The values handed out before are refreshed by glFinish.
        let row2: Vec<u32> = (0..8)
            .map(|x| {
                // SAFETY: p holds w * h values of bpv bytes (unchanged size).
                unsafe {
                    match bpv {
                        2 => *p.cast::<u16>().add(16 + x) as u32,
                        _ => *p.cast::<u32>().add(16 + x),
                    }
                }
            })
            .collect();
        for (x, &got) in row2.iter().enumerate() {
            let z_ndc = -0.5 + (x as f64 + 0.5) / 8.0;
            let z_w = 0.25 * z_ndc + 0.5;
            // f32 interpolation: within one unit of the exact value.
            let want = z_w * max;
            assert!(
                (got as f64 - want).abs() <= 1.0,
                "{bits}: x {x}: {got} vs {want}"
            );
        }
        // Another size: the values follow.
        let mut big = vec![0u8; 16 * 16 * 4];
        // SAFETY: 16 x 16 RGBA pixels, alive until the context is destroyed.
        unsafe { OSMesaMakeCurrent(ctx, big.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 16, 16) };
        let (w, h, _, values) = depth_values(ctx).unwrap();
        assert_eq!((w, h, values.len()), (16, 16, 256));
        OSMesaDestroyContext(ctx);
        // Destroyed: refused.
        assert!(depth_values(ctx).is_none());
    }
}

// Without a depth buffer (OSMesaCreateContextAttribs asks for none unless
// told), the depth test always passes, as GL 1.5 §4.1.5 says.
#[test]
fn without_a_depth_buffer_the_depth_test_passes() {
    for depth in [0, 24] {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, 0, 0, ptr::null_mut());
        let mut buf = vec![0u8; 4 * 4 * 4];
        // SAFETY: 4 x 4 RGBA pixels, alive until the context is destroyed.
        unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4) };
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        pixel_projection(4, 4);
        // Near red first, then far green over it.
        glColor3f(1.0, 0.0, 0.0);
        rect_at_z(0.5);
        glColor3f(0.0, 1.0, 0.0);
        rect_at_z(-0.5);
        glFinish();
        let want = if depth == 0 {
            [0, 255, 0, 255]
        } else {
            [255, 0, 0, 255]
        };
        assert_eq!(&buf[..4], &want, "depth bits {depth}");
        OSMesaDestroyContext(ctx);
    }
}

fn rect_at_z(z: f32) {
    glBegin(GL_QUADS);
    glVertex3f(0.0, 0.0, z);
    glVertex3f(4.0, 0.0, z);
    glVertex3f(4.0, 4.0, z);
    glVertex3f(0.0, 4.0, z);
    glEnd();
}

// Rebinding to a buffer of another size keeps the viewport the first
// binding set (Mesa does the same); GL_VIEWPORT says so.
#[test]
fn rebinding_to_another_size_keeps_the_viewport() {
    let ctx = OSMesaCreateContext(OSMESA_RGBA, ptr::null_mut());
    let mut small = vec![0u8; 4 * 4 * 4];
    let mut wide = vec![0u8; 8 * 2 * 4];
    // SAFETY (both): the buffers hold the sizes given and outlive the context.
    unsafe { OSMesaMakeCurrent(ctx, small.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4) };
    unsafe { OSMesaMakeCurrent(ctx, wide.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 2) };
    let mut vp = [0; 4];
    // SAFETY: room for four GLints.
    unsafe { glGetIntegerv(GL_VIEWPORT, vp.as_mut_ptr()) };
    assert_eq!(vp, [0, 0, 4, 4]);
    let (mut w, mut h) = (0, 0);
    // SAFETY: valid GLints.
    unsafe {
        OSMesaGetIntegerv(OSMESA_WIDTH as GLint, &mut w);
        OSMesaGetIntegerv(OSMESA_HEIGHT as GLint, &mut h);
    }
    assert_eq!((w, h), (8, 2));
    // The viewport covers x 0..4: a full-viewport quad fills half the row.
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0, 1.0, 1.0);
    glBegin(GL_QUADS);
    glVertex2f(-1.0, -1.0);
    glVertex2f(1.0, -1.0);
    glVertex2f(1.0, 1.0);
    glVertex2f(-1.0, 1.0);
    glEnd();
    glFinish();
    assert_eq!(&wide[..4], &[255; 4]);
    assert_eq!(&wide[3 * 4..4 * 4], &[255; 4]);
    assert_eq!(&wide[4 * 4..5 * 4], &[0, 0, 0, 255]);
    OSMesaDestroyContext(ctx);
}

// Several contexts share nothing and render at once, each current on its
// own thread; a context current on one thread cannot be made current on
// another (GL_FALSE, nothing changed) until that thread lets it go, by
// releasing it or by ending.
#[test]
fn contexts_on_threads() {
    let colors = [[255u8, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255]];
    let handles: Vec<_> = colors
        .iter()
        .map(|&c| {
            std::thread::spawn(move || {
                let s = Session::new(64, 64);
                let mut tex = 0;
                // SAFETY: room for one name.
                unsafe { glGenTextures(1, &mut tex) };
                for _ in 0..20 {
                    glClearColor(
                        c[0] as f32 / 255.0,
                        c[1] as f32 / 255.0,
                        c[2] as f32 / 255.0,
                        1.0,
                    );
                    glClear(GL_COLOR_BUFFER_BIT);
                    glFinish();
                }
                assert_eq!(tex, 1, "texture names are per context");
                assert!(s.buf.chunks(4).all(|p| p == c));
            })
        })
        .collect();
    for h in handles {
        h.join().unwrap();
    }

    let ctx = OSMesaCreateContext(OSMESA_RGBA, ptr::null_mut());
    let mut buf = vec![0u8; 4 * 4 * 4];
    let addr = buf.as_mut_ptr() as usize;
    let handle = ctx as usize;
    let make = move || {
        // SAFETY: `buf` holds 4 x 4 RGBA pixels and outlives the context.
        unsafe {
            OSMesaMakeCurrent(
                handle as OSMesaContext,
                addr as *mut std::ffi::c_void,
                GL_UNSIGNED_BYTE,
                4,
                4,
            )
        }
    };
    assert_eq!(make(), GL_TRUE);
    let other = std::thread::spawn(move || {
        let refused = make();
        let current = OSMesaGetCurrentContext() as usize;
        (refused, current)
    });
    assert_eq!(other.join().unwrap(), (GL_FALSE, 0));
    // Still current here, and working.
    assert_eq!(OSMesaGetCurrentContext(), ctx);
    glClearColor(1.0, 1.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    assert_eq!(&buf[..4], &[255, 255, 0, 255]);
    // Released here: another thread may take it, and when that thread
    // ends, so may a third.
    // SAFETY: NULL context and buffer: a release.
    assert_eq!(
        unsafe { OSMesaMakeCurrent(ptr::null_mut(), ptr::null_mut(), 0, 0, 0) },
        GL_TRUE
    );
    let taker = std::thread::spawn(make);
    assert_eq!(taker.join().unwrap(), GL_TRUE);
    let again = std::thread::spawn(make);
    assert_eq!(again.join().unwrap(), GL_TRUE);
    assert_eq!(make(), GL_TRUE);
    OSMesaDestroyContext(ctx);
    // Destroyed: refused everywhere.
    assert_eq!(make(), GL_FALSE);
    let (mut w, mut h, mut f) = (-1, -1, -1);
    let mut p: *mut std::ffi::c_void = ptr::null_mut();
    // SAFETY: valid output locations.
    let ok = unsafe { OSMesaGetColorBuffer(ctx, &mut w, &mut h, &mut f, &mut p) };
    assert_eq!((ok, w, h, f), (GL_FALSE, 0, 0, 0));
}

// OSMesaPixelStore and OSMesaGetIntegerv without a current context do
// nothing (Mesa's would crash).
#[test]
fn osmesa_queries_without_a_context_do_nothing() {
    OSMesaPixelStore(OSMESA_Y_UP as GLint, 0);
    let mut v = -7;
    // SAFETY: a valid GLint.
    unsafe { OSMesaGetIntegerv(OSMESA_WIDTH as GLint, &mut v) };
    assert_eq!(v, -7);
    // SAFETY: NULL outputs are skipped.
    let ok = unsafe {
        OSMesaGetDepthBuffer(
            ptr::null_mut(),
            ptr::null_mut(),
            ptr::null_mut(),
            ptr::null_mut(),
            ptr::null_mut(),
        )
    };
    assert_eq!(ok, GL_FALSE);
    OSMesaColorClamp(GL_TRUE);
    OSMesaPostprocess(ptr::null_mut(), ptr::null(), 1);
}

// GL_VENDOR and GL_RENDERER name parvo; GL_VERSION starts with the version
// OSMesaCreateContextAttribs accepts at most; GL_EXTENSIONS' only
// extension with entry points (ARB_multitexture) has them all.
#[test]
fn identity_strings_are_parvos() {
    let _s = Session::new(1, 1);
    let string = |name| {
        let p = glGetString(name);
        assert!(!p.is_null());
        // SAFETY: glGetString returns a static NUL-terminated string.
        unsafe { std::ffi::CStr::from_ptr(p.cast()) }
            .to_str()
            .unwrap()
            .to_string()
    };
    assert_eq!(string(GL_VENDOR), "parvo");
    assert!(string(GL_RENDERER).starts_with("parvo"));
    let version = string(GL_VERSION);
    let (major, minor) = parvo_gl::ffi::query::GL_API_VERSION;
    assert!(
        version.starts_with(&format!("{major}.{minor} parvo ")),
        "{version}"
    );
    let extensions = string(GL_EXTENSIONS);
    assert!(
        extensions.split(' ').all(|e| e.starts_with("GL_")),
        "{extensions}"
    );
    assert!(extensions.contains("GL_ARB_multitexture"));
    for name in [
        "glActiveTextureARB",
        "glClientActiveTextureARB",
        "glMultiTexCoord2fARB",
        "glMultiTexCoord4dvARB",
    ] {
        let c = std::ffi::CString::new(name).unwrap();
        // SAFETY: a NUL-terminated name.
        assert!(
            unsafe { OSMesaGetProcAddress(c.as_ptr()) }.is_some(),
            "{name}"
        );
    }
}
