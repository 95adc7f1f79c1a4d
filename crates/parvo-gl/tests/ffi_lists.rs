//! Display lists through the C ABI (GL 1.5 §5.4): compilation and
//! execution, the commands that execute immediately, nesting, glCallLists'
//! types with glListBase, client state read at compile time, and the
//! errors (generated when a compiled command executes).

mod ffi_common;
use ffi_common::*;
use parvo_gl::ffi::lists::*;
use parvo_gl::ffi::raster_pos::{glBitmap, glDrawPixels, glRasterPos2i};

/// The x translation of the modelview matrix.
fn modelview_x() -> f32 {
    let mut m = [0.0f32; 16];
    // SAFETY: room for a matrix.
    unsafe { glGetFloatv(GL_MODELVIEW_MATRIX, m.as_mut_ptr()) };
    m[12]
}

fn get_int(pname: GLenum) -> i32 {
    let mut v = [0i32; 4];
    // SAFETY: room for the values.
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    v[0]
}

fn current_color() -> [f32; 4] {
    let mut c = [0.0f32; 4];
    // SAFETY: room for a colour.
    unsafe { glGetFloatv(GL_CURRENT_COLOR, c.as_mut_ptr()) };
    c
}

// §5.4: GL_COMPILE records without executing; glCallList executes.
#[test]
fn compile_records_and_call_executes() {
    let s = Session::new(8, 8);
    pixel_projection(8, 8);
    glNewList(5, GL_COMPILE);
    glColor3f(1.0, 0.0, 0.0);
    rect(0.0, 0.0, 4.0, 8.0);
    glTranslatef(4.0, 0.0, 0.0);
    glEndList();
    expect_error(GL_NO_ERROR);
    glFinish();
    assert_eq!(s.pixel(1, 1), [0, 0, 0, 0], "compiling drew");
    assert_eq!(current_color(), [1.0; 4], "compiling set the colour");
    assert_eq!(modelview_x(), 0.0);
    assert_eq!(glIsList(5), GL_TRUE);
    glCallList(5);
    glColor3f(0.0, 1.0, 0.0);
    glCallList(5);
    glFinish();
    expect_error(GL_NO_ERROR);
    assert_eq!(s.pixel(1, 1), [255, 0, 0, 255]);
    // The second call drew translated by the first, in red again.
    assert_eq!(s.pixel(5, 1), [255, 0, 0, 255]);
    assert_eq!(modelview_x(), 8.0);
}

// §5.4: GL_COMPILE_AND_EXECUTE executes as it records.
#[test]
fn compile_and_execute_does_both() {
    let s = Session::new(8, 8);
    pixel_projection(8, 8);
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    assert_eq!(get_int(GL_LIST_INDEX), 1);
    assert_eq!(get_int(GL_LIST_MODE), GL_COMPILE_AND_EXECUTE as i32);
    glTranslatef(1.0, 0.0, 0.0);
    glColor3f(0.0, 0.0, 1.0);
    rect(0.0, 0.0, 2.0, 2.0);
    glEndList();
    assert_eq!(get_int(GL_LIST_INDEX), 0);
    assert_eq!(get_int(GL_LIST_MODE), 0);
    assert_eq!(modelview_x(), 1.0);
    glFinish();
    assert_eq!(s.pixel(1, 1), [0, 0, 255, 255]);
    assert_eq!(s.pixel(0, 1), [0, 0, 0, 0]);
    glCallList(1);
    assert_eq!(modelview_x(), 2.0);
    glFinish();
    assert_eq!(s.pixel(3, 1), [0, 0, 255, 255]);
    expect_error(GL_NO_ERROR);
}

