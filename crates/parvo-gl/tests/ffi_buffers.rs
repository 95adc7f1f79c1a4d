//! Buffer objects (GL 1.5 §2.9) and the geometry helpers through the C
//! ABI: glRect (§2.10), glInterleavedArrays (§2.8, table 2.5),
//! glDrawRangeElements, glMultiDraw* (§2.8), glGetPointerv (§6.1.11).

mod ffi_common;
use ffi_common::*;
use parvo_gl::ffi::buffers::*;
use parvo_gl::ffi::geometry::*;
use parvo_gl::ffi::lists::*;
use std::ffi::c_void;

fn get_int(pname: GLenum) -> i32 {
    let mut v = [0i32; 4];
    // SAFETY: room for the values.
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    v[0]
}

fn buffer_param(target: GLenum, pname: GLenum) -> i32 {
    let mut v = -7;
    // SAFETY: room for one value.
    unsafe { glGetBufferParameteriv(target, pname, &mut v) };
    v
}

fn bytes_of<T: Copy>(v: &[T]) -> Vec<u8> {
    // SAFETY: plain old data viewed as bytes.
    unsafe { std::slice::from_raw_parts(v.as_ptr().cast::<u8>(), std::mem::size_of_val(v)) }
        .to_vec()
}

// §2.10: glRect is a polygon through the four corners, in every type;
// inside glBegin it is GL_INVALID_OPERATION.
#[test]
fn rect_in_every_type() {
    let s = Session::new(8, 8);
    pixel_projection(8, 8);
    glColor3f(1.0, 0.0, 0.0);
    glRectf(0.0, 0.0, 2.0, 8.0);
    glColor3f(0.0, 1.0, 0.0);
    glRecti(2, 0, 4, 8);
    glColor3f(0.0, 0.0, 1.0);
    glRects(4, 0, 6, 8);
    glColor3f(1.0, 1.0, 1.0);
    let (a, b) = ([8.0f64, 8.0], [6.0f64, 0.0]);
    // SAFETY: two values each; NULL is ignored.
    unsafe {
        glRectdv(a.as_ptr(), b.as_ptr());
        glRectfv(std::ptr::null(), std::ptr::null());
    }
    glFinish();
    expect_error(GL_NO_ERROR);
    assert_eq!(s.pixel(1, 4), [255, 0, 0, 255]);
    assert_eq!(s.pixel(3, 4), [0, 255, 0, 255]);
    assert_eq!(s.pixel(5, 4), [0, 0, 255, 255]);
    // Reversed corners draw the same rectangle (it is back-facing, but
    // culling is off).
    assert_eq!(s.pixel(7, 4), [255, 255, 255, 255]);
    glBegin(GL_TRIANGLES);
    glRectf(0.0, 0.0, 1.0, 1.0);
    glEnd();
    expect_error(GL_INVALID_OPERATION);
}

// §2.10 and §5.4: a compiled glRect draws when the list executes.
#[test]
fn rect_in_a_list() {
    let s = Session::new(4, 4);
    pixel_projection(4, 4);
    glNewList(1, GL_COMPILE);
    glRecti(0, 0, 4, 4);
    glEndList();
    glFinish();
    assert_eq!(s.pixel(1, 1), [0, 0, 0, 0]);
    glCallList(1);
    glFinish();
    assert_eq!(s.pixel(1, 1), [255, 255, 255, 255]);
}

