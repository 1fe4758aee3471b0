//! `seatlab bench ccx [--dofs N ...]`: seatlab-fem against CalculiX `ccx` on the identical
//! deck, in the same run (issue 2, "Performance").
//!
//! For each size the block of [`seatlab_fem::bench::foam_block_model`] (hyperfoam, glued
//! platens, top pressed 15 mm = 30 %, NLGEOM) gets a `*NODE PRINT, NSET=TOP` request of RF
//! and is written with [`seatlab_io::write_inp`] to `DIR/block.inp`. Then
//!
//! - **seatlab** reads that file back with [`seatlab_io::read_inp`] and solves it in this
//!   process; its wall time is read + solve (monotonic clock), with the solver's own split
//!   into assembly, symbolic, numeric factorisation and triangular solves. Peak memory is
//!   this process's VmHWM after the solve (cumulative over the sizes of one run).
//! - **ccx** runs `ccx -i block` in `DIR` with 2 threads everywhere (`OMP_NUM_THREADS`,
//!   `CCX_NPROC_STIFFNESS`, `CCX_NPROC_EQUATION_SOLVER`, `CCX_NPROC_RESULTS`, as in
//!   `shared/reference/calculix-facts.md`); its wall time is the child process's, from spawn
//!   to exit. Its peak memory is the "Maximum resident set size" of `/usr/bin/time -v` when
//!   that program exists (otherwise it is reported as unavailable). Increments and
//!   iterations come from `block.sta`, the final summed reaction from the last `forces`
//!   block of `block.dat`.
//!
//! Incrementation: by default both solve the step in fixed increments (`*STATIC, DIRECT`,
//! Δt = `--fixed-increment`, 0.25 unless told), so that they do the same increments; with
//! `--auto` both get the benchmark's automatic incrementation (initial 0.25, max 0.5) and
//! choose their increments by their own rules. Convergence tests are each solver's defaults
//! (seatlab: R_n = 0.005, C_n = 0.01; ccx: R_n = 0.005, C_n = 0.02).

use std::fmt;
use std::path::{Path, PathBuf};
use std::time::Instant;

use super::ccx_run::{CcxLaunch, CcxRun, Sta, launch_ccx, parse_sta};
use anyhow::{Context, bail};
use seatlab_fem::{Frame, Observer, SolveInfo, SolverParams};
use seatlab_io::ccx::{DatKind, parse_dat};
use seatlab_model::{MaterialLaw, Model, OgdenTerm, OutputKind, OutputRequest};

/// Arguments of `seatlab bench ccx`.
#[derive(clap::Args)]
pub struct CcxArgs {
    /// Target numbers of DOFs (one comparison each).
    #[arg(long, num_args = 1.., default_values_t = [30_000usize])]
    pub dofs: Vec<usize>,
    /// Worker threads for seatlab's assembly (0 = all cores); ccx always gets 2.
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Fixed increment Δt for both solvers (`*STATIC, DIRECT`), as a fraction of the step.
    #[arg(long, default_value_t = 0.25, conflicts_with = "auto")]
    pub fixed_increment: f64,
    /// Automatic incrementation instead (initial 0.25, max 0.5; each solver its own rules).
    #[arg(long)]
    pub auto: bool,
    /// Keep the decks and ccx output here (one sub-directory per size) instead of a temp dir.
    #[arg(long)]
    pub keep: Option<PathBuf>,
    /// The CalculiX executable.
    #[arg(long, default_value = "ccx")]
    pub ccx: PathBuf,
}

/// One solver's side of a comparison.
#[derive(Clone, Debug)]
pub struct Side {
    pub wall_s: f64,
    pub increments: usize,
    pub iterations: usize,
    /// Summed z reaction over TOP at the end of the step (N).
    pub top_rf: f64,
    pub peak_memory_mib: Option<f64>,
}

/// What one size measured.
pub struct Comparison {
    pub dofs: usize,
    pub elements: usize,
    pub increments_mode: String,
    pub seatlab: Side,
    pub info: SolveInfo,
    pub ccx: Side,
    /// ccx's own "Total CalculiX Time" (s), if it printed one.
    pub ccx_reported_s: Option<f64>,
}

impl Comparison {
    /// |RF_seatlab − RF_ccx| / |RF_ccx|.
    pub fn rf_difference(&self) -> f64 {
        (self.seatlab.top_rf - self.ccx.top_rf).abs() / self.ccx.top_rf.abs()
    }
}

