//! The slice decomposition as a JSON document, schema `rps3/slice/1`: what `rps3 slice --out`
//! writes, what `rps3 locate` reads and what `rps3 verify` checks (src/verify/cad.rs).
//!
//! All numbers that carry proof are exact rationals written as strings; the `rho2`/`rho3`
//! ranges of a cell are decimal approximations for people and plots (they prove nothing).
//! Coordinates of the decomposition are the squared lengths u = rho^2 of the free legs
//! (`vars`, e.g. ["u2", "u3"]); samples are given as lengths (rho) and their squares.

use super::slice::{Adjacency, CountStatus, SliceCad};
use crate::roots::AlgebraicReal;
use rug::Rational;
use serde_json::{json, Value};

pub const SLICE_SCHEMA: &str = "rps3/slice/1";

/// Names of the leg lengths and squared lengths.
pub const RHO_NAMES: [&str; 3] = ["rho1", "rho2", "rho3"];
pub const U_NAMES: [&str; 3] = ["u1", "u2", "u3"];

fn q(r: &Rational) -> Value {
    Value::String(r.to_string())
}

/// An algebraic number as {"exact": r} or {"lo": a, "hi": b} (open isolating interval of a
/// root of the polynomial named by the context).
pub fn algebraic_json(a: &AlgebraicReal) -> Value {
    match a.as_rational() {
        Some(r) => json!({ "exact": r.to_string() }),
        None => {
            let (lo, hi) = a.enclosure();
            json!({ "lo": lo.to_string(), "hi": hi.to_string() })
        }
    }
}

fn sqrt_f64(r: &Rational) -> f64 {
    r.to_f64().max(0.0).sqrt()
}

