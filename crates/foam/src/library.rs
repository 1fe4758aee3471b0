//! The graded seat-foam library: ID01 (softest) … ID12 (hardest).
//!
//! **None of these is a measured foam.** No published HYPERFOAM parameter set or digitised
//! stress–strain curve of a seat foam was available to this project (shared/reference/
//! domain-facts.md §5.1: the parameter tables of Grujicic 2009 and others could not be read;
//! the thesis' Figs. 13–14 have no numbers). Each entry is therefore *derived*:
//!
//! - **Hardness** (ISO 3386-1 CV40) graded geometrically from 2.5 to 9.0 kPa, spanning the
//!   CV40 ranges of domain-facts §5.2 — backrest ≈ 2.5–5 kPa and cushion ≈ 4–9 kPa [U] — with
//!   the cushion inserts ID07–ID09 (5.0–6.3 kPa) inside the "realistic" cushion hardness
//!   4–6.2 kPa of Wang et al. 2019, SAE 2019-01-5024 [V], and the bolsters harder than the
//!   inserts (thesis: "in the cushion and backrest flank areas … a stiffer mixture").
//! - **Shape**: one reference curve for all grades, HYPERFOAM N = 2 with ν = 0 (as the thesis'
//!   cards), α = (10, 2) with α₁ inside the typical 5–20 [U] of §5.1, and μ₂/μ₁ set so that the
//!   sag factor σ(65 %)/σ(25 %) is 2.5, inside the 1.0–3.5 range of §5.2 [V, low authority].
//!   The result has E₀ = 2Σμ ≈ 5.4 × CV40 (27 kPa at CV40 = 5 kPa, inside the 20–80 kPa [U]
//!   of §5.1). The μᵢ of a grade are those of the reference curve scaled to its CV40 (stress
//!   is linear in μᵢ at fixed αᵢ, νᵢ).
//! - **Density** interpolated linearly by grade inside the ranges of §5.2 [U]: backrest
//!   35–50 kg/m³, cushion 45–65 kg/m³ (used for gravity only).
//!
//! Replace an entry by a fit of a measured curve (`seatlab foam fit`) before relying on it.

use crate::FoamError;
use crate::card::FoamCard;
use crate::params::FoamParams;

/// Where in a seat a grade is meant to go.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Application {
    BackrestInsert,
    BackrestBolster,
    CushionInsert,
    CushionBolster,
}

impl Application {
    pub fn label(self) -> &'static str {
        match self {
            Application::BackrestInsert => "backrest insert",
            Application::BackrestBolster => "backrest bolster",
            Application::CushionInsert => "cushion insert",
            Application::CushionBolster => "cushion bolster",
        }
    }
}

/// One library foam.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct LibraryFoam {
    /// `ID01` … `ID12`.
    pub id: String,
    pub application: Application,
    /// Target ISO 3386-1 CV40, kPa (the card reproduces it).
    pub cv40_kpa: f64,
    pub density_kg_m3: f64,
    pub card: FoamCard,
}

/// Exponents of the reference curve.
pub const REFERENCE_ALPHA: [f64; 2] = [10.0, 2.0];
/// Sag factor σ(65 %)/σ(25 %) of the reference curve.
pub const REFERENCE_SAG: f64 = 2.5;
/// Softest and hardest CV40 of the grades, kPa.
pub const CV40_RANGE: (f64, f64) = (2.5, 9.0);

/// μ₁, μ₂ (kPa) of the reference curve for a given CV40: the 2 × 2 linear system
/// σ(40 %) = CV40 and σ(65 %) = sag · σ(25 %), σ linear in μᵢ (closed form for ν = 0:
/// σ_c = Σ 2μᵢ/αᵢ (1/λ − λ^(αᵢ−1)), λ = 1 − ε; evaluated here with the law itself).
fn reference_mu(cv40: f64) -> Result<[f64; 2], FoamError> {
    let unit = |i: usize, e: f64| -> Result<f64, FoamError> {
        let p = FoamParams {
            mu: vec![1.0],
            alpha: vec![REFERENCE_ALPHA[i]],
            nu: vec![0.0],
        };
        Ok(p.compression_stress(&[e])?[0])
    };
    let a = [
        [unit(0, 0.40)?, unit(1, 0.40)?],
        [
            unit(0, 0.65)? - REFERENCE_SAG * unit(0, 0.25)?,
            unit(1, 0.65)? - REFERENCE_SAG * unit(1, 0.25)?,
        ],
    ];
    let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    Ok([cv40 * a[1][1] / det, -cv40 * a[1][0] / det])
}

