//! Typed errors of the material layer.

/// What can go wrong when a law is built or evaluated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MaterialError {
    /// det F ≤ 0 (or not finite): the element is inverted; the solver should cut back.
    #[error("non-positive volume ratio J = det F = {j:e} (inverted element)")]
    NonPositiveJacobian { j: f64 },
    /// A parameter outside its admissible range.
    #[error("{law}: parameter {param} = {value} is not admissible (expected {expected})")]
    InvalidParameter {
        law: &'static str,
        param: String,
        value: f64,
        expected: &'static str,
    },
    /// Wrong number of terms or of parameters.
    #[error("{law}: {what}")]
    TermCount { law: &'static str, what: String },
    /// The stress came out non-finite (overflow of λ^α at extreme stretches).
    #[error("non-finite stress at principal stretches {stretches:?}")]
    NonFinite { stretches: [f64; 3] },
    /// A homogeneous-deformation solve (zero lateral stress) did not converge.
    #[error(
        "{mode}: lateral stretch did not converge at stretch {stretch} (last residual {residual:e})"
    )]
    NoConvergence {
        mode: &'static str,
        stretch: f64,
        residual: f64,
    },
    /// A stretch that is not strictly positive and finite.
    #[error("stretch {value} is not admissible (expected a finite value > 0)")]
    InvalidStretch { value: f64 },
}