// §5.4: the errors of glNewList, glEndList, glGenLists, glDeleteLists.
#[test]
fn list_command_errors() {
    let _s = Session::new(4, 4);
    glNewList(0, GL_COMPILE);
    expect_error(GL_INVALID_VALUE);
    glNewList(1, GL_TEXTURE_2D);
    expect_error(GL_INVALID_ENUM);
    glEndList();
    expect_error(GL_INVALID_OPERATION);
    glNewList(1, GL_COMPILE);
    glNewList(2, GL_COMPILE);
    expect_error(GL_INVALID_OPERATION);
    assert_eq!(
        get_int(GL_LIST_INDEX),
        1,
        "the nested glNewList changed the list"
    );
    glEndList();
    expect_error(GL_NO_ERROR);
    glEndList();
    expect_error(GL_INVALID_OPERATION);
    assert_eq!(glGenLists(-1), 0);
    expect_error(GL_INVALID_VALUE);
    assert_eq!(glGenLists(0), 0);
    expect_error(GL_NO_ERROR);
    glDeleteLists(1, -1);
    expect_error(GL_INVALID_VALUE);
    // Inside glBegin/glEnd.
    glBegin(GL_TRIANGLES);
    glNewList(3, GL_COMPILE);
    glEnd();
    expect_error(GL_INVALID_OPERATION);
    assert_eq!(glIsList(3), GL_FALSE);
    // Calling an undefined list is no error.
    glCallList(12345);
    expect_error(GL_NO_ERROR);
    assert_eq!(get_int(GL_MAX_LIST_NESTING), 64);
}

// §5.4: a compiled command's errors are generated when it is executed,
// not when it is compiled.
#[test]
fn errors_of_compiled_commands_come_at_execution() {
    let _s = Session::new(4, 4);
    glNewList(1, GL_COMPILE);
    glEnable(0xDEAD);
    glEndList();
    expect_error(GL_NO_ERROR);
    glCallList(1);
    expect_error(GL_INVALID_ENUM);
    // glBegin compiled alone: executing glBegin twice is an error then.
    glNewList(2, GL_COMPILE);
    glBegin(GL_POINTS);
    glEndList();
    expect_error(GL_NO_ERROR);
    glCallList(2);
    expect_error(GL_NO_ERROR);
    glCallList(2);
    expect_error(GL_INVALID_OPERATION);
    glEnd();
    expect_error(GL_NO_ERROR);
}

// §5.4: glGenLists returns unused consecutive names and defines them as
// empty lists; glDeleteLists ignores unused names; glIsList.
#[test]
fn names_are_generated_and_deleted() {
    let _s = Session::new(4, 4);
    let a = glGenLists(3);
    assert_eq!(a, 1);
    assert!((a..a + 3).all(|n| glIsList(n) == GL_TRUE));
    glNewList(10, GL_COMPILE);
    glEndList();
    assert_eq!(glGenLists(7), 11, "4..=9 are too few");
    assert_eq!(glGenLists(6), 4, "4..=9 are free");
    assert_eq!(glGenLists(1), 18);
    glDeleteLists(2, 10);
    expect_error(GL_NO_ERROR);
    assert_eq!(glIsList(1), GL_TRUE);
    assert!((2..12).all(|n| glIsList(n) == GL_FALSE));
    assert_eq!(glIsList(12), GL_TRUE);
    assert_eq!(glIsList(0), GL_FALSE);
    glDeleteLists(u32::MAX - 1, i32::MAX);
    expect_error(GL_NO_ERROR);
}

