//! End-to-end tests of `seatlab study`: the real binary in a temporary directory.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("seatlab-study-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn seatlab(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_seatlab"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

fn json(o: &Output) -> serde_json::Value {
    assert!(
        o.status.success(),
        "failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_slice(&o.stdout).unwrap()
}

/// An external evaluator: logs each call, crashes for x1 > 0.9, prints garbage for x2 < 0.1.
const EVALUATOR: &str = r#"import json, sys
x = json.load(sys.stdin)
open("calls.log", "a").write("call\n")
if x["x1"] > 0.9:
    sys.stderr.write("solver diverged\n")
    sys.exit(3)
if x["x2"] < 0.1:
    print("*** not json ***")
    sys.exit(0)
print(json.dumps({"y": (x["x1"] - 0.3) ** 2 + x["x2"], "z": x["x1"] * x["x2"], "extra": 1}))
"#;

fn calls(dir: &Path) -> usize {
    std::fs::read_to_string(dir.join("calls.log")).map_or(0, |s| s.lines().count())
}

#[test]
fn failed_evaluations_are_recorded_and_a_rerun_skips_finished_runs() {
    let dir = tmp("resume");
    std::fs::write(dir.join("eval.py"), EVALUATOR).unwrap();
    std::fs::write(
        dir.join("study.toml"),
        r#"
[study]
name = "resume"
output = "out"

[[variable]]
name = "x1"
lower = 0.0
upper = 1.0

[[variable]]
name = "x2"
lower = 0.0
upper = 1.0

[evaluator]
command = ["python3", "eval.py"]
outputs = ["y", "z"]

[[doe]]
algorithm = "lhs"
runs = 20
seed = 4
"#,
    )
    .unwrap();
    let first = json(&seatlab(&["study", "doe", "study.toml"], &dir));
    assert_eq!(first["designs"], 20);
    let failed = first["failed"].as_u64().unwrap() as usize;
    // Strata of 0.05: x1 > 0.9 holds 2 points, x2 < 0.1 holds 2 (one may coincide).
    assert!((3..=4).contains(&failed), "{failed} failed");
    assert_eq!(calls(&dir), 20);
    let results = std::fs::read_to_string(dir.join("out/results.csv")).unwrap();
    assert!(
        results.contains("exited with") && results.contains("solver diverged"),
        "{results}"
    );
    assert!(results.contains("not a JSON object"), "{results}");
    assert_eq!(
        results.lines().filter(|l| l.contains(",ok,")).count(),
        20 - failed
    );
    // The rerun answers the finished runs from runs.jsonl and retries only the failed.
    let second = json(&seatlab(&["study", "doe", "study.toml"], &dir));
    assert_eq!(second["reused"].as_u64().unwrap() as usize, 20 - failed);
    assert_eq!(second["evaluated"].as_u64().unwrap() as usize, failed);
    assert_eq!(calls(&dir), 20 + failed);
    assert!(dir.join("out/correlation.png").exists());
}

#[test]
fn doe_fit_optimize_rank_on_a_constrained_problem() {
    let dir = tmp("pipeline");
    std::fs::write(
        dir.join("study.toml"),
        r#"
[study]
name = "bnh"
output = "out"

[[variable]]
name = "x1"
lower = 0.0
upper = 5.0

[[variable]]
name = "x2"
lower = 0.0
upper = 3.0

[evaluator]
function = "bnh"

[[doe]]
algorithm = "full_factorial"
levels = 3

[[doe]]
algorithm = "lhs"
runs = 30
seed = 2

[fit]
techniques = ["polynomial-2", "kriging-constant"]
folds = 5
validation = 5

[optimize]
algorithm = "moga2"
population = 24
generations = 20
on = "surrogate"
[[optimize.objective]]
output = "f1"
sense = "minimize"
[[optimize.objective]]
output = "f2"
sense = "minimize"
[[optimize.constraint]]
output = "g1"
upper = 0.0
[[optimize.constraint]]
output = "g2"
upper = 0.0

[rank]
top = 5
[[rank.criterion]]
output = "f1"
weight = 0.5
[[rank.criterion]]
output = "f2"
weight = 0.5
"#,
    )
    .unwrap();
    let d = json(&seatlab(&["study", "doe", "study.toml"], &dir));
    assert_eq!(d["designs"], 39);
    let fit = json(&seatlab(&["study", "fit", "study.toml"], &dir));
    // f1 = 4x1² + 4x2² is an exact quadratic: the polynomial wins with R² = 1.
    let rows = fit["table"].as_array().unwrap();
    let f1_poly = rows
        .iter()
        .find(|r| r["output"] == "f1" && r["technique"] == "polynomial-2")
        .unwrap();
    assert!(f1_poly["cv_r2"].as_f64().unwrap() > 1.0 - 1e-9 && f1_poly["chosen"] == true);
    for f in ["rsm_accuracy.csv", "rsm_choice.json", "pred_vs_true_f1.png"] {
        assert!(dir.join("out").join(f).exists(), "{f}");
    }
    let opt = json(&seatlab(&["study", "optimize", "study.toml"], &dir));
    assert_eq!(opt["evaluations"], 24 * 20);
    assert!(opt["pareto"].as_u64().unwrap() > 5);
    let rank = json(&seatlab(&["study", "rank", "study.toml", "--verify"], &dir));
    assert_eq!(rank["top"].as_array().unwrap().len(), 5);
    // BNH's objectives are quadratics, fitted exactly: surrogate = truth to round-off.
    assert!(
        rank["max_relative_error_percent"].as_f64().unwrap() < 1e-6,
        "{rank}"
    );
    let ver = std::fs::read_to_string(dir.join("out/verification.csv")).unwrap();
    assert_eq!(ver.lines().count(), 1 + 5 * 4);
    for f in [
        "pareto.csv",
        "pareto.png",
        "ranking.csv",
        "top.csv",
        "optimize_history.csv",
    ] {
        assert!(dir.join("out").join(f).exists(), "{f}");
    }
}

fn study_error(body: &str) -> String {
    let dir = tmp("bad");
    std::fs::write(dir.join("bad.toml"), body).unwrap();
    let o = seatlab(&["study", "doe", "bad.toml"], &dir);
    assert!(!o.status.success());
    String::from_utf8_lossy(&o.stderr).to_string()
}

const VARS: &str = "[[variable]]\nname = \"a\"\nlower = 0.0\nupper = 1.0\n[[variable]]\nname = \"b\"\nlower = 0.0\nupper = 1.0\n[[variable]]\nname = \"c\"\nlower = 0.0\nupper = 1.0\n";

#[test]
fn bad_study_files_give_clear_errors() {
    let cmd = "[evaluator]\ncommand = [\"true\"]\noutputs = [\"y\"]\n";
    let nine: String = (1..=9)
        .map(|i| format!("[[variable]]\nname = \"v{i}\"\nlower = 0.0\nupper = 1.0\n"))
        .collect();
    let e = study_error(&format!(
        "{nine}{cmd}[[doe]]\nalgorithm = \"fractional_factorial\"\nruns = 8\n"
    ));
    assert!(
        e.contains("bad.toml") && e.contains("9 factors do not fit") && e.contains("8 runs"),
        "{e}"
    );
    let e = study_error(&format!(
        "{VARS}{cmd}[[doe]]\nalgorithm = \"plackett_burman\"\n[optimize]\n[[optimize.objective]]\noutput = \"nope\"\nsense = \"minimize\"\n"
    ));
    assert!(
        e.contains("unknown output 'nope'") && e.contains("outputs: y"),
        "{e}"
    );
    let e = study_error(&format!(
        "[[variable]]\nname = \"a\"\nlower = 2.0\nupper = 1.0\n{cmd}"
    ));
    assert!(e.contains("variable 'a'") && e.contains("empty"), "{e}");
    let e = study_error(&format!(
        "{VARS}{cmd}[[doe]]\nalgorithm = \"lhs\"\nrunz = 3\n"
    ));
    assert!(e.contains("runz") && e.contains("line"), "{e}");
    let e = study_error(&format!("{VARS}[evaluator\n"));
    assert!(e.contains("line 13"), "{e}");
    let e = study_error(&format!("{VARS}[evaluator]\nfunction = \"rosen\"\n"));
    assert!(e.contains("unknown function 'rosen'"), "{e}");
    let e = study_error(&format!(
        "{VARS}{cmd}[[doe]]\nalgorithm = \"fractional_factorial\"\nruns = 64\n"
    ));
    assert!(e.contains("exceed the full factorial"), "{e}");
}

#[test]
fn bench_reports_hypervolume_igd_and_fronts_as_json() {
    let dir = tmp("bench");
    let o = seatlab(
        &[
            "study",
            "bench",
            "--problem",
            "tnk",
            "--algorithm",
            "nsga2",
            "--seeds",
            "2",
            "--population",
            "20",
            "--generations",
            "10",
            "--json",
        ],
        &dir,
    );
    let r = json(&o);
    assert_eq!(r["seeds"].as_array().unwrap().len(), 2);
    assert_eq!(
        r["normalisation"]["reference_point"],
        serde_json::json!([1.1, 1.1])
    );
    let front = r["seeds"][0]["front"].as_array().unwrap();
    assert!(!front.is_empty() && front[0].as_array().unwrap().len() == 2);
    assert!(r["median"]["hypervolume"].as_f64().unwrap() > 0.0);
    let o = seatlab(&["study", "bench", "--problem", "rosenbrock"], &dir);
    assert!(
        !o.status.success()
            && String::from_utf8_lossy(&o.stderr).contains("unknown multi-objective problem")
    );
}
