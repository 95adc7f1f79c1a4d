//! The GL 1.0–1.3 commands of a single-buffered RGBA context with one
//! sample per pixel, through the C ABI: glDrawBuffer and glReadBuffer
//! (GL 1.5 §4.2.1, §4.3.2), the colour-index state (§2.7, §4.2.2, §4.2.3),
//! glSampleCoverage (§4.1.3), the compressed-texture commands (§3.8.3,
//! §6.1.4) and the transposed matrices (§2.11.2).

mod ffi_common;
use ffi_common::*;
use parvo_gl::ffi::color_buffers::*;
use parvo_gl::ffi::color_index::*;
use parvo_gl::ffi::compressed::*;
use parvo_gl::ffi::multisample::*;
use std::ptr;

fn get_i(pname: GLenum) -> [GLint; 16] {
    let mut v = [-7; 16];
    // SAFETY: room for 16 values, more than any of these queries writes.
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    v
}

fn get_f(pname: GLenum) -> [GLfloat; 16] {
    let mut v = [-7.0; 16];
    // SAFETY: as get_i.
    unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
    v
}

// §4.2.1, §4.3.2, table 6.20: a single-buffered mono context starts on
// GL_FRONT for both, has no back, right or auxiliary buffers.
#[test]
fn draw_and_read_buffers_name_only_the_front_left_buffer() {
    let _s = Session::new(4, 4);
    assert_eq!(get_i(GL_DRAW_BUFFER)[0], GL_FRONT as GLint);
    assert_eq!(get_i(GL_READ_BUFFER)[0], GL_FRONT as GLint);
    assert_eq!(get_i(GL_AUX_BUFFERS)[0], 0);
    assert_eq!(get_i(GL_STEREO)[0], 0);
    assert_eq!(get_i(GL_DOUBLEBUFFER)[0], 0);
    for ok in [GL_NONE, GL_FRONT_LEFT, GL_FRONT, GL_LEFT, GL_FRONT_AND_BACK] {
        glDrawBuffer(ok);
        expect_error(GL_NO_ERROR);
        assert_eq!(get_i(GL_DRAW_BUFFER)[0], ok as GLint);
    }
    for missing in [
        GL_BACK,
        GL_BACK_LEFT,
        GL_BACK_RIGHT,
        GL_RIGHT,
        GL_FRONT_RIGHT,
        GL_AUX0,
        GL_AUX3,
    ] {
        glDrawBuffer(missing);
        expect_error(GL_INVALID_OPERATION);
        glReadBuffer(missing);
        expect_error(GL_INVALID_OPERATION);
    }
    // The failed calls changed nothing.
    assert_eq!(get_i(GL_DRAW_BUFFER)[0], GL_FRONT_AND_BACK as GLint);
    for bad in [0x1234, GL_TEXTURE_2D] {
        glDrawBuffer(bad);
        expect_error(GL_INVALID_ENUM);
    }
    // GL 1.5 lists neither GL_NONE nor GL_FRONT_AND_BACK as a read source.
    for bad in [GL_NONE, GL_FRONT_AND_BACK, 0x1234] {
        glReadBuffer(bad);
        expect_error(GL_INVALID_ENUM);
    }
    glReadBuffer(GL_FRONT_LEFT);
    expect_error(GL_NO_ERROR);
    assert_eq!(get_i(GL_READ_BUFFER)[0], GL_FRONT_LEFT as GLint);
    glBegin(GL_TRIANGLES);
    glDrawBuffer(GL_FRONT);
    glEnd();
    expect_error(GL_INVALID_OPERATION);
}

