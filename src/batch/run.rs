//! Running a batch: one certified solve per row and operation mode on a local rayon pool, one
//! certificate per solve, one result file per row, then the summaries.
//!
//! Crash safety: every file is written to a temporary name and renamed (atomic on POSIX), and a
//! row's result file is written only after its certificates. A run killed at any moment (SIGKILL
//! included) leaves only complete row files; `--resume` skips exactly those rows and redoes the
//! others, and the summaries are rebuilt from all row files at the end, sorted by row. Nothing is
//! lost or counted twice, and the result does not depend on the number of jobs.

use super::input::{read_points, BatchPoint};
use super::record::*;
use crate::robot::{Design, DkpSystem, Om};
use crate::solve::{solve_with_system, SolveOptions, Status};
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;
use std::time::Instant;

/// What to run.
#[derive(Clone, Debug)]
pub struct BatchConfig {
    pub input: PathBuf,
    pub out: PathBuf,
    pub jobs: usize,
    pub resume: bool,
    /// (K, N), 1 <= K <= N: rows with row % N == K - 1.
    pub shard: (usize, usize),
    pub oms: Vec<Om>,
    /// The design of rows without g and h (`--g`, `--h`).
    pub design: Design,
    pub certs: bool,
    /// Verified 3D decompositions (file name, certificate): a point in one of their open cells
    /// is answered from it for its mode, the others are solved. The caller verifies them.
    pub decompositions: Vec<(String, crate::cert::cad3::Cad3Certificate)>,
    /// The progress bar to advance, one step per row (the caller decides whether it is drawn:
    /// `cli::progress`; `ProgressBar::hidden()` for none). Its length is set here.
    pub progress: indicatif::ProgressBar,
}

/// What a run did.
#[derive(Clone, Debug, Default)]
pub struct BatchReport {
    pub rows_in_shard: usize,
    pub solved_now: usize,
    pub resumed: usize,
    pub certified: usize,
    pub undecided: usize,
    pub errors: usize,
    /// Wall time of this invocation's solving phase, seconds.
    pub seconds: f64,
    /// Operation-mode solves done in this invocation.
    pub om_solves: usize,
}

/// Parses `K/N` (1 <= K <= N).
pub fn parse_shard(s: &str) -> Result<(usize, usize), String> {
    let bad = || format!("--shard {s:?}: expected K/N with 1 <= K <= N, e.g. 2/4");
    let (k, n) = s.split_once('/').ok_or_else(bad)?;
    let k: usize = k.trim().parse().map_err(|_| bad())?;
    let n: usize = n.trim().parse().map_err(|_| bad())?;
    if n == 0 || k == 0 || k > n {
        return Err(bad());
    }
    Ok((k, n))
}

/// The two (or one) systems of the batch's design, built once per batch.
fn systems(design: &Design, oms: &[Om]) -> Vec<DkpSystem> {
    oms.iter().map(|om| (*crate::solve::unit_system::system(design, *om)).clone()).collect()
}

/// A verified decomposition prepared for location: (its mode, its design, its file name, the
/// locator).
pub type RowLocator<'a> = (Om, Design, String, crate::cad::locate::Locator3<'a>);

/// The count of `om` at `rho` from a decomposition of `design`, when the point is in one of its
/// open cells with a count (on a section plane, a critical line, the DV or outside the box: `None`).
fn located_count(locators: &[RowLocator], om: Om, design: &Design, rho: &[rug::Rational; 3]) -> Option<(usize, String)> {
    use crate::cad::locate::Location3;
    let (_, _, file, loc) = locators.iter().find(|(o, d, _, _)| *o == om && d == design)?;
    match loc.locate_quiet(rho).ok()?.location {
        Location3::Cell { cell, count: Some(n), .. } => Some((n, format!("from the decomposition {file}, open cell {cell}"))),
        _ => None,
    }
}

/// Solves one row and writes its certificates (not its row file).
pub fn solve_row(dir: &Path, p: &BatchPoint, systems: &[DkpSystem], certs: bool) -> Result<RowRecord, String> {
    solve_or_locate_row(dir, p, systems, certs, &[])
}

