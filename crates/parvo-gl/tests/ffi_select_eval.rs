//! Evaluators, selection, feedback and texture residency through the C
//! ABI (GL 1.5 §5.1–5.3, §3.8.12, GLU 1.3 §4.2): the caller's buffers
//! filled by glRenderMode and nothing past their sizes, NULL pointers,
//! glGet / glIsEnabled state, glGetMap in every type, and the GL errors.

mod ffi_common;
use ffi_common::*;
use parvo_gl::ffi::eval::*;
use parvo_gl::ffi::residency::*;
use parvo_gl::ffi::select::*;
use std::ptr;

fn get_i(pname: GLenum, n: usize) -> Vec<i32> {
    let mut v = vec![-7; 16];
    // SAFETY: room for 16 values.
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    assert_eq!(glGetError(), GL_NO_ERROR, "{pname:#x}");
    v.truncate(n);
    v
}

/// GL 1.5 §5.2–5.3: glRenderMode copies into the caller's buffer, never
/// past the size given; a NULL buffer of non-zero size is refused.
#[test]
fn caller_buffers_are_filled_within_their_sizes() {
    let _s = Session::new(16, 16);
    let mut fb = [-1.0f32; 8];
    // SAFETY: 8 floats, of which the size given is 4.
    unsafe { glFeedbackBuffer(4, GL_2D, fb.as_mut_ptr()) };
    assert_eq!(get_i(GL_FEEDBACK_BUFFER_SIZE, 1), [4]);
    assert_eq!(get_i(GL_FEEDBACK_BUFFER_TYPE, 1), [GL_2D as i32]);
    assert_eq!(glRenderMode(GL_FEEDBACK), 0);
    assert_eq!(get_i(GL_RENDER_MODE, 1), [GL_FEEDBACK as i32]);
    glBegin(GL_POINTS);
    glVertex2f(0.0, 0.0);
    glVertex2f(0.5, 0.5);
    glEnd();
    assert_eq!(glRenderMode(GL_RENDER), -1);
    assert_eq!(
        fb,
        [
            GL_POINT_TOKEN as f32,
            8.0,
            8.0,
            GL_POINT_TOKEN as f32,
            -1.0,
            -1.0,
            -1.0,
            -1.0
        ]
    );

    let mut sel = [0xAAAA_AAAAu32; 8];
    // SAFETY: 8 values, of which the size given is 6.
    unsafe { glSelectBuffer(6, sel.as_mut_ptr()) };
    assert_eq!(get_i(GL_SELECTION_BUFFER_SIZE, 1), [6]);
    assert_eq!(glRenderMode(GL_SELECT), 0);
    glInitNames();
    glPushName(5);
    glPushName(6);
    assert_eq!(get_i(GL_NAME_STACK_DEPTH, 1), [2]);
    assert_eq!(get_i(GL_MAX_NAME_STACK_DEPTH, 1), [64]);
    glBegin(GL_POINTS);
    glVertex3f(0.0, 0.0, -1.0);
    glEnd();
    assert_eq!(glRenderMode(GL_RENDER), 1);
    assert_eq!(&sel[..5], &[2, 0, 0, 5, 6]);
    assert_eq!(&sel[5..], &[0xAAAA_AAAA; 3]);
    assert_eq!(get_i(GL_NAME_STACK_DEPTH, 1), [0]);

    // SAFETY: NULL with a non-zero size is refused before any use.
    unsafe { glSelectBuffer(4, ptr::null_mut()) };
    expect_error(GL_INVALID_VALUE);
    // SAFETY: as above.
    unsafe { glFeedbackBuffer(4, GL_3D, ptr::null_mut()) };
    expect_error(GL_INVALID_VALUE);
    // SAFETY: a NULL buffer of size 0 is never written.
    unsafe { glFeedbackBuffer(0, GL_3D, ptr::null_mut()) };
    expect_error(GL_NO_ERROR);
    // SAFETY: as above.
    unsafe { glSelectBuffer(-1, sel.as_mut_ptr()) };
    expect_error(GL_INVALID_VALUE);
    assert_eq!(glRenderMode(GL_FEEDBACK), 0);
    assert_eq!(glRenderMode(GL_RENDER), 0);
    assert_eq!(glRenderMode(0), 0);
    expect_error(GL_INVALID_ENUM);
}

/// GL 1.5 §5.2: the name stack's errors in selection mode only.
#[test]
fn name_stack_errors() {
    let _s = Session::new(4, 4);
    glPopName();
    expect_error(GL_NO_ERROR);
    let mut sel = [0u32; 4];
    // SAFETY: 4 values.
    unsafe { glSelectBuffer(4, sel.as_mut_ptr()) };
    glRenderMode(GL_SELECT);
    glPopName();
    expect_error(GL_STACK_UNDERFLOW);
    glLoadName(3);
    expect_error(GL_INVALID_OPERATION);
    for k in 0..64 {
        glPushName(k);
    }
    expect_error(GL_NO_ERROR);
    glPushName(64);
    expect_error(GL_STACK_OVERFLOW);
    glBegin(GL_POINTS);
    glInitNames();
    expect_error(GL_INVALID_OPERATION);
    glRenderMode(GL_RENDER);
    expect_error(GL_INVALID_OPERATION);
    glPassThrough(1.0);
    expect_error(GL_INVALID_OPERATION);
    glEnd();
    assert_eq!(get_i(GL_RENDER_MODE, 1), [GL_SELECT as i32]);
    glRenderMode(GL_RENDER);
}