fn mib(m: Option<f64>) -> String {
    m.map_or("unavailable".into(), |m| format!("{m:.0} MiB"))
}

impl fmt::Display for Comparison {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (s, c) = (&self.seatlab, &self.ccx);
        let t = &self.info.timings;
        let it = s.iterations.max(1) as f64;
        writeln!(
            f,
            "hyperfoam block vs ccx: {} elements, {} DOFs, {} equations, {}",
            self.elements, self.dofs, self.info.num_equations, self.increments_mode
        )?;
        writeln!(
            f,
            "  seatlab: wall {:.2} s (read + solve), {} increments, {} iterations, {} cut-backs, peak memory {}",
            s.wall_s,
            s.increments,
            s.iterations,
            self.info.cutbacks,
            mib(s.peak_memory_mib)
        )?;
        writeln!(
            f,
            "  seatlab per iteration: assembly {:.3} s, factorisation {:.3} s, solve {:.3} s (symbolic once: {:.3} s, solver total {:.2} s)",
            t.assembly.as_secs_f64() / it,
            t.factorisation.as_secs_f64() / it,
            t.solve.as_secs_f64() / it,
            t.symbolic.as_secs_f64(),
            t.total.as_secs_f64()
        )?;
        let rep = self
            .ccx_reported_s
            .map_or(String::new(), |r| format!(" (ccx's own total {r:.2} s)"));
        writeln!(
            f,
            "  ccx:     wall {:.2} s{rep}, {} increments, {} iterations, peak memory {}",
            c.wall_s,
            c.increments,
            c.iterations,
            mib(c.peak_memory_mib)
        )?;
        writeln!(
            f,
            "  ratio seatlab/ccx wall time {:.3}",
            s.wall_s / c.wall_s
        )?;
        write!(
            f,
            "  top reaction RF3: seatlab {:.6e} N, ccx {:.6e} N, relative difference {:.4} %",
            s.top_rf,
            c.top_rf,
            100.0 * self.rf_difference()
        )
    }
}

/// Keeps, per converged increment, only the summed z reaction over one node set.
struct TopForce {
    nodes: Vec<usize>,
    history: Vec<(f64, f64)>,
    iterations: usize,
}

impl Observer for TopForce {
    fn increment(&mut self, f: &Frame) -> Result<(), String> {
        let rf: f64 = self.nodes.iter().map(|&n| f.reaction(n)[2]).sum();
        self.history.push((f.total_time, rf));
        self.iterations += f.iterations;
        Ok(())
    }
}

/// The benchmark deck for about `target_dofs` DOFs: fixed increments `dt` (`Some`) or the
/// automatic incrementation of the fem benchmark (`None`), plus the RF request on TOP.
///
/// One-term hyperfoams get a second term with μ₂ = 0 (α₂ = 2, ν₂ = ν₁), the same law: ccx
/// 2.20 stops with exit status 255 ("matrix found to be singular" in the first iteration) on
/// `*HYPERFOAM, N=1` for this block, and runs the N = 2 form (seen on the 324-DOF block).
pub fn deck_model(target_dofs: usize, dt: Option<f64>) -> anyhow::Result<Model> {
    let mut m = seatlab_fem::bench::foam_block_model(target_dofs);
    for mat in m.materials.values_mut() {
        if let Some(MaterialLaw::Hyperfoam { terms, nu }) = &mut mat.law
            && terms.len() == 1
            && nu.len() == 1
        {
            terms.push(OgdenTerm {
                mu: 0.0,
                alpha: 2.0,
            });
            nu.push(nu[0]);
        }
    }
    let step = m
        .steps
        .first_mut()
        .context("the benchmark model has no step")?;
    if let Some(dt) = dt {
        if !(dt > 0.0 && dt <= 1.0) {
            bail!("--fixed-increment must be in (0, 1], got {dt}");
        }
        let p = &mut step.static_params;
        (p.initial, p.min, p.max, p.direct) = (dt, dt, dt, true);
        step.max_increments = step.max_increments.max((p.total / dt).ceil() as usize + 1);
    }
    step.outputs.push(OutputRequest {
        kind: OutputKind::Node,
        set: Some("TOP".into()),
        variables: vec!["RF".into()],
        frequency: 1,
    });
    Ok(m)
}