/// The twelve library foams, softest first.
pub fn library() -> Result<Vec<LibraryFoam>, FoamError> {
    let (lo, hi) = CV40_RANGE;
    (1..=12)
        .map(|g: usize| {
            let cv40 = lo * (hi / lo).powf((g - 1) as f64 / 11.0);
            let (application, density) = match g {
                1..=3 => (Application::BackrestInsert, 35.0 + (g - 1) as f64 * 2.5),
                4..=6 => (Application::BackrestBolster, 42.5 + (g - 4) as f64 * 3.75),
                7..=9 => (Application::CushionInsert, 45.0 + (g - 7) as f64 * 5.0),
                _ => (Application::CushionBolster, 55.0 + (g - 10) as f64 * 5.0),
            };
            let mu = reference_mu(cv40)?;
            let id = format!("ID{g:02}");
            let source = format!(
                "DERIVED, not measured: {} grade {g}/12, CV40 {cv40:.2} kPa graded in the ISO 3386-1 ranges of domain-facts 5.2; \
                 shape = seatlab reference curve (N=2, nu=0, alpha=10,2, sag factor 2.5); density {density:.1} kg/m3 [U]. \
                 See seatlab_foam::library docs.",
                application.label()
            );
            Ok(LibraryFoam {
                id: id.clone(),
                application,
                cv40_kpa: cv40,
                density_kg_m3: density,
                card: FoamCard {
                    name: id,
                    params: FoamParams { mu: mu.to_vec(), alpha: REFERENCE_ALPHA.to_vec(), nu: vec![0.0, 0.0] },
                    density_kg_m3: Some(density),
                    source,
                },
            })
        })
        .collect()
}

/// Looks up `ID07` (case-insensitive; `7` and `ID7` also accepted).
pub fn find(id: &str) -> Result<LibraryFoam, FoamError> {
    let digits = id
        .trim()
        .trim_start_matches(['I', 'i'])
        .trim_start_matches(['D', 'd']);
    let n: usize = digits.parse().map_err(|_| {
        FoamError::Param(format!(
            "'{id}' is not a library foam: expected ID01 … ID12"
        ))
    })?;
    library()?
        .into_iter()
        .nth(n.wrapping_sub(1))
        .ok_or_else(|| {
            FoamError::Param(format!(
                "'{id}' is not a library foam: expected ID01 … ID12"
            ))
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each grade reproduces its CV40 and the sag factor, is stable, and the grades are ordered.
    #[test]
    fn grades_hit_their_targets() {
        let lib = library().unwrap();
        assert_eq!(lib.len(), 12);
        let mut last = 0.0;
        for f in &lib {
            let s = f
                .card
                .params
                .compression_stress(&[0.25, 0.40, 0.65])
                .unwrap();
            assert!(
                (s[1] - f.cv40_kpa).abs() < 1e-9 * f.cv40_kpa,
                "{}: {s:?}",
                f.id
            );
            assert!((s[2] / s[0] - REFERENCE_SAG).abs() < 1e-9);
            assert!(f.cv40_kpa > last);
            last = f.cv40_kpa;
            let e0 = 2.0 * f.card.params.mu.iter().sum::<f64>();
            assert!((5.0..6.0).contains(&(e0 / f.cv40_kpa)), "{}: E0 {e0}", f.id);
            let st = crate::stability::check(
                &f.card.params.law().unwrap(),
                crate::stability::Range::default(),
            );
            assert!(st.stable, "{}: {st:?}", f.id);
        }
        assert!((lib[0].cv40_kpa - 2.5).abs() < 1e-12 && (lib[11].cv40_kpa - 9.0).abs() < 1e-12);
        assert_eq!(find("id7").unwrap().id, "ID07");
        assert!(find("ID13").is_err() && find("foam").is_err());
    }
}
