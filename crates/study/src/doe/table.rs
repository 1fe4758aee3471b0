//! A design given by the user as a CSV table: a header naming variables (in any order,
//! every variable once; extra columns such as `id` are ignored), then one design per row.

use std::path::Path;

use crate::error::{Result, StudyError};
use crate::variables::Variable;

/// Reads a design table; values are checked against each variable's range and, for
/// integer and discrete variables, against the admissible values.
pub fn read_design_table(path: &Path, vars: &[Variable]) -> Result<Vec<Vec<f64>>> {
    let mut rdr = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_path(path)
        .map_err(|e| StudyError::input(path, e.to_string()))?;
    let header = rdr
        .headers()
        .map_err(|e| StudyError::input(path, e.to_string()))?
        .clone();
    let cols: Vec<usize> = vars
        .iter()
        .map(|v| {
            header.iter().position(|h| h == v.name).ok_or_else(|| {
                StudyError::input(
                    path,
                    format!(
                        "line 1: no column '{}' in the header (found: {})",
                        v.name,
                        header.iter().collect::<Vec<_>>().join(", ")
                    ),
                )
            })
        })
        .collect::<Result<_>>()?;
    let mut rows = Vec::new();
    for (r, rec) in rdr.records().enumerate() {
        let line = r + 2;
        let rec = rec.map_err(|e| StudyError::input(path, format!("line {line}: {e}")))?;
        let mut row = Vec::with_capacity(vars.len());
        for (v, &c) in vars.iter().zip(&cols) {
            let cell = rec.get(c).unwrap_or("");
            let x: f64 = cell.parse().map_err(|_| {
                StudyError::input(
                    path,
                    format!("line {line}: '{}' = '{cell}' is not a number", v.name),
                )
            })?;
            let (lo, hi) = v.bounds();
            let admissible = x >= lo && x <= hi && (v.count().is_none() || v.snap(x) == x);
            if !admissible {
                return Err(StudyError::input(
                    path,
                    format!("line {line}: '{}' = {x} is not an admissible value", v.name),
                ));
            }
            row.push(x);
        }
        rows.push(row);
    }
    if rows.is_empty() {
        return Err(StudyError::input(path, "the design table has no rows"));
    }
    Ok(rows)
}
