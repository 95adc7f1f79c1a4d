//! The pixel layouts of OSMesa colour buffers: a context's format
//! (OSMESA_FORMAT, fixed at creation) with the component type each
//! OSMesaMakeCurrent gives, and the conversions between them and parvo's
//! RGBA8 framebuffer.
//!
//! The format/type pairs accepted are Mesa's (its gallium OSMesa, as in
//! Mesa 22.3), with the bytes Mesa writes:
//!
//! | OSMESA_FORMAT | GL_UNSIGNED_BYTE | GL_UNSIGNED_SHORT | GL_FLOAT |
//! |---|---|---|---|
//! | OSMESA_RGBA | R G B A | R G B A | R G B A |
//! | OSMESA_BGRA | B G R A | R G B A (as Mesa) | R G B A (as Mesa) |
//! | OSMESA_ARGB | A R G B | R G B A (as Mesa) | R G B A (as Mesa) |
//! | OSMESA_RGB | R G B | R G B | R G B |
//! | OSMESA_BGR | B G R (parvo only: Mesa 22.3 refuses it) | — | — |
//!
//! and OSMESA_RGB_565 with GL_UNSIGNED_SHORT_5_6_5 only: one GLushort per
//! pixel, red in the top 5 bits, green in the middle 6, blue in the low 5.
//! OSMESA_COLOR_INDEX contexts can be created, as in Mesa, but bind to no
//! buffer. Mesa stores 16-bit and float buffers of OSMESA_BGRA and
//! OSMESA_ARGB in RGBA order (its gallium formats have no BGRA variant of
//! those types); parvo writes the same bytes, so that a program reading them
//! as Mesa lays them out reads them alike.
//!
//! parvo renders in 8 bits per component, so a wider buffer carries 8-bit
//! values: a GLushort holds c · 257 (the exact 8-to-16-bit widening) and a
//! GLfloat c / 255, where c is parvo's 8-bit value; and the colour is
//! always clamped to [0, 1] (as OSMesaColorClamp(GL_TRUE) makes Mesa do;
//! OSMesaColorClamp(GL_FALSE) lets Mesa store unclamped floats, which
//! parvo cannot). A 5- or 6-bit component is round(c · (2^n − 1) / 255).
//! Buffers are in the machine's byte order, as C arrays of the type.

use crate::gl::*;

/// A context's colour format (OSMESA_FORMAT).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum OsFormat {
    /// OSMESA_COLOR_INDEX: accepted at creation, refused by every binding.
    ColorIndex,
    /// OSMESA_RGBA.
    Rgba,
    /// OSMESA_BGRA.
    Bgra,
    /// OSMESA_ARGB.
    Argb,
    /// OSMESA_RGB.
    Rgb,
    /// OSMESA_BGR.
    Bgr,
    /// OSMESA_RGB_565.
    Rgb565,
}

impl OsFormat {
    /// The format named by an OSMESA_FORMAT value, if any.
    pub(crate) fn from_osmesa(format: GLenum) -> Option<OsFormat> {
        Some(match format {
            OSMESA_COLOR_INDEX => OsFormat::ColorIndex,
            OSMESA_RGBA => OsFormat::Rgba,
            OSMESA_BGRA => OsFormat::Bgra,
            OSMESA_ARGB => OsFormat::Argb,
            OSMESA_RGB => OsFormat::Rgb,
            OSMESA_BGR => OsFormat::Bgr,
            OSMESA_RGB_565 => OsFormat::Rgb565,
            _ => return None,
        })
    }

    /// The OSMESA_FORMAT value.
    pub(crate) fn to_osmesa(self) -> GLenum {
        match self {
            OsFormat::ColorIndex => OSMESA_COLOR_INDEX,
            OsFormat::Rgba => OSMESA_RGBA,
            OsFormat::Bgra => OSMESA_BGRA,
            OsFormat::Argb => OSMESA_ARGB,
            OsFormat::Rgb => OSMESA_RGB,
            OsFormat::Bgr => OSMESA_BGR,
            OsFormat::Rgb565 => OSMESA_RGB_565,
        }
    }
}

/// The C type of one stored component.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Component {
    /// GL_UNSIGNED_BYTE: GLubyte.
    U8,
    /// GL_UNSIGNED_SHORT: GLushort.
    U16,
    /// GL_FLOAT: GLfloat.
    F32,
}

impl Component {
    fn size(self) -> usize {
        match self {
            Component::U8 => 1,
            Component::U16 => 2,
            Component::F32 => 4,
        }
    }
}

/// How one pixel of a bound buffer is stored.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum PixelLayout {
    /// One component per channel: `order[k]` is the RGBA channel (0 red …
    /// 3 alpha) the k-th component holds.
    Channels {
        order: &'static [usize],
        component: Component,
    },
    /// One GLushort: red in bits 11–15, green 5–10, blue 0–4.
    Rgb565,
}

