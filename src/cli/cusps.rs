//! `rps3 cusps`: singular points of the DV slice rho1 = R (cusps, nodes, isolated points) with
//! rational isolating boxes in (rho2, rho3); `--curve` prints the defining system of the cusp
//! curves in joint space (sample polylines are not built yet).
use super::dv::{parse_om, parse_rho};
use super::{CliError, CliResult};
use crate::elim::slice::cusps::{slice_cusps_of, sqrt_box, SingularKind};

#[derive(clap::Args, Debug)]
pub struct CuspsArgs {
    /// Operation mode: 1 or 2.
    #[arg(long)]
    pub om: u8,
    #[command(flatten)]
    pub design: super::design::DesignArgs,
    /// The slice rho1 = R (exact positive rational).
    #[arg(long, allow_hyphen_values = true)]
    pub rho1: Option<String>,
    /// The cusp curves instead of a slice: exact projection polynomials f(u1, u2) and certified
    /// cusps on the slices rho1 = k/4 (long: about a minute).
    #[arg(long)]
    pub curve: bool,
    /// Certified cusp tubes: follow the cusp curves from the certified cusps of the slices rho1 = k/D by interval
    /// continuation, check the certificate (`rps3/cusp-tubes/1`) and write it to FILE.
    #[arg(long, value_name = "FILE")]
    pub tubes: Option<std::path::PathBuf>,
    /// With --tubes: the slices rho1 = k/D (1 <= k/D <= 5) whose certified cusps start the tubes.
    #[arg(long, default_value_t = 4)]
    pub tube_slices: i64,
    /// Also list nodes and isolated points.
    #[arg(long)]
    pub all: bool,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

#[derive(serde::Serialize)]
struct PointJson {
    rho2: [String; 2],
    rho3: [String; 2],
    u2: [String; 2],
    u3: [String; 2],
    kind: SingularKind,
    /// For cusps: whether a real pose above was found (f64 search).
    #[serde(skip_serializing_if = "Option::is_none")]
    real_pose_found: Option<bool>,
    /// For cusps: how the real triple pose above was established: "krawczyk" (a unique real
    /// triple point of the cusp system certified with MPFR intervals, its u2/u3 enclosure
    /// isolating this cusp; see elim::slice::cusp_cert) or "float" (an f64 search with a small
    /// residual only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pose_evidence: Option<&'static str>,
}

#[derive(serde::Serialize)]
struct CuspsJson {
    om: u8,
    g: String,
    h: String,
    rho1: String,
    cusps: Vec<PointJson>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    others: Vec<PointJson>,
}

const CURVE_SYSTEM: &str = "cusp curves of the DKP (joint space u = rho^2): the image under (F1, F2, F3) of \
{N = 0, D = 0, grad(D) . k = 0} where k spans the kernel of the Jacobian J of (F1, F2, F3, N) \
(k = any nonzero column of adj(J) on D = 0); equivalently the points of the DV where the slice \
curves have a cusp (S = S_x = S_y = 0 and Hessian determinant 0)";

pub fn run(a: &CuspsArgs) -> CliResult {
    let om = parse_om(a.om)?;
    let design = a.design.design()?;
    let proven = super::design::proven_dv(&design, om)?;
    let dv = &proven.dv.poly;
    if let Some(file) = &a.tubes {
        return tubes(a, om, &design, file);
    }
    if a.curve {
        return curves(a, om, &design);
    }
    let Some(r) = &a.rho1 else {
        return Err(CliError::usage("give --rho1 R (or --curve)"));
    };
    let r = parse_rho("rho1", r)?;
    let bits = 40;
    let (with_pose, pts) = slice_cusps_of(&design, om, dv, &r, bits);
    let mut cusps = Vec::new();
    let mut others = Vec::new();
    let mut undecided = false;
    for p in &pts {
        // a cusp without a real pose above is not a cusp of the real DKP: listed with --all
        let found = with_pose.iter().find(|c| c.point.x == p.x && c.point.y == p.y);
        let has_pose = found.is_some();
        let evidence = found.map(|c| if c.certified.as_ref().is_some_and(|k| k.inside_cusp_box) { "krawczyk" } else { "float" });
        let rho2 = sqrt_box(&p.x, bits / 2);
        let rho3 = sqrt_box(&p.y, bits / 2);
        let j = PointJson {
            rho2: [rho2.0.to_string(), rho2.1.to_string()],
            rho3: [rho3.0.to_string(), rho3.1.to_string()],
            u2: [p.x.0.to_string(), p.x.1.to_string()],
            u3: [p.y.0.to_string(), p.y.1.to_string()],
            kind: p.kind,
            real_pose_found: if p.kind == SingularKind::Cusp { Some(has_pose) } else { None },
            pose_evidence: if p.kind == SingularKind::Cusp { evidence } else { None },
        };
        match p.kind {
            SingularKind::Cusp if has_pose => cusps.push(j),
            SingularKind::Cusp => {
                // not proven absent: the search may have missed it
                undecided = true;
                others.push(j)
            }
            SingularKind::Undecided => {
                undecided = true;
                others.push(j)
            }
            _ if a.all => others.push(j),
            _ => {}
        }
    }
    if a.json {
        let j = CuspsJson { om: om.number(), g: design.g.to_string(), h: design.h.to_string(), rho1: r.to_string(), cusps, others };
        println!("{}", serde_json::to_string(&j).map_err(|e| CliError::invalid(e.to_string()))?);
    } else {
        if !design.is_unit() {
            println!("{}", super::design::design_line(&design, Some(&proven)));
        }
        println!("{om}, slice rho1 = {r}: {} cusp(s)", cusps.len());
        for c in cusps.iter().chain(others.iter()) {
            let ev = c.pose_evidence.map(|e| format!(" (real pose: {e})")).unwrap_or_default();
            println!("  {:?}: rho2 in [{}, {}], rho3 in [{}, {}]{ev}", c.kind, c.rho2[0], c.rho2[1], c.rho3[0], c.rho3[1]);
        }
    }
    Ok(if undecided { super::exit::UNDECIDED } else { super::exit::OK })
}

/// `--curve`: the cusp curves in the box 1 <= rho1 <= 5, 1/100 <= rho2, rho3 <= 6, with their
/// exact projection polynomials and certified points on the slices rho1 = k/4, k = 5..19
/// (`cad::cusp_curves`).
fn curves(a: &CuspsArgs, om: crate::robot::Om, design: &crate::robot::Design) -> CliResult {
    let q = |n: i64, d: i64| rug::Rational::from((n, d));
    let bbox = [q(1, 1), q(5, 1), q(1, 100), q(6, 1), q(1, 100), q(6, 1)];
    let rho1s: Vec<rug::Rational> = (5..=19).map(|k| q(k, 4)).collect();
    let c = crate::cad::cusp_curves::cusp_curves(design, om, &bbox, &rho1s, std::time::Duration::from_secs(120)).map_err(CliError::undecided)?;
    if a.json {
        println!("{}", serde_json::to_string(&serde_json::json!({"system": CURVE_SYSTEM, "curves": c})).map_err(|e| CliError::invalid(e.to_string()))?);
    } else {
        println!("{om}: {CURVE_SYSTEM}");
        println!("{} curve(s) carry cusps on the slices rho1 = k/4, k = 5..19 (box rho1 in [1, 5], rho2, rho3 in [1/100, 6]):", c.curves.len());
        for (i, k) in c.curves.iter().enumerate() {
            let cert = k.cusps.iter().filter(|p| p.real_pose == "krawczyk").count();
            println!("  curve {i}: projection f(u1, u2) of degree {}, {} cusps on the slices ({cert} with a certified real pose)", k.degree, k.cusps.len());
            for p in &k.cusps {
                println!("    rho = ({}, {:.5}, {:.5}) real pose: {}", p.rho1, p.rho_approx[1], p.rho_approx[2], p.real_pose);
            }
        }
        if !c.unassigned.is_empty() {
            println!("  {} cusp(s) on no level-2 polynomial (would contradict the projection)", c.unassigned.len());
        }
        println!("proven: {}", c.claims);
    }
    let all_certified = c.unassigned.is_empty() && c.curves.iter().all(|k| k.cusps.iter().all(|p| p.real_pose == "krawczyk"));
    Ok(if all_certified { super::exit::OK } else { super::exit::UNDECIDED })
}

/// `--tubes FILE`: certified tubes along the cusp curves in the default box (rho1 in [1, 5],
/// rho2, rho3 in [1/100, 6]), checked by the independent checker before they are written.
fn tubes(a: &CuspsArgs, om: crate::robot::Om, design: &crate::robot::Design, file: &std::path::Path) -> CliResult {
    if !(1..=64).contains(&a.tube_slices) {
        return Err(CliError::usage("--tube-slices must be in 1..=64"));
    }
    let t0 = std::time::Instant::now();
    let d = a.tube_slices;
    let rho1s: Vec<rug::Rational> = (d..=5 * d).map(|k| rug::Rational::from((k, d))).collect();
    let starts = crate::cad::cusp_tubes::starts(design, om, &rho1s).map_err(CliError::undecided)?;
    let ubox = [1.0, 25.0, 1e-4, 36.0, 1e-4, 36.0];
    let cert = crate::cad::cusp_tubes::cusp_tubes(design, om, &starts, &ubox);
    let json = serde_json::to_value(&cert).map_err(|e| CliError::invalid(e.to_string()))?;
    let summary = crate::verify::cusp_tubes::verify(&json).map_err(|e| CliError::invalid(format!("the cusp tube certificate does not verify: {e}")))?;
    crate::cert::write_json_atomic(file, &cert).map_err(CliError::usage)?;
    if a.json {
        println!("{}", serde_json::to_string(&cert.claim).map_err(|e| CliError::invalid(e.to_string()))?);
    } else {
        println!("{summary}");
        println!("{} certified slice cusps started the tubes; {:.1} s; written to {}", starts.len(), t0.elapsed().as_secs_f64(), file.display());
    }
    Ok(super::exit::OK)
}
