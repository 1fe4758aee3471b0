//! MOGA-II, the multi-objective genetic algorithm of modeFRONTIER (Poles 2003, ESTECO
//! technical report 2003-005; Poles, Rigoni & Robič 2004, "MOGA-II performance on noisy
//! optimization problems", BIOMA 2004), as far as its published descriptions go. The
//! reports are hard to obtain; what follows is the algorithm as implemented here, with
//! every point the sources leave open marked **assumption**.
//!
//! - **Encoding.** Each variable is a binary "DNA" gene of `⌈log₂ L⌉` bits holding the
//!   index of one of its `L` levels (integers and discrete sets: their values; continuous
//!   variables: the stated levels, else 2¹⁶ evenly spaced). **Assumption:** plain binary
//!   (not Gray) code; an index beyond `L − 1` decodes to `L − 1`.
//! - **Local tournament by random walk.** **Assumption:** the population (sorted by rank
//!   and crowding) is laid row by row on a toroidal grid `⌈√N⌉` wide; a tournament from
//!   member `i` walks [`Moga2Params::walk_steps`] random unit steps (N/S/E/W, wrapping)
//!   and returns the best member visited (crowded comparison of Deb et al. 2002 as the
//!   multi-objective fitness, feasibility first).
//! - **Operators.** Each offspring (one per member `i` of the population) comes from one
//!   operator drawn at random: directional cross-over with probability
//!   [`Moga2Params::directional`] (0.5 in the thesis' Table 9), selection 0.05, mutation
//!   0.1, otherwise classical cross-over (0.35).
//!   - *Directional cross-over* (Poles et al. 2004, eq. 1): with `j`, `k` the winners of two
//!     walks from `i`, `x' = x_i + s·r₁·(x_i − x_j) + t·r₂·(x_i − x_k)`, `s = +1` if `i` is
//!     better than `j` (else −1), `t` likewise for `k`, `r₁, r₂ ~ U(0, 1)`.
//!     **Assumption:** applied to the decoded values, one `r` per parent (not per
//!     variable), the result clipped to the bounds and re-encoded to the nearest level.
//!   - *Selection*: the walk winner from `i`, copied unchanged.
//!   - *Mutation*: member `i` with each bit flipped with probability
//!     [`Moga2Params::dna_mutation_ratio`] (0.05).
//!   - *Classical cross-over*: **assumption:** one-point cross-over of the DNA strings of
//!     `i` and a walk winner, at a uniformly drawn cut, keeping the head of `i`.
//! - **Duplicates.** **Assumption:** modeFRONTIER never evaluates a design twice; here an
//!   offspring equal to an already evaluated design (always the case after *selection*)
//!   is bit-mutated again, up to 10 times, so that every evaluation of the budget is new.
//! - **Elitism.** The next population is taken from the union of the population, the
//!   offspring and the archive of all non-dominated designs found so far. **Assumption:**
//!   truncated to `N` by rank and crowding distance as in NSGA-II (the reports do not
//!   say how MOGA-II thins its elite set).

use serde::{Deserialize, Serialize};

use super::Parents;
use crate::rng::Rng;
use crate::variables::Variable;

/// MOGA-II parameters; defaults are the thesis' Table 9.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Moga2Params {
    /// Probability of directional cross-over.
    pub directional: f64,
    /// Probability of selection (copy).
    pub selection: f64,
    /// Probability of mutation.
    pub mutation: f64,
    /// Probability that each bit is flipped in a mutation.
    pub dna_mutation_ratio: f64,
    /// Steps of the random walk of a local tournament.
    pub walk_steps: usize,
}

impl Default for Moga2Params {
    fn default() -> Self {
        Moga2Params {
            directional: 0.5,
            selection: 0.05,
            mutation: 0.1,
            dna_mutation_ratio: 0.05,
            walk_steps: 3,
        }
    }
}

/// The binary code of a design space.
struct Code {
    levels: Vec<usize>,
    bits: Vec<usize>,
}

impl Code {
    fn new(vars: &[Variable]) -> Self {
        let levels: Vec<usize> = vars.iter().map(|v| v.encoding_levels()).collect();
        let bits = levels
            .iter()
            .map(|&l| (usize::BITS - (l - 1).leading_zeros()) as usize)
            .collect();
        Code { levels, bits }
    }

    fn encode(&self, vars: &[Variable], x: &[f64]) -> Vec<bool> {
        let mut dna = Vec::new();
        for ((v, &xi), (&l, &b)) in vars.iter().zip(x).zip(self.levels.iter().zip(&self.bits)) {
            let idx = v.index_of(xi, l);
            dna.extend((0..b).rev().map(|k| idx >> k & 1 == 1));
        }
        dna
    }

