//! Principal-stretch (spectral) evaluation of isotropic hyperelastic laws W(λ₁, λ₂, λ₃).
//!
//! With the spectral decomposition **C** = Σ_a c_a **N**_a⊗**N**_a (c_a = λ_a²), an isotropic
//! law gives (Holzapfel 2000, eqs. 6.75 and 6.196; Simo & Taylor 1991; Miehe 1993)
//!
//! **S** = Σ_a S_a **N**_a⊗**N**_a,  S_a = 2 ∂W/∂c_a,
//!
//! ℂ = Σ_a Σ_b M_ab **N**_a⊗**N**_a⊗**N**_b⊗**N**_b
//!   + Σ_{a≠b} G_ab (**N**_a⊗**N**_b⊗**N**_a⊗**N**_b + **N**_a⊗**N**_b⊗**N**_b⊗**N**_a),
//!
//! M_ab = 2 ∂S_a/∂c_b,  G_ab = (S_b − S_a)/(c_b − c_a).
//!
//! Summing the ordered pairs (a,b), (b,a) gives the symmetric form used here:
//! ℂ = Σ_ab M_ab **P**_a⊗**P**_b + Σ_{a<b} 4 G_ab **Q**_ab⊗**Q**_ab with **P**_a = **N**_a⊗**N**_a,
//! **Q**_ab = sym(**N**_a⊗**N**_b).
//!
//! G_ab is never formed as a difference quotient. Each law writes it in closed form, in which the
//! only divided difference left is that of a power, (c_a^p − c_b^p)/(c_a − c_b), evaluated by
//! [`Logs::divided_power`] without cancellation. At c_a = c_b it equals its limit p c^(p−1): this is
//! exactly the L'Hôpital limit G_ab → ½(M_bb − M_ab) of Holzapfel 2000, eq. 6.200, so the
//! tangent is exact at equal and at nearly equal stretches, with no perturbation.

use crate::eigen::sym_eigen3;
use crate::tensor::sym_dyad;
use crate::{MaterialError, PrincipalResponse, Response, Stress, jacobian};
use nalgebra::{Matrix3, Matrix6, Vector3};

/// Principal pairs (a, b), a < b, in the order used by [`Spectral::g`].
pub(crate) const PAIRS: [(usize, usize); 3] = [(0, 1), (1, 2), (0, 2)];

/// Principal-space quantities of a law at eigenvalues c of **C** and volume ratio J.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Spectral {
    /// Strain energy density W.
    pub w: f64,
    /// S_a = 2 ∂W/∂c_a.
    pub s: [f64; 3],
    /// M_ab = 2 ∂S_a/∂c_b (symmetric).
    pub m: Matrix3<f64>,
    /// G_ab = (S_b − S_a)/(c_b − c_a) for the pairs of [`PAIRS`], limit included.
    pub g: [f64; 3],
}

impl Spectral {
    pub(crate) fn zero() -> Self {
        Spectral {
            w: 0.0,
            s: [0.0; 3],
            m: Matrix3::zeros(),
            g: [0.0; 3],
        }
    }

    /// Adds a volumetric energy U(J), given U, q = J U′(J) and r = J U′ + J² U″:
    /// S_a = q/c_a, M_ab = r/(c_a c_b) − 2δ_ab q/c_a², G_ab = −q/(c_a c_b).
    pub(crate) fn add_volumetric(&mut self, c: &[f64; 3], u: f64, q: f64, r: f64) {
        self.w += u;
        for a in 0..3 {
            self.s[a] += q / c[a];
            for b in 0..3 {
                self.m[(a, b)] += r / (c[a] * c[b]);
            }
            self.m[(a, a)] -= 2.0 * q / (c[a] * c[a]);
        }
        for (k, &(a, b)) in PAIRS.iter().enumerate() {
            self.g[k] -= q / (c[a] * c[b]);
        }
    }

    fn is_finite(&self) -> bool {
        self.w.is_finite()
            && self.s.iter().all(|x| x.is_finite())
            && self.m.iter().all(|x| x.is_finite())
            && self.g.iter().all(|x| x.is_finite())
    }
}

/// Logarithms shared by all terms of a law at one point: ln c_a, and for each pair (a, b) of
/// [`PAIRS`] d = (c_a − c_b)/c_b and ln(1 + d) = ln(c_a/c_b).
pub(crate) struct Logs {
    ln_c: [f64; 3],
    d: [f64; 3],
    ln_1p_d: [f64; 3],
}

impl Logs {
    pub(crate) fn new(c: &[f64; 3]) -> Self {
        let d = PAIRS.map(|(a, b)| (c[a] - c[b]) / c[b]);
        Logs {
            ln_c: c.map(f64::ln),
            d,
            ln_1p_d: d.map(f64::ln_1p),
        }
    }

    /// c_a^e = exp(e ln c_a), a = 0, 1, 2.
    pub(crate) fn pow(&self, e: f64) -> [f64; 3] {
        self.ln_c.map(|l| (e * l).exp())
    }

