//! The linear solves of `seatlab_fem::linsolve` against manufactured solutions x*
//! (b = K x*): LU and preconditioned GMRES on an unsymmetric system, a factor of an
//! earlier system reused as GMRES's preconditioner to the requested tolerance, the
//! refactorisation when GMRES fails with an old factor, and the fallbacks of the
//! single-precision factor (indefinite K_s, f32 range exceeded).

use seatlab_fem::linsolve::{DirectSolver, Factorisation, GMRES_MAX_ITERATIONS, GMRES_TOL_MIN};
use seatlab_fem::params::UnsymmetricSolver;
use seatlab_fem::sparse::{Pattern, SubPattern};

/// A chain of `nodes` three-DOF nodes, each coupled to its neighbour.
fn chain(nodes: usize) -> Pattern {
    let eq: Vec<usize> = (0..3 * nodes).collect();
    let groups: Vec<Vec<usize>> = (0..nodes - 1).map(|a| vec![a, a + 1]).collect();
    Pattern::build(
        &eq,
        |n| 3 * n..3 * n + 3,
        nodes,
        groups.iter().map(|g| &g[..]),
    )
}

/// Values on `p`: `diag(row)` on the diagonal, −1/(1 + |i − j|) off it, plus an
/// unsymmetric part of relative size `skew` (like a friction tangent).
fn values(p: &Pattern, diag: impl Fn(usize) -> f64, skew: f64) -> Vec<f64> {
    let mut v = vec![0.0; p.nnz()];
    for col in 0..p.n {
        let cols = p.colptr[col]..p.colptr[col + 1];
        for (vq, &row) in v[cols.clone()].iter_mut().zip(&p.rowidx[cols]) {
            let sym = if row == col {
                diag(row)
            } else {
                -1.0 / (1.0 + (row as f64 - col as f64).abs())
            };
            let s = skew * ((row * 7 + col * 3) % 5) as f64 / 5.0;
            *vq = sym + if row > col { s } else { -0.5 * s };
        }
    }
    v
}

fn rhs(p: &Pattern, v: &[f64], x: &[f64]) -> Vec<f64> {
    let mut b = vec![0.0; p.n];
    p.mul(v, x, &mut b);
    b
}

/// Largest |x_i − x*_i| / max |x*|.
fn error(x: &[f64], xs: &[f64]) -> f64 {
    let scale = xs.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    x.iter()
        .zip(xs)
        .fold(0.0f64, |m, (a, c)| m.max((a - c).abs()))
        / scale
}

fn exact(n: usize) -> Vec<f64> {
    (0..n).map(|i| (0.37 * i as f64).cos()).collect()
}

/// SPD plus a 30 % unsymmetric perturbation: LU and GMRES on the factor of K_s both
/// reproduce x*, and the symmetric route solves K_s.
#[test]
fn gmres_and_lu_solve_an_unsymmetric_system() {
    let p = chain(40);
    let v = values(&p, |_| 6.0, 0.3);
    let xs = exact(p.n);
    let b = rhs(&p, &v, &xs);
    for mode in [UnsymmetricSolver::Gmres, UnsymmetricSolver::Lu] {
        let mut s = DirectSolver::new(&p, mode);
        let mut x = b.clone();
        let done = s.solve(&p, None, &v, false, &mut x, GMRES_TOL_MIN).unwrap();
        assert_eq!(done.gmres.is_some(), mode == UnsymmetricSolver::Gmres);
        assert!(!done.lu_fallback && !done.reused);
        let err = error(&x, &xs);
        assert!(err < 1e-11, "{mode:?}: error {err}");
    }
    let t = p.transpose_positions();
    let ks: Vec<f64> = (0..p.nnz()).map(|q| 0.5 * (v[q] + v[t[q]])).collect();
    let mut x = rhs(&p, &ks, &xs);
    let mut s = DirectSolver::new(&p, UnsymmetricSolver::Gmres);
    let done = s.solve(&p, None, &ks, true, &mut x, GMRES_TOL_MIN).unwrap();
    assert_eq!(done.kind, Factorisation::Cholesky);
    let err = error(&x, &xs);
    assert!(err < 1e-11, "K_s: error {err}");
}

