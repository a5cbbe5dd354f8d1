//! `rps3 merge`: not built yet (the owner of this subcommand replaces this file).
use super::{CliError, CliResult};

#[derive(clap::Args, Debug)]
pub struct MergeArgs {}

pub fn run(_a: &MergeArgs) -> CliResult {
    Err(CliError::usage("rps3 merge is not built yet"))
}