/// [`solve_row`], answering from `locators` where the point is in an open cell of one.
pub fn solve_or_locate_row(dir: &Path, p: &BatchPoint, systems: &[DkpSystem], certs: bool, locators: &[RowLocator]) -> Result<RowRecord, String> {
    let t0 = Instant::now();
    // the row's design: its own g, h or the batch's (the systems given are the batch's)
    let batch_design = systems.first().map(|s| s.design.clone()).unwrap_or_else(Design::unit);
    let design = p.design.clone().unwrap_or_else(|| batch_design.clone());
    let derived: Vec<std::sync::Arc<DkpSystem>> =
        if design != batch_design { systems.iter().map(|s| crate::solve::unit_system::system(&design, s.om)).collect() } else { Vec::new() };
    let systems: Vec<&DkpSystem> = if derived.is_empty() { systems.iter().collect() } else { derived.iter().map(|s| s.as_ref()).collect() };
    let (g, h) = (design.g.to_string(), design.h.to_string());
    let error_row = |e: &str| RowRecord {
        row: p.row,
        id: p.id.clone(),
        g: g.clone(),
        h: h.clone(),
        rho: p.rho_text.clone(),
        status: "error".into(),
        oms: Vec::new(),
        error: Some(e.to_string()),
        time_ms: 0.0,
    };
    let rho = match &p.rho {
        Err(e) => return Ok(error_row(e)),
        Ok(r) => r,
    };
    // As `rps3 solve`: lengths beyond the search's range are an input error unless two legs
    // cannot close (then every mode answers 0 poses exactly, with a reach certificate).
    if let Some(why) = crate::solve::range::out_of_range(&design, rho) {
        if crate::robot::reach::separated_legs(&design, rho).is_none() {
            return Ok(error_row(&why));
        }
    }
    let opts = SolveOptions::default();
    let mut oms = Vec::new();
    for sys in systems {
        if let Some((n, cell)) = located_count(locators, sys.om, &design, rho) {
            oms.push(OmResult {
                om: sys.om.number(),
                status: "certified".into(),
                real_solutions: 2 * n,
                poses: n,
                det_pos: 0,
                det_neg: 0,
                cert: None,
                reason: None,
                located: Some(cell),
            });
            continue;
        }
        let out = solve_with_system(sys, rho, &opts);
        let k = sys.om.number();
        let certified = out.status == Status::Certified;
        let mut cert = None;
        if certified && certs {
            let rel = cert_rel_path(p.row, k);
            if let Some(c) = &out.certificate {
                crate::cert::write_json_atomic(&dir.join(&rel), c)?;
                cert = Some(rel);
            } else if let Some(r) = &out.reach {
                crate::cert::write_json_atomic(&dir.join(&rel), r)?;
                cert = Some(rel);
            }
        }
        let reason = match &out.status {
            Status::Undecided { reason } => Some(reason.clone()),
            Status::Certified => None,
        };
        oms.push(OmResult {
            om: k,
            status: if certified { "certified" } else { "undecided" }.into(),
            real_solutions: out.real_solutions,
            poses: out.real_solutions / 2,
            det_pos: out.poses.iter().filter(|q| q.det_a_sign == Some(1)).count(),
            det_neg: out.poses.iter().filter(|q| q.det_a_sign == Some(-1)).count(),
            cert,
            reason,
            located: None,
        });
    }
    let status = if oms.iter().all(|o| o.status == "certified") { "certified" } else { "undecided" };
    Ok(RowRecord {
        row: p.row,
        id: p.id.clone(),
        g,
        h,
        rho: p.rho_text.clone(),
        status: status.into(),
        oms,
        error: None,
        time_ms: t0.elapsed().as_secs_f64() * 1e3,
    })
}

/// Checks or creates the folder and its manifest.
fn prepare_dir(cfg: &BatchConfig, manifest: &Manifest) -> Result<(), String> {
    let mpath = cfg.out.join("manifest.json");
    if mpath.exists() {
        if !cfg.resume {
            return Err(format!(
                "{} already holds a batch: pass --resume to continue it, or choose another --out",
                cfg.out.display()
            ));
        }
        let old: Manifest = crate::cert::read_json(&mpath)?;
        if old.input_hash != manifest.input_hash
            || old.rows_total != manifest.rows_total
            || old.shard != manifest.shard
            || old.oms != manifest.oms
            || old.certs != manifest.certs
            || old.decompositions != manifest.decompositions
            || old.design != manifest.design
        {
            return Err(format!(
                "--resume: {} was started with other settings (input, --shard, --om, --no-certs, --decomposition, --g or --h differ)",
                cfg.out.display()
            ));
        }
    }
    for d in [cfg.out.clone(), rows_dir(&cfg.out), certs_dir(&cfg.out)] {
        std::fs::create_dir_all(&d).map_err(|e| format!("cannot create {}: {e}", d.display()))?;
    }
    remove_stale_temps(&cfg.out);
    crate::cert::write_json_atomic(&mpath, manifest)
}

