//! Two-level fractional factorial designs 2^(k−p) with generators of maximum resolution
//! and minimum aberration, and their alias structure.
//!
//! The `q = k − p` base factors form a full 2^q factorial in ±1 coding; each of the `p`
//! added factors is the product of a subset ("word") of the base columns, its generator
//! (Box & Hunter 1961, "The 2^(k−p) fractional factorial designs", Technometrics 3).
//! The defining relation holds the `2^p − 1` products of the generator words; a word of
//! length `L` aliases effects whose orders add to `L`, and the resolution is the shortest
//! length. Among all generator sets we take the one with the lexicographically smallest
//! word-length pattern `(A_3, A_4, …)`, i.e. maximum resolution and then minimum
//! aberration (Fries & Hunter 1980, Technometrics 22). The search is exhaustive up to
//! 2·10^6 generator sets, otherwise a seeded random search of that many sets.

use crate::error::{Result, StudyError};
use crate::rng::Rng;

/// A 2^(k−p) design with its generators and alias structure.
#[derive(Clone, Debug)]
pub struct FractionalFactorial {
    /// Runs × factors in ±1 coding, standard (Yates) order of the base factors.
    pub coded: Vec<Vec<i8>>,
    /// Resolution: length of the shortest word in the defining relation (`k + 1` stands
    /// for "no aliasing": a full factorial).
    pub resolution: usize,
    /// Generators, e.g. `"G = ABCD"`.
    pub generators: Vec<String>,
    /// Alias structure of main effects and two-factor interactions.
    pub aliases: AliasStructure,
}

/// The defining relation and, for each main effect and two-factor interaction, the
/// effects of order ≤ 3 it is aliased with.
#[derive(Clone, Debug)]
pub struct AliasStructure {
    /// Letters used for the factors, in variable order (A, B, …, skipping I).
    pub letters: Vec<String>,
    /// `I = ABCG = …`
    pub defining_relation: String,
    /// One line per effect, e.g. `"AB = CG = DH"`.
    pub lines: Vec<String>,
}

impl FractionalFactorial {
    /// The design in the unit cube (−1 → 0, +1 → 1).
    pub fn unit(&self) -> Vec<Vec<f64>> {
        self.coded
            .iter()
            .map(|r| r.iter().map(|&c| if c > 0 { 1.0 } else { 0.0 }).collect())
            .collect()
    }
}

fn letters(k: usize) -> Vec<String> {
    if k <= 25 {
        "ABCDEFGHJKLMNOPQRSTUVWXYZ"
            .chars()
            .take(k)
            .map(String::from)
            .collect()
    } else {
        (1..=k).map(|i| format!("F{i}")).collect()
    }
}

fn word_name(mask: u64, letters: &[String]) -> String {
    let sep = if letters.len() > 25 { "·" } else { "" };
    (0..letters.len())
        .filter(|&i| mask >> i & 1 == 1)
        .map(|i| letters[i].as_str())
        .collect::<Vec<_>>()
        .join(sep)
}

/// Words of the defining relation as masks over all `k` factors.
fn defining_words(gens: &[u64], q: usize) -> Vec<u64> {
    let p = gens.len();
    (1u64..(1 << p))
        .map(|s| {
            let mut w = 0u64;
            for (j, g) in gens.iter().enumerate() {
                if s >> j & 1 == 1 {
                    w ^= g | 1 << (q + j);
                }
            }
            w
        })
        .collect()
}

fn pattern(gens: &[u64], q: usize, k: usize) -> Vec<usize> {
    let mut a = vec![0usize; k + 2];
    for w in defining_words(gens, q) {
        a[w.count_ones() as usize] += 1;
    }
    a
}

/// Builds the 2^(k−p) design of `runs = 2^(k−p)` runs for `k` factors with
/// maximum-resolution, minimum-aberration generators.
pub fn fractional_factorial(k: usize, runs: usize) -> Result<FractionalFactorial> {
    if !runs.is_power_of_two() || runs < 4 {
        return Err(StudyError::Doe(format!(
            "fractional factorial: {runs} runs, expected a power of two ≥ 4"
        )));
    }
    let q = runs.trailing_zeros() as usize;
    if k < 2 || k > runs - 1 {
        return Err(StudyError::Doe(format!(
            "fractional factorial: {k} factors do not fit a 2^(k−p) design of {runs} runs (it holds 2 to {} factors)",
            runs - 1
        )));
    }
    if q > k {
        return Err(StudyError::Doe(format!(
            "fractional factorial: {runs} runs exceed the full factorial 2^{k} = {}; ask for a full factorial",
            1usize << k
        )));
    }
    let p = k - q;
    let gens = best_generators(q, p, k);
    let coded = (0..runs)
        .map(|r| {
            let base: Vec<i8> = (0..q)
                .map(|j| if r >> j & 1 == 1 { 1 } else { -1 })
                .collect();
            let mut row = base.clone();
            for g in &gens {
                let prod = (0..q)
                    .filter(|&j| g >> j & 1 == 1)
                    .map(|j| base[j])
                    .product();
                row.push(prod);
            }
            row
        })
        .collect();
    let words = defining_words(&gens, q);
    let resolution = words
        .iter()
        .map(|w| w.count_ones() as usize)
        .min()
        .unwrap_or(k + 1);
    let l = letters(k);
    let generators = gens
        .iter()
        .enumerate()
        .map(|(j, g)| format!("{} = {}", l[q + j], word_name(*g, &l)))
        .collect();
    let aliases = alias_structure(&words, k, &l);
    Ok(FractionalFactorial {
        coded,
        resolution,
        generators,
        aliases,
    })
}

