//! `rps3 cusps`: singular points of the DV slice rho1 = R (cusps, nodes, isolated points) with
//! rational isolating boxes in (rho2, rho3); `--curve` prints the defining system of the cusp
//! curves in joint space (sample polylines are not built yet).
use super::dv::{parse_om, parse_rho};
use super::{CliError, CliResult};
use crate::elim::cusps::{slice_cusps_of, sqrt_box, SingularKind};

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
    /// Print the cusp curves' defining system instead of a slice.
    #[arg(long)]
    pub curve: bool,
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
    /// isolating this cusp; see elim::cusp_cert) or "float" (an f64 search with a small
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
    if a.curve {
        // rho1 from 1/2 to 6 in steps of 1/4
        let rho1s: Vec<rug::Rational> = (2..=24).map(|k| rug::Rational::from((k, 4))).collect();
        let lines = crate::elim::cusps::cusp_curve_polylines_of(dv, &rho1s, 1.0);
        if a.json {
            println!(
                "{}",
                serde_json::json!({"om": om.number(), "g": design.g.to_string(), "h": design.h.to_string(), "system": CURVE_SYSTEM, "vars": ["rho1", "rho2", "rho3"],
                    "note": "cusps of the slices rho1 = k/4, k = 2..24 (exact H = 0 test), real pose not checked",
                    "polylines": lines})
            );
        } else {
            println!("{om}: {CURVE_SYSTEM}");
            println!("{} polylines (rho1, rho2, rho3), from the cusps of the slices rho1 = k/4, k = 2..24:", lines.len());
            for l in &lines {
                let pts: Vec<String> = l.iter().map(|p| format!("({:.4}, {:.4}, {:.4})", p[0], p[1], p[2])).collect();
                println!("  {}", pts.join(" "));
            }
        }
        return Ok(super::exit::OK);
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
