//! `rps3 batch`: not built yet (the owner of this subcommand replaces this file).
use super::{CliError, CliResult};

#[derive(clap::Args, Debug)]
pub struct BatchArgs {}

pub fn run(_a: &BatchArgs) -> CliResult {
    Err(CliError::usage("rps3 batch is not built yet"))
}
