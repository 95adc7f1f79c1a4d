//! The accumulation buffer (GL 1.5 §4.2.4): glAccum and its clear.
//!
//! Each pixel holds four signed values in [−1, 1], stored as 16-bit
//! signed normalized integers (v = n / 32767; GL_ACCUM_*_BITS 16). That is
//! the precision Mesa's accumulation buffer has (its renderbuffer is
//! R16G16B16A16_SNORM), so that a program summing frames gets the same
//! image under both; it is also twice the colour buffer's 8 bits, which
//! the spec's use — summing up to 256 jittered frames scaled by 1/n —
//! needs, and a quarter of the memory of f32. Values that leave [−1, 1]
//! (where GL leaves the result undefined) are clamped, NaN to 0. Every
//! operation is per pixel, in f32, in a fixed order: the same values for
//! any thread count.

use crate::color::{from_unorm8, unorm8};
use crate::framebuffer::Framebuffer;
use crate::Error;

/// Bits per component of the accumulation buffer (GL_ACCUM_RED_BITS, …).
pub const ACCUM_BITS: u32 = 16;

/// The scale of the 16-bit signed normalized values.
const SCALE: f32 = 32767.0;

/// A glAccum operation (GL 1.5 §4.2.4), with its `value`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AccumOp {
    /// GL_ACCUM: A ← A + value · C (C the colour buffer's RGBA).
    Accum(f32),
    /// GL_LOAD: A ← value · C.
    Load(f32),
    /// GL_RETURN: C ← value · A, clamped to [0, 1], through the colour
    /// mask.
    Return(f32),
    /// GL_MULT: A ← value · A.
    Mult(f32),
    /// GL_ADD: A ← A + value.
    Add(f32),
}

/// A 16-bit signed normalized value for `v`: rounded to nearest, clamped
/// to [−1, 1], NaN to 0.
#[inline]
pub fn snorm16(v: f32) -> i16 {
    if v.is_nan() {
        return 0;
    }
    (v.clamp(-1.0, 1.0) * SCALE).round() as i16
}

/// The value of a 16-bit signed normalized integer.
#[inline]
pub fn from_snorm16(n: i16) -> f32 {
    (n as f32 / SCALE).max(-1.0)
}

/// The accumulation buffer of a `width` x `height` framebuffer: RGBA
/// per pixel, rows from the bottom.
#[derive(Debug, Clone, PartialEq)]
pub struct AccumBuffer {
    width: u32,
    height: u32,
    values: Vec<[i16; 4]>,
}

