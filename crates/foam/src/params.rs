//! HYPERFOAM parameter sets and their uniaxial compression response, evaluated with the law
//! and the homogeneous-deformation solver of `seatlab-materials` (never a copy of the law).
//!
//! With one Poisson ratio ν shared by all terms (Abaqus `POISSON=`, and every fit here) the
//! zero-lateral-stress condition of uniaxial stress is met term by term: for each term
//! λ_T^αᵢ = J^(−αᵢβ), so λ_T = λ^(−ν) and J = λ^(1−2ν) (Abaqus Theory Manual §4.6.1: ν is the
//! effective Poisson ratio of the foam in uniaxial loading). Because the lateral stretch then
//! does not depend on μᵢ, the nominal stress is linear in the μᵢ — the fit uses this.

use seatlab_materials::{Hyperfoam, homogeneous};
use seatlab_model::{MaterialLaw, OgdenTerm};

use crate::FoamError;

/// A HYPERFOAM parameter set: μᵢ in kPa, αᵢ, and one νᵢ per term.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FoamParams {
    /// μᵢ, kPa.
    pub mu: Vec<f64>,
    pub alpha: Vec<f64>,
    pub nu: Vec<f64>,
}

impl FoamParams {
    /// Order N.
    pub fn order(&self) -> usize {
        self.mu.len()
    }

    /// The law in the model's stress unit: `scale` converts kPa to it (1e-3 for MPa).
    pub fn to_law(&self, scale: f64) -> MaterialLaw {
        MaterialLaw::Hyperfoam {
            terms: self
                .mu
                .iter()
                .zip(&self.alpha)
                .map(|(&m, &a)| OgdenTerm {
                    mu: m * scale,
                    alpha: a,
                })
                .collect(),
            nu: self.nu.clone(),
        }
    }

    /// The validated law of `seatlab-materials`, in kPa.
    pub fn law(&self) -> Result<Hyperfoam, FoamError> {
        if self.alpha.len() != self.mu.len() || self.nu.len() != self.mu.len() {
            return Err(FoamError::Param(format!(
                "hyperfoam: {} mu, {} alpha and {} nu values; expected N of each",
                self.mu.len(),
                self.alpha.len(),
                self.nu.len()
            )));
        }
        let terms: Vec<OgdenTerm> = self
            .mu
            .iter()
            .zip(&self.alpha)
            .map(|(&mu, &alpha)| OgdenTerm { mu, alpha })
            .collect();
        Hyperfoam::new(&terms, &self.nu).map_err(|e| FoamError::Law(e.to_string()))
    }

    /// The shared Poisson ratio, if all νᵢ are equal.
    pub fn common_nu(&self) -> Option<f64> {
        let n0 = *self.nu.first()?;
        self.nu.iter().all(|&n| n == n0).then_some(n0)
    }

    /// All μᵢ multiplied by `f` (stress scales linearly with μᵢ at fixed αᵢ, νᵢ).
    pub fn scaled(&self, f: f64) -> FoamParams {
        FoamParams {
            mu: self.mu.iter().map(|m| m * f).collect(),
            ..self.clone()
        }
    }

    /// Uniaxial compression: nominal stress (kPa, compression positive) at compression
    /// strains ε_c (fraction, 0 ≤ ε_c < 1), λ = 1 − ε_c.
    pub fn compression_stress(&self, strains: &[f64]) -> Result<Vec<f64>, FoamError> {
        let law = self.law()?;
        strains
            .iter()
            .map(|&e| compression_stress(&law, e))
            .collect()
    }
}

/// Compression-positive nominal stress of `law` in uniaxial stress at compression strain `e`.
pub(crate) fn compression_stress(law: &Hyperfoam, e: f64) -> Result<f64, FoamError> {
    if e.is_nan() || e >= 1.0 {
        return Err(FoamError::Param(format!(
            "compression strain {e} is not below 1"
        )));
    }
    homogeneous::uniaxial_nominal_stress(law, -e)
        .map(|t| -t)
        .map_err(|err| FoamError::Law(err.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ν = 0: P = Σ 2μ/α (λ^(α−1) − 1/λ) (lateral stretch 1, J = λ), in closed form.
    #[test]
    fn uniaxial_nu0_matches_closed_form() {
        let p = FoamParams {
            mu: vec![3.0, -0.2],
            alpha: vec![12.0, -3.0],
            nu: vec![0.0, 0.0],
        };
        let e = [0.05, 0.3, 0.6, 0.8];
        let got = p.compression_stress(&e).unwrap();
        for (e, g) in e.iter().zip(got) {
            let l = 1.0 - e;
            let want: f64 = -(0..2)
                .map(|i| 2.0 * p.mu[i] / p.alpha[i] * (l.powf(p.alpha[i] - 1.0) - 1.0 / l))
                .sum::<f64>();
            assert!((g - want).abs() < 1e-10 * want.abs(), "{g} vs {want}");
        }
    }

    /// ν ≠ 0, shared: the lateral stretch is λ^(−ν) and P = (1/λ) Σ 2μ/α (λ^α − λ^(−αν)).
    #[test]
    fn uniaxial_shared_nu_matches_closed_form() {
        let p = FoamParams {
            mu: vec![4.0, 0.5],
            alpha: vec![8.0, 2.0],
            nu: vec![0.2, 0.2],
        };
        let law = p.law().unwrap();
        for e in [0.1, 0.4, 0.7] {
            let l: f64 = 1.0 - e;
            let st = homogeneous::uniaxial(&law, l).unwrap();
            assert!(
                (st.stretches[1] - l.powf(-0.2)).abs() < 1e-10,
                "{:?}",
                st.stretches
            );
            let want: f64 = -(0..2)
                .map(|i| {
                    2.0 * p.mu[i] / p.alpha[i] * (l.powf(p.alpha[i]) - l.powf(-p.alpha[i] * 0.2))
                        / l
                })
                .sum::<f64>();
            let got = compression_stress(&law, e).unwrap();
            assert!((got - want).abs() < 1e-9 * want.abs(), "{got} vs {want}");
        }
    }
}
