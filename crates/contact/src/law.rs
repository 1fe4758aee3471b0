//! The pointwise contact law: normal pressure from the gap and Coulomb friction with a
//! stick/slip return map — turning gaps into tractions (STYLE.md §9).
//!
//! Normal (augmented Lagrangian; Simo & Laursen 1992, *Comput Struct* 42:97, eq. 3.6):
//!   p = ⟨λ − ε_N g⟩, ⟨x⟩ = max(x, 0),
//! with g the signed gap (negative = penetration, length), λ the pressure multiplier of the
//! current augmentation (λ = 0: pure penalty) and ε_N the penalty (pressure per length).
//! After each converged augmentation loop λ ← p, so that g → 0 ("hard" contact).
//!
//! Tangential (elastic stick with a Coulomb slip surface; Wriggers 2006, *Computational
//! Contact Mechanics*, §5.2, eqs. 5.40–5.44; Laursen 2002, §5.3):
//!   τ* = τₙ − ε_T g_T                 (trial traction on the slave, force per area)
//!   Φ = |τ*| − μ p
//!   stick (Φ ≤ 0): τ = τ*;   slip (Φ > 0): τ = μ p τ*/|τ*|
//! where g_T is the tangential slip since the last converged increment and τₙ the
//! converged traction projected onto the current tangent plane. The consistent tangent in
//! slip, ∂τ/∂g_T = −ε_T μ p/|τ*| (I − t⊗t), ∂τ/∂g = −ε_N μ t (t = τ*/|τ*|), couples the
//! normal gap into the tangential traction and is therefore unsymmetric. The law is
//! written over [`Real`], so the kernels get this tangent by forward differentiation; the
//! tests check it against the closed form above and against finite differences.

use crate::scalar::{Real, V3, dot, norm, scale, sub};

/// State of a contact point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Status {
    #[default]
    Open,
    Stick,
    Slip,
}

/// Parameters of the pointwise law at one contact point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LawParams {
    /// Normal penalty ε_N (pressure per length).
    pub eps_n: f64,
    /// Tangential (stick) penalty ε_T (shear stress per slip length).
    pub eps_t: f64,
    /// Coulomb coefficient μ (0: frictionless).
    pub mu: f64,
}

/// Traction at a contact point.
#[derive(Clone, Copy, Debug)]
pub struct Traction<T> {
    /// Contact pressure p ≥ 0.
    pub p: T,
    /// Tangential traction τ on the slave (in the tangent plane).
    pub tau: V3<T>,
    pub status: Status,
}

/// Evaluates the law. `lambda`: pressure multiplier; `gap`: signed normal gap; `slip`:
/// tangential slip g_T since the last converged state; `tau_old`: converged tangential
/// traction already projected onto the current tangent plane. `held_closed`: the point is
/// held closed (chatter control) — p = λ − ε_N g without the bracket, frictionless if p < 0.
pub fn traction<T: Real>(
    law: &LawParams,
    lambda: f64,
    gap: T,
    slip: &V3<T>,
    tau_old: &V3<T>,
    held_closed: bool,
) -> Traction<T> {
    let z = T::from(0.0);
    let p = T::from(lambda) - gap * law.eps_n;
    if held_closed && p.re() <= 0.0 {
        return Traction {
            p,
            tau: [z; 3],
            status: Status::Stick,
        };
    }
    // A gap exactly closed (p = 0) counts as closed: its tangent then carries the penalty,
    // so that a body placed just touching is supported from the first iteration.
    if p.re() < 0.0 {
        return Traction {
            p: z,
            tau: [z; 3],
            status: Status::Open,
        };
    }
    if law.mu <= 0.0 {
        return Traction {
            p,
            tau: [z; 3],
            status: Status::Slip,
        };
    }
    let trial = sub(tau_old, &scale(T::from(law.eps_t), slip));
    let t = norm(&trial);
    let limit = p * law.mu;
    if t.re() <= limit.re() {
        Traction {
            p,
            tau: trial,
            status: Status::Stick,
        }
    } else {
        Traction {
            p,
            tau: scale(limit / t, &trial),
            status: Status::Slip,
        }
    }
}

