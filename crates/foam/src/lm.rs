//! A small Levenberg–Marquardt least-squares solver with box bounds.
//!
//! Minimises F(p) = ½ Σ rₖ(p)² over a box lo ≤ p ≤ hi. Each step solves the damped normal
//! equations (JᵀJ + μ diag JᵀJ) h = −Jᵀr (Marquardt 1963, scaling by the diagonal) and
//! projects p + h onto the box. The damping μ follows the gain ratio
//! ρ = [F(p) − F(p+h)] / [L(0) − L(h)], L(0) − L(h) = ½ hᵀ(μ D h − Jᵀr): accepted steps
//! scale μ by max(⅓, 1 − (2ρ − 1)³), rejected ones by ν (doubling each time) — Nielsen
//! (1999), *Damping parameter in Marquardt's method*, IMM-REP-1999-05, eq. 2.3 / Madsen,
//! Nielsen & Tingleff (2004), *Methods for non-linear least squares problems*, Alg. 3.16.
//! The Jacobian is taken by forward differences with step √ε·max(|pᵢ|, 1).

/// Solver settings.
#[derive(Clone, Copy, Debug)]
pub struct LmParams {
    pub max_iter: usize,
    /// Stop when ‖Jᵀr‖∞ falls below this.
    pub tol_grad: f64,
    /// Stop when the step is below `tol_step` (‖p‖ + tol_step).
    pub tol_step: f64,
    /// Initial damping relative to max diag(JᵀJ).
    pub tau: f64,
}

impl Default for LmParams {
    fn default() -> Self {
        LmParams {
            max_iter: 200,
            tol_grad: 1e-12,
            tol_step: 1e-10,
            tau: 1e-3,
        }
    }
}

/// What the solver did.
#[derive(Clone, Debug)]
pub struct LmInfo {
    pub iterations: usize,
    /// ½ Σ r² at the solution.
    pub cost: f64,
    pub converged: bool,
}

/// Minimises ½‖r(p)‖² from `p0` inside `[lo, hi]`; `r` returns `None` where the model is
/// undefined (treated as a rejected step). Returns the best point and the solver info.
pub fn minimise<R>(
    mut r: R,
    p0: &[f64],
    lo: &[f64],
    hi: &[f64],
    prm: LmParams,
) -> (Vec<f64>, LmInfo)
where
    R: FnMut(&[f64]) -> Option<Vec<f64>>,
{
    let n = p0.len();
    let clamp = |p: &mut [f64]| {
        p.iter_mut()
            .enumerate()
            .for_each(|(i, x)| *x = x.clamp(lo[i], hi[i]))
    };
    let mut p = p0.to_vec();
    clamp(&mut p);
    let Some(mut res) = r(&p) else {
        return (
            p,
            LmInfo {
                iterations: 0,
                cost: f64::INFINITY,
                converged: false,
            },
        );
    };
    let cost = |v: &[f64]| 0.5 * v.iter().map(|x| x * x).sum::<f64>();
    let mut f = cost(&res);
    let (mut mu, mut nu) = (-1.0, 2.0);
    for it in 0..prm.max_iter {
        let Some(jac) = jacobian(&mut r, &p, &res, hi) else {
            return (
                p,
                LmInfo {
                    iterations: it,
                    cost: f,
                    converged: false,
                },
            );
        };
        let mut a = vec![vec![0.0; n]; n];
        let mut g = vec![0.0; n];
        for k in 0..res.len() {
            for i in 0..n {
                g[i] += jac[i][k] * res[k];
                for j in 0..n {
                    a[i][j] += jac[i][k] * jac[j][k];
                }
            }
        }
        if g.iter().all(|x| x.abs() < prm.tol_grad) {
            return (
                p,
                LmInfo {
                    iterations: it,
                    cost: f,
                    converged: true,
                },
            );
        }
        if mu < 0.0 {
            mu = prm.tau * (0..n).map(|i| a[i][i]).fold(0.0, f64::max);
        }
        loop {
            let d: Vec<f64> = (0..n).map(|i| a[i][i].max(1e-30)).collect();
            let mut m = a.clone();
            (0..n).for_each(|i| m[i][i] += mu * d[i]);
            let Some(h) = solve(m, g.iter().map(|x| -x).collect()) else {
                mu *= nu;
                nu *= 2.0;
                continue;
            };
            let mut q: Vec<f64> = p.iter().zip(&h).map(|(x, dx)| x + dx).collect();
            clamp(&mut q);
            let h: Vec<f64> = q.iter().zip(&p).map(|(a, b)| a - b).collect();
            let hn = h.iter().map(|x| x * x).sum::<f64>().sqrt();
            let pn = p.iter().map(|x| x * x).sum::<f64>().sqrt();
            if hn <= prm.tol_step * (pn + prm.tol_step) {
                return (
                    p,
                    LmInfo {
                        iterations: it,
                        cost: f,
                        converged: true,
                    },
                );
            }
            let pred = 0.5
                * (0..n)
                    .map(|i| h[i] * (mu * d[i] * h[i] - g[i]))
                    .sum::<f64>();
            let trial = r(&q);
            let fq = trial.as_deref().map_or(f64::INFINITY, cost);
            let rho = (f - fq) / pred.max(1e-300);
            if fq < f && rho > 0.0 {
                p = q;
                res = trial.unwrap_or_default();
                f = fq;
                mu *= (1.0f64 / 3.0).max(1.0 - (2.0 * rho - 1.0).powi(3));
                nu = 2.0;
                break;
            }
            mu *= nu;
            nu *= 2.0;
            if !mu.is_finite() || mu > 1e30 {
                return (
                    p,
                    LmInfo {
                        iterations: it,
                        cost: f,
                        converged: false,
                    },
                );
            }
        }
    }
    (
        p,
        LmInfo {
            iterations: prm.max_iter,
            cost: f,
            converged: false,
        },
    )
}

