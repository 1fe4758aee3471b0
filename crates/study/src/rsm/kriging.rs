//! Kriging (Gaussian-process regression) with an anisotropic Gaussian kernel and fitted
//! hyper-parameters, written with nalgebra's Cholesky factorisation. (egobox-gp would pull
//! ndarray, linfa and a LAPACK/BLAS backend into the build; the ~200 lines here need only
//! nalgebra, which the workspace already has.)
//!
//! Model (Sacks, Welch, Mitchell & Wynn 1989; Jones, Schonlau & Welch 1998, eqs. 1–7):
//! `y(x) = f(x)ᵀβ + Z(x)`, `Z` a zero-mean process with covariance `σ² R`,
//! `R(x, x') = exp(−Σ_k θ_k (x_k − x'_k)²)` on inputs scaled to `[0, 1]`. The trend
//! `f` is a constant (ordinary Kriging) or the full quadratic (universal Kriging). For
//! given `θ`, `β̂ = (FᵀR⁻¹F)⁻¹FᵀR⁻¹y` (generalised least squares), `σ̂² = (y − Fβ̂)ᵀR⁻¹(y −
//! Fβ̂)/n`, and `θ` maximises the concentrated log-likelihood `−(n/2) ln σ̂² − ½ ln|R|`
//! (Jones et al. 1998, eq. 4), searched over `log₁₀ θ_k ∈ [−3, 3]`: an isotropic grid
//! scan, then Nelder–Mead in all `d` dimensions. A nugget `10⁻¹⁰` (raised ×100 until the
//! Cholesky factorisation succeeds) keeps `R` positive definite. The predictor
//! `ŷ(x) = f(x)ᵀβ̂ + r(x)ᵀR⁻¹(y − Fβ̂)` interpolates the training points.

use nalgebra::{Cholesky, DMatrix, DVector, Dyn};
use serde::{Deserialize, Serialize};

use super::poly::{basis, exponents};
use super::{Scaler, Surrogate};
use crate::error::{Result, StudyError};
use crate::optim::nelder_mead;

/// Regression trend of the Kriging model.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Trend {
    /// `f(x) = 1` (ordinary Kriging).
    Constant,
    /// Full quadratic polynomial (universal Kriging).
    Quadratic,
}

impl Trend {
    pub(crate) fn label(self) -> &'static str {
        match self {
            Trend::Constant => "constant",
            Trend::Quadratic => "quadratic",
        }
    }
}

/// A fitted Kriging model.
#[derive(Clone, Debug)]
pub struct Kriging {
    scaler: Scaler,
    terms: Vec<Vec<u8>>,
    z: Vec<Vec<f64>>,
    /// Fitted kernel scales θ_k (on inputs scaled to [0, 1]).
    pub theta: Vec<f64>,
    beta: DVector<f64>,
    w: DVector<f64>,
    y_mean: f64,
    y_std: f64,
}

struct Fit {
    neg_log_lik: f64,
    beta: DVector<f64>,
    w: DVector<f64>,
}

fn correlation(z: &[Vec<f64>], theta: &[f64], nugget: f64) -> DMatrix<f64> {
    let n = z.len();
    let mut r = DMatrix::<f64>::identity(n, n) * (1.0 + nugget);
    for i in 0..n {
        for j in 0..i {
            let s: f64 = z[i]
                .iter()
                .zip(&z[j])
                .zip(theta)
                .map(|((a, b), t)| t * (a - b) * (a - b))
                .sum();
            let v = (-s).exp();
            r[(i, j)] = v;
            r[(j, i)] = v;
        }
    }
    r
}

fn likelihood(z: &[Vec<f64>], f: &DMatrix<f64>, y: &DVector<f64>, theta: &[f64]) -> Option<Fit> {
    let n = z.len();
    let mut nugget = 1e-10;
    let chol: Cholesky<f64, Dyn> = loop {
        if let Some(c) = correlation(z, theta, nugget).cholesky() {
            break c;
        }
        nugget *= 100.0;
        if nugget > 1e-2 {
            return None;
        }
    };
    let ri_f = chol.solve(f);
    let ri_y = chol.solve(y);
    let ft_ri_f = f.transpose() * &ri_f;
    let ft_ri_y = f.transpose() * &ri_y;
    let beta = ft_ri_f
        .clone()
        .cholesky()
        .map(|c| c.solve(&ft_ri_y))
        .or_else(|| ft_ri_f.pseudo_inverse(1e-12).ok().map(|p| p * &ft_ri_y))?;
    let resid = y - f * &beta;
    let w = chol.solve(&resid);
    let sigma2 = (resid.dot(&w) / n as f64).max(1e-300);
    let log_det: f64 = 2.0 * chol.l().diagonal().iter().map(|v| v.ln()).sum::<f64>();
    Some(Fit {
        neg_log_lik: 0.5 * (n as f64 * sigma2.ln() + log_det),
        beta,
        w,
    })
}

