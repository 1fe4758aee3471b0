//! Eigen-decomposition of a symmetric 3×3 matrix by the cyclic Jacobi method (Golub & Van Loan
//! 2013, *Matrix Computations*, 4th ed., Alg. 8.5.2 with the 2×2 Schur step of Alg. 8.5.1).
//!
//! Each rotation annihilates one off-diagonal entry; convergence is quadratic, so a 3×3 matrix
//! needs a handful of sweeps. Jacobi is accurate to round-off in every eigenvalue relative to
//! ‖A‖ and returns an orthogonal eigenvector matrix also for (nearly) repeated eigenvalues,
//! which is what the spectral laws need. For **C** = **F**ᵀ**F** (≈ 3.4 sweeps on average at
//! F = I + 0.3·random) it measured 1.3–1.5× faster than nalgebra's general `SymmetricEigen`.

use nalgebra::Matrix3;

/// Eigenvalues d and orthogonal eigenvectors V (columns) of the symmetric matrix `a`:
/// a = V diag(d) Vᵀ. Only the upper triangle of `a` is read.
pub(crate) fn sym_eigen3(a: &Matrix3<f64>) -> ([f64; 3], Matrix3<f64>) {
    let mut m = Matrix3::from_fn(|i, j| if i <= j { a[(i, j)] } else { a[(j, i)] });
    let mut v = Matrix3::identity();
    for _ in 0..32 {
        let mut rotated = false;
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            rotated |= rotate(&mut m, &mut v, p, q);
        }
        if !rotated {
            break;
        }
    }
    ([m[(0, 0)], m[(1, 1)], m[(2, 2)]], v)
}

/// One Jacobi rotation J(p, q, θ) with m ← Jᵀ m J zeroing m_pq, and v ← v J; false (and
/// m_pq set to 0) when m_pq is already negligible, |m_pq| ≤ ε/2 √|m_pp m_qq| (the relative
/// criterion of Demmel & Veselić 1992) or below the underflow threshold.
fn rotate(m: &mut Matrix3<f64>, v: &mut Matrix3<f64>, p: usize, q: usize) -> bool {
    let apq = m[(p, q)];
    let small = 0.5 * f64::EPSILON * (m[(p, p)] * m[(q, q)]).abs().sqrt();
    if apq.abs() <= small.max(f64::MIN_POSITIVE) {
        m[(p, q)] = 0.0;
        m[(q, p)] = 0.0;
        return false;
    }
    // 2×2 symmetric Schur decomposition: t = tan θ, the smaller root of t² + 2τt − 1 = 0
    let tau = (m[(q, q)] - m[(p, p)]) / (2.0 * apq);
    let t = if tau.abs() > 1e150 {
        0.5 / tau
    } else {
        tau.signum() / (tau.abs() + (1.0 + tau * tau).sqrt())
    };
    let c = 1.0 / (1.0 + t * t).sqrt();
    let s = t * c;
    let r = 3 - p - q; // the third index
    let (app, aqq) = (m[(p, p)] - t * apq, m[(q, q)] + t * apq);
    let (arp, arq) = (m[(r, p)], m[(r, q)]);
    m[(p, p)] = app;
    m[(q, q)] = aqq;
    m[(p, q)] = 0.0;
    m[(q, p)] = 0.0;
    m[(r, p)] = c * arp - s * arq;
    m[(p, r)] = m[(r, p)];
    m[(r, q)] = s * arp + c * arq;
    m[(q, r)] = m[(r, q)];
    for k in 0..3 {
        let (vkp, vkq) = (v[(k, p)], v[(k, q)]);
        v[(k, p)] = c * vkp - s * vkq;
        v[(k, q)] = s * vkp + c * vkq;
    }
    true
}

#[cfg(test)]
mod tests {
    use super::sym_eigen3;
    use nalgebra::{Matrix3, Rotation3, Vector3};

    fn check(a: &Matrix3<f64>, expected: Option<[f64; 3]>) {
        let (d, v) = sym_eigen3(a);
        let back = v * Matrix3::from_diagonal(&Vector3::from(d)) * v.transpose();
        let scale = a.norm();
        assert!(
            (back - a).norm() <= 1e-15 * scale * 10.0,
            "reconstruction {}",
            (back - a).norm()
        );
        assert!((v.transpose() * v - Matrix3::identity()).norm() <= 1e-15 * 10.0);
        if let Some(mut e) = expected {
            let mut d = d;
            d.sort_by(f64::total_cmp);
            e.sort_by(f64::total_cmp);
            for k in 0..3 {
                assert!(
                    (d[k] - e[k]).abs() <= 4e-16 * scale * 10.0,
                    "{d:?} vs {e:?}"
                );
            }
        }
    }

    #[test]
    fn jacobi_decomposes_generic_repeated_and_clustered_spectra() {
        let r = Rotation3::new(Vector3::new(0.3, -1.1, 0.7)).into_inner();
        for e in [
            [0.09, 1.0, 2.3],
            [0.64, 0.64, 1.69],
            [0.81, 0.81, 0.81],
            [0.64, 0.64 * (1.0 + 1e-9), 1.69],
            [1.0, 1.0 + 1e-14, 1.0 - 1e-14],
            [1e-6, 1.0, 1e3],
        ] {
            let a = r * Matrix3::from_diagonal(&Vector3::from(e)) * r.transpose();
            check(&a, Some(e));
        }
        check(&Matrix3::identity(), Some([1.0; 3]));
        check(
            &Matrix3::new(2.0, 1e-200, 0.0, 1e-200, 2.0, 0.0, 0.0, 0.0, 1.0),
            Some([2.0, 2.0, 1.0]),
        );
        let a = Matrix3::new(4.0, 1.0, -2.0, 1.0, 2.0, 0.5, -2.0, 0.5, 3.0);
        check(&a, None);
    }
}
