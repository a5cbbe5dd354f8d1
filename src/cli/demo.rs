//! `rps3 demo`: not built yet (the owner of this subcommand replaces this file).
use super::{CliError, CliResult};

#[derive(clap::Args, Debug)]
pub struct DemoArgs {}

pub fn run(_a: &DemoArgs) -> CliResult {
    Err(CliError::usage("rps3 demo is not built yet"))
}
