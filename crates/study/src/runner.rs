//! Evaluating designs with a record that makes long studies resumable. Every evaluation
//! is appended as one JSON line to a results log (`{"x": [...], "outputs": {...}}` or
//! `{"x": [...], "error": "..."}`) the moment it finishes. A rerun loads the log and
//! answers every design already evaluated successfully from it, so only the missing and
//! the failed ones are evaluated again; a torn last line (a run killed mid-write) is
//! skipped. A failed evaluation is recorded and the study goes on.

use std::collections::HashMap;
use std::fs::{File, OpenOptions};
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::error::{EvalError, Result, StudyError};
use crate::evaluator::Evaluator;

#[derive(Serialize, Deserialize)]
struct Line {
    x: Vec<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    outputs: Option<serde_json::Map<String, serde_json::Value>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    error: Option<String>,
}

fn key(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

/// An evaluator that answers from, and appends to, a results log.
pub struct LoggedEvaluator<'a> {
    inner: &'a dyn Evaluator,
    names: Vec<String>,
    done: HashMap<Vec<u64>, Vec<f64>>,
    file: Mutex<File>,
    path: PathBuf,
    /// Evaluations answered from the log.
    pub reused: AtomicUsize,
    /// Evaluations actually run (successful or not).
    pub evaluated: AtomicUsize,
    /// Of those, the failed ones.
    pub failed: AtomicUsize,
    /// Unreadable lines skipped while loading the log.
    pub skipped_lines: usize,
}

impl<'a> LoggedEvaluator<'a> {
    /// Opens (creating) the log at `path` and loads its successful evaluations.
    pub fn open(inner: &'a dyn Evaluator, path: &Path) -> Result<Self> {
        let names = inner.output_names();
        let mut done = HashMap::new();
        let mut skipped_lines = 0;
        if path.exists() {
            let f = File::open(path).map_err(|e| StudyError::io(path, e))?;
            for line in BufReader::new(f).lines() {
                let line = line.map_err(|e| StudyError::io(path, e))?;
                if line.trim().is_empty() {
                    continue;
                }
                let Ok(l) = serde_json::from_str::<Line>(&line) else {
                    skipped_lines += 1;
                    continue;
                };
                if let Some(o) = l.outputs {
                    let y: Option<Vec<f64>> = names
                        .iter()
                        .map(|n| o.get(n).and_then(|v| v.as_f64()))
                        .collect();
                    match y {
                        Some(y) => {
                            done.insert(key(&l.x), y);
                        }
                        None => skipped_lines += 1,
                    }
                }
            }
        }
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| StudyError::io(dir, e))?;
        }
        let mut file = OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
            .map_err(|e| StudyError::io(path, e))?;
        // Close a torn last line so that the next record starts on a line of its own.
        let torn = std::fs::read(path)
            .map_err(|e| StudyError::io(path, e))?
            .last()
            .is_some_and(|&b| b != b'\n');
        if torn {
            file.write_all(b"\n").map_err(|e| StudyError::io(path, e))?;
        }
        Ok(LoggedEvaluator {
            inner,
            names,
            done,
            file: Mutex::new(file),
            path: path.to_path_buf(),
            reused: AtomicUsize::new(0),
            evaluated: AtomicUsize::new(0),
            failed: AtomicUsize::new(0),
            skipped_lines,
        })
    }

    /// Successful evaluations loaded from the log.
    pub fn loaded(&self) -> usize {
        self.done.len()
    }

    fn append(
        &self,
        x: &[f64],
        y: &std::result::Result<Vec<f64>, EvalError>,
    ) -> std::result::Result<(), EvalError> {
        let line = match y {
            Ok(y) => Line {
                x: x.to_vec(),
                outputs: Some(
                    self.names
                        .iter()
                        .cloned()
                        .zip(y.iter().map(|v| serde_json::json!(v)))
                        .collect(),
                ),
                error: None,
            },
            Err(e) => Line {
                x: x.to_vec(),
                outputs: None,
                error: Some(e.to_string()),
            },
        };
        let mut text = serde_json::to_string(&line).expect("serialisable");
        text.push('\n');
        let mut f = self.file.lock().unwrap_or_else(|p| p.into_inner());
        f.write_all(text.as_bytes()).map_err(|e| {
            EvalError::Command(format!("cannot append to {}: {e}", self.path.display()))
        })
    }
}

impl Evaluator for LoggedEvaluator<'_> {
    fn output_names(&self) -> Vec<String> {
        self.names.clone()
    }

    fn evaluate(&self, x: &[f64]) -> std::result::Result<Vec<f64>, EvalError> {
        if let Some(y) = self.done.get(&key(x)) {
            self.reused.fetch_add(1, Ordering::Relaxed);
            return Ok(y.clone());
        }
        let y = self.inner.evaluate(x);
        self.evaluated.fetch_add(1, Ordering::Relaxed);
        if y.is_err() {
            self.failed.fetch_add(1, Ordering::Relaxed);
        }
        self.append(x, &y)?;
        y
    }
}

/// Evaluates every design in parallel; the results are in design order.
pub fn evaluate_all(
    eval: &dyn Evaluator,
    designs: &[Vec<f64>],
) -> Vec<std::result::Result<Vec<f64>, EvalError>> {
    designs.par_iter().map(|x| eval.evaluate(x)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::functions::TestFunction;

    #[test]
    fn rerun_answers_from_the_log_and_skips_torn_lines() {
        let dir = std::env::temp_dir().join(format!("seatlab-study-log-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let path = dir.join("runs.jsonl");
        let f = TestFunction::by_name("bnh").unwrap();
        let designs = vec![vec![1.0, 1.0], vec![2.0, 0.5], vec![4.0, 3.0]];
        {
            let log = LoggedEvaluator::open(&f, &path).unwrap();
            let r = evaluate_all(&log, &designs[..2]);
            assert!(r.iter().all(|y| y.is_ok()));
            assert_eq!(log.evaluated.load(Ordering::Relaxed), 2);
        }
        // A run killed mid-write leaves a torn line.
        std::fs::OpenOptions::new()
            .append(true)
            .open(&path)
            .unwrap()
            .write_all(b"{\"x\": [4.0,")
            .unwrap();
        let log = LoggedEvaluator::open(&f, &path).unwrap();
        assert_eq!((log.loaded(), log.skipped_lines), (2, 1));
        let r = evaluate_all(&log, &designs);
        assert_eq!(log.reused.load(Ordering::Relaxed), 2);
        assert_eq!(log.evaluated.load(Ordering::Relaxed), 1);
        assert_eq!(r[2].as_ref().unwrap(), &f.eval(&designs[2]));
        // The record written after the torn line is readable on the next run.
        drop(log);
        let log = LoggedEvaluator::open(&f, &path).unwrap();
        assert_eq!((log.loaded(), log.skipped_lines), (3, 1));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
