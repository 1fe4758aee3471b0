//! The tree-parallel numeric supernodal Cholesky factorisation (`src/trisolve/factor.rs`,
//! `split.rs`) against faer's `factorize_numeric_llt` on the same symbolic structure, for
//! random SPD matrices on hex-mesh patterns ordered by the solver's METIS nested
//! dissection (3 equations per node, nodes with 1–3 equations, a forest), f64 and f32:
//! - the factor entries: both factorisations are backward stable, L̂ L̂ᵀ = A + ΔA with
//!   |ΔA| ≤ γ_{m+1} |L̂||L̂ᵀ| (Higham 2002, *Accuracy and Stability of Numerical
//!   Algorithms*, 2nd ed., Thm. 10.3; m the longest supernode column), and the factor
//!   moves by ‖ΔL‖/‖L‖ ≲ κ(A) ‖ΔA‖/‖A‖ (Sun 1991, *SIAM J. Matrix Anal. Appl.* 12:1,
//!   first order), so the two factors differ by less than about 4 m u κ(A) relative;
//!   where no supernode is split the same kernels run in the same order as faer's and
//!   the bits are equal;
//! - the solve with the tree's f64 factor against faer's, bound as in `tests/trisolve.rs`;
//! - the same bits on 1 and 2 threads, with the in-supernode split forced on;
//! - only the lower triangle is read (the upper one is perturbed);
//! - an indefinite matrix or a NaN fails, and `Symmetric::factor` reports it as before:
//!   single precision → `None`, double precision → LBLᵀ.

use seatlab_fem::sparse;

#[allow(dead_code)] // the test uses the factorisation and its plans only
#[path = "../src/cholesky.rs"]
mod cholesky;
mod trisolve_mesh;

use cholesky::trisolve::{TreeFactor, TreeSolve};
use cholesky::{Kind, Precision, Symmetric};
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

/// The METIS-ordered supernodal symbolic factor of `m` (supernodal forced).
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

/// faer's LLᵀ of the values `a` (lower triangle read), `None` if it fails.
fn faer_factor<T: faer::traits::ComplexField + Copy>(
    sym: &SymbolicCholesky<usize>,
    m: &Mesh,
    a: &[T],
) -> Option<Vec<T>> {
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
    .ok()?;
    Some(l)
}

/// faer's solve of L Lᵀ x = b in f64.
fn faer_solve(sym: &SymbolicCholesky<usize>, l: &[f64], x: &mut [f64]) {
    let n = x.len();
    let mut mem = MemBuffer::new(sym.solve_in_place_scratch::<f64>(1, Par::Seq));
    LltRef::new(sym, l).solve_in_place_with_conj(
        Conj::No,
        MatMut::from_column_major_slice_mut(x, n, 1),
        Par::Seq,
        MemStack::new(&mut mem),
    );
}

fn max_abs(v: impl Iterator<Item = f64>) -> f64 {
    v.fold(0.0, |m, x| m.max(x.abs()))
}

/// κ₂(A) ≈ λ_max / λ_min by 60 power iterations on A and on A⁻¹ (faer's f64 factor).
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

/// The values of `m` with every strictly upper entry (row < column) replaced by noise,
/// which a factorisation reading the lower triangle must ignore.
fn upper_perturbed(m: &Mesh) -> Vec<f64> {
    let p = &m.pattern;
    let mut v = m.values.clone();
    let mut rnd = Rng(3);
    for j in 0..p.n {
        let col = p.colptr[j]..p.colptr[j + 1];
        for (vk, &i) in v[col.clone()].iter_mut().zip(&p.rowidx[col]) {
            if i < j {
                *vk = 1e3 * rnd.uniform();
            }
        }
    }
    v
}

/// One case with the in-supernode split from supernodes `split_from` wide on (`None`:
/// the library's width).
fn check(m: &Mesh, split_from: Option<usize>, label: &str) {
    let n = m.pattern.n;
    let sym = analyse(m);
    let tree = TreeSolve::new(&sym).expect("supernodal");
    assert!(tree.tasks() > 1, "{label}: a single task");
    let mut plan = TreeFactor::new(&tree, &m.pattern).unwrap();
    if let Some(w) = split_from {
        plan = plan.with_split_from(w);
    }
    let values = upper_perturbed(m);
    let l64 = faer_factor(&sym, m, &m.values).unwrap();
    let a32: Vec<f32> = m.values.iter().map(|&v| v as f32).collect();
    let l32 = faer_factor(&sym, m, &a32).unwrap();
    let kappa = condition(m, &sym, &l64);
    let mcol = tree.max_column() as f64;

    let mut t64 = vec![0.0f64; sym.len_val()];
    assert!(plan.factor(&tree, &values, &mut t64), "{label}: f64 failed");
    let mut t32 = vec![0.0f32; sym.len_val()];
    assert!(plan.factor(&tree, &values, &mut t32), "{label}: f32 failed");
    let d64 = max_abs(l64.iter().zip(&t64).map(|(a, b)| a - b)) / max_abs(l64.iter().copied());
    let d32 = max_abs(l32.iter().zip(&t32).map(|(a, b)| f64::from(a - b)))
        / max_abs(l32.iter().map(|&v| f64::from(v)));
    let (b64, b32) = (
        4.0 * mcol * f64::EPSILON / 2.0 * kappa,
        4.0 * mcol * f64::from(f32::EPSILON) / 2.0 * kappa,
    );

    let mut rnd = Rng(7);
    let b: Vec<f64> = (0..n).map(|_| rnd.uniform()).collect();
    let mut reference = b.clone();
    faer_solve(&sym, &l64, &mut reference);
    let mut x = b.clone();
    faer_solve(&sym, &t64, &mut x);
    let dx =
        max_abs(x.iter().zip(&reference).map(|(a, b)| a - b)) / max_abs(reference.iter().copied());
    println!(
        "{label}: n {n}, {} tasks, split {}, κ ≈ {kappa:.2e}: L f64 {d64:.1e} (bound {b64:.1e}), \
         L f32 {d32:.1e} (bound {b32:.1e}), solve {dx:.1e}",
        tree.tasks(),
        plan.splits(&tree)
    );
    assert!(
        d64 <= b64 && dx <= b64,
        "{label}: f64 {d64:e}, solve {dx:e} > {b64:e}"
    );
    assert!(d32 <= b32, "{label}: f32 {d32:e} > {b32:e}");
    if !plan.splits(&tree) {
        assert!(l64 == t64 && l32 == t32, "{label}: not faer's bits");
    }

    let on_threads = |threads: usize| {
        on(threads, || {
            let mut l = vec![0.0f32; sym.len_val()];
            assert!(plan.factor(&tree, &values, &mut l));
            l
        })
    };
    let (one, two) = (on_threads(1), on_threads(2));
    assert!(one == two, "{label}: 1 and 2 threads differ");
    assert!(one == t32, "{label}: the test's thread pool differs");
}

