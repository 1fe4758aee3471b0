//! Newton–Raphson iterations of one increment, with line search and the Abaqus-style
//! convergence tests of [`crate::params`].
//!
//! The iterations start from the converged state, or from the solution extrapolated linearly
//! in time when the step asks for it (`*STEP, EXTRAPOLATION=LINEAR`, see
//! [`seatlab_model::Extrapolation`]; a start that cannot be evaluated falls back to the
//! converged state). Iteration 1 is the prediction: K_ff Δu_f = −r_f − K_fp Δu_p at the start,
//! with Δu_p the change of the prescribed DOFs from the start to the increment's targets
//! (≈ 0 after a linear extrapolation of a linear ramp). Later iterations solve K_ff δu = −r_f
//! and, if |s(1)| > s_ls |s(0)| with s(η) = δu·r(u + η δu), search the step length by the secant
//! rule η ← η s(0)/(s(0) − s(η)) (Crisfield 1991, §9.3), clamped to [0.1, 1]. An element
//! inverting during a later iteration halves η (up to three times) before the increment
//! is abandoned. An attempt is also abandoned when its residual diverges (I_0) or falls too
//! slowly to converge within I_C iterations (the logarithmic rate check from I_R, Abaqus
//! Analysis User's Guide §7.2.3–7.2.4, *CONTROLS time-incrementation defaults I_0 = 4,
//! I_R = 8, I_C = 16).

use crate::contribution::{Contribution, State, Update, Verdict};
use crate::error::ElementError;
use crate::linsolve::{DirectSolver, Factorisation, GMRES_TOL_MAX, forcing_term};
use crate::output::Observer;
use crate::params::{IncrementRecord, IterationRecord, PressureStiffness, SolveInfo, SolverParams};
use crate::sparse::PRESCRIBED;
use crate::system::{Eval, EvalError, LoadsAt, System};
use std::time::Instant;

/// Solver state that lives across increments.
pub struct Ctx<'m> {
    pub sys: System<'m>,
    pub contribs: Vec<Box<dyn Contribution>>,
    pub params: SolverParams,
    pub solver: Option<DirectSolver>,
    pub info: SolveInfo,
    pub eval: Eval,
    /// The current step applies follower pressure.
    pub has_pressure: bool,
}

/// What an increment needs to know about time and loads.
pub struct Increment {
    pub step: usize,
    pub increment: usize,
    pub t1: f64,
    pub dt: f64,
    pub period: f64,
    pub t0: f64,
    pub loads: LoadsAt,
    /// Prescribed values at the end of the increment (global DOF, value).
    pub target: Vec<(usize, f64)>,
    /// Sum and count of the flux measure over the step's converged increments.
    pub q_sum: f64,
    pub q_count: usize,
    /// Where the iterations start (all DOFs): the linearly extrapolated solution
    /// ([`seatlab_model::Extrapolation::Linear`]); `None`: the converged state.
    pub start: Option<Vec<f64>>,
}

/// Why an attempt failed.
pub struct Failure {
    pub reason: String,
    pub element: Option<i64>,
    /// A failure no smaller increment can cure.
    pub fatal: bool,
}

/// A converged increment: displacement, flux measure, last residual and correction.
pub struct Converged {
    pub u: Vec<f64>,
    pub q: f64,
}

fn fail(reason: String, element: Option<i64>, fatal: bool) -> Failure {
    Failure {
        reason,
        element,
        fatal,
    }
}

fn from_eval(e: EvalError) -> Failure {
    match e {
        EvalError::Element(err) => {
            let label = match &err {
                ElementError::Inverted { label, .. }
                | ElementError::BadGeometry { label, .. }
                | ElementError::Material { label, .. } => *label,
            };
            let fatal = matches!(err, ElementError::BadGeometry { .. });
            fail(err.to_string(), Some(label), fatal)
        }
        EvalError::Contribution(c) => {
            let fatal = !c.recoverable;
            fail(c.to_string(), None, fatal)
        }
    }
}

/// Flux measure q: mean of max(|f_int|, |f_ext|) over the DOFs where it is non-zero.
fn flux(ev: &Eval) -> f64 {
    let (mut s, mut n) = (0.0, 0usize);
    for (a, b) in ev.fint.iter().zip(&ev.fext) {
        let m = a.abs().max(b.abs());
        if m > 0.0 {
            s += m;
            n += 1;
        }
    }
    if n == 0 { 0.0 } else { s / n as f64 }
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| f64::max(m, x.abs()))
}

/// The contribution view of an iterate.
fn state<'a>(sys: &'a System, inc: &Increment, u: &'a [f64], un: &'a [f64]) -> State<'a> {
    State {
        model: sys.model,
        dofs: &sys.dofs,
        u,
        u_converged: un,
        step: inc.step,
        increment: inc.increment,
        step_time: inc.t1,
        dt: inc.dt,
        step_period: inc.period,
        total_time: inc.t0 + inc.t1,
    }
}

