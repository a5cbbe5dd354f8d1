//! `rps3 path`: certify a trajectory free of det A = 0 through named poses (P1..P8, recomputed by
//! the certified solver) or explicit projection points, inserting detours where a straight
//! segment would meet the singularity; writes a `rps3/path/1` certificate and SVG figures.
use super::{CliError, CliResult};
use crate::robot::Om;
use crate::workspace::path::{parse_waypoint, plan_path, PathError, PathOptions, PathPlan};
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct PathArgs {
    /// Operation mode: 1 (q1 = 0) or 2 (q4 = 0).
    #[arg(long)]
    pub om: u8,
    /// The design (named poses P1..P8 and the walls exist for g = h = 1 only).
    #[command(flatten)]
    pub design: super::design::DesignArgs,
    /// Waypoints, comma separated: names P1..P8 (Table 1), `z:q2:q3` (chart coordinate
    /// +sqrt(1 - q2^2 - q3^2)), or the four unknowns `z:q2:q3:q4` (OM1) / `z:q1:q2:q3` (OM2).
    #[arg(long, allow_hyphen_values = true)]
    pub via: String,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Write PREFIX_det.svg (det A along the path) and PREFIX_joints.svg (joint-space image);
    /// with --prove-separated (OM2): PREFIX_wall.svg, slices of the pose space with the wall.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Write the certificate (schema rps3/path/1) to this file.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Report a straight segment that meets det A = 0 instead of searching a detour.
    #[arg(long)]
    pub no_detour: bool,
    /// Absolute z range of the detour roadmap, `lo:hi` (default: the waypoints' z +- 0.5).
    #[arg(long, allow_hyphen_values = true)]
    pub detour_z: Option<String>,
    /// Number of z levels of the detour roadmap.
    #[arg(long, default_value_t = 11)]
    pub detour_nz: usize,
    /// Radius (< 1) of the disk of the detour roadmap in (q2, q3).
    #[arg(long, default_value_t = 0.97)]
    pub detour_radius: f64,
    /// Prove instead that *no* non-singular path joins the two waypoints (a wall certificate,
    /// schema rps3/path/separation/1; implemented for OM1 P1,P4 and OM2 P5,P8).
    #[arg(long)]
    pub prove_separated: bool,
}

#[derive(serde::Serialize)]
struct WaypointJson {
    label: String,
    z: f64,
    q2: f64,
    q3: f64,
    inserted: bool,
    rho: [f64; 3],
}

#[derive(serde::Serialize)]
struct PathJson {
    om: u8,
    g: String,
    h: String,
    det_a_sign: i8,
    certified: bool,
    verifier: String,
    rho: Option<[String; 3]>,
    waypoints: Vec<WaypointJson>,
    segments: Vec<SegmentJson>,
    distinct_solutions: usize,
    closed: bool,
    /// max |rho(named waypoint) - rho| over the named waypoints (f64 inverse kinematics).
    named_rho_error: Option<f64>,
    det_a_min_abs_sampled: f64,
}

#[derive(serde::Serialize)]
struct SegmentJson {
    from: usize,
    to: usize,
    pieces: usize,
}

