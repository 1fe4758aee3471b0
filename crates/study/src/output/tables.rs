//! CSV tables: design tables, results, correlation matrices, accuracy tables, Pareto sets
//! and rankings. Numbers are written with Rust's shortest round-trip formatting, so a
//! table read back gives the same `f64`s.

use std::path::Path;

use crate::error::{Result, StudyError};

/// Writes a CSV file with a header row and string cells.
pub fn write_csv(path: &Path, header: &[String], rows: &[Vec<String>]) -> Result<()> {
    let err = |e: csv::Error| StudyError::Output {
        file: path.to_path_buf(),
        message: e.to_string(),
    };
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| StudyError::io(dir, e))?;
    }
    let mut w = csv::Writer::from_path(path).map_err(err)?;
    w.write_record(header).map_err(err)?;
    for r in rows {
        w.write_record(r).map_err(err)?;
    }
    w.flush().map_err(|e| StudyError::io(path, e))
}

/// A number as a CSV cell (empty for NaN).
pub fn num(v: f64) -> String {
    if v.is_nan() {
        String::new()
    } else {
        format!("{v}")
    }
}

/// A square matrix with row and column names.
pub fn write_matrix(path: &Path, names: &[String], m: &[Vec<f64>]) -> Result<()> {
    let header: Vec<String> = std::iter::once(String::new())
        .chain(names.iter().cloned())
        .collect();
    let rows: Vec<Vec<String>> = names
        .iter()
        .zip(m)
        .map(|(n, r)| {
            std::iter::once(n.clone())
                .chain(r.iter().map(|&v| num(v)))
                .collect()
        })
        .collect();
    write_csv(path, &header, &rows)
}
