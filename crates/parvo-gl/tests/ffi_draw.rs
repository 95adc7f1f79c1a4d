//! Drawing and queries through the C ABI: vertex arrays (GL 1.5 §2.8),
//! attribute conversions (table 2.6), and glGet (§6.1).

mod ffi_common;
use ffi_common::*;

// GL 1.5 §2.8: glDrawArrays draws what the same attributes draw in
// immediate mode; unsigned-byte colours are c / 255 (table 2.6).
#[test]
fn draw_arrays_matches_immediate_mode() {
    let s = Session::new(8, 8);
    pixel_projection(8, 8);
    let pos: [f32; 8] = [0.0, 0.0, 4.0, 0.0, 4.0, 8.0, 0.0, 8.0];
    let col: [u8; 16] = [
        10, 20, 30, 255, 10, 20, 30, 255, 10, 20, 30, 255, 10, 20, 30, 255,
    ];
    glShadeModel(GL_FLAT);
    glVertexPointer(2, GL_FLOAT, 0, pos.as_ptr().cast());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, col.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    // SAFETY: both arrays hold 4 elements.
    unsafe { glDrawArrays(GL_QUADS, 0, 4) };
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3ub(10, 20, 30);
    rect(4.0, 0.0, 8.0, 8.0);
    glFinish();
    expect_error(GL_NO_ERROR);
    assert_eq!(s.pixel(1, 1), [10, 20, 30, 255]);
    assert_eq!(s.pixel(1, 1), s.pixel(6, 6));
}

// GL 1.5 §2.8: glDrawElements reads the indexed elements; a stride skips
// interleaved data; the current colour applies with the colour array off.
#[test]
fn draw_elements_with_interleaved_arrays() {
    let s = Session::new(8, 8);
    pixel_projection(8, 8);
    // x, y, pad per vertex (stride 12 bytes); the quad is vertices 4..8.
    let mut data = [0.0f32; 8 * 3];
    for (i, (x, y)) in [(0.0, 0.0), (8.0, 0.0), (8.0, 4.0), (0.0, 4.0)]
        .iter()
        .enumerate()
    {
        data[(4 + i) * 3] = *x;
        data[(4 + i) * 3 + 1] = *y;
        data[(4 + i) * 3 + 2] = f32::NAN;
    }
    let idx: [u16; 6] = [4, 5, 6, 4, 6, 7];
    glColor3f(0.0, 1.0, 0.0);
    glVertexPointer(2, GL_FLOAT, 12, data.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    // SAFETY: six u16 indices, each naming an element of `data`.
    unsafe { glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, idx.as_ptr().cast()) };
    glFinish();
    expect_error(GL_NO_ERROR);
    assert_eq!(s.pixel(0, 0), [0, 255, 0, 255]);
    assert_eq!(s.pixel(7, 3), [0, 255, 0, 255]);
    assert_eq!(s.pixel(7, 4), [0, 0, 0, 0]);
}

// GL 1.5 table 2.6: integer colour forms are normalized: unsigned
// c / (2^b − 1), signed (2c + 1) / (2^b − 1); glColor3 sets alpha to 1.
#[test]
fn color_forms_normalize_per_table_2_6() {
    let _s = Session::new(2, 2);
    let get = || {
        let mut c = [0.0f32; 4];
        // SAFETY: room for four floats.
        unsafe { glGetFloatv(GL_CURRENT_COLOR, c.as_mut_ptr()) };
        c
    };
    glColor4ub(255, 0, 51, 102);
    assert_eq!(get(), [1.0, 0.0, 0.2, 0.4]);
    glColor3b(127, -128, 0);
    let c = get();
    assert_eq!([c[0], c[1], c[3]], [1.0, -1.0, 1.0]);
    assert!((c[2] - 1.0 / 255.0).abs() < 1e-7);
    glColor4us(65535, 0, 65535, 0);
    assert_eq!(get(), [1.0, 0.0, 1.0, 0.0]);
    glColor3ui(u32::MAX, 0, u32::MAX);
    assert_eq!(get(), [1.0, 0.0, 1.0, 1.0]);
    let v: [f64; 4] = [0.25, 0.5, 0.75, 1.0];
    // SAFETY: four doubles.
    unsafe { glColor4dv(v.as_ptr()) };
    assert_eq!(get(), [0.25, 0.5, 0.75, 1.0]);
    glNormal3b(127, 0, -128);
    let mut n = [0.0f32; 3];
    // SAFETY: room for three floats.
    unsafe { glGetFloatv(GL_CURRENT_NORMAL, n.as_mut_ptr()) };
    assert_eq!(n, [1.0, 1.0 / 255.0, -1.0]);
    // Integer texture coordinates are not normalized.
    glTexCoord3i(2, -3, 4);
    let mut t = [0.0f32; 4];
    // SAFETY: room for four floats.
    unsafe { glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t.as_mut_ptr()) };
    assert_eq!(t, [2.0, -3.0, 4.0, 1.0]);
    expect_error(GL_NO_ERROR);
}