/// The second system on a pattern (a changed tangent: diagonal +40 % on every third
/// equation, twice the skew) is solved with the first system's factor — the cost rule
/// always keeps a factor for its second use, since T_f > 0 — and GMRES still reaches the
/// requested tolerance on the *current* K. A symmetric K is factorised afresh each time.
#[test]
fn an_old_factor_preconditions_a_changed_system_to_the_requested_tolerance() {
    let p = chain(60);
    let xs = exact(p.n);
    let first = values(&p, |_| 6.0, 0.3);
    let second = values(&p, |i| if i % 3 == 0 { 8.4 } else { 6.0 }, 0.6);
    for tol in [1e-6, 1e-10] {
        let mut s = DirectSolver::new(&p, UnsymmetricSolver::Gmres);
        let mut x = rhs(&p, &first, &xs);
        let fresh = s.solve(&p, None, &first, false, &mut x, tol).unwrap();
        assert!(!fresh.reused);
        let mut x = rhs(&p, &second, &xs);
        let done = s.solve(&p, None, &second, false, &mut x, tol).unwrap();
        assert!(done.reused && !done.lu_fallback, "{done:?}");
        let (k0, k1) = (fresh.gmres.unwrap(), done.gmres.unwrap());
        assert!(k1 > k0, "an old factor costs iterations: {k1} vs {k0}");
        assert_eq!(done.factorisation, std::time::Duration::ZERO);
        // The preconditioned residual bounds the error to about tol × cond(M⁻¹K).
        let err = error(&x, &xs);
        assert!(err < 30.0 * tol, "tol {tol}: error {err}");
        assert!(err > 1e-15, "a solve to {tol} is not exact");
    }
    // A symmetric K is always factorised afresh and solved directly.
    let mut s = DirectSolver::new(&p, UnsymmetricSolver::Gmres);
    for scale in [1.0, 1.3] {
        let k: Vec<f64> = values(&p, |i| if i % 2 == 0 { 6.0 * scale } else { 6.0 }, 0.0);
        let mut x = rhs(&p, &k, &xs);
        let done = s.solve(&p, None, &k, true, &mut x, 1e-10).unwrap();
        assert!(
            !done.reused && !done.single && done.gmres.is_none(),
            "{done:?}"
        );
        let err = error(&x, &xs);
        assert!(err < 1e-12, "symmetric: error {err}");
    }
}

/// An old factor that no longer preconditions — the second system is D K D with D
/// diagonal, its entries between 10⁻² and 10² (the fresh factor of D K_s D preconditions
/// it as well as K_s does K, but the old one leaves 900 scattered eigenvalues that GMRES(60)
/// cannot resolve within its budget) — is refactorised and GMRES retried, no LU fallback.
#[test]
fn a_failed_solve_with_an_old_factor_refactorises_and_retries() {
    let p = chain(300);
    let xs = exact(p.n);
    let first = values(&p, |_| 6.0, 0.3);
    let d = |i: usize| 10f64.powf(2.0 * ((i as f64 * 0.618_034).fract() * 2.0 - 1.0));
    let mut second = first.clone();
    for col in 0..p.n {
        let cols = p.colptr[col]..p.colptr[col + 1];
        for (vq, &row) in second[cols.clone()].iter_mut().zip(&p.rowidx[cols]) {
            *vq *= d(row) * d(col);
        }
    }
    let mut s = DirectSolver::new(&p, UnsymmetricSolver::Gmres);
    let mut x = rhs(&p, &first, &xs);
    s.solve(&p, None, &first, false, &mut x, 1e-10).unwrap();
    let mut x = rhs(&p, &second, &xs);
    let done = s.solve(&p, None, &second, false, &mut x, 1e-10).unwrap();
    assert!(!done.reused && !done.lu_fallback, "{done:?}");
    assert!(
        done.gmres.unwrap() > GMRES_MAX_ITERATIONS,
        "the failed attempt's iterations are counted: {done:?}"
    );
    let err = error(&x, &xs);
    assert!(err < 1e-8, "error {err}");
}

