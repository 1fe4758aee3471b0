//! Correlation of a simulated map with a group of subjects (thesis §4, "Correlation"):
//! a parameter (one metric of one zone) is *correlated* when the simulated value lies within
//! the subjects' [min, max]; the part's level of correlation is the share of correlated
//! parameters (the thesis reports 22 of 24 on the cushion, ≈ 91 %, and ≈ 88 % on the backrest).
//! The parameters are max pressure, mean pressure and load % of every zone of the part.

use crate::criteria::Quantity;
use crate::metrics::ZoneMetrics;
use serde::Serialize;

/// One parameter: the subjects' envelope and the simulated value.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Parameter {
    /// Zone number.
    pub zone: u8,
    /// Metric.
    pub quantity: Quantity,
    /// Lowest subject value.
    pub min: f64,
    /// Highest subject value.
    pub max: f64,
    /// The simulation's value.
    pub sim: f64,
    /// Whether min ≤ sim ≤ max.
    pub correlated: bool,
}

/// The correlation table of one part.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Correlation {
    /// Every (zone, metric) parameter, zones in the order of the simulation's table.
    pub parameters: Vec<Parameter>,
    /// Number of correlated parameters.
    pub correlated: usize,
    /// 100 · correlated / parameters, %.
    pub percent: f64,
}

/// The value of a metric in a zone table.
pub fn value(m: &ZoneMetrics, q: Quantity) -> f64 {
    match q {
        Quantity::LoadPct => m.load_pct,
        Quantity::MaxKpa => m.max_kpa,
        Quantity::MeanKpa => m.mean_kpa,
    }
}

/// Correlates `sim` with `subjects` (each a zone table of the same part). A zone missing from
/// every subject table is left out; `None` when there are no subjects.
pub fn correlate(subjects: &[Vec<ZoneMetrics>], sim: &[ZoneMetrics]) -> Option<Correlation> {
    if subjects.is_empty() {
        return None;
    }
    let mut parameters = Vec::new();
    for q in [Quantity::MaxKpa, Quantity::MeanKpa, Quantity::LoadPct] {
        for s in sim {
            let vals: Vec<f64> = subjects
                .iter()
                .filter_map(|t| t.iter().find(|m| m.zone == s.zone))
                .map(|m| value(m, q))
                .collect();
            if vals.is_empty() {
                continue;
            }
            let min = vals.iter().copied().fold(f64::INFINITY, f64::min);
            let max = vals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let v = value(s, q);
            parameters.push(Parameter {
                zone: s.zone,
                quantity: q,
                min,
                max,
                sim: v,
                correlated: v >= min && v <= max,
            });
        }
    }
    let correlated = parameters.iter().filter(|p| p.correlated).count();
    let percent = if parameters.is_empty() {
        0.0
    } else {
        100.0 * correlated as f64 / parameters.len() as f64
    };
    Some(Correlation {
        parameters,
        correlated,
        percent,
    })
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
    fn counts_parameters_inside_the_envelope() {
        let a = vec![zm(10, 20.0, 10.0, 5.0), zm(13, 10.0, 4.0, 2.0)];
        let b = vec![zm(10, 30.0, 14.0, 7.0), zm(13, 12.0, 6.0, 3.0)];
        // zone 10 all inside; zone 13 load 13 > 12 outside, max 6 on the bound (inside)
        let sim = vec![zm(10, 25.0, 12.0, 6.0), zm(13, 13.0, 6.0, 2.5)];
        let c = correlate(&[a, b], &sim).unwrap();
        assert_eq!(c.parameters.len(), 6);
        assert_eq!(c.correlated, 5);
        assert!((c.percent - 500.0 / 6.0).abs() < 1e-12);
        assert!(correlate(&[], &sim).is_none());
    }
}
