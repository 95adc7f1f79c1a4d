//! The stencil buffer, user clip planes, the accumulation buffer and
//! glBlendEquationSeparate through the C ABI: OSMesa's depth, stencil and
//! accumulation bits (GL_STENCIL_BITS, GL_ACCUM_*_BITS), bad input as GL's
//! error codes (bad enums, a plane past GL_CLIP_PLANE5, glAccum without an
//! accumulation buffer, commands inside glBegin), NULL vectors ignored, the
//! entry points in OSMesaGetProcAddress (GL 1.5 §2.11, §4.1.4, §4.2.3,
//! §4.2.4; GL 2.0 §4.1.8).

mod ffi_common;
use ffi_common::*;
use parvo_gl::ffi::accum::*;
use parvo_gl::ffi::clip_planes::*;
use parvo_gl::ffi::raster_pos::*;
use parvo_gl::ffi::stencil::*;
use std::ffi::CString;

fn get_i(pname: GLenum) -> GLint {
    let mut v = [-7; 4];
    // SAFETY: room for four values.
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    v[0]
}

/// A context made with `depth`, `stencil` and `accum` bits, bound to a
/// 16x16 buffer.
fn context(depth: GLint, stencil: GLint, accum: GLint) -> (OSMesaContext, Vec<u8>) {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, accum, std::ptr::null_mut());
    assert!(!ctx.is_null());
    let mut buf = vec![0u8; 16 * 16 * 4];
    // SAFETY: the buffer holds 16x16 RGBA pixels and outlives the binding.
    let ok = unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 16, 16) };
    assert_eq!(ok, GL_TRUE);
    (ctx, buf)
}

/// OSMesa's bits as Mesa honours them: stencil with depth gives Z24_S8,
/// stencil without depth gives neither, accumulation bits 16 signed
/// bits, OSMesaCreateContext 24 depth and 8 stencil bits.
#[test]
fn osmesa_bits_are_honoured() {
    for (depth, stencil, accum, want) in [
        (24, 8, 0, (24, 8, 0)),
        (16, 8, 16, (24, 8, 16)),
        (24, 0, 0, (24, 0, 0)),
        (0, 8, 0, (0, 0, 0)),
        (0, 0, 16, (0, 0, 16)),
    ] {
        let (ctx, _buf) = context(depth, stencil, accum);
        let got = (
            get_i(GL_DEPTH_BITS),
            get_i(GL_STENCIL_BITS),
            get_i(GL_ACCUM_RED_BITS),
        );
        assert_eq!(got, want, "asked {depth}, {stencil}, {accum}");
        assert_eq!(get_i(GL_ACCUM_ALPHA_BITS), want.2);
        OSMesaDestroyContext(ctx);
    }
    let ctx = OSMesaCreateContext(OSMESA_RGBA, std::ptr::null_mut());
    let mut buf = vec![0u8; 4 * 4 * 4];
    // SAFETY: 4x4 RGBA pixels, outliving the binding.
    unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4) };
    assert_eq!((get_i(GL_DEPTH_BITS), get_i(GL_STENCIL_BITS)), (24, 8));
    assert_eq!(get_i(GL_ACCUM_RED_BITS), 0);
    OSMesaDestroyContext(ctx);
}

/// Bad enums, the commands inside glBegin, and the state left unchanged
/// by a refused command.
#[test]
fn stencil_bad_input() {
    let (ctx, _buf) = context(24, 8, 0);
    glStencilFunc(GL_ADD, 1, 1);
    expect_error(GL_INVALID_ENUM);
    glStencilOp(GL_KEEP, GL_LESS, GL_KEEP);
    expect_error(GL_INVALID_ENUM);
    assert_eq!(get_i(GL_STENCIL_PASS_DEPTH_FAIL), GL_KEEP as GLint);
    glStencilOp(GL_INCR_WRAP_EXT, GL_DECR_WRAP, GL_INVERT);
    expect_error(GL_NO_ERROR);
    assert_eq!(get_i(GL_STENCIL_FAIL), GL_INCR_WRAP as GLint);
    glBegin(GL_TRIANGLES);
    glStencilFunc(GL_LESS, 1, 1);
    glStencilMask(3);
    glClearStencil(3);
    glEnd();
    expect_error(GL_INVALID_OPERATION);
    assert_eq!(get_i(GL_STENCIL_FUNC), GL_ALWAYS as GLint);
    assert_eq!(get_i(GL_STENCIL_WRITEMASK), GLint::MAX);
    // The reference reads back clamped to [0, 255].
    glStencilFunc(GL_LESS, 1000, 0x0F);
    assert_eq!(get_i(GL_STENCIL_REF), 255);
    glStencilFunc(GL_LESS, -3, 0x0F);
    assert_eq!(get_i(GL_STENCIL_REF), 0);
    glEnable(GL_STENCIL_TEST);
    assert_eq!(glIsEnabled(GL_STENCIL_TEST), GL_TRUE);
    OSMesaDestroyContext(ctx);
}

