//! Drucker stability of a HYPERFOAM parameter set over a strain range, in the four
//! homogeneous test modes Abaqus checks: uniaxial, equibiaxial, planar and volumetric.
//!
//! A state is Drucker-stable when dτ : d ln λ > 0 for every increment, i.e. the principal
//! tangent D_ab = ∂τ_a/∂ ln λ_b is positive definite (Abaqus Theory Manual §4.6.1; Abaqus
//! Analysis User's Manual §22.5.1 "material evaluation"). States and the test itself come from
//! `seatlab_materials::homogeneous` (lateral stretches solved for zero lateral stress). A mode
//! whose lateral stretch has no solution at some strain is reported unstable there.

use seatlab_materials::{Hyperfoam, MaterialError, homogeneous};

/// The four deformation modes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Mode {
    Uniaxial,
    Equibiaxial,
    Planar,
    Volumetric,
}

impl Mode {
    pub const ALL: [Mode; 4] = [
        Mode::Uniaxial,
        Mode::Equibiaxial,
        Mode::Planar,
        Mode::Volumetric,
    ];

    fn stretches(self, law: &Hyperfoam, l: f64) -> Result<[f64; 3], MaterialError> {
        Ok(match self {
            Mode::Uniaxial => homogeneous::uniaxial(law, l)?.stretches,
            Mode::Equibiaxial => homogeneous::equibiaxial(law, l)?.stretches,
            Mode::Planar => homogeneous::planar(law, l)?.stretches,
            Mode::Volumetric => [l; 3],
        })
    }
}

/// Strain range of the check: nominal strain λ − 1 from `-compression` to `tension`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Range {
    /// Largest compression checked, e.g. 0.9 (λ = 0.1).
    pub compression: f64,
    /// Largest tension checked, e.g. 1.0 (λ = 2).
    pub tension: f64,
    /// Strain step of the sweep.
    pub step: f64,
}

impl Default for Range {
    /// Compression to 90 % (beyond the 70 % of ISO 3386-1) and tension to 100 %.
    fn default() -> Self {
        Range {
            compression: 0.9,
            tension: 1.0,
            step: 0.01,
        }
    }
}

/// Verdict for one mode: the unstable strains nearest to the undeformed state, if any.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ModeVerdict {
    pub mode: Mode,
    pub stable: bool,
    /// Smallest compression strain (λ − 1 < 0) found unstable.
    pub unstable_in_compression_at: Option<f64>,
    /// Smallest tension strain (λ − 1 > 0) found unstable.
    pub unstable_in_tension_at: Option<f64>,
}

/// Verdict over all modes.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Stability {
    pub stable: bool,
    pub range: Range,
    pub modes: Vec<ModeVerdict>,
}

/// Checks Drucker stability of `law` in all four modes over `range`.
pub fn check(law: &Hyperfoam, range: Range) -> Stability {
    let n_c = (range.compression / range.step).round() as usize;
    let n_t = (range.tension / range.step).round() as usize;
    let stable_at = |mode: Mode, strain: f64| -> bool {
        mode.stretches(law, 1.0 + strain)
            .and_then(|s| homogeneous::is_drucker_stable(law, s))
            .unwrap_or(false)
    };
    let modes: Vec<ModeVerdict> = Mode::ALL
        .iter()
        .map(|&mode| {
            let first = |sign: f64, n: usize| {
                (1..=n)
                    .map(|i| sign * i as f64 * range.step)
                    .find(|&e| !stable_at(mode, e))
            };
            let c = first(-1.0, n_c);
            let t = first(1.0, n_t);
            ModeVerdict {
                mode,
                stable: c.is_none() && t.is_none(),
                unstable_in_compression_at: c,
                unstable_in_tension_at: t,
            }
        })
        .collect();
    Stability {
        stable: modes.iter().all(|m| m.stable),
        range,
        modes,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::FoamParams;

    /// A single term with μα > 0 and ν = 0 is stable everywhere (W convex in ln λ per term).
    #[test]
    fn one_term_foam_is_stable() {
        let law = FoamParams {
            mu: vec![10.0],
            alpha: vec![8.0],
            nu: vec![0.0],
        }
        .law()
        .unwrap();
        let s = check(&law, Range::default());
        assert!(s.stable, "{s:?}");
    }

    /// A strong negative-exponent term (μ₂ < 0, α₂ < 0: negative strain energy) dominates in
    /// compression: the set is unstable there. Independent check: along uniaxial compression the
    /// Kirchhoff stress τ₁ = λ T₁ must increase with ln λ for stability (D₁₁ > 0 with free
    /// lateral stretches implies it); we find by finite differences where dτ₁/d ln λ < 0 and
    /// expect the Drucker sweep to flag uniaxial compression at or before that strain.
    #[test]
    fn known_unstable_set_is_flagged() {
        let p = FoamParams {
            mu: vec![0.5, -0.4],
            alpha: vec![2.0, -4.0],
            nu: vec![0.0, 0.0],
        };
        let law = p.law().unwrap();
        let s = check(&law, Range::default());
        assert!(!s.stable);
        let uni = &s.modes[0];
        let flagged = uni
            .unstable_in_compression_at
            .expect("uniaxial compression should be flagged");
        let tau = |e: f64| (1.0 + e) * homogeneous::uniaxial_nominal_stress(&law, e).unwrap();
        let fd_unstable = (1..90)
            .map(|i| -(i as f64) * 0.01)
            .find(|&e| {
                let h = 1e-5;
                (tau(e + h) - tau(e - h)) / ((1.0 + e + h).ln() - (1.0 + e - h).ln()) < 0.0
            })
            .expect("the uniaxial Kirchhoff stress should soften somewhere in compression");
        assert!(
            flagged >= fd_unstable - 1e-9,
            "flagged at {flagged}, softening from {fd_unstable}"
        );
    }
}
