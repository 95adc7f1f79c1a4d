//! The packed pixel types of GL 1.2 (GL 1.5 §3.6.4, tables 3.8–3.11):
//! each group of components is one unsigned byte, short or int element
//! whose bit fields are the components. This module knows the bit layouts
//! and nothing else; [`super::convert`] uses it in both directions.

use super::pixel::PixelFormat;

/// A packed pixel type (GL 1.5 table 3.8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PackedType {
    /// GL_UNSIGNED_BYTE_3_3_2: R in bits 7–5, G 4–2, B 1–0.
    UnsignedByte332,
    /// GL_UNSIGNED_BYTE_2_3_3_REV: R in bits 2–0, G 5–3, B 7–6.
    UnsignedByte233Rev,
    /// GL_UNSIGNED_SHORT_5_6_5: R in bits 15–11, G 10–5, B 4–0.
    UnsignedShort565,
    /// GL_UNSIGNED_SHORT_5_6_5_REV: R in bits 4–0, G 10–5, B 15–11.
    UnsignedShort565Rev,
    /// GL_UNSIGNED_SHORT_4_4_4_4: the first component in bits 15–12.
    UnsignedShort4444,
    /// GL_UNSIGNED_SHORT_4_4_4_4_REV: the first component in bits 3–0.
    UnsignedShort4444Rev,
    /// GL_UNSIGNED_SHORT_5_5_5_1: 5, 5, 5 bits, then the fourth in bit 0.
    UnsignedShort5551,
    /// GL_UNSIGNED_SHORT_1_5_5_5_REV: the first in bits 4–0, the fourth
    /// in bit 15.
    UnsignedShort1555Rev,
    /// GL_UNSIGNED_INT_8_8_8_8: the first component in bits 31–24.
    UnsignedInt8888,
    /// GL_UNSIGNED_INT_8_8_8_8_REV: the first component in bits 7–0.
    UnsignedInt8888Rev,
    /// GL_UNSIGNED_INT_10_10_10_2: 10, 10, 10 bits, then the fourth in
    /// bits 1–0.
    UnsignedInt1010102,
    /// GL_UNSIGNED_INT_2_10_10_10_REV: the first in bits 9–0, the fourth
    /// in bits 31–30.
    UnsignedInt2101010Rev,
}

/// One component's bit field in a packed element.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Field {
    /// The position of its least significant bit.
    pub shift: u32,
    /// Its width in bits.
    pub bits: u32,
}

impl Field {
    /// The largest value of the field, 2^bits − 1.
    pub fn max(self) -> u32 {
        ((1u64 << self.bits) - 1) as u32
    }
}

impl PackedType {
    /// Every packed type, in the order of table 3.8.
    pub const ALL: [PackedType; 12] = [
        PackedType::UnsignedByte332,
        PackedType::UnsignedByte233Rev,
        PackedType::UnsignedShort565,
        PackedType::UnsignedShort565Rev,
        PackedType::UnsignedShort4444,
        PackedType::UnsignedShort4444Rev,
        PackedType::UnsignedShort5551,
        PackedType::UnsignedShort1555Rev,
        PackedType::UnsignedInt8888,
        PackedType::UnsignedInt8888Rev,
        PackedType::UnsignedInt1010102,
        PackedType::UnsignedInt2101010Rev,
    ];

    /// The field widths in component order (first component first) and
    /// whether the first component takes the least significant bits
    /// (the _REV types) rather than the most significant ones.
    fn widths(self) -> (&'static [u32], bool) {
        use PackedType::*;
        match self {
            UnsignedByte332 => (&[3, 3, 2], false),
            UnsignedByte233Rev => (&[3, 3, 2], true),
            UnsignedShort565 => (&[5, 6, 5], false),
            UnsignedShort565Rev => (&[5, 6, 5], true),
            UnsignedShort4444 => (&[4, 4, 4, 4], false),
            UnsignedShort4444Rev => (&[4, 4, 4, 4], true),
            UnsignedShort5551 => (&[5, 5, 5, 1], false),
            UnsignedShort1555Rev => (&[5, 5, 5, 1], true),
            UnsignedInt8888 => (&[8, 8, 8, 8], false),
            UnsignedInt8888Rev => (&[8, 8, 8, 8], true),
            UnsignedInt1010102 => (&[10, 10, 10, 2], false),
            UnsignedInt2101010Rev => (&[10, 10, 10, 2], true),
        }
    }

    /// Bytes per element: 1, 2 or 4.
    pub fn size(self) -> usize {
        let (w, _) = self.widths();
        (w.iter().sum::<u32>() / 8) as usize
    }

    /// Components per element: 3 or 4 (table 3.8).
    pub fn components(self) -> usize {
        self.widths().0.len()
    }

