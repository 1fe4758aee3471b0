//! Shared test helpers: a seeded generator, rotations, test laws.
#![allow(dead_code)] // each test binary uses a different subset of the helpers

use seatlab_materials::{Hyperfoam, Matrix3, NeoHooke, Ogden};
use seatlab_model::OgdenTerm;

/// xorshift64* — deterministic, dependency-free random numbers in [-1, 1).
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    pub fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let r = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (r >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
    pub fn matrix(&mut self) -> Matrix3<f64> {
        Matrix3::from_fn(|_, _| self.uniform())
    }
    /// A random rotation (Rodrigues' formula about a random axis).
    pub fn rotation(&mut self) -> Matrix3<f64> {
        let w = nalgebra::Vector3::new(self.uniform(), self.uniform(), self.uniform()) * 2.0;
        nalgebra::Rotation3::new(w).into_inner()
    }
}

pub fn terms(v: &[(f64, f64)]) -> Vec<OgdenTerm> {
    v.iter()
        .map(|&(mu, alpha)| OgdenTerm { mu, alpha })
        .collect()
}

/// Seat-foam-like N = 2 hyperfoam terms (μᵢ in MPa, αᵢ): a densifying term and a soft
/// plateau term; uniaxial nominal stress ≈ −6.8 kPa at 40 % and ≈ −69 kPa at 70 % (ν = 0).
pub const FOAM: [(f64, f64); 2] = [(0.0025, 10.0), (0.002, -2.0)];

/// The seat foam with one ν = 0 (β = 0) for both terms.
pub fn foam_n2_nu0() -> Hyperfoam {
    Hyperfoam::new(&terms(&FOAM), &[0.0]).unwrap()
}

/// The seat foam with one shared ν = 0.2.
pub fn foam_n2_shared() -> Hyperfoam {
    Hyperfoam::new(&terms(&FOAM), &[0.2]).unwrap()
}

/// N = 3 hyperfoam with a different ν per term (one negative) and one negative μᵢ.
pub fn foam_n3_mixed() -> Hyperfoam {
    let t = terms(&[(0.01, 12.0), (0.005, -3.5), (-0.001, 2.0)]);
    Hyperfoam::new(&t, &[0.1, 0.25, -0.1]).unwrap()
}

/// Ogden N = 3 with two volumetric terms: Ogden's (1972) fit of Treloar's rubber data,
/// μₚ = (0.63, 0.0012, −0.01) MPa, αₚ = (1.3, 5.0, −2.0) in his normalisation μₚ/αₚ, i.e.
/// μᵢ = μₚαₚ/2 = (0.4095, 0.003, 0.01) MPa in the Abaqus normalisation 2μᵢ/αᵢ².
pub fn ogden_n3() -> Ogden {
    let t = terms(&[(0.4095, 1.3), (0.003, 5.0), (0.01, -2.0)]);
    Ogden::new(&t, &[0.05, 0.01]).unwrap()
}

pub fn neo_hooke() -> NeoHooke {
    NeoHooke::new(0.5, 0.1).unwrap()
}

/// Largest absolute entry.
pub fn max_abs<'a>(it: impl IntoIterator<Item = &'a f64>) -> f64 {
    it.into_iter().fold(0.0, |m, x| m.max(x.abs()))
}
