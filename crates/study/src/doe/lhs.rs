//! Uniform Latin hypercube optimised for space filling and decorrelation.
//!
//! Each column is a permutation of the `n` strata, a point sitting at its stratum centre
//! `(π_j(i) + ½)/n` (a "centred" Latin hypercube, McKay, Beckman & Conover 1979), so every
//! stratum of every variable holds exactly one point. Starting from random permutations,
//! simulated annealing swaps two entries of one column at a time (the elementary move of
//! Morris & Mitchell 1995 and Jin, Chen & Sudjianto 2005) to minimise
//!
//! `J = CD₂ + λ·max_{j<l} |ρ_jl|`, with `λ` = [`CORRELATION_WEIGHT`],
//!
//! where `CD₂` is Hickernell's (1998, Math. Comp. 67, eq. 5.1c) centred L2 discrepancy
//!
//! `CD₂² = (13/12)^d − (2/n) Σ_i Π_k (1 + ½|z_ik| − ½ z_ik²)
//!        + (1/n²) Σ_i Σ_j Π_k (1 + ½|z_ik| + ½|z_jk| − ½|x_ik − x_jk|)`, `z = x − ½`,
//!
//! and `ρ_jl` is the Pearson correlation of columns `j` and `l`. Both are updated in
//! O(n + d²) per swap (the row products change for the two swapped rows only).

use crate::rng::Rng;

/// Weight of the largest column correlation against the discrepancy in the objective.
pub const CORRELATION_WEIGHT: f64 = 0.25;

/// Space-filling and decorrelation measures of a design in the unit cube.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct LhsQuality {
    /// Centred L2 discrepancy (Hickernell 1998), dimensionless.
    pub cd2: f64,
    /// Largest absolute Pearson correlation between two columns.
    pub max_abs_corr: f64,
}

fn pair_factor(xi: f64, xj: f64) -> f64 {
    1.0 + 0.5 * (xi - 0.5).abs() + 0.5 * (xj - 0.5).abs() - 0.5 * (xi - xj).abs()
}

fn row_factor(x: f64) -> f64 {
    let z = (x - 0.5).abs();
    1.0 + 0.5 * z - 0.5 * z * z
}

/// Centred L2 discrepancy of points in `[0, 1]^d` (Hickernell 1998, eq. 5.1c).
pub fn centred_l2_discrepancy(x: &[Vec<f64>]) -> f64 {
    let n = x.len() as f64;
    let d = x[0].len() as i32;
    let t: f64 = x
        .iter()
        .map(|r| r.iter().map(|&v| row_factor(v)).product::<f64>())
        .sum();
    let mut p = 0.0;
    for a in x {
        for b in x {
            p += a
                .iter()
                .zip(b)
                .map(|(&u, &v)| pair_factor(u, v))
                .product::<f64>();
        }
    }
    ((13.0f64 / 12.0).powi(d) - 2.0 / n * t + p / (n * n))
        .max(0.0)
        .sqrt()
}

/// Largest absolute Pearson correlation between two columns of `x`.
pub fn max_abs_correlation(x: &[Vec<f64>]) -> f64 {
    let d = x[0].len();
    let cols: Vec<Vec<f64>> = (0..d).map(|j| x.iter().map(|r| r[j]).collect()).collect();
    let mut m: f64 = 0.0;
    for j in 0..d {
        for l in j + 1..d {
            m = m.max(crate::sensitivity::pearson(&cols[j], &cols[l]).abs());
        }
    }
    m
}