/// An indefinite K_s (every fifth diagonal entry −6): the f32 LLᵀ meets a negative pivot,
/// so the f64 route takes over — LLᵀ fails too, and GMRES on LBLᵀ solves K to 1e-12.
#[test]
fn an_indefinite_k_s_falls_back_from_the_single_precision_factor_to_lblt() {
    let p = chain(40);
    let v = values(&p, |i| if i % 5 == 0 { -6.0 } else { 6.0 }, 0.3);
    let xs = exact(p.n);
    let mut x = rhs(&p, &v, &xs);
    let mut s = DirectSolver::new(&p, UnsymmetricSolver::Gmres);
    let done = s.solve(&p, None, &v, false, &mut x, GMRES_TOL_MIN).unwrap();
    assert_eq!(done.kind, Factorisation::Lblt);
    assert!(!done.single && !done.lu_fallback, "{done:?}");
    let err = error(&x, &xs);
    assert!(err < 1e-11, "error {err}");
}

/// The single-precision factor preconditions an ordinary system (GMRES in f64 still
/// reaches 1e-12), but a solution beyond f32's range (K ~ 1e-20, x ~ 1e40 > 3.4e38)
/// makes its solve overflow: GMRES stops at once and is retried on the f64 factor.
#[test]
fn the_single_precision_factor_is_used_and_gives_way_to_f64_when_it_fails() {
    let p = chain(40);
    let v = values(&p, |_| 6.0, 0.3);
    let xs = exact(p.n);
    let mut x = rhs(&p, &v, &xs);
    let mut s = DirectSolver::new(&p, UnsymmetricSolver::Gmres);
    let done = s.solve(&p, None, &v, false, &mut x, GMRES_TOL_MIN).unwrap();
    assert!(done.single && done.gmres.unwrap() > 0, "{done:?}");
    let err = error(&x, &xs);
    assert!(err < 1e-11, "f32 factor: error {err}");
    let tiny: Vec<f64> = v.iter().map(|a| a * 1e-20).collect();
    let huge: Vec<f64> = xs.iter().map(|a| a * 1e40).collect();
    let mut x = rhs(&p, &tiny, &huge);
    let mut s = DirectSolver::new(&p, UnsymmetricSolver::Gmres);
    let done = s.solve(&p, None, &tiny, false, &mut x, 1e-10).unwrap();
    assert_eq!(done.kind, Factorisation::Cholesky);
    assert!(!done.single && !done.lu_fallback, "{done:?}");
    let err = error(&x, &huge);
    assert!(err < 1e-9, "f64 after the f32 overflow: error {err}");
}

/// A preconditioner on part of the pattern (`SubPattern`: a chain of 40 nodes, each also
/// coupled to the node two along, whose factor keeps only the nearest-neighbour blocks):
/// GMRES still solves the whole system to x* — the unsymmetric one and a symmetric one,
/// which then goes through GMRES too, since the factor is no longer of K.
#[test]
fn a_preconditioner_on_part_of_the_pattern_still_solves_the_whole_system() {
    let nodes = 40;
    let eq: Vec<usize> = (0..3 * nodes).collect();
    let groups: Vec<Vec<usize>> = (0..nodes - 2).map(|a| vec![a, a + 1, a + 2]).collect();
    let p = Pattern::build(
        &eq,
        |n| 3 * n..3 * n + 3,
        nodes,
        groups.iter().map(|g| &g[..]),
    );
    let sub = SubPattern::of(&p, chain(nodes)).expect("the chain is part of the wider band");
    assert!(sub.pattern.nnz() < p.nnz());
    for (k, &q) in sub.positions.iter().enumerate() {
        let col = sub.pattern.colptr.partition_point(|&s| s <= k) - 1;
        assert_eq!(p.find(sub.pattern.rowidx[k], col), Some(q));
    }
    assert!(
        SubPattern::of(&chain(nodes), p.clone()).is_none(),
        "not a part"
    );
    let xs = exact(p.n);
    for skew in [0.3, 0.0] {
        let v = values(&p, |_| 6.0, skew);
        let mut x = rhs(&p, &v, &xs);
        let mut s = DirectSolver::new(&p, UnsymmetricSolver::Gmres);
        let done = s
            .solve(&p, Some(&sub), &v, skew == 0.0, &mut x, GMRES_TOL_MIN)
            .unwrap();
        assert!(done.gmres.is_some_and(|it| it > 1), "{:?}", done.gmres);
        assert!(!done.lu_fallback);
        let err = error(&x, &xs);
        assert!(err < 1e-10, "skew {skew}: error {err}");
    }
}
