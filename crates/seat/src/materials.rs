//! Materials of the seat model: the four foam regions, the cover and the suspension layers.
//!
//! A foam is named in the seat TOML and that name is the material name in the model. The name is
//! resolved against the TOML's own `[materials]` cards. The default seat carries four one-term
//! HYPERFOAM cards (ν = 0) whose μ is set from a compression stress value at 40 % (CV40) inside the
//! published ranges, as derived in [`mu_for_cv40`].

use std::collections::BTreeMap;

use seatlab_model::{Material, MaterialLaw, OgdenTerm};

use crate::SeatError;
use crate::spec::{HyperfoamCard, MaterialCard, SeatSpec};

/// Ogden exponent of the default foam cards; α ≈ 5–20 is typical of fits to molded seat foam
/// (domain-facts §5.1, [U]).
pub const DEFAULT_ALPHA: f64 = 8.0;

/// Nominal compressive stress of a one-term HYPERFOAM with ν = 0 in uniaxial compression to the
/// stretch λ (MPa, positive in compression). With β = 0 there is no lateral expansion, J = λ, and
/// W = 2μ/α² (λ^α − 1 − α ln λ) (Ogden 1972; Abaqus Theory Manual §4.6.1 HYPERFOAM), so the nominal
/// stress is T = dW/dλ = (2μ/α)(λ^(α−1) − λ⁻¹), negative in compression.
pub fn uniaxial_compression_stress(mu: f64, alpha: f64, lambda: f64) -> f64 {
    -(2.0 * mu / alpha) * (lambda.powf(alpha - 1.0) - 1.0 / lambda)
}

/// μ (MPa) of a one-term ν = 0 HYPERFOAM with exponent α whose stress at 40 % compression (λ = 0.6)
/// equals `cv40` (MPa): inverts [`uniaxial_compression_stress`], which is linear in μ.
pub fn mu_for_cv40(cv40: f64, alpha: f64) -> f64 {
    cv40 / uniaxial_compression_stress(1.0, alpha, 0.6)
}

fn foam_card(cv40_kpa: f64, density: f64) -> MaterialCard {
    MaterialCard {
        hyperfoam: HyperfoamCard {
            mu: vec![mu_for_cv40(cv40_kpa * 1e-3, DEFAULT_ALPHA)],
            alpha: vec![DEFAULT_ALPHA],
            nu: vec![0.0],
        },
        density: Some(density),
    }
}

/// The default seat's foam cards. CV40 and density per region (domain-facts §5.2):
/// - cushion insert: CV40 6 kPa — inside the cushion CV40 range 4–9 kPa [U] and the realistic cushion
///   hardness Ph 4–6.2 kPa (Wang et al. 2019) [V]; density 55 kg/m³ (cushion 45–65 kg/m³ [U]);
/// - cushion lateral: CV40 8 kPa, firmer bolsters [U], 60 kg/m³;
/// - backrest insert: CV40 3.5 kPa — backrest range 2.5–5 kPa [U]; 42 kg/m³ (35–50 kg/m³ [U]);
/// - backrest lateral: CV40 5 kPa [U], 45 kg/m³.
///
/// These are placeholders inside published ranges, not measured foams: replace them by fitted cards.
pub fn default_cards() -> BTreeMap<String, MaterialCard> {
    [
        ("CUSHION_INSERT_FOAM", foam_card(6.0, 55e-12)),
        ("CUSHION_LATERAL_FOAM", foam_card(8.0, 60e-12)),
        ("BACKREST_INSERT_FOAM", foam_card(3.5, 42e-12)),
        ("BACKREST_LATERAL_FOAM", foam_card(5.0, 45e-12)),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_string(), v))
    .collect()
}