// §2.8, table 2.5: each interleaved format sets the arrays it names,
// enables exactly those, and its stride 0 is the element's size.
#[test]
fn interleaved_formats_set_up_the_arrays() {
    let _s = Session::new(4, 4);
    let data = [0u8; 256];
    let p = data.as_ptr();
    // (format, texture, colour, normal, vertex size, colour offset,
    // normal offset, vertex offset, stride)
    type Row = (GLenum, bool, bool, bool, i32, usize, usize, usize, i32);
    let rows: [Row; 14] = [
        (GL_V2F, false, false, false, 2, 0, 0, 0, 8),
        (GL_V3F, false, false, false, 3, 0, 0, 0, 12),
        (GL_C4UB_V2F, false, true, false, 2, 0, 0, 4, 12),
        (GL_C4UB_V3F, false, true, false, 3, 0, 0, 4, 16),
        (GL_C3F_V3F, false, true, false, 3, 0, 0, 12, 24),
        (GL_N3F_V3F, false, false, true, 3, 0, 0, 12, 24),
        (GL_C4F_N3F_V3F, false, true, true, 3, 0, 16, 28, 40),
        (GL_T2F_V3F, true, false, false, 3, 0, 0, 8, 20),
        (GL_T4F_V4F, true, false, false, 4, 0, 0, 16, 32),
        (GL_T2F_C4UB_V3F, true, true, false, 3, 8, 0, 12, 24),
        (GL_T2F_C3F_V3F, true, true, false, 3, 8, 0, 20, 32),
        (GL_T2F_N3F_V3F, true, false, true, 3, 0, 8, 20, 32),
        (GL_T2F_C4F_N3F_V3F, true, true, true, 3, 8, 24, 36, 48),
        (GL_T4F_C4F_N3F_V4F, true, true, true, 4, 16, 32, 44, 60),
    ];
    let pointer = |pname| {
        let mut q: *mut c_void = std::ptr::null_mut();
        // SAFETY: room for one pointer.
        unsafe { glGetPointerv(pname, &mut q) };
        q as usize - p as usize
    };
    for (f, t, c, n, vs, co, no, vo, stride) in rows {
        glEnableClientState(GL_EDGE_FLAG_ARRAY);
        glInterleavedArrays(f, 0, p.cast());
        expect_error(GL_NO_ERROR);
        assert_eq!(glIsEnabled(GL_EDGE_FLAG_ARRAY), GL_FALSE);
        assert_eq!(glIsEnabled(GL_VERTEX_ARRAY), GL_TRUE);
        assert_eq!(glIsEnabled(GL_TEXTURE_COORD_ARRAY) == GL_TRUE, t, "{f:#x}");
        assert_eq!(glIsEnabled(GL_COLOR_ARRAY) == GL_TRUE, c, "{f:#x}");
        assert_eq!(glIsEnabled(GL_NORMAL_ARRAY) == GL_TRUE, n, "{f:#x}");
        assert_eq!(get_int(GL_VERTEX_ARRAY_SIZE), vs);
        assert_eq!(get_int(GL_VERTEX_ARRAY_STRIDE), stride, "{f:#x}");
        assert_eq!(pointer(GL_VERTEX_ARRAY_POINTER), vo, "{f:#x}");
        if c {
            assert_eq!(pointer(GL_COLOR_ARRAY_POINTER), co, "{f:#x}");
        }
        if n {
            assert_eq!(pointer(GL_NORMAL_ARRAY_POINTER), no, "{f:#x}");
        }
        if t {
            assert_eq!(pointer(GL_TEXTURE_COORD_ARRAY_POINTER), 0);
        }
    }
    // An explicit stride is kept.
    glInterleavedArrays(GL_C3F_V3F, 100, p.cast());
    assert_eq!(get_int(GL_VERTEX_ARRAY_STRIDE), 100);
    glInterleavedArrays(0x1234, 0, p.cast());
    expect_error(GL_INVALID_ENUM);
    glInterleavedArrays(GL_V2F, -1, p.cast());
    expect_error(GL_INVALID_VALUE);
    let mut q: *mut c_void = std::ptr::null_mut();
    // SAFETY: room for one pointer.
    unsafe { glGetPointerv(GL_TEXTURE_2D, &mut q) };
    expect_error(GL_INVALID_ENUM);
}

// §2.8: an interleaved C4UB_V2F quad draws with its colours.
#[test]
fn interleaved_draw() {
    let s = Session::new(4, 4);
    pixel_projection(4, 4);
    let mut block = Vec::new();
    for (x, y) in [(0.0f32, 0.0f32), (4.0, 0.0), (4.0, 4.0), (0.0, 4.0)] {
        block.extend_from_slice(&[10u8, 200, 30, 255]);
        block.extend_from_slice(&x.to_ne_bytes());
        block.extend_from_slice(&y.to_ne_bytes());
    }
    glInterleavedArrays(GL_C4UB_V2F, 0, block.as_ptr().cast());
    // SAFETY: four elements.
    unsafe { glDrawArrays(GL_QUADS, 0, 4) };
    glFinish();
    expect_error(GL_NO_ERROR);
    assert_eq!(s.pixel(2, 2), [10, 200, 30, 255]);
}

