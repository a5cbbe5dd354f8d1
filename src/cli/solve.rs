//! `rps3 solve`: certified direct kinematics at one joint position.
use super::{exit, CliError, CliResult};
use crate::robot::{parse_positive_rational, Om};
use crate::solve::{solve_om, OmOutcome, SolveOptions, Status};
use rug::Rational;
use serde_json::{json, Value};
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct SolveArgs {
    /// Joint lengths rho1,rho2,rho3 (exact decimals or fractions, e.g. 3.90,3.24,81/25).
    #[arg(long, allow_hyphen_values = true)]
    pub rho: String,
    /// Operation mode: 1, 2 or both.
    #[arg(long, default_value = "both")]
    pub om: String,
    #[command(flatten)]
    pub design: super::design::DesignArgs,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
    /// Write the certificate to FILE (with both modes: FILE with -om1 / -om2 before the extension).
    #[arg(long, value_name = "FILE")]
    pub cert: Option<PathBuf>,
    /// Use the search in all four unknowns (certificate schema rps3/dkp/3) instead of the
    /// reduced two-unknown search (schema rps3/dkp/5, the default).
    #[arg(long)]
    pub four_unknowns: bool,
}

/// Parses "r1,r2,r3" into three positive exact rationals.
pub fn parse_rho(s: &str) -> Result<[Rational; 3], CliError> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() != 3 {
        return Err(CliError::usage(format!("--rho needs three comma-separated lengths, got {}", parts.len())));
    }
    let mut out: Vec<Rational> = Vec::new();
    for (i, p) in parts.iter().enumerate() {
        out.push(parse_positive_rational(p).map_err(|e| CliError::usage(format!("rho{}: {e}", i + 1)))?);
    }
    Ok([out[0].clone(), out[1].clone(), out[2].clone()])
}

/// Parses "1", "2" or "both".
pub fn parse_oms(s: &str) -> Result<Vec<Om>, CliError> {
    match s.trim() {
        "1" => Ok(vec![Om::One]),
        "2" => Ok(vec![Om::Two]),
        "both" => Ok(vec![Om::One, Om::Two]),
        other => Err(CliError::usage(format!("--om must be 1, 2 or both, not {other:?}"))),
    }
}

pub use super::design::parse_design;

fn cert_path(base: &std::path::Path, om: Om, both: bool) -> PathBuf {
    if !both {
        return base.to_path_buf();
    }
    let stem = base.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_default();
    let ext = base.extension().map(|e| format!(".{}", e.to_string_lossy())).unwrap_or_default();
    base.with_file_name(format!("{stem}-om{}{ext}", om.number()))
}

/// The JSON form of one mode's outcome.
pub fn outcome_json(o: &OmOutcome) -> Value {
    let poses: Vec<Value> = o
        .poses
        .iter()
        .map(|p| {
            json!({
                "z": p.unknowns[0],
                "q": p.quaternion,
                "x": p.x,
                "y": p.y,
                "det_a_sign": p.det_a_sign,
                "box": p.bx.iter().map(|i| [crate::solve::exact(i.lo), crate::solve::exact(i.hi)]).collect::<Vec<_>>(),
            })
        })
        .collect();
    let mut v = json!({ "count": o.real_solutions / 2, "real_solutions": o.real_solutions, "poses": poses, "boxes_searched": o.stats.boxes });
    if let Some(r) = &o.reach {
        v["proof"] = json!("reach");
        v["legs"] = json!(r.legs);
    }
    if let Status::Undecided { reason } = &o.status {
        v = json!({
            "count": Value::Null,
            "status": "undecided",
            "reason": reason,
            "unresolved": o.unresolved.iter().take(20).map(|b| b.iter().map(|i| [crate::solve::exact(i.lo), crate::solve::exact(i.hi)]).collect::<Vec<_>>()).collect::<Vec<_>>(),
            "unresolved_total": o.unresolved.len(),
        });
    }
    v
}

pub fn run(a: &SolveArgs) -> CliResult {
    let rho = parse_rho(&a.rho)?;
    let oms = parse_oms(&a.om)?;
    let design = a.design.design()?;
    if let Some(why) = crate::solve::range::out_of_range(&design, &rho) {
        if crate::robot::reach::separated_legs(&design, &rho).is_none() {
            return Err(CliError::usage(why));
        }
    }
    let opts = SolveOptions { skip_certificate: a.cert.is_none(), four_unknowns: a.four_unknowns, ..SolveOptions::default() };
    let outcomes: Vec<OmOutcome> = oms.iter().map(|&om| solve_om(&design, om, &rho, &opts)).collect();
    let undecided = outcomes.iter().any(|o| o.status != Status::Certified);
    if let Some(base) = &a.cert {
        for o in &outcomes {
            let path = cert_path(base, o.om, oms.len() > 1);
            if let Some(c) = &o.certificate {
                crate::cert::write_json_atomic(&path, c).map_err(CliError::usage)?;
            } else if let Some(r) = &o.reach {
                crate::cert::write_json_atomic(&path, r).map_err(CliError::usage)?;
            }
        }
    }
    let rho_text: Vec<String> = a.rho.split(',').map(|s| s.trim().to_string()).collect();
    if a.json {
        let mut v = json!({
            "rho": rho_text,
            "g": design.g.to_string(),
            "h": design.h.to_string(),
            "status": if undecided { "undecided" } else { "certified" },
        });
        let mut total = 0;
        for o in &outcomes {
            v[format!("om{}", o.om.number())] = outcome_json(o);
            total += o.real_solutions / 2;
        }
        v["total"] = if undecided { Value::Null } else { json!(total) };
        println!("{}", serde_json::to_string_pretty(&v).unwrap_or_default());
    } else {
        println!("rho = ({}), g = {}, h = {}", rho_text.join(", "), design.g, design.h);
        for o in &outcomes {
            match &o.status {
                Status::Certified if o.reach.is_some() => {
                    let (i, j) = o.reach.as_ref().map(|r| (r.legs[0], r.legs[1])).unwrap_or_default();
                    println!("OM{}: 0 poses (certified exactly: |rho{i} - rho{j}| > |A{i}A{j}| + |b{i}b{j}| = sqrt3 (g + h), legs {i} and {j} cannot both close)", o.om.number());
                }
                Status::Certified => {
                    println!("OM{}: {} poses (certified; {} real solutions, q and -q paired)", o.om.number(), o.real_solutions / 2, o.real_solutions);
                    for (k, p) in o.poses.iter().enumerate() {
                        let q = p.quaternion;
                        let s = match p.det_a_sign {
                            Some(1) => "det A > 0",
                            Some(_) => "det A < 0",
                            None => "det A sign not decided",
                        };
                        println!(
                            "  {:>2}. z = {:+.6}  q = ({:+.6}, {:+.6}, {:+.6}, {:+.6})  x = {:+.6}  y = {:+.6}  {s}",
                            k + 1, p.unknowns[0], q[0], q[1], q[2], q[3], p.x, p.y
                        );
                    }
                }
                Status::Undecided { reason } => {
                    println!("OM{}: undecided: {reason}", o.om.number());
                    if let Some(b) = o.unresolved.first() {
                        println!("  witness box: {:?}", b.iter().map(|i| (i.lo, i.hi)).collect::<Vec<_>>());
                    }
                }
            }
        }
    }
    Ok(if undecided { exit::UNDECIDED } else { exit::OK })
}
