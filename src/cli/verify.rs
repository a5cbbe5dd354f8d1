//! `rps3 verify FILE...`: re-check certificates with the independent checker.
use super::{exit, CliError, CliResult};
use crate::verify::{verify_file, VerifyError};
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct VerifyArgs {
    /// Certificate files (JSON).
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Print nothing on success.
    #[arg(long, short)]
    pub quiet: bool,
}

pub fn run(a: &VerifyArgs) -> CliResult {
    let mut worst = exit::OK;
    let mut first_error: Option<CliError> = None;
    for f in &a.files {
        match verify_file(f) {
            Ok(summary) => {
                if !a.quiet {
                    println!("{}: valid: {summary}", f.display());
                }
            }
            Err(e) => {
                let (code, msg) = match &e {
                    VerifyError::Malformed(m) => (exit::USAGE, format!("{}: malformed: {m}", f.display())),
                    VerifyError::Invalid(m) => (exit::INVALID, format!("{}: invalid: {m}", f.display())),
                };
                if a.files.len() > 1 {
                    println!("{msg}");
                }
                if code == exit::USAGE || worst == exit::OK {
                    worst = worst.max(code);
                }
                if first_error.is_none() {
                    first_error = Some(CliError { code, msg });
                }
            }
        }
    }
    match first_error {
        None => Ok(exit::OK),
        Some(mut e) => {
            e.code = worst;
            Err(e)
        }
    }
}
