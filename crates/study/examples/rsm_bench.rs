//! RSM accuracy on Borehole and wing weight: `cargo run --release -p seatlab-study
//! --example rsm_bench`.
use seatlab_study::bench_rsm::run_rsm_benchmark;
use seatlab_study::rsm::Technique;

fn main() {
    for f in ["borehole", "wing_weight"] {
        let r = run_rsm_benchmark(f, &Technique::defaults(), 0, None).unwrap();
        for s in &r.scores {
            println!(
                "{f} {:20} R2 {:.5} MAE {:.4} ({:.2}s)",
                s.technique, s.r2, s.mae, s.fit_seconds
            );
        }
    }
}
