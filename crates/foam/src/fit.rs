//! HYPERFOAM fits of order N to a uniaxial compression curve.
//!
//! Objective (as Abaqus' material evaluation): the relative error of the nominal stress,
//! min Σₖ (P(εₖ)/Pₖ − 1)², over the points of the curve with εₖ ≥ `fit_from` and Pₖ > 0.
//! With one shared ν the model stress is linear in μᵢ (see [`crate::params`]), so the fit is
//! separable (variable projection, Golub & Pereyra 1973): for given (α, ν) the μᵢ solve a linear
//! least-squares problem under the sign rule of the law's parameter validation (today
//! `seatlab-materials` requires μᵢαᵢ > 0), solved exactly by enumerating active sets (N ≤ 3), and Levenberg–Marquardt ([`crate::lm`])
//! moves (α, ν) inside bounds |αᵢ| ≤ 40, 0 ≤ ν ≤ 0.45 (ν fitted) from a grid of starting points
//! αᵢ ∈ {−4, −2, 2, 5, 10, 20}, ν ∈ {0, 0.15, 0.3}. The best local minimum is returned.

use crate::FoamError;
use crate::cycles::Curve;
use crate::lm::{self, LmParams};
use crate::params::FoamParams;
use seatlab_materials::homogeneous;

/// The Poisson ratio: given (the thesis uses ν = 0) or fitted with the other parameters.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub enum Poisson {
    Fixed(f64),
    Fitted,
}

/// Fit settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FitOptions {
    pub poisson: Poisson,
    /// Points with compression strain below this are left out (the thesis leaves out the
    /// "initial part" of the curve).
    pub fit_from: f64,
}

impl Default for FitOptions {
    fn default() -> Self {
        FitOptions {
            poisson: Poisson::Fixed(0.0),
            fit_from: 0.02,
        }
    }
}

/// Result of one fit.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Fit {
    pub order: usize,
    pub params: FoamParams,
    /// RMS of the relative stress error over the fitted points, %.
    pub rms_error_percent: f64,
    /// Largest relative stress error over the fitted points, %.
    pub max_error_percent: f64,
    /// Points used.
    pub points: usize,
    pub lm_iterations: usize,
}

const ALPHA_MAX: f64 = 40.0;
const ALPHA_MIN: f64 = 0.05;
const NU_MAX: f64 = 0.45;
const ALPHA_STARTS: [f64; 6] = [-4.0, -2.0, 2.0, 5.0, 10.0, 20.0];
const NU_STARTS: [f64; 3] = [0.0, 0.15, 0.3];

/// Fits HYPERFOAM of order `order` (1..=3) to `curve` (compression strain, stress in kPa).
pub fn fit(curve: &Curve, order: usize, opt: &FitOptions) -> Result<Fit, FoamError> {
    let ferr = |msg: String| FoamError::Fit { order, msg };
    if !(1..=3).contains(&order) {
        return Err(ferr("orders 1 to 3 are supported".into()));
    }
    let (e, d): (Vec<f64>, Vec<f64>) = curve
        .strain
        .iter()
        .zip(&curve.stress)
        .filter(|&(&e, &s)| e >= opt.fit_from && e < 1.0 && s > 0.0)
        .map(|(&e, &s)| (e, s))
        .unzip();
    if e.len() < 2 * order + 2 {
        return Err(ferr(format!(
            "{} usable points (strain ≥ {}, stress > 0); need at least {}",
            e.len(),
            opt.fit_from,
            2 * order + 2
        )));
    }
    if let Poisson::Fixed(nu) = opt.poisson
        && !(-1.0 < nu && nu < 0.5)
    {
        return Err(FoamError::Param(format!(
            "Poisson ratio {nu}: expected −1 < ν < 0.5"
        )));
    }
    let fit_nu = opt.poisson == Poisson::Fitted;
    let np = order + fit_nu as usize;
    let (mut lo, mut hi) = (vec![-ALPHA_MAX; order], vec![ALPHA_MAX; order]);
    if fit_nu {
        lo.push(0.0);
        hi.push(NU_MAX);
    }
    let split = |p: &[f64]| -> (Vec<f64>, f64) {
        let nu = match opt.poisson {
            Poisson::Fixed(nu) => nu,
            Poisson::Fitted => p[order],
        };
        (
            p[..order]
                .iter()
                .map(|&a| {
                    if a.abs() < ALPHA_MIN {
                        ALPHA_MIN.copysign(a)
                    } else {
                        a
                    }
                })
                .collect(),
            nu,
        )
    };
    let residual = |p: &[f64]| -> Option<Vec<f64>> {
        let (alpha, nu) = split(p);
        let (_, r) = project(&e, &d, &alpha, nu)?;
        Some(r)
    };
    let mut best: Option<(f64, Vec<f64>, usize)> = None;
    for start in starts(order, fit_nu) {
        debug_assert_eq!(start.len(), np);
        let (p, info) = lm::minimise(
            residual,
            &start,
            &lo,
            &hi,
            LmParams {
                max_iter: 100,
                ..LmParams::default()
            },
        );
        if info.cost.is_finite() && best.as_ref().is_none_or(|b| info.cost < b.0) {
            best = Some((info.cost, p, info.iterations));
        }
    }
    let (_, p, iters) =
        best.ok_or_else(|| ferr("no starting point gave a valid parameter set".into()))?;
    let (alpha, nu) = split(&p);
    let (c, r) =
        project(&e, &d, &alpha, nu).ok_or_else(|| ferr("degenerate final parameters".into()))?;
    let params = FoamParams {
        mu: c,
        alpha,
        nu: vec![nu; order],
    };
    let rms = (r.iter().map(|x| x * x).sum::<f64>() / r.len() as f64).sqrt();
    let max = r.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    Ok(Fit {
        order,
        params,
        rms_error_percent: 100.0 * rms,
        max_error_percent: 100.0 * max,
        points: e.len(),
        lm_iterations: iters,
    })
}

