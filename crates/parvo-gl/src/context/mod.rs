//! [`Context`]: the OpenGL 1.x state machine over the parvo engine.
//!
//! Each method is one GL command, named as in GL without the `gl` prefix
//! (glTexCoord2d → [`Context::tex_coord2d`]) and taking Rust types for GL's
//! enums. A command that GL can refuse returns [`GlResult`]; the error is
//! also recorded, and [`Context::get_error`] returns the first one recorded
//! since it was last called, as glGetError does.

mod accum;
mod attrib;
mod bump;
mod clip_planes;
mod color_buffers;
mod color_index;
mod cube;
mod dims;
mod error;
mod eval;
mod fragops;
mod immediate;
mod lighting;
mod lists;
pub mod matrix;
mod multisample;
mod pixels;
mod queries;
mod raster;
mod readback;
mod residency;
mod select;
mod shadow;
mod state;
mod stencil;
mod stencil_pixels;
mod texgen;
mod textures;
mod transform;

pub use attrib::{AttribMask, MAX_ATTRIB_STACK_DEPTH};
pub use clip_planes::ClipPlaneState;
pub use color_buffers::{ColorBuffer, ColorBuffers};
pub use color_index::ColorIndexState;
pub use error::{GlError, GlResult};
pub use eval::{EvalCap, EvalState, Map1, Map2, MapQuery, MapTarget, MeshMode, MAX_EVAL_ORDER};
pub use fragops::{FogGlState, FogParam, FragCap, FragOpsState};
pub use immediate::{ClientArray, VertexArrays};
pub use lighting::{LightModelParam, LightParam, LightingState, MaterialParam};
pub use lists::UnpackState;
pub use matrix::{MatrixMode, MatrixStack};
pub use multisample::SampleCoverage;
pub use pixels::{
    zoom_span, CopyPixelsType, PixelDataType, PixelGlState, PixelMap, PixelTransfer,
    PixelTransferParam, StoreModes, MAX_PIXEL_MAP,
};
pub use queries::{QueryState, QueryTarget};
pub use raster::{bitmap_layout, limits, PointParam, RasterCap, RasterGlState};
pub use select::{FeedbackToken, FeedbackType, RenderMode, SelectState, MAX_NAME_STACK_DEPTH};
pub use shadow::{CopyFormat, PolygonOffsetState};
pub use state::{Cap, GlState, HintMode, HintTarget, UnitState};
pub use stencil::StencilGlState;
pub use texgen::{TexGenCoord, TexGenFunction, TexGenParam, TexGenState};
pub use textures::{TexEnvParam, TexParam, TextureTarget};

use parvo::framebuffer::Clear;
use parvo::pipeline::{
    BlendFactor, CompareFunc, CullFace, DrawState, FrontFace, NormalMode, Primitive, ShadeModel,
    VertexInput,
};
use parvo::texture::{PixelFormat, PixelType, Texture};
use parvo::{Framebuffer, MAX_TEXTURE_SIZE, MAX_TEXTURE_UNITS};
use std::collections::{HashMap, HashSet};
use std::sync::Arc;

/// Which buffers glClear clears.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct ClearMask {
    /// GL_COLOR_BUFFER_BIT.
    pub color: bool,
    /// GL_STENCIL_BUFFER_BIT.
    pub stencil: bool,
    /// GL_ACCUM_BUFFER_BIT.
    pub accum: bool,
    /// GL_DEPTH_BUFFER_BIT.
    pub depth: bool,
}

impl ClearMask {
    /// GL_COLOR_BUFFER_BIT.
    pub const COLOR: ClearMask = ClearMask {
        color: true,
        depth: false,
        stencil: false,
        accum: false,
    };
    /// GL_DEPTH_BUFFER_BIT.
    pub const DEPTH: ClearMask = ClearMask {
        color: false,
        depth: true,
        stencil: false,
        accum: false,
    };
    /// GL_STENCIL_BUFFER_BIT.
    pub const STENCIL: ClearMask = ClearMask {
        color: false,
        depth: false,
        stencil: true,
        accum: false,
    };
    /// GL_ACCUM_BUFFER_BIT.
    pub const ACCUM: ClearMask = ClearMask {
        color: false,
        depth: false,
        stencil: false,
        accum: true,
    };
}

impl std::ops::BitOr for ClearMask {
    type Output = ClearMask;
    fn bitor(self, o: ClearMask) -> ClearMask {
        ClearMask {
            color: self.color || o.color,
            depth: self.depth || o.depth,
            stencil: self.stencil || o.stencil,
            accum: self.accum || o.accum,
        }
    }
}

