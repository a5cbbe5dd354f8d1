//! The slice decomposition as a JSON document, schema `rps3/slice/1`: what `rps3 slice --out`
//! writes, what `rps3 locate` reads and what `rps3 verify` checks (src/verify/slice.rs).
//!
//! All numbers that carry proof are exact rationals written as strings; the `rho2`/`rho3`
//! ranges of a cell are decimal approximations for people and plots (they prove nothing).
//! Coordinates of the decomposition are the squared lengths u = rho^2 of the free legs
//! (`vars`, e.g. ["u2", "u3"]); samples are given as lengths (rho) and their squares.

use super::slice::{Adjacency, CountStatus, SliceCad};
use crate::roots::AlgebraicReal;
use rug::Rational;
use crate::cert::dv::DvCertificate;
use crate::cert::slice::{AlgebraicValue, ExactValue, IsolatedRoot, SamplePose, SliceAdjacency, SliceCell, SliceCertificate, SliceColumn, SliceRegion};
use serde_json::{json, Value};

pub use crate::cert::slice::SLICE_SCHEMA;

/// Names of the leg lengths and squared lengths.
pub const RHO_NAMES: [&str; 3] = ["rho1", "rho2", "rho3"];
pub const U_NAMES: [&str; 3] = ["u1", "u2", "u3"];

/// An algebraic number as {"exact": r} or {"lo": a, "hi": b} (open isolating interval of a
/// root of the polynomial named by the context).
pub fn algebraic_value(a: &AlgebraicReal) -> AlgebraicValue {
    match a.as_rational() {
        Some(r) => AlgebraicValue::Exact(ExactValue { exact: r.to_string() }),
        None => {
            let (lo, hi) = a.enclosure();
            AlgebraicValue::Isolated(IsolatedRoot { lo: lo.to_string(), hi: hi.to_string() })
        }
    }
}

/// The same as JSON.
pub fn algebraic_json(a: &AlgebraicReal) -> Value {
    serde_json::to_value(algebraic_value(a)).expect("certificate types serialize")
}

fn sqrt_f64(r: &Rational) -> f64 {
    r.to_f64().max(0.0).sqrt()
}

/// Sets the field of `names[k]` ("rho1", "rho2", "rho3") among three optional fields.
fn by_leg<T>(k: usize, x: T) -> [Option<T>; 3] {
    let mut out = [None, None, None];
    out[k] = Some(x);
    out
}

/// The full document. `dv` is the DV polynomial in (u1, u2, u3) the slice was taken from;
/// `with_certificates` embeds each cell's DKP certificate (the certificate form).
pub fn slice_document(cad: &SliceCad, dv: &crate::poly::MPoly, cusps: &Value, with_certificates: bool) -> Value {
    serde_json::to_value(slice_certificate(cad, dv, cusps, with_certificates)).expect("certificate types serialize")
}

