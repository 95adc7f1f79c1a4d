//! Display lists against the immediate-mode calls that made them (issue 9:
//! "recorded lists replay at least as fast"): through the C ABI, a lit
//! sphere of 48x24 quads as triangle strips (glNormal3f + glVertex3f per
//! vertex, 2400 vertices) drawn into a 64x64 OSMesa buffer, once by the
//! calls themselves and once by glCallList of a list compiled from them.
//! Throughput is in vertices.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use parvo_gl::ffi::lists::*;
use parvo_gl::ffi::matrix::*;
use parvo_gl::ffi::osmesa::*;
use parvo_gl::ffi::state::*;
use parvo_gl::ffi::vertex::*;
use parvo_gl::gl::*;

const SLICES: usize = 48;
const STACKS: usize = 24;

/// The sphere in immediate mode.
fn sphere() {
    use std::f32::consts::PI;
    for i in 0..STACKS {
        let a0 = PI * i as f32 / STACKS as f32 - PI / 2.0;
        let a1 = a0 + PI / STACKS as f32;
        glBegin(GL_TRIANGLE_STRIP);
        for j in 0..=SLICES {
            let b = 2.0 * PI * j as f32 / SLICES as f32;
            for a in [a1, a0] {
                let (x, y, z) = (a.cos() * b.cos(), a.sin(), a.cos() * b.sin());
                glNormal3f(x, y, z);
                glVertex3f(x, y, z);
            }
        }
        glEnd();
    }
}

fn lists(c: &mut Criterion) {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, std::ptr::null_mut());
    let mut buf = vec![0u8; 64 * 64 * 4];
    // SAFETY: the buffer holds 64x64 RGBA pixels and outlives the context.
    unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 64, 64) };
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1.2, 1.2, -1.2, 1.2, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glNewList(1, GL_COMPILE);
    sphere();
    glEndList();
    let vertices = (STACKS * (SLICES + 1) * 2) as u64;
    let mut group = c.benchmark_group("lit_sphere_64");
    group.throughput(Throughput::Elements(vertices));
    group.bench_function("immediate", |b| b.iter(sphere));
    group.bench_function("call_list", |b| b.iter(|| glCallList(1)));
    group.finish();
    glFinish();
    OSMesaDestroyContext(ctx);
}

criterion_group!(benches, lists);
criterion_main!(benches);
