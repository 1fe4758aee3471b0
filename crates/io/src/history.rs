//! History CSV: one row per converged increment with node-set results.
//!
//! # Layout of `DIR/history.csv` (stable; scripts may rely on it)
//!
//! ```text
//! step,increment,time,U1@TOP,U2@TOP,U3@TOP,RF1@TOP,RF2@TOP,RF3@TOP
//! 1,1,0.05,0.0,0.0,-1.75,0.0,0.0,-8.322
//! ```
//!
//! - `step`: 1-based step number; `increment`: 1-based converged increment of that step.
//! - `time`: total time at the end of the increment (the step times of earlier steps
//!   added), as CalculiX prints it in its `.dat` file.
//! - Then, for every node output request with a node set (`*NODE PRINT, NSET=SET` or
//!   `*NODE OUTPUT, NSET=SET`) of any step, in order of first appearance, and for each of
//!   its variables in the order written:
//!   - `U1@SET`, `U2@SET`, `U3@SET`: displacement components averaged over the set's nodes;
//!   - `RF1@SET`, `RF2@SET`, `RF3@SET`: reaction force components summed over the set's
//!     nodes (force exerted by the prescribed DOFs on the model; zero at free DOFs).
//!
//!   A column requested by several steps appears once and is filled in every row.
//! - One row per converged increment (`FREQUENCY=` thins VTU frames, not this file);
//!   numbers in shortest round-trip decimal form; set names upper case.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use seatlab_model::{Model, OutputKind};

use crate::vtu::OutputError;

/// A node variable of the history file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NodeVar {
    /// Displacement, averaged over the set.
    U,
    /// Reaction force, summed over the set.
    RF,
}

/// One column: variable, component (1..=3), node set and its nodes.
#[derive(Clone, Debug, PartialEq)]
pub struct HistoryColumn {
    pub var: NodeVar,
    pub component: u8,
    pub set: String,
    pub nodes: Vec<usize>,
}

impl HistoryColumn {
    /// The column header, e.g. `RF3@TOP`.
    pub fn header(&self) -> String {
        let v = match self.var {
            NodeVar::U => "U",
            NodeVar::RF => "RF",
        };
        format!("{v}{}@{}", self.component, self.set)
    }

    /// The value for per-node displacements `u` and reaction forces `rf`.
    pub fn value(&self, u: &[[f64; 3]], rf: &[[f64; 3]]) -> f64 {
        let c = usize::from(self.component - 1);
        match self.var {
            NodeVar::U => {
                self.nodes.iter().map(|&n| u[n][c]).sum::<f64>() / self.nodes.len() as f64
            }
            NodeVar::RF => self.nodes.iter().map(|&n| rf[n][c]).sum(),
        }
    }
}

/// The columns the model's node output requests ask for (see the module docs).
pub fn history_columns(model: &Model) -> Vec<HistoryColumn> {
    let mut cols: Vec<HistoryColumn> = Vec::new();
    for req in model.steps.iter().flat_map(|s| &s.outputs) {
        let Some(set) = &req.set else { continue };
        if req.kind != OutputKind::Node {
            continue;
        }
        let nodes = model.node_sets.get(set).cloned().unwrap_or_default();
        for v in &req.variables {
            let var = match v.as_str() {
                "U" => NodeVar::U,
                "RF" => NodeVar::RF,
                _ => continue,
            };
            for component in 1..=3 {
                let c = HistoryColumn {
                    var,
                    component,
                    set: set.clone(),
                    nodes: nodes.clone(),
                };
                if !cols.iter().any(|k| k.header() == c.header()) {
                    cols.push(c);
                }
            }
        }
    }
    cols
}

/// An open history file; every row is flushed, so a later failure keeps what was written.
pub struct History {
    path: PathBuf,
    out: BufWriter<File>,
    columns: Vec<HistoryColumn>,
    /// Named scalars after the node-set columns (e.g. `CFN@SLAVE` of contact pairs).
    scalars: Vec<String>,
}

impl History {
    /// Creates `path` and writes the header.
    pub fn create(path: &Path, columns: Vec<HistoryColumn>) -> Result<Self, OutputError> {
        Self::create_with_scalars(path, columns, Vec::new())
    }

    /// Creates `path` with the node-set `columns` followed by named scalar columns (the
    /// contributions' history values such as `CFN@SLAVE`), and writes the header.
    pub fn create_with_scalars(
        path: &Path,
        columns: Vec<HistoryColumn>,
        scalars: Vec<String>,
    ) -> Result<Self, OutputError> {
        let io = |source| OutputError::Io {
            path: path.to_path_buf(),
            source,
        };
        let mut out = BufWriter::new(File::create(path).map_err(io)?);
        let mut head = String::from("step,increment,time");
        for h in columns
            .iter()
            .map(HistoryColumn::header)
            .chain(scalars.iter().cloned())
        {
            head.push(',');
            head.push_str(&h);
        }
        writeln!(out, "{head}")
            .and_then(|_| out.flush())
            .map_err(io)?;
        Ok(History {
            path: path.to_path_buf(),
            out,
            columns,
            scalars,
        })
    }

    /// The columns after `step,increment,time`.
    pub fn columns(&self) -> &[HistoryColumn] {
        &self.columns
    }

    /// Appends the row of a converged increment.
    pub fn row(
        &mut self,
        step: usize,
        increment: usize,
        time: f64,
        u: &[[f64; 3]],
        rf: &[[f64; 3]],
    ) -> Result<(), OutputError> {
        self.row_with_scalars(step, increment, time, u, rf, &[])
    }

    /// Appends a row; the scalar columns take their values from `scalars` by name (NaN when
    /// absent).
    pub fn row_with_scalars(
        &mut self,
        step: usize,
        increment: usize,
        time: f64,
        u: &[[f64; 3]],
        rf: &[[f64; 3]],
        scalars: &[(String, f64)],
    ) -> Result<(), OutputError> {
        let mut line = format!("{step},{increment},{time:?}");
        for c in &self.columns {
            line.push_str(&format!(",{:?}", c.value(u, rf)));
        }
        for name in &self.scalars {
            let v = scalars
                .iter()
                .find(|(k, _)| k == name)
                .map_or(f64::NAN, |(_, v)| *v);
            line.push_str(&format!(",{v:?}"));
        }
        let path = &self.path;
        writeln!(self.out, "{line}")
            .and_then(|_| self.out.flush())
            .map_err(|source| OutputError::Io {
                path: path.clone(),
                source,
            })
    }
}
