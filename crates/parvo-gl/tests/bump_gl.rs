//! Bump mapping through the Rust API (the parvo extension: GL_BUMP_PARVO
//! texture units, the current tangent, the tangent array): the state and
//! errors of the new commands and parameters (in the manner of GL 1.5
//! §2.7 for a current attribute, §3.13 for glTexEnv, §2.5 for errors), a
//! height map's tilt through a whole GL-shaped draw against Blinn's closed
//! form lit by GL 1.5 §2.14.1, and the same image from glBegin/glEnd,
//! glDrawArrays and glDrawElements with a tangent array (§2.8).

use parvo::pipeline::{BumpMap, Face, Primitive, TexEnvMode};
use parvo::texture::{BaseFormat, MagFilter, MinFilter, PixelFormat, PixelType, Wrap};
use parvo_gl::{
    Cap, ClearMask, ClientArray, Context, GlError, LightModelParam, LightParam, MaterialParam,
    TexEnvParam, TexParam, TextureTarget, VertexArrays,
};

const SIZE: u32 = 32;

/// GL_BUMP_PARVO, GL_BUMP_MAP_PARVO and GL_BUMP_SCALE_PARVO are unit
/// state (the active unit's environment), with their initial values
/// (GL_HEIGHT_MAP_PARVO, 1); a non-finite scale is GL_INVALID_VALUE and
/// changes nothing; glTexEnv inside glBegin is GL_INVALID_OPERATION. The
/// current tangent starts at (1, 0, 0, 1), glTangent3f sets w = 1, and it
/// may be given between glBegin and glEnd.
#[test]
fn state_and_errors() {
    let mut gl = Context::new(4, 4).unwrap();
    let env = |gl: &Context, u: usize| gl.state().units[u].env;
    assert_eq!(env(&gl, 0).bump.map, BumpMap::Height);
    assert_eq!(env(&gl, 0).bump.scale, 1.0);
    gl.active_texture(3).unwrap();
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Bump)).unwrap();
    gl.tex_env(TexEnvParam::BumpMap(BumpMap::TangentNormal))
        .unwrap();
    gl.tex_env(TexEnvParam::BumpScale(-0.25)).unwrap();
    assert_eq!(env(&gl, 3).mode, TexEnvMode::Bump);
    assert_eq!(env(&gl, 3).bump.map, BumpMap::TangentNormal);
    assert_eq!(env(&gl, 3).bump.scale, -0.25);
    assert_eq!(env(&gl, 0).mode, TexEnvMode::Modulate);
    for bad in [f32::NAN, f32::INFINITY, -f32::INFINITY] {
        assert_eq!(
            gl.tex_env(TexEnvParam::BumpScale(bad)),
            Err(GlError::InvalidValue)
        );
        assert_eq!(gl.get_error(), Some(GlError::InvalidValue));
    }
    assert_eq!(env(&gl, 3).bump.scale, -0.25);
    assert_eq!(gl.state().tangent, [1.0, 0.0, 0.0, 1.0]);
    gl.tangent4f(0.0, 2.0, 0.0, -1.0);
    assert_eq!(gl.state().tangent, [0.0, 2.0, 0.0, -1.0]);
    gl.tangent3f(0.0, 0.0, 1.0);
    assert_eq!(gl.state().tangent, [0.0, 0.0, 1.0, 1.0]);
    gl.tangent4d(1.0, 0.5, 0.25, -3.0);
    assert_eq!(gl.state().tangent, [1.0, 0.5, 0.25, -3.0]);
    gl.tangent3d(3.0, 0.0, 0.0);
    assert_eq!(gl.state().tangent, [3.0, 0.0, 0.0, 1.0]);
    gl.begin(Primitive::Triangles).unwrap();
    gl.tangent3f(0.0, 1.0, 0.0);
    assert_eq!(
        gl.tex_env(TexEnvParam::BumpScale(2.0)),
        Err(GlError::InvalidOperation)
    );
    gl.end().unwrap();
    assert_eq!(gl.state().tangent, [0.0, 1.0, 0.0, 1.0]);
    assert_eq!(gl.get_error(), Some(GlError::InvalidOperation));
    assert_eq!(env(&gl, 3).bump.scale, -0.25);
}

