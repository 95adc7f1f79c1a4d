//! The SIMD instruction sets the hot loops are compiled for, chosen at run
//! time.
//!
//! parvo is built for baseline x86-64 (SSE2). The per-block loops of the
//! rasterizer and the fragment stage are written once, as plain loops over
//! the block's lanes in an `#[inline(always)]` function, and instantiated
//! three times by small wrappers: for the baseline, with AVX2 enabled, and
//! with AVX-512 enabled; [`Isa::detect`] picks the widest the CPU runs, and
//! a draw carries its choice in its state. The instantiations perform the same IEEE operations in the
//! same order (the compiler only widens the vectors; Rust never fuses a
//! multiply and an add on its own), so every instruction set gives the same
//! image, bit for bit.

/// An instruction set the block loops are compiled for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Isa {
    /// SSE2 (x86-64's baseline) or whatever the target's baseline is.
    Baseline,
    /// AVX2.
    Avx2,
    /// AVX-512 (F, BW, VL, DQ) with AVX2.
    Avx512,
}

impl Isa {
    /// The widest instruction set this CPU runs, detected once. The
    /// environment variable `PARVO_ISA` (`baseline`, `avx2` or `avx512`)
    /// lowers it, to compare the paths; it never raises it beyond what the
    /// CPU has.
    pub fn detect() -> Isa {
        static ISA: std::sync::OnceLock<Isa> = std::sync::OnceLock::new();
        *ISA.get_or_init(|| {
            let best = Isa::best_supported();
            match std::env::var("PARVO_ISA").as_deref() {
                Ok("baseline") => Isa::Baseline,
                Ok("avx2") if best != Isa::Baseline => Isa::Avx2,
                _ => best,
            }
        })
    }

    /// The widest instruction set the CPU supports.
    /// Detected once: the hot paths ask it per block.
    pub fn best_supported() -> Isa {
        static BEST: std::sync::OnceLock<Isa> = std::sync::OnceLock::new();
        *BEST.get_or_init(|| {
            #[cfg(target_arch = "x86_64")]
            {
                use std::arch::is_x86_feature_detected as has;
                if has!("avx512f") && has!("avx512bw") && has!("avx512vl") && has!("avx512dq") {
                    return Isa::Avx512;
                }
                if has!("avx2") {
                    return Isa::Avx2;
                }
            }
            Isa::Baseline
        })
    }

    /// Whether the CPU runs this instruction set.
    pub fn is_supported(self) -> bool {
        match self {
            Isa::Baseline => true,
            Isa::Avx2 => Isa::best_supported() != Isa::Baseline,
            Isa::Avx512 => Isa::best_supported() == Isa::Avx512,
        }
    }
}