/// [`slice_document`] as the typed certificate.
pub fn slice_certificate(cad: &SliceCad, dv: &crate::poly::MPoly, cusps: &Value, with_certificates: bool) -> SliceCertificate {
    let spec = &cad.spec;
    let [i, j] = spec.free();
    let vars = [U_NAMES[i], U_NAMES[j]];
    let [xl, xh, yl, yh] = spec.ubox();
    let columns = cad
        .columns
        .iter()
        .enumerate()
        .map(|(c, col)| SliceColumn {
            id: Some(c),
            sep: Some([col.sep_lo.to_string(), col.sep_hi.to_string()]),
            sample_rho: col.sample_rho.to_string(),
            sample_u: Some(col.sample_u.to_string()),
            sections: col.sections.iter().map(algebraic_value).collect(),
            cells: col.cells.clone(),
        })
        .collect();
    let crit_f64: Vec<f64> = cad.critical.iter().map(|a| a.to_f64()).collect();
    let cells = cad
        .cells
        .iter()
        .map(|cell| {
            let c = cell.column;
            let x_lo = if c == 0 { xl.to_f64() } else { crit_f64[c - 1] };
            let x_hi = if c == cad.columns.len() - 1 { xh.to_f64() } else { crit_f64[c] };
            let col = &cad.columns[c];
            let y_lo = if cell.index == 0 { yl.to_f64() } else { col.sections[cell.index - 1].to_f64() };
            let y_hi = if cell.index == col.sections.len() { yh.to_f64() } else { col.sections[cell.index].to_f64() };
            // the cell as a formula (RootFinding[Parametric] CellDescription style): x between two
            // consecutive critical values (roots of `projection`, see `critical`), y between two
            // consecutive real roots of slice_poly(x, y) in y over that x
            let xlo_s = if c == 0 { format!("{} > {}", vars[0], xl) } else { format!("{} > critical[{}]", vars[0], c - 1) };
            let xhi_s = if c == cad.columns.len() - 1 { format!("{} < {}", vars[0], xh) } else { format!("{} < critical[{c}]", vars[0]) };
            let nsec = col.sections.len();
            let ylo_s = if cell.index == 0 { format!("{} > {}", vars[1], yl) } else { format!("{} > root {} of slice_poly in {}", vars[1], cell.index, vars[1]) };
            let yhi_s = if cell.index == nsec { format!("{} < {}", vars[1], yh) } else { format!("{} < root {} of slice_poly in {}", vars[1], cell.index + 1, vars[1]) };
            let mut ranges: [Option<[f64; 2]>; 3] = [None, None, None];
            ranges[i] = Some([x_lo.max(0.0).sqrt(), x_hi.max(0.0).sqrt()]);
            ranges[j] = Some([y_lo.max(0.0).sqrt(), y_hi.max(0.0).sqrt()]);
            let [rho1, rho2, rho3] = ranges;
            SliceCell {
                id: cell.id,
                column: Some(c),
                index: Some(cell.index),
                rho1,
                rho2,
                rho3,
                gap: Some([cell.gap.0.to_string(), cell.gap.1.to_string()]),
                description: Some(format!("{xlo_s}, {xhi_s}; {ylo_s}, {yhi_s} (roots counted from below in the open box; {nsec} over this column)")),
                sample: [cell.sample[0].to_string(), cell.sample[1].to_string()],
                count: cell.count,
                status: Some(match &cell.status {
                    CountStatus::Certified => "certified".into(),
                    CountStatus::Undecided(r) => format!("undecided: {r}"),
                    CountStatus::NotComputed => "not computed".into(),
                }),
                tries: Some(cell.tries),
                // sample solutions (decimal, for people; the proof is the certificate)
                sample_poses: Some(cell.poses.iter().map(|p| SamplePose { z: p.unknowns[0], x: p.x, y: p.y, quaternion: p.quaternion, det_a_sign: p.det_a_sign }).collect()),
                certificate: if with_certificates { cell.certificate.as_ref().and_then(|c| serde_json::to_value(c).ok()) } else { None },
            }
        })
        .collect();
    let adjacencies = cad
        .adjacencies
        .iter()
        .map(|a| match a {
            Adjacency::Section { a, b, column, section } => SliceAdjacency::Section { cells: [*a, *b], column: *column, section: *section },
            Adjacency::Path { a, b, critical, x_lo, x_hi, y } => SliceAdjacency::Path { cells: [*a, *b], critical: *critical, x: [x_lo.to_string(), x_hi.to_string()], y: y.to_string() },
        })
        .collect();
    let regions = cad.regions.iter().map(|r| SliceRegion { id: r.id, count: r.count, cells: r.cells.clone() }).collect();
    // The DV is the claim of its own certificate, embedded whole: the checker verifies it and
    // derives slice_poly from its polynomial (a bare polynomial here could be any curve).
    let dv_text = dv.to_string_with(&U_NAMES);
    // (of the design itself, or of its integer multiple: `dvcache::ProvenDv`)
    let dv_certificate = super::dvcache::proven_dv(&spec.design, spec.om)
        .ok()
        .filter(|p| p.dv.poly == *dv)
        .and_then(|p| serde_json::from_value::<DvCertificate>(p.certificate.clone()).ok());
    let [rho1, rho2, rho3] = by_leg(spec.fixed, spec.rho.to_string());
    SliceCertificate {
        schema: SLICE_SCHEMA.into(),
        om: spec.om.number(),
        fixed: RHO_NAMES[spec.fixed].into(),
        rho1,
        rho2,
        rho3,
        g: spec.design.g.to_string(),
        h: spec.design.h.to_string(),
        bbox: spec.bbox.clone().map(|x| x.to_string()),
        vars: vars.map(String::from),
        dv: if dv_certificate.is_none() { Some(dv_text) } else { None },
        dv_certificate,
        slice_poly: cad.poly.to_string_with(&vars),
        projection: cad.projection.combined.to_string_with("x"),
        critical: cad.critical.iter().map(algebraic_value).collect(),
        columns,
        cells,
        adjacencies,
        regions,
        cells_with_solutions: cad.cells.iter().filter(|c| c.count.is_some_and(|n| n > 0)).map(|c| c.id).collect(),
        cusps: Some(cusps.clone()),
        inconsistencies: Some(cad.inconsistencies.clone()),
    }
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