// §4.2.1: with GL_NONE no colour buffer is written — neither by glClear
// nor by a draw — while the depth buffer still is.
#[test]
fn draw_buffer_none_writes_no_colour_but_depth() {
    let s = Session::new(8, 8);
    pixel_projection(8, 8);
    glClearColor(0.0, 0.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawBuffer(GL_NONE);
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.0, 1.0, 0.0);
    // A near quad over the left half: depth only.
    glBegin(GL_QUADS);
    glVertex3f(0.0, 0.0, 0.5);
    glVertex3f(4.0, 0.0, 0.5);
    glVertex3f(4.0, 8.0, 0.5);
    glVertex3f(0.0, 8.0, 0.5);
    glEnd();
    glFinish();
    assert_eq!(s.pixel(2, 2), [0, 0, 255, 255]);
    // Back on GL_FRONT, a farther quad over everything shows only where
    // the invisible one left no depth.
    glDrawBuffer(GL_FRONT);
    glColor3f(1.0, 1.0, 0.0);
    glBegin(GL_QUADS);
    glVertex3f(0.0, 0.0, 0.0);
    glVertex3f(8.0, 0.0, 0.0);
    glVertex3f(8.0, 8.0, 0.0);
    glVertex3f(0.0, 8.0, 0.0);
    glEnd();
    glFinish();
    expect_error(GL_NO_ERROR);
    // glOrtho(…, −1, 1) puts eye z = 0.5 at depth 0.25, nearer than the
    // second quad's 0.5: the invisible quad's depth hides it on the left.
    assert_eq!(s.pixel(2, 2), [0, 0, 255, 255]);
    assert_eq!(s.pixel(6, 2), [255, 255, 0, 255]);
}

