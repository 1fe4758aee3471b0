//! When to refactorise the preconditioner of [`super::DirectSolver`].
//!
//! The factor of K_s = (K + Kᵀ)/2 only preconditions GMRES, which solves the *current* K
//! to the forcing term η: a factor of an earlier tangent (an earlier Newton iteration or
//! increment) gives the same Newton correction to η, at the price of more GMRES iterations
//! as the tangent drifts from it ("lagging the preconditioner": Knoll & Keyes 2004,
//! *J. Comput. Phys.* 193:357, §3.2). A factor and the solves made with it form a cycle of
//! cost T_f + Σ_j c_j, counted in GMRES iterations so that the decisions (and the answer)
//! do not depend on the machine's load: c_j = k_j + 1 for k_j iterations (the extra one:
//! M⁻¹b), T_f = [`super::FACTOR_COST`] iterations (measured). Solve j buys
//! d_j = log₁₀(1/η_j) decades of residual reduction. The cost per decade of the cycle,
//!
//!   g = (T_f + Σ_j c_j) / Σ_j d_j   [iterations per decade],
//!
//! falls by one more solve with the factor exactly when that solve costs less per decade
//! than g (g_{k+1} < g_k ⇔ c_{k+1}/d_{k+1} < g_k). The cost per decade grows with
//! the age of the factor, so g is least when the next solve would cost more than g — the
//! rule of the optimal replacement of an ageing machine (replace when the marginal cost
//! reaches the average; Barlow & Proschan 1965, *Mathematical Theory of Reliability*,
//! ch. 4). The next solve's cost per decade is predicted from the last two, as the rate
//! r_k = c_k/d_k extrapolated along its trend and never below the last one:
//!
//!   r̂_{k+1} = max(r_k, 2 r_k − r_{k−1})   (r̂_2 = r_1),
//!
//! and the factor is kept while r̂_{k+1} < g_k. The cost grows with the factor's age, so
//! the last rate alone under-predicts the next: on the 50 k DOF indenter (one sparsity
//! pattern for the whole run, the factor spanning increments) a factor used for solves of
//! 10, 11, 14 iterations was kept for a fourth of 26, where a fresh factor costs 12 + 9.
//! Measured there (`gen_decks.py 33.1 57 4`, HEAD 3ed8b32 with and without this rule;
//! the same 23 increments, 109 Newton iterations, RF3 = −124.4938 N): the last rate 1357
//! GMRES iterations and 30 factorisations, the extrapolated one 1203 and 39; the
//! factorisations and solves 32.8 → 29.5 s (load 2.3) and 41.8 → 42.2 s (load 1–3), a pair
//! each: the saving (predicted ≈ 1 s at 15 ms per iteration, 0.17 s per factorisation) is
//! within the machine's noise. [`super::FACTOR_COST`] = 10 instead of 12 changed the
//! Newton history (110 iterations) and saved less (1307 GMRES iterations, 33
//! factorisations).
//! The prediction is only a heuristic (a solve can still fail), so a failed GMRES with
//! an old factor refactorises and retries in [`super::DirectSolver`].

/// The smallest number of decades a solve is credited with (η ≥ 0.1 still costs a solve).
const MIN_DECADES: f64 = 1.0;

/// The cost record of the factor in use (in GMRES iterations).
#[derive(Clone, Debug, Default)]
pub struct Cycle {
    factor: f64,
    cost: f64,
    decades: f64,
    last_rate: f64,
    previous_rate: f64,
    solves: usize,
}

impl Cycle {
    /// A cycle begun by a factorisation that costs `factor` iterations.
    pub fn new(factor: f64) -> Self {
        Cycle {
            factor,
            ..Cycle::default()
        }
    }

    /// Records a solve with the factor: its GMRES iterations and the relative tolerance
    /// it reached.
    pub fn record(&mut self, iterations: usize, eta: f64) {
        let d = (1.0 / eta).log10().max(MIN_DECADES);
        let c = (iterations + 1) as f64;
        self.cost += c;
        self.decades += d;
        self.previous_rate = self.last_rate;
        self.last_rate = c / d;
        self.solves += 1;
    }

    /// Whether the next solve should use the factor again: r̂_{k+1} < g_k.
    pub fn keep(&self) -> bool {
        let predicted = if self.solves >= 2 {
            self.last_rate
                .max(2.0 * self.last_rate - self.previous_rate)
        } else {
            self.last_rate
        };
        self.solves == 0 || predicted * self.decades < self.factor + self.cost
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A factor worth 12 iterations, solves to η = 1e-6 (6 decades): the fresh solve takes
    /// 4 iterations (cost 5), the next 19 (cost 20). g after k solves is (12 + Σc)/(6k);
    /// the first reuse is predicted at the last rate, later ones along the trend.
    #[test]
    fn keeps_the_factor_while_the_predicted_solve_costs_less_than_the_cycle_average() {
        let mut c = Cycle::new(12.0);
        assert!(c.keep(), "a fresh factor is always used");
        c.record(4, 1e-6); // r̂ = 5/6 per decade < (12 + 5)/6
        assert!(c.keep());
        c.record(19, 1e-6); // r̂ = max(20, 2·20 − 5)/6 = 35/6 > (12 + 25)/12
        assert!(
            !c.keep(),
            "a solve dearer than the average per solve ends the cycle"
        );
        // A slow rise: costs 9, 10 → r̂ = 11/6 < (12 + 19)/12, kept; the last rate alone
        // would keep after 9, 10, 13 (13 < (12 + 32)/3) where the trend, 16, ends it.
        let mut c = Cycle::new(12.0);
        c.record(8, 1e-6);
        c.record(9, 1e-6);
        assert!(c.keep());
        c.record(12, 1e-6);
        assert!(!c.keep(), "16 per solve predicted > (12 + 32)/3");
        // A falling rate predicts the last one, not less: costs 5, 30, 20 at no factor
        // cost → r̂ = 20/6 per decade, 60 > 0 + 55 (the trend alone, 10/6, would keep).
        let mut c = Cycle::new(0.0);
        c.record(4, 1e-6);
        c.record(29, 1e-6);
        c.record(19, 1e-6);
        assert!(!c.keep());
        // Per decade: twice the cost at twice the decades is the same rate.
        let mut c = Cycle::new(12.0);
        c.record(4, 1e-3); // 5/3 per decade
        c.record(9, 1e-6); // 10/6: r̂ = max(10/6, 20/6 − 10/6) = 10/6 < (12 + 15)/9
        assert!(c.keep());
        // A tolerance looser than 0.1 is credited one decade, never zero or negative.
        let mut c = Cycle::new(1.0);
        c.record(0, 0.5); // 1 < 1 + 1
        assert!(c.keep());
        c.record(2, 2.0); // r̂ = max(3, 6 − 1) = 5 per decade vs (1 + 4)/2
        assert!(!c.keep());
    }
}
