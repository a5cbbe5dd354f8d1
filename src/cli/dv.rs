//! `rps3 dv`: not built yet (the owner of this subcommand replaces this file).
use super::{CliError, CliResult};

#[derive(clap::Args, Debug)]
pub struct DvArgs {}

pub fn run(_a: &DvArgs) -> CliResult {
    Err(CliError::usage("rps3 dv is not built yet"))
}
