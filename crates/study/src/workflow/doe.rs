//! `study doe`: builds the designs of every `[[doe]]` block, evaluates them (resumably, in
//! parallel), and writes the results and the sensitivity analysis.

use std::fmt::Write as _;
use std::sync::atomic::Ordering;

use serde::Serialize;

use super::evaluator;
use crate::config::{DoeSpec, StudyFile};
use crate::doe;
use crate::error::{Result, StudyError};
use crate::output::plots::heatmap;
use crate::output::tables::{num, write_csv, write_matrix};
use crate::runner::{LoggedEvaluator, evaluate_all};
use crate::sensitivity::{correlation_matrix, effects, pearson, spearman};
use crate::variables::Variable;

/// What `study doe` did.
#[derive(Debug, Serialize)]
pub struct DoeSummary {
    pub designs: usize,
    pub evaluated: usize,
    pub reused: usize,
    pub failed: usize,
    pub notes: Vec<String>,
}

/// Designs of one `[[doe]]` block in variable values, whether it is a two-level design,
/// and a note (resolution, aliases, space-filling quality).
fn build(
    spec: &DoeSpec,
    vars: &[Variable],
    study: &StudyFile,
    aliases: &mut String,
) -> Result<(Vec<Vec<f64>>, bool, String)> {
    let k = vars.len();
    let runs = spec.runs.unwrap_or(0);
    Ok(match spec.algorithm.as_str() {
        "full_factorial" => {
            let levels: Vec<usize> = vars
                .iter()
                .map(|v| spec.levels.or(v.count()).unwrap_or(2))
                .collect();
            let d = doe::full_factorial(&levels)?;
            let two = levels.iter().all(|&l| l == 2);
            let n = d.len();
            (
                doe::realize(vars, &d),
                two,
                format!("full factorial, levels {levels:?}: {n} runs"),
            )
        }
        "fractional_factorial" => {
            let ff = doe::fractional_factorial(k, runs)?;
            let letters: Vec<String> = ff
                .aliases
                .letters
                .iter()
                .zip(vars)
                .map(|(l, v)| format!("{l} = {}", v.name))
                .collect();
            let _ = writeln!(
                aliases,
                "2^({k}-{}) fractional factorial, {runs} runs, resolution {}",
                k - runs.trailing_zeros() as usize,
                ff.resolution
            );
            let _ = writeln!(aliases, "factors: {}", letters.join(", "));
            let _ = writeln!(aliases, "generators: {}", ff.generators.join(", "));
            let _ = writeln!(
                aliases,
                "defining relation: {}",
                ff.aliases.defining_relation
            );
            let _ = writeln!(aliases, "aliases (effects of order <= 3):");
            for l in &ff.aliases.lines {
                let _ = writeln!(aliases, "  {l}");
            }
            let note = format!(
                "fractional factorial {runs} runs, resolution {}, generators {}",
                ff.resolution,
                ff.generators.join(", ")
            );
            (doe::realize(vars, &ff.unit()), true, note)
        }
        "plackett_burman" => {
            let pb = doe::plackett_burman(k)?;
            let unit: Vec<Vec<f64>> = pb
                .iter()
                .map(|r| r.iter().map(|&c| if c > 0 { 1.0 } else { 0.0 }).collect())
                .collect();
            let n = unit.len();
            (
                doe::realize(vars, &unit),
                true,
                format!("Plackett-Burman: {n} runs"),
            )
        }
        "lhs" => {
            let u = doe::latin_hypercube(runs, k, spec.seed, spec.iterations);
            let note = format!(
                "Latin hypercube {runs} runs: centred L2 discrepancy {:.4}, max |column correlation| {:.4}",
                doe::centred_l2_discrepancy(&u),
                doe::max_abs_correlation(&u)
            );
            (doe::realize(vars, &u), false, note)
        }
        "sobol" => (
            doe::realize(vars, &doe::sobol(runs, k, 0)?),
            false,
            format!("Sobol sequence: {runs} runs"),
        ),
        "monte_carlo" => (
            doe::realize(vars, &doe::monte_carlo(runs, k, spec.seed)),
            false,
            format!("Monte Carlo: {runs} runs"),
        ),
        "table" => {
            let path = study.dir.join(spec.table.as_deref().unwrap_or_default());
            let d = doe::read_design_table(&path, vars)?;
            let n = d.len();
            (d, false, format!("table {}: {n} runs", path.display()))
        }
        other => {
            return Err(StudyError::Invalid(format!(
                "unknown DOE algorithm '{other}'"
            )));
        }
    })
}

