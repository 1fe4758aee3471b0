//! The study file (TOML): variables, evaluator, designs of experiments, response-surface
//! fitting, optimisation and ranking, parsed into typed settings and validated, with
//! errors that name the file, the line (TOML syntax and type errors) and the offending
//! name. See `crates/study/README.md` for a commented example.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::error::{Result, StudyError};
use crate::optimize::Sense;
use crate::optimize::moga2::Moga2Params;
use crate::optimize::nsga2::Nsga2Params;
use crate::variables::{Domain, Variable, validate_all};

/// The parsed study file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyFile {
    #[serde(default)]
    pub study: StudyHeader,
    #[serde(rename = "variable", default)]
    pub variables: Vec<VariableSpec>,
    pub evaluator: EvaluatorSpec,
    #[serde(default)]
    pub doe: Vec<DoeSpec>,
    pub fit: Option<FitSpec>,
    pub optimize: Option<OptimizeSpec>,
    pub rank: Option<RankSpec>,
    /// Directory of the study file; relative paths are resolved against it.
    #[serde(skip)]
    pub dir: PathBuf,
    #[serde(skip)]
    pub path: PathBuf,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyHeader {
    #[serde(default = "default_name")]
    pub name: String,
    /// Output directory, relative to the study file.
    #[serde(default = "default_output")]
    pub output: String,
}

impl Default for StudyHeader {
    fn default() -> Self {
        StudyHeader {
            name: default_name(),
            output: default_output(),
        }
    }
}