// §2.8: glDrawRangeElements draws as glDrawElements; end < start is
// GL_INVALID_VALUE. glMultiDrawArrays/Elements draw each range.
#[test]
fn range_and_multi_draws() {
    let s = Session::new(8, 2);
    pixel_projection(8, 2);
    let pos: Vec<f32> = (0..8)
        .flat_map(|k| {
            let x = (k / 4 * 4 + if k % 4 == 1 || k % 4 == 2 { 2 } else { 0 }) as f32;
            let y = if k % 4 >= 2 { 2.0 } else { 0.0 };
            [x, y]
        })
        .collect();
    glVertexPointer(2, GL_FLOAT, 0, pos.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    let idx: [u8; 4] = [0, 1, 2, 3];
    // SAFETY: the arrays hold the named elements.
    unsafe {
        glDrawRangeElements(GL_QUADS, 0, 3, 4, GL_UNSIGNED_BYTE, idx.as_ptr().cast());
        expect_error(GL_NO_ERROR);
        glDrawRangeElements(GL_QUADS, 3, 0, 4, GL_UNSIGNED_BYTE, idx.as_ptr().cast());
        expect_error(GL_INVALID_VALUE);
        glColor3f(1.0, 0.0, 0.0);
        let first = [4, 4];
        let count = [4, 0];
        glMultiDrawArrays(GL_QUADS, first.as_ptr(), count.as_ptr(), 2);
        glMultiDrawArrays(GL_QUADS, first.as_ptr(), count.as_ptr(), -1);
        expect_error(GL_INVALID_VALUE);
    }
    glFinish();
    assert_eq!(s.pixel(1, 1), [255, 255, 255, 255]);
    assert_eq!(s.pixel(5, 1), [255, 0, 0, 255]);
    assert_eq!(s.pixel(3, 1), [0, 0, 0, 0]);
    let i2: [u16; 4] = [4, 5, 6, 7];
    let ptrs = [idx.as_ptr().cast::<c_void>(), i2.as_ptr().cast()];
    let counts = [4, 4];
    glColor3f(0.0, 0.0, 1.0);
    // SAFETY: as above; GL_UNSIGNED_BYTE reads the first bytes of `i2`.
    unsafe {
        glMultiDrawElements(
            GL_QUADS,
            counts.as_ptr(),
            GL_UNSIGNED_BYTE,
            ptrs.as_ptr(),
            1,
        )
    };
    glFinish();
    assert_eq!(s.pixel(1, 1), [0, 0, 255, 255]);
    assert_eq!(s.pixel(5, 1), [255, 0, 0, 255]);
}

// §2.9: names, binding, data, sub-data, parameters, glIsBuffer.
#[test]
fn buffer_object_state() {
    let _s = Session::new(4, 4);
    let mut names = [0u32; 2];
    // SAFETY: room for two names.
    unsafe { glGenBuffers(2, names.as_mut_ptr()) };
    assert!(names[0] != 0 && names[1] != 0 && names[0] != names[1]);
    assert_eq!(
        glIsBuffer(names[0]),
        GL_FALSE,
        "a generated name is no object yet"
    );
    glBindBuffer(GL_ARRAY_BUFFER, names[0]);
    assert_eq!(glIsBuffer(names[0]), GL_TRUE);
    assert_eq!(get_int(GL_ARRAY_BUFFER_BINDING), names[0] as i32);
    assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 0);
    assert_eq!(
        buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_USAGE),
        GL_STATIC_DRAW as i32
    );
    assert_eq!(
        buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS),
        GL_READ_WRITE as i32
    );
    assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), 0);
    let data: Vec<u8> = (0..16).collect();
    // SAFETY: 16 bytes; then 4; then room for 16.
    unsafe {
        glBufferData(GL_ARRAY_BUFFER, 16, data.as_ptr().cast(), GL_DYNAMIC_DRAW);
        assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 16);
        assert_eq!(
            buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_USAGE),
            GL_DYNAMIC_DRAW as i32
        );
        glBufferSubData(GL_ARRAY_BUFFER, 12, 4, [99u8; 4].as_ptr().cast());
        let mut out = [0u8; 16];
        glGetBufferSubData(GL_ARRAY_BUFFER, 0, 16, out.as_mut_ptr().cast());
        assert_eq!(&out[..12], &data[..12]);
        assert_eq!(&out[12..], &[99; 4]);
        expect_error(GL_NO_ERROR);
        // Out of range, negative, wrong target, usage.
        glBufferSubData(GL_ARRAY_BUFFER, 13, 4, out.as_ptr().cast());
        expect_error(GL_INVALID_VALUE);
        glGetBufferSubData(GL_ARRAY_BUFFER, -1, 1, out.as_mut_ptr().cast());
        expect_error(GL_INVALID_VALUE);
        glBufferData(GL_ARRAY_BUFFER, -1, std::ptr::null(), GL_STATIC_DRAW);
        expect_error(GL_INVALID_VALUE);
        glBufferData(GL_ARRAY_BUFFER, 4, std::ptr::null(), GL_TEXTURE_2D);
        expect_error(GL_INVALID_ENUM);
        glBufferData(GL_TEXTURE_2D, 4, std::ptr::null(), GL_STATIC_DRAW);
        expect_error(GL_INVALID_ENUM);
        // Nothing bound to the element target.
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, 4, std::ptr::null(), GL_STATIC_DRAW);
        expect_error(GL_INVALID_OPERATION);
        // NULL data: a zeroed store of the size.
        glBufferData(GL_ARRAY_BUFFER, 3, std::ptr::null(), GL_STREAM_DRAW);
        glGetBufferSubData(GL_ARRAY_BUFFER, 0, 3, out.as_mut_ptr().cast());
        assert_eq!(&out[..3], &[0, 0, 0]);
        expect_error(GL_NO_ERROR);
        // Deleting a bound buffer unbinds it.
        glDeleteBuffers(2, names.as_ptr());
        glDeleteBuffers(-1, names.as_ptr());
        expect_error(GL_INVALID_VALUE);
    }
    assert_eq!(get_int(GL_ARRAY_BUFFER_BINDING), 0);
    assert_eq!(glIsBuffer(names[0]), GL_FALSE);
    // ARB names are the same commands.
    // SAFETY: always safe.
    unsafe { glBindBufferARB(GL_ELEMENT_ARRAY_BUFFER, 77) };
    assert_eq!(get_int(GL_ELEMENT_ARRAY_BUFFER_BINDING), 77);
    glBindBuffer(GL_TEXTURE_2D, 1);
    expect_error(GL_INVALID_ENUM);
}

