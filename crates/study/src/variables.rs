//! Design variables: continuous ranges, integers and ordered discrete sets (e.g. foam IDs
//! 1..12), each with the levels a DOE or the MOGA-II encoding uses.
//!
//! Every design algorithm works in the unit cube; [`Variable::from_unit`] maps a unit
//! coordinate `u ∈ [0, 1]` to a value. For a variable with `m` admissible values the map is
//! `index = min(⌊u·m⌋, m − 1)`, which gives equal-probability bins for Latin hypercubes and
//! random designs and hits level `i` exactly at `u = i/(m − 1)` for factorial designs.

use serde::{Deserialize, Serialize};

use crate::error::{Result, StudyError};

/// What values a variable may take.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Domain {
    /// Any real in `[lower, upper]`; `levels` (≥ 2) discretises it where a design or the
    /// MOGA-II encoding needs levels (`None`: 2^16 levels in MOGA-II, 2 in factorials).
    Continuous {
        lower: f64,
        upper: f64,
        levels: Option<usize>,
    },
    /// Every integer in `[lower, upper]`.
    Integer { lower: i64, upper: i64 },
    /// An ordered set of values (ascending), e.g. foam IDs ordered by stiffness.
    Discrete { values: Vec<f64> },
}

/// A named design variable.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Variable {
    pub name: String,
    pub domain: Domain,
}

/// Levels used for a continuous variable that states none, in the MOGA-II binary encoding.
pub const DEFAULT_CONTINUOUS_LEVELS: usize = 1 << 16;

impl Variable {
    /// A continuous variable on `[lower, upper]`.
    pub fn continuous(name: &str, lower: f64, upper: f64) -> Self {
        Variable {
            name: name.to_string(),
            domain: Domain::Continuous {
                lower,
                upper,
                levels: None,
            },
        }
    }

    /// Checks the range is non-empty and finite, the levels ≥ 2, the set ascending.
    pub fn validate(&self) -> Result<()> {
        let bad = |m: String| {
            Err(StudyError::Invalid(format!(
                "variable '{}': {m}",
                self.name
            )))
        };
        match &self.domain {
            Domain::Continuous {
                lower,
                upper,
                levels,
            } => {
                if !(lower.is_finite() && upper.is_finite()) || lower >= upper {
                    return bad(format!(
                        "empty or non-finite range [{lower}, {upper}] (expected lower < upper)"
                    ));
                }
                if let Some(l) = levels
                    && *l < 2
                {
                    return bad(format!("levels = {l}, expected at least 2"));
                }
            }
            Domain::Integer { lower, upper } => {
                if lower >= upper {
                    return bad(format!(
                        "empty integer range [{lower}, {upper}] (expected lower < upper)"
                    ));
                }
            }
            Domain::Discrete { values } => {
                if values.len() < 2 {
                    return bad("a discrete set needs at least 2 values".into());
                }
                if values.iter().any(|v| !v.is_finite()) || values.windows(2).any(|w| w[0] >= w[1])
                {
                    return bad("discrete values must be finite and strictly ascending".into());
                }
            }
        }
        Ok(())
    }

    /// `(lower, upper)` bounds of the variable.
    pub fn bounds(&self) -> (f64, f64) {
        match &self.domain {
            Domain::Continuous { lower, upper, .. } => (*lower, *upper),
            Domain::Integer { lower, upper } => (*lower as f64, *upper as f64),
            Domain::Discrete { values } => (values[0], values[values.len() - 1]),
        }
    }

    /// Number of admissible values: `None` for a continuous variable without levels.
    pub fn count(&self) -> Option<usize> {
        match &self.domain {
            Domain::Continuous { levels, .. } => *levels,
            Domain::Integer { lower, upper } => Some((upper - lower + 1) as usize),
            Domain::Discrete { values } => Some(values.len()),
        }
    }

    /// Levels for the MOGA-II encoding and full factorials: the admissible count, or
    /// [`DEFAULT_CONTINUOUS_LEVELS`] for a continuous variable without levels.
    pub fn encoding_levels(&self) -> usize {
        self.count().unwrap_or(DEFAULT_CONTINUOUS_LEVELS)
    }

