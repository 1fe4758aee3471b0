//! CalculiX `.dat` output (`*NODE PRINT` tables) and reference-history tables, for the
//! cross-checks against `ccx` in `verification/ccx/`.
//!
//! ccx 2.20 writes one block per increment and request (layout read from real output):
//!
//! ```text
//!  displacements (vx,vy,vz) for set TIP and time  0.1000000E+01
//!
//!         21 -1.464776E+01  1.177303E-03 -4.135027E+01
//!  total force (fx,fy,fz) for set TOP and time  0.5000000E-01
//!
//!         1.815573E-17  6.629409E-17 -8.322073E+00
//! ```
//!
//! `forces` blocks (per-node reaction forces) have the same rows as `displacements`;
//! `total force` blocks (`TOTALS=ONLY`) hold one row without a label. Blocks of other
//! variables (stresses, contact, …) are skipped. The time is the total time.

use std::path::{Path, PathBuf};

/// A malformed `.dat` or CSV file: file, line and what was expected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}:{line}: {message}", file.display())]
pub struct TableError {
    pub file: PathBuf,
    pub line: usize,
    pub message: String,
}

/// What a `.dat` block holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DatKind {
    Displacements,
    Forces,
    TotalForce,
}

/// One block: kind, node set, total time and rows (node label, 3 values).
#[derive(Clone, Debug, PartialEq)]
pub struct DatBlock {
    pub kind: DatKind,
    pub set: String,
    pub time: f64,
    pub rows: Vec<(Option<i64>, [f64; 3])>,
}

fn header(line: &str) -> Option<(Option<DatKind>, String, &str)> {
    let (head, rest) = line.trim().split_once(" for set ")?;
    let (set, time) = rest.split_once(" and time ")?;
    let name = head.split(" (").next()?.trim();
    let kind = match name {
        "displacements" => Some(DatKind::Displacements),
        "forces" => Some(DatKind::Forces),
        "total force" => Some(DatKind::TotalForce),
        _ => None,
    };
    Some((kind, set.trim().to_string(), time.trim()))
}

/// Parses a ccx `.dat` file's text (`name` for error messages).
pub fn parse_dat(text: &str, name: &Path) -> Result<Vec<DatBlock>, TableError> {
    let err = |line: usize, message: String| TableError {
        file: name.to_path_buf(),
        line,
        message,
    };
    let mut blocks = Vec::new();
    let mut current: Option<DatBlock> = None;
    let mut skipping = false;
    for (i, line) in text.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        if let Some((kind, set, time)) = header(line) {
            blocks.extend(current.take());
            skipping = kind.is_none();
            if let Some(kind) = kind {
                let time: f64 = time.parse().map_err(|_| {
                    err(
                        i + 1,
                        format!("expected a time after 'and time', found '{time}'"),
                    )
                })?;
                current = Some(DatBlock {
                    kind,
                    set,
                    time,
                    rows: Vec::new(),
                });
            }
            continue;
        }
        if skipping {
            continue;
        }
        let Some(b) = current.as_mut() else {
            return Err(err(
                i + 1,
                format!(
                    "expected a block header ('... for set NAME and time T'), found '{}'",
                    line.trim()
                ),
            ));
        };
        let f: Vec<&str> = line.split_whitespace().collect();
        let want = if b.kind == DatKind::TotalForce { 3 } else { 4 };
        if f.len() != want {
            return Err(err(
                i + 1,
                format!(
                    "expected {want} columns in a '{}' row, found {}",
                    b.set,
                    f.len()
                ),
            ));
        }
        let label = if want == 4 {
            Some(
                f[0].parse()
                    .map_err(|_| err(i + 1, format!("expected a node label, found '{}'", f[0])))?,
            )
        } else {
            None
        };
        let mut v = [0.0; 3];
        for (k, s) in f[want - 3..].iter().enumerate() {
            v[k] = s
                .parse()
                .map_err(|_| err(i + 1, format!("expected a number, found '{s}'")))?;
        }
        b.rows.push((label, v));
    }
    blocks.extend(current);
    Ok(blocks)
}