pub fn run(a: &PathArgs) -> CliResult {
    let om = Om::from_number(a.om).ok_or_else(|| CliError::usage("--om must be 1 or 2"))?;
    let design = a.design.design()?;
    if a.prove_separated {
        if !design.is_unit() {
            return Err(CliError::undecided(format!(
                "--prove-separated: the wall certificates are built for the paper's design g = h = 1 only; nothing is proven for g = {}, h = {}",
                design.g, design.h
            )));
        }
        return run_separation(a, om);
    }
    let specs = a
        .via
        .split(',')
        .filter(|s| !s.trim().is_empty())
        .map(|s| parse_waypoint(om, s))
        .collect::<Result<Vec<_>, _>>()
        .map_err(CliError::usage)?;
    let mut opts = PathOptions { detour: !a.no_detour, ..Default::default() };
    opts.roadmap.nz = a.detour_nz.clamp(2, 200);
    if !(a.detour_radius > 0.0 && a.detour_radius < 1.0) {
        return Err(CliError::usage("--detour-radius must be in (0, 1)"));
    }
    opts.roadmap.radius = a.detour_radius;
    if let Some(r) = &a.detour_z {
        let (lo, hi) = r
            .split_once(':')
            .and_then(|(l, h)| Some((l.trim().parse::<f64>().ok()?, h.trim().parse::<f64>().ok()?)))
            .filter(|(l, h)| l.is_finite() && h.is_finite() && l < h)
            .ok_or_else(|| CliError::usage("--detour-z must be lo:hi with lo < hi"))?;
        opts.roadmap.z_range = Some((lo, hi));
    }
    if !design.is_unit() && specs.iter().any(|s| matches!(s, crate::workspace::path::WaypointSpec::Named(_))) {
        return Err(CliError::usage(format!(
            "P1..P8 are the paper's poses of g = h = 1 (Table 1); for g = {}, h = {} give waypoints as z:q2:q3 or the four unknowns",
            design.g, design.h
        )));
    }
    let plan = match plan_path(&design, om, &specs, &opts) {
        Ok(p) => p,
        Err(PathError::Input(m)) => return Err(CliError::usage(m)),
        Err(PathError::Crossing(m)) => return Err(CliError::invalid(format!("not a non-singular path: {m}"))),
        Err(PathError::Undecided(m)) => return Err(CliError::undecided(m)),
    };
    let cert = plan.certificate();
    let value = serde_json::to_value(&cert).map_err(|e| CliError::invalid(format!("cannot encode the certificate: {e}")))?;
    // The independent checker must accept what we claim before anything is printed.
    let summary = crate::verify::path::verify(&value)
        .map_err(|e| CliError::undecided(format!("the independent checker rejected the planned path: {e}")))?;
    if let Some(out) = &a.out {
        crate::cert::write_json_atomic(out, &cert).map_err(CliError::usage)?;
    }
    let samples = plan.samples(200);
    if let Some(prefix) = &a.plot {
        crate::workspace::plot::plot_path(&plan, &samples, prefix).map_err(CliError::usage)?;
    }
    let report = report(&plan, &cert, &summary, &samples);
    if a.json {
        println!("{}", serde_json::to_string_pretty(&report).unwrap_or_default());
    } else {
        print_text(&report);
    }
    Ok(super::exit::OK)
}

fn report(plan: &PathPlan, cert: &crate::workspace::path::PathCertificate, summary: &str, samples: &[(f64, f64, [f64; 3])]) -> PathJson {
    let mut err: Option<f64> = None;
    let waypoints = plan
        .waypoints
        .iter()
        .map(|w| {
            let u = crate::workspace::lift::lift_f64(plan.om, &w.proj).unwrap_or([f64::NAN; 4]);
            let rho = crate::robot::inverse_kinematics(&plan.design, plan.om, &u);
            if let (Some(n), Some(r)) = (&w.named, &plan.rho) {
                let _ = n;
                let e = (0..3).map(|i| (rho[i] - r[i].to_f64()).abs()).fold(0.0, f64::max);
                err = Some(err.map_or(e, |x: f64| x.max(e)));
            }
            WaypointJson { label: w.label.clone(), z: w.proj[0], q2: w.proj[1], q3: w.proj[2], inserted: w.inserted, rho }
        })
        .collect();
    PathJson {
        om: plan.om.number(),
        g: plan.design.g.to_string(),
        h: plan.design.h.to_string(),
        det_a_sign: plan.sign,
        certified: true,
        verifier: summary.to_string(),
        rho: cert.rho.clone(),
        waypoints,
        segments: plan.segments.iter().map(|s| SegmentJson { from: s.from, to: s.to, pieces: s.pieces.len() }).collect(),
        distinct_solutions: cert.claim.distinct_solutions,
        closed: cert.claim.closed,
        named_rho_error: err,
        det_a_min_abs_sampled: samples.iter().map(|s| s.1.abs()).fold(f64::INFINITY, f64::min),
    }
}

