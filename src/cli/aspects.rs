//! `rps3 aspects`: the aspects of an operation mode (connected components of det A != 0 in the
//! projection (z, q2, q3), chart fixed), by a certified cover; prints what is proven and what is
//! not (see `workspace::aspects`).
use super::{CliError, CliResult};
use crate::robot::Om;
use crate::verify::VerifyError;
use crate::workspace::aspect_count::{aspect_count, checked_upper_bound};
use crate::workspace::aspects::AspectGrid;

#[derive(clap::Args, Debug)]
pub struct AspectsArgs {
    /// Operation mode: 1 (q1 = 0) or 2 (q4 = 0).
    #[arg(long)]
    pub om: u8,
    /// The design (the walls of the lower bound exist for g = h = 1 only).
    #[command(flatten)]
    pub design: super::design::DesignArgs,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Largest joint length rho_max: the domain is |z| <= rho_max + h.
    #[arg(long, default_value_t = 6.0)]
    pub rho_max: f64,
    /// Coarse grid cells along z.
    #[arg(long, default_value_t = 56)]
    pub nz: usize,
    /// Coarse grid cells along q2 and along q3.
    #[arg(long, default_value_t = 16)]
    pub nq: usize,
    /// Adaptive bisections per coarse cell (connectivity on the finest grid).
    #[arg(long, default_value_t = 3)]
    pub depth: u32,
    /// Try to join the N largest certified classes of each sign by certified paths between their
    /// samples (0: no joining).
    #[arg(long, default_value_t = 0)]
    pub join: usize,
    /// Build an `rps3/aspects/1` certificate (an upper bound on the number of components, see
    /// docs/workspace.md) and write it to FILE; the grid options above are then not used.
    #[arg(long, value_name = "FILE")]
    pub certify: Option<std::path::PathBuf>,
    /// Which space the count is about: `chart` (the paper's open hemisphere, q4 > 0 in OM1,
    /// q1 > 0 in OM2; the default of the report) or `pose` (z in R, q ~ -q: the chart boundary
    /// glued antipodally, where the robot moves; the default of --certify, schema 1).
    #[arg(long)]
    pub space: Option<String>,
    /// OM1: build the aspect wall certificate (rps3/aspects/walls/1: at least 10 aspects in the
    /// chart, at least 4 components in the pose space), check it and write it to FILE.
    #[arg(long, value_name = "FILE")]
    pub walls: Option<std::path::PathBuf>,
    /// With --upper-bound: draw the certificate's classes (each one aspect when the bounds
    /// meet) on slices z = const of the chart, the named poses marked, to FILE (SVG).
    #[arg(long, value_name = "FILE")]
    pub plot_classes: Option<std::path::PathBuf>,
    /// With --plot-classes: the slices (comma-separated z values).
    #[arg(long, value_name = "Z,Z,...", default_value = "3,1,0.3,0.05,-0.05,-0.3,-1,-2.88")]
    pub slices: String,
    /// With --certify: deepest subdivision level of the trees.
    #[arg(long, default_value_t = 22)]
    pub max_depth: usize,
    /// With --certify --space chart: rounds of splitting the leaves of small unjoined classes.
    #[arg(long, default_value_t = 0)]
    pub refine: usize,
    /// An `rps3/aspects/2` certificate of this mode (e.g. certs/aspects_om1_chart.json): it is
    /// checked (its mode and design must be these: OM of --om, g = h = 1) and its upper bound
    /// reported in the proof ("exactly N" when it meets the lower bound). Checking takes a few
    /// seconds (release build).
    #[arg(long, value_name = "FILE")]
    pub upper_bound: Option<std::path::PathBuf>,
    /// With --certify --space chart: C (critical-free) leaves only from this depth on (larger C
    /// leaves carry no pieces and can wall classes off from each other).
    #[arg(long, default_value_t = 6)]
    pub c_min_depth: usize,
    /// With --certify --space chart --refine: classes of at most this many pieces count as
    /// unjoined strays (their leaves and the C leaves around them are split).
    #[arg(long, default_value_t = 8)]
    pub stray: usize,
}

