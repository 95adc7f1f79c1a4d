//! Point, line and polygon rasterization state (GL 1.5 §3.3–3.5):
//! glPointSize, glPointParameter, glLineWidth, glLineStipple,
//! glPolygonMode, glPolygonStipple and glEdgeFlag.

use super::{Context, GlError, GlResult};
use parvo::pipeline::lines::{MAX_ALIASED_SIZE, MIN_SMOOTH_SIZE, SMOOTH_GRANULARITY};
use parvo::pipeline::{CullFace, PointParams, PolygonMode, RasterState};
use parvo::raster::line::LineStipple;
use parvo::texture::PixelStore;

/// A capability of points, lines and polygons (glEnable).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RasterCap {
    /// GL_POINT_SMOOTH.
    PointSmooth,
    /// GL_LINE_SMOOTH.
    LineSmooth,
    /// GL_LINE_STIPPLE.
    LineStipple,
    /// GL_POLYGON_STIPPLE.
    PolygonStipple,
}

/// A parameter of glPointParameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PointParam {
    /// GL_POINT_SIZE_MIN (one value, ≥ 0).
    SizeMin,
    /// GL_POINT_SIZE_MAX (one value, ≥ 0).
    SizeMax,
    /// GL_POINT_FADE_THRESHOLD_SIZE (one value, ≥ 0).
    FadeThreshold,
    /// GL_POINT_DISTANCE_ATTENUATION (three values a, b, c).
    DistanceAttenuation,
}

/// The implementation's ranges and steps (what glGet reports for
/// GL_ALIASED_POINT_SIZE_RANGE, GL_SMOOTH_POINT_SIZE_RANGE, …).
pub mod limits {
    use super::*;
    /// GL_ALIASED_POINT_SIZE_RANGE and GL_ALIASED_LINE_WIDTH_RANGE.
    pub const ALIASED_RANGE: [f32; 2] = [1.0, MAX_ALIASED_SIZE];
    /// GL_SMOOTH_POINT_SIZE_RANGE (GL_POINT_SIZE_RANGE) and
    /// GL_SMOOTH_LINE_WIDTH_RANGE (GL_LINE_WIDTH_RANGE).
    pub const SMOOTH_RANGE: [f32; 2] = [MIN_SMOOTH_SIZE, MAX_ALIASED_SIZE];
    /// GL_POINT_SIZE_GRANULARITY and GL_LINE_WIDTH_GRANULARITY.
    pub const GRANULARITY: f32 = SMOOTH_GRANULARITY;
}

/// The GL state of points, lines and polygons, as glGet reports it.
#[derive(Debug, Clone, PartialEq)]
pub struct RasterGlState {
    /// glPointSize.
    pub point_size: f32,
    /// GL_POINT_SMOOTH.
    pub point_smooth: bool,
    /// glPointParameter.
    pub point: PointParams,
    /// glLineWidth.
    pub line_width: f32,
    /// GL_LINE_SMOOTH.
    pub line_smooth: bool,
    /// GL_LINE_STIPPLE.
    pub line_stipple: bool,
    /// glLineStipple's factor, clamped to [1, 256] (GL_LINE_STIPPLE_REPEAT).
    pub stipple_factor: i32,
    /// glLineStipple's pattern (GL_LINE_STIPPLE_PATTERN).
    pub stipple_pattern: u16,
    /// glPolygonMode of front faces, then of back faces.
    pub polygon_mode: [PolygonMode; 2],
    /// GL_POLYGON_STIPPLE.
    pub polygon_stipple: bool,
    /// The polygon stipple: row y has bit x set when column x is drawn.
    pub stipple_rows: [u32; 32],
    /// The current edge flag (glEdgeFlag).
    pub edge_flag: bool,
}

impl Default for RasterGlState {
    fn default() -> Self {
        RasterGlState {
            point_size: 1.0,
            point_smooth: false,
            point: PointParams::default(),
            line_width: 1.0,
            line_smooth: false,
            line_stipple: false,
            stipple_factor: 1,
            stipple_pattern: 0xFFFF,
            polygon_mode: [PolygonMode::Fill; 2],
            polygon_stipple: false,
            stipple_rows: [u32::MAX; 32],
            edge_flag: true,
        }
    }
}

impl RasterGlState {
    /// Sets capability `cap`.
    pub(crate) fn set(&mut self, cap: RasterCap, on: bool) {
        match cap {
            RasterCap::PointSmooth => self.point_smooth = on,
            RasterCap::LineSmooth => self.line_smooth = on,
            RasterCap::LineStipple => self.line_stipple = on,
            RasterCap::PolygonStipple => self.polygon_stipple = on,
        }
    }

    /// Whether capability `cap` is on.
    pub(crate) fn enabled(&self, cap: RasterCap) -> bool {
        match cap {
            RasterCap::PointSmooth => self.point_smooth,
            RasterCap::LineSmooth => self.line_smooth,
            RasterCap::LineStipple => self.line_stipple,
            RasterCap::PolygonStipple => self.polygon_stipple,
        }
    }

    /// The engine's state for a draw.
    pub(crate) fn resolve(&self) -> RasterState {
        RasterState {
            point_size: self.point_size,
            point_smooth: self.point_smooth,
            point: self.point,
            line_width: self.line_width,
            line_smooth: self.line_smooth,
            line_stipple: self.line_stipple.then_some(LineStipple {
                factor: self.stipple_factor as u32,
                pattern: self.stipple_pattern,
            }),
            polygon_mode: self.polygon_mode,
            polygon_stipple: self.polygon_stipple.then_some(self.stipple_rows),
        }
    }
}

