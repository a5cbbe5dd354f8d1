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
pub mod solve;
pub mod design;
pub mod verify;
pub mod dv;
pub mod cusps;
pub mod slice;
pub mod cad;
pub mod locate;
pub mod aspects;
pub mod workspace_slice;
pub mod path;
pub mod demo;
pub mod batch;
pub mod merge;
pub mod bench;
pub mod design_scan;
pub mod progress;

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
    /// Certified direct kinematics at a joint position: every pose, the count proven.
    Solve(solve::SolveArgs),
    /// Re-check certificates independently (exit 0 valid, 1 invalid, 2 unreadable).
    Verify(verify::VerifyArgs),
    /// Discriminant variety of an operation mode (or a slice of it), exact.
    Dv(dv::DvArgs),
    /// Cusp points of a joint-space slice, or the cusp curves in joint space.
    Cusps(cusps::CuspsArgs),
    /// 2D CAD of a joint-space slice with a certified DKP count per cell.
    Slice(slice::SliceArgs),
    /// Decomposition of a box of joint space with a certified count per cell.
    Cad(cad::CadArgs),
    /// Locate a joint position in a stored decomposition, without solving.
    Locate(locate::LocateArgs),
    /// Aspects of an operation mode (singularity-free components), proven.
    Aspects(aspects::AspectsArgs),
    /// Basic regions of a workspace slice (z fixed).
    WorkspaceSlice(workspace_slice::WorkspaceSliceArgs),
    /// Certify a trajectory free of det A = 0 (non-singular assembly-mode change).
    Path(path::PathArgs),
    /// Reproduce the paper end to end and write a report.
    Demo(demo::DemoArgs),
    /// Certified solves for many joint positions, in parallel, resumable.
    Batch(batch::BatchArgs),
    /// Join batch shard outputs, check completeness, optionally re-verify.
    Merge(merge::MergeArgs),
    /// Time the engine on fixed inputs.
    Bench(bench::BenchArgs),
    /// How the DV, the pose counts and the cusps change with the design h/g (proven parts said).
    DesignScan(design_scan::DesignScanArgs),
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
        Command::Solve(a) => solve::run(a),
        Command::Verify(a) => verify::run(a),
        Command::Dv(a) => dv::run(a),
        Command::Cusps(a) => cusps::run(a),
        Command::Slice(a) => slice::run(a),
        Command::Cad(a) => cad::run(a),
        Command::Locate(a) => locate::run(a),
        Command::Aspects(a) => aspects::run(a),
        Command::WorkspaceSlice(a) => workspace_slice::run(a),
        Command::Path(a) => path::run(a),
        Command::Demo(a) => demo::run(a),
        Command::Batch(a) => batch::run(a),
        Command::Merge(a) => merge::run(a),
        Command::Bench(a) => bench::run(a),
        Command::DesignScan(a) => design_scan::run(a),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("rps3: error: {}", e.msg.lines().next().unwrap_or(""));
            e.code
        }
    }
}
