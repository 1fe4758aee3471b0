//! NSGA-II (Deb, Pratap, Agarwal & Meyarivan 2002, IEEE TEVC 6): binary tournaments on the
//! crowded comparison, simulated binary crossover (SBX, Deb & Agrawal 1995, Complex Syst. 9)
//! and polynomial mutation (Deb & Goyal 1996), both in the bounded forms of Deb's reference
//! implementation (also pymoo's); parents and offspring merged and truncated by rank and
//! crowding in the driver. Integer and discrete variables are varied as reals and
//! snapped to the nearest admissible value.

use serde::{Deserialize, Serialize};

use super::{Parents, tournament};
use crate::rng::Rng;
use crate::variables::Variable;

/// NSGA-II parameters; the defaults are those of Deb et al. (2002) and pymoo.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Nsga2Params {
    /// Probability that a pair of parents is crossed.
    pub crossover_probability: f64,
    /// SBX distribution index η_c.
    pub eta_crossover: f64,
    /// Per-variable mutation probability (`None`: 1/n).
    pub mutation_probability: Option<f64>,
    /// Polynomial-mutation distribution index η_m.
    pub eta_mutation: f64,
}

impl Default for Nsga2Params {
    fn default() -> Self {
        Nsga2Params {
            crossover_probability: 0.9,
            eta_crossover: 15.0,
            mutation_probability: None,
            eta_mutation: 20.0,
        }
    }
}

/// SBX spread factor for one side, bounded by a distance ratio `beta`.
fn betaq(rand: f64, beta: f64, eta: f64) -> f64 {
    let alpha = 2.0 - beta.powf(-(eta + 1.0));
    if rand <= 1.0 / alpha {
        (rand * alpha).powf(1.0 / (eta + 1.0))
    } else {
        (1.0 / (2.0 - rand * alpha)).powf(1.0 / (eta + 1.0))
    }
}

/// Bounded SBX of two parents, variable by variable with probability ½.
fn sbx(a: &[f64], b: &[f64], vars: &[Variable], eta: f64, rng: &mut Rng) -> (Vec<f64>, Vec<f64>) {
    let (mut c1, mut c2) = (a.to_vec(), b.to_vec());
    for j in 0..a.len() {
        if rng.uniform() > 0.5 || (a[j] - b[j]).abs() <= 1e-14 {
            continue;
        }
        let (lb, ub) = vars[j].bounds();
        let (y1, y2) = (a[j].min(b[j]), a[j].max(b[j]));
        let r = rng.uniform();
        let lo = 0.5 * (y1 + y2 - betaq(r, 1.0 + 2.0 * (y1 - lb) / (y2 - y1), eta) * (y2 - y1));
        let hi = 0.5 * (y1 + y2 + betaq(r, 1.0 + 2.0 * (ub - y2) / (y2 - y1), eta) * (y2 - y1));
        let (lo, hi) = (lo.clamp(lb, ub), hi.clamp(lb, ub));
        if rng.uniform() <= 0.5 {
            c1[j] = hi;
            c2[j] = lo;
        } else {
            c1[j] = lo;
            c2[j] = hi;
        }
    }
    (c1, c2)
}

/// Bounded polynomial mutation of each variable with probability `pm`.
pub(crate) fn polynomial_mutation(
    x: &mut [f64],
    vars: &[Variable],
    pm: f64,
    eta: f64,
    rng: &mut Rng,
) {
    for (xj, v) in x.iter_mut().zip(vars) {
        if rng.uniform() >= pm {
            continue;
        }
        let (lb, ub) = v.bounds();
        let (d1, d2) = ((*xj - lb) / (ub - lb), (ub - *xj) / (ub - lb));
        let r = rng.uniform();
        let p = 1.0 / (eta + 1.0);
        let dq = if r < 0.5 {
            let val = 2.0 * r + (1.0 - 2.0 * r) * (1.0 - d1).powf(eta + 1.0);
            val.powf(p) - 1.0
        } else {
            let val = 2.0 * (1.0 - r) + 2.0 * (r - 0.5) * (1.0 - d2).powf(eta + 1.0);
            1.0 - val.powf(p)
        };
        *xj = (*xj + dq * (ub - lb)).clamp(lb, ub);
    }
}

/// `n` offspring of the current (rank-and-crowding sorted) population.
pub fn offspring(
    p: &Nsga2Params,
    vars: &[Variable],
    parents: &Parents,
    n: usize,
    rng: &mut Rng,
) -> Vec<Vec<f64>> {
    let pm = p.mutation_probability.unwrap_or(1.0 / vars.len() as f64);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let a = parents.x[tournament(parents.fitness, rng)];
        let b = parents.x[tournament(parents.fitness, rng)];
        let (mut c1, mut c2) = if rng.uniform() < p.crossover_probability {
            sbx(a, b, vars, p.eta_crossover, rng)
        } else {
            (a.to_vec(), b.to_vec())
        };
        for c in [&mut c1, &mut c2] {
            polynomial_mutation(c, vars, pm, p.eta_mutation, rng);
            for (cj, v) in c.iter_mut().zip(vars) {
                *cj = v.snap(*cj);
            }
        }
        out.push(c1);
        if out.len() < n {
            out.push(c2);
        }
    }
    out
}
