//! `rps3 slice`: the 2D CAD of a joint-space slice with a certified DKP count per open cell.
use super::{CliError, CliResult};
use crate::cad::doc::{slice_document, summary};
use crate::cad::slice::{default_box, SliceSpec};
use crate::robot::{parse_positive_rational, Om};
use rug::Rational;

#[derive(clap::Args, Debug)]
pub struct SliceArgs {
    /// Operation mode: 1, 2, or both (both modes on one map: the slice decomposed for both DV
    /// curves, each cell with the pair of certified counts and their total).
    #[arg(long)]
    pub om: String,
    #[command(flatten)]
    pub design: super::design::DesignArgs,
    /// Fix rho1 at this value (exactly one of --rho1, --rho2, --rho3).
    #[arg(long)]
    pub rho1: Option<String>,
    #[arg(long)]
    pub rho2: Option<String>,
    #[arg(long)]
    pub rho3: Option<String>,
    /// Box of the two free lengths: lo,hi,lo,hi (positive rationals; default 1/100,6,1/100,6).
    #[arg(long = "box")]
    pub bbox: Option<String>,
    /// Print the decomposition as JSON (without the embedded DKP certificates).
    #[arg(long)]
    pub json: bool,
    /// Write an SVG figure of the regions.
    #[arg(long)]
    pub plot: Option<std::path::PathBuf>,
    /// Write the decomposition with every cell's DKP certificate (schema rps3/slice/1).
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
    /// Samples tried per cell before it is reported undecided.
    #[arg(long, default_value_t = 3)]
    pub tries: usize,
    /// No spinner (it is never drawn when stderr is not a terminal).
    #[arg(long, short)]
    pub quiet: bool,
}

/// Parses "lo,hi,lo,hi" into four positive rationals.
pub fn parse_box(s: &str) -> Result<[Rational; 4], CliError> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 4 {
        return Err(CliError::usage(format!("--box needs four numbers lo,hi,lo,hi, got {s:?}")));
    }
    let v: Vec<Rational> = parts
        .iter()
        .map(|p| parse_positive_rational(p).map_err(|e| CliError::usage(format!("--box: {e}"))))
        .collect::<Result<_, _>>()?;
    if v[0] >= v[1] || v[2] >= v[3] {
        return Err(CliError::usage("--box: need lo < hi on both axes"));
    }
    Ok([v[0].clone(), v[1].clone(), v[2].clone(), v[3].clone()])
}

pub fn parse_om(n: u8) -> Result<Om, CliError> {
    Om::from_number(n).ok_or_else(|| CliError::usage(format!("--om must be 1 or 2, got {n}")))
}

pub fn run(a: &SliceArgs) -> CliResult {
    let om = match a.om.trim() {
        "both" => None,
        s => Some(parse_om(s.parse::<u8>().map_err(|_| CliError::usage(format!("--om must be 1, 2 or both, not {s:?}")))?)?),
    };
    let given: Vec<(usize, &String)> =
        [&a.rho1, &a.rho2, &a.rho3].iter().enumerate().filter_map(|(i, r)| r.as_ref().map(|s| (i, s))).collect();
    if given.len() != 1 {
        return Err(CliError::usage("give exactly one of --rho1, --rho2, --rho3"));
    }
    let (fixed, text) = given[0];
    let rho = parse_positive_rational(text).map_err(|e| CliError::usage(format!("--rho{}: {e}", fixed + 1)))?;
    let bbox = match &a.bbox {
        Some(s) => parse_box(s)?,
        None => default_box(),
    };
    if a.tries == 0 {
        return Err(CliError::usage("--tries must be at least 1"));
    }
    let design = a.design.design()?;
    let Some(om) = om else {
        return run_overlay(a, &design, fixed, &rho, bbox);
    };
    let proven = super::design::proven_dv(&design, om)?;
    let spec = SliceSpec { om, design: design.clone(), fixed, rho, bbox };
    let t = std::time::Instant::now();
    let progress = super::progress::Progress::spinner(a.quiet);
    progress.step(format!("OM{}: DV slice, decomposition, certified count per cell", om.number()));
    let (cad, dv, mut times) = crate::cad::slice_with_counts_timed(&spec, a.tries).map_err(CliError::invalid)?;
    progress.step(format!("singular points of the curve ({} cells certified)", cad.cells.iter().filter(|c| c.count.is_some()).count()));
    let clock = std::time::Instant::now();
    let cusps = crate::cad::cusps::cusps_json(&cad);
    times.cusps = clock.elapsed().as_secs_f64();
    let secs = t.elapsed().as_secs_f64();
    if let Some(p) = &a.out {
        let doc = slice_document(&cad, &dv, &cusps, true);
        let text = serde_json::to_string(&doc).map_err(|e| CliError::usage(e.to_string()))?;
        crate::cert::write_text_atomic(p, &(text + "\n")).map_err(CliError::usage)?;
    }
    if let Some(p) = &a.plot {
        progress.step("figure");
        crate::cad::plot::plot_slice(&cad, p).map_err(CliError::usage)?;
    }
    drop(progress);
    if a.json {
        let doc = slice_document(&cad, &dv, &cusps, false);
        println!("{}", serde_json::to_string_pretty(&doc).unwrap_or_default());
    } else {
        let s = summary(&cad);
        println!("slice {} = {} of OM{} in the box {:?}", crate::cad::doc::RHO_NAMES[fixed], spec.rho, om.number(), spec.bbox.iter().map(|b| b.to_string()).collect::<Vec<_>>());
        if !design.is_unit() {
            println!("{}", super::design::design_line(&design, Some(&proven)));
        }
        println!("critical values: {}, open cells: {}, adjacencies: {}", cad.critical.len(), cad.cells.len(), cad.adjacencies.len());
        for r in &cad.regions {
            println!("region {}: {} poses, {} cell(s)", r.id, r.count, r.cells.len());
        }
        println!("regions by count: {}", s["regions_by_count"]);
        println!("undecided cells: {:?}", cad.undecided());
        println!(
            "time: {secs:.2} s (DV {:.2}, restriction {:.2}, CAD {:.2}, DKP counts {:.2}, cusps {:.2})",
            times.dv, times.slice, times.decompose, times.counts, times.cusps
        );
    }
    if !cad.inconsistencies.is_empty() {
        return Err(CliError::invalid(format!("inconsistent counts across a DV-free path: {}", cad.inconsistencies[0])));
    }
    Ok(if cad.undecided().is_empty() { super::exit::OK } else { super::exit::UNDECIDED })
}