const RGBA: &[usize] = &[0, 1, 2, 3];
const BGRA: &[usize] = &[2, 1, 0, 3];
const ARGB: &[usize] = &[3, 0, 1, 2];
const RGB: &[usize] = &[0, 1, 2];
const BGR: &[usize] = &[2, 1, 0];

impl PixelLayout {
    /// The layout of buffers of type `ty` for a context of `format`, or
    /// `None` for a pair OSMesaMakeCurrent refuses (see the module notes).
    pub(crate) fn new(format: OsFormat, ty: GLenum) -> Option<PixelLayout> {
        let component = match ty {
            GL_UNSIGNED_BYTE => Component::U8,
            GL_UNSIGNED_SHORT => Component::U16,
            GL_FLOAT => Component::F32,
            GL_UNSIGNED_SHORT_5_6_5 if format == OsFormat::Rgb565 => {
                return Some(PixelLayout::Rgb565)
            }
            _ => return None,
        };
        let order = match (format, component) {
            (OsFormat::Rgba, _) => RGBA,
            (OsFormat::Bgra, Component::U8) => BGRA,
            (OsFormat::Argb, Component::U8) => ARGB,
            // Mesa's gallium OSMesa: the 16-bit and float formats are RGBA.
            (OsFormat::Bgra | OsFormat::Argb, _) => RGBA,
            (OsFormat::Rgb, _) => RGB,
            (OsFormat::Bgr, Component::U8) => BGR,
            _ => return None,
        };
        Some(PixelLayout::Channels { order, component })
    }

    /// Bytes per pixel.
    pub(crate) fn bytes_per_pixel(self) -> usize {
        match self {
            PixelLayout::Channels { order, component } => order.len() * component.size(),
            PixelLayout::Rgb565 => 2,
        }
    }

    /// Whether pixels are RGBA GLubytes, parvo's own layout.
    pub(crate) fn is_rgba8(self) -> bool {
        self == PixelLayout::Channels {
            order: RGBA,
            component: Component::U8,
        }
    }

    /// The bits of red, green, blue and alpha the buffer keeps of parvo's
    /// 8 (GL_RED_BITS … GL_ALPHA_BITS).
    pub(crate) fn color_bits(self) -> [i32; 4] {
        match self {
            PixelLayout::Channels { order, .. } => [8, 8, 8, if order.len() == 4 { 8 } else { 0 }],
            PixelLayout::Rgb565 => [5, 6, 5, 0],
        }
    }

    /// Stores RGBA8 colour `c` into one pixel's bytes `out`
    /// (`bytes_per_pixel` of them).
    #[inline]
    pub(crate) fn encode(self, c: [u8; 4], out: &mut [u8]) {
        match self {
            PixelLayout::Channels { order, component } => {
                for (k, &ch) in order.iter().enumerate() {
                    let v = c[ch];
                    match component {
                        Component::U8 => out[k] = v,
                        Component::U16 => {
                            out[2 * k..2 * k + 2].copy_from_slice(&(v as u16 * 257).to_ne_bytes())
                        }
                        Component::F32 => {
                            out[4 * k..4 * k + 4].copy_from_slice(&(v as f32 / 255.0).to_ne_bytes())
                        }
                    }
                }
            }
            PixelLayout::Rgb565 => {
                let narrow = |v: u8, max: u32| (v as u32 * max + 127) / 255;
                let packed = narrow(c[0], 31) << 11 | narrow(c[1], 63) << 5 | narrow(c[2], 31);
                out[..2].copy_from_slice(&(packed as u16).to_ne_bytes());
            }
        }
    }

