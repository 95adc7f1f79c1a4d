//! Points, lines and polygon modes through the C ABI: errors (GL 1.5
//! §2.5), glGet and glIsEnabled state (§6.2), the polygon stipple with the
//! pixel-store state (§3.5.5, §3.6.4, §4.3.2), and draws from glBegin,
//! glDrawArrays, glDrawElements and glArrayElement with edge flags
//! (§2.6.2, §2.8).

mod ffi_common;
use ffi_common::*;
use std::ptr;

fn get_f(pname: GLenum, n: usize) -> Vec<f32> {
    let mut v = vec![-7.0f32; 16];
    // SAFETY: room for 16 values.
    unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
    assert_eq!(glGetError(), GL_NO_ERROR, "{pname:#x}");
    v.truncate(n);
    v
}

fn get_i(pname: GLenum, n: usize) -> Vec<i32> {
    let mut v = vec![-7; 16];
    // SAFETY: room for 16 values.
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    assert_eq!(glGetError(), GL_NO_ERROR, "{pname:#x}");
    v.truncate(n);
    v
}

#[test]
fn errors_of_the_point_line_and_polygon_commands() {
    let _s = Session::new(8, 8);
    glLineWidth(0.0);
    expect_error(GL_INVALID_VALUE);
    glLineWidth(-2.0);
    expect_error(GL_INVALID_VALUE);
    glLineWidth(f32::NAN);
    expect_error(GL_INVALID_VALUE);
    glPointSize(0.0);
    expect_error(GL_INVALID_VALUE);
    glPointSize(-1.0);
    expect_error(GL_INVALID_VALUE);
    assert_eq!(get_f(GL_LINE_WIDTH, 1), [1.0]);
    assert_eq!(get_f(GL_POINT_SIZE, 1), [1.0]);
    glPolygonMode(GL_CW, GL_LINE);
    expect_error(GL_INVALID_ENUM);
    glPolygonMode(GL_FRONT, GL_TRIANGLES);
    expect_error(GL_INVALID_ENUM);
    glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 1.0);
    expect_error(GL_INVALID_ENUM);
    glPointParameterf(GL_POINT_SIZE_MIN, -1.0);
    expect_error(GL_INVALID_VALUE);
    glPointParameteri(GL_POINT_FADE_THRESHOLD_SIZE, -3);
    expect_error(GL_INVALID_VALUE);
    glPointParameterf(GL_LINE_WIDTH, 1.0);
    expect_error(GL_INVALID_ENUM);
    glEdgeFlagPointer(-1, ptr::null());
    expect_error(GL_INVALID_VALUE);
    // Inside glBegin/glEnd: state commands are refused, glEdgeFlag is not.
    glBegin(GL_LINES);
    glLineWidth(3.0);
    glPointSize(3.0);
    glLineStipple(2, 0xF0F0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glPointParameterf(GL_POINT_SIZE_MAX, 3.0);
    glEdgeFlag(GL_FALSE);
    glEnd();
    expect_error(GL_INVALID_OPERATION);
    assert_eq!(get_f(GL_LINE_WIDTH, 1), [1.0]);
    assert_eq!(get_i(GL_POLYGON_MODE, 2), [GL_FILL as i32; 2]);
    assert_eq!(get_i(GL_EDGE_FLAG, 1), [0]);
    glBegin(GL_POINTS);
    glBegin(GL_POINTS);
    expect_error(GL_INVALID_OPERATION);
    glEnd();
    glEnd();
    expect_error(GL_INVALID_OPERATION);
}

