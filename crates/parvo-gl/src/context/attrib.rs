//! The server attribute stack (GL 1.5 §6.1.14, tables 6.5–6.36):
//! glPushAttrib and glPopAttrib over the attribute groups parvo keeps.
//!
//! A push saves the whole state beside its mask; a pop copies back, group
//! by group, only the fields of the groups the mask named. Groups parvo
//! has no state for (accumulation, stencil, evaluators, multisample) are
//! accepted and restore nothing; GL_TEXTURE_BIT restores each unit's
//! enables, bindings, environment and texture-coordinate generation (not
//! the parameters of the bound texture objects).

use super::{Context, GlError, GlResult, GlState};

/// The deepest attribute stack (GL_MAX_ATTRIB_STACK_DEPTH).
pub const MAX_ATTRIB_STACK_DEPTH: usize = 16;

/// A mask of attribute groups (GL 1.5 table 6.5's bits, GL's values).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct AttribMask(pub u32);

impl AttribMask {
    /// GL_CURRENT_BIT.
    pub const CURRENT: u32 = 0x0000_0001;
    /// GL_POINT_BIT.
    pub const POINT: u32 = 0x0000_0002;
    /// GL_LINE_BIT.
    pub const LINE: u32 = 0x0000_0004;
    /// GL_POLYGON_BIT.
    pub const POLYGON: u32 = 0x0000_0008;
    /// GL_POLYGON_STIPPLE_BIT.
    pub const POLYGON_STIPPLE: u32 = 0x0000_0010;
    /// GL_PIXEL_MODE_BIT.
    pub const PIXEL_MODE: u32 = 0x0000_0020;
    /// GL_LIGHTING_BIT.
    pub const LIGHTING: u32 = 0x0000_0040;
    /// GL_FOG_BIT.
    pub const FOG: u32 = 0x0000_0080;
    /// GL_DEPTH_BUFFER_BIT.
    pub const DEPTH_BUFFER: u32 = 0x0000_0100;
    /// GL_ACCUM_BUFFER_BIT.
    pub const ACCUM_BUFFER: u32 = 0x0000_0200;
    /// GL_STENCIL_BUFFER_BIT.
    pub const STENCIL_BUFFER: u32 = 0x0000_0400;
    /// GL_VIEWPORT_BIT.
    pub const VIEWPORT: u32 = 0x0000_0800;
    /// GL_TRANSFORM_BIT.
    pub const TRANSFORM: u32 = 0x0000_1000;
    /// GL_ENABLE_BIT.
    pub const ENABLE: u32 = 0x0000_2000;
    /// GL_COLOR_BUFFER_BIT.
    pub const COLOR_BUFFER: u32 = 0x0000_4000;
    /// GL_HINT_BIT.
    pub const HINT: u32 = 0x0000_8000;
    /// GL_LIST_BIT.
    pub const LIST: u32 = 0x0002_0000;
    /// GL_TEXTURE_BIT.
    pub const TEXTURE: u32 = 0x0004_0000;
    /// GL_SCISSOR_BIT.
    pub const SCISSOR: u32 = 0x0008_0000;
    /// GL_MULTISAMPLE_BIT.
    pub const MULTISAMPLE: u32 = 0x2000_0000;
    /// GL_ALL_ATTRIB_BITS.
    pub const ALL: u32 = 0xFFFF_FFFF;

    fn has(self, bit: u32) -> bool {
        self.0 & bit != 0
    }
}

/// One pushed entry: the mask and the state when pushed.
#[derive(Debug, Clone)]
pub(crate) struct Pushed {
    mask: AttribMask,
    state: Box<GlState>,
    list_base: u32,
}

impl Context {
    /// glPushAttrib: saves the groups of `mask`. GL_STACK_OVERFLOW when
    /// [`MAX_ATTRIB_STACK_DEPTH`] entries are pushed, GL_INVALID_OPERATION
    /// inside glBegin/glEnd.
    pub fn push_attrib(&mut self, mask: AttribMask) -> GlResult {
        self.command(|c| {
            if c.attrib_stack.len() >= MAX_ATTRIB_STACK_DEPTH {
                return Err(GlError::StackOverflow);
            }
            c.attrib_stack.push(Pushed {
                mask,
                state: Box::new(c.state.clone()),
                list_base: c.lists.base(),
            });
            Ok(())
        })
    }

