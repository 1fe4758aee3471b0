//! Mergl's discomfort guidelines (Mergl 2006, as summarised in the thesis' Table 5) checked
//! per zone, with the distance outside each range and one combined discomfort score.
//!
//! Table 5 (load % of the part's total; pressures in kPa):
//!
//! | zones | load % | max pressure | mean pressure |
//! |---|---|---|---|
//! | 10/11 | 24.5–28.5 | < 20 | 5.5–6.5 |
//! | 13/14 | < 14 | < 7 | < 4 |
//! | 16/17 | < 3 | – | < 0.2 |
//! | 1/2 | – | 2–7 | – |
//! | 4 | 20–50 | 2–7 | – |
//! | 6 | 20–30 | 2–7 | – |
//! | 8 | – | > 0 | – |
//! | 7/9 | > 0 | 2–7 | – |
//!
//! **Combined score** (seatlab's definition): each criterion c gives a normalised distance
//! δ_c = d_c / s_c, where d_c is the distance of the value outside its range (0 inside) and
//! s_c the range's width for a two-sided range, its bound for a one-sided one; a failed
//! "> 0" criterion counts δ = 1. The score is the weighted mean D = Σ w_c·δ_c / Σ w_c, with
//! weights from the strength of relation Mergl found (thesis ch. 5: "strong" for 13/14 → 1,
//! "acceptable" for max and mean pressure in 10/11 → 0.5, the others → 0.25). D = 0 when every
//! criterion holds; D = 0.1 means criteria are missed on average by 10 % of their scale.

use crate::metrics::ZoneMetrics;
use serde::Serialize;

/// Which metric a criterion bounds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// Zone load %, of the part's total.
    LoadPct,
    /// Maximum pressure, kPa.
    MaxKpa,
    /// Mean pressure of loaded cells, kPa.
    MeanKpa,
}

/// An admissible range: `lo < x` / `lo ≤ x` and `x ≤ hi`; `None` = unbounded side.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Range {
    /// Lower bound.
    pub lo: Option<f64>,
    /// Upper bound.
    pub hi: Option<f64>,
    /// Whether the lower bound is strict ("> 0").
    pub strict_lo: bool,
}

/// One guideline of Table 5.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Criterion {
    /// The zones it applies to (each zone is checked on its own).
    pub zones: &'static [u8],
    /// The bounded metric.
    pub quantity: Quantity,
    /// The range.
    pub range: Range,
    /// Weight in the combined score (strength of relation).
    pub weight: f64,
}

const fn two(lo: f64, hi: f64) -> Range {
    Range {
        lo: Some(lo),
        hi: Some(hi),
        strict_lo: false,
    }
}
const fn below(hi: f64) -> Range {
    Range {
        lo: None,
        hi: Some(hi),
        strict_lo: false,
    }
}
const POSITIVE: Range = Range {
    lo: Some(0.0),
    hi: None,
    strict_lo: true,
};

const fn c(zones: &'static [u8], quantity: Quantity, range: Range, weight: f64) -> Criterion {
    Criterion {
        zones,
        quantity,
        range,
        weight,
    }
}

/// Table 5, in the order of the table.
pub const MERGL: [Criterion; 16] = [
    c(&[10, 11], Quantity::LoadPct, two(24.5, 28.5), 0.25),
    c(&[10, 11], Quantity::MaxKpa, below(20.0), 0.5),
    c(&[10, 11], Quantity::MeanKpa, two(5.5, 6.5), 0.5),
    c(&[13, 14], Quantity::LoadPct, below(14.0), 1.0),
    c(&[13, 14], Quantity::MaxKpa, below(7.0), 1.0),
    c(&[13, 14], Quantity::MeanKpa, below(4.0), 1.0),
    c(&[16, 17], Quantity::LoadPct, below(3.0), 0.25),
    c(&[16, 17], Quantity::MeanKpa, below(0.2), 0.25),
    c(&[1, 2], Quantity::MaxKpa, two(2.0, 7.0), 0.25),
    c(&[4], Quantity::LoadPct, two(20.0, 50.0), 0.25),
    c(&[4], Quantity::MaxKpa, two(2.0, 7.0), 0.25),
    c(&[6], Quantity::LoadPct, two(20.0, 30.0), 0.25),
    c(&[6], Quantity::MaxKpa, two(2.0, 7.0), 0.25),
    c(&[8], Quantity::MaxKpa, POSITIVE, 0.25),
    c(&[7, 9], Quantity::LoadPct, POSITIVE, 0.25),
    c(&[7, 9], Quantity::MaxKpa, two(2.0, 7.0), 0.25),
];

/// The result of one criterion on one zone.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Check {
    /// Zone number.
    pub zone: u8,
    /// The bounded metric.
    pub quantity: Quantity,
    /// The zone's value.
    pub value: f64,
    /// The admissible range.
    pub range: Range,
    /// Whether the value lies in the range.
    pub pass: bool,
    /// Distance outside the range, in the metric's unit (0 when passing).
    pub distance: f64,
    /// Normalised distance δ (see the module doc).
    pub normalised: f64,
    /// Weight in the combined score.
    pub weight: f64,
}