/// The tangential part of a vector: (I − n⊗n) v.
pub fn tangential<T: Real>(n: &V3<T>, v: &V3<T>) -> V3<T> {
    sub(v, &scale(dot(n, v), n))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scalar::{Dual, seed};

    const LAW: LawParams = LawParams {
        eps_n: 50.0,
        eps_t: 30.0,
        mu: 0.4,
    };

    /// (p, τ) as a 4-vector function of (g, g_T) for the derivative checks.
    fn f<T: Real>(x: &[T; 4], lambda: f64) -> [T; 4] {
        let tau_old = [T::from(0.3), T::from(-0.1), T::from(0.0)];
        let tr = traction(&LAW, lambda, x[0], &[x[1], x[2], x[3]], &tau_old, false);
        [tr.p, tr.tau[0], tr.tau[1], tr.tau[2]]
    }

    /// Jacobian by dual numbers, checked against central differences; returns it.
    fn check(x0: [f64; 4], lambda: f64, expect: Status) -> [[f64; 4]; 4] {
        let d: [Dual<4>; 4] = seed(&x0);
        let fx = f(&d, lambda);
        let jac: [[f64; 4]; 4] = std::array::from_fn(|i| fx[i].eps);
        let st = traction(
            &LAW,
            lambda,
            x0[0],
            &[x0[1], x0[2], x0[3]],
            &[0.3, -0.1, 0.0],
            false,
        );
        assert_eq!(st.status, expect);
        let h = 1e-6;
        for k in 0..4 {
            let (mut a, mut b) = (x0, x0);
            a[k] += h;
            b[k] -= h;
            let (fa, fb) = (f(&a, lambda), f(&b, lambda));
            for i in 0..4 {
                let fd = (fa[i] - fb[i]) / (2.0 * h);
                assert!((jac[i][k] - fd).abs() < 1e-6, "{expect:?} d{i}/d{k}");
            }
        }
        jac
    }

    #[test]
    fn stick_tangent_is_the_penalty_and_matches_finite_differences() {
        let j = check([-0.02, 1e-3, 2e-3, 0.0], 0.0, Status::Stick);
        assert!((j[1][1] + LAW.eps_t).abs() < 1e-12);
        assert!((j[0][0] + LAW.eps_n).abs() < 1e-12);
        assert!(j[1][0].abs() < 1e-12);
    }

    #[test]
    fn slip_tangent_is_the_unsymmetric_closed_form_and_matches_finite_differences() {
        let x0 = [-0.01, 0.05, -0.03, 0.0];
        let j = check(x0, 0.2, Status::Slip);
        let p = 0.2 - LAW.eps_n * x0[0];
        let trial = [0.3 - LAW.eps_t * x0[1], -0.1 - LAW.eps_t * x0[2], 0.0];
        let tn = (trial[0] * trial[0] + trial[1] * trial[1]).sqrt();
        let t = [trial[0] / tn, trial[1] / tn];
        for i in 0..2 {
            // ∂τ/∂g = −ε_N μ t: the normal–tangential coupling that breaks symmetry.
            assert!((j[1 + i][0] + LAW.eps_n * LAW.mu * t[i]).abs() < 1e-10);
            for k in 0..2 {
                let d = if i == k { 1.0 } else { 0.0 };
                let closed = -LAW.eps_t * LAW.mu * p / tn * (d - t[i] * t[k]);
                assert!((j[1 + i][1 + k] - closed).abs() < 1e-10);
            }
        }
        // ∂p/∂g_T = 0 while ∂τ/∂g ≠ 0.
        assert!(j[0][1].abs() < 1e-14 && j[1][0].abs() > 1.0);
    }

    #[test]
    fn open_gap_gives_no_traction() {
        check([0.01, 0.0, 0.1, 0.0], 0.0, Status::Open);
        let tr = traction(&LAW, 0.0, 0.01, &[0.0; 3], &[0.0; 3], false);
        assert_eq!(tr.p, 0.0);
    }

    /// In slip the shear traction equals μ p exactly; below the limit it does not slip.
    #[test]
    fn coulomb_limit_holds_in_slip() {
        let tr = traction(&LAW, 0.0, -0.1, &[0.5, 0.0, 0.0], &[0.0; 3], false);
        assert_eq!(tr.status, Status::Slip);
        assert!((norm(&tr.tau) - LAW.mu * tr.p).abs() < 1e-14);
        let tr = traction(&LAW, 0.0, -0.1, &[0.05, 0.0, 0.0], &[0.0; 3], false);
        assert_eq!(tr.status, Status::Stick);
        assert!(norm(&tr.tau) < LAW.mu * tr.p);
    }
}