impl AccumBuffer {
    /// A buffer of `width` x `height` cleared to 0 (the sizes of
    /// [`Framebuffer::new`]).
    pub fn new(width: u32, height: u32) -> Result<AccumBuffer, Error> {
        if width == 0
            || height == 0
            || width > crate::MAX_TEXTURE_SIZE
            || height > crate::MAX_TEXTURE_SIZE
        {
            return Err(Error::InvalidSize {
                width: width as i64,
                height: height as i64,
                max: crate::MAX_TEXTURE_SIZE,
            });
        }
        Ok(AccumBuffer {
            width,
            height,
            values: vec![[0; 4]; width as usize * height as usize],
        })
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The stored values of pixel (x, y), as numbers in [−1, 1].
    pub fn value(&self, x: u32, y: u32) -> [f32; 4] {
        self.values[(y * self.width + x) as usize].map(from_snorm16)
    }

    /// The pixels of the scissor rectangle (or all): [x0, y0, x1, y1].
    fn span(&self, scissor: Option<[i32; 4]>) -> [u32; 4] {
        let (w, h) = (self.width as i64, self.height as i64);
        match scissor {
            None => [0, 0, self.width, self.height],
            Some([x, y, sw, sh]) => {
                let (x, y) = (x as i64, y as i64);
                let (x1, y1) = (x + sw.max(0) as i64, y + sh.max(0) as i64);
                [
                    x.clamp(0, w) as u32,
                    y.clamp(0, h) as u32,
                    x1.clamp(0, w) as u32,
                    y1.clamp(0, h) as u32,
                ]
            }
        }
    }

    /// glClear of the accumulation buffer (GL 1.5 §4.2.3) to `color`
    /// (each component clamped to [−1, 1]), inside the scissor rectangle.
    pub fn clear(&mut self, color: [f32; 4], scissor: Option<[i32; 4]>) {
        let v = color.map(snorm16);
        let [x0, y0, x1, y1] = self.span(scissor);
        for y in y0..y1 {
            let row = (y * self.width) as usize;
            self.values[row + x0 as usize..row + x1 as usize].fill(v);
        }
    }

    /// glAccum(`op`) over the pixels of the scissor rectangle (or all),
    /// reading or writing `fb`'s colour buffer (which must have this
    /// buffer's size); GL_RETURN writes only the channels of
    /// `color_mask`.
    pub fn apply(
        &mut self,
        op: AccumOp,
        fb: &mut Framebuffer,
        scissor: Option<[i32; 4]>,
        color_mask: [bool; 4],
    ) {
        let [x0, y0, x1, y1] = self.span(scissor);
        let [x1, y1] = [x1.min(fb.width()), y1.min(fb.height())];
        if x0 >= x1 || y0 >= y1 {
            return;
        }
        let width = self.width;
        let at = |x: u32, y: u32| (y * width + x) as usize;
        match op {
            AccumOp::Accum(v) | AccumOp::Load(v) => {
                let load = matches!(op, AccumOp::Load(_));
                for y in y0..y1 {
                    for x in x0..x1 {
                        let c = fb.pixel(x, y).map(from_unorm8);
                        let a = &mut self.values[at(x, y)];
                        for k in 0..4 {
                            let base = if load { 0.0 } else { from_snorm16(a[k]) };
                            a[k] = snorm16(base + v * c[k]);
                        }
                    }
                }
            }
            AccumOp::Mult(v) => {
                for a in self.rows_mut(x0, y0, x1, y1) {
                    *a = a.map(|n| snorm16(v * from_snorm16(n)));
                }
            }
            AccumOp::Add(v) => {
                for a in self.rows_mut(x0, y0, x1, y1) {
                    *a = a.map(|n| snorm16(v + from_snorm16(n)));
                }
            }
            AccumOp::Return(v) => {
                let tiles_x = fb.tiles_x();
                let tiles = fb.tiles_mut();
                for y in y0..y1 {
                    for x in x0..x1 {
                        let a = self.values[at(x, y)];
                        let tile = &mut tiles[((y / crate::framebuffer::TILE) * tiles_x
                            + x / crate::framebuffer::TILE)
                            as usize];
                        let i = tile.index(x, y);
                        let mut c = tile.color_at(i);
                        for k in 0..4 {
                            if color_mask[k] {
                                c[k] = unorm8(v * from_snorm16(a[k]));
                            }
                        }
                        tile.set_color(x, y, c);
                    }
                }
            }
        }
    }

    /// The values of the rectangle [x0, x1) x [y0, y1), row by row.
    fn rows_mut(
        &mut self,
        x0: u32,
        y0: u32,
        x1: u32,
        y1: u32,
    ) -> impl Iterator<Item = &mut [i16; 4]> {
        let width = self.width as usize;
        self.values
            .chunks_exact_mut(width)
            .skip(y0 as usize)
            .take((y1 - y0) as usize)
            .flat_map(move |row| row[x0 as usize..x1 as usize].iter_mut())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::Clear;

    fn filled(rgba: [f32; 4]) -> Framebuffer {
        let mut fb = Framebuffer::new(4, 4).unwrap();
        fb.clear(&Clear {
            color: Some(rgba),
            color_mask: [true; 4],
            depth: None,
            scissor: None,
        });
        fb
    }

    /// The 16-bit values: exact at 0, ±1 and ±0.5 (to 1/65534), clamped
    /// beyond, NaN to 0.
    #[test]
    fn snorm16_round_trips_and_clamps() {
        assert_eq!(snorm16(1.0), 32767);
        assert_eq!(snorm16(-1.0), -32767);
        assert_eq!(snorm16(7.0), 32767);
        assert_eq!(snorm16(-7.0), -32767);
        assert_eq!(snorm16(f32::NAN), 0);
        assert_eq!(from_snorm16(i16::MIN), -1.0);
        assert!((from_snorm16(snorm16(0.5)) - 0.5).abs() <= 0.5 / SCALE);
    }

    /// GL 1.5 §4.2.4 on exact values: LOAD, ACCUM, MULT, ADD, RETURN.
    #[test]
    fn operations_on_exact_values() {
        // Colour 0.2 = 51/255 exactly representable as 51/255 in f32.
        let mut fb = filled([0.2, 0.4, 0.6, 1.0]);
        let mut acc = AccumBuffer::new(4, 4).unwrap();
        acc.apply(AccumOp::Load(0.5), &mut fb, None, [true; 4]);
        let close =
            |a: [f32; 4], b: [f32; 4]| a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1.0 / SCALE);
        assert!(close(acc.value(1, 2), [0.1, 0.2, 0.3, 0.5]));
        acc.apply(AccumOp::Accum(0.5), &mut fb, None, [true; 4]);
        assert!(close(acc.value(0, 0), [0.2, 0.4, 0.6, 1.0]));
        acc.apply(AccumOp::Mult(-0.5), &mut fb, None, [true; 4]);
        assert!(close(acc.value(3, 3), [-0.1, -0.2, -0.3, -0.5]));
        acc.apply(AccumOp::Add(0.7), &mut fb, None, [true; 4]);
        assert!(close(acc.value(3, 3), [0.6, 0.5, 0.4, 0.2]));
        // RETURN scales by 2: 1.2 clamps to 1; 1.0, 0.8 → 204, 0.4 → 102.
        acc.apply(AccumOp::Return(2.0), &mut fb, None, [true; 4]);
        assert_eq!(fb.pixel(2, 1), [255, 255, 204, 102]);
        // Below −1 and above 1 clamp.
        acc.apply(AccumOp::Add(-5.0), &mut fb, None, [true; 4]);
        assert_eq!(acc.value(0, 0), [-1.0; 4]);
        acc.apply(AccumOp::Return(1.0), &mut fb, None, [true; 4]);
        assert_eq!(fb.pixel(0, 0), [0, 0, 0, 0]);
    }

    /// The scissor rectangle bounds every operation and the clear, and
    /// GL_RETURN writes through the colour mask only.
    #[test]
    fn scissor_and_color_mask() {
        let mut fb = filled([1.0, 1.0, 1.0, 1.0]);
        let mut acc = AccumBuffer::new(4, 4).unwrap();
        acc.clear([0.5, -0.5, 2.0, 0.0], Some([1, 1, 2, 2]));
        assert_eq!(acc.value(0, 0), [0.0; 4]);
        assert_eq!(acc.value(2, 2)[2], 1.0);
        acc.apply(
            AccumOp::Return(1.0),
            &mut fb,
            Some([1, 1, 1, 1]),
            [true, false, true, true],
        );
        assert_eq!(fb.pixel(1, 1), [128, 255, 255, 0]);
        assert_eq!(fb.pixel(2, 2), [255, 255, 255, 255]);
    }
}