    /// glPopAttrib: restores the groups of the last push, and returns its
    /// mask. GL_STACK_UNDERFLOW on an empty stack, GL_INVALID_OPERATION
    /// inside glBegin/glEnd.
    pub fn pop_attrib(&mut self) -> GlResult<AttribMask> {
        self.command(|c| {
            let p = c.attrib_stack.pop().ok_or(GlError::StackUnderflow)?;
            restore(&mut c.state, &p.state, p.mask);
            if p.mask.has(AttribMask::LIST) {
                c.lists.set_base(p.list_base);
            }
            // A texture deleted since the push is not bound again.
            let (textures, cubes) = (&c.textures, &c.cube_textures);
            for u in c.state.units.iter_mut() {
                if !textures.contains_key(&u.binding) {
                    u.binding = 0;
                }
                if !cubes.contains_key(&u.cube_binding) {
                    u.cube_binding = 0;
                }
            }
            Ok(p.mask)
        })
    }

    /// GL_ATTRIB_STACK_DEPTH.
    pub fn attrib_stack_depth(&self) -> usize {
        self.attrib_stack.len()
    }
}

/// Copies the groups of `mask` from `saved` into `s`.
fn restore(s: &mut GlState, saved: &GlState, mask: AttribMask) {
    let o = saved;
    if mask.has(AttribMask::CURRENT) {
        s.color = o.color;
        s.normal = o.normal;
        s.tangent = o.tangent;
        for (u, ou) in s.units.iter_mut().zip(&o.units) {
            u.texcoord = ou.texcoord;
        }
        s.raster.edge_flag = o.raster.edge_flag;
        s.pixels.raster_pos = o.pixels.raster_pos;
        s.fragops.secondary_color = o.fragops.secondary_color;
        s.fragops.fog.coord = o.fragops.fog.coord;
        s.color_index.current = o.color_index.current;
    }
    if mask.has(AttribMask::POINT) {
        s.raster.point_size = o.raster.point_size;
        s.raster.point_smooth = o.raster.point_smooth;
        s.raster.point = o.raster.point;
    }
    if mask.has(AttribMask::LINE) {
        s.raster.line_width = o.raster.line_width;
        s.raster.line_smooth = o.raster.line_smooth;
        s.raster.line_stipple = o.raster.line_stipple;
        s.raster.stipple_factor = o.raster.stipple_factor;
        s.raster.stipple_pattern = o.raster.stipple_pattern;
    }
    if mask.has(AttribMask::POLYGON) {
        s.cull_enabled = o.cull_enabled;
        s.cull_face = o.cull_face;
        s.front_face = o.front_face;
        s.raster.polygon_mode = o.raster.polygon_mode;
        s.raster.polygon_stipple = o.raster.polygon_stipple;
        s.polygon_offset = o.polygon_offset;
    }
    if mask.has(AttribMask::POLYGON_STIPPLE) {
        s.raster.stipple_rows = o.raster.stipple_rows;
    }
    if mask.has(AttribMask::PIXEL_MODE) {
        s.color_buffers.read = o.color_buffers.read;
        s.pixels.zoom = o.pixels.zoom;
        s.pixels.transfer = o.pixels.transfer.clone();
    }
    if mask.has(AttribMask::LIGHTING) {
        s.lighting = o.lighting.clone();
        s.shade_model = o.shade_model;
    }
    if mask.has(AttribMask::FOG) {
        let coord = s.fragops.fog.coord;
        let hint = s.fragops.fog.hint;
        s.fragops.fog = o.fragops.fog.clone();
        s.fragops.fog.coord = coord;
        s.fragops.fog.hint = hint;
    }
    if mask.has(AttribMask::DEPTH_BUFFER) {
        s.depth_test = o.depth_test;
        s.depth_func = o.depth_func;
        s.clear_depth = o.clear_depth;
        s.depth_mask = o.depth_mask;
    }
    if mask.has(AttribMask::ACCUM_BUFFER) {
        s.clear_accum = o.clear_accum;
    }
    if mask.has(AttribMask::STENCIL_BUFFER) {
        s.stencil = o.stencil;
    }
    if mask.has(AttribMask::VIEWPORT) {
        s.viewport = o.viewport;
        s.depth_range = o.depth_range;
    }
    if mask.has(AttribMask::TRANSFORM) {
        s.matrix_mode = o.matrix_mode;
        s.normalize = o.normalize;
        s.rescale_normal = o.rescale_normal;
        s.clip_planes = o.clip_planes;
    }
    if mask.has(AttribMask::ENABLE) {
        s.alpha_test = o.alpha_test;
        s.blend_enabled = o.blend_enabled;
        s.cull_enabled = o.cull_enabled;
        s.depth_test = o.depth_test;
        s.dither = o.dither;
        s.normalize = o.normalize;
        s.rescale_normal = o.rescale_normal;
        s.scissor_test = o.scissor_test;
        s.seamless_cube_map = o.seamless_cube_map;
        s.polygon_offset.fill = o.polygon_offset.fill;
        s.polygon_offset.line = o.polygon_offset.line;
        s.polygon_offset.point = o.polygon_offset.point;
        s.raster.point_smooth = o.raster.point_smooth;
        s.raster.line_smooth = o.raster.line_smooth;
        s.raster.line_stipple = o.raster.line_stipple;
        s.raster.polygon_stipple = o.raster.polygon_stipple;
        s.lighting.enabled = o.lighting.enabled;
        s.lighting.light_enabled = o.lighting.light_enabled;
        s.lighting.color_material_enabled = o.lighting.color_material_enabled;
        s.lighting.per_pixel = o.lighting.per_pixel;
        s.fragops.logic_op_enabled = o.fragops.logic_op_enabled;
        s.fragops.color_sum = o.fragops.color_sum;
        s.fragops.fog.enabled = o.fragops.fog.enabled;
        s.stencil.enabled = o.stencil.enabled;
        s.clip_planes.enabled = o.clip_planes.enabled;
        for (u, ou) in s.units.iter_mut().zip(&o.units) {
            u.texture_2d = ou.texture_2d;
            u.texture_cube_map = ou.texture_cube_map;
            for (g, og) in u.texgen.iter_mut().zip(&ou.texgen) {
                g.enabled = og.enabled;
            }
        }
    }
    if mask.has(AttribMask::COLOR_BUFFER) {
        s.alpha_test = o.alpha_test;
        s.alpha_func = o.alpha_func;
        s.blend_enabled = o.blend_enabled;
        s.blend = o.blend;
        s.dither = o.dither;
        s.fragops.logic_op_enabled = o.fragops.logic_op_enabled;
        s.fragops.logic_op = o.fragops.logic_op;
        s.clear_color = o.clear_color;
        s.color_mask = o.color_mask;
        s.color_buffers.draw = o.color_buffers.draw;
        s.color_index.clear = o.color_index.clear;
        s.color_index.write_mask = o.color_index.write_mask;
    }
    if mask.has(AttribMask::HINT) {
        s.perspective_hint = o.perspective_hint;
        s.fragops.fog.hint = o.fragops.fog.hint;
    }
    if mask.has(AttribMask::TEXTURE) {
        s.active_unit = o.active_unit;
        for (u, ou) in s.units.iter_mut().zip(&o.units) {
            u.texture_2d = ou.texture_2d;
            u.texture_cube_map = ou.texture_cube_map;
            u.binding = ou.binding;
            u.cube_binding = ou.cube_binding;
            u.env = ou.env;
            u.texgen = ou.texgen;
        }
    }
    if mask.has(AttribMask::SCISSOR) {
        s.scissor_test = o.scissor_test;
        s.scissor = o.scissor;
    }
    if mask.has(AttribMask::MULTISAMPLE) {
        s.sample_coverage = o.sample_coverage;
    }
}

impl Context {
    /// The pack modes of glPixelStore, in the shape of the unpack state
    /// (for glPushClientAttrib's GL_CLIENT_PIXEL_STORE_BIT).
    pub fn pack_state(&self) -> super::UnpackState {
        super::UnpackState {
            store: self.state.pack,
            modes: self.state.pixels.pack_modes,
        }
    }

    /// Replaces the pack modes of glPixelStore.
    pub fn set_pack_state(&mut self, pack: super::UnpackState) {
        self.state.pack = pack.store;
        self.state.pixels.pack_modes = pack.modes;
    }
}
