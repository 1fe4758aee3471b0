//! Solution of the Newton system K Δu = b.
//!
//! - Symmetric tangent: METIS nested dissection + faer's supernodal LLᵀ in f64, LBLᵀ on a
//!   non-positive pivot (see [`cholesky`]); symbolic analysis once per sparsity pattern;
//!   a fresh factor and a direct solve for every system (bitwise reproducible).
//! - Unsymmetric tangent (friction, the area derivative of the contact traction, the full
//!   pressure load stiffness), by default ([`UnsymmetricSolver::Gmres`]): restarted GMRES
//!   ([`gmres`]) on K, left-preconditioned with the factor of its symmetric part
//!   K_s = (K + Kᵀ)/2 on the same METIS/Cholesky structure — or, when a contribution
//!   leaves some of its couplings out of the preconditioner
//!   ([`crate::Contribution::preconditioner_connectivity`], e.g. the node-area rings of
//!   contact), of K_s gathered onto that sub-pattern ([`SubPattern`]; every system then goes
//!   through GMRES, symmetric or not) — to
//!   ‖K_s⁻¹(b − K x)‖ ≤ η ‖K_s⁻¹ b‖ (≈ the relative forward error; η chosen by the
//!   Newton loop, see [`forcing_term`]):
//!   the route `shared/reference/sparse-solvers.md` recommends (the METIS Cholesky costs a
//!   third of faer's COLAMD LU in time and a sixth in memory at 30 k DOFs). The Newton
//!   correction is that of the consistent unsymmetric tangent, so quadratic convergence is
//!   kept. The factor of K_s is only a preconditioner, so it is computed in f32
//!   ([`cholesky`]) and kept for later systems on the same pattern while the cost rule of
//!   [`reuse`] says that the extra GMRES iterations of an older factor cost less than a
//!   new one; GMRES still solves the current K to η. A GMRES failure with an old or an
//!   f32 factor refactorises (in f64 after an f32 failure) and retries; if GMRES misses
//!   the tolerance within [`GMRES_MAX_ITERATIONS`] with a fresh f64 factor, the system is
//!   solved by LU instead. Measured on the 17 k DOF indenter (`gen_decks.py 33.1 32 4`,
//!   97 Newton iterations and RF3 = −124.4259 N in every variant; thread CPU time of the
//!   linear solver): f64 and a factorisation per solve 21.8 s (97 factorisations, 702
//!   GMRES iterations), f64 reused 18.7 s (35, 1136), f32 per solve 13.8 s (97, 711),
//!   f32 reused 11.3–11.7 s (34, 1167). 50 k DOF indenter (`gen_decks.py 33.1 57 4`, quiet
//!   machine, one run each): factorisation + solve 59.4 + 45.3 s (125 factorisations, 817
//!   GMRES iterations, 492 MiB) → 13.4 + 42.5 s (39, 1436, 407 MiB), wall 136.7 → 86.1 s,
//!   the same 26 increments, 117 Newton iterations and RF3 = −124.4921 N.
//! - [`UnsymmetricSolver::Lu`], and the fallback: faer's supernodal sparse LU with partial
//!   pivoting; its COLAMD ordering and symbolic structure are computed once per pattern and
//!   the numeric factors' buffers reused ([`lu`]).
//! - Each analysis is made on first use, so a run never orders for a factorisation it does
//!   not need.

#[path = "cholesky.rs"]
mod cholesky;
#[path = "gmres.rs"]
pub mod gmres;
#[path = "lu.rs"]
mod lu;
#[path = "reuse.rs"]
mod reuse;

use crate::params::UnsymmetricSolver;
use crate::sparse::{Pattern, SubPattern};
use cholesky::{Kind, Precision, Symmetric};
use faer::Par;
use lu::Lu;
use reuse::Cycle;
use std::time::{Duration, Instant};

/// Bounds of the relative preconditioned residual η (≈ relative error of the correction) to
/// which GMRES solves an unsymmetric Newton system; see [`forcing_term`].
pub const GMRES_TOL_MAX: f64 = 1e-6;
pub const GMRES_TOL_MIN: f64 = 1e-12;

