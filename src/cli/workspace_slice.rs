//! `rps3 workspace-slice`: not built yet (the owner of this subcommand replaces this file).
use super::{CliError, CliResult};

#[derive(clap::Args, Debug)]
pub struct WorkspaceSliceArgs {}

pub fn run(_a: &WorkspaceSliceArgs) -> CliResult {
    Err(CliError::usage("rps3 workspace-slice is not built yet"))
}
