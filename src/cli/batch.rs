//! `rps3 batch`: certified solves for many joint positions (see `docs/batch.md`).
//!
//! Exit code: 0 every row certified; 3 some row undecided (none malformed); 2 bad input (the
//! file as a whole, or some malformed rows: the others are still solved and summarised).
use super::{exit, CliError, CliResult};
use crate::batch::{parse_shard, run_batch, BatchConfig};
use crate::robot::Om;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct BatchArgs {
    /// Joint positions: FILE.csv (header rho1,rho2,rho3, optional id, g, h) or FILE.jsonl
    /// ({"rho": [r1, r2, r3]} or {"rho1": .., "rho2": .., "rho3": ..}, optional "id", "g", "h").
    #[arg(long)]
    pub input: PathBuf,
    /// The design of rows without g and h.
    #[command(flatten)]
    pub design: super::design::DesignArgs,
    /// Output folder (certs/, rows/, summary.csv, summary.jsonl, timing.csv, manifest.json).
    #[arg(long)]
    pub out: PathBuf,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Continue a killed or partial run in --out: rows with a result file are kept, others solved.
    #[arg(long)]
    pub resume: bool,
    /// Run only the K-th of N slices: rows (0-based) with row % N == K - 1.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Operation modes to solve: 1, 2 or both.
    #[arg(long, default_value = "both")]
    pub om: String,
    /// Do not write certificates (counts only).
    #[arg(long)]
    pub no_certs: bool,
    /// No progress bar (it is never drawn when stderr is not a terminal).
    #[arg(long)]
    pub quiet: bool,
    /// A 3D decomposition certificate (`rps3 cad --out`, e.g. certs/cad3_om1.json.gz; once per
    /// mode): verified first, then every point in one of its open cells takes that cell's
    /// certified count for its mode, without a solve; points on its section planes, critical
    /// lines or DV, or outside its box, are solved.
    #[arg(long, value_name = "FILE")]
    pub decomposition: Vec<PathBuf>,
}

/// Parses `--om 1|2|both`.
pub fn parse_oms(s: &str) -> Result<Vec<Om>, CliError> {
    match s.trim() {
        "1" => Ok(vec![Om::One]),
        "2" => Ok(vec![Om::Two]),
        "both" => Ok(vec![Om::One, Om::Two]),
        o => Err(CliError::usage(format!("--om {o:?}: expected 1, 2 or both"))),
    }
}

pub fn run(a: &BatchArgs) -> CliResult {
    let shard = match &a.shard {
        Some(s) => parse_shard(s).map_err(CliError::usage)?,
        None => (1, 1),
    };
    let jobs = a.jobs.unwrap_or_else(|| std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1));
    let mut decompositions = Vec::new();
    for p in &a.decomposition {
        let doc = super::locate::verified_decomposition(p)?;
        if doc.get("schema").and_then(|s| s.as_str()) != Some(crate::cad::doc3d::CAD3_SCHEMA) {
            return Err(CliError::usage(format!("--decomposition {}: not a 3D decomposition ({})", p.display(), crate::cad::doc3d::CAD3_SCHEMA)));
        }
        let cert: crate::cert::cad3::Cad3Certificate = serde_json::from_value(doc).map_err(|e| CliError::usage(format!("{}: {e}", p.display())))?;
        decompositions.push((p.display().to_string(), cert));
    }
    let progress = super::progress::Progress::bar(a.quiet, 0, "rows");
    let cfg = BatchConfig {
        input: a.input.clone(),
        out: a.out.clone(),
        jobs,
        resume: a.resume,
        shard,
        oms: parse_oms(&a.om)?,
        design: a.design.design()?,
        certs: !a.no_certs,
        decompositions,
        progress: progress.handle(),
    };
    let r = run_batch(&cfg).map_err(CliError::usage);
    drop(progress);
    let r = r?;
    let rate = if r.seconds > 0.0 { r.solved_now as f64 / r.seconds } else { 0.0 };
    eprintln!(
        "rps3 batch: {} rows in shard {}/{} ({} resumed, {} solved now in {:.2} s, {:.1} rows/s, {} jobs): {} certified, {} undecided, {} malformed; summary in {}",
        r.rows_in_shard,
        shard.0,
        shard.1,
        r.resumed,
        r.solved_now,
        r.seconds,
        rate,
        jobs,
        r.certified,
        r.undecided,
        r.errors,
        a.out.join("summary.csv").display()
    );
    if r.errors > 0 {
        eprintln!("rps3 batch: {} malformed row(s): see the message column of summary.csv", r.errors);
        return Ok(exit::USAGE);
    }
    Ok(if r.undecided > 0 { exit::UNDECIDED } else { exit::OK })
}