/// The inexact-Newton forcing term η for a Newton system whose residual is `r` (largest
/// entry) against the force scale `q` (Dembo, Eisenstat & Steihaug 1982, SIAM J. Numer.
/// Anal. 19: a linear error η_k = O(‖F(x_k)‖) keeps Newton's quadratic convergence):
///
///   η = clamp(r / q, GMRES_TOL_MIN, GMRES_TOL_MAX)   (GMRES_TOL_MAX when q = 0).
///
/// The Newton tests accept a correction at C_n = 0.01 of the increment and a residual at
/// R_n = 0.005 q, and the residual is always re-evaluated exactly, so r/q stays above
/// GMRES_TOL_MAX in nearly every iteration and the bound is what GMRES is asked for. On the
/// 17 k DOF indenter (f32 factor, reused; RF3 = −124.4259 N in each case) the Newton
/// iterations and GMRES iterations were, for GMRES_TOL_MAX = 1e-6 / 1e-5 / 1e-4 / 1e-3:
/// 97 / 97 / 96 / 98 and 1174 / 1029 / 888 / 683 (linear-solver CPU 12.2 / 11.4 / 9.9 s
/// for the first three); on the 50 k DOF deck 1e-4 kept 116 Newton iterations and cut
/// GMRES 1583 → 1184. Not adopted: with 1e-4 the contact tests `curved_patch` (uniform
/// pressure), `mass_weight` (ΣRF3 = m g to 2e-9) and `friction` (same iterations in mm and
/// m units) fail — they rely on the corrections being accurate to 1e-6. A fixed 1e-12
/// cost twice the GMRES iterations of 1e-6 on the 50 k DOF indenter for the same Newton
/// history (`verification/ccx/contact/README.md`).
///
/// Session 6 tried an adaptive term and did not adopt it (code kept out of the tree: a gain
/// of 2–4 % does not pay for the fragility below; the trial patch is not in the repository).
/// Scheme: Eisenstat & Walker (1996, SIAM J. Sci. Comput. 17:16, choice 2) η_k = min(0.9
/// (r_k/r_{k−1})², η_max) for corrections whose iterate cannot be accepted, a fixed η_0 for
/// the prediction (EW's safeguard η_k ≥ γ η_{k−1}^α cannot act below caps ≤ 0.1); the
/// accurate η above whenever the loose correction is within 2 C_n Δu_max of its iterate
/// (refined by GMRES on its residual, the decades credited to the same solve in [`reuse`]),
/// and no iterate accepted by the R_n/C_n test after a loose correction. Findings: (1)
/// GMRES's preconditioned measure hides the true residual — a correction to 1e-4 in that
/// measure left a residual 600 times η‖r‖ on the rigid-body moment tests (`moment_steps`,
/// `springs`: TooManyIncrements), so η must be checked on ‖−r − K δu‖_∞ (one K·v) and
/// refined where it fails; (2) the contact tests are sensitive to loose corrections
/// anywhere: `chatter` fails with η_max = 1e-2, `friction`'s equal iterations in mm and m
/// with a 1e-3 prediction, `serial_and_parallel_runs_agree_bitwise` with η_max = 1e-4 and a
/// 1e-3 prediction; η_max = 1e-3 with a 1e-4 prediction passed all fem and contact tests;
/// (3) at that setting (HEAD 0cc968d, f64 tree solves) the 17 k deck took 97 Newton
/// iterations (same), 1018 GMRES iterations instead of 1150, 35 factorisations instead of
/// 34, RF3 −124.4259 N (same); the 50 k deck 116 Newton iterations (same), 1241 GMRES
/// iterations instead of 1418, 47 factorisations instead of 39, RF3 −124.4921 N (same):
/// with a factorisation worth 12–18 iterations, 2–4 % of the solver's work, and the run's
/// CPU time (user + sys, one run each, load 4–7) was 95.7 s against 88.8 s. The reason:
/// most GMRES iterations are spent on an old factor — the second correction of an
/// increment, preconditioned with the factor of the first after the contact set moved,
/// takes 27–38 iterations at 1e-6 where a fresh factor takes 8–10 — and that cost per
/// decade does not fall with the tolerance (17 k deck); η_0 = 1e-3 with η_max = 1e-2
/// (without the true-residual check) saved more (50 k: 938 iterations) but changed the
/// increments (23 instead of 26, RF3 −124.4934 N) and failed the tests above.
pub fn forcing_term(r: f64, q: f64) -> f64 {
    if q > 0.0 && q.is_finite() {
        (r / q).clamp(GMRES_TOL_MIN, GMRES_TOL_MAX)
    } else {
        GMRES_TOL_MAX
    }
}
/// GMRES restart length and iteration budget before the LU fallback.
pub const GMRES_RESTART: usize = 60;
pub const GMRES_MAX_ITERATIONS: usize = 180;

