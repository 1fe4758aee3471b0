//! Times the numeric supernodal Cholesky factorisation in f32 — the GMRES preconditioner
//! of the contact benchmark — on a 50 460-equation random SPD matrix with the pattern of
//! a 57 × 57 × 5 hex block (3 DOFs per node, bottom face fixed; the 50 k DOF indenter
//! deck has 57 × 57 foam cells): faer's `factorize_numeric_llt` (sequential, as the
//! solver ran it) against the tree-parallel factorisation of `src/trisolve/factor.rs` on
//! 1 and 2 threads, interleaved, median and spread over the repetitions; also the time of
//! the factorisation plan (once per symbolic analysis) and the largest difference of the
//! two factors relative to the largest entry, and the CPU time (user + sys) per
//! factorisation. The machine's load average is printed.
//!
//! Run: `cargo run --release -p seatlab-fem --example factor_time [REPS]`

use seatlab_fem::sparse;

#[allow(dead_code)] // the example uses the ordering and the factorisation only
#[path = "../src/cholesky.rs"]
mod cholesky;
#[path = "../tests/trisolve_mesh.rs"]
mod trisolve_mesh;

use cholesky::trisolve::{TreeFactor, TreeSolve};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::SparseColMatRef;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, SymmetricOrdering, factorize_symbolic_cholesky,
};
use faer::{Par, Side};
use std::time::Instant;

fn main() {
    let reps: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(9);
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
    let t0 = Instant::now();
    let tree = TreeSolve::new(&sym).expect("supernodal");
    let t_solve_plan = t0.elapsed().as_secs_f64() * 1e3;
    let t0 = Instant::now();
    let plan = TreeFactor::new(&tree, p).expect("u32 indices");
    let t_plan = t0.elapsed().as_secs_f64() * 1e3;
    println!(
        "n = {n}, factor {} entries, {} tasks; plans: solve {t_solve_plan:.1} ms, factorisation {t_plan:.1} ms",
        sym.len_val(),
        tree.tasks()
    );
    let a32: Vec<f32> = m.values.iter().map(|&v| v as f32).collect();
    let mut mem =
        MemBuffer::new(sym.factorize_numeric_llt_scratch::<f32>(Par::Seq, Default::default()));
    let mut l_faer = vec![0.0f32; sym.len_val()];
    let mut l_tree = vec![0.0f32; sym.len_val()];
    let pools = [1, 2].map(|t| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(t)
            .build()
            .expect("pool")
    });
    let names = ["faer, Par::Seq", "tree, 1 thread", "tree, 2 threads"];
    let mut times = vec![Vec::new(); names.len()];
    let mut cpu = vec![0.0; names.len()];
    for _ in 0..reps {
        for (k, t) in times.iter_mut().enumerate() {
            let c0 = cpu_seconds();
            let t0 = Instant::now();
            let ok = match k {
                0 => {
                    // faer's input: the matrix in f32 (the conversion is part of its cost).
                    let a32: Vec<f32> = m.values.iter().map(|&v| v as f32).collect();
                    sym.factorize_numeric_llt(
                        &mut l_faer,
                        SparseColMatRef::new(cholesky::symbolic_ref(p), &a32[..]),
                        Side::Lower,
                        LltRegularization::default(),
                        Par::Seq,
                        MemStack::new(&mut mem),
                        Default::default(),
                    )
                    .is_ok()
                }
                _ => pools[k - 1].install(|| plan.factor(&tree, &m.values, &mut l_tree)),
            };
            t.push(t0.elapsed().as_secs_f64() * 1e3);
            cpu[k] += (cpu_seconds() - c0) * 1e3 / reps as f64;
            assert!(ok, "{}: not SPD", names[k]);
        }
    }
    drop(a32);
    let scale = l_faer.iter().fold(0.0f32, |a, v| a.max(v.abs()));
    let diff = l_faer
        .iter()
        .zip(&l_tree)
        .fold(0.0f32, |a, (x, y)| a.max((x - y).abs()));
    println!(
        "max |L_faer − L_tree| / max |L| = {:.2e} (f32 ε = {:.2e})",
        diff / scale,
        f32::EPSILON
    );
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    println!("load average: {}", load.trim());
    for ((name, t), c) in names.iter().zip(&mut times).zip(&cpu) {
        t.sort_by(f64::total_cmp);
        println!(
            "{name:18} median {:8.1} ms  (min {:7.1}, max {:7.1}); CPU (user + sys) {c:7.1} ms",
            t[reps / 2],
            t[0],
            t[reps - 1]
        );
    }
}

/// User + system CPU time of this process so far (s), from /proc/self/stat (fields 14 and
/// 15, in clock ticks of 1/100 s on Linux); 0 where unavailable.
fn cpu_seconds() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    // The fields after the command name, which is in parentheses.
    let rest = stat.rsplit_once(')').map(|(_, r)| r).unwrap_or("");
    let f: Vec<f64> = rest
        .split_whitespace()
        .map(|x| x.parse().unwrap_or(0.0))
        .collect();
    if f.len() > 12 {
        (f[11] + f[12]) / 100.0
    } else {
        0.0
    }
}
