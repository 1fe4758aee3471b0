//! What turns a design into outputs. The study engine only sees the [`Evaluator`] trait:
//! an analytic test function ([`crate::functions`]), an external command
//! ([`CommandEvaluator`]), a fitted response surface ([`crate::rsm::SurrogateSet`]), and
//! later the seating simulation all implement it. Evaluators must be `Sync`: designs of
//! one generation are evaluated in parallel.

use std::io::{Read, Write};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use crate::error::EvalError;

/// Maps a design (variable values, in the order of the study's variables) to outputs
/// (in the order of [`Evaluator::output_names`]).
pub trait Evaluator: Sync {
    /// Names of the outputs, in the order `evaluate` returns them.
    fn output_names(&self) -> Vec<String>;
    /// Outputs of one design, or why the evaluation failed.
    fn evaluate(&self, x: &[f64]) -> Result<Vec<f64>, EvalError>;
}

/// An external program run once per design. It receives the design on standard input as
/// a JSON object `{"<variable>": value, …}` and must print on standard output a JSON
/// object holding at least every declared output as a number (other keys are ignored).
/// A non-zero exit, a time-out, non-JSON output or a missing/non-numeric output make the
/// evaluation fail with the reason (and the tail of standard error).
#[derive(Clone, Debug)]
pub struct CommandEvaluator {
    /// Program and arguments.
    pub command: Vec<String>,
    /// Variable names, in design order.
    pub inputs: Vec<String>,
    /// Output names expected in the JSON answer.
    pub outputs: Vec<String>,
    /// Working directory of the command (`None`: the current one).
    pub workdir: Option<std::path::PathBuf>,
    /// Time limit per evaluation in seconds (`None`: unlimited).
    pub timeout_s: Option<f64>,
}

impl CommandEvaluator {
    fn run(&self, input: &str) -> Result<(String, String), EvalError> {
        let (prog, args) = self
            .command
            .split_first()
            .ok_or_else(|| EvalError::Command("empty command".into()))?;
        let mut cmd = Command::new(prog);
        cmd.args(args)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped());
        if let Some(d) = &self.workdir {
            cmd.current_dir(d);
        }
        let mut child = cmd
            .spawn()
            .map_err(|e| EvalError::Command(format!("cannot start '{prog}': {e}")))?;
        let mut stdin = child.stdin.take().expect("piped stdin");
        let input = input.to_string();
        // Feed stdin and drain stdout/stderr on threads so a chatty child cannot block.
        let writer = std::thread::spawn(move || {
            let _ = stdin.write_all(input.as_bytes());
        });
        let mut out_pipe = child.stdout.take().expect("piped stdout");
        let mut err_pipe = child.stderr.take().expect("piped stderr");
        let out_t = std::thread::spawn(move || {
            let mut s = String::new();
            let _ = out_pipe.read_to_string(&mut s);
            s
        });
        let err_t = std::thread::spawn(move || {
            let mut s = String::new();
            let _ = err_pipe.read_to_string(&mut s);
            s
        });
        let start = Instant::now();
        let status = loop {
            match child.try_wait() {
                Ok(Some(st)) => break st,
                Ok(None) => {
                    if let Some(t) = self.timeout_s
                        && start.elapsed().as_secs_f64() > t
                    {
                        let _ = child.kill();
                        let _ = child.wait();
                        return Err(EvalError::Timeout(t));
                    }
                    std::thread::sleep(Duration::from_millis(2));
                }
                Err(e) => return Err(EvalError::Command(format!("waiting for '{prog}': {e}"))),
            }
        };
        let _ = writer.join();
        let stdout = out_t.join().unwrap_or_default();
        let stderr = err_t.join().unwrap_or_default();
        if !status.success() {
            return Err(EvalError::Command(format!(
                "'{prog}' exited with {status}; stderr: {}",
                tail(&stderr)
            )));
        }
        Ok((stdout, stderr))
    }
}

fn tail(s: &str) -> String {
    let t = s.trim();
    let start = t.char_indices().rev().nth(300).map_or(0, |(i, _)| i);
    t[start..].replace('\n', " | ")
}

impl Evaluator for CommandEvaluator {
    fn output_names(&self) -> Vec<String> {
        self.outputs.clone()
    }

    fn evaluate(&self, x: &[f64]) -> Result<Vec<f64>, EvalError> {
        let obj: serde_json::Map<String, serde_json::Value> = self
            .inputs
            .iter()
            .zip(x)
            .map(|(n, v)| (n.clone(), serde_json::json!(v)))
            .collect();
        let (stdout, stderr) = self.run(&serde_json::Value::Object(obj).to_string())?;
        let answer: serde_json::Value = serde_json::from_str(stdout.trim()).map_err(|e| {
            EvalError::Output(format!(
                "standard output is not a JSON object ({e}): '{}'; stderr: {}",
                tail(&stdout),
                tail(&stderr)
            ))
        })?;
        let map = answer
            .as_object()
            .ok_or_else(|| EvalError::Output(format!("expected a JSON object, got {answer}")))?;
        self.outputs
            .iter()
            .map(|name| match map.get(name) {
                Some(v) => v.as_f64().filter(|f| f.is_finite()).ok_or_else(|| {
                    EvalError::Output(format!("output '{name}' = {v} is not a finite number"))
                }),
                None => Err(EvalError::Output(format!(
                    "output '{name}' missing from {answer}"
                ))),
            })
            .collect()
    }
}