// GL 1.5 §6.1.2: glGet converts between types: matrices as floats,
// booleans as 0/1, colours to the full integer range.
#[test]
fn queries_convert_between_types() {
    let _s = Session::new(4, 4);
    glTranslatef(1.0, 2.0, 3.0);
    let mut m = [0.0f64; 16];
    // SAFETY: room for 16 doubles.
    unsafe { glGetDoublev(GL_MODELVIEW_MATRIX, m.as_mut_ptr()) };
    assert_eq!(&m[12..], &[1.0, 2.0, 3.0, 1.0]);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    let mut b = [9u8; 4];
    // SAFETY: room for four booleans.
    unsafe { glGetBooleanv(GL_COLOR_WRITEMASK, b.as_mut_ptr()) };
    assert_eq!(b, [1, 0, 1, 0]);
    glClearColor(1.0, 0.0, 0.5, 1.0);
    let mut c = [0i32; 4];
    // SAFETY: room for four GLints.
    unsafe { glGetIntegerv(GL_COLOR_CLEAR_VALUE, c.as_mut_ptr()) };
    assert_eq!(c, [i32::MAX, 0, 1073741823, i32::MAX]);
    glEnable(GL_BLEND);
    let mut on = 0u8;
    // SAFETY: one boolean.
    unsafe { glGetBooleanv(GL_BLEND, &mut on) };
    assert_eq!(on, GL_TRUE);
    glActiveTexture(GL_TEXTURE1);
    let mut unit = 0;
    // SAFETY: one GLint.
    unsafe { glGetIntegerv(GL_ACTIVE_TEXTURE, &mut unit) };
    assert_eq!(unit as GLenum, GL_TEXTURE1);
    expect_error(GL_NO_ERROR);
    let mut x = 0;
    // SAFETY: one GLint.
    unsafe { glGetIntegerv(0x4321, &mut x) };
    expect_error(GL_INVALID_ENUM);
}

// GL 1.5 §3.8.4, §3.13: texture parameters and environment round trip
// through the i and f forms; enums are read back as given.
#[test]
fn texture_parameters_round_trip() {
    let _s = Session::new(4, 4);
    let mut t = 0;
    // SAFETY: one name.
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(
        GL_TEXTURE_2D,
        GL_TEXTURE_MIN_FILTER,
        GL_LINEAR_MIPMAP_NEAREST as GLint,
    );
    glTexParameterf(
        GL_TEXTURE_2D,
        GL_TEXTURE_WRAP_T,
        GL_MIRRORED_REPEAT as GLfloat,
    );
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 3.5);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1);
    expect_error(GL_INVALID_VALUE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 0);
    expect_error(GL_INVALID_ENUM);
    let border = [0.25f32, 0.5, 2.0, -1.0];
    // SAFETY: four floats.
    unsafe { glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border.as_ptr()) };
    let (mut i, mut f) = (0, 0.0f32);
    let mut bc = [0.0f32; 4];
    // SAFETY: valid outputs for each parameter's values.
    unsafe {
        glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &mut i);
        assert_eq!(i as GLenum, GL_LINEAR_MIPMAP_NEAREST);
        glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, &mut i);
        assert_eq!(i as GLenum, GL_MIRRORED_REPEAT);
        glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, &mut f);
        assert_eq!(f, 3.5);
        glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc.as_mut_ptr());
    }
    assert_eq!(bc, [0.25, 0.5, 1.0, 0.0], "border colour clamps to [0, 1]");
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL as GLint);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -1.5);
    // SAFETY: valid outputs.
    unsafe {
        glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mut i);
        glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &mut f);
    }
    assert_eq!(i as GLenum, GL_DECAL);
    assert_eq!(f, -1.5);
    expect_error(GL_NO_ERROR);
    // SAFETY: one name.
    unsafe { glDeleteTextures(1, &t) };
    assert_eq!(glIsTexture(t), GL_FALSE);
}