// §2.9.2: glMapBuffer hands out the store; misuse is GL_INVALID_OPERATION
// (mapping twice, unmapping unmapped, sub-data while mapped, drawing from
// a mapped buffer) or GL_INVALID_ENUM (access).
#[test]
fn map_buffer_and_its_misuse() {
    let _s = Session::new(4, 4);
    glBindBuffer(GL_ARRAY_BUFFER, 5);
    // SAFETY: 8 bytes in the store; the mapping is used within them.
    unsafe {
        glBufferData(GL_ARRAY_BUFFER, 8, std::ptr::null(), GL_STATIC_DRAW);
        assert!(glMapBuffer(GL_ARRAY_BUFFER, GL_TEXTURE_2D).is_null());
        expect_error(GL_INVALID_ENUM);
        let p = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY).cast::<u8>();
        assert!(!p.is_null());
        assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), 1);
        assert_eq!(
            buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS),
            GL_WRITE_ONLY as i32
        );
        let mut q: *mut c_void = std::ptr::null_mut();
        glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &mut q);
        assert_eq!(q.cast::<u8>(), p);
        for k in 0..8 {
            p.add(k).write(k as u8 * 3);
        }
        assert!(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY).is_null());
        expect_error(GL_INVALID_OPERATION);
        glBufferSubData(GL_ARRAY_BUFFER, 0, 1, [1u8].as_ptr().cast());
        expect_error(GL_INVALID_OPERATION);
        // Drawing from the mapped buffer is refused.
        glVertexPointer(2, GL_FLOAT, 0, std::ptr::null());
        glEnableClientState(GL_VERTEX_ARRAY);
        glDrawArrays(GL_POINTS, 0, 1);
        expect_error(GL_INVALID_OPERATION);
        assert_eq!(glUnmapBuffer(GL_ARRAY_BUFFER), GL_TRUE);
        assert_eq!(glUnmapBuffer(GL_ARRAY_BUFFER), GL_FALSE);
        expect_error(GL_INVALID_OPERATION);
        glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &mut q);
        assert!(q.is_null());
        let mut out = [0u8; 8];
        glGetBufferSubData(GL_ARRAY_BUFFER, 0, 8, out.as_mut_ptr().cast());
        assert_eq!(out, [0, 3, 6, 9, 12, 15, 18, 21]);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        assert!(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY).is_null());
        expect_error(GL_INVALID_OPERATION);
        assert_eq!(glUnmapBuffer(GL_ARRAY_BUFFER), GL_FALSE);
        expect_error(GL_INVALID_OPERATION);
    }
}