/// Which factorisation was computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Factorisation {
    Cholesky,
    Lblt,
    Lu,
}

/// What one [`DirectSolver::solve`] did and how long each stage took.
#[derive(Clone, Copy, Debug)]
pub struct Solved {
    /// The factorisation used: of K itself, or, when `gmres` is set, of K_s.
    pub kind: Factorisation,
    /// No factorisation was computed: the factor of an earlier system preconditioned GMRES
    /// (see [`reuse`]).
    pub reused: bool,
    /// GMRES iterations, when K was solved by GMRES on a factor of K_s (those of a failed
    /// attempt with an old factor included).
    pub gmres: Option<usize>,
    /// The factor used was computed in single precision ([`Precision::Single`]).
    pub single: bool,
    /// GMRES missed its tolerance with a fresh f64 factor and LU solved the system instead.
    pub lu_fallback: bool,
    /// Ordering and symbolic analysis, if this call had to make one (first use of the
    /// pattern by this kind of factorisation).
    pub symbolic: Option<Duration>,
    pub factorisation: Duration,
    /// Triangular solves (and GMRES iterations).
    pub solve: Duration,
}

/// A failed solve: `fatal` when the pattern itself cannot be analysed (no smaller increment
/// helps), otherwise a numerical failure of this system.
#[derive(Clone, Debug)]
pub struct LinearError {
    pub message: String,
    pub fatal: bool,
}

fn fatal(message: String) -> LinearError {
    LinearError {
        message,
        fatal: true,
    }
}

fn singular() -> LinearError {
    LinearError {
        message: "singular tangent (LBLᵀ gave a non-finite solution)".into(),
        fatal: false,
    }
}

/// The factorisations of one sparsity pattern, each analysed on first use; the symmetric
/// factor is kept and reused as long as [`reuse`]'s cost rule says it pays.
pub struct DirectSolver {
    /// The symmetric factor in use (of K or K_s of an earlier system) with its analysis.
    sym: Option<Symmetric>,
    /// Cost record of `sym`'s factor.
    cycle: Cycle,
    lu: Option<Lu>,
    /// Position of (j, i) for every stored (i, j), for K_s.
    transpose: Vec<usize>,
    sym_values: Vec<f64>,
    krylov: gmres::Workspace,
    unsymmetric: UnsymmetricSolver,
    par: Par,
}

/// The cost of a factorisation of K_s in GMRES iterations for [`reuse`]: the f32 factor
/// measured 10.9, 13.2–13.7 and 14.3 times one GMRES iteration with an old factor on the
/// 17 k, 50 k and 4.3 k DOF indenters (wall times, single-threaded solver). A count, not a
/// timing, so that runs are reproducible bit for bit.
const FACTOR_COST: f64 = 12.0;

/// Precision of the factor of K_s (and of a symmetric K): see [`cholesky`].
const FACTOR_PRECISION: Precision = Precision::Single;

/// Equations above which faer's factorisation runs on all threads (below it one thread was
/// measured faster: `shared/reference/sparse-solvers.md`).
const PARALLEL_FROM: usize = 60_000;