/// Starting points: all combinations of distinct grid exponents (ascending), times the ν grid.
fn starts(order: usize, fit_nu: bool) -> Vec<Vec<f64>> {
    let mut combos: Vec<Vec<f64>> = vec![vec![]];
    for _ in 0..order {
        let mut next = Vec::new();
        for c in &combos {
            for &a in ALPHA_STARTS
                .iter()
                .filter(|&&a| c.last().is_none_or(|&l| a > l))
            {
                next.push([c.clone(), vec![a]].concat());
            }
        }
        combos = next;
    }
    if fit_nu {
        combos
            .into_iter()
            .flat_map(|c| {
                NU_STARTS
                    .iter()
                    .map(move |&nu| [c.clone(), vec![nu]].concat())
            })
            .collect()
    } else {
        combos
    }
}

/// For fixed (α, ν): the coefficients cᵢ minimising Σₖ (Σᵢ cᵢ Bᵢₖ/dₖ − 1)², where Bᵢₖ is the
/// stress of term i alone with μᵢ = sᵢ. The sign sᵢ and whether cᵢ is constrained to ≥ 0 follow
/// the law's own parameter validation: a sign the law rejects for this αᵢ is excluded (today
/// `seatlab-materials` requires μᵢαᵢ > 0). Returns μᵢ = cᵢsᵢ and the relative residuals.
fn project(e: &[f64], d: &[f64], alpha: &[f64], nu: f64) -> Option<(Vec<f64>, Vec<f64>)> {
    let n = alpha.len();
    let strains: Vec<f64> = e.iter().map(|e| -e).collect();
    let valid = |mu: f64, al: f64| {
        FoamParams {
            mu: vec![mu],
            alpha: vec![al],
            nu: vec![nu],
        }
        .law()
        .ok()
    };
    let mut a = Vec::with_capacity(n); // a[i][k] = B_ik / d_k
    let mut sign = Vec::with_capacity(n);
    let mut free = Vec::with_capacity(n);
    for &al in alpha {
        let (plus, minus) = (valid(1.0, al), valid(-1.0, al));
        free.push(plus.is_some() && minus.is_some());
        let (s, law) = match (plus, minus) {
            (Some(l), _) => (1.0, l),
            (None, Some(l)) => (-1.0, l),
            (None, None) => return None,
        };
        sign.push(s);
        let col = homogeneous::uniaxial_nominal_curve(&law, &strains).ok()?;
        let col: Vec<f64> = col.iter().zip(d).map(|(t, d)| -t / d).collect();
        if !col.iter().all(|v| v.is_finite()) {
            return None;
        }
        a.push(col);
    }
    let mut best: Option<(f64, Vec<f64>)> = None;
    for mask in 1u32..(1 << n) {
        let idx: Vec<usize> = (0..n).filter(|i| mask & (1 << i) != 0).collect();
        let m: Vec<Vec<f64>> = idx
            .iter()
            .map(|&i| idx.iter().map(|&j| dot(&a[i], &a[j])).collect())
            .collect();
        let b: Vec<f64> = idx.iter().map(|&i| a[i].iter().sum()).collect();
        let Some(x) = lm::solve(m, b) else { continue };
        if idx.iter().zip(&x).any(|(&i, &v)| v < 0.0 && !free[i]) {
            continue;
        }
        let mut c = vec![0.0; n];
        idx.iter().zip(&x).for_each(|(&i, &v)| c[i] = v);
        let cost: f64 = (0..e.len())
            .map(|k| ((0..n).map(|i| c[i] * a[i][k]).sum::<f64>() - 1.0).powi(2))
            .sum();
        if best.as_ref().is_none_or(|b| cost < b.0) {
            best = Some((cost, c));
        }
    }
    let (_, mut c) = best?;
    // A term the data do not want keeps a negligible modulus, so that the card stays of order N
    // and valid for the law (μᵢ = 0 is not admissible).
    let floor = 1e-9 * c.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    c.iter_mut().for_each(|v| {
        if v.abs() < floor {
            *v = floor
        }
    });
    let r = (0..e.len())
        .map(|k| (0..n).map(|i| c[i] * a[i][k]).sum::<f64>() - 1.0)
        .collect();
    Some((c.iter().zip(&sign).map(|(c, s)| c * s).collect(), r))
}

fn dot(x: &[f64], y: &[f64]) -> f64 {
    x.iter().zip(y).map(|(a, b)| a * b).sum()
}
