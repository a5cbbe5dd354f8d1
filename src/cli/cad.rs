//! `rps3 cad`: a 3D decomposition of a box of joint space with a certified count per open cell.
//! By default the exact projection gives the critical rho1 values and every open rho1-interval
//! is described by one sample slice (see src/cad/cad3d.rs); when the projection does not fit
//! `--budget`, the measured steps are printed and, with `--sweep N`, a sweep of N rational
//! slices is done instead (counts per slice only, no claim between slices).
use super::progress::Progress;
use super::{CliError, CliResult};
use crate::cad::cad3d::{decompose3, Cad3Spec};
use crate::cad::slice::SliceSpec;
use crate::robot::parse_positive_rational;
use rug::Rational;
use serde_json::json;

#[derive(clap::Args, Debug)]
pub struct CadArgs {
    /// Operation mode, 1 or 2.
    #[arg(long)]
    pub om: u8,
    #[command(flatten)]
    pub design: super::design::DesignArgs,
    /// lo1,hi1,lo2,hi2,lo3,hi3 (positive rationals); default 1,5,1/100,6,1/100,6.
    #[arg(long = "box")]
    pub bbox: Option<String>,
    /// Seconds allowed for the exact projection (checked between its steps).
    #[arg(long, default_value_t = 60.0)]
    pub budget: f64,
    /// Instead of the exact 3D decomposition: N evenly spaced rational rho1 slices (1..=200).
    #[arg(long)]
    pub sweep: Option<usize>,
    /// Deprecated alias of --sweep.
    #[arg(long, hide = true)]
    pub slices: Option<usize>,
    /// Write the decomposition certificate to this file (schema rps3/cad/3, checked by
    /// `rps3 verify`, read by `rps3 locate --decomposition` and `rps3 batch --decomposition`;
    /// gzip-compressed when the name ends in .gz).
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
    #[arg(long)]
    pub json: bool,
    /// Write a figure (SVG): a grid of the decomposition's sample slices rho1 = const, cells
    /// filled by certified count (at most --panels of them, spread over the rho1 sectors).
    #[arg(long, value_name = "FILE")]
    pub plot: Option<std::path::PathBuf>,
    /// Slices in the --plot figure.
    #[arg(long, default_value_t = 12)]
    pub panels: usize,
    /// Print the projection steps to stderr as they run (instead of the spinner).
    #[arg(long)]
    pub progress: bool,
    /// No spinner or progress bar (they are never drawn when stderr is not a terminal).
    #[arg(long, short)]
    pub quiet: bool,
}

fn parse_box6(s: Option<&String>) -> Result<[Rational; 6], CliError> {
    let b: Vec<Rational> = match s {
        Some(s) => s
            .split(',')
            .map(|p| parse_positive_rational(p).map_err(|e| CliError::usage(format!("--box: {e}"))))
            .collect::<Result<_, _>>()?,
        None => ["1", "5", "1/100", "6", "1/100", "6"].iter().map(|s| s.parse::<Rational>().unwrap_or_default()).collect(),
    };
    if b.len() != 6 || b[0] >= b[1] || b[2] >= b[3] || b[4] >= b[5] {
        return Err(CliError::usage("--box needs lo1,hi1,lo2,hi2,lo3,hi3 with lo < hi"));
    }
    Ok(std::array::from_fn(|i| b[i].clone()))
}