/// Forward-difference Jacobian, column i = ∂r/∂pᵢ (stepping inward at an upper bound).
fn jacobian<R>(r: &mut R, p: &[f64], r0: &[f64], hi: &[f64]) -> Option<Vec<Vec<f64>>>
where
    R: FnMut(&[f64]) -> Option<Vec<f64>>,
{
    let mut cols = Vec::with_capacity(p.len());
    for i in 0..p.len() {
        let mut h = f64::EPSILON.sqrt() * p[i].abs().max(1.0);
        if p[i] + h > hi[i] {
            h = -h;
        }
        let mut q = p.to_vec();
        q[i] += h;
        let ri = r(&q)?;
        cols.push(ri.iter().zip(r0).map(|(a, b)| (a - b) / h).collect());
    }
    Some(cols)
}

/// Solves the small dense system m x = b by Gaussian elimination with partial pivoting;
/// `None` if m is singular to working precision.
pub fn solve(mut m: Vec<Vec<f64>>, mut b: Vec<f64>) -> Option<Vec<f64>> {
    let n = b.len();
    for c in 0..n {
        let piv = (c..n).max_by(|&i, &j| m[i][c].abs().total_cmp(&m[j][c].abs()))?;
        if m[piv][c].abs() < 1e-300 {
            return None;
        }
        m.swap(c, piv);
        b.swap(c, piv);
        let (head, tail) = m.split_at_mut(c + 1);
        let pivot_row = &head[c];
        for (k, row) in tail.iter_mut().enumerate() {
            let f = row[c] / pivot_row[c];
            row.iter_mut()
                .zip(pivot_row)
                .skip(c)
                .for_each(|(x, p)| *x -= f * p);
            b[c + 1 + k] -= f * b[c];
        }
    }
    let mut x = vec![0.0; n];
    for i in (0..n).rev() {
        let s: f64 = (i + 1..n).map(|j| m[i][j] * x[j]).sum();
        x[i] = (b[i] - s) / m[i][i];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rosenbrock as least squares: r = (10 (y − x²), 1 − x); minimum at (1, 1).
    #[test]
    fn rosenbrock_minimum_found() {
        let r = |p: &[f64]| Some(vec![10.0 * (p[1] - p[0] * p[0]), 1.0 - p[0]]);
        let (p, info) = minimise(
            r,
            &[-1.2, 1.0],
            &[-5.0, -5.0],
            &[5.0, 5.0],
            LmParams::default(),
        );
        assert!(info.converged, "{info:?}");
        assert!(
            (p[0] - 1.0).abs() < 1e-6 && (p[1] - 1.0).abs() < 1e-6,
            "{p:?}"
        );
    }

    /// Exponential decay y = a e^{−b t} recovered exactly; then a bound that binds.
    #[test]
    fn exponential_fit_and_active_bound() {
        let t: Vec<f64> = (0..20).map(|i| i as f64 * 0.2).collect();
        let y: Vec<f64> = t.iter().map(|t| 3.0 * (-0.7 * t).exp()).collect();
        let r = |p: &[f64]| {
            Some(
                t.iter()
                    .zip(&y)
                    .map(|(t, y)| p[0] * (-p[1] * t).exp() - y)
                    .collect(),
            )
        };
        let (p, _) = minimise(
            r,
            &[1.0, 0.1],
            &[0.0, 0.0],
            &[10.0, 10.0],
            LmParams::default(),
        );
        assert!(
            (p[0] - 3.0).abs() < 1e-7 && (p[1] - 0.7).abs() < 1e-7,
            "{p:?}"
        );
        let (p, _) = minimise(
            r,
            &[1.0, 0.1],
            &[0.0, 0.0],
            &[2.0, 10.0],
            LmParams::default(),
        );
        assert_eq!(p[0], 2.0, "upper bound on a should be active: {p:?}");
    }

    #[test]
    fn gauss_solve_matches_hand_solution() {
        let x = solve(vec![vec![0.0, 2.0], vec![1.0, 1.0]], vec![4.0, 3.0]).unwrap();
        assert_eq!(x, vec![1.0, 2.0]);
        assert!(solve(vec![vec![1.0, 2.0], vec![2.0, 4.0]], vec![1.0, 2.0]).is_none());
    }
}