/// Without a stencil buffer the test passes and changes nothing (GL 1.5
/// §4.1.4), and a stencil clear is harmless.
#[test]
fn no_stencil_buffer_passes_everything() {
    let (ctx, buf) = context(24, 0, 0);
    pixel_projection(16, 16);
    glClear(GL_STENCIL_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NEVER, 0, 0xFF);
    glColor3f(1.0, 0.0, 0.0);
    rect(0.0, 0.0, 16.0, 16.0);
    glFinish();
    expect_error(GL_NO_ERROR);
    assert_eq!(&buf[..4], &[255, 0, 0, 255]);
    // Stencil pixel rectangles need a stencil buffer (GL 1.5 §4.3.1-4.3.3).
    let mut b = [7u8; 4];
    // SAFETY: one byte read or written each (four available).
    unsafe {
        glRasterPos2i(1, 1);
        glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, b.as_ptr().cast());
        expect_error(GL_INVALID_OPERATION);
        glReadPixels(
            0,
            0,
            1,
            1,
            GL_STENCIL_INDEX,
            GL_UNSIGNED_BYTE,
            b.as_mut_ptr().cast(),
        );
        expect_error(GL_INVALID_OPERATION);
    }
    glCopyPixels(0, 0, 1, 1, GL_STENCIL);
    expect_error(GL_INVALID_OPERATION);
    assert_eq!(b, [7; 4]);
    OSMesaDestroyContext(ctx);
}

/// Stencil indices drawn, copied and read back: the low 8 bits of each
/// index through the write mask; GL_BITMAP is GL_INVALID_ENUM for them and
/// a negative size GL_INVALID_VALUE.
#[test]
fn stencil_pixels_round_trip() {
    let (ctx, _buf) = context(24, 8, 0);
    pixel_projection(16, 16);
    let idx: [u16; 4] = [0x105, 0x2FF, 7, 0x180];
    let mut out = [0u8; 8];
    // SAFETY: 2x2 shorts in, up to 2x2 bytes out (alignment 1 for bytes).
    unsafe {
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glRasterPos2i(3, 4);
        glStencilMask(0x7F);
        glDrawPixels(
            2,
            2,
            GL_STENCIL_INDEX,
            GL_UNSIGNED_SHORT,
            idx.as_ptr().cast(),
        );
        expect_error(GL_NO_ERROR);
        glReadPixels(
            3,
            4,
            2,
            2,
            GL_STENCIL_INDEX,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        );
        assert_eq!(&out[..4], &[0x05, 0x7F, 0x07, 0x00]);
        glStencilMask(0xFF);
        glRasterPos2i(10, 10);
        glCopyPixels(3, 4, 2, 2, GL_STENCIL);
        glReadPixels(
            10,
            10,
            2,
            2,
            GL_STENCIL_INDEX,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        );
        assert_eq!(&out[..4], &[0x05, 0x7F, 0x07, 0x00]);
        glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_BITMAP, idx.as_ptr().cast());
        expect_error(GL_INVALID_ENUM);
        glDrawPixels(
            -1,
            1,
            GL_STENCIL_INDEX,
            GL_UNSIGNED_BYTE,
            idx.as_ptr().cast(),
        );
        expect_error(GL_INVALID_VALUE);
        glReadPixels(
            0,
            0,
            1,
            1,
            GL_STENCIL_INDEX,
            GL_BITMAP,
            out.as_mut_ptr().cast(),
        );
        expect_error(GL_INVALID_ENUM);
    }
    OSMesaDestroyContext(ctx);
}

/// glClipPlane: a plane past GL_CLIP_PLANE5 and GL_CLIP_PLANE0 − 1 are
/// GL_INVALID_ENUM for glClipPlane, glGetClipPlane, glEnable and
/// glIsEnabled; NULL is ignored; inside glBegin, GL_INVALID_OPERATION.
#[test]
fn clip_plane_bad_input() {
    let _s = Session::new(8, 8);
    let p = [1.0f64, 2.0, 3.0, 4.0];
    let mut out = [9.0f64; 4];
    for bad in [GL_CLIP_PLANE0 + 6, GL_CLIP_PLANE0 - 1, GL_TEXTURE_2D] {
        // SAFETY: four doubles each way.
        unsafe { glClipPlane(bad, p.as_ptr()) };
        expect_error(GL_INVALID_ENUM);
        // SAFETY: as above.
        unsafe { glGetClipPlane(bad, out.as_mut_ptr()) };
        expect_error(GL_INVALID_ENUM);
        assert_eq!(out, [9.0; 4]);
    }
    glEnable(GL_CLIP_PLANE0 + 6);
    expect_error(GL_INVALID_ENUM);
    // SAFETY: NULL is allowed (ignored).
    unsafe {
        glClipPlane(GL_CLIP_PLANE0, std::ptr::null());
        glGetClipPlane(GL_CLIP_PLANE0, std::ptr::null_mut());
    }
    expect_error(GL_NO_ERROR);
    glBegin(GL_POINTS);
    // SAFETY: four doubles.
    unsafe { glClipPlane(GL_CLIP_PLANE1, p.as_ptr()) };
    glEnd();
    expect_error(GL_INVALID_OPERATION);
    // Under the identity the plane is stored as given.
    // SAFETY: four doubles each way.
    unsafe {
        glClipPlane(GL_CLIP_PLANE5, p.as_ptr());
        glGetClipPlane(GL_CLIP_PLANE5, out.as_mut_ptr());
    }
    assert_eq!(out, p);
    assert_eq!(get_i(GL_MAX_CLIP_PLANES), 6);
    glEnable(GL_CLIP_PLANE5);
    assert_eq!(glIsEnabled(GL_CLIP_PLANE5), GL_TRUE);
    assert_eq!(glIsEnabled(GL_CLIP_PLANE4), GL_FALSE);
}