/// The full document. `dv` is the DV polynomial in (u1, u2, u3) the slice was taken from;
/// `with_certificates` embeds each cell's DKP certificate (the certificate form).
pub fn slice_document(cad: &SliceCad, dv: &crate::poly::MPoly, cusps: &Value, with_certificates: bool) -> Value {
    let spec = &cad.spec;
    let [i, j] = spec.free();
    let vars = [U_NAMES[i], U_NAMES[j]];
    let [xl, xh, yl, yh] = spec.ubox();
    let critical: Vec<Value> = cad.critical.iter().map(algebraic_json).collect();
    let columns: Vec<Value> = cad
        .columns
        .iter()
        .enumerate()
        .map(|(c, col)| {
            json!({
                "id": c,
                "sep": [q(&col.sep_lo), q(&col.sep_hi)],
                "sample_rho": q(&col.sample_rho),
                "sample_u": q(&col.sample_u),
                "sections": col.sections.iter().map(algebraic_json).collect::<Vec<_>>(),
                "cells": col.cells,
            })
        })
        .collect();
    let crit_f64: Vec<f64> = cad.critical.iter().map(|a| a.to_f64()).collect();
    let cells: Vec<Value> = cad
        .cells
        .iter()
        .map(|cell| {
            let c = cell.column;
            let x_lo = if c == 0 { xl.to_f64() } else { crit_f64[c - 1] };
            let x_hi = if c == cad.columns.len() - 1 { xh.to_f64() } else { crit_f64[c] };
            let col = &cad.columns[c];
            let y_lo = if cell.index == 0 { yl.to_f64() } else { col.sections[cell.index - 1].to_f64() };
            let y_hi = if cell.index == col.sections.len() { yh.to_f64() } else { col.sections[cell.index].to_f64() };
            let mut o = serde_json::Map::new();
            o.insert("id".into(), json!(cell.id));
            o.insert("column".into(), json!(c));
            o.insert("index".into(), json!(cell.index));
            o.insert(RHO_NAMES[i].into(), json!([x_lo.max(0.0).sqrt(), x_hi.max(0.0).sqrt()]));
            o.insert(RHO_NAMES[j].into(), json!([y_lo.max(0.0).sqrt(), y_hi.max(0.0).sqrt()]));
            o.insert("gap".into(), json!([q(&cell.gap.0), q(&cell.gap.1)]));
            // the cell as a formula (RootFinding[Parametric] CellDescription style): x between two
            // consecutive critical values (roots of `projection`, see `critical`), y between two
            // consecutive real roots of slice_poly(x, y) in y over that x
            let xlo_s = if c == 0 { format!("{} > {}", vars[0], xl) } else { format!("{} > critical[{}]", vars[0], c - 1) };
            let xhi_s = if c == cad.columns.len() - 1 { format!("{} < {}", vars[0], xh) } else { format!("{} < critical[{c}]", vars[0]) };
            let nsec = col.sections.len();
            let ylo_s = if cell.index == 0 { format!("{} > {}", vars[1], yl) } else { format!("{} > root {} of slice_poly in {}", vars[1], cell.index, vars[1]) };
            let yhi_s = if cell.index == nsec { format!("{} < {}", vars[1], yh) } else { format!("{} < root {} of slice_poly in {}", vars[1], cell.index + 1, vars[1]) };
            o.insert(
                "description".into(),
                json!(format!("{xlo_s}, {xhi_s}; {ylo_s}, {yhi_s} (roots counted from below in the open box; {nsec} over this column)")),
            );
            o.insert("sample".into(), json!([q(&cell.sample[0]), q(&cell.sample[1])]));
            o.insert("count".into(), cell.count.map_or(Value::Null, |n| json!(n)));
            let st = match &cell.status {
                CountStatus::Certified => json!("certified"),
                CountStatus::Undecided(r) => json!(format!("undecided: {r}")),
                CountStatus::NotComputed => json!("not computed"),
            };
            o.insert("status".into(), st);
            o.insert("tries".into(), json!(cell.tries));
            // sample solutions (decimal, for people; the proof is the certificate)
            let poses: Vec<Value> = cell
                .poses
                .iter()
                .map(|p| json!({"z": p.unknowns[0], "x": p.x, "y": p.y, "quaternion": p.quaternion, "det_a_sign": p.det_a_sign}))
                .collect();
            o.insert("sample_poses".into(), json!(poses));
            if with_certificates {
                if let Some(cert) = &cell.certificate {
                    o.insert("certificate".into(), serde_json::to_value(cert).unwrap_or(Value::Null));
                }
            }
            Value::Object(o)
        })
        .collect();
    let adjacencies: Vec<Value> = cad
        .adjacencies
        .iter()
        .map(|a| match a {
            Adjacency::Section { a, b, column, section } => {
                json!({"kind": "section", "cells": [a, b], "column": column, "section": section})
            }
            Adjacency::Path { a, b, critical, x_lo, x_hi, y } => {
                json!({"kind": "path", "cells": [a, b], "critical": critical, "x": [q(x_lo), q(x_hi)], "y": q(y)})
            }
        })
        .collect();
    let regions: Vec<Value> =
        cad.regions.iter().map(|r| json!({"id": r.id, "count": r.count, "cells": r.cells})).collect();
    let mut o = serde_json::Map::new();
    o.insert("schema".into(), json!(SLICE_SCHEMA));
    o.insert("om".into(), json!(spec.om.number()));
    o.insert("fixed".into(), json!(RHO_NAMES[spec.fixed]));
    o.insert(RHO_NAMES[spec.fixed].into(), q(&spec.rho));
    o.insert("g".into(), json!("1"));
    o.insert("h".into(), json!("1"));
    o.insert("box".into(), json!(spec.bbox.iter().map(q).collect::<Vec<_>>()));
    o.insert("vars".into(), json!(vars));
    // The DV is the claim of its own certificate, embedded whole: the checker verifies it and
    // derives slice_poly from its polynomial (a bare polynomial here could be any curve).
    match super::dvcache::dv_certificate_value(spec.om) {
        Ok(c) if c.get("poly").and_then(|p| p.as_str()) == Some(&dv.to_string_with(&U_NAMES)) => {
            o.insert("dv_certificate".into(), c);
        }
        _ => {
            o.insert("dv".into(), json!(dv.to_string_with(&U_NAMES)));
        }
    }
    o.insert("slice_poly".into(), json!(cad.poly.to_string_with(&vars)));
    o.insert("projection".into(), json!(cad.projection.combined.to_string_with("x")));
    o.insert("critical".into(), json!(critical));
    o.insert("columns".into(), json!(columns));
    o.insert("cells".into(), json!(cells));
    o.insert("adjacencies".into(), json!(adjacencies));
    o.insert("regions".into(), json!(regions));
    let with: Vec<usize> = cad.cells.iter().filter(|c| c.count.is_some_and(|n| n > 0)).map(|c| c.id).collect();
    o.insert("cells_with_solutions".into(), json!(with));
    o.insert("cusps".into(), cusps.clone());
    o.insert("inconsistencies".into(), json!(cad.inconsistencies));
    Value::Object(o)
}

/// A short summary (counts of regions by pose count, cells, critical values).
pub fn summary(cad: &SliceCad) -> Value {
    let mut by_count = std::collections::BTreeMap::new();
    for r in &cad.regions {
        *by_count.entry(r.count.to_string()).or_insert(0usize) += 1;
    }
    json!({
        "om": cad.spec.om.number(),
        "fixed": RHO_NAMES[cad.spec.fixed],
        "rho": cad.spec.rho.to_string(),
        "critical_values": cad.critical.len(),
        "cells": cad.cells.len(),
        "undecided": cad.undecided().len(),
        "regions": cad.regions.len(),
        "regions_by_count": by_count,
        "inconsistencies": cad.inconsistencies.len(),
    })
}

/// Decimal midpoint of a length range, for people.
pub fn approx_len(u: &Rational) -> f64 {
    sqrt_f64(u)
}