/// GL 1.5 §5.1, §6.1.8: glMap1d's doubles kept as floats, glGetMap in
/// three types (integers rounded), enables, grid state, and the errors
/// (NULL points, bad targets and queries, orders, strides).
#[test]
fn maps_through_the_c_abi() {
    let _s = Session::new(4, 4);
    assert_eq!(get_i(GL_MAX_EVAL_ORDER, 1), [30]);
    let pts = [0.25f64, 1.5, 2.75, 0.0, -1.6, 3.0, 9.0];
    // SAFETY: 2 points of 3 at stride 4: 7 doubles.
    unsafe { glMap1d(GL_MAP1_VERTEX_3, 0.5, 2.0, 4, 2, pts.as_ptr()) };
    expect_error(GL_NO_ERROR);
    let mut f = [0.0f32; 8];
    let mut d = [0.0f64; 8];
    let mut i = [0i32; 8];
    // SAFETY: room for 6 values each.
    unsafe {
        glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, f.as_mut_ptr());
        glGetMapdv(GL_MAP1_VERTEX_3, GL_DOMAIN, d.as_mut_ptr());
        glGetMapiv(GL_MAP1_VERTEX_3, GL_COEFF, i.as_mut_ptr());
    }
    assert_eq!(&f[..6], &[0.25, 1.5, 2.75, -1.6, 3.0, 9.0]);
    assert_eq!(&d[..2], &[0.5, 2.0]);
    assert_eq!(&i[..6], &[0, 2, 3, -2, 3, 9]);
    // SAFETY: room for 2 values.
    unsafe { glGetMapiv(GL_MAP2_COLOR_4, GL_ORDER, i.as_mut_ptr()) };
    assert_eq!(&i[..2], &[1, 1]);
    // glMap2f with u along the inner index (ustride 3) and v along the
    // outer (vstride 6): glGetMap returns them with v fastest.
    let grid: Vec<f32> = (0..12).map(|k| k as f32).collect();
    // SAFETY: 2 x 2 points of 3 at strides 3 and 6: 12 floats.
    unsafe {
        glMap2f(
            GL_MAP2_NORMAL,
            0.0,
            1.0,
            3,
            2,
            0.0,
            1.0,
            6,
            2,
            grid.as_ptr(),
        )
    };
    let mut c = [0.0f32; 12];
    // SAFETY: room for 12 values.
    unsafe { glGetMapfv(GL_MAP2_NORMAL, GL_COEFF, c.as_mut_ptr()) };
    assert_eq!(
        c,
        [0.0, 1.0, 2.0, 6.0, 7.0, 8.0, 3.0, 4.0, 5.0, 9.0, 10.0, 11.0]
    );
    // A huge stride is valid: only the points themselves are read (here
    // the one point of an order-1 map).
    // SAFETY: the single point is 3 readable floats.
    unsafe { glMap1f(GL_MAP1_NORMAL, 0.0, 1.0, 1 << 30, 1, grid.as_ptr().add(3)) };
    expect_error(GL_NO_ERROR);
    // SAFETY: room for 3 values.
    unsafe { glGetMapfv(GL_MAP1_NORMAL, GL_COEFF, c.as_mut_ptr()) };
    assert_eq!(&c[..3], &[3.0, 4.0, 5.0]);
    // SAFETY: NULL points are refused before any read.
    unsafe { glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2, ptr::null()) };
    expect_error(GL_INVALID_VALUE);
    // SAFETY: the order is refused before any read.
    unsafe { glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 31, ptr::null()) };
    expect_error(GL_INVALID_VALUE);
    // SAFETY: the negative stride is refused before any read.
    unsafe {
        glMap2f(
            GL_MAP2_VERTEX_3,
            0.0,
            1.0,
            -3,
            2,
            0.0,
            1.0,
            6,
            2,
            f.as_ptr(),
        )
    };
    expect_error(GL_INVALID_VALUE);
    // SAFETY: the target is refused before any read.
    unsafe { glMap1f(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 1, f.as_ptr()) };
    expect_error(GL_INVALID_ENUM);
    // SAFETY: the query is refused before any write.
    unsafe { glGetMapfv(GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_3, f.as_mut_ptr()) };
    expect_error(GL_INVALID_ENUM);
    // SAFETY: as above.
    unsafe { glGetMapfv(GL_TEXTURE_2D, GL_ORDER, f.as_mut_ptr()) };
    expect_error(GL_INVALID_ENUM);
    glEnable(GL_MAP2_TEXTURE_COORD_3);
    glEnable(GL_AUTO_NORMAL);
    assert_eq!(glIsEnabled(GL_MAP2_TEXTURE_COORD_3), GL_TRUE);
    assert_eq!(glIsEnabled(GL_MAP1_TEXTURE_COORD_3), GL_FALSE);
    assert_eq!(glIsEnabled(GL_AUTO_NORMAL), GL_TRUE);
    glMapGrid2d(3, 0.0, 1.0, 5, -1.0, 2.0);
    assert_eq!(get_i(GL_MAP2_GRID_SEGMENTS, 2), [3, 5]);
    let mut g = [0.0f32; 4];
    // SAFETY: room for 4 values.
    unsafe { glGetFloatv(GL_MAP2_GRID_DOMAIN, g.as_mut_ptr()) };
    assert_eq!(g, [0.0, 1.0, -1.0, 2.0]);
    glMapGrid1f(-1, 0.0, 1.0);
    expect_error(GL_INVALID_VALUE);
    assert_eq!(get_i(GL_MAP1_GRID_SEGMENTS, 1), [1]);
    glEvalMesh2(GL_TRIANGLES, 0, 1, 0, 1);
    expect_error(GL_INVALID_ENUM);
    glEvalMesh1(GL_FILL, 0, 1);
    expect_error(GL_INVALID_ENUM);
    // SAFETY: NULL vectors are ignored.
    unsafe {
        glEvalCoord1fv(ptr::null());
        glEvalCoord2dv(ptr::null());
    }
    expect_error(GL_NO_ERROR);
}