/// Runs a batch; `Err` is a one-line message (bad input, unwritable folder).
pub fn run_batch(cfg: &BatchConfig) -> Result<BatchReport, String> {
    if cfg.jobs == 0 {
        return Err("--jobs must be at least 1".into());
    }
    let (k, n) = cfg.shard;
    if k == 0 || k > n {
        return Err(format!("--shard {k}/{n}: need 1 <= K <= N"));
    }
    let points = read_points(&cfg.input)?;
    let bytes = std::fs::read(&cfg.input).map_err(|e| format!("cannot read {}: {e}", cfg.input.display()))?;
    let manifest = Manifest {
        schema: MANIFEST_SCHEMA.into(),
        input: cfg.input.display().to_string(),
        input_hash: fnv1a64(&bytes),
        rows_total: points.len(),
        shard: [k, n],
        oms: cfg.oms.iter().map(|o| o.number()).collect(),
        certs: cfg.certs,
        decompositions: cfg.decompositions.iter().map(|(f, _)| f.clone()).collect(),
        design: (!cfg.design.is_unit()).then(|| [cfg.design.g.to_string(), cfg.design.h.to_string()]),
    };
    prepare_dir(cfg, &manifest)?;
    let mut locators: Vec<RowLocator> = Vec::new();
    for (file, c) in &cfg.decompositions {
        let om = Om::from_number(c.om).ok_or_else(|| format!("{file}: bad operation mode"))?;
        let design = crate::robot::parse_positive_rational(&c.g)
            .and_then(|g| Design::new(g, crate::robot::parse_positive_rational(&c.h)?))
            .map_err(|e| format!("{file}: design: {e}"))?;
        if locators.iter().any(|(o, d, _, _)| *o == om && *d == design) {
            return Err(format!("--decomposition: two decompositions of OM{} for g = {}, h = {}", om.number(), design.g, design.h));
        }
        locators.push((om, design, file.clone(), crate::cad::locate::Locator3::new(c).map_err(|e| format!("{file}: {e}"))?));
    }

    let mine: Vec<&BatchPoint> = points.iter().filter(|p| p.row % n == k - 1).collect();
    let mut done: Vec<RowRecord> = Vec::new();
    let mut pending: Vec<&BatchPoint> = Vec::new();
    for p in &mine {
        match read_row(&cfg.out, p.row) {
            Some(r) if r.rho == p.rho_text => done.push(r),
            _ => pending.push(p),
        }
    }
    let mut report = BatchReport { rows_in_shard: mine.len(), resumed: done.len(), ..Default::default() };

    let systems = systems(&cfg.design, &cfg.oms);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(cfg.jobs)
        .build()
        .map_err(|e| format!("cannot start {} threads: {e}", cfg.jobs))?;
    let pb = cfg.progress.clone();
    pb.set_length(pending.len() as u64);
    let failed = AtomicBool::new(false);
    let first_error: Mutex<Option<String>> = Mutex::new(None);
    let t0 = Instant::now();
    let fresh: Vec<RowRecord> = pool.install(|| {
        pending
            .par_iter()
            .filter_map(|p| {
                if failed.load(Ordering::Relaxed) {
                    return None;
                }
                let r = solve_or_locate_row(&cfg.out, p, &systems, cfg.certs, &locators)
                    .and_then(|r| crate::cert::write_json_atomic(&row_path(&cfg.out, r.row), &r).map(|_| r));
                pb.inc(1);
                match r {
                    Ok(r) => Some(r),
                    Err(e) => {
                        failed.store(true, Ordering::Relaxed);
                        if let Ok(mut g) = first_error.lock() {
                            g.get_or_insert(e);
                        }
                        None
                    }
                }
            })
            .collect()
    });
    pb.finish_and_clear();
    report.seconds = t0.elapsed().as_secs_f64();
    if let Some(e) = first_error.lock().ok().and_then(|mut g| g.take()) {
        return Err(e);
    }
    report.solved_now = fresh.len();
    report.om_solves = fresh.iter().map(|r| r.oms.len()).sum();
    done.extend(fresh);
    let (c, u, e) = status_counts(&done);
    report.certified = c;
    report.undecided = u;
    report.errors = e;
    write_summaries(&cfg.out, &manifest.oms, &mut done)?;
    Ok(report)
}
