//! `study fit`: cross-validates every response-surface technique on every output of the
//! DOE results, writes the accuracy table (the thesis' Table 8) and the choice of the
//! best technique per output, and plots out-of-fold predictions against the truth.

use serde::Serialize;

use super::{read_results, write_json};
use crate::config::{StudyFile, parse_technique};
use crate::error::{Result, StudyError};
use crate::output::plots::predicted_vs_true;
use crate::output::tables::{num, write_csv};
use crate::rsm::Technique;
use crate::rsm::cv::{AccuracyRow, compare};

/// What `study fit` did.
#[derive(Debug, Serialize)]
pub struct FitSummary {
    pub training: usize,
    pub validation: usize,
    pub table: Vec<AccuracyRow>,
}

/// Runs the `fit` step.
pub fn run_fit(study: &StudyFile) -> Result<FitSummary> {
    let spec = study
        .fit
        .as_ref()
        .ok_or_else(|| StudyError::input(&study.path, "no [fit] section"))?;
    let vars: Vec<String> = study.variables.iter().map(|v| v.name.clone()).collect();
    let all_outs = study.output_names()?;
    let outs = spec.outputs.clone().unwrap_or_else(|| all_outs.clone());
    let out = study.output_dir();
    let runs = read_results(&out.join("results.csv"), &vars, &all_outs)?;
    if runs.len() <= spec.validation + 2 {
        return Err(StudyError::Fit(format!(
            "{} successful runs, too few to fit (validation holds {})",
            runs.len(),
            spec.validation
        )));
    }
    let techniques: Vec<Technique> = match &spec.techniques {
        Some(t) => t
            .iter()
            .map(|s| parse_technique(s).map_err(StudyError::Invalid))
            .collect::<Result<_>>()?,
        None => Technique::defaults(),
    };
    let n_train = runs.len() - spec.validation;
    let (train, val) = runs.split_at(n_train);
    let x: Vec<Vec<f64>> = train.iter().map(|r| r.1.clone()).collect();
    let vx: Vec<Vec<f64>> = val.iter().map(|r| r.1.clone()).collect();
    let mut table = Vec::new();
    let mut choice = serde_json::Map::new();
    for name in &outs {
        let o = study.output_index(name, "fit")?;
        let y: Vec<f64> = train.iter().map(|r| r.2[o]).collect();
        let vy: Vec<f64> = val.iter().map(|r| r.2[o]).collect();
        let v = (!vx.is_empty()).then_some((vx.as_slice(), vy.as_slice()));
        let (rows, preds, best) = compare(
            name,
            &techniques,
            &x,
            &y,
            v,
            spec.folds.min(x.len()),
            spec.seed,
        );
        let best = best
            .ok_or_else(|| StudyError::Fit(format!("no technique could be fitted to '{name}'")))?;
        choice.insert(
            name.clone(),
            serde_json::to_value(&techniques[best]).expect("serialisable"),
        );
        if let Some(p) = &preds[best] {
            let file = out.join(format!("pred_vs_true_{name}.png"));
            let title = format!(
                "{name}: {} ({}-fold CV, R² {:.3})",
                rows[best].technique, spec.folds, rows[best].cv_r2
            );
            predicted_vs_true(&file, &title, &y, p)?;
        }
        table.extend(rows);
    }
    let header: Vec<String> = [
        "output",
        "technique",
        "cv_mae",
        "cv_r2",
        "validation_mae",
        "validation_r2",
        "chosen",
        "error",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let rows: Vec<Vec<String>> = table
        .iter()
        .map(|r| {
            vec![
                r.output.clone(),
                r.technique.clone(),
                num(r.cv_mae),
                num(r.cv_r2),
                num(r.val_mae),
                num(r.val_r2),
                r.chosen.to_string(),
                r.error.clone().unwrap_or_default(),
            ]
        })
        .collect();
    write_csv(&out.join("rsm_accuracy.csv"), &header, &rows)?;
    write_json(
        &out.join("rsm_choice.json"),
        &serde_json::Value::Object(choice),
    )?;
    Ok(FitSummary {
        training: n_train,
        validation: spec.validation,
        table,
    })
}