// glArrayElement inside glBegin/glEnd takes each enabled array's element
// (GL 1.5 §2.8) and leaves the last values current.
#[test]
fn array_element_sets_current_attributes() {
    let s = Session::new(4, 4);
    pixel_projection(4, 4);
    let pos: [i16; 8] = [0, 0, 4, 0, 4, 4, 0, 4];
    let col: [f32; 12] = [1.0, 0.0, 1.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0];
    glVertexPointer(2, GL_SHORT, 0, pos.as_ptr().cast());
    glColorPointer(3, GL_FLOAT, 0, col.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glBegin(GL_QUADS);
    for i in 0..4 {
        // SAFETY: both arrays hold element i.
        unsafe { glArrayElement(i) };
    }
    glEnd();
    glFinish();
    expect_error(GL_NO_ERROR);
    assert_eq!(s.pixel(2, 2), [255, 0, 255, 255]);
    let mut c = [0.0f32; 4];
    // SAFETY: room for four floats.
    unsafe { glGetFloatv(GL_CURRENT_COLOR, c.as_mut_ptr()) };
    assert_eq!(c, [1.0, 0.0, 1.0, 1.0]);
}

// gluOrtho2D, gluPerspective, gluLookAt multiply the current matrix.
#[test]
fn glu_matrices() {
    let _s = Session::new(4, 4);
    gluOrtho2D(0.0, 4.0, 0.0, 2.0);
    let mut m = [0.0f32; 16];
    // SAFETY: room for 16 floats.
    unsafe { glGetFloatv(GL_MODELVIEW_MATRIX, m.as_mut_ptr()) };
    assert_eq!(
        [m[0], m[5], m[10], m[12], m[13]],
        [0.5, 1.0, -1.0, -1.0, -1.0]
    );
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    // SAFETY: room for 16 floats.
    unsafe { glGetFloatv(GL_MODELVIEW_MATRIX, m.as_mut_ptr()) };
    assert_eq!(m[14], -5.0);
    glLoadIdentity();
    gluPerspective(90.0, 2.0, 1.0, 3.0);
    // SAFETY: room for 16 floats.
    unsafe { glGetFloatv(GL_MODELVIEW_MATRIX, m.as_mut_ptr()) };
    assert!((m[0] - 0.5).abs() < 1e-6 && (m[5] - 1.0).abs() < 1e-6);
    assert_eq!([m[10], m[11], m[14]], [-2.0, -1.0, -3.0]);
    expect_error(GL_NO_ERROR);
}

// GL 1.5 §3.8 / §3.13: a 2x2 texture uploaded through glTexImage2D, drawn
// with GL_NEAREST and GL_REPLACE over the whole window, shows each texel in
// its quarter; glReadPixels (§4.3.2) reads the same picture as the buffer.
#[test]
fn textured_quad_and_read_pixels() {
    let s = Session::new(4, 4);
    pixel_projection(4, 4);
    let texels: [u8; 12] = [255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255];
    let mut t = 0;
    // SAFETY: one name; a 2x2 RGB image, rows 6 bytes, alignment 1.
    unsafe {
        glGenTextures(1, &mut t);
        glBindTexture(GL_TEXTURE_2D, t);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGB8 as GLint,
            2,
            2,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            texels.as_ptr().cast(),
        );
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as GLint);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as GLint);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as GLint);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0, 0.0);
    glVertex2f(0.0, 0.0);
    glTexCoord2f(1.0, 0.0);
    glVertex2f(4.0, 0.0);
    glTexCoord2f(1.0, 1.0);
    glVertex2f(4.0, 4.0);
    glTexCoord2f(0.0, 1.0);
    glVertex2f(0.0, 4.0);
    glEnd();
    let mut read = [0u8; 4 * 4 * 3];
    // SAFETY: room for 4x4 RGB pixels at pack alignment 1.
    unsafe {
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(
            0,
            0,
            4,
            4,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            read.as_mut_ptr().cast(),
        );
    }
    expect_error(GL_NO_ERROR);
    // Row 0 of the texture is the bottom (t = 0).
    assert_eq!(s.pixel(0, 0), [255, 0, 0, 255]);
    assert_eq!(s.pixel(3, 1), [0, 255, 0, 255]);
    assert_eq!(s.pixel(1, 2), [0, 0, 255, 255]);
    assert_eq!(s.pixel(3, 3), [255, 255, 255, 255]);
    for y in 0..4 {
        for x in 0..4 {
            let i = ((y * 4 + x) * 3) as usize;
            assert_eq!(read[i..i + 3], s.pixel(x, y)[..3], "pixel ({x}, {y})");
        }
    }
}

