//! Quick look at the optimisers on one problem: `cargo run --release -p seatlab-study
//! --example quick_bench -- zdt1 moga2 3`.
use seatlab_study::bench::run_benchmark;
use seatlab_study::optimize::Algorithm;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let alg = match a.get(2).map(String::as_str) {
        Some("nsga2") => Algorithm::Nsga2(Default::default()),
        _ => Algorithm::Moga2(Default::default()),
    };
    let seeds = a.get(3).and_then(|s| s.parse().ok()).unwrap_or(3);
    let r = run_benchmark(
        a.get(1).map_or("zdt1", String::as_str),
        &alg,
        seeds,
        100,
        100,
    )
    .unwrap();
    for s in &r.seeds {
        println!(
            "seed {} hv {:.4} igd {:.4} n {} t {:.2}s",
            s.seed,
            s.hypervolume,
            s.igd,
            s.front.len(),
            s.seconds
        );
    }
    println!(
        "median hv {:.4} igd {:.4}",
        r.median.hypervolume, r.median.igd
    );
}
