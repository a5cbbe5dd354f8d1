//! `rps3 model`: (being built by the robot module's owner).
use super::{CliError, CliResult};

#[derive(clap::Args, Debug)]
pub struct ModelArgs {
    /// Operation mode: 1 (q1 = 0) or 2 (q4 = 0).
    #[arg(long)]
    pub om: u8,
}

pub fn run(_a: &ModelArgs) -> CliResult {
    Err(CliError::usage("rps3 model is not built yet"))
}
