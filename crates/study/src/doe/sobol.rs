//! Sobol' low-discrepancy sequence (Sobol' 1967), unscrambled, generated in Gray-code
//! order (Antonov & Saleev 1979) from the direction numbers of Joe & Kuo (2008, "Constructing
//! Sobol sequences with better two-dimensional projections", SIAM J. Sci. Comput. 30;
//! file new-joe-kuo-6.21201) for the first 40 dimensions, 32-bit precision. The first
//! point is the origin, as in scipy.stats.qmc.Sobol(scramble=False).

use crate::error::{Result, StudyError};

/// Largest dimension supported.
pub const SOBOL_MAX_DIM: usize = 40;

/// Primitive polynomial (with its leading and trailing 1 bits) and initial direction
/// integers `m_1..m_s` of dimensions 2..=40 (Joe & Kuo 2008).
const DIRECTIONS: &[(u32, &[u32])] = &[
    (3, &[1]),
    (7, &[1, 3]),
    (11, &[1, 3, 1]),
    (13, &[1, 1, 1]),
    (19, &[1, 1, 3, 3]),
    (25, &[1, 3, 5, 13]),
    (37, &[1, 1, 5, 5, 17]),
    (41, &[1, 1, 5, 5, 5]),
    (47, &[1, 1, 7, 11, 19]),
    (55, &[1, 1, 5, 1, 1]),
    (59, &[1, 1, 1, 3, 11]),
    (61, &[1, 3, 5, 5, 31]),
    (67, &[1, 3, 3, 9, 7, 49]),
    (91, &[1, 1, 1, 15, 21, 21]),
    (97, &[1, 3, 1, 13, 27, 49]),
    (103, &[1, 1, 1, 15, 7, 5]),
    (109, &[1, 3, 1, 15, 13, 25]),
    (115, &[1, 1, 5, 5, 19, 61]),
    (131, &[1, 3, 7, 11, 23, 15, 103]),
    (137, &[1, 3, 7, 13, 13, 15, 69]),
    (143, &[1, 1, 3, 13, 7, 35, 63]),
    (145, &[1, 3, 5, 9, 1, 25, 53]),
    (157, &[1, 3, 1, 13, 9, 35, 107]),
    (167, &[1, 3, 1, 5, 27, 61, 31]),
    (171, &[1, 1, 5, 11, 19, 41, 61]),
    (185, &[1, 3, 5, 3, 3, 13, 69]),
    (191, &[1, 1, 7, 13, 1, 19, 1]),
    (193, &[1, 3, 7, 5, 13, 19, 59]),
    (203, &[1, 1, 3, 9, 25, 29, 41]),
    (211, &[1, 3, 5, 13, 23, 1, 55]),
    (213, &[1, 3, 7, 3, 13, 59, 17]),
    (229, &[1, 3, 1, 3, 5, 53, 69]),
    (239, &[1, 1, 5, 5, 23, 33, 13]),
    (241, &[1, 1, 7, 7, 1, 61, 123]),
    (247, &[1, 1, 7, 9, 13, 61, 49]),
    (253, &[1, 3, 3, 5, 3, 55, 33]),
    (285, &[1, 3, 1, 15, 31, 13, 49, 245]),
    (299, &[1, 3, 5, 15, 31, 59, 63, 97]),
    (301, &[1, 3, 1, 11, 11, 11, 77, 249]),
];

/// Direction numbers `v_i = m_i · 2^(32−i)`, `i = 1..=32`, of dimension `j` (0-based),
/// by the recurrence of Bratley & Fox (1988, ACM TOMS 14, eq. 2):
/// `m_i = 2a_1 m_(i−1) ⊕ 4a_2 m_(i−2) ⊕ … ⊕ 2^(s−1) a_(s−1) m_(i−s+1) ⊕ 2^s m_(i−s) ⊕ m_(i−s)`.
fn directions(j: usize) -> [u32; 32] {
    let mut v = [0u32; 32];
    if j == 0 {
        for (i, vi) in v.iter_mut().enumerate() {
            *vi = 1 << (31 - i);
        }
        return v;
    }
    let (poly, init) = DIRECTIONS[j - 1];
    let s = init.len();
    let a = (poly >> 1) & ((1 << (s - 1)) - 1);
    let mut m = [0u64; 32];
    for i in 0..32 {
        m[i] = if i < s {
            init[i] as u64
        } else {
            let mut mi = m[i - s] ^ (m[i - s] << s);
            for k in 1..s {
                if (a >> (s - 1 - k)) & 1 == 1 {
                    mi ^= m[i - k] << k;
                }
            }
            mi
        };
        v[i] = (m[i] << (31 - i)) as u32;
    }
    v
}

/// The first `n` points of the `d`-dimensional Sobol' sequence in `[0, 1)^d`, after
/// skipping `skip` points.
pub fn sobol(n: usize, d: usize, skip: usize) -> Result<Vec<Vec<f64>>> {
    if d == 0 || d > SOBOL_MAX_DIM {
        return Err(StudyError::Doe(format!(
            "Sobol sequence for {d} variables: supported are 1 to {SOBOL_MAX_DIM}"
        )));
    }
    if (n + skip) as u64 > 1 << 32 {
        return Err(StudyError::Doe(
            "Sobol sequence longer than 2^32 points".into(),
        ));
    }
    let v: Vec<[u32; 32]> = (0..d).map(directions).collect();
    let mut x = vec![0u32; d];
    let mut out = Vec::with_capacity(n);
    for k in 0..n + skip {
        if k > 0 {
            let c = k.trailing_zeros() as usize;
            for (xj, vj) in x.iter_mut().zip(&v) {
                *xj ^= vj[c];
            }
        }
        if k >= skip {
            out.push(x.iter().map(|&xi| xi as f64 / 4_294_967_296.0).collect());
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_scipy_unscrambled_sobol() {
        // scipy 1.17 `qmc.Sobol(d=40, scramble=False).random(16)[i, j]`.
        let reference = [
            (1, 0, 0.5),
            (1, 7, 0.5),
            (1, 19, 0.5),
            (1, 39, 0.5),
            (5, 0, 0.875),
            (5, 7, 0.375),
            (5, 19, 0.625),
            (5, 39, 0.375),
            (11, 0, 0.4375),
            (11, 7, 0.6875),
            (11, 19, 0.5625),
            (11, 39, 0.3125),
            (15, 0, 0.0625),
            (15, 7, 0.3125),
            (15, 19, 0.6875),
            (15, 39, 0.6875),
        ];
        let x = sobol(16, 40, 0).unwrap();
        for (i, j, v) in reference {
            assert_eq!(x[i][j], v, "point {i} dim {j}");
        }
        assert!(sobol(4, 41, 0).is_err());
    }
}