/// `--om both`: the overlay of both modes (`cad::overlay`).
fn run_overlay(a: &SliceArgs, design: &crate::robot::Design, fixed: usize, rho: &Rational, bbox: [Rational; 4]) -> CliResult {
    use crate::cad::doc::RHO_NAMES;
    if a.out.is_some() {
        return Err(CliError::usage("--out writes the certificate of one mode: use --om 1 or --om 2 (the overlay's counts are certified by the same solves, not written as a certificate kind)"));
    }
    for om in crate::robot::Om::ALL {
        super::design::proven_dv(design, om)?;
    }
    let t = std::time::Instant::now();
    let progress = super::progress::Progress::spinner(a.quiet);
    progress.step("both modes: the slice for both DV curves, certified counts of OM1 and OM2 per cell");
    let ov = crate::cad::overlay::overlay_slice(design, fixed, rho, bbox.clone(), a.tries).map_err(CliError::invalid)?;
    if let Some(p) = &a.plot {
        progress.step("figure");
        let caption = format!("Both modes: {} = {rho}, cells by certified total of poses (OM1 + OM2)", RHO_NAMES[fixed]);
        crate::cad::plot::plot_slice_marked(&ov.cad, p, &[], &caption).map_err(CliError::usage)?;
    }
    drop(progress);
    let mut by_total = std::collections::BTreeMap::new();
    for r in &ov.regions {
        *by_total.entry(r.total).or_insert(0usize) += 1;
    }
    let claims = "the cells are exact (the CAD of the product of both modes' DV slices); each cell's two counts are certified DKP solves at its sample (the certificates are those of rps3 slice --om K, not written here); regions join cells of equal pairs through proven adjacencies";
    if a.json {
        let cells: Vec<serde_json::Value> = ov
            .cad
            .cells
            .iter()
            .zip(&ov.pairs)
            .map(|(c, p)| serde_json::json!({"id": c.id, "sample": [c.sample[0].to_string(), c.sample[1].to_string()], "om1": p[0], "om2": p[1], "total": c.count}))
            .collect();
        let j = serde_json::json!({
            "g": design.g.to_string(), "h": design.h.to_string(), "fixed": RHO_NAMES[fixed], "rho": rho.to_string(),
            "bbox": bbox.iter().map(|b| b.to_string()).collect::<Vec<_>>(), "vars_squared": true,
            "cells": cells, "regions": ov.regions, "regions_by_total": by_total, "undecided": ov.undecided(),
            "inconsistencies": ov.inconsistencies, "claims": claims,
        });
        println!("{}", serde_json::to_string_pretty(&j).unwrap_or_default());
    } else {
        println!("both modes, slice {} = {rho} in the box {:?}", RHO_NAMES[fixed], bbox.iter().map(|b| b.to_string()).collect::<Vec<_>>());
        if !design.is_unit() {
            println!("{}", super::design::design_line(design, None));
        }
        println!("critical values: {}, open cells: {} (each with a certified count per mode)", ov.cad.critical.len(), ov.cad.cells.len());
        for r in &ov.regions {
            println!("region {}: {} poses (OM1 {}, OM2 {}), {} cell(s)", r.id, r.total, r.om1, r.om2, r.cells.len());
        }
        println!("regions by total: {by_total:?}");
        println!("undecided cells: {:?}", ov.undecided());
        println!("time: {:.2} s", t.elapsed().as_secs_f64());
    }
    if !ov.inconsistencies.is_empty() {
        return Err(CliError::invalid(format!("inconsistent counts across a curve-free path: {}", ov.inconsistencies[0])));
    }
    Ok(if ov.undecided().is_empty() { super::exit::OK } else { super::exit::UNDECIDED })
}
