//! Linear multi-criteria decision making: ranks the designs of a Pareto set by a utility
//! built from user weights and alpha values (the thesis' Fig. 43: weight 0.2 and alpha 1
//! for each of its five objectives).
//!
//! For criterion `j` (an objective, in minimisation form) over the `n` designs, the value
//! is first normalised to `z_ij = (worst_j − f_ij)/(worst_j − best_j) ∈ [0, 1]` (1 = best
//! design of the set; `z = 1` for all if the criterion is constant), then
//!
//! `U_i = Σ_j w_j z_ij^{α_j} / Σ_j w_j`,
//!
//! so `α = 1` is linear in the attribute, `α > 1` rewards only values near the best and
//! `α < 1` values away from the worst (alpha in [0.1, 10] as in modeFRONTIER). The
//! modeFRONTIER utility itself is not published; this is the form its description fits.

/// A criterion: which objective (column of `f`), its weight and alpha.
#[derive(Clone, Debug)]
pub struct Criterion {
    pub column: usize,
    pub weight: f64,
    pub alpha: f64,
}

/// Utility of each design (rows of `f`, minimisation form), see the module doc.
pub fn utilities(f: &[Vec<f64>], criteria: &[Criterion]) -> Vec<f64> {
    let wsum: f64 = criteria.iter().map(|c| c.weight).sum();
    let mut u = vec![0.0; f.len()];
    for c in criteria {
        let col: Vec<f64> = f.iter().map(|r| r[c.column]).collect();
        let best = col.iter().copied().fold(f64::INFINITY, f64::min);
        let worst = col.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        for (ui, v) in u.iter_mut().zip(&col) {
            let z = if worst > best {
                (worst - v) / (worst - best)
            } else {
                1.0
            };
            *ui += c.weight * z.powf(c.alpha) / wsum.max(f64::MIN_POSITIVE);
        }
    }
    u
}

/// Indices of the designs by decreasing utility (ties: lower index first).
pub fn rank(f: &[Vec<f64>], criteria: &[Criterion]) -> (Vec<usize>, Vec<f64>) {
    let u = utilities(f, criteria);
    let mut order: Vec<usize> = (0..f.len()).collect();
    order.sort_by(|&a, &b| u[b].total_cmp(&u[a]).then(a.cmp(&b)));
    (order, u)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_utility_by_hand() {
        // Three designs on two criteria, equal weights, alpha 1:
        // z = [(1, 0), (0.5, 0.5), (0, 1)] → U = 0.5 each; weights 3:1 favour design 0.
        let f = vec![vec![0.0, 10.0], vec![1.0, 5.0], vec![2.0, 0.0]];
        let eq = [
            Criterion {
                column: 0,
                weight: 0.2,
                alpha: 1.0,
            },
            Criterion {
                column: 1,
                weight: 0.2,
                alpha: 1.0,
            },
        ];
        assert!(utilities(&f, &eq).iter().all(|u| (u - 0.5).abs() < 1e-12));
        let w = [
            Criterion {
                column: 0,
                weight: 3.0,
                alpha: 1.0,
            },
            Criterion {
                column: 1,
                weight: 1.0,
                alpha: 1.0,
            },
        ];
        let (order, u) = rank(&f, &w);
        assert_eq!(order, vec![0, 1, 2]);
        assert!((u[1] - 0.5).abs() < 1e-12 && (u[0] - 0.75).abs() < 1e-12);
        // alpha 2 penalises the compromise: z = 0.5 → 0.25.
        let a = [
            Criterion {
                column: 0,
                weight: 1.0,
                alpha: 2.0,
            },
            Criterion {
                column: 1,
                weight: 1.0,
                alpha: 2.0,
            },
        ];
        assert!((utilities(&f, &a)[1] - 0.25).abs() < 1e-12);
    }
}
