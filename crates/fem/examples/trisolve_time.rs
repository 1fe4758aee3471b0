//! Times the triangular solves with an f32 supernodal Cholesky factor — the GMRES
//! preconditioner of the contact benchmark — on a 50 460-equation random SPD matrix with
//! the pattern of a 57 × 57 × 5 hex block (3 DOFs per node, bottom face fixed; the 50 k
//! DOF indenter deck has 57 × 57 foam cells): faer's `solve_in_place_with_conj` (the
//! previous preconditioner: f64 → f32, solve, → f64; sequential and `Par::rayon`) against
//! the tree-parallel solve of `src/trisolve.rs` on 1 and 2 threads, and GMRES's other
//! product, y = K x (`Pattern::mul`, split in two column halves), on 1 and 2 threads. Median and spread of
//! the wall time per solve over 21 repetitions each, interleaved; the machine's load
//! average is printed beside them.
//!
//! Run: `cargo run --release -p seatlab-fem --example trisolve_time`

use seatlab_fem::sparse;

#[allow(dead_code)] // the example uses the ordering and the solve only
#[path = "../src/cholesky.rs"]
mod cholesky;
#[path = "../tests/trisolve_mesh.rs"]
mod trisolve_mesh;

use cholesky::trisolve::TreeSolve;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::SparseColMatRef;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, LltRef, SymmetricOrdering, factorize_symbolic_cholesky,
};
use faer::{Conj, MatMut, Par, Side};
use std::time::Instant;

const REPS: usize = 21;

fn main() {
    let m = trisolve_mesh::hex(57, 57, 5, 0, usize::MAX, 1);
    let p = &m.pattern;
    let n = p.n;
    let (fwd, inv) = cholesky::nested_dissection(p).expect("METIS");
    let sym = factorize_symbolic_cholesky(
        cholesky::symbolic_ref(p),
        Side::Lower,
        SymmetricOrdering::Custom(faer::perm::PermRef::new_checked(&fwd, &inv, n)),
        CholeskySymbolicParams::default(),
    )
    .expect("symbolic");
    let a32: Vec<f32> = m.values.iter().map(|&v| v as f32).collect();
    let mut l = vec![0.0f32; sym.len_val()];
    let mut mem = MemBuffer::new(
        sym.factorize_numeric_llt_scratch::<f32>(Par::Seq, Default::default())
            .or(sym.solve_in_place_scratch::<f32>(1, Par::rayon(2))),
    );
    sym.factorize_numeric_llt(
        &mut l,
        SparseColMatRef::new(cholesky::symbolic_ref(p), &a32[..]),
        Side::Lower,
        LltRegularization::default(),
        Par::Seq,
        MemStack::new(&mut mem),
        Default::default(),
    )
    .expect("SPD");
    let mut plan = TreeSolve::new(&sym).expect("supernodal");
    println!(
        "n = {n}, factor {} entries ({:.1} MB in f32), {} tasks",
        l.len(),
        l.len() as f64 * 4e-6,
        plan.tasks()
    );
    let mut rng = trisolve_mesh::Rng(5);
    let b: Vec<f64> = (0..n).map(|_| rng.uniform()).collect();
    let mut x32 = vec![0.0f32; n];
    let mut faer = |x: &mut [f64], par: Par| {
        x32.iter_mut()
            .zip(x.iter())
            .for_each(|(s, &v)| *s = v as f32);
        LltRef::new(&sym, &l).solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(&mut x32[..], n, 1),
            par,
            MemStack::new(&mut mem),
        );
        x.iter_mut().zip(&x32).for_each(|(d, &s)| *d = f64::from(s));
    };
    let pools = [1, 2].map(|t| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(t)
            .build()
            .expect("pool")
    });
    let names = [
        "faer, Par::Seq",
        "faer, Par::rayon (2 threads)",
        "tree, 1 thread",
        "tree, 2 threads",
        "K x, 1 thread",
        "K x, 2 threads",
    ];
    let mut y = vec![0.0; n];
    let mut times = vec![Vec::new(); names.len()];
    let mut x = b.clone();
    for _ in 0..REPS {
        for (k, t) in times.iter_mut().enumerate() {
            x.copy_from_slice(&b);
            let t0 = Instant::now();
            match k {
                0 => faer(&mut x, Par::Seq),
                1 => pools[1].install(|| faer(&mut x, Par::rayon(2))),
                2 => pools[0].install(|| plan.solve(&l, &mut x)),
                3 => pools[1].install(|| plan.solve(&l, &mut x)),
                4 => pools[0].install(|| p.mul(&m.values, &b, &mut y)),
                _ => pools[1].install(|| p.mul(&m.values, &b, &mut y)),
            }
            t.push(t0.elapsed().as_secs_f64() * 1e3);
        }
    }
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    println!("load average: {}", load.trim());
    for (name, t) in names.iter().zip(&mut times) {
        t.sort_by(f64::total_cmp);
        println!(
            "{name:30} median {:7.2} ms  (min {:6.2}, max {:6.2})",
            t[REPS / 2],
            t[0],
            t[REPS - 1]
        );
    }
}