impl Kriging {
    /// Fits trend and hyper-parameters by maximum likelihood.
    pub fn fit(x: &[Vec<f64>], y: &[f64], trend: Trend) -> Result<Self> {
        let n = x.len();
        let d = x[0].len();
        let terms = match trend {
            Trend::Constant => exponents(d, 0),
            Trend::Quadratic => exponents(d, 2),
        };
        if n < terms.len() + 1 {
            return Err(StudyError::Fit(format!(
                "Kriging with {} trend needs more than {} points, got {n}",
                trend.label(),
                terms.len()
            )));
        }
        let scaler = Scaler::new(x);
        let z: Vec<Vec<f64>> = x.iter().map(|r| scaler.apply(r)).collect();
        let y_mean = y.iter().sum::<f64>() / n as f64;
        let y_std = (y.iter().map(|v| (v - y_mean).powi(2)).sum::<f64>() / n as f64)
            .sqrt()
            .max(1e-300);
        let ys = DVector::from_iterator(n, y.iter().map(|v| (v - y_mean) / y_std));
        let mut f = DMatrix::<f64>::zeros(n, terms.len());
        for (i, zi) in z.iter().enumerate() {
            for (j, b) in basis(&terms, zi).enumerate() {
                f[(i, j)] = b;
            }
        }
        let (lo, hi) = (-3.0, 3.0);
        let mut objective = |p: &[f64]| -> f64 {
            // Outside the box: the likelihood at the clamped point plus a penalty.
            let pen: f64 = p.iter().map(|v| (v - v.clamp(lo, hi)).powi(2)).sum();
            let theta: Vec<f64> = p.iter().map(|v| 10f64.powf(v.clamp(lo, hi))).collect();
            likelihood(&z, &f, &ys, &theta).map_or(1e300, |fit| fit.neg_log_lik + 1e3 * pen)
        };
        let mut best = (vec![0.0; d], f64::INFINITY);
        for k in 0..=12 {
            let p = vec![lo + (hi - lo) * k as f64 / 12.0; d];
            let v = objective(&p);
            if v < best.1 {
                best = (p, v);
            }
        }
        for _ in 0..2 {
            let (p, v) = nelder_mead(&mut objective, &best.0, 0.5, 60 * d + 100);
            if v < best.1 {
                best = (p, v);
            }
        }
        let theta: Vec<f64> = best.0.iter().map(|v| 10f64.powf(v.clamp(lo, hi))).collect();
        let fit = likelihood(&z, &f, &ys, &theta)
            .ok_or_else(|| StudyError::Fit("Kriging correlation matrix is singular".into()))?;
        Ok(Kriging {
            scaler,
            terms,
            z,
            theta,
            beta: fit.beta,
            w: fit.w,
            y_mean,
            y_std,
        })
    }
}

impl Surrogate for Kriging {
    fn predict(&self, x: &[f64]) -> f64 {
        let zx = self.scaler.apply(x);
        let trend: f64 = basis(&self.terms, &zx)
            .zip(self.beta.iter())
            .map(|(b, c)| b * c)
            .sum();
        let corr: f64 = self
            .z
            .iter()
            .zip(self.w.iter())
            .map(|(zi, wi)| {
                let s: f64 = zi
                    .iter()
                    .zip(&zx)
                    .zip(&self.theta)
                    .map(|((a, b), t)| t * (a - b) * (a - b))
                    .sum();
                (-s).exp() * wi
            })
            .sum();
        self.y_mean + self.y_std * (trend + corr)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::doe::latin_hypercube;

    #[test]
    fn interpolates_training_points_and_learns_anisotropy() {
        // y = sin(6 x1) + 0.1 x2: strongly varying in x1, almost flat in x2.
        let pts = latin_hypercube(30, 2, 9, Some(5_000));
        let y: Vec<f64> = pts
            .iter()
            .map(|p| (6.0 * p[0]).sin() + 0.1 * p[1])
            .collect();
        for trend in [Trend::Constant, Trend::Quadratic] {
            let k = Kriging::fit(&pts, &y, trend).unwrap();
            for (p, v) in pts.iter().zip(&y) {
                assert!((k.predict(p) - v).abs() < 1e-5, "{trend:?}");
            }
            assert!(k.theta[0] > k.theta[1], "{:?}", k.theta);
            // And predicts between the points (1 − R² on a grid of 400).
            let mut err = 0.0;
            for i in 0..20 {
                for j in 0..20 {
                    let p = [i as f64 / 19.0, j as f64 / 19.0];
                    err += (k.predict(&p) - (6.0 * p[0]).sin() - 0.1 * p[1]).powi(2);
                }
            }
            assert!((err / 400.0).sqrt() < 0.02, "rms {}", (err / 400.0).sqrt());
        }
    }
}