fn run_certify(a: &AspectsArgs, om: Om, file: &std::path::Path) -> CliResult {
    use crate::workspace::aspect_cover::{aspect_certificate, CoverParams};
    let chart_space = match a.space.as_deref().unwrap_or("pose") {
        "pose" => false,
        "chart" => true,
        _ => return Err(CliError::usage("--space must be pose or chart")),
    };
    if !(4..=30).contains(&a.max_depth) {
        return Err(CliError::usage("--max-depth must be in 4..=30"));
    }
    if chart_space {
        return run_certify_cube(a, om, file);
    }
    let p = CoverParams { max_depth: a.max_depth, chart_space, ..CoverParams::default() };
    let t0 = std::time::Instant::now();
    let design = a.design.design()?;
    let res = aspect_certificate(&design, &design.g.to_string(), &design.h.to_string(), om, &p).map_err(CliError::invalid)?;
    let secs = t0.elapsed().as_secs_f64();
    let Some(cert) = res.certificate else {
        return Ok(report_undecided(om, &res.undecided, a.max_depth, res.leaves.iter().sum::<usize>(), secs));
    };
    write_certificate(file, &cert)?;
    if let Some(rep) = &res.report {
        println!(
            "OM{} ({}): at most {} components; leaves {:?} (O, P/N, monotone, C, A = {:?}), {} pieces, {} joins, {secs:.1} s",
            om.number(),
            a.space.as_deref().unwrap_or("pose"),
            rep.classes.len(),
            rep.leaves,
            rep.kinds,
            rep.pieces,
            rep.joins
        );
        for c in &rep.classes {
            println!("  class: sign {} in the chart, {} pieces, sample (z, A, B) = ({:.4}, {:.4}, {:.4})", c.sign, c.pieces, c.sample_zab[0], c.sample_zab[1], c.sample_zab[2]);
        }
    }
    Ok(super::exit::OK)
}

/// The boxes a cover left undecided: a one-line summary on stderr and, with
/// RPS3_ASPECTS_UNDECIDED=FILE, all of them in FILE; the exit code for undecided.
fn report_undecided(om: Om, undecided: &[(usize, [f64; 3], [f64; 3])], depth: usize, leaves: usize, secs: f64) -> i32 {
    let first: Vec<String> = undecided.iter().take(5).map(|(c, l, h)| format!("tree {c} [{l:?}, {h:?}]")).collect();
    eprintln!("OM{}: {} box(es) undecided at depth {depth} ({leaves} leaves, {secs:.1} s); first: {}", om.number(), undecided.len(), first.join("; "));
    if let Ok(path) = std::env::var("RPS3_ASPECTS_UNDECIDED") {
        let rows: Vec<String> = undecided.iter().map(|(c, l, h)| format!("{c} {} {} {} {} {} {}", l[0], l[1], l[2], h[0], h[1], h[2])).collect();
        let _ = std::fs::write(path, rows.join("\n"));
    }
    super::exit::UNDECIDED
}

/// Certificates are written atomically (a killed run leaves no half-written file).
fn write_certificate(file: &std::path::Path, cert: &serde_json::Value) -> Result<(), CliError> {
    crate::cert::write_json_atomic(file, cert).map_err(CliError::usage)
}

/// `--space chart`: the cube-chart certificate (schema rps3/aspects/2).
fn run_certify_cube(a: &AspectsArgs, om: Om, file: &std::path::Path) -> CliResult {
    use crate::workspace::aspect_cover::{cube_certificate, CubeParams};
    let p = CubeParams { max_depth: a.max_depth, refine_rounds: a.refine, c_min_depth: a.c_min_depth, stray: a.stray, ..CubeParams::default() };
    let t0 = std::time::Instant::now();
    let design = a.design.design()?;
    let res = cube_certificate(&design, &design.g.to_string(), &design.h.to_string(), om, &p).map_err(CliError::invalid)?;
    let secs = t0.elapsed().as_secs_f64();
    eprintln!("OM{} (chart, cube charts): boxes examined per depth {:?}", om.number(), res.per_depth);
    let Some(cert) = res.certificate else {
        return Ok(report_undecided(om, &res.undecided, a.max_depth, res.leaves, secs));
    };
    write_certificate(file, &cert)?;
    if let Some(rep) = &res.report {
        println!(
            "OM{} (chart): at most {} components; {} leaves (P/N, monotone, C, A = {:?}), {} pieces, {} joins, {secs:.1} s",
            om.number(),
            rep.classes.len(),
            rep.leaves,
            rep.kinds,
            rep.pieces,
            rep.joins
        );
        for c in &rep.classes {
            println!("  class: sign {}, {} pieces, sample (z, qa, qb, w) = ({:.4}, {:.4}, {:.4}, {:.4})", c.sign, c.pieces, c.sample[0], c.sample[1], c.sample[2], c.sample[3]);
        }
    }
    Ok(super::exit::OK)
}

