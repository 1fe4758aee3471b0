//! Multi-objective optimisation of a [`Problem`] — outputs of any [`Evaluator`] (the true
//! one or a response surface) as objectives (minimised or maximised) and constraints
//! (bounds on outputs, feasibility first) — by MOGA-II ([`moga2`]) or NSGA-II
//! ([`nsga2`]). Both share one generational driver: the first generation is the initial
//! design (a DOE the user gives, else an optimised Latin hypercube, as the thesis' ULH of
//! 100), each later one `population` offspring; every generation is evaluated in parallel
//! (rayon) and every evaluation, failed ones included, is recorded. A failed evaluation
//! gets infinite violation, so it is never selected, and the run goes on.

pub mod metrics;
pub mod moga2;
pub mod nsga2;
pub mod pareto;

use std::collections::HashSet;
use std::time::Instant;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::error::{EvalError, Result, StudyError};
use crate::evaluator::Evaluator;
use crate::rng::Rng;
use crate::variables::Variable;
use pareto::Fitness;

/// Direction of an objective.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Sense {
    Minimize,
    Maximize,
}

/// An output to optimise.
#[derive(Clone, Debug)]
pub struct Objective {
    /// Index into the evaluator's outputs.
    pub output: usize,
    pub sense: Sense,
}

/// Bounds an output must respect: violation `max(0, y − upper) + max(0, lower − y)`.
#[derive(Clone, Debug)]
pub struct Constraint {
    pub output: usize,
    pub lower: Option<f64>,
    pub upper: Option<f64>,
}

/// What to optimise, over which variables, with which evaluator.
pub struct Problem<'a> {
    pub variables: &'a [Variable],
    pub evaluator: &'a dyn Evaluator,
    pub objectives: Vec<Objective>,
    pub constraints: Vec<Constraint>,
}

/// One evaluated design.
#[derive(Clone, Debug)]
pub struct Record {
    pub id: usize,
    /// 1-based generation (1 = initial design).
    pub generation: usize,
    pub x: Vec<f64>,
    pub outputs: std::result::Result<Vec<f64>, EvalError>,
    /// Objectives in minimisation form (∞ if the evaluation failed).
    pub f: Vec<f64>,
    /// Total constraint violation (0 feasible, ∞ failed).
    pub cv: f64,
}

/// Population size, number of generations and seed; optionally the initial design.
#[derive(Clone, Debug)]
pub struct Settings {
    pub population: usize,
    pub generations: usize,
    pub seed: u64,
    pub initial: Option<Vec<Vec<f64>>>,
}

/// The algorithm and its parameters.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(tag = "name", rename_all = "snake_case")]
pub enum Algorithm {
    Moga2(moga2::Moga2Params),
    Nsga2(nsga2::Nsga2Params),
}

/// The record of a run.
#[derive(Clone, Debug)]
pub struct Outcome {
    pub records: Vec<Record>,
    /// Record ids of the final population.
    pub final_population: Vec<usize>,
    /// Record ids of the feasible non-dominated designs of the final population.
    pub final_front: Vec<usize>,
    /// Record ids of the feasible non-dominated designs among all evaluations.
    pub archive_front: Vec<usize>,
    pub seconds: f64,
}

/// A member of the current population as the variation operators see it.
pub struct Parents<'p> {
    pub x: Vec<&'p [f64]>,
    pub fitness: &'p Fitness,
}

impl Problem<'_> {
    fn check(&self) -> Result<usize> {
        let n_out = self.evaluator.output_names().len();
        if self.objectives.is_empty() {
            return Err(StudyError::Invalid("no objective to optimise".into()));
        }
        for o in self
            .objectives
            .iter()
            .map(|o| o.output)
            .chain(self.constraints.iter().map(|c| c.output))
        {
            if o >= n_out {
                return Err(StudyError::Invalid(format!(
                    "output index {o} ≥ {n_out} outputs"
                )));
            }
        }
        Ok(n_out)
    }

    fn score(&self, y: &std::result::Result<Vec<f64>, EvalError>) -> (Vec<f64>, f64) {
        match y {
            Ok(y) => {
                let f = self
                    .objectives
                    .iter()
                    .map(|o| match o.sense {
                        Sense::Minimize => y[o.output],
                        Sense::Maximize => -y[o.output],
                    })
                    .collect();
                let cv = self
                    .constraints
                    .iter()
                    .map(|c| {
                        let v = y[c.output];
                        c.upper.map_or(0.0, |u| (v - u).max(0.0))
                            + c.lower.map_or(0.0, |l| (l - v).max(0.0))
                    })
                    .sum();
                (f, cv)
            }
            Err(_) => (vec![f64::INFINITY; self.objectives.len()], f64::INFINITY),
        }
    }
}