// §2.7, §4.2.2, §4.2.3, table 6.5, 6.20: the colour-index state is kept in
// an RGBA context (and changes no pixel).
#[test]
fn colour_index_state_is_kept() {
    let s = Session::new(4, 4);
    assert_eq!(get_f(GL_CURRENT_INDEX)[0], 1.0);
    assert_eq!(get_f(GL_INDEX_CLEAR_VALUE)[0], 0.0);
    // All ones, as a bit pattern.
    assert_eq!(get_i(GL_INDEX_WRITEMASK)[0], -1);
    assert_eq!(get_i(GL_INDEX_MODE)[0], 0);
    assert_eq!(get_i(GL_INDEX_BITS)[0], 0);
    // glIndex is allowed between glBegin and glEnd.
    glBegin(GL_POINTS);
    glIndexi(5);
    glEnd();
    expect_error(GL_NO_ERROR);
    assert_eq!(get_f(GL_CURRENT_INDEX)[0], 5.0);
    glIndexd(2.5);
    assert_eq!(get_f(GL_CURRENT_INDEX)[0], 2.5);
    let v = [7u8];
    // SAFETY: one value; NULL is ignored.
    unsafe {
        glIndexubv(v.as_ptr());
        glIndexfv(ptr::null());
    }
    assert_eq!(get_f(GL_CURRENT_INDEX)[0], 7.0);
    glIndexMask(0x0F);
    glClearIndex(3.0);
    assert_eq!(get_i(GL_INDEX_WRITEMASK)[0], 0x0F);
    assert_eq!(get_f(GL_INDEX_CLEAR_VALUE)[0], 3.0);
    glClearColor(0.0, 1.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    assert_eq!(s.pixel(1, 1), [0, 255, 0, 255]);
    expect_error(GL_NO_ERROR);
}

// §2.8: glIndexPointer's errors and state; GL_INDEX_ARRAY is a client
// state.
#[test]
fn index_array_state() {
    let _s = Session::new(4, 4);
    assert_eq!(get_i(GL_INDEX_ARRAY_TYPE)[0], GL_FLOAT as GLint);
    let data = [0i16; 8];
    glIndexPointer(GL_SHORT, 4, data.as_ptr().cast());
    expect_error(GL_NO_ERROR);
    assert_eq!(get_i(GL_INDEX_ARRAY_TYPE)[0], GL_SHORT as GLint);
    assert_eq!(get_i(GL_INDEX_ARRAY_STRIDE)[0], 4);
    glIndexPointer(GL_UNSIGNED_SHORT, 0, ptr::null());
    expect_error(GL_INVALID_ENUM);
    glIndexPointer(GL_INT, -1, ptr::null());
    expect_error(GL_INVALID_VALUE);
    assert_eq!(get_i(GL_INDEX_ARRAY_TYPE)[0], GL_SHORT as GLint);
    assert_eq!(glIsEnabled(GL_INDEX_ARRAY), 0);
    glEnableClientState(GL_INDEX_ARRAY);
    assert_eq!(glIsEnabled(GL_INDEX_ARRAY), 1);
    glDisableClientState(GL_INDEX_ARRAY);
    assert_eq!(glIsEnabled(GL_INDEX_ARRAY), 0);
    expect_error(GL_NO_ERROR);
}

// §3.2.1, §4.1.3, table 6.17: no multisample buffer, GL_MULTISAMPLE on by
// default, the coverage value clamped.
#[test]
fn multisample_state_without_sample_buffers() {
    let _s = Session::new(4, 4);
    assert_eq!(get_i(GL_SAMPLE_BUFFERS)[0], 0);
    assert_eq!(get_i(GL_SAMPLES)[0], 0);
    assert_eq!(glIsEnabled(GL_MULTISAMPLE), 1);
    for cap in [
        GL_SAMPLE_ALPHA_TO_COVERAGE,
        GL_SAMPLE_ALPHA_TO_ONE,
        GL_SAMPLE_COVERAGE,
    ] {
        assert_eq!(glIsEnabled(cap), 0);
        glEnable(cap);
        assert_eq!(glIsEnabled(cap), 1);
    }
    assert_eq!(get_f(GL_SAMPLE_COVERAGE_VALUE)[0], 1.0);
    assert_eq!(get_i(GL_SAMPLE_COVERAGE_INVERT)[0], 0);
    glSampleCoverage(0.25, 1);
    assert_eq!(get_f(GL_SAMPLE_COVERAGE_VALUE)[0], 0.25);
    assert_eq!(get_i(GL_SAMPLE_COVERAGE_INVERT)[0], 1);
    glSampleCoverageARB(2.0, 0);
    assert_eq!(get_f(GL_SAMPLE_COVERAGE_VALUE)[0], 1.0);
    glSampleCoverage(f32::NAN, 0);
    assert_eq!(get_f(GL_SAMPLE_COVERAGE_VALUE)[0], 0.0);
    expect_error(GL_NO_ERROR);
}

// §3.8.3, §6.1.4: no specific compressed format exists, so every
// compressed upload names an unsupported one, and no level is compressed.
#[test]
fn compressed_textures_name_no_supported_format() {
    let _s = Session::new(4, 4);
    assert_eq!(get_i(GL_NUM_COMPRESSED_TEXTURE_FORMATS)[0], 0);
    // GL_COMPRESSED_TEXTURE_FORMATS writes nothing.
    assert_eq!(get_i(GL_COMPRESSED_TEXTURE_FORMATS)[0], -7);
    const DXT1: GLenum = 0x83F1; // GL_COMPRESSED_RGB_S3TC_DXT1_EXT
    let data = [0u8; 8];
    let p = data.as_ptr().cast();
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1, 4, 4, 0, 8, p);
    expect_error(GL_INVALID_ENUM);
    glCompressedTexImage1D(GL_TEXTURE_1D, 0, DXT1, 4, 0, 8, p);
    expect_error(GL_INVALID_ENUM);
    glCompressedTexImage3DARB(GL_TEXTURE_3D, 0, DXT1, 4, 4, 1, 0, 8, p);
    expect_error(GL_INVALID_ENUM);
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, DXT1, 8, p);
    expect_error(GL_INVALID_ENUM);
    // Inside glBegin, the command is refused first.
    glBegin(GL_POINTS);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1, 4, 4, 0, 8, p);
    glEnd();
    expect_error(GL_INVALID_OPERATION);
    // A level that exists is not compressed; a level that cannot exist is
    // a bad value; a target that has no image is a bad enum.
    let texel = [255u8; 4];
    // SAFETY: one RGBA texel.
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as GLint,
            1,
            1,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            texel.as_ptr().cast(),
        )
    };
    expect_error(GL_NO_ERROR);
    // §3.8.1: a generic compressed internal format is taken, and stored
    // uncompressed (GL_TEXTURE_COMPRESSED stays false).
    // SAFETY: one RGBA texel.
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            1,
            GL_COMPRESSED_RGBA as GLint,
            1,
            1,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            texel.as_ptr().cast(),
        )
    };
    expect_error(GL_NO_ERROR);
    let mut compressed = -7;
    // SAFETY: one value.
    unsafe { glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_COMPRESSED, &mut compressed) };
    assert_eq!(compressed, 0);
    glHint(GL_TEXTURE_COMPRESSION_HINT, GL_NICEST);
    expect_error(GL_NO_ERROR);
    let mut out = [9u8; 16];
    glGetCompressedTexImage(GL_TEXTURE_2D, 0, out.as_mut_ptr().cast());
    expect_error(GL_INVALID_OPERATION);
    glGetCompressedTexImage(GL_TEXTURE_2D, -1, out.as_mut_ptr().cast());
    expect_error(GL_INVALID_VALUE);
    glGetCompressedTexImageARB(GL_TEXTURE_CUBE_MAP, 0, out.as_mut_ptr().cast());
    expect_error(GL_INVALID_ENUM);
    assert_eq!(out, [9; 16]);
}

