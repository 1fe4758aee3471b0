//! Full factorial design: every combination of the levels of every variable
//! (Montgomery 2017, "Design and Analysis of Experiments", ch. 5).

use crate::error::{Result, StudyError};

/// Full factorial in the unit cube: level `i` of an `L`-level variable sits at `i/(L−1)`.
/// The first variable varies slowest. Refuses designs above 10^6 runs.
pub fn full_factorial(levels: &[usize]) -> Result<Vec<Vec<f64>>> {
    if let Some(l) = levels.iter().find(|&&l| l < 2) {
        return Err(StudyError::Doe(format!(
            "full factorial: {l} levels, expected at least 2"
        )));
    }
    let runs = levels
        .iter()
        .try_fold(1usize, |acc, &l| acc.checked_mul(l))
        .filter(|&r| r <= 1_000_000)
        .ok_or_else(|| {
            StudyError::Doe(format!(
                "full factorial with levels {levels:?} has over 10^6 runs; use a fractional factorial or a Latin hypercube"
            ))
        })?;
    let mut rows = Vec::with_capacity(runs);
    let mut idx = vec![0usize; levels.len()];
    for _ in 0..runs {
        rows.push(
            idx.iter()
                .zip(levels)
                .map(|(&i, &l)| i as f64 / (l - 1) as f64)
                .collect(),
        );
        for j in (0..levels.len()).rev() {
            idx[j] += 1;
            if idx[j] < levels[j] {
                break;
            }
            idx[j] = 0;
        }
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_and_uniqueness() {
        let d = full_factorial(&[2, 3, 4]).unwrap();
        assert_eq!(d.len(), 24);
        let mut keys: Vec<String> = d.iter().map(|r| format!("{r:?}")).collect();
        keys.sort();
        keys.dedup();
        assert_eq!(keys.len(), 24);
        assert!(full_factorial(&[1, 2]).is_err());
    }
}
