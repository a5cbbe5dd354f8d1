//! `rps3 aspects`: not built yet (the owner of this subcommand replaces this file).
use super::{CliError, CliResult};

#[derive(clap::Args, Debug)]
pub struct AspectsArgs {}

pub fn run(_a: &AspectsArgs) -> CliResult {
    Err(CliError::usage("rps3 aspects is not built yet"))
}
