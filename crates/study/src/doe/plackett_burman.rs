//! Plackett–Burman screening designs (Plackett & Burman 1946, Biometrika 33): `N` runs
//! (a multiple of 4) for up to `N − 1` two-level factors, with orthogonal balanced
//! columns. Built from a normalised Hadamard matrix `H` (`H Hᵀ = N I`) by dropping its
//! all-ones first column. Hadamard matrices here come from Sylvester's doubling
//! `[[H, H], [H, −H]]` and Paley's constructions I (`N − 1` a prime ≡ 3 mod 4) and II
//! (`N/2 − 1` a prime ≡ 1 mod 4) (Paley 1933, J. Math. Phys. 12), which together cover
//! every multiple of 4 up to 100 except 52, 92 and 100.

use crate::error::{Result, StudyError};

fn is_prime(n: usize) -> bool {
    n >= 2
        && (2..)
            .take_while(|d| d * d <= n)
            .all(|d| !n.is_multiple_of(d))
}

/// A Hadamard matrix of order `n` (±1), normalised so its first row and column are +1, or
/// `None` if neither construction reaches `n`.
pub fn hadamard(n: usize) -> Option<Vec<Vec<i8>>> {
    if n == 1 {
        return Some(vec![vec![1]]);
    }
    if n == 2 {
        return Some(vec![vec![1, 1], vec![1, -1]]);
    }
    if !n.is_multiple_of(4) {
        return None;
    }
    let q = n - 1;
    if is_prime(q) && q % 4 == 3 {
        // Paley I: Q_ij = χ(j − i) (quadratic character mod q); H = [[1, 1ᵀ], [−1, Q + I]]
        // is skew-Hadamard; normalising the first column gives the usual form.
        let mut residue = vec![false; q];
        for x in 1..q {
            residue[x * x % q] = true;
        }
        let chi = |a: usize| -> i8 {
            if a == 0 {
                0
            } else if residue[a] {
                1
            } else {
                -1
            }
        };
        let mut h = vec![vec![1i8; n]; n];
        for i in 0..q {
            h[i + 1][0] = -1;
            for j in 0..q {
                h[i + 1][j + 1] = if i == j { 1 } else { chi((j + q - i) % q) };
            }
        }
        normalise(&mut h);
        return Some(h);
    }
    let q2 = n / 2 - 1;
    if is_prime(q2) && q2 % 4 == 1 {
        return Some(paley_ii(q2));
    }
    let half = hadamard(n / 2)?;
    let m = n / 2;
    let mut h = vec![vec![0i8; n]; n];
    for i in 0..m {
        for j in 0..m {
            h[i][j] = half[i][j];
            h[i][j + m] = half[i][j];
            h[i + m][j] = half[i][j];
            h[i + m][j + m] = -half[i][j];
        }
    }
    Some(h)
}

/// Paley II: with the symmetric conference matrix `C = [[0, 1ᵀ], [1, Q]]` of order
/// `q + 1`, `H = C ⊗ [[1, 1], [1, −1]] + I ⊗ [[1, −1], [−1, −1]]` has order `2(q + 1)`;
/// rows and columns are then normalised to start with +1.
fn paley_ii(q: usize) -> Vec<Vec<i8>> {
    let mut residue = vec![false; q];
    for x in 1..q {
        residue[x * x % q] = true;
    }
    let m = q + 1;
    let c = |i: usize, j: usize| -> i8 {
        match (i, j) {
            (0, 0) => 0,
            (0, _) | (_, 0) => 1,
            _ if i == j => 0,
            _ => {
                if residue[(j + q - i) % q] {
                    1
                } else {
                    -1
                }
            }
        }
    };
    let n = 2 * m;
    let mut h = vec![vec![0i8; n]; n];
    for i in 0..m {
        for j in 0..m {
            let (a, b) = if i == j {
                ([1i8, -1], [-1i8, -1])
            } else {
                let v = c(i, j);
                ([v, v], [v, -v])
            };
            h[2 * i][2 * j] = a[0];
            h[2 * i][2 * j + 1] = a[1];
            h[2 * i + 1][2 * j] = b[0];
            h[2 * i + 1][2 * j + 1] = b[1];
        }
    }
    normalise(&mut h);
    h
}

/// Negates columns, then rows, so that the first row and column are +1.
fn normalise(h: &mut [Vec<i8>]) {
    let n = h.len();
    for j in 0..n {
        if h[0][j] < 0 {
            h.iter_mut().for_each(|r| r[j] = -r[j]);
        }
    }
    for row in h.iter_mut() {
        if row[0] < 0 {
            row.iter_mut().for_each(|v| *v = -*v);
        }
    }
}

/// A Plackett–Burman design for `k` factors in ±1 coding, with the smallest run count
/// `N > k` (a multiple of 4) that the constructions reach.
pub fn plackett_burman(k: usize) -> Result<Vec<Vec<i8>>> {
    if k == 0 {
        return Err(StudyError::Doe(
            "Plackett–Burman needs at least one factor".into(),
        ));
    }
    let mut n = (k / 4 + 1) * 4;
    while n <= 4 * (k + 64) {
        if let Some(h) = hadamard(n) {
            return Ok(h.into_iter().map(|row| row[1..=k].to_vec()).collect());
        }
        n += 4;
    }
    Err(StudyError::Doe(format!(
        "no Plackett–Burman design constructed for {k} factors"
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hadamard_orders_are_orthogonal() {
        for n in [4, 8, 12, 16, 20, 24, 28, 36, 44, 48, 76] {
            let h = hadamard(n).unwrap_or_else(|| panic!("order {n}"));
            for i in 0..n {
                assert_eq!(h[i][0], 1);
                for j in 0..n {
                    let dot: i32 = (0..n).map(|c| (h[i][c] * h[j][c]) as i32).sum();
                    assert_eq!(dot, if i == j { n as i32 } else { 0 }, "n={n}");
                }
            }
        }
        assert!(hadamard(92).is_none() && hadamard(10).is_none());
    }

    #[test]
    fn pb_11_factors_in_12_runs_balanced_orthogonal() {
        let d = plackett_burman(11).unwrap();
        assert_eq!(d.len(), 12);
        for a in 0..11 {
            assert_eq!(d.iter().map(|r| r[a] as i32).sum::<i32>(), 0);
            for b in a + 1..11 {
                assert_eq!(d.iter().map(|r| (r[a] * r[b]) as i32).sum::<i32>(), 0);
            }
        }
        assert_eq!(plackett_burman(12).unwrap().len(), 16);
    }
}