/// Draws a smooth-shaded triangle from float vertex and colour arrays
/// copied into `bytes` at byte offset `at` (stride `stride` bytes per
/// element, the colour 8 bytes after the position), through
/// glDrawElements with indices 2, 3, 4; returns the whole image.
fn triangle_from_bytes(bytes: &mut [u8], at: usize, stride: usize) -> Vec<u8> {
    let s = Session::new(16, 16);
    pixel_projection(16, 16);
    let verts = [
        ([1.0f32, 1.0], [1.0f32, 0.0, 0.0, 1.0]),
        ([15.0, 2.0], [0.0, 1.0, 0.0, 1.0]),
        ([6.0, 15.0], [0.0, 0.0, 1.0, 1.0]),
    ];
    for (i, (p, c)) in verts.iter().enumerate() {
        let e = at + (2 + i) * stride;
        for (k, v) in p.iter().chain(c.iter()).enumerate() {
            bytes[e + 4 * k..e + 4 * k + 4].copy_from_slice(&v.to_ne_bytes());
        }
    }
    let base = bytes[at..].as_ptr();
    glShadeModel(GL_SMOOTH);
    glVertexPointer(2, GL_FLOAT, stride as i32, base.cast());
    // SAFETY: in bounds of `bytes` (the colour follows the position).
    glColorPointer(4, GL_FLOAT, stride as i32, unsafe { base.add(8) }.cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    let idx: [u32; 3] = [2, 3, 4];
    // SAFETY: three indices, each naming an element inside `bytes`.
    unsafe { glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, idx.as_ptr().cast()) };
    glFinish();
    expect_error(GL_NO_ERROR);
    s.buf.clone()
}

// GL_FLOAT arrays are read where they lie when aligned (with any stride
// of whole floats) and converted otherwise: the picture is the same.
#[test]
fn float_arrays_in_place_or_converted_draw_alike() {
    let mut bytes = vec![0u8; 4096];
    // A 4-aligned start inside the vector.
    let aligned = (4 - bytes.as_ptr() as usize % 4) % 4;
    let want = triangle_from_bytes(&mut bytes, aligned, 24);
    assert!(want.iter().any(|&b| b != 0));
    for (at, stride) in [
        (aligned + 1, 24),
        (aligned + 2, 26),
        (aligned, 28),
        (aligned + 3, 24),
    ] {
        bytes.fill(0);
        assert_eq!(
            triangle_from_bytes(&mut bytes, at, stride),
            want,
            "{at} {stride}"
        );
    }
}

// §5.4: a compiled glDrawElements copies the float arrays it reads; a
// later change to the caller's memory does not reach the list.
#[test]
fn compiled_draw_elements_keeps_its_floats() {
    let s = Session::new(8, 8);
    pixel_projection(8, 8);
    let mut pos: [f32; 8] = [0.0, 0.0, 8.0, 0.0, 8.0, 8.0, 0.0, 8.0];
    let idx: [u32; 6] = [0, 1, 2, 0, 2, 3];
    glColor3f(1.0, 1.0, 0.0);
    glVertexPointer(2, GL_FLOAT, 0, pos.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    use parvo_gl::ffi::lists::{glCallList, glEndList, glNewList};
    glNewList(1, GL_COMPILE);
    // SAFETY: six indices naming the four vertices of `pos`.
    unsafe { glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, idx.as_ptr().cast()) };
    glEndList();
    // Moved off the window: the list must still fill it.
    for v in &mut pos {
        *v += 100.0;
    }
    glCallList(1);
    glFinish();
    expect_error(GL_NO_ERROR);
    assert_eq!(s.pixel(4, 4), [255, 255, 0, 255]);
    std::hint::black_box(&pos);
}

