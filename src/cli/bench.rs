//! `rps3 bench`: not built yet (the owner of this subcommand replaces this file).
use super::{CliError, CliResult};

#[derive(clap::Args, Debug)]
pub struct BenchArgs {}

pub fn run(_a: &BenchArgs) -> CliResult {
    Err(CliError::usage("rps3 bench is not built yet"))
}
