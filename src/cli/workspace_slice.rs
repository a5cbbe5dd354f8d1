//! `rps3 workspace-slice`: basic regions of the workspace slice z = const in the chart disk:
//! singularity curve D = 0, characteristic curves DV(rho^2(pose)) = 0, and the certified DKP count
//! of each region (grid plus certified counts; see `workspace::slice` for what is certified).
use super::{CliError, CliResult};
use crate::robot::{dkp_system, Om};
use crate::workspace::slice::workspace_slice_with;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct WorkspaceSliceArgs {
    /// Operation mode: 1 (q1 = 0) or 2 (q4 = 0).
    #[arg(long)]
    pub om: u8,
    #[command(flatten)]
    pub design: super::design::DesignArgs,
    /// The fixed height z of the slice.
    #[arg(long, default_value = "3", allow_hyphen_values = true)]
    pub z: String,
    /// Grid points per axis.
    #[arg(long, default_value_t = 160)]
    pub n: usize,
    /// Print one JSON object instead of text (regions and curve points; no grid).
    #[arg(long)]
    pub json: bool,
    /// Write an SVG figure.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Compute the characteristic curve of the slice exactly (z an exact rational): K_s with
    /// DV(rho^2(pose)) (1 + m)^(4d) = D_s^2 K_s in the stereographic chart (s, t), the identity
    /// checked exactly; prints its degree and terms, and writes K_s and D_s to FILE (text, one
    /// polynomial per line, variables s, t).
    #[arg(long, value_name = "FILE")]
    pub characteristic: Option<PathBuf>,
    /// Certified regions instead of grid regions: grid cells (boxes) with det A and DV(rho^2)
    /// of one certified sign on the whole cell, joined through shared edges; each region's
    /// count certified at one cell centre (see `workspace::slice::certified_regions`); a lower
    /// bound on the distinct basic regions and the regions joined into aspects. --n must then be
    /// a power of two (dyadic cells: 128, 256, 512).
    #[arg(long)]
    pub certified: bool,
    /// With --certified: write the certificate (`rps3/workspace/slice/1`: the exact D_s and K_s,
    /// the regions with their DKP certificates, the joins inside aspects) to FILE; `rps3 verify
    /// FILE` re-checks it.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// With --characteristic: the surface in 3D (z free, variables z, s, t) instead of the
    /// slice (OM2 about a minute, OM1 about a quarter of an hour).
    #[arg(long)]
    pub surface: bool,
}

#[derive(serde::Serialize)]
struct SliceJson<'a> {
    om: u8,
    g: String,
    h: String,
    z: f64,
    grid: usize,
    regions: &'a [crate::workspace::slice::BasicRegion],
    singular_curve_points: usize,
    characteristic_curve_points: usize,
    certified: &'static str,
}

pub fn run(a: &WorkspaceSliceArgs) -> CliResult {
    let om = Om::from_number(a.om).ok_or_else(|| CliError::usage("--om must be 1 or 2"))?;
    let z: f64 = a.z.trim().parse().ok().filter(|v: &f64| v.is_finite() && v.abs() <= 100.0).ok_or_else(|| CliError::usage("--z must be a number with |z| <= 100"))?;
    if !(8..=1000).contains(&a.n) {
        return Err(CliError::usage("--n must be in [8, 1000]"));
    }
    let design = a.design.design()?;
    if let (Some(file), true) = (&a.characteristic, a.surface) {
        let t0 = std::time::Instant::now();
        let c = crate::workspace::characteristic::characteristic_surface(&design, om).map_err(CliError::invalid)?;
        return report_characteristic(file, &format!("OM{}, 3D", om.number()), &["z", "s", "t"], &c.characteristic, &c.singular, c.dv_degree, c.identity_nodes, t0);
    }
    if let Some(file) = &a.characteristic {
        let z0: rug::Rational = a.z.trim().parse().map_err(|_| CliError::usage("--z must be an exact rational (e.g. 3 or -5/2) with --characteristic"))?;
        let t0 = std::time::Instant::now();
        let c = crate::workspace::characteristic::characteristic_slice(&design, om, &z0).map_err(CliError::invalid)?;
        return report_characteristic(file, &format!("OM{} slice z = {}", om.number(), c.z0), &["s", "t"], &c.characteristic, &c.singular, c.dv_degree, c.identity_nodes, t0);
    }
    if a.certified {
        return run_certified(a, &design, om, z);
    }
    let proven = super::design::proven_dv(&design, om)?;
    let sys = dkp_system(&design, om);
    let s = workspace_slice_with(&sys, &proven.dv.poly, z, a.n, (a.n * a.n) / 2000 + 3);
    if let Some(p) = &a.plot {
        crate::workspace::plot::plot_slice(&s, p).map_err(CliError::usage)?;
    }
    let certified = "the DKP count of each region's sample (certified solver) and the signs at grid points; region boundaries are grid approximations";
    if a.json {
        let j = SliceJson {
            om: s.om,
            g: design.g.to_string(),
            h: design.h.to_string(),
            z: s.z,
            grid: s.n,
            regions: &s.regions,
            singular_curve_points: s.singular_edges.len(),
            characteristic_curve_points: s.characteristic_edges.len(),
            certified,
        };
        println!("{}", serde_json::to_string_pretty(&j).unwrap_or_default());
    } else {
        println!("OM{} slice z = {}: {} regions on a {}x{} grid", s.om, s.z, s.regions.len(), s.n, s.n);
        if !design.is_unit() {
            println!("{}", super::design::design_line(&design, Some(&proven)));
        }
        let tiny = s.regions.iter().filter(|r| r.dkp_poses.is_none()).count();
        for r in s.regions.iter().filter(|r| r.dkp_poses.is_some()) {
            println!(
                "  region {:>3}: det A {}, DV {}, {:>6} points, sample (q2, q3) = ({:.3}, {:.3}), rho = ({:.4}, {:.4}, {:.4}), DKP poses: {}",
                r.id,
                if r.det_a_sign > 0 { "> 0" } else { "< 0" },
                if r.dv_sign > 0 { "> 0" } else { "< 0" },
                r.grid_points,
                r.sample[1],
                r.sample[2],
                r.rho[0],
                r.rho[1],
                r.rho[2],
                r.dkp_poses.map_or("-".to_string(), |k| k.to_string())
            );
        }
        if tiny > 0 {
            println!("  ... and {tiny} tiny region(s) (a few grid points, along the curves; not solved, --json lists them)");
        }
        println!("certified: {certified}");
    }
    Ok(super::exit::OK)
}