/// Runs `algorithm` on `problem`; `observer` sees every record as its generation
/// completes (in id order), e.g. to append it to a results file.
pub fn run(
    problem: &Problem,
    algorithm: &Algorithm,
    settings: &Settings,
    observer: &mut dyn FnMut(&Record),
) -> Result<Outcome> {
    problem.check()?;
    crate::variables::validate_all(problem.variables)?;
    if settings.population < 4 || settings.generations < 1 {
        return Err(StudyError::Invalid(format!(
            "population {} and generations {}: expected a population of at least 4 and at least 1 generation",
            settings.population, settings.generations
        )));
    }
    let start = Instant::now();
    let mut rng = Rng::new(settings.seed);
    let vars = problem.variables;
    let d = vars.len();
    let mut initial = match &settings.initial {
        Some(x) => x.clone(),
        None => crate::doe::realize(
            vars,
            &crate::doe::latin_hypercube(settings.population, d, settings.seed, Some(20_000)),
        ),
    };
    for x in &mut initial {
        if x.len() != d {
            return Err(StudyError::Invalid(format!(
                "initial design has {} values, expected {d}",
                x.len()
            )));
        }
        for (v, xi) in vars.iter().zip(x.iter_mut()) {
            *xi = v.snap(*xi);
        }
    }
    let mut records: Vec<Record> = Vec::new();
    let key = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<u64>>();
    let mut seen: HashSet<Vec<u64>> = HashSet::new();
    let mut evaluate =
        |xs: Vec<Vec<f64>>, generation: usize, records: &mut Vec<Record>| -> Vec<usize> {
            let outs: Vec<_> = xs
                .par_iter()
                .map(|x| problem.evaluator.evaluate(x))
                .collect();
            xs.into_iter()
                .zip(outs)
                .map(|(x, y)| {
                    let (f, cv) = problem.score(&y);
                    let id = records.len();
                    let r = Record {
                        id,
                        generation,
                        x,
                        outputs: y,
                        f,
                        cv,
                    };
                    observer(&r);
                    records.push(r);
                    id
                })
                .collect()
        };
    let mut pop = evaluate(initial, 1, &mut records);
    let use_archive = matches!(algorithm, Algorithm::Moga2(_));
    // Feasible non-dominated designs found so far, updated one record at a time.
    let mut archive: Vec<usize> = Vec::new();
    for &i in &pop {
        archive_insert(&mut archive, i, &records);
    }
    let fitness_of = |ids: &[usize], records: &[Record], n: usize| {
        let f: Vec<Vec<f64>> = ids.iter().map(|&i| records[i].f.clone()).collect();
        let cv: Vec<f64> = ids.iter().map(|&i| records[i].cv).collect();
        let (sel, fit) = pareto::select(&f, &cv, n);
        (sel.into_iter().map(|k| ids[k]).collect::<Vec<usize>>(), fit)
    };
    let (mut pop_sorted, mut fit) = fitness_of(&pop, &records, settings.population);
    for generation in 2..=settings.generations {
        let parents = Parents {
            x: pop_sorted
                .iter()
                .map(|&i| records[i].x.as_slice())
                .collect(),
            fitness: &fit,
        };
        seen.extend(records[seen.len()..].iter().map(|r| key(&r.x)));
        let known = |x: &[f64]| seen.contains(&key(x));
        let children = match algorithm {
            Algorithm::Moga2(p) => {
                moga2::offspring(p, vars, &parents, settings.population, &mut rng, &known)
            }
            Algorithm::Nsga2(p) => {
                nsga2::offspring(p, vars, &parents, settings.population, &mut rng)
            }
        };
        let kids = evaluate(children, generation, &mut records);
        for &k in &kids {
            archive_insert(&mut archive, k, &records);
        }
        let (p, f) = if use_archive && archive.len() >= settings.population {
            // MOGA-II elitism: the archive is the first front of population ∪ offspring ∪
            // archive; when it fills the population, thin it by crowding distance.
            let f: Vec<Vec<f64>> = records.iter().map(|r| r.f.clone()).collect();
            let cd = pareto::crowding_distance(&f, &archive);
            let mut order: Vec<usize> = (0..archive.len()).collect();
            order.sort_by(|&a, &b| cd[b].total_cmp(&cd[a]));
            order.truncate(settings.population);
            let fit = Fitness {
                rank: vec![0; order.len()],
                crowding: order.iter().map(|&o| cd[o]).collect(),
            };
            (order.iter().map(|&o| archive[o]).collect(), fit)
        } else {
            let mut pool: Vec<usize> = pop_sorted
                .iter()
                .copied()
                .chain(kids.iter().copied())
                .collect();
            if use_archive {
                pool.extend(archive.iter().copied());
                pool.sort_unstable();
                pool.dedup();
            }
            fitness_of(&pool, &records, settings.population)
        };
        pop_sorted = p;
        fit = f;
        pop = pop_sorted.clone();
    }
    let final_front = front_of(&pop, &records);
    let archive_front = archive;
    Ok(Outcome {
        records,
        final_population: pop,
        final_front,
        archive_front,
        seconds: start.elapsed().as_secs_f64(),
    })
}

/// Adds record `id` to the archive of feasible non-dominated designs if no member
/// dominates it or has the same objectives, and drops the members it dominates.
fn archive_insert(archive: &mut Vec<usize>, id: usize, records: &[Record]) {
    let r = &records[id];
    if r.cv != 0.0 {
        return;
    }
    if archive
        .iter()
        .any(|&a| records[a].f == r.f || pareto::dominates(&records[a].f, 0.0, &r.f, 0.0))
    {
        return;
    }
    archive.retain(|&a| !pareto::dominates(&r.f, 0.0, &records[a].f, 0.0));
    archive.push(id);
}

/// Feasible non-dominated record ids among `ids`, without duplicate objective vectors.
fn front_of(ids: &[usize], records: &[Record]) -> Vec<usize> {
    let f: Vec<Vec<f64>> = ids.iter().map(|&i| records[i].f.clone()).collect();
    let cv: Vec<f64> = ids.iter().map(|&i| records[i].cv).collect();
    let mut out: Vec<usize> = Vec::new();
    for k in pareto::pareto_set(&f, &cv) {
        if !out.iter().any(|&o| records[o].f == f[k]) {
            out.push(ids[k]);
        }
    }
    out
}

/// Binary tournament on the crowded comparison (Deb et al. 2002): index of the better of
/// two random members.
pub(crate) fn tournament(fit: &Fitness, rng: &mut Rng) -> usize {
    let n = fit.rank.len();
    let (a, b) = (rng.below(n), rng.below(n));
    if fit.better(b, a) { b } else { a }
}