impl DirectSolver {
    /// A solver for `pattern`; the analyses are made by the first [`DirectSolver::solve`]
    /// that needs them.
    pub fn new(pattern: &Pattern, unsymmetric: UnsymmetricSolver) -> Self {
        let par = if pattern.n >= PARALLEL_FROM {
            Par::rayon(0)
        } else {
            Par::Seq
        };
        DirectSolver {
            sym: None,
            cycle: Cycle::default(),
            lu: None,
            transpose: Vec::new(),
            sym_values: Vec::new(),
            krylov: gmres::Workspace::default(),
            unsymmetric,
            par,
        }
    }

    /// Non-zeros of the Cholesky factor (0 while only LU has been used on this pattern).
    pub fn factor_nnz(&self) -> usize {
        self.sym.as_ref().map_or(0, |c| c.nnz())
    }

    /// Overwrites `rhs` with the solution of K x = rhs for `values` on `pattern` (the
    /// pattern this solver was made for). A symmetric K (`symmetric`) is solved by its
    /// LLᵀ/LBLᵀ; an unsymmetric one by the route of the module documentation. GMRES
    /// solves to the relative preconditioned residual `gmres_tol`, with the factor of an
    /// earlier system while [`reuse`] says it pays; a GMRES failure with such an old factor
    /// refactorises and retries, one with a fresh factor falls back to LU.
    ///
    /// With `precond` (a part of `pattern`: [`crate::Contribution::preconditioner_connectivity`])
    /// the factor is that of K_s restricted to it, a preconditioner only: every system is
    /// then solved by GMRES, a symmetric one too.
    pub fn solve(
        &mut self,
        pattern: &Pattern,
        precond: Option<&SubPattern>,
        values: &[f64],
        symmetric: bool,
        rhs: &mut [f64],
        gmres_tol: f64,
    ) -> Result<Solved, LinearError> {
        let symmetric = symmetric && precond.is_none();
        let mut out = Solved {
            kind: Factorisation::Cholesky,
            reused: false,
            single: false,
            gmres: None,
            lu_fallback: false,
            symbolic: None,
            factorisation: Duration::ZERO,
            solve: Duration::ZERO,
        };
        let gmres = self.unsymmetric == UnsymmetricSolver::Gmres;
        if (symmetric || gmres)
            && self.preconditioned(
                pattern, precond, values, symmetric, rhs, gmres_tol, &mut out,
            )?
        {
            return Ok(out);
        }
        out.lu_fallback = gmres;
        if self.lu.is_none() {
            let t = Instant::now();
            self.lu = Some(Lu::analyse(pattern, self.par).map_err(fatal)?);
            out.symbolic = Some(out.symbolic.unwrap_or_default() + t.elapsed());
        }
        let lu = self.lu.as_mut().expect("analysed above");
        let (factorisation, solve) =
            lu.solve(pattern, values, rhs)
                .map_err(|message| LinearError {
                    message,
                    fatal: false,
                })?;
        out.kind = Factorisation::Lu;
        out.factorisation += factorisation;
        out.solve += solve;
        Ok(out)
    }

