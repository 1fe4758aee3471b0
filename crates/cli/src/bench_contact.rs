//! `seatlab bench contact DECK.inp`: seatlab against CalculiX on the same contact deck, in
//! the same run (issue 7, "Performance") — e.g. the buttock indenter of
//! `verification/ccx/contact/gen_decks.py` at a chosen mesh.
//!
//! - **seatlab** reads the deck, prepares it ([`seatlab_contact::prepare`]: rigid bodies
//!   lowered, contact pairs, springs, couplings) and solves in this process, as
//!   `seatlab solve` does (without writing frames); wall time is read + solve.
//!   Peak memory is this process's VmHWM.
//! - **ccx** runs `ccx -i job` on a copy of the same file with 2 threads everywhere unless
//!   told (`shared/reference/calculix-facts.md`); wall time from spawn to exit, peak memory
//!   from `/usr/bin/time -v` when present (from `/proc` just before a kill at the limit);
//!   increments and iterations from `job.sta`. With `--ccx-time-limit` a run that has not
//!   finished is killed at the limit; the report then
//!   gives the step time ccx had reached and the ratio as a bound. A ccx run that ends itself
//!   with an error (e.g. "increment size smaller than minimum") is reported as such, with the
//!   step time it had reached and its message: no ratio, and seatlab's side is kept.
//!
//! Both report the z reaction of the first rigid body's reference node (the deck must
//! `*NODE PRINT` it for ccx), Newton iterations per increment and the time ratio. The
//! answers are compared at every increment ccx converged: seatlab's reaction, interpolated
//! linearly in time between its increments, against ccx's.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use anyhow::Context;
use seatlab_fem::params::UnsymmetricSolver;
use seatlab_fem::{Frame, Observer, SolveInfo, SolverParams};
use seatlab_io::ccx::{DatKind, parse_dat};

use super::ccx_run::{CcxEnd, CcxLaunch, launch_ccx, parse_sta};

/// Arguments of `seatlab bench contact`.
#[derive(clap::Args)]
pub struct ContactArgs {
    /// The contact deck, in the form both read (rigid bodies as C3D8 + `*RIGID BODY`).
    pub deck: PathBuf,
    /// Worker threads for seatlab's assembly (0 = all cores); ccx always gets 2.
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// seatlab solves its unsymmetric systems by sparse LU instead of GMRES preconditioned
    /// with the Cholesky factor of the symmetric part (for comparison).
    #[arg(long)]
    pub lu: bool,
    /// seatlab alone (for sizes ccx cannot finish in the time at hand).
    #[arg(long)]
    pub no_ccx: bool,
    /// The CalculiX executable.
    #[arg(long, default_value = "ccx")]
    pub ccx: PathBuf,
    /// Keep ccx's files here instead of a temporary directory.
    #[arg(long)]
    pub keep: Option<PathBuf>,
    /// Data line of a `*CONTROLS, PARAMETERS=FIELD, FIELD=DISPLACEMENT` card inserted after
    /// every `*STATIC` data line of ccx's copy only: CalculiX's own convergence controls, e.g.
    /// the fixed force scale the indenter deck needs (`verification/ccx/contact/README.md`).
    /// seatlab solves the deck as given.
    #[arg(long)]
    pub ccx_controls: Option<String>,
    /// Threads for every phase of ccx (`OMP_NUM_THREADS`, `CCX_NPROC_*`).
    #[arg(long, default_value_t = 2)]
    pub ccx_threads: usize,
    /// Kill ccx after this many seconds of wall time and report how far it got.
    #[arg(long)]
    pub ccx_time_limit: Option<f64>,
}

