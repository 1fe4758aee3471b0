//! Materials of the seat model: the four foam regions, the cover and the suspension layers.
//!
//! A foam is named in the seat TOML and that name is the material name in the model. The name is
//! resolved first against the TOML's own `[materials]` cards, then against the graded foam library
//! of `seatlab-foam` (`ID01`..`ID12`, whose cards are in kPa and kg/m³; converted here to MPa and
//! t/mm³).

use seatlab_model::{Material, MaterialLaw, OgdenTerm};

use crate::SeatError;
use crate::spec::{HyperfoamCard, MaterialCard, SeatSpec};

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

/// Resolves a region's foam name to a model material: a `[materials]` card of the seat, else a
/// foam-library ID.
pub fn foam_material(spec: &SeatSpec, region: &str, name: &str) -> Result<Material, SeatError> {
    if let Some((_, card)) = spec
        .materials
        .iter()
        .find(|(k, _)| k.eq_ignore_ascii_case(name))
    {
        return card_to_material(name, card);
    }
    let unknown = || SeatError::UnknownFoam {
        region: region.to_string(),
        name: name.to_string(),
    };
    let is_id = name.len() == 4
        && name[..2].eq_ignore_ascii_case("ID")
        && name[2..].bytes().all(|b| b.is_ascii_digit());
    if !is_id {
        return Err(unknown());
    }
    let foam = seatlab_foam::library::find(name).map_err(|_| unknown())?;
    let p = &foam.card.params;
    let card = MaterialCard {
        hyperfoam: HyperfoamCard {
            mu: p.mu.iter().map(|m| m * 1e-3).collect(),
            alpha: p.alpha.clone(),
            nu: p.nu.clone(),
        },
        density: foam.card.density_kg_m3.map(|r| r * 1e-12),
    };
    card_to_material(&foam.id, &card)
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

    fn card() -> MaterialCard {
        MaterialCard {
            hyperfoam: HyperfoamCard {
                mu: vec![0.0146],
                alpha: vec![8.0],
                nu: vec![0.0],
            },
            density: Some(5.5e-11),
        }
    }

    /// Library foams arrive in MPa and t/mm³, unchanged otherwise (the foam crate's own card).
    #[test]
    fn library_ids_resolve_to_the_foam_crate_cards() {
        let spec = SeatSpec::default();
        let m = foam_material(&spec, "CUSHION_INSERT", "id08").unwrap();
        let lib = seatlab_foam::library::find("ID08").unwrap().card;
        assert_eq!(m.name, "ID08");
        let Some(MaterialLaw::Hyperfoam { terms, nu }) = m.law else {
            panic!("{m:?}")
        };
        for (t, (mu, a)) in terms
            .iter()
            .zip(lib.params.mu.iter().zip(&lib.params.alpha))
        {
            assert_eq!((t.mu, t.alpha), (mu * 1e-3, *a));
        }
        assert_eq!(nu, lib.params.nu);
        assert_eq!(m.density, lib.density_kg_m3.map(|r| r * 1e-12));
        let e = foam_material(&spec, "CUSHION_INSERT", "ID13")
            .unwrap_err()
            .to_string();
        assert!(e.contains("ID13"), "{e}");
    }

    #[test]
    fn bad_cards_are_refused_with_the_reason() {
        let mut card = card();
        let one = card_to_material("X", &card).unwrap();
        let Some(MaterialLaw::Hyperfoam { terms, .. }) = one.law else {
            panic!()
        };
        assert_eq!(terms.len(), 2, "N = 1 is written as two half terms for ccx");
        assert_eq!(terms[0].mu + terms[1].mu, 0.0146);
        card.hyperfoam.nu = vec![0.5];
        let e = card_to_material("X", &card).unwrap_err().to_string();
        assert!(e.contains("nu must lie"), "{e}");
        card.hyperfoam.nu = vec![0.0, 0.0];
        let e = card_to_material("X", &card).unwrap_err().to_string();
        assert!(e.contains("1 to 3 terms"), "{e}");
    }
}