    /// (c_a^p − c_b^p)/(c_a − c_b) for pair k = (a, b), given y = c_b^(p−1): written as
    /// y · expm1(p ln(1 + d))/d, which has no cancellation, and equal to its limit p y at d = 0.
    pub(crate) fn divided_power(&self, k: usize, p: f64, y: f64) -> f64 {
        let d = self.d[k];
        if d == 0.0 {
            p * y
        } else {
            y * (p * self.ln_1p_d[k]).exp_m1() / d
        }
    }
}

/// J check and eigen-decomposition **C** = Σ c_a **N**_a⊗**N**_a, then the law in principal space.
fn decompose(
    f: &Matrix3<f64>,
    law: impl Fn(&[f64; 3], f64) -> Spectral,
) -> Result<(Spectral, [Vector3<f64>; 3]), MaterialError> {
    let j = jacobian(f)?;
    let (c, v) = sym_eigen3(&(f.transpose() * f));
    if c.iter().any(|&ca| ca <= 0.0) {
        return Err(MaterialError::NonPositiveJacobian { j });
    }
    let sp = checked(law(&c, j), &c)?;
    Ok((sp, [0, 1, 2].map(|a| v.column(a).into_owned())))
}

fn assemble_stress(sp: &Spectral, n: &[Vector3<f64>; 3]) -> Matrix3<f64> {
    n.iter()
        .zip(sp.s)
        .fold(Matrix3::zeros(), |s, (na, sa)| s + sa * na * na.transpose())
}

/// W, **S** and ℂ of a spectral law at **F**.
pub(crate) fn evaluate(
    f: &Matrix3<f64>,
    law: impl Fn(&[f64; 3], f64) -> Spectral,
) -> Result<Response, MaterialError> {
    let (sp, n) = decompose(f, law)?;
    let p = [0, 1, 2].map(|a| sym_dyad(&n[a], &n[a]));
    let mut tangent = Matrix6::zeros();
    for a in 0..3 {
        for b in 0..3 {
            tangent += sp.m[(a, b)] * p[a] * p[b].transpose();
        }
    }
    for (k, &(a, b)) in PAIRS.iter().enumerate() {
        let q = sym_dyad(&n[a], &n[b]);
        tangent += 4.0 * sp.g[k] * q * q.transpose();
    }
    Ok(Response {
        w: sp.w,
        s: assemble_stress(&sp, &n),
        tangent,
    })
}

/// W and **S** of a spectral law at **F** (no tangent assembly).
pub(crate) fn stress(
    f: &Matrix3<f64>,
    law: impl Fn(&[f64; 3], f64) -> Spectral,
) -> Result<Stress, MaterialError> {
    let (sp, n) = decompose(f, law)?;
    Ok(Stress {
        w: sp.w,
        s: assemble_stress(&sp, &n),
    })
}

/// Evaluates a spectral law at **F** = diag(λ): no eigen-decomposition needed.
pub(crate) fn principal(
    stretches: [f64; 3],
    law: impl Fn(&[f64; 3], f64) -> Spectral,
) -> Result<PrincipalResponse, MaterialError> {
    let j = stretches[0] * stretches[1] * stretches[2];
    if !(j > 0.0 && j.is_finite()) || stretches.iter().any(|&l| l <= 0.0) {
        return Err(MaterialError::NonPositiveJacobian { j });
    }
    let c = stretches.map(|l| l * l);
    let sp = checked(law(&c, j), &c)?;
    Ok(PrincipalResponse {
        w: sp.w,
        s: sp.s,
        ds_de: sp.m,
    })
}

fn checked(sp: Spectral, c: &[f64; 3]) -> Result<Spectral, MaterialError> {
    if sp.is_finite() {
        Ok(sp)
    } else {
        Err(MaterialError::NonFinite {
            stretches: c.map(f64::sqrt),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::{Logs, PAIRS};

    #[test]
    fn divided_power_matches_quotient_and_limit() {
        for &p in &[-3.5, -1.0, 0.5, 2.0, 9.0] {
            let divided = |x: f64, y: f64| {
                let logs = Logs::new(&[x, y, 1.0]);
                assert_eq!(PAIRS[0], (0, 1));
                logs.divided_power(0, p, y.powf(p - 1.0))
            };
            let (x, y) = (1.7_f64, 0.6_f64);
            let q = (x.powf(p) - y.powf(p)) / (x - y);
            assert!((divided(x, y) - q).abs() <= 1e-13 * q.abs());
            let lim = p * y.powf(p - 1.0);
            assert!((divided(y, y) - lim).abs() <= 1e-15 * lim.abs());
            // near the limit: first-order Taylor value, which the quotient cannot resolve
            let x = y * (1.0 + 1e-12);
            let t = lim + 0.5 * p * (p - 1.0) * y.powf(p - 2.0) * (x - y);
            assert!((divided(x, y) - t).abs() <= 1e-14 * lim.abs());
        }
    }
}