/// An optimised centred Latin hypercube of `n` points in `d` dimensions. `iterations`
/// swaps are tried (`None`: 300·n·d, at least 20 000).
pub fn latin_hypercube(n: usize, d: usize, seed: u64, iterations: Option<usize>) -> Vec<Vec<f64>> {
    let mut rng = Rng::new(seed);
    let mut x: Vec<Vec<f64>> = vec![vec![0.0; d]; n];
    for j in 0..d {
        for (row, p) in x.iter_mut().zip(rng.permutation(n)) {
            row[j] = (p as f64 + 0.5) / n as f64;
        }
    }
    if n < 3 || d == 0 {
        return x;
    }
    let iters = iterations.unwrap_or((300 * n * d).max(20_000));
    let nf = n as f64;
    // Row products T_i and pair products P_ij of the discrepancy.
    let mut t: Vec<f64> = x
        .iter()
        .map(|r| r.iter().map(|&v| row_factor(v)).product())
        .collect();
    let mut p = vec![vec![0.0; n]; n];
    for a in 0..n {
        for b in 0..n {
            p[a][b] = (0..d).map(|k| pair_factor(x[a][k], x[b][k])).product();
        }
    }
    let c0 = (13.0f64 / 12.0).powi(d as i32);
    let mut sum_t: f64 = t.iter().sum();
    let mut sum_p: f64 = p.iter().flatten().sum();
    // Centred cross-products S_jl; every column has the same Σ(x − ½)².
    let var: f64 = (0..n).map(|i| ((i as f64 + 0.5) / nf - 0.5).powi(2)).sum();
    let mut s = vec![vec![0.0; d]; d];
    for j in 0..d {
        for l in 0..d {
            s[j][l] = x.iter().map(|r| (r[j] - 0.5) * (r[l] - 0.5)).sum();
        }
    }
    let objective = |sum_t: f64, sum_p: f64, s: &[Vec<f64>]| {
        let cd = (c0 - 2.0 / nf * sum_t + sum_p / (nf * nf)).max(0.0).sqrt();
        let mut rho: f64 = 0.0;
        for (j, row) in s.iter().enumerate() {
            for v in &row[j + 1..] {
                rho = rho.max(v.abs());
            }
        }
        cd + CORRELATION_WEIGHT * rho / var
    };
    let mut j_cur = objective(sum_t, sum_p, &s);
    let mut temp = 0.02 * j_cur;
    let cooling = (1e-4f64).powf(1.0 / iters as f64);
    let mut row_a = vec![0.0; n];
    let mut row_b = vec![0.0; n];
    for _ in 0..iters {
        temp *= cooling;
        let c = rng.below(d);
        let a = rng.below(n);
        let mut b = rng.below(n - 1);
        if b >= a {
            b += 1;
        }
        let (xa, xb) = (x[a][c], x[b][c]);
        // New pair products of rows a and b against every other row.
        let mut dp = 0.0;
        for i in 0..n {
            if i == a || i == b {
                continue;
            }
            let xi = x[i][c];
            row_a[i] = p[a][i] * pair_factor(xb, xi) / pair_factor(xa, xi);
            row_b[i] = p[b][i] * pair_factor(xa, xi) / pair_factor(xb, xi);
            dp += 2.0 * (row_a[i] - p[a][i] + row_b[i] - p[b][i]);
        }
        let paa = p[a][a] * pair_factor(xb, xb) / pair_factor(xa, xa);
        let pbb = p[b][b] * pair_factor(xa, xa) / pair_factor(xb, xb);
        dp += paa - p[a][a] + pbb - p[b][b];
        let ta = t[a] * row_factor(xb) / row_factor(xa);
        let tb = t[b] * row_factor(xa) / row_factor(xb);
        let dt = ta - t[a] + tb - t[b];
        for l in 0..d {
            if l != c {
                let ds = (xb - xa) * (x[a][l] - x[b][l]);
                s[c][l] += ds;
                s[l][c] += ds;
            }
        }
        let j_new = objective(sum_t + dt, sum_p + dp, &s);
        if j_new <= j_cur || rng.uniform() < (-(j_new - j_cur) / temp).exp() {
            j_cur = j_new;
            sum_t += dt;
            sum_p += dp;
            t[a] = ta;
            t[b] = tb;
            for i in 0..n {
                if i != a && i != b {
                    p[a][i] = row_a[i];
                    p[i][a] = row_a[i];
                    p[b][i] = row_b[i];
                    p[i][b] = row_b[i];
                }
            }
            p[a][a] = paa;
            p[b][b] = pbb;
            x[a][c] = xb;
            x[b][c] = xa;
        } else {
            for l in 0..d {
                if l != c {
                    let ds = (xb - xa) * (x[a][l] - x[b][l]);
                    s[c][l] -= ds;
                    s[l][c] -= ds;
                }
            }
        }
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_stratum_holds_one_point() {
        let (n, d) = (37, 5);
        let x = latin_hypercube(n, d, 3, Some(20_000));
        for j in 0..d {
            let mut seen = vec![0; n];
            for r in &x {
                seen[(r[j] * n as f64).floor() as usize] += 1;
            }
            assert!(seen.iter().all(|&c| c == 1), "column {j}: {seen:?}");
        }
    }

    #[test]
    fn optimisation_beats_random_lhs() {
        let (n, d) = (40, 4);
        let random = latin_hypercube(n, d, 11, Some(0));
        let opt = latin_hypercube(n, d, 11, Some(40_000));
        let (q0, q1) = (
            centred_l2_discrepancy(&random),
            centred_l2_discrepancy(&opt),
        );
        assert!(q1 < q0, "{q1} vs {q0}");
        assert!(max_abs_correlation(&opt) < max_abs_correlation(&random));
        // The discrepancy of one point at the centre of [0,1]: closed form
        // CD₂² = 13/12 − 2·1 + 1 = 1/12.
        let one = centred_l2_discrepancy(&[vec![0.5]]);
        assert!((one - (1.0f64 / 12.0).sqrt()).abs() < 1e-14);
    }
}
