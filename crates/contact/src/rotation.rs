//! Finite rotations of rigid bodies, parametrised by the total rotation vector θ
//! (the reference node's DOFs 4–6).
//!
//! R(θ) = exp([θ]×) = I + (sin φ/φ) Θ + ((1 − cos φ)/φ²) Θ², φ = |θ|, Θ = [θ]×
//! (Rodrigues; Argyris 1982, *CMAME* 32:85, eq. 8). Its variation is a spatial spin
//! δR Rᵀ = [δω]× with δω = Λ(θ) δθ, Λ = I + ((1 − cos φ)/φ²) Θ + ((φ − sin φ)/φ³) Θ²
//! (the left Jacobian of SO(3); Ibrahimbegović et al. 1995, *IJNME* 38:3653, eq. 2.13).
//! The total vector is updated additively by the Newton corrections, which is exact for
//! this parametrisation (valid below φ = 2π); a moment m on the body does work
//! δW = m·δω = (Λᵀ m)·δθ, so the generalised force on DOFs 4–6 is Λᵀ m.
//! Small angles use Taylor series of the coefficients, so the formulas stay accurate
//! and differentiable at θ = 0.

use crate::scalar::{Real, V3, cross, dot};

/// Coefficients (sin φ/φ, (1 − cos φ)/φ², (φ − sin φ)/φ³) of θ, accurate at φ → 0.
fn coefficients<T: Real>(th: &V3<T>) -> (T, T, T) {
    let p2 = dot(th, th);
    if p2.re() < 1e-8 {
        let one = T::from(1.0);
        (
            one - p2 / 6.0 + p2 * p2 / 120.0,
            T::from(0.5) - p2 / 24.0 + p2 * p2 / 720.0,
            T::from(1.0 / 6.0) - p2 / 120.0 + p2 * p2 / 5040.0,
        )
    } else {
        let p = p2.sqrt();
        let (s, c) = (p.sin(), p.cos());
        (s / p, (T::from(1.0) - c) / p2, (p - s) / (p2 * p))
    }
}

/// Θ v + b Θ² v terms: returns a·v + b·(θ × v) + c·(θ × (θ × v)).
fn apply<T: Real>(th: &V3<T>, a: T, b: T, c: T, v: &V3<T>) -> V3<T> {
    let tv = cross(th, v);
    let ttv = cross(th, &tv);
    [
        v[0] * a + tv[0] * b + ttv[0] * c,
        v[1] * a + tv[1] * b + ttv[1] * c,
        v[2] * a + tv[2] * b + ttv[2] * c,
    ]
}

/// R(θ) v.
pub fn rotate<T: Real>(th: &V3<T>, v: &V3<T>) -> V3<T> {
    let (s, c, _) = coefficients(th);
    apply(th, T::from(1.0), s, c, v)
}

/// R(θ)ᵀ v = R(−θ) v.
pub fn rotate_back<T: Real>(th: &V3<T>, v: &V3<T>) -> V3<T> {
    let (s, c, _) = coefficients(th);
    apply(th, T::from(1.0), -s, c, v)
}

/// Λ(θ)ᵀ m: the generalised force on the rotation-vector DOFs of a moment `m`.
pub fn spin_transpose<T: Real>(th: &V3<T>, m: &V3<T>) -> V3<T> {
    let (_, b, c) = coefficients(th);
    // Λᵀ = I − b Θ + c Θ² (Θ is skew).
    apply(th, T::from(1.0), -b, c, m)
}

/// R(θ) as a row-major matrix.
pub fn matrix<T: Real>(th: &V3<T>) -> [[T; 3]; 3] {
    let z = T::from(0.0);
    let o = T::from(1.0);
    let cols = [
        rotate(th, &[o, z, z]),
        rotate(th, &[z, o, z]),
        rotate(th, &[z, z, o]),
    ];
    let mut m = [[z; 3]; 3];
    for (j, c) in cols.iter().enumerate() {
        for i in 0..3 {
            m[i][j] = c[i];
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scalar::{Dual, lift, re, seed};

    #[test]
    fn quarter_turn_about_z_maps_x_to_y_and_is_orthogonal() {
        let th = [0.0, 0.0, std::f64::consts::FRAC_PI_2];
        let v = rotate(&th, &[1.0, 0.0, 0.0]);
        assert!((v[0]).abs() < 1e-15 && (v[1] - 1.0).abs() < 1e-15);
        let r = matrix(&[0.3, -1.1, 0.7]);
        for i in 0..3 {
            for j in 0..3 {
                let d: f64 = (0..3).map(|k| r[k][i] * r[k][j]).sum();
                assert!((d - if i == j { 1.0 } else { 0.0 }).abs() < 1e-14);
            }
        }
        let back = rotate_back(
            &[0.3, -1.1, 0.7],
            &rotate(&[0.3, -1.1, 0.7], &[1.0, 2.0, 3.0]),
        );
        assert!((back[1] - 2.0).abs() < 1e-14);
    }

    /// δ(R v) = Λδθ × (R v): the derivative of R(θ)v by dual numbers equals −[Rv]× Λ,
    /// checked at a large angle and near zero (series branch).
    #[test]
    fn left_jacobian_matches_derivative_of_rotation() {
        for th in [[0.9, -1.7, 0.4], [1e-5, 2e-5, -1e-5]] {
            let v = [0.4, 1.0, -0.6];
            let t: [Dual<3>; 3] = seed(&th);
            let r = rotate(&t, &lift(v));
            let rv = re(&r);
            // Column k of −[Rv]× Λ is Λe_k × Rv; Λe_k = (Λᵀ)ᵀ… build Λ e_k from Λᵀ by
            // duality: (Λ e_k)_i = e_i·Λ e_k = (Λᵀ e_i)_k.
            let lt: Vec<[f64; 3]> = (0..3)
                .map(|i| {
                    let mut e = [0.0; 3];
                    e[i] = 1.0;
                    spin_transpose(&th, &e)
                })
                .collect();
            for k in 0..3 {
                let lek = [lt[0][k], lt[1][k], lt[2][k]];
                let col = cross(&lek, &rv);
                for i in 0..3 {
                    assert!((r[i].eps[k] - col[i]).abs() < 1e-12, "{th:?} {i} {k}");
                }
            }
        }
    }
}
