//! `study rank`: linear MCDM ranking of the Pareto set written by `study optimize`, the
//! top N exported, and (with `verify`) the top N re-evaluated by the true evaluator with
//! the table of surrogate-versus-true errors (the thesis' Fig. 44).

use serde::Serialize;

use super::evaluator;
use crate::config::StudyFile;
use crate::error::{Result, StudyError};
use crate::mcdm::{Criterion, rank};
use crate::optimize::Sense;
use crate::output::tables::{num, write_csv};
use crate::runner::{LoggedEvaluator, evaluate_all};

/// What `study rank` did.
#[derive(Debug, Serialize)]
pub struct RankSummary {
    pub ranked: usize,
    pub top: Vec<usize>,
    /// Largest |surrogate − true| / |true| over the verified designs and objectives, %.
    pub max_relative_error_percent: Option<f64>,
    pub failed_verifications: usize,
}

/// Runs the `rank` step; `verify` re-evaluates the top designs with the true evaluator.
pub fn run_rank(study: &StudyFile, verify: bool) -> Result<RankSummary> {
    let opt = study
        .optimize
        .as_ref()
        .ok_or_else(|| StudyError::input(&study.path, "no [optimize] section"))?;
    let out = study.output_dir();
    let path = out.join("pareto.csv");
    let mut rdr = csv::Reader::from_path(&path).map_err(|e| {
        StudyError::input(&path, format!("{e} (run `seatlab study optimize` first)"))
    })?;
    let header: Vec<String> = rdr
        .headers()
        .map_err(|e| StudyError::input(&path, e.to_string()))?
        .iter()
        .map(String::from)
        .collect();
    let records: Vec<csv::StringRecord> = rdr
        .records()
        .collect::<std::result::Result<_, _>>()
        .map_err(|e| StudyError::input(&path, e.to_string()))?;
    if records.is_empty() {
        return Err(StudyError::input(
            &path,
            "the Pareto set is empty (no feasible design)",
        ));
    }
    let col = |n: &str| {
        header
            .iter()
            .position(|h| h == n)
            .ok_or_else(|| StudyError::input(&path, format!("line 1: no column '{n}'")))
    };
    let value = |r: &csv::StringRecord, c: usize, line: usize| -> Result<f64> {
        r.get(c).and_then(|s| s.parse().ok()).ok_or_else(|| {
            StudyError::input(
                &path,
                format!("line {line}: column '{}' is not a number", header[c]),
            )
        })
    };
    let specs: Vec<(String, f64, f64)> = match &study.rank {
        Some(r) if !r.criteria.is_empty() => r
            .criteria
            .iter()
            .map(|c| (c.output.clone(), c.weight, c.alpha))
            .collect(),
        _ => opt
            .objectives
            .iter()
            .map(|o| (o.output.clone(), 1.0, 1.0))
            .collect(),
    };
    let cols: Vec<usize> = specs.iter().map(|s| col(&s.0)).collect::<Result<_>>()?;
    let f: Vec<Vec<f64>> = records
        .iter()
        .enumerate()
        .map(|(i, r)| {
            specs
                .iter()
                .zip(&cols)
                .map(|(s, &c)| {
                    let v = value(r, c, i + 2)?;
                    let sense = opt
                        .objectives
                        .iter()
                        .find(|o| o.output == s.0)
                        .map_or(Sense::Minimize, |o| o.sense);
                    Ok(if sense == Sense::Maximize { -v } else { v })
                })
                .collect()
        })
        .collect::<Result<_>>()?;
    let criteria: Vec<Criterion> = specs
        .iter()
        .enumerate()
        .map(|(j, s)| Criterion {
            column: j,
            weight: s.1,
            alpha: s.2,
        })
        .collect();
    let (order, u) = rank(&f, &criteria);
    let top_n = study.rank.as_ref().map_or(10, |r| r.top).min(order.len());
    let rank_header: Vec<String> = ["rank".to_string(), "utility".into()]
        .into_iter()
        .chain(header.iter().cloned())
        .collect();
    let rows: Vec<Vec<String>> = order
        .iter()
        .enumerate()
        .map(|(k, &i)| {
            [(k + 1).to_string(), num(u[i])]
                .into_iter()
                .chain(records[i].iter().map(String::from))
                .collect()
        })
        .collect();
    write_csv(&out.join("ranking.csv"), &rank_header, &rows)?;
    write_csv(&out.join("top.csv"), &rank_header, &rows[..top_n])?;
    let id_c = col("id")?;
    let top: Vec<usize> = order[..top_n]
        .iter()
        .map(|&i| {
            records[i]
                .get(id_c)
                .and_then(|s| s.parse().ok())
                .unwrap_or(usize::MAX)
        })
        .collect();
    let mut summary = RankSummary {
        ranked: order.len(),
        top,
        max_relative_error_percent: None,
        failed_verifications: 0,
    };
    if verify {
        let vars = study.variables()?;
        let xc: Vec<usize> = vars.iter().map(|v| col(&v.name)).collect::<Result<_>>()?;
        let x: Vec<Vec<f64>> = order[..top_n]
            .iter()
            .map(|&i| {
                xc.iter()
                    .map(|&c| value(&records[i], c, i + 2))
                    .collect::<Result<Vec<f64>>>()
            })
            .collect::<Result<_>>()?;
        let inner = evaluator(study)?;
        let log = LoggedEvaluator::open(inner.as_ref(), &out.join("verify_runs.jsonl"))?;
        let truth = evaluate_all(&log, &x);
        let all_outs = study.output_names()?;
        let mut vrows = Vec::new();
        let mut max_rel: f64 = 0.0;
        for (k, (&i, t)) in order[..top_n].iter().zip(&truth).enumerate() {
            let Ok(t) = t else {
                summary.failed_verifications += 1;
                continue;
            };
            for o in opt
                .objectives
                .iter()
                .map(|o| &o.output)
                .chain(opt.constraints.iter().map(|c| &c.output))
            {
                let pred = value(&records[i], col(o)?, i + 2)?;
                let tv = t[all_outs
                    .iter()
                    .position(|n| n == o)
                    .expect("validated output")];
                let rel = if tv != 0.0 {
                    100.0 * (pred - tv).abs() / tv.abs()
                } else {
                    f64::NAN
                };
                if rel.is_finite() {
                    max_rel = max_rel.max(rel);
                }
                vrows.push(vec![
                    (k + 1).to_string(),
                    records[i].get(id_c).unwrap_or("").to_string(),
                    o.clone(),
                    num(pred),
                    num(tv),
                    num((pred - tv).abs()),
                    num(rel),
                ]);
            }
        }
        let h: Vec<String> = [
            "rank",
            "id",
            "output",
            "predicted",
            "true",
            "abs_error",
            "rel_error_percent",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        write_csv(&out.join("verification.csv"), &h, &vrows)?;
        summary.max_relative_error_percent = Some(max_rel);
    }
    Ok(summary)
}