    /// Value of admissible index `i` of `m = count()` (continuous with levels: evenly spaced).
    fn indexed(&self, i: usize, m: usize) -> f64 {
        match &self.domain {
            Domain::Continuous { lower, upper, .. } => {
                lower + (upper - lower) * i as f64 / (m - 1) as f64
            }
            Domain::Integer { lower, .. } => (*lower + i as i64) as f64,
            Domain::Discrete { values } => values[i],
        }
    }

    /// Maps `u ∈ [0, 1]` to a value (see the module doc for the index rule).
    pub fn from_unit(&self, u: f64) -> f64 {
        let u = u.clamp(0.0, 1.0);
        match (&self.domain, self.count()) {
            (Domain::Continuous { lower, upper, .. }, None) => lower + u * (upper - lower),
            (_, Some(m)) => {
                // A factorial level i/(m−1) maps to index i exactly; guard round-off.
                let i = ((u * m as f64 + 1e-9).floor() as usize).min(m - 1);
                self.indexed(i, m)
            }
            (_, None) => unreachable!("only continuous variables have no count"),
        }
    }

    /// Value of level `i` of an `n`-level grid over the variable (factorial designs):
    /// `from_unit(i/(n−1))`.
    pub fn level(&self, i: usize, n: usize) -> f64 {
        self.from_unit(i as f64 / (n - 1) as f64)
    }

    /// Nearest admissible value to `x` (clamped to the bounds).
    pub fn snap(&self, x: f64) -> f64 {
        let (lo, hi) = self.bounds();
        let x = x.clamp(lo, hi);
        match self.count() {
            None => x,
            Some(m) => {
                let mut best = self.indexed(0, m);
                for i in 1..m {
                    let v = self.indexed(i, m);
                    if (v - x).abs() < (best - x).abs() {
                        best = v;
                    }
                }
                best
            }
        }
    }

    /// Index of the admissible value nearest `x` among `m` levels (`m` = encoding levels).
    pub fn index_of(&self, x: f64, m: usize) -> usize {
        let (lo, hi) = self.bounds();
        match &self.domain {
            Domain::Discrete { values } => {
                let mut best = 0;
                for (i, v) in values.iter().enumerate() {
                    if (v - x).abs() < (values[best] - x).abs() {
                        best = i;
                    }
                }
                best
            }
            _ => (((x - lo) / (hi - lo)).clamp(0.0, 1.0) * (m - 1) as f64).round() as usize,
        }
    }

    /// Value of index `i` of `m` encoding levels (inverse of [`Variable::index_of`]).
    pub fn value_of(&self, i: usize, m: usize) -> f64 {
        match &self.domain {
            Domain::Continuous { lower, upper, .. } => {
                lower + (upper - lower) * i as f64 / (m - 1) as f64
            }
            _ => self.indexed(i.min(m - 1), m),
        }
    }
}

/// Checks every variable and that names are unique and non-empty.
pub fn validate_all(vars: &[Variable]) -> Result<()> {
    if vars.is_empty() {
        return Err(StudyError::Invalid("no design variables".into()));
    }
    for (i, v) in vars.iter().enumerate() {
        if v.name.trim().is_empty() {
            return Err(StudyError::Invalid(format!(
                "variable #{} has no name",
                i + 1
            )));
        }
        if vars[..i].iter().any(|w| w.name == v.name) {
            return Err(StudyError::Invalid(format!(
                "variable '{}' is defined twice",
                v.name
            )));
        }
        v.validate()?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_map_hits_levels_and_bins() {
        let foam = Variable {
            name: "foam".into(),
            domain: Domain::Integer {
                lower: 1,
                upper: 12,
            },
        };
        // Factorial levels i/(m−1) hit each ID exactly.
        for i in 0..12 {
            assert_eq!(foam.level(i, 12), (i + 1) as f64);
        }
        // Two-level factorial: the extremes.
        assert_eq!(foam.level(0, 2), 1.0);
        assert_eq!(foam.level(1, 2), 12.0);
        // Equal-probability bins for a 12-point Latin hypercube: (i+0.5)/12 → ID i+1.
        for i in 0..12 {
            assert_eq!(foam.from_unit((i as f64 + 0.5) / 12.0), (i + 1) as f64);
        }
        assert_eq!(foam.snap(4.4), 4.0);
        let x = Variable::continuous("x", -1.0, 3.0);
        assert_eq!(x.from_unit(0.25), 0.0);
        assert!(Variable::continuous("e", 1.0, 1.0).validate().is_err());
    }
}
