//! `rps3 locate`: not built yet (the owner of this subcommand replaces this file).
use super::{CliError, CliResult};

#[derive(clap::Args, Debug)]
pub struct LocateArgs {}

pub fn run(_a: &LocateArgs) -> CliResult {
    Err(CliError::usage("rps3 locate is not built yet"))
}
