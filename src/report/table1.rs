//! Table 1 of the paper, reproduced with certificates: the certified DKP at the two printed joint
//! positions, the det A > 0 poses, and their distance to the printed (rounded) values, which are
//! embedded in the binary from `tests/fixtures/table1.json` (a copy of the reference file).

use crate::robot::{parse_positive_rational, Design, Om};
use crate::solve::{solve_om, SolveOptions, Status};
use rug::Rational;
use std::path::Path;

/// The printed Table 1, as shipped with the sources.
pub const TABLE1_JSON: &str = include_str!("../../tests/fixtures/table1.json");

/// One printed pose: its name (P1..P8) and the four unknowns (z first) as printed.
#[derive(Clone, Debug)]
pub struct PrintedPose {
    pub name: String,
    pub unknowns: [f64; 4],
}

/// One half of Table 1.
#[derive(Clone, Debug)]
pub struct PrintedOm {
    pub om: Om,
    /// The joint lengths as printed ("3.90" is read as the exact decimal 39/10).
    pub rho_text: [String; 3],
    pub rho: [Rational; 3],
    pub poses: Vec<PrintedPose>,
}

/// Parses the embedded Table 1.
pub fn printed_table1() -> Result<Vec<PrintedOm>, String> {
    let v: serde_json::Value = serde_json::from_str(TABLE1_JSON).map_err(|e| format!("table1.json: {e}"))?;
    let mut out = Vec::new();
    for om in Om::ALL {
        let key = format!("om{}", om.number());
        let o = v.get(&key).ok_or_else(|| format!("table1.json: no {key}"))?;
        let rho_v = o.get("rho").and_then(|r| r.as_array()).filter(|a| a.len() == 3).ok_or("table1.json: rho")?;
        // Two decimals as printed in the paper ("3.90"), exact.
        let rho_text: [String; 3] = std::array::from_fn(|i| format!("{:.2}", rho_v[i].as_f64().unwrap_or(f64::NAN)));
        let mut rho: [Rational; 3] = Default::default();
        for i in 0..3 {
            rho[i] = parse_positive_rational(&rho_text[i])?;
        }
        let poses_v = o.get("poses").and_then(|p| p.as_object()).ok_or("table1.json: poses")?;
        let mut poses = Vec::new();
        for (name, vals) in poses_v {
            let a = vals.as_array().filter(|a| a.len() == 4).ok_or("table1.json: pose")?;
            let unknowns: [f64; 4] = std::array::from_fn(|i| a[i].as_f64().unwrap_or(f64::NAN));
            poses.push(PrintedPose { name: name.clone(), unknowns });
        }
        poses.sort_by(|a, b| a.name.cmp(&b.name));
        out.push(PrintedOm { om, rho_text, rho, poses });
    }
    Ok(out)
}

/// A certified pose next to the printed one it matches.
#[derive(Clone, Debug)]
pub struct MatchedPose {
    pub name: String,
    pub printed: [f64; 4],
    /// The certified pose's unknowns (Krawczyk centre, chart representative).
    pub solved: [f64; 4],
    pub det_a_sign: Option<i8>,
    /// max_i |solved_i - printed_i|.
    pub max_diff: f64,
}

/// The reproduction of one OM.
#[derive(Clone, Debug)]
pub struct Table1Om {
    pub om: Om,
    pub rho_text: [String; 3],
    pub certified: bool,
    pub reason: Option<String>,
    pub real_solutions: usize,
    pub poses: usize,
    pub det_pos: usize,
    pub det_neg: usize,
    /// All certified poses (unknowns, det A sign), z descending, then the other unknowns ascending.
    pub all_poses: Vec<([f64; 4], Option<i8>)>,
    pub matched: Vec<MatchedPose>,
    /// Certificate path (relative to the report folder) and the verifier's answer.
    pub cert: Option<String>,
    pub verification: Option<Result<String, String>>,
    pub solve_ms: f64,
}