// §5.4: commands that are not compiled execute immediately during
// compilation (glGenLists, glIsList, glDeleteLists, glPixelStore, client
// state, glGet, glFinish).
#[test]
fn immediate_commands_are_not_compiled() {
    let _s = Session::new(4, 4);
    glNewList(1, GL_COMPILE);
    let n = glGenLists(1);
    assert_eq!(glIsList(n), GL_TRUE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEndList();
    assert_eq!(get_int(GL_UNPACK_ALIGNMENT), 1);
    assert_eq!(glIsEnabled(GL_VERTEX_ARRAY), GL_TRUE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glDisableClientState(GL_VERTEX_ARRAY);
    glCallList(1);
    assert_eq!(
        get_int(GL_UNPACK_ALIGNMENT),
        4,
        "glPixelStorei was compiled"
    );
    assert_eq!(glIsEnabled(GL_VERTEX_ARRAY), GL_FALSE);
    expect_error(GL_NO_ERROR);
}

// §5.4: glCallList is compiled as a call: the list it names is the one
// defined when the call executes.
#[test]
fn nested_calls_resolve_at_execution() {
    let _s = Session::new(4, 4);
    glNewList(2, GL_COMPILE);
    glTranslatef(1.0, 0.0, 0.0);
    glEndList();
    glNewList(1, GL_COMPILE);
    glCallList(2);
    glCallList(2);
    glEndList();
    glCallList(1);
    assert_eq!(modelview_x(), 2.0);
    glNewList(2, GL_COMPILE);
    glTranslatef(10.0, 0.0, 0.0);
    glEndList();
    glLoadIdentity();
    glCallList(1);
    assert_eq!(modelview_x(), 20.0);
    expect_error(GL_NO_ERROR);
}

// §5.4: nesting is limited to GL_MAX_LIST_NESTING (64): a list calling
// itself executes 64 times, then the innermost call is ignored.
#[test]
fn recursion_stops_at_the_nesting_limit() {
    let _s = Session::new(4, 4);
    glNewList(7, GL_COMPILE);
    glTranslatef(1.0, 0.0, 0.0);
    glCallList(7);
    glEndList();
    glCallList(7);
    assert_eq!(modelview_x(), 64.0);
    expect_error(GL_NO_ERROR);
    // The depth starts at 0 again for the next call.
    glLoadIdentity();
    glCallList(7);
    assert_eq!(modelview_x(), 64.0);
    // Two lists calling each other: 64 in all.
    glNewList(8, GL_COMPILE);
    glTranslatef(1.0, 0.0, 0.0);
    glCallList(9);
    glEndList();
    glNewList(9, GL_COMPILE);
    glTranslatef(100.0, 0.0, 0.0);
    glCallList(8);
    glEndList();
    glLoadIdentity();
    glCallList(8);
    assert_eq!(modelview_x(), 32.0 * 101.0);
}

/// Defines lists `first .. first + n`, list k translating by k.
fn translating_lists(first: u32, n: u32) {
    for k in first..first + n {
        glNewList(k, GL_COMPILE);
        glTranslatef(k as f32, 0.0, 0.0);
        glEndList();
    }
}

/// The translation glCallLists(`n`, `ty`, `bytes`) makes from identity.
fn call_lists_x(n: i32, ty: GLenum, bytes: &[u8]) -> f32 {
    glLoadIdentity();
    // SAFETY: `bytes` holds the names.
    unsafe { glCallLists(n, ty, bytes.as_ptr().cast()) };
    modelview_x()
}

// §5.4, table 5.2: each type of glCallLists, offsets added to glListBase.
#[test]
fn call_lists_every_type_with_base() {
    let _s = Session::new(4, 4);
    translating_lists(1, 300);
    glListBase(10);
    assert_eq!(get_int(GL_LIST_BASE), 10);
    assert_eq!(call_lists_x(2, GL_BYTE, &[(-1i8) as u8, 5]), 9.0 + 15.0);
    assert_eq!(call_lists_x(2, GL_UNSIGNED_BYTE, &[200, 5]), 210.0 + 15.0);
    let short = [(-3i16).to_ne_bytes(), 7i16.to_ne_bytes()].concat();
    assert_eq!(call_lists_x(2, GL_SHORT, &short), 7.0 + 17.0);
    let ushort = [250u16.to_ne_bytes(), 1u16.to_ne_bytes()].concat();
    assert_eq!(call_lists_x(2, GL_UNSIGNED_SHORT, &ushort), 260.0 + 11.0);
    let int = [(-9i32).to_ne_bytes(), 100i32.to_ne_bytes()].concat();
    assert_eq!(call_lists_x(2, GL_INT, &int), 1.0 + 110.0);
    let uint = [3u32.to_ne_bytes(), 4u32.to_ne_bytes()].concat();
    assert_eq!(call_lists_x(2, GL_UNSIGNED_INT, &uint), 13.0 + 14.0);
    let float = [2.0f32.to_ne_bytes(), 20.0f32.to_ne_bytes()].concat();
    assert_eq!(call_lists_x(2, GL_FLOAT, &float), 12.0 + 30.0);
    // GL_n_BYTES: big-endian, whatever the machine.
    assert_eq!(call_lists_x(1, GL_2_BYTES, &[1, 4]), 270.0);
    assert_eq!(call_lists_x(1, GL_3_BYTES, &[0, 0, 200]), 210.0);
    assert_eq!(call_lists_x(1, GL_4_BYTES, &[0, 0, 1, 0]), 266.0);
    expect_error(GL_NO_ERROR);
    // Errors and NULL.
    assert_eq!(call_lists_x(-1, GL_BYTE, &[1]), 0.0);
    expect_error(GL_INVALID_VALUE);
    assert_eq!(call_lists_x(1, GL_DOUBLE, &[1; 8]), 0.0);
    expect_error(GL_INVALID_ENUM);
    // SAFETY: NULL is ignored.
    unsafe { glCallLists(3, GL_BYTE, std::ptr::null()) };
    expect_error(GL_NO_ERROR);
}

// §5.4: glCallLists and glListBase are compiled: the offsets are read when
// compiled, the base is the one in effect when the list executes.
#[test]
fn compiled_call_lists_take_the_base_at_execution() {
    let _s = Session::new(4, 4);
    translating_lists(1, 40);
    let mut names = [1u8, 2];
    glNewList(100, GL_COMPILE);
    // SAFETY: two names.
    unsafe { glCallLists(2, GL_UNSIGNED_BYTE, names.as_ptr().cast()) };
    glEndList();
    names = [30, 30];
    let _ = names;
    glListBase(20);
    glLoadIdentity();
    glCallList(100);
    assert_eq!(modelview_x(), 21.0 + 22.0);
    // A compiled glListBase changes the base when executed.
    glNewList(101, GL_COMPILE);
    glListBase(5);
    glEndList();
    assert_eq!(get_int(GL_LIST_BASE), 20);
    glCallList(101);
    assert_eq!(get_int(GL_LIST_BASE), 5);
}

// §5.4: glTexImage2D's pixels are unpacked with the unpack modes in effect
// when it is compiled, and later changes to the caller's memory do not
// reach the list.
#[test]
fn tex_image_is_unpacked_at_compile_time() {
    let _s = Session::new(4, 4);
    // A 2x2 RGB image in rows of 3 pixels (row length 3, alignment 1),
    // skipping the first pixel of each row.
    let mut img: Vec<u8> = (0..18).collect();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 3);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    glNewList(1, GL_COMPILE);
    // SAFETY: 18 bytes cover the image under these modes.
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGB as i32,
            2,
            2,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            img.as_ptr().cast(),
        )
    };
    glEndList();
    img.fill(255);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glCallList(1);
    expect_error(GL_NO_ERROR);
    assert_eq!(
        get_int(GL_UNPACK_ALIGNMENT),
        4,
        "the list left its unpack modes"
    );
    let mut out = [0u8; 12];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    // SAFETY: room for 2x2 RGB.
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        )
    };
    assert_eq!(out, [3, 4, 5, 6, 7, 8, 12, 13, 14, 15, 16, 17]);
}