/// Solves `deck` with seatlab (read + solve timed together).
fn run_seatlab(deck: &Path, params: &SolverParams) -> anyhow::Result<(Side, SolveInfo)> {
    let t0 = Instant::now();
    let m = seatlab_io::read_inp(deck)?;
    let nodes = m
        .node_sets
        .get("TOP")
        .context("deck has no node set TOP")?
        .clone();
    let mut obs = TopForce {
        nodes,
        history: Vec::new(),
        iterations: 0,
    };
    let info = seatlab_fem::solve(&m, params, &mut obs)
        .map_err(|e| anyhow::anyhow!("seatlab on {}: {e}", deck.display()))?;
    let wall_s = t0.elapsed().as_secs_f64();
    let &(time, top_rf) = obs
        .history
        .last()
        .context("seatlab converged no increment")?;
    if (time - 1.0).abs() > 1e-9 {
        bail!("seatlab stopped at time {time}, not at the end of the step");
    }
    Ok((
        Side {
            wall_s,
            increments: obs.history.len(),
            iterations: obs.iterations,
            top_rf,
            peak_memory_mib: seatlab_fem::bench::peak_memory_mib(),
        },
        info,
    ))
}

/// Runs ccx on `dir/block.inp`.
fn run_ccx(ccx: &Path, dir: &Path) -> anyhow::Result<(Side, Option<f64>)> {
    let how = CcxLaunch {
        threads: 2,
        limit: None,
    };
    let CcxRun {
        wall_s,
        log,
        peak_mib: peak_memory_mib,
        ..
    } = launch_ccx(ccx, dir, "block", how)?.or_failure()?;
    let reported = log
        .lines()
        .find_map(|l| l.trim().strip_prefix("Total CalculiX Time:"))
        .and_then(|s| s.trim().parse().ok());
    let dat_path = dir.join("block.dat");
    let blocks = parse_dat(&std::fs::read_to_string(&dat_path)?, &dat_path)?;
    let last = blocks
        .iter()
        .rev()
        .find(|b| b.kind == DatKind::Forces && b.set == "TOP")
        .with_context(|| format!("{}: no 'forces' block for set TOP", dat_path.display()))?;
    if (last.time - 1.0).abs() > 1e-6 {
        bail!(
            "ccx stopped at time {}, not at the end of the step",
            last.time
        );
    }
    let top_rf = last.rows.iter().map(|(_, v)| v[2]).sum();
    let Sta {
        increments,
        iterations,
        ..
    } = parse_sta(&std::fs::read_to_string(dir.join("block.sta"))?);
    Ok((
        Side {
            wall_s,
            increments,
            iterations,
            top_rf,
            peak_memory_mib,
        },
        reported,
    ))
}

/// One comparison at about `target_dofs` DOFs, with the deck and ccx output in `dir`.
pub fn compare(
    target_dofs: usize,
    dt: Option<f64>,
    params: &SolverParams,
    ccx: &Path,
    dir: &Path,
) -> anyhow::Result<Comparison> {
    std::fs::create_dir_all(dir)?;
    let m = deck_model(target_dofs, dt)?;
    let deck = dir.join("block.inp");
    std::fs::write(&deck, seatlab_io::write_inp(&m)?)
        .with_context(|| format!("cannot write {}", deck.display()))?;
    let (seatlab, info) = run_seatlab(&deck, params)?;
    let (ccx, ccx_reported_s) = run_ccx(ccx, dir)?;
    Ok(Comparison {
        dofs: info.num_dofs,
        elements: m.elements.len(),
        increments_mode: match dt {
            Some(dt) => format!("fixed increments Δt = {dt} (*STATIC, DIRECT) in both"),
            None => "automatic incrementation (initial 0.25, max 0.5) in both".into(),
        },
        seatlab,
        info,
        ccx,
        ccx_reported_s,
    })
}

pub fn run(a: CcxArgs) -> anyhow::Result<()> {
    let params = SolverParams {
        threads: a.threads,
        ..Default::default()
    };
    let dt = (!a.auto).then_some(a.fixed_increment);
    let tmp = std::env::temp_dir().join(format!("seatlab-bench-ccx-{}", std::process::id()));
    let root = a.keep.clone().unwrap_or_else(|| tmp.clone());
    for n in &a.dofs {
        let dir = root.join(format!("dofs-{n}"));
        let c = compare(*n, dt, &params, &a.ccx, &dir)
            .with_context(|| format!("benchmark against ccx at {n} DOFs"))?;
        println!("{c}");
    }
    if a.keep.is_none() {
        std::fs::remove_dir_all(&tmp).ok();
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_fixed_increment_is_an_error() {
        assert!(deck_model(300, Some(0.0)).is_err());
        assert!(deck_model(300, Some(1.5)).is_err());
    }
}