impl Ctx<'_> {
    /// The tangent is symmetric unless the exact pressure load stiffness or an unsymmetric
    /// contribution enters it.
    fn symmetric(&self) -> bool {
        let press = !self.has_pressure || self.params.pressure_stiffness != PressureStiffness::Full;
        press && self.contribs.iter().all(|c| c.is_symmetric())
    }

    /// Contribution updates, then residual (and tangent) at `u`.
    fn evaluate(
        &mut self,
        inc: &Increment,
        u: &[f64],
        un: &[f64],
        tangent: bool,
        dup: Option<&[f64]>,
    ) -> Result<(), Failure> {
        let t = Instant::now();
        let mut changed = false;
        {
            let st = state(&self.sys, inc, u, un);
            for c in self.contribs.iter_mut() {
                match c.update(&st) {
                    Ok(Update::PatternChanged) => changed = true,
                    Ok(Update::Same) => {}
                    Err(e) => return Err(fail(e.to_string(), None, !e.recoverable)),
                }
            }
        }
        if changed && self.sys.rebuild_pattern(&self.contribs) {
            self.solver = None;
        }
        let mut ev = std::mem::replace(&mut self.eval, empty_eval());
        let st = state(&self.sys, inc, u, un);
        let r = self
            .sys
            .evaluate(&st, &inc.loads, tangent, dup, &self.contribs, &mut ev);
        self.info.evaluations += 1;
        self.info.element_loops_reused += usize::from(ev.part.reused);
        self.eval = ev;
        self.info.timings.assembly += t.elapsed();
        r.map_err(from_eval)
    }

    /// Factorises the current tangent and solves for the current right-hand side; an
    /// unsymmetric system by GMRES to the relative accuracy `eta` ([`forcing_term`]).
    fn linear_solve(&mut self, eta: f64) -> Result<Vec<f64>, Failure> {
        let sym = self.symmetric();
        let mut x = self.eval.rhs.clone();
        let pattern = &self.sys.pattern;
        let unsym = self.params.unsymmetric;
        let solver = self
            .solver
            .get_or_insert_with(|| DirectSolver::new(pattern, unsym));
        let done = solver
            .solve(
                pattern,
                self.sys.precond.as_ref(),
                &self.eval.values,
                sym,
                &mut x,
                eta,
            )
            .map_err(|e| fail(e.message, None, e.fatal))?;
        if let Some(t) = done.symbolic {
            self.info.symbolic_factorisations += 1;
            self.info.timings.symbolic += t;
            self.info.factor_nnz = solver.factor_nnz();
        }
        // A reused factor (an earlier system's, preconditioning GMRES) is no factorisation.
        match (done.reused, done.kind) {
            (true, _) => {}
            (false, Factorisation::Cholesky) => self.info.cholesky += 1,
            (false, Factorisation::Lblt) => self.info.lblt += 1,
            (false, Factorisation::Lu) => self.info.lu += 1,
        }
        if let Some(k) = done.gmres {
            self.info.gmres += 1;
            self.info.gmres_iterations += k;
        }
        self.info.lu_fallbacks += usize::from(done.lu_fallback);
        self.info.timings.factorisation += done.factorisation;
        self.info.timings.solve += done.solve;
        if x.iter().any(|v| !v.is_finite()) {
            return Err(fail(
                "singular tangent (non-finite correction)".into(),
                None,
                false,
            ));
        }
        Ok(x)
    }

    /// Adds η·δu (free equations only) to `u`.
    fn apply(&self, u: &mut [f64], du: &[f64], eta: f64) {
        for (g, &e) in self.sys.eq.iter().enumerate() {
            if e != PRESCRIBED {
                u[g] += eta * du[e];
            }
        }
    }

    /// s(η) = δu · r at the last evaluation (r = −rhs on the free equations).
    fn slope(&self, du: &[f64]) -> f64 {
        -du.iter()
            .zip(&self.eval.rhs)
            .map(|(a, b)| a * b)
            .sum::<f64>()
    }

    /// Resets the contributions to the converged state `un` for a new attempt.
    fn begin_increment(&mut self, inc: &Increment, un: &[f64]) {
        let st = state(&self.sys, inc, un, un);
        for c in self.contribs.iter_mut() {
            c.begin_increment(&st);
        }
    }

    /// The first iteration from `start`: K_ff Δu_f = −r_f − K_fp Δu_p at `start`, with Δu_p
    /// the change of the prescribed DOFs from `start` to their targets; returns the iterate
    /// (evaluated with its tangent) and the correction max(|Δu_f|, |Δu_p|).
    fn predict(
        &mut self,
        inc: &Increment,
        un: &[f64],
        start: &[f64],
    ) -> Result<(Vec<f64>, f64), Failure> {
        let mut dup = vec![0.0; un.len()];
        let mut u = start.to_vec();
        for &(g, v) in &inc.target {
            dup[g] = v - start[g];
            u[g] = v;
        }
        self.evaluate(inc, start, un, true, Some(&dup))?;
        let du = self.linear_solve(GMRES_TOL_MAX)?;
        self.apply(&mut u, &du, 1.0);
        let correction = max_abs(&du).max(max_abs(&dup));
        self.evaluate(inc, &u, un, true, None)?;
        Ok((u, correction))
    }

    /// Runs one increment from the converged displacement `un`.
    pub fn increment(
        &mut self,
        inc: &Increment,
        un: &[f64],
        rec: &mut IncrementRecord,
        obs: &mut dyn Observer,
    ) -> Result<Converged, Failure> {
        let p = self.params.clone();
        self.begin_increment(inc, un);
        let (mut u, mut correction) = match inc.start.as_deref().map(|s| self.predict(inc, un, s)) {
            // A start that cannot be evaluated or solved (an element inverted by the
            // extrapolation, a singular tangent) falls back to the converged state.
            Some(Err(f)) if !f.fatal => {
                self.begin_increment(inc, un);
                self.predict(inc, un, un)?
            }
            Some(r) => r?,
            None => self.predict(inc, un, un)?,
        };
        let mut eta = 1.0;
        let mut history: Vec<f64> = Vec::new();
        loop {
            let r = max_abs(&self.eval.rhs);
            let q = flux(&self.eval);
            let qt = (inc.q_sum + q) / (inc.q_count + 1) as f64;
            rec.force_scale = qt;
            let record = IterationRecord {
                residual: r,
                correction,
                line_search: eta,
            };
            obs.iteration(inc.step, inc.increment, &record);
            rec.iterations.push(record);
            history.push(r);
            let dumax = u
                .iter()
                .zip(un)
                .fold(0.0, |m: f64, (a, b)| m.max((a - b).abs()));
            let ok = if qt < p.zero_force {
                r <= p.zero_force
            } else {
                r <= p.linear_tolerance * qt
                    || (r <= p.residual_tolerance * qt
                        && correction <= p.correction_tolerance * dumax.max(f64::MIN_POSITIVE))
            };
            if ok {
                let st = state(&self.sys, inc, &u, un);
                let mut veto = None;
                for c in self.contribs.iter_mut() {
                    if let Verdict::Continue(why) = c.check_convergence(&st) {
                        veto = Some(why);
                    }
                }
                if veto.is_none() {
                    return Ok(Converged { u, q });
                }
                // A veto changes the contribution's state: re-evaluate before iterating.
                self.evaluate(inc, &u, un, true, None)?;
            }
            let k = history.len();
            if k >= p.max_iterations {
                return Err(fail(
                    format!("no convergence in {k} iterations (residual {r:e})"),
                    None,
                    false,
                ));
            }
            if k >= p.divergence_check_from && r > history[k - 2] && history[k - 2] > history[k - 3]
            {
                return Err(fail(
                    format!("diverging residual ({:e} → {r:e})", history[k - 3]),
                    None,
                    false,
                ));
            }
            if k >= p.rate_check_from && k >= 2 {
                // Abaqus' logarithmic rate check (I_R, I_C): the iterations still needed at
                // the rate r_k/r_{k−1} must not take the attempt beyond I_C.
                let rate = r / history[k - 2];
                let left = (p.residual_tolerance * qt / r).ln() / rate.ln();
                if rate >= 1.0 || k as f64 + left > p.max_iterations as f64 {
                    return Err(fail(
                        format!(
                            "slow convergence: residual {r:e} after {k} iterations at rate {rate:.3}"
                        ),
                        None,
                        false,
                    ));
                }
            }
            let du = self.linear_solve(forcing_term(r, qt))?;
            correction = max_abs(&du);
            let s0 = self.slope(&du);
            // Full step, halved if an element inverts.
            let mut trial = u.clone();
            eta = 1.0;
            let mut tries = 0;
            loop {
                trial.copy_from_slice(&u);
                self.apply(&mut trial, &du, eta);
                match self.evaluate(inc, &trial, un, true, None) {
                    Ok(()) => break,
                    Err(f) if f.element.is_some() && tries < 3 && !f.fatal => {
                        tries += 1;
                        eta *= 0.5;
                    }
                    Err(f) => return Err(f),
                }
            }
            let mut s = self.slope(&du);
            // Whether the last evaluation lacks the tangent the next iteration needs.
            let mut searched = false;
            for step in 1..=p.line_search_max {
                if s.abs() <= p.line_search_tolerance * s0.abs() {
                    break;
                }
                let denom = s0 - s;
                if denom.abs() < f64::MIN_POSITIVE {
                    break;
                }
                let next = (eta * s0 / denom).clamp(0.1, 1.0);
                if (next - eta).abs() < 1e-3 {
                    break;
                }
                eta = next;
                trial.copy_from_slice(&u);
                self.apply(&mut trial, &du, eta);
                // The last allowed step is the iterate whatever its slope: evaluated with
                // the tangent at once, not residual-only and then again with it.
                let last = step == p.line_search_max;
                self.evaluate(inc, &trial, un, last, None)?;
                s = self.slope(&du);
                searched = !last;
            }
            if searched {
                self.evaluate(inc, &trial, un, true, None)?;
            }
            correction *= eta;
            u = trial;
        }
    }
}

/// Empty evaluation buffers.
pub fn empty_eval() -> Eval {
    Eval {
        fint: Vec::new(),
        fext: Vec::new(),
        rhs: Vec::new(),
        values: Vec::new(),
        part: Default::default(),
    }
}
