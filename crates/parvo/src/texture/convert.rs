//! One pixel group's bytes and its components, for every type of GL 1.5
//! table 3.5, in both directions: unpacking to floats (§3.6.4, table 2.9's
//! conversions; packed types per tables 3.8–3.11) and packing from unorm8
//! values or floats (§4.3.2, table 4.7: c·(2^n − 1) rounded to nearest).
//! The byte swap of GL_*_SWAP_BYTES reverses each element: a component of
//! the scalar types, or a whole packed element.

use super::pixel::PixelType;
use crate::color::from_unorm8;

/// A component about to be packed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Component {
    /// An exact unorm8 value v, meaning v / 255; packed without a float
    /// round trip.
    Exact(u8),
    /// A value in [0, 1] (clamped when packed as an unsigned or signed
    /// integer; written as it is for GL_FLOAT).
    Float(f32),
}

impl Component {
    /// The value as a float.
    fn value(self) -> f32 {
        match self {
            Component::Exact(v) => from_unorm8(v),
            Component::Float(c) => c,
        }
    }

    /// The value as an unsigned `bits`-bit integer, c·(2^bits − 1)
    /// rounded to nearest (GL 1.5 §4.3.2). An exact v/255 is computed in
    /// integers ((v·(2^bits − 1) + 127) / 255 never meets a tie), which is
    /// v·257 and v·0x01010101 for 16 and 32 bits.
    fn unsigned(self, bits: u32) -> u32 {
        let max = (1u64 << bits) - 1;
        match self {
            Component::Exact(v) => ((v as u64 * max + 127) / 255) as u32,
            Component::Float(c) => (clamp01(c) as f64 * max as f64).round() as u32,
        }
    }
}

/// Clamps to [0, 1], NaN to 0.
fn clamp01(c: f32) -> f32 {
    if c > 0.0 {
        c.min(1.0)
    } else {
        0.0
    }
}

/// The `size` bytes of one element, byte-reversed with `swap`, as the
/// low bytes of a native-order word.
fn load(bytes: &[u8], size: usize, swap: bool) -> [u8; 4] {
    let mut x = [0u8; 4];
    x[..size].copy_from_slice(&bytes[..size]);
    if swap {
        x[..size].reverse();
    }
    x
}

/// Stores the first `size` bytes of `x`, byte-reversed with `swap`.
fn store(x: [u8; 4], size: usize, swap: bool, dst: &mut [u8]) {
    let d = &mut dst[..size];
    d.copy_from_slice(&x[..size]);
    if swap {
        d.reverse();
    }
}

/// A packed element's value from its native-order bytes.
fn element_value(x: [u8; 4], size: usize) -> u32 {
    match size {
        1 => x[0] as u32,
        2 => u16::from_ne_bytes([x[0], x[1]]) as u32,
        _ => u32::from_ne_bytes(x),
    }
}

/// A packed element's native-order bytes.
fn element_bytes(e: u32, size: usize) -> [u8; 4] {
    let mut x = [0u8; 4];
    match size {
        1 => x[0] = e as u8,
        2 => x[..2].copy_from_slice(&(e as u16).to_ne_bytes()),
        _ => x = e.to_ne_bytes(),
    }
    x
}

/// Reads the first `n` components of the group at `group` (memory order)
/// as floats, unclamped (GL 1.5 table 2.9): unsigned c / (2^b − 1),
/// signed (2c + 1) / (2^b − 1), floats as they are; a packed type's
/// fields f / (2^n − 1) of one element (its `n` is fixed by the type).
/// `group` must hold the group's bytes (the caller checked the layout).
pub fn read_group(ty: PixelType, n: usize, group: &[u8], swap: bool) -> [f32; 4] {
    let size = ty.size();
    if let PixelType::Packed(p) = ty {
        let e = element_value(load(group, size, swap), size);
        let v = p.split(e);
        return std::array::from_fn(|k| match p.field(k) {
            Some(f) => (v[k] as f64 / f.max() as f64) as f32,
            None => 0.0,
        });
    }
    let mut out = [0.0; 4];
    for (k, o) in out.iter_mut().enumerate().take(n) {
        let x = load(&group[k * size..], size, swap);
        *o = read_scalar(ty, x);
    }
    out
}

