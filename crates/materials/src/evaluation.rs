//! Material evaluation, as Abaqus prints it for a hyperelastic material (Abaqus Analysis
//! User's Manual §22.5.1, "Material evaluation" and "Drucker stability"): the initial moduli,
//! the first unstable nominal strain of each homogeneous test in tension and in compression,
//! and the nominal stress–strain curves of the four tests.
//!
//! Abaqus checks nominal strains up to 10 in tension and down to −0.9 in compression for the
//! uniaxial, equibiaxial and planar tests; the same ranges are the defaults here
//! ([`Evaluation::TENSION`], [`Evaluation::COMPRESSION`]).

use crate::homogeneous::{Mode, drucker_limit, response};
use crate::{Hyperelastic, MaterialError, Moduli};

/// The four homogeneous tests, in the column order of [`curves`].
pub const MODES: [Mode; 4] = [
    Mode::Uniaxial,
    Mode::Equibiaxial,
    Mode::Planar,
    Mode::Volumetric,
];

/// Stability limits of one test: first unstable nominal strain in tension (> 0) and in
/// compression (< 0); `None` = stable over the whole checked range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    pub mode: Mode,
    pub tension: Option<f64>,
    pub compression: Option<f64>,
}

/// Initial moduli and stability limits of a law.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    pub moduli: Moduli,
    /// One entry per mode of [`MODES`].
    pub limits: Vec<Limits>,
}

impl Evaluation {
    /// Largest nominal tensile strain checked.
    pub const TENSION: f64 = 10.0;
    /// Most negative nominal compressive strain checked.
    pub const COMPRESSION: f64 = -0.9;

    /// Evaluates a law over nominal strains [`Self::COMPRESSION`]..[`Self::TENSION`], sampled at
    /// `steps` intervals on each side (the limit is resolved to range/steps).
    pub fn of<L: Hyperelastic + ?Sized>(law: &L, steps: usize) -> Result<Self, MaterialError> {
        let limits = MODES
            .iter()
            .map(|&mode| {
                Ok(Limits {
                    mode,
                    tension: drucker_limit(law, mode, Self::TENSION, steps)?,
                    compression: drucker_limit(law, mode, Self::COMPRESSION, steps)?,
                })
            })
            .collect::<Result<_, MaterialError>>()?;
        Ok(Evaluation {
            moduli: law.initial_moduli(),
            limits,
        })
    }
}

/// Nominal stress of the loaded direction of each test of [`MODES`] at each nominal strain
/// ε = λ − 1 (for the volumetric test: the nominal stress T₁ = λ² σ at stretch λ in every
/// direction).
pub fn curves<L: Hyperelastic + ?Sized>(
    law: &L,
    strains: &[f64],
) -> Result<Vec<[f64; 4]>, MaterialError> {
    strains
        .iter()
        .map(|&e| {
            let mut row = [0.0; 4];
            for (r, &mode) in row.iter_mut().zip(&MODES) {
                *r = response(law, mode, 1.0 + e)?.nominal[0];
            }
            Ok(row)
        })
        .collect()
}