/// The largest viewport side (GL_MAX_VIEWPORT_DIMS).
pub const MAX_VIEWPORT_DIMS: i32 = MAX_TEXTURE_SIZE as i32;

/// An OpenGL 1.x rendering context with its own colour and depth buffers.
#[derive(Debug, Clone)]
pub struct Context {
    state: GlState,
    framebuffer: Framebuffer,
    error: Option<GlError>,
    textures: HashMap<u32, Arc<Texture>>,
    /// The cube maps, by name (0: the default cube map). A name other than
    /// 0 names a 2D texture in `textures` or a cube map here, never both:
    /// a texture's target is fixed by its first bind.
    cube_textures: HashMap<u32, Arc<Texture>>,
    /// The 1D textures and the 3D textures, by name, kept as the cube maps
    /// are (0: each target's default texture).
    textures_1d: HashMap<u32, Arc<Texture>>,
    textures_3d: HashMap<u32, Arc<Texture>>,
    next_texture_name: u32,
    /// Names returned by glGenTextures and not yet bound.
    reserved_names: HashSet<u32>,
    /// Vertices of the open glBegin, and its mode.
    begin: Option<(Primitive, Vec<VertexInput>)>,
    /// A vertex buffer kept between draws (glBegin's, the arrays').
    spare_vertices: Vec<VertexInput>,
    /// The edge flags of the open glBegin's vertices (or of an array
    /// draw's), one per vertex.
    edge_flags: Vec<bool>,
    /// An index buffer kept between draws (rebased glDrawElements indices).
    spare_indices: Vec<u32>,
    /// Whether the context has a depth buffer ([`Context::set_depth_buffer`]).
    depth_buffer: bool,
    /// Whether the context has a stencil buffer (`context/stencil.rs`).
    stencil_buffer: bool,
    /// The accumulation buffer, if the context has one (`context/accum.rs`).
    accum: Option<parvo::accum::AccumBuffer>,
    /// The display lists of the Rust API (`context/lists.rs`).
    lists: crate::lists::DisplayLists<Context>,
    /// glPushAttrib's stack (`context/attrib.rs`).
    attrib_stack: Vec<attrib::Pushed>,
    /// glRenderMode, the name stack and the selection and feedback buffers.
    select: SelectState,
    /// GL_TEXTURE_PRIORITY of the textures given one (glPrioritizeTextures).
    priorities: HashMap<u32, f32>,
}

impl Context {
    /// A context drawing into a new `width` x `height` framebuffer, with GL's
    /// initial state (the viewport and scissor cover the framebuffer).
    pub fn new(width: u32, height: u32) -> Result<Context, parvo::Error> {
        let framebuffer = Framebuffer::new(width, height)?;
        let mut textures = HashMap::new();
        textures.insert(0, Arc::new(Texture::new()));
        Ok(Context {
            state: GlState::new(width as i32, height as i32),
            framebuffer,
            error: None,
            textures,
            cube_textures: HashMap::from([(0, Arc::new(Texture::new_cube()))]),
            textures_1d: HashMap::from([(0, Arc::new(Texture::new_1d()))]),
            textures_3d: HashMap::from([(0, Arc::new(Texture::new_3d()))]),
            next_texture_name: 1,
            reserved_names: HashSet::new(),
            begin: None,
            spare_vertices: Vec::new(),
            edge_flags: Vec::new(),
            spare_indices: Vec::new(),
            depth_buffer: true,
            stencil_buffer: true,
            accum: None,
            lists: Default::default(),
            attrib_stack: Vec::new(),
            select: SelectState::default(),
            priorities: HashMap::new(),
        })
    }

    /// Replaces the framebuffer with a new one of `width` x `height`
    /// (cleared), keeping all other state.
    pub fn resize(&mut self, width: u32, height: u32) -> Result<(), parvo::Error> {
        self.framebuffer = Framebuffer::new(width, height)?;
        if self.accum.is_some() {
            self.accum = Some(parvo::accum::AccumBuffer::new(width, height)?);
        }
        Ok(())
    }

    /// Gives the context a depth buffer or takes it away. Without one, as
    /// GL 1.5 §4.1.5 says of a framebuffer with no depth buffer, the depth
    /// test always passes and nothing is written to depth: a host that
    /// offers contexts without depth (OSMesa with OSMESA_DEPTH_BITS 0)
    /// turns it off. A new context has one.
    pub fn set_depth_buffer(&mut self, present: bool) {
        self.depth_buffer = present;
    }