/// One scalar component from its native-order bytes (table 2.9).
fn read_scalar(ty: PixelType, x: [u8; 4]) -> f32 {
    match ty {
        PixelType::UnsignedByte => from_unorm8(x[0]),
        PixelType::Byte => (2.0 * (x[0] as i8) as f32 + 1.0) / 255.0,
        PixelType::UnsignedShort => u16::from_ne_bytes([x[0], x[1]]) as f32 / 65535.0,
        PixelType::Short => (2.0 * i16::from_ne_bytes([x[0], x[1]]) as f32 + 1.0) / 65535.0,
        PixelType::UnsignedInt => (u32::from_ne_bytes(x) as f64 / u32::MAX as f64) as f32,
        PixelType::Int => ((2.0 * i32::from_ne_bytes(x) as f64 + 1.0) / u32::MAX as f64) as f32,
        PixelType::Float => f32::from_ne_bytes(x),
        // Whole elements are read by `read_group`.
        PixelType::Packed(_) => 0.0,
    }
}

/// Writes the components `comps` (memory order) as one group of `ty` at
/// `dst` (GL 1.5 table 4.7): unsigned c·(2^b − 1) rounded, signed
/// (c·(2^b − 1) − 1) / 2 (as Mesa computes it), floats as they are; a
/// packed type's fields c·(2^n − 1) rounded into one element. `dst` must
/// have room for the group (the caller checked the layout).
pub fn write_group(ty: PixelType, comps: &[Component], swap: bool, dst: &mut [u8]) {
    let size = ty.size();
    if let PixelType::Packed(p) = ty {
        let values = std::array::from_fn(|k| match (p.field(k), comps.get(k)) {
            (Some(f), Some(c)) => c.unsigned(f.bits),
            _ => 0,
        });
        return store(element_bytes(p.join(values), size), size, swap, dst);
    }
    for (k, &c) in comps.iter().enumerate() {
        store(write_scalar(ty, c), size, swap, &mut dst[k * size..]);
    }
}

