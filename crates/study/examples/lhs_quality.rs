//! Space filling of the optimised Latin hypercube at the thesis' size (100 runs × 9
//! variables), five seeds: `cargo run --release -p seatlab-study --example lhs_quality`.
//! Compare with bench/lhs_compare.py (scipy's LatinHypercube).
use seatlab_study::doe::{centred_l2_discrepancy, latin_hypercube, max_abs_correlation};

fn main() {
    for seed in 0..5 {
        let t = std::time::Instant::now();
        let x = latin_hypercube(100, 9, seed, None);
        println!(
            "seed {seed}: CD2 {:.5}  max|r| {:.4}  ({:.2} s)",
            centred_l2_discrepancy(&x),
            max_abs_correlation(&x),
            t.elapsed().as_secs_f64()
        );
    }
}
