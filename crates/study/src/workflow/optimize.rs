//! `study optimize`: MOGA-II or NSGA-II on the fitted response surfaces (the thesis'
//! virtual optimisation) or directly on the evaluator (resumable through its own log).

use std::collections::BTreeSet;

use serde::Serialize;

use super::{evaluator, read_results};
use crate::config::StudyFile;
use crate::error::{Result, StudyError};
use crate::evaluator::Evaluator;
use crate::optimize::{Algorithm, Constraint, Objective, Problem, Settings, run};
use crate::output::plots::pareto_plot;
use crate::output::tables::{num, write_csv};
use crate::rsm::{SurrogateSet, Technique, fit};
use crate::runner::LoggedEvaluator;

/// What `study optimize` did.
#[derive(Debug, Serialize)]
pub struct OptimizeSummary {
    pub evaluations: usize,
    pub failed: usize,
    pub pareto: usize,
    pub seconds: f64,
}

/// Response surfaces of `outputs` fitted on all DOE results with the chosen techniques.
fn surrogates(study: &StudyFile, outputs: &[String]) -> Result<SurrogateSet> {
    let out = study.output_dir();
    let path = out.join("rsm_choice.json");
    let text = std::fs::read_to_string(&path)
        .map_err(|e| StudyError::input(&path, format!("{e} (run `seatlab study fit` first)")))?;
    let choice: serde_json::Map<String, serde_json::Value> =
        serde_json::from_str(&text).map_err(|e| StudyError::input(&path, e.to_string()))?;
    let vars: Vec<String> = study.variables.iter().map(|v| v.name.clone()).collect();
    let all = study.output_names()?;
    let runs = read_results(&out.join("results.csv"), &vars, &all)?;
    let x: Vec<Vec<f64>> = runs.iter().map(|r| r.1.clone()).collect();
    let seed = study.fit.as_ref().map_or(0, |f| f.seed);
    let models = outputs
        .iter()
        .map(|name| {
            let t: Technique = choice
                .get(name)
                .cloned()
                .ok_or_else(|| {
                    StudyError::input(
                        &path,
                        format!("no response surface for '{name}' (add it to [fit] outputs)"),
                    )
                })
                .and_then(|v| {
                    serde_json::from_value(v).map_err(|e| StudyError::input(&path, e.to_string()))
                })?;
            let o = study.output_index(name, "optimize")?;
            let y: Vec<f64> = runs.iter().map(|r| r.2[o]).collect();
            fit(&t, &x, &y, seed)
        })
        .collect::<Result<_>>()?;
    Ok(SurrogateSet {
        names: outputs.to_vec(),
        models,
    })
}

/// Runs the `optimize` step.
pub fn run_optimize(study: &StudyFile) -> Result<OptimizeSummary> {
    let spec = study
        .optimize
        .as_ref()
        .ok_or_else(|| StudyError::input(&study.path, "no [optimize] section"))?;
    let vars = study.variables()?;
    let out = study.output_dir();
    std::fs::create_dir_all(&out).map_err(|e| StudyError::io(&out, e))?;
    // The outputs the problem needs, in a fixed order.
    let needed: Vec<String> = spec
        .objectives
        .iter()
        .map(|o| o.output.clone())
        .chain(spec.constraints.iter().map(|c| c.output.clone()))
        .collect::<BTreeSet<_>>()
        .into_iter()
        .collect();
    let inner;
    let surrogate;
    let logged;
    let eval: &dyn Evaluator = if spec.on == "surrogate" {
        surrogate = surrogates(study, &needed)?;
        &surrogate
    } else {
        inner = evaluator(study)?;
        logged = LoggedEvaluator::open(inner.as_ref(), &out.join("optimize_runs.jsonl"))?;
        &logged
    };
    let names = eval.output_names();
    let idx = |n: &String| {
        names
            .iter()
            .position(|m| m == n)
            .expect("needed outputs are present")
    };
    let problem = Problem {
        variables: &vars,
        evaluator: eval,
        objectives: spec
            .objectives
            .iter()
            .map(|o| Objective {
                output: idx(&o.output),
                sense: o.sense,
            })
            .collect(),
        constraints: spec
            .constraints
            .iter()
            .map(|c| Constraint {
                output: idx(&c.output),
                lower: c.lower,
                upper: c.upper,
            })
            .collect(),
    };
    let algorithm = match spec.algorithm.as_str() {
        "nsga2" => Algorithm::Nsga2(spec.nsga2.clone()),
        _ => Algorithm::Moga2(spec.moga2.clone()),
    };
    let settings = Settings {
        population: spec.population,
        generations: spec.generations,
        seed: spec.seed,
        initial: None,
    };
    let outcome = run(&problem, &algorithm, &settings, &mut |_| {})?;
    let vnames: Vec<String> = vars.iter().map(|v| v.name.clone()).collect();
    let header: Vec<String> = ["id", "generation"]
        .iter()
        .map(|s| s.to_string())
        .chain(vnames.iter().cloned())
        .chain(names.iter().cloned())
        .chain(["feasible".to_string(), "status".into(), "error".into()])
        .collect();
    let row = |r: &crate::optimize::Record| -> Vec<String> {
        let mut v: Vec<String> = vec![r.id.to_string(), r.generation.to_string()];
        v.extend(r.x.iter().map(|&x| num(x)));
        match &r.outputs {
            Ok(y) => {
                v.extend(y.iter().map(|&y| num(y)));
                v.extend([(r.cv == 0.0).to_string(), "ok".into(), String::new()]);
            }
            Err(e) => {
                v.extend(names.iter().map(|_| String::new()));
                v.extend(["false".to_string(), "failed".into(), e.to_string()]);
            }
        }
        v
    };
    let rows: Vec<Vec<String>> = outcome.records.iter().map(row).collect();
    write_csv(&out.join("optimize_history.csv"), &header, &rows)?;
    let front: Vec<Vec<String>> = outcome
        .archive_front
        .iter()
        .map(|&i| row(&outcome.records[i]))
        .collect();
    write_csv(&out.join("pareto.csv"), &header, &front)?;
    if problem.objectives.len() >= 2 {
        let (a, b) = (problem.objectives[0].output, problem.objectives[1].output);
        let pt = |r: &crate::optimize::Record| r.outputs.as_ref().ok().map(|y| (y[a], y[b]));
        let all: Vec<(f64, f64)> = outcome.records.iter().filter_map(pt).collect();
        let fr: Vec<(f64, f64)> = outcome
            .archive_front
            .iter()
            .filter_map(|&i| pt(&outcome.records[i]))
            .collect();
        let title = format!(
            "{}: {} on the {}",
            study.study.name, spec.algorithm, spec.on
        );
        pareto_plot(
            &out.join("pareto.png"),
            &title,
            (&names[a], &names[b]),
            &all,
            &fr,
        )?;
    }
    Ok(OptimizeSummary {
        evaluations: outcome.records.len(),
        failed: outcome
            .records
            .iter()
            .filter(|r| r.outputs.is_err())
            .count(),
        pareto: outcome.archive_front.len(),
        seconds: outcome.seconds,
    })
}
