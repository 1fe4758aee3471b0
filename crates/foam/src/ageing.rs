//! Ageing: hardness loss with use, so that a study can compare a "showroom" cushion with a
//! "lifetime" one (thesis, conclusions: "a representative deterioration should be applied to
//! the cushions").
//!
//! Data (shared/reference/domain-facts.md §5.4): the ISO 3385:2014 constant-load pounding test
//! (80 000 cycles with a ≈ 750 N indenter) reports the **loss in hardness** in %; for molded HR
//! seat foam that loss is typically 5–15 % [U]. Model (an assumption, since the test reports one
//! number): the aged foam's whole compression curve is the new curve scaled by (1 − L), i.e.
//! every μᵢ is multiplied by (1 − L) at fixed αᵢ, νᵢ (stress is linear in μᵢ), so CV40 drops
//! by exactly L. "Lifetime" means the state after the ISO 3385 test, with L = 10 % by default
//! (the middle of 5–15 %) or the loss measured for the foam.

use crate::FoamError;
use crate::card::FoamCard;

/// Default ISO 3385 hardness loss, fraction (middle of the 5–15 % of domain-facts §5.4 [U]).
pub const ISO3385_DEFAULT_LOSS: f64 = 0.10;

/// The age of a foam.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub enum Age {
    /// New foam (no loss).
    Showroom,
    /// After the ISO 3385 fatigue test, with the given hardness loss (fraction).
    Lifetime { iso3385_loss: f64 },
    /// A given hardness loss (fraction).
    Loss(f64),
}

impl Age {
    /// Parses `showroom`, `lifetime` (ISO 3385 loss `iso3385_loss`) or a loss like `12%`.
    pub fn parse(s: &str, iso3385_loss: f64) -> Result<Age, FoamError> {
        let t = s.trim().to_ascii_lowercase();
        let age = match t.as_str() {
            "showroom" | "new" => Age::Showroom,
            "lifetime" | "iso3385" => Age::Lifetime { iso3385_loss },
            _ => match t.strip_suffix('%').map(|v| v.trim().parse::<f64>()) {
                Some(Ok(p)) => Age::Loss(p / 100.0),
                _ => {
                    return Err(FoamError::Param(format!(
                        "age '{s}': expected showroom, lifetime or a hardness loss such as 12%"
                    )));
                }
            },
        };
        let l = age.loss();
        if !(0.0..1.0).contains(&l) {
            return Err(FoamError::Param(format!(
                "age '{s}': a hardness loss of {:.1} % is outside 0–100 %",
                100.0 * l
            )));
        }
        Ok(age)
    }

    /// Hardness loss L as a fraction.
    pub fn loss(self) -> f64 {
        match self {
            Age::Showroom => 0.0,
            Age::Lifetime { iso3385_loss } => iso3385_loss,
            Age::Loss(l) => l,
        }
    }

    /// The aged card: μᵢ × (1 − L); the source says so.
    pub fn apply(self, card: &FoamCard) -> FoamCard {
        let l = self.loss();
        if l == 0.0 {
            return card.clone();
        }
        FoamCard {
            name: format!("{}_AGED{:.0}", card.name, 100.0 * l),
            params: card.params.scaled(1.0 - l),
            density_kg_m3: card.density_kg_m3,
            source: format!(
                "{} | aged: hardness loss {:.1} % (mu_i x {:.3}, seatlab_foam::ageing)",
                card.source,
                100.0 * l,
                1.0 - l
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::library::find;

    #[test]
    fn lifetime_drops_cv40_by_the_iso3385_loss() {
        let f = find("ID08").unwrap();
        let aged = Age::parse("lifetime", ISO3385_DEFAULT_LOSS)
            .unwrap()
            .apply(&f.card);
        let cv = |c: &FoamCard| c.params.compression_stress(&[0.4]).unwrap()[0];
        assert!((cv(&aged) / cv(&f.card) - 0.9).abs() < 1e-12);
        assert_eq!(Age::parse("12%", 0.1).unwrap(), Age::Loss(0.12));
        assert_eq!(Age::parse("showroom", 0.1).unwrap().apply(&f.card), f.card);
        assert!(Age::parse("120%", 0.1).is_err() && Age::parse("old", 0.1).is_err());
    }
}