    fn decode(&self, vars: &[Variable], dna: &[bool]) -> Vec<f64> {
        let mut pos = 0;
        vars.iter()
            .zip(self.levels.iter().zip(&self.bits))
            .map(|(v, (&l, &b))| {
                let idx = dna[pos..pos + b]
                    .iter()
                    .fold(0usize, |a, &bit| a << 1 | bit as usize);
                pos += b;
                v.value_of(idx.min(l - 1), l)
            })
            .collect()
    }
}

/// Winner of a local tournament: a random walk of `steps` on the toroidal grid from `i`.
fn walk(i: usize, parents: &Parents, steps: usize, rng: &mut Rng) -> usize {
    let n = parents.x.len();
    let w = (n as f64).sqrt().ceil() as usize;
    let h = n.div_ceil(w);
    let (mut r, mut c) = (i / w, i % w);
    let mut best: Option<usize> = None;
    for _ in 0..steps {
        match rng.below(4) {
            0 => r = (r + 1) % h,
            1 => r = (r + h - 1) % h,
            2 => c = (c + 1) % w,
            _ => c = (c + w - 1) % w,
        }
        let k = (r * w + c) % n;
        if k != i && best.is_none_or(|b| parents.fitness.better(k, b)) {
            best = Some(k);
        }
    }
    best.unwrap_or((i + 1) % n)
}

fn flip(dna: &mut [bool], ratio: f64, rng: &mut Rng) {
    for b in dna.iter_mut() {
        if rng.uniform() < ratio {
            *b = !*b;
        }
    }
}

/// `n` offspring of the current population.
pub fn offspring(
    p: &Moga2Params,
    vars: &[Variable],
    parents: &Parents,
    n: usize,
    rng: &mut Rng,
    known: &dyn Fn(&[f64]) -> bool,
) -> Vec<Vec<f64>> {
    let code = Code::new(vars);
    let np = parents.x.len();
    let mut out: Vec<Vec<f64>> = Vec::with_capacity(n);
    for slot in 0..n {
        let i = slot % np;
        let xi = parents.x[i];
        let u = rng.uniform();
        let mut child = if u < p.directional {
            let (j, k) = (
                walk(i, parents, p.walk_steps, rng),
                walk(i, parents, p.walk_steps, rng),
            );
            let s = if parents.fitness.better(j, i) {
                -1.0
            } else {
                1.0
            };
            let t = if parents.fitness.better(k, i) {
                -1.0
            } else {
                1.0
            };
            let (r1, r2) = (rng.uniform(), rng.uniform());
            let moved: Vec<f64> = (0..vars.len())
                .map(|m| {
                    let (lo, hi) = vars[m].bounds();
                    (xi[m]
                        + s * r1 * (xi[m] - parents.x[j][m])
                        + t * r2 * (xi[m] - parents.x[k][m]))
                        .clamp(lo, hi)
                })
                .collect();
            code.decode(vars, &code.encode(vars, &moved))
        } else if u < p.directional + p.selection {
            parents.x[walk(i, parents, p.walk_steps, rng)].to_vec()
        } else if u < p.directional + p.selection + p.mutation {
            let mut dna = code.encode(vars, xi);
            flip(&mut dna, p.dna_mutation_ratio, rng);
            code.decode(vars, &dna)
        } else {
            let j = walk(i, parents, p.walk_steps, rng);
            let mut dna = code.encode(vars, xi);
            let other = code.encode(vars, parents.x[j]);
            let cut = rng.below(dna.len());
            dna[cut..].copy_from_slice(&other[cut..]);
            code.decode(vars, &dna)
        };
        for _ in 0..10 {
            if !(known(&child) || out.contains(&child)) {
                break;
            }
            let mut dna = code.encode(vars, &child);
            flip(&mut dna, p.dna_mutation_ratio, rng);
            child = code.decode(vars, &dna);
        }
        out.push(child);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::Domain;

    #[test]
    fn encoding_round_trips_levels() {
        let vars = vec![
            Variable::continuous("x", -1.0, 1.0),
            Variable {
                name: "foam".into(),
                domain: Domain::Integer {
                    lower: 1,
                    upper: 12,
                },
            },
            Variable {
                name: "t".into(),
                domain: Domain::Discrete {
                    values: vec![0.5, 1.0, 4.0],
                },
            },
        ];
        let code = Code::new(&vars);
        assert_eq!(code.bits, vec![16, 4, 2]);
        let x = vec![vars[0].value_of(12345, 1 << 16), 7.0, 4.0];
        assert_eq!(code.decode(&vars, &code.encode(&vars, &x)), x);
        // An all-ones gene beyond the last level decodes to the last level.
        let dna = vec![true; 22];
        assert_eq!(code.decode(&vars, &dna), vec![1.0, 12.0, 4.0]);
    }
}