    /// The framebuffer drawn into.
    pub fn framebuffer(&self) -> &Framebuffer {
        &self.framebuffer
    }

    /// The framebuffer, mutable: for a host that shares its pixels with
    /// other memory (the C ABI loads an OSMesa buffer into it).
    pub fn framebuffer_mut(&mut self) -> &mut Framebuffer {
        &mut self.framebuffer
    }

    /// Records `e` as glGetError will report it, unless an error is already
    /// pending (GL keeps the first). For errors found outside the Context,
    /// such as a C enum value that names no Rust variant.
    pub fn record_error(&mut self, e: GlError) {
        self.error.get_or_insert(e);
    }

    /// The current state, as the glGet commands report it.
    pub fn state(&self) -> &GlState {
        &self.state
    }

    /// glGetError: the first error recorded since the last call, if any.
    pub fn get_error(&mut self) -> Option<GlError> {
        self.error.take()
    }

    /// Records `r`'s error if no error is pending, and passes `r` on.
    fn record<T>(&mut self, r: GlResult<T>) -> GlResult<T> {
        if let Err(e) = &r {
            self.error.get_or_insert(*e);
        }
        r
    }

    /// Runs a command that is not allowed between glBegin and glEnd.
    fn command<T>(&mut self, f: impl FnOnce(&mut Self) -> GlResult<T>) -> GlResult<T> {
        let r = if self.begin.is_some() {
            Err(GlError::InvalidOperation)
        } else {
            f(self)
        };
        self.record(r)
    }

    /// Whether a glBegin is open.
    pub fn in_begin(&self) -> bool {
        self.begin.is_some()
    }

    fn set_cap(&mut self, cap: Cap, on: bool) {
        let s = &mut self.state;
        match cap {
            Cap::Texture2D => s.units[s.active_unit].texture_2d = on,
            Cap::Texture1D => s.units[s.active_unit].texture_1d = on,
            Cap::Texture3D => s.units[s.active_unit].texture_3d = on,
            Cap::TextureCubeMap => s.units[s.active_unit].texture_cube_map = on,
            Cap::TextureCubeMapSeamless => s.seamless_cube_map = on,
            Cap::TextureGen(k) => s.units[s.active_unit].texgen[k.index()].enabled = on,
            Cap::Normalize => s.normalize = on,
            Cap::RescaleNormal => s.rescale_normal = on,
            Cap::DepthTest => s.depth_test = on,
            Cap::CullFace => s.cull_enabled = on,
            Cap::Blend => s.blend_enabled = on,
            Cap::AlphaTest => s.alpha_test = on,
            Cap::ScissorTest => s.scissor_test = on,
            Cap::Dither => s.dither = on,
            Cap::PolygonOffsetFill => s.polygon_offset.fill = on,
            Cap::PolygonOffsetLine => s.polygon_offset.line = on,
            Cap::PolygonOffsetPoint => s.polygon_offset.point = on,
            Cap::Raster(r) => s.raster.set(r, on),
            Cap::FragOps(f) => s.fragops.set(f, on),
            Cap::StencilTest => s.stencil.enabled = on,
            Cap::ClipPlane(i) => s.clip_planes.enabled[i] = on,
            Cap::Eval(e) => s.eval.set(e, on),
            Cap::Lighting | Cap::Light(_) | Cap::ColorMaterial | Cap::PerPixelLighting => {
                s.lighting.set_cap(cap, on, s.color)
            }
        }
    }

    /// glEnable.
    pub fn enable(&mut self, cap: Cap) -> GlResult {
        self.command(|c| {
            c.set_cap(cap.check()?, true);
            Ok(())
        })
    }

    /// glDisable.
    pub fn disable(&mut self, cap: Cap) -> GlResult {
        self.command(|c| {
            c.set_cap(cap.check()?, false);
            Ok(())
        })
    }

