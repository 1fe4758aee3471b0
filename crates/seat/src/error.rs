//! Errors of the seat builder: bad input (file, line, field, limit) and refused designs.

/// What can go wrong when reading a seat or building its mesh.
#[derive(Debug, thiserror::Error)]
pub enum SeatError {
    /// The TOML text is malformed or has a wrong field or type.
    #[error("{file}:{line}: {message}")]
    Toml {
        file: String,
        line: usize,
        message: String,
    },
    /// A design variable outside its admissible range.
    #[error("{field} = {value}: {why} (limit: {limit})")]
    Limit {
        field: String,
        value: f64,
        why: String,
        limit: String,
    },
    /// An error located in an input file.
    #[error("{file}:{line}: {inner}")]
    At {
        file: String,
        line: usize,
        inner: Box<SeatError>,
    },
    #[error("region {region}: foam '{name}' is not defined (add a [materials.{name}] card)")]
    UnknownFoam { region: String, name: String },
    #[error("material '{name}': {why}")]
    Material { name: String, why: String },
    /// The mesh of a design fails the quality bound.
    #[error(
        "the design would distort the mesh: min scaled Jacobian {min_sj:.3} at element {element} \
         is below {bound}{culprit}"
    )]
    Distorted {
        min_sj: f64,
        bound: f64,
        element: i64,
        /// ", caused by …" when one variable is to blame, else empty.
        culprit: String,
    },
    #[error("{file}: {why}")]
    UserMesh { file: String, why: String },
    #[error("{path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
}