// GL 1.5 §2.8: glDrawElements draws what glBegin/glEnd draws with the
// same attributes, element by element. A rendered triangle draw reads
// the arrays run by run as it transforms them: a mesh of many runs, whose
// indices start past the arrays' first elements, with colours, texture
// coordinates and depth, must come out bit for bit as immediate mode's.
#[test]
fn draw_elements_of_a_mesh_matches_immediate_mode() {
    const N: usize = 23; // quads per side: 576 vertices, 1058 triangles
    const SKIP: usize = 7; // leading elements no index names
    let s = Session::new(96, 80);
    pixel_projection(96, 80);
    let n = N + 1;
    let mut pos = vec![f32::NAN; 3 * SKIP];
    let mut col = vec![0.5f32; 4 * SKIP];
    let mut tex = vec![0.0f32; 2 * SKIP];
    for j in 0..n {
        for i in 0..n {
            let (u, v) = (i as f32 / N as f32, j as f32 / N as f32);
            pos.extend([
                1.5 + 93.0 * u,
                0.75 + 78.0 * v,
                (u * 9.0).sin() * (v * 7.0).cos(),
            ]);
            col.extend([u, v, 1.0 - u * v, 0.25 + 0.5 * u]);
            tex.extend([3.0 * u, 2.0 * v]);
        }
    }
    let mut idx = Vec::new();
    for j in 0..N {
        for i in 0..N {
            let a = (SKIP + j * n + i) as u32;
            let (b, c) = (a + 1, a + n as u32);
            idx.extend([a, b, c + 1, a, c + 1, c]);
        }
    }
    // An 8x8 texture whose texels differ, with GL_MODULATE.
    let texels: Vec<u8> = (0..64u32)
        .flat_map(|k| [(k * 37) as u8, (k * 11) as u8, (255 - k * 3) as u8, 255])
        .collect();
    bind_rgba8_texture(8, 8, &texels, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glVertexPointer(3, GL_FLOAT, 0, pos.as_ptr().cast());
    glColorPointer(4, GL_FLOAT, 0, col.as_ptr().cast());
    glTexCoordPointer(2, GL_FLOAT, 0, tex.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    // SAFETY: every index names an element of the three arrays.
    unsafe {
        glDrawElements(
            GL_TRIANGLES,
            idx.len() as i32,
            GL_UNSIGNED_INT,
            idx.as_ptr().cast(),
        )
    };
    glFinish();
    expect_error(GL_NO_ERROR);
    let arrays = s.buf.clone();
    assert!(arrays.chunks(4).filter(|p| p[3] != 0).count() > 90 * 70);

    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for &e in &idx {
        let e = e as usize;
        glColor4f(col[4 * e], col[4 * e + 1], col[4 * e + 2], col[4 * e + 3]);
        glTexCoord2f(tex[2 * e], tex[2 * e + 1]);
        glVertex3f(pos[3 * e], pos[3 * e + 1], pos[3 * e + 2]);
    }
    glEnd();
    glFinish();
    expect_error(GL_NO_ERROR);
    assert!(arrays == s.buf, "glDrawElements and glBegin/glEnd differ");
}

// GL 1.5 §2.8: glDrawArrays(mode, first, count) draws elements first ..
// first + count − 1: the elements before `first` are never read.
#[test]
fn draw_arrays_starts_at_first() {
    let s = Session::new(8, 8);
    pixel_projection(8, 8);
    // Elements 0..3 are a triangle over the left half that must not be
    // drawn; 3..9 two triangles covering the right half.
    let pos: [f32; 18] = [
        0.0, 0.0, 4.0, 0.0, 0.0, 8.0, // never drawn
        4.0, 0.0, 8.0, 0.0, 8.0, 8.0, // right half, lower triangle
        4.0, 0.0, 8.0, 8.0, 4.0, 8.0, // right half, upper triangle
    ];
    glColor3f(1.0, 0.0, 1.0);
    glVertexPointer(2, GL_FLOAT, 0, pos.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    // SAFETY: the array holds elements 0..9.
    unsafe { glDrawArrays(GL_TRIANGLES, 3, 6) };
    glFinish();
    expect_error(GL_NO_ERROR);
    for y in 0..8 {
        assert_eq!(s.pixel(1, y), [0, 0, 0, 0], "left, row {y}");
        assert_eq!(s.pixel(6, y), [255, 0, 255, 255], "right, row {y}");
    }
}
