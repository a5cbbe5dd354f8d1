//! `rps3 locate`: the cell of a joint position in a stored decomposition and its count, without
//! solving, with the exact facts that place the point in the cell. Reads slice documents
//! (`rps3/slice/1`, from `rps3 slice --out`) and 3D decompositions (`rps3/cad/3`, from
//! `rps3 cad --out`).
use super::{CliError, CliResult};
use crate::cad::locate::{locate, locate3, parse_rho3, Location, Location3};
use crate::cad::slice::SliceSpec;
use serde_json::json;

#[derive(clap::Args, Debug)]
pub struct LocateArgs {
    /// Operation mode: 1, 2, or both (then one --decomposition per mode: the pair of counts
    /// and the robot's total).
    #[arg(long)]
    pub om: String,
    /// The design; with --decomposition it must be the decomposition's (default: the file's).
    #[command(flatten)]
    pub design: super::design::DesignArgs,
    /// The joint position R1,R2,R3.
    #[arg(long)]
    pub rho: String,
    /// A decomposition written by `rps3 slice --out` or `rps3 cad --out` (default: compute the
    /// slice rho1 = R1 in the default box; that solves at the cell samples, never at the point).
    #[arg(long)]
    pub decomposition: Vec<std::path::PathBuf>,
    #[arg(long)]
    pub json: bool,
}

/// A stored decomposition, read and accepted by the independent checker: it is an answer only
/// then (a hand-made file with a fake DV or counts must not be located in). Malformed: exit 2;
/// refused: exit 1.
pub fn verified_decomposition(p: &std::path::Path) -> Result<serde_json::Value, CliError> {
    use crate::verify::VerifyError;
    let doc = crate::verify::input::read_certificate(p).map_err(|e| CliError::usage(e.to_string()))?;
    match crate::verify::verify_value(&doc) {
        Ok(_) => Ok(doc),
        Err(VerifyError::Malformed(m)) => Err(CliError::usage(format!("{}: malformed: {m}", p.display()))),
        Err(VerifyError::Invalid(m)) => Err(CliError::invalid(format!("{}: the decomposition does not verify: {m}", p.display()))),
    }
}

pub fn run(a: &LocateArgs) -> CliResult {
    let rho = parse_rho3(&a.rho).map_err(|e| CliError::usage(format!("--rho: {e}")))?;
    if a.om.trim() == "both" {
        return run_both(a, &rho);
    }
    let n: u8 = a.om.trim().parse().map_err(|_| CliError::usage(format!("--om must be 1, 2 or both, not {:?}", a.om)))?;
    let om = super::slice::parse_om(n)?;
    if a.decomposition.len() > 1 {
        return Err(CliError::usage("one --decomposition with --om 1 or 2 (one per mode with --om both)"));
    }
    let given = a.design.given()?;
    let doc = match a.decomposition.first() {
        Some(p) => {
            let doc = verified_decomposition(p)?;
            let stored = crate::verify::input::read_design(&doc).map_err(|e| CliError::usage(e.to_string()))?;
            super::design::check_same_design(given.as_ref(), &stored, &format!("the decomposition {}", p.display()))?;
            doc
        }
        None => {
            let design = given.clone().unwrap_or_else(crate::robot::Design::unit);
            super::design::proven_dv(&design, om)?;
            let spec = SliceSpec { design, ..SliceSpec::rho1(om, rho[0].clone()) };
            let (cad, dv) = crate::cad::slice_with_counts(&spec, 3).map_err(CliError::invalid)?;
            crate::cad::doc::slice_document(&cad, &dv, &json!([]), false)
        }
    };
    if doc.get("om").and_then(|o| o.as_u64()) != Some(u64::from(n)) {
        return Err(CliError::usage(format!("the decomposition is not for OM{n}")));
    }
    if doc.get("schema").and_then(|s| s.as_str()) == Some(crate::cad::doc3d::CAD3_SCHEMA) {
        return run3(a, &doc, &rho);
    }
    let located = locate(&doc, &rho).map_err(CliError::usage)?;
    let (what, code) = match &located.location {
        Location::Cell { cell, column, index, count, region } => (
            json!({"cell": cell, "column": column, "index": index, "count": count, "region": region}),
            if count.is_some() { super::exit::OK } else { super::exit::UNDECIDED },
        ),
        Location::CriticalLine { critical } => (json!({"critical_line": critical}), super::exit::UNDECIDED),
        Location::OnCurve { column } => (json!({"on_curve": true, "column": column}), super::exit::UNDECIDED),
        Location::OutsideBox => (json!({"outside_box": true}), super::exit::UNDECIDED),
    };
    if a.json {
        println!("{}", serde_json::to_string_pretty(&json!({"g": doc["g"], "h": doc["h"], "location": what, "proof": located.proof})).unwrap_or_default());
    } else {
        if doc["g"] != "1" || doc["h"] != "1" {
            println!("design g = {}, h = {}", doc["g"].as_str().unwrap_or("?"), doc["h"].as_str().unwrap_or("?"));
        }
        match &located.location {
            Location::Cell { cell, count, region, .. } => {
                let c = count.map_or("undecided".to_string(), |n| format!("{n} poses"));
                println!("cell {cell} (region {}): {c}", region.map_or("-".into(), |r| r.to_string()));
            }
            Location::CriticalLine { critical } => println!("on critical line {critical}: not an open cell, no count"),
            Location::OnCurve { .. } => println!("on the DV slice curve: no count (a singular DKP)"),
            Location::OutsideBox => println!("outside the decomposed box"),
        }
        for p in &located.proof {
            println!("  {p}");
        }
    }
    Ok(code)
}