/// Runs the `doe` step.
pub fn run_doe(study: &StudyFile) -> Result<DoeSummary> {
    let vars = study.variables()?;
    let outs = study.output_names()?;
    if study.doe.is_empty() {
        return Err(StudyError::input(&study.path, "no [[doe]] block"));
    }
    let out = study.output_dir();
    std::fs::create_dir_all(&out).map_err(|e| StudyError::io(&out, e))?;
    let mut designs = Vec::new();
    let mut source = Vec::new();
    let mut two_level = Vec::new();
    let mut notes = Vec::new();
    let mut aliases = String::new();
    for (b, spec) in study.doe.iter().enumerate() {
        let (d, two, note) = build(spec, &vars, study, &mut aliases).map_err(|e| {
            StudyError::input(
                &study.path,
                format!("[[doe]] block {} ({}): {e}", b + 1, spec.algorithm),
            )
        })?;
        for x in d {
            designs.push(x);
            source.push(spec.algorithm.clone());
            two_level.push(two);
        }
        notes.push(note);
    }
    if !aliases.is_empty() {
        let p = out.join("aliases.txt");
        std::fs::write(&p, &aliases).map_err(|e| StudyError::io(&p, e))?;
    }
    let names: Vec<String> = vars.iter().map(|v| v.name.clone()).collect();
    let header: Vec<String> = ["id".to_string(), "source".into()]
        .into_iter()
        .chain(names.iter().cloned())
        .collect();
    let rows: Vec<Vec<String>> = designs
        .iter()
        .enumerate()
        .map(|(i, x)| {
            [i.to_string(), source[i].clone()]
                .into_iter()
                .chain(x.iter().map(|&v| num(v)))
                .collect()
        })
        .collect();
    write_csv(&out.join("doe.csv"), &header, &rows)?;

    let inner = evaluator(study)?;
    let log = LoggedEvaluator::open(inner.as_ref(), &out.join("runs.jsonl"))?;
    if log.skipped_lines > 0 {
        notes.push(format!(
            "runs.jsonl: {} unreadable line(s) skipped",
            log.skipped_lines
        ));
    }
    let results = evaluate_all(&log, &designs);
    let header: Vec<String> = header
        .into_iter()
        .chain(outs.iter().cloned())
        .chain(["status".to_string(), "error".into()])
        .collect();
    let rows: Vec<Vec<String>> = results
        .iter()
        .enumerate()
        .map(|(i, y)| {
            let mut r = rows[i].clone();
            match y {
                Ok(y) => {
                    r.extend(y.iter().map(|&v| num(v)));
                    r.extend(["ok".to_string(), String::new()]);
                }
                Err(e) => {
                    r.extend(outs.iter().map(|_| String::new()));
                    r.extend(["failed".to_string(), e.to_string()]);
                }
            }
            r
        })
        .collect();
    write_csv(&out.join("results.csv"), &header, &rows)?;

    // Sensitivity on the successful runs.
    let ok: Vec<usize> = (0..designs.len()).filter(|&i| results[i].is_ok()).collect();
    if ok.len() >= 3 {
        let all: Vec<String> = names.iter().chain(&outs).cloned().collect();
        let data: Vec<Vec<f64>> = ok
            .iter()
            .map(|&i| {
                designs[i]
                    .iter()
                    .chain(results[i].as_ref().unwrap())
                    .copied()
                    .collect()
            })
            .collect();
        let p = correlation_matrix(&all, &data, pearson);
        let s = correlation_matrix(&all, &data, spearman);
        write_matrix(&out.join("correlation_pearson.csv"), &all, &p.r)?;
        write_matrix(&out.join("correlation_spearman.csv"), &all, &s.r)?;
        heatmap(
            &out.join("correlation.png"),
            &format!("{}: Pearson correlation", study.study.name),
            &all,
            &p.r,
            0.3,
        )?;
        let fx: Vec<usize> = ok.iter().copied().filter(|&i| two_level[i]).collect();
        if fx.len() >= 4 {
            let x: Vec<Vec<f64>> = fx.iter().map(|&i| designs[i].clone()).collect();
            let mut rows = Vec::new();
            for (o, name) in outs.iter().enumerate() {
                let y: Vec<f64> = fx
                    .iter()
                    .map(|&i| results[i].as_ref().unwrap()[o])
                    .collect();
                let e = effects(&vars, &x, &y, name)?;
                rows.extend(
                    e.main
                        .iter()
                        .map(|(v, val)| vec![name.clone(), v.clone(), num(*val)]),
                );
                rows.extend(
                    e.interactions
                        .iter()
                        .map(|(a, b, val)| vec![name.clone(), format!("{a}*{b}"), num(*val)]),
                );
            }
            write_csv(
                &out.join("effects.csv"),
                &["output".into(), "effect".into(), "estimate".into()],
                &rows,
            )?;
        }
    }
    Ok(DoeSummary {
        designs: designs.len(),
        evaluated: log.evaluated.load(Ordering::Relaxed),
        reused: log.reused.load(Ordering::Relaxed),
        failed: results.iter().filter(|r| r.is_err()).count(),
        notes,
    })
}
