//! Typed errors of the study engine. Input errors name the file, the line (where the
//! parser knows it) and what was expected.

use std::path::PathBuf;

/// Everything that can go wrong in a design study.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// A study file, design table or results file could not be read or parsed.
    #[error("{file}: {message}")]
    Input { file: PathBuf, message: String },
    /// A study definition that parses but makes no sense (unknown variable, empty range, ...).
    #[error("invalid study: {0}")]
    Invalid(String),
    /// A design of experiments that cannot be built as asked.
    #[error("design of experiments: {0}")]
    Doe(String),
    /// A response surface that cannot be fitted (too few points, singular system, ...).
    #[error("response surface: {0}")]
    Fit(String),
    /// Writing an output file or plot failed.
    #[error("writing {file}: {message}")]
    Output { file: PathBuf, message: String },
    /// An I/O error with the path it concerns.
    #[error("{file}: {source}")]
    Io {
        file: PathBuf,
        #[source]
        source: std::io::Error,
    },
}

impl StudyError {
    /// An [`StudyError::Io`] for `file`.
    pub fn io(file: impl Into<PathBuf>, source: std::io::Error) -> Self {
        StudyError::Io {
            file: file.into(),
            source,
        }
    }
    /// An [`StudyError::Input`] for `file`.
    pub fn input(file: impl Into<PathBuf>, message: impl Into<String>) -> Self {
        StudyError::Input {
            file: file.into(),
            message: message.into(),
        }
    }
}

/// Why one evaluation of a design failed. A failed evaluation is recorded and the study
/// goes on; it never aborts a study.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EvalError {
    /// The external command could not be started, crashed or exited non-zero.
    #[error("evaluator command failed: {0}")]
    Command(String),
    /// The evaluator answered, but not with the outputs expected.
    #[error("evaluator output unusable: {0}")]
    Output(String),
    /// The evaluator ran longer than its time limit.
    #[error("evaluator timed out after {0} s")]
    Timeout(f64),
    /// The design lies outside the domain of the function (e.g. a surrogate asked for an
    /// output it was not fitted for).
    #[error("{0}")]
    Domain(String),
}

/// Result alias for the study engine.
pub type Result<T> = std::result::Result<T, StudyError>;