    /// Whether `format` may be used with this type (table 3.8): the
    /// three-component types with GL_RGB only, the four-component types
    /// with GL_RGBA or GL_BGRA.
    pub fn accepts(self, format: PixelFormat) -> bool {
        match self.components() {
            3 => format == PixelFormat::Rgb,
            _ => matches!(format, PixelFormat::Rgba | PixelFormat::Bgra),
        }
    }

    /// The bit field of component `k` (0 = the first of the format's
    /// group), tables 3.9–3.11; `None` past the last component.
    pub fn field(self, k: usize) -> Option<Field> {
        let (w, rev) = self.widths();
        let bits = *w.get(k)?;
        let below: u32 = w[..k].iter().sum();
        let total: u32 = w.iter().sum();
        let shift = if rev { below } else { total - below - bits };
        Some(Field { shift, bits })
    }

    /// The components of element `element` as integers in component
    /// order (unused places 0).
    pub fn split(self, element: u32) -> [u32; 4] {
        std::array::from_fn(|k| self.field(k).map_or(0, |f| (element >> f.shift) & f.max()))
    }

    /// The element whose fields are `values` in component order, each
    /// masked to its width.
    pub fn join(self, values: [u32; 4]) -> u32 {
        (0..self.components()).fold(0, |e, k| {
            let f = self.field(k).expect("k < components");
            e | (values[k] & f.max()) << f.shift
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// GL 1.5 tables 3.9–3.11: every field of every type, written out.
    #[test]
    fn fields_match_the_tables() {
        use PackedType::*;
        let want: [(PackedType, &[(u32, u32)]); 12] = [
            (UnsignedByte332, &[(5, 3), (2, 3), (0, 2)]),
            (UnsignedByte233Rev, &[(0, 3), (3, 3), (6, 2)]),
            (UnsignedShort565, &[(11, 5), (5, 6), (0, 5)]),
            (UnsignedShort565Rev, &[(0, 5), (5, 6), (11, 5)]),
            (UnsignedShort4444, &[(12, 4), (8, 4), (4, 4), (0, 4)]),
            (UnsignedShort4444Rev, &[(0, 4), (4, 4), (8, 4), (12, 4)]),
            (UnsignedShort5551, &[(11, 5), (6, 5), (1, 5), (0, 1)]),
            (UnsignedShort1555Rev, &[(0, 5), (5, 5), (10, 5), (15, 1)]),
            (UnsignedInt8888, &[(24, 8), (16, 8), (8, 8), (0, 8)]),
            (UnsignedInt8888Rev, &[(0, 8), (8, 8), (16, 8), (24, 8)]),
            (UnsignedInt1010102, &[(22, 10), (12, 10), (2, 10), (0, 2)]),
            (
                UnsignedInt2101010Rev,
                &[(0, 10), (10, 10), (20, 10), (30, 2)],
            ),
        ];
        for (ty, fields) in want {
            assert_eq!(ty.components(), fields.len(), "{ty:?}");
            for (k, &(shift, bits)) in fields.iter().enumerate() {
                assert_eq!(ty.field(k), Some(Field { shift, bits }), "{ty:?} {k}");
            }
            assert_eq!(ty.field(fields.len()), None);
        }
        let sizes: Vec<usize> = PackedType::ALL.iter().map(|t| t.size()).collect();
        assert_eq!(sizes, [1, 1, 2, 2, 2, 2, 2, 2, 4, 4, 4, 4]);
    }

    /// The fields tile the element exactly, and split/join invert each
    /// other on every bit pattern of the small types and on extreme ones
    /// of the large.
    #[test]
    fn split_join_round_trip() {
        for ty in PackedType::ALL {
            let bits = 8 * ty.size() as u32;
            let all = ((1u64 << bits) - 1) as u32;
            let mut covered = 0u32;
            for k in 0..ty.components() {
                let f = ty.field(k).unwrap();
                let mask = f.max() << f.shift;
                assert_eq!(covered & mask, 0, "{ty:?} overlaps");
                covered |= mask;
            }
            assert_eq!(covered, all, "{ty:?} leaves bits unused");
            let patterns: Vec<u32> = if bits <= 16 {
                (0..=all).collect()
            } else {
                vec![0, all, 0x8000_0001, 0x1234_5678, 0xDEAD_BEEF, 0x5555_5555]
            };
            for e in patterns {
                assert_eq!(ty.join(ty.split(e)), e, "{ty:?} {e:#x}");
            }
        }
    }

    /// Table 3.8: the formats each type takes.
    #[test]
    fn accepted_formats() {
        use PixelFormat::*;
        let formats = [
            Red,
            Green,
            Blue,
            Alpha,
            Rgb,
            Rgba,
            Bgr,
            Bgra,
            Luminance,
            LuminanceAlpha,
            DepthComponent,
        ];
        for ty in PackedType::ALL {
            for f in formats {
                let want = if ty.components() == 3 {
                    f == Rgb
                } else {
                    f == Rgba || f == Bgra
                };
                assert_eq!(ty.accepts(f), want, "{ty:?} {f:?}");
            }
        }
    }
}