#[test]
fn state_queries_and_capabilities() {
    let _s = Session::new(8, 8);
    assert_eq!(get_f(GL_ALIASED_LINE_WIDTH_RANGE, 2), [1.0, 255.0]);
    assert_eq!(get_f(GL_ALIASED_POINT_SIZE_RANGE, 2), [1.0, 255.0]);
    assert_eq!(get_f(GL_LINE_WIDTH_RANGE, 2), [0.125, 255.0]);
    assert_eq!(get_f(GL_POINT_SIZE_RANGE, 2), [0.125, 255.0]);
    assert_eq!(get_f(GL_LINE_WIDTH_GRANULARITY, 1), [0.125]);
    assert_eq!(get_f(GL_POINT_SIZE_GRANULARITY, 1), [0.125]);
    assert_eq!(get_i(GL_LINE_STIPPLE_PATTERN, 1), [0xFFFF]);
    assert_eq!(get_i(GL_LINE_STIPPLE_REPEAT, 1), [1]);
    assert_eq!(get_f(GL_POINT_SIZE_MIN, 1), [0.0]);
    assert_eq!(get_f(GL_POINT_SIZE_MAX, 1), [255.0]);
    assert_eq!(get_f(GL_POINT_FADE_THRESHOLD_SIZE, 1), [1.0]);
    assert_eq!(get_f(GL_POINT_DISTANCE_ATTENUATION, 3), [1.0, 0.0, 0.0]);
    assert_eq!(get_i(GL_EDGE_FLAG, 1), [1]);
    glLineWidth(2.5);
    glPointSize(7.25);
    glLineStipple(300, 0x1234);
    glPolygonMode(GL_FRONT, GL_POINT);
    glPolygonMode(GL_BACK, GL_LINE);
    let att = [0.5f32, 0.25, 0.125];
    // SAFETY: three values.
    unsafe { glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att.as_ptr()) };
    glPointParameterfARB(GL_POINT_SIZE_MIN, 2.0);
    glPointParameterfEXT(GL_POINT_SIZE_MAX, 40.0);
    glPointParameteri(GL_POINT_FADE_THRESHOLD_SIZE, 3);
    glEdgeFlag(GL_FALSE);
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(get_f(GL_LINE_WIDTH, 1), [2.5]);
    assert_eq!(get_f(GL_POINT_SIZE, 1), [7.25]);
    assert_eq!(get_i(GL_LINE_STIPPLE_PATTERN, 1), [0x1234]);
    assert_eq!(get_i(GL_LINE_STIPPLE_REPEAT, 1), [256]);
    assert_eq!(get_i(GL_POLYGON_MODE, 2), [GL_POINT as i32, GL_LINE as i32]);
    assert_eq!(get_f(GL_POINT_DISTANCE_ATTENUATION, 3), att);
    assert_eq!(get_f(GL_POINT_SIZE_MIN, 1), [2.0]);
    assert_eq!(get_f(GL_POINT_SIZE_MAX, 1), [40.0]);
    assert_eq!(get_f(GL_POINT_FADE_THRESHOLD_SIZE, 1), [3.0]);
    assert_eq!(get_i(GL_EDGE_FLAG, 1), [0]);
    for cap in [
        GL_POINT_SMOOTH,
        GL_LINE_SMOOTH,
        GL_LINE_STIPPLE,
        GL_POLYGON_STIPPLE,
        GL_EDGE_FLAG_ARRAY,
    ] {
        assert_eq!(glIsEnabled(cap), GL_FALSE);
        if cap == GL_EDGE_FLAG_ARRAY {
            glEnableClientState(cap);
        } else {
            glEnable(cap);
        }
        assert_eq!(glIsEnabled(cap), GL_TRUE, "{cap:#x}");
        assert_eq!(get_i(cap, 1), [1]);
    }
    glEdgeFlagPointer(3, ptr::null());
    assert_eq!(get_i(GL_EDGE_FLAG_ARRAY_STRIDE, 1), [3]);
}

/// GL 1.5 §3.5.5: glPolygonStipple unpacks like a glBitmap (most
/// significant bit first, rows bottom up) under the unpack state, and
/// glGetPolygonStipple packs under the pack state.
#[test]
fn polygon_stipple_round_trips_through_the_pixel_store() {
    let s = Session::new(40, 40);
    // Rows of 5 bytes (alignment 1, row length 40 bits), skipping 1 row
    // and 3 bits.
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 40);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    let bit = |x: usize, y: usize| (x * 7 + y * 3) % 5 < 2;
    let mut data = [0u8; 33 * 5];
    for y in 0..32 {
        for x in 0..32 {
            if bit(x, y) {
                let b = 3 + x;
                data[(1 + y) * 5 + b / 8] |= 0x80 >> (b % 8);
            }
        }
    }
    // SAFETY: the pattern as the unpack state lays it out.
    unsafe { glPolygonStipple(data.as_ptr()) };
    assert_eq!(glGetError(), GL_NO_ERROR);
    let mut back = vec![0u8; 128];
    // SAFETY: 128 bytes for the default pack state.
    unsafe { glGetPolygonStipple(back.as_mut_ptr()) };
    for y in 0..32 {
        for x in 0..32 {
            let got = (back[y * 4 + x / 8] >> (7 - x % 8)) & 1 == 1;
            assert_eq!(got, bit(x, y), "({x}, {y})");
        }
    }
    glEnable(GL_POLYGON_STIPPLE);
    pixel_projection(40, 40);
    glColor3f(1.0, 1.0, 1.0);
    rect(0.0, 0.0, 40.0, 40.0);
    glFinish();
    for y in 0..40 {
        for x in 0..40 {
            assert_eq!(s.pixel(x, y)[0] != 0, bit(x as usize % 32, y as usize % 32));
        }
    }
}

