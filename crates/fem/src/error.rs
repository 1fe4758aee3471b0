//! Typed errors of the solver.

use crate::contribution::ContributionError;

/// Why an element could not be evaluated (the Newton loop cuts back on these).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ElementError {
    /// J = det F ≤ 0 at an integration point.
    #[error("element {label} is inverted (J = {j:e} at integration point {point})")]
    Inverted { label: i64, point: usize, j: f64 },
    /// The reference geometry itself is degenerate or inside out.
    #[error("element {label} has a non-positive reference Jacobian ({j:e}): check node order")]
    BadGeometry { label: i64, j: f64 },
    /// The material law failed (e.g. non-finite stress).
    #[error("element {label}: material: {message}")]
    Material { label: i64, message: String },
}

/// An analysis that could not be completed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SolveError {
    /// The model is not self-consistent or asks for something unsupported.
    #[error("invalid model: {0}")]
    Model(String),
    /// An increment could not be completed even at the minimum increment size (or after the
    /// allowed cut-backs); `cause` is the last failure (e.g. the inverted element). `step` is
    /// the 1-based step number as in the deck, `increment` 1-based within the step.
    #[error(
        "step {step} ('{step_name}'), increment {increment}: no convergence at step time {step_time:.6} with dt = {dt:e}: {cause}"
    )]
    NoConvergence {
        step: usize,
        step_name: String,
        increment: usize,
        step_time: f64,
        dt: f64,
        cause: String,
        /// The element that inverted last, if that was the cause.
        element: Option<i64>,
    },
    /// More increments than `INC=` allows.
    #[error("step {step} ('{step_name}'): more than {max} increments needed (INC=)")]
    TooManyIncrements {
        step: usize,
        step_name: String,
        max: usize,
    },
    /// A contribution failed in a way a smaller increment cannot cure.
    #[error("step {step}, increment {increment}: {source}")]
    Contribution {
        step: usize,
        increment: usize,
        source: ContributionError,
    },
    /// The sparse factorisation or ordering failed outright (e.g. out of memory).
    #[error("linear solver: {0}")]
    Linear(String),
    /// The observer asked to stop.
    #[error("stopped by the observer: {0}")]
    Stopped(String),
}
