//! `seatlab-study`: the design-study engine of seatlab — designs of experiments,
//! sensitivity analysis, response surfaces, multi-objective optimisation (MOGA-II and
//! NSGA-II) and linear MCDM ranking — on any [`Evaluator`](evaluator::Evaluator): an
//! analytic test function, an external command that prints JSON, a fitted response
//! surface, later the seating simulation. It replaces modeFRONTIER in the workflow of the
//! seat-comfort thesis (DOE: Table 6; RSM: Tables 7–8; MOGA-II: Table 9; MCDM: Fig. 43).

pub mod bench;
pub mod bench_rsm;
pub mod config;
pub mod doe;
pub mod error;
pub mod evaluator;
pub mod functions;
pub mod mcdm;
mod optim;
pub mod optimize;
pub mod output;
pub mod rng;
pub mod rsm;
pub mod runner;
pub mod sensitivity;
pub mod variables;
pub mod workflow;

pub use error::{EvalError, Result, StudyError};
pub use variables::{Domain, Variable};