    /// Solves with the symmetric factor. A symmetric K is factorised afresh in f64 and
    /// solved directly (kept so: bitwise reproducible, and one triangular solve instead of
    /// GMRES iterations). An unsymmetric K is solved by GMRES preconditioned with the held
    /// factor of an earlier K_s, or with a fresh one (in the solver's precision) if there
    /// is none or [`reuse`] says so. A GMRES failure with an old factor refactorises and
    /// retries, one with a fresh f32 factor refactorises in f64 and retries; returns false
    /// (and `rhs` unchanged) when GMRES failed even with a fresh f64 factor.
    #[allow(clippy::too_many_arguments)]
    fn preconditioned(
        &mut self,
        pattern: &Pattern,
        precond: Option<&SubPattern>,
        values: &[f64],
        symmetric: bool,
        rhs: &mut [f64],
        tol: f64,
        out: &mut Solved,
    ) -> Result<bool, LinearError> {
        let held = self.sym.as_ref().is_some_and(|s| s.kind().is_some());
        let mut fresh = symmetric || !held || !self.cycle.keep();
        if fresh {
            let precision = if symmetric {
                Precision::Double
            } else {
                FACTOR_PRECISION
            };
            self.refactor(pattern, precond, values, symmetric, precision, out)?;
        }
        let b = rhs.to_vec();
        let mut iterations = 0;
        loop {
            let sym = self.sym.as_mut().expect("factorised above");
            let (kind, precision) = sym.kind().expect("factorised above");
            out.kind = direct(kind);
            out.single = precision == Precision::Single;
            let t = Instant::now();
            if fresh && symmetric && precision == Precision::Double {
                sym.solve_in_place(rhs);
                out.solve += t.elapsed();
                return if rhs.iter().all(|v| v.is_finite()) {
                    Ok(true)
                } else {
                    Err(singular())
                };
            }
            let controls = gmres::Controls {
                tol,
                restart: GMRES_RESTART,
                max_iterations: GMRES_MAX_ITERATIONS,
            };
            let result = gmres::solve(
                &mut |v, o| pattern.mul(values, v, o),
                &mut |v| sym.solve_in_place(v),
                &b,
                rhs,
                controls,
                &mut self.krylov,
            );
            out.solve += t.elapsed();
            match result {
                Ok(c) => {
                    self.cycle.record(c.iterations, tol);
                    out.gmres = Some(iterations + c.iterations);
                    out.reused = !fresh;
                    return Ok(true);
                }
                Err(stop) => {
                    iterations += stop.iterations;
                    out.gmres = Some(iterations);
                    rhs.copy_from_slice(&b);
                    let retry = if !fresh {
                        FACTOR_PRECISION
                    } else if precision == Precision::Single {
                        Precision::Double
                    } else {
                        return Ok(false);
                    };
                    self.refactor(pattern, precond, values, symmetric, retry, out)?;
                    fresh = true;
                }
            }
        }
    }

    /// Factorises K (`symmetric`) or K_s = (K + Kᵀ)/2 in `precision` (f64 if the f32 LLᵀ
    /// fails), analysing the pattern first if needed, and starts a new [`Cycle`].
    /// With `precond`, K_s is factorised on that part of `pattern` only.
    fn refactor(
        &mut self,
        pattern: &Pattern,
        precond: Option<&SubPattern>,
        values: &[f64],
        symmetric: bool,
        precision: Precision,
        out: &mut Solved,
    ) -> Result<(), LinearError> {
        let t0 = Instant::now();
        let mut analysed = false;
        let factored = precond.map_or(pattern, |p| &p.pattern);
        if self.sym.is_none() {
            self.sym = Some(Symmetric::analyse(factored, self.par).map_err(fatal)?);
            analysed = true;
        }
        if !symmetric && self.transpose.len() != pattern.nnz() {
            self.transpose = pattern.transpose_positions();
            analysed = true;
        }
        if analysed {
            out.symbolic = Some(out.symbolic.unwrap_or_default() + t0.elapsed());
        }
        let a: &[f64] = if symmetric {
            values
        } else {
            let t = &self.transpose;
            let ks = |p: usize| 0.5 * (values[p] + values[t[p]]);
            self.sym_values.clear();
            match precond {
                Some(sub) => self.sym_values.extend(sub.positions.iter().map(|&p| ks(p))),
                None => self.sym_values.extend((0..values.len()).map(ks)),
            }
            &self.sym_values
        };
        let sym = self.sym.as_mut().expect("analysed above");
        let t1 = Instant::now();
        if sym.factor(factored, a, precision).is_none() {
            sym.factor(factored, a, Precision::Double);
        }
        out.factorisation += t1.elapsed();
        self.cycle = Cycle::new(FACTOR_COST);
        Ok(())
    }
}

fn direct(k: Kind) -> Factorisation {
    match k {
        Kind::Llt => Factorisation::Cholesky,
        Kind::Lblt => Factorisation::Lblt,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn forcing_term_follows_the_relative_residual_within_its_bounds() {
        assert_eq!(forcing_term(1e-3, 1.0), GMRES_TOL_MAX);
        assert_eq!(forcing_term(3e-9, 1.0), 3e-9);
        assert_eq!(forcing_term(1e-20, 1.0), GMRES_TOL_MIN);
        assert_eq!(forcing_term(1.0, 0.0), GMRES_TOL_MAX);
    }
}
