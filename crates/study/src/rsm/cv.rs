//! Accuracy of response surfaces: k-fold cross-validation (Hastie, Tibshirani & Friedman
//! 2009, §7.10), an optional hold-out validation set (the thesis' 10 designs), the table of
//! mean absolute error and R² per output and technique (the thesis' Table 8), and the
//! automatic choice of the best technique per output: highest cross-validated R²
//! (ties: lower MAE).
//!
//! `MAE = (1/n) Σ |ŷ_i − y_i|`; `R² = 1 − Σ (ŷ_i − y_i)² / Σ (y_i − ȳ)²`, both over the
//! out-of-fold predictions (every point predicted by a model that did not see it).

use rayon::prelude::*;
use serde::Serialize;

use super::{Technique, fit};
use crate::error::{Result, StudyError};
use crate::rng::Rng;

/// Mean absolute error of predictions `p` against truth `y`.
pub fn mae(p: &[f64], y: &[f64]) -> f64 {
    p.iter().zip(y).map(|(a, b)| (a - b).abs()).sum::<f64>() / y.len() as f64
}

/// Coefficient of determination of predictions `p` against truth `y`.
pub fn r2(p: &[f64], y: &[f64]) -> f64 {
    let m = y.iter().sum::<f64>() / y.len() as f64;
    let ss_res: f64 = p.iter().zip(y).map(|(a, b)| (a - b).powi(2)).sum();
    let ss_tot: f64 = y.iter().map(|b| (b - m).powi(2)).sum();
    if ss_tot > 0.0 {
        1.0 - ss_res / ss_tot
    } else if ss_res == 0.0 {
        1.0
    } else {
        f64::NEG_INFINITY
    }
}

/// Out-of-fold predictions of `technique` by `k`-fold cross-validation, folds drawn from
/// a seeded shuffle; folds are fitted in parallel.
pub fn cross_validate(
    technique: &Technique,
    x: &[Vec<f64>],
    y: &[f64],
    k: usize,
    seed: u64,
) -> Result<Vec<f64>> {
    let n = x.len();
    if k < 2 || k > n {
        return Err(StudyError::Fit(format!(
            "{k}-fold cross-validation of {n} points"
        )));
    }
    let perm = Rng::new(seed).permutation(n);
    let folds: Vec<Vec<usize>> = (0..k)
        .map(|f| perm.iter().copied().skip(f).step_by(k).collect())
        .collect();
    let parts: Vec<Result<Vec<(usize, f64)>>> = folds
        .par_iter()
        .map(|test| {
            let mut is_test = vec![false; n];
            test.iter().for_each(|&i| is_test[i] = true);
            let (tx, ty): (Vec<Vec<f64>>, Vec<f64>) = (0..n)
                .filter(|&i| !is_test[i])
                .map(|i| (x[i].clone(), y[i]))
                .unzip();
            let m = fit(technique, &tx, &ty, seed)?;
            Ok(test.iter().map(|&i| (i, m.predict(&x[i]))).collect())
        })
        .collect();
    let mut pred = vec![f64::NAN; n];
    for part in parts {
        for (i, p) in part? {
            pred[i] = p;
        }
    }
    Ok(pred)
}

/// One row of the accuracy table.
#[derive(Clone, Debug, Serialize)]
pub struct AccuracyRow {
    pub output: String,
    pub technique: String,
    /// k-fold cross-validated MAE and R² (NaN if the technique could not be fitted).
    pub cv_mae: f64,
    pub cv_r2: f64,
    /// MAE and R² on the hold-out validation designs (NaN without them).
    pub val_mae: f64,
    pub val_r2: f64,
    /// Whether this technique was chosen for the output.
    pub chosen: bool,
    /// Why the technique failed, if it did.
    pub error: Option<String>,
}

/// Accuracy of every technique on one output and the index of the best: `x`, `y` train
/// (and are cross-validated); `val` are hold-out designs scored by the model fitted on
/// all training points. Out-of-fold predictions are returned for the plots.
pub fn compare(
    output: &str,
    techniques: &[Technique],
    x: &[Vec<f64>],
    y: &[f64],
    val: Option<(&[Vec<f64>], &[f64])>,
    folds: usize,
    seed: u64,
) -> (Vec<AccuracyRow>, Vec<Option<Vec<f64>>>, Option<usize>) {
    let mut rows = Vec::new();
    let mut preds = Vec::new();
    for t in techniques {
        let mut row = AccuracyRow {
            output: output.into(),
            technique: t.label(),
            cv_mae: f64::NAN,
            cv_r2: f64::NAN,
            val_mae: f64::NAN,
            val_r2: f64::NAN,
            chosen: false,
            error: None,
        };
        match cross_validate(t, x, y, folds, seed) {
            Ok(p) => {
                row.cv_mae = mae(&p, y);
                row.cv_r2 = r2(&p, y);
                preds.push(Some(p));
            }
            Err(e) => {
                row.error = Some(e.to_string());
                preds.push(None);
            }
        }
        if let (Some((vx, vy)), None) = (val, &row.error) {
            match fit(t, x, y, seed) {
                Ok(m) => {
                    let p: Vec<f64> = vx.iter().map(|v| m.predict(v)).collect();
                    row.val_mae = mae(&p, vy);
                    row.val_r2 = r2(&p, vy);
                }
                Err(e) => row.error = Some(e.to_string()),
            }
        }
        rows.push(row);
    }
    let best = (0..rows.len())
        .filter(|&i| rows[i].cv_r2.is_finite())
        .max_by(|&a, &b| {
            rows[a]
                .cv_r2
                .total_cmp(&rows[b].cv_r2)
                .then(rows[b].cv_mae.total_cmp(&rows[a].cv_mae))
        });
    if let Some(b) = best {
        rows[b].chosen = true;
    }
    (rows, preds, best)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn metrics_and_choice_of_a_quadratic_response() {
        assert_eq!(mae(&[1.0, 3.0], &[2.0, 2.0]), 1.0);
        assert!((r2(&[1.0, 2.0, 3.0], &[1.0, 2.0, 3.0]) - 1.0).abs() < 1e-15);
        // A noiseless quadratic: the degree-2 polynomial must win over degree 1.
        let x = crate::doe::latin_hypercube(30, 2, 1, Some(2_000));
        let y: Vec<f64> = x
            .iter()
            .map(|p| 1.0 + p[0] * p[0] - 2.0 * p[0] * p[1])
            .collect();
        let techs = [
            Technique::Polynomial { degree: 1 },
            Technique::Polynomial { degree: 2 },
        ];
        let (rows, _, best) = compare("y", &techs, &x, &y, None, 5, 0);
        assert_eq!(best, Some(1));
        assert!(rows[1].cv_r2 > 1.0 - 1e-12 && rows[0].cv_r2 < 0.99);
    }
}