#[test]
fn tree_factor_matches_faer_three_equations_per_node() {
    check(&hex(12, 10, 6, 0, usize::MAX, 1), None, "12×10×6");
    check(
        &hex(12, 10, 6, 0, usize::MAX, 1),
        Some(24),
        "12×10×6, split from 24",
    );
}

#[test]
fn tree_factor_matches_faer_irregular_nodes_and_a_forest() {
    check(
        &hex(14, 9, 5, 5, usize::MAX, 2),
        Some(16),
        "14×9×5, DOFs dropped, split from 16",
    );
    check(
        &hex(16, 8, 4, 0, 7, 4),
        Some(20),
        "16×8×4 split in two, split from 20",
    );
}

/// The default split width is exercised where a supernode reaches it: the wide top
/// separator of a 30 × 30 × 3 slab (about 31 × 4 nodes of 3 equations).
#[test]
fn tree_factor_default_split_on_a_wide_separator() {
    let m = hex(30, 30, 3, 0, usize::MAX, 5);
    let sym = analyse(&m);
    let tree = TreeSolve::new(&sym).unwrap();
    let plan = TreeFactor::new(&tree, &m.pattern).unwrap();
    assert!(plan.splits(&tree), "no supernode reaches the default split");
    check(&m, None, "30×30×3, default split");
}

/// An indefinite matrix (one diagonal entry made negative) and a NaN fail in both
/// precisions, as faer's factorisation does; `Symmetric::factor` then gives `None` in
/// single precision and faer's LBLᵀ in double precision; on the SPD matrix it gives LLᵀ
/// whose solve matches faer's.
#[test]
fn bad_pivots_fail_and_symmetric_reports_them_as_before() {
    let m = hex(20, 20, 6, 0, usize::MAX, 6);
    let p = &m.pattern;
    let sym = analyse(&m);
    let tree = TreeSolve::new(&sym).unwrap();
    let plan = TreeFactor::new(&tree, p).unwrap();
    let mut bad = m.values.clone();
    let i = p.n / 3;
    let d = p.find(i, i).unwrap();
    bad[d] = -bad[d];
    let mut nan = m.values.clone();
    nan[p.find(p.n / 2, p.n / 2).unwrap()] = f64::NAN;
    for v in [&bad, &nan] {
        assert!(!plan.factor(&tree, v, &mut vec![0.0f64; sym.len_val()]));
        assert!(!plan.factor(&tree, v, &mut vec![0.0f32; sym.len_val()]));
        assert!(faer_factor(&sym, &m, v).is_none());
    }

    // Through the solver's interface (its own analysis picks the supernodal structure
    // for this size, so the tree path is the one taken).
    let mut s = Symmetric::analyse(p, Par::Seq).unwrap();
    assert!(s.tree_parallel(), "faer chose its simplicial structure");
    assert_eq!(s.factor(p, &bad, Precision::Single), None);
    assert_eq!(s.kind(), None);
    assert_eq!(s.factor(p, &bad, Precision::Double), Some(Kind::Lblt));
    let mut rnd = Rng(11);
    let b: Vec<f64> = (0..p.n).map(|_| rnd.uniform()).collect();
    let l64 = faer_factor(&sym, &m, &m.values).unwrap();
    let mut reference = b.clone();
    faer_solve(&sym, &l64, &mut reference);
    let kappa = condition(&m, &sym, &l64);
    for (precision, u) in [
        (Precision::Double, f64::EPSILON / 2.0),
        (Precision::Single, f64::from(f32::EPSILON) / 2.0),
    ] {
        assert_eq!(s.factor(p, &m.values, precision), Some(Kind::Llt));
        let mut x = b.clone();
        s.solve_in_place(&mut x);
        let dx = max_abs(x.iter().zip(&reference).map(|(a, b)| a - b))
            / max_abs(reference.iter().copied());
        let bound = 4.0 * tree.max_column() as f64 * u * kappa;
        println!("Symmetric {precision:?}: solve {dx:.1e} (bound {bound:.1e})");
        assert!(dx <= bound, "{precision:?}: {dx:e} > {bound:e}");
    }
}
