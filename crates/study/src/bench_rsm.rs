//! Response-surface accuracy benchmark on analytic functions (Borehole 8-D, wing weight
//! 10-D): trained on the thesis' design mix — a 64-run two-level fractional factorial
//! (maximum resolution) plus a 100-run optimised Latin hypercube — and tested on 1000
//! uniform random points; R² and MAE per technique (definitions in [`crate::rsm::cv`]).
//! The training and test sets can be written as CSV so that another library
//! (bench/rsm_compare.py: scikit-learn) is scored on exactly the same data.

use std::path::Path;

use serde::Serialize;

use crate::doe::{fractional_factorial, latin_hypercube, monte_carlo, realize};
use crate::error::{Result, StudyError};
use crate::functions::TestFunction;
use crate::output::tables::{num, write_csv};
use crate::rsm::cv::{mae, r2};
use crate::rsm::{Technique, fit};

/// Accuracy of one technique on the test set.
#[derive(Clone, Debug, Serialize)]
pub struct RsmScore {
    pub technique: String,
    pub r2: f64,
    pub mae: f64,
    pub fit_seconds: f64,
}

/// The benchmark report.
#[derive(Clone, Debug, Serialize)]
pub struct RsmBenchReport {
    pub function: String,
    pub train: usize,
    pub test: usize,
    pub scores: Vec<RsmScore>,
}

/// Points and values of a data set.
pub type Dataset = (Vec<Vec<f64>>, Vec<f64>);

/// Training (64 fractional factorial + 100 LHS) and test (1000 random) sets.
pub fn datasets(f: &TestFunction, seed: u64) -> Result<(Dataset, Dataset)> {
    let k = f.variables.len();
    let mut x = realize(&f.variables, &fractional_factorial(k, 64)?.unit());
    x.extend(realize(&f.variables, &latin_hypercube(100, k, seed, None)));
    let test = realize(
        &f.variables,
        &monte_carlo(1000, k, seed.wrapping_add(1_000_003)),
    );
    let y = x.iter().map(|p| f.eval(p)[0]).collect();
    let ty = test.iter().map(|p| f.eval(p)[0]).collect();
    Ok(((x, y), (test, ty)))
}

fn dump(path: &Path, f: &TestFunction, x: &[Vec<f64>], y: &[f64]) -> Result<()> {
    let header: Vec<String> = f
        .variables
        .iter()
        .map(|v| v.name.clone())
        .chain(["y".to_string()])
        .collect();
    let rows: Vec<Vec<String>> = x
        .iter()
        .zip(y)
        .map(|(p, v)| p.iter().chain([v]).map(|&a| num(a)).collect())
        .collect();
    write_csv(path, &header, &rows)
}

/// Runs the benchmark for `function` (`borehole` or `wing_weight`); with `dump_dir`, writes
/// `<function>_train.csv` and `<function>_test.csv` there.
pub fn run_rsm_benchmark(
    function: &str,
    techniques: &[Technique],
    seed: u64,
    dump_dir: Option<&Path>,
) -> Result<RsmBenchReport> {
    let f = TestFunction::by_name(function)
        .filter(|t| t.outputs.len() == 1)
        .ok_or_else(|| {
            StudyError::Invalid(format!(
                "unknown response-surface benchmark '{function}' (borehole, wing_weight)"
            ))
        })?;
    let ((x, y), (tx, ty)) = datasets(&f, seed)?;
    if let Some(d) = dump_dir {
        dump(&d.join(format!("{function}_train.csv")), &f, &x, &y)?;
        dump(&d.join(format!("{function}_test.csv")), &f, &tx, &ty)?;
    }
    let scores = techniques
        .iter()
        .map(|t| {
            let start = std::time::Instant::now();
            let m = fit(t, &x, &y, seed)?;
            let fit_seconds = start.elapsed().as_secs_f64();
            let p: Vec<f64> = tx.iter().map(|v| m.predict(v)).collect();
            Ok(RsmScore {
                technique: t.label(),
                r2: r2(&p, &ty),
                mae: mae(&p, &ty),
                fit_seconds,
            })
        })
        .collect::<Result<_>>()?;
    Ok(RsmBenchReport {
        function: function.into(),
        train: x.len(),
        test: tx.len(),
        scores,
    })
}