/// `deck` with a `*CONTROLS, PARAMETERS=FIELD` card after every `*STATIC` data line.
fn with_ccx_controls(deck: &str, data: &str) -> String {
    let mut out = String::with_capacity(deck.len() + 256);
    let mut after_static = false;
    for line in deck.lines() {
        out.push_str(line);
        out.push('\n');
        let head = line.trim_start().to_ascii_uppercase();
        if after_static && !head.starts_with("**") {
            out.push_str("*CONTROLS, PARAMETERS=FIELD, FIELD=DISPLACEMENT\n");
            out.push_str(data);
            out.push('\n');
            after_static = false;
        } else if head.starts_with("*STATIC") {
            after_static = true;
        }
    }
    out
}

/// One solver's measurements.
struct Side {
    wall_s: f64,
    increments: usize,
    iterations: usize,
    /// (total time, z reaction of the reference node) at every converged increment.
    rf3: Vec<(f64, f64)>,
    peak_mib: Option<f64>,
}

impl Side {
    fn line(&self, name: &str) -> String {
        format!(
            "  {name:8} wall {:.2} s, {} increments, {} iterations ({:.2} per increment), RF3 of the reference node {:.6e} at time {}, peak memory {}",
            self.wall_s,
            self.increments,
            self.iterations,
            self.iterations as f64 / self.increments.max(1) as f64,
            self.last().1,
            self.last().0,
            self.peak_mib
                .map_or("unavailable".into(), |m| format!("{m:.0} MiB"))
        )
    }
}

impl Side {
    fn last(&self) -> (f64, f64) {
        self.rf3.last().copied().unwrap_or((0.0, 0.0))
    }

    /// The reaction at time `t`, linear between increments (None outside them).
    fn rf3_at(&self, t: f64) -> Option<f64> {
        let h = &self.rf3;
        let k = h.iter().position(|&(ti, _)| ti >= t - 1e-12)?;
        if k == 0 {
            return (h[0].0 - t).abs().le(&1e-12).then_some(h[0].1);
        }
        let ((t0, f0), (t1, f1)) = (h[k - 1], h[k]);
        Some(f0 + (f1 - f0) * (t - t0) / (t1 - t0))
    }
}

/// seatlab against ccx at ccx's increments, (seatlab − ccx) / ccx (negative: seatlab carries less): at
/// ccx's last increment and the largest one where ccx's |RF3| is at least 5 % of its
/// largest (before that the first touch makes relative differences of tiny forces).
fn compare(ours: &Side, theirs: &Side) -> String {
    let big = theirs.rf3.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
    let rel = |&(t, f): &(f64, f64)| ours.rf3_at(t).map(|o| 100.0 * (o - f) / f);
    let worst = theirs
        .rf3
        .iter()
        .filter(|p| p.1.abs() >= 0.05 * big)
        .filter_map(|p| rel(p).map(|d| (p.0, d)))
        .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()));
    let (t, _) = theirs.last();
    format!(
        "  RF3 seatlab − ccx: {} at ccx's last increment (t = {t}); largest over ccx's increments with |RF3| ≥ 5 % of its largest: {}",
        rel(&theirs.last()).map_or("—".into(), |d| format!("{d:+.3} %")),
        worst.map_or("—".into(), |(t, d)| format!("{d:+.3} % (t = {t})"))
    )
}

/// Counts increments and iterations and keeps the reference node's z reaction.
struct Track {
    node: usize,
    increments: usize,
    iterations: usize,
    rf3: Vec<(f64, f64)>,
}

impl Observer for Track {
    fn increment(&mut self, f: &Frame) -> Result<(), String> {
        self.increments += 1;
        self.iterations += f.iterations;
        self.rf3.push((f.total_time, f.reaction(self.node)[2]));
        Ok(())
    }
}