/// Solves both Table 1 points; with `out`, writes `out/certs/table1_om<k>.json` and re-verifies
/// each with the independent checker.
pub fn reproduce_table1(out: Option<&Path>) -> Result<Vec<Table1Om>, String> {
    let design = Design::unit();
    let mut res = Vec::new();
    for p in printed_table1()? {
        let t0 = std::time::Instant::now();
        let o = solve_om(&design, p.om, &p.rho, &SolveOptions::default());
        let solve_ms = t0.elapsed().as_secs_f64() * 1e3;
        let mut all_poses: Vec<([f64; 4], Option<i8>)> = o.poses.iter().map(|q| (q.unknowns, q.det_a_sign)).collect();
        // A total order that does not depend on the solver's discovery order: z descending,
        // then the quaternion unknowns ascending, compared at the printed precision.
        let key = |u: &[f64; 4]| -> [i64; 4] { std::array::from_fn(|i| ((if i == 0 { -u[i] } else { u[i] }) * 1e6).round() as i64) };
        all_poses.sort_by_key(|(u, _)| key(u));
        let matched = p
            .poses
            .iter()
            .map(|pp| {
                let best = o
                    .poses
                    .iter()
                    .map(|q| (q, (0..4).map(|i| (q.unknowns[i] - pp.unknowns[i]).abs()).fold(0.0, f64::max)))
                    .min_by(|a, b| a.1.total_cmp(&b.1));
                match best {
                    Some((q, d)) => MatchedPose { name: pp.name.clone(), printed: pp.unknowns, solved: q.unknowns, det_a_sign: q.det_a_sign, max_diff: d },
                    None => MatchedPose { name: pp.name.clone(), printed: pp.unknowns, solved: [f64::NAN; 4], det_a_sign: None, max_diff: f64::INFINITY },
                }
            })
            .collect();
        let (mut cert, mut verification) = (None, None);
        if let (Some(dir), Some(c)) = (out, &o.certificate) {
            let rel = format!("certs/table1_om{}.json", p.om.number());
            let path = dir.join(&rel);
            crate::cert::write_json_atomic(&path, c)?;
            verification = Some(crate::verify::verify_file(&path).map_err(|e| e.to_string()));
            cert = Some(rel);
        }
        res.push(Table1Om {
            om: p.om,
            rho_text: p.rho_text.clone(),
            certified: o.status == Status::Certified,
            reason: match &o.status {
                Status::Undecided { reason } => Some(reason.clone()),
                Status::Certified => None,
            },
            real_solutions: o.real_solutions,
            poses: o.real_solutions / 2,
            det_pos: o.poses.iter().filter(|q| q.det_a_sign == Some(1)).count(),
            det_neg: o.poses.iter().filter(|q| q.det_a_sign == Some(-1)).count(),
            all_poses,
            matched,
            cert,
            verification,
            solve_ms,
        });
    }
    Ok(res)
}

/// Six decimals; a value that rounds to zero prints as 0.000000 (never "-0.000000").
fn f6(x: f64) -> String {
    let s = format!("{x:.6}");
    if s == "-0.000000" { "0.000000".to_string() } else { s }
}

fn sign_text(s: Option<i8>) -> &'static str {
    match s {
        Some(1) => "> 0",
        Some(-1) => "< 0",
        _ => "not decided by the box",
    }
}

/// The Markdown table of certified numbers (deterministic: no timings, no paths that vary).
pub fn numbers_markdown(t: &[Table1Om]) -> String {
    let mut s = String::new();
    s += "| OM | rho | status | real solutions | poses | det A > 0 | det A < 0 | undecided sign |\n|---|---|---|---|---|---|---|---|\n";
    for o in t {
        s += &format!(
            "| OM{} | ({}, {}, {}) | {} | {} | {} | {} | {} | {} |\n",
            o.om.number(),
            o.rho_text[0],
            o.rho_text[1],
            o.rho_text[2],
            if o.certified { "certified" } else { "undecided" },
            o.real_solutions,
            o.poses,
            o.det_pos,
            o.det_neg,
            o.poses - o.det_pos - o.det_neg
        );
    }
    s += "\nTable 1 (det A > 0 poses), certified centres (6 decimals) against the printed values:\n\n";
    s += "| pose | unknowns | certified | printed | max diff | det A |\n|---|---|---|---|---|---|\n";
    for o in t {
        let names = o.om.unknowns().join(", ");
        for m in &o.matched {
            s += &format!(
                "| {} | ({names}) | ({}) | ({}) | {:.4} | {} |\n",
                m.name,
                m.solved.iter().map(|x| f6(*x)).collect::<Vec<_>>().join(", "),
                m.printed.iter().map(|x| format!("{x}")).collect::<Vec<_>>().join(", "),
                m.max_diff,
                sign_text(m.det_a_sign)
            );
        }
    }
    s += "\nAll certified poses (chart representative, z descending, then the quaternion unknowns ascending):\n\n| OM | z | quaternion unknowns | det A |\n|---|---|---|---|\n";
    for o in t {
        for (u, sg) in &o.all_poses {
            s += &format!("| OM{} | {} | ({}, {}, {}) | {} |\n", o.om.number(), f6(u[0]), f6(u[1]), f6(u[2]), f6(u[3]), sign_text(*sg));
        }
    }
    s
}
