//! Typed errors of the foam crate. Input errors name the file and line.

use std::path::PathBuf;

/// Everything that can go wrong while reading a test, fitting or building a card.
#[derive(Debug, thiserror::Error)]
pub enum FoamError {
    /// A malformed test file: which file, which (1-based) line, and what was expected.
    #[error("{file}:{line}: {msg}")]
    Input {
        file: PathBuf,
        line: usize,
        msg: String,
    },
    /// A request that the data cannot satisfy (e.g. cycle 4 of a 1-cycle test).
    #[error("{file}: {msg}")]
    Data { file: PathBuf, msg: String },
    /// Invalid parameters (specimen size, order, Poisson ratio, …).
    #[error("{0}")]
    Param(String),
    /// The fit did not produce a usable parameter set.
    #[error("fit of order N = {order} failed: {msg}")]
    Fit { order: usize, msg: String },
    #[error("I/O error on {file}: {source}")]
    Io {
        file: PathBuf,
        source: std::io::Error,
    },
    #[error("material law: {0}")]
    Law(String),
    /// The FE solve, the deck writer or a ccx result failed.
    #[error("virtual test: {0}")]
    Solve(String),
    #[error("plot: {0}")]
    Plot(String),
}