fn best_generators(q: usize, p: usize, k: usize) -> Vec<u64> {
    if p == 0 {
        return Vec::new();
    }
    let cands: Vec<u64> = (1u64..(1 << q)).filter(|m| m.count_ones() >= 2).collect();
    const LIMIT: f64 = 2.0e6;
    let mut combos = 1.0f64;
    for i in 0..p {
        combos *= (cands.len() - i) as f64 / (i + 1) as f64;
    }
    let mut best: Option<(Vec<usize>, Vec<u64>)> = None;
    let mut consider = |gens: &[u64]| {
        let pat = pattern(gens, q, k);
        if best.as_ref().is_none_or(|(bp, _)| pat < *bp) {
            best = Some((pat, gens.to_vec()));
        }
    };
    if combos <= LIMIT {
        let mut idx: Vec<usize> = (0..p).collect();
        let mut gens = vec![0u64; p];
        loop {
            for (g, &i) in gens.iter_mut().zip(&idx) {
                *g = cands[i];
            }
            consider(&gens);
            // Next combination in lexicographic order.
            let mut j = p;
            while j > 0 && idx[j - 1] == cands.len() - p + j - 1 {
                j -= 1;
            }
            if j == 0 {
                break;
            }
            idx[j - 1] += 1;
            for t in j..p {
                idx[t] = idx[t - 1] + 1;
            }
        }
    } else {
        let mut rng = Rng::new(0x5EED_F4AC);
        for _ in 0..LIMIT as usize {
            let mut pick = rng.permutation(cands.len());
            pick.truncate(p);
            let gens: Vec<u64> = pick.iter().map(|&i| cands[i]).collect();
            consider(&gens);
        }
    }
    best.expect("at least one generator set").1
}

fn alias_structure(words: &[u64], k: usize, l: &[String]) -> AliasStructure {
    let mut relation: Vec<u64> = words.to_vec();
    relation.sort_by_key(|w| (w.count_ones(), w.reverse_bits()));
    let defining_relation = std::iter::once("I".to_string())
        .chain(relation.iter().map(|w| word_name(*w, l)))
        .collect::<Vec<_>>()
        .join(" = ");
    let mut effects: Vec<u64> = (0..k).map(|i| 1u64 << i).collect();
    for i in 0..k {
        for j in i + 1..k {
            effects.push(1 << i | 1 << j);
        }
    }
    let lines = effects
        .iter()
        .map(|&e| {
            let mut al: Vec<u64> = relation
                .iter()
                .map(|w| e ^ w)
                .filter(|a| a.count_ones() <= 3)
                .collect();
            al.sort_by_key(|a| (a.count_ones(), a.reverse_bits()));
            std::iter::once(e)
                .chain(al)
                .map(|m| word_name(m, l))
                .collect::<Vec<_>>()
                .join(" = ")
        })
        .collect();
    AliasStructure {
        letters: l.to_vec(),
        defining_relation,
        lines,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Σ over runs of the product of the listed columns.
    fn product_sum(d: &[Vec<i8>], cols: &[usize]) -> i64 {
        d.iter()
            .map(|r| cols.iter().map(|&c| r[c] as i64).product::<i64>())
            .sum()
    }

    #[test]
    fn thesis_design_9_factors_64_runs_is_resolution_iv() {
        let ff = fractional_factorial(9, 64).unwrap();
        assert_eq!(ff.coded.len(), 64);
        assert_eq!(ff.resolution, 4);
        let d = &ff.coded;
        for a in 0..9 {
            // Balanced: every column has 32 runs at each level.
            assert_eq!(product_sum(d, &[a]), 0);
            for b in a + 1..9 {
                // Orthogonal main-effect columns.
                assert_eq!(product_sum(d, &[a, b]), 0);
                // Resolution IV: no main effect is aliased with a two-factor interaction.
                for c in b + 1..9 {
                    assert_eq!(product_sum(d, &[a, b, c]), 0, "A{a}B{b}C{c}");
                }
            }
        }
        // ... but some two-factor interactions are aliased with each other (not resolution V).
        let mut aliased = false;
        for a in 0..9 {
            for b in a + 1..9 {
                for c in b + 1..9 {
                    for e in c + 1..9 {
                        aliased |= product_sum(d, &[a, b, c, e]).abs() == 64;
                    }
                }
            }
        }
        assert!(aliased);
        assert!(ff.aliases.defining_relation.starts_with("I = "));
        assert_eq!(ff.aliases.lines.len(), 9 + 36);
    }

    #[test]
    fn known_maximum_resolutions() {
        // Box, Hunter & Hunter (2005), Table 6.22: maximum resolution of 2^(k−p) designs.
        for (k, runs, res) in [(5, 16, 5), (6, 16, 4), (7, 8, 3), (8, 64, 5), (10, 64, 4)] {
            assert_eq!(
                fractional_factorial(k, runs).unwrap().resolution,
                res,
                "k={k}"
            );
        }
        assert!(fractional_factorial(9, 8).is_err());
        assert!(fractional_factorial(9, 60).is_err());
    }
}