/// GL 1.5 §3.8.12: priorities clamped and kept per texture (and through
/// GL_TEXTURE_PRIORITY); every texture resident; zero or unknown names
/// GL_INVALID_VALUE.
#[test]
fn priorities_and_residency() {
    let _s = Session::new(4, 4);
    let mut names = [0u32; 2];
    // SAFETY: room for two names.
    unsafe { glGenTextures(2, names.as_mut_ptr()) };
    glBindTexture(GL_TEXTURE_2D, names[1]);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    let prios = [2.0f32, 0.25];
    // SAFETY: two names and two priorities.
    unsafe { glPrioritizeTextures(2, names.as_ptr(), prios.as_ptr()) };
    expect_error(GL_NO_ERROR);
    let mut p = 0.0f32;
    // SAFETY: one value.
    unsafe { glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, &mut p) };
    assert_eq!(p, 1.0);
    glBindTexture(GL_TEXTURE_2D, names[1]);
    // SAFETY: one value.
    unsafe { glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, &mut p) };
    assert_eq!(p, 0.25);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, -3.0);
    // SAFETY: one value.
    unsafe { glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, &mut p) };
    assert_eq!(p, 0.0);
    let mut res = [7u8; 2];
    // SAFETY: two names, room for two flags.
    let all = unsafe { glAreTexturesResident(2, names.as_ptr(), res.as_mut_ptr()) };
    assert_eq!(all, GL_TRUE);
    assert_eq!(res, [7, 7]);
    let bad = [names[0], 0];
    // SAFETY: as above.
    let all = unsafe { glAreTexturesResident(2, bad.as_ptr(), res.as_mut_ptr()) };
    assert_eq!(all, GL_FALSE);
    expect_error(GL_INVALID_VALUE);
    // SAFETY: n < 0 is refused before any read.
    unsafe { glPrioritizeTextures(-1, names.as_ptr(), prios.as_ptr()) };
    expect_error(GL_INVALID_VALUE);
}

/// GLU 1.3 §4.2: gluPickMatrix maps the picking region to the view
/// volume: with a 100 x 100 viewport, the 10 x 10 region at (30, 70)
/// becomes [−1, 1]² (scale 10, translation (4, −4)).
#[test]
fn pick_matrix() {
    let _s = Session::new(4, 4);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    let mut vp = [0, 0, 100, 100];
    // SAFETY: four integers.
    unsafe { gluPickMatrix(30.0, 70.0, 10.0, 10.0, vp.as_mut_ptr()) };
    let mut m = [0.0f32; 16];
    // SAFETY: room for 16 values.
    unsafe { glGetFloatv(GL_PROJECTION_MATRIX, m.as_mut_ptr()) };
    assert_eq!(
        m,
        [10.0, 0.0, 0.0, 0.0, 0.0, 10.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 4.0, -4.0, 0.0, 1.0]
    );
    // A non-positive region and NULL change nothing.
    // SAFETY: as above; NULL is ignored.
    unsafe {
        gluPickMatrix(30.0, 70.0, 0.0, 10.0, vp.as_mut_ptr());
        gluPickMatrix(30.0, 70.0, 10.0, 10.0, ptr::null_mut());
        glGetFloatv(GL_PROJECTION_MATRIX, m.as_mut_ptr());
    }
    assert_eq!(m[0], 10.0);
}