fn run_seatlab(deck: &Path, params: &SolverParams) -> anyhow::Result<(Side, i64, SolveInfo)> {
    let t0 = Instant::now();
    let model = seatlab_io::read_inp(deck)?;
    let prepared = seatlab_contact::prepare(&model)?;
    let model = prepared.model;
    let body = model
        .interactions
        .rigid_bodies
        .first()
        .context("the deck has no rigid body")?;
    let (node, label) = (body.ref_node, model.node_labels[body.ref_node]);
    let contribs = prepared.contributions;
    let mut track = Track {
        node,
        increments: 0,
        iterations: 0,
        rf3: Vec::new(),
    };
    let info = seatlab_fem::solve_with(&model, contribs, params, &mut track)
        .map_err(|e| anyhow::anyhow!("seatlab on {}: {e}", deck.display()))?;
    let side = Side {
        wall_s: t0.elapsed().as_secs_f64(),
        increments: track.increments,
        iterations: track.iterations,
        rf3: track.rf3,
        peak_mib: seatlab_fem::bench::peak_memory_mib(),
    };
    Ok((side, label, info))
}

fn run_ccx(a: &ContactArgs, dir: &Path, ref_label: i64) -> anyhow::Result<(Side, CcxEnd)> {
    std::fs::create_dir_all(dir)?;
    let text = std::fs::read_to_string(&a.deck)
        .with_context(|| format!("cannot read {}", a.deck.display()))?;
    let text = match &a.ccx_controls {
        Some(c) => with_ccx_controls(&text, c),
        None => text,
    };
    std::fs::write(dir.join("job.inp"), text)?;
    let how = CcxLaunch {
        threads: a.ccx_threads,
        limit: a.ccx_time_limit.map(Duration::from_secs_f64),
    };
    let run = launch_ccx(&a.ccx, dir, "job", how)?;
    let dat = dir.join("job.dat");
    let dat_text = std::fs::read_to_string(&dat).unwrap_or_default();
    // A run killed at the limit may have been killed while writing its last block.
    let blocks = match parse_dat(&dat_text, &dat) {
        Ok(b) => b,
        Err(e) if run.end != CcxEnd::Finished => {
            eprintln!("warning: {e} (ccx did not finish); its forces are not compared");
            Vec::new()
        }
        Err(e) => return Err(e.into()),
    };
    let rf3: Vec<(f64, f64)> = blocks
        .iter()
        .filter(|b| b.kind == DatKind::Forces)
        .filter_map(|b| {
            let row = b.rows.iter().find(|(l, _)| *l == Some(ref_label))?;
            Some((b.time, row.1[2]))
        })
        .collect();
    if rf3.is_empty() && run.end == CcxEnd::Finished {
        anyhow::bail!(
            "{}: no force row of reference node {ref_label} (*NODE PRINT it)",
            dat.display()
        );
    }
    let sta = parse_sta(&std::fs::read_to_string(dir.join("job.sta")).unwrap_or_default());
    let side = Side {
        wall_s: run.wall_s,
        increments: sta.increments,
        iterations: sta.iterations,
        rf3,
        peak_mib: run.peak_mib,
    };
    Ok((side, run.end))
}

/// seatlab's own split of the solve: assembly (contact search and evaluation included),
/// orderings and symbolic analyses, numeric factorisations and triangular solves.
fn split(info: &SolveInfo) -> String {
    let t = &info.timings;
    format!(
        "  seatlab split: assembly {:.2} s, symbolic {:.2} s ({} analyses), factorisation {:.2} s ({} LU, {} Cholesky, {} LDLᵀ), solve {:.2} s ({} GMRES solves, {} iterations, {} LU fallbacks), solver total {:.2} s, {} cut-backs",
        t.assembly.as_secs_f64(),
        t.symbolic.as_secs_f64(),
        info.symbolic_factorisations,
        t.factorisation.as_secs_f64(),
        info.lu,
        info.cholesky,
        info.lblt,
        t.solve.as_secs_f64(),
        info.gmres,
        info.gmres_iterations,
        info.lu_fallbacks,
        t.total.as_secs_f64(),
        info.cutbacks
    )
}

