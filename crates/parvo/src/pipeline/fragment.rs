//! The fragment stage: per 2x2 quad, the texture units (projective divide,
//! level of detail, sampling, environment), the alpha test, the late depth
//! test, blending and the colour write.

use super::env;
use super::state::{DrawState, TextureUnit};
use super::vertex::slot;
use crate::color::from_unorm8;
use crate::framebuffer::Tile;
use crate::raster::{DepthTest, Quad, QuadShader};
use crate::texture::simd::unorm8x4;
use crate::texture::{lod, ResolvedSampler};

/// An enabled unit, with what the fragment stage needs resolved per draw.
struct ActiveUnit<'a> {
    index: usize,
    unit: &'a TextureUnit,
    /// The unit's environment function.
    env: env::EnvQuadFn,
    /// The unit's texture sampling, resolved for the draw.
    sampler: ResolvedSampler<'a>,
}

/// The fragment stage of one draw.
pub struct FragmentStage<'a> {
    state: &'a DrawState,
    units: Vec<ActiveUnit<'a>>,
    /// Depth test run here, after the alpha test, when the rasterizer
    /// cannot run it early.
    late_depth: Option<DepthTest>,
    /// No blending and a full colour mask: a passing fragment replaces the
    /// whole pixel.
    replace_all: bool,
}

impl<'a> FragmentStage<'a> {
    /// Resolves the fragment state of a draw. `late_depth` is the depth
    /// test when it must follow the alpha test.
    pub fn new(state: &'a DrawState, late_depth: Option<DepthTest>) -> Self {
        let units = state
            .units
            .iter()
            .enumerate()
            .filter_map(|(index, u)| {
                let unit = u.as_ref()?;
                let tex = &unit.texture;
                let bias = lod::clamped_unit_bias(unit.env.lod_bias, tex.sampler.lod_bias);
                Some(ActiveUnit {
                    index,
                    unit,
                    env: env::quad_function(unit.env.mode),
                    sampler: ResolvedSampler::new(tex, bias)?,
                })
            })
            .collect();
        FragmentStage {
            state,
            units,
            late_depth,
            replace_all: state.blend.is_none() && state.color_mask == [true; 4],
        }
    }
}

