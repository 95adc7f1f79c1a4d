//! One draw: vertex stage → primitive assembly → clipping → setup →
//! rasterization with the fragment stage.

use super::fragment::FragmentStage;
use super::primitive::Primitive;
use super::state::{CullFace, DrawState, FrontFace, ShadeModel};
use super::vertex::{slot, transform, VertexInput};
use crate::framebuffer::Framebuffer;
use crate::raster::{
    clip_triangle, rasterize, setup_triangle, DepthTest, Facing, SetupTriangle, ViewportTransform,
    WindowVertex,
};
use crate::MAX_TEXTURE_UNITS;

/// Draws `vertices` as primitives of `mode` into `fb` with `state`.
///
/// Incomplete primitives (trailing vertices) are ignored as GL ignores them;
/// vertices with non-finite coordinates drop their triangles.
pub fn draw(fb: &mut Framebuffer, state: &DrawState, mode: Primitive, vertices: &[VertexInput]) {
    let enabled: [bool; MAX_TEXTURE_UNITS] = std::array::from_fn(|u| state.units[u].is_some());
    let nvary = match enabled.iter().rposition(|&e| e) {
        Some(u) => slot::texcoord(u) + 4,
        None => slot::COLOR + 4,
    };
    let clip: Vec<_> = vertices
        .iter()
        .map(|v| transform(v, &state.transforms, &enabled))
        .collect();

    let vp = &state.viewport;
    let viewport = ViewportTransform {
        x: vp.x as f32,
        y: vp.y as f32,
        width: vp.width as f32,
        height: vp.height as f32,
        near: vp.near,
        far: vp.far,
    };
    let mut bounds = [0, 0, fb.width() as i32, fb.height() as i32];
    if let Some([sx, sy, sw, sh]) = state.scissor {
        bounds = [
            bounds[0].max(sx),
            bounds[1].max(sy),
            bounds[2].min(sx.saturating_add(sw.max(0))),
            bounds[3].min(sy.saturating_add(sh.max(0))),
        ];
        if bounds[0] >= bounds[2] || bounds[1] >= bounds[3] {
            return;
        }
    }

    let mut tris: Vec<SetupTriangle> = Vec::new();
    let mut polygon = Vec::new();
    for prim in mode.assemble(vertices.len()) {
        let mut tri = prim.v.map(|i| clip[i]);
        if state.shade_model == ShadeModel::Flat {
            let c = clip[prim.provoking].varyings;
            for v in &mut tri {
                v.varyings[slot::COLOR..slot::COLOR + 4]
                    .copy_from_slice(&c[slot::COLOR..slot::COLOR + 4]);
            }
        }
        clip_triangle(&tri, nvary, &mut polygon);
        if polygon.len() < 3 {
            continue;
        }
        let window: Vec<_> = polygon.iter().map(|v| viewport.apply(v)).collect();
        // GL 1.5 §2.14.1: facing is a property of the whole (clipped)
        // polygon, from its signed area in window coordinates; the fan's
        // thin slivers must not decide it on their own.
        let Some(facing) = polygon_facing(&window) else {
            continue;
        };
        if culled(state, facing) {
            continue;
        }
        for k in 1..window.len() - 1 {
            let Some(mut t) = setup_triangle(
                [&window[0], &window[k], &window[k + 1]],
                nvary,
                state.perspective_correct,
                bounds,
            ) else {
                continue;
            };
            t.facing = facing;
            tris.push(t);
        }
    }

    let depth = state.depth_test.map(|func| DepthTest {
        func,
        write: state.depth_write,
    });
    // The alpha test comes before the depth test (GL 1.5 §4.1): with it on,
    // depth must wait for the fragment's alpha.
    let (early, late) = if state.alpha_test.is_some() {
        (None, depth)
    } else {
        (depth, None)
    };
    let stage = FragmentStage::new(state, late);
    rasterize(fb, &tris, bounds, early, &stage, state.isa);
}

/// The winding of a window-space polygon from its signed area (GL 1.5
/// equation 2.6), or `None` for zero area.
fn polygon_facing(window: &[WindowVertex]) -> Option<Facing> {
    let n = window.len();
    let mut area = 0.0f64;
    for i in 0..n {
        let (a, b) = (&window[i], &window[(i + 1) % n]);
        area += a.x as f64 * b.y as f64 - b.x as f64 * a.y as f64;
    }
    if area > 0.0 {
        Some(Facing::Ccw)
    } else if area < 0.0 {
        Some(Facing::Cw)
    } else {
        None
    }
}

/// Whether face culling removes a triangle of this winding.
fn culled(state: &DrawState, facing: Facing) -> bool {
    let Some(cull) = state.cull else {
        return false;
    };
    let front = matches!(
        (facing, state.front_face),
        (Facing::Ccw, FrontFace::Ccw) | (Facing::Cw, FrontFace::Cw)
    );
    match cull {
        CullFace::Front => front,
        CullFace::Back => !front,
        CullFace::FrontAndBack => true,
    }
}
