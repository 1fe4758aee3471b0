//! Polynomial response surface of total degree 1–3 with all interaction terms, fitted by
//! least squares through the singular value decomposition (Golub & Van Loan 2013, §5.5:
//! `β = V Σ⁺ Uᵀ y`, singular values below `10⁻¹²·σ_max` dropped, which also gives the
//! minimum-norm solution when there are fewer points than terms). Inputs are scaled to
//! `[0, 1]` (then centred to `[−1, 1]`) first, which keeps the basis well conditioned.

use nalgebra::{DMatrix, DVector};

use super::{Scaler, Surrogate};
use crate::error::{Result, StudyError};

/// A fitted polynomial.
#[derive(Clone, Debug)]
pub struct Polynomial {
    scaler: Scaler,
    /// Exponent vector of each term.
    terms: Vec<Vec<u8>>,
    coef: Vec<f64>,
}

/// Every exponent vector over `d` variables of total degree ≤ `degree`, constant first.
pub(crate) fn exponents(d: usize, degree: usize) -> Vec<Vec<u8>> {
    let mut out = vec![vec![0u8; d]];
    let mut frontier = vec![(vec![0u8; d], 0usize)];
    for _ in 0..degree {
        let mut next = Vec::new();
        for (e, first) in &frontier {
            // Raise variables j ≥ first so that each monomial is generated once.
            for j in *first..d {
                let mut f = e.clone();
                f[j] += 1;
                out.push(f.clone());
                next.push((f, j));
            }
        }
        frontier = next;
    }
    out
}

pub(crate) fn basis<'a>(terms: &'a [Vec<u8>], z: &[f64]) -> impl Iterator<Item = f64> + 'a {
    let c: Vec<f64> = z.iter().map(|v| 2.0 * v - 1.0).collect();
    terms
        .iter()
        .map(move |e| e.iter().zip(&c).map(|(&p, &v)| v.powi(p as i32)).product())
}

impl Polynomial {
    /// Least-squares fit of degree `degree` (1–3).
    pub fn fit(x: &[Vec<f64>], y: &[f64], degree: usize) -> Result<Self> {
        if !(1..=3).contains(&degree) {
            return Err(StudyError::Fit(format!(
                "polynomial degree {degree}, expected 1 to 3"
            )));
        }
        let scaler = Scaler::new(x);
        let terms = exponents(x[0].len(), degree);
        let n = x.len();
        let mut a = DMatrix::<f64>::zeros(n, terms.len());
        for (i, row) in x.iter().enumerate() {
            for (j, b) in basis(&terms, &scaler.apply(row)).enumerate() {
                a[(i, j)] = b;
            }
        }
        let svd = a.svd(true, true);
        let smax = svd.singular_values.max();
        let coef = svd
            .solve(&DVector::from_column_slice(y), 1e-12 * smax)
            .map_err(|e| StudyError::Fit(format!("SVD solve: {e}")))?;
        Ok(Polynomial {
            scaler,
            terms,
            coef: coef.iter().copied().collect(),
        })
    }

    /// Number of terms (coefficients).
    pub fn n_terms(&self) -> usize {
        self.terms.len()
    }
}

impl Surrogate for Polynomial {
    fn predict(&self, x: &[f64]) -> f64 {
        basis(&self.terms, &self.scaler.apply(x))
            .zip(&self.coef)
            .map(|(b, c)| b * c)
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Rng;

    #[test]
    fn reproduces_an_exact_quadratic_to_round_off() {
        let q = |x: &[f64]| {
            3.0 - 2.0 * x[0] + 0.5 * x[1] * x[2] + 4.0 * x[0] * x[0] - 1.5 * x[2] * x[2]
                + 0.25 * x[0] * x[1]
        };
        let mut rng = Rng::new(5);
        let pts: Vec<Vec<f64>> = (0..30)
            .map(|_| (0..3).map(|_| 10.0 * rng.uniform() - 5.0).collect())
            .collect();
        let y: Vec<f64> = pts.iter().map(|p| q(p)).collect();
        let p = Polynomial::fit(&pts, &y, 2).unwrap();
        assert_eq!(p.n_terms(), 10); // (3+2)!/(3!2!)
        for _ in 0..20 {
            let t: Vec<f64> = (0..3).map(|_| 10.0 * rng.uniform() - 5.0).collect();
            let e = (p.predict(&t) - q(&t)).abs();
            assert!(e < 1e-10 * (1.0 + q(&t).abs()), "{e}");
        }
        assert_eq!(exponents(9, 2).len(), 55); // the thesis' (9+2)!/(9!2!)
        assert_eq!(exponents(4, 3).len(), 35);
    }
}