/// Bytes per row of a 1-bit image `width` bits wide under `store`, and the
/// bytes needed for `height` rows of it (GL 1.5 §3.6.4: GL_BITMAP data).
pub fn bitmap_layout(store: &PixelStore, width: u32, height: u32) -> (usize, usize) {
    let len = if store.row_length > 0 {
        store.row_length
    } else {
        width
    } as usize;
    let a = store.alignment.max(1) as usize;
    let row = a * len.div_ceil(8 * a);
    let skip = store.skip_pixels as usize;
    let needed = (store.skip_rows as usize + height as usize - 1) * row
        + (skip + width as usize).div_ceil(8);
    (row, needed)
}

impl Context {
    /// glPointSize: GL_INVALID_VALUE for a size ≤ 0 (or NaN).
    pub fn point_size(&mut self, size: f32) -> GlResult {
        self.command(|c| {
            if size.is_nan() || size <= 0.0 {
                return Err(GlError::InvalidValue);
            }
            c.state.raster.point_size = size;
            Ok(())
        })
    }

    /// glLineWidth: GL_INVALID_VALUE for a width ≤ 0 (or NaN).
    pub fn line_width(&mut self, width: f32) -> GlResult {
        self.command(|c| {
            if width.is_nan() || width <= 0.0 {
                return Err(GlError::InvalidValue);
            }
            c.state.raster.line_width = width;
            Ok(())
        })
    }

    /// glLineStipple: the factor is clamped to [1, 256].
    pub fn line_stipple(&mut self, factor: i32, pattern: u16) -> GlResult {
        self.command(|c| {
            c.state.raster.stipple_factor = factor.clamp(1, 256);
            c.state.raster.stipple_pattern = pattern;
            Ok(())
        })
    }

    /// glPolygonMode for GL_FRONT, GL_BACK or GL_FRONT_AND_BACK.
    pub fn polygon_mode(&mut self, face: CullFace, mode: PolygonMode) -> GlResult {
        self.command(|c| {
            let m = &mut c.state.raster.polygon_mode;
            match face {
                CullFace::Front => m[0] = mode,
                CullFace::Back => m[1] = mode,
                CullFace::FrontAndBack => *m = [mode; 2],
            }
            Ok(())
        })
    }

    /// glPolygonStipple: the 32x32 1-bit pattern in `data`, unpacked with
    /// the unpack pixel-store state (most significant bit first). Data
    /// shorter than the layout needs is GL_INVALID_OPERATION.
    pub fn polygon_stipple(&mut self, data: &[u8]) -> GlResult {
        self.command(|c| {
            let store = c.state.unpack;
            let lsb = c.state.pixels.unpack_modes.lsb_first;
            let (row, needed) = bitmap_layout(&store, 32, 32);
            if data.len() < needed {
                return Err(GlError::InvalidOperation);
            }
            let mut rows = [0u32; 32];
            for (y, out) in rows.iter_mut().enumerate() {
                let base = (store.skip_rows as usize + y) * row;
                for x in 0..32 {
                    let b = store.skip_pixels as usize + x;
                    let byte = data[base + b / 8];
                    // GL_UNPACK_LSB_FIRST (GL 1.5 §3.6.4) picks the bit order.
                    let bit = if lsb { b % 8 } else { 7 - b % 8 };
                    if (byte >> bit) & 1 == 1 {
                        *out |= 1 << x;
                    }
                }
            }
            c.state.raster.stipple_rows = rows;
            Ok(())
        })
    }

    /// glGetPolygonStipple: the pattern packed into `out` with the pack
    /// pixel-store state (bytes of `out` outside the pattern's bits are
    /// left as they are). A short `out` is GL_INVALID_OPERATION.
    pub fn get_polygon_stipple(&mut self, out: &mut [u8]) -> GlResult {
        self.command(|c| {
            let store = c.state.pack;
            let (row, needed) = bitmap_layout(&store, 32, 32);
            if out.len() < needed {
                return Err(GlError::InvalidOperation);
            }
            for (y, bits) in c.state.raster.stipple_rows.iter().enumerate() {
                let base = (store.skip_rows as usize + y) * row;
                for x in 0..32 {
                    let b = store.skip_pixels as usize + x;
                    let byte = &mut out[base + b / 8];
                    let mask = 1u8 << (7 - b % 8);
                    if (bits >> x) & 1 == 1 {
                        *byte |= mask;
                    } else {
                        *byte &= !mask;
                    }
                }
            }
            Ok(())
        })
    }

    /// glPointParameterfv: GL_INVALID_VALUE for a negative size or
    /// threshold, or too few values.
    pub fn point_parameter(&mut self, pname: PointParam, values: &[f32]) -> GlResult {
        self.command(|c| {
            let p = &mut c.state.raster.point;
            if pname == PointParam::DistanceAttenuation {
                let [a, b, cc] = values
                    .get(..3)
                    .and_then(|v| <[f32; 3]>::try_from(v).ok())
                    .ok_or(GlError::InvalidValue)?;
                p.attenuation = [a, b, cc];
                return Ok(());
            }
            let v = *values.first().ok_or(GlError::InvalidValue)?;
            if v.is_nan() || v < 0.0 {
                return Err(GlError::InvalidValue);
            }
            match pname {
                PointParam::SizeMin => p.size_min = v,
                PointParam::SizeMax => p.size_max = v,
                _ => p.fade_threshold = v,
            }
            Ok(())
        })
    }

    /// glEdgeFlag: the current edge flag (allowed inside glBegin/glEnd).
    pub fn edge_flag(&mut self, flag: bool) {
        self.state.raster.edge_flag = flag;
    }
}
