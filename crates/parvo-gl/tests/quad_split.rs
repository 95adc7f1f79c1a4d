//! How parvo splits a quad into triangles (GL 1.5 §2.6.1, "Separate
//! Quadrilaterals"): the spec leaves the split open, and a quad whose
//! colours are not affine over it shows the choice. parvo splits every quad
//! along its first diagonal, (v0, v1, v2) and (v0, v2, v3), on every path —
//! glBegin/glEnd, glDrawArrays and glDrawElements — so the same quad
//! draws the same pixels however it is given, and as GL_POLYGON and
//! GL_TRIANGLE_FAN draw those four vertices.
//!
//! Mesa 22.3.6 (measured with a red corner over three black ones): llvmpipe,
//! Mesa's default driver, splits the same way in immediate mode and with
//! glDrawArrays, but along the other diagonal, (v0, v1, v3) (v1, v2, v3),
//! with glDrawElements; softpipe uses the other diagonal on every path. The
//! classic programs draw their quads in immediate mode, where parvo and
//! llvmpipe agree.

mod ffi_common;
use ffi_common::*;

const SIZE: i32 = 32;

/// The quad over the whole buffer, counter-clockwise from the lower left,
/// red at its first corner and black at the others.
const CORNERS: [[f32; 2]; 4] = [[0.0, 0.0], [32.0, 0.0], [32.0, 32.0], [0.0, 32.0]];
const COLORS: [[f32; 3]; 4] = [[1.0, 0.0, 0.0], [0.0; 3], [0.0; 3], [0.0; 3]];

/// Every pixel's red channel, row by row from the bottom.
fn reds(s: &Session) -> Vec<u8> {
    glFinish();
    (0..SIZE)
        .flat_map(|y| (0..SIZE).map(move |x| (x, y)))
        .map(|(x, y)| s.pixel(x, y)[0])
        .collect()
}

fn session() -> Session {
    let s = Session::new(SIZE, SIZE);
    pixel_projection(SIZE, SIZE);
    glShadeModel(GL_SMOOTH);
    s
}

fn immediate(primitive: GLenum) -> Vec<u8> {
    let s = session();
    glBegin(primitive);
    for (p, c) in CORNERS.iter().zip(COLORS) {
        glColor3f(c[0], c[1], c[2]);
        glVertex2f(p[0], p[1]);
    }
    glEnd();
    expect_error(GL_NO_ERROR);
    reds(&s)
}

fn arrays(indexed: bool) -> Vec<u8> {
    let s = session();
    glVertexPointer(2, GL_FLOAT, 0, CORNERS.as_ptr().cast());
    glColorPointer(3, GL_FLOAT, 0, COLORS.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    let indices: [u32; 4] = [0, 1, 2, 3];
    if indexed {
        // SAFETY: four indices, each naming one of the four elements.
        unsafe { glDrawElements(GL_QUADS, 4, GL_UNSIGNED_INT, indices.as_ptr().cast()) };
    } else {
        // SAFETY: both arrays hold four elements.
        unsafe { glDrawArrays(GL_QUADS, 0, 4) };
    }
    expect_error(GL_NO_ERROR);
    reds(&s)
}

#[test]
fn a_quad_splits_along_its_first_diagonal() {
    let quad = immediate(GL_QUADS);
    // Pixel (x, y) has its centre at (x + ½, y + ½). Below the diagonal
    // from v0 (0, 0) to v2 (32, 32), in (v0, v1, v2), red falls off along
    // x alone: 1 − x/32; above it, in (v0, v2, v3), along y alone.
    for (x, y) in [(20, 4), (30, 1), (4, 20), (1, 30)] {
        let u = ((x.max(y)) as f32 + 0.5) / SIZE as f32;
        let want = (1.0 - u) * 255.0;
        let got = quad[(y * SIZE + x) as usize] as f32;
        assert!((got - want).abs() <= 1.0, "({x}, {y}): {got} for {want}");
    }
    // The other split, (v0, v1, v3) (v1, v2, v3), would be black beyond the
    // other diagonal (x + y > 32) and 1 − x/32 − y/32 before it.
    assert!(quad[(20 * SIZE + 20) as usize] > 60);
}

#[test]
fn every_path_splits_a_quad_the_same_way() {
    let quad = immediate(GL_QUADS);
    assert_eq!(arrays(false), quad, "glDrawArrays(GL_QUADS)");
    assert_eq!(arrays(true), quad, "glDrawElements(GL_QUADS)");
    assert_eq!(immediate(GL_POLYGON), quad, "GL_POLYGON");
    assert_eq!(immediate(GL_TRIANGLE_FAN), quad, "GL_TRIANGLE_FAN");
}