    /// The RGBA8 colour of one pixel's bytes (alpha 255 where the buffer has
    /// none; floats clamped to [0, 1], NaN read as 0).
    #[inline]
    pub(crate) fn decode(self, bytes: &[u8]) -> [u8; 4] {
        let mut c = [0, 0, 0, 255];
        match self {
            PixelLayout::Channels { order, component } => {
                for (k, &ch) in order.iter().enumerate() {
                    c[ch] = match component {
                        Component::U8 => bytes[k],
                        Component::U16 => {
                            let v = u16::from_ne_bytes([bytes[2 * k], bytes[2 * k + 1]]);
                            ((v as u32 + 128) / 257) as u8
                        }
                        Component::F32 => {
                            let b = &bytes[4 * k..4 * k + 4];
                            let v = f32::from_ne_bytes([b[0], b[1], b[2], b[3]]);
                            // `as u8` saturates and takes NaN to 0.
                            (v.clamp(0.0, 1.0) * 255.0).round() as u8
                        }
                    };
                }
            }
            PixelLayout::Rgb565 => {
                let v = u16::from_ne_bytes([bytes[0], bytes[1]]) as u32;
                let widen = |x: u32, max: u32| ((x * 255 + max / 2) / max) as u8;
                c[0] = widen(v >> 11, 31);
                c[1] = widen((v >> 5) & 63, 63);
                c[2] = widen(v & 31, 31);
            }
        }
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepted_pairs_are_mesas() {
        use OsFormat::*;
        let types = [
            GL_UNSIGNED_BYTE,
            GL_UNSIGNED_SHORT,
            GL_FLOAT,
            GL_UNSIGNED_SHORT_5_6_5,
            GL_BYTE,
        ];
        let accepted = |f: OsFormat| types.map(|t| PixelLayout::new(f, t).is_some());
        assert_eq!(accepted(ColorIndex), [false; 5]);
        for f in [Rgba, Bgra, Argb, Rgb] {
            assert_eq!(accepted(f), [true, true, true, false, false], "{f:?}");
        }
        assert_eq!(accepted(Bgr), [true, false, false, false, false]);
        assert_eq!(accepted(Rgb565), [false, false, false, true, false]);
        for f in [ColorIndex, Rgba, Bgra, Argb, Rgb, Bgr, Rgb565] {
            assert_eq!(OsFormat::from_osmesa(f.to_osmesa()), Some(f));
        }
        assert_eq!(OsFormat::from_osmesa(0x7777), None);
    }

    #[test]
    fn every_layout_round_trips_every_value() {
        let layouts = [
            OsFormat::Rgba,
            OsFormat::Bgra,
            OsFormat::Argb,
            OsFormat::Rgb,
        ]
        .into_iter()
        .flat_map(|f| {
            [GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT].map(|t| PixelLayout::new(f, t).unwrap())
        })
        .chain([PixelLayout::new(OsFormat::Bgr, GL_UNSIGNED_BYTE).unwrap()]);
        for layout in layouts {
            let alpha = layout.color_bits()[3] > 0;
            for v in 0..=255u8 {
                let c = [v, v.wrapping_add(1), v.wrapping_mul(3), 255 - v];
                let mut bytes = [0u8; 16];
                layout.encode(c, &mut bytes[..layout.bytes_per_pixel()]);
                let back = layout.decode(&bytes);
                let want = if alpha { c } else { [c[0], c[1], c[2], 255] };
                assert_eq!(back, want, "{layout:?}");
            }
        }
    }

    #[test]
    fn bytes_are_laid_out_as_mesa_lays_them() {
        let c = [10, 20, 30, 40];
        let enc = |f, t| {
            let l = PixelLayout::new(f, t).unwrap();
            let mut b = vec![0u8; l.bytes_per_pixel()];
            l.encode(c, &mut b);
            b
        };
        assert_eq!(enc(OsFormat::Bgra, GL_UNSIGNED_BYTE), [30, 20, 10, 40]);
        assert_eq!(enc(OsFormat::Argb, GL_UNSIGNED_BYTE), [40, 10, 20, 30]);
        assert_eq!(enc(OsFormat::Bgr, GL_UNSIGNED_BYTE), [30, 20, 10]);
        let shorts = enc(OsFormat::Bgra, GL_UNSIGNED_SHORT);
        assert_eq!(&shorts[..2], &(10u16 * 257).to_ne_bytes());
        assert_eq!(&shorts[6..], &(40u16 * 257).to_ne_bytes());
        let floats = enc(OsFormat::Argb, GL_FLOAT);
        assert_eq!(&floats[..4], &(10.0f32 / 255.0).to_ne_bytes());
        // 565: 10 → round(10·31/255) = 1, 20 → round(20·63/255) = 5, 30 → 4.
        let packed = enc(OsFormat::Rgb565, GL_UNSIGNED_SHORT_5_6_5);
        assert_eq!(packed, ((1u16 << 11) | (5 << 5) | 4).to_ne_bytes());
    }

    #[test]
    fn rgb565_round_trips_its_own_values_and_reads_floats_safely() {
        let l = PixelLayout::Rgb565;
        for v in 0..=u16::MAX {
            let c = l.decode(&v.to_ne_bytes());
            let mut b = [0u8; 2];
            l.encode(c, &mut b);
            assert_eq!(u16::from_ne_bytes(b), v);
        }
        let f = PixelLayout::new(OsFormat::Rgba, GL_FLOAT).unwrap();
        let mut bytes = Vec::new();
        for v in [f32::NAN, -1.0, 2.0, f32::INFINITY] {
            bytes.extend_from_slice(&v.to_ne_bytes());
        }
        assert_eq!(f.decode(&bytes), [0, 0, 255, 255]);
    }
}
