//! `seatlab bench fem [--dofs N ...]`: the hyperfoam block benchmark of `seatlab_fem::bench`
//! (time per Newton iteration split into assembly, factorisation and solve, total time, peak
//! memory), one line block per requested size.

use seatlab_fem::SolverParams;

#[derive(clap::Args)]
pub struct BenchArgs {
    #[command(subcommand)]
    pub target: BenchTarget,
}

#[derive(clap::Subcommand)]
pub enum BenchTarget {
    /// The nonlinear FE solver on a hyperfoam block pressed 30 % between glued platens.
    Fem {
        /// Target numbers of DOFs (one run each, in this process: peak memory is cumulative).
        #[arg(long, num_args = 1.., default_values_t = [30_000usize])]
        dofs: Vec<usize>,
        /// Worker threads for assembly (0 = all cores).
        #[arg(long, default_value_t = 0)]
        threads: usize,
    },
}

pub fn run(args: BenchArgs) -> anyhow::Result<()> {
    match args.target {
        BenchTarget::Fem { dofs, threads } => {
            let params = SolverParams {
                threads,
                ..Default::default()
            };
            for n in dofs {
                let report = seatlab_fem::bench::run(n, &params)
                    .map_err(|e| anyhow::anyhow!("benchmark at {n} DOFs: {e}"))?;
                println!("{report}");
            }
            Ok(())
        }
    }
}