/// A 16 x 16 luminance ramp along s: texel i is 16i/255, so between the
/// first and the last texel centres h(s) = (16/255)(16 s − ½).
fn ramp(gl: &mut Context) {
    let mut px = Vec::new();
    for _ in 0..16 {
        for i in 0..16u8 {
            px.push(16 * i);
        }
    }
    let t = gl.gen_textures(1).unwrap()[0];
    gl.bind_texture(TextureTarget::Texture2D, t).unwrap();
    gl.tex_image_2d(
        TextureTarget::Texture2D,
        0,
        BaseFormat::Luminance,
        16,
        16,
        0,
        PixelFormat::Luminance,
        PixelType::UnsignedByte,
        Some(&px),
    )
    .unwrap();
    for p in [
        TexParam::MinFilter(MinFilter::Linear),
        TexParam::MagFilter(MagFilter::Linear),
        TexParam::WrapS(Wrap::ClampToEdge),
        TexParam::WrapT(Wrap::ClampToEdge),
    ] {
        gl.tex_parameter(TextureTarget::Texture2D, p).unwrap();
    }
}

/// A context with the ramp as a height map on unit 0 (GL_BUMP_PARVO, scale
/// `scale`), GL_LIGHTING with light 0 directional from `dir` (diffuse
/// only, white), a white diffuse material without ambient.
fn bumped(scale: f32, dir: [f32; 3]) -> Context {
    let mut gl = Context::new(SIZE, SIZE).unwrap();
    gl.clear(ClearMask::COLOR).unwrap();
    ramp(&mut gl);
    gl.enable(Cap::Texture2D).unwrap();
    gl.tex_env(TexEnvParam::Mode(TexEnvMode::Bump)).unwrap();
    gl.tex_env(TexEnvParam::BumpScale(scale)).unwrap();
    gl.enable(Cap::Lighting).unwrap();
    gl.enable(Cap::Light(0)).unwrap();
    gl.light(0, LightParam::Position([dir[0], dir[1], dir[2], 0.0]))
        .unwrap();
    gl.light(0, LightParam::Specular([0.0; 4])).unwrap();
    gl.light_model(LightModelParam::Ambient([0.0, 0.0, 0.0, 1.0]))
        .unwrap();
    gl.material(Face::FrontAndBack, MaterialParam::Ambient([0.0; 4]))
        .unwrap();
    gl.material(Face::FrontAndBack, MaterialParam::Diffuse([1.0; 4]))
        .unwrap();
    gl
}

/// The quad's corners: position (x, y), (s, t).
const QUAD: [[f32; 4]; 4] = [
    [-1.0, -1.0, 0.0, 0.0],
    [1.0, -1.0, 1.0, 0.0],
    [1.0, 1.0, 1.0, 1.0],
    [-1.0, 1.0, 0.0, 1.0],
];

fn immediate(gl: &mut Context, tangent: [f32; 4]) {
    gl.begin(Primitive::Quads).unwrap();
    gl.normal3f(0.0, 0.0, 1.0);
    gl.tangent4f(tangent[0], tangent[1], tangent[2], tangent[3]);
    for [x, y, s, t] in QUAD {
        gl.tex_coord2f(s, t);
        gl.vertex2f(x, y);
    }
    gl.end().unwrap();
}

