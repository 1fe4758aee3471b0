//! `seatlab study doe|fit|optimize|rank|bench`: design studies on a TOML study file, and
//! the optimiser / response-surface benchmarks. Thin: parses arguments, calls
//! `seatlab-study`, prints what it returns.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::{Args, Subcommand};
use seatlab_study::bench::run_benchmark;
use seatlab_study::bench_rsm::run_rsm_benchmark;
use seatlab_study::config::StudyFile;
use seatlab_study::optimize::Algorithm;
use seatlab_study::rsm::Technique;
use seatlab_study::workflow;

#[derive(Args)]
pub struct StudyArgs {
    #[command(subcommand)]
    step: Step,
}

#[derive(Subcommand)]
enum Step {
    /// Build the designs of experiments, evaluate them (resumable) and analyse sensitivity.
    Doe { study: PathBuf },
    /// Cross-validate response surfaces on the DOE results and choose one per output.
    Fit { study: PathBuf },
    /// Run MOGA-II / NSGA-II on the response surfaces or on the evaluator.
    Optimize { study: PathBuf },
    /// Rank the Pareto set by linear MCDM; --verify re-evaluates the top designs.
    Rank {
        study: PathBuf,
        #[arg(long)]
        verify: bool,
    },
    /// Benchmarks: optimisers on zdt1|zdt2|zdt3|dtlz2|bnh|tnk|osy, response surfaces on
    /// borehole|wing_weight.
    Bench(BenchArgs),
}

#[derive(Args)]
struct BenchArgs {
    #[arg(long)]
    problem: String,
    /// moga2 or nsga2 (optimiser benchmarks).
    #[arg(long, default_value = "moga2")]
    algorithm: String,
    #[arg(long, default_value_t = 10)]
    seeds: u64,
    #[arg(long, default_value_t = 100)]
    population: usize,
    #[arg(long, default_value_t = 100)]
    generations: usize,
    /// Print the full report as JSON.
    #[arg(long)]
    json: bool,
    /// Response-surface benchmark: write the training and test sets here as CSV.
    #[arg(long)]
    dump: Option<PathBuf>,
}

fn load(p: &Path) -> Result<StudyFile> {
    Ok(StudyFile::load(p)?)
}

fn print<T: serde::Serialize>(v: &T) {
    println!("{}", serde_json::to_string_pretty(v).expect("serialisable"));
}

pub fn run(args: StudyArgs) -> Result<()> {
    match args.step {
        Step::Doe { study } => {
            let s = load(&study)?;
            let r = workflow::run_doe(&s)?;
            for n in &r.notes {
                eprintln!("{n}");
            }
            eprintln!(
                "{} designs: {} evaluated, {} from the log, {} failed; outputs in {}",
                r.designs,
                r.evaluated,
                r.reused,
                r.failed,
                s.output_dir().display()
            );
            print(&r);
        }
        Step::Fit { study } => {
            let s = load(&study)?;
            let r = workflow::run_fit(&s)?;
            eprintln!(
                "{:<24} {:<20} {:>12} {:>8} {:>12} {:>8}",
                "output", "technique", "CV MAE", "CV R²", "val MAE", "val R²"
            );
            for row in &r.table {
                eprintln!(
                    "{:<24} {:<20} {:>12.5} {:>8.4} {:>12.5} {:>8.4}{}",
                    row.output,
                    row.technique,
                    row.cv_mae,
                    row.cv_r2,
                    row.val_mae,
                    row.val_r2,
                    if row.chosen { "  <- chosen" } else { "" }
                );
            }
            print(&r);
        }
        Step::Optimize { study } => {
            let s = load(&study)?;
            let r = workflow::run_optimize(&s)?;
            eprintln!(
                "{} evaluations ({} failed), {} Pareto designs, {:.3} s",
                r.evaluations, r.failed, r.pareto, r.seconds
            );
            print(&r);
        }
        Step::Rank { study, verify } => {
            let s = load(&study)?;
            print(&workflow::run_rank(&s, verify)?);
        }
        Step::Bench(b) => bench(b)?,
    }
    Ok(())
}

fn bench(b: BenchArgs) -> Result<()> {
    if ["borehole", "wing_weight"].contains(&b.problem.as_str()) {
        let r = run_rsm_benchmark(&b.problem, &Technique::defaults(), 0, b.dump.as_deref())?;
        if b.json {
            print(&r);
        } else {
            println!(
                "{}: {} training points, {} test points",
                r.function, r.train, r.test
            );
            for s in &r.scores {
                println!(
                    "  {:<20} R² {:.5}  MAE {:.5}  fit {:.2} s",
                    s.technique, s.r2, s.mae, s.fit_seconds
                );
            }
        }
        return Ok(());
    }
    let alg = match b.algorithm.as_str() {
        "moga2" => Algorithm::Moga2(Default::default()),
        "nsga2" => Algorithm::Nsga2(Default::default()),
        a => bail!("--algorithm {a}: expected moga2 or nsga2"),
    };
    let r = run_benchmark(&b.problem, &alg, b.seeds, b.population, b.generations)
        .with_context(|| format!("benchmark {}", b.problem))?;
    if b.json {
        print(&r);
    } else {
        println!(
            "{} {} ({} x {}): hypervolume normalised to the true front's ideal/nadir, reference point {:?}",
            r.problem, r.algorithm, r.population, r.generations, r.normalisation.reference_point
        );
        for s in &r.seeds {
            println!(
                "  seed {:>2}: HV {:.5}  IGD {:.5}  {:.3} s  ({} points)",
                s.seed,
                s.hypervolume,
                s.igd,
                s.seconds,
                s.front.len()
            );
        }
        println!(
            "  median : HV {:.5}  IGD {:.5}  {:.3} s",
            r.median.hypervolume, r.median.igd, r.median.seconds
        );
    }
    Ok(())
}