pub fn run(a: &AspectsArgs) -> CliResult {
    let om = Om::from_number(a.om).ok_or_else(|| CliError::usage("--om must be 1 or 2"))?;
    if let Some(file) = &a.certify {
        return run_certify(a, om, file);
    }
    if let Some(file) = &a.walls {
        return run_walls(a, om, file);
    }
    let pose_space = match a.space.as_deref().unwrap_or("chart") {
        "chart" => false,
        "pose" => true,
        _ => return Err(CliError::usage("--space must be chart or pose")),
    };
    if !(a.rho_max.is_finite() && a.rho_max > 0.0 && a.rho_max <= 100.0) {
        return Err(CliError::usage("--rho-max must be in (0, 100]"));
    }
    let fine = (a.nz as u128) * (a.nq as u128).pow(2) * 8u128.pow(a.depth.min(10));
    if a.nz == 0 || a.nq < 2 || a.depth > 6 || fine > 40_000_000 {
        return Err(CliError::usage("--nz >= 1, --nq >= 2, --depth <= 6 and nz * nq^2 * 8^depth <= 4e7"));
    }
    // The upper bound: an rps3/aspects/2 certificate of this mode, checked here.
    let design = a.design.design()?;
    let upper = match &a.upper_bound {
        None => None,
        Some(path) => Some(checked_upper_bound(path, &design, om).map_err(|e| match e {
            VerifyError::Malformed(m) => CliError::usage(m),
            VerifyError::Invalid(m) => CliError::invalid(m),
        })?),
    };
    if let Some(file) = &a.plot_classes {
        let Some(path) = &a.upper_bound else { return Err(CliError::usage("--plot-classes needs --upper-bound FILE (the chart certificate whose classes are drawn)")) };
        plot_classes(path, om, file, &a.slices)?;
    }
    let grid = AspectGrid { z_max: a.rho_max + design.h.to_f64(), nz: a.nz, nq: a.nq, depth: a.depth };
    let out = aspect_count(&design, om, &grid, a.rho_max, a.join, upper, pose_space);
    if a.json {
        println!("{}", serde_json::to_string_pretty(&out).unwrap_or_default());
    } else {
        print!("{}", out.text_report(&design));
    }
    Ok(super::exit::OK)
}

/// `--walls FILE` (OM1, g = h = 1): the aspect wall certificate, checked before it is written.
fn run_walls(a: &AspectsArgs, om: Om, file: &std::path::Path) -> CliResult {
    if om != Om::One {
        return Err(CliError::usage("--walls: OM1 only (OM2's walls are certs/path_om2_p5p8.json; its chart boundary is singular, so its chart and pose counts agree)"));
    }
    if !a.design.design()?.is_unit() {
        return Err(CliError::usage("--walls: the blob wall is known for g = h = 1 only"));
    }
    let cert = crate::workspace::aspect_walls::om1_aspect_walls_certificate().map_err(CliError::invalid)?;
    let summary = crate::verify::aspect_walls::verify(&cert).map_err(|e| CliError::invalid(format!("the aspect wall certificate does not verify: {e}")))?;
    crate::cert::write_json_atomic(file, &cert).map_err(CliError::usage)?;
    println!("{summary}");
    Ok(super::exit::OK)
}

/// `--plot-classes FILE`: the checked chart certificate's classes on slices z = const.
fn plot_classes(cert: &std::path::Path, om: Om, file: &std::path::Path, slices: &str) -> Result<(), CliError> {
    use crate::report::aspect_classes_plot::{plot_class_slices_svg, ClassLocator};
    let zs: Vec<f64> = slices
        .split(',')
        .map(|t| t.trim().parse::<f64>().ok().filter(|z| z.is_finite() && z.abs() <= 100.0))
        .collect::<Option<_>>()
        .filter(|v: &Vec<f64>| !v.is_empty() && v.len() <= 16)
        .ok_or_else(|| CliError::usage("--slices: 1 to 16 comma-separated finite z values, |z| <= 100"))?;
    let v = crate::verify::input::read_certificate(cert).map_err(|e| CliError::usage(format!("{}: {e}", cert.display())))?;
    let loc = ClassLocator::new(&v, om).map_err(CliError::invalid)?;
    let markers = crate::report::aspect_classes_plot::named_markers(om);
    plot_class_slices_svg(file, &loc, &zs, 160, &markers).map_err(CliError::usage)?;
    eprintln!("wrote {} ({} classes, {} slices)", file.display(), loc.report.classes.len(), zs.len());
    Ok(())
}