/// Turns a user card into a model material, checking that the three lists have one entry per term,
/// 1 ≤ N ≤ 3, μᵢαᵢ > 0 (positive initial shear modulus) and −1 < νᵢ < 0.5.
pub fn card_to_material(name: &str, card: &MaterialCard) -> Result<Material, SeatError> {
    let h = &card.hyperfoam;
    let bad = |why: String| SeatError::Material {
        name: name.to_string(),
        why,
    };
    let n = h.mu.len();
    if n == 0 || n > 3 || h.alpha.len() != n || h.nu.len() != n {
        return Err(bad(format!(
            "hyperfoam needs 1 to 3 terms with as many mu, alpha and nu values (got {}, {}, {})",
            n,
            h.alpha.len(),
            h.nu.len()
        )));
    }
    let mu0: f64 = h.mu.iter().zip(&h.alpha).map(|(m, a)| m * a).sum();
    if mu0.is_nan() || mu0 <= 0.0 {
        return Err(bad(format!(
            "the initial shear modulus sum(mu*alpha)/2 must be positive (got {})",
            mu0 / 2.0
        )));
    }
    if let Some(nu) = h.nu.iter().find(|nu| !(**nu > -1.0 && **nu < 0.5)) {
        return Err(bad(format!("nu must lie in (-1, 0.5), got {nu}")));
    }
    if let Some(d) = card.density.filter(|d| d.is_nan() || *d < 0.0) {
        return Err(bad(format!("density must be >= 0, got {d}")));
    }
    let mut terms: Vec<OgdenTerm> =
        h.mu.iter()
            .zip(&h.alpha)
            .map(|(&mu, &alpha)| OgdenTerm { mu, alpha })
            .collect();
    let mut nu = h.nu.clone();
    if n == 1 {
        // CalculiX 2.20 aborts on `*HYPERFOAM, N=1` (checked on a one-element deck and on the
        // ISO 3386 block of verification/ccx); W is linear in μ at fixed α and ν, so two equal
        // terms of μ/2 are the same material and run in both codes.
        terms = vec![
            OgdenTerm {
                mu: 0.5 * h.mu[0],
                alpha: h.alpha[0]
            };
            2
        ];
        nu = vec![h.nu[0]; 2];
    }
    Ok(Material {
        name: name.to_ascii_uppercase(),
        law: Some(MaterialLaw::Hyperfoam { terms, nu }),
        density: card.density,
    })
}

/// Resolves a region's foam name to a model material.
pub fn foam_material(spec: &SeatSpec, region: &str, name: &str) -> Result<Material, SeatError> {
    let card = spec
        .materials
        .iter()
        .find(|(k, _)| k.eq_ignore_ascii_case(name))
        .map(|(_, c)| c)
        .ok_or_else(|| SeatError::UnknownFoam {
            region: region.to_string(),
            name: name.to_string(),
        })?;
    card_to_material(name, card)
}

/// Linear elastic material (cover, suspension) with an optional density.
pub fn elastic(name: &str, e: f64, nu: f64, density: Option<f64>) -> Material {
    Material {
        name: name.to_string(),
        law: Some(MaterialLaw::LinearElastic { e, nu }),
        density,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed-form stress matches a central finite difference of the strain energy
    /// W = 2μ/α² (λ^α − 1 − α ln λ), and the default cards meet their CV40 targets.
    #[test]
    fn uniaxial_stress_is_energy_derivative_and_cv40_targets_hold() {
        let (mu, alpha) = (0.0146, 8.0);
        let w = |l: f64| 2.0 * mu / (alpha * alpha) * (l.powf(alpha) - 1.0 - alpha * l.ln());
        for l in [0.3, 0.6, 0.9] {
            let h = 1e-6;
            let fd = (w(l + h) - w(l - h)) / (2.0 * h);
            approx::assert_relative_eq!(
                -fd,
                uniaxial_compression_stress(mu, alpha, l),
                max_relative = 1e-6
            );
        }
        let cards = default_cards();
        let card = &cards["CUSHION_INSERT_FOAM"].hyperfoam;
        let cv40 = uniaxial_compression_stress(card.mu[0], card.alpha[0], 0.6);
        approx::assert_relative_eq!(cv40, 6.0e-3, max_relative = 1e-12);
    }

    #[test]
    fn bad_cards_are_refused_with_the_reason() {
        let mut card = default_cards()["CUSHION_INSERT_FOAM"].clone();
        card.hyperfoam.nu = vec![0.5];
        let e = card_to_material("X", &card).unwrap_err().to_string();
        assert!(e.contains("nu must lie"), "{e}");
        card.hyperfoam.nu = vec![0.0, 0.0];
        let e = card_to_material("X", &card).unwrap_err().to_string();
        assert!(e.contains("1 to 3 terms"), "{e}");
    }
}
