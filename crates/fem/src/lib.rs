//! `seatlab-fem`: the nonlinear static finite-element solver of seatlab (the role of
//! Abaqus/Standard `*STATIC` in the seat-comfort workflow).
//!
//! It solves a [`seatlab_model::Model`] step by step: total-Lagrangian finite-strain solid
//! elements (Hex8, Hex8FBar, Tet4, Tet10, Tet10M) with the laws of `seatlab-materials`,
//! follower pressure, gravity, nodal forces and prescribed displacements with amplitudes,
//! Newton–Raphson with line search and automatic incrementation, and a sparse direct solver
//! (METIS nested dissection + faer supernodal Cholesky, LBLᵀ/LU fallbacks). External terms
//! (contact, rigid bodies, couplings, springs) enter through [`Contribution`].
//!
//! ```no_run
//! # fn demo(model: &seatlab_model::Model) -> Result<(), seatlab_fem::SolveError> {
//! let mut frames = seatlab_fem::Recorder::default();
//! let info = seatlab_fem::solve(model, &seatlab_fem::SolverParams::default(), &mut frames)?;
//! println!("{} increments, {} iterations", frames.frames.len(), info.iterations());
//! # Ok(()) }
//! ```
//!
//! Layers, from the point up: [`element`] kernels → `system` (parallel assembly over coloured
//! patches of elements, [`sparse`]) → [`linsolve`] (sparse direct factor, GMRES for an
//! unsymmetric tangent) → `newton` (one increment) → `driver`
//! (steps, automatic incrementation; `loads` holds the step semantics, `moments` the
//! application of concentrated moments on rotations a contribution parametrises).

pub mod bench;
pub mod contribution;
pub mod dofs;
mod driver;
pub mod element;
pub mod error;
pub mod linsolve;
mod loads;
mod moments;
mod newton;
pub mod output;
pub mod params;
pub mod sparse;
mod system;

pub use contribution::{Contribution, ContributionError, Sink, State, Update, Verdict};
pub use dofs::DofMap;
pub use driver::{solve, solve_with};
pub use error::{ElementError, SolveError};
pub use output::{ElementResult, Frame, FrameRecord, Observer, Recorder};
pub use params::{
    IncrementRecord, IterationRecord, PressureStiffness, SolveInfo, SolverParams, Timings,
};