fn print_text(r: &PathJson) {
    println!("OM{}: certified path, det A {} along every segment", r.om, if r.det_a_sign > 0 { "> 0" } else { "< 0" });
    if r.g != "1" || r.h != "1" {
        println!("design g = {}, h = {}", r.g, r.h);
    }
    if let Some(rho) = &r.rho {
        println!("named waypoints: DKP solutions at rho = ({}, {}, {})", rho[0], rho[1], rho[2]);
    }
    println!("{:<5} {:>10} {:>10} {:>10}  {:>8} {:>8} {:>8}  note", "name", "z", "q2", "q3", "rho1", "rho2", "rho3");
    for w in &r.waypoints {
        println!(
            "{:<5} {:>10.6} {:>10.6} {:>10.6}  {:>8.4} {:>8.4} {:>8.4}  {}",
            w.label,
            w.z,
            w.q2,
            w.q3,
            w.rho[0],
            w.rho[1],
            w.rho[2],
            if w.inserted { "detour" } else { "" }
        );
    }
    for s in &r.segments {
        println!("segment {} -> {}: {} certified pieces", s.from, s.to, s.pieces);
    }
    println!("checker: {}", r.verifier);
    if r.distinct_solutions >= 2 {
        println!(
            "assembly-mode change without singularity: {} distinct DKP solutions of one joint position joined{}",
            r.distinct_solutions,
            if r.closed { " by a closed loop (its joint-space image is a closed loop too)" } else { "" }
        );
    }
}

/// `--prove-separated`: a wall certificate that no non-singular path joins the two poses:
/// P1 | P4 (OM1, a wall around P4's blob) or P5 | P8 (OM2, a graph wall through the singular
/// half-circles).
fn run_separation(a: &PathArgs, om: Om) -> CliResult {
    let mut names: Vec<String> = a.via.split(',').map(|s| s.trim().to_uppercase()).filter(|s| !s.is_empty()).collect();
    names.sort();
    let cert = match (om, names.iter().map(|s| s.as_str()).collect::<Vec<_>>().as_slice()) {
        (Om::One, ["P1", "P4"]) => crate::workspace::separation::om1_p1_p4_certificate(),
        (Om::Two, ["P5", "P8"]) => crate::workspace::separation::om2_p5_p8_certificate(),
        _ => {
            return Err(CliError::usage(
                "--prove-separated is implemented for --om 1 --via P1,P4 and --om 2 --via P5,P8 (either order) only",
            ))
        }
    }
    .map_err(CliError::undecided)?;
    let summary = crate::verify::path::verify(&cert)
        .map_err(|e| CliError::undecided(format!("the independent checker rejected the wall: {e}")))?;
    if let Some(out) = &a.out {
        crate::cert::write_json_atomic(out, &cert).map_err(CliError::usage)?;
    }
    if let Some(prefix) = &a.plot {
        if om != Om::Two {
            return Err(CliError::usage("--plot with --prove-separated draws the OM2 wall only"));
        }
        let mut file = prefix.as_os_str().to_owned();
        file.push("_wall.svg");
        crate::workspace::separation_plot::plot_om2_wall(&cert["wall"], std::path::Path::new(&file)).map_err(CliError::usage)?;
    }
    let (from, to) = if om == Om::One { ("P1", "P4") } else { ("P5", "P8") };
    if a.json {
        let v = serde_json::json!({"om": om.number(), "separated": true, "verifier": summary, "certificate": cert});
        println!("{}", serde_json::to_string_pretty(&v).unwrap_or_default());
    } else {
        println!("OM{}: no non-singular path from {from} to {to} (proven)", om.number());
        println!("checker: {summary}");
    }
    Ok(super::exit::OK)
}