/// A numeric table with named columns (first column usually `time`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    pub columns: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    /// Reads a CSV file with a header line and numeric rows (e.g. `history.csv`, `*.ref.csv`).
    pub fn read_csv(path: &Path) -> Result<Table, TableError> {
        let text = std::fs::read_to_string(path).map_err(|e| TableError {
            file: path.to_path_buf(),
            line: 0,
            message: e.to_string(),
        })?;
        Table::parse_csv(&text, path)
    }

    /// Parses CSV text (`name` for error messages).
    pub fn parse_csv(text: &str, name: &Path) -> Result<Table, TableError> {
        let err = |line: usize, message: String| TableError {
            file: name.to_path_buf(),
            line,
            message,
        };
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty());
        let (_, head) = lines
            .next()
            .ok_or_else(|| err(1, "empty file: expected a header line".into()))?;
        let columns: Vec<String> = head.split(',').map(|s| s.trim().to_string()).collect();
        let mut rows = Vec::new();
        for (i, l) in lines {
            let row: Vec<f64> = l
                .split(',')
                .map(|s| s.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|_| err(i + 1, format!("expected {} numbers", columns.len())))?;
            if row.len() != columns.len() {
                return Err(err(
                    i + 1,
                    format!("expected {} values, found {}", columns.len(), row.len()),
                ));
            }
            rows.push(row);
        }
        Ok(Table { columns, rows })
    }

    /// The values of a column, if present.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.columns.iter().position(|c| c == name)?;
        Some(self.rows.iter().map(|r| r[i]).collect())
    }
}

/// The `.dat` blocks as a table: `time`, then `RF1@SET..RF3@SET` (summed) and
/// `U1@SET..U3@SET` (mean) per set in order of appearance — the layout of `history.csv`.
pub fn dat_table(blocks: &[DatBlock]) -> Table {
    let mut t = Table {
        columns: vec!["time".into()],
        rows: Vec::new(),
    };
    let mut times: Vec<f64> = Vec::new();
    let mut cells: Vec<(usize, usize, f64)> = Vec::new();
    for b in blocks {
        let var = if b.kind == DatKind::Displacements {
            "U"
        } else {
            "RF"
        };
        let ti = match times.iter().position(|&x| x == b.time) {
            Some(i) => i,
            None => {
                times.push(b.time);
                times.len() - 1
            }
        };
        let n = b.rows.len().max(1) as f64;
        for c in 0..3 {
            let name = format!("{var}{}@{}", c + 1, b.set);
            let ci = match t.columns.iter().position(|x| *x == name) {
                Some(i) => i,
                None => {
                    t.columns.push(name);
                    t.columns.len() - 1
                }
            };
            let sum: f64 = b.rows.iter().map(|r| r.1[c]).sum();
            cells.push((ti, ci, if var == "U" { sum / n } else { sum }));
        }
    }
    t.rows = times
        .iter()
        .map(|&x| {
            let mut r = vec![f64::NAN; t.columns.len()];
            r[0] = x;
            r
        })
        .collect();
    for (ti, ci, v) in cells {
        t.rows[ti][ci] = v;
    }
    t.rows.sort_by(|a, b| a[0].total_cmp(&b[0]));
    t
}

/// Linear interpolation of the samples `(ts, vs)` (increasing `ts`) at `t`, `None` outside.
pub fn interpolate(ts: &[f64], vs: &[f64], t: f64) -> Option<f64> {
    let i = ts.iter().position(|&x| x >= t)?;
    if ts[i] == t {
        return Some(vs[i]);
    }
    if i == 0 {
        // Before the first sample: the history starts from the unloaded state (t = 0, v = 0).
        return (t >= 0.0).then(|| vs[0] * t / ts[0]);
    }
    let w = (t - ts[i - 1]) / (ts[i] - ts[i - 1]);
    Some(vs[i - 1] + w * (vs[i] - vs[i - 1]))
}