pub fn run(a: &CadArgs) -> CliResult {
    let om = super::slice::parse_om(a.om)?;
    let b = parse_box6(a.bbox.as_ref())?;
    let design = a.design.design()?;
    super::design::proven_dv(&design, om)?;
    if let Some(n) = a.sweep.or(a.slices) {
        return sweep(om, &design, &b, n, a.json, a.quiet);
    }
    if !(a.budget > 0.0 && a.budget.is_finite()) {
        return Err(CliError::usage("--budget must be a positive number of seconds"));
    }
    let spec = Cad3Spec { om, design, bbox: b, budget: std::time::Duration::from_secs_f64(a.budget), tries: 3, progress: a.progress };
    let t0 = std::time::Instant::now();
    let spinner = if a.progress { Progress::hidden() } else { Progress::spinner(a.quiet) };
    spinner.step(format!("OM{}: exact 3D projection, then one sample slice with certified counts per rho1 interval", om.number()));
    let cad = decompose3(&spec);
    drop(spinner);
    let cad = match cad {
        Ok(c) => c,
        Err(Err(e)) => return Err(CliError::invalid(e)),
        Err(Ok(aborted)) => {
            let steps: Vec<_> = aborted.steps.iter().map(|(n, s)| json!({"step": n, "seconds": s})).collect();
            if a.json {
                println!("{}", serde_json::to_string_pretty(&json!({"schema": "rps3/cad/3", "om": om.number(), "projection": "aborted", "reason": aborted.reason, "steps": steps})).unwrap_or_default());
            } else {
                println!("exact 3D projection of OM{} not finished: {}", om.number(), aborted.reason);
                for (n, s) in &aborted.steps {
                    println!("  {s:8.2} s  {n}");
                }
                println!("(use --sweep N for rational rho1 slices without the 3D claim)");
            }
            return Ok(super::exit::UNDECIDED);
        }
    };
    if let Some(p) = &a.plot {
        crate::cad::plot::plot_sector_slices(&cad, p, a.panels).map_err(CliError::usage)?;
    }
    let doc = crate::cad::doc3d::cad3_document(&cad).map_err(CliError::invalid)?;
    if let Some(p) = &a.out {
        let text = serde_json::to_string(&doc).map_err(|e| CliError::usage(e.to_string()))?;
        crate::cert::write_text_atomic(p, &(text + "\n")).map_err(CliError::usage)?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&doc).unwrap_or_default());
    } else {
        println!("3D decomposition of OM{} in the box {:?}", om.number(), spec.bbox.iter().map(|r| r.to_string()).collect::<Vec<_>>());
        if !spec.design.is_unit() {
            println!("{}", super::design::design_line(&spec.design, crate::cad::dvcache::proven_dv(&spec.design, om).ok().as_deref()));
        }
        println!(
            "projection: {} level-2 polynomials, {} level-1 polynomials, critical-value polynomial of degree {}",
            cad.projection.level2.len(),
            cad.projection.level1.len(),
            cad.critical_basis.iter().map(|b| b.degree().unwrap_or(0)).sum::<usize>()
        );
        let crit: Vec<String> = cad.critical.iter().map(|c| format!("{:.6}", c.to_f64().sqrt())).collect();
        println!("critical rho1 values ({}): {}", crit.len(), crit.join(", "));
        for (s, sec) in cad.sectors.iter().enumerate() {
            let mut by = std::collections::BTreeMap::new();
            for c in &sec.slice.cells {
                *by.entry(c.count.map_or("undecided".to_string(), |n| n.to_string())).or_insert(0usize) += 1;
            }
            println!("interval {s}: sample rho1 = {}, {} open cells, cells by count {:?}", sec.sample_rho1, sec.slice.cells.len(), by);
        }
        use crate::cad::cad3d::Adjacency3;
        let segs = cad.adjacencies.iter().filter(|a| matches!(a, Adjacency3::Segment { .. } | Adjacency3::Line { .. })).count();
        let lines = cad.adjacencies.iter().filter(|a| matches!(a, Adjacency3::Line { .. })).count();
        println!("open 3D cells: {}, adjacencies: {} ({} across critical values, {} of them oblique lines)", cad.cells.len(), cad.adjacencies.len(), segs, lines);
        let mut by = std::collections::BTreeMap::new();
        for r in &cad.regions {
            *by.entry(r.count).or_insert(0usize) += 1;
        }
        println!("regions: {} (by count {:?}), undecided cells: {}", cad.regions.len(), by, cad.undecided().len());
        // each undecided cell with its witness: the sample and the solver's reason
        for id in cad.undecided() {
            let c = &cad.cells[id];
            let sec = &cad.sectors[c.sector];
            let sc = &sec.slice.cells[c.slice_cell];
            let why = match &sc.status {
                crate::cad::slice::CountStatus::Undecided(r) => r.as_str(),
                _ => "not computed",
            };
            println!("  undecided cell {id}: sector {}, slice cell {}, sample rho = ({}, {}, {}): {why}", c.sector, c.slice_cell, sec.sample_rho1, sc.sample[0], sc.sample[1]);
        }
        println!("section planes: described by their isolating intervals, not decomposed; {} proven points on them", cad.section_points.len());
        for (n, s) in &cad.timings {
            println!("  {s:8.2} s  {n}");
        }
        println!("total {:.2} s", t0.elapsed().as_secs_f64());
    }
    if !cad.inconsistencies.is_empty() {
        return Err(CliError::invalid(format!("inconsistent counts across a DV-free path: {}", cad.inconsistencies[0])));
    }
    Ok(if cad.undecided().is_empty() { super::exit::OK } else { super::exit::UNDECIDED })
}

/// Rational rho1 slices, counts per slice only.
fn sweep(om: crate::robot::Om, design: &crate::robot::Design, b: &[Rational; 6], n: usize, json_out: bool, quiet: bool) -> CliResult {
    if n == 0 || n > 200 {
        return Err(CliError::usage("--sweep must be in 1..=200"));
    }
    let mut out = Vec::new();
    let mut undecided = 0usize;
    let t0 = std::time::Instant::now();
    let bar = Progress::bar(quiet, n as u64, "slices");
    for k in 0..n {
        let r = Rational::from(&b[0] + Rational::from(&b[1] - &b[0]) * Rational::from((2 * k as i64 + 1, 2 * n as i64)));
        let spec = SliceSpec { om, design: design.clone(), fixed: 0, rho: r.clone(), bbox: [b[2].clone(), b[3].clone(), b[4].clone(), b[5].clone()] };
        let t = std::time::Instant::now();
        bar.message(format!("slice rho1 = {r}"));
        let (cad, _) = crate::cad::slice_with_counts(&spec, 3).map_err(CliError::invalid)?;
        bar.inc(1);
        undecided += cad.undecided().len();
        let s = crate::cad::doc::summary(&cad);
        if !json_out {
            bar.handle().suspend(|| println!("rho1 = {r}: {} cells, regions by count {}, undecided {}, {:.2} s", cad.cells.len(), s["regions_by_count"], cad.undecided().len(), t.elapsed().as_secs_f64()));
        }
        out.push(json!({"rho1": r.to_string(), "summary": s, "seconds": t.elapsed().as_secs_f64()}));
    }
    drop(bar);
    if json_out {
        println!("{}", serde_json::to_string_pretty(&json!({"schema": "rps3/cad/1", "om": om.number(), "kind": "rho1 sweep at rational slices (no 3D projection)", "slices": out, "seconds": t0.elapsed().as_secs_f64()})).unwrap_or_default());
    } else {
        println!("total {:.2} s", t0.elapsed().as_secs_f64());
    }
    Ok(if undecided == 0 { super::exit::OK } else { super::exit::UNDECIDED })
}