/// One scalar component's native-order bytes (table 4.7).
fn write_scalar(ty: PixelType, c: Component) -> [u8; 4] {
    let signed = |bits: u32| (c.unsigned(bits) as i64 - 1) / 2;
    let mut x = [0u8; 4];
    match ty {
        PixelType::UnsignedByte => x[0] = c.unsigned(8) as u8,
        PixelType::Byte => x[0] = signed(8) as i8 as u8,
        PixelType::UnsignedShort => x[..2].copy_from_slice(&(c.unsigned(16) as u16).to_ne_bytes()),
        PixelType::Short => x[..2].copy_from_slice(&(signed(16) as i16).to_ne_bytes()),
        PixelType::UnsignedInt => x = c.unsigned(32).to_ne_bytes(),
        PixelType::Int => x = (signed(32) as i32).to_ne_bytes(),
        PixelType::Float => x = c.value().to_ne_bytes(),
        // Whole elements are written by `write_group`.
        PixelType::Packed(_) => {}
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::packed::PackedType::{self, *};

    fn bytes(e: u32, size: usize) -> Vec<u8> {
        element_bytes(e, size)[..size].to_vec()
    }

    /// GL 1.5 §3.6.4 and §4.3.2: for every packed type, every field value
    /// of every component reads as f / (2^n − 1) and packs back to the
    /// same bits, from floats and (for 8-bit fields) from exact values.
    #[test]
    fn packed_fields_round_trip_exactly() {
        for p in PackedType::ALL {
            let ty = PixelType::Packed(p);
            let size = p.size();
            for k in 0..p.components() {
                let f = p.field(k).unwrap();
                for v in 0..=f.max() {
                    let mut vals = [0u32; 4];
                    vals[k] = v;
                    let e = p.join(vals);
                    let c = read_group(ty, p.components(), &bytes(e, size), false);
                    assert_eq!(c[k], (v as f64 / f.max() as f64) as f32, "{p:?} {k} {v}");
                    for (m, &x) in c.iter().enumerate() {
                        if m != k {
                            assert_eq!(x, 0.0, "{p:?} {k} {v}: component {m}");
                        }
                    }
                    let comps: Vec<Component> = c.iter().map(|&x| Component::Float(x)).collect();
                    let mut out = vec![0u8; size];
                    write_group(ty, &comps[..p.components()], false, &mut out);
                    assert_eq!(out, bytes(e, size), "{p:?} {k} {v}");
                }
            }
        }
    }

    /// GL 1.5 §4.3.2: an exact unorm8 value v packs into an n-bit field as
    /// round(v·(2^n − 1) / 255), checked against rational arithmetic.
    #[test]
    fn exact_values_round_to_nearest() {
        for bits in [1u32, 2, 3, 4, 5, 6, 8, 10, 16, 32] {
            let max = (1u64 << bits) - 1;
            for v in 0..=255u8 {
                let num = v as u64 * max;
                let (q, r) = (num / 255, num % 255);
                let want = if 2 * r > 255 { q + 1 } else { q };
                assert_eq!(
                    Component::Exact(v).unsigned(bits) as u64,
                    want,
                    "{bits} {v}"
                );
            }
        }
        assert_eq!(Component::Exact(255).unsigned(16), 65535);
        assert_eq!(Component::Exact(1).unsigned(32), 0x0101_0101);
        // Floats: clamped, NaN to 0, halves away from zero.
        assert_eq!(Component::Float(2.0).unsigned(5), 31);
        assert_eq!(Component::Float(-1.0).unsigned(5), 0);
        assert_eq!(Component::Float(f32::NAN).unsigned(5), 0);
        assert_eq!(Component::Float(0.5).unsigned(1), 1);
    }

    /// Known bit patterns from tables 3.9–3.11, through bytes, both ways.
    #[test]
    fn known_patterns() {
        let ty = PixelType::Packed(UnsignedShort565);
        // R = 31, G = 0, B = 0: 0xF800; native bytes.
        let c = read_group(ty, 3, &0xF800u16.to_ne_bytes(), false);
        assert_eq!(c, [1.0, 0.0, 0.0, 0.0]);
        // Swapped: the bytes of 0x00F8 read as 0xF800.
        let c = read_group(ty, 3, &0x00F8u16.to_ne_bytes(), true);
        assert_eq!(c, [1.0, 0.0, 0.0, 0.0]);
        let ty = PixelType::Packed(UnsignedInt8888);
        let mut out = [0u8; 4];
        let comps = [10, 20, 30, 40].map(Component::Exact);
        write_group(ty, &comps, false, &mut out);
        assert_eq!(u32::from_ne_bytes(out), 0x0A14_1E28);
        // With swap bytes the element's bytes are reversed: big-endian.
        write_group(ty, &comps, true, &mut out);
        assert_eq!(out, 0x0A14_1E28u32.to_be_bytes());
        let ty = PixelType::Packed(UnsignedInt8888Rev);
        write_group(ty, &comps, false, &mut out);
        assert_eq!(u32::from_ne_bytes(out), 0x281E_140A);
        let ty = PixelType::Packed(UnsignedInt2101010Rev);
        let e = UnsignedInt2101010Rev.join([1023, 0, 512, 3]);
        assert_eq!(e, 0xC000_0000 | 512 << 20 | 1023);
        let c = read_group(ty, 4, &e.to_ne_bytes(), false);
        assert_eq!(c, [1.0, 0.0, (512.0f64 / 1023.0) as f32, 1.0]);
        let ty = PixelType::Packed(UnsignedByte332);
        // R = 0b101, G = 0b010, B = 0b01.
        let c = read_group(ty, 3, &[0b1010_1001], false);
        assert_eq!(c, [5.0 / 7.0, 2.0 / 7.0, 1.0 / 3.0, 0.0]);
    }

    /// GL 1.5 table 2.9 and table 4.7: the scalar types at their extremes.
    #[test]
    fn scalar_extremes() {
        let r = |ty, b: &[u8]| read_group(ty, 1, b, false)[0];
        assert_eq!(r(PixelType::Byte, &[0x7F]), 1.0);
        assert_eq!(r(PixelType::Byte, &[0x80]), -1.0);
        assert_eq!(r(PixelType::Short, &i16::MAX.to_ne_bytes()), 1.0);
        assert_eq!(r(PixelType::Short, &i16::MIN.to_ne_bytes()), -1.0);
        assert_eq!(r(PixelType::Int, &i32::MAX.to_ne_bytes()), 1.0);
        assert_eq!(r(PixelType::Int, &i32::MIN.to_ne_bytes()), -1.0);
        assert_eq!(r(PixelType::UnsignedInt, &u32::MAX.to_ne_bytes()), 1.0);
        let w = |ty, c| {
            let mut out = [0u8; 4];
            write_group(ty, &[c], false, &mut out);
            out
        };
        assert_eq!(w(PixelType::Byte, Component::Exact(255))[0], 127);
        assert_eq!(w(PixelType::Byte, Component::Exact(0))[0], 0);
        assert_eq!(
            w(PixelType::Short, Component::Float(1.0))[..2],
            i16::MAX.to_ne_bytes()
        );
        assert_eq!(
            w(PixelType::Int, Component::Float(1.0)),
            i32::MAX.to_ne_bytes()
        );
        assert_eq!(
            w(PixelType::UnsignedShort, Component::Exact(255))[..2],
            [0xFF, 0xFF]
        );
        assert_eq!(
            w(PixelType::Float, Component::Exact(51)),
            from_unorm8(51).to_ne_bytes()
        );
    }
}