/// Writes K and D (one per line, variables `names`) to `file` and prints their degrees.
#[allow(clippy::too_many_arguments)]
fn report_characteristic(file: &std::path::Path, what: &str, names: &[&str], k: &crate::poly::MPoly, d: &crate::poly::MPoly, dv_degree: u32, nodes: usize, t0: std::time::Instant) -> CliResult {
    let text = format!("{}\n{}\n", k.to_string_with(names), d.to_string_with(names));
    std::fs::write(file, text).map_err(|e| CliError::usage(format!("cannot write {}: {e}", file.display())))?;
    let zdeg = if names.len() == 3 { format!("; degree {} in z", k.degree_in(0).unwrap_or(0)) } else { String::new() };
    println!(
        "{what}: characteristic polynomial K of degree {} ({} terms{zdeg}), singular polynomial D of degree {} ({} terms); DV (degree {dv_degree}) composed = D^2 K, checked exactly at {nodes} nodes ({:.1} s); written to {}",
        k.degree().unwrap_or(0),
        k.num_terms(),
        d.degree().unwrap_or(0),
        d.num_terms(),
        t0.elapsed().as_secs_f64(),
        file.display()
    );
    Ok(super::exit::OK)
}

/// `--certified`: the certificate of the slice (`workspace::slice_cert`), printed, drawn and
/// written as asked.
fn run_certified(a: &WorkspaceSliceArgs, design: &crate::robot::Design, om: Om, z: f64) -> CliResult {
    let z0: rug::Rational = a.z.trim().parse().map_err(|_| CliError::usage("--z must be an exact rational (e.g. 3 or -5/2) with --certified"))?;
    if !a.n.is_power_of_two() {
        return Err(CliError::usage("--n must be a power of two with --certified (dyadic cells: 128, 256, 512)"));
    }
    super::design::proven_dv(design, om)?;
    let (cert, regions, cell_region) = crate::workspace::slice_cert::slice_certificate(design, om, &z0, a.n, 4).map_err(CliError::invalid)?;
    if let Some(p) = &a.plot {
        crate::workspace::slice::plot_certified_regions(p, om, &z0, &regions, &cell_region, a.n).map_err(CliError::usage)?;
    }
    if let Some(p) = &a.out {
        crate::cert::write_json_atomic(p, &cert).map_err(CliError::usage)?;
    }
    let counted: Vec<_> = regions.iter().filter(|r| r.proof.is_some()).collect();
    let not_claimed = "not claimed: that every basic region is found (thin ones may hide in uncertified cells, near the curves) or that regions in one flood component are one basic region";
    if a.json {
        println!("{}", serde_json::json!({"om": om.number(), "g": design.g.to_string(), "h": design.h.to_string(), "z": z, "grid": a.n, "regions": counted, "claim": cert.claim, "certified": format!("each region: a connected union of grid cells of the stereographic chart (s, t) on each of which the exact D_s and K_s have a certified sign (so inside one basic region), with the certified DKP count at one cell centre (equal on the whole region); basic_regions_at_least: distinct basic regions they lie in; aspect_groups: regions joined inside one aspect by segments with det A of one sign; {not_claimed}")}));
        return Ok(super::exit::OK);
    }
    let c = &cert.claim;
    println!(
        "OM{} slice z = {}: {} certified regions with a certified count on a {}x{} grid of cells ({} of {} disk cells in them, {} cells with certified signs), in at least {} distinct basic regions",
        om.number(),
        z0,
        counted.len(),
        a.n,
        a.n,
        c.region_cells,
        c.disk_cells,
        c.certified_cells,
        c.basic_regions_at_least
    );
    for (i, r) in counted.iter().enumerate() {
        println!(
            "  region {i}: det A {} 0, {} poses, {} cells, s in [{:.3}, {:.3}], t in [{:.3}, {:.3}], sample (q2, q3) = ({:.4}, {:.4})",
            if r.det_a_sign > 0 { ">" } else { "<" },
            r.dkp_poses.unwrap_or(0),
            r.cells,
            r.bbox_st[0],
            r.bbox_st[1],
            r.bbox_st[2],
            r.bbox_st[3],
            r.sample[1],
            r.sample[2]
        );
    }
    for g in &c.aspect_groups {
        let counts: Vec<usize> = g.iter().map(|&i| cert.regions[i].poses).collect();
        println!("  one aspect: regions {g:?}, counts {counts:?}");
    }
    println!("certified: each region is connected, lies in one basic region and has the printed count; regions of other signs, counts or flood components are different basic regions; the groups are joined inside one aspect; {not_claimed}");
    if let Some(p) = &a.out {
        println!("certificate written to {} (rps3 verify re-checks it)", p.display());
    }
    Ok(super::exit::OK)
}
