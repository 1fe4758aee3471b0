//! Response surfaces (meta-models): approximations of one output over the design space,
//! fitted to DOE results, then used by the optimiser instead of the true evaluator (the
//! thesis' Tables 7–8). Techniques: polynomial least squares by SVD, Kriging with a
//! constant or quadratic trend and fitted anisotropic kernel, and a feed-forward neural
//! network. [`cv`] estimates accuracy by k-fold cross-validation and picks the best
//! technique per output.

pub mod cv;
mod kriging;
mod nn;
mod poly;

pub use kriging::{Kriging, Trend};
pub use nn::NeuralNet;
pub use poly::Polynomial;

use serde::{Deserialize, Serialize};

use crate::error::{EvalError, Result, StudyError};
use crate::evaluator::Evaluator;

/// A fitted response surface of one output.
pub trait Surrogate: Send + Sync {
    /// Predicted output at `x` (variable values, in design order).
    fn predict(&self, x: &[f64]) -> f64;
}

/// A response-surface technique and its settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Technique {
    /// Polynomial of total degree 1–3 with all interaction terms, by SVD least squares.
    Polynomial { degree: usize },
    /// Kriging with the given trend.
    Kriging { trend: Trend },
    /// One-hidden-layer tanh network with `hidden` neurons (an ensemble of 5).
    NeuralNet { hidden: usize },
}

impl Technique {
    /// Short label for tables and plots.
    pub fn label(&self) -> String {
        match self {
            Technique::Polynomial { degree } => format!("polynomial-{degree}"),
            Technique::Kriging { trend } => format!("kriging-{}", trend.label()),
            Technique::NeuralNet { hidden } => format!("neural-net-{hidden}"),
        }
    }

    /// The default candidate set: quadratic polynomial, Kriging with constant and with
    /// quadratic trend, neural network.
    pub fn defaults() -> Vec<Technique> {
        vec![
            Technique::Polynomial { degree: 2 },
            Technique::Kriging {
                trend: Trend::Constant,
            },
            Technique::Kriging {
                trend: Trend::Quadratic,
            },
            Technique::NeuralNet { hidden: 8 },
        ]
    }
}

/// Fits `technique` to the points `x` (rows) and values `y`; `seed` drives any
/// randomness (network initialisation).
pub fn fit(
    technique: &Technique,
    x: &[Vec<f64>],
    y: &[f64],
    seed: u64,
) -> Result<Box<dyn Surrogate>> {
    if x.is_empty() || x.len() != y.len() {
        return Err(StudyError::Fit(format!(
            "{} points and {} values",
            x.len(),
            y.len()
        )));
    }
    if y.iter().any(|v| !v.is_finite()) {
        return Err(StudyError::Fit("non-finite output value".into()));
    }
    Ok(match technique {
        Technique::Polynomial { degree } => Box::new(Polynomial::fit(x, y, *degree)?),
        Technique::Kriging { trend } => Box::new(Kriging::fit(x, y, *trend)?),
        Technique::NeuralNet { hidden } => Box::new(NeuralNet::fit(x, y, *hidden, seed)?),
    })
}

/// Affine map of each input from the box of the training data to `[0, 1]`.
#[derive(Clone, Debug)]
pub(crate) struct Scaler {
    lo: Vec<f64>,
    span: Vec<f64>,
}

impl Scaler {
    pub(crate) fn new(x: &[Vec<f64>]) -> Self {
        let d = x[0].len();
        let lo: Vec<f64> = (0..d)
            .map(|j| x.iter().map(|r| r[j]).fold(f64::INFINITY, f64::min))
            .collect();
        let span = (0..d)
            .map(|j| {
                let hi = x.iter().map(|r| r[j]).fold(f64::NEG_INFINITY, f64::max);
                if hi > lo[j] { hi - lo[j] } else { 1.0 }
            })
            .collect();
        Scaler { lo, span }
    }

    pub(crate) fn apply(&self, x: &[f64]) -> Vec<f64> {
        x.iter()
            .zip(&self.lo)
            .zip(&self.span)
            .map(|((v, l), s)| (v - l) / s)
            .collect()
    }
}

/// One surrogate per output, usable as an [`Evaluator`] by the optimiser.
pub struct SurrogateSet {
    pub names: Vec<String>,
    pub models: Vec<Box<dyn Surrogate>>,
}

impl Evaluator for SurrogateSet {
    fn output_names(&self) -> Vec<String> {
        self.names.clone()
    }

    fn evaluate(&self, x: &[f64]) -> std::result::Result<Vec<f64>, EvalError> {
        let y: Vec<f64> = self.models.iter().map(|m| m.predict(x)).collect();
        if y.iter().all(|v| v.is_finite()) {
            Ok(y)
        } else {
            Err(EvalError::Domain(format!(
                "surrogate prediction not finite at {x:?}"
            )))
        }
    }
}
