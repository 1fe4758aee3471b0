//! Optimiser benchmark: a test problem of [`crate::functions`] solved by MOGA-II or
//! NSGA-II over several seeds, each scored by hypervolume and IGD of the feasible
//! non-dominated set of its final population (what pymoo's `res.F` holds).
//!
//! Hypervolume normalisation: each objective is mapped by `(f − ideal)/(nadir − ideal)`
//! with the ideal and nadir points of the sampled true front ([`reference_front`]), and
//! the reference point is 1.1 in every normalised objective; points beyond it do not
//! count. IGD is in the original objective units against the same front sample.

use serde::Serialize;

use crate::error::{Result, StudyError};
use crate::functions::TestFunction;
use crate::optimize::metrics::{hypervolume, igd, reference_front};
use crate::optimize::{Algorithm, Constraint, Objective, Problem, Sense, Settings, run};

/// How the hypervolume is normalised.
#[derive(Clone, Debug, Serialize)]
pub struct Normalisation {
    pub ideal: Vec<f64>,
    pub nadir: Vec<f64>,
    pub reference_point: Vec<f64>,
    pub note: &'static str,
}

/// One seed's result.
#[derive(Clone, Debug, Serialize)]
pub struct SeedResult {
    pub seed: u64,
    pub hypervolume: f64,
    pub igd: f64,
    pub seconds: f64,
    pub evaluations: usize,
    /// Objective vectors of the final feasible non-dominated set.
    pub front: Vec<Vec<f64>>,
}

/// Medians over seeds.
#[derive(Clone, Debug, Serialize)]
pub struct Medians {
    pub hypervolume: f64,
    pub igd: f64,
    pub seconds: f64,
}

/// The whole benchmark report.
#[derive(Clone, Debug, Serialize)]
pub struct BenchReport {
    pub problem: String,
    pub algorithm: String,
    pub population: usize,
    pub generations: usize,
    pub normalisation: Normalisation,
    pub seeds: Vec<SeedResult>,
    pub median: Medians,
    /// The true-front sample IGD is measured against.
    pub reference_front: Vec<Vec<f64>>,
}

/// Median of a list (mean of the two middle values for an even count).
pub fn median(v: &[f64]) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let n = s.len();
    if n == 0 {
        f64::NAN
    } else if n % 2 == 1 {
        s[n / 2]
    } else {
        0.5 * (s[n / 2 - 1] + s[n / 2])
    }
}

/// Normalised hypervolume of a front (see the module doc).
pub fn normalised_hypervolume(front: &[Vec<f64>], norm: &Normalisation) -> f64 {
    let scaled: Vec<Vec<f64>> = front
        .iter()
        .map(|f| {
            f.iter()
                .zip(norm.ideal.iter().zip(&norm.nadir))
                .map(|(v, (lo, hi))| (v - lo) / (hi - lo))
                .collect()
        })
        .collect();
    hypervolume(&scaled, &norm.reference_point)
}

/// Runs `algorithm` on `problem` for seeds `0..seeds`.
pub fn run_benchmark(
    problem: &str,
    algorithm: &Algorithm,
    seeds: u64,
    population: usize,
    generations: usize,
) -> Result<BenchReport> {
    let tf = TestFunction::by_name(problem)
        .filter(|t| t.n_objectives >= 2)
        .ok_or_else(|| StudyError::Invalid(format!("unknown multi-objective problem '{problem}' (zdt1, zdt2, zdt3, dtlz2, bnh, tnk, osy)")))?;
    let front = reference_front(problem).expect("every multi-objective problem has a front");
    let m = tf.n_objectives;
    let ideal: Vec<f64> = (0..m)
        .map(|k| front.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min))
        .collect();
    let nadir: Vec<f64> = (0..m)
        .map(|k| front.iter().map(|p| p[k]).fold(f64::NEG_INFINITY, f64::max))
        .collect();
    let norm = Normalisation {
        ideal,
        nadir,
        reference_point: vec![1.1; m],
        note: "objectives scaled by (f - ideal)/(nadir - ideal) of the true front; reference point 1.1 per objective",
    };
    let problem_def = Problem {
        variables: &tf.variables,
        evaluator: &tf,
        objectives: (0..m)
            .map(|k| Objective {
                output: k,
                sense: Sense::Minimize,
            })
            .collect(),
        constraints: (m..tf.outputs.len())
            .map(|k| Constraint {
                output: k,
                lower: None,
                upper: Some(0.0),
            })
            .collect(),
    };
    let mut results = Vec::new();
    for seed in 0..seeds {
        let settings = Settings {
            population,
            generations,
            seed,
            initial: None,
        };
        let out = run(&problem_def, algorithm, &settings, &mut |_| {})?;
        let f: Vec<Vec<f64>> = out
            .final_front
            .iter()
            .map(|&i| out.records[i].f.clone())
            .collect();
        results.push(SeedResult {
            seed,
            hypervolume: normalised_hypervolume(&f, &norm),
            igd: igd(&f, &front),
            seconds: out.seconds,
            evaluations: out.records.len(),
            front: f,
        });
    }
    let med = |g: fn(&SeedResult) -> f64| median(&results.iter().map(g).collect::<Vec<_>>());
    let median = Medians {
        hypervolume: med(|r| r.hypervolume),
        igd: med(|r| r.igd),
        seconds: med(|r| r.seconds),
    };
    Ok(BenchReport {
        problem: problem.into(),
        algorithm: match algorithm {
            Algorithm::Moga2(_) => "moga2".into(),
            Algorithm::Nsga2(_) => "nsga2".into(),
        },
        population,
        generations,
        normalisation: norm,
        seeds: results,
        median,
        reference_front: front,
    })
}
