//! `rps3 path`: not built yet (the owner of this subcommand replaces this file).
use super::{CliError, CliResult};

#[derive(clap::Args, Debug)]
pub struct PathArgs {}

pub fn run(_a: &PathArgs) -> CliResult {
    Err(CliError::usage("rps3 path is not built yet"))
}
