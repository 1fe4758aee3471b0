//! Hyperfoam block benchmark (see `seatlab_fem::bench`): time per Newton iteration split into
//! assembly, factorisation and solve, total time and peak memory.
//!
//! Run: `cargo run --release -p seatlab-fem --example bench -- 30000 150000`
//! (arguments: target DOF counts; default 30000).

fn main() {
    let targets: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let targets = if targets.is_empty() {
        vec![30_000]
    } else {
        targets
    };
    for t in targets {
        match seatlab_fem::bench::run(t, &seatlab_fem::SolverParams::default()) {
            Ok(r) => println!("{r}"),
            Err(e) => {
                eprintln!("benchmark at {t} DOFs failed: {e}");
                std::process::exit(1);
            }
        }
    }
}
