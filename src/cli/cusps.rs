//! `rps3 cusps`: not built yet (the owner of this subcommand replaces this file).
use super::{CliError, CliResult};

#[derive(clap::Args, Debug)]
pub struct CuspsArgs {}

pub fn run(_a: &CuspsArgs) -> CliResult {
    Err(CliError::usage("rps3 cusps is not built yet"))
}
