//! `rps3 cad`: a box of joint space swept by slice CADs rho1 = r at rational r, each with a
//! certified count per open cell (the exact 3D projection is not computed, see docs/cad.md).
use super::{CliError, CliResult};
use crate::cad::slice::SliceSpec;
use crate::robot::parse_positive_rational;
use rug::Rational;
use serde_json::json;

#[derive(clap::Args, Debug)]
pub struct CadArgs {
    /// Operation mode, 1 or 2.
    #[arg(long)]
    pub om: u8,
    /// lo1,hi1,lo2,hi2,lo3,hi3 (positive rationals); default 1,5,1/100,6,1/100,6.
    #[arg(long = "box")]
    pub bbox: Option<String>,
    /// Number of rho1 slices (evenly spaced, rational, strictly inside [lo1, hi1]).
    #[arg(long, default_value_t = 5)]
    pub slices: usize,
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: &CadArgs) -> CliResult {
    let om = super::slice::parse_om(a.om)?;
    let b: Vec<Rational> = match &a.bbox {
        Some(s) => s
            .split(',')
            .map(|p| parse_positive_rational(p).map_err(|e| CliError::usage(format!("--box: {e}"))))
            .collect::<Result<_, _>>()?,
        None => ["1", "5", "1/100", "6", "1/100", "6"].iter().map(|s| s.parse::<Rational>().unwrap_or_default()).collect(),
    };
    if b.len() != 6 || b[0] >= b[1] || b[2] >= b[3] || b[4] >= b[5] {
        return Err(CliError::usage("--box needs lo1,hi1,lo2,hi2,lo3,hi3 with lo < hi"));
    }
    if a.slices == 0 || a.slices > 200 {
        return Err(CliError::usage("--slices must be in 1..=200"));
    }
    let mut out = Vec::new();
    let mut undecided = 0usize;
    let t0 = std::time::Instant::now();
    for k in 0..a.slices {
        let r = Rational::from(&b[0] + Rational::from(&b[1] - &b[0]) * Rational::from((2 * k as i64 + 1, 2 * a.slices as i64)));
        let spec = SliceSpec { om, fixed: 0, rho: r.clone(), bbox: [b[2].clone(), b[3].clone(), b[4].clone(), b[5].clone()] };
        let t = std::time::Instant::now();
        let (cad, _) = crate::cad::slice_with_counts(&spec, 3).map_err(CliError::invalid)?;
        undecided += cad.undecided().len();
        let s = crate::cad::doc::summary(&cad);
        if !a.json {
            println!("rho1 = {r}: {} cells, regions by count {}, undecided {}, {:.2} s", cad.cells.len(), s["regions_by_count"], cad.undecided().len(), t.elapsed().as_secs_f64());
        }
        out.push(json!({"rho1": r.to_string(), "summary": s, "seconds": t.elapsed().as_secs_f64()}));
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&json!({"schema": "rps3/cad/1", "om": om.number(), "kind": "rho1 sweep at rational slices (no 3D projection)", "slices": out, "seconds": t0.elapsed().as_secs_f64()})).unwrap_or_default());
    } else {
        println!("total {:.2} s", t0.elapsed().as_secs_f64());
    }
    Ok(if undecided == 0 { super::exit::OK } else { super::exit::UNDECIDED })
}