fn default_name() -> String {
    "study".into()
}
fn default_output() -> String {
    "study-out".into()
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VariableSpec {
    pub name: String,
    /// `continuous` (default), `integer` or `discrete`.
    #[serde(default = "default_kind")]
    pub kind: String,
    pub lower: Option<f64>,
    pub upper: Option<f64>,
    pub levels: Option<usize>,
    pub values: Option<Vec<f64>>,
}

fn default_kind() -> String {
    "continuous".into()
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EvaluatorSpec {
    /// External program and arguments (JSON on stdin, JSON on stdout).
    pub command: Option<Vec<String>>,
    /// Or a built-in analytic function (see [`crate::functions::NAMES`]).
    pub function: Option<String>,
    /// Output names (required with `command`; default the function's outputs).
    pub outputs: Option<Vec<String>>,
    /// Time limit per evaluation, s.
    pub timeout: Option<f64>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DoeSpec {
    /// `full_factorial`, `fractional_factorial`, `plackett_burman`, `lhs`, `sobol`,
    /// `monte_carlo` or `table`.
    pub algorithm: String,
    pub runs: Option<usize>,
    #[serde(default)]
    pub seed: u64,
    /// Levels per variable for `full_factorial` (default: 2, or the variable's count).
    pub levels: Option<usize>,
    /// CSV file for `table`.
    pub table: Option<String>,
    /// Annealing swaps for `lhs`.
    pub iterations: Option<usize>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitSpec {
    pub outputs: Option<Vec<String>>,
    /// Technique labels: `polynomial-1..3`, `kriging-constant`, `kriging-quadratic`,
    /// `neural-net-H`.
    pub techniques: Option<Vec<String>>,
    #[serde(default = "default_folds")]
    pub folds: usize,
    /// Number of last successful designs held out for validation (the thesis: 10).
    #[serde(default)]
    pub validation: usize,
    #[serde(default)]
    pub seed: u64,
}

fn default_folds() -> usize {
    5
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectiveSpec {
    pub output: String,
    pub sense: Sense,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConstraintSpec {
    pub output: String,
    pub lower: Option<f64>,
    pub upper: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OptimizeSpec {
    /// `moga2` (default) or `nsga2`.
    #[serde(default = "default_algorithm")]
    pub algorithm: String,
    #[serde(default = "default_hundred")]
    pub population: usize,
    #[serde(default = "default_hundred")]
    pub generations: usize,
    #[serde(default)]
    pub seed: u64,
    /// `surrogate` (the fitted response surfaces, default) or `evaluator`.
    #[serde(default = "default_on")]
    pub on: String,
    #[serde(rename = "objective", default)]
    pub objectives: Vec<ObjectiveSpec>,
    #[serde(rename = "constraint", default)]
    pub constraints: Vec<ConstraintSpec>,
    #[serde(default)]
    pub moga2: Moga2Params,
    #[serde(default)]
    pub nsga2: Nsga2Params,
}

fn default_algorithm() -> String {
    "moga2".into()
}
fn default_hundred() -> usize {
    100
}
fn default_on() -> String {
    "surrogate".into()
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CriterionSpec {
    pub output: String,
    #[serde(default = "one")]
    pub weight: f64,
    #[serde(default = "one")]
    pub alpha: f64,
}

fn one() -> f64 {
    1.0
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RankSpec {
    #[serde(rename = "criterion", default)]
    pub criteria: Vec<CriterionSpec>,
    #[serde(default = "default_top")]
    pub top: usize,
}

fn default_top() -> usize {
    10
}

impl StudyFile {
    /// Reads, parses and validates a study file.
    pub fn load(path: &Path) -> Result<StudyFile> {
        let text = std::fs::read_to_string(path).map_err(|e| StudyError::io(path, e))?;
        let mut s: StudyFile = toml::from_str(&text)
            .map_err(|e| StudyError::input(path, e.to_string().trim_end().to_string()))?;
        // `Path::new("study.toml").parent()` is `Some("")`: that is the current directory.
        s.dir = path
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .map_or_else(|| PathBuf::from("."), Path::to_path_buf);
        s.path = path.to_path_buf();
        s.validate()?;
        Ok(s)
    }

    fn invalid(&self, msg: String) -> StudyError {
        StudyError::input(&self.path, msg)
    }

    /// The design variables.
    pub fn variables(&self) -> Result<Vec<Variable>> {
        let vars =
            self.variables
                .iter()
                .map(|v| {
                    let need = |x: Option<f64>, what: &str| {
                        x.ok_or_else(|| {
                            self.invalid(format!("variable '{}': missing '{what}'", v.name))
                        })
                    };
                    let domain = match v.kind.as_str() {
                        "continuous" => Domain::Continuous {
                            lower: need(v.lower, "lower")?,
                            upper: need(v.upper, "upper")?,
                            levels: v.levels,
                        },
                        "integer" => {
                            let (lo, hi) = (need(v.lower, "lower")?, need(v.upper, "upper")?);
                            if lo.fract() != 0.0 || hi.fract() != 0.0 {
                                return Err(self.invalid(format!(
                                    "variable '{}': integer bounds {lo}, {hi} are not integers",
                                    v.name
                                )));
                            }
                            Domain::Integer {
                                lower: lo as i64,
                                upper: hi as i64,
                            }
                        }
                        "discrete" => Domain::Discrete {
                            values: v.values.clone().ok_or_else(|| {
                                self.invalid(format!("variable '{}': missing 'values'", v.name))
                            })?,
                        },
                        k => return Err(self.invalid(format!(
                            "variable '{}': kind '{k}', expected continuous, integer or discrete",
                            v.name
                        ))),
                    };
                    Ok(Variable {
                        name: v.name.clone(),
                        domain,
                    })
                })
                .collect::<Result<Vec<_>>>()?;
        validate_all(&vars).map_err(|e| self.invalid(e.to_string()))?;
        Ok(vars)
    }

    /// Output names of the evaluator.
    pub fn output_names(&self) -> Result<Vec<String>> {
        let e = &self.evaluator;
        match (&e.command, &e.function, &e.outputs) {
            (Some(_), Some(_), _) => {
                Err(self
                    .invalid("[evaluator]: give either 'command' or 'function', not both".into()))
            }
            (None, None, _) => Err(self.invalid(
                "[evaluator]: missing 'command' (an external program) or 'function' (a built-in)"
                    .into(),
            )),
            (Some(c), None, Some(o)) if !c.is_empty() && !o.is_empty() => Ok(o.clone()),
            (Some(_), None, _) => Err(self.invalid(
                "[evaluator]: a command needs a non-empty 'command' and a non-empty 'outputs' list"
                    .into(),
            )),
            (None, Some(f), o) => {
                let tf = crate::functions::TestFunction::by_name(f).ok_or_else(|| {
                    self.invalid(format!(
                        "[evaluator]: unknown function '{f}' (known: {})",
                        crate::functions::NAMES.join(", ")
                    ))
                })?;
                if let Some(o) = o
                    && o != &tf.outputs
                {
                    return Err(self.invalid(format!(
                        "[evaluator]: function '{f}' has outputs {:?}, not {o:?}",
                        tf.outputs
                    )));
                }
                Ok(tf.outputs)
            }
        }
    }

    /// Index of output `name`, or an error naming the section.
    pub fn output_index(&self, name: &str, section: &str) -> Result<usize> {
        let outs = self.output_names()?;
        outs.iter().position(|o| o == name).ok_or_else(|| {
            self.invalid(format!(
                "[{section}]: unknown output '{name}' (outputs: {})",
                outs.join(", ")
            ))
        })
    }

    fn validate(&self) -> Result<()> {
        let vars = self.variables()?;
        let outs = self.output_names()?;
        if let Some(f) = &self.evaluator.function {
            let tf = crate::functions::TestFunction::by_name(f).expect("checked");
            let names: Vec<&str> = tf.variables.iter().map(|v| v.name.as_str()).collect();
            let mine: Vec<&str> = vars.iter().map(|v| v.name.as_str()).collect();
            if names != mine {
                return Err(self.invalid(format!("function '{f}' takes the variables {names:?} in this order, the study defines {mine:?}")));
            }
        }
        for d in &self.doe {
            let needs_runs = !matches!(
                d.algorithm.as_str(),
                "full_factorial" | "plackett_burman" | "table"
            );
            if ![
                "full_factorial",
                "fractional_factorial",
                "plackett_burman",
                "lhs",
                "sobol",
                "monte_carlo",
                "table",
            ]
            .contains(&d.algorithm.as_str())
            {
                return Err(self.invalid(format!(
                    "[[doe]]: algorithm '{}', expected full_factorial, fractional_factorial, plackett_burman, lhs, sobol, monte_carlo or table",
                    d.algorithm
                )));
            }
            if needs_runs && d.runs.is_none_or(|r| r == 0) {
                return Err(self.invalid(format!(
                    "[[doe]] {}: 'runs' must be a positive number",
                    d.algorithm
                )));
            }
            if d.algorithm == "table" && d.table.is_none() {
                return Err(self.invalid("[[doe]] table: missing 'table' (a CSV file)".into()));
            }
        }
        if let Some(f) = &self.fit {
            for o in f.outputs.iter().flatten() {
                self.output_index(o, "fit")?;
            }
            for t in f.techniques.iter().flatten() {
                parse_technique(t).map_err(|m| self.invalid(format!("[fit]: {m}")))?;
            }
        }
        if let Some(o) = &self.optimize {
            if !["moga2", "nsga2"].contains(&o.algorithm.as_str()) {
                return Err(self.invalid(format!(
                    "[optimize]: algorithm '{}', expected moga2 or nsga2",
                    o.algorithm
                )));
            }
            if !["surrogate", "evaluator"].contains(&o.on.as_str()) {
                return Err(self.invalid(format!(
                    "[optimize]: on = '{}', expected surrogate or evaluator",
                    o.on
                )));
            }
            if o.objectives.is_empty() {
                return Err(self.invalid("[optimize]: no [[optimize.objective]]".into()));
            }
            for n in o
                .objectives
                .iter()
                .map(|x| &x.output)
                .chain(o.constraints.iter().map(|c| &c.output))
            {
                self.output_index(n, "optimize")?;
            }
            for c in &o.constraints {
                if c.lower.is_none() && c.upper.is_none() {
                    return Err(self.invalid(format!(
                        "[[optimize.constraint]] '{}': give 'lower' and/or 'upper'",
                        c.output
                    )));
                }
            }
        }
        if let Some(r) = &self.rank {
            let objs: Vec<&String> = self
                .optimize
                .iter()
                .flat_map(|o| o.objectives.iter().map(|x| &x.output))
                .collect();
            for c in &r.criteria {
                if !objs.contains(&&c.output) {
                    return Err(self.invalid(format!(
                        "[[rank.criterion]]: '{}' is not an objective of [optimize]",
                        c.output
                    )));
                }
                if !(0.1..=10.0).contains(&c.alpha) || c.weight.is_nan() || c.weight < 0.0 {
                    return Err(self.invalid(format!(
                        "[[rank.criterion]] '{}': weight ≥ 0 and alpha in [0.1, 10] expected",
                        c.output
                    )));
                }
            }
        }
        let _ = outs;
        Ok(())
    }

    /// Output directory (created on demand by the writers).
    pub fn output_dir(&self) -> PathBuf {
        self.dir.join(&self.study.output)
    }
}

/// Parses a technique label (`polynomial-2`, `kriging-quadratic`, `neural-net-8`, …).
pub fn parse_technique(s: &str) -> std::result::Result<crate::rsm::Technique, String> {
    use crate::rsm::{Technique, Trend};
    let bad = || {
        format!(
            "unknown technique '{s}' (expected polynomial-1..3, kriging-constant, kriging-quadratic or neural-net-<hidden>)"
        )
    };
    if let Some(d) = s.strip_prefix("polynomial-") {
        let degree: usize = d.parse().map_err(|_| bad())?;
        if !(1..=3).contains(&degree) {
            return Err(bad());
        }
        return Ok(Technique::Polynomial { degree });
    }
    if let Some(h) = s.strip_prefix("neural-net-") {
        let hidden: usize = h.parse().map_err(|_| bad())?;
        return if hidden == 0 {
            Err(bad())
        } else {
            Ok(Technique::NeuralNet { hidden })
        };
    }
    match s {
        "kriging-constant" => Ok(Technique::Kriging {
            trend: Trend::Constant,
        }),
        "kriging-quadratic" => Ok(Technique::Kriging {
            trend: Trend::Quadratic,
        }),
        _ => Err(bad()),
    }
}
