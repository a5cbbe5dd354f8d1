//! `rps3 slice`: not built yet (the owner of this subcommand replaces this file).
use super::{CliError, CliResult};

#[derive(clap::Args, Debug)]
pub struct SliceArgs {}

pub fn run(_a: &SliceArgs) -> CliResult {
    Err(CliError::usage("rps3 slice is not built yet"))
}