    /// glIsEnabled.
    pub fn is_enabled(&mut self, cap: Cap) -> GlResult<bool> {
        self.command(|c| {
            let s = &c.state;
            Ok(match cap.check()? {
                Cap::Texture2D => s.units[s.active_unit].texture_2d,
                Cap::Texture1D => s.units[s.active_unit].texture_1d,
                Cap::Texture3D => s.units[s.active_unit].texture_3d,
                Cap::TextureCubeMap => s.units[s.active_unit].texture_cube_map,
                Cap::TextureCubeMapSeamless => s.seamless_cube_map,
                Cap::TextureGen(k) => s.units[s.active_unit].texgen[k.index()].enabled,
                Cap::Normalize => s.normalize,
                Cap::RescaleNormal => s.rescale_normal,
                Cap::DepthTest => s.depth_test,
                Cap::CullFace => s.cull_enabled,
                Cap::Blend => s.blend_enabled,
                Cap::AlphaTest => s.alpha_test,
                Cap::ScissorTest => s.scissor_test,
                Cap::Dither => s.dither,
                Cap::PolygonOffsetFill => s.polygon_offset.fill,
                Cap::PolygonOffsetLine => s.polygon_offset.line,
                Cap::PolygonOffsetPoint => s.polygon_offset.point,
                Cap::Raster(r) => s.raster.enabled(r),
                Cap::FragOps(f) => s.fragops.enabled(f),
                Cap::StencilTest => s.stencil.enabled,
                Cap::ClipPlane(i) => s.clip_planes.enabled[i],
                Cap::Eval(e) => s.eval.enabled(e),
                Cap::Lighting | Cap::Light(_) | Cap::ColorMaterial | Cap::PerPixelLighting => {
                    s.lighting.is_enabled(cap)
                }
            })
        })
    }

    /// glHint.
    pub fn hint(&mut self, target: HintTarget, mode: HintMode) -> GlResult {
        self.command(|c| {
            if target == HintTarget::PerspectiveCorrection {
                c.state.perspective_hint = mode;
            }
            if target == HintTarget::Other(crate::gl::GL_FOG_HINT) {
                c.state.fragops.fog.hint = mode;
            }
            Ok(())
        })
    }

    /// glDepthFunc.
    pub fn depth_func(&mut self, func: CompareFunc) -> GlResult {
        self.command(|c| {
            c.state.depth_func = func;
            Ok(())
        })
    }

    /// glDepthMask.
    pub fn depth_mask(&mut self, write: bool) -> GlResult {
        self.command(|c| {
            c.state.depth_mask = write;
            Ok(())
        })
    }

    /// glClearDepth (clamped to [0, 1]).
    pub fn clear_depth(&mut self, depth: f64) -> GlResult {
        self.command(|c| {
            c.state.clear_depth = clamp01(depth as f32);
            Ok(())
        })
    }

    /// glDepthRange (each clamped to [0, 1]).
    pub fn depth_range(&mut self, near: f64, far: f64) -> GlResult {
        self.command(|c| {
            c.state.depth_range = [clamp01(near as f32), clamp01(far as f32)];
            Ok(())
        })
    }

    /// glClearColor (each component clamped to [0, 1]).
    pub fn clear_color(&mut self, r: f32, g: f32, b: f32, a: f32) -> GlResult {
        self.command(|c| {
            c.state.clear_color = [r, g, b, a].map(clamp01);
            Ok(())
        })
    }

    /// glColorMask.
    pub fn color_mask(&mut self, r: bool, g: bool, b: bool, a: bool) -> GlResult {
        self.command(|c| {
            c.state.color_mask = [r, g, b, a];
            Ok(())
        })
    }

