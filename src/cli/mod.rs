//! The command line: a thin layer over the library. Every subcommand lives in its own file with
//! its own `clap::Args` struct and a `run` function; this file only dispatches and maps errors to
//! the documented exit codes (see `docs/cli.md`):
//!
//! | code | meaning |
//! |------|---------|
//! | 0 | success (certified answer, valid certificate) |
//! | 1 | a certificate is invalid (verify), or a claim was refuted |
//! | 2 | usage error, bad input, unreadable or malformed file |
//! | 3 | undecided: the engine could not certify an answer (reason and witness printed) |

use clap::{Parser, Subcommand};

pub mod model;

/// Exit codes, one place.
pub mod exit {
    pub const OK: i32 = 0;
    pub const INVALID: i32 = 1;
    pub const USAGE: i32 = 2;
    pub const UNDECIDED: i32 = 3;
}

/// An error that ends a command: one line for stderr and the exit code.
#[derive(Debug, Clone)]
pub struct CliError {
    pub code: i32,
    pub msg: String,
}

impl CliError {
    pub fn usage(msg: impl Into<String>) -> Self {
        CliError { code: exit::USAGE, msg: msg.into() }
    }
    pub fn invalid(msg: impl Into<String>) -> Self {
        CliError { code: exit::INVALID, msg: msg.into() }
    }
    pub fn undecided(msg: impl Into<String>) -> Self {
        CliError { code: exit::UNDECIDED, msg: msg.into() }
    }
}

/// What a subcommand returns: the exit code it wants (0, or 3 for an undecided answer that was
/// still printed), or an error.
pub type CliResult = Result<i32, CliError>;

#[derive(Parser, Debug)]
#[command(name = "rps3", version, about = "Certified kinematics of the 3-RPS parallel robot")]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Print the DKP system, det A and the singularity polynomial of an operation mode.
    Model(model::ModelArgs),
}

/// Parses the process arguments, runs the command, prints a one-line error if any, and returns
/// the exit code.
pub fn main() -> i32 {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            let code = match e.kind() {
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => exit::OK,
                _ => exit::USAGE,
            };
            let _ = e.print();
            return code;
        }
    };
    let result = match &cli.command {
        Command::Model(a) => model::run(a),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("rps3: error: {}", e.msg.lines().next().unwrap_or(""));
            e.code
        }
    }
}