/// All checks of a part and the combined score.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Assessment {
    /// One entry per (criterion, zone) whose zone is present.
    pub checks: Vec<Check>,
    /// Checks passed.
    pub passed: usize,
    /// Combined discomfort score D (module doc), dimensionless, 0 = all criteria met.
    pub discomfort_score: f64,
}

impl Range {
    /// Distance of `x` outside the range and normalised distance (module doc).
    pub fn distance(&self, x: f64) -> (f64, f64) {
        let scale = match (self.lo, self.hi) {
            (Some(a), Some(b)) => b - a,
            (None, Some(b)) => b.abs(),
            (Some(a), None) => a.abs(),
            (None, None) => 1.0,
        };
        if self.strict_lo && self.lo.is_some_and(|a| x <= a) {
            let d = self.lo.unwrap_or(0.0) - x;
            let n = if scale > 0.0 { d / scale } else { 1.0 };
            return (d, n.max(1.0));
        }
        let d =
            self.lo.map_or(0.0, |a| (a - x).max(0.0)) + self.hi.map_or(0.0, |b| (x - b).max(0.0));
        (d, if scale > 0.0 { d / scale } else { d })
    }
}

/// Checks Table 5 on the zone metrics of one part (cushion or backrest).
pub fn assess(zones: &[ZoneMetrics]) -> Assessment {
    let mut checks = Vec::new();
    for cr in &MERGL {
        for &id in cr.zones {
            let Some(m) = zones.iter().find(|m| m.zone == id) else {
                continue;
            };
            let value = match cr.quantity {
                Quantity::LoadPct => m.load_pct,
                Quantity::MaxKpa => m.max_kpa,
                Quantity::MeanKpa => m.mean_kpa,
            };
            let (distance, normalised) = cr.range.distance(value);
            let strict_fail = cr.range.strict_lo && value <= cr.range.lo.unwrap_or(0.0);
            let pass = distance == 0.0 && !strict_fail;
            checks.push(Check {
                zone: id,
                quantity: cr.quantity,
                value,
                range: cr.range,
                pass,
                distance,
                normalised: if pass { 0.0 } else { normalised },
                weight: cr.weight,
            });
        }
    }
    let wsum: f64 = checks.iter().map(|c| c.weight).sum();
    let score = if wsum > 0.0 {
        checks.iter().map(|c| c.weight * c.normalised).sum::<f64>() / wsum
    } else {
        0.0
    };
    Assessment {
        passed: checks.iter().filter(|c| c.pass).count(),
        checks,
        discomfort_score: score,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn zm(zone: u8, load_pct: f64, max_kpa: f64, mean_kpa: f64) -> ZoneMetrics {
        ZoneMetrics {
            zone,
            name: "",
            load_pct,
            load_n: 0.0,
            max_kpa,
            mean_kpa,
            contact_area_cm2: 0.0,
        }
    }

    #[test]
    fn ideal_cushion_passes_and_scores_zero() {
        let z = [
            zm(10, 26.0, 15.0, 6.0),
            zm(11, 26.0, 15.0, 6.0),
            zm(13, 12.0, 5.0, 3.0),
            zm(14, 12.0, 5.0, 3.0),
            zm(16, 2.0, 1.0, 0.1),
            zm(17, 2.0, 1.0, 0.1),
        ];
        let a = assess(&z);
        assert_eq!(a.checks.len(), 16);
        assert_eq!(a.passed, 16);
        assert_eq!(a.discomfort_score, 0.0);
    }

    #[test]
    fn distances_by_hand() {
        // zone 13 load 16 % vs < 14: d = 2, δ = 2/14; zone 10 mean 7.0 vs 5.5–6.5: d = 0.5, δ = 0.5
        let z = [zm(10, 26.0, 15.0, 7.0), zm(13, 16.0, 5.0, 3.0)];
        let a = assess(&z);
        let c13 = a
            .checks
            .iter()
            .find(|c| c.zone == 13 && c.quantity == Quantity::LoadPct)
            .unwrap();
        assert!(
            !c13.pass
                && (c13.distance - 2.0).abs() < 1e-12
                && (c13.normalised - 2.0 / 14.0).abs() < 1e-12
        );
        let c10 = a
            .checks
            .iter()
            .find(|c| c.zone == 10 && c.quantity == Quantity::MeanKpa)
            .unwrap();
        assert!((c10.distance - 0.5).abs() < 1e-12 && (c10.normalised - 0.5).abs() < 1e-12);
        // weights: 10 → 0.25, 0.5, 0.5; 13 → 1, 1, 1; D = (0.5·0.5 + 1·2/14) / 4.25
        let expect = (0.5 * 0.5 + 2.0 / 14.0) / 4.25;
        assert!(
            (a.discomfort_score - expect).abs() < 1e-12,
            "{}",
            a.discomfort_score
        );
        // "> 0" fails at 0 with δ = 1
        let b = assess(&[zm(8, 0.0, 0.0, 0.0)]);
        assert!(!b.checks[0].pass && b.checks[0].normalised == 1.0);
    }
}