/// Location in a 3D decomposition (`rps3/cad/3`, verified first).
fn run3(a: &LocateArgs, doc: &serde_json::Value, rho: &[rug::Rational; 3]) -> CliResult {
    let located = locate3(doc, rho).map_err(CliError::usage)?;
    let (what, code) = match &located.location {
        Location3::Cell { cell, sector, slice_cell, count, region } => (
            json!({"cell": cell, "sector": sector, "slice_cell": slice_cell, "count": count, "region": region}),
            if count.is_some() { super::exit::OK } else { super::exit::UNDECIDED },
        ),
        Location3::SectionPlane { critical } => (json!({"section_plane": critical}), super::exit::UNDECIDED),
        Location3::CriticalLine => (json!({"critical_line": true}), super::exit::UNDECIDED),
        Location3::OnDv => (json!({"on_dv": true}), super::exit::UNDECIDED),
        Location3::OutsideBox => (json!({"outside_box": true}), super::exit::UNDECIDED),
    };
    if a.json {
        println!("{}", serde_json::to_string_pretty(&json!({"g": doc["g"], "h": doc["h"], "location": what, "proof": located.proof})).unwrap_or_default());
    } else {
        if doc["g"] != "1" || doc["h"] != "1" {
            println!("design g = {}, h = {}", doc["g"].as_str().unwrap_or("?"), doc["h"].as_str().unwrap_or("?"));
        }
        match &located.location {
            Location3::Cell { cell, sector, count, region, .. } => {
                let c = count.map_or("undecided".to_string(), |n| format!("{n} poses"));
                println!("3D cell {cell} (rho1-interval {sector}, region {}): {c}", region.map_or("-".into(), |r| r.to_string()));
            }
            Location3::SectionPlane { critical } => println!("on the section plane of critical value {critical}: not a counted cell"),
            Location3::CriticalLine => println!("on a critical line of its rho1 slice: not an open cell, no count"),
            Location3::OnDv => println!("on the DV: no count (a singular DKP)"),
            Location3::OutsideBox => println!("outside the decomposed box"),
        }
        for p in &located.proof {
            println!("  {p}");
        }
    }
    Ok(code)
}

/// The count at `rho` in a verified decomposition (slice or 3D): (location as JSON, count, proof).
fn count_in(doc: &serde_json::Value, rho: &[rug::Rational; 3]) -> Result<(serde_json::Value, Option<usize>, Vec<String>), CliError> {
    if doc.get("schema").and_then(|s| s.as_str()) == Some(crate::cad::doc3d::CAD3_SCHEMA) {
        let l = locate3(doc, rho).map_err(CliError::usage)?;
        return Ok(match l.location {
            Location3::Cell { cell, count, .. } => (json!({"cell": cell, "count": count}), count, l.proof),
            other => (json!({"not_an_open_cell": format!("{other:?}")}), None, l.proof),
        });
    }
    let l = locate(doc, rho).map_err(CliError::usage)?;
    Ok(match l.location {
        Location::Cell { cell, count, .. } => (json!({"cell": cell, "count": count}), count, l.proof),
        other => (json!({"not_an_open_cell": format!("{other:?}")}), None, l.proof),
    })
}

/// `--om both`: both modes' counts from one verified decomposition each, and their total.
fn run_both(a: &LocateArgs, rho: &[rug::Rational; 3]) -> CliResult {
    if a.decomposition.len() != 2 {
        return Err(CliError::usage("--om both needs two --decomposition files, one per mode"));
    }
    let given = a.design.given()?;
    let mut per_mode: [Option<(serde_json::Value, Option<usize>, Vec<String>, String)>; 2] = [None, None];
    let mut design = None;
    for p in &a.decomposition {
        let doc = verified_decomposition(p)?;
        let stored = crate::verify::input::read_design(&doc).map_err(|e| CliError::usage(e.to_string()))?;
        super::design::check_same_design(given.as_ref().or(design.as_ref()), &stored, &format!("the decomposition {}", p.display()))?;
        design = Some(stored);
        let k = match doc.get("om").and_then(|o| o.as_u64()) {
            Some(1) => 0,
            Some(2) => 1,
            _ => return Err(CliError::usage(format!("{}: no operation mode", p.display()))),
        };
        if per_mode[k].is_some() {
            return Err(CliError::usage(format!("two decompositions of OM{}: give one per mode", k + 1)));
        }
        let (what, count, proof) = count_in(&doc, rho)?;
        per_mode[k] = Some((what, count, proof, p.display().to_string()));
    }
    let [Some(one), Some(two)] = per_mode else {
        return Err(CliError::usage("--om both needs a decomposition of OM1 and one of OM2"));
    };
    let total = one.1.zip(two.1).map(|(x, y)| x + y);
    let design = design.unwrap_or_else(crate::robot::Design::unit);
    if a.json {
        let mode = |m: &(serde_json::Value, Option<usize>, Vec<String>, String)| json!({"decomposition": m.3, "location": m.0, "proof": m.2});
        println!("{}", serde_json::to_string_pretty(&json!({"g": design.g.to_string(), "h": design.h.to_string(), "om1": mode(&one), "om2": mode(&two), "total": total})).unwrap_or_default());
    } else {
        if !design.is_unit() {
            println!("design g = {}, h = {}", design.g, design.h);
        }
        let c = |n: Option<usize>| n.map_or("undecided (not in an open cell)".to_string(), |n| format!("{n} poses"));
        println!("OM1: {} ({}); OM2: {} ({})", c(one.1), one.3, c(two.1), two.3);
        println!("total: {}", total.map_or("undecided".to_string(), |t| format!("{t} poses of the robot")));
        for (k, m) in [(1, &one), (2, &two)] {
            for p in &m.2 {
                println!("  OM{k}: {p}");
            }
        }
    }
    Ok(if total.is_some() { super::exit::OK } else { super::exit::UNDECIDED })
}
