//! `rps3 merge`: joins `rps3 batch --shard` folders (see `docs/batch.md`).
//!
//! Exit code: 0 merged (and, with --verify, every certificate valid); 1 some certificate invalid;
//! 2 folders that do not fit together, a missing or repeated row, I/O; 3 merged, but some row is
//! undecided.
use super::{exit, CliError, CliResult};
use crate::batch::{merge_batches, MergeError};
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct MergeArgs {
    /// The shard folders (outputs of rps3 batch --shard K/N).
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    /// The merged folder (must not hold a batch yet).
    #[arg(long)]
    pub out: PathBuf,
    /// Re-check every certificate with the independent verifier.
    #[arg(long)]
    pub verify: bool,
}

pub fn run(a: &MergeArgs) -> CliResult {
    let r = merge_batches(&a.dirs, &a.out, a.verify).map_err(|e| match e {
        MergeError::Input(m) => CliError::usage(m),
    })?;
    eprintln!(
        "rps3 merge: {} shard folder(s), {} rows (each exactly once), {} certificates: {} certified, {} undecided, {} malformed rows",
        r.shards, r.rows, r.certificates, r.certified, r.undecided, r.errors
    );
    if a.verify {
        eprintln!("rps3 merge: verified {} certificate(s), {} invalid", r.verified, r.failures.len());
        for f in &r.failures {
            eprintln!("rps3 merge: INVALID {f}");
        }
        if let Some(f) = r.failures.first() {
            return Err(CliError::invalid(format!("{} certificate(s) invalid, first: {f}", r.failures.len())));
        }
    }
    Ok(if r.undecided > 0 { exit::UNDECIDED } else { exit::OK })
}
