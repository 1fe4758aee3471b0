//! `seatlab`: the command-line front end. Thin by design: each subcommand parses its
//! arguments into a library call and prints or writes what the library returns.

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(name = "seatlab", version, about = "A virtual seat-comfort laboratory")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {}

fn main() -> anyhow::Result<()> {
    let cli = Cli::parse();
    match cli.command {}
}