/// Blinn 1978 through the GL-shaped API: with the quad's own ∂P/∂s
/// (2, 0, 0) as the tangent (texture-to-object ratio ½) and scale 0.8,
/// h = k·s with k = 256/255 tilts the normal towards −x by
/// atan(k·0.8·½); lit from `dir` the colour is max(n'·L, 0) (GL 1.5
/// §2.14.1 with only a white diffuse light), within one level at every
/// pixel whose ±½-texel neighbours stay on the ramp.
#[test]
fn height_map_tilt_through_the_context() {
    let k = 256.0f64 / 255.0;
    for dir in [[0.6f32, 0.0, 0.8], [-0.6, 0.0, 0.8]] {
        let mut gl = bumped(0.8, dir);
        immediate(&mut gl, [2.0, 0.0, 0.0, 1.0]);
        let tan = k * 0.8 * 0.5;
        let n = [-tan, 0.0, 1.0];
        let len = (n[0] * n[0] + n[2] * n[2]).sqrt();
        let l = [dir[0] as f64, dir[1] as f64, dir[2] as f64];
        let d = ((n[0] * l[0] + n[2] * l[2]) / len).max(0.0);
        let want = (d * 255.0).round() as i32;
        for y in 3..SIZE - 3 {
            for x in 3..SIZE - 3 {
                let p = gl.framebuffer().pixel(x, y);
                assert!(
                    (p[0] as i32 - want).abs() <= 1,
                    "{dir:?} ({x}, {y}): {p:?} {want}"
                );
            }
        }
        assert_eq!(gl.get_error(), None);
    }
}

/// GL 1.5 §2.8: the tangent array is read per element like the other
/// arrays (3 components take w = 1); glDrawArrays and glDrawElements give
/// the image glBegin/glEnd gives, and a tangent array past its end is
/// GL_INVALID_OPERATION with nothing drawn.
#[test]
fn tangent_array_draws_as_immediate_mode() {
    let tangent = [0.5f32, 0.0, 0.0, -1.0];
    let mut reference = bumped(0.3, [0.5, 0.3, 0.8]);
    immediate(&mut reference, tangent);
    let want = reference.framebuffer().to_rgba8_top_down();
    let positions: Vec<f32> = QUAD.iter().flat_map(|q| [q[0], q[1]]).collect();
    let coords: Vec<f32> = QUAD.iter().flat_map(|q| [q[2], q[3]]).collect();
    let tangents4: Vec<f32> = (0..4).flat_map(|_| tangent).collect();
    let mut arrays = VertexArrays {
        vertex: Some(ClientArray {
            size: 2,
            stride: 0,
            data: &positions,
        }),
        tangent: Some(ClientArray {
            size: 4,
            stride: 0,
            data: &tangents4,
        }),
        ..VertexArrays::default()
    };
    arrays.texcoord[0] = Some(ClientArray {
        size: 2,
        stride: 0,
        data: &coords,
    });
    let mut gl = bumped(0.3, [0.5, 0.3, 0.8]);
    gl.normal3f(0.0, 0.0, 1.0);
    gl.draw_arrays(Primitive::Quads, 0, 4, &arrays).unwrap();
    assert!(gl.framebuffer().to_rgba8_top_down() == want);
    let mut gl = bumped(0.3, [0.5, 0.3, 0.8]);
    gl.normal3f(0.0, 0.0, 1.0);
    gl.draw_elements(Primitive::Triangles, &[0, 1, 2, 0, 2, 3], &arrays)
        .unwrap();
    assert!(gl.framebuffer().to_rgba8_top_down() == want);
    // Three components: w = 1, the other handedness; the ramp is along s
    // only, so the image is the same.
    let tangents3: Vec<f32> = (0..4).flat_map(|_| [0.5f32, 0.0, 0.0]).collect();
    arrays.tangent = Some(ClientArray {
        size: 3,
        stride: 0,
        data: &tangents3,
    });
    let mut gl = bumped(0.3, [0.5, 0.3, 0.8]);
    gl.normal3f(0.0, 0.0, 1.0);
    gl.draw_arrays(Primitive::Quads, 0, 4, &arrays).unwrap();
    assert!(gl.framebuffer().to_rgba8_top_down() == want);
    // Too short.
    arrays.tangent = Some(ClientArray {
        size: 3,
        stride: 0,
        data: &tangents3[..9],
    });
    let mut gl = bumped(0.3, [0.5, 0.3, 0.8]);
    let before = gl.framebuffer().to_rgba8_top_down();
    assert_eq!(
        gl.draw_arrays(Primitive::Quads, 0, 4, &arrays),
        Err(GlError::InvalidOperation)
    );
    assert!(gl.framebuffer().to_rgba8_top_down() == before);
}
