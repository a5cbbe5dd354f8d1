//! `rps3 verify`: not built yet (the owner of this subcommand replaces this file).
use super::{CliError, CliResult};

#[derive(clap::Args, Debug)]
pub struct VerifyArgs {}

pub fn run(_a: &VerifyArgs) -> CliResult {
    Err(CliError::usage("rps3 verify is not built yet"))
}