/// glAccum without an accumulation buffer is GL_INVALID_OPERATION; an
/// unknown operation GL_INVALID_ENUM; inside glBegin GL_INVALID_OPERATION.
#[test]
fn accum_bad_input() {
    let (ctx, _buf) = context(24, 0, 0);
    glAccum(GL_ACCUM, 1.0);
    expect_error(GL_INVALID_OPERATION);
    glClear(GL_ACCUM_BUFFER_BIT);
    expect_error(GL_NO_ERROR);
    OSMesaDestroyContext(ctx);
    let (ctx, buf) = context(24, 0, 16);
    glAccum(GL_ADD + 1, 1.0);
    expect_error(GL_INVALID_ENUM);
    glBegin(GL_TRIANGLES);
    glAccum(GL_LOAD, 1.0);
    glEnd();
    expect_error(GL_INVALID_OPERATION);
    glClearAccum(0.5, -2.0, 2.0, f32::NAN);
    let mut v = [0.0f32; 4];
    // SAFETY: room for four values.
    unsafe { glGetFloatv(GL_ACCUM_CLEAR_VALUE, v.as_mut_ptr()) };
    assert_eq!(v, [0.5, -1.0, 1.0, 0.0]);
    // Clear to 0.5, return doubled: white (the return reaches the buffer).
    glClear(GL_ACCUM_BUFFER_BIT);
    glAccum(GL_RETURN, 2.0);
    glFinish();
    expect_error(GL_NO_ERROR);
    assert_eq!(&buf[..4], &[255, 0, 255, 0]);
    OSMesaDestroyContext(ctx);
}

/// glBlendEquationSeparate(EXT): state, errors and a draw.
#[test]
fn blend_equation_separate() {
    let s = Session::new(4, 4);
    glBlendEquationSeparate(GL_FUNC_SUBTRACT, GL_MAX);
    assert_eq!(get_i(GL_BLEND_EQUATION_RGB), GL_FUNC_SUBTRACT as GLint);
    assert_eq!(get_i(GL_BLEND_EQUATION_ALPHA), GL_MAX as GLint);
    glBlendEquationSeparateEXT(GL_MIN, GL_LESS);
    expect_error(GL_INVALID_ENUM);
    assert_eq!(get_i(GL_BLEND_EQUATION_ALPHA), GL_MAX as GLint);
    glBlendEquation(GL_FUNC_ADD);
    assert_eq!(get_i(GL_BLEND_EQUATION_ALPHA), GL_FUNC_ADD as GLint);
    // RGB added, alpha reverse-subtracted: d − s.
    glClearColor(0.25, 0.25, 0.25, 0.75);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glBlendEquationSeparate(GL_FUNC_ADD, GL_FUNC_REVERSE_SUBTRACT);
    pixel_projection(4, 4);
    glColor4f(0.5, 0.25, 0.0, 0.25);
    rect(0.0, 0.0, 4.0, 4.0);
    glFinish();
    // On the stored bytes: 64 + 128, 64 + 64, 0 + 64; alpha 191 − 64.
    assert_eq!(s.pixel(1, 1), [192, 128, 64, 127]);
}

/// Every new entry point is in OSMesaGetProcAddress, and GL_EXTENSIONS
/// names EXT_stencil_wrap and EXT_blend_equation_separate.
#[test]
fn entry_points_are_found() {
    let _s = Session::new(2, 2);
    // SAFETY: glGetString returns a NUL-terminated static string.
    let ext = unsafe { std::ffi::CStr::from_ptr(glGetString(GL_EXTENSIONS).cast()) };
    let ext = ext.to_str().unwrap();
    for name in ["GL_EXT_stencil_wrap", "GL_EXT_blend_equation_separate"] {
        assert!(ext.split(' ').any(|e| e == name), "{name} in {ext}");
    }
    for name in [
        "glStencilFunc",
        "glStencilOp",
        "glStencilMask",
        "glClearStencil",
        "glClipPlane",
        "glGetClipPlane",
        "glAccum",
        "glClearAccum",
        "glBlendEquationSeparate",
        "glBlendEquationSeparateEXT",
    ] {
        let c = CString::new(name).unwrap();
        // SAFETY: a NUL-terminated name.
        let f = unsafe { OSMesaGetProcAddress(c.as_ptr()) };
        assert!(f.is_some(), "{name}");
    }
}
