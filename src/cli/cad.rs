//! `rps3 cad`: not built yet (the owner of this subcommand replaces this file).
use super::{CliError, CliResult};

#[derive(clap::Args, Debug)]
pub struct CadArgs {}

pub fn run(_a: &CadArgs) -> CliResult {
    Err(CliError::usage("rps3 cad is not built yet"))
}
