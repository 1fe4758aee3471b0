//! The tree-parallel supernodal triangular solve (`src/trisolve.rs`) against faer's own
//! solve on the same factor, for random SPD matrices on hex-mesh patterns ordered by the
//! solver's METIS nested dissection: several supernode shapes (3 equations per node, nodes
//! with 1–3 equations, a thin slab, a forest of two unconnected blocks), f64 and f32
//! factors; and the same bits on 1 and 2 threads.
//!
//! Accuracy bound: both solves are backward stable — each computes (L + ΔL)(L + ΔL)ᵀ x = b
//! with |ΔL| ≤ γ_m |L|, m the longest column of a supernode (Higham 2002, *Accuracy and
//! Stability of Numerical Algorithms*, Thm. 8.5 and §10.1) — so their relative forward
//! errors are below about 2 m u κ(K) each (u the unit round-off of the arithmetic) and
//! their difference below 4 m u κ(K). κ(K) is estimated here by power iterations.

use seatlab_fem::sparse;

#[allow(dead_code)] // the test uses the factorisation helpers and the solve only
#[path = "../src/cholesky.rs"]
mod cholesky;
mod trisolve_mesh;

use cholesky::trisolve::TreeSolve;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::SparseColMatRef;
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, LltRef, SymbolicCholesky, SymmetricOrdering,
    factorize_symbolic_cholesky,
};
use faer::{Conj, MatMut, Par, Side};
use trisolve_mesh::{Mesh, Rng, hex};

/// The METIS-ordered supernodal symbolic factor of `m` (supernodal forced: faer would
/// pick its simplicial code for the smallest matrices).
fn analyse(m: &Mesh) -> SymbolicCholesky<usize> {
    let p = &m.pattern;
    let (fwd, inv) = cholesky::nested_dissection(p).unwrap();
    let params = CholeskySymbolicParams {
        supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL,
        ..Default::default()
    };
    factorize_symbolic_cholesky(
        cholesky::symbolic_ref(p),
        Side::Lower,
        SymmetricOrdering::Custom(faer::perm::PermRef::new_checked(&fwd, &inv, p.n)),
        params,
    )
    .unwrap()
}

/// faer's LLᵀ of the values `a` (lower triangle read) on `m`'s pattern.
fn factor<T: faer::traits::ComplexField + Copy>(
    sym: &SymbolicCholesky<usize>,
    m: &Mesh,
    a: &[T],
) -> Vec<T> {
    let mut l = vec![a[0]; sym.len_val()];
    let mut mem =
        MemBuffer::new(sym.factorize_numeric_llt_scratch::<T>(Par::Seq, Default::default()));
    let mat = SparseColMatRef::new(cholesky::symbolic_ref(&m.pattern), a);
    sym.factorize_numeric_llt(
        &mut l,
        mat,
        Side::Lower,
        LltRegularization::default(),
        Par::Seq,
        MemStack::new(&mut mem),
        Default::default(),
    )
    .unwrap();
    l
}

/// faer's solve of L Lᵀ x = b.
fn faer_solve<T: faer::traits::ComplexField>(sym: &SymbolicCholesky<usize>, l: &[T], x: &mut [T]) {
    let n = x.len();
    let mut mem = MemBuffer::new(sym.solve_in_place_scratch::<T>(1, Par::Seq));
    LltRef::new(sym, l).solve_in_place_with_conj(
        Conj::No,
        MatMut::from_column_major_slice_mut(x, n, 1),
        Par::Seq,
        MemStack::new(&mut mem),
    );
}