// §5.4: vertex arrays are dereferenced when glDrawArrays, glDrawElements
// and glArrayElement are compiled.
#[test]
fn arrays_are_dereferenced_at_compile_time() {
    let s = Session::new(8, 8);
    pixel_projection(8, 8);
    let mut pos: [f32; 8] = [0.0, 0.0, 2.0, 0.0, 2.0, 8.0, 0.0, 8.0];
    let mut col: [u8; 12] = [255, 0, 0, 255, 0, 0, 255, 0, 0, 255, 0, 0];
    glVertexPointer(2, GL_FLOAT, 0, pos.as_ptr().cast());
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, col.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    let idx: [u8; 4] = [0, 1, 2, 3];
    glNewList(1, GL_COMPILE);
    // SAFETY: four elements in each array, four indices.
    unsafe {
        glDrawArrays(GL_QUADS, 0, 4);
        glTranslatef(2.0, 0.0, 0.0);
        glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, idx.as_ptr().cast());
        glTranslatef(2.0, 0.0, 0.0);
        glBegin(GL_QUADS);
        for i in 0..4 {
            glArrayElement(i);
        }
        glEnd();
    }
    glEndList();
    glFinish();
    assert_eq!(s.pixel(1, 1), [0, 0, 0, 0]);
    // The caller's arrays change, and are turned off: the list draws what
    // they held when it was compiled.
    pos = [0.0; 8];
    col = [0; 12];
    let _ = (pos, col);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(0.0, 1.0, 0.0);
    glCallList(1);
    glFinish();
    expect_error(GL_NO_ERROR);
    for x in [1, 3, 5] {
        assert_eq!(s.pixel(x, 4), [255, 0, 0, 255], "x = {x}");
    }
    assert_eq!(s.pixel(7, 4), [0, 0, 0, 0]);
    // glArrayElement made the last colour current.
    assert_eq!(current_color(), [1.0, 0.0, 0.0, 1.0]);
}

