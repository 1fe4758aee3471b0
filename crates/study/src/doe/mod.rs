//! Designs of experiments. Every algorithm returns points in the unit cube `[0, 1]^k`,
//! which [`realize`] maps to variable values (see [`crate::variables`] for the map), so
//! that the same design serves continuous, integer and discrete variables. Designs are
//! reproducible from a seed.

mod factorial;
mod fractional;
mod lhs;
mod plackett_burman;
mod sobol;
mod table;

pub use factorial::full_factorial;
pub use fractional::{AliasStructure, FractionalFactorial, fractional_factorial};
pub use lhs::{LhsQuality, centred_l2_discrepancy, latin_hypercube, max_abs_correlation};
pub use plackett_burman::{hadamard, plackett_burman};
pub use sobol::{SOBOL_MAX_DIM, sobol};
pub use table::read_design_table;

use crate::rng::Rng;
use crate::variables::Variable;

/// Monte Carlo design: `runs` independent uniform points in `[0, 1]^k`.
pub fn monte_carlo(runs: usize, k: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = Rng::new(seed);
    (0..runs)
        .map(|_| (0..k).map(|_| rng.uniform()).collect())
        .collect()
}

/// Maps unit-cube points to variable values, one column per variable.
pub fn realize(vars: &[Variable], unit: &[Vec<f64>]) -> Vec<Vec<f64>> {
    unit.iter()
        .map(|row| vars.iter().zip(row).map(|(v, &u)| v.from_unit(u)).collect())
        .collect()
}