// §2.9.1–2.9.2: vertex arrays and indices sourced from buffer objects draw
// what client memory draws; the pointer is an offset; glGetPointerv gives
// the offset back; an element past the store's end draws nothing wrong.
#[test]
fn arrays_and_indices_from_buffers() {
    let s = Session::new(8, 4);
    pixel_projection(8, 4);
    // 16 bytes of padding, then four vertices (x, y) and four RGBA colours.
    let pos: [f32; 8] = [0.0, 0.0, 4.0, 0.0, 4.0, 4.0, 0.0, 4.0];
    let col: [u8; 16] = [
        0, 128, 255, 255, 0, 128, 255, 255, 0, 128, 255, 255, 0, 128, 255, 255,
    ];
    let mut store = vec![0u8; 16];
    store.extend(bytes_of(&pos));
    store.extend_from_slice(&col);
    let idx: [u16; 6] = [0, 1, 2, 0, 2, 3];
    glBindBuffer(GL_ARRAY_BUFFER, 1);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 2);
    // SAFETY: the stores are given their sizes; offsets stay inside.
    unsafe {
        glBufferData(
            GL_ARRAY_BUFFER,
            store.len() as isize,
            store.as_ptr().cast(),
            GL_STATIC_DRAW,
        );
        let ib = bytes_of(&idx);
        glBufferData(
            GL_ELEMENT_ARRAY_BUFFER,
            ib.len() as isize,
            ib.as_ptr().cast(),
            GL_STATIC_DRAW,
        );
        glVertexPointer(2, GL_FLOAT, 0, 16 as *const c_void);
        glColorPointer(4, GL_UNSIGNED_BYTE, 0, 48 as *const c_void);
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    assert_eq!(get_int(GL_VERTEX_ARRAY_BUFFER_BINDING), 1);
    assert_eq!(get_int(GL_COLOR_ARRAY_BUFFER_BINDING), 1);
    let mut q: *mut c_void = std::ptr::null_mut();
    // SAFETY: room for one pointer.
    unsafe { glGetPointerv(GL_COLOR_ARRAY_POINTER, &mut q) };
    assert_eq!(q as usize, 48);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    // SAFETY: offset 0 into the element buffer, six indices.
    unsafe { glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, std::ptr::null()) };
    glFinish();
    expect_error(GL_NO_ERROR);
    assert_eq!(s.pixel(1, 1), [0, 128, 255, 255]);
    assert_eq!(s.pixel(3, 3), [0, 128, 255, 255]);
    // Indices past the element buffer's end are refused.
    // SAFETY: checked against the store.
    unsafe { glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, 2 as *const c_void) };
    expect_error(GL_INVALID_OPERATION);
    // glDrawArrays from the buffer, translated; elements past the store's
    // end read as (0, 0, 0, 1), never outside it.
    glTranslatef(4.0, 0.0, 0.0);
    // SAFETY: reads are bounded by the store.
    unsafe {
        glDrawArrays(GL_QUADS, 0, 4);
        glDrawArrays(GL_POINTS, 1000, 4);
    }
    glFinish();
    expect_error(GL_NO_ERROR);
    assert_eq!(s.pixel(5, 1), [0, 128, 255, 255]);
    // A display list dereferences the buffer when compiled.
    glNewList(1, GL_COMPILE);
    glLoadIdentity();
    // SAFETY: as above.
    unsafe { glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, std::ptr::null()) };
    glEndList();
    glBindBuffer(GL_ARRAY_BUFFER, 1);
    // SAFETY: 64 zero bytes.
    unsafe { glBufferData(GL_ARRAY_BUFFER, 64, std::ptr::null(), GL_STATIC_DRAW) };
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(1);
    glFinish();
    assert_eq!(s.pixel(1, 1), [0, 128, 255, 255]);
}