impl QuadShader for FragmentStage<'_> {
    fn shade(&self, tile: &mut Tile, quad: &Quad) {
        let mut color: [[f32; 4]; 4] =
            std::array::from_fn(|i| std::array::from_fn(|c| quad.varyings[slot::COLOR + c][i]));

        for au in &self.units {
            let base = slot::texcoord(au.index);
            let q = quad.varyings[base + 3];
            let s: [f32; 4] = std::array::from_fn(|i| quad.varyings[base][i] / q[i]);
            let t: [f32; 4] = std::array::from_fn(|i| quad.varyings[base + 1][i] / q[i]);
            let texels = au.sampler.sample_quad(&s, &t);
            // All four pixels: the uncovered ones are never written.
            (au.env)(au.sampler.format(), &mut color, &texels, &au.unit.env.color);
        }

        let mut mask = quad.mask;
        if let Some((func, reference)) = self.state.alpha_test {
            for (i, c) in color.iter().enumerate() {
                if !func.passes(c[3], reference) {
                    mask &= !(1 << i);
                }
            }
        }
        let idx = quad.indices(tile);
        if let Some(d) = self.late_depth {
            mask = d.apply(&mut tile.depth, &idx, &quad.z, mask);
        }
        let cmask = self.state.color_mask;
        for i in 0..4 {
            if mask & (1 << i) == 0 {
                continue;
            }
            let dst = &mut tile.color[idx[i]];
            if self.replace_all {
                *dst = unorm8x4(color[i]);
                continue;
            }
            let src = match &self.state.blend {
                Some(b) => super::blend::apply(b, color[i], dst.map(from_unorm8)),
                None => color[i],
            };
            let out = unorm8x4(src);
            for k in 0..4 {
                if cmask[k] {
                    dst[k] = out[k];
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{draw, DrawState, Primitive, TexEnv, TexEnvMode, VertexInput};
    use super::*;
    use crate::framebuffer::Framebuffer;
    use crate::texture::aniso::tests::pyramid;
    use crate::texture::{AreaFilter, Texture};
    use std::sync::Arc;

    const SIZE: u32 = 64;

    /// Draws the window-filling quad with texture coordinates (s, t) at the
    /// corners (bottom left first, counter-clockwise) and q = `q_top` on the
    /// top edge, 1 on the bottom: a plane receding upwards when q_top < 1.
    fn render(tex: &Texture, st: [[f32; 2]; 4], q_top: f32) -> Vec<[u8; 4]> {
        let mut fb = Framebuffer::new(SIZE, SIZE).unwrap();
        let mut state = DrawState::new(SIZE as i32, SIZE as i32);
        state.units[0] = Some(TextureUnit {
            texture: Arc::new(tex.clone()),
            env: TexEnv {
                mode: TexEnvMode::Replace,
                ..TexEnv::default()
            },
        });
        let corners = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]];
        let verts: Vec<VertexInput> = (0..4)
            .map(|k| {
                let q = if k >= 2 { q_top } else { 1.0 };
                let mut v = VertexInput {
                    position: [corners[k][0], corners[k][1], 0.0, 1.0],
                    ..VertexInput::default()
                };
                v.texcoords[0] = [st[k][0] * q, st[k][1] * q, 0.0, q];
                v
            })
            .collect();
        draw(&mut fb, &state, Primitive::Quads, &verts);
        fb.read_rgba8(0, 0, SIZE, SIZE)
    }

    fn checkerboard() -> Texture {
        pyramid(64, |i, j| ((i / 4 + j / 4) % 2) as f32)
    }

    const RECEDING: [[f32; 2]; 4] = [[0.0, 0.0], [2.0, 0.0], [2.0, 8.0], [0.0, 8.0]];

    /// EXT_texture_filter_anisotropic and the EWA extension through the
    /// fragment stage: on a receding plane both change the image from
    /// trilinear's; on an isotropic affine mapping anisotropic 16x is
    /// trilinear bit for bit (one probe per pixel).
    #[test]
    fn footprint_path_is_taken_per_draw() {
        let mut tex = checkerboard();
        let tri = render(&tex, RECEDING, 0.125);
        tex.sampler.max_anisotropy = 16.0;
        let aniso = render(&tex, RECEDING, 0.125);
        tex.sampler.area_filter = AreaFilter::Ewa;
        let ewa = render(&tex, RECEDING, 0.125);
        let differ = |a: &[[u8; 4]], b: &[[u8; 4]]| a.iter().zip(b).filter(|(x, y)| x != y).count();
        assert!(differ(&tri, &aniso) > 500, "{}", differ(&tri, &aniso));
        assert!(differ(&aniso, &ewa) > 500, "{}", differ(&aniso, &ewa));

        let square = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
        let mut tex = checkerboard();
        let tri = render(&tex, square, 1.0);
        tex.sampler.max_anisotropy = 16.0;
        assert_eq!(render(&tex, square, 1.0), tri);
        tex.sampler.max_anisotropy = 1.0;
        assert!(!tex.needs_footprint());
    }

    /// A constant texture renders the same under every area filter (to the
    /// last bit of the 8-bit colour).
    #[test]
    fn constant_texture_same_under_every_filter() {
        let mut tex = pyramid(64, |_, _| 0.4);
        let tri = render(&tex, RECEDING, 0.125);
        tex.sampler.max_anisotropy = 16.0;
        let aniso = render(&tex, RECEDING, 0.125);
        tex.sampler.area_filter = AreaFilter::Ewa;
        let ewa = render(&tex, RECEDING, 0.125);
        for img in [&aniso, &ewa] {
            for (a, b) in img.iter().zip(&tri) {
                assert!(
                    a.iter().zip(b).all(|(x, y)| x.abs_diff(*y) <= 1),
                    "{a:?} {b:?}"
                );
            }
        }
    }
}