pub fn run(a: ContactArgs) -> anyhow::Result<()> {
    let params = SolverParams {
        threads: a.threads,
        unsymmetric: if a.lu {
            UnsymmetricSolver::Lu
        } else {
            UnsymmetricSolver::Gmres
        },
        ..SolverParams::default()
    };
    let (ours, label, info) = run_seatlab(&a.deck, &params)?;
    println!(
        "contact deck {}: {} DOFs, {} equations",
        a.deck.display(),
        info.num_dofs,
        info.num_equations
    );
    println!("{}", ours.line("seatlab:"));
    println!("{}", split(&info));
    if a.no_ccx {
        return Ok(());
    }
    let tmp = std::env::temp_dir().join(format!("seatlab-bench-contact-{}", std::process::id()));
    let dir = a.keep.clone().unwrap_or_else(|| tmp.clone());
    let (theirs, end) = run_ccx(&a, &dir, label)?;
    println!("{}", theirs.line("ccx:"));
    let ratio = ours.wall_s / theirs.wall_s;
    match end {
        CcxEnd::Finished => println!("  ratio seatlab/ccx wall time {ratio:.3}"),
        CcxEnd::Stopped => println!(
            "  ccx stopped at the time limit ({:.0} s) at time {} of {}: ratio seatlab/ccx wall time < {ratio:.3}",
            theirs.wall_s,
            theirs.last().0,
            ours.last().0,
        ),
        CcxEnd::Failed(why) => println!(
            "  ccx failed by itself after {:.0} s at time {} of {} {why}\n  no ratio: ccx gave no answer past that time (seatlab's whole run took {ratio:.3} × ccx's time to the failure)",
            theirs.wall_s,
            theirs.last().0,
            ours.last().0,
        ),
    }
    println!("{}", compare(&ours, &theirs));
    if a.keep.is_none() {
        std::fs::remove_dir_all(&tmp).ok();
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::Side;

    fn side(rf3: Vec<(f64, f64)>) -> Side {
        Side {
            wall_s: 1.0,
            increments: rf3.len(),
            iterations: 0,
            rf3,
            peak_mib: None,
        }
    }

    #[test]
    fn reactions_are_interpolated_between_increments_and_compared_at_ccx_increments() {
        let ours = side(vec![(0.5, -10.0), (1.0, -30.0)]);
        assert_eq!(ours.rf3_at(0.75), Some(-20.0));
        assert_eq!(ours.rf3_at(0.5), Some(-10.0));
        assert_eq!(ours.rf3_at(0.25), None);
        assert_eq!(ours.rf3_at(1.5), None);
        // ccx: 1 % above at t = 0.75, 2 % below at t = 1, and a tiny first-touch force at
        // t = 0.5 (1 % of the largest: left out of the largest difference).
        let theirs = side(vec![(0.5, -0.3), (0.75, -20.0 / 1.01), (1.0, -30.0 / 0.98)]);
        let c = super::compare(&ours, &theirs);
        assert!(
            c.contains("-2.000 % at ccx's last increment (t = 1)"),
            "{c}"
        );
        assert!(
            c.contains(
                "largest over ccx's increments with |RF3| ≥ 5 % of its largest: -2.000 % (t = 1)"
            ),
            "{c}"
        );
    }

    #[test]
    fn ccx_controls_follow_each_static_data_line() {
        let d = "*STEP\n*STATIC\n** a comment\n0.1, 1.0\n*BOUNDARY\n*STATIC\n0.5, 1.0\n";
        let out = super::with_ccx_controls(d, "1, 2");
        assert_eq!(
            out,
            "*STEP\n*STATIC\n** a comment\n0.1, 1.0\n*CONTROLS, PARAMETERS=FIELD, FIELD=DISPLACEMENT\n\
             1, 2\n*BOUNDARY\n*STATIC\n0.5, 1.0\n*CONTROLS, PARAMETERS=FIELD, FIELD=DISPLACEMENT\n1, 2\n"
        );
    }
}