// §2.11.2: glLoadTransposeMatrix(m) is glLoadMatrix(mᵀ), glMultTranspose
// likewise, and GL_TRANSPOSE_*_MATRIX are the matrices transposed.
#[test]
fn transposed_matrices() {
    let _s = Session::new(4, 4);
    let rows: [f32; 16] = [
        1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0, 16.0,
    ];
    let mut cols = [0.0f32; 16];
    for r in 0..4 {
        for c in 0..4 {
            cols[c * 4 + r] = rows[r * 4 + c];
        }
    }
    glMatrixMode(GL_MODELVIEW);
    // SAFETY: 16 values each.
    unsafe { glLoadTransposeMatrixf(rows.as_ptr()) };
    assert_eq!(&get_f(GL_MODELVIEW_MATRIX)[..], &cols[..]);
    assert_eq!(&get_f(GL_TRANSPOSE_MODELVIEW_MATRIX)[..], &rows[..]);
    // Multiplying by the transposed identity-times-two doubles it.
    let two: [f64; 16] = [
        2.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 2.0,
    ];
    // SAFETY: 16 values.
    unsafe { glMultTransposeMatrixd(two.as_ptr()) };
    let doubled: Vec<f32> = cols.iter().map(|v| v * 2.0).collect();
    assert_eq!(&get_f(GL_MODELVIEW_MATRIX)[..], &doubled[..]);
    glMatrixMode(GL_PROJECTION);
    // SAFETY: 16 values; NULL is ignored.
    unsafe {
        glLoadTransposeMatrixdARB(two.as_ptr());
        glMultTransposeMatrixfARB(ptr::null());
    }
    assert_eq!(get_f(GL_TRANSPOSE_PROJECTION_MATRIX)[5], 2.0);
    assert_eq!(get_f(GL_TRANSPOSE_TEXTURE_MATRIX)[0], 1.0);
    expect_error(GL_NO_ERROR);
}

// GL 1.5 §5.4 and table 6.5: these commands are compiled into display
// lists, and their state is in the attribute groups the tables name.
#[test]
fn compiled_into_lists_and_kept_by_the_attribute_stack() {
    use parvo_gl::ffi::attrib::{glPopAttrib, glPushAttrib};
    use parvo_gl::ffi::lists::{glCallList, glEndList, glGenLists, glNewList};
    use parvo_gl::ffi::queries::{glBeginQuery, glEndQuery, glGetQueryObjectuiv};
    let _s = Session::new(8, 8);
    pixel_projection(8, 8);
    let list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawBuffer(GL_NONE);
    glIndexi(9);
    glSampleCoverage(0.5, 1);
    glBeginQuery(GL_SAMPLES_PASSED, 3);
    rect(0.0, 0.0, 4.0, 2.0);
    glEndQuery(GL_SAMPLES_PASSED);
    glEndList();
    expect_error(GL_NO_ERROR);
    // Only recorded.
    assert_eq!(get_i(GL_DRAW_BUFFER)[0], GL_FRONT as GLint);
    assert_eq!(get_f(GL_CURRENT_INDEX)[0], 1.0);
    assert_eq!(get_f(GL_SAMPLE_COVERAGE_VALUE)[0], 1.0);
    glPushAttrib(GL_COLOR_BUFFER_BIT | GL_CURRENT_BIT | GL_MULTISAMPLE_BIT);
    glCallList(list);
    expect_error(GL_NO_ERROR);
    assert_eq!(get_i(GL_DRAW_BUFFER)[0], GL_NONE as GLint);
    assert_eq!(get_f(GL_CURRENT_INDEX)[0], 9.0);
    assert_eq!(get_f(GL_SAMPLE_COVERAGE_VALUE)[0], 0.5);
    let mut passed = 0;
    // SAFETY: one value.
    unsafe { glGetQueryObjectuiv(3, GL_QUERY_RESULT, &mut passed) };
    assert_eq!(passed, 8);
    glPopAttrib();
    assert_eq!(get_i(GL_DRAW_BUFFER)[0], GL_FRONT as GLint);
    assert_eq!(get_f(GL_CURRENT_INDEX)[0], 1.0);
    assert_eq!(get_f(GL_SAMPLE_COVERAGE_VALUE)[0], 1.0);
    expect_error(GL_NO_ERROR);
}
