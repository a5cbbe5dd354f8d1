//! `rps3 solve`: not built yet (the owner of this subcommand replaces this file).
use super::{CliError, CliResult};

#[derive(clap::Args, Debug)]
pub struct SolveArgs {}

pub fn run(_a: &SolveArgs) -> CliResult {
    Err(CliError::usage("rps3 solve is not built yet"))
}