// §5.4: vector arguments are read when the command is issued.
#[test]
fn vector_arguments_are_copied_at_compile_time() {
    let s = Session::new(4, 4);
    pixel_projection(4, 4);
    let mut c = [0.0f32, 0.0, 1.0, 1.0];
    let mut m = [0.0f32; 16];
    m[0] = 1.0;
    m[5] = 1.0;
    m[10] = 1.0;
    m[15] = 1.0;
    m[12] = 3.0;
    glNewList(1, GL_COMPILE);
    // SAFETY: four floats, sixteen floats.
    unsafe {
        glColor4fv(c.as_ptr());
        glMultMatrixf(m.as_ptr());
    }
    rect(-3.0, 0.0, -2.0, 1.0);
    glEndList();
    c = [1.0; 4];
    m = [0.0; 16];
    let _ = (c, m);
    glCallList(1);
    glFinish();
    assert_eq!(modelview_x(), 3.0);
    assert_eq!(s.pixel(0, 0), [0, 0, 255, 255]);
    expect_error(GL_NO_ERROR);
}

// Bad input while compiling: NULL pointers are ignored (or define storage
// without data, for glTexImage2D) and absurd sizes are refused when the
// list executes, never read at compile time.
#[test]
fn bad_input_while_compiling() {
    let s = Session::new(4, 4);
    pixel_projection(4, 4);
    glNewList(1, GL_COMPILE);
    // SAFETY: NULL pointers, negative and absurd sizes: nothing is read.
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            2,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            std::ptr::null(),
        );
        glBitmap(8, 8, 0.0, 0.0, 1.0, 0.0, std::ptr::null());
        glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, std::ptr::null());
        glPolygonStipple(std::ptr::null());
        glLightfv(GL_LIGHT0, GL_DIFFUSE, std::ptr::null());
        glCallLists(4, GL_INT, std::ptr::null());
        glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, std::ptr::null());
    }
    glEndList();
    expect_error(GL_NO_ERROR);
    glCallList(1);
    glFinish();
    expect_error(GL_NO_ERROR);
    assert_eq!(s.pixel(1, 1), [0, 0, 0, 0]);
    let mut w = 0;
    // SAFETY: room for one value.
    unsafe { glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &mut w) };
    assert_eq!(w, 2, "glTexImage2D(NULL) defined the level when executed");
    let pixel = [255u8; 4];
    glNewList(2, GL_COMPILE);
    // SAFETY: a negative size reads nothing; a huge one with a 1x1 image
    // only is refused before any read (its bytes are not requested at
    // compile time because the size is invalid).
    unsafe {
        glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel.as_ptr().cast());
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            -5,
            1,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            pixel.as_ptr().cast(),
        );
    }
    glEndList();
    expect_error(GL_NO_ERROR);
    glCallList(2);
    expect_error(GL_INVALID_VALUE);
    // Huge name ranges.
    assert_eq!(glGenLists(i32::MAX), 0);
    expect_error(GL_OUT_OF_MEMORY);
    glDeleteLists(0, i32::MAX);
    expect_error(GL_NO_ERROR);
    glCallList(u32::MAX);
    expect_error(GL_NO_ERROR);
}