    /// glViewport: GL_INVALID_VALUE for a negative width or height; sides
    /// clamp to GL_MAX_VIEWPORT_DIMS.
    pub fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32) -> GlResult {
        self.command(|c| {
            if width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            c.state.viewport = [
                x,
                y,
                width.min(MAX_VIEWPORT_DIMS),
                height.min(MAX_VIEWPORT_DIMS),
            ];
            Ok(())
        })
    }

    /// glScissor: GL_INVALID_VALUE for a negative width or height.
    pub fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32) -> GlResult {
        self.command(|c| {
            if width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            c.state.scissor = [x, y, width, height];
            Ok(())
        })
    }

    /// glCullFace.
    pub fn cull_face(&mut self, face: CullFace) -> GlResult {
        self.command(|c| {
            c.state.cull_face = face;
            Ok(())
        })
    }

    /// glFrontFace.
    pub fn front_face(&mut self, face: FrontFace) -> GlResult {
        self.command(|c| {
            c.state.front_face = face;
            Ok(())
        })
    }

    /// glShadeModel.
    pub fn shade_model(&mut self, model: ShadeModel) -> GlResult {
        self.command(|c| {
            c.state.shade_model = model;
            Ok(())
        })
    }

    /// glAlphaFunc (the reference is clamped to [0, 1]).
    pub fn alpha_func(&mut self, func: CompareFunc, reference: f32) -> GlResult {
        self.command(|c| {
            c.state.alpha_func = (func, clamp01(reference));
            Ok(())
        })
    }

    /// glBlendFunc: GL_SRC_ALPHA_SATURATE is a source factor only
    /// (GL_INVALID_ENUM as a destination factor, GL 1.5 §4.1.7).
    pub fn blend_func(&mut self, src: BlendFactor, dst: BlendFactor) -> GlResult {
        self.command(|c| {
            if dst == BlendFactor::SrcAlphaSaturate {
                return Err(GlError::InvalidEnum);
            }
            let b = &mut c.state.blend;
            (b.src, b.dst, b.src_alpha, b.dst_alpha) = (src, dst, src, dst);
            Ok(())
        })
    }

    /// glPixelStorei for the unpack (`pack = false`) or pack modes:
    /// `alignment` must be 1, 2, 4 or 8 and the others non-negative.
    pub fn pixel_store(&mut self, pack: bool, param: PixelStoreParam, value: i32) -> GlResult {
        self.command(|c| {
            let store = if pack {
                &mut c.state.pack
            } else {
                &mut c.state.unpack
            };
            match param {
                PixelStoreParam::Alignment => {
                    if ![1, 2, 4, 8].contains(&value) {
                        return Err(GlError::InvalidValue);
                    }
                    store.alignment = value as u32;
                }
                PixelStoreParam::SwapBytes | PixelStoreParam::LsbFirst => {
                    let modes = if pack {
                        &mut c.state.pixels.pack_modes
                    } else {
                        &mut c.state.pixels.unpack_modes
                    };
                    if param == PixelStoreParam::SwapBytes {
                        modes.swap_bytes = value != 0;
                    } else {
                        modes.lsb_first = value != 0;
                    }
                }
                _ if value < 0 => return Err(GlError::InvalidValue),
                PixelStoreParam::ImageHeight | PixelStoreParam::SkipImages => {
                    let modes = if pack {
                        &mut c.state.pixels.pack_modes
                    } else {
                        &mut c.state.pixels.unpack_modes
                    };
                    if param == PixelStoreParam::ImageHeight {
                        modes.image_height = value as u32;
                    } else {
                        modes.skip_images = value as u32;
                    }
                }
                PixelStoreParam::RowLength => store.row_length = value as u32,
                PixelStoreParam::SkipRows => store.skip_rows = value as u32,
                PixelStoreParam::SkipPixels => store.skip_pixels = value as u32,
            }
            Ok(())
        })
    }

    /// glClear, honouring the colour mask and the scissor test.
    pub fn clear(&mut self, mask: ClearMask) -> GlResult {
        self.command(|c| {
            if !c.rendering() {
                // GL_SELECT and GL_FEEDBACK modes write no pixels (Mesa's
                // behaviour too).
                return Ok(());
            }
            let s = &c.state;
            let clear = Clear {
                color: (mask.color && s.color_buffers.draws_color()).then_some(s.clear_color),
                color_mask: s.color_mask,
                depth: (mask.depth && s.depth_mask).then_some(s.clear_depth),
                scissor: s.scissor_test.then_some(s.scissor),
            };
            c.framebuffer.clear(&clear);
            if mask.stencil && c.stencil_buffer {
                let st = &s.stencil;
                c.framebuffer
                    .clear_stencil(st.clear as u8, st.write_mask as u8, clear.scissor);
            }
            if mask.accum {
                if let Some(acc) = c.accum.as_mut() {
                    acc.clear(s.clear_accum, clear.scissor);
                }
            }
            Ok(())
        })
    }

    /// glReadPixels into `out` with the pack modes: the same as
    /// [`Context::read_pixels_as`] (pixel transfer, GL_PACK_SWAP_BYTES,
    /// every format and type). GL_INVALID_VALUE for a negative size,
    /// GL_INVALID_OPERATION if `out` is too short.
    #[allow(clippy::too_many_arguments)]
    pub fn read_pixels(
        &mut self,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        format: PixelFormat,
        ty: PixelType,
        out: &mut [u8],
    ) -> GlResult {
        self.read_pixels_as(x, y, width, height, format, ty, out)
    }

    /// glFinish / glFlush: parvo draws synchronously, so every command has
    /// completed when it returns.
    pub fn finish(&mut self) -> GlResult {
        self.command(|_| Ok(()))
    }

    /// Resolves the state of a draw.
    fn draw_state(&self) -> DrawState {
        let s = &self.state;
        let [vx, vy, vw, vh] = s.viewport;
        let mut d = DrawState::new(vw, vh);
        d.viewport.x = vx;
        d.viewport.y = vy;
        d.viewport.near = s.depth_range[0];
        d.viewport.far = s.depth_range[1];
        d.transforms.modelview = s.modelview.top();
        d.transforms.projection = s.projection.top();
        for u in 0..MAX_TEXTURE_UNITS {
            d.transforms.texture[u] = s.units[u].matrix.top();
        }
        d.cull = s.cull_enabled.then_some(s.cull_face);
        d.front_face = s.front_face;
        d.shade_model = s.shade_model;
        d.perspective_correct = s.perspective_hint != HintMode::Fastest;
        d.depth_test = s.depth_test.then_some(s.depth_func);
        d.depth_write = s.depth_mask;
        if !self.depth_buffer {
            (d.depth_test, d.depth_write) = (None, false);
        }
        d.alpha_test = s.alpha_test.then_some(s.alpha_func);
        d.blend = s.blend_enabled.then_some(s.blend);
        s.fragops.resolve(&mut d);
        // GL 1.5 §4.2.1: with glDrawBuffer(GL_NONE) no colour is written.
        d.color_mask = if s.color_buffers.draws_color() {
            s.color_mask
        } else {
            [false; 4]
        };
        s.stencil.resolve_into(&mut d, self.stencil_buffer);
        d.clip_planes = s.clip_planes.resolve();
        d.raster = s.raster.resolve();
        d.scissor = s.scissor_test.then_some(s.scissor);
        d.polygon_offset = s.polygon_offset.for_fill();
        d.lighting = s.lighting.resolve();
        // GL 1.5 §2.11.3: GL_NORMALIZE makes rescaling moot.
        d.normal_mode = if s.normalize {
            NormalMode::Normalize
        } else if s.rescale_normal {
            NormalMode::Rescale
        } else {
            NormalMode::AsGiven
        };
        d.seamless_cube_map = s.seamless_cube_map;
        d.count_samples = s.queries.counting();
        for (u, unit) in s.units.iter().enumerate() {
            d.texgen[u] = texgen::resolve(&unit.texgen);
            // GL 1.5 §3.8.15: the cube map target wins over the 3D one,
            // which wins over the 2D one, which wins over the 1D one.
            let tex = if unit.texture_cube_map {
                self.cube_textures.get(&unit.cube_binding)
            } else if unit.texture_3d {
                self.textures_3d.get(&unit.binding_3d)
            } else if unit.texture_2d {
                self.textures.get(&unit.binding)
            } else if unit.texture_1d {
                self.textures_1d.get(&unit.binding_1d)
            } else {
                None
            };
            let Some(tex) = tex else {
                continue;
            };
            // GL 1.5 §3.8.10: an incomplete texture disables its unit.
            if tex.is_complete() {
                d.units[u] = Some(parvo::pipeline::TextureUnit {
                    texture: Arc::clone(tex),
                    env: unit.env,
                });
            }
        }
        d
    }

    /// Draws `vertices` as `mode` with the current state and the edge
    /// flags in `self.edge_flags`.
    fn draw(&mut self, mode: Primitive, vertices: &[VertexInput]) {
        let d = self.draw_state();
        self.draw_with(&d, mode, vertices);
    }

    /// [`Context::draw`] with the draw's state already resolved.
    fn draw_with(&mut self, d: &DrawState, mode: Primitive, vertices: &[VertexInput]) {
        if !self.rendering() {
            return self.sink_draw(d, mode, vertices, None);
        }
        parvo::pipeline::draw_flagged(&mut self.framebuffer, d, mode, vertices, &self.edge_flags);
    }
}

/// A parameter of glPixelStorei.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PixelStoreParam {
    /// GL_*_ALIGNMENT.
    Alignment,
    /// GL_*_ROW_LENGTH.
    RowLength,
    /// GL_*_SKIP_ROWS.
    SkipRows,
    /// GL_*_SKIP_PIXELS.
    SkipPixels,
    /// GL_*_SWAP_BYTES (any non-zero value is GL_TRUE).
    SwapBytes,
    /// GL_*_LSB_FIRST (any non-zero value is GL_TRUE).
    LsbFirst,
    /// GL_*_IMAGE_HEIGHT.
    ImageHeight,
    /// GL_*_SKIP_IMAGES.
    SkipImages,
}

/// Clamps to [0, 1], NaN to 0.
fn clamp01(v: f32) -> f32 {
    if v.is_nan() {
        0.0
    } else {
        v.clamp(0.0, 1.0)
    }
}
