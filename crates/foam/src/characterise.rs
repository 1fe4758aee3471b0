//! One call from a test file to a recommended material card: cycles and their hysteresis and
//! CV40, HYPERFOAM fits of order 1–3 to the selected cycle's average curve, a Drucker verdict
//! for each, and the order an engineer would pick.
//!
//! Recommendation rule (accuracy vs. stability): never an unstable set; N = 2 by default; N = 3
//! only if it is stable, N = 2 misses the curve by more than [`NEEDS_N3_RMS_PERCENT`] RMS, and
//! N = 3 cuts that error by at least a quarter; N = 1 only if neither 2 nor 3 is stable.

use crate::FoamError;
use crate::cycles::{Curve, Cycle, CycleSummary, select_cycle, split_cycles};
use crate::fit::{Fit, FitOptions, fit};
use crate::stability::{self, Range, Stability};
use crate::testfile::TestData;

/// RMS curve error (%) above which N = 2 is considered not accurate enough.
pub const NEEDS_N3_RMS_PERCENT: f64 = 2.0;

/// Points of the average curve that is fitted.
const CURVE_POINTS: usize = 71;

/// A fit with its stability verdict.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct OrderReport {
    #[serde(flatten)]
    pub fit: Fit,
    pub stability: Stability,
}

/// Everything `seatlab foam fit` reports.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Characterisation {
    pub file: String,
    /// Unit of every stress and μᵢ in the report (energies are kJ/m³).
    pub stress_unit: &'static str,
    /// The cycle whose average curve was fitted (1-based).
    pub cycle_evaluated: usize,
    pub cycles: Vec<CycleSummary>,
    pub fits: Vec<OrderReport>,
    pub recommended_order: Option<usize>,
    pub recommendation: String,
    /// The fitted curve (average of loading and unloading of the evaluated cycle).
    #[serde(skip)]
    pub curve: Curve,
    /// All cycles of the test (for figures).
    #[serde(skip)]
    pub all_cycles: Vec<Cycle>,
}

impl Characterisation {
    /// The report of the recommended order, if any.
    pub fn recommended(&self) -> Option<&OrderReport> {
        let n = self.recommended_order?;
        self.fits.iter().find(|f| f.fit.order == n)
    }
}

/// Analyses a test: splits cycles, fits `orders` to the average curve of cycle `cycle`.
pub fn characterise(
    test: &TestData,
    cycle: usize,
    orders: &[usize],
    opt: &FitOptions,
    range: Range,
) -> Result<Characterisation, FoamError> {
    let cycles = split_cycles(test)?;
    let chosen = select_cycle(test, &cycles, cycle)?;
    let curve = chosen.average_curve(CURVE_POINTS);
    let mut fits = Vec::new();
    for &n in orders {
        let f = fit(&curve, n, opt)?;
        let stability = stability::check(&f.params.law()?, range);
        fits.push(OrderReport { fit: f, stability });
    }
    let (recommended_order, recommendation) = recommend(&fits);
    Ok(Characterisation {
        file: test.file.display().to_string(),
        stress_unit: "kPa",
        cycle_evaluated: cycle,
        cycles: cycles.iter().map(Cycle::summary).collect(),
        all_cycles: cycles.clone(),
        fits,
        recommended_order,
        recommendation,
        curve,
    })
}

/// The recommended order and the reason, by the rule of the module docs.
pub fn recommend(fits: &[OrderReport]) -> (Option<usize>, String) {
    let get = |n: usize| fits.iter().find(|f| f.fit.order == n && f.stability.stable);
    let rms = |f: &OrderReport| f.fit.rms_error_percent;
    match (get(1), get(2), get(3)) {
        (_, Some(f2), Some(f3)) if rms(f2) > NEEDS_N3_RMS_PERCENT && rms(f3) < 0.75 * rms(f2) => (
            Some(3),
            format!(
                "N = 3: N = 2 misses the curve by {:.2} % RMS (> {NEEDS_N3_RMS_PERCENT} %), N = 3 by {:.2} %; both stable",
                rms(f2),
                rms(f3)
            ),
        ),
        (_, Some(f2), _) => (
            Some(2),
            format!("N = 2: stable, {:.2} % RMS; N = 3 not needed", rms(f2)),
        ),
        (_, None, Some(f3)) => (
            Some(3),
            format!(
                "N = 3: N = 2 is unstable or not fitted; N = 3 stable, {:.2} % RMS",
                rms(f3)
            ),
        ),
        (Some(f1), None, None) => (
            Some(1),
            format!("N = 1: the only stable fit, {:.2} % RMS", rms(f1)),
        ),
        (None, None, None) => (
            None,
            "no stable fit: do not use these cards; check the data or fix ν".into(),
        ),
    }
}