fn norm_inf(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

fn rel_diff(a: &[f64], b: &[f64]) -> f64 {
    let d: Vec<f64> = a.iter().zip(b).map(|(x, y)| x - y).collect();
    norm_inf(&d) / norm_inf(b)
}

/// κ₂(K) ≈ λ_max / λ_min by 60 power iterations on K and on K⁻¹ (faer's f64 solve).
fn condition(m: &Mesh, sym: &SymbolicCholesky<usize>, l: &[f64]) -> f64 {
    let n = m.pattern.n;
    let mut rnd = Rng(99);
    let start: Vec<f64> = (0..n).map(|_| rnd.uniform()).collect();
    let power = |apply: &mut dyn FnMut(&[f64]) -> Vec<f64>| {
        let mut v = start.clone();
        let mut lambda = 0.0;
        for _ in 0..60 {
            let w = apply(&v);
            let vv: f64 = v.iter().map(|x| x * x).sum();
            lambda = v.iter().zip(&w).map(|(a, b)| a * b).sum::<f64>() / vv;
            let nw = w.iter().map(|x| x * x).sum::<f64>().sqrt();
            v = w.iter().map(|x| x / nw).collect();
        }
        lambda
    };
    let max = power(&mut |v| {
        let mut y = vec![0.0; n];
        m.pattern.mul(&m.values, v, &mut y);
        y
    });
    let inv_min = power(&mut |v| {
        let mut y = v.to_vec();
        faer_solve(sym, l, &mut y);
        y
    });
    max * inv_min
}

/// Runs `f` on a rayon pool of `threads`.
fn on<R: Send>(threads: usize, f: impl FnOnce() -> R + Send) -> R {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(f)
}

/// One case: the f64 factor solved by faer and by the tree (bound with u₆₄); the f32
/// factor solved by the tree against faer's f64 solve with the same f32 values widened
/// (the same operator in f64 arithmetic: bound with u₆₄), and faer's f32 solve farther
/// from it than the tree's; the same bits on 1 and 2 threads and on repetition.
fn check(m: &Mesh, label: &str) {
    let n = m.pattern.n;
    let sym = analyse(m);
    let mut plan = TreeSolve::new(&sym).expect("supernodal");
    assert!(
        plan.tasks() > 1,
        "{label}: a single task does not test the tree"
    );
    let l64 = factor(&sym, m, &m.values);
    let a32: Vec<f32> = m.values.iter().map(|&v| v as f32).collect();
    let l32 = factor(&sym, m, &a32);
    let l32w: Vec<f64> = l32.iter().map(|&v| f64::from(v)).collect();
    let kappa = condition(m, &sym, &l64);
    let bound = 4.0 * plan.max_column() as f64 * f64::EPSILON / 2.0 * kappa;
    let mut rnd = Rng(7);
    let b: Vec<f64> = (0..n).map(|_| rnd.uniform()).collect();

    let mut reference = b.clone();
    faer_solve(&sym, &l64, &mut reference);
    let mut x = b.clone();
    plan.solve(&l64, &mut x);
    let d64 = rel_diff(&x, &reference);

    let mut reference32 = b.clone();
    faer_solve(&sym, &l32w, &mut reference32);
    let mut x32 = b.clone();
    plan.solve(&l32, &mut x32);
    let d32 = rel_diff(&x32, &reference32);
    let mut faer32: Vec<f32> = b.iter().map(|&v| v as f32).collect();
    faer_solve(&sym, &l32, &mut faer32);
    let faer32: Vec<f64> = faer32.iter().map(|&v| f64::from(v)).collect();
    let df = rel_diff(&faer32, &reference32);
    println!(
        "{label}: n {n}, {} tasks, κ ≈ {kappa:.2e}, bound {bound:.1e}: f64 {d64:.1e}, f32 factor {d32:.1e} (faer's f32 solve {df:.1e})",
        plan.tasks()
    );
    assert!(
        d64 <= bound && d32 <= bound,
        "{label}: {d64:e}, {d32:e} > {bound:e}"
    );
    assert!(df > 10.0 * d32, "{label}: f32 arithmetic {df:e} vs {d32:e}");

    let solve_on = |threads: usize, l: &[f32]| {
        on(threads, || {
            let mut plan = TreeSolve::new(&sym).unwrap();
            let mut x = b.clone();
            plan.solve(l, &mut x);
            let mut again = b.clone();
            plan.solve(l, &mut again);
            assert_eq!(x, again, "{label}: a repeated solve differs");
            x
        })
    };
    let (one, two) = (solve_on(1, &l32), solve_on(2, &l32));
    assert_eq!(one, two, "{label}: 1 and 2 threads differ");
    assert_eq!(one, x32, "{label}: the test's thread pool differs");
}

#[test]
fn tree_solve_matches_faer_three_equations_per_node() {
    check(&hex(12, 10, 6, 0, usize::MAX, 1), "12×10×6");
}

#[test]
fn tree_solve_matches_faer_irregular_nodes_and_thin_slab() {
    check(&hex(14, 9, 5, 5, usize::MAX, 2), "14×9×5, DOFs dropped");
    check(&hex(40, 3, 2, 11, usize::MAX, 3), "40×3×2 slab");
}

#[test]
fn tree_solve_matches_faer_on_a_forest() {
    check(&hex(16, 8, 4, 0, 7, 4), "16×8×4 split in two");
}
