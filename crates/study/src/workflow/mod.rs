//! The study steps behind `seatlab study doe|fit|optimize|rank`, driven by a
//! [`StudyFile`]: each reads what the previous step wrote in the output directory and
//! writes its own tables and plots there.
//!
//! | step | reads | writes |
//! | --- | --- | --- |
//! | doe | study file (+ design CSV) | `doe.csv`, `runs.jsonl` (append-only log), `results.csv`, `aliases.txt`, `correlation_{pearson,spearman}.csv`, `correlation.png`, `effects.csv` |
//! | fit | `results.csv` | `rsm_accuracy.csv`, `rsm_choice.json`, `pred_vs_true_<output>.png` |
//! | optimize | `results.csv` + `rsm_choice.json` (on the surrogate) | `optimize_history.csv`, `pareto.csv`, `pareto.png`, `optimize_runs.jsonl` (on the evaluator) |
//! | rank | `pareto.csv` | `ranking.csv`, `top.csv`, `verification.csv` (with `--verify`) |

mod doe;
mod fit;
mod optimize;
mod rank;

pub use doe::{DoeSummary, run_doe};
pub use fit::{FitSummary, run_fit};
pub use optimize::{OptimizeSummary, run_optimize};
pub use rank::{RankSummary, run_rank};

use std::path::Path;

use crate::config::StudyFile;
use crate::error::{Result, StudyError};
use crate::evaluator::{CommandEvaluator, Evaluator};
use crate::functions::TestFunction;

/// The evaluator a study file names.
pub fn evaluator(study: &StudyFile) -> Result<Box<dyn Evaluator>> {
    let e = &study.evaluator;
    if let Some(f) = &e.function {
        return Ok(Box::new(TestFunction::by_name(f).ok_or_else(|| {
            StudyError::Invalid(format!("unknown function '{f}'"))
        })?));
    }
    Ok(Box::new(CommandEvaluator {
        command: e.command.clone().unwrap_or_default(),
        inputs: study.variables.iter().map(|v| v.name.clone()).collect(),
        outputs: study.output_names()?,
        workdir: Some(study.dir.clone()),
        timeout_s: e.timeout,
    }))
}

/// Successful runs of `results.csv`: `(id, x, y)` with x in variable order and y in
/// output order.
pub(crate) type Runs = Vec<(usize, Vec<f64>, Vec<f64>)>;

/// Reads the successful runs of a results table written by [`run_doe`].
pub(crate) fn read_results(path: &Path, vars: &[String], outs: &[String]) -> Result<Runs> {
    let mut rdr = csv::Reader::from_path(path)
        .map_err(|e| StudyError::input(path, format!("{e} (run `seatlab study doe` first)")))?;
    let header = rdr
        .headers()
        .map_err(|e| StudyError::input(path, e.to_string()))?
        .clone();
    let col = |n: &str| {
        header
            .iter()
            .position(|h| h == n)
            .ok_or_else(|| StudyError::input(path, format!("line 1: no column '{n}'")))
    };
    let id_c = col("id")?;
    let status_c = col("status")?;
    let xc: Vec<usize> = vars.iter().map(|v| col(v)).collect::<Result<_>>()?;
    let yc: Vec<usize> = outs.iter().map(|o| col(o)).collect::<Result<_>>()?;
    let mut runs = Vec::new();
    for (i, rec) in rdr.records().enumerate() {
        let line = i + 2;
        let rec = rec.map_err(|e| StudyError::input(path, format!("line {line}: {e}")))?;
        if rec.get(status_c) != Some("ok") {
            continue;
        }
        let parse = |c: usize| -> Result<f64> {
            rec.get(c).and_then(|s| s.parse().ok()).ok_or_else(|| {
                StudyError::input(
                    path,
                    format!("line {line}: column '{}' is not a number", &header[c]),
                )
            })
        };
        let id = rec
            .get(id_c)
            .and_then(|s| s.parse().ok())
            .ok_or_else(|| StudyError::input(path, format!("line {line}: bad id")))?;
        let x = xc.iter().map(|&c| parse(c)).collect::<Result<_>>()?;
        let y = yc.iter().map(|&c| parse(c)).collect::<Result<_>>()?;
        runs.push((id, x, y));
    }
    Ok(runs)
}

/// Writes a JSON value to a file.
pub(crate) fn write_json(path: &Path, v: &serde_json::Value) -> Result<()> {
    std::fs::write(
        path,
        serde_json::to_string_pretty(v).expect("serialisable") + "\n",
    )
    .map_err(|e| StudyError::io(path, e))
}