#[test]
fn lines_and_points_draw_from_begin_and_arrays() {
    let s = Session::new(16, 16);
    pixel_projection(16, 16);
    glColor3f(1.0, 0.0, 0.0);
    glBegin(GL_LINES);
    glVertex2f(0.5, 0.5);
    glVertex2f(8.5, 0.5);
    glEnd();
    let pts = [2.5f32, 5.5, 7.5, 5.5, 12.5, 9.5];
    glEnableClientState(GL_VERTEX_ARRAY);
    // SAFETY: the array outlives the draws.
    unsafe {
        glVertexPointer(2, GL_FLOAT, 0, pts.as_ptr().cast());
        glDrawArrays(GL_POINTS, 0, 3);
        let idx = [0u16, 1, 2];
        glColor3f(0.0, 1.0, 0.0);
        glDrawElements(GL_LINE_LOOP, 3, GL_UNSIGNED_SHORT, idx.as_ptr().cast());
    }
    glFinish();
    assert_eq!(glGetError(), GL_NO_ERROR);
    for x in 0..8 {
        assert_eq!(s.pixel(x, 0), [255, 0, 0, 255]);
    }
    assert_eq!(s.pixel(8, 0)[0], 0);
    // The loop drew over the points, and its closing edge too.
    assert_eq!(s.pixel(5, 5), [0, 255, 0, 255]);
    assert_ne!(s.pixel(7, 7), [0, 0, 0, 0]);
}

/// GL 1.5 §2.6.2, §2.8: the edge flag array decides which edges
/// GL_LINE polygons draw, with glDrawArrays and glArrayElement alike.
#[test]
fn edge_flag_array_selects_the_outlined_edges() {
    let s = Session::new(24, 24);
    pixel_projection(24, 24);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    let quad = [2.5f32, 2.5, 20.5, 2.5, 20.5, 20.5, 2.5, 20.5];
    let flags: [GLboolean; 4] = [GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE];
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    // SAFETY: both arrays outlive the draws.
    unsafe {
        glVertexPointer(2, GL_FLOAT, 0, quad.as_ptr().cast());
        glEdgeFlagPointer(0, flags.as_ptr().cast());
        glDrawArrays(GL_QUADS, 0, 4);
    }
    glFinish();
    // Bottom (0 → 1) and top (2 → 3) edges, not the sides.
    assert_ne!(s.pixel(10, 2)[0], 0);
    assert_ne!(s.pixel(10, 20)[0], 0);
    assert_eq!(s.pixel(20, 10)[0], 0);
    assert_eq!(s.pixel(2, 10)[0], 0);
    glClear(GL_COLOR_BUFFER_BIT);
    // glArrayElement takes the flags too; the current flag is then the
    // last element's.
    glBegin(GL_POLYGON);
    for i in [1, 2, 3, 0] {
        // SAFETY: element i is in both arrays.
        unsafe { glArrayElement(i) };
    }
    glEnd();
    glFinish();
    assert_ne!(s.pixel(10, 2)[0], 0);
    assert_ne!(s.pixel(10, 20)[0], 0);
    assert_eq!(s.pixel(20, 10)[0], 0);
    assert_eq!(s.pixel(2, 10)[0], 0);
    assert_eq!(get_i(GL_EDGE_FLAG, 1), [1]);
}
