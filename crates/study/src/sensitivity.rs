//! Sensitivity of outputs to inputs: Pearson and Spearman correlation matrices (the
//! thesis' Figure 41, masked below |r| = 0.3) and main-effect / two-factor-interaction
//! estimates for two-level factorial designs.

use serde::Serialize;

use crate::error::{Result, StudyError};
use crate::variables::Variable;

/// Pearson's product-moment correlation `r = Σ(x−x̄)(y−ȳ) / √(Σ(x−x̄)² Σ(y−ȳ)²)`;
/// 0 when either series is constant.
pub fn pearson(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let (mut sxy, mut sxx, mut syy) = (0.0, 0.0, 0.0);
    for (a, b) in x.iter().zip(y) {
        sxy += (a - mx) * (b - my);
        sxx += (a - mx).powi(2);
        syy += (b - my).powi(2);
    }
    if sxx <= 0.0 || syy <= 0.0 {
        0.0
    } else {
        sxy / (sxx * syy).sqrt()
    }
}

/// Ranks 1..n with ties given their average rank.
pub fn ranks(x: &[f64]) -> Vec<f64> {
    let mut idx: Vec<usize> = (0..x.len()).collect();
    idx.sort_by(|&a, &b| x[a].total_cmp(&x[b]));
    let mut r = vec![0.0; x.len()];
    let mut i = 0;
    while i < idx.len() {
        let mut j = i;
        while j + 1 < idx.len() && x[idx[j + 1]] == x[idx[i]] {
            j += 1;
        }
        let avg = (i + j) as f64 / 2.0 + 1.0;
        for &k in &idx[i..=j] {
            r[k] = avg;
        }
        i = j + 1;
    }
    r
}

/// Spearman's rank correlation: Pearson's r of the tie-averaged ranks.
pub fn spearman(x: &[f64], y: &[f64]) -> f64 {
    pearson(&ranks(x), &ranks(y))
}

/// A symmetric correlation matrix over named columns (inputs then outputs).
#[derive(Clone, Debug, Serialize)]
pub struct CorrelationMatrix {
    pub names: Vec<String>,
    pub r: Vec<Vec<f64>>,
}

/// Correlation matrix of the columns of `data` with `f` = [`pearson`] or [`spearman`].
pub fn correlation_matrix(
    names: &[String],
    data: &[Vec<f64>],
    f: fn(&[f64], &[f64]) -> f64,
) -> CorrelationMatrix {
    let m = names.len();
    let cols: Vec<Vec<f64>> = (0..m)
        .map(|j| data.iter().map(|r| r[j]).collect())
        .collect();
    let mut r = vec![vec![1.0; m]; m];
    for a in 0..m {
        for b in a + 1..m {
            let v = f(&cols[a], &cols[b]);
            r[a][b] = v;
            r[b][a] = v;
        }
    }
    CorrelationMatrix {
        names: names.to_vec(),
        r,
    }
}

/// Effect estimates of a two-level design (Montgomery 2017, eq. 6.12): with inputs coded
/// ±1, `effect = ȳ(+) − ȳ(−)` for each main effect and each two-factor interaction
/// (the sign of the product of the two codes).
#[derive(Clone, Debug, Serialize)]
pub struct Effects {
    pub output: String,
    /// `(variable, effect)`.
    pub main: Vec<(String, f64)>,
    /// `(variable a, variable b, effect)`.
    pub interactions: Vec<(String, String, f64)>,
}

/// Main effects and two-factor interactions of `y` over a two-level design `x`
/// (every value at its variable's lower or upper bound).
pub fn effects(vars: &[Variable], x: &[Vec<f64>], y: &[f64], output: &str) -> Result<Effects> {
    let coded: Vec<Vec<f64>> = x
        .iter()
        .enumerate()
        .map(|(i, row)| {
            vars.iter()
                .zip(row)
                .map(|(v, &xi)| {
                    let (lo, hi) = v.bounds();
                    if xi == lo {
                        Ok(-1.0)
                    } else if xi == hi {
                        Ok(1.0)
                    } else {
                        Err(StudyError::Invalid(format!(
                            "effects need a two-level design: run {} has '{}' = {xi}, not {lo} or {hi}",
                            i + 1,
                            v.name
                        )))
                    }
                })
                .collect::<Result<Vec<f64>>>()
        })
        .collect::<Result<_>>()?;
    let effect = |sign: &dyn Fn(&[f64]) -> f64| {
        let (mut sp, mut np, mut sm, mut nm) = (0.0, 0, 0.0, 0);
        for (c, &yi) in coded.iter().zip(y) {
            if sign(c) > 0.0 {
                sp += yi;
                np += 1;
            } else {
                sm += yi;
                nm += 1;
            }
        }
        if np == 0 || nm == 0 {
            f64::NAN
        } else {
            sp / np as f64 - sm / nm as f64
        }
    };
    let main = (0..vars.len())
        .map(|j| (vars[j].name.clone(), effect(&|c| c[j])))
        .collect();
    let mut interactions = Vec::new();
    for a in 0..vars.len() {
        for b in a + 1..vars.len() {
            interactions.push((
                vars[a].name.clone(),
                vars[b].name.clone(),
                effect(&|c| c[a] * c[b]),
            ));
        }
    }
    Ok(Effects {
        output: output.into(),
        main,
        interactions,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn correlations_and_effects_of_a_known_model() {
        // Spearman is 1 for any monotone relation; Pearson is not, for a convex one.
        let x: Vec<f64> = (1..=10).map(|i| i as f64).collect();
        let y: Vec<f64> = x.iter().map(|v| v.powi(3)).collect();
        assert!((spearman(&x, &y) - 1.0).abs() < 1e-12);
        assert!(pearson(&x, &y) < 0.95);
        assert_eq!(ranks(&[3.0, 1.0, 3.0]), vec![2.5, 1.0, 2.5]);
        // y = 3 + 2a − b + 0.5ab on a 2² factorial: effects are twice the coefficients.
        let vars = vec![
            Variable::continuous("a", -1.0, 1.0),
            Variable::continuous("b", -1.0, 1.0),
        ];
        let pts = vec![
            vec![-1.0, -1.0],
            vec![1.0, -1.0],
            vec![-1.0, 1.0],
            vec![1.0, 1.0],
        ];
        let y: Vec<f64> = pts
            .iter()
            .map(|p| 3.0 + 2.0 * p[0] - p[1] + 0.5 * p[0] * p[1])
            .collect();
        let e = effects(&vars, &pts, &y, "y").unwrap();
        assert!((e.main[0].1 - 4.0).abs() < 1e-12);
        assert!((e.main[1].1 + 2.0).abs() < 1e-12);
        assert!((e.interactions[0].2 - 1.0).abs() < 1e-12);
        assert!(effects(&vars, &[vec![0.0, 1.0]], &[1.0], "y").is_err());
    }
}
