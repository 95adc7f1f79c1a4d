//! Occlusion queries through the C ABI (GL 1.5 §4.1.6, §6.1.12): the
//! samples-passed count of exact pixel rectangles, with colour writes off
//! as an occlusion pass draws, the query objects' lifetime and every error
//! the section lists.

mod ffi_common;
use ffi_common::*;
use parvo_gl::ffi::queries::*;

fn result(id: GLuint) -> (GLuint, GLint, GLint) {
    let (mut u, mut i, mut avail) = (7u32, -7, -7);
    // SAFETY: one value each.
    unsafe {
        glGetQueryObjectuiv(id, GL_QUERY_RESULT, &mut u);
        glGetQueryObjectiv(id, GL_QUERY_RESULT, &mut i);
        glGetQueryObjectiv(id, GL_QUERY_RESULT_AVAILABLE, &mut avail);
    }
    (u, i, avail)
}

fn current() -> GLint {
    let mut v = -7;
    // SAFETY: one value.
    unsafe { glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &mut v) };
    v
}

fn rect_at(x0: f32, y0: f32, x1: f32, y1: f32, z: f32) {
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

#[test]
fn samples_passed_counts_the_fragments_that_pass_the_depth_test() {
    let _s = Session::new(64, 64);
    pixel_projection(64, 64);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    let mut ids = [0u32; 3];
    // SAFETY: room for three names.
    unsafe { glGenQueries(3, ids.as_mut_ptr()) };
    assert!(ids.iter().all(|&i| i != 0) && ids[0] != ids[1] && ids[1] != ids[2]);
    // GL 1.5 §4.1.6: a generated name is not a query object until its
    // first glBeginQuery.
    assert_eq!(glIsQuery(ids[0]), 0);

    // An occluder: 30 x 20 pixels, near (eye z 0.5 is depth 0.25).
    glBeginQuery(GL_SAMPLES_PASSED, ids[0]);
    assert_eq!(current(), ids[0] as GLint);
    rect_at(10.0, 10.0, 40.0, 30.0, 0.5);
    glEndQuery(GL_SAMPLES_PASSED);
    assert_eq!(current(), 0);
    assert_eq!(glIsQuery(ids[0]), 1);
    assert_eq!(result(ids[0]), (600, 600, 1));

    // A far 40 x 40 square behind it, drawn as an occlusion test draws it
    // (no colour, no depth writes): 1600 − 600 samples pass.
    glColorMask(0, 0, 0, 0);
    glDepthMask(0);
    glBeginQuery(GL_SAMPLES_PASSED, ids[1]);
    rect_at(5.0, 5.0, 45.0, 45.0, -0.5);
    glEndQuery(GL_SAMPLES_PASSED);
    assert_eq!(result(ids[1]).0, 1000);

    // Entirely hidden: 0.
    glBeginQuery(GL_SAMPLES_PASSED, ids[2]);
    rect_at(12.0, 12.0, 20.0, 20.0, -0.5);
    glEndQuery(GL_SAMPLES_PASSED);
    assert_eq!(result(ids[2]).0, 0);

    // Points count too (the same per-fragment path).
    glBeginQuery(GL_SAMPLES_PASSED, ids[2]);
    glBegin(GL_POINTS);
    for i in 0..5 {
        glVertex3f(50.5 + i as f32, 50.5, 0.0);
    }
    glEnd();
    glEndQuery(GL_SAMPLES_PASSED);
    assert_eq!(result(ids[2]).0, 5);
    // Nothing outside a query is counted into the next one.
    rect_at(0.0, 0.0, 64.0, 64.0, 0.9);
    glBeginQuery(GL_SAMPLES_PASSED, ids[2]);
    glEndQuery(GL_SAMPLES_PASSED);
    assert_eq!(result(ids[2]).0, 0);
    expect_error(GL_NO_ERROR);

    // SAFETY: three names.
    unsafe { glDeleteQueries(3, ids.as_ptr()) };
    assert_eq!(glIsQuery(ids[0]), 0);
    expect_error(GL_NO_ERROR);
}

#[test]
fn query_errors() {
    let _s = Session::new(8, 8);
    let mut bits = -7;
    // SAFETY: one value.
    unsafe { glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &mut bits) };
    assert_eq!(bits, 64);
    // SAFETY: NULL output with n < 0 writes nothing.
    unsafe { glGenQueries(-1, std::ptr::null_mut()) };
    expect_error(GL_INVALID_VALUE);
    // SAFETY: as above.
    unsafe { glDeleteQueries(-1, std::ptr::null()) };
    expect_error(GL_INVALID_VALUE);
    glBeginQuery(GL_SAMPLES_PASSED, 0);
    expect_error(GL_INVALID_OPERATION);
    glBeginQuery(GL_TEXTURE_2D, 5);
    expect_error(GL_INVALID_ENUM);
    glEndQuery(GL_SAMPLES_PASSED);
    expect_error(GL_INVALID_OPERATION);
    // A name never generated is accepted (GL 1.5 names need no glGen).
    glBeginQueryARB(GL_SAMPLES_PASSED, 5);
    expect_error(GL_NO_ERROR);
    // One active query per target; its result is not readable yet.
    glBeginQuery(GL_SAMPLES_PASSED, 6);
    expect_error(GL_INVALID_OPERATION);
    let mut v = -7;
    // SAFETY: one value.
    unsafe { glGetQueryObjectiv(5, GL_QUERY_RESULT, &mut v) };
    expect_error(GL_INVALID_OPERATION);
    assert_eq!(v, -7);
    // Not between glBegin and glEnd.
    glBegin(GL_POINTS);
    glEndQuery(GL_SAMPLES_PASSED);
    glEnd();
    expect_error(GL_INVALID_OPERATION);
    glEndQueryARB(GL_SAMPLES_PASSED);
    expect_error(GL_NO_ERROR);
    // A name that is no query object, and a bad parameter name.
    // SAFETY: one value each.
    unsafe {
        glGetQueryObjectuiv(77, GL_QUERY_RESULT, std::ptr::null_mut());
    }
    expect_error(GL_INVALID_OPERATION);
    // SAFETY: one value.
    unsafe { glGetQueryObjectivARB(5, GL_CURRENT_QUERY, &mut v) };
    expect_error(GL_INVALID_ENUM);
    // SAFETY: one value.
    unsafe { glGetQueryivARB(GL_SAMPLES_PASSED, GL_QUERY_RESULT, &mut v) };
    expect_error(GL_INVALID_ENUM);
    // Deleting the active query ends it.
    glBeginQuery(GL_SAMPLES_PASSED, 9);
    let nine = [9u32];
    // SAFETY: one name.
    unsafe { glDeleteQueriesARB(1, nine.as_ptr()) };
    assert_eq!(current(), 0);
    assert_eq!(glIsQueryARB(9), 0);
    expect_error(GL_NO_ERROR);
}
