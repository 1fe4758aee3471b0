//! Errors of building contact, rigid-body, coupling and spring terms from a model: each
//! names the keyword and the deck line it came from.

/// A model whose interactions cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ContactError {
    #[error("{keyword} (line {line}): {what} '{name}' is not defined")]
    Undefined {
        keyword: &'static str,
        line: usize,
        what: &'static str,
        name: String,
    },
    #[error("{keyword} (line {line}): {what} '{name}' is empty")]
    Empty {
        keyword: &'static str,
        line: usize,
        what: &'static str,
        name: String,
    },
    #[error("{keyword} (line {line}): {message}")]
    Invalid {
        keyword: &'static str,
        line: usize,
        message: String,
    },
    #[error(
        "*CONTACT PAIR (line {line}): slave surface {slave} penetrates master {master} by {depth:.4e} at node {node} \
         (tolerance {tol:.4e}); fix the geometry or give ADJUST="
    )]
    InitialPenetration {
        line: usize,
        slave: String,
        master: String,
        node: i64,
        depth: f64,
        tol: f64,
    },
}