// §5.4: glEndList inside an executed glBegin is refused and the list stays
// open; glNewList with no context is harmless.
#[test]
fn end_list_inside_begin() {
    let _s = Session::new(4, 4);
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_POINTS);
    glEndList();
    expect_error(GL_INVALID_OPERATION);
    assert_eq!(get_int_in_begin_safe(), 1);
    glEnd();
    glEndList();
    expect_error(GL_NO_ERROR);
    assert_eq!(glIsList(1), GL_TRUE);
}

/// GL_LIST_INDEX, read after the open glBegin has ended.
fn get_int_in_begin_safe() -> i32 {
    glEnd();
    let v = get_int(GL_LIST_INDEX);
    glBegin(GL_POINTS);
    v
}

// §5.4: glRasterPos and glBitmap are compiled, the bitmap's bits unpacked
// (GL_UNPACK_LSB_FIRST included) when compiled; glLightfv, glFogfv and
// glTexEnvfv keep the values given then.
#[test]
fn pixels_and_parameters_are_kept_at_compile_time() {
    let s = Session::new(8, 8);
    pixel_projection(8, 8);
    let mut bits = [0b0000_0001u8, 0, 0, 0];
    glPixelStorei(GL_UNPACK_LSB_FIRST, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    let light = [0.5f32, 0.25, 0.125, 1.0];
    let fog = [0.0f32, 1.0, 0.0, 1.0];
    let env = [0.0f32, 0.0, 1.0, 1.0];
    glNewList(1, GL_COMPILE);
    glColor3f(1.0, 1.0, 0.0);
    glRasterPos2i(2, 3);
    // SAFETY: one byte per row, one row; four floats each.
    unsafe {
        glBitmap(8, 1, 0.0, 0.0, 0.0, 0.0, bits.as_ptr());
        glLightfv(GL_LIGHT1, GL_DIFFUSE, light.as_ptr());
        glFogfv(GL_FOG_COLOR, fog.as_ptr());
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env.as_ptr());
    }
    glEndList();
    bits[0] = 0xFF;
    let _ = bits;
    glPixelStorei(GL_UNPACK_LSB_FIRST, 0);
    glCallList(1);
    glFinish();
    expect_error(GL_NO_ERROR);
    // LSB first: bit 0 is the leftmost pixel, at x = 2.
    assert_eq!(s.pixel(2, 3), [255, 255, 0, 255]);
    assert_eq!(s.pixel(3, 3), [0, 0, 0, 0]);
    assert_eq!(s.pixel(2, 2), [0, 0, 0, 0]);
    let mut got = [0.0f32; 4];
    // SAFETY: room for four floats each.
    unsafe {
        glGetLightfv(GL_LIGHT1, GL_DIFFUSE, got.as_mut_ptr());
        assert_eq!(got, light);
        glGetFloatv(GL_FOG_COLOR, got.as_mut_ptr());
        assert_eq!(got, fog);
        glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, got.as_mut_ptr());
        assert_eq!(got, env);
    }
}
